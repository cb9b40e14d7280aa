//! Data types of the catalogue file, schema version [`SCHEMA_VERSION`].
//!
//! Every field is always present (no skipped fields) so the binary codec, which
//! is positional, reads exactly what the JSON says.
//!
//! The file types are generic over the signature graph `G` only so that schema-1
//! files, whose graphs predate the singular mark, load through the same code
//! ([`super::legacy`]); everything else uses the default, [`RawSignature`].

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::signature::RawSignature;
pub use crate::site::{Kind, Site};

/// What loading needs of a stored signature graph: a structural check and its
/// text form (which the file repeats and loading compares).
pub trait GraphForm: Serialize + DeserializeOwned + Clone {
    /// Partners and marks in range (see [`RawSignature::validate`]).
    fn check(&self) -> Result<(), String>;
    /// The text form stored beside the graph.
    fn text(&self) -> String;
    /// For an entry of a marked kind ([`Kind::is_marked`]), whose stored text is
    /// the canonical *marked* signature: that `text` parses, is canonical, and
    /// its graph without marks is `self`.
    fn check_marked(&self, text: &str) -> Result<(), String>;
}

impl GraphForm for RawSignature {
    fn check(&self) -> Result<(), String> {
        self.validate()
    }
    fn text(&self) -> String {
        self.to_text()
    }
    fn check_marked(&self, text: &str) -> Result<(), String> {
        let m = crate::signature::MarkedSignature::from_text(text)?;
        if m.graph != *self {
            return Err("the marked signature text and the graph disagree".into());
        }
        if m.canonical()? != m {
            return Err("the marked signature is not canonical".into());
        }
        Ok(())
    }
}

/// The schema version this build writes. Version 2 marks the singular node of
/// every Jacobi region (THEORY §4.5); version 1 files are read by
/// [`super::legacy`] for inspection and migration.
pub const SCHEMA_VERSION: u32 = 2;

/// A whole catalogue file.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Catalogue<G = RawSignature> {
    /// Always [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// The program that wrote it.
    pub generator: Generator,
    /// The enumeration bounds.
    pub bounds: Bounds,
    /// `"I/N"` when this is one part of a split run, else `null`.
    pub part: Option<String>,
    /// Conventions a reader needs to interpret the entries.
    pub conventions: Vec<String>,
    /// Counting certificates (THEORY §6).
    pub certificates: Certificates,
    /// The entries, sorted by kind, parameters and canonical signature.
    pub entries: Vec<Entry<G>>,
    /// SHA-256 (hex) of the canonical JSON of every other field.
    pub content_sha256: String,
}

/// A catalogue's top-level fields without its entries, and how many entries it
/// has: what the catalogue index answers from a split catalogue's manifest alone
/// (`catalog::lookup::Index::header`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Header {
    pub schema_version: u32,
    pub generator: Generator,
    pub bounds: Bounds,
    pub part: Option<String>,
    pub conventions: Vec<String>,
    pub certificates: Certificates,
    pub content_sha256: String,
    /// The number of entries.
    pub entries: u64,
}

impl<G> Catalogue<G> {
    /// The catalogue's [`Header`].
    pub fn header(&self) -> Header {
        Header {
            schema_version: self.schema_version,
            generator: self.generator.clone(),
            bounds: self.bounds,
            part: self.part.clone(),
            conventions: self.conventions.clone(),
            certificates: self.certificates.clone(),
            content_sha256: self.content_sha256.clone(),
            entries: self.entries.len() as u64,
        }
    }
}

/// Who wrote the file.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Generator {
    pub name: String,
    pub version: String,
}

/// Enumeration bounds.
///
/// The two boundary bounds are left out of the JSON form when 0 (no boundary
/// kinds), so files written before the boundary kinds keep their bytes and content
/// hash; the binary form always holds them (`catalog::codec`, format byte 2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Bounds {
    /// Vertices of degree `4..=vertex_degree`.
    pub vertex_degree: u32,
    /// Edges of degree `<= edge_degree`, i.e. types `k <= edge_degree / 2`.
    pub edge_degree: u32,
    /// Crossings of edge types `2 <= k <= m <= crossing_type`.
    pub crossing_type: u32,
    /// Interior edges reaching `∂M` of types `2 <= k <= edge_boundary_type`
    /// (proofs/boundary.md, Theorem B5); 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub edge_boundary_type: u32,
    /// Interior crossings reaching `∂M` of types `2 <= k <= m` with
    /// `2k + 2m <= crossing_boundary_points` exit points (Lemma B6); 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub crossing_boundary_points: u32,
    /// Edges of `∂M` with `j ≠ 1` side changes, `j <= boundary_edge_sides`
    /// (Lemma B7; `j = 0` the fold without exit points); 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub boundary_edge_sides: u32,
    /// Crossings with an edge of `∂M` (Lemma B11) whose two edges have exit points
    /// (interior types `k >= 2`, boundary types `j >= 2`), at most
    /// `boundary_crossing_points` of them in all; 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub boundary_crossing_points: u32,
    /// Interior vertices of degree `4..=vertex_boundary_degree` whose outer fiber
    /// reaches `∂M` (Lemma B10); 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub vertex_boundary_degree: u32,
    /// Vertices of `∂M` of degree `3..=boundary_vertex_degree` (disk links,
    /// Lemma B9); 0: none.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub boundary_vertex_degree: u32,
}

fn is_zero(x: &u32) -> bool {
    *x == 0
}

impl Bounds {
    /// Whether an enumeration with these bounds covers `site`: every class of a
    /// covered site is an entry (the catalogue is complete there).
    pub fn contains(&self, site: &Site) -> bool {
        match *site {
            Site::Edge { k } => k == 0 || 2 * u64::from(k) <= u64::from(self.edge_degree),
            Site::Crossing { m, .. } => m <= self.crossing_type,
            Site::Vertex { n } => n <= self.vertex_degree,
            Site::EdgeBoundary { k } => (2..=self.edge_boundary_type).contains(&k),
            Site::CrossingBoundary { k, m } => {
                k >= 2 && 2 * (u64::from(k) + u64::from(m)) <= u64::from(self.crossing_boundary_points)
            }
            Site::BoundaryEdge { j } => self.boundary_edge_sides > 0 && j != 1 && j <= self.boundary_edge_sides,
            Site::BoundaryCrossing { a, b } => {
                let exits = |l: u32| -> Option<(u32, bool)> {
                    let l = u8::try_from(l).ok()?;
                    match crate::jacobi::boundary_type_of_label(l) {
                        Some(j) => (j >= 2).then_some((u32::from(j), true)),
                        None => (l >= 2).then_some((2 * u32::from(l), false)),
                    }
                };
                match (exits(a), exits(b)) {
                    (Some((p, ba)), Some((q, bb))) => (ba || bb) && p + q <= self.boundary_crossing_points,
                    _ => false,
                }
            }
            Site::VertexBoundary { n } => (4..=self.vertex_boundary_degree).contains(&n),
            Site::BoundaryVertex { n } => (3..=self.boundary_vertex_degree).contains(&n),
        }
    }

    /// Whether any boundary kind is enumerated.
    pub fn has_boundary_kinds(&self) -> bool {
        self.edge_boundary_type > 0
            || self.crossing_boundary_points > 0
            || self.boundary_edge_sides > 0
            || self.boundary_crossing_points > 0
            || self.vertex_boundary_degree > 0
            || self.boundary_vertex_degree > 0
    }

    /// Whether entries of `kind` are enumerated at all (some site of the kind is
    /// covered): a catalogue without them has nothing to say about its sites.
    pub fn catalogues(&self, kind: Kind) -> bool {
        match kind {
            Kind::Edge | Kind::Crossing | Kind::Vertex => true,
            Kind::EdgeBoundary => self.edge_boundary_type >= 2,
            Kind::CrossingBoundary => self.crossing_boundary_points >= 8,
            Kind::BoundaryEdge => self.boundary_edge_sides > 0,
            Kind::BoundaryCrossing => self.boundary_crossing_points >= 4,
            Kind::VertexBoundary => self.vertex_boundary_degree >= 4,
            Kind::BoundaryVertex => self.boundary_vertex_degree >= 3,
        }
    }
}

/// Raw configurations that give a class, by orientability of their outer pairing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Multiplicity {
    pub orientable: u64,
    pub non_orientable: u64,
}

/// The canonical signature graph, in text and structured form.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Signature<G = RawSignature> {
    /// [`RawSignature::to_text`] of the canonical form.
    pub text: String,
    /// The canonical form itself.
    pub graph: G,
}

/// One representative input that produces the class.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Representative {
    /// Vertex: the link sphere as sorted triangles `a b c;…`; edges, crossings: a description.
    pub domain: String,
    /// Vertex: the DTP half word; otherwise empty.
    pub dtp: String,
    /// The outer pairing as pairs of exit-point indices.
    pub pairing: Vec<[u8; 2]>,
}

/// One catalogue entry: a class of local neighbourhood.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Entry<G = RawSignature> {
    /// Stable id derived from kind, parameters and canonical signature.
    pub id: String,
    /// Readable name in the thesis's style.
    pub name: String,
    pub kind: Kind,
    /// Edge type (edges); type of the first edge (crossings).
    pub k: Option<u32>,
    /// Type of the second edge (crossings).
    pub m: Option<u32>,
    /// Vertex degree (vertices).
    pub n: Option<u32>,
    /// Vertex Jacobi type, e.g. `(0,2)`; for edges and crossings the labels too.
    pub jacobi_type: String,
    /// Component counts per region of the walk, in walk order `R0, J0, R1, J1, …`.
    pub sheets: Vec<u32>,
    /// Whether some orientable outer pairing realises it.
    pub orientable: bool,
    pub multiplicity: Multiplicity,
    /// Id of the degree-independent class: equal signature graphs share it.
    pub class: String,
    /// For a vertex whose neighbourhood is that of a point on a Jacobi edge (a
    /// Jacobi curve passing through the vertex), the edge entry's id.
    pub equivalent_to: Option<String>,
    pub signature: Signature<G>,
    pub representative: Representative,
    /// What removing each sheet turns the entry into (THEORY §5, thesis Fig. 11.1),
    /// one record per regular node of the canonical signature, in walk order.
    pub transitions: Vec<Transition>,
}

impl<G> Entry<G> {
    /// The site of a tally's group key `(kind, a, b)` (as `catalog::build::group_key`
    /// makes them from entries).
    pub fn site_of_key(key: (Kind, u32, u32)) -> Site {
        let (kind, a, b) = key;
        let (k, m, n) = match kind {
            Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => (None, None, Some(a)),
            _ => (Some(a), Some(b), None),
        };
        site_of(kind, k, m, n)
    }

    /// The entry's kind and parameters.
    pub fn site(&self) -> Site {
        site_of(self.kind, self.k, self.m, self.n)
    }
}

fn site_of(kind: Kind, k: Option<u32>, m: Option<u32>, n: Option<u32>) -> Site {
    {
        match kind {
            Kind::Edge => Site::Edge { k: k.unwrap_or(0) },
            Kind::Crossing => Site::crossing(k.unwrap_or(0), m.unwrap_or(0)),
            Kind::Vertex => Site::Vertex { n: n.unwrap_or(0) },
            Kind::EdgeBoundary => Site::EdgeBoundary { k: k.unwrap_or(0) },
            Kind::CrossingBoundary => Site::crossing_boundary(k.unwrap_or(0), m.unwrap_or(0)),
            Kind::VertexBoundary => Site::VertexBoundary { n: n.unwrap_or(0) },
            Kind::BoundaryVertex => Site::BoundaryVertex { n: n.unwrap_or(0) },
            Kind::BoundaryEdge => Site::BoundaryEdge { j: k.unwrap_or(0) },
            Kind::BoundaryCrossing => Site::BoundaryCrossing { a: k.unwrap_or(0), b: m.unwrap_or(0) },
        }
    }
}

/// The simplification transition of removing one sheet: the regular node `node`
/// of region `R_region` of the entry's canonical signature (see `catalog::simplify`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Transition {
    /// Index `i` of the regular region `R_i`.
    pub region: u32,
    /// Index of the node within `R_i` (canonical order).
    pub node: u32,
    /// Ids of every entry (any kind or degree) whose canonical signature is the
    /// result; empty when the result is no entry.
    pub result: Vec<String>,
    /// Whether the result is a single regular sheet (no Jacobi region left).
    pub regular: bool,
}

impl Transition {
    /// Removal is permitted when the result is an entry or a regular sheet.
    pub fn permitted(&self) -> bool {
        self.regular || !self.result.is_empty()
    }
}

/// Certificates of one edge type.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EdgeCert {
    pub k: u32,
    /// `(2k − 1)!!`.
    pub pairings: u64,
    /// Orbits of the dihedral group of order `4k`, and Σ orbit sizes (= pairings).
    pub dihedral_orbits: Option<u64>,
    pub orbit_sum: Option<u64>,
}

/// Certificates of one crossing type pair.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct CrossingCert {
    pub k: u32,
    pub m: u32,
    /// `(2k + 2m − 1)!!`.
    pub pairings: u64,
    /// Pairings with no outer arc between the edges (no Reeb space singularity).
    pub separated: u64,
    pub group_order: Option<u64>,
    pub orbits: Option<u64>,
    pub orbit_sum: Option<u64>,
}

/// Certificates of one sphere type.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SphereCert {
    /// The sphere as sorted triangles.
    pub sphere: String,
    /// Order of its automorphism group (orientation-reversing included).
    pub automorphisms: u64,
    /// DTP orbits under the automorphism group, and Σ orbit sizes
    /// (must be `(n − 1)! 2^(n − 2)`).
    pub dtp_orbits: u64,
    pub dtp_orbit_sum: u64,
    /// Raw (labelled DTP, outer pairing) configurations: Σ (e − 1)!! over labelled DTPs.
    pub raw_configurations: u64,
}

/// Certificates of one vertex degree.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct VertexCert {
    pub n: u32,
    /// Sphere types on `n` vertices (OEIS A000109).
    pub spheres: u64,
    /// `(n − 1)! 2^(n − 2)`, labelled canonical DTPs per labelled sphere.
    pub dtps_per_sphere: u64,
    pub per_sphere: Vec<SphereCert>,
    /// Raw configurations in total, and those whose vertex has no Jacobi edge.
    pub raw_configurations: u64,
    pub jacobi_free: u64,
    /// Jacobi-free configurations with more than one fiber component nearby.
    pub jacobi_free_multi_component: u64,
    /// Regular-edge directions where components did not map one-to-one (must be 0).
    pub regular_ray_violations: u64,
}

/// Certificates of one edge type with partial outer pairings (proofs/boundary.md,
/// Lemmas B1, B4).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EdgeBoundaryCert {
    pub k: u32,
    /// `T(2k)`, the partial pairings (involutions) of the `2k` exit points.
    pub partial_pairings: u64,
    /// Of them, the `(2k − 1)!!` perfect pairings (the closed kind `edge`).
    pub perfect: u64,
    /// `4k`, the dihedral group's order; its orbits on the partial pairings and
    /// Σ orbit sizes (must be `partial_pairings`).
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Certificates of one crossing type pair with partial outer pairings
/// (proofs/boundary.md, Lemma B6).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct CrossingBoundaryCert {
    pub k: u32,
    pub m: u32,
    /// `T(2k + 2m)`, of which `(2k + 2m − 1)!!` perfect.
    pub partial_pairings: u64,
    pub perfect: u64,
    /// Pairings with a point to `∂M` whose edges no exit–exit pair joins:
    /// `T(2k)·T(2m) − (2k − 1)!!(2m − 1)!!` (Lemma B6 (3)).
    pub separated: u64,
    /// `|D_2k × D_2m|`, doubled for `k = m`; orbits and Σ orbit sizes.
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Certificates of one type `j` of edges of `∂M` (proofs/boundary.md, Lemma B7).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BoundaryEdgeCert {
    pub j: u32,
    /// `T(j)`, the partial pairings of the `j` exit points (Lemma B1).
    pub partial_pairings: u64,
    /// The path's reversal for even `j > 0` (order 2), else the identity; its
    /// orbits and Σ orbit sizes (must be `partial_pairings`).
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Certificates of one crossing with an edge of `∂M` (Lemma B11), its edges by
/// Jacobi label `a <= b` (an interior type, or `jacobi::boundary_label(j)`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BoundaryCrossingCert {
    pub a: u32,
    pub b: u32,
    /// The exit points of both edges (`2k` interior, `j` in `∂M`).
    pub points: u32,
    /// `T(points)`, and those whose singular fibers stay apart.
    pub partial_pairings: u64,
    pub separated: u64,
    /// Order of the product of the edges' groups (with their exchange when equal);
    /// orbits and Σ orbit sizes (must be `partial_pairings`).
    pub group_order: u64,
    pub orbits: u64,
    pub orbit_sum: u64,
}

/// Certificates of one degree of a vertex kind meeting `∂M` (Lemmas B9, B10):
/// the interior vertices reaching `∂M` (links: sphere types) or the vertices of
/// `∂M` (links: disk types).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BoundaryVertexCert {
    pub n: u32,
    /// Link types on `n` vertices.
    pub links: u64,
    /// `(n − 1)!·2^(n−2)` canonical DTPs per labelled link.
    pub dtps_per_link: u64,
    /// DTP orbits in all, and Burnside's count of them (must be equal).
    pub orbits: u64,
    pub orbits_by_burnside: u64,
    /// `Σ_link Σ_orbit |orbit| · T(e)` over every partial pairing of the `e` exit
    /// triangles (perfect ones included).
    pub raw_configurations: u64,
    /// Stars (link × DTP, weighted) without a Jacobi direction.
    pub jacobi_free: u64,
    /// Distinct reduced star fibers evaluated.
    pub reduced_fibers: u64,
    /// Sector-rule and regular-ray violations (must be 0).
    pub violations: u64,
}

/// All certificates. The boundary rows are left out of the JSON form when empty
/// (as [`Bounds`]' boundary fields).
#[derive(Clone, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Certificates {
    pub edges: Vec<EdgeCert>,
    pub crossings: Vec<CrossingCert>,
    pub vertices: Vec<VertexCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub edge_boundary: Vec<EdgeBoundaryCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub crossing_boundary: Vec<CrossingBoundaryCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub boundary_edge: Vec<BoundaryEdgeCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub boundary_crossing: Vec<BoundaryCrossingCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub vertex_boundary: Vec<BoundaryVertexCert>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub boundary_vertex: Vec<BoundaryVertexCert>,
}
