//! Brute-force level sets: the oracle the contour tree and Reeb graph are tested
//! against. Independent of the sweeps: it works on the tetrahedra (or triangles)
//! themselves, not on the 1-skeleton.
//!
//! For a value `c` that is no vertex value, the level set `f⁻¹(c)` of a PL
//! function meets each simplex in a connected piece (a point on an edge, a segment
//! in a triangle, a triangle or quad in a tetrahedron). Its components are the
//! classes of crossing edges (one end below `c`, one above) under "lie in a common
//! top simplex". `O(#simplices)` with hashing.

use std::collections::HashMap;

use crate::union_find::UnionFind;

/// Number of components of the level set at `c` of the PL function `values` on
/// the cells `cells` (tetrahedra `[u32; 4]` or triangles `[u32; 3]`).
///
/// `c` must differ from every vertex value (panics otherwise: the oracle is only
/// meaningful at regular values).
pub fn count_components<const K: usize>(cells: &[[u32; K]], values: &[f64], c: f64) -> usize {
    let mut edge_id: HashMap<(u32, u32), u32> = HashMap::new();
    let mut pieces: Vec<Vec<u32>> = Vec::new();
    for cell in cells {
        let mut crossing = Vec::new();
        for i in 0..K {
            for j in i + 1..K {
                let (a, b) = (cell[i], cell[j]);
                let (fa, fb) = (values[a as usize], values[b as usize]);
                assert!(fa != c && fb != c, "level {c} is a vertex value");
                if (fa < c) != (fb < c) {
                    let key = (a.min(b), a.max(b));
                    let next = edge_id.len() as u32;
                    crossing.push(*edge_id.entry(key).or_insert(next));
                }
            }
        }
        pieces.push(crossing);
    }
    let mut uf = UnionFind::new(edge_id.len());
    for p in &pieces {
        for w in p.windows(2) {
            uf.union(w[0], w[1]);
        }
    }
    (0..edge_id.len() as u32)
        .filter(|&e| uf.find(e) == e)
        .count()
}

/// Regular values to probe: the midpoints between consecutive distinct vertex
/// values.
pub fn regular_values(values: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v.windows(2)
        .map(|w| w[0] + (w[1] - w[0]) / 2.0)
        .filter(|&m| !values.contains(&m))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles() {
        // A square split along 0-2, peak at 1 and 3 (two maxima): level 1.5 has two arcs.
        let tris = [[0, 1, 2], [0, 2, 3]];
        let f = [0.0, 2.0, 1.0, 2.0];
        assert_eq!(count_components(&tris, &f, 0.5), 1);
        assert_eq!(count_components(&tris, &f, 1.5), 2);
        assert_eq!(count_components(&tris, &f, 2.5), 0);
        assert_eq!(regular_values(&f), vec![0.5, 1.5]);
    }
}
