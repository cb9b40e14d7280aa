//! Exact realisation of a DTP by image coordinates (THEORY §4.2: every DTP is
//! realisable).
//!
//! With `c = F(C) = (0, 0)`, slot `p < n` points along `(2p - (n-1), 2)` and slot
//! `p >= n` along the opposite of slot `p - n`: the slots `0..n` run left to right
//! along the line `y = 2` (clockwise), the slots `n..2n` right to left along `y = -2`,
//! and slot `p + n` is antipodal to slot `p`. Vertex `i` is put at radius factor
//! `r_i` times its slot direction. Every coordinate is a small integer, so it is
//! an exact `f64`, and [`crate::predicates::orient2d`] decides every question exactly.

use super::sector::Dir;
use super::Dtp;
use crate::predicates::Point;

/// Radius factor of vertex `i`: varies with `i` so that few triples of images are
/// collinear (collinear triples are harmless: no question here depends on them).
fn radius(i: usize) -> f64 {
    [3.0, 5.0, 4.0, 7.0, 6.0, 11.0, 8.0, 13.0, 9.0, 10.0][i % 10] + (i / 10) as f64
}

/// The direction vector of a walk direction `w` in doubled slot coordinates
/// (`0..4n`; even `w = 2p` is slot `p`, odd `w` lies strictly between two slots).
///
/// `w < 2n - 1` gives `(w - (n-1), 2)`, `w = 2n - 1` gives `(1, 0)` (between the
/// last top slot and the first bottom one), and `w >= 2n` the opposite of `w - 2n`.
pub fn direction(n: usize, w: Dir) -> Point {
    let m = 4 * n;
    let w = w % m;
    if w >= 2 * n {
        let [x, y] = direction(n, w - 2 * n);
        return [-x, -y];
    }
    if w == 2 * n - 1 {
        return [1.0, 0.0];
    }
    [w as f64 - (n as f64 - 1.0), 2.0]
}

/// Image coordinates `F(v_i)` realising `d` with `F(C) = (0, 0)`.
///
/// Complexity: `O(n)`.
pub fn realise(d: &Dtp) -> Vec<Point> {
    let n = d.n();
    (0..n)
        .map(|i| {
            let [x, y] = direction(n, d.ray(i as u32));
            let r = radius(i);
            [x * r, y * r]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dtp::enumerate::for_each_canonical;
    use crate::predicates::{cross_sign, Sign};

    /// Clockwise "less than" on directions: half-plane class, then cross product.
    fn cw_key_less(a: Point, b: Point) -> bool {
        // Upper class: angle in (0, π] measured clockwise from the negative x axis
        // is the top half-plane (y > 0) plus the negative x axis.
        let upper = |p: Point| p[1] > 0.0 || (p[1] == 0.0 && p[0] > 0.0);
        match (upper(a), upper(b)) {
            (true, false) => true,
            (false, true) => false,
            // Same half: a before b clockwise iff b is clockwise of a.
            _ => cross_sign(a, b) == Sign::Negative,
        }
    }

    #[test]
    fn realised_rays_read_back_the_dtp() {
        for n in 3..=6 {
            for_each_canonical(n, |d| {
                let pts = realise(d);
                // All 2n rays (points and their negatives), sorted clockwise, starting
                // from the first top-half direction, must give back the word.
                let mut rays: Vec<(Point, (u32, bool))> = Vec::new();
                for (i, &p) in pts.iter().enumerate() {
                    rays.push((p, (i as u32, false)));
                    rays.push(([-p[0], -p[1]], (i as u32, true)));
                }
                rays.sort_by(|a, b| {
                    if cw_key_less(a.0, b.0) {
                        std::cmp::Ordering::Less
                    } else if cw_key_less(b.0, a.0) {
                        std::cmp::Ordering::Greater
                    } else {
                        panic!("two rays on one direction")
                    }
                });
                let word = d.word();
                let got: Vec<(u32, bool)> = rays.iter().map(|r| r.1).collect();
                let want: Vec<(u32, bool)> = word.iter().map(|s| (s.vertex, s.barred)).collect();
                assert_eq!(got, want, "dtp {d}");
            });
        }
    }

    #[test]
    fn realised_rays_read_back_rotated_and_mirrored_dtps_up_to_n_12() {
        // Sample canonical DTPs, then rotate and mirror them so slot 0 is not v0.
        for n in 7..=12 {
            let mut k = 0usize;
            let mut seen = 0;
            crate::dtp::enumerate::CanonicalDtps::new(n)
                .step_by(4099)
                .take(40)
                .for_each(|d| {
                    k += 1;
                    let e = if k % 2 == 0 {
                        d.rotate(k % (2 * n))
                    } else {
                        d.mirror().rotate(k)
                    };
                    check_reads_back(&e);
                    seen += 1;
                });
            assert!(seen > 0);
        }
    }

    fn check_reads_back(d: &Dtp) {
        let pts = realise(d);
        let mut rays: Vec<(Point, (u32, bool))> = Vec::new();
        for (i, &p) in pts.iter().enumerate() {
            rays.push((p, (i as u32, false)));
            rays.push(([-p[0], -p[1]], (i as u32, true)));
        }
        rays.sort_by(|a, b| {
            if cw_key_less(a.0, b.0) {
                std::cmp::Ordering::Less
            } else {
                std::cmp::Ordering::Greater
            }
        });
        let got: Vec<(u32, bool)> = rays.iter().map(|r| r.1).collect();
        let want: Vec<(u32, bool)> = d.word().iter().map(|s| (s.vertex, s.barred)).collect();
        assert_eq!(got, want, "dtp {d}");
    }

    #[test]
    fn half_slot_directions_lie_strictly_between() {
        let n = 5;
        for w in 0..4 * n {
            let a = direction(n, w);
            let b = direction(n, w + 1);
            // Consecutive directions turn clockwise by less than a half turn.
            assert_eq!(cross_sign(a, b), Sign::Negative, "w = {w}");
        }
    }
}
