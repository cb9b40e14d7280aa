//! Dihedral top permutations: the range arrangements of THEORY §4.2.
//!
//! Around `c = F(C)` lie `2n` rays, `r_i` towards `F(v_i)` and its opposite `~r_i`.
//! Read clockwise they form a cyclic word of `2n` symbols in which the symbol `n`
//! places after `x` is `x` with its bar toggled: the *dihedral top permutation*.
//! A [`Dtp`] stores, for every link vertex `i`, the clockwise slot `pos[i]` in
//! `0..2n` of its ray `r_i`; `~r_i` sits at `pos[i] + n (mod 2n)`.
//!
//! Canonical representative (thesis §8.2.4): rotate so that unbarred `v0` is
//! first (`pos[0] = 0`); of the two mirror images keep the one in which `v1` is
//! unbarred in the first half (`pos[1] < n`).

pub mod active;
pub mod enumerate;
pub mod orbit;
pub mod realise;
pub mod sector;

pub use enumerate::{all_canonical, canonical_count, for_each_canonical, CanonicalDtps};
pub use orbit::{orbits, DtpOrbit};
pub use realise::realise;

use std::fmt;
use std::str::FromStr;

use crate::error::{Error, Result};

/// A dihedral top permutation on `n` link vertices.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Dtp {
    pos: Vec<u16>,
}

/// One symbol of a DTP word: a vertex, barred (`~v`) or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Symbol {
    pub vertex: u32,
    pub barred: bool,
}

impl Dtp {
    /// Builds a DTP from clockwise ray slots; slots must be distinct modulo `n`.
    pub fn from_positions(pos: Vec<u16>) -> Result<Dtp> {
        let n = pos.len();
        if n < 2 {
            return Err(Error::Input(format!("a DTP needs at least 2 vertices, got {n}")));
        }
        let mut seen = vec![false; n];
        for (i, &p) in pos.iter().enumerate() {
            if p as usize >= 2 * n {
                return Err(Error::Input(format!("slot {p} of v{i} out of range 0..{}", 2 * n)));
            }
            let line = p as usize % n;
            if seen[line] {
                return Err(Error::Input(format!(
                    "two rays on one line at slot {p} (a vertex image and another's opposite)"
                )));
            }
            seen[line] = true;
        }
        Ok(Dtp { pos })
    }

    /// Number of link vertices `n`.
    pub fn n(&self) -> usize {
        self.pos.len()
    }
    /// Clockwise slot of ray `r_i` in `0..2n`.
    pub fn slot(&self, i: u32) -> usize {
        self.pos[i as usize] as usize
    }
    /// All slots, indexed by vertex.
    pub fn positions(&self) -> &[u16] {
        &self.pos
    }
    /// The full cyclic word of `2n` symbols, starting at slot 0.
    pub fn word(&self) -> Vec<Symbol> {
        let n = self.n();
        let mut w = vec![Symbol { vertex: 0, barred: false }; 2 * n];
        for (i, &p) in self.pos.iter().enumerate() {
            let p = p as usize;
            w[p] = Symbol { vertex: i as u32, barred: false };
            w[(p + n) % (2 * n)] = Symbol { vertex: i as u32, barred: true };
        }
        w
    }
    /// The mirror image (the plane reflected): slot `p` becomes `-p mod 2n`.
    pub fn mirror(&self) -> Dtp {
        let m = 2 * self.n() as u16;
        Dtp { pos: self.pos.iter().map(|&p| (m - p) % m).collect() }
    }
    /// Rotation by `k` slots clockwise.
    pub fn rotate(&self, k: usize) -> Dtp {
        let m = 2 * self.n();
        Dtp { pos: self.pos.iter().map(|&p| ((p as usize + k) % m) as u16).collect() }
    }
    /// The canonical representative of this DTP's rotation-and-mirror class.
    pub fn canonical(&self) -> Dtp {
        let m = 2 * self.n();
        let r = self.rotate(m - self.slot(0));
        if r.slot(1) < self.n() {
            r
        } else {
            r.mirror()
        }
    }
    /// Whether this is the canonical representative.
    pub fn is_canonical(&self) -> bool {
        self.pos[0] == 0 && (self.pos[1] as usize) < self.n()
    }
    /// The DTP after renaming vertex `i` to `perm[i]` (not re-canonicalised).
    pub fn relabel(&self, perm: &[u32]) -> Dtp {
        let mut pos = vec![0u16; self.n()];
        for (i, &p) in self.pos.iter().enumerate() {
            pos[perm[i] as usize] = p;
        }
        Dtp { pos }
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.barred {
            write!(f, "~v{}", self.vertex)
        } else {
            write!(f, "v{}", self.vertex)
        }
    }
}

/// Prints the half word (the first `n` symbols), e.g. `v0 ~v4 ~v5 v1 ~v2 v3`.
impl fmt::Display for Dtp {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let w = self.word();
        for (i, s) in w[..self.n()].iter().enumerate() {
            if i > 0 {
                write!(f, " ")?;
            }
            write!(f, "{s}")?;
        }
        Ok(())
    }
}

impl FromStr for Symbol {
    type Err = Error;
    fn from_str(s: &str) -> Result<Symbol> {
        let (barred, rest) = match s.strip_prefix('~') {
            Some(r) => (true, r),
            None => (false, s),
        };
        let digits = rest.strip_prefix('v').unwrap_or(rest);
        let vertex = digits
            .parse::<u32>()
            .map_err(|_| Error::Input(format!("bad DTP symbol '{s}': expected v<k> or ~v<k>")))?;
        Ok(Symbol { vertex, barred })
    }
}

/// Parses a half word (`n` symbols, each vertex once) or a full word (`2n`
/// symbols, each vertex once barred and once not, antipodal).
impl FromStr for Dtp {
    type Err = Error;
    fn from_str(s: &str) -> Result<Dtp> {
        let syms: Vec<Symbol> = s
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .map(str::parse)
            .collect::<Result<_>>()?;
        let len = syms.len();
        let bad = |m: String| Error::Input(format!("invalid DTP word '{s}': {m}"));
        if len == 0 {
            return Err(bad("empty".into()));
        }
        let half_n = len;
        // A full word has every vertex twice.
        let mut count = std::collections::HashMap::new();
        for sy in &syms {
            *count.entry(sy.vertex).or_insert(0usize) += 1;
        }
        let full = count.values().all(|&c| c == 2);
        let n = if full { len / 2 } else { half_n };
        if !full && count.values().any(|&c| c != 1) {
            return Err(bad("a half word names each vertex once; a full word twice".into()));
        }
        let mut pos = vec![u16::MAX; n];
        for (p, sy) in syms.iter().enumerate() {
            if sy.vertex as usize >= n {
                return Err(bad(format!("vertex v{} but only {n} vertices", sy.vertex)));
            }
            let slot = if sy.barred { (p + n) % (2 * n) } else { p };
            let v = sy.vertex as usize;
            if full {
                if !sy.barred {
                    if pos[v] != u16::MAX {
                        return Err(bad(format!("v{v} unbarred twice")));
                    }
                    pos[v] = slot as u16;
                }
            } else {
                pos[v] = slot as u16;
            }
        }
        if full {
            // Check antipodality: the barred copy must be n places after.
            for (p, sy) in syms.iter().enumerate() {
                if sy.barred && (pos[sy.vertex as usize] as usize + n) % (2 * n) != p {
                    return Err(bad(format!("~v{} is not opposite v{}", sy.vertex, sy.vertex)));
                }
            }
        }
        Dtp::from_positions(pos).map_err(|e| bad(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_print_round_trip() {
        let d: Dtp = "v0 ~v4 ~v5 v1 ~v2 v3".parse().unwrap();
        assert_eq!(d.to_string(), "v0 ~v4 ~v5 v1 ~v2 v3");
        assert!(d.is_canonical());
        let full: Dtp = "v0 ~v4 ~v5 v1 ~v2 v3 ~v0 v4 v5 ~v1 v2 ~v3".parse().unwrap();
        assert_eq!(full, d);
        assert_eq!(d.mirror().canonical(), d);
        assert!("v0 v0 v1".parse::<Dtp>().is_err());
        assert!("v0 x1".parse::<Dtp>().is_err());
    }
}
