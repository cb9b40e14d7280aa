//! `catalog verify`: a catalogue file is only as good as its reproduction.
//!
//! [`verify`] re-runs the enumeration for the file's bounds (or a subset / lower
//! vertex bound), compares entries and certificates field by field, rechecks the
//! certificates against the closed formulas of [`super::certfiles`] and the
//! multiplicities against the certificates, recomputes the transitions, and
//! optionally checks the certificate data files. The first difference is the error.
//!
//! Complexity: that of the enumeration for the chosen bounds.

use std::path::PathBuf;

use serde_json::Value;

use super::certfiles;
use super::model::{Bounds, Catalogue, Certificates, Entry, Kind};
use crate::enumerate::{self, Config};
use crate::error::{Error, Result};

/// What to verify.
#[derive(Clone, Debug, Default)]
pub struct VerifyOptions {
    /// Only this kind of entry.
    pub subset: Option<Kind>,
    /// Re-run vertices only up to this degree (at most the file's).
    pub max_vertex_degree: Option<u32>,
    /// A folder with the certificate data files to check as well.
    pub certificates: Option<PathBuf>,
}

/// What was checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VerifyReport {
    /// The bounds re-run.
    pub bounds: Bounds,
    /// The kind verified, if only one.
    pub subset: Option<Kind>,
    /// Entries reproduced exactly.
    pub entries: usize,
    /// Certificate rows (edges, crossings, vertex degrees) reproduced and checked.
    pub certificates: usize,
    /// Transitions recomputed.
    pub transitions: usize,
    /// Rows of certificate data files checked (0 without `certificates`).
    pub certificate_file_rows: usize,
}

impl VerifyReport {
    /// One summary line.
    pub fn summary(&self) -> String {
        format!(
            "verified: {} {}entries and {} certificate rows reproduced (vertex degree <= {}, edge degree <= {}, crossing type <= {}), {} transitions recomputed, {} certificate file rows checked",
            self.entries,
            self.subset.map(|k| format!("{} ", k.as_str())).unwrap_or_default(),
            self.certificates,
            self.bounds.vertex_degree,
            self.bounds.edge_degree,
            self.bounds.crossing_type,
            self.transitions,
            self.certificate_file_rows
        ) + &if self.bounds.has_boundary_kinds() {
            format!(
                "; boundary kinds: edge_boundary type <= {}, crossing_boundary points <= {}",
                self.bounds.edge_boundary_type, self.bounds.crossing_boundary_points
            )
        } else {
            String::new()
        }
    }
}

fn in_bounds(e: &Entry, b: &Bounds) -> bool {
    match e.kind {
        Kind::Edge => e.k.is_some_and(|k| 2 * k <= b.edge_degree.max(1)),
        Kind::Crossing => e.m.is_some_and(|m| m <= b.crossing_type),
        Kind::Vertex => e.n.is_some_and(|n| n <= b.vertex_degree),
        _ => b.contains(&e.site()),
    }
}

/// The first field in which two entries differ, as `id.field: a != b`.
fn entry_difference(a: &Entry, b: &Entry, skip_transitions: bool) -> Option<String> {
    let (va, vb) = (serde_json::to_value(a).ok()?, serde_json::to_value(b).ok()?);
    let (Value::Object(ma), Value::Object(mb)) = (&va, &vb) else {
        return None;
    };
    for (k, x) in ma {
        if skip_transitions && k == "transitions" {
            continue;
        }
        // Examples depend on the method (enumerate::Method): the file's must give
        // its entry's class, not equal the re-run's.
        if k == "representative" {
            match representative_gives_class(a) {
                Ok(true) => continue,
                Ok(false) => return Some(format!("entry {}: its representative gives another class", a.id)),
                Err(e) => return Some(format!("entry {}: its representative: {e}", a.id)),
            }
        }
        let y = mb.get(k).unwrap_or(&Value::Null);
        if x != y {
            return Some(format!(
                "entry {}: field {k}: file has {x}, re-run gives {y}",
                a.id
            ));
        }
    }
    None
}

/// Whether an entry's representative input produces the entry's canonical
/// signature graph (the engine's prediction, `predict`).
fn representative_gives_class(e: &Entry) -> crate::Result<bool> {
    let r = &e.representative;
    let pairs: Vec<String> = r.pairing.iter().map(|[x, y]| format!("{x}-{y}")).collect();
    let pairs = pairs.join(",");
    if e.kind != Kind::Vertex && !r.dtp.is_empty() {
        return Ok(false);
    }
    if e.kind.is_marked() {
        return marked_representative_gives_class(e);
    }
    let sig = match e.kind {
        Kind::Vertex => super::lookup::vertex_signature(&r.domain, &r.dtp, &pairs)?,
        Kind::Edge => super::lookup::edge_signature_of(e.k.unwrap_or(0), &pairs)?,
        Kind::Crossing => {
            let (k, m) = (e.k.unwrap_or(0), e.m.unwrap_or(0));
            let o = super::lookup::parse_pairing(&pairs, 2 * (k + m) as usize)?;
            crate::predict::predict(&crate::predict::LocalData::Crossing { k, m }, &o)?.graph().cloned()
        }
        _ => unreachable!("marked kinds are checked above"),
    };
    Ok(sig.map(|g| g.canonical()) == Some(e.signature.graph.clone()))
}

/// Whether a boundary entry's representative partial pairing gives its
/// canonical marked signature (proofs/boundary.md, Lemmas B2, B6), recomputed
/// by the evaluators of `enumerate::edge_boundary` and `crossing_boundary`.
fn marked_representative_gives_class(e: &Entry) -> crate::Result<bool> {
    use crate::enumerate::{crossing_boundary, edge_boundary};
    let (k, m) = (e.k.unwrap_or(0) as usize, e.m.unwrap_or(0) as usize);
    let points = 2 * (k + m);
    let Some(o) = super::build::partner_of_pairs(&e.representative.pairing, points) else {
        return Ok(false);
    };
    if o.iter().enumerate().all(|(x, &y)| x != y as usize) {
        return Ok(false);
    }
    let marked = if e.kind == Kind::EdgeBoundary {
        edge_boundary::signature(k as u8, &edge_boundary::evaluate(k, &o)?)
    } else {
        let c = crossing_boundary::evaluate(k, m, &o)?;
        if !c.connected() {
            return Ok(false);
        }
        crossing_boundary::signature(k as u8, m as u8, &c)
    };
    let canon = marked.canonical().map_err(|x| Error::Internal(format!("entry {}: {x}", e.id)))?;
    Ok(canon.to_text() == e.signature.text)
}

fn certificate_rows(c: &Certificates, b: &Bounds, subset: Option<Kind>) -> Vec<Value> {
    let take = |k: Kind| subset.is_none_or(|s| s == k);
    let mut rows = Vec::new();
    if take(Kind::Edge) {
        rows.extend(
            c.edges
                .iter()
                .filter(|e| 2 * e.k <= b.edge_degree.max(1))
                .map(|e| serde_json::json!(e)),
        );
    }
    if take(Kind::Crossing) {
        rows.extend(
            c.crossings
                .iter()
                .filter(|x| x.m <= b.crossing_type)
                .map(|x| serde_json::json!(x)),
        );
    }
    if take(Kind::Vertex) {
        rows.extend(
            c.vertices
                .iter()
                .filter(|v| v.n <= b.vertex_degree)
                .map(|v| serde_json::json!(v)),
        );
    }
    if take(Kind::EdgeBoundary) {
        let inside = |e: &&super::model::EdgeBoundaryCert| b.contains(&super::model::Site::EdgeBoundary { k: e.k });
        rows.extend(c.edge_boundary.iter().filter(inside).map(|e| serde_json::json!(e)));
    }
    if take(Kind::CrossingBoundary) {
        let inside = |x: &&super::model::CrossingBoundaryCert| {
            b.contains(&super::model::Site::CrossingBoundary { k: x.k, m: x.m })
        };
        rows.extend(c.crossing_boundary.iter().filter(inside).map(|x| serde_json::json!(x)));
    }
    rows
}

/// Checks the multiplicities against the certificates: every raw configuration
/// that is a singularity lands in exactly one entry.
pub fn check_multiplicities(cat: &Catalogue) -> Result<()> {
    let sum = |f: &dyn Fn(&Entry) -> bool| -> u64 {
        cat.entries
            .iter()
            .filter(|e| f(e))
            .map(|e| e.multiplicity.orientable + e.multiplicity.non_orientable)
            .sum()
    };
    let c = &cat.certificates;
    for e in &c.edges {
        let got = sum(&|x| x.kind == Kind::Edge && x.k == Some(e.k));
        if got != e.pairings {
            return Err(Error::Catalog(format!(
                "edge k={}: multiplicities sum to {got}, certificate says {} pairings",
                e.k, e.pairings
            )));
        }
    }
    for x in &c.crossings {
        let got = sum(&|y| y.kind == Kind::Crossing && y.k == Some(x.k) && y.m == Some(x.m));
        if got != x.pairings - x.separated {
            return Err(Error::Catalog(format!(
                "crossing ({},{}): multiplicities sum to {got}, certificate says {} non-separated pairings",
                x.k,
                x.m,
                x.pairings - x.separated
            )));
        }
    }
    // Boundary kinds: every partial pairing with a point sent to ∂M lands in one
    // entry, except (crossings) the separated ones.
    for e in &c.edge_boundary {
        let got = sum(&|x| x.kind == Kind::EdgeBoundary && x.k == Some(e.k));
        if Some(got) != e.partial_pairings.checked_sub(e.perfect) {
            return Err(Error::Catalog(format!(
                "edge_boundary k={}: multiplicities sum to {got}, certificate says {} - {} partial pairings",
                e.k, e.partial_pairings, e.perfect
            )));
        }
    }
    for x in &c.crossing_boundary {
        let got = sum(&|y| y.kind == Kind::CrossingBoundary && y.k == Some(x.k) && y.m == Some(x.m));
        let want = x.partial_pairings.checked_sub(x.perfect).and_then(|t| t.checked_sub(x.separated));
        if Some(got) != want {
            return Err(Error::Catalog(format!(
                "crossing_boundary ({},{}): multiplicities sum to {got}, certificate says {} - {} - {} separated",
                x.k, x.m, x.partial_pairings, x.perfect, x.separated
            )));
        }
    }
    for v in &c.vertices {
        let got = sum(&|y| y.kind == Kind::Vertex && y.n == Some(v.n));
        if got + v.jacobi_free != v.raw_configurations {
            return Err(Error::Catalog(format!(
                "n={}: multiplicities sum to {got}, plus {} Jacobi-free != {} raw configurations",
                v.n, v.jacobi_free, v.raw_configurations
            )));
        }
    }
    Ok(())
}

/// Checks every certificate row against the closed formulas (no enumeration).
pub fn check_formulas(c: &Certificates) -> Result<usize> {
    for e in &c.edges {
        certfiles::check_edge(e, "certificates")?;
    }
    for x in &c.crossings {
        certfiles::check_crossing(x, "certificates")?;
    }
    for v in &c.vertices {
        certfiles::check_vertex(v, "certificates")?;
    }
    for e in &c.edge_boundary {
        certfiles::check_edge_boundary(e, "certificates")?;
    }
    for x in &c.crossing_boundary {
        certfiles::check_crossing_boundary(x, "certificates")?;
    }
    enumerate::check_certificates(c).map_err(|e| Error::Catalog(format!("certificates: {e}")))?;
    Ok(c.edges.len() + c.crossings.len() + c.vertices.len() + c.edge_boundary.len() + c.crossing_boundary.len())
}

/// Verifies `cat` (see the module docs); `name` labels errors.
pub fn verify(cat: &Catalogue, name: &str, opts: &VerifyOptions) -> Result<VerifyReport> {
    verify_with_progress(cat, name, opts, &|_, _| {})
}

/// [`verify`], reporting the re-run's progress as (work items done, total).
pub fn verify_with_progress(
    cat: &Catalogue,
    name: &str,
    opts: &VerifyOptions,
    progress: enumerate::Progress,
) -> Result<VerifyReport> {
    let err = |m: String| Error::Catalog(format!("{name}: {m}"));
    if cat.part.is_some() {
        return Err(err(format!(
            "is part {} of a split run; merge the parts first",
            cat.part.as_deref().unwrap_or("")
        )));
    }
    check_formulas(&cat.certificates).map_err(|e| err(e.to_string()))?;
    check_multiplicities(cat).map_err(|e| err(e.to_string()))?;

    // Transitions depend only on the entries, so they are recomputed from the file.
    let mut recomputed = cat.entries.clone();
    super::simplify::add_transitions(&mut recomputed);
    let mut transitions = 0;
    for (a, b) in cat.entries.iter().zip(&recomputed) {
        if a.transitions != b.transitions {
            return Err(err(format!(
                "entry {}: stored transitions differ from the recomputed ones",
                a.id
            )));
        }
        transitions += a.transitions.len();
    }

    let mut b = cat.bounds;
    if let Some(n) = opts.max_vertex_degree {
        if n > b.vertex_degree {
            return Err(Error::Input(format!(
                "--max-vertex-degree {n} is above the file's bound {}",
                b.vertex_degree
            )));
        }
        b.vertex_degree = n;
    }
    // A subset re-runs its kind alone: the other kinds' bounds go to 0.
    if let Some(kind) = opts.subset {
        let keep = b;
        b = Bounds { vertex_degree: keep.vertex_degree, ..Bounds::default() };
        match kind {
            Kind::Vertex => {}
            Kind::Edge => (b.vertex_degree, b.edge_degree) = (0, keep.edge_degree),
            Kind::Crossing => (b.vertex_degree, b.crossing_type) = (0, keep.crossing_type),
            Kind::EdgeBoundary => (b.vertex_degree, b.edge_boundary_type) = (0, keep.edge_boundary_type),
            Kind::CrossingBoundary => {
                (b.vertex_degree, b.crossing_boundary_points) = (0, keep.crossing_boundary_points)
            }
            // Kinds without catalogue entries: nothing to re-run.
            Kind::VertexBoundary | Kind::BoundaryVertex | Kind::BoundaryEdge | Kind::BoundaryCrossing => {
                b = Bounds::default()
            }
        }
    }
    let rerun = super::build::enumerate(
        &Config {
            bounds: b,
            part: None,
            force: true,
            method: Default::default(),
        },
        progress,
    )?;
    let take = |e: &&Entry| opts.subset.is_none_or(|s| s == e.kind) && in_bounds(e, &b);
    let want: Vec<&Entry> = cat.entries.iter().filter(take).collect();
    let got: Vec<&Entry> = rerun.entries.iter().filter(take).collect();
    let whole = opts.subset.is_none() && b == cat.bounds;
    if whole && cat.conventions != rerun.conventions {
        let i = cat
            .conventions
            .iter()
            .zip(&rerun.conventions)
            .position(|(x, y)| x != y)
            .unwrap_or(0);
        return Err(err(format!(
            "conventions differ from this reebcat's (first at {i}: file has {:?}, re-run gives {:?})",
            cat.conventions.get(i),
            rerun.conventions.get(i)
        )));
    }
    for (i, (x, y)) in want.iter().zip(&got).enumerate() {
        if x.id != y.id {
            return Err(err(format!(
                "entry {i} of the selection: file has {}, re-run gives {}",
                x.id, y.id
            )));
        }
        if let Some(d) = entry_difference(x, y, !whole) {
            return Err(err(d));
        }
    }
    if want.len() != got.len() {
        let extra = if want.len() > got.len() {
            &want[got.len()].id
        } else {
            &got[want.len()].id
        };
        return Err(err(format!(
            "file has {} entries in the selection, re-run gives {} (first unmatched: {extra})",
            want.len(),
            got.len()
        )));
    }
    let (cw, cg) = (
        certificate_rows(&cat.certificates, &b, opts.subset),
        certificate_rows(&rerun.certificates, &b, opts.subset),
    );
    for (x, y) in cw.iter().zip(&cg) {
        if x != y {
            return Err(err(format!(
                "certificate differs: file has {x}, re-run gives {y}"
            )));
        }
    }
    if cw.len() != cg.len() {
        return Err(err(format!(
            "file has {} certificate rows in the selection, re-run gives {}",
            cw.len(),
            cg.len()
        )));
    }
    let certificate_file_rows = match &opts.certificates {
        Some(dir) => certfiles::check(cat, dir)?,
        None => 0,
    };
    Ok(VerifyReport {
        bounds: b,
        subset: opts.subset,
        entries: want.len(),
        certificates: cw.len(),
        transitions,
        certificate_file_rows,
    })
}
