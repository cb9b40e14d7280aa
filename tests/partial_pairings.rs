//! Partial pairings of exit points with the boundary `B` (THEORY §9.1,
//! proofs/boundary.md, Lemma B1) against brute force: every permutation of up to 8
//! points, kept when it is an involution, and the count formula summed directly.

use itertools::Itertools;
use reebcat::pairing::{for_each_matching, for_each_partial_matching, partial_matchings_count};

/// `Σ_j C(n, 2j)·(2j−1)!!`, summed as THEORY §9.1 writes it.
fn formula(n: u64) -> u64 {
    let choose = |n: u64, k: u64| (0..k).fold(1u64, |c, i| c * (n - i) / (i + 1));
    let double_factorial = |m: u64| (1..=m).step_by(2).product::<u64>();
    (0..=n / 2).map(|j| choose(n, 2 * j) * double_factorial(2 * j - u64::from(j > 0))).sum()
}

#[test]
fn partial_pairings_are_the_involutions() {
    for n in 0..=8usize {
        let brute: Vec<Vec<u8>> = (0..n as u8)
            .permutations(n)
            .filter(|p| (0..n).all(|x| p[p[x] as usize] as usize == x))
            .sorted()
            .collect();
        let mut listed = Vec::new();
        for_each_partial_matching(n, |o| listed.push(o.to_vec()));
        assert_eq!(listed, brute, "n = {n}: the involutions, in lexicographic order, each once");
        assert_eq!(partial_matchings_count(n), Some(brute.len() as u64), "n = {n}");
        assert_eq!(formula(n as u64), brute.len() as u64, "n = {n}");
        // Without fixed points (no end on B) they are the perfect matchings.
        let perfect: Vec<&Vec<u8>> = listed.iter().filter(|o| o.iter().enumerate().all(|(x, &y)| x != y as usize)).collect();
        let mut matchings = Vec::new();
        if n % 2 == 0 {
            for_each_matching(n, |o| matchings.push(o.to_vec()));
        }
        assert_eq!(perfect, matchings.iter().collect::<Vec<_>>(), "n = {n}");
    }
    // THEORY §9.1's edge of type 2: four exit points, ten outer structures.
    assert_eq!(partial_matchings_count(4), Some(10));
}

#[test]
fn the_count_stops_before_overflow() {
    assert_eq!(partial_matchings_count(20), Some(formula(20)));
    assert!(partial_matchings_count(200).is_none());
}
