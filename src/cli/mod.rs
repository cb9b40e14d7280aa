//! Command-line interface: parses arguments, calls the library, prints results.
//!
//! Every capability is a library function first; this layer only parses and
//! prints. Errors caused by input exit with code 2 and a message naming the file,
//! line or simplex at fault.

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
    /// Contour tree of a scalar field on a mesh or raw volume, with branch decomposition.
    ContourTree(scalar::ContourTreeArgs),
}

/// Runs the CLI and returns the process exit code.
pub fn run() -> i32 {
    let cli = Cli::parse();
    let result: reebcat::Result<()> = match cli.command {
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
