//! `reebcat witness`: search for, and re-verify, witness meshes of catalogue entries.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use clap::{Args, Subcommand};

use reebcat::catalog::lookup::Index;
use reebcat::catalog::Catalogue;
use reebcat::verify::Family;
use reebcat::witness::{self, Coverage, Goal, Witness};
use reebcat::{Error, Result};

use super::out::{load_index, Progress, CATALOG_HELP};

/// Arguments of `reebcat witness`.
#[derive(Args, Debug)]
pub struct WitnessArgs {
    #[command(subcommand)]
    command: WitnessCommand,
}

/// The goal bounds, shared by both subcommands.
#[derive(Args, Debug, Clone, Copy)]
struct GoalArgs {
    /// Entries of vertex degree up to this need a witness.
    #[arg(long, default_value_t = 6)]
    vertex_degree: u32,
    /// Edge entries of edge degree up to this (type k <= degree / 2) need a witness.
    #[arg(long, default_value_t = 6)]
    edge_degree: u32,
    /// Crossing entries of type up to this need a witness.
    #[arg(long, default_value_t = 3)]
    crossing_type: u32,
    /// Boundary-kind edge and crossing entries with at most this many exit points
    /// (2k, j, 2k+2m, or both edges' together) need a witness; 0: none.
    #[arg(long, default_value_t = 8)]
    boundary_points: u32,
    /// Boundary-kind vertex entries (vertex_boundary, boundary_vertex) up to this degree need a witness; 0: none.
    #[arg(long, default_value_t = 5)]
    boundary_vertex_degree: u32,
}

impl From<GoalArgs> for Goal {
    fn from(g: GoalArgs) -> Goal {
        Goal {
            vertex_degree: g.vertex_degree,
            edge_degree: g.edge_degree,
            crossing_type: g.crossing_type,
            boundary_points: g.boundary_points,
            boundary_vertex_degree: g.boundary_vertex_degree,
        }
    }
}

#[derive(Subcommand, Debug)]
enum WitnessCommand {
    /// Search random and steered meshes for witnesses, improving those in DIR
    /// (each is re-verified before it is written), and write DIR/COVERAGE.md.
    Search {
        #[arg(long, help = CATALOG_HELP)]
        catalog: Option<PathBuf>,
        /// The witness folder (e.g. proofs/witnesses).
        #[arg(long)]
        dir: PathBuf,
        /// Number of meshes to try.
        #[arg(long, default_value_t = 2000)]
        count: u64,
        /// Seed of the search.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Search the meshes with boundary of `verify --boundary` for witnesses of
        /// the boundary kinds (instead of closed meshes for the closed kinds).
        #[arg(long)]
        boundary: bool,
        #[command(flatten)]
        goal: GoalArgs,
        /// No progress on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Re-key every witness in DIR whose entry id is not in the catalogue to the
    /// entry its simplex classifies as (after a change of ids, e.g. schema 1 to 2),
    /// re-verify it, and rename its file; exit 1 when one cannot be re-keyed.
    Migrate {
        #[arg(long, help = CATALOG_HELP)]
        catalog: Option<PathBuf>,
        /// The witness folder.
        dir: PathBuf,
    },
    /// Re-verify every witness in DIR and print the coverage; exit 1 on a failure.
    Check {
        #[arg(long, help = CATALOG_HELP)]
        catalog: Option<PathBuf>,
        /// The witness folder.
        dir: PathBuf,
        #[command(flatten)]
        goal: GoalArgs,
        /// Print the report (failures, coverage) as JSON.
        #[arg(long)]
        json: bool,
        /// No progress on standard error.
        #[arg(long, short)]
        quiet: bool,
    },
}

/// Runs `reebcat witness`.
pub fn run(a: WitnessArgs) -> Result<i32> {
    match a.command {
        WitnessCommand::Search { catalog, dir, count, seed, boundary, goal, quiet } => {
            let (catalog, index) = load_index(catalog.as_deref(), quiet)?;
            let goal: Goal = goal.into();
            let existing = if dir.is_dir() { witness::load_dir(&dir)? } else { Vec::new() };
            let bar = Progress::new("witness search: re-checking", "witnesses", None, quiet);
            let checked = witness::check_all_with_progress(&index, existing, &|d, t| bar.set(d, t));
            bar.finish();
            for (file, why) in &checked.failures {
                outln!("dropping {file}: {why}");
            }
            let mut found = checked.passed;
            let before = found.clone();
            let bar = Progress::new("witness search", "meshes", Some(count), quiet);
            let family = if boundary { Family::Boundary } else { Family::Closed };
            let searched = witness::search(&index, &goal, family, count, seed, &mut found, &|d| bar.set(d, count));
            bar.finish();
            searched?;
            // Every new witness is re-verified by the full check before it is kept.
            let new: Vec<(String, Witness)> = found
                .iter()
                .filter(|(id, w)| before.get(*id) != Some(w))
                .map(|(id, w)| (id.clone(), w.clone()))
                .collect();
            let n_new = new.len();
            let rep = witness::check_all(&index, new);
            for (id, why) in &rep.failures {
                outln!("candidate for {id} failed its check: {why}");
                match before.get(id) {
                    Some(old) => found.insert(id.clone(), old.clone()),
                    None => found.remove(id),
                };
            }
            witness::save_dir(&dir, &found)?;
            outln!("{} new or smaller witnesses of {n_new} candidates kept", rep.passed.len());
            let cov = Coverage::new(index.entries_where(&|kind, degree| goal.may_hold(kind, degree))?, &goal, &found);
            write_coverage(&dir, &cov, &goal, &format!(
                    "reebcat witness search --catalog {} --dir {} --count {count} --seed {seed}{}",
                    catalog.display(),
                    dir.display(),
                    if boundary { " --boundary" } else { "" }
                ))?;
            print_coverage(&cov, &found)?;
            Ok(i32::from(!rep.failures.is_empty()))
        }
        WitnessCommand::Migrate { catalog, dir } => {
            let (_, index) = load_index(catalog.as_deref(), false)?;
            let (mut kept, mut moved, mut failed) = (0, 0, 0);
            for (file, w) in witness::load_dir(&dir)? {
                if index.entry(&w.entry)?.is_some() {
                    kept += 1;
                    continue;
                }
                match witness::rekey(&w, &index).and_then(|n| witness::check(&n, &index).map(|()| n)) {
                    Ok(n) => {
                        let mut found = BTreeMap::new();
                        found.insert(n.entry.clone(), n.clone());
                        witness::save_dir(&dir, &found)?;
                        std::fs::remove_file(&file).map_err(|e| Error::io(Path::new(&file), e))?;
                        outln!("{} -> {}", w.entry, n.entry);
                        moved += 1;
                    }
                    Err(why) => {
                        outln!("FAILED {file}: {why}");
                        failed += 1;
                    }
                }
            }
            outln!("{kept} witnesses kept, {moved} re-keyed, {failed} failed");
            Ok(i32::from(failed > 0))
        }
        WitnessCommand::Check { catalog, dir, goal, json, quiet } => {
            let (path, index) = load_index(catalog.as_deref(), quiet)?;
            let bar = Progress::new("witness check", "witnesses", None, quiet);
            let rep = witness::check_all_with_progress(&index, witness::load_dir(&dir)?, &|d, t| bar.set(d, t));
            bar.finish();
            let goal: Goal = goal.into();
            let cov = Coverage::new(index.entries_where(&|kind, degree| goal.may_hold(kind, degree))?, &goal, &rep.passed);
            if json {
                let v = serde_json::json!({
                    "catalogue": path.display().to_string(),
                    "folder": dir.display().to_string(),
                    "passed": rep.passed.keys().collect::<Vec<_>>(),
                    "failures": rep.failures.iter().map(|(f, why)| serde_json::json!({"file": f, "why": why})).collect::<Vec<_>>(),
                    "beyond_catalogue": rep.beyond.iter().map(|(f, why)| serde_json::json!({"file": f, "why": why})).collect::<Vec<_>>(),
                    "coverage": {
                        "goal_entries": cov.rows.values().map(|r| r[0]).sum::<usize>(),
                        "without_witness": cov.missing,
                        "orientable_without_orientable_witness": cov.not_orientable,
                    },
                });
                outln!("{}", serde_json::to_string_pretty(&v).map_err(|e| Error::Internal(e.to_string()))?);
                return Ok(i32::from(!rep.failures.is_empty()));
            }
            for (file, why) in &rep.failures {
                outln!("FAILED {file}: {why}");
            }
            print_coverage(&cov, &rep.passed)?;
            outln!("{}", rep.summary());
            Ok(i32::from(!rep.failures.is_empty()))
        }
    }
}

/// Prints the coverage table and what is missing.
pub fn print_coverage(cov: &Coverage, found: &BTreeMap<String, Witness>) -> Result<()> {
    out!("{}", cov.to_markdown());
    if !cov.missing.is_empty() {
        outln!("without a witness: {}", cov.missing.join(" "));
    }
    if !cov.not_orientable.is_empty() {
        outln!("orientable entries with only a non-orientable witness: {}", cov.not_orientable.join(" "));
    }
    let tets: usize = found.values().map(|w| w.n_tets()).max().unwrap_or(0);
    outln!(
        "coverage: {} goal entries, {} without a witness, {} orientable without an orientable witness (largest witness {tets} tetrahedra)",
        cov.rows.values().map(|r| r[0]).sum::<usize>(),
        cov.missing.len(),
        cov.not_orientable.len()
    );
    Ok(())
}

fn write_coverage(dir: &Path, cov: &Coverage, goal: &Goal, command: &str) -> Result<()> {
    let mut s = format!(
        "# Witness coverage\n\nGoal: every entry of vertex degree <= {}, edge degree <= {} and crossing type <= {} has a witness; \
         orientable entries an orientable one. For the boundary kinds (meshes with boundary; whatever the search finds): \
         edges and crossings with at most {} exit points, vertices of degree <= {}. Written by `{command}` (the last run of \
         `scripts/find-witnesses`, which makes the whole folder); re-verified by \
         `reebcat witness check --catalog catalog/v2/catalogue.json proofs/witnesses` and by \
         `reebcat catalog verify … --witnesses proofs/witnesses`.\n\n",
        goal.vertex_degree, goal.edge_degree, goal.crossing_type, goal.boundary_points, goal.boundary_vertex_degree
    );
    s += &cov.to_markdown();
    if !cov.missing.is_empty() {
        s += &format!("\nWithout a witness: {}\n", cov.missing.join(", "));
    }
    if !cov.not_orientable.is_empty() {
        s += &format!("\nOrientable entries with only a non-orientable witness: {}\n", cov.not_orientable.join(", "));
    }
    reebcat::io::write_atomic(&dir.join("COVERAGE.md"), s.as_bytes())
}

/// Loads a catalogue for `catalog verify --witnesses` and checks the witnesses;
/// returns whether all passed.
pub fn verify_witnesses(cat: Catalogue, dir: &Path, quiet: bool) -> Result<bool> {
    let bar = Progress::new("catalog verify: witnesses", "witnesses", None, quiet);
    let index = Index::new(cat);
    let rep = witness::check_all_with_progress(&index, witness::load_dir(dir)?, &|d, t| bar.set(d, t));
    bar.finish();
    for (file, why) in &rep.failures {
        outln!("FAILED witness {file}: {why}");
    }
    let goal = Goal::default();
    let cov = Coverage::new(index.entries_where(&|kind, degree| goal.may_hold(kind, degree))?, &goal, &rep.passed);
    print_coverage(&cov, &rep.passed)?;
    outln!("{}", rep.summary());
    Ok(rep.failures.is_empty())
}
