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
//! twins (nodes with equal arc lists) are branched on once.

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

fn canonical_with(sig: &RawSignature, marked: bool) -> RawSignature {
    let m = sig.m();
    let mut best: Option<RawSignature> = None;
    let rev = sig.reversed();
    for base in [sig, &rev] {
        for s in 0..m {
            let c = canonical_fixed(&base.rotated(s), marked);
            if best.as_ref().is_none_or(|b| c < *b) {
                best = Some(c);
            }
        }
    }
    best.expect("at least one region")
}

/// An arc of the multigraph: (label = regular region, other endpoint, outgoing?).
type Adj = Vec<Vec<(u32, u32, bool)>>;

/// Canonical form under permutations within regions only; with `marked`, each
/// region's singular node is coloured apart from the others.
fn canonical_fixed(sig: &RawSignature, marked: bool) -> RawSignature {
    let m = sig.m();
    let mut offset = vec![0u32; m + 1];
    for i in 0..m {
        offset[i + 1] = offset[i] + sig.jacobi[i].nodes;
    }
    let nv = offset[m] as usize;
    // Colour 2i for the singular node of J_i, 2i + 1 for its other nodes.
    let colour: Vec<u32> = (0..m)
        .flat_map(|i| {
            let j = &sig.jacobi[i];
            (0..j.nodes).map(move |x| 2 * i as u32 + u32::from(!(marked && x == j.singular)))
        })
        .collect();
    let region = |v: usize| colour[v] as usize / 2;
    let mut arcs: Vec<(u32, u32, u32)> = Vec::new();
    for (i, r) in sig.regular.iter().enumerate() {
        let prev = (i + m - 1) % m;
        for x in 0..r.left.len() {
            arcs.push((i as u32, offset[prev] + r.left[x], offset[i] + r.right[x]));
        }
    }
    let mut adj: Adj = vec![Vec::new(); nv];
    for &(l, u, v) in &arcs {
        adj[u as usize].push((l, v, true));
        adj[v as usize].push((l, u, false));
    }
    // Connected components.
    let mut comp = vec![u32::MAX; nv];
    let mut comps: Vec<Vec<u32>> = Vec::new();
    for s in 0..nv {
        if comp[s] != u32::MAX {
            continue;
        }
        let id = comps.len() as u32;
        let mut members = vec![s as u32];
        comp[s] = id;
        let mut k = 0;
        while k < members.len() {
            let u = members[k] as usize;
            for &(_, w, _) in &adj[u] {
                if comp[w as usize] == u32::MAX {
                    comp[w as usize] = id;
                    members.push(w);
                }
            }
            k += 1;
        }
        comps.push(members);
    }
    // Canonical labelling of each component: (certificate, members in canonical order).
    let mut labelled: Vec<(Vec<u32>, Vec<u32>)> =
        comps.iter().map(|members| label_component(members, &colour, &adj)).collect();
    labelled.sort();
    // New names per region, in order of component rank then canonical position.
    let mut next = vec![0u32; m];
    let mut new_name = vec![0u32; nv];
    for (_, order) in &labelled {
        for &v in order {
            let i = region(v as usize);
            new_name[v as usize] = next[i];
            next[i] += 1;
        }
    }
    // Unmarked, the field is zeroed here, before candidates are compared: a name
    // that means nothing must not decide between rotations.
    let jacobi = (0..m)
        .map(|i| {
            let j = &sig.jacobi[i];
            let singular = if marked { new_name[(offset[i] + j.singular) as usize] } else { 0 };
            JacobiRegion { singular, ..j.clone() }
        })
        .collect();
    let regular = (0..m)
        .map(|i| {
            let prev = (i + m - 1) % m;
            let r = &sig.regular[i];
            let mut nodes: Vec<(u32, u32)> = (0..r.left.len())
                .map(|x| {
                    (
                        new_name[(offset[prev] + r.left[x]) as usize],
                        new_name[(offset[i] + r.right[x]) as usize],
                    )
                })
                .collect();
            nodes.sort_unstable();
            RegularRegion { left: nodes.iter().map(|p| p.0).collect(), right: nodes.iter().map(|p| p.1).collect() }
        })
        .collect();
    RawSignature { regular, jacobi }
}

/// Individualisation–refinement on one component; returns the minimum certificate
/// and the component's vertices in the order of that leaf.
fn label_component(members: &[u32], colour: &[u32], adj: &Adj) -> (Vec<u32>, Vec<u32>) {
    let k = members.len();
    let local: std::collections::HashMap<u32, u32> =
        members.iter().enumerate().map(|(i, &v)| (v, i as u32)).collect();
    let ladj: Vec<Vec<(u32, u32, bool)>> = members
        .iter()
        .map(|&v| adj[v as usize].iter().map(|&(l, w, out)| (l, local[&w], out)).collect())
        .collect();
    let init: Vec<u32> = members.iter().map(|&v| colour[v as usize]).collect();
    let mut best: Option<(Vec<u32>, Vec<u32>)> = None;
    search(rank(&init), &ladj, &init, &mut best);
    let (cert, order) = best.expect("a component has a leaf");
    debug_assert_eq!(order.len(), k);
    (cert, order.iter().map(|&i| members[i as usize]).collect())
}

/// Replaces values by their rank among the distinct values (order preserving).
fn rank(keys: &[u32]) -> Vec<u32> {
    let mut d: Vec<u32> = keys.to_vec();
    d.sort_unstable();
    d.dedup();
    keys.iter().map(|k| d.binary_search(k).expect("present") as u32).collect()
}

/// A vertex's refinement signature: its colour and the sorted (label, direction,
/// neighbour colour) of its arcs.
type VertexSig = (u32, Vec<(u32, bool, u32)>);

/// Equitable refinement: split colour classes by the multiset of (arc label,
/// direction, neighbour colour) until stable. Colours stay ordered by their
/// previous colour, so refinement is isomorphism-invariant.
fn refine(mut col: Vec<u32>, adj: &[Vec<(u32, u32, bool)>]) -> Vec<u32> {
    let n = col.len();
    let mut classes = col.iter().collect::<std::collections::BTreeSet<_>>().len();
    loop {
        let sigs: Vec<VertexSig> = (0..n)
            .map(|v| {
                let mut s: Vec<(u32, bool, u32)> = adj[v].iter().map(|&(l, w, out)| (l, out, col[w as usize])).collect();
                s.sort_unstable();
                (col[v], s)
            })
            .collect();
        let mut d: Vec<&VertexSig> = sigs.iter().collect();
        d.sort();
        d.dedup();
        let new: Vec<u32> = sigs.iter().map(|s| d.binary_search(&s).expect("present") as u32).collect();
        let nc = d.len();
        col = new;
        if nc == classes {
            return col;
        }
        classes = nc;
    }
}

fn search(col: Vec<u32>, adj: &[Vec<(u32, u32, bool)>], init: &[u32], best: &mut Option<(Vec<u32>, Vec<u32>)>) {
    let col = refine(col, adj);
    let n = col.len();
    // First non-singleton cell (smallest colour).
    let mut count = vec![0u32; n];
    for &c in &col {
        count[c as usize] += 1;
    }
    let target = (0..n as u32).find(|&c| count[c as usize] > 1);
    match target {
        None => {
            // Discrete: position = colour.
            let mut order = vec![0u32; n];
            for (v, &c) in col.iter().enumerate() {
                order[c as usize] = v as u32;
            }
            let cert = certificate(&order, &col, adj, init);
            if best.as_ref().is_none_or(|b| cert < b.0) {
                *best = Some((cert, order));
            }
        }
        Some(c) => {
            // Twins (equal arc lists) are swapped by an automorphism that fixes
            // everything else, so their subtrees hold the same certificates: branch
            // on one of each. Parallel arcs make twins common (every node of a sheet
            // bundle between two Jacobi nodes), and without this the tree grows as
            // the factorial of the bundle.
            let mut branched: Vec<Vec<(u32, u32, bool)>> = Vec::new();
            for v in 0..n {
                if col[v] != c {
                    continue;
                }
                let mut arcs = adj[v].clone();
                arcs.sort_unstable();
                if branched.contains(&arcs) {
                    continue;
                }
                branched.push(arcs);
                let split: Vec<u32> = col
                    .iter()
                    .enumerate()
                    .map(|(w, &x)| 2 * x + u32::from(x == c && w != v))
                    .collect();
                search(rank(&split), adj, init, best);
            }
        }
    }
}

/// Certificate of a discrete labelling: the colours in order, then the sorted
/// arcs `(label, from, to)` in the new names.
fn certificate(order: &[u32], pos: &[u32], adj: &[Vec<(u32, u32, bool)>], init: &[u32]) -> Vec<u32> {
    let mut cert: Vec<u32> = vec![order.len() as u32];
    cert.extend(order.iter().map(|&v| init[v as usize]));
    let mut arcs: Vec<(u32, u32, u32)> = Vec::new();
    for (v, list) in adj.iter().enumerate() {
        for &(l, w, out) in list {
            if out {
                arcs.push((l, pos[v], pos[w as usize]));
            }
        }
    }
    arcs.sort_unstable();
    for (l, a, b) in arcs {
        cert.extend([l, a, b]);
    }
    cert
}
