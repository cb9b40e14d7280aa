//! Which neighbourhood: the kind of a singular simplex and its parameters
//! (THEORY §2 edges of type `k`, §3 crossings of types `k ≤ m`, §4 vertices of
//! degree `n`; §9.1 and proofs/boundary.md: interior edges and crossings whose
//! outer fiber reaches `∂M`). A [`Site`] is what the catalogue is organised by: bounds contain
//! sites ([`crate::catalog::Bounds::contains`]), entries have one
//! ([`crate::catalog::Entry::site`]), the catalogue index looks classes up per
//! site, and the engine ([`crate::predict`]) predicts for one.
//!
//! Adding a neighbourhood kind starts here: a variant, its [`Kind`], its
//! parameters, and its rule in `Bounds::contains` (ARCHITECTURE.md).

use std::fmt;

use serde::{Deserialize, Serialize};

/// Kind of neighbourhood, as named in the catalogue file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Edge,
    Crossing,
    Vertex,
    /// An interior edge whose outer fiber reaches `∂M` (a partial outer pairing;
    /// proofs/boundary.md, Lemma B2, Theorem B5). Declared after the closed kinds,
    /// so the binary form's variant numbers and the entry order of closed
    /// catalogues do not change.
    EdgeBoundary,
    /// An interior crossing whose outer fiber reaches `∂M` (Lemma B6).
    CrossingBoundary,
    /// An interior vertex whose outer fiber reaches `∂M` (Lemma B10).
    VertexBoundary,
    /// A vertex of `∂M` (a disk link; Lemma B9).
    BoundaryVertex,
    /// A Jacobi edge of `∂M` (Lemma B7).
    BoundaryEdge,
    /// A crossing with an edge of `∂M` (Lemma B11).
    BoundaryCrossing,
}

impl Kind {
    /// The kind's name in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Edge => "edge",
            Kind::Crossing => "crossing",
            Kind::Vertex => "vertex",
            Kind::EdgeBoundary => "edge_boundary",
            Kind::CrossingBoundary => "crossing_boundary",
            Kind::VertexBoundary => "vertex_boundary",
            Kind::BoundaryVertex => "boundary_vertex",
            Kind::BoundaryEdge => "boundary_edge",
            Kind::BoundaryCrossing => "boundary_crossing",
        }
    }

    /// Whether entries of this kind are keyed by a marked signature graph
    /// (circle/arc marks, proofs/boundary.md, Decided (a)).
    pub fn is_marked(self) -> bool {
        !matches!(self, Kind::Edge | Kind::Crossing | Kind::Vertex)
    }
}

/// A kind with its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Site {
    /// A Jacobi edge of type `k` (0 definite, `k ≥ 2` indefinite).
    Edge { k: u32 },
    /// A crossing of the images of Jacobi edges of types `k ≤ m`.
    Crossing { k: u32, m: u32 },
    /// A vertex of degree `n` with a Jacobi central edge.
    Vertex { n: u32 },
    /// An interior Jacobi edge of type `k` whose outer fiber reaches `∂M`.
    EdgeBoundary { k: u32 },
    /// An interior crossing of types `k ≤ m` whose outer fiber reaches `∂M`.
    CrossingBoundary { k: u32, m: u32 },
    /// An interior vertex of degree `n` whose outer fiber reaches `∂M`.
    VertexBoundary { n: u32 },
    /// A vertex of `∂M` of degree `n` with a Jacobi central edge.
    BoundaryVertex { n: u32 },
    /// A Jacobi edge of `∂M` of type `j` (`j ≠ 1` side changes along its link path).
    BoundaryEdge { j: u32 },
    /// A crossing of edges with Jacobi labels `a ≤ b` (an interior type `k`, or
    /// [`crate::jacobi::boundary_label`]`(j)` for an edge of `∂M`; at least one).
    BoundaryCrossing { a: u32, b: u32 },
}

impl Site {
    /// The crossing of types `a` and `b` in either order.
    pub fn crossing(a: u32, b: u32) -> Site {
        Site::Crossing { k: a.min(b), m: a.max(b) }
    }

    /// The boundary-reaching crossing of types `a` and `b` in either order.
    pub fn crossing_boundary(a: u32, b: u32) -> Site {
        Site::CrossingBoundary { k: a.min(b), m: a.max(b) }
    }

    /// The site's kind.
    pub fn kind(&self) -> Kind {
        match self {
            Site::Edge { .. } => Kind::Edge,
            Site::Crossing { .. } => Kind::Crossing,
            Site::Vertex { .. } => Kind::Vertex,
            Site::EdgeBoundary { .. } => Kind::EdgeBoundary,
            Site::CrossingBoundary { .. } => Kind::CrossingBoundary,
            Site::VertexBoundary { .. } => Kind::VertexBoundary,
            Site::BoundaryVertex { .. } => Kind::BoundaryVertex,
            Site::BoundaryEdge { .. } => Kind::BoundaryEdge,
            Site::BoundaryCrossing { .. } => Kind::BoundaryCrossing,
        }
    }

    /// The site of `kind` with [`Site::params`] `params` (`None` for the wrong
    /// number of parameters).
    pub fn from_parts(kind: Kind, params: &[u32]) -> Option<Site> {
        Some(match (kind, params) {
            (Kind::Edge, &[k]) => Site::Edge { k },
            (Kind::EdgeBoundary, &[k]) => Site::EdgeBoundary { k },
            (Kind::Crossing, &[k, m]) => Site::Crossing { k, m },
            (Kind::CrossingBoundary, &[k, m]) => Site::CrossingBoundary { k, m },
            (Kind::Vertex, &[n]) => Site::Vertex { n },
            (Kind::VertexBoundary, &[n]) => Site::VertexBoundary { n },
            (Kind::BoundaryVertex, &[n]) => Site::BoundaryVertex { n },
            (Kind::BoundaryEdge, &[j]) => Site::BoundaryEdge { j },
            (Kind::BoundaryCrossing, &[a, b]) => Site::BoundaryCrossing { a, b },
            _ => return None,
        })
    }

    /// Its parameters: `[k]`, `[k, m]` or `[n]`.
    pub fn params(&self) -> Vec<u32> {
        match *self {
            Site::Edge { k } | Site::EdgeBoundary { k } => vec![k],
            Site::Crossing { k, m } | Site::CrossingBoundary { k, m } => vec![k, m],
            Site::Vertex { n } | Site::VertexBoundary { n } | Site::BoundaryVertex { n } => vec![n],
            Site::BoundaryEdge { j } => vec![j],
            Site::BoundaryCrossing { a, b } => vec![a, b],
        }
    }
}

impl fmt::Display for Site {
    /// `edge k=2`, `crossing k=2,m=3`, `vertex n=6`, `edge_boundary k=2`,
    /// `crossing_boundary k=2,m=3`, as in the summary table.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Site::Edge { k } => write!(f, "edge k={k}"),
            Site::Crossing { k, m } => write!(f, "crossing k={k},m={m}"),
            Site::Vertex { n } => write!(f, "vertex n={n}"),
            Site::EdgeBoundary { k } => write!(f, "edge_boundary k={k}"),
            Site::CrossingBoundary { k, m } => write!(f, "crossing_boundary k={k},m={m}"),
            Site::VertexBoundary { n } => write!(f, "vertex_boundary n={n}"),
            Site::BoundaryVertex { n } => write!(f, "boundary_vertex n={n}"),
            Site::BoundaryEdge { j } => write!(f, "boundary_edge j={j}"),
            Site::BoundaryCrossing { a, b } => write!(
                f,
                "boundary_crossing {},{}",
                crate::jacobi::label_text(a as u8),
                crate::jacobi::label_text(b as u8)
            ),
        }
    }
}
