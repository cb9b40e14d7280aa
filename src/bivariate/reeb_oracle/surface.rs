//! The exact fiber surface `S = F⁻¹(∂P)` of a small polygon, with the angle along
//! `∂P` as a PL function on it (THEORY §7 third bullet, §8 "fiber surface").
//!
//! `F` is affine on a tetrahedron, so for side `i` of `P` (from corner `A_i` to
//! `A_{i+1}`) the preimage of its line in the tetrahedron is the plane section
//! `Σ λ_j ℓ(v_j) = 0` (barycentric `λ`, `ℓ = orient(A_i, A_{i+1}, ·)`), and the
//! preimage of the side itself is that section clipped to `0 ≤ μ ≤ |A_{i+1} − A_i|²`
//! with `μ(x) = (F(x) − A_i)·(A_{i+1} − A_i)` (Sutherland–Hodgman in barycentric
//! coordinates). Everything is exact rational: vertex values are `f64`, hence
//! dyadic. Surface vertices are keyed by the smallest mesh face containing them and
//! their exact barycentric coordinates there, so pieces of neighbouring tetrahedra
//! and of neighbouring sides glue exactly. The angle `θ = i + μ/|A_{i+1} − A_i|²` is
//! affine on every piece, hence on every triangle of its fan: the level sets of the
//! PL function `θ` on `S` *are* the fibers over the points of `∂P`.
//!
//! The surface is built already **cut** at corner 0: the fiber over corner 0 is
//! stored twice, with `θ = 0` (from side 0) and `θ = N` (from side `N − 1`); `twin`
//! maps each top copy to its bottom copy, which glues the circle back.
//!
//! This is not `fiber_surface::fiber_surface`: marching tetrahedra on the *vertex*
//! signed distance sees nothing of a polygon that contains no vertex image but `C`.
//!
//! Complexity: O(T) floating-point box tests, then O(N) exact plane sections per
//! tetrahedron whose image comes near `P` (the thin tube along the fiber over `c`).

use std::collections::HashMap;

use num_bigint::BigInt;
use num_traits::{Signed, Zero};

use super::super::exact::Rational;
use super::super::fiber::BivariateMesh;
use super::polygon::{image, Pt, SmallPolygon};
use crate::error::{Error, Result};
use crate::union_find::UnionFind;

/// A vertex of the fiber surface: (top copy of corner 0, support vertices sorted, their weights).
type Key = (bool, Vec<(u32, Rational)>);

/// The fiber surface of a small polygon, cut at corner 0.
#[derive(Clone, Debug)]
pub struct AngleSurface {
    /// Number of sides of the polygon: `θ` runs over `[0, N]`.
    pub n_sides: usize,
    /// Exact angle of every vertex.
    pub theta: Vec<Rational>,
    /// For a top copy (`θ = N`) its bottom copy; every other vertex maps to itself.
    pub twin: Vec<u32>,
    /// The mesh vertices spanning the smallest face containing each surface vertex
    /// (two: on an edge; three: inside a triangle), sorted.
    pub support: Vec<Vec<u32>>,
    /// Triangles of the cut surface.
    pub triangles: Vec<[u32; 3]>,
    /// The mesh tetrahedron of each triangle.
    pub tri_tet: Vec<u32>,
}

/// A point in homogeneous barycentric coordinates `n / d` (`d > 0`), integers.
#[derive(Clone, Debug, PartialEq)]
struct HPoint {
    n: [BigInt; 4],
    d: BigInt,
}

/// `Σ n_k w_k`: the numerator of an affine function at the point (same sign, as `d > 0`).
fn eval(p: &HPoint, w: &[BigInt; 4]) -> BigInt {
    p.n.iter()
        .zip(w)
        .fold(BigInt::zero(), |acc, (a, b)| acc + a * b)
}

/// Keeps the part of a convex polygon where the affine function `w` is `≥ 0`
/// (Sutherland–Hodgman; a vertex on the line is kept, and a crossing point is added
/// only between strictly opposite signs, so nothing is duplicated).
fn clip(poly: &[HPoint], w: &[BigInt; 4]) -> Vec<HPoint> {
    let n = poly.len();
    let vals: Vec<BigInt> = poly.iter().map(|p| eval(p, w)).collect();
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let j = (i + 1) % n;
        let (a, b) = (&vals[i], &vals[j]);
        if !a.is_negative() {
            out.push(poly[i].clone());
        }
        if (a.is_positive() && b.is_negative()) || (a.is_negative() && b.is_positive()) {
            // X = (b P − a Q)/(b − a) with the values a/d_P, b/d_Q.
            let (p, q) = (&poly[i], &poly[j]);
            let mut x = HPoint {
                n: std::array::from_fn(|k| b * &p.n[k] - a * &q.n[k]),
                d: b * &p.d - a * &q.d,
            };
            if x.d.is_negative() {
                x.n.iter_mut().for_each(|v| *v = -&*v);
                x.d = -x.d;
            }
            out.push(x);
        }
    }
    out
}

/// The plane section `Σ λ_j l_j = 0` of the tetrahedron, as a convex polygon in
/// barycentric coordinates (cyclic order), and whether a whole face lies in it.
fn section(l: &[BigInt; 4]) -> (Vec<HPoint>, bool) {
    let unit = |i: usize| HPoint {
        n: std::array::from_fn(|k| BigInt::from((k == i) as u8)),
        d: BigInt::from(1u8),
    };
    let zeros: Vec<usize> = (0..4).filter(|&i| l[i].is_zero()).collect();
    let pos: Vec<usize> = (0..4).filter(|&i| l[i].is_positive()).collect();
    let neg: Vec<usize> = (0..4).filter(|&i| l[i].is_negative()).collect();
    // On edge ij with l_i > 0 > l_j: λ_i = −l_j/(l_i − l_j), λ_j = l_i/(l_i − l_j).
    let cut = |i: usize, j: usize| {
        let mut n: [BigInt; 4] = std::array::from_fn(|_| BigInt::zero());
        n[i] = -&l[j];
        n[j] = l[i].clone();
        HPoint {
            n,
            d: &l[i] - &l[j],
        }
    };
    if pos.len() == 2 && neg.len() == 2 {
        let (p1, p2, n1, n2) = (pos[0], pos[1], neg[0], neg[1]);
        // Consecutive crossing points share a face: p1n1, p1n2, p2n2, p2n1.
        return (
            vec![cut(p1, n1), cut(p1, n2), cut(p2, n2), cut(p2, n1)],
            false,
        );
    }
    let mut pts: Vec<HPoint> = zeros.iter().map(|&i| unit(i)).collect();
    for &i in &pos {
        for &j in &neg {
            pts.push(cut(i, j));
        }
    }
    // At most three points remain: any order is cyclic.
    (pts, zeros.len() >= 3)
}

/// The exponent `K` with every coordinate an integer multiple of `2^-K`, and the
/// scaled integer coordinates of `pts`.
fn to_integers(pts: &[&Pt]) -> Result<(usize, Vec<[BigInt; 2]>)> {
    let mut k = 0usize;
    for p in pts {
        for x in p.iter() {
            let d = x.denom();
            let tz = d.trailing_zeros().unwrap_or(0) as usize;
            if (d >> tz) != BigInt::from(1u8) {
                return Err(Error::Internal(format!("coordinate {x} is not dyadic")));
            }
            k = k.max(tz);
        }
    }
    let scaled = pts
        .iter()
        .map(|p| std::array::from_fn(|i| (p[i].numer() << k) / p[i].denom()))
        .collect();
    Ok((k, scaled))
}

/// Builds the cut fiber surface of `poly` over the whole mesh.
pub fn angle_surface(mesh: &BivariateMesh, poly: &SmallPolygon) -> Result<AngleSurface> {
    let cx = mesh.complex();
    let n = poly.n();
    let vals = mesh.values();
    let bb = poly.approx_box();
    // The tetrahedra whose image may meet P (conservative boxes).
    let tets: Vec<usize> = (0..cx.n_tets())
        .filter(|&t| {
            let p = cx.tets()[t].map(|v| vals[v as usize]);
            let lo = |i: usize| p.iter().map(|q| q[i]).fold(f64::INFINITY, f64::min);
            let hi = |i: usize| p.iter().map(|q| q[i]).fold(f64::NEG_INFINITY, f64::max);
            !(lo(0) > bb[1] || hi(0) < bb[0] || lo(1) > bb[3] || hi(1) < bb[2])
        })
        .collect();
    // Exact integer coordinates on a common dyadic scale (vertex values are f64, the
    // corners dyadic): every predicate below is integer arithmetic, rationals are
    // formed once per surface vertex.
    let mut verts: Vec<u32> = tets.iter().flat_map(|&t| cx.tets()[t]).collect();
    verts.sort_unstable();
    verts.dedup();
    let images: Vec<Pt> = verts.iter().map(|&v| image(mesh, v)).collect();
    let mut all: Vec<&Pt> = poly.corners.iter().collect();
    all.extend(images.iter());
    let (_, ints) = to_integers(&all)?;
    let corner = &ints[..n];
    let vimg = |v: u32| &ints[n + verts.binary_search(&v).unwrap_or(0)];
    let sides: Vec<([BigInt; 2], [BigInt; 2], BigInt)> = (0..n)
        .map(|i| {
            let (a, b) = (corner[i].clone(), corner[(i + 1) % n].clone());
            let len2 = (&b[0] - &a[0]) * (&b[0] - &a[0]) + (&b[1] - &a[1]) * (&b[1] - &a[1]);
            (a, b, len2)
        })
        .collect();
    let mut s = AngleSurface {
        n_sides: n,
        theta: Vec::new(),
        twin: Vec::new(),
        support: Vec::new(),
        triangles: Vec::new(),
        tri_tet: Vec::new(),
    };
    let mut index: HashMap<Key, u32> = HashMap::new();
    for &t in &tets {
        let tet = cx.tets()[t];
        let img: [&[BigInt; 2]; 4] = tet.map(vimg);
        for (i, (a, b, len2)) in sides.iter().enumerate() {
            let e = [&b[0] - &a[0], &b[1] - &a[1]];
            let l: [BigInt; 4] = std::array::from_fn(|j| {
                &e[0] * (&img[j][1] - &a[1]) - &e[1] * (&img[j][0] - &a[0])
            });
            if l.iter().all(|x| x.is_positive()) || l.iter().all(|x| x.is_negative()) {
                continue;
            }
            let (sec, flat) = section(&l);
            if sec.len() < 3 {
                continue;
            }
            let mu: [BigInt; 4] = std::array::from_fn(|j| {
                (&img[j][0] - &a[0]) * &e[0] + (&img[j][1] - &a[1]) * &e[1]
            });
            let rest: [BigInt; 4] = std::array::from_fn(|j| len2 - &mu[j]);
            let piece = clip(&clip(&sec, &mu), &rest);
            if piece.len() < 3 {
                continue;
            }
            if flat {
                return Err(Error::Internal(format!(
                    "tetrahedron {t}: a face lies on the line of polygon side {i} inside the side"
                )));
            }
            let mut ids = Vec::with_capacity(piece.len());
            for p in &piece {
                let num = eval(p, &mu);
                let top = i == n - 1 && num == &p.d * len2;
                let theta = Rational::from_integer(i.into()) + Rational::new(num, &p.d * len2);
                let mut sup: Vec<(u32, Rational)> = (0..4)
                    .filter(|&j| !p.n[j].is_zero())
                    .map(|j| (tet[j], Rational::new(p.n[j].clone(), p.d.clone())))
                    .collect();
                sup.sort();
                let key = (top, sup);
                let id = match index.get(&key) {
                    Some(&id) => {
                        if s.theta[id as usize] != theta {
                            return Err(Error::Internal(format!(
                                "tetrahedron {t}: one surface vertex gets two angles"
                            )));
                        }
                        id
                    }
                    None => {
                        let id = s.theta.len() as u32;
                        s.theta.push(theta);
                        s.twin.push(id);
                        s.support.push(key.1.iter().map(|x| x.0).collect());
                        index.insert(key, id);
                        id
                    }
                };
                ids.push(id);
            }
            for k in 1..ids.len() - 1 {
                s.triangles.push([ids[0], ids[k], ids[k + 1]]);
                s.tri_tet.push(t as u32);
            }
        }
    }
    for (key, &id) in &index {
        if key.0 {
            let twin = index.get(&(false, key.1.clone())).ok_or_else(|| {
                Error::Internal("a vertex over corner 0 has no copy on the first side".into())
            })?;
            s.twin[id as usize] = *twin;
        }
    }
    Ok(s)
}

impl AngleSurface {
    /// The triangles of the glued (uncut) surface.
    pub fn glued_triangles(&self) -> Vec<[u32; 3]> {
        self.triangles
            .iter()
            .map(|t| t.map(|v| self.twin[v as usize]))
            .collect()
    }

    /// Keeps the connected components (of the glued surface) that contain a triangle
    /// in one of `tets`. O(F α(F)).
    pub fn restricted(&self, tets: &[u32]) -> AngleSurface {
        let mut uf = UnionFind::new(self.theta.len());
        let glued = self.glued_triangles();
        for t in &glued {
            uf.union(t[0], t[1]);
            uf.union(t[0], t[2]);
        }
        let mut keep = vec![false; self.theta.len()];
        for (i, t) in glued.iter().enumerate() {
            if tets.contains(&self.tri_tet[i]) {
                let r = uf.find(t[0]);
                keep[r as usize] = true;
            }
        }
        let mut out = self.clone();
        out.triangles.clear();
        out.tri_tet.clear();
        for (i, t) in glued.iter().enumerate() {
            if keep[uf.find(t[0]) as usize] {
                out.triangles.push(self.triangles[i]);
                out.tri_tet.push(self.tri_tet[i]);
            }
        }
        out
    }

    /// The edges of the glued surface with their triangle counts.
    fn glued_edges(&self) -> HashMap<[u32; 2], u32> {
        let mut e = HashMap::new();
        for t in self.glued_triangles() {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[0], t[2])] {
                *e.entry([a.min(b), a.max(b)]).or_insert(0) += 1;
            }
        }
        e
    }

    /// Whether the glued surface is closed: every edge in exactly two triangles.
    pub fn is_closed(&self) -> bool {
        self.glued_edges().values().all(|&c| c == 2)
    }

    /// `V − E + F` of the glued surface (vertices in no triangle not counted).
    pub fn euler_characteristic(&self) -> i64 {
        let glued = self.glued_triangles();
        let mut used: Vec<u32> = glued.iter().flatten().copied().collect();
        used.sort_unstable();
        used.dedup();
        used.len() as i64 - self.glued_edges().len() as i64 + glued.len() as i64
    }

    /// Surface vertices on mesh edge `[a, b]` (sorted), with their angles.
    pub fn on_edge(&self, ab: [u32; 2]) -> Vec<u32> {
        let key = [ab[0].min(ab[1]), ab[0].max(ab[1])];
        (0..self.theta.len() as u32)
            .filter(|&v| self.support[v as usize] == key)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn int(x: i64) -> BigInt {
        BigInt::from(x)
    }

    fn value(p: &HPoint, w: &[BigInt; 4]) -> Rational {
        Rational::new(eval(p, w), p.d.clone())
    }

    #[test]
    fn sections_of_a_tetrahedron_by_hand() {
        // Two vertices on each side: a quadrilateral whose consecutive corners share faces.
        let l = [int(1), int(2), int(-1), int(-3)];
        let (q, flat) = section(&l);
        assert!(!flat);
        assert_eq!(q.len(), 4);
        let ones = [int(1), int(1), int(1), int(1)];
        for p in &q {
            assert_eq!(value(p, &l), Rational::zero());
            assert_eq!(value(p, &ones), Rational::from_integer(int(1)));
        }
        let sup = |p: &HPoint| (0..4).filter(|&k| !p.n[k].is_zero()).collect::<Vec<_>>();
        for i in 0..4 {
            // Consecutive points: two supports of two vertices sharing one: a face.
            let mut u = sup(&q[i]);
            u.extend(sup(&q[(i + 1) % 4]));
            u.sort();
            u.dedup();
            assert_eq!(u.len(), 3);
        }
        // One vertex on the plane, the rest on one side: a single point, no piece.
        let (p, _) = section(&[int(0), int(1), int(2), int(3)]);
        assert_eq!(p.len(), 1);
    }

    #[test]
    fn clipping_a_triangle_by_hand() {
        // The face e0 e1 e2 clipped to λ0 ≥ λ1: e0, the midpoint of e0e1, and e2.
        let e = |i: usize| HPoint {
            n: std::array::from_fn(|k| int((k == i) as i64)),
            d: int(1),
        };
        let tri = vec![e(0), e(1), e(2)];
        let w = [int(1), int(-1), int(0), int(0)];
        let got = clip(&tri, &w);
        assert_eq!(got.len(), 3);
        assert_eq!((got[0].clone(), got[2].clone()), (e(0), e(2)));
        let half = Rational::new(int(1), int(2));
        let coord = |k: usize| Rational::new(got[1].n[k].clone(), got[1].d.clone());
        assert_eq!(
            [coord(0), coord(1), coord(2)],
            [half.clone(), half, Rational::zero()]
        );
        // Clipping away everything but a vertex leaves one point (no piece).
        assert_eq!(clip(&tri, &[int(-1), int(-1), int(0), int(0)]), vec![e(2)]);
    }

    #[test]
    fn dyadic_scaling_is_exact() {
        let a: Pt = [
            Rational::new(int(3), int(8)),
            Rational::from_integer(int(-5)),
        ];
        let b: Pt = [
            Rational::new(int(1), int(2)),
            Rational::new(int(7), int(32)),
        ];
        let (k, xs) = to_integers(&[&a, &b]).unwrap();
        assert_eq!(k, 5);
        assert_eq!(xs, vec![[int(12), int(-160)], [int(16), int(7)]]);
        let c: Pt = [Rational::new(int(1), int(3)), Rational::zero()];
        assert!(to_integers(&[&c]).is_err());
    }
}
