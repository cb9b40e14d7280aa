//! # reebcat
//!
//! Enumerates, certifies and catalogues every local structure a Reeb space of a
//! generic bivariate PL map on a closed 3-manifold can have (thesis Part IV; the
//! specification is THEORY.md, summarised in ARCHITECTURE.md).
//!
//! The pipeline, one module per stage:
//!
//! | stage | module |
//! |---|---|
//! | exact predicates with simulation of simplicity | [`predicates`] |
//! | closed 3-manifold meshes, links, orientation | [`mesh`] |
//! | vertex links: triangulated spheres, canonical codes, automorphisms, generation | [`sphere`] |
//! | range arrangements: dihedral top permutations, sector rule | [`dtp`] |
//! | Jacobi types of the edges at a vertex (Lemma 7.4) | [`jacobi`] |
//! | regular-like DTP expressions (Lemma 7.5) | [`pattern`] |
//! | bivariate PL maps | [`map`] |
//! | mesh file formats | [`io`] |
//! | geometric oracles: fibers, Jacobi sets, outer pairings, fiber surfaces | [`bivariate`] |
//! | mesh and map generators | [`generate`] |
//! | scalar fields: contour trees, branch decompositions, hypersweeps, Reeb graphs | [`scalar`] |
//! | the catalogue: file format, lookup, simplification, verify, pictures | [`catalog`] |
//! | witnesses: small meshes realising catalogue entries, re-verified | [`witness`] |

// Index loops over several parallel arrays (partner arrays, per-vertex tables) read
// more clearly than zipped iterators in this code base.
#![allow(clippy::needless_range_loop)]

pub mod bivariate;
pub mod catalog;
pub mod classify;
pub mod dtp;
pub mod enumerate;
pub mod error;
pub mod fiber;
pub mod generate;
pub mod io;
pub mod jacobi;
pub mod map;
pub mod mesh;
pub mod pairing;
pub mod pattern;
pub mod predicates;
pub mod signature;
pub mod scalar;
pub mod sphere;
pub mod verify;
pub mod witness;

pub use error::{Error, Result};
