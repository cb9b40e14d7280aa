//! Which work each part of a split run owns, and the check that a set of part
//! files is exactly such a split (docs/SPLIT-RUNS.md).
//!
//! `merge` adds multiplicities and certificates, so parts that overlap, lack
//! entries, or carry certificates of work they did not do would silently give a
//! wrong catalogue (or fail the whole-run certificate check as if reebcat had a
//! bug). Every part is a sealed file, but a seal only proves the file is
//! internally consistent, not that it is the part it claims to be. So before
//! merging, [`check_split`] recomputes, with the enumeration's own numbering of
//! work items ([`work_items`]), what part `I/N` owns, and checks each part file
//! against it and against its own certificates:
//!
//! * parts `1/N … N/N` each exactly once, all with the same bounds;
//! * the edge and crossing certificates of a part are exactly those of the types
//!   it owns; a sphere's vertex counts are zero unless it owns one of its items;
//! * every entry is well formed: its id and class are those of its signature, the
//!   signature is canonical, and its type is one the part owns;
//! * per type, the entries' multiplicities add up to the certificates' raw
//!   counts (edges: the pairings; crossings: the pairings less the separated
//!   ones; vertex degree `n`: the raw configurations less the Jacobi-free ones);
//! * an entry (only vertex entries can) in several parts has the same data in each.
//!
//! What stays unchecked: how a sphere's DTP orbits are split among the parts that
//! share its items (that needs the enumeration); the merged totals catch it.

use std::collections::{BTreeMap, BTreeSet};

use super::model::{Bounds, Catalogue, Entry, Kind};
use crate::enumerate::{parse_part, sphere_text, PREFIX_LEN};
use crate::error::{Error, Result};

/// One work item of a run, as `enumerate::run` numbers them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum WorkItem {
    /// Edges of type `k`.
    Edge(u32),
    /// Crossings of type `(k, m)`.
    Crossing(u32, u32),
    /// Vertex degree `n`, the sphere (as its text) and a DTP prefix index.
    Vertex(u32, String, usize),
    /// Edges of type `k` reaching the boundary.
    EdgeBoundary(u32),
    /// Crossings of type `(k, m)` reaching the boundary.
    CrossingBoundary(u32, u32),
    /// Edges of `∂M` of type `j`.
    BoundaryEdge(u32),
    /// Crossings with an edge of `∂M`, by labels `(a, b)`.
    BoundaryCrossing(u32, u32),
    /// Interior vertices of degree `n` reaching `∂M`.
    VertexBoundary(u32),
    /// Vertices of `∂M` of degree `n`.
    BoundaryVertex(u32),
}

/// The work items of a run with bounds `b`, in the enumeration's order: edge
/// types `0, 2, …, E/2`, crossing types `(k, m)` with `2 ≤ k ≤ m ≤ X`, then per
/// vertex degree `4 … V` each sphere type times each DTP prefix, then the
/// boundary kinds ([`crate::enumerate::boundary_items`]). Part `I/N`
/// owns the items whose position is `I − 1 (mod N)`.
pub fn work_items(b: &Bounds) -> Vec<WorkItem> {
    let mut items: Vec<WorkItem> = std::iter::once(0).chain(2..=b.edge_degree / 2).map(WorkItem::Edge).collect();
    for k in 2..=b.crossing_type {
        for m in k..=b.crossing_type {
            items.push(WorkItem::Crossing(k, m));
        }
    }
    for n in 4..=b.vertex_degree as usize {
        let prefixes = crate::dtp::enumerate::prefixes(n, PREFIX_LEN.min(n - 2)).len();
        for s in crate::sphere::generate::all_spheres(n) {
            let text = sphere_text(&s);
            for p in 0..prefixes {
                items.push(WorkItem::Vertex(n as u32, text.clone(), p));
            }
        }
    }
    let (edges, crossings) = crate::enumerate::boundary_items(b);
    items.extend(edges.into_iter().map(|k| WorkItem::EdgeBoundary(k as u32)));
    items.extend(crossings.into_iter().map(|(k, m)| WorkItem::CrossingBoundary(k as u32, m as u32)));
    items.extend(crate::enumerate::boundary_edge_items(b).into_iter().map(|j| WorkItem::BoundaryEdge(j as u32)));
    items.extend(crate::enumerate::boundary_crossing_items(b).iter().map(|(e1, e2)| {
        let (a, b) = crate::enumerate::boundary_crossing_key(e1, e2);
        WorkItem::BoundaryCrossing(a, b)
    }));
    items.extend((4..=b.vertex_boundary_degree).map(WorkItem::VertexBoundary));
    items.extend((3..=b.boundary_vertex_degree).map(WorkItem::BoundaryVertex));
    items
}

/// What one part owns.
#[derive(Default)]
struct Owned {
    edges: BTreeSet<u32>,
    crossings: BTreeSet<(u32, u32)>,
    edge_boundary: BTreeSet<u32>,
    crossing_boundary: BTreeSet<(u32, u32)>,
    /// The kinds of `∂M` and the vertices reaching it: their group keys.
    marked: BTreeSet<(Kind, u32, u32)>,
    /// Vertex degree → the spheres with at least one owned item.
    spheres: BTreeMap<u32, BTreeSet<String>>,
    /// The vertex degrees of which some work item belongs to another part: this
    /// part's closed vertex certificate of such a degree counts its share only.
    shared_degrees: BTreeSet<u32>,
}

fn owned(items: &[WorkItem], i: u32, n: u32) -> Owned {
    let mut o = Owned::default();
    for (j, item) in items.iter().enumerate() {
        if let WorkItem::Vertex(d, _, _) = item {
            if j % n as usize != i as usize - 1 {
                o.shared_degrees.insert(*d);
            }
        }
    }
    for item in items.iter().skip(i as usize - 1).step_by(n as usize) {
        match item {
            WorkItem::Edge(k) => {
                o.edges.insert(*k);
            }
            WorkItem::Crossing(k, m) => {
                o.crossings.insert((*k, *m));
            }
            WorkItem::Vertex(d, s, _) => {
                o.spheres.entry(*d).or_default().insert(s.clone());
            }
            WorkItem::EdgeBoundary(k) => {
                o.edge_boundary.insert(*k);
            }
            WorkItem::CrossingBoundary(k, m) => {
                o.crossing_boundary.insert((*k, *m));
            }
            WorkItem::BoundaryEdge(j) => {
                o.marked.insert((Kind::BoundaryEdge, *j, 0));
            }
            WorkItem::BoundaryCrossing(a, b) => {
                o.marked.insert((Kind::BoundaryCrossing, *a, *b));
            }
            WorkItem::VertexBoundary(n) => {
                o.marked.insert((Kind::VertexBoundary, *n, 0));
            }
            WorkItem::BoundaryVertex(n) => {
                o.marked.insert((Kind::BoundaryVertex, *n, 0));
            }
        }
    }
    o
}

/// Checks that `parts` (file name, catalogue) are the parts `1/N … N/N` of one
/// split run, each carrying exactly its own work (see the module doc). Errors are
/// input errors naming the offending file.
pub fn check_split(parts: &[(String, &Catalogue)]) -> Result<()> {
    let Some((first_name, first)) = parts.first() else {
        return Err(Error::Input("nothing to merge".into()));
    };
    let mut index: Vec<(u32, u32)> = Vec::new();
    for (name, cat) in parts {
        let bad = |m: String| Error::Input(format!("{name}: {m}"));
        if cat.bounds != first.bounds {
            return Err(bad(format!("run with bounds {:?}, but {first_name} with {:?}", cat.bounds, first.bounds)));
        }
        let (i, n) = match &cat.part {
            Some(p) => parse_part(p).map_err(|e| bad(e.to_string()))?,
            None => (1, 1),
        };
        if n != index.first().map_or(n, |x| x.1) {
            return Err(bad(format!("part {i}/{n}, but {first_name} is a part of {}", index[0].1)));
        }
        if let Some(j) = index.iter().position(|x| x.0 == i) {
            return Err(bad(format!("part {i}/{n} is given twice (also {})", parts[j].0)));
        }
        index.push((i, n));
    }
    let n = index[0].1;
    let missing: Vec<String> = (1..=n).filter(|i| !index.iter().any(|x| x.0 == *i)).map(|i| format!("{i}/{n}")).collect();
    if !missing.is_empty() {
        return Err(Error::Input(format!("merge needs every part of the split run; missing {}", missing.join(", "))));
    }
    let items = work_items(&first.bounds);
    let mut seen: BTreeMap<&str, (&str, &Entry)> = BTreeMap::new();
    for ((name, cat), &(i, _)) in parts.iter().zip(&index) {
        let bad = |m: String| Error::Input(format!("{name} (part {i}/{n}): {m}"));
        let own = owned(&items, i, n);
        check_certificates(cat, &own).map_err(bad)?;
        check_entries(cat, &own).map_err(bad)?;
        for e in &cat.entries {
            if let Some((other, f)) = seen.insert(&e.id, (name, e)) {
                if e.kind != Kind::Vertex || !same_class_data(e, f) {
                    return Err(bad(format!("entry {} is also in {other}, with different data", e.id)));
                }
            }
        }
    }
    Ok(())
}

/// The certificates of one part against what it owns.
fn check_certificates(cat: &Catalogue, own: &Owned) -> std::result::Result<(), String> {
    let c = &cat.certificates;
    let edges: Vec<u32> = c.edges.iter().map(|e| e.k).collect();
    if edges != own.edges.iter().copied().collect::<Vec<_>>() {
        return Err(format!("carries edge certificates for k = {edges:?}, but owns the edge types {:?}", own.edges));
    }
    let crossings: Vec<(u32, u32)> = c.crossings.iter().map(|x| (x.k, x.m)).collect();
    if crossings != own.crossings.iter().copied().collect::<Vec<_>>() {
        return Err(format!(
            "carries crossing certificates for {crossings:?}, but owns the crossing types {:?}",
            own.crossings
        ));
    }
    let eb: Vec<u32> = c.edge_boundary.iter().map(|e| e.k).collect();
    if eb != own.edge_boundary.iter().copied().collect::<Vec<_>>() {
        return Err(format!("carries edge_boundary certificates for k = {eb:?}, but owns {:?}", own.edge_boundary));
    }
    let xb: Vec<(u32, u32)> = c.crossing_boundary.iter().map(|x| (x.k, x.m)).collect();
    if xb != own.crossing_boundary.iter().copied().collect::<Vec<_>>() {
        return Err(format!("carries crossing_boundary certificates for {xb:?}, but owns {:?}", own.crossing_boundary));
    }
    let mut carried: Vec<(Kind, u32, u32)> = c.boundary_edge.iter().map(|x| (Kind::BoundaryEdge, x.j, 0)).collect();
    carried.extend(c.boundary_crossing.iter().map(|x| (Kind::BoundaryCrossing, x.a, x.b)));
    carried.extend(c.vertex_boundary.iter().map(|x| (Kind::VertexBoundary, x.n, 0)));
    carried.extend(c.boundary_vertex.iter().map(|x| (Kind::BoundaryVertex, x.n, 0)));
    carried.sort();
    if carried != own.marked.iter().copied().collect::<Vec<_>>() {
        return Err(format!("carries certificates of the kinds of the boundary for {carried:?}, but owns {:?}", own.marked));
    }
    let degrees: Vec<u32> = c.vertices.iter().map(|v| v.n).collect();
    let want: Vec<u32> = (4..=cat.bounds.vertex_degree).collect();
    if degrees != want {
        return Err(format!("has vertex certificates for degrees {degrees:?}, expected {want:?}"));
    }
    for v in &c.vertices {
        let mine = own.spheres.get(&v.n);
        for s in &v.per_sphere {
            let zero = s.dtp_orbits == 0 && s.dtp_orbit_sum == 0 && s.raw_configurations == 0;
            if !zero && !mine.is_some_and(|m| m.contains(&s.sphere)) {
                return Err(format!("carries vertex counts of degree {} for sphere [{}], which it does not own", v.n, s.sphere));
            }
        }
        let raw: u64 = v.per_sphere.iter().map(|s| s.raw_configurations).sum();
        if raw != v.raw_configurations || v.jacobi_free > raw {
            return Err(format!("degree {}: the raw configuration counts do not add up", v.n));
        }
    }
    Ok(())
}

/// The entries of one part: well formed, owned, and adding up to the certificates.
fn check_entries(cat: &Catalogue, own: &Owned) -> std::result::Result<(), String> {
    let mut totals: BTreeMap<(Kind, u32, u32), u64> = BTreeMap::new();
    for e in &cat.entries {
        let key = match (e.kind, e.k, e.m, e.n) {
            (Kind::Edge, Some(k), None, None) if own.edges.contains(&k) => (Kind::Edge, k, 0),
            (Kind::Crossing, Some(k), Some(m), None) if own.crossings.contains(&(k, m)) => (Kind::Crossing, k, m),
            (Kind::Vertex, None, None, Some(n)) if own.spheres.contains_key(&n) => (Kind::Vertex, n, 0),
            (Kind::EdgeBoundary, Some(k), None, None) if own.edge_boundary.contains(&k) => (Kind::EdgeBoundary, k, 0),
            (Kind::CrossingBoundary, Some(k), Some(m), None) if own.crossing_boundary.contains(&(k, m)) => {
                (Kind::CrossingBoundary, k, m)
            }
            _ if own.marked.contains(&super::build::group_key(e)) => super::build::group_key(e),
            _ => return Err(format!("entry {} is of a type this part does not own", e.id)),
        };
        let not_canonical = !e.kind.is_marked() && e.signature.graph.canonical() != e.signature.graph;
        if let Some(m) = super::build::derived_mismatch(e).or(not_canonical.then_some("its signature is not canonical")) {
            return Err(format!("entry {}: {m} (the entry was edited)", e.id));
        }
        let m = &e.multiplicity;
        let t = totals.entry(key).or_default();
        *t = m.orientable.checked_add(m.non_orientable).and_then(|x| t.checked_add(x)).ok_or("multiplicities overflow")?;
    }
    let total = |key| totals.get(&key).copied().unwrap_or(0);
    for (key, want) in super::verify::multiplicity_targets(&cat.certificates) {
        // The interior vertices reaching `∂M` of degree n add up to their row less
        // the closed vertices' configurations of degree n (Lemma B10), which a part
        // sharing that degree counts only its share of (issue 27, item 10): `catalog
        // merge` checks the merged catalogue against the whole run's rows instead
        // (`verify::check_multiplicities`).
        if key.0 == Kind::VertexBoundary && own.shared_degrees.contains(&key.1) {
            continue;
        }
        if want != Some(total(key)) {
            return Err(format!(
                "the {} entries of type {}/{} have total multiplicity {}, but the certificates count {}",
                key.0.as_str(),
                key.1,
                key.2,
                total(key),
                want.map_or("a negative number".to_string(), |w| w.to_string())
            ));
        }
    }
    Ok(())
}

/// Whether two entries with one id agree on everything but the per-part counts
/// (multiplicity, representative) and what merge recomputes (name, transitions).
fn same_class_data(a: &Entry, b: &Entry) -> bool {
    (&a.kind, &a.k, &a.m, &a.n, &a.jacobi_type, &a.sheets, &a.class, &a.equivalent_to, &a.signature)
        == (&b.kind, &b.k, &b.m, &b.n, &b.jacobi_type, &b.sheets, &b.class, &b.equivalent_to, &b.signature)
}
