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
    let (cat, used): (Catalogue<G>, usize) =
        bincode::serde::decode_from_slice(&bytes[12..], bincode::config::standard()).map_err(
            |e| {
                Error::Catalog(format!(
                    "{name}: truncated or corrupt binary catalogue: {e}"
                ))
            },
        )?;
    if used != bytes.len() - 12 {
        return Err(Error::Catalog(format!(
            "{name}: {} trailing bytes after the catalogue",
            bytes.len() - 12 - used
        )));
    }
    checked(cat, name)
}

/// Writes the binary form atomically.
pub fn save(path: &std::path::Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, &encode(cat))
}
