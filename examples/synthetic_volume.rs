//! Writes a synthetic benchmark volume (sum of Gaussians plus noise, seeded) as a
//! raw little-endian f32 file, x fastest: the input of `scripts/bench-contour-tree`.
//!
//! `cargo run --release --example synthetic_volume -- N SEED OUT.raw`

use reebcat::scalar::grid::{synthetic_volume, Grid};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 4 {
        return Err("usage: synthetic_volume N SEED OUT.raw".into());
    }
    let n: usize = args[1].parse()?;
    let seed: u64 = args[2].parse()?;
    let grid = Grid::new(n, n, n)?;
    let values = synthetic_volume(grid, seed, 32, 0.05);
    let bytes: Vec<u8> = values
        .iter()
        .flat_map(|&v| (v as f32).to_le_bytes())
        .collect();
    reebcat::io::write_atomic(std::path::Path::new(&args[3]), &bytes)?;
    Ok(())
}
