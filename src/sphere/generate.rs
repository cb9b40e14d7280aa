//! Every combinatorial type of triangulated 2-sphere on `n` vertices, exactly once
//! (THEORY §4.1; counts OEIS A000109), by McKay's canonical construction path. These
//! are the domain arrangements of vertex neighbourhoods (thesis §7.3.1, §8.2.4, which
//! defers their generation to Bowen & Fisk 1967).
//!
//! Triangulated spheres with `n >= 4` vertices are the 3-connected planar
//! triangulations. Every one but the tetrahedron has a *contractible* edge (one in
//! no separating triangle; its ends have exactly two common neighbours), and
//! contracting it gives a triangulation on `n - 1` vertices. Conversely a child is
//! made from a parent by *splitting* a vertex `v` along two of its neighbours
//! `a, b`: a new vertex `v'` takes over the neighbours from `a` to `b`
//! (counterclockwise), and `v v'` is the new, contractible edge.
//!
//! A child is accepted when its new edge lies in the orbit, under the child's
//! automorphism group, of its *canonical reduction*: among contractible edges with
//! an end `x` of minimum degree `δ`, the (dart `x -> y`, sense) pairs of largest
//! degree key (`deg y`, then the degrees round `x`, then the degrees round `y`),
//! ties broken by the smallest BFS code. Operations on a parent are taken once per orbit of its automorphism
//! group. `proofs/sphere-generation.md` proves that every type is output exactly
//! once; it also explains the two prunings: only splits giving `v'` degree
//! `<= 5` are tried (a reduction edge always has an end of degree `δ <= 5`), and
//! the three splits that insert a degree-3 vertex into one face are one operation.
//!
//! Work is split at level `L` (see [`split_level`]): the `k`-th node on `L`
//! vertices belongs to part `k mod N`, and parts are searched depth first, in
//! parallel with rayon, output collected in node order, so results are
//! deterministic.
//!
//! Complexity: `O(n)` amortised work per child tested, except children whose
//! reduction ties need BFS codes (`O(n)` each); about 30 children are tested per
//! parent.

use std::collections::VecDeque;
use std::fmt;
use std::str::FromStr;

use rayon::prelude::*;

use super::canonical::{
    bfs_code, canon_over, canonical_data, degree_class, sphere_from_rotation, Rotations, Scratch, Start,
};
use super::Sphere;
use crate::error::{Error, Result};

/// Largest vertex count the generator accepts (a limit of its fixed-size
/// adjacency; far beyond what can be enumerated: A000109 grows about 9.3-fold per
/// vertex).
pub const MAX_VERTICES: usize = 32;
const M: usize = MAX_VERTICES;

/// A triangulation in the generator's fixed-size form: counterclockwise rotations
/// as bytes and neighbour bitmasks for the contractibility test.
#[derive(Clone)]
pub(crate) struct Tri {
    n: usize,
    deg: [u8; M],
    adj: [[u8; M]; M],
    mask: [u32; M],
}

impl Rotations for Tri {
    fn n(&self) -> usize {
        self.n
    }
    #[inline]
    fn deg(&self, v: usize) -> usize {
        self.deg[v] as usize
    }
    #[inline]
    fn nb(&self, v: usize, i: usize) -> usize {
        self.adj[v][i] as usize
    }
    #[inline]
    fn rev(&self, v: usize, i: usize) -> usize {
        let w = self.adj[v][i] as usize;
        self.pos(w, v)
    }
}

impl Tri {
    fn from_rotation(rot: &[Vec<u32>]) -> Tri {
        let mut t = Tri {
            n: rot.len(),
            deg: [0; M],
            adj: [[0; M]; M],
            mask: [0; M],
        };
        for (v, r) in rot.iter().enumerate() {
            t.deg[v] = r.len() as u8;
            for (i, &w) in r.iter().enumerate() {
                t.adj[v][i] = w as u8;
                t.mask[v] |= 1 << w;
            }
        }
        t
    }

    fn tetrahedron() -> Tri {
        Tri::from_rotation(&[vec![1, 2, 3], vec![0, 3, 2], vec![0, 1, 3], vec![0, 2, 1]])
    }

    /// The rotation lists (tests compare them with other generators).
    #[cfg(test)]
    fn rotation(&self) -> Vec<Vec<u32>> {
        (0..self.n)
            .map(|v| self.adj[v][..self.deg[v] as usize].iter().map(|&w| w as u32).collect())
            .collect()
    }

    /// Position of `w` in the rotation of `v` (`w` must be a neighbour).
    #[inline]
    fn pos(&self, v: usize, w: usize) -> usize {
        let d = self.deg[v] as usize;
        self.adj[v][..d].iter().position(|&x| x as usize == w).unwrap_or(d)
    }

    /// Inserts `x` into the rotation of `v` at position `at`.
    #[inline]
    fn insert(&mut self, v: usize, at: usize, x: usize) {
        let d = self.deg[v] as usize;
        self.adj[v].copy_within(at..d, at + 1);
        self.adj[v][at] = x as u8;
        self.deg[v] += 1;
        self.mask[v] |= 1 << x;
    }

    /// Copies `self` into `dst`, touching only the rows in use (a full copy of the
    /// fixed-size arrays would dominate the generator's time).
    #[inline]
    fn copy_into(&self, dst: &mut Tri) {
        let n = self.n;
        dst.n = n;
        dst.deg[..n].copy_from_slice(&self.deg[..n]);
        dst.mask[..n].copy_from_slice(&self.mask[..n]);
        dst.adj[..n].copy_from_slice(&self.adj[..n]);
    }

    /// The child with a new vertex inside the face `p, adj[p][i], adj[p][i+1]`.
    #[cfg(test)]
    fn insert_in_face(&self, p: usize, i: usize) -> Tri {
        let mut c = self.clone();
        self.insert_in_face_into(p, i, &mut c);
        c
    }

    /// [`Tri::insert_in_face`] written into `c`.
    fn insert_in_face_into(&self, p: usize, i: usize, c: &mut Tri) {
        let dp = self.deg[p] as usize;
        let (q, r) = (self.adj[p][i] as usize, self.adj[p][(i + 1) % dp] as usize);
        self.copy_into(c);
        let x = c.n;
        c.n += 1;
        c.adj[x][..3].copy_from_slice(&[p as u8, q as u8, r as u8]);
        c.deg[x] = 3;
        c.mask[x] = (1 << p) | (1 << q) | (1 << r);
        // Around each corner the face's other two corners are consecutive; x goes between.
        c.insert(p, i + 1, x);
        let at = c.pos(q, r) + 1;
        c.insert(q, at, x);
        let at = c.pos(r, p) + 1;
        c.insert(r, at, x);
    }

    /// The child splitting `v`: the new vertex takes the neighbours at positions
    /// `i, i+1, …, j` (counterclockwise, mod deg), `v` keeps `j, …, i`.
    #[cfg(test)]
    fn split(&self, v: usize, i: usize, j: usize) -> Tri {
        let mut c = self.clone();
        self.split_into(v, i, j, &mut c);
        c
    }

    /// [`Tri::split`] written into `c`.
    fn split_into(&self, v: usize, i: usize, j: usize, c: &mut Tri) {
        let d = self.deg[v] as usize;
        let (a, b) = (self.adj[v][i] as usize, self.adj[v][j] as usize);
        self.copy_into(c);
        let x = c.n;
        c.n += 1;
        let k = (j + d - i) % d + 1;
        let mut mx = 1u32 << v;
        for t in 0..k {
            let w = self.adj[v][(i + t) % d];
            c.adj[x][t] = w;
            mx |= 1 << w;
        }
        c.adj[x][k] = v as u8;
        c.deg[x] = (k + 1) as u8;
        c.mask[x] = mx;
        let kv = d - k + 2;
        let mut mv = 1u32 << x;
        for t in 0..kv {
            let w = self.adj[v][(j + t) % d];
            c.adj[v][t] = w;
            mv |= 1 << w;
        }
        c.adj[v][kv] = x as u8;
        c.deg[v] = (kv + 1) as u8;
        c.mask[v] = mv;
        for t in 1..k - 1 {
            let w = self.adj[v][(i + t) % d] as usize;
            let p = c.pos(w, v);
            c.adj[w][p] = x as u8;
            c.mask[w] = (c.mask[w] & !(1 << v)) | (1 << x);
        }
        // Around a the new vertex comes just before v; around b just after.
        let pa = c.pos(a, v);
        c.insert(a, pa, x);
        let pb = c.pos(b, v) + 1;
        c.insert(b, pb, x);
    }

    /// The degree key of the pair (dart `x -> adj[x][i]`, sense): `deg y`, then the
    /// degrees of the other neighbours of `x` in that sense. Larger is preferred.
    #[inline]
    fn key(&self, x: usize, i: usize, rev: bool) -> u32 {
        let d = self.deg[x] as usize;
        let row = &self.adj[x];
        let mut k = self.deg[row[i] as usize] as u32;
        let mut idx = i;
        for _ in 1..d {
            idx = if rev {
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
            k = (k << 5) | self.deg[row[idx] as usize] as u32;
        }
        k
    }

    /// The second key of a pair (dart `x -> y`, sense), used to break ties of
    /// [`Tri::key`]: the degrees of the neighbours of `y` in that sense, starting
    /// after `x` (the first 12). Larger is preferred.
    fn key2(&self, x: usize, i: usize, rev: bool) -> u64 {
        let y = self.adj[x][i] as usize;
        let d = self.deg[y] as usize;
        let mut idx = self.pos(y, x);
        let mut k = 0u64;
        for _ in 1..d.min(13) {
            idx = if rev {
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
            k = (k << 5) | self.deg[self.adj[y][idx] as usize] as u64;
        }
        k
    }

    #[inline]
    fn contractible(&self, x: usize, y: usize) -> bool {
        (self.mask[x] & self.mask[y]).count_ones() == 2
    }

    fn degree_counts(&self) -> [u32; 6] {
        let mut c = [0u32; 6];
        for v in 0..self.n {
            if (self.deg[v] as usize) < 6 {
                c[self.deg[v] as usize] += 1;
            }
        }
        c
    }

    fn to_canonical_sphere(&self) -> Sphere {
        sphere_from_rotation(canonical_data(self).code.rotation())
    }
}

/// A non-identity automorphism in the generator's form.
#[derive(Clone)]
struct GenAut {
    perm: [u8; M],
    rev: bool,
}

/// A generated triangulation with its non-identity automorphisms.
#[derive(Clone)]
pub(crate) struct Node {
    tri: Tri,
    auts: Vec<GenAut>,
}

fn auts_from_hits(n: usize, hits: &[(Start, Vec<u32>)]) -> Vec<GenAut> {
    let (s0, o0) = &hits[0];
    hits[1..]
        .iter()
        .map(|(s, o)| {
            let mut perm = [0u8; M];
            for k in 0..n {
                perm[o0[k] as usize] = o[k] as u8;
            }
            GenAut {
                perm,
                rev: s.rev != s0.rev,
            }
        })
        .collect()
}

impl Node {
    fn new(tri: Tri) -> Node {
        let mut s = Scratch::default();
        let class = degree_class(&tri);
        let c = canon_over(&tri, &class, &mut s);
        let auts = auts_from_hits(tri.n, &c.hits);
        Node { tri, auts }
    }
}

/// Per-thread buffers of the generator.
#[derive(Default)]
struct Work {
    s: Scratch,
    child: Option<Box<Tri>>,
    low: Vec<(usize, [usize; 3])>,
    new_top: Vec<Start>,
    ties: Vec<Start>,
}

/// The acceptance test: is one of `new_darts` (darts from a degree-`delta` end of
/// the new edge(s)) in the canonical reduction orbit of `c`? Returns the child's
/// non-identity automorphisms when accepted (only computed if `need_aut`).
fn accept(c: &Tri, delta: usize, new_darts: &[(usize, usize)], need_aut: bool, w: &mut Work) -> Option<Vec<GenAut>> {
    let mut knew = 0;
    for &(x, i) in new_darts {
        knew = knew.max(c.key(x, i, false)).max(c.key(x, i, true));
    }
    w.new_top.clear();
    for &(x, i) in new_darts {
        for rev in [false, true] {
            if c.key(x, i, rev) == knew {
                w.new_top.push(Start {
                    v: x as u32,
                    i: i as u32,
                    rev,
                });
            }
        }
    }
    w.ties.clear();
    for x in 0..c.n {
        if c.deg[x] as usize != delta {
            continue;
        }
        for i in 0..delta {
            if new_darts.contains(&(x, i)) {
                continue;
            }
            let (k0, k1) = (c.key(x, i, false), c.key(x, i, true));
            if k0.max(k1) < knew {
                continue;
            }
            // Edges at a degree-3 vertex are always contractible (n >= 5).
            if delta > 3 && !c.contractible(x, c.adj[x][i] as usize) {
                continue;
            }
            if k0.max(k1) > knew {
                return None;
            }
            for (rev, k) in [(false, k0), (true, k1)] {
                if k == knew {
                    w.ties.push(Start {
                        v: x as u32,
                        i: i as u32,
                        rev,
                    });
                }
            }
        }
    }
    if !w.ties.is_empty() {
        // Second key, only on ties: the degrees round y, seen from x.
        let k2 = |st: &Start| c.key2(st.v as usize, st.i as usize, st.rev);
        let best = w.new_top.iter().chain(w.ties.iter()).map(k2).max().unwrap_or(0);
        w.new_top.retain(|st| k2(st) == best);
        if w.new_top.is_empty() {
            return None;
        }
        w.ties.retain(|st| k2(st) == best);
    }
    if w.ties.is_empty() && (!need_aut || w.new_top.len() == 1) {
        return Some(Vec::new());
    }
    let top = canon_over(c, &w.new_top, &mut w.s);
    let mut hits = top.hits;
    for &t in &w.ties {
        match bfs_code(c, t, Some(&top.code), &mut w.s) {
            std::cmp::Ordering::Less => return None,
            std::cmp::Ordering::Equal => hits.push((t, w.s.order.clone())),
            std::cmp::Ordering::Greater => {}
        }
    }
    Some(if need_aut {
        auts_from_hits(c.n, &hits)
    } else {
        Vec::new()
    })
}

/// Whether the face (sorted triple) is the smallest of its orbit.
fn face_is_orbit_min(node: &Node, f: [u8; 3]) -> bool {
    node.auts.iter().all(|g| {
        let mut img = f.map(|v| g.perm[v as usize]);
        img.sort_unstable();
        img >= f
    })
}

/// Whether the split `(v, i, j)` (`i < j` when both sides are equal) is the
/// smallest of its orbit, comparing `(v, min, max)` of the position pairs.
fn split_is_orbit_min(node: &Node, v: usize, i: usize, j: usize) -> bool {
    let t = &node.tri;
    let (a, b) = (t.adj[v][i] as usize, t.adj[v][j] as usize);
    let key = (v, i.min(j), i.max(j));
    node.auts.iter().all(|g| {
        let gv = g.perm[v] as usize;
        let (ga, gb) = (g.perm[a] as usize, g.perm[b] as usize);
        // A reflection turns the counterclockwise arc a..b into b..a.
        let (i2, j2) = if g.rev {
            (t.pos(gv, gb), t.pos(gv, ga))
        } else {
            (t.pos(gv, ga), t.pos(gv, gb))
        };
        (gv, i2.min(j2), i2.max(j2)) >= key
    })
}

#[inline]
fn key3(a: u32, b: u32, c: u32) -> u32 {
    (a << 10) | (b << 5) | c
}

/// The six degree keys of a degree-3 vertex whose neighbours, counterclockwise,
/// have degrees `e`: the largest.
#[inline]
fn max_key3(e: [u32; 3]) -> u32 {
    let [a, b, c] = e;
    key3(a, b, c)
        .max(key3(b, c, a))
        .max(key3(c, a, b))
        .max(key3(a, c, b))
        .max(key3(b, a, c))
        .max(key3(c, b, a))
}

/// What [`children`] reports for each accepted child.
enum Kid<'a> {
    /// The child, with its non-identity automorphisms when they were asked for.
    Built(&'a Tri, Vec<GenAut>),
    /// Accepted but not built (allowed only when `need_tri` is false).
    Counted,
}

/// Reports the accepted children of `node` to `out`. `need_aut`: compute their
/// automorphisms (they will be parents); `need_tri`: build every accepted child.
fn children(node: &Node, need_aut: bool, need_tri: bool, w: &mut Work, out: &mut dyn FnMut(Kid)) {
    let t = &node.tri;
    let n = t.n;
    let need_tri = need_tri || need_aut;
    let mut c = w.child.take().unwrap_or_else(|| Box::new(t.clone()));
    // Degree-3 vertices of the parent with their neighbours (counterclockwise). A
    // degree-3 vertex outside the face stays of degree 3 in the child, with known
    // neighbour degrees, so the degree keys of the child's degree-3 darts are known
    // before the child is built: most children are decided without building.
    let mut low: Vec<(usize, [usize; 3])> = std::mem::take(&mut w.low);
    low.clear();
    for u in 0..n {
        if t.deg[u] == 3 {
            low.push((u, [t.adj[u][0] as usize, t.adj[u][1] as usize, t.adj[u][2] as usize]));
        }
    }
    // Degree-3 insertions, one per face (the smallest corner enumerates it).
    for p in 0..n {
        let dp = t.deg[p] as usize;
        for i in 0..dp {
            let (q, r) = (
                t.adj[p][i] as usize,
                t.adj[p][if i + 1 == dp { 0 } else { i + 1 }] as usize,
            );
            if p > q || p > r {
                continue;
            }
            let cdeg = |v: usize| t.deg[v] as u32 + (v == p || v == q || v == r) as u32;
            // The new vertex's neighbours p, q, r are counterclockwise.
            let knew = max_key3([cdeg(p), cdeg(q), cdeg(r)]);
            let mut tie = false;
            let mut beaten = false;
            for &(u, nb) in &low {
                if u == p || u == q || u == r {
                    continue;
                }
                let ku = max_key3(nb.map(cdeg));
                if ku > knew {
                    beaten = true;
                    break;
                }
                tie |= ku == knew;
            }
            if beaten {
                continue;
            }
            let mut f = [p as u8, q as u8, r as u8];
            f.sort_unstable();
            if !node.auts.is_empty() && !face_is_orbit_min(node, f) {
                continue;
            }
            if !tie && !need_tri {
                out(Kid::Counted);
                continue;
            }
            t.insert_in_face_into(p, i, &mut c);
            if let Some(auts) = accept(&c, 3, &[(n, 0), (n, 1), (n, 2)], need_aut, w) {
                out(Kid::Built(&c, auts));
            }
        }
    }
    w.low = low;
    // Splits giving the new vertex degree 4 or 5 (k = 3 or 4 neighbours taken).
    let cnt = t.degree_counts();
    for v in 0..n {
        let d = t.deg[v] as usize;
        for k in 3..=4usize {
            let k2 = d + 2 - k; // neighbours v keeps
            if k2 < k {
                continue;
            }
            for i in 0..d {
                let j = (i + k - 1) % d;
                if k2 == k && i > j {
                    continue;
                }
                let (a, b) = (t.adj[v][i] as usize, t.adj[v][j] as usize);
                let (da, db) = (t.deg[a] as usize, t.deg[b] as usize);
                // The child's minimum degree must be k + 1 (= deg v'): no vertex of
                // smaller degree may survive. Only a and b change among the others.
                let c3 = cnt[3] - (da == 3) as u32 - (db == 3) as u32;
                if c3 > 0 {
                    continue;
                }
                if k == 4 {
                    let c4 = cnt[4] + (da == 3) as u32 + (db == 3) as u32
                        - (d == 4) as u32
                        - (da == 4) as u32
                        - (db == 4) as u32;
                    if c4 > 0 {
                        continue;
                    }
                }
                if !node.auts.is_empty() && !split_is_orbit_min(node, v, i, j) {
                    continue;
                }
                t.split_into(v, i, j, &mut c);
                let delta = k + 1;
                let mut nd = [(n, k), (0, 0)];
                let mut len = 1;
                if k2 == k {
                    nd[1] = (v, k2);
                    len = 2;
                }
                if let Some(auts) = accept(&c, delta, &nd[..len], need_aut, w) {
                    out(Kid::Built(&c, auts));
                }
            }
        }
    }
    w.child = Some(c);
}

/// Depth-first search below `node` down to `target` vertices; `visit` gets each
/// output, built only if `need_tri`.
fn expand(node: &Node, target: usize, need_tri: bool, w: &mut Work, visit: &mut dyn FnMut(Option<&Tri>)) {
    if node.tri.n + 1 == target {
        children(node, false, need_tri, w, &mut |k| match k {
            Kid::Built(t, _) => visit(Some(t)),
            Kid::Counted => visit(None),
        });
        return;
    }
    let mut kids = Vec::new();
    children(node, true, true, w, &mut |k| {
        if let Kid::Built(t, auts) = k {
            kids.push(Node { tri: t.clone(), auts });
        }
    });
    for c in &kids {
        expand(c, target, need_tri, w, visit);
    }
}

/// The level at which work is divided: `n` itself for `n <= 9`, else
/// `min(n - 3, 12)` (1249 nodes at 11, 7595 at 12).
pub fn split_level(n: usize) -> usize {
    if n <= 9 {
        n
    } else {
        (n - 3).min(12)
    }
}

/// A part `index` of `count` (written `I/N` with `0 <= I < N`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Part {
    pub index: usize,
    pub count: usize,
}

impl Part {
    /// The whole search.
    pub const WHOLE: Part = Part { index: 0, count: 1 };
    fn contains(&self, k: usize) -> bool {
        k % self.count == self.index
    }
}

impl fmt::Display for Part {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Part {
    type Err = Error;
    fn from_str(s: &str) -> Result<Part> {
        let bad = || Error::Input(format!("part {s:?}: expected I/N with 0 <= I < N"));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Part { index, count })
    }
}

fn check_n(n: usize) -> Result<()> {
    if !(4..=MAX_VERTICES).contains(&n) {
        return Err(Error::Input(format!(
            "sphere generation needs 4 <= vertices <= {MAX_VERTICES}, got {n}"
        )));
    }
    Ok(())
}

/// The nodes on `split_level(n)` vertices that belong to `part`, in generation order.
fn part_roots(n: usize, part: Part) -> Vec<Node> {
    let l = split_level(n);
    let mut level = vec![Node::new(Tri::tetrahedron())];
    let mut w = Work::default();
    for _ in 4..l {
        let mut next = Vec::new();
        for node in &level {
            children(node, true, true, &mut w, &mut |k| {
                if let Kid::Built(t, auts) = k {
                    next.push(Node { tri: t.clone(), auts });
                }
            });
        }
        level = next;
    }
    level
        .into_iter()
        .enumerate()
        .filter(|(k, _)| part.contains(*k))
        .map(|(_, x)| x)
        .collect()
}

/// Runs `f` on every output triangulation of the subtree of each root, in
/// parallel; returns the per-root results in root order.
fn par_roots<T: Send>(n: usize, part: Part, f: impl Fn(&Tri) -> T + Sync) -> Vec<Vec<T>> {
    let roots = part_roots(n, part);
    roots
        .par_iter()
        .map_init(Work::default, |w, root| {
            if root.tri.n == n {
                return vec![f(&root.tri)];
            }
            let mut out = Vec::new();
            expand(root, n, true, w, &mut |t| out.extend(t.map(&f)));
            out
        })
        .collect()
}

/// All triangulated spheres on `n` vertices, one per combinatorial type, each in
/// canonical labelling ([`Sphere::canonical_form`]), in deterministic order.
///
/// Panics if `n` is outside `4..=MAX_VERTICES`; use [`spheres_in_part`] for a
/// checked call.
pub fn all_spheres(n: usize) -> Vec<Sphere> {
    match spheres_in_part(n, Part::WHOLE) {
        Ok(v) => v,
        Err(e) => panic!("{e}"),
    }
}

/// The spheres of one part of the search (see [`Part`]); the parts `0/N … N-1/N`
/// are disjoint and their union is [`all_spheres`]`(n)`, in the same order when
/// parts are interleaved by root.
pub fn spheres_in_part(n: usize, part: Part) -> Result<Vec<Sphere>> {
    check_n(n)?;
    Ok(par_roots(n, part, Tri::to_canonical_sphere)
        .into_iter()
        .flatten()
        .collect())
}

/// The number of types in one part (the whole count with [`Part::WHOLE`]); skips
/// canonical labelling of the outputs, so it is the fast path.
pub fn count_spheres(n: usize, part: Part) -> Result<u64> {
    check_n(n)?;
    if n == 4 {
        return Ok(part.contains(0) as u64);
    }
    let roots = part_roots(n, part);
    Ok(roots
        .par_iter()
        .map_init(Work::default, |w, root| {
            if root.tri.n == n {
                return 1u64;
            }
            let mut c = 0u64;
            expand(root, n, false, w, &mut |_| c += 1);
            c
        })
        .sum())
}


/// A lazy iterator over the spheres of one part, canonical labelling, in the same
/// order as [`spheres_in_part`]; holds one subtree's output at a time.
pub struct SphereIter {
    n: usize,
    roots: std::vec::IntoIter<Node>,
    buffer: VecDeque<Sphere>,
    work: Work,
}

/// Iterates over the spheres of `part` (see [`SphereIter`]).
pub fn iter_spheres(n: usize, part: Part) -> Result<SphereIter> {
    check_n(n)?;
    Ok(SphereIter {
        n,
        roots: part_roots(n, part).into_iter(),
        buffer: VecDeque::new(),
        work: Work::default(),
    })
}

impl Iterator for SphereIter {
    type Item = Sphere;
    fn next(&mut self) -> Option<Sphere> {
        while self.buffer.is_empty() {
            let root = self.roots.next()?;
            if root.tri.n == self.n {
                self.buffer.push_back(root.tri.to_canonical_sphere());
            } else {
                let buf = &mut self.buffer;
                expand(&root, self.n, true, &mut self.work, &mut |t| {
                    buf.extend(t.map(Tri::to_canonical_sphere))
                });
            }
        }
        self.buffer.pop_front()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_counts() {
        let want = [1u64, 1, 2, 5, 14, 50, 233];
        for (k, &c) in want.iter().enumerate() {
            assert_eq!(count_spheres(k + 4, Part::WHOLE).unwrap(), c, "n = {}", k + 4);
        }
    }

    #[test]
    fn split_and_face_insertion_are_spheres() {
        let t = Tri::tetrahedron();
        let c = t.insert_in_face(0, 0);
        let s = Sphere::from_rotation(&c.rotation()).unwrap();
        assert_eq!(s.n(), 5);
        let c2 = c.split(0, 0, 2);
        assert!(Sphere::from_rotation(&c2.rotation()).is_ok());
        for v in 0..c2.n {
            assert_eq!(c2.mask[v].count_ones() as usize, c2.deg[v] as usize);
        }
    }

    #[test]
    fn parts_and_iterator_agree() {
        let whole = all_spheres(9);
        let it: Vec<Sphere> = iter_spheres(9, Part::WHOLE).unwrap().collect();
        assert_eq!(whole, it);
        let mut union = Vec::new();
        for i in 0..3 {
            union.extend(spheres_in_part(9, Part { index: i, count: 3 }).unwrap());
        }
        let mut a: Vec<_> = whole.iter().map(|s| s.canonical_code()).collect();
        let mut b: Vec<_> = union.iter().map(|s| s.canonical_code()).collect();
        a.sort();
        b.sort();
        assert_eq!(a, b);
        assert!("3/3".parse::<Part>().is_err());
        assert!(count_spheres(3, Part::WHOLE).is_err());
    }
}
