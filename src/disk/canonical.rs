//! Canonical codes of triangulated disks (THEORY §9.1): a complete invariant of
//! the combinatorial type, orientation-reversing isomorphisms allowed (as for
//! spheres, THEORY §4.1).
//!
//! The code of a disk `D` is the sphere module's BFS code of its cone `S(D)`
//! ([`super::cone`]) minimised over the darts leaving the apex, both senses: the
//! canonical code of the *rooted* sphere `(S(D), apex)`. A BFS code determines
//! the labelled rotation system, so two (apex dart, sense) pairs give equal codes
//! exactly when an isomorphism of cones fixing the apexes maps one to the other,
//! i.e. when the disks are isomorphic. The minimising pairs form one orbit of the
//! apex's stabiliser, which acts freely on them, so they list the disk's
//! automorphisms ([`super::automorphism`]).
//!
//! Complexity: `O(b · (n + E))` for `b` boundary vertices (two senses per apex dart).

use std::fmt;
use std::str::FromStr;

use super::Disk;
use crate::error::{Error, Result};
use crate::sphere::canonical::{canon_over, Canon, Scratch, SphereRot, Start, LETTERS};

/// A canonical code: equal for two disks exactly when they are isomorphic
/// (orientation-reversing maps allowed).
///
/// Printed form (`Display`, parsed by `FromStr`): `n:` followed by one
/// comma-separated list per vertex of the canonical form, in vertex order: its
/// neighbours counterclockwise in the cone, the apex written `_`, starting at the
/// vertex's BFS parent (so a boundary vertex's list is `_` and then its path).
/// Vertices are letters `a..z A..Z` when `n <= 52` (one triangle is
/// `3:_cb,_ac,_ba`), otherwise 0-based decimal numbers, tokens joined by `.`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct DiskCode {
    /// Vertices of the disk (the cone has one more).
    n: u32,
    /// The cone's BFS code from the apex (label 1): 1-based labels, lists ended by 0.
    code: Vec<u32>,
}

impl DiskCode {
    /// Number of vertices of the disk.
    pub fn n(&self) -> usize {
        self.n as usize
    }
    /// The cone's BFS code from the apex: 1-based labels (the apex is 1, disk
    /// vertex `k` of the canonical form is `k + 2`), each vertex's list ended by 0.
    pub fn as_slice(&self) -> &[u32] {
        &self.code
    }
    /// The canonical cone's rotation system: `lists[u]` = neighbours of cone vertex
    /// `u` (0-based, the apex is 0, disk vertex `k` is `k + 1`), counterclockwise.
    pub fn cone_rotation(&self) -> Vec<Vec<u32>> {
        self.code
            .split(|&c| c == 0)
            .take(self.n as usize + 1)
            .map(|l| l.iter().map(|&c| c - 1).collect())
            .collect()
    }
}

/// The canonical labelling data of a disk.
pub(crate) struct RootedCanon {
    pub code: DiskCode,
    /// `relabel[v]` = canonical label of disk vertex `v`.
    pub relabel: Vec<u32>,
    /// Every minimising (apex dart, sense) with its BFS order of the cone's vertices.
    pub canon: Canon,
}

/// Minimises the cone's BFS code over the darts leaving the apex.
pub(crate) fn rooted_canon(d: &Disk) -> RootedCanon {
    let cone = d.cone();
    let apex = d.n() as u32;
    let class: Vec<Start> = (0..cone.degree(apex) as u32)
        .flat_map(|i| [false, true].map(|rev| Start { v: apex, i, rev }))
        .collect();
    let canon = canon_over(&SphereRot::new(&cone), &class, &mut Scratch::default());
    let mut relabel = vec![0u32; d.n()];
    // order[0] is the apex; order[k] gets disk label k - 1.
    for (k, &v) in canon.hits[0].1.iter().enumerate().skip(1) {
        relabel[v as usize] = k as u32 - 1;
    }
    RootedCanon {
        code: DiskCode {
            n: d.n() as u32,
            code: canon.code.clone(),
        },
        relabel,
        canon,
    }
}

/// The disk of a cone rotation system with apex 0 (disk vertex `k` = cone vertex
/// `k + 1`), triangles from their smallest vertex, sorted, so equal rotation
/// systems give equal (`==`) disks.
fn disk_from_cone_rotation(rot: &[Vec<u32>]) -> Result<Disk> {
    let mut tris = Vec::new();
    for (u, r) in rot.iter().enumerate().skip(1) {
        let u = u as u32;
        for k in 0..r.len() {
            let (w, x) = (r[k], r[(k + 1) % r.len()]);
            if w != 0 && x != 0 && u < w && u < x {
                tris.push([u - 1, w - 1, x - 1]);
            }
        }
    }
    tris.sort_unstable();
    Disk::from_oriented_triangles(rot.len().saturating_sub(1), &tris)
}

impl Disk {
    /// The canonical code (see the module doc).
    pub fn canonical_code(&self) -> DiskCode {
        rooted_canon(self).code
    }

    /// The canonical form and the relabelling `perm` (`perm[v]` = new label of `v`)
    /// that maps `self` onto it, possibly reversing orientation. Isomorphic disks
    /// have equal (`==`) canonical forms.
    pub fn canonical_form(&self) -> (Disk, Vec<u32>) {
        let c = rooted_canon(self);
        let form = disk_from_cone_rotation(&c.code.cone_rotation()).expect("a canonical cone gives a disk");
        (form, c.relabel)
    }

    /// The cone rotation lists of the disk (`None` = the apex): for a boundary
    /// vertex its path then the apex, for an interior vertex its cycle.
    fn cone_lists(&self) -> Vec<Vec<Option<u32>>> {
        (0..self.n() as u32)
            .map(|v| {
                let mut l: Vec<Option<u32>> = self.neighbours(v).iter().map(|&w| Some(w)).collect();
                if self.is_boundary(v) {
                    l.push(None);
                }
                l
            })
            .collect()
    }

    /// Builds a disk from the `n:lists` text form of [`DiskCode`] (canonical or
    /// not: any counterclockwise cone rotation system of a disk, each list starting
    /// anywhere). Errors name what is wrong.
    pub fn from_code(text: &str) -> Result<Disk> {
        let lists = parse_lists(text)?;
        let bad = |m: String| Error::Input(format!("disk code {text:?}: {m}"));
        // Cone labels: apex 0, disk vertex k is k + 1.
        let rot: Vec<Vec<u32>> =
            std::iter::once(Vec::new()).chain(lists.iter().map(|l| l.iter().map(|w| w.map_or(0, |w| w + 1)).collect())).collect();
        let d = disk_from_cone_rotation(&rot).map_err(|e| bad(e.to_string()))?;
        for (v, (want, got)) in lists.iter().zip(d.cone_lists()).enumerate() {
            let m = want.len();
            let same = m == got.len() && (0..m).any(|sh| (0..m).all(|k| want[(k + sh) % m] == got[k]));
            if !same {
                return Err(bad(format!("vertex {v}: its list disagrees with the triangles it spans")));
            }
        }
        Ok(d)
    }
}

/// Parses `n:lists` into one list per vertex, `None` for the apex `_`.
fn parse_lists(text: &str) -> Result<Vec<Vec<Option<u32>>>> {
    let bad = |m: String| Error::Input(format!("disk code {text:?}: {m}"));
    let (head, body) = text.trim().split_once(':').ok_or_else(|| bad("expected `n:lists`".into()))?;
    let n: usize = head.trim().parse().map_err(|_| bad(format!("vertex count {head:?} is not a number")))?;
    let lists: Vec<&str> = body.split(',').collect();
    if lists.len() != n {
        return Err(bad(format!("{} neighbour lists for {n} vertices", lists.len())));
    }
    let numeric = n > LETTERS.len();
    let token = |v: usize, t: &str| -> Result<Option<u32>> {
        let w = if t == "_" {
            return Ok(None);
        } else if numeric {
            t.parse::<u32>().map_err(|_| bad(format!("vertex {v}: {t:?} is not a number or `_`")))?
        } else {
            let [c] = t.as_bytes() else {
                return Err(bad(format!("vertex {v}: {t:?} is not a vertex letter or `_`")));
            };
            LETTERS
                .iter()
                .position(|x| x == c)
                .ok_or_else(|| bad(format!("vertex {v}: {t:?} is not a vertex letter or `_`")))? as u32
        };
        if w as usize >= n {
            return Err(bad(format!("vertex {v}: neighbour {w} out of range 0..{n}")));
        }
        Ok(Some(w))
    };
    lists
        .iter()
        .enumerate()
        .map(|(v, l)| {
            let toks: Vec<&str> = if numeric { l.split('.').collect() } else { l.trim().split("").filter(|t| !t.is_empty()).collect() };
            toks.iter().map(|t| token(v, t.trim())).collect()
        })
        .collect()
}

/// One vertex of a cone list (`0` is the apex `_`, `k + 1` is disk vertex `k`).
fn format_token(n: usize, c: u32) -> String {
    match c {
        0 => "_".into(),
        _ if n <= LETTERS.len() => (LETTERS[c as usize - 1] as char).to_string(),
        _ => (c - 1).to_string(),
    }
}

impl fmt::Display for DiskCode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.n();
        let sep = if n <= LETTERS.len() { "" } else { "." };
        let lists: Vec<String> = self.cone_rotation()[1..]
            .iter()
            .map(|l| l.iter().map(|&c| format_token(n, c)).collect::<Vec<_>>().join(sep))
            .collect();
        write!(f, "{n}:{}", lists.join(","))
    }
}

impl FromStr for DiskCode {
    type Err = Error;
    /// Parses a code and checks that it is canonical, so every `DiskCode` value is.
    fn from_str(s: &str) -> Result<DiskCode> {
        let code = Disk::from_code(s)?.canonical_code();
        if code.to_string() != s.trim() {
            return Err(Error::Input(format!(
                "disk code {s:?} describes a disk but is not canonical; its canonical code is {code}"
            )));
        }
        Ok(code)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_triangle_and_round_trips() {
        let t = Disk::from_triangles(3, &[[0, 1, 2]]).unwrap();
        assert_eq!(t.canonical_code().to_string(), "3:_cb,_ac,_ba");
        let fan = Disk::from_triangles(5, &[[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]).unwrap();
        let strip = Disk::from_triangles(5, &[[0, 1, 2], [1, 2, 3], [2, 3, 4]]).unwrap();
        for d in [t, fan.clone(), strip.clone()] {
            let c = d.canonical_code();
            let (form, perm) = d.canonical_form();
            assert_eq!(d.relabel(&perm).unwrap().sorted_triangles(), form.sorted_triangles());
            assert_eq!(form.canonical_code(), c);
            assert_eq!(form.canonical_form().0, form);
            let text = c.to_string();
            assert_eq!(text.parse::<DiskCode>().unwrap(), c);
            assert_eq!(Disk::from_code(&text).unwrap().canonical_code(), c);
            // Mirrored and renamed: the same type.
            let rev: Vec<u32> = (0..d.n() as u32).rev().collect();
            assert_eq!(d.reversed().relabel(&rev).unwrap().canonical_code(), c);
        }
        assert_ne!(fan.canonical_code(), strip.canonical_code());
    }

    #[test]
    fn bad_codes_are_errors() {
        // Too few lists, a bad letter, a bad count, and lists that span the
        // triangle but put the apex in the wrong place.
        for bad in ["3:_cb,_ac", "3:_cb,_ac,_bz", "x:_cb", "3:_cb,_ac,b_a"] {
            assert!(Disk::from_code(bad).is_err(), "{bad}");
        }
        // The mirror image of the canonical lists: a disk, but not the canonical code.
        assert!(Disk::from_code("3:_bc,_ca,_ab").is_ok());
        assert!("3:_bc,_ca,_ab".parse::<DiskCode>().is_err());
    }
}
