//! The thesis's shortcut for Jacobi regions (§8.2.5), kept as a second
//! implementation to measure against the reference linking rule (THEORY §4.5).
//!
//! The shortcut computes regular regions only. In each Jacobi region, the
//! components whose exit-point pairs changed (between the inner matchings on either
//! side) merge into one singular node; every other component passes through. Circles
//! pass through one-to-one when their number is the same on both sides, else they
//! merge into the singular node. The reference rule instead takes the star
//! components at the Jacobi direction itself and links by shared faces.

use crate::fiber::star::StarFiber;
use crate::pairing::for_each_matching;
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// Cycles of `inner ∪ o` as the list of exit points of each.
fn cycles(inner: &[u8], o: &[u8]) -> Vec<Vec<u8>> {
    let mut seen = vec![false; o.len()];
    let mut out = Vec::new();
    for s in 0..o.len() {
        if seen[s] {
            continue;
        }
        let mut cyc = Vec::new();
        let mut x = s;
        loop {
            seen[x] = true;
            cyc.push(x as u8);
            let y = inner[x] as usize;
            seen[y] = true;
            cyc.push(y as u8);
            x = o[y] as usize;
            if x == s {
                break;
            }
        }
        out.push(cyc);
    }
    out
}

/// The shortcut's signature graph for outer pairing `o`, or `None` without Jacobi edges.
pub fn shortcut_signature(sf: &StarFiber, o: &[u8]) -> Option<RawSignature> {
    let m = sf.jacobi.len();
    if m == 0 {
        return None;
    }
    let cyc: Vec<Vec<Vec<u8>>> = sf.regular.iter().map(|r| cycles(&r.inner, o)).collect();
    // For each Jacobi region J_i: node of each R_i component (right side) and of
    // each R_{i+1} component (left side).
    let mut right_of: Vec<Vec<u32>> = vec![Vec::new(); m];
    let mut left_of: Vec<Vec<u32>> = vec![Vec::new(); m];
    let mut jacobi = Vec::with_capacity(m);
    for i in 0..m {
        let j = (i + 1) % m;
        let (a, b) = (&sf.regular[i], &sf.regular[j]);
        let changed: Vec<bool> = (0..o.len()).map(|x| a.inner[x] != b.inner[x]).collect();
        let circles_pass = a.circles.len() == b.circles.len();
        let touches = |c: &Vec<u8>| c.iter().any(|&x| changed[x as usize]);
        let merged = cyc[i].iter().any(touches) || cyc[j].iter().any(touches) || !circles_pass;
        let mut next = u32::from(merged);
        // Unchanged cycles are the same set on both sides: name them by their smallest exit.
        let mut pass: std::collections::BTreeMap<u8, u32> = Default::default();
        for c in cyc[i].iter().filter(|c| !touches(c)) {
            pass.insert(*c.iter().min().unwrap_or(&0), next);
            next += 1;
        }
        let node = |c: &Vec<u8>| if touches(c) { 0 } else { pass[c.iter().min().unwrap_or(&0)] };
        right_of[i] = cyc[i].iter().map(node).collect();
        left_of[j] = cyc[j].iter().map(node).collect();
        for k in 0..a.circles.len() {
            right_of[i].push(if circles_pass { next + k as u32 } else { 0 });
        }
        for k in 0..b.circles.len() {
            left_of[j].push(if circles_pass { next + k as u32 } else { 0 });
        }
        if circles_pass {
            next += a.circles.len() as u32;
        }
        // The merged node is the singular one; when nothing merges the shortcut
        // has no way to name it and guesses node 0 (a disagreement when wrong).
        jacobi.push(JacobiRegion { label: sf.jacobi[i].label, nodes: next, singular: 0 });
    }
    // Regular region R_j lies between J_{j-1} and J_j.
    let regular = (0..m)
        .map(|j| RegularRegion { left: left_of[j].clone(), right: right_of[j].clone() })
        .collect();
    Some(RawSignature { regular, jacobi })
}

/// Disagreements between the shortcut and the reference rule on one star.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShortcutReport {
    /// Outer pairings compared (weighted).
    pub configurations: u64,
    /// Of those, pairings where the canonical signature graphs differ (weighted).
    pub disagreements: u64,
}

/// Compares the shortcut with the reference on every outer pairing of `sf`.
pub fn compare_star(sf: &StarFiber, weight: u64, report: &mut ShortcutReport) {
    let mut ev = super::vertex::VertexEvaluator::new(sf);
    for_each_matching(sf.n_exits(), |o| {
        let (Some(reference), Some(short)) = (ev.signature(o), shortcut_signature(sf, o)) else {
            return;
        };
        report.configurations += weight;
        if reference.canonical() != short.canonical() {
            report.disagreements += weight;
        }
    });
}

/// Compares the shortcut with the reference for every vertex configuration of
/// degree `n` (sphere types × DTP orbits weighted by size × outer pairings).
pub fn compare_degree(n: usize) -> crate::Result<ShortcutReport> {
    use rayon::prelude::*;
    let spheres = crate::sphere::generate::spheres_in_part(n, crate::sphere::generate::Part::WHOLE)?;
    let reports: Vec<ShortcutReport> = spheres
        .par_iter()
        .map(|s| {
            let group: Vec<Vec<u32>> = s.automorphisms().into_iter().map(|a| a.perm).collect();
            let mut r = ShortcutReport::default();
            for pre in crate::dtp::enumerate::prefixes(n, 1) {
                crate::dtp::orbit::for_each_orbit_with_prefix(n, &group, &pre, |rep, size| {
                    compare_star(&StarFiber::new(s, rep), size, &mut r);
                });
            }
            r
        })
        .collect();
    Ok(reports.iter().fold(ShortcutReport::default(), |a, b| ShortcutReport {
        configurations: a.configurations + b.configurations,
        disagreements: a.disagreements + b.disagreements,
    }))
}
