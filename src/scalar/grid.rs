//! Regular grids with the Freudenthal (Kuhn) triangulation, never materialised.
//!
//! Each cube `[x,x+1]×[y,y+1]×[z,z+1]` is split into the six tetrahedra around its
//! diagonal `(0,0,0)–(1,1,1)`: for every permutation `(i,j,k)` of the axes, the
//! tetrahedron `p, p+e_i, p+e_i+e_j, p+(1,1,1)`. Their edges join `p` to `p + d`
//! for the seven non-zero 0/1 vectors `d`, so a vertex has the 14 neighbours
//! `p ± d` (fewer on the boundary). The sweeps need only those.
//!
//! Vertex `(x, y, z)` has index `x + nx·(y + ny·z)` (x varies fastest), which is
//! also the order of samples in a raw volume file.

use std::path::Path;

use super::graph::Neighbours;
use crate::error::{Error, Result};

/// A grid of `nx × ny × nz` samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Grid {
    /// Samples along x, y, z.
    pub dims: [usize; 3],
}

/// The 7 positive Freudenthal edge directions; the other 7 are their negatives.
const DIRS: [[i64; 3]; 7] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 0],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
];

impl Grid {
    /// A grid; errors when a dimension is 0 or there are `u32::MAX` or more samples.
    pub fn new(nx: usize, ny: usize, nz: usize) -> Result<Grid> {
        let n = nx.checked_mul(ny).and_then(|p| p.checked_mul(nz));
        match n {
            Some(n) if n > 0 && n < u32::MAX as usize => Ok(Grid { dims: [nx, ny, nz] }),
            _ => Err(Error::Input(format!(
                "grid {nx}x{ny}x{nz}: need 1 to {} samples",
                u32::MAX - 1
            ))),
        }
    }

    /// Parses `NXxNYxNZ` (e.g. `64x64x32`).
    pub fn parse(s: &str) -> Result<Grid> {
        let parts: Vec<&str> = s.split(['x', 'X']).collect();
        let bad = || Error::Input(format!("--grid '{s}': expected NXxNYxNZ, e.g. 64x64x64"));
        if parts.len() != 3 {
            return Err(bad());
        }
        let mut d = [0usize; 3];
        for (i, p) in parts.iter().enumerate() {
            d[i] = p.trim().parse().map_err(|_| bad())?;
        }
        Grid::new(d[0], d[1], d[2])
    }

    /// Number of samples.
    pub fn n_vertices(&self) -> usize {
        self.dims[0] * self.dims[1] * self.dims[2]
    }

    /// Index of sample `(x, y, z)`.
    #[inline]
    pub fn index(&self, x: usize, y: usize, z: usize) -> u32 {
        (x + self.dims[0] * (y + self.dims[1] * z)) as u32
    }

    /// Coordinates of sample `v`.
    #[inline]
    pub fn coords(&self, v: u32) -> [usize; 3] {
        let v = v as usize;
        let [nx, ny, _] = self.dims;
        [v % nx, (v / nx) % ny, v / (nx * ny)]
    }

    /// All Freudenthal tetrahedra (6 per cube). Materialises them: for tests,
    /// brute-force oracles and conversion to a mesh, not for the sweeps.
    pub fn tets(&self) -> Vec<[u32; 4]> {
        let [nx, ny, nz] = self.dims;
        let mut out = Vec::with_capacity(
            6 * nx.saturating_sub(1) * ny.saturating_sub(1) * nz.saturating_sub(1),
        );
        let perms = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        for z in 0..nz.saturating_sub(1) {
            for y in 0..ny.saturating_sub(1) {
                for x in 0..nx.saturating_sub(1) {
                    for p in perms {
                        let mut c = [x, y, z];
                        let mut t = [self.index(x, y, z); 4];
                        for (s, &axis) in p.iter().enumerate() {
                            c[axis] += 1;
                            t[s + 1] = self.index(c[0], c[1], c[2]);
                        }
                        out.push(t);
                    }
                }
            }
        }
        out
    }

    /// All Freudenthal edges `[v, v + d]` (7 directions, clipped at the boundary).
    pub fn edges(&self) -> Vec<[u32; 2]> {
        let mut out = Vec::new();
        for v in 0..self.n_vertices() as u32 {
            let [x, y, z] = self.coords(v);
            for d in DIRS {
                let (a, b, c) = (x as i64 + d[0], y as i64 + d[1], z as i64 + d[2]);
                if a < self.dims[0] as i64 && b < self.dims[1] as i64 && c < self.dims[2] as i64 {
                    out.push([v, self.index(a as usize, b as usize, c as usize)]);
                }
            }
        }
        out
    }
}

impl Neighbours for Grid {
    fn n_vertices(&self) -> usize {
        Grid::n_vertices(self)
    }

    fn max_degree(&self) -> Option<usize> {
        Some(14)
    }

    #[inline]
    fn for_each_neighbour<F: FnMut(u32)>(&self, v: u32, mut f: F) {
        let [nx, ny, nz] = self.dims;
        let [x, y, z] = self.coords(v);
        let (sy, sz) = (nx as i64, (nx * ny) as i64);
        // Interior vertices (the vast majority) skip the bounds tests.
        let interior = x > 0 && y > 0 && z > 0 && x + 1 < nx && y + 1 < ny && z + 1 < nz;
        for d in DIRS {
            let off = d[0] + d[1] * sy + d[2] * sz;
            if interior {
                f((v as i64 + off) as u32);
                f((v as i64 - off) as u32);
                continue;
            }
            let (px, py, pz) = (x as i64 + d[0], y as i64 + d[1], z as i64 + d[2]);
            if px < nx as i64 && py < ny as i64 && pz < nz as i64 {
                f((v as i64 + off) as u32);
            }
            let (mx, my, mz) = (x as i64 - d[0], y as i64 - d[1], z as i64 - d[2]);
            if mx >= 0 && my >= 0 && mz >= 0 {
                f((v as i64 - off) as u32);
            }
        }
    }
}

/// Sample type of a raw volume (little-endian).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dtype {
    /// unsigned 8-bit
    U8,
    /// unsigned 16-bit
    U16,
    /// 32-bit IEEE float
    F32,
    /// 64-bit IEEE float
    F64,
}

impl Dtype {
    /// Parses `u8`, `u16`, `f32` or `f64`.
    pub fn parse(s: &str) -> Result<Dtype> {
        match s {
            "u8" => Ok(Dtype::U8),
            "u16" => Ok(Dtype::U16),
            "f32" => Ok(Dtype::F32),
            "f64" => Ok(Dtype::F64),
            _ => Err(Error::Input(format!(
                "--dtype '{s}': expected one of u8, u16, f32, f64"
            ))),
        }
    }

    /// Bytes per sample.
    pub fn size(self) -> usize {
        match self {
            Dtype::U8 => 1,
            Dtype::U16 => 2,
            Dtype::F32 => 4,
            Dtype::F64 => 8,
        }
    }
}

/// Decodes a raw little-endian volume; `file` names it in errors. Errors on a
/// byte count that is not `nx·ny·nz·size` and on NaN or infinite samples (naming the sample).
pub fn parse_raw(bytes: &[u8], grid: Grid, dtype: Dtype, file: &str) -> Result<Vec<f64>> {
    let n = grid.n_vertices();
    let want = n * dtype.size();
    if bytes.len() != want {
        let [nx, ny, nz] = grid.dims;
        return Err(Error::Input(format!(
            "{file}: {} bytes, but a {nx}x{ny}x{nz} grid of {dtype:?} needs {want} bytes",
            bytes.len()
        )));
    }
    let values: Vec<f64> = match dtype {
        Dtype::U8 => bytes.iter().map(|&b| b as f64).collect(),
        Dtype::U16 => bytes
            .chunks_exact(2)
            .map(|c| u16::from_le_bytes([c[0], c[1]]) as f64)
            .collect(),
        Dtype::F32 => bytes
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f64)
            .collect(),
        Dtype::F64 => bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
            .collect(),
    };
    check_samples(&values, grid, file)?;
    Ok(values)
}

/// Refuses NaN and infinite samples of a volume on `grid`, naming the first one
/// and its grid position after `context` (the file, or what holds the values).
/// ±∞ is refused like NaN: sweeps and the contour tree need finite values, and
/// an infinite sample is a corrupt volume, not data.
pub fn check_samples(values: &[f64], grid: Grid, context: &str) -> Result<()> {
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        let [x, y, z] = grid.coords(i as u32);
        let what = if values[i].is_nan() { "NaN" } else { "infinite" };
        return Err(Error::Input(format!(
            "{context}: sample {i} at (x, y, z) = ({x}, {y}, {z}) is {what} (only finite samples are allowed)"
        )));
    }
    Ok(())
}

/// Reads a raw volume file (see [`parse_raw`]).
pub fn read_raw(path: &Path, grid: Grid, dtype: Dtype) -> Result<Vec<f64>> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse_raw(&bytes, grid, dtype, &path.display().to_string())
}

use crate::generate::rng::SplitMix64;

/// A synthetic benchmark volume: `n_gaussians` Gaussian bumps of random centre,
/// width and sign, plus uniform noise of amplitude `noise`, all from `seed`.
/// Values are rounded to `f32` so that the same field can be written as a raw
/// `f32` file and read back bit-identically.
pub fn synthetic_volume(grid: Grid, seed: u64, n_gaussians: usize, noise: f64) -> Vec<f64> {
    use rayon::prelude::*;
    let mut rng = SplitMix64(seed);
    let [nx, ny, nz] = grid.dims;
    let bumps: Vec<[f64; 5]> = (0..n_gaussians)
        .map(|_| {
            let c = [
                rng.next_f64() * nx as f64,
                rng.next_f64() * ny as f64,
                rng.next_f64() * nz as f64,
            ];
            let w = (0.03 + 0.12 * rng.next_f64()) * nx.max(ny).max(nz) as f64;
            let a = if rng.next_u64() & 1 == 0 { 1.0 } else { -0.6 } * (0.5 + rng.next_f64());
            [c[0], c[1], c[2], 1.0 / (2.0 * w * w), a]
        })
        .collect();
    (0..grid.n_vertices())
        .into_par_iter()
        .map(|v| {
            let [x, y, z] = grid.coords(v as u32);
            let mut s = 0.0;
            for b in &bumps {
                let d2 = (x as f64 - b[0]).powi(2)
                    + (y as f64 - b[1]).powi(2)
                    + (z as f64 - b[2]).powi(2);
                s += b[4] * (-d2 * b[3]).exp();
            }
            // Per-sample noise from a hash of (seed, v), so the map is parallel and deterministic.
            let r = SplitMix64(seed ^ (v as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93)).next_f64();
            (s + noise * (r - 0.5)) as f32 as f64
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn neighbours_are_the_edges_of_the_freudenthal_tets() {
        let g = Grid::new(4, 3, 5).unwrap();
        let mut from_tets = BTreeSet::new();
        for t in g.tets() {
            for i in 0..4 {
                for j in i + 1..4 {
                    from_tets.insert((t[i].min(t[j]), t[i].max(t[j])));
                }
            }
        }
        let mut from_nbrs = BTreeSet::new();
        for v in 0..g.n_vertices() as u32 {
            let mut seen = Vec::new();
            g.for_each_neighbour(v, |u| {
                seen.push(u);
                from_nbrs.insert((v.min(u), v.max(u)));
            });
            let n = seen.len();
            seen.sort_unstable();
            seen.dedup();
            assert_eq!(n, seen.len(), "repeated neighbour of {v}");
            assert!(n <= 14);
        }
        assert_eq!(from_tets, from_nbrs);
        let e: BTreeSet<_> = g
            .edges()
            .into_iter()
            .map(|[a, b]| (a.min(b), a.max(b)))
            .collect();
        assert_eq!(e, from_nbrs);
    }

    #[test]
    fn freudenthal_tets_fill_the_cube() {
        // The six tets of one cube are valid and form a 3-ball.
        let g = Grid::new(2, 2, 2).unwrap();
        let cx = crate::mesh::Complex::new(8, g.tets()).unwrap();
        assert_eq!(cx.n_tets(), 6);
        assert!(!cx.is_closed());
    }

    #[test]
    fn raw_size_and_nan_errors() {
        let g = Grid::new(2, 2, 1).unwrap();
        let e = parse_raw(&[0u8; 3], g, Dtype::U8, "v.raw").unwrap_err();
        assert!(e.to_string().contains("needs 4 bytes"), "{e}");
        let mut b = Vec::new();
        for v in [1.0f32, f32::NAN, 0.0, 2.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let e = parse_raw(&b, g, Dtype::F32, "v.raw").unwrap_err();
        assert!(e.to_string().contains("(1, 0, 0) is NaN"), "{e}");
        let mut b = Vec::new();
        for v in [1.0f64, 0.0, f64::NEG_INFINITY, 2.0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        let e = parse_raw(&b, g, Dtype::F64, "v.raw").unwrap_err();
        assert!(e.to_string().contains("sample 2 at (x, y, z) = (0, 1, 0) is infinite"), "{e}");
        let b: Vec<u8> = [258u16, 1, 2, 3]
            .iter()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        assert_eq!(
            parse_raw(&b, g, Dtype::U16, "v").unwrap(),
            vec![258.0, 1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn grid_parse() {
        assert_eq!(Grid::parse("3x4x5").unwrap().dims, [3, 4, 5]);
        assert!(Grid::parse("3x4").is_err());
        assert!(Grid::parse("0x4x4").is_err());
    }
}
