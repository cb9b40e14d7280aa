//! Graphs for other tools: signature graphs (THEORY §4.5), contour trees and
//! Reeb graphs (THEORY §8) as [`petgraph`] graphs, and as Graphviz DOT through
//! petgraph's writer, so they open in Graphviz, Gephi or networkx
//! (`networkx.nx_pydot.read_dot`); censuses as VTK files for ParaView and TTK
//! ([`census_vtu`]).
//!
//! Signature graph nodes are named as `simplify` names sheets: `R<i>.<x>` for
//! regular node `x` of `R_i`, `J<i>.<y>` for node `y` of `J_i`. Following the
//! thesis's pictures, regular nodes are black and the singular node of each
//! Jacobi region is white; passing Jacobi nodes are grey.

pub mod census_vtu;
pub mod reeb_space_svg;
pub mod simplification_svg;
pub mod reeb_space_vtu;
pub mod segmentation_vtu;

use petgraph::dot::{Config, Dot};
use petgraph::graph::{NodeIndex, UnGraph};

use crate::scalar::{ContourTree, ReebGraph, SuperTree};
use crate::signature::RawSignature;

/// A node of a signature graph.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SignatureNode {
    /// Regular node `node` of `R_region`.
    Regular { region: u32, node: u32 },
    /// Node `node` of `J_region`, which crosses an edge of type `label`.
    Jacobi { region: u32, node: u32, label: u8, singular: bool },
}

impl SignatureNode {
    /// `R1.0`, `J0.2`.
    pub fn name(&self) -> String {
        match self {
            SignatureNode::Regular { region, node } => format!("R{region}.{node}"),
            SignatureNode::Jacobi { region, node, .. } => format!("J{region}.{node}"),
        }
    }
}

/// The signature graph with every node explicit: each regular node joined to
/// its partner in the Jacobi region before it and in the one after it.
pub fn signature_graph(sig: &RawSignature) -> UnGraph<SignatureNode, ()> {
    let m = sig.m();
    let mut g = UnGraph::new_undirected();
    let jacobi: Vec<Vec<NodeIndex>> = sig
        .jacobi
        .iter()
        .enumerate()
        .map(|(i, j)| {
            (0..j.nodes)
                .map(|y| {
                    g.add_node(SignatureNode::Jacobi { region: i as u32, node: y, label: j.label, singular: y == j.singular })
                })
                .collect()
        })
        .collect();
    for (i, r) in sig.regular.iter().enumerate() {
        for x in 0..r.left.len() {
            let n = g.add_node(SignatureNode::Regular { region: i as u32, node: x as u32 });
            g.add_edge(jacobi[(i + m - 1) % m][r.left[x] as usize], n, ());
            g.add_edge(n, jacobi[i][r.right[x] as usize], ());
        }
    }
    g
}

/// [`signature_graph`] as DOT.
pub fn signature_dot(sig: &RawSignature) -> String {
    let g = signature_graph(sig);
    let node_attrs = |_, (_, n): (NodeIndex, &SignatureNode)| match n {
        SignatureNode::Regular { .. } => {
            format!("label = \"{}\", style = filled, fillcolor = black, fontcolor = white", n.name())
        }
        SignatureNode::Jacobi { label, singular, .. } => format!(
            "label = \"{} (J{label})\", style = filled, fillcolor = {}",
            n.name(),
            if *singular { "white" } else { "grey" }
        ),
    };
    format!("{:?}", Dot::with_attr_getters(&g, &[Config::EdgeNoLabel, Config::NodeNoLabel], &|_, _| String::new(), &node_attrs))
}

/// The contour tree's supertree as a graph: nodes are `(vertex, value)` of the
/// supernodes, edges carry the number of regular vertices on each superarc.
pub fn supertree_graph(ct: &ContourTree, st: &SuperTree) -> UnGraph<(u32, f64), u32> {
    let mut g = UnGraph::new_undirected();
    let nodes: Vec<NodeIndex> = st.nodes.iter().map(|&v| g.add_node((v, ct.values[v as usize]))).collect();
    for a in &st.arcs {
        g.add_edge(nodes[a.lo as usize], nodes[a.hi as usize], a.n_regular);
    }
    g
}

/// [`supertree_graph`] as DOT, nodes labelled `v<vertex> (<value>) <kind>`.
pub fn supertree_dot(ct: &ContourTree, st: &SuperTree) -> String {
    let g = supertree_graph(ct, st);
    let node_attrs = |_, (_, &(v, value)): (NodeIndex, &(u32, f64))| {
        format!("label = \"v{v} ({value}) {}\"", ct.kind(v).as_str())
    };
    let edge_attrs = |_, e: petgraph::graph::EdgeReference<'_, u32>| format!("label = \"{}\"", e.weight());
    format!("{:?}", Dot::with_attr_getters(&g, &[Config::EdgeNoLabel, Config::NodeNoLabel], &edge_attrs, &node_attrs))
}

/// A Reeb graph (loops and parallel arcs kept) as a graph of `(vertex, value)`.
pub fn reeb_graph(rg: &ReebGraph) -> UnGraph<(u32, f64), ()> {
    let mut g = UnGraph::new_undirected();
    let nodes: Vec<NodeIndex> = rg.nodes.iter().map(|n| g.add_node((n.vertex, n.value))).collect();
    for a in &rg.arcs {
        g.add_edge(nodes[a[0]], nodes[a[1]], ());
    }
    g
}

/// [`reeb_graph`] as DOT.
pub fn reeb_graph_dot(rg: &ReebGraph) -> String {
    let g = reeb_graph(rg);
    let node_attrs = |_, (_, &(v, value)): (NodeIndex, &(u32, f64))| format!("label = \"v{v} ({value})\"");
    format!("{:?}", Dot::with_attr_getters(&g, &[Config::EdgeNoLabel, Config::NodeNoLabel], &|_, _| String::new(), &node_attrs))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cusp_as_a_graph() {
        // Two Jacobi regions: J0 (type 2) with one node, J1 (definite) with a
        // passing node and the singular fold point; R0 one sheet, R1 two.
        let sig = RawSignature::from_text("R[0-0] J2:1 R[0-0,0-1] J0:2@1").unwrap();
        let g = signature_graph(&sig);
        assert_eq!(g.node_count(), 3 + 3);
        assert_eq!(g.edge_count(), 2 * 3);
        // The singular node of J1 meets one sheet only, the passing node two.
        let degree = |name: &str| {
            let n = g.node_indices().find(|&i| g[i].name() == name).unwrap();
            g.edges(n).count()
        };
        assert_eq!((degree("J1.0"), degree("J1.1")), (2, 1));
        let dot = signature_dot(&sig);
        assert!(dot.starts_with("graph {"));
        assert!(dot.contains("J1.1 (J0)\", style = filled, fillcolor = white"));
        assert_eq!(dot.matches(" -- ").count(), 6);
    }

    #[test]
    fn a_height_on_a_sphere_is_one_reeb_arc() {
        let tris = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];
        let rg = crate::scalar::reeb_graph(4, &tris, &[0.0, 1.0, 2.0, 3.0]).unwrap();
        let dot = reeb_graph_dot(&rg);
        assert_eq!(dot.matches(" -- ").count(), 1);
        assert!(dot.contains("v0 (0)") && dot.contains("v3 (3)"), "{dot}");
    }
}

/// A node of the Reeb space's incidence graph ([`reeb_space_graph`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ReebSpaceNode {
    /// A 2-sheet by id.
    Sheet(u32),
    /// A Jacobi curve (1-sheet) by id, with its label's text.
    Curve(u32, String),
    /// A singular point (0-sheet) by id, with its simplex and outcome.
    Point(u32, String),
}

/// The incidences of a Reeb space as a graph (THEORY §9.3): every sheet, Jacobi
/// curve and singular point a node; a curve joined to the sheets attached along it
/// and to the points at its ends; a point joined to the sheets of its walk.
pub fn reeb_space_graph(rs: &crate::reeb_space::ReebSpace) -> UnGraph<ReebSpaceNode, ()> {
    let mut g = UnGraph::new_undirected();
    let sheets: Vec<NodeIndex> = rs.sheets.iter().map(|s| g.add_node(ReebSpaceNode::Sheet(s.id))).collect();
    let curves: Vec<NodeIndex> = rs
        .curves
        .iter()
        .map(|c| g.add_node(ReebSpaceNode::Curve(c.id, crate::jacobi::label_text(c.label))))
        .collect();
    for p in &rs.points {
        let n = g.add_node(ReebSpaceNode::Point(p.id, format!("{} {}", p.item.simplex, p.item.outcome.describe())));
        for &c in &p.curves {
            g.add_edge(n, curves[c as usize], ());
        }
        let mut seen: Vec<u32> = p.walk.regions.iter().filter(|r| r.label.is_none()).flat_map(|r| r.sheets.iter().copied()).collect();
        seen.sort_unstable();
        seen.dedup();
        for s in seen {
            g.add_edge(n, sheets[s as usize], ());
        }
    }
    for c in &rs.curves {
        for &s in &c.sheets {
            g.add_edge(curves[c.id as usize], sheets[s as usize], ());
        }
    }
    g
}

/// [`reeb_space_graph`] as DOT: sheets as boxes, curves as ellipses, points as diamonds.
pub fn reeb_space_dot(rs: &crate::reeb_space::ReebSpace) -> String {
    let g = reeb_space_graph(rs);
    let node_attrs = |_, (_, n): (NodeIndex, &ReebSpaceNode)| match n {
        ReebSpaceNode::Sheet(i) => format!("label = \"S{i}\", shape = box"),
        ReebSpaceNode::Curve(i, l) => format!("label = \"C{i} (J{l})\", shape = ellipse"),
        ReebSpaceNode::Point(i, what) => format!("label = \"P{i}: {}\", shape = diamond", what.replace('"', "'")),
    };
    format!("{:?}", Dot::with_attr_getters(&g, &[Config::EdgeNoLabel, Config::NodeNoLabel], &|_, _| String::new(), &node_attrs))
}
