//! Scalar-field topology: contour trees, branch decompositions, hypersweeps and
//! Reeb graphs of PL functions (thesis Part II, THEORY §8).
//!
//! The pipeline, one file per concept:
//!
//! | concept | module |
//! |---|---|
//! | total vertex order by simulation of simplicity (value, then index) | [`order`] |
//! | the 1-skeleton a sweep walks: meshes, edge lists | [`graph`] |
//! | regular grids with Freudenthal connectivity, raw volumes | [`grid`] |
//! | join and split trees by union-find sweeps | [`join_split`] |
//! | the contour tree by leaf transfer (Carr–Snoeyink–Axen 2003) | [`contour_tree`] |
//! | subtree measures by a data-parallel sweep (thesis §4.3) | [`hypersweep`] |
//! | branch decomposition and simplification (thesis §4.3.1–4.3.2) | [`branch`] |
//! | Reeb graphs of functions on triangulated surfaces (loops allowed) | [`reeb_graph`] |
//! | brute-force level-set component counts, the oracle of the tests | [`level_set`] |
//!
//! The contour tree only needs the 1-skeleton of the domain and is correct for
//! simply connected domains (a 3-ball, the 3-sphere, any Freudenthal grid); on
//! other domains the level-set graph has loops and is a Reeb graph, which the
//! join/split merge cannot represent.

pub mod branch;
pub mod contour_tree;
pub mod graph;
pub mod grid;
pub mod hypersweep;
pub mod join_split;
pub mod level_set;
pub mod order;
pub mod reeb_graph;

pub use branch::{
    branch_decomposition, w_diameter, Branch, BranchDecomposition, Measure, Simplify,
};
pub use contour_tree::{contour_tree, ContourTree, NodeKind, SuperArc, SuperTree};
pub use graph::{EdgeGraph, Neighbours};
pub use grid::{Dtype, Grid};
pub use hypersweep::{subtree_measures, subtree_measures_naive, Side, SubtreeMeasures};
pub use join_split::{join_tree, merge_trees_of, split_tree, MergeKind, MergeTree};
pub use order::VertexOrder;
pub use reeb_graph::{reeb_graph, reeb_graph_keeping, ReebGraph, ReebNode};

/// Marker for "no vertex / no node / no arc".
pub const NONE: u32 = u32::MAX;
