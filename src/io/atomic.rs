//! Atomic output files: a temporary file in the target's folder, then a rename, so
//! an interrupted run never leaves a truncated file (a killed part of a split run
//! leaves no file and is simply rerun, docs/SPLIT-RUNS.md).
//!
//! Four things make that safe in practice:
//! * the target is checked first: a directory is refused, and a target that exists
//!   but is not a regular file (a character device such as `/dev/stdout`, a FIFO)
//!   is written in place — renaming over it would replace the device node;
//! * the temporary file is created exclusively (`O_EXCL | O_NOFOLLOW`): a file or
//!   symlink already at its path is never written through, truncated or removed,
//!   and another name is tried;
//! * the temporary file is owned by a [`TempFile`] guard that removes it on every
//!   error path (its `Drop`);
//! * while it exists its path is registered with a SIGINT/SIGTERM handler that
//!   removes every registered path and exits with `128 + signal` (130, 143), since
//!   a signal's default action runs no destructors;
//! * what no handler sees — SIGKILL, a crash, a power cut — leaves
//!   `.<name>.<pid>.tmp` (or the folder `.<name>.<pid>.new`) behind: the next
//!   write of the same target removes those whose process id is no longer running
//!   ([`remove_stale`], issue 27 item 15). A name whose numbers might be a live
//!   process's id is left, as is one of a process in another PID namespace
//!   sharing the folder (it is invisible here: then the other process's rename
//!   fails, and it reports it, rather than anything being overwritten).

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
    let name = check_target(path)?;
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file()) {
        return write_in_place(path, write);
    }
    stage(path, name, write)?.rename_onto(path)
}

/// Writes several files atomically and together (issue 27, item 4: a census is
/// `census.vtu` and `census.jacobi.vtu`): every target is checked and every
/// temporary file written in full before any target is replaced, so a refused
/// target, a full disk or a signal while writing leaves all of them as they were;
/// then the renames run with SIGINT and SIGTERM deferred, so a signal cannot fall
/// between them. Targets that are devices or FIFOs are written in place, after.
pub fn write_atomic_all(files: &[(&Path, &[u8])]) -> Result<()> {
    let names = files.iter().map(|(p, _)| check_target(p)).collect::<Result<Vec<_>>>()?;
    let in_place = |p: &Path| std::fs::metadata(p).is_ok_and(|m| !m.is_file());
    let mut staged = Vec::new();
    for ((p, bytes), name) in files.iter().zip(names) {
        if !in_place(p) {
            staged.push((*p, stage(p, name, &mut |w| w.write_all(bytes))?));
        }
    }
    signals::deferred(|| staged.into_iter().try_for_each(|(p, tmp)| tmp.rename_onto(p)))?;
    files.iter().filter(|(p, _)| in_place(p)).try_for_each(|(p, bytes)| write_in_place(p, &mut |w| w.write_all(bytes)))
}

/// Writes a folder of files as one (issue 27, item 6: a split catalogue is a
/// manifest and its shards): `fill` writes them into a new folder beside `dir`
/// (`.<name>.<pid>.new`), which then takes `dir`'s place — exchanged atomically
/// where the system can (Linux), else by two renames — and the old folder is
/// removed. An error while filling leaves `dir` as it was and removes the new
/// folder. The caller decides whether an existing `dir` may be replaced: every
/// file in it goes.
pub fn write_dir_atomic<T>(dir: &Path, fill: impl FnOnce(&Path) -> Result<T>) -> Result<T> {
    if std::fs::metadata(dir).is_ok_and(|m| !m.is_dir()) {
        return Err(Error::Input(format!("{}: is not a folder; the output must name a folder", dir.display())));
    }
    let Some(name) = dir.file_name().and_then(|n| n.to_str()) else {
        return Err(Error::Input(format!("{}: the output must name a folder", dir.display())));
    };
    let parent = dir.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    let fresh = NewDir::create(parent, name)?;
    let result = fill(&fresh.path)?;
    fresh.replace(dir)?;
    Ok(result)
}

/// A folder being filled beside its target, removed with its files when dropped
/// unless it took the target's place.
struct NewDir {
    path: PathBuf,
    placed: bool,
}

impl NewDir {
    /// A new empty folder `.<name>.<pid>[.<i>].new` in `parent` (an existing one is
    /// never reused: it may be another run's).
    fn create(parent: &Path, name: &str) -> Result<NewDir> {
        remove_stale(parent, name);
        let pid = std::process::id();
        for i in 0..TEMP_NAMES {
            let path = parent.join(if i == 0 { format!(".{name}.{pid}.new") } else { format!(".{name}.{pid}.{i}.new") });
            match std::fs::create_dir(&path) {
                Ok(()) => return Ok(NewDir { path, placed: false }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(Error::io(&path, e)),
            }
        }
        Err(Error::Input(format!("{}: {TEMP_NAMES} folders .{name}.{pid}*.new already exist there; remove them", parent.display())))
    }

    /// Puts the folder in `target`'s place; the old folder, if any, is removed.
    fn replace(mut self, target: &Path) -> Result<()> {
        if !target.exists() {
            std::fs::rename(&self.path, target).map_err(|e| Error::io(target, e))?;
            self.placed = true;
            return Ok(());
        }
        if exchange(&self.path, target).is_ok() {
            // `self.path` now holds the old folder, which the drop removes.
            return Ok(());
        }
        let old = self.path.with_extension("old");
        std::fs::rename(target, &old).map_err(|e| Error::io(target, e))?;
        if let Err(e) = std::fs::rename(&self.path, target) {
            let _ = std::fs::rename(&old, target);
            return Err(Error::io(target, e));
        }
        self.placed = true;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    }
}

impl Drop for NewDir {
    fn drop(&mut self) {
        if !self.placed {
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}

/// Exchanges two paths atomically (`renameat2` with `RENAME_EXCHANGE`).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use std::os::unix::ffi::OsStrExt;
    let c = |p: &Path| std::ffi::CString::new(p.as_os_str().as_bytes()).map_err(std::io::Error::other);
    let (a, b) = (c(a)?, c(b)?);
    // SAFETY: two NUL-terminated paths relative to the working directory.
    let r = unsafe { libc::renameat2(libc::AT_FDCWD, a.as_ptr(), libc::AT_FDCWD, b.as_ptr(), libc::RENAME_EXCHANGE) };
    if r == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

/// No atomic exchange here: the caller falls back to two renames.
#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn exchange(_: &Path, _: &Path) -> std::io::Result<()> {
    Err(std::io::Error::from(std::io::ErrorKind::Unsupported))
}

/// The temporary file of target `path` (file name `name`) in its folder (made if
/// missing), with what `write` writes, flushed and synced.
fn stage(path: &Path, name: &str, write: &mut dyn FnMut(&mut dyn Write) -> std::io::Result<()>) -> Result<TempFile> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let (tmp, f) = TempFile::create_beside(dir, name)?;
    let mut buf = std::io::BufWriter::with_capacity(1 << 20, f);
    write(&mut buf).map_err(|e| Error::io(&tmp.path, e))?;
    let f = buf.into_inner().map_err(|e| Error::io(&tmp.path, e.into_error()))?;
    f.sync_all().map_err(|e| Error::io(&tmp.path, e))?;
    Ok(tmp)
}

/// Checks that [`write_atomic`] can write `path` without writing anything: it
/// names a file (not a directory), and its folder exists or can be made (its
/// nearest existing ancestor is a directory). Returns the file name. A command
/// writing several outputs checks them all first, so that one refused target
/// leaves the others as they were (issue 27, item 5).
pub fn check_target(path: &Path) -> Result<&str> {
    if std::fs::metadata(path).is_ok_and(|m| m.is_dir()) {
        return Err(Error::Input(format!("{}: is a directory; the output must name a file", path.display())));
    }
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return Err(Error::Input(format!("{}: the output must name a file", path.display())));
    };
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if let Some(existing) = dir.ancestors().find(|a| a.as_os_str().is_empty() || a.exists()) {
        if !existing.as_os_str().is_empty() && !existing.is_dir() {
            return Err(Error::Input(format!(
                "{}: {} is not a directory, so the output cannot be made there",
                path.display(),
                existing.display()
            )));
        }
    }
    Ok(name)
}

/// Writes to an existing non-regular file (device, FIFO) without replacing it.
fn write_in_place(path: &Path, write: &mut dyn FnMut(&mut dyn Write) -> std::io::Result<()>) -> Result<()> {
    let f = std::fs::OpenOptions::new().write(true).open(path).map_err(|e| Error::io(path, e))?;
    let mut buf = std::io::BufWriter::with_capacity(1 << 20, f);
    write(&mut buf).map_err(|e| Error::io(path, e))?;
    buf.flush().map_err(|e| Error::io(path, e))
}

/// Removes from `dir` the leftovers of writes of target `name` by processes that
/// are no longer running: files (or symlinks) `.<name>.<pid>[.<i>].tmp` and
/// folders `.<name>.<pid>[.<i>].new`. A leftover is removed only when every number
/// in its name is the id of no running process (the name `.x.json.12.345.tmp` is
/// also that of target `x.json.12` written by process 345), never one of this
/// process (its own names are skipped, [`TempFile::create_beside`]). Best effort:
/// a leftover that cannot be removed is left.
fn remove_stale(dir: &Path, name: &str) {
    let Ok(entries) = std::fs::read_dir(if dir.as_os_str().is_empty() { Path::new(".") } else { dir }) else { return };
    let prefix = format!(".{name}.");
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(rest) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else { continue };
        let (numbers, folder) = match (rest.strip_suffix(".tmp"), rest.strip_suffix(".new")) {
            (Some(n), _) => (n, false),
            (_, Some(n)) => (n, true),
            _ => continue,
        };
        let ids: Option<Vec<u32>> = numbers.split('.').map(|n| n.parse().ok().filter(|_| n.bytes().all(|b| b.is_ascii_digit()))).collect();
        let Some(ids) = ids.filter(|ids| (1..=2).contains(&ids.len())) else { continue };
        if ids.iter().any(|&id| process_may_run(id)) {
            continue;
        }
        let path = entry.path();
        let Ok(meta) = std::fs::symlink_metadata(&path) else { continue };
        let _ = if folder && meta.is_dir() {
            std::fs::remove_dir_all(&path)
        } else if !meta.is_dir() {
            std::fs::remove_file(&path)
        } else {
            continue;
        };
    }
}

/// Whether a process with id `id` may be running: this one, one that exists
/// (`kill(id, 0)` succeeds or is not permitted), or any where that cannot be told.
#[cfg(unix)]
fn process_may_run(id: u32) -> bool {
    let Ok(pid) = libc::pid_t::try_from(id) else { return false };
    if id == std::process::id() || pid <= 0 {
        return true;
    }
    // SAFETY: signal 0 only checks that the process exists and may be signalled.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
}

/// Without `kill(2)`, no process is known to be gone.
#[cfg(not(unix))]
fn process_may_run(_: u32) -> bool {
    true
}

/// A temporary file that is removed when dropped, unless it is to be kept.
struct TempFile {
    path: PathBuf,
    /// Renamed into place, or never created by us: not to be removed.
    keep: bool,
    slot: Option<usize>,
}

/// How many temporary names [`TempFile::create_beside`] tries before giving up.
const TEMP_NAMES: u32 = 64;

impl TempFile {
    /// Creates a new temporary file for the target `name` in `dir`:
    /// `.<name>.<pid>.tmp`, or `.<name>.<pid>.<i>.tmp` when that exists. An
    /// existing path is never opened, removed or followed: it may be a symlink
    /// planted to make the write land elsewhere (issue 27, item 7), or the
    /// leftover of a killed run with a recycled process id.
    fn create_beside(dir: &Path, name: &str) -> Result<(TempFile, File)> {
        remove_stale(dir, name);
        let pid = std::process::id();
        for i in 0..TEMP_NAMES {
            let file = if i == 0 { format!(".{name}.{pid}.tmp") } else { format!(".{name}.{pid}.{i}.tmp") };
            match TempFile::create(dir.join(file)) {
                Err(Error::Io { source, .. }) if source.kind() == std::io::ErrorKind::AlreadyExists => continue,
                other => return other,
            }
        }
        Err(Error::Input(format!(
            "{}: {TEMP_NAMES} temporary files .{name}.{pid}*.tmp already exist there; remove them",
            dir.display()
        )))
    }

    /// Creates the file at `path`, which must not exist (`O_CREAT | O_EXCL`, and
    /// `O_NOFOLLOW`: a symlink at `path` is an error, never followed), and
    /// registers it for signal cleanup.
    fn create(path: PathBuf) -> Result<(TempFile, File)> {
        // Registered before the file exists, so a signal in between cannot leak it.
        let slot = signals::register(&path);
        let mut guard = TempFile { path, keep: false, slot };
        let mut options = std::fs::OpenOptions::new();
        options.write(true).create_new(true);
        #[cfg(unix)]
        std::os::unix::fs::OpenOptionsExt::custom_flags(&mut options, libc::O_NOFOLLOW);
        match options.open(&guard.path) {
            Ok(f) => Ok((guard, f)),
            Err(e) => {
                // Not ours: whatever is at the path stays.
                guard.keep = true;
                Err(Error::io(&guard.path, e))
            }
        }
    }
}

impl TempFile {
    /// Renames the file onto `target`, after which it is the target's to keep.
    fn rename_onto(mut self, target: &Path) -> Result<()> {
        std::fs::rename(&self.path, target).map_err(|e| Error::io(target, e))?;
        self.keep = true;
        Ok(())
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        if !self.keep {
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
    use std::sync::atomic::{AtomicBool, AtomicI32, AtomicPtr, Ordering};
    use std::sync::Once;

    const SLOTS: usize = 64;
    static PATHS: [AtomicPtr<c_char>; SLOTS] = [const { AtomicPtr::new(std::ptr::null_mut()) }; SLOTS];
    static INSTALL: Once = Once::new();

    /// Set while [`deferred`] runs: the handler then only records its signal.
    static DEFERRING: AtomicBool = AtomicBool::new(false);
    /// A signal that arrived while deferring (0: none).
    static PENDING: AtomicI32 = AtomicI32::new(0);

    extern "C" fn on_signal(sig: c_int) {
        if DEFERRING.load(Ordering::SeqCst) {
            PENDING.store(sig, Ordering::SeqCst);
            return;
        }
        clean_up_and_exit(sig);
    }

    /// Runs `f` with SIGINT and SIGTERM deferred until it returns, then acts on one
    /// that arrived meanwhile as the handler would have. A handler running on any
    /// thread sees the flag, unlike a per-thread signal mask. One deferring caller
    /// at a time: output files are written from one thread.
    pub(super) fn deferred<T>(f: impl FnOnce() -> T) -> T {
        DEFERRING.store(true, Ordering::SeqCst);
        let r = f();
        DEFERRING.store(false, Ordering::SeqCst);
        match PENDING.swap(0, Ordering::SeqCst) {
            0 => r,
            sig => clean_up_and_exit(sig),
        }
    }

    /// Removes every registered path and exits with `128 + sig`.
    fn clean_up_and_exit(sig: c_int) -> ! {
        for slot in &PATHS {
            let p = slot.load(Ordering::SeqCst);
            if !p.is_null() {
                // SAFETY: p is a leaked, never-freed, NUL-terminated string.
                unsafe { libc::unlink(p) };
            }
        }
        // SAFETY: _exit is async-signal-safe.
        unsafe { libc::_exit(128 + sig) }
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
    pub(super) fn deferred<T>(f: impl FnOnce() -> T) -> T {
        f()
    }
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

    /// Re-runs this test binary as the child test `child` of this module with
    /// `var=path` in its environment, and asserts it exits 143 (SIGTERM).
    #[cfg(unix)]
    fn run_child(child: &str, var: &str, path: &Path) {
        let st = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", &format!("io::atomic::tests::{child}"), "--test-threads=1"])
            .env(var, path)
            .output()
            .unwrap();
        assert_eq!(st.status.code(), Some(143), "{}", String::from_utf8_lossy(&st.stdout));
    }

    #[test]
    #[cfg(unix)]
    fn sigterm_removes_registered_temporaries_and_exits_143() {
        let path = scratch("signal").join(".out.json.1.tmp");
        run_child("signal_child", "REEBCAT_SIGNAL_CHILD", &path);
        assert!(!path.exists(), "the handler removed the temporary file");
    }

    /// Runs in a child process: a signal raised inside [`signals::deferred`] waits
    /// for it to return (the marker file is written), then exits as usual.
    #[test]
    #[cfg(unix)]
    fn deferred_signal_child() {
        let Ok(path) = std::env::var("REEBCAT_DEFERRED_CHILD") else { return };
        let (_tmp, _f) = TempFile::create(PathBuf::from(&path)).unwrap();
        signals::deferred(|| {
            // SAFETY: raise is always safe to call.
            unsafe { libc::raise(libc::SIGTERM) };
            std::fs::write(format!("{path}.marker"), b"after").unwrap();
        });
        unreachable!("the deferred SIGTERM exits");
    }

    #[test]
    #[cfg(unix)]
    fn a_signal_during_the_renames_waits_for_them() {
        let d = scratch("deferred");
        let path = d.join(".pair.1.tmp");
        run_child("deferred_signal_child", "REEBCAT_DEFERRED_CHILD", &path);
        assert!(d.join(".pair.1.tmp.marker").exists(), "the deferred work ran to its end");
        assert!(!path.exists(), "the handler's clean-up ran after it");
    }

    /// Runs in a child process: makes the temporary file of a write of the target
    /// named by the variable, then dies by SIGKILL, which no handler sees.
    #[test]
    #[cfg(unix)]
    fn killed_child() {
        let Ok(path) = std::env::var("REEBCAT_KILLED_CHILD") else { return };
        let target = PathBuf::from(&path);
        let (_tmp, _f) = TempFile::create_beside(target.parent().unwrap(), "out.json").unwrap();
        // SAFETY: raise is always safe to call.
        unsafe { libc::raise(libc::SIGKILL) };
        unreachable!("SIGKILL ends the process");
    }

    /// The names in `d`, sorted.
    fn names(d: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    #[cfg(unix)]
    fn a_write_removes_what_a_killed_write_of_the_same_target_left() {
        let d = scratch("killed");
        let target = d.join("out.json");
        let st = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "io::atomic::tests::killed_child", "--test-threads=1"])
            .env("REEBCAT_KILLED_CHILD", &target)
            .status()
            .unwrap();
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(st.signal(), Some(libc::SIGKILL));
        let left = names(&d);
        assert!(left.len() == 1 && left[0].starts_with(".out.json.") && left[0].ends_with(".tmp"), "{left:?}");
        // A killed folder write of the same name, and leftovers of other targets, which stay.
        let dead = left[0].trim_start_matches(".out.json.").trim_end_matches(".tmp").to_string();
        std::fs::create_dir(d.join(format!(".out.json.{dead}.new"))).unwrap();
        std::fs::create_dir(d.join(format!(".out.json.d.{dead}.new"))).unwrap();
        std::fs::write(d.join(format!(".other.json.{dead}.tmp")), b"not this target's").unwrap();
        write_atomic(&target, b"new").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        assert_eq!(names(&d), [format!(".other.json.{dead}.tmp"), format!(".out.json.d.{dead}.new"), "out.json".into()]);
        write_dir_atomic(&d.join("out.json.d"), |_| Ok(())).unwrap();
        assert_eq!(names(&d), [format!(".other.json.{dead}.tmp"), "out.json".into(), "out.json.d".into()]);
    }

    #[test]
    #[cfg(unix)]
    fn what_a_running_process_is_writing_is_left() {
        let d = scratch("running");
        let mut child = std::process::Command::new("sleep").arg("30").spawn().unwrap();
        let live = d.join(format!(".out.json.{}.tmp", child.id()));
        std::fs::write(&live, b"being written").unwrap();
        // Also a name whose last number is the live id (target `out.json.7`).
        let other = d.join(format!(".out.json.7.{}.tmp", child.id()));
        std::fs::write(&other, b"being written").unwrap();
        write_atomic(&d.join("out.json"), b"x").unwrap();
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(live.exists() && other.exists());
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
