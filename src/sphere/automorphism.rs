//! Automorphism groups of triangulated spheres (THEORY §4.1: each type comes with
//! its group; orientation-reversing symmetries included).
//!
//! The group acts freely on (dart, sense) pairs, and the pairs whose BFS code is
//! the canonical one form a single orbit (see [`super::canonical`]); mapping the
//! first such pair's BFS numbering onto each other's gives every automorphism
//! exactly once. Complexity: one canonical-code computation, `O(c · n)`, plus
//! `O(|Aut| · n)` to write the permutations.

use super::canonical::{canonical_data, SphereRot};
use super::Sphere;

/// A symmetry of a sphere: vertex `v` goes to `perm[v]`; triangles go to
/// triangles. `orientation_reversing` says whether it flips the orientation.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Automorphism {
    pub perm: Vec<u32>,
    pub orientation_reversing: bool,
}

impl Automorphism {
    /// The identity on `n` vertices.
    pub fn identity(n: usize) -> Automorphism {
        Automorphism {
            perm: (0..n as u32).collect(),
            orientation_reversing: false,
        }
    }
    /// `self ∘ other` (apply `other` first).
    pub fn compose(&self, other: &Automorphism) -> Automorphism {
        Automorphism {
            perm: other.perm.iter().map(|&v| self.perm[v as usize]).collect(),
            orientation_reversing: self.orientation_reversing != other.orientation_reversing,
        }
    }
    /// Whether this is the identity.
    pub fn is_identity(&self) -> bool {
        !self.orientation_reversing && self.perm.iter().enumerate().all(|(v, &w)| v as u32 == w)
    }
}

/// Builds automorphisms from the orders (BFS numberings) of a canonical orbit:
/// the first order mapped onto each.
pub(crate) fn from_orders<'a>(n: usize, hits: impl Iterator<Item = (bool, &'a [u32])>) -> Vec<Automorphism> {
    let mut out = Vec::new();
    let mut base: Option<(bool, &[u32])> = None;
    for (rev, order) in hits {
        let (rev0, order0) = *base.get_or_insert((rev, order));
        let mut perm = vec![0u32; n];
        for (k, &v) in order0.iter().enumerate() {
            perm[v as usize] = order[k];
        }
        out.push(Automorphism {
            perm,
            orientation_reversing: rev != rev0,
        });
    }
    out
}

/// The closure of `gens` under composition (the group they generate).
/// `O(|G| · |gens| · n)` with hashing.
pub fn generated_group(n: usize, gens: &[Automorphism]) -> Vec<Automorphism> {
    let mut seen = std::collections::HashSet::new();
    let id = Automorphism::identity(n);
    seen.insert(id.clone());
    let mut group = vec![id];
    let mut k = 0;
    while k < group.len() {
        for g in gens {
            let h = g.compose(&group[k]);
            if seen.insert(h.clone()) {
                group.push(h);
            }
        }
        k += 1;
    }
    group
}

impl Sphere {
    /// Every automorphism, the identity first, including orientation-reversing
    /// ones.
    pub fn automorphisms(&self) -> Vec<Automorphism> {
        let d = canonical_data(&SphereRot::new(self));
        from_orders(self.n(), d.canon.hits.iter().map(|(s, o)| (s.rev, &o[..])))
    }

    /// The order of the automorphism group (orientation-reversing maps included).
    pub fn automorphism_group_order(&self) -> usize {
        canonical_data(&SphereRot::new(self)).canon.hits.len()
    }


    /// An isomorphism from `self` onto `other` (`perm[v]` = image of `v`), if the
    /// two are of the same type; every isomorphism is this one composed with an
    /// automorphism of `self`. Two canonical-form computations, `O(c · n)`.
    pub fn isomorphism_to(&self, other: &Sphere) -> Option<Automorphism> {
        let (c1, p1) = self.canonical_form();
        let (c2, p2) = other.canonical_form();
        if c1 != c2 {
            return None;
        }
        let mut inv2 = vec![0u32; p2.len()];
        for (v, &w) in p2.iter().enumerate() {
            inv2[w as usize] = v as u32;
        }
        let perm: Vec<u32> = p1.iter().map(|&w| inv2[w as usize]).collect();
        // Orientation: does perm carry self's oriented triangles onto other's?
        let norm = |t: [u32; 3]| {
            let m = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
            [t[m], t[(m + 1) % 3], t[(m + 2) % 3]]
        };
        let theirs: std::collections::HashSet<[u32; 3]> = other.triangles().iter().map(|&t| norm(t)).collect();
        let t0 = self.triangles()[0].map(|v| perm[v as usize]);
        Some(Automorphism {
            perm,
            orientation_reversing: !theirs.contains(&norm(t0)),
        })
    }

    /// A small generating set of the automorphism group (empty for the trivial
    /// group), chosen greedily: an automorphism joins when it is not yet generated.
    pub fn automorphism_generators(&self) -> Vec<Automorphism> {
        let all = self.automorphisms();
        let mut gens: Vec<Automorphism> = Vec::new();
        let mut group = std::collections::HashSet::new();
        group.insert(Automorphism::identity(self.n()));
        for g in all {
            if !group.contains(&g) {
                gens.push(g);
                group = generated_group(self.n(), &gens).into_iter().collect();
            }
        }
        gens
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tetrahedron_and_octahedron_groups() {
        let k4 = Sphere::from_triangles(4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]).unwrap();
        let auts = k4.automorphisms();
        assert_eq!(auts.len(), 24);
        assert!(auts[0].is_identity());
        assert_eq!(auts.iter().filter(|g| g.orientation_reversing).count(), 12);
        let gens = k4.automorphism_generators();
        assert_eq!(generated_group(4, &gens).len(), 24);
        let oct = Sphere::from_triangles(
            6,
            &[
                [0, 1, 2],
                [0, 2, 3],
                [0, 3, 4],
                [0, 4, 1],
                [5, 1, 2],
                [5, 2, 3],
                [5, 3, 4],
                [5, 4, 1],
            ],
        )
        .unwrap();
        assert_eq!(oct.automorphism_group_order(), 48);
        for g in oct.automorphisms() {
            let img = oct.relabel(&g.perm);
            assert_eq!(img.sorted_triangles(), oct.sorted_triangles());
            // Orientation: the image has the same oriented triangles iff g preserves it.
            let same = img.triangles().iter().all(|t| {
                oct.triangles()
                    .iter()
                    .any(|u| (0..3).any(|r| (0..3).all(|k| u[(k + r) % 3] == t[k])))
            });
            assert_eq!(same, !g.orientation_reversing);
        }
        let moved = oct.relabel(&[5, 3, 1, 0, 2, 4]).reversed();
        let iso = oct.isomorphism_to(&moved).unwrap();
        assert_eq!(oct.relabel(&iso.perm).sorted_triangles(), moved.sorted_triangles());
        assert!(k4.isomorphism_to(&oct).is_none());
    }
}
