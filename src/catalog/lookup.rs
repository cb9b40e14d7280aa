//! Looking neighbourhoods up in a catalogue: "which entry is this?" — the one
//! catalogue index of `lookup`, `classify`, `verify` and `witness`.
//!
//! [`Index`] loads a catalogue once and hashes every entry's canonical signature
//! graph, per [`Site`] and across sites. A query is a signature graph (any
//! labelling: it is canonicalised), or the raw input that produces one: a vertex
//! star `(sphere, DTP, outer pairing)` or an edge `(k, outer pairing)`. One class
//! can be several entries — once per vertex degree, and as an edge entry next to
//! the vertex entries `equivalent_to` it — so class queries return all of them, in
//! catalogue order. [`Index::place`] answers for a neighbourhood of a given site:
//! its entry, or — beyond the catalogue's bounds — the entries of the same class
//! at other sites, or that the class is new.
//!
//! Complexity: a query costs one canonical form (small: the graphs have a few dozen
//! nodes) plus one hash lookup; docs/PERFORMANCE.md has measured times.

use std::collections::HashMap;
use std::path::Path;

use super::model::{Catalogue, Entry, Kind, Site};
use crate::dtp::Dtp;
use crate::error::{Error, Result};
use crate::predict::{predict, LocalData};
use crate::signature::{MarkedSignature, RawSignature};
use crate::sphere::Sphere;

/// A loaded catalogue with hash indexes on ids, on canonical signatures, and on
/// (site, canonical signature).
#[derive(Clone, Debug)]
pub struct Index {
    cat: Catalogue,
    by_signature: HashMap<RawSignature, Vec<usize>>,
    by_site: HashMap<(Site, RawSignature), usize>,
    by_id: HashMap<String, usize>,
    /// The boundary kinds' entries by canonical marked text, across sites and per
    /// site (kept apart from the unmarked indexes: a marked class is not the
    /// closed class of its graph without marks, proofs/boundary.md, Decided (a)).
    by_marked: HashMap<String, Vec<usize>>,
    by_marked_site: HashMap<(Site, String), usize>,
}

/// Where a neighbourhood of a given site stands in the catalogue.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Placement<'a> {
    /// The entry of its site and class.
    Entry(&'a Entry),
    /// Beyond the bounds, but its class is an entry at other sites (degrees or
    /// kinds): the class id and those entries.
    KnownClass { class: &'a str, entries: Vec<&'a Entry> },
    /// Beyond the bounds, and its class is in no entry.
    New,
    /// Within the bounds but no entry: a completeness failure.
    Missing,
    /// An edge beyond the catalogue's edge degree whose class the edge-class
    /// theorem gives ([`Index::theorem_edge_entry`]).
    Theorem(Box<Entry>),
}

impl Index {
    /// Indexes `cat`. Complexity: O(entries).
    pub fn new(cat: Catalogue) -> Index {
        let mut by_signature: HashMap<RawSignature, Vec<usize>> = HashMap::new();
        let mut by_site = HashMap::new();
        let mut by_id = HashMap::new();
        let mut by_marked: HashMap<String, Vec<usize>> = HashMap::new();
        let mut by_marked_site = HashMap::new();
        for (i, e) in cat.entries.iter().enumerate() {
            by_id.insert(e.id.clone(), i);
            if e.kind.is_marked() {
                by_marked.entry(e.signature.text.clone()).or_default().push(i);
                by_marked_site.insert((e.site(), e.signature.text.clone()), i);
                continue;
            }
            by_signature
                .entry(e.signature.graph.clone())
                .or_default()
                .push(i);
            by_site.insert((e.site(), e.signature.graph.clone()), i);
        }
        Index { cat, by_signature, by_site, by_id, by_marked, by_marked_site }
    }

    /// Where a neighbourhood of a marked kind at `site` (an interior edge,
    /// crossing or vertex whose outer fiber reaches `∂M`, or a vertex, edge or
    /// crossing of `∂M`; [`Kind::is_marked`](super::Kind::is_marked)) with canonical marked
    /// signature text `canon` ([`MarkedSignature::to_text`] of
    /// [`MarkedSignature::canonical`]) stands: as [`Index::place`], the class
    /// being the marked one.
    pub fn place_marked(&self, site: &Site, canon: &str) -> Placement<'_> {
        if let Some(&i) = self.by_marked_site.get(&(*site, canon.to_string())) {
            return Placement::Entry(&self.cat.entries[i]);
        }
        if self.cat.bounds.contains(site) {
            return Placement::Missing;
        }
        let entries = self.by_marked_canonical(canon);
        match entries.first() {
            Some(e) => Placement::KnownClass { class: &e.class, entries },
            None => Placement::New,
        }
    }

    /// Boundary entries whose canonical marked text is `canon`.
    pub fn by_marked_canonical(&self, canon: &str) -> Vec<&Entry> {
        self.by_marked.get(canon).map(|v| v.iter().map(|&i| &self.cat.entries[i]).collect()).unwrap_or_default()
    }

    /// Boundary entries for a marked signature text in any labelling
    /// ([`MarkedSignature::from_text`], then canonicalised).
    pub fn by_marked_text(&self, text: &str) -> Result<Vec<&Entry>> {
        let sig = MarkedSignature::from_text(text)
            .and_then(|s| s.canonical())
            .map_err(|e| Error::Input(format!("marked signature '{text}': {e}")))?;
        Ok(self.by_marked_canonical(&sig.to_text()))
    }

    /// Loads (with all of [`super::load`]'s checks) and indexes a catalogue file.
    pub fn load(path: &Path) -> Result<Index> {
        Ok(Index::new(super::load(path)?))
    }

    /// Loads only the shards `want(kind, vertex degree)` selects of a split
    /// catalogue (a manifest or its folder, [`super::shards`]); any other file is
    /// loaded whole. An index of some shards answers queries about their entries
    /// only: [`Index::place`] needs the whole catalogue.
    pub fn load_selected(path: &Path, want: &dyn Fn(super::Kind, Option<u32>) -> bool) -> Result<Index> {
        let manifest = path.is_dir()
            || std::fs::read(path).map(|b| super::shards::is_manifest(&b)).unwrap_or(false);
        if manifest {
            Ok(Index::new(super::shards::load(path, want)?.0))
        } else {
            Index::load(path)
        }
    }

    /// Loads what a census of a mesh whose vertex degrees (link sizes) are
    /// `degrees` needs of a split catalogue: every shard of the edge and crossing
    /// kinds, and the shards of the vertex kinds at those degrees only (the other
    /// degrees cannot hold a vertex of the mesh's; docs/CATALOG.md, "Split form");
    /// any other file whole. The second value says whether that was all of it.
    /// [`Index::place`] and [`Index::place_marked`] answer within the bounds as
    /// with the whole catalogue; their beyond-the-bounds answers (`KnownClass`,
    /// `New`) look at the loaded entries only.
    pub fn load_for_degrees(path: &Path, degrees: &std::collections::BTreeSet<u32>) -> Result<(Index, bool)> {
        let want = |kind: super::Kind, degree: Option<u32>| {
            !super::shards::per_degree(kind) || degree.is_some_and(|d| degrees.contains(&d))
        };
        if !is_split(path) {
            return Ok((Index::load(path)?, true));
        }
        let (cat, complete) = super::shards::load(path, &want)?;
        Ok((Index::new(cat), complete))
    }

    /// Of a split catalogue the shards `want` accepts (by kind and vertex degree;
    /// a single file is loaded whole).
    pub fn load_shards(path: &Path, want: &dyn Fn(super::Kind, Option<u32>) -> bool) -> Result<Index> {
        if !is_split(path) {
            return Index::load(path);
        }
        Ok(Index::new(super::shards::load(path, want)?.0))
    }

    /// Where a neighbourhood of `site` with canonical signature `canon` stands.
    pub fn place(&self, site: &Site, canon: &RawSignature) -> Placement<'_> {
        if let Some(&i) = self.by_site.get(&(*site, canon.clone())) {
            return Placement::Entry(&self.cat.entries[i]);
        }
        if self.cat.bounds.contains(site) {
            return Placement::Missing;
        }
        if let Site::Edge { k } = *site {
            if let Some(e) = self.theorem_edge_entry(k, canon) {
                return Placement::Theorem(Box::new(e));
            }
        }
        let entries = self.by_canonical(canon);
        match entries.first() {
            Some(e) => Placement::KnownClass { class: &e.class, entries },
            None => Placement::New,
        }
    }

    /// The catalogue.
    pub fn catalogue(&self) -> &Catalogue {
        &self.cat
    }

    /// The entry with this id.
    pub fn entry(&self, id: &str) -> Option<&Entry> {
        self.by_id.get(id).map(|&i| &self.cat.entries[i])
    }

    /// Entries whose canonical signature is `canon` (which must be canonical).
    pub fn by_canonical(&self, canon: &RawSignature) -> Vec<&Entry> {
        self.by_signature
            .get(canon)
            .map(|v| v.iter().map(|&i| &self.cat.entries[i]).collect())
            .unwrap_or_default()
    }

    /// Entries whose signature graph is equivalent to `sig` (any labelling).
    pub fn by_signature(&self, sig: &RawSignature) -> Vec<&Entry> {
        self.by_canonical(&sig.canonical())
    }

    /// Entries for the signature text of [`RawSignature::to_text`], or of
    /// [`MarkedSignature::to_text`] when it marks an arc (`*`).
    pub fn by_text(&self, text: &str) -> Result<Vec<&Entry>> {
        // A `*` marks an arc: the marked text of a boundary kind.
        if text.contains('*') {
            return self.by_marked_text(text);
        }
        let sig = RawSignature::from_text(text)
            .map_err(|e| Error::Input(format!("signature '{text}': {e}")))?;
        Ok(self.by_signature(&sig))
    }

    /// Entries for a vertex star; see [`vertex_signature`]. A vertex without Jacobi
    /// edges (a regular point) is in no entry.
    pub fn by_vertex(&self, sphere: &str, dtp: &str, pairing: &str) -> Result<Vec<&Entry>> {
        Ok(match vertex_signature(sphere, dtp, pairing)? {
            Some(sig) => self.by_signature(&sig),
            None => Vec::new(),
        })
    }

    /// The entry of an edge of type `k ≥ 2` whose canonical signature is `canon`,
    /// built from the edge-class theorem (`enumerate::edge_classes`,
    /// proofs/edge-classes.md) rather than read from the file: its id, name, class
    /// and transitions are those an enumeration would give; its representative is
    /// the theorem's construction and its multiplicities are not counted (0, 0).
    /// `None` when `canon` is no edge class of type `k`.
    pub fn theorem_edge_entry(&self, k: u32, canon: &RawSignature) -> Option<Entry> {
        theorem_edge_entry(k, canon, &|g| self.by_canonical(g).into_iter().map(|e| e.id.clone()).collect())
    }

    /// Every edge class of type `k ≥ 2` by the theorem, as entries (see
    /// [`Index::theorem_edge_entry`]).
    pub fn theorem_edge_entries(&self, k: u32) -> Vec<Entry> {
        if !(2..=THEOREM_MAX_K).contains(&k) {
            return Vec::new();
        }
        crate::enumerate::edge_classes::classes(k)
            .into_iter()
            .filter_map(|c| self.theorem_edge_entry(k, &edge_class_signature(k, c.a, c.b)))
            .collect()
    }

    /// Entries for an edge of type `k` with outer pairing `pairing` (every class of
    /// the type without one), as `reebcat lookup --edge` answers: from the file
    /// within its edge degree, from the edge-class theorem beyond it
    /// ([`Index::theorem_edge_entry`]). An input error beyond [`THEOREM_MAX_K`].
    pub fn edge_entries(&self, k: u32, pairing: Option<&str>) -> Result<Vec<Entry>> {
        if 2 * k <= self.catalogue().bounds.edge_degree {
            return Ok(match pairing {
                Some(p) => self.by_edge(k, p)?,
                None => self.edge_type_entries(k),
            }
            .into_iter()
            .cloned()
            .collect());
        }
        if k > THEOREM_MAX_K {
            return Err(Error::Input(format!("edge type {k}: the edge-class theorem is answered up to type {THEOREM_MAX_K}")));
        }
        Ok(match pairing {
            Some(p) => match edge_signature_of(k, p)? {
                Some(sig) => self.theorem_edge_entry(k, &sig.canonical()).into_iter().collect(),
                None => Vec::new(),
            },
            None => self.theorem_edge_entries(k),
        })
    }

    /// The file's edge entries of type `k` (every class of the type), in catalogue
    /// order: what `lookup --edge K` lists without a pairing (it refused the empty
    /// pairing for `k > 0` before; issue 26 item 3).
    pub fn edge_type_entries(&self, k: u32) -> Vec<&Entry> {
        self.catalogue().entries.iter().filter(|e| e.kind == Kind::Edge && e.k == Some(k)).collect()
    }

    /// Entries for an edge of type `k`; see [`edge_signature_of`].
    pub fn by_edge(&self, k: u32, pairing: &str) -> Result<Vec<&Entry>> {
        Ok(match edge_signature_of(k, pairing)? {
            Some(sig) => self.by_signature(&sig),
            None => Vec::new(),
        })
    }
}

/// Largest edge type the theorem answers for: partner arrays and labels are bytes.
pub const THEOREM_MAX_K: u32 = 127;

/// The canonical signature of the edge class `{above, below}` of type `k`.
fn edge_class_signature(k: u32, above: u32, below: u32) -> RawSignature {
    crate::enumerate::edge::edge_signature(k as u8, above, below).canonical()
}

/// [`Index::theorem_edge_entry`] with `ids` naming the catalogue entries of a
/// canonical signature (for the transitions).
fn theorem_edge_entry(k: u32, canon: &RawSignature, ids: &dyn Fn(&RawSignature) -> Vec<String>) -> Option<Entry> {
    use super::build::{class_id, entry_id, jacobi_type};
    use super::model::{Multiplicity, Representative, Signature};
    use crate::catalog::Kind;
    use crate::enumerate::edge_classes::{classes, representative};
    if !(2..=THEOREM_MAX_K).contains(&k) || canon.m() != 2 {
        return None;
    }
    let class = classes(k).into_iter().find(|c| edge_class_signature(k, c.a, c.b) == *canon)?;
    let key = (Kind::Edge, k, 0);
    // Transitions: removing a sheet leaves another edge class of type k (or none);
    // its entries are the catalogue's of that class plus the theorem's id.
    let with_theorem = |g: &RawSignature| {
        let mut result = ids(g);
        let sheets = g.sheets();
        let (a, b) = (sheets[0].min(sheets[2]), sheets[0].max(sheets[2]));
        let id = entry_id(key, g);
        let is_class = g.m() == 2
            && crate::enumerate::edge_classes::realisable(k, a, b).is_some()
            && edge_class_signature(k, a, b) == *g;
        if is_class && !result.contains(&id) {
            result.push(id);
        }
        result
    };
    let transitions = super::simplify::transitions_of(canon, &with_theorem);
    // The walk reads R_above J R_below J; the canonical form may start at either.
    let sheets = canon.sheets();
    let (above, below) = (sheets[0], sheets[2]);
    let orientable = class.orientable;
    let o = representative(k, above, below, orientable)?;
    Some(Entry {
        id: entry_id(key, canon),
        name: format!("k={k}: {}-{}", class.a, class.b),
        kind: Kind::Edge,
        k: Some(k),
        m: None,
        n: None,
        jacobi_type: jacobi_type(&canon.labels()),
        sheets,
        orientable,
        multiplicity: Multiplicity { orientable: 0, non_orientable: 0 },
        class: class_id(canon),
        equivalent_to: None,
        signature: Signature { text: canon.to_text(), graph: canon.clone() },
        representative: Representative {
            domain: format!("edge type {k} (edge-class theorem, proofs/edge-classes.md; multiplicities not counted)"),
            dtp: String::new(),
            pairing: crate::enumerate::tally::pairs_of(&o),
        },
        transitions,
    })
}

/// Parses a sphere given as triangles text (`0 1 2;0 1 3;…`) or as a sphere code
/// (`n:lists`, see `sphere::canonical`; recognised by its `:`).
pub fn parse_sphere(text: &str) -> Result<Sphere> {
    if text.contains(':') {
        Sphere::from_code(text.trim())
    } else {
        crate::sphere::text::parse_triangles(text)
    }
}

/// The same labelled sphere with its triangles in sorted order (the exit numbering
/// of [`vertex_signature`]).
pub fn sorted_sphere(s: &Sphere) -> Result<Sphere> {
    Sphere::from_triangles(s.n(), &s.sorted_triangles())
}

/// Parses an outer pairing `0-3,1-2` on `points` points into a partner array,
/// checking that it is a perfect matching.
pub fn parse_pairing(text: &str, points: usize) -> Result<Vec<u8>> {
    let bad = |m: String| Error::Input(format!("pairing '{text}': {m}"));
    let mut partner = vec![u8::MAX; points];
    for pair in text
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|p| !p.is_empty())
    {
        let (a, b) = pair
            .split_once('-')
            .ok_or_else(|| bad(format!("'{pair}' is not a pair a-b")))?;
        let num = |x: &str| -> Result<usize> {
            let v: usize = x
                .trim()
                .parse()
                .map_err(|_| bad(format!("'{x}' is not a number")))?;
            if v >= points {
                return Err(bad(format!("point {v} out of range 0..{points}")));
            }
            Ok(v)
        };
        let (a, b) = (num(a)?, num(b)?);
        if a == b || partner[a] != u8::MAX || partner[b] != u8::MAX {
            return Err(bad(format!(
                "point {} is paired twice",
                if partner[a] != u8::MAX || a == b {
                    a
                } else {
                    b
                }
            )));
        }
        partner[a] = b as u8;
        partner[b] = a as u8;
    }
    if let Some(x) = partner.iter().position(|&p| p == u8::MAX) {
        return Err(bad(format!(
            "point {x} is unpaired ({points} points need {} pairs)",
            points / 2
        )));
    }
    Ok(partner)
}

/// The signature graph of a vertex star: `sphere` (triangles text or code), `dtp`
/// (half word, e.g. `v0 v1 ~v2 v3`), and the outer pairing of the exit triangles.
///
/// Exit triangles are numbered in the order of [`StarFiber::exits`] for the
/// sphere with its triangles in *sorted* order (sorted vertex triples, sorted), so
/// the numbering depends only on the labelled sphere, not on how its triangles
/// were listed; for the sorted triangles text of a representative it is the
/// order of `StarFiber::new(parse_triangles(text), dtp).exits`.
/// `None` for a vertex without Jacobi edges.
pub fn vertex_signature(sphere: &str, dtp: &str, pairing: &str) -> Result<Option<RawSignature>> {
    let s = sorted_sphere(&parse_sphere(sphere)?)?;
    let d: Dtp = dtp.parse()?;
    if d.n() != s.n() {
        return Err(Error::Input(format!(
            "the DTP has {} symbols but the sphere {} vertices",
            d.n(),
            s.n()
        )));
    }
    let exits = crate::fiber::star::StarFiber::new(&s, &d).n_exits();
    let o = parse_pairing(pairing, exits)?;
    Ok(predict(&LocalData::Vertex { sphere: &s, dtp: &d }, &o)?.graph().cloned())
}

/// The signature graph of an edge of type `k` with outer pairing `pairing` on its
/// `2k` exit points (pair swap, Lemma 7.3); `k = 0` is the definite edge (empty
/// pairing). `None` for `k = 1`, a regular edge.
pub fn edge_signature_of(k: u32, pairing: &str) -> Result<Option<RawSignature>> {
    let o = parse_pairing(pairing, 2 * k as usize)?;
    Ok(predict(&LocalData::Edge { k }, &o)?.graph().cloned())
}

/// Whether `path` is the split form (a manifest, or its folder).
fn is_split(path: &Path) -> bool {
    path.is_dir() || std::fs::read(path).map(|b| super::shards::is_manifest(&b)).unwrap_or(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairings_parse_and_reject() {
        assert_eq!(parse_pairing("0-3,1-2", 4).unwrap(), vec![3, 2, 1, 0]);
        assert!(parse_pairing("0-3", 4).is_err());
        assert!(parse_pairing("0-1,1-2", 4).is_err());
        assert!(parse_pairing("0-4,1-2", 4).is_err());
        assert!(parse_pairing("0:1", 2).is_err());
        assert_eq!(parse_pairing("", 0).unwrap(), Vec::<u8>::new());
    }

    #[test]
    fn edge_signatures_follow_the_worked_k2_example() {
        // THEORY §2: O = {(1,2),(3,4)} (0-based 0-1,2-3) gives 2 above and 1 below.
        let s = edge_signature_of(2, "0-1,2-3").unwrap().unwrap();
        assert_eq!(s.sheets(), vec![2, 1, 1, 1]);
        let s = edge_signature_of(2, "0-2,1-3").unwrap().unwrap();
        assert_eq!(s.sheets(), vec![1, 1, 1, 1]);
        assert!(edge_signature_of(1, "0-1").unwrap().is_none());
    }
}
