//! Reading one table file of the index ([`super::format`]): the entries of one
//! shard by id and by signature text, each record read, checked and decoded
//! once.

use std::fs::File;
use std::io::Read;
use std::path::Path;
use std::sync::OnceLock;

use super::format::{key_of, pair, sha256, Head, Keys, FOOTER_BYTES, MAGIC, MAX_HEAD_BYTES};
use super::{rebuild_hint, TableRecord, INDEX_DIR};
use crate::catalog::model::Entry;
use crate::catalog::shards::{self, Shard};
use crate::error::{Error, Result};

/// An open table: its checked head, and the pages and records read so far.
/// Shared by the threads of a census: reads go through `pread`, caches are
/// write-once cells.
#[derive(Debug)]
pub struct Table {
    name: String,
    hint: String,
    shard: Shard,
    file: At,
    head: Head,
    pages: [Vec<OnceLock<Box<[u8]>>>; 2],
    records: Vec<OnceLock<Box<Entry>>>,
}

impl Table {
    /// Opens the table `record` of shard `shard` of the catalogue in `dir`
    /// (`manifest` names it in errors): a regular file inside the catalogue's
    /// folder of exactly the recorded size, with the magic at both ends, a head
    /// whose SHA-256 is the recorded one and which describes a well-formed file
    /// ([`Head::decode`]) of the shard's entry count. O(head): 1.1 MB for the
    /// degree-9 shard.
    pub fn open(dir: &Path, record: &TableRecord, shard: &Shard, manifest: &str) -> Result<Table> {
        let hint = rebuild_hint(dir);
        let plain = !record.file.is_empty() && record.file != "." && record.file != ".." && !record.file.contains(['/', '\\']);
        if !plain {
            return Err(Error::Catalog(format!(
                "{manifest}: index file '{}' must be a path inside the catalogue's index folder (a file name, without '/', '.' or '..'); {hint}",
                record.file
            )));
        }
        let rel = format!("{INDEX_DIR}/{}", record.file);
        let missing = |p: &Path| Error::Catalog(format!("{}: this table of the index is missing; {hint}", p.display()));
        let path = shards::file_inside(dir, &rel, manifest, "index file", &missing)?;
        let file = At(shards::open_sized(&path, record.bytes, manifest, "index file")?);
        let name = path.display().to_string();
        let len = record.bytes;
        let corrupt = |m: String| Error::Catalog(format!("{name}: {m}: the index was modified or corrupted; {hint}"));
        if len < MAGIC.len() as u64 + FOOTER_BYTES {
            return Err(corrupt(format!("{len} bytes, too short for a table")));
        }
        let io = |e| Error::io(&path, e);
        let footer = file.read(len - FOOTER_BYTES, FOOTER_BYTES as usize).map_err(io)?;
        let start = file.read(0, MAGIC.len()).map_err(io)?;
        if start != MAGIC || footer[8..] != MAGIC[..] {
            return Err(corrupt("not a table file (its magic is not REEBIDX\\x01 at both ends)".into()));
        }
        let head_len = u64::from_le_bytes(footer[..8].try_into().expect("8 bytes"));
        if head_len > MAX_HEAD_BYTES || head_len > len - MAGIC.len() as u64 - FOOTER_BYTES {
            return Err(corrupt(format!("a head of {head_len} bytes does not fit the file's {len}")));
        }
        let body_end = len - FOOTER_BYTES - head_len;
        let bytes = file.read(body_end, head_len as usize).map_err(io)?;
        let h = hex(&sha256(&bytes));
        if h != record.head_sha256 {
            return Err(corrupt(format!("its head has SHA-256 {h}, not the index manifest's {}", record.head_sha256)));
        }
        let head = Head::decode(&bytes, body_end, &name).map_err(|e| Error::Catalog(format!("{}; {hint}", e.to_string().trim_start_matches("catalogue: "))))?;
        if head.entries != shard.entries || head.entries != record.entries {
            return Err(corrupt(format!("{} records, but the shard has {} entries", head.entries, shard.entries)));
        }
        fn cells<T>(n: usize) -> Vec<OnceLock<T>> {
            (0..n).map(|_| OnceLock::new()).collect()
        }
        let pages = [cells(head.pages[0].len()), cells(head.pages[1].len())];
        let records = cells(head.entries as usize);
        Ok(Table { name, hint, shard: shard.clone(), file, head, pages, records })
    }

    /// The entry with this id, if the shard has it.
    pub fn by_id(&self, id: &str) -> Result<Option<&Entry>> {
        let key = key_of(id);
        for r in self.find(Keys::Id, key)? {
            let e = self.entry(r)?;
            if key_of(&e.id) != key {
                return Err(self.corrupt(format!("the id table sends key {key:016x} to record {r}, whose id {} has another", e.id)));
            }
            if e.id == id {
                return Ok(Some(e));
            }
        }
        Ok(None)
    }

    /// The entries whose signature text is `text` (the canonical text of the
    /// closed kinds, the canonical marked text of the marked kinds), in shard order.
    pub fn by_text(&self, text: &str) -> Result<Vec<&Entry>> {
        let key = key_of(text);
        let mut out = Vec::new();
        for r in self.find(Keys::Signature, key)? {
            let e = self.entry(r)?;
            if key_of(&e.signature.text) != key {
                return Err(self.corrupt(format!(
                    "the signature table sends key {key:016x} to record {r} ({}), whose signature has another",
                    e.id
                )));
            }
            if e.signature.text == text {
                out.push(e);
            }
        }
        Ok(out)
    }

    /// Every entry, in shard order (each block read once).
    pub fn all(&self) -> Result<Vec<&Entry>> {
        for (b, block) in self.head.blocks.iter().enumerate() {
            let first = block.first as usize;
            let range = first..first + block.records as usize;
            if self.records[range.clone()].iter().all(|c| c.get().is_some()) {
                continue;
            }
            let bytes = self.block(b)?;
            for (i, line) in lines(&bytes).enumerate() {
                let r = (first + i) as u32;
                if self.records[first + i].get().is_none() {
                    let e = self.decode(line, r, b)?;
                    let _ = self.records[first + i].set(Box::new(e));
                }
            }
        }
        Ok(self.records.iter().filter_map(|c| c.get().map(|e| &**e)).collect())
    }

    /// Record `r`, read and checked the first time it is asked for.
    pub fn entry(&self, r: u32) -> Result<&Entry> {
        let cell = self.records.get(r as usize).ok_or_else(|| self.corrupt(format!("record {r} is out of range")))?;
        if let Some(e) = cell.get() {
            return Ok(e);
        }
        // Blocks cover the records from 0 in order (`Head::decode`).
        let b = self.head.blocks.partition_point(|b| b.first <= r) - 1;
        let bytes = self.block(b)?;
        let line = lines(&bytes).nth((r - self.head.blocks[b].first) as usize).expect("the block's line count was checked");
        let e = self.decode(line, r, b)?;
        Ok(cell.get_or_init(|| Box::new(e)))
    }

    /// The records of the key table `keys` with key `key`, sorted.
    fn find(&self, keys: Keys, key: u64) -> Result<Vec<u32>> {
        let pages = &self.head.pages[keys as usize];
        // The pairs of `key` start in the last page starting below it, or in the
        // first starting at it, and run on through the pages starting at it.
        let start = pages.partition_point(|p| p.first_key < key).saturating_sub(1);
        let mut out = Vec::new();
        for (p, page) in pages.iter().enumerate().skip(start) {
            if p > start && page.first_key > key {
                break;
            }
            let bytes = self.page(keys, p)?;
            let n = page.pairs as usize;
            let (mut lo, mut hi) = (0, n);
            while lo < hi {
                let mid = (lo + hi) / 2;
                if pair(bytes, mid).0 < key {
                    lo = mid + 1;
                } else {
                    hi = mid;
                }
            }
            out.extend((lo..n).map(|i| pair(bytes, i)).take_while(|&(k, _)| k == key).map(|(_, r)| r));
        }
        out.sort_unstable();
        Ok(out)
    }

    /// Page `p` of key table `keys`, checked the first time it is read: its
    /// SHA-256, its first key, pairs sorted, records in range.
    fn page(&self, keys: Keys, p: usize) -> Result<&[u8]> {
        let cell = &self.pages[keys as usize][p];
        if let Some(b) = cell.get() {
            return Ok(b);
        }
        let page = &self.head.pages[keys as usize][p];
        let table = match keys {
            Keys::Id => "id",
            Keys::Signature => "signature",
        };
        let bytes = self.file.read(page.offset, page.len() as usize).map_err(|e| Error::io(&self.name, e))?;
        if sha256(&bytes) != page.sha256 {
            return Err(self.corrupt(format!("page {p} of the {table} table does not have the SHA-256 its head records")));
        }
        let mut prev = None;
        for i in 0..page.pairs as usize {
            let (k, r) = pair(&bytes, i);
            if (i == 0 && k != page.first_key) || prev.is_some_and(|q| q > (k, r)) || u64::from(r) >= self.head.entries {
                return Err(self.corrupt(format!("page {p} of the {table} table is not a sorted page of its records (pair {i})")));
            }
            prev = Some((k, r));
        }
        Ok(cell.get_or_init(|| bytes.into_boxed_slice()))
    }

    /// The inflated records of block `b`: its SHA-256 checked before it is
    /// inflated, at most its recorded inflated length read, which it must have,
    /// and as many lines as it holds records.
    fn block(&self, b: usize) -> Result<Vec<u8>> {
        let block = &self.head.blocks[b];
        let what = format!("block {b} (records {}..{})", block.first, block.first + block.records);
        let bytes = self.file.read(block.offset, block.clen as usize).map_err(|e| Error::io(&self.name, e))?;
        if sha256(&bytes) != block.sha256 {
            return Err(self.corrupt(format!("{what} does not have the SHA-256 its head records")));
        }
        let mut out = Vec::with_capacity(block.ulen as usize);
        flate2::read::DeflateDecoder::new(&bytes[..])
            .take(u64::from(block.ulen) + 1)
            .read_to_end(&mut out)
            .map_err(|e| self.corrupt(format!("{what} does not inflate: {e}")))?;
        if out.len() != block.ulen as usize || out.last() != Some(&b'\n') || lines(&out).count() != block.records as usize {
            return Err(self.corrupt(format!(
                "{what} inflates to {} bytes in {} lines, not {} in {}",
                out.len(),
                lines(&out).count(),
                block.ulen,
                block.records
            )));
        }
        Ok(out)
    }

    /// Record `r` of block `b` from its line, with the checks of a shard's entry
    /// (`shards::load_shard`): a catalogue entry with a well-formed signature whose
    /// text is its graph's, of the shard's kind and degree, with the id, class,
    /// Jacobi type, sheets, `equivalent_to` and base name its signature gives, and
    /// the orientable flag its multiplicities give. (The letter of a name, the
    /// multiplicities, representative and transitions depend on more than the
    /// record: the build checked them, `catalog index --check` and `catalog
    /// verify` check them again.)
    fn decode(&self, line: &[u8], r: u32, b: usize) -> Result<Entry> {
        let at = |m: String| self.corrupt(format!("record {r} (block {b}): {m}"));
        let e: Entry = serde_json::from_slice(line).map_err(|x| at(format!("not a catalogue entry: {x}")))?;
        let at = |m: String| self.corrupt(format!("record {r} (block {b}, entry {}): {m}", e.id));
        crate::catalog::json::check_signature(&e).map_err(&at)?;
        if !self.shard.holds(&e) {
            return Err(at(format!("not of the shard's kind and degree ({})", self.shard.what())));
        }
        if let Some(m) = crate::catalog::build::derived_mismatch(&e) {
            return Err(at(format!("{m} (the entry was edited)")));
        }
        if e.orientable != (e.multiplicity.orientable > 0) {
            return Err(at("its orientable flag is not that of its multiplicities (the entry was edited)".into()));
        }
        if !crate::catalog::build::has_its_base_name(&e).map_err(&at)? {
            return Err(at(format!("named '{}', which is not its signature's name (the entry was edited)", e.name)));
        }
        Ok(e)
    }

    fn corrupt(&self, m: String) -> Error {
        Error::Catalog(format!("{}: {m}: the index was modified or corrupted; {}", self.name, self.hint))
    }
}

/// The lines of a block (each record ends in a newline).
fn lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    bytes.strip_suffix(b"\n").unwrap_or(bytes).split(|&c| c == b'\n').filter(move |_| !bytes.is_empty())
}

/// Lower-case hex.
pub(super) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// A file read at offsets from any thread.
#[derive(Debug)]
struct At(File);

impl At {
    fn read(&self, offset: u64, len: usize) -> std::io::Result<Vec<u8>> {
        let mut buf = vec![0u8; len];
        #[cfg(unix)]
        std::os::unix::fs::FileExt::read_exact_at(&self.0, &mut buf, offset)?;
        #[cfg(windows)]
        {
            let mut done = 0;
            while done < len {
                match std::os::windows::fs::FileExt::seek_read(&self.0, &mut buf[done..], offset + done as u64)? {
                    0 => return Err(std::io::ErrorKind::UnexpectedEof.into()),
                    n => done += n,
                }
            }
        }
        #[cfg(not(any(unix, windows)))]
        {
            // Without positioned reads, one seek and read at a time.
            use std::io::{Seek, SeekFrom};
            static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
            let _held = LOCK.lock().unwrap_or_else(|p| p.into_inner());
            let mut f = &self.0;
            f.seek(SeekFrom::Start(offset))?;
            f.read_exact(&mut buf)?;
        }
        Ok(buf)
    }
}
