//! Triangulated disks: the links of boundary vertices (THEORY §9.1; thesis §11.3
//! names meshes with boundary as future work).
//!
//! The link of a vertex on the boundary of a triangulated 3-manifold is a
//! simplicial triangulated disk: no double edges, no repeated triangles; chords
//! (interior edges between two boundary vertices) and interior vertices are
//! allowed. A [`Disk`] is such a disk, labelled on `0..n` (`n >= 3`), with a
//! coherent orientation.
//!
//! # Conventions
//! * Triangles are counterclockwise; around a vertex `v`, the neighbour after `x`
//!   is `y` when `(v, x, y)` is a triangle (the sphere module's convention).
//! * The boundary cycle runs the way the triangles traverse their boundary edges:
//!   `b_i -> b_{i+1}` is an edge of a triangle, so the disk lies on its left. It
//!   starts at the smallest boundary vertex.
//! * The neighbours of an interior vertex are its counterclockwise cycle, starting
//!   at the smallest; those of a boundary vertex are the counterclockwise path from
//!   its successor on the boundary cycle to its predecessor.
//!
//! Everything about types and symmetries goes through the cone `S(D)`: the
//! sphere on `n + 1` vertices made by joining the boundary cycle to an apex `n`
//! ([`cone`]). Isomorphisms of disks are exactly the isomorphisms of their cones
//! that fix the apex, so canonical codes ([`canonical`]) and automorphism groups
//! ([`automorphism`]) are the sphere module's, rooted at the apex, and
//! [`generate`] lists every disk type once by deleting one vertex per vertex orbit
//! of every sphere type.
//!
//! Submodules: [`validate`] (construction from triangles, with the checks),
//! [`cone`] (the correspondence with rooted spheres), [`canonical`],
//! [`automorphism`], [`generate`].

pub mod automorphism;
pub mod canonical;
pub mod cone;
pub mod generate;
pub mod validate;

pub use canonical::DiskCode;
pub use generate::DiskType;

/// A labelled, coherently oriented, simplicial triangulated disk on `0..n`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Disk {
    n: usize,
    triangles: Vec<[u32; 3]>,
    /// Counterclockwise neighbours (cycle or path, see the module doc).
    nbrs: Vec<Vec<u32>>,
    /// The boundary cycle, from its smallest vertex.
    boundary: Vec<u32>,
    on_boundary: Vec<bool>,
}

impl Disk {
    /// Number of vertices.
    pub fn n(&self) -> usize {
        self.n
    }
    /// The triangles, each counterclockwise.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// The boundary cycle, oriented like the triangles (each `b_i -> b_{i+1}`,
    /// cyclically, is an edge of a triangle), starting at its smallest vertex.
    pub fn boundary(&self) -> &[u32] {
        &self.boundary
    }
    /// Number of boundary vertices (= boundary edges).
    pub fn boundary_len(&self) -> usize {
        self.boundary.len()
    }
    /// Whether `v` lies on the boundary cycle.
    pub fn is_boundary(&self, v: u32) -> bool {
        self.on_boundary[v as usize]
    }
    /// Neighbours of `v` counterclockwise: the cycle of an interior vertex (from its
    /// smallest neighbour), or for a boundary vertex the path from its successor on
    /// the boundary cycle to its predecessor.
    pub fn neighbours(&self, v: u32) -> &[u32] {
        &self.nbrs[v as usize]
    }
    /// Degree of `v` (number of neighbours).
    pub fn degree(&self, v: u32) -> usize {
        self.nbrs[v as usize].len()
    }
    /// The edges as sorted pairs, sorted.
    pub fn edges(&self) -> Vec<[u32; 2]> {
        crate::sphere::sorted_edges(&self.nbrs)
    }
    /// The boundary edges (in one triangle) as sorted pairs, sorted.
    pub fn boundary_edges(&self) -> Vec<[u32; 2]> {
        let b = &self.boundary;
        let mut e: Vec<[u32; 2]> = (0..b.len())
            .map(|i| {
                let (x, y) = (b[i], b[(i + 1) % b.len()]);
                [x.min(y), x.max(y)]
            })
            .collect();
        e.sort_unstable();
        e
    }
    /// The interior edges (in two triangles; chords included) as sorted pairs, sorted.
    pub fn interior_edges(&self) -> Vec<[u32; 2]> {
        let bd = self.boundary_edges();
        self.edges().into_iter().filter(|e| bd.binary_search(e).is_err()).collect()
    }
    /// The triangles as sorted vertex triples, sorted (orientation forgotten).
    pub fn sorted_triangles(&self) -> Vec<[u32; 3]> {
        crate::sphere::sorted_triples(&self.triangles)
    }
    /// The disk with vertex `v` renamed `perm[v]` (orientation kept). `perm` must
    /// be a permutation of `0..n`.
    pub fn relabel(&self, perm: &[u32]) -> crate::error::Result<Disk> {
        validate::check_permutation(self.n, perm)?;
        let tris: Vec<[u32; 3]> = self.triangles.iter().map(|t| t.map(|v| perm[v as usize])).collect();
        Disk::from_oriented_triangles(self.n, &tris)
    }
    /// The same disk with the opposite orientation.
    pub fn reversed(&self) -> Disk {
        let tris: Vec<[u32; 3]> = self.triangles.iter().map(|t| [t[1], t[0], t[2]]).collect();
        Disk::from_oriented_triangles(self.n, &tris).expect("reversal keeps a disk")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_and_a_fan() {
        // Two triangles sharing the edge 0-2: a square, boundary 0 1 2 3.
        let d = Disk::from_triangles(4, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        assert_eq!(d.boundary(), &[0, 1, 2, 3]);
        assert_eq!(d.interior_edges(), vec![[0, 2]]);
        assert_eq!(d.boundary_edges().len(), 4);
        // Vertex 0: from its successor 1 to its predecessor 3.
        assert_eq!(d.neighbours(0), &[1, 2, 3]);
        assert_eq!(d.neighbours(1), &[2, 0]);
        assert!((0..4).all(|v| d.is_boundary(v)));
        // Three triangles round the interior vertex 3.
        let f = Disk::from_triangles(4, &[[0, 1, 3], [1, 2, 3], [2, 0, 3]]).unwrap();
        assert_eq!(f.boundary(), &[0, 1, 2]);
        assert!(!f.is_boundary(3));
        assert_eq!(f.neighbours(3), &[0, 1, 2]);
        assert_eq!(f.reversed().boundary(), &[0, 2, 1]);
        let g = f.relabel(&[3, 2, 1, 0]).unwrap();
        assert!(!g.is_boundary(0));
        assert!(f.relabel(&[0, 0, 1, 2]).is_err());
    }
}
