//! Enumeration of all canonical DTPs on `n` link vertices (thesis §8.2.4, THEORY §4.2).
//!
//! A canonical DTP has `pos[0] = 0` and `pos[1] < n`; the other vertices take the
//! remaining lines through `c` (slot `p` and `p + n` are one line) in any order and
//! either direction on them. Count: `(n-1)! · 2^(n-2)` (`proofs/dtp-count.md`).
//!
//! The order is lexicographic in the position vector `pos[0..n]`, produced by a
//! depth-first search that tries slots in increasing order; every item is visited in
//! `O(1)` amortised time and without allocation (the callback sees one reused [`Dtp`]).

use super::Dtp;

/// Largest `n` the enumeration accepts: `14! · 2^13` still fits in a `u64`, and
/// slots fit in `u16`. Enumerating that many is not practical; the bound only guards
/// the arithmetic.
pub const MAX_VERTICES: usize = 16;

/// `(n-1)! · 2^(n-2)`, the number of canonical DTPs on `n >= 2` vertices, computed
/// from the formula (not by enumeration). `None` on overflow or `n < 2`.
pub fn canonical_count(n: usize) -> Option<u64> {
    if n < 2 {
        return None;
    }
    let mut f: u64 = 1;
    for k in 2..n as u64 {
        f = f.checked_mul(k)?;
    }
    f.checked_mul(1u64.checked_shl((n - 2) as u32)?)
}

/// Calls `f` once for every canonical DTP on `n` vertices, in lexicographic order of
/// positions. The `&Dtp` is a reused buffer: clone it to keep it.
///
/// Complexity: `O((n-1)! 2^(n-2))` callback calls, `O(n)` work per backtracking step.
///
/// # Panics
/// If `n < 2` or `n > MAX_VERTICES` (a caller bug; the CLI validates `n` first).
pub fn for_each_canonical<F: FnMut(&Dtp)>(n: usize, mut f: F) {
    assert!(
        (2..=MAX_VERTICES).contains(&n),
        "DTP enumeration needs 2 <= n <= {MAX_VERTICES}"
    );
    let mut d = Dtp { pos: vec![0; n] };
    let mut used = vec![false; n];
    used[0] = true;
    rec(&mut d, &mut used, 1, &mut f);
}

/// Calls `f` for every canonical DTP whose positions start `0, prefix[0], prefix[1], …`
/// (slots of `v1, v2, …`), in lexicographic order. The prefixes of one length
/// partition the canonical DTPs: this is how the enumeration is split into work items.
///
/// An invalid prefix (a repeated line, `v1` not in the first half) yields nothing.
pub fn for_each_canonical_with_prefix<F: FnMut(&Dtp)>(n: usize, prefix: &[u16], mut f: F) {
    assert!((2..=MAX_VERTICES).contains(&n), "DTP enumeration needs 2 <= n <= {MAX_VERTICES}");
    assert!(prefix.len() < n, "prefix longer than the DTP");
    let mut d = Dtp { pos: vec![0; n] };
    let mut used = vec![false; n];
    used[0] = true;
    for (k, &p) in prefix.iter().enumerate() {
        let line = p as usize % n;
        let top = if k == 0 { n } else { 2 * n };
        if p == 0 || p as usize >= top || used[line] {
            return;
        }
        used[line] = true;
        d.pos[k + 1] = p;
    }
    rec(&mut d, &mut used, 1 + prefix.len(), &mut f);
}

/// The valid prefixes of length `len` (slots of `v1 … v_len`), in lexicographic order.
pub fn prefixes(n: usize, len: usize) -> Vec<Vec<u16>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    let mut used = vec![false; n];
    used[0] = true;
    fn go(n: usize, len: usize, cur: &mut Vec<u16>, used: &mut [bool], out: &mut Vec<Vec<u16>>) {
        if cur.len() == len {
            out.push(cur.clone());
            return;
        }
        let top = if cur.is_empty() { n } else { 2 * n };
        for p in 1..top {
            if used[p % n] {
                continue;
            }
            used[p % n] = true;
            cur.push(p as u16);
            go(n, len, cur, used, out);
            cur.pop();
            used[p % n] = false;
        }
    }
    go(n, len.min(n - 1), &mut cur, &mut used, &mut out);
    out
}

fn rec<F: FnMut(&Dtp)>(d: &mut Dtp, used: &mut [bool], i: usize, f: &mut F) {
    let n = d.pos.len();
    if i == n {
        f(d);
        return;
    }
    // v1 is unbarred in the first half (mirror quotient); the others take any slot.
    let top = if i == 1 { n } else { 2 * n };
    for p in 1..top {
        let line = p % n;
        if used[line] {
            continue;
        }
        used[line] = true;
        d.pos[i] = p as u16;
        rec(d, used, i + 1, f);
        used[line] = false;
    }
}

/// Iterator over the canonical DTPs on `n` vertices in the same lexicographic order as
/// [`for_each_canonical`]. Each item is an owned clone of the internal state (one
/// allocation per item); the state advances in `O(n)` amortised steps.
#[derive(Clone, Debug)]
pub struct CanonicalDtps {
    pos: Vec<u16>,
    used: Vec<bool>,
    started: bool,
    done: bool,
}

impl CanonicalDtps {
    /// Starts the enumeration.
    ///
    /// # Panics
    /// If `n < 2` or `n > MAX_VERTICES`.
    pub fn new(n: usize) -> CanonicalDtps {
        assert!(
            (2..=MAX_VERTICES).contains(&n),
            "DTP enumeration needs 2 <= n <= {MAX_VERTICES}"
        );
        let mut used = vec![false; n];
        used[0] = true;
        CanonicalDtps {
            pos: vec![0; n],
            used,
            started: false,
            done: false,
        }
    }

    fn top(&self, i: usize) -> usize {
        let n = self.pos.len();
        if i == 1 {
            n
        } else {
            2 * n
        }
    }

    /// Sets `pos[i]` to the smallest slot `>= from` on a free line, if any.
    fn take_from(&mut self, i: usize, from: usize) -> bool {
        let n = self.pos.len();
        for p in from..self.top(i) {
            if !self.used[p % n] {
                self.used[p % n] = true;
                self.pos[i] = p as u16;
                return true;
            }
        }
        false
    }

    /// Fills `pos[i..]` with the smallest choices (always possible: free lines remain).
    fn fill(&mut self, i: usize) {
        for j in i..self.pos.len() {
            let ok = self.take_from(j, 1);
            debug_assert!(ok);
        }
    }
}

impl Iterator for CanonicalDtps {
    type Item = Dtp;
    fn next(&mut self) -> Option<Dtp> {
        if self.done {
            return None;
        }
        if !self.started {
            self.started = true;
            self.fill(1);
            return Some(Dtp {
                pos: self.pos.clone(),
            });
        }
        let n = self.pos.len();
        for i in (1..n).rev() {
            let p = self.pos[i] as usize;
            self.used[p % n] = false;
            if self.take_from(i, p + 1) {
                self.fill(i + 1);
                return Some(Dtp {
                    pos: self.pos.clone(),
                });
            }
        }
        self.done = true;
        None
    }
}

/// All canonical DTPs on `n` vertices as a vector, in lexicographic order. Allocates
/// one `Dtp` per item; prefer [`for_each_canonical`] for large `n`.
pub fn all_canonical(n: usize) -> Vec<Dtp> {
    let mut v = Vec::new();
    for_each_canonical(n, |d| v.push(d.clone()));
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn enumeration_is_sorted_canonical_and_complete_small() {
        for n in 2..=6 {
            let all = all_canonical(n);
            assert!(
                all.windows(2).all(|w| w[0] < w[1]),
                "strictly increasing, n = {n}"
            );
            assert!(all.iter().all(Dtp::is_canonical));
            // Independent check: canonicalise every labelled DTP (all position vectors
            // with distinct lines, by brute force over (2n)^n vectors).
            let mut classes = HashSet::new();
            let m = 2 * n;
            let total = m.pow(n as u32);
            for code in 0..total {
                let mut c = code;
                let pos: Vec<u16> = (0..n)
                    .map(|_| {
                        let p = c % m;
                        c /= m;
                        p as u16
                    })
                    .collect();
                if let Ok(d) = Dtp::from_positions(pos) {
                    classes.insert(d.canonical());
                }
            }
            assert_eq!(classes.len(), all.len(), "n = {n}");
            assert_eq!(Some(all.len() as u64), canonical_count(n));
            assert_eq!(
                CanonicalDtps::new(n).collect::<Vec<_>>(),
                all,
                "iterator, n = {n}"
            );
        }
    }
}
