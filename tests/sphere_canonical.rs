//! Canonical codes and automorphism groups against brute force over all vertex
//! permutations, and invariance under relabelling and reversal.

use std::collections::BTreeSet;

use proptest::prelude::*;
use reebcat::sphere::automorphism::generated_group;
use reebcat::sphere::generate::all_spheres;
use reebcat::sphere::{Sphere, SphereCode};

/// All permutations of 0..n (Heap's algorithm).
fn permutations(n: usize) -> Vec<Vec<u32>> {
    let mut p: Vec<u32> = (0..n as u32).collect();
    let mut c = vec![0usize; n];
    let mut out = vec![p.clone()];
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                p.swap(0, i);
            } else {
                p.swap(c[i], i);
            }
            out.push(p.clone());
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out
}

fn sorted_image(s: &Sphere, perm: &[u32]) -> Vec<[u32; 3]> {
    let mut t: Vec<[u32; 3]> = s
        .triangles()
        .iter()
        .map(|t| {
            let mut u = t.map(|v| perm[v as usize]);
            u.sort_unstable();
            u
        })
        .collect();
    t.sort_unstable();
    t
}

/// Oriented triangles normalised to start at their smallest vertex.
fn oriented(tris: impl Iterator<Item = [u32; 3]>) -> BTreeSet<[u32; 3]> {
    tris.map(|t| {
        let m = (0..3).min_by_key(|&k| t[k]).unwrap();
        [t[m], t[(m + 1) % 3], t[(m + 2) % 3]]
    })
    .collect()
}

#[test]
fn automorphism_groups_match_brute_force() {
    for n in 4..=7 {
        let perms = permutations(n);
        for s in all_spheres(n) {
            let target = s.sorted_triangles();
            let brute: BTreeSet<Vec<u32>> = perms
                .iter()
                .filter(|p| sorted_image(&s, p) == target)
                .cloned()
                .collect();
            let auts = s.automorphisms();
            assert_eq!(auts.len(), brute.len(), "{}", s.canonical_code());
            assert_eq!(s.automorphism_group_order(), brute.len());
            let ours: BTreeSet<Vec<u32>> = auts.iter().map(|g| g.perm.clone()).collect();
            assert_eq!(ours, brute);
            let own = oriented(s.triangles().iter().copied());
            for g in &auts {
                let img = oriented(s.triangles().iter().map(|t| t.map(|v| g.perm[v as usize])));
                assert_eq!(img == own, !g.orientation_reversing, "orientation flag of {:?}", g.perm);
            }
            assert_eq!(generated_group(n, &s.automorphism_generators()).len(), brute.len());
        }
    }
}

#[test]
fn codes_separate_exactly_the_isomorphism_classes() {
    // n = 7: five types; brute-force isomorphism between every pair of relabelled copies.
    let types = all_spheres(7);
    let perms = permutations(7);
    let copies: Vec<(usize, Sphere)> = types
        .iter()
        .enumerate()
        .flat_map(|(k, s)| [(k, s.clone()), (k, s.relabel(&[3, 5, 0, 6, 1, 2, 4]).reversed())])
        .collect();
    for (k1, a) in &copies {
        for (k2, b) in &copies {
            let target = b.sorted_triangles();
            let iso = perms.iter().any(|p| sorted_image(a, p) == target);
            assert_eq!(iso, k1 == k2);
            assert_eq!(a.canonical_code() == b.canonical_code(), iso);
        }
    }
}

fn arb_sphere() -> impl Strategy<Value = Sphere> {
    (6usize..=9)
        .prop_flat_map(|n| {
            let count = all_spheres(n).len();
            (
                Just(n),
                0..count,
                Just((0..n as u32).collect::<Vec<u32>>()).prop_shuffle(),
                any::<bool>(),
            )
        })
        .prop_map(|(n, k, perm, rev)| {
            let s = all_spheres(n)[k].relabel(&perm);
            if rev {
                s.reversed()
            } else {
                s
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn code_invariant_under_relabelling_and_reversal(
        s in arb_sphere(),
        perm in Just((0..9u32).collect::<Vec<u32>>()).prop_shuffle(),
        rev in any::<bool>(),
    ) {
        let n = s.n();
        // Restrict the 9-permutation to 0..n by order of appearance.
        let p: Vec<u32> = {
            let kept: Vec<u32> = perm.iter().copied().filter(|&v| (v as usize) < n).collect();
            let mut inv = vec![0u32; n];
            for (i, &v) in kept.iter().enumerate() { inv[i] = v; }
            inv
        };
        let t = if rev { s.relabel(&p).reversed() } else { s.relabel(&p) };
        prop_assert_eq!(s.canonical_code(), t.canonical_code());
        prop_assert_eq!(s.canonical_form().0, t.canonical_form().0);
        let (c, relabel) = t.canonical_form();
        prop_assert_eq!(t.relabel(&relabel).sorted_triangles(), c.sorted_triangles());
        let text = t.canonical_code().to_string();
        prop_assert_eq!(text.parse::<SphereCode>().unwrap(), t.canonical_code());
        prop_assert_eq!(Sphere::from_code(&text).unwrap(), c);
        prop_assert_eq!(s.automorphism_group_order(), t.automorphism_group_order());
    }
}

/// The bipyramid over an `m`-gon: apexes `m`, `m + 1`.
fn bipyramid(m: u32) -> Sphere {
    let mut t = Vec::new();
    for i in 0..m {
        t.push([i, (i + 1) % m, m]);
        t.push([i, (i + 1) % m, m + 1]);
    }
    Sphere::from_triangles(m as usize + 2, &t).unwrap()
}

#[test]
fn large_spheres_use_numeric_codes() {
    // Aut of the bipyramid over an m-gon (m >= 5) is D_m x Z_2, of order 4m (m = 4
    // is the octahedron, order 48).
    assert_eq!(bipyramid(4).automorphism_group_order(), 48);
    for m in [5u32, 60, 300] {
        let s = bipyramid(m);
        assert_eq!(s.automorphism_group_order(), 4 * m as usize);
        let n = m as usize + 2;
        let perm: Vec<u32> = (0..n as u32).map(|v| (v * 7 + 3) % n as u32).collect();
        let gcd_ok = (0..n as u32).map(|v| perm[v as usize]).collect::<BTreeSet<_>>().len() == n;
        let t = if gcd_ok {
            s.relabel(&perm).reversed()
        } else {
            s.reversed()
        };
        let code = s.canonical_code();
        assert_eq!(code, t.canonical_code());
        let text = code.to_string();
        assert_eq!(text.contains('.'), n > 52);
        assert_eq!(text.parse::<SphereCode>().unwrap(), code);
        assert_eq!(
            code.to_bytes().len(),
            if n < 255 { 7 * n - 12 } else { 1 + 4 * (7 * n - 12) }
        );
        assert_eq!(reebcat::sphere::planar_code::write_all([&s]).is_ok(), n <= 255);
    }
    // The hexagonal bipyramid is one of the 14 types on 8 vertices.
    let c = bipyramid(6).canonical_code();
    assert_eq!(all_spheres(8).iter().filter(|s| s.canonical_code() == c).count(), 1);
}
