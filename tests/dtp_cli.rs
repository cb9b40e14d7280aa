//! The `reebcat dtp` subcommands, run as a process.

use std::process::Command;

const TET: &str = "0 1 2;0 1 3;0 2 3;1 2 3";
const OCTA: &str = "0 1 2;0 1 4;0 2 3;0 3 4;1 2 5;1 4 5;2 3 5;3 4 5";

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn count_prints_labelled_count_and_certificates() {
    let (code, out, _) = run(&["dtp", "count", "--vertices", "7"]);
    assert_eq!(code, 0);
    assert!(
        out.contains(&format!(": {}", 6 * 5 * 4 * 3 * 2 * 32)),
        "{out}"
    );
    let (code, out, err) = run(&["dtp", "count", "--vertices", "6", "--sphere", OCTA]);
    assert_eq!(code, 0, "{err}");
    // The octahedron's full symmetry group has order 48.
    assert!(
        out.contains("automorphisms (incl. orientation-reversing): 48"),
        "{out}"
    );
    assert!(out.contains("certificates: ok"));
}

#[test]
fn list_gives_one_line_per_orbit_summing_to_the_count() {
    let (code, out, _) = run(&["dtp", "list", "--sphere", TET]);
    assert_eq!(code, 0);
    let rows: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    let total: u64 = rows
        .iter()
        .map(|r| r.split('\t').nth(1).unwrap().parse::<u64>().unwrap())
        .sum();
    assert_eq!(total, 24);
    // Every representative parses back as a canonical DTP.
    for r in rows {
        let d: reebcat::dtp::Dtp = r.split('\t').next().unwrap().parse().unwrap();
        assert!(d.is_canonical());
    }
}

#[test]
fn show_prints_types_exits_and_regions() {
    let (code, out, err) = run(&["dtp", "show", "--sphere", OCTA, "v0 ~v4 ~v5 v1 ~v2 v3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("vertex Jacobi type: ("));
    assert_eq!(
        out.lines()
            .filter(|l| l.trim_start().starts_with("C v"))
            .count(),
        6
    );
    assert_eq!(out.lines().filter(|l| l.contains("ray v")).count(), 6);
    assert_eq!(
        out.lines()
            .filter(|l| l.trim_start().starts_with("sector v"))
            .count(),
        6
    );
    // Two Jacobi edges (C v0, C v4 on this labelling): J R J R.
    let count = |p: &str| out.lines().filter(|l| l.contains(p)).count();
    assert_eq!(count("Jacobi region"), 2, "{out}");
    assert_eq!(count("regular region"), 2, "{out}");
}

#[test]
fn bad_input_exits_with_code_2() {
    for args in [
        vec!["dtp", "count", "--vertices", "3"],
        vec!["dtp", "count", "--vertices", "99"],
        vec!["dtp", "count", "--vertices", "five"],
        vec!["dtp", "count", "--vertices", "5", "--sphere", TET],
        vec!["dtp", "list", "--sphere", "0 1 2;0 1 3;0 2 3"],
        vec!["dtp", "list", "--sphere", "0 1 2 3"],
        vec!["dtp", "show", "--sphere", TET, "v0 v0 v1 v2"],
        vec!["dtp", "show", "--sphere", TET, "v0 ~v1 v2"],
        vec!["dtp", "show", "--sphere", TET, "v0 q1 v2 v3"],
    ] {
        let (code, _, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(!err.is_empty());
    }
}
