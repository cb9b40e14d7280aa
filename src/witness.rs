//! Witnesses (THEORY §7, last bullet): a small mesh and map in which a
//! catalogue entry actually occurs, re-verified by the global oracle. The thesis
//! argues that every enumerated neighbourhood is realisable (§8.2); a witness
//! proves it for one entry.
//!
//! * [`search`] draws small random closed meshes and maps ([`witness_mesh`]),
//!   classifies every singular simplex, and keeps for each entry of the goal the
//!   best mesh seen: an orientable one for an orientable entry if there is one,
//!   then the fewest tetrahedra, then the first found (so a run is deterministic).
//!   Vertex entries are also *steered* ([`steered_mesh`]): the DTP of a chosen
//!   vertex is set to the entry's representative DTP by exact coordinates
//!   ([`crate::dtp::realise`]), so only the outer pairing is left to chance.
//!   For the boundary kinds (proofs/boundary.md) it draws the meshes with
//!   boundary of `verify --boundary` instead.
//! * [`check`] re-verifies one witness: the mesh is a 3-manifold of the stated
//!   orientability, closed or with boundary as the entry's kind needs, the engine
//!   and the walk-fiber oracle agree on *every* singular simplex of it
//!   ([`crate::verify::verify_mesh`]), and the named simplex classifies as the
//!   named entry.
//! * [`Coverage`] tabulates, per kind and degree, how many goal entries have a
//!   witness and how many orientable entries an orientable one.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::bivariate::outer::partner_array;
use crate::catalog::{Entry, Kind};
use crate::classify::{classify, Outcome};
use crate::error::{Error, Result};
use crate::generate::{random_map, random_sphere, random_walk, sphere_bundle, MapKind, RawMesh, Rng, Walk};
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::catalog::lookup::Index;
use crate::site::Site;
use crate::verify::{nth_boundary_mesh, verify_mesh, Family, CENSUS};

/// One witness: a closed mesh, a map, and the simplex where the entry occurs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Witness {
    /// The catalogue entry's id.
    pub entry: String,
    /// The entry's name (for the reader; not checked).
    pub name: String,
    /// Where the entry occurs: `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    pub simplex: String,
    /// How the mesh was made (generator, seed and index of the search).
    pub origin: String,
    /// Whether the mesh is orientable (checked).
    pub orientable: bool,
    pub n_vertices: usize,
    pub tets: Vec<[u32; 4]>,
    /// The map, per vertex.
    pub f: Vec<f64>,
    pub g: Vec<f64>,
}

impl Witness {
    /// The validated complex and map.
    pub fn mesh(&self) -> Result<(Complex, BivariateMap)> {
        let cx = Complex::build(self.n_vertices, self.tets.clone(), &format!("witness of {}", self.entry))?;
        let map = BivariateMap::from_fields(&self.f, &self.g)?;
        Ok((cx, map))
    }

    /// The number of tetrahedra.
    pub fn n_tets(&self) -> usize {
        self.tets.len()
    }
}

/// Which entries should have witnesses: those within these bounds (the issue's
/// goal is vertex degree ≤ 6, edge degree ≤ 6 — type k ≤ 3 — and crossing type ≤ 3;
/// for the boundary kinds, proofs/boundary.md, those with few exit points and
/// boundary vertices of small degree).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Goal {
    pub vertex_degree: u32,
    pub edge_degree: u32,
    pub crossing_type: u32,
    /// Boundary-kind edges and crossings with at most this many exit points:
    /// `2k` for `edge_boundary`, `j` for `boundary_edge`, `2k + 2m` for
    /// `crossing_boundary`, the two edges' together for `boundary_crossing`; 0: none.
    pub boundary_points: u32,
    /// `vertex_boundary` and `boundary_vertex` entries up to this degree; 0: none.
    pub boundary_vertex_degree: u32,
}

impl Default for Goal {
    fn default() -> Self {
        Goal { vertex_degree: 6, edge_degree: 6, crossing_type: 3, boundary_points: 8, boundary_vertex_degree: 5 }
    }
}

impl Goal {
    /// Whether entries of `kind` at vertex degree `degree` (`None` for the kinds
    /// not split by degree) may be in the goal: which shards of a split catalogue
    /// a search or coverage reads.
    pub fn may_hold(&self, kind: Kind, degree: Option<u32>) -> bool {
        match (kind, degree) {
            (Kind::Vertex, Some(n)) => n <= self.vertex_degree,
            (Kind::VertexBoundary | Kind::BoundaryVertex, Some(n)) => n <= self.boundary_vertex_degree,
            _ => true,
        }
    }

    /// Whether `e` is in the goal.
    pub fn contains(&self, e: &Entry) -> bool {
        let exits = |label: u32| match crate::jacobi::boundary_type_of_label(label as u8) {
            Some(j) => u32::from(j),
            None => 2 * label,
        };
        match e.site() {
            Site::Vertex { n } => n <= self.vertex_degree,
            Site::Edge { k } => 2 * k <= self.edge_degree,
            Site::Crossing { m, .. } => m <= self.crossing_type,
            Site::EdgeBoundary { k } => 2 * k <= self.boundary_points,
            Site::BoundaryEdge { j } => j <= self.boundary_points,
            Site::CrossingBoundary { k, m } => 2 * (k + m) <= self.boundary_points,
            Site::BoundaryCrossing { a, b } => exits(a) + exits(b) <= self.boundary_points,
            Site::VertexBoundary { n } | Site::BoundaryVertex { n } => n <= self.boundary_vertex_degree,
        }
    }
}

/// The `i`-th mesh of a witness search with seed `seed`: small random closed
/// meshes, orientable (bistellar 3-spheres of 5–16 vertices) and non-orientable
/// (the twisted sphere bundle and the non-orientable census meshes, each shuffled
/// by a few bistellar moves, which keep the manifold), with a random map.
pub fn witness_mesh(seed: u64, i: u64) -> Result<(String, Complex, BivariateMap)> {
    let mut rng = Rng::new(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ i.wrapping_mul(0x9E37_79B9));
    let (origin, raw) = match i % 4 {
        0 | 1 => {
            let target = 5 + rng.below(12);
            let walk = Walk { target_vertices: target, moves: target + rng.below(3 * target), seed: rng.next_u64() };
            (format!("bistellar S3 ({target} vertices)"), random_sphere(walk)?)
        }
        2 => {
            let base = sphere_bundle(3, true)?;
            let walk = Walk { target_vertices: 0, moves: rng.below(30), seed: rng.next_u64() };
            ("S2 x~ S1 (3 layers, shuffled)".to_string(), shuffle(base, walk))
        }
        _ => {
            let non_orientable = ["S2xtS1", "RP2xS1", "N_TxI_0110"];
            let name = non_orientable[rng.below(non_orientable.len())];
            let text = CENSUS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t).unwrap_or_default();
            let cx = crate::io::tet::parse_tet(text, name)?.complex;
            let base = RawMesh { n_vertices: cx.n_vertices(), tets: cx.tets().to_vec(), positions: None };
            let walk = Walk { target_vertices: 0, moves: rng.below(30), seed: rng.next_u64() };
            (format!("{name} (shuffled)"), shuffle(base, walk))
        }
    };
    let cx = Complex::build(raw.n_vertices, raw.tets, &origin)?;
    let kind = if rng.below(2) == 0 { MapKind::Float } else { MapKind::Int { max: 2 + rng.below(5) as u32 } };
    let (f, g) = random_map(cx.n_vertices(), kind, rng.next_u64());
    let map = BivariateMap::from_fields(&f, &g)?;
    Ok((format!("{origin}, {kind:?} map, search seed {seed} mesh {i}"), cx, map))
}

/// `base` after the bistellar moves of `walk`, or `base` itself when the walk
/// gets stuck (small census triangulations admit few moves).
fn shuffle(base: RawMesh, walk: Walk) -> RawMesh {
    random_walk(&base, walk).map(|r| r.0).unwrap_or(base)
}

/// Preference between two witnesses of `entry`: orientable first for an
/// orientable entry, then fewer tetrahedra; `true` when `a` is strictly better.
fn better(entry: &Entry, a: &Witness, b: &Witness) -> bool {
    let key = |w: &Witness| (entry.orientable && !w.orientable, w.n_tets());
    key(a) < key(b)
}

/// The witnesses for the goal entries found in one mesh.
fn candidates(index: &Index, goal: &Goal, origin: &str, cx: &Complex, map: &BivariateMap) -> Result<Vec<Witness>> {
    let census = classify(cx, map, Some(index))?;
    let mut out: BTreeMap<String, Witness> = BTreeMap::new();
    for it in census.items {
        let Outcome::Found(id) = it.outcome else { continue };
        // An edge beyond the file's edge degree, found by the edge-class theorem, is no entry.
        let Some(e) = index.entry(&id)? else { continue };
        if !goal.contains(e) || e.kind.is_marked() == cx.is_closed() || out.contains_key(&id) {
            continue;
        }
        out.insert(
            id.clone(),
            Witness {
                entry: id,
                name: e.name.clone(),
                simplex: it.simplex,
                origin: origin.to_string(),
                orientable: cx.is_orientable(),
                n_vertices: cx.n_vertices(),
                tets: cx.tets().to_vec(),
                f: map.values().iter().map(|p| p[0]).collect(),
                g: map.values().iter().map(|p| p[1]).collect(),
            },
        );
    }
    Ok(out.into_values().collect())
}

/// Maps tried per steered mesh.
pub const STEER_TRIES: usize = 400;

/// Searches `count` meshes with seed `seed`, improving `found`, and returns the
/// number of witnesses added or improved. Deterministic: candidates are merged in
/// mesh order.
///
/// * [`Family::Closed`]: every fourth mesh a [`witness_mesh`], the others steered
///   ([`steered_mesh`], [`steered_crossing_mesh`]) towards the vertex and crossing
///   entries still without a witness, in turn, while there are any;
/// * [`Family::Boundary`]: the meshes with boundary of `verify --boundary`
///   ([`nth_boundary_mesh`]: boxes with smooth and random maps, balls cut from
///   bistellar spheres, solid tori), for the boundary-kind entries of the goal.
pub fn search(
    index: &Index,
    goal: &Goal,
    family: Family,
    count: u64,
    seed: u64,
    found: &mut BTreeMap<String, Witness>,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<usize> {
    use rayon::prelude::*;
    // The goal's entries: of a split catalogue, the shards the goal may hold.
    let goal_entries = index.entries_where(&|kind, degree| goal.may_hold(kind, degree))?;
    let entries: BTreeMap<&str, &Entry> = goal_entries.iter().map(|&e| (e.id.as_str(), e)).collect();
    let mut changed = 0;
    let chunk = 64u64;
    let mut start = 0;
    while start < count {
        let end = (start + chunk).min(count);
        // Targets for steering are fixed per chunk, so the run does not depend on thread timing.
        let targets: Vec<&Entry> = goal_entries
            .iter()
            .copied()
            .filter(|e| e.kind != Kind::Edge && !e.kind.is_marked() && goal.contains(e) && needs(e, found.get(&e.id)))
            .collect();
        let batch: Vec<Result<Vec<Witness>>> = (start..end)
            .into_par_iter()
            .map(|i| {
                let (origin, cx, map) = match family {
                    Family::Boundary => {
                        let (name, cx, map) = nth_boundary_mesh(seed, i)?;
                        (format!("{name}, boundary search seed {seed} mesh {i}"), cx, map)
                    }
                    Family::Closed if i % 4 != 0 && !targets.is_empty() => {
                        let e = targets[(i - i / 4 - 1) as usize % targets.len()];
                        let steered = match e.kind {
                            Kind::Crossing => steered_crossing_mesh(seed, i, e, STEER_TRIES)?,
                            _ => steered_mesh(seed, i, e, STEER_TRIES)?,
                        };
                        match steered {
                            Some(m) => m,
                            None => return Ok(Vec::new()),
                        }
                    }
                    Family::Closed => witness_mesh(seed, i)?,
                };
                candidates(index, goal, &origin, &cx, &map)
            })
            .collect();
        for ws in batch {
            for w in ws? {
                let Some(e) = entries.get(w.entry.as_str()) else { continue };
                let replace = match found.get(&w.entry) {
                    None => true,
                    Some(old) => better(e, &w, old),
                };
                if replace {
                    found.insert(w.entry.clone(), w);
                    changed += 1;
                }
            }
        }
        progress(end);
        start = end;
    }
    Ok(changed)
}

/// Whether `entry` still lacks a witness that meets the goal.
fn needs(entry: &Entry, w: Option<&Witness>) -> bool {
    match w {
        None => true,
        Some(w) => entry.orientable && !w.orientable,
    }
}

/// A mesh steered towards vertex entry `e`: a random closed mesh (orientable when
/// the entry is) with a vertex `v` whose link is the entry's domain sphere; the
/// link vertices get exact image coordinates realising the entry's representative
/// DTP around `F(v) = 0` ([`crate::dtp::realise`]), every other vertex a random
/// value. Up to `tries` maps are drawn; only `v` is examined for each (one fiber
/// and the engine's signature), and the first map under which `v` is the entry is
/// returned. `None` when the mesh has no such vertex or no map hit.
pub fn steered_mesh(seed: u64, i: u64, e: &Entry, tries: usize) -> Result<Option<(String, Complex, BivariateMap)>> {
    use crate::bivariate::fiber::BivariateMesh;
    use crate::bivariate::neighbourhood::vertex_neighbourhood;
    use crate::dtp::{realise::realise, Dtp};
    use crate::enumerate::vertex::VertexEvaluator;
    use crate::fiber::star::StarFiber;
    let target = crate::sphere::text::parse_triangles(&e.representative.domain)?;
    let dtp: Dtp = e.representative.dtp.parse()?;
    let want = e.signature.graph.canonical();
    let mut rng = Rng::new(seed ^ i.wrapping_mul(0xD1B5_4A32_D192_ED03) ^ 0x0053_5445_4552);
    let (origin, cx) = loop_mesh(&mut rng, e.orientable, target.n())?;
    let mut chosen = None;
    for v in 0..cx.n_vertices() as u32 {
        let link = cx.vertex_link(v);
        let Some(s) = link.to_sphere().filter(|s| s.n() == target.n()) else { continue };
        if let Some(iso) = s.isomorphism_to(&target) {
            chosen = Some((v, link.vertices.clone(), iso.perm));
            break;
        }
    }
    let Some((v, link_vertices, iso)) = chosen else { return Ok(None) };
    let pts = realise(&dtp);
    for t in 0..tries {
        let (mut f, mut g) = outside_values(cx.n_vertices(), t, &mut rng);
        f[v as usize] = 0.0;
        g[v as usize] = 0.0;
        for (local, &w) in link_vertices.iter().enumerate() {
            let p = pts[iso[local] as usize];
            f[w as usize] = p[0];
            g[w as usize] = p[1];
        }
        let map = BivariateMap::from_fields(&f, &g)?;
        let mesh = BivariateMesh::new(&cx, &map)?;
        let Some(nb) = vertex_neighbourhood(&mesh, v)? else { continue };
        let Some(o) = partner_array(&nb.outer.partner) else { continue };
        let sf = StarFiber::new(&nb.local.sphere, &nb.local.dtp);
        let Some(sig) = VertexEvaluator::new(&sf).signature(&o) else { continue };
        if sig.canonical() == want {
            drop(mesh);
            return Ok(Some((format!("{origin}, steered to {} at vertex {v} (try {t}), search seed {seed} mesh {i}", e.id), cx, map)));
        }
    }
    Ok(None)
}

/// A mesh steered towards crossing entry `e` of types `(k, m)`: a random closed
/// mesh (orientable when the entry is) with two vertex-disjoint edges `ab`, `pq`
/// of degrees at least `2k` and `2m`; their images are put on the two axes so
/// that they cross, and their link vertices on alternating sides with exactly
/// `2k` (`2m`) side changes, which makes them Jacobi edges of those types
/// (THEORY §2). Every other vertex gets a random value. Up to `tries` maps are
/// drawn; only this crossing is examined for each (its outer pairing and the
/// engine's signature). `None` when no map hit.
pub fn steered_crossing_mesh(seed: u64, i: u64, e: &Entry, tries: usize) -> Result<Option<(String, Complex, BivariateMap)>> {
    use crate::bivariate::crossing::crossings;
    use crate::bivariate::fiber::BivariateMesh;
    use crate::bivariate::jacobi::edge_type;
    use crate::bivariate::neighbourhood::crossing_neighbourhood;
    use crate::enumerate::crossing::{counts_direct, crossing_signature};
    let (k, m) = (e.k.unwrap_or(0) as usize, e.m.unwrap_or(0) as usize);
    let want = e.signature.graph.canonical();
    let mut rng = Rng::new(seed ^ i.wrapping_mul(0x94D0_49BB_1331_11EB) ^ 0x0043_524f_5353);
    let (origin, cx) = loop_mesh(&mut rng, e.orientable, 2 * m)?;
    let edges = cx.edges();
    let interior = |d: usize, x: usize| !cx.is_boundary_edge(x) && cx.edge_degree(x) >= d;
    let first: Vec<usize> = (0..edges.len()).filter(|&x| interior(2 * k, x)).collect();
    let second: Vec<usize> = (0..edges.len()).filter(|&x| interior(2 * m, x)).collect();
    if first.is_empty() || second.is_empty() {
        return Ok(None);
    }
    for t in 0..tries {
        let e1 = first[rng.below(first.len())];
        let e2 = second[rng.below(second.len())];
        let ([a, b], [p, q]) = (edges[e1], edges[e2]);
        if [a, b].iter().any(|x| *x == p || *x == q) {
            continue;
        }
        let (mut f, mut g) = outside_values(cx.n_vertices(), t, &mut rng);
        // Sides with exactly 2j changes around a cycle of length d: cut the cycle
        // into 2j runs at random positions and alternate.
        let sides = |d: usize, j: usize, rng: &mut Rng| -> Vec<bool> {
            let mut cuts: Vec<usize> = (0..d).collect();
            for x in 0..d {
                cuts.swap(x, x + rng.below(d - x));
            }
            let mut cuts = cuts[..2 * j].to_vec();
            cuts.sort_unstable();
            let mut out = vec![false; d];
            let mut side = rng.below(2) == 0;
            for r in 0..d {
                if cuts.contains(&r) {
                    side = !side;
                }
                out[r] = side;
            }
            out
        };
        let l1 = cx.edge_link(e1).vertices;
        let l2 = cx.edge_link(e2).vertices;
        let s1 = sides(l1.len(), k, &mut rng);
        let s2 = sides(l2.len(), m, &mut rng);
        let mut mag = || 1.0 + rng.below(20) as f64;
        for (v, up) in l1.iter().zip(&s1) {
            g[*v as usize] = if *up { mag() } else { -mag() };
            f[*v as usize] = mag() - 10.0;
        }
        for (v, right) in l2.iter().zip(&s2) {
            f[*v as usize] = if *right { mag() } else { -mag() };
        }
        for (v, x, y) in [(a, -30.0, 0.0), (b, 30.0, 0.0), (p, 0.0, -30.0), (q, 0.0, 30.0)] {
            f[v as usize] = x;
            g[v as usize] = y;
        }
        let map = BivariateMap::from_fields(&f, &g)?;
        let mesh = BivariateMesh::new(&cx, &map)?;
        let (t1, t2) = (edge_type(&mesh, e1 as u32), edge_type(&mesh, e2 as u32));
        if t1.k != Some(k as u32) || t2.k != Some(m as u32) {
            continue;
        }
        let Some(c) = crossings(&mesh, &[e1 as u32, e2 as u32]).into_iter().next() else { continue };
        let nb = crossing_neighbourhood(&mesh, &c)?;
        let Some(o) = partner_array(&nb.outer.partner) else { continue };
        let (k1, m1) = (nb.outer.edges[0].k.unwrap_or(0) as usize, nb.outer.edges[1].k.unwrap_or(0) as usize);
        let counts = counts_direct(k1, m1, &o);
        if !counts.connected() {
            continue;
        }
        if crossing_signature(k1 as u8, m1 as u8, &counts).canonical() == want {
            drop(mesh);
            return Ok(Some((format!("{origin}, steered to {} at edges {a}-{b} x {p}-{q} (try {t}), search seed {seed} mesh {i}", e.id), cx, map)));
        }
    }
    Ok(None)
}

/// Random float values centred on 0 for the vertices outside a steered star, at
/// scale 40, 120 or 400 by try `t`: the star's coordinates are at most 30 in
/// absolute value, so near and far values give the rest of the mesh different
/// ways to pair the exit points.
fn outside_values(n: usize, t: usize, rng: &mut Rng) -> (Vec<f64>, Vec<f64>) {
    let (mut f, mut g) = random_map(n, MapKind::Float, rng.next_u64());
    let scale = [40.0, 120.0, 400.0][t % 3];
    for x in f.iter_mut().chain(g.iter_mut()) {
        *x = (*x - 0.5) * scale;
    }
    (f, g)
}

/// A random closed mesh for steering: a bistellar sphere (orientable) or a
/// shuffled twisted bundle (non-orientable), with enough moves that vertices of
/// degree `degree` are common.
fn loop_mesh(rng: &mut Rng, orientable: bool, degree: usize) -> Result<(String, Complex)> {
    let (origin, raw) = if orientable {
        let target = 7 + rng.below(18);
        let walk = Walk { target_vertices: target, moves: 2 * target + rng.below(3 * target), seed: rng.next_u64() };
        (format!("bistellar S3 ({target} vertices)"), random_sphere(walk)?)
    } else {
        let base = sphere_bundle(3, true)?;
        let walk = Walk { target_vertices: 0, moves: 5 + rng.below(10 * degree), seed: rng.next_u64() };
        ("S2 x~ S1 (3 layers, shuffled)".to_string(), shuffle(base, walk))
    };
    Ok((origin.clone(), Complex::build(raw.n_vertices, raw.tets, &origin)?))
}

/// Re-verifies a witness against `cat`: a mesh of the stated orientability,
/// closed for the closed kinds and with boundary for the boundary kinds
/// ([`Kind::is_marked`]: the marked kinds live on meshes with boundary), engine and walk-fiber oracle agreeing on every singular
/// simplex (with the circle/arc marks where they meet `∂M`), and the named
/// simplex classified as the named entry.
pub fn check(w: &Witness, index: &Index) -> std::result::Result<(), String> {
    let (cx, map) = w.mesh().map_err(|e| e.to_string())?;
    let kind = index
        .entry(&w.entry)
        .map_err(|e| e.to_string())?
        .map(|e| e.kind)
        .ok_or_else(|| format!("entry {} is not in the catalogue", w.entry))?;
    match (kind.is_marked(), cx.is_closed()) {
        (false, false) => return Err("the mesh has boundary".into()),
        (true, true) => return Err(format!("the mesh is closed, but a {} entry needs a boundary", kind.as_str())),
        _ => {}
    }
    if cx.is_orientable() != w.orientable {
        return Err(format!("the mesh is {}orientable, the file says otherwise", if cx.is_orientable() { "" } else { "non-" }));
    }
    let r = verify_mesh(&cx, &map, Some(index)).map_err(|e| e.to_string())?;
    if let Some(d) = r.disagreements.first() {
        return Err(format!("engine and oracle disagree at {}: {}", d.simplex, d.what));
    }
    if let Some(d) = r.not_in_catalogue.first() {
        return Err(format!("{}: {}", d.simplex, d.what));
    }
    match &outcome_of(w, &cx, &map, index)? {
        Outcome::Found(id) if *id == w.entry => Ok(()),
        Outcome::Found(id) => Err(format!("{} classifies as {id}, not {}", w.simplex, w.entry)),
        other => Err(format!("{} classifies as {other:?}, not {}", w.simplex, w.entry)),
    }
}

/// How the witness's simplex classifies in its mesh.
fn outcome_of(w: &Witness, cx: &Complex, map: &BivariateMap, index: &Index) -> std::result::Result<Outcome, String> {
    let census = classify(cx, map, Some(index)).map_err(|e| e.to_string())?;
    census
        .items
        .into_iter()
        .find(|it| it.simplex == w.simplex)
        .map(|it| it.outcome)
        .ok_or_else(|| format!("{} is not a singular simplex of the mesh", w.simplex))
}

/// For a witness whose entry `index` lacks: `Ok` when its simplex is of a kind
/// the catalogue does not enumerate or lies beyond its bounds (the catalogue
/// cannot judge it), an error when it lies within them (the entry should be there).
fn beyond(w: &Witness, index: &Index) -> std::result::Result<(), String> {
    let (cx, map) = w.mesh().map_err(|e| e.to_string())?;
    match outcome_of(w, &cx, &map, index)? {
        Outcome::Uncatalogued | Outcome::New | Outcome::KnownClass { .. } => Ok(()),
        other => Err(format!("entry {} is not in the catalogue ({} classifies as {other:?})", w.entry, w.simplex)),
    }
}

/// The witness re-keyed to the entry of `index` that its simplex classifies as,
/// with that entry's name: how a witness folder follows a change of ids (schema
/// 1 to 2). An error when the simplex is in no entry; the result still has to
/// pass [`check`].
pub fn rekey(w: &Witness, index: &Index) -> std::result::Result<Witness, String> {
    let (cx, map) = w.mesh().map_err(|e| e.to_string())?;
    let outcome = outcome_of(w, &cx, &map, index)?;
    let Outcome::Found(id) = &outcome else {
        return Err(format!("{} classifies as {outcome:?}", w.simplex));
    };
    let e = index.entry(id).map_err(|e| e.to_string())?.ok_or_else(|| format!("no entry {id}"))?;
    Ok(Witness { entry: id.clone(), name: e.name.clone(), ..w.clone() })
}

/// Loads every `*.json` witness of `dir`, sorted by file name.
pub fn load_dir(dir: &Path) -> Result<Vec<(String, Witness)>> {
    let mut out = Vec::new();
    let rd = std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?;
    for ent in rd {
        let p = ent.map_err(|e| Error::io(dir, e))?.path();
        if p.extension().and_then(|x| x.to_str()) != Some("json") {
            continue;
        }
        let text = std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))?;
        let w: Witness = serde_json::from_str(&text).map_err(|e| {
            Error::parse(p.display().to_string(), e.line(), format!("not a witness file: {e}"))
        })?;
        out.push((p.display().to_string(), w));
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(out)
}

/// Writes one file per witness, `DIR/<entry id>.json`, atomically.
pub fn save_dir(dir: &Path, found: &BTreeMap<String, Witness>) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    for (id, w) in found {
        let text = serde_json::to_string(w).map_err(|e| Error::Internal(e.to_string()))?;
        crate::io::write_atomic(&dir.join(format!("{id}.json")), format!("{text}\n").as_bytes())?;
    }
    Ok(())
}

/// Witness coverage of a goal, by kind and degree.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Coverage {
    /// `(kind, degree or type) -> [entries, with a witness, orientable entries, with an orientable witness]`.
    pub rows: BTreeMap<(String, String), [usize; 4]>,
    /// Goal entries without a witness (ids).
    pub missing: Vec<String>,
    /// Orientable goal entries whose witness is non-orientable.
    pub not_orientable: Vec<String>,
}

impl Coverage {
    /// Tabulates the witnesses `found` (by entry id) against the goal entries
    /// among `entries`.
    pub fn new<'a>(entries: impl IntoIterator<Item = &'a Entry>, goal: &Goal, found: &BTreeMap<String, Witness>) -> Coverage {
        let mut c = Coverage::default();
        for e in entries.into_iter().filter(|e| goal.contains(e)) {
            let degree = match e.kind {
                Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => format!("n={}", e.n.unwrap_or(0)),
                Kind::Edge | Kind::EdgeBoundary => format!("k={}", e.k.unwrap_or(0)),
                Kind::BoundaryEdge => format!("j={}", e.k.unwrap_or(0)),
                Kind::Crossing | Kind::CrossingBoundary => format!("({},{})", e.k.unwrap_or(0), e.m.unwrap_or(0)),
                // The edges' labels: interior types, and `b{j}` for edges of ∂M.
                Kind::BoundaryCrossing => {
                    let label = |x: Option<u32>| crate::jacobi::label_text(x.unwrap_or(0) as u8);
                    format!("({},{})", label(e.k), label(e.m))
                }
            };
            let row = c.rows.entry((e.kind.as_str().to_string(), degree)).or_default();
            let w = found.get(&e.id);
            row[0] += 1;
            row[1] += w.is_some() as usize;
            if e.orientable {
                row[2] += 1;
                row[3] += w.is_some_and(|w| w.orientable) as usize;
            }
            match w {
                None => c.missing.push(e.id.clone()),
                Some(w) if e.orientable && !w.orientable => c.not_orientable.push(e.id.clone()),
                _ => {}
            }
        }
        c
    }

    /// Whether every goal entry has a witness and every orientable one an orientable witness.
    pub fn complete(&self) -> bool {
        self.missing.is_empty() && self.not_orientable.is_empty()
    }

    /// A Markdown table.
    pub fn to_markdown(&self) -> String {
        let mut s = String::from("| kind | degree | entries | witnessed | orientable entries | with orientable witness |\n|---|---|---:|---:|---:|---:|\n");
        let mut tot = [0usize; 4];
        for ((k, d), r) in &self.rows {
            s += &format!("| {k} | {d} | {} | {} | {} | {} |\n", r[0], r[1], r[2], r[3]);
            for i in 0..4 {
                tot[i] += r[i];
            }
        }
        s += &format!("| **all** | | **{}** | **{}** | **{}** | **{}** |\n", tot[0], tot[1], tot[2], tot[3]);
        s
    }
}

/// The result of re-verifying a folder of witnesses.
#[derive(Clone, Debug, Default)]
pub struct CheckReport {
    /// Witnesses that passed [`check`].
    pub passed: BTreeMap<String, Witness>,
    /// `(file, why)` for every witness that did not.
    pub failures: Vec<(String, String)>,
    /// `(file, why)` for every witness of an entry the catalogue cannot hold: its
    /// simplex is of a kind the catalogue does not enumerate, or beyond its bounds
    /// (e.g. a boundary-vertex witness against `catalogue.json`, whose vertex kinds
    /// of `∂M` live in the split form only). Not failures, and not checked.
    pub beyond: Vec<(String, String)>,
}

impl CheckReport {
    /// The summary line: `N witnesses re-verified, F failed[, B beyond this catalogue]`.
    pub fn summary(&self) -> String {
        let mut s = format!("{} witnesses re-verified, {} failed", self.passed.len(), self.failures.len());
        if !self.beyond.is_empty() {
            s += &format!(", {} beyond this catalogue's kinds or bounds (not checked)", self.beyond.len());
        }
        s
    }
}

/// Re-verifies every witness (in parallel); a witness of an entry that is not in
/// `cat` fails.
pub fn check_all(index: &Index, witnesses: Vec<(String, Witness)>) -> CheckReport {
    check_all_with_progress(index, witnesses, &|_, _| {})
}

/// [`check_all`], reporting (witnesses checked, total) as it goes.
pub fn check_all_with_progress(
    index: &Index,
    witnesses: Vec<(String, Witness)>,
    progress: &(dyn Fn(u64, u64) + Sync),
) -> CheckReport {
    use rayon::prelude::*;
    let total = witnesses.len() as u64;
    let done = std::sync::atomic::AtomicU64::new(0);
    progress(0, total);
    let results: Vec<(String, Witness, std::result::Result<bool, String>)> = witnesses
        .into_par_iter()
        .map(|(file, w)| {
            let r = match index.entry(&w.entry) {
                Err(e) => Err(e.to_string()),
                Ok(Some(_)) => check(&w, index).map(|()| true),
                Ok(None) => beyond(&w, index).map(|()| false),
            };
            progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, total);
            (file, w, r)
        })
        .collect();
    let mut rep = CheckReport::default();
    for (file, w, r) in results {
        match r {
            Ok(true) => {
                rep.passed.insert(w.entry.clone(), w);
            }
            Ok(false) => rep.beyond.push((file, format!("entry {} is of a kind or degree this catalogue does not hold", w.entry))),
            Err(why) => rep.failures.push((file, why)),
        }
    }
    rep
}
