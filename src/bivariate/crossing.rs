//! Crossings of the images of Jacobi edges (THEORY §3, thesis §8.1.3).
//!
//! Two edge images cross when their (perturbed) segments intersect in a point
//! that is not a shared endpoint: [`crate::predicates::segments_cross_sos`], exact
//! with simulation of simplicity. Candidates come from a uniform grid over the
//! edges' bounding boxes with cells about the size of an average box, so the
//! cost is output-sensitive rather than quadratic.
//! Pairs of opposite edges of one tetrahedron (`ab`, `cd` of `abcd`) are included:
//! their stars share that tetrahedron, which joins the two singular fibers
//! directly (the **[check]** of THEORY §3).
//!
//! Complexity: O(J + C + Σ_cells m_c²) for J edges, C crossings and m_c edges per
//! grid cell; with cells the size of a typical edge image this is O(J + C) for
//! evenly spread images.

use std::collections::HashMap;

use super::fiber::BivariateMesh;
use crate::cancel::Cancel;
use crate::error::Result;
use crate::predicates::{segments_cross_sos, Point};

/// A crossing of the images of edges `e1 < e2`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Crossing {
    pub e1: u32,
    pub e2: u32,
    /// Whether the two edges are opposite edges of one tetrahedron (this one).
    pub shared_tet: Option<u32>,
}

/// The tetrahedron containing both edges, if any (then they are opposite in it).
pub fn shared_tet(mesh: &BivariateMesh, e1: u32, e2: u32) -> Option<u32> {
    let cx = mesh.complex();
    let [c, d] = cx.edges()[e2 as usize];
    cx.edge_tets(e1 as usize).iter().copied().find(|&t| {
        let tet = cx.tets()[t as usize];
        tet.contains(&c) && tet.contains(&d)
    })
}

/// The crossing of the images of edges `e1` and `e2` (in either order), if they
/// cross: the exact test of the search, for one pair (`classify`'s estimate
/// tests a random sample of pairs with it).
pub fn crossing_of(mesh: &BivariateMesh, e1: u32, e2: u32) -> Option<Crossing> {
    let (e1, e2) = (e1.min(e2), e1.max(e2));
    edges_cross(mesh, e1, e2).then(|| Crossing { e1, e2, shared_tet: shared_tet(mesh, e1, e2) })
}

fn edges_cross(mesh: &BivariateMesh, e1: u32, e2: u32) -> bool {
    let cx = mesh.complex();
    let [a, b] = cx.edges()[e1 as usize];
    let [c, d] = cx.edges()[e2 as usize];
    segments_cross_sos(mesh.values(), a, b, c, d)
}

/// All crossings among the images of `edges`, sorted.
///
/// The grid's cells are about as large as an average edge image's bounding box
/// (but at most about `4·len` cells), so a typical edge meets O(1) cells. Each
/// pair is tested only in the cell holding the lower-left corner of the
/// intersection of the two boxes (a cell both boxes meet), so no set of seen
/// pairs is kept; the cells are processed in parallel (rayon).
pub fn crossings(mesh: &BivariateMesh, edges: &[u32]) -> Vec<Crossing> {
    crossings_where(mesh, edges, &|_, _| true)
}

/// The crossings among the images of `edges` of the pairs `(e1, e2)` that
/// `wanted` accepts (asked before the exact test), sorted: e.g. the crossings of
/// a few edges with all others, with the same grid as [`crossings`].
pub fn crossings_where(mesh: &BivariateMesh, edges: &[u32], wanted: &(dyn Fn(u32, u32) -> bool + Sync)) -> Vec<Crossing> {
    search(&BoxGrid::new(mesh, edges), wanted, Cancel::never())
}

/// [`crossings_where`], stopping with [`Error::Cancelled`] once `cancel` is set
/// (polled per row of a grid cell).
pub fn crossings_cancellable(
    mesh: &BivariateMesh,
    edges: &[u32],
    wanted: &(dyn Fn(u32, u32) -> bool + Sync),
    cancel: &Cancel,
) -> Result<Vec<Crossing>> {
    let out = search(&BoxGrid::new(mesh, edges), wanted, cancel);
    cancel.check()?;
    Ok(out)
}

/// Every crossing of the grid's edges that `wanted` accepts, sorted; once `cancel`
/// is set the remaining work is skipped.
fn search(grid: &BoxGrid, wanted: &(dyn Fn(u32, u32) -> bool + Sync), cancel: &Cancel) -> Vec<Crossing> {
    use rayon::prelude::*;
    let mut out: Vec<Crossing> = grid
        .units()
        .into_par_iter()
        .flat_map_iter(|u| {
            let mut found = Vec::new();
            grid.visit(&u, wanted, cancel, &mut |c| found.push(c));
            found
        })
        .collect();
    out.sort_unstable();
    out
}

/// A share of a [`BoxGrid`]'s work: the pairs of cell `cell` whose first edge is
/// one of its edges `rows` (in the cell's order), at most about
/// [`BoxGrid::UNIT_PAIRS`] of them, so that a crowded cell is split among threads.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unit {
    pub cell: usize,
    pub rows: std::ops::Range<usize>,
}

/// The uniform grid of the edge images' bounding boxes behind [`crossings`]:
/// every crossing of two of its edges is found in exactly one cell, so a caller
/// may stream them a [`Unit`] of work at a time without holding the list
/// ([`BoxGrid::visit`]: `classify` walks each as it is found; a random map on a
/// 25³ box has about 3·10⁸ crossings, and its long edge images crowd a few cells
/// with 10⁸ pairs each).
pub struct BoxGrid<'a> {
    mesh: &'a BivariateMesh<'a>,
    edges: &'a [u32],
    boxes: Vec<[f64; 4]>,
    origin: [f64; 2],
    step: [f64; 2],
    max: [i64; 2],
    cells: Vec<((i64, i64), Vec<usize>)>,
}

impl<'a> BoxGrid<'a> {
    /// The grid of the images of `edges` (see [`crossings`] for its cell size).
    pub fn new(mesh: &'a BivariateMesh<'a>, edges: &'a [u32]) -> BoxGrid<'a> {
        let cx = mesh.complex();
        let vals = mesh.values();
        let bbox = |e: u32| -> [f64; 4] {
            let [a, b] = cx.edges()[e as usize];
            let (p, q): (Point, Point) = (vals[a as usize], vals[b as usize]);
            [p[0].min(q[0]), p[0].max(q[0]), p[1].min(q[1]), p[1].max(q[1])]
        };
        let boxes: Vec<[f64; 4]> = edges.iter().map(|&e| bbox(e)).collect();
        let mut grid = BoxGrid { mesh, edges, boxes, origin: [0.0; 2], step: [1.0; 2], max: [0; 2], cells: Vec::new() };
        if edges.len() < 2 {
            return grid;
        }
        let boxes = &grid.boxes;
        let x0 = boxes.iter().map(|b| b[0]).fold(f64::INFINITY, f64::min);
        let x1 = boxes.iter().map(|b| b[1]).fold(f64::NEG_INFINITY, f64::max);
        let y0 = boxes.iter().map(|b| b[2]).fold(f64::INFINITY, f64::min);
        let y1 = boxes.iter().map(|b| b[3]).fold(f64::NEG_INFINITY, f64::max);
        let n = edges.len() as f64;
        let mean = |lo: usize, hi: usize| boxes.iter().map(|b| b[hi] - b[lo]).sum::<f64>() / n;
        // About 2 sqrt(len) cells per side at most, fewer when the boxes are larger.
        let side = (2.0 * n.sqrt()).ceil().max(1.0);
        let hx = mean(0, 1).max((x1 - x0) / side).max(f64::MIN_POSITIVE);
        let hy = mean(2, 3).max((y1 - y0) / side).max(f64::MIN_POSITIVE);
        grid.origin = [x0, y0];
        grid.step = [hx, hy];
        grid.max = [((x1 - x0) / hx).ceil() as i64, ((y1 - y0) / hy).ceil() as i64];
        let mut cells: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (i, b) in grid.boxes.iter().enumerate() {
            for cxi in grid.cell(b[0], 0)..=grid.cell(b[1], 0) {
                for cyi in grid.cell(b[2], 1)..=grid.cell(b[3], 1) {
                    cells.entry((cxi, cyi)).or_default().push(i);
                }
            }
        }
        grid.cells = cells.into_iter().collect();
        grid
    }

    /// Cell index of coordinate `v` on axis `axis`. Monotone in `v` (rounding is
    /// monotone), so two closed boxes that touch share a cell: no crossing,
    /// however degenerate, is lost.
    fn cell(&self, v: f64, axis: usize) -> i64 {
        (((v - self.origin[axis]) / self.step[axis]).floor() as i64).clamp(0, self.max[axis])
    }

    /// The pairs the search tests: `m(m − 1)/2` summed over the cells of `m`
    /// edges each, a measure of its work (`classify`'s estimate of its time).
    pub fn candidate_pairs(&self) -> u64 {
        self.cells.iter().map(|(_, m)| (m.len() as u64) * (m.len() as u64).saturating_sub(1) / 2).sum()
    }

    /// Pairs per [`Unit`], about: some milliseconds of exact tests.
    pub const UNIT_PAIRS: u64 = 1 << 16;

    /// The grid's work in [`Unit`]s: each cell, its crowded ones split by rows.
    pub fn units(&self) -> Vec<Unit> {
        let mut out = Vec::new();
        for (cell, (_, members)) in self.cells.iter().enumerate() {
            let m = members.len();
            let mut start = 0;
            while start < m {
                // Row x holds the m - 1 - x pairs of edge x with the edges after it.
                let (mut end, mut pairs) = (start, 0u64);
                while end < m && (end == start || pairs < Self::UNIT_PAIRS) {
                    pairs += (m - 1 - end) as u64;
                    end += 1;
                }
                out.push(Unit { cell, rows: start..end });
                start = end;
            }
        }
        out
    }

    /// Calls `found` with every crossing of unit `u` (see [`crossings`]) of the
    /// pairs `wanted` accepts, in no particular order. Once `cancel` is set the
    /// rest of the unit is skipped (polled per row) and the caller reports the
    /// cancellation.
    pub fn visit(&self, u: &Unit, wanted: &(dyn Fn(u32, u32) -> bool + Sync), cancel: &Cancel, found: &mut dyn FnMut(Crossing)) {
        let (at, members) = &self.cells[u.cell];
        let (boxes, edges) = (&self.boxes, self.edges);
        for x in u.rows.clone() {
            if cancel.is_cancelled() {
                return;
            }
            let i = members[x];
            for &j in &members[x + 1..] {
                let (bi, bj) = (&boxes[i], &boxes[j]);
                if bi[1] < bj[0] || bj[1] < bi[0] || bi[3] < bj[2] || bj[3] < bi[2] {
                    continue;
                }
                let corner = (self.cell(bi[0].max(bj[0]), 0), self.cell(bi[2].max(bj[2]), 1));
                if corner != *at {
                    continue;
                }
                let (e1, e2) = (edges[i].min(edges[j]), edges[i].max(edges[j]));
                if wanted(e1, e2) && edges_cross(self.mesh, e1, e2) {
                    found(Crossing { e1, e2, shared_tet: shared_tet(self.mesh, e1, e2) });
                }
            }
        }
    }
}

/// All crossings among the images of the Jacobi edges, interior and boundary
/// ([`super::jacobi::JacobiSet::all_jacobi_edges`]; proofs/boundary.md, "Boundary
/// edges", THEORY §9.1): the same exact test as for interior edges, so a crossing
/// of a boundary Jacobi edge with any Jacobi edge is found like any other.
pub fn jacobi_crossings(mesh: &BivariateMesh, js: &super::jacobi::JacobiSet) -> Vec<Crossing> {
    crossings(mesh, &js.all_jacobi_edges())
}

/// Whether one of the crossing's edges lies in `∂M`.
pub fn involves_boundary(mesh: &BivariateMesh, c: &Crossing) -> bool {
    let cx = mesh.complex();
    cx.is_boundary_edge(c.e1 as usize) || cx.is_boundary_edge(c.e2 as usize)
}

/// All crossings by testing every pair: the reference for [`crossings`]. O(J²).
pub fn crossings_brute_force(mesh: &BivariateMesh, edges: &[u32]) -> Vec<Crossing> {
    let mut out = Vec::new();
    for (x, &i) in edges.iter().enumerate() {
        for &j in &edges[x + 1..] {
            let (e1, e2) = (i.min(j), i.max(j));
            if edges_cross(mesh, e1, e2) {
                out.push(Crossing {
                    e1,
                    e2,
                    shared_tet: shared_tet(mesh, e1, e2),
                });
            }
        }
    }
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::BivariateMap;
    use crate::mesh::Complex;

    #[test]
    fn grid_finds_what_brute_force_finds_on_boxes() {
        // Short and long edge images, ties (integer values) and generic floats.
        let raw = crate::generate::freudenthal_box(3, 3, 2).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let pos = raw.positions.unwrap();
        let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
        for seed in 0..4u64 {
            let map = match seed {
                0 => crate::generate::random_integer_map(cx.n_vertices(), seed, 4),
                1 => crate::generate::random_integer_map(cx.n_vertices(), seed, 1000),
                _ => BivariateMap::new(
                    pos.iter()
                        .enumerate()
                        .map(|(i, p)| {
                            [
                                p[0] + 0.3 * ((i * 7 + seed as usize) % 5) as f64,
                                p[1] - p[2] * 0.5,
                            ]
                        })
                        .collect(),
                )
                .unwrap(),
            };
            let mesh = BivariateMesh::new(&cx, &map).unwrap();
            let fast = crossings(&mesh, &all);
            assert_eq!(fast, crossings_brute_force(&mesh, &all), "seed {seed}");
            assert!(!fast.is_empty());
        }
    }

    /// A random map's long edge images crowd a few cells; their rows are split
    /// into units (so threads share a crowded cell), and every crossing is still
    /// found once.
    #[test]
    fn crowded_cells_split_into_units_find_every_crossing_once() {
        let raw = crate::generate::freudenthal_box(5, 5, 4).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = crate::generate::random_map(cx.n_vertices(), crate::generate::MapKind::Float, 3);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
        let grid = BoxGrid::new(&mesh, &all);
        let units = grid.units();
        let cells = units.iter().map(|u| u.cell).max().unwrap() + 1;
        assert!(units.len() > cells, "{} units in {cells} cells", units.len());
        for u in &units {
            let m = grid.cells[u.cell].1.len();
            let pairs: u64 = u.rows.clone().map(|x| (m - 1 - x) as u64).sum();
            assert!(u.rows.len() == 1 || pairs < 2 * BoxGrid::UNIT_PAIRS, "{u:?}: {pairs} pairs");
        }
        assert_eq!(crossings(&mesh, &all), crossings_brute_force(&mesh, &all));
    }

    #[test]
    fn grid_finds_what_brute_force_finds_on_a_degenerate_map() {
        // The 4-simplex boundary with every vertex image on a 3x3 integer grid.
        let tets = crate::generate::boundary_4simplex().tets;
        let cx = Complex::new(5, tets).unwrap();
        let mut seed = 3u64;
        for _ in 0..50 {
            let vals: Vec<Point> = (0..5)
                .map(|_| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                    [((seed >> 33) % 3) as f64, ((seed >> 40) % 3) as f64]
                })
                .collect();
            let map = BivariateMap::new(vals).unwrap();
            let mesh = BivariateMesh::new(&cx, &map).unwrap();
            let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
            assert_eq!(crossings(&mesh, &all), crossings_brute_force(&mesh, &all));
        }
    }
}
