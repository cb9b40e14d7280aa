//! The lemmas the engine relies on, each checked by a computation that does not
//! share the engine's code path (proofs/*.md name these tests).

use std::collections::BTreeMap;

use reebcat::catalog::lookup::Index;
use reebcat::catalog::{Bounds, Kind};
use reebcat::enumerate::crossing::{counts_direct, crossing_signature};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::fiber::edge::{inner_above, inner_below};
use reebcat::fiber::star::StarFiber;
use reebcat::union_find::UnionFind;
use reebcat::pairing::for_each_matching;
use reebcat::predicates::{orient2d, Point, Sign};
use reebcat::signature::{JacobiRegion, RawSignature, RegularRegion};

/// A small deterministic generator (the tests must be reproducible).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

/// Whether `q` lies strictly inside triangle `abc` (exact); `None` on a boundary.
fn inside(a: Point, b: Point, c: Point, q: Point) -> Option<bool> {
    let s = [orient2d(a, b, q), orient2d(b, c, q), orient2d(c, a, q)];
    if s.contains(&Sign::Zero) {
        return None;
    }
    Some(s.iter().all(|&x| x == s[0]))
}

/// Lemma 7.2 (exit-point parity) and Lemma 7.3 (pair swap), by exact geometry.
///
/// Edge `ab` with `F(a) = (-8, 0)`, `F(b) = (8, 0)`; link vertices at random
/// integer points off the line. For `q = (0, ±2^-20)` the fiber in each
/// tetrahedron `a b v_i v_{i+1}` crosses exactly the faces whose image contains `q`
/// (point-in-triangle with exact `orient2d`); union-find over faces gives the
/// fiber components in the star. Exit points are the active outer faces.
#[test]
fn exit_parity_and_pair_swap_by_geometry() {
    let mut rng = Lcg(7);
    let (a, b): (Point, Point) = ([-8.0, 0.0], [8.0, 0.0]);
    let eps = (2.0f64).powi(-20);
    let mut seen_k = [0u32; 6];
    for _case in 0..3000 {
        let d = rng.range(3, 12) as usize;
        // A third of the cases alternate sides, so high types occur too.
        let alternate = rng.next() % 3 == 0;
        let v: Vec<Point> = (0..d)
            .map(|i| {
                let up = if alternate { i % 2 == 0 } else { rng.next() % 2 == 0 };
                let y = rng.range(1, 20) * if up { 1 } else { -1 };
                [rng.range(-20, 20) as f64, y as f64]
            })
            .collect();
        // Faces: inner a b v_i (id i), outer a v_i v_{i+1} (d + 2i), b v_i v_{i+1} (d + 2i + 1).
        let mut pairings = Vec::new();
        let mut exit_faces = Vec::new();
        // The walk is taken around the point (0, 0) of the edge's image, which must
        // not lie on the image of a link edge (that would be a crossing there).
        let mut generic = (0..d).all(|i| orient2d(v[i], v[(i + 1) % d], [0.0, 0.0]) != Sign::Zero);
        for side in [1.0, -1.0] {
            let q = [0.0, side * eps];
            let mut active = vec![false; 3 * d];
            for i in 0..d {
                let j = (i + 1) % d;
                let t = [
                    (i, [a, b, v[i]]),
                    (j, [a, b, v[j]]),
                    (d + 2 * i, [a, v[i], v[j]]),
                    (d + 2 * i + 1, [b, v[i], v[j]]),
                ];
                for (f, [x, y, z]) in t {
                    match inside(x, y, z, q) {
                        Some(ins) => active[f] |= ins,
                        None => generic = false,
                    }
                }
            }
            if !generic {
                break;
            }
            let mut uf = UnionFind::new(3 * d);
            let mut exits = Vec::new();
            for i in 0..d {
                let j = (i + 1) % d;
                let faces: Vec<usize> = [i, j, d + 2 * i, d + 2 * i + 1]
                    .into_iter()
                    .filter(|&f| active[f])
                    .collect();
                assert!(
                    faces.is_empty() || faces.len() == 2,
                    "a fiber segment crosses two faces"
                );
                if faces.len() == 2 {
                    uf.union(faces[0] as u32, faces[1] as u32);
                }
                let outer: Vec<usize> = faces.iter().copied().filter(|&f| f >= d).collect();
                assert!(outer.len() <= 1);
                exits.extend(outer);
            }
            // Exit tetrahedra are where the link changes side.
            let changes = (0..d)
                .filter(|&i| (v[i][1] > 0.0) != (v[(i + 1) % d][1] > 0.0))
                .count();
            assert_eq!(exits.len(), changes);
            assert_eq!(
                exits.len() % 2,
                0,
                "Lemma 7.2: an even number of exit points"
            );
            let mut partner = vec![u8::MAX; exits.len()];
            for x in 0..exits.len() {
                for y in 0..exits.len() {
                    if x != y && uf.find(exits[x] as u32) == uf.find(exits[y] as u32) {
                        assert_eq!(partner[x], u8::MAX, "each component has two exit points");
                        partner[x] = y as u8;
                    }
                }
            }
            if exits.is_empty() {
                // Definite: one circle on the side of the link, nothing on the other.
                let roots: std::collections::BTreeSet<u32> = (0..3 * d)
                    .filter(|&f| active[f])
                    .map(|f| uf.find(f as u32))
                    .collect();
                let on_side = v.iter().any(|p| p[1] * side > 0.0);
                assert_eq!(roots.len(), usize::from(on_side));
            }
            pairings.push(partner);
            exit_faces.push(exits);
        }
        if !generic {
            continue;
        }
        // The fiber direction is constant in a tetrahedron, so each exit point lies
        // on the same outer face on both sides (what the orientation rule uses).
        assert_eq!(exit_faces[0], exit_faces[1]);
        let k = pairings[0].len() / 2;
        seen_k[k.min(5)] += 1;
        if k >= 1 {
            let (pa, pb) = (inner_above(k), inner_below(k));
            assert!(
                (pairings[0] == pa && pairings[1] == pb)
                    || (pairings[0] == pb && pairings[1] == pa),
                "Lemma 7.3: pair swap, k = {k}: above {:?}, below {:?}",
                pairings[0],
                pairings[1]
            );
        }
    }
    assert!(
        seen_k.iter().all(|&c| c > 0),
        "every type 0..5 was exercised: {seen_k:?}"
    );
}

/// Exit triangles at a vertex come in equal numbers of each orientation, so they
/// are even in number (THEORY §4.4, §4.5), for every sphere and DTP with n <= 6.
#[test]
fn vertex_exit_triangles_are_even_and_balanced() {
    for n in 4..=6 {
        for s in reebcat::sphere::generate::all_spheres(n) {
            reebcat::dtp::for_each_canonical(n, |d| {
                let sf = StarFiber::new(&s, d);
                let pos = sf.exit_positive.iter().filter(|&&p| p).count();
                assert_eq!(2 * pos, sf.n_exits(), "n = {n}, DTP {d}");
            });
        }
    }
}

/// The linking rule (THEORY §4.5) rests on closed cones: a face active in a sector
/// next to a Jacobi direction is active at that direction too.
#[test]
fn closed_cones_make_sector_faces_active_on_their_rays() {
    for n in 4..=6 {
        for s in reebcat::sphere::generate::all_spheres(n) {
            let edges = s.edges();
            reebcat::dtp::for_each_canonical(n, |d| {
                let m = 4 * n;
                for (ray, _) in d.rays_clockwise() {
                    for w in [(ray + 1) % m, (ray + m - 1) % m] {
                        for &[a, b] in &edges {
                            if d.in_cone2(a, b, w) {
                                assert!(
                                    d.in_cone2(a, b, ray),
                                    "inner triangle C{a}{b} at ray {ray} of {d}"
                                );
                            }
                        }
                        for t in s.triangles() {
                            if d.tet_active(*t, w) {
                                assert!(d.tet_active(*t, ray));
                            }
                        }
                    }
                }
            });
        }
    }
}

/// Orientation rule for edges (THEORY §2): `O` is orientable iff the exit points
/// can be coloured in/out so that every arc of `A`, `B` and `O` joins the two
/// colours — checked over all colourings, against the catalogue's split.
#[test]
fn edge_orientability_is_the_bicolouring_rule() {
    let cat = run(
        &Config {
            bounds: Bounds {
                vertex_degree: 0,
                edge_degree: 10,
                crossing_type: 0,
                edge_boundary_type: 0,
                crossing_boundary_points: 0,
                boundary_edge_sides: 0,
                boundary_crossing_points: 0,
                vertex_boundary_degree: 0,
                boundary_vertex_degree: 0,
            },
            part: None,
            force: false,
            method: Default::default(),
        },
        &|_, _| {},
    )
    .unwrap();
    let idx = Index::new(cat);
    for k in 2..=5usize {
        let q = 2 * k;
        let (a, b) = (inner_above(k), inner_below(k));
        let mut split: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        for_each_matching(q, |o| {
            let ok = (0..1u32 << q).any(|c| {
                let col = |x: usize| (c >> x) & 1;
                (0..q).all(|x| {
                    col(x) != col(a[x] as usize)
                        && col(x) != col(b[x] as usize)
                        && col(x) != col(o[x] as usize)
                })
            });
            let p: Vec<String> = (0..q)
                .filter(|&x| x < o[x] as usize)
                .map(|x| format!("{x}-{}", o[x]))
                .collect();
            let e = idx.by_edge(k as u32, &p.join(",")).unwrap();
            let e = e.iter().find(|e| e.kind == Kind::Edge).unwrap();
            let s = split.entry(e.id.clone()).or_default();
            if ok {
                s.0 += 1;
            } else {
                s.1 += 1;
            }
        });
        for (id, (o, no)) in split {
            let e = idx.entry(&id).unwrap().unwrap();
            assert_eq!(
                (e.multiplicity.orientable, e.multiplicity.non_orientable),
                (o, no),
                "{id}"
            );
        }
    }
}

/// The crossing decomposition x/y/z of src/enumerate/crossing.rs, against a
/// generic construction: in a Jacobi region on `e1` the singular fiber holds every
/// exit point of `e1` (both inner pairings of `e1` at once); components there are
/// the union-find classes of `A1 ∪ B1 ∪ M2(s2) ∪ O`, and each quadrant cycle links
/// to the class containing its points.
#[test]
fn crossing_decomposition_matches_generic_union_find() {
    for (k, m) in [(2usize, 2usize), (2, 3), (3, 3)] {
        let q = 2 * k + 2 * m;
        let on = |e: usize, s: usize| -> Vec<(usize, usize)> {
            let (off, t) = if e == 1 { (0, k) } else { (2 * k, m) };
            let p = if s == 0 {
                inner_above(t)
            } else {
                inner_below(t)
            };
            (0..2 * t).map(|x| (off + x, off + p[x] as usize)).collect()
        };
        let quadrants = [(0usize, 0usize), (1, 0), (1, 1), (0, 1)];
        // J0 = e1 at s2 = a, J1 = e2 at s1 = b, J2 = e1 at s2 = b, J3 = e2 at s1 = a.
        let jacobi = [(1usize, 0usize), (2, 1), (1, 1), (2, 0)];
        let mut checked = 0;
        for_each_matching(q, |o| {
            let c = counts_direct(k, m, o);
            if !c.connected() {
                return;
            }
            let mut jcomp: Vec<Vec<u32>> = Vec::new();
            let mut jn = Vec::new();
            for &(edge, other_side) in &jacobi {
                let mut uf = UnionFind::new(q);
                let other = 3 - edge;
                for (x, y) in on(edge, 0)
                    .into_iter()
                    .chain(on(edge, 1))
                    .chain(on(other, other_side))
                {
                    uf.union(x as u32, y as u32);
                }
                for (x, &y) in o.iter().enumerate() {
                    uf.union(x as u32, y as u32);
                }
                let mut names = BTreeMap::new();
                let comp: Vec<u32> = (0..q)
                    .map(|x| {
                        let r = uf.find(x as u32);
                        let next = names.len() as u32;
                        *names.entry(r).or_insert(next)
                    })
                    .collect();
                jn.push(names.len() as u32);
                jcomp.push(comp);
            }
            let mut regular = Vec::new();
            for (i, &(s1, s2)) in quadrants.iter().enumerate() {
                let mut uf = UnionFind::new(q);
                for (x, y) in on(1, s1).into_iter().chain(on(2, s2)) {
                    uf.union(x as u32, y as u32);
                }
                for (x, &y) in o.iter().enumerate() {
                    uf.union(x as u32, y as u32);
                }
                let mut cycles: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
                for x in 0..q {
                    cycles.entry(uf.find(x as u32)).or_default().push(x);
                }
                let (l, r) = ((i + 3) % 4, i);
                let mut reg = RegularRegion {
                    left: Vec::new(),
                    right: Vec::new(),
                };
                for pts in cycles.values() {
                    let lc: std::collections::BTreeSet<u32> =
                        pts.iter().map(|&x| jcomp[l][x]).collect();
                    let rc: std::collections::BTreeSet<u32> =
                        pts.iter().map(|&x| jcomp[r][x]).collect();
                    assert!(
                        lc.len() == 1 && rc.len() == 1,
                        "a cycle lies in one singular-region class"
                    );
                    reg.left.push(*lc.iter().next().unwrap());
                    reg.right.push(*rc.iter().next().unwrap());
                }
                regular.push(reg);
            }
            let generic = RawSignature {
                regular,
                jacobi: (0..4)
                    .map(|j| JacobiRegion {
                        label: if jacobi[j].0 == 1 { k as u8 } else { m as u8 },
                        nodes: jn[j],
                        // The singular node holds the crossed edge's exit points.
                        singular: jcomp[j][if jacobi[j].0 == 1 { 0 } else { 2 * k }],
                    })
                    .collect(),
            };
            assert_eq!(
                generic.canonical(),
                crossing_signature(k as u8, m as u8, &c).canonical(),
                "({k},{m}) O = {o:?}"
            );
            checked += 1;
        });
        assert!(checked > 0);
    }
}
