//! Cooperative cancellation of long computations (issue 27, item 8): a flag that
//! a caller sets from another thread and that the long loops of [`crate::classify`],
//! [`crate::reeb_space`] and [`crate::scalar::contour_tree`] poll, returning
//! [`Error::Cancelled`] at the next check.
//!
//! The Python package runs a computation on a worker thread with the GIL
//! released, and its calling thread checks for signals every few milliseconds
//! (`python/src/lib.rs`, `interruptible`): Ctrl-C sets the flag, the worker stops
//! within a fraction of a second, and `KeyboardInterrupt` is raised. The CLI
//! needs none of this (a signal ends the process) and passes [`Cancel::never`].
//!
//! Checks are placed per unit of work that takes well under a second: per grid
//! cell row of the crossing search, per singular simplex, per half-edge of the Reeb
//! space's traversal, per 2¹⁶ vertices of a sweep.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::error::{Error, Result};

/// A cancellation flag, shared by reference between the thread that sets it and
/// the computation that polls it.
#[derive(Debug, Default)]
pub struct Cancel(AtomicBool);

/// The flag nobody sets.
static NEVER: Cancel = Cancel(AtomicBool::new(false));

impl Cancel {
    /// A flag not set yet.
    pub fn new() -> Cancel {
        Cancel(AtomicBool::new(false))
    }

    /// The flag nobody sets: for callers that never cancel.
    pub fn never() -> &'static Cancel {
        &NEVER
    }

    /// Asks the computation polling this flag to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`Cancel::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// `Err(Error::Cancelled)` once the flag is set.
    pub fn check(&self) -> Result<()> {
        if self.is_cancelled() {
            Err(Error::Cancelled)
        } else {
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_flag_is_an_error_and_never_is_never_set() {
        let c = Cancel::new();
        assert!(c.check().is_ok());
        c.cancel();
        assert!(matches!(c.check(), Err(Error::Cancelled)));
        assert!(Cancel::never().check().is_ok());
    }
}
