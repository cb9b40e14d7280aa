//! The sector rule (THEORY §4.4, way 1): which simplices of the star `C * L` are
//! active for a walk point `q = c + ε u`, read directly off the DTP.
//!
//! Directions are given in *doubled slot* coordinates `w` in `0..4n`: `w = 2p` is
//! the ray at slot `p` (so `r_i` is at `2·pos[i]`), odd `w` lies strictly between
//! two consecutive rays. Only unbarred rays bound the cones below, so the active
//! set is constant on the arcs between consecutive unbarred rays.

use super::Dtp;
use crate::predicates::Sign;

/// A walk direction in doubled slot coordinates, `0..4n`.
pub type Dir = usize;

/// Clockwise distance from `from` to `to` on a circle of length `m`.
fn cw(from: usize, to: usize, m: usize) -> usize {
    (to + m - from) % m
}

impl Dtp {
    /// The direction of ray `r_i`.
    pub fn ray(&self, i: u32) -> Dir {
        2 * self.slot(i)
    }

    /// Whether `u = w` lies in the closed cone spanned by `r_a` and `r_b` (the
    /// sector of less than a half turn between them): the inner triangle `C a b`
    /// is active.
    pub fn in_cone2(&self, a: u32, b: u32, w: Dir) -> bool {
        let m = 4 * self.n();
        let (ra, rb) = (self.ray(a), self.ray(b));
        let d = cw(ra, rb, m);
        if d < m / 2 {
            cw(ra, w, m) <= d
        } else {
            cw(rb, w, m) <= m - d
        }
    }

    /// Whether `c` lies inside the image of link triangle `a b d`: the three rays do
    /// not fit in an open half-plane (every cyclic gap is under a half turn). These
    /// are the *exit triangles*, active for every walk point.
    pub fn is_exit(&self, t: [u32; 3]) -> bool {
        let n2 = 2 * self.n();
        let mut s = [self.slot(t[0]), self.slot(t[1]), self.slot(t[2])];
        s.sort_unstable();
        let gaps = [s[1] - s[0], s[2] - s[1], s[0] + n2 - s[2]];
        gaps.iter().all(|&g| g < self.n())
    }

    /// Whether the tetrahedron `C * t` is active at `w`: `t` is an exit triangle, or
    /// `w` lies in the cone of its three rays (the union of the pairwise cones, as
    /// the rays fit in a half-plane).
    pub fn tet_active(&self, t: [u32; 3], w: Dir) -> bool {
        self.is_exit(t)
            || self.in_cone2(t[0], t[1], w)
            || self.in_cone2(t[1], t[2], w)
            || self.in_cone2(t[0], t[2], w)
    }

    /// Whether the inner edge `C a` is active at `w` (`w` is its ray).
    pub fn inner_edge_active(&self, a: u32, w: Dir) -> bool {
        self.ray(a) == w
    }

    /// Orientation of the image of the counterclockwise link triangle `t`, which
    /// must be an exit triangle: positive when its rays turn counterclockwise.
    pub fn exit_sign(&self, t: [u32; 3]) -> Sign {
        let n2 = 2 * self.n();
        let (pa, pb, pd) = (self.slot(t[0]), self.slot(t[1]), self.slot(t[2]));
        // Clockwise from a we meet b first: the image runs clockwise.
        if cw(pa, pb, n2) < cw(pa, pd, n2) {
            Sign::Negative
        } else {
            Sign::Positive
        }
    }

    /// The unbarred ray directions in clockwise order, starting at slot 0's side:
    /// `(direction, vertex)` sorted by direction.
    pub fn rays_clockwise(&self) -> Vec<(Dir, u32)> {
        let mut r: Vec<(Dir, u32)> = (0..self.n() as u32).map(|i| (self.ray(i), i)).collect();
        r.sort_unstable();
        r
    }

    /// Which side of the line through `c` and `F(v_i)` vertex `j` lies on: true
    /// when `r_j` lies in the half-turn that starts at `r_i` clockwise (THEORY §4.3).
    pub fn clockwise_of(&self, i: u32, j: u32) -> bool {
        let n2 = 2 * self.n();
        cw(self.slot(i), self.slot(j), n2) < self.n()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cones_and_exit_triangles() {
        // n = 3: v0 at slot 0, v1 at slot 2, v2 at slot 4 of 6: rays 120° apart.
        let d = Dtp::from_positions(vec![0, 2, 4]).unwrap();
        assert!(d.is_exit([0, 1, 2]));
        assert!(d.in_cone2(0, 1, 2));
        assert!(!d.in_cone2(0, 1, 5));
        // v0 at 0, v1 at 1, v2 at 5 (of 6): all within a half-plane around slot 0.
        let e = Dtp::from_positions(vec![0, 1, 5]).unwrap();
        assert!(!e.is_exit([0, 1, 2]));
        assert!(e.tet_active([0, 1, 2], 11));
        assert!(!e.tet_active([0, 1, 2], 5));
    }
}
