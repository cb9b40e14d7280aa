//! Local fibers: the fiber of `F` inside the star of a singular simplex, per
//! region of the walk (thesis chapter 7, THEORY §2, §4.4–4.5).
//!
//! * [`edge`]: inner pairings of an edge's exit points (pair swap, Lemma 7.3).
//! * [`boundary_edge`]: the inner arcs of an edge lying in `∂M`, whose link is a
//!   path (proofs/boundary.md, Lemma B7).
//! * [`star`]: the combinatorial fiber of a vertex star `C * L` at every walk
//!   direction, tracked with union-find, reduced to what the outer pairing acts on.
//! * [`coder`]: the same fiber's byte code computed on the star's tetrahedra with
//!   bit sets, the enumeration's per-orbit step.

pub mod boundary_edge;
pub mod coder;
pub mod edge;
pub mod star;
