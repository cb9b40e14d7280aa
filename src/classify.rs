//! The census of local neighbourhoods of a mesh (`reebcat classify`, THEORY §7):
//! every singular vertex, Jacobi edge and crossing, its canonical signature graph
//! computed from the mesh whatever its degree, looked up in the catalogue.
//!
//! The signature is the engine's prediction from the local data (link sphere and
//! DTP, or edge type) and the outer pairing read off the mesh; `reebcat verify`
//! checks that prediction against walk fibers.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::bivariate::fiber::BivariateMesh;
use crate::bivariate::neighbourhood::survey;
use crate::bivariate::outer::Partner;
use crate::catalog::{Catalogue, Kind};
use crate::enumerate::crossing::{counts_direct, crossing_signature};
use crate::enumerate::edge::edge_signature;
use crate::enumerate::vertex::VertexEvaluator;
use crate::error::Result;
use crate::fiber::edge::{inner_above, inner_below};
use crate::fiber::star::StarFiber;
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::pairing::count_cycles;
use crate::signature::RawSignature;

/// What became of one neighbourhood.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// In the catalogue: the entry's id.
    Found(String),
    /// Beyond the catalogue's bounds (degree or type too large).
    BeyondBounds,
    /// Within the bounds but not in the catalogue: a completeness failure.
    Missing,
    /// No catalogue was given.
    Unchecked,
}

/// One classified neighbourhood.
#[derive(Clone, Debug, Serialize)]
pub struct Item {
    pub kind: Kind,
    /// `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    pub simplex: String,
    /// Vertex degree, edge type `k`, or `(k, m)`.
    pub params: Vec<u32>,
    /// The vertex Jacobi type or the labels.
    pub jacobi_type: String,
    /// Canonical signature text.
    pub signature: String,
    pub outcome: Outcome,
}

/// The census of a mesh.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Census {
    pub items: Vec<Item>,
    /// Simplices on the boundary (THEORY §9: not classified).
    pub boundary_simplices: u64,
    /// Interior simplices whose outer fiber reaches the boundary.
    pub reaches_boundary: u64,
    /// Crossings whose two singular fibers are separate Reeb space points.
    pub separated_crossings: u64,
}

impl Census {
    /// Counts per (kind, name-or-signature, outcome) for printing.
    pub fn counts(&self) -> BTreeMap<(String, String, String), u64> {
        let mut m = BTreeMap::new();
        for it in &self.items {
            let what = match &it.outcome {
                Outcome::Found(id) => format!("entry {id}"),
                Outcome::BeyondBounds => "beyond bounds".into(),
                Outcome::Missing => "MISSING".into(),
                Outcome::Unchecked => "unchecked".into(),
            };
            let params = it.params.iter().map(|p| p.to_string()).collect::<Vec<_>>().join(",");
            *m.entry((format!("{} {params} {}", it.kind.as_str(), it.jacobi_type), it.signature.clone(), what)).or_default() += 1;
        }
        m
    }
}

fn partner_array(p: &[Partner]) -> Option<Vec<u8>> {
    p.iter().map(|x| match x { Partner::Exit(j) => Some(*j as u8), Partner::Boundary => None }).collect()
}

/// Classifies every singular neighbourhood of `(cx, map)` against `cat`.
pub fn classify(cx: &Complex, map: &BivariateMap, cat: Option<&Catalogue>) -> Result<Census> {
    let mesh = BivariateMesh::new(cx, map)?;
    let sv = survey(&mesh)?;
    let index: std::collections::HashMap<(Kind, u32, u32, RawSignature), String> = cat
        .map(|c| {
            c.entries
                .iter()
                .map(|e| {
                    let (a, b) = match e.kind {
                        Kind::Edge => (e.k.unwrap_or(0), 0),
                        Kind::Crossing => (e.k.unwrap_or(0), e.m.unwrap_or(0)),
                        Kind::Vertex => (e.n.unwrap_or(0), 0),
                    };
                    ((e.kind, a, b, e.signature.graph.clone()), e.id.clone())
                })
                .collect()
        })
        .unwrap_or_default();
    let outcome = |kind: Kind, a: u32, b: u32, sig: &RawSignature| -> Outcome {
        let Some(c) = cat else { return Outcome::Unchecked };
        let within = match kind {
            Kind::Edge => a == 0 || 2 * a <= c.bounds.edge_degree,
            Kind::Crossing => b <= c.bounds.crossing_type,
            Kind::Vertex => a <= c.bounds.vertex_degree,
        };
        match index.get(&(kind, a, b, sig.clone())) {
            Some(id) => Outcome::Found(id.clone()),
            None if within => Outcome::Missing,
            None => Outcome::BeyondBounds,
        }
    };
    let mut census = Census {
        boundary_simplices: sv.skipped_boundary as u64,
        separated_crossings: sv.definite_crossings as u64,
        ..Census::default()
    };
    for v in &sv.vertices {
        let Some(o) = partner_array(&v.outer.partner) else {
            census.reaches_boundary += 1;
            continue;
        };
        let sf = StarFiber::new(&v.sphere, &v.dtp);
        let Some(sig) = VertexEvaluator::new(&sf).signature(&o) else { continue };
        let sig = sig.canonical();
        let n = v.sphere.n() as u32;
        let jt = crate::catalog::build::jacobi_type(&sig.labels());
        census.items.push(Item {
            kind: Kind::Vertex,
            simplex: format!("vertex {}", v.outer.center),
            params: vec![n],
            jacobi_type: jt,
            signature: sig.to_text(),
            outcome: outcome(Kind::Vertex, n, 0, &sig),
        });
    }
    for e in &sv.edges {
        let Some(o) = partner_array(&e.outer.partner) else {
            census.reaches_boundary += 1;
            continue;
        };
        let k = e.outer.ty.k.unwrap_or(0) as usize;
        let sig = if k == 0 {
            edge_signature(0, 1, 0)
        } else {
            edge_signature(k as u8, count_cycles(&inner_above(k), &o), count_cycles(&inner_below(k), &o))
        }
        .canonical();
        let [a, b] = e.outer.ty.link.edge;
        census.items.push(Item {
            kind: Kind::Edge,
            simplex: format!("edge {a}-{b}"),
            params: vec![k as u32],
            jacobi_type: format!("k={k}"),
            signature: sig.to_text(),
            outcome: outcome(Kind::Edge, k as u32, 0, &sig),
        });
    }
    for c in &sv.crossings {
        let Some(o) = partner_array(&c.outer.partner) else {
            census.reaches_boundary += 1;
            continue;
        };
        let (k, m) = (c.outer.edges[0].k.unwrap_or(0) as usize, c.outer.edges[1].k.unwrap_or(0) as usize);
        if k == 0 || m == 0 {
            census.separated_crossings += 1;
            continue;
        }
        let counts = counts_direct(k, m, &o);
        if !counts.connected() {
            census.separated_crossings += 1;
            continue;
        }
        let sig = crossing_signature(k as u8, m as u8, &counts).canonical();
        let (k1, m1) = (k.min(m) as u32, k.max(m) as u32);
        let [a, b] = c.outer.edges[0].link.edge;
        let [p, q] = c.outer.edges[1].link.edge;
        census.items.push(Item {
            kind: Kind::Crossing,
            simplex: format!("crossing {a}-{b} x {p}-{q}"),
            params: vec![k1, m1],
            jacobi_type: format!("({k1},{m1})"),
            signature: sig.to_text(),
            outcome: outcome(Kind::Crossing, k1, m1, &sig),
        });
    }
    Ok(census)
}
