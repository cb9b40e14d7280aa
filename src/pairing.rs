//! Exit-point pairings: perfect matchings, their symmetry groups and orbits
//! (thesis §8.1.1, §8.2.2; THEORY §2, §3, §6).
//!
//! A matching on `2p` points is stored as a *partner array*: `partner[x] = y` and
//! `partner[y] = x`. There are `(2p − 1)!!` of them. Symmetry groups are given as
//! explicit lists of point permutations (they are small: at most a few hundred).

/// `(2p − 1)!! = 1 · 3 · 5 ⋯ (2p − 1)`, the number of perfect matchings on `2p` points.
pub fn matchings_count(points: usize) -> u64 {
    assert!(points % 2 == 0, "perfect matchings need an even number of points");
    (1..points as u64).step_by(2).product()
}

/// Calls `f` on every perfect matching of `points` points (an even number), in
/// lexicographic order of partner arrays.
///
/// Complexity: O((2p − 1)!!) calls, O(1) amortised work between them.
pub fn for_each_matching(points: usize, mut f: impl FnMut(&[u8])) {
    assert!(points % 2 == 0 && points < 255);
    pair_from_first_free(&mut vec![u8::MAX; points], false, &mut f);
}

/// The common recursion of [`for_each_matching`] and [`for_each_partial_matching`]:
/// the first unmatched point goes to the boundary (its own partner, when
/// `to_boundary`) and then to every later unmatched point, in that order, which
/// makes the arrays come in lexicographic order.
fn pair_from_first_free(partner: &mut [u8], to_boundary: bool, f: &mut impl FnMut(&[u8])) {
    let Some(x) = partner.iter().position(|&p| p == u8::MAX) else {
        f(partner);
        return;
    };
    if to_boundary {
        partner[x] = x as u8;
        pair_from_first_free(partner, to_boundary, f);
    }
    for y in x + 1..partner.len() {
        if partner[y] == u8::MAX {
            partner[x] = y as u8;
            partner[y] = x as u8;
            pair_from_first_free(partner, to_boundary, f);
            partner[y] = u8::MAX;
        }
    }
    partner[x] = u8::MAX;
}

/// Number of partial pairings of `points` exit points, each matched to another or
/// to the boundary `B` (THEORY §9.1; proofs/boundary.md, Lemma B1): the involutions
/// of `points` elements, `T(n) = T(n−1) + (n−1)·T(n−2)`, which is
/// `Σ_j C(n, 2j)·(2j−1)!!`. `None` past `u64`.
pub fn partial_matchings_count(points: usize) -> Option<u64> {
    let (mut before, mut t) = (1u64, 1u64);
    for n in 2..=points as u64 {
        let next = t.checked_add((n - 1).checked_mul(before)?)?;
        before = t;
        t = next;
    }
    Some(t)
}

/// Calls `f` with every partial pairing of `points` exit points as a partner
/// array in which a point matched to the boundary `B` is its own partner — the
/// pairing as an involution (proofs/boundary.md, Lemma B1). Lexicographic order of
/// the arrays; perfect matchings ([`for_each_matching`]) are those without fixed
/// points.
pub fn for_each_partial_matching(points: usize, mut f: impl FnMut(&[u8])) {
    assert!(points < 255);
    pair_from_first_free(&mut vec![u8::MAX; points], true, &mut f);
}

/// The dihedral group of order `2q` acting on `q` points in circular order
/// (rotations first, then reflections), as distinct permutations `g[x]`.
pub fn dihedral(q: usize) -> Vec<Vec<u8>> {
    let mut g: Vec<Vec<u8>> = Vec::with_capacity(2 * q);
    for r in 0..q {
        g.push((0..q).map(|x| ((x + r) % q) as u8).collect());
    }
    for r in 0..q {
        g.push((0..q).map(|x| ((r + q - x) % q) as u8).collect());
    }
    // For q <= 2 reflections coincide with rotations: keep each permutation once.
    let mut seen = std::collections::HashSet::new();
    g.retain(|p| seen.insert(p.clone()));
    g
}

/// The image `g(O)` of a matching under a point permutation.
pub fn apply(g: &[u8], partner: &[u8], out: &mut [u8]) {
    for x in 0..partner.len() {
        out[g[x] as usize] = g[partner[x] as usize];
    }
}

/// Calls `f(rep, orbit_size)` once per orbit of `group` on perfect matchings of
/// `points` points; `rep` is the lexicographically smallest matching of its orbit.
///
/// `group` must be a group (closed, with identity). The orbit–stabiliser sum
/// `Σ orbit_size` equals [`matchings_count`] (THEORY §6).
/// Complexity: O((2p − 1)!! · |G| · p).
pub fn for_each_matching_orbit(points: usize, group: &[Vec<u8>], f: impl FnMut(&[u8], u64)) {
    orbits_of(points, false, group, f);
}

/// Calls `f(rep, orbit_size)` for every perfect (or, with `partial`, partial)
/// pairing that is the smallest of its orbit under `group`: the orbit reduction
/// shared by both kinds.
fn orbits_of(points: usize, partial: bool, group: &[Vec<u8>], mut f: impl FnMut(&[u8], u64)) {
    assert!(points < 255 && (partial || points % 2 == 0));
    let mut img = vec![0u8; points];
    pair_from_first_free(&mut vec![u8::MAX; points], partial, &mut |o: &[u8]| {
        let mut stab = 0u64;
        for g in group {
            apply(g, o, &mut img);
            match img.as_slice().cmp(o) {
                std::cmp::Ordering::Less => return,
                std::cmp::Ordering::Equal => stab += 1,
                std::cmp::Ordering::Greater => {}
            }
        }
        f(o, group.len() as u64 / stab);
    });
}

/// Calls `f(rep, orbit_size)` once per orbit of `group` on the partial pairings
/// of `points` exit points (involutions, a point sent to `B` its own partner;
/// proofs/boundary.md, Lemma B1); `rep` is the lexicographically smallest array
/// of its orbit. A permutation maps a fixed point to a fixed point ([`apply`]
/// gives `out[g[x]] = g[x]`), so the group acts on partial pairings and the
/// orbit–stabiliser sum `Σ orbit_size` equals [`partial_matchings_count`]
/// (proofs/boundary.md, Lemma B4). Complexity: O(T(points) · |G| · points).
pub fn for_each_partial_matching_orbit(points: usize, group: &[Vec<u8>], f: impl FnMut(&[u8], u64)) {
    orbits_of(points, true, group, f);
}

/// Number of cycles of the union of two perfect matchings on the same points
/// (each cycle alternates between them; a shared pair is a 2-cycle).
pub fn count_cycles(m1: &[u8], m2: &[u8]) -> u32 {
    let mut seen = vec![false; m1.len()];
    let mut cycles = 0;
    for s in 0..m1.len() {
        if seen[s] {
            continue;
        }
        cycles += 1;
        let mut x = s;
        loop {
            seen[x] = true;
            let y = m1[x] as usize;
            seen[y] = true;
            x = m2[y] as usize;
            if x == s {
                break;
            }
        }
    }
    cycles
}

/// The components of `inner ∪ o` on the same points, where each of `inner` and
/// `o` is an involution whose fixed points are ends on `∂M` (`inner`: an inner arc
/// ending on a boundary triangle of the star; `o`: an outer arc running into the
/// boundary; proofs/boundary.md, Lemma B1 and "Boundary edges"). Every point has
/// at most one edge of each kind, so a component is a cycle (a circle) or a path
/// whose two ends are fixed points (an arc). Returns the component of every point,
/// numbered in order of their smallest points, and per component whether it is an
/// arc. O(points).
pub fn open_components(inner: &[u8], o: &[u8]) -> (Vec<u32>, Vec<bool>) {
    let n = o.len();
    debug_assert_eq!(inner.len(), n);
    let mut comp = vec![u32::MAX; n];
    let mut arc = Vec::new();
    for s in 0..n {
        if comp[s] != u32::MAX {
            continue;
        }
        let c = arc.len() as u32;
        let mut is_arc = false;
        // Walk both ways from `s`: first along `inner`, then along `o`.
        for first_inner in [true, false] {
            let mut x = s;
            let mut use_inner = first_inner;
            loop {
                comp[x] = c;
                let y = if use_inner { inner[x] } else { o[x] } as usize;
                if y == x {
                    is_arc = true;
                    break;
                }
                if y == s {
                    break;
                }
                x = y;
                use_inner = !use_inner;
            }
            if !is_arc {
                // A cycle is walked whole from one side.
                break;
            }
        }
        arc.push(is_arc);
    }
    (comp, arc)
}

/// Whether every pair of `partner` joins points of opposite `sign`: the outer
/// pairing is compatible with an orientation of the fiber (THEORY §2, §4.5).
pub fn joins_opposite(partner: &[u8], sign: impl Fn(usize) -> bool) -> bool {
    (0..partner.len()).all(|x| sign(x) != sign(partner[x] as usize))
}

/// Composes permutations: `(a ∘ b)[x] = a[b[x]]`.
pub fn compose(a: &[u8], b: &[u8]) -> Vec<u8> {
    b.iter().map(|&x| a[x as usize]).collect()
}

/// Closes a set of generators into the full group (breadth-first products).
pub fn close_group(points: usize, gens: &[Vec<u8>]) -> Vec<Vec<u8>> {
    let id: Vec<u8> = (0..points as u8).collect();
    let mut all = vec![id.clone()];
    let mut seen = std::collections::HashSet::new();
    seen.insert(id);
    let mut k = 0;
    while k < all.len() {
        for g in gens {
            let h = compose(g, &all[k]);
            if seen.insert(h.clone()) {
                all.push(h);
            }
        }
        k += 1;
    }
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_match_double_factorials() {
        for p in 0..6 {
            let mut c = 0u64;
            for_each_matching(2 * p, |_| c += 1);
            assert_eq!(c, matchings_count(2 * p));
        }
        assert_eq!(matchings_count(20), 654_729_075);
    }

    #[test]
    fn orbit_stabiliser_sums_match() {
        for q in [2usize, 4, 6, 8, 10] {
            let g = dihedral(q);
            assert_eq!(close_group(q, &g).len(), if q == 2 { 2 } else { 2 * q });
            let (mut orbits, mut total) = (0u64, 0u64);
            for_each_matching_orbit(q, &g, |_, s| {
                orbits += 1;
                total += s;
            });
            assert_eq!(total, matchings_count(q));
            // Burnside: orbits = average number of fixed matchings.
            let mut fixed = 0u64;
            let mut img = vec![0u8; q];
            for gg in &g {
                for_each_matching(q, |o| {
                    apply(gg, o, &mut img);
                    if img == o {
                        fixed += 1;
                    }
                });
            }
            let order = close_group(q, &g).len() as u64;
            assert_eq!(fixed % order, 0);
            assert_eq!(orbits, fixed / order);
        }
    }

    #[test]
    fn cycles_of_two_matchings() {
        let a = [1u8, 0, 3, 2];
        let b = [3u8, 2, 1, 0];
        assert_eq!(count_cycles(&a, &a), 2);
        assert_eq!(count_cycles(&a, &b), 1);
    }
}
