//! The fast census (`classify`: Jacobi set, angular local data, outer pairings by
//! walking the fiber arcs) against the reference
//! (`classify_reference`: whole-mesh fibers, as `survey` reads them), and walked outer pairings against
//! `bivariate::outer`'s union-find over the whole fiber — on random closed meshes
//! (`verify::nth_mesh`) and on Freudenthal boxes, which have boundary.

mod cli_support;

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::JacobiSet;
use reebcat::bivariate::outer::{crossing_outer, edge_outer, vertex_outer, Partner};
use reebcat::bivariate::outer_walk::{
    crossing_outer_walked, edge_outer_walked, vertex_outer_walked,
};
use reebcat::classify::{classify, classify_reference, Census, Outcome};
use reebcat::generate::{freudenthal_box, random_map, MapKind, Rng};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;

use rayon::prelude::*;

/// Totals over the meshes compared, to check that the comparison saw something.
#[derive(Default, Debug)]
struct Seen {
    meshes: usize,
    both_failed: usize,
    items: usize,
    reaching_boundary: usize,
    separated: u64,
    pairings: usize,
}

fn compare(name: &str, cx: &Complex, map: &BivariateMap, seen: &mut Seen) {
    let fast = classify(cx, map, None);
    let slow = classify_reference(cx, map, None);
    seen.meshes += 1;
    match (fast, slow) {
        (Ok(f), Ok(s)) => {
            assert_census_eq(name, &f, &s);
            seen.items += f.items.len();
            seen.reaching_boundary += f
                .items
                .iter()
                .filter(|i| i.boundary_signature.is_some())
                .count();
            seen.separated += f.separated_crossings;
        }
        (Err(_), Err(_)) => seen.both_failed += 1,
        (f, s) => panic!(
            "{name}: fast {:?} but reference {:?}",
            f.map(|c| c.items.len()),
            s.map(|c| c.items.len())
        ),
    }
}

fn assert_census_eq(name: &str, f: &Census, s: &Census) {
    assert_eq!(f.items.len(), s.items.len(), "{name}: item counts");
    for (a, b) in f.items.iter().zip(&s.items) {
        assert_eq!(a, b, "{name}");
    }
    assert_eq!(f, s, "{name}: totals");
}

/// Every interior vertex (singular or not), Jacobi edge and crossing: the walked
/// outer pairing equals the whole-fiber one, field for field.
fn compare_pairings(name: &str, cx: &Complex, map: &BivariateMap, seen: &mut Seen) {
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let js = JacobiSet::new(&mesh);
    for v in (0..cx.n_vertices() as u32).filter(|&v| !cx.is_boundary_vertex(v)) {
        match (vertex_outer_walked(&mesh, v), vertex_outer(&mesh, v)) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{name}: vertex {v}"),
            (Err(_), Err(_)) => {}
            (a, b) => panic!("{name}: vertex {v}: walked {a:?}, whole fiber {b:?}"),
        }
        seen.pairings += 1;
    }
    let jac = js.jacobi_edges();
    for &e in &jac {
        match (
            edge_outer_walked(&mesh, &js.edges[e as usize]),
            edge_outer(&mesh, e),
        ) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{name}: edge {e}"),
            (Err(_), Err(_)) => {}
            (a, b) => panic!("{name}: edge {e}: walked {a:?}, whole fiber {b:?}"),
        }
        seen.pairings += 1;
    }
    for c in reebcat::bivariate::crossing::crossings(&mesh, &jac) {
        let (t1, t2) = (&js.edges[c.e1 as usize], &js.edges[c.e2 as usize]);
        match (
            crossing_outer_walked(&mesh, &c, t1, t2),
            crossing_outer(&mesh, &c),
        ) {
            (Ok(a), Ok(b)) => assert_eq!(a, b, "{name}: {c:?}"),
            (Err(_), Err(_)) => {}
            (a, b) => panic!("{name}: {c:?}: walked {a:?}, whole fiber {b:?}"),
        }
        seen.pairings += 1;
    }
}

/// Runs `compare` (and every `pairings_every`-th mesh `compare_pairings`) on the
/// meshes in parallel; the totals are summed.
fn run_all(meshes: Vec<(String, Complex, BivariateMap)>, pairings_every: usize) -> Seen {
    let parts: Vec<Seen> = meshes
        .par_iter()
        .enumerate()
        .map(|(i, (name, cx, map))| {
            let mut seen = Seen::default();
            compare(name, cx, map, &mut seen);
            if i % pairings_every == 0 {
                compare_pairings(name, cx, map, &mut seen);
            }
            seen
        })
        .collect();
    let mut t = Seen::default();
    for s in parts {
        t.meshes += s.meshes;
        t.both_failed += s.both_failed;
        t.items += s.items;
        t.reaching_boundary += s.reaching_boundary;
        t.separated += s.separated;
        t.pairings += s.pairings;
    }
    t
}

#[test]
fn fast_census_equals_the_reference_census_on_random_closed_meshes() {
    // The reference costs one whole-mesh fiber per simplex, and the crossing
    // probes of tie-rich integer maps need the polynomial expansion often: the
    // meshes of fewer than 60 tetrahedra among the first 600 keep this test short.
    let meshes: Vec<_> = (0..600)
        .map(|i| reebcat::verify::nth_mesh(11, i).unwrap())
        .filter(|(_, cx, _)| cx.n_tets() < 60)
        .collect();
    assert!(meshes.len() >= 150, "{}", meshes.len());
    let seen = run_all(meshes, 4);
    assert!(
        seen.items > 3000 && seen.separated > 0 && seen.pairings > 1000,
        "{seen:?}"
    );
    assert!(seen.both_failed * 10 < seen.meshes, "{seen:?}");
}

#[test]
fn fast_census_equals_the_reference_census_on_boxes_with_boundary() {
    let mut rng = Rng::new(7);
    let meshes: Vec<_> = (0..50)
        .map(|i| {
            let dims = [2 + rng.below(2), 2 + rng.below(2), 1 + rng.below(2)];
            let raw = freudenthal_box(dims[0], dims[1], dims[2]).unwrap();
            let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
            let kind = if i % 3 == 0 {
                MapKind::Float
            } else {
                MapKind::Int {
                    max: 2 + rng.below(5) as u32,
                }
            };
            let (f, g) = random_map(cx.n_vertices(), kind, rng.next_u64());
            let map = BivariateMap::from_fields(&f, &g).unwrap();
            (format!("box {dims:?} #{i} ({kind:?})"), cx, map)
        })
        .collect();
    let seen = run_all(meshes, 3);
    assert!(
        seen.items > 100 && seen.reaching_boundary > 10 && seen.pairings > 100,
        "{seen:?}"
    );
    assert!(seen.both_failed * 10 < seen.meshes, "{seen:?}");
}

#[test]
fn a_box_lists_what_reaches_the_boundary_and_counts_boundary_simplices() {
    // Independent counts: the boundary of a Freudenthal box of a x b x c cubes has
    // 2(ab + bc + ca) squares, each cut into 2 triangles; its vertices and edges
    // follow from Euler (a 2-sphere: V - E + F = 2, 3F = 2E).
    let (a, b, c) = (4usize, 3, 3);
    let raw = freudenthal_box(a, b, c).unwrap();
    let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
    let faces = 4 * (a * b + b * c + c * a);
    let edges = 3 * faces / 2;
    let vertices = 2 + edges - faces;
    let (f, g) = random_map(cx.n_vertices(), MapKind::Float, 5);
    let map = BivariateMap::from_fields(&f, &g).unwrap();
    let census = classify(&cx, &map, None).unwrap();
    assert_eq!(census.boundary_simplices as usize, vertices + edges);
    // Every item has a signature; those meeting ∂M a marked one too.
    assert!(census.items.iter().all(|i| !i.signature.is_empty()));
    let reach: Vec<_> = census.items.iter().filter(|i| i.boundary_signature.is_some()).collect();
    assert!(!reach.is_empty());
    // Each marked simplex lies in ∂M, or is interior and some arc from it really
    // ends on the boundary (the whole-fiber reader, not the walk classify uses).
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let mut kinds = std::collections::BTreeSet::new();
    for it in &reach {
        kinds.insert(it.kind.as_str());
        let words: Vec<&str> = it.simplex.split_whitespace().collect();
        if words[0] == "vertex" {
            let v: u32 = words[1].parse().unwrap();
            assert_eq!(cx.is_boundary_vertex(v), it.kind.as_str() == "boundary_vertex", "{}", it.simplex);
            if !cx.is_boundary_vertex(v) {
                assert!(vertex_outer(&mesh, v).unwrap().partner.contains(&Partner::Boundary));
            }
        } else if words[0] == "edge" {
            let (x, y) = words[1].split_once('-').unwrap();
            let e = cx.edge_id(x.parse().unwrap(), y.parse().unwrap()).unwrap();
            assert_eq!(cx.is_boundary_edge(e), it.kind.as_str() == "boundary_edge", "{}", it.simplex);
            if !cx.is_boundary_edge(e) {
                assert!(edge_outer(&mesh, e as u32).unwrap().partner.contains(&Partner::Boundary));
            }
        }
    }
    // A float map on a box meets the boundary at simplices of ∂M and inside.
    assert!(kinds.contains("boundary_vertex") && kinds.contains("boundary_edge") && kinds.contains("edge_boundary"), "{kinds:?}");
    let json = serde_json::to_string(&census).unwrap();
    assert!(!json.contains("reaches_boundary"));
}

#[test]
fn the_cli_lists_neighbourhoods_that_reach_the_boundary() {
    cli_support::published_with_index();
    let bin = env!("CARGO_BIN_EXE_reebcat");
    let dir = std::env::temp_dir().join(format!("reebcat-classify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mesh = dir.join("box.vtu");
    let run = |args: &[&str]| {
        let out = std::process::Command::new(bin).args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let m = mesh.to_str().unwrap();
    run(&[
        "mesh", "generate", "grid", "--dims", "3,3,2", "--map", "float", "--seed", "2", "--out", m,
    ]);
    let json: serde_json::Value =
        serde_json::from_str(&run(&["classify", m, "--fields", "f,g", "--json"])).unwrap();
    let items = json["items"].as_array().unwrap();
    // Edges and crossings reaching the boundary are classified by their marked
    // signature (the published catalogue's boundary kinds); vertices reach it.
    let marked = items.iter().filter(|i| i["boundary_signature"].is_string()).count() as u64;
    assert!(marked > 0);
    assert_eq!(json["totals"]["marked"].as_u64().unwrap(), marked);
    assert!(items
        .iter()
        .filter(|i| i["boundary_signature"].is_string())
        .all(|i| i["outcome"]["status"] != "missing" && i["signature"].is_string()));
    // The default catalogue is the complete published one (the split form): it
    // catalogues every kind, so nothing is "uncatalogued" (issue 26, item 2).
    assert_eq!(json["totals"]["uncatalogued"].as_u64().unwrap(), 0);
    assert!(items.iter().all(|i| i["outcome"]["status"] != "uncatalogued"));
    let reach: Vec<_> = items.iter().filter(|i| i["kind"] == "boundary_vertex").collect();
    assert!(!reach.is_empty());
    // Boundary of a 3 x 3 x 2 box: 4(9 + 6 + 6) = 84 triangles, 126 edges, 44 vertices.
    assert_eq!(json["totals"]["boundary_simplices"].as_u64().unwrap(), 126 + 44);
    let text = run(&["classify", m, "--fields", "f,g"]);
    // `simplex` is the list of vertex ids; the text names it `vertex v`.
    // The first vertex of the boundary is listed by name and kind.
    if let Some(r) = reach.iter().find(|r| r["kind"] == "boundary_vertex") {
        let v = r["simplex"][0].as_u64().unwrap();
        assert!(text.contains(&format!("BOUNDARY vertex {v} (boundary_vertex ")), "{text}");
    }
    assert!(text.contains("(0 without a signature)"), "{text}");
    assert!(text.contains(&format!("{marked} classified by their marked signature")), "{text}");
    let ids = run(&["classify", m, "--fields", "f,g", "--ids"]);
    assert_eq!(ids.matches("Uncatalogued").count(), 0);
    std::fs::remove_dir_all(&dir).ok();
}

/// Beyond the catalogue's bounds, `classify` names the class when some entry of
/// another degree or kind has it, and says "new" only when none has: checked
/// against a direct scan of the entries, on the census torus T³ whose vertices
/// have degrees up to 14, against a catalogue of vertex degree ≤ 6.
#[test]
fn known_classes_beyond_the_bounds_are_named() {
    use reebcat::catalog::build::enumerate;
    use reebcat::catalog::lookup::Index;
    use reebcat::catalog::Bounds;
    use reebcat::enumerate::Config;
    let cat = enumerate(
        &Config { bounds: Bounds { vertex_degree: 6, edge_degree: 6, crossing_type: 3, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 }, part: None, force: false, method: Default::default() },
        &|_, _| {},
    )
    .unwrap();
    let index = Index::new(cat.clone());
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/meshes/T3.tet")).unwrap();
    let cx = reebcat::io::tet::parse_tet(&text, "T3").unwrap().complex;
    let (mut known, mut new) = (0, 0);
    for seed in 1..=4 {
        let map = reebcat::generate::random_integer_map(cx.n_vertices(), seed, 1000);
        let census = classify(&cx, &map, Some(&index)).unwrap();
        for it in &census.items {
            let same: Vec<&str> =
                cat.entries.iter().filter(|e| e.signature.text == it.signature).map(|e| e.id.as_str()).collect();
            match &it.outcome {
                Outcome::KnownClass { class, entries } => {
                    known += 1;
                    assert_eq!(entries, &same, "{}", it.simplex);
                    assert!(cat.entries.iter().any(|e| &e.class == class && e.signature.text == it.signature));
                }
                Outcome::New => {
                    new += 1;
                    assert!(same.is_empty(), "{} is called new but is {same:?}", it.simplex);
                }
                Outcome::Found(id) => assert!(same.contains(&id.as_str())),
                other => panic!("{}: {other:?}", it.simplex),
            }
        }
    }
    assert!(known > 0 && new > 0, "{known} known, {new} new");
}
