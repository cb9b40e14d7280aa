//! Random PL maps: two per-vertex fields `f`, `g`, reproducible from a seed.

use super::rng::{Rng, SplitMix64};
use crate::map::BivariateMap;

/// What kind of random values to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// Integers in `0..=max` (many ties, many degenerate configurations).
    Int { max: u32 },
    /// Uniform floats in `[0, 1)` (generic with probability 1).
    Float,
}

/// Draws `(f, g)` for `n` vertices.
pub fn random_map(n: usize, kind: MapKind, seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Rng::new(seed ^ 0x6d61_705f_7365_6564);
    let mut draw = || match kind {
        MapKind::Int { max } => rng.below(max as usize + 1) as f64,
        MapKind::Float => rng.unit(),
    };
    let f: Vec<f64> = (0..n).map(|_| draw()).collect();
    let g: Vec<f64> = (0..n).map(|_| draw()).collect();
    (f, g)
}

/// A seeded random map with integer values in `0..range` (one [`SplitMix64`]
/// stream), for tests and for `--random-map` on meshes without fields. Small
/// ranges make ties and collinearities common, which exercises simulation of
/// simplicity.
pub fn random_integer_map(n_vertices: usize, seed: u64, range: u64) -> BivariateMap {
    let mut rng = SplitMix64(seed);
    let range = range.max(1);
    let values = (0..n_vertices)
        .map(|_| [(rng.next_u64() % range) as f64, (rng.next_u64() % range) as f64])
        .collect();
    BivariateMap::new(values).expect("integer values are finite")
}
