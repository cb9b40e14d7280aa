//! Vertex images as integers on one dyadic scale, and the simulation-of-simplicity
//! sign of a difference of products of orientations without rationals.
//!
//! THEORY §1 and [`super::exact`]: an exact tie against a crossing point `P` of
//! `ab` and `cd` is decided by the sign of the lowest-order term in `ε_s` of
//! `Φ = O(c,d,a)·O(x,y,b) − O(c,d,b)·O(x,y,a)`, with `O` the perturbed `orient2d`.
//! Two observations make this cheap:
//!
//! * every finite `f64` is `m·2^e` with `m` an integer, so on the common scale
//!   `2^S` (`S` the largest `−e` over the map's values) every vertex image is an
//!   integer vector, and every coefficient an integer: no gcds, which is where the
//!   rational expansion spent its time (docs/PERFORMANCE.md);
//! * only the lowest nonzero term of `Φ` matters, so the products are not
//!   expanded: the term products are produced in increasing exponent (cheap, at
//!   most four set bits each) and coefficients are summed only for the lowest
//!   exponents, until one is nonzero.
//!
//! Scaling the plane by `2^S` scales the perturbation variables with it: a
//! coefficient of a monomial of degree `k` in the `ε`s of a degree-`d` expression
//! is multiplied by `2^(S(d − k))`. Terms of different degrees that meet at one
//! power of `ε_s` (a carry, `ε_j² = ε_(j+1)`) are therefore brought back to the
//! common factor `2^(dS)` before they are added, so the result is the sign of the
//! unscaled expansion exactly — the same number [`super::exact::Poly`] computes
//! with rationals (the test reference below).
//!
//! The same function decides ties against a point `(1 − t)·F(a) + t·F(b)` of an
//! edge image: `q·orient2d(x, y, P) = (q − p)·O(x,y,a) + p·O(x,y,b)` for
//! `t = p/q`, a difference of products of a constant weight and an orientation.
//!
//! Complexity: O(t + g log t) exponent sums for `t ≤ 13` terms per factor and `g`
//! term products up to the deciding exponent, and one big-integer product each.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::predicates::{Point, Sign};

/// The vertex images times `2^shift`, all integers.
#[derive(Clone, Debug, Default)]
pub struct DyadicImages {
    shift: u32,
    values: Vec<[BigInt; 2]>,
}

/// `(m, e)` with `x = m · 2^e` exactly and `m` odd (or zero).
fn decode(x: f64) -> (i64, i64) {
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let fraction = (bits & ((1u64 << 52) - 1)) as i64;
    let (mut m, mut e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1i64 << 52), biased - 1075)
    };
    if m == 0 {
        return (0, 0);
    }
    let tz = m.trailing_zeros();
    m >>= tz;
    e += i64::from(tz);
    (if negative { -m } else { m }, e)
}

impl DyadicImages {
    /// The images of `values` (finite, as [`crate::map::BivariateMap`] guarantees)
    /// on the smallest common scale that makes them integers. O(V).
    pub fn new(values: &[Point]) -> DyadicImages {
        let decoded: Vec<[(i64, i64); 2]> =
            values.iter().map(|p| [decode(p[0]), decode(p[1])]).collect();
        let lowest = decoded
            .iter()
            .flatten()
            .filter(|(m, _)| *m != 0)
            .map(|&(_, e)| e)
            .min()
            .unwrap_or(0);
        let shift = u32::try_from((-lowest).max(0)).expect("f64 exponents are above -1075");
        let values = decoded
            .iter()
            .map(|c| {
                c.map(|(m, e)| {
                    let up = u32::try_from(e + i64::from(shift)).unwrap_or(0);
                    BigInt::from(m) << up
                })
            })
            .collect();
        DyadicImages { shift, values }
    }
    /// `S`: the images are `2^S · F(v)`.
    pub fn shift(&self) -> u32 {
        self.shift
    }
    /// `2^S · F(v)`.
    pub fn image(&self, v: u32) -> &[BigInt; 2] {
        &self.values[v as usize]
    }
    /// A homogeneous point `(X/W, Y/W)`, `W > 0`, as integers on this scale: a
    /// positive multiple of `(2^S X, 2^S Y, W)` (`None` if `W ≤ 0`).
    pub fn homogeneous(&self, [x, y, w]: &[BigRational; 3]) -> Option<[BigInt; 3]> {
        if !w.is_positive() {
            return None;
        }
        // A common multiple of the denominators: the largest when all are powers
        // of two (the dyadic case, every point built from `f64` data), else their
        // product.
        let dens = [x.denom(), y.denom(), w.denom()];
        let dyadic = dens.iter().all(|d| d.trailing_zeros() == Some(d.bits() - 1));
        let l = if dyadic {
            dens.iter().copied().max().cloned().unwrap_or_default()
        } else {
            dens.iter().copied().product()
        };
        let up = |q: &BigRational, shift: u32| (q.numer() * (&l / q.denom())) << shift;
        Some([up(x, self.shift), up(y, self.shift), up(w, 0)])
    }
    /// The unperturbed `orient2d(F(p), F(q), F(r))` times `2^(2S)`.
    fn orient_constant(&self, p: u32, q: u32, r: u32) -> BigInt {
        let ([px, py], [qx, qy], [rx, ry]) = (self.image(p), self.image(q), self.image(r));
        (qx - px) * (ry - py) - (qy - py) * (rx - px)
    }
    /// The crossing point of the unperturbed images of `ab` and `cd` in the form
    /// of [`DyadicImages::homogeneous`]: `X = O(c,d,a)·b_x − O(c,d,b)·a_x`,
    /// `Y` likewise, `W = O(c,d,a) − O(c,d,b)` on this scale (`2^(2S)` times
    /// `(2^S X, 2^S Y, W)`), signs normalised to `W > 0`; `None` when `W = 0`
    /// (collinear images, left to the perturbed expansion).
    pub fn crossing(&self, a: u32, b: u32, c: u32, d: u32) -> Option<[BigInt; 3]> {
        let (oa, ob) = (self.orient_constant(c, d, a), self.orient_constant(c, d, b));
        let w = &oa - &ob;
        if w.is_zero() {
            return None;
        }
        let ([ax, ay], [bx, by]) = (self.image(a), self.image(b));
        let k = [&oa * bx - &ob * ax, &oa * by - &ob * ay, w];
        Some(if k[2].is_negative() { k.map(|x| -x) } else { k })
    }
    /// An `f64` approximation of the point `P` of [`DyadicImages::homogeneous`]
    /// form and half-widths `δ` with `P` inside `approx ± δ`, checked exactly
    /// (`None` when an approximation overflows): the floating-point filter of
    /// [`super::exact::Probe::orient`].
    pub fn approx(&self, [x, y, w]: &[BigInt; 3]) -> (Point, Option<[f64; 2]>) {
        let approx = [quotient(x, w, self.shift), quotient(y, w, self.shift)];
        let mut delta = [0.0; 2];
        for (k, num) in [x, y].into_iter().enumerate() {
            let d = approx[k].abs() * 2f64.powi(-40) + 2f64.powi(-1000);
            let (lo, hi) = (approx[k] - d, approx[k] + d);
            if !lo.is_finite() || !hi.is_finite() {
                return (approx, None);
            }
            // lo ≤ num / (2^S w) ≤ hi with w > 0.
            let scaled = |v: f64| -> std::cmp::Ordering {
                let (m, e) = decode(v);
                let t = e + i64::from(self.shift);
                let left = BigInt::from(m) * w;
                if t >= 0 {
                    (left << t).cmp(num)
                } else {
                    left.cmp(&(num << (-t)))
                }
            };
            if scaled(lo).is_gt() || scaled(hi).is_lt() {
                return (approx, None);
            }
            delta[k] = 2.0 * d;
        }
        (approx, Some(delta))
    }
    /// The sign of the unperturbed `orient2d(F(x), F(y), P)` for `P` given by
    /// [`DyadicImages::homogeneous`] (or any positive multiple of it):
    /// `W · orient2d = (y − x) × (P·W − x·W)`, four products of integers.
    pub fn orient_against(&self, x: u32, y: u32, [px, py, w]: &[BigInt; 3]) -> Sign {
        let ([xx, xy], [yx, yy]) = (self.image(x), self.image(y));
        let c = (yx - xx) * (py - xy * w) - (yy - xy) * (px - xx * w);
        sign_of(&c)
    }
}

/// `n / (d · 2^shift)` in `f64` (`d > 0`), to about one ulp: the integer
/// quotient carries 64 significant bits before the conversion.
fn quotient(n: &BigInt, d: &BigInt, shift: u32) -> f64 {
    if n.is_zero() {
        return 0.0;
    }
    let k = 64 + d.bits() as i64 - n.bits() as i64;
    let q = if k >= 0 { (n << k) / d } else { n / (d << (-k)) };
    let mut v = q.to_f64().unwrap_or(f64::NAN);
    // Multiply by 2^(−k − shift) in steps that stay within the exponent range.
    let mut e = -k - i64::from(shift);
    while e != 0 {
        let step = e.clamp(-1000, 1000);
        v *= 2f64.powi(step as i32);
        e -= step;
    }
    v
}

/// An SoS exponent (a natural number) with at most four set bits, stored as
/// `bit + 1` in decreasing order and padded with zeros, so that the derived
/// lexicographic order of the array is the numeric order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
struct Exp4([u32; 4]);

impl Exp4 {
    fn variable(k: u32) -> Exp4 {
        Exp4([k + 1, 0, 0, 0])
    }
    fn pair(j: u32, k: u32) -> Exp4 {
        let (hi, lo) = (j.max(k), j.min(k));
        debug_assert!(hi != lo, "orientation monomials have distinct variables");
        Exp4([hi + 1, lo + 1, 0, 0])
    }
    /// `self + 2^k`, carrying; `None` past four set bits.
    fn add_bit(self, k: u32) -> Option<Exp4> {
        let mut bits = self.0;
        let mut code = k + 1;
        loop {
            if let Some(i) = bits.iter().position(|&b| b == code) {
                bits.copy_within(i + 1.., i);
                bits[3] = 0;
                code += 1;
                continue;
            }
            if bits[3] != 0 {
                return None;
            }
            let at = bits.iter().position(|&b| b < code)?;
            bits.copy_within(at..3, at + 1);
            bits[at] = code;
            return Some(Exp4(bits));
        }
    }
    fn add(self, other: Exp4) -> Option<Exp4> {
        other
            .0
            .iter()
            .take_while(|&&b| b != 0)
            .try_fold(self, |acc, &b| acc.add_bit(b - 1))
    }
}

/// One term `c · ε_s^e` of a perturbed quantity on the dyadic scale; `degree` is
/// the number of perturbation variables in the monomial (for the rescaling).
#[derive(Clone, Debug, PartialEq)]
struct Term {
    exp: Exp4,
    degree: u8,
    coeff: BigInt,
}

/// A perturbed quantity on the dyadic scale — an orientation of three vertex
/// images, or a constant weight —: terms in increasing exponent, nonzero
/// coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaledPoly(Vec<Term>);

/// The sign of an exact number (a big integer or rational).
pub fn sign_of<T: Signed>(c: &T) -> Sign {
    if c.is_positive() {
        Sign::Positive
    } else if c.is_negative() {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

impl ScaledPoly {
    /// A constant (a weight, not moved by the perturbation nor scaled with the
    /// plane).
    pub fn constant(c: BigInt) -> ScaledPoly {
        let terms = if c.is_zero() {
            Vec::new()
        } else {
            vec![Term { exp: Exp4::default(), degree: 0, coeff: c }]
        };
        ScaledPoly(terms)
    }
    /// `O = P×Q + Q×R + R×P` with `U×V = U_x V_y − U_y V_x` and each coordinate
    /// moved by its own variable (`2v` for `f`, `2v + 1` for `g`): a constant, six
    /// linear terms (differences of coordinates) and six products of two variables
    /// (`±1`). `None` unless the vertices are distinct.
    pub fn orient(images: &DyadicImages, p: u32, q: u32, r: u32) -> Option<ScaledPoly> {
        if p == q || q == r || p == r {
            return None;
        }
        let ([px, py], [qx, qy], [rx, ry]) = (images.image(p), images.image(q), images.image(r));
        let constant = (qx - px) * (ry - py) - (qy - py) * (rx - px);
        let (xv, yv) = (|v: u32| 2 * v, |v: u32| 2 * v + 1);
        let linear = [
            (xv(p), qy - ry),
            (yv(p), rx - qx),
            (xv(q), ry - py),
            (yv(q), px - rx),
            (xv(r), py - qy),
            (yv(r), qx - px),
        ];
        let quadratic = [
            (xv(p), yv(q), 1),
            (yv(p), xv(q), -1),
            (xv(q), yv(r), 1),
            (yv(q), xv(r), -1),
            (xv(r), yv(p), 1),
            (yv(r), xv(p), -1),
        ];
        let mut terms = Vec::with_capacity(13);
        terms.push(Term { exp: Exp4::default(), degree: 0, coeff: constant });
        terms.extend(linear.into_iter().map(|(k, c)| Term {
            exp: Exp4::variable(k),
            degree: 1,
            coeff: c,
        }));
        terms.extend(quadratic.into_iter().map(|(j, k, c)| Term {
            exp: Exp4::pair(j, k),
            degree: 2,
            coeff: BigInt::from(c),
        }));
        // Distinct vertices give distinct monomials, so no two terms merge.
        terms.retain(|t| !t.coeff.is_zero());
        terms.sort_unstable_by_key(|t| t.exp);
        Some(ScaledPoly(terms))
    }
    /// The sign for all small enough `ε_s > 0` (never zero for an orientation:
    /// its quadratic terms are `±1`).
    pub fn sign(&self) -> Sign {
        self.0.first().map_or(Sign::Zero, |t| sign_of(&t.coeff))
    }
}

/// The sign of the lowest-order term of `a·b − c·d` (module doc); `None` if an
/// exponent would need more than four set bits (never for products of two
/// orientations or of a weight and an orientation; the caller then expands with
/// rationals).
///
/// The term products of each side are produced in increasing exponent by the
/// sorted-sums merge (exponents add as natural numbers, so `e_i + f_j` grows with
/// `j` for each `i`): a heap holds the next product of each row, and a group of
/// equal exponents is summed as soon as it is complete.
pub fn product_difference_sign(
    shift: u32,
    a: &ScaledPoly,
    b: &ScaledPoly,
    c: &ScaledPoly,
    d: &ScaledPoly,
) -> Option<Sign> {
    let sides = [(&a.0, &b.0), (&c.0, &d.0)];
    // (exponent, side, row i, column j), least first.
    let mut heap = BinaryHeap::with_capacity(a.0.len() + c.0.len());
    for (side, (left, right)) in sides.iter().enumerate() {
        if let Some(first) = right.first() {
            for (i, s) in left.iter().enumerate() {
                heap.push(Reverse((s.exp.add(first.exp)?, side, i, 0usize)));
            }
        }
    }
    let mut group: Vec<(u8, bool, &Term, &Term)> = Vec::new();
    while let Some(&Reverse((lowest, ..))) = heap.peek() {
        group.clear();
        while let Some(&Reverse((e, side, i, j))) = heap.peek() {
            if e != lowest {
                break;
            }
            heap.pop();
            let (left, right) = sides[side];
            let (s, t) = (&left[i], &right[j]);
            group.push((s.degree + t.degree, side == 1, s, t));
            if let Some(next) = right.get(j + 1) {
                heap.push(Reverse((s.exp.add(next.exp)?, side, i, j + 1)));
            }
        }
        let min_degree = group.iter().map(|g| g.0).min().unwrap_or(0);
        let mut sum = BigInt::zero();
        for &(degree, negated, s, t) in &group {
            let product = (&s.coeff * &t.coeff) << (shift * u32::from(degree - min_degree));
            if negated {
                sum -= product;
            } else {
                sum += product;
            }
        }
        if !sum.is_zero() {
            return Some(sign_of(&sum));
        }
    }
    Some(Sign::Zero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bivariate::exact::{ExactMap, Poly};
    use crate::map::BivariateMap;

    #[test]
    fn decoding_is_exact() {
        for x in [0.0, -0.0, 1.0, -3.0, 0.375, 1e-300, -2.5e300, f64::MIN_POSITIVE / 8.0, 0.1] {
            let (m, e) = decode(x);
            let back = crate::bivariate::exact::rational(x);
            let ours = num_rational::BigRational::from_integer(BigInt::from(m))
                * num_rational::BigRational::from_integer(BigInt::from(2)).pow(e as i32);
            assert_eq!(back, ours, "{x}");
        }
    }

    #[test]
    fn exponents_add_like_natural_numbers() {
        let n = |e: Exp4| -> u128 {
            e.0.iter().take_while(|&&b| b != 0).map(|&b| 1u128 << (b - 1)).sum()
        };
        let all: Vec<Exp4> = (0..9)
            .flat_map(|j| (0..9).map(move |k| (j, k)))
            .map(|(j, k)| if j == k { Exp4::variable(j) } else { Exp4::pair(j, k) })
            .collect();
        for &x in &all {
            for &y in &all {
                let s = x.add(y).unwrap();
                assert_eq!(n(s), n(x) + n(y), "{x:?} + {y:?}");
                assert_eq!(x.cmp(&y), n(x).cmp(&n(y)), "{x:?} vs {y:?}");
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn crossing_approximations_are_certified(
            vals in proptest::collection::vec((-1e3f64..1e3, -1e3f64..1e3), 4),
            exps in proptest::collection::vec(-60i32..60, 4),
        ) {
            // Values spread over many binades, so the common scale is far from
            // each value's own: the approximation must still be the exact
            // crossing point to well within its certified half-width.
            let points: Vec<Point> = vals
                .iter()
                .zip(&exps)
                .map(|(&(x, y), &e)| [x * 2f64.powi(e), y])
                .collect();
            let images = DyadicImages::new(&points);
            let Some(k) = images.crossing(0, 1, 2, 3) else { return Ok(()); };
            let r = crate::bivariate::exact::rational;
            let q: Vec<[num_rational::BigRational; 2]> = points.iter().map(|p| [r(p[0]), r(p[1])]).collect();
            let o = |c: usize, d: usize, p: usize| {
                (&q[d][0] - &q[c][0]) * (&q[p][1] - &q[c][1]) - (&q[d][1] - &q[c][1]) * (&q[p][0] - &q[c][0])
            };
            let (oa, ob) = (o(2, 3, 0), o(2, 3, 1));
            let w = &oa - &ob;
            let exact = [0, 1].map(|i| (&oa * &q[1][i] - &ob * &q[0][i]) / &w);
            let (approx, delta) = images.approx(&k);
            let delta = delta.expect("moderate values are certified");
            for i in 0..2 {
                let err = (r(approx[i]) - &exact[i]).abs();
                proptest::prop_assert!(err <= r(delta[i] / 2.0), "{} vs {}", approx[i], exact[i]);
                let nearest = exact[i].to_f64().unwrap();
                proptest::prop_assert!((approx[i] - nearest).abs() <= 4.0 * f64::EPSILON * nearest.abs());
            }
        }
    }

    /// The rational expansion of [`super::super::exact`], term by term.
    fn by_rationals(ex: &ExactMap, [a, b, c, d]: [u32; 4], x: u32, y: u32) -> Sign {
        let full: Poly = ex
            .orient_poly(c, d, a)
            .mul(&ex.orient_poly(x, y, b))
            .sub(&ex.orient_poly(c, d, b).mul(&ex.orient_poly(x, y, a)));
        full.sign()
    }

    proptest::proptest! {
        #[test]
        fn product_differences_agree_with_the_rational_expansion(
            vals in proptest::collection::vec((0u8..3, 0u8..3), 12),
            scale in proptest::sample::select(vec![1.0, 0.25, 3.0 / 1024.0, 1e-3]),
            ids in proptest::sample::subsequence((0u32..12).collect::<Vec<_>>(), 6),
            offset in -2i32..3,
        ) {
            // Values k·scale + offset: full of exact ties, and (for non-dyadic
            // scales like 1e-3) of values whose binary expansions differ in length,
            // so the common scale is well above the values' own.
            let points: Vec<Point> = vals
                .iter()
                .map(|&(x, y)| [x as f64 * scale + offset as f64, y as f64 * scale])
                .collect();
            let map = BivariateMap::new(points).unwrap();
            let ex = ExactMap::new(&map);
            let images = DyadicImages::new(ex.values());
            let [a, b, c, d, x, y] = [0, 1, 2, 3, 4, 5].map(|i| ids[i]);
            let o = |p, q, r| ScaledPoly::orient(&images, p, q, r).unwrap();
            let ours = product_difference_sign(
                images.shift(), &o(c, d, a), &o(x, y, b), &o(c, d, b), &o(x, y, a));
            proptest::prop_assert_eq!(ours, Some(by_rationals(&ex, [a, b, c, d], x, y)));
            proptest::prop_assert_eq!(o(a, b, c).sign(), ex.orient_poly(a, b, c).sign());
        }

        #[test]
        fn shared_variables_carry_as_in_the_rational_expansion(
            vals in proptest::collection::vec((0u8..3, 0u8..3), 5),
            scale in proptest::sample::select(vec![1.0, 0.5, 1e-3]),
            triples in proptest::collection::vec(
                proptest::sample::subsequence((0u32..5).collect::<Vec<_>>(), 3), 4),
            turn in 0usize..3,
        ) {
            // Four orientations over five vertices share variables, so products
            // meet as ε_j·ε_j = ε_(j+1) next to terms of another degree: the
            // rescaling to a common factor is what keeps the sum exact.
            let points: Vec<Point> = vals
                .iter()
                .map(|&(x, y)| [x as f64 * scale, y as f64 * scale + 1.0])
                .collect();
            let map = BivariateMap::new(points).unwrap();
            let ex = ExactMap::new(&map);
            let images = DyadicImages::new(ex.values());
            let t: Vec<[u32; 3]> = triples
                .iter()
                .map(|v| { let mut v = v.clone(); v.rotate_left(turn); [v[0], v[1], v[2]] })
                .collect();
            let o = |[p, q, r]: [u32; 3]| ScaledPoly::orient(&images, p, q, r).unwrap();
            let r = |[p, q, r]: [u32; 3]| ex.orient_poly(p, q, r);
            let full = r(t[0]).mul(&r(t[1])).sub(&r(t[2]).mul(&r(t[3])));
            let ours = product_difference_sign(images.shift(), &o(t[0]), &o(t[1]), &o(t[2]), &o(t[3]));
            proptest::prop_assert_eq!(ours, Some(full.sign()));
        }
    }
}
