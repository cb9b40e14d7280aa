//! The code of a star fiber, computed on the star's tetrahedra with small bit sets
//! (THEORY §4.4–4.5, §9.2): the enumeration's per-orbit step.
//!
//! [`StarFiber::with_shape`](super::star::StarFiber::with_shape) unites the active
//! *faces* of the star `C * L` at each of the `2n` walk directions. Here the
//! elements are the *tetrahedra* `C * t` instead, which gives the same components
//! with a third of the elements and no face nodes:
//! * a tetrahedron is active iff one of its faces is (the sector rule), and its
//!   active faces lie in one component, so a component is a set of active
//!   tetrahedra;
//! * two tetrahedra share an inner triangle `C a b` exactly when `ab` is a link
//!   edge, so they are joined iff that triangle is active;
//! * the inner edge `C v` (active on the ray of `v` only) joins nothing new: on
//!   that ray every inner triangle `C v x` is active (its closed cone starts or ends
//!   there), and consecutive tetrahedra around `v` share one of them.
//!
//! Component ids follow the plain construction's numbering (first node in the
//! order exit triangles, inner triangles), so the codes are byte for byte those of
//! [`crate::enumerate::reduced::code_of`]; the enumeration checks this whenever a
//! code is new, and `tests/enumerate_reduced.rs` checks it for every orbit up to
//! `n = 7`.
//!
//! Which inner triangles are active is read per direction from one pass over the
//! link edges: the closed cone of `C a b` covers a contiguous run of the `2n`
//! directions (rays and sectors in clockwise order), marked by two toggles.

use super::star::StarShape;
use crate::dtp::Dtp;
use crate::sphere::Sphere;

/// Link triangles a code can hold (one bit each): `2n − 4 ≤ 32`.
const MAX_TRIANGLES: usize = 32;
/// Link vertices: `n ≤ 18`, from the triangles.
const MAX_VERTICES: usize = MAX_TRIANGLES / 2 + 2;
/// Walk directions: the `n` rays and the `n` sectors between them.
const MAX_DIRS: usize = 2 * MAX_VERTICES;
/// Marks an inactive tetrahedron or an unset entry.
const NONE: u8 = u8::MAX;

/// What [`FiberCoder::code`] learnt of a star besides its code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CodedStar {
    /// Number of exit triangles.
    pub exits: usize,
    /// `regular_ray_violations + sector_violations` of the star fiber.
    pub violations: u32,
}

/// The components at one direction: the component of each tetrahedron, and one
/// tetrahedron of each component (the one holding its first node).
#[derive(Clone, Copy)]
struct Level {
    comp: [u8; MAX_TRIANGLES],
    rep: [u8; MAX_TRIANGLES],
    n_comps: u8,
}

impl Default for Level {
    fn default() -> Self {
        Level { comp: [NONE; MAX_TRIANGLES], rep: [NONE; MAX_TRIANGLES], n_comps: 0 }
    }
}

/// Writes star fiber codes (the code of [`crate::enumerate::reduced::code_of`]
/// applied to [`StarFiber::with_shape`](super::star::StarFiber::with_shape))
/// without building the fiber, on scratch kept from star to star.
pub struct FiberCoder {
    /// Directions `2r` (ray `r`) and `2r + 1` (the sector after it), clockwise.
    levels: Vec<Level>,
    /// Vertices in clockwise ray order, and each vertex's rank in it.
    by_rank: Vec<u8>,
    rank: Vec<u8>,
    edge_types: Vec<u8>,
    exits: Vec<u8>,
    /// Per sector: the inner matching of the exits (`n · e`, flattened).
    inner: Vec<u8>,
    /// Per regular ray `r`: sector `r − 1` component → sector `r` component.
    step: Vec<[u8; MAX_TRIANGLES]>,
}

impl Default for FiberCoder {
    fn default() -> Self {
        FiberCoder {
            levels: vec![Level::default(); MAX_DIRS],
            by_rank: Vec::new(),
            rank: Vec::new(),
            edge_types: Vec::new(),
            exits: Vec::new(),
            inner: Vec::new(),
            step: Vec::new(),
        }
    }
}

impl FiberCoder {
    /// Writes the code of `(sphere, dtp)` into `out`; `None` when the star is too
    /// large for the bit sets or a count does not fit the byte code (then use
    /// [`StarFiber::with_shape`](super::star::StarFiber::with_shape)).
    ///
    /// Complexity: `O(n²)` word operations (each direction floods each tetrahedron
    /// once); no allocation once the scratch has grown to the largest star.
    pub fn code(&mut self, sphere: &Sphere, shape: &StarShape, dtp: &Dtp, out: &mut Vec<u8>) -> Option<CodedStar> {
        let n = sphere.n();
        let tris = sphere.triangles();
        let nt = tris.len();
        let edges = shape.edges();
        // `3n − 6` edges fit the 64-bit sets whenever the triangles fit theirs.
        if nt > MAX_TRIANGLES || n > MAX_VERTICES {
            return None;
        }
        let pos = dtp.positions();
        let n2 = 2 * n;
        // Clockwise ray order by counting sort on the slots.
        let mut at_slot = [NONE; MAX_DIRS];
        for (v, &p) in pos.iter().enumerate() {
            at_slot[p as usize] = v as u8;
        }
        self.by_rank.clear();
        self.by_rank.extend(at_slot[..n2].iter().copied().filter(|&v| v != NONE));
        self.rank.resize(n, 0);
        for (r, &v) in self.by_rank.iter().enumerate() {
            self.rank[v as usize] = r as u8;
        }
        // `side(i, j)`: `r_j` in the half-turn clockwise from `r_i` (Dtp::clockwise_of).
        let side = |i: u32, j: u32| (pos[j as usize] as usize + n2 - pos[i as usize] as usize) % n2 < n;
        // Exit triangles (no open half-plane holds the three rays) and, around each
        // vertex, the sign changes that give the central edge types (Lemma 7.4):
        // consecutive neighbours of `v` are the other corners of a triangle at `v`.
        let mut changes = [0u8; MAX_VERTICES];
        self.exits.clear();
        for (t, &[a, b, c]) in tris.iter().enumerate() {
            for (v, x, y) in [(a, b, c), (b, c, a), (c, a, b)] {
                changes[v as usize] += u8::from(side(v, x) != side(v, y));
            }
            let mut s = [pos[a as usize] as usize, pos[b as usize] as usize, pos[c as usize] as usize];
            s.sort_unstable();
            if s[1] - s[0] < n && s[2] - s[1] < n && s[0] + n2 - s[2] < n {
                self.exits.push(t as u8);
            }
        }
        self.edge_types.clear();
        self.edge_types.extend(
            changes[..n].iter().map(|&c| crate::jacobi::EdgeType::from_half_changes(c as usize / 2).k()),
        );
        // Active inner triangles per direction: toggles at both ends of every cone.
        let mut toggle = [0u64; MAX_DIRS + 1];
        for (e, &[a, b]) in edges.iter().enumerate() {
            let (lo, hi) = if side(a, b) { (a, b) } else { (b, a) };
            let (s, t) = (2 * self.rank[lo as usize] as usize, 2 * self.rank[hi as usize] as usize);
            let bit = 1u64 << e;
            toggle[s] ^= bit;
            toggle[t + 1] ^= bit;
            if s > t {
                toggle[0] ^= bit;
            }
        }
        let edge_tris = shape.edge_triangles();
        // Per tetrahedron, the tetrahedra it shares an active inner triangle with.
        // Two link triangles share at most one edge, so toggling a bit per edge
        // keeps these sets exact as the cones open and close.
        let mut nbr = [0u32; MAX_TRIANGLES];
        let mut mask = 0u64;
        for d in 0..n2 {
            let mut bits = toggle[d];
            mask ^= bits;
            while bits != 0 {
                let [x, y] = edge_tris[bits.trailing_zeros() as usize];
                bits &= bits - 1;
                nbr[x as usize] ^= 1 << y;
                nbr[y as usize] ^= 1 << x;
            }
            let level = &mut self.levels[d];
            level.comp = [NONE; MAX_TRIANGLES];
            // Number components by their first node: exit triangles in order, then
            // inner triangles in edge order; each is flooded when first met, so every
            // tetrahedron is visited once.
            let mut next = 0u8;
            let mut flood = |t: u8, level: &mut Level| {
                if level.comp[t as usize] != NONE {
                    return;
                }
                let id = next;
                next += 1;
                level.rep[id as usize] = t;
                let (mut seen, mut todo) = (1u32 << t, 1u32 << t);
                while todo != 0 {
                    let u = todo.trailing_zeros() as usize;
                    todo &= todo - 1;
                    level.comp[u] = id;
                    let fresh = nbr[u] & !seen;
                    seen |= fresh;
                    todo |= fresh;
                }
            };
            for &t in &self.exits {
                flood(t, level);
            }
            let mut bits = mask;
            while bits != 0 {
                flood(edge_tris[bits.trailing_zeros() as usize][0] as u8, level);
                bits &= bits - 1;
            }
            level.n_comps = next;
        }
        self.write(sphere, shape, dtp, out)
    }

    /// Assembles the code from the levels, as `StarFiber::with_shape` assembles the
    /// fiber: inner matchings and circles per sector, one-to-one steps across the
    /// regular rays, the Jacobi rays' partitions.
    fn write(&mut self, sphere: &Sphere, shape: &StarShape, dtp: &Dtp, out: &mut Vec<u8>) -> Option<CodedStar> {
        let n = sphere.n();
        let e = self.exits.len();
        let levels = &self.levels;
        let sector = |s: usize| &levels[2 * s + 1];
        let ray = |r: usize| &levels[2 * r];
        let mut violations = 0u32;
        // Inner matchings and circles (components without exits) per sector.
        self.inner.resize(n * e, 0);
        let mut circles = [0u32; MAX_VERTICES];
        for s in 0..n {
            let level = sector(s);
            let mut first = [NONE; MAX_TRIANGLES];
            let mut count = [0u8; MAX_TRIANGLES];
            let inner = &mut self.inner[s * e..(s + 1) * e];
            for (i, &t) in self.exits.iter().enumerate() {
                let c = level.comp[t as usize] as usize;
                count[c] += 1;
                if first[c] == NONE {
                    first[c] = i as u8;
                } else {
                    inner[i] = first[c];
                    inner[first[c] as usize] = i as u8;
                }
            }
            let nc = level.n_comps as usize;
            // By the sector rule every component is an arc (2 exits) or a circle.
            violations += count[..nc].iter().filter(|&&k| k != 0 && k != 2).count() as u32;
            circles[s] = (0..nc).filter(|&c| count[c] == 0).fold(0, |m, c| m | 1 << c);
        }
        // Across a regular ray the components map one-to-one and arcs keep their exits.
        self.step.resize(n, [NONE; MAX_TRIANGLES]);
        for r in 0..n {
            if self.edge_types[self.by_rank[r] as usize] != 1 {
                continue;
            }
            let (a, b, here) = (sector((r + n - 1) % n), sector(r), ray(r));
            let mut from_ray = [NONE; MAX_TRIANGLES];
            for cb in 0..b.n_comps {
                let rc = here.comp[b.rep[cb as usize] as usize] as usize;
                if from_ray[rc] != NONE {
                    violations += 1;
                }
                from_ray[rc] = cb;
            }
            let (sa, sb) = ((r + n - 1) % n, r);
            if a.n_comps != b.n_comps
                || a.n_comps != here.n_comps
                || self.inner[sa * e..(sa + 1) * e] != self.inner[sb * e..(sb + 1) * e]
            {
                violations += 1;
            }
            for ca in 0..a.n_comps as usize {
                self.step[r][ca] = from_ray[here.comp[a.rep[ca] as usize] as usize];
            }
        }
        let byte = |v: usize| u8::try_from(v).ok();
        let mut jac = [0usize; MAX_VERTICES];
        let mut m = 0;
        for r in (0..n).filter(|&r| self.edge_types[self.by_rank[r] as usize] != 1) {
            jac[m] = r;
            m += 1;
        }
        out.clear();
        out.push(byte(e)?);
        out.push(byte(m.max(1))?);
        out.push(byte(m)?);
        if m == 0 {
            out.extend_from_slice(&self.inner[..e]);
            let c = circles[0].count_ones() as usize;
            out.push(byte(c)?);
            out.extend(std::iter::repeat_n(0, 2 * c));
        }
        for i in 0..m {
            let (start, end) = (jac[(i + m - 1) % m], jac[i]);
            let len = (end + n - start - 1) % n + 1;
            out.extend_from_slice(&self.inner[start * e..(start + 1) * e]);
            let first = sector(start);
            out.push(circles[start].count_ones() as u8);
            let mut set = circles[start];
            while set != 0 {
                let c = set.trailing_zeros() as usize;
                set &= set - 1;
                // Follow the circle through the regular rays of this region.
                let mut tc = c as u8;
                for t in 1..len {
                    if tc != NONE {
                        tc = self.step[(start + t) % n][tc as usize];
                    }
                }
                let lc = ray(start).comp[first.rep[c] as usize];
                let rc = if tc == NONE {
                    violations += 1;
                    0
                } else {
                    ray(end).comp[sector((start + len - 1) % n).rep[tc as usize] as usize]
                };
                out.extend_from_slice(&[lc, rc]);
            }
            // The Jacobi part of ray `end`; its singular component is the one
            // through the central edge, i.e. through any tetrahedron at the vertex.
            let v = self.by_rank[end] as usize;
            let here = ray(end);
            out.push(self.edge_types[v]);
            out.push(here.n_comps);
            out.push(here.comp[shape.triangle_at(v) as usize]);
            out.extend(self.exits.iter().map(|&t| here.comp[t as usize]));
        }
        let tris = sphere.triangles();
        out.extend(self.exits.iter().map(|&t| {
            u8::from(dtp.exit_sign(tris[t as usize]) == crate::predicates::Sign::Positive)
        }));
        Some(CodedStar { exits: e, violations })
    }
}
