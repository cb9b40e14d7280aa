//! `reebcat spheres` end to end.

use std::collections::BTreeSet;
use std::process::Command;

use reebcat::sphere::{planar_code, Sphere, SphereCode};

fn reebcat(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_reebcat")).args(args).output().unwrap()
}

fn stdout(args: &[&str]) -> String {
    let o = reebcat(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

fn codes_of_triangle_lines(text: &str) -> BTreeSet<SphereCode> {
    text.lines()
        .map(|l| {
            let tris: Vec<[u32; 3]> = l
                .split(';')
                .map(|t| {
                    let v: Vec<u32> = t.split_whitespace().map(|x| x.parse().unwrap()).collect();
                    [v[0], v[1], v[2]]
                })
                .collect();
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
    ] {
        let o = reebcat(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("error"), "{args:?}");
    }
}
