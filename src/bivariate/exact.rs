//! Exact symbolic points of the range plane and the orientation predicate against them.
//!
//! THEORY §1 and §7: the oracles evaluate fibers over points that are derived from
//! the (perturbed) map — a vertex image, a point inside an edge image, the crossing
//! point of two edge images — possibly moved by a walk offset `q = p + ε u_1 + ε δ u_2`.
//! Every predicate here is exact:
//!
//! * vertex `i` is perturbed to `(x_i + ε_s^(2^(2i)), y_i + ε_s^(2^(2i+1)))`, the
//!   scheme of [`crate::predicates`] (Edelsbrunner & Mücke 1990). A quantity built
//!   from perturbed coordinates is a polynomial in the single infinitesimal `ε_s`
//!   ([`Poly`], exponents as [`Exponent`]s — natural numbers by their set bits —,
//!   coefficients exact rationals); its sign is the sign of its lowest-order
//!   nonzero coefficient;
//! * the walk infinitesimals are smaller than every power of `ε_s` (the walk circle
//!   must lie inside the generic perturbed picture), and `δ` smaller still, so the
//!   sign of `orient2d(x, y, q)` is the sign of `orient2d(x, y, p)` unless that is
//!   identically zero, then that of `cross(y − x, u_1)`, then of `cross(y − x, u_2)`.
//!   Whether `δ ≫ ε` or `δ ≪ ε` does not matter: the expansion of `p + ε(r + δ s)`
//!   has the terms `1, ε, εδ` only.
//!
//! A predicate is [`Sign::Zero`] only when `q` lies on the line through `x, y` by
//! construction (a point built on that edge, or a vertex of it): that is how the
//! fiber code recognises active edges and vertices.
//!
//! Complexity: the unperturbed value is computed first (robust's adaptive
//! `orient2d` for vertex-only tests; for a derived point a floating-point filter,
//! then integers on the map's dyadic scale, [`super::dyadic`]); exact ties
//! against a crossing or an edge point are decided from the lowest terms of a
//! difference of products of orientations ([`super::dyadic::product_difference_sign`]),
//! other derived points by the rational polynomial expansion, O(t²) for t terms.

use std::sync::{Arc, Mutex, OnceLock};

use num_bigint::BigInt;
use rustc_hash::FxHashMap as HashMap;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::dyadic::{self, DyadicImages, ScaledPoly};
use super::exponent::Exponent;
use crate::error::{Error, Result};
use crate::map::BivariateMap;
use crate::predicates::{orient2d_sos, Point, Sign};

/// An exact rational number.
pub type Rational = BigRational;

/// A polynomial in the simulation-of-simplicity infinitesimal `ε_s`: exponent → coefficient.
///
/// Exponents are natural numbers of up to `2V + 1` bits because vertex `i` moves
/// by `ε_s^(2^(2i))`; [`Exponent`] stores only their few set bits. Terms with the
/// same power of `ε_s` are merged, so [`Poly::sign`] is the true sign of the
/// perturbed quantity for all small enough `ε_s`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Poly {
    /// Increasing exponents, nonzero coefficients.
    terms: Vec<(Exponent, Rational)>,
}

/// The exact rational value of a finite `f64`.
pub fn rational(x: f64) -> Rational {
    // BivariateMap rejects non-finite values, so this never falls back.
    Rational::from_float(x).unwrap_or_else(Rational::zero)
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly::default()
    }
    /// A constant.
    pub fn constant(c: Rational) -> Poly {
        Poly::from_terms(vec![(Exponent::zero(), c)])
    }
    /// `ε_s^(2^k)`: the perturbation of SoS variable `k` (`2i` for `f` of vertex `i`, `2i + 1` for `g`).
    pub fn variable(k: u32) -> Poly {
        Poly::from_terms(vec![(Exponent::power_of_two(k), Rational::one())])
    }
    /// The polynomial of terms in any order: equal exponents merged, zeros dropped.
    fn from_terms(mut terms: Vec<(Exponent, Rational)>) -> Poly {
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        let mut merged: Vec<(Exponent, Rational)> = Vec::with_capacity(terms.len());
        for (e, c) in terms {
            match merged.last_mut() {
                Some((last, sum)) if *last == e => *sum += c,
                _ => {
                    if merged.last().is_some_and(|(_, sum)| sum.is_zero()) {
                        merged.pop();
                    }
                    merged.push((e, c));
                }
            }
        }
        if merged.last().is_some_and(|(_, sum)| sum.is_zero()) {
            merged.pop();
        }
        Poly { terms: merged }
    }
    /// Whether every coefficient is zero.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The coefficient of `ε_s^0`.
    pub fn constant_term(&self) -> Rational {
        self.coefficient(&Exponent::zero())
    }
    /// The coefficient of `ε_s^e`.
    pub fn coefficient(&self, e: &Exponent) -> Rational {
        self.terms
            .binary_search_by(|(k, _)| k.cmp(e))
            .map_or_else(|_| Rational::zero(), |i| self.terms[i].1.clone())
    }
    /// The sign for all small enough `ε_s > 0`: that of the lowest-order term.
    pub fn sign(&self) -> Sign {
        self.terms
            .first()
            .map_or(Sign::Zero, |(_, c)| dyadic::sign_of(c))
    }
    /// The exponent of the lowest-order nonzero term (`None` for zero).
    pub fn lowest_exponent(&self) -> Option<&Exponent> {
        self.terms.first().map(|(e, _)| e)
    }
    /// `self + other`.
    pub fn add(&self, other: &Poly) -> Poly {
        Poly::from_terms(self.terms.iter().chain(&other.terms).cloned().collect())
    }
    /// `self − other`.
    pub fn sub(&self, other: &Poly) -> Poly {
        self.add(&other.neg())
    }
    /// `−self`.
    pub fn neg(&self) -> Poly {
        Poly {
            terms: self
                .terms
                .iter()
                .map(|(e, c)| (e.clone(), -c.clone()))
                .collect(),
        }
    }
    /// `c · self`.
    pub fn scale(&self, c: &Rational) -> Poly {
        if c.is_zero() {
            return Poly::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(e, x)| (e.clone(), x * c)).collect(),
        }
    }
    /// `self · other`.
    pub fn mul(&self, other: &Poly) -> Poly {
        let mut terms = Vec::with_capacity(self.terms.len() * other.terms.len());
        for (e1, c1) in &self.terms {
            for (e2, c2) in &other.terms {
                terms.push((e1.add(e2), c1 * c2));
            }
        }
        Poly::from_terms(terms)
    }
}

/// A direction (or any vector) of the range plane with perturbed coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct SymVec {
    pub x: Poly,
    pub y: Poly,
}

impl SymVec {
    /// A fixed (unperturbed) rational vector.
    pub fn constant(x: Rational, y: Rational) -> SymVec {
        SymVec {
            x: Poly::constant(x),
            y: Poly::constant(y),
        }
    }
    /// `F(b) − F(a)` with perturbed vertex images.
    pub fn from_to(exact: &ExactMap, a: u32, b: u32) -> SymVec {
        let (pa, pb) = (exact.vertex(a), exact.vertex(b));
        SymVec {
            x: pb[0].sub(&pa[0]),
            y: pb[1].sub(&pa[1]),
        }
    }
    /// The vector turned a quarter clockwise: `(x, y) → (y, −x)`.
    pub fn perp_cw(&self) -> SymVec {
        SymVec {
            x: self.y.clone(),
            y: self.x.neg(),
        }
    }
    /// The vector turned a quarter counterclockwise: `(x, y) → (−y, x)`.
    pub fn perp_ccw(&self) -> SymVec {
        SymVec {
            x: self.y.neg(),
            y: self.x.clone(),
        }
    }
    /// `−self`.
    pub fn neg(&self) -> SymVec {
        SymVec {
            x: self.x.neg(),
            y: self.y.neg(),
        }
    }
    /// `self + other`.
    pub fn add(&self, other: &SymVec) -> SymVec {
        SymVec {
            x: self.x.add(&other.x),
            y: self.y.add(&other.y),
        }
    }
    /// `c · self`.
    pub fn scale(&self, c: &Rational) -> SymVec {
        SymVec {
            x: self.x.scale(c),
            y: self.y.scale(c),
        }
    }
    /// Sign of the cross product `self × other`.
    pub fn cross_sign(&self, other: &SymVec) -> Sign {
        self.x.mul(&other.y).sub(&self.y.mul(&other.x)).sign()
    }
    fn approx(&self) -> [f64; 2] {
        [
            to_f64(&self.x.constant_term()),
            to_f64(&self.y.constant_term()),
        ]
    }
}

fn to_f64(q: &Rational) -> f64 {
    q.to_f64().unwrap_or(0.0)
}

/// The map's vertex images as exact rationals, for predicates beyond `f64`.
#[derive(Clone, Debug)]
pub struct ExactMap {
    values: Vec<Point>,
    exact: Vec<[Rational; 2]>,
    /// The same images as integers on one scale, for the tie expansions.
    dyadic: DyadicImages,
}

impl ExactMap {
    /// Converts every vertex image exactly (f64 values are dyadic rationals). O(V).
    pub fn new(map: &BivariateMap) -> ExactMap {
        let values = map.values().to_vec();
        let exact = values
            .iter()
            .map(|p| [rational(p[0]), rational(p[1])])
            .collect();
        let dyadic = DyadicImages::new(&values);
        ExactMap {
            values,
            exact,
            dyadic,
        }
    }
    /// The raw `f64` images.
    pub fn values(&self) -> &[Point] {
        &self.values
    }
    /// The exact unperturbed image of vertex `v`.
    pub fn exact(&self, v: u32) -> &[Rational; 2] {
        &self.exact[v as usize]
    }
    /// The perturbed image of vertex `v` as two polynomials.
    pub fn vertex(&self, v: u32) -> [Poly; 2] {
        let [x, y] = self.exact(v).clone();
        [
            Poly::constant(x).add(&Poly::variable(2 * v)),
            Poly::constant(y).add(&Poly::variable(2 * v + 1)),
        ]
    }
    /// `orient2d(F(x), F(y), F(p))` (SoS), zero when `p` is `x` or `y`: on which
    /// side of the line `xy` an endpoint of a probe's segment lies.
    fn side(&self, x: u32, y: u32, p: u32) -> Sign {
        if p == x || p == y {
            Sign::Zero
        } else {
            self.orient(x, y, p)
        }
    }
    /// The side of the line `xy` on which every point strictly inside the
    /// perturbed segment `pq` lies, when the endpoints decide it: both on one
    /// side, or one on the line (`orient2d` is affine in the point, and such a
    /// point is a positive combination of `F(p)` and `F(q)`). `None` when the
    /// line separates them.
    fn segment_side(&self, x: u32, y: u32, p: u32, q: u32) -> Option<Sign> {
        match (self.side(x, y, p), self.side(x, y, q)) {
            (s, t) if s == t => Some(s),
            (Sign::Zero, t) => Some(t),
            (s, Sign::Zero) => Some(s),
            _ => None,
        }
    }
    /// SoS orientation of three vertex images (never zero for distinct vertices).
    pub fn orient(&self, a: u32, b: u32, c: u32) -> Sign {
        orient2d_sos(&self.values, a, b, c)
    }
    /// The perturbed `orient2d(F(a), F(b), F(c))` as a polynomial (for tests and
    /// derived points).
    pub fn orient_poly(&self, a: u32, b: u32, c: u32) -> Poly {
        let (pa, pb, pc) = (self.vertex(a), self.vertex(b), self.vertex(c));
        let (ux, uy) = (pb[0].sub(&pa[0]), pb[1].sub(&pa[1]));
        let (vx, vy) = (pc[0].sub(&pa[0]), pc[1].sub(&pa[1]));
        ux.mul(&vy).sub(&uy.mul(&vx))
    }
}

/// Where a probe point sits before its walk offsets.
#[derive(Clone, Debug, PartialEq)]
pub enum Base {
    /// The (perturbed) image of a vertex.
    Vertex(u32),
    /// A point in homogeneous coordinates `(X/W, Y/W)` with `W > 0`, built from
    /// perturbed vertex images (or constant). `W`'s constant term may vanish
    /// (a crossing of collinear overlapping images).
    Point { x: Poly, y: Poly, w: Poly },
    /// The crossing point of the perturbed images of edges `ab` and `cd`
    /// (`[a, b, c, d]`) when their unperturbed images cross in one point (`W` has a
    /// nonzero constant term): the same point as [`Probe::crossing`]'s `Point`.
    /// An exact tie against it is expanded as a product of orientations
    /// ([`Probe::orient`]), never through its homogeneous coordinates.
    Crossing([u32; 4]),
    /// The point `(1 − t)·F(a) + t·F(b)` of the perturbed image of edge `ab`
    /// (`[a, b]`, `0 < t < 1`): the same point as a `Point` with `W = 1`, its
    /// ties expanded as a weighted sum of two orientations ([`Probe::orient`]).
    Edge([u32; 2], Rational),
}

/// The perturbed `O(c,d,a)`, `O(c,d,b)` of a crossing base on the dyadic scale,
/// built on the first tie and shared by every probe offset from it; never
/// affects equality.
#[derive(Clone, Debug, Default)]
struct LazyPolys(Arc<OnceLock<Option<[ScaledPoly; 2]>>>);

impl PartialEq for LazyPolys {
    fn eq(&self, _: &LazyPolys) -> bool {
        true
    }
}

/// The unperturbed base of a point probe as integers on the map's dyadic scale
/// ([`DyadicImages::homogeneous`]), built on the first call that the
/// floating-point filter cannot decide; never affects equality.
#[derive(Clone, Debug, Default)]
struct LazyScaled(Arc<OnceLock<Option<[BigInt; 3]>>>);

impl PartialEq for LazyScaled {
    fn eq(&self, _: &LazyScaled) -> bool {
        true
    }
}

/// A probe point `q = p + ε u_1 + ε δ u_2 + …` of the range plane, exact.
///
/// Built with [`Probe::vertex`], [`Probe::on_edge`], [`Probe::crossing`] or
/// [`Probe::point`], then moved with [`Probe::offset`].
#[derive(Clone, Debug, PartialEq)]
pub struct Probe {
    base: Base,
    offsets: Vec<SymVec>,
    /// Unperturbed `(X, Y, W)` of a `Point` base — the limit as `ε_s → 0`, i.e.
    /// the coefficients at the leading power of `W` — for the fast path.
    base_const: Option<[Rational; 3]>,
    /// Unperturbed offsets, for the fast path.
    offsets_const: Vec<[Rational; 2]>,
    /// `f64` approximations of `offsets_const` with their error half-widths,
    /// for the floating-point filter on the offsets.
    offsets_approx: Vec<([f64; 2], [f64; 2])>,
    approx: Point,
    /// Half-widths `δ` with the exact unperturbed base within `approx ± δ` (checked
    /// exactly once per probe), enabling a floating-point filter; `None` if unchecked.
    filter: Option<[f64; 2]>,
    /// A short description for error messages.
    label: String,
    /// Signs of `orient(F(x), F(y), base)` that needed the polynomial expansion,
    /// shared by every probe offset from the same base (walk probes around one
    /// point repeat the same base tests).
    base_memo: BaseMemo,
    /// Vertex pairs `x < y` whose (perturbed) line contains the base by
    /// construction (the edge of an edge point, both edges of a crossing): there
    /// `orient(F(x), F(y), base)` is identically zero, which the polynomial
    /// expansion would find only at great cost.
    lines: Vec<[u32; 2]>,
    /// `O(c,d,a)`, `O(c,d,b)` of a [`Base::Crossing`], once expanded.
    lazy: LazyPolys,
    /// `base_const` as integers, once needed.
    scaled: LazyScaled,
}

/// A cache of exact base orientations keyed by `(x, y)`; it never affects
/// equality (it only holds values that are functions of the base).
#[derive(Clone, Debug, Default)]
struct BaseMemo(Arc<Mutex<HashMap<(u32, u32), Sign>>>);

impl PartialEq for BaseMemo {
    fn eq(&self, _: &BaseMemo) -> bool {
        true
    }
}

impl BaseMemo {
    fn get_or(&self, key: (u32, u32), f: impl FnOnce() -> Sign) -> Sign {
        if let Some(&s) = self.lock().get(&key) {
            return s;
        }
        let s = f();
        self.lock().insert(key, s);
        s
    }
    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<(u32, u32), Sign>> {
        // A poisoned lock only means another thread panicked mid-insert of a
        // value that is a pure function of the key: the map is still valid.
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl Probe {
    fn from_base(base: Base, approx: Point, label: String) -> Probe {
        let base_const = match &base {
            Base::Point { x, y, w } => {
                Some([x.constant_term(), y.constant_term(), w.constant_term()])
            }
            Base::Edge(..) => {
                unreachable!("edge bases are built by Probe::on_edge with their constants")
            }
            Base::Vertex(_) | Base::Crossing(_) => None,
        };
        Probe::from_parts(base, base_const, approx, label)
    }
    fn from_parts(
        base: Base,
        base_const: Option<[Rational; 3]>,
        approx: Point,
        label: String,
    ) -> Probe {
        let filter = base_const.as_ref().and_then(|c| certify_approx(c, approx));
        Probe {
            base,
            offsets: Vec::new(),
            base_const,
            offsets_const: Vec::new(),
            offsets_approx: Vec::new(),
            approx,
            filter,
            label,
            base_memo: BaseMemo::default(),
            lines: Vec::new(),
            lazy: LazyPolys::default(),
            scaled: LazyScaled::default(),
        }
    }
    fn on_lines(mut self, lines: &[[u32; 2]]) -> Probe {
        self.lines = lines.iter().map(|&[x, y]| [x.min(y), x.max(y)]).collect();
        self
    }

    /// The image of vertex `v`.
    pub fn vertex(exact: &ExactMap, v: u32) -> Probe {
        Probe::from_base(
            Base::Vertex(v),
            exact.values()[v as usize],
            format!("F({v})"),
        )
    }

    /// The point `(1 − t) F(a) + t F(b)` of the perturbed edge image, `0 < t < 1`.
    pub fn on_edge(exact: &ExactMap, a: u32, b: u32, t: &Rational) -> Result<Probe> {
        if !(t.is_positive() && t < &Rational::one()) || a == b {
            return Err(Error::Input(format!(
                "edge point needs 0 < t < 1 and a != b (t = {t}, edge {a}-{b})"
            )));
        }
        let s = Rational::one() - t;
        let (ea, eb) = (exact.exact(a), exact.exact(b));
        let x = &s * &ea[0] + t * &eb[0];
        let y = &s * &ea[1] + t * &eb[1];
        let approx = [to_f64(&x), to_f64(&y)];
        let base = Base::Edge([a, b], t.clone());
        let constants = Some([x, y, Rational::one()]);
        Ok(Probe::from_parts(base, constants, approx, format!("{a}-{b}@{t}")).on_lines(&[[a, b]]))
    }

    /// The crossing point of the perturbed images of edges `ab` and `cd`.
    ///
    /// `P = O(c,d,a)·F(b) − O(c,d,b)·F(a)`, `W = O(c,d,a) − O(c,d,b)`, with `O` the
    /// perturbed `orient2d`. Fails when the (perturbed) segments do not cross.
    pub fn crossing(exact: &ExactMap, a: u32, b: u32, c: u32, d: u32) -> Result<Probe> {
        if !crate::predicates::segments_cross_sos(exact.values(), a, b, c, d) {
            return Err(Error::Input(format!(
                "the images of edges {a}-{b} and {c}-{d} do not cross"
            )));
        }
        let label = format!("{a}-{b}x{c}-{d}");
        if let Some(k) = exact.dyadic.crossing(a, b, c, d) {
            // W's lowest term is its constant term: no division by a power of ε_s,
            // and the sign normalisation is that of the constant term. The point
            // stays in integers (no rationals are built for it).
            let (approx, filter) = exact.dyadic.approx(&k);
            let base = Base::Crossing([a, b, c, d]);
            let mut p = Probe::from_parts(base, None, approx, label).on_lines(&[[a, b], [c, d]]);
            p.filter = filter;
            p.scaled = LazyScaled(Arc::new(OnceLock::from(Some(k))));
            return Ok(p);
        }
        let ([x, y, w], limit) = crossing_polys(exact, a, b, c, d)?;
        let approx = [
            to_f64(&(&limit[0] / &limit[2])),
            to_f64(&(&limit[1] / &limit[2])),
        ];
        let base = Base::Point { x, y, w };
        Ok(Probe::from_parts(base, Some(limit), approx, label).on_lines(&[[a, b], [c, d]]))
    }

    /// A fixed rational point (not moved by the perturbation).
    pub fn point(x: Rational, y: Rational) -> Probe {
        let approx = [to_f64(&x), to_f64(&y)];
        Probe::from_base(
            Base::Point {
                x: Poly::constant(x),
                y: Poly::constant(y),
                w: Poly::constant(Rational::one()),
            },
            approx,
            "point".into(),
        )
    }

    /// This probe moved by the next, infinitesimally smaller offset: `q + ε^(k) u`.
    pub fn offset(&self, u: SymVec) -> Probe {
        let mut p = self.clone();
        let uc = [u.x.constant_term(), u.y.constant_term()];
        p.offsets_approx.push(approx_with_error(&uc));
        p.offsets_const.push(uc);
        p.offsets.push(u);
        p
    }

    /// The base point.
    pub fn base(&self) -> &Base {
        &self.base
    }
    /// The offsets, largest first.
    pub fn offsets(&self) -> &[SymVec] {
        &self.offsets
    }
    /// The base vertex, when the probe sits exactly on a vertex image (no offsets).
    pub fn at_vertex(&self) -> Option<u32> {
        match self.base {
            Base::Vertex(v) if self.offsets.is_empty() => Some(v),
            _ => None,
        }
    }
    /// An `f64` approximation of the base point (for output geometry and
    /// conservative bounding-box culling only, never for predicates).
    pub fn approx(&self) -> Point {
        self.approx
    }
    /// An `f64` point near the probe: the base moved by `h·u_1 + h²·u_2 + …`, for
    /// drawing fibers over walk points.
    pub fn approx_offset(&self, h: f64) -> Point {
        let mut p = self.approx;
        let mut s = h;
        for u in &self.offsets {
            let a = u.approx();
            p[0] += s * a[0];
            p[1] += s * a[1];
            s *= h;
        }
        p
    }
    /// A short description, for error messages.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// The sign of `orient2d(F(x), F(y), base)` for a point base, by the
    /// polynomial expansion (the exact ties of the fast path).
    ///
    /// For a crossing of `ab` and `cd` the homogeneous point is
    /// `(O(c,d,a)·F(b) − O(c,d,b)·F(a)) / W`, `W = O(c,d,a) − O(c,d,b)`, and
    /// `orient2d` is affine in the point, so
    /// `W · orient2d(F(x), F(y), P) = O(c,d,a)·O(x,y,b) − O(c,d,b)·O(x,y,a)`:
    /// four orientation polynomials of a few terms each instead of the degree-5
    /// expansion through `X, Y, W`. `W` has the sign of `O(c,d,a)` (the two
    /// orientations have opposite signs on a crossing), its lowest term. Before
    /// that, the signs of `O(x,y,·)` at the four endpoints (closed-form SoS)
    /// decide unless the line `xy` separates both edges' endpoints. An edge
    /// point `(1 − t)F(a) + tF(b)` is the same with one segment and the weights
    /// `1 − t`, `t`. Both are decided in integers, lowest terms only
    /// ([`dyadic::product_difference_sign`]); the rational expansion is kept for
    /// the general `Point` base and for inputs outside that function's reach.
    fn base_sign_expanded(&self, exact: &ExactMap, x: u32, y: u32) -> Sign {
        match &self.base {
            Base::Point { x: px, y: py, w } => {
                let (vx, vy) = (exact.vertex(x), exact.vertex(y));
                let dx = vy[0].sub(&vx[0]);
                let dy = vy[1].sub(&vx[1]);
                let full = dx
                    .mul(&py.sub(&vx[1].mul(w)))
                    .sub(&dy.mul(&px.sub(&vx[0].mul(w))));
                full.sign()
            }
            Base::Edge([a, b], t) => {
                let (a, b) = (*a, *b);
                if let Some(s) = exact.segment_side(x, y, a, b) {
                    return s;
                }
                // t = p/q: q·orient2d(x, y, P) = (q − p)·O(x,y,a) − (−p)·O(x,y,b).
                let images = &exact.dyadic;
                let (p, q) = (t.numer(), t.denom());
                if let (Some(xa), Some(xb)) = (
                    ScaledPoly::orient(images, x, y, a),
                    ScaledPoly::orient(images, x, y, b),
                ) {
                    let (wa, wb) = (ScaledPoly::constant(q - p), ScaledPoly::constant(-p));
                    if let Some(s) = dyadic::product_difference_sign(images.shift(), &wa, &xa, &wb, &xb) {
                        return s;
                    }
                }
                exact
                    .orient_poly(x, y, a)
                    .scale(&(Rational::one() - t))
                    .add(&exact.orient_poly(x, y, b).scale(t))
                    .sign()
            }
            &Base::Crossing([a, b, c, d]) => {
                // The crossing point is strictly inside both perturbed segments.
                if let Some(s) = exact.segment_side(x, y, a, b).or_else(|| exact.segment_side(x, y, c, d)) {
                    return s;
                }
                let images = &exact.dyadic;
                let orient = |p, q, r| ScaledPoly::orient(images, p, q, r);
                let pair = self
                    .lazy
                    .0
                    .get_or_init(|| Some([orient(c, d, a)?, orient(c, d, b)?]));
                // On the integer scale, only the lowest terms of the products.
                if let (Some([oa, ob]), Some(xb), Some(xa)) = (pair, orient(x, y, b), orient(x, y, a)) {
                    if let Some(s) = dyadic::product_difference_sign(images.shift(), oa, &xb, ob, &xa) {
                        return s.flip_if(oa.sign() == Sign::Negative);
                    }
                }
                // Shared vertices (not reached from the walks): the rational expansion.
                let oa = exact.orient_poly(c, d, a);
                let full = oa
                    .mul(&exact.orient_poly(x, y, b))
                    .sub(&exact.orient_poly(c, d, b).mul(&exact.orient_poly(x, y, a)));
                full.sign().flip_if(oa.sign() == Sign::Negative)
            }
            Base::Vertex(_) => unreachable!("vertex bases are decided by orient2d_sos"),
        }
    }

    /// The sign [`Self::orient`] gives, when the floating-point filter proves it
    /// from the unperturbed base alone (a nonzero sign there, which neither the
    /// perturbation nor the offsets can change); `None` when only the exact path
    /// can tell, and for vertex bases. No allocation and no memo: for culling
    /// tetrahedra before their exact tests.
    pub fn orient_filtered(&self, exact: &ExactMap, x: u32, y: u32) -> Option<Sign> {
        let delta = self.filter?;
        if matches!(self.base, Base::Vertex(_)) || self.lines.contains(&[x.min(y), x.max(y)]) {
            return None;
        }
        let v = exact.values();
        filtered_orient(v[x as usize], v[y as usize], self.approx, delta)
    }

    /// Exact sign of `orient2d(F(x), F(y), q)` (see the module doc for the order of
    /// the infinitesimals). Zero only when `q` is on the line by construction.
    pub fn orient(&self, exact: &ExactMap, x: u32, y: u32) -> Sign {
        let base = match &self.base {
            Base::Vertex(v) => {
                if *v == x || *v == y {
                    Sign::Zero
                } else {
                    exact.orient(x, y, *v)
                }
            }
            Base::Point { .. } | Base::Crossing(_) | Base::Edge(..)
                if self.lines.contains(&[x.min(y), x.max(y)]) =>
            {
                Sign::Zero
            }
            Base::Point { .. } | Base::Crossing(_) | Base::Edge(..) => 'point: {
                if let Some(delta) = self.filter {
                    let v = exact.values();
                    if let Some(s) =
                        filtered_orient(v[x as usize], v[y as usize], self.approx, delta)
                    {
                        break 'point s;
                    }
                }
                let scaled = self.scaled.0.get_or_init(|| {
                    self.base_const.as_ref().and_then(|c| exact.dyadic.homogeneous(c))
                });
                let s = match (scaled, &self.base_const) {
                    // Integers on one scale: no gcds.
                    (Some(p), _) => exact.dyadic.orient_against(x, y, p),
                    (None, Some([cx, cy, cw])) => {
                        let (ex, ey) = (exact.exact(x), exact.exact(y));
                        let dx = &ey[0] - &ex[0];
                        let dy = &ey[1] - &ex[1];
                        dyadic::sign_of(&(&dx * (cy - &ex[1] * cw) - &dy * (cx - &ex[0] * cw)))
                    }
                    (None, None) => unreachable!("point probes keep their unperturbed base"),
                };
                if s != Sign::Zero {
                    s
                } else {
                    self.base_memo
                        .get_or((x, y), || self.base_sign_expanded(exact, x, y))
                }
            }
        };
        if base != Sign::Zero {
            return base;
        }
        let v = exact.values();
        for ((u, uc), (ua, ud)) in self.offsets.iter().zip(&self.offsets_const).zip(&self.offsets_approx) {
            if let Some(s) = filtered_cross(v[x as usize], v[y as usize], *ua, *ud) {
                return s;
            }
            let (ex, ey) = (exact.exact(x), exact.exact(y));
            let c = (&ey[0] - &ex[0]) * &uc[1] - (&ey[1] - &ex[1]) * &uc[0];
            let mut s = dyadic::sign_of(&c);
            if s == Sign::Zero {
                let d = SymVec::from_to(exact, x, y);
                // An offset along the line itself (the common case at a vertex
                // base) has cross product zero identically: no expansion needed.
                if d == *u || d == u.neg() {
                    continue;
                }
                s = d.cross_sign(u);
            }
            if s != Sign::Zero {
                return s;
            }
        }
        Sign::Zero
    }
}

/// `X, Y, W` (with `W > 0`) of the crossing point of the perturbed images of `ab`
/// and `cd`: `P = O(c,d,a)·F(b) − O(c,d,b)·F(a)`, `W = O(c,d,a) − O(c,d,b)`, and
/// their coefficients at the leading power of `W`: the limit point as `ε_s → 0`.
/// O(t²) polynomial work for t terms.
fn crossing_polys(
    exact: &ExactMap,
    a: u32,
    b: u32,
    c: u32,
    d: u32,
) -> Result<([Poly; 3], [Rational; 3])> {
    let oa = exact.orient_poly(c, d, a);
    let ob = exact.orient_poly(c, d, b);
    let (pa, pb) = (exact.vertex(a), exact.vertex(b));
    let mut x = oa.mul(&pb[0]).sub(&ob.mul(&pa[0]));
    let mut y = oa.mul(&pb[1]).sub(&ob.mul(&pa[1]));
    let mut w = oa.sub(&ob);
    // W has the sign of O(c,d,a) (the two orientations differ); keep W > 0.
    if w.sign() == Sign::Negative {
        x = x.neg();
        y = y.neg();
        w = w.neg();
    }
    if w.sign() != Sign::Positive {
        return Err(Error::Internal(format!(
            "degenerate crossing of {a}-{b} and {c}-{d}"
        )));
    }
    // When the unperturbed images are collinear and overlap, X, Y and W all
    // vanish at ε_s = 0 and the crossing point is the ratio of their leading
    // terms, which can be anywhere on the overlap (an endpoint of either edge,
    // not necessarily F(a)). Dividing X, Y, W by the leading power of W (a
    // positive factor: the point is unchanged) would give W a nonzero constant
    // term, so the coefficients at that power are the limit point as ε_s → 0:
    // the `f64` approximation used for bounding-box culling, and the base of
    // the fast path and the floating-point filter. The polynomials themselves
    // stay undivided: every orientation against the point is linear in
    // (X, Y, W) jointly, so the positive factor does not change its sign. X and
    // Y have no lower-order terms than W because the point stays on the
    // bounded segment.
    let lead = w
        .lowest_exponent()
        .cloned()
        .expect("W is positive, so nonzero");
    if [&x, &y].iter().any(|p| p.lowest_exponent().is_some_and(|l| l < &lead)) {
        return Err(Error::Internal(format!(
            "crossing of {a}-{b} and {c}-{d}: the homogeneous crossing point is unbounded as ε → 0"
        )));
    }
    let limit = [x.coefficient(&lead), y.coefficient(&lead), w.coefficient(&lead)];
    Ok(([x, y, w], limit))
}

/// Half-widths `δ` such that the exact point `(X/W, Y/W)` lies within `approx ± δ`,
/// verified with exact rationals; `None` when `W ≤ 0` or the check fails.
fn certify_approx(c: &[Rational; 3], approx: Point) -> Option<[f64; 2]> {
    let [x, y, w] = c;
    if !w.is_positive() || !approx[0].is_finite() || !approx[1].is_finite() {
        return None;
    }
    let mut delta = [0.0; 2];
    for (k, num) in [x, y].into_iter().enumerate() {
        let d = approx[k].abs() * 2f64.powi(-40) + 2f64.powi(-1000);
        let (lo, hi) = (approx[k] - d, approx[k] + d);
        // Near f64::MAX the interval overflows; `rational` would read ∞ as 0.
        if !lo.is_finite() || !hi.is_finite() {
            return None;
        }
        let (lo, hi) = (rational(lo), rational(hi));
        // lo <= num / w <= hi, with w > 0.
        if &(lo * w) > num || &(hi * w) < num {
            return None;
        }
        // The rounding of approx ± d only widened the interval we checked against.
        delta[k] = 2.0 * d;
    }
    Some(delta)
}

/// The sign of `orient2d(x, y, q)` for the unperturbed base `q` by floating point,
/// when an error bound proves it; `None` otherwise.
fn filtered_orient(x: Point, y: Point, q: Point, delta: [f64; 2]) -> Option<Sign> {
    filtered_cross_sign(y[0] - x[0], y[1] - x[1], q[0] - x[0], q[1] - x[1], delta)
}

/// The sign of `d × t` for `d = (dx, dy)` and `t = (tx, ty)` each computed by one
/// rounded subtraction (relative error 2^-53) from exact data, the exact `t`
/// uncertain by `δ` besides, when floating point proves it.
fn filtered_cross_sign(dx: f64, dy: f64, tx: f64, ty: f64, delta: [f64; 2]) -> Option<Sign> {
    let d = dx * ty - dy * tx;
    // |true − computed| ≤ |dx|δy + |dy|δx (the uncertainty of t) plus the
    // rounding of this evaluation (a few ulps of the terms; 1e-15 is generous),
    // plus 2^-1000 for products that underflow (each loses at most 2^-1075
    // absolutely, which no relative bound covers: tiny maps must not get a sign
    // from rounding noise).
    let bound = dx.abs() * delta[1]
        + dy.abs() * delta[0]
        + 1e-15 * (dx.abs() * ty.abs() + dy.abs() * tx.abs())
        + 2f64.powi(-1000);
    if !d.is_finite() || !bound.is_finite() {
        return None;
    }
    if d > 2.0 * bound {
        Some(Sign::Positive)
    } else if d < -2.0 * bound {
        Some(Sign::Negative)
    } else {
        None
    }
}

/// `(u, δ)` with the exact `uc` within `u ± δ`: `to_f64` of a rational is within
/// a few ulps (2^-50 relative is generous) or, near underflow, 2^-1060 absolute;
/// a value that does not convert gets an infinite width (the filter declines).
fn approx_with_error(uc: &[Rational; 2]) -> ([f64; 2], [f64; 2]) {
    let u = [to_f64(&uc[0]), to_f64(&uc[1])];
    let width = |x: f64| if x.is_finite() { x.abs() * 2f64.powi(-50) + 2f64.powi(-1060) } else { f64::INFINITY };
    (u, [width(u[0]), width(u[1])])
}

/// The sign of the unperturbed `(F(y) − F(x)) × u` when floating point proves it,
/// the exact `u` within `u ± δ`.
fn filtered_cross(x: Point, y: Point, u: [f64; 2], delta: [f64; 2]) -> Option<Sign> {
    filtered_cross_sign(y[0] - x[0], y[1] - x[1], u[0], u[1], delta)
}

/// Exact sign of `orient2d` of three vertex images computed by the polynomial
/// engine (used by tests to cross-check [`crate::predicates::orient2d_sos`]).
pub fn orient_by_expansion(exact: &ExactMap, a: u32, b: u32, c: u32) -> Sign {
    exact.orient_poly(a, b, c).sign()
}

/// An exact rational from a numerator and denominator.
pub fn ratio(n: i64, d: i64) -> Rational {
    Rational::new(BigInt::from(n), BigInt::from(d))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first implementation of the expansion, kept as the test reference:
    /// exponents as big integers in a B-tree, crossing points through their
    /// homogeneous coordinates divided by the leading power of `W`.
    mod reference {
        use super::super::{rational, Rational};
        use crate::predicates::{Point, Sign};
        use num_bigint::BigUint;
        use num_traits::{One, Signed, Zero};
        use std::collections::BTreeMap;

        #[derive(Clone, Default)]
        pub struct Poly(pub BTreeMap<BigUint, Rational>);

        impl Poly {
            fn add_term(&mut self, e: BigUint, c: Rational) {
                let sum = self.0.remove(&e).unwrap_or_else(Rational::zero) + c;
                if !sum.is_zero() {
                    self.0.insert(e, sum);
                }
            }
            pub fn constant(c: Rational) -> Poly {
                let mut p = Poly::default();
                p.add_term(BigUint::zero(), c);
                p
            }
            pub fn add(&self, o: &Poly) -> Poly {
                let mut p = self.clone();
                for (e, c) in &o.0 {
                    p.add_term(e.clone(), c.clone());
                }
                p
            }
            pub fn neg(&self) -> Poly {
                Poly(self.0.iter().map(|(e, c)| (e.clone(), -c)).collect())
            }
            pub fn sub(&self, o: &Poly) -> Poly {
                self.add(&o.neg())
            }
            pub fn mul(&self, o: &Poly) -> Poly {
                let mut p = Poly::default();
                for (e1, c1) in &self.0 {
                    for (e2, c2) in &o.0 {
                        p.add_term(e1 + e2, c1 * c2);
                    }
                }
                p
            }
            pub fn sign(&self) -> Sign {
                match self.0.values().next() {
                    Some(c) if c.is_positive() => Sign::Positive,
                    Some(_) => Sign::Negative,
                    None => Sign::Zero,
                }
            }
            fn lowest(&self) -> BigUint {
                self.0.keys().next().cloned().unwrap_or_default()
            }
            fn divide_by_power(&self, e: &BigUint) -> Poly {
                Poly(self.0.iter().map(|(k, c)| (k - e, c.clone())).collect())
            }
        }

        /// The perturbed image of vertex `v`.
        pub fn vertex(values: &[Point], v: u32) -> [Poly; 2] {
            let p = values[v as usize];
            [0, 1].map(|k| {
                let mut q = Poly::constant(rational(p[k]));
                q.add_term(BigUint::one() << (2 * v + k as u32), Rational::one());
                q
            })
        }

        pub fn orient(values: &[Point], a: u32, b: u32, c: u32) -> Poly {
            let (pa, pb, pc) = (vertex(values, a), vertex(values, b), vertex(values, c));
            let (ux, uy) = (pb[0].sub(&pa[0]), pb[1].sub(&pa[1]));
            let (vx, vy) = (pc[0].sub(&pa[0]), pc[1].sub(&pa[1]));
            ux.mul(&vy).sub(&uy.mul(&vx))
        }

        /// The sign of `orient2d(F(x), F(y), P)` for the crossing `P` of `ab`
        /// and `cd`, through `X, Y, W` with `W > 0` divided by its leading power.
        pub fn orient_crossing(values: &[Point], [a, b, c, d]: [u32; 4], x: u32, y: u32) -> Sign {
            let (oa, ob) = (orient(values, c, d, a), orient(values, c, d, b));
            let (pa, pb) = (vertex(values, a), vertex(values, b));
            let mut px = oa.mul(&pb[0]).sub(&ob.mul(&pa[0]));
            let mut py = oa.mul(&pb[1]).sub(&ob.mul(&pa[1]));
            let mut w = oa.sub(&ob);
            if w.sign() == Sign::Negative {
                (px, py, w) = (px.neg(), py.neg(), w.neg());
            }
            let lead = w.lowest();
            let [px, py, w] = [px, py, w].map(|p| p.divide_by_power(&lead));
            let (vx, vy) = (vertex(values, x), vertex(values, y));
            let (dx, dy) = (vy[0].sub(&vx[0]), vy[1].sub(&vx[1]));
            dx.mul(&py.sub(&vx[1].mul(&w)))
                .sub(&dy.mul(&px.sub(&vx[0].mul(&w))))
                .sign()
        }
    }

    proptest::proptest! {
        #[test]
        fn crossing_ties_agree_with_the_big_integer_reference(
            vals in proptest::collection::vec((0u8..3, 0u8..3), 40),
            ids in proptest::sample::subsequence((0u32..40).collect::<Vec<_>>(), 6),
            order in proptest::sample::select(vec![[0, 1, 2, 3], [3, 0, 1, 2], [2, 3, 5, 0]]),
        ) {
            // Coordinates from {0, 1, 2}: nearly every orientation is an exact tie.
            // Vertex ids up to 39 give SoS exponents of up to 79 bits, so sums of
            // them carry and compare across words.
            let points: Vec<Point> = vals.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
            let map = BivariateMap::new(points.clone()).unwrap();
            let ex = ExactMap::new(&map);
            let [a, b, c, d] = order.map(|i: usize| ids[i]);
            let Ok(p) = Probe::crossing(&ex, a, b, c, d) else {
                return Ok(());
            };
            for &x in &ids {
                for &y in &ids {
                    if x != y {
                        proptest::prop_assert_eq!(
                            p.orient(&ex, x, y),
                            reference::orient_crossing(&points, [a, b, c, d], x, y),
                            "{}-{} against {}", x, y, p.label()
                        );
                    }
                }
            }
        }

        #[test]
        fn orientation_polynomials_agree_with_the_big_integer_reference(
            vals in proptest::collection::vec((0u8..3, 0u8..3), 40),
            ids in proptest::sample::subsequence((0u32..40).collect::<Vec<_>>(), 5),
        ) {
            // Products and differences of orientation polynomials, the shape of
            // the crossing tie, compared term order by term order via their signs.
            let points: Vec<Point> = vals.iter().map(|&(x, y)| [x as f64, y as f64]).collect();
            let map = BivariateMap::new(points.clone()).unwrap();
            let ex = ExactMap::new(&map);
            let [a, b, c, d, e] = [0, 1, 2, 3, 4].map(|i| ids[i]);
            let new = ex.orient_poly(a, b, c).mul(&ex.orient_poly(c, d, e))
                .sub(&ex.orient_poly(b, d, e).mul(&ex.orient_poly(a, b, d)));
            let old = reference::orient(&points, a, b, c).mul(&reference::orient(&points, c, d, e))
                .sub(&reference::orient(&points, b, d, e).mul(&reference::orient(&points, a, b, d)));
            proptest::prop_assert_eq!(new.sign(), old.sign());
            proptest::prop_assert_eq!(new.terms.len(), old.0.len());
            for ((e1, c1), (e2, c2)) in new.terms.iter().zip(&old.0) {
                let big = e1.bits().iter().fold(num_bigint::BigUint::default(), |acc, &k| {
                    acc + (num_bigint::BigUint::from(1u8) << k)
                });
                proptest::prop_assert_eq!(&big, e2);
                proptest::prop_assert_eq!(c1, c2);
            }
        }
    }

    fn lcg(seed: &mut u64) -> u64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *seed >> 33
    }

    #[test]
    fn expansion_agrees_with_the_closed_form_sos_on_degenerate_data() {
        // Coordinates from {0, 1, 2} on 6 vertices: full of ties and collinearities.
        let mut seed = 7u64;
        for _ in 0..40 {
            let vals: Vec<Point> = (0..6)
                .map(|_| [(lcg(&mut seed) % 3) as f64, (lcg(&mut seed) % 3) as f64])
                .collect();
            let map = BivariateMap::new(vals).unwrap();
            let ex = ExactMap::new(&map);
            for a in 0..6 {
                for b in 0..6 {
                    for c in 0..6 {
                        if a != b && b != c && a != c {
                            assert_eq!(
                                orient_by_expansion(&ex, a, b, c),
                                ex.orient(a, b, c),
                                "{a} {b} {c}"
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn lazy_crossings_agree_with_expanded_crossings() {
        // Tie-rich data: the lazily expanded crossing base against the same point
        // with its polynomials built up front, on every pair and with an offset.
        let mut seed = 5u64;
        let mut lazy_seen = 0;
        for _ in 0..80 {
            let vals: Vec<Point> = (0..7)
                .map(|_| [(lcg(&mut seed) % 4) as f64, (lcg(&mut seed) % 4) as f64])
                .collect();
            let map = BivariateMap::new(vals).unwrap();
            let ex = ExactMap::new(&map);
            let Ok(p) = Probe::crossing(&ex, 0, 1, 2, 3) else {
                continue;
            };
            if !matches!(p.base(), Base::Crossing(_)) {
                continue;
            }
            lazy_seen += 1;
            let ([x, y, w], _) = crossing_polys(&ex, 0, 1, 2, 3).unwrap();
            let eager = Probe::from_base(Base::Point { x, y, w }, p.approx(), p.label().into())
                .on_lines(&p.lines);
            // The same unperturbed point: the integer one is a positive multiple
            // of the rational one on the dyadic scale.
            let [x1, y1, w1] = ex.dyadic.homogeneous(eager.base_const.as_ref().unwrap()).unwrap();
            let [x2, y2, w2] = p.scaled.0.get().cloned().flatten().unwrap();
            assert!(p.base_const.is_none() && w1.is_positive() && w2.is_positive());
            assert_eq!((&x1 * &w2, &y1 * &w2), (&x2 * &w1, &y2 * &w1));
            let u = SymVec::from_to(&ex, 4, 5);
            for (q, r) in [
                (p.clone(), eager.clone()),
                (p.offset(u.clone()), eager.offset(u)),
            ] {
                for i in 0..7 {
                    for j in 0..7 {
                        if i != j {
                            assert_eq!(q.orient(&ex, i, j), r.orient(&ex, i, j), "{i} {j}");
                        }
                    }
                }
            }
        }
        assert!(lazy_seen > 10, "{lazy_seen}");
    }

    #[test]
    fn edge_bases_agree_with_the_homogeneous_point() {
        // The edge base (integer expansion of `(q − p)·O(x,y,a) + p·O(x,y,b)`)
        // against the same point built as `Point { X, Y, W = 1 }` from perturbed
        // coordinates (the rational expansion it replaced), on tie-rich data with
        // a non-integer dyadic scale, for several t, bare and with an offset.
        let mut seed = 3u64;
        for round in 0..80 {
            let step = [1.0, 0.25, 0.1][round % 3];
            let vals: Vec<Point> = (0..7)
                .map(|_| [(lcg(&mut seed) % 4) as f64 * step, (lcg(&mut seed) % 4) as f64 * step])
                .collect();
            let map = BivariateMap::new(vals).unwrap();
            let ex = ExactMap::new(&map);
            for t in [ratio(1, 2), ratio(1, 3), ratio(5, 8)] {
                let p = Probe::on_edge(&ex, 0, 1, &t).unwrap();
                let s = Rational::one() - &t;
                let (pa, pb) = (ex.vertex(0), ex.vertex(1));
                let base = Base::Point {
                    x: pa[0].scale(&s).add(&pb[0].scale(&t)),
                    y: pa[1].scale(&s).add(&pb[1].scale(&t)),
                    w: Poly::constant(Rational::one()),
                };
                let point = Probe::from_base(base, p.approx(), p.label().into()).on_lines(&p.lines);
                assert_eq!(point.base_const, p.base_const);
                let u = SymVec::from_to(&ex, 4, 5);
                for (q, r) in [(p.clone(), point.clone()), (p.offset(u.clone()), point.offset(u))] {
                    for i in 0..7 {
                        for j in 0..7 {
                            if i != j {
                                assert_eq!(q.orient(&ex, i, j), r.orient(&ex, i, j), "{i} {j} at {t}");
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn the_line_shortcut_agrees_with_the_expansion() {
        // Crossings and edge points on tie-rich data: orientations against the
        // construction lines, with the shortcut and by the full expansion.
        let mut seed = 11u64;
        let (mut checked, mut crossings) = (0, 0);
        for _ in 0..60 {
            let vals: Vec<Point> = (0..6)
                .map(|_| [(lcg(&mut seed) % 3) as f64, (lcg(&mut seed) % 3) as f64])
                .collect();
            let map = BivariateMap::new(vals).unwrap();
            let ex = ExactMap::new(&map);
            let (a, b, c, d) = (0, 1, 2, 3);
            let mut probes = vec![Probe::on_edge(&ex, a, b, &ratio(1, 3)).unwrap()];
            if let Ok(p) = Probe::crossing(&ex, a, b, c, d) {
                probes.push(p);
                crossings += 1;
            }
            for p in probes {
                let mut slow = p.clone();
                slow.lines.clear();
                for &[x, y] in &p.lines {
                    for (u, v) in [(x, y), (y, x)] {
                        assert_eq!(p.orient(&ex, u, v), Sign::Zero);
                        assert_eq!(slow.orient(&ex, u, v), Sign::Zero, "{}: {u}-{v}", p.label());
                        checked += 1;
                    }
                }
            }
        }
        assert!(
            checked >= 120 + 4 * crossings && crossings >= 5,
            "{checked} {crossings}"
        );
    }

    #[test]
    fn edge_points_and_crossings_are_on_their_edges() {
        let map = BivariateMap::new(vec![
            [0.0, 0.0],
            [2.0, 2.0],
            [0.0, 2.0],
            [2.0, 0.0],
            [1.0, 1.0],
        ])
        .unwrap();
        let ex = ExactMap::new(&map);
        let p = Probe::crossing(&ex, 0, 1, 2, 3).unwrap();
        assert_eq!(p.orient(&ex, 0, 1), Sign::Zero);
        assert_eq!(p.orient(&ex, 2, 3), Sign::Zero);
        assert_eq!(p.approx(), [1.0, 1.0]);
        // Vertex 4 sits exactly on the crossing; SoS moves it off both lines.
        assert_ne!(p.orient(&ex, 0, 4), Sign::Zero);
        assert_ne!(p.orient(&ex, 4, 2), Sign::Zero);
        let m = Probe::on_edge(&ex, 0, 1, &ratio(1, 2)).unwrap();
        assert_eq!(m.orient(&ex, 1, 0), Sign::Zero);
        // The midpoint of 0-1 is exactly on 2-3 before the perturbation, not after.
        assert_ne!(m.orient(&ex, 2, 3), Sign::Zero);
        assert_eq!(m.orient(&ex, 2, 3), m.orient(&ex, 3, 2).flip());
    }

    #[test]
    fn crossings_of_collinear_overlapping_images_lie_in_the_overlap() {
        // Four vertices on one line (diagonal, horizontal or vertical) at positions
        // from {0..3}: the raw images of any two disjoint edges are collinear, so
        // X = Y = W = 0 at ε_s = 0. Whenever SoS makes them cross, the limit of the
        // crossing point must lie in the intersection of the two closed raw
        // segments (it is on both perturbed segments).
        // Each line as a parametrisation and the parameter of a point on it.
        type Line = (fn(f64) -> Point, usize);
        let lines: [Line; 3] = [(|t| [t, t], 0), (|t| [t, 3.0], 0), (|t| [1.0, t], 1)];
        let mut checked = 0;
        for (line, axis) in lines {
            for code in 0..256u32 {
                let pos: Vec<f64> = (0..4).map(|i| ((code >> (2 * i)) & 3) as f64).collect();
                let map = BivariateMap::new(pos.iter().map(|&t| line(t)).collect()).unwrap();
                let ex = ExactMap::new(&map);
                for [a, b, c, d] in [[0, 1, 2, 3], [0, 2, 1, 3], [0, 3, 1, 2]] {
                    let Ok(p) = Probe::crossing(&ex, a, b, c, d) else {
                        continue;
                    };
                    let t = |v: u32| pos[v as usize];
                    let lo = t(a).min(t(b)).max(t(c).min(t(d)));
                    let hi = t(a).max(t(b)).min(t(c).max(t(d)));
                    let q = p.approx();
                    let s = q[axis];
                    assert!(
                        q == line(s) && lo <= s && s <= hi,
                        "{pos:?} {a}-{b} x {c}-{d}: {q:?} not in [{lo}, {hi}]"
                    );
                    assert_eq!(p.orient(&ex, a, b), Sign::Zero);
                    assert_eq!(p.orient(&ex, c, d), Sign::Zero);
                    checked += 1;
                }
            }
        }
        assert!(checked > 20, "only {checked} crossings");
    }

    /// [`Probe::orient`] with its offset filter and shortcuts against the
    /// definition: the base's sign, then each offset's full symbolic cross
    /// product in turn. Vertex and crossing bases, offsets along edges and turned
    /// from them, on tie-rich integer maps and on float maps.
    #[test]
    fn offset_signs_are_the_symbolic_cross_products() {
        let mut checked = 0;
        for (seed, range) in [(1u64, 3u64), (2, 4), (3, 1 << 40)] {
            let map = crate::generate::random_integer_map(7, seed, range);
            let values: Vec<Point> = if range > 100 {
                map.values().iter().map(|p| [p[0] / 3.0, p[1] * 1e-7]).collect()
            } else {
                map.values().to_vec()
            };
            let ex = ExactMap::new(&BivariateMap::new(values).unwrap());
            let mut bases = vec![];
            for v in 0..7 {
                bases.push((Probe::vertex(&ex, v), v));
            }
            for (a, b, c, d) in [(0, 1, 2, 3), (0, 4, 1, 5), (2, 6, 3, 5)] {
                if let Ok(p) = Probe::crossing(&ex, a, b, c, d) {
                    bases.push((p, a));
                }
            }
            for (base, v) in &bases {
                for w in (0..7).filter(|w| w != v) {
                    let u = SymVec::from_to(&ex, *v, w);
                    for probe in [
                        base.offset(u.clone()),
                        base.offset(u.clone()).offset(u.perp_ccw()),
                        base.offset(u.neg()).offset(u.perp_cw()),
                    ] {
                        for (x, y) in (0..7).flat_map(|x| (0..7).map(move |y| (x, y))).filter(|(x, y)| x != y) {
                            let mut want = base.orient(&ex, x, y);
                            for o in probe.offsets() {
                                if want == Sign::Zero {
                                    want = SymVec::from_to(&ex, x, y).cross_sign(o);
                                }
                            }
                            assert_eq!(probe.orient(&ex, x, y), want, "seed {seed}: {} against {x}-{y}", probe.label());
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 5000, "{checked}");
    }

    #[test]
    fn walk_offsets_break_ties_in_order() {
        let map = BivariateMap::new(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).unwrap();
        let ex = ExactMap::new(&map);
        let r = SymVec::from_to(&ex, 0, 1);
        // Along the ray to vertex 1: on the line 0-1.
        let on = Probe::vertex(&ex, 0).offset(r.clone());
        assert_eq!(on.orient(&ex, 0, 1), Sign::Zero);
        // Just clockwise of the ray (pointing east, clockwise is south): right of 0→1.
        let cw = on.offset(r.perp_cw());
        assert_eq!(cw.orient(&ex, 0, 1), Sign::Negative);
        let ccw = on.offset(r.perp_ccw());
        assert_eq!(ccw.orient(&ex, 0, 1), Sign::Positive);
        // The opposite ray is on the line too, but not on the segment (the fiber code checks that).
        let back = Probe::vertex(&ex, 0).offset(r.neg());
        assert_eq!(back.orient(&ex, 0, 1), Sign::Zero);
        assert_eq!(back.orient(&ex, 0, 2), Sign::Positive);
    }
}
