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

/// The two fields of a molecule-like density at `positions`: `f = ln s` and
/// `g = ln ρ`, where `ρ = Σ wᵢ exp(−|x − aᵢ|² / 2σᵢ²)` is a sum of `atoms`
/// Gaussian atoms and `s = |∇ρ| / ρ^{4/3}` its reduced gradient — the pair of
/// fields of the ethane-diol data of the Reeb-space literature (log reduced
/// gradient against log density), with analytic gradients. The atoms are drawn
/// from `seed`: centres uniform in the middle three fifths of the points'
/// bounding box, weights `1..=8` (hydrogen to oxygen), widths a sixth to a
/// third of the box's smallest side, so that neighbouring atoms' densities
/// overlap (bonds) and a box resolves each atom at every grid size.
///
/// `None` when the positions are empty or some value is not finite (a point
/// where `∇ρ` vanishes exactly in floating point).
pub fn atoms_map(positions: &[[f64; 3]], atoms: usize, seed: u64) -> Option<(Vec<f64>, Vec<f64>)> {
    let first = positions.first()?;
    let (mut lo, mut hi) = (*first, *first);
    for p in positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let side = (0..3).map(|k| hi[k] - lo[k]).fold(f64::INFINITY, f64::min).max(f64::MIN_POSITIVE);
    let mut rng = Rng::new(seed ^ 0x6174_6f6d_735f_6d61);
    let centres: Vec<([f64; 3], f64, f64)> = (0..atoms.max(1))
        .map(|_| {
            let c = [0, 1, 2].map(|k| lo[k] + (0.2 + 0.6 * rng.unit()) * (hi[k] - lo[k]));
            let w = (1 + rng.below(8)) as f64;
            let sigma = side * (1.0 / 6.0 + rng.unit() / 6.0);
            (c, w, 1.0 / (2.0 * sigma * sigma))
        })
        .collect();
    let (mut f, mut g) = (Vec::with_capacity(positions.len()), Vec::with_capacity(positions.len()));
    for p in positions {
        let (mut rho, mut grad) = (0.0, [0.0; 3]);
        for (c, w, a) in &centres {
            let d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
            let e = w * (-a * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])).exp();
            rho += e;
            for k in 0..3 {
                grad[k] -= 2.0 * a * d[k] * e;
            }
        }
        let norm = (grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]).sqrt();
        let (ln_s, ln_rho) = (norm.ln() - 4.0 / 3.0 * rho.ln(), rho.ln());
        if !ln_s.is_finite() || !ln_rho.is_finite() {
            return None;
        }
        f.push(ln_s);
        g.push(ln_rho);
    }
    Some((f, g))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `f = ln s` from the analytic gradient against `s` from central differences of
    /// `ρ = e^g` (floating point: the generator's output, never a predicate).
    #[test]
    fn atoms_map_reduced_gradient_matches_finite_differences() {
        let (h, n) = (1e-4, 5);
        let mut pts = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let p = [i as f64, j as f64, 1.7 + 0.3 * (i + j) as f64 / n as f64];
                pts.push(p);
                for k in 0..3 {
                    for sgn in [1.0, -1.0] {
                        let mut q = p;
                        q[k] += sgn * h;
                        pts.push(q);
                    }
                }
            }
        }
        // Corners fix the bounding box the atoms are placed in, whatever `h`.
        pts.extend([[-1.0, -1.0, 0.0], [n as f64, n as f64, 4.0]]);
        let (f, g) = atoms_map(&pts, 4, 3).unwrap();
        let (f2, g2) = atoms_map(&pts, 4, 3).unwrap();
        assert_eq!((&f, &g), (&f2, &g2), "deterministic in the seed");
        for b in (0..n * n).map(|i| i * 7) {
            let d: Vec<f64> = (0..3).map(|k| (g[b + 1 + 2 * k].exp() - g[b + 2 + 2 * k].exp()) / (2.0 * h)).collect();
            let s = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() / g[b].exp().powf(4.0 / 3.0);
            assert!((s.ln() - f[b]).abs() < 1e-5, "point {b}: {} vs {}", s.ln(), f[b]);
        }
        assert_ne!(atoms_map(&pts, 4, 4).unwrap().0, f, "another seed, other atoms");
    }
}
