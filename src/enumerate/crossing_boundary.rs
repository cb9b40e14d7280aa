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
use crate::fiber::edge::{inner_above, inner_below};
use crate::pairing::{for_each_partial_matching_orbit, matchings_count, partial_matchings_count};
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

/// Inner matching of quadrant `(s1, s2)` on all `2k + 2m` exit points.
fn quadrant_inner(k: usize, m: usize, s1: usize, s2: usize) -> Vec<u8> {
    let m1 = if s1 == 0 { inner_above(k) } else { inner_below(k) };
    let m2 = if s2 == 0 { inner_above(m) } else { inner_below(m) };
    m1.into_iter().chain(m2.into_iter().map(|y| y + 2 * k as u8)).collect()
}

/// The components of `inner ∪ o` as `(touches e1, touches e2, arc)`, points below
/// `q1` being `e1`'s: paths from their fixed ends first, then cycles.
fn components(inner: &[u8], o: &[u8], q1: usize) -> Vec<(bool, bool, bool)> {
    let n = o.len();
    let mut seen = vec![false; n];
    let mut out = Vec::new();
    for arc in [true, false] {
        for start in 0..n {
            if seen[start] || (arc && o[start] as usize != start) {
                continue;
            }
            let (mut t1, mut t2) = (false, false);
            let mut x = start;
            loop {
                let y = inner[x] as usize;
                for p in [x, y] {
                    seen[p] = true;
                    t1 |= p < q1;
                    t2 |= p >= q1;
                }
                let next = o[y] as usize;
                if next == y || next == start {
                    break;
                }
                x = next;
            }
            out.push((t1, t2, arc));
        }
    }
    out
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
    check(o, 2 * (k + m))?;
    if k == 0 || m == 0 {
        return Err(Error::Input("a crossing of a definite edge has no exit points to pair".into()));
    }
    let q1 = 2 * k;
    let mut c = CrossingBoundary { x: [NO; 2], y: [NO; 2], z: [NO; 4], singular_arc: [false; 4] };
    // Arcs among the components touching e1 (index 0) and e2 (index 1), per quadrant.
    let mut touching_arc = [[false; 2]; 4];
    for (i, &(s1, s2)) in QUADRANTS.iter().enumerate() {
        let (mut x, mut y) = (NO, NO);
        for (t1, t2, arc) in components(&quadrant_inner(k, m, s1, s2), o, q1) {
            match (t1, t2) {
                (true, false) => add(&mut x, arc),
                (false, true) => add(&mut y, arc),
                _ => add(&mut c.z[i], arc),
            }
            touching_arc[i][0] |= t1 && arc;
            touching_arc[i][1] |= t2 && arc;
        }
        // x depends on s1 only and y on s2 only (THEORY §3); both quadrants agree.
        c.x[s1] = x;
        c.y[s2] = y;
    }
    // J0 on e1 between R0, R1; J1 on e2 between R1, R2; J2 on e1; J3 on e2 (R3, R0).
    c.singular_arc = [touching_arc[0][0], touching_arc[1][1], touching_arc[2][0], touching_arc[3][1]];
    Ok(c)
}

/// Orientability with `B` ends (Lemma B3): each edge's exit–exit pairs join
/// opposite parities, and for one relative phase so do the pairs between the
/// edges; points sent to `∂M` impose nothing.
pub fn orientable(k: usize, o: &[u8]) -> bool {
    let q1 = 2 * k;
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
    let mut classes = Classes::new();
    let (mut orbits, mut sum, mut perfect, mut separated) = (0u64, 0u64, 0u64, 0u64);
    let mut failure: Option<Error> = None;
    for_each_partial_matching_orbit(q, &group, |o, size| {
        orbits += 1;
        sum += size;
        if (0..q).all(|x| o[x] as usize != x) {
            perfect += size;
            return;
        }
        let c = match evaluate(k, m, o) {
            Ok(c) => c,
            Err(e) => {
                failure.get_or_insert(e);
                return;
            }
        };
        if !c.connected() {
            separated += size;
            return;
        }
        let text = match signature(k as u8, m as u8, &c).canonical() {
            Ok(s) => s.to_text(),
            Err(e) => {
                failure.get_or_insert(Error::Internal(format!("crossing {k},{m}, {o:?}: {e}")));
                return;
            }
        };
        let cc = classes.entry(text).or_insert_with(|| ClassCount { orientable: 0, non_orientable: 0, example: o.to_vec() });
        if orientable(k, o) {
            cc.orientable += size;
        } else {
            cc.non_orientable += size;
        }
    });
    if let Some(e) = failure {
        return Err(e);
    }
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
