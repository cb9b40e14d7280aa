//! The walk-fiber oracle on every simplex of a mesh with boundary (proofs/boundary.md,
//! "Boundary edges" and "Boundary vertices"; THEORY §9.1): boundary edge types `j`
//! against a recount written here (own link paths, own exact SoS orientation),
//! neighbourhoods of every boundary vertex, boundary Jacobi edge and crossing with
//! one, their marked graphs' invariants, the arc born at a fold (`j = 0`), and a
//! fold by hand on one tetrahedron.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_traits::{Float, Zero};
use reebcat::bivariate::crossing::{crossings_brute_force, Crossing};
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::{EdgeKind, JacobiSet};
use reebcat::bivariate::neighbourhood::{
    boundary_vertex_neighbourhood, crossing_neighbourhood, edge_neighbourhood, survey, vertex_neighbourhood, MarkedSignature,
    Survey,
};
use reebcat::bivariate::outer::{vertex_outer, Partner};
use reebcat::bivariate::outer_walk::{crossing_outer_walked, edge_outer_walked, vertex_outer_walked};
use reebcat::generate::{freudenthal_box, random_map, MapKind, Rng};
use reebcat::jacobi::{boundary_label, boundary_type_of_label};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::predicates::Sign;

/// Exact sign of `orient2d(a, b, c)`: every finite `f64` is `m·2^e`; scaled to the
/// smallest exponent the six coordinates are integers (own code, not the library's).
fn orient_exact(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> i8 {
    let xs = [a[0], a[1], b[0], b[1], c[0], c[1]];
    let parts = xs.map(|x| x.integer_decode());
    let emin = parts.iter().map(|p| p.1).min().unwrap();
    let [ax, ay, bx, by, cx, cy] = parts.map(|(m, e, s)| {
        let v = BigInt::from(m) << ((e - emin) as usize);
        if s < 0 {
            -v
        } else {
            v
        }
    });
    let d = (&bx - &ax) * (&cy - &ay) - (&by - &ay) * (&cx - &ax);
    if d > BigInt::zero() {
        1
    } else if d < BigInt::zero() {
        -1
    } else {
        0
    }
}

/// Simulation of simplicity by vertex index (proofs/sos-orient2d.md): sort the
/// indices, then the first nonzero of `D, y_j − y_k, x_k − x_j, y_k − y_i, −1`.
fn orient_sos(p: &[[f64; 2]], i: u32, j: u32, k: u32) -> i8 {
    let mut idx = [i, j, k];
    let mut odd = false;
    for (x, y) in [(0, 1), (1, 2), (0, 1)] {
        if idx[x] > idx[y] {
            idx.swap(x, y);
            odd = !odd;
        }
    }
    let [pi, pj, pk] = idx.map(|v| p[v as usize]);
    let sgn = |x: f64, y: f64| -> i8 {
        if x > y {
            1
        } else if x < y {
            -1
        } else {
            0
        }
    };
    let mut s = orient_exact(pi, pj, pk);
    for t in [sgn(pj[1], pk[1]), sgn(pk[0], pj[0]), sgn(pk[1], pi[1]), -1] {
        if s != 0 {
            break;
        }
        s = t;
    }
    if odd {
        -s
    } else {
        s
    }
}

/// An edge's type recounted from scratch: the link graph from the tetrahedra
/// containing the edge, walked as a path (in `∂M`) or a cycle, with the sign
/// changes of the own SoS orientation. `Interior(k)` or `Boundary(j)`.
fn recount(cx: &Complex, vals: &[[f64; 2]], a: u32, b: u32) -> EdgeKind {
    let mut adj: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for t in cx.tets() {
        if t.contains(&a) && t.contains(&b) {
            let o: Vec<u32> = t.iter().copied().filter(|&x| x != a && x != b).collect();
            adj.entry(o[0]).or_default().push(o[1]);
            adj.entry(o[1]).or_default().push(o[0]);
        }
    }
    let ends: Vec<u32> = adj.iter().filter(|(_, n)| n.len() == 1).map(|(&v, _)| v).collect();
    assert!(ends.is_empty() || ends.len() == 2, "edge {a}-{b}: link with ends {ends:?}");
    let start = ends.first().copied().unwrap_or(*adj.keys().next().unwrap());
    let mut path = vec![start];
    let mut cur = start;
    // Each step goes to a neighbour not yet on the path: a path ends at its other
    // end, a cycle stops before returning to the start.
    while let Some(&next) = adj[&cur].iter().find(|w| !path.contains(w)) {
        path.push(next);
        cur = next;
    }
    assert_eq!(path.len(), adj.len(), "edge {a}-{b}: the link is not one path or cycle");
    let side = |v: u32| orient_sos(vals, a, b, v);
    let mut changes = path.windows(2).filter(|w| side(w[0]) != side(w[1])).count() as u32;
    if ends.is_empty() {
        changes += u32::from(side(path[0]) != side(*path.last().unwrap()));
        assert_eq!(changes % 2, 0);
        EdgeKind::Interior(changes / 2)
    } else {
        EdgeKind::Boundary(changes)
    }
}

/// The meshes of the tests: Freudenthal boxes of 2³ … 5³ cubes (and flatter ones)
/// with the smooth map of the issue, integer maps (many ties: SoS) and float maps.
/// Integer maps stay on small boxes: their crossing points need the exact SoS
/// expansion, which costs seconds per crossing on larger ones.
fn meshes() -> Vec<(String, Complex, BivariateMap)> {
    let mut rng = Rng::new(2026);
    let mut out = Vec::new();
    // (cubes per side, maps: 0 smooth, 1 integer, 2 float)
    let plan: [([usize; 3], &[u8]); 7] = [
        ([2, 2, 2], &[0, 1, 2]),
        ([2, 2, 2], &[1, 2]),
        ([3, 2, 2], &[0, 1, 2]),
        ([3, 3, 3], &[0, 2]),
        ([4, 3, 2], &[0, 2]),
        ([4, 4, 4], &[0]),
        ([5, 5, 5], &[0]),
    ];
    for (d, kinds) in plan {
        let raw = freudenthal_box(d[0], d[1], d[2]).unwrap();
        let pos = raw.positions.clone().unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        for &kind in kinds {
            let (f, g): (Vec<f64>, Vec<f64>) = match kind {
                // The smooth map of the issue, f = x + y z, g = sin x + y, at the grid points.
                0 => pos.iter().map(|p| (p[0] + p[1] * p[2], p[0].sin() + p[1])).unzip(),
                1 => random_map(cx.n_vertices(), MapKind::Int { max: 2 + rng.below(6) as u32 }, rng.next_u64()),
                _ => random_map(cx.n_vertices(), MapKind::Float, rng.next_u64()),
            };
            let map = BivariateMap::from_fields(&f, &g).unwrap();
            out.push((format!("box {d:?} map {kind}"), cx.clone(), map));
        }
    }
    out
}

/// Whether every Jacobi region on an edge in `∂M` has an arc as singular node (its
/// component passes through that edge).
fn boundary_singular_nodes_are_arcs(m: &MarkedSignature) -> bool {
    m.graph
        .jacobi
        .iter()
        .enumerate()
        .all(|(i, j)| boundary_type_of_label(j.label).is_none() || m.jacobi_arcs[i][j.singular as usize])
}

/// The marked graph's invariants, and [`boundary_singular_nodes_are_arcs`].
fn check_marked(m: &MarkedSignature, what: &str) {
    m.validate().unwrap_or_else(|e| panic!("{what}: {e}: {}", m.to_text()));
    assert_eq!(m.canonical().unwrap().canonical().unwrap(), m.canonical().unwrap(), "{what}");
    assert!(boundary_singular_nodes_are_arcs(m), "{what}: a boundary Jacobi region's singular node is a circle");
}

#[derive(Debug, Default)]
struct Seen {
    boundary_edges_by_j: BTreeMap<u32, usize>,
    boundary_vertices: usize,
    boundary_vertex_exits: usize,
    boundary_vertex_exits_to_boundary: usize,
    interior_vertices_reaching: usize,
    boundary_crossings: usize,
    boundary_crossings_both: usize,
    folds: usize,
    separated_checked: usize,
}

fn check_mesh(name: &str, cx: &Complex, map: &BivariateMap, seen: &mut Seen) -> Survey {
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let vals = mesh.values().to_vec();
    let js = JacobiSet::new(&mesh);
    // (1) Types: every edge against the recount.
    let mut own: Vec<EdgeKind> = Vec::new();
    for (e, &[a, b]) in cx.edges().iter().enumerate() {
        let kind = recount(cx, &vals, a, b);
        let ty = &js.edges[e];
        assert_eq!(ty.kind(), kind, "{name}, edge {a}-{b}");
        assert_eq!(ty.on_boundary(), cx.is_boundary_edge(e), "{name}, edge {a}-{b}");
        if let EdgeKind::Boundary(j) = kind {
            assert_eq!(ty.k, None);
            assert_eq!(ty.exits.len() as u32, j);
            assert_eq!(ty.is_boundary_jacobi(), j != 1);
        }
        own.push(kind);
    }
    let sv = survey(&mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
    // (2) Boundary Jacobi edges: all of them, in order, with marks.
    let want: Vec<u32> =
        (0..cx.n_edges() as u32).filter(|&e| matches!(own[e as usize], EdgeKind::Boundary(j) if j != 1)).collect();
    let got: Vec<u32> = sv.boundary_edges.iter().map(|nb| nb.outer.ty.edge).collect();
    assert_eq!(got, want, "{name}: boundary Jacobi edges");
    for nb in &sv.boundary_edges {
        let ty = &nb.outer.ty;
        let [a, b] = ty.link.edge;
        let what = format!("{name}, boundary edge {a}-{b}");
        let j = ty.boundary_j.unwrap();
        *seen.boundary_edges_by_j.entry(j).or_default() += 1;
        let bd = nb.boundary.unwrap();
        assert_eq!(bd.j, j);
        let v0 = ty.link.vertices[0];
        let side = if orient_sos(&vals, a, b, v0) > 0 { Sign::Positive } else { Sign::Negative };
        assert_eq!(bd.v0_side, side, "{what}");
        // The path's ends are on ∂M: a b v_0 and a b v_d are boundary triangles.
        for &v in [v0, *ty.link.vertices.last().unwrap()].iter() {
            let mut tri = [a, b, v];
            tri.sort_unstable();
            let t = cx.triangles().iter().position(|x| *x == tri).unwrap();
            assert_eq!(cx.triangle_tets()[t][1], reebcat::mesh::NONE, "{what}");
        }
        assert_eq!(nb.outer.partner.len(), j as usize, "{what}");
        assert!(nb.signature.jacobi.iter().all(|r| r.label == boundary_label(j as u8)));
        check_marked(&nb.marked, &what);
        assert_eq!(edge_outer_walked(&mesh, ty).unwrap(), nb.outer, "{what}");
        if j == 0 {
            // (3) The arc born at the fold: on v_0's side one more arc node, the
            // same circles; the other components pass by unchanged.
            seen.folds += 1;
            let (above, below) = (nb.marked.arcs_and_circles(0), nb.marked.arcs_and_circles(1));
            let (full, empty) = if side == Sign::Positive { (above, below) } else { (below, above) };
            assert_eq!((full.0, full.1), (empty.0 + 1, empty.1), "{what}: {}", nb.marked.to_text());
        }
    }
    // (2) Boundary vertices: all with a central edge of type ≠ 1.
    let boundary_vertex = |v: u32| cx.vertex_edges(v).iter().any(|&e| matches!(own[e as usize], EdgeKind::Boundary(_)));
    let singular = |v: u32| cx.vertex_edges(v).iter().any(|&e| !own[e as usize].is_regular());
    let want: Vec<u32> = (0..cx.n_vertices() as u32).filter(|&v| boundary_vertex(v) && singular(v)).collect();
    let got: Vec<u32> = sv.boundary_vertices.iter().map(|nb| nb.outer.center).collect();
    assert_eq!(got, want, "{name}: boundary vertices");
    for nb in &sv.boundary_vertices {
        let v = nb.outer.center;
        let what = format!("{name}, boundary vertex {v}");
        seen.boundary_vertices += 1;
        let link = &nb.outer.link;
        assert!(!link.closed);
        assert_eq!(nb.local.disk.triangles(), link.triangles.as_slice(), "{what}");
        assert_eq!(nb.local.dtp, nb.local.dtp_raw.canonical());
        // Central edges: types as recounted, on the disk's boundary iff in ∂M.
        for (l, &w) in link.vertices.iter().enumerate() {
            let e = cx.edge_id(v, w).unwrap();
            assert_eq!(nb.local.central[l], own[e], "{what}, central edge to {w}");
            assert_eq!(nb.local.disk.is_boundary(l as u32), matches!(own[e], EdgeKind::Boundary(_)), "{what}");
        }
        let labels: Vec<u8> = nb.signature.jacobi.iter().map(|r| r.label).collect();
        assert_eq!(labels, nb.local.jacobi_labels(), "{what}");
        // Exit triangles: the link triangles whose image contains F(v), recounted.
        let exits: Vec<usize> = (0..link.triangles.len())
            .filter(|&i| {
                let [x, y, z] = link.triangles[i].map(|l| link.vertices[l as usize]);
                let s = orient_sos(&vals, x, y, z);
                [(x, y), (y, z), (z, x)].iter().all(|&(p, q)| orient_sos(&vals, p, q, v) == s)
            })
            .collect();
        assert_eq!(nb.outer.exit_triangles, exits, "{what}");
        seen.boundary_vertex_exits += exits.len();
        seen.boundary_vertex_exits_to_boundary += nb.outer.partner.iter().filter(|p| **p == Partner::Boundary).count();
        assert_eq!(nb.partial_pairing().len(), exits.len());
        assert_eq!(vertex_outer_walked(&mesh, v).unwrap(), nb.outer, "{what}");
        check_marked(&nb.marked, &what);
        assert_eq!(nb.marked.graph, nb.signature);
    }
    // Interior vertices: marks, arcs exactly when an outer arc runs into ∂M.
    for nb in &sv.vertices {
        let what = format!("{name}, vertex {}", nb.outer.center);
        check_marked(&nb.marked, &what);
        let reaches = nb.outer.partner.contains(&Partner::Boundary);
        assert_eq!(nb.marked.has_arcs(), reaches, "{what}");
        if reaches {
            seen.interior_vertices_reaching += 1;
        } else {
            assert_eq!(nb.marked, MarkedSignature::circles(nb.signature.clone()), "{what}");
        }
    }
    // (2) Crossings with a boundary Jacobi edge: all of them (brute force over the
    // recounted Jacobi set), each with marks, walked pairing = whole-fiber pairing.
    let jac: Vec<u32> = (0..cx.n_edges() as u32).filter(|&e| !own[e as usize].is_regular()).collect();
    let on_bd = |e: u32| matches!(own[e as usize], EdgeKind::Boundary(_));
    // Separated: one edge definite or a j = 0 fold, whose singular fiber is a point.
    let point_like = |e: u32| matches!(own[e as usize], EdgeKind::Interior(0) | EdgeKind::Boundary(0));
    let (separated, want): (Vec<Crossing>, Vec<Crossing>) = crossings_brute_force(&mesh, &jac)
        .into_iter()
        .filter(|c| on_bd(c.e1) || on_bd(c.e2))
        .partition(|c| point_like(c.e1) || point_like(c.e2));
    let got: Vec<Crossing> = sv.boundary_crossings.iter().map(|nb| nb.outer.crossing.clone()).collect();
    assert_eq!(got, want, "{name}: crossings with a boundary edge");
    assert_eq!(sv.separated_boundary_crossings, separated.len(), "{name}");
    // A few separated ones: the neighbourhood is computed on request, and the fiber
    // over the crossing point has two components meeting the stars (the point and
    // the other edge's singular fiber).
    for c in separated.iter().step_by(separated.len() / 6 + 1) {
        let nb = crossing_neighbourhood(&mesh, c).unwrap_or_else(|e| panic!("{name}, {c:?}: {e}"));
        check_marked(&nb.marked, &format!("{name}, separated {c:?}"));
        assert_eq!(nb.outer.center_components, 2, "{name}, separated {c:?}");
        seen.separated_checked += 1;
    }
    for nb in &sv.boundary_crossings {
        let c = &nb.outer.crossing;
        let what = format!("{name}, crossing {c:?}");
        seen.boundary_crossings += 1;
        seen.boundary_crossings_both += usize::from(on_bd(c.e1) && on_bd(c.e2));
        let [t1, t2] = &nb.outer.edges;
        assert_eq!(nb.outer.partner.len(), t1.exits.len() + t2.exits.len(), "{what}");
        assert_eq!(nb.signature.jacobi[0].label, t1.label().unwrap());
        assert_eq!(nb.signature.jacobi[1].label, t2.label().unwrap());
        assert!(nb.outer.center_components >= 1);
        check_marked(&nb.marked, &what);
        assert_eq!(crossing_outer_walked(&mesh, c, t1, t2).unwrap(), nb.outer, "{what}");
    }
    sv
}

#[test]
fn every_boundary_simplex_gets_an_oracle_neighbourhood_on_boxes() {
    let t0 = std::time::Instant::now();
    let mut seen = Seen::default();
    for (name, cx, map) in meshes() {
        let t = std::time::Instant::now();
        let sv = check_mesh(&name, &cx, &map, &mut seen);
        eprintln!("{name}: {:?}", t.elapsed());
        assert!(!sv.boundary_vertices.is_empty() && !sv.boundary_edges.is_empty(), "{name}");
    }
    eprintln!("{seen:?} in {:?}", t0.elapsed());
    // The checks had material: folds, higher j, exits of boundary vertices into ∂M,
    // boundary-reaching interior vertices, crossings of two boundary edges.
    assert!(seen.folds > 50, "{seen:?}");
    assert!(seen.boundary_edges_by_j.keys().any(|&j| j >= 2), "{seen:?}");
    assert!(seen.boundary_vertex_exits_to_boundary > 0 && seen.interior_vertices_reaching > 0, "{seen:?}");
    assert!(seen.boundary_crossings > 20 && seen.boundary_crossings_both > 0, "{seen:?}");
}

#[test]
fn a_fold_on_one_tetrahedron_by_hand() {
    // One tetrahedron, all in ∂M. F(3) = (1, 1) inside the triangle 0 1 2 of images
    // (0,0), (4,0), (0,4): the edges of that triangle are folds (j = 0: both other
    // vertices on one side), the edges to 3 are regular (j = 1).
    let cx = Complex::new(4, vec![[0, 1, 2, 3]]).unwrap();
    let map = BivariateMap::new(vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0], [1.0, 1.0]]).unwrap();
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let e01 = cx.edge_id(0, 1).unwrap() as u32;
    let nb = edge_neighbourhood(&mesh, e01).unwrap();
    let bd = nb.boundary.unwrap();
    // Above the midpoint (2, 0): the segment through triangles 0 1 2 and 0 1 3, both
    // in ∂M, so one arc; below nothing. On the edge, one point: the singular node, an arc.
    assert_eq!((bd.j, bd.v0_side), (0, Sign::Positive));
    assert!(nb.outer.partner.is_empty());
    let m = &nb.marked;
    assert_eq!(m.graph.regular[0].left, vec![0]);
    assert_eq!(m.graph.regular[0].right, vec![0]);
    assert!(m.graph.regular[1].left.is_empty());
    assert_eq!(m.regular_arcs, vec![vec![true], vec![]]);
    assert_eq!(m.jacobi_arcs, vec![vec![true], vec![true]]);
    assert!(m.graph.jacobi.iter().all(|j| j.label == boundary_label(0) && j.nodes == 1 && j.singular == 0));
    assert_eq!(m.to_text(), "R[0-0*] Jb0:1*0 R[] Jb0:1*0");
    m.validate().unwrap();

    // Vertex 0 at the origin: rays east (to 1, a fold), north (to 2, a fold) and
    // north-east (to 3, regular). Clockwise from r_0 (east): north, then north-east.
    // R_0, from north clockwise past north-east to east, is the image's corner: one
    // arc through the whole tetrahedron; R_1, the other 270°, is empty.
    let bv = boundary_vertex_neighbourhood(&mesh, 0).unwrap().unwrap();
    assert_eq!(bv.local.central, vec![EdgeKind::Boundary(0), EdgeKind::Boundary(0), EdgeKind::Boundary(1)]);
    assert_eq!(bv.local.jacobi_rays, vec![0, 1]);
    assert_eq!(bv.local.disk.boundary_len(), 3);
    assert!(bv.outer.exit_triangles.is_empty());
    assert_eq!(bv.marked.to_text(), "R[0-0*] Jb0:1*0 R[] Jb0:1*0");
    assert_eq!(bv.sector_counts.iter().filter(|&&n| n == 1).count(), 2);
    // Vertex 3 (inside the image) is regular: every central edge has j = 1; its one
    // exit triangle 0 1 2 lies in ∂M, so its outer arc is the boundary itself.
    assert!(boundary_vertex_neighbourhood(&mesh, 3).unwrap().is_none());
    assert_eq!(vertex_outer(&mesh, 3).unwrap().partner, vec![Partner::Boundary]);
    assert!(vertex_neighbourhood(&mesh, 0).is_err());
    let sv = survey(&mesh).unwrap();
    assert_eq!(sv.boundary_vertices.len(), 3);
    assert_eq!(sv.boundary_edges.len(), 3);
    assert!(sv.vertices.is_empty() && sv.edges.is_empty());
}

#[test]
fn a_fold_inside_a_cube_by_hand() {
    // One cube (6 tetrahedra round its main diagonal), F(x, y, z) = (x + y/4, z + y/8):
    // the bottom edge along x maps to (0,0) → (1,0) and every other vertex, having
    // y > 0 or z > 0, maps strictly above it: a fold of F|∂M.
    let raw = freudenthal_box(1, 1, 1).unwrap();
    let pos = raw.positions.clone().unwrap();
    let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
    let vals: Vec<[f64; 2]> = pos.iter().map(|p| [p[0] + 0.25 * p[1], p[2] + 0.125 * p[1]]).collect();
    let map = BivariateMap::new(vals.clone()).unwrap();
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let js = JacobiSet::new(&mesh);
    // The bottom edge from (0,0,0) to (1,0,0): images (0,0) → (1,0); every other
    // vertex has z > 0 or y > 0, so maps strictly above: a fold, j = 0.
    let id = |p: [f64; 3]| pos.iter().position(|q| *q == p).unwrap() as u32;
    let (a, b) = (id([0.0, 0.0, 0.0]), id([1.0, 0.0, 0.0]));
    let e = cx.edge_id(a, b).unwrap();
    assert_eq!(js.edges[e].kind(), EdgeKind::Boundary(0));
    let nb = edge_neighbourhood(&mesh, e as u32).unwrap();
    assert_eq!(nb.boundary.unwrap().v0_side, Sign::Positive);
    // Above: one arc (the fiber over a point just above the edge's middle runs from
    // a b v_0 to a b v_d, both in ∂M); below: nothing meets the star.
    assert_eq!(nb.marked.arcs_and_circles(0), (1, 0));
    assert_eq!(nb.marked.arcs_and_circles(1), (0, 0));
    nb.marked.validate().unwrap();
    let sv = survey(&mesh).unwrap();
    assert!(sv.boundary_edges.iter().any(|x| x.outer.ty.edge == e as u32));
    // Every vertex of a cube is on ∂M, and every simplex was handled.
    assert!(sv.vertices.is_empty() && sv.edges.is_empty());
    for bv in &sv.boundary_vertices {
        check_marked(&bv.marked, &format!("vertex {}", bv.outer.center));
    }
}

#[test]
fn a_wrong_fold_count_is_seen() {
    // The fold check can fail: on the hand example, dropping the born arc makes the
    // two sides equal.
    let cx = Complex::new(4, vec![[0, 1, 2, 3]]).unwrap();
    let map = BivariateMap::new(vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0], [1.0, 1.0]]).unwrap();
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let nb = edge_neighbourhood(&mesh, cx.edge_id(0, 1).unwrap() as u32).unwrap();
    let mut bad = nb.marked.clone();
    bad.regular_arcs[0][0] = false;
    assert_ne!(bad.arcs_and_circles(0).0, bad.arcs_and_circles(1).0 + 1);
    // And a circle as the singular node of a boundary Jacobi region is caught by
    // `check_marked` (the chain rule alone accepts it: the chain ends there).
    bad.jacobi_arcs[0][0] = false;
    bad.validate().unwrap();
    assert!(!boundary_singular_nodes_are_arcs(&bad));
    check_marked(&nb.marked, "good");
}
