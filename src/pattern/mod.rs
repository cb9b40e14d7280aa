//! Regular-like DTP expressions (thesis §7.3.4, Lemma 7.5; THEORY §4.4 way 2).
//!
//! A [`Pattern`] is a sequence of symbols `v<k>` or `~v<k>` written like
//! `(v0, ~v2, v1)`; variable `v<k>` is bound to a link vertex by `binding[k]`.
//! Several variables may be bound to one vertex.
//!
//! **Match semantics** (pinned down by the three-way test `tests/dtp_three_way.rs`,
//! documented in `docs/PATTERNS.md`): reading the cyclic DTP word in one direction,
//! a match starts at the first pattern symbol and must be completed within the
//! *closed half-turn* that starts there, i.e. before or at that symbol's antipode
//! (`n` places on, inclusive). The later symbols must appear in order as a
//! subsequence; two consecutive pattern symbols that resolve to the same symbol
//! match the same position. Rotation is built in (the match starts wherever its
//! first symbol is); mirror means reading counterclockwise ([`Reading`]).
//!
//! Complexity: one query is a scan of at most `n + 1` positions, `O(n)`, after an
//! `O(n)` [`Matcher::new`] per DTP.

pub mod families;

use std::fmt;
use std::str::FromStr;

use crate::dtp::{Dtp, Symbol};
use crate::error::{Error, Result};

/// One pattern symbol: variable index and bar.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PatSym {
    pub var: usize,
    pub barred: bool,
}

/// A regular-like DTP expression: an ordered subsequence pattern.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Pattern {
    syms: Vec<PatSym>,
}

/// The direction in which the cyclic word is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reading {
    /// Clockwise, as the DTP is written.
    Clockwise,
    /// Counterclockwise: the DTP of the mirrored plane.
    Counterclockwise,
}

impl Pattern {
    /// The pattern's symbols.
    pub fn symbols(&self) -> &[PatSym] {
        &self.syms
    }
    /// One more than the largest variable index: the binding length needed.
    pub fn arity(&self) -> usize {
        self.syms.iter().map(|s| s.var + 1).max().unwrap_or(0)
    }
}

impl FromStr for Pattern {
    type Err = Error;
    /// Parses `(v0, ~v2, v1)`; parentheses and commas are optional.
    fn from_str(s: &str) -> Result<Pattern> {
        let bad = |m: &str| Error::Input(format!("bad pattern '{s}': {m}"));
        let t = s.trim();
        let inner = t
            .strip_prefix('(')
            .and_then(|r| r.strip_suffix(')'))
            .unwrap_or(t);
        let mut syms = Vec::new();
        for tok in inner
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|x| !x.is_empty())
        {
            let (barred, rest) = match tok.strip_prefix('~') {
                Some(r) => (true, r),
                None => (false, tok),
            };
            let var = rest
                .strip_prefix('v')
                .and_then(|k| k.parse::<usize>().ok())
                .ok_or_else(|| bad(&format!("symbol '{tok}' is not v<k> or ~v<k>")))?;
            syms.push(PatSym { var, barred });
        }
        if syms.is_empty() {
            return Err(bad("no symbols"));
        }
        Ok(Pattern { syms })
    }
}

impl fmt::Display for Pattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        for (i, s) in self.syms.iter().enumerate() {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{}v{}", if s.barred { "~" } else { "" }, s.var)?;
        }
        write!(f, ")")
    }
}

/// A DTP prepared for pattern queries: its full cyclic word.
#[derive(Clone, Debug)]
pub struct Matcher<'a> {
    dtp: &'a Dtp,
    word: Vec<Symbol>,
}

impl<'a> Matcher<'a> {
    /// Prepares `d` (`O(n)`).
    pub fn new(d: &'a Dtp) -> Matcher<'a> {
        Matcher {
            dtp: d,
            word: d.word(),
        }
    }

    /// The DTP.
    pub fn dtp(&self) -> &Dtp {
        self.dtp
    }

    /// Whether `p` under `binding` matches reading in direction `r`.
    ///
    /// # Panics
    /// If `binding` is shorter than `p.arity()` or binds a vertex `>= n`.
    pub fn matches_in(&self, p: &Pattern, binding: &[u32], r: Reading) -> bool {
        let n = self.dtp.n();
        let m = 2 * n;
        let resolve = |s: &PatSym| Symbol {
            vertex: binding[s.var],
            barred: s.barred,
        };
        let first = resolve(&p.syms[0]);
        let start = (self.dtp.slot(first.vertex) + if first.barred { n } else { 0 }) % m;
        let mut j = 0;
        // The closed half-turn: offsets 0..=n from the first symbol.
        for k in 0..=n {
            let slot = match r {
                Reading::Clockwise => (start + k) % m,
                Reading::Counterclockwise => (start + m - k) % m,
            };
            let here = self.word[slot];
            while j < p.syms.len() && resolve(&p.syms[j]) == here {
                j += 1;
            }
            if j == p.syms.len() {
                return true;
            }
        }
        false
    }

    /// Whether `p` matches in either reading (rotation and mirror).
    pub fn matches(&self, p: &Pattern, binding: &[u32]) -> bool {
        self.matches_in(p, binding, Reading::Clockwise)
            || self.matches_in(p, binding, Reading::Counterclockwise)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_print_and_simple_matches() {
        let p: Pattern = "(v0, ~v2, v1)".parse().unwrap();
        assert_eq!(p.to_string(), "(v0, ~v2, v1)");
        assert_eq!(p.arity(), 3);
        assert!("(v0, x)".parse::<Pattern>().is_err());
        assert!("()".parse::<Pattern>().is_err());
        // Word v0 ~v2 v1 | ~v0 v2 ~v1: the three rays 120 degrees apart.
        let d: Dtp = "v0 ~v2 v1".parse().unwrap();
        let m = Matcher::new(&d);
        assert!(m.matches_in(&p, &[0, 1, 2], Reading::Clockwise));
        // v1 is not reached within the closed half-turn when reading counterclockwise.
        assert!(!m.matches_in(&p, &[0, 1, 2], Reading::Counterclockwise));
        // A symbol repeated in the pattern matches one position.
        let q: Pattern = "(v0, v0, v1)".parse().unwrap();
        assert!(m.matches(&q, &[0, 1]));
        // The closed half-turn includes the antipode of the first symbol.
        let h: Pattern = "(v0, ~v0)".parse().unwrap();
        assert!(m.matches_in(&h, &[2], Reading::Clockwise));
    }
}
