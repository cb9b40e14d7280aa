//! The sphere generator against external references (OEIS A000109, plantri's own
//! lists) and against a second, independent enumeration (edge flips, Wagner 1936).

use std::collections::{BTreeSet, HashSet};

use reebcat::sphere::generate::{all_spheres, count_spheres, iter_spheres, spheres_in_part, Part};
use reebcat::sphere::{planar_code, Sphere, SphereCode};

/// OEIS A000109, n = 4..=12 (triangulations of the sphere = 3-connected planar triangulations).
const A000109: [u64; 9] = [1, 1, 2, 5, 14, 50, 233, 1249, 7595];

fn fixture(name: &str) -> String {
    format!("{}/fixtures/spheres/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn codes(spheres: &[Sphere]) -> BTreeSet<SphereCode> {
    spheres.iter().map(|s| s.canonical_code()).collect()
}

#[test]
fn counts_match_oeis_a000109() {
    for (k, &want) in A000109.iter().enumerate() {
        let n = k + 4;
        assert_eq!(count_spheres(n, Part::WHOLE).unwrap(), want, "n = {n}");
    }
}

#[test]
fn outputs_are_distinct_canonical_spheres() {
    for n in 4..=10 {
        let all = all_spheres(n);
        assert_eq!(all.len() as u64, A000109[n - 4]);
        assert_eq!(codes(&all).len(), all.len(), "n = {n}: a type appears twice");
        for s in &all {
            assert_eq!(s.n(), n);
            assert_eq!(&s.canonical_form().0, s, "output is not in canonical labelling");
        }
    }
}

fn read_triangle_lines(path: &str) -> Vec<Sphere> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let tris: Vec<[u32; 3]> = l
                .split(';')
                .map(|t| {
                    let v: Vec<u32> = t.split_whitespace().map(|x| x.parse().unwrap()).collect();
                    [v[0], v[1], v[2]]
                })
                .collect();
            let n = tris.iter().flatten().max().unwrap() + 1;
            Sphere::from_triangles(n as usize, &tris).unwrap()
        })
        .collect()
}

#[test]
fn equals_plantri_triangle_lists() {
    for n in 4..=8 {
        let theirs = read_triangle_lines(&fixture(&format!("sphere_tri_n{n}.txt")));
        assert_eq!(codes(&theirs), codes(&all_spheres(n)), "n = {n}");
    }
}

#[test]
fn equals_plantri_planar_code_and_round_trips() {
    for n in 4..=10 {
        let path = fixture(&format!("plantri_n{n}.pc"));
        let bytes = std::fs::read(&path).unwrap();
        let theirs = planar_code::read_all(&bytes, &path).unwrap();
        assert_eq!(theirs.len() as u64, A000109[n - 4]);
        let ours = all_spheres(n);
        assert_eq!(codes(&theirs), codes(&ours), "n = {n}");
        // Labelled round trip through our writer.
        let again = planar_code::read_all(&planar_code::write_all(&theirs).unwrap(), "again").unwrap();
        assert_eq!(again, theirs);
        let again = planar_code::read_all(&planar_code::write_all(&ours).unwrap(), "again").unwrap();
        assert_eq!(again, ours);
    }
}

/// Every triangulation on n vertices by flips from the bipyramid, deduplicated by
/// canonical code: any two are connected by flips (Wagner 1936).
fn by_flips(n: usize) -> BTreeSet<SphereCode> {
    let m = (n - 2) as u32;
    let mut start = Vec::new();
    for i in 0..m {
        let j = (i + 1) % m;
        start.push([i, j, m]);
        start.push([i, j, m + 1]);
    }
    let start = Sphere::from_triangles(n, &start).unwrap();
    let mut seen = BTreeSet::new();
    seen.insert(start.canonical_code());
    let mut queue = vec![start];
    while let Some(s) = queue.pop() {
        let tris: Vec<[u32; 3]> = s.sorted_triangles();
        let edges: HashSet<[u32; 2]> = s.edges().into_iter().collect();
        for e in s.edges() {
            let apex: Vec<u32> = tris
                .iter()
                .filter(|t| t.contains(&e[0]) && t.contains(&e[1]))
                .map(|t| *t.iter().find(|&&v| v != e[0] && v != e[1]).unwrap())
                .collect();
            let (a, b) = (apex[0].min(apex[1]), apex[0].max(apex[1]));
            if edges.contains(&[a, b]) {
                continue; // the flip would create a double edge
            }
            let mut t2: Vec<[u32; 3]> = tris
                .iter()
                .filter(|t| !(t.contains(&e[0]) && t.contains(&e[1])))
                .copied()
                .collect();
            t2.push([a, b, e[0]]);
            t2.push([a, b, e[1]]);
            let s2 = Sphere::from_triangles(n, &t2).unwrap();
            if seen.insert(s2.canonical_code()) {
                queue.push(s2);
            }
        }
    }
    seen
}

#[test]
fn equals_flip_graph_enumeration() {
    for n in 5..=9 {
        assert_eq!(by_flips(n), codes(&all_spheres(n)), "n = {n}");
    }
}

#[test]
fn parts_are_disjoint_and_cover() {
    for n in [8, 11] {
        let whole = codes(&all_spheres(n));
        let mut total = 0;
        let mut union = BTreeSet::new();
        for i in 0..3 {
            let part = Part { index: i, count: 3 };
            let p = spheres_in_part(n, part).unwrap();
            assert_eq!(count_spheres(n, part).unwrap(), p.len() as u64);
            total += p.len();
            union.extend(codes(&p));
        }
        assert_eq!(total, whole.len(), "n = {n}: parts overlap");
        assert_eq!(union, whole);
    }
}

#[test]
fn iterator_matches_vector() {
    let v: Vec<Sphere> = iter_spheres(10, Part { index: 1, count: 2 }).unwrap().collect();
    assert_eq!(v, spheres_in_part(10, Part { index: 1, count: 2 }).unwrap());
}
