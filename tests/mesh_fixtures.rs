//! Every Regina fixture: `mesh info`'s statistics agree with `INDEX.md` (parsed
//! here: it is the independent reference), and the CLI on good and bad input.

use std::path::{Path, PathBuf};
use std::process::Command;

use reebcat::io::read_mesh;
use reebcat::mesh::MeshStats;

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures")
}

/// Rows of INDEX.md's table: (file, V, T, orientable).
fn index_rows() -> Vec<(String, usize, usize, bool)> {
    let text = std::fs::read_to_string(fixtures().join("meshes/INDEX.md")).unwrap();
    let mut rows = Vec::new();
    for line in text.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        // | file | name | V | T | orientable | H1 |
        if cells.len() < 7 || !cells[1].ends_with(".tet") {
            continue;
        }
        let o = match cells[5] {
            "1" => true,
            "0" => false,
            x => panic!("bad orientable column {x}"),
        };
        rows.push((
            cells[1].to_string(),
            cells[3].parse().unwrap(),
            cells[4].parse().unwrap(),
            o,
        ));
    }
    rows
}

#[test]
fn fixtures_match_the_index() {
    let rows = index_rows();
    assert_eq!(rows.len(), 13, "INDEX.md lists 13 meshes");
    let on_disk = std::fs::read_dir(fixtures().join("meshes"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "tet")
        })
        .count();
    assert_eq!(on_disk, rows.len(), "every .tet file is in the index");
    for (file, v, t, orientable) in rows {
        let m = read_mesh(&fixtures().join("meshes").join(&file))
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        let s = MeshStats::of(&m.complex);
        assert_eq!((s.vertices, s.tetrahedra), (v, t), "{file}");
        assert_eq!(s.orientable, orientable, "{file}: orientability");
        assert!(s.closed, "{file}");
        assert_eq!(s.boundary_triangles, 0, "{file}");
        assert_eq!(
            s.euler_characteristic, 0,
            "{file}: closed 3-manifolds have chi = 0"
        );
        assert_eq!(s.edge_degrees.values().sum::<usize>(), s.edges);
        assert_eq!(s.vertex_degrees.values().sum::<usize>(), s.vertices);
        // Sum of edge degrees = 6 T, sum of vertex degrees = 2 E.
        assert_eq!(
            s.edge_degrees.iter().map(|(d, n)| d * n).sum::<usize>(),
            6 * t,
            "{file}"
        );
        assert_eq!(
            s.vertex_degrees.iter().map(|(d, n)| d * n).sum::<usize>(),
            2 * s.edges,
            "{file}"
        );
    }
}

#[test]
fn thesis_example_has_boundary() {
    let m = read_mesh(&fixtures().join("thesis_fig9_2.rsd")).unwrap();
    let s = MeshStats::of(&m.complex);
    assert!(!s.closed);
    assert_eq!(
        s.boundary_triangles, 12,
        "the 6 faces of the cube, 2 triangles each"
    );
    assert!(s.orientable);
    // A 3-ball: chi = 1. The diagonal 0-7 is in all 6 tetrahedra.
    assert_eq!(s.euler_characteristic, 1);
    assert_eq!(s.edge_degrees.get(&6), Some(&1));
}

fn reebcat() -> Command {
    Command::new(env!("CARGO_BIN_EXE_reebcat"))
}

#[test]
fn cli_mesh_info_on_a_fixture() {
    let out = reebcat()
        .args(["mesh", "info"])
        .arg(fixtures().join("meshes/S2xtS1.tet"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(
        s.contains("vertices: 9") && s.contains("tetrahedra: 27"),
        "{s}"
    );
    assert!(
        s.contains("closed: yes") && s.contains("orientable: no"),
        "{s}"
    );
    let out = reebcat()
        .args(["mesh", "info", "--json"])
        .arg(fixtures().join("thesis_fig9_2.rsd"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["stats"]["boundary_triangles"], 12);
    assert_eq!(
        v["genericity"]["f_ties_on_edges"]["examples"][0],
        serde_json::json!([5, 7])
    );
}

#[test]
fn cli_mesh_info_on_bad_input_exits_2_naming_file_and_line() {
    let dir = std::env::temp_dir().join(format!("reebcat-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.rsd");
    let text = std::fs::read_to_string(fixtures().join("thesis_fig9_2.rsd"))
        .unwrap()
        .replacen("6.5 3.5", "6.5 nan", 1);
    let line = text.lines().position(|l| l == "6.5 nan").unwrap() + 1;
    std::fs::write(&bad, text).unwrap();
    let out = reebcat().args(["mesh", "info"]).arg(&bad).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains(&format!("{}:{line}:", bad.display())) && err.contains("NaN"),
        "{err}"
    );
    // A missing field named by --fields.
    let out = reebcat()
        .args(["mesh", "info", "--fields", "f,h"])
        .arg(fixtures().join("thesis_fig9_2.rsd"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("no point-data field 'h'"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn cli_generate_then_info() {
    let dir = std::env::temp_dir().join(format!("reebcat-gen-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (kind, ext, orientable) in [
        ("twisted", "vtk", false),
        ("untwisted", "vtu", true),
        ("sphere", "rsd", true),
        ("simplex", "tet", true),
    ] {
        let out = dir.join(format!("m.{ext}"));
        let mut cmd = reebcat();
        cmd.args(["mesh", "generate", kind, "--seed", "3", "--out"])
            .arg(&out);
        if ext != "tet" {
            cmd.args(["--map", "int"]);
        }
        assert!(cmd.status().unwrap().success(), "{kind}");
        let m = read_mesh(&out).unwrap();
        let s = MeshStats::of(&m.complex);
        assert!(s.closed && s.orientable == orientable, "{kind}");
        if ext != "tet" {
            assert!(m
                .field("f")
                .unwrap()
                .iter()
                .all(|x| x.fract() == 0.0 && (0.0..=3.0).contains(x)));
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
