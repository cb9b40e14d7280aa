//! Depth-first enumeration of perfect matchings that tracks, incrementally, the
//! cycles each partial matching closes with several fixed inner matchings.
//!
//! Adding an outer pair `(x, y)` to the paths of `inner ∪ O` either closes the
//! path `x … y` into a cycle or joins two paths: O(1) with an "other end" array,
//! undone on backtracking. Each path carries a bit set of *tags* (for crossings:
//! which edge's exit points it contains), so a closed cycle reports its tags.
//! This is what makes `(2p − 1)!!` matchings affordable for `2p = 20`.

/// Cycle bookkeeping for one inner matching.
#[derive(Clone, Debug)]
pub struct Tracker {
    end: Vec<u8>,
    tag: Vec<u8>,
    /// Number of closed cycles for each tag set (index = tag bits).
    pub closed: [u32; 4],
    log: Vec<(u8, u8, u8, u8)>,
}

/// Marks a closed cycle in the undo log.
const CLOSED: u8 = u8::MAX;

impl Tracker {
    /// Paths are the pairs of `inner`; point `x` carries tag bits `tags[x]`.
    pub fn new(inner: &[u8], tags: &[u8]) -> Tracker {
        let tag = (0..inner.len()).map(|x| tags[x] | tags[inner[x] as usize]).collect();
        Tracker { end: inner.to_vec(), tag, closed: [0; 4], log: Vec::with_capacity(inner.len()) }
    }

    /// Adds the outer pair `(x, y)` (both free path ends).
    #[inline]
    pub fn add(&mut self, x: u8, y: u8) {
        let (xi, yi) = (x as usize, y as usize);
        if self.end[xi] == y {
            let t = self.tag[xi];
            self.closed[t as usize] += 1;
            self.log.push((CLOSED, t, 0, 0));
        } else {
            let (ex, ey) = (self.end[xi], self.end[yi]);
            let (tx, ty) = (self.tag[xi], self.tag[yi]);
            let t = tx | ty;
            self.end[ex as usize] = ey;
            self.end[ey as usize] = ex;
            self.tag[ex as usize] = t;
            self.tag[ey as usize] = t;
            self.log.push((ex, ey, tx, ty));
        }
    }

    /// Undoes the last [`Tracker::add`] of `(x, y)`.
    #[inline]
    pub fn undo(&mut self, x: u8, y: u8) {
        let (ex, ey, tx, ty) = self.log.pop().expect("undo after add");
        if ex == CLOSED {
            self.closed[ey as usize] -= 1;
        } else {
            self.end[ex as usize] = x;
            self.end[ey as usize] = y;
            self.tag[ex as usize] = tx;
            self.tag[ey as usize] = ty;
        }
    }
}

/// Visits every perfect matching on `points` points that pairs point 0 with
/// `first`, maintaining `trackers`; calls `leaf(trackers, partner)` at each.
pub fn dfs_from(
    points: usize,
    first: u8,
    trackers: &mut [Tracker],
    leaf: &mut impl FnMut(&[Tracker], &[u8]),
) {
    let mut partner = vec![u8::MAX; points];
    partner[0] = first;
    partner[first as usize] = 0;
    for t in trackers.iter_mut() {
        t.add(0, first);
    }
    rec(&mut partner, trackers, leaf);
}

fn rec(partner: &mut [u8], trackers: &mut [Tracker], leaf: &mut impl FnMut(&[Tracker], &[u8])) {
    let Some(x) = partner.iter().position(|&p| p == u8::MAX) else {
        leaf(trackers, partner);
        return;
    };
    for y in x + 1..partner.len() {
        if partner[y] != u8::MAX {
            continue;
        }
        partner[x] = y as u8;
        partner[y] = x as u8;
        for t in trackers.iter_mut() {
            t.add(x as u8, y as u8);
        }
        rec(partner, trackers, leaf);
        for t in trackers.iter_mut() {
            t.undo(x as u8, y as u8);
        }
        partner[x] = u8::MAX;
        partner[y] = u8::MAX;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pairing::{count_cycles, for_each_matching};

    #[test]
    fn incremental_cycles_equal_direct_counts() {
        let a: Vec<u8> = (0..8).map(|x| x ^ 1).collect();
        let b: Vec<u8> = (0..8u8).map(|x| if x % 2 == 1 { (x + 1) % 8 } else { (x + 7) % 8 }).collect();
        let tags = vec![1u8; 8];
        let mut direct = Vec::new();
        for_each_matching(8, |o| direct.push((o.to_vec(), count_cycles(&a, o), count_cycles(&b, o))));
        let mut inc = Vec::new();
        for first in 1..8u8 {
            let mut tr = vec![Tracker::new(&a, &tags), Tracker::new(&b, &tags)];
            dfs_from(8, first, &mut tr, &mut |t, o| inc.push((o.to_vec(), t[0].closed[1], t[1].closed[1])));
        }
        direct.sort();
        inc.sort();
        assert_eq!(direct, inc);
    }
}
