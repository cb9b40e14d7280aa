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
/// canonical labelling) to canonical forms, and from reduced star fibers
/// ([`super::reduced`]) to their evaluated classes. Most outer pairings of one star
/// give one of a few raw graphs, so canonical labelling runs rarely; many stars
/// share a reduced fiber, so their outer pairings are evaluated once.
#[derive(Default)]
pub struct KeyCache {
    ids: std::collections::HashMap<Box<[u8]>, u32, FxBuild>,
    /// [`crate::signature::fixed_order_key`] → index into `canon`, for every rotation
    /// and reversal of every graph canonicalised: a new raw key costs one labelling
    /// with its region order fixed, and the full form (`2m` labellings) runs once per
    /// class.
    by_fixed_order: std::collections::HashMap<Box<[u8]>, u32, FxBuild>,
    fixed_key: Vec<u8>,
    canon: Vec<RawSignature>,
    /// Reduced code → index into `evaluated`.
    fibers: std::collections::HashMap<Box<[u8]>, u32, FxBuild>,
    evaluated: Vec<Evaluated>,
    /// A star's fiber code as computed → index into `star_entries`: most DTP orbits
    /// repeat a star fiber exactly, and this skips even the reduction for them.
    stars: std::collections::HashMap<Box<[u8]>, u32, FxBuild>,
    /// Per star fiber: its reduced numbering and index into `evaluated`.
    star_entries: Vec<(Box<[u8]>, u32)>,
    /// Stars evaluated, and stars answered from the reduced-fiber memo.
    pub stats: MemoStats,
    coder: crate::fiber::coder::FiberCoder,
}

/// How often the reduced-fiber memo answered.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MemoStats {
    /// Stars whose outer pairings were enumerated.
    pub evaluated: u64,
    /// Stars answered from the memo.
    pub reused: u64,
}

impl KeyCache {
    /// Entries above which a map of the memo is dropped between slices, to bound memory.
    pub const LIMIT: usize = 1 << 21;

    /// Empties the parts of the memo that have grown past [`KeyCache::LIMIT`].
    /// Class ids index `canon`, and `evaluated` and `star_entries` hold class ids:
    /// the raw keys and the stars can go on their own, the rest only together.
    /// The classes themselves (`canon`, a few per class in `by_fixed_order`) are
    /// bounded by the catalogue's size and kept, so that no canonical form is
    /// computed twice.
    pub fn trim(&mut self) {
        if self.ids.len() > Self::LIMIT {
            self.ids.clear();
        }
        if self.stars.len() > Self::LIMIT || self.evaluated.len() > Self::LIMIT {
            self.stars.clear();
            self.star_entries.clear();
            self.fibers.clear();
            self.evaluated.clear();
        }
        if self.by_fixed_order.len() > 16 * Self::LIMIT {
            self.ids.clear();
            self.by_fixed_order.clear();
            self.canon.clear();
            self.stars.clear();
            self.star_entries.clear();
            self.fibers.clear();
            self.evaluated.clear();
        }
    }

    fn id(&mut self, key: &[u8]) -> u32 {
        if let Some(&id) = self.ids.get(key) {
            return id;
        }
        let raw = decode_key(key);
        crate::signature::fixed_order_key(&raw, &mut self.fixed_key);
        let id = match self.by_fixed_order.get(self.fixed_key.as_slice()) {
            Some(&id) => id,
            None => {
                let id = self.canon.len() as u32;
                let by_fixed_order = &mut self.by_fixed_order;
                let canonical = crate::signature::canonical_form_seeing_keys(&raw, |key| {
                    if !by_fixed_order.contains_key(key) {
                        by_fixed_order.insert(key.into(), id);
                    }
                });
                self.canon.push(canonical);
                id
            }
        };
        self.ids.insert(key.into(), id);
        id
    }
}

/// The classes of one star, unweighted: per class (id in the [`KeyCache`],
/// orientable pairings, non-orientable pairings, first pairing in lexicographic
/// order), and the pairings of a vertex without Jacobi edges.
#[derive(Clone, Debug, Default)]
pub struct Evaluated {
    classes: Vec<(u32, u64, u64, Vec<u8>)>,
    regular: RegularVertexStats,
}

/// Evaluates every outer pairing of `sf`.
fn evaluate(sf: &StarFiber, cache: &mut KeyCache) -> Evaluated {
    let mut ev = VertexEvaluator::new(sf);
    let mut out = Evaluated::default();
    let local = &mut out.classes;
    let regular = &mut out.regular;
    // Class id → position in `local`: a star of degree 9 can have thousands of
    // classes, too many for a linear scan per pairing.
    let mut slot: Vec<u32> = Vec::new();
    for_each_matching(sf.n_exits(), |o| {
        let orientable = ev.orientable(o);
        match ev.key(o) {
            Some(key) => {
                let id = cache.id(key) as usize;
                if slot.len() <= id {
                    slot.resize(id + 1, u32::MAX);
                }
                // Matchings come in lexicographic order: the first is the smallest.
                if slot[id] == u32::MAX {
                    slot[id] = local.len() as u32;
                    local.push((id as u32, 0, 0, o.to_vec()));
                }
                let e = &mut local[slot[id] as usize];
                if orientable {
                    e.1 += 1;
                } else {
                    e.2 += 1;
                }
            }
            None => {
                regular.configurations += 1;
                let cycles = crate::pairing::count_cycles(&sf.regular[0].inner, o) as usize
                    + sf.regular[0].circles.len();
                if cycles > 1 {
                    regular.multi_component += 1;
                }
            }
        }
    });
    cache.stats.evaluated += 1;
    out
}

/// Adds an evaluated star with weight `weight`; `pairing` maps a class's first
/// pairing to the star's exit numbering.
#[allow(clippy::too_many_arguments)]
fn add_evaluated(
    ev: &Evaluated,
    weight: u64,
    domain: &str,
    range: &str,
    tally: &mut Tally,
    regular: &mut RegularVertexStats,
    cache: &KeyCache,
    pairing: impl Fn(&[u8]) -> Vec<u8>,
) {
    regular.configurations += weight * ev.regular.configurations;
    regular.multi_component += weight * ev.regular.multi_component;
    for (id, o, no, first) in &ev.classes {
        tally.add_counts(cache.canon[*id as usize].clone(), o * weight, no * weight, domain, range, &pairing(first));
    }
}

/// Adds every outer pairing of `(L, DTP)` to `tally` with weight `weight` (the
/// DTP orbit size), memoising canonical forms in `cache`: the reference method,
/// which enumerates the outer pairings of every star.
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
    let ev = evaluate(sf, cache);
    add_evaluated(&ev, weight, domain, range, tally, regular, cache, |o| o.to_vec());
}

/// What one slice of the DTP orbits of a sphere contributed to the certificates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SliceCounts {
    /// DTP orbits visited.
    pub orbits: u64,
    /// Their orbit–stabiliser sum.
    pub weight: u64,
    /// Raw configurations: `Σ orbit size · (e − 1)!!`.
    pub raw: u64,
    /// Sector-rule and regular-ray violations of the star fibers.
    pub violations: u64,
    /// Stars whose [`crate::fiber::coder::FiberCoder`] code differed from the plain
    /// star fiber's (an internal error; always 0).
    pub coder_mismatches: u64,
}

/// Tallies the DTP orbits of `sphere` with word prefix `prefix`, evaluating the
/// outer pairings once per reduced star fiber ([`super::reduced`]).
///
/// The counts are the reference method's ([`tally_star`] per orbit): renumbering
/// the exits is a bijection on outer pairings that preserves classes and
/// orientability. A class's example is the first orbit of this slice (in
/// enumeration order) that has it, with the first pairing of the class in the
/// reduced numbering mapped back to the star's exits; across slices the smallest
/// `(domain, range, pairing)` wins as before. So examples are valid and
/// deterministic but need not be the reference method's.
#[allow(clippy::too_many_arguments)]
pub fn tally_slice_reduced(
    sphere: &crate::sphere::Sphere,
    shape: &crate::fiber::star::StarShape,
    group: &[Vec<u32>],
    prefix: &[u16],
    domain: &str,
    tally: &mut Tally,
    regular: &mut RegularVertexStats,
    cache: &mut KeyCache,
) -> SliceCounts {
    // Class ids index the cache, so it is trimmed between slices only.
    cache.trim();
    let n = sphere.n();
    let mut counts = SliceCounts::default();
    // Per star of the memo met in this slice: its weight, and the slice's first
    // orbit with it (in the order met, so first orbits come in enumeration order).
    let mut met: Vec<(u32, u64, String)> = Vec::new();
    // Star index → position in `met` (`usize::MAX`: not met yet); star indices are
    // dense, so a vector beats hashing on this per-orbit path.
    let mut slot_of_star: Vec<usize> = Vec::new();
    let mut code = Vec::new();
    let mut coder = std::mem::take(&mut cache.coder);
    crate::dtp::orbit::for_each_orbit_with_prefix(n, group, prefix, |rep, size| {
        counts.orbits += 1;
        counts.weight += size;
        let Some(coded) = coder.code(sphere, shape, rep, &mut code) else {
            // Too large for byte codes: evaluate this star on its own.
            let sf = StarFiber::with_shape(sphere, shape, rep);
            counts.raw += size * crate::pairing::matchings_count(sf.n_exits());
            counts.violations += (sf.regular_ray_violations + sf.sector_violations) as u64;
            let ev = evaluate(&sf, cache);
            add_evaluated(&ev, size, domain, &rep.to_string(), tally, regular, cache, |o| o.to_vec());
            return;
        };
        counts.raw += size * crate::pairing::matchings_count(coded.exits);
        counts.violations += coded.violations as u64;
        let star = match cache.stars.get(code.as_slice()) {
            Some(&star) => {
                cache.stats.reused += 1;
                star
            }
            None => {
                // A new star fiber: build it the plain way and check the coder.
                let sf = StarFiber::with_shape(sphere, shape, rep);
                let mut plain = Vec::new();
                let same = super::reduced::code_of(&sf, &mut plain).is_some()
                    && plain == code
                    && (sf.regular_ray_violations + sf.sector_violations) == coded.violations;
                if !same {
                    counts.coder_mismatches += 1;
                }
                // Renumberings keep every count, so the reduced code fits whenever the
                // star's own did; evaluate the star directly if it ever does not.
                let Some(red) = super::reduced::reduce(&sf) else {
                    let ev = evaluate(&sf, cache);
                    add_evaluated(&ev, size, domain, &rep.to_string(), tally, regular, cache, |o| o.to_vec());
                    return;
                };
                let idx = match cache.fibers.get(&red.code) {
                    Some(&idx) => idx,
                    None => {
                        let ev = evaluate(&red.fiber, cache);
                        cache.evaluated.push(ev);
                        let idx = (cache.evaluated.len() - 1) as u32;
                        cache.fibers.insert(red.code.clone(), idx);
                        idx
                    }
                };
                cache.star_entries.push((red.order.into(), idx));
                let star = (cache.star_entries.len() - 1) as u32;
                cache.stars.insert(code.as_slice().into(), star);
                star
            }
        };
        if slot_of_star.len() <= star as usize {
            slot_of_star.resize(cache.star_entries.len(), usize::MAX);
        }
        match slot_of_star[star as usize] {
            usize::MAX => {
                slot_of_star[star as usize] = met.len();
                met.push((star, size, rep.to_string()));
            }
            slot => met[slot].1 += size,
        }
    });
    cache.coder = coder;
    // Expand the stars into classes; a class's example is the first orbit that has it.
    type Local = (u64, u64, Option<(String, Vec<u8>)>);
    let mut local: std::collections::HashMap<u32, Local, FxBuild> = Default::default();
    let mut order_of_ids = Vec::new();
    for (star, weight, first_rep) in met {
        let (order, idx) = &cache.star_entries[star as usize];
        let ev = &cache.evaluated[*idx as usize];
        regular.configurations += weight * ev.regular.configurations;
        regular.multi_component += weight * ev.regular.multi_component;
        for (id, o, no, first) in &ev.classes {
            let e = local.entry(*id).or_insert_with(|| {
                order_of_ids.push(*id);
                (0, 0, None)
            });
            e.0 += o * weight;
            e.1 += no * weight;
            if e.2.is_none() {
                e.2 = Some((first_rep.clone(), super::reduced::pairing_on_star(order, first)));
            }
        }
    }
    for id in order_of_ids {
        let (o, no, example) = local.remove(&id).expect("listed when inserted");
        let (range, pairing) = example.expect("set with the first count");
        tally.add_counts(cache.canon[id as usize].clone(), o, no, domain, &range, &pairing);
    }
    counts
}
