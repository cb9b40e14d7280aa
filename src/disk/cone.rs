//! Disks as rooted spheres (THEORY §9.1).
//!
//! The cone `S(D)` of a disk `D` on `0..n` joins its boundary cycle to a new apex
//! `n`: a simplicial sphere on `n + 1` vertices (the link of the apex is the
//! boundary cycle, every other link is closed up by the apex). Conversely,
//! deleting the open star of a vertex `v` of a simplicial sphere leaves a
//! simplicial disk whose boundary is the link of `v`, and its cone is the sphere
//! again with `v` as apex. An isomorphism of disks maps boundary edges (those in
//! one triangle) to boundary edges, so it extends to the cones by apex ↦ apex;
//! an isomorphism of cones fixing the apexes maps the apex's open star onto the
//! other's, so it restricts to the disks. Hence disk types are the types of
//! (sphere, vertex) pairs, i.e. vertex orbits of sphere types.

use super::Disk;
use crate::error::{Error, Result};
use crate::sphere::Sphere;

impl Disk {
    /// The cone `S(D)`: the sphere on `0..=n` with apex `n`, oriented like the
    /// disk (the cone over the boundary edge `x -> y` is the triangle `(y, x, n)`).
    pub fn cone(&self) -> Sphere {
        let n = self.n as u32;
        let b = &self.boundary;
        let mut tris = self.triangles.clone();
        tris.extend((0..b.len()).map(|i| [b[(i + 1) % b.len()], b[i], n]));
        Sphere::from_oriented_triangles(self.n + 1, &tris).expect("the cone over a disk's boundary is a sphere")
    }

    /// The disk left when the open star of `v` is deleted from `s`, its vertices
    /// renumbered `0..n-1` in order (`w > v` becomes `w - 1`), orientation kept. Its
    /// boundary is the link of `v`.
    pub fn sphere_minus_vertex(s: &Sphere, v: u32) -> Result<Disk> {
        if v as usize >= s.n() {
            return Err(Error::Input(format!("vertex {v} is not in a sphere on {} vertices", s.n())));
        }
        let down = |w: u32| if w > v { w - 1 } else { w };
        let tris: Vec<[u32; 3]> = s.triangles().iter().filter(|t| !t.contains(&v)).map(|t| t.map(down)).collect();
        Disk::from_oriented_triangles(s.n() - 1, &tris)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cone_and_deletion_are_inverse() {
        let d = Disk::from_triangles(4, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        let s = d.cone();
        assert_eq!(s.n(), 5);
        assert_eq!(s.degree(4), 4);
        let back = Disk::sphere_minus_vertex(&s, 4).unwrap();
        assert_eq!(back.sorted_triangles(), d.sorted_triangles());
        assert_eq!(back.boundary(), d.boundary());
        assert!(Disk::sphere_minus_vertex(&s, 5).is_err());
        // The tetrahedron minus a vertex is one triangle.
        let t = Disk::sphere_minus_vertex(&Disk::from_triangles(3, &[[0, 1, 2]]).unwrap().cone(), 1).unwrap();
        assert_eq!(t.triangles().len(), 1);
    }
}
