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
    use rayon::prelude::*;
    let cx = mesh.complex();
    let vals = mesh.values();
    if edges.len() < 2 {
        return Vec::new();
    }
    let bbox = |e: u32| -> [f64; 4] {
        let [a, b] = cx.edges()[e as usize];
        let (p, q): (Point, Point) = (vals[a as usize], vals[b as usize]);
        [
            p[0].min(q[0]),
            p[0].max(q[0]),
            p[1].min(q[1]),
            p[1].max(q[1]),
        ]
    };
    let boxes: Vec<[f64; 4]> = edges.iter().map(|&e| bbox(e)).collect();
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
    let (max_x, max_y) = (
        ((x1 - x0) / hx).ceil() as i64,
        ((y1 - y0) / hy).ceil() as i64,
    );
    // Cell indices are monotone in the coordinate (rounding is monotone), so two
    // closed boxes that touch share a cell: no crossing, however degenerate, is lost.
    let cell = |v: f64, v0: f64, h: f64, max: i64| (((v - v0) / h).floor() as i64).clamp(0, max);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, b) in boxes.iter().enumerate() {
        for cxi in cell(b[0], x0, hx, max_x)..=cell(b[1], x0, hx, max_x) {
            for cyi in cell(b[2], y0, hy, max_y)..=cell(b[3], y0, hy, max_y) {
                grid.entry((cxi, cyi)).or_default().push(i);
            }
        }
    }
    let cells: Vec<((i64, i64), Vec<usize>)> = grid.into_iter().collect();
    let mut out: Vec<Crossing> = cells
        .par_iter()
        .flat_map_iter(|(at, members)| {
            let mut found = Vec::new();
            for (x, &i) in members.iter().enumerate() {
                for &j in &members[x + 1..] {
                    let (bi, bj) = (&boxes[i], &boxes[j]);
                    if bi[1] < bj[0] || bj[1] < bi[0] || bi[3] < bj[2] || bj[3] < bi[2] {
                        continue;
                    }
                    let corner = (
                        cell(bi[0].max(bj[0]), x0, hx, max_x),
                        cell(bi[2].max(bj[2]), y0, hy, max_y),
                    );
                    if corner != *at {
                        continue;
                    }
                    let (e1, e2) = (edges[i].min(edges[j]), edges[i].max(edges[j]));
                    if wanted(e1, e2) && edges_cross(mesh, e1, e2) {
                        found.push(Crossing {
                            e1,
                            e2,
                            shared_tet: shared_tet(mesh, e1, e2),
                        });
                    }
                }
            }
            found
        })
        .collect();
    out.sort_unstable();
    out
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
