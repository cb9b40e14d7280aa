//! The parts of a catalogue the index answers from: one per shard of a split
//! catalogue, opened the first time a query needs it — through its table of the
//! index ([`crate::catalog::indexed`]) when the catalogue has one, else by
//! loading the whole shard — or one part in memory holding a single file's
//! entries.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::OnceLock;

use crate::catalog::indexed::{format::key_of, Table, TableRecord};
use crate::catalog::model::{Entry, Kind};
use crate::catalog::shards::{self, Shard};
use crate::error::Result;

/// Entries in memory with hash indexes by id and by signature text.
#[derive(Debug)]
pub(super) struct Memory {
    entries: Vec<Entry>,
    by_id: HashMap<String, u32>,
    /// Signature key ([`key_of`] of the text) → entries, in order.
    by_text: HashMap<u64, Vec<u32>>,
}

impl Memory {
    pub(super) fn new(entries: Vec<Entry>) -> Memory {
        let mut by_id = HashMap::with_capacity(entries.len());
        let mut by_text: HashMap<u64, Vec<u32>> = HashMap::with_capacity(entries.len());
        for (i, e) in entries.iter().enumerate() {
            by_id.insert(e.id.clone(), i as u32);
            by_text.entry(key_of(&e.signature.text)).or_default().push(i as u32);
        }
        Memory { entries, by_id, by_text }
    }

    fn by_id(&self, id: &str) -> Option<&Entry> {
        self.by_id.get(id).map(|&i| &self.entries[i as usize])
    }

    fn by_text(&self, text: &str) -> Vec<&Entry> {
        let hits = self.by_text.get(&key_of(text)).map(Vec::as_slice).unwrap_or_default();
        hits.iter().map(|&i| &self.entries[i as usize]).filter(|e| e.signature.text == text).collect()
    }
}

/// Where a part's entries come from.
#[derive(Debug)]
enum Store {
    /// In memory (a single catalogue file, or [`super::Index::new`]).
    Memory(Memory),
    /// A shard loaded whole the first time it is needed (`shards::load_shard`).
    Shard { dir: PathBuf, manifest: String, cell: OnceLock<Result<Memory>> },
    /// A shard's table of the index, opened the first time it is needed.
    Table { dir: PathBuf, manifest: String, record: TableRecord, cell: OnceLock<Result<Table>> },
}

/// One part: the entries of one shard (its kind and degree), or of a whole file.
#[derive(Debug)]
pub(super) struct Part {
    /// The shard's record; `None` for a whole file in memory.
    shard: Option<Shard>,
    store: Store,
}

impl Part {
    /// A whole catalogue's entries in memory.
    pub(super) fn memory(entries: Vec<Entry>) -> Part {
        Part { shard: None, store: Store::Memory(Memory::new(entries)) }
    }

    /// Shard `shard` of the catalogue in `dir`, loaded whole when needed.
    pub(super) fn shard(dir: PathBuf, manifest: String, shard: Shard) -> Part {
        Part { shard: Some(shard), store: Store::Shard { dir, manifest, cell: OnceLock::new() } }
    }

    /// Shard `shard` of the catalogue in `dir` through its table `record`.
    pub(super) fn table(dir: PathBuf, manifest: String, shard: Shard, record: TableRecord) -> Part {
        Part { shard: Some(shard), store: Store::Table { dir, manifest, record, cell: OnceLock::new() } }
    }

    /// Whether the part may hold entries of `kind` at vertex degree `degree`
    /// (`None`: any degree).
    pub(super) fn may_hold(&self, kind: Kind, degree: Option<u32>) -> bool {
        match &self.shard {
            None => true,
            Some(s) => s.kind == kind && (s.degree.is_none() || degree.is_none() || s.degree == degree),
        }
    }

    /// Whether the part holds entries of the marked kinds (`None`: of both).
    pub(super) fn marked(&self) -> Option<bool> {
        self.shard.as_ref().map(|s| s.kind.is_marked())
    }

    /// The shard's kind and degree (`None` for a whole file).
    pub(super) fn key(&self) -> Option<(Kind, Option<u32>)> {
        self.shard.as_ref().map(|s| (s.kind, s.degree))
    }

    /// Whether the part has been read (a table opened, a shard loaded) or is in memory.
    pub(super) fn is_open(&self) -> bool {
        match &self.store {
            Store::Memory(_) => true,
            Store::Shard { cell, .. } => cell.get().is_some(),
            Store::Table { cell, .. } => cell.get().is_some(),
        }
    }

    /// The entry with this id.
    pub(super) fn by_id(&self, id: &str) -> Result<Option<&Entry>> {
        match self.open()? {
            Open::Memory(m) => Ok(m.by_id(id)),
            Open::Table(t) => t.by_id(id),
        }
    }

    /// The entries whose signature text is `text`, in order.
    pub(super) fn by_text(&self, text: &str) -> Result<Vec<&Entry>> {
        match self.open()? {
            Open::Memory(m) => Ok(m.by_text(text)),
            Open::Table(t) => t.by_text(text),
        }
    }

    /// Every entry, in order.
    pub(super) fn all(&self) -> Result<Vec<&Entry>> {
        match self.open()? {
            Open::Memory(m) => Ok(m.entries.iter().collect()),
            Open::Table(t) => t.all(),
        }
    }

    /// The part's entries, reading the shard or opening the table the first time
    /// (once, whichever thread asks first; a failure is the answer of every later
    /// query too).
    fn open(&self) -> Result<Open<'_>> {
        let shard = || self.shard.as_ref().expect("a part read from files has its shard");
        match &self.store {
            Store::Memory(m) => Ok(Open::Memory(m)),
            Store::Shard { dir, manifest, cell } => match cell.get_or_init(|| shards::load_shard(dir, shard(), manifest).map(Memory::new)) {
                Ok(m) => Ok(Open::Memory(m)),
                Err(e) => Err(e.clone()),
            },
            Store::Table { dir, manifest, record, cell } => match cell.get_or_init(|| Table::open(dir, record, shard(), manifest)) {
                Ok(t) => Ok(Open::Table(t)),
                Err(e) => Err(e.clone()),
            },
        }
    }
}

/// A part once open.
enum Open<'a> {
    Memory(&'a Memory),
    Table(&'a Table),
}
