//! The split form (manifest + gzip'd shards, docs/CATALOG.md): a round trip gives the
//! catalogue back exactly, every damaged shard is refused, a partial load holds
//! exactly the selected shards, and `catalog extend` joins a higher vertex degree.

use reebcat::catalog::build::{enumerate as run, extend};
use reebcat::catalog::{load, shards, Bounds, Catalogue, Entry, Kind};
use reebcat::enumerate::Config;

fn catalogue(vertex_degree: u32, edge_degree: u32, crossing_type: u32) -> Catalogue {
    let bounds = Bounds { vertex_degree, edge_degree, crossing_type, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 };
    run(&Config { bounds, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap()
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-shards-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn split_round_trips_and_refuses_damage() {
    let cat = catalogue(6, 6, 3);
    let dir = temp_dir("round");
    let m = shards::split(&cat, &dir).unwrap();
    let files: Vec<&str> = m.shards.iter().map(|s| s.file.as_str()).collect();
    assert_eq!(files, ["edges.json.gz", "crossings.json.gz", "vertices-4.json.gz", "vertices-5.json.gz", "vertices-6.json.gz"]);
    assert_eq!(m.shards.iter().map(|s| s.entries).sum::<u64>(), cat.entries.len() as u64);
    // Whole: the manifest and its folder both load to the same catalogue.
    assert_eq!(load(&dir.join("manifest.json")).unwrap(), cat);
    assert_eq!(load(&dir).unwrap(), cat);
    // Partial: exactly the entries of the chosen shard.
    let (part, complete) = shards::load(&dir, &|k, d| k == Kind::Vertex && d == Some(5)).unwrap();
    assert!(!complete);
    let want: Vec<_> = cat.entries.iter().filter(|e| e.kind == Kind::Vertex && e.n == Some(5)).cloned().collect();
    assert_eq!(part.entries, want);
    // A flipped byte in a shard is caught by its hash.
    let shard = dir.join("vertices-5.json.gz");
    let mut bytes = std::fs::read(&shard).unwrap();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 1;
    std::fs::write(&shard, &bytes).unwrap();
    let err = load(&dir).unwrap_err().to_string();
    assert!(err.contains("vertices-5.json.gz") && err.contains("SHA-256"), "{err}");
    // A shard listed in the manifest but missing is an error naming it.
    std::fs::remove_file(&shard).unwrap();
    assert!(load(&dir).unwrap_err().to_string().contains("vertices-5.json.gz"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn extend_joins_a_higher_degree_as_one_run_would() {
    let base = catalogue(6, 6, 3);
    let higher = catalogue(7, 0, 0);
    let joined = extend(&base, &higher).unwrap();
    let single = catalogue(7, 6, 3);
    let strip = |c: &Catalogue| {
        c.entries.iter().map(|e| (e.id.clone(), e.name.clone(), e.multiplicity, e.transitions.clone())).collect::<Vec<_>>()
    };
    assert_eq!(strip(&joined), strip(&single));
    assert_eq!(joined.certificates, single.certificates);
    assert_eq!(joined.bounds, single.bounds);
    // A base that disagrees on a shared degree is refused.
    let mut altered = higher.clone();
    let e = altered.entries.iter_mut().find(|e| e.kind == Kind::Vertex && e.n == Some(5)).unwrap();
    e.multiplicity.orientable += 1;
    assert!(extend(&base, &altered).is_err());
}

/// The kinds of `∂M` and the vertices reaching it, enumerated on their own and
/// joined to a closed catalogue by `extend`, give the catalogue of one run with
/// all the bounds, byte for byte (same content hash), and the base's entries
/// keep their ids and data.
#[test]
fn extend_joins_the_kinds_of_the_boundary_as_one_run_would() {
    let bounds = |v, e, x, be, bx, vb, bv| Bounds {
        vertex_degree: v,
        edge_degree: e,
        crossing_type: x,
        edge_boundary_type: 3,
        crossing_boundary_points: 8,
        boundary_edge_sides: be,
        boundary_crossing_points: bx,
        vertex_boundary_degree: vb,
        boundary_vertex_degree: bv,
    };
    let cat = |b| reebcat::catalog::build::enumerate(&Config { bounds: b, part: None, force: true, method: Default::default() }, &|_, _| {}).unwrap();
    let base = cat(bounds(6, 6, 3, 0, 0, 0, 0));
    let new = cat(bounds(4, 0, 0, 6, 6, 6, 5));
    let joined = extend(&base, &new).unwrap();
    let single = cat(bounds(6, 6, 3, 6, 6, 6, 5));
    assert_eq!(joined, single);
    for e in &base.entries {
        let x = joined.entries.iter().find(|x| x.id == e.id).unwrap_or_else(|| panic!("{}", e.id));
        if e.kind.is_marked() {
            // A marked entry's transitions may gain results among the new kinds
            // (proofs/simplification.md: results of every kind); all else is kept.
            assert_eq!(Entry { transitions: vec![], ..x.clone() }, Entry { transitions: vec![], ..e.clone() }, "{}", e.id);
            for (a, b) in e.transitions.iter().zip(&x.transitions) {
                assert!(a.result.iter().all(|id| b.result.contains(id)) && a.regular == b.regular, "{}", e.id);
            }
        } else {
            assert_eq!(x, e, "{}", e.id);
        }
    }
    // Nothing beyond the base: refused.
    assert!(extend(&single, &new).is_err());
}
