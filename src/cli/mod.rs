//! Command-line interface: parses arguments, calls the library, prints results.
//!
//! Every capability is a library function first; this layer only parses and
//! prints. Errors caused by input exit with code 2 and a message naming the file,
//! line or simplex at fault.
//!
//! Conventions shared by every command (see [`out`]): data goes to standard
//! output through `outln!`, whose errors propagate, so a closed pipe ends the
//! command with status 0 and nothing on standard error; `--out FILE` names
//! every output file and `-` means standard output; `-q` silences progress,
//! which goes to standard error; `--catalog` defaults to `$REEBCAT_CATALOG`,
//! then the published catalogue (`out::find_catalog`).

/// `println!` that returns the error of a closed pipe (with `?`) instead of panicking.
macro_rules! outln {
    () => { $crate::cli::out::stdout_fmt(format_args!(""), true)? };
    ($($t:tt)*) => { $crate::cli::out::stdout_fmt(format_args!($($t)*), true)? };
}

/// `print!` that returns the error of a closed pipe (with `?`) instead of panicking.
macro_rules! out {
    ($($t:tt)*) => { $crate::cli::out::stdout_fmt(format_args!($($t)*), false)? };
}

pub mod out;
mod catalog;
mod classify;
mod reeb_space;
mod disks;
mod dtp;
mod enumerate;
mod fiber_surface;
mod input;
mod memory;
mod jacobi;
mod spheres;
mod verify;
mod witness;
mod mesh;
mod scalar;

use clap::{Parser, Subcommand};

/// reebcat — the catalogue of local Reeb space structures of bivariate PL maps.
#[derive(Parser, Debug)]
#[command(name = "reebcat", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Enumerate every local neighbourhood up to the given degrees and write the catalogue.
    Enumerate(enumerate::EnumerateArgs),
    /// Compare the thesis's Jacobi-region shortcut with the reference linking rule.
    Shortcut(enumerate::ShortcutArgs),
    /// Census of the local neighbourhoods of a mesh, looked up in the catalogue.
    Classify(classify::ClassifyArgs),
    /// The global Reeb space of a mesh's map: sheets, Jacobi curves and singular points,
    /// each singular point named by its catalogue entry (THEORY §9.3).
    ReebSpace(reeb_space::ReebSpaceArgs),
    /// Property-based verification: the engine against exact geometry on random meshes.
    Verify(verify::VerifyArgs),
    /// Witness meshes of catalogue entries: search for them, re-verify them.
    Witness(witness::WitnessArgs),
    /// Work with catalogue files: merge, summary, verify, irreducible, html, certificates.
    Catalog(catalog::CatalogArgs),
    /// Find the catalogue entries of a signature graph, a vertex star or an edge.
    Lookup(catalog::LookupArgs),
    /// What an entry becomes when one sheet is removed (THEORY §5).
    Simplify(catalog::SimplifyArgs),
    /// Draw an entry as SVG (thesis Fig. 8.6 style).
    Draw(catalog::DrawArgs),
    /// One catalogue entry: its picture as text, its sheets by name (R<i>.<x>, as
    /// `simplify --sheet` takes them) and its transitions.
    Show(catalog::ShowArgs),
    /// Every triangulated 2-sphere on N vertices, once per type (THEORY §4.1).
    Spheres(spheres::SpheresArgs),
    /// Every triangulated disk on N vertices (boundary-vertex links), once per type (THEORY §9.1).
    Disks(disks::DisksArgs),
    /// Dihedral top permutations of a vertex link: count, list orbits, show one.
    Dtp(dtp::DtpArgs),
    /// Jacobi edges by type, crossings of their images, and singular vertices with
    /// their vertex Jacobi type, all read geometrically from the mesh.
    Jacobi(jacobi::JacobiArgs),
    /// The fiber surface (preimage) of a closed control polygon, written as OBJ or VTK.
    FiberSurface(fiber_surface::FiberSurfaceArgs),
    /// Inspect or generate meshes.
    Mesh(mesh::MeshArgs),
    /// Contour tree of a scalar field on a mesh or raw volume, with branch decomposition.
    ContourTree(scalar::ContourTreeArgs),
}

/// Runs the CLI and returns the process exit code.
pub fn run() -> i32 {
    let cli = Cli::parse();
    let result: reebcat::Result<i32> = match cli.command {
        Command::Enumerate(a) => enumerate::run_enumerate(a).map(|()| 0),
        Command::Catalog(a) => catalog::run_catalog(a),
        Command::Lookup(a) => catalog::run_lookup(a),
        Command::Simplify(a) => catalog::run_simplify(a),
        Command::Draw(a) => catalog::run_draw(a),
        Command::Show(a) => catalog::run_show(a),
        Command::Shortcut(a) => enumerate::run_shortcut(a).map(|()| 0),
        Command::Verify(a) => verify::run(a),
        Command::Witness(a) => witness::run(a),
        Command::Classify(a) => classify::run(a),
        Command::ReebSpace(a) => reeb_space::run(a),
        Command::Spheres(a) => spheres::run(a).map(|()| 0),
        Command::Disks(a) => disks::run(a).map(|()| 0),
        Command::Dtp(a) => dtp::run(a).map(|()| 0),
        Command::Jacobi(a) => jacobi::run(a).map(|()| 0),
        Command::FiberSurface(a) => fiber_surface::run(a).map(|()| 0),
        Command::Mesh(a) => mesh::run(a).map(|()| 0),
        Command::ContourTree(a) => scalar::run(a).map(|()| 0),
    };
    // Output is line-buffered; what is left goes out before the exit code.
    let result = result.and_then(|code| {
        std::io::Write::flush(&mut std::io::stdout()).map_err(|e| reebcat::Error::io("<stdout>", e))?;
        Ok(code)
    });
    match result {
        Ok(code) => code,
        // A reader that closed the pipe (`reebcat catalog summary | head`) has
        // what it wanted: not an error.
        Err(e) if out::is_broken_pipe(&e) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}
