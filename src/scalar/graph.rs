//! The 1-skeleton a sweep walks. The contour tree of a PL function depends only
//! on the vertex order and the edges of the triangulation (Carr–Snoeyink–Axen
//! 2003, §3), so a sweep needs nothing but "the neighbours of a vertex".

use crate::error::{Error, Result};
use crate::mesh::Complex;

/// A graph on vertices `0..n_vertices()`, visited one neighbourhood at a time.
pub trait Neighbours: Sync {
    /// Number of vertices.
    fn n_vertices(&self) -> usize;
    /// Calls `f` once for every neighbour of `v`, always in the same order.
    fn for_each_neighbour<F: FnMut(u32)>(&self, v: u32, f: F);
    /// An upper bound on vertex degrees when it is small and known (e.g. 14 on a
    /// Freudenthal grid): lets the sweeps precompute per-vertex neighbour masks.
    fn max_degree(&self) -> Option<usize> {
        None
    }
}

impl Neighbours for Complex {
    fn n_vertices(&self) -> usize {
        Complex::n_vertices(self)
    }
    fn for_each_neighbour<F: FnMut(u32)>(&self, v: u32, f: F) {
        self.neighbours(v).for_each(f)
    }
}

/// An undirected graph in compressed adjacency form, built from an edge list.
#[derive(Clone, Debug)]
pub struct EdgeGraph {
    off: Vec<u32>,
    adj: Vec<u32>,
}

impl EdgeGraph {
    /// Builds the graph; errors on an endpoint `>= n_vertices` or a loop. Repeated
    /// edges are harmless to the sweeps. `O(n + m)`.
    pub fn new(n_vertices: usize, edges: &[[u32; 2]]) -> Result<EdgeGraph> {
        let mut deg = vec![0u32; n_vertices + 1];
        for (i, &[a, b]) in edges.iter().enumerate() {
            if a as usize >= n_vertices || b as usize >= n_vertices {
                return Err(Error::Input(format!(
                    "edge {i} ({a}, {b}): vertex out of range (n = {n_vertices})"
                )));
            }
            if a == b {
                return Err(Error::Input(format!("edge {i} ({a}, {b}) is a loop")));
            }
            deg[a as usize + 1] += 1;
            deg[b as usize + 1] += 1;
        }
        for i in 0..n_vertices {
            deg[i + 1] += deg[i];
        }
        let off = deg;
        let mut fill = off.clone();
        let mut adj = vec![0u32; edges.len() * 2];
        for &[a, b] in edges {
            adj[fill[a as usize] as usize] = b;
            fill[a as usize] += 1;
            adj[fill[b as usize] as usize] = a;
            fill[b as usize] += 1;
        }
        Ok(EdgeGraph { off, adj })
    }

    /// The 1-skeleton of a triangle list (a surface), for the contour tree of a
    /// function on a simply connected surface.
    pub fn from_triangles(n_vertices: usize, triangles: &[[u32; 3]]) -> Result<EdgeGraph> {
        let mut edges: Vec<[u32; 2]> = triangles
            .iter()
            .flat_map(|t| [[t[0], t[1]], [t[1], t[2]], [t[0], t[2]]])
            .map(|[a, b]| [a.min(b), a.max(b)])
            .collect();
        edges.sort_unstable();
        edges.dedup();
        EdgeGraph::new(n_vertices, &edges)
    }
}

impl Neighbours for EdgeGraph {
    fn n_vertices(&self) -> usize {
        self.off.len() - 1
    }
    fn for_each_neighbour<F: FnMut(u32)>(&self, v: u32, f: F) {
        self.adj[self.off[v as usize] as usize..self.off[v as usize + 1] as usize]
            .iter()
            .copied()
            .for_each(f)
    }
}
