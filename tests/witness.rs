//! Witnesses (THEORY §7): the committed witness meshes re-verify against a
//! catalogue enumerated here, independently of the published file, and the check
//! rejects tampered witnesses.

use std::collections::BTreeMap;
use std::path::Path;

use reebcat::catalog::{Bounds, Catalogue, Kind};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::catalog::lookup::Index;
use reebcat::verify::Family;
use reebcat::witness::{check, check_all, load_dir, search, Coverage, Goal, Witness};

fn catalogue() -> Catalogue {
    run(&Config { bounds: Bounds { vertex_degree: 6, edge_degree: 6, crossing_type: 3, edge_boundary_type: 4, crossing_boundary_points: 8, boundary_edge_sides: 8, boundary_crossing_points: 8, vertex_boundary_degree: 5, boundary_vertex_degree: 5 }, part: None, force: false, method: Default::default() }, &|_, _| {})
        .unwrap()
}

fn committed() -> Vec<(String, Witness)> {
    load_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("proofs/witnesses").as_path()).unwrap()
}

#[test]
fn committed_witnesses_reverify() {
    let cat = catalogue();
    let ws = committed();
    assert!(ws.len() >= 50, "only {} witnesses", ws.len());
    let n = ws.len();
    for (file, w) in &ws {
        assert!(file.ends_with(&format!("{}.json", w.entry)), "{file} holds a witness of {}", w.entry);
    }
    let rep = check_all(&Index::new(cat.clone()), ws);
    assert!(rep.failures.is_empty(), "{:?}", rep.failures);
    assert_eq!(rep.passed.len(), n);
    // The coverage table counts what a direct filter of the entries counts.
    let goal = Goal::default();
    let cov = Coverage::new(&cat.entries, &goal, &rep.passed);
    let in_goal = cat.entries.iter().filter(|e| goal.contains(e)).count();
    assert_eq!(cov.rows.values().map(|r| r[0]).sum::<usize>(), in_goal);
    assert_eq!(cov.rows.values().map(|r| r[1]).sum::<usize>() + cov.missing.len(), in_goal);
    let orientable_ok = rep.passed.values().filter(|w| w.orientable && cat.entries.iter().any(|e| e.id == w.entry && e.orientable)).count();
    assert_eq!(cov.rows.values().map(|r| r[3]).sum::<usize>(), orientable_ok);
}

/// The map a witness is checked with is the map its file states: every value of
/// `f` and `g` as read by the library equals, bit for bit, the same token parsed
/// by the standard library's correctly rounded `str::parse` (JSON parsers may
/// round the last digit otherwise, and the check would then verify a neighbouring map).
#[test]
fn witness_values_are_read_exactly() {
    for (file, w) in committed() {
        let text = std::fs::read_to_string(&file).unwrap();
        for (key, values) in [("\"f\":[", &w.f), ("\"g\":[", &w.g)] {
            let start = text.find(key).unwrap() + key.len();
            let list = &text[start..start + text[start..].find(']').unwrap()];
            let tokens: Vec<f64> = list.split(',').map(|t| t.trim().parse::<f64>().unwrap()).collect();
            assert_eq!(tokens.len(), values.len(), "{file}");
            for (a, b) in tokens.iter().zip(values.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "{file}: {a} read as {b}");
            }
        }
    }
}

#[test]
fn tampered_witnesses_fail() {
    let cat = catalogue();
    let m = Index::new(cat.clone());
    let ws = committed();
    // The smallest witness of a closed kind (its mesh must stay closed).
    let kind = |w: &Witness| cat.entries.iter().find(|e| e.id == w.entry).unwrap().kind;
    let (_, w) = ws.iter().filter(|(_, w)| !kind(w).is_marked()).min_by_key(|(_, w)| w.n_tets()).unwrap();
    assert_eq!(check(w, &m), Ok(()));
    let kind = cat.entries.iter().find(|e| e.id == w.entry).unwrap().kind;
    // Another entry of the same kind.
    let other = cat.entries.iter().find(|e| e.kind == kind && e.id != w.entry).unwrap();
    let mut bad = w.clone();
    bad.entry = other.id.clone();
    assert!(check(&bad, &m).is_err());
    // The wrong orientability.
    let mut bad = w.clone();
    bad.orientable = !bad.orientable;
    assert!(check(&bad, &m).unwrap_err().contains("orientable"));
    // A simplex the mesh does not have.
    let mut bad = w.clone();
    bad.simplex = format!("vertex {}", w.n_vertices + 5);
    assert!(check(&bad, &m).is_err());
    // A mesh with a hole.
    let mut bad = w.clone();
    bad.tets.pop();
    assert!(check(&bad, &m).is_err());
}

#[test]
fn search_finds_witnesses_that_pass_the_check() {
    let cat = catalogue();
    let m = Index::new(cat.clone());
    let goal = Goal { vertex_degree: 5, edge_degree: 4, crossing_type: 2, boundary_points: 0, boundary_vertex_degree: 0 };
    let mut found = BTreeMap::new();
    search(&m, &goal, Family::Closed, 24, 7, &mut found, &|_| {}).unwrap();
    assert!(found.len() >= 5, "{:?}", found.keys().collect::<Vec<_>>());
    let kinds: std::collections::BTreeSet<Kind> =
        found.keys().map(|id| cat.entries.iter().find(|e| &e.id == id).unwrap().kind).collect();
    assert_eq!(kinds.len(), 3, "{kinds:?}");
    for w in found.values() {
        let e = cat.entries.iter().find(|e| e.id == w.entry).unwrap();
        assert!(goal.contains(e));
        assert_eq!(check(w, &m), Ok(()), "{}", w.entry);
    }
}

/// Witnesses of the boundary kinds come from meshes with boundary and pass the
/// same check (engine = oracle on every simplex, with marks); moved onto a closed
/// mesh, or with the boundary closed up, they fail.
#[test]
fn boundary_search_finds_witnesses_that_pass_the_check() {
    let cat = catalogue();
    let m = Index::new(cat.clone());
    let goal = Goal { vertex_degree: 0, edge_degree: 0, crossing_type: 0, boundary_points: 8, boundary_vertex_degree: 5 };
    let mut found = BTreeMap::new();
    search(&m, &goal, Family::Boundary, 16, 3, &mut found, &|_| {}).unwrap();
    assert!(!found.is_empty());
    for w in found.values() {
        let e = cat.entries.iter().find(|e| e.id == w.entry).unwrap();
        assert!(goal.contains(e) && e.kind.is_marked(), "{} {:?}", e.id, e.kind);
        assert_eq!(check(w, &m), Ok(()), "{}", w.entry);
    }
    // A closed-kind witness named as a boundary entry fails on the kind rule.
    let kind = |w: &Witness| cat.entries.iter().find(|e| e.id == w.entry).unwrap().kind;
    let closed = committed().into_iter().map(|(_, w)| w).filter(|w| !kind(w).is_marked()).min_by_key(|w| w.n_tets()).unwrap();
    let mut bad = closed.clone();
    bad.entry = found.keys().next().unwrap().clone();
    assert!(check(&bad, &m).unwrap_err().contains("needs a boundary"));
}

#[test]
fn cli_checks_the_committed_witnesses_against_the_published_catalogue() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Three of the committed witnesses (all of them are re-verified by the library
    // test above; the CLI is what is under test here).
    let dir = std::env::temp_dir().join(format!("reebcat-witness-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut ws = committed();
    ws.sort_by_key(|(_, w)| w.n_tets());
    for (file, w) in &ws[..3] {
        std::fs::copy(file, dir.join(format!("{}.json", w.entry))).unwrap();
    }
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(["witness", "check", "--catalog"])
        .arg(root.join("catalog/v2/catalogue.json"))
        .arg(&dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("3 witnesses re-verified, 0 failed"), "{stdout}");
    let published = reebcat::catalog::load(&root.join("catalog/v2/catalogue.json")).unwrap();
    let goal_entries = published.entries.iter().filter(|e| Goal::default().contains(e)).count();
    assert!(stdout.contains(&format!("| **all** | | **{goal_entries}** | **3** |")), "{stdout}");
    // A folder with a broken witness fails with exit 1 and names the file.
    let w = ws[0].1.clone();
    let mut bad = w.clone();
    bad.f.swap(0, 1);
    bad.g.swap(0, 2);
    bad.simplex = "vertex 99999".into();
    std::fs::write(dir.join(format!("{}.json", w.entry)), serde_json::to_string(&bad).unwrap()).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(["witness", "check", "--catalog"])
        .arg(root.join("catalog/v2/catalogue.json"))
        .arg(&dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("FAILED") && stdout.contains(&w.entry), "{stdout}");
    std::fs::remove_dir_all(&dir).ok();
}
