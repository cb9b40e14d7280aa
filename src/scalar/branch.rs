//! Branch decomposition and simplification of the contour tree (Pascucci et al.
//! 2004; thesis §4.2.2, §4.3.1–4.3.2).
//!
//! A branch decomposition partitions the superarcs into monotone paths, each
//! from an extremum either to another extremum (the one *master* branch) or to a
//! saddle on its *parent* branch. Three measures:
//!
//! * [`Measure::Height`] — the classical decomposition (Pascucci et al. 2004):
//!   repeatedly prune the leaf branch of least height `|f(extremum) − f(saddle)|`
//!   whose saddle keeps another arc on the leaf's side, merging through saddles
//!   that become regular. Priority queue, `O(s log s)`, inherently serial.
//! * [`Measure::Volume`] and [`Measure::SubtreeHeight`] — the thesis's local
//!   rule (§4.3.1): every supernode picks its best arc upwards and downwards by
//!   the measure of the subtree behind it ([`super::hypersweep`]); a branch
//!   continues through a node along its best-down/best-up pair. Subtree height
//!   is `max − min` over the subtree and the pruning node. `O(s α(s))`.
//!
//! Ties in the local rule are broken by the rank range among supernodes (the
//! simulation-of-simplicity refinement of the height), then volume, then arc index; ties of the
//! classical height by the rank distance, then the leaf. Volume grows strictly
//! when a subtree grows, so this order is strictly monotone under inclusion, and
//! that makes the local rule a valid decomposition: if an arc `a–b` were chosen
//! at neither end, with `a` preferring `a–b'` upwards and `b` preferring `c–b`
//! downwards, then `up_a(b) < up_a(b') < down_b(a) < down_b(c) < up_a(b)`, since
//! the subtree behind `b'` lies inside the one behind `a` seen from `b` and so
//! on — a contradiction; the same chain of nested subtrees shows that no branch
//! runs between two saddles, so every branch has an extremum and exactly one
//! branch (the master) has two.
//!
//! Subtree height and height differ only in the presence of *W-structures*
//! (paths of the tree that zig-zag, Hristov & Carr 2019); [`w_diameter`] measures
//! them: the largest number of maximal monotone pieces of a path in the tree.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use super::contour_tree::{ContourTree, SuperTree};
use super::hypersweep::{Side, SubtreeMeasures};
use crate::union_find::UnionFind;
use super::NONE;
use crate::error::{Error, Result};

/// What ranks branches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// Classical branch height (persistence-like), by leaf pruning.
    Height,
    /// Number of vertices in the subtree behind a branch.
    Volume,
    /// `max − min` over the subtree behind a branch (thesis §4.3.1).
    SubtreeHeight,
}

impl Measure {
    /// Parses `height`, `volume` or `subtree-height`.
    pub fn parse(s: &str) -> Result<Measure> {
        match s {
            "height" => Ok(Measure::Height),
            "volume" => Ok(Measure::Volume),
            "subtree-height" => Ok(Measure::SubtreeHeight),
            _ => Err(Error::Input(format!(
                "--measure '{s}': expected height, volume or subtree-height"
            ))),
        }
    }
    /// The name [`Measure::parse`] accepts.
    pub fn as_str(self) -> &'static str {
        match self {
            Measure::Height => "height",
            Measure::Volume => "volume",
            Measure::SubtreeHeight => "subtree-height",
        }
    }
}

/// One branch: a monotone path of superarcs.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    /// The extremum (leaf vertex) where the branch starts.
    pub extremum: u32,
    /// The vertex at the other end: a saddle on the parent branch, or for the
    /// master branch the other extremum.
    pub saddle: u32,
    /// Index of the parent branch; `None` for the master branch.
    pub parent: Option<usize>,
    /// The measure of the branch (`f64::INFINITY` for the master).
    pub importance: f64,
    /// Superarc indices, in increasing order of value.
    pub arcs: Vec<u32>,
}

/// A branch decomposition. `branches` are in pruning order: children come before
/// their parents and the master branch is last, so "the top N branches" are the
/// last N.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchDecomposition {
    /// The measure used.
    pub measure: Measure,
    /// The branches, least important first.
    pub branches: Vec<Branch>,
}

/// How to simplify.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Simplify {
    /// Keep the N most important branches (at least the master).
    TopN(usize),
    /// Keep the branches of importance at least T (and the master).
    Threshold(f64),
}

/// Total order of prunings for the local rule: measure, then volume, then arc.
fn side_key(node_values: &[f64], m: Measure, s: &Side) -> f64 {
    match m {
        Measure::Volume => s.volume as f64,
        _ => node_values[s.max as usize] - node_values[s.min as usize],
    }
}

/// The sort key of a pruning: measure, rank range (the simulation-of-simplicity
/// refinement of the height, also monotone under inclusion), volume.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key(f64, u32, u64);

fn key_of(node_values: &[f64], m: Measure, s: &Side) -> Key {
    Key(side_key(node_values, m, s), s.max - s.min, s.volume)
}

fn cmp_keys(a: (&Key, u32), b: (&Key, u32)) -> Ordering {
    a.0 .0
        .total_cmp(&b.0 .0)
        .then(a.0 .1.cmp(&b.0 .1))
        .then(a.0 .2.cmp(&b.0 .2))
        .then(a.1.cmp(&b.1))
}

/// The branch decomposition of the contour tree by `measure`. `measures` are the
/// hypersweep results for `st` (unused for [`Measure::Height`]).
pub fn branch_decomposition(
    ct: &ContourTree,
    st: &SuperTree,
    measures: &SubtreeMeasures,
    measure: Measure,
) -> Result<BranchDecomposition> {
    if st.arcs.is_empty() {
        return Ok(BranchDecomposition {
            measure,
            branches: Vec::new(),
        });
    }
    match measure {
        Measure::Height => by_pruning(ct, st),
        _ => by_local_rule(ct, st, measures, measure),
    }
}

fn degrees(st: &SuperTree) -> Vec<u32> {
    let mut deg = vec![0u32; st.nodes.len()];
    for a in &st.arcs {
        deg[a.lo as usize] += 1;
        deg[a.hi as usize] += 1;
    }
    deg
}

fn by_local_rule(
    ct: &ContourTree,
    st: &SuperTree,
    ms: &SubtreeMeasures,
    measure: Measure,
) -> Result<BranchDecomposition> {
    use rayon::prelude::*;
    let s = st.nodes.len();
    // Per-supernode values: the keys then never touch per-vertex arrays.
    let node_values: Vec<f64> = st
        .nodes
        .par_iter()
        .map(|&v| ct.values[v as usize])
        .collect();
    let up_keys: Vec<Key> = ms
        .up
        .par_iter()
        .map(|x| key_of(&node_values, measure, x))
        .collect();
    let down_keys: Vec<Key> = ms
        .down
        .par_iter()
        .map(|x| key_of(&node_values, measure, x))
        .collect();
    let mut best_up = vec![NONE; s];
    let mut best_down = vec![NONE; s];
    for (i, a) in st.arcs.iter().enumerate() {
        let i = i as u32;
        let (lo, hi) = (a.lo as usize, a.hi as usize);
        if best_up[lo] == NONE
            || cmp_keys(
                (&up_keys[i as usize], i),
                (&up_keys[best_up[lo] as usize], best_up[lo]),
            ) == Ordering::Greater
        {
            best_up[lo] = i;
        }
        if best_down[hi] == NONE
            || cmp_keys(
                (&down_keys[i as usize], i),
                (&down_keys[best_down[hi] as usize], best_down[hi]),
            ) == Ordering::Greater
        {
            best_down[hi] = i;
        }
    }
    let mut uf = UnionFind::new(st.arcs.len());
    for v in 0..s {
        if best_up[v] != NONE && best_down[v] != NONE {
            uf.union(best_up[v], best_down[v]);
        }
    }
    let deg = degrees(st);
    let mut class_of = vec![NONE; st.arcs.len()];
    let mut groups: Vec<Vec<u32>> = Vec::new();
    for i in 0..st.arcs.len() as u32 {
        let r = uf.find(i) as usize;
        if class_of[r] == NONE {
            class_of[r] = groups.len() as u32;
            groups.push(Vec::new());
        }
        groups[class_of[r] as usize].push(i);
    }
    let branch_of_arc = |i: u32, uf: &mut UnionFind| class_of[uf.find(i) as usize] as usize;
    // (side at the saddle, its key, its arc, extremum node, saddle node) per group.
    let mut info = Vec::with_capacity(groups.len());
    for g in groups.iter_mut() {
        g.sort_by_key(|&i| st.arcs[i as usize].lo);
        let (first, last) = (g[0] as usize, g[g.len() - 1] as usize);
        let (lo, hi) = (st.arcs[first].lo, st.arcs[last].hi);
        let (lo_leaf, hi_leaf) = (deg[lo as usize] == 1, deg[hi as usize] == 1);
        let entry = match (lo_leaf, hi_leaf) {
            (true, true) => None,
            (false, true) => Some((ms.up[first], up_keys[first], first as u32, hi, lo)),
            (true, false) => Some((ms.down[last], down_keys[last], last as u32, lo, hi)),
            (false, false) => {
                return Err(Error::Internal(format!(
                    "branch between saddles {} and {}",
                    st.nodes[lo as usize], st.nodes[hi as usize]
                )))
            }
        };
        info.push((entry, lo, hi));
    }
    let masters = info.iter().filter(|x| x.0.is_none()).count();
    if masters != 1 {
        return Err(Error::Internal(format!("{masters} master branches")));
    }
    let mut branches: Vec<(Option<(Key, u32)>, Branch)> = Vec::with_capacity(groups.len());
    for (g, (entry, lo, hi)) in groups.iter().zip(&info) {
        branches.push(match entry {
            None => (
                None,
                Branch {
                    extremum: st.nodes[*lo as usize],
                    saddle: st.nodes[*hi as usize],
                    parent: None,
                    importance: f64::INFINITY,
                    arcs: g.clone(),
                },
            ),
            Some((side, key, arc, ext, sad)) => (
                Some((*key, *arc)),
                Branch {
                    extremum: st.nodes[*ext as usize],
                    saddle: st.nodes[*sad as usize],
                    parent: Some(branch_of_arc(best_up[*sad as usize], &mut uf)),
                    importance: side_key(&node_values, measure, side),
                    arcs: g.clone(),
                },
            ),
        });
    }
    // Pruning order: by the total order of prunings (keys are distinct: the arc
    // breaks ties), master last.
    let mut keyed: Vec<(Key, u32, usize)> = branches
        .iter()
        .enumerate()
        .filter_map(|(i, b)| b.0.map(|(k, arc)| (k, arc, i)))
        .collect();
    keyed.par_sort_unstable_by(|x, y| cmp_keys((&x.0, x.1), (&y.0, y.1)));
    let mut idx: Vec<usize> = keyed.into_iter().map(|x| x.2).collect();
    idx.extend(branches.iter().position(|b| b.0.is_none()));
    Ok(BranchDecomposition {
        measure,
        branches: reorder(branches.into_iter().map(|b| b.1).collect(), &idx),
    })
}

/// Puts branches in the order `idx` and renumbers parents.
fn reorder(branches: Vec<Branch>, idx: &[usize]) -> Vec<Branch> {
    let mut new_of = vec![0usize; idx.len()];
    for (new, &old) in idx.iter().enumerate() {
        new_of[old] = new;
    }
    let mut out: Vec<Option<Branch>> = branches.into_iter().map(Some).collect();
    idx.iter()
        .map(|&old| {
            let mut b = out[old]
                .take()
                .unwrap_or_else(|| unreachable!("idx is a permutation"));
            b.parent = b.parent.map(|p| new_of[p]);
            b
        })
        .collect()
}

#[derive(PartialEq)]
struct Entry {
    height: f64,
    span: u32,
    leaf: u32,
    version: u32,
}
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on (height, leaf).
        o.height
            .total_cmp(&self.height)
            .then(o.span.cmp(&self.span))
            .then(o.leaf.cmp(&self.leaf))
            .then(o.version.cmp(&self.version))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Pascucci et al. (2004): prune least-height valid leaves, merge through regular nodes.
fn by_pruning(ct: &ContourTree, st: &SuperTree) -> Result<BranchDecomposition> {
    let s = st.nodes.len();
    let value = |node: u32| ct.values[st.nodes[node as usize] as usize];
    let adj = st.adjacency();
    let mut up_cnt = vec![0u32; s];
    let mut down_cnt = vec![0u32; s];
    for a in &st.arcs {
        up_cnt[a.lo as usize] += 1;
        down_cnt[a.hi as usize] += 1;
    }
    let mut uf = UnionFind::new(st.arcs.len());
    let mut ends: Vec<[u32; 2]> = st.arcs.iter().map(|a| [a.lo, a.hi]).collect();
    let mut removed = vec![false; st.arcs.len()];
    let mut version = vec![0u32; s];
    let mut merged_at = vec![NONE; s];
    let mut heap = BinaryHeap::new();
    let leaf_height = |leaf: u32, e: [u32; 2]| {
        let other = if e[0] == leaf { e[1] } else { e[0] };
        ((value(leaf) - value(other)).abs(), other)
    };
    // The rank distance refines equal heights (simulation of simplicity).
    let rank = |node: u32| ct.order.rank[st.nodes[node as usize] as usize];
    let span = |e: [u32; 2]| rank(e[1]) - rank(e[0]);
    for v in 0..s as u32 {
        if adj[v as usize].len() == 1 {
            let e = adj[v as usize][0].0 as usize;
            heap.push(Entry {
                height: leaf_height(v, ends[e]).0,
                span: span(ends[e]),
                leaf: v,
                version: 0,
            });
        }
    }
    let mut live = st.arcs.len();
    let mut pruned: Vec<(Branch, u32)> = Vec::new(); // (branch, saddle node)
    while live > 1 {
        let Some(Entry {
            leaf, version: ver, ..
        }) = heap.pop()
        else {
            return Err(Error::Internal("branch pruning ran out of leaves".into()));
        };
        if ver != version[leaf as usize] {
            continue;
        }
        let e = uf.find(adj[leaf as usize][0].0);
        let (h, a) = leaf_height(leaf, ends[e as usize]);
        let upper = ends[e as usize][1] == leaf;
        let valid = if upper {
            up_cnt[a as usize] >= 2
        } else {
            down_cnt[a as usize] >= 2
        };
        if !valid {
            continue; // re-queued when `a` becomes regular and the leaf's arc extends
        }
        removed[e as usize] = true;
        live -= 1;
        if upper {
            up_cnt[a as usize] -= 1;
        } else {
            down_cnt[a as usize] -= 1;
        }
        pruned.push((
            Branch {
                extremum: st.nodes[leaf as usize],
                saddle: st.nodes[a as usize],
                parent: None,
                importance: h,
                arcs: vec![e],
            },
            a,
        ));
        if up_cnt[a as usize] == 1 && down_cnt[a as usize] == 1 {
            let mut rest: Vec<u32> = adj[a as usize]
                .iter()
                .map(|&(i, _, _)| uf.find(i))
                .filter(|&r| !removed[r as usize])
                .collect();
            rest.sort_unstable();
            rest.dedup();
            if rest.len() != 2 {
                return Err(Error::Internal(format!(
                    "regularised node has {} arcs",
                    rest.len()
                )));
            }
            let (d, u) = if ends[rest[0] as usize][1] == a {
                (rest[0], rest[1])
            } else {
                (rest[1], rest[0])
            };
            let new_ends = [ends[d as usize][0], ends[u as usize][1]];
            let r = uf.union_roots(d, u);
            ends[r as usize] = new_ends;
            merged_at[a as usize] = r;
            live -= 1;
            for end in new_ends {
                if adj[end as usize].len() == 1 {
                    version[end as usize] += 1;
                    let hh = leaf_height(end, new_ends).0;
                    heap.push(Entry {
                        height: hh,
                        span: span(new_ends),
                        leaf: end,
                        version: version[end as usize],
                    });
                }
            }
        }
    }
    // The class of each superarc, frozen once pruned.
    let root_of: Vec<u32> = (0..st.arcs.len() as u32).map(|i| uf.find(i)).collect();
    let master_root = (0..st.arcs.len())
        .find(|&i| !removed[root_of[i] as usize])
        .map(|i| root_of[i]);
    let Some(master_root) = master_root else {
        return Err(Error::Internal("no master branch".into()));
    };
    let mut branch_of_root = vec![usize::MAX; st.arcs.len()];
    let mut branches: Vec<Branch> = Vec::with_capacity(pruned.len() + 1);
    let mut saddles = Vec::new();
    for (b, a) in pruned {
        branch_of_root[b.arcs[0] as usize] = branches.len();
        branches.push(b);
        saddles.push(a);
    }
    branch_of_root[master_root as usize] = branches.len();
    let [mlo, mhi] = ends[master_root as usize];
    branches.push(Branch {
        extremum: st.nodes[mlo as usize],
        saddle: st.nodes[mhi as usize],
        parent: None,
        importance: f64::INFINITY,
        arcs: vec![master_root],
    });
    for b in branches.iter_mut() {
        b.arcs.clear();
    }
    for (i, &r) in root_of.iter().enumerate() {
        branches[branch_of_root[r as usize]].arcs.push(i as u32);
    }
    for (k, &a) in saddles.iter().enumerate() {
        let r = merged_at[a as usize];
        if r == NONE {
            return Err(Error::Internal(format!(
                "saddle {} never became regular",
                st.nodes[a as usize]
            )));
        }
        branches[k].parent = Some(branch_of_root[uf.find(r) as usize]);
    }
    for b in branches.iter_mut() {
        b.arcs.sort_by_key(|&i| st.arcs[i as usize].lo);
    }
    Ok(BranchDecomposition {
        measure: Measure::Height,
        branches,
    })
}

impl BranchDecomposition {
    /// Which branches survive the simplification (closed under parents).
    pub fn kept(&self, how: Simplify) -> Vec<bool> {
        let n = self.branches.len();
        let mut keep: Vec<bool> = match how {
            Simplify::TopN(k) => (0..n).map(|i| i + k.max(1) >= n).collect(),
            Simplify::Threshold(t) => self.branches.iter().map(|b| b.importance >= t).collect(),
        };
        for i in (0..n).rev() {
            if keep[i] {
                let mut p = self.branches[i].parent;
                while let Some(q) = p {
                    if keep[q] {
                        break;
                    }
                    keep[q] = true;
                    p = self.branches[q].parent;
                }
            }
        }
        keep
    }

    /// The simplified tree of the kept branches: its nodes (vertices) and arcs
    /// `[lower, upper]` (vertices). Saddles where only pruned branches attached
    /// become regular and disappear.
    pub fn simplified_tree(&self, st: &SuperTree, keep: &[bool]) -> (Vec<u32>, Vec<[u32; 2]>) {
        let mut is_node = vec![false; st.nodes.len()];
        for (b, &k) in self.branches.iter().zip(keep) {
            if k {
                is_node[st.node_of[b.extremum as usize] as usize] = true;
                is_node[st.node_of[b.saddle as usize] as usize] = true;
            }
        }
        let mut arcs = Vec::new();
        for (b, &k) in self.branches.iter().zip(keep) {
            if !k || b.arcs.is_empty() {
                continue;
            }
            let mut start = st.arcs[b.arcs[0] as usize].lo;
            for &i in &b.arcs {
                let hi = st.arcs[i as usize].hi;
                if is_node[hi as usize] {
                    arcs.push([st.nodes[start as usize], st.nodes[hi as usize]]);
                    start = hi;
                }
            }
        }
        let nodes = (0..st.nodes.len())
            .filter(|&i| is_node[i])
            .map(|i| st.nodes[i])
            .collect();
        (nodes, arcs)
    }
}

/// The W-structure diameter: the largest number of maximal monotone pieces of a
/// path between two nodes of the tree (1 for a single arc, 2 for max–saddle–max;
/// 3 or more means a W-structure, Hristov & Carr 2019). Tree DP, `O(s)`.
pub fn w_diameter(st: &SuperTree) -> usize {
    let s = st.nodes.len();
    if st.arcs.is_empty() {
        return 0;
    }
    let adj = st.adjacency();
    // Iterative DFS order from node 0.
    let mut order = Vec::with_capacity(s);
    let mut parent = vec![(NONE, false); s]; // (parent node, child is above parent)
    let mut seen = vec![false; s];
    let mut stack = vec![0u32];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        order.push(v);
        for &(_, w, up) in &adj[v as usize] {
            if !seen[w as usize] {
                seen[w as usize] = true;
                parent[w as usize] = (v, up);
                stack.push(w);
            }
        }
    }
    // best[v][d]: most pieces of a path from v into its subtree whose first arc goes in direction d (1 = up).
    let mut best = vec![[0usize; 2]; s];
    let mut top2 = vec![[[0usize; 2]; 2]; s]; // per direction, the two largest
    let mut diam = 1;
    for &v in order.iter().rev() {
        let vi = v as usize;
        for d in 0..2 {
            let [a, b] = top2[vi][d];
            diam = diam.max(a + b); // both children the same direction: v is a turning point
            best[vi][d] = a;
        }
        let (u0, u1) = (top2[vi][0][0], top2[vi][1][0]);
        if u0 > 0 && u1 > 0 {
            diam = diam.max(u0 + u1 - 1); // monotone through v
        }
        let (p, up) = parent[vi];
        if p != NONE {
            let d = up as usize;
            let cand = 1usize.max(best[vi][d]).max(best[vi][1 - d] + 1);
            diam = diam.max(cand);
            let t = &mut top2[p as usize][d];
            if cand > t[0] {
                t[1] = t[0];
                t[0] = cand;
            } else if cand > t[1] {
                t[1] = cand;
            }
        }
    }
    diam
}
