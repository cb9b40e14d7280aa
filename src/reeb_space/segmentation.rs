//! The domain segmentation (THEORY §9.3, "Domain segmentation"): every
//! tetrahedron, or every piece of one, labelled by the sheet whose domain region
//! holds it — the exact counterpart of TTK's `3-SheetId` — with the exact volume
//! of every sheet's domain region.
//!
//! The domain region of a sheet is the preimage of the open sheet. Two regions
//! meet only along the *fiber surface* of a Jacobi arc `α` (an arc of the
//! method's arrangement on a Jacobi edge `e` that belongs to a 1-sheet): the
//! component of `F⁻¹(α)` that holds `e`'s part over `α`.
//!
//! **Lemma (cuts).** (1) Over the open arc `α` no other Jacobi image is crossed,
//! so that component is `α × C` with `C` the fiber component through `e`, and a
//! tetrahedron `t`, whose part `t ∩ F⁻¹(α)` is convex, lies in it wholly or not
//! at all: it is *cut* by `α` or not. The tetrahedra cut by `α` are found by a
//! breadth-first search from `star(e)` through the triangles `τ` with
//! `F(τ) ∩ α ≠ ∅` (a crossing of one of `τ`'s edges with `e` between `α`'s nodes,
//! or `α` inside `F(τ)`: exact, with simulation of simplicity). (2) Inside a
//! tetrahedron `t`, the fiber segment over a point `p` of `F(t)` lies in one
//! sheet as long as `p` crosses no arc cutting `t` (the segment's component is
//! then continuous and avoids the 1-sheets), so `t`'s pieces are the components
//! of `F(t)` minus its cuts, lifted: a tetrahedron cut by nothing lies in one
//! region. (3) Two pieces of tetrahedra sharing a triangle `τ` whose images
//! overlap in an open set of `F(τ)` lie in one region (their segments meet in
//! `τ`).
//!
//! So the regions are the classes of pieces under (2) and (3), and each class is
//! named by the method's samples: a component `c` of a sample's fiber, of sheet
//! `s`, meets triangles `τ`, and the piece of every tetrahedron of `τ` that holds
//! the sample is in region `s`. Every sheet has such a sample. The cells are
//! those of the limit (below), so on a map with ties a class may have no name or
//! two (a contact of zero length the perturbation opens or closes): its pieces
//! are then *unnamed* and counted, never guessed; on generic maps the tests
//! find none.
//!
//! Pieces are computed exactly: the image `F(t)` (a triangle or a quadrilateral,
//! rational) is cut by the full lines of the arcs cutting `t` into convex cells,
//! and two cells on either side of a line are one piece unless the part of the
//! line between them is covered by the cuts (the arcs' intervals, at their
//! nodes' exact positions). Cells of zero area are the limits of infinitesimal
//! pieces under the perturbation and are dropped; the samples, being symbolic,
//! then name the cells next to them.
//!
//! **Volumes.** Pushed to the range, the volume of `t` has the density
//! `ρ = H·λ_w`, linear on each triangle `(w, x, y)` of the fan of `F(t)` from the
//! image `w` of its interior vertex (or its diagonals' crossing), zero on
//! `∂F(t)`, with `H = 3 vol(t) / area(F(t))`; so a cell's volume is the exact sum
//! of `area · mean ρ` over its triangles, and the cells of `t` sum to `vol(t)`
//! (checked on every cut tetrahedron).
//!
//! Complexity: the fiber surfaces' size (per tetrahedron cut, its four
//! triangles' tests), then per cut tetrahedron O(k²) cells for its k cut lines;
//! uncut tetrahedra cost one union per triangle and no rational.

use std::collections::HashMap;

use num_traits::{Signed, Zero};
use rayon::prelude::*;
use rustc_hash::FxHashSet;

use crate::bivariate::exact::{Probe, Rational};
use crate::bivariate::fiber::{BivariateMesh, UnionFind};
use crate::error::{Error, Result};
use crate::mesh::NONE;
use crate::predicates::{orient2d, segments_cross_sos, Sign};

use super::arrangement::{Arrangement, Node};
use super::Sides;

type P2 = [Rational; 2];

/// `local_of` of a tetrahedron whose image has no area.
const FLAT: u32 = u32::MAX - 1;

/// An exact point with its `f64` approximation, for the filtered signs.
#[derive(Clone, Debug, PartialEq)]
struct Pt {
    e: P2,
    a: [f64; 2],
}

impl Pt {
    fn new(e: P2) -> Pt {
        use num_traits::ToPrimitive;
        let a = [e[0].to_f64().unwrap_or(f64::NAN), e[1].to_f64().unwrap_or(f64::NAN)];
        Pt { e, a }
    }
}

/// Where a tetrahedron is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TetLabel {
    /// Wholly in this sheet's domain region.
    Sheet(u32),
    /// Cut by fiber surfaces: see its [`Piece`]s.
    Cut,
    /// In the region of a sheet the simplification removed with no neighbour left.
    Removed,
    /// Its image has no area (ties in the map: its fibers are surfaces in the
    /// limit); it is in no region and its volume is [`Segmentation::flat_volume`].
    Flat,
    /// In a class of pieces that no sample names, or that two sheets' samples
    /// name: in the limit a region split, or two joined, at a contact of zero
    /// length or area that the perturbation opens or closes (ties in the map
    /// only: never on a generic map in `tests/segmentation.rs`). Counted in
    /// [`Segmentation::unnamed_volume`], never guessed.
    Unnamed,
}

/// A piece of a cut tetrahedron.
#[derive(Clone, Debug, PartialEq)]
pub struct Piece {
    pub tet: u32,
    /// Its sheet (`None`: removed by the simplification with no neighbour left).
    pub sheet: Option<u32>,
    /// Its image in the range, a convex polygon, counterclockwise (exact).
    pub polygon: Vec<P2>,
    /// Its exact volume.
    pub volume: Rational,
    /// The piece as tetrahedra (`f64`, for drawing only).
    pub solid: Vec<[[f64; 3]; 4]>,
}

/// The domain segmentation.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// Per tetrahedron.
    pub tets: Vec<TetLabel>,
    /// The pieces of the cut tetrahedra, by tetrahedron.
    pub pieces: Vec<Piece>,
    /// Per sheet: the exact volume of its domain region.
    pub volume: Vec<Rational>,
    /// Σ over the Jacobi arcs of the tetrahedra their fiber surface cuts.
    pub fiber_surface_tets: usize,
    /// The volume of the [`TetLabel::Flat`] tetrahedra.
    pub flat_volume: Rational,
    /// The volume of the [`TetLabel::Unnamed`] tetrahedra and of the pieces
    /// with no sheet that no simplification removed.
    pub unnamed_volume: Rational,
    /// How many tetrahedra and pieces are unnamed.
    pub unnamed: usize,
}

impl Segmentation {
    /// How many tetrahedra are cut.
    pub fn cut_tets(&self) -> usize {
        self.tets.iter().filter(|l| matches!(l, TetLabel::Cut)).count()
    }

    /// The segmentation with every sheet `s` renamed `to(s)` (`None`: removed),
    /// volumes summed per new sheet (`n` of them): the simplified space's.
    pub fn relabelled(&self, to: &dyn Fn(u32) -> Option<u32>, n: usize) -> Segmentation {
        let mut volume = vec![Rational::zero(); n];
        for (s, v) in self.volume.iter().enumerate() {
            if let Some(x) = to(s as u32) {
                volume[x as usize] += v;
            }
        }
        let tets = self
            .tets
            .iter()
            .map(|l| match *l {
                TetLabel::Sheet(s) => to(s).map_or(TetLabel::Removed, TetLabel::Sheet),
                other => other,
            })
            .collect();
        let pieces = self.pieces.iter().map(|p| Piece { sheet: p.sheet.and_then(to), ..p.clone() }).collect();
        Segmentation { tets, pieces, volume, fiber_surface_tets: self.fiber_surface_tets, flat_volume: self.flat_volume.clone(), unnamed_volume: self.unnamed_volume.clone(), unnamed: self.unnamed }
    }
}

/// The exact volume of tetrahedron `t` at `positions`.
pub fn tet_volume(positions: &[[f64; 3]], tet: [u32; 4]) -> Rational {
    let r = |v: u32, k: usize| crate::bivariate::exact::rational(positions[v as usize][k]);
    let d = |v: u32| [r(v, 0) - r(tet[0], 0), r(v, 1) - r(tet[0], 1), r(v, 2) - r(tet[0], 2)];
    let (a, b, c) = (d(tet[1]), d(tet[2]), d(tet[3]));
    let det = &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0]) + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0]);
    det.abs() / Rational::from_integer(6.into())
}

/// The segmentation of the sheets `sides` found, cut by the arcs `cut_arc`
/// names (those of the 1-sheets), with `positions` for volumes and pieces.
pub(super) fn segment(mesh: &BivariateMesh, sides: &dyn Sides, cut_arc: &(dyn Fn(usize) -> bool + Sync), positions: &[[f64; 3]]) -> Result<Segmentation> {
    let cx = mesh.complex();
    if positions.len() != cx.n_vertices() {
        return Err(Error::Input(format!("the domain segmentation needs a position per vertex ({} for {} vertices)", positions.len(), cx.n_vertices())));
    }
    let arr = sides.arr();
    let n_arcs = arr.half_edges.len() / 2;
    // (1) The fiber surfaces.
    let arcs: Vec<usize> = (0..n_arcs).filter(|&i| cut_arc(i)).collect();
    let surfaces: Vec<Vec<u32>> = arcs.par_iter().map(|&i| fiber_surface(mesh, arr, i)).collect::<Result<_>>()?;
    let fiber_surface_tets = surfaces.iter().map(Vec::len).sum();
    let mut cuts_of: HashMap<u32, Vec<usize>> = HashMap::new();
    for (&i, tets) in arcs.iter().zip(&surfaces) {
        for &t in tets {
            cuts_of.entry(t).or_default().push(i);
        }
    }
    drop(surfaces);
    // (2) The cells of every cut tetrahedron. A tetrahedron whose image has no
    // area (exactly: its four vertex images on a line) has no cells and joins
    // nothing: in the limit its fibers are surfaces, and it is in no region.
    let values = mesh.values();
    let flat: Vec<bool> = cx
        .tets()
        .par_iter()
        .map(|t| {
            let [a, b, c, d] = t.map(|v| values[v as usize]);
            [[a, b, c], [a, b, d], [a, c, d], [b, c, d]].iter().all(|[x, y, z]| orient2d(*x, *y, *z) == Sign::Zero)
        })
        .collect();
    let mut cut: Vec<(u32, Vec<usize>)> = cuts_of.into_iter().filter(|(t, _)| !flat[*t as usize]).collect();
    cut.sort_unstable();
    let locals: Vec<Local> = cut.par_iter().filter_map(|(t, arcs)| Local::new(mesh, arr, *t, arcs)).collect();
    let mut local_of: Vec<u32> = flat.iter().map(|&f| if f { FLAT } else { u32::MAX }).collect();
    for (k, l) in locals.iter().enumerate() {
        local_of[l.tet as usize] = k as u32;
    }
    // Cell ids: one per uncut tetrahedron, then the cut ones' cells.
    let mut first = vec![0u32; cx.n_tets()];
    let mut next = 0u32;
    for t in 0..cx.n_tets() {
        first[t] = next;
        next += match local_of[t] {
            u32::MAX => 1,
            FLAT => 0,
            k => locals[k as usize].cells.len() as u32,
        };
    }
    let mut uf = UnionFind::new(next as usize);
    for l in &locals {
        for (i, j) in l.joined() {
            uf.union(first[l.tet as usize] + i as u32, first[l.tet as usize] + j as u32);
        }
    }
    // (3) Across triangles.
    let exact = mesh.exact();
    let tri_img = |tau: usize| -> Vec<Pt> {
        let [x, y, z] = cx.triangles()[tau];
        ccw(vec![exact.exact(x).clone(), exact.exact(y).clone(), exact.exact(z).clone()]).into_iter().map(Pt::new).collect()
    };
    let joins: Vec<Vec<(u32, u32)>> = (0..cx.n_triangles())
        .into_par_iter()
        .map(|tau| -> Result<Vec<(u32, u32)>> {
            let [t1, t2] = cx.triangle_tets()[tau];
            if t2 == NONE {
                return Ok(Vec::new());
            }
            let (l1, l2) = (local_of[t1 as usize], local_of[t2 as usize]);
            if l1 == FLAT || l2 == FLAT {
                return Ok(Vec::new());
            }
            if l1 == u32::MAX && l2 == u32::MAX {
                return Ok(vec![(first[t1 as usize], first[t2 as usize])]);
            }
            // `u` uncut if either is; its pieces in F(τ), then `v`'s cells they meet.
            let ((u, lu), (v, lv)) = if l1 == u32::MAX { ((t1, l1), (t2, l2)) } else { ((t2, l2), (t1, l1)) };
            let img = tri_img(tau);
            if area2(&img.iter().map(|p| p.e.clone()).collect::<Vec<_>>()).is_zero() {
                return Ok(Vec::new());
            }
            let mine: Vec<(u32, Vec<Pt>)> = if lu == u32::MAX {
                vec![(first[u as usize], img.clone())]
            } else {
                let l = &locals[lu as usize];
                let sides = side_lines(&img);
                l.cells.iter().enumerate().filter_map(|(i, c)| clip_by(&c.poly, &sides).map(|q| (first[u as usize] + i as u32, q))).collect()
            };
            let mut out = Vec::new();
            for (cu, q) in mine {
                if lv == u32::MAX {
                    out.push((cu, first[v as usize]));
                    continue;
                }
                let lvv = &locals[lv as usize];
                for (signs, _) in lvv.split(q) {
                    let k = lvv.cell_with(&signs).ok_or_else(|| Error::Internal(format!("segmentation: triangle {tau}: a part of its image in no cell of tetrahedron {v}")))?;
                    out.push((cu, first[v as usize] + k as u32));
                }
            }
            Ok(out)
        })
        .collect::<Result<_>>()?;
    for (a, b) in joins.into_iter().flatten() {
        uf.union(a, b);
    }
    let (class, n_classes) = uf.labels();
    // Naming the classes by the samples.
    let named: Vec<Vec<(u32, u32)>> = sides
        .samples()
        .par_iter()
        .map(|&h| {
            let mut out = Vec::new();
            let mut probe: Option<Probe> = None;
            for (c, comp) in sides.comps(h).iter().enumerate() {
                let s = sides.sheet(h, c);
                for &tau in &comp.triangles {
                    for t in cx.triangle_tets()[tau as usize] {
                        if t == NONE {
                            continue;
                        }
                        let cell = match local_of[t as usize] {
                            u32::MAX => Some(first[t as usize]),
                            FLAT => None,
                            k => {
                                let l = &locals[k as usize];
                                let q = probe.get_or_insert_with(|| arr.left_of(mesh, h));
                                l.locate(mesh, q).map(|i| first[t as usize] + i as u32)
                            }
                        };
                        if let Some(cell) = cell {
                            out.push((class[cell as usize], s));
                        }
                    }
                }
            }
            out
        })
        .collect();
    // A class named twice joins two regions through a contact the limit closes
    // (ties only, like an unnamed one): its pieces are unnamed, not guessed.
    const TWICE: u32 = u32::MAX - 1;
    let mut sheet_of_class = vec![u32::MAX; n_classes];
    for (k, s) in named.into_iter().flatten() {
        let slot = &mut sheet_of_class[k as usize];
        if *slot == u32::MAX {
            *slot = s;
        } else if *slot != s {
            *slot = TWICE;
        }
    }
    let name = |cell: u32| -> Option<u32> {
        match sheet_of_class[class[cell as usize] as usize] {
            u32::MAX | TWICE => None,
            s => Some(s),
        }
    };
    let n_sheets = sides.n_sheets();
    let mut volume = vec![Rational::zero(); n_sheets];
    let mut tets = Vec::with_capacity(cx.n_tets());
    let (mut flat_volume, mut unnamed_volume, mut unnamed) = (Rational::zero(), Rational::zero(), 0);
    for t in 0..cx.n_tets() {
        if local_of[t] == FLAT {
            flat_volume += tet_volume(positions, cx.tets()[t]);
            tets.push(TetLabel::Flat);
        } else if local_of[t] == u32::MAX {
            match name(first[t]) {
                Some(s) => {
                    volume[s as usize] += tet_volume(positions, cx.tets()[t]);
                    tets.push(TetLabel::Sheet(s));
                }
                None => {
                    unnamed_volume += tet_volume(positions, cx.tets()[t]);
                    unnamed += 1;
                    tets.push(TetLabel::Unnamed);
                }
            }
        } else {
            tets.push(TetLabel::Cut);
        }
    }
    let per_tet: Vec<Vec<Piece>> = locals
        .par_iter()
        .map(|l| -> Result<Vec<Piece>> {
            let t = l.tet;
            let vol = tet_volume(positions, cx.tets()[t as usize]);
            let solid = Solid::new(mesh, positions, t, l.hull.clone(), &vol);
            let mut sum = Rational::zero();
            let mut out: Vec<Piece> = Vec::new();
            for (i, c) in l.cells.iter().enumerate() {
                let s = name(first[t as usize] + i as u32);
                let (v, tetras) = match &solid {
                    Some(sd) => sd.piece(&c.poly),
                    None => (Rational::zero(), Vec::new()),
                };
                sum += &v;
                out.push(Piece { tet: t, sheet: s, polygon: c.poly.iter().map(|p| p.e.clone()).collect(), volume: v, solid: tetras });
            }
            if solid.is_some() && sum != vol {
                return Err(Error::Internal(format!("segmentation: the pieces of tetrahedron {t} sum to {sum}, not its volume {vol}")));
            }
            if solid.is_none() {
                // A tetrahedron whose image has no area: its volume goes to its first piece.
                if let Some(p) = out.first_mut() {
                    p.volume = vol;
                }
            }
            Ok(out)
        })
        .collect::<Result<_>>()?;
    let mut pieces = Vec::new();
    for p in per_tet.into_iter().flatten() {
        match p.sheet {
            Some(s) => volume[s as usize] += &p.volume,
            None => {
                unnamed_volume += &p.volume;
                unnamed += 1;
            }
        }
        pieces.push(p);
    }
    Ok(Segmentation { tets, pieces, volume, fiber_surface_tets, flat_volume, unnamed_volume, unnamed })
}

/// The tetrahedra cut by the fiber surface of arc `i` (Lemma (cuts), (1)).
fn fiber_surface(mesh: &BivariateMesh, arr: &Arrangement, i: usize) -> Result<Vec<u32>> {
    let cx = mesh.complex();
    let exact = mesh.exact();
    let h = 2 * i as u32;
    let he = &arr.half_edges[h as usize];
    let e = he.edge;
    let [a, b] = cx.edges()[e as usize];
    let start = if he.forward { a } else { b };
    let (n0, n1) = (he.origin, arr.half_edges[(h ^ 1) as usize].origin);
    // Whether `p` on `e` lies on the side of node `n`'s other line that `start`
    // lies on (`same`) or the other (strictly either way).
    let side = |p: &Probe, n: u32, same: bool| -> bool {
        match arr.nodes[n as usize] {
            Node::Vertex(_) => true,
            Node::Crossing { e1, e2 } => {
                let [c, d] = cx.edges()[if e1 == e { e2 } else { e1 } as usize];
                let sp = p.orient(exact, c, d);
                sp != Sign::Zero && (sp == exact.orient(c, d, start)) == same
            }
        }
    };
    let on_arc = arr.on_half_edge(mesh, h);
    let meets = |tau: usize| -> Result<bool> {
        let [x, y, z] = cx.triangles()[tau];
        if [x, y, z].contains(&a) && [x, y, z].contains(&b) {
            return Ok(true);
        }
        for [p, q] in [[x, y], [y, z], [z, x]] {
            if [a, b].contains(&p) || [a, b].contains(&q) || !segments_cross_sos(exact.values(), a, b, p, q) {
                continue;
            }
            let cr = Probe::crossing(exact, a, b, p, q)?;
            if side(&cr, n0, false) && side(&cr, n1, true) {
                return Ok(true);
            }
        }
        let o = exact.orient(x, y, z);
        Ok(o != Sign::Zero && on_arc.orient(exact, x, y) == o && on_arc.orient(exact, y, z) == o && on_arc.orient(exact, z, x) == o)
    };
    let mut seen: FxHashSet<u32> = cx.edge_tets(e as usize).iter().copied().collect();
    let mut stack: Vec<u32> = seen.iter().copied().collect();
    while let Some(t) = stack.pop() {
        for tau in cx.tet_triangles()[t as usize] {
            let [t1, t2] = cx.triangle_tets()[tau as usize];
            let other = if t1 == t { t2 } else { t1 };
            if other == NONE || seen.contains(&other) || !meets(tau as usize)? {
                continue;
            }
            seen.insert(other);
            stack.push(other);
        }
    }
    let mut out: Vec<u32> = seen.into_iter().collect();
    out.sort_unstable();
    Ok(out)
}

/// A line of the range through the images of the edges in it, with its cuts.
struct Line {
    /// `s(p) = A x + B y − C`, the orientation of `p` against its first edge.
    coef: [Rational; 3],
    /// `coef` in `f64`, for the filter.
    fc: [f64; 3],
    /// Its edges' endpoints, each with whether its orientation has `s`'s sign.
    edges: Vec<([u32; 2], bool)>,
    /// The cut intervals along it (by `u(p) = d · p`, `d` its first edge's direction).
    cuts: Vec<[Rational; 2]>,
    dir: P2,
}

impl Line {
    fn through(a: &P2, b: &P2) -> Line {
        use num_traits::ToPrimitive;
        let coef0 = &a[1] - &b[1];
        let coef1 = &b[0] - &a[0];
        let c = &coef0 * &a[0] + &coef1 * &a[1];
        let dir = [&b[0] - &a[0], &b[1] - &a[1]];
        let fc = [coef0.to_f64().unwrap_or(f64::NAN), coef1.to_f64().unwrap_or(f64::NAN), c.to_f64().unwrap_or(f64::NAN)];
        Line { coef: [coef0, coef1, c], fc, edges: Vec::new(), cuts: Vec::new(), dir }
    }
    /// The sign of `s(p)`: by `f64` when the value is far from zero against the
    /// magnitudes summed (a margin of 10⁻⁹ relative, far above the rounding of
    /// the approximations), else exactly.
    fn sign(&self, p: &Pt) -> Sign {
        let [a, b, c] = self.fc;
        let (x, y) = (a * p.a[0], b * p.a[1]);
        let v = x + y - c;
        let mag = x.abs() + y.abs() + c.abs();
        if mag.is_finite() && mag > 1e-290 {
            if v > 1e-9 * mag {
                return Sign::Positive;
            }
            if v < -1e-9 * mag {
                return Sign::Negative;
            }
        }
        let e = self.s(&p.e);
        if e.is_positive() {
            Sign::Positive
        } else if e.is_negative() {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }
    fn s(&self, p: &P2) -> Rational {
        &self.coef[0] * &p[0] + &self.coef[1] * &p[1] - &self.coef[2]
    }
    fn u(&self, p: &P2) -> Rational {
        &self.dir[0] * &p[0] + &self.dir[1] * &p[1]
    }
}

/// A convex cell of a cut tetrahedron's image.
struct Cell {
    poly: Vec<Pt>,
    /// Its side of every line (positive: `s > 0`).
    signs: Vec<bool>,
}

/// A cut tetrahedron: its lines and cells.
struct Local {
    tet: u32,
    /// `w` and the hull of its image ([`hull`]), for [`Solid`].
    hull: (P2, Vec<(P2, usize)>),
    lines: Vec<Line>,
    cells: Vec<Cell>,
}

impl Local {
    fn new(mesh: &BivariateMesh, arr: &Arrangement, tet: u32, arcs: &[usize]) -> Option<Local> {
        let hull = hull(mesh, tet)?;
        let img: Vec<P2> = hull.1.iter().map(|(p, _)| p.clone()).collect();
        if !area2(&img).is_positive() {
            return None;
        }
        let cx = mesh.complex();
        let exact = mesh.exact();
        let mut lines: Vec<Line> = Vec::new();
        for &i in arcs {
            let he = &arr.half_edges[2 * i];
            let [a, b] = cx.edges()[he.edge as usize];
            let (pa, pb) = (exact.exact(a), exact.exact(b));
            if pa == pb {
                // An edge whose image is a point in the limit cuts nothing of
                // positive area (its arcs' intervals have no length).
                continue;
            }
            let k = lines.iter().position(|l| l.s(pa).is_zero() && l.s(pb).is_zero());
            let k = match k {
                Some(k) => {
                    let d = [&pb[0] - &pa[0], &pb[1] - &pa[1]];
                    let same = (&d[0] * &lines[k].dir[0] + &d[1] * &lines[k].dir[1]).is_positive();
                    if !lines[k].edges.iter().any(|(ab, _)| *ab == [a, b]) {
                        lines[k].edges.push(([a, b], same));
                    }
                    k
                }
                None => {
                    let mut l = Line::through(pa, pb);
                    l.edges.push(([a, b], true));
                    lines.push(l);
                    lines.len() - 1
                }
            };
            let (p0, p1) = (arr.position(exact, he.origin), arr.position(exact, arr.half_edges[2 * i + 1].origin));
            let (u0, u1) = (lines[k].u(&p0), lines[k].u(&p1));
            lines[k].cuts.push(if u0 <= u1 { [u0, u1] } else { [u1, u0] });
        }
        let cells = split_all(img.into_iter().map(Pt::new).collect(), &lines).into_iter().map(|(signs, poly)| Cell { poly, signs }).collect();
        Some(Local { tet, hull, lines, cells })
    }

    /// Pairs of cells that are one piece: on either side of one line (their
    /// signs differ there only), with a part of their common side that no cut
    /// covers.
    fn joined(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for (k, l) in self.lines.iter().enumerate() {
            let mut across: HashMap<Vec<bool>, Vec<usize>> = HashMap::new();
            for (i, c) in self.cells.iter().enumerate() {
                let mut key = c.signs.clone();
                key[k] = false;
                across.entry(key).or_default().push(i);
            }
            let on = |c: &Cell| -> Option<[Rational; 2]> {
                let us: Vec<Rational> = c.poly.iter().filter(|p| l.sign(p) == Sign::Zero).map(|p| l.u(&p.e)).collect();
                let lo = us.iter().min()?.clone();
                let hi = us.iter().max()?.clone();
                Some([lo, hi])
            };
            for pair in across.into_values().filter(|v| v.len() == 2) {
                let (i, j) = (pair[0], pair[1]);
                let (Some([a0, a1]), Some([b0, b1])) = (on(&self.cells[i]), on(&self.cells[j])) else { continue };
                let (lo, hi) = (a0.max(b0), a1.min(b1));
                if lo < hi && !covered(&l.cuts, &lo, &hi) {
                    out.push((i.min(j), i.max(j)));
                }
            }
        }
        out.sort_unstable();
        out
    }

    /// `q` split by the lines, each positive-area part with its signs.
    fn split(&self, q: Vec<Pt>) -> Vec<(Vec<bool>, Vec<Pt>)> {
        split_all(q, &self.lines)
    }

    fn cell_with(&self, signs: &[bool]) -> Option<usize> {
        self.cells.iter().position(|c| c.signs == signs)
    }

    /// The cell holding the symbolic point `q` (next to it, when `q`'s limit is
    /// on a line), or `None` when its sides of one line's edges disagree (a
    /// sliver of zero area) or it is on no cell.
    fn locate(&self, mesh: &BivariateMesh, q: &Probe) -> Option<usize> {
        let exact = mesh.exact();
        let mut signs = Vec::with_capacity(self.lines.len());
        for l in &self.lines {
            let mut side = None;
            for &([a, b], same) in &l.edges {
                let pos = match q.orient(exact, a, b) {
                    Sign::Zero => return None,
                    Sign::Positive => same,
                    Sign::Negative => !same,
                };
                if side.is_some_and(|s| s != pos) {
                    return None;
                }
                side = Some(pos);
            }
            signs.push(side?);
        }
        self.cell_with(&signs)
    }
}

/// Whether the closed intervals `cuts` cover `[lo, hi]`.
fn covered(cuts: &[[Rational; 2]], lo: &Rational, hi: &Rational) -> bool {
    let mut sorted: Vec<&[Rational; 2]> = cuts.iter().collect();
    sorted.sort();
    let mut reach = lo.clone();
    for [a, b] in sorted {
        if *a > reach {
            break;
        }
        if *b > reach {
            reach = b.clone();
        }
        if reach >= *hi {
            return true;
        }
    }
    reach >= *hi
}

/// Twice the signed area.
fn area2(p: &[P2]) -> Rational {
    let mut s = Rational::zero();
    for i in 0..p.len() {
        let (a, b) = (&p[i], &p[(i + 1) % p.len()]);
        s += &a[0] * &b[1] - &b[0] * &a[1];
    }
    s
}

fn orient(a: &P2, b: &P2, c: &P2) -> Rational {
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

fn ccw(mut p: Vec<P2>) -> Vec<P2> {
    if area2(&p).is_negative() {
        p.reverse();
    }
    p
}

/// The convex polygon `p` split by every line, each part with its side of
/// every line (`true`: `s > 0`).
fn split_all(p: Vec<Pt>, lines: &[Line]) -> Vec<(Vec<bool>, Vec<Pt>)> {
    let mut parts = vec![(Vec::with_capacity(lines.len()), p)];
    for l in lines {
        let mut next = Vec::with_capacity(parts.len());
        for (signs, q) in parts {
            let [pos, neg] = split(&q, l);
            for (part, side) in [(pos, true), (neg, false)] {
                if let Some(part) = part {
                    let mut sg = signs.clone();
                    sg.push(side);
                    next.push((sg, part));
                }
            }
        }
        parts = next;
    }
    parts
}

/// A convex polygon's parts with `s > 0` and `s < 0`, each of positive area
/// (`p` of positive area: a line through its interior leaves two such parts).
fn split(p: &[Pt], l: &Line) -> [Option<Vec<Pt>>; 2] {
    let s: Vec<Sign> = p.iter().map(|q| l.sign(q)).collect();
    if !s.contains(&Sign::Negative) {
        return [Some(p.to_vec()), None];
    }
    if !s.contains(&Sign::Positive) {
        return [None, Some(p.to_vec())];
    }
    let (mut pos, mut neg) = (Vec::new(), Vec::new());
    for i in 0..p.len() {
        let j = (i + 1) % p.len();
        if s[i] != Sign::Negative {
            pos.push(p[i].clone());
        }
        if s[i] != Sign::Positive {
            neg.push(p[i].clone());
        }
        if s[i] != Sign::Zero && s[j] != Sign::Zero && s[i] != s[j] {
            let (si, sj) = (l.s(&p[i].e), l.s(&p[j].e));
            let t = &si / (&si - &sj);
            let x = Pt::new([&p[i].e[0] + &t * (&p[j].e[0] - &p[i].e[0]), &p[i].e[1] + &t * (&p[j].e[1] - &p[i].e[1])]);
            pos.push(x.clone());
            neg.push(x);
        }
    }
    [Some(pos), Some(neg)]
}

/// The lines of the sides of a counterclockwise convex polygon: its inside is
/// `s > 0` of every one.
fn side_lines(q: &[Pt]) -> Vec<Line> {
    (0..q.len()).map(|i| Line::through(&q[i].e, &q[(i + 1) % q.len()].e)).collect()
}

/// `p` cut to the inside (`s > 0`) of every line, if of positive area.
fn clip_by(p: &[Pt], lines: &[Line]) -> Option<Vec<Pt>> {
    let mut cur = p.to_vec();
    for l in lines {
        cur = split(&cur, l)[0].take()?;
    }
    Some(cur)
}

/// The hull of `F(t)` with the tetrahedron's vertex index (0..4) of each corner,
/// counterclockwise, and `w`: the image of the vertex inside (or on) the
/// triangle of the others, or the crossing of the two diagonals. `None` when
/// the image has no area.
fn hull(mesh: &BivariateMesh, t: u32) -> Option<(P2, Vec<(P2, usize)>)> {
    let exact = mesh.exact();
    let vs = mesh.complex().tets()[t as usize];
    let p: Vec<P2> = vs.iter().map(|&v| exact.exact(v).clone()).collect();
    for i in 0..4 {
        let o: Vec<usize> = (0..4).filter(|&k| k != i).collect();
        let (j, k, l) = (o[0], o[1], o[2]);
        let d = orient(&p[j], &p[k], &p[l]);
        if d.is_zero() {
            continue;
        }
        let s = [orient(&p[j], &p[k], &p[i]), orient(&p[k], &p[l], &p[i]), orient(&p[l], &p[j], &p[i])];
        let inside = if d.is_positive() { s.iter().all(|x| !x.is_negative()) } else { s.iter().all(|x| !x.is_positive()) };
        if inside {
            let mut cycle = vec![(p[j].clone(), j), (p[k].clone(), k), (p[l].clone(), l)];
            if d.is_negative() {
                cycle.reverse();
            }
            return Some((p[i].clone(), cycle));
        }
    }
    for (i, j, k, l) in [(0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2)] {
        let (a, b) = (orient(&p[i], &p[j], &p[k]), orient(&p[i], &p[j], &p[l]));
        let (c, d) = (orient(&p[k], &p[l], &p[i]), orient(&p[k], &p[l], &p[j]));
        if (&a * &b).is_negative() && (&c * &d).is_negative() {
            // The diagonals ij and kl cross at w = p_i + (c/(c − d))(p_j − p_i).
            let t = &c / (&c - &d);
            let w = [&p[i][0] + &t * (&p[j][0] - &p[i][0]), &p[i][1] + &t * (&p[j][1] - &p[i][1])];
            let mut cycle = vec![(p[i].clone(), i), (p[k].clone(), k), (p[j].clone(), j), (p[l].clone(), l)];
            if area2(&cycle.iter().map(|(q, _)| q.clone()).collect::<Vec<_>>()).is_negative() {
                cycle.reverse();
            }
            return Some((w, cycle));
        }
    }
    None
}

/// A tetrahedron's image as its fan from `w`, for volumes and lifts.
struct Solid {
    w: P2,
    cycle: Vec<(P2, usize)>,
    /// Per fan triangle `(w, cycle[m], cycle[m + 1])`, its side lines.
    fans: Vec<Vec<Line>>,
    /// `H = 3 vol / area`, the density at `w`.
    peak: Rational,
    /// The tetrahedron's vertices' positions and images.
    x: [[f64; 3]; 4],
    /// The vertex images in `f64`.
    fimg: [[f64; 2]; 4],
}

impl Solid {
    fn new(mesh: &BivariateMesh, positions: &[[f64; 3]], t: u32, (w, cycle): (P2, Vec<(P2, usize)>), vol: &Rational) -> Option<Solid> {
        let area = area2(&cycle.iter().map(|(q, _)| q.clone()).collect::<Vec<_>>()) / Rational::from_integer(2.into());
        if !area.is_positive() {
            return None;
        }
        let vs = mesh.complex().tets()[t as usize];
        let fans = (0..cycle.len())
            .map(|m| {
                let (x, y) = (&cycle[m].0, &cycle[(m + 1) % cycle.len()].0);
                side_lines(&[Pt::new(w.clone()), Pt::new(x.clone()), Pt::new(y.clone())])
            })
            .collect();
        Some(Solid {
            w,
            cycle,
            fans,
            peak: Rational::from_integer(3.into()) * vol / area,
            x: vs.map(|v| positions[v as usize]),
            fimg: vs.map(|v| mesh.values()[v as usize]),
        })
    }

    /// The volume over convex cell `c` and the cell's solid as tetrahedra.
    fn piece(&self, c: &[Pt]) -> (Rational, Vec<[[f64; 3]; 4]>) {
        let mut vol = Rational::zero();
        let mut tetras = Vec::new();
        let three = Rational::from_integer(3.into());
        let two = Rational::from_integer(2.into());
        for m in 0..self.cycle.len() {
            let ((x, i), (y, j)) = (&self.cycle[m], &self.cycle[(m + 1) % self.cycle.len()]);
            let full = orient(&self.w, x, y);
            if !full.is_positive() {
                continue;
            }
            let Some(q) = clip_by(c, &self.fans[m]) else { continue };
            let q: Vec<P2> = q.into_iter().map(|p| p.e).collect();
            // ρ(p) = H · orient(p, x, y) / orient(w, x, y): zero on the hull edge xy.
            let rho = |p: &P2| &self.peak * orient(p, x, y) / &full;
            let others: Vec<usize> = (0..4).filter(|k| k != i && k != j).collect();
            let lift = |p: &P2, k: usize| self.lift(p, [*i, *j, k]);
            for s in 1..q.len() - 1 {
                let tri = [&q[0], &q[s], &q[s + 1]];
                let a = orient(tri[0], tri[1], tri[2]);
                if !a.is_positive() {
                    continue;
                }
                vol += &a / &two * (rho(tri[0]) + rho(tri[1]) + rho(tri[2])) / &three;
                let top: Vec<[f64; 3]> = tri.iter().map(|p| lift(p, others[0])).collect();
                let bot: Vec<[f64; 3]> = tri.iter().map(|p| lift(p, others[1])).collect();
                let flat: Vec<bool> = tri.iter().map(|p| orient(p, x, y).is_zero()).collect();
                // The prism top/bottom, split in three; a corner on the hull edge
                // has top = bottom, and the tetrahedron through both is flat.
                if !flat[2] {
                    tetras.push([top[0], top[1], top[2], bot[2]]);
                }
                if !flat[1] {
                    tetras.push([top[0], top[1], bot[1], bot[2]]);
                }
                if !flat[0] {
                    tetras.push([top[0], bot[0], bot[1], bot[2]]);
                }
            }
        }
        (vol, tetras)
    }

    /// The point of face `f` (vertex indices) over `p`, in `f64` (drawing only:
    /// barycentric coordinates of `p`'s approximation).
    fn lift(&self, p: &P2, f: [usize; 3]) -> [f64; 3] {
        use num_traits::ToPrimitive;
        let q = [p[0].to_f64().unwrap_or(0.0), p[1].to_f64().unwrap_or(0.0)];
        let [a, b, c] = f.map(|k| self.fimg[k]);
        let o = |u: [f64; 2], v: [f64; 2], w: [f64; 2]| (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]);
        let d = o(a, b, c);
        let l = [o(q, b, c) / d, o(a, q, c) / d, o(a, b, q) / d];
        let mut out = [0.0; 3];
        for k in 0..3 {
            out[k] = l[0] * self.x[f[0]][k] + l[1] * self.x[f[1]][k] + l[2] * self.x[f[2]][k];
        }
        out
    }
}
