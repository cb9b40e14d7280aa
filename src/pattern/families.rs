//! The three pattern families of thesis §7.3.4, as corrected in `docs/PATTERNS.md`,
//! and the active sets they give per region of the walk.
//!
//! * exit triangle `t`: `(v0, ~v2, v1)` for some assignment of `t`'s vertices to
//!   `v0, v1, v2` (Lemma 7.5), either reading;
//! * inner triangle `C a b` at the ray of `v2`: `(v0, v2, v1)` with `{v0, v1} = {a, b}`,
//!   either reading; `v2` may equal `a` or `b` (a triangle containing the edge `C v2`
//!   is active there — the thesis's figure only shows `v2` distinct);
//! * inner triangle `C a b` in the elementary sector from `r_v0` clockwise to `r_v1`:
//!   `(v0, v1, v2, ~v3)` or `(v0, v1, v3, ~v2)` with `(v2, v3) = (a, b)`, read
//!   clockwise (the mirror of this question is the same question about the mirrored
//!   DTP with the sector's ends swapped, see `docs/PATTERNS.md`);
//! * tetrahedron `C t`: `t` is an exit triangle or one of its three inner faces is
//!   active (its image is the union of those four triangles' images).

use super::{Matcher, PatSym, Pattern, Reading};
use crate::dtp::active::{ActiveSet, Region};
use crate::sphere::Sphere;

fn pat(syms: &[(usize, bool)]) -> Pattern {
    Pattern {
        syms: syms
            .iter()
            .map(|&(var, barred)| PatSym { var, barred })
            .collect(),
    }
}

/// `(v0, ~v2, v1)`: Lemma 7.5, exit triangles.
pub fn exit_pattern() -> Pattern {
    pat(&[(0, false), (2, true), (1, false)])
}
/// `(v0, v2, v1)`: an inner triangle `C v0 v1` meets the edge `C v2`.
pub fn ray_pattern() -> Pattern {
    pat(&[(0, false), (2, false), (1, false)])
}
/// `(v0, v1, v2, ~v3)` and `(v0, v1, v3, ~v2)`: inner triangle `C v2 v3` is active in
/// the elementary sector from `r_v0` to `r_v1`.
pub fn sector_patterns() -> [Pattern; 2] {
    [
        pat(&[(0, false), (1, false), (2, false), (3, true)]),
        pat(&[(0, false), (1, false), (3, false), (2, true)]),
    ]
}

/// Whether link triangle `t` is an exit triangle (its image contains `c`).
pub fn is_exit(m: &Matcher, t: [u32; 3]) -> bool {
    let p = exit_pattern();
    let [a, b, d] = t;
    [
        [a, b, d],
        [b, d, a],
        [d, a, b],
        [b, a, d],
        [a, d, b],
        [d, b, a],
    ]
    .iter()
    .any(|bind| m.matches(&p, bind))
}

/// Whether inner triangle `C a b` is active at the ray of `v`.
pub fn inner_triangle_at_ray(m: &Matcher, e: [u32; 2], v: u32) -> bool {
    let p = ray_pattern();
    m.matches(&p, &[e[0], e[1], v]) || m.matches(&p, &[e[1], e[0], v])
}

/// Whether inner triangle `C a b` is active in the open elementary sector from
/// `r_start` clockwise to the next unbarred ray `r_end`.
pub fn inner_triangle_in_sector(m: &Matcher, e: [u32; 2], start: u32, end: u32) -> bool {
    let bind = [start, end, e[0], e[1]];
    sector_patterns()
        .iter()
        .any(|p| m.matches_in(p, &bind, Reading::Clockwise))
}

/// Whether inner triangle `C a b` is active in `region`.
pub fn inner_triangle_active(m: &Matcher, e: [u32; 2], region: Region) -> bool {
    match region {
        Region::Ray { vertex } => inner_triangle_at_ray(m, e, vertex),
        Region::Sector { start, end } => inner_triangle_in_sector(m, e, start, end),
    }
}

/// The active inner simplices of `region`, by patterns only (exit tetrahedra
/// excluded, as in [`crate::dtp::active::active_at`]).
pub fn active_in_region(s: &Sphere, m: &Matcher, region: Region) -> ActiveSet {
    let inner_edges = match region {
        Region::Ray { vertex } => vec![vertex],
        Region::Sector { .. } => Vec::new(),
    };
    let inner_triangles: Vec<[u32; 2]> = s
        .edges()
        .into_iter()
        .filter(|&e| inner_triangle_active(m, e, region))
        .collect();
    let tets = s
        .sorted_triangles()
        .into_iter()
        .filter(|&[a, b, d]| {
            !is_exit(m, [a, b, d])
                && [[a, b], [b, d], [a, d]]
                    .iter()
                    .any(|&e| inner_triangle_active(m, e, region))
        })
        .collect();
    ActiveSet {
        inner_edges,
        inner_triangles,
        tets,
    }
}
