//! Crossings whose outer fiber reaches the boundary (THEORY §3, §9.1;
//! proofs/boundary.md, Lemma B6).
//!
//! Edges `e1` (type `k`, exit points `0..2k`) and `e2` (type `m`, `2k..2k+2m`) cross;
//! the walk and quadrants are those of [`super::crossing`]. With a partial pairing
//! `O` (a point sent to `∂M` its own partner, Lemma B1), the components in quadrant
//! `(s1, s2)` are those of `M1(s1) ∪ M2(s2) ∪ O`: cycles (circles) and paths ending
//! at two points sent to `∂M` (arcs). Each touches `e1` only (`x`), `e2` only (`y`)
//! or both (`z`); the decomposition of THEORY §3 is unchanged, with every count split
//! into circles and arcs: at a Jacobi region on `e1` the singular component absorbs
//! what touches `e1` and is an arc iff one of those is; the `y` components pass
//! with their marks. The crossing is a Reeb-space singularity iff some exit–exit
//! pair joins the two edges (THEORY §3's decision: arcs to `∂M` join nothing).

use std::collections::BTreeMap;

use super::crossing::QUADRANTS;
use super::edge_boundary::Side;
use crate::error::{Error, Result};
use crate::fiber::boundary_edge::{sides, SideMatching};
use crate::fiber::edge::{inner_above, inner_below};
use crate::pairing::{for_each_partial_matching_orbit, matchings_count, open_components, partial_matchings_count};
use crate::signature::{JacobiRegion, MarkedSignature, RawSignature, RegularRegion};

/// The components of a crossing with a partial pairing: `x[s1]`, `y[s2]`,
/// `z[quadrant]` (quadrants in walk order), each as circles and arcs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CrossingBoundary {
    pub x: [Side; 2],
    pub y: [Side; 2],
    pub z: [Side; 4],
    /// Whether the singular node of `J_0 … J_3` is an arc.
    pub singular_arc: [bool; 4],
}

impl CrossingBoundary {
    /// Whether the two singular fibers are one (some component touches both edges).
    pub fn connected(&self) -> bool {
        self.z[0].circles + self.z[0].arcs > 0
    }
}

const NO: Side = Side { circles: 0, arcs: 0 };

fn add(s: &mut Side, arc: bool) {
    if arc {
        s.arcs += 1;
    } else {
        s.circles += 1;
    }
}

/// One of the two crossing edges: an interior edge of type `k`, or an edge of
/// `∂M` with `j` exit points and `v_0` above or not (proofs/boundary.md,
/// Lemma B7, Lemma B11).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CrossingEdge {
    Interior { k: u32 },
    Boundary { j: u32, first_above: bool },
}

impl CrossingEdge {
    /// Number of exit points.
    pub fn exits(&self) -> usize {
        match *self {
            CrossingEdge::Interior { k } => 2 * k as usize,
            CrossingEdge::Boundary { j, .. } => j as usize,
        }
    }

    /// The Jacobi label of the edge's regions.
    pub fn label(&self) -> u8 {
        match *self {
            CrossingEdge::Interior { k } => k as u8,
            CrossingEdge::Boundary { j, .. } => crate::jacobi::boundary_label(j as u8),
        }
    }

    /// The inner arcs above and below (the pair swap, or a boundary edge's sides).
    pub fn sides(&self) -> [SideMatching; 2] {
        match *self {
            CrossingEdge::Interior { k } => {
                let k = k as usize;
                [SideMatching { partner: inner_above(k), free_arcs: 0 }, SideMatching { partner: inner_below(k), free_arcs: 0 }]
            }
            CrossingEdge::Boundary { j, first_above } => sides(j as usize, first_above),
        }
    }

    /// Whether the edge's singular fiber lies on `∂M` (the edge does).
    pub fn on_boundary(&self) -> bool {
        matches!(self, CrossingEdge::Boundary { .. })
    }

    /// Whether its singular fiber has exit points at all (a definite edge and a
    /// fold with `j = 0` have none: a point of their own, THEORY §3).
    pub fn has_exits(&self) -> bool {
        self.exits() > 0
    }
}

/// Checks that `o` is a partial pairing of `points` exit points.
fn check(o: &[u8], points: usize) -> Result<()> {
    if o.len() != points {
        return Err(Error::Input(format!("a crossing with {points} exit points, not {}", o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= points || o[y as usize] as usize != x {
            return Err(Error::Input(format!("exit point {x}: partner {y} is not paired back")));
        }
    }
    Ok(())
}

/// Evaluates a partial pairing of a crossing of types `k` (`e1`) and `m` (`e2`),
/// both `>= 1`. O(k + m).
pub fn evaluate(k: usize, m: usize, o: &[u8]) -> Result<CrossingBoundary> {
    if k == 0 || m == 0 {
        check(o, 2 * (k + m))?;
        return Err(Error::Input("a crossing of a definite edge has no exit points to pair".into()));
    }
    evaluate_edges(CrossingEdge::Interior { k: k as u32 }, CrossingEdge::Interior { k: m as u32 }, o)
}

/// Evaluates a partial pairing of a crossing of `e1` and `e2`, interior or in
/// `∂M` (Lemma B6, with Lemma B11 for edges of `∂M`): in quadrant `(s1, s2)` the
/// components of `M1(s1) ∪ M2(s2) ∪ O`, inner arcs that end on `∂M` included,
/// plus each side's free arcs, which touch their own edge only. The singular node
/// on an edge of `∂M` is an arc. Both edges must have exit points. O(q).
pub fn evaluate_edges(e1: CrossingEdge, e2: CrossingEdge, o: &[u8]) -> Result<CrossingBoundary> {
    let q1 = e1.exits();
    check(o, q1 + e2.exits())?;
    if !e1.has_exits() || !e2.has_exits() {
        return Err(Error::Input("a crossing of an edge without exit points has nothing to pair".into()));
    }
    let (s1, s2) = (e1.sides(), e2.sides());
    let mut c = CrossingBoundary { x: [NO; 2], y: [NO; 2], z: [NO; 4], singular_arc: [false; 4] };
    // Arcs among the components touching e1 (index 0) and e2 (index 1), per quadrant.
    let mut touching_arc = [[false; 2]; 4];
    for (i, &(a, b)) in QUADRANTS.iter().enumerate() {
        let inner: Vec<u8> =
            s1[a].partner.iter().copied().chain(s2[b].partner.iter().map(|&y| y + q1 as u8)).collect();
        let (comp, arc) = open_components(&inner, o);
        let mut touches = vec![(false, false); arc.len()];
        for (p, &cc) in comp.iter().enumerate() {
            let t = &mut touches[cc as usize];
            t.0 |= p < q1;
            t.1 |= p >= q1;
        }
        let (mut x, mut y) = (NO, NO);
        for (&(t1, t2), &is_arc) in touches.iter().zip(&arc) {
            match (t1, t2) {
                (true, false) => add(&mut x, is_arc),
                (false, true) => add(&mut y, is_arc),
                _ => add(&mut c.z[i], is_arc),
            }
            touching_arc[i][0] |= t1 && is_arc;
            touching_arc[i][1] |= t2 && is_arc;
        }
        // Free arcs of a side of e1 touch e1 only, and likewise for e2.
        x.arcs += s1[a].free_arcs;
        y.arcs += s2[b].free_arcs;
        touching_arc[i][0] |= s1[a].free_arcs > 0;
        touching_arc[i][1] |= s2[b].free_arcs > 0;
        // x depends on s1 only and y on s2 only (THEORY §3); both quadrants agree.
        c.x[a] = x;
        c.y[b] = y;
    }
    // J0 on e1 between R0, R1; J1 on e2 between R1, R2; J2 on e1; J3 on e2 (R3, R0).
    let (b1, b2) = (e1.on_boundary(), e2.on_boundary());
    c.singular_arc =
        [touching_arc[0][0] || b1, touching_arc[1][1] || b2, touching_arc[2][0] || b1, touching_arc[3][1] || b2];
    Ok(c)
}

/// Orientability with `B` ends (Lemma B3): each edge's exit–exit pairs join
/// opposite parities, and for one relative phase so do the pairs between the
/// edges; points sent to `∂M` impose nothing.
pub fn orientable(k: usize, o: &[u8]) -> bool {
    orientable_split(2 * k, o)
}

/// [`orientable`] for a crossing whose first edge has `q1` exit points (interior
/// or in `∂M`: along either, in and out alternate, Lemmas B3, B8).
pub fn orientable_split(q1: usize, o: &[u8]) -> bool {
    let mut phase_ok = [true, true];
    for (x, &y) in o.iter().enumerate() {
        let y = y as usize;
        if y == x {
            continue;
        }
        let same = x % 2 == y % 2;
        if (x < q1) == (y < q1) {
            if same {
                return false;
            }
        } else {
            phase_ok[0] &= !same;
            phase_ok[1] &= same;
        }
    }
    phase_ok[0] || phase_ok[1]
}

/// The marked signature graph, as [`super::crossing::crossing_signature`] with
/// circles before arcs in every group of nodes; the `y` components leave `R_0`
/// towards `J_0` and enter `R_1` from it in the same order, which is a valid
/// matching because components with one mark and the same ends are interchangeable.
///
/// `k` and `m` are the Jacobi labels of `e1` and `e2` ([`CrossingEdge::label`]):
/// their types, or for edges of `∂M` their boundary labels.
pub fn signature(k: u8, m: u8, c: &CrossingBoundary) -> MarkedSignature {
    let marks = |s: &Side| -> Vec<bool> {
        let mut v = vec![false; s.circles as usize];
        v.resize((s.circles + s.arcs) as usize, true);
        v
    };
    let n = |s: &Side| s.circles + s.arcs;
    // J0 = e1 (s2 = above) passes y[0]; J1 = e2 (s1 = below) passes x[1];
    // J2 = e1 (s2 = below) passes y[1]; J3 = e2 (s1 = above) passes x[0].
    let passing = [c.y[0], c.x[1], c.y[1], c.x[0]];
    let labels = [k, m, k, m];
    let jacobi: Vec<JacobiRegion> =
        (0..4).map(|j| JacobiRegion { label: labels[j], nodes: 1 + n(&passing[j]), singular: 0 }).collect();
    let jacobi_arcs: Vec<Vec<bool>> =
        (0..4).map(|j| std::iter::once(c.singular_arc[j]).chain(marks(&passing[j])).collect()).collect();
    let mut regular = Vec::with_capacity(4);
    let mut regular_arcs = Vec::with_capacity(4);
    for (i, &(s1, s2)) in QUADRANTS.iter().enumerate() {
        let (mut left, mut right, mut arcs) = (Vec::new(), Vec::new(), Vec::new());
        // J_{i-1} is on e2 for i = 0, 2 and on e1 for i = 1, 3.
        let left_is_e2 = i % 2 == 0;
        for (j, a) in marks(&c.x[s1]).into_iter().enumerate() {
            // e1 only: absorbed at e1, passing at e2.
            let (l, r) = if left_is_e2 { (1 + j as u32, 0) } else { (0, 1 + j as u32) };
            left.push(l);
            right.push(r);
            arcs.push(a);
        }
        for (j, a) in marks(&c.y[s2]).into_iter().enumerate() {
            let (l, r) = if left_is_e2 { (0, 1 + j as u32) } else { (1 + j as u32, 0) };
            left.push(l);
            right.push(r);
            arcs.push(a);
        }
        for a in marks(&c.z[i]) {
            left.push(0);
            right.push(0);
            arcs.push(a);
        }
        regular.push(RegularRegion { left, right });
        regular_arcs.push(arcs);
    }
    MarkedSignature { graph: RawSignature { regular, jacobi }, regular_arcs, jacobi_arcs }
}

pub use super::edge_boundary::ClassCount;

/// Certificate of one pair of types (THEORY §6).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    pub k: u32,
    pub m: u32,
    /// `T(2k + 2m)` partial pairings, of which `(2k + 2m − 1)!!` perfect.
    pub partial_pairings: u64,
    pub perfect: u64,
    /// Pairings with a point to `∂M` whose singular fibers stay apart.
    pub separated: u64,
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Marked classes with a point sent to `∂M`, by canonical text.
pub type Classes = BTreeMap<String, ClassCount>;

/// Largest number of exit points enumerated: `T(16)` = 4.6·10⁷ pairings per
/// type pair, (2,6), (3,5), (4,4) (`T(18)` = 10⁹ would take about twenty times as long).
pub const MAX_POINTS: usize = 16;

/// What one pass over the orbits of partial pairings gives.
struct OrbitTally {
    classes: Classes,
    orbits: u64,
    orbit_sum: u64,
    /// Weight of the perfect pairings (counted, not tallied, when skipped).
    perfect: u64,
    /// Weight of the pairings whose singular fibers stay apart.
    separated: u64,
}

/// The loop both crossing enumerations share: one partial pairing per orbit of
/// `group` on `q` points, weighted by the orbit size; the connected ones tallied by
/// canonical marked text and split by orientability. With `skip_perfect` the
/// perfect pairings are only weighed (they are the closed catalogue's crossings).
fn tally_orbits(
    q: usize,
    group: &[Vec<u8>],
    skip_perfect: bool,
    evaluate: impl Fn(&[u8]) -> Result<CrossingBoundary>,
    signature: impl Fn(&CrossingBoundary) -> MarkedSignature,
    orientable: impl Fn(&[u8]) -> bool,
    what: impl Fn(&[u8]) -> String,
) -> Result<OrbitTally> {
    let mut t = OrbitTally { classes: Classes::new(), orbits: 0, orbit_sum: 0, perfect: 0, separated: 0 };
    let mut failure: Option<Error> = None;
    for_each_partial_matching_orbit(q, group, |o, size| {
        t.orbits += 1;
        t.orbit_sum += size;
        if (0..q).all(|x| o[x] as usize != x) {
            t.perfect += size;
            if skip_perfect {
                return;
            }
        }
        let c = match evaluate(o) {
            Ok(c) => c,
            Err(e) => {
                failure.get_or_insert(e);
                return;
            }
        };
        if !c.connected() {
            t.separated += size;
            return;
        }
        let text = match signature(&c).canonical() {
            Ok(s) => s.to_text(),
            Err(e) => {
                failure.get_or_insert(Error::Internal(format!("{}: {e}", what(o))));
                return;
            }
        };
        let cc = t.classes.entry(text).or_insert_with(|| ClassCount { orientable: 0, non_orientable: 0, example: o.to_vec() });
        if orientable(o) {
            cc.orientable += size;
        } else {
            cc.non_orientable += size;
        }
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(t),
    }
}

/// Enumerates the partial pairings of a crossing of types `2 <= k <= m` one per
/// orbit of the crossing group (`D_2k × D_2m`, with the edge exchange when `k = m`;
/// [`super::crossing::crossing_group`]), weighted by orbit size; tallies the
/// connected ones with a point sent to `∂M` by canonical marked signature. The
/// orbit sum must be `T(2k + 2m)` and the perfect weight `(2k + 2m − 1)!!`.
pub fn enumerate(k: usize, m: usize) -> Result<(Classes, Certificate)> {
    let q = 2 * (k + m);
    if k < 2 || m < k || q > MAX_POINTS {
        return Err(Error::Input(format!(
            "crossings with boundary pairings are enumerated for 2 <= k <= m, 2k + 2m <= {MAX_POINTS}"
        )));
    }
    let group = super::crossing::crossing_group(k, m);
    let t = tally_orbits(
        q,
        &group,
        true,
        |o| evaluate(k, m, o),
        |c| signature(k as u8, m as u8, c),
        |o| orientable(k, o),
        |o| format!("crossing {k},{m}, {o:?}"),
    )?;
    let (classes, orbits, sum, perfect, separated) = (t.classes, t.orbits, t.orbit_sum, t.perfect, t.separated);
    let total = partial_matchings_count(q).ok_or_else(|| Error::Internal("T(q) overflows".into()))?;
    if sum != total || perfect != matchings_count(q) {
        return Err(Error::Internal(format!("crossing {k},{m}: orbit sum {sum} (want {total}), perfect {perfect}")));
    }
    let cert = Certificate {
        k: k as u32,
        m: m as u32,
        partial_pairings: total,
        perfect,
        separated,
        group_order: group.len() as u64,
        orbits,
        orbit_sum: sum,
    };
    Ok((classes, cert))
}

impl CrossingEdge {
    /// The symmetries of the edge's own star acting on its exit points (Lemma B6
    /// (4), Lemma B11): the dihedral group of an interior edge; for an edge of `∂M`
    /// the path's reversal when `j` is even (it keeps the sides: both path ends lie
    /// on one side), else the identity.
    pub fn group(&self) -> Vec<Vec<u8>> {
        match *self {
            CrossingEdge::Interior { k } => crate::pairing::dihedral(2 * k as usize),
            CrossingEdge::Boundary { j, .. } => {
                let mut g = vec![(0..j as u8).collect::<Vec<u8>>()];
                if j % 2 == 0 && j > 0 {
                    g.push((0..j as u8).rev().collect());
                }
                g
            }
        }
    }
}

/// Certificate of a crossing with an edge of `∂M`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgesCertificate {
    pub e1: CrossingEdge,
    pub e2: CrossingEdge,
    /// `T(q)` partial pairings of the `q` exit points, and those whose singular
    /// fibers stay apart.
    pub partial_pairings: u64,
    pub separated: u64,
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Enumerates the crossings of `e1` and `e2`, at least one an edge of `∂M` (with
/// `v_0` above; exchanging the sides of an edge is a symmetry of the walk), both
/// with exit points, `q ≤ MAX_POINTS` exit points in all: one partial pairing per
/// orbit of the product of the edges' groups (with their exchange when `e1 = e2`),
/// weighted; connected ones tallied by canonical marked text. The orbit sum must be
/// `T(q)`.
pub fn enumerate_edges(e1: CrossingEdge, e2: CrossingEdge) -> Result<(Classes, EdgesCertificate)> {
    let (q1, q) = (e1.exits(), e1.exits() + e2.exits());
    if !e1.has_exits() || !e2.has_exits() || q > MAX_POINTS || !(e1.on_boundary() || e2.on_boundary()) {
        return Err(Error::Input(format!(
            "crossings with an edge of the boundary are enumerated for edges with exit points, {MAX_POINTS} in all"
        )));
    }
    let mut gens: Vec<Vec<u8>> = Vec::new();
    for g in e1.group() {
        gens.push(g.iter().copied().chain(q1 as u8..q as u8).collect());
    }
    for g in e2.group() {
        gens.push((0..q1 as u8).chain(g.iter().map(|&y| y + q1 as u8)).collect());
    }
    if e1 == e2 {
        gens.push((0..q as u8).map(|x| if (x as usize) < q1 { x + q1 as u8 } else { x - q1 as u8 }).collect());
    }
    let group = crate::pairing::close_group(q, &gens);
    let (l1, l2) = (e1.label(), e2.label());
    let t = tally_orbits(
        q,
        &group,
        false,
        |o| evaluate_edges(e1, e2, o),
        |c| signature(l1, l2, c),
        |o| orientable_split(q1, o),
        |o| format!("crossing {e1:?} x {e2:?}, {o:?}"),
    )?;
    let (classes, orbits, sum, separated) = (t.classes, t.orbits, t.orbit_sum, t.separated);
    let total = partial_matchings_count(q).ok_or_else(|| Error::Internal("T(q) overflows".into()))?;
    if sum != total {
        return Err(Error::Internal(format!("crossing {e1:?} x {e2:?}: orbit sum {sum}, want T({q}) = {total}")));
    }
    Ok((classes, EdgesCertificate { e1, e2, partial_pairings: total, separated, group_order: group.len() as u64, orbits, orbit_sum: sum }))
}

/// The pairs of edges [`enumerate_edges`] covers with at most `max_points` exit
/// points: interior types `k ≥ 2` and types `j ≥ 2` of `∂M`, at least one of `∂M`,
/// each unordered pair once (interior first, then by type).
pub fn boundary_crossing_types(max_points: usize) -> Vec<(CrossingEdge, CrossingEdge)> {
    let mut edges: Vec<CrossingEdge> = (2..=max_points as u32 / 2).map(|k| CrossingEdge::Interior { k }).collect();
    edges.extend((2..=max_points as u32).map(|j| CrossingEdge::Boundary { j, first_above: true }));
    let mut out = Vec::new();
    for (a, &e1) in edges.iter().enumerate() {
        for &e2 in &edges[a..] {
            if (e1.on_boundary() || e2.on_boundary()) && e1.exits() + e2.exits() <= max_points {
                out.push((e1, e2));
            }
        }
    }
    out
}

#[cfg(test)]
mod edges_tests {
    use super::*;

    /// The orbit tally against every partial pairing evaluated directly.
    #[test]
    fn orbits_of_crossings_with_boundary_edges_give_the_plain_counts() {
        for (e1, e2) in boundary_crossing_types(8) {
            let (classes, cert) = enumerate_edges(e1, e2).unwrap();
            let mut plain: BTreeMap<String, (u64, u64)> = BTreeMap::new();
            let mut sep = 0u64;
            crate::pairing::for_each_partial_matching(e1.exits() + e2.exits(), |o| {
                let c = evaluate_edges(e1, e2, o).unwrap();
                if !c.connected() {
                    sep += 1;
                    return;
                }
                let t = signature(e1.label(), e2.label(), &c).canonical().unwrap().to_text();
                let x = plain.entry(t).or_default();
                if orientable_split(e1.exits(), o) {
                    x.0 += 1;
                } else {
                    x.1 += 1;
                }
            });
            assert_eq!(sep, cert.separated, "{e1:?} x {e2:?}");
            let got: BTreeMap<String, (u64, u64)> =
                classes.iter().map(|(t, c)| (t.clone(), (c.orientable, c.non_orientable))).collect();
            assert_eq!(got, plain, "{e1:?} x {e2:?}");
        }
    }

    #[test]
    fn a_fold_crossing_an_interior_edge_by_hand() {
        // e1 interior k = 2 (points 0..4), e2 of ∂M with j = 2 (points 4, 5), v_0 above.
        // O joins 1 to 4 and sends the rest to ∂M: connected, every quadrant has arcs.
        let e1 = CrossingEdge::Interior { k: 2 };
        let e2 = CrossingEdge::Boundary { j: 2, first_above: true };
        let c = evaluate_edges(e1, e2, &[0, 4, 2, 3, 1, 5]).unwrap();
        assert!(c.connected());
        // The singular nodes on the edge of ∂M (J1, J3) are arcs whatever O does.
        assert!(c.singular_arc[1] && c.singular_arc[3]);
        let g = signature(e1.label(), e2.label(), &c);
        g.validate().unwrap();
        assert!(g.to_text().contains("Jb2"));
        // Nothing joins the edges: separated.
        assert!(!evaluate_edges(e1, e2, &[1, 0, 3, 2, 5, 4]).unwrap().connected());
    }
}
