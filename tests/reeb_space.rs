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

use num_traits::{Signed, Zero};
use reebcat::bivariate::exact::Rational;
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::classify::classify;
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::reeb_space::arrangement::Arrangement;
use reebcat::reeb_space::sheets::{face_fibers, glue};
use reebcat::reeb_space::{reeb_space, to_json};

fn reebcat() -> std::process::Command {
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
    let rs = reeb_space(cx, map, &census).unwrap_or_else(|e| panic!("{name}: reeb space: {e}"));
    for p in &rs.points {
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

#[test]
fn local_equals_global_on_random_closed_meshes() {
    let mut points = 0;
    for i in 0..120 {
        let (name, cx, map) = reebcat::verify::nth_mesh(24, i).unwrap();
        if cx.n_edges() > MAX_EDGES {
            continue;
        }
        points += check(&name, &cx, &map);
    }
    assert!(points > 500, "only {points} singular points checked");
}

#[test]
fn local_equals_global_on_random_meshes_with_boundary() {
    let mut points = 0;
    let mut boundary_points = 0;
    for i in 0..120 {
        let (name, cx, map) = reebcat::verify::nth_boundary_mesh(24, i).unwrap();
        if cx.n_edges() > MAX_EDGES {
            continue;
        }
        points += check(&name, &cx, &map);
        let census = classify(&cx, &map, None).unwrap();
        boundary_points += census.items.iter().filter(|it| it.boundary_signature.is_some()).count();
    }
    assert!(points > 500 && boundary_points > 100, "{points} points, {boundary_points} meeting ∂M");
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
