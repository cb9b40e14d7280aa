//! Vertices whose neighbourhood meets `∂M`: interior vertices whose outer fiber
//! reaches the boundary, and boundary vertices (proofs/boundary.md, Lemmas B9–B10;
//! THEORY §9.1).
//!
//! The star fiber per region is [`StarFiber`] (for a boundary vertex
//! [`StarFiber::for_disk`], whose inner arcs may end on `∂M`); the outer structure
//! is a partial pairing `O` of the exit triangles, a point sent to `∂M` its own
//! partner (Lemma B1). In a Jacobi region the nodes are the star components merged
//! along the exit–exit pairs of `O`, an arc iff one of them meets `∂M` in the star
//! or one of its exits is sent to `∂M`; in a regular region they are the
//! components of `inner ∪ O` ([`open_components`]: paths are arcs, cycles circles)
//! plus the star's circles and free arcs. Links follow shared star components as
//! in [`super::vertex`] (THEORY §4.5). On a sphere link with a perfect `O` this is
//! [`super::vertex::VertexEvaluator::signature`] with every node a circle
//! (tested).

use crate::error::{Error, Result};
use crate::fiber::star::StarFiber;
use crate::pairing::open_components;
use crate::signature::{JacobiRegion, MarkedSignature, RawSignature, RegularRegion};
use crate::union_find::UnionFind;

/// Checks that `o` is a partial pairing (an involution) of the star's exits.
pub fn check_partial_pairing(sf: &StarFiber, o: &[u8]) -> Result<()> {
    let e = sf.n_exits();
    if o.len() != e {
        return Err(Error::Input(format!("an outer pairing of {} points where the star has {e} exit triangles", o.len())));
    }
    for (x, &y) in o.iter().enumerate() {
        if y as usize >= e || o[y as usize] as usize != x {
            return Err(Error::Input(format!("exit triangle {x}: partner {y} is not paired back")));
        }
    }
    Ok(())
}

/// The marked signature graph of the star `sf` with outer partial pairing `o`;
/// `None` without a Jacobi direction. O(n · e) for `e` exits.
pub fn signature(sf: &StarFiber, o: &[u8]) -> Result<Option<MarkedSignature>> {
    check_partial_pairing(sf, o)?;
    let m = sf.jacobi.len();
    if m == 0 {
        return Ok(None);
    }
    // Jacobi regions: star components merged along the exit–exit pairs of O.
    let mut node_of_comp: Vec<Vec<u32>> = Vec::with_capacity(m);
    let mut jacobi = Vec::with_capacity(m);
    let mut jacobi_arcs = Vec::with_capacity(m);
    let mut uf = UnionFind::new(0);
    for jp in &sf.jacobi {
        let nc = jp.n_comps as usize;
        uf.reset(nc);
        for (x, &y) in o.iter().enumerate() {
            if x < y as usize {
                uf.union(jp.comp_of_exit[x], jp.comp_of_exit[y as usize]);
            }
        }
        let mut by_root = vec![u32::MAX; nc];
        let mut names = vec![0u32; nc];
        let mut next = 0u32;
        for c in 0..nc {
            let r = uf.find(c as u32) as usize;
            if by_root[r] == u32::MAX {
                by_root[r] = next;
                next += 1;
            }
            names[c] = by_root[r];
        }
        let mut arcs = vec![false; next as usize];
        for c in 0..nc {
            arcs[names[c] as usize] |= jp.on_boundary[c];
        }
        for (x, &y) in o.iter().enumerate() {
            if y as usize == x {
                arcs[names[jp.comp_of_exit[x] as usize] as usize] = true;
            }
        }
        jacobi.push(JacobiRegion { label: jp.label, nodes: next, singular: names[jp.singular as usize] });
        jacobi_arcs.push(arcs);
        node_of_comp.push(names);
    }
    // Regular regions: components of inner ∪ O, then circles and free arcs.
    let mut regular = Vec::with_capacity(m);
    let mut regular_arcs = Vec::with_capacity(m);
    for (i, rp) in sf.regular.iter().enumerate() {
        let prev = (i + m - 1) % m;
        let (jl, jr) = (&sf.jacobi[prev], &sf.jacobi[i]);
        let (comp, arc) = open_components(&rp.inner, o);
        let mut rep = vec![usize::MAX; arc.len()];
        for (x, &c) in comp.iter().enumerate() {
            if rep[c as usize] == usize::MAX {
                rep[c as usize] = x;
            }
        }
        let mut r = RegularRegion { left: Vec::new(), right: Vec::new() };
        let mut marks = Vec::new();
        for (c, &s) in rep.iter().enumerate() {
            r.left.push(node_of_comp[prev][jl.comp_of_exit[s] as usize]);
            r.right.push(node_of_comp[i][jr.comp_of_exit[s] as usize]);
            marks.push(arc[c]);
        }
        for (list, mark) in [(&rp.circles, false), (&rp.free_arcs, true)] {
            for &(lc, rc) in list {
                r.left.push(node_of_comp[prev][lc as usize]);
                r.right.push(node_of_comp[i][rc as usize]);
                marks.push(mark);
            }
        }
        regular.push(r);
        regular_arcs.push(marks);
    }
    Ok(Some(MarkedSignature { graph: RawSignature { regular, jacobi }, regular_arcs, jacobi_arcs }))
}

/// Orientability with `B` ends (Lemma B3, and Lemma B10 at a boundary vertex):
/// every exit–exit pair of `o` joins a positive exit triangle to a negative one;
/// points sent to `∂M` impose nothing.
pub fn orientable(sf: &StarFiber, o: &[u8]) -> bool {
    (0..o.len()).all(|x| o[x] as usize == x || sf.exit_positive[x] != sf.exit_positive[o[x] as usize])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::disk::generate::all_disks;
    use crate::dtp::Dtp;
    use crate::enumerate::vertex::VertexEvaluator;
    use crate::generate::Rng;
    use crate::pairing::for_each_matching;
    use crate::sphere::generate::all_spheres;

    fn random_dtp(n: usize, rng: &mut Rng) -> Dtp {
        // Random slots: a random permutation of 2n directions, each link vertex
        // taking one of a pair of opposite slots.
        let mut slots: Vec<u16> = (0..n as u16).collect();
        for i in (1..n).rev() {
            slots.swap(i, rng.below(i + 1));
        }
        let pos: Vec<u16> = slots.iter().map(|&p| if rng.below(2) == 0 { p } else { p + n as u16 }).collect();
        Dtp::from_positions(pos).expect("a permutation of slots")
    }

    #[test]
    fn on_closed_links_with_perfect_pairings_it_is_the_vertex_evaluator_with_circles() {
        let mut rng = Rng::new(7);
        for n in 4..=7 {
            for s in all_spheres(n).into_iter().take(6) {
                for _ in 0..8 {
                    let d = random_dtp(n, &mut rng);
                    let sf = StarFiber::new(&s, &d);
                    let mut ev = VertexEvaluator::new(&sf);
                    let mut seen = 0;
                    for_each_matching(sf.n_exits(), |o| {
                        if seen > 20 {
                            return;
                        }
                        seen += 1;
                        let marked = signature(&sf, o).unwrap();
                        let plain = ev.signature(o);
                        assert_eq!(marked.as_ref().map(|g| &g.graph), plain.as_ref());
                        if let Some(g) = marked {
                            assert!(!g.has_arcs());
                            assert_eq!(g.graph.canonical(), plain.unwrap().canonical());
                        }
                        assert_eq!(orientable(&sf, o), ev.orientable(o));
                    });
                }
            }
        }
    }

    #[test]
    fn disk_stars_obey_the_sector_rule_and_give_valid_marked_graphs() {
        let mut rng = Rng::new(11);
        let mut graphs = 0;
        for n in 3..=7 {
            for dt in all_disks(n).unwrap() {
                let disk = dt.disk;
                for _ in 0..6 {
                    let d = random_dtp(n, &mut rng);
                    let sf = StarFiber::for_disk(&disk, &d);
                    assert_eq!(sf.sector_violations, 0, "{disk:?} {d:?}");
                    assert_eq!(sf.regular_ray_violations, 0, "{disk:?} {d:?}");
                    let mut seen = 0;
                    crate::pairing::for_each_partial_matching(sf.n_exits(), |o| {
                        if seen > 30 {
                            return;
                        }
                        seen += 1;
                        if let Some(g) = signature(&sf, o).unwrap() {
                            g.validate().unwrap_or_else(|e| panic!("{disk:?} {d:?} {o:?}: {e}"));
                            g.canonical().unwrap();
                            graphs += 1;
                        }
                    });
                }
            }
        }
        assert!(graphs > 100);
    }
}
