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
//! (`G ≈ √V`), and each edge tests the vertices in the cells its bounding box
//! meets. For meshes whose edge images are short compared to the whole image
//! (every real mesh) this is near-linear; the worst case (all edges spanning the
//! image) is O(E · V).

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
    vertices_on_edges(cx, p, &mut r.vertex_on_edge);
    r
}

/// The uniform-grid filter plus the exact test for vertices inside edge images.
fn vertices_on_edges(cx: &Complex, p: &[Point], out: &mut Violations<(u32, [u32; 2])>) {
    if p.is_empty() {
        return;
    }
    let (mut lo, mut hi) = (p[0], p[0]);
    for q in p {
        for k in 0..2 {
            lo[k] = lo[k].min(q[k]);
            hi[k] = hi[k].max(q[k]);
        }
    }
    let g = ((p.len() as f64).sqrt().ceil() as usize).clamp(1, 4096);
    let scale: [f64; 2] = std::array::from_fn(|k| {
        let w = hi[k] - lo[k];
        if w > 0.0 && w.is_finite() {
            g as f64 / w
        } else {
            0.0
        }
    });
    // Monotone in x (every step rounds monotonically), so a point inside an edge's
    // box lands in a cell inside the edge's cell range: the filter misses nothing.
    let cell = |x: f64, k: usize| (((x - lo[k]) * scale[k]).floor().max(0.0) as usize).min(g - 1);
    let mut off = vec![0u32; g * g + 1];
    let cell_of = |q: Point| cell(q[1], 1) * g + cell(q[0], 0);
    for q in p {
        off[cell_of(*q) + 1] += 1;
    }
    for c in 0..g * g {
        off[c + 1] += off[c];
    }
    let mut fill = off.clone();
    let mut bucket = vec![0u32; p.len()];
    for (v, q) in p.iter().enumerate() {
        let c = cell_of(*q);
        bucket[fill[c] as usize] = v as u32;
        fill[c] += 1;
    }
    let mut found: Vec<(u32, [u32; 2])> = Vec::new();
    for &[a, b] in cx.edges() {
        let (pa, pb) = (p[a as usize], p[b as usize]);
        if pa == pb {
            continue;
        }
        let (x0, x1) = (cell(pa[0].min(pb[0]), 0), cell(pa[0].max(pb[0]), 0));
        let (y0, y1) = (cell(pa[1].min(pb[1]), 1), cell(pa[1].max(pb[1]), 1));
        for cy in y0..=y1 {
            for cx_ in x0..=x1 {
                let c = cy * g + cx_;
                for &v in &bucket[off[c] as usize..off[c + 1] as usize] {
                    let q = p[v as usize];
                    if v != a
                        && v != b
                        && q != pa
                        && q != pb
                        && in_box(q, pa, pb)
                        && orient2d(pa, pb, q) == Sign::Zero
                    {
                        found.push((v, [a, b]));
                    }
                }
            }
        }
    }
    found.sort_unstable();
    for x in found {
        out.push(x);
    }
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
            target_vertices: 60,
            moves: 200,
            seed: 3,
        })
        .unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        for seed in 0..20 {
            let (f, g) = crate::generate::random_map(
                cx.n_vertices(),
                crate::generate::MapKind::Int { max: 4 },
                seed,
            );
            let map = BivariateMap::from_fields(&f, &g).unwrap();
            let r = genericity_report(&cx, &map);
            let b = brute(&cx, map.values());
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
