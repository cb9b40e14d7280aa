//! Schema-1 catalogue files (catalogue v1), which predate the singular mark
//! (THEORY §4.5): their Jacobi regions hold a node count only, so one v1 class can
//! be several v2 classes that differ in which node is singular.
//!
//! They load for inspection (`catalog summary`) and migration: [`id_map`] sends
//! every v1 id to the ids of the current catalogue whose graphs, with the marks
//! ignored, are the v1 graph (`catalog/v2/from-v1.json`). Lookups, `classify`
//! and `verify` need schema 2.

use std::collections::{BTreeMap, HashMap};

use serde::{Deserialize, Serialize};

use super::model::{Catalogue, GraphForm, Kind, Site};
use crate::signature::{unmarked_canonical_form, JacobiRegion, RawSignature, RegularRegion};

/// A Jacobi region of schema 1: label and node count, no mark.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct V1Region {
    pub label: u8,
    pub nodes: u32,
}

/// A schema-1 signature graph.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct V1Graph {
    pub regular: Vec<RegularRegion>,
    pub jacobi: Vec<V1Region>,
}

/// A schema-1 catalogue file.
pub type V1Catalogue = Catalogue<V1Graph>;

impl V1Graph {
    /// The graph as a current one with every mark 0. Schema 1 records no mark,
    /// and every use here goes through [`unmarked_canonical_form`] (or the node
    /// range check), which ignores the marks.
    pub fn as_unmarked(&self) -> RawSignature {
        RawSignature {
            regular: self.regular.clone(),
            jacobi: self.jacobi.iter().map(|j| JacobiRegion { label: j.label, nodes: j.nodes, singular: 0 }).collect(),
        }
    }
}

impl GraphForm for V1Graph {
    fn check(&self) -> Result<(), String> {
        self.as_unmarked().validate()
    }
    /// Schema 1's text form: `J<label>:<nodes>` with no mark.
    fn text(&self) -> String {
        let t = self.as_unmarked().to_text();
        t.split(' ').map(|tok| tok.split_once('@').map_or(tok, |(a, _)| a)).collect::<Vec<_>>().join(" ")
    }
    fn check_marked(&self, _text: &str) -> Result<(), String> {
        Err("schema 1 has no boundary kinds".into())
    }
}

/// One v1 entry and the current entries it splits into.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Migration {
    /// The v1 id.
    pub v1: String,
    /// Ids of the current entries of the same kind and parameters whose graphs,
    /// marks ignored, are the v1 graph; sorted.
    pub ids: Vec<String>,
}

/// Maps every entry of `old` to the entries of `new` it became, in `old`'s
/// order. An empty list means the class vanished, which a correct pair of
/// catalogues over the same bounds never shows (the mark only refines classes).
///
/// Complexity: one unmarked canonical form per entry of either file.
pub fn id_map(old: &V1Catalogue, new: &Catalogue) -> Vec<Migration> {
    let key = |kind: Kind, k: Option<u32>, m: Option<u32>, n: Option<u32>, g: RawSignature| (kind, k, m, n, g);
    let mut by_key: HashMap<_, Vec<String>> = HashMap::new();
    for e in &new.entries {
        by_key
            .entry(key(e.kind, e.k, e.m, e.n, unmarked_canonical_form(&e.signature.graph)))
            .or_default()
            .push(e.id.clone());
    }
    old.entries
        .iter()
        .map(|e| {
            let g = unmarked_canonical_form(&e.signature.graph.as_unmarked());
            let mut ids = by_key.get(&key(e.kind, e.k, e.m, e.n, g)).cloned().unwrap_or_default();
            ids.sort();
            Migration { v1: e.id.clone(), ids }
        })
        .collect()
}

/// How many v1 classes split into how many v2 classes: `parts → v1 classes`.
pub fn split_histogram(map: &[Migration]) -> BTreeMap<usize, usize> {
    let mut h = BTreeMap::new();
    for m in map {
        *h.entry(m.ids.len()).or_default() += 1;
    }
    h
}

/// The published id map (`catalog/v2/from-v1.json`).
#[derive(Clone, Debug, Serialize)]
pub struct MigrationFile {
    /// What the file is.
    pub about: String,
    /// Content hashes of the two catalogues.
    pub v1_sha256: String,
    pub v2_sha256: String,
    /// Number of v1 classes that split into `parts` v2 classes: `{parts: count}`.
    pub splits: BTreeMap<usize, usize>,
    pub map: Vec<Migration>,
}

impl MigrationFile {
    /// The file for `map` between `old` and `new`.
    pub fn new(old: &V1Catalogue, new: &Catalogue, map: Vec<Migration>) -> MigrationFile {
        MigrationFile {
            about: "every schema-1 (v1) entry id and the schema-2 entry ids of the same kind and parameters whose signature graphs, singular marks ignored, are its graph; a v1 class with several v2 ids merged neighbourhoods that differ only in which node of a Jacobi region is singular".into(),
            v1_sha256: old.content_sha256.clone(),
            v2_sha256: new.content_sha256.clone(),
            splits: split_histogram(&map),
            map,
        }
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("the id map serialises");
        s.push('\n');
        s
    }
}

/// Classes per site and Jacobi type in both catalogues: `(site, Jacobi type) →
/// (v1 classes, v2 classes)`, for the table of what the mark changed.
pub fn class_counts(old: &V1Catalogue, new: &Catalogue) -> BTreeMap<(Site, String), (usize, usize)> {
    let mut t: BTreeMap<(Site, String), (usize, usize)> = BTreeMap::new();
    for e in &old.entries {
        t.entry((e.site(), e.jacobi_type.clone())).or_default().0 += 1;
    }
    for e in &new.entries {
        t.entry((e.site(), e.jacobi_type.clone())).or_default().1 += 1;
    }
    t
}
