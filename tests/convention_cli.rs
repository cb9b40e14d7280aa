//! The conventions every command follows (issue #14, item 3, and `reebcat show`),
//! checked on the built binary: `--out -`, `--json`, `-q` and progress, `--part`,
//! closed pipes, help texts, the default catalogue, mesh arrays, ties, catalogue
//! headers, contour-tree pairs and coordinates.

mod cli_support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::Value;

const BIN: &str = env!("CARGO_BIN_EXE_reebcat");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn published() -> String {
    root().join("catalog/v2/catalogue.json").display().to_string()
}

/// Runs the binary in `cwd` with `env` set (`None` removes the variable).
fn run_in(cwd: &Path, env: &[(&str, Option<&str>)], args: &[&str]) -> (i32, String, String) {
    let mut c = Command::new(BIN);
    // No catalogue from the environment, nor from the user's data folder.
    c.args(args).current_dir(cwd).env_remove("REEBCAT_CATALOG").env("XDG_DATA_HOME", cwd.join("no-data-home"));
    for (k, v) in env {
        match v {
            Some(v) => c.env(k, v),
            None => c.env_remove(k),
        };
    }
    let out = c.output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn run(args: &[&str]) -> (i32, String, String) {
    run_in(&root(), &[], args)
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert!(code == 0 || code == 1, "{args:?}: exit {code}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {out}"))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-conv-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small catalogue (vertex degree 5), written once per test that needs it.
fn small_catalogue(name: &str) -> PathBuf {
    let d = temp_dir(name);
    let p = d.join("c5.json");
    let (code, _, err) = run(&[
        "enumerate", "--vertex-degree", "5", "--edge-degree", "6", "--crossing-type", "2", "-q", "--out",
        p.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    p
}

// ---------- --out FILE, `-` for standard output ----------

#[test]
fn out_dash_writes_standard_output_and_no_file_named_dash() {
    let d = temp_dir("out-dash");
    let cat = published();
    for flag in ["--out", "--svg"] {
        let (code, out, err) = run_in(&d, &[], &["draw", "E2-9c1df2e058", "--catalog", &cat, flag, "-"]);
        assert_eq!(code, 0, "{err}");
        assert!(out.starts_with("<svg") && out.trim_end().ends_with("</svg>"), "{flag}: {out}");
        assert!(err.is_empty(), "{err}");
        assert!(!d.join("-").exists(), "{flag} - created a file named -");
    }
    // A file still works, and says so.
    let (code, out, _) = run_in(&d, &[], &["draw", "E2-9c1df2e058", "--catalog", &cat, "--out", "e.svg"]);
    assert_eq!(code, 0);
    assert!(out.contains("wrote e.svg") && d.join("e.svg").exists());

    let (code, out, err) = run_in(&d, &[], &["enumerate", "--vertex-degree", "4", "--out", "-", "-q"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).expect("enumerate --out - is the catalogue JSON");
    assert_eq!(v["schema_version"], 2);
    let (code, out, err) = run_in(&d, &[], &["enumerate", "--vertex-degree", "4", "--out", "-"]);
    assert_eq!(code, 0);
    assert!(serde_json::from_str::<Value>(&out).is_ok(), "the summary must not mix with the data");
    assert!(err.contains("kind") && err.contains("classes"), "summary on stderr: {err}");

    let (code, out, _) = run_in(&d, &[], &["catalog", "convert", &cat, "--out", "-"]);
    assert_eq!(code, 0);
    // As many entries as the file itself holds, read directly.
    let file: Value = serde_json::from_str(&std::fs::read_to_string(&cat).unwrap()).unwrap();
    let converted: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(converted["entries"].as_array().unwrap().len(), file["entries"].as_array().unwrap().len());
    assert_eq!(converted["content_sha256"], file["content_sha256"]);

    let (code, out, err) = run_in(&d, &[], &["mesh", "generate", "simplex", "--format", "tet", "--out", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("5 5 "), "{out}");
    let (code, out, _) = run_in(&d, &[], &["spheres", "-n", "6", "--out", "-"]);
    assert_eq!((code, out.lines().count()), (0, 2));
    let (code, _, err) = run_in(&d, &[], &["catalog", "html", &cat, "--out", "-"]);
    assert_eq!(code, 2);
    assert!(err.contains("folder"), "{err}");
    assert!(!d.join("-").exists());
}

// ---------- --json ----------

#[test]
fn json_outputs_parse_and_agree_with_the_text() {
    let cat = published();
    let v = json(&["catalog", "summary", &cat, "--json"]);
    let (_, text, _) = run(&["catalog", "summary", &cat]);
    assert_eq!(v["schema_version"], 2);
    assert!(v["part"].is_null());
    assert!(text.contains(&format!("entries: {}", v["entries"])), "{text}");
    assert!(text.contains("part: no"), "{text}");
    let rows = v["rows"].as_array().unwrap();
    let classes: u64 = rows.iter().map(|r| r["classes"].as_u64().unwrap()).sum();
    assert_eq!(classes, v["entries"].as_u64().unwrap());
    for r in rows {
        assert!(text.contains(r["parameters"].as_str().unwrap()));
    }

    let q = ["lookup", "--catalog", &cat, "--edge", "2", "--pairing", "0-1,2-3"];
    let (_, text, _) = run(&q);
    let found = json(&[&q[..], &["--json"]].concat());
    let ids: Vec<&str> = found.as_array().unwrap().iter().map(|e| e["id"].as_str().unwrap()).collect();
    let text_ids: Vec<&str> = text.lines().map(|l| l.split_whitespace().next().unwrap()).collect();
    assert_eq!(ids, text_ids);
    let none = json(&["lookup", "--catalog", &cat, "--signature", "R[0-0] J11:1 R[0-0] J11:1", "--json"]);
    assert_eq!(none, serde_json::json!([]));

    let s = json(&["simplify", "E2-9c1df2e058", "--sheet", "R1.0", "--catalog", &cat, "--json"]);
    assert_eq!((s["permitted"].as_bool(), s["result"].as_str()), (Some(true), Some("regular sheet")));
    let s = json(&["simplify", "E2-9c1df2e058", "--sheet", "R0.0", "--catalog", &cat, "--json"]);
    assert_eq!(s["permitted"], false);
    let (_, text, _) = run(&["simplify", "E2-9c1df2e058", "--sheet", "R0.0", "--catalog", &cat]);
    assert!(text.contains("not permitted"));
}

#[test]
fn classify_json_outcomes_are_objects_simplices_are_vertex_lists_with_totals() {
    let mesh = root().join("fixtures/meshes/T3.tet");
    let m = mesh.to_str().unwrap();
    let cat = published();
    let v = json(&["classify", m, "--random-map", "1", "--catalog", &cat, "--json", "-q"]);
    let items = v["items"].as_array().unwrap();
    assert!(!items.is_empty());
    let entries: Value = serde_json::from_str(&std::fs::read_to_string(&cat).unwrap()).unwrap();
    let jt: std::collections::HashMap<&str, &str> = entries["entries"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["id"].as_str().unwrap(), e["jacobi_type"].as_str().unwrap()))
        .collect();
    let mut found = 0;
    for it in items {
        let o = it["outcome"].as_object().expect("outcome is an object");
        let status = o["status"].as_str().unwrap();
        let simplex = it["simplex"].as_array().expect("simplex is a list");
        let want = match it["kind"].as_str().unwrap() {
            "vertex" => 1,
            "edge" => 2,
            _ => 4,
        };
        assert_eq!(simplex.len(), want, "{it}");
        assert!(simplex.iter().all(|x| x.is_u64()));
        if status == "found" {
            found += 1;
            // Jacobi types as the catalogue writes them, edges included.
            let id = o["entry"].as_str().unwrap();
            assert_eq!(it["jacobi_type"].as_str().unwrap(), jt[id], "{it}");
        }
    }
    let t = &v["totals"];
    assert_eq!(t["found"].as_u64().unwrap(), found);
    let sum: u64 = ["found", "known_class", "new", "missing", "unchecked", "uncatalogued"]
        .iter()
        .map(|k| t[*k].as_u64().unwrap())
        .sum();
    assert_eq!(sum, items.len() as u64);
    let (_, text, _) = run(&["classify", m, "--random-map", "1", "--catalog", &cat, "-q"]);
    assert!(
        text.contains(&format!("{} neighbourhoods classified (0 without a signature): {found} in the catalogue", t["classified"])),
        "{text}"
    );
}

// ---------- -q and progress on stderr ----------

#[test]
fn witness_check_and_catalog_verify_show_progress_unless_quiet() {
    let d = temp_dir("witness");
    for w in ["E0-4e8fd16375.json", "V4-b9381f931f.json", "V5-3b85609da9.json"] {
        std::fs::copy(root().join("proofs/witnesses").join(w), d.join(w)).unwrap();
    }
    let cat = published();
    let dir = d.to_str().unwrap();
    let (code, out, err) = run(&["witness", "check", "--catalog", &cat, dir]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("witness check: 3/3 witnesses (100%)"), "progress on stderr: {err}");
    assert!(out.contains("3 witnesses re-verified, 0 failed"), "{out}");
    let (code, out, err) = run(&["witness", "check", "--catalog", &cat, dir, "-q", "--json"]);
    assert_eq!(code, 0);
    assert!(err.is_empty(), "-q: {err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["passed"].as_array().unwrap().len(), 3);
    assert_eq!(v["failures"], serde_json::json!([]));

    let small = small_catalogue("verify");
    let s = small.to_str().unwrap();
    let (code, out, err) = run(&["catalog", "verify", s]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with(&format!("file: {s}\nschema version: 2")), "header: {out}");
    assert!(err.contains("catalog verify:") && err.contains("(100%)"), "progress: {err}");
    let (code, out, err) = run(&["catalog", "verify", s, "-q", "--json"]);
    assert_eq!(code, 0);
    assert!(err.is_empty(), "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verified"], true);
    assert!(v["entries"].as_u64().unwrap() > 0);
}

#[test]
fn verify_prints_a_header_and_sorts_degrees_numerically() {
    let (code, out, err) = run(&["verify", "--count", "3", "--seed", "1", "-q"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "{err}");
    assert!(out.starts_with("verify: 3 random meshes, seed 1"), "{out}");
    let lines: Vec<&str> = out.lines().collect();
    let pos = |p: &str| lines.iter().position(|l| l.trim_start().starts_with(p));
    let (n4, n10) = (pos("vertex n=4 ").expect("n=4"), pos("vertex n=10 ").expect("n=10"));
    assert!(n4 < n10, "n=4 before n=10:\n{out}");
}

// ---------- --part ----------

#[test]
fn part_counts_from_one_in_spheres_and_enumerate() {
    let count = |args: &[&str]| -> u64 {
        let (code, out, err) = run(args);
        assert_eq!(code, 0, "{args:?}: {err}");
        out.trim().parse().unwrap()
    };
    let whole = count(&["spheres", "-n", "9", "--count"]);
    let parts: u64 = (1..=3).map(|i| count(&["spheres", "-n", "9", "--count", "--part", &format!("{i}/3")])).sum();
    assert_eq!(parts, whole);
    for cmd in [&["spheres", "-n", "9", "--count"][..], &["enumerate", "--vertex-degree", "4", "-q"][..]] {
        let (code, _, err) = run(&[cmd, &["--part", "0/3"]].concat());
        assert_eq!(code, 2, "{cmd:?} --part 0/3 must be refused: {err}");
        let (_, help, _) = run(&[&cmd[..1], &["--help"]].concat());
        assert!(help.contains("counted from 1"), "{cmd:?} --help says the base");
    }
    let d = temp_dir("part");
    let p = d.join("p.json");
    let (code, _, err) = run(&["enumerate", "--vertex-degree", "5", "--part", "2/2", "-q", "--out", p.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (_, out, _) = run(&["catalog", "summary", p.to_str().unwrap()]);
    assert!(out.contains("part: 2/2 of a split run"), "{out}");
}

// ---------- closed pipes ----------

#[test]
fn a_closed_pipe_ends_quietly_with_status_0() {
    let cat = published();
    let mesh = root().join("fixtures/meshes/S3_600cell.tet");
    let cases: Vec<Vec<&str>> = vec![
        vec!["catalog", "summary", &cat],
        vec!["catalog", "irreducible", &cat],
        vec!["mesh", "info", mesh.to_str().unwrap(), "--json"],
        vec!["spheres", "-n", "11"],
        vec!["show", "V8-95871dc670", "--catalog", &cat],
        vec!["dtp", "count", "--vertices", "7"],
    ];
    for args in cases {
        let mut child = Command::new(BIN)
            .args(&args)
            .current_dir(root())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take()); // the reader goes away before the first line
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?} wrote to stderr: {err}");
    }
}

// ---------- help texts ----------

#[test]
fn help_texts_name_no_rust_identifiers() {
    let (_, top, _) = run(&["--help"]);
    let mut commands: Vec<Vec<String>> = vec![vec![]];
    let names = |help: &str| -> Vec<String> {
        help.split("Commands:")
            .nth(1)
            .map(|s| s.split("Options:").next().unwrap_or(""))
            .unwrap_or("")
            .lines()
            .filter_map(|l| l.split_whitespace().next())
            .filter(|w| *w != "help")
            .map(String::from)
            .collect()
    };
    let mut i = 0;
    for n in names(&top) {
        commands.push(vec![n]);
    }
    while i < commands.len() {
        let cmd = commands[i].clone();
        let args: Vec<&str> = cmd.iter().map(String::as_str).chain(["--help"]).collect();
        let (code, help, _) = run(&args);
        assert_eq!(code, 0, "{args:?}");
        for bad in ["read_mesh", "::", "MeshData", "Vec<", "Option<"] {
            assert!(!help.contains(bad), "{args:?} --help mentions {bad}:\n{help}");
        }
        // No `snake_case` identifiers quoted in the text.
        for quoted in help.split('`').skip(1).step_by(2) {
            assert!(!quoted.contains('_'), "{args:?} --help quotes `{quoted}`");
        }
        if cmd.len() == 1 {
            for sub in names(&help) {
                commands.push(vec![cmd[0].clone(), sub]);
            }
        }
        i += 1;
    }
    assert!(commands.len() > 25, "{} help texts checked", commands.len());
}

// ---------- the default catalogue ----------

#[test]
fn the_default_catalogue_is_found_outside_the_repository() {
    cli_support::published_with_index();
    let d = temp_dir("default-cat");
    let small = small_catalogue("env");
    let s = small.to_str().unwrap();
    let q = ["lookup", "--edge", "2", "--pairing", "0-1,2-3"];
    // $REEBCAT_CATALOG: the small catalogue has no vertex of degree 6.
    let (code, out, err) = run_in(&d, &[("REEBCAT_CATALOG", Some(s))], &q);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("E2-9c1df2e058") && !out.contains("V6-"), "{out}");
    // Without it, from another folder: the complete published catalogue, the split
    // form of the source tree, up to vertex degree 9.
    let (code, out, err) = run_in(&d, &[], &q);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("V6-") && out.contains("V9-"), "{out}");
    // A catalogue in the user's data folder comes first.
    let data = d.join("data");
    let (code, _, err) = run(&["catalog", "split", s, "--out", data.join("reebcat/catalogue").to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (code, out, err) = run_in(&d, &[("XDG_DATA_HOME", data.to_str())], &q);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("E2-9c1df2e058") && !out.contains("V6-"), "{out}");
    // A wrong one is an error that says where it looked.
    let (code, _, err) = run_in(&d, &[("REEBCAT_CATALOG", Some("/nonexistent/cat.json"))], &q);
    assert_eq!(code, 2);
    assert!(err.contains("REEBCAT_CATALOG=/nonexistent/cat.json") && err.contains("catalog/v2/split"), "{err}");
    for cmd in [&["simplify", "E2-9c1df2e058", "--sheet", "R1.0"][..], &["show", "E2-9c1df2e058"][..]] {
        let (code, _, err) = run_in(&d, &[("REEBCAT_CATALOG", Some(s))], cmd);
        assert_eq!(code, 0, "{cmd:?}: {err}");
    }
}

// ---------- meshes: arrays, ties ----------

#[test]
fn mesh_info_lists_arrays_and_classify_names_them_and_its_ties() {
    let d = temp_dir("mesh");
    let m = d.join("m.vtu");
    let ms = m.to_str().unwrap();
    let (code, _, err) = run(&["mesh", "generate", "sphere", "--vertices", "20", "--map", "int", "--out", ms]);
    assert_eq!(code, 0, "{err}");
    let (_, out, _) = run(&["mesh", "info", ms]);
    let line = out.lines().find(|l| l.starts_with("point-data arrays: ")).expect("arrays listed");
    assert!(line.contains("f (") && line.contains("values), g ("), "{out}");
    let v = json(&["mesh", "info", ms, "--json"]);
    assert_eq!(v["point_data"][0]["name"], "f");
    let (code, _, err) = run(&["classify", ms]);
    assert_eq!(code, 2);
    assert!(err.contains(line), "{err}");
    // An integer map with values up to 3 has ties: classify says it broke them.
    let (_, out, _) = run(&["classify", ms, "--fields", "f,g", "-q", "--catalog", &published()]);
    assert!(out.starts_with("note: the map is not generic") && out.contains("broken symbolically"), "{out}");
    let v = json(&["classify", ms, "--fields", "f,g", "-q", "--json", "--catalog", &published()]);
    assert!(!v["ties_broken_symbolically"].as_array().unwrap().is_empty());
}

// ---------- contour trees ----------

#[test]
fn contour_tree_pairs_include_the_essential_pair_and_grids_give_ijk() {
    let raw = root().join("fixtures/scalar/small_8x8x8_u8.raw");
    let r = raw.to_str().unwrap();
    let v = json(&["contour-tree", r, "--grid", "8x8x8", "--dtype", "u8", "--json", "--pairs"]);
    let bytes = std::fs::read(&raw).unwrap();
    let (lo, hi) = (*bytes.iter().min().unwrap() as f64, *bytes.iter().max().unwrap() as f64);
    assert_eq!(v["persistence"]["essential"], serde_json::json!([lo, hi]));
    for n in v["nodes"].as_array().unwrap() {
        let id = n["vertex"].as_u64().unwrap() as usize;
        let ijk = n["ijk"].as_array().unwrap();
        let (i, j, k) = (ijk[0].as_u64().unwrap() as usize, ijk[1].as_u64().unwrap() as usize, ijk[2].as_u64().unwrap() as usize);
        assert_eq!(i + 8 * j + 64 * k, id);
        assert_eq!(n["value"].as_f64().unwrap(), bytes[id] as f64);
    }
    let (_, out, _) = run(&["contour-tree", r, "--grid", "8x8x8", "--dtype", "u8", "--branches", "2"]);
    assert!(out.contains(" at ("), "branches name grid coordinates: {out}");
    let (_, help, _) = run(&["contour-tree", "--help"]);
    assert!(help.contains("TTK") && help.contains("gudhi"), "{help}");
}

// ---------- reebcat show ----------

#[test]
fn show_prints_the_picture_sheets_and_transitions_simplify_takes() {
    let cat = published();
    let id = "V8-95871dc670";
    let (code, out, err) = run(&["show", id, "--catalog", &cat]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with(id));
    let v = json(&["show", id, "--catalog", &cat, "--json"]);
    let names: Vec<&str> = v["sheet_names"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    let total: u64 = v["signature"]["graph"]["regular"].as_array().unwrap().iter().map(|r| r["left"].as_array().unwrap().len() as u64).sum();
    assert_eq!(names.len() as u64, total);
    let sheets_line = out.lines().find(|l| l.starts_with("sheets: ")).unwrap();
    assert_eq!(sheets_line, format!("sheets: {}", names.join(" ")));
    assert_eq!(out.matches("  remove R").count(), v["transitions"].as_array().unwrap().len());
    for n in names.iter().take(6) {
        assert!(out.contains(&format!("-- {n} --")), "the walk draws {n}");
        let (code, _, err) = run(&["simplify", id, "--sheet", n, "--catalog", &cat]);
        assert_eq!(code, 0, "simplify takes {n}: {err}");
    }
    let (code, _, err) = run(&["show", "nope", "--catalog", &cat]);
    assert_eq!(code, 2);
    assert!(err.contains("no entry 'nope'"));
}
