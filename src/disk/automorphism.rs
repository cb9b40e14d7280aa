//! Automorphism groups and isomorphisms of triangulated disks (THEORY §9.1),
//! orientation-reversing maps included, as for spheres (THEORY §4.1).
//!
//! The automorphisms of a disk are the automorphisms of its cone fixing the apex,
//! restricted to `0..n` ([`super::cone`]). They come from the minimising (apex
//! dart, sense) pairs of the rooted canonical code ([`super::canonical`]), one
//! per automorphism, by the sphere module's construction; an automorphism
//! reverses the disk's orientation exactly when it reverses the cone's.

use super::canonical::rooted_canon;
use super::Disk;
use crate::sphere::automorphism::from_orders;
use crate::sphere::Automorphism;

impl Disk {
    /// Every automorphism (`perm[v]` = image of `v`), the identity first,
    /// including orientation-reversing ones. `O(b · n + |Aut| · n)`.
    pub fn automorphisms(&self) -> Vec<Automorphism> {
        let c = rooted_canon(self);
        let n = self.n();
        from_orders(n + 1, c.canon.hits.iter().map(|(s, o)| (s.rev, &o[..])))
            .into_iter()
            .map(|mut g| {
                debug_assert_eq!(g.perm[n], n as u32, "a rooted automorphism fixes the apex");
                g.perm.truncate(n);
                g
            })
            .collect()
    }

    /// The automorphisms as plain permutations (the form `dtp::orbit` takes).
    pub fn automorphism_permutations(&self) -> Vec<Vec<u32>> {
        self.automorphisms().into_iter().map(|g| g.perm).collect()
    }

    /// The order of the automorphism group (orientation-reversing maps included).
    pub fn automorphism_group_order(&self) -> usize {
        rooted_canon(self).canon.hits.len()
    }

    /// An isomorphism from `self` onto `other` (`perm[v]` = image of `v`), if the
    /// two are of the same type; every isomorphism is this one composed with an
    /// automorphism of `self`.
    pub fn isomorphism_to(&self, other: &Disk) -> Option<Automorphism> {
        let c1 = rooted_canon(self);
        let c2 = rooted_canon(other);
        if c1.code != c2.code {
            return None;
        }
        let mut inv2 = vec![0u32; other.n()];
        for (v, &w) in c2.relabel.iter().enumerate() {
            inv2[w as usize] = v as u32;
        }
        let perm: Vec<u32> = c1.relabel.iter().map(|&w| inv2[w as usize]).collect();
        // The canonical forms are reached with a sense each; the map reverses
        // orientation when the two senses differ.
        let orientation_reversing = c1.canon.hits[0].0.rev != c2.canon.hits[0].0.rev;
        Some(Automorphism {
            perm,
            orientation_reversing,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_groups() {
        // One triangle: the dihedral group of order 6, three reflections.
        let t = Disk::from_triangles(3, &[[0, 1, 2]]).unwrap();
        let g = t.automorphisms();
        assert_eq!(g.len(), 6);
        assert!(g[0].is_identity());
        assert_eq!(g.iter().filter(|a| a.orientation_reversing).count(), 3);
        // A square cut by the diagonal 0-2: swap 1, 3 (a reflection), swap 0, 2
        // (a reflection), and both (the half turn).
        let sq = Disk::from_triangles(4, &[[0, 1, 2], [0, 2, 3]]).unwrap();
        let mut perms = sq.automorphism_permutations();
        perms.sort();
        assert_eq!(perms, vec![vec![0, 1, 2, 3], vec![0, 3, 2, 1], vec![2, 1, 0, 3], vec![2, 3, 0, 1]]);
        let moved = sq.relabel(&[3, 1, 0, 2]).unwrap().reversed();
        let iso = sq.isomorphism_to(&moved).unwrap();
        assert_eq!(sq.relabel(&iso.perm).unwrap().sorted_triangles(), moved.sorted_triangles());
        assert!(sq.isomorphism_to(&t).is_none());
    }
}
