//! The exact arrangement of a set of edge images in the range plane (THEORY §9.3).
//!
//! Nodes are the images of the edges' endpoints and the crossing points of two
//! edge images; arcs are the pieces of an edge image between consecutive nodes;
//! faces are the regions the arcs bound. Stored as a doubly connected edge list:
//! half-edge `2i` runs along arc `i` in its edge's direction `a → b`
//! (`Complex::edges` order), `2i + 1` against it, and every half-edge knows the face
//! on its left and the next half-edge round that face.
//!
//! Every decision is an exact predicate on the perturbed images (simulation of
//! simplicity, [`crate::predicates`], [`crate::bivariate::exact`]):
//! * crossings are those of [`crate::bivariate::crossing::crossings`];
//! * along edge `ab`, crossing `P` (with `cd`) comes before crossing `Q` (with `gh`)
//!   iff `P` lies on `a`'s side of the line `gh`: `orient(g, h, P) = orient(g, h, a)`;
//! * round the image of a vertex `v` the edges `vw` are sorted counterclockwise by
//!   `orient(v, w₁, w₂)` within the two half-planes of the first one's line; round a
//!   crossing of `ab` and `cd` the order is `b`, the one of `c, d` left of `a → b`,
//!   `a`, the other.
//!
//! Each face is given a *sample probe*, a symbolic point inside it: the start of one
//! of its half-edges moved infinitesimally along the half-edge and then,
//! infinitesimally less, to its left ([`crate::bivariate::exact::Probe::offset`]).
//! No point of the plane is ever rounded.
//!
//! Areas are exact rationals: the shoelace sum over a face's nodes at their
//! unperturbed positions (the limit of the perturbed picture; a crossing of
//! collinear images sits where the perturbed crossing tends to).
//!
//! When the edges' union is connected (all edges of a connected mesh are), every
//! face's boundary is one cycle of half-edges; the unbounded face is the one of
//! negative area. Euler's formula `V − E + F = 2` is checked on every build.
//!
//! Complexity: O(E + C log C) predicates for E edges and C crossings, after the
//! crossing search; O(C) memory.

use std::cmp::Ordering;

use num_traits::{One, Zero};

use crate::bivariate::crossing::{crossings_cancellable, Crossing};
use crate::bivariate::exact::{ExactMap, Probe, Rational, SymVec};
use crate::bivariate::fiber::BivariateMesh;
use crate::cancel::Cancel;
use crate::error::{Error, Result};
use crate::predicates::Sign;

/// A node of the arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Node {
    /// The image of a mesh vertex.
    Vertex(u32),
    /// The crossing of the images of two edges (ids, `e1 < e2`).
    Crossing { e1: u32, e2: u32 },
}

/// One half-edge of the arrangement.
#[derive(Clone, Debug)]
pub struct HalfEdge {
    /// The node it starts at.
    pub origin: u32,
    /// The mesh edge whose image it runs along.
    pub edge: u32,
    /// Whether it runs `a → b` for the edge `[a, b]` of `Complex::edges`.
    pub forward: bool,
    /// The next half-edge round the face on its left.
    pub next: u32,
    /// The face on its left.
    pub face: u32,
}

/// The arrangement of the images of a set of edges.
pub struct Arrangement {
    pub nodes: Vec<Node>,
    /// `2 · arcs` half-edges; the twin of `h` is `h ^ 1`.
    pub half_edges: Vec<HalfEdge>,
    /// Per face: one half-edge of its boundary (the face is on its left).
    pub face_start: Vec<u32>,
    /// Per node: the half-edges leaving it, counterclockwise.
    pub rotation: Vec<Vec<u32>>,
    /// Per node that is a mesh vertex: its node id (`u32::MAX` if none).
    pub vertex_node: Vec<u32>,
    /// The crossing probe of every crossing node (index: node id minus the
    /// number of vertex nodes).
    crossing_probes: Vec<Probe>,
    n_vertex_nodes: usize,
}

impl Arrangement {
    /// Arranges the images of `edges` (ids of `mesh`'s complex).
    ///
    /// Errors when the arcs do not form a connected planar map (Euler's formula
    /// fails): never for the edges of a connected mesh.
    pub fn new(mesh: &BivariateMesh, edges: &[u32]) -> Result<Arrangement> {
        Arrangement::new_with(mesh, edges, Cancel::never())
    }

    /// [`Arrangement::new`], stopping with [`crate::Error::Cancelled`] once
    /// `cancel` is set (polled per row of a grid cell of the crossing search and per edge).
    pub fn new_with(mesh: &BivariateMesh, edges: &[u32], cancel: &Cancel) -> Result<Arrangement> {
        let cx = mesh.complex();
        let exact = mesh.exact();
        let xs = crossings_cancellable(mesh, edges, &|_, _| true, cancel)?;
        // Nodes: the edges' endpoints, then the crossings.
        let mut vertex_node = vec![u32::MAX; cx.n_vertices()];
        let mut nodes = Vec::new();
        for &e in edges {
            for v in cx.edges()[e as usize] {
                if vertex_node[v as usize] == u32::MAX {
                    vertex_node[v as usize] = nodes.len() as u32;
                    nodes.push(Node::Vertex(v));
                }
            }
        }
        let n_vertex_nodes = nodes.len();
        let mut crossing_probes = Vec::with_capacity(xs.len());
        // Crossing nodes met along each edge.
        let mut along: Vec<Vec<u32>> = vec![Vec::new(); cx.n_edges()];
        for Crossing { e1, e2, .. } in &xs {
            let [a, b] = cx.edges()[*e1 as usize];
            let [c, d] = cx.edges()[*e2 as usize];
            let id = nodes.len() as u32;
            nodes.push(Node::Crossing { e1: *e1, e2: *e2 });
            crossing_probes.push(Probe::crossing(exact, a, b, c, d)?);
            along[*e1 as usize].push(id);
            along[*e2 as usize].push(id);
        }
        let other_edge = |node: u32, e: u32| match nodes[node as usize] {
            Node::Crossing { e1, e2 } => {
                if e1 == e {
                    e2
                } else {
                    e1
                }
            }
            Node::Vertex(_) => unreachable!("only crossings lie inside an edge image"),
        };
        let probe = |node: u32| &crossing_probes[node as usize - n_vertex_nodes];
        // Arcs: consecutive nodes along each edge, a → b.
        let mut half_edges: Vec<HalfEdge> = Vec::new();
        let mut arc_nodes: Vec<[u32; 2]> = Vec::new();
        for &e in edges {
            cancel.check()?;
            let [a, b] = cx.edges()[e as usize];
            let mid = std::mem::take(&mut along[e as usize]);
            let lines: Vec<[u32; 2]> = mid.iter().map(|&p| cx.edges()[other_edge(p, e) as usize]).collect();
            let probes: Vec<&Probe> = mid.iter().map(|&p| probe(p)).collect();
            let mid: Vec<u32> = sort_along(exact, a, &probes, &lines).into_iter().map(|i| mid[i]).collect();
            let mut chain = vec![vertex_node[a as usize]];
            chain.extend(mid);
            chain.push(vertex_node[b as usize]);
            for w in chain.windows(2) {
                arc_nodes.push([w[0], w[1]]);
                for (origin, forward) in [(w[0], true), (w[1], false)] {
                    half_edges.push(HalfEdge { origin, edge: e, forward, next: u32::MAX, face: u32::MAX });
                }
            }
        }
        // Rotation systems.
        let mut rotation: Vec<Vec<u32>> = vec![Vec::new(); nodes.len()];
        for (h, he) in half_edges.iter().enumerate() {
            rotation[he.origin as usize].push(h as u32);
        }
        // The far end of a half-edge's edge, seen from its origin.
        let toward = |h: &HalfEdge| {
            let [a, b] = cx.edges()[h.edge as usize];
            if h.forward {
                b
            } else {
                a
            }
        };
        for (node, rot) in rotation.iter_mut().enumerate() {
            match nodes[node] {
                Node::Vertex(v) => {
                    let far: Vec<u32> = rot.iter().map(|&h| toward(&half_edges[h as usize])).collect();
                    *rot = sort_ccw(exact, v, &far).into_iter().map(|i| rot[i]).collect();
                }
                Node::Crossing { e1, .. } => {
                    let [a, b] = cx.edges()[e1 as usize];
                    let pick = |f: &dyn Fn(&HalfEdge) -> bool| -> Result<u32> {
                        rot.iter()
                            .copied()
                            .find(|&h| f(&half_edges[h as usize]))
                            .ok_or_else(|| Error::Internal(format!("arrangement: crossing node {node} lacks a half-edge")))
                    };
                    let to_b = pick(&|h| h.edge == e1 && h.forward)?;
                    let to_a = pick(&|h| h.edge == e1 && !h.forward)?;
                    let left = pick(&|h| h.edge != e1 && exact.orient(a, b, toward(h)) == Sign::Positive)?;
                    let right = pick(&|h| h.edge != e1 && exact.orient(a, b, toward(h)) == Sign::Negative)?;
                    *rot = vec![to_b, left, to_a, right];
                }
            }
        }
        // next(h): at h's end, the half-edge leaving it just clockwise of twin(h).
        let mut position = vec![0usize; half_edges.len()];
        for rot in &rotation {
            for (i, &h) in rot.iter().enumerate() {
                position[h as usize] = i;
            }
        }
        for h in 0..half_edges.len() {
            let twin = h ^ 1;
            let end = half_edges[twin].origin as usize;
            let rot = &rotation[end];
            let i = position[twin];
            half_edges[h].next = rot[(i + rot.len() - 1) % rot.len()];
        }
        // Faces: the cycles of next.
        let mut face_start = Vec::new();
        for h in 0..half_edges.len() {
            if half_edges[h].face != u32::MAX {
                continue;
            }
            let f = face_start.len() as u32;
            face_start.push(h as u32);
            let mut x = h;
            while half_edges[x].face == u32::MAX {
                half_edges[x].face = f;
                x = half_edges[x].next as usize;
            }
            if x != h {
                return Err(Error::Internal("arrangement: a face cycle does not close".into()));
            }
        }
        let (v, e, f) = (nodes.len() as i64, arc_nodes.len() as i64, face_start.len() as i64);
        if !edges.is_empty() && v - e + f != 2 {
            return Err(Error::Input(format!(
                "arrangement: V − E + F = {} − {} + {} ≠ 2: the edge images are not connected",
                v, e, f
            )));
        }
        let arr = Arrangement {
            nodes,
            half_edges,
            face_start,
            rotation,
            vertex_node,
            crossing_probes,
            n_vertex_nodes,
        };
        Ok(arr)
    }

    /// Number of faces (the unbounded one included).
    pub fn n_faces(&self) -> usize {
        self.face_start.len()
    }

    /// Number of crossing nodes.
    pub fn n_crossings(&self) -> usize {
        self.nodes.len() - self.n_vertex_nodes
    }

    /// The exact area of face `f` (negative for the unbounded face): the shoelace
    /// sum over its nodes. O(|∂f|) exact rationals; for the tests.
    pub fn face_area(&self, exact: &ExactMap, f: u32) -> Rational {
        let mut twice = Rational::zero();
        for h in self.face_cycle(f) {
            let p = self.position(exact, self.half_edges[h as usize].origin);
            let q = self.position(exact, self.half_edges[(h ^ 1) as usize].origin);
            twice += &p[0] * &q[1] - &q[0] * &p[1];
        }
        twice / Rational::from_integer(2.into())
    }

    /// The half-edges round face `f`, in order.
    pub fn face_cycle(&self, f: u32) -> Vec<u32> {
        let start = self.face_start[f as usize];
        let mut out = vec![start];
        let mut h = self.half_edges[start as usize].next;
        while h != start {
            out.push(h);
            h = self.half_edges[h as usize].next;
        }
        out
    }

    /// The face on the right of half-edge `h` (on the left of its twin).
    pub fn right_face(&self, h: u32) -> u32 {
        self.half_edges[(h ^ 1) as usize].face
    }

    /// The exact point of node `n`, unperturbed (the limit of the perturbed one).
    pub fn position(&self, exact: &ExactMap, n: u32) -> [Rational; 2] {
        match self.nodes[n as usize] {
            Node::Vertex(v) => exact.exact(v).clone(),
            Node::Crossing { .. } => limit_of(exact, &self.crossing_probes[n as usize - self.n_vertex_nodes]),
        }
    }

    /// The probe at node `n` itself: a vertex image or a crossing point.
    pub fn node_probe(&self, exact: &ExactMap, n: u32) -> Probe {
        match self.nodes[n as usize] {
            Node::Vertex(v) => Probe::vertex(exact, v),
            Node::Crossing { .. } => self.crossing_probes[n as usize - self.n_vertex_nodes].clone(),
        }
    }

    /// The direction of half-edge `h` with perturbed coordinates.
    pub fn direction(&self, mesh: &BivariateMesh, h: u32) -> SymVec {
        let he = &self.half_edges[h as usize];
        let [a, b] = mesh.complex().edges()[he.edge as usize];
        if he.forward {
            SymVec::from_to(mesh.exact(), a, b)
        } else {
            SymVec::from_to(mesh.exact(), b, a)
        }
    }

    /// A symbolic point just after the start of half-edge `h`, on it.
    pub fn on_half_edge(&self, mesh: &BivariateMesh, h: u32) -> Probe {
        let origin = self.half_edges[h as usize].origin;
        self.node_probe(mesh.exact(), origin).offset(self.direction(mesh, h))
    }

    /// A symbolic point inside the face on the left of half-edge `h`: just after
    /// its start, then just to its left.
    pub fn left_of(&self, mesh: &BivariateMesh, h: u32) -> Probe {
        self.on_half_edge(mesh, h).offset(self.direction(mesh, h).perp_ccw())
    }

    /// The sample probe of face `f`.
    pub fn face_probe(&self, mesh: &BivariateMesh, f: u32) -> Probe {
        self.left_of(mesh, self.face_start[f as usize])
    }
}

/// The order of points `probes[i]` on the image of an edge starting at vertex
/// `a`, each the crossing with the line of `lines[i]`: `P` comes before `Q` iff
/// `P` lies on `a`'s side of `Q`'s line (exact; two crossings of one edge never
/// coincide under simulation of simplicity).
pub fn sort_along(exact: &ExactMap, a: u32, probes: &[&Probe], lines: &[[u32; 2]]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..probes.len()).collect();
    order.sort_by(|&i, &j| {
        let [g, h] = lines[j];
        let s = probes[i].orient(exact, g, h);
        if i == j || s == Sign::Zero {
            Ordering::Equal
        } else if s == exact.orient(g, h, a) {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    });
    order
}

/// The order in which the directions `F(far[i]) − F(v)` turn counterclockwise,
/// starting at `far[0]`: by the half-plane of `far[0]`'s line, then by `orient(v,
/// w₁, w₂)` (exact with simulation of simplicity, never zero for distinct vertices).
pub fn sort_ccw(exact: &ExactMap, v: u32, far: &[u32]) -> Vec<usize> {
    let w0 = far[0];
    let rank = |w: u32| -> u8 {
        if w == w0 {
            0
        } else if exact.orient(v, w0, w) == Sign::Positive {
            1
        } else {
            2
        }
    };
    let mut order: Vec<usize> = (0..far.len()).collect();
    order.sort_by(|&i, &j| {
        let (wi, wj) = (far[i], far[j]);
        rank(wi).cmp(&rank(wj)).then_with(|| {
            if wi == wj {
                Ordering::Equal
            } else if exact.orient(v, wi, wj) == Sign::Positive {
                Ordering::Less
            } else {
                Ordering::Greater
            }
        })
    });
    order
}

/// The unperturbed limit of the crossing of the perturbed images of `ab` and
/// `cd`: `(O(c,d,a)·F(b) − O(c,d,b)·F(a)) / (O(c,d,a) − O(c,d,b))`, exactly when
/// the denominator's constant term is nonzero, else as the ratio of the
/// lowest-order terms (collinear images: the point tends to where the
/// perturbation puts it).
fn crossing_limit(exact: &ExactMap, a: u32, b: u32, c: u32, d: u32) -> [Rational; 2] {
    let o = |p: u32, q: u32, r: u32| {
        let (p, q, r) = (exact.exact(p), exact.exact(q), exact.exact(r));
        (&q[0] - &p[0]) * (&r[1] - &p[1]) - (&q[1] - &p[1]) * (&r[0] - &p[0])
    };
    let (oa, ob) = (o(c, d, a), o(c, d, b));
    let w = &oa - &ob;
    if !w.is_zero() {
        let (pa, pb) = (exact.exact(a), exact.exact(b));
        return [(&oa * &pb[0] - &ob * &pa[0]) / &w, (&oa * &pb[1] - &ob * &pa[1]) / &w];
    }
    let (oa, ob) = (exact.orient_poly(c, d, a), exact.orient_poly(c, d, b));
    let (va, vb) = (exact.vertex(a), exact.vertex(b));
    let w = oa.sub(&ob);
    let x = oa.mul(&vb[0]).sub(&ob.mul(&va[0]));
    let y = oa.mul(&vb[1]).sub(&ob.mul(&va[1]));
    match w.lowest_exponent() {
        Some(e) => {
            let den = w.coefficient(e);
            [x.coefficient(e) / &den, y.coefficient(e) / &den]
        }
        None => exact.exact(a).clone(),
    }
}

/// The unperturbed limit of a probe's base point.
fn limit_of(exact: &ExactMap, p: &Probe) -> [Rational; 2] {
    match p.base() {
        crate::bivariate::exact::Base::Point { x, y, w } => match w.lowest_exponent() {
            Some(e) => {
                let den = w.coefficient(e);
                [x.coefficient(e) / &den, y.coefficient(e) / &den]
            }
            None => [Rational::zero(), Rational::zero()],
        },
        crate::bivariate::exact::Base::Vertex(v) => exact.exact(*v).clone(),
        crate::bivariate::exact::Base::Edge([a, b], t) => {
            let (pa, pb) = (exact.exact(*a), exact.exact(*b));
            let s = Rational::one() - t;
            [&s * &pa[0] + t * &pb[0], &s * &pa[1] + t * &pb[1]]
        }
        crate::bivariate::exact::Base::Crossing([a, b, c, d]) => crossing_limit(exact, *a, *b, *c, *d),
    }
}

