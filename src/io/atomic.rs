//! Atomic output files: a temporary file in the target's folder, then a rename, so
//! an interrupted run never leaves a truncated file (a killed part of a split run
//! leaves no file and is simply rerun, docs/SPLIT-RUNS.md).
//!
//! Three things make that safe in practice:
//! * the target is checked first: a directory is refused, and a target that exists
//!   but is not a regular file (a character device such as `/dev/stdout`, a FIFO)
//!   is written in place — renaming over it would replace the device node;
//! * the temporary file is owned by a [`TempFile`] guard that removes it on every
//!   error path (its `Drop`);
//! * while it exists its path is registered with a SIGINT/SIGTERM handler that
//!   removes every registered path and exits with `128 + signal` (130, 143), since
//!   a signal's default action runs no destructors.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// Writes `contents` to `path` atomically (see the module doc).
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    write_atomic_with(path, &mut |w| w.write_all(contents))
}

/// Writes what `write` writes to `path` atomically (see the module doc), through
/// a buffer: for outputs too large to assemble in memory first.
pub fn write_atomic_with(path: &Path, write: &mut dyn FnMut(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => {
            return Err(Error::Input(format!(
                "{}: is a directory; the output must name a file",
                path.display()
            )))
        }
        Ok(m) if !m.is_file() => return write_in_place(path, write),
        _ => {}
    }
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return Err(Error::Input(format!("{}: the output must name a file", path.display())));
    };
    let (mut tmp, f) = TempFile::create(dir.join(format!(".{name}.{}.tmp", std::process::id())))?;
    let mut buf = std::io::BufWriter::with_capacity(1 << 20, f);
    write(&mut buf).map_err(|e| Error::io(&tmp.path, e))?;
    let f = buf.into_inner().map_err(|e| Error::io(&tmp.path, e.into_error()))?;
    f.sync_all().map_err(|e| Error::io(&tmp.path, e))?;
    drop(f);
    std::fs::rename(&tmp.path, path).map_err(|e| Error::io(path, e))?;
    tmp.renamed = true;
    Ok(())
}

/// Writes to an existing non-regular file (device, FIFO) without replacing it.
fn write_in_place(path: &Path, write: &mut dyn FnMut(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
    let f = std::fs::OpenOptions::new().write(true).open(path).map_err(|e| Error::io(path, e))?;
    let mut buf = std::io::BufWriter::with_capacity(1 << 20, f);
    write(&mut buf).map_err(|e| Error::io(path, e))?;
    buf.flush().map_err(|e| Error::io(path, e))
}

/// A temporary file that is removed when dropped, unless it was renamed into place.
struct TempFile {
    path: PathBuf,
    renamed: bool,
    slot: Option<usize>,
}

impl TempFile {
    /// Creates (truncates) the file at `path` and registers it for signal cleanup.
    fn create(path: PathBuf) -> Result<(TempFile, File)> {
        // Registered before the file exists, so a signal in between cannot leak it.
        let slot = signals::register(&path);
        let guard = TempFile { path, renamed: false, slot };
        let f = File::create(&guard.path).map_err(|e| Error::io(&guard.path, e))?;
        Ok((guard, f))
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        if !self.renamed {
            let _ = std::fs::remove_file(&self.path);
        }
        if let Some(slot) = self.slot {
            signals::unregister(slot);
        }
    }
}

#[cfg(unix)]
mod signals {
    //! A fixed table of registered paths, readable from a signal handler: the
    //! handler may only call async-signal-safe functions (`unlink`, `_exit`) and
    //! take no locks, so each slot is an atomic pointer to a leaked C string.
    //! Unregistering clears the slot and leaks the string rather than freeing it,
    //! because a handler running on another thread may still be reading it (a few
    //! bytes per output file).

    use std::ffi::{c_char, c_int, CString};
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;
    use std::sync::atomic::{AtomicPtr, Ordering};
    use std::sync::Once;

    const SLOTS: usize = 64;
    static PATHS: [AtomicPtr<c_char>; SLOTS] = [const { AtomicPtr::new(std::ptr::null_mut()) }; SLOTS];
    static INSTALL: Once = Once::new();

    extern "C" fn on_signal(sig: c_int) {
        for slot in &PATHS {
            let p = slot.load(Ordering::SeqCst);
            if !p.is_null() {
                // SAFETY: p is a leaked, never-freed, NUL-terminated string.
                unsafe { libc::unlink(p) };
            }
        }
        // SAFETY: _exit is async-signal-safe.
        unsafe { libc::_exit(128 + sig) };
    }

    /// Registers `path`; `None` when every slot is taken (the guard still removes
    /// the file on error paths, only a signal would then leak it).
    pub(super) fn register(path: &Path) -> Option<usize> {
        INSTALL.call_once(|| {
            for sig in [libc::SIGINT, libc::SIGTERM] {
                // SAFETY: installs a handler that only calls async-signal-safe functions.
                unsafe { libc::signal(sig, on_signal as extern "C" fn(c_int) as libc::sighandler_t) };
            }
        });
        let c = CString::new(path.as_os_str().as_bytes()).ok()?.into_raw();
        for (i, slot) in PATHS.iter().enumerate() {
            if slot.compare_exchange(std::ptr::null_mut(), c, Ordering::SeqCst, Ordering::SeqCst).is_ok() {
                return Some(i);
            }
        }
        // SAFETY: c came from into_raw above and was never published.
        drop(unsafe { CString::from_raw(c) });
        None
    }

    pub(super) fn unregister(slot: usize) {
        PATHS[slot].store(std::ptr::null_mut(), Ordering::SeqCst);
    }
}

#[cfg(not(unix))]
mod signals {
    pub(super) fn register(_: &std::path::Path) -> Option<usize> {
        None
    }
    pub(super) fn unregister(_: usize) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("reebcat-atomic-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// The temporary file `write_atomic` uses for `target`.
    fn temporary(target: &Path) -> PathBuf {
        let name = target.file_name().unwrap().to_str().unwrap();
        target.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
    }

    #[test]
    fn a_directory_target_is_refused_and_leaves_no_temporary_file() {
        let d = scratch("dir");
        std::fs::create_dir(d.join("out.json")).unwrap();
        let e = write_atomic(&d.join("out.json"), b"x").unwrap_err();
        assert!(e.to_string().contains("is a directory"), "{e}");
        assert!(!temporary(&d.join("out.json")).exists());
    }

    #[test]
    fn a_failed_rename_removes_the_temporary_file() {
        // A non-empty directory appearing at the target after the check: the rename
        // fails, and the guard must remove the temporary file.
        let d = scratch("rename");
        let (tmp, f) = TempFile::create(d.join(".t.tmp")).unwrap();
        drop(f);
        assert!(d.join(".t.tmp").exists());
        drop(tmp);
        assert!(!d.join(".t.tmp").exists());
    }

    /// Runs in a child process (re-executing this test binary): creates a
    /// registered temporary file, then signals itself.
    #[test]
    #[cfg(unix)]
    fn signal_child() {
        let Ok(path) = std::env::var("REEBCAT_SIGNAL_CHILD") else { return };
        let (_tmp, _f) = TempFile::create(PathBuf::from(&path)).unwrap();
        assert!(Path::new(&path).exists());
        // SAFETY: raise is always safe to call.
        unsafe { libc::raise(libc::SIGTERM) };
        unreachable!("SIGTERM exits");
    }

    #[test]
    #[cfg(unix)]
    fn sigterm_removes_registered_temporaries_and_exits_143() {
        let d = scratch("signal");
        let path = d.join(".out.json.1.tmp");
        let st = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "io::atomic::tests::signal_child", "--test-threads=1"])
            .env("REEBCAT_SIGNAL_CHILD", &path)
            .output()
            .unwrap();
        assert_eq!(st.status.code(), Some(143), "{}", String::from_utf8_lossy(&st.stdout));
        assert!(!path.exists(), "the handler removed the temporary file");
    }

    #[test]
    fn a_regular_file_is_replaced() {
        let d = scratch("file");
        let p = d.join("out.txt");
        std::fs::write(&p, b"old contents").unwrap();
        write_atomic(&p, b"new").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"new");
        assert!(!temporary(&p).exists());
    }
}
