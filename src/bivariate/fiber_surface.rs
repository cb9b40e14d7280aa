//! Fiber surfaces and Cartesian fiber surfaces (THEORY §8; thesis Part III, §5.3;
//! Carr et al. 2015).
//!
//! The fiber surface of a closed control polygon `P` is the preimage of `∂P`: the
//! zero level set of the signed distance from `F(x)` to `P` (negative inside). We
//! extract it by marching tetrahedra. *Inside* is decided exactly, by a winding
//! number with exact `orient2d` (points on `∂P` count as outside, consistently);
//! the float distance only places the surface vertex along a crossing edge.
//!
//! A *Cartesian* fiber surface (thesis §5.3, Lemma 5.3) bounds the set of points
//! inside every factor (a polygon over two fields, or an interval of one field).
//! Its signed distance combines the factors' distances in the product metric:
//! inside all factors, the distance to the boundary is the smallest factor
//! distance; otherwise it is `sqrt(Σ d_i²)` over the factors the point is outside
//! of (the thesis's `sqrt(dA² + dB²)` when outside both). The sign is negative iff
//! inside every factor.
//!
//! The surface has one vertex per mesh edge whose ends are on different sides, so
//! faces shared by two tetrahedra produce the same segment: on a closed mesh the
//! surface is closed (every edge in two triangles), which the tests check.
//!
//! Complexity: O(V·|P|) for the field, O(T) for the surface.

use std::collections::HashMap;
use std::fmt::Write as _;

use crate::error::{Error, Result};
use crate::mesh::Complex;
use crate::predicates::{orient2d, Point, Sign};

/// A closed control polygon in the range plane (at least 3 vertices, any orientation).
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    pts: Vec<Point>,
}

impl Polygon {
    /// Builds a polygon, rejecting fewer than 3 or non-finite points.
    pub fn new(pts: Vec<Point>) -> Result<Polygon> {
        if pts.len() < 3 {
            return Err(Error::Input(format!(
                "a control polygon needs at least 3 points, got {}",
                pts.len()
            )));
        }
        if let Some(p) = pts.iter().find(|p| !p[0].is_finite() || !p[1].is_finite()) {
            return Err(Error::Input(format!(
                "control polygon point ({}, {}) is not finite",
                p[0], p[1]
            )));
        }
        Ok(Polygon { pts })
    }

    /// Parses `"x1,y1 x2,y2 ..."`.
    pub fn parse(s: &str) -> Result<Polygon> {
        let mut pts = Vec::new();
        for tok in s.split_whitespace() {
            let (x, y) = tok.split_once(',').ok_or_else(|| {
                Error::Input(format!("polygon point '{tok}' is not of the form x,y"))
            })?;
            let num = |t: &str| {
                t.trim().parse::<f64>().map_err(|_| {
                    Error::Input(format!(
                        "polygon coordinate '{t}' in '{tok}' is not a number"
                    ))
                })
            };
            pts.push([num(x)?, num(y)?]);
        }
        Polygon::new(pts)
    }

    /// The vertices.
    pub fn points(&self) -> &[Point] {
        &self.pts
    }

    /// Whether `q` is strictly inside (non-zero winding number), exactly.
    /// Points on the boundary are outside.
    pub fn contains(&self, q: Point) -> bool {
        let n = self.pts.len();
        let mut winding = 0i32;
        for i in 0..n {
            let (a, b) = (self.pts[i], self.pts[(i + 1) % n]);
            let o = orient2d(a, b, q);
            if o == Sign::Zero && on_segment(a, b, q) {
                return false;
            }
            if a[1] <= q[1] {
                if b[1] > q[1] && o == Sign::Positive {
                    winding += 1;
                }
            } else if b[1] <= q[1] && o == Sign::Negative {
                winding -= 1;
            }
        }
        winding != 0
    }

    /// Euclidean distance from `q` to the polygon's boundary (floating point).
    pub fn distance(&self, q: Point) -> f64 {
        let n = self.pts.len();
        (0..n)
            .map(|i| segment_distance(self.pts[i], self.pts[(i + 1) % n], q))
            .fold(f64::INFINITY, f64::min)
    }
}

/// `q` on the closed segment `ab`, given that the three are collinear (exact comparisons).
fn on_segment(a: Point, b: Point, q: Point) -> bool {
    q[0] >= a[0].min(b[0])
        && q[0] <= a[0].max(b[0])
        && q[1] >= a[1].min(b[1])
        && q[1] <= a[1].max(b[1])
}

/// The distance from `q` to the segment `ab`, computed on copies scaled by a power
/// of two (exact) so that squares neither overflow nor underflow at any magnitude:
/// a map scaled by `2^k` gets distances scaled by `2^k`, not ∞ or 0.
fn segment_distance(a: Point, b: Point, q: Point) -> f64 {
    let big = [a, b, q].iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if big == 0.0 || !big.is_finite() {
        return unscaled_segment_distance(a, b, q);
    }
    // 2^-e with 2^e ≥ big / 2, so every scaled coordinate is below 2 in magnitude.
    let e = (big.log2().floor() as i32).clamp(-1000, 1000);
    let (down, up) = (2f64.powi(-e), 2f64.powi(e));
    let s = |p: Point| [p[0] * down, p[1] * down];
    unscaled_segment_distance(s(a), s(b), s(q)) * up
}

fn unscaled_segment_distance(a: Point, b: Point, q: Point) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let p = [a[0] + t * d[0], a[1] + t * d[1]];
    ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt()
}

/// One factor of a Cartesian fiber surface.
#[derive(Clone, Debug)]
pub enum Factor<'a> {
    /// Inside a polygon in the plane of two fields.
    Polygon {
        f: &'a [f64],
        g: &'a [f64],
        polygon: Polygon,
    },
    /// Strictly between `lo` and `hi` in one field (an isosurface factor).
    Interval { h: &'a [f64], lo: f64, hi: f64 },
}

impl Factor<'_> {
    fn len(&self) -> usize {
        match self {
            Factor::Polygon { f, .. } => f.len(),
            Factor::Interval { h, .. } => h.len(),
        }
    }
    /// `(inside, distance to the factor's boundary)` at vertex `v`.
    fn eval(&self, v: usize) -> (bool, f64) {
        match self {
            Factor::Polygon { f, g, polygon } => {
                let q = [f[v], g[v]];
                (polygon.contains(q), polygon.distance(q))
            }
            Factor::Interval { h, lo, hi } => {
                let x = h[v];
                let inside = *lo < x && x < *hi;
                let d = if inside {
                    (x - lo).min(hi - x)
                } else if x <= *lo {
                    lo - x
                } else {
                    x - hi
                };
                (inside, d)
            }
        }
    }
}

/// A triangulated surface whose vertices lie on mesh edges.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Per surface vertex: the mesh edge `[a, b]` (sorted) and the weight `t` of `b`.
    pub vertices: Vec<([u32; 2], f64)>,
    /// Triangles on surface vertices.
    pub triangles: Vec<[u32; 3]>,
}

/// The zero level set of a per-vertex field with exact `inside` flags, by marching
/// tetrahedra. `dist[v] ≥ 0` places the surface along crossing edges.
pub fn marching_tets(cx: &Complex, inside: &[bool], dist: &[f64]) -> Surface {
    let mut vid: HashMap<[u32; 2], u32> = HashMap::new();
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    let mut vert = |a: u32, b: u32| -> u32 {
        let key = [a.min(b), a.max(b)];
        *vid.entry(key).or_insert_with(|| {
            let (da, db) = (dist[key[0] as usize].abs(), dist[key[1] as usize].abs());
            // Divided by the larger first, so t is the same at every scale.
            let m = da.max(db);
            let t = if m > 0.0 && m.is_finite() { (da / m) / (da / m + db / m) } else { 0.5 };
            vertices.push((key, t));
            (vertices.len() - 1) as u32
        })
    };
    for tet in cx.tets() {
        let ins: Vec<usize> = (0..4).filter(|&i| inside[tet[i] as usize]).collect();
        let out: Vec<usize> = (0..4).filter(|&i| !inside[tet[i] as usize]).collect();
        match (ins.len(), out.len()) {
            (1, 3) | (3, 1) => {
                let (lone, rest) = if ins.len() == 1 {
                    (ins[0], &out)
                } else {
                    (out[0], &ins)
                };
                let t = [
                    vert(tet[lone], tet[rest[0]]),
                    vert(tet[lone], tet[rest[1]]),
                    vert(tet[lone], tet[rest[2]]),
                ];
                triangles.push(t);
            }
            (2, 2) => {
                let (i, j, k, l) = (tet[ins[0]], tet[ins[1]], tet[out[0]], tet[out[1]]);
                // The quad ik, il, jl, jk, split along ik–jl.
                let (ik, il, jl, jk) = (vert(i, k), vert(i, l), vert(j, l), vert(j, k));
                triangles.push([ik, il, jl]);
                triangles.push([ik, jl, jk]);
            }
            _ => {}
        }
    }
    Surface {
        vertices,
        triangles,
    }
}

/// The fiber surface of `polygon` for the map with fields `f`, `g`.
pub fn fiber_surface(cx: &Complex, f: &[f64], g: &[f64], polygon: &Polygon) -> Result<Surface> {
    cartesian_fiber_surface(
        cx,
        &[Factor::Polygon {
            f,
            g,
            polygon: polygon.clone(),
        }],
    )
}

/// The Cartesian fiber surface of the given factors (Lemma 5.3).
pub fn cartesian_fiber_surface(cx: &Complex, factors: &[Factor]) -> Result<Surface> {
    if factors.is_empty() {
        return Err(Error::Input(
            "a Cartesian fiber surface needs at least one factor".into(),
        ));
    }
    let n = cx.n_vertices();
    if let Some(bad) = factors.iter().find(|fa| fa.len() != n) {
        return Err(Error::Input(format!(
            "a field has {} values but the mesh has {n} vertices",
            bad.len()
        )));
    }
    let mut inside = vec![false; n];
    let mut dist = vec![0.0; n];
    for v in 0..n {
        let evals: Vec<(bool, f64)> = factors.iter().map(|fa| fa.eval(v)).collect();
        inside[v] = evals.iter().all(|e| e.0);
        dist[v] = if inside[v] {
            evals.iter().map(|e| e.1).fold(f64::INFINITY, f64::min)
        } else {
            evals
                .iter()
                .filter(|e| !e.0)
                .map(|e| e.1 * e.1)
                .sum::<f64>()
                .sqrt()
        };
    }
    Ok(marching_tets(cx, &inside, &dist))
}

impl Surface {
    /// Number of distinct edges of the triangles.
    fn edge_counts(&self) -> HashMap<(u32, u32), usize> {
        let mut m = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *m.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        m
    }
    /// Whether every edge lies in exactly two triangles.
    pub fn is_closed(&self) -> bool {
        self.edge_counts().values().all(|&c| c == 2)
    }
    /// `V − E + F`.
    pub fn euler_characteristic(&self) -> i64 {
        self.vertices.len() as i64 - self.edge_counts().len() as i64 + self.triangles.len() as i64
    }
    /// Vertex positions by interpolating per-vertex points (domain positions, or
    /// anything else with three coordinates).
    pub fn positions(&self, at: impl Fn(u32) -> [f64; 3]) -> Vec<[f64; 3]> {
        self.vertices
            .iter()
            .map(|&([a, b], t)| {
                let (pa, pb) = (at(a), at(b));
                [0, 1, 2].map(|k| (1.0 - t) * pa[k] + t * pb[k])
            })
            .collect()
    }
    /// Wavefront OBJ text.
    pub fn to_obj(&self, positions: &[[f64; 3]], comment: &str) -> String {
        let mut s = String::new();
        for line in comment.lines() {
            let _ = writeln!(s, "# {line}");
        }
        for p in positions {
            let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
        }
        for t in &self.triangles {
            let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        s
    }
    /// Legacy VTK ASCII text: an unstructured grid of triangles (VTK cell type
    /// 5). An unstructured grid rather than polydata because it is the legacy
    /// dataset every reader takes — VTK, ParaView and meshio, which refuses
    /// `POLYDATA` — and the triangles are the same.
    pub fn to_vtk(&self, positions: &[[f64; 3]], title: &str) -> String {
        let mut s = String::new();
        let title: String = title.chars().filter(|c| *c != '\n').take(255).collect();
        let _ = writeln!(
            s,
            "# vtk DataFile Version 3.0\n{title}\nASCII\nDATASET UNSTRUCTURED_GRID"
        );
        let _ = writeln!(s, "POINTS {} double", positions.len());
        for p in positions {
            let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
        }
        let n = self.triangles.len();
        let _ = writeln!(s, "CELLS {n} {}", 4 * n);
        for t in &self.triangles {
            let _ = writeln!(s, "3 {} {} {}", t[0], t[1], t[2]);
        }
        let _ = writeln!(s, "CELL_TYPES {n}");
        for _ in &self.triangles {
            s.push_str("5\n");
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_in_polygon_is_exact_on_the_boundary() {
        let sq = Polygon::parse("0,0 2,0 2,2 0,2").unwrap();
        assert!(sq.contains([1.0, 1.0]));
        assert!(!sq.contains([3.0, 1.0]));
        assert!(!sq.contains([2.0, 1.0]));
        assert!(!sq.contains([0.0, 0.0]));
        // Clockwise orientation works the same.
        let cw = Polygon::parse("0,0 0,2 2,2 2,0").unwrap();
        assert!(cw.contains([0.5, 1.5]));
        assert!(Polygon::parse("0,0 1,1").is_err());
        assert!(Polygon::parse("0,0 1;1 2,2").is_err());
    }

    #[test]
    fn one_inside_vertex_gives_a_sphere() {
        let tets = crate::generate::boundary_4simplex().tets;
        let cx = Complex::new(5, tets).unwrap();
        let f = [0.0, 4.0, 4.0, 0.0, 2.0];
        let g = [0.0, 0.0, 4.0, 4.0, 2.0];
        let s = fiber_surface(&cx, &f, &g, &Polygon::parse("1,1 3,1 3,3 1,3").unwrap()).unwrap();
        // The link of vertex 4 (4 triangles), cut at its 4 edges.
        assert_eq!(s.vertices.len(), 4);
        assert_eq!(s.triangles.len(), 4);
        assert!(s.is_closed());
        assert_eq!(s.euler_characteristic(), 2);
    }
}
