//! What every command shares at the edge: standard output that reports errors
//! instead of panicking (a closed pipe ends the command quietly, see
//! [`super::run`]), output files where `-` means standard output, the
//! default catalogue, and progress on standard error.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use reebcat::{Error, Result};

/// Writes formatted text to standard output; the error of a closed pipe goes
/// up to [`super::run`], which exits 0.
pub fn stdout_fmt(args: std::fmt::Arguments, newline: bool) -> Result<()> {
    let mut o = std::io::stdout().lock();
    o.write_fmt(args)
        .and_then(|()| if newline { o.write_all(b"\n") } else { Ok(()) })
        .map_err(|e| Error::io("<stdout>", e))
}

/// Writes bytes to standard output and flushes.
pub fn stdout_bytes(bytes: &[u8]) -> Result<()> {
    let mut o = std::io::stdout().lock();
    o.write_all(bytes).and_then(|()| o.flush()).map_err(|e| Error::io("<stdout>", e))
}

/// Whether an error is a reader closing standard output (`| head`): the
/// reader's choice, not a failure.
pub fn is_broken_pipe(e: &Error) -> bool {
    matches!(e, Error::Io { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
}

/// `--out -`: the data goes to standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// Writes an output file atomically, or to standard output for `-`.
pub fn write_output(path: &Path, bytes: &[u8]) -> Result<()> {
    if is_stdout(path) {
        stdout_bytes(bytes)
    } else {
        reebcat::io::write_atomic(path, bytes)
    }
}

/// The files of `--out OUT [--binary]`: OUT, and with `binary` the binary form
/// next to it (OUT with the extension `.bin`).
fn catalogue_files(out: &Path, binary: bool) -> Vec<PathBuf> {
    let mut v = vec![out.to_path_buf()];
    if binary {
        v.push(out.with_extension("bin"));
    }
    v
}

/// Checks every file [`write_catalogue_files`] would write before any is
/// ([`reebcat::io::check_target`]; `-` is standard output), so that a refused one
/// does not leave the other replaced (issue 27, item 5).
pub fn check_catalogue_files(out: &Path, binary: bool) -> Result<()> {
    catalogue_files(out, binary)
        .iter()
        .filter(|p| !is_stdout(p))
        .try_for_each(|p| reebcat::io::check_target(p).map(|_| ()))
}

/// Writes a catalogue's JSON to `out` and, with `binary`, its binary form next to
/// it, both targets checked first ([`check_catalogue_files`]).
pub fn write_catalogue_files(out: &Path, binary: bool, cat: &reebcat::catalog::Catalogue) -> Result<()> {
    check_catalogue_files(out, binary)?;
    write_catalogue(out, cat)?;
    match catalogue_files(out, binary).get(1) {
        Some(bin) => reebcat::catalog::codec::save(bin, cat),
        None => Ok(()),
    }
}

/// Writes a catalogue's JSON to `path` (or standard output for `-`); a file is
/// streamed, never assembled in memory ([`reebcat::catalog::json::write_json`]).
pub fn write_catalogue(path: &Path, cat: &reebcat::catalog::Catalogue) -> Result<()> {
    if is_stdout(path) {
        stdout_bytes(reebcat::catalog::json::to_json(cat).as_bytes())
    } else {
        reebcat::io::write_atomic_with(path, &mut |w| reebcat::catalog::json::write_json(cat, w))
    }
}

/// Text output built line by line: to a file, written atomically at the end, or
/// to standard output a block at a time, so a long listing streams (a closed pipe
/// ends it through the error, see [`is_broken_pipe`]).
pub struct Blocks {
    file: Option<PathBuf>,
    buf: Vec<u8>,
}

impl Blocks {
    /// Output to `out` (`None` or `-`: standard output).
    pub fn new(out: Option<&Path>) -> Blocks {
        Blocks { file: out.filter(|p| !is_stdout(p)).map(Path::to_path_buf), buf: Vec::new() }
    }
    /// Appends one line (the newline is added).
    pub fn line(&mut self, text: &str) -> Result<()> {
        self.buf.extend_from_slice(text.as_bytes());
        self.buf.push(b'\n');
        if self.file.is_none() && self.buf.len() >= 1 << 16 {
            stdout_bytes(&self.buf)?;
            self.buf.clear();
        }
        Ok(())
    }
    /// Writes what is left (the whole file, atomically).
    pub fn finish(self) -> Result<()> {
        match &self.file {
            Some(path) => reebcat::io::write_atomic(path, &self.buf),
            None => stdout_bytes(&self.buf),
        }
    }
}

/// Refuses `-` for an output that is a folder.
pub fn folder_output(path: &Path, what: &str) -> Result<()> {
    if is_stdout(path) {
        return Err(Error::Input(format!("--out -: {what} writes a folder of files, give a folder")));
    }
    Ok(())
}

/// A note about an output written (`wrote FILE`): on standard output, and
/// left out when standard output carries the data itself.
pub fn note(to_stdout_data: bool, text: &str) -> Result<()> {
    if to_stdout_data {
        return Ok(());
    }
    stdout_fmt(format_args!("{text}"), true)
}

/// A report that goes with an output (a table): on standard output, or on
/// standard error when standard output carries the data itself.
pub fn report(to_stdout_data: bool, text: &str) -> Result<()> {
    if to_stdout_data {
        eprintln!("{text}");
        return Ok(());
    }
    stdout_fmt(format_args!("{text}"), true)
}

pub use reebcat::catalog::locate::CATALOG_ENV;

/// The catalogue to read: the `--catalog` flag, else `$REEBCAT_CATALOG`, else the
/// published one ([`reebcat::catalog::locate::find`]: the error lists every place
/// looked at and how to get it).
pub fn find_catalog(explicit: Option<&Path>) -> Result<PathBuf> {
    reebcat::catalog::locate::find(explicit)
}

/// The help of every `--catalog` flag.
pub const CATALOG_HELP: &str = "The catalogue: a split catalogue's folder (or its manifest), or a catalogue file (JSON or binary) [default: $REEBCAT_CATALOG, else the published catalog/v2/split: in the user's data folder (~/.local/share/reebcat/catalogue), the working directory, beside the executable, or the source tree it was built from]";

/// Opens the catalogue index of `--catalog`, or of the default catalogue; a split
/// catalogue without its index is read shard by shard, with a note on standard
/// error saying how to build the index (left out with `quiet`).
pub fn load_index(explicit: Option<&Path>, quiet: bool) -> Result<(PathBuf, reebcat::catalog::lookup::Index)> {
    let path = find_catalog(explicit)?;
    let index = reebcat::catalog::lookup::Index::load(&path)?;
    if let Some(note) = index.note().filter(|_| !quiet) {
        eprintln!("note: {note}");
    }
    Ok((path, index))
}

/// Progress of a long command on standard error: a bar on a terminal, else a
/// plain line at every tenth of the work (so logs show it too); nothing with `-q`.
pub struct Progress {
    bar: Option<ProgressBar>,
    plain: bool,
    what: String,
    unit: &'static str,
    total: AtomicU64,
    shown: AtomicU64,
    start: Instant,
}

impl Progress {
    /// `what` names the command (`witness check`), `unit` what is counted.
    pub fn new(what: &str, unit: &'static str, total: Option<u64>, quiet: bool) -> Progress {
        let terminal = std::io::stderr().is_terminal();
        let bar = (!quiet && terminal).then(|| {
            let b = ProgressBar::with_draw_target(total, ProgressDrawTarget::stderr());
            let style = ProgressStyle::with_template(&format!("{{msg}} {{bar:40}} {{pos}}/{{len}} {unit}  {{rate}}  ETA {{eta}}"))
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .with_key("rate", |s: &ProgressState, w: &mut dyn std::fmt::Write| {
                    let r = s.per_sec();
                    let _ = if r >= 10.0 { write!(w, "{r:.0}/s") } else { write!(w, "{r:.1}/s") };
                });
            b.set_style(style);
            b.set_message(what.to_string());
            b
        });
        Progress {
            bar,
            plain: !quiet && !terminal,
            what: what.to_string(),
            unit,
            total: AtomicU64::new(total.unwrap_or(0)),
            shown: AtomicU64::new(u64::MAX),
            start: Instant::now(),
        }
    }

    /// A new stage with its own total (e.g. classify's phases).
    pub fn stage(&self, msg: &str, total: u64) {
        self.total.store(total, Ordering::Relaxed);
        self.shown.store(u64::MAX, Ordering::Relaxed);
        if let Some(b) = &self.bar {
            b.set_message(msg.to_string());
            b.set_length(total);
            b.set_position(0);
        }
    }

    /// `done` of the total are done (callable from any thread).
    pub fn set(&self, done: u64, total: u64) {
        if total != self.total.load(Ordering::Relaxed) {
            self.total.store(total, Ordering::Relaxed);
            if let Some(b) = &self.bar {
                b.set_length(total);
            }
        }
        if let Some(b) = &self.bar {
            b.set_position(done);
        }
        if self.plain && total > 0 {
            let tenth = done.min(total) * 10 / total;
            let prev = self.shown.swap(tenth, Ordering::Relaxed);
            if prev != tenth {
                let secs = self.start.elapsed().as_secs_f64();
                let rate = if secs > 0.0 { done as f64 / secs } else { 0.0 };
                eprintln!(
                    "{}: {done}/{total} {} ({}%), {:.0} s, {}/s",
                    self.what,
                    self.unit,
                    tenth * 10,
                    secs,
                    if rate >= 10.0 { format!("{rate:.0}") } else { format!("{rate:.1}") }
                );
            }
        }
    }

    /// Runs `f`, which prints to standard error, with the bar hidden meanwhile.
    pub fn suspend<T>(&self, f: impl FnOnce() -> T) -> T {
        match &self.bar {
            Some(b) => b.suspend(f),
            None => f(),
        }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
