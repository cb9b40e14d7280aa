//! Crossings (THEORY §3): incremental DFS counts equal direct counts; the cycle
//! classes x/y/z against a brute force from the definitions.

use std::collections::HashMap;

use reebcat::enumerate::crossing::{count_pairings, counts_direct, crossing_orientable, CrossingCounts, QUADRANTS};
use reebcat::pairing::{for_each_matching, matchings_count};

/// From the definitions: in quadrant (s1, s2) the fiber is the graph on the exit
/// points with the inner pairs of both edges on those sides and the outer pairs;
/// classify each connected component by which edges' exit points it holds.
fn brute(k: usize, m: usize, o: &[u8]) -> CrossingCounts {
    let q1 = 2 * k;
    let q = q1 + 2 * m;
    let inner = |side: usize, base: usize, kk: usize| -> Vec<(usize, usize)> {
        (0..kk).map(|i| if side == 0 { (base + 2 * i, base + 2 * i + 1) } else { (base + 2 * i + 1, base + (2 * i + 2) % (2 * kk)) }).collect()
    };
    let mut c = CrossingCounts { x: [0; 2], y: [0; 2], z: [0; 4] };
    for (qi, &(s1, s2)) in QUADRANTS.iter().enumerate() {
        let mut parent: Vec<usize> = (0..q).collect();
        fn find(p: &mut Vec<usize>, x: usize) -> usize {
            if p[x] != x {
                let r = find(p, p[x]);
                p[x] = r;
            }
            p[x]
        }
        let mut edges = inner(s1, 0, k);
        edges.extend(inner(s2, q1, m));
        edges.extend((0..q).filter(|&x| (x as u8) < o[x]).map(|x| (x, o[x] as usize)));
        for (a, b) in edges {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra] = rb;
        }
        let mut tags: HashMap<usize, u8> = HashMap::new();
        for x in 0..q {
            let r = find(&mut parent, x);
            *tags.entry(r).or_default() |= if x < q1 { 1 } else { 2 };
        }
        let (mut xs, mut ys) = (0u8, 0u8);
        for &t in tags.values() {
            match t {
                1 => xs += 1,
                2 => ys += 1,
                _ => c.z[qi] += 1,
            }
        }
        c.x[s1] = xs;
        c.y[s2] = ys;
    }
    c
}

#[test]
fn dfs_counts_equal_brute_force() {
    for (k, m) in [(2usize, 2usize), (2, 3), (3, 3), (2, 4)] {
        let q = 2 * (k + m);
        let mut expect: HashMap<(CrossingCounts, bool), u64> = HashMap::new();
        for_each_matching(q, |o| {
            let c = brute(k, m, o);
            assert_eq!(c, counts_direct(k, m, o));
            *expect.entry((c, crossing_orientable(k, o))).or_default() += 1;
        });
        let got: HashMap<(CrossingCounts, bool), u64> = count_pairings(k, m).into_iter().map(|(key, v)| (key, v.0)).collect();
        assert_eq!(got, expect, "k = {k}, m = {m}");
        assert_eq!(got.values().sum::<u64>(), matchings_count(q));
    }
}

/// Orientability by brute force over sign assignments: each edge's exit points
/// alternate in sign, with a free relative phase; O is orientable iff some phase
/// makes every pair join opposite signs.
#[test]
fn orientability_matches_sign_search() {
    let (k, m) = (2usize, 3usize);
    for_each_matching(2 * (k + m), |o| {
        let ok = (0..2).any(|phase| {
            (0..o.len()).all(|x| {
                let sign = |p: usize| if p < 2 * k { p % 2 } else { (p + phase) % 2 };
                sign(x) != sign(o[x] as usize)
            })
        });
        assert_eq!(ok, crossing_orientable(k, o));
    });
}
