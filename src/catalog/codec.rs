//! The binary catalogue form: a magic header, then bincode 2 (standard config)
//! of the same [`Catalogue`] value as the JSON. This is the only module that
//! names bincode, so the codec can be swapped without touching anything else.
//!
//! bincode is positional, and the JSON form leaves the boundary bounds and
//! certificate rows out when empty (`model::Bounds`, `model::Certificates`), so
//! the binary form goes through the wire types below, which hold every field.
//! The format byte after `REEBCAT` says which layout follows: 1, the layout
//! before the boundary kinds (still read: `catalog/v1/catalogue.bin` and any
//! file written before), 2, with the interior boundary kinds `edge_boundary` and
//! `crossing_boundary` (still read), 3, with the kinds of `∂M` and the vertices
//! reaching it as well (written now).

use serde::{Deserialize, Serialize};

use super::json::{checked, unsupported, Loaded};
use super::model::{
    BoundaryCrossingCert, BoundaryEdgeCert, BoundaryVertexCert, Bounds, Catalogue, Certificates, CrossingBoundaryCert, CrossingCert, EdgeBoundaryCert, EdgeCert, Entry,
    Generator, GraphForm, VertexCert, SCHEMA_VERSION,
};
use crate::error::{Error, Result};

/// File magic: `REEBCAT` and the format byte written, 3.
pub const MAGIC: &[u8; 8] = b"REEBCAT\x03";
/// The magic of format 2 (the interior boundary kinds only), still read.
pub const MAGIC_V2: &[u8; 8] = b"REEBCAT\x02";
/// The magic of format 1 (no boundary fields), still read.
pub const MAGIC_V1: &[u8; 8] = b"REEBCAT\x01";

/// Whether `bytes` look like the binary form (either format byte).
pub fn is_binary(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC) || bytes.starts_with(MAGIC_V2) || bytes.starts_with(MAGIC_V1)
}

/// The bounds with every field (format 2).
#[derive(Serialize, Deserialize)]
struct WireBounds {
    vertex_degree: u32,
    edge_degree: u32,
    crossing_type: u32,
    edge_boundary_type: u32,
    crossing_boundary_points: u32,
}

/// The certificates with every field (format 2).
#[derive(Serialize, Deserialize)]
struct WireCertificates<E, X, V, EB, XB> {
    edges: E,
    crossings: X,
    vertices: V,
    edge_boundary: EB,
    crossing_boundary: XB,
}

/// The bounds with every field (format 3).
#[derive(Serialize, Deserialize)]
struct WireBounds3 {
    vertex_degree: u32,
    edge_degree: u32,
    crossing_type: u32,
    edge_boundary_type: u32,
    crossing_boundary_points: u32,
    boundary_edge_sides: u32,
    boundary_crossing_points: u32,
    vertex_boundary_degree: u32,
    boundary_vertex_degree: u32,
}

/// The certificates with every field (format 3).
#[derive(Serialize, Deserialize)]
struct WireCertificates3<E, X, V, EB, XB, BE, BX, VB> {
    edges: E,
    crossings: X,
    vertices: V,
    edge_boundary: EB,
    crossing_boundary: XB,
    boundary_edge: BE,
    boundary_crossing: BX,
    vertex_boundary: VB,
    boundary_vertex: VB,
}

/// Format 1's bounds and certificates: the closed kinds only.
#[derive(Serialize, Deserialize)]
struct WireBounds1 {
    vertex_degree: u32,
    edge_degree: u32,
    crossing_type: u32,
}
#[derive(Serialize, Deserialize)]
struct WireCertificates1 {
    edges: Vec<EdgeCert>,
    crossings: Vec<CrossingCert>,
    vertices: Vec<VertexCert>,
}

/// `Catalogue`'s fields in its order, bounds and certificates as `B`, `C`.
#[derive(Serialize, Deserialize)]
struct Wire<B, C, P, S, N> {
    schema_version: u32,
    generator: Generator,
    bounds: B,
    part: P,
    conventions: S,
    certificates: C,
    entries: N,
    content_sha256: String,
}

/// Encodes `cat` (format 3).
pub fn encode(cat: &Catalogue) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    out.extend_from_slice(&SCHEMA_VERSION.to_le_bytes());
    let (b, c) = (&cat.bounds, &cat.certificates);
    let wire = Wire {
        schema_version: cat.schema_version,
        generator: cat.generator.clone(),
        bounds: WireBounds3 {
            vertex_degree: b.vertex_degree,
            edge_degree: b.edge_degree,
            crossing_type: b.crossing_type,
            edge_boundary_type: b.edge_boundary_type,
            crossing_boundary_points: b.crossing_boundary_points,
            boundary_edge_sides: b.boundary_edge_sides,
            boundary_crossing_points: b.boundary_crossing_points,
            vertex_boundary_degree: b.vertex_boundary_degree,
            boundary_vertex_degree: b.boundary_vertex_degree,
        },
        part: &cat.part,
        conventions: &cat.conventions,
        certificates: WireCertificates3 {
            edges: &c.edges,
            crossings: &c.crossings,
            vertices: &c.vertices,
            edge_boundary: &c.edge_boundary,
            crossing_boundary: &c.crossing_boundary,
            boundary_edge: &c.boundary_edge,
            boundary_crossing: &c.boundary_crossing,
            vertex_boundary: &c.vertex_boundary,
            boundary_vertex: &c.boundary_vertex,
        },
        entries: &cat.entries,
        content_sha256: cat.content_sha256.clone(),
    };
    let body = bincode::serde::encode_to_vec(&wire, bincode::config::standard()).expect("catalogue encodes");
    out.extend_from_slice(&body);
    out
}

type Owned3<G> = Wire<
    WireBounds3,
    WireCertificates3<
        Vec<EdgeCert>,
        Vec<CrossingCert>,
        Vec<VertexCert>,
        Vec<EdgeBoundaryCert>,
        Vec<CrossingBoundaryCert>,
        Vec<BoundaryEdgeCert>,
        Vec<BoundaryCrossingCert>,
        Vec<BoundaryVertexCert>,
    >,
    Option<String>,
    Vec<String>,
    Vec<Entry<G>>,
>;

impl<G> From<Owned3<G>> for Catalogue<G> {
    fn from(w: Owned3<G>) -> Catalogue<G> {
        let (b, c) = (w.bounds, w.certificates);
        Catalogue {
            schema_version: w.schema_version,
            generator: w.generator,
            bounds: Bounds {
                vertex_degree: b.vertex_degree,
                edge_degree: b.edge_degree,
                crossing_type: b.crossing_type,
                edge_boundary_type: b.edge_boundary_type,
                crossing_boundary_points: b.crossing_boundary_points,
                boundary_edge_sides: b.boundary_edge_sides,
                boundary_crossing_points: b.boundary_crossing_points,
                vertex_boundary_degree: b.vertex_boundary_degree,
                boundary_vertex_degree: b.boundary_vertex_degree,
            },
            part: w.part,
            conventions: w.conventions,
            certificates: Certificates {
                edges: c.edges,
                crossings: c.crossings,
                vertices: c.vertices,
                edge_boundary: c.edge_boundary,
                crossing_boundary: c.crossing_boundary,
                boundary_edge: c.boundary_edge,
                boundary_crossing: c.boundary_crossing,
                vertex_boundary: c.vertex_boundary,
                boundary_vertex: c.boundary_vertex,
            },
            entries: w.entries,
            content_sha256: w.content_sha256,
        }
    }
}

type Owned2<G> = Wire<
    WireBounds,
    WireCertificates<Vec<EdgeCert>, Vec<CrossingCert>, Vec<VertexCert>, Vec<EdgeBoundaryCert>, Vec<CrossingBoundaryCert>>,
    Option<String>,
    Vec<String>,
    Vec<Entry<G>>,
>;
type Owned1<G> = Wire<WireBounds1, WireCertificates1, Option<String>, Vec<String>, Vec<Entry<G>>>;

impl<G> From<Owned2<G>> for Catalogue<G> {
    fn from(w: Owned2<G>) -> Catalogue<G> {
        let (b, c) = (w.bounds, w.certificates);
        Catalogue {
            schema_version: w.schema_version,
            generator: w.generator,
            bounds: Bounds {
                vertex_degree: b.vertex_degree,
                edge_degree: b.edge_degree,
                crossing_type: b.crossing_type,
                edge_boundary_type: b.edge_boundary_type,
                crossing_boundary_points: b.crossing_boundary_points,
                ..Bounds::default()
            },
            part: w.part,
            conventions: w.conventions,
            certificates: Certificates {
                edges: c.edges,
                crossings: c.crossings,
                vertices: c.vertices,
                edge_boundary: c.edge_boundary,
                crossing_boundary: c.crossing_boundary,
                ..Certificates::default()
            },
            entries: w.entries,
            content_sha256: w.content_sha256,
        }
    }
}

impl<G> From<Owned1<G>> for Catalogue<G> {
    fn from(w: Owned1<G>) -> Catalogue<G> {
        let (b, c) = (w.bounds, w.certificates);
        Catalogue {
            schema_version: w.schema_version,
            generator: w.generator,
            bounds: Bounds {
                vertex_degree: b.vertex_degree,
                edge_degree: b.edge_degree,
                crossing_type: b.crossing_type,
                ..Bounds::default()
            },
            part: w.part,
            conventions: w.conventions,
            certificates: Certificates {
                edges: c.edges,
                crossings: c.crossings,
                vertices: c.vertices,
                ..Certificates::default()
            },
            entries: w.entries,
            content_sha256: w.content_sha256,
        }
    }
}

/// Decodes and checks a current-schema file (schema version, complete body,
/// content hash); a schema-1 file is refused.
pub fn decode(bytes: &[u8], name: &str) -> Result<Catalogue> {
    decode_any(bytes, name)?.current(name)
}

/// Decodes and checks a file of any schema this build reads.
pub fn decode_any(bytes: &[u8], name: &str) -> Result<Loaded> {
    if !is_binary(bytes) || bytes.len() < MAGIC.len() + 4 {
        return Err(Error::Catalog(format!(
            "{name}: not a binary reebcat catalogue"
        )));
    }
    let mut v = [0u8; 4];
    v.copy_from_slice(&bytes[8..12]);
    let format = bytes[7];
    match u32::from_le_bytes(v) {
        1 => Ok(Loaded::V1(body(bytes, name, format)?)),
        SCHEMA_VERSION => Ok(Loaded::Current(body(bytes, name, format)?)),
        v => Err(unsupported(u64::from(v), name)),
    }
}

fn body<G: GraphForm>(bytes: &[u8], name: &str, format: u8) -> Result<Catalogue<G>> {
    let decoded = match format {
        3 => decode_limited::<Owned3<G>>(&bytes[12..]).map(|(w, used)| (Catalogue::from(w), used)),
        2 => decode_limited::<Owned2<G>>(&bytes[12..]).map(|(w, used)| (Catalogue::from(w), used)),
        _ => decode_limited::<Owned1<G>>(&bytes[12..]).map(|(w, used)| (Catalogue::from(w), used)),
    };
    let (cat, used): (Catalogue<G>, usize) = decoded.map_err(|e| match e {
        bincode::error::DecodeError::LimitExceeded => Error::Catalog(format!(
            "{name}: corrupt binary catalogue: a length field claims more data than the file's {} bytes hold",
            bytes.len()
        )),
        e => Error::Catalog(format!("{name}: truncated or corrupt binary catalogue: {e}")),
    })?;
    if used != bytes.len() - 12 {
        return Err(Error::Catalog(format!(
            "{name}: {} trailing bytes after the catalogue",
            bytes.len() - 12 - used
        )));
    }
    checked(cat, name)
}

/// Decodes `body` with a bincode byte limit tied to its length, so that a corrupt
/// length field (a string of `u64::MAX` or `2^40` bytes) is an error before
/// anything is allocated, not a capacity-overflow panic or a terabyte allocation.
///
/// bincode claims, per decoded value, its in-memory size: at most 16 bytes for a
/// primitive (which took at least one byte of input) and `len` bytes for a string
/// of `len` input bytes, so a valid body never claims more than `16 · len`
/// (sequences are not claimed up front; serde caps their preallocation). The limit
/// is a const generic, so the smallest power-of-two tier above that is chosen.
type Decoded<T> = std::result::Result<(T, usize), bincode::error::DecodeError>;

fn decode_limited<T: serde::de::DeserializeOwned>(body: &[u8]) -> Decoded<T> {
    fn with<T: serde::de::DeserializeOwned, const N: usize>(body: &[u8]) -> Decoded<T> {
        bincode::serde::decode_from_slice(body, bincode::config::standard().with_limit::<N>())
    }
    match body.len().saturating_mul(16) {
        n if n <= 1 << 16 => with::<T, { 1 << 16 }>(body),
        n if n <= 1 << 20 => with::<T, { 1 << 20 }>(body),
        n if n <= 1 << 24 => with::<T, { 1 << 24 }>(body),
        n if n <= 1 << 28 => with::<T, { 1 << 28 }>(body),
        n if n <= 1 << 32 => with::<T, { 1 << 32 }>(body),
        n if n <= 1 << 36 => with::<T, { 1 << 36 }>(body),
        _ => with::<T, { 1 << 40 }>(body),
    }
}

/// Writes the binary form atomically.
pub fn save(path: &std::path::Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, &encode(cat))
}
