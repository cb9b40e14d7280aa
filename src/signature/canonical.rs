//! Canonical labelling of signature graphs by colour refinement and
//! individualisation (the method of nauty/bliss, specialised to signature graphs).
//!
//! With the region order fixed, a signature graph is a vertex-coloured directed
//! multigraph: its vertices are the Jacobi nodes (coloured by region, and the
//! singular node of each region by a colour of its own, THEORY §4.5), and every
//! regular node of `R_i` is an arc labelled `i` from its left partner in `J_{i-1}`
//! to its right partner in `J_i`. We canonically label each connected component by
//! individualisation–refinement (the minimum certificate over the leaves of the
//! search tree), sort the components by certificate (so identical components cost
//! nothing extra), and take the minimum over the `2m` rotations and reversals of
//! the region cycle.
//!
//! Complexity: O(m · (N + A) log N) per refinement for N nodes and A arcs; the
//! search tree is small in practice because components are split off first and
//! twins (nodes with equal arc lists) are branched on once. On the published
//! catalogue's graphs refinement alone makes a component discrete in all but a few
//! cases, so the cost is the `2m` candidates' refinements; they run on buffers kept
//! per thread, and candidates are compared as flat encodings of the graph
//! (`Workspace::encode`) in the order of `RawSignature`'s derived `Ord`. Every
//! published form is reproduced (`tests/signature_canonical.rs`).

use super::{JacobiRegion, RawSignature, RegularRegion};

/// Canonical form of `sig` under rotation, reversal and permutations within regions.
pub fn canonical_form(sig: &RawSignature) -> RawSignature {
    canonical_with(sig, true)
}

/// The canonical form with the singular marks ignored, every `singular` set to 0:
/// the form of catalogue schema 1, which predates the mark. Two graphs of one
/// schema-1 class have the same unmarked form; used to map schema-1 ids to
/// schema-2 ids.
pub fn unmarked_canonical_form(sig: &RawSignature) -> RawSignature {
    let mut s = sig.clone();
    for j in &mut s.jacobi {
        j.singular = 0;
    }
    canonical_with(&s, false)
}

/// Writes into `out` the graph with its region order kept and its nodes renamed
/// canonically within regions: one of the `2m` candidates of [`canonical_form`],
/// flattened (`m`, then [`Workspace::encode`]'s encoding, which is faithful: the
/// graph can be read back from it), each number in LEB128 (one byte below 128, as
/// nearly all are: the memos hold millions of keys). Two graphs get equal keys
/// exactly when a permutation of the nodes within each region maps one onto the
/// other.
pub fn fixed_order_key(sig: &RawSignature, out: &mut Vec<u8>) {
    WORKSPACE.with(|ws| {
        let mut ws = ws.borrow_mut();
        ws.load(sig, false, 0, true);
        ws.label();
        ws.encode(true);
        write_key(sig.m(), &ws.enc, out);
    })
}

/// [`canonical_form`], also giving `seen` the [`fixed_order_key`] of each of the
/// `2m` rotations and reversals of `sig` — the candidates the form is the minimum
/// of. A memo keyed by fixed-order keys that records all of them runs the full form
/// once per class: every other graph of the class has one of these keys.
pub fn canonical_form_seeing_keys(sig: &RawSignature, mut seen: impl FnMut(&[u8])) -> RawSignature {
    let mut key = Vec::new();
    let m = sig.m();
    WORKSPACE.with(|ws| {
        ws.borrow_mut().canonical_seeing(sig, true, |enc| {
            write_key(m, enc, &mut key);
            seen(&key);
        })
    })
}

/// `m` and the encoding, each number in LEB128.
fn write_key(m: usize, enc: &[u32], out: &mut Vec<u8>) {
    out.clear();
    for mut x in std::iter::once(m as u32).chain(enc.iter().copied()) {
        while x >= 0x80 {
            out.push((x as u8 & 0x7f) | 0x80);
            x >>= 7;
        }
        out.push(x as u8);
    }
}

fn canonical_with(sig: &RawSignature, marked: bool) -> RawSignature {
    WORKSPACE.with(|ws| ws.borrow_mut().canonical(sig, marked))
}

thread_local! {
    /// Buffers reused from call to call: the enumeration and the catalogue's
    /// transitions canonicalise millions of small graphs, and allocation was most
    /// of their cost.
    static WORKSPACE: std::cell::RefCell<Workspace> = std::cell::RefCell::new(Workspace::default());
}

/// An arc seen from one endpoint: (label = regular region, other endpoint, outgoing?).
type Arc = (u32, u32, bool);

/// Adjacency lists in one buffer: the arcs of vertex `v` are `arcs[start[v]..start[v + 1]]`.
#[derive(Default)]
struct Csr {
    start: Vec<usize>,
    arcs: Vec<Arc>,
}

impl Csr {
    fn of(&self, v: usize) -> &[Arc] {
        &self.arcs[self.start[v]..self.start[v + 1]]
    }
    fn len(&self) -> usize {
        self.start.len() - 1
    }
}

/// The scratch of one canonical form.
#[derive(Default)]
struct Workspace {
    // The candidate graph: `sig` reversed or not and rotated, region by region.
    offset: Vec<u32>,
    colour: Vec<u32>,
    /// Per region: (label, nodes, singular) and the range of its regular nodes.
    jac: Vec<(u8, u32, u32)>,
    reg_start: Vec<usize>,
    left: Vec<u32>,
    right: Vec<u32>,
    adj: Csr,
    degree: Vec<usize>,
    // Components and their labellings.
    comp: Vec<u32>,
    members: Vec<u32>,
    comp_start: Vec<usize>,
    labels: Vec<Labelled>,
    by_rank: Vec<usize>,
    local: Vec<u32>,
    new_name: Vec<u32>,
    next: Vec<u32>,
    pairs: Vec<(u32, u32)>,
    // The search on one component.
    search: Search,
    // Candidate encodings (see `encode`).
    enc: Vec<u32>,
    best: Vec<u32>,
}

/// A component's minimum certificate and its vertices (global ids) in that leaf's order.
#[derive(Default)]
struct Labelled {
    cert: Vec<u32>,
    order: Vec<u32>,
}

impl Workspace {
    /// The minimum, over the `2m` rotations and reversals, of the canonical form
    /// with the region order fixed ([`Workspace::label`]).
    fn canonical(&mut self, sig: &RawSignature, marked: bool) -> RawSignature {
        self.canonical_seeing(sig, marked, |_| ())
    }

    /// [`Workspace::canonical`], showing each candidate's encoding to `seen` first.
    fn canonical_seeing(&mut self, sig: &RawSignature, marked: bool, mut seen: impl FnMut(&[u32])) -> RawSignature {
        let m = sig.m();
        let mut have = false;
        for rev in [false, true] {
            for s in 0..m {
                self.load(sig, rev, s, marked);
                self.label();
                self.encode(marked);
                seen(&self.enc);
                if !have || self.enc < self.best {
                    std::mem::swap(&mut self.enc, &mut self.best);
                    have = true;
                }
            }
        }
        assert!(have, "at least one region");
        decode(&self.best, m)
    }

    /// Loads `sig` reversed (when `rev`: `R'_i = R_{-i}` with left and right
    /// swapped, `J'_i = J_{-i-1}`) and then rotated by `s` (`R_i` becomes `R_{i-s}`),
    /// as [`RawSignature::reversed`] and [`RawSignature::rotated`] define them.
    fn load(&mut self, sig: &RawSignature, rev: bool, s: usize, marked: bool) {
        let m = sig.m();
        self.jac.clear();
        self.reg_start.clear();
        self.left.clear();
        self.right.clear();
        for i in 0..m {
            let t = (i + s) % m;
            let (r, j) = if rev { (&sig.regular[(m - t) % m], &sig.jacobi[(2 * m - t - 1) % m]) } else { (&sig.regular[t], &sig.jacobi[t]) };
            let (l, rt) = if rev { (&r.right, &r.left) } else { (&r.left, &r.right) };
            self.jac.push((j.label, j.nodes, j.singular));
            self.reg_start.push(self.left.len());
            self.left.extend_from_slice(l);
            self.right.extend_from_slice(rt);
        }
        self.reg_start.push(self.left.len());
        self.offset.clear();
        self.offset.push(0);
        for i in 0..m {
            self.offset.push(self.offset[i] + self.jac[i].1);
        }
        let nv = self.offset[m] as usize;
        // Colour 2i for the singular node of J_i, 2i + 1 for its other nodes.
        self.colour.clear();
        for (i, &(_, nodes, singular)) in self.jac.iter().enumerate() {
            self.colour.extend((0..nodes).map(|x| 2 * i as u32 + u32::from(!(marked && x == singular))));
        }
        // Every regular node of R_i is an arc labelled i from its left partner in
        // J_{i-1} to its right partner in J_i; lists keep the order of the arcs.
        self.degree.clear();
        self.degree.resize(nv + 1, 0);
        for i in 0..m {
            let prev = (i + m - 1) % m;
            for x in self.reg_start[i]..self.reg_start[i + 1] {
                self.degree[(self.offset[prev] + self.left[x]) as usize] += 1;
                self.degree[(self.offset[i] + self.right[x]) as usize] += 1;
            }
        }
        self.adj.start.clear();
        self.adj.start.push(0);
        for v in 0..nv {
            let at = self.adj.start[v] + self.degree[v];
            self.adj.start.push(at);
        }
        self.adj.arcs.clear();
        self.adj.arcs.resize(self.adj.start[nv], (0, 0, false));
        let mut fill: Vec<usize> = std::mem::take(&mut self.degree);
        fill.clear();
        fill.extend_from_slice(&self.adj.start[..nv]);
        for i in 0..m {
            let prev = (i + m - 1) % m;
            for x in self.reg_start[i]..self.reg_start[i + 1] {
                let (u, v) = (self.offset[prev] + self.left[x], self.offset[i] + self.right[x]);
                self.adj.arcs[fill[u as usize]] = (i as u32, v, true);
                fill[u as usize] += 1;
                self.adj.arcs[fill[v as usize]] = (i as u32, u, false);
                fill[v as usize] += 1;
            }
        }
        self.degree = fill;
    }

    /// Canonical names within regions for the loaded graph: label every connected
    /// component by individualisation–refinement, sort the components by
    /// certificate, and name each region's nodes in order of component rank, then
    /// canonical position.
    fn label(&mut self) {
        let nv = self.colour.len();
        self.comp.clear();
        self.comp.resize(nv, u32::MAX);
        self.members.clear();
        self.comp_start.clear();
        for s in 0..nv {
            if self.comp[s] != u32::MAX {
                continue;
            }
            let id = self.comp_start.len() as u32;
            self.comp_start.push(self.members.len());
            self.comp[s] = id;
            self.members.push(s as u32);
            let mut k = self.comp_start[id as usize];
            while k < self.members.len() {
                let u = self.members[k] as usize;
                for &(_, w, _) in self.adj.of(u) {
                    if self.comp[w as usize] == u32::MAX {
                        self.comp[w as usize] = id;
                        self.members.push(w);
                    }
                }
                k += 1;
            }
        }
        self.comp_start.push(self.members.len());
        let nc = self.comp_start.len() - 1;
        while self.labels.len() < nc {
            self.labels.push(Labelled::default());
        }
        self.local.resize(nv, 0);
        for c in 0..nc {
            let members = &self.members[self.comp_start[c]..self.comp_start[c + 1]];
            self.search.label_component(members, &self.colour, &self.adj, &mut self.local, &mut self.labels[c]);
        }
        self.by_rank.clear();
        self.by_rank.extend(0..nc);
        let labels = &self.labels;
        self.by_rank.sort_by(|&a, &b| {
            (&labels[a].cert, &labels[a].order).cmp(&(&labels[b].cert, &labels[b].order))
        });
        let m = self.jac.len();
        self.next.clear();
        self.next.resize(m, 0);
        self.new_name.resize(nv, 0);
        for &c in &self.by_rank {
            for &v in &self.labels[c].order {
                let i = (self.colour[v as usize] / 2) as usize;
                self.new_name[v as usize] = self.next[i];
                self.next[i] += 1;
            }
        }
    }

    /// Writes the renamed graph into `enc` so that comparing encodings compares
    /// the graphs as `RawSignature`'s derived order does: per regular region its
    /// sorted nodes' left names then right names (each name as `x + 1`, each list
    /// closed by 0, so that a proper prefix sorts first), then per Jacobi region
    /// label, nodes and singular node (0 unmarked: a name that means nothing must
    /// not decide between rotations). All candidates have the same `m`.
    fn encode(&mut self, marked: bool) {
        let m = self.jac.len();
        self.enc.clear();
        for i in 0..m {
            let prev = (i + m - 1) % m;
            self.pairs.clear();
            for x in self.reg_start[i]..self.reg_start[i + 1] {
                self.pairs.push((
                    self.new_name[(self.offset[prev] + self.left[x]) as usize],
                    self.new_name[(self.offset[i] + self.right[x]) as usize],
                ));
            }
            self.pairs.sort_unstable();
            self.enc.extend(self.pairs.iter().map(|p| p.0 + 1));
            self.enc.push(0);
            self.enc.extend(self.pairs.iter().map(|p| p.1 + 1));
            self.enc.push(0);
        }
        for i in 0..m {
            let (label, nodes, singular) = self.jac[i];
            let s = if marked { self.new_name[(self.offset[i] + singular) as usize] } else { 0 };
            self.enc.extend([u32::from(label), nodes, s]);
        }
    }
}

/// The graph of an encoding written by [`Workspace::encode`].
fn decode(enc: &[u32], m: usize) -> RawSignature {
    let mut at = 0;
    let list = |at: &mut usize| {
        let from = *at;
        while enc[*at] != 0 {
            *at += 1;
        }
        *at += 1;
        enc[from..*at - 1].iter().map(|&x| x - 1).collect::<Vec<u32>>()
    };
    let regular = (0..m).map(|_| RegularRegion { left: list(&mut at), right: list(&mut at) }).collect();
    let jacobi = enc[at..]
        .chunks(3)
        .map(|c| JacobiRegion { label: c[0] as u8, nodes: c[1], singular: c[2] })
        .collect();
    RawSignature { regular, jacobi }
}

/// Individualisation–refinement on one component, with its scratch.
#[derive(Default)]
struct Search {
    ladj: Csr,
    /// Each vertex's arcs sorted, to recognise twins.
    sorted: Csr,
    init: Vec<u32>,
    refiner: Refiner,
    /// Colourings along the current branch, one per depth.
    pool: Vec<Vec<u32>>,
    /// Per depth, the vertices branched on (one per set of twins).
    branched: Vec<Vec<usize>>,
    count: Vec<u32>,
    order: Vec<u32>,
    cert: Vec<u32>,
    arcs: Vec<(u32, u32, u32)>,
    best: Labelled,
    have: bool,
}

impl Search {
    /// Labels the component `members`: its minimum certificate over the leaves of
    /// the search tree, and its vertices in that leaf's order, into `out`.
    fn label_component(&mut self, members: &[u32], colour: &[u32], adj: &Csr, local: &mut [u32], out: &mut Labelled) {
        for (i, &v) in members.iter().enumerate() {
            local[v as usize] = i as u32;
        }
        self.ladj.start.clear();
        self.ladj.arcs.clear();
        self.ladj.start.push(0);
        for &v in members {
            self.ladj.arcs.extend(adj.of(v as usize).iter().map(|&(l, w, out)| (l, local[w as usize], out)));
            self.ladj.start.push(self.ladj.arcs.len());
        }
        self.init.clear();
        self.init.extend(members.iter().map(|&v| colour[v as usize]));
        let mut col = self.pool.pop().unwrap_or_default();
        rank_into(&self.init, &mut col, &mut self.count);
        self.have = false;
        // A component whose colours already tell its vertices apart (one node per
        // region, or the singular node alone) is labelled by them: refinement cannot
        // split a discrete colouring, so this is the search's only leaf.
        if is_discrete(&col, &mut self.count) {
            self.leaf(&col);
            self.pool.push(col);
        } else {
            self.sorted.start.clone_from(&self.ladj.start);
            self.sorted.arcs.clone_from(&self.ladj.arcs);
            for v in 0..self.sorted.len() {
                let (a, b) = (self.sorted.start[v], self.sorted.start[v + 1]);
                self.sorted.arcs[a..b].sort_unstable();
            }
            self.search(col);
        }
        out.cert.clone_from(&self.best.cert);
        out.order.clear();
        out.order.extend(self.best.order.iter().map(|&i| members[i as usize]));
    }

    fn search(&mut self, mut col: Vec<u32>) {
        refine(&mut col, &self.ladj, &mut self.refiner);
        let n = col.len();
        // First non-singleton cell (smallest colour).
        self.count.clear();
        self.count.resize(n, 0);
        for &c in &col {
            self.count[c as usize] += 1;
        }
        let Some(c) = (0..n as u32).find(|&c| self.count[c as usize] > 1) else {
            self.leaf(&col);
            self.pool.push(col);
            return;
        };
        // Twins (equal arc lists) are swapped by an automorphism that fixes
        // everything else, so their subtrees hold the same certificates: branch on
        // one of each. Parallel arcs make twins common, and without this the tree
        // grows as the factorial of a bundle of them.
        let mut branched = self.branched.pop().unwrap_or_default();
        branched.clear();
        for v in 0..n {
            if col[v] != c || branched.iter().any(|&u| self.sorted.of(u) == self.sorted.of(v)) {
                continue;
            }
            branched.push(v);
            let mut split = self.pool.pop().unwrap_or_default();
            split.clear();
            split.extend(col.iter().enumerate().map(|(w, &x)| 2 * x + u32::from(x == c && w != v)));
            let mut child = self.pool.pop().unwrap_or_default();
            rank_into(&split, &mut child, &mut self.count);
            self.pool.push(split);
            self.search(child);
        }
        self.branched.push(branched);
        self.pool.push(col);
    }

    /// A discrete colouring: position = colour. Keeps it if its certificate — the
    /// colours in order, then the sorted arcs `(label, from, to)` in the new names —
    /// is the smallest so far.
    fn leaf(&mut self, col: &[u32]) {
        let n = col.len();
        self.order.clear();
        self.order.resize(n, 0);
        for (v, &c) in col.iter().enumerate() {
            self.order[c as usize] = v as u32;
        }
        self.cert.clear();
        self.cert.push(n as u32);
        self.cert.extend(self.order.iter().map(|&v| self.init[v as usize]));
        self.arcs.clear();
        for v in 0..n {
            for &(l, w, out) in self.ladj.of(v) {
                if out {
                    self.arcs.push((l, col[v], col[w as usize]));
                }
            }
        }
        self.arcs.sort_unstable();
        for &(l, a, b) in &self.arcs {
            self.cert.extend([l, a, b]);
        }
        if !self.have || self.cert < self.best.cert {
            std::mem::swap(&mut self.cert, &mut self.best.cert);
            self.best.order.clone_from(&self.order);
            self.have = true;
        }
    }
}

/// Whether every colour of a ranked colouring is used once.
fn is_discrete(col: &[u32], seen: &mut Vec<u32>) -> bool {
    seen.clear();
    seen.resize(col.len(), 0);
    col.iter().all(|&c| std::mem::replace(&mut seen[c as usize], 1) == 0)
}

/// Writes into `out` the rank of each key among the distinct keys (order preserving).
fn rank_into(keys: &[u32], out: &mut Vec<u32>, d: &mut Vec<u32>) {
    d.clear();
    d.extend_from_slice(keys);
    d.sort_unstable();
    d.dedup();
    out.clear();
    out.extend(keys.iter().map(|k| d.binary_search(k).expect("present") as u32));
}

/// Scratch of [`refine`]: every vertex's refinement signature — its colour and
/// the sorted (arc label, direction, neighbour colour) of its arcs — in one buffer.
#[derive(Default)]
struct Refiner {
    flat: Vec<(u32, bool, u32)>,
    start: Vec<usize>,
    by_sig: Vec<u32>,
    new: Vec<u32>,
}

/// Equitable refinement, in place: split colour classes by the multiset of (arc
/// label, direction, neighbour colour) until stable. The new colour of `v` is the
/// rank of `(col[v], its sorted arc list)` among all vertices' (compared
/// lexicographically), so colours stay ordered by their previous colour and
/// refinement is isomorphism-invariant.
fn refine(col: &mut Vec<u32>, adj: &Csr, r: &mut Refiner) {
    let n = col.len();
    let mut classes = {
        r.new.clear();
        r.new.extend_from_slice(col);
        r.new.sort_unstable();
        r.new.dedup();
        r.new.len()
    };
    loop {
        r.flat.clear();
        r.start.clear();
        for v in 0..n {
            r.start.push(r.flat.len());
            let from = r.flat.len();
            r.flat.extend(adj.of(v).iter().map(|&(l, w, out)| (l, out, col[w as usize])));
            r.flat[from..].sort_unstable();
        }
        r.start.push(r.flat.len());
        let (flat, start) = (&r.flat, &r.start);
        let sig = |v: usize| (col[v], &flat[start[v]..start[v + 1]]);
        r.by_sig.clear();
        r.by_sig.extend(0..n as u32);
        r.by_sig.sort_unstable_by(|&a, &b| sig(a as usize).cmp(&sig(b as usize)));
        r.new.clear();
        r.new.resize(n, 0);
        let mut nc = 0u32;
        for i in 0..n {
            let v = r.by_sig[i] as usize;
            if i > 0 && sig(r.by_sig[i - 1] as usize) != sig(v) {
                nc += 1;
            }
            r.new[v] = nc;
        }
        let nc = nc as usize + usize::from(n > 0);
        std::mem::swap(col, &mut r.new);
        if nc == classes {
            return;
        }
        classes = nc;
    }
}
