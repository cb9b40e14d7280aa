//! Shared helpers for the DTP integration tests: a small deterministic RNG, random
//! sphere triangulations by edge flips, brute-force automorphism groups, fixtures.
#![allow(dead_code)]

use reebcat::dtp::Dtp;
use reebcat::sphere::{parse_triangles, Sphere};
use std::collections::BTreeSet;

/// xorshift64*: deterministic, seedable, no dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    pub fn below(&mut self, k: usize) -> usize {
        (self.next() % k as u64) as usize
    }
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// A random triangulated sphere on `n >= 4` vertices: the bipyramid over an
/// `(n-2)`-gon, then `flips` random edge flips that keep it simplicial (no double
/// edges, degrees >= 3), then a random relabelling.
pub fn random_sphere(n: usize, flips: usize, rng: &mut Rng) -> Sphere {
    let m = (n - 2) as u32;
    let mut tris: BTreeSet<[u32; 3]> = BTreeSet::new();
    if n == 4 {
        // The bipyramid over a 2-gon would double its edges: use the tetrahedron.
        tris.extend([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]);
    }
    for i in 0..if n == 4 { 0 } else { m } {
        let (a, b) = (2 + i, 2 + (i + 1) % m);
        tris.insert(sorted([0, a, b]));
        tris.insert(sorted([1, a, b]));
    }
    for _ in 0..flips {
        let list: Vec<[u32; 3]> = tris.iter().copied().collect();
        let t = list[rng.below(list.len())];
        let k = rng.below(3);
        let (a, b, x) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
        let Some(&other) = list
            .iter()
            .find(|u| **u != t && u.contains(&a) && u.contains(&b))
        else {
            continue;
        };
        let y = other.iter().copied().find(|&v| v != a && v != b).unwrap();
        let adjacent = list.iter().any(|u| u.contains(&x) && u.contains(&y));
        let deg = |v: u32| list.iter().filter(|u| u.contains(&v)).count();
        if adjacent || deg(a) <= 3 || deg(b) <= 3 {
            continue;
        }
        tris.remove(&t);
        tris.remove(&other);
        tris.insert(sorted([a, x, y]));
        tris.insert(sorted([b, x, y]));
    }
    let mut perm: Vec<u32> = (0..n as u32).collect();
    rng.shuffle(&mut perm);
    let relabelled: Vec<[u32; 3]> = tris.iter().map(|t| t.map(|v| perm[v as usize])).collect();
    Sphere::from_triangles(n, &relabelled).expect("flips keep a sphere")
}

fn sorted(mut t: [u32; 3]) -> [u32; 3] {
    t.sort_unstable();
    t
}

/// A random DTP on `n` vertices (not necessarily canonical).
pub fn random_dtp(n: usize, rng: &mut Rng) -> Dtp {
    let mut lines: Vec<u16> = (0..n as u16).collect();
    rng.shuffle(&mut lines);
    let pos = lines
        .iter()
        .map(|&l| l + if rng.below(2) == 1 { n as u16 } else { 0 })
        .collect();
    Dtp::from_positions(pos).unwrap()
}

/// All vertex permutations preserving the triangle set, by brute force over all `n!`
/// permutations (Heap's algorithm). Only for `n <= 8`.
pub fn brute_force_group(s: &Sphere) -> Vec<Vec<u32>> {
    triangle_set_group(s.n(), &s.sorted_triangles())
}

/// All permutations of `0..n` mapping the (unoriented) triangles onto themselves,
/// by brute force over all `n!` permutations (Heap's algorithm), sorted. Only for
/// `n <= 8`.
pub fn triangle_set_group(n: usize, triangles: &[[u32; 3]]) -> Vec<Vec<u32>> {
    assert!(n <= 8);
    let tris: BTreeSet<[u32; 3]> = triangles.iter().map(|&t| sorted(t)).collect();
    let mut out = Vec::new();
    let mut p: Vec<u32> = (0..n as u32).collect();
    let mut c = vec![0usize; n];
    let mut check = |p: &[u32]| {
        if tris
            .iter()
            .all(|t| tris.contains(&sorted(t.map(|v| p[v as usize]))))
        {
            out.push(p.to_vec());
        }
    };
    check(&p);
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                p.swap(0, i);
            } else {
                p.swap(c[i], i);
            }
            check(&p);
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out.sort();
    out
}

/// The fixture spheres on `n` vertices (`fixtures/spheres/sphere_tri_n{n}.txt`).
pub fn fixture_spheres(n: usize) -> Vec<Sphere> {
    let path = format!(
        "{}/fixtures/spheres/sphere_tri_n{n}.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| parse_triangles(l).unwrap())
        .collect()
}
