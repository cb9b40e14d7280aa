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
use super::model::{BoundaryVertexCert, Bounds, Catalogue, Certificates, Entry, Kind, VertexCert};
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
            let b = &self.bounds;
            format!(
                "; boundary kinds: edge_boundary type <= {}, crossing_boundary points <= {}, boundary_edge j <= {}, boundary_crossing points <= {}, vertex_boundary degree <= {}, boundary_vertex degree <= {}",
                b.edge_boundary_type,
                b.crossing_boundary_points,
                b.boundary_edge_sides,
                b.boundary_crossing_points,
                b.vertex_boundary_degree,
                b.boundary_vertex_degree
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
    if !matches!(e.kind, Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex) && !r.dtp.is_empty() {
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
    use crate::enumerate::{boundary_edge, crossing_boundary, edge_boundary, vertex_boundary};
    let (k, m) = (e.k.unwrap_or(0) as usize, e.m.unwrap_or(0) as usize);
    let r = &e.representative;
    let Some(o) = super::build::partner_of_pairs(&r.pairing, super::build::points_of_pairs(&r.pairing)) else {
        return Ok(false);
    };
    let reaches = o.iter().enumerate().any(|(x, &y)| x == y as usize);
    let marked = match e.kind {
        Kind::EdgeBoundary | Kind::CrossingBoundary if o.len() != 2 * (k + m) || !reaches => return Ok(false),
        Kind::EdgeBoundary => edge_boundary::signature(k as u8, &edge_boundary::evaluate(k, &o)?),
        Kind::CrossingBoundary => {
            let c = crossing_boundary::evaluate(k, m, &o)?;
            if !c.connected() {
                return Ok(false);
            }
            crossing_boundary::signature(k as u8, m as u8, &c)
        }
        Kind::BoundaryEdge => match boundary_edge::signature(k, &boundary_edge::evaluate(k, true, &o)?) {
            Some(g) => g,
            None => return Ok(false),
        },
        Kind::BoundaryCrossing => {
            let (Some(e1), Some(e2)) = (crossing_edge_of_label(k), crossing_edge_of_label(m)) else {
                return Ok(false);
            };
            let c = crossing_boundary::evaluate_edges(e1, e2, &o)?;
            if !c.connected() {
                return Ok(false);
            }
            crossing_boundary::signature(e1.label(), e2.label(), &c)
        }
        Kind::VertexBoundary | Kind::BoundaryVertex => {
            let d: crate::dtp::Dtp = r.dtp.parse()?;
            let sf = if e.kind == Kind::BoundaryVertex {
                crate::fiber::star::StarFiber::for_disk(&crate::disk::Disk::from_code(&r.domain)?, &d)
            } else {
                if !reaches {
                    return Ok(false);
                }
                crate::fiber::star::StarFiber::new(&crate::sphere::Sphere::from_code(&r.domain)?, &d)
            };
            match vertex_boundary::signature(&sf, &o)? {
                Some(g) => g,
                None => return Ok(false),
            }
        }
        _ => return Ok(false),
    };
    let canon = marked.canonical().map_err(|x| Error::Internal(format!("entry {}: {x}", e.id)))?;
    Ok(canon.to_text() == e.signature.text)
}

/// The crossing edge of a Jacobi label (an interior type, or an edge of `∂M` with
/// `v_0` above, as the enumeration takes them).
fn crossing_edge_of_label(label: usize) -> Option<crate::enumerate::crossing_boundary::CrossingEdge> {
    use crate::enumerate::crossing_boundary::CrossingEdge;
    let l = u8::try_from(label).ok()?;
    Some(match crate::jacobi::boundary_type_of_label(l) {
        Some(j) => CrossingEdge::Boundary { j: u32::from(j), first_above: true },
        None => CrossingEdge::Interior { k: u32::from(l) },
    })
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
    if take(Kind::BoundaryEdge) {
        let inside = |e: &&super::model::BoundaryEdgeCert| b.contains(&super::model::Site::BoundaryEdge { j: e.j });
        rows.extend(c.boundary_edge.iter().filter(inside).map(|e| serde_json::json!(e)));
    }
    if take(Kind::BoundaryCrossing) {
        let inside =
            |x: &&super::model::BoundaryCrossingCert| b.contains(&super::model::Site::BoundaryCrossing { a: x.a, b: x.b });
        rows.extend(c.boundary_crossing.iter().filter(inside).map(|x| serde_json::json!(x)));
    }
    if take(Kind::VertexBoundary) {
        let inside = |v: &&super::model::BoundaryVertexCert| b.contains(&super::model::Site::VertexBoundary { n: v.n });
        rows.extend(c.vertex_boundary.iter().filter(inside).map(|v| serde_json::json!(v)));
    }
    if take(Kind::BoundaryVertex) {
        let inside = |v: &&super::model::BoundaryVertexCert| b.contains(&super::model::Site::BoundaryVertex { n: v.n });
        rows.extend(c.boundary_vertex.iter().filter(inside).map(|v| serde_json::json!(v)));
    }
    rows
}

/// What the entries of each group (kind and parameters) must add up to, by the
/// certificates, for every kind (`None`: the certificate is inconsistent): edges,
/// every pairing; crossings, all but the separated ones; vertices, all but the
/// Jacobi-free configurations; interior edges and crossings reaching `∂M`, the
/// partial pairings less the perfect (and separated) ones; the other boundary
/// kinds, [`marked_multiplicity_targets`].
pub fn multiplicity_targets(c: &Certificates) -> Vec<((Kind, u32, u32), Option<u64>)> {
    let mut expect: Vec<((Kind, u32, u32), Option<u64>)> = Vec::new();
    expect.extend(c.edges.iter().map(|x| ((Kind::Edge, x.k, 0), Some(x.pairings))));
    expect.extend(c.crossings.iter().map(|x| ((Kind::Crossing, x.k, x.m), x.pairings.checked_sub(x.separated))));
    expect.extend(c.vertices.iter().map(|v| ((Kind::Vertex, v.n, 0), v.raw_configurations.checked_sub(v.jacobi_free))));
    expect.extend(c.edge_boundary.iter().map(|x| ((Kind::EdgeBoundary, x.k, 0), x.partial_pairings.checked_sub(x.perfect))));
    expect.extend(c.crossing_boundary.iter().map(|x| {
        let want = x.partial_pairings.checked_sub(x.perfect).and_then(|t| t.checked_sub(x.separated));
        ((Kind::CrossingBoundary, x.k, x.m), want)
    }));
    expect.extend(marked_multiplicity_targets(c));
    expect
}

/// What the entries of each group of the kinds of `∂M` and the vertices reaching
/// it must add up to, by their certificates (`None`: the certificate is
/// inconsistent). Edges of `∂M`: every partial pairing is a class (`j ≠ 1`,
/// Lemma B7); crossings with them: all but the separated ones (Lemma B11); vertex
/// kinds: every configuration of a star with a Jacobi direction, less (for the
/// interior vertices reaching `∂M`) the perfect pairings, which are the closed
/// kind `vertex` (Lemma B10) — see [`vertex_kind_target`].
pub fn marked_multiplicity_targets(c: &Certificates) -> Vec<((Kind, u32, u32), Option<u64>)> {
    let mut v: Vec<((Kind, u32, u32), Option<u64>)> =
        c.boundary_edge.iter().map(|x| ((Kind::BoundaryEdge, x.j, 0), Some(x.partial_pairings))).collect();
    v.extend(
        c.boundary_crossing
            .iter()
            .map(|x| ((Kind::BoundaryCrossing, x.a, x.b), x.partial_pairings.checked_sub(x.separated))),
    );
    v.extend(c.boundary_vertex.iter().map(|x| ((Kind::BoundaryVertex, x.n, 0), vertex_kind_target(x, None))));
    v.extend(c.vertex_boundary.iter().map(|x| {
        let closed = c.vertices.iter().find(|v| v.n == x.n);
        ((Kind::VertexBoundary, x.n, 0), closed.and_then(|v| vertex_kind_target(x, Some(v))))
    }));
    v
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
    for (key, want) in marked_multiplicity_targets(c) {
        let got = sum(&|y| super::build::group_key(y) == key);
        // A vertex_boundary row without the closed row of its degree has no target.
        let untargeted = key.0 == Kind::VertexBoundary && !c.vertices.iter().any(|v| v.n == key.1);
        if want != Some(got) && !untargeted {
            return Err(Error::Catalog(format!(
                "{} {}/{}: multiplicities sum to {got}, certificates say {}",
                key.0.as_str(),
                key.1,
                key.2,
                want.map_or("an inconsistent count".to_string(), |w| w.to_string())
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
    Ok(c.edges.len()
        + c.crossings.len()
        + c.vertices.len()
        + c.edge_boundary.len()
        + c.crossing_boundary.len()
        + c.boundary_edge.len()
        + c.boundary_crossing.len()
        + c.vertex_boundary.len()
        + c.boundary_vertex.len())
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
    // Compared as they are computed: a copy of the entries would be GBs at degree 9.
    if let Some(i) = super::simplify::first_with_other_transitions(&cat.entries) {
        return Err(err(format!("entry {}: stored transitions differ from the recomputed ones", cat.entries[i].id)));
    }
    let transitions = cat.entries.iter().map(|e| e.transitions.len()).sum();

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
            Kind::BoundaryEdge => (b.vertex_degree, b.boundary_edge_sides) = (0, keep.boundary_edge_sides),
            Kind::BoundaryCrossing => {
                (b.vertex_degree, b.boundary_crossing_points) = (0, keep.boundary_crossing_points)
            }
            Kind::VertexBoundary => (b.vertex_degree, b.vertex_boundary_degree) = (0, keep.vertex_boundary_degree),
            Kind::BoundaryVertex => (b.vertex_degree, b.boundary_vertex_degree) = (0, keep.boundary_vertex_degree),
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

/// What the entries of one degree of a vertex kind meeting `∂M` add up to: the raw
/// configurations less those of the Jacobi-free stars, and for the interior
/// vertices reaching `∂M` (`closed`: the closed vertex row of that degree) less the
/// perfect pairings, which are the closed kind `vertex`. A Jacobi-free star is a
/// regular point: its fiber is one arc, with no exit triangle in a disk link
/// (from `∂M` to `∂M`: one configuration) and two in a sphere link (one perfect
/// pairing, counted in the closed row, and one sending both to `∂M`), so either
/// way it has one configuration besides the perfect ones. `None` when negative.
pub fn vertex_kind_target(x: &BoundaryVertexCert, closed: Option<&VertexCert>) -> Option<u64> {
    let singular = x.raw_configurations.checked_sub(x.jacobi_free)?;
    match closed {
        None => Some(singular),
        Some(v) => singular.checked_sub(v.raw_configurations),
    }
}
