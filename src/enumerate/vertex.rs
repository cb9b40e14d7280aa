//! Vertex neighbourhoods (thesis §8.1.4, §8.2.4; THEORY §4).
//!
//! For a link sphere `L` and a DTP, the star fiber per region is fixed
//! ([`StarFiber`]); each outer pairing `O` of the exit triangles then gives one
//! signature graph: in a Jacobi region the components are the star components
//! merged along `O`; in a regular region they are the cycles of (inner matching ∪
//! `O`) plus the circles; links follow shared faces (THEORY §4.5, the reference
//! linking rule).

use super::tally::{pairs_of, Example, Tally};
use crate::fiber::star::StarFiber;
use crate::fiber::union_find::UnionFind;
use crate::pairing::{for_each_matching, joins_opposite};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// Evaluates signature graphs of one `(L, DTP)` for many outer pairings, reusing
/// its buffers.
pub struct VertexEvaluator<'a> {
    sf: &'a StarFiber,
    uf: UnionFind,
    node_of_comp: Vec<Vec<u32>>,
    seen: Vec<bool>,
}

impl<'a> VertexEvaluator<'a> {
    /// Prepares an evaluator for `sf`.
    pub fn new(sf: &'a StarFiber) -> Self {
        VertexEvaluator {
            sf,
            uf: UnionFind::new(0),
            node_of_comp: vec![Vec::new(); sf.jacobi.len()],
            seen: vec![false; sf.n_exits()],
        }
    }

    /// The signature graph for outer pairing `o` (a partner array on the exits).
    /// Returns `None` for a vertex without Jacobi edges (no Jacobi region).
    pub fn signature(&mut self, o: &[u8]) -> Option<RawSignature> {
        let sf = self.sf;
        let m = sf.jacobi.len();
        if m == 0 {
            return None;
        }
        let mut jacobi = Vec::with_capacity(m);
        for (i, jp) in sf.jacobi.iter().enumerate() {
            self.uf.reset(jp.n_comps as usize);
            for (x, &y) in o.iter().enumerate() {
                if x < y as usize {
                    self.uf.union(jp.comp_of_exit[x], jp.comp_of_exit[y as usize]);
                }
            }
            let names = &mut self.node_of_comp[i];
            names.clear();
            names.resize(jp.n_comps as usize, u32::MAX);
            let mut next = 0u32;
            let mut by_root = vec![u32::MAX; jp.n_comps as usize];
            for c in 0..jp.n_comps {
                let r = self.uf.find(c) as usize;
                if by_root[r] == u32::MAX {
                    by_root[r] = next;
                    next += 1;
                }
                names[c as usize] = by_root[r];
            }
            jacobi.push(JacobiRegion { label: jp.label, nodes: next });
        }
        let mut regular = Vec::with_capacity(m);
        for (i, rp) in sf.regular.iter().enumerate() {
            let prev = (i + m - 1) % m;
            let (jl, jr) = (&sf.jacobi[prev], &sf.jacobi[i]);
            let mut left = Vec::new();
            let mut right = Vec::new();
            self.seen.iter_mut().for_each(|s| *s = false);
            for s in 0..o.len() {
                if self.seen[s] {
                    continue;
                }
                let mut x = s;
                loop {
                    self.seen[x] = true;
                    let y = rp.inner[x] as usize;
                    self.seen[y] = true;
                    x = o[y] as usize;
                    if x == s {
                        break;
                    }
                }
                left.push(self.node_of_comp[prev][jl.comp_of_exit[s] as usize]);
                right.push(self.node_of_comp[i][jr.comp_of_exit[s] as usize]);
            }
            for &(lc, rc) in &rp.circles {
                left.push(self.node_of_comp[prev][lc as usize]);
                right.push(self.node_of_comp[i][rc as usize]);
            }
            regular.push(RegularRegion { left, right });
        }
        Some(RawSignature { regular, jacobi })
    }

    /// Whether `o` joins positive exit triangles to negative ones only.
    pub fn orientable(&self, o: &[u8]) -> bool {
        joins_opposite(o, |x| self.sf.exit_positive[x])
    }
}

/// Statistics of vertices without Jacobi edges, kept as a certificate.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RegularVertexStats {
    /// Raw configurations (weighted) whose vertex has no Jacobi edge.
    pub configurations: u64,
    /// Of those, how many have more than one fiber component near the vertex.
    pub multi_component: u64,
}

/// Adds every outer pairing of `(L, DTP)` to `tally` with weight `weight`.
///
/// `domain` and `range` name the configuration in examples.
pub fn tally_star(
    sf: &StarFiber,
    weight: u64,
    domain: &str,
    range: &str,
    tally: &mut Tally,
    regular: &mut RegularVertexStats,
) {
    let mut ev = VertexEvaluator::new(sf);
    for_each_matching(sf.n_exits(), |o| {
        let orientable = ev.orientable(o);
        match ev.signature(o) {
            Some(sig) => tally.add(sig, weight, orientable, || Example {
                domain: domain.to_string(),
                range: range.to_string(),
                pairing: pairs_of(o),
            }),
            None => {
                regular.configurations += weight;
                let cycles = crate::pairing::count_cycles(&sf.regular[0].inner, o) as usize
                    + sf.regular[0].circles.len();
                if cycles > 1 {
                    regular.multi_component += weight;
                }
            }
        }
    });
}
