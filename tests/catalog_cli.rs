//! The catalogue commands end to end: exit codes and the first lines users see.

use std::path::PathBuf;
use std::process::Command;

fn reebcat(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn small_catalogue() -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-catalog-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join("c5.json");
    let (code, _, err) = reebcat(&[
        "enumerate",
        "--vertex-degree",
        "5",
        "--edge-degree",
        "6",
        "--crossing-type",
        "2",
        "--binary",
        "-q",
        "--out",
        p.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    p
}

#[test]
fn lookup_simplify_draw_verify_and_their_exit_codes() {
    let p = small_catalogue();
    let c = p.to_str().unwrap();
    let (code, out, _) = reebcat(&[
        "lookup",
        "--catalog",
        c,
        "--edge",
        "2",
        "--pairing",
        "0-1,2-3",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.starts_with("E2-") && out.contains("k=2: 1-2") && out.contains("orientable"),
        "{out}"
    );
    let (code, out, _) = reebcat(&[
        "lookup",
        "--catalog",
        c,
        "--signature",
        "R[0-0] J9:1 R[0-0] J9:1",
    ]);
    assert_eq!((code, out.trim()), (1, "not in the catalogue"));
    let (code, _, err) = reebcat(&["lookup", "--catalog", c, "--edge", "2", "--pairing", "0-1"]);
    assert_eq!(code, 2);
    assert!(err.contains("unpaired"), "{err}");
    let id = out_first_id(
        &reebcat(&[
            "lookup",
            "--catalog",
            c,
            "--signature",
            "R[0-0] J2:1 R[0-0,0-0] J2:1",
        ])
        .1,
    );
    let (code, out, _) = reebcat(&["simplify", &id, "--sheet", "R1.0", "--catalog", c]);
    assert_eq!(code, 0);
    assert!(out.contains("a regular sheet (permitted)"), "{out}");
    let (code, _, err) = reebcat(&["simplify", &id, "--sheet", "R5.0", "--catalog", c]);
    assert_eq!(code, 2);
    assert!(err.contains("no sheet R5.0"), "{err}");
    let svg = p.with_extension("svg");
    let (code, _, _) = reebcat(&["draw", &id, "--catalog", c, "--svg", svg.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(std::fs::read_to_string(&svg).unwrap().contains(&id));
    let bin = p.with_extension("bin");
    let (code, out, err) = reebcat(&["catalog", "verify", bin.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("verified:"), "{out}");
    let (code, out, _) = reebcat(&[
        "catalog",
        "verify",
        c,
        "--subset",
        "vertex",
        "--max-vertex-degree",
        "4",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("vertex entries"), "{out}");
    let (code, out, _) = reebcat(&["catalog", "irreducible", c]);
    assert_eq!(code, 0);
    assert!(out.contains("irreducible"), "{out}");
    // A catalogue whose entry was edited (and resealed) fails verify with the entry's id.
    let mut cat = reebcat::catalog::load(&p).unwrap();
    cat.entries[1].representative.dtp.push('x');
    reebcat::catalog::json::seal(&mut cat);
    let bad = p.with_file_name("bad.json");
    reebcat::catalog::json::save(&bad, &cat).unwrap();
    let (code, _, err) = reebcat(&["catalog", "verify", bad.to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(
        err.contains(&cat.entries[1].id) && err.contains("representative"),
        "{err}"
    );
}

fn out_first_id(out: &str) -> String {
    out.split_whitespace().next().expect("an id").to_string()
}
