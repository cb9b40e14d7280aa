//! Edge neighbourhoods (THEORY §2): the DFS enumeration against a brute force
//! written here from the definitions, and the thesis's Fig. 9.3.

use std::collections::BTreeMap;

use reebcat::enumerate::edge::{count_pairings, count_pairings_by_orbits, unordered, UnorderedCounts};
use reebcat::enumerate::{edge, Tally};

/// All perfect matchings of `0..q` as pair lists (independent of `pairing`).
fn matchings(q: usize) -> Vec<Vec<(usize, usize)>> {
    if q == 0 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    let rest: Vec<usize> = (1..q).collect();
    for (i, &y) in rest.iter().enumerate() {
        let others: Vec<usize> = rest.iter().enumerate().filter(|&(j, _)| j != i).map(|(_, &v)| v).collect();
        for mut sub in matchings_of(&others) {
            sub.push((0, y));
            out.push(sub);
        }
    }
    out
}

fn matchings_of(pts: &[usize]) -> Vec<Vec<(usize, usize)>> {
    if pts.is_empty() {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for i in 1..pts.len() {
        let others: Vec<usize> = pts[1..].iter().enumerate().filter(|&(j, _)| j + 1 != i).map(|(_, &v)| v).collect();
        for mut sub in matchings_of(&others) {
            sub.push((pts[0], pts[i]));
            out.push(sub);
        }
    }
    out
}

/// Components of a graph given as an edge list on `0..q`, by depth-first search.
fn components(q: usize, edges: &[(usize, usize)]) -> usize {
    let mut adj = vec![Vec::new(); q];
    for &(a, b) in edges {
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut seen = vec![false; q];
    let mut c = 0;
    for s in 0..q {
        if !seen[s] {
            c += 1;
            let mut st = vec![s];
            seen[s] = true;
            while let Some(x) = st.pop() {
                for &y in &adj[x] {
                    if !seen[y] {
                        seen[y] = true;
                        st.push(y);
                    }
                }
            }
        }
    }
    c
}

/// Brute force from THEORY §2: above = components of A ∪ O with A = (0 1)(2 3)…,
/// below = components of B ∪ O with B = (1 2)(3 4)…(2k-1 0); orientable iff every
/// pair of O joins an even and an odd exit point.
fn brute(k: usize) -> UnorderedCounts {
    let q = 2 * k;
    let a: Vec<(usize, usize)> = (0..k).map(|i| (2 * i, 2 * i + 1)).collect();
    let b: Vec<(usize, usize)> = (0..k).map(|i| (2 * i + 1, (2 * i + 2) % q)).collect();
    let mut out = UnorderedCounts::new();
    for o in matchings(q) {
        let above = components(q, &[a.clone(), o.clone()].concat()) as u32;
        let below = components(q, &[b.clone(), o.clone()].concat()) as u32;
        let orientable = o.iter().all(|&(x, y)| x % 2 != y % 2);
        *out.entry((above.min(below), above.max(below), orientable)).or_default() += 1;
    }
    out
}

#[test]
fn dfs_and_orbits_agree_with_brute_force() {
    for k in 1..=6 {
        let b = brute(k);
        assert_eq!(unordered(&count_pairings(k)), b, "DFS, k = {k}");
        let (orb, sum, _) = count_pairings_by_orbits(k);
        assert_eq!(orb, b, "orbits, k = {k}");
        assert_eq!(sum, b.values().sum::<u64>());
    }
}

/// Thesis Fig. 9.3 (edge degree <= 6, so k = 2, 3): four classes realisable with an
/// orientable outer pairing, three with a non-orientable one; a 1→1 class of type 3
/// in orientable meshes but of type 2 only in non-orientable ones; a 1→2 class of type
/// 3 only in non-orientable ones; the 1→2 class of type 2 orientable.
#[test]
fn thesis_figure_9_3() {
    let mut classes: BTreeMap<(usize, u32, u32), (u64, u64)> = BTreeMap::new();
    for k in [2usize, 3] {
        let mut t = Tally::new();
        edge::tally_edges(k, &mut t).unwrap();
        for (sig, c) in t.sorted() {
            let s = sig.sheets();
            let (a, b) = (s[0].min(s[2]), s[0].max(s[2]));
            classes.insert((k, a, b), (c.orientable, c.non_orientable));
        }
    }
    let orientable: Vec<_> = classes.iter().filter(|(_, c)| c.0 > 0).map(|(k, _)| *k).collect();
    let non_orientable: Vec<_> = classes.iter().filter(|(_, c)| c.1 > 0).map(|(k, _)| *k).collect();
    assert_eq!(orientable, vec![(2, 1, 2), (3, 1, 1), (3, 1, 3), (3, 2, 2)]);
    assert_eq!(non_orientable, vec![(2, 1, 1), (3, 1, 1), (3, 1, 2)]);
}
