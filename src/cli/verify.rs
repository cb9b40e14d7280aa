//! `reebcat verify`: property-based verification of the engine against geometry.

use std::path::PathBuf;

use clap::Args;

use reebcat::io::{write_mesh, Format, MeshData};
use reebcat::catalog::html::natural_cmp;
use reebcat::Result;

use super::out::Progress;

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
    /// Meshes with boundary instead of closed ones: Freudenthal boxes with smooth
    /// and random maps, balls cut from bistellar spheres, solid tori.
    #[arg(long)]
    boundary: bool,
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
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
    /// No progress on standard error.
    #[arg(long, short)]
    quiet: bool,
}

/// Runs `reebcat verify`; exits nonzero on any disagreement or completeness failure.
pub fn run(a: VerifyArgs) -> Result<i32> {
    let index = match a.catalog.as_deref() {
        Some(p) => Some(super::out::load_index(Some(p), a.quiet)?.1),
        None => None,
    };
    let bar = Progress::new("verify", "meshes", Some(a.count), a.quiet);
    let family = if a.boundary { reebcat::verify::Family::Boundary } else { reebcat::verify::Family::Closed };
    let run = reebcat::verify::run(a.count, a.seed, family, index.as_ref(), &|d| bar.set(d, a.count));
    bar.finish();
    let (r, failing) = run?;
    let entries = index.as_ref().map(|i| i.len());
    // Kinds, then degrees numerically (n=4 before n=10).
    let mut by_type: Vec<(&String, &u64)> = r.by_type.iter().collect();
    by_type.sort_by(|x, y| natural_cmp(x.0, y.0));
    if a.json {
        let fails = |v: &[reebcat::verify::Failure]| -> Vec<serde_json::Value> {
            v.iter().map(|f| serde_json::json!({"simplex": f.simplex, "what": f.what})).collect()
        };
        let mut seen: Vec<&String> = r.entries_seen.iter().collect();
        seen.sort();
        let v = serde_json::json!({
            "count": a.count,
            "seed": a.seed,
            "boundary": a.boundary,
            "catalogue": a.catalog.as_ref().map(|p| p.display().to_string()),
            "meshes": r.meshes,
            "checked": r.checked(),
            "vertices": r.vertices,
            "edges": r.edges,
            "crossings": r.crossings,
            "separated_crossings": r.separated_crossings,
            "skipped": r.skipped,
            "boundary_edges": r.boundary_edges,
            "boundary_crossings": r.boundary_crossings,
            "reaching_vertices": r.reaching_vertices,
            "on_boundary": {"vertices": r.on_boundary[0], "edges": r.on_boundary[1], "crossings": r.on_boundary[2]},
            "beyond_bounds": r.beyond_bounds,
            "by_type": by_type.iter().map(|(k, n)| serde_json::json!({"type": k, "count": n})).collect::<Vec<_>>(),
            "entries_seen": seen,
            "reeb_checked": r.reeb_checked,
            "reeb_not_checkable": r.reeb_not_checkable,
            "disagreements": fails(&r.disagreements),
            "not_in_catalogue": fails(&r.not_in_catalogue),
            "oracle_errors": fails(&r.oracle_errors),
        });
        outln!("{}", serde_json::to_string_pretty(&v).map_err(|e| reebcat::Error::Internal(e.to_string()))?);
    } else {
        outln!(
            "verify: {} random {}meshes, seed {}, catalogue {}",
            a.count,
            if a.boundary { "boundary " } else { "" },
            a.seed,
            a.catalog.as_ref().map_or("none (engine against geometry only)".to_string(), |p| p.display().to_string())
        );
        outln!("  {:<28} {:>8}", "kind, degree, Jacobi type", "checked");
        for (kind, n) in &by_type {
            outln!("  {kind:<28} {n:>8}");
        }
    }
    if a.json {
        return finish_failure(&a, failing, r.disagreements.is_empty() && r.not_in_catalogue.is_empty(), true);
    }
    outln!(
        "vertices {}, edges {}, crossings {} (separated crossings {}, skipped {}, beyond the catalogue's bounds {})",
        r.vertices, r.edges, r.crossings, r.separated_crossings, r.skipped, r.beyond_bounds
    );
    if r.boundary_edges + r.boundary_crossings + r.reaching_vertices > 0 {
        outln!(
            "interior, reaching the boundary, checked with circle/arc marks: {} vertices, {} edges, {} crossings",
            r.reaching_vertices, r.boundary_edges, r.boundary_crossings
        );
    }
    let [bv, be, bc] = r.on_boundary;
    if bv + be + bc > 0 {
        outln!("on the boundary, checked with circle/arc marks: {bv} vertices, {be} edges, {bc} crossings");
    }
    if let Some(n) = entries {
        outln!("catalogue entries seen: {} of {n}", r.entries_seen.len());
    }
    let [rv, re, rc] = r.reeb_checked_by_kind;
    outln!(
        "reeb-graph oracle: {} agree with the engine ({rv} vertices, {re} edges, {rc} crossings), {} not checkable (map not in general position near the simplex)",
        r.reeb_checked, r.reeb_not_checkable
    );
    let limit = if a.all { usize::MAX } else { 10 };
    for f in r.disagreements.iter().take(limit) {
        outln!("DISAGREEMENT {}: {}", f.simplex, f.what);
    }
    for f in r.not_in_catalogue.iter().take(limit) {
        outln!("NOT IN CATALOGUE {}: {}", f.simplex, f.what);
    }
    for f in r.oracle_errors.iter().take(limit) {
        outln!("ORACLE ERROR {}: {}", f.simplex, f.what);
    }
    if !r.oracle_errors.is_empty() {
        outln!("{} meshes (or simplices, for the Reeb-graph oracle) where a geometric oracle failed", r.oracle_errors.len());
    }
    outln!(
        "checked {} neighbourhoods in {} meshes: {} disagreements, {} not in catalogue",
        r.checked(),
        r.meshes,
        r.disagreements.len(),
        r.not_in_catalogue.len()
    );
    finish_failure(&a, failing, true, false)
}

/// Saves the smallest failing mesh; the exit code.
fn finish_failure(a: &VerifyArgs, failing: Vec<reebcat::verify::NamedMesh>, ok: bool, quiet: bool) -> Result<i32> {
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
        let msg = format!("smallest failing mesh ({name}) saved to {}", a.save_failure.display());
        if quiet {
            eprintln!("{msg}");
        } else {
            outln!("{msg}");
        }
        return Ok(1);
    }
    Ok(i32::from(!ok))
}
