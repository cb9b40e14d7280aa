//! The `jacobi` and `fiber-surface` subcommands, run as a user would.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_reebcat"))
}

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/meshes")
        .join(name)
}

#[test]
fn jacobi_json_is_consistent_with_its_counts() {
    let out = bin()
        .args(["jacobi"])
        .arg(fixture("S3_join_C4_C5.tet"))
        .args(["--random-map", "4", "--json", "--signatures"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let types = v["edge_types"].as_array().unwrap();
    let total: u64 = types.iter().map(|t| t["count"].as_u64().unwrap()).sum();
    // The join of a 4-cycle and a 5-cycle has 4 + 5 + 20 = 29 edges.
    assert_eq!(total, 29);
    let jac: u64 = types
        .iter()
        .filter(|t| t["type"] != 1)
        .map(|t| t["count"].as_u64().unwrap())
        .sum();
    assert_eq!(v["jacobi_edges"].as_u64().unwrap(), jac);
    for s in v["singular_vertices"].as_array().unwrap() {
        // One Jacobi region per entry of the vertex Jacobi type, one regular region before each.
        let t = s["jacobi_type"].as_array().unwrap().len();
        assert_eq!(s["jacobi_region_nodes"].as_array().unwrap().len(), t);
        assert_eq!(s["regular_region_nodes"].as_array().unwrap().len(), t);
    }
}

#[test]
fn jacobi_input_errors_exit_with_code_2() {
    let out = bin()
        .args(["jacobi"])
        .arg(fixture("RP3.tet"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--random-map"));
    let out = bin()
        .args(["jacobi"])
        .arg(fixture("RP3.tet"))
        .args(["--fields", "f,g"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no point-data field 'f'"));
}

#[test]
fn fiber_surface_writes_closed_obj_and_vtk() {
    let dir = std::env::temp_dir().join(format!("reebcat-fs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for ext in ["obj", "vtk"] {
        let path = dir.join(format!("s.{ext}"));
        let out = bin()
            .args(["fiber-surface"])
            .arg(fixture("L3_1.tet"))
            .args([
                "--random-map",
                "9",
                "--polygon",
                "100,100 900,150 500,900",
                "--out",
            ])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(String::from_utf8_lossy(&out.stdout).contains(", closed,"));
        let text = std::fs::read_to_string(&path).unwrap();
        // Count triangles and check every edge is used twice, from the file alone.
        let tris: Vec<Vec<usize>> = if ext == "obj" {
            text.lines()
                .filter(|l| l.starts_with("f "))
                .map(|l| {
                    l[2..]
                        .split_whitespace()
                        .map(|x| x.parse().unwrap())
                        .collect()
                })
                .collect()
        } else {
            let start = text
                .lines()
                .position(|l| l.starts_with("CELLS "))
                .unwrap();
            let n: usize = text.lines().nth(start).unwrap().split_whitespace().nth(1).unwrap().parse().unwrap();
            text.lines()
                .skip(start + 1)
                .take(n)
                .map(|l| {
                    l.split_whitespace()
                        .skip(1)
                        .map(|x| x.parse().unwrap())
                        .collect()
                })
                .collect()
        };
        assert!(!tris.is_empty());
        let mut edges = std::collections::HashMap::new();
        for t in &tris {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        assert!(edges.values().all(|&c| c == 2), "{ext}");
    }
    let out = bin()
        .args(["fiber-surface"])
        .arg(fixture("L3_1.tet"))
        .args(["--random-map", "9", "--polygon", "1,1 2,2", "--out"])
        .arg(dir.join("x.obj"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).ok();
}
