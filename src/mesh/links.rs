//! Links and stars: the local pieces every neighbourhood computation starts from.

use super::{Complex, NONE};
use crate::sphere::{orient_surface, Sphere};

/// Whether `q` is an odd permutation of `p` (both hold the same four values).
pub(crate) fn odd_permutation(p: [u32; 4], q: [u32; 4]) -> bool {
    let mut idx = [0usize; 4];
    for (i, x) in q.iter().enumerate() {
        idx[i] = p.iter().position(|y| y == x).expect("same vertex set");
    }
    let mut inv = 0;
    for i in 0..4 {
        for j in i + 1..4 {
            if idx[i] > idx[j] {
                inv += 1;
            }
        }
    }
    inv % 2 == 1
}

/// Walks a link given as unordered edges: the vertices of the path (from its
/// smaller end) or cycle (from its smallest vertex), in order. Stops early if the
/// link is not a single path or cycle; callers compare the length.
pub(crate) fn walk_link(link: &[(u32, u32)]) -> Vec<u32> {
    let mut adj: Vec<(u32, u32)> = Vec::with_capacity(link.len() * 2);
    for &(x, y) in link {
        adj.push((x, y));
        adj.push((y, x));
    }
    adj.sort_unstable();
    let nbrs = |v: u32| -> Vec<u32> {
        let lo = adj.partition_point(|&(a, _)| a < v);
        adj[lo..].iter().take_while(|&&(a, _)| a == v).map(|&(_, b)| b).collect()
    };
    if adj.is_empty() {
        return Vec::new();
    }
    // Start at the smallest end if there is one, else at the smallest vertex.
    let mut start = adj[0].0;
    let mut i = 0;
    while i < adj.len() {
        let v = adj[i].0;
        let cnt = adj[i..].iter().take_while(|&&(a, _)| a == v).count();
        if cnt == 1 {
            start = v;
            break;
        }
        i += cnt;
    }
    let mut order = vec![start];
    let mut prev = NONE;
    let mut cur = start;
    loop {
        let ns = nbrs(cur);
        // Go to the smaller neighbour first so the direction is deterministic.
        let next = ns.iter().copied().filter(|&w| w != prev).min();
        match next {
            Some(w) if w != start && !order.contains(&w) => {
                order.push(w);
                prev = cur;
                cur = w;
            }
            _ => break,
        }
        if order.len() > link.len() + 1 {
            break;
        }
    }
    order
}

/// The link of an edge `ab`: its vertices `v_1 … v_d` in cyclic order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeLink {
    /// The edge `[a, b]` (sorted).
    pub edge: [u32; 2],
    /// Link vertices in order: a cycle for an interior edge, a path on the boundary.
    pub vertices: Vec<u32>,
    /// `tets[i]` is the tetrahedron `a b v_i v_{i+1}`.
    pub tets: Vec<u32>,
    /// Whether the link is a cycle (the edge is interior).
    pub closed: bool,
}

/// The link of a vertex `C` as a triangulated sphere (or disk) with local labels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexLink {
    /// The centre vertex.
    pub center: u32,
    /// Local label → mesh vertex, increasing.
    pub vertices: Vec<u32>,
    /// Link triangles on local labels, coherently oriented. In an orientable mesh,
    /// `(C, x, y, z)` has the orientation of the mesh for each triangle `(x, y, z)`.
    pub triangles: Vec<[u32; 3]>,
    /// `tets[i]` is the tetrahedron `C * triangles[i]`.
    pub tets: Vec<u32>,
    /// Whether the link is a closed sphere (the vertex is interior).
    pub closed: bool,
}

impl VertexLink {
    /// The link as a [`Sphere`] (only for interior vertices).
    pub fn to_sphere(&self) -> Option<Sphere> {
        if !self.closed {
            return None;
        }
        Sphere::from_oriented_triangles(self.vertices.len(), &self.triangles).ok()
    }
}

impl Complex {
    /// The link of edge `e` as a cyclic order of vertices.
    ///
    /// In an orientable mesh the direction is such that every `a b v_i v_{i+1}` has
    /// the mesh's orientation (with `[a, b]` sorted); otherwise it is deterministic.
    /// Complexity: O(d log d) for edge degree d.
    pub fn edge_link(&self, e: usize) -> EdgeLink {
        let [a, b] = self.edges[e];
        let link = self.raw_edge_link(e);
        let mut vertices = walk_link(&link);
        let closed = link.len() == vertices.len();
        let find_tet = |x: u32, y: u32| -> u32 {
            *self
                .edge_tets(e)
                .iter()
                .find(|&&t| {
                    let tet = self.tets[t as usize];
                    tet.contains(&x) && tet.contains(&y)
                })
                .expect("consecutive link vertices span a tetrahedron")
        };
        if self.orientable && vertices.len() >= 2 {
            let (x, y) = (vertices[0], vertices[1]);
            let t = find_tet(x, y);
            if odd_permutation(self.tets[t as usize], [a, b, x, y]) {
                if closed {
                    vertices[1..].reverse();
                } else {
                    vertices.reverse();
                }
            }
        }
        let d = vertices.len();
        let n_tets = if closed { d } else { d.saturating_sub(1) };
        let tets = (0..n_tets).map(|i| find_tet(vertices[i], vertices[(i + 1) % d])).collect();
        EdgeLink { edge: [a, b], vertices, tets, closed }
    }

    /// The link of vertex `v` with a coherent orientation.
    ///
    /// Complexity: O(s log s) for a star of s tetrahedra.
    pub fn vertex_link(&self, v: u32) -> VertexLink {
        let star = self.vertex_tets(v);
        let vertices: Vec<u32> = self.neighbours(v).collect();
        let local = |x: u32| vertices.binary_search(&x).expect("neighbour") as u32;
        let mut triangles: Vec<[u32; 3]> = star
            .iter()
            .map(|&t| {
                let p = self.tets[t as usize];
                let mut o = p.iter().copied().filter(|&x| x != v);
                let (x, y, z) = (o.next().unwrap_or(0), o.next().unwrap_or(0), o.next().unwrap_or(0));
                if odd_permutation(p, [v, x, y, z]) {
                    [local(y), local(x), local(z)]
                } else {
                    [local(x), local(y), local(z)]
                }
            })
            .collect();
        if !self.orientable {
            orient_surface(&mut triangles);
        }
        let closed = !self.is_boundary_vertex(v);
        VertexLink { center: v, vertices, triangles, tets: star.to_vec(), closed }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edge_links_of_the_four_simplex_are_triangles() {
        let cx = Complex::new(5, crate::generate::boundary_4simplex().tets).unwrap();
        for e in 0..cx.n_edges() {
            let l = cx.edge_link(e);
            assert!(l.closed);
            assert_eq!(l.vertices.len(), 3);
            let [a, b] = l.edge;
            for (i, &t) in l.tets.iter().enumerate() {
                let q = [a, b, l.vertices[i], l.vertices[(i + 1) % 3]];
                assert!(!odd_permutation(cx.tets()[t as usize], q));
            }
        }
        for v in 0..5 {
            let s = cx.vertex_link(v).to_sphere().expect("sphere");
            assert_eq!(s.n(), 4);
        }
    }
}
