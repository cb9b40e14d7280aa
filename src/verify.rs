//! Property-based verification (THEORY §7): on whole meshes, the engine's
//! prediction of every singular neighbourhood — from its local data and the outer
//! pairing observed in the mesh — against the independent geometric computation
//! from walk fibers ([`crate::bivariate`]), and catalogue membership.
//!
//! The engine's side uses only combinatorial data handed over by the oracle: the
//! link sphere, the DTP, the edge type and the pairing as exit-point indices.

use std::collections::{BTreeMap, HashSet};

use crate::bivariate::outer::Partner;
use crate::bivariate::fiber::BivariateMesh;
use crate::bivariate::neighbourhood::survey;
use crate::catalog::{Catalogue, Kind};
use crate::enumerate::crossing::{counts_direct, crossing_signature};
use crate::enumerate::edge::edge_signature;
use crate::enumerate::vertex::VertexEvaluator;
use crate::error::Result;
use crate::fiber::edge::{inner_above, inner_below};
use crate::fiber::star::StarFiber;
use crate::map::BivariateMap;
use crate::mesh::Complex;
use crate::pairing::{count_cycles, joins_opposite};
use crate::signature::RawSignature;

/// One disagreement or completeness failure.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    /// `vertex 12`, `edge 3-7`, `crossing 3-7 x 1-9`.
    pub simplex: String,
    /// What went wrong.
    pub what: String,
}

/// Totals of a verification run.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    pub meshes: u64,
    pub vertices: u64,
    pub edges: u64,
    pub crossings: u64,
    /// Crossings whose singular fibers are separate points (no entry expected).
    pub separated_crossings: u64,
    /// Simplices whose outer fiber reaches the boundary, or boundary simplices.
    pub skipped: u64,
    /// Neighbourhoods beyond the catalogue's bounds (not checked for membership).
    pub beyond_bounds: u64,
    pub disagreements: Vec<Failure>,
    pub not_in_catalogue: Vec<Failure>,
    /// Catalogue entry ids seen.
    pub entries_seen: HashSet<String>,
    /// Neighbourhoods seen, by kind and Jacobi type.
    pub by_type: BTreeMap<String, u64>,
}

impl Report {
    /// Neighbourhoods checked.
    pub fn checked(&self) -> u64 {
        self.vertices + self.edges + self.crossings
    }
    /// Adds another report.
    pub fn absorb(&mut self, o: Report) {
        self.meshes += o.meshes;
        self.vertices += o.vertices;
        self.edges += o.edges;
        self.crossings += o.crossings;
        self.separated_crossings += o.separated_crossings;
        self.skipped += o.skipped;
        self.beyond_bounds += o.beyond_bounds;
        self.disagreements.extend(o.disagreements);
        self.not_in_catalogue.extend(o.not_in_catalogue);
        self.entries_seen.extend(o.entries_seen);
        for (k, v) in o.by_type {
            *self.by_type.entry(k).or_default() += v;
        }
    }
}

/// Catalogue lookup by (kind, parameter, canonical signature).
pub struct Membership<'a> {
    cat: &'a Catalogue,
    index: std::collections::HashMap<(Kind, u32, u32, RawSignature), usize>,
}

impl<'a> Membership<'a> {
    /// Indexes `cat`.
    pub fn new(cat: &'a Catalogue) -> Self {
        let index = cat
            .entries
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let key = match e.kind {
                    Kind::Edge => (Kind::Edge, e.k.unwrap_or(0), 0),
                    Kind::Crossing => (Kind::Crossing, e.k.unwrap_or(0), e.m.unwrap_or(0)),
                    Kind::Vertex => (Kind::Vertex, e.n.unwrap_or(0), 0),
                };
                ((key.0, key.1, key.2, e.signature.graph.clone()), i)
            })
            .collect();
        Membership { cat, index }
    }

    fn within(&self, kind: Kind, a: u32, b: u32) -> bool {
        let bd = &self.cat.bounds;
        match kind {
            Kind::Edge => a == 0 || 2 * a <= bd.edge_degree,
            Kind::Crossing => b <= bd.crossing_type,
            Kind::Vertex => a <= bd.vertex_degree,
        }
    }
}

fn partner_array(p: &[Partner]) -> Option<Vec<u8>> {
    p.iter().map(|x| match x { Partner::Exit(j) => Some(*j as u8), Partner::Boundary => None }).collect()
}

/// Compares engine and oracle on every singular simplex of one mesh.
pub fn verify_mesh(cx: &Complex, map: &BivariateMap, cat: Option<&Membership>) -> Result<Report> {
    let mesh = BivariateMesh::new(cx, map)?;
    let sv = survey(&mesh)?;
    let mut r = Report { meshes: 1, skipped: sv.skipped_boundary as u64, ..Report::default() };
    let check = |r: &mut Report, simplex: String, kind: Kind, a: u32, b: u32, engine: RawSignature, oracle: &RawSignature, label: String| {
        let (e, g) = (engine.canonical(), oracle.canonical());
        if e != g {
            r.disagreements.push(Failure {
                simplex: simplex.clone(),
                what: format!("engine predicts {} but the walk fibers give {}", e.to_text(), g.to_text()),
            });
        }
        *r.by_type.entry(label).or_default() += 1;
        if let Some(m) = cat {
            if !m.within(kind, a, b) {
                r.beyond_bounds += 1;
            } else if let Some(&i) = m.index.get(&(kind, a, b, g.clone())) {
                r.entries_seen.insert(m.cat.entries[i].id.clone());
            } else {
                r.not_in_catalogue.push(Failure { simplex, what: format!("{} is within the bounds but not in the catalogue", g.to_text()) });
            }
        }
    };
    for v in &sv.vertices {
        let Some(o) = partner_array(&v.outer.partner) else {
            r.skipped += 1;
            continue;
        };
        r.vertices += 1;
        let sf = StarFiber::new(&v.sphere, &v.dtp);
        let name = format!("vertex {}", v.outer.center);
        if sf.exits.iter().map(|&t| t as usize).collect::<Vec<_>>() != v.outer.exit_triangles {
            r.disagreements.push(Failure { simplex: name, what: "exit triangles differ".into() });
            continue;
        }
        let mut ev = VertexEvaluator::new(&sf);
        let Some(engine) = ev.signature(&o) else {
            r.disagreements.push(Failure { simplex: name, what: "engine sees no Jacobi edge".into() });
            continue;
        };
        if cx.is_orientable() && !joins_opposite(&o, |x| sf.exit_positive[x]) {
            r.disagreements.push(Failure { simplex: name.clone(), what: "non-orientable outer pairing in an orientable mesh".into() });
        }
        let jt = crate::jacobi::VertexType::canonical(&v.jacobi_type.iter().map(|&k| k as u8).collect::<Vec<_>>());
        check(&mut r, name, Kind::Vertex, v.sphere.n() as u32, 0, engine, &v.signature, format!("vertex n={} {jt}", v.sphere.n()));
    }
    for e in &sv.edges {
        let Some(o) = partner_array(&e.outer.partner) else {
            r.skipped += 1;
            continue;
        };
        let k = e.outer.ty.k.unwrap_or(0) as usize;
        r.edges += 1;
        let [a, b] = e.outer.ty.link.edge;
        let engine = if k == 0 {
            edge_signature(0, 1, 0)
        } else {
            edge_signature(k as u8, count_cycles(&inner_above(k), &o), count_cycles(&inner_below(k), &o))
        };
        if cx.is_orientable() && k > 0 && !(0..o.len()).all(|x| x % 2 != o[x] as usize % 2) {
            r.disagreements.push(Failure { simplex: format!("edge {a}-{b}"), what: "non-orientable outer pairing in an orientable mesh".into() });
        }
        check(&mut r, format!("edge {a}-{b}"), Kind::Edge, k as u32, 0, engine, &e.signature, format!("edge k={k}"));
    }
    for c in &sv.crossings {
        let Some(o) = partner_array(&c.outer.partner) else {
            r.skipped += 1;
            continue;
        };
        let (k, m) = (c.outer.edges[0].k.unwrap_or(0) as usize, c.outer.edges[1].k.unwrap_or(0) as usize);
        let [a, b] = c.outer.edges[0].link.edge;
        let [p, q] = c.outer.edges[1].link.edge;
        let name = format!("crossing {a}-{b} x {p}-{q}");
        if k == 0 || m == 0 {
            r.separated_crossings += 1;
            continue;
        }
        let counts = counts_direct(k, m, &o);
        if counts.connected() != (c.outer.center_components == 1) {
            r.disagreements.push(Failure {
                simplex: name,
                what: format!("engine says connected = {}, the fiber over the crossing has {} components", counts.connected(), c.outer.center_components),
            });
            continue;
        }
        if !counts.connected() {
            r.separated_crossings += 1;
            continue;
        }
        r.crossings += 1;
        let (k1, m1) = (k.min(m), k.max(m));
        check(&mut r, name, Kind::Crossing, k1 as u32, m1 as u32, crossing_signature(k as u8, m as u8, &counts), &c.signature, format!("crossing ({k1},{m1})"));
    }
    Ok(r)
}
