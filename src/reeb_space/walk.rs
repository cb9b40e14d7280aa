//! The Reeb space near a node of the arrangement, read off the global sheets:
//! the walk of THEORY §4.5 round a vertex image or a crossing point, with its
//! regions, nodes and links taken from the face fibers and the gluing rule of
//! §9.3 rather than from the engine ("local = global", THEORY §9.3 **[check]**).
//!
//! Round node `n` the half-edges leave counterclockwise; the face on the left of
//! each is an elementary sector of the walk. The fiber components of a sector
//! that belong to the singular point are those meeting the star: a triangle
//! containing the vertex, or one of the two crossing edges (a component
//! converging to the fiber over the node passes next to it, hence through such
//! a triangle). Across the half-edge of a regular edge they continue one to one
//! (§9.3); the half-edge of a Jacobi edge is a Jacobi region whose singular node
//! is joined to the components meeting that edge's star on either side, and
//! whose other nodes are the components passing it unchanged.

use crate::mesh::Complex;
use crate::error::{Error, Result};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};
use crate::bivariate::fiber::UnionFind;

use super::arrangement::{Arrangement, Node};
use super::sheets::Component;

/// One region of a walk, with the global sheets of its nodes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WalkRegion {
    /// The Jacobi label of the edge crossed (`None`: a regular region).
    pub label: Option<u8>,
    /// The sheet of each node, in node order (for a Jacobi region: the sheets
    /// passing it; its singular node is no sheet).
    pub sheets: Vec<u32>,
    /// Whether each of those nodes' fiber component is an arc (ends on `∂M`):
    /// the marks of THEORY §9.1, per node, since one global sheet may pass from
    /// circles to arcs across a fold of `∂M` (proofs/simplification.md).
    pub arcs: Vec<bool>,
}

/// The walk round a node: its signature graph (as read, not canonicalised) and
/// its regions in walk order `R_0, J_0, R_1, J_1, …`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Walk {
    pub graph: RawSignature,
    pub regions: Vec<WalkRegion>,
    /// The ray (index into the sectors' `edges`) of each Jacobi region `J_t`.
    pub rays: Vec<u32>,
}

/// The sectors round a node, counterclockwise: ray `i` runs along edge
/// `edges[i]`, and the sector on its left has the fiber components `fibers[i]`
/// with their global sheets `sheets[i]` where the caller knows them (at least on
/// the left of every Jacobi ray).
pub struct Sectors<'a> {
    pub edges: Vec<u32>,
    pub fibers: Vec<std::borrow::Cow<'a, [Component]>>,
    pub sheets: Vec<Option<Vec<u32>>>,
}

/// The sectors of node `n` of an arrangement whose every face is a sector
/// (the all-edges arrangement): the faces left of the half-edges leaving `n`.
pub fn arrangement_sectors<'a>(
    arr: &Arrangement,
    n: u32,
    comps: &dyn Fn(u32) -> &'a [Component],
    sheet: &dyn Fn(u32, usize) -> u32,
) -> Sectors<'a> {
    let rot = &arr.rotation[n as usize];
    Sectors {
        edges: rot.iter().map(|&h| arr.half_edges[h as usize].edge).collect(),
        fibers: rot.iter().map(|&h| std::borrow::Cow::Borrowed(comps(h))).collect(),
        sheets: rot.iter().map(|&h| Some((0..comps(h).len()).map(|c| sheet(h, c)).collect())).collect(),
    }
}

/// The star a node's singular point lives in: `[v, v]` for a vertex image, the
/// two edges for a crossing.
pub fn node_star(cx: &Complex, arr: &Arrangement, n: u32) -> Vec<[u32; 2]> {
    match arr.nodes[n as usize] {
        Node::Vertex(v) => vec![[v, v]],
        Node::Crossing { e1, e2 } => vec![cx.edges()[e1 as usize], cx.edges()[e2 as usize]],
    }
}

/// The walk round a node with sectors `s` and star `star`; `None` when no Jacobi
/// edge leaves it (no singular point there). `label(e)` is the Jacobi label of
/// edge `e` (`None` if regular).
pub fn walk(
    cx: &Complex,
    star: &[[u32; 2]],
    s: &Sectors,
    label: &dyn Fn(u32) -> Option<u8>,
) -> Result<Option<Walk>> {
    let n = format!("{star:?}");
    let tris = cx.triangles();
    let d = s.edges.len();
    let jac: Vec<usize> = (0..d).filter(|&i| label(s.edges[i]).is_some()).collect();
    if jac.is_empty() {
        return Ok(None);
    }
    let mut first = Vec::with_capacity(d + 1);
    let mut near: Vec<Vec<usize>> = Vec::with_capacity(d);
    let mut total = 0usize;
    for i in 0..d {
        let comps = &s.fibers[i];
        let ids: Vec<usize> = (0..comps.len())
            .filter(|&c| star.iter().any(|&[a, b]| comps[c].touches(tris, a, b)))
            .collect();
        first.push(total);
        total += ids.len();
        near.push(ids);
    }
    let node = |i: usize, k: usize| first[i % d] + k;
    // Across ray i: right side is sector i − 1, left side sector i.
    // Returns (continuing pairs (right, left), touching right, touching left).
    type Crossed = (Vec<(usize, usize)>, Vec<usize>, Vec<usize>);
    let across = |i: usize| -> Result<Crossed> {
        let e = s.edges[i % d];
        let [a, b] = cx.edges()[e as usize];
        let (ri, li) = ((i + d - 1) % d, i % d);
        let (rc, lc) = (&s.fibers[ri], &s.fibers[li]);
        let mut pairs = Vec::new();
        let (mut tr, mut tl) = (Vec::new(), Vec::new());
        for (k, &c) in near[li].iter().enumerate() {
            if lc[c].touches(tris, a, b) {
                tl.push(k);
            }
        }
        for (k, &c) in near[ri].iter().enumerate() {
            if rc[c].touches(tris, a, b) {
                tr.push(k);
                continue;
            }
            let l = near[li].iter().position(|&x| lc[x] == rc[c]).ok_or_else(|| {
                Error::Internal(format!("walk round {n}: a component does not continue across edge {a}-{b}"))
            })?;
            pairs.push((k, l));
        }
        Ok((pairs, tr, tl))
    };
    // Regular regions: sectors joined across regular half-edges.
    let mut uf = UnionFind::new(total);
    for i in 0..d {
        if jac.contains(&i) {
            continue;
        }
        let (pairs, tr, tl) = across(i)?;
        let ri = (i + d - 1) % d;
        for (r, l) in pairs {
            uf.union(node(ri, r) as u32, node(i, l) as u32);
        }
        match (&tr[..], &tl[..]) {
            ([r], [l]) => uf.union(node(ri, *r) as u32, node(i, *l) as u32),
            _ => {
                return Err(Error::Internal(format!(
                    "walk round {n}: a regular edge with {} and {} components in its star",
                    tr.len(),
                    tl.len()
                )))
            }
        }
    }
    let m = jac.len();
    let mut graph = RawSignature { regular: Vec::with_capacity(m), jacobi: Vec::with_capacity(m) };
    let mut regions = Vec::with_capacity(2 * m);
    // R_t is the sectors jac[t−1] .. jac[t] − 1; J_t is the half-edge jac[t].
    let jacobi_nodes: Vec<Crossed> = jac.iter().map(|&j| across(j)).collect::<Result<_>>()?;
    for t in 0..m {
        let start = jac[(t + m - 1) % m];
        let end = if jac[t] > start { jac[t] } else { jac[t] + d };
        // Classes of the region: one per near component of its first sector.
        let firsts: Vec<usize> = (0..near[start % d].len()).collect();
        let mut left = Vec::new();
        let mut right = Vec::new();
        let mut sheet_ids = Vec::new();
        let mut arcs = Vec::new();
        let mut roots = Vec::new();
        let (pairs_l, _, touch_l) = &jacobi_nodes[(t + m - 1) % m];
        let (pairs_r, touch_r, _) = &jacobi_nodes[t];
        let last = (end + d - 1) % d;
        for &k in &firsts {
            let root = uf.find(node(start, k) as u32);
            // Its component in the last sector.
            let k_last = (0..near[last].len())
                .find(|&x| uf.find(node(last, x) as u32) == root)
                .ok_or_else(|| Error::Internal(format!("walk round {n}: a region's node has no end")))?;
            let lp = if touch_l.contains(&k) {
                0
            } else {
                1 + pairs_l.iter().position(|&(_, l)| l == k).ok_or_else(|| {
                    Error::Internal(format!("walk round {n}: no partner before region {t}"))
                })? as u32
            };
            let rp = if touch_r.contains(&k_last) {
                0
            } else {
                1 + pairs_r.iter().position(|&(r, _)| r == k_last).ok_or_else(|| {
                    Error::Internal(format!("walk round {n}: no partner after region {t}"))
                })? as u32
            };
            left.push(lp);
            right.push(rp);
            let known = s.sheets[start % d]
                .as_ref()
                .ok_or_else(|| Error::Internal(format!("walk round {n}: no sheets left of a Jacobi ray")))?;
            sheet_ids.push(known[near[start % d][k]]);
            arcs.push(s.fibers[start % d][near[start % d][k]].arc);
            roots.push(root);
        }
        graph.regular.push(RegularRegion { left, right });
        regions.push(WalkRegion { label: None, sheets: sheet_ids.clone(), arcs });
        let lab = label(s.edges[jac[t]]).unwrap_or(0);
        // A passing node's sheet is its region node's.
        let passing: Vec<u32> = pairs_r
            .iter()
            .map(|&(r, _)| {
                let root = uf.find(node(last, r) as u32);
                roots.iter().position(|&x| x == root).map(|k| sheet_ids[k])
            })
            .collect::<Option<_>>()
            .ok_or_else(|| Error::Internal(format!("walk round {n}: a passing component belongs to no region node")))?;
        graph.jacobi.push(JacobiRegion { label: lab, nodes: 1 + passing.len() as u32, singular: 0 });
        let passing_arcs = pairs_r.iter().map(|&(r, _)| s.fibers[last][near[last][r]].arc).collect();
        regions.push(WalkRegion { label: Some(lab), sheets: passing, arcs: passing_arcs });
    }
    graph.validate().map_err(|e| Error::Internal(format!("walk round {n}: {e}")))?;
    Ok(Some(Walk { graph, regions, rays: jac.iter().map(|&j| j as u32).collect() }))
}
