//! The summary table of a catalogue (docs/CATALOG.md, "Tools": `catalog summary`):
//! per kind and site, the classes, how many of them some orientable pairing
//! realises, and the raw configurations they account for.
//!
//! The split form's manifest carries the same counts per shard
//! ([`super::shards::Shard::sites`]), so a split catalogue's summary needs its
//! manifest alone; every load of a shard checks them against its entries.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::model::{Entry, Kind};

/// The classes of one site (kind and parameters) of a catalogue.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SiteCount {
    /// The site's parameters as ids hash them (docs/CATALOG.md, "Ids"): `k, 0` for
    /// edges, `k, m` for crossings, `n, 0` for vertices, `j, 0` for edges of `∂M`,
    /// the labels `a, b` for crossings with them.
    pub a: u32,
    pub b: u32,
    /// Entries (classes) of the site.
    pub classes: u64,
    /// Of them, those some orientable outer pairing realises, and the others.
    pub orientable: u64,
    pub non_orientable_only: u64,
    /// Σ of the entries' multiplicities (orientable and not): the raw
    /// configurations that give an entry of the site.
    pub multiplicity: u64,
}

/// The site counts of `entries` per kind, sorted by kind and parameters
/// (numerically). O(entries).
pub fn site_counts<'a, G: 'a>(entries: impl IntoIterator<Item = &'a Entry<G>>) -> Vec<(Kind, SiteCount)> {
    let mut c = SiteCounter::default();
    entries.into_iter().for_each(|e| c.add(e));
    c.finish()
}

/// [`site_counts`] one entry at a time.
#[derive(Clone, Debug, Default)]
pub struct SiteCounter {
    groups: BTreeMap<(Kind, u32, u32), SiteCount>,
}

impl SiteCounter {
    /// Counts `e`.
    pub fn add<G>(&mut self, e: &Entry<G>) {
        let (a, b) = (e.k.or(e.n).unwrap_or(0), e.m.unwrap_or(0));
        let g = self.groups.entry((e.kind, a, b)).or_insert(SiteCount {
            a,
            b,
            classes: 0,
            orientable: 0,
            non_orientable_only: 0,
            multiplicity: 0,
        });
        g.classes += 1;
        if e.orientable {
            g.orientable += 1;
        } else {
            g.non_orientable_only += 1;
        }
        g.multiplicity += e.multiplicity.orientable + e.multiplicity.non_orientable;
    }

    /// The counts, sorted by kind and parameters.
    pub fn finish(self) -> Vec<(Kind, SiteCount)> {
        self.groups.into_iter().map(|((kind, _, _), c)| (kind, c)).collect()
    }
}
