//! Property tests of the generators, of orientation coherence, and of the SoS
//! predicate against an independent exact evaluation with a concrete epsilon.

use proptest::prelude::*;
use reebcat::generate::{random_walk, sphere_bundle, Walk};
use reebcat::mesh::{Complex, MeshStats};
use reebcat::predicates::{orient2d, orient2d_sos, Point, Sign};

/// Checks, without the Complex's own link code, that the link of `v` is a
/// 2-sphere: a connected closed surface (every link edge in two link triangles)
/// with Euler characteristic 2.
fn link_is_sphere(cx: &Complex, v: u32) -> bool {
    let tris: Vec<[u32; 3]> = cx
        .vertex_tets(v)
        .iter()
        .map(|&t| {
            let mut o: Vec<u32> = cx.tets()[t as usize]
                .iter()
                .copied()
                .filter(|&x| x != v)
                .collect();
            o.sort_unstable();
            [o[0], o[1], o[2]]
        })
        .collect();
    let mut edges: Vec<[u32; 2]> = tris
        .iter()
        .flat_map(|t| [[t[0], t[1]], [t[0], t[2]], [t[1], t[2]]])
        .collect();
    edges.sort_unstable();
    // Every edge exactly twice.
    if edges.len() % 2 != 0
        || edges.chunks(2).any(|c| c[0] != c[1])
        || edges.windows(3).any(|w| w[0] == w[2])
    {
        return false;
    }
    edges.dedup();
    let mut verts: Vec<u32> = tris.iter().flatten().copied().collect();
    verts.sort_unstable();
    verts.dedup();
    let chi = verts.len() as i64 - edges.len() as i64 + tris.len() as i64;
    // Connected: union-find over the link edges.
    let idx = |x: u32| verts.binary_search(&x).unwrap();
    let mut parent: Vec<usize> = (0..verts.len()).collect();
    fn root(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for e in &edges {
        let (a, b) = (root(&mut parent, idx(e[0])), root(&mut parent, idx(e[1])));
        parent[a] = b;
    }
    let r0 = root(&mut parent, 0);
    chi == 2 && (0..verts.len()).all(|i| root(&mut parent, i) == r0)
}

/// Independent coherence check: for each interior triangle, the orientations the
/// two tetrahedra induce on it (boundary of `[p0 p1 p2 p3]` is `Σ (-1)^i [.. p̂_i ..]`)
/// are opposite.
fn coherently_oriented(cx: &Complex) -> bool {
    use std::collections::HashMap;
    // Sorted face -> list of induced signs relative to the sorted order.
    let mut seen: HashMap<[u32; 3], Vec<i32>> = HashMap::new();
    for t in cx.tets() {
        for i in 0..4 {
            let face: Vec<u32> = (0..4).filter(|&j| j != i).map(|j| t[j]).collect();
            // Parity of the permutation sorting `face`, by counting inversions.
            let inv = (0..3)
                .flat_map(|a| (a + 1..3).map(move |b| (a, b)))
                .filter(|&(a, b)| face[a] > face[b])
                .count();
            let sign = if (inv + i) % 2 == 0 { 1 } else { -1 };
            let mut key = [face[0], face[1], face[2]];
            key.sort_unstable();
            seen.entry(key).or_default().push(sign);
        }
    }
    seen.values()
        .all(|s| s.len() == 1 || (s.len() == 2 && s[0] == -s[1]))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn bistellar_spheres_are_closed_orientable_with_sphere_links(seed in any::<u64>(), target in 5usize..60, moves in 0usize..300) {
        let (raw, counts) = random_walk(&reebcat::generate::boundary_4simplex(), Walk { target_vertices: target, moves, seed }).unwrap();
        prop_assert!(raw.n_vertices >= target);
        prop_assert!(counts.iter().sum::<usize>() >= moves);
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let s = MeshStats::of(&cx);
        prop_assert!(s.closed && s.orientable);
        prop_assert_eq!(s.euler_characteristic, 0);
        for v in 0..cx.n_vertices() as u32 {
            prop_assert!(link_is_sphere(&cx, v), "vertex {}", v);
        }
        prop_assert!(coherently_oriented(&cx));
    }

    #[test]
    fn sphere_bundles_have_the_right_orientability(layers in 3usize..7, moves in 0usize..200, seed in any::<u64>()) {
        for twisted in [false, true] {
            let base = sphere_bundle(layers, twisted).unwrap();
            let raw = if moves == 0 { base } else { random_walk(&base, Walk { target_vertices: 0, moves, seed }).unwrap().0 };
            let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
            let s = MeshStats::of(&cx);
            prop_assert!(s.closed);
            prop_assert_eq!(s.orientable, !twisted);
            prop_assert_eq!(s.euler_characteristic, 0);
            for v in 0..cx.n_vertices() as u32 {
                prop_assert!(link_is_sphere(&cx, v));
            }
            if !twisted {
                prop_assert!(coherently_oriented(&cx));
            }
        }
    }
}

/// Large walks do reach the degree ranges the catalogue needs.
#[test]
fn big_walk_has_wide_degree_ranges() {
    let (raw, _) = random_walk(
        &reebcat::generate::boundary_4simplex(),
        Walk {
            target_vertices: 1000,
            moves: 5000,
            seed: 11,
        },
    )
    .unwrap();
    let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
    let s = MeshStats::of(&cx);
    for d in 4..=14 {
        assert!(
            s.vertex_degrees.contains_key(&d),
            "vertex degree {d} missing: {:?}",
            s.vertex_degrees
        );
    }
    for d in 3..=9 {
        assert!(
            s.edge_degrees.contains_key(&d),
            "edge degree {d} missing: {:?}",
            s.edge_degrees
        );
    }
}

#[test]
fn orientable_fixtures_are_coherent() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/meshes");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "tet") {
            let m = reebcat::io::read_mesh(&p).unwrap();
            if m.complex.is_orientable() {
                assert!(coherently_oriented(&m.complex), "{}", p.display());
            } else {
                // No choice of orientations can be coherent; at least the one given is not.
                assert!(!coherently_oriented(&m.complex), "{}", p.display());
            }
        }
    }
}

/// A 1024-bit two's-complement integer, enough for the perturbed determinant
/// with epsilon = 2^-8 and exponents up to 32 (coordinates below 2^260).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Big([u64; 16]);

impl Big {
    fn from_i64(x: i64) -> Big {
        let fill = if x < 0 { u64::MAX } else { 0 };
        let mut l = [fill; 16];
        l[0] = x as u64;
        Big(l)
    }
    fn pow2(n: usize) -> Big {
        let mut l = [0; 16];
        l[n / 64] = 1 << (n % 64);
        Big(l)
    }
    fn add(self, o: Big) -> Big {
        let mut r = [0u64; 16];
        let mut carry = 0u128;
        for (i, x) in r.iter_mut().enumerate() {
            let s = self.0[i] as u128 + o.0[i] as u128 + carry;
            *x = s as u64;
            carry = s >> 64;
        }
        Big(r)
    }
    fn neg(self) -> Big {
        Big(self.0.map(|x| !x)).add(Big::from_i64(1))
    }
    fn sub(self, o: Big) -> Big {
        self.add(o.neg())
    }
    fn is_neg(self) -> bool {
        self.0[15] >> 63 == 1
    }
    fn mul(self, o: Big) -> Big {
        let (a, na) = if self.is_neg() {
            (self.neg(), true)
        } else {
            (self, false)
        };
        let (b, nb) = if o.is_neg() {
            (o.neg(), true)
        } else {
            (o, false)
        };
        let mut r = [0u64; 16];
        for i in 0..16 {
            let mut carry = 0u128;
            for j in 0..16 - i {
                let cur = r[i + j] as u128 + a.0[i] as u128 * b.0[j] as u128 + carry;
                r[i + j] = cur as u64;
                carry = cur >> 64;
            }
        }
        let r = Big(r);
        if na != nb {
            r.neg()
        } else {
            r
        }
    }
    fn sign(self) -> Sign {
        if self.is_neg() {
            Sign::Negative
        } else if self.0.iter().all(|&x| x == 0) {
            Sign::Zero
        } else {
            Sign::Positive
        }
    }
}

/// Sign of orient2d of the points `idx` (indices 0..3 of `pts`) perturbed by
/// `(eps^(2^(2i)), eps^(2^(2i+1)))`, eps = 2^-K, all scaled by 2^(32 K) (exact).
fn perturbed_sign(pts: &[[i64; 2]; 3], idx: [usize; 3]) -> Sign {
    const K: usize = 8;
    let coord = |i: usize, axis: usize| {
        let e = 1usize << (2 * i + axis);
        Big::from_i64(pts[i][axis])
            .mul(Big::pow2(32 * K))
            .add(Big::pow2(K * (32 - e)))
    };
    let p = idx.map(|i| [coord(i, 0), coord(i, 1)]);
    let (ax, ay, bx, by, cx, cy) = (p[0][0], p[0][1], p[1][0], p[1][1], p[2][0], p[2][1]);
    bx.sub(ax)
        .mul(cy.sub(ay))
        .sub(by.sub(ay).mul(cx.sub(ax)))
        .sign()
}

const PERMS: [[usize; 3]; 6] = [
    [0, 1, 2],
    [0, 2, 1],
    [1, 0, 2],
    [1, 2, 0],
    [2, 0, 1],
    [2, 1, 0],
];
const ODD: [bool; 6] = [false, true, true, false, false, true];

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn sos_matches_exact_evaluation_with_a_concrete_epsilon(c in prop::array::uniform6(0i64..3)) {
        let pts = [[c[0], c[1]], [c[2], c[3]], [c[4], c[5]]];
        let fp: Vec<Point> = pts.iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
        for perm in PERMS {
            let sos = orient2d_sos(&fp, perm[0] as u32, perm[1] as u32, perm[2] as u32);
            prop_assert_eq!(sos, perturbed_sign(&pts, perm), "{:?} {:?}", pts, perm);
        }
    }

    #[test]
    fn sos_is_antisymmetric_and_extends_the_raw_sign(vals in prop::collection::vec(0i64..3, 12), a in 0u32..6, b in 0u32..6, c in 0u32..6) {
        prop_assume!(a != b && b != c && a != c);
        let pts: Vec<Point> = vals.chunks(2).map(|p| [p[0] as f64, p[1] as f64]).collect();
        let idx = [a, b, c];
        let base = orient2d_sos(&pts, a, b, c);
        prop_assert_ne!(base, Sign::Zero);
        for (k, perm) in PERMS.iter().enumerate() {
            let s = orient2d_sos(&pts, idx[perm[0]], idx[perm[1]], idx[perm[2]]);
            prop_assert_eq!(s, base.flip_if(ODD[k]));
        }
        let raw = orient2d(pts[a as usize], pts[b as usize], pts[c as usize]);
        if raw != Sign::Zero {
            prop_assert_eq!(base, raw);
        }
    }
}
