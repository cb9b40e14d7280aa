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

use crate::dtp::Dtp;
use crate::enumerate::crossing::{counts_direct, crossing_orientable, crossing_signature};
use crate::enumerate::edge::{edge_orientable, edge_signature};
use crate::enumerate::vertex::VertexEvaluator;
use crate::error::{Error, Result};
use crate::fiber::edge::{inner_above, inner_below};
use crate::fiber::star::StarFiber;
use crate::pairing::count_cycles;
use crate::signature::RawSignature;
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
