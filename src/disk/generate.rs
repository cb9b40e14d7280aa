//! Every combinatorial type of simplicial triangulated disk on `n` vertices,
//! exactly once, with its automorphism group (THEORY §9.1: the links of boundary
//! vertices; thesis §11.3).
//!
//! By [`super::cone`], disk types on `n` vertices are the pairs (sphere type on
//! `n + 1` vertices, vertex orbit of its automorphism group): deleting the open
//! star of a vertex gives a disk, every disk is its cone minus the apex, and two
//! deletions give isomorphic disks exactly when an automorphism of the sphere maps
//! one deleted vertex to the other. So the generator runs over
//! [`all_spheres`](crate::sphere::generate::all_spheres)`(n + 1)` (each type once)
//! and deletes the smallest vertex of each orbit. The disk's boundary length is the
//! deleted vertex's degree, so the counts per boundary length need no disks at all.
//!
//! Complexity: one automorphism group per sphere type and one rooted canonical
//! form per disk type, `O(n²)` each; spheres are processed in parallel.

use rayon::prelude::*;

use super::{Disk, DiskCode};
use crate::error::{Error, Result};
use crate::sphere::generate::{self as spheres, Part};
use crate::sphere::{Automorphism, Sphere};

/// Largest disk vertex count (the sphere generator's limit minus the apex).
pub const MAX_VERTICES: usize = spheres::MAX_VERTICES - 1;

/// One disk type: the disk in canonical labelling ([`Disk::canonical_form`]) and
/// its automorphism group, the identity first, orientation-reversing maps included.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DiskType {
    pub disk: Disk,
    pub automorphisms: Vec<Automorphism>,
}

impl DiskType {
    /// The canonical code of the type.
    pub fn code(&self) -> DiskCode {
        self.disk.canonical_code()
    }
    /// The automorphisms as plain permutations (the form `dtp::orbit` takes).
    pub fn group(&self) -> Vec<Vec<u32>> {
        self.automorphisms.iter().map(|g| g.perm.clone()).collect()
    }
}

fn check_n(n: usize) -> Result<()> {
    if !(3..=MAX_VERTICES).contains(&n) {
        return Err(Error::Input(format!(
            "disks on {n} vertices: need 3 <= n <= {MAX_VERTICES} (a disk has at least 3 vertices)"
        )));
    }
    Ok(())
}

/// The orbits of `0..n` under a group of permutations, each sorted, ordered by
/// their smallest vertex. `O(n · |G|)`.
pub fn vertex_orbits(n: usize, group: &[Automorphism]) -> Vec<Vec<u32>> {
    let mut seen = vec![false; n];
    let mut orbits = Vec::new();
    for v in 0..n {
        if seen[v] {
            continue;
        }
        let mut orbit: Vec<u32> = group.iter().map(|g| g.perm[v]).collect();
        orbit.push(v as u32);
        orbit.sort_unstable();
        orbit.dedup();
        for &w in &orbit {
            seen[w as usize] = true;
        }
        orbits.push(orbit);
    }
    orbits
}

/// The disk types of one sphere: one per vertex orbit (deleting its smallest
/// vertex), in orbit order; with `boundary = Some(b)`, only the orbits of degree
/// `b` (the disks with `b` boundary vertices).
pub fn disks_of_sphere(s: &Sphere, boundary: Option<usize>) -> Vec<DiskType> {
    vertex_orbits(s.n(), &s.automorphisms())
        .into_iter()
        .filter(|o| boundary.is_none_or(|b| s.degree(o[0]) == b))
        .map(|o| {
            let d = Disk::sphere_minus_vertex(s, o[0]).expect("a sphere minus a vertex is a disk");
            let disk = d.canonical_form().0;
            let automorphisms = disk.automorphisms();
            DiskType { disk, automorphisms }
        })
        .collect()
}

/// Every disk type on `n` vertices (with `boundary = Some(b)`: those with `b`
/// boundary vertices), lazily, one sphere type at a time, in the order of
/// [`all_disks`].
pub fn iter_disks(n: usize, boundary: Option<usize>) -> Result<impl Iterator<Item = DiskType>> {
    check_n(n)?;
    Ok(spheres::iter_spheres(n + 1, Part::WHOLE)?.flat_map(move |s| disks_of_sphere(&s, boundary)))
}

/// Every disk type on `n` vertices, exactly once, each in canonical labelling
/// with its automorphism group, in deterministic order (sphere types in the
/// sphere generator's order, then vertex orbits). `3 <= n <= MAX_VERTICES`.
pub fn all_disks(n: usize) -> Result<Vec<DiskType>> {
    check_n(n)?;
    let sph = spheres::spheres_in_part(n + 1, Part::WHOLE)?;
    Ok(sph.par_iter().flat_map_iter(|s| disks_of_sphere(s, None)).collect())
}

/// The number of disk types on `n` vertices per boundary length: entry `b` counts
/// the types with `b` boundary vertices (entries `0..3` are 0). Counts vertex
/// orbits of sphere types by degree, without building disks.
pub fn count_by_boundary(n: usize) -> Result<Vec<u64>> {
    check_n(n)?;
    let zero = || vec![0u64; n + 1];
    Ok(spheres::iter_spheres(n + 1, Part::WHOLE)?
        .par_bridge()
        .fold(zero, |mut acc, s| {
            for o in vertex_orbits(s.n(), &s.automorphisms()) {
                acc[s.degree(o[0])] += 1;
            }
            acc
        })
        .reduce(zero, |a, b| a.iter().zip(&b).map(|(x, y)| x + y).collect()))
}

/// The number of disk types on `n` vertices.
pub fn count_disks(n: usize) -> Result<u64> {
    Ok(count_by_boundary(n)?.iter().sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_and_four_vertices() {
        let d3 = all_disks(3).unwrap();
        assert_eq!(d3.len(), 1);
        assert_eq!(d3[0].automorphisms.len(), 6);
        // Two triangles on an edge (b = 4), three round a vertex (b = 3).
        assert_eq!(count_by_boundary(4).unwrap(), vec![0, 0, 0, 1, 1]);
        let d4 = all_disks(4).unwrap();
        let mut b: Vec<usize> = d4.iter().map(|t| t.disk.boundary_len()).collect();
        b.sort_unstable();
        assert_eq!(b, vec![3, 4]);
        assert_eq!(iter_disks(4, Some(3)).unwrap().count(), 1);
        assert!(all_disks(2).is_err());
        assert!(count_disks(MAX_VERTICES + 1).is_err());
    }
}
