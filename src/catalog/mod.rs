//! The catalogue: one entry per class of local Reeb space neighbourhood, with
//! counting certificates (THEORY §5, §6). Schema: docs/CATALOG.md.
//!
//! * [`model`]: the file's data types (schema version 1).
//! * [`build`]: entries from the enumeration's tallies: ids, names, sorting.
//! * [`json`]: the JSON form with its SHA-256 content hash; loading checks both.
//! * [`codec`]: the binary form (bincode 2), the only place bincode is named.

pub mod build;
pub mod codec;
pub mod json;
pub mod model;

pub use model::*;
