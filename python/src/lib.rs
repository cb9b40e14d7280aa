//! `reebcat._reebcat`: the native module of the Python package `reebcat`.
//!
//! Bindings only: every function converts its arguments, calls the library, and
//! converts the result into plain Python objects (frozen classes with read-only
//! attributes, lists, tuples, NumPy arrays). Library errors become
//! `reebcat.ReebcatError` with the library's message verbatim (the CLI prints the
//! same message after `error: `).
//!
//! * [`arrays`]: NumPy input, checked before anything is copied: shapes and
//!   lengths, dtypes (integer vertex ids, real fields; issue 27 item 12), every
//!   copy allocated fallibly.
//! * [`interruptible`]: long computations run on a worker thread with the GIL
//!   released while this thread checks for signals, so Ctrl-C raises
//!   `KeyboardInterrupt` at once and the computation stops (issue 27 item 8).
//! * [`catalog`], [`census`], [`scalar`], [`mesh`]: the classes and functions.
//!
//! The documentation users read is in `reebcat/__init__.pyi` and the docstrings;
//! the meshio and `read_mesh` conversions are the only pure-Python part
//! (`reebcat/__init__.py`).

mod arrays;
mod catalog;
mod census;
mod mesh;
mod scalar;

use std::sync::mpsc::{channel, RecvTimeoutError};
use std::sync::Arc;
use std::time::Duration;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use reebcat::cancel::Cancel;

create_exception!(
    reebcat,
    ReebcatError,
    PyValueError,
    "An error reported by the reebcat library, with its message verbatim (the CLI prints the same message after 'error: ')."
);

/// The library's error as a Python exception.
fn err(e: reebcat::Error) -> PyErr {
    ReebcatError::new_err(e.to_string())
}

/// An error of the binding's own argument checks.
fn input(msg: String) -> PyErr {
    ReebcatError::new_err(msg)
}

/// How often the calling thread looks for signals while [`interruptible`] work runs.
const SIGNAL_POLL: Duration = Duration::from_millis(20);

/// How long an interrupted call waits for its worker to stop before it returns.
const WIND_DOWN: Duration = Duration::from_millis(500);

/// The worker's stack: the library's sequential parts ran on Python's main thread
/// (8 MB) before; they keep room.
const WORKER_STACK: usize = 64 << 20;

/// Runs `work` on a worker thread with the GIL released, while the calling thread
/// checks for signals every [`SIGNAL_POLL`] (`PyErr_CheckSignals`, which acts on
/// the main thread only, as Python's own signal handling does). On Ctrl-C (or any
/// exception a Python signal handler raises) the cancellation flag `work` polls
/// is set and the exception (`KeyboardInterrupt`) raised at once; the worker,
/// which owns its data, stops at its next check — within milliseconds for
/// `classify` and `reeb_space` (per simplex, per cell, per half-edge), at the end
/// of a phase for `contour_tree` (seconds on grids of millions of samples) — and
/// frees what it holds. The call waits up to [`WIND_DOWN`] for that. Otherwise
/// the work's result is returned, its error as [`ReebcatError`].
fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    work: impl FnOnce(&Cancel) -> reebcat::Result<T> + Send + 'static,
) -> PyResult<T> {
    let cancel = Arc::new(Cancel::new());
    let (tx, rx) = channel();
    let flag = Arc::clone(&cancel);
    std::thread::Builder::new()
        .name("reebcat worker".into())
        .stack_size(WORKER_STACK)
        .spawn(move || {
            // The receiver is gone when the call was interrupted.
            let _ = tx.send(work(&flag));
        })
        .map_err(|e| input(format!("cannot start a worker thread: {e}")))?;
    py.detach(move || loop {
        match rx.recv_timeout(SIGNAL_POLL) {
            Ok(result) => return result.map_err(err),
            Err(RecvTimeoutError::Timeout) => {
                if let Err(e) = Python::attach(|py| py.check_signals()) {
                    cancel.cancel();
                    let _ = rx.recv_timeout(WIND_DOWN);
                    return Err(e);
                }
            }
            Err(RecvTimeoutError::Disconnected) => {
                return Err(input("internal error (a bug in reebcat): the worker thread ended without a result".into()))
            }
        }
    })
}

/// The native module; `reebcat/__init__.py` re-exports it.
#[pymodule]
fn _reebcat(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ReebcatError", m.py().get_type::<ReebcatError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<catalog::Catalog>()?;
    m.add_class::<catalog::Entry>()?;
    m.add_class::<census::Census>()?;
    m.add_class::<census::Record>()?;
    m.add_class::<scalar::ContourTree>()?;
    m.add_class::<mesh::MeshData>()?;
    m.add_function(wrap_pyfunction!(census::classify, m)?)?;
    m.add_function(wrap_pyfunction!(census::_reeb_space, m)?)?;
    m.add_function(wrap_pyfunction!(scalar::contour_tree, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(mesh::freudenthal_box, m)?)?;
    Ok(())
}
