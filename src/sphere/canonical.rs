//! Canonical codes of triangulated spheres (THEORY §4.1; the vertex links of thesis
//! §7.3.1): a complete invariant of the combinatorial type, where
//! orientation-reversing isomorphisms count.
//!
//! # The BFS code
//! A *dart* is a directed edge `x -> y`. Given a dart and a sense of rotation
//! (counterclockwise, or clockwise = the mirror image), number the vertices by
//! breadth-first search: `x` gets 1, `y` 2; then every numbered vertex, in number
//! order, lists its neighbours going round it in the chosen sense, starting at the
//! neighbour it was first reached from (for `x`: at `y`), numbering new ones as
//! they appear. The code is the concatenation of these lists (1-based numbers),
//! each followed by a 0. It has `2E + n = 7n - 12` entries and determines the
//! labelled rotation system, so two (dart, sense) pairs give equal codes exactly
//! when an isomorphism maps one to the other (Brinkmann–McKay, *plantri*, 2007).
//!
//! # The canonical code
//! Starting darts are restricted to an isomorphism-invariant class: darts `x -> y`
//! where `x` has the minimum degree `δ` of the sphere and `y` has the largest
//! degree among neighbours of degree-`δ` vertices. The canonical code is the
//! lexicographically smallest BFS code over that class and both senses. The pairs
//! attaining it form one orbit of the automorphism group, which acts freely on
//! (dart, sense) pairs, so they list the automorphisms.
//!
//! Complexity: `O(c · n)` for `c` class darts (early abort makes most codes cost
//! far less), `c ≤ 2E`.

use std::cmp::Ordering;
use std::fmt;
use std::str::FromStr;

use super::Sphere;
use crate::error::{Error, Result};

/// A rotation system seen by the BFS code: neighbours of `v` in counterclockwise
/// order, and for the neighbour `w` at position `i` of `v`, the position of `v`
/// around `w` (`rev`).
pub(crate) trait Rotations {
    fn n(&self) -> usize;
    fn deg(&self, v: usize) -> usize;
    fn nb(&self, v: usize, i: usize) -> usize;
    fn rev(&self, v: usize, i: usize) -> usize;
}

/// Reusable buffers for BFS codes (avoids allocation in the generator's hot loop).
#[derive(Default, Clone)]
pub(crate) struct Scratch {
    /// `label[v]` = 1-based BFS number of `v` (0 = not yet reached).
    pub label: Vec<u32>,
    /// `order[k]` = vertex numbered `k + 1`.
    pub order: Vec<u32>,
    first: Vec<u32>,
    /// The code of the last completed run.
    pub code: Vec<u32>,
}

/// A starting point of a BFS code: vertex `v`, its neighbour at position `i`, and
/// the sense (`rev` = clockwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Start {
    pub v: u32,
    pub i: u32,
    pub rev: bool,
}

/// Computes the BFS code from `start` into `s.code`, comparing it on the fly with
/// `best`. Returns `Greater` as soon as the code exceeds `best` (then `s` holds a
/// partial result), `Less` (always when `best` is `None`) or `Equal` with the full
/// code, labelling and order in `s`. `O(n + E)`.
pub(crate) fn bfs_code<R: Rotations>(r: &R, start: Start, best: Option<&[u32]>, s: &mut Scratch) -> Ordering {
    let n = r.n();
    s.label.clear();
    s.label.resize(n, 0);
    s.first.clear();
    s.first.resize(n, 0);
    s.order.clear();
    s.code.clear();
    let mut state = if best.is_some() {
        Ordering::Equal
    } else {
        Ordering::Less
    };
    let best = best.unwrap_or(&[]);
    let v0 = start.v as usize;
    s.label[v0] = 1;
    s.first[v0] = start.i;
    s.order.push(start.v);
    let mut next = 2u32;
    let mut head = 0;
    while head < s.order.len() {
        let x = s.order[head] as usize;
        head += 1;
        let d = r.deg(x);
        let mut idx = s.first[x] as usize;
        for t in 0..d {
            if t > 0 {
                idx = if start.rev {
                    if idx == 0 {
                        d - 1
                    } else {
                        idx - 1
                    }
                } else if idx + 1 == d {
                    0
                } else {
                    idx + 1
                };
            }
            let w = r.nb(x, idx);
            if s.label[w] == 0 {
                s.label[w] = next;
                next += 1;
                s.first[w] = r.rev(x, idx) as u32;
                s.order.push(w as u32);
            }
            let c = s.label[w];
            if state == Ordering::Equal {
                match c.cmp(&best[s.code.len()]) {
                    Ordering::Greater => return Ordering::Greater,
                    Ordering::Less => state = Ordering::Less,
                    Ordering::Equal => {}
                }
            }
            s.code.push(c);
        }
        if state == Ordering::Equal {
            // A shorter list (smaller degree) is smaller: 0 beats every label.
            if best[s.code.len()] != 0 {
                state = Ordering::Less;
            }
        }
        s.code.push(0);
    }
    state
}

/// The result of minimising BFS codes over a class of starts.
pub(crate) struct Canon {
    pub code: Vec<u32>,
    /// Every start attaining `code`, with its vertex order (`order[k]` = vertex
    /// numbered `k + 1`).
    pub hits: Vec<(Start, Vec<u32>)>,
}

/// Minimises the BFS code over `class` (non-empty). `O(|class| · (n + E))` worst case.
pub(crate) fn canon_over<R: Rotations>(r: &R, class: &[Start], s: &mut Scratch) -> Canon {
    let mut best: Option<Vec<u32>> = None;
    let mut hits: Vec<(Start, Vec<u32>)> = Vec::new();
    for &st in class {
        match bfs_code(r, st, best.as_deref(), s) {
            Ordering::Less => {
                best = Some(s.code.clone());
                hits.clear();
                hits.push((st, s.order.clone()));
            }
            Ordering::Equal => hits.push((st, s.order.clone())),
            Ordering::Greater => {}
        }
    }
    Canon {
        code: best.unwrap_or_default(),
        hits,
    }
}

/// The starting class of the canonical code: darts `x -> y` with `deg x` minimal and
/// `deg y` maximal among neighbours of minimum-degree vertices, both senses.
pub(crate) fn degree_class<R: Rotations>(r: &R) -> Vec<Start> {
    let n = r.n();
    let delta = (0..n).map(|v| r.deg(v)).min().unwrap_or(0);
    let mut top = 0;
    for x in (0..n).filter(|&x| r.deg(x) == delta) {
        for i in 0..delta {
            top = top.max(r.deg(r.nb(x, i)));
        }
    }
    let mut class = Vec::new();
    for x in (0..n).filter(|&x| r.deg(x) == delta) {
        for i in 0..delta {
            if r.deg(r.nb(x, i)) == top {
                for rev in [false, true] {
                    class.push(Start {
                        v: x as u32,
                        i: i as u32,
                        rev,
                    });
                }
            }
        }
    }
    class
}

/// A [`Sphere`] seen as [`Rotations`], with the reverse positions precomputed.
pub(crate) struct SphereRot<'a> {
    rot: &'a [Vec<u32>],
    rev: Vec<Vec<u32>>,
}

impl<'a> SphereRot<'a> {
    pub fn new(s: &'a Sphere) -> Self {
        let rot = &s.rotation[..];
        let mut pos = std::collections::HashMap::with_capacity(rot.len() * 6);
        for (v, r) in rot.iter().enumerate() {
            for (i, &w) in r.iter().enumerate() {
                pos.insert((v as u32, w), i as u32);
            }
        }
        let rev = rot
            .iter()
            .enumerate()
            .map(|(v, r)| r.iter().map(|&w| pos[&(w, v as u32)]).collect())
            .collect();
        SphereRot { rot, rev }
    }
}

impl Rotations for SphereRot<'_> {
    fn n(&self) -> usize {
        self.rot.len()
    }
    fn deg(&self, v: usize) -> usize {
        self.rot[v].len()
    }
    fn nb(&self, v: usize, i: usize) -> usize {
        self.rot[v][i] as usize
    }
    fn rev(&self, v: usize, i: usize) -> usize {
        self.rev[v][i] as usize
    }
}

/// Builds a sphere from a rotation system known to be valid (counterclockwise
/// lists), in the normal form every canonical sphere has: each rotation starts at
/// its smallest neighbour, triangles start at their smallest vertex and are sorted.
/// `O(E log E)`.
pub(crate) fn sphere_from_rotation(rot: Vec<Vec<u32>>) -> Sphere {
    let n = rot.len();
    let mut triangles = Vec::with_capacity(2 * n - 4);
    for (v, r) in rot.iter().enumerate() {
        let v = v as u32;
        for k in 0..r.len() {
            let (w, x) = (r[k], r[(k + 1) % r.len()]);
            if v < w && v < x {
                triangles.push([v, w, x]);
            }
        }
    }
    triangles.sort_unstable();
    let rotation = rot
        .into_iter()
        .map(|mut r| {
            let m = (0..r.len()).min_by_key(|&i| r[i]).unwrap_or(0);
            r.rotate_left(m);
            r
        })
        .collect();
    Sphere { n, triangles, rotation }
}

/// A canonical code: equal for two spheres exactly when they are isomorphic
/// (orientation-reversing maps allowed).
///
/// Printed form (`Display`, parsed by `FromStr`): `n:` followed by one
/// comma-separated neighbour list per vertex of the canonical form, in vertex
/// order, each list counterclockwise starting at the vertex's BFS parent. Vertices
/// are letters `a..z A..Z` when `n <= 52` (the tetrahedron is `4:bcd,adc,abd,acb`),
/// otherwise 0-based decimal numbers joined by `.`. It contains no spaces, so it
/// can be pasted on a command line. (plantri's `-a` text uses the same letters
/// with clockwise lists.)
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SphereCode {
    n: u32,
    code: Vec<u32>,
}

impl SphereCode {
    /// Number of vertices.
    pub fn n(&self) -> usize {
        self.n as usize
    }
    /// The BFS code itself: 1-based labels, each vertex's list ended by 0.
    pub fn as_slice(&self) -> &[u32] {
        &self.code
    }
    /// The canonical rotation system: `lists[v]` = neighbours of `v` (0-based),
    /// counterclockwise.
    pub fn rotation(&self) -> Vec<Vec<u32>> {
        self.code
            .split(|&c| c == 0)
            .take(self.n as usize)
            .map(|l| l.iter().map(|&c| c - 1).collect())
            .collect()
    }
    /// Compact byte form (`Vec<u8>`), for hashing and storage: the code entries
    /// as bytes when `n < 255`, otherwise little-endian `u32`s after a 255 marker.
    pub fn to_bytes(&self) -> Vec<u8> {
        if self.n < 255 {
            self.code.iter().map(|&c| c as u8).collect()
        } else {
            let mut b = vec![255u8];
            for c in &self.code {
                b.extend_from_slice(&c.to_le_bytes());
            }
            b
        }
    }
}

/// The vertex letters of the `n:lists` text forms (`n <= 52`).
pub(crate) const LETTERS: &[u8] = b"abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";

/// Formats a rotation system (counterclockwise lists) in the `n:lists` text form.
pub(crate) fn format_rotation(rot: &[Vec<u32>]) -> String {
    let n = rot.len();
    let mut s = format!("{n}:");
    for (v, r) in rot.iter().enumerate() {
        if v > 0 {
            s.push(',');
        }
        if n <= LETTERS.len() {
            s.extend(r.iter().map(|&w| LETTERS[w as usize] as char));
        } else {
            let parts: Vec<String> = r.iter().map(|w| w.to_string()).collect();
            s.push_str(&parts.join("."));
        }
    }
    s
}

/// Parses the `n:lists` text form into counterclockwise neighbour lists (also
/// accepts a space after `n`, as plantri's `-a` output has).
pub(crate) fn parse_rotation(text: &str) -> Result<Vec<Vec<u32>>> {
    let bad = |m: String| Error::Input(format!("sphere code {text:?}: {m}"));
    let text = text.trim();
    let (head, body) = text
        .split_once([':', ' '])
        .ok_or_else(|| bad("expected `n:lists`".into()))?;
    let n: usize = head
        .trim()
        .parse()
        .map_err(|_| bad(format!("vertex count {head:?} is not a number")))?;
    let lists: Vec<&str> = body.trim().split(',').collect();
    if lists.len() != n {
        return Err(bad(format!("{} neighbour lists for {n} vertices", lists.len())));
    }
    let numeric = body.bytes().any(|b| b.is_ascii_digit());
    let mut rot = Vec::with_capacity(n);
    for (v, l) in lists.iter().enumerate() {
        let r: Vec<u32> = if numeric {
            l.split('.')
                .map(|t| {
                    t.trim()
                        .parse::<u32>()
                        .map_err(|_| bad(format!("vertex {v}: {t:?} is not a number")))
                })
                .collect::<Result<_>>()?
        } else {
            l.bytes()
                .map(|c| {
                    LETTERS
                        .iter()
                        .position(|&x| x == c)
                        .map(|p| p as u32)
                        .ok_or_else(|| bad(format!("vertex {v}: {:?} is not a vertex letter", c as char)))
                })
                .collect::<Result<_>>()?
        };
        if let Some(&w) = r.iter().find(|&&w| w as usize >= n) {
            return Err(bad(format!("vertex {v}: neighbour {w} out of range 0..{n}")));
        }
        rot.push(r);
    }
    Ok(rot)
}

impl fmt::Display for SphereCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&format_rotation(&self.rotation()))
    }
}

impl FromStr for SphereCode {
    type Err = Error;
    /// Parses a code and checks that it is canonical (the canonical code of the
    /// sphere it describes), so every `SphereCode` value is canonical.
    fn from_str(s: &str) -> Result<SphereCode> {
        let sphere = Sphere::from_code(s)?;
        let code = sphere.canonical_code();
        if code.rotation() != parse_rotation(s)? {
            return Err(Error::Input(format!(
                "sphere code {s:?} describes a sphere but is not canonical; its canonical code is {code}"
            )));
        }
        Ok(code)
    }
}

/// Canonical labelling data of a sphere.
pub(crate) struct CanonicalData {
    pub code: SphereCode,
    /// `relabel[v]` = canonical label of `v`.
    pub relabel: Vec<u32>,
    pub canon: Canon,
}

pub(crate) fn canonical_data<R: Rotations>(r: &R) -> CanonicalData {
    let mut s = Scratch::default();
    let class = degree_class(r);
    let canon = canon_over(r, &class, &mut s);
    let (_, order) = &canon.hits[0];
    let mut relabel = vec![0u32; r.n()];
    for (k, &v) in order.iter().enumerate() {
        relabel[v as usize] = k as u32;
    }
    CanonicalData {
        code: SphereCode {
            n: r.n() as u32,
            code: canon.code.clone(),
        },
        relabel,
        canon,
    }
}

impl Sphere {
    /// The canonical code (see the module doc). `O(c · n)`, `c` = starting darts.
    pub fn canonical_code(&self) -> SphereCode {
        canonical_data(&SphereRot::new(self)).code
    }

    /// The canonical form and the relabelling `perm` (`perm[v]` = new label of `v`)
    /// that maps `self` onto it, possibly reversing orientation. Isomorphic spheres
    /// have equal (`==`) canonical forms, and the canonical form's code from dart
    /// `0 -> 1`, counterclockwise, is [`Sphere::canonical_code`].
    pub fn canonical_form(&self) -> (Sphere, Vec<u32>) {
        let d = canonical_data(&SphereRot::new(self));
        (sphere_from_rotation(d.code.rotation()), d.relabel)
    }

    /// Builds a sphere from the `n:lists` text form of [`SphereCode`] (canonical or
    /// not: any counterclockwise rotation system of a triangulated sphere, each list
    /// starting anywhere). Errors name what is wrong.
    pub fn from_code(text: &str) -> Result<Sphere> {
        let rot = parse_rotation(text)?;
        Sphere::from_rotation(&rot).map_err(|e| Error::Input(format!("sphere code {text:?}: {e}")))
    }

    /// Builds a sphere from counterclockwise neighbour lists, checking that they
    /// form the rotation system of a triangulated sphere.
    pub fn from_rotation(rot: &[Vec<u32>]) -> Result<Sphere> {
        let n = rot.len();
        let mut tris = Vec::new();
        for (v, r) in rot.iter().enumerate() {
            let v = v as u32;
            if r.len() < 3 {
                return Err(Error::Input(format!(
                    "vertex {v} has {} neighbours (need at least 3)",
                    r.len()
                )));
            }
            for k in 0..r.len() {
                let (w, x) = (r[k], r[(k + 1) % r.len()]);
                if w as usize >= n || x as usize >= n {
                    return Err(Error::Input(format!("vertex {v}: neighbour out of range 0..{n}")));
                }
                if v < w && v < x {
                    tris.push([v, w, x]);
                }
            }
        }
        // Sorted, so that equal rotation systems give equal (`==`) spheres.
        tris.sort_unstable();
        let s = Sphere::from_oriented_triangles(n, &tris)?;
        for (v, r) in rot.iter().enumerate() {
            let got = &s.rotation[v];
            let same =
                got.len() == r.len() && (0..r.len()).any(|sh| (0..r.len()).all(|k| r[(k + sh) % r.len()] == got[k]));
            if !same {
                return Err(Error::Input(format!(
                    "vertex {v}: neighbour list {r:?} disagrees with the faces it spans (counterclockwise {got:?})"
                )));
            }
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k4() -> Sphere {
        Sphere::from_triangles(4, &[[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]).unwrap()
    }

    #[test]
    fn tetrahedron_code() {
        let c = k4().canonical_code();
        assert_eq!(c.to_string(), "4:bcd,adc,abd,acb");
        assert_eq!(c.as_slice().len(), 7 * 4 - 12);
        let parsed: SphereCode = "4:bcd,adc,abd,acb".parse().unwrap();
        assert_eq!(parsed, c);
        assert!("4:bcd,acd,abd,acb".parse::<SphereCode>().is_err());
    }

    #[test]
    fn canonical_form_reproduces_code() {
        // Octahedron with vertices labelled arbitrarily.
        let s = Sphere::from_triangles(
            6,
            &[
                [0, 1, 2],
                [0, 2, 3],
                [0, 3, 4],
                [0, 4, 1],
                [5, 1, 2],
                [5, 2, 3],
                [5, 3, 4],
                [5, 4, 1],
            ],
        )
        .unwrap();
        let (c, perm) = s.canonical_form();
        assert_eq!(s.relabel(&perm).sorted_triangles(), c.sorted_triangles());
        assert_eq!(c.canonical_form().0, c);
        let mut sc = Scratch::default();
        let r = SphereRot::new(&c);
        assert_eq!(
            bfs_code(&r, Start { v: 0, i: 0, rev: false }, None, &mut sc),
            Ordering::Less
        );
        // Vertex 0's list starts at its smallest neighbour, which is 1 in a BFS labelling.
        assert_eq!(sc.code, s.canonical_code().as_slice());
        assert_eq!(
            Sphere::from_code(&s.canonical_code().to_string())
                .unwrap()
                .canonical_code(),
            s.canonical_code()
        );
    }

    #[test]
    fn bad_codes_are_errors() {
        assert!(Sphere::from_code("4:bcd,adc,abd").is_err());
        assert!(Sphere::from_code("x:bcd").is_err());
        assert!(Sphere::from_code("4:bcd,adc,abd,abc").is_err());
        assert!(Sphere::from_code("4:bcz,adc,abd,acb").is_err());
    }
}
