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
//! | vertex links: triangulated spheres | [`sphere`] |
//! | range arrangements: dihedral top permutations, sector rule | [`dtp`] |
//! | bivariate PL maps | [`map`] |
//! | mesh file formats | [`io`] |
//! | scalar fields: contour trees, branch decompositions, hypersweeps, Reeb graphs | [`scalar`] |

pub mod dtp;
pub mod error;
pub mod io;
pub mod map;
pub mod mesh;
pub mod predicates;
pub mod scalar;
pub mod sphere;

pub use error::{Error, Result};
