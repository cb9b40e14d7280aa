//! Reeb space signature graphs (thesis §8.2.5, THEORY §4.5).
//!
//! Near a singular point `p`, the Reeb space is the cone over the Reeb graph of a
//! small circle (the *walk*) around `F(p)`. The walk alternates between *regular
//! regions* (arcs of the circle over which the fiber's topology does not change)
//! and *Jacobi regions* (the points where the walk crosses the image of a Jacobi
//! edge). Each region holds the fiber components over it as nodes (black: regular,
//! white: singular). Every regular node is linked to exactly one node of the Jacobi
//! region on either side (the one it shares an active face with).
//!
//! Walk order: `R_0, J_0, R_1, J_1, …, R_{m-1}, J_{m-1}`, so `R_i` lies between
//! `J_{i-1}` and `J_i` (indices mod `m`). Two signature graphs are equivalent under
//! rotation of the region cycle by whole `R–J` steps, reversal of the walk, and
//! permutations of the nodes inside each region (the mark travels with its node);
//! [`RawSignature::canonical`] computes a canonical representative, so that
//! equivalent means equal.
//!
//! Text form ([`RawSignature::to_text`]): `R[l-r,…] Jk:n` per region pair, and
//! `Jk:n@s` when a Jacobi region has `n > 1` nodes of which node `s` is singular,
//! e.g. `R[0-0] J2:1 R[0-0,0-1] J0:2@1`.

mod canonical;
pub mod marked;

use serde::{Deserialize, Serialize};

pub use canonical::{canonical_form, canonical_form_seeing_keys, fixed_order_key, unmarked_canonical_form};
pub use marked::MarkedSignature;

/// Largest number of Jacobi nodes, and of regular nodes, a signature graph may
/// have in all: generous for every neighbourhood reebcat can enumerate or meet in
/// a mesh (a vertex of degree `n` has at most `2n − 4` exit points and `n` Jacobi
/// regions), small enough that a hostile text or file cannot make the canonical
/// form allocate or run without bound.
pub const MAX_NODES: u32 = 4096;

/// A Jacobi region: where the walk crosses the image of a Jacobi edge.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct JacobiRegion {
    /// The Jacobi type of the edge crossed: 0 definite, `k >= 2` indefinite.
    pub label: u8,
    /// Number of fiber components over this point of the walk.
    pub nodes: u32,
    /// The singular node: the component through the point of the edge crossed.
    pub singular: u32,
}

/// A regular region: one node per regular fiber component.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RegularRegion {
    /// For each node, its partner in the Jacobi region before it (`J_{i-1}`).
    pub left: Vec<u32>,
    /// For each node, its partner in the Jacobi region after it (`J_i`).
    pub right: Vec<u32>,
}

impl RegularRegion {
    /// Number of regular components (sheets) in this region.
    pub fn nodes(&self) -> u32 {
        self.left.len() as u32
    }
}

/// A signature graph as computed, with regions and nodes in any order.
///
/// Invariants: `regular.len() == jacobi.len() >= 1`; partners and singular nodes
/// are in range.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RawSignature {
    /// `R_0 … R_{m-1}`.
    pub regular: Vec<RegularRegion>,
    /// `J_0 … J_{m-1}`; `J_i` lies between `R_i` and `R_{i+1}`.
    pub jacobi: Vec<JacobiRegion>,
}

impl RawSignature {
    /// Number of Jacobi regions `m`.
    pub fn m(&self) -> usize {
        self.jacobi.len()
    }

    /// Checks the invariants, naming the first violation.
    pub fn validate(&self) -> Result<(), String> {
        let m = self.jacobi.len();
        if m == 0 || self.regular.len() != m {
            return Err(format!("{} regular and {} Jacobi regions", self.regular.len(), m));
        }
        let total_j: u64 = self.jacobi.iter().map(|j| u64::from(j.nodes)).sum();
        let total_r: u64 = self.regular.iter().map(|r| r.left.len() as u64).sum();
        if total_j > u64::from(MAX_NODES) || total_r > u64::from(MAX_NODES) {
            return Err(format!(
                "{total_j} Jacobi and {total_r} regular nodes (at most {MAX_NODES} of each)"
            ));
        }
        for (i, j) in self.jacobi.iter().enumerate() {
            if j.nodes == 0 {
                return Err(format!("J{i} has no node"));
            }
            if j.singular >= j.nodes {
                return Err(format!("J{i}: singular node {} of {}", j.singular, j.nodes));
            }
        }
        for (i, r) in self.regular.iter().enumerate() {
            if r.left.len() != r.right.len() {
                return Err(format!("R{i}: {} left and {} right partners", r.left.len(), r.right.len()));
            }
            let before = self.jacobi[(i + m - 1) % m].nodes;
            let after = self.jacobi[i].nodes;
            if r.left.iter().any(|&x| x >= before) || r.right.iter().any(|&x| x >= after) {
                return Err(format!("R{i}: partner out of range"));
            }
        }
        Ok(())
    }

    /// Sheet counts per region in walk order: `[|R_0|, |J_0|, |R_1|, |J_1|, …]`.
    pub fn sheets(&self) -> Vec<u32> {
        self.regular.iter().zip(&self.jacobi).flat_map(|(r, j)| [r.nodes(), j.nodes]).collect()
    }

    /// The Jacobi labels in walk order.
    pub fn labels(&self) -> Vec<u8> {
        self.jacobi.iter().map(|j| j.label).collect()
    }

    /// The canonical representative of this graph's equivalence class.
    pub fn canonical(&self) -> RawSignature {
        canonical_form(self)
    }

    /// Checks the rule of THEORY §4.5 that only the singular node of a Jacobi
    /// region can change the fiber: every other node has exactly one regular
    /// partner on each side. The geometric oracles must satisfy it; a violation
    /// names the region and node.
    pub fn check_passing_nodes(&self) -> Result<(), String> {
        let m = self.m();
        for j in 0..m {
            let mut count = vec![(0u32, 0u32); self.jacobi[j].nodes as usize];
            for &r in &self.regular[j].right {
                count[r as usize].0 += 1;
            }
            for &l in &self.regular[(j + 1) % m].left {
                count[l as usize].1 += 1;
            }
            for (x, &c) in count.iter().enumerate() {
                if x as u32 != self.jacobi[j].singular && c != (1, 1) {
                    return Err(format!(
                        "J{j}: node {x} is not singular but has {} partner(s) before and {} after",
                        c.0, c.1
                    ));
                }
            }
        }
        Ok(())
    }

    /// The same graph with the singular node of `J_j` moved to node `to`: a graph
    /// of another class whenever the two nodes are not symmetric. Tests use it to
    /// show that comparisons see the mark.
    pub fn with_singular(&self, j: usize, to: u32) -> RawSignature {
        let mut s = self.clone();
        s.jacobi[j].singular = to;
        s
    }

    /// Rotation by `s` whole `R–J` steps: `R_i` becomes `R_{i-s}`.
    pub fn rotated(&self, s: usize) -> RawSignature {
        let m = self.m();
        RawSignature {
            regular: (0..m).map(|i| self.regular[(i + s) % m].clone()).collect(),
            jacobi: (0..m).map(|i| self.jacobi[(i + s) % m].clone()).collect(),
        }
    }

    /// The walk reversed: `R'_i = R_{-i}` with left and right swapped, `J'_i = J_{-i-1}`.
    pub fn reversed(&self) -> RawSignature {
        let m = self.m();
        RawSignature {
            regular: (0..m)
                .map(|i| {
                    let r = &self.regular[(m - i) % m];
                    RegularRegion { left: r.right.clone(), right: r.left.clone() }
                })
                .collect(),
            jacobi: (0..m).map(|i| self.jacobi[(2 * m - i - 1) % m].clone()).collect(),
        }
    }

    /// Renames nodes: `jperm[i][x]` is the new name of node `x` of `J_i`; regular
    /// nodes of `R_i` are reordered by `rperm[i]` (new position of each node).
    pub fn permuted(&self, jperm: &[Vec<u32>], rperm: &[Vec<u32>]) -> RawSignature {
        let m = self.m();
        let regular = (0..m)
            .map(|i| {
                let r = &self.regular[i];
                let k = r.left.len();
                let mut left = vec![0; k];
                let mut right = vec![0; k];
                for x in 0..k {
                    let y = rperm[i][x] as usize;
                    left[y] = jperm[(i + m - 1) % m][r.left[x] as usize];
                    right[y] = jperm[i][r.right[x] as usize];
                }
                RegularRegion { left, right }
            })
            .collect();
        let jacobi = (0..m)
            .map(|i| JacobiRegion { singular: jperm[i][self.jacobi[i].singular as usize], ..self.jacobi[i].clone() })
            .collect();
        RawSignature { regular, jacobi }
    }

    /// A compact, human-readable text form of the graph, e.g.
    /// `R[0-0,0-0] J2:1 R[0-0] J2:1` (each regular node as `left-right`), with
    /// `@s` after a Jacobi region of several nodes whose node `s` is singular.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        for (r, j) in self.regular.iter().zip(&self.jacobi) {
            if !s.is_empty() {
                s.push(' ');
            }
            s.push_str("R[");
            for x in 0..r.left.len() {
                if x > 0 {
                    s.push(',');
                }
                s.push_str(&format!("{}-{}", r.left[x], r.right[x]));
            }
            s.push_str(&format!("] J{}:{}", crate::jacobi::label_text(j.label), j.nodes));
            if j.nodes > 1 {
                s.push_str(&format!("@{}", j.singular));
            }
        }
        s
    }

    /// Parses [`RawSignature::to_text`] output. A Jacobi region of several nodes
    /// must name its singular node (`J2:3@1`); `@0` may be written for one node.
    /// Node counts are limited to [`MAX_NODES`] before anything is allocated.
    pub fn from_text(text: &str) -> Result<RawSignature, String> {
        let toks: Vec<&str> = text.split_whitespace().collect();
        if toks.is_empty() || toks.len() % 2 != 0 {
            return Err("expected pairs 'R[..] Jk:n'".into());
        }
        let mut sig = RawSignature { regular: Vec::new(), jacobi: Vec::new() };
        let (mut total_j, mut total_r) = (0u64, 0usize);
        for pair in toks.chunks(2) {
            let r = pair[0]
                .strip_prefix("R[")
                .and_then(|x| x.strip_suffix(']'))
                .ok_or_else(|| format!("bad regular region '{}'", pair[0]))?;
            let mut reg = RegularRegion { left: Vec::new(), right: Vec::new() };
            for node in r.split(',').filter(|x| !x.is_empty()) {
                let (a, b) = node.split_once('-').ok_or_else(|| format!("bad node '{node}'"))?;
                reg.left.push(a.parse().map_err(|_| format!("bad node '{node}'"))?);
                reg.right.push(b.parse().map_err(|_| format!("bad node '{node}'"))?);
            }
            let j = pair[1].strip_prefix('J').ok_or_else(|| format!("bad Jacobi region '{}'", pair[1]))?;
            let (l, rest) = j.split_once(':').ok_or_else(|| format!("bad Jacobi region '{}'", pair[1]))?;
            let (n, at) = match rest.split_once('@') {
                Some((n, s)) => (n, Some(s)),
                None => (rest, None),
            };
            let nodes: u32 = n.parse().map_err(|_| format!("bad node count in '{}'", pair[1]))?;
            if nodes == 0 {
                return Err(format!("'{}': a Jacobi region has at least one node", pair[1]));
            }
            let singular = match at {
                Some(s) => s.parse().map_err(|_| format!("bad singular node in '{}'", pair[1]))?,
                None if nodes == 1 => 0,
                None => {
                    return Err(format!(
                        "'{}': which of the {nodes} nodes is singular? write e.g. '{}@0'",
                        pair[1], pair[1]
                    ))
                }
            };
            total_j += u64::from(nodes);
            total_r += reg.left.len();
            if total_j > u64::from(MAX_NODES) || total_r > MAX_NODES as usize {
                return Err(format!("more than {MAX_NODES} Jacobi or regular nodes"));
            }
            sig.regular.push(reg);
            sig.jacobi.push(JacobiRegion {
                label: crate::jacobi::parse_label(l).ok_or_else(|| format!("bad label in '{}'", pair[1]))?,
                nodes,
                singular,
            });
        }
        sig.validate()?;
        Ok(sig)
    }
}
