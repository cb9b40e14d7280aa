//! Which neighbourhood: the kind of a singular simplex and its parameters
//! (THEORY §2 edges of type `k`, §3 crossings of types `k ≤ m`, §4 vertices of
//! degree `n`). A [`Site`] is what the catalogue is organised by: bounds contain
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
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Edge,
    Crossing,
    Vertex,
}

impl Kind {
    /// The kind's name in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Edge => "edge",
            Kind::Crossing => "crossing",
            Kind::Vertex => "vertex",
        }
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
}

impl Site {
    /// The crossing of types `a` and `b` in either order.
    pub fn crossing(a: u32, b: u32) -> Site {
        Site::Crossing { k: a.min(b), m: a.max(b) }
    }

    /// The site's kind.
    pub fn kind(&self) -> Kind {
        match self {
            Site::Edge { .. } => Kind::Edge,
            Site::Crossing { .. } => Kind::Crossing,
            Site::Vertex { .. } => Kind::Vertex,
        }
    }

    /// Its parameters: `[k]`, `[k, m]` or `[n]`.
    pub fn params(&self) -> Vec<u32> {
        match *self {
            Site::Edge { k } => vec![k],
            Site::Crossing { k, m } => vec![k, m],
            Site::Vertex { n } => vec![n],
        }
    }
}

impl fmt::Display for Site {
    /// `edge k=2`, `crossing k=2,m=3`, `vertex n=6`, as in the summary table.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Site::Edge { k } => write!(f, "edge k={k}"),
            Site::Crossing { k, m } => write!(f, "crossing k={k},m={m}"),
            Site::Vertex { n } => write!(f, "vertex n={n}"),
        }
    }
}
