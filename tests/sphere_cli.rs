//! `reebcat spheres` and `reebcat disks` (the links of interior and boundary
//! vertices) end to end.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use reebcat::disk::{Disk, DiskCode};
use reebcat::sphere::{planar_code, Sphere, SphereCode};

fn reebcat(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_reebcat")).args(args).output().unwrap()
}

fn stdout(args: &[&str]) -> String {
    let o = reebcat(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

/// The triangles of a `triangles` line (`a b c;…`).
fn triangles_of_line(l: &str) -> Vec<[u32; 3]> {
    l.split(';')
        .map(|t| {
            let v: Vec<u32> = t.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

fn codes_of_triangle_lines(text: &str) -> BTreeSet<SphereCode> {
    text.lines()
        .map(|l| {
            let tris = triangles_of_line(l);
            let n = tris.iter().flatten().max().unwrap() + 1;
            Sphere::from_triangles(n as usize, &tris).unwrap().canonical_code()
        })
        .collect()
}

#[test]
fn count_and_formats() {
    assert_eq!(stdout(&["spheres", "--vertices", "10", "--count"]).trim(), "233");
    let fixture = std::fs::read_to_string(format!(
        "{}/fixtures/spheres/sphere_tri_n8.txt",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let ours = stdout(&["spheres", "--vertices", "8"]);
    assert_eq!(codes_of_triangle_lines(&ours), codes_of_triangle_lines(&fixture));
    // Each line is sorted triples, sorted, like the fixture.
    for l in ours.lines() {
        let t: Vec<&str> = l.split(';').collect();
        let mut s = t.clone();
        s.sort_by_key(|x| x.split(' ').map(|v| v.parse::<u32>().unwrap()).collect::<Vec<_>>());
        assert_eq!(t, s);
    }
    let codes: BTreeSet<SphereCode> = stdout(&["spheres", "--vertices", "8", "--format", "code"])
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    assert_eq!(codes, codes_of_triangle_lines(&fixture));
    let dir = std::env::temp_dir().join(format!("reebcat-spheres-{}", std::process::id()));
    let path = dir.join("n8.pc");
    stdout(&[
        "spheres",
        "--vertices",
        "8",
        "--format",
        "planar-code",
        "--out",
        path.to_str().unwrap(),
    ]);
    let read = planar_code::read_all(&std::fs::read(&path).unwrap(), "n8.pc").unwrap();
    assert_eq!(read.iter().map(|s| s.canonical_code()).collect::<BTreeSet<_>>(), codes);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn parts_cover_the_whole() {
    let whole = codes_of_triangle_lines(&stdout(&["spheres", "-n", "9"]));
    let mut union = BTreeSet::new();
    let mut total = 0;
    for i in 1..=4 {
        let p = format!("{i}/4");
        let text = stdout(&["spheres", "-n", "9", "--part", &p]);
        total += text.lines().count();
        union.extend(codes_of_triangle_lines(&text));
        let c: usize = stdout(&["spheres", "-n", "9", "--part", &p, "--count"])
            .trim()
            .parse()
            .unwrap();
        assert_eq!(c, text.lines().count());
    }
    assert_eq!(total, 50);
    assert_eq!(union, whole);
}

#[test]
fn bad_arguments_exit_2() {
    for args in [
        &["spheres", "--vertices", "3"][..],
        &["spheres", "--vertices", "20", "--count"],
        &["spheres", "--vertices", "40", "--force", "--count"],
        &["spheres", "--vertices", "8", "--part", "5/4"],
        &["spheres", "--vertices", "8", "--part", "0/4"],
        &["spheres", "--vertices", "8", "--part", "x"],
        &["disks", "--vertices", "2"],
        &["disks", "--vertices", "5", "--boundary", "6"],
        &["disks", "--vertices", "5", "--boundary", "2", "--count"],
        &["disks", "--vertices", "20"],
    ] {
        let o = reebcat(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("error"), "{args:?}");
    }
}

/// A `triangles` line read back as a disk (on `n` vertices, all used).
fn disk_of_line(n: usize, l: &str) -> Disk {
    Disk::from_triangles(n, &triangles_of_line(l)).unwrap()
}

/// `reebcat disks`: the listing, the codes and the count table agree with each
/// other and with disks rebuilt from the printed text.
#[test]
fn disks_listing_codes_and_counts_agree() {
    let n = 7;
    let lines = stdout(&["disks", "--vertices", "7"]);
    let disks: Vec<Disk> = lines.lines().map(|l| disk_of_line(n, l)).collect();
    let codes: BTreeSet<DiskCode> = disks.iter().map(Disk::canonical_code).collect();
    assert_eq!(codes.len(), disks.len(), "a type is listed twice");
    let printed: Vec<DiskCode> = stdout(&["disks", "-n", "7", "--format", "code"]).lines().map(|l| l.parse().unwrap()).collect();
    assert_eq!(printed.iter().cloned().collect::<BTreeSet<_>>(), codes);
    // The count table, per boundary length, against the listing.
    let mut per_b: BTreeMap<usize, usize> = BTreeMap::new();
    for d in &disks {
        *per_b.entry(d.boundary_len()).or_default() += 1;
    }
    let table = stdout(&["disks", "-n", "7", "--count"]);
    let mut rows = table.lines();
    assert_eq!(rows.next(), Some("b\ttypes"));
    for b in 3..=n {
        let want = format!("{b}\t{}", per_b.get(&b).copied().unwrap_or(0));
        assert_eq!(rows.next(), Some(want.as_str()));
    }
    assert_eq!(rows.next(), Some(format!("total\t{}", disks.len()).as_str()));
    assert_eq!(rows.next(), None);
    // --boundary: those disks only, and their number.
    for b in 3..=n {
        let only = stdout(&["disks", "-n", "7", "--boundary", &b.to_string()]);
        let got: BTreeSet<DiskCode> = only.lines().map(|l| disk_of_line(n, l).canonical_code()).collect();
        let want: BTreeSet<DiskCode> = disks.iter().filter(|d| d.boundary_len() == b).map(Disk::canonical_code).collect();
        assert_eq!(got, want, "b = {b}");
        let c = stdout(&["disks", "-n", "7", "--boundary", &b.to_string(), "--count"]);
        assert_eq!(c.trim(), want.len().to_string());
    }
    // --out writes the same text to a file.
    let dir = std::env::temp_dir().join(format!("reebcat-disks-{}", std::process::id()));
    let path = dir.join("n7.txt");
    stdout(&["disks", "-n", "7", "--out", path.to_str().unwrap()]);
    assert_eq!(std::fs::read_to_string(&path).unwrap(), lines);
    std::fs::remove_dir_all(&dir).ok();
}
