//! Building a [`Disk`] from triangles, with every check that makes it a simplicial
//! triangulated disk (THEORY §9.1: the link of a boundary vertex).
//!
//! Bad input is an [`Error::Input`] naming what is wrong, never a panic. The
//! checks, in order: vertex ids in range, no degenerate or repeated triangle,
//! every edge in one or two triangles with coherent orientations (each directed
//! edge used once), every vertex in a triangle, the link of each vertex a single
//! path (boundary) or cycle (interior), connected, the boundary edges one simple
//! cycle, Euler characteristic 1. A connected orientable surface with `χ = 1` and
//! non-empty boundary is a disk, so these suffice; the boundary check is kept for
//! its clearer message.

use std::collections::{HashMap, HashSet};

use super::Disk;
use crate::error::{Error, Result};
use crate::sphere::orient_surface;

fn bad(m: String) -> Error {
    Error::Input(format!("not a triangulated disk: {m}"))
}

/// Checks that `perm` is a permutation of `0..n`.
pub(crate) fn check_permutation(n: usize, perm: &[u32]) -> Result<()> {
    let mut seen = vec![false; n];
    if perm.len() != n || perm.iter().any(|&x| x as usize >= n || std::mem::replace(&mut seen[x as usize], true)) {
        return Err(Error::Input(format!("{perm:?} is not a permutation of 0..{n}")));
    }
    Ok(())
}

/// Vertex ids in range, no degenerate or repeated triangle (as vertex sets).
fn check_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<()> {
    if n < 3 {
        return Err(bad(format!("{n} vertices (a disk needs at least 3)")));
    }
    if triangles.is_empty() {
        return Err(bad("no triangles".into()));
    }
    let mut seen = HashSet::with_capacity(triangles.len());
    for t in triangles {
        if let Some(&v) = t.iter().find(|&&v| v as usize >= n) {
            return Err(bad(format!("vertex {v} out of range 0..{n}")));
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(bad(format!("degenerate triangle {t:?}")));
        }
        let mut s = *t;
        s.sort_unstable();
        if !seen.insert(s) {
            return Err(bad(format!("triangle {s:?} appears twice")));
        }
    }
    Ok(())
}

impl Disk {
    /// Builds a disk from unoriented triangles on `0..n`, orienting them coherently
    /// (keeping the orientation of the first triangle).
    pub fn from_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<Disk> {
        check_triangles(n, triangles)?;
        // An edge in three triangles would read as "not orientable" below; say so first.
        let mut count: HashMap<[u32; 2], usize> = HashMap::with_capacity(3 * triangles.len());
        for t in triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let c = count.entry([a.min(b), a.max(b)]).or_default();
                *c += 1;
                if *c > 2 {
                    return Err(bad(format!("edge {}-{} is in more than two triangles", a.min(b), a.max(b))));
                }
            }
        }
        let mut t = triangles.to_vec();
        if !orient_surface(&mut t) {
            return Err(bad("the triangles are not orientable".into()));
        }
        Disk::from_oriented_triangles(n, &t)
    }

    /// Builds a disk from coherently oriented triangles on `0..n` (see the module
    /// doc for the checks). `O(T log T)` for `T` triangles.
    pub fn from_oriented_triangles(n: usize, triangles: &[[u32; 3]]) -> Result<Disk> {
        check_triangles(n, triangles)?;
        // next[v][x] = y for each triangle (v, x, y), read from each corner.
        let mut next: Vec<HashMap<u32, u32>> = vec![HashMap::new(); n];
        for t in triangles {
            for k in 0..3 {
                let (v, x, y) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
                if next[v as usize].insert(x, y).is_some() {
                    return Err(bad(format!(
                        "directed edge {v}->{x} used twice (an edge in more than two triangles, or orientations disagree)"
                    )));
                }
            }
        }
        let mut nbrs = Vec::with_capacity(n);
        for (v, nx) in next.iter().enumerate() {
            nbrs.push(link_of(v, nx)?);
        }
        // A directed edge x -> y is on the boundary when y -> x is in no triangle.
        let mut succ: Vec<Option<u32>> = vec![None; n];
        for (x, nx) in next.iter().enumerate() {
            for &y in nx.keys() {
                if !next[y as usize].contains_key(&(x as u32)) {
                    // Then y has no predecessor round x: x's link is a path from y, so
                    // x has this one boundary edge out, and its link is a path iff it has one.
                    succ[x] = Some(y);
                }
            }
        }
        let on_boundary: Vec<bool> = succ.iter().map(Option::is_some).collect();
        check_connected(n, &nbrs)?;
        let boundary = boundary_cycle(&succ, &on_boundary)?;
        let edges: usize = nbrs.iter().map(Vec::len).sum::<usize>() / 2;
        let chi = n as i64 - edges as i64 + triangles.len() as i64;
        if chi != 1 {
            return Err(bad(format!("Euler characteristic {chi}, not 1")));
        }
        Ok(Disk {
            n,
            triangles: triangles.to_vec(),
            nbrs,
            boundary,
            on_boundary,
        })
    }
}

/// The counterclockwise neighbours of `v` from `nx` (`x -> y` when `(v, x, y)` is
/// a triangle): the path from the one neighbour without a predecessor, or the
/// cycle from the smallest neighbour. Errors when the link is empty or not a
/// single path or cycle (`nx` is injective: each directed edge is used once).
fn link_of(v: usize, nx: &HashMap<u32, u32>) -> Result<Vec<u32>> {
    if nx.is_empty() {
        return Err(bad(format!("vertex {v} is in no triangle")));
    }
    let targets: HashSet<u32> = nx.values().copied().collect();
    let mut starts: Vec<u32> = nx.keys().copied().filter(|x| !targets.contains(x)).collect();
    starts.sort_unstable();
    let first = match starts[..] {
        [] => nx.keys().copied().min().unwrap_or(0),
        [s] => s,
        _ => {
            return Err(bad(format!(
                "the link of vertex {v} falls into {} pieces (the triangles at {v} meet only at {v})",
                starts.len()
            )))
        }
    };
    let mut link = vec![first];
    let mut cur = first;
    while let Some(&w) = nx.get(&cur) {
        if w == first {
            break;
        }
        link.push(w);
        cur = w;
    }
    // A path has one vertex more than it has steps; a cycle as many.
    let want = if starts.is_empty() { nx.len() } else { nx.len() + 1 };
    if link.len() != want {
        return Err(bad(format!("the link of vertex {v} is more than one path or cycle")));
    }
    Ok(link)
}

fn check_connected(n: usize, nbrs: &[Vec<u32>]) -> Result<()> {
    let mut seen = vec![false; n];
    let mut stack = vec![0usize];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for &w in &nbrs[v] {
            if !std::mem::replace(&mut seen[w as usize], true) {
                stack.push(w as usize);
            }
        }
    }
    match seen.iter().position(|s| !s) {
        Some(v) => Err(bad(format!("not connected (vertex {v} is not reached from 0)"))),
        None => Ok(()),
    }
}

/// The boundary cycle from its smallest vertex, following `succ`; an error when
/// there is no boundary or more than one boundary cycle.
fn boundary_cycle(succ: &[Option<u32>], on_boundary: &[bool]) -> Result<Vec<u32>> {
    let Some(start) = on_boundary.iter().position(|&b| b) else {
        return Err(bad("no boundary (every edge is in two triangles: a closed surface)".into()));
    };
    let total = on_boundary.iter().filter(|&&b| b).count();
    let mut cycle = vec![start as u32];
    let mut cur = start;
    while let Some(next) = succ[cur] {
        if next as usize == start || cycle.len() > total {
            break;
        }
        cycle.push(next);
        cur = next as usize;
    }
    if cycle.len() != total {
        return Err(bad(format!(
            "the boundary is not one cycle ({} of its {total} vertices are on the cycle through {start})",
            cycle.len()
        )));
    }
    Ok(cycle)
}
