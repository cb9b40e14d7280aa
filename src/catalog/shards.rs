//! The published catalogue split by kind and degree (docs/CATALOG.md, "Split
//! form"): a manifest with the catalogue's header and one gzip'd JSON shard per
//! kind and vertex degree, each with its SHA-256, so that every file stays small
//! enough for a repository and a reader loads only the shards it needs.
//!
//! * `manifest.json`: `format`, then the header fields of a catalogue file
//!   (schema, generator, bounds, conventions, certificates, the content hash of
//!   the whole catalogue) and `shards`: `{file, kind, degree, entries, bytes,
//!   sha256}`.
//! * `edges.json.gz`, `crossings.json.gz`, `vertices-<n>.json.gz`, and for the
//!   boundary kinds `edges-boundary.json.gz`, `crossings-boundary.json.gz`: a JSON
//!   array of entries, one per line, in catalogue order.
//!
//! Loading checks every shard's hash before decompressing it, that its entries are
//! of its kind and degree, and — when every shard is loaded — the content hash of
//! the assembled catalogue, so a split catalogue is checked as strictly as a
//! single file.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::json::{check_structure, checked, content_hash, sha256_hex};
use super::model::{Bounds, Catalogue, Certificates, Entry, Generator, Kind};
use crate::error::{Error, Result};

/// The `format` of a manifest.
pub const MANIFEST_FORMAT: &str = "reebcat catalogue manifest";

/// Decompressed shards larger than this are refused (a corrupt or hostile file).
const MAX_SHARD_BYTES: u64 = 4 << 30;

/// The manifest of a split catalogue.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Manifest {
    pub format: String,
    pub schema_version: u32,
    pub generator: Generator,
    pub bounds: Bounds,
    pub part: Option<String>,
    pub conventions: Vec<String>,
    pub certificates: Certificates,
    /// The content hash of the whole catalogue ([`content_hash`]).
    pub content_sha256: String,
    pub shards: Vec<Shard>,
}

/// One shard file.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// File name, relative to the manifest.
    pub file: String,
    pub kind: Kind,
    /// Vertex degree for vertex shards; `None` for the edge and crossing shards.
    pub degree: Option<u32>,
    pub entries: u64,
    /// Size of the compressed file.
    pub bytes: u64,
    /// SHA-256 of the compressed file.
    pub sha256: String,
}

impl Shard {
    fn holds(&self, e: &Entry) -> bool {
        e.kind == self.kind && (!per_degree(self.kind) || e.n == self.degree)
    }
}

/// A shard's kind and, for the vertex kinds, degree.
type ShardKey = (Kind, Option<u32>);

/// Whether a kind's entries are split into one shard per vertex degree: the
/// vertex kinds (`vertex`, `vertex_boundary`, `boundary_vertex`), which run to
/// 10⁵–10⁶ entries per degree.
pub fn per_degree(kind: Kind) -> bool {
    matches!(kind, Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex)
}

fn shard_key(e: &Entry) -> ShardKey {
    (e.kind, if per_degree(e.kind) { e.n } else { None })
}

fn shard_file(kind: Kind, degree: Option<u32>) -> String {
    match (kind, degree) {
        (Kind::Edge, _) => "edges.json.gz".into(),
        (Kind::Crossing, _) => "crossings.json.gz".into(),
        (Kind::Vertex, d) => format!("vertices-{}.json.gz", d.unwrap_or(0)),
        (Kind::EdgeBoundary, _) => "edges-boundary.json.gz".into(),
        (Kind::CrossingBoundary, _) => "crossings-boundary.json.gz".into(),
        (Kind::VertexBoundary, d) => format!("vertices-boundary-{}.json.gz", d.unwrap_or(0)),
        (Kind::BoundaryVertex, d) => format!("boundary-vertices-{}.json.gz", d.unwrap_or(0)),
        (Kind::BoundaryEdge, _) => "boundary-edges.json.gz".into(),
        (Kind::BoundaryCrossing, _) => "boundary-crossings.json.gz".into(),
    }
}

/// Whether `bytes` (the start of a file is enough) are a manifest.
pub fn is_manifest(bytes: &[u8]) -> bool {
    let head = &bytes[..bytes.len().min(256)];
    String::from_utf8_lossy(head).contains(&format!("\"format\": \"{MANIFEST_FORMAT}\""))
}

/// Writes `cat` as a manifest and shards into `dir` (created if missing), each
/// file atomically. Returns the manifest.
pub fn split(cat: &Catalogue, dir: &Path) -> Result<Manifest> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let mut groups: Vec<(ShardKey, Vec<&Entry>)> = Vec::new();
    for e in &cat.entries {
        match groups.last_mut() {
            Some((k, list)) if *k == shard_key(e) => list.push(e),
            _ => groups.push((shard_key(e), vec![e])),
        }
    }
    let mut shards = Vec::new();
    for ((kind, degree), entries) in groups {
        let file = shard_file(kind, degree);
        if shards.iter().any(|s: &Shard| s.file == file) {
            return Err(Error::Catalog(format!("{file}: the catalogue's entries are not sorted by kind and degree")));
        }
        let lines: Vec<String> =
            entries.iter().map(|e| serde_json::to_string(e).expect("entries serialise")).collect();
        let text = format!("[\n{}\n]\n", lines.join(",\n"));
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        gz.write_all(text.as_bytes()).and_then(|_| gz.flush()).map_err(|e| Error::Internal(format!("gzip: {e}")))?;
        let bytes = gz.finish().map_err(|e| Error::Internal(format!("gzip: {e}")))?;
        crate::io::write_atomic(&dir.join(&file), &bytes)?;
        shards.push(Shard {
            file,
            kind,
            degree,
            entries: entries.len() as u64,
            bytes: bytes.len() as u64,
            sha256: sha256_hex(&bytes),
        });
    }
    let manifest = Manifest {
        format: MANIFEST_FORMAT.into(),
        schema_version: cat.schema_version,
        generator: cat.generator.clone(),
        bounds: cat.bounds,
        part: cat.part.clone(),
        conventions: cat.conventions.clone(),
        certificates: cat.certificates.clone(),
        content_sha256: content_hash(cat),
        shards,
    };
    let text = serde_json::to_string_pretty(&manifest).expect("manifests serialise") + "\n";
    crate::io::write_atomic(&dir.join("manifest.json"), text.as_bytes())?;
    Ok(manifest)
}

/// Reads a manifest (`path` is the file or its folder).
pub fn read_manifest(path: &Path) -> Result<(Manifest, PathBuf)> {
    let file = if path.is_dir() { path.join("manifest.json") } else { path.to_path_buf() };
    let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
    let name = file.display().to_string();
    let m: Manifest = serde_json::from_str(&text)
        .map_err(|e| Error::Catalog(format!("{name}: not a catalogue manifest (line {}): {e}", e.line())))?;
    if m.format != MANIFEST_FORMAT {
        return Err(Error::Catalog(format!("{name}: format '{}' is not '{MANIFEST_FORMAT}'", m.format)));
    }
    if m.schema_version != super::SCHEMA_VERSION {
        return Err(super::json::unsupported(m.schema_version as u64, &name));
    }
    let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok((m, dir))
}

/// Loads the shards `want(kind, degree)` selects. With every shard loaded the
/// result is the whole catalogue, checked by its content hash; otherwise the
/// entries of the chosen shards, each shard checked by its file hash, and the
/// second value is `false`.
pub fn load(path: &Path, want: &dyn Fn(Kind, Option<u32>) -> bool) -> Result<(Catalogue, bool)> {
    let (m, dir) = read_manifest(path)?;
    let mut entries = Vec::new();
    let mut complete = true;
    for s in &m.shards {
        if !want(s.kind, s.degree) {
            complete = false;
            continue;
        }
        let file = dir.join(&s.file);
        let name = file.display().to_string();
        let bytes = match std::fs::read(&file) {
            Ok(b) => b,
            // Shards too large for the repository are listed in its manifest but made
            // by a script (README, "Catalogue").
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(Error::Catalog(format!(
                    "{name}: this shard of the manifest is not here ({} entries{}); make it with \
                     scripts/regenerate-degree-9, or load a catalogue without it",
                    s.entries,
                    s.degree.map(|d| format!(", {} degree {d}", s.kind.as_str())).unwrap_or_default()
                )))
            }
            Err(e) => return Err(Error::io(&file, e)),
        };
        let h = sha256_hex(&bytes);
        if h != s.sha256 {
            return Err(Error::Catalog(format!(
                "{name}: SHA-256 {h} is not the manifest's {}: the shard was modified or corrupted",
                s.sha256
            )));
        }
        let mut text = String::new();
        flate2::read::GzDecoder::new(bytes.as_slice())
            .take(MAX_SHARD_BYTES)
            .read_to_string(&mut text)
            .map_err(|e| Error::Catalog(format!("{name}: not gzip'd UTF-8 JSON: {e}")))?;
        let list: Vec<Entry> = serde_json::from_str(&text)
            .map_err(|e| Error::Catalog(format!("{name}: malformed shard at line {}: {e}", e.line())))?;
        if list.len() as u64 != s.entries {
            return Err(Error::Catalog(format!("{name}: {} entries, the manifest says {}", list.len(), s.entries)));
        }
        if let Some(e) = list.iter().find(|e| !s.holds(e)) {
            return Err(Error::Catalog(format!("{name}: entry {} is not of this shard's kind and degree", e.id)));
        }
        entries.extend(list);
    }
    let cat = Catalogue {
        schema_version: m.schema_version,
        generator: m.generator,
        bounds: m.bounds,
        part: m.part,
        conventions: m.conventions,
        certificates: m.certificates,
        entries,
        content_sha256: m.content_sha256,
    };
    let name = path.display().to_string();
    if complete {
        Ok((checked(cat, &name)?, true))
    } else {
        check_structure(&cat, &name)?;
        Ok((cat, false))
    }
}
