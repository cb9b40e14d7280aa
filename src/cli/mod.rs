//! Command-line interface: parses arguments, calls the library, prints results.
//!
//! Every capability is a library function first; this layer only parses and
//! prints. Errors caused by input exit with code 2 and a message naming the file,
//! line or simplex at fault.

mod dtp;
mod enumerate;
mod fiber_surface;
mod jacobi;
mod spheres;
mod verify;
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
    /// Property-based verification: the engine against exact geometry on random meshes.
    Verify(verify::VerifyArgs),
    /// Work with catalogue files: merge parts of a split run, print a summary.
    Catalog(enumerate::CatalogArgs),
    /// Every triangulated 2-sphere on N vertices, once per type (THEORY §4.1).
    Spheres(spheres::SpheresArgs),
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
    let result: reebcat::Result<()> = match cli.command {
        Command::Enumerate(a) => enumerate::run_enumerate(a),
        Command::Catalog(a) => enumerate::run_catalog(a),
        Command::Shortcut(a) => enumerate::run_shortcut(a),
        Command::Verify(a) => verify::run(a),
        Command::Spheres(a) => spheres::run(a),
        Command::Dtp(a) => dtp::run(a),
        Command::Jacobi(a) => jacobi::run(a),
        Command::FiberSurface(a) => fiber_surface::run(a),
        Command::Mesh(a) => mesh::run(a),
        Command::ContourTree(a) => scalar::run(a),
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}
