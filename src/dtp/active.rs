//! Active simplices of the star `C * L` per region of the walk around `c`, by the
//! sector rule (THEORY §4.4 way 1, §4.5).
//!
//! The unbarred rays cut the walk into `n` *elementary sectors*; the active set is
//! constant on each open sector and changes only at the rays. So the walk has `2n`
//! combinatorial regions, in clockwise order: the ray `r_v` of each vertex (where
//! the inner edge `C v` is active), then the open sector from `r_v` to the next
//! unbarred ray. Exit triangles (link triangles whose image contains `c`) are active
//! in every region.

use super::sector::Dir;
use super::Dtp;
use crate::predicates::Sign;
use crate::sphere::Sphere;

/// A region of the walk around `c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Region {
    /// The direction of ray `r_vertex` (the walk crosses the edge `C vertex`).
    Ray { vertex: u32 },
    /// The open sector clockwise from ray `r_start` to the next unbarred ray `r_end`.
    Sector { start: u32, end: u32 },
}

/// The active inner simplices at one walk direction (exit triangles excluded: they
/// are active everywhere).
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct ActiveSet {
    /// Inner edges `C v`, by `v`.
    pub inner_edges: Vec<u32>,
    /// Inner triangles `C a b`, as sorted link edges `[a, b]`, sorted.
    pub inner_triangles: Vec<[u32; 2]>,
    /// Tetrahedra `C a b d`, as sorted link triangles, sorted.
    pub tets: Vec<[u32; 3]>,
}

/// The active set of one region, with a representative walk direction.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct RegionActive {
    pub region: Region,
    /// A direction inside the region (doubled slot coordinates).
    pub dir: Dir,
    pub active: ActiveSet,
}

/// The `2n` regions in clockwise order from the ray with the smallest slot, each with
/// a direction inside it: the ray itself, or one half-slot past its start ray.
pub fn regions(d: &Dtp) -> Vec<(Region, Dir)> {
    let rays = d.rays_clockwise();
    let n = rays.len();
    let mut out = Vec::with_capacity(2 * n);
    for k in 0..n {
        let (w, v) = rays[k];
        let (_, next) = rays[(k + 1) % n];
        out.push((Region::Ray { vertex: v }, w));
        out.push((
            Region::Sector {
                start: v,
                end: next,
            },
            w + 1,
        ));
    }
    out
}

/// The active inner simplices at walk direction `w`, by the sector rule.
///
/// Complexity: `O(n)` (the sphere has `3n - 6` edges and `2n - 4` triangles).
pub fn active_at(s: &Sphere, d: &Dtp, w: Dir) -> ActiveSet {
    let inner_edges = (0..d.n() as u32)
        .filter(|&v| d.inner_edge_active(v, w))
        .collect();
    let inner_triangles = s
        .edges()
        .into_iter()
        .filter(|&[a, b]| d.in_cone2(a, b, w))
        .collect();
    let tets = s
        .sorted_triangles()
        .into_iter()
        .filter(|&t| !d.is_exit(t) && d.tet_active(t, w))
        .collect();
    ActiveSet {
        inner_edges,
        inner_triangles,
        tets,
    }
}

/// The exit triangles of `d` on `s`, each as the sphere's counterclockwise triangle
/// with the orientation sign of its image ([`Dtp::exit_sign`]).
pub fn exit_triangles(s: &Sphere, d: &Dtp) -> Vec<([u32; 3], Sign)> {
    s.triangles()
        .iter()
        .filter(|&&t| d.is_exit(t))
        .map(|&t| (t, d.exit_sign(t)))
        .collect()
}

/// The active inner simplices of every region of the walk (tetrahedra over exit
/// triangles are active everywhere and listed in [`exit_triangles`] instead).
pub fn active_per_region(s: &Sphere, d: &Dtp) -> Vec<RegionActive> {
    regions(d)
        .into_iter()
        .map(|(region, dir)| RegionActive {
            region,
            dir,
            active: active_at(s, d, dir),
        })
        .collect()
}
