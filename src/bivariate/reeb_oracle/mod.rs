//! The second, independent oracle of the walk: the signature graph of a singular
//! simplex read off the Reeb graph of the angle on a fiber surface (THEORY §7 third
//! bullet, §4.5).
//!
//! The first oracle ([`super::neighbourhood`]) computes exact fibers over symbolic
//! walk points. This one never looks at a walk point:
//!
//! 1. a small convex polygon `P` around `c` with exact rational corners
//!    ([`polygon`]), admissible when it sees only the central simplex (else the
//!    simplex is *not checkable*, e.g. on integer maps with ties at `c`);
//! 2. the exact fiber surface `S = F⁻¹(∂P)`, cut at corner 0, with the angle `θ`
//!    along `∂P` as a PL function ([`surface`]); only components of `S` that meet the
//!    closed star count (the far components are cylinders around regular fibers;
//!    circles of the star with no exit point are components that do meet it, §4.5);
//! 3. the Reeb graph of `θ` on the cut surface ([`crate::scalar::reeb_graph`]),
//!    glued back into a circle-valued graph at the cut;
//! 4. the signature: Jacobi regions at the angles where `∂P` crosses the Jacobi
//!    edge images (labels: the edges' types from [`super::jacobi::edge_type`]),
//!    regular regions between them; nodes are the Reeb-graph arcs and nodes at those
//!    levels, links follow the arcs from a regular level to the next critical level.
//!
//! Checked on the way (errors, not silently): `S` restricted is a closed surface and
//! its Euler characteristic is `Σ (1 − k)` over the Jacobi crossings of `∂P` (a
//! definite edge gives an extremum of `θ`, type `k` a saddle of multiplicity
//! `k − 1`: Poincaré–Hopf for a circle-valued function); no critical point of `θ`
//! lies strictly inside a regular region.
//!
//! **Ties and simulation of simplicity.** Exact angles become `f64` ranks that
//! preserve their order; equal angles stay equal, and the scalar module breaks those
//! ties by vertex index. The only ties are among vertices over one corner (a vertex
//! of `S` lies on a central edge, with its own angle, or on a mesh triangle over a
//! corner), and they form the fiber over that corner: disjoint circles, each vertex
//! on exactly two of their edges, no triangle with three vertices over one corner
//! (a piece has at most two). For such a vertex the link splits at its two circle
//! neighbours into a strictly lower and a strictly upper arc, so whatever the
//! tie-break, its lower and upper links are connected: it stays regular, and
//! between two Jacobi levels the slab connectivity — the only thing compared — is
//! unchanged. At the cut (corner 0, all tied at `θ = 0` and `θ = N`) the tie-break
//! does create minima and saddles on each cut circle; they are recognised by their
//! level and the circle is glued through them (the arc leaving a circle's bottom
//! tree upwards continues the arc entering its top tree).
//!
//! Complexity: O(T) box tests plus exact work on the tetrahedra near the fiber
//! over `c`, and the Reeb graph of a surface of a few hundred triangles.

pub mod polygon;
pub mod surface;

use std::collections::HashMap;

use super::exact::Rational;
use super::fiber::BivariateMesh;
use super::jacobi::edge_type;
use crate::error::{Error, Result};
use crate::union_find::UnionFind;
use crate::scalar::reeb_graph_keeping;
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

pub use polygon::{small_polygon, Centre, SmallPolygon};
pub use surface::{angle_surface, AngleSurface};

/// The oracle's answer for one simplex.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// The signature graph, in clockwise walk order `R0 J0 R1 …` from corner 0.
    Signature(RawSignature),
    /// The map is not in general position near the simplex: the reason.
    NotCheckable(String),
}

/// A crossing of `∂P` with a central half-edge.
#[derive(Clone, Debug)]
pub struct CentralCrossing {
    /// The edge id.
    pub edge: u32,
    /// Its Jacobi type (1 for a regular edge).
    pub k: u32,
    /// The exact angle on `∂P`.
    pub theta: Rational,
    /// The surface vertex on the edge there.
    pub vertex: u32,
}

/// The fiber surface of one simplex with everything the signature is read from.
#[derive(Clone, Debug)]
pub struct ReebOracle {
    /// The admissible polygon around `c`.
    pub polygon: SmallPolygon,
    /// The surface restricted to components meeting the closed star.
    pub surface: AngleSurface,
    /// Crossings of `∂P` with central half-edges, by increasing angle.
    pub crossings: Vec<CentralCrossing>,
}

/// The tetrahedra of the closed star of the simplex.
fn star_tets(mesh: &BivariateMesh, centre: &Centre) -> Vec<u32> {
    let cx = mesh.complex();
    let mut t: Vec<u32> = match *centre {
        Centre::Vertex(v) => cx.vertex_tets(v).to_vec(),
        Centre::Edge(e) => cx.edge_tets(e as usize).to_vec(),
        Centre::Crossing(a, b) => cx
            .edge_tets(a as usize)
            .iter()
            .chain(cx.edge_tets(b as usize))
            .copied()
            .collect(),
    };
    t.sort_unstable();
    t.dedup();
    t
}

/// Builds the polygon and the restricted fiber surface; `Ok(Err(reason))` when the
/// simplex is not checkable.
pub fn reeb_oracle(
    mesh: &BivariateMesh,
    centre: &Centre,
) -> Result<std::result::Result<ReebOracle, String>> {
    let cx = mesh.complex();
    let poly = match small_polygon(mesh, centre) {
        Ok(p) => p,
        Err(why) => return Ok(Err(why)),
    };
    let full = angle_surface(mesh, &poly)?;
    let surface = full.restricted(&star_tets(mesh, centre));
    let mut crossings = Vec::new();
    for &(e, far) in &poly.rays {
        let (side, t) = poly.exit_point(&polygon::image(mesh, far)).ok_or_else(|| {
            Error::Internal(format!(
                "edge {e}: a central half-edge does not leave the polygon"
            ))
        })?;
        let theta = Rational::from_integer(side.into()) + t;
        let ty = edge_type(mesh, e);
        let k =
            ty.k.ok_or_else(|| Error::Input(format!("edge {e} is on the boundary")))?;
        let on = surface.on_edge(cx.edges()[e as usize]);
        let vertex = on
            .into_iter()
            .find(|&v| surface.theta[v as usize] == theta)
            .ok_or_else(|| {
                Error::Internal(format!(
                    "edge {e}: no surface vertex where the edge image crosses the polygon"
                ))
            })?;
        crossings.push(CentralCrossing {
            edge: e,
            k,
            theta,
            vertex,
        });
    }
    crossings.sort_by(|a, b| a.theta.cmp(&b.theta));
    if crossings.windows(2).any(|w| w[0].theta == w[1].theta) {
        return Ok(Err(
            "two central edge images cross the polygon at one point".into(),
        ));
    }
    if !surface.is_closed() {
        return Err(Error::Internal(format!(
            "{centre:?}: the fiber surface is not closed"
        )));
    }
    let chi = surface.euler_characteristic();
    let expected: i64 = crossings.iter().map(|c| 1 - c.k as i64).sum();
    if chi != expected {
        return Err(Error::Internal(format!(
            "{centre:?}: the fiber surface has Euler characteristic {chi}, the Jacobi crossings predict {expected}"
        )));
    }
    Ok(Ok(ReebOracle {
        polygon: poly,
        surface,
        crossings,
    }))
}

/// A component of a level set of the circle-valued Reeb graph: a node exactly at a
/// Jacobi level, or an arc passing through it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Item {
    Node(usize),
    Arc(usize),
}

/// The signature graph of `centre` from the Reeb graph of the angle on its fiber
/// surface, or why it is not checkable.
pub fn reeb_signature(mesh: &BivariateMesh, centre: &Centre) -> Result<Outcome> {
    let o = match reeb_oracle(mesh, centre)? {
        Ok(o) => o,
        Err(why) => return Ok(Outcome::NotCheckable(why)),
    };
    o.signature().map(Outcome::Signature)
}

impl ReebOracle {
    /// Reads the signature graph off the Reeb graph of `θ` (see the module doc).
    pub fn signature(&self) -> Result<RawSignature> {
        let s = &self.surface;
        let what = |m: &str| Error::Internal(format!("Reeb-graph oracle: {m}"));
        // Ranks preserving the exact order of the angles (ties stay ties).
        let mut sorted: Vec<&Rational> = s.theta.iter().collect();
        sorted.sort();
        sorted.dedup();
        let rank = |q: &Rational| sorted.binary_search(&q).unwrap_or(0) as f64;
        let values: Vec<f64> = s.theta.iter().map(rank).collect();
        let top = (sorted.len() - 1) as f64;
        let jac: Vec<&CentralCrossing> = self.crossings.iter().filter(|c| c.k != 1).collect();
        // The surface vertex on a Jacobi edge is the singular node of its level:
        // keep it as a node even where the level set passes it one to one.
        let keep: Vec<u32> = jac.iter().map(|c| c.vertex).collect();
        let rg = reeb_graph_keeping(s.theta.len(), &s.triangles, &values, &keep)?;
        let m = jac.len();
        if m == 0 {
            return Err(what("no Jacobi edge crosses the polygon"));
        }
        let r: Vec<f64> = jac.iter().map(|c| values[c.vertex as usize]).collect();
        let node_of: HashMap<u32, usize> = rg
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| (n.vertex, i))
            .collect();
        let x: Vec<Option<usize>> = jac
            .iter()
            .map(|c| node_of.get(&c.vertex).copied())
            .collect();
        // Every node is at a Jacobi level or at the cut.
        for n in &rg.nodes {
            if n.value != 0.0 && n.value != top && !r.contains(&n.value) {
                let v = n.vertex as usize;
                return Err(what(&format!(
                    "critical point of the angle at θ = {} (surface vertex {v} on mesh face {:?}) inside a regular region",
                    s.theta[v], s.support[v]
                )));
            }
        }
        let lo = |a: usize| rg.nodes[rg.arcs[a][0]].value;
        let hi = |a: usize| rg.nodes[rg.arcs[a][1]].value;
        // Level-set components at each Jacobi level.
        let mut jnodes: Vec<HashMap<Item, u32>> = Vec::with_capacity(m);
        for j in 0..m {
            let mut items = HashMap::new();
            if let Some(nd) = x[j] {
                items.insert(Item::Node(nd), 0);
            }
            for a in 0..rg.arcs.len() {
                if lo(a) < r[j] && r[j] < hi(a) {
                    let k = items.len() as u32;
                    items.insert(Item::Arc(a), k);
                }
            }
            jnodes.push(items);
        }
        // Cut circles: bottom vertices joined by edges of the fiber over corner 0.
        let mut circles = UnionFind::new(s.theta.len());
        for t in &s.triangles {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[0], t[2])] {
                if values[a as usize] == 0.0 && values[b as usize] == 0.0 {
                    circles.union(a, b);
                }
            }
        }
        let mut bottom_root: HashMap<u32, usize> = HashMap::new();
        let mut n_top_roots = 0;
        for a in 0..rg.arcs.len() {
            if lo(a) == 0.0 && hi(a) > 0.0 {
                let c = circles.find(rg.nodes[rg.arcs[a][0]].vertex);
                if bottom_root.insert(c, a).is_some() {
                    return Err(what("a cut circle has two arcs leaving it"));
                }
            }
            if hi(a) == top && lo(a) < top {
                n_top_roots += 1;
            }
        }
        if n_top_roots != bottom_root.len() {
            return Err(what("the cut circles do not glue one to one"));
        }
        // The J-node reached from arc `a` going up to level j, or None when an
        // unexpected node intervenes.
        let up_to = |a: usize, j: usize| -> Option<u32> {
            let h = hi(a);
            if Some(rg.arcs[a][1]) == x[j] {
                jnodes[j].get(&Item::Node(rg.arcs[a][1])).copied()
            } else if h > r[j] {
                jnodes[j].get(&Item::Arc(a)).copied()
            } else {
                None
            }
        };
        let mut regular = Vec::with_capacity(m);
        for i in 0..m {
            // R_i lies between J_{i-1} and J_i; sample it just above J_{i-1}.
            let p = (i + m - 1) % m;
            let mut left = Vec::new();
            let mut right = Vec::new();
            for a in 0..rg.arcs.len() {
                let starts_at = Some(rg.arcs[a][0]) == x[p];
                if !((starts_at || lo(a) < r[p]) && r[p] < hi(a)) {
                    continue;
                }
                let l = if starts_at {
                    jnodes[p][&Item::Node(rg.arcs[a][0])]
                } else {
                    jnodes[p][&Item::Arc(a)]
                };
                let rr = if i == 0 {
                    // Across the cut: from the top of a circle to its bottom.
                    if hi(a) != top {
                        return Err(what(
                            "a critical point between the last Jacobi level and the cut",
                        ));
                    }
                    let c = circles.find(s.twin[rg.nodes[rg.arcs[a][1]].vertex as usize]);
                    let b = *bottom_root
                        .get(&c)
                        .ok_or_else(|| what("a cut circle with no arc above it"))?;
                    up_to(b, 0)
                } else {
                    up_to(a, i)
                };
                left.push(l);
                right.push(rr.ok_or_else(|| what("a critical point inside a regular region"))?);
            }
            regular.push(RegularRegion { left, right });
        }
        if x.iter().any(Option::is_none) {
            return Err(what("the surface vertex on a Jacobi edge is no node of the Reeb graph"));
        }
        // The node at the Jacobi edge's vertex is item 0 of its level (see `jnodes`).
        let jacobi = (0..m)
            .map(|j| JacobiRegion {
                label: jac[j].k as u8,
                nodes: jnodes[j].len() as u32,
                singular: 0,
            })
            .collect();
        let sig = RawSignature { regular, jacobi };
        sig.validate().map_err(|e| what(&e))?;
        Ok(sig)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bivariate::neighbourhood::{edge_neighbourhood, vertex_neighbourhood};
    use crate::map::BivariateMap;
    use crate::mesh::Complex;

    fn simplex() -> Complex {
        Complex::new(5, crate::generate::boundary_4simplex().tets).unwrap()
    }

    fn sig(mesh: &BivariateMesh, c: Centre) -> RawSignature {
        match reeb_signature(mesh, &c).unwrap() {
            Outcome::Signature(s) => s,
            Outcome::NotCheckable(w) => panic!("{c:?} not checkable: {w}"),
        }
    }

    #[test]
    fn a_fold_through_a_vertex_by_hand() {
        // Vertex 4 at the origin, link images in the upper half-plane at about 20°, 70°,
        // 110°, 160°. By hand: the extreme rays' edges have every other link vertex on one
        // side (definite), the middle ones are regular; one regular region holds a circle
        // (over the top), the other nothing, each definite ray one point.
        let cx = simplex();
        let map = BivariateMap::new(vec![
            [94.0, 34.0],
            [34.0, 94.0],
            [-34.0, 94.0],
            [-94.0, 34.0],
            [0.0, 0.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let o = reeb_oracle(&mesh, &Centre::Vertex(4)).unwrap().unwrap();
        // Two extrema of the angle: a sphere.
        assert_eq!(o.surface.euler_characteristic(), 2);
        let s = o.signature().unwrap();
        let by_hand = RawSignature::from_text("R[0-0] J0:1 R[] J0:1").unwrap();
        assert_eq!(s.canonical(), by_hand.canonical());
        let walk = vertex_neighbourhood(&mesh, 4).unwrap().unwrap().signature;
        assert_eq!(s.canonical(), walk.canonical());
    }

    #[test]
    fn a_definite_edge_by_hand() {
        // Edge 3-4 of the 4-simplex boundary has link 0 1 2. All three link images
        // above its image: definite (a circle is born); the fiber over the midpoint is
        // the point on the edge plus nothing else nearby.
        let cx = simplex();
        let e = cx.edge_id(3, 4).unwrap() as u32;
        let map = BivariateMap::new(vec![
            [0.3, 1.0],
            [0.5, 2.0],
            [0.7, 1.5],
            [0.0, 0.0],
            [1.0, 0.0],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        assert_eq!(edge_type(&mesh, e).k, Some(0));
        let s = sig(&mesh, Centre::Edge(e));
        let by_hand = RawSignature::from_text("R[0-0] J0:1 R[] J0:1").unwrap();
        assert_eq!(s.canonical(), by_hand.canonical());
        assert_eq!(
            s.canonical(),
            edge_neighbourhood(&mesh, e).unwrap().signature.canonical()
        );
    }
    #[test]
    fn an_indefinite_edge_where_two_arcs_become_one_by_hand() {
        // S³ as the join of the 3-cycle a b w and the 4-cycle v1 v2 v3 v4 (12 tetrahedra);
        // edge ab has link v1..v4, alternately above and below its image: type 2.
        let (a, b, w) = (0u32, 1, 2);
        let mut tets = Vec::new();
        for (x, y) in [(a, b), (b, w), (w, a)] {
            for i in 0..4u32 {
                tets.push([x, y, 3 + i, 3 + (i + 1) % 4]);
            }
        }
        let cx = Complex::new(7, tets).unwrap();
        let map = BivariateMap::new(vec![
            [-1.0, 0.0],
            [1.0, 0.0],
            [0.0, 5.0],
            [0.2, 1.0],
            [0.1, -1.0],
            [-0.2, 1.1],
            [-0.1, -0.9],
        ])
        .unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let e = cx.edge_id(a, b).unwrap() as u32;
        assert_eq!(edge_type(&mesh, e).k, Some(2));
        // By hand, over the midpoint (0, 0): the segments v1v2 and v4v1 cross the axis
        // right of it, v2v3 and v3v4 left, so the fiber leaves tetrahedra abv1v2 and
        // abv4v1 through faces with a, the other two through faces with b. Outside the
        // star it runs a v1 v2 → w a v2 → w v2 v3 → b v2 v3 and b v3 v4 → b w v4 →
        // w v4 v1 → a v4 v1 (tetrahedra w a v3 v4 and b w v1 v2 stay inactive): the
        // outer pairing is {(1,2), (3,4)}. With the inner pairings {(1,2),(3,4)} on one
        // side and {(2,3),(4,1)} on the other: two components on one side, one on the
        // other, all through the single singular fiber.
        let by_hand = RawSignature::from_text("R[0-0,0-0] J2:1 R[0-0] J2:1").unwrap();
        let s = sig(&mesh, Centre::Edge(e));
        assert_eq!(s.canonical(), by_hand.canonical());
        assert_eq!(
            s.canonical(),
            edge_neighbourhood(&mesh, e).unwrap().signature.canonical()
        );
        // A saddle of multiplicity 1 at each of the two Jacobi crossings of the edge.
        let o = reeb_oracle(&mesh, &Centre::Edge(e)).unwrap().unwrap();
        assert_eq!(o.surface.euler_characteristic(), -2);
    }
}
