//! `reebcat enumerate` (the `catalog` subcommands are in `catalog.rs`).

use std::path::PathBuf;

use clap::Args;

use reebcat::catalog::{self, Bounds, Catalogue, Kind};
use reebcat::enumerate::{self, Config};
use reebcat::{Error, Result};

use super::out::Progress;

/// Arguments of `reebcat enumerate`.
#[derive(Args, Debug)]
pub struct EnumerateArgs {
    /// Largest vertex degree (link sphere size), from 4.
    #[arg(long, default_value_t = 6)]
    vertex_degree: u32,
    /// Largest edge degree (edges of type k <= D/2); default: the vertex degree.
    #[arg(long)]
    edge_degree: Option<u32>,
    /// Largest Jacobi type of crossing edges; default: half the vertex degree.
    #[arg(long)]
    crossing_type: Option<u32>,
    /// Largest type of the interior edges reaching the mesh boundary (catalogue
    /// kind edge_boundary, types 2..=T; proofs/boundary.md, Theorem B5) [0: none; at most 9].
    #[arg(long, default_value_t = 0)]
    edge_boundary_type: u32,
    /// Most exit points 2k+2m of the crossings reaching the mesh boundary (catalogue
    /// kind crossing_boundary, Lemma B6) [0: none; at most 16].
    #[arg(long, default_value_t = 0)]
    crossing_boundary_points: u32,
    /// Largest side-change count j of the edges of the mesh boundary (catalogue kind
    /// boundary_edge, j = 0 and 2..=J; Lemma B7) [0: none; at most 14].
    #[arg(long, default_value_t = 0)]
    boundary_edge_sides: u32,
    /// Most exit points of the crossings with an edge of the mesh boundary (catalogue
    /// kind boundary_crossing, Lemma B11) [0: none; at most 16].
    #[arg(long, default_value_t = 0)]
    boundary_crossing_points: u32,
    /// Largest degree of the interior vertices whose outer fiber reaches the mesh
    /// boundary (catalogue kind vertex_boundary, degrees 4..=N; Lemma B10) [0: none; at most 8].
    #[arg(long, default_value_t = 0)]
    vertex_boundary_degree: u32,
    /// Largest degree of the vertices of the mesh boundary (catalogue kind
    /// boundary_vertex, degrees 3..=N, disk links; Lemma B9) [0: none].
    #[arg(long, default_value_t = 0)]
    boundary_vertex_degree: u32,
    /// Output JSON file (`-`: standard output) [default: catalog/local/catalogue-v<N>-e<D>-x<K>.json].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the binary (bincode) form next to the JSON, as .bin.
    #[arg(long)]
    binary: bool,
    /// Worker threads [default: all cores; at most 1024].
    #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=MAX_THREADS))]
    threads: Option<usize>,
    /// Run only part I of N, counted from 1 (1 <= I <= N, e.g. 2/8; as in `spheres --part`),
    /// to be combined with `reebcat catalog merge`.
    #[arg(long)]
    part: Option<String>,
    /// Run even when the estimated cost is huge.
    #[arg(long)]
    force: bool,
    /// How vertex stars are evaluated: once per reduced star fiber (`reduced`), or
    /// once per DTP orbit (`reference`, the slower method it is tested against).
    #[arg(long, value_enum, default_value_t = MethodArg::Reduced)]
    method: MethodArg,
    /// No progress and no summary table.
    #[arg(long, short)]
    quiet: bool,
}

/// `--method` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum MethodArg {
    Reduced,
    Reference,
}

/// The most worker threads `--threads` accepts: far above any machine's cores, and
/// below what makes spawning the pool itself hang (`2^64 − 1` did).
const MAX_THREADS: u64 = 1024;

fn with_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(0) => Err(Error::Input("--threads must be at least 1".into())),
        Some(t) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .map_err(|e| Error::Internal(format!("thread pool: {e}")))?;
            Ok(pool.install(f))
        }
    }
}

/// Arguments of `reebcat shortcut`.
#[derive(Args, Debug)]
pub struct ShortcutArgs {
    /// Largest vertex degree to compare.
    #[arg(long, default_value_t = 6)]
    vertex_degree: u32,
}

/// Runs `reebcat shortcut`: the thesis's Jacobi-region shortcut against the reference rule.
pub fn run_shortcut(a: ShortcutArgs) -> Result<()> {
    if !(4..=enumerate::MAX_VERTEX_DEGREE).contains(&a.vertex_degree) {
        return Err(Error::Input(format!("--vertex-degree must be in 4..={}", enumerate::MAX_VERTEX_DEGREE)));
    }
    outln!("{:<4} {:>14} {:>14} {:>9}", "n", "configurations", "disagreements", "share");
    for n in 4..=a.vertex_degree as usize {
        let r = enumerate::shortcut::compare_degree(n)?;
        let share = if r.configurations == 0 { 0.0 } else { r.disagreements as f64 / r.configurations as f64 };
        outln!("{:<4} {:>14} {:>14} {:>8.2}%", n, r.configurations, r.disagreements, 100.0 * share);
    }
    Ok(())
}

/// Runs `reebcat enumerate`.
pub fn run_enumerate(a: EnumerateArgs) -> Result<()> {
    if a.vertex_degree < 4 {
        return Err(Error::Input(format!("--vertex-degree must be at least 4 (a sphere has 4 vertices), got {}", a.vertex_degree)));
    }
    let bounds = Bounds {
        vertex_degree: a.vertex_degree,
        edge_degree: a.edge_degree.unwrap_or(a.vertex_degree),
        crossing_type: a.crossing_type.unwrap_or(a.vertex_degree / 2),
        edge_boundary_type: a.edge_boundary_type,
        crossing_boundary_points: a.crossing_boundary_points,
        boundary_edge_sides: a.boundary_edge_sides,
        boundary_crossing_points: a.boundary_crossing_points,
        vertex_boundary_degree: a.vertex_boundary_degree,
        boundary_vertex_degree: a.boundary_vertex_degree,
    };
    check_equivalent_edges(&bounds)?;
    let part = a.part.as_deref().map(enumerate::parse_part).transpose()?;
    let cfg = Config { bounds, part, force: a.force,
        method: match a.method {
            MethodArg::Reduced => enumerate::Method::Reduced,
            MethodArg::Reference => enumerate::Method::Reference,
        },
    };
    let out = a.out.unwrap_or_else(|| {
        let mut name = format!("catalogue-v{}-e{}-x{}", bounds.vertex_degree, bounds.edge_degree, bounds.crossing_type);
        if let Some((i, n)) = part {
            name.push_str(&format!("-part{i}of{n}"));
        }
        PathBuf::from("catalog/local").join(format!("{name}.json"))
    });
    let piped = super::out::is_stdout(&out);
    if piped && a.binary {
        return Err(Error::Input("--binary needs --out FILE (the .bin goes next to it), not -".into()));
    }
    // Before the run, which may take hours.
    super::out::check_catalogue_files(&out, a.binary)?;
    let bar = Progress::new("enumerate", "work items", None, a.quiet);
    let start = std::time::Instant::now();
    let cat = with_threads(a.threads, || catalog::build::enumerate(&cfg, &|d, t| bar.set(d, t)));
    bar.finish();
    let cat = cat??;
    let secs = start.elapsed().as_secs_f64();
    super::out::write_catalogue_files(&out, a.binary, &cat)?;
    if !a.quiet {
        // With `--out -` the table would mix with the data: it goes to standard error.
        if piped {
            eprint!("{}", rows_text(&summary_rows(&cat)));
        } else {
            print_summary(&cat)?;
        }
        super::out::note(piped, &format!("wrote {} ({} entries) in {:.2} s", out.display(), cat.entries.len(), secs))?;
    }
    Ok(())
}

/// Refuses bounds whose vertex entries would name in `equivalent_to` edge
/// entries the file lacks ([`catalog::build::equivalent_edge_degree`]). Refusing
/// is simpler than the alternatives — dropping the reference would make the
/// vertex entries differ from a full run's, which `catalog extend` compares — and
/// the edges it asks for cost little next to the vertices.
fn check_equivalent_edges(b: &Bounds) -> Result<()> {
    let need = catalog::build::equivalent_edge_degree(b.vertex_degree);
    if b.edge_degree >= need {
        return Ok(());
    }
    Err(Error::Input(format!(
        "--vertex-degree {} needs --edge-degree {need} or more (got {}): vertex entries equivalent to a point \
         on a Jacobi edge name that edge's entry in equivalent_to, of types up to {} at this degree, and the \
         file would lack them; edges of those types take well under a second",
        b.vertex_degree,
        b.edge_degree,
        need / 2
    )))
}

/// One row of the summary table.
#[derive(Debug, serde::Serialize)]
pub struct Row {
    pub kind: &'static str,
    pub parameters: String,
    pub classes: u64,
    pub orientable: u64,
    pub non_orientable_only: u64,
    pub raw_configurations: u64,
}

/// The summary table's rows, by kind and then numerically by parameters.
pub fn summary_rows<G>(cat: &Catalogue<G>) -> Vec<Row> {
    rows_of(reebcat::catalog::summary::site_counts(&cat.entries))
}

/// The summary table's rows of the site counts `counts` (kinds and parameters
/// in order).
pub fn rows_of(counts: Vec<(Kind, reebcat::catalog::summary::SiteCount)>) -> Vec<Row> {
    counts
        .into_iter()
        .map(|(kind, c)| Row {
            kind: kind.as_str(),
            parameters: match kind {
                Kind::Edge | Kind::EdgeBoundary => format!("k={}", c.a),
                Kind::BoundaryEdge => format!("j={}", c.a),
                Kind::Crossing | Kind::CrossingBoundary => format!("k={},m={}", c.a, c.b),
                Kind::BoundaryCrossing => {
                    format!("{},{}", reebcat::jacobi::label_text(c.a as u8), reebcat::jacobi::label_text(c.b as u8))
                }
                Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => format!("n={}", c.a),
            },
            classes: c.classes,
            orientable: c.orientable,
            non_orientable_only: c.non_orientable_only,
            raw_configurations: c.multiplicity,
        })
        .collect()
}

/// The summary table as text.
pub fn rows_text(rows: &[Row]) -> String {
    let mut s = format!("{:<17} {:<12} {:>8} {:>11} {:>21} {:>16}\n", "kind", "parameters", "classes", "orientable", "non-orientable-only", "raw configs");
    for r in rows {
        s += &format!(
            "{:<17} {:<12} {:>8} {:>11} {:>21} {:>16}\n",
            r.kind, r.parameters, r.classes, r.orientable, r.non_orientable_only, r.raw_configurations
        );
    }
    s
}

/// Prints the summary table.
pub fn print_rows(rows: &[Row]) -> Result<()> {
    out!("{}", rows_text(rows));
    Ok(())
}

/// Prints the summary table of a catalogue.
pub fn print_summary<G>(cat: &Catalogue<G>) -> Result<()> {
    print_rows(&summary_rows(cat))
}
