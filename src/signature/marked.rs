//! Signature graphs whose nodes record *circle* or *arc* (meshes with boundary;
//! THEORY §9.1; proofs/boundary.md, Decided (a)).
//!
//! On a mesh with boundary a fiber component near an interior singular simplex is
//! either a circle or an arc with its ends on `∂M`; a node of the signature graph
//! records which (`true` = arc). Two marked graphs are equivalent when an
//! equivalence of the unmarked graphs (rotation by whole `R–J` steps, reversal,
//! permutations inside regions) maps arcs to arcs.
//!
//! The canonical form does not reuse [`super::canonical_form`], which knows no
//! marks; it relies on the passing-node rule (THEORY §4.5, checked by
//! [`RawSignature::check_passing_nodes`]): every node that is not the singular node
//! of its Jacobi region has exactly one partner on each side. Then, removing the
//! singular nodes, every other node lies on exactly one *chain* (a path from the
//! singular node of some `J_j` rightwards through regular and passing nodes to the
//! singular node of some `J_l`) or one *loop* (passing nodes only, round the whole
//! walk). A chain is one fiber component followed across the Jacobi directions it
//! passes unchanged, so all its nodes carry the same mark (checked). Since each
//! Jacobi region has one singular node, the graph is determined up to
//! permutations inside regions by the Jacobi labels, the singular nodes' marks and
//! the multiset of chains `(start j, length, mark)` and loops `(length, mark)`:
//! that multiset, minimised over the `2m` rotations and reversals, is a complete
//! invariant, and [`MarkedSignature::canonical`] rebuilds one representative from it.

use super::{JacobiRegion, RawSignature, RegularRegion};

/// A signature graph with a circle/arc mark on every node.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MarkedSignature {
    /// The graph without marks.
    pub graph: RawSignature,
    /// Per regular region `R_i`, per node: whether its component is an arc.
    pub regular_arcs: Vec<Vec<bool>>,
    /// Per Jacobi region `J_i`, per node: whether its component is an arc.
    pub jacobi_arcs: Vec<Vec<bool>>,
}

/// The invariant of one orientation of the walk (see the module comment).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Key {
    /// Per Jacobi region: label and whether its singular node is an arc.
    jacobi: Vec<(u8, bool)>,
    /// Chains as `(start region j, regular nodes on it, arc)`, sorted.
    chains: Vec<(usize, usize, bool)>,
    /// Loops as `(regular nodes on it, arc)`, sorted.
    loops: Vec<(usize, bool)>,
}

impl MarkedSignature {
    /// A graph all of whose nodes are circles (a closed mesh's neighbourhood).
    pub fn circles(graph: RawSignature) -> MarkedSignature {
        let regular_arcs = graph.regular.iter().map(|r| vec![false; r.left.len()]).collect();
        let jacobi_arcs = graph.jacobi.iter().map(|j| vec![false; j.nodes as usize]).collect();
        MarkedSignature { graph, regular_arcs, jacobi_arcs }
    }

    /// Whether some node is an arc: the neighbourhood touches the boundary.
    pub fn has_arcs(&self) -> bool {
        self.regular_arcs.iter().chain(&self.jacobi_arcs).flatten().any(|&a| a)
    }

    /// Number of arcs and of circles in regular region `R_i`.
    pub fn arcs_and_circles(&self, i: usize) -> (usize, usize) {
        let arcs = self.regular_arcs[i].iter().filter(|&&a| a).count();
        (arcs, self.regular_arcs[i].len() - arcs)
    }

    /// Checks the graph's invariants, the passing-node rule, the shape of the marks,
    /// and that every chain and loop carries one mark (a component passing a Jacobi
    /// direction unchanged cannot change from circle to arc).
    pub fn validate(&self) -> Result<(), String> {
        self.graph.validate()?;
        self.graph.check_passing_nodes()?;
        let m = self.graph.m();
        if self.regular_arcs.len() != m || self.jacobi_arcs.len() != m {
            return Err("marks for a different number of regions".into());
        }
        for i in 0..m {
            if self.regular_arcs[i].len() != self.graph.regular[i].left.len() {
                return Err(format!("R{i}: marks for a different number of nodes"));
            }
            if self.jacobi_arcs[i].len() != self.graph.jacobi[i].nodes as usize {
                return Err(format!("J{i}: marks for a different number of nodes"));
            }
        }
        self.key().map(|_| ())
    }

    /// Rotation by `s` whole `R–J` steps, as [`RawSignature::rotated`].
    pub fn rotated(&self, s: usize) -> MarkedSignature {
        let m = self.graph.m();
        MarkedSignature {
            graph: self.graph.rotated(s),
            regular_arcs: (0..m).map(|i| self.regular_arcs[(i + s) % m].clone()).collect(),
            jacobi_arcs: (0..m).map(|i| self.jacobi_arcs[(i + s) % m].clone()).collect(),
        }
    }

    /// The walk reversed, as [`RawSignature::reversed`].
    pub fn reversed(&self) -> MarkedSignature {
        let m = self.graph.m();
        MarkedSignature {
            graph: self.graph.reversed(),
            regular_arcs: (0..m).map(|i| self.regular_arcs[(m - i) % m].clone()).collect(),
            jacobi_arcs: (0..m).map(|i| self.jacobi_arcs[(2 * m - i - 1) % m].clone()).collect(),
        }
    }

    /// The chains and loops of this orientation; fails on a passing node with
    /// other than one partner per side or on a chain with two marks.
    fn key(&self) -> Result<Key, String> {
        let g = &self.graph;
        let m = g.m();
        // For each passing node of J_i, the node of R_{i+1} it continues into.
        let mut next: Vec<Vec<Option<usize>>> = g.jacobi.iter().map(|j| vec![None; j.nodes as usize]).collect();
        for (i, row) in next.iter_mut().enumerate() {
            for (x, &l) in g.regular[(i + 1) % m].left.iter().enumerate() {
                row[l as usize] = Some(x);
            }
        }
        let mut seen: Vec<Vec<bool>> = g.regular.iter().map(|r| vec![false; r.left.len()]).collect();
        let total: usize = seen.iter().map(Vec::len).sum();
        // Follows the component from node x of R_i rightwards; returns the number of
        // regular nodes, the mark, and whether it ended at a singular node.
        let follow = |i0: usize, x0: usize, seen: &mut [Vec<bool>]| -> Result<(usize, bool, bool), String> {
            let mark = self.regular_arcs[i0][x0];
            let (mut i, mut x, mut len) = (i0, x0, 0usize);
            loop {
                if seen[i][x] {
                    return Ok((len, mark, false));
                }
                seen[i][x] = true;
                len += 1;
                if self.regular_arcs[i][x] != mark {
                    return Err(format!("R{i}: node {x} changes circle/arc along a passing component"));
                }
                let p = g.regular[i].right[x] as usize;
                if p == g.jacobi[i].singular as usize {
                    return Ok((len, mark, true));
                }
                if self.jacobi_arcs[i][p] != mark {
                    return Err(format!("J{i}: passing node {p} changes circle/arc"));
                }
                x = next[i][p].ok_or_else(|| format!("J{i}: passing node {p} has no partner after it"))?;
                i = (i + 1) % m;
                if len > total {
                    return Err("a chain longer than the graph".into());
                }
            }
        };
        let mut chains = Vec::new();
        for i in 0..m {
            let before = (i + m - 1) % m;
            for x in 0..g.regular[i].left.len() {
                if g.regular[i].left[x] == g.jacobi[before].singular {
                    let (len, mark, ended) = follow(i, x, &mut seen)?;
                    if !ended {
                        return Err(format!("R{i}: a chain from J{before} runs into itself"));
                    }
                    chains.push((before, len, mark));
                }
            }
        }
        let mut loops = Vec::new();
        for i in 0..m {
            for x in 0..g.regular[i].left.len() {
                if !seen[i][x] {
                    let (len, mark, ended) = follow(i, x, &mut seen)?;
                    if ended {
                        return Err(format!("R{i}: a chain without a start"));
                    }
                    loops.push((len, mark));
                }
            }
        }
        chains.sort_unstable();
        loops.sort_unstable();
        let jacobi =
            g.jacobi.iter().zip(&self.jacobi_arcs).map(|(j, a)| (j.label, a[j.singular as usize])).collect();
        Ok(Key { jacobi, chains, loops })
    }

    /// The canonical representative of the marked class: equal for two graphs
    /// iff they are equivalent with their marks. Fails as [`Self::validate`].
    pub fn canonical(&self) -> Result<MarkedSignature, String> {
        self.validate()?;
        let m = self.graph.m();
        let mut best: Option<Key> = None;
        for rev in [false, true] {
            let base = if rev { self.reversed() } else { self.clone() };
            for s in 0..m {
                let key = base.rotated(s).key()?;
                if best.as_ref().is_none_or(|b| key < *b) {
                    best = Some(key);
                }
            }
        }
        Ok(rebuild(&best.expect("m >= 1")))
    }

    /// The text form of [`RawSignature::to_text`] with marks: an arc regular node
    /// is followed by `*`, and a Jacobi region with arcs by `*` and their node
    /// numbers, e.g. `R[0-0*,0-0] J2:1*0 R[0-0*] J2:1*0`.
    pub fn to_text(&self) -> String {
        let plain = self.graph.to_text();
        let mut out = Vec::new();
        for (i, tok) in plain.split(' ').enumerate() {
            let r = i / 2;
            if i % 2 == 0 {
                // Regular region: nodes in order, separated by commas.
                let inner = &tok[2..tok.len() - 1];
                let nodes: Vec<String> = inner
                    .split(',')
                    .filter(|x| !x.is_empty())
                    .enumerate()
                    .map(|(x, n)| if self.regular_arcs[r][x] { format!("{n}*") } else { n.to_string() })
                    .collect();
                out.push(format!("R[{}]", nodes.join(",")));
            } else {
                let arcs: Vec<String> = self.jacobi_arcs[r]
                    .iter()
                    .enumerate()
                    .filter(|(_, &a)| a)
                    .map(|(x, _)| x.to_string())
                    .collect();
                out.push(if arcs.is_empty() { tok.to_string() } else { format!("{tok}*{}", arcs.join(",")) });
            }
        }
        out.join(" ")
    }
}

impl MarkedSignature {
    /// Parses [`MarkedSignature::to_text`]'s form (the plain text of
    /// [`RawSignature::from_text`] with `*` after every arc regular node and
    /// `*i,j,…` after a Jacobi region with arcs `i, j, …`) and checks the result
    /// ([`MarkedSignature::validate`]). Errors name the bad token; never panics.
    pub fn from_text(text: &str) -> Result<MarkedSignature, String> {
        let toks: Vec<&str> = text.split_whitespace().collect();
        let mut plain = Vec::with_capacity(toks.len());
        let mut regular_arcs = Vec::new();
        let mut jacobi_marks = Vec::new();
        for (i, tok) in toks.iter().enumerate() {
            if i % 2 == 0 {
                let inner = tok
                    .strip_prefix("R[")
                    .and_then(|x| x.strip_suffix(']'))
                    .ok_or_else(|| format!("bad regular region '{tok}'"))?;
                let mut arcs = Vec::new();
                let mut nodes = Vec::new();
                for node in inner.split(',').filter(|x| !x.is_empty()) {
                    let (n, arc) = match node.strip_suffix('*') {
                        Some(n) => (n, true),
                        None => (node, false),
                    };
                    arcs.push(arc);
                    nodes.push(n);
                }
                regular_arcs.push(arcs);
                plain.push(format!("R[{}]", nodes.join(",")));
            } else {
                let (j, marks) = match tok.split_once('*') {
                    Some((j, list)) => {
                        let v: Vec<usize> = list
                            .split(',')
                            .map(|x| x.parse().map_err(|_| format!("bad arc list in '{tok}'")))
                            .collect::<Result<_, String>>()?;
                        (j, v)
                    }
                    None => (*tok, Vec::new()),
                };
                jacobi_marks.push((tok.to_string(), marks));
                plain.push(j.to_string());
            }
        }
        let graph = RawSignature::from_text(&plain.join(" "))?;
        let mut jacobi_arcs = Vec::with_capacity(graph.m());
        for (j, (tok, marks)) in graph.jacobi.iter().zip(jacobi_marks) {
            let mut v = vec![false; j.nodes as usize];
            for x in marks {
                *v.get_mut(x).ok_or_else(|| format!("'{tok}': arc node {x} out of range"))? = true;
            }
            jacobi_arcs.push(v);
        }
        let s = MarkedSignature { graph, regular_arcs, jacobi_arcs };
        s.validate()?;
        Ok(s)
    }
}

/// One marked graph with the invariant `key`: singular node 0 in every Jacobi
/// region, then passing and regular nodes in the order of the sorted chains and
/// loops (loops start in `R_0`).
fn rebuild(key: &Key) -> MarkedSignature {
    let m = key.jacobi.len();
    let regular: Vec<RegularRegion> = (0..m).map(|_| RegularRegion { left: Vec::new(), right: Vec::new() }).collect();
    let regular_arcs: Vec<Vec<bool>> = vec![Vec::new(); m];
    let jacobi_arcs: Vec<Vec<bool>> = key.jacobi.iter().map(|&(_, a)| vec![a]).collect();
    // Lays `len` regular nodes from R_{start} rightwards; `left0` is the partner of
    // the first node in the region before it, and the last node ends at the
    // singular node 0 (chains) or at `close` (loops).
    struct Out {
        regular: Vec<RegularRegion>,
        regular_arcs: Vec<Vec<bool>>,
        jacobi_arcs: Vec<Vec<bool>>,
    }
    fn lay(o: &mut Out, start: usize, len: usize, arc: bool, left0: u32, close: Option<u32>) {
        let m = o.regular.len();
        let mut left = left0;
        for step in 0..len {
            let i = (start + step) % m;
            let right = if step + 1 == len {
                close.unwrap_or(0)
            } else {
                o.jacobi_arcs[i].push(arc);
                o.jacobi_arcs[i].len() as u32 - 1
            };
            o.regular[i].left.push(left);
            o.regular[i].right.push(right);
            o.regular_arcs[i].push(arc);
            left = right;
        }
    }
    let mut o = Out { regular, regular_arcs, jacobi_arcs };
    for &(j, len, arc) in &key.chains {
        lay(&mut o, (j + 1) % m, len, arc, 0, None);
    }
    for &(len, arc) in &key.loops {
        // A loop closes into the passing node of J_{m-1} it starts from.
        let first = o.jacobi_arcs[m - 1].len() as u32;
        o.jacobi_arcs[m - 1].push(arc);
        lay(&mut o, 0, len, arc, first, Some(first));
    }
    let Out { regular, regular_arcs, jacobi_arcs } = o;
    let jacobi = key
        .jacobi
        .iter()
        .zip(&jacobi_arcs)
        .map(|(&(label, _), a)| JacobiRegion { label, nodes: a.len() as u32, singular: 0 })
        .collect();
    MarkedSignature { graph: RawSignature { regular, jacobi }, regular_arcs, jacobi_arcs }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(above: &[bool], below: &[bool], singular_arc: bool) -> MarkedSignature {
        let region = |n: usize| RegularRegion { left: vec![0; n], right: vec![0; n] };
        MarkedSignature {
            graph: RawSignature {
                regular: vec![region(above.len()), region(below.len())],
                jacobi: vec![JacobiRegion { label: 2, nodes: 1, singular: 0 }; 2],
            },
            regular_arcs: vec![above.to_vec(), below.to_vec()],
            jacobi_arcs: vec![vec![singular_arc]; 2],
        }
    }

    #[test]
    fn marks_separate_classes_and_permutations_do_not() {
        let a = edge(&[true, false], &[true], true).canonical().unwrap();
        let b = edge(&[false, true], &[true], true).canonical().unwrap();
        let c = edge(&[true], &[false, true], true).canonical().unwrap();
        assert_eq!(a, b);
        // Above and below exchanged: the rotation by one region.
        assert_eq!(a, c);
        let d = edge(&[true, true], &[true], true).canonical().unwrap();
        assert_ne!(a, d);
        assert_eq!(a.graph.canonical(), d.graph.canonical());
    }

    #[test]
    fn text_round_trips_and_bad_text_is_refused() {
        let a = edge(&[true, false], &[true], true).canonical().unwrap();
        let t = a.to_text();
        assert!(t.contains('*'), "{t}");
        assert_eq!(MarkedSignature::from_text(&t).unwrap(), a);
        let plain = MarkedSignature::from_text("R[0-0] J2:1 R[0-0,0-0] J2:1").unwrap();
        assert!(!plain.has_arcs());
        for bad in ["", "R[0-0*] J2:1*5 R[0-0*] J2:1*0", "R[0-0*] J2:1*x R[0-0*] J2:1", "R[0-0 J2:1"] {
            assert!(MarkedSignature::from_text(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_chain_that_changes_its_mark_is_refused() {
        // A crossing-like graph: J1 has a passing node 1 from R1 node 1 to R2 node 0.
        let g = RawSignature::from_text("R[0-0] J2:1 R[0-0,0-1] J2:2@0 R[1-0] J2:1").unwrap();
        let mut s = MarkedSignature::circles(g);
        s.regular_arcs[1][1] = true;
        s.jacobi_arcs[1][1] = true;
        assert!(s.validate().is_err());
        s.regular_arcs[2][0] = true;
        assert!(s.validate().is_ok());
        let c = s.canonical().unwrap();
        assert_eq!(c.canonical().unwrap(), c);
        assert_eq!(c.graph.canonical(), s.graph.canonical());
    }
}
