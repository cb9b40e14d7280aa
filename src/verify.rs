//! Property-based verification (THEORY §7): on whole meshes, the engine's
//! prediction of every singular neighbourhood — from its local data and the outer
//! pairing observed in the mesh — against the independent geometric computation
//! from walk fibers ([`crate::bivariate`]), and catalogue membership.
//!
//! The engine's side uses only combinatorial data handed over by the oracle: the
//! link sphere, the DTP, the edge type and the pairing as exit-point indices.
//!
//! On meshes with boundary, interior edges and crossings whose outer fiber reaches
//! `∂M` are compared with circle/arc marks: the engine's marked signature from the
//! partial pairing ([`crate::enumerate::edge_boundary`],
//! [`crate::enumerate::crossing_boundary`]) against the oracle's marked walk fibers
//! (proofs/boundary.md). So are interior vertices whose outer fiber reaches `∂M`,
//! and the vertices, edges and crossings of `∂M` itself: the engine's
//! [`predict_marked`] from the oracle's local data (link disk, DTP, types `j`,
//! sides) against the oracle's marked walk fibers (Lemmas B7–B11).

use std::collections::{BTreeMap, HashSet};

use crate::bivariate::outer::{partial_partner_array, partner_array};
use crate::bivariate::fiber::BivariateMesh;
use crate::bivariate::neighbourhood::survey;
use crate::bivariate::reeb_oracle::{reeb_signature, Centre, Outcome};
use crate::catalog::lookup::{Index, Placement};
use crate::error::Result;
use crate::fiber::star::StarFiber;
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::predict::{predict, predict_marked, LocalData, MarkedLocal, MarkedPrediction, Prediction};
use crate::bivariate::jacobi::{EdgeKind, EdgeType};
use crate::enumerate::crossing_boundary::CrossingEdge;
use crate::predicates::Sign;
use crate::enumerate::{crossing_boundary, edge_boundary};
use crate::signature::{MarkedSignature, RawSignature};

/// One disagreement or completeness failure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    /// `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    pub simplex: String,
    /// What went wrong.
    pub what: String,
}

/// Totals of a verification run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    pub meshes: u64,
    pub vertices: u64,
    pub edges: u64,
    pub crossings: u64,
    /// Crossings whose singular fibers are separate points (no entry expected).
    pub separated_crossings: u64,
    /// Neighbourhoods not compared (none since every kind of a mesh with boundary
    /// has a marked prediction; kept for the report's shape).
    pub skipped: u64,
    /// Interior edges and crossings whose outer fiber reaches the boundary, on which
    /// engine and oracle agree with circle/arc marks (disagreements go to
    /// `disagreements`; separated crossings to `separated_crossings`).
    pub boundary_edges: u64,
    pub boundary_crossings: u64,
    /// Interior vertices whose outer fiber reaches `∂M`, agreeing with marks.
    pub reaching_vertices: u64,
    /// Vertices, edges and crossings of `∂M` (at least one edge in `∂M`) on which
    /// engine and oracle agree with marks (proofs/boundary.md, Lemmas B7–B11).
    pub on_boundary: [u64; 3],
    /// Neighbourhoods beyond the catalogue's bounds (not checked for membership).
    pub beyond_bounds: u64,
    pub disagreements: Vec<Failure>,
    pub not_in_catalogue: Vec<Failure>,
    /// Meshes (or, for the Reeb-graph oracle, simplices) on which a geometric oracle
    /// itself failed (an internal check of the oracle did not hold); counted as
    /// failures of the run.
    pub oracle_errors: Vec<Failure>,
    /// Neighbourhoods on which the Reeb-graph oracle ([`crate::bivariate::reeb_oracle`])
    /// agrees with the engine (disagreements go to `disagreements`).
    pub reeb_checked: u64,
    /// Of those: vertices, edges, crossings.
    pub reeb_checked_by_kind: [u64; 3],
    /// Neighbourhoods the Reeb-graph oracle cannot check: the map is not in general
    /// position near the simplex (a concrete polygon cannot reproduce the symbolic
    /// perturbation).
    pub reeb_not_checkable: u64,
    /// Catalogue entry ids seen.
    pub entries_seen: HashSet<String>,
    /// Neighbourhoods seen, by kind and Jacobi type.
    pub by_type: BTreeMap<String, u64>,
}

impl Report {
    /// Neighbourhoods checked.
    pub fn checked(&self) -> u64 {
        self.vertices
            + self.edges
            + self.crossings
            + self.boundary_edges
            + self.boundary_crossings
            + self.reaching_vertices
            + self.on_boundary.iter().sum::<u64>()
    }
    /// Adds another report.
    pub fn absorb(&mut self, o: Report) {
        self.meshes += o.meshes;
        self.vertices += o.vertices;
        self.edges += o.edges;
        self.crossings += o.crossings;
        self.separated_crossings += o.separated_crossings;
        self.skipped += o.skipped;
        self.boundary_edges += o.boundary_edges;
        self.boundary_crossings += o.boundary_crossings;
        self.reaching_vertices += o.reaching_vertices;
        for k in 0..3 {
            self.on_boundary[k] += o.on_boundary[k];
        }
        self.beyond_bounds += o.beyond_bounds;
        self.reeb_checked += o.reeb_checked;
        for k in 0..3 {
            self.reeb_checked_by_kind[k] += o.reeb_checked_by_kind[k];
        }
        self.reeb_not_checkable += o.reeb_not_checkable;
        self.disagreements.extend(o.disagreements);
        self.not_in_catalogue.extend(o.not_in_catalogue);
        self.oracle_errors.extend(o.oracle_errors);
        self.entries_seen.extend(o.entries_seen);
        for (k, v) in o.by_type {
            *self.by_type.entry(k).or_default() += v;
        }
    }
}

/// Runs the Reeb-graph oracle on one neighbourhood and compares it with the engine.
fn reeb_check(r: &mut Report, mesh: &BivariateMesh, centre: Centre, engine: &RawSignature, simplex: &str) {
    match reeb_signature(mesh, &centre) {
        Ok(Outcome::Signature(s)) => {
            let (e, g) = (engine.canonical(), s.canonical());
            if e == g {
                r.reeb_checked += 1;
                let kind = match centre {
                    Centre::Vertex(_) => 0,
                    Centre::Edge(_) => 1,
                    Centre::Crossing(..) => 2,
                };
                r.reeb_checked_by_kind[kind] += 1;
            } else {
                r.disagreements.push(Failure {
                    simplex: simplex.to_string(),
                    what: format!("engine predicts {} but the Reeb graph of the angle gives {}", e.to_text(), g.to_text()),
                });
            }
        }
        Ok(Outcome::NotCheckable(_)) => r.reeb_not_checkable += 1,
        Err(e) => r.oracle_errors.push(Failure { simplex: simplex.to_string(), what: format!("Reeb-graph oracle: {e}") }),
    }
}

/// Compares the engine's marked signature of a boundary-reaching edge or crossing
/// with the oracle's (proofs/boundary.md, Decided (a)), and the parity rule with
/// `B` ends (Lemma B3) in an orientable mesh.
/// Which counter of [`Report`] an agreement with marks goes to.
#[derive(Clone, Copy)]
enum Marked {
    ReachingEdge,
    ReachingCrossing,
    ReachingVertex,
    /// Vertices (0), edges (1), crossings (2) of `∂M`.
    OnBoundary(usize),
}

fn check_marked(
    r: &mut Report,
    simplex: String,
    engine: Result<MarkedSignature>,
    oracle: &MarkedSignature,
    parity_broken: bool,
    what: Marked,
) {
    let engine = match engine {
        Ok(s) => s,
        Err(e) => {
            r.disagreements.push(Failure { simplex, what: format!("the engine refuses the oracle's partial pairing: {e}") });
            return;
        }
    };
    if parity_broken {
        r.disagreements.push(Failure {
            simplex: simplex.clone(),
            what: "non-orientable partial pairing in an orientable mesh".into(),
        });
    }
    match (engine.canonical(), oracle.canonical()) {
        (Ok(e), Ok(g)) if e == g => match what {
            Marked::ReachingEdge => r.boundary_edges += 1,
            Marked::ReachingCrossing => r.boundary_crossings += 1,
            Marked::ReachingVertex => r.reaching_vertices += 1,
            Marked::OnBoundary(k) => r.on_boundary[k] += 1,
        },
        (Ok(e), Ok(g)) => r.disagreements.push(Failure {
            simplex,
            what: format!("engine predicts {} but the walk fibers give {}", e.to_text(), g.to_text()),
        }),
        (Err(m), _) => r.disagreements.push(Failure { simplex, what: format!("the engine's marked graph: {m}") }),
        (_, Err(m)) => r.oracle_errors.push(Failure { simplex, what: format!("walk fibers: {m}") }),
    }
}

/// Compares engine and oracle on every singular simplex of one mesh: full
/// canonical signature graphs, singular marks included (THEORY §4.5), and the
/// oracle's graphs must satisfy the passing-node rule.
pub fn verify_mesh(cx: &Complex, map: &BivariateMap, cat: Option<&Index>) -> Result<Report> {
    let mesh = BivariateMesh::new(cx, map)?;
    let sv = survey(&mesh)?;
    let mut r = Report {
        meshes: 1,
        // Every simplex of ∂M has its neighbourhood now; crossings with a definite or
        // j = 0 edge are separated (Lemma B11) and only counted.
        separated_crossings: (sv.definite_crossings + sv.separated_boundary_crossings) as u64,
        ..Report::default()
    };
    let orientable_mesh = cx.is_orientable();
    // A catalogue that cannot answer (a corrupt shard or index) fails the run.
    let failed = std::cell::RefCell::new(None);
    // One neighbourhood: the engine's prediction against the walk fibers, the
    // Reeb graph of the angle, orientability and catalogue membership.
    let check = |r: &mut Report, simplex: String, local: LocalData, o: &[u8], oracle: &RawSignature, centre: Centre, label: String| {
        let (engine, orientable) = match predict(&local, o) {
            Ok(Prediction::Singular { graph, orientable }) => (graph, orientable),
            Ok(Prediction::Separated) => {
                r.separated_crossings += 1;
                return;
            }
            Ok(Prediction::Regular) => {
                r.disagreements.push(Failure { simplex, what: "the engine sees no Jacobi edge".into() });
                return;
            }
            Err(e) => {
                r.disagreements.push(Failure { simplex, what: format!("the engine refuses the oracle's local data: {e}") });
                return;
            }
        };
        match local {
            LocalData::Vertex { .. } => r.vertices += 1,
            LocalData::Edge { .. } => r.edges += 1,
            LocalData::Crossing { .. } => r.crossings += 1,
        }
        if orientable_mesh && !orientable {
            r.disagreements.push(Failure { simplex: simplex.clone(), what: "non-orientable outer pairing in an orientable mesh".into() });
        }
        if let Err(m) = oracle.check_passing_nodes() {
            r.oracle_errors.push(Failure { simplex: simplex.clone(), what: format!("walk fibers: {m}") });
        }
        reeb_check(r, &mesh, centre, &engine, &simplex);
        let (e, g) = (engine.canonical(), oracle.canonical());
        if e != g {
            r.disagreements.push(Failure {
                simplex: simplex.clone(),
                what: format!("engine predicts {} but the walk fibers give {}", e.to_text(), g.to_text()),
            });
        }
        *r.by_type.entry(label).or_default() += 1;
        if let Some(index) = cat {
            match index.place(&local.site(), &g) {
                Err(e) => {
                    failed.borrow_mut().get_or_insert(e);
                }
                Ok(Placement::Entry(entry)) => {
                    r.entries_seen.insert(entry.id.clone());
                }
                Ok(Placement::Theorem(entry)) => {
                    r.entries_seen.insert(entry.id);
                }
                Ok(Placement::Missing) => r.not_in_catalogue.push(Failure {
                    simplex,
                    what: format!("{} is within the bounds but not in the catalogue", g.to_text()),
                }),
                Ok(Placement::KnownClass { .. } | Placement::New) => r.beyond_bounds += 1,
            }
        }
    };
    for v in &sv.vertices {
        let name = format!("vertex {}", v.outer.center);
        let exits = StarFiber::new(&v.local.sphere, &v.local.dtp).exits;
        if exits.iter().map(|&t| t as usize).collect::<Vec<_>>() != v.outer.exit_triangles {
            r.disagreements.push(Failure { simplex: name, what: "exit triangles differ".into() });
            continue;
        }
        let Some(o) = partner_array(&v.outer.partner) else {
            let o = partial_partner_array(&v.outer.partner);
            let local = MarkedLocal::Vertex { sphere: &v.local.sphere, dtp: &v.local.dtp };
            check_predicted(&mut r, name, &local, &o, &v.marked, orientable_mesh, Marked::ReachingVertex);
            continue;
        };
        let jt = crate::jacobi::VertexType::canonical(&v.local.jacobi_type.iter().map(|&k| k as u8).collect::<Vec<_>>());
        let local = LocalData::Vertex { sphere: &v.local.sphere, dtp: &v.local.dtp };
        let label = format!("vertex n={} {jt}", v.local.sphere.n());
        check(&mut r, name, local, &o, &v.signature, Centre::Vertex(v.outer.center), label);
    }
    for e in &sv.edges {
        let k = e.outer.ty.k.unwrap_or(0);
        let [a, b] = e.outer.ty.link.edge;
        let Some(o) = partner_array(&e.outer.partner) else {
            let o = partial_partner_array(&e.outer.partner);
            let engine = edge_boundary::evaluate(k as usize, &o).map(|x| edge_boundary::signature(k as u8, &x));
            let parity_broken = orientable_mesh && !edge_boundary::orientable(&o);
            check_marked(&mut r, format!("edge {a}-{b}"), engine, &e.marked, parity_broken, Marked::ReachingEdge);
            continue;
        };
        check(&mut r, format!("edge {a}-{b}"), LocalData::Edge { k }, &o, &e.signature, Centre::Edge(e.outer.ty.edge), format!("edge k={k}"));
    }
    for c in &sv.crossings {
        let [t1, t2] = &c.outer.edges;
        let (k, m) = (t1.k.unwrap_or(0), t2.k.unwrap_or(0));
        let ([a, b], [p, q]) = (t1.link.edge, t2.link.edge);
        let name = format!("crossing {a}-{b} x {p}-{q}");
        let Some(o) = partner_array(&c.outer.partner) else {
            let o = partial_partner_array(&c.outer.partner);
            let evaluated = crossing_boundary::evaluate(k as usize, m as usize, &o);
            // The separation rule with B ends (Lemma B6 (3)) against the fiber over
            // the crossing point.
            if let Ok(x) = &evaluated {
                if x.connected() != (c.outer.center_components == 1) {
                    r.disagreements.push(Failure {
                        simplex: name,
                        what: format!(
                            "engine says connected = {}, the fiber over the crossing has {} components",
                            x.connected(),
                            c.outer.center_components
                        ),
                    });
                    continue;
                }
                if !x.connected() {
                    r.separated_crossings += 1;
                    continue;
                }
            }
            let engine = evaluated.map(|x| crossing_boundary::signature(k as u8, m as u8, &x));
            let parity_broken = orientable_mesh && !crossing_boundary::orientable(k as usize, &o);
            check_marked(&mut r, name, engine, &c.marked, parity_broken, Marked::ReachingCrossing);
            continue;
        };
        let local = LocalData::Crossing { k, m };
        // The engine's separation rule against the fiber over the crossing point.
        let joined = matches!(predict(&local, &o), Ok(Prediction::Singular { .. }));
        if joined != (c.outer.center_components == 1) {
            r.disagreements.push(Failure {
                simplex: name,
                what: format!("engine says connected = {joined}, the fiber over the crossing has {} components", c.outer.center_components),
            });
            continue;
        }
        let label = format!("crossing ({},{})", k.min(m), k.max(m));
        check(&mut r, name, local, &o, &c.signature, Centre::Crossing(t1.edge, t2.edge), label);
    }
    // The simplices of ∂M (proofs/boundary.md, Lemmas B7–B11).
    for v in &sv.boundary_vertices {
        let name = format!("vertex {}", v.outer.center);
        let exits = StarFiber::for_disk(&v.local.disk, &v.local.dtp).exits;
        if exits.iter().map(|&t| t as usize).collect::<Vec<_>>() != v.outer.exit_triangles {
            r.disagreements.push(Failure { simplex: name, what: "exit triangles of the disk star differ".into() });
            continue;
        }
        let local = MarkedLocal::BoundaryVertex { disk: &v.local.disk, dtp: &v.local.dtp };
        *r.by_type.entry(format!("boundary vertex n={}", v.local.disk.n())).or_default() += 1;
        check_predicted(&mut r, name, &local, &v.partial_pairing(), &v.marked, orientable_mesh, Marked::OnBoundary(0));
    }
    for e in &sv.boundary_edges {
        let [a, b] = e.outer.ty.link.edge;
        let name = format!("edge {a}-{b}");
        let Some(edge) = crossing_edge(&e.outer.ty) else {
            r.oracle_errors.push(Failure { simplex: name, what: "an edge of ∂M without its side data".into() });
            continue;
        };
        let CrossingEdge::Boundary { j, first_above } = edge else {
            r.oracle_errors.push(Failure { simplex: name, what: "listed as an edge of ∂M but interior".into() });
            continue;
        };
        *r.by_type.entry(format!("boundary edge j={j}")).or_default() += 1;
        let o = partial_partner_array(&e.outer.partner);
        check_predicted(&mut r, name, &MarkedLocal::BoundaryEdge { j, first_above }, &o, &e.marked, orientable_mesh, Marked::OnBoundary(1));
    }
    for c in &sv.boundary_crossings {
        let [t1, t2] = &c.outer.edges;
        let ([a, b], [p, q]) = (t1.link.edge, t2.link.edge);
        let name = format!("crossing {a}-{b} x {p}-{q}");
        let (Some(e1), Some(e2)) = (crossing_edge(t1), crossing_edge(t2)) else {
            r.oracle_errors.push(Failure { simplex: name, what: "a crossing edge without its type".into() });
            continue;
        };
        let local = MarkedLocal::Crossing { e1, e2 };
        let o = partial_partner_array(&c.outer.partner);
        match predict_marked(&local, &o) {
            Ok(MarkedPrediction::Separated) => {
                if c.outer.center_components == 1 {
                    r.disagreements.push(Failure { simplex: name, what: "engine says separated, the fiber over the crossing is one component".into() });
                } else {
                    r.separated_crossings += 1;
                }
                continue;
            }
            Ok(_) if c.outer.center_components != 1 => {
                r.disagreements.push(Failure {
                    simplex: name,
                    what: format!("engine says connected, the fiber over the crossing has {} components", c.outer.center_components),
                });
                continue;
            }
            _ => {}
        }
        *r.by_type.entry(format!("boundary crossing ({},{})", crate::jacobi::label_text(e1.label()), crate::jacobi::label_text(e2.label()))).or_default() += 1;
        check_predicted(&mut r, name, &local, &o, &c.marked, orientable_mesh, Marked::OnBoundary(2));
    }
    match failed.into_inner() {
        Some(e) => Err(e),
        None => Ok(r),
    }
}

/// A crossing edge as the engine takes it, from the oracle's edge type: interior
/// with `k`, or in `∂M` with `j` and the side of `v_0`.
fn crossing_edge(t: &EdgeType) -> Option<CrossingEdge> {
    match t.kind() {
        EdgeKind::Interior(k) => Some(CrossingEdge::Interior { k }),
        EdgeKind::Boundary(j) => Some(CrossingEdge::Boundary { j, first_above: t.v0_side()? == Sign::Positive }),
    }
}

/// The engine's marked prediction from the oracle's local data against the
/// oracle's marked graph, with the parity rule in an orientable mesh.
fn check_predicted(
    r: &mut Report,
    simplex: String,
    local: &MarkedLocal,
    o: &[u8],
    oracle: &MarkedSignature,
    orientable_mesh: bool,
    what: Marked,
) {
    let (engine, parity_broken) = match predict_marked(local, o) {
        Ok(MarkedPrediction::Singular { graph, orientable }) => (Ok(graph), orientable_mesh && !orientable),
        Ok(MarkedPrediction::Regular) => (Err(crate::Error::Internal("the engine sees no Jacobi direction".into())), false),
        Ok(MarkedPrediction::Separated) => (Err(crate::Error::Internal("the engine sees a separated crossing".into())), false),
        Err(e) => (Err(e), false),
    };
    if let Err(m) = oracle.validate() {
        r.oracle_errors.push(Failure { simplex: simplex.clone(), what: format!("walk fibers: {m}") });
    }
    check_marked(r, simplex, engine, oracle, parity_broken, what);
}

/// The census meshes embedded in the binary (small closed triangulations made with
/// Regina, `fixtures/meshes/`), so `reebcat verify` runs anywhere.
pub const CENSUS: [(&str, &str); 8] = [
    ("RP3", include_str!("../fixtures/meshes/RP3.tet")),
    ("L3_1", include_str!("../fixtures/meshes/L3_1.tet")),
    ("S2xS1", include_str!("../fixtures/meshes/S2xS1.tet")),
    ("S2xtS1", include_str!("../fixtures/meshes/S2xtS1.tet")),
    ("RP2xS1", include_str!("../fixtures/meshes/RP2xS1.tet")),
    ("N_TxI_0110", include_str!("../fixtures/meshes/N_TxI_0110.tet")),
    ("T3", include_str!("../fixtures/meshes/T3.tet")),
    ("S3_join_C4_C5", include_str!("../fixtures/meshes/S3_join_C4_C5.tet")),
];

/// The `i`-th mesh of a verification run with seed `seed`: a cycle of random
/// bistellar 3-spheres of 8–40 vertices (orientable), twisted and untwisted sphere
/// bundles (non-orientable / orientable), and the census meshes; with a random map
/// of small integers (ties everywhere) or floats.
pub fn nth_mesh(seed: u64, i: u64) -> Result<(String, Complex, BivariateMap)> {
    use crate::generate::{random_map, random_sphere, sphere_bundle, MapKind, Rng, Walk};
    let mut rng = Rng::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ i);
    let (name, cx) = match i % 5 {
        0 | 1 => {
            let target = 8 + rng.below(33);
            let walk = Walk { target_vertices: target, moves: 2 * target + rng.below(4 * target), seed: rng.next_u64() };
            let raw = random_sphere(walk)?;
            (format!("bistellar S3 #{i} ({target} vertices)"), Complex::build(raw.n_vertices, raw.tets, "generated sphere")?)
        }
        2 => {
            let layers = 3 + rng.below(3);
            let twisted = rng.below(2) == 0;
            let raw = sphere_bundle(layers, twisted)?;
            let name = if twisted { "S2 x~ S1" } else { "S2 x S1" };
            (format!("{name} #{i} ({layers} layers)"), Complex::build(raw.n_vertices, raw.tets, name)?)
        }
        _ => {
            let (name, text) = CENSUS[rng.below(CENSUS.len())];
            let md = crate::io::tet::parse_tet(text, name)?;
            (format!("{name} #{i}"), md.complex)
        }
    };
    let kind = if rng.below(3) == 0 { MapKind::Float } else { MapKind::Int { max: 2 + rng.below(6) as u32 } };
    let (f, g) = random_map(cx.n_vertices(), kind, rng.next_u64());
    let map = BivariateMap::from_fields(&f, &g)?;
    Ok((name, cx, map))
}

/// A named mesh with its map.
pub type NamedMesh = (String, Complex, BivariateMap);

/// Which meshes a verification run draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Family {
    /// Closed 3-manifolds ([`nth_mesh`]).
    #[default]
    Closed,
    /// Meshes with boundary ([`nth_boundary_mesh`]).
    Boundary,
}

/// The `i`-th mesh with boundary of a verification run with seed `seed`
/// (issue 12; proofs/boundary.md): in turn a Freudenthal box of 1–4 cubes a side
/// with a smooth map `f = x + a·y·z`, `g = sin(b·x) + y + c·z` (random `a, b, c`),
/// a box of 1–4 cubes a side with a random map, a 3-ball cut from a random
/// bistellar sphere (the open star of a vertex removed), and a solid torus (a
/// periodic box of 1–3 × 1–3 × 3–5 cubes); random maps are small integers (ties
/// everywhere) or floats.
pub fn nth_boundary_mesh(seed: u64, i: u64) -> Result<NamedMesh> {
    use crate::generate::{cut_vertex_star, freudenthal_box, freudenthal_solid_torus, random_map, random_sphere, MapKind, Rng, Walk};
    let mut rng = Rng::new(seed.wrapping_mul(0xD1B5_4A32_D192_ED03) ^ i.rotate_left(17));
    let mut size = |lo: usize, hi: usize| lo + rng.below(hi - lo + 1);
    let (name, raw) = match i % 4 {
        0 | 1 => {
            let (x, y, z) = (size(1, 4), size(1, 4), size(1, 4));
            (format!("box {x}x{y}x{z}"), freudenthal_box(x, y, z)?)
        }
        2 => {
            let target = 8 + rng.below(25);
            let walk = Walk { target_vertices: target, moves: 2 * target + rng.below(4 * target), seed: rng.next_u64() };
            let sphere = random_sphere(walk)?;
            let v = rng.below(sphere.n_vertices) as u32;
            (format!("ball cut from a bistellar S3 ({target} vertices) at vertex {v}"), cut_vertex_star(&sphere, v)?)
        }
        _ => {
            let (x, y, z) = (size(1, 3), size(1, 3), size(3, 5));
            (format!("solid torus {x}x{y}x{z}"), freudenthal_solid_torus(x, y, z)?)
        }
    };
    let cx = Complex::build(raw.n_vertices, raw.tets, &name)?;
    let (name, (f, g)) = if i % 4 == 0 {
        let (a, b, c) = (0.5 + rng.unit(), 0.5 + rng.unit(), rng.unit() - 0.5);
        let pos = raw.positions.as_ref().ok_or_else(|| crate::Error::Internal("a box without positions".into()))?;
        let f = pos.iter().map(|p| p[0] + a * p[1] * p[2]).collect();
        let g = pos.iter().map(|p| (b * p[0]).sin() + p[1] + c * p[2]).collect();
        (format!("{name}, smooth map #{i}"), (f, g))
    } else {
        let kind = if rng.below(3) == 0 { MapKind::Float } else { MapKind::Int { max: 2 + rng.below(6) as u32 } };
        (format!("{name}, random map #{i}"), random_map(cx.n_vertices(), kind, rng.next_u64()))
    };
    let map = BivariateMap::from_fields(&f, &g)?;
    Ok((name, cx, map))
}

/// Runs `count` meshes in parallel; `on_failure` receives the name, mesh and map of
/// every mesh with a disagreement or completeness failure.
pub fn run(
    count: u64,
    seed: u64,
    family: Family,
    cat: Option<&Index>,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(Report, Vec<NamedMesh>)> {
    use rayon::prelude::*;
    let done = std::sync::atomic::AtomicU64::new(0);
    let results: Vec<Result<(Report, Option<NamedMesh>)>> = (0..count)
        .into_par_iter()
        .map(|i| {
            let (name, cx, map) = match family {
                Family::Closed => nth_mesh(seed, i)?,
                Family::Boundary => nth_boundary_mesh(seed, i)?,
            };
            let mut r = match verify_mesh(&cx, &map, cat) {
                Ok(r) => r,
                Err(e) => Report {
                    meshes: 1,
                    oracle_errors: vec![Failure { simplex: String::new(), what: e.to_string() }],
                    ..Report::default()
                },
            };
            for f in r.disagreements.iter_mut().chain(r.not_in_catalogue.iter_mut()).chain(r.oracle_errors.iter_mut()) {
                f.simplex = format!("{name} (mesh {i} of seed {seed}){}{}", if f.simplex.is_empty() { "" } else { ": " }, f.simplex);
            }
            let bad = !(r.disagreements.is_empty() && r.not_in_catalogue.is_empty() && r.oracle_errors.is_empty());
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
            Ok((r, bad.then_some((name, cx, map))))
        })
        .collect();
    let mut total = Report::default();
    let mut failing = Vec::new();
    for r in results {
        let (rep, bad) = r?;
        total.absorb(rep);
        failing.extend(bad);
    }
    failing.sort_by_key(|(_, cx, _)| cx.n_tets());
    Ok((total, failing))
}
