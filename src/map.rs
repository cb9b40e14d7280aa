//! Bivariate PL maps `F = (f, g)`: a point of the range plane per vertex, extended
//! linearly over each simplex (THEORY §1).

pub mod genericity;

pub use genericity::{genericity_report, GenericityReport, Violations};

use crate::error::{Error, Result};
use crate::predicates::{orient2d_sos, Point, Sign};

/// Per-vertex values of a bivariate PL map. Values are finite `f64`; all
/// predicates on them are exact, with ties broken by simulation of simplicity.
#[derive(Clone, Debug, PartialEq)]
pub struct BivariateMap {
    values: Vec<Point>,
}

impl BivariateMap {
    /// Builds a map, rejecting NaN and infinite values (naming the vertex).
    pub fn new(values: Vec<Point>) -> Result<BivariateMap> {
        for (v, p) in values.iter().enumerate() {
            if !p[0].is_finite() || !p[1].is_finite() {
                return Err(Error::Input(format!("vertex {v} has a non-finite value ({}, {})", p[0], p[1])));
            }
        }
        Ok(BivariateMap { values })
    }

    /// Builds a map from two scalar fields `f` and `g`.
    pub fn from_fields(f: &[f64], g: &[f64]) -> Result<BivariateMap> {
        if f.len() != g.len() {
            return Err(Error::Input(format!("fields have different lengths {} and {}", f.len(), g.len())));
        }
        BivariateMap::new(f.iter().zip(g).map(|(&a, &b)| [a, b]).collect())
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.values.len()
    }
    /// Whether there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    /// The image of vertex `v`.
    pub fn value(&self, v: u32) -> Point {
        self.values[v as usize]
    }
    /// All images.
    pub fn values(&self) -> &[Point] {
        &self.values
    }
    /// SoS orientation of the images of `a, b, c` (never zero for distinct vertices).
    pub fn orient(&self, a: u32, b: u32, c: u32) -> Sign {
        orient2d_sos(&self.values, a, b, c)
    }
}
