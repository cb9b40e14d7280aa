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
use crate::jacobi::EdgeType;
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

/// A region of the walk in the sense of THEORY §4.5: the direction of a Jacobi edge,
/// or a regular region (the arc between consecutive Jacobi directions) made of
/// elementary regions in clockwise order.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum WalkRegion {
    Jacobi { vertex: u32 },
    Regular { pieces: Vec<Region> },
}

/// The walk regions in clockwise order, starting at the Jacobi direction with the
/// smallest slot. With no Jacobi edge the whole circle is one regular region.
/// `types[v]` is the Jacobi type of edge `C v` ([`crate::jacobi::edge_types`]).
///
/// Complexity: `O(n log n)`.
pub fn walk_regions(d: &Dtp, types: &[EdgeType]) -> Vec<WalkRegion> {
    let elem = regions(d);
    let is_jacobi =
        |r: &Region| matches!(r, Region::Ray { vertex } if types[*vertex as usize].is_jacobi());
    let Some(first) = elem.iter().map(|(r, _)| r).position(is_jacobi) else {
        return vec![WalkRegion::Regular {
            pieces: elem.into_iter().map(|(r, _)| r).collect(),
        }];
    };
    let mut out = Vec::new();
    let mut pieces = Vec::new();
    for k in 0..elem.len() {
        let r = elem[(first + k) % elem.len()].0;
        if let Region::Ray { vertex } = r {
            if is_jacobi(&r) {
                if !pieces.is_empty() {
                    out.push(WalkRegion::Regular {
                        pieces: std::mem::take(&mut pieces),
                    });
                }
                out.push(WalkRegion::Jacobi { vertex });
                continue;
            }
        }
        pieces.push(r);
    }
    if !pieces.is_empty() {
        out.push(WalkRegion::Regular { pieces });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walk_regions_alternate_and_cover_every_elementary_region() {
        let d: Dtp = "v0 ~v4 ~v5 v1 ~v2 v3".parse().unwrap();
        let mut types = vec![EdgeType::Regular; 6];
        let w = walk_regions(&d, &types);
        assert_eq!(w.len(), 1);
        types[0] = EdgeType::Definite;
        types[4] = EdgeType::Indefinite(2);
        let w = walk_regions(&d, &types);
        // J, R, J, R alternate; together they hold all 2n elementary regions.
        assert_eq!(w.len(), 4);
        assert!(matches!(w[0], WalkRegion::Jacobi { vertex: 0 }));
        assert!(matches!(w[2], WalkRegion::Jacobi { vertex: 4 }));
        let total: usize = w
            .iter()
            .map(|r| match r {
                WalkRegion::Jacobi { .. } => 1,
                WalkRegion::Regular { pieces } => pieces.len(),
            })
            .sum();
        assert_eq!(total, 12);
    }
}
