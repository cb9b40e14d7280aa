//! The global Reeb space of a bivariate PL map (THEORY §9.3): its 2-sheets, its
//! Jacobi curves (1-sheets) and its singular points (0-sheets), each singular
//! point named by its catalogue entry.
//!
//! The method is the definition of §9.3 itself ([`arrangement`], [`sheets`]): the
//! exact arrangement of *every* edge image, the fiber components over each of its
//! faces, glued across each arc. It is exact and symbolic throughout — the
//! predicates and simulation of simplicity of [`crate::bivariate::exact`], no
//! rounding, no random perturbation — and its cost is that of the arrangement,
//! `Θ(E²)` faces in the worst case, each with an O(T) fiber: a reference for small
//! meshes (a few thousand tetrahedra), not yet the method for real data
//! (docs/THEORY.md §9.3 says what the scalable one must do).
//!
//! On top of the sheets:
//! * **0-sheets** are the singular vertices and non-separated crossings of
//!   [`crate::classify`] (their entries come through the front door: local data,
//!   [`crate::predict`], [`crate::catalog::lookup::Index`]) except the interior
//!   vertices whose signature graph is that of an edge of the same type (the
//!   Jacobi curve passes them as a product). Each carries the [`walk`] read off the
//!   global sheets, with the sheet of every node: the *local = global* check
//!   compares that walk's canonical graph with the one `classify` names.
//! * **1-sheets** are the maximal chains of arcs of Jacobi edges (interior `k ≠ 1`,
//!   or of `∂M` with `j ≠ 1`) that meet no 0-sheet, with the sheets attached
//!   along them (the components meeting the edge's star on either side).
//!
//! Complexity: the arrangement O(E + C log C) for C crossings; the face fibers
//! O(F · T), in parallel; the walks O(Σ deg) fibers already computed.

pub mod arrangement;
pub mod segmentation;
pub mod sheets;
pub mod simplify;
pub mod tet_grid;
pub mod traverse;
pub mod walk;

use std::collections::{BTreeSet, HashMap};

use num_traits::{ToPrimitive, Zero};
use serde_json::{json, Value};

use crate::bivariate::exact::Rational;
use crate::bivariate::fiber::{BivariateMesh, UnionFind};
use crate::bivariate::jacobi::JacobiSet;
use crate::catalog::lookup::Index;
use crate::catalog::Kind;
use crate::cancel::Cancel;
use crate::classify::{classify, classify_with, item_json, Census, Hooks, Item};
use crate::error::{Error, Result};
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::signature::RawSignature;

use arrangement::{Arrangement, Node};
use sheets::{face_fibers, glue, Component};
use walk::Walk;

/// What the fibers of a sheet are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fibers {
    /// Circles: the sheet does not reach `∂M`.
    Circles,
    /// Arcs ending on `∂M`.
    Arcs,
}

/// A 2-sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct Sheet {
    pub id: u32,
    /// The faces of the method's arrangement it covers, with multiplicity (a
    /// sheet covering a face twice counts it twice).
    pub faces: usize,
    /// Its exact range area: the sum of its faces' areas, with multiplicity.
    pub area: Rational,
    pub fibers: Fibers,
    /// The tetrahedra its fibers pass through, increasing: its domain region
    /// (`None` from [`Method::Traverse`], which sees the fibers over the faces of
    /// the Jacobi arrangement's sides only).
    pub tets: Option<Vec<u32>>,
    /// The exact volume of its domain region, when the segmentation was computed
    /// ([`segmentation`]).
    pub volume: Option<Rational>,
}

/// A Jacobi curve (1-sheet).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JacobiCurve {
    pub id: u32,
    /// The Jacobi label of its edges (`k`, or the boundary label of `j`).
    pub label: u8,
    /// The mesh edges it runs along, increasing.
    pub edges: Vec<u32>,
    /// How many arcs of the arrangement it is made of.
    pub arcs: usize,
    /// The sheets attached along it, increasing.
    pub sheets: Vec<u32>,
    /// The sheets attached on each side of it, with multiplicity, increasing, each
    /// with whether its fiber component there is an arc: the two regular regions
    /// of its edge neighbourhood (a definite curve has one side empty).
    pub sides: [Vec<(u32, bool)>; 2],
    /// The singular points at its ends (empty: a closed curve).
    pub ends: Vec<u32>,
    /// The catalogue outcomes of its edges as `classify` names them (an edge's
    /// outer pairing read over its midpoint): entry ids, `class:<id>`, or the
    /// outcome's name.
    pub entries: Vec<String>,
}

/// A singular point (0-sheet).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SingularPoint {
    pub id: u32,
    /// The census item of its simplex: kind, simplex, signature, catalogue outcome.
    pub item: Item,
    /// The walk round it read off the global sheets.
    pub walk: Walk,
    /// The canonical text of the walk's graph (local = global: equal to
    /// `item.signature`).
    pub local_signature: String,
    /// The Jacobi curves that end at it, increasing.
    pub curves: Vec<u32>,
    /// The Jacobi curve along each Jacobi region `J_t` of its walk.
    pub ray_curves: Vec<u32>,
}

/// Sizes of the computation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stats {
    pub vertices: usize,
    pub edges: usize,
    pub tetrahedra: usize,
    pub jacobi_edges: usize,
    /// Nodes, arcs and faces of the all-edges arrangement.
    pub nodes: usize,
    pub crossings: usize,
    pub arcs: usize,
    pub faces: usize,
    /// Crossings of two Jacobi edges whose singular fibers stay apart.
    pub separated_crossings: u64,
    /// The method; the arrangement above is its (all edges, or Jacobi edges and
    /// connectors).
    pub method: Method,
}

/// The Reeb space.
#[derive(Clone, Debug)]
pub struct ReebSpace {
    pub sheets: Vec<Sheet>,
    pub curves: Vec<JacobiCurve>,
    pub points: Vec<SingularPoint>,
    pub stats: Stats,
    /// The picture in the range, for drawing.
    pub range: RangePicture,
    /// The domain segmentation, when asked for ([`Options::segmentation`]).
    pub segmentation: Option<segmentation::Segmentation>,
}

/// The Reeb space drawn in the range plane, in `f64` (output only, never for a
/// predicate): the method's arrangement faces with the sheets over them, the
/// arcs of Jacobi edges with their labels and curves, and the singular points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RangePicture {
    /// Bounded faces with a fiber: their polygon and the sheet of each component.
    pub faces: Vec<(Vec<[f64; 2]>, Vec<u32>)>,
    /// Arcs of Jacobi edges: ends, label, curve.
    pub arcs: Vec<([f64; 2], [f64; 2], u8, u32)>,
    /// Per singular point, its image.
    pub points: Vec<[f64; 2]>,
}

/// Computes the Reeb space of `map` on `cx`, naming singular points in `cat`
/// (through [`classify`]).
pub fn reeb_space_in(cx: &Complex, map: &BivariateMap, cat: Option<&Index>) -> Result<ReebSpace> {
    reeb_space(cx, map, &classify(cx, map, cat)?)
}

/// [`reeb_space_in`] from raw arrays (the Python package): vertex count,
/// tetrahedra as vertex ids, the map's components; checked as
/// [`crate::classify::classify_arrays`] checks them; with `positions`, the
/// domain segmentation too ([`Options::segmentation`]). Stops with
/// [`Error::Cancelled`] once `cancel` is set.
pub fn reeb_space_arrays(
    n_vertices: usize,
    tets: &[[i64; 4]],
    f: &[f64],
    g: &[f64],
    positions: Option<&[[f64; 3]]>,
    cat: Option<&Index>,
    cancel: &Cancel,
) -> Result<ReebSpace> {
    let (cx, map) = crate::classify::mesh_from_arrays(n_vertices, tets, f, g)?;
    if let Some(p) = positions {
        if let Some(v) = p.iter().position(|x| x.iter().any(|c| !c.is_finite())) {
            return Err(Error::Input(format!("points: vertex {v} has a coordinate that is not finite ({:?})", p[v])));
        }
    }
    let census = classify_with(&cx, &map, cat, &Hooks { cancel, ..Hooks::none() })?;
    build(&cx, &map, &census, Method::Traverse, &Options { segmentation: positions }, cancel)
}

/// Computes the Reeb space of `map` on `cx`; its singular points are the items of
/// `census`, which must be [`classify`]'s census of the same mesh and map (with
/// whatever catalogue the caller looked it up in).
pub fn reeb_space(cx: &Complex, map: &BivariateMap, census: &Census) -> Result<ReebSpace> {
    reeb_space_by(cx, map, census, Method::Traverse)
}

/// How the sheets are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The Jacobi edges arranged, markers across regular crossings ([`traverse`]).
    Traverse,
    /// Every edge arranged, the definition of THEORY §9.3 ([`sheets`]): the reference.
    Definition,
}

impl Method {
    /// `traverse` or `definition`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Traverse => "traverse",
            Method::Definition => "definition",
        }
    }
}

/// What the assembly needs of a method: an arrangement whose every half-edge
/// knows the fiber components over the face on its left and their sheets, and
/// the sectors round any node.
trait Sides: Sync {
    fn arr(&self) -> &Arrangement;
    fn comps(&self, h: u32) -> &[Component];
    fn sheet(&self, h: u32, c: usize) -> u32;
    fn n_sheets(&self) -> usize;
    fn sectors(&self, mesh: &BivariateMesh, n: u32) -> Result<walk::Sectors<'_>>;
    /// Whether every face of the all-edges arrangement is seen, so that the
    /// tetrahedra of each sheet are all listed.
    fn whole_domain(&self) -> bool;
    /// The half-edges `h` whose sample `left_of(h)` has the fiber `comps(h)`.
    fn samples(&self) -> Vec<u32>;
}

/// The definition's data: the all-edges arrangement, fibers per face, sheets.
struct Definition {
    arr: Arrangement,
    fibers: Vec<Vec<Component>>,
    glued: sheets::SheetLabels,
}

impl Sides for Definition {
    fn arr(&self) -> &Arrangement {
        &self.arr
    }
    fn comps(&self, h: u32) -> &[Component] {
        &self.fibers[self.arr.half_edges[h as usize].face as usize]
    }
    fn sheet(&self, h: u32, c: usize) -> u32 {
        self.glued.of(self.arr.half_edges[h as usize].face, c)
    }
    fn n_sheets(&self) -> usize {
        self.glued.n_sheets
    }
    fn sectors(&self, _: &BivariateMesh, n: u32) -> Result<walk::Sectors<'_>> {
        Ok(walk::arrangement_sectors(&self.arr, n, &|h| self.comps(h), &|h, c| self.sheet(h, c)))
    }
    fn whole_domain(&self) -> bool {
        true
    }
    fn samples(&self) -> Vec<u32> {
        self.arr.face_start.clone()
    }
}

impl Sides for traverse::Traversal {
    fn arr(&self) -> &Arrangement {
        &self.arr
    }
    fn comps(&self, h: u32) -> &[Component] {
        &self.fibers[h as usize]
    }
    fn sheet(&self, h: u32, c: usize) -> u32 {
        self.of(h, c)
    }
    fn n_sheets(&self) -> usize {
        self.n_sheets
    }
    fn sectors(&self, mesh: &BivariateMesh, n: u32) -> Result<walk::Sectors<'_>> {
        traverse::Traversal::sectors(self, mesh, n)
    }
    fn whole_domain(&self) -> bool {
        false
    }
    fn samples(&self) -> Vec<u32> {
        (0..self.arr.half_edges.len() as u32).collect()
    }
}

/// [`reeb_space`] by the given method.
pub fn reeb_space_by(cx: &Complex, map: &BivariateMap, census: &Census, method: Method) -> Result<ReebSpace> {
    build(cx, map, census, method, &Options::default(), Cancel::never())
}

/// What to compute beyond the sheets, curves and points.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options<'a> {
    /// The domain segmentation ([`segmentation`]) and every sheet's volume, from
    /// the vertices' positions.
    pub segmentation: Option<&'a [[f64; 3]]>,
}

/// [`reeb_space_by`] with [`Options`].
pub fn reeb_space_with(cx: &Complex, map: &BivariateMap, census: &Census, method: Method, opts: &Options) -> Result<ReebSpace> {
    build(cx, map, census, method, opts, Cancel::never())
}

/// [`reeb_space_by`], polling `cancel` in the arrangement, the traversal and per
/// singular point.
fn build(cx: &Complex, map: &BivariateMap, census: &Census, method: Method, opts: &Options, cancel: &Cancel) -> Result<ReebSpace> {
    let mesh = BivariateMesh::new(cx, map)?;
    let labels = jacobi_labels(&mesh)?;
    let label = |e: u32| labels[e as usize];
    match method {
        Method::Definition => {
            let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
            let arr = Arrangement::new_with(&mesh, &all, cancel)?;
            let fibers = face_fibers(&mesh, &arr)?;
            cancel.check()?;
            let glued = glue(&mesh, &arr, &fibers)?;
            assemble(&mesh, &Definition { arr, fibers, glued }, &labels, census, method, opts, cancel)
        }
        Method::Traverse => {
            let tr = traverse::traverse(&mesh, &label, cancel)?;
            assemble(&mesh, &tr, &labels, census, method, opts, cancel)
        }
    }
}

/// The sheets, singular points and curves from a method's sides.
fn assemble(
    mesh: &BivariateMesh,
    sides: &dyn Sides,
    labels: &[Option<u8>],
    census: &Census,
    method: Method,
    opts: &Options,
    cancel: &Cancel,
) -> Result<ReebSpace> {
    let cx = mesh.complex();
    let arr = sides.arr();
    let label = |e: u32| labels[e as usize];
    let mut sheets = sheet_records(mesh, sides);

    // Singular points: the census items at vertices and crossings.
    let mut crossing_node: HashMap<[u32; 2], u32> = HashMap::new();
    for (n, node) in arr.nodes.iter().enumerate() {
        if let Node::Crossing { e1, e2 } = *node {
            crossing_node.insert([e1, e2], n as u32);
        }
    }
    let edge_of = |a: u32, b: u32| cx.edge_id(a, b).map(|e| e as u32);
    let mut points = Vec::new();
    let mut point_rays: Vec<Vec<u32>> = Vec::new();
    let mut point_of_node: HashMap<u32, u32> = HashMap::new();
    let mut edge_items: HashMap<u32, &Item> = HashMap::new();
    for it in &census.items {
        cancel.check()?;
        let node = match (it.kind, &it.vertices[..]) {
            (Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex, &[v]) => arr.vertex_node[v as usize],
            (Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing, &[a, b, c, d]) => {
                let (e1, e2) = match (edge_of(a, b), edge_of(c, d)) {
                    (Some(x), Some(y)) => (x.min(y), x.max(y)),
                    _ => return Err(Error::Internal(format!("{}: not two edges", it.simplex))),
                };
                *crossing_node
                    .get(&[e1, e2])
                    .ok_or_else(|| Error::Internal(format!("{}: no crossing node", it.simplex)))?
            }
            (_, &[a, b]) => {
                if let Some(e) = edge_of(a, b) {
                    edge_items.insert(e, it);
                }
                continue;
            }
            _ => return Err(Error::Internal(format!("{}: unexpected simplex", it.simplex))),
        };
        let sectors = sides.sectors(mesh, node)?;
        let edges = sectors.edges.clone();
        let w = walk::walk(cx, &walk::node_star(cx, arr, node), &sectors, &label)?
            .ok_or_else(|| Error::Internal(format!("{}: classified as singular, but no Jacobi edge leaves its image", it.simplex)))?;
        if it.kind == Kind::Vertex && edge_like(&w.graph) {
            continue;
        }
        let local_signature = w.graph.canonical().to_text();
        let ray_half_edges = w.rays.iter().map(|&r| ray_half_edge(arr, node, &edges, r as usize)).collect::<Result<Vec<u32>>>()?;
        point_of_node.insert(node, points.len() as u32);
        points.push(SingularPoint { id: points.len() as u32, item: it.clone(), walk: w, local_signature, curves: Vec::new(), ray_curves: Vec::new() });
        point_rays.push(ray_half_edges);
    }

    let (mut curves, curve_of_arc) = jacobi_curves(mesh, sides, &label, &point_of_node)?;
    for (p, rays) in points.iter_mut().zip(&point_rays) {
        p.ray_curves = rays.iter().map(|&h| curve_of_arc[h as usize / 2]).collect();
    }
    for c in &mut curves {
        let names: BTreeSet<String> = c.edges.iter().filter_map(|e| edge_items.get(e)).map(|it| outcome_name(&it.outcome)).collect();
        c.entries = names.into_iter().collect();
    }
    for c in &curves {
        for &p in &c.ends {
            points[p as usize].curves.push(c.id);
        }
    }
    for p in &mut points {
        p.curves.sort_unstable();
        p.curves.dedup();
    }
    let stats = Stats {
        vertices: cx.n_vertices(),
        edges: cx.n_edges(),
        tetrahedra: cx.n_tets(),
        jacobi_edges: labels.iter().filter(|l| l.is_some()).count(),
        nodes: arr.nodes.len(),
        crossings: arr.n_crossings(),
        arcs: arr.half_edges.len() / 2,
        faces: arr.n_faces(),
        separated_crossings: census.separated_crossings,
        method,
    };
    let range = range_picture(mesh, sides, &curve_of_arc, &points, &point_of_node, &label);
    let segmentation = match opts.segmentation {
        Some(positions) => {
            cancel.check()?;
            let seg = segmentation::segment(mesh, sides, &|i| curve_of_arc[i] != u32::MAX, positions)?;
            for (s, v) in sheets.iter_mut().zip(&seg.volume) {
                s.volume = Some(v.clone());
            }
            Some(seg)
        }
        None => None,
    };
    Ok(ReebSpace { sheets, curves, points, stats, range, segmentation })
}

/// The Jacobi label of every edge (`None`: regular): `k` of an interior edge,
/// the boundary label of `j` of an edge of `∂M` (THEORY §9.1).
pub fn jacobi_labels(mesh: &BivariateMesh) -> Result<Vec<Option<u8>>> {
    JacobiSet::new(mesh)
        .edges
        .iter()
        .map(|t| if t.kind().is_regular() { Ok(None) } else { t.label().map(Some) })
        .collect()
}

/// The range picture of [`ReebSpace::range`].
fn range_picture(
    mesh: &BivariateMesh,
    sides: &dyn Sides,
    curve_of_arc: &[u32],
    points: &[SingularPoint],
    point_of_node: &HashMap<u32, u32>,
    label: &dyn Fn(u32) -> Option<u8>,
) -> RangePicture {
    let arr = sides.arr();
    let exact = mesh.exact();
    let at = |n: u32| arr.node_probe(exact, n).approx();
    let mut pic = RangePicture::default();
    for &h in &arr.face_start {
        let comps = sides.comps(h);
        if comps.is_empty() {
            continue;
        }
        let polygon = arr.face_cycle(arr.half_edges[h as usize].face).iter().map(|&x| at(arr.half_edges[x as usize].origin)).collect();
        pic.faces.push((polygon, (0..comps.len()).map(|c| sides.sheet(h, c)).collect()));
    }
    for arc in 0..arr.half_edges.len() / 2 {
        let h = &arr.half_edges[2 * arc];
        if let Some(l) = label(h.edge) {
            let end = arr.half_edges[2 * arc + 1].origin;
            pic.arcs.push((at(h.origin), at(end), l, curve_of_arc[arc]));
        }
    }
    let mut node_of_point = vec![0u32; points.len()];
    for (&n, &p) in point_of_node {
        node_of_point[p as usize] = n;
    }
    pic.points = node_of_point.into_iter().map(at).collect();
    pic
}

/// Whether a vertex's signature graph is that of an edge of the same type: two
/// Jacobi regions of one label `k`, equal to the edge class with the same
/// regular counts (`crate::enumerate::edge::edge_signature`).
pub(crate) fn edge_like(g: &RawSignature) -> bool {
    if g.m() != 2 || g.jacobi[0].label != g.jacobi[1].label || g.jacobi[0].label >= crate::jacobi::BOUNDARY_LABEL {
        return false;
    }
    let k = g.jacobi[0].label;
    let (a, b) = (g.regular[0].nodes(), g.regular[1].nodes());
    let canon = g.canonical();
    [(a, b), (b, a)].iter().any(|&(x, y)| crate::enumerate::edge::edge_signature(k, x, y).canonical() == canon)
}

/// The sheet records from the glued face fibers.
///
/// Areas: `area(S) = Σ_{(φ,c) ∈ S} area(φ)`, and by the shoelace formula that is
/// `½ Σ_arcs μ_S(arc) · (p × q)` over the arcs `pq` (forward), with
/// `μ_S = n_S(left face) − n_S(right face)` the difference of the numbers of
/// components in `S` on the two sides. Across a regular edge every component
/// continues in its sheet, so `μ_S = 0` there; along an edge, consecutive arcs
/// with one `μ_S` telescope (`p × r + r × q = p × q` for `r` on `pq`), so only the
/// corners where `μ_S` changes enter the sum. That keeps the exact rationals to the
/// corners of the sheet's boundary instead of every crossing of the arrangement.
fn sheet_records(mesh: &BivariateMesh, sides: &dyn Sides) -> Vec<Sheet> {
    let arr = sides.arr();
    let n_sheets = sides.n_sheets();
    let mut out: Vec<Sheet> = (0..n_sheets as u32)
        .map(|id| Sheet { id, faces: 0, area: Rational::zero(), fibers: Fibers::Circles, tets: None, volume: None })
        .collect();
    let mut tets: Vec<BTreeSet<u32>> = vec![BTreeSet::new(); n_sheets];
    for &h in &arr.face_start {
        for (c, comp) in sides.comps(h).iter().enumerate() {
            let s = sides.sheet(h, c) as usize;
            out[s].faces += 1;
            if comp.arc {
                out[s].fibers = Fibers::Arcs;
            }
            tets[s].extend(comp.tets.iter().copied());
        }
    }
    if sides.whole_domain() {
        for (s, t) in out.iter_mut().zip(tets) {
            s.tets = Some(t.into_iter().collect());
        }
    }
    let exact = mesh.exact();
    let mut positions: HashMap<u32, [Rational; 2]> = HashMap::new();
    let mut twice: Vec<Rational> = vec![Rational::zero(); n_sheets];
    let mut cross = |p: u32, q: u32, mu: i64, s: u32, positions: &mut HashMap<u32, [Rational; 2]>| {
        let pp = positions.entry(p).or_insert_with(|| arr.position(exact, p)).clone();
        let qq = positions.entry(q).or_insert_with(|| arr.position(exact, q)).clone();
        let term = &pp[0] * &qq[1] - &qq[0] * &pp[1];
        twice[s as usize] += term * Rational::from_integer(mu.into());
    };
    let n_arcs = arr.half_edges.len() / 2;
    let mu_of = |arc: usize| -> std::collections::BTreeMap<u32, i64> {
        let mut mu = std::collections::BTreeMap::new();
        for (h, sign) in [(2 * arc as u32, 1i64), (2 * arc as u32 + 1, -1)] {
            for c in 0..sides.comps(h).len() {
                *mu.entry(sides.sheet(h, c)).or_insert(0) += sign;
            }
        }
        mu.retain(|_, m| *m != 0);
        mu
    };
    let mut arc = 0;
    while arc < n_arcs {
        let e = arr.half_edges[2 * arc].edge;
        // Open runs: sheet -> (start node, μ).
        let mut open: std::collections::BTreeMap<u32, (u32, i64)> = std::collections::BTreeMap::new();
        while arc < n_arcs && arr.half_edges[2 * arc].edge == e {
            let start = arr.half_edges[2 * arc].origin;
            let mu = mu_of(arc);
            let changed: Vec<u32> = open
                .iter()
                .filter(|(s, (_, m))| mu.get(s) != Some(m))
                .map(|(s, _)| *s)
                .collect();
            for s in changed {
                let (p, m) = open.remove(&s).unwrap_or((start, 0));
                cross(p, start, m, s, &mut positions);
            }
            for (s, m) in mu {
                open.entry(s).or_insert((start, m));
            }
            arc += 1;
        }
        let end = arr.half_edges[2 * (arc - 1) + 1].origin;
        for (s, (p, m)) in open {
            cross(p, end, m, s, &mut positions);
        }
    }
    let two = Rational::from_integer(2.into());
    for (s, t) in out.iter_mut().zip(twice) {
        s.area = t / &two;
    }
    out
}

/// The Jacobi curves: arcs of Jacobi edges chained through every node that is no
/// singular point (module doc); and the curve of every arc of the arrangement
/// (`u32::MAX` off the Jacobi edges) — per arc, not per edge, since a singular
/// crossing on an edge ends one curve and starts another on the same edge.
fn jacobi_curves(
    mesh: &BivariateMesh,
    sides: &dyn Sides,
    label: &dyn Fn(u32) -> Option<u8>,
    point_of_node: &HashMap<u32, u32>,
) -> Result<(Vec<JacobiCurve>, Vec<u32>)> {
    let cx = mesh.complex();
    let arr = sides.arr();
    let n_arcs = arr.half_edges.len() / 2;
    let mut uf = UnionFind::new(n_arcs);
    let is_jacobi = |arc: usize| label(arr.half_edges[2 * arc].edge).is_some();
    // Arcs of one edge are consecutive, a → b.
    let mut at_vertex: HashMap<u32, Vec<usize>> = HashMap::new();
    let mut arc = 0;
    while arc < n_arcs {
        let e = arr.half_edges[2 * arc].edge;
        let mut end = arc;
        while end < n_arcs && arr.half_edges[2 * end].edge == e {
            end += 1;
        }
        if is_jacobi(arc) {
            for x in arc + 1..end {
                let node = arr.half_edges[2 * x].origin;
                if !point_of_node.contains_key(&node) {
                    uf.union(x as u32 - 1, x as u32);
                }
            }
            at_vertex.entry(arr.half_edges[2 * arc].origin).or_default().push(arc);
            at_vertex.entry(arr.half_edges[2 * (end - 1) + 1].origin).or_default().push(end - 1);
        }
        arc = end;
    }
    for (node, arcs) in &at_vertex {
        if !point_of_node.contains_key(node) && arcs.len() == 2 {
            uf.union(arcs[0] as u32, arcs[1] as u32);
        }
    }
    let (class, _) = uf.labels();
    let tris = cx.triangles();
    let mut by_class: std::collections::BTreeMap<u32, Vec<usize>> = std::collections::BTreeMap::new();
    for a in (0..n_arcs).filter(|&a| is_jacobi(a)) {
        by_class.entry(class[a]).or_default().push(a);
    }
    let mut curves = Vec::new();
    let mut curve_of_arc = vec![u32::MAX; n_arcs];
    for arcs in by_class.values() {
        for &a in arcs {
            curve_of_arc[a] = curves.len() as u32;
        }
        let mut edges = BTreeSet::new();
        let mut sheets = BTreeSet::new();
        let mut ends = BTreeSet::new();
        let mut labels = BTreeSet::new();
        let mut curve_sides: [Vec<(u32, bool)>; 2] = [Vec::new(), Vec::new()];
        for (i, &a) in arcs.iter().enumerate() {
            let h = 2 * a;
            let e = arr.half_edges[h].edge;
            edges.insert(e);
            labels.insert(label(e).unwrap_or(0));
            let [x, y] = cx.edges()[e as usize];
            for (k, side) in [h as u32, h as u32 + 1].into_iter().enumerate() {
                for (c, comp) in sides.comps(side).iter().enumerate() {
                    if comp.touches(tris, x, y) {
                        sheets.insert(sides.sheet(side, c));
                        // The attachments are the same all along the curve (it
                        // meets no 0-sheet); its first arc gives them.
                        if i == 0 {
                            curve_sides[k].push((sides.sheet(side, c), comp.arc));
                        }
                    }
                }
            }
            for node in [arr.half_edges[h].origin, arr.half_edges[h + 1].origin] {
                if let Some(&p) = point_of_node.get(&node) {
                    ends.insert(p);
                }
            }
        }
        if labels.len() != 1 {
            return Err(Error::Internal(format!("a Jacobi curve through edges {edges:?} has labels {labels:?}")));
        }
        curves.push(JacobiCurve {
            id: curves.len() as u32,
            label: labels.into_iter().next().unwrap_or(0),
            edges: edges.into_iter().collect(),
            arcs: arcs.len(),
            sheets: sheets.into_iter().collect(),
            sides: curve_sides.map(|mut v| {
                v.sort_unstable();
                v
            }),
            ends: ends.into_iter().collect(),
            entries: Vec::new(),
        });
    }
    Ok((curves, curve_of_arc))
}

/// The half-edge leaving `node` along ray `r` of its sectors (whose rays run
/// along `edges`): at a vertex image the arrangement's half-edge along that edge
/// (the traversal's sectors list every edge, the arrangement only its Jacobi and
/// connector edges); at a crossing the sectors are the rotation itself.
fn ray_half_edge(arr: &Arrangement, node: u32, edges: &[u32], r: usize) -> Result<u32> {
    let rot = &arr.rotation[node as usize];
    match arr.nodes[node as usize] {
        Node::Vertex(_) => rot.iter().copied().find(|&h| arr.half_edges[h as usize].edge == edges[r]),
        Node::Crossing { .. } => rot.get(r).copied(),
    }
    .ok_or_else(|| Error::Internal(format!("node {node}: no half-edge along ray {r}")))
}

fn s_method(m: Method) -> &'static str {
    match m {
        Method::Traverse => "traverse (Jacobi edges and connectors arranged, markers across regular crossings)",
        Method::Definition => "definition (every edge image arranged, THEORY §9.3)",
    }
}

/// An outcome as one word: the entry id, `class:<id>`, or its name.
pub(crate) fn outcome_name(o: &crate::classify::Outcome) -> String {
    match o {
        crate::classify::Outcome::Found(id) => id.clone(),
        crate::classify::Outcome::KnownClass { class, .. } => format!("class:{class}"),
        other => other.name().to_string(),
    }
}

/// The exact area as a decimal with 12 significant digits and as a fraction.
pub(crate) fn area_json(q: &Rational) -> Value {
    json!({"decimal": q.to_f64().map(|x| format!("{x:.12e}")), "exact": q.to_string()})
}

/// The Reeb space as JSON (docs/REEB_SPACE.md): `stats`, `sheets`, `curves`,
/// `points`, `totals`.
pub fn to_json(rs: &ReebSpace) -> Value {
    let sheets: Vec<Value> = rs
        .sheets
        .iter()
        .map(|s| {
            json!({
                "id": s.id,
                "faces": s.faces,
                "area": area_json(&s.area),
                "fibers": match s.fibers { Fibers::Circles => "circles", Fibers::Arcs => "arcs" },
                "tetrahedra": s.tets,
                "volume": s.volume.as_ref().map(area_json),
            })
        })
        .collect();
    let curves: Vec<Value> = rs
        .curves
        .iter()
        .map(|c| {
            json!({
                "id": c.id,
                "label": crate::jacobi::label_text(c.label),
                "edges": c.edges,
                "arcs": c.arcs,
                "sheets": c.sheets,
                "ends": c.ends,
                "entries": c.entries,
            })
        })
        .collect();
    let points: Vec<Value> = rs
        .points
        .iter()
        .map(|p| {
            let walk: Vec<Value> = p
                .walk
                .regions
                .iter()
                .map(|r| match r.label {
                    None => json!({"region": "regular", "sheets": r.sheets}),
                    Some(l) => json!({"region": "jacobi", "label": crate::jacobi::label_text(l), "passing": r.sheets}),
                })
                .collect();
            json!({
                "id": p.id,
                "item": item_json(&p.item),
                "local_signature": p.local_signature,
                "walk": walk,
                "curves": p.curves,
            })
        })
        .collect();
    let s = &rs.stats;
    let agree = rs.points.iter().filter(|p| p.local_signature == p.item.signature).count();
    let segmentation = rs.segmentation.as_ref().map(|g| {
        json!({
            "cut_tetrahedra": g.cut_tets(),
            "pieces": g.pieces.len(),
            "fiber_surface_tetrahedra": g.fiber_surface_tets,
            "flat_tetrahedra": g.tets.iter().filter(|l| matches!(l, segmentation::TetLabel::Flat)).count(),
            "flat_volume": area_json(&g.flat_volume),
            "unnamed": g.unnamed,
            "unnamed_volume": area_json(&g.unnamed_volume),
        })
    });
    json!({
        "method": s_method(rs.stats.method),
        "stats": {
            "vertices": s.vertices, "edges": s.edges, "tetrahedra": s.tetrahedra,
            "jacobi_edges": s.jacobi_edges, "arrangement_nodes": s.nodes,
            "crossings": s.crossings, "arcs": s.arcs, "faces": s.faces,
            "separated_crossings": s.separated_crossings,
        },
        "totals": {
            "sheets": rs.sheets.len(),
            "curves": rs.curves.len(),
            "points": rs.points.len(),
            "local_equals_global": agree,
        },
        "segmentation": segmentation,
        "sheets": sheets,
        "curves": curves,
        "points": points,
    })
}
