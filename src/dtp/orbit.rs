//! Orbits of canonical DTPs under `G × mirror` (THEORY §4.2, §6).
//!
//! `G` is a group of vertex permutations of the link sphere `L` — its automorphism
//! group, orientation-reversing maps included (they are simplicial isomorphisms of
//! the star, so they act on DTPs the same way). `g` acts by renaming vertex `i` to
//! `g[i]` ([`Dtp::relabel`]) and re-canonicalising; the mirror of the plane is
//! already quotiented out by the canonical form, so on canonical DTPs only `G` acts.
//!
//! Representatives are found by the *minimal under the group* test: a canonical DTP
//! is its orbit's representative iff no `g·d` is lexicographically smaller. This costs
//! `O(|DTPs| · |G| · n)` time and `O(n)` extra memory per test, with no list of all
//! labelled DTPs. Burnside's lemma gives an independent orbit count from fixed points.

use super::enumerate::for_each_canonical;
use super::Dtp;
use crate::error::{Error, Result};
use crate::sphere::Sphere;
use std::cmp::Ordering;

/// One orbit of canonical DTPs under `G × mirror`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DtpOrbit {
    /// The lexicographically smallest canonical DTP of the orbit.
    pub rep: Dtp,
    /// Number of canonical DTPs in the orbit: `|G| / |stabiliser|`.
    pub orbit_size: u64,
    /// Indices into the group of the elements fixing `rep` (as a class).
    pub stabiliser: Vec<usize>,
}

/// Writes the canonical form of `g · d` into `out` (length `n`), allocation-free.
///
/// `g · d` puts vertex `g[i]` at slot `pos[i]`; canonicalising rotates vertex 0 to
/// slot 0 and mirrors if vertex 1 then lands in the second half.
fn act_into(d: &Dtp, g: &[u32], out: &mut [u16]) {
    let n = d.pos.len();
    let m = 2 * n as u16;
    for (i, &p) in d.pos.iter().enumerate() {
        out[g[i] as usize] = p;
    }
    let shift = m - out[0];
    for p in out.iter_mut() {
        *p = (*p + shift) % m;
    }
    if out[1] as usize >= n {
        for p in out.iter_mut() {
            *p = (m - *p) % m;
        }
    }
}

/// The canonical DTP `g · d`.
pub fn act(d: &Dtp, g: &[u32]) -> Dtp {
    let mut out = vec![0u16; d.n()];
    act_into(d, g, &mut out);
    Dtp { pos: out }
}

fn check_group(n: usize, group: &[Vec<u32>]) -> Result<()> {
    if !(2..=super::enumerate::MAX_VERTICES).contains(&n) {
        return Err(Error::Input(format!(
            "DTP orbits need 2 <= n <= {}, got {n}",
            super::enumerate::MAX_VERTICES
        )));
    }
    if group.is_empty() {
        return Err(Error::Input(
            "the group is empty (it must contain the identity)".into(),
        ));
    }
    for (k, g) in group.iter().enumerate() {
        let mut seen = vec![false; n];
        if g.len() != n
            || g.iter()
                .any(|&x| x as usize >= n || std::mem::replace(&mut seen[x as usize], true))
        {
            return Err(Error::Input(format!(
                "group element {k} is not a permutation of 0..{n}"
            )));
        }
    }
    Ok(())
}

/// One representative per orbit of `G × mirror` on the canonical DTPs of `n`
/// vertices, in lexicographic order of representatives, with orbit sizes and
/// stabilisers.
///
/// `group` must be a group (closed under composition, containing the identity); the
/// orbit sizes are `|G| / |Stab|`, so a non-group gives inconsistent sizes, which the
/// Burnside certificate ([`burnside`]) detects.
///
/// Complexity: `O((n-1)! 2^(n-2) · |G| · n)` time, output-sized memory.
pub fn orbits(n: usize, group: &[Vec<u32>]) -> Result<Vec<DtpOrbit>> {
    check_group(n, group)?;
    let order = group.len() as u64;
    let mut buf = vec![0u16; n];
    let mut out = Vec::new();
    for_each_canonical(n, |d| {
        let mut stab = Vec::new();
        for (k, g) in group.iter().enumerate() {
            act_into(d, g, &mut buf);
            match buf.as_slice().cmp(d.pos.as_slice()) {
                Ordering::Less => return,
                Ordering::Equal => stab.push(k),
                Ordering::Greater => {}
            }
        }
        out.push(DtpOrbit {
            rep: d.clone(),
            orbit_size: order / stab.len() as u64,
            stabiliser: stab,
        });
    });
    Ok(out)
}

/// Streams the orbit representatives among the canonical DTPs with the given
/// prefix (see [`super::enumerate::for_each_canonical_with_prefix`]): calls
/// `f(rep, orbit_size)` for each, without storing them. Over all prefixes of one
/// length this visits exactly the representatives of [`orbits`].
///
/// `group` must be a valid group on `0..n` (as checked by [`orbits`]).
pub fn for_each_orbit_with_prefix(n: usize, group: &[Vec<u32>], prefix: &[u16], mut f: impl FnMut(&Dtp, u64)) {
    let order = group.len() as u64;
    let mut buf = vec![0u16; n];
    super::enumerate::for_each_canonical_with_prefix(n, prefix, |d| {
        let mut stab = 0u64;
        for g in group {
            act_into(d, g, &mut buf);
            match buf.as_slice().cmp(d.pos.as_slice()) {
                Ordering::Less => return,
                Ordering::Equal => stab += 1,
                Ordering::Greater => {}
            }
        }
        f(d, order / stab);
    });
}

/// Burnside certificate data: `(Σ_g fix(g), |G|)`, where `fix(g)` counts the canonical
/// DTPs with `g·d = d`. The number of orbits is the quotient; it is computed by
/// counting fixed points, independently of the representative test in [`orbits`].
pub fn burnside(n: usize, group: &[Vec<u32>]) -> Result<(u64, u64)> {
    check_group(n, group)?;
    let mut buf = vec![0u16; n];
    let mut fixed: u64 = 0;
    for_each_canonical(n, |d| {
        for g in group {
            act_into(d, g, &mut buf);
            if buf == d.pos {
                fixed += 1;
            }
        }
    });
    Ok((fixed, group.len() as u64))
}

/// All vertex permutations of `s` that map triangles to triangles (orientation
/// preserving and reversing), found by a search over rotation systems: an
/// automorphism is fixed by the image of one directed edge `0 -> x` and whether it
/// keeps or reverses orientation, and then propagates along the rotation system.
///
/// The identity comes first. The lead may replace this by `Sphere::automorphisms`
/// once that lands; this is the stand-in the `dtp` CLI uses.
///
/// Complexity: `O(E)` candidates (`2E` directed edges times two orientations), each
/// propagated and checked in `O(E log E)`.
pub fn sphere_group_by_search(s: &Sphere) -> Vec<Vec<u32>> {
    let n = s.n();
    let tris = s.sorted_triangles();
    let x0 = s.neighbours(0)[0];
    let mut group = Vec::new();
    for u in 0..n as u32 {
        for &v in s.neighbours(u) {
            for reverse in [false, true] {
                if let Some(g) = propagate(s, x0, u, v, reverse) {
                    let mut img: Vec<[u32; 3]> = tris
                        .iter()
                        .map(|t| {
                            let mut m = t.map(|x| g[x as usize]);
                            m.sort_unstable();
                            m
                        })
                        .collect();
                    img.sort_unstable();
                    if img == tris {
                        group.push(g);
                    }
                }
            }
        }
    }
    group.sort_unstable();
    group.dedup();
    let id: Vec<u32> = (0..n as u32).collect();
    if let Some(k) = group.iter().position(|g| *g == id) {
        group.swap(0, k);
    }
    group
}

/// Extends `0 -> u`, `x0 -> v` along the rotation system (reversed if `reverse`);
/// `None` if the extension is inconsistent or not a bijection.
fn propagate(s: &Sphere, x0: u32, u: u32, v: u32, reverse: bool) -> Option<Vec<u32>> {
    let n = s.n();
    let mut g = vec![u32::MAX; n];
    let mut hit = vec![false; n];
    g[0] = u;
    hit[u as usize] = true;
    // (vertex, a neighbour already mapped) pairs to expand.
    let mut queue = vec![(0u32, x0)];
    if g[x0 as usize] == u32::MAX {
        if hit[v as usize] {
            return None;
        }
        g[x0 as usize] = v;
        hit[v as usize] = true;
    }
    let mut done = vec![false; n];
    while let Some((x, y)) = queue.pop() {
        if done[x as usize] {
            continue;
        }
        done[x as usize] = true;
        let (rx, ry) = (s.neighbours(x), s.neighbours(g[x as usize]));
        if rx.len() != ry.len() {
            return None;
        }
        let d = rx.len();
        let i0 = rx.iter().position(|&w| w == y)?;
        let j0 = ry.iter().position(|&w| w == g[y as usize])?;
        for k in 0..d {
            let a = rx[(i0 + k) % d];
            let b = if reverse {
                ry[(j0 + d - k) % d]
            } else {
                ry[(j0 + k) % d]
            };
            if g[a as usize] == u32::MAX {
                if hit[b as usize] {
                    return None;
                }
                g[a as usize] = b;
                hit[b as usize] = true;
            } else if g[a as usize] != b {
                return None;
            }
            if !done[a as usize] {
                queue.push((a, x));
            }
        }
    }
    if g.contains(&u32::MAX) {
        return None;
    }
    Some(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tetrahedron_group_has_order_24() {
        let s = Sphere::from_triangles(4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]).unwrap();
        let g = sphere_group_by_search(&s);
        assert_eq!(g.len(), 24);
        assert_eq!(g[0], vec![0, 1, 2, 3]);
    }

    #[test]
    fn trivial_group_gives_singleton_orbits() {
        let id = vec![(0..5u32).collect::<Vec<_>>()];
        let o = orbits(5, &id).unwrap();
        assert_eq!(o.len(), 192);
        assert!(o
            .iter()
            .all(|x| x.orbit_size == 1 && x.stabiliser == vec![0]));
        assert!(orbits(5, &[vec![0, 1, 2, 3, 3]]).is_err());
    }
}
