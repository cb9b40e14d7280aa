//! The JSON form of the catalogue and its content hash.
//!
//! `content_sha256` is the SHA-256 of the compact JSON of the catalogue with that
//! field set to the empty string. Loading checks, in order: well-formed JSON (a
//! truncated file fails here), the schema version, the structure, the hash, then
//! [`check_structure`] (well-formed signature graphs, unique ids).

use std::path::Path;

use rayon::prelude::*;
use sha2::{Digest, Sha256};

use super::legacy::V1Catalogue;
use super::model::{Catalogue, GraphForm, SCHEMA_VERSION};
use crate::error::{Error, Result};

/// A catalogue file of any schema this build reads.
#[derive(Clone, Debug)]
pub enum Loaded {
    /// Schema 2, the current one.
    Current(Catalogue),
    /// Schema 1: graphs without the singular mark ([`super::legacy`]).
    V1(V1Catalogue),
}

/// The error for a schema-1 file where schema 2 is needed.
pub fn predates_mark(name: &str) -> Error {
    Error::Catalog(format!(
        "{name}: schema version 1 predates the singular-node mark of signature graphs, so its classes and ids are coarser than today's; use a schema-2 catalogue (catalog/v2/catalogue.json), and catalog/v2/from-v1.json to translate stored v1 ids"
    ))
}

impl Loaded {
    /// The current-schema catalogue, or [`predates_mark`].
    pub fn current(self, name: &str) -> Result<Catalogue> {
        match self {
            Loaded::Current(c) => Ok(c),
            Loaded::V1(_) => Err(predates_mark(name)),
        }
    }
}

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let d = Sha256::digest(bytes);
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// The content hash of `cat` (ignoring its current `content_sha256`).
///
/// The JSON of the catalogue with `content_sha256` empty is streamed into the hash
/// entry by entry ([`ContentHasher`]): a degree-9 catalogue is about 2 GB of JSON,
/// too much to clone or buffer.
pub fn content_hash<G: GraphForm>(cat: &Catalogue<G>) -> String {
    let mut h = ContentHasher::new(
        cat.schema_version,
        &cat.generator,
        &cat.bounds,
        &cat.part,
        &cat.conventions,
        &cat.certificates,
    );
    for e in &cat.entries {
        h.entry(&serde_json::to_vec(e).expect("entries serialise"));
    }
    h.finish()
}

/// The content hash of a catalogue fed one entry at a time, in catalogue order,
/// each as its compact JSON (`serde_json::to_vec`): the hash of the compact JSON
/// of the whole catalogue with `content_sha256` empty, without the catalogue in
/// memory (the index build of a split catalogue checks it this way,
/// `catalog::indexed`).
pub struct ContentHasher {
    hash: Sha256,
    entries: u64,
    suffix: Vec<u8>,
}

impl ContentHasher {
    /// A hasher for a catalogue with these top-level fields.
    pub fn new(
        schema_version: u32,
        generator: &super::model::Generator,
        bounds: &super::model::Bounds,
        part: &Option<String>,
        conventions: &[String],
        certificates: &super::model::Certificates,
    ) -> ContentHasher {
        /// `Catalogue`'s fields in its order, with no entries and the hash field empty.
        #[derive(serde::Serialize)]
        struct Unsealed<'a> {
            schema_version: u32,
            generator: &'a super::model::Generator,
            bounds: &'a super::model::Bounds,
            part: &'a Option<String>,
            conventions: &'a [String],
            certificates: &'a super::model::Certificates,
            entries: [(); 0],
            content_sha256: &'static str,
        }
        let view = Unsealed { schema_version, generator, bounds, part, conventions, certificates, entries: [], content_sha256: "" };
        let json = serde_json::to_vec(&view).expect("catalogue headers serialise");
        // The compact JSON ends in `"entries":[],"content_sha256":""}`: the entries go
        // between its brackets (a key inside a string would have escaped quotes).
        const TAIL: &[u8] = b"],\"content_sha256\":\"\"}";
        let split = json.len() - TAIL.len();
        debug_assert_eq!(&json[split..], TAIL);
        let mut hash = Sha256::new();
        hash.update(&json[..split]);
        ContentHasher { hash, entries: 0, suffix: TAIL.to_vec() }
    }

    /// Adds the next entry's compact JSON.
    pub fn entry(&mut self, json: &[u8]) {
        if self.entries > 0 {
            self.hash.update(b",");
        }
        self.hash.update(json);
        self.entries += 1;
    }

    /// The content hash, as lower-case hex.
    pub fn finish(mut self) -> String {
        self.hash.update(&self.suffix);
        self.hash.finalize().iter().map(|b| format!("{b:02x}")).collect()
    }
}

/// Sets `content_sha256`.
pub fn seal(cat: &mut Catalogue) {
    cat.content_sha256 = content_hash(cat);
}

/// Stable JSON text, keys in struct order (entries are already sorted): the
/// file's fields one per line, and each convention, certificate record and
/// entry compact on a line of its own, so the file greps and diffs by entry
/// and stays a third of the size of fully indented JSON. The content hash does
/// not depend on this layout.
pub fn to_json(cat: &Catalogue) -> String {
    let mut out = Vec::new();
    write_json(cat, &mut out).expect("writing into memory never fails");
    String::from_utf8(out).expect("JSON is UTF-8")
}

/// Writes [`to_json`]'s text to `w` a block of entries at a time: the entries of a
/// block are serialised on all threads, and the whole text (1.2 GB at vertex degree
/// 9) is never held in memory.
pub fn write_json(cat: &Catalogue, w: &mut dyn std::io::Write) -> std::io::Result<()> {
    /// Entries serialised together before they are written.
    const BLOCK: usize = 1 << 14;
    fn compact<T: serde::Serialize + ?Sized>(x: &T) -> String {
        serde_json::to_string(x).expect("catalogue serialises")
    }
    fn list<T: serde::Serialize + Sync>(items: &[T], indent: &str, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        if items.is_empty() {
            return w.write_all(b"[]");
        }
        w.write_all(b"[\n")?;
        for (b, block) in items.chunks(BLOCK).enumerate() {
            let lines: Vec<String> = block.par_iter().map(|x| format!("{indent}  {}", compact(x))).collect();
            for (i, line) in lines.iter().enumerate() {
                if b > 0 || i > 0 {
                    w.write_all(b",\n")?;
                }
                w.write_all(line.as_bytes())?;
            }
        }
        write!(w, "\n{indent}]")
    }
    let c = &cat.certificates;
    let field = |w: &mut dyn std::io::Write, k: &str, first: bool| -> std::io::Result<()> {
        write!(w, "{}  \"{k}\": ", if first { "{\n" } else { ",\n" })
    };
    field(w, "schema_version", true)?;
    w.write_all(compact(&cat.schema_version).as_bytes())?;
    field(w, "generator", false)?;
    w.write_all(compact(&cat.generator).as_bytes())?;
    field(w, "bounds", false)?;
    w.write_all(compact(&cat.bounds).as_bytes())?;
    field(w, "part", false)?;
    w.write_all(compact(&cat.part).as_bytes())?;
    field(w, "conventions", false)?;
    list(&cat.conventions, "  ", w)?;
    field(w, "certificates", false)?;
    w.write_all(b"{\n    \"edges\": ")?;
    list(&c.edges, "    ", w)?;
    w.write_all(b",\n    \"crossings\": ")?;
    list(&c.crossings, "    ", w)?;
    w.write_all(b",\n    \"vertices\": ")?;
    list(&c.vertices, "    ", w)?;
    // The boundary rows only when present, as serde writes them (model::Certificates).
    if !c.edge_boundary.is_empty() {
        w.write_all(b",\n    \"edge_boundary\": ")?;
        list(&c.edge_boundary, "    ", w)?;
    }
    if !c.crossing_boundary.is_empty() {
        w.write_all(b",\n    \"crossing_boundary\": ")?;
        list(&c.crossing_boundary, "    ", w)?;
    }
    if !c.boundary_edge.is_empty() {
        w.write_all(b",\n    \"boundary_edge\": ")?;
        list(&c.boundary_edge, "    ", w)?;
    }
    if !c.boundary_crossing.is_empty() {
        w.write_all(b",\n    \"boundary_crossing\": ")?;
        list(&c.boundary_crossing, "    ", w)?;
    }
    if !c.vertex_boundary.is_empty() {
        w.write_all(b",\n    \"vertex_boundary\": ")?;
        list(&c.vertex_boundary, "    ", w)?;
    }
    if !c.boundary_vertex.is_empty() {
        w.write_all(b",\n    \"boundary_vertex\": ")?;
        list(&c.boundary_vertex, "    ", w)?;
    }
    w.write_all(b"\n  }")?;
    field(w, "entries", false)?;
    list(&cat.entries, "  ", w)?;
    field(w, "content_sha256", false)?;
    w.write_all(compact(&cat.content_sha256).as_bytes())?;
    w.write_all(b"\n}\n")
}

/// Parses and checks a current-schema catalogue from JSON text; `name` labels errors.
pub fn from_json(text: &str, name: &str) -> Result<Catalogue> {
    from_json_any(text, name)?.current(name)
}

/// Parses and checks a catalogue of any schema this build reads.
pub fn from_json_any(text: &str, name: &str) -> Result<Loaded> {
    // The version first (a scan that keeps nothing else), then the typed value
    // straight from the text: several times faster than through a `Value`.
    #[derive(serde::Deserialize)]
    struct Version {
        schema_version: Option<serde_json::Value>,
    }
    let version: Version = serde_json::from_str(text).map_err(|e| {
        let what = if e.is_eof() { "truncated" } else { "malformed" };
        Error::Catalog(format!(
            "{name}: {what} JSON at line {} column {}: {e}",
            e.line(),
            e.column()
        ))
    })?;
    match version.schema_version.as_ref().and_then(|v| v.as_u64()) {
        Some(1) => Ok(Loaded::V1(checked_value(serde_json::from_str(text), 1, name)?)),
        Some(v) if v == SCHEMA_VERSION as u64 => {
            Ok(Loaded::Current(checked_value(serde_json::from_str(text), SCHEMA_VERSION, name)?))
        }
        Some(v) => Err(unsupported(v, name)),
        None => Err(Error::Catalog(format!("{name}: no schema_version: not a reebcat catalogue"))),
    }
}

/// The error for a schema version this build does not read.
pub fn unsupported(v: u64, name: &str) -> Error {
    Error::Catalog(format!(
        "{name}: schema version {v} is not supported (this reebcat reads versions 1 and {SCHEMA_VERSION})"
    ))
}

fn checked_value<G: GraphForm>(
    parsed: serde_json::Result<Catalogue<G>>,
    version: u32,
    name: &str,
) -> Result<Catalogue<G>> {
    let cat = parsed.map_err(|e| Error::Catalog(format!("{name}: does not match schema {version}: {e}")))?;
    checked(cat, name)
}

/// Checks the content hash, then [`check_structure`].
pub fn checked<G: GraphForm>(cat: Catalogue<G>, name: &str) -> Result<Catalogue<G>> {
    let h = content_hash(&cat);
    if h != cat.content_sha256 {
        return Err(Error::Catalog(format!(
            "{name}: content hash mismatch (file says {}, content is {h}): the file was modified or corrupted",
            cat.content_sha256
        )));
    }
    check_structure(&cat, name)?;
    Ok(cat)
}

/// Checks what the types cannot: every entry's signature graph is well formed
/// (partners in range, so later code may index by them), its text is its graph's,
/// ids are unique, and one class id names one signature. A file with a valid hash
/// can still have been written by a different program, so this runs on every load.
/// The last two also catch collisions of the truncated hashes ids are made of
/// (`catalog::build::entry_id`, `class_id`). Complexity: O(file size).
pub fn check_structure<G: GraphForm>(cat: &Catalogue<G>, name: &str) -> Result<()> {
    let mut ids = std::collections::HashSet::new();
    let mut classes: std::collections::HashMap<&str, &str> = std::collections::HashMap::new();
    for (i, e) in cat.entries.iter().enumerate() {
        let bad = |m: String| Error::Catalog(format!("{name}: entry {i} ({}): {m}", e.id));
        check_signature(e).map_err(bad)?;
        if !ids.insert(e.id.as_str()) {
            return Err(bad("duplicate id".into()));
        }
        let text = e.signature.text.as_str();
        if let Some(other) = classes.insert(e.class.as_str(), text).filter(|&t| t != text) {
            return Err(bad(format!("class id {} also names the signature {other}", e.class)));
        }
    }
    Ok(())
}

/// Checks that an entry's signature graph is well formed (partners in range, so
/// later code may index by them) and that its text is its graph's (for the
/// marked kinds: the canonical marked text of that graph, docs/CATALOG.md,
/// "Boundary kinds"); the message says what is wrong.
pub fn check_signature<G: GraphForm>(e: &super::model::Entry<G>) -> std::result::Result<(), String> {
    e.signature.graph.check().map_err(|m| format!("invalid signature graph: {m}"))?;
    if e.kind.is_marked() {
        e.signature.graph.check_marked(&e.signature.text).map_err(|m| format!("marked signature: {m}"))
    } else if e.signature.graph.text() != e.signature.text {
        Err("signature text and graph disagree".into())
    } else {
        Ok(())
    }
}

/// Writes the JSON form atomically.
pub fn save(path: &Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, to_json(cat).as_bytes())
}
