//! The engine against the geometric oracle on whole meshes (THEORY §7), at CI size:
//! `reebcat verify` runs the same comparison over many more meshes.

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::neighbourhood::{survey, VertexNeighbourhood};
use reebcat::bivariate::outer::Partner;
use reebcat::catalog::Bounds;
use reebcat::enumerate::shortcut::shortcut_signature;
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::fiber::star::StarFiber;
use reebcat::catalog::lookup::Index;
use reebcat::verify::{nth_mesh, verify_mesh};

#[test]
fn engine_agrees_with_walk_fibers_and_catalogue_is_complete() {
    let cat = run(
        &Config { bounds: Bounds { vertex_degree: 7, edge_degree: 8, crossing_type: 3, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 }, part: None, force: false, method: Default::default() },
        &|_, _| {},
    )
    .unwrap();
    let m = Index::new(cat);
    let mut checked = 0;
    let mut kinds = [0u64; 3];
    for i in [0u64, 1, 3, 4, 5, 6, 7, 8, 9, 11] {
        let (name, cx, map) = nth_mesh(1, i).unwrap();
        let r = verify_mesh(&cx, &map, Some(&m)).unwrap();
        assert!(r.disagreements.is_empty(), "{name}: {:?}", r.disagreements);
        assert!(r.not_in_catalogue.is_empty(), "{name}: {:?}", r.not_in_catalogue);
        checked += r.checked();
        kinds[0] += r.vertices;
        kinds[1] += r.edges;
        kinds[2] += r.crossings;
    }
    assert!(checked > 300, "only {checked} neighbourhoods");
    assert!(kinds.iter().all(|&k| k > 10), "{kinds:?}");
}

/// The comparison can fail: the thesis's shortcut for Jacobi regions, fed the same
/// local data and observed outer pairings, disagrees with the walk fibers on some
/// vertices of these meshes (and the reference rule on none, by the test above).
#[test]
fn the_oracle_detects_the_shortcut() {
    let mut disagreements = 0;
    for (v, o) in singular_vertices(&[0, 1, 5, 6]) {
        let sf = StarFiber::new(&v.local.sphere, &v.local.dtp);
        let short = shortcut_signature(&sf, &o).unwrap();
        if short.canonical() != v.signature.canonical() {
            disagreements += 1;
        }
    }
    assert!(disagreements > 0);
}

/// The singular vertices of meshes `nth_mesh(1, i)` whose outer fiber is closed,
/// with their outer pairings.
fn singular_vertices(meshes: &[u64]) -> Vec<(VertexNeighbourhood, Vec<u8>)> {
    let mut out = Vec::new();
    for &i in meshes {
        let (_, cx, map) = nth_mesh(1, i).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        for v in survey(&mesh).unwrap().vertices {
            let o: Option<Vec<u8>> =
                v.outer.partner.iter().map(|p| match p { Partner::Exit(j) => Some(*j as u8), _ => None }).collect();
            if let Some(o) = o {
                out.push((v, o));
            }
        }
    }
    out
}

/// The comparison sees the singular mark (THEORY §4.5): with the engine's mark
/// moved to another node of a Jacobi region, its prediction disagrees with the
/// walk fibers on some neighbourhoods of these meshes, and the marks the walk
/// fibers give satisfy the passing-node rule everywhere.
#[test]
fn a_moved_singular_mark_is_a_disagreement() {
    use reebcat::predict::{predict, LocalData};
    let (mut moved, mut multi) = (0, 0);
    for (v, o) in singular_vertices(&[0, 1, 5, 6, 8, 9]) {
        v.signature.check_passing_nodes().unwrap();
        let local = LocalData::Vertex { sphere: &v.local.sphere, dtp: &v.local.dtp };
        let engine = predict(&local, &o).unwrap().graph().unwrap().clone();
        assert_eq!(engine.canonical(), v.signature.canonical());
        for (j, region) in engine.jacobi.iter().enumerate() {
            if region.nodes < 2 {
                continue;
            }
            multi += 1;
            let wrong = engine.with_singular(j, (region.singular + 1) % region.nodes);
            if wrong.canonical() != v.signature.canonical() {
                moved += 1;
            }
        }
    }
    assert!(multi > 0 && moved > 0, "{moved} of {multi} moved marks detected");
}
