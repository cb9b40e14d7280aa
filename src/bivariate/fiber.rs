//! Fibers of a bivariate PL map over exact probe points, through the whole mesh.
//!
//! THEORY §1: a simplex is *active* for `q` when its (closed) image contains `q`;
//! the combinatorial fiber joins the active faces of each active tetrahedron, and
//! its connected components are the fiber components (union-find). This is the
//! geometric oracle of THEORY §7: it decides activity per simplex from exact
//! orientations against the probe ([`Probe::orient`]) and shares no code with the
//! combinatorial enumeration.
//!
//! * triangle `xyz` is active iff none of `orient(x,y,q)`, `orient(y,z,q)`,
//!   `orient(z,x,q)` is opposite to the (SoS, never zero) orientation of `xyz`;
//! * edge `xy` is active iff `orient(x,y,q) = 0` and a triangle of the tetrahedron
//!   containing it is active (`q` on the segment, not just on its line);
//! * vertex `v` is active iff the probe is exactly `F(v)`;
//! * a tetrahedron is active iff one of its faces is (its image is the union of its
//!   four triangles' images).
//!
//! Complexity: O(T) bounding-box tests for T tetrahedra, then O(1) exact
//! predicates per surviving tetrahedron (memoised per edge), and near-linear
//! union-find.

use rustc_hash::FxHashMap as HashMap;

use super::exact::{ExactMap, Probe};
use crate::error::Result;
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::predicates::{Point, Sign};

/// A face of the mesh that a fiber can pass through.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Face {
    /// A vertex id.
    Vertex(u32),
    /// An edge id of [`Complex::edges`].
    Edge(u32),
    /// A triangle id of [`Complex::triangles`].
    Triangle(u32),
}

/// A mesh with a bivariate map and the per-tetrahedron data the oracles need.
#[derive(Clone, Debug)]
pub struct BivariateMesh<'a> {
    cx: &'a Complex,
    exact: ExactMap,
    tet_edges: Vec<[u32; 6]>,
    tet_bbox: Vec<[f64; 4]>,
    /// `orient(F(x), F(y), F(z))` of every triangle `[x, y, z]` as stored,
    /// computed on first use (the fibers of many probes test the same triangles).
    tri_orient: std::sync::OnceLock<Vec<Sign>>,
}

const TET_EDGES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

impl<'a> BivariateMesh<'a> {
    /// Pairs a complex with a map on its vertices. O(T·deg) to index tetrahedron edges.
    pub fn new(cx: &'a Complex, map: &BivariateMap) -> Result<BivariateMesh<'a>> {
        if map.len() != cx.n_vertices() {
            return Err(crate::Error::Input(format!(
                "the map has {} values but the mesh has {} vertices",
                map.len(),
                cx.n_vertices()
            )));
        }
        let mut tet_edges = Vec::with_capacity(cx.n_tets());
        let mut tet_bbox = Vec::with_capacity(cx.n_tets());
        for t in cx.tets() {
            let mut es = [0u32; 6];
            for (k, &(i, j)) in TET_EDGES.iter().enumerate() {
                es[k] = cx.edge_id(t[i], t[j]).expect("tetrahedron edges exist") as u32;
            }
            tet_edges.push(es);
            let p = t.map(|v| map.value(v));
            let fx = |i: usize| p.iter().map(move |q| q[i]);
            tet_bbox.push([
                fx(0).fold(f64::INFINITY, f64::min),
                fx(0).fold(f64::NEG_INFINITY, f64::max),
                fx(1).fold(f64::INFINITY, f64::min),
                fx(1).fold(f64::NEG_INFINITY, f64::max),
            ]);
        }
        Ok(BivariateMesh {
            cx,
            exact: ExactMap::new(map),
            tet_edges,
            tet_bbox,
            tri_orient: std::sync::OnceLock::new(),
        })
    }
    /// The complex.
    pub fn complex(&self) -> &'a Complex {
        self.cx
    }
    /// The exact map.
    pub fn exact(&self) -> &ExactMap {
        &self.exact
    }
    /// The `f64` vertex images.
    pub fn values(&self) -> &[Point] {
        self.exact.values()
    }
    /// The six edge ids of tetrahedron `t`.
    pub fn tet_edges(&self, t: u32) -> &[u32; 6] {
        &self.tet_edges[t as usize]
    }
    /// The vertices of a face.
    pub fn face_vertices(&self, f: Face) -> Vec<u32> {
        match f {
            Face::Vertex(v) => vec![v],
            Face::Edge(e) => self.cx.edges()[e as usize].to_vec(),
            Face::Triangle(t) => self.cx.triangles()[t as usize].to_vec(),
        }
    }
    /// All faces (of every dimension below 3) of tetrahedron `t`.
    pub fn tet_faces(&self, t: u32) -> Vec<Face> {
        let mut f: Vec<Face> = self.cx.tets()[t as usize]
            .iter()
            .map(|&v| Face::Vertex(v))
            .collect();
        f.extend(self.tet_edges[t as usize].iter().map(|&e| Face::Edge(e)));
        f.extend(
            self.cx.tet_triangles()[t as usize]
                .iter()
                .map(|&tr| Face::Triangle(tr)),
        );
        f
    }
    /// `orient(F(x), F(y), F(z))` of triangle `tr` in its stored vertex order.
    fn triangle_orient(&self, tr: u32) -> Sign {
        use rayon::prelude::*;
        self.tri_orient.get_or_init(|| {
            self.cx.triangles().par_iter().map(|&[x, y, z]| self.exact.orient(x, y, z)).collect()
        })[tr as usize]
    }
    /// The bounding box `[x0, x1, y0, y1]` of tetrahedron `t`'s image, widened by
    /// the margin [`Self::may_contain`] allows: a grid that files every
    /// tetrahedron under the cells its widened box meets finds every candidate.
    pub fn tet_box(&self, t: u32) -> [f64; 4] {
        let b = &self.tet_bbox[t as usize];
        let m = |x: f64| 1e-9 * (1.0 + x.abs());
        [b[0] - m(b[0]), b[1] + m(b[1]), b[2] - m(b[2]), b[3] + m(b[3])]
    }
    /// Whether `q`'s base point may lie in the image of tetrahedron `t` (conservative).
    fn may_contain(&self, t: usize, q: Point) -> bool {
        let b = &self.tet_bbox[t];
        let m = |x: f64| 1e-9 * (1.0 + x.abs());
        q[0] >= b[0] - m(b[0])
            && q[0] <= b[1] + m(b[1])
            && q[1] >= b[2] - m(b[2])
            && q[1] <= b[3] + m(b[3])
    }
}

/// One active tetrahedron and its active faces (indices into [`Fiber::faces`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ActiveTet {
    pub tet: u32,
    pub faces: Vec<usize>,
}

/// The combinatorial fiber over a probe point.
#[derive(Clone, Debug)]
pub struct Fiber {
    /// Active faces, sorted.
    pub faces: Vec<Face>,
    /// Active tetrahedra, increasing.
    pub tets: Vec<ActiveTet>,
    /// Component of each face, numbered in order of first face.
    pub component: Vec<u32>,
    /// Number of components.
    pub n_components: usize,
    approx: Point,
}

/// Union-find with path halving and union by size.
#[derive(Clone, Debug)]
pub struct UnionFind {
    parent: Vec<u32>,
    size: Vec<u32>,
}

impl UnionFind {
    /// `n` singletons.
    pub fn new(n: usize) -> UnionFind {
        UnionFind {
            parent: (0..n as u32).collect(),
            size: vec![1; n],
        }
    }
    /// The representative of `x`.
    pub fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let g = self.parent[self.parent[x as usize] as usize];
            self.parent[x as usize] = g;
            x = g;
        }
        x
    }
    /// Merges the sets of `a` and `b`.
    pub fn union(&mut self, a: u32, b: u32) {
        let (mut a, mut b) = (self.find(a), self.find(b));
        if a == b {
            return;
        }
        if self.size[a as usize] < self.size[b as usize] {
            std::mem::swap(&mut a, &mut b);
        }
        self.parent[b as usize] = a;
        self.size[a as usize] += self.size[b as usize];
    }
    /// Dense labels `0..k` in order of first appearance, and `k`.
    pub fn labels(&mut self) -> (Vec<u32>, usize) {
        let n = self.parent.len();
        let mut map = vec![u32::MAX; n];
        let mut out = Vec::with_capacity(n);
        let mut k = 0u32;
        for i in 0..n as u32 {
            let r = self.find(i) as usize;
            if map[r] == u32::MAX {
                map[r] = k;
                k += 1;
            }
            out.push(map[r]);
        }
        (out, k as usize)
    }
}

/// Face activity for one probe, decided tetrahedron by tetrahedron with the exact
/// tests of the module doc (edge orientations against the probe memoised): what
/// [`fiber`] evaluates on every tetrahedron, for walks that visit only the
/// tetrahedra a fiber arc passes through ([`super::outer_walk`]).
///
/// Complexity: O(1) exact predicates per tetrahedron, plus the memo lookups.
pub struct TetActivity<'m> {
    mesh: &'m BivariateMesh<'m>,
    probe: Probe,
    memo: HashMap<(u32, u32), Sign>,
    /// Signs known for every probe offset from this probe's base ([`BaseStar`]).
    shared: Option<&'m HashMap<(u32, u32), Sign>>,
    q: Point,
    at_vertex: Option<u32>,
    cull: bool,
}

impl<'m> TetActivity<'m> {
    /// Activity over `probe`, with the conservative bounding-box culling of [`fiber`]
    /// (a culled tetrahedron has no active face; culling only saves predicates).
    pub fn new(mesh: &'m BivariateMesh<'m>, probe: Probe) -> TetActivity<'m> {
        Self::with_culling(mesh, probe, true)
    }
    fn with_culling(mesh: &'m BivariateMesh<'m>, probe: Probe, cull: bool) -> TetActivity<'m> {
        TetActivity {
            mesh,
            q: probe.approx(),
            at_vertex: probe.at_vertex(),
            probe,
            memo: HashMap::default(),
            shared: None,
            cull,
        }
    }
    /// The probe.
    pub fn probe(&self) -> &Probe {
        &self.probe
    }
    fn get(&mut self, x: u32, y: u32) -> Sign {
        let (a, b, flip) = if x < y { (x, y, false) } else { (y, x, true) };
        if let Some(&s) = self.shared.and_then(|m| m.get(&(a, b))) {
            return s.flip_if(flip);
        }
        let (exact, probe) = (&self.mesh.exact, &self.probe);
        let s = *self
            .memo
            .entry((a, b))
            .or_insert_with(|| probe.orient(exact, a, b));
        s.flip_if(flip)
    }
    fn triangle_active(&mut self, t: u32) -> bool {
        let [x, y, z] = self.mesh.cx.triangles()[t as usize];
        let bad = self.mesh.triangle_orient(t).flip();
        self.get(x, y) != bad && self.get(y, z) != bad && self.get(z, x) != bad
    }
    /// Whether the probe's floating-point filter alone proves every triangle of
    /// tetrahedron `t` inactive (some edge has the probe on the wrong side): the
    /// test of [`Self::triangle_active`] without the exact path and the memo, so
    /// a long thin image whose bounding box holds the probe costs no exact tests.
    fn surely_inactive(&self, t: usize) -> bool {
        let mesh = self.mesh;
        mesh.cx.tet_triangles()[t].iter().all(|&tr| {
            let [x, y, z] = mesh.cx.triangles()[tr as usize];
            let bad = mesh.triangle_orient(tr).flip();
            [(x, y), (y, z), (z, x)].iter().any(|&(a, b)| self.probe.orient_filtered(&mesh.exact, a, b) == Some(bad))
        })
    }
    /// The active faces of tetrahedron `t` for the probe (empty when it is
    /// inactive), in the order [`Fiber::tets`] lists them: vertex, edges, triangles.
    pub fn active_faces(&mut self, t: u32) -> Vec<Face> {
        let mesh = self.mesh;
        let t = t as usize;
        if self.cull && (!mesh.may_contain(t, self.q) || self.surely_inactive(t)) {
            return Vec::new();
        }
        let cx = mesh.cx;
        let tris = cx.tet_triangles()[t];
        let tri_active: Vec<bool> = tris
            .iter()
            .map(|&tr| self.triangle_active(tr))
            .collect();
        let mut out = Vec::new();
        if !tri_active.iter().any(|&a| a) {
            return out;
        }
        let tet = cx.tets()[t];
        if let Some(v) = self.at_vertex {
            if tet.contains(&v) {
                out.push(Face::Vertex(v));
            }
        }
        for &e in &mesh.tet_edges[t] {
            let [a, b] = cx.edges()[e as usize];
            if self.get(a, b) != Sign::Zero {
                continue;
            }
            // Edge active iff q is on the closed segment: an incident triangle is active.
            let on = (0..4).any(|i| {
                let tri = cx.triangles()[tris[i] as usize];
                tri.contains(&a) && tri.contains(&b) && tri_active[i]
            });
            if on {
                out.push(Face::Edge(e));
            }
        }
        for (i, &tr) in tris.iter().enumerate() {
            if tri_active[i] {
                out.push(Face::Triangle(tr));
            }
        }
        out
    }
}

/// The fiber over `probe` through the whole mesh.
///
/// Complexity: O(T) plus exact predicates on the tetrahedra whose bounding box
/// contains the probe's base point.
pub fn fiber(mesh: &BivariateMesh, probe: &Probe) -> Fiber {
    fiber_filtered(mesh, probe, |_| true)
}

/// The fiber restricted to tetrahedra for which `keep(t)` holds (faces of other
/// tetrahedra appear only when they are faces of kept ones).
pub fn fiber_filtered(mesh: &BivariateMesh, probe: &Probe, keep: impl Fn(u32) -> bool) -> Fiber {
    fiber_impl(mesh, probe, keep, true)
}

/// The fiber over `probe` with exact predicates on *every* tetrahedron, without
/// the bounding-box culling around [`Probe::approx`]: the reference that tests
/// compare [`fiber`] against. O(T) exact predicates.
pub fn fiber_unculled(mesh: &BivariateMesh, probe: &Probe) -> Fiber {
    fiber_impl(mesh, probe, |_| true, false)
}

fn fiber_impl(
    mesh: &BivariateMesh,
    probe: &Probe,
    keep: impl Fn(u32) -> bool,
    cull: bool,
) -> Fiber {
    fiber_from(mesh, probe, (0..mesh.cx.n_tets() as u32).filter(|&t| keep(t)), cull)
}

fn fiber_from(mesh: &BivariateMesh, probe: &Probe, tets: impl Iterator<Item = u32>, cull: bool) -> Fiber {
    fiber_with(TetActivity::with_culling(mesh, probe.clone(), cull), tets)
}

fn fiber_with(mut act: TetActivity<'_>, tets: impl Iterator<Item = u32>) -> Fiber {
    let q = act.probe.approx();
    let mut raw: Vec<(u32, Vec<Face>)> = Vec::new();
    for t in tets {
        let f = act.active_faces(t);
        if !f.is_empty() {
            raw.push((t, f));
        }
    }
    fiber_of(raw, q)
}

/// The fiber from its active tetrahedra (increasing) with their active faces.
fn fiber_of(raw: Vec<(u32, Vec<Face>)>, q: Point) -> Fiber {
    let mut faces: Vec<Face> = raw.iter().flat_map(|(_, f)| f.iter().copied()).collect();
    faces.sort_unstable();
    faces.dedup();
    let index = |f: &Face| faces.binary_search(f).expect("collected");
    let tets: Vec<ActiveTet> = raw
        .iter()
        .map(|(t, f)| ActiveTet {
            tet: *t,
            faces: f.iter().map(index).collect(),
        })
        .collect();
    let mut uf = UnionFind::new(faces.len());
    for at in &tets {
        for w in at.faces.windows(2) {
            uf.union(w[0] as u32, w[1] as u32);
        }
    }
    let (component, n_components) = uf.labels();
    Fiber {
        faces,
        tets,
        component,
        n_components,
        approx: q,
    }
}

/// What the fibers over every probe offset from one base share: the
/// tetrahedra whose closed image holds the base (the only ones an offset probe
/// can meet) and the nonzero signs of edge lines against the base.
///
/// [`Probe::orient`] decides a line by the base first (exactly, with the map's
/// perturbation, which dominates the offsets) and asks the offsets only when the
/// base lies on the line by construction (a line of the crossing, an edge at the
/// vertex), where the base sign is zero. So a nonzero base sign is every offset
/// probe's sign, and a triangle active for an offset probe has no edge whose
/// base sign is wrong: it is active, closed, for the base.
pub struct BaseStar {
    /// Increasing, each with its active faces when every edge line misses the
    /// base (then every offset probe sees exactly those), else `None`.
    tets: Vec<(u32, Option<Vec<Face>>)>,
    signs: HashMap<(u32, u32), Sign>,
}

impl BaseStar {
    /// The star of `base` among `candidates` (increasing; at least every
    /// tetrahedron whose image may contain the base, e.g. those a grid of image
    /// boxes gives for it).
    pub fn new(mesh: &BivariateMesh, base: &Probe, candidates: &[u32]) -> BaseStar {
        let mut act = TetActivity::new(mesh, base.clone());
        let mut tets = Vec::new();
        for &t in candidates {
            let faces = act.active_faces(t);
            if faces.is_empty() {
                continue;
            }
            let on_a_line = mesh.tet_edges[t as usize].iter().any(|&e| {
                let [a, b] = mesh.cx.edges()[e as usize];
                act.get(a, b) == Sign::Zero
            });
            tets.push((t, (!on_a_line).then_some(faces)));
        }
        let mut signs = act.memo;
        signs.retain(|_, s| *s != Sign::Zero);
        BaseStar { tets, signs }
    }
    /// The tetrahedra whose closed image holds the base.
    pub fn tets(&self) -> impl Iterator<Item = u32> + '_ {
        self.tets.iter().map(|t| t.0)
    }
}

/// The fiber over `probe`, which must be the probe `star` was built from with
/// offsets added ([`Probe::offset`]): the same fiber as [`fiber`] restricted to
/// the star's candidates, the tetrahedra with an edge line through the base
/// evaluated anew (with the star's signs for their other lines), the others
/// taken from the star.
pub fn fiber_near(mesh: &BivariateMesh, probe: &Probe, star: &BaseStar) -> Fiber {
    // Why the reuse is sound: [`BaseStar`]. `tests/reeb_space.rs` compares the
    // traversal built on it with the definition's unshared fibers.
    let mut act = TetActivity::with_culling(mesh, probe.clone(), false);
    act.shared = Some(&star.signs);
    let raw = star
        .tets
        .iter()
        .map(|(t, fixed)| (*t, fixed.clone().unwrap_or_else(|| act.active_faces(*t))))
        .filter(|(_, f)| !f.is_empty())
        .collect();
    fiber_of(raw, probe.approx())
}

/// A point of the fiber in one face, by barycentric coordinates (floats: output only).
#[derive(Clone, Debug, PartialEq)]
pub struct FiberPoint {
    pub face: Face,
    /// `(vertex, weight)`, weights summing to 1.
    pub barycentric: Vec<(u32, f64)>,
}

impl FiberPoint {
    /// The point in the domain, given vertex positions.
    pub fn position(&self, positions: &[[f64; 3]]) -> [f64; 3] {
        let mut p = [0.0; 3];
        for &(v, w) in &self.barycentric {
            for k in 0..3 {
                p[k] += w * positions[v as usize][k];
            }
        }
        p
    }
}

/// One polyline of a fiber component: consecutive points share an active tetrahedron.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    pub component: u32,
    pub points: Vec<FiberPoint>,
    pub closed: bool,
}

fn area(a: Point, b: Point, c: Point) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

impl Fiber {
    /// Index of a face among the active ones.
    pub fn face_index(&self, f: Face) -> Option<usize> {
        self.faces.binary_search(&f).ok()
    }
    /// Whether `f` is active.
    pub fn is_active(&self, f: Face) -> bool {
        self.face_index(f).is_some()
    }
    /// The faces of each component.
    pub fn components(&self) -> Vec<Vec<usize>> {
        let mut c = vec![Vec::new(); self.n_components];
        for (i, &k) in self.component.iter().enumerate() {
            c[k as usize].push(i);
        }
        c
    }
    /// The fiber point in face `f` for the `f64` point `q` (e.g. [`Probe::approx_offset`]).
    pub fn point(&self, mesh: &BivariateMesh, f: Face, q: Point) -> FiberPoint {
        let vals = mesh.values();
        let barycentric = match f {
            Face::Vertex(v) => vec![(v, 1.0)],
            Face::Edge(e) => {
                let [a, b] = mesh.cx.edges()[e as usize];
                let (pa, pb) = (vals[a as usize], vals[b as usize]);
                let d = [pb[0] - pa[0], pb[1] - pa[1]];
                let len2 = d[0] * d[0] + d[1] * d[1];
                let t = if len2 > 0.0 {
                    ((q[0] - pa[0]) * d[0] + (q[1] - pa[1]) * d[1]) / len2
                } else {
                    0.5
                };
                let t = t.clamp(0.0, 1.0);
                vec![(a, 1.0 - t), (b, t)]
            }
            Face::Triangle(tr) => {
                let [x, y, z] = mesh.cx.triangles()[tr as usize];
                let (px, py, pz) = (vals[x as usize], vals[y as usize], vals[z as usize]);
                let a = area(px, py, pz);
                if a == 0.0 {
                    vec![(x, 1.0 / 3.0), (y, 1.0 / 3.0), (z, 1.0 / 3.0)]
                } else {
                    let (wx, wy) = (area(q, py, pz) / a, area(px, q, pz) / a);
                    vec![(x, wx), (y, wy), (z, 1.0 - wx - wy)]
                }
            }
        };
        FiberPoint {
            face: f,
            barycentric,
        }
    }

    /// The fiber as polylines through the active faces, at the `f64` point `q`
    /// (default: the probe's base). Components whose face graph is not a path or
    /// cycle (singular fibers) are returned as one polyline per active tetrahedron.
    pub fn polylines(&self, mesh: &BivariateMesh, q: Option<Point>) -> Vec<Polyline> {
        let q = q.unwrap_or(self.approx);
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); self.faces.len()];
        let mut regular = vec![true; self.n_components];
        for at in &self.tets {
            if at.faces.len() == 2 {
                adj[at.faces[0]].push(at.faces[1]);
                adj[at.faces[1]].push(at.faces[0]);
            } else {
                regular[self.component[at.faces[0]] as usize] = false;
            }
        }
        for (i, a) in adj.iter().enumerate() {
            if a.len() > 2 {
                regular[self.component[i] as usize] = false;
            }
        }
        let mut out = Vec::new();
        let mut seen = vec![false; self.faces.len()];
        for (c, faces) in self.components().iter().enumerate() {
            if !regular[c] {
                for at in self
                    .tets
                    .iter()
                    .filter(|at| self.component[at.faces[0]] as usize == c)
                {
                    out.push(Polyline {
                        component: c as u32,
                        points: at
                            .faces
                            .iter()
                            .map(|&f| self.point(mesh, self.faces[f], q))
                            .collect(),
                        closed: false,
                    });
                }
                continue;
            }
            // Start at an end if there is one.
            let start = faces
                .iter()
                .copied()
                .find(|&f| adj[f].len() < 2)
                .unwrap_or(faces[0]);
            let closed = adj[start].len() == 2;
            let mut order = vec![start];
            seen[start] = true;
            let mut cur = start;
            while let Some(&next) = adj[cur].iter().find(|&&n| !seen[n]) {
                seen[next] = true;
                order.push(next);
                cur = next;
            }
            out.push(Polyline {
                component: c as u32,
                points: order
                    .iter()
                    .map(|&f| self.point(mesh, self.faces[f], q))
                    .collect(),
                closed,
            });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bivariate::exact::{ratio, SymVec};

    fn simplex() -> Complex {
        let tets = crate::generate::boundary_4simplex().tets;
        Complex::new(5, tets).unwrap()
    }

    #[test]
    fn regular_fiber_of_the_four_simplex_is_one_circle() {
        let cx = simplex();
        // Vertex 4 at the centre of a square: every edge 4-i is regular.
        let map = BivariateMap::new(vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [1.0, 2.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let q = Probe::point(ratio(3, 1), ratio(5, 2));
        let f = fiber(&mesh, &q);
        assert!(f.faces.iter().all(|f| matches!(f, Face::Triangle(_))));
        assert_eq!(f.n_components, 1);
        // A closed regular fiber: every active tetrahedron has 2 faces, every face 2 tetrahedra.
        assert!(f.tets.iter().all(|t| t.faces.len() == 2));
        let lines = f.polylines(&mesh, None);
        assert_eq!(lines.len(), 1);
        assert!(lines[0].closed);
        for p in &lines[0].points {
            let s: f64 = p.barycentric.iter().map(|b| b.1).sum();
            assert!((s - 1.0).abs() < 1e-9);
            assert!(p.barycentric.iter().all(|b| b.1 > -1e-9));
        }
    }

    #[test]
    fn fiber_over_a_vertex_contains_its_star() {
        let cx = simplex();
        let map = BivariateMap::new(vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [0.0, 4.0],
            [1.0, 2.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let f = fiber(&mesh, &Probe::vertex(mesh.exact(), 4));
        assert!(f.is_active(Face::Vertex(4)));
        for &t in cx.vertex_tets(4) {
            assert!(f.tets.iter().any(|a| a.tet == t));
        }
        for &e in cx.vertex_edges(4) {
            assert!(f.is_active(Face::Edge(e)));
        }
        // Walking off the vertex along the ray to vertex 0 activates edge 4-0 only.
        let r = SymVec::from_to(mesh.exact(), 4, 0);
        let g = fiber(&mesh, &Probe::vertex(mesh.exact(), 4).offset(r));
        let e40 = cx.edge_id(4, 0).unwrap() as u32;
        let edges: Vec<_> = g
            .faces
            .iter()
            .filter(|f| matches!(f, Face::Edge(_)))
            .collect();
        assert_eq!(edges, vec![&Face::Edge(e40)]);
        assert!(!g.is_active(Face::Vertex(4)));
    }
}
