//! Inner structure at an edge lying in `∂M` (proofs/boundary.md, "Boundary edges",
//! Lemma B7; THEORY §9.1).
//!
//! An edge `ab ⊂ ∂M` has a *path* as link, `v_0 … v_d`, whose end vertices lie in
//! `∂M`; the star's two boundary triangles are `a b v_0` and `a b v_d`. Along the
//! path the link vertices change side of the line `F(a) F(b)` `j` times; the `j`
//! exit points `p_0 … p_{j−1}` are the tetrahedra where they do, in path order.
//! The path is cut at the exit points into `j + 1` segments, the first on the side
//! of `v_0`, alternating. Over a point near the edge image on side `s`, the star
//! fiber has one arc per segment on side `s`, joining the segment's two ends; an end
//! that is a path end lies on a boundary triangle, on `∂M`. So an exit point is
//! joined to the exit point before or after it, or to `∂M` (its own partner, as in
//! a partial pairing), and a segment with no exit point (only when `j = 0`) is an
//! arc with both ends on `∂M` that meets no exit point: a *free* arc.

/// One side of the star fiber of a boundary edge.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SideMatching {
    /// Partner of each exit point; an exit point whose inner arc ends on `∂M` is
    /// its own partner.
    pub partner: Vec<u8>,
    /// Arcs of this side meeting no exit point (both ends on `∂M`).
    pub free_arcs: u32,
}

/// The inner structure of a boundary edge with `j` exit points, `v_0` above
/// (`first_above`) or below: `[above, below]`.
pub fn sides(j: usize, first_above: bool) -> [SideMatching; 2] {
    let mut out = [SideMatching { partner: (0..j as u8).collect(), free_arcs: 0 }, SideMatching {
        partner: (0..j as u8).collect(),
        free_arcs: 0,
    }];
    // Segment i runs from end i to end i + 1, ends 0 and j + 1 being the path's
    // ends and end i (1 ≤ i ≤ j) the exit point i − 1; it lies above iff
    // `first_above` flipped i times.
    for seg in 0..=j {
        let above = first_above ^ (seg % 2 == 1);
        let side = &mut out[usize::from(!above)];
        let (from, to) = (seg.checked_sub(1), (seg < j).then_some(seg));
        match (from, to) {
            (Some(x), Some(y)) => {
                side.partner[x] = y as u8;
                side.partner[y] = x as u8;
            }
            (None, None) => side.free_arcs += 1,
            // One end on ∂M: the exit point keeps itself as partner.
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_types_by_hand() {
        // j = 0, v_0 above: one free arc above, nothing below (a fold of F|∂M).
        let [a, b] = sides(0, true);
        assert_eq!((a.free_arcs, b.free_arcs), (1, 0));
        // j = 1: the exit point reaches ∂M on both sides (a regular boundary edge).
        let [a, b] = sides(1, false);
        assert_eq!((a.partner.clone(), b.partner.clone()), (vec![0], vec![0]));
        // j = 2, v_0 above: above p_0 and p_1 each end on ∂M, below they are joined.
        let [a, b] = sides(2, true);
        assert_eq!((a.partner.clone(), a.free_arcs), (vec![0, 1], 0));
        assert_eq!(b.partner, vec![1, 0]);
        // j = 3, v_0 below: below 0-∂M and 1-2, above 0-1 and 2-∂M.
        let [a, b] = sides(3, false);
        assert_eq!(a.partner, vec![1, 0, 2]);
        assert_eq!(b.partner, vec![0, 2, 1]);
    }

    #[test]
    fn every_exit_point_has_one_inner_arc_per_side_and_the_ends_count() {
        for j in 0..12 {
            for first in [true, false] {
                let [a, b] = sides(j, first);
                // An involution on each side.
                for s in [&a, &b] {
                    for x in 0..j {
                        assert_eq!(s.partner[s.partner[x] as usize] as usize, x);
                    }
                }
                // The two path ends are ends on ∂M: two fixed points in all, over
                // both sides, or one free arc.
                let fixed = [&a, &b].iter().map(|s| (0..j).filter(|&x| s.partner[x] as usize == x).count()).sum::<usize>();
                assert_eq!(fixed + 2 * (a.free_arcs + b.free_arcs) as usize, 2);
                // Consecutive exit points are joined on exactly one side.
                for x in 0..j.saturating_sub(1) {
                    let joined = [&a, &b].iter().filter(|s| s.partner[x] as usize == x + 1).count();
                    assert_eq!(joined, 1);
                }
            }
        }
    }
}
