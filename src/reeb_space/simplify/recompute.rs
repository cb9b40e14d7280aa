//! The walk round a singular point recomputed from a simplified complex
//! (THEORY §9.4 **[check]**; proofs/global-simplification.md, "Local and global removal").
//!
//! The input walk (read off the global sheets, [`super::super::walk`]) is
//! projected onto the current complex: a node whose sheet was removed is
//! deleted; the Jacobi region of a curve that vanished is dissolved, each of its
//! nodes joining the one regular node on its left to the one on its right; the
//! nodes of one chain through dissolved regions become one regular node, whose
//! sheet is the class the curves' merges made — and every node on the chain must
//! already be in that class, or the complex is inconsistent. Nothing here
//! applies the catalogue's removal rule: which regions dissolve is decided by
//! the curves, globally, and the point's own transition is compared with the
//! result.

use crate::reeb_space::walk::{Walk, WalkRegion};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// A point's neighbourhood in the simplified complex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Projected {
    /// Still singular: the walk (sheet labels: class roots) and the curve (root)
    /// of each Jacobi region.
    Walk(Walk, Vec<u32>),
    /// No Jacobi region left: the sheets close up into this many cycles (1: a
    /// regular point, 0: nothing left).
    Cycles(u32),
}

impl Projected {
    /// One line for an error message.
    pub fn describe(&self) -> String {
        match self {
            Projected::Walk(w, _) => w.graph.canonical().to_text(),
            Projected::Cycles(c) => format!("{c} cycles of sheets and no Jacobi region"),
        }
    }
}

/// Projects walk `w` (Jacobi region `J_t` along curve `ray_curves[t]`) onto the
/// complex in which `live_sheet(s)` is the class of input sheet `s` (`None`:
/// removed) and `live_curve(c)` the class of input curve `c` (`None`: vanished).
pub fn project(
    w: &Walk,
    ray_curves: &[u32],
    live_sheet: &mut dyn FnMut(u32) -> Option<u32>,
    live_curve: &mut dyn FnMut(u32) -> Option<u32>,
) -> Result<Projected, String> {
    let g = &w.graph;
    let m = g.m();
    if ray_curves.len() != m || w.regions.len() != 2 * m {
        return Err(format!("a walk of {m} Jacobi regions with {} curves and {} regions", ray_curves.len(), w.regions.len()));
    }
    if let Some(t) = (0..m).find(|&t| g.jacobi[t].singular != 0) {
        return Err(format!("J{t}'s singular node is not its first"));
    }
    let reg: Vec<Vec<Option<u32>>> = (0..m).map(|t| w.regions[2 * t].sheets.iter().map(|&x| live_sheet(x)).collect()).collect();
    let reg_arcs = |t: usize, k: usize| w.regions[2 * t].arcs.get(k).copied().unwrap_or(false);
    // Node k ≥ 1 of J_t is passing node k − 1 of its region record.
    let pass: Vec<Vec<Option<u32>>> = (0..m).map(|t| w.regions[2 * t + 1].sheets.iter().map(|&x| live_sheet(x)).collect()).collect();
    let curve: Vec<Option<u32>> = ray_curves.iter().map(|&c| live_curve(c)).collect();
    let next_t = |t: usize| (t + 1) % m;
    // The live nodes of R_{t+1} whose left partner is node x of J_t, and of R_t
    // whose right partner is x.
    let after = |t: usize, x: u32| -> Vec<usize> {
        let r = &g.regular[next_t(t)];
        (0..r.left.len()).filter(|&k| r.left[k] == x && reg[next_t(t)][k].is_some()).collect()
    };
    let before = |t: usize, x: u32| -> Vec<usize> {
        let r = &g.regular[t];
        (0..r.right.len()).filter(|&k| r.right[k] == x && reg[t][k].is_some()).collect()
    };
    // Across a dissolved J_t: the node of R_{t+1} that live node k of R_t joins.
    let across = |t: usize, k: usize| -> Result<usize, String> {
        let x = g.regular[t].right[k];
        let (l, r) = (before(t, x), after(t, x));
        match (&l[..], &r[..]) {
            ([_], [k2]) => Ok(*k2),
            _ if x == 0 => Err(format!("the curve of J{t} vanished, but its singular node keeps {} sheets on one side and {} on the other", l.len(), r.len())),
            _ => Err(format!("passing node {x} of J{t} joins {} and {} live nodes", l.len(), r.len())),
        }
    };
    let kept: Vec<usize> = (0..m).filter(|&t| curve[t].is_some()).collect();
    let live_total: usize = reg.iter().map(|r| r.iter().flatten().count()).sum();
    // The nodes of one chain are one sheet, and one fiber component followed
    // across the regions dissolved: one mark.
    let same = |(t, k): (usize, usize), (t2, k2): (usize, usize)| -> Result<(), String> {
        let (a, b) = (reg[t][k], reg[t2][k2]);
        if a != b {
            Err(format!("a chain through R{t} carries sheets {a:?} and {b:?}, which no merge joined"))
        } else if reg_arcs(t, k) != reg_arcs(t2, k2) {
            Err(format!("a chain through R{t} joins a circle and an arc"))
        } else {
            Ok(())
        }
    };
    if kept.is_empty() {
        let mut seen: Vec<Vec<bool>> = reg.iter().map(|r| vec![false; r.len()]).collect();
        let mut cycles = 0;
        for t0 in 0..m {
            for k0 in 0..reg[t0].len() {
                if reg[t0][k0].is_none() || seen[t0][k0] {
                    continue;
                }
                cycles += 1;
                let (mut t, mut k) = (t0, k0);
                while !seen[t][k] {
                    seen[t][k] = true;
                    let k2 = across(t, k)?;
                    same((t, k), (next_t(t), k2))?;
                    (t, k) = (next_t(t), k2);
                }
                if (t, k) != (t0, k0) {
                    return Err(format!("a chain from R{t0} closes at R{t} instead"));
                }
            }
        }
        return Ok(Projected::Cycles(cycles));
    }
    // New indices of the live nodes of each kept J_t: singular 0, passing 1, 2, …
    let mut renamed: Vec<Vec<u32>> = vec![Vec::new(); m];
    let mut jacobi = Vec::with_capacity(kept.len());
    let mut passing_sheets = Vec::with_capacity(kept.len());
    for &t in &kept {
        let mut map = vec![u32::MAX; g.jacobi[t].nodes as usize];
        map[0] = 0;
        let (mut sheets, mut arcs) = (Vec::new(), Vec::new());
        for k in 1..map.len() {
            if let Some(s) = pass[t][k - 1] {
                map[k] = 1 + sheets.len() as u32;
                sheets.push(s);
                arcs.push(w.regions[2 * t + 1].arcs.get(k - 1).copied().unwrap_or(false));
            }
        }
        if before(t, 0).len() + after(t, 0).len() == 0 {
            return Err(format!("the curve of J{t} is live, but no sheet meets its singular node here"));
        }
        jacobi.push(JacobiRegion { label: g.jacobi[t].label, nodes: 1 + sheets.len() as u32, singular: 0 });
        passing_sheets.push((sheets, arcs));
        renamed[t] = map;
    }
    let mut regular = Vec::with_capacity(kept.len());
    let mut regular_sheets = Vec::with_capacity(kept.len());
    let mut covered = 0;
    for (i, &b) in kept.iter().enumerate() {
        let a = kept[(i + kept.len() - 1) % kept.len()];
        let start = next_t(a);
        let mut region = RegularRegion { left: Vec::new(), right: Vec::new() };
        let (mut sheets, mut arcs) = (Vec::new(), Vec::new());
        for k0 in 0..reg[start].len() {
            let Some(s) = reg[start][k0] else { continue };
            let (mut t, mut k) = (start, k0);
            covered += 1;
            while t != b {
                let k2 = across(t, k)?;
                same((t, k), (next_t(t), k2))?;
                (t, k) = (next_t(t), k2);
                covered += 1;
            }
            let rename = |t: usize, x: u32| -> Result<u32, String> {
                renamed[t].get(x as usize).copied().filter(|&y| y != u32::MAX).ok_or_else(|| format!("a live node's partner {x} in J{t} was removed"))
            };
            region.left.push(rename(a, g.regular[start].left[k0])?);
            region.right.push(rename(b, g.regular[b].right[k])?);
            sheets.push(s);
            arcs.push(reg_arcs(start, k0));
        }
        regular.push(region);
        regular_sheets.push((sheets, arcs));
    }
    if covered != live_total {
        return Err(format!("{covered} of {live_total} live regular nodes lie on chains between the remaining Jacobi regions"));
    }
    let graph = RawSignature { regular, jacobi };
    graph.validate().map_err(|e| format!("the recomputed walk is no signature graph: {e}"))?;
    let mut regions = Vec::with_capacity(2 * kept.len());
    for (i, &t) in kept.iter().enumerate() {
        let ((rs, ra), (ps, pa)) = (regular_sheets[i].clone(), passing_sheets[i].clone());
        regions.push(WalkRegion { label: None, sheets: rs, arcs: ra });
        regions.push(WalkRegion { label: Some(g.jacobi[t].label), sheets: ps, arcs: pa });
    }
    let rays = kept.iter().map(|&t| w.rays[t]).collect();
    let curves = kept.iter().map(|&t| curve[t].unwrap_or(u32::MAX)).collect();
    Ok(Projected::Walk(Walk { graph, regions, rays }, curves))
}
