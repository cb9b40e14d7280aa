//! The edge classes of every type, by theorem (proofs/edge-classes.md; THEORY §2,
//! §9.2).
//!
//! **Theorem.** For an indefinite edge of type `k ≥ 1` with inner matchings `A`
//! (above) and `B` (below) on its `2k` exit points and an outer pairing `O`, let
//! `a = #cycles(A ∪ O)` and `b = #cycles(B ∪ O)`. Then
//! 1. `a, b ≥ 1` and `a + b ≤ k + 1`, and every such pair occurs;
//! 2. an orientable `O` (joining odd to even exit points) gives `a + b ≡ k + 1
//!    (mod 2)`, and for every such pair some orientable `O` realises it;
//! 3. a non-orientable `O` gives `a + b ≤ k`, and for every such pair some
//!    non-orientable `O` realises it.
//!
//! The proof reads `A`, `B`, `O` as the three colours of a 3-regular graph on the
//! exit points that encodes a closed surface (a "gem"): its faces are the
//! two-coloured cycles, one for `A ∪ B`, `a` for `A ∪ O`, `b` for `B ∪ O`, so the
//! Euler characteristic is `1 + a + b − k ≤ 2`, with equality only for the sphere;
//! the surface is orientable iff the graph is bipartite, i.e. iff `O` joins odd to
//! even points. The realisations are explicit: [`representative`] builds them from
//! `O = {(0, 1)}` on `k = 1` with four local moves on the last exit point, each
//! adding exit points and changing `(a, b)` in a known way.
//!
//! So `lookup --edge K` and `classify` answer for any `k` from this module; the
//! enumeration ([`super::edge`]) checks it for every `k` it runs
//! (tests/edge_classes.rs), and counts the multiplicities, which the theorem does
//! not give.

/// One class `{above, below}` of edges of type `k` and which orientability its
/// outer pairings can have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct EdgeClass {
    /// The smaller sheet count.
    pub a: u32,
    /// The larger sheet count.
    pub b: u32,
    /// Some orientable outer pairing realises it (`a + b ≡ k + 1 mod 2`).
    pub orientable: bool,
    /// Some non-orientable outer pairing realises it (`a + b ≤ k`).
    pub non_orientable: bool,
}

/// Whether the ordered sheet counts `(above, below)` occur for type `k ≥ 1`, and
/// with which orientability: `(orientable, non_orientable)`, or `None`.
pub fn realisable(k: u32, above: u32, below: u32) -> Option<(bool, bool)> {
    let s = above.checked_add(below)?;
    if k == 0 || above == 0 || below == 0 || s > k + 1 {
        return None;
    }
    Some(((k + 1 - s) % 2 == 0, s <= k))
}

/// Every class of type `k ≥ 1` as unordered pairs `a ≤ b` with `a + b ≤ k + 1`, in
/// increasing order: `⌊(k + 1)²/4⌋` of them.
pub fn classes(k: u32) -> Vec<EdgeClass> {
    let mut out = Vec::new();
    for a in 1..=k {
        for b in a..=k + 1 - a {
            if let Some((orientable, non_orientable)) = realisable(k, a, b) {
                out.push(EdgeClass { a, b, orientable, non_orientable });
            }
        }
    }
    out
}

/// The four local moves on a partner array of `2k` points with last point
/// `L = 2k − 1` and its partner `x` (proofs/edge-classes.md, Lemma 2):
/// * `Above`: add the pair `(2k, 2k + 1)`: `a + 1`, `b`, orientability kept;
/// * `Below`: replace `(x, L)` by `(x, 2k + 1), (L, 2k)`: `a`, `b + 1`, kept;
/// * `CrossCap`: replace `(x, L)` by `(x, 2k), (L, 2k + 1)`: `a`, `b`, non-orientable;
/// * `Handle`: replace `(x, L)` by `(x, 2k + 1), (L, 2k + 2), (2k, 2k + 3)`: `a`,
///   `b`, kept, `k + 2`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Move {
    Above,
    Below,
    CrossCap,
    Handle,
}

fn apply(o: &mut Vec<u8>, mv: Move) {
    let q = o.len();
    let (l, x) = (q - 1, o[q - 1] as usize);
    let pairs: &[(usize, usize)] = match mv {
        Move::Above => &[(q, q + 1)],
        Move::Below => &[(x, q + 1), (l, q)],
        Move::CrossCap => &[(x, q), (l, q + 1)],
        Move::Handle => &[(x, q + 1), (l, q + 2), (q, q + 3)],
    };
    o.resize(if mv == Move::Handle { q + 4 } else { q + 2 }, 0);
    for &(u, v) in pairs {
        o[u] = v as u8;
        o[v] = u as u8;
    }
}

/// An outer pairing of type `k` with `above` cycles above and `below` below, of
/// the requested orientability, or `None` when the theorem says there is none (or
/// `2k` exceeds the byte range of partner arrays).
///
/// Construction: `{(0, 1)}` on `k = 1` gives `(1, 1)`; `above − 1` moves `Above`
/// and `below − 1` moves `Below` reach `k = above + below − 1`; the remaining
/// `d = k + 1 − above − below` is made up by `d/2` handles (orientable) or `d`
/// cross-caps (non-orientable). Complexity: O(k).
pub fn representative(k: u32, above: u32, below: u32, orientable: bool) -> Option<Vec<u8>> {
    let (o_ok, no_ok) = realisable(k, above, below)?;
    if (orientable && !o_ok) || (!orientable && !no_ok) || 2 * k as usize > u8::MAX as usize {
        return None;
    }
    let mut o = vec![1u8, 0];
    for _ in 1..above {
        apply(&mut o, Move::Above);
    }
    for _ in 1..below {
        apply(&mut o, Move::Below);
    }
    let d = k + 1 - above - below;
    let (mv, times) = if orientable { (Move::Handle, d / 2) } else { (Move::CrossCap, d) };
    for _ in 0..times {
        apply(&mut o, mv);
    }
    Some(o)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enumerate::edge::edge_orientable;
    use crate::fiber::edge::{inner_above, inner_below};
    use crate::pairing::{count_cycles, for_each_matching};

    /// Brute force over all `(2k − 1)!!` pairings for small `k`: the theorem's sets
    /// are exactly what occurs.
    #[test]
    fn the_theorem_matches_brute_force() {
        for k in 1..=6u32 {
            let (a, b) = (inner_above(k as usize), inner_below(k as usize));
            let mut seen = std::collections::BTreeSet::new();
            for_each_matching(2 * k as usize, |o| {
                seen.insert((count_cycles(&a, o), count_cycles(&b, o), edge_orientable(o)));
            });
            let mut theory = std::collections::BTreeSet::new();
            for x in 1..=k + 1 {
                for y in 1..=k + 1 {
                    if let Some((o, no)) = realisable(k, x, y) {
                        if o {
                            theory.insert((x, y, true));
                        }
                        if no {
                            theory.insert((x, y, false));
                        }
                    }
                }
            }
            assert_eq!(seen, theory, "k = {k}");
        }
    }

    #[test]
    fn representatives_realise_their_class() {
        for k in 1..=40u32 {
            let (a, b) = (inner_above(k as usize), inner_below(k as usize));
            for x in 1..=k + 1 {
                for y in 1..=k + 1 {
                    for orientable in [true, false] {
                        let Some(o) = representative(k, x, y, orientable) else { continue };
                        assert_eq!(o.len(), 2 * k as usize);
                        assert!((0..o.len()).all(|i| o[o[i] as usize] as usize == i && o[i] as usize != i));
                        assert_eq!((count_cycles(&a, &o), count_cycles(&b, &o)), (x, y), "k={k} ({x},{y})");
                        assert_eq!(edge_orientable(&o), orientable);
                    }
                }
            }
        }
    }

    #[test]
    fn class_counts_follow_the_closed_form() {
        // Pairs a <= b with a + b <= k + 1: floor((k + 1)^2 / 4).
        for k in 2..=50u32 {
            assert_eq!(classes(k).len() as u32, (k + 1) * (k + 1) / 4, "k = {k}");
        }
    }
}
