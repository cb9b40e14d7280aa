//! Writing the index of a split catalogue from its shards: `reebcat catalog
//! index DIR` ([`build`]), `reebcat catalog index DIR --check` ([`check`]), and
//! `reebcat catalog split` / `extend --split` ([`split`], shards and index in one
//! folder swap).
//!
//! The build reads every shard with the checks of a full load — file, size and
//! SHA-256, bounded inflation, every entry well formed, of its shard, with the
//! id, class, name and derived fields its signature gives, ids unique and one
//! class id per signature across the catalogue, the manifest's site counts, and
//! the whole catalogue's content hash — streaming each shard (the degree-9 one
//! inflates to 1.2 GB of JSON, never held whole). The output is deterministic:
//! the same shards give the same bytes.

use std::collections::{HashMap, HashSet};
use std::io::Write;
use std::path::Path;

use rayon::prelude::*;

use super::format::{key_of, sha256, Block, Head, Page, BLOCK_BYTES, MAGIC, MAX_BLOCK_BYTES, MAX_INFLATION, PAGE_PAIRS};
use super::table::hex;
use super::{rebuild_hint, table_file, IndexManifest, TableRecord, INDEX_DIR, INDEX_FORMAT, INDEX_MANIFEST, INDEX_VERSION};
use crate::catalog::build::{base_name_of, derived_mismatch, group_key, letter_names, GroupKey};
use crate::catalog::json::{check_signature, ContentHasher};
use crate::catalog::model::{Catalogue, Entry};
use crate::catalog::shards::{self, Manifest, Opened, Shard};
use crate::catalog::summary::SiteCounter;
use crate::error::{Error, Result};
use crate::signature::RawSignature;

/// Entries checked together on all threads.
const BATCH: usize = 1 << 12;

/// Builds the index of the split catalogue at `dir` (its folder or manifest) into
/// `DIR/index`, written beside and swapped in whole ([`crate::io::write_dir_atomic`]):
/// a failure leaves an index already there as it was. Returns the index manifest.
pub fn build(dir: &Path) -> Result<IndexManifest> {
    let opened = shards::open(dir)?;
    let folder = super::folder(&opened.dir);
    check_replaceable(&folder)?;
    crate::io::write_dir_atomic(&folder, |fresh| {
        write_index(&opened, &mut |file, bytes| crate::io::write_atomic(&fresh.join(file), bytes))
    })
}

/// Checks the index of the split catalogue at `dir` by building it again from
/// the shards and comparing every file byte for byte (and that the index folder
/// holds nothing else); the first difference is the error.
pub fn check(dir: &Path) -> Result<IndexManifest> {
    let opened = shards::open(dir)?;
    if super::open(&opened)?.is_none() {
        return Err(Error::Input(format!(
            "{}: has no index to check; build it with `reebcat catalog index {}`",
            opened.dir.display(),
            dir.display()
        )));
    }
    let hint = rebuild_hint(&opened.dir);
    let mut written = HashSet::new();
    let manifest = opened.name();
    let im = write_index(&opened, &mut |file, bytes| {
        let rel = format!("{INDEX_DIR}/{file}");
        let missing = |p: &Path| Error::Catalog(format!("{}: missing from the index; {hint}", p.display()));
        let path = shards::file_inside(&opened.dir, &rel, &manifest, "index file", &missing)?;
        let f = shards::open_regular(&path).map_err(|e| Error::io(&path, e))?;
        let mut have = Vec::with_capacity(bytes.len());
        // One byte more than the build's shows a longer file.
        std::io::Read::read_to_end(&mut std::io::Read::take(f, bytes.len() as u64 + 1), &mut have)
            .map_err(|e| Error::io(&path, e))?;
        if have != bytes {
            let i = have.iter().zip(bytes).position(|(a, b)| a != b).unwrap_or(have.len().min(bytes.len()));
            return Err(Error::Catalog(format!(
                "{}: differs from the index its shards give (first at byte {i}; the build gives {} bytes); {hint}",
                path.display(),
                bytes.len()
            )));
        }
        written.insert(file.to_string());
        Ok(())
    })?;
    let folder = super::folder(&opened.dir);
    for name in list(&folder)? {
        if !written.contains(&name) {
            return Err(Error::Catalog(format!("{}: holds {name}, which is no file of the index; {hint}", folder.display())));
        }
    }
    Ok(im)
}

/// Writes `cat` in the split form with its index into the folder `dir`, as one:
/// shards, manifest and index are written into a new folder beside it that then
/// replaces it ([`shards::split`]'s rules for an existing `dir`).
pub fn split(cat: &Catalogue, dir: &Path) -> Result<Manifest> {
    shards::check_replaceable(dir)?;
    crate::io::write_dir_atomic(dir, |fresh| {
        let m = shards::write_split(cat, fresh)?;
        let opened = shards::open(fresh)?;
        let folder = super::folder(fresh);
        std::fs::create_dir(&folder).map_err(|e| Error::io(&folder, e))?;
        write_index(&opened, &mut |file, bytes| crate::io::write_atomic(&folder.join(file), bytes))?;
        Ok(m)
    })
}

/// Copies the split catalogue at `src` (its folder or manifest) into the folder
/// `dest` with its index, as one ([`crate::io::write_dir_atomic`]): the
/// manifest's bytes as they are, every shard read with the checks of a load
/// (inside its folder, of the manifest's size and SHA-256), then the index built
/// from the copy with every check of a full load, the content hash included. A
/// `dest` holding anything but a split catalogue's files is refused
/// ([`shards::check_replaceable`]), and a failure leaves it as it was. What
/// `reebcat catalog install` runs (docs/CATALOG.md, "Finding the catalogue").
pub fn install(src: &Path, dest: &Path) -> Result<IndexManifest> {
    let opened = shards::open(src)?;
    let manifest = opened.name();
    shards::check_replaceable(dest)?;
    let src_manifest = std::fs::read(&opened.file).map_err(|e| Error::io(&opened.file, e))?;
    crate::io::write_dir_atomic(dest, |fresh| {
        let copied = fresh.join(MANIFEST_FILE);
        std::fs::write(&copied, &src_manifest).map_err(|e| Error::io(&copied, e))?;
        for s in &opened.manifest.shards {
            let (bytes, _) = shards::shard_bytes(&opened.dir, s, &manifest)?;
            let to = fresh.join(&s.file);
            if let Some(parent) = to.parent() {
                std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
            }
            std::fs::write(&to, &bytes).map_err(|e| Error::io(&to, e))?;
        }
        // The copy is opened again: the index records the copy's manifest and shards.
        let copy = shards::open(fresh)?;
        if copy.sha256 != opened.sha256 {
            return Err(Error::Catalog(format!("{}: changed while it was copied; run the install again", opened.file.display())));
        }
        let folder = super::folder(fresh);
        std::fs::create_dir(&folder).map_err(|e| Error::io(&folder, e))?;
        write_index(&copy, &mut |file, bytes| crate::io::write_atomic(&folder.join(file), bytes))
    })
}

/// The manifest's file name in a split catalogue's folder.
const MANIFEST_FILE: &str = "manifest.json";

/// Refuses to replace an index folder holding anything but an index's files
/// (`index.json`, `*.idx`).
fn check_replaceable(folder: &Path) -> Result<()> {
    if !folder.is_dir() {
        return Ok(());
    }
    match list(folder)?.into_iter().find(|n| n != INDEX_MANIFEST && !n.ends_with(".idx")) {
        Some(n) => Err(Error::Input(format!(
            "{}: holds {n}, which is no file of an index; move it away (the folder is replaced)",
            folder.display()
        ))),
        None => Ok(()),
    }
}

/// The file names in `folder`.
fn list(folder: &Path) -> Result<Vec<String>> {
    std::fs::read_dir(folder)
        .and_then(|d| d.map(|e| e.map(|e| e.file_name().to_string_lossy().into_owned())).collect())
        .map_err(|e| Error::io(folder, e))
}

/// The index of `opened`, each file handed to `sink` (name, bytes) as it is made,
/// the index manifest last.
fn write_index(opened: &Opened, sink: &mut dyn FnMut(&str, &[u8]) -> Result<()>) -> Result<IndexManifest> {
    let m = &opened.manifest;
    let manifest = opened.name();
    let mut hasher = ContentHasher::new(m.schema_version, &m.generator, &m.bounds, &m.part, &m.conventions, &m.certificates);
    let mut seen = Seen::default();
    let mut tables = Vec::with_capacity(m.shards.len());
    for s in &m.shards {
        let (bytes, name) = shards::shard_bytes(&opened.dir, s, &manifest)?;
        let file = table_file(s);
        if tables.iter().any(|t: &TableRecord| t.file == file) {
            return Err(Error::Catalog(format!("{manifest}: two shards would share the index table {file}")));
        }
        let mut b = ShardBuild::new(s, &name, &mut hasher, &mut seen);
        shards::for_each_entry(&bytes, &name, &mut |e| b.push(e))?;
        let table = b.finish()?;
        sink(&file, &table)?;
        tables.push(TableRecord {
            shard: s.file.clone(),
            shard_sha256: s.sha256.clone(),
            entries: s.entries,
            file,
            bytes: table.len() as u64,
            head_sha256: head_sha256(&table),
        });
    }
    let h = hasher.finish();
    if h != m.content_sha256 {
        return Err(Error::Catalog(format!(
            "{manifest}: content hash mismatch (the manifest says {}, the shards' entries give {h}): a shard or the manifest was modified",
            m.content_sha256
        )));
    }
    let im = IndexManifest {
        format: INDEX_FORMAT.into(),
        version: INDEX_VERSION,
        manifest_sha256: opened.sha256.clone(),
        content_sha256: m.content_sha256.clone(),
        tables,
    };
    let text = serde_json::to_string_pretty(&im).expect("index manifests serialise") + "\n";
    sink(INDEX_MANIFEST, text.as_bytes())?;
    Ok(im)
}

/// The SHA-256 of a table's head (the bytes before its footer).
fn head_sha256(table: &[u8]) -> String {
    let n = table.len();
    let head_len = u64::from_le_bytes(table[n - 16..n - 8].try_into().expect("8 bytes")) as usize;
    hex(&sha256(&table[n - 16 - head_len..n - 16]))
}

/// What must be unique across the whole catalogue: ids, and per class id (the
/// signature key, which a class id writes in hex) one signature text.
#[derive(Default)]
struct Seen {
    ids: HashSet<String>,
    classes: HashMap<u64, [u8; 32]>,
}

/// The order letters follow within a name (`build::check_derived`): the canonical
/// graph of the closed kinds, the marked text of the others.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
enum Order {
    Graph(RawSignature),
    Text(String),
}

/// One entry as checked and serialised on a worker thread.
struct Prepared {
    json: Vec<u8>,
    base: String,
    order: Order,
    text_sha: [u8; 32],
}

/// The table of one shard being built.
struct ShardBuild<'a> {
    shard: &'a Shard,
    name: &'a str,
    hasher: &'a mut ContentHasher,
    seen: &'a mut Seen,
    batch: Vec<Entry>,
    records: u32,
    sites: SiteCounter,
    /// Per entry: group key and base name, letter order, name and id.
    bases: Vec<(GroupKey, String)>,
    orders: Vec<Order>,
    names: Vec<(String, String)>,
    blocks: Blocks,
    keys: [Vec<(u64, u32)>; 2],
}

impl<'a> ShardBuild<'a> {
    fn new(shard: &'a Shard, name: &'a str, hasher: &'a mut ContentHasher, seen: &'a mut Seen) -> ShardBuild<'a> {
        ShardBuild {
            shard,
            name,
            hasher,
            seen,
            batch: Vec::with_capacity(BATCH),
            records: 0,
            sites: SiteCounter::default(),
            bases: Vec::new(),
            orders: Vec::new(),
            names: Vec::new(),
            blocks: Blocks::default(),
            keys: [Vec::new(), Vec::new()],
        }
    }

    fn push(&mut self, e: Entry) -> Result<()> {
        self.batch.push(e);
        if self.batch.len() == BATCH {
            self.flush()?;
        }
        Ok(())
    }

    /// Checks and writes the entries of the batch.
    fn flush(&mut self) -> Result<()> {
        let shard = self.shard;
        let prepared: Vec<std::result::Result<Prepared, String>> = self.batch.par_iter().map(|e| prepare(e, shard)).collect();
        for (e, p) in std::mem::take(&mut self.batch).into_iter().zip(prepared) {
            let i = self.records;
            let bad = |m: String| Error::Catalog(format!("{}: entry {i} ({}): {m}", self.name, e.id));
            let p = p.map_err(bad)?;
            if !self.seen.ids.insert(e.id.clone()) {
                return Err(bad("duplicate id".into()));
            }
            let sig_key = key_of(&e.signature.text);
            if *self.seen.classes.entry(sig_key).or_insert(p.text_sha) != p.text_sha {
                return Err(bad(format!("class id {} also names another signature", e.class)));
            }
            self.hasher.entry(&p.json);
            self.blocks.push(&p.json)?;
            self.keys[0].push((key_of(&e.id), i));
            self.keys[1].push((sig_key, i));
            self.sites.add(&e);
            self.bases.push((group_key(&e), p.base));
            self.orders.push(p.order);
            self.names.push((e.name, e.id));
            self.records = i.checked_add(1).ok_or_else(|| Error::Catalog(format!("{}: more than 2^32 entries", self.name)))?;
        }
        Ok(())
    }

    /// The table file, after the whole-shard checks: the entry count, the names'
    /// letters, the manifest's site counts.
    fn finish(mut self) -> Result<Vec<u8>> {
        self.flush()?;
        let name = self.name;
        if u64::from(self.records) != self.shard.entries {
            return Err(Error::Catalog(format!("{name}: {} entries, the manifest says {}", self.records, self.shard.entries)));
        }
        let orders = &self.orders;
        let expected = letter_names(&self.bases, &|a, b| orders[a].cmp(&orders[b]));
        if let Some(i) = self.names.iter().zip(&expected).position(|((n, _), x)| n != x) {
            return Err(Error::Catalog(format!(
                "{name}: entry {i} ({}): named '{}', but its signature's name is '{}' (the entry was edited)",
                self.names[i].1, self.names[i].0, expected[i]
            )));
        }
        let counted: Vec<_> = self.sites.finish().into_iter().map(|(_, c)| c).collect();
        shards::check_site_counts(self.shard, &counted, name)?;
        self.blocks.finish(&mut self.keys, self.records)
    }
}

/// The checks of one entry that need nothing else (`Table::decode` makes them
/// again on every read), its compact JSON, base name and letter order.
fn prepare(e: &Entry, shard: &Shard) -> std::result::Result<Prepared, String> {
    check_signature(e)?;
    if !shard.holds(e) {
        return Err(format!("not of the shard's kind and degree ({})", shard.what()));
    }
    if let Some(m) = derived_mismatch(e) {
        return Err(format!("{m} (the entry was edited)"));
    }
    let order = if e.kind.is_marked() { Order::Text(e.signature.text.clone()) } else { Order::Graph(e.signature.graph.clone()) };
    Ok(Prepared {
        json: serde_json::to_vec(e).expect("entries serialise"),
        base: base_name_of(e)?,
        order,
        text_sha: sha256(e.signature.text.as_bytes()),
    })
}

/// A table's body as it is written: the magic, then blocks of records.
struct Blocks {
    body: Vec<u8>,
    current: Vec<u8>,
    current_records: u32,
    next: u32,
    blocks: Vec<Block>,
}

impl Default for Blocks {
    fn default() -> Blocks {
        Blocks { body: MAGIC.to_vec(), current: Vec::with_capacity(2 * BLOCK_BYTES), current_records: 0, next: 0, blocks: Vec::new() }
    }
}

impl Blocks {
    fn push(&mut self, json: &[u8]) -> Result<()> {
        self.current.extend_from_slice(json);
        self.current.push(b'\n');
        self.current_records += 1;
        if self.current.len() >= BLOCK_BYTES {
            self.seal()?;
        }
        Ok(())
    }

    /// Compresses the records gathered into a block.
    fn seal(&mut self) -> Result<()> {
        if self.current_records == 0 {
            return Ok(());
        }
        let mut enc = flate2::write::DeflateEncoder::new(Vec::with_capacity(self.current.len() / 8), flate2::Compression::default());
        enc.write_all(&self.current).map_err(|e| Error::Internal(format!("deflate: {e}")))?;
        let c = enc.finish().map_err(|e| Error::Internal(format!("deflate: {e}")))?;
        let ulen = self.current.len();
        if ulen > MAX_BLOCK_BYTES as usize || ulen as u64 > c.len() as u64 * MAX_INFLATION {
            return Err(Error::Catalog(format!(
                "a block of {} records inflates from {} to {ulen} bytes, more than a table allows",
                self.current_records,
                c.len()
            )));
        }
        self.blocks.push(Block {
            offset: self.body.len() as u64,
            clen: c.len() as u32,
            ulen: ulen as u32,
            first: self.next,
            records: self.current_records,
            sha256: sha256(&c),
        });
        self.body.extend_from_slice(&c);
        self.next += self.current_records;
        self.current_records = 0;
        self.current.clear();
        Ok(())
    }

    /// The whole file: the blocks, both key tables sorted into pages, the head and
    /// the footer.
    fn finish(mut self, keys: &mut [Vec<(u64, u32)>; 2], entries: u32) -> Result<Vec<u8>> {
        self.seal()?;
        let mut pages = [Vec::new(), Vec::new()];
        for (t, pairs) in keys.iter_mut().enumerate() {
            pairs.sort_unstable();
            for chunk in pairs.chunks(PAGE_PAIRS) {
                let mut bytes = Vec::with_capacity(chunk.len() * 12);
                for &(k, r) in chunk {
                    bytes.extend_from_slice(&k.to_le_bytes());
                    bytes.extend_from_slice(&r.to_le_bytes());
                }
                pages[t].push(Page { first_key: chunk[0].0, offset: self.body.len() as u64, pairs: chunk.len() as u32, sha256: sha256(&bytes) });
                self.body.extend_from_slice(&bytes);
            }
        }
        let head = Head { entries: u64::from(entries), blocks: self.blocks, pages }.encode();
        let mut out = self.body;
        out.extend_from_slice(&head);
        out.extend_from_slice(&(head.len() as u64).to_le_bytes());
        out.extend_from_slice(MAGIC);
        Ok(out)
    }
}
