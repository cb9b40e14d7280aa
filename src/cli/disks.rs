//! `reebcat disks`: every simplicial triangulated disk on N vertices, the links of
//! boundary vertices (THEORY §9.1).

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use reebcat::disk::generate::{count_by_boundary, iter_disks, MAX_VERTICES};
use reebcat::{Error, Result};

use super::out::Blocks;
use super::spheres::triangles_line;

/// Largest N accepted without `--force` (the spheres on N + 1 = 16 vertices, as
/// for `reebcat spheres`).
const SOFT_MAX: usize = 15;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum DiskFormat {
    /// One disk per line: sorted vertex triples `a b c` separated by `;` (as
    /// `reebcat spheres`); the boundary is the edges in one triangle.
    Triangles,
    /// One canonical code per line (`n:lists`: each vertex's neighbours
    /// counterclockwise in the cone over the boundary, an underscore for the cone's apex).
    Code,
}

/// Arguments of `reebcat disks`.
#[derive(Args, Debug)]
pub struct DisksArgs {
    /// Number of vertices N (3 <= N <= 15, or up to 31 with --force).
    #[arg(long, short = 'n')]
    vertices: usize,
    /// Print the number of types per boundary length (a `b<TAB>types` table
    /// with a total), or with --boundary only that number.
    #[arg(long)]
    count: bool,
    /// Only the disks with B boundary vertices (3 <= B <= N).
    #[arg(long, short = 'b')]
    boundary: Option<usize>,
    /// Output format.
    #[arg(long, value_enum, default_value = "triangles")]
    format: DiskFormat,
    /// Write to this file (atomically) instead of standard output (`-`: standard output).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Allow N above 15.
    #[arg(long)]
    force: bool,
}

pub fn run(a: DisksArgs) -> Result<()> {
    let n = a.vertices;
    if n < 3 {
        return Err(Error::Input(format!("--vertices {n}: a triangulated disk has at least 3 vertices")));
    }
    if n > MAX_VERTICES || (n > SOFT_MAX && !a.force) {
        return Err(Error::Input(format!(
            "--vertices {n}: above {SOFT_MAX} the enumeration is huge (it runs over the spheres on N + 1 \
             vertices, about 9x more per vertex); pass --force to try up to {MAX_VERTICES}"
        )));
    }
    if let Some(b) = a.boundary.filter(|b| !(3..=n).contains(b)) {
        return Err(Error::Input(format!(
            "--boundary {b}: a disk on {n} vertices has 3 to {n} boundary vertices"
        )));
    }
    let mut out = Blocks::new(a.out.as_deref());
    if a.count {
        let counts = count_by_boundary(n)?;
        match a.boundary {
            Some(b) => out.line(&counts[b].to_string())?,
            None => {
                out.line("b\ttypes")?;
                for (b, c) in counts.iter().enumerate().skip(3) {
                    out.line(&format!("{b}\t{c}"))?;
                }
                out.line(&format!("total\t{}", counts.iter().sum::<u64>()))?;
            }
        }
        return out.finish();
    }
    for t in iter_disks(n, a.boundary)? {
        match a.format {
            DiskFormat::Triangles => out.line(&triangles_line(&t.disk.sorted_triangles()))?,
            DiskFormat::Code => out.line(&t.code().to_string())?,
        }
    }
    out.finish()
}
