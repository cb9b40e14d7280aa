//! The enumeration engine: every local Reeb space neighbourhood up to given
//! degrees (thesis §8.2; THEORY §2–§6).

pub mod tally;
pub mod vertex;

pub use tally::{ClassCount, Example, Tally};
pub mod cycle_dfs;
pub mod edge;
pub mod crossing;
