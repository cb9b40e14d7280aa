//! The engine's one entry point for consumers: the signature graph of a
//! neighbourhood from its local data and its outer pairing (THEORY §2–§4.5).
//!
//! `classify`, `verify`, `lookup` and `witness` all ask [`predict`]; the
//! enumeration itself runs the same evaluators in its inner loops
//! ([`crate::enumerate`]). The local data are combinatorial only — the link
//! sphere and the DTP, or the edge types — and the outer pairing is a partner
//! array on the exit points in the engine's numbering (vertices: exit triangles
//! in [`StarFiber::exits`] order; edges: exit points in cycle order; crossings:
//! `e1`'s `2k` exit points, then `e2`'s `2m`).

use crate::disk::Disk;
use crate::dtp::Dtp;
use crate::enumerate::crossing_boundary::CrossingEdge;
use crate::enumerate::{boundary_edge, crossing_boundary, edge_boundary, vertex_boundary};
use crate::enumerate::crossing::{counts_direct, crossing_orientable, crossing_signature};
use crate::enumerate::edge::{edge_orientable, edge_signature};
use crate::enumerate::vertex::VertexEvaluator;
use crate::error::{Error, Result};
use crate::fiber::edge::{inner_above, inner_below};
use crate::fiber::star::StarFiber;
use crate::pairing::count_cycles;
use crate::signature::{MarkedSignature, RawSignature};
use crate::site::Site;
use crate::sphere::Sphere;

/// Largest edge type the engine predicts for: Jacobi labels are bytes, and exit
/// points are indexed by bytes (`2k + 2m ≤ 256`).
pub const MAX_TYPE: u32 = 64;

/// What the engine needs to know of a singular simplex besides its outer pairing.
#[derive(Clone, Copy, Debug)]
pub enum LocalData<'a> {
    /// A vertex: its link sphere (labels as the DTP's) and the DTP of its rays.
    Vertex { sphere: &'a Sphere, dtp: &'a Dtp },
    /// An edge of type `k`.
    Edge { k: u32 },
    /// A crossing of `e1` (type `k`) and `e2` (type `m`), in that order.
    Crossing { k: u32, m: u32 },
}

/// The engine's answer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Prediction {
    /// A singular neighbourhood: its signature graph (as computed, not
    /// canonicalised) and whether the outer pairing is orientable.
    Singular { graph: RawSignature, orientable: bool },
    /// No Jacobi region: a regular vertex or a regular edge (`k = 1`).
    Regular,
    /// A crossing whose two singular fibers stay apart (no outer arc joins the
    /// edges, or one edge is definite): no Reeb-space singularity (THEORY §3).
    Separated,
}

impl Prediction {
    /// The graph of a singular neighbourhood.
    pub fn graph(&self) -> Option<&RawSignature> {
        match self {
            Prediction::Singular { graph, .. } => Some(graph),
            _ => None,
        }
    }
}

impl LocalData<'_> {
    /// The neighbourhood's site.
    pub fn site(&self) -> Site {
        match *self {
            LocalData::Vertex { sphere, .. } => Site::Vertex { n: sphere.n() as u32 },
            LocalData::Edge { k } => Site::Edge { k },
            LocalData::Crossing { k, m } => Site::crossing(k, m),
        }
    }
}

/// The signature graph of the neighbourhood with local data `local` and outer
/// pairing `o` (a partner array). An input error when `o` does not fit: wrong
/// length, not a perfect matching, or types beyond [`MAX_TYPE`].
///
/// Complexity: vertices O(n²) for the star fiber plus O(n) per region; edges and
/// crossings O(k + m).
pub fn predict(local: &LocalData, o: &[u8]) -> Result<Prediction> {
    match *local {
        LocalData::Vertex { sphere, dtp } => {
            if dtp.n() != sphere.n() {
                return Err(Error::Input(format!("a DTP on {} symbols for a sphere on {} vertices", dtp.n(), sphere.n())));
            }
            let sf = StarFiber::new(sphere, dtp);
            check_matching(o, sf.n_exits())?;
            let mut ev = VertexEvaluator::new(&sf);
            let orientable = ev.orientable(o);
            Ok(match ev.signature(o) {
                Some(graph) => Prediction::Singular { graph, orientable },
                None => Prediction::Regular,
            })
        }
        LocalData::Edge { k } => {
            check_type(k)?;
            check_matching(o, 2 * k as usize)?;
            let ku = k as usize;
            Ok(match k {
                0 => Prediction::Singular { graph: edge_signature(0, 1, 0), orientable: true },
                1 => Prediction::Regular,
                _ => Prediction::Singular {
                    graph: edge_signature(k as u8, count_cycles(&inner_above(ku), o), count_cycles(&inner_below(ku), o)),
                    orientable: edge_orientable(o),
                },
            })
        }
        LocalData::Crossing { k, m } => {
            check_type(k)?;
            check_matching(o, 2 * (k + m) as usize)?;
            // A definite edge's singular fiber is a point of its own (thesis §7.2).
            if k == 0 || m == 0 {
                return Ok(Prediction::Separated);
            }
            let counts = counts_direct(k as usize, m as usize, o);
            Ok(if counts.connected() {
                Prediction::Singular {
                    graph: crossing_signature(k as u8, m as u8, &counts),
                    orientable: crossing_orientable(k as usize, o),
                }
            } else {
                Prediction::Separated
            })
        }
    }
}

fn check_type(k: u32) -> Result<()> {
    if k > MAX_TYPE {
        return Err(Error::Input(format!("edge type {k} is beyond what the engine predicts (at most {MAX_TYPE})")));
    }
    Ok(())
}

/// `o` is a perfect matching (a fixed-point-free involution) on `points` points.
fn check_matching(o: &[u8], points: usize) -> Result<()> {
    if o.len() != points {
        return Err(Error::Input(format!("an outer pairing of {} points where the neighbourhood has {points} exit points", o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= points || y as usize == x || o[y as usize] as usize != x {
            return Err(Error::Input(format!("the outer pairing is no perfect matching at point {x}")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_worked_k2_example_of_theory_2() {
        // O = {(1,2),(3,4)} (0-based 0-1, 2-3): two sheets above, one below, orientable.
        let p = predict(&LocalData::Edge { k: 2 }, &[1, 0, 3, 2]).unwrap();
        assert_eq!(p.graph().unwrap().sheets(), vec![2, 1, 1, 1]);
        assert_eq!(p, Prediction::Singular { graph: p.graph().unwrap().clone(), orientable: true });
        // O = {(1,3),(2,4)}: one and one, non-orientable.
        let p = predict(&LocalData::Edge { k: 2 }, &[2, 3, 0, 1]).unwrap();
        assert!(matches!(p, Prediction::Singular { orientable: false, .. }));
        assert_eq!(predict(&LocalData::Edge { k: 1 }, &[1, 0]).unwrap(), Prediction::Regular);
    }

    #[test]
    fn pairings_that_do_not_fit_are_input_errors() {
        assert!(predict(&LocalData::Edge { k: 2 }, &[1, 0]).is_err());
        assert!(predict(&LocalData::Edge { k: 2 }, &[1, 0, 2, 3]).is_err());
        assert!(predict(&LocalData::Edge { k: 200 }, &[]).is_err());
        // Two edges whose exit points pair only among themselves stay apart.
        assert_eq!(predict(&LocalData::Crossing { k: 2, m: 2 }, &[1, 0, 3, 2, 5, 4, 7, 6]).unwrap(), Prediction::Separated);
        assert_eq!(predict(&LocalData::Crossing { k: 0, m: 2 }, &[1, 0, 3, 2]).unwrap(), Prediction::Separated);
    }
}

/// The local data of a neighbourhood on a mesh with boundary (proofs/boundary.md):
/// the closed kinds, whose outer fiber may reach `∂M`, and the simplices of `∂M`.
#[derive(Clone, Copy, Debug)]
pub enum MarkedLocal<'a> {
    /// An interior vertex: its link sphere and DTP.
    Vertex { sphere: &'a Sphere, dtp: &'a Dtp },
    /// A vertex of `∂M`: its link disk and DTP (Lemma B9).
    BoundaryVertex { disk: &'a Disk, dtp: &'a Dtp },
    /// An interior edge of type `k` (Lemma B2).
    Edge { k: u32 },
    /// An edge of `∂M` with `j` exit points, `v_0` above iff `first_above` (Lemma B7).
    BoundaryEdge { j: u32, first_above: bool },
    /// A crossing of `e1` and `e2`, each interior or in `∂M` (Lemmas B6, B11).
    Crossing { e1: CrossingEdge, e2: CrossingEdge },
}

/// The engine's answer with circle/arc marks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MarkedPrediction {
    /// A singular neighbourhood: its marked graph (not canonicalised) and whether
    /// the partial pairing is orientable (only exit–exit pairs count, Lemma B3).
    Singular { graph: MarkedSignature, orientable: bool },
    /// No Jacobi region.
    Regular,
    /// A crossing whose singular fibers stay apart (Lemma B6 (3)).
    Separated,
}

impl MarkedPrediction {
    /// The marked graph of a singular neighbourhood.
    pub fn graph(&self) -> Option<&MarkedSignature> {
        match self {
            MarkedPrediction::Singular { graph, .. } => Some(graph),
            _ => None,
        }
    }
}

/// The marked signature graph of the neighbourhood with local data `local` and
/// outer *partial* pairing `o` (a partner array, a point sent to `∂M` its own
/// partner; Lemma B1). On a closed mesh's data with a perfect `o` the graph is
/// [`predict`]'s with every node a circle. An input error when `o` does not fit.
///
/// Complexity: as [`predict`].
pub fn predict_marked(local: &MarkedLocal, o: &[u8]) -> Result<MarkedPrediction> {
    let singular = |graph: Option<MarkedSignature>, orientable: bool| match graph {
        Some(graph) => MarkedPrediction::Singular { graph, orientable },
        None => MarkedPrediction::Regular,
    };
    match *local {
        MarkedLocal::Vertex { sphere, dtp } => {
            if dtp.n() != sphere.n() {
                return Err(Error::Input(format!("a DTP on {} symbols for a sphere on {} vertices", dtp.n(), sphere.n())));
            }
            let sf = StarFiber::new(sphere, dtp);
            Ok(singular(vertex_boundary::signature(&sf, o)?, vertex_boundary::orientable(&sf, o)))
        }
        MarkedLocal::BoundaryVertex { disk, dtp } => {
            if dtp.n() != disk.n() {
                return Err(Error::Input(format!("a DTP on {} symbols for a disk on {} vertices", dtp.n(), disk.n())));
            }
            let sf = StarFiber::for_disk(disk, dtp);
            Ok(singular(vertex_boundary::signature(&sf, o)?, vertex_boundary::orientable(&sf, o)))
        }
        MarkedLocal::Edge { k } => {
            check_type(k)?;
            match k {
                // A definite edge has no exit points: a circle born, as on a closed mesh.
                0 => {
                    edge_boundary::check_partial_pairing(0, o)?;
                    let graph = MarkedSignature::circles(crate::enumerate::edge::edge_signature(0, 1, 0));
                    Ok(MarkedPrediction::Singular { graph, orientable: true })
                }
                1 => {
                    edge_boundary::check_partial_pairing(1, o)?;
                    Ok(MarkedPrediction::Regular)
                }
                _ => {
                    let e = edge_boundary::evaluate(k as usize, o)?;
                    Ok(MarkedPrediction::Singular {
                        graph: edge_boundary::signature(k as u8, &e),
                        orientable: edge_boundary::orientable(o),
                    })
                }
            }
        }
        MarkedLocal::BoundaryEdge { j, first_above } => {
            let e = boundary_edge::evaluate(j as usize, first_above, o)?;
            Ok(singular(boundary_edge::signature(j as usize, &e), boundary_edge::orientable(o)))
        }
        MarkedLocal::Crossing { e1, e2 } => {
            if crossing_separated_by_edges(e1, e2)? {
                check_partial(o, e1.exits() + e2.exits())?;
                return Ok(MarkedPrediction::Separated);
            }
            let c = crossing_boundary::evaluate_edges(e1, e2, o)?;
            if !c.connected() {
                return Ok(MarkedPrediction::Separated);
            }
            Ok(MarkedPrediction::Singular {
                graph: crossing_boundary::signature(e1.label(), e2.label(), &c),
                orientable: crossing_boundary::orientable_split(e1.exits(), o),
            })
        }
    }
}

/// Whether the crossing of edges `e1`, `e2` (at least one in `∂M`, or marked) is
/// [`MarkedPrediction::Separated`] whatever its outer pairing: an edge without
/// exit points has a point as singular fiber, apart from the other's (Lemma
/// B11). Errors on edge types beyond the engine, as [`predict_marked`] does; so
/// `classify` need not walk the outer pairing of such a crossing.
pub fn crossing_separated_by_edges(e1: CrossingEdge, e2: CrossingEdge) -> Result<bool> {
    for e in [e1, e2] {
        match e {
            CrossingEdge::Interior { k } => check_type(k)?,
            CrossingEdge::Boundary { j, .. } if j as usize > boundary_edge::MAX_J => {
                return Err(Error::Input(format!("boundary edge type {j} is beyond what the engine predicts")))
            }
            CrossingEdge::Boundary { .. } => {}
        }
    }
    Ok(!e1.has_exits() || !e2.has_exits())
}

/// `o` is a partial pairing (an involution) on `points` points.
fn check_partial(o: &[u8], points: usize) -> Result<()> {
    if o.len() != points {
        return Err(Error::Input(format!("an outer pairing of {} points where the neighbourhood has {points} exit points", o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= points || o[y as usize] as usize != x {
            return Err(Error::Input(format!("the outer pairing is no involution at point {x}")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod marked_tests {
    use super::*;

    #[test]
    fn closed_data_with_perfect_pairings_give_predict_with_circles() {
        for k in 0..5u32 {
            crate::pairing::for_each_matching(2 * k as usize, |o| {
                let plain = predict(&LocalData::Edge { k }, o).unwrap();
                let marked = predict_marked(&MarkedLocal::Edge { k }, o).unwrap();
                match (plain, marked) {
                    (Prediction::Singular { graph, orientable }, MarkedPrediction::Singular { graph: g, orientable: o2 }) => {
                        assert_eq!(graph.canonical(), g.graph.canonical());
                        assert!(!g.has_arcs());
                        assert_eq!(orientable, o2);
                    }
                    (Prediction::Regular, MarkedPrediction::Regular) => {}
                    (p, q) => panic!("k={k} {o:?}: {p:?} vs {q:?}"),
                }
            });
        }
        for (k, m) in [(2u32, 2u32), (2, 3)] {
            let (e1, e2) = (CrossingEdge::Interior { k }, CrossingEdge::Interior { k: m });
            crate::pairing::for_each_matching(2 * (k + m) as usize, |o| {
                let plain = predict(&LocalData::Crossing { k, m }, o).unwrap();
                let marked = predict_marked(&MarkedLocal::Crossing { e1, e2 }, o).unwrap();
                match (plain, marked) {
                    (Prediction::Singular { graph, orientable }, MarkedPrediction::Singular { graph: g, orientable: o2 }) => {
                        assert_eq!(graph.canonical(), g.graph.canonical());
                        assert_eq!(orientable, o2);
                    }
                    (Prediction::Separated, MarkedPrediction::Separated) => {}
                    (p, q) => panic!("({k},{m}) {o:?}: {p:?} vs {q:?}"),
                }
            });
        }
    }

    #[test]
    fn boundary_data_that_does_not_fit_is_an_input_error() {
        assert!(predict_marked(&MarkedLocal::BoundaryEdge { j: 2, first_above: true }, &[0]).is_err());
        assert!(predict_marked(&MarkedLocal::BoundaryEdge { j: 2, first_above: true }, &[1, 1]).is_err());
        assert_eq!(
            predict_marked(&MarkedLocal::BoundaryEdge { j: 1, first_above: true }, &[0]).unwrap(),
            MarkedPrediction::Regular
        );
        let fold = CrossingEdge::Boundary { j: 0, first_above: true };
        let e = CrossingEdge::Interior { k: 2 };
        assert_eq!(predict_marked(&MarkedLocal::Crossing { e1: e, e2: fold }, &[0, 1, 2, 3]).unwrap(), MarkedPrediction::Separated);
    }
}
