//! Streaming class counts: one record per canonical signature graph.

use std::collections::HashMap;

use crate::signature::RawSignature;
use super::fxhash::FxBuild;

/// How many raw configurations produce one class, split by whether their outer
/// pairing is orientable (THEORY §2, §4.5), plus one representative input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClassCount {
    /// Raw configurations with an orientable outer pairing.
    pub orientable: u64,
    /// Raw configurations with a non-orientable outer pairing.
    pub non_orientable: u64,
    /// The smallest representative seen (`Ord` on [`Example`]), for determinism.
    pub example: Example,
}

/// A representative raw configuration, as text fields that identify it.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Example {
    /// Domain arrangement: for a vertex the sphere's triangles; for edges empty.
    pub domain: String,
    /// Range arrangement: the DTP half word (vertices), or empty.
    pub range: String,
    /// The outer pairing as pairs of exit-point indices.
    pub pairing: Vec<[u8; 2]>,
}

/// Pairs of a partner array, each once, `x < partner[x]`.
pub fn pairs_of(partner: &[u8]) -> Vec<[u8; 2]> {
    (0..partner.len()).filter(|&x| (x as u8) < partner[x]).map(|x| [x as u8, partner[x]]).collect()
}

/// Class counts keyed by canonical signature graph.
#[derive(Clone, Debug, Default)]
pub struct Tally {
    /// Canonical signature → counts.
    pub classes: HashMap<RawSignature, ClassCount, FxBuild>,
    /// Memo: raw signature as computed → canonical form.
    cache: HashMap<RawSignature, RawSignature, FxBuild>,
}

impl Tally {
    /// An empty tally.
    pub fn new() -> Tally {
        Tally::default()
    }

    /// Adds `weight` raw configurations with signature `raw`.
    pub fn add(&mut self, raw: RawSignature, weight: u64, orientable: bool, example: impl FnOnce() -> Example) {
        let canon = match self.cache.get(&raw) {
            Some(c) => c.clone(),
            None => {
                let c = raw.canonical();
                self.cache.insert(raw, c.clone());
                c
            }
        };
        self.add_canonical(canon, weight, orientable, example);
    }

    /// Adds `weight` raw configurations whose signature is already canonical.
    pub fn add_canonical(
        &mut self,
        canon: RawSignature,
        weight: u64,
        orientable: bool,
        example: impl FnOnce() -> Example,
    ) {
        match self.classes.get_mut(&canon) {
            Some(entry) => {
                if orientable {
                    entry.orientable += weight;
                } else {
                    entry.non_orientable += weight;
                }
                let ex = example();
                if ex < entry.example {
                    entry.example = ex;
                }
            }
            None => {
                let (o, no) = if orientable { (weight, 0) } else { (0, weight) };
                self.classes.insert(canon, ClassCount { orientable: o, non_orientable: no, example: example() });
            }
        }
    }

    /// Adds counts for a canonical class; the example `(domain, range, pairing)` is
    /// materialised only when it is smaller than the one kept.
    pub fn add_counts(&mut self, canon: RawSignature, o: u64, no: u64, domain: &str, range: &str, pairing: &[u8]) {
        let pairs = pairs_of(pairing);
        let smaller = |e: &Example| (domain, range, &pairs) < (e.domain.as_str(), e.range.as_str(), &e.pairing);
        match self.classes.get_mut(&canon) {
            Some(entry) => {
                entry.orientable += o;
                entry.non_orientable += no;
                if smaller(&entry.example) {
                    entry.example = Example { domain: domain.into(), range: range.into(), pairing: pairs };
                }
            }
            None => {
                let example = Example { domain: domain.into(), range: range.into(), pairing: pairs };
                self.classes.insert(canon, ClassCount { orientable: o, non_orientable: no, example });
            }
        }
    }

    /// Merges another tally into this one.
    pub fn merge(&mut self, other: Tally) {
        for (k, v) in other.classes {
            match self.classes.get_mut(&k) {
                Some(e) => {
                    e.orientable += v.orientable;
                    e.non_orientable += v.non_orientable;
                    if v.example < e.example {
                        e.example = v.example;
                    }
                }
                None => {
                    self.classes.insert(k, v);
                }
            }
        }
    }

    /// Total weight of all classes.
    pub fn total(&self) -> u64 {
        self.classes.values().map(|c| c.orientable + c.non_orientable).sum()
    }

    /// Classes sorted by canonical signature (deterministic order).
    pub fn sorted(&self) -> Vec<(&RawSignature, &ClassCount)> {
        let mut v: Vec<_> = self.classes.iter().collect();
        v.sort_by(|a, b| a.0.cmp(b.0));
        v
    }
}
