//! `reebcat classify`: the census of local neighbourhoods of a mesh.

use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use reebcat::classify::{classify_with_progress, Outcome, Stage};
use reebcat::Result;

use super::input::{load, MapSource};

/// Arguments of `reebcat classify`.
#[derive(Args, Debug)]
pub struct ClassifyArgs {
    /// The mesh (.tet, .rsd, .vtk, .vtu).
    mesh: PathBuf,
    /// The catalogue to look neighbourhoods up in [default: catalog/v2/catalogue.json if present].
    #[arg(long)]
    catalog: Option<PathBuf>,
    #[command(flatten)]
    map: MapSource,
    /// Print the census as JSON.
    #[arg(long)]
    json: bool,
    /// List every simplex with its outcome.
    #[arg(long)]
    ids: bool,
}

/// Runs `reebcat classify`; exits 1 when a neighbourhood within the catalogue's
/// bounds is missing from it (a completeness failure).
pub fn run(a: ClassifyArgs) -> Result<i32> {
    let (data, map) = load(&a.mesh, &a.map)?;
    let default = Path::new("catalog/v2/catalogue.json");
    let cat_path = a
        .catalog
        .clone()
        .or_else(|| default.exists().then(|| default.to_path_buf()));
    let cat = cat_path
        .as_deref()
        .map(reebcat::catalog::lookup::Index::load)
        .transpose()?;
    // Drawn only when stderr is a terminal, and only once a run takes a while.
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{msg:<28} {bar:40} {pos}/{len}  {per_sec}  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let report = |stage: Stage, done: u64, total: u64| {
        let msg = match stage {
            Stage::JacobiSet => "Jacobi set and crossings",
            Stage::Neighbourhoods => "outer pairings",
            Stage::Signatures => "signatures",
        };
        if bar.length() != Some(total) || done == 0 {
            bar.set_message(msg);
            bar.set_length(total);
        }
        bar.set_position(done);
    };
    let census = classify_with_progress(&data.complex, &map, cat.as_ref(), &report);
    bar.finish_and_clear();
    let census = census?;
    let missing = census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::Missing)
        .count();
    if a.json {
        let s = serde_json::to_string_pretty(&census)
            .map_err(|e| reebcat::Error::Internal(e.to_string()))?;
        println!("{s}");
        return Ok(i32::from(missing > 0));
    }
    match &cat_path {
        Some(p) => println!("catalogue: {}", p.display()),
        None => println!("no catalogue (pass --catalog FILE): signatures only"),
    }
    println!(
        "{:>7}  {:<34} {:<22} signature",
        "count", "kind, parameters, type", "outcome"
    );
    for ((kind, sig, what), n) in census.counts() {
        println!("{n:>7}  {kind:<34} {what:<22} {sig}");
    }
    if a.ids {
        for it in &census.items {
            println!("{:<28} {:?}", it.simplex, it.outcome);
        }
    }
    let found = census
        .items
        .iter()
        .filter(|i| matches!(i.outcome, Outcome::Found(_)))
        .count();
    let known = census
        .items
        .iter()
        .filter(|i| matches!(i.outcome, Outcome::KnownClass { .. }))
        .count();
    let new = census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::New)
        .count();
    let unchecked = census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::Unchecked)
        .count();
    println!(
        "{} neighbourhoods classified: {found} in the catalogue, {known} beyond its bounds of a class it has at other degrees, \
         {new} of new classes, {missing} missing, \
         {unchecked} unchecked; {} separated crossings; {} interior simplices whose outer fiber reaches the boundary; \
         {} boundary simplices not classified",
        census.items.len() as u64 - census.reaches_boundary,
        census.separated_crossings,
        census.reaches_boundary,
        census.boundary_simplices
    );
    for it in census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::Missing)
    {
        println!(
            "MISSING {} ({} {:?}): {}",
            it.simplex,
            it.kind.as_str(),
            it.params,
            it.signature
        );
    }
    if !a.ids {
        // The full list is in --ids and --json; name the first few here.
        const SHOWN: usize = 10;
        let reach: Vec<_> = census
            .items
            .iter()
            .filter(|i| i.outcome == Outcome::ReachesBoundary)
            .collect();
        for it in reach.iter().take(SHOWN) {
            println!(
                "REACHES BOUNDARY {} ({} {:?}, {})",
                it.simplex,
                it.kind.as_str(),
                it.params,
                it.jacobi_type
            );
        }
        if reach.len() > SHOWN {
            println!(
                "... and {} more reaching the boundary (--ids lists every simplex)",
                reach.len() - SHOWN
            );
        }
    }
    Ok(i32::from(missing > 0))
}
