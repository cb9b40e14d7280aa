//! `reebcat contour-tree` end to end: the raw-volume fixture against brute force,
//! branch output, and the input errors (exit code 2).

use std::process::Command;

use reebcat::scalar::grid::{parse_raw, Dtype, Grid};
use reebcat::scalar::level_set::{count_components, regular_values};
use serde_json::Value;

fn reebcat(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

const FIXTURE: &str = "fixtures/scalar/small_8x8x8_u8.raw";

#[test]
fn raw_fixture_json_matches_level_sets() {
    let (code, out, err) = reebcat(&[
        "contour-tree",
        FIXTURE,
        "--grid",
        "8x8x8",
        "--dtype",
        "u8",
        "--measure",
        "volume",
        "--branches",
        "3",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: Value = serde_json::from_str(&out).unwrap();
    let nodes = j["nodes"].as_array().unwrap();
    let arcs = j["arcs"].as_array().unwrap();
    assert_eq!(nodes.len(), arcs.len() + 1);
    let grid = Grid::new(8, 8, 8).unwrap();
    let f = parse_raw(&std::fs::read(FIXTURE).unwrap(), grid, Dtype::U8, FIXTURE).unwrap();
    let value = |id: &Value| {
        nodes[id.as_u64().unwrap() as usize]["value"]
            .as_f64()
            .unwrap()
    };
    let tets = grid.tets();
    for c in regular_values(&f) {
        let crossing = arcs
            .iter()
            .filter(|a| value(&a["from"]) < c && c < value(&a["to"]))
            .count();
        assert_eq!(crossing, count_components(&tets, &f, c), "level {c}");
    }
    for n in nodes {
        let v = n["vertex"].as_u64().unwrap() as usize;
        assert_eq!(n["value"].as_f64().unwrap(), f[v]);
        assert!(["min", "max", "saddle"].contains(&n["kind"].as_str().unwrap()));
    }
    assert_eq!(j["measure"], "volume");
    let branches = j["branches"].as_array().unwrap();
    let leaves = nodes.iter().filter(|n| n["kind"] != "saddle").count();
    assert_eq!(branches.len() + 1, leaves);
    assert_eq!(j["simplified"]["branches"].as_array().unwrap().len(), 3);
    let sn = j["simplified"]["nodes"].as_array().unwrap().len();
    assert_eq!(j["simplified"]["arcs"].as_array().unwrap().len() + 1, sn);
}

#[test]
fn augmented_json_has_every_vertex() {
    let (code, out, err) = reebcat(&[
        "contour-tree",
        FIXTURE,
        "--grid",
        "8x8x8",
        "--dtype",
        "u8",
        "--augmented",
        "--json",
        "--measure",
        "height",
    ]);
    assert_eq!(code, 0, "{err}");
    let j: Value = serde_json::from_str(&out).unwrap();
    let nodes = j["nodes"].as_array().unwrap();
    let arcs = j["arcs"].as_array().unwrap();
    assert_eq!((nodes.len(), arcs.len()), (512, 511));
    // Regular vertices have exactly one arc up and one down.
    let mut up = vec![0; 512];
    let mut down = vec![0; 512];
    for a in arcs {
        up[a["from"].as_u64().unwrap() as usize] += 1;
        down[a["to"].as_u64().unwrap() as usize] += 1;
    }
    for (v, n) in nodes.iter().enumerate() {
        let want = match (down[v], up[v]) {
            (0, _) => "min",
            (_, 0) => "max",
            (1, 1) => "regular",
            _ => "saddle",
        };
        assert_eq!(n["kind"], want, "vertex {v}");
    }
    let b = &j["branches"].as_array().unwrap()[0];
    assert!(b["arcs"].is_null());
    let ext = b["extremum"].as_u64().unwrap() as usize;
    assert!(["min", "max"].contains(&nodes[ext]["kind"].as_str().unwrap()));
}

#[test]
fn text_summary_and_threshold() {
    let (code, out, err) = reebcat(&[
        "contour-tree",
        FIXTURE,
        "--grid",
        "8x8x8",
        "--dtype",
        "u8",
        "--threshold",
        "50",
        "--timings",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("contour tree:"), "{out}");
    assert!(out.contains("branches by subtree-height"), "{out}");
    assert!(err.contains("hypersweep / CT"), "{err}");
}

#[test]
fn f32_volume_and_pairs() {
    let dir = std::env::temp_dir().join(format!("reebcat-scalar-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("v.raw");
    let grid = Grid::new(5, 4, 3).unwrap();
    let f = reebcat::scalar::grid::synthetic_volume(grid, 7, 4, 0.1);
    let bytes: Vec<u8> = f.iter().flat_map(|&v| (v as f32).to_le_bytes()).collect();
    std::fs::write(&path, &bytes).unwrap();
    let p = path.to_str().unwrap();
    let (code, out, err) = reebcat(&["contour-tree", p, "--grid", "5x4x3", "--json", "--pairs"]);
    assert_eq!(code, 0, "{err}");
    let j: Value = serde_json::from_str(&out).unwrap();
    let mins = j["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|n| n["kind"] == "min")
        .count();
    // One sublevel pair per minimum but the global one.
    assert_eq!(
        j["persistence"]["sublevel"].as_array().unwrap().len(),
        mins - 1
    );
    // NaN sample.
    let mut bad = bytes.clone();
    bad[4..8].copy_from_slice(&f32::NAN.to_le_bytes());
    std::fs::write(&path, &bad).unwrap();
    let (code, _, err) = reebcat(&["contour-tree", p, "--grid", "5x4x3", "--dtype", "f32"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("sample 1 at (x, y, z) = (1, 0, 0) is NaN"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn input_errors_exit_2() {
    let cases: [(&[&str], &str); 6] = [
        (
            &["contour-tree", FIXTURE, "--grid", "8x8x9", "--dtype", "u8"],
            "needs 576 bytes",
        ),
        (
            &["contour-tree", FIXTURE, "--grid", "8x8", "--dtype", "u8"],
            "expected NXxNYxNZ",
        ),
        (
            &["contour-tree", FIXTURE, "--grid", "8x8x8", "--dtype", "i8"],
            "expected one of u8",
        ),
        (
            &[
                "contour-tree",
                "fixtures/scalar/S3_600cell.tet",
                "--field",
                "height",
            ],
            "no point-data field 'height'",
        ),
        (
            &["contour-tree", "fixtures/scalar/S3_600cell.tet"],
            "give --field NAME",
        ),
        (
            &[
                "contour-tree",
                FIXTURE,
                "--grid",
                "8x8x8",
                "--dtype",
                "u8",
                "--measure",
                "size",
            ],
            "expected height, volume",
        ),
    ];
    for (args, msg) in cases {
        let (code, _, err) = reebcat(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(msg), "{args:?}: {err}");
    }
    let (code, _, err) = reebcat(&["contour-tree", "no/such.raw", "--grid", "2x2x2"]);
    assert_eq!(code, 2, "{err}");
}
