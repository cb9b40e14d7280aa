//! `reebcat verify`: property-based verification of the engine against geometry.

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use reebcat::io::{write_mesh, Format, MeshData};
use reebcat::Result;

/// Arguments of `reebcat verify`.
#[derive(Args, Debug)]
pub struct VerifyArgs {
    /// Number of random meshes (at most 10^6: every result is kept until the end,
    /// about 600 bytes each).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(..=1_000_000))]
    count: u64,
    /// Seed of the run (the same seed gives the same meshes and maps).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Catalogue to check membership against (JSON or binary); without it only
    /// engine-versus-geometry agreement is checked.
    #[arg(long)]
    catalog: Option<PathBuf>,
    /// Where to save the smallest failing mesh (VTU with fields f, g).
    #[arg(long, default_value = "verify-failure.vtu")]
    save_failure: PathBuf,
    /// Print every disagreement (default: the first 10).
    #[arg(long)]
    all: bool,
}

/// Runs `reebcat verify`; exits nonzero on any disagreement or completeness failure.
pub fn run(a: VerifyArgs) -> Result<i32> {
    let index = a.catalog.as_deref().map(reebcat::catalog::lookup::Index::load).transpose()?;
    let bar = ProgressBar::with_draw_target(Some(a.count), indicatif::ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} meshes  {per_sec}  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let (r, failing) = reebcat::verify::run(a.count, a.seed, index.as_ref(), &|d| bar.set_position(d))?;
    let cat = index.as_ref().map(|i| i.catalogue());
    bar.finish_and_clear();
    for (kind, n) in &r.by_type {
        println!("  {kind:<28} {n:>8}");
    }
    println!(
        "vertices {}, edges {}, crossings {} (separated crossings {}, skipped {}, beyond the catalogue's bounds {})",
        r.vertices, r.edges, r.crossings, r.separated_crossings, r.skipped, r.beyond_bounds
    );
    if let Some(c) = cat {
        println!("catalogue entries seen: {} of {}", r.entries_seen.len(), c.entries.len());
    }
    let [rv, re, rc] = r.reeb_checked_by_kind;
    println!(
        "reeb-graph oracle: {} agree with the engine ({rv} vertices, {re} edges, {rc} crossings), {} not checkable (map not in general position near the simplex)",
        r.reeb_checked, r.reeb_not_checkable
    );
    let limit = if a.all { usize::MAX } else { 10 };
    for f in r.disagreements.iter().take(limit) {
        println!("DISAGREEMENT {}: {}", f.simplex, f.what);
    }
    for f in r.not_in_catalogue.iter().take(limit) {
        println!("NOT IN CATALOGUE {}: {}", f.simplex, f.what);
    }
    for f in r.oracle_errors.iter().take(limit) {
        println!("ORACLE ERROR {}: {}", f.simplex, f.what);
    }
    if !r.oracle_errors.is_empty() {
        println!("{} meshes (or simplices, for the Reeb-graph oracle) where a geometric oracle failed", r.oracle_errors.len());
    }
    println!(
        "checked {} neighbourhoods in {} meshes: {} disagreements, {} not in catalogue",
        r.checked(),
        r.meshes,
        r.disagreements.len(),
        r.not_in_catalogue.len()
    );
    if let Some((name, cx, map)) = failing.into_iter().next() {
        let md = MeshData {
            complex: cx,
            positions: None,
            fields: vec![
                ("f".into(), map.values().iter().map(|p| p[0]).collect()),
                ("g".into(), map.values().iter().map(|p| p[1]).collect()),
            ],
            name: name.clone(),
        };
        write_mesh(&a.save_failure, &md, Format::Vtu)?;
        println!("smallest failing mesh ({name}) saved to {}", a.save_failure.display());
        return Ok(1);
    }
    Ok(0)
}
