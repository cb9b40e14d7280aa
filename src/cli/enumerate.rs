//! `reebcat enumerate` (the `catalog` subcommands are in `catalog.rs`).

use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use reebcat::catalog::{self, Bounds, Catalogue, Kind};
use reebcat::enumerate::{self, Config};
use reebcat::{Error, Result};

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
    /// Output JSON file [default: catalog/local/catalogue-v<N>-e<D>-x<K>.json].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the binary (bincode) form next to the JSON, as .bin.
    #[arg(long)]
    binary: bool,
    /// Worker threads [default: all cores; at most 1024].
    #[arg(long, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=MAX_THREADS))]
    threads: Option<usize>,
    /// Run only part I of N (e.g. 2/8), to be combined with `reebcat catalog merge`.
    #[arg(long)]
    part: Option<String>,
    /// Run even when the estimated cost is huge.
    #[arg(long)]
    force: bool,
    /// How vertex stars are evaluated: once per reduced star fiber (`reduced`), or
    /// once per DTP orbit (`reference`, the slower method it is tested against).
    #[arg(long, value_enum, default_value_t = MethodArg::Reduced)]
    method: MethodArg,
    /// Print no summary table.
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
    println!("{:<4} {:>14} {:>14} {:>9}", "n", "configurations", "disagreements", "share");
    for n in 4..=a.vertex_degree as usize {
        let r = enumerate::shortcut::compare_degree(n)?;
        let share = if r.configurations == 0 { 0.0 } else { r.disagreements as f64 / r.configurations as f64 };
        println!("{:<4} {:>14} {:>14} {:>8.2}%", n, r.configurations, r.disagreements, 100.0 * share);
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
    };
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
    let bar = ProgressBar::hidden();
    bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{spinner} {bar:40} {pos}/{len} work items  {per_sec}  ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let progress = |done: u64, total: u64| {
        if bar.length() != Some(total) {
            bar.set_length(total);
        }
        bar.set_position(done);
    };
    let start = std::time::Instant::now();
    let cat = with_threads(a.threads, || catalog::build::enumerate(&cfg, &progress))??;
    bar.finish_and_clear();
    let secs = start.elapsed().as_secs_f64();
    catalog::json::save(&out, &cat)?;
    if a.binary {
        catalog::codec::save(&out.with_extension("bin"), &cat)?;
    }
    if !a.quiet {
        print_summary(&cat);
        println!("wrote {} ({} entries) in {:.2} s", out.display(), cat.entries.len(), secs);
    }
    Ok(())
}

/// The summary table: kind, parameters, classes, orientable, non-orientable-only, raw.
pub fn print_summary<G>(cat: &Catalogue<G>) {
    println!("{:<9} {:<12} {:>8} {:>11} {:>21} {:>16}", "kind", "parameters", "classes", "orientable", "non-orientable-only", "raw configs");
    // (kind, parameters) -> (classes, orientable, non-orientable only, raw configurations).
    type Row = (u64, u64, u64, u64);
    let mut groups: std::collections::BTreeMap<(Kind, u32, u32), Row> = Default::default();
    for e in &cat.entries {
        let key = (e.kind, e.k.or(e.n).unwrap_or(0), e.m.unwrap_or(0));
        let g = groups.entry(key).or_default();
        g.0 += 1;
        if e.orientable {
            g.1 += 1;
        } else {
            g.2 += 1;
        }
        g.3 += e.multiplicity.orientable + e.multiplicity.non_orientable;
    }
    for ((kind, a, b), (classes, o, no, raw)) in groups {
        let params = match kind {
            Kind::Edge => format!("k={a}"),
            Kind::Crossing => format!("k={a},m={b}"),
            Kind::Vertex => format!("n={a}"),
        };
        println!("{:<9} {:<12} {:>8} {:>11} {:>21} {:>16}", kind.as_str(), params, classes, o, no, raw);
    }
}
