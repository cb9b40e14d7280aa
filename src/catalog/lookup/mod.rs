//! Looking neighbourhoods up in a catalogue: "which entry is this?" — the one
//! front door of every reader of the catalogue (`lookup`, `show`, `simplify`,
//! `draw`, `classify` and the Reeb space, `verify`, witnesses, Python's
//! `Catalog`).
//!
//! [`Index`] answers by id, by canonical signature graph (across sites), and by
//! (site, canonical graph) — [`Index::place`], for a neighbourhood of a given
//! site: its entry, or beyond the catalogue's bounds the entries of the same class
//! at other sites, or that the class is new, or within the bounds that it is
//! missing. One class can be several entries — once per vertex degree, and as an
//! edge entry next to the vertex entries `equivalent_to` it — so class queries
//! return all of them, in catalogue order. A query is a signature graph (any
//! labelling: it is canonicalised), or the raw input that produces one
//! ([`input`]).
//!
//! What it reads: a single catalogue file is loaded whole. Of a split catalogue
//! (docs/CATALOG.md, "Split form") only the manifest is read up front (header,
//! bounds, entry counts); each shard is opened the first time a query needs it —
//! through its table of the index (docs/CATALOG.md, "Index";
//! [`crate::catalog::indexed`]), which reads a key page and a block per entry,
//! or, without an index, by loading the whole shard. A query by id reads the
//! shard its id names; one by site the shard of the site's kind and degree; one
//! by class every shard of its family (closed or marked).
//!
//! Complexity: a query costs one canonical form (small: the graphs have a few
//! dozen nodes) plus, per shard asked, one hash lookup in memory or one page and
//! one block of the index; docs/PERFORMANCE.md has measured times.

mod input;
mod part;

use std::cell::RefCell;
use std::path::Path;

pub use input::{edge_signature_of, parse_pairing, parse_sphere, sorted_sphere, vertex_signature};

use super::model::{Bounds, Catalogue, Entry, Header, Kind, Site};
use crate::error::{Error, Result};
use crate::signature::{MarkedSignature, RawSignature};
use part::Part;

/// The catalogue index: a catalogue's header and its parts.
#[derive(Debug)]
pub struct Index {
    header: Header,
    parts: Vec<Part>,
    note: Option<String>,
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
    /// Indexes `cat`, held in memory. Complexity: O(entries).
    pub fn new(cat: Catalogue) -> Index {
        let header = cat.header();
        Index { header, parts: vec![Part::memory(cat.entries)], note: None }
    }

    /// Opens a catalogue: a single file (JSON or binary) is loaded whole with all
    /// of [`super::load`]'s checks; of a split catalogue (its folder or manifest)
    /// the manifest is read and checked ([`super::shards::open`]), and with an
    /// index ([`super::indexed::open`]: refused when stale) every shard is answered
    /// through its table, else by loading the shard whole when a query needs it
    /// ([`Index::note`] then says how to build the index).
    pub fn load(path: &Path) -> Result<Index> {
        if !is_split(path) {
            return Ok(Index::new(super::load(path)?));
        }
        let opened = super::shards::open(path)?;
        let manifest = path.display().to_string();
        let index = super::indexed::open(&opened)?;
        let header = opened.manifest.header();
        let dir = opened.dir.clone();
        let note = index.is_none().then(|| {
            format!(
                "{} has no index: each shard a query needs is read whole (the degree-9 vertex shard takes half a minute and GBs); \
                 build the index once with `reebcat catalog index {}`",
                path.display(),
                path.display()
            )
        });
        let parts = match index {
            Some(im) => opened
                .manifest
                .shards
                .into_iter()
                .zip(im.tables)
                .map(|(s, t)| Part::table(dir.clone(), manifest.clone(), s, t))
                .collect(),
            None => opened.manifest.shards.into_iter().map(|s| Part::shard(dir.clone(), manifest.clone(), s)).collect(),
        };
        Ok(Index { header, parts, note })
    }

    /// Why answers may be slow (a split catalogue without an index), with the
    /// remedy; `None` otherwise.
    pub fn note(&self) -> Option<&str> {
        self.note.as_deref()
    }

    /// The catalogue's top-level fields and entry count.
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The catalogue's bounds.
    pub fn bounds(&self) -> &Bounds {
        &self.header.bounds
    }

    /// The number of entries.
    pub fn len(&self) -> u64 {
        self.header.entries
    }

    /// Whether the catalogue has no entries.
    pub fn is_empty(&self) -> bool {
        self.header.entries == 0
    }

    /// The kinds and degrees of the shards read so far (of a split catalogue; a
    /// single file is one part, `None`): what a query cost.
    pub fn opened(&self) -> Vec<Option<(Kind, Option<u32>)>> {
        self.parts.iter().filter(|p| p.is_open()).map(Part::key).collect()
    }

    /// The entries of the kinds and vertex degrees `want(kind, degree)` accepts
    /// (`degree` is the vertex degree of the vertex kinds, `None` for the others),
    /// in catalogue order: every shard of them is read whole.
    pub fn entries_where(&self, want: &dyn Fn(Kind, Option<u32>) -> bool) -> Result<Vec<&Entry>> {
        let degree = |e: &Entry| if super::shards::per_degree(e.kind) { e.n } else { None };
        let mut out = Vec::new();
        for p in &self.parts {
            match p.key() {
                Some((kind, d)) if !want(kind, d) => {}
                Some(_) => out.extend(p.all()?),
                None => out.extend(p.all()?.into_iter().filter(|e| want(e.kind, degree(e)))),
            }
        }
        Ok(out)
    }

    /// Every entry, in catalogue order (every shard read whole).
    pub fn entries(&self) -> Result<Vec<&Entry>> {
        self.entries_where(&|_, _| true)
    }

    /// The entries whose signature text is `text`, of the marked kinds or of the
    /// closed ones (`marked`), at `site` or anywhere.
    fn by_text_in(&self, marked: bool, text: &str, site: Option<&Site>) -> Result<Vec<&Entry>> {
        let degree = site.and_then(|s| match *s {
            Site::Vertex { n } | Site::VertexBoundary { n } | Site::BoundaryVertex { n } => Some(n),
            _ => None,
        });
        let mut out = Vec::new();
        for p in &self.parts {
            let wanted = match site {
                Some(s) => p.may_hold(s.kind(), degree),
                None => p.marked().is_none_or(|m| m == marked),
            };
            if wanted {
                out.extend(
                    p.by_text(text)?
                        .into_iter()
                        .filter(|e| e.kind.is_marked() == marked && site.is_none_or(|s| e.site() == *s)),
                );
            }
        }
        Ok(out)
    }

    /// Where a neighbourhood of a marked kind at `site` (an interior edge,
    /// crossing or vertex whose outer fiber reaches `∂M`, or a vertex, edge or
    /// crossing of `∂M`; [`Kind::is_marked`](super::Kind::is_marked)) with canonical marked
    /// signature text `canon` ([`MarkedSignature::to_text`] of
    /// [`MarkedSignature::canonical`]) stands: as [`Index::place`], the class
    /// being the marked one.
    pub fn place_marked(&self, site: &Site, canon: &str) -> Result<Placement<'_>> {
        if let Some(e) = self.by_text_in(true, canon, Some(site))?.into_iter().next() {
            return Ok(Placement::Entry(e));
        }
        if self.header.bounds.contains(site) {
            return Ok(Placement::Missing);
        }
        let entries = self.by_marked_canonical(canon)?;
        Ok(match entries.first() {
            Some(e) => Placement::KnownClass { class: &e.class, entries },
            None => Placement::New,
        })
    }

    /// Boundary entries whose canonical marked text is `canon`.
    pub fn by_marked_canonical(&self, canon: &str) -> Result<Vec<&Entry>> {
        self.by_text_in(true, canon, None)
    }

    /// Boundary entries for a marked signature text in any labelling
    /// ([`MarkedSignature::from_text`], then canonicalised).
    pub fn by_marked_text(&self, text: &str) -> Result<Vec<&Entry>> {
        let sig = MarkedSignature::from_text(text)
            .and_then(|s| s.canonical())
            .map_err(|e| Error::Input(format!("marked signature '{text}': {e}")))?;
        self.by_marked_canonical(&sig.to_text())
    }

    /// Where a neighbourhood of `site` with canonical signature `canon` stands.
    pub fn place(&self, site: &Site, canon: &RawSignature) -> Result<Placement<'_>> {
        if let Some(e) = self.by_text_in(false, &canon.to_text(), Some(site))?.into_iter().next() {
            return Ok(Placement::Entry(e));
        }
        if self.header.bounds.contains(site) {
            return Ok(Placement::Missing);
        }
        if let Site::Edge { k } = *site {
            if let Some(e) = self.theorem_edge_entry(k, canon)? {
                return Ok(Placement::Theorem(Box::new(e)));
            }
        }
        let entries = self.by_canonical(canon)?;
        Ok(match entries.first() {
            Some(e) => Placement::KnownClass { class: &e.class, entries },
            None => Placement::New,
        })
    }

    /// The entry with this id. Of a split catalogue only the shard the id's
    /// prefix names is read ([`site_of_id`]); an id of no kind's form is in no
    /// entry.
    pub fn entry(&self, id: &str) -> Result<Option<&Entry>> {
        let named = site_of_id(id);
        for p in &self.parts {
            let wanted = match (p.key(), named) {
                (None, _) => true,
                (Some(_), Some((kind, degree))) => p.may_hold(kind, degree),
                (Some(_), None) => false,
            };
            if wanted {
                if let Some(e) = p.by_id(id)? {
                    return Ok(Some(e));
                }
            }
        }
        Ok(None)
    }

    /// Entries whose canonical signature is `canon` (which must be canonical).
    pub fn by_canonical(&self, canon: &RawSignature) -> Result<Vec<&Entry>> {
        self.by_text_in(false, &canon.to_text(), None)
    }

    /// Entries whose signature graph is equivalent to `sig` (any labelling).
    pub fn by_signature(&self, sig: &RawSignature) -> Result<Vec<&Entry>> {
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
        self.by_signature(&sig)
    }

    /// Entries for a vertex star; see [`vertex_signature`]. A vertex without Jacobi
    /// edges (a regular point) is in no entry.
    pub fn by_vertex(&self, sphere: &str, dtp: &str, pairing: &str) -> Result<Vec<&Entry>> {
        match vertex_signature(sphere, dtp, pairing)? {
            Some(sig) => self.by_signature(&sig),
            None => Ok(Vec::new()),
        }
    }

    /// The entry of an edge of type `k ≥ 2` whose canonical signature is `canon`,
    /// built from the edge-class theorem (`enumerate::edge_classes`,
    /// proofs/edge-classes.md) rather than read from the file: its id, name, class
    /// and transitions are those an enumeration would give; its representative is
    /// the theorem's construction and its multiplicities are not counted (0, 0).
    /// `None` when `canon` is no edge class of type `k`.
    pub fn theorem_edge_entry(&self, k: u32, canon: &RawSignature) -> Result<Option<Entry>> {
        // The transitions name the catalogue's entries of each result.
        let failed = RefCell::new(None);
        let ids = |g: &RawSignature| match self.by_canonical(g) {
            Ok(v) => v.into_iter().map(|e| e.id.clone()).collect(),
            Err(e) => {
                failed.borrow_mut().get_or_insert(e);
                Vec::new()
            }
        };
        let entry = theorem_edge_entry(k, canon, &ids);
        match failed.into_inner() {
            Some(e) => Err(e),
            None => Ok(entry),
        }
    }

    /// Every edge class of type `k ≥ 2` by the theorem, as entries (see
    /// [`Index::theorem_edge_entry`]).
    pub fn theorem_edge_entries(&self, k: u32) -> Result<Vec<Entry>> {
        if !(2..=THEOREM_MAX_K).contains(&k) {
            return Ok(Vec::new());
        }
        let mut out = Vec::new();
        for c in crate::enumerate::edge_classes::classes(k) {
            out.extend(self.theorem_edge_entry(k, &edge_class_signature(k, c.a, c.b))?);
        }
        Ok(out)
    }

    /// Entries for an edge of type `k` with outer pairing `pairing` (every class of
    /// the type without one), as `reebcat lookup --edge` answers: from the file
    /// within its edge degree, from the edge-class theorem beyond it
    /// ([`Index::theorem_edge_entry`]). An input error beyond [`THEOREM_MAX_K`].
    pub fn edge_entries(&self, k: u32, pairing: Option<&str>) -> Result<Vec<Entry>> {
        if 2 * k <= self.header.bounds.edge_degree {
            return Ok(match pairing {
                Some(p) => self.by_edge(k, p)?,
                None => self.edge_type_entries(k)?,
            }
            .into_iter()
            .cloned()
            .collect());
        }
        if k > THEOREM_MAX_K {
            return Err(Error::Input(format!("edge type {k}: the edge-class theorem is answered up to type {THEOREM_MAX_K}")));
        }
        match pairing {
            Some(p) => match edge_signature_of(k, p)? {
                Some(sig) => Ok(self.theorem_edge_entry(k, &sig.canonical())?.into_iter().collect()),
                None => Ok(Vec::new()),
            },
            None => self.theorem_edge_entries(k),
        }
    }

    /// The file's edge entries of type `k` (every class of the type), in catalogue
    /// order: what `lookup --edge K` lists without a pairing (it refused the empty
    /// pairing for `k > 0` before; issue 26 item 3). Reads the edge shard.
    pub fn edge_type_entries(&self, k: u32) -> Result<Vec<&Entry>> {
        Ok(self.entries_where(&|kind, _| kind == Kind::Edge)?.into_iter().filter(|e| e.k == Some(k)).collect())
    }

    /// Entries for an edge of type `k`; see [`edge_signature_of`].
    pub fn by_edge(&self, k: u32, pairing: &str) -> Result<Vec<&Entry>> {
        match edge_signature_of(k, pairing)? {
            Some(sig) => self.by_signature(&sig),
            None => Ok(Vec::new()),
        }
    }
}

/// The kind and (for the vertex kinds) degree an entry id names by its prefix
/// (docs/CATALOG.md, "Ids": `E2-…`, `X2.3-…`, `V9-…`, `EB3-…`, `XB2.4-…`,
/// `VB6-…`, `BV5-…`, `BE4-…`, `BX2.130-…`); `None` for a text of no such form.
pub fn site_of_id(id: &str) -> Option<(Kind, Option<u32>)> {
    let (prefix, _) = id.split_once('-')?;
    let split = prefix.find(|c: char| c.is_ascii_digit())?;
    let (letters, params) = prefix.split_at(split);
    let mut numbers = params.split('.').map(|x| x.parse::<u32>().ok());
    let first = numbers.next().flatten()?;
    let second = numbers.next();
    if numbers.next().is_some() || second.is_some_and(|x| x.is_none()) {
        return None;
    }
    let pair = second.is_some();
    let kind = match (letters, pair) {
        ("E", false) => Kind::Edge,
        ("X", true) => Kind::Crossing,
        ("V", false) => Kind::Vertex,
        ("EB", false) => Kind::EdgeBoundary,
        ("XB", true) => Kind::CrossingBoundary,
        ("VB", false) => Kind::VertexBoundary,
        ("BV", false) => Kind::BoundaryVertex,
        ("BE", false) => Kind::BoundaryEdge,
        ("BX", true) => Kind::BoundaryCrossing,
        _ => return None,
    };
    Some((kind, super::shards::per_degree(kind).then_some(first)))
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

/// Whether `path` is the split form (a manifest, or its folder).
pub fn is_split(path: &Path) -> bool {
    path.is_dir() || std::fs::read(path).map(|b| super::shards::is_manifest(&b)).unwrap_or(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_name_their_shard() {
        assert_eq!(site_of_id("E2-9c1df2e058"), Some((Kind::Edge, None)));
        assert_eq!(site_of_id("X2.3-0123456789"), Some((Kind::Crossing, None)));
        assert_eq!(site_of_id("V9-b8ae6541b855e3ab"), Some((Kind::Vertex, Some(9))));
        assert_eq!(site_of_id("EB3-0123456789"), Some((Kind::EdgeBoundary, None)));
        assert_eq!(site_of_id("XB2.4-0123456789"), Some((Kind::CrossingBoundary, None)));
        assert_eq!(site_of_id("VB6-0123456789"), Some((Kind::VertexBoundary, Some(6))));
        assert_eq!(site_of_id("BV5-0123456789"), Some((Kind::BoundaryVertex, Some(5))));
        assert_eq!(site_of_id("BE4-0123456789"), Some((Kind::BoundaryEdge, None)));
        assert_eq!(site_of_id("BX2.130-0123456789"), Some((Kind::BoundaryCrossing, None)));
        for bad in ["", "E2", "Q2-00", "E-00", "X2-00", "E2.3-00", "V9.1.2-00", "S-3b77d85d71f2011e", "Ex-1"] {
            assert_eq!(site_of_id(bad), None, "{bad}");
        }
    }
}
