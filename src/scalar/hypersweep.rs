//! Hypersweeps: subtree measures of the contour tree by a data-parallel sweep
//! (thesis §4.3, Fig. 4.4–4.5).
//!
//! For every superarc and each of its two ends, the *subtree* hanging off that
//! end through the arc is the component of the tree minus the end node that
//! contains the arc. We compute for each such pruning
//! * the **volume**: the number of vertices (supernodes and regular nodes) in the
//!   subtree, the thesis's approximation of contour volume;
//! * the **minimum** and **maximum** supernode of the subtree together with the
//!   pruning node (thesis §4.3.1: "add the value of the supernode itself"); their
//!   difference in value is the **subtree height**. Regular nodes never matter
//!   here: they lie between the ends of their arcs.
//!
//! The thesis contracts the tree along its hyperstructure and re-roots it at the
//! global minimum (maximum) for the min (max) sweep. We use the other classical
//! parallel tree scheme (Tarjan & Vishkin 1985): an **Euler tour** of the
//! superarcs, ranked by the ruling-set method, turns every rooted subtree into a
//! contiguous range of the preorder, and its complement into a prefix plus a
//! suffix. Volumes are then differences of one parallel prefix sum; minima and
//! maxima are range queries on a blocked sparse table (subtrees) and prefix /
//! suffix scans (complements), so one rooting serves both directions of every
//! arc and no re-rooting is needed.
//!
//! Complexity for `s` supernodes: `O(s log s)` work and `O(log s)` depth
//! for the sort, `O(s)` work and `O(s / K + K)` depth for the list ranking,
//! `O(s)` memory. [`subtree_measures_naive`] is the
//! `O(s²)` serial reference the tests compare against.

use std::sync::atomic::{AtomicU32, Ordering};

use rayon::prelude::*;

use super::contour_tree::{ContourTree, SuperTree};
use super::NONE;

/// Measures of one pruning (one end of one superarc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Side {
    /// Vertices in the subtree (not counting the pruning node).
    pub volume: u64,
    /// Lowest node of the subtree and the pruning node (perturbed order), as an
    /// index into [`SuperTree::nodes`] (which are sorted, so the index order is
    /// the perturbed order).
    pub min: u32,
    /// Highest node of the subtree and the pruning node, likewise.
    pub max: u32,
}

/// Subtree measures of every superarc.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SubtreeMeasures {
    /// `up[i]`: the subtree hanging above the lower end of arc `i` (contains its upper end).
    pub up: Vec<Side>,
    /// `down[i]`: the subtree hanging below the upper end of arc `i` (contains its lower end).
    pub down: Vec<Side>,
}

impl SubtreeMeasures {
    /// The subtree height `f(max) − f(min)` of a side.
    pub fn height(ct: &ContourTree, st: &SuperTree, s: &Side) -> f64 {
        ct.values[st.nodes[s.max as usize] as usize] - ct.values[st.nodes[s.min as usize] as usize]
    }
}

fn scatter(n: usize, pairs: impl IndexedParallelIterator<Item = (u32, u32)>) -> Vec<u32> {
    let out: Vec<AtomicU32> = (0..n)
        .into_par_iter()
        .map(|_| AtomicU32::new(NONE))
        .collect();
    pairs.for_each(|(i, v)| out[i as usize].store(v, Ordering::Relaxed));
    out.into_par_iter().map(AtomicU32::into_inner).collect()
}

/// Exclusive prefix sums (length `len + 1`) by a two-pass blocked scan.
fn prefix_sums(x: &[u64]) -> Vec<u64> {
    const CHUNK: usize = 1 << 14;
    let sums: Vec<u64> = x.par_chunks(CHUNK).map(|c| c.iter().sum()).collect();
    let mut starts = Vec::with_capacity(sums.len());
    let mut acc = 0u64;
    for s in &sums {
        starts.push(acc);
        acc += s;
    }
    let mut out = vec![0u64; x.len() + 1];
    out[1..]
        .par_chunks_mut(CHUNK)
        .zip(x.par_chunks(CHUNK))
        .zip(starts.par_iter())
        .for_each(|((o, c), &s)| {
            let mut a = s;
            for (oi, &ci) in o.iter_mut().zip(c) {
                a += ci;
                *oi = a;
            }
        });
    out
}

/// Exclusive scan under an associative `op` with identity `id` (length `len + 1`),
/// by the same two-pass blocked scheme as [`prefix_sums`].
fn scan(x: &[u32], id: u32, op: fn(u32, u32) -> u32) -> Vec<u32> {
    const CHUNK: usize = 1 << 14;
    let sums: Vec<u32> = x
        .par_chunks(CHUNK)
        .map(|c| c.iter().copied().fold(id, op))
        .collect();
    let mut starts = Vec::with_capacity(sums.len());
    let mut acc = id;
    for &t in &sums {
        starts.push(acc);
        acc = op(acc, t);
    }
    let mut out = vec![id; x.len() + 1];
    out[1..]
        .par_chunks_mut(CHUNK)
        .zip(x.par_chunks(CHUNK))
        .zip(starts.par_iter())
        .for_each(|((o, c), &st)| {
            let mut a = st;
            for (oi, &ci) in o.iter_mut().zip(c) {
                a = op(a, ci);
                *oi = a;
            }
        });
    out
}

/// Range minimum (or maximum) queries: blocks of 16 plus a sparse table over the
/// block extremes. `O(n)` space, queries `O(16)`.
struct RangeExtreme {
    data: Vec<u32>,
    table: Vec<Vec<u32>>,
    max: bool,
}

const BLOCK: usize = 16;

impl RangeExtreme {
    fn new(data: Vec<u32>, max: bool) -> Self {
        let pick = move |a: u32, b: u32| if max { a.max(b) } else { a.min(b) };
        let base: Vec<u32> = data
            .par_chunks(BLOCK)
            .map(|c| c.iter().copied().reduce(pick).unwrap_or(0))
            .collect();
        let mut table = vec![base];
        let mut w = 1;
        while 2 * w <= table[0].len() {
            let prev = table.last().map(|t| t.as_slice()).unwrap_or(&[]);
            let next: Vec<u32> = (0..prev.len() - w)
                .into_par_iter()
                .map(|i| pick(prev[i], prev[i + w]))
                .collect();
            table.push(next);
            w *= 2;
        }
        RangeExtreme { data, table, max }
    }

    fn pick(&self, a: u32, b: u32) -> u32 {
        if self.max {
            a.max(b)
        } else {
            a.min(b)
        }
    }

    /// Extreme over `[l, r)`, or `None` when empty.
    fn query(&self, l: usize, r: usize) -> Option<u32> {
        if l >= r {
            return None;
        }
        let (bl, br) = (l.div_ceil(BLOCK), r / BLOCK);
        if bl >= br {
            return self.data[l..r]
                .iter()
                .copied()
                .reduce(|a, b| self.pick(a, b));
        }
        let mut acc = self.data[l..bl * BLOCK]
            .iter()
            .copied()
            .chain(self.data[br * BLOCK..r].iter().copied())
            .fold(None, |a: Option<u32>, b| {
                Some(a.map_or(b, |a| self.pick(a, b)))
            });
        let k = (usize::BITS - 1 - (br - bl).leading_zeros()) as usize;
        let t = &self.table[k];
        let m = self.pick(t[bl], t[br - (1 << k)]);
        acc = Some(acc.map_or(m, |a| self.pick(a, m)));
        acc
    }
}

/// Position of every element of the linked list `succ` (ending in [`NONE`]) that
/// starts at `head`, by the sublist ("ruling set") method of Helman & JáJá
/// (2001): rulers every `K` positions walk their sublists in parallel, a serial
/// pass ranks the `m / K` rulers, and a parallel pass adds the offsets. `O(m)`
/// work, unlike the `O(m log m)` of pointer jumping.
fn list_rank(succ: &[u32], head: u32) -> Vec<u32> {
    const K: usize = 128;
    let m = succ.len();
    let is_ruler = |p: usize| p % K == 0 || p == head as usize;
    let rulers: Vec<u32> = (0..m)
        .filter(|&p| p % K == 0)
        .map(|p| p as u32)
        .chain(if head as usize % K != 0 {
            Some(head)
        } else {
            None
        })
        .collect();
    let n_r = rulers.len();
    let sub: Vec<AtomicU32> = (0..m).into_par_iter().map(|_| AtomicU32::new(0)).collect();
    let local: Vec<AtomicU32> = (0..m).into_par_iter().map(|_| AtomicU32::new(0)).collect();
    // Walk each sublist: (length, next ruler position or NONE).
    let walks: Vec<(u32, u32)> = rulers
        .par_iter()
        .enumerate()
        .map(|(r, &start)| {
            let mut p = start as usize;
            let mut k = 0u32;
            loop {
                sub[p].store(r as u32, Ordering::Relaxed);
                local[p].store(k, Ordering::Relaxed);
                k += 1;
                let n = succ[p];
                if n == NONE || is_ruler(n as usize) {
                    return (k, n);
                }
                p = n as usize;
            }
        })
        .collect();
    // Rank the rulers along the list.
    let index_of = |pos: u32| -> usize {
        if pos as usize % K == 0 {
            pos as usize / K
        } else {
            n_r - 1 // the head, appended last
        }
    };
    let mut offset = vec![0u32; n_r];
    let (mut r, mut acc) = (index_of(head), 0u32);
    loop {
        offset[r] = acc;
        acc += walks[r].0;
        match walks[r].1 {
            NONE => break,
            next => r = index_of(next),
        }
    }
    (0..m)
        .into_par_iter()
        .map(|p| offset[sub[p].load(Ordering::Relaxed) as usize] + local[p].load(Ordering::Relaxed))
        .collect()
}

/// Subtree volume, minimum and maximum of both prunings of every superarc, by the
/// parallel Euler-tour sweep described in the module docs. Runs on the current
/// rayon pool.
pub fn subtree_measures(st: &SuperTree) -> SubtreeMeasures {
    let s = st.nodes.len();
    let a = st.arcs.len();
    if a == 0 {
        return SubtreeMeasures {
            up: Vec::new(),
            down: Vec::new(),
        };
    }
    let m = 2 * a;
    // Directed edge d: 2i = lo→hi of arc i, 2i+1 = hi→lo.
    let src = |d: usize| {
        let arc = &st.arcs[d / 2];
        if d % 2 == 0 {
            arc.lo
        } else {
            arc.hi
        }
    };
    // Adjacency positions: edges sorted by source (one parallel sort of packed keys).
    let mut keys: Vec<u64> = (0..m as u64)
        .into_par_iter()
        .map(|d| (src(d as usize) as u64) << 32 | d)
        .collect();
    keys.par_sort_unstable();
    let by_src: Vec<u32> = keys.par_iter().map(|&k| k as u32).collect();
    let pos_of = scatter(
        m,
        by_src.par_iter().enumerate().map(|(p, &d)| (d, p as u32)),
    );
    let off: Vec<u32> = (0..=s as u64)
        .into_par_iter()
        .map(|v| keys.partition_point(|&k| (k >> 32) < v) as u32)
        .collect();
    drop(keys);
    // Euler tour successor in position space: after u→v comes v→(next neighbour of v after u).
    let start = off[0];
    let succ: Vec<u32> = (0..m)
        .into_par_iter()
        .map(|p| {
            let d = by_src[p] as usize;
            let q = pos_of[d ^ 1];
            let v = src(d ^ 1) as usize;
            let (o, deg) = (off[v], off[v + 1] - off[v]);
            let nxt = o + (q - o + 1) % deg;
            if nxt == start {
                NONE
            } else {
                nxt
            }
        })
        .collect();
    let tour_pos = list_rank(&succ, start);
    // Orientation: the first traversal of an arc goes from parent to child.
    let child_enter_exit: Vec<(u32, u32, u32, u32)> = (0..a)
        .into_par_iter()
        .map(|i| {
            let (t0, t1) = (
                tour_pos[pos_of[2 * i] as usize],
                tour_pos[pos_of[2 * i + 1] as usize],
            );
            let arc = &st.arcs[i];
            if t0 < t1 {
                (arc.hi, arc.lo, t0, t1)
            } else {
                (arc.lo, arc.hi, t1, t0)
            }
        })
        .collect();
    let down_at_tour = scatter(m, child_enter_exit.par_iter().map(|&(_, _, e, _)| (e, 1)));
    let flags: Vec<u64> = down_at_tour.par_iter().map(|&f| (f == 1) as u64).collect();
    let downs_before = prefix_sums(&flags);
    // Preorder index and subtree size (in supernodes) of every node.
    let pre_of_child: Vec<(u32, u32)> = child_enter_exit
        .par_iter()
        .map(|&(_, _, e, x)| (1 + downs_before[e as usize] as u32, (x - e).div_ceil(2)))
        .collect();
    let mut pre_size = vec![(0u32, s as u32); s];
    // Each node is the child of exactly one arc; writes are disjoint.
    let pre_atomic = scatter(
        s,
        child_enter_exit
            .par_iter()
            .zip(pre_of_child.par_iter())
            .map(|(&(c, _, _, _), &(p, _))| (c, p)),
    );
    let size_atomic = scatter(
        s,
        child_enter_exit
            .par_iter()
            .zip(pre_of_child.par_iter())
            .map(|(&(c, _, _, _), &(_, z))| (c, z)),
    );
    pre_size.par_iter_mut().enumerate().for_each(|(v, ps)| {
        if pre_atomic[v] != NONE {
            *ps = (pre_atomic[v], size_atomic[v]);
        }
    });
    let node_at_pre = scatter(
        s,
        pre_size
            .par_iter()
            .enumerate()
            .map(|(v, &(p, _))| (p, v as u32)),
    );
    // Regular vertices of an arc are attributed to its child end.
    let reg_of_child = scatter(
        s,
        child_enter_exit
            .par_iter()
            .enumerate()
            .map(|(i, &(c, _, _, _))| (c, st.arcs[i].n_regular)),
    );
    let weights: Vec<u64> = node_at_pre
        .par_iter()
        .map(|&v| {
            1 + if reg_of_child[v as usize] == NONE {
                0
            } else {
                reg_of_child[v as usize] as u64
            }
        })
        .collect();
    let vol = prefix_sums(&weights);
    let total = vol[s];
    // Node indices are ranks among the supernodes: no lookups into per-vertex arrays.
    let ranks: Vec<u32> = node_at_pre.clone();
    // Complements of subtrees are a prefix plus a suffix of the preorder:
    // prefix and suffix extremes answer them in O(1).
    let pre_min = scan(&ranks, u32::MAX, u32::min);
    let pre_max = scan(&ranks, 0, u32::max);
    let rev: Vec<u32> = ranks.par_iter().rev().copied().collect();
    let suf_min = scan(&rev, u32::MAX, u32::min);
    let suf_max = scan(&rev, 0, u32::max);
    let rmin = RangeExtreme::new(ranks.clone(), false);
    let rmax = RangeExtreme::new(ranks, true);
    let sides: Vec<(Side, Side)> = child_enter_exit
        .par_iter()
        .enumerate()
        .map(|(i, &(c, p, _, _))| {
            let (pre, size) = pre_size[c as usize];
            let (l, r) = (pre as usize, (pre + size) as usize);
            let inside_vol = vol[r] - vol[l];
            let (rc, rp) = (c, p);
            let inside = Side {
                volume: inside_vol,
                min: rmin.query(l, r).map_or(rp, |x| x.min(rp)),
                max: rmax.query(l, r).map_or(rp, |x| x.max(rp)),
            };
            // pre_*[l] covers [0, l); suf_*[s - r] covers [r, s).
            let omin = rc.min(pre_min[l]).min(suf_min[s - r]);
            let omax = rc.max(pre_max[l]).max(suf_max[s - r]);
            let outside = Side {
                volume: total - inside_vol + st.arcs[i].n_regular as u64,
                min: omin,
                max: omax,
            };
            // `inside` hangs off the parent p; it is the up side when p is the lower end.
            if p == st.arcs[i].lo {
                (inside, outside)
            } else {
                (outside, inside)
            }
        })
        .collect();
    let (up, down) = sides.into_iter().unzip();
    SubtreeMeasures { up, down }
}

/// The serial `O(s²)` reference: for every pruning, walk the subtree explicitly.
pub fn subtree_measures_naive(st: &SuperTree) -> SubtreeMeasures {
    let adj = st.adjacency();
    let side = |from: u32, first: u32, arc: u32| {
        let mut vol = st.arcs[arc as usize].n_regular as u64;
        let (mut mn, mut mx) = (from, from);
        let mut stack = vec![(first, from)];
        while let Some((v, parent)) = stack.pop() {
            vol += 1;
            // Node indices follow the perturbed order.
            mn = mn.min(v);
            mx = mx.max(v);
            for &(e, w, _) in &adj[v as usize] {
                if w != parent {
                    vol += st.arcs[e as usize].n_regular as u64;
                    stack.push((w, v));
                }
            }
        }
        Side {
            volume: vol,
            min: mn,
            max: mx,
        }
    };
    let up = st
        .arcs
        .iter()
        .enumerate()
        .map(|(i, a)| side(a.lo, a.hi, i as u32))
        .collect();
    let down = st
        .arcs
        .iter()
        .enumerate()
        .map(|(i, a)| side(a.hi, a.lo, i as u32))
        .collect();
    SubtreeMeasures { up, down }
}
