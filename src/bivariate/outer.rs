//! Outer pairings read off the mesh (THEORY §2, §3, §7; thesis §8.1.1).
//!
//! Near a singular simplex the fiber leaves its star at *exit points*; outside the
//! open star the fiber over the singular value is regular (genericity), so each
//! exit point is joined by a fiber arc to another exit point, or runs into the
//! mesh boundary. That matching is the outer pairing `O`. Here we read it by
//! computing the exact fiber over the singular value through the whole mesh
//! ([`super::fiber`]) and joining active faces only through tetrahedra outside the
//! open star: the reference. [`super::outer_walk`] reads the same pairing by
//! walking the arcs from the exit points (output-sensitive); both share the code
//! below through [`FiberView`], and differ only in how the fiber is accessed.
//!
//! * vertex `C`: the fiber over `c = F(C)`; exit points are the *exit triangles*,
//!   link triangles whose image contains `c` (THEORY §4.4);
//! * edge `ab`: the fiber over a point in the interior of the edge image (the
//!   midpoint by default); exit points are the exit tetrahedra `a b v_i v_{i+1}`,
//!   read geometrically (an active face not containing `ab`) and checked against
//!   the sign changes of [`super::jacobi`];
//! * crossing of `e1`, `e2`: the fiber over the crossing point; exit points of both
//!   edges, `2k + 2m` of them. When the edges are opposite in a tetrahedron, the
//!   fiber segment inside it joins the two stars directly: a *forced* pair.
//!
//! Complexity: one fiber, O(T), plus near-linear union-find.

use super::crossing::{shared_tet, Crossing};
use super::exact::{ratio, Probe, Rational};
use super::fiber::{fiber, BivariateMesh, Face, Fiber, UnionFind};
use super::jacobi::{edge_type, EdgeType};
use crate::error::{Error, Result};
use crate::mesh::{VertexLink, NONE};
use crate::predicates::Sign;

/// Where the outer arc from an exit point ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Partner {
    /// At the exit point with this index.
    Exit(usize),
    /// On the mesh boundary (meshes with boundary only, THEORY §9).
    Boundary,
}

/// The outer pairing as the engine takes it: `partner[i]` is the exit point
/// joined to exit point `i`; `None` when some arc runs into the boundary.
pub fn partner_array(partner: &[Partner]) -> Option<Vec<u8>> {
    partner
        .iter()
        .map(|x| match x {
            Partner::Exit(j) => Some(*j as u8),
            Partner::Boundary => None,
        })
        .collect()
}

/// The outer structure as a partial pairing (proofs/boundary.md, Lemma B1): an
/// exit point whose arc runs into the boundary is its own partner.
pub fn partial_partner_array(partner: &[Partner]) -> Vec<u8> {
    partner
        .iter()
        .enumerate()
        .map(|(i, x)| match x {
            Partner::Exit(j) => *j as u8,
            Partner::Boundary => i as u8,
        })
        .collect()
}

/// The outer pairing as pairs `(i, partner)` with `i < j` for `Exit(j)`, sorted.
pub fn pairs(partner: &[Partner]) -> Vec<(usize, Partner)> {
    let mut out = Vec::new();
    for (i, p) in partner.iter().enumerate() {
        match *p {
            Partner::Exit(j) if i < j => out.push((i, *p)),
            Partner::Boundary => out.push((i, *p)),
            _ => {}
        }
    }
    out
}

/// How an outer pairing reads the fiber over its centre.
pub(super) trait FiberView {
    /// The active faces of tetrahedron `t` as the fiber lists them (empty if inactive).
    fn tet_faces(&mut self, t: u32) -> Vec<Face>;
    /// Whether face `f` is active.
    fn is_active(&mut self, f: Face) -> bool;
    /// The partner of each exit point, joining them through the fiber in the
    /// tetrahedra outside the open star (`forced` pairs are joined directly).
    fn partners(
        &mut self,
        in_star: &dyn Fn(u32) -> bool,
        exit_faces: &[Face],
        forced: &[(usize, usize)],
        what: &str,
    ) -> Result<Vec<Partner>>;
    /// Components of the whole fiber that meet the tetrahedra `star` (`in_star`).
    fn star_components(&mut self, in_star: &dyn Fn(u32) -> bool, star: &[u32]) -> usize;
}

/// Turns the exit points found in each arc of the outer fiber into partners.
///
/// `arcs` lists, per arc that holds an exit point, the exit points in it (increasing)
/// and whether it reaches the mesh boundary. Fails unless every arc holds two
/// exit points, or one and the boundary (a bug, or a non-generic input).
pub(super) fn match_arcs(
    n: usize,
    forced: &[(usize, usize)],
    arcs: impl IntoIterator<Item = (Vec<usize>, bool)>,
    what: &str,
) -> Result<Vec<Partner>> {
    let mut partner: Vec<Option<Partner>> = vec![None; n];
    for &(i, j) in forced {
        partner[i] = Some(Partner::Exit(j));
        partner[j] = Some(Partner::Exit(i));
    }
    for (ex, b) in arcs {
        match (ex.as_slice(), b) {
            ([i, j], false) => {
                partner[*i] = Some(Partner::Exit(*j));
                partner[*j] = Some(Partner::Exit(*i));
            }
            ([i], true) => partner[*i] = Some(Partner::Boundary),
            _ => {
                return Err(Error::Internal(format!(
                    "{what}: an outer fiber arc meets exit points {ex:?} (boundary: {b}); expected two, or one and the boundary"
                )))
            }
        }
    }
    partner
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            p.ok_or_else(|| Error::Internal(format!("{what}: exit point {i} has no partner")))
        })
        .collect()
}

/// The whole fiber over the centre, computed once: the reference view. O(T).
struct WholeFiber<'m> {
    mesh: &'m BivariateMesh<'m>,
    fib: Fiber,
}

impl<'m> WholeFiber<'m> {
    fn over(mesh: &'m BivariateMesh<'m>, probe: &Probe) -> WholeFiber<'m> {
        WholeFiber {
            mesh,
            fib: fiber(mesh, probe),
        }
    }
}

impl FiberView for WholeFiber<'_> {
    fn tet_faces(&mut self, t: u32) -> Vec<Face> {
        let fib = &self.fib;
        match fib.tets.binary_search_by_key(&t, |at| at.tet) {
            Ok(i) => fib.tets[i].faces.iter().map(|&f| fib.faces[f]).collect(),
            Err(_) => Vec::new(),
        }
    }
    fn is_active(&mut self, f: Face) -> bool {
        self.fib.is_active(f)
    }
    fn partners(
        &mut self,
        in_star: &dyn Fn(u32) -> bool,
        exit_faces: &[Face],
        forced: &[(usize, usize)],
        what: &str,
    ) -> Result<Vec<Partner>> {
        trace(self.mesh, &self.fib, in_star, exit_faces, forced, what)
    }
    fn star_components(&mut self, in_star: &dyn Fn(u32) -> bool, _star: &[u32]) -> usize {
        let fib = &self.fib;
        let mut comps = std::collections::BTreeSet::new();
        for at in fib.tets.iter().filter(|at| in_star(at.tet)) {
            for &f in &at.faces {
                comps.insert(fib.component[f]);
            }
        }
        comps.len()
    }
}

/// Joins exit points through the fiber outside the open star by union-find over
/// the whole fiber's active tetrahedra. O(size of the fiber).
fn trace(
    mesh: &BivariateMesh,
    fib: &Fiber,
    in_star: &dyn Fn(u32) -> bool,
    exit_faces: &[Face],
    forced: &[(usize, usize)],
    what: &str,
) -> Result<Vec<Partner>> {
    let cx = mesh.complex();
    let mut uf = UnionFind::new(fib.faces.len());
    for at in fib.tets.iter().filter(|at| !in_star(at.tet)) {
        for w in at.faces.windows(2) {
            uf.union(w[0] as u32, w[1] as u32);
        }
    }
    let is_forced = |i: usize| forced.iter().any(|&(a, b)| a == i || b == i);
    let mut by_root: std::collections::BTreeMap<u32, Vec<usize>> =
        std::collections::BTreeMap::new();
    for (i, f) in exit_faces.iter().enumerate() {
        if is_forced(i) {
            continue;
        }
        let idx = fib.face_index(*f).ok_or_else(|| {
            Error::Internal(format!("{what}: exit face {f:?} is not in the fiber"))
        })?;
        by_root.entry(uf.find(idx as u32)).or_default().push(i);
    }
    let mut boundary_roots = std::collections::BTreeSet::new();
    for (i, f) in fib.faces.iter().enumerate() {
        if let Face::Triangle(t) = f {
            if cx.triangle_tets()[*t as usize][1] == NONE {
                boundary_roots.insert(uf.find(i as u32));
            }
        }
    }
    let arcs: Vec<(Vec<usize>, bool)> = by_root
        .into_iter()
        .map(|(root, ex)| (ex, boundary_roots.contains(&root)))
        .collect();
    match_arcs(exit_faces.len(), forced, arcs, what)
}

/// The outer pairing at a vertex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexOuter {
    /// The centre vertex `C`.
    pub center: u32,
    /// Its link with local labels (triangle `i` spans tetrahedron `link.tets[i]`).
    pub link: VertexLink,
    /// Indices into `link.triangles` of the exit triangles, increasing.
    pub exit_triangles: Vec<usize>,
    /// Orientation of the image of each exit triangle as listed in `link.triangles`
    /// (coherently oriented; THEORY §4.5: positive = fiber leaves `C` outwards in an
    /// oriented mesh).
    pub exit_signs: Vec<Sign>,
    /// Partner of each exit point (index into `exit_triangles`).
    pub partner: Vec<Partner>,
}

impl VertexOuter {
    /// The exit triangles as link-local label triples (orientation as in the link).
    pub fn exit_labels(&self) -> Vec<[u32; 3]> {
        self.exit_triangles
            .iter()
            .map(|&i| self.link.triangles[i])
            .collect()
    }
    /// The outer pairing as pairs of exit triangles in link-local labels (`None`:
    /// the arc ends on the mesh boundary).
    pub fn triangle_pairs(&self) -> Vec<([u32; 3], Option<[u32; 3]>)> {
        let labels = self.exit_labels();
        pairs(&self.partner)
            .into_iter()
            .map(|(i, p)| match p {
                Partner::Exit(j) => (labels[i], Some(labels[j])),
                Partner::Boundary => (labels[i], None),
            })
            .collect()
    }
}

/// The mesh triangle opposite `v` in tetrahedron `t`.
fn opposite_triangle(mesh: &BivariateMesh, t: u32, v: u32) -> u32 {
    let cx = mesh.complex();
    let tet = cx.tets()[t as usize];
    let i = tet
        .iter()
        .position(|&x| x == v)
        .expect("the vertex is in its star");
    cx.tet_triangles()[t as usize][i]
}

/// Reads the outer pairing at vertex `v` from the fiber over `F(v)`.
pub fn vertex_outer(mesh: &BivariateMesh, v: u32) -> Result<VertexOuter> {
    let probe = Probe::vertex(mesh.exact(), v);
    vertex_outer_in(mesh, v, &mut WholeFiber::over(mesh, &probe))
}

/// [`vertex_outer`] reading the fiber over `F(v)` through `view`.
pub(super) fn vertex_outer_in(
    mesh: &BivariateMesh,
    v: u32,
    view: &mut dyn FiberView,
) -> Result<VertexOuter> {
    let cx = mesh.complex();
    let link = cx.vertex_link(v);
    let mut exit_triangles = Vec::new();
    let mut faces = Vec::new();
    let mut exit_signs = Vec::new();
    for (i, &t) in link.tets.iter().enumerate() {
        let tri = opposite_triangle(mesh, t, v);
        if view.is_active(Face::Triangle(tri)) {
            exit_triangles.push(i);
            faces.push(Face::Triangle(tri));
            let [x, y, z] = link.triangles[i].map(|l| link.vertices[l as usize]);
            exit_signs.push(mesh.exact().orient(x, y, z));
        }
    }
    let partner = view.partners(
        &|t| cx.tets()[t as usize].contains(&v),
        &faces,
        &[],
        &format!("vertex {v}"),
    )?;
    Ok(VertexOuter {
        center: v,
        link,
        exit_triangles,
        exit_signs,
        partner,
    })
}

/// Exit points of edge `e` in a fiber over a point of its image: for each
/// tetrahedron of the star (in link order), the active faces not containing the edge.
fn edge_exit_faces(
    mesh: &BivariateMesh,
    view: &mut dyn FiberView,
    ty: &EdgeType,
) -> Vec<(usize, Vec<Face>)> {
    let [a, b] = ty.link.edge;
    let mut out = Vec::new();
    for (i, &t) in ty.link.tets.iter().enumerate() {
        let outer: Vec<Face> = view
            .tet_faces(t)
            .into_iter()
            .filter(|f| {
                let vs = mesh.face_vertices(*f);
                !(vs.contains(&a) && vs.contains(&b))
            })
            .collect();
        if !outer.is_empty() {
            out.push((i, outer));
        }
    }
    out
}

/// The outer pairing of an edge.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeOuter {
    /// Type, link, sides and exit tetrahedra of the edge.
    pub ty: EdgeType,
    /// The parameter `t` of the probe point `(1 − t) F(a) + t F(b)`.
    pub t: Rational,
    /// The face where each exit point leaves the star.
    pub exit_faces: Vec<Face>,
    /// Partner of each exit point (index into `ty.exits`).
    pub partner: Vec<Partner>,
}

/// Reads the outer pairing of edge `e` over the midpoint of its image.
pub fn edge_outer(mesh: &BivariateMesh, e: u32) -> Result<EdgeOuter> {
    edge_outer_at(mesh, e, &ratio(1, 2))
}

/// Reads the outer pairing of edge `e` over the point at parameter `t` of its image.
pub fn edge_outer_at(mesh: &BivariateMesh, e: u32, t: &Rational) -> Result<EdgeOuter> {
    let ty = edge_type(mesh, e);
    let [a, b] = ty.link.edge;
    let probe = Probe::on_edge(mesh.exact(), a, b, t)?;
    edge_outer_in(mesh, ty, t, &mut WholeFiber::over(mesh, &probe))
}

/// [`edge_outer_at`] for the edge of type `ty`, reading the fiber over the point at
/// parameter `t` through `view`.
pub(super) fn edge_outer_in(
    mesh: &BivariateMesh,
    ty: EdgeType,
    t: &Rational,
    view: &mut dyn FiberView,
) -> Result<EdgeOuter> {
    let cx = mesh.complex();
    let [a, b] = ty.link.edge;
    let what = format!("edge {a}-{b}");
    let found = edge_exit_faces(mesh, view, &ty);
    let geometric: Vec<usize> = found.iter().map(|(i, _)| *i).collect();
    if geometric != ty.exits {
        return Err(Error::Internal(format!(
            "{what}: exit tetrahedra from the fiber {geometric:?} differ from the link sign changes {:?}",
            ty.exits
        )));
    }
    let mut exit_faces = Vec::new();
    for (i, f) in found {
        if f.len() != 1 {
            return Err(Error::Internal(format!(
                "{what}: exit tetrahedron {i} leaves through {f:?}"
            )));
        }
        exit_faces.push(f[0]);
    }
    let in_star = |t: u32| {
        let tet = cx.tets()[t as usize];
        tet.contains(&a) && tet.contains(&b)
    };
    let partner = view.partners(&in_star, &exit_faces, &[], &what)?;
    Ok(EdgeOuter {
        ty,
        t: t.clone(),
        exit_faces,
        partner,
    })
}

/// The outer pairing at a crossing of two edge images.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CrossingOuter {
    pub crossing: Crossing,
    /// The two edges' data; exit points `0..2k` are `edges[0].exits`, then
    /// `2k..2k+2m` are `edges[1].exits`.
    pub edges: [EdgeType; 2],
    /// The face where each exit point leaves its star (for a forced pair: the other edge).
    pub exit_faces: Vec<Face>,
    /// Partner of each of the `2k + 2m` exit points.
    pub partner: Vec<Partner>,
    /// The pair joined inside a shared tetrahedron, if the edges are opposite in one.
    pub forced: Option<(usize, usize)>,
    /// Components of the fiber over the crossing point that meet the union of the
    /// two closed stars: 1 when the two singular fibers are one Reeb-space point.
    pub center_components: usize,
}

/// The exact crossing point of the images of `c.e1 = ab` and `c.e2 = pq` (edges
/// with sorted vertices), the probe [`crossing_outer`] reads the pairing over.
pub fn crossing_probe(mesh: &BivariateMesh, c: &Crossing) -> Result<Probe> {
    let cx = mesh.complex();
    let [a, b] = cx.edges()[c.e1 as usize];
    let [p, q] = cx.edges()[c.e2 as usize];
    Probe::crossing(mesh.exact(), a, b, p, q)
}

/// Reads the pairing over all exit points of both edges at their crossing.
pub fn crossing_outer(mesh: &BivariateMesh, c: &Crossing) -> Result<CrossingOuter> {
    crossing_outer_over(mesh, c, &crossing_probe(mesh, c)?)
}

/// [`crossing_outer`] over a given `probe`, which must be [`crossing_probe`]`(mesh, c)`
/// (checked): walk probes offset from the same probe then share its cache of
/// exact base orientations.
pub fn crossing_outer_over(
    mesh: &BivariateMesh,
    c: &Crossing,
    probe: &Probe,
) -> Result<CrossingOuter> {
    let types = [edge_type(mesh, c.e1), edge_type(mesh, c.e2)];
    let [a, b] = types[0].link.edge;
    let [p, q] = types[1].link.edge;
    if probe.base() != crossing_probe(mesh, c)?.base() || !probe.offsets().is_empty() {
        return Err(Error::Input(format!(
            "crossing of {a}-{b} and {p}-{q}: the probe {} is not the crossing point",
            probe.label()
        )));
    }
    crossing_outer_in(mesh, c, types, &mut WholeFiber::over(mesh, probe))
}

/// [`crossing_outer`] for edges of types `types` (of `c.e1`, `c.e2`), reading the
/// fiber over the crossing point through `view`.
pub(super) fn crossing_outer_in(
    mesh: &BivariateMesh,
    c: &Crossing,
    types: [EdgeType; 2],
    view: &mut dyn FiberView,
) -> Result<CrossingOuter> {
    let cx = mesh.complex();
    let [t1, t2] = &types;
    let [a, b] = t1.link.edge;
    let [p, q] = t2.link.edge;
    let what = format!("crossing of {a}-{b} and {p}-{q}");
    let shared = shared_tet(mesh, c.e1, c.e2);
    let mut exit_faces = Vec::new();
    let mut shared_idx = [None, None];
    for (which, ty) in [t1, t2].into_iter().enumerate() {
        let found = edge_exit_faces(mesh, view, ty);
        let geometric: Vec<usize> = found.iter().map(|(i, _)| *i).collect();
        if geometric != ty.exits {
            return Err(Error::Internal(format!(
                "{what}: exit tetrahedra of edge {} from the fiber {geometric:?} differ from the link sign changes {:?}",
                ty.edge, ty.exits
            )));
        }
        for (i, f) in found {
            if Some(ty.link.tets[i]) == shared {
                shared_idx[which] = Some(exit_faces.len());
                exit_faces.push(Face::Edge(if which == 0 { c.e2 } else { c.e1 }));
            } else if f.len() == 1 {
                exit_faces.push(f[0]);
            } else {
                return Err(Error::Internal(format!(
                    "{what}: exit tetrahedron {i} leaves through {f:?}"
                )));
            }
        }
    }
    let forced = match shared_idx {
        [Some(i), Some(j)] => Some((i, j)),
        [None, None] => None,
        _ => {
            return Err(Error::Internal(format!(
                "{what}: the shared tetrahedron is an exit of one edge only"
            )))
        }
    };
    let in_star = |t: u32| {
        let tet = cx.tets()[t as usize];
        (tet.contains(&a) && tet.contains(&b)) || (tet.contains(&p) && tet.contains(&q))
    };
    let forced_list: Vec<(usize, usize)> = forced.into_iter().collect();
    let partner = view.partners(&in_star, &exit_faces, &forced_list, &what)?;
    let mut star: Vec<u32> = cx
        .edge_tets(c.e1 as usize)
        .iter()
        .chain(cx.edge_tets(c.e2 as usize))
        .copied()
        .collect();
    star.sort_unstable();
    star.dedup();
    let center_components = view.star_components(&in_star, &star);
    Ok(CrossingOuter {
        crossing: c.clone(),
        edges: types,
        exit_faces,
        partner,
        forced,
        center_components,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::BivariateMap;
    use crate::mesh::Complex;

    #[test]
    fn pairs_lists_each_pair_once() {
        let p = vec![
            Partner::Exit(2),
            Partner::Boundary,
            Partner::Exit(0),
            Partner::Exit(4),
            Partner::Exit(3),
        ];
        assert_eq!(
            pairs(&p),
            vec![
                (0, Partner::Exit(2)),
                (1, Partner::Boundary),
                (3, Partner::Exit(4))
            ]
        );
    }

    #[test]
    fn single_tetrahedron_pairs_to_the_boundary() {
        let cx = Complex::new(4, vec![[0, 1, 2, 3]]).unwrap();
        // Vertex 3 maps inside triangle 0 1 2: its link triangle 012 is an exit triangle,
        // and the fiber over F(3) leaves through it straight onto the boundary.
        let map = BivariateMap::new(vec![[0.0, 0.0], [3.0, 0.0], [0.0, 3.0], [1.0, 1.0]]).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let vo = vertex_outer(&mesh, 3).unwrap();
        assert_eq!(vo.exit_triangles.len(), 1);
        assert_eq!(vo.partner, vec![Partner::Boundary]);
    }
}
