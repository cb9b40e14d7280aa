//! The Reeb graph of a PL function on a triangulated surface, loops allowed
//! (THEORY §7 "fiber surfaces and the contour tree as oracle", §8).
//!
//! **Algorithm: contour tracking.** Sweep the vertices upwards in the order of
//! simulation of simplicity. Between two consecutive vertices the level set is a
//! union of circles and arcs, each a set of *crossing edges* (one end below, one
//! above) joined through triangles; every such component is a piece of one Reeb
//! arc, identified by a label on its crossing edges. Passing vertex `v` closes the
//! arcs of the components through `v`'s lower edges and opens one arc per
//! component through its upper edges, found by walking those components along the
//! triangles. A component that does not touch `v` keeps its edges and its label
//! (a triangle joining it to an upper edge of `v` would contain a lower edge of
//! `v` as well). The result is the augmented Reeb graph; regular vertices (one arc
//! in, one out) are then spliced out.
//!
//! Unlike a union-find sweep, this handles splits and therefore loops: a torus
//! with a height function gives one loop, a genus-g surface g loops.
//!
//! Complexity: `O(n log n + Σ_v |contours through v|)`, at most `O(n·m)`; fine for
//! the oracle sizes it is meant for (fiber surfaces of small stars).
//!
//! **Circle-valued functions** (the angle along a polygon): the caller cuts the
//! circle at an angle `θ₀` that is no vertex value, splits the surface along the
//! level set `θ = θ₀` (new vertices on the crossed edges, duplicated on both
//! sides with values `θ₀` and `θ₀ + 2π`, the angles of the others lifted into
//! `(θ₀, θ₀ + 2π)`), and calls [`reeb_graph`] on the cut surface. The minima at
//! `θ₀` and maxima at `θ₀ + 2π` that come from the cut are then glued pairwise (a
//! cut vertex and its duplicate lie on the same contour) to close the circle.
//! Vertices in no triangle are ignored.

use super::contour_tree::NodeKind;
use super::order::VertexOrder;
use crate::union_find::UnionFind;
use super::NONE;
use crate::error::{Error, Result};

/// A node of a Reeb graph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReebNode {
    /// The vertex of the surface.
    pub vertex: u32,
    /// Its value.
    pub value: f64,
    /// Minimum, maximum or saddle; regular only for a vertex the caller asked to
    /// keep ([`reeb_graph_keeping`]).
    pub kind: NodeKind,
}

/// A Reeb graph: critical nodes and monotone arcs (parallel arcs form loops).
#[derive(Clone, Debug, PartialEq)]
pub struct ReebGraph {
    /// Nodes, by increasing perturbed value.
    pub nodes: Vec<ReebNode>,
    /// Arcs `[lower node, upper node]` (indices into `nodes`).
    pub arcs: Vec<[usize; 2]>,
}

impl ReebGraph {
    /// Number of connected components.
    pub fn components(&self) -> usize {
        let mut uf = UnionFind::new(self.nodes.len());
        let mut c = self.nodes.len();
        for a in &self.arcs {
            let (x, y) = (uf.find(a[0] as u32), uf.find(a[1] as u32));
            if x != y {
                uf.union_roots(x, y);
                c -= 1;
            }
        }
        c
    }

    /// The first Betti number (number of independent loops): `arcs − nodes + components`.
    pub fn betti1(&self) -> usize {
        self.arcs.len() + self.components() - self.nodes.len()
    }

    /// Number of arcs whose value interval contains `c` in its interior.
    pub fn arcs_crossing(&self, c: f64) -> usize {
        self.arcs
            .iter()
            .filter(|a| self.nodes[a[0]].value < c && c < self.nodes[a[1]].value)
            .count()
    }
}

/// The Reeb graph of `values` on the surface `triangles` (vertices `0..n_vertices`).
///
/// The surface may have boundary and non-manifold edges (the level-set graph is
/// still well defined). Errors: a value count different from `n_vertices`, a
/// vertex out of range, a degenerate triangle, NaN values.
///
/// ```
/// use reebcat::scalar::reeb_graph;
/// // The boundary of a tetrahedron with a height function: a sphere, one arc.
/// let tris = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];
/// let rg = reeb_graph(4, &tris, &[0.0, 1.0, 2.0, 3.0]).unwrap();
/// assert_eq!(rg.arcs, vec![[0, 1]]);
/// assert_eq!(rg.betti1(), 0);
/// ```
pub fn reeb_graph(n_vertices: usize, triangles: &[[u32; 3]], values: &[f64]) -> Result<ReebGraph> {
    reeb_graph_keeping(n_vertices, triangles, values, &[])
}

/// [`reeb_graph`], keeping the vertices `keep` as nodes even where they are
/// regular (one arc in, one out). The Reeb-graph oracle keeps the surface vertex
/// on each Jacobi edge: it is the singular node of its level even when the level
/// set passes it one to one (a type-2 edge's `1→1` transition, THEORY §4.5).
pub fn reeb_graph_keeping(
    n_vertices: usize,
    triangles: &[[u32; 3]],
    values: &[f64],
    keep: &[u32],
) -> Result<ReebGraph> {
    if values.len() != n_vertices {
        return Err(Error::Input(format!(
            "{} values for {n_vertices} vertices",
            values.len()
        )));
    }
    for (i, t) in triangles.iter().enumerate() {
        if t.iter().any(|&v| v as usize >= n_vertices) {
            return Err(Error::Input(format!(
                "triangle {i} {t:?}: vertex out of range (n = {n_vertices})"
            )));
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(Error::Input(format!("triangle {i} {t:?} repeats a vertex")));
        }
    }
    let order = VertexOrder::new(values)?;
    let rank = &order.rank;
    // Edges with ids, oriented low → high; triangle edges.
    let mut edge_list: Vec<[u32; 2]> = triangles
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[0], t[2]]])
        .map(|[a, b]| {
            if rank[a as usize] < rank[b as usize] {
                [a, b]
            } else {
                [b, a]
            }
        })
        .collect();
    edge_list.sort_unstable();
    edge_list.dedup();
    let edge_id = |a: u32, b: u32| {
        let k = if rank[a as usize] < rank[b as usize] {
            [a, b]
        } else {
            [b, a]
        };
        edge_list
            .binary_search(&k)
            .unwrap_or_else(|_| unreachable!("every triangle edge is listed"))
    };
    let tri_edges: Vec<[usize; 3]> = triangles
        .iter()
        .map(|t| {
            [
                edge_id(t[0], t[1]),
                edge_id(t[1], t[2]),
                edge_id(t[0], t[2]),
            ]
        })
        .collect();
    let ne = edge_list.len();
    let mut edge_tris: Vec<Vec<u32>> = vec![Vec::new(); ne];
    for (i, te) in tri_edges.iter().enumerate() {
        for &e in te {
            edge_tris[e].push(i as u32);
        }
    }
    let mut lower_edges: Vec<Vec<u32>> = vec![Vec::new(); n_vertices];
    let mut upper_edges: Vec<Vec<u32>> = vec![Vec::new(); n_vertices];
    for (e, &[a, b]) in edge_list.iter().enumerate() {
        upper_edges[a as usize].push(e as u32);
        lower_edges[b as usize].push(e as u32);
    }
    let mut label = vec![NONE; ne];
    let mut stamp = vec![NONE; ne];
    let mut arcs: Vec<[u32; 2]> = Vec::new(); // [lo vertex, hi vertex]
    let mut used = vec![false; n_vertices];
    for t in triangles {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let mut stack = Vec::new();
    for (k, &v) in order.sorted.iter().enumerate() {
        let k = k as u32;
        for &e in &lower_edges[v as usize] {
            let a = label[e as usize];
            if arcs[a as usize][1] == NONE {
                arcs[a as usize][1] = v;
            }
        }
        let crosses =
            |e: usize| rank[edge_list[e][0] as usize] <= k && k < rank[edge_list[e][1] as usize];
        for &e0 in &upper_edges[v as usize] {
            if stamp[e0 as usize] == k {
                continue;
            }
            let a = arcs.len() as u32;
            arcs.push([v, NONE]);
            stamp[e0 as usize] = k;
            stack.push(e0);
            while let Some(e) = stack.pop() {
                label[e as usize] = a;
                for &t in &edge_tris[e as usize] {
                    for &f in &tri_edges[t as usize] {
                        if stamp[f] != k && crosses(f) {
                            stamp[f] = k;
                            stack.push(f as u32);
                        }
                    }
                }
            }
        }
    }
    if let Some(a) = arcs.iter().find(|a| a[1] == NONE) {
        return Err(Error::Internal(format!(
            "Reeb arc from vertex {} never closed",
            a[0]
        )));
    }
    // Splice out regular vertices.
    let mut up_arcs: Vec<Vec<u32>> = vec![Vec::new(); n_vertices];
    let mut down_deg = vec![0u32; n_vertices];
    for (i, a) in arcs.iter().enumerate() {
        up_arcs[a[0] as usize].push(i as u32);
        down_deg[a[1] as usize] += 1;
    }
    let kind = |v: usize| match (down_deg[v], up_arcs[v].len()) {
        (0, _) => NodeKind::Min,
        (_, 0) => NodeKind::Max,
        (1, 1) => NodeKind::Regular,
        _ => NodeKind::Saddle,
    };
    let mut kept = vec![false; n_vertices];
    for &v in keep {
        if let Some(k) = kept.get_mut(v as usize) {
            *k = true;
        }
    }
    let mut node_of = vec![usize::MAX; n_vertices];
    let mut nodes = Vec::new();
    for &v in &order.sorted {
        let vi = v as usize;
        if used[vi] && (kept[vi] || kind(vi) != NodeKind::Regular) {
            node_of[vi] = nodes.len();
            nodes.push(ReebNode {
                vertex: v,
                value: values[vi],
                kind: kind(vi),
            });
        }
    }
    let mut out = Vec::new();
    for n in &nodes {
        for &a in &up_arcs[n.vertex as usize] {
            let mut top = arcs[a as usize][1] as usize;
            while node_of[top] == usize::MAX {
                top = arcs[up_arcs[top][0] as usize][1] as usize;
            }
            out.push([node_of[n.vertex as usize], node_of[top]]);
        }
    }
    Ok(ReebGraph { nodes, arcs: out })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn annulus_height_is_two_arcs_no_loop_but_circle_height_loops() {
        // A square annulus (boundary) with the height function along x: the level
        // sets split in two around the hole and merge again: one loop.
        // Outer square 0..3 (corners), inner 4..7.
        let f = [0.0, 3.0, 3.1, 0.1, 1.0, 2.0, 2.1, 1.1];
        let tris = [
            [0, 1, 4],
            [1, 5, 4],
            [1, 2, 5],
            [2, 6, 5],
            [2, 3, 6],
            [3, 7, 6],
            [3, 0, 7],
            [0, 4, 7],
        ];
        let rg = reeb_graph(8, &tris, &f).unwrap();
        assert_eq!(rg.betti1(), 1);
        assert_eq!(rg.components(), 1);
    }
}
