//! Signature graphs computed independently from fibers over walk points (THEORY §4.5, §7).
//!
//! For a singular simplex — a vertex with a Jacobi central edge, a Jacobi edge, a
//! crossing of two Jacobi edge images — we walk a small circle clockwise around
//! its image and take one exact symbolic probe per region ([`super::exact`]):
//!
//! * vertex `C`: the rays `r_i = F(v_i) − c` of Jacobi central edges are Jacobi
//!   regions (probe `c + ε r_i`); a regular region is the arc between two of them,
//!   entered just clockwise of the first (`c + ε(r + δ·perp_cw r)`) and left just
//!   counterclockwise of the next. Inside an arc, regular rays are crossed
//!   explicitly and must map components one to one;
//! * edge `ab` (`a < b`, at the midpoint `p` of its image, `d = F(b) − F(a)`):
//!   above `p + ε·perp_ccw d`, on the edge toward `b` `p + ε d`, below
//!   `p + ε·perp_cw d`, on the edge toward `a` `p − ε d`;
//! * crossing of `e1 = ab` and `e2`: the four quadrants `p + ε(±d1 ± d2)` and the
//!   four half-edges `p ± ε d_i`.
//!
//! In each region the fiber is computed through the *whole mesh*; its components
//! that meet the closed star (for a crossing, of either edge) are the region's
//! nodes. A regular node and a Jacobi node are linked when they share an active
//! face; with closed simplices every face active next to a Jacobi direction is
//! active at it, so each regular node has exactly one partner on each side — this
//! is checked, not assumed.
//!
//! The result is a [`RawSignature`] in walk order `R0, J0, R1, J1, …` (`J_i` between
//! `R_i` and `R_{i+1 mod m}`), together with the raw local data an enumeration
//! engine needs to predict it (link, DTP, exit points, outer pairing), and the same
//! graph with a circle/arc mark per node ([`MarkedSignature`]: an arc is a
//! component through a face of `∂M`).
//!
//! Meshes with boundary (proofs/boundary.md, "Boundary edges", "Boundary
//! vertices"; THEORY §9.1): an edge in `∂M` is walked like an interior edge, its
//! Jacobi label `boundary_label(j)` for `j ≠ 1` sign changes along its link path
//! ([`BoundaryEdgeLocal`]); a boundary vertex like an interior one over all rays of
//! its link disk, the Jacobi rays those of central edges of type ≠ 1 (interior `k`,
//! boundary `j`) ([`boundary_vertex_neighbourhood`]); crossings of boundary Jacobi
//! edges like any crossing. [`survey`] returns all of them.
//!
//! Complexity: one fiber, O(T), per probe: `3n` probes for a vertex of degree `n`,
//! 4 for an edge, 8 for a crossing.

use std::collections::BTreeSet;

use super::crossing::Crossing;
use super::exact::{ratio, Probe, SymVec};
use super::fiber::{fiber, BivariateMesh, Face, Fiber};
use super::jacobi::{canonical_cyclic, edge_type, EdgeKind};
use super::outer::{
    crossing_outer_over, crossing_probe, edge_outer, vertex_outer, CrossingOuter, EdgeOuter,
    VertexOuter,
};
use crate::disk::Disk;
use crate::dtp::Dtp;
use crate::error::{Error, Result};
use crate::mesh::VertexLink;
use crate::predicates::Sign;
use crate::sphere::Sphere;

pub use crate::signature::{JacobiRegion, MarkedSignature, RawSignature, RegularRegion};

/// Node counts of the regular regions, in walk order.
pub fn regular_counts(sig: &RawSignature) -> Vec<usize> {
    sig.regular.iter().map(|r| r.left.len()).collect()
}

/// Fiber components over one probe that meet a closed star.
struct LocalFiber {
    fib: Fiber,
    /// Component ids of `fib` that meet the star, increasing; node `i` is `comps[i]`.
    comps: Vec<u32>,
}

impl LocalFiber {
    fn new(mesh: &BivariateMesh, probe: &Probe, star: &BTreeSet<Face>) -> LocalFiber {
        let fib = fiber(mesh, probe);
        let comps: BTreeSet<u32> = fib
            .faces
            .iter()
            .enumerate()
            .filter(|(_, f)| star.contains(f))
            .map(|(i, _)| fib.component[i])
            .collect();
        LocalFiber {
            fib,
            comps: comps.into_iter().collect(),
        }
    }
    fn n(&self) -> usize {
        self.comps.len()
    }
    /// Per node, whether its component is an arc: whether it passes through a face
    /// lying in `∂M` — a boundary triangle (a triangle of one tetrahedron), or an
    /// edge or vertex of `∂M`. Over a regular walk probe the fiber is a 1-manifold
    /// whose ends lie in boundary triangles, and a circle passes through none
    /// (proofs/boundary.md, Decided (a)); over a probe on the image of an edge in
    /// `∂M` (a boundary Jacobi direction) or at a boundary vertex the component
    /// through that edge or vertex touches `∂M` there, though possibly in no
    /// boundary triangle's interior (THEORY §9.1).
    fn arcs(&self, mesh: &BivariateMesh) -> Vec<bool> {
        let mut arc = vec![false; self.n()];
        for (i, f) in self.fib.faces.iter().enumerate() {
            if face_in_boundary(mesh, *f) {
                if let Some(node) = self.node_of_component(self.fib.component[i]) {
                    arc[node as usize] = true;
                }
            }
        }
        arc
    }
    fn node_of_component(&self, c: u32) -> Option<u32> {
        self.comps.binary_search(&c).ok().map(|i| i as u32)
    }
    /// The node through edge `e`: at a Jacobi probe, the edge crossed is active and
    /// its component is the region's singular node (THEORY §4.5).
    fn singular_node(&self, e: u32, what: &str) -> Result<u32> {
        let i = self.fib.face_index(Face::Edge(e)).ok_or_else(|| {
            Error::Internal(format!("{what}: the Jacobi edge is not active over its own image"))
        })?;
        self.node_of_component(self.fib.component[i])
            .ok_or_else(|| Error::Internal(format!("{what}: the Jacobi edge's component misses the star")))
    }
}

/// Whether face `f` lies in `∂M`: a triangle of one tetrahedron, or an edge or vertex
/// of such a triangle.
fn face_in_boundary(mesh: &BivariateMesh, f: Face) -> bool {
    let cx = mesh.complex();
    match f {
        Face::Triangle(t) => cx.triangle_tets()[t as usize][1] == crate::mesh::NONE,
        Face::Edge(e) => cx.is_boundary_edge(e as usize),
        Face::Vertex(v) => cx.is_boundary_vertex(v),
    }
}

/// For each node of `from`, the node of `to` sharing its active faces. Fails if a
/// face of `from` is inactive in `to`, or one node meets two nodes of `to`.
fn link(from: &LocalFiber, to: &LocalFiber, what: &str) -> Result<Vec<u32>> {
    let mut out = Vec::with_capacity(from.n());
    for &c in &from.comps {
        let mut partner: Option<u32> = None;
        for (i, f) in from.fib.faces.iter().enumerate() {
            if from.fib.component[i] != c {
                continue;
            }
            let j = to.fib.face_index(*f).ok_or_else(|| {
                Error::Internal(format!(
                    "{what}: face {f:?} active next to a Jacobi direction but not at it"
                ))
            })?;
            let node = to.node_of_component(to.fib.component[j]).ok_or_else(|| {
                Error::Internal(format!("{what}: partner component does not meet the star"))
            })?;
            match partner {
                None => partner = Some(node),
                Some(p) if p != node => {
                    return Err(Error::Internal(format!(
                        "{what}: one component meets two partner components"
                    )))
                }
                _ => {}
            }
        }
        out.push(partner.ok_or_else(|| Error::Internal(format!("{what}: empty component")))?);
    }
    Ok(out)
}

/// Checks that `map` (from a regular side to a ray) is a bijection and inverts it.
fn invert_bijection(map: &[u32], n_to: usize, what: &str) -> Result<Vec<u32>> {
    let mut inv = vec![u32::MAX; n_to];
    for (i, &j) in map.iter().enumerate() {
        if inv[j as usize] != u32::MAX {
            return Err(Error::Internal(format!(
                "{what}: two components merge at a regular direction"
            )));
        }
        inv[j as usize] = i as u32;
    }
    if map.len() != n_to || inv.contains(&u32::MAX) {
        return Err(Error::Internal(format!(
            "{what}: component count changes at a regular direction ({} vs {n_to})",
            map.len()
        )));
    }
    Ok(inv)
}

/// All faces of the given tetrahedra (a closed star).
fn closed_star(mesh: &BivariateMesh, tets: impl Iterator<Item = u32>) -> BTreeSet<Face> {
    tets.flat_map(|t| mesh.tet_faces(t)).collect()
}

/// Everything the oracle knows about a singular vertex.
#[derive(Clone, Debug)]
pub struct VertexNeighbourhood {
    /// Link, exit triangles (indices into `outer.link.triangles`), their signs, and
    /// the outer pairing read off the mesh.
    pub outer: VertexOuter,
    /// Sphere (labels as in `outer.link`), DTP, central edge types, Jacobi rays in
    /// walk (clockwise) order. When `local.dtp_mirrored`, clockwise walk order is
    /// counterclockwise for the canonical DTP: reverse the signature.
    pub local: VertexLocal,
    /// Components meeting the closed star in each elementary sector, clockwise from
    /// the sector just after `r_0`.
    pub sector_counts: Vec<usize>,
    /// The signature graph from walk fibers.
    pub signature: RawSignature,
    /// The same graph with each node marked circle or arc: all circles unless the
    /// fiber near the vertex reaches `∂M` (proofs/boundary.md, Decided (a)).
    pub marked: MarkedSignature,
}

/// The clockwise slots of the `n` rays `F(v_i) − c` among all `2n` rays and their
/// opposites, by exact SoS orientation comparisons; `r_0` gets slot 0. O(n log n).
pub fn ray_slots(mesh: &BivariateMesh, c: u32, link_vertices: &[u32]) -> Vec<u16> {
    let ex = mesh.exact();
    let n = link_vertices.len();
    // Direction (i, barred) is s·(F(v_i) − c) with s = −1 when barred.
    let cross = |(i, bi): (usize, bool), (j, bj): (usize, bool)| -> Sign {
        if i == j {
            return Sign::Zero;
        }
        ex.orient(c, link_vertices[i], link_vertices[j])
            .flip_if(bi != bj)
    };
    let half = |w: (usize, bool)| -> u8 {
        if w.0 == 0 {
            return if w.1 { 2 } else { 0 };
        }
        match cross((0, false), w) {
            Sign::Negative => 1,
            _ => 3,
        }
    };
    let mut dirs: Vec<(usize, bool)> = (0..n).flat_map(|i| [(i, false), (i, true)]).collect();
    dirs.sort_by(|&w1, &w2| {
        let (h1, h2) = (half(w1), half(w2));
        if h1 != h2 {
            return h1.cmp(&h2);
        }
        // Same open half-turn: w1 first when w2 is clockwise of it.
        match cross(w1, w2) {
            Sign::Negative => std::cmp::Ordering::Less,
            Sign::Positive => std::cmp::Ordering::Greater,
            Sign::Zero => std::cmp::Ordering::Equal,
        }
    });
    let mut pos = vec![0u16; n];
    for (slot, &(i, barred)) in dirs.iter().enumerate() {
        if !barred {
            pos[i] = slot as u16;
        }
    }
    pos
}

/// Central edge types and the clockwise order of the rays at an interior vertex.
struct Angular {
    central_types: Vec<u32>,
    slots: Vec<u16>,
    /// Local labels in clockwise ray order.
    order: Vec<u32>,
    /// Positions in `order` of the Jacobi rays.
    jacobi_idx: Vec<usize>,
}

/// The clockwise ray order of the link vertices of `v` and the positions in it of
/// the rays for which `is_jacobi(local label)` holds. O(n log n) exact orientations.
fn ray_order(
    mesh: &BivariateMesh,
    v: u32,
    link_vertices: &[u32],
    is_jacobi: &dyn Fn(usize) -> bool,
) -> (Vec<u16>, Vec<u32>, Vec<usize>) {
    let n = link_vertices.len();
    let slots = ray_slots(mesh, v, link_vertices);
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by_key(|&i| slots[i as usize]);
    let jacobi_idx: Vec<usize> = (0..n).filter(|&j| is_jacobi(order[j] as usize)).collect();
    (slots, order, jacobi_idx)
}

/// Reads the angular data of `v`; `k_of(e)` is the type of edge `e` (`None` on the
/// boundary), e.g. `edge_type(mesh, e).k` or a precomputed [`super::jacobi::JacobiSet`].
fn angular_data(
    mesh: &BivariateMesh,
    v: u32,
    link_vertices: &[u32],
    k_of: &dyn Fn(u32) -> Option<u32>,
) -> Result<Angular> {
    let cx = mesh.complex();
    let central_types: Vec<u32> = link_vertices
        .iter()
        .map(|&w| {
            let e = cx.edge_id(v, w).expect("link vertices are neighbours") as u32;
            k_of(e).ok_or_else(|| {
                Error::Input(format!("vertex {v} is on the boundary (edge {v}-{w})"))
            })
        })
        .collect::<Result<_>>()?;
    let (slots, order, jacobi_idx) =
        ray_order(mesh, v, link_vertices, &|l| central_types[l] != 1);
    Ok(Angular {
        central_types,
        slots,
        order,
        jacobi_idx,
    })
}

/// The vertex Jacobi type of `v` (THEORY §4.3) from the exact angular order of its
/// rays and the link-read types of its central edges: `Ok(None)` for a regular
/// vertex, an input error on the boundary. O(n log n + Σ edge degrees).
pub fn vertex_jacobi_type(mesh: &BivariateMesh, v: u32) -> Result<Option<Vec<u32>>> {
    let cx = mesh.complex();
    if cx.is_boundary_vertex(v) {
        return Err(Error::Input(format!("vertex {v} is on the boundary")));
    }
    let link: Vec<u32> = cx.neighbours(v).collect();
    let ang = angular_data(mesh, v, &link, &|e| edge_type(mesh, e).k)?;
    if ang.jacobi_idx.is_empty() {
        return Ok(None);
    }
    let types: Vec<u32> = ang
        .jacobi_idx
        .iter()
        .map(|&j| ang.central_types[ang.order[j] as usize])
        .collect();
    Ok(Some(canonical_cyclic(&types)))
}

/// The local data of a singular interior vertex that the engine predicts from:
/// the link sphere and the DTP, read by exact angular comparisons (THEORY §4.1,
/// §4.2), and the central edge types (§4.3). No fibers are computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexLocal {
    /// The link as a sphere with local labels (`link.vertices[i]` is label `i`).
    pub sphere: Sphere,
    /// The DTP as read: slot of each local label's ray, `r_0` at slot 0.
    pub dtp_raw: Dtp,
    /// `dtp_raw.canonical()` (its mirror when `dtp_mirrored`).
    pub dtp: Dtp,
    pub dtp_mirrored: bool,
    /// Jacobi type `k` of each central edge `C v_i`, by local label.
    pub central_types: Vec<u32>,
    /// Local labels of the Jacobi central edges in clockwise order: `J_0, J_1, …`.
    pub jacobi_rays: Vec<u32>,
    /// The vertex Jacobi type: the canonical cyclic list of their types.
    pub jacobi_type: Vec<u32>,
}

impl VertexLocal {
    /// The types of the Jacobi central edges in clockwise order (the signature's
    /// Jacobi labels up to rotation and reversal).
    pub fn jacobi_labels(&self) -> Vec<u8> {
        self.jacobi_rays
            .iter()
            .map(|&l| self.central_types[l as usize] as u8)
            .collect()
    }
}

/// The local data of the vertex whose link is `link`; `Ok(None)` when no central
/// edge is Jacobi, an input error on the boundary. `k_of(e)` is the type of edge
/// `e`, e.g. from a [`super::jacobi::JacobiSet`]. O(n log n) exact orientations
/// for degree `n`, plus `n` calls of `k_of`.
pub fn vertex_local(
    mesh: &BivariateMesh,
    link: &VertexLink,
    k_of: &dyn Fn(u32) -> Option<u32>,
) -> Result<Option<VertexLocal>> {
    Ok(local_and_angular(mesh, link, k_of)?.map(|(l, _)| l))
}

fn local_and_angular(
    mesh: &BivariateMesh,
    link: &VertexLink,
    k_of: &dyn Fn(u32) -> Option<u32>,
) -> Result<Option<(VertexLocal, Angular)>> {
    let v = link.center;
    let sphere = link.to_sphere().ok_or_else(|| {
        Error::Input(format!("vertex {v} is on the boundary: its link is a disk"))
    })?;
    let ang = angular_data(mesh, v, &link.vertices, k_of)?;
    let dtp_raw = Dtp::from_positions(ang.slots.clone())?;
    let dtp = dtp_raw.canonical();
    // r_0 is at slot 0 already, so canonicalisation only mirrors, when v1 is in the second half.
    let dtp_mirrored = !dtp_raw.is_canonical();
    if ang.jacobi_idx.is_empty() {
        return Ok(None);
    }
    let jacobi_rays: Vec<u32> = ang.jacobi_idx.iter().map(|&j| ang.order[j]).collect();
    let types: Vec<u32> = jacobi_rays
        .iter()
        .map(|&l| ang.central_types[l as usize])
        .collect();
    let local = VertexLocal {
        sphere,
        dtp_raw,
        dtp,
        dtp_mirrored,
        central_types: ang.central_types.clone(),
        jacobi_rays,
        jacobi_type: canonical_cyclic(&types),
    };
    Ok(Some((local, ang)))
}

/// What the walk round a vertex image gives.
struct VertexWalk {
    sector_counts: Vec<usize>,
    signature: RawSignature,
    marked: MarkedSignature,
}

/// The walk round `F(v)` (THEORY §4.5; for a boundary vertex proofs/boundary.md,
/// "Boundary vertices", THEORY §9.1): one probe on every ray and just clockwise and
/// counterclockwise of it; the fiber must be the same at both ends of every
/// elementary sector and map one to one across the regular rays (checked). `order`
/// lists the local labels in clockwise ray order, `jacobi_idx` the positions in it
/// of the Jacobi rays (at least one), `labels` the Jacobi label of each central
/// edge by local label.
fn walk_vertex(
    mesh: &BivariateMesh,
    vlink: &VertexLink,
    order: &[u32],
    jacobi_idx: &[usize],
    labels: &[u8],
) -> Result<VertexWalk> {
    let cx = mesh.complex();
    let v = vlink.center;
    let n = vlink.vertices.len();
    let star = closed_star(mesh, cx.vertex_tets(v).iter().copied());
    let ex = mesh.exact();
    let base = Probe::vertex(ex, v);
    let dir = |j: usize| SymVec::from_to(ex, v, vlink.vertices[order[j] as usize]);
    let ray: Vec<LocalFiber> = (0..n)
        .map(|j| LocalFiber::new(mesh, &base.offset(dir(j)), &star))
        .collect();
    let cw: Vec<LocalFiber> = (0..n)
        .map(|j| LocalFiber::new(mesh, &base.offset(dir(j)).offset(dir(j).perp_cw()), &star))
        .collect();
    let ccw: Vec<LocalFiber> = (0..n)
        .map(|j| LocalFiber::new(mesh, &base.offset(dir(j)).offset(dir(j).perp_ccw()), &star))
        .collect();
    let what = format!("vertex {v}");
    // The fiber is constant on an elementary sector: both ends see the same faces.
    for j in 0..n {
        if cw[j].fib.faces != ccw[(j + 1) % n].fib.faces {
            return Err(Error::Internal(format!(
                "{what}: the fiber changes inside elementary sector {j}"
            )));
        }
    }
    let sector_counts: Vec<usize> = (0..n).map(|j| cw[j].n()).collect();
    let m = jacobi_idx.len();
    let mut regular = Vec::with_capacity(m);
    let mut jacobi = Vec::with_capacity(m);
    let (mut regular_arcs, mut jacobi_arcs) = (Vec::with_capacity(m), Vec::with_capacity(m));
    for i in 0..m {
        let (prev, next) = (jacobi_idx[(i + m - 1) % m], jacobi_idx[i]);
        let left = link(&cw[prev], &ray[prev], &what)?;
        // Follow each node of the sector after `prev` through the regular rays up to `next`.
        let mut cur: Vec<u32> = (0..cw[prev].n() as u32).collect();
        let mut j = prev;
        loop {
            let r = (j + 1) % n;
            // Sector j ends at ray r: same faces as ccw[r].
            let to_end = link(&cw[j], &ccw[r], &what)?;
            cur = cur.iter().map(|&x| to_end[x as usize]).collect();
            if r == next {
                break;
            }
            let w = format!("{what}, regular ray of v{}", order[r]);
            let into = link(&ccw[r], &ray[r], &w)?;
            invert_bijection(&into, ray[r].n(), &w)?;
            let out = link(&cw[r], &ray[r], &w)?;
            let back = invert_bijection(&out, ray[r].n(), &w)?;
            cur = cur
                .iter()
                .map(|&x| back[into[x as usize] as usize])
                .collect();
            j = r;
        }
        let at_j = link(&ccw[next], &ray[next], &what)?;
        let right: Vec<u32> = cur.iter().map(|&x| at_j[x as usize]).collect();
        regular.push(RegularRegion { left, right });
        // R_i's nodes are the components of the sector just after J_{i-1}.
        regular_arcs.push(cw[prev].arcs(mesh));
        let central = cx
            .edge_id(v, vlink.vertices[order[next] as usize])
            .expect("link vertices are neighbours") as u32;
        jacobi.push(JacobiRegion {
            label: labels[order[next] as usize],
            nodes: ray[next].n() as u32,
            singular: ray[next].singular_node(central, &what)?,
        });
        jacobi_arcs.push(ray[next].arcs(mesh));
    }
    let signature = RawSignature { regular, jacobi };
    let marked = MarkedSignature { graph: signature.clone(), regular_arcs, jacobi_arcs };
    Ok(VertexWalk { sector_counts, signature, marked })
}

/// Computes the neighbourhood of vertex `v`; `Ok(None)` when no central edge is
/// Jacobi (the vertex is regular), an input error when `v` is on the boundary
/// (then [`boundary_vertex_neighbourhood`]).
pub fn vertex_neighbourhood(mesh: &BivariateMesh, v: u32) -> Result<Option<VertexNeighbourhood>> {
    if mesh.complex().is_boundary_vertex(v) {
        return Err(Error::Input(format!(
            "vertex {v} is on the boundary: its link is a disk (see boundary_vertex_neighbourhood)"
        )));
    }
    let outer = vertex_outer(mesh, v)?;
    let Some((local, ang)) = local_and_angular(mesh, &outer.link, &|e| edge_type(mesh, e).k)? else {
        return Ok(None);
    };
    let labels: Vec<u8> = local
        .central_types
        .iter()
        .map(|&k| EdgeKind::Interior(k).label().ok_or_else(|| Error::Input(format!("vertex {v}: a central edge of type {k} does not fit a label"))))
        .collect::<Result<_>>()?;
    let walk = walk_vertex(mesh, &outer.link, &ang.order, &ang.jacobi_idx, &labels)?;
    Ok(Some(VertexNeighbourhood {
        outer,
        local,
        sector_counts: walk.sector_counts,
        signature: walk.signature,
        marked: walk.marked,
    }))
}

/// The local data of a singular boundary vertex that an engine predicts from
/// (proofs/boundary.md, "Boundary vertices"; THEORY §9.1): the link disk, the DTP
/// of all its rays (read exactly as for a sphere, [`ray_slots`]), and the central
/// edges — interior ones typed by `k` from their link cycle, those in `∂M` by `j`
/// from their link path. No fibers are computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoundaryVertexLocal {
    /// The link as a disk with local labels (`link.vertices[i]` is label `i`), built
    /// by [`Disk::from_oriented_triangles`] from `link.triangles`, whose order it
    /// keeps: disk triangle `i` is link triangle `i`, the cone of tetrahedron
    /// `link.tets[i]` (checked).
    pub disk: Disk,
    /// The DTP as read: slot of each local label's ray, `r_0` at slot 0.
    pub dtp_raw: Dtp,
    /// `dtp_raw.canonical()` (its mirror when `dtp_mirrored`).
    pub dtp: Dtp,
    pub dtp_mirrored: bool,
    /// Each central edge `C v_i` by local label: `Interior(k)` when `v_i` is
    /// inside the disk, `Boundary(j)` when it is on the disk's boundary (checked).
    pub central: Vec<EdgeKind>,
    /// The Jacobi label of each central edge by local label: `k`, or
    /// [`crate::jacobi::boundary_label`]`(j)`.
    pub central_labels: Vec<u8>,
    /// Local labels of the Jacobi central edges (interior `k ≠ 1`, boundary
    /// `j ≠ 1`) in clockwise order: `J_0, J_1, …`.
    pub jacobi_rays: Vec<u32>,
}

impl BoundaryVertexLocal {
    /// The labels of the Jacobi central edges in clockwise order (the signature's
    /// Jacobi labels).
    pub fn jacobi_labels(&self) -> Vec<u8> {
        self.jacobi_rays.iter().map(|&l| self.central_labels[l as usize]).collect()
    }
}

/// The local data of the boundary vertex whose link is `link` (a disk); `Ok(None)`
/// when every central edge is regular (`k = 1` or `j = 1`), an input error for an
/// interior vertex. `kind_of(e)` is the type of edge `e`, e.g. `edge_type(mesh,
/// e).kind()` or from a [`super::jacobi::JacobiSet`]. O(n log n) exact
/// orientations for degree `n`, plus `n` calls of `kind_of`.
pub fn boundary_vertex_local(
    mesh: &BivariateMesh,
    link: &VertexLink,
    kind_of: &dyn Fn(u32) -> EdgeKind,
) -> Result<Option<BoundaryVertexLocal>> {
    Ok(boundary_local_and_order(mesh, link, kind_of)?.map(|(l, _, _)| l))
}

fn boundary_local_and_order(
    mesh: &BivariateMesh,
    link: &VertexLink,
    kind_of: &dyn Fn(u32) -> EdgeKind,
) -> Result<Option<(BoundaryVertexLocal, Vec<u32>, Vec<usize>)>> {
    let cx = mesh.complex();
    let v = link.center;
    if link.closed {
        return Err(Error::Input(format!("vertex {v} is interior: its link is a sphere")));
    }
    let n = link.vertices.len();
    let disk = Disk::from_oriented_triangles(n, &link.triangles)
        .map_err(|e| Error::Input(format!("vertex {v}: the link is not a disk: {e}")))?;
    // The disk keeps the link's triangles in order, so exit triangles (indices into
    // link.triangles) index the disk's triangles too.
    if disk.triangles() != link.triangles.as_slice() {
        return Err(Error::Internal(format!("vertex {v}: the disk reorders the link triangles")));
    }
    let central: Vec<EdgeKind> = link
        .vertices
        .iter()
        .map(|&w| kind_of(cx.edge_id(v, w).expect("link vertices are neighbours") as u32))
        .collect();
    for (l, kind) in central.iter().enumerate() {
        // C v is in ∂M iff v is on the disk's boundary: the cone over the boundary
        // cycle is the part of ∂M at C.
        if matches!(kind, EdgeKind::Boundary(_)) != disk.is_boundary(l as u32) {
            return Err(Error::Internal(format!(
                "vertex {v}: central edge to {} is {kind:?} but its link vertex is {} the disk's boundary",
                link.vertices[l],
                if disk.is_boundary(l as u32) { "on" } else { "off" }
            )));
        }
    }
    let central_labels: Vec<u8> = central
        .iter()
        .map(|kind| {
            kind.label().ok_or_else(|| {
                Error::Input(format!("vertex {v}: central edge {kind:?} does not fit a Jacobi label"))
            })
        })
        .collect::<Result<_>>()?;
    let (slots, order, jacobi_idx) =
        ray_order(mesh, v, &link.vertices, &|l| !central[l].is_regular());
    let dtp_raw = Dtp::from_positions(slots)?;
    let dtp = dtp_raw.canonical();
    let dtp_mirrored = !dtp_raw.is_canonical();
    if jacobi_idx.is_empty() {
        return Ok(None);
    }
    let jacobi_rays: Vec<u32> = jacobi_idx.iter().map(|&j| order[j]).collect();
    let local = BoundaryVertexLocal { disk, dtp_raw, dtp, dtp_mirrored, central, central_labels, jacobi_rays };
    Ok(Some((local, order, jacobi_idx)))
}

/// Everything the oracle knows about a singular boundary vertex (proofs/boundary.md,
/// "Boundary vertices"; THEORY §9.1).
#[derive(Clone, Debug)]
pub struct BoundaryVertexNeighbourhood {
    /// The link (`closed == false`), the exit triangles — link triangles whose image
    /// contains `F(C)`, indices into `outer.link.triangles`, which are
    /// `local.disk.triangles()` in the same order — their signs, and the outer
    /// partial pairing over `F(C)` (an arc into `∂M` is [`super::outer::Partner::Boundary`]).
    pub outer: VertexOuter,
    /// Disk, DTP, central edge types and labels, Jacobi rays in walk order.
    pub local: BoundaryVertexLocal,
    /// Components meeting the closed star in each elementary sector, clockwise from
    /// the sector just after `r_0`.
    pub sector_counts: Vec<usize>,
    /// The signature graph from walk fibers, walk order as for interior vertices.
    pub signature: RawSignature,
    /// The same graph with each node marked circle or arc.
    pub marked: MarkedSignature,
}

impl BoundaryVertexNeighbourhood {
    /// The outer structure as a partial pairing of the exit triangles (Lemma B1: a
    /// point sent to `∂M` is its own partner).
    pub fn partial_pairing(&self) -> Vec<u8> {
        super::outer::partial_partner_array(&self.outer.partner)
    }
}

/// Computes the neighbourhood of boundary vertex `v`: `Ok(None)` when every central
/// edge is regular, an input error for an interior vertex (then
/// [`vertex_neighbourhood`]). The walk is that of an interior vertex over all rays
/// of the link disk, with the Jacobi rays those of central edges of type ≠ 1
/// (interior `k`, boundary `j`).
///
/// Complexity: `3n + 1` fibers, O(T) each, for degree `n`.
pub fn boundary_vertex_neighbourhood(
    mesh: &BivariateMesh,
    v: u32,
) -> Result<Option<BoundaryVertexNeighbourhood>> {
    if !mesh.complex().is_boundary_vertex(v) {
        return Err(Error::Input(format!("vertex {v} is interior (see vertex_neighbourhood)")));
    }
    let outer = vertex_outer(mesh, v)?;
    let Some((local, order, jacobi_idx)) =
        boundary_local_and_order(mesh, &outer.link, &|e| edge_type(mesh, e).kind())?
    else {
        return Ok(None);
    };
    let walk = walk_vertex(mesh, &outer.link, &order, &jacobi_idx, &local.central_labels)?;
    Ok(Some(BoundaryVertexNeighbourhood {
        outer,
        local,
        sector_counts: walk.sector_counts,
        signature: walk.signature,
        marked: walk.marked,
    }))
}

/// Everything the oracle knows about a Jacobi edge, interior or in `∂M`.
#[derive(Clone, Debug)]
pub struct EdgeNeighbourhood {
    /// Link cycle (interior) or path `v_0 … v_d` (in `∂M`; the direction used is
    /// `outer.ty.link.vertices`, which in an oriented mesh makes every
    /// `a b v_i v_{i+1}` positively oriented), sides (`Positive` = above = left of
    /// `F(a) → F(b)`, `a < b`), exit tetrahedra in cycle resp. path order, exit faces
    /// and the outer (partial) pairing over the midpoint.
    pub outer: EdgeOuter,
    /// Walk order: `R0` above, `J0` toward `b`, `R1` below, `J1` toward `a`. Both
    /// Jacobi regions carry the label `k`, or `boundary_label(j)` in `∂M`.
    pub signature: RawSignature,
    /// The same graph with each node marked circle or arc (meshes with boundary).
    pub marked: MarkedSignature,
    /// For an edge in `∂M`, its boundary type and the side of `v_0`.
    pub boundary: Option<BoundaryEdgeLocal>,
}

/// The local data of an edge in `∂M` (proofs/boundary.md, "Boundary edges"; THEORY
/// §9.1), besides its link path, sides and exits in `EdgeOuter::ty`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryEdgeLocal {
    /// Sign changes along the link path, `= outer.ty.exits.len()`: the `j` exit
    /// points `a b v_i v_{i+1}` (`v_i`, `v_{i+1}` on different sides) in path order.
    pub j: u32,
    /// Side of the path's first vertex `v_0` (`Positive` = above = left of
    /// `F(a) → F(b)`). The sides then alternate at each exit, so `v_d` is on the
    /// same side iff `j` is even.
    pub v0_side: Sign,
}

/// Computes the neighbourhood of edge `e` at the midpoint of its image: an interior
/// edge of type `k`, or an edge in `∂M` with `j` sign changes along its link path
/// (then the Jacobi label is `boundary_label(j)` and `boundary` is set).
pub fn edge_neighbourhood(mesh: &BivariateMesh, e: u32) -> Result<EdgeNeighbourhood> {
    let cx = mesh.complex();
    let outer = edge_outer(mesh, e)?;
    let label = outer.ty.label()?;
    let boundary = match (outer.ty.boundary_j, outer.ty.v0_side()) {
        (Some(j), Some(v0_side)) => Some(BoundaryEdgeLocal { j, v0_side }),
        (Some(_), None) => {
            return Err(Error::Input(format!("edge {e} lies in ∂M but its link path is empty")))
        }
        _ => None,
    };
    let [a, b] = outer.ty.link.edge;
    let ex = mesh.exact();
    let p = Probe::on_edge(ex, a, b, &ratio(1, 2))?;
    let d = SymVec::from_to(ex, a, b);
    let star = closed_star(mesh, cx.edge_tets(e as usize).iter().copied());
    let above = LocalFiber::new(mesh, &p.offset(d.perp_ccw()), &star);
    let to_b = LocalFiber::new(mesh, &p.offset(d.clone()), &star);
    let below = LocalFiber::new(mesh, &p.offset(d.perp_cw()), &star);
    let to_a = LocalFiber::new(mesh, &p.offset(d.neg()), &star);
    let what = format!("edge {a}-{b}");
    let regular = vec![
        RegularRegion {
            left: link(&above, &to_a, &what)?,
            right: link(&above, &to_b, &what)?,
        },
        RegularRegion {
            left: link(&below, &to_b, &what)?,
            right: link(&below, &to_a, &what)?,
        },
    ];
    let jacobi = vec![
        JacobiRegion {
            label,
            nodes: to_b.n() as u32,
            singular: to_b.singular_node(e, &what)?,
        },
        JacobiRegion {
            label,
            nodes: to_a.n() as u32,
            singular: to_a.singular_node(e, &what)?,
        },
    ];
    let signature = RawSignature { regular, jacobi };
    let marked = MarkedSignature {
        graph: signature.clone(),
        regular_arcs: vec![above.arcs(mesh), below.arcs(mesh)],
        jacobi_arcs: vec![to_b.arcs(mesh), to_a.arcs(mesh)],
    };
    Ok(EdgeNeighbourhood { outer, signature, marked, boundary })
}

/// Everything the oracle knows about a crossing of two Jacobi edge images, interior
/// or in `∂M`.
#[derive(Clone, Debug)]
pub struct CrossingNeighbourhood {
    /// Both edges' data and the (partial) pairing over all exit points: those of
    /// `e1` (`2k` in cycle order, or `j` in path order for an edge in `∂M`), then
    /// those of `e2`; `outer.center_components` counts the fiber components over the
    /// crossing point that meet the two closed stars.
    pub outer: CrossingOuter,
    /// Quadrant of each regular region `R_i`: (side of `e1`, side of `e2`),
    /// `Positive` = above = left of the sorted edge's direction.
    pub quadrants: Vec<(Sign, Sign)>,
    /// Walk order: `J0` is the half-edge of `e1` toward its larger vertex, then the
    /// walk turns clockwise; `J0, J2` lie on `e1`, `J1, J3` on `e2`.
    pub signature: RawSignature,
    /// The same graph with each node marked circle or arc (meshes with boundary).
    pub marked: MarkedSignature,
}

/// Computes the neighbourhood of a crossing of two edge images (interior Jacobi
/// edges, or boundary Jacobi edges, proofs/boundary.md, THEORY §9.1).
pub fn crossing_neighbourhood(mesh: &BivariateMesh, c: &Crossing) -> Result<CrossingNeighbourhood> {
    let cx = mesh.complex();
    let base = crossing_probe(mesh, c)?;
    let outer = crossing_outer_over(mesh, c, &base)?;
    let [t1, t2] = &outer.edges;
    // An edge in ∂M carries boundary_label(j) (proofs/boundary.md, "Boundary edges").
    let (k1, k2) = (t1.label()?, t2.label()?);
    let [a, b] = t1.link.edge;
    let [p, q] = t2.link.edge;
    let ex = mesh.exact();
    let d1 = SymVec::from_to(ex, a, b);
    let d2 = SymVec::from_to(ex, p, q);
    let s = d1.cross_sign(&d2);
    let (m1, m2) = (d1.neg(), d2.neg());
    let dirs: Vec<SymVec> = if s == Sign::Positive {
        vec![
            d1.clone(),
            d1.add(&m2),
            m2.clone(),
            m1.add(&m2),
            m1.clone(),
            m1.add(&d2),
            d2.clone(),
            d1.add(&d2),
        ]
    } else {
        vec![
            d1.clone(),
            d1.add(&d2),
            d2.clone(),
            m1.add(&d2),
            m1.clone(),
            m1.add(&m2),
            m2.clone(),
            d1.add(&m2),
        ]
    };
    let star = closed_star(
        mesh,
        cx.edge_tets(c.e1 as usize)
            .iter()
            .chain(cx.edge_tets(c.e2 as usize))
            .copied(),
    );
    let fibs: Vec<LocalFiber> = dirs
        .iter()
        .map(|u| LocalFiber::new(mesh, &base.offset(u.clone()), &star))
        .collect();
    let what = format!("crossing of {a}-{b} and {p}-{q}");
    let mut regular = Vec::new();
    let mut jacobi = Vec::new();
    let mut quadrants = Vec::new();
    let (mut regular_arcs, mut jacobi_arcs) = (Vec::new(), Vec::new());
    for i in 0..4 {
        let (r, jprev, jnext) = ((2 * i + 7) % 8, (2 * i + 6) % 8, 2 * i);
        regular.push(RegularRegion {
            left: link(&fibs[r], &fibs[jprev], &what)?,
            right: link(&fibs[r], &fibs[jnext], &what)?,
        });
        quadrants.push((d1.cross_sign(&dirs[r]), d2.cross_sign(&dirs[r])));
        regular_arcs.push(fibs[r].arcs(mesh));
        jacobi_arcs.push(fibs[jnext].arcs(mesh));
        let (label, crossed) = if i % 2 == 0 { (k1, t1.edge) } else { (k2, t2.edge) };
        jacobi.push(JacobiRegion {
            label,
            nodes: fibs[jnext].n() as u32,
            singular: fibs[jnext].singular_node(crossed, &what)?,
        });
    }
    let signature = RawSignature { regular, jacobi };
    let marked = MarkedSignature { graph: signature.clone(), regular_arcs, jacobi_arcs };
    Ok(CrossingNeighbourhood { outer, quadrants, signature, marked })
}

/// Every singular simplex of a mesh with its oracle data, for `reebcat verify`.
#[derive(Clone, Debug)]
pub struct Survey {
    /// Interior vertices with a Jacobi central edge, increasing (with marks: those
    /// whose fiber reaches `∂M` have arcs).
    pub vertices: Vec<VertexNeighbourhood>,
    /// Interior Jacobi edges, increasing.
    pub edges: Vec<EdgeNeighbourhood>,
    /// Crossings of Jacobi edge images (both edges interior and indefinite), sorted.
    pub crossings: Vec<CrossingNeighbourhood>,
    /// Crossings in which one edge is definite (type 0) and neither lies in `∂M`:
    /// their singular fibers are separate (the definite one is a point), so they
    /// are only counted.
    pub definite_crossings: usize,
    /// Boundary vertices with a central edge of type ≠ 1, increasing
    /// (proofs/boundary.md, "Boundary vertices").
    pub boundary_vertices: Vec<BoundaryVertexNeighbourhood>,
    /// Boundary Jacobi edges (in `∂M`, `j ≠ 1`), increasing.
    pub boundary_edges: Vec<EdgeNeighbourhood>,
    /// Crossings of Jacobi edge images of which at least one edge is a boundary
    /// Jacobi edge and neither is definite (`k = 0`) or a fold with `j = 0`, sorted.
    pub boundary_crossings: Vec<CrossingNeighbourhood>,
    /// Crossings with an edge in `∂M` and a definite or `j = 0` edge: separated like
    /// [`Self::definite_crossings`] (that edge's singular fiber is a point), only
    /// counted. [`crossing_neighbourhood`] computes them too when asked.
    pub separated_boundary_crossings: usize,
    /// Number of vertices and edges in `∂M`. Every singular one has its
    /// neighbourhood in `boundary_vertices` / `boundary_edges` (an oracle failure on
    /// one is an error of [`survey`], not a skip); the count is kept for `verify`,
    /// whose engine has no prediction for them yet and counts them as skipped.
    pub skipped_boundary: usize,
}

/// Computes the neighbourhood of every singular simplex: (a) the raw local data and
/// the outer pairing read off the mesh, (b) the signature from walk fibers — interior
/// and boundary vertices, interior and boundary Jacobi edges, and their crossings.
///
/// Complexity: O(T) per probe; `3n` probes per singular vertex of degree `n`, 4 per
/// Jacobi edge, 8 per crossing (plus one fiber each for the outer pairing).
pub fn survey(mesh: &BivariateMesh) -> Result<Survey> {
    let cx = mesh.complex();
    let js = super::jacobi::JacobiSet::new(mesh);
    let mut skipped_boundary = js.n_boundary();
    let mut vertices = Vec::new();
    let mut boundary_vertices = Vec::new();
    for v in 0..cx.n_vertices() as u32 {
        if cx.is_boundary_vertex(v) {
            skipped_boundary += 1;
            if let Some(nb) = boundary_vertex_neighbourhood(mesh, v)? {
                boundary_vertices.push(nb);
            }
            continue;
        }
        if let Some(nb) = vertex_neighbourhood(mesh, v)? {
            vertices.push(nb);
        }
    }
    let jac = js.jacobi_edges();
    let edges = jac
        .iter()
        .map(|&e| edge_neighbourhood(mesh, e))
        .collect::<Result<Vec<_>>>()?;
    let bjac = js.boundary_jacobi_edges();
    let boundary_edges = bjac
        .iter()
        .map(|&e| edge_neighbourhood(mesh, e))
        .collect::<Result<Vec<_>>>()?;
    // A definite edge's singular fiber near the crossing is an isolated point
    // (thesis §7.2), so a crossing with a definite edge joins no sheets: no entry,
    // nothing to compare. Most Jacobi edges of random maps are definite, so this
    // saves most of the crossings' fibers. A fold of F|∂M with j = 0 is the same:
    // all its link vertices lie on one side, so over a point of its image the fiber
    // in its star is the one point on the edge (proofs/boundary.md, "Boundary
    // edges"), and the edge's image lies on the boundary of the star's image.
    let point_like = |e: u32| {
        let t = &js.edges[e as usize];
        t.k == Some(0) || t.boundary_j == Some(0)
    };
    let on_boundary = |e: u32| js.edges[e as usize].on_boundary();
    let all = super::crossing::jacobi_crossings(mesh, &js);
    let (with_boundary, interior): (Vec<&Crossing>, Vec<&Crossing>) =
        all.iter().partition(|c| on_boundary(c.e1) || on_boundary(c.e2));
    let separated = |c: &&&Crossing| point_like(c.e1) || point_like(c.e2);
    let definite_crossings = interior.iter().filter(separated).count();
    let crossings = interior
        .iter()
        .filter(|c| !separated(c))
        .map(|c| crossing_neighbourhood(mesh, c))
        .collect::<Result<Vec<_>>>()?;
    let separated_boundary_crossings = with_boundary.iter().filter(separated).count();
    let boundary_crossings = with_boundary
        .iter()
        .filter(|c| !separated(c))
        .map(|c| crossing_neighbourhood(mesh, c))
        .collect::<Result<Vec<_>>>()?;
    Ok(Survey {
        vertices,
        edges,
        crossings,
        definite_crossings,
        boundary_vertices,
        boundary_edges,
        boundary_crossings,
        separated_boundary_crossings,
        skipped_boundary,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::BivariateMap;
    use crate::mesh::Complex;

    #[test]
    fn ray_slots_match_angles_on_a_generic_star() {
        // The 4-simplex boundary: vertex 4's link is {0,1,2,3}.
        let tets = crate::generate::boundary_4simplex().tets;
        let cx = Complex::new(5, tets).unwrap();
        let map = BivariateMap::new(vec![
            [1.0, 0.1],
            [0.2, 1.0],
            [-1.0, 0.3],
            [0.1, -1.0],
            [0.0, 0.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let pos = ray_slots(&mesh, 4, &[0, 1, 2, 3]);
        // Reference: clockwise angle from r_0 in floating point (well separated here).
        let ang = |i: usize| {
            let p = map.value(i as u32);
            let a0 = 0.1f64.atan2(1.0);
            let a = p[1].atan2(p[0]);
            (a0 - a).rem_euclid(std::f64::consts::TAU)
        };
        let mut all: Vec<(f64, usize, bool)> = (0..4)
            .flat_map(|i| {
                [
                    (ang(i), i, false),
                    (
                        (ang(i) + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU),
                        i,
                        true,
                    ),
                ]
            })
            .collect();
        all.sort_by(|x, y| x.0.partial_cmp(&y.0).unwrap());
        for (slot, &(_, i, barred)) in all.iter().enumerate() {
            if !barred {
                assert_eq!(pos[i] as usize, slot, "vertex {i}");
            }
        }
    }

    fn simplex() -> Complex {
        let tets = crate::generate::boundary_4simplex().tets;
        Complex::new(5, tets).unwrap()
    }

    #[test]
    fn a_fold_through_a_vertex_by_hand() {
        // Vertex 4 at the origin, its link images in the upper half-plane at about 30°,
        // 60°, 120° and 150°. By hand: the extreme rays' edges have all other link
        // vertices on one side (definite), the middle ones are regular. Clockwise, the
        // regular region from 30° round the bottom to 150° is empty, the one from 150°
        // over the top to 30° holds one circle, and each definite ray holds one point.
        let cx = simplex();
        let map = BivariateMap::new(vec![
            [87.0, 50.0],
            [50.0, 87.0],
            [-50.0, 87.0],
            [-87.0, 50.0],
            [0.0, 0.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let nb = vertex_neighbourhood(&mesh, 4).unwrap().unwrap();
        assert_eq!(nb.local.central_types, vec![0, 1, 1, 0]);
        assert_eq!(nb.local.jacobi_type, vec![0, 0]);
        assert!(nb.outer.exit_triangles.is_empty());
        let sig = &nb.signature;
        assert_eq!(
            sig.jacobi,
            vec![
                JacobiRegion { label: 0, nodes: 1, singular: 0 },
                JacobiRegion { label: 0, nodes: 1, singular: 0 }
            ]
        );
        let mut counts = regular_counts(sig);
        counts.sort_unstable();
        assert_eq!(counts, vec![0, 1]);
        let full = sig.regular.iter().find(|r| r.left.len() == 1).unwrap();
        assert_eq!((full.left.clone(), full.right.clone()), (vec![0], vec![0]));
        // The walk is clockwise and J_0 is the first Jacobi ray clockwise from r_0
        // (30°): J_0 = v0, J_1 = v3; R_1 (from v0 clockwise to v3) is the empty one.
        assert_eq!(nb.local.jacobi_rays, vec![0, 3]);
        assert_eq!(regular_counts(sig), vec![1, 0]);
    }

    #[test]
    fn a_regular_vertex_inside_its_link_by_hand() {
        // Link images around the origin at 10°, 100°, 200°, 280°: every central edge is
        // regular; the origin lies in exactly two of the four link triangles, one of
        // each orientation, and outside the star the fiber crosses tetrahedron 0123
        // from one to the other.
        let cx = simplex();
        let map = BivariateMap::new(vec![
            [98.0, 17.0],
            [-17.0, 98.0],
            [-94.0, -34.0],
            [17.0, -98.0],
            [0.0, 0.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        assert!(vertex_neighbourhood(&mesh, 4).unwrap().is_none());
        let vo = vertex_outer(&mesh, 4).unwrap();
        assert_eq!(vo.exit_triangles.len(), 2);
        assert_ne!(vo.exit_signs[0], vo.exit_signs[1]);
        assert_eq!(
            vo.partner,
            vec![
                super::super::outer::Partner::Exit(1),
                super::super::outer::Partner::Exit(0)
            ]
        );
        let pairs = vo.triangle_pairs();
        assert_eq!(pairs.len(), 1);
        // Both exit triangles are faces of tetrahedron 0123: local labels are 0..3 here.
        let (t, u) = (pairs[0].0, pairs[0].1.unwrap());
        assert!(t.iter().chain(&u).all(|&l| l < 4) && t != u);
    }
}
