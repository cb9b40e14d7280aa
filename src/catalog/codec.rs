//! The binary catalogue form: a magic header, then bincode 2 (standard config)
//! of the same [`Catalogue`] value as the JSON. This is the only module that
//! names bincode, so the codec can be swapped without touching anything else.

use super::json::content_hash;

use super::model::{Catalogue, SCHEMA_VERSION};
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

/// Decodes and checks (schema version, complete body, content hash).
pub fn decode(bytes: &[u8], name: &str) -> Result<Catalogue> {
    if !is_binary(bytes) || bytes.len() < MAGIC.len() + 4 {
        return Err(Error::Catalog(format!(
            "{name}: not a binary reebcat catalogue"
        )));
    }
    let mut v = [0u8; 4];
    v.copy_from_slice(&bytes[8..12]);
    let version = u32::from_le_bytes(v);
    if version != SCHEMA_VERSION {
        return Err(Error::Catalog(format!(
            "{name}: schema version {version} is not supported (this reebcat reads version {SCHEMA_VERSION})"
        )));
    }
    let (cat, used): (Catalogue, usize) =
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
    if content_hash(&cat) != cat.content_sha256 {
        return Err(Error::Catalog(format!(
            "{name}: content hash mismatch: the file was modified or corrupted"
        )));
    }
    super::json::check_structure(&cat, name)?;
    Ok(cat)
}

/// Writes the binary form atomically.
pub fn save(path: &std::path::Path, cat: &Catalogue) -> Result<()> {
    crate::io::write_atomic(path, &encode(cat))
}
