//! The census of local neighbourhoods of a mesh (`reebcat classify`, THEORY §7):
//! every singular vertex, Jacobi edge and crossing, its canonical signature graph
//! computed from the mesh whatever its degree, looked up in the catalogue.
//!
//! The signature is the engine's prediction from the local data (link sphere and
//! DTP, or edge type) and the outer pairing read off the mesh; `reebcat verify`
//! checks that prediction against walk fibers.
//!
//! [`classify`] reads the local data without fibers (the Jacobi set, exact angular
//! order at vertices, [`crate::bivariate::neighbourhood::vertex_local`]) and the
//! outer pairings by walking the fiber arcs ([`crate::bivariate::outer_walk`]), in
//! parallel over simplices. [`classify_reference`] reads the outer pairings from
//! whole-mesh fibers ([`crate::bivariate::outer`], as
//! [`crate::bivariate::neighbourhood::survey`] does for `verify`) and the edge
//! types one by one: the reference that `tests/classify_fast.rs` compares
//! against. Both turn the data into items with the same code.
//!
//! Meshes with boundary (THEORY §9.1, proofs/boundary.md): every singular simplex
//! gets a signature. Whatever meets `∂M` — the vertices, Jacobi edges (`j ≠ 1`)
//! and crossings of `∂M`, and interior simplices whose outer fiber reaches it —
//! is classified by its marked signature ([`Item::boundary_signature`], from
//! [`predict_marked`]), with `signature` its unmarked canonical graph. Edges and
//! crossings reaching `∂M` are looked up in the catalogue's kinds `edge_boundary`
//! and `crossing_boundary`, the simplices of `∂M` in `boundary_edge`,
//! `boundary_crossing`, `boundary_vertex`, vertices reaching it in
//! `vertex_boundary` ([`Index::place_marked`]); a kind the catalogue does not
//! enumerate at all is [`Outcome::Uncatalogued`]. Crossings with an edge without
//! exit points are separated (Lemma B11).
//!
//! Complexity of [`classify`]: O(T) for the Jacobi set, the output-sensitive
//! crossing search, then per singular simplex O(n log n) for the local data plus
//! the length of its outer fiber arcs, and the engine's signature.

mod estimate;

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::bivariate::crossing::{crossings, BoxGrid, Crossing};
use crate::bivariate::fiber::BivariateMesh;
use crate::bivariate::jacobi::{edge_type, EdgeKind, EdgeType, JacobiSet};
use crate::bivariate::neighbourhood::{boundary_vertex_local, vertex_local};
use crate::predicates::Sign;
use crate::bivariate::outer::{crossing_outer, edge_outer, partial_partner_array, partner_array, vertex_outer, Partner};
use crate::bivariate::outer_walk::{crossing_outer_walked, edge_outer_walked, vertex_outer_walked};
use crate::catalog::lookup::{Index, Placement};
use crate::cancel::Cancel;
use crate::catalog::{Kind, Site};
use crate::dtp::Dtp;
use crate::error::{Error, Result};
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::disk::Disk;
use crate::enumerate::crossing_boundary::CrossingEdge;
use crate::predict::{predict, predict_marked, LocalData, MarkedLocal, MarkedPrediction, Prediction};
use crate::signature::RawSignature;
use crate::sphere::Sphere;

pub use estimate::Estimate;
use estimate::estimate;

/// What became of one neighbourhood.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// In the catalogue: the entry's id.
    Found(String),
    /// Beyond the catalogue's bounds (degree or type too large), but its class
    /// (degree-independent id) is an entry at other degrees or kinds: the class
    /// and those entries' ids.
    KnownClass { class: String, entries: Vec<String> },
    /// Beyond the catalogue's bounds, and a class no entry has.
    New,
    /// Within the bounds but not in the catalogue: a completeness failure.
    Missing,
    /// No catalogue was given.
    Unchecked,
    /// A kind of neighbourhood that has a (marked) signature but that the
    /// catalogue given does not enumerate at all (its bound is 0, e.g. the vertex
    /// kinds meeting `∂M` in `catalogue.json`, which only the split form holds;
    /// proofs/boundary.md, Lemmas B7–B11).
    Uncatalogued,
}

impl Outcome {
    /// The outcome's name, as its tag in the JSON census (`found`, `known_class`,
    /// `new`, `missing`, `unchecked`, `uncatalogued`).
    pub fn name(&self) -> &'static str {
        match self {
            Outcome::Found(_) => "found",
            Outcome::KnownClass { .. } => "known_class",
            Outcome::New => "new",
            Outcome::Missing => "missing",
            Outcome::Unchecked => "unchecked",
            Outcome::Uncatalogued => "uncatalogued",
        }
    }

    /// The outcome as printed in the census table.
    pub fn describe(&self) -> String {
        match self {
            Outcome::Found(id) => format!("entry {id}"),
            Outcome::KnownClass { class, entries } => {
                format!("beyond bounds, class {class} (entries {})", entries.join(", "))
            }
            Outcome::New => "beyond bounds, new class".into(),
            Outcome::Missing => "MISSING".into(),
            Outcome::Unchecked => "unchecked".into(),
            Outcome::Uncatalogued => "no catalogue kind yet".into(),
        }
    }
}

/// One classified neighbourhood.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Item {
    pub kind: Kind,
    /// `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    pub simplex: String,
    /// The same simplex as vertex ids: `[12]`, `[3, 7]`, `[3, 7, 1, 9]` (the two
    /// edges of a crossing). Not in the JSON census, which names it by `simplex`.
    #[serde(skip)]
    pub vertices: Vec<u32>,
    /// Vertex degree, edge type `k`, or `(k, m)`.
    pub params: Vec<u32>,
    /// The vertex Jacobi type or the labels.
    pub jacobi_type: String,
    /// Canonical signature text (empty when the outer fiber reaches the boundary).
    pub signature: String,
    pub outcome: Outcome,
    /// For an interior edge or crossing whose outer fiber reaches the boundary: the
    /// canonical marked signature, arcs marked `*` (proofs/boundary.md, Decided (a);
    /// [`crate::signature::MarkedSignature`]), the key of the boundary kinds
    /// `edge_boundary` and `crossing_boundary` in which `outcome` looked it up.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub boundary_signature: Option<String>,
}

/// The census of a mesh.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Census {
    /// Vertices (increasing), then edges (increasing), then crossings (sorted).
    pub items: Vec<Item>,
    /// Vertices and edges of `∂M`, all examined: the singular ones are items of
    /// the kinds `boundary_vertex` and `boundary_edge` (proofs/boundary.md).
    pub boundary_simplices: u64,
    /// Crossings whose two singular fibers are separate Reeb space points.
    pub separated_crossings: u64,
}

/// The vertex ids of an item's simplex: `[v]`, `[a, b]`, or `[a, b, c, d]` for a
/// crossing of edges `a-b` and `c-d` (read from [`Item::simplex`]).
pub fn simplex_vertices(simplex: &str) -> Vec<u32> {
    simplex
        .split(|c: char| !c.is_ascii_digit())
        .filter(|t| !t.is_empty())
        .filter_map(|t| t.parse().ok())
        .collect()
}

/// The census as JSON, the one serialisation `classify --json` (and any other
/// caller) uses; docs/CATALOG.md ("classify --json") describes it:
/// `{"items": [...], "totals": {...}}`, every item with `kind`, `simplex` (vertex
/// ids), `site` (`n=5`, `k=2`, `k=2,m=3`), `params`, `jacobi_type` written as in
/// the catalogue (edges `(k,k)`, crossings `(k,m,k,m)`: the labels of the
/// walk's Jacobi regions), `signature`, and `outcome` always an object
/// with a `status` (`found` with `entry`, `known_class` with `class` and
/// `entries`, `new`, `missing`, `unchecked`, `uncatalogued`), and
/// `boundary_signature` (the marked signature of anything that meets `∂M`: a
/// simplex of `∂M` or an interior one whose outer fiber reaches it; else null).
pub fn census_json(c: &Census) -> serde_json::Value {
    use serde_json::json;
    let items: Vec<serde_json::Value> = c.items.iter().map(item_json).collect();
    let t = c.totals();
    json!({
        "items": items,
        "totals": {
            "items": c.items.len(),
            "classified": t.classified,
            "found": t.found,
            "known_class": t.known_class,
            "new": t.new,
            "missing": t.missing,
            "unchecked": t.unchecked,
            "marked": t.marked,
            "uncatalogued": t.uncatalogued,
            "separated_crossings": c.separated_crossings,
            "boundary_simplices": c.boundary_simplices,
        },
    })
}

/// One census item as JSON, as [`census_json`] lists it (also the singular points
/// of [`crate::reeb_space`]).
pub fn item_json(it: &Item) -> serde_json::Value {
    use serde_json::json;
    let p = |i: usize| it.params.get(i).copied().unwrap_or(0);
    let site = match it.kind {
        Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => format!("n={}", p(0)),
        Kind::Edge | Kind::EdgeBoundary => format!("k={}", p(0)),
        Kind::BoundaryEdge => format!("j={}", p(0)),
        Kind::Crossing | Kind::CrossingBoundary => format!("k={},m={}", p(0), p(1)),
        Kind::BoundaryCrossing => {
            format!("{},{}", crate::jacobi::label_text(p(0) as u8), crate::jacobi::label_text(p(1) as u8))
        }
    };
    let outcome = match &it.outcome {
        Outcome::Found(id) => json!({"status": "found", "entry": id}),
        Outcome::KnownClass { class, entries } => {
            json!({"status": "known_class", "class": class, "entries": entries})
        }
        Outcome::New => json!({"status": "new"}),
        Outcome::Missing => json!({"status": "missing"}),
        Outcome::Unchecked => json!({"status": "unchecked"}),
        Outcome::Uncatalogued => json!({"status": "uncatalogued"}),
    };
    json!({
        "kind": it.kind.as_str(),
        "simplex": simplex_vertices(&it.simplex),
        "site": site,
        "params": it.params,
        "jacobi_type": it.jacobi_type,
        "signature": if it.signature.is_empty() { serde_json::Value::Null } else { json!(it.signature) },
        "boundary_signature": it.boundary_signature,
        "outcome": outcome,
    })
}

/// How many items had each outcome.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Totals {
    /// Items minus those whose outer fiber reaches the boundary.
    pub classified: u64,
    pub found: u64,
    pub known_class: u64,
    pub new: u64,
    pub missing: u64,
    pub unchecked: u64,
    /// Of the classified items, those classified by their marked signature: the
    /// interior edges and crossings whose outer fiber reaches the boundary,
    /// looked up in the boundary kinds (`edge_boundary`, `crossing_boundary`).
    pub marked: u64,
    /// Items of kinds without catalogue entries ([`Outcome::Uncatalogued`]).
    pub uncatalogued: u64,
}

impl Census {
    /// How many items had each outcome.
    pub fn totals(&self) -> Totals {
        let mut t = Totals { classified: self.items.len() as u64, ..Totals::default() };
        for it in &self.items {
            if it.boundary_signature.is_some() {
                t.marked += 1;
            }
            match it.outcome {
                Outcome::Found(_) => t.found += 1,
                Outcome::KnownClass { .. } => t.known_class += 1,
                Outcome::New => t.new += 1,
                Outcome::Missing => t.missing += 1,
                Outcome::Unchecked => t.unchecked += 1,
                Outcome::Uncatalogued => t.uncatalogued += 1,
            }
        }
        t
    }

    /// Every outcome looked up again in `index` from the item's own signature
    /// (marked or plain): the census `index` would give, without recomputing
    /// the geometry (the items and their signatures do not depend on the
    /// catalogue), e.g. against another catalogue.
    pub fn look_up_in(&mut self, index: &Index) -> Result<()> {
        self.items.par_iter_mut().try_for_each(|it| -> Result<()> {
            let site = Site::from_parts(it.kind, &it.params)
                .ok_or_else(|| Error::Internal(format!("{}: parameters {:?}", it.simplex, it.params)))?;
            it.outcome = match &it.boundary_signature {
                Some(text) => marked_outcome(Some(index), &site, text)?,
                None => {
                    let sig = RawSignature::from_text(&it.signature)
                        .map_err(|e| Error::Internal(format!("{}: signature: {e}", it.simplex)))?;
                    outcome(Some(index), &site, &sig)?
                }
            };
            Ok(())
        })
    }

    /// Counts per (kind, name-or-signature, outcome) for printing.
    pub fn counts(&self) -> BTreeMap<(String, String, String), u64> {
        let mut m = BTreeMap::new();
        for it in &self.items {
            let params = it
                .params
                .iter()
                .map(|p| p.to_string())
                .collect::<Vec<_>>()
                .join(",");
            let key = (
                format!("{} {params} {}", it.kind.as_str(), it.jacobi_type),
                it.signature.clone(),
                it.outcome.describe(),
            );
            *m.entry(key).or_default() += 1;
        }
        m
    }
}

/// The data the census needs of one singular simplex: the engine's local data
/// and the outer pairing read off the mesh.
enum Local {
    Vertex {
        center: u32,
        sphere: Sphere,
        dtp: Dtp,
        labels: Vec<u8>,
        partner: Vec<Partner>,
    },
    Edge {
        edge: [u32; 2],
        k: u32,
        partner: Vec<Partner>,
    },
    Crossing {
        edges: [[u32; 2]; 2],
        k: u32,
        m: u32,
        partner: Vec<Partner>,
    },
    /// A vertex of `∂M`: its link disk and DTP (proofs/boundary.md, Lemma B9).
    BoundaryVertex {
        center: u32,
        disk: Disk,
        dtp: Dtp,
        partner: Vec<Partner>,
    },
    /// A Jacobi edge of `∂M` of type `j`, `v_0` above or not (Lemma B7).
    BoundaryEdge {
        edge: [u32; 2],
        j: u32,
        first_above: bool,
        partner: Vec<Partner>,
    },
    /// A crossing with an edge of `∂M` (Lemma B11).
    BoundaryCrossing {
        edges: [[u32; 2]; 2],
        e: [CrossingEdge; 2],
        partner: Vec<Partner>,
    },
}

impl Local {
    /// `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    fn name(&self) -> String {
        match self {
            Local::Vertex { center, .. } | Local::BoundaryVertex { center, .. } => format!("vertex {center}"),
            Local::Edge { edge: [a, b], .. } | Local::BoundaryEdge { edge: [a, b], .. } => format!("edge {a}-{b}"),
            Local::Crossing {
                edges: [[a, b], [p, q]],
                ..
            }
            | Local::BoundaryCrossing {
                edges: [[a, b], [p, q]],
                ..
            } => format!("crossing {a}-{b} x {p}-{q}"),
        }
    }

    /// The simplex as vertex ids, in the order of [`Local::name`].
    fn vertices(&self) -> Vec<u32> {
        match self {
            Local::Vertex { center, .. } | Local::BoundaryVertex { center, .. } => vec![*center],
            Local::Edge { edge, .. } | Local::BoundaryEdge { edge, .. } => edge.to_vec(),
            Local::Crossing { edges: [e1, e2], .. }
            | Local::BoundaryCrossing { edges: [e1, e2], .. } => vec![e1[0], e1[1], e2[0], e2[1]],
        }
    }
}

/// What a [`Local`] contributes to the census.
enum Entry {
    Item(Item),
    /// A crossing whose two singular fibers are separate points (by its pairing).
    Separated,
    /// A vertex the engine sees no Jacobi edge at (not listed, as before).
    Nothing,
}

/// The catalogue outcome of a canonical signature at `site`.
fn outcome(index: Option<&Index>, site: &Site, canon: &RawSignature) -> Result<Outcome> {
    match index {
        Some(index) => Ok(outcome_of(index.place(site, canon)?)),
        None => Ok(Outcome::Unchecked),
    }
}

/// The catalogue outcome of a marked signature at `site`: looked up by its
/// text; a catalogue without the site's kind at all (bound 0) has nothing to say
/// about it.
fn marked_outcome(index: Option<&Index>, site: &Site, text: &str) -> Result<Outcome> {
    match index {
        None => Ok(Outcome::Unchecked),
        Some(index) if !index.bounds().catalogues(site.kind()) => Ok(Outcome::Uncatalogued),
        Some(index) => Ok(outcome_of(index.place_marked(site, text)?)),
    }
}

/// The catalogue outcome of a placement.
fn outcome_of(placement: Placement<'_>) -> Outcome {
    match placement {
        Placement::Entry(e) => Outcome::Found(e.id.clone()),
        // Edges beyond the file's edge degree: the edge-class theorem's entry.
        Placement::Theorem(e) => Outcome::Found(e.id),
        Placement::KnownClass { class, entries } => Outcome::KnownClass {
            class: class.to_string(),
            entries: entries.iter().map(|e| e.id.clone()).collect(),
        },
        Placement::New => Outcome::New,
        Placement::Missing => Outcome::Missing,
    }
}

/// The engine's signature of one simplex and its catalogue outcome.
fn assess(local: Local, index: Option<&Index>) -> Result<Entry> {
    check_exits(&local)?;
    let simplex = local.name();
    let vertices = local.vertices();
    let item = |site: Site, simplex, jacobi_type, sig: Option<&RawSignature>, outcome| {
        Entry::Item(Item {
            kind: site.kind(),
            simplex,
            vertices: vertices.clone(),
            params: site.params(),
            jacobi_type,
            signature: sig.map(|s| s.to_text()).unwrap_or_default(),
            outcome,
            boundary_signature: None,
        })
    };
    // Everything that meets ∂M is classified by its marked signature: the
    // simplices of ∂M, and interior ones whose outer fiber reaches it.
    let reaches = |p: &[Partner]| p.iter().any(|x| *x == Partner::Boundary);
    let marked = match &local {
        Local::Vertex { sphere, dtp, partner, .. } if reaches(partner) => {
            Some((Site::VertexBoundary { n: sphere.n() as u32 }, MarkedLocal::Vertex { sphere, dtp }, partner))
        }
        Local::BoundaryVertex { disk, dtp, partner, .. } => {
            Some((Site::BoundaryVertex { n: disk.n() as u32 }, MarkedLocal::BoundaryVertex { disk, dtp }, partner))
        }
        Local::Edge { k, partner, .. } if reaches(partner) => {
            Some((Site::EdgeBoundary { k: *k }, MarkedLocal::Edge { k: *k }, partner))
        }
        Local::BoundaryEdge { j, first_above, partner, .. } => {
            Some((Site::BoundaryEdge { j: *j }, MarkedLocal::BoundaryEdge { j: *j, first_above: *first_above }, partner))
        }
        Local::Crossing { k, m, partner, .. } if reaches(partner) && *k > 0 && *m > 0 => Some((
            Site::crossing_boundary(*k, *m),
            MarkedLocal::Crossing { e1: CrossingEdge::Interior { k: *k }, e2: CrossingEdge::Interior { k: *m } },
            partner,
        )),
        Local::BoundaryCrossing { e: [e1, e2], partner, .. } => {
            let (a, b) = (u32::from(e1.label()), u32::from(e2.label()));
            Some((Site::BoundaryCrossing { a: a.min(b), b: a.max(b) }, MarkedLocal::Crossing { e1: *e1, e2: *e2 }, partner))
        }
        _ => None,
    };
    if let Some((site, data, partner)) = marked {
        let o = partial_partner_array(partner);
        let graph = match predict_marked(&data, &o).map_err(|e| Error::Input(format!("{simplex}: {e}")))? {
            MarkedPrediction::Singular { graph, .. } => graph,
            MarkedPrediction::Regular => return Ok(Entry::Nothing),
            MarkedPrediction::Separated => return Ok(Entry::Separated),
        };
        let canon = graph.canonical().map_err(|e| Error::Internal(format!("{simplex}: marked signature: {e}")))?;
        let text = canon.to_text();
        let plain = canon.graph.canonical();
        let jacobi_type = match site {
            Site::Edge { .. } | Site::EdgeBoundary { .. } | Site::BoundaryEdge { .. } => {
                let l = crate::jacobi::label_text(plain.labels()[0]);
                format!("({l},{l})")
            }
            Site::Crossing { .. } | Site::CrossingBoundary { .. } | Site::BoundaryCrossing { .. } => {
                let l: Vec<String> = plain.labels().iter().map(|&x| crate::jacobi::label_text(x)).collect();
                format!("({})", l.join(","))
            }
            _ => crate::catalog::build::jacobi_type(&plain.labels()),
        };
        let out = marked_outcome(index, &site, &text)?;
        let mut entry = item(site, simplex, jacobi_type, Some(&plain), out);
        if let Entry::Item(it) = &mut entry {
            it.boundary_signature = Some(text);
        }
        return Ok(entry);
    }
    let (site, jacobi_type, partner) = match &local {
        Local::Vertex { sphere, labels, partner, .. } => {
            (Site::Vertex { n: sphere.n() as u32 }, crate::catalog::build::jacobi_type(labels), partner)
        }
        // Jacobi types as the catalogue writes them: the labels read round the walk.
        Local::Edge { k, partner, .. } => (Site::Edge { k: *k }, format!("({k},{k})"), partner),
        Local::Crossing { k, m, partner, .. } => {
            let site = Site::crossing(*k, *m);
            let Site::Crossing { k: k1, m: m1 } = site else { unreachable!("a crossing site") };
            // A definite edge's singular fiber is a point: separate from the other
            // edge's, wherever the outer fiber runs.
            if *k == 0 || *m == 0 {
                return Ok(Entry::Separated);
            }
            (site, format!("({k1},{m1},{k1},{m1})"), partner)
        }
        _ => unreachable!("the kinds of ∂M are classified by marked signature above"),
    };
    let Some(o) = partner_array(partner) else {
        return Err(Error::Internal(format!("{simplex}: an outer arc to ∂M not classified by its marked signature")));
    };
    let data = match &local {
        Local::Vertex { sphere, dtp, .. } => LocalData::Vertex { sphere, dtp },
        Local::Edge { k, .. } => LocalData::Edge { k: *k },
        Local::Crossing { k, m, .. } => LocalData::Crossing { k: *k, m: *m },
        _ => unreachable!("the kinds of ∂M are classified by marked signature above"),
    };
    let sig = match predict(&data, &o).map_err(|e| Error::Input(format!("{simplex}: {e}")))? {
        Prediction::Singular { graph, .. } => graph.canonical(),
        Prediction::Regular => return Ok(Entry::Nothing),
        Prediction::Separated => return Ok(Entry::Separated),
    };
    // A vertex's Jacobi type is read off its signature's labels.
    let jacobi_type = if let Site::Vertex { .. } = site { crate::catalog::build::jacobi_type(&sig.labels()) } else { jacobi_type };
    let out = outcome(index, &site, &sig)?;
    Ok(item(site, simplex, jacobi_type, Some(&sig), out))
}

/// The engine indexes exit points by `u8`: a simplex with more is refused.
fn check_exits(l: &Local) -> Result<()> {
    let (Local::Vertex { partner, .. }
    | Local::Edge { partner, .. }
    | Local::Crossing { partner, .. }
    | Local::BoundaryVertex { partner, .. }
    | Local::BoundaryEdge { partner, .. }
    | Local::BoundaryCrossing { partner, .. }) = l;
    if partner.len() > 256 {
        return Err(Error::Input(format!(
            "{}: {} exit points; the engine's outer pairings hold at most 256",
            l.name(),
            partner.len()
        )));
    }
    Ok(())
}

/// Vertices, then edges, then crossings, each by vertex ids: the census order,
/// whichever order the items were found in.
fn census_order(items: &mut [Item]) {
    let rank = |k: Kind| match k {
        Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => 0,
        Kind::Edge | Kind::EdgeBoundary | Kind::BoundaryEdge => 1,
        Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing => 2,
    };
    items.par_sort_unstable_by(|a, b| (rank(a.kind), &a.vertices).cmp(&(rank(b.kind), &b.vertices)));
}

/// Assesses `locals` in parallel into a census (the reference's way: every
/// local datum gathered first).
fn assemble(
    locals: Vec<Local>,
    cat: Option<&Index>,
    boundary_simplices: u64,
    separated_crossings: u64,
) -> Result<Census> {
    let separated = AtomicU64::new(separated_crossings);
    let mut items: Vec<Item> = locals
        .into_par_iter()
        .map(|l| Ok(into_item(assess(l, cat)?, &separated)))
        .filter_map(Result::transpose)
        .collect::<Result<_>>()?;
    census_order(&mut items);
    Ok(Census { items, boundary_simplices, separated_crossings: separated.into_inner() })
}

/// The item of an [`Entry`], counting a separated crossing in `separated`.
fn into_item(e: Entry, separated: &AtomicU64) -> Option<Item> {
    match e {
        Entry::Item(it) => Some(it),
        Entry::Separated => {
            separated.fetch_add(1, Ordering::Relaxed);
            None
        }
        Entry::Nothing => None,
    }
}

/// Stages of [`classify_with`], reported with `(done, total)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The Jacobi set and the grid of its edge images.
    JacobiSet,
    /// Local data, outer pairings, signatures and catalogue lookups of the
    /// singular simplices, each assessed as it is found (crossings a unit of
    /// grid work at a time: `total` counts vertices, edges and units).
    Neighbourhoods,
    /// Putting the items in census order.
    Signatures,
}

/// What a caller of [`classify_with`] watches and decides during the run.
pub struct Hooks<'a> {
    /// Progress as `(stage, done, total)`, called from worker threads.
    pub progress: &'a (dyn Fn(Stage, u64, u64) + Sync),
    /// Polled per simplex and per row of a grid cell: once set, the run stops with
    /// [`Error::Cancelled`] (issue 27, item 8).
    pub cancel: &'a Cancel,
    /// When given, called with the run's [`Estimate`] after the Jacobi set and
    /// before the neighbourhoods; an error it returns stops the run (issue 27,
    /// item 14: `classify --max-memory`).
    pub estimate: Option<&'a dyn Fn(&Estimate) -> Result<()>>,
}

impl Hooks<'_> {
    /// No progress, no cancellation, no estimate.
    pub fn none() -> Hooks<'static> {
        Hooks { progress: &|_, _, _| {}, cancel: Cancel::never(), estimate: None }
    }
}

/// Classifies every singular neighbourhood of `(cx, map)` against `cat`.
pub fn classify(cx: &Complex, map: &BivariateMap, cat: Option<&Index>) -> Result<Census> {
    classify_with(cx, map, cat, &Hooks::none())
}

/// [`classify`] from raw arrays, for callers that hold a mesh in memory rather than
/// in a file (the Python package): `n_vertices` vertices, tetrahedra as vertex ids,
/// and the map's components `f` and `g`, one value per vertex. The checks are
/// those of a file reader: ids in `0..n_vertices`, one value per vertex, a
/// 3-manifold (errors name the tetrahedron, as `mesh: ...`), finite values.
/// Stops with [`Error::Cancelled`] once `cancel` is set.
pub fn classify_arrays(
    n_vertices: usize,
    tets: &[[i64; 4]],
    f: &[f64],
    g: &[f64],
    cat: Option<&Index>,
    cancel: &Cancel,
) -> Result<Census> {
    let (cx, map) = mesh_from_arrays(n_vertices, tets, f, g)?;
    classify_with(&cx, &map, cat, &Hooks { cancel, ..Hooks::none() })
}

/// That each named field has one value per vertex: callers holding views of
/// arrays check this before copying them (a broadcast array of `2³¹` values
/// costs nothing until it is copied).
pub fn check_field_lengths(n_vertices: usize, lengths: [(&str, usize); 2]) -> Result<()> {
    for (name, len) in lengths {
        if len != n_vertices {
            return Err(Error::Input(format!("mesh: field '{name}' has {len} values for {n_vertices} vertices")));
        }
    }
    Ok(())
}

/// The error for tetrahedron `t` naming vertex `v` (any integer, printed as
/// given: a `u64` id of `2⁶⁴ − 1` is not "vertex -1", issue 27 item 15) outside
/// `0..n_vertices`.
pub fn vertex_id_error(t: usize, v: impl std::fmt::Display, n_vertices: usize) -> Error {
    Error::Input(format!("mesh: tetrahedron {t} uses vertex {v}, but there are only {n_vertices} vertices"))
}

/// A mesh and map from raw arrays, with the checks of a file reader (see
/// [`classify_arrays`]); shared with [`crate::reeb_space::reeb_space_arrays`].
pub fn mesh_from_arrays(n_vertices: usize, tets: &[[i64; 4]], f: &[f64], g: &[f64]) -> Result<(Complex, BivariateMap)> {
    let mut ids = Vec::with_capacity(tets.len());
    for (t, tet) in tets.iter().enumerate() {
        let mut ok = [0u32; 4];
        for (slot, &v) in ok.iter_mut().zip(tet) {
            *slot = u32::try_from(v)
                .ok()
                .filter(|&v| (v as usize) < n_vertices)
                .ok_or_else(|| vertex_id_error(t, v, n_vertices))?;
        }
        ids.push(ok);
    }
    check_field_lengths(n_vertices, [("f", f.len()), ("g", g.len())])?;
    let cx = Complex::build(n_vertices, ids, "mesh")?;
    let map = BivariateMap::from_fields(f, g)?;
    Ok((cx, map))
}

/// [`classify`], reporting progress as `(stage, done, total)` from worker threads.
pub fn classify_with_progress(
    cx: &Complex,
    map: &BivariateMap,
    cat: Option<&Index>,
    progress: &(dyn Fn(Stage, u64, u64) + Sync),
) -> Result<Census> {
    classify_with(cx, map, cat, &Hooks { progress, ..Hooks::none() })
}

/// [`classify`] with the caller's [`Hooks`]. Every singular simplex is assessed
/// (signature, catalogue outcome) as soon as its outer pairing is read, and the
/// crossings are streamed a unit of grid work at a time ([`BoxGrid::visit`]), so memory holds
/// the mesh and the items, never the list of crossings nor their local data: a
/// random map on a box of `n³` cubes has `Θ(n⁶)` crossings, nearly all separated
/// (issue 27, item 14: 6.1 GB on a 25³ box before).
pub fn classify_with(cx: &Complex, map: &BivariateMap, cat: Option<&Index>, hooks: &Hooks<'_>) -> Result<Census> {
    let (progress, cancel) = (hooks.progress, hooks.cancel);
    let mesh = BivariateMesh::new(cx, map)?;
    progress(Stage::JacobiSet, 0, 2);
    let js = JacobiSet::new(&mesh);
    cancel.check()?;
    progress(Stage::JacobiSet, 1, 2);
    let jac = js.jacobi_edges();
    let bjac = js.boundary_jacobi_edges();
    let all = js.all_jacobi_edges();
    let grid = BoxGrid::new(&mesh, &all);
    progress(Stage::JacobiSet, 2, 2);
    let n_boundary_vertices = (0..cx.n_vertices() as u32)
        .filter(|&v| cx.is_boundary_vertex(v))
        .count();
    let boundary_simplices = (js.n_boundary() + n_boundary_vertices) as u64;
    // A vertex is singular iff a central edge is Jacobi (interior, or of ∂M).
    let mut singular = vec![false; cx.n_vertices()];
    for &e in &all {
        for v in cx.edges()[e as usize] {
            singular[v as usize] = true;
        }
    }
    let vertices: Vec<u32> = (0..cx.n_vertices() as u32)
        .filter(|&v| singular[v as usize] && !cx.is_boundary_vertex(v))
        .collect();
    let bvertices: Vec<u32> = (0..cx.n_vertices() as u32)
        .filter(|&v| singular[v as usize] && cx.is_boundary_vertex(v))
        .collect();
    if let Some(hook) = hooks.estimate {
        hook(&estimate(&mesh, &js, &all, &grid, [vertices.len() + bvertices.len(), all.len()])?)?;
    }
    let units = grid.units();
    let total = (vertices.len() + bvertices.len() + jac.len() + bjac.len() + units.len()) as u64;
    let done = AtomicU64::new(0);
    let separated = AtomicU64::new(0);
    // One simplex's local data: its item, assessed at once; the local data are dropped.
    let finish = |local: Option<Local>| -> Result<Option<Item>> {
        progress(Stage::Neighbourhoods, done.fetch_add(1, Ordering::Relaxed) + 1, total);
        cancel.check()?;
        match local {
            Some(l) => Ok(into_item(assess(l, cat)?, &separated)),
            None => Ok(None),
        }
    };
    let k_of = |e: u32| js.k(e);
    let kind_of = |e: u32| js.edges[e as usize].kind();
    let mut items: Vec<Item> = vertices
        .par_iter()
        .map(|&v| {
            cancel.check()?;
            let link = cx.vertex_link(v);
            let local = match vertex_local(&mesh, &link, &k_of)? {
                None => None,
                Some(l) => {
                    let outer = vertex_outer_walked(&mesh, v)?;
                    let labels = l.jacobi_labels();
                    Some(Local::Vertex { center: v, sphere: l.sphere, dtp: l.dtp, labels, partner: outer.partner })
                }
            };
            finish(local)
        })
        .filter_map(Result::transpose)
        .collect::<Result<_>>()?;
    items.par_extend(
        jac.par_iter()
            .map(|&e| {
                cancel.check()?;
                let ty = &js.edges[e as usize];
                let k = ty.k.ok_or_else(|| Error::Internal(format!("Jacobi edge {e} has no type")))?;
                let outer = edge_outer_walked(&mesh, ty)?;
                finish(Some(Local::Edge { edge: ty.link.edge, k, partner: outer.partner }))
            })
            .filter_map(Result::transpose)
            .collect::<Result<Vec<_>>>()?,
    );
    items.par_extend(
        bvertices
            .par_iter()
            .map(|&v| {
                cancel.check()?;
                let link = cx.vertex_link(v);
                let local = match boundary_vertex_local(&mesh, &link, &kind_of)? {
                    None => None,
                    Some(l) => {
                        let outer = vertex_outer_walked(&mesh, v)?;
                        Some(Local::BoundaryVertex { center: v, disk: l.disk, dtp: l.dtp, partner: outer.partner })
                    }
                };
                finish(local)
            })
            .filter_map(Result::transpose)
            .collect::<Result<Vec<_>>>()?,
    );
    items.par_extend(
        bjac.par_iter()
            .map(|&e| {
                cancel.check()?;
                let ty = &js.edges[e as usize];
                let outer = edge_outer_walked(&mesh, ty)?;
                finish(Some(boundary_edge_local(ty, outer.partner)?))
            })
            .filter_map(Result::transpose)
            .collect::<Result<Vec<_>>>()?,
    );
    // Crossings a unit of the grid at a time, each assessed as it is found; one
    // separated by its edge types whatever its outer pairing is only counted (on
    // a random map nearly all of them).
    items.par_extend(
        units
            .into_par_iter()
            .map(|unit| -> Result<Vec<Item>> {
                let (mut out, mut failed) = (Vec::new(), None);
                let mut each = |c: Crossing| -> Result<()> {
                    let (t1, t2) = (&js.edges[c.e1 as usize], &js.edges[c.e2 as usize]);
                    if separated_by_edges(t1, t2)? {
                        separated.fetch_add(1, Ordering::Relaxed);
                        return Ok(());
                    }
                    let outer = crossing_outer_walked(&mesh, &c, t1, t2)?;
                    if let Some(it) = into_item(assess(crossing_local(t1, t2, outer.partner)?, cat)?, &separated) {
                        out.push(it);
                    }
                    Ok(())
                };
                grid.visit(&unit, &|_, _| true, cancel, &mut |c| {
                    if failed.is_none() {
                        failed = each(c).err();
                    }
                });
                if let Some(e) = failed {
                    return Err(e);
                }
                finish(None)?;
                Ok(out)
            })
            .collect::<Result<Vec<_>>>()?
            .into_iter()
            .flatten()
            .collect::<Vec<_>>(),
    );
    progress(Stage::Signatures, 0, 1);
    census_order(&mut items);
    progress(Stage::Signatures, 1, 1);
    Ok(Census { items, boundary_simplices, separated_crossings: separated.into_inner() })
}

/// The local data of a Jacobi edge of `∂M` with its outer pairing.
fn boundary_edge_local(ty: &EdgeType, partner: Vec<Partner>) -> Result<Local> {
    let [a, b] = ty.link.edge;
    match (ty.kind(), ty.v0_side()) {
        (EdgeKind::Boundary(j), Some(side)) => {
            Ok(Local::BoundaryEdge { edge: ty.link.edge, j, first_above: side == Sign::Positive, partner })
        }
        _ => Err(Error::Internal(format!("edge {a}-{b} is listed in ∂M without a link path"))),
    }
}

/// A crossing's edge as the engine sees it: interior of type `k`, or in `∂M`.
fn crossing_edge(t: &EdgeType) -> Result<CrossingEdge> {
    match (t.kind(), t.v0_side()) {
        (EdgeKind::Interior(k), _) => Ok(CrossingEdge::Interior { k }),
        (EdgeKind::Boundary(j), Some(side)) => Ok(CrossingEdge::Boundary { j, first_above: side == Sign::Positive }),
        (EdgeKind::Boundary(_), None) => {
            let [a, b] = t.link.edge;
            Err(Error::Internal(format!("edge {a}-{b} is listed in ∂M without a link path")))
        }
    }
}

/// Whether [`assess`] makes the crossing of edges of types `t1`, `t2`
/// [`Entry::Separated`] without reading its outer pairing: two interior edges one
/// of which is definite (`k = 0`: its singular fiber is a point, thesis §7.2), or
/// an edge of `∂M` and an edge without exit points (Lemma B11,
/// [`crate::predict::crossing_separated_by_edges`], which also refuses the edge
/// types `predict_marked` refuses). On the smooth box most crossings are such,
/// and walking their outer fibers was most of `classify`'s time
/// (docs/PERFORMANCE.md).
fn separated_by_edges(t1: &EdgeType, t2: &EdgeType) -> Result<bool> {
    match (crossing_edge(t1)?, crossing_edge(t2)?) {
        (CrossingEdge::Interior { k }, CrossingEdge::Interior { k: m }) => Ok(k == 0 || m == 0),
        (e1, e2) => crate::predict::crossing_separated_by_edges(e1, e2),
    }
}

/// The local data of a crossing with its outer pairing: two interior edges, or
/// at least one edge of `∂M`.
fn crossing_local(t1: &EdgeType, t2: &EdgeType, partner: Vec<Partner>) -> Result<Local> {
    let (e1, e2) = (crossing_edge(t1)?, crossing_edge(t2)?);
    let edges = [t1.link.edge, t2.link.edge];
    Ok(match (e1, e2) {
        (CrossingEdge::Interior { k }, CrossingEdge::Interior { k: m }) => Local::Crossing { edges, k, m, partner },
        _ => Local::BoundaryCrossing { edges, e: [e1, e2], partner },
    })
}

/// [`classify`] from whole-mesh fibers: every interior vertex's outer pairing by
/// [`vertex_outer`] (singular or not), edge types one by one, outer pairings by
/// [`edge_outer`] and [`crossing_outer`] — the data [`crate::bivariate::neighbourhood::survey`] hands to `verify`,
/// without its walk probes. O(T) per simplex: the reference for tests; use
/// [`classify`].
pub fn classify_reference(
    cx: &Complex,
    map: &BivariateMap,
    cat: Option<&Index>,
) -> Result<Census> {
    let mesh = BivariateMesh::new(cx, map)?;
    let types: Vec<_> = (0..cx.n_edges() as u32).map(|e| edge_type(&mesh, e)).collect();
    let k_of = |e: u32| types[e as usize].k;
    let kind_of = |e: u32| types[e as usize].kind();
    let mut locals = Vec::new();
    let mut boundary = 0u64;
    for v in 0..cx.n_vertices() as u32 {
        let outer = vertex_outer(&mesh, v)?;
        if cx.is_boundary_vertex(v) {
            boundary += 1;
            if let Some(l) = boundary_vertex_local(&mesh, &outer.link, &kind_of)? {
                locals.push(Local::BoundaryVertex { center: v, disk: l.disk, dtp: l.dtp, partner: outer.partner });
            }
            continue;
        }
        if let Some(l) = vertex_local(&mesh, &outer.link, &k_of)? {
            let labels = l.jacobi_labels();
            locals.push(Local::Vertex {
                center: v,
                sphere: l.sphere,
                dtp: l.dtp,
                labels,
                partner: outer.partner,
            });
        }
    }
    boundary += types.iter().filter(|t| t.on_boundary()).count() as u64;
    let jac: Vec<u32> = types.iter().filter(|t| t.is_jacobi()).map(|t| t.edge).collect();
    for &e in &jac {
        let o = edge_outer(&mesh, e)?;
        locals.push(Local::Edge {
            edge: o.ty.link.edge,
            k: o.ty.k.unwrap_or(0),
            partner: o.partner,
        });
    }
    let bjac: Vec<u32> = types.iter().filter(|t| t.is_boundary_jacobi()).map(|t| t.edge).collect();
    for &e in &bjac {
        let o = edge_outer(&mesh, e)?;
        locals.push(boundary_edge_local(&o.ty, o.partner)?);
    }
    let all: Vec<u32> = jac.iter().chain(&bjac).copied().collect();
    for c in crossings(&mesh, &all) {
        let o = crossing_outer(&mesh, &c)?;
        let [t1, t2] = &o.edges;
        locals.push(crossing_local(t1, t2, o.partner)?);
    }
    assemble(locals, cat, boundary, 0)
}
