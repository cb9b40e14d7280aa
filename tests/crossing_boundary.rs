//! Crossings whose outer fiber reaches the boundary (proofs/boundary.md, Lemma B6):
//! `enumerate::crossing_boundary` against a union-find brute force over every
//! partial pairing (no symmetry), its orbit enumeration against the raw tally, and
//! the engine against the walk-fiber oracle on Freudenthal boxes.

use std::collections::BTreeMap;

use reebcat::bivariate::crossing::crossings;
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::JacobiSet;
use reebcat::bivariate::neighbourhood::crossing_neighbourhood;
use reebcat::bivariate::outer::{partial_partner_array, Partner};
use reebcat::enumerate::crossing_boundary::{enumerate, evaluate, orientable, signature};
use reebcat::generate::{freudenthal_box, random_map, MapKind, Rng};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;

mod common;
use common::{find, involutions};

/// Per quadrant `(s1, s2)` (0 = above: `e1`'s pairs `{2j, 2j+1}`, 1 = below:
/// `{2j+1, 2j+2}`, the same for `e2` on its own points): counts of components by
/// (touches e1, touches e2, arc), by union-find.
fn brute_quadrant(k: usize, m: usize, s1: usize, s2: usize, o: &[u8]) -> BTreeMap<(bool, bool, bool), u32> {
    let q = 2 * (k + m);
    let mut parent: Vec<usize> = (0..q).collect();
    let join = |parent: &mut [usize], x: usize, y: usize| {
        let (rx, ry) = (find(parent, x), find(parent, y));
        parent[rx] = ry;
    };
    for j in 0..k {
        join(&mut parent, (2 * j + s1) % (2 * k), (2 * j + 1 + s1) % (2 * k));
    }
    for j in 0..m {
        join(&mut parent, 2 * k + (2 * j + s2) % (2 * m), 2 * k + (2 * j + 1 + s2) % (2 * m));
    }
    for (x, &y) in o.iter().enumerate() {
        join(&mut parent, x, y as usize);
    }
    let mut comp: BTreeMap<usize, (bool, bool, u32)> = BTreeMap::new();
    for (x, &y) in o.iter().enumerate() {
        let r = find(&mut parent, x);
        let c = comp.entry(r).or_default();
        c.0 |= x < 2 * k;
        c.1 |= x >= 2 * k;
        c.2 += u32::from(y as usize == x);
    }
    let mut out = BTreeMap::new();
    for (t1, t2, fixed) in comp.into_values() {
        assert!(fixed == 0 || fixed == 2);
        *out.entry((t1, t2, fixed == 2)).or_default() += 1;
    }
    out
}

const QUADRANTS: [(usize, usize); 4] = [(0, 0), (1, 0), (1, 1), (0, 1)];

#[test]
fn evaluation_equals_a_union_find_brute_force() {
    for (k, m) in [(2, 2), (2, 3), (3, 2), (3, 3)] {
        for o in involutions(2 * (k + m)) {
            let c = evaluate(k, m, &o).unwrap();
            for (i, &(s1, s2)) in QUADRANTS.iter().enumerate() {
                let b = brute_quadrant(k, m, s1, s2, &o);
                let get = |t1, t2, arc| b.get(&(t1, t2, arc)).copied().unwrap_or(0);
                assert_eq!((c.x[s1].circles, c.x[s1].arcs), (get(true, false, false), get(true, false, true)), "{o:?}");
                assert_eq!((c.y[s2].circles, c.y[s2].arcs), (get(false, true, false), get(false, true, true)), "{o:?}");
                assert_eq!((c.z[i].circles, c.z[i].arcs), (get(true, true, false), get(true, true, true)), "{o:?}");
            }
            // The singular node of a Jacobi region on e1 is an arc iff a component
            // touching e1 is an arc, read from either quadrant beside it.
            for (j, (q_a, q_b, e1)) in [(0, 1, true), (1, 2, false), (2, 3, true), (3, 0, false)].into_iter().enumerate() {
                let arc_at = |qi: usize| {
                    let (s1, s2) = QUADRANTS[qi];
                    brute_quadrant(k, m, s1, s2, &o).iter().any(|(&(t1, t2, arc), _)| arc && if e1 { t1 } else { t2 })
                };
                assert_eq!(arc_at(q_a), c.singular_arc[j], "{o:?} J{j}");
                assert_eq!(arc_at(q_b), c.singular_arc[j], "{o:?} J{j}");
            }
            let sig = signature(k as u8, m as u8, &c);
            sig.validate().unwrap();
        }
    }
}

#[test]
fn the_orbit_enumeration_equals_the_raw_tally() {
    for (k, m) in [(2, 2), (2, 3), (3, 3)] {
        let q = 2 * (k + m);
        let mut raw: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        let (mut all, mut perfect, mut separated) = (0u64, 0u64, 0u64);
        for o in involutions(q) {
            all += 1;
            if (0..q).all(|x| o[x] as usize != x) {
                perfect += 1;
                continue;
            }
            // Connected iff some exit-exit pair joins the two edges.
            if !(0..q).any(|x| (x < 2 * k) != ((o[x] as usize) < 2 * k)) {
                separated += 1;
                continue;
            }
            let c = evaluate(k, m, &o).unwrap();
            assert!(c.connected());
            let text = signature(k as u8, m as u8, &c).canonical().unwrap().to_text();
            let e = raw.entry(text).or_default();
            if orientable(k, &o) {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
        let (classes, cert) = enumerate(k, m).unwrap();
        let mine: BTreeMap<String, (u64, u64)> =
            classes.into_iter().map(|(t, c)| (t, (c.orientable, c.non_orientable))).collect();
        assert_eq!(mine, raw, "({k},{m})");
        assert_eq!((cert.orbit_sum, cert.partial_pairings, cert.perfect, cert.separated), (all, all, perfect, separated));
        // Separated: each edge's points paired among themselves or sent to B, not all
        // paired: T(2k)·T(2m) − (2k−1)!!·(2m−1)!!, counted from the lists here.
        let count = |n: usize| involutions(n).len() as u64;
        let perfect_of = |n: usize| involutions(n).iter().filter(|o| (0..n).all(|x| o[x] as usize != x)).count() as u64;
        assert_eq!(cert.separated, count(2 * k) * count(2 * m) - perfect_of(2 * k) * perfect_of(2 * m), "({k},{m})");
        let order = 16 * k * m * if k == m { 2 } else { 1 };
        assert_eq!(cert.group_order, order as u64);
    }
}

#[derive(Debug, Default)]
struct Seen {
    crossings: u64,
    reaching: u64,
    reaching_connected: u64,
    separated: u64,
}

#[test]
fn the_engine_agrees_with_the_walk_fiber_oracle_on_boxes() {
    let mut rng = Rng::new(31);
    let mut seen = Seen::default();
    for i in 0..60 {
        let dims = [2 + rng.below(3), 2 + rng.below(3), 2 + rng.below(2)];
        let raw = freudenthal_box(dims[0], dims[1], dims[2]).unwrap();
        let pos = raw.positions.clone().unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = match i % 3 {
            0 => pos.iter().map(|p| ((p[0] * p[1]).sin() + p[2], (p[1] + p[2]).cos() * p[0])).unzip(),
            1 => random_map(cx.n_vertices(), MapKind::Int { max: 3 + rng.below(6) as u32 }, rng.next_u64()),
            _ => random_map(cx.n_vertices(), MapKind::Float, rng.next_u64()),
        };
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let js = JacobiSet::new(&mesh);
        let jac: Vec<u32> = js.jacobi_edges().into_iter().filter(|&e| js.k(e).unwrap() >= 2).collect();
        for c in crossings(&mesh, &jac) {
            let nb = crossing_neighbourhood(&mesh, &c).unwrap();
            let [t1, t2] = &nb.outer.edges;
            let (k, m) = (t1.k.unwrap() as usize, t2.k.unwrap() as usize);
            let o = partial_partner_array(&nb.outer.partner);
            let what = format!("box {dims:?} #{i}, crossing {}x{}, outer {o:?}", c.e1, c.e2);
            seen.crossings += 1;
            // Boxes are orientable: Lemma B3 with a phase.
            assert!(orientable(k, &o), "{what}: breaks the parity rule");
            let e = evaluate(k, m, &o).unwrap();
            let reaches = nb.outer.partner.contains(&Partner::Boundary);
            seen.reaching += u64::from(reaches);
            // The decision of THEORY §3 with B ends: the fiber over the crossing
            // point is one component iff an exit-exit pair joins the edges.
            assert_eq!(nb.outer.center_components, if e.connected() { 1 } else { 2 }, "{what}");
            if !e.connected() {
                seen.separated += 1;
                continue;
            }
            nb.marked.validate().unwrap();
            assert_eq!(nb.marked.has_arcs(), reaches, "{what}");
            let engine = signature(k as u8, m as u8, &e).canonical().unwrap();
            let oracle = nb.marked.canonical().unwrap();
            assert_eq!(engine.to_text(), oracle.to_text(), "{what}");
            if reaches {
                seen.reaching_connected += 1;
            }
        }
    }
    eprintln!("{seen:?}");
    assert!(seen.reaching_connected > 10, "{seen:?}");
}
