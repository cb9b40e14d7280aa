//! Edges whose outer fiber reaches the boundary (proofs/boundary.md, Lemmas B2–B4,
//! Theorem B5): the orbit enumeration of `enumerate::edge_boundary` against a brute
//! force over every partial pairing written here (own recursion, union-find on the
//! exit-point graph), the theorem's class list, the marked canonical form, and the
//! walk-fiber oracle on Freudenthal boxes.

use std::collections::BTreeMap;

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::JacobiSet;
use reebcat::bivariate::neighbourhood::edge_neighbourhood;
use reebcat::bivariate::outer::{partial_partner_array, Partner};
use reebcat::bivariate::outer_walk::edge_outer_walked;
use reebcat::enumerate::edge_boundary::{enumerate, evaluate, orientable, signature};
use reebcat::generate::{freudenthal_box, random_map, MapKind, Rng};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;

mod common;
use common::{find, involutions};

/// (circles, arcs) of the graph on `2k` points with the edges `{x, x^1}` (above,
/// `shift = 0`) or `{x, x+1}` for odd `x` (below, `shift = 1`) and the pairs of
/// `o`: a component is an arc iff it holds a point fixed by `o` (it then holds two).
fn brute_side(k: usize, shift: usize, o: &[u8]) -> (u32, u32) {
    let q = 2 * k;
    let mut parent: Vec<usize> = (0..q).collect();
    for j in 0..k {
        let (x, y) = ((2 * j + shift) % q, (2 * j + 1 + shift) % q);
        let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
        parent[rx] = ry;
    }
    for (x, &y) in o.iter().enumerate() {
        let (rx, ry) = (find(&mut parent, x), find(&mut parent, y as usize));
        parent[rx] = ry;
    }
    let mut fixed: BTreeMap<usize, u32> = BTreeMap::new();
    for (x, &y) in o.iter().enumerate() {
        let r = find(&mut parent, x);
        *fixed.entry(r).or_default() += u32::from(y as usize == x);
    }
    assert!(fixed.values().all(|&f| f == 0 || f == 2), "a component with {fixed:?} boundary ends");
    let arcs = fixed.values().filter(|&&f| f == 2).count() as u32;
    (fixed.len() as u32 - arcs, arcs)
}

type Tally = BTreeMap<(u32, u32, u32), (u64, u64)>;

/// Brute force: every partial pairing with a point on the boundary, no symmetry.
fn brute_force(k: usize) -> (Tally, u64, u64) {
    let mut t = Tally::new();
    let (mut all, mut perfect) = (0u64, 0u64);
    for o in involutions(2 * k) {
        all += 1;
        if (0..2 * k).all(|x| o[x] as usize != x) {
            perfect += 1;
            continue;
        }
        let (ca, ha) = brute_side(k, 0, &o);
        let (cb, hb) = brute_side(k, 1, &o);
        assert_eq!(ha, hb, "{o:?}: arcs above and below differ");
        // Orientable: every exit–exit pair joins an even to an odd point.
        let ori = (0..2 * k).all(|x| o[x] as usize == x || (x + o[x] as usize) % 2 == 1);
        let e = t.entry((ca.min(cb), ca.max(cb), ha)).or_default();
        if ori {
            e.0 += 1;
        } else {
            e.1 += 1;
        }
    }
    (t, all, perfect)
}

#[test]
fn the_orbit_enumeration_equals_brute_force_with_certificates() {
    for k in 2..=6 {
        let (brute, all, perfect) = brute_force(k);
        let (classes, cert) = enumerate(k).unwrap();
        let mine: Tally = classes.iter().map(|(&c, n)| (c, (n.orientable, n.non_orientable))).collect();
        assert_eq!(mine, brute, "k = {k}");
        assert_eq!(cert.partial_pairings, all, "k = {k}");
        assert_eq!(cert.orbit_sum, all, "k = {k}");
        assert_eq!(cert.perfect, perfect, "k = {k}");
        assert_eq!(cert.group_order, 4 * k as u64);
        // Each class's example gives that class.
        for (&c, n) in &classes {
            assert_eq!(evaluate(k, &n.example).unwrap().class(), c);
        }
    }
}

/// Theorem B5 (necessity proved in proofs/boundary.md, sufficiency observed):
/// the classes with `h >= 1` arcs per side are the `{c_A, c_B}, h` with
/// `c_A + c_B + h <= k`; an orientable pairing gives one iff `h >= 2` or
/// `c_A + c_B + 1 ≡ k (mod 2)`; a non-orientable one iff `c_A + c_B + h <= k − 1`.
#[test]
fn the_classes_are_those_of_theorem_b5() {
    for k in 2..=7 {
        let (classes, _) = enumerate(k).unwrap();
        let mut want = BTreeMap::new();
        for h in 1..=k as u32 {
            for a in 0..=k as u32 {
                for b in a..=k as u32 {
                    if a + b + h <= k as u32 {
                        let ori = h >= 2 || (a + b + 1) % 2 == k as u32 % 2;
                        let non = a + b + h < k as u32;
                        want.insert((a, b, h), (ori, non));
                    }
                }
            }
        }
        let got: BTreeMap<_, _> =
            classes.iter().map(|(&c, n)| (c, (n.orientable > 0, n.non_orientable > 0))).collect();
        assert_eq!(got, want, "k = {k}");
    }
}

#[test]
fn the_marked_canonical_form_separates_exactly_the_classes() {
    for k in 2..=5 {
        let mut by_text: BTreeMap<String, (u32, u32, u32)> = BTreeMap::new();
        for o in involutions(2 * k) {
            let e = evaluate(k, &o).unwrap();
            let sig = signature(k as u8, &e);
            sig.validate().unwrap();
            let canon = sig.canonical().unwrap();
            assert_eq!(canon.canonical().unwrap(), canon);
            assert_eq!(canon.graph.canonical(), sig.graph.canonical(), "the unmarked class is kept");
            let prev = by_text.insert(canon.to_text(), e.class());
            assert!(prev.is_none() || prev == Some(e.class()), "{o:?}");
        }
        let classes: std::collections::BTreeSet<_> = by_text.values().collect();
        assert_eq!(classes.len(), by_text.len(), "k = {k}: two texts for one class");
    }
}

/// What the oracle comparison saw.
#[derive(Debug, Default)]
struct Seen {
    edges: u64,
    reaching: u64,
    with_circles_and_arcs: u64,
    all_to_boundary: u64,
    /// Boundary-reaching edges by `(k, ({c_A, c_B}, h))`.
    classes: BTreeMap<(usize, (u32, u32, u32)), u64>,
}

/// For every interior Jacobi edge of type `k >= 2` of `(cx, map)`: the engine's
/// marked signature from `(k, partial outer pairing)` equals the walk-fiber
/// oracle's, and the outer structure read by walking equals the whole-fiber one.
/// Boxes are orientable, so every outer structure obeys the parity rule (Lemma B3).
fn check_mesh(cx: &Complex, map: &BivariateMap, what: &str, seen: &mut Seen) {
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let js = JacobiSet::new(&mesh);
    for e in js.jacobi_edges() {
        let ty = &js.edges[e as usize];
        let k = ty.k.unwrap() as usize;
        if k < 2 {
            continue;
        }
        let nb = edge_neighbourhood(&mesh, e).unwrap();
        let walked = edge_outer_walked(&mesh, ty).unwrap();
        assert_eq!(walked.partner, nb.outer.partner, "{what}, edge {e}");
        seen.edges += 1;
        let o = partial_partner_array(&nb.outer.partner);
        assert!(orientable(&o), "{what}, edge {e}: {o:?} breaks the parity rule in an orientable mesh");
        let reaches = nb.outer.partner.contains(&Partner::Boundary);
        nb.marked.validate().unwrap();
        assert_eq!(nb.marked.has_arcs(), reaches, "{what}, edge {e}");
        let engine = signature(k as u8, &evaluate(k, &o).unwrap()).canonical().unwrap();
        let oracle = nb.marked.canonical().unwrap();
        assert_eq!(engine.to_text(), oracle.to_text(), "{what}, edge {e}, outer {o:?}");
        if reaches {
            seen.reaching += 1;
            let e = evaluate(k, &o).unwrap();
            *seen.classes.entry((k, e.class())).or_default() += 1;
            // Theorem B5: in an orientable mesh an h = 1 class needs c_A + c_B + 1 ≡ k.
            let (a, b, h) = e.class();
            assert!(h >= 2 || (a + b + 1) % 2 == k as u32 % 2, "{what}, edge: class {:?} of type {k}", e.class());
            if e.above.circles + e.below.circles > 0 {
                seen.with_circles_and_arcs += 1;
            }
            if o.iter().enumerate().all(|(x, &y)| x == y as usize) {
                seen.all_to_boundary += 1;
            }
        }
    }
}

#[test]
fn the_engine_agrees_with_the_walk_fiber_oracle_on_boxes() {
    let mut rng = Rng::new(12);
    let mut seen = Seen::default();
    for i in 0..40 {
        let dims = [2 + rng.below(3), 2 + rng.below(3), 2 + rng.below(2)];
        let raw = freudenthal_box(dims[0], dims[1], dims[2]).unwrap();
        let pos = raw.positions.clone().unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = match i % 4 {
            // Smooth maps of the issue (f = x + y z, g = sin x + y), scaled so the
            // box sees several folds; ties are broken by simulation of simplicity.
            0 => pos.iter().map(|p| (p[0] + p[1] * p[2], (1.7 * p[0]).sin() + p[1])).unzip(),
            1 => pos.iter().map(|p| ((p[0] * p[1]).sin() + p[2], (p[1] + p[2]).cos() * p[0])).unzip(),
            2 => random_map(cx.n_vertices(), MapKind::Int { max: 3 + rng.below(6) as u32 }, rng.next_u64()),
            _ => random_map(cx.n_vertices(), MapKind::Float, rng.next_u64()),
        };
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        check_mesh(&cx, &map, &format!("box {dims:?} #{i}"), &mut seen);
    }
    // The comparison has material: boundary-reaching edges with circles too.
    assert!(seen.reaching > 50 && seen.with_circles_and_arcs > 5 && seen.edges > seen.reaching, "{seen:?}");
    eprintln!("{seen:?}");
}

#[test]
fn a_wrong_mark_is_seen_by_the_comparison() {
    // The comparison can fail: flipping one arc to a circle changes the class.
    let k = 2;
    let e = evaluate(k, &[0, 1, 3, 2]).unwrap();
    let good = signature(k as u8, &e);
    let mut bad = good.clone();
    let i = bad.regular_arcs[0].iter().position(|&a| a).unwrap();
    bad.regular_arcs[0][i] = false;
    assert_ne!(good.canonical().unwrap().to_text(), bad.canonical().unwrap().to_text());
}

#[test]
fn classify_gives_boundary_reaching_edges_and_crossings_the_oracle_marked_signature() {
    use reebcat::bivariate::crossing::crossings;
    use reebcat::bivariate::neighbourhood::crossing_neighbourhood;
    use reebcat::catalog::Kind;
    use reebcat::classify::{classify, Outcome};
    let (mut edges, mut xs) = (0, 0);
    for seed in 0..6u64 {
        let raw = freudenthal_box(4, 3, 3).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = random_map(cx.n_vertices(), MapKind::Float, seed);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let census = classify(&cx, &map, None).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let js = JacobiSet::new(&mesh);
        let all = crossings(&mesh, &js.jacobi_edges());
        // Without a catalogue, boundary-reaching edges and crossings are unchecked
        // (with their marked signature) and vertices reach the boundary: all of
        // them have no closed signature.
        for it in census.items.iter().filter(|i| i.boundary_signature.is_some()) {
            assert!(matches!(it.outcome, Outcome::Unchecked), "{}", it.simplex);
            assert!(!it.signature.is_empty());
            let v = &it.vertices;
            match it.kind {
                // Checked against the oracle by verify (tests/boundary_engine.rs).
                Kind::VertexBoundary | Kind::BoundaryVertex | Kind::BoundaryEdge | Kind::BoundaryCrossing => {}
                Kind::EdgeBoundary => {
                    let e = cx.edge_id(v[0], v[1]).unwrap() as u32;
                    let oracle = edge_neighbourhood(&mesh, e).unwrap().marked.canonical().unwrap();
                    assert_eq!(it.boundary_signature.as_deref(), Some(oracle.to_text().as_str()), "{}", it.simplex);
                    edges += 1;
                }
                Kind::CrossingBoundary => {
                    let (e1, e2) = (cx.edge_id(v[0], v[1]).unwrap() as u32, cx.edge_id(v[2], v[3]).unwrap() as u32);
                    let c = all.iter().find(|c| (c.e1, c.e2) == (e1, e2) || (c.e1, c.e2) == (e2, e1)).unwrap();
                    let nb = crossing_neighbourhood(&mesh, c).unwrap();
                    // Listed crossings are connected: one component over the crossing point.
                    assert_eq!(nb.outer.center_components, 1, "{}", it.simplex);
                    let oracle = nb.marked.canonical().unwrap();
                    assert_eq!(it.boundary_signature.as_deref(), Some(oracle.to_text().as_str()), "{}", it.simplex);
                    xs += 1;
                }
                Kind::Vertex | Kind::Edge | Kind::Crossing => panic!("{}: a marked item of a closed kind", it.simplex),
            }
        }
    }
    assert!(edges > 20 && xs > 5, "{edges} edges, {xs} crossings");
}

#[test]
fn verify_compares_boundary_reaching_edges_and_crossings_with_marks() {
    use reebcat::verify::verify_mesh;
    let mut rng = Rng::new(5);
    let (mut edges, mut xs, mut on_boundary) = (0, 0, 0);
    for i in 0..12 {
        let dims = [2 + rng.below(3), 2 + rng.below(3), 2 + rng.below(2)];
        let raw = freudenthal_box(dims[0], dims[1], dims[2]).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let kind = if i % 2 == 0 { MapKind::Float } else { MapKind::Int { max: 6 } };
        let (f, g) = random_map(cx.n_vertices(), kind, rng.next_u64());
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let r = verify_mesh(&cx, &map, None).unwrap();
        let bad: Vec<_> = r.disagreements.iter().chain(&r.oracle_errors).collect();
        assert!(bad.is_empty(), "box {dims:?} #{i}: {bad:?}");
        edges += r.boundary_edges;
        xs += r.boundary_crossings;
        assert_eq!(r.skipped, 0);
        on_boundary += r.on_boundary.iter().sum::<u64>();
    }
    assert!(edges > 20 && xs > 5 && on_boundary > 0, "{edges} edges, {xs} crossings, {on_boundary} simplices of the boundary");
}
