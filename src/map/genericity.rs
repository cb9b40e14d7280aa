//! Which conditions of genericity (thesis Def. 6.1, THEORY §1) the *raw* data
//! violates, before simulation of simplicity removes the violations symbolically.
//!
//! Checked exactly on the `f64` values:
//! * coincident vertex images (pairs of vertices with equal `(f, g)`);
//! * ties in `f`, and ties in `g`, between the ends of an edge;
//! * triangles with collinear images (`orient2d = 0`, including those with two
//!   coincident corners);
//! * a vertex image in the relative interior of the image of an edge that does
//!   not contain the vertex (edges whose image is a point, and vertices that
//!   coincide with an endpoint, are already reported as coincident pairs).
//!
//! Not checked: three edge images through one point that is not a vertex image.
//! Doing that exactly needs the intersection points of edge pairs as exact
//! rationals (products of two 2×2 determinants), and doing it output-sensitively
//! needs a segment-arrangement sweep; neither exists here. The report says so.
//!
//! Complexity: sorts, O(V log V + E + T), plus the grid filter for vertices on
//! edges: vertices are bucketed into a uniform `G × G` grid over the bounding box
//! (`G ≈ √V`), and each edge tests the vertices in the cells along its image
//! (column by column, the rows its y-range meets, with one row of slack for
//! rounding: cell coordinates are below 4096, so their rounding error is far
//! below a cell). For maps whose edge images are short compared to the whole
//! image (smooth data) this is near-linear; for random values each edge crosses
//! O(G) cells, O(E √V) in all. The filter only skips tests; every reported
//! incidence is decided exactly, and a unit test compares with brute force.

use serde::Serialize;

use super::BivariateMap;
use crate::mesh::Complex;
use crate::predicates::{orient2d, Point, Sign};

/// How many examples of each violation a report keeps.
pub const MAX_EXAMPLES: usize = 5;

/// A count of violations and the first few of them.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Violations<T> {
    /// How many there are.
    pub count: usize,
    /// Up to [`MAX_EXAMPLES`] of them, in a deterministic order.
    pub examples: Vec<T>,
}

impl<T> Violations<T> {
    fn push(&mut self, x: T) {
        self.count += 1;
        if self.examples.len() < MAX_EXAMPLES {
            self.examples.push(x);
        }
    }
}

/// The genericity violations of a map on a complex.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct GenericityReport {
    /// Unordered pairs of vertices with the same image.
    pub coincident_vertices: Violations<[u32; 2]>,
    /// Edges whose ends have equal `f`.
    pub f_ties_on_edges: Violations<[u32; 2]>,
    /// Edges whose ends have equal `g`.
    pub g_ties_on_edges: Violations<[u32; 2]>,
    /// Triangles whose image is degenerate (collinear corners).
    pub collinear_triangles: Violations<[u32; 3]>,
    /// `(v, [a, b])`: the image of `v` lies inside the image of edge `ab`.
    pub vertex_on_edge: Violations<(u32, [u32; 2])>,
    /// Whether three edge images through one non-vertex point were checked (never, see module docs).
    pub concurrent_edges_checked: bool,
}

impl GenericityReport {
    /// Whether no checked condition is violated.
    pub fn is_generic(&self) -> bool {
        self.coincident_vertices.count == 0
            && self.f_ties_on_edges.count == 0
            && self.g_ties_on_edges.count == 0
            && self.collinear_triangles.count == 0
            && self.vertex_on_edge.count == 0
    }
}

/// Whether `p` is in the closed bounding box of `a` and `b`.
fn in_box(p: Point, a: Point, b: Point) -> bool {
    (0..2).all(|k| a[k].min(b[k]) <= p[k] && p[k] <= a[k].max(b[k]))
}

/// Shewchuk's first-stage filter for `orient2d`: true when the floating-point
/// determinant is certainly nonzero (its magnitude exceeds the rounding error
/// bound `(3 + 16u)u · (|l| + |r|)`, u = 2^-53). Saves the call into the exact
/// predicate for the vast majority of candidates, which are far from collinear.
/// The bound is relative, so it only holds without underflow: products that
/// underflow lose up to 2^-1075 each, covered by the absolute `f64::MIN_POSITIVE`
/// term (overflow makes `det` infinite or NaN, and the comparison false).
#[inline]
fn surely_nonzero(a: Point, b: Point, c: Point) -> bool {
    const U: f64 = f64::EPSILON / 2.0;
    let l = (a[0] - c[0]) * (b[1] - c[1]);
    let r = (a[1] - c[1]) * (b[0] - c[0]);
    let det = l - r;
    det.is_finite() && det.abs() > (3.0 + 16.0 * U) * U * (l.abs() + r.abs()) + f64::MIN_POSITIVE
}

/// Computes the report. `map` must have one value per vertex of `cx`.
pub fn genericity_report(cx: &Complex, map: &BivariateMap) -> GenericityReport {
    let p = map.values();
    let mut r = GenericityReport::default();

    // Coincident images: sort by (f, g), count pairs inside runs of equal points.
    let mut order: Vec<u32> = (0..p.len() as u32).collect();
    let key = |v: &u32| p[*v as usize];
    order.sort_by(|a, b| {
        key(a)
            .partial_cmp(&key(b))
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.cmp(b))
    });
    // Runs of equal images: (point, start in `order`, length).
    let mut classes: Vec<(Point, u32, u32)> = Vec::new();
    let mut i = 0;
    while i < order.len() {
        let mut j = i + 1;
        while j < order.len() && key(&order[j]) == key(&order[i]) {
            j += 1;
        }
        for a in i..j {
            for b in a + 1..j {
                if r.coincident_vertices.examples.len() >= MAX_EXAMPLES {
                    break;
                }
                let (x, y) = (order[a], order[b]);
                r.coincident_vertices.examples.push([x.min(y), x.max(y)]);
            }
        }
        let k = j - i;
        r.coincident_vertices.count += k * (k - 1) / 2;
        classes.push((p[order[i] as usize], i as u32, k as u32));
        i = j;
    }

    for &[a, b] in cx.edges() {
        let (pa, pb) = (p[a as usize], p[b as usize]);
        if pa[0] == pb[0] {
            r.f_ties_on_edges.push([a, b]);
        }
        if pa[1] == pb[1] {
            r.g_ties_on_edges.push([a, b]);
        }
    }
    for &[a, b, c] in cx.triangles() {
        if orient2d(p[a as usize], p[b as usize], p[c as usize]) == Sign::Zero {
            r.collinear_triangles.push([a, b, c]);
        }
    }
    vertices_on_edges(cx, p, &order, &classes, &mut r.vertex_on_edge);
    r
}

/// Keeps the `MAX_EXAMPLES` smallest items seen.
fn keep_smallest<T: Ord + Copy>(ex: &mut Vec<T>, x: T) {
    if ex.len() < MAX_EXAMPLES {
        ex.push(x);
        ex.sort_unstable();
    } else if x < ex[MAX_EXAMPLES - 1] {
        ex[MAX_EXAMPLES - 1] = x;
        ex.sort_unstable();
    }
}

/// The uniform-grid filter plus the exact test for vertices inside edge images.
///
/// Works on *distinct* image points (`order` lists the vertices sorted by image,
/// `classes` the runs of equal images as `(point, start, len)`), so data with
/// massive ties (integer maps) costs no more than its distinct points, and the
/// count, which can be far larger than the mesh, is summed, never listed.
fn vertices_on_edges(
    cx: &Complex,
    p: &[Point],
    order: &[u32],
    classes: &[(Point, u32, u32)],
    out: &mut Violations<(u32, [u32; 2])>,
) {
    if classes.is_empty() {
        return;
    }
    let (mut lo, mut hi) = (classes[0].0, classes[0].0);
    for (q, _, _) in classes {
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    let g = ((classes.len() as f64).sqrt().ceil() as usize).clamp(1, 4096);
    let scale: [f64; 2] = std::array::from_fn(|k| {
        // A width that overflows (huge images) or whose reciprocal does (tiny
        // ones) gets one column: cell coordinates must stay finite and small.
        let w = hi[k] - lo[k];
        let s = g as f64 / w;
        if w > 0.0 && w.is_finite() && s.is_finite() {
            s
        } else {
            0.0
        }
    });
    // Monotone in x (every step rounds monotonically), so a point inside an edge's
    // box lands in a cell inside the edge's cell range.
    let cell = |x: f64, k: usize| (((x - lo[k]) * scale[k]).floor().max(0.0) as usize).min(g - 1);
    // Column-major, so the rows of one column are one contiguous bucket range.
    let cell_of = |q: Point| cell(q[0], 0) * g + cell(q[1], 1);
    let mut off = vec![0u32; g * g + 1];
    for (q, _, _) in classes {
        off[cell_of(*q) + 1] += 1;
    }
    for c in 0..g * g {
        off[c + 1] += off[c];
    }
    let mut fill = off.clone();
    // Points are copied in bucket order so that the scans read memory sequentially.
    let mut bucket: Vec<(Point, u32)> = vec![([0.0; 2], 0); classes.len()];
    for (k, (q, _, _)) in classes.iter().enumerate() {
        let c = cell_of(*q);
        bucket[fill[c] as usize] = (*q, k as u32);
        fill[c] += 1;
    }
    drop(fill);
    let mut count = 0usize;
    let mut examples: Vec<(u32, [u32; 2])> = Vec::new();
    for &[a, b] in cx.edges() {
        let (pa, pb) = (p[a as usize], p[b as usize]);
        if pa == pb {
            continue;
        }
        // Walk the columns of cells the segment crosses; in each, only the rows
        // its y-range over the column meets (plus one row of slack either side).
        let u = |x: f64| (x - lo[0]) * scale[0];
        let w = |y: f64| (y - lo[1]) * scale[1];
        let (ua, ub) = (u(pa[0]), u(pb[0]));
        let (wa, wb) = (w(pa[1]), w(pb[1]));
        let (x0, x1) = (cell(pa[0].min(pb[0]), 0), cell(pa[0].max(pb[0]), 0));
        for cx_ in x0..=x1 {
            let (y0, y1) = if x0 == x1 || ua == ub {
                (cell(pa[1].min(pb[1]), 1), cell(pa[1].max(pb[1]), 1))
            } else {
                // The segment's w at the column's u-bounds, clamped to the segment.
                let (umin, umax) = (ua.min(ub), ua.max(ub));
                let at = |uu: f64| wa + (wb - wa) * ((uu.clamp(umin, umax) - ua) / (ub - ua));
                let (e0, e1) = (at(cx_ as f64), at(cx_ as f64 + 1.0));
                let (lo_w, hi_w) = (e0.min(e1), e0.max(e1));
                let to_row = |x: f64| (x.floor().max(0.0) as usize).min(g - 1);
                (
                    to_row(lo_w).saturating_sub(1),
                    (to_row(hi_w) + 1).min(g - 1),
                )
            };
            let range = off[cx_ * g + y0] as usize..off[cx_ * g + y1 + 1] as usize;
            for &(q, k) in &bucket[range] {
                // q differs from both end images, so its vertices are not a or b.
                if q != pa
                    && q != pb
                    && in_box(q, pa, pb)
                    && !surely_nonzero(pa, pb, q)
                    && orient2d(pa, pb, q) == Sign::Zero
                {
                    let (_, start, len) = classes[k as usize];
                    count += len as usize;
                    for &v in order[start as usize..(start + len) as usize]
                        .iter()
                        .take(MAX_EXAMPLES)
                    {
                        keep_smallest(&mut examples, (v, [a, b]));
                    }
                }
            }
        }
    }
    out.count += count;
    out.examples = examples;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The brute-force version of the vertex-on-edge test, over all pairs.
    fn brute(cx: &Complex, p: &[Point]) -> Vec<(u32, [u32; 2])> {
        let mut v = Vec::new();
        for &[a, b] in cx.edges() {
            let (pa, pb) = (p[a as usize], p[b as usize]);
            for w in 0..p.len() as u32 {
                let q = p[w as usize];
                if w != a
                    && w != b
                    && pa != pb
                    && q != pa
                    && q != pb
                    && in_box(q, pa, pb)
                    && orient2d(pa, pb, q) == Sign::Zero
                {
                    v.push((w, [a, b]));
                }
            }
        }
        v.sort_unstable();
        v
    }

    #[test]
    fn grid_filter_matches_brute_force_on_tie_heavy_data() {
        let raw = crate::generate::random_sphere(crate::generate::Walk {
            target_vertices: 300,
            moves: 600,
            seed: 3,
        })
        .unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let mut total = 0;
        for seed in 0..24u64 {
            // Few values: ties everywhere; more values: many skew collinearities.
            let max = [2, 4, 9, 15][seed as usize % 4];
            let (f, g) = crate::generate::random_map(
                cx.n_vertices(),
                crate::generate::MapKind::Int { max },
                seed,
            );
            let map = BivariateMap::from_fields(&f, &g).unwrap();
            let r = genericity_report(&cx, &map);
            let b = brute(&cx, map.values());
            total += b.len();
            assert_eq!(r.vertex_on_edge.count, b.len());
            assert_eq!(
                r.vertex_on_edge.examples,
                b.iter().take(MAX_EXAMPLES).cloned().collect::<Vec<_>>()
            );
            // Pairs by brute force too.
            let n = map.len();
            let pairs = (0..n)
                .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
                .filter(|&(i, j)| map.values()[i] == map.values()[j])
                .count();
            assert_eq!(r.coincident_vertices.count, pairs);
        }
        assert!(
            total > 100,
            "the data must exercise the test: {total} incidences"
        );
    }

    #[test]
    fn thesis_cube_example() {
        let m =
            crate::io::parse_rsd(include_str!("../../fixtures/thesis_fig9_2.rsd"), "fig").unwrap();
        let map = BivariateMap::from_fields(m.field("f").unwrap(), m.field("g").unwrap()).unwrap();
        let r = genericity_report(&m.complex, &map);
        // f = 9 1 4 3 7 0 6.5 0: the only tie is 5, 7, and 5-7 is an edge (tet 0 7 1 5).
        assert_eq!(r.f_ties_on_edges.examples, vec![[5, 7]]);
        // g = 8 4 9 3 9 2 3.5 8: ties 0, 7 (an edge: the diagonal) and 2, 4 (not an edge).
        assert_eq!(r.g_ties_on_edges.examples, vec![[0, 7]]);
        assert_eq!(r.coincident_vertices.count, 0);
        assert!(!r.concurrent_edges_checked);
    }

    #[test]
    fn a_generic_map_is_reported_generic() {
        let m =
            crate::io::parse_rsd(include_str!("../../fixtures/thesis_fig9_2.rsd"), "fig").unwrap();
        let n = m.complex.n_vertices();
        // Points on the moment curve (t, t^2) with distinct t: no three collinear, no ties.
        let f: Vec<f64> = (0..n).map(|i| i as f64 + 1.0).collect();
        let g: Vec<f64> = f.iter().map(|t| t * t).collect();
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        assert!(genericity_report(&m.complex, &map).is_generic());
    }
}
