//! Triangulated 2-spheres: the vertex links of THEORY §4.1.
//!
//! A [`Sphere`] is a labelled triangulation of `S^2` on vertices `0..n` with a
//! coherent orientation. Its rotation system (the counterclockwise cyclic order of
//! neighbours around each vertex) determines it.
//!
//! Submodules: [`canonical`] (canonical codes and forms, the `n:lists` text form),
//! [`automorphism`] (automorphism groups), [`generate`] (every type on `n`
//! vertices exactly once), [`planar_code`] (plantri's binary format).

pub mod text;

use std::collections::HashMap;

pub use text::parse_triangles;

use crate::error::{Error, Result};

pub mod automorphism;
pub mod canonical;
pub mod generate;
pub mod planar_code;

pub use automorphism::Automorphism;
pub use canonical::SphereCode;

/// A labelled, coherently oriented triangulated 2-sphere.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Sphere {
    n: usize,
    triangles: Vec<[u32; 3]>,
    rotation: Vec<Vec<u32>>,
}

/// Orients a triangulated surface coherently in place, keeping the orientation of
/// the first triangle of each connected component. Returns false when the surface
/// is not orientable (or not a surface).
pub fn orient_surface(tris: &mut [[u32; 3]]) -> bool {
    // Map each undirected edge to the triangles containing it.
    let mut by_edge: HashMap<(u32, u32), Vec<usize>> = HashMap::with_capacity(tris.len() * 2);
    for (i, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            by_edge.entry((a.min(b), a.max(b))).or_default().push(i);
        }
    }
    let mut state = vec![0i8; tris.len()];
    let mut ok = true;
    for start in 0..tris.len() {
        if state[start] != 0 {
            continue;
        }
        state[start] = 1;
        let mut stack = vec![start];
        while let Some(i) = stack.pop() {
            let t = tris[i];
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                for &j in &by_edge[&(a.min(b), a.max(b))] {
                    if j == i {
                        continue;
                    }
                    // Coherent: the neighbour traverses the shared edge as b -> a.
                    let u = tris[j];
                    let has_ba = (0..3).any(|m| u[m] == b && u[(m + 1) % 3] == a);
                    if state[j] == 0 {
                        if !has_ba {
                            tris[j].swap(0, 1);
                        }
                        state[j] = 1;
                        stack.push(j);
                    } else if !has_ba {
                        ok = false;
                    }
                }
            }
        }
    }
    ok
}

/// The edges `[v, w]`, `v < w`, of neighbour lists (`nbrs[v]` = neighbours of
/// `v`), sorted. Shared with [`crate::disk`].
pub(crate) fn sorted_edges(nbrs: &[Vec<u32>]) -> Vec<[u32; 2]> {
    let mut e: Vec<[u32; 2]> = (0..nbrs.len() as u32)
        .flat_map(|v| nbrs[v as usize].iter().filter(move |&&w| v < w).map(move |&w| [v, w]))
        .collect();
    e.sort_unstable();
    e
}

/// Triangles as sorted vertex triples, sorted (orientation forgotten). Shared with
/// [`crate::disk`].
pub(crate) fn sorted_triples(triangles: &[[u32; 3]]) -> Vec<[u32; 3]> {
    let mut t: Vec<[u32; 3]> = triangles
        .iter()
        .map(|t| {
            let mut s = *t;
            s.sort_unstable();
            s
        })
        .collect();
    t.sort_unstable();
    t
}

impl Sphere {
    /// Builds a sphere from unoriented triangles on `0..n`, orienting them coherently
    /// (keeping the orientation of the first triangle).
    pub fn from_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<Sphere> {
        let mut t = triangles.to_vec();
        if !orient_surface(&mut t) {
            return Err(Error::Input("the triangles do not form an orientable surface".into()));
        }
        Sphere::from_oriented_triangles(n, &t)
    }

    /// Builds a sphere from coherently oriented triangles on `0..n`.
    ///
    /// Checks: vertex ids in range, every directed edge used once and its reverse
    /// once, every vertex link a single cycle, and Euler characteristic 2 on a
    /// connected surface.
    pub fn from_oriented_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<Sphere> {
        let bad = |m: String| Error::Input(format!("not a triangulated sphere: {m}"));
        if n < 4 {
            return Err(bad(format!("{n} vertices (a sphere needs at least 4)")));
        }
        if triangles.len() != 2 * n - 4 {
            return Err(bad(format!("{} triangles on {n} vertices (need {})", triangles.len(), 2 * n - 4)));
        }
        let mut next: Vec<HashMap<u32, u32>> = vec![HashMap::new(); n];
        for t in triangles {
            for &v in t {
                if v as usize >= n {
                    return Err(bad(format!("vertex {v} out of range 0..{n}")));
                }
            }
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(bad(format!("degenerate triangle {t:?}")));
            }
            for k in 0..3 {
                let (v, x, y) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
                if next[v as usize].insert(x, y).is_some() {
                    return Err(bad(format!("directed edge {v}->{x} used twice (orientation or repeat)")));
                }
            }
        }
        let mut rotation = Vec::with_capacity(n);
        for v in 0..n {
            let nx = &next[v];
            let Some(&first) = nx.keys().min() else {
                return Err(bad(format!("vertex {v} is in no triangle")));
            };
            let mut cyc = vec![first];
            let mut cur = first;
            loop {
                let Some(&w) = nx.get(&cur) else {
                    return Err(bad(format!("the link of vertex {v} is not closed")));
                };
                if w == first {
                    break;
                }
                if cyc.len() > nx.len() {
                    return Err(bad(format!("the link of vertex {v} is not a cycle")));
                }
                cyc.push(w);
                cur = w;
            }
            if cyc.len() != nx.len() {
                return Err(bad(format!("the link of vertex {v} is more than one cycle")));
            }
            rotation.push(cyc);
        }
        // Every directed edge's reverse must be present (closed, coherently oriented).
        for v in 0..n {
            for &x in &rotation[v] {
                if !next[x as usize].contains_key(&(v as u32)) {
                    return Err(bad(format!("edge {v}-{x} is in only one triangle, or orientations disagree")));
                }
            }
        }
        // Connected (then V − E + F = 2 follows from the triangle count).
        let mut seen = vec![false; n];
        let mut stack = vec![0usize];
        seen[0] = true;
        while let Some(v) = stack.pop() {
            for &w in &rotation[v] {
                if !seen[w as usize] {
                    seen[w as usize] = true;
                    stack.push(w as usize);
                }
            }
        }
        if seen.iter().any(|s| !s) {
            return Err(bad("not connected".into()));
        }
        let edges: usize = rotation.iter().map(|r| r.len()).sum::<usize>() / 2;
        if n as i64 - edges as i64 + triangles.len() as i64 != 2 {
            return Err(bad("Euler characteristic is not 2".into()));
        }
        Ok(Sphere { n, triangles: triangles.to_vec(), rotation })
    }

    /// Number of vertices.
    pub fn n(&self) -> usize {
        self.n
    }
    /// The triangles, each counterclockwise.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// Neighbours of `v` in counterclockwise cyclic order.
    pub fn neighbours(&self, v: u32) -> &[u32] {
        &self.rotation[v as usize]
    }
    /// Degree of `v`.
    pub fn degree(&self, v: u32) -> usize {
        self.rotation[v as usize].len()
    }
    /// The edges as sorted pairs, sorted.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        sorted_edges(&self.rotation)
    }
    /// The triangles as sorted vertex triples, sorted (orientation forgotten).
    pub fn sorted_triangles(&self) -> Vec<[u32; 3]> {
        sorted_triples(&self.triangles)
    }
    /// The sphere with vertex `v` renamed `perm[v]` (orientation kept).
    pub fn relabel(&self, perm: &[u32]) -> Sphere {
        let tris: Vec<[u32; 3]> = self.triangles.iter().map(|t| t.map(|v| perm[v as usize])).collect();
        Sphere::from_oriented_triangles(self.n, &tris).expect("relabelling keeps a sphere")
    }
    /// The same sphere with the opposite orientation.
    pub fn reversed(&self) -> Sphere {
        let tris: Vec<[u32; 3]> = self.triangles.iter().map(|t| [t[1], t[0], t[2]]).collect();
        Sphere::from_oriented_triangles(self.n, &tris).expect("reversal keeps a sphere")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tetrahedron_boundary() {
        let s = Sphere::from_triangles(4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]).unwrap();
        assert_eq!(s.edges().len(), 6);
        for v in 0..4 {
            assert_eq!(s.degree(v), 3);
        }
        assert!(Sphere::from_triangles(4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3]]).is_err());
    }
}
