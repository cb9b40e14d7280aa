//! `reebcat spheres`: every triangulated 2-sphere on N vertices (THEORY §4.1).

use std::io::Write;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use reebcat::sphere::generate::{self, Part, MAX_VERTICES};
use reebcat::sphere::planar_code;
use reebcat::{Error, Result};

/// Largest N accepted without `--force` (N = 16 already has 17,490,241 types).
const SOFT_MAX: usize = 16;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SphereFormat {
    /// One sphere per line: sorted vertex triples `a b c` separated by `;`.
    Triangles,
    /// plantri's binary planar_code (with header).
    PlanarCode,
    /// One canonical code per line (`n:lists`: the vertex count, then each vertex's
    /// neighbours in canonical order).
    Code,
}

/// Arguments of `reebcat spheres`.
#[derive(Args, Debug)]
pub struct SpheresArgs {
    /// Number of vertices N (4 <= N <= 16, or up to 32 with --force).
    #[arg(long, short = 'n')]
    vertices: usize,
    /// Print only the number of types.
    #[arg(long)]
    count: bool,
    /// Output format.
    #[arg(long, value_enum, default_value = "triangles")]
    format: SphereFormat,
    /// Only part I of N, counted from 1 (1 <= I <= N, e.g. 2/8; as in `enumerate
    /// --part`); the parts are disjoint and cover everything.
    #[arg(long)]
    part: Option<String>,
    /// Write to this file (atomically) instead of standard output (`-`: standard output).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Allow N above 16.
    #[arg(long)]
    force: bool,
}

/// The `triangles` line of a sphere or disk from its sorted triangles
/// (`sorted_triangles()`): sorted triples, sorted, `;`-separated.
pub fn triangles_line(sorted: &[[u32; 3]]) -> String {
    let t: Vec<String> = sorted
        .iter()
        .map(|t| format!("{} {} {}", t[0], t[1], t[2]))
        .collect();
    t.join(";")
}

pub fn run(a: SpheresArgs) -> Result<()> {
    let n = a.vertices;
    if n < 4 {
        return Err(Error::Input(format!(
            "--vertices {n}: a triangulated sphere has at least 4 vertices"
        )));
    }
    if n > MAX_VERTICES || (n > SOFT_MAX && !a.force) {
        return Err(Error::Input(format!(
            "--vertices {n}: above {SOFT_MAX} the enumeration is huge (about 9x more per vertex); \
             pass --force to try up to {MAX_VERTICES}"
        )));
    }
    // The same base as `enumerate --part`: I counts from 1.
    let part = match &a.part {
        Some(p) => {
            let (i, n) = reebcat::enumerate::parse_part(p)?;
            Part { index: i as usize - 1, count: n as usize }
        }
        None => Part::WHOLE,
    };
    let out = a.out.clone().filter(|p| !super::out::is_stdout(p));
    let mut buf: Vec<u8> = Vec::new();
    if a.count {
        writeln!(buf, "{}", generate::count_spheres(n, part)?).map_err(|e| Error::io("<buffer>", e))?;
        return emit(&out, &buf);
    }
    // Spheres are encoded as they come (one subtree at a time), so memory holds
    // bytes, not `Sphere` values; standard output is streamed in blocks.
    let mut stdout = std::io::stdout().lock();
    if a.format == SphereFormat::PlanarCode {
        buf.extend_from_slice(planar_code::HEADER);
    }
    for s in generate::iter_spheres(n, part)? {
        match a.format {
            SphereFormat::PlanarCode => planar_code::write_one(&s, &mut buf)?,
            SphereFormat::Code => {
                buf.extend_from_slice(s.canonical_code().to_string().as_bytes());
                buf.push(b'\n');
            }
            SphereFormat::Triangles => {
                buf.extend_from_slice(triangles_line(&s.sorted_triangles()).as_bytes());
                buf.push(b'\n');
            }
        }
        if out.is_none() && buf.len() >= 1 << 16 {
            if !write_stdout(&mut stdout, &buf)? {
                return Ok(());
            }
            buf.clear();
        }
    }
    if out.is_none() {
        write_stdout(&mut stdout, &buf)?;
        return Ok(());
    }
    emit(&out, &buf)
}

/// Writes to standard output; `Ok(false)` when the reader closed the pipe
/// (`| head`), which is the reader's choice, not an error.
fn write_stdout(out: &mut impl Write, bytes: &[u8]) -> Result<bool> {
    match out.write_all(bytes).and_then(|_| out.flush()) {
        Ok(()) => Ok(true),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(false),
        Err(e) => Err(Error::io("<stdout>", e)),
    }
}

/// Writes `bytes` to the file (atomically) or to standard output.
fn emit(out: &Option<PathBuf>, bytes: &[u8]) -> Result<()> {
    match out {
        Some(path) => reebcat::io::write_atomic(path, bytes),
        None => write_stdout(&mut std::io::stdout().lock(), bytes).map(|_| ()),
    }
}
