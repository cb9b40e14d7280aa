//! Stable ids and byte-identical output: regenerating, changing the thread count,
//! or splitting the run into parts and merging must all give the same file.

use std::collections::HashSet;

use reebcat::catalog::{build, json, Bounds, Catalogue, Kind};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::signature::{MarkedSignature, RawSignature};

const BOUNDS: Bounds = Bounds {
    vertex_degree: 6,
    edge_degree: 8,
    crossing_type: 3,
    // The boundary kinds too: their work items come after the closed ones, and
    // their ids hash the marked text.
    edge_boundary_type: 4,
    crossing_boundary_points: 10,
    boundary_edge_sides: 0,
    boundary_crossing_points: 0,
    vertex_boundary_degree: 0,
    boundary_vertex_degree: 0,
};

fn cat(part: Option<(u32, u32)>) -> Catalogue {
    run(
        &Config {
            bounds: BOUNDS,
            part,
            force: false,
            method: Default::default(),
        },
        &|_, _| {},
    )
    .expect("enumeration runs")
}

fn with_threads(n: usize) -> String {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap();
    pool.install(|| json::to_json(&cat(None)))
}

#[test]
fn regenerating_gives_identical_ids_and_bytes() {
    let (a, b) = (cat(None), cat(None));
    let ids = |c: &Catalogue| c.entries.iter().map(|e| e.id.clone()).collect::<Vec<_>>();
    assert_eq!(ids(&a), ids(&b));
    assert_eq!(json::to_json(&a), json::to_json(&b));
    // Ids are unique, and derived from (kind, parameters, canonical text) alone.
    let set: HashSet<&String> = a.entries.iter().map(|e| &e.id).collect();
    assert_eq!(set.len(), a.entries.len());
    for e in a.entries.iter().filter(|e| e.kind.is_marked()) {
        let key = build::group_key(e);
        let canon = MarkedSignature::from_text(&e.signature.text).unwrap().canonical().unwrap();
        assert_eq!(canon.to_text(), e.signature.text, "{}: the stored marked text is canonical", e.id);
        assert_eq!(canon.graph, e.signature.graph, "{}", e.id);
        assert_eq!(build::entry_id_of_text(key, &e.signature.text), e.id);
        assert_eq!(build::class_id_of_text(&e.signature.text), e.class);
        assert!(e.id.starts_with("EB") || e.id.starts_with("XB"), "{}", e.id);
    }
    assert!(a.entries.iter().any(|e| e.kind == Kind::EdgeBoundary));
    assert!(a.entries.iter().any(|e| e.kind == Kind::CrossingBoundary));
    for e in a.entries.iter().filter(|e| !e.kind.is_marked()) {
        let key = match e.kind {
            Kind::Edge => (Kind::Edge, e.k.unwrap(), 0),
            Kind::Crossing => (Kind::Crossing, e.k.unwrap(), e.m.unwrap()),
            Kind::Vertex => (Kind::Vertex, e.n.unwrap(), 0),
            _ => unreachable!("marked kinds are checked above"),
        };
        let canon = RawSignature::from_text(&e.signature.text)
            .unwrap()
            .canonical();
        assert_eq!(
            canon, e.signature.graph,
            "{}: the stored graph is canonical",
            e.id
        );
        assert_eq!(build::entry_id(key, &canon), e.id);
        assert_eq!(build::class_id(&canon), e.class);
    }
}

#[test]
fn thread_count_does_not_change_the_file() {
    assert_eq!(with_threads(1), with_threads(2));
}

#[test]
fn three_parts_merged_equal_the_single_run() {
    let parts: Vec<Catalogue> = (1..=3).map(|i| cat(Some((i, 3)))).collect();
    for (i, p) in parts.iter().enumerate() {
        assert_eq!(p.part.as_deref(), Some(format!("{}/3", i + 1).as_str()));
    }
    let merged = build::merge(&parts).unwrap();
    assert_eq!(json::to_json(&merged), json::to_json(&cat(None)));
    // Order of the parts does not matter; a missing part is refused.
    let rev: Vec<Catalogue> = parts.iter().rev().cloned().collect();
    assert_eq!(
        json::to_json(&build::merge(&rev).unwrap()),
        json::to_json(&merged)
    );
    assert!(build::merge(&parts[..2]).is_err());
}
