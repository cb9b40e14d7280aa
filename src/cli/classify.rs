//! `reebcat classify`: the census of local neighbourhoods of a mesh.

use std::path::{Path, PathBuf};

use std::collections::BTreeMap;

use clap::Args;
use reebcat::cancel::Cancel;
use reebcat::classify::{census_json, classify_with, Hooks, Outcome, Stage};
use reebcat::export::census_vtu::{census_grids, write_census_vtu};
use reebcat::{Error, Result};

use super::input::{load, ties, MeshInput};
use super::out::{self, find_catalog, is_stdout, Progress, CATALOG_ENV};

/// Refuses a `--out` that is not a `.vtu` file name, before the census is computed.
fn check_out(out: &Path) -> Result<()> {
    if is_stdout(out) {
        return Err(Error::Input(
            "--out -: the census for ParaView is two files (FILE.vtu and FILE.jacobi.vtu), not standard output; \
             give a file name ending in .vtu (--json prints the census on standard output)"
                .into(),
        ));
    }
    if !out.extension().is_some_and(|e| e.eq_ignore_ascii_case("vtu")) {
        return Err(Error::Input(format!(
            "--out {}: classify writes .vtu files (the mesh, and FILE.jacobi.vtu with the Jacobi set); \
             give a name ending in .vtu (--json prints the census as JSON)",
            out.display()
        )));
    }
    Ok(())
}

/// The census of a mesh against the catalogue the arguments name, as `classify`
/// computes it for `command` (`classify` or `reeb-space`, which shares it; the
/// census's estimate is checked against `--max-memory`, [`super::memory`]): an
/// explicit `--catalog` or `$REEBCAT_CATALOG` must exist, the published catalogue
/// is optional. The catalogue index reads what the census asks of it (of a split
/// catalogue the shards of the sites met, through the index when it has one;
/// docs/CATALOG.md, "Index"). Returns the census, the catalogue's path, and why
/// none was found.
pub(super) fn census_against(
    command: &str,
    complex: &reebcat::mesh::Complex,
    map: &reebcat::map::BivariateMap,
    input: &MeshInput,
    quiet: bool,
) -> Result<(reebcat::classify::Census, Option<PathBuf>, Option<String>)> {
    let catalog = input.catalog.as_deref();
    let (cat_path, not_found) = match find_catalog(catalog) {
        Ok(p) => (Some(p), None),
        Err(e) if catalog.is_none() && std::env::var_os(CATALOG_ENV).is_none() => (None, Some(e.to_string())),
        Err(e) => return Err(e),
    };
    let cat = match cat_path.as_deref() {
        Some(p) => Some(out::load_index(Some(p), quiet)?.1),
        None => None,
    };
    let bar = Progress::new("classify", "simplices", None, quiet);
    let report = |stage: Stage, done: u64, total: u64| {
        let msg = match stage {
            Stage::JacobiSet => "Jacobi set and crossings",
            Stage::Neighbourhoods => "outer pairings and signatures",
            Stage::Signatures => "census order",
        };
        if done == 0 {
            bar.stage(msg, total);
        }
        bar.set(done, total);
    };
    let estimate = |e: &reebcat::classify::Estimate| bar.suspend(|| super::memory::check(command, e, input.max_memory, quiet));
    let hooks = Hooks { progress: &report, cancel: Cancel::never(), estimate: Some(&estimate) };
    let census = classify_with(complex, map, cat.as_ref(), &hooks);
    bar.finish();
    Ok((census?, cat_path, not_found))
}

/// Arguments of `reebcat classify`.
#[derive(Args, Debug)]
pub struct ClassifyArgs {
    #[command(flatten)]
    input: MeshInput,
    /// Print the census as JSON (format: docs/CATALOG.md).
    #[arg(long)]
    json: bool,
    /// List every simplex with its outcome.
    #[arg(long)]
    ids: bool,
    /// Also write the census for ParaView and TTK: FILE.vtu, the mesh with per-vertex
    /// arrays, and FILE.jacobi.vtu, the Jacobi edges and crossings (arrays and codes:
    /// docs/CATALOG.md).
    #[arg(long, value_name = "FILE.vtu")]
    out: Option<PathBuf>,
    /// No progress on standard error, and no note of the files written.
    #[arg(long, short)]
    quiet: bool,
}

/// Runs `reebcat classify`; exits 1 when a neighbourhood within the catalogue's
/// bounds is missing from it (a completeness failure).
pub fn run(a: ClassifyArgs) -> Result<i32> {
    if let Some(out) = &a.out {
        check_out(out)?;
    }
    let (data, map) = load(&a.input.mesh, &a.input.map)?;
    let ties = ties(&data, &map);
    let (census, cat_path, not_found) = census_against("classify", &data.complex, &map, &a.input, a.quiet)?;
    let missing = census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::Missing)
        .count();
    if let Some(file) = &a.out {
        let grids = census_grids(&data.complex, data.positions.as_deref(), &map, &census)?;
        let [mesh, jacobi] = write_census_vtu(file, &grids)?;
        if !a.quiet {
            let crossings = grids.jacobi.cells.iter().filter(|c| c.0 == 1).count() / 2;
            let notes = [
                format!(
                    "wrote {} (the mesh: {} points, {} tetrahedra, per-vertex census arrays)",
                    mesh.display(),
                    grids.mesh.points.len(),
                    grids.mesh.cells.len()
                ),
                format!(
                    "wrote {} (the Jacobi set: {} edges as lines, {crossings} crossings as two vertices each)",
                    jacobi.display(),
                    grids.jacobi.cells.len() - 2 * crossings
                ),
            ];
            for n in notes {
                // With --json, standard output carries the census itself.
                out::report(a.json, &n)?;
            }
        }
    }
    if a.json {
        let mut v = census_json(&census);
        v["catalogue"] = serde_json::json!(cat_path.as_ref().map(|p| p.display().to_string()));
        v["map"] = match (&a.input.map.fields, a.input.map.random_map) {
            (Some(f), _) => serde_json::json!({"fields": f.split(',').map(str::trim).collect::<Vec<_>>()}),
            (None, seed) => serde_json::json!({"random_map": seed}),
        };
        v["ties_broken_symbolically"] = serde_json::json!(ties.iter().map(|(w, n)| serde_json::json!({"what": w, "count": n})).collect::<Vec<_>>());
        let s = serde_json::to_string_pretty(&v)
            .map_err(|e| reebcat::Error::Internal(e.to_string()))?;
        outln!("{s}");
        return Ok(i32::from(missing > 0));
    }
    if !ties.is_empty() {
        outln!(
            "note: the map is not generic ({}); the ties were broken symbolically (simulation of simplicity by vertex index, THEORY §1)",
            ties.iter().map(|(w, n)| format!("{n} {w}")).collect::<Vec<_>>().join(", ")
        );
    }
    match &cat_path {
        Some(p) => outln!("catalogue: {}", p.display()),
        None => outln!("no catalogue: signatures only ({})", not_found.unwrap_or_default()),
    }
    outln!(
        "{:>7}  {:<34} {:<22} signature",
        "count", "kind, parameters, type", "outcome"
    );
    for ((kind, sig, what), n) in census.counts() {
        outln!("{n:>7}  {kind:<34} {what:<22} {sig}");
    }
    if a.ids {
        for it in &census.items {
            outln!("{:<28} {:?}", it.simplex, it.outcome);
        }
    }
    let t = census.totals();
    let (found, known, new, unchecked) = (t.found, t.known_class, t.new, t.unchecked);
    let without_signature = census.items.iter().filter(|i| i.signature.is_empty()).count();
    outln!(
        "{} neighbourhoods classified ({without_signature} without a signature): {found} in the catalogue, \
         {known} beyond its bounds of a class it has at other degrees, {new} of new classes, {missing} missing, \
         {unchecked} unchecked, {} of kinds not catalogued yet (on the boundary, or vertices reaching it); \
         {} classified by their marked signature (meeting the boundary); {} separated crossings; \
         {} boundary vertices and edges examined",
        t.classified,
        t.uncatalogued,
        t.marked,
        census.separated_crossings,
        census.boundary_simplices
    );
    for it in census
        .items
        .iter()
        .filter(|i| i.outcome == Outcome::Missing)
    {
        outln!(
            "MISSING {} ({} {:?}): {}",
            it.simplex,
            it.kind.as_str(),
            it.params,
            it.signature
        );
    }
    if !a.ids {
        // The boundary's entries by id, a few per kind: the full list is in --ids and --json.
        const SHOWN: usize = 5;
        let mut shown: BTreeMap<&str, usize> = BTreeMap::new();
        for it in census.items.iter().filter(|i| i.boundary_signature.is_some()) {
            let n = shown.entry(it.kind.as_str()).or_default();
            *n += 1;
            if *n <= SHOWN {
                outln!(
                    "BOUNDARY {} ({} {:?}, {}): {} {}",
                    it.simplex,
                    it.kind.as_str(),
                    it.params,
                    it.jacobi_type,
                    it.outcome.describe(),
                    it.boundary_signature.as_deref().unwrap_or_default()
                );
            }
        }
        for (kind, n) in shown.iter().filter(|(_, &n)| n > SHOWN) {
            outln!("... and {} more of kind {kind} (--ids lists every simplex)", n - SHOWN);
        }
    }
    Ok(i32::from(missing > 0))
}
