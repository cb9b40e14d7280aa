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
//! Loading checks that the manifest lists the shards of everything its
//! certificates count, that every shard is a regular file inside the manifest's
//! folder of the manifest's size (never reading more, and bounding what it
//! inflates to), every shard's hash before decompressing it, that its entries are
//! of its kind and degree with the ids, classes and names their signatures give,
//! and — when every shard is loaded — the content hash of the assembled
//! catalogue, so a split catalogue is checked as strictly as a single file, and a
//! partial load as far as it can be without the other shards (issue 27).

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

/// A shard may inflate to at most this many times its compressed size: the
/// published shards inflate 1–29 times (`vertices-9.json.gz`, 41 MB, is 1.2 GB of
/// JSON), and gzip reaches about 1000 times on repetitive input, so a small
/// hostile shard could otherwise fill [`MAX_SHARD_BYTES`] (issue 27, item 2).
const MAX_INFLATION: u64 = 64;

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

/// Writes `cat` as a manifest and shards into the folder `dir`, as one: into a new
/// folder beside it that then replaces it ([`crate::io::write_dir_atomic`]), so a
/// failure (a full disk while the manifest is written) leaves a split catalogue
/// already there loading as before (issue 27, item 6). An existing `dir` must be
/// empty or hold a split catalogue ([`check_replaceable`]). Returns the manifest.
pub fn split(cat: &Catalogue, dir: &Path) -> Result<Manifest> {
    check_replaceable(dir)?;
    crate::io::write_dir_atomic(dir, |fresh| write_split(cat, fresh))
}

/// Refuses to replace a folder that holds anything but a split catalogue's files
/// (`manifest.json` and `*.json.gz`): `--out ~/data` must not swap away a folder
/// of the user's.
fn check_replaceable(dir: &Path) -> Result<()> {
    let Ok(list) = std::fs::read_dir(dir) else { return Ok(()) };
    let names: Vec<String> = list
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<std::io::Result<_>>()
        .map_err(|e| Error::io(dir, e))?;
    let foreign = |n: &&String| n.as_str() != "manifest.json" && !n.ends_with(".json.gz");
    let is_split = names.is_empty() || names.iter().any(|n| n == "manifest.json");
    match names.iter().find(foreign) {
        Some(n) => Err(Error::Input(format!(
            "{}: holds {n}, which is no file of a split catalogue; give a new or empty folder, or one holding a split catalogue (it is replaced)",
            dir.display()
        ))),
        None if !is_split => Err(Error::Input(format!(
            "{}: holds shards but no manifest.json; give a new or empty folder, or one holding a split catalogue",
            dir.display()
        ))),
        None => Ok(()),
    }
}

/// [`split`]'s files, written into the new folder `dir`.
fn write_split(cat: &Catalogue, dir: &Path) -> Result<Manifest> {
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
    let m = parse_manifest(&text, &file.display().to_string())?;
    let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok((m, dir))
}

/// A manifest from its text (the file `name`): its format and schema checked,
/// and that it lists a shard for everything its certificates count
/// ([`check_coverage`]). The manifest reader's byte-level half, which the fuzz
/// target `catalog_manifest` drives.
pub fn parse_manifest(text: &str, name: &str) -> Result<Manifest> {
    let m: Manifest = serde_json::from_str(text)
        .map_err(|e| Error::Catalog(format!("{name}: not a catalogue manifest (line {}): {e}", e.line())))?;
    if m.format != MANIFEST_FORMAT {
        return Err(Error::Catalog(format!("{name}: format '{}' is not '{MANIFEST_FORMAT}'", m.format)));
    }
    if m.schema_version != super::SCHEMA_VERSION {
        return Err(super::json::unsupported(m.schema_version as u64, name));
    }
    check_coverage(&m, name)?;
    Ok(m)
}

/// Loads the shards `want(kind, degree)` selects. With every shard loaded the
/// result is the whole catalogue, checked by its content hash; otherwise the
/// entries of the chosen shards, each shard checked by its file hash, and the
/// second value is `false`.
pub fn load(path: &Path, want: &dyn Fn(Kind, Option<u32>) -> bool) -> Result<(Catalogue, bool)> {
    let (m, dir) = read_manifest(path)?;
    let manifest_name = path.display().to_string();
    let mut entries = Vec::new();
    // Each loaded shard's file name and range of `entries`.
    let mut loaded: Vec<(String, std::ops::Range<usize>)> = Vec::new();
    let mut complete = true;
    for s in &m.shards {
        if !want(s.kind, s.degree) {
            complete = false;
            continue;
        }
        let name = dir.join(&s.file).display().to_string();
        let list = decode_shard(&read_shard(&dir, s, &manifest_name)?, s, &name)?;
        loaded.push((name, entries.len()..entries.len() + list.len()));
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
    let cat = if complete { checked(cat, &manifest_name)? } else { check_structure(&cat, &manifest_name).map(|_| cat)? };
    // A partial load checks no content hash, and a shard's hash is only its
    // manifest's word, so ids, classes and names are re-derived from the
    // signatures on every load, as `catalog merge` does (issue 27, item 3); after
    // `check_structure`, which makes the signatures safe to read.
    for (file, range) in loaded {
        super::build::check_derived(&cat.entries[range]).map_err(|m| Error::Catalog(format!("{file}: {m}")))?;
    }
    Ok((cat, complete))
}

/// The entries of shard `s` from the bytes of its file `name`: their SHA-256
/// against the manifest's, inflated within bounds ([`inflate`]), parsed, as many
/// as the manifest says, each of the shard's kind and degree. What a loaded
/// shard is checked for beyond (ids, classes and names re-derived from the
/// signatures) needs the catalogue's structure checked first ([`load`]). The
/// shard reader's byte-level half, which the fuzz target `catalog_shard` drives.
pub fn decode_shard(bytes: &[u8], s: &Shard, name: &str) -> Result<Vec<Entry>> {
    let h = sha256_hex(bytes);
    if h != s.sha256 {
        return Err(Error::Catalog(format!(
            "{name}: SHA-256 {h} is not the manifest's {}: the shard was modified or corrupted",
            s.sha256
        )));
    }
    let text = inflate(bytes, name)?;
    let list: Vec<Entry> = serde_json::from_str(&text)
        .map_err(|e| Error::Catalog(format!("{name}: malformed shard at line {}: {e}", e.line())))?;
    if list.len() as u64 != s.entries {
        return Err(Error::Catalog(format!("{name}: {} entries, the manifest says {}", list.len(), s.entries)));
    }
    if let Some(e) = list.iter().find(|e| !s.holds(e)) {
        return Err(Error::Catalog(format!("{name}: entry {} is not of this shard's kind and degree", e.id)));
    }
    Ok(list)
}

/// Checks that the manifest lists a shard for every kind and degree its
/// certificates count entries of (issue 27, item 3): without the record, a census
/// would report the missing kind's neighbourhoods as MISSING from a complete
/// catalogue instead of failing. Kinds and degrees without entries (vertices
/// reaching `∂M` of degree 4, for one) have no shard.
fn check_coverage(m: &Manifest, name: &str) -> Result<()> {
    for ((kind, p, q), want) in super::verify::multiplicity_targets(&m.certificates) {
        let degree = per_degree(kind).then_some(p);
        let listed = m.shards.iter().any(|s| s.kind == kind && s.degree == degree);
        if want.is_some_and(|w| w > 0) && !listed {
            return Err(Error::Catalog(format!(
                "{name}: no shard of kind {}{} is listed, but the certificates count entries of {} {p}/{q}: \
                 the manifest does not cover its bounds",
                kind.as_str(),
                degree.map(|d| format!(" degree {d}")).unwrap_or_default(),
                kind.as_str()
            )));
        }
    }
    Ok(())
}

/// The bytes of shard `s` of the manifest `manifest` in `dir`, read only if the
/// record names a regular file inside the catalogue's folder (issue 27, item 2):
/// a relative path without `..`, not leaving the folder through a symlink, not a
/// device, FIFO or folder (opened without blocking, so a FIFO cannot hang the
/// load), exactly the manifest's `bytes` long, and never more read than that.
fn read_shard(dir: &Path, s: &Shard, manifest: &str) -> Result<Vec<u8>> {
    let path = shard_path(dir, s, manifest)?;
    let name = path.display().to_string();
    let f = open_regular(&path).map_err(|e| Error::io(&path, e))?;
    let meta = f.metadata().map_err(|e| Error::io(&path, e))?;
    let len = meta.len();
    if !meta.is_file() {
        return Err(Error::Catalog(format!(
            "{name}: not a regular file (a device, FIFO or folder); a shard of {manifest} must be a file"
        )));
    }
    if len != s.bytes {
        return Err(Error::Catalog(format!(
            "{name}: {len} bytes, but {manifest} says {}: the shard was modified or truncated",
            s.bytes
        )));
    }
    let mut bytes = Vec::with_capacity(len as usize);
    // One byte more than the manifest's size shows a file that grew since.
    f.take(s.bytes + 1).read_to_end(&mut bytes).map_err(|e| Error::io(&path, e))?;
    if bytes.len() as u64 != s.bytes {
        return Err(Error::Catalog(format!(
            "{name}: {} bytes read, but {manifest} says {}: the shard changed while it was read",
            bytes.len(),
            s.bytes
        )));
    }
    Ok(bytes)
}

/// The path of shard `s`: its `file` taken relative to the catalogue's folder
/// `dir`, with every symlink resolved, which must stay inside `dir`. A missing
/// file is an error naming its remedy ([`missing_shard`]).
fn shard_path(dir: &Path, s: &Shard, manifest: &str) -> Result<PathBuf> {
    use std::path::Component;
    let rel = Path::new(&s.file);
    if s.file.is_empty() || !rel.components().all(|c| matches!(c, Component::Normal(_))) {
        return Err(Error::Catalog(format!(
            "{manifest}: shard file '{}' must be a path inside the catalogue's folder (relative, without '.' or '..')",
            s.file
        )));
    }
    let dir = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    let root = dir.canonicalize().map_err(|e| Error::io(dir, e))?;
    let joined = dir.join(rel);
    let real = match joined.canonicalize() {
        Ok(p) => p,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(missing_shard(&joined, s)),
        Err(e) => return Err(Error::io(&joined, e)),
    };
    if !real.starts_with(&root) {
        return Err(Error::Catalog(format!(
            "{}: leads to {}, outside the catalogue's folder {}: a shard of {manifest} must be a file in its folder",
            joined.display(),
            real.display(),
            root.display()
        )));
    }
    Ok(real)
}

/// The error for a shard listed in the manifest but not in its folder, with the
/// remedy: the degree-9 vertex shard is the one `scripts/regenerate-degree-9`
/// makes (README, "Catalogue"); any other comes with the catalogue's folder.
fn missing_shard(file: &Path, s: &Shard) -> Error {
    let what = format!(
        "{} entries of kind {}{}",
        s.entries,
        s.kind.as_str(),
        s.degree.map(|d| format!(", degree {d}")).unwrap_or_default()
    );
    let remedy = if s.kind == Kind::Vertex && s.degree == Some(9) {
        "make it with scripts/regenerate-degree-9".to_string()
    } else {
        "restore it from where the catalogue's folder came from (catalog/v2/split is in the repository: \
         git checkout -- catalog/v2/split)"
            .to_string()
    };
    Error::Catalog(format!(
        "{}: this shard of the manifest is missing ({what}); {remedy}, or load a catalogue without it",
        file.display()
    ))
}

/// Opens `path` for reading without following a final symlink and without
/// blocking (a FIFO opens at once and is then refused as not a regular file).
fn open_regular(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(&mut o, libc::O_NOFOLLOW | libc::O_NONBLOCK);
    o.open(path)
}

/// The gzip'd JSON of a shard as text, at most [`MAX_INFLATION`] times its
/// compressed size and [`MAX_SHARD_BYTES`].
fn inflate(bytes: &[u8], name: &str) -> Result<String> {
    let limit = (bytes.len() as u64).saturating_mul(MAX_INFLATION).min(MAX_SHARD_BYTES);
    let mut text = Vec::new();
    flate2::read::GzDecoder::new(bytes)
        .take(limit + 1)
        .read_to_end(&mut text)
        .map_err(|e| Error::Catalog(format!("{name}: not gzip'd JSON: {e}")))?;
    if text.len() as u64 > limit {
        return Err(Error::Catalog(format!(
            "{name}: inflates to more than {limit} bytes ({MAX_INFLATION} times its size): not a shard reebcat wrote"
        )));
    }
    String::from_utf8(text).map_err(|e| Error::Catalog(format!("{name}: not UTF-8 text: {e}")))
}
