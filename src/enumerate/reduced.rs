//! Reduced star fibers: the part of `(L, DTP)` that an outer pairing acts on,
//! up to renumbering the exit triangles (THEORY §4.5, §9.2).
//!
//! The signature graph of a vertex star for an outer pairing `O` is computed from
//! the [`StarFiber`] alone: per regular region an inner matching of the exits and
//! its circles, per Jacobi region a partition of the exits into star components
//! and its singular component. Renumbering the exits by a permutation `π` maps the
//! outer pairings bijectively (`O ↦ π O π⁻¹`), preserves every signature graph up to
//! relabelling and preserves orientability (signs move with the exits; flipping
//! every sign keeps "joins positive to negative"). Rotating the cyclic order of the
//! regions only relabels the graph's regions. So two stars with the same reduced
//! fiber up to these moves have the same classes with the same multiplicities, and
//! the enumeration evaluates the outer pairings once per reduced fiber
//! (`enumerate::vertex::tally_star_reduced`).
//!
//! [`reduce`] writes a code of the reduced fiber under one renumbering, chosen by a
//! breadth-first labelling from every starting exit and every rotation, keeping the
//! smallest code. Soundness does not depend on that choice being canonical: the
//! code *is* the renumbered fiber, so equal codes mean equal renumbered fibers.
//! A non-canonical choice would only lose sharing.

use crate::fiber::star::{JacobiPart, RegularPart, StarFiber};

/// A reduced star fiber in its chosen numbering.
#[derive(Clone, Debug)]
pub struct Reduced {
    /// The code: equal codes ⇔ equal renumbered fibers.
    pub code: Box<[u8]>,
    /// `order[y]` is the star's exit numbered `y` in the code.
    pub order: Vec<u8>,
    /// The star fiber renumbered (and its regions rotated) as the code says.
    pub fiber: StarFiber,
}

/// One candidate numbering: the regions rotated by `rot`, exits in `order`.
fn candidate(sf: &StarFiber, rot: usize, start: usize, order: &mut Vec<u8>, label: &mut [u8]) {
    let e = sf.n_exits();
    let r = sf.regular.len();
    order.clear();
    label.iter_mut().for_each(|l| *l = u8::MAX);
    let mut next_unlabelled = 0usize;
    let mut seed = start;
    while order.len() < e {
        label[seed] = order.len() as u8;
        order.push(seed as u8);
        let mut at = order.len() - 1;
        while at < order.len() {
            let p = order[at] as usize;
            for t in 0..r {
                let q = sf.regular[(rot + t) % r].inner[p] as usize;
                if label[q] == u8::MAX {
                    label[q] = order.len() as u8;
                    order.push(q as u8);
                }
            }
            at += 1;
        }
        // The inner matchings may leave the exits disconnected; continuing from the
        // first unnumbered exit is sound (see the module docs), if not canonical.
        while next_unlabelled < e && label[next_unlabelled] != u8::MAX {
            next_unlabelled += 1;
        }
        seed = next_unlabelled;
    }
}

/// The star fiber renumbered by `order` (new → old) with regions rotated by `rot`.
/// Component ids are renamed by first appearance so that they depend only on the
/// renumbered structure, not on how the star's nodes were numbered.
fn renumbered(sf: &StarFiber, rot: usize, order: &[u8], label: &[u8]) -> StarFiber {
    let e = order.len();
    let r = sf.regular.len();
    let m = sf.jacobi.len();
    // New component names per Jacobi region.
    let renames: Vec<Vec<u32>> = sf
        .jacobi
        .iter()
        .enumerate()
        .map(|(i, jp)| {
            let mut name = vec![u32::MAX; jp.n_comps as usize];
            let mut next = 0u32;
            let mut give = |c: u32, name: &mut Vec<u32>| {
                if name[c as usize] == u32::MAX {
                    name[c as usize] = next;
                    next += 1;
                }
            };
            for &x in order {
                give(jp.comp_of_exit[x as usize], &mut name);
            }
            give(jp.singular, &mut name);
            // Components without exits are circles' ends: R_i's right side and
            // R_{i+1}'s left side touch J_i.
            for &(_, rc) in &sf.regular[i].circles {
                give(rc, &mut name);
            }
            for &(lc, _) in &sf.regular[(i + 1) % m].circles {
                give(lc, &mut name);
            }
            for c in 0..jp.n_comps {
                give(c, &mut name);
            }
            name
        })
        .collect();
    let regular = (0..r)
        .map(|t| {
            let i = (rot + t) % r;
            let rp = &sf.regular[i];
            let inner = order.iter().map(|&x| label[rp.inner[x as usize] as usize]).collect();
            let mut circles: Vec<(u32, u32)> = if m == 0 {
                rp.circles.clone()
            } else {
                let prev = (i + m - 1) % m;
                rp.circles.iter().map(|&(lc, rc)| (renames[prev][lc as usize], renames[i][rc as usize])).collect()
            };
            circles.sort_unstable();
            // Free arcs occur only at boundary vertices, which the enumeration of
            // sphere links never reduces; they are renamed like circles all the same.
            let mut free_arcs: Vec<(u32, u32)> = if m == 0 {
                rp.free_arcs.clone()
            } else {
                let prev = (i + m - 1) % m;
                rp.free_arcs.iter().map(|&(lc, rc)| (renames[prev][lc as usize], renames[i][rc as usize])).collect()
            };
            free_arcs.sort_unstable();
            RegularPart { inner, circles, free_arcs }
        })
        .collect();
    let jacobi = (0..m)
        .map(|t| {
            let i = (rot + t) % m;
            let jp = &sf.jacobi[i];
            let name = &renames[i];
            JacobiPart {
                vertex: jp.vertex,
                label: jp.label,
                comp_of_exit: order.iter().map(|&x| name[jp.comp_of_exit[x as usize] as usize]).collect(),
                n_comps: jp.n_comps,
                singular: name[jp.singular as usize],
                on_boundary: {
                    let mut b = vec![false; jp.n_comps as usize];
                    for (c, &x) in jp.on_boundary.iter().enumerate() {
                        b[name[c] as usize] = x;
                    }
                    b
                },
            }
        })
        .collect();
    // Orientability only asks whether O joins opposite signs: fix the first sign.
    let flip = e > 0 && !sf.exit_positive[order[0] as usize];
    StarFiber {
        exits: (0..e as u32).collect(),
        exit_positive: order.iter().map(|&x| sf.exit_positive[x as usize] != flip).collect(),
        edge_types: sf.edge_types.clone(),
        regular,
        jacobi,
        regular_ray_violations: sf.regular_ray_violations,
        sector_violations: sf.sector_violations,
    }
}

/// The code of a fiber as numbered (renumbered or not), or `None` when a count does
/// not fit a byte. Two fibers with equal codes have the same regions, matchings,
/// partitions, circles and signs, so everything the enumeration computes from
/// them is equal.
pub fn code_of(f: &StarFiber, out: &mut Vec<u8>) -> Option<()> {
    let byte = |v: u32| u8::try_from(v).ok();
    out.clear();
    out.push(byte(f.n_exits() as u32)?);
    out.push(byte(f.regular.len() as u32)?);
    out.push(byte(f.jacobi.len() as u32)?);
    for (i, rp) in f.regular.iter().enumerate() {
        out.extend_from_slice(&rp.inner);
        out.push(byte(rp.circles.len() as u32)?);
        for &(a, b) in &rp.circles {
            out.push(byte(a)?);
            out.push(byte(b)?);
        }
        if let Some(jp) = f.jacobi.get(i) {
            out.push(jp.label);
            out.push(byte(jp.n_comps)?);
            out.push(byte(jp.singular)?);
            for &c in &jp.comp_of_exit {
                out.push(byte(c)?);
            }
        }
    }
    out.extend(f.exit_positive.iter().map(|&p| u8::from(p)));
    Some(())
}

/// The reduced fiber of `sf` under the numbering with the smallest code, or `None`
/// when the star is too large for the byte code (then evaluate it directly).
///
/// Complexity: O(r · e) candidate numberings of O(r · e) each, for `r` regions and
/// `e` exits — negligible against the `(e − 1)!!` outer pairings it can save.
pub fn reduce(sf: &StarFiber) -> Option<Reduced> {
    let e = sf.n_exits();
    let r = sf.regular.len();
    let mut best: Option<Reduced> = None;
    let (mut order, mut label, mut code) = (Vec::with_capacity(e), vec![0u8; e], Vec::new());
    for rot in 0..r.max(1) {
        for start in 0..e.max(1) {
            if e > 0 {
                candidate(sf, rot, start, &mut order, &mut label);
            }
            let f = renumbered(sf, rot, &order, &label);
            code_of(&f, &mut code)?;
            if best.as_ref().is_none_or(|b| *code < *b.code) {
                best = Some(Reduced { code: code.as_slice().into(), order: order.clone(), fiber: f });
            }
        }
    }
    best
}

impl Reduced {
    /// Maps an outer pairing on the code's numbering back to the star's exits.
    pub fn pairing_on_star(&self, o: &[u8]) -> Vec<u8> {
        pairing_on_star(&self.order, o)
    }
}

/// Maps an outer pairing on a reduced numbering (`order[y]` = the star's exit
/// numbered `y`) back to the star's exits.
pub fn pairing_on_star(order: &[u8], o: &[u8]) -> Vec<u8> {
    let mut out = vec![0u8; o.len()];
    for (y, &z) in o.iter().enumerate() {
        out[order[y] as usize] = order[z as usize];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enumerate::vertex::VertexEvaluator;
    use crate::pairing::for_each_matching;
    use crate::sphere::generate::all_spheres;

    /// The renumbered fiber gives, for `π O π⁻¹`, the class `O` gives on the star,
    /// with the same orientability: the lemma the reduction rests on.
    #[test]
    fn renumbering_preserves_every_class() {
        let spheres = all_spheres(6);
        let mut checked = 0;
        for s in &spheres {
            let group: Vec<Vec<u32>> = s.automorphisms().into_iter().map(|a| a.perm).collect();
            let mut stars = Vec::new();
            crate::dtp::orbit::for_each_orbit_with_prefix(6, &group, &[], |rep, _| stars.push(rep.clone()));
            for d in &stars {
                let sf = StarFiber::new(s, d);
                let red = reduce(&sf).expect("small star");
                let (mut a, mut b) = (VertexEvaluator::new(&sf), VertexEvaluator::new(&red.fiber));
                for_each_matching(sf.n_exits(), |o| {
                    let back = red.pairing_on_star(o);
                    let x = a.signature(&back).map(|g| g.canonical());
                    let y = b.signature(o).map(|g| g.canonical());
                    assert_eq!(x, y);
                    assert_eq!(a.orientable(&back), b.orientable(o));
                    checked += 1;
                });
            }
        }
        assert!(checked >= 1023, "every pairing of every n = 6 star: {checked}");
    }
}
