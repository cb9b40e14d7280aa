//! The catalogue: one entry per class of local Reeb space neighbourhood, with
//! counting certificates (THEORY §5, §6). Schema: docs/CATALOG.md.
//!
//! * [`model`]: the file's data types (schema version 1).
//! * [`build`]: entries from the enumeration's tallies: ids, names, sorting.
//! * [`json`]: the JSON form with its SHA-256 content hash; loading checks both.
//! * [`codec`]: the binary form (bincode 2), the only place bincode is named.
//! * [`partition`]: what each part of a split run owns; merge checks its parts by it.
//! * [`simplify`]: removing a sheet, and the transitions table (THEORY §5).
//! * [`lookup`]: an in-memory index answering "which entry is this?".
//! * [`verify`]: re-runs the enumeration and rechecks a file's certificates.
//! * [`certfiles`]: the certificate data files of `proofs/certificates/`.
//! * [`draw`]: SVG pictures of entries; [`html`]: the browsable catalogue page.

pub mod build;
pub mod certfiles;
pub mod codec;
pub mod draw;
pub mod html;
pub mod json;
pub mod lookup;
pub mod model;
pub mod partition;
pub mod simplify;
pub mod verify;

pub use model::*;
