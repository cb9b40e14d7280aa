//! # reebcat
//!
//! Enumerates, certifies and catalogues every local structure a Reeb space of a
//! generic bivariate PL map on a closed 3-manifold can have (thesis Part IV; the
//! specification is `docs/THEORY.md`, summarised in ARCHITECTURE.md).
//! Doc comments cite it as "THEORY §x.y" and the thesis — P. Hristov, *Hypersweeps,
//! Convective Clouds and Reeb Spaces*, PhD thesis, University of Leeds, 2022 — by its
//! lemma, section and figure numbers.
//!
//! The pipeline, one module per stage:
//!
//! | stage | module |
//! |---|---|
//! | exact predicates with simulation of simplicity | [`predicates`] |
//! | closed 3-manifold meshes, links, orientation | [`mesh`] |
//! | vertex links: triangulated spheres, canonical codes, automorphisms, generation | [`sphere`] |
//! | range arrangements: dihedral top permutations, sector rule | [`dtp`] |
//! | boundary-vertex links: triangulated disks, canonical codes, automorphisms, generation | [`disk`] |
//! | Jacobi types of the edges at a vertex (Lemma 7.4) | [`jacobi`] |
//! | regular-like DTP expressions (Lemma 7.5) | [`pattern`] |
//! | bivariate PL maps | [`map`] |
//! | mesh file formats | [`io`] |
//! | geometric oracles: fibers, Jacobi sets, outer pairings, fiber surfaces | [`bivariate`] |
//! | mesh and map generators | [`generate`] |
//! | union-find: fiber tracking and every sweep | [`union_find`] |
//! | scalar fields: contour trees, branch decompositions, hypersweeps, Reeb graphs | [`scalar`] |
//! | which neighbourhood: kinds and parameters | [`site`] |
//! | the engine's entry point: signature from local data and outer pairing | [`predict`] |
//! | the catalogue: file format, lookup, simplification, verify, pictures | [`catalog`] |
//! | graphs for other tools (DOT through petgraph) | [`export`] |
//! | witnesses: small meshes realising catalogue entries, re-verified | [`witness`] |

// Index loops over several parallel arrays (partner arrays, per-vertex tables) read
// more clearly than zipped iterators in this code base.
#![allow(clippy::needless_range_loop)]

pub mod bivariate;
pub mod cancel;
pub mod catalog;
pub mod classify;
pub mod disk;
pub mod dtp;
pub mod enumerate;
pub mod error;
pub mod export;
pub mod fiber;
pub mod generate;
pub mod io;
pub mod jacobi;
pub mod map;
pub mod mesh;
pub mod pairing;
pub mod pattern;
pub mod predicates;
pub mod predict;
pub mod reeb_space;
pub mod signature;
pub mod site;
pub mod scalar;
pub mod sphere;
pub mod union_find;
pub mod verify;
pub mod witness;

pub use error::{Error, Result};
