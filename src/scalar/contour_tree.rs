//! The contour tree: join and split trees merged by repeatedly transferring
//! leaves (Carr, Snoeyink & Axen 2003, §4.2; THEORY §8).
//!
//! A vertex that is a leaf of the join tree (a maximum) and has exactly one child
//! in the split tree is an *upper leaf* of the contour tree: its contour-tree arc
//! goes to its join-tree neighbour. Symmetrically for lower leaves. Transferring a
//! leaf deletes it from both trees (splicing it out of the tree where it is a
//! regular node) and may expose new leaves. Deleted nodes are skipped lazily with
//! path compression, so the whole merge is `O(n α(n))`.
//!
//! The result is **augmented**: every vertex is a node, and the tree has `n − 1`
//! arcs between vertices. [`ContourTree::supertree`] drops the regular vertices
//! (one neighbour above, one below), giving the **unaugmented** tree whose arcs
//! list the regular vertices they carry.
//!
//! Correct for connected, simply connected domains; only the 1-skeleton of the
//! mesh and the vertex order are used.

use std::sync::atomic::{AtomicU32, Ordering};

use super::graph::Neighbours;
use super::join_split::{merge_trees_of, MergeTree};
use super::order::VertexOrder;
use super::NONE;
use crate::error::{Error, Result};

/// What a vertex is in the contour tree (of the function perturbed by
/// simulation of simplicity).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NodeKind {
    /// No neighbour below.
    Min,
    /// No neighbour above.
    Max,
    /// At least two neighbours above or below.
    Saddle,
    /// Exactly one neighbour above and one below.
    Regular,
}

impl NodeKind {
    /// `min`, `max`, `saddle` or `regular`.
    pub fn as_str(self) -> &'static str {
        match self {
            NodeKind::Min => "min",
            NodeKind::Max => "max",
            NodeKind::Saddle => "saddle",
            NodeKind::Regular => "regular",
        }
    }
}

/// An augmented contour tree.
#[derive(Clone, Debug)]
pub struct ContourTree {
    /// The scalar values (unperturbed).
    pub values: Vec<f64>,
    /// The total order that breaks ties.
    pub order: VertexOrder,
    /// The `n − 1` arcs `[lower, upper]` (by the perturbed order).
    pub arcs: Vec<[u32; 2]>,
    up_off: Vec<u32>,
    up: Vec<u32>,
    down_off: Vec<u32>,
    down: Vec<u32>,
}

/// That a scalar field has one value per vertex of its domain (callers holding a
/// view of an array check this before copying it).
pub fn check_values_len(n_values: usize, n_vertices: usize) -> Result<()> {
    if n_values != n_vertices {
        return Err(Error::Input(format!(
            "scalar field has {n_values} values but the domain has {n_vertices} vertices"
        )));
    }
    Ok(())
}

/// The contour tree of the PL function `values` on the graph `g` (the
/// 1-skeleton of a simply connected triangulation).
///
/// Errors: a NaN value, a value count different from the vertex count, or a
/// disconnected domain.
///
/// Complexity: `O(n log n + m α(n))`.
///
/// ```
/// use reebcat::scalar::{contour_tree, EdgeGraph, NodeKind};
/// // A path 0-1-2 with a maximum in the middle.
/// let g = EdgeGraph::new(3, &[[0, 1], [1, 2]]).unwrap();
/// let ct = contour_tree(&g, &[0.0, 2.0, 1.0]).unwrap();
/// assert_eq!(ct.kind(1), NodeKind::Max);
/// assert_eq!(ct.supertree().arcs.len(), 2);
/// ```
pub fn contour_tree<G: Neighbours>(g: &G, values: &[f64]) -> Result<ContourTree> {
    check_values_len(values.len(), g.n_vertices())?;
    let order = VertexOrder::new(values)?;
    let (join, split) = merge_trees_of(g, &order);
    merge_trees(&join, &split, order, values.to_vec())
}

/// Follows `next` from `v` past deleted vertices, compressing the path.
fn resolve(next: &mut [u32], deleted: &[bool], v: u32) -> u32 {
    let mut t = next[v as usize];
    while t != NONE && deleted[t as usize] {
        t = next[t as usize];
    }
    // Path compression: point everything on the way straight at `t`.
    let mut x = next[v as usize];
    next[v as usize] = t;
    while x != NONE && x != t {
        let nx = next[x as usize];
        next[x as usize] = t;
        x = nx;
    }
    t
}

/// Merges an augmented join tree and split tree into the contour tree.
///
/// Errors when the domain is disconnected (several roots).
pub fn merge_trees(
    join: &MergeTree,
    split: &MergeTree,
    order: VertexOrder,
    values: Vec<f64>,
) -> Result<ContourTree> {
    let n = order.len();
    let roots = join.next.iter().filter(|&&p| p == NONE).count();
    if n > 0 && roots != 1 {
        return Err(Error::Input(format!(
            "the domain is not connected: {roots} components"
        )));
    }
    let mut jn = join.next.clone();
    let mut sn = split.next.clone();
    let mut up_deg = join.child_counts();
    let mut down_deg = split.child_counts();
    let mut deleted = vec![false; n];
    let mut queue: Vec<u32> = (0..n as u32)
        .filter(|&v| up_deg[v as usize] + down_deg[v as usize] == 1)
        .collect();
    let mut arcs = Vec::with_capacity(n.saturating_sub(1));
    while let Some(v) = queue.pop() {
        let vi = v as usize;
        if up_deg[vi] + down_deg[vi] != 1 {
            continue; // the last vertex: both degrees reached 0
        }
        if up_deg[vi] == 0 {
            // Upper leaf: its arc goes down to its join-tree neighbour.
            let u = resolve(&mut jn, &deleted, v);
            if u == NONE {
                return Err(Error::Internal(format!(
                    "contour tree merge: upper leaf {v} has no join neighbour"
                )));
            }
            arcs.push([u, v]);
            up_deg[u as usize] -= 1;
            if up_deg[u as usize] + down_deg[u as usize] == 1 {
                queue.push(u);
            }
        } else {
            let w = resolve(&mut sn, &deleted, v);
            if w == NONE {
                return Err(Error::Internal(format!(
                    "contour tree merge: lower leaf {v} has no split neighbour"
                )));
            }
            arcs.push([v, w]);
            down_deg[w as usize] -= 1;
            if up_deg[w as usize] + down_deg[w as usize] == 1 {
                queue.push(w);
            }
        }
        // Splicing `v` out of the other tree is implicit: its children resolve past it.
        deleted[vi] = true;
    }
    if arcs.len() + 1 != n.max(1) {
        return Err(Error::Internal(format!(
            "contour tree merge produced {} arcs for {n} vertices",
            arcs.len()
        )));
    }
    Ok(ContourTree::from_arcs(values, order, arcs))
}

fn csr(n: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> (Vec<u32>, Vec<u32>) {
    let mut off = vec![0u32; n + 1];
    for (a, _) in pairs.clone() {
        off[a as usize + 1] += 1;
    }
    for i in 0..n {
        off[i + 1] += off[i];
    }
    let mut fill = off.clone();
    let mut adj = vec![0u32; off[n] as usize];
    for (a, b) in pairs {
        adj[fill[a as usize] as usize] = b;
        fill[a as usize] += 1;
    }
    (off, adj)
}

/// The unaugmented contour tree.
#[derive(Clone, Debug)]
pub struct SuperTree {
    /// The supernodes (vertices that are not regular), by increasing perturbed value.
    pub nodes: Vec<u32>,
    /// `node_of[v]`: index of vertex `v` in `nodes`, or [`NONE`] for regular vertices.
    pub node_of: Vec<u32>,
    /// The superarcs.
    pub arcs: Vec<SuperArc>,
    /// `arc_of[v]`: the superarc carrying regular vertex `v`, or [`NONE`] for supernodes.
    pub arc_of: Vec<u32>,
}

/// A superarc: a monotone path of the augmented tree between two supernodes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SuperArc {
    /// Lower end (index into [`SuperTree::nodes`]).
    pub lo: u32,
    /// Upper end (index into [`SuperTree::nodes`]).
    pub hi: u32,
    /// Number of regular vertices on the arc.
    pub n_regular: u32,
}

impl SuperTree {
    /// The superarcs at every node: `adj[i]` lists `(arc, other node, whether the
    /// arc goes up from i)`. `O(s)`.
    pub fn adjacency(&self) -> Vec<Vec<(u32, u32, bool)>> {
        let mut adj = vec![Vec::new(); self.nodes.len()];
        for (i, a) in self.arcs.iter().enumerate() {
            adj[a.lo as usize].push((i as u32, a.hi, true));
            adj[a.hi as usize].push((i as u32, a.lo, false));
        }
        adj
    }
}

impl ContourTree {
    /// Builds the adjacency of the tree given its arcs `[lower, upper]`.
    pub fn from_arcs(values: Vec<f64>, order: VertexOrder, arcs: Vec<[u32; 2]>) -> ContourTree {
        let n = order.len();
        let (up_off, up) = csr(n, arcs.iter().map(|a| (a[0], a[1])));
        let (down_off, down) = csr(n, arcs.iter().map(|a| (a[1], a[0])));
        ContourTree {
            values,
            order,
            arcs,
            up_off,
            up,
            down_off,
            down,
        }
    }

    /// Number of vertices (nodes of the augmented tree).
    pub fn n_vertices(&self) -> usize {
        self.order.len()
    }

    /// The neighbours of `v` above it.
    pub fn up(&self, v: u32) -> &[u32] {
        &self.up[self.up_off[v as usize] as usize..self.up_off[v as usize + 1] as usize]
    }

    /// The neighbours of `v` below it.
    pub fn down(&self, v: u32) -> &[u32] {
        &self.down[self.down_off[v as usize] as usize..self.down_off[v as usize + 1] as usize]
    }

    /// The kind of vertex `v`.
    pub fn kind(&self, v: u32) -> NodeKind {
        match (self.down(v).len(), self.up(v).len()) {
            (0, _) => NodeKind::Min,
            (_, 0) => NodeKind::Max,
            (1, 1) => NodeKind::Regular,
            _ => NodeKind::Saddle,
        }
    }

    /// The unaugmented tree: supernodes and superarcs. `O(n)` work: one parallel
    /// memory-order pass finds the supernodes and the sole upper neighbour of each
    /// regular vertex; the chains are then walked once each, in parallel.
    pub fn supertree(&self) -> SuperTree {
        use rayon::prelude::*;
        let n = self.n_vertices();
        let deg = |off: &[u32], v: usize| off[v + 1] - off[v];
        // up1[v]: the upper neighbour of a regular vertex, NONE for supernodes.
        let up1: Vec<u32> = (0..n)
            .into_par_iter()
            .map(|v| {
                if deg(&self.up_off, v) == 1 && deg(&self.down_off, v) == 1 {
                    self.up[self.up_off[v] as usize]
                } else {
                    NONE
                }
            })
            .collect();
        let mut nodes: Vec<u32> = (0..n as u32)
            .into_par_iter()
            .filter(|&v| up1[v as usize] == NONE)
            .collect();
        nodes.par_sort_unstable_by_key(|&v| self.order.rank[v as usize]);
        let mut node_of = vec![NONE; n];
        for (i, &v) in nodes.iter().enumerate() {
            node_of[v as usize] = i as u32;
        }
        // Arc ids in node order; each chain is walked by one task (chains are disjoint).
        let mut first_arc = Vec::with_capacity(nodes.len());
        let mut acc = 0u32;
        for &v in &nodes {
            first_arc.push(acc);
            acc += self.up(v).len() as u32;
        }
        let arc_of_atomic: Vec<AtomicU32> = (0..n)
            .into_par_iter()
            .map(|_| AtomicU32::new(NONE))
            .collect();
        let arcs: Vec<SuperArc> = nodes
            .par_iter()
            .enumerate()
            .flat_map_iter(|(i, &s)| {
                let (up1, node_of, arc_of, first) = (&up1, &node_of, &arc_of_atomic, first_arc[i]);
                self.up(s).iter().enumerate().map(move |(k, &start)| {
                    let id = first + k as u32;
                    let (mut u, mut count) = (start, 0u32);
                    while up1[u as usize] != NONE {
                        arc_of[u as usize].store(id, Ordering::Relaxed);
                        count += 1;
                        u = up1[u as usize];
                    }
                    SuperArc {
                        lo: i as u32,
                        hi: node_of[u as usize],
                        n_regular: count,
                    }
                })
            })
            .collect();
        let arc_of: Vec<u32> = arc_of_atomic
            .into_par_iter()
            .map(AtomicU32::into_inner)
            .collect();
        SuperTree {
            nodes,
            node_of,
            arcs,
            arc_of,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::graph::EdgeGraph;

    #[test]
    fn w_shaped_path() {
        // Path 0..=6 with values 0 5 1 4 2 6 3: a zig-zag.
        let edges: Vec<[u32; 2]> = (0..6).map(|i| [i, i + 1]).collect();
        let g = EdgeGraph::new(7, &edges).unwrap();
        let ct = contour_tree(&g, &[0.0, 5.0, 1.0, 4.0, 2.0, 6.0, 3.0]).unwrap();
        // On a path (a 1-manifold, simply connected) the contour tree is the path itself.
        let mut arcs = ct.arcs.clone();
        arcs.sort();
        let mut want: Vec<[u32; 2]> = edges
            .iter()
            .map(|&[a, b]| if ct.order.below(a, b) { [a, b] } else { [b, a] })
            .collect();
        want.sort();
        assert_eq!(arcs, want);
        let st = ct.supertree();
        assert_eq!(st.nodes.len(), 7);
        assert_eq!(st.arcs.len(), 6);
    }

    #[test]
    fn disconnected_is_an_error() {
        let g = EdgeGraph::new(4, &[[0, 1], [2, 3]]).unwrap();
        assert!(contour_tree(&g, &[0.0, 1.0, 2.0, 3.0]).is_err());
    }

    #[test]
    fn regular_vertices_are_carried_by_superarcs() {
        let g = EdgeGraph::new(4, &[[0, 1], [1, 2], [2, 3]]).unwrap();
        let ct = contour_tree(&g, &[0.0, 1.0, 2.0, 3.0]).unwrap();
        let st = ct.supertree();
        assert_eq!(st.nodes, vec![0, 3]);
        assert_eq!(
            st.arcs,
            vec![SuperArc {
                lo: 0,
                hi: 1,
                n_regular: 2
            }]
        );
        assert_eq!(st.arc_of, vec![NONE, 0, 0, NONE]);
    }
}
