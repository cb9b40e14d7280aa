//! Exact geometric predicates in the range plane, with simulation of simplicity.
//!
//! THEORY §1: every predicate is exact and every tie is broken symbolically. Vertex
//! `i` is moved to `(x_i + ε^(2^(2i)), y_i + ε^(2^(2i+1)))` for an infinitesimal
//! `ε > 0` (Edelsbrunner & Mücke 1990), so lower indices move more and `x` before
//! `y`. The perturbed map is generic in the sense of thesis Def. 6.1: no two
//! vertex images coincide, no three are collinear, no vertex lies on another edge's
//! image, and no three edge images pass through one point.
//!
//! `orient2d` on raw `f64` coordinates uses Shewchuk's adaptive predicate from the
//! `robust` crate inside the exponent range where its expansions are exact, and
//! big integers outside it, so the sign is exact for every finite input.

use std::cmp::Ordering;

/// A point of the range plane `R^2`, `(f, g)`.
pub type Point = [f64; 2];

/// The sign of a determinant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    Negative = -1,
    Zero = 0,
    Positive = 1,
}

impl Sign {
    /// The sign of an `f64` (which must not be NaN).
    pub fn of(x: f64) -> Sign {
        if x > 0.0 {
            Sign::Positive
        } else if x < 0.0 {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    /// The sign of an ordering: `Less` is negative.
    pub fn of_ordering(o: Ordering) -> Sign {
        match o {
            Ordering::Less => Sign::Negative,
            Ordering::Equal => Sign::Zero,
            Ordering::Greater => Sign::Positive,
        }
    }

    /// The opposite sign.
    pub fn flip(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }

    /// `self` if `keep`, else the opposite.
    pub fn flip_if(self, flip: bool) -> Sign {
        if flip {
            self.flip()
        } else {
            self
        }
    }
}

/// Exact sign of `orient2d(a, b, c)`: positive when `a, b, c` turn counterclockwise.
///
/// Shewchuk's adaptive predicate is exact only while its floating-point expansions
/// neither overflow nor underflow: a map scaled by `2^511` overflows the products
/// and one scaled by `2^-540` underflows them, and the filter then reports a wrong
/// sign (collinear triangles that are not). So inputs outside [`SAFE_EXPONENTS`] go to
/// [`orient2d_exact`], which is exact for every finite `f64`.
///
/// Complexity: O(1); adaptive, so exact arithmetic is used only near degeneracy or
/// at extreme magnitudes.
pub fn orient2d(a: Point, b: Point, c: Point) -> Sign {
    if ![a, b, c].iter().flatten().all(|&x| in_safe_range(x)) {
        return orient2d_exact(a, b, c);
    }
    let d = robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    );
    Sign::of(d)
}

/// Binary exponents `−300 … 500` (magnitudes in `[2^-300, 2^501)`), and zero, for
/// which every intermediate of the adaptive `orient2d` stays a normal, finite
/// `f64`: inputs are multiples of `2^-352`, so exact products of differences and
/// tails are multiples of `2^-704` and the error bounds (about `2^-110` times
/// those) stay above `2^-1022`; the differences are below `2^502`, their products
/// and sums below `2^1010`.
pub const SAFE_EXPONENTS: std::ops::RangeInclusive<i32> = -300..=500;

/// Whether `x` is zero or has an exponent in [`SAFE_EXPONENTS`] (false for NaN,
/// infinities and subnormals).
fn in_safe_range(x: f64) -> bool {
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i32;
    x == 0.0 || SAFE_EXPONENTS.contains(&(biased - 1023))
}

/// Exact sign of `orient2d(a, b, c)` in big integers, for every finite input.
///
/// Every finite `f64` is `m · 2^e` with an integer `m` and `e ≥ −1074`; shifting all
/// six coordinates to the smallest exponent among them multiplies the determinant
/// by a positive power of two, which keeps its sign. Non-finite inputs (refused by
/// [`crate::map::BivariateMap`]) give [`Sign::Zero`], as the adaptive path does.
pub fn orient2d_exact(a: Point, b: Point, c: Point) -> Sign {
    use num_bigint::BigInt;
    use num_traits::{Float, Zero};
    let coords = [a[0], a[1], b[0], b[1], c[0], c[1]];
    if coords.iter().any(|x| !x.is_finite()) {
        return Sign::Zero;
    }
    let parts = coords.map(|x| x.integer_decode());
    let emin = parts.iter().map(|p| p.1).min().unwrap_or(0);
    let [ax, ay, bx, by, cx, cy] = parts.map(|(m, e, s)| {
        let v = BigInt::from(m) << ((e - emin) as usize);
        if s < 0 {
            -v
        } else {
            v
        }
    });
    let d = (&ax - &cx) * (&by - &cy) - (&ay - &cy) * (&bx - &cx);
    Sign::of_ordering(d.cmp(&BigInt::zero()))
}

/// Exact sign of the cross product `u × v` of two direction vectors.
pub fn cross_sign(u: Point, v: Point) -> Sign {
    orient2d([0.0, 0.0], u, v)
}

/// `orient2d` of the images of vertices `i, j, k` under simulation of simplicity.
///
/// Never returns [`Sign::Zero`] for three distinct indices. Antisymmetric in its
/// arguments and consistent for every input, including data full of ties.
///
/// Derivation: sort the indices (tracking the permutation's parity) to `i < j < k`.
/// Expanding the perturbed determinant, the monomials in order of decreasing
/// magnitude with nonzero coefficient are `1, ε_ix, ε_iy, ε_jx, ε_iy·ε_jx`, with
/// coefficients `D, y_j − y_k, x_k − x_j, y_k − y_i, −1`: the first nonzero one
/// decides (see `proofs/sos-orient2d.md`).
///
/// # Panics
/// If two indices are equal (a caller bug: a triangle with a repeated vertex).
pub fn orient2d_sos(points: &[Point], i: u32, j: u32, k: u32) -> Sign {
    assert!(i != j && j != k && i != k, "orient2d_sos needs three distinct vertices");
    let mut idx = [i, j, k];
    let mut odd = false;
    // Three-element sort network, counting transpositions.
    if idx[0] > idx[1] {
        idx.swap(0, 1);
        odd = !odd;
    }
    if idx[1] > idx[2] {
        idx.swap(1, 2);
        odd = !odd;
    }
    if idx[0] > idx[1] {
        idx.swap(0, 1);
        odd = !odd;
    }
    let [pi, pj, pk] = idx.map(|v| points[v as usize]);
    sos_sorted(pi, pj, pk).flip_if(odd)
}

/// SoS orientation for points whose vertex indices are increasing.
fn sos_sorted(pi: Point, pj: Point, pk: Point) -> Sign {
    let d = orient2d(pi, pj, pk);
    if d != Sign::Zero {
        return d;
    }
    // Coefficient of ε_ix: y_j − y_k.
    let s = cmp(pj[1], pk[1]);
    if s != Sign::Zero {
        return s;
    }
    // Coefficient of ε_iy: x_k − x_j.
    let s = cmp(pk[0], pj[0]);
    if s != Sign::Zero {
        return s;
    }
    // Coefficient of ε_jx: y_k − y_i.
    let s = cmp(pk[1], pi[1]);
    if s != Sign::Zero {
        return s;
    }
    // Coefficient of ε_iy·ε_jx is −1.
    Sign::Negative
}

/// Sign of `a − b`, exactly.
fn cmp(a: f64, b: f64) -> Sign {
    Sign::of_ordering(a.partial_cmp(&b).expect("coordinates are never NaN"))
}

/// Whether the images of the segments `ab` and `cd` cross, under simulation of
/// simplicity. Segments sharing an endpoint never cross.
pub fn segments_cross_sos(points: &[Point], a: u32, b: u32, c: u32, d: u32) -> bool {
    if a == c || a == d || b == c || b == d {
        return false;
    }
    orient2d_sos(points, a, b, c) != orient2d_sos(points, a, b, d)
        && orient2d_sos(points, c, d, a) != orient2d_sos(points, c, d, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_orientation_of_nearly_collinear_points() {
        // The classic failure of naive floating point: these are exactly collinear.
        let a = [0.5, 0.5];
        let b = [12.0, 12.0];
        let c = [24.0, 24.0];
        assert_eq!(orient2d(a, b, c), Sign::Zero);
        let c2 = [24.0, 24.000000000000004];
        assert_eq!(orient2d(a, b, c2), Sign::Positive);
    }

    /// Scaling by an exact power of two never changes a sign, at any magnitude
    /// (the adaptive filter alone overflows at `2^511` and underflows at `2^-540`).
    #[test]
    fn orientation_is_exact_at_every_magnitude() {
        let cases: [[Point; 3]; 4] = [
            [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
            [[0.5, 0.5], [12.0, 12.0], [24.0, 24.0]],
            [[0.5, 0.5], [12.0, 12.0], [24.0, 24.000000000000004]],
            [[3.0, -1.0], [-2.0, 5.0], [1.0, 1.0 + f64::EPSILON]],
        ];
        for pts in cases {
            let want = orient2d_exact(pts[0], pts[1], pts[2]);
            assert_eq!(orient2d(pts[0], pts[1], pts[2]), want);
            for k in [-1074 + 60, -700, -540, -301, -300, 300, 500, 501, 511, 900, 970] {
                let s = 2f64.powi(k);
                let [a, b, c] = pts.map(|p| [p[0] * s, p[1] * s]);
                if [a, b, c].iter().flatten().zip(pts.iter().flatten()).all(|(x, y)| x / s == *y) {
                    assert_eq!(orient2d(a, b, c), want, "scale 2^{k}, points {pts:?}");
                }
            }
        }
        // Subnormal and near-overflow inputs mixed with ordinary ones.
        let tiny = f64::from_bits(1);
        assert_eq!(orient2d([0.0, 0.0], [tiny, 0.0], [0.0, tiny]), Sign::Positive);
        assert_eq!(orient2d([0.0, 0.0], [f64::MAX, 0.0], [0.0, tiny]), Sign::Positive);
        assert_eq!(orient2d([-f64::MAX, -f64::MAX], [0.0, 0.0], [f64::MAX, f64::MAX]), Sign::Zero);
    }

    #[test]
    fn sos_breaks_coincident_points() {
        let pts = vec![[0.0, 0.0]; 3];
        let s = orient2d_sos(&pts, 0, 1, 2);
        assert_ne!(s, Sign::Zero);
        assert_eq!(orient2d_sos(&pts, 1, 0, 2), s.flip());
    }
}
