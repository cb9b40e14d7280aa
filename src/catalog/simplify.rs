//! Simplification by removing a sheet (THEORY §5; thesis Fig. 11.1, stated there
//! as future work).
//!
//! Removing a sheet deletes one regular node `x` of `R_i` from a signature graph.
//! Then, in the two Jacobi regions that lost a partner (`J_{i-1}` and `J_i`):
//!
//! 1. every node left with no partner at all is deleted; when that is the
//!    singular node, the region has lost its singular point;
//! 2. if every node still in such a region has exactly one partner on each side,
//!    the region has become regular: it is removed and its two neighbouring
//!    regular regions merge into one, each node's partners composed through it
//!    (a singular node left with one partner per side is then a plain passage,
//!    and its mark goes with the region);
//! 3. a touched region that is not merged keeps its singular node and mark; one
//!    that lost its singular node without becoming regular leaves no
//!    neighbourhood of one point ([`Removal::NotLocal`], not permitted).
//!
//! Only the regions touched by the removal are tested in step 2: a Jacobi region
//! whose singular node already had one partner per side (the `k = 2: 1-1` edge,
//! for instance) is a genuine Jacobi crossing of the entry and stays one. When no
//! Jacobi region is left, the remaining sheets close up into cycles; exactly one
//! cycle is a *regular sheet* (permitted, reported as `regular`), none or several
//! are no local neighbourhood of one point (not permitted). THEORY §5 states the
//! rule for marked graphs.
//!
//! Complexity: O(N log N) for N nodes, plus one canonical form (one labelling with
//! the region order fixed when a whole catalogue's transitions are computed).

use rayon::prelude::*;
use std::collections::HashMap;

use crate::enumerate::fxhash::FxBuild;

use super::model::{Entry, Transition};
use crate::signature::{fixed_order_key, JacobiRegion, MarkedSignature, RawSignature, RegularRegion};

/// What removing a sheet leaves.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Removal {
    /// A signature graph with at least one Jacobi region, in canonical form.
    Graph(RawSignature),
    /// No Jacobi region left: this many sheets, closed up into cycles
    /// (1 = a regular point).
    Sheets(u32),
    /// A Jacobi region lost its singular node without becoming regular.
    NotLocal,
}

/// What removing the nodes of a sheet leaves of a *marked* graph
/// ([`remove_sheets_marked`]; proofs/simplification.md, "Decided").
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MarkedRemoval {
    /// A marked graph with at least one Jacobi region, in canonical marked form
    /// ([`MarkedSignature::canonical`]).
    Graph(MarkedSignature),
    /// No Jacobi region left: the sheets closed up into cycles, this many of
    /// circles and of arcs. Exactly one cycle (of either mark) is a regular point.
    Sheets { circles: u32, arcs: u32 },
    /// Jacobi region `region` (numbered as in the input graph) lost its singular
    /// node without becoming regular: no neighbourhood of one point.
    LostSingular { region: usize },
    /// A passing node of Jacobi region `region` (input numbering) was left with a
    /// partner on one side only: the sheet was not removed whole there (its chain
    /// runs on through that node; proofs/simplification.md, "Several nodes of one
    /// sheet"), and no neighbourhood of one point is left.
    CutPassing { region: usize },
}

impl MarkedRemoval {
    /// Whether the result is a single regular sheet (circle or arc).
    pub fn is_regular(&self) -> bool {
        matches!(self, MarkedRemoval::Sheets { circles, arcs } if circles + arcs == 1)
    }
}

/// One regular node while sheets are removed: its partners in the Jacobi
/// regions before and after it, and its mark (`true` = arc).
#[derive(Clone, Copy)]
struct Node {
    left: u32,
    right: u32,
    arc: bool,
}

/// One Jacobi region while sheets are removed.
#[derive(Clone)]
struct Region {
    label: u8,
    nodes: u32,
    /// `None` once the singular node has been deleted.
    singular: Option<u32>,
    /// Its singular node lost a partner through the removal.
    touched: bool,
    /// The mark of each node (all `false` for an unmarked graph).
    arcs: Vec<bool>,
    /// Its index in the input graph, for [`MarkedRemoval`]'s reasons.
    input: usize,
}

/// Working form: region `i` holds the regular nodes of `R_i` and the Jacobi
/// region `J_i` after it.
struct Work {
    reg: Vec<Vec<Node>>,
    jac: Vec<Region>,
}

/// What the removal left, before it is turned into a graph.
enum Left {
    Graph(Work),
    Sheets { circles: u32, arcs: u32 },
}

impl Work {
    /// The working form of `sig` with marks `arcs` (regular, Jacobi; `None`: all circles).
    fn new(sig: &RawSignature, arcs: Option<(&[Vec<bool>], &[Vec<bool>])>) -> Work {
        Work {
            reg: sig
                .regular
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    (0..r.left.len())
                        .map(|x| Node { left: r.left[x], right: r.right[x], arc: arcs.is_some_and(|a| a.0[i][x]) })
                        .collect()
                })
                .collect(),
            jac: sig
                .jacobi
                .iter()
                .enumerate()
                .map(|(i, j)| Region {
                    label: j.label,
                    nodes: j.nodes,
                    singular: Some(j.singular),
                    touched: false,
                    arcs: arcs.map_or_else(|| vec![false; j.nodes as usize], |a| a.1[i].clone()),
                    input: i,
                })
                .collect(),
        }
    }

    fn m(&self) -> usize {
        self.jac.len()
    }

    /// The regular nodes of `R_j` and `R_{j+1}` joined to node `y` of `J_j`.
    fn partners(&self, j: usize, y: u32) -> impl Iterator<Item = &Node> {
        let m = self.m();
        let before = self.reg[j].iter().filter(move |n| n.right == y);
        before.chain(self.reg[(j + 1) % m].iter().filter(move |n| n.left == y))
    }

    /// Partner counts of each node of `J_j`: (in `R_j`, in `R_{j+1}`).
    fn partner_counts(&self, j: usize) -> Vec<(u32, u32)> {
        let m = self.m();
        let mut c = vec![(0u32, 0u32); self.jac[j].nodes as usize];
        for n in &self.reg[j] {
            c[n.right as usize].0 += 1;
        }
        for n in &self.reg[(j + 1) % m] {
            c[n.left as usize].1 += 1;
        }
        c
    }

    /// Whether `J_j` has become regular: every node has one partner on each
    /// side, both of its own mark (proofs/simplification.md, step 3: chains of
    /// different marks never merge; with no marks this is THEORY §5's test).
    fn is_regular(&self, j: usize) -> bool {
        let m = self.m();
        let region = &self.jac[j];
        let counts = self.partner_counts(j);
        if counts.iter().any(|&c| c != (1, 1)) {
            return false;
        }
        let same = |n: &Node, y: u32| n.arc == region.arcs[y as usize];
        self.reg[j].iter().all(|n| same(n, n.right)) && self.reg[(j + 1) % m].iter().all(|n| same(n, n.left))
    }

    /// Deletes the nodes of `J_j` without partners, renaming the rest in order.
    fn drop_isolated(&mut self, j: usize) {
        let m = self.m();
        let counts = self.partner_counts(j);
        let mut rename = vec![u32::MAX; counts.len()];
        let mut next = 0;
        for (y, &(a, b)) in counts.iter().enumerate() {
            if a + b > 0 {
                rename[y] = next;
                next += 1;
            }
        }
        let region = &mut self.jac[j];
        region.nodes = next;
        region.singular = region.singular.and_then(|s| (rename[s as usize] != u32::MAX).then(|| rename[s as usize]));
        region.arcs = region.arcs.iter().zip(&rename).filter(|(_, &r)| r != u32::MAX).map(|(&a, _)| a).collect();
        for node in &mut self.reg[j] {
            node.right = rename[node.right as usize];
        }
        for node in &mut self.reg[(j + 1) % m] {
            node.left = rename[node.left as usize];
        }
    }

    /// Step 2 of the marked rule: the singular node of a region of interior label
    /// is an arc iff one of its partners is (Lemma S1 (2)); of label `b{j}` it
    /// stays an arc (its point lies on `∂M`, Lemma S1 (3)). Marks all circles stay so.
    fn remark_singular(&mut self, j: usize) {
        let Some(s) = self.jac[j].singular else { return };
        if crate::jacobi::boundary_type_of_label(self.jac[j].label).is_some() {
            return;
        }
        let arc = self.partners(j, s).any(|n| n.arc);
        self.jac[j].arcs[s as usize] = arc;
    }

    fn rotate_to(&mut self, j: usize) {
        self.reg.rotate_left(j);
        self.jac.rotate_left(j);
    }

    /// Removes `J_0` (which [`Work::is_regular`]), merging `R_0` and `R_1`; with
    /// `m = 1` it returns the cycles the sheets close up into instead, as
    /// (circles, arcs).
    fn merge_first(&mut self) -> Option<(u32, u32)> {
        let m = self.m();
        if m == 1 {
            // R_0 runs from J_0 back to J_0: follow node -> right -> node with that left.
            let nodes = &self.reg[0];
            let by_left: HashMap<u32, usize> = nodes.iter().enumerate().map(|(x, n)| (n.left, x)).collect();
            let mut seen = vec![false; nodes.len()];
            let (mut circles, mut arcs) = (0, 0);
            for s in 0..nodes.len() {
                if seen[s] {
                    continue;
                }
                // A cycle has one mark: every node on it agrees with its partners.
                if nodes[s].arc {
                    arcs += 1;
                } else {
                    circles += 1;
                }
                let mut x = s;
                while !seen[x] {
                    seen[x] = true;
                    x = by_left[&nodes[x].right];
                }
            }
            return Some((circles, arcs));
        }
        let by_left: HashMap<u32, u32> = self.reg[1].iter().map(|n| (n.left, n.right)).collect();
        let merged: Vec<Node> = self.reg[0].iter().map(|n| Node { right: by_left[&n.right], ..*n }).collect();
        self.reg[0] = merged;
        self.reg.remove(1);
        self.jac.remove(0);
        None
    }

    /// The rule of THEORY §5 with the marked steps of proofs/simplification.md:
    /// removes the regular nodes `nodes` (each `(region, node)` at most once);
    /// `None` if one does not exist or is repeated.
    fn remove(mut self, nodes: &[(usize, usize)]) -> Option<Left> {
        let m = self.m();
        let mut sorted = nodes.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        if sorted.is_empty()
            || sorted.len() != nodes.len()
            || sorted.iter().any(|&(region, node)| region >= m || node >= self.reg[region].len())
        {
            return None;
        }
        // A region is touched when its singular node loses a partner; one that only
        // loses a passing node (the other end of the chain is removed too, or the
        // passing node is left with one partner and the region cannot become
        // regular) keeps its Jacobi crossing: the curve along it does not carry the
        // sheet (proofs/global-simplification.md (b)). With one node removed this
        // is the rule of THEORY §5 unchanged.
        let mut lost = vec![false; m];
        for &(region, node) in &sorted {
            let before = (region + m - 1) % m;
            let n = &self.reg[region][node];
            let (l, r) = (n.left, n.right);
            self.jac[before].touched |= self.jac[before].singular == Some(l);
            self.jac[region].touched |= self.jac[region].singular == Some(r);
            lost[before] = true;
            lost[region] = true;
        }
        // Highest index first, so that the lower indices of a region stay valid.
        for &(region, node) in sorted.iter().rev() {
            self.reg[region].remove(node);
        }
        for j in 0..m {
            if lost[j] {
                self.drop_isolated(j);
            }
            if self.jac[j].touched {
                self.remark_singular(j);
            }
        }
        // Merge touched regions that have become regular; merging keeps the partner
        // counts and marks of the other regions, so each region is tested once.
        loop {
            let ready = (0..self.m()).find(|&j| self.jac[j].touched && self.is_regular(j));
            let Some(j) = ready else { break };
            self.rotate_to(j);
            if let Some((circles, arcs)) = self.merge_first() {
                return Some(Left::Sheets { circles, arcs });
            }
        }
        Some(Left::Graph(self))
    }

    /// The graph without marks, or the first region (input numbering) without
    /// its singular node.
    fn graph(&self) -> Result<RawSignature, usize> {
        let jacobi = self
            .jac
            .iter()
            .map(|r| r.singular.map(|singular| JacobiRegion { label: r.label, nodes: r.nodes, singular }).ok_or(r.input))
            .collect::<Result<Vec<_>, usize>>()?;
        let regular = self
            .reg
            .iter()
            .map(|r| RegularRegion { left: r.iter().map(|n| n.left).collect(), right: r.iter().map(|n| n.right).collect() })
            .collect();
        Ok(RawSignature { regular, jacobi })
    }
}

/// Removes regular node `node` of `R_region` from `sig`; `None` if there is no such node.
/// A remaining graph is in canonical form.
pub fn remove_sheet(sig: &RawSignature, region: usize, node: usize) -> Option<Removal> {
    remove_sheet_as_built(sig, region, node).map(|r| match r {
        Removal::Graph(g) => Removal::Graph(g.canonical()),
        other => other,
    })
}

/// Removes several regular nodes `(region, node)` of `sig` at once (each at most
/// once): what removing one *global* sheet does at a point where that sheet shows
/// as several regular nodes, for instance the two ends of a chain through a
/// passing node (proofs/global-simplification.md, "Several nodes of one sheet"). With one
/// node it is [`remove_sheet`]. `None` if a node does not exist or is repeated.
/// A remaining graph is in canonical form.
pub fn remove_sheets(sig: &RawSignature, nodes: &[(usize, usize)]) -> Option<Removal> {
    remove_nodes_as_built(sig, nodes).map(|r| match r {
        Removal::Graph(g) => Removal::Graph(g.canonical()),
        other => other,
    })
}

/// [`remove_sheet`] with a remaining graph as the removal builds it, not canonical.
fn remove_sheet_as_built(sig: &RawSignature, region: usize, node: usize) -> Option<Removal> {
    remove_nodes_as_built(sig, &[(region, node)])
}

/// [`remove_sheets`] with a remaining graph as the removal builds it.
fn remove_nodes_as_built(sig: &RawSignature, nodes: &[(usize, usize)]) -> Option<Removal> {
    Some(match Work::new(sig, None).remove(nodes)? {
        Left::Sheets { circles, arcs } => Removal::Sheets(circles + arcs),
        Left::Graph(w) => match w.graph() {
            Ok(out) => {
                debug_assert!(out.validate().is_ok(), "sheet removal keeps a valid graph");
                Removal::Graph(out)
            }
            Err(_) => Removal::NotLocal,
        },
    })
}

/// Removes the regular nodes `nodes` — `(region, node)` of `sig.graph`, each at
/// most once: every node of one global sheet at this point — from a marked graph
/// (proofs/simplification.md, "Decided"; THEORY §9.4). `None` if a node does not
/// exist or is repeated, or `sig` is no valid marked graph
/// ([`MarkedSignature::validate`]). The rule is THEORY §5's with marks: a touched region's
/// singular node of interior label takes the mark of its remaining partners
/// (Lemma S1 (2)), one of label `b{j}` stays an arc, and a touched region merges
/// only when every node's two partners carry its mark. A remaining graph is in
/// canonical marked form; with every node a circle the result is
/// [`remove_sheets`]'s, a graph that breaks the passing-node rule being
/// [`MarkedRemoval::CutPassing`].
pub fn remove_sheets_marked(sig: &MarkedSignature, nodes: &[(usize, usize)]) -> Option<MarkedRemoval> {
    // A valid input (marks of the graph's shape, chains of one mark) keeps the
    // result valid: passing nodes keep their chains and merges join one mark.
    sig.validate().ok()?;
    let w = Work::new(&sig.graph, Some((&sig.regular_arcs, &sig.jacobi_arcs))).remove(nodes)?;
    let w = match w {
        Left::Sheets { circles, arcs } => return Some(MarkedRemoval::Sheets { circles, arcs }),
        Left::Graph(w) => w,
    };
    let graph = match w.graph() {
        Ok(g) => g,
        Err(region) => return Some(MarkedRemoval::LostSingular { region }),
    };
    if let Some(j) = (0..w.m()).find(|&j| {
        let s = w.jac[j].singular;
        w.partner_counts(j).iter().enumerate().any(|(y, &c)| Some(y as u32) != s && c != (1, 1))
    }) {
        return Some(MarkedRemoval::CutPassing { region: w.jac[j].input });
    }
    let out = MarkedSignature {
        graph,
        regular_arcs: w.reg.iter().map(|r| r.iter().map(|n| n.arc).collect()).collect(),
        jacobi_arcs: w.jac.iter().map(|r| r.arcs.clone()).collect(),
    };
    // Valid by construction (see above), so `canonical` does not fail here.
    out.canonical().ok().map(MarkedRemoval::Graph)
}

/// The first violation of Lemma S1 (proofs/simplification.md) in a marked graph:
/// a passing node whose partners have another mark, a singular node of interior
/// label that is an arc without an arc partner on each side or a circle with an
/// arc partner, or a singular node of label `b{j}` that is a circle or has no arc
/// partner. Every marked entry passes (`tests/boundary_transitions.rs`); the
/// removal rule's steps 2 and 3 are argued from it.
pub fn check_marks(sig: &MarkedSignature) -> Result<(), String> {
    sig.validate()?;
    let w = Work::new(&sig.graph, Some((&sig.regular_arcs, &sig.jacobi_arcs)));
    let m = w.m();
    for j in 0..m {
        let region = &w.jac[j];
        let s = region.singular.unwrap_or(0);
        let arc = region.arcs[s as usize];
        let left = w.reg[j].iter().filter(|n| n.right == s).any(|n| n.arc);
        let right = w.reg[(j + 1) % m].iter().filter(|n| n.left == s).any(|n| n.arc);
        let ok = match crate::jacobi::boundary_type_of_label(region.label) {
            Some(_) => arc && (left || right),
            None => arc == (left || right) && arc == (left && right),
        };
        if !ok {
            return Err(format!(
                "J{j} (label {}): singular node {} with arc partners {}before and {}after",
                region.label,
                if arc { "an arc" } else { "a circle" },
                if left { "" } else { "none " },
                if right { "" } else { "none " }
            ));
        }
    }
    Ok(())
}

/// Canonical signature → ids of every entry with it, in catalogue order.
pub fn ids_by_signature(entries: &[Entry]) -> HashMap<&RawSignature, Vec<String>> {
    let mut map: HashMap<&RawSignature, Vec<String>> = HashMap::new();
    for e in entries {
        map.entry(&e.signature.graph)
            .or_default()
            .push(e.id.clone());
    }
    map
}

/// The transitions of one canonical signature, every sheet in walk order; `ids`
/// names the entries of a remaining graph, given in canonical form.
pub fn transitions_of(sig: &RawSignature, ids: &dyn Fn(&RawSignature) -> Vec<String>) -> Vec<Transition> {
    transitions_as_built(sig, &|g| ids(&g.canonical()))
}

/// [`transitions_of`] with `ids` given each remaining graph as the removal built it.
fn transitions_as_built(sig: &RawSignature, ids: &dyn Fn(&RawSignature) -> Vec<String>) -> Vec<Transition> {
    let mut out = Vec::new();
    for (i, r) in sig.regular.iter().enumerate() {
        for x in 0..r.nodes() as usize {
            let (result, regular) = match remove_sheet_as_built(sig, i, x) {
                Some(Removal::Graph(g)) => (ids(&g), false),
                Some(Removal::Sheets(c)) => (Vec::new(), c == 1),
                Some(Removal::NotLocal) | None => (Vec::new(), false),
            };
            out.push(Transition {
                region: i as u32,
                node: x as u32,
                result,
                regular,
            });
        }
    }
    out
}

/// The transitions of one marked graph (an entry's canonical marked signature),
/// every sheet in walk order: one record per regular node, that node removed
/// alone ([`remove_sheets_marked`]); `ids` names the entries of a remaining
/// graph, given in canonical marked form.
pub fn marked_transitions_of(sig: &MarkedSignature, ids: &dyn Fn(&MarkedSignature) -> Vec<String>) -> Vec<Transition> {
    let mut out = Vec::new();
    for (i, r) in sig.graph.regular.iter().enumerate() {
        for x in 0..r.nodes() as usize {
            let (result, regular) = match remove_sheets_marked(sig, &[(i, x)]) {
                Some(MarkedRemoval::Graph(g)) => (ids(&g), false),
                Some(removal) => (Vec::new(), removal.is_regular()),
                None => (Vec::new(), false),
            };
            out.push(Transition { region: i as u32, node: x as u32, result, regular });
        }
    }
    out
}

/// Fills in `transitions` of every entry, of every kind (results are looked up
/// among all of them; marked graphs with their marks, proofs/simplification.md).
///
/// A remaining graph is looked up by its [`fixed_order_key`], in an index holding
/// the key of every rotation and reversal of every entry's graph: a graph is
/// equivalent to an entry's exactly when its key is one of them, so each removal
/// costs one labelling with the region order fixed instead of a canonical form's
/// `2m` (the catalogue's largest cost after the enumeration at vertex degree 9).
/// A marked result with an arc is looked up by its canonical marked form among
/// the marked entries. Fails on a marked entry whose text is no valid marked
/// graph (which loading and the enumeration rule out).
pub fn add_transitions(entries: &mut [Entry]) -> crate::Result<()> {
    let all = recomputed_transitions(entries, |_, t| t);
    for (e, t) in entries.iter_mut().zip(all) {
        e.transitions = t.map_err(crate::Error::Catalog)?;
    }
    Ok(())
}

/// The index of the first entry whose stored transitions are not those
/// [`add_transitions`] gives (or whose marked text does not parse), if any
/// (what `catalog verify` checks). Each entry's transitions are compared as they
/// are computed, so no second copy of the entries is made (at vertex degree 9
/// that copy was GBs).
pub fn first_with_other_transitions(entries: &[Entry]) -> Option<usize> {
    let same = recomputed_transitions(entries, |i, t| t.is_ok_and(|t| entries[i].transitions == t));
    same.iter().position(|&s| !s)
}

/// The marked signature of an entry of a marked kind, parsed from its text
/// (canonical: loading checks it); `None` for the closed kinds.
fn marked_of(e: &Entry) -> Option<Result<MarkedSignature, String>> {
    e.kind.is_marked().then(|| {
        let m = MarkedSignature::from_text(&e.signature.text).map_err(|x| format!("entry {}: marked signature: {x}", e.id))?;
        // Transitions name the nodes of the stored graph, which must be the canonical one.
        match m.canonical() {
            Ok(c) if c == m => Ok(m),
            _ => Err(format!("entry {}: its marked signature is not canonical", e.id)),
        }
    })
}

/// `f(i, transitions of entry i)` for every entry, in parallel, the transitions
/// computed from the entries' graphs as [`add_transitions`] describes.
fn recomputed_transitions<T: Send>(
    entries: &[Entry],
    f: impl Fn(usize, Result<Vec<Transition>, String>) -> T + Sync,
) -> Vec<T> {
    let marked: Vec<Option<Result<MarkedSignature, String>>> = entries.par_iter().map(marked_of).collect();
    // Entries of several kinds and degrees share a graph: key each graph once.
    // The closed entries, and any marked entry without an arc (there are none:
    // proofs/simplification.md, Lemma S1), are found by their graph.
    let mut group_of: HashMap<&RawSignature, u32, FxBuild> = HashMap::default();
    let mut groups: Vec<Vec<u32>> = Vec::new();
    // The marked entries with an arc, by canonical marked form.
    let mut by_marked: HashMap<&MarkedSignature, Vec<u32>, FxBuild> = HashMap::default();
    for (i, e) in entries.iter().enumerate() {
        let graph = match &marked[i] {
            None => &e.signature.graph,
            Some(Ok(mk)) if mk.has_arcs() => {
                by_marked.entry(mk).or_default().push(i as u32);
                continue;
            }
            Some(Ok(mk)) => &mk.graph,
            Some(Err(_)) => continue,
        };
        let g = *group_of.entry(graph).or_insert_with(|| {
            groups.push(Vec::new());
            (groups.len() - 1) as u32
        });
        groups[g as usize].push(i as u32);
    }
    let graph_of = |i: u32| match &marked[i as usize] {
        Some(Ok(mk)) => &mk.graph,
        _ => &entries[i as usize].signature.graph,
    };
    // Per group, its keys end to end: (bytes, end of each key).
    let keyed: Vec<(Vec<u8>, Vec<usize>)> = groups
        .par_iter()
        .map(|g| {
            let (mut bytes, mut ends) = (Vec::new(), Vec::new());
            crate::signature::canonical_form_seeing_keys(graph_of(g[0]), |k| {
                bytes.extend_from_slice(k);
                ends.push(bytes.len());
            });
            (bytes, ends)
        })
        .collect();
    let total = keyed.iter().map(|k| k.1.len()).sum();
    let mut index: HashMap<&[u8], u32, FxBuild> = HashMap::with_capacity_and_hasher(total, FxBuild);
    for (g, (bytes, ends)) in keyed.iter().enumerate() {
        let mut from = 0;
        for &to in ends {
            // A symmetric graph shows one key for several rotations.
            index.insert(&bytes[from..to], g as u32);
            from = to;
        }
    }
    // Most removals (nine in ten at vertex degree 8) leave a graph that is no
    // entry; their region shapes already say so, without a labelling.
    let shapes: std::collections::HashSet<Vec<u32>, FxBuild> =
        groups.iter().map(|g| region_shape(graph_of(g[0]))).collect();
    let names = |list: &[u32]| list.iter().map(|&i| entries[i as usize].id.clone()).collect::<Vec<_>>();
    let ids = |g: &RawSignature| {
        if !shapes.contains(&region_shape(g)) {
            return Vec::new();
        }
        thread_local! {
            static KEY: std::cell::RefCell<Vec<u8>> = const { std::cell::RefCell::new(Vec::new()) };
        }
        KEY.with(|key| {
            let mut key = key.borrow_mut();
            fixed_order_key(g, &mut key);
            index.get(key.as_slice()).map(|&g| names(&groups[g as usize]))
        })
        .unwrap_or_default()
    };
    let marked_ids = |g: &MarkedSignature| {
        if g.has_arcs() {
            by_marked.get(g).map(|l| names(l)).unwrap_or_default()
        } else {
            ids(&g.graph)
        }
    };
    entries
        .par_iter()
        .enumerate()
        .map(|(i, e)| {
            let t = match &marked[i] {
                None => Ok(transitions_as_built(&e.signature.graph, &ids)),
                Some(Ok(mk)) => Ok(marked_transitions_of(mk, &marked_ids)),
                Some(Err(x)) => Err(x.clone()),
            };
            f(i, t)
        })
        .collect()
}

/// The walk's regions as the cyclic sequence `R_0, J_0, R_1, …` of (regular node
/// count) and (label, node count), least over rotations and reversal: equivalent
/// graphs have equal shapes, so unequal shapes prove two graphs inequivalent.
fn region_shape(sig: &RawSignature) -> Vec<u32> {
    let m = sig.m();
    // Items as triples, an R item tagged 0 and a J item tagged 1.
    let items: Vec<[u32; 3]> = (0..m)
        .flat_map(|i| {
            let j = &sig.jacobi[i];
            [[0, sig.regular[i].nodes(), 0], [1, u32::from(j.label), j.nodes]]
        })
        .collect();
    let reversed: Vec<[u32; 3]> = items.iter().rev().copied().collect();
    // Rotations are compared in place; only the least is copied out.
    let mut best: Option<(&[[u32; 3]], usize)> = None;
    for list in [items.as_slice(), reversed.as_slice()] {
        for s in (0..list.len()).filter(|&s| list[s][0] == 0) {
            if best.is_none_or(|(b, t)| rotation(list, s).lt(rotation(b, t))) {
                best = Some((list, s));
            }
        }
    }
    best.map(|(list, s)| rotation(list, s).flatten().collect()).unwrap_or_default()
}

/// The items of `list` from position `s` on, cyclically.
fn rotation(list: &[[u32; 3]], s: usize) -> impl Iterator<Item = [u32; 3]> + '_ {
    list[s..].iter().chain(&list[..s]).copied()
}

/// Entries from which no sheet removal is permitted, in catalogue order.
pub fn irreducible(entries: &[Entry]) -> Vec<&Entry> {
    entries
        .iter()
        .filter(|e| !e.transitions.iter().any(Transition::permitted))
        .collect()
}

/// Parses a sheet name `R<i>.<x>` (region `i`, node `x`).
pub fn parse_sheet(text: &str) -> crate::Result<(usize, usize)> {
    let bad = || crate::Error::Input(format!("bad sheet '{text}': expected R<i>.<x>, e.g. R1.0"));
    let rest = text
        .strip_prefix('R')
        .or_else(|| text.strip_prefix('r'))
        .ok_or_else(bad)?;
    let (i, x) = rest.split_once('.').ok_or_else(bad)?;
    Ok((i.parse().map_err(|_| bad())?, x.parse().map_err(|_| bad())?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enumerate::edge::edge_signature;

    #[test]
    fn removing_a_lower_sheet_of_a_1_2_edge_leaves_a_regular_sheet() {
        // Built by hand: R0 has one sheet, R1 two, each joined to both singular nodes.
        let sig = edge_signature(2, 1, 2);
        assert_eq!(remove_sheet(&sig, 1, 0), Some(Removal::Sheets(1)));
        assert_eq!(remove_sheet(&sig, 1, 1), Some(Removal::Sheets(1)));
        // Removing the upper sheet leaves both singular nodes with partners below only.
        let want = edge_signature(2, 0, 2).canonical();
        assert_eq!(remove_sheet(&sig, 0, 0), Some(Removal::Graph(want)));
        assert_eq!(remove_sheet(&sig, 2, 0), None);
    }

    #[test]
    fn definite_edge_loses_everything() {
        // k = 0: the only sheet bounds both singular nodes, which then vanish.
        let sig = edge_signature(0, 1, 0);
        assert_eq!(remove_sheet(&sig, 0, 0), Some(Removal::Sheets(0)));
    }

    #[test]
    fn touched_one_to_one_regions_become_regular() {
        // R0 -J2- R1 -J2- with two sheets in R0 and one in R1: removing one of R0's
        // sheets touches both regions, which become regular.
        let sig = RawSignature::from_text("R[0-0,0-0] J2:1 R[0-0] J2:1").unwrap();
        assert_eq!(remove_sheet(&sig, 0, 1), Some(Removal::Sheets(1)));
        // Removing R1's only sheet leaves R0's two sheets on a 0-2 edge.
        assert_eq!(
            remove_sheet(&sig, 1, 0),
            Some(Removal::Graph(edge_signature(2, 2, 0).canonical()))
        );
    }

    /// Parses a marked graph of a worked example (proofs/simplification.md).
    fn marked(text: &str) -> MarkedSignature {
        MarkedSignature::from_text(text).unwrap()
    }

    #[test]
    fn an_arc_sheet_through_an_interior_edge_goes_whole_or_not_at_all() {
        // k = 2, all four exit points to ∂M: two arcs above, two below.
        let sig = marked("R[0-0*,0-0*] J2:1*0 R[0-0*,0-0*] J2:1*0");
        // One arc alone: partners (1, 2) on each singular node, nothing merges.
        let one = remove_sheets_marked(&sig, &[(0, 0)]).unwrap();
        assert_eq!(one, MarkedRemoval::Graph(marked("R[0-0*] J2:1*0 R[0-0*,0-0*] J2:1*0").canonical().unwrap()));
        // One arc above and one below (one global sheet): an arc sheet is left.
        assert_eq!(remove_sheets_marked(&sig, &[(0, 0), (1, 1)]), Some(MarkedRemoval::Sheets { circles: 0, arcs: 1 }));
        assert!(remove_sheets_marked(&sig, &[(0, 0), (1, 1)]).unwrap().is_regular());
        assert_eq!(remove_sheets_marked(&sig, &[(0, 0), (0, 0)]), None);
        assert_eq!(remove_sheets_marked(&sig, &[(2, 0)]), None);
    }

    #[test]
    fn an_interior_singular_node_takes_the_mark_of_its_partners() {
        // k = 3, (1,1,1): a circle and an arc on each side, the singular node an arc.
        let sig = marked("R[0-0,0-0*] J3:1*0 R[0-0,0-0*] J3:1*0");
        // Both arcs removed: the singular node becomes a circle between two
        // circles, both regions merge, one circle sheet is left.
        assert_eq!(remove_sheets_marked(&sig, &[(0, 1), (1, 1)]), Some(MarkedRemoval::Sheets { circles: 1, arcs: 0 }));
        // The arc above alone: the singular node keeps an arc partner below, and
        // its partners above (a circle) and below (a circle, an arc) stay.
        let want = marked("R[0-0] J3:1*0 R[0-0,0-0*] J3:1*0").canonical().unwrap();
        assert_eq!(remove_sheets_marked(&sig, &[(0, 1)]), Some(MarkedRemoval::Graph(want)));
        // The circle above: one arc above, a circle and an arc below.
        let want = marked("R[0-0*] J3:1*0 R[0-0,0-0*] J3:1*0").canonical().unwrap();
        assert_eq!(remove_sheets_marked(&sig, &[(0, 0)]), Some(MarkedRemoval::Graph(want)));
    }

    #[test]
    fn chains_of_different_marks_never_merge() {
        // A fold of F|∂M turning a circle into an arc (b2, O = {(p0, p1)}).
        let sig = marked("R[0-0*] Jb2:1*0 R[0-0] Jb2:1*0");
        assert!(check_marks(&sig).is_ok());
        let want = marked("R[0-0*] Jb2:1*0 R[] Jb2:1*0").canonical().unwrap();
        assert_eq!(remove_sheets_marked(&sig, &[(1, 0)]), Some(MarkedRemoval::Graph(want)));
        // b2 with an arc above and two below: removing one below leaves one arc per
        // side at an arc singular node, which merges (a b1 edge: regular).
        let sig = marked("R[0-0*] Jb2:1*0 R[0-0*,0-0*] Jb2:1*0");
        assert_eq!(remove_sheets_marked(&sig, &[(1, 0)]), Some(MarkedRemoval::Sheets { circles: 0, arcs: 1 }));
        // The same graph with a circle below instead: the marks differ, the
        // regions stay, and the result breaks Lemma S1 (3) nowhere but is no b1.
        let sig = marked("R[0-0*] Jb2:1*0 R[0-0,0-0*] Jb2:1*0");
        let left = remove_sheets_marked(&sig, &[(1, 1)]).unwrap();
        assert_eq!(left, MarkedRemoval::Graph(marked("R[0-0*] Jb2:1*0 R[0-0] Jb2:1*0").canonical().unwrap()));
        // An interior label with a circle on one side and an arc on the other: the
        // singular node is an arc (Lemma S1 (2) broken), nothing merges.
        let sig = marked("R[0-0*,0-0] J2:1*0 R[0-0*] J2:1*0");
        let left = remove_sheets_marked(&sig, &[(0, 0)]).unwrap();
        let MarkedRemoval::Graph(g) = left else { panic!("{left:?}") };
        assert!(check_marks(&g).is_err(), "{}", g.to_text());
    }

    #[test]
    fn a_definite_fold_of_the_boundary_loses_its_point() {
        let sig = marked("R[] Jb0:1*0 R[0-0*] Jb0:1*0");
        assert_eq!(remove_sheets_marked(&sig, &[(1, 0)]), Some(MarkedRemoval::Sheets { circles: 0, arcs: 0 }));
        assert!(!remove_sheets_marked(&sig, &[(1, 0)]).unwrap().is_regular());
    }

    #[test]
    fn a_sheet_cut_at_a_passing_node_is_not_local() {
        // The cusp (0,2): R1.1 runs into the passing node 1 of the fold J0, which
        // continues into R0.0. Removing R1.1 alone cuts that chain.
        let g = RawSignature::from_text("R[0-1] J0:2@0 R[0-0,1-0] J2:1").unwrap();
        let sig = MarkedSignature::circles(g.clone());
        assert_eq!(remove_sheets_marked(&sig, &[(1, 1)]), Some(MarkedRemoval::CutPassing { region: 0 }));
        // The unmarked rule gives a graph that is no entry (the same verdict).
        let Some(Removal::Graph(left)) = remove_sheet(&g, 1, 1) else { panic!() };
        assert!(left.check_passing_nodes().is_err());
        // The whole chain removed at once: the passing node goes with it, J0
        // keeps its dying point, and J1's node keeps R1.0 on one side only.
        let whole = remove_sheets_marked(&sig, &[(1, 1), (0, 0)]).unwrap();
        assert_eq!(whole, MarkedRemoval::Graph(marked("R[] J0:1 R[0-0] J2:1").canonical().unwrap()));
    }

    #[test]
    fn all_circle_marks_give_the_unmarked_rule() {
        for text in [
            "R[0-0] J2:1 R[0-0,0-0] J2:1",
            "R[0-0,0-0] J2:1 R[0-0] J2:1",
            "R[0-1] J0:2@0 R[0-0,1-0] J2:1",
            "R[] J0:1 R[0-0] J2:1 R[0-0,0-1] J0:2@0 R[1-0] J0:1",
        ] {
            let g = RawSignature::from_text(text).unwrap();
            let sig = MarkedSignature::circles(g.clone());
            for (i, r) in g.regular.iter().enumerate() {
                for x in 0..r.nodes() as usize {
                    let plain = remove_sheet(&g, i, x).unwrap();
                    let with_marks = remove_sheets_marked(&sig, &[(i, x)]).unwrap();
                    match (&plain, &with_marks) {
                        (Removal::Graph(a), MarkedRemoval::Graph(b)) => assert_eq!(*a, b.graph.canonical(), "{text} R{i}.{x}"),
                        (Removal::Sheets(c), MarkedRemoval::Sheets { circles, arcs: 0 }) => assert_eq!(c, circles),
                        (Removal::NotLocal, MarkedRemoval::LostSingular { .. }) => {}
                        (Removal::Graph(a), MarkedRemoval::CutPassing { .. }) => assert!(a.check_passing_nodes().is_err()),
                        _ => panic!("{text} R{i}.{x}: {plain:?} against {with_marks:?}"),
                    }
                }
            }
        }
    }

    #[test]
    fn sheet_names_parse() {
        assert_eq!(parse_sheet("R1.0").unwrap(), (1, 0));
        assert!(parse_sheet("J1.0").is_err());
        assert!(parse_sheet("R1").is_err());
    }
}
