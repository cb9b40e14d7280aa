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
use crate::signature::{fixed_order_key, JacobiRegion, RawSignature, RegularRegion};

/// Why the entries of the marked kinds (the boundary kinds) have no transitions:
/// the removal rule above is for graphs without marks, and removing a sheet of a
/// marked graph is not decided (proofs/boundary.md, "Open"). `show` and
/// `simplify` both say so.
pub const MARKED_NOT_DECIDED: &str = "removing a sheet of a marked graph is not decided, proofs/boundary.md";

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

/// One Jacobi region while sheets are removed.
#[derive(Clone, Copy)]
struct Region {
    label: u8,
    nodes: u32,
    /// `None` once the singular node has been deleted.
    singular: Option<u32>,
    /// Its singular node lost a partner through the removal.
    touched: bool,
}

/// Working form: region `i` holds the regular nodes `(left, right)` of `R_i` and
/// the Jacobi region `J_i` after it.
struct Work {
    reg: Vec<Vec<(u32, u32)>>,
    jac: Vec<Region>,
}

impl Work {
    fn m(&self) -> usize {
        self.jac.len()
    }

    /// Partner counts of each node of `J_j`: (in `R_j`, in `R_{j+1}`).
    fn partner_counts(&self, j: usize) -> Vec<(u32, u32)> {
        let m = self.m();
        let mut c = vec![(0u32, 0u32); self.jac[j].nodes as usize];
        for &(_, r) in &self.reg[j] {
            c[r as usize].0 += 1;
        }
        for &(l, _) in &self.reg[(j + 1) % m] {
            c[l as usize].1 += 1;
        }
        c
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
        self.jac[j].nodes = next;
        self.jac[j].singular = self.jac[j].singular.and_then(|s| (rename[s as usize] != u32::MAX).then(|| rename[s as usize]));
        for node in &mut self.reg[j] {
            node.1 = rename[node.1 as usize];
        }
        for node in &mut self.reg[(j + 1) % m] {
            node.0 = rename[node.0 as usize];
        }
    }

    fn rotate_to(&mut self, j: usize) {
        self.reg.rotate_left(j);
        self.jac.rotate_left(j);
    }

    /// Removes `J_0` (which has one partner per side for every node), merging `R_0`
    /// and `R_1`; with `m = 1` it returns the number of cycles instead.
    fn merge_first(&mut self) -> Option<u32> {
        let m = self.m();
        if m == 1 {
            // R_0 runs from J_0 back to J_0: follow node -> right -> node with that left.
            let nodes = &self.reg[0];
            let by_left: HashMap<u32, usize> = nodes
                .iter()
                .enumerate()
                .map(|(x, &(l, _))| (l, x))
                .collect();
            let mut seen = vec![false; nodes.len()];
            let mut cycles = 0;
            for s in 0..nodes.len() {
                if seen[s] {
                    continue;
                }
                cycles += 1;
                let mut x = s;
                while !seen[x] {
                    seen[x] = true;
                    x = by_left[&nodes[x].1];
                }
            }
            return Some(cycles);
        }
        let by_left: HashMap<u32, u32> = self.reg[1].iter().map(|&(l, r)| (l, r)).collect();
        let merged: Vec<(u32, u32)> = self.reg[0].iter().map(|&(l, r)| (l, by_left[&r])).collect();
        self.reg[0] = merged;
        self.reg.remove(1);
        self.jac.remove(0);
        None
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
    let m = sig.m();
    let mut sorted = nodes.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    if sorted.is_empty()
        || sorted.len() != nodes.len()
        || sorted.iter().any(|&(region, node)| region >= m || node >= sig.regular[region].nodes() as usize)
    {
        return None;
    }
    let mut w = Work {
        reg: sig
            .regular
            .iter()
            .map(|r| {
                r.left
                    .iter()
                    .copied()
                    .zip(r.right.iter().copied())
                    .collect()
            })
            .collect(),
        jac: sig
            .jacobi
            .iter()
            .map(|j| Region { label: j.label, nodes: j.nodes, singular: Some(j.singular), touched: false })
            .collect(),
    };
    // A region is touched when its singular node loses a partner; one that only
    // loses a passing node (the other end of the chain is removed too, or the
    // passing node is left with one partner and the region cannot become regular)
    // keeps its Jacobi crossing. With one node removed this is the rule above.
    let mut lost = vec![false; m];
    for &(region, node) in &sorted {
        let before = (region + m - 1) % m;
        let r = &sig.regular[region];
        w.jac[before].touched |= r.left[node] == sig.jacobi[before].singular;
        w.jac[region].touched |= r.right[node] == sig.jacobi[region].singular;
        lost[before] = true;
        lost[region] = true;
    }
    // Highest index first, so that the lower indices of a region stay valid.
    for &(region, node) in sorted.iter().rev() {
        w.reg[region].remove(node);
    }
    for j in (0..m).filter(|&j| lost[j]) {
        w.drop_isolated(j);
    }
    // Merge touched regions that have become regular; merging keeps the partner
    // counts of the other regions, so each region is tested once.
    loop {
        let m = w.m();
        let ready =
            (0..m).find(|&j| w.jac[j].touched && w.partner_counts(j).iter().all(|&c| c == (1, 1)));
        let Some(j) = ready else { break };
        w.rotate_to(j);
        if let Some(cycles) = w.merge_first() {
            return Some(Removal::Sheets(cycles));
        }
    }
    let out = RawSignature {
        regular: w
            .reg
            .iter()
            .map(|r| RegularRegion {
                left: r.iter().map(|p| p.0).collect(),
                right: r.iter().map(|p| p.1).collect(),
            })
            .collect(),
        jacobi: match w
            .jac
            .iter()
            .map(|r| r.singular.map(|singular| JacobiRegion { label: r.label, nodes: r.nodes, singular }))
            .collect::<Option<Vec<_>>>()
        {
            Some(j) => j,
            None => return Some(Removal::NotLocal),
        },
    };
    debug_assert!(out.validate().is_ok(), "sheet removal keeps a valid graph");
    Some(Removal::Graph(out))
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

/// Fills in `transitions` of every entry (results are looked up among all of them).
///
/// A remaining graph is looked up by its [`fixed_order_key`], in an index holding
/// the key of every rotation and reversal of every entry's graph: a graph is
/// equivalent to an entry's exactly when its key is one of them, so each removal
/// costs one labelling with the region order fixed instead of a canonical form's
/// `2m` (the catalogue's largest cost after the enumeration at vertex degree 9).
pub fn add_transitions(entries: &mut [Entry]) {
    let all = recomputed_transitions(entries, |_, t| t);
    for (e, t) in entries.iter_mut().zip(all) {
        e.transitions = t;
    }
}

/// The index of the first entry whose stored transitions are not those
/// [`add_transitions`] gives, if any (what `catalog verify` checks). Each entry's
/// transitions are compared as they are computed, so no second copy of the
/// entries is made (at vertex degree 9 that copy was GBs).
pub fn first_with_other_transitions(entries: &[Entry]) -> Option<usize> {
    let same = recomputed_transitions(entries, |i, t| entries[i].transitions == t);
    same.iter().position(|&s| !s)
}

/// `f(i, transitions of entry i)` for every entry, in parallel, the transitions
/// computed from the entries' graphs as [`add_transitions`] describes.
fn recomputed_transitions<T: Send>(entries: &[Entry], f: impl Fn(usize, Vec<Transition>) -> T + Sync) -> Vec<T> {
    {
        // Entries of several kinds and degrees share a graph: key each graph once.
        let mut group_of: HashMap<&RawSignature, u32, FxBuild> = HashMap::default();
        let mut groups: Vec<Vec<u32>> = Vec::new();
        // The boundary kinds' graphs lack their marks: no closed removal leads to
        // them, and removing a sheet of a marked graph is not decided yet
        // (proofs/boundary.md, "Open"), so they are kept out of both sides.
        for (i, e) in entries.iter().enumerate().filter(|(_, e)| !e.kind.is_marked()) {
            let g = *group_of.entry(&e.signature.graph).or_insert_with(|| {
                groups.push(Vec::new());
                (groups.len() - 1) as u32
            });
            groups[g as usize].push(i as u32);
        }
        // Per group, its keys end to end: (bytes, end of each key).
        let keyed: Vec<(Vec<u8>, Vec<usize>)> = groups
            .par_iter()
            .map(|g| {
                let (mut bytes, mut ends) = (Vec::new(), Vec::new());
                crate::signature::canonical_form_seeing_keys(&entries[g[0] as usize].signature.graph, |k| {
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
            groups.iter().map(|g| region_shape(&entries[g[0] as usize].signature.graph)).collect();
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
                index.get(key.as_slice()).map(|&g| groups[g as usize].iter().map(|&i| entries[i as usize].id.clone()).collect())
            })
            .unwrap_or_default()
        };
        entries
            .par_iter()
            .enumerate()
            .map(|(i, e)| f(i, if e.kind.is_marked() { Vec::new() } else { transitions_as_built(&e.signature.graph, &ids) }))
            .collect()
    }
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

    #[test]
    fn sheet_names_parse() {
        assert_eq!(parse_sheet("R1.0").unwrap(), (1, 0));
        assert!(parse_sheet("J1.0").is_err());
        assert!(parse_sheet("R1").is_err());
    }
}
