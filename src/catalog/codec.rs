//! The binary catalogue form: a magic header, then bincode 2 (standard config)
//! of the same [`Catalogue`] value as the JSON. This is the only module that
//! names bincode, so the codec can be swapped without touching anything else.

use super::json::{checked, unsupported, Loaded};
use super::model::{Catalogue, GraphForm, SCHEMA_VERSION};
use crate::error::{Error, Result};

/// File magic: `REEBCAT` and a format byte.
pub const MAGIC: &[u8; 8] = b"REEBCAT\x01";

/// Whether `bytes` look like the binary form.
pub fn is_binary(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC)
}

/// Encodes `cat`.
pub fn encode(cat: &Catalogue) -> Vec<u8> {
    let mut out = MAGIC.to_vec();
    out.extend_from_slice(&SCHEMA_VERSION.to_le_bytes());
    let body =
        bincode::serde::encode_to_vec(cat, bincode::config::standard()).expect("catalogue encodes");
    out.extend_from_slice(&body);
    out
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
    match u32::from_le_bytes(v) {
        1 => Ok(Loaded::V1(body(bytes, name)?)),
        SCHEMA_VERSION => Ok(Loaded::Current(body(bytes, name)?)),
        v => Err(unsupported(u64::from(v), name)),
    }
}

fn body<G: GraphForm>(bytes: &[u8], name: &str) -> Result<Catalogue<G>> {
    let (cat, used): (Catalogue<G>, usize) = decode_limited(&bytes[12..]).map_err(|e| match e {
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
type Decoded<G> = std::result::Result<(Catalogue<G>, usize), bincode::error::DecodeError>;

fn decode_limited<G: GraphForm>(body: &[u8]) -> Decoded<G> {
    fn with<G: GraphForm, const N: usize>(body: &[u8]) -> Decoded<G> {
        bincode::serde::decode_from_slice(body, bincode::config::standard().with_limit::<N>())
    }
    match body.len().saturating_mul(16) {
        n if n <= 1 << 16 => with::<G, { 1 << 16 }>(body),
        n if n <= 1 << 20 => with::<G, { 1 << 20 }>(body),
        n if n <= 1 << 24 => with::<G, { 1 << 24 }>(body),
        n if n <= 1 << 28 => with::<G, { 1 << 28 }>(body),
        n if n <= 1 << 32 => with::<G, { 1 << 32 }>(body),
        n if n <= 1 << 36 => with::<G, { 1 << 36 }>(body),
        _ => with::<G, { 1 << 40 }>(body),
    }
}

/// Writes the binary form atomically.
pub fn save(path: &std::path::Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, &encode(cat))
}
