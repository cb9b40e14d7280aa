//! The layout of a table file (`index/<shard>.idx`, docs/CATALOG.md, "Index"):
//! one shard's entries as deflate-compressed blocks of records, two sorted key
//! tables in pages, and a head describing them, hashed as a whole.
//!
//! ```text
//! "REEBIDX\x01"                              8 bytes
//! record blocks, id pages, signature pages   the body
//! head                                       head_len bytes
//! head_len (u64 LE), "REEBIDX\x01"           16 bytes: the footer
//! ```
//!
//! The head (little-endian): `entries` (u64), the numbers of blocks, id pages and
//! signature pages (u32 each), then one record per block — `offset` (u64),
//! compressed and inflated lengths (u32), first record and record count (u32),
//! SHA-256 of the compressed bytes — and one per page — first key (u64), `offset`
//! (u64), pairs (u32), SHA-256 of the page. A block is raw deflate of its records,
//! each the entry's compact JSON and a newline, in shard order; a page holds
//! (key u64, record u32) pairs sorted by key, then record. The head is read
//! whole and checked against the SHA-256 the index manifest records; a block or
//! page is checked against the head's SHA-256 each time it is read. The head at
//! the end (as in LevelDB's tables and Parquet) lets the writer stream the body.

use crate::error::{Error, Result};

/// The first and last 8 bytes of a table file.
pub const MAGIC: &[u8; 8] = b"REEBIDX\x01";
/// Bytes after the head: its length and the magic.
pub const FOOTER_BYTES: u64 = 16;
/// Records are grouped into blocks of about this many bytes of JSON.
pub const BLOCK_BYTES: usize = 1 << 16;
/// Key pairs per page.
pub const PAGE_PAIRS: usize = 4096;
/// Bytes of one (key, record) pair.
pub const PAIR_BYTES: usize = 12;
/// A block may inflate to at most this many bytes, and at most
/// [`MAX_INFLATION`] times its compressed size (bounded as the shards are).
pub const MAX_BLOCK_BYTES: u32 = 16 << 20;
/// See [`MAX_BLOCK_BYTES`]: the published shards inflate at most 29 times as a
/// whole, and a 64 KB block less.
pub const MAX_INFLATION: u64 = 64;
/// A head longer than this is refused (the degree-9 table's is 1.1 MB).
pub const MAX_HEAD_BYTES: u64 = 256 << 20;

const BLOCK_RECORD: usize = 8 + 4 + 4 + 4 + 4 + 32;
const PAGE_RECORD: usize = 8 + 8 + 4 + 32;
const HEAD_START: usize = 8 + 4 + 4 + 4;

/// One block of records.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Block {
    pub offset: u64,
    /// Compressed bytes.
    pub clen: u32,
    /// Inflated bytes.
    pub ulen: u32,
    /// The block's first record and its number of records.
    pub first: u32,
    pub records: u32,
    pub sha256: [u8; 32],
}

/// One page of a key table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Page {
    /// The key of its first pair.
    pub first_key: u64,
    pub offset: u64,
    pub pairs: u32,
    pub sha256: [u8; 32],
}

impl Page {
    /// The page's length in the file.
    pub fn len(&self) -> u64 {
        u64::from(self.pairs) * PAIR_BYTES as u64
    }
}

/// Which key table: by id or by signature text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keys {
    Id = 0,
    Signature = 1,
}

/// The head of a table file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Head {
    pub entries: u64,
    pub blocks: Vec<Block>,
    /// The id table's pages and the signature table's.
    pub pages: [Vec<Page>; 2],
}

impl Head {
    /// The head's bytes.
    pub fn encode(&self) -> Vec<u8> {
        let [ids, sigs] = &self.pages;
        let mut out = Vec::with_capacity(HEAD_START + self.blocks.len() * BLOCK_RECORD + (ids.len() + sigs.len()) * PAGE_RECORD);
        out.extend_from_slice(&self.entries.to_le_bytes());
        for n in [self.blocks.len(), ids.len(), sigs.len()] {
            out.extend_from_slice(&(n as u32).to_le_bytes());
        }
        for b in &self.blocks {
            out.extend_from_slice(&b.offset.to_le_bytes());
            for x in [b.clen, b.ulen, b.first, b.records] {
                out.extend_from_slice(&x.to_le_bytes());
            }
            out.extend_from_slice(&b.sha256);
        }
        for p in ids.iter().chain(sigs) {
            out.extend_from_slice(&p.first_key.to_le_bytes());
            out.extend_from_slice(&p.offset.to_le_bytes());
            out.extend_from_slice(&p.pairs.to_le_bytes());
            out.extend_from_slice(&p.sha256);
        }
        out
    }

    /// Reads a head of a table file whose body ends at `body_end`, checking that
    /// it describes a well-formed file: its length, blocks in order covering the
    /// records `0 … entries` and inside the body, their inflated lengths bounded,
    /// both key tables holding one pair per record in pages inside the body with
    /// non-decreasing first keys. `name` labels errors.
    pub fn decode(bytes: &[u8], body_end: u64, name: &str) -> Result<Head> {
        let bad = |m: String| Error::Catalog(format!("{name}: corrupt index head: {m}"));
        if bytes.len() < HEAD_START {
            return Err(bad(format!("{} bytes, fewer than {HEAD_START}", bytes.len())));
        }
        let mut r = Reader { bytes, at: 0 };
        let entries = r.u64();
        let (nb, ni, ns) = (r.u32() as usize, r.u32() as usize, r.u32() as usize);
        let want = (HEAD_START as u64)
            .saturating_add(nb as u64 * BLOCK_RECORD as u64)
            .saturating_add((ni as u64 + ns as u64) * PAGE_RECORD as u64);
        if want != bytes.len() as u64 {
            return Err(bad(format!("{} bytes, but {nb} blocks and {} pages take {want}", bytes.len(), ni + ns)));
        }
        let in_body = |offset: u64, len: u64| offset >= MAGIC.len() as u64 && offset.checked_add(len).is_some_and(|end| end <= body_end);
        let mut blocks = Vec::with_capacity(nb);
        let mut next = 0u64;
        for i in 0..nb {
            let b = Block { offset: r.u64(), clen: r.u32(), ulen: r.u32(), first: r.u32(), records: r.u32(), sha256: r.hash() };
            if u64::from(b.first) != next || b.records == 0 {
                return Err(bad(format!("block {i} holds records {}..+{}, not from record {next}", b.first, b.records)));
            }
            if !in_body(b.offset, u64::from(b.clen)) {
                return Err(bad(format!("block {i} at {}+{} lies outside the body (..{body_end})", b.offset, b.clen)));
            }
            if b.ulen > MAX_BLOCK_BYTES || u64::from(b.ulen) > u64::from(b.clen).saturating_mul(MAX_INFLATION) {
                return Err(bad(format!("block {i} claims to inflate from {} to {} bytes", b.clen, b.ulen)));
            }
            next += u64::from(b.records);
            blocks.push(b);
        }
        if next != entries {
            return Err(bad(format!("its blocks hold {next} records, not {entries}")));
        }
        let mut tables = [Vec::with_capacity(ni), Vec::with_capacity(ns)];
        for (t, n) in [(0, ni), (1, ns)] {
            let mut pairs = 0u64;
            for i in 0..n {
                let p = Page { first_key: r.u64(), offset: r.u64(), pairs: r.u32(), sha256: r.hash() };
                if p.pairs == 0 || !in_body(p.offset, p.len()) {
                    return Err(bad(format!("key table {t} page {i} ({} pairs at {}) lies outside the body", p.pairs, p.offset)));
                }
                if tables[t].last().is_some_and(|q: &Page| q.first_key > p.first_key) {
                    return Err(bad(format!("key table {t} page {i} starts below the page before it")));
                }
                pairs += u64::from(p.pairs);
                tables[t].push(p);
            }
            if pairs != entries {
                return Err(bad(format!("key table {t} holds {pairs} pairs, not {entries}")));
            }
        }
        Ok(Head { entries, blocks, pages: tables })
    }
}

/// A cursor over bytes whose length was checked first.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        out.copy_from_slice(&self.bytes[self.at..self.at + N]);
        self.at += N;
        out
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    fn hash(&mut self) -> [u8; 32] {
        self.take()
    }
}

/// The pair `i` of a page's bytes: (key, record).
pub fn pair(page: &[u8], i: usize) -> (u64, u32) {
    let at = i * PAIR_BYTES;
    let mut k = [0u8; 8];
    k.copy_from_slice(&page[at..at + 8]);
    let mut r = [0u8; 4];
    r.copy_from_slice(&page[at + 8..at + 12]);
    (u64::from_le_bytes(k), u32::from_le_bytes(r))
}

/// The key of a text (an id, or a canonical signature text): the first 8 bytes of
/// its SHA-256, big-endian — for a signature, the number a class id writes in hex.
pub fn key_of(text: &str) -> u64 {
    use sha2::{Digest, Sha256};
    let d = Sha256::digest(text.as_bytes());
    let mut k = [0u8; 8];
    k.copy_from_slice(&d[..8]);
    u64::from_be_bytes(k)
}

/// SHA-256 of `bytes`.
pub fn sha256(bytes: &[u8]) -> [u8; 32] {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn head() -> Head {
        let block = |first, records| Block { offset: 8, clen: 10, ulen: 100, first, records, sha256: [first as u8; 32] };
        let page = |first_key, pairs| Page { first_key, offset: 8, pairs, sha256: [7; 32] };
        Head { entries: 5, blocks: vec![block(0, 3), block(3, 2)], pages: [vec![page(1, 4), page(9, 1)], vec![page(0, 5)]] }
    }

    #[test]
    fn heads_round_trip_and_bad_ones_are_refused() {
        let h = head();
        let bytes = h.encode();
        assert_eq!(Head::decode(&bytes, 1000, "t").unwrap(), h);
        // Truncated, a block outside the body, records not covered, pages out of order.
        assert!(Head::decode(&bytes[..bytes.len() - 1], 1000, "t").is_err());
        assert!(Head::decode(&bytes, 17, "t").unwrap_err().to_string().contains("outside the body"));
        let mut h2 = head();
        h2.blocks[1].first = 4;
        assert!(Head::decode(&h2.encode(), 1000, "t").is_err());
        let mut h3 = head();
        h3.pages[0][1].first_key = 0;
        assert!(Head::decode(&h3.encode(), 1000, "t").unwrap_err().to_string().contains("below"));
        let mut h4 = head();
        h4.blocks[0].ulen = 10 * 64 + 1;
        assert!(Head::decode(&h4.encode(), 1000, "t").unwrap_err().to_string().contains("inflate"));
    }

    #[test]
    fn keys_are_the_class_id_digits() {
        // The class id is `S-` and the first 16 hex digits of the text's SHA-256.
        let text = "R[0-0] J2:1 R[0-0,0-0] J2:1";
        let class = crate::catalog::build::class_id_of_text(text);
        assert_eq!(format!("S-{:016x}", key_of(text)), class);
    }
}
