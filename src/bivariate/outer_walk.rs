//! Outer pairings by walking the fiber arcs (THEORY §2, §3, §7; thesis §8.1.1),
//! output-sensitive.
//!
//! [`super::outer`] reads the outer pairing from the fiber over the centre computed
//! through the whole mesh, O(T) per simplex. Here the same fiber is explored only
//! where it is: from each exit point we step through the tetrahedra outside the
//! open star along the fiber — in a tetrahedron the fiber joins its active faces;
//! from a face we continue into the other tetrahedra that contain it (the face
//! adjacency of the complex) — until the arc re-enters the star at another exit
//! point or reaches a boundary triangle.
//!
//! Exactness: activity is decided per tetrahedron by
//! [`super::fiber::TetActivity`], the very tests (and bounding-box culling) that
//! [`super::fiber::fiber`] applies to every tetrahedron, and the walk explores the
//! graph "two active faces are joined when some active tetrahedron outside the
//! star lists both" from the exit faces — the graph whose components
//! `outer`'s union-find computes. The resulting [`VertexOuter`], [`EdgeOuter`],
//! [`CrossingOuter`] are therefore identical to `outer`'s, which
//! `tests/classify_fast.rs` checks on random meshes.
//!
//! Complexity: O(d) exact predicates per tetrahedron visited (d faces incident to
//! a visited face), i.e. linear in the length of the arcs leaving the star (for a
//! crossing also of the fiber components through the two stars), with hashing.

use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};

use super::crossing::Crossing;
use super::exact::{ratio, Probe};
use super::fiber::{BivariateMesh, Face, TetActivity};
use super::jacobi::EdgeType;
use super::outer::{
    crossing_outer_in, edge_outer_in, match_arcs, vertex_outer_in, CrossingOuter, EdgeOuter,
    FiberView, Partner, VertexOuter,
};
use crate::error::{Error, Result};
use crate::mesh::NONE;

/// The fiber over one probe, explored lazily from given faces.
struct Walk<'m> {
    mesh: &'m BivariateMesh<'m>,
    act: TetActivity<'m>,
    /// Active faces of every tetrahedron evaluated so far.
    tets: HashMap<u32, Vec<Face>>,
}

impl<'m> Walk<'m> {
    fn over(mesh: &'m BivariateMesh<'m>, probe: Probe) -> Walk<'m> {
        Walk {
            mesh,
            act: TetActivity::new(mesh, probe),
            tets: HashMap::default(),
        }
    }
    fn faces(&mut self, t: u32) -> &[Face] {
        let act = &mut self.act;
        self.tets.entry(t).or_insert_with(|| act.active_faces(t))
    }
    /// The tetrahedra containing face `f`.
    fn incident(&self, f: Face) -> Vec<u32> {
        let cx = self.mesh.complex();
        match f {
            Face::Vertex(v) => cx.vertex_tets(v).to_vec(),
            Face::Edge(e) => cx.edge_tets(e as usize).to_vec(),
            Face::Triangle(t) => cx.triangle_tets()[t as usize]
                .iter()
                .copied()
                .filter(|&x| x != NONE)
                .collect(),
        }
    }
    /// The faces joined to `start` through active tetrahedra with `keep(t)`,
    /// `start` included (it need not be active in a kept tetrahedron).
    fn component(&mut self, start: Face, keep: &dyn Fn(u32) -> bool) -> HashSet<Face> {
        let mut seen = HashSet::from_iter([start]);
        let mut stack = vec![start];
        while let Some(f) = stack.pop() {
            for t in self.incident(f) {
                if !keep(t) {
                    continue;
                }
                let faces = self.faces(t);
                if !faces.contains(&f) {
                    continue;
                }
                for &g in faces {
                    if seen.insert(g) {
                        stack.push(g);
                    }
                }
            }
        }
        seen
    }
}

impl FiberView for Walk<'_> {
    fn tet_faces(&mut self, t: u32) -> Vec<Face> {
        self.faces(t).to_vec()
    }
    fn is_active(&mut self, f: Face) -> bool {
        self.incident(f)
            .into_iter()
            .any(|t| self.faces(t).contains(&f))
    }
    fn partners(
        &mut self,
        in_star: &dyn Fn(u32) -> bool,
        exit_faces: &[Face],
        forced: &[(usize, usize)],
        what: &str,
    ) -> Result<Vec<Partner>> {
        let cx = self.mesh.complex();
        let is_forced = |i: usize| forced.iter().any(|&(a, b)| a == i || b == i);
        let mut exits_at: HashMap<Face, Vec<usize>> = HashMap::default();
        for (i, &f) in exit_faces.iter().enumerate() {
            if is_forced(i) {
                continue;
            }
            if !self.is_active(f) {
                return Err(Error::Internal(format!(
                    "{what}: exit face {f:?} is not in the fiber"
                )));
            }
            exits_at.entry(f).or_default().push(i);
        }
        let outside = |t: u32| !in_star(t);
        let mut done = vec![false; exit_faces.len()];
        let mut arcs = Vec::new();
        for (i, &f) in exit_faces.iter().enumerate() {
            if done[i] || is_forced(i) {
                continue;
            }
            let arc = self.component(f, &outside);
            let mut ex: Vec<usize> = arc
                .iter()
                .filter_map(|g| exits_at.get(g))
                .flatten()
                .copied()
                .collect();
            ex.sort_unstable();
            for &j in &ex {
                done[j] = true;
            }
            let boundary = arc.iter().any(
                |g| matches!(g, Face::Triangle(t) if cx.triangle_tets()[*t as usize][1] == NONE),
            );
            arcs.push((ex, boundary));
        }
        match_arcs(exit_faces.len(), forced, arcs, what)
    }
    fn star_components(&mut self, _in_star: &dyn Fn(u32) -> bool, star: &[u32]) -> usize {
        let mut seen: HashSet<Face> = HashSet::default();
        let mut n = 0;
        for &t in star {
            for f in self.faces(t).to_vec() {
                if seen.contains(&f) {
                    continue;
                }
                n += 1;
                seen.extend(self.component(f, &|_| true));
            }
        }
        n
    }
}

/// [`super::outer::vertex_outer`] by walking the arcs from the exit triangles.
pub fn vertex_outer_walked(mesh: &BivariateMesh, v: u32) -> Result<VertexOuter> {
    let mut w = Walk::over(mesh, Probe::vertex(mesh.exact(), v));
    vertex_outer_in(mesh, v, &mut w)
}

/// [`super::outer::edge_outer`] (over the midpoint of the edge image) for the edge
/// of type `ty`, by walking the arcs from the exit faces.
pub fn edge_outer_walked(mesh: &BivariateMesh, ty: &EdgeType) -> Result<EdgeOuter> {
    let [a, b] = ty.link.edge;
    let t = ratio(1, 2);
    let mut w = Walk::over(mesh, Probe::on_edge(mesh.exact(), a, b, &t)?);
    edge_outer_in(mesh, ty.clone(), &t, &mut w)
}

/// [`super::outer::crossing_outer`] for the crossing `c` of edges of types `t1`
/// (of `c.e1`) and `t2` (of `c.e2`), by walking.
pub fn crossing_outer_walked(
    mesh: &BivariateMesh,
    c: &Crossing,
    t1: &EdgeType,
    t2: &EdgeType,
) -> Result<CrossingOuter> {
    if t1.edge != c.e1 || t2.edge != c.e2 {
        return Err(Error::Input(format!(
            "crossing of edges {} and {}: edge types of {} and {} given",
            c.e1, c.e2, t1.edge, t2.edge
        )));
    }
    let probe = super::outer::crossing_probe(mesh, c)?;
    let mut w = Walk::over(mesh, probe);
    crossing_outer_in(mesh, c, [t1.clone(), t2.clone()], &mut w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bivariate::outer::{crossing_outer, edge_outer, vertex_outer};
    use crate::generate::random_integer_map;
    use crate::mesh::Complex;

    #[test]
    fn walked_pairings_equal_whole_fiber_pairings_on_a_box() {
        // A 3x3x2 box (boundary everywhere nearby) with tie-rich integer maps.
        let raw = crate::generate::freudenthal_box(3, 3, 2).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let mut compared = [0usize; 3];
        let mut to_boundary = 0;
        for seed in 0..6u64 {
            let map = random_integer_map(cx.n_vertices(), seed, 4 + 100 * (seed % 2));
            let mesh = BivariateMesh::new(&cx, &map).unwrap();
            let js = crate::bivariate::jacobi::JacobiSet::new(&mesh);
            for v in (0..cx.n_vertices() as u32).filter(|&v| !cx.is_boundary_vertex(v)) {
                let w = vertex_outer_walked(&mesh, v).unwrap();
                to_boundary += w
                    .partner
                    .iter()
                    .filter(|p| **p == Partner::Boundary)
                    .count();
                assert_eq!(w, vertex_outer(&mesh, v).unwrap(), "vertex {v}");
                compared[0] += 1;
            }
            let jac = js.jacobi_edges();
            for &e in &jac {
                let w = edge_outer_walked(&mesh, &js.edges[e as usize]).unwrap();
                assert_eq!(w, edge_outer(&mesh, e).unwrap(), "edge {e}");
                compared[1] += 1;
            }
            for c in crate::bivariate::crossing::crossings(&mesh, &jac) {
                let (t1, t2) = (&js.edges[c.e1 as usize], &js.edges[c.e2 as usize]);
                let w = crossing_outer_walked(&mesh, &c, t1, t2).unwrap();
                assert_eq!(w, crossing_outer(&mesh, &c).unwrap(), "{c:?}");
                compared[2] += 1;
            }
        }
        assert!(compared.iter().all(|&n| n > 0), "{compared:?}");
        assert!(to_boundary > 0);
    }
}
