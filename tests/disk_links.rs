//! Links of boundary vertices: the disk module (THEORY §9.1) against independent
//! computations — labelled disks found by brute force over triangle sets, vertex
//! orbits of plantri's sphere lists under a search-based group, automorphism groups
//! over all `n!` permutations, and Burnside's count of DTP orbits.

mod dtp_support;

use std::collections::{BTreeMap, BTreeSet, HashSet};

use dtp_support::{fixture_spheres, triangle_set_group, Rng};
use reebcat::disk::generate::{all_disks, count_by_boundary, count_disks, iter_disks};
use reebcat::disk::{Disk, DiskCode};
use reebcat::dtp::orbit::{burnside, orbits, sphere_group_by_search};
use reebcat::sphere::{planar_code, Automorphism, Sphere};

type Tri = [u32; 3];

fn factorial(n: usize) -> u64 {
    (1..=n as u64).product()
}

/// Whether a set of (sorted) triangles is a triangulated disk on the vertices it
/// uses, written without the library: every edge in one or two triangles, at
/// least one in one (else it could be a closed surface such as the 6-vertex RP²),
/// every vertex link a connected graph of degree <= 2 (a path or a cycle: a
/// surface with boundary), connected, and `V - E + F = 1`. A connected surface with
/// non-empty boundary has `χ = 2 - 2g - h` or `2 - g - h` (`h >= 1` holes, `g`
/// cross-caps), so `χ = 1` leaves only the disk.
fn is_disk(tris: &[Tri]) -> bool {
    let mut edges: BTreeMap<[u32; 2], usize> = BTreeMap::new();
    let mut link: BTreeMap<u32, Vec<[u32; 2]>> = BTreeMap::new();
    for t in tris {
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            *edges.entry([a.min(b), a.max(b)]).or_default() += 1;
            link.entry(a).or_default().push([b.min(c), b.max(c)]);
        }
    }
    let (v, e) = (link.len() as i64, edges.len() as i64);
    if edges.values().any(|&m| m > 2) || !edges.values().any(|&m| m == 1) || v - e + tris.len() as i64 != 1 {
        return false;
    }
    let connected = |es: &[[u32; 2]]| {
        let vs: BTreeSet<u32> = es.iter().flatten().copied().collect();
        let mut seen = BTreeSet::from([es[0][0]]);
        let mut stack = vec![es[0][0]];
        while let Some(v) = stack.pop() {
            for e in es.iter().filter(|e| e.contains(&v)) {
                let w = e[0] + e[1] - v;
                if seen.insert(w) {
                    stack.push(w);
                }
            }
        }
        seen == vs
    };
    let whole: Vec<[u32; 2]> = edges.keys().copied().collect();
    connected(&whole)
        && link.values().all(|es| {
            let mut deg: BTreeMap<u32, usize> = BTreeMap::new();
            for &v in es.iter().flatten() {
                *deg.entry(v).or_default() += 1;
            }
            deg.values().all(|&d| d <= 2) && connected(es)
        })
}

fn all_triangles(n: usize) -> Vec<Tri> {
    let n = n as u32;
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                out.push([a, b, c]);
            }
        }
    }
    out
}

/// Labelled disks on exactly `0..n`, as sorted triangle sets: every subset of the
/// `C(n, 3)` triangles whose size `F` fits (`n - 2 <= F <= 2n - 5`, from
/// `F = 2n - b - 2` and `3 <= b <= n`), pruned only when an edge would be in three
/// triangles. `n <= 6`.
fn labelled_disks_by_subsets(n: usize) -> BTreeSet<Vec<Tri>> {
    fn go(all: &[Tri], i: usize, cur: &mut Vec<Tri>, mult: &mut BTreeMap<[u32; 2], u8>, n: usize, out: &mut BTreeSet<Vec<Tri>>) {
        if cur.len() >= n - 2 && cur.iter().flatten().collect::<HashSet<_>>().len() == n && is_disk(cur) {
            out.insert(cur.clone());
        }
        if cur.len() == 2 * n - 5 {
            return;
        }
        for j in i..all.len() {
            let t = all[j];
            let es = [[t[0], t[1]], [t[0], t[2]], [t[1], t[2]]];
            if es.iter().any(|e| mult.get(e).copied().unwrap_or(0) == 2) {
                continue;
            }
            for e in es {
                *mult.entry(e).or_default() += 1;
            }
            cur.push(t);
            go(all, j + 1, cur, mult, n, out);
            cur.pop();
            for e in es {
                *mult.get_mut(&e).unwrap() -= 1;
            }
        }
    }
    let mut out = BTreeSet::new();
    go(&all_triangles(n), 0, &mut Vec::new(), &mut BTreeMap::new(), n, &mut out);
    out
}

/// Labelled disks on exactly `0..n` by growth: from every single triangle, add one
/// triangle at a time while the set stays a disk ([`is_disk`]), keeping the sets on
/// all `n` vertices. Complete because every triangulated disk with two or more
/// triangles has a triangle whose removal leaves a disk (the last step of a
/// shelling; 2-disks are shellable); checked against [`labelled_disks_by_subsets`]
/// where both run.
fn labelled_disks_by_growth(n: usize) -> BTreeSet<Vec<Tri>> {
    let all = all_triangles(n);
    assert!(all.len() <= 64, "sets of triangles are bit masks");
    let decode = |m: u64| -> Vec<Tri> { (0..all.len()).filter(|&i| m >> i & 1 == 1).map(|i| all[i]).collect() };
    let edges_of = |t: &Tri| [[t[0], t[1]], [t[0], t[2]], [t[1], t[2]]];
    let mut seen: HashSet<u64> = (0..all.len()).map(|i| 1u64 << i).collect();
    let mut stack: Vec<u64> = seen.iter().copied().collect();
    while let Some(m) = stack.pop() {
        let d = decode(m);
        if d.len() == 2 * n - 5 {
            continue;
        }
        // Prunings the disk test implies: the new triangle shares an edge with the
        // disk (a disk's dual graph is connected), and none of its edges is
        // already in two triangles.
        let mut mult: BTreeMap<[u32; 2], u8> = BTreeMap::new();
        for e in d.iter().flat_map(edges_of) {
            *mult.entry(e).or_default() += 1;
        }
        for (i, t) in all.iter().enumerate() {
            let e = m | 1 << i;
            let ms = edges_of(t).map(|e| mult.get(&e).copied().unwrap_or(0));
            if e == m || ms.iter().all(|&k| k == 0) || ms.contains(&2) || seen.contains(&e) {
                continue;
            }
            if is_disk(&decode(e)) {
                seen.insert(e);
                stack.push(e);
            }
        }
    }
    seen.into_iter()
        .map(decode)
        .filter(|d| d.iter().flatten().collect::<HashSet<_>>().len() == n)
        .collect()
}

/// Hand count: n = 3 is one triangle (b = 3). n = 4: F = 2n - b - 2 = 6 - b, so
/// b = 4 gives two triangles, which must share an edge (a square with a diagonal),
/// and b = 3 gives three triangles, all containing the one interior vertex (a fan
/// round it). So 1 type for n = 3 and 2 for n = 4, one of each boundary length.
#[test]
fn hand_counts_for_three_and_four_vertices() {
    assert_eq!(count_disks(3).unwrap(), 1);
    let d3 = all_disks(3).unwrap();
    assert_eq!(d3[0].disk.sorted_triangles(), vec![[0, 1, 2]]);
    assert_eq!(count_by_boundary(4).unwrap(), vec![0, 0, 0, 1, 1]);
    let square = Disk::from_triangles(4, &[[0, 1, 2], [0, 2, 3]]).unwrap();
    let fan = Disk::from_triangles(4, &[[0, 1, 3], [1, 2, 3], [0, 2, 3]]).unwrap();
    let ours: BTreeSet<DiskCode> = all_disks(4).unwrap().iter().map(|t| t.code()).collect();
    assert_eq!(ours, BTreeSet::from([square.canonical_code(), fan.canonical_code()]));
}

/// The two brute forces agree, and every subset of triangles (any size) is
/// accepted by `Disk::from_triangles` exactly when `is_disk` says it is a disk on
/// all `n` vertices.
#[test]
fn validation_agrees_with_brute_force() {
    for n in 3..=6 {
        assert_eq!(labelled_disks_by_subsets(n), labelled_disks_by_growth(n), "n = {n}");
    }
    for n in 3..=5 {
        let all = all_triangles(n);
        for mask in 1u32..1 << all.len() {
            let tris: Vec<Tri> = (0..all.len()).filter(|&i| mask >> i & 1 == 1).map(|i| all[i]).collect();
            let full = tris.iter().flatten().collect::<HashSet<_>>().len() == n;
            let want = full && is_disk(&tris);
            let got = Disk::from_triangles(n, &tris);
            assert_eq!(got.is_ok(), want, "n = {n}: {tris:?}: {got:?}");
            // A shuffled, partly reversed list gives the same disk.
            if let Ok(d) = got {
                let mut rev: Vec<Tri> = tris.iter().rev().map(|t| [t[2], t[1], t[0]]).collect();
                rev.rotate_left(1);
                assert_eq!(Disk::from_triangles(n, &rev).unwrap().sorted_triangles(), d.sorted_triangles());
            }
        }
    }
}

/// Types by brute force equal the generator's, each once; each type has exactly
/// `n!/|Aut(D)|` labelled copies.
///
/// The orbit–stabiliser identity: `S_n` acts on labelled disks, counted as
/// *unoriented* triangle sets on `0..n`. The stabiliser of a set is every
/// permutation mapping its triangles onto themselves, orientation-preserving or
/// not, which is `Aut(D)` as the library computes it (reflections included). So
/// each type has `n!/|Aut(D)|` labelled copies and `Σ_types n!/|Aut(D)|` is the
/// number of labelled disks. (Oriented labelled disks would be twice as many: a
/// type with a reflection is one orbit of `n!/|Aut⁺| = 2 n!/|Aut|` oriented
/// copies, one without is two orbits of `n!/|Aut|`.)
#[test]
fn brute_force_types_equal_the_generator() {
    for n in 3..=7 {
        let labelled = if n <= 6 { labelled_disks_by_subsets(n) } else { labelled_disks_by_growth(n) };
        let mut per_code: BTreeMap<DiskCode, u64> = BTreeMap::new();
        let mut per_b: BTreeMap<usize, u64> = BTreeMap::new();
        for tris in &labelled {
            let d = Disk::from_triangles(n, tris).unwrap();
            let copies = per_code.entry(d.canonical_code()).or_default();
            if *copies == 0 {
                *per_b.entry(d.boundary_len()).or_default() += 1;
            }
            *copies += 1;
        }
        let types = all_disks(n).unwrap();
        let codes: Vec<DiskCode> = types.iter().map(|t| t.code()).collect();
        let distinct: BTreeSet<DiskCode> = codes.iter().cloned().collect();
        assert_eq!(distinct.len(), codes.len(), "n = {n}: a type appears twice");
        assert_eq!(distinct, per_code.keys().cloned().collect(), "n = {n}");
        let mut total = 0;
        for t in &types {
            let copies = factorial(n) / t.automorphisms.len() as u64;
            assert_eq!(factorial(n) % t.automorphisms.len() as u64, 0);
            assert_eq!(per_code[&t.code()], copies, "n = {n}: {:?}", t.disk.sorted_triangles());
            total += copies;
        }
        assert_eq!(total, labelled.len() as u64, "n = {n}: Σ n!/|Aut|");
        let by_b = count_by_boundary(n).unwrap();
        for (b, &c) in by_b.iter().enumerate() {
            assert_eq!(c, per_b.get(&b).copied().unwrap_or(0), "n = {n}, b = {b}");
        }
    }
}

/// The fixture spheres (plantri's lists, `fixtures/spheres/`): the number of disk
/// types on `n` vertices is the number of (sphere type on `n + 1` vertices, vertex
/// orbit) pairs, per degree = boundary length. Orbits here come from the
/// search-based group `dtp::orbit::sphere_group_by_search`, which shares nothing
/// with the canonical codes; the stabiliser of a vertex, of order
/// `|Aut(S)| / |orbit|`, is the automorphism group of the disk left by deleting it.
#[test]
fn disk_counts_are_vertex_orbits_of_plantri_spheres() {
    let mut inputs: Vec<(usize, Vec<Sphere>)> = (4..=8).map(|m| (m, fixture_spheres(m))).collect();
    for m in [9, 10] {
        let path = format!("{}/fixtures/spheres/plantri_n{m}.pc", env!("CARGO_MANIFEST_DIR"));
        inputs.push((m, planar_code::read_all(&std::fs::read(&path).unwrap(), &path).unwrap()));
    }
    for (m, spheres) in inputs {
        let n = m - 1;
        let mut per_b = vec![0u64; n + 1];
        for s in &spheres {
            let group = sphere_group_by_search(s);
            let mut seen = vec![false; m];
            for v in 0..m {
                if seen[v] {
                    continue;
                }
                let orbit: BTreeSet<u32> = group.iter().map(|g| g[v]).collect();
                for &w in &orbit {
                    seen[w as usize] = true;
                }
                per_b[s.degree(v as u32)] += 1;
                if m <= 9 {
                    let d = Disk::sphere_minus_vertex(s, v as u32).unwrap();
                    assert_eq!(d.automorphism_group_order(), group.len() / orbit.len());
                    assert_eq!(d.boundary_len(), s.degree(v as u32));
                }
            }
        }
        assert_eq!(count_by_boundary(n).unwrap(), per_b, "n = {n}");
        assert_eq!(all_disks(n).unwrap().len() as u64, per_b.iter().sum::<u64>(), "n = {n}");
        assert_eq!(iter_disks(n, None).unwrap().count() as u64, per_b.iter().sum::<u64>(), "n = {n}");
    }
}

/// Whether `g` maps the oriented triangles of `d` onto `e`'s (as cyclic triples),
/// or onto their reverses when `g` says it reverses orientation.
fn carries(d: &Disk, e: &Disk, g: &Automorphism) -> bool {
    let norm = |t: Tri| {
        let m = (0..3).min_by_key(|&k| t[k]).unwrap();
        [t[m], t[(m + 1) % 3], t[(m + 2) % 3]]
    };
    let theirs: BTreeSet<Tri> = e
        .triangles()
        .iter()
        .map(|&t| norm(if g.orientation_reversing { [t[1], t[0], t[2]] } else { t }))
        .collect();
    let ours: BTreeSet<Tri> = d.triangles().iter().map(|t| norm(t.map(|v| g.perm[v as usize]))).collect();
    ours == theirs
}

/// Groups: identity first, closed under composition, every element an
/// automorphism with the right orientation flag, equal (as permutations) to the
/// brute force over all `n!` permutations for `n <= 7`; isomorphisms found for
/// relabelled mirror images.
#[test]
fn automorphism_groups_and_isomorphisms() {
    let mut rng = Rng::new(12);
    for n in 3..=8 {
        for t in all_disks(n).unwrap() {
            let d = &t.disk;
            let g = &t.automorphisms;
            assert!(g[0].is_identity());
            assert_eq!(*g, d.automorphisms());
            let set: HashSet<&Automorphism> = g.iter().collect();
            assert_eq!(set.len(), g.len());
            for a in g {
                assert!(carries(d, d, a), "{:?} on {:?}", a, d.triangles());
                for b in g {
                    assert!(set.contains(&a.compose(b)), "not closed");
                }
            }
            if n <= 7 {
                let mut perms = t.group();
                perms.sort();
                assert_eq!(perms, triangle_set_group(n, &d.sorted_triangles()));
            }
            let mut p: Vec<u32> = (0..n as u32).collect();
            rng.shuffle(&mut p);
            let moved = d.relabel(&p).unwrap();
            let moved = if rng.below(2) == 0 { moved.reversed() } else { moved };
            let iso = d.isomorphism_to(&moved).unwrap();
            assert!(carries(d, &moved, &iso));
            assert_eq!(moved.canonical_code(), t.code());
            assert_eq!(moved.canonical_form().0, *d, "the canonical form is a type's representative");
        }
    }
}

/// DTPs of a boundary vertex are the arrangements of its `n` link-vertex rays, as
/// for an interior vertex; their orbits under the disk's group match Burnside's
/// count from fixed points, and the orbit sizes add up to all canonical DTPs.
#[test]
fn dtp_orbits_of_disk_links_match_burnside() {
    for n in 3..=7 {
        for t in all_disks(n).unwrap() {
            let group = t.group();
            let o = orbits(n, &group).unwrap();
            let (fixed, order) = burnside(n, &group).unwrap();
            assert_eq!(fixed % order, 0);
            assert_eq!(o.len() as u64, fixed / order, "{}", t.code());
            // (n-1)! 2^(n-2) canonical DTPs per labelled link (THEORY §4.2).
            let total: u64 = o.iter().map(|x| x.orbit_size).sum();
            assert_eq!(total, factorial(n - 1) << (n - 2));
        }
    }
}

/// Bad input is an error, never a panic.
#[test]
fn non_disks_are_errors() {
    let cases: &[(usize, &[Tri])] = &[
        (2, &[[0, 1, 1]]),
        (3, &[]),
        (3, &[[0, 1, 3]]),
        (3, &[[0, 1, 2], [0, 1, 2]]),
        (4, &[[0, 1, 2]]),                                 // vertex 3 unused
        (5, &[[0, 1, 2], [0, 3, 4]]),                      // two triangles meeting at a vertex
        (4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]), // a sphere
        (5, &[[0, 1, 2], [0, 1, 3], [0, 1, 4]]),           // an edge in three triangles
        (6, &[[0, 1, 2], [3, 4, 5]]),                      // not connected
    ];
    for (n, tris) in cases {
        assert!(Disk::from_triangles(*n, tris).is_err(), "{tris:?}");
    }
    // Incoherent orientations.
    assert!(Disk::from_oriented_triangles(4, &[[0, 1, 2], [0, 1, 3]]).is_err());
    // The annulus: a triangulated cylinder (χ = 0, two boundary cycles).
    let annulus: Vec<Tri> = (0..3u32)
        .flat_map(|i| {
            let j = (i + 1) % 3;
            [[i, j, i + 3], [j, j + 3, i + 3]]
        })
        .collect();
    let e = Disk::from_triangles(6, &annulus).unwrap_err().to_string();
    assert!(e.contains("not a triangulated disk"), "{e}");
    // The Möbius band on 5 vertices (χ = 0).
    let mobius: Vec<Tri> = (0..5u32).map(|i| [i, (i + 1) % 5, (i + 2) % 5]).collect();
    assert!(Disk::from_triangles(5, &mobius).is_err());
}

/// Disks whose vertices are all on the boundary (`b = n`) are the triangulations
/// of a convex `n`-gon by diagonals, up to rotation and reflection: OEIS A000207,
/// n = 3..=12 (1, 1, 1, 3, 4, 12, 27, 82, 228, 733).
#[test]
fn polygon_triangulations_match_oeis_a000207() {
    const A000207: [u64; 10] = [1, 1, 1, 3, 4, 12, 27, 82, 228, 733];
    for (k, &want) in A000207.iter().enumerate() {
        let n = k + 3;
        assert_eq!(count_by_boundary(n).unwrap()[n], want, "n = {n}");
    }
}
