//! Which tetrahedra may map onto a point of the range: a *loose* multi-level
//! grid of the tetrahedra's image boxes (THEORY §9.3, "the method that scales").
//!
//! One uniform grid cannot serve a smooth map: the images of most tetrahedra
//! are small, but a few are long (`f = x + y·z` stretches the tetrahedra far
//! from the origin), and cells as large as the mean box hand every query
//! thousands of candidates for a fiber of a hundred tetrahedra, while cells as
//! small as the typical box would file each long one under thousands of cells.
//! So level `l` has cells `2^l` times the base cell (a fraction of the median
//! box), and a tetrahedron is filed at the first level where its box is at most
//! [`PER_BOX`] cells wide in each direction. A query
//! looks up its one cell on each level; it gets every tetrahedron whose box
//! contains the point (each cell list covers its cell: cell indices are monotone
//! in the coordinate) and few others, each once.

use std::collections::HashMap;

use crate::bivariate::fiber::BivariateMesh;

/// How many cells of its level a box spans at most, in each direction: the
/// base cell is the median box over this, so a query's candidates are about
/// `(1 + 1/PER_BOX)²` times the boxes containing it, for `(PER_BOX + 1)²` cells
/// per tetrahedron.
const PER_BOX: f64 = 4.0;

pub struct TetGrid {
    x0: f64,
    y0: f64,
    /// The base cell.
    hx: f64,
    hy: f64,
    /// Per level that holds a tetrahedron: `(level, cells)`.
    levels: Vec<(i32, HashMap<(i64, i64), Vec<u32>>)>,
}

impl TetGrid {
    /// The grid of `mesh`'s widened tetrahedron boxes ([`BivariateMesh::tet_box`]).
    pub fn new(mesh: &BivariateMesh) -> TetGrid {
        let n = mesh.complex().n_tets();
        let boxes: Vec<[f64; 4]> = (0..n as u32).map(|t| mesh.tet_box(t)).collect();
        let x0 = boxes.iter().map(|b| b[0]).fold(f64::INFINITY, f64::min);
        let y0 = boxes.iter().map(|b| b[2]).fold(f64::INFINITY, f64::min);
        let median = |lo: usize, hi: usize| {
            let mut w: Vec<f64> = boxes.iter().map(|b| b[hi] - b[lo]).filter(|&w| w > 0.0).collect();
            if w.is_empty() {
                return 1.0;
            }
            let mid = w.len() / 2;
            *w.select_nth_unstable_by(mid, f64::total_cmp).1
        };
        let (hx, hy) = (median(0, 1) / PER_BOX, median(2, 3) / PER_BOX);
        let mut grid = TetGrid { x0, y0, hx, hy, levels: Vec::new() };
        let mut by_level: HashMap<i32, HashMap<(i64, i64), Vec<u32>>> = HashMap::new();
        for (t, b) in boxes.iter().enumerate() {
            let fit = |w: f64, h: f64| if w <= PER_BOX * h { 0 } else { (w / (PER_BOX * h)).log2().ceil() as i32 };
            let mut l = fit(b[1] - b[0], hx).max(fit(b[3] - b[2], hy)).max(0);
            // `log2` rounds: step up until the box is at most one cell wide.
            while b[1] - b[0] > PER_BOX * grid.side(l).0 || b[3] - b[2] > PER_BOX * grid.side(l).1 {
                l += 1;
            }
            let cells = by_level.entry(l).or_default();
            for i in grid.cell(b[0], l, true)..=grid.cell(b[1], l, true) {
                for j in grid.cell(b[2], l, false)..=grid.cell(b[3], l, false) {
                    cells.entry((i, j)).or_default().push(t as u32);
                }
            }
        }
        grid.levels = by_level.into_iter().collect();
        grid.levels.sort_unstable_by_key(|l| l.0);
        grid
    }
    fn side(&self, l: i32) -> (f64, f64) {
        let s = 2f64.powi(l);
        (self.hx * s, self.hy * s)
    }
    fn cell(&self, v: f64, l: i32, x: bool) -> i64 {
        let (v0, h) = if x { (self.x0, self.side(l).0) } else { (self.y0, self.side(l).1) };
        ((v - v0) / h).floor() as i64
    }
    /// Every tetrahedron whose widened box may contain `q`, increasing, once each.
    pub fn candidates(&self, q: [f64; 2]) -> Vec<u32> {
        let mut out: Vec<u32> = Vec::new();
        for (l, cells) in &self.levels {
            if let Some(ts) = cells.get(&(self.cell(q[0], *l, true), self.cell(q[1], *l, false))) {
                out.extend_from_slice(ts);
            }
        }
        out.sort_unstable();
        out
    }
}
