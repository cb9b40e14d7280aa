//! Simplifying a Reeb space through the catalogue's transitions (THEORY §9.4).
//!
//! One step removes the least important 2-sheet `S` below the goal whose
//! removal is *permitted* everywhere on its boundary:
//! * at every singular point whose walk shows `S`, the catalogue's rule of
//!   THEORY §5 ([`crate::catalog::simplify::remove_sheets`], every node of `S` at
//!   once) must leave an entry of the catalogue, a regular point, or nothing (the
//!   point belonged to `S` alone);
//! * along every Jacobi curve `S` is attached to, the same rule on the curve's
//!   edge neighbourhood must leave an edge entry, a regular sheet (the curve
//!   vanishes, and the two sheets across it merge), or nothing.
//!
//! A removal that is not permitted somewhere leaves `S` in place, and
//! [`Blocked`] says where and why; it is tried again once a later removal
//! changes a point or curve it meets.
//!
//! **Checked after every step** ([`recompute`]): the walk of every singular point
//! the step touched is recomputed from the simplified complex itself — its
//! original walk, with the nodes of removed sheets deleted, the Jacobi regions
//! of vanished curves dissolved and the sheets named by the merges that the
//! *curves* decided — and its canonical graph must be the one the point's
//! transition gave. The two agree only if the local rule and the global gluing
//! do (proofs/global-simplification.md, "Local and global removal"). A disagreement is
//! an error, not a result.
//!
//! Marked kinds (a point or curve whose fibers reach `∂M`, or on `∂M`) go by
//! the marked rule ([`crate::catalog::simplify::remove_sheets_marked`],
//! proofs/simplification.md), their walks marked from the sheets' fibers.
//!
//! Complexity: a heap of sheets by measure; a step costs the walks of the
//! points on the sheet's boundary, one removal and one lookup each, plus the
//! merges (smaller sets into larger).

pub mod measure;
pub mod recompute;

use std::cmp::Reverse;
use std::collections::{BTreeSet, BinaryHeap};

use crate::bivariate::exact::Rational;
use crate::catalog::lookup::Index;
use crate::catalog::simplify::{remove_sheets, remove_sheets_marked, MarkedRemoval, Removal};
use crate::error::{Error, Result};
use crate::jacobi::BOUNDARY_LABEL;
use crate::signature::{MarkedSignature, RawSignature};
use crate::union_find::UnionFind;

use super::{Fibers, ReebSpace};
pub use measure::{Goal, Measure};
use recompute::{project, Projected};

/// What a removal does at one singular point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PointChange {
    /// It stays singular, now with this entry's neighbourhood (every entry id
    /// with the result's canonical graph, of any kind).
    Entry(Vec<String>),
    /// Its neighbourhood became that of a point on a Jacobi curve (an edge
    /// entry; a vertex the curve passes, or a crossing one of whose edges became
    /// regular): it is no 0-sheet any more, and its two curves join.
    Passage(Vec<String>),
    /// It became a regular point of one sheet.
    Regular,
    /// Nothing is left there: every sheet through it was removed.
    Gone,
}

/// One step of the hierarchy.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The sheet removed: the least input id among the sheets merged into it.
    pub sheet: u32,
    /// Its measure when it was removed.
    pub measure: Rational,
    /// The singular points on its boundary (input ids), what each was and became.
    pub points: Vec<(u32, String, PointChange)>,
    /// The Jacobi curves (input ids) that vanished.
    pub curves: Vec<u32>,
    /// The pairs of sheets (least input ids) merged across them.
    pub merges: Vec<[u32; 2]>,
    /// Sheets left after the step.
    pub sheets_left: usize,
}

/// A sheet below the goal whose removal is not permitted (at the end).
#[derive(Clone, Debug, PartialEq)]
pub struct Blocked {
    pub sheet: u32,
    pub measure: Rational,
    /// Where and why, one line each.
    pub reasons: Vec<String>,
}

/// The result: the hierarchy of removals and the simplified Reeb space.
#[derive(Clone, Debug)]
pub struct Simplification {
    pub goal: Goal,
    pub steps: Vec<Step>,
    pub blocked: Vec<Blocked>,
    /// How many point walks were recomputed from the complex and compared.
    pub checked: usize,
    /// The simplified Reeb space, in the same form as the input (ids renumbered;
    /// [`Simplified::sheet_of`] maps input sheets to its sheets).
    pub reeb: ReebSpace,
    pub map: Simplified,
}

/// How the input's cells map to the simplified Reeb space's.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Simplified {
    /// Per input sheet: its sheet in the simplified space, `None` if removed.
    pub sheet_of: Vec<Option<u32>>,
    /// Per input sheet removed: the simplified sheet its domain region goes to
    /// (the largest neighbour by the measure when it was removed, as TTK gives a
    /// removed sheet's tetrahedra to its largest neighbour), `None` when it had
    /// no neighbour left (a whole component removed).
    pub absorbed_by: Vec<Option<u32>>,
    /// Per input curve: its curve in the simplified space, `None` if it vanished.
    pub curve_of: Vec<Option<u32>>,
    /// Per input point: its point in the simplified space, `None` if it is none.
    pub point_of: Vec<Option<u32>>,
}

/// The complex while sheets are removed. Sheets, curves and points keep their
/// input ids; merged sheets (curves) are classes of a union-find.
struct State<'a> {
    rs: &'a ReebSpace,
    sheets: UnionFind,
    /// Per sheet class root: removed.
    removed: Vec<bool>,
    /// What `measure` measures.
    by: Measure,
    /// Per sheet class root: its measure.
    measure: Vec<Rational>,
    /// Per sheet class root: the points and curves whose neighbourhood shows it.
    points_of: Vec<BTreeSet<u32>>,
    curves_of: Vec<BTreeSet<u32>>,
    /// Per class root: the least input id (the name in the output).
    least: Vec<u32>,
    curves: UnionFind,
    curve_alive: Vec<bool>,
    /// Per curve class root: attached sheets per side (input ids, resolved on use).
    sides: Vec<[Vec<(u32, bool)>; 2]>,
    point_alive: Vec<bool>,
    /// Per point: its walk in the current complex (labels: input sheet ids).
    walks: Vec<super::walk::Walk>,
    ray_curves: Vec<Vec<u32>>,
    outcome: Vec<String>,
    alive_sheets: usize,
    /// Per sheet class root: the neighbourhood changed since it was blocked.
    version: Vec<u32>,
}

/// What a permitted removal will do.
struct Plan {
    points: Vec<(u32, PointChange, Option<Expect>)>,
    curves: Vec<(u32, CurveChange)>,
}

/// The canonical graph a point's transition leaves, to compare with the
/// recomputed walk.
enum Expect {
    Plain(RawSignature),
    Marked(MarkedSignature),
}

enum CurveChange {
    Stays([Vec<(u32, bool)>; 2]),
    /// Vanishes; the two sheets across it (roots) merge.
    Merges(u32, u32),
    Gone,
}

/// Simplifies `rs` toward `goal`, naming every new neighbourhood in `cat`.
pub fn simplify(rs: &ReebSpace, cat: &Index, goal: &Goal) -> Result<Simplification> {
    let mut st = State::new(rs, goal)?;
    let mut heap: BinaryHeap<Reverse<(Rational, u32, u32)>> = BinaryHeap::new();
    for s in 0..rs.sheets.len() as u32 {
        heap.push(Reverse((st.measure[s as usize].clone(), s, 0)));
    }
    let mut steps = Vec::new();
    let mut blocked: Vec<Option<Blocked>> = vec![None; rs.sheets.len()];
    let mut checked = 0;
    while let Some(Reverse((m, s, v))) = heap.pop() {
        if st.sheets.find(s) != s || st.removed[s as usize] || v != st.version[s as usize] || m != st.measure[s as usize] {
            continue;
        }
        if !goal.wants(&m, st.alive_sheets) {
            // The heap is in measure order and the sheets left only get fewer:
            // nothing after this is wanted either.
            break;
        }
        match st.plan(s, cat)? {
            Err(reasons) => blocked[s as usize] = Some(Blocked { sheet: st.least[s as usize], measure: m, reasons }),
            Ok(plan) => {
                if let Goal::Keep { sheets, .. } = goal {
                    // Merges across vanished curves also take sheets away: a
                    // removal that would leave fewer than asked for is skipped.
                    if st.alive_sheets < sheets + 1 + st.merges_of(&plan) {
                        continue;
                    }
                }
                blocked[s as usize] = None;
                let (step, touched, check) = st.apply(s, m, plan)?;
                checked += check;
                for r in touched {
                    let r = st.sheets.find(r);
                    if !st.removed[r as usize] {
                        st.version[r as usize] += 1;
                        blocked[r as usize] = None;
                        heap.push(Reverse((st.measure[r as usize].clone(), r, st.version[r as usize])));
                    }
                }
                steps.push(step);
            }
        }
    }
    // Every point is recomputed once more from the input walks, at the end.
    checked += st.check_all()?;
    // A sheet blocked once and merged or removed later is no longer blocked.
    let mut blocked: Vec<Blocked> = blocked
        .into_iter()
        .enumerate()
        .filter(|&(s, _)| st.sheets.find(s as u32) == s as u32 && !st.removed[s])
        .filter_map(|(_, b)| b)
        .collect();
    blocked.sort_by(|a, b| (&a.measure, a.sheet).cmp(&(&b.measure, b.sheet)));
    let (reeb, map) = st.output();
    Ok(Simplification { goal: goal.clone(), steps, blocked, checked, reeb, map })
}

/// Tries to remove the sheets `order` (input ids) one after the other, each once
/// (a sheet merged into an earlier one, or removed with it, is skipped): the
/// hierarchy of a given order, with the same checks as [`simplify`]. Removals of
/// sheets whose boundaries share no point or curve commute (THEORY §9.4
/// **[check]**; tests/simplification.rs).
pub fn remove_in_order(rs: &ReebSpace, cat: &Index, order: &[u32]) -> Result<Simplification> {
    let goal = Goal::Keep { measure: Measure::Area, sheets: 0 };
    let mut st = State::new(rs, &goal)?;
    let (mut steps, mut blocked, mut checked) = (Vec::new(), Vec::new(), 0);
    let mut tried = vec![false; rs.sheets.len()];
    for &s in order {
        if s as usize >= rs.sheets.len() {
            return Err(Error::Input(format!("sheet {s}: the Reeb space has {} sheets", rs.sheets.len())));
        }
        let r = st.sheets.find(s);
        if st.removed[r as usize] || std::mem::replace(&mut tried[s as usize], true) {
            continue;
        }
        let m = st.measure[r as usize].clone();
        match st.plan(r, cat)? {
            Err(reasons) => blocked.push(Blocked { sheet: st.least[r as usize], measure: m, reasons }),
            Ok(plan) => {
                let (step, _, check) = st.apply(r, m, plan)?;
                checked += check;
                steps.push(step);
            }
        }
    }
    checked += st.check_all()?;
    let (reeb, map) = st.output();
    Ok(Simplification { goal, steps, blocked, checked, reeb, map })
}

impl<'a> State<'a> {
    fn new(rs: &'a ReebSpace, goal: &Goal) -> Result<State<'a>> {
        let n = rs.sheets.len();
        let measure = rs.sheets.iter().map(|s| goal.measure().of(s)).collect::<Result<Vec<_>>>()?;
        let mut points_of = vec![BTreeSet::new(); n];
        let mut curves_of = vec![BTreeSet::new(); n];
        for p in &rs.points {
            for r in p.walk.regions.iter() {
                for &s in &r.sheets {
                    points_of[s as usize].insert(p.id);
                }
            }
        }
        for c in &rs.curves {
            for &(s, _) in c.sides.iter().flatten() {
                curves_of[s as usize].insert(c.id);
            }
        }
        Ok(State {
            rs,
            sheets: UnionFind::new(n),
            removed: vec![false; n],
            by: goal.measure(),
            measure,
            points_of,
            curves_of,
            least: (0..n as u32).collect(),
            curves: UnionFind::new(rs.curves.len()),
            curve_alive: vec![true; rs.curves.len()],
            sides: rs.curves.iter().map(|c| c.sides.clone()).collect(),
            point_alive: vec![true; rs.points.len()],
            walks: rs.points.iter().map(|p| p.walk.clone()).collect(),
            ray_curves: rs.points.iter().map(|p| p.ray_curves.clone()).collect(),
            outcome: rs.points.iter().map(|p| super::outcome_name(&p.item.outcome)).collect(),
            alive_sheets: n,
            version: vec![0; n],
        })
    }

    /// The plan of removing sheet class `s`, or why it is not permitted.
    fn plan(&mut self, s: u32, cat: &Index) -> Result<std::result::Result<Plan, Vec<String>>> {
        let mut reasons = Vec::new();
        let mut plan = Plan { points: Vec::new(), curves: Vec::new() };
        for p in self.points_of[s as usize].clone() {
            if !self.point_alive[p as usize] {
                continue;
            }
            let item = &self.rs.points[p as usize].item;
            let at = format!("P{p} ({}, {})", item.simplex, self.outcome[p as usize]);
            let w = &self.walks[p as usize].clone();
            let mut nodes = Vec::new();
            let mut marked = item.kind.is_marked();
            marked |= w.regions.iter().any(|r| r.arcs.iter().any(|&a| a));
            for (t, r) in w.regions.iter().step_by(2).enumerate() {
                for (k, &x) in r.sheets.iter().enumerate() {
                    let root = self.sheets.find(x);
                    if root == s {
                        nodes.push((t, k));
                    }
                }
            }
            if nodes.is_empty() {
                continue;
            }
            let outcome = if marked {
                let sig = self.marked_walk(w).map_err(|e| Error::Internal(format!("{at}: {e}")))?;
                let removal = remove_sheets_marked(&sig, &nodes)
                    .ok_or_else(|| Error::Internal(format!("{at}: the sheet's nodes {nodes:?} are not in its marked walk")))?;
                marked_outcome(cat, removal)?
            } else {
                let removal = remove_sheets(&w.graph, &nodes)
                    .ok_or_else(|| Error::Internal(format!("{at}: the sheet's nodes {nodes:?} are not in its walk")))?;
                plain_outcome(cat, removal)?
            };
            match outcome {
                Ok((change, expect)) => plan.points.push((p, change, expect)),
                Err(why) => reasons.push(format!("{at}: {why}")),
            }
        }
        for c in self.curves_of[s as usize].clone() {
            let c = self.curves.find(c);
            if !self.curve_alive[c as usize] || plan.curves.iter().any(|(x, _)| *x == c) {
                continue;
            }
            let label = self.rs.curves[c as usize].label;
            let at = format!("curve {c} ({})", crate::jacobi::label_text(label));
            let sides: [Vec<(u32, bool)>; 2] = self.sides[c as usize].clone().map(|v| v.into_iter().map(|(x, a)| (self.sheets.find(x), a)).collect());
            let gone: [usize; 2] = [0, 1].map(|i| sides[i].iter().filter(|&&(x, _)| x == s).count());
            if gone == [0, 0] {
                continue;
            }
            let graph = crate::enumerate::edge::edge_signature(label, sides[0].len() as u32, sides[1].len() as u32);
            let nodes: Vec<(usize, usize)> = (0..2).flat_map(|i| (0..gone[i]).map(move |k| (i, k))).collect();
            let left: [Vec<(u32, bool)>; 2] = sides.clone().map(|v| v.into_iter().filter(|&(x, _)| x != s).collect());
            let marked = label >= BOUNDARY_LABEL || sides.iter().flatten().any(|&(_, a)| a);
            let outcome = if marked {
                // The sheet's nodes first in each side, as `nodes` names them.
                let ordered: [Vec<(u32, bool)>; 2] = [0, 1].map(|i| {
                    let mut v = sides[i].clone();
                    v.sort_by_key(|&(x, _)| x != s);
                    v
                });
                let region = |v: &[(u32, bool)]| super::walk::WalkRegion { label: None, sheets: v.iter().map(|p| p.0).collect(), arcs: v.iter().map(|p| p.1).collect() };
                let jacobi = super::walk::WalkRegion { label: Some(label), sheets: Vec::new(), arcs: Vec::new() };
                let walk = super::walk::Walk {
                    graph: graph.clone(),
                    regions: vec![region(&ordered[0]), jacobi.clone(), region(&ordered[1]), jacobi],
                    rays: vec![0, 1],
                };
                let sig = self.marked_walk(&walk).map_err(|e| Error::Internal(format!("{at}: {e}")))?;
                let removal = remove_sheets_marked(&sig, &nodes).ok_or_else(|| Error::Internal(format!("{at}: no such nodes")))?;
                marked_outcome(cat, removal)?
            } else {
                plain_outcome(cat, remove_sheets(&graph, &nodes).ok_or_else(|| Error::Internal(format!("{at}: no such nodes")))?)?
            };
            match outcome {
                Ok((PointChange::Entry(_) | PointChange::Passage(_), _)) => plan.curves.push((c, CurveChange::Stays(left))),
                Ok((PointChange::Regular, _)) => plan.curves.push((c, CurveChange::Merges(left[0][0].0, left[1][0].0))),
                Ok((PointChange::Gone, _)) => plan.curves.push((c, CurveChange::Gone)),
                Err(why) => reasons.push(format!("{at}: {why}")),
            }
        }
        Ok(if reasons.is_empty() { Ok(plan) } else { Err(reasons) })
    }

    /// Applies a permitted plan; returns the step, the sheets whose neighbourhood
    /// changed, and how many walks were recomputed and compared.
    fn apply(&mut self, s: u32, m: Rational, plan: Plan) -> Result<(Step, Vec<u32>, usize)> {
        self.removed[s as usize] = true;
        self.alive_sheets -= 1;
        let mut touched: BTreeSet<u32> = BTreeSet::new();
        let mut step = Step { sheet: self.least[s as usize], measure: m, points: Vec::new(), curves: Vec::new(), merges: Vec::new(), sheets_left: 0 };
        for (c, change) in plan.curves {
            match change {
                CurveChange::Stays(sides) => self.sides[c as usize] = sides,
                CurveChange::Gone => {
                    self.curve_alive[c as usize] = false;
                    step.curves.push(c);
                }
                CurveChange::Merges(a, b) => {
                    self.curve_alive[c as usize] = false;
                    step.curves.push(c);
                    let (a, b) = (self.sheets.find(a), self.sheets.find(b));
                    if a != b {
                        step.merges.push([self.least[a as usize], self.least[b as usize]]);
                        self.merge_sheets(a, b);
                    }
                }
            }
        }
        for &(p, ref change, _) in &plan.points {
            if let PointChange::Passage(_) = change {
                let rays = &self.ray_curves[p as usize];
                let ends: Vec<u32> = rays.iter().map(|&c| self.curves.find(c)).filter(|&c| self.curve_alive[c as usize]).collect();
                let [a, b] = ends[..] else {
                    return Err(Error::Internal(format!("P{p}: a passage with {} Jacobi regions", ends.len())));
                };
                let key = |st: &mut State, c: u32| -> Vec<u32> {
                    let mut v: Vec<u32> = st.sides[c as usize].iter().flatten().map(|&(x, _)| st.sheets.find(x)).collect();
                    v.sort_unstable();
                    v
                };
                if key(self, a) != key(self, b) {
                    return Err(Error::Internal(format!("P{p} became a passage, but its two curves carry different sheets")));
                }
                if a != b {
                    // Both carry the same sheets (checked above): the root keeps its sides.
                    let r = self.curves.union_roots(a, b);
                    self.curve_alive[r as usize] = self.curve_alive[a as usize] && self.curve_alive[b as usize];
                }
            }
        }
        let mut checked = 0;
        for (p, change, graph) in plan.points {
            for r in &self.walks[p as usize].regions {
                touched.extend(r.sheets.iter().copied());
            }
            let from = self.outcome[p as usize].clone();
            let recomputed = self.recompute(p)?;
            checked += 1;
            let agree = match (&change, &recomputed, &graph) {
                (PointChange::Entry(_) | PointChange::Passage(_), Projected::Walk(w, _), Some(Expect::Plain(g))) => w.graph.canonical() == *g,
                (PointChange::Entry(_) | PointChange::Passage(_), Projected::Walk(w, _), Some(Expect::Marked(g))) => {
                    self.marked_walk(w).and_then(|m| m.canonical()).is_ok_and(|m| m == *g)
                }
                (PointChange::Regular, Projected::Cycles(1), _) | (PointChange::Gone, Projected::Cycles(0), _) => true,
                _ => false,
            };
            if !agree {
                return Err(Error::Internal(format!(
                    "removing sheet {}: at P{p} the catalogue's transition gives {change:?}, the simplified complex {}",
                    self.least[s as usize],
                    recomputed.describe()
                )));
            }
            match (&change, recomputed) {
                (PointChange::Entry(ids), Projected::Walk(w, rays)) => {
                    self.outcome[p as usize] = ids[0].clone();
                    self.walks[p as usize] = w;
                    self.ray_curves[p as usize] = rays;
                }
                _ => self.point_alive[p as usize] = false,
            }
            step.points.push((p, from, change));
        }
        for c in self.curves_of[s as usize].clone() {
            let c = self.curves.find(c);
            for &(x, _) in self.sides[c as usize].iter().flatten() {
                touched.insert(x);
            }
        }
        step.sheets_left = self.alive_sheets;
        Ok((step, touched.into_iter().collect(), checked))
    }

    /// How many sheets the plan's merges join away (a chain of merges counts
    /// each link).
    fn merges_of(&mut self, plan: &Plan) -> usize {
        let mut joined: Vec<(u32, u32)> = Vec::new();
        let mut root = std::collections::HashMap::new();
        fn find(root: &mut std::collections::HashMap<u32, u32>, mut x: u32) -> u32 {
            while let Some(&y) = root.get(&x) {
                x = y;
            }
            x
        }
        for (_, change) in &plan.curves {
            if let CurveChange::Merges(a, b) = *change {
                let (a, b) = (self.sheets.find(a), self.sheets.find(b));
                let (a, b) = (find(&mut root, a), find(&mut root, b));
                if a != b {
                    root.insert(a, b);
                    joined.push((a, b));
                }
            }
        }
        joined.len()
    }

    /// A walk with its marks: a regular or passing node's is its fiber
    /// component's, as the walk read it; a singular node of a fold of `∂M` is an arc, one of an interior
    /// label when its partners are (proofs/simplification.md, Lemma S1).
    fn marked_walk(&self, w: &super::walk::Walk) -> std::result::Result<MarkedSignature, String> {
        let g = &w.graph;
        let m = g.m();
        let regular_arcs: Vec<Vec<bool>> = (0..m).map(|t| w.regions[2 * t].arcs.clone()).collect();
        let mut jacobi_arcs = Vec::with_capacity(m);
        for t in 0..m {
            let j = &g.jacobi[t];
            let next = (t + 1) % m;
            let partner_arc = (0..g.regular[t].right.len()).any(|k| g.regular[t].right[k] == j.singular && regular_arcs[t][k])
                || (0..g.regular[next].left.len()).any(|k| g.regular[next].left[k] == j.singular && regular_arcs[next][k]);
            let mut marks = vec![j.label >= BOUNDARY_LABEL || partner_arc];
            marks.extend(w.regions[2 * t + 1].arcs.iter().copied());
            jacobi_arcs.push(marks);
        }
        let sig = MarkedSignature { graph: g.clone(), regular_arcs, jacobi_arcs };
        sig.validate()?;
        Ok(sig)
    }

    fn merge_sheets(&mut self, a: u32, b: u32) {
        let r = self.sheets.union_roots(a, b);
        let o = if r == a { b } else { a };
        let (ro, oo) = (r as usize, o as usize);
        let om = std::mem::replace(&mut self.measure[oo], Rational::from_integer(0.into()));
        self.measure[ro] += om;
        let (op, oc) = (std::mem::take(&mut self.points_of[oo]), std::mem::take(&mut self.curves_of[oo]));
        self.points_of[ro].extend(op);
        self.curves_of[ro].extend(oc);
        self.least[ro] = self.least[ro].min(self.least[oo]);
        self.alive_sheets -= 1;
    }

    /// Point `p`'s walk recomputed from the complex (its input walk and the
    /// current sheets and curves).
    fn recompute(&mut self, p: u32) -> Result<Projected> {
        let pt = &self.rs.points[p as usize];
        let (sheets, removed, curves, alive) = (&mut self.sheets, &self.removed, &mut self.curves, &self.curve_alive);
        project(
            &pt.walk,
            &pt.ray_curves,
            &mut |x| {
                let r = sheets.find(x);
                (!removed[r as usize]).then_some(r)
            },
            &mut |c| {
                let r = curves.find(c);
                alive[r as usize].then_some(r)
            },
        )
        .map_err(|e| Error::Internal(format!("P{p}: {e}")))
    }

    /// Every point still singular recomputed from the complex and compared with
    /// the walk its transitions left.
    fn check_all(&mut self) -> Result<usize> {
        let mut n = 0;
        for p in 0..self.rs.points.len() as u32 {
            let rec = self.recompute(p)?;
            let ok = match (&rec, self.point_alive[p as usize]) {
                (Projected::Walk(w, _), true) => w.graph.canonical() == self.walks[p as usize].graph.canonical(),
                (Projected::Cycles(_), false) => true,
                // A point that became a passage keeps Jacobi regions.
                (Projected::Walk(..), false) => true,
                (Projected::Cycles(_), true) => false,
            };
            if !ok {
                return Err(Error::Internal(format!("P{p}: the simplified complex reads {}, the transitions left another walk", rec.describe())));
            }
            n += 1;
        }
        Ok(n)
    }

    /// The simplified Reeb space and the map from the input's cells.
    fn output(mut self) -> (ReebSpace, Simplified) {
        let rs = self.rs;
        let n = rs.sheets.len();
        let mut map = Simplified { sheet_of: vec![None; n], absorbed_by: vec![None; n], curve_of: vec![None; rs.curves.len()], point_of: vec![None; rs.points.len()] };
        let roots: Vec<u32> = (0..n as u32).map(|s| self.sheets.find(s)).collect();
        // Simplified sheets in order of their least input id.
        let mut new_id = vec![u32::MAX; n];
        let mut sheets: Vec<super::Sheet> = Vec::new();
        for s in 0..n {
            let r = roots[s] as usize;
            if self.removed[r] {
                continue;
            }
            if new_id[r] == u32::MAX {
                new_id[r] = sheets.len() as u32;
                let mut sh = rs.sheets[s].clone();
                sh.id = new_id[r];
                sh.faces = 0;
                // The class's measure is its area, summed as the merges went
                // (summing the members' exact areas again costs as much).
                sh.area = match self.by {
                    Measure::Area => self.measure[r].clone(),
                    Measure::Volume => Rational::from_integer(0.into()),
                };
                sh.tets = rs.sheets[s].tets.as_ref().map(|_| Vec::new());
                sheets.push(sh);
            }
            let out = &mut sheets[new_id[r] as usize];
            out.faces += rs.sheets[s].faces;
            if self.by != Measure::Area {
                out.area += &rs.sheets[s].area;
            }
            if rs.sheets[s].fibers == Fibers::Arcs {
                out.fibers = Fibers::Arcs;
            }
            if let (Some(t), Some(add)) = (out.tets.as_mut(), rs.sheets[s].tets.as_ref()) {
                t.extend(add);
            }
            map.sheet_of[s] = Some(new_id[r]);
        }
        for sh in &mut sheets {
            if let Some(t) = sh.tets.as_mut() {
                t.sort_unstable();
                t.dedup();
            }
        }
        let live = |x: u32, roots: &[u32], removed: &[bool], new_id: &[u32]| -> Option<u32> {
            let r = roots[x as usize] as usize;
            (!removed[r]).then(|| new_id[r])
        };
        // A removed sheet's domain region goes to its largest live neighbour: the
        // sheets on the input walks and curves it is on.
        let mut near: Vec<Vec<u32>> = vec![Vec::new(); n];
        for p in &rs.points {
            let all: Vec<u32> = p.walk.regions.iter().flat_map(|r| r.sheets.iter().copied()).collect();
            for &s in &all {
                if map.sheet_of[s as usize].is_none() {
                    near[s as usize].extend(&all);
                }
            }
        }
        for c in &rs.curves {
            for &s in &c.sheets {
                if map.sheet_of[s as usize].is_none() {
                    near[s as usize].extend(&c.sheets);
                }
            }
        }
        for s in 0..n {
            if map.sheet_of[s].is_some() {
                continue;
            }
            map.absorbed_by[s] = near[s]
                .iter()
                .filter_map(|&x| live(x, &roots, &self.removed, &new_id))
                .max_by(|a, b| (&sheets[*a as usize].area, Reverse(*a)).cmp(&(&sheets[*b as usize].area, Reverse(*b))));
        }
        // Curves: live classes, in order of their least input id.
        let mut curves: Vec<super::JacobiCurve> = Vec::new();
        let mut curve_new = vec![u32::MAX; rs.curves.len()];
        for c in 0..rs.curves.len() {
            let r = self.curves.find(c as u32) as usize;
            if !self.curve_alive[r] {
                continue;
            }
            if curve_new[r] == u32::MAX {
                curve_new[r] = curves.len() as u32;
                let sides = self.sides[r].clone().map(|v| {
                    let mut v: Vec<(u32, bool)> = v.into_iter().filter_map(|(x, a)| live(x, &roots, &self.removed, &new_id).map(|y| (y, a))).collect();
                    v.sort_unstable();
                    v
                });
                let mut all: Vec<u32> = sides.iter().flatten().map(|p| p.0).collect();
                all.sort_unstable();
                all.dedup();
                curves.push(super::JacobiCurve { id: curve_new[r], label: rs.curves[c].label, edges: Vec::new(), arcs: 0, sheets: all, sides, ends: Vec::new(), entries: Vec::new() });
            }
            let out = &mut curves[curve_new[r] as usize];
            out.edges.extend(&rs.curves[c].edges);
            out.arcs += rs.curves[c].arcs;
            out.entries.extend(rs.curves[c].entries.iter().cloned());
            map.curve_of[c] = Some(curve_new[r]);
        }
        // Points still singular.
        let mut points: Vec<super::SingularPoint> = Vec::new();
        for p in 0..rs.points.len() {
            if !self.point_alive[p] {
                continue;
            }
            let mut pt = rs.points[p].clone();
            pt.id = points.len() as u32;
            let mut walk = self.walks[p].clone();
            for r in &mut walk.regions {
                for x in &mut r.sheets {
                    *x = live(*x, &roots, &self.removed, &new_id).unwrap_or(u32::MAX);
                }
            }
            pt.ray_curves = self.ray_curves[p].iter().map(|&c| curve_new[self.curves.find(c) as usize]).collect();
            pt.local_signature = walk.graph.canonical().to_text();
            if self.outcome[p] != super::outcome_name(&pt.item.outcome) {
                pt.item.outcome = crate::classify::Outcome::Found(self.outcome[p].clone());
                pt.item.signature = pt.local_signature.clone();
            }
            pt.walk = walk;
            pt.curves = pt.ray_curves.clone();
            pt.curves.sort_unstable();
            pt.curves.dedup();
            map.point_of[p] = Some(pt.id);
            points.push(pt);
        }
        for c in &mut curves {
            c.edges.sort_unstable();
            c.edges.dedup();
            c.entries.sort();
            c.entries.dedup();
        }
        for pt in &points {
            for &c in &pt.curves {
                curves[c as usize].ends.push(pt.id);
            }
        }
        for c in &mut curves {
            c.ends.sort_unstable();
            c.ends.dedup();
        }
        let mut range = rs.range.clone();
        range.faces = range
            .faces
            .into_iter()
            .filter_map(|(poly, ids)| {
                let ids: Vec<u32> = ids.into_iter().filter_map(|x| live(x, &roots, &self.removed, &new_id)).collect();
                (!ids.is_empty()).then_some((poly, ids))
            })
            .collect();
        range.arcs = range
            .arcs
            .into_iter()
            .filter_map(|(a, b, l, c)| {
                if c == u32::MAX {
                    return None;
                }
                let r = self.curves.find(c) as usize;
                self.curve_alive[r].then(|| (a, b, l, curve_new[r]))
            })
            .collect();
        range.points = (0..rs.points.len()).filter(|&p| self.point_alive[p]).map(|p| rs.range.points[p]).collect();
        let mut stats = rs.stats.clone();
        stats.jacobi_edges = curves.iter().map(|c| c.edges.len()).sum();
        // The domain segmentation relabelled: a removed sheet's region goes where
        // `absorbed_by` says, so every output sheet's volume is its region's.
        let segmentation = rs.segmentation.as_ref().map(|seg| {
            let to = |s: u32| map.sheet_of[s as usize].or(map.absorbed_by[s as usize]);
            seg.relabelled(&to, sheets.len())
        });
        if let Some(seg) = &segmentation {
            for (sh, v) in sheets.iter_mut().zip(&seg.volume) {
                sh.volume = Some(v.clone());
            }
        }
        (ReebSpace { sheets, curves, points, stats, range, segmentation }, map)
    }
}

/// What a removal by the unmarked rule means: the point's change and the graph
/// to expect, or why it is not permitted.
type Outcome = std::result::Result<(PointChange, Option<Expect>), String>;

fn plain_outcome(cat: &Index, removal: Removal) -> Result<Outcome> {
    Ok(match removal {
        Removal::Graph(g) => {
            let ids = entries_of(cat, &g)?;
            if ids.is_empty() {
                Err(format!("the removal leaves {}, which is no entry", g.to_text()))
            } else if super::edge_like(&g) {
                Ok((PointChange::Passage(ids), Some(Expect::Plain(g))))
            } else {
                Ok((PointChange::Entry(ids), Some(Expect::Plain(g))))
            }
        }
        Removal::Sheets(1) => Ok((PointChange::Regular, None)),
        Removal::Sheets(0) => Ok((PointChange::Gone, None)),
        Removal::Sheets(c) => Err(format!("the removal leaves {c} sheets through one point")),
        Removal::NotLocal => Err("a Jacobi region loses its singular point without becoming regular".into()),
    })
}

/// [`plain_outcome`] for a marked graph (THEORY §9.1; proofs/simplification.md):
/// results are looked up with their marks; a result without arcs is an unmarked
/// entry's graph.
fn marked_outcome(cat: &Index, removal: MarkedRemoval) -> Result<Outcome> {
    Ok(match removal {
        MarkedRemoval::Graph(g) => {
            let ids: Vec<String> = if g.has_arcs() {
                cat.by_marked_canonical(&g.to_text())?.into_iter().map(|e| e.id.clone()).collect()
            } else {
                entries_of(cat, &g.graph.canonical())?
            };
            let edge = ids.iter().any(|id| {
                matches!(crate::catalog::lookup::site_of_id(id), Some((crate::catalog::Kind::Edge | crate::catalog::Kind::EdgeBoundary | crate::catalog::Kind::BoundaryEdge, _)))
            });
            if ids.is_empty() {
                Err(format!("the removal leaves {}, which is no entry", g.to_text()))
            } else if edge && g.graph.m() == 2 {
                Ok((PointChange::Passage(ids), Some(Expect::Marked(g))))
            } else {
                Ok((PointChange::Entry(ids), Some(Expect::Marked(g))))
            }
        }
        MarkedRemoval::Sheets { circles, arcs } => match circles + arcs {
            1 => Ok((PointChange::Regular, None)),
            0 => Ok((PointChange::Gone, None)),
            c => Err(format!("the removal leaves {c} sheets through one point")),
        },
        MarkedRemoval::LostSingular { region } => Err(format!("Jacobi region {region} loses its singular point without becoming regular")),
        other => Err(format!("the removal is no neighbourhood: {other:?}")),
    })
}

/// Every entry whose canonical graph is `g` (canonical), or the edge-class
/// theorem's entry beyond the file's edge bound.
fn entries_of(cat: &Index, g: &RawSignature) -> Result<Vec<String>> {
    let ids: Vec<String> = cat.by_canonical(g)?.into_iter().map(|e| e.id.clone()).collect();
    if !ids.is_empty() || g.m() != 2 || g.jacobi[0].label != g.jacobi[1].label {
        return Ok(ids);
    }
    Ok(cat.theorem_edge_entry(u32::from(g.jacobi[0].label), g)?.into_iter().map(|e| e.id).collect())
}

impl PointChange {
    /// One word: the first result entry's id, `passage:<id>`, `regular` or `gone`.
    pub fn name(&self) -> String {
        match self {
            PointChange::Entry(ids) => ids[0].clone(),
            PointChange::Passage(ids) => format!("passage:{}", ids[0]),
            PointChange::Regular => "regular".into(),
            PointChange::Gone => "gone".into(),
        }
    }
}

/// The hierarchy as JSON (docs/REEB_SPACE.md, "Simplification"): the goal, every
/// step in order, the sheets left in place with their reasons, and the maps from
/// the input Reeb space's ids (`input`) to the simplified one's.
pub fn simplification_json(s: &Simplification, input: &ReebSpace) -> serde_json::Value {
    use serde_json::json;
    let steps: Vec<serde_json::Value> = s
        .steps
        .iter()
        .map(|t| {
            json!({
                "sheet": t.sheet,
                "measure": super::area_json(&t.measure),
                "points": t.points.iter().map(|(p, from, to)| json!({"point": p, "from": from, "to": to.name()})).collect::<Vec<_>>(),
                "curves_vanished": t.curves,
                "merges": t.merges,
                "sheets_left": t.sheets_left,
            })
        })
        .collect();
    let blocked: Vec<serde_json::Value> = s
        .blocked
        .iter()
        .map(|b| json!({"sheet": b.sheet, "measure": super::area_json(&b.measure), "reasons": b.reasons}))
        .collect();
    json!({
        "goal": s.goal.describe(),
        "measure": s.goal.measure().name(),
        "input": {"sheets": input.sheets.len(), "curves": input.curves.len(), "points": input.points.len()},
        "output": {"sheets": s.reeb.sheets.len(), "curves": s.reeb.curves.len(), "points": s.reeb.points.len()},
        "recomputed_walks": s.checked,
        "steps": steps,
        "blocked": blocked,
        "sheet_of": s.map.sheet_of,
        "absorbed_by": s.map.absorbed_by,
        "curve_of": s.map.curve_of,
        "point_of": s.map.point_of,
    })
}
