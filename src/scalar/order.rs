//! The total order of vertices used by every sweep: by value, ties broken by
//! vertex index (simulation of simplicity, Edelsbrunner & Mücke 1990). With it
//! the PL function is generic: no two vertices have the same (perturbed) value.

use rayon::prelude::*;

use crate::error::{Error, Result};

/// Vertices sorted by `(value, index)` and the inverse permutation.
#[derive(Clone, Debug)]
pub struct VertexOrder {
    /// `sorted[r]` is the vertex of rank `r` (rank 0 = lowest).
    pub sorted: Vec<u32>,
    /// `rank[v]` is the position of vertex `v` in `sorted`.
    pub rank: Vec<u32>,
}

/// Maps a non-NaN `f64` to a `u64` whose unsigned order is the numeric order;
/// `-0.0` and `0.0` map to the same key so that they tie (and the index decides).
fn key(v: f64) -> u64 {
    let v = if v == 0.0 { 0.0 } else { v };
    let b = v.to_bits();
    if b >> 63 == 1 {
        !b
    } else {
        b | (1 << 63)
    }
}

impl VertexOrder {
    /// Sorts `values`; errors on a NaN (naming the vertex) or on more than
    /// `u32::MAX - 1` vertices. `O(n log n)` work, parallel sort.
    pub fn new(values: &[f64]) -> Result<VertexOrder> {
        if values.len() >= u32::MAX as usize {
            return Err(Error::Input(format!(
                "{} vertices: at most {} are supported",
                values.len(),
                u32::MAX - 1
            )));
        }
        if let Some(i) = values.par_iter().position_first(|v| v.is_nan()) {
            return Err(Error::Input(format!(
                "scalar field: value of vertex {i} is NaN"
            )));
        }
        let mut keyed: Vec<(u64, u32)> = values
            .par_iter()
            .enumerate()
            .map(|(i, &v)| (key(v), i as u32))
            .collect();
        keyed.par_sort_unstable();
        let sorted: Vec<u32> = keyed.into_par_iter().map(|(_, i)| i).collect();
        let mut rank = vec![0u32; values.len()];
        for (r, &v) in sorted.iter().enumerate() {
            rank[v as usize] = r as u32;
        }
        Ok(VertexOrder { sorted, rank })
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.sorted.len()
    }

    /// Whether there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.sorted.is_empty()
    }

    /// Whether `a` is below `b` in the perturbed order.
    #[inline]
    pub fn below(&self, a: u32, b: u32) -> bool {
        self.rank[a as usize] < self.rank[b as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ties_break_by_index_and_signed_zero_ties() {
        let o = VertexOrder::new(&[1.0, -0.0, 0.0, -2.0, 1.0]).unwrap();
        assert_eq!(o.sorted, vec![3, 1, 2, 0, 4]);
        assert_eq!(o.rank, vec![3, 1, 2, 0, 4]);
    }

    #[test]
    fn nan_is_an_error() {
        let e = VertexOrder::new(&[0.0, f64::NAN]).unwrap_err();
        assert!(e.to_string().contains("vertex 1"), "{e}");
    }

    #[test]
    fn infinities_and_negatives_order() {
        let o = VertexOrder::new(&[f64::INFINITY, -1.5, f64::NEG_INFINITY, 3.0]).unwrap();
        assert_eq!(o.sorted, vec![2, 1, 3, 0]);
    }
}
