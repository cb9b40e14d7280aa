//! Join and split trees by union-find sweeps (Carr–Snoeyink–Axen 2003, §4;
//! THEORY §8).
//!
//! The **join tree** tracks the components of superlevel sets, sweeping from the
//! highest vertex down: its leaves are the maxima. The **split tree** tracks
//! sublevel sets, sweeping up: its leaves are the minima. Both are augmented (one
//! node per vertex), stored as the neighbour of each vertex towards the root: in
//! the join tree every vertex but the global minimum has exactly one lower
//! neighbour, in the split tree every vertex but the global maximum has exactly
//! one higher neighbour.
//!
//! Complexity: `O(m α(n))` for `m` edges after the sort.

use super::graph::Neighbours;
use super::order::VertexOrder;
use super::NONE;
use crate::cancel::Cancel;
use crate::error::Result;

/// Which sweep built a merge tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MergeKind {
    /// Superlevel sets, swept downwards; leaves are maxima; `next` points down.
    Join,
    /// Sublevel sets, swept upwards; leaves are minima; `next` points up.
    Split,
}

/// An augmented merge tree.
#[derive(Clone, Debug)]
pub struct MergeTree {
    /// Join or split.
    pub kind: MergeKind,
    /// `next[v]`: the neighbour of `v` towards the root ([`NONE`] at a root; there is
    /// one root per connected component of the domain).
    pub next: Vec<u32>,
}

/// The join tree of the perturbed function given by `order` on the graph `g`.
pub fn join_tree<G: Neighbours>(g: &G, order: &VertexOrder) -> MergeTree {
    let masks = neighbour_masks(g, order);
    MergeTree {
        kind: MergeKind::Join,
        next: sweep(g, order, masks.as_deref(), true, Cancel::never()),
    }
}

/// The split tree of the perturbed function given by `order` on the graph `g`.
pub fn split_tree<G: Neighbours>(g: &G, order: &VertexOrder) -> MergeTree {
    let masks = neighbour_masks(g, order);
    MergeTree {
        kind: MergeKind::Split,
        next: sweep(g, order, masks.as_deref(), false, Cancel::never()),
    }
}

/// Both trees, sharing one pass of neighbour masks, the two sweeps in parallel.
pub fn merge_trees_of<G: Neighbours>(g: &G, order: &VertexOrder) -> (MergeTree, MergeTree) {
    both_sweeps(g, order, Cancel::never())
}

/// [`merge_trees_of`], stopping with [`crate::Error::Cancelled`] once `cancel` is
/// set (polled every 2¹⁶ vertices of each sweep; the sweeps of an 8-million-sample
/// grid take about 10 s).
pub fn merge_trees_of_cancellable<G: Neighbours>(g: &G, order: &VertexOrder, cancel: &Cancel) -> Result<(MergeTree, MergeTree)> {
    let trees = both_sweeps(g, order, cancel);
    cancel.check()?;
    Ok(trees)
}

/// The two sweeps in parallel; once `cancel` is set they stop early (their trees
/// are then incomplete, and the caller reports the cancellation).
fn both_sweeps<G: Neighbours>(g: &G, order: &VertexOrder, cancel: &Cancel) -> (MergeTree, MergeTree) {
    let masks = neighbour_masks(g, order);
    let m = masks.as_deref();
    let (j, s) = rayon::join(|| sweep(g, order, m, true, cancel), || sweep(g, order, m, false, cancel));
    (
        MergeTree {
            kind: MergeKind::Join,
            next: j,
        },
        MergeTree {
            kind: MergeKind::Split,
            next: s,
        },
    )
}

/// For graphs of degree at most 16, bit `i` of `masks[v]` says that the `i`-th
/// neighbour of `v` is above it, bit `16 + i` that it is below. One parallel,
/// memory-order pass; the sweeps, which visit vertices in value order (randomly
/// in memory), then read one word per vertex instead of every neighbour's rank.
fn neighbour_masks<G: Neighbours>(g: &G, order: &VertexOrder) -> Option<Vec<u32>> {
    use rayon::prelude::*;
    if g.max_degree()? > 16 {
        return None;
    }
    let rank = &order.rank;
    Some(
        (0..order.len() as u32)
            .into_par_iter()
            .map(|v| {
                let rv = rank[v as usize];
                let (mut m, mut i) = (0u32, 0u32);
                g.for_each_neighbour(v, |u| {
                    m |= if rank[u as usize] > rv {
                        1 << i
                    } else {
                        1 << (16 + i)
                    };
                    i += 1;
                });
                m
            })
            .collect(),
    )
}

/// Union-find with each set's "last added vertex" stored next to the parent
/// pointer and size, so that a root access costs one cache line, not three: the
/// sweeps are bound by memory latency.
struct SweepSets {
    rec: Vec<[u32; 4]>, // parent, size, last, unused (16-byte records)
}

impl SweepSets {
    fn new(n: usize) -> Self {
        SweepSets {
            rec: (0..n as u32).map(|i| [i, 1, NONE, 0]).collect(),
        }
    }
    #[inline]
    fn find(&mut self, mut x: u32) -> u32 {
        loop {
            let p = self.rec[x as usize][0];
            if p == x {
                return x;
            }
            let gp = self.rec[p as usize][0];
            self.rec[x as usize][0] = gp;
            x = gp;
        }
    }
    #[inline]
    fn union_roots(&mut self, a: u32, b: u32) -> u32 {
        let (sa, sb) = (self.rec[a as usize][1], self.rec[b as usize][1]);
        let (big, small) = if sa >= sb { (a, b) } else { (b, a) };
        self.rec[small as usize][0] = big;
        self.rec[big as usize][1] = sa + sb;
        big
    }
    #[inline]
    fn last(&self, root: u32) -> u32 {
        self.rec[root as usize][2]
    }
    #[inline]
    fn set_last(&mut self, root: u32, v: u32) {
        self.rec[root as usize][2] = v;
    }
}

/// The sweep: add vertices in order; when `v` meets a component whose last-added
/// vertex is `w`, the tree gets the arc `w → v` and the components merge.
fn sweep<G: Neighbours>(
    g: &G,
    order: &VertexOrder,
    masks: Option<&[u32]>,
    downwards: bool,
    cancel: &Cancel,
) -> Vec<u32> {
    let n = order.len();
    let mut sets = SweepSets::new(n);
    let mut next = vec![NONE; n];
    let rank = &order.rank;
    let mut visit = |v: u32| {
        sets.set_last(v, v);
        let mut rv = v;
        let mut meet = |u: u32| {
            let ru = sets.find(u);
            if ru != rv {
                next[sets.last(ru) as usize] = v;
                rv = sets.union_roots(ru, rv);
                sets.set_last(rv, v);
            }
        };
        match masks {
            Some(m) => {
                let bits = if downwards {
                    m[v as usize] & 0xFFFF
                } else {
                    m[v as usize] >> 16
                };
                if bits != 0 {
                    let mut i = 0;
                    g.for_each_neighbour(v, |u| {
                        if bits & (1 << i) != 0 {
                            meet(u);
                        }
                        i += 1;
                    });
                }
            }
            None => {
                let rv_rank = rank[v as usize];
                g.for_each_neighbour(v, |u| {
                    let seen = if downwards {
                        rank[u as usize] > rv_rank
                    } else {
                        rank[u as usize] < rv_rank
                    };
                    if seen {
                        meet(u);
                    }
                });
            }
        }
    };
    // In chunks, the flag polled between them.
    let chunks = order.sorted.chunks(1 << 16);
    let mut run = |chunk: &[u32]| {
        if cancel.is_cancelled() {
            return;
        }
        if downwards {
            chunk.iter().rev().for_each(|&v| visit(v));
        } else {
            chunk.iter().for_each(|&v| visit(v));
        }
    };
    if downwards {
        chunks.rev().for_each(&mut run);
    } else {
        chunks.for_each(&mut run);
    }
    next
}

impl MergeTree {
    /// Number of children of each vertex (up-degree in the join tree, down-degree
    /// in the split tree).
    pub fn child_counts(&self) -> Vec<u32> {
        let mut c = vec![0u32; self.next.len()];
        for &p in &self.next {
            if p != NONE {
                c[p as usize] += 1;
            }
        }
        c
    }

    /// The 0-dimensional persistence pairs `(extremum, saddle)` read off the tree
    /// by the elder rule: at a merge the branch of the younger extremum (lower
    /// maximum in the join tree, higher minimum in the split tree) dies. For the
    /// split tree these are the pairs of the sublevel-set filtration, for the join
    /// tree those of the superlevel-set filtration. Essential classes (one per
    /// root) are not listed. `O(n)`.
    pub fn persistence_pairs(&self, order: &VertexOrder) -> Vec<(u32, u32)> {
        let n = self.next.len();
        let mut best = vec![NONE; n];
        let mut pairs = Vec::new();
        // "older" = born earlier in the sweep.
        let older = |a: u32, b: u32| match self.kind {
            MergeKind::Join => order.below(b, a),
            MergeKind::Split => order.below(a, b),
        };
        let mut visit = |v: u32| {
            if best[v as usize] == NONE {
                best[v as usize] = v;
            }
            let p = self.next[v as usize];
            if p != NONE {
                let (b, bp) = (best[v as usize], best[p as usize]);
                if bp == NONE {
                    best[p as usize] = b;
                } else if older(b, bp) {
                    pairs.push((bp, p));
                    best[p as usize] = b;
                } else {
                    pairs.push((b, p));
                }
            }
        };
        match self.kind {
            MergeKind::Join => order.sorted.iter().rev().for_each(|&v| visit(v)),
            MergeKind::Split => order.sorted.iter().for_each(|&v| visit(v)),
        }
        pairs
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::graph::EdgeGraph;

    #[test]
    fn path_with_two_maxima() {
        // 0 - 1 - 2 - 3 - 4 with values 0 3 1 4 2: maxima 1 and 3, saddle 2.
        let g = EdgeGraph::new(5, &[[0, 1], [1, 2], [2, 3], [3, 4]]).unwrap();
        let o = VertexOrder::new(&[0.0, 3.0, 1.0, 4.0, 2.0]).unwrap();
        let j = join_tree(&g, &o);
        assert_eq!(j.next, vec![NONE, 2, 0, 4, 2]);
        assert_eq!(j.persistence_pairs(&o), vec![(1, 2)]);
        let s = split_tree(&g, &o);
        // Minima 0, 2, 4 (4 is an end with neighbour 3 higher); saddles 1 and 3.
        assert_eq!(s.next[3], NONE);
        let mut p = s.persistence_pairs(&o);
        p.sort();
        assert_eq!(p, vec![(2, 1), (4, 3)]);
    }
}
