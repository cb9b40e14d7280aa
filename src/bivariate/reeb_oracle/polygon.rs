//! The small control polygon around the image of a singular simplex (THEORY §7,
//! third bullet): a convex quadrilateral `P` with exact dyadic corners `c + h w_k`
//! (`h` a power of two, `w_k` fixed integer directions; for a crossing, whose point
//! is not dyadic, `c` rounded within `h/4096` and required to stay strictly inside)
//! that sees, of the whole mesh, only what an infinitesimal walk around `c` sees.
//!
//! `P` is *admissible* when, checked exactly (no epsilons):
//!
//! * no vertex image lies in the closed polygon, except the centre vertex `C` of a
//!   vertex neighbourhood (which sits at `c`);
//! * no edge image meets the closed polygon, except the *central* edges (the edges
//!   `C v_i`; the Jacobi edge; the two crossing edges), which pass through `c`;
//! * no corner lies on the line of a central edge (so `∂P` crosses each central
//!   half-edge once, transversally, at a point that is no corner, and corner 0 —
//!   where the angle starts — is a regular direction).
//!
//! Before shrinking, the *configuration* must be in general position at `c`:
//! the rays of a vertex pairwise non-parallel (else a triangle `C v_i v_j` has a
//! degenerate image through `c` and the Jacobi types are decided by simulation of
//! simplicity only), the link vertices of a Jacobi edge off its line, two crossing
//! edges non-parallel and crossing at interior points. The concrete polygon cannot
//! reproduce a symbolic perturbation, so otherwise the simplex is *not checkable*.
//! With those conditions, every exclusion above holds for small enough `P` (the
//! obstacles are at positive distance). The search starts from a floating-point
//! estimate of the nearest obstacle and halves at most 12 times (for each of three
//! corner shapes, tried when a corner direction is parallel to a central edge); a
//! simplex for which it finds nothing is counted as not checkable too.
//!
//! Complexity: O(V + E) floating-point distance estimates per simplex, then O(1)
//! exact tests for the few vertices and edges whose bounding boxes come near `P`.

use num_traits::{Signed, Zero};

use super::super::exact::{rational, Rational};
use super::super::fiber::BivariateMesh;
use crate::predicates::{orient2d, Point, Sign};

/// An exact point of the range plane.
pub type Pt = [Rational; 2];

/// `cross(b − a, c − a)`, exact.
pub fn orient(a: &Pt, b: &Pt, c: &Pt) -> Rational {
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

/// The exact image of a vertex.
pub fn image(mesh: &BivariateMesh, v: u32) -> Pt {
    let p = mesh.values()[v as usize];
    [rational(p[0]), rational(p[1])]
}

/// What the polygon is drawn around.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Centre {
    /// A vertex `C` with a Jacobi central edge, at `c = F(C)`.
    Vertex(u32),
    /// A Jacobi edge (edge id), at the midpoint of its image.
    Edge(u32),
    /// Two Jacobi edges (edge ids) whose images cross, at the crossing point.
    Crossing(u32, u32),
}

/// Corner directions of the admissible shapes, clockwise, with prime-ish entries so
/// that small-integer edge directions are never parallel to a corner direction.
const SHAPES: [[[i64; 2]; 4]; 3] = [
    [[1009, 17], [19, -1013], [-1021, -23], [-29, 1031]],
    [[1019, 991], [997, -1031], [-1039, -983], [-977, 1049]],
    [[1051, 433], [-421, -1063], [-1069, -409], [401, 1087]],
];

/// An admissible polygon around a singular simplex.
#[derive(Clone, Debug)]
pub struct SmallPolygon {
    /// The image of the simplex's centre.
    pub centre: Pt,
    /// Corners, clockwise: the angle `θ = i + t` runs clockwise along side `i`
    /// from corner `i` to corner `i + 1`.
    pub corners: Vec<Pt>,
    /// The central edges (edge ids).
    pub central: Vec<u32>,
    /// Half-edges of the central edges as (edge id, far end vertex): each crosses
    /// `∂P` exactly once.
    pub rays: Vec<(u32, u32)>,
}

impl SmallPolygon {
    /// Number of sides.
    pub fn n(&self) -> usize {
        self.corners.len()
    }

    /// A floating-point box `[x_lo, x_hi, y_lo, y_hi]` that certainly contains the
    /// polygon (the corners rounded, widened by far more than the rounding).
    pub fn approx_box(&self) -> [f64; 4] {
        let mut bb = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in &self.corners {
            let (x, y) = (to_f64(&p[0]), to_f64(&p[1]));
            bb = [bb[0].min(x), bb[1].max(x), bb[2].min(y), bb[3].max(y)];
        }
        let m = |x: f64| 1e-9 * (1.0 + x.abs());
        [
            bb[0] - m(bb[0]),
            bb[1] + m(bb[1]),
            bb[2] - m(bb[2]),
            bb[3] + m(bb[3]),
        ]
    }

    /// Whether `p` is in the closed polygon.
    pub fn contains(&self, p: &Pt) -> bool {
        let n = self.n();
        // Clockwise: inside is to the right of every side.
        (0..n).all(|i| !orient(&self.corners[i], &self.corners[(i + 1) % n], p).is_positive())
    }

    /// Whether the closed segment `pq` meets the closed polygon (separating axes:
    /// two compact convex sets of the plane are disjoint iff a line parallel to a side
    /// of one of them separates them strictly).
    pub fn meets_segment(&self, p: &Pt, q: &Pt) -> bool {
        let n = self.n();
        for i in 0..n {
            let (a, b) = (&self.corners[i], &self.corners[(i + 1) % n]);
            if orient(a, b, p).is_positive() && orient(a, b, q).is_positive() {
                return false;
            }
        }
        let s: Vec<Rational> = self.corners.iter().map(|c| orient(p, q, c)).collect();
        let all_pos = s.iter().all(|x| x.is_positive());
        let all_neg = s.iter().all(|x| x.is_negative());
        !(all_pos || all_neg)
    }

    /// Where the half-edge from `c` towards `far` leaves the polygon: `(side, t)`
    /// with `0 < t < 1`, the point `corner_i + t (corner_{i+1} − corner_i)`.
    pub fn exit_point(&self, far: &Pt) -> Option<(usize, Rational)> {
        let n = self.n();
        let c = &self.centre;
        let d = [&far[0] - &c[0], &far[1] - &c[1]];
        for i in 0..n {
            let (a, b) = (&self.corners[i], &self.corners[(i + 1) % n]);
            let e = [&b[0] - &a[0], &b[1] - &a[1]];
            let den = &e[0] * &d[1] - &e[1] * &d[0];
            if den.is_zero() {
                continue;
            }
            let ca = [&c[0] - &a[0], &c[1] - &a[1]];
            let t = (&ca[0] * &d[1] - &ca[1] * &d[0]) / &den;
            if !(t.is_positive() && t < Rational::from_integer(1.into())) {
                continue;
            }
            // Forward along the ray (the backward crossing is on the opposite side).
            let x = [&a[0] + &e[0] * &t, &a[1] + &e[1] * &t];
            let fwd = (&x[0] - &c[0]) * &d[0] + (&x[1] - &c[1]) * &d[1];
            if fwd.is_positive() {
                return Some((i, t));
            }
        }
        None
    }
}

/// The centre point, the central edges, and the half-edges as (edge, far end).
type Configuration = (Pt, Vec<u32>, Vec<(u32, u32)>);

/// The centre point, central edges and half-edges of a simplex, after the
/// general-position checks; `Err(reason)` when the simplex is not checkable.
fn configuration(mesh: &BivariateMesh, centre: &Centre) -> Result<Configuration, String> {
    let cx = mesh.complex();
    let val = |v: u32| -> Point { mesh.values()[v as usize] };
    match *centre {
        Centre::Vertex(c) => {
            let link: Vec<u32> = cx.neighbours(c).collect();
            for (i, &a) in link.iter().enumerate() {
                for &b in &link[i + 1..] {
                    if orient2d(val(c), val(a), val(b)) == Sign::Zero {
                        return Err(format!("rays to {a} and {b} are parallel"));
                    }
                }
            }
            let mut central = Vec::new();
            let mut rays = Vec::new();
            for &w in &link {
                let e = cx.edge_id(c, w).ok_or("link vertex is no neighbour")? as u32;
                central.push(e);
                rays.push((e, w));
            }
            Ok((image(mesh, c), central, rays))
        }
        Centre::Edge(e) => {
            let [a, b] = cx.edges()[e as usize];
            for w in cx.edge_link(e as usize).vertices {
                if orient2d(val(a), val(b), val(w)) == Sign::Zero {
                    return Err(format!("link vertex {w} on the line of the edge"));
                }
            }
            let (pa, pb) = (image(mesh, a), image(mesh, b));
            let half = Rational::new(1.into(), 2.into());
            let mid = [(&pa[0] + &pb[0]) * &half, (&pa[1] + &pb[1]) * &half];
            Ok((mid, vec![e], vec![(e, a), (e, b)]))
        }
        Centre::Crossing(e1, e2) => {
            let mut rays = Vec::new();
            for e in [e1, e2] {
                let [a, b] = cx.edges()[e as usize];
                for w in cx.edge_link(e as usize).vertices {
                    if orient2d(val(a), val(b), val(w)) == Sign::Zero {
                        return Err(format!("link vertex {w} on the line of edge {a}-{b}"));
                    }
                }
                rays.push((e, a));
                rays.push((e, b));
            }
            let [a, b] = cx.edges()[e1 as usize];
            let [p, q] = cx.edges()[e2 as usize];
            let (pa, pb, pp, pq) = (
                image(mesh, a),
                image(mesh, b),
                image(mesh, p),
                image(mesh, q),
            );
            let d1 = [&pb[0] - &pa[0], &pb[1] - &pa[1]];
            let d2 = [&pq[0] - &pp[0], &pq[1] - &pp[1]];
            let den = &d1[0] * &d2[1] - &d1[1] * &d2[0];
            if den.is_zero() {
                return Err("the crossing edges are parallel".into());
            }
            let ap = [&pp[0] - &pa[0], &pp[1] - &pa[1]];
            let s = (&ap[0] * &d2[1] - &ap[1] * &d2[0]) / &den;
            let u = (&ap[0] * &d1[1] - &ap[1] * &d1[0]) / &den;
            let one = Rational::from_integer(1.into());
            if !(s.is_positive() && s < one && u.is_positive() && u < one) {
                return Err("the raw edge images do not cross at interior points".into());
            }
            let x = [&pa[0] + &d1[0] * &s, &pa[1] + &d1[1] * &s];
            Ok((x, vec![e1, e2], rays))
        }
    }
}

fn to_f64(x: &Rational) -> f64 {
    use num_traits::ToPrimitive;
    x.to_f64().unwrap_or(0.0)
}

/// Squared distance from `q` to segment `ab`, in floating point (an estimate).
fn dist2_segment(q: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = dx * dx + dy * dy;
    let t = if l > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (x, y) = (a[0] + t * dx - q[0], a[1] + t * dy - q[1]);
    x * x + y * y
}

/// Finds an admissible polygon for `centre`, or says why the simplex is not checkable.
pub fn small_polygon(mesh: &BivariateMesh, centre: &Centre) -> Result<SmallPolygon, String> {
    let cx = mesh.complex();
    let (c, central, rays) = configuration(mesh, centre)?;
    let centre_vertex = match *centre {
        Centre::Vertex(v) => Some(v),
        _ => None,
    };
    let cf = [to_f64(&c[0]), to_f64(&c[1])];
    // Distance estimate to every obstacle (vertex images other than C, non-central edges).
    let vals = mesh.values();
    let mut d2 = f64::INFINITY;
    for v in 0..cx.n_vertices() as u32 {
        if Some(v) != centre_vertex {
            let p = vals[v as usize];
            d2 = d2.min((p[0] - cf[0]).powi(2) + (p[1] - cf[1]).powi(2));
        }
    }
    let is_central = |e: u32| central.contains(&e);
    for (e, &[a, b]) in cx.edges().iter().enumerate() {
        if !is_central(e as u32) {
            d2 = d2.min(dist2_segment(cf, vals[a as usize], vals[b as usize]));
        }
    }
    // An obstacle at (floating-point) distance zero: a vertex image at c or an edge
    // image through it (integer maps), or closer than the search goes.
    if d2.is_nan() || d2 <= 0.0 {
        return Err("a vertex or non-central edge image passes through the centre".into());
    }
    // |corner − c| ≤ 1500 h for every shape: start with 1500 h below a quarter of it.
    let est = d2.sqrt() / 6000.0;
    let exp = est.log2().floor() as i32;
    if !(-200..=60).contains(&exp) {
        return Err(format!(
            "the nearest obstacle is at distance {:e}, beyond the search",
            d2.sqrt()
        ));
    }
    let mut last = String::from("no admissible shape");
    'shape: for shape in &SHAPES {
        let dirs: Vec<Pt> = shape
            .iter()
            .map(|w| {
                [
                    Rational::from_integer(w[0].into()),
                    Rational::from_integer(w[1].into()),
                ]
            })
            .collect();
        // Corners on a central edge's line: the line passes through c, so this does not
        // depend on the size; try the next shape.
        let origin = [Rational::zero(), Rational::zero()];
        for &(e, _) in &rays {
            let [a, b] = cx.edges()[e as usize];
            let (pa, pb) = (image(mesh, a), image(mesh, b));
            let d = [&pb[0] - &pa[0], &pb[1] - &pa[1]];
            if dirs.iter().any(|w| orient(&origin, &d, w).is_zero()) {
                last = format!("a corner direction is parallel to edge {a}-{b}");
                continue 'shape;
            }
        }
        for attempt in 0..12 {
            let h = pow2(exp - attempt);
            // Corners are dyadic (the surface is computed in scaled integers): around
            // c rounded down to a dyadic point at most h/4096 away (only a crossing
            // point is not dyadic already), which must stay strictly inside.
            let g = pow2(exp - attempt - 12);
            let c0: Pt = [(&c[0] / &g).floor() * &g, (&c[1] / &g).floor() * &g];
            let corners: Vec<Pt> = dirs
                .iter()
                .map(|w| [&c0[0] + &w[0] * &h, &c0[1] + &w[1] * &h])
                .collect();
            let poly = SmallPolygon {
                centre: c.clone(),
                corners,
                central: central.clone(),
                rays: rays.clone(),
            };
            let n = poly.n();
            if (0..n)
                .any(|i| !orient(&poly.corners[i], &poly.corners[(i + 1) % n], &c).is_negative())
            {
                return Err("the centre is not inside the polygon".into());
            }
            // With c0 ≠ c a corner might fall on a central line after all.
            if rays.iter().any(|&(e, _)| {
                let [a, b] = cx.edges()[e as usize];
                let (pa, pb) = (image(mesh, a), image(mesh, b));
                poly.corners.iter().any(|q| orient(&pa, &pb, q).is_zero())
            }) {
                last = "a corner on a central edge line".into();
                continue;
            }
            match obstacle(mesh, &poly, centre_vertex) {
                None => {
                    for &(_, far) in &rays {
                        if poly.exit_point(&image(mesh, far)).is_none() {
                            return Err("a central half-edge does not leave the polygon".into());
                        }
                    }
                    return Ok(poly);
                }
                Some(why) => last = why,
            }
        }
    }
    Err(last)
}

/// `2^e` exactly.
fn pow2(e: i32) -> Rational {
    let one = num_bigint::BigInt::from(1u8);
    if e >= 0 {
        Rational::from_integer(one << e as usize)
    } else {
        Rational::new(one.clone(), one << (-e) as usize)
    }
}

/// The first vertex or non-central edge image in the closed polygon, if any.
fn obstacle(
    mesh: &BivariateMesh,
    poly: &SmallPolygon,
    centre_vertex: Option<u32>,
) -> Option<String> {
    let cx = mesh.complex();
    let vals = mesh.values();
    // Exact tests only near P.
    let bb = poly.approx_box();
    let near =
        |lo: Point, hi: Point| lo[0] <= bb[1] && hi[0] >= bb[0] && lo[1] <= bb[3] && hi[1] >= bb[2];
    for v in 0..cx.n_vertices() as u32 {
        let p = vals[v as usize];
        if Some(v) != centre_vertex && near(p, p) && poly.contains(&image(mesh, v)) {
            return Some(format!("vertex {v} maps into the polygon"));
        }
    }
    for (e, &[a, b]) in cx.edges().iter().enumerate() {
        if poly.central.contains(&(e as u32)) {
            continue;
        }
        let (p, q) = (vals[a as usize], vals[b as usize]);
        let (lo, hi) = (
            [p[0].min(q[0]), p[1].min(q[1])],
            [p[0].max(q[0]), p[1].max(q[1])],
        );
        if near(lo, hi) && poly.meets_segment(&image(mesh, a), &image(mesh, b)) {
            return Some(format!("the image of edge {a}-{b} meets the polygon"));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bivariate::exact::ratio;

    fn pt(x: i64, y: i64) -> Pt {
        [ratio(x, 1), ratio(y, 1)]
    }

    fn square() -> SmallPolygon {
        SmallPolygon {
            centre: pt(0, 0),
            corners: vec![pt(1, 1), pt(1, -1), pt(-1, -1), pt(-1, 1)],
            central: vec![],
            rays: vec![],
        }
    }

    #[test]
    fn closed_containment_and_segment_tests_by_hand() {
        let p = square();
        assert!(p.contains(&pt(0, 0)) && p.contains(&pt(1, 0)) && p.contains(&pt(1, 1)));
        assert!(!p.contains(&pt(2, 0)));
        // Touching a corner counts (closed), passing beside does not.
        assert!(p.meets_segment(&pt(2, 0), &pt(0, 2)));
        assert!(!p.meets_segment(&pt(3, 0), &pt(0, 3)));
        assert!(p.meets_segment(&pt(-5, 0), &pt(5, 0)));
        assert!(!p.meets_segment(&pt(-5, 2), &pt(5, 2)));
        // Diagonal line missing the corner region: separated by its own line only.
        assert!(!p.meets_segment(&pt(3, 0), &pt(0, 3)));
        let (side, t) = p.exit_point(&pt(5, 1)).unwrap();
        // Side 0 runs from (1,1) down to (1,-1); the ray (5,1) meets it at (1, 1/5).
        assert_eq!((side, t), (0, ratio(2, 5)));
    }

    #[test]
    fn shapes_are_convex_clockwise_and_surround_the_origin() {
        for s in SHAPES {
            let c: Vec<Pt> = s.iter().map(|w| pt(w[0], w[1])).collect();
            for i in 0..4 {
                assert!(orient(&c[i], &c[(i + 1) % 4], &c[(i + 2) % 4]).is_negative());
                assert!(orient(&c[i], &c[(i + 1) % 4], &pt(0, 0)).is_negative());
            }
        }
    }
}
