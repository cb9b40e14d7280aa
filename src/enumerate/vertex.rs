//! Vertex neighbourhoods (thesis §8.1.4, §8.2.4; THEORY §4).
//!
//! For a link sphere `L` and a DTP, the star fiber per region is fixed
//! ([`StarFiber`]); each outer pairing `O` of the exit triangles then gives one
//! signature graph: in a Jacobi region the components are the star components
//! merged along `O`; in a regular region they are the cycles of (inner matching ∪
//! `O`) plus the circles; links follow shared faces (THEORY §4.5, the reference
//! linking rule).

use super::fxhash::FxBuild;
use super::tally::Tally;
use crate::fiber::star::StarFiber;
use crate::union_find::UnionFind;
use crate::pairing::{for_each_matching, joins_opposite};
use crate::signature::{JacobiRegion, RawSignature, RegularRegion};

/// Evaluates signature graphs of one `(L, DTP)` for many outer pairings, reusing
/// its buffers.
pub struct VertexEvaluator<'a> {
    sf: &'a StarFiber,
    uf: UnionFind,
    node_of_comp: Vec<Vec<u32>>,
    by_root: Vec<u32>,
    seen: Vec<bool>,
    key: Vec<u8>,
}

impl<'a> VertexEvaluator<'a> {
    /// Prepares an evaluator for `sf`.
    pub fn new(sf: &'a StarFiber) -> Self {
        VertexEvaluator {
            sf,
            uf: UnionFind::new(0),
            node_of_comp: sf.jacobi.iter().map(|j| vec![0; j.n_comps as usize]).collect(),
            by_root: Vec::new(),
            seen: vec![false; sf.n_exits()],
            key: Vec::with_capacity(64),
        }
    }

    /// The signature graph for outer pairing `o` (a partner array on the exits).
    /// Returns `None` for a vertex without Jacobi edges (no Jacobi region).
    pub fn signature(&mut self, o: &[u8]) -> Option<RawSignature> {
        self.key(o).map(decode_key)
    }

    /// The signature graph for `o` as a compact key (see [`decode_key`]), without
    /// allocating: this is the enumeration's inner loop.
    pub fn key(&mut self, o: &[u8]) -> Option<&[u8]> {
        let sf = self.sf;
        let m = sf.jacobi.len();
        if m == 0 {
            return None;
        }
        // Jacobi regions: star components merged along O.
        let mut j_nodes = [0u8; 64];
        for (i, jp) in sf.jacobi.iter().enumerate() {
            let nc = jp.n_comps as usize;
            self.uf.reset(nc);
            for (x, &y) in o.iter().enumerate() {
                if x < y as usize {
                    self.uf.union(jp.comp_of_exit[x], jp.comp_of_exit[y as usize]);
                }
            }
            self.by_root.clear();
            self.by_root.resize(nc, u32::MAX);
            let mut next = 0u32;
            let names = &mut self.node_of_comp[i];
            for c in 0..nc {
                let r = self.uf.find(c as u32) as usize;
                if self.by_root[r] == u32::MAX {
                    self.by_root[r] = next;
                    next += 1;
                }
                names[c] = self.by_root[r];
            }
            j_nodes[i] = next as u8;
        }
        // Regular regions: cycles of inner ∪ O, and the circles.
        let key = &mut self.key;
        key.clear();
        key.push(m as u8);
        for (i, rp) in sf.regular.iter().enumerate() {
            let prev = (i + m - 1) % m;
            let (jl, jr) = (&sf.jacobi[prev], &sf.jacobi[i]);
            key.push(jr.label);
            key.push(j_nodes[i]);
            key.push(self.node_of_comp[i][jr.singular as usize] as u8);
            let count_at = key.len();
            key.push(0);
            let mut count = 0u8;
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
                key.push(self.node_of_comp[prev][jl.comp_of_exit[s] as usize] as u8);
                key.push(self.node_of_comp[i][jr.comp_of_exit[s] as usize] as u8);
                count += 1;
            }
            for &(lc, rc) in &rp.circles {
                key.push(self.node_of_comp[prev][lc as usize] as u8);
                key.push(self.node_of_comp[i][rc as usize] as u8);
                count += 1;
            }
            key[count_at] = count;
        }
        Some(&self.key)
    }

    /// Whether `o` joins positive exit triangles to negative ones only.
    pub fn orientable(&self, o: &[u8]) -> bool {
        joins_opposite(o, |x| self.sf.exit_positive[x])
    }
}

/// Decodes a key written by [`VertexEvaluator::key`]: `m`, then per region
/// `J label, |J|, J's singular node, |R|` and the `(left, right)` partners of each
/// regular node.
pub fn decode_key(key: &[u8]) -> RawSignature {
    let m = key[0] as usize;
    let mut at = 1;
    let mut regular = Vec::with_capacity(m);
    let mut jacobi = Vec::with_capacity(m);
    for _ in 0..m {
        jacobi.push(JacobiRegion { label: key[at], nodes: key[at + 1] as u32, singular: key[at + 2] as u32 });
        let c = key[at + 3] as usize;
        at += 4;
        let mut r = RegularRegion { left: Vec::with_capacity(c), right: Vec::with_capacity(c) };
        for _ in 0..c {
            r.left.push(key[at] as u32);
            r.right.push(key[at + 1] as u32);
            at += 2;
        }
        regular.push(r);
    }
    RawSignature { regular, jacobi }
}

/// Statistics of vertices without Jacobi edges, kept as a certificate.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RegularVertexStats {
    /// Raw configurations (weighted) whose vertex has no Jacobi edge.
    pub configurations: u64,
    /// Of those, how many have more than one fiber component near the vertex.
    pub multi_component: u64,
}

/// A per-thread memo from raw signature keys (the graph as computed, before
/// canonical labelling) to canonical forms. Most outer pairings of one star give
/// one of a few raw graphs, so canonical labelling runs rarely.
#[derive(Default)]
pub struct KeyCache {
    ids: std::collections::HashMap<Box<[u8]>, u32, FxBuild>,
    canon: Vec<RawSignature>,
}

impl KeyCache {
    /// Entries above which the memo is dropped between stars, to bound memory.
    pub const LIMIT: usize = 1 << 20;

    /// Empties the memo if it has grown past [`KeyCache::LIMIT`].
    pub fn trim(&mut self) {
        if self.ids.len() > Self::LIMIT {
            self.ids.clear();
            self.canon.clear();
        }
    }

    fn id(&mut self, key: &[u8]) -> u32 {
        if let Some(&id) = self.ids.get(key) {
            return id;
        }
        let id = self.canon.len() as u32;
        self.canon.push(decode_key(key).canonical());
        self.ids.insert(key.into(), id);
        id
    }
}

/// Adds every outer pairing of `(L, DTP)` to `tally` with weight `weight` (the
/// DTP orbit size), memoising canonical forms in `cache`.
///
/// `domain` and `range` name the configuration in examples; the example of a
/// class is its lexicographically smallest `(domain, range, pairing)`.
pub fn tally_star(
    sf: &StarFiber,
    weight: u64,
    domain: &str,
    range: &str,
    tally: &mut Tally,
    regular: &mut RegularVertexStats,
    cache: &mut KeyCache,
) {
    cache.trim();
    let mut ev = VertexEvaluator::new(sf);
    // Per class of this star: (class id, orientable, non-orientable, first pairing).
    // A star produces few classes, so a linear scan beats hashing.
    let mut local: Vec<(u32, u64, u64, Vec<u8>)> = Vec::new();
    for_each_matching(sf.n_exits(), |o| {
        let orientable = ev.orientable(o);
        match ev.key(o) {
            Some(key) => {
                let id = cache.id(key);
                // Matchings come in lexicographic order: the first is the smallest.
                let e = match local.iter().position(|e| e.0 == id) {
                    Some(i) => &mut local[i],
                    None => {
                        local.push((id, 0, 0, o.to_vec()));
                        local.last_mut().expect("just pushed")
                    }
                };
                if orientable {
                    e.1 += weight;
                } else {
                    e.2 += weight;
                }
            }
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
    for (id, o, no, first) in local {
        tally.add_counts(cache.canon[id as usize].clone(), o, no, domain, range, &first);
    }
}
