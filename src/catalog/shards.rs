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
//! * `index/`: the derived index of the shards ([`super::indexed`]), if built.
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
use super::summary::{site_counts, SiteCount};
use crate::error::{Error, Result};

/// The folder of the split form's derived index, beside the manifest (its files:
/// `catalog::indexed`). Named here, with the rest of the folder's layout, so that
/// the split form's rules need not import the index, which imports them.
pub const INDEX_DIR: &str = "index";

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

impl Manifest {
    /// The catalogue's top-level fields and entry count, from the manifest alone.
    pub fn header(&self) -> super::model::Header {
        super::model::Header {
            schema_version: self.schema_version,
            generator: self.generator.clone(),
            bounds: self.bounds,
            part: self.part.clone(),
            conventions: self.conventions.clone(),
            certificates: self.certificates.clone(),
            content_sha256: self.content_sha256.clone(),
            entries: self.shards.iter().map(|s| s.entries).sum(),
        }
    }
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
    /// The summary counts of the shard's sites ([`super::summary`]), so that
    /// `catalog summary` needs the manifest alone; checked against the entries on
    /// every load of the shard. Absent in manifests written before them.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub sites: Vec<SiteCount>,
}

impl Shard {
    /// Whether `e` is of this shard's kind and degree.
    pub fn holds(&self, e: &Entry) -> bool {
        e.kind == self.kind && (!per_degree(self.kind) || e.n == self.degree)
    }

    /// The shard's kind and degree as text: `vertex degree 9`, `edge`.
    pub fn what(&self) -> String {
        format!("{}{}", self.kind.as_str(), self.degree.map(|d| format!(" degree {d}")).unwrap_or_default())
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
/// (`manifest.json`, `*.json.gz` and the index folder `index`): `--out ~/data`
/// must not swap away a folder of the user's.
pub(crate) fn check_replaceable(dir: &Path) -> Result<()> {
    let Ok(list) = std::fs::read_dir(dir) else { return Ok(()) };
    let names: Vec<String> = list
        .map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect::<std::io::Result<_>>()
        .map_err(|e| Error::io(dir, e))?;
    let foreign = |n: &&String| {
        n.as_str() != "manifest.json" && !n.ends_with(".json.gz") && n.as_str() != INDEX_DIR
    };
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
pub(crate) fn write_split(cat: &Catalogue, dir: &Path) -> Result<Manifest> {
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
            sites: site_counts(entries.iter().copied()).into_iter().map(|(_, c)| c).collect(),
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

/// A manifest as read: the manifest, its catalogue's folder, the manifest file
/// and the SHA-256 of its bytes (which the index records, [`super::indexed`]).
#[derive(Clone, Debug)]
pub struct Opened {
    pub manifest: Manifest,
    pub dir: PathBuf,
    pub file: PathBuf,
    pub sha256: String,
}

impl Opened {
    /// The name errors give the catalogue (the path as given).
    pub fn name(&self) -> String {
        self.file.display().to_string()
    }
}

/// Reads a manifest (`path` is the file or its folder).
pub fn read_manifest(path: &Path) -> Result<(Manifest, PathBuf)> {
    let o = open(path)?;
    Ok((o.manifest, o.dir))
}

/// Reads and checks a manifest (`path` is the file or its folder): its format and
/// schema, and that it lists a shard for everything its certificates count
/// ([`check_coverage`]).
pub fn open(path: &Path) -> Result<Opened> {
    let file = if path.is_dir() { path.join("manifest.json") } else { path.to_path_buf() };
    let bytes = std::fs::read(&file).map_err(|e| Error::io(&file, e))?;
    let name = file.display().to_string();
    let text = std::str::from_utf8(&bytes).map_err(|_| Error::Catalog(format!("{name}: not UTF-8 text")))?;
    let m = parse_manifest(text, &name)?;
    let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok(Opened { manifest: m, dir, file, sha256: sha256_hex(&bytes) })
}

/// A manifest from its text (the file `name`): its format and schema checked,
/// and that it lists a shard for everything its certificates count
/// ([`check_coverage`]). The byte-level half of [`open`], which the fuzz target
/// `catalog_manifest` drives.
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
    let Opened { manifest: m, dir, .. } = open(path)?;
    let manifest_name = path.display().to_string();
    let mut entries = Vec::new();
    let mut complete = true;
    for s in &m.shards {
        if !want(s.kind, s.degree) {
            complete = false;
            continue;
        }
        entries.extend(load_shard(&dir, s, &manifest_name)?);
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
    // Each shard was checked on its own (`load_shard`); the ids and classes of
    // several must be unique together, and with every shard loaded the content
    // hash is that of the whole catalogue.
    let cat = if complete { checked(cat, &manifest_name)? } else { check_structure(&cat, &manifest_name).map(|_| cat)? };
    Ok((cat, complete))
}

/// The entries of shard `s` of the catalogue in `dir` (whose manifest errors call
/// `manifest`), with every check of the split form: a regular file inside the
/// folder of exactly the manifest's size ([`shard_bytes`]), its SHA-256 before it
/// is decompressed, bounded inflation, the entry count, every entry of the
/// shard's kind and degree, well-formed signatures and unique ids
/// ([`check_structure`]), and the ids, classes, names and derived fields its
/// signatures give ([`super::build::check_derived`]: a shard's hash is only its
/// manifest's word, issue 27, item 3), and the manifest's site counts.
pub fn load_shard(dir: &Path, s: &Shard, manifest: &str) -> Result<Vec<Entry>> {
    let (bytes, name) = shard_bytes(dir, s, manifest)?;
    decode_shard(&bytes, s, &name)
}

/// The entries of shard `s` from the compressed bytes of its file `name`, whose
/// SHA-256 [`shard_bytes`] has checked: every check of [`load_shard`] past the
/// file and its hash. The byte-level half of [`load_shard`], which the fuzz
/// target `catalog_shard` drives.
pub fn decode_shard(bytes: &[u8], s: &Shard, name: &str) -> Result<Vec<Entry>> {
    let mut list = Vec::with_capacity(usize::try_from(s.entries).unwrap_or(0).min(1 << 20));
    for_each_entry(bytes, &name, &mut |e| {
        list.push(e);
        Ok(())
    })?;
    if list.len() as u64 != s.entries {
        return Err(Error::Catalog(format!("{name}: {} entries, the manifest says {}", list.len(), s.entries)));
    }
    if let Some(e) = list.iter().find(|e| !s.holds(e)) {
        return Err(Error::Catalog(format!("{name}: entry {} is not of this shard's kind and degree", e.id)));
    }
    // `check_structure` first: it makes the signatures safe to read.
    let part = Catalogue {
        schema_version: super::SCHEMA_VERSION,
        generator: Generator { name: String::new(), version: String::new() },
        bounds: Bounds::default(),
        part: None,
        conventions: Vec::new(),
        certificates: Certificates::default(),
        entries: list,
        content_sha256: String::new(),
    };
    check_structure(&part, &name)?;
    super::build::check_derived(&part.entries).map_err(|m| Error::Catalog(format!("{name}: {m}")))?;
    let counted: Vec<SiteCount> = site_counts(&part.entries).into_iter().map(|(_, c)| c).collect();
    check_site_counts(s, &counted, &name)?;
    Ok(part.entries)
}

/// Checks the manifest's site counts of shard `s` (when it has them) against the
/// counts of its entries.
pub(crate) fn check_site_counts(s: &Shard, counted: &[SiteCount], name: &str) -> Result<()> {
    if s.sites.is_empty() {
        return Ok(());
    }
    if counted != s.sites {
        let at = counted.iter().zip(&s.sites).position(|(a, b)| a != b).unwrap_or(counted.len().min(s.sites.len()));
        return Err(Error::Catalog(format!(
            "{name}: the manifest's site counts are not those of its entries (site {} of {}: the manifest says {}, the entries give {}): the manifest was edited",
            at + 1,
            counted.len().max(s.sites.len()),
            s.sites.get(at).map(|c| serde_json::to_string(c).unwrap_or_default()).unwrap_or_else(|| "nothing".into()),
            counted.get(at).map(|c| serde_json::to_string(c).unwrap_or_default()).unwrap_or_else(|| "nothing".into()),
        )));
    }
    Ok(())
}

/// The compressed bytes of shard `s`, read with [`read_shard`]'s checks, and
/// checked against the manifest's SHA-256; with the shard's path for errors.
pub(crate) fn shard_bytes(dir: &Path, s: &Shard, manifest: &str) -> Result<(Vec<u8>, String)> {
    let bytes = read_shard(dir, s, manifest)?;
    let name = dir.join(&s.file).display().to_string();
    let h = sha256_hex(&bytes);
    if h != s.sha256 {
        return Err(Error::Catalog(format!(
            "{name}: SHA-256 {h} is not the manifest's {}: the shard was modified or corrupted",
            s.sha256
        )));
    }
    Ok((bytes, name))
}

/// Calls `f` on every entry of a shard's gzip'd JSON array, in order, parsing
/// as it inflates (the 1.2 GB of JSON of the degree-9 shard are never held
/// whole), at most [`MAX_INFLATION`] times the compressed size and
/// [`MAX_SHARD_BYTES`]; any JSON layout of the array is read. `name` labels
/// errors; an error of `f` stops the parse and is returned.
pub(crate) fn for_each_entry(bytes: &[u8], name: &str, f: &mut dyn FnMut(Entry) -> Result<()>) -> Result<u64> {
    use serde::de::{Deserializer, Error as _, SeqAccess, Visitor};
    let limit = (bytes.len() as u64).saturating_mul(MAX_INFLATION).min(MAX_SHARD_BYTES);
    let read = std::cell::Cell::new(0u64);
    let inflated = Counted { inner: flate2::read::GzDecoder::new(bytes).take(limit + 1), read: &read };
    let mut de = serde_json::Deserializer::from_reader(std::io::BufReader::with_capacity(1 << 16, inflated));
    struct Each<'f> {
        f: &'f mut dyn FnMut(Entry) -> Result<()>,
        stopped: &'f mut Option<Error>,
    }
    impl<'de> Visitor<'de> for Each<'_> {
        type Value = u64;
        fn expecting(&self, out: &mut std::fmt::Formatter) -> std::fmt::Result {
            out.write_str("a JSON array of catalogue entries")
        }
        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<u64, A::Error> {
            let mut n = 0;
            while let Some(e) = seq.next_element::<Entry>()? {
                if let Err(x) = (self.f)(e) {
                    *self.stopped = Some(x);
                    return Err(A::Error::custom("stopped"));
                }
                n += 1;
            }
            Ok(n)
        }
    }
    let mut stopped = None;
    let parsed = de.deserialize_seq(Each { f, stopped: &mut stopped }).and_then(|n| de.end().map(|()| n));
    if let Some(e) = stopped {
        return Err(e);
    }
    if read.get() > limit {
        return Err(Error::Catalog(format!(
            "{name}: inflates to more than {limit} bytes ({MAX_INFLATION} times its size): not a shard reebcat wrote"
        )));
    }
    parsed.map_err(|e| {
        if e.is_io() {
            Error::Catalog(format!("{name}: not gzip'd JSON: {e}"))
        } else {
            Error::Catalog(format!("{name}: malformed shard at line {}: {e}", e.line()))
        }
    })
}

/// A reader that counts the bytes it passes on.
struct Counted<'c, R> {
    inner: R,
    read: &'c std::cell::Cell<u64>,
}

impl<R: Read> Read for Counted<'_, R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read.set(self.read.get() + n as u64);
        Ok(n)
    }
}

/// Checks that the manifest lists a shard for every kind and degree its
/// certificates count entries of (issue 27, item 3): without the record, a census
/// would report the missing kind's neighbourhoods as MISSING from a complete
/// catalogue instead of failing. Kinds and degrees without entries (vertices
/// reaching `∂M` of degree 4, for one) have no shard.
pub(crate) fn check_coverage(m: &Manifest, name: &str) -> Result<()> {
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
pub(crate) fn read_shard(dir: &Path, s: &Shard, manifest: &str) -> Result<Vec<u8>> {
    let path = file_inside(dir, &s.file, manifest, "shard file", &|joined| missing_shard(joined, s))?;
    let f = open_sized(&path, s.bytes, manifest, "shard")?;
    let name = path.display().to_string();
    let mut bytes = Vec::with_capacity(s.bytes as usize);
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

/// Opens the regular file `path` (a `what` of `manifest`: `shard`, `index file`),
/// which must be exactly `bytes` long: no device, FIFO or folder (opened without
/// blocking, [`open_regular`]).
pub(crate) fn open_sized(path: &Path, bytes: u64, manifest: &str, what: &str) -> Result<std::fs::File> {
    let name = path.display().to_string();
    let f = open_regular(path).map_err(|e| Error::io(path, e))?;
    let meta = f.metadata().map_err(|e| Error::io(path, e))?;
    let len = meta.len();
    if !meta.is_file() {
        return Err(Error::Catalog(format!(
            "{name}: not a regular file (a device, FIFO or folder); every {what} of {manifest} must be a file"
        )));
    }
    if len != bytes {
        return Err(Error::Catalog(format!(
            "{name}: {len} bytes, but {manifest} says {bytes}: the {what} was modified or truncated"
        )));
    }
    Ok(f)
}

/// The path of `file` (a `what` of `manifest`) taken relative to the folder
/// `dir`, with every symlink resolved, which must stay inside `dir`; a missing
/// file is the error `missing` makes of the path.
pub(crate) fn file_inside(
    dir: &Path,
    file: &str,
    manifest: &str,
    what: &str,
    missing: &dyn Fn(&Path) -> Error,
) -> Result<PathBuf> {
    use std::path::Component;
    let rel = Path::new(file);
    if file.is_empty() || !rel.components().all(|c| matches!(c, Component::Normal(_))) {
        return Err(Error::Catalog(format!(
            "{manifest}: {what} '{file}' must be a path inside the catalogue's folder (relative, without '.' or '..')"
        )));
    }
    let dir = if dir.as_os_str().is_empty() { Path::new(".") } else { dir };
    let root = dir.canonicalize().map_err(|e| Error::io(dir, e))?;
    let joined = dir.join(rel);
    let real = match joined.canonicalize() {
        Ok(p) => p,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(missing(&joined)),
        Err(e) => return Err(Error::io(&joined, e)),
    };
    if !real.starts_with(&root) {
        return Err(Error::Catalog(format!(
            "{}: leads to {}, outside the catalogue's folder {}: every {what} of {manifest} must be a file in its folder",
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
pub(crate) fn open_regular(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(&mut o, libc::O_NOFOLLOW | libc::O_NONBLOCK);
    o.open(path)
}
