//! The global Reeb space (THEORY §9.3) against independent computations:
//!
//! * **local = global**: the walk read off the computed sheets round every
//!   singular point has the canonical signature graph that `classify` names there
//!   (the engine's prediction from the local data and the outer pairing, a code
//!   path that shares nothing with the arrangement, the face fibers or the gluing);
//!   and every singular vertex and crossing of the census is a singular point or,
//!   for an interior vertex, one whose graph is an edge's;
//! * **areas**: the telescoped boundary sum of each sheet's area
//!   (`reeb_space::sheet_records`) equals the plain shoelace sum over the faces it
//!   covers, and the faces' areas sum to zero (the unbounded face is minus the rest);
//! * **the arrangement**: Euler's formula (checked on every build), and the faces'
//!   sample probes see exactly the triangles whose closed image contains them.
//!
//! On random closed meshes (`verify::nth_mesh`: bistellar spheres, sphere bundles,
//! census manifolds, integer and float maps with ties) and meshes with boundary
//! (`verify::nth_boundary_mesh`: boxes, balls, solid tori), and the closed fixtures.

mod cli_support;

use num_traits::{Signed, Zero};
use reebcat::bivariate::exact::Rational;
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::classify::classify;
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::reeb_space::arrangement::Arrangement;
use reebcat::reeb_space::sheets::{face_fibers, glue};
use reebcat::reeb_space::{reeb_space, reeb_space_by, to_json, Method};

/// The binary, run from the source tree, whose default catalogue (the published
/// split form) has its index ([`cli_support::published_with_index`]).
fn reebcat() -> std::process::Command {
    cli_support::published_with_index();
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_reebcat"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

fn fixture(name: &str) -> Complex {
    let path = format!("{}/fixtures/meshes/{name}.tet", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    reebcat::io::tet::parse_tet(&text, &path).unwrap().complex
}

fn temp_dir(what: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Largest mesh (in edges) of the random ones: the definition's arrangement has
/// up to `E²` faces, each with an O(T) fiber.
const MAX_EDGES: usize = 160;

/// Largest arrangement whose face areas are summed one by one.
const MAX_FACES_FOR_AREAS: usize = 600;

/// Runs every check on one mesh; returns the number of singular points checked.
fn check(name: &str, cx: &Complex, map: &BivariateMap) -> usize {
    let census = classify(cx, map, None).unwrap_or_else(|e| panic!("{name}: classify: {e}"));
    let fast = reeb_space(cx, map, &census).unwrap_or_else(|e| panic!("{name}: reeb space: {e}"));
    let rs = reeb_space_by(cx, map, &census, Method::Definition).unwrap_or_else(|e| panic!("{name}: definition: {e}"));
    // The traversal's object is the definition's: the same sheets (by area and
    // fibers), points (by simplex and walk graph), curves (by edges).
    let key = |r: &reebcat::reeb_space::ReebSpace| {
        let mut sheets: Vec<String> = r.sheets.iter().map(|s| format!("{} {:?}", s.area, s.fibers)).collect();
        sheets.sort();
        let points: Vec<(String, String)> = r.points.iter().map(|p| (p.item.simplex.clone(), p.local_signature.clone())).collect();
        let mut curves: Vec<(Vec<u32>, usize, usize)> = r.curves.iter().map(|c| (c.edges.clone(), c.sheets.len(), c.ends.len())).collect();
        curves.sort();
        (sheets, points, curves)
    };
    assert_eq!(key(&fast), key(&rs), "{name}: the traversal and the definition differ");
    for p in fast.points.iter().chain(&rs.points) {
        assert_eq!(
            p.local_signature, p.item.signature,
            "{name}: {} — the Reeb space reads {}, classify names {}",
            p.item.simplex, p.local_signature, p.item.signature
        );
    }
    // Every census vertex and crossing is a point, or an interior vertex passed
    // by its Jacobi curve (edge-like: two Jacobi regions of one label).
    let points: std::collections::BTreeSet<&str> = rs.points.iter().map(|p| p.item.simplex.as_str()).collect();
    for it in &census.items {
        if it.simplex.starts_with("edge") || points.contains(it.simplex.as_str()) {
            continue;
        }
        let g = reebcat::signature::RawSignature::from_text(&it.signature).unwrap();
        assert!(
            it.kind == reebcat::catalog::Kind::Vertex && g.m() == 2 && g.jacobi[0].label == g.jacobi[1].label,
            "{name}: {} ({}) is no singular point of the Reeb space",
            it.simplex,
            it.signature
        );
    }
    // Curves end at points that list them back.
    for c in &rs.curves {
        for &p in &c.ends {
            assert!(rs.points[p as usize].curves.contains(&c.id), "{name}: curve {} / point {p}", c.id);
        }
        assert!(!c.sheets.is_empty() || c.label == 0, "{name}: curve {} has no sheet attached", c.id);
    }
    // Areas: the telescoped sums against the plain face sums (rational sums over
    // every face: kept to small arrangements, where they take milliseconds).
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
    let arr = Arrangement::new(&mesh, &all).unwrap();
    let fibers = face_fibers(&mesh, &arr).unwrap();
    let glued = glue(&mesh, &arr, &fibers).unwrap();
    assert_eq!(glued.n_sheets, rs.sheets.len(), "{name}: sheet count");
    if arr.n_faces() > MAX_FACES_FOR_AREAS {
        return rs.points.len();
    }
    let mut plain = vec![Rational::zero(); glued.n_sheets];
    let mut total = Rational::zero();
    for f in 0..arr.n_faces() as u32 {
        let a = arr.face_area(mesh.exact(), f);
        for c in 0..fibers[f as usize].len() {
            plain[glued.of(f, c) as usize] += &a;
        }
        if fibers[f as usize].is_empty() {
            continue;
        }
        // Zero where ties make the face degenerate in the limit (integer maps).
        assert!(a >= Rational::zero(), "{name}: face {f} has a fiber and area {a}");
        total += a;
    }
    for (s, want) in rs.sheets.iter().zip(&plain) {
        assert_eq!(&s.area, want, "{name}: area of sheet {}", s.id);
        assert!(s.faces > 0 && s.area >= Rational::zero(), "{name}: sheet {}", s.id);
    }
    let sum: Rational = (0..arr.n_faces() as u32).map(|f| arr.face_area(mesh.exact(), f)).sum();
    assert!(sum.is_zero(), "{name}: face areas sum to {sum}");
    assert!(total > Rational::zero() || rs.sheets.is_empty(), "{name}: image area");
    // The JSON lists what the object holds.
    let v = to_json(&rs);
    assert_eq!(v["totals"]["sheets"], rs.sheets.len());
    assert_eq!(v["totals"]["local_equals_global"], rs.points.len());
    rs.points.len()
}

/// [`check`] on the first 120 meshes of a generator (small enough for the
/// definition): singular points checked, and of them those meeting `∂M`.
fn check_all(nth: fn(u64, u64) -> reebcat::Result<reebcat::verify::NamedMesh>) -> (usize, usize) {
    let (mut points, mut boundary) = (0, 0);
    for i in 0..120 {
        let (name, cx, map) = nth(24, i).unwrap();
        if cx.n_edges() > MAX_EDGES {
            continue;
        }
        points += check(&name, &cx, &map);
        let census = classify(&cx, &map, None).unwrap();
        boundary += census.items.iter().filter(|it| it.boundary_signature.is_some()).count();
    }
    (points, boundary)
}

#[test]
fn local_equals_global_on_random_closed_meshes() {
    let (points, _) = check_all(reebcat::verify::nth_mesh);
    assert!(points > 500, "only {points} singular points checked");
}

#[test]
fn local_equals_global_on_random_meshes_with_boundary() {
    let (points, boundary) = check_all(reebcat::verify::nth_boundary_mesh);
    assert!(points > 500 && boundary > 100, "{points} points, {boundary} meeting ∂M");
}

#[test]
fn local_equals_global_on_the_closed_fixtures() {
    for name in ["L3_1", "RP3", "S2xS1", "S2xtS1", "RP2xS1", "T3", "S3_bd4simplex", "S3_join_C4_C5"] {
        let cx = fixture(name);
        for seed in [1, 2] {
            let (f, g) = reebcat::generate::random_map(
                cx.n_vertices(),
                reebcat::generate::MapKind::Float,
                seed,
            );
            let map = BivariateMap::from_fields(&f, &g).unwrap();
            check(&format!("{name}, seed {seed}"), &cx, &map);
        }
    }
}

/// The boundary of the 4-simplex under a generic map: the image is a pentagon
/// or a quadrilateral with a vertex inside (five points in the plane), its
/// outline a definite fold; whatever the map, the Reeb space of `S³` here is a
/// disk: one sheet of circles with one closed Jacobi curve of type 0 round it
/// and, with every interior point regular, the sheet covers the image once.
#[test]
fn the_four_simplex_is_one_disk() {
    let cx = fixture("S3_bd4simplex");
    for seed in 0..20 {
        let (f, g) = reebcat::generate::random_map(5, reebcat::generate::MapKind::Float, seed);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let census = classify(&cx, &map, None).unwrap();
        let rs = reeb_space(&cx, &map, &census).unwrap();
        if !rs.points.is_empty() {
            // A vertex inside the convex hull can be a cusp-like singular point.
            continue;
        }
        assert_eq!(rs.sheets.len(), 1, "seed {seed}");
        assert_eq!(rs.curves.len(), 1, "seed {seed}");
        assert_eq!(rs.curves[0].label, 0, "seed {seed}");
        // The sheet's area is the area of the convex hull of the five images.
        let pts: Vec<[Rational; 2]> =
            (0..5).map(|v| map.value(v)).map(|p| [reebcat::bivariate::exact::rational(p[0]), reebcat::bivariate::exact::rational(p[1])]).collect();
        assert_eq!(rs.sheets[0].area, hull_area(&pts), "seed {seed}");
    }
}

/// The area of the convex hull of a few exact points (gift wrapping).
fn hull_area(p: &[[Rational; 2]]) -> Rational {
    let cross = |o: &[Rational; 2], a: &[Rational; 2], b: &[Rational; 2]| {
        (&a[0] - &o[0]) * (&b[1] - &o[1]) - (&a[1] - &o[1]) * (&b[0] - &o[0])
    };
    let start = (0..p.len()).min_by(|&i, &j| p[i].partial_cmp(&p[j]).unwrap()).unwrap();
    let mut hull = vec![start];
    loop {
        let cur = *hull.last().unwrap();
        let mut next = (cur + 1) % p.len();
        for j in 0..p.len() {
            if cross(&p[cur], &p[next], &p[j]) < Rational::zero() {
                next = j;
            }
        }
        if next == start {
            break;
        }
        hull.push(next);
    }
    let mut twice = Rational::zero();
    for i in 0..hull.len() {
        let (a, b) = (&p[hull[i]], &p[hull[(i + 1) % hull.len()]]);
        twice += &a[0] * &b[1] - &b[0] * &a[1];
    }
    twice.abs() / Rational::from_integer(2.into())
}

#[test]
fn the_cli_writes_the_reeb_space_as_json_and_dot() {
    let dir = temp_dir("reeb-space-cli");
    let json = dir.join("rs.json");
    let dot = dir.join("rs.dot");
    let out = reebcat()
        .args(["reeb-space", "fixtures/meshes/T3.tet", "--random-map", "1", "-q", "--out"])
        .arg(&json)
        .arg("--dot")
        .arg(&dot)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("local = global"), "{text}");
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let n = v["totals"]["points"].as_u64().unwrap();
    assert!(n > 0);
    assert_eq!(v["totals"]["local_equals_global"].as_u64(), Some(n));
    assert_eq!(v["sheets"].as_array().unwrap().len() as u64, v["totals"]["sheets"].as_u64().unwrap());
    let d = std::fs::read_to_string(&dot).unwrap();
    assert!(d.starts_with("graph {") && d.contains("shape = diamond"), "{d}");
    // The SVG: one polygon per sheet over each face, one line per Jacobi arc, one
    // circle per singular point.
    let write = |flag: &str, file: &std::path::Path| {
        let out = reebcat()
            .args(["reeb-space", "fixtures/meshes/T3.tet", "--random-map", "1", "-q", flag])
            .arg(file)
            .output()
            .unwrap();
        assert!(out.status.success(), "{flag}: {}", String::from_utf8_lossy(&out.stderr));
    };
    let svg = dir.join("rs.svg");
    write("--svg", &svg);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
    assert_eq!(text.matches("<circle").count() as u64, n);
    assert!(text.matches("<polygon").count() as u64 >= v["totals"]["sheets"].as_u64().unwrap());
    // The range picture for ParaView, read back: a vertex cell per point, a line
    // per Jacobi arc, polygons carrying the sheet ids of the JSON.
    let vtu = dir.join("rs.vtu");
    write("--vtu", &vtu);
    let grid = reebcat::io::read_vtu_grid(&vtu).unwrap();
    let count = |ty: u8| grid.cells.iter().filter(|c| c.0 == ty).count() as u64;
    assert_eq!(count(1), n);
    assert_eq!(count(3), text.matches("<line").count() as u64);
    let sheet_ids = grid.cell_array("SheetId", "rs.vtu").unwrap();
    let max = sheet_ids.values.iter().fold(-1.0f64, |m, &x| m.max(x));
    assert_eq!(max as u64 + 1, v["totals"]["sheets"].as_u64().unwrap());
    // A target that cannot be written is refused before any file is touched.
    std::fs::write(&json, "old").unwrap();
    let blocked = dir.join("a-folder");
    std::fs::create_dir_all(&blocked).unwrap();
    let out = reebcat()
        .args(["reeb-space", "fixtures/meshes/T3.tet", "--random-map", "1", "-q", "--out"])
        .arg(&json)
        .arg("--dot")
        .arg(&blocked)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(std::fs::read_to_string(&json).unwrap(), "old");
    // --json on standard output is the same object.
    let out = reebcat()
        .args(["reeb-space", "fixtures/meshes/T3.tet", "--random-map", "1", "-q", "--json"])
        .output()
        .unwrap();
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(w["sheets"], v["sheets"]);
    assert_eq!(w["points"], v["points"]);
}

#[test]
fn a_mesh_in_two_pieces_is_refused_with_a_message() {
    // Two 3-spheres (boundaries of 4-simplices) whose images lie apart: their
    // edge images form two separate drawings.
    let mut tets = Vec::new();
    for base in [0u32, 5] {
        for skip in 0..5 {
            let t: Vec<u32> = (0..5).filter(|&v| v != skip).map(|v| base + v).collect();
            tets.push([t[0], t[1], t[2], t[3]]);
        }
    }
    let cx = Complex::build(10, tets, "two pieces").unwrap();
    let (mut f, g) = reebcat::generate::random_map(10, reebcat::generate::MapKind::Float, 3);
    for x in &mut f[5..] {
        *x += 1e6;
    }
    let map = BivariateMap::from_fields(&f, &g).unwrap();
    let census = classify(&cx, &map, None).unwrap();
    match reeb_space(&cx, &map, &census) {
        Err(e) => assert!(e.to_string().contains("not connected"), "{e}"),
        Ok(rs) => panic!("two components accepted: {} sheets", rs.sheets.len()),
    }
}

/// The traversal's sheets (Jacobi edges and connectors arranged, markers across
/// regular crossings) against the definition's (every edge arranged): every node
/// `(h, c)` of the traversal is a face of the all-edges arrangement with one of
/// its components, and the two partitions must agree — no traversal sheet spans
/// two sheets of the definition, none of those is split, none is missed.
fn compare_traversal(name: &str, cx: &Complex, map: &BivariateMap) -> usize {
    use reebcat::reeb_space::arrangement::Node;
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let labels = reebcat::reeb_space::jacobi_labels(&mesh).unwrap();
    let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
    let arr = Arrangement::new(&mesh, &all).unwrap();
    let fibers = face_fibers(&mesh, &arr).unwrap();
    let glued = glue(&mesh, &arr, &fibers).unwrap();
    let tr = reebcat::reeb_space::traverse::traverse(&mesh, &|e| labels[e as usize], reebcat::cancel::Cancel::never())
        .unwrap_or_else(|e| panic!("{name}: traversal: {e}"));
    let mut crossing_node = std::collections::HashMap::new();
    for (n, node) in arr.nodes.iter().enumerate() {
        if let Node::Crossing { e1, e2 } = node {
            crossing_node.insert((*e1, *e2), n as u32);
        }
    }
    let mut to_brute = vec![u32::MAX; tr.n_sheets];
    let mut seen = vec![false; glued.n_sheets];
    for h in 0..tr.arr.half_edges.len() as u32 {
        let he = &tr.arr.half_edges[h as usize];
        let bn = match tr.arr.nodes[he.origin as usize] {
            Node::Vertex(v) => arr.vertex_node[v as usize],
            Node::Crossing { e1, e2 } => crossing_node[&(e1, e2)],
        };
        let bh = *arr.rotation[bn as usize]
            .iter()
            .find(|&&x| arr.half_edges[x as usize].edge == he.edge && arr.half_edges[x as usize].forward == he.forward)
            .unwrap();
        let face = arr.half_edges[bh as usize].face;
        let brute = &fibers[face as usize];
        assert_eq!(brute.len(), tr.fibers[h as usize].len(), "{name}: half-edge {h}: fiber components");
        for (c, comp) in tr.fibers[h as usize].iter().enumerate() {
            // The traversal keeps triangles only (`slim`); they determine the
            // tetrahedra, since a fiber component meets a face in every
            // tetrahedron it passes through.
            let j = brute
                .iter()
                .position(|b| (&b.triangles, b.arc) == (&comp.triangles, comp.arc))
                .unwrap_or_else(|| panic!("{name}: half-edge {h}: component {c}"));
            let (t, b) = (tr.of(h, c) as usize, glued.of(face, j));
            assert!(to_brute[t] == u32::MAX || to_brute[t] == b, "{name}: a traversal sheet spans two sheets");
            to_brute[t] = b;
            seen[b as usize] = true;
        }
    }
    let mut hit = to_brute.clone();
    hit.sort_unstable();
    hit.dedup();
    assert_eq!(hit.len(), tr.n_sheets, "{name}: a sheet of the definition is split by the traversal");
    assert!(seen.iter().all(|&s| s), "{name}: the traversal misses a sheet");
    tr.n_sheets
}

#[test]
fn the_traversal_finds_the_sheets_of_the_definition_on_1000_random_meshes() {
    let (mut meshes, mut sheets, mut bounded) = (0, 0, 0);
    for i in 0..2800u64 {
        let (name, cx, map) = if i % 2 == 0 {
            reebcat::verify::nth_mesh(31, i / 2).unwrap()
        } else {
            reebcat::verify::nth_boundary_mesh(31, i / 2).unwrap()
        };
        if cx.n_edges() > 90 {
            continue;
        }
        sheets += compare_traversal(&name, &cx, &map);
        meshes += 1;
        bounded += usize::from(!cx.is_closed());
    }
    assert!(meshes >= 1000 && bounded >= 350, "{meshes} meshes ({bounded} with boundary)");
    assert!(sheets > 5000, "{sheets} sheets");
}

/// Local = global on every witness mesh of `proofs/witnesses` (each realises a
/// catalogue entry, rare ones included), by both methods where the definition is
/// small enough: the witnessed simplex, if it is a vertex or crossing, is a
/// singular point read with the signature its entry has.
#[test]
fn local_equals_global_on_the_witness_meshes() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("proofs/witnesses");
    let witnesses = reebcat::witness::load_dir(&dir).unwrap();
    assert!(witnesses.len() > 200, "{} witnesses", witnesses.len());
    let (mut points, mut witnessed) = (0, 0);
    for (file, w) in &witnesses {
        let (cx, map) = w.mesh().unwrap();
        if cx.n_edges() <= MAX_EDGES {
            points += check(file, &cx, &map);
        } else {
            let census = classify(&cx, &map, None).unwrap();
            let rs = reeb_space(&cx, &map, &census).unwrap_or_else(|e| panic!("{file}: {e}"));
            for p in &rs.points {
                assert_eq!(p.local_signature, p.item.signature, "{file}: {}", p.item.simplex);
            }
            points += rs.points.len();
        }
        if w.simplex.starts_with("vertex") || w.simplex.starts_with("crossing") {
            let census = classify(&cx, &map, None).unwrap();
            let rs = reeb_space(&cx, &map, &census).unwrap();
            if let Some(p) = rs.points.iter().find(|p| p.item.simplex == w.simplex) {
                assert_eq!(p.local_signature, p.item.signature, "{file}");
                witnessed += 1;
            }
        }
    }
    assert!(points > 1000 && witnessed > 50, "{points} points, {witnessed} witnessed simplices");
}
