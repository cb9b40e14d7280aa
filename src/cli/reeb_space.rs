//! `reebcat reeb-space`: the global Reeb space of a mesh's bivariate map (THEORY §9.3).

use std::path::PathBuf;

use clap::Args;
use reebcat::reeb_space::simplify::{simplification_json, simplify, Goal, Measure};
use reebcat::reeb_space::{reeb_space_with, to_json, Method, Options};
use reebcat::{Error, Result};

use super::classify::census_against;
use super::input::{load, ties, MeshInput};
use super::out::{self, is_stdout, write_output};

/// Arguments of `reebcat reeb-space`.
#[derive(Args, Debug)]
pub struct ReebSpaceArgs {
    #[command(flatten)]
    input: MeshInput,
    /// Print the Reeb space as JSON (format: docs/REEB_SPACE.md).
    #[arg(long)]
    json: bool,
    /// Write the Reeb space as JSON to FILE (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Write the incidence graph (sheets, Jacobi curves, singular points) as Graphviz DOT
    /// to FILE (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    dot: Option<PathBuf>,
    /// Write the Reeb space in the range as SVG to FILE (`-`: standard output): the
    /// sheets over the faces they cover, the Jacobi curves by type, the singular points.
    #[arg(long, value_name = "FILE")]
    svg: Option<PathBuf>,
    /// Write the range picture for ParaView to FILE.vtu (binary appended): sheet polygons
    /// with `SheetId`, Jacobi arcs as lines with `JacobiLabel` and `CurveId`, singular
    /// points as vertices with `PointId` (docs/REEB_SPACE.md).
    #[arg(long, value_name = "FILE.vtu")]
    vtu: Option<PathBuf>,
    /// Write the domain segmentation for ParaView to FILE.vtu: every tetrahedron, or
    /// every piece of one cut by a Jacobi curve's fiber surface, with the `SheetId` of
    /// the region holding it (exact; docs/REEB_SPACE.md). Also gives every sheet its
    /// exact volume in the JSON.
    #[arg(long, value_name = "FILE.vtu")]
    segmentation: Option<PathBuf>,
    /// How the sheets are found: `traverse` arranges the Jacobi edges only and carries
    /// fiber components across regular crossings; `definition` arranges every edge
    /// image (THEORY §9.3: the reference, quadratic).
    #[arg(long, value_enum, default_value = "traverse")]
    method: MethodArg,
    /// Simplify through the catalogue's transitions (THEORY §9.4): remove sheets whose
    /// MEASURE is below THRESHOLD, least first, where every singular point and Jacobi
    /// curve on their boundary permits it; e.g. `area:0.01` or `area:1/3` (exact).
    /// Every output is then the simplified Reeb space.
    #[arg(long, value_name = "MEASURE:THRESHOLD", conflicts_with = "sheets")]
    simplify: Option<String>,
    /// Simplify until N sheets are left (the N largest by area, as far as removals
    /// are permitted).
    #[arg(long, value_name = "N")]
    sheets: Option<usize>,
    /// Write the simplification hierarchy (every removal with its measure and what it
    /// did at each singular point, and the sheets that could not be removed) as JSON
    /// to FILE (`-`: standard output).
    #[arg(long, value_name = "FILE")]
    hierarchy: Option<PathBuf>,
    /// Write the plot of sheets left against the threshold as SVG to FILE (`-`:
    /// standard output).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// No progress on standard error, and no note of the files written.
    #[arg(long, short)]
    quiet: bool,
}

/// `--method`.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum MethodArg {
    Traverse,
    Definition,
}

/// Runs `reebcat reeb-space`; exits 1 when the Reeb space read round a singular
/// point disagrees with the signature `classify` names there (local = global).
pub fn run(a: ReebSpaceArgs) -> Result<i32> {
    for (flag, p) in [("--vtu", a.vtu.as_deref()), ("--segmentation", a.segmentation.as_deref())] {
        if let Some(p) = p {
            if is_stdout(p) || !p.extension().is_some_and(|e| e.eq_ignore_ascii_case("vtu")) {
                return Err(Error::Input(format!("{flag} {}: give a file name ending in .vtu", p.display())));
            }
        }
    }
    let goal = match (&a.simplify, a.sheets) {
        (Some(t), _) => Some(Goal::parse(t)?),
        (None, Some(n)) => Some(Goal::Keep { measure: Measure::Area, sheets: n }),
        (None, None) => None,
    };
    if goal.is_none() && (a.hierarchy.is_some() || a.plot.is_some()) {
        return Err(Error::Input("--hierarchy and --plot need --simplify or --sheets".into()));
    }
    let targets = [a.out.as_deref(), a.dot.as_deref(), a.svg.as_deref(), a.vtu.as_deref(), a.segmentation.as_deref(), a.hierarchy.as_deref(), a.plot.as_deref()];
    let on_stdout = targets.iter().flatten().filter(|p| is_stdout(p)).count() + usize::from(a.json);
    if on_stdout > 1 {
        return Err(Error::Input("only one of --json and the outputs given as - can use standard output".into()));
    }
    let to_stdout = on_stdout == 1;
    // Every file target is checked before anything is computed or written.
    for p in targets.iter().flatten().filter(|p| !is_stdout(p)) {
        reebcat::io::check_target(p)?;
    }
    let method = match a.method {
        MethodArg::Traverse => Method::Traverse,
        MethodArg::Definition => Method::Definition,
    };
    let (data, map) = load(&a.input.mesh, &a.input.map)?;
    let ties = ties(&data, &map);
    let (census, cat_path, _) = census_against("reeb-space", &data.complex, &map, &a.input, a.quiet)?;
    if !a.quiet {
        eprintln!("reeb-space: sheets by {} ({} edges)", method.name(), data.complex.n_edges());
    }
    let segment = a.segmentation.is_some() || goal.as_ref().is_some_and(|g| g.measure() == Measure::Volume);
    let positions = match (segment, data.positions.as_deref()) {
        (false, _) => None,
        (true, Some(p)) => Some(p),
        (true, None) => {
            return Err(Error::Input(format!(
                "{}: the domain segmentation (--segmentation, the volume measure) needs the vertices' positions, which this file has not",
                a.input.mesh.display()
            )))
        }
    };
    let computed = reeb_space_with(&data.complex, &map, &census, method, &Options { segmentation: positions })?;
    let simplified = match &goal {
        Some(goal) => {
            let cat = match cat_path.as_deref() {
                Some(p) => out::load_index(Some(p), true)?.1,
                None => return Err(Error::Input("--simplify needs the catalogue: its transitions decide every removal (--catalog DIR)".into())),
            };
            if !a.quiet {
                eprintln!("reeb-space: simplifying {} sheets ({})", computed.sheets.len(), goal.describe());
            }
            Some(simplify(&computed, &cat, goal)?)
        }
        None => None,
    };
    let rs = simplified.as_ref().map_or(&computed, |s| &s.reeb);
    let mut v = to_json(rs);
    if let Some(s) = &simplified {
        v["simplification"] = simplification_json(s, &computed);
    }
    let hierarchy = match (&a.hierarchy, &simplified) {
        (Some(_), Some(s)) => Some(serde_json::to_string_pretty(&simplification_json(s, &computed)).map_err(|e| Error::Internal(e.to_string()))? + "\n"),
        _ => None,
    };
    let plot = match (&a.plot, &simplified) {
        (Some(_), Some(s)) => Some(reebcat::export::simplification_svg::hierarchy_svg(s, computed.sheets.len(), 640.0)),
        _ => None,
    };
    v["catalogue"] = serde_json::json!(cat_path.as_ref().map(|p| p.display().to_string()));
    v["ties_broken_symbolically"] =
        serde_json::json!(ties.iter().map(|(w, n)| serde_json::json!({"what": w, "count": n})).collect::<Vec<_>>());
    let text = serde_json::to_string_pretty(&v).map_err(|e| Error::Internal(e.to_string()))? + "\n";
    let disagree: Vec<&reebcat::reeb_space::SingularPoint> =
        rs.points.iter().filter(|p| p.local_signature != p.item.signature).collect();
    let dot = a.dot.as_ref().map(|_| reebcat::export::reeb_space_dot(rs));
    let svg = a.svg.as_ref().map(|_| reebcat::export::reeb_space_svg::reeb_space_svg(rs, 900.0));
    let vtu = match &a.vtu {
        Some(_) => Some(reebcat::io::format_vtu_grid(
            &reebcat::export::reeb_space_vtu::range_grid(rs),
            reebcat::io::VtuEncoding::AppendedZlib,
        )?),
        None => None,
    };
    let seg_vtu = match (&a.segmentation, &rs.segmentation, positions) {
        (Some(_), Some(seg), Some(pos)) => Some(reebcat::io::format_vtu_grid(
            &reebcat::export::segmentation_vtu::segmentation_grid(seg, &data.complex, pos),
            reebcat::io::VtuEncoding::AppendedZlib,
        )?),
        _ => None,
    };
    let outputs: Vec<(&std::path::Path, &[u8])> = [
        (a.vtu.as_deref(), vtu.as_deref()),
        (a.segmentation.as_deref(), seg_vtu.as_deref()),
        (a.out.as_deref(), Some(text.as_bytes())),
        (a.dot.as_deref(), dot.as_deref().map(str::as_bytes)),
        (a.svg.as_deref(), svg.as_deref().map(str::as_bytes)),
        (a.hierarchy.as_deref(), hierarchy.as_deref().map(str::as_bytes)),
        (a.plot.as_deref(), plot.as_deref().map(str::as_bytes)),
    ]
    .into_iter()
    .filter_map(|(p, b)| Some((p?, b?)))
    .collect();
    // The files are replaced together or not at all; standard output last.
    let files: Vec<(&std::path::Path, &[u8])> = outputs.iter().copied().filter(|(p, _)| !is_stdout(p)).collect();
    reebcat::io::write_atomic_all(&files)?;
    for (p, bytes) in &outputs {
        if is_stdout(p) {
            write_output(p, bytes)?;
        } else if !a.quiet {
            out::report(to_stdout, &format!("wrote {}", p.display()))?;
        }
    }
    if a.json {
        outln!("{}", text.trim_end());
    } else if !to_stdout {
        let s = &rs.stats;
        outln!(
            "mesh: {} vertices, {} edges, {} tetrahedra, {} Jacobi edges",
            s.vertices, s.edges, s.tetrahedra, s.jacobi_edges
        );
        let what = match s.method {
            Method::Traverse => "arrangement of the Jacobi and connector edges",
            Method::Definition => "arrangement of every edge image",
        };
        outln!("{what}: {} crossings, {} arcs, {} faces", s.crossings, s.arcs, s.faces);
        if !ties.is_empty() {
            outln!(
                "note: the map is not generic ({}); the ties were broken symbolically (simulation of simplicity by vertex index, THEORY §1)",
                ties.iter().map(|(w, n)| format!("{n} {w}")).collect::<Vec<_>>().join(", ")
            );
        }
        outln!(
            "{} sheets, {} Jacobi curves, {} singular points ({} separated crossings are none)",
            rs.sheets.len(),
            rs.curves.len(),
            rs.points.len(),
            s.separated_crossings
        );
        if let Some(s) = &simplified {
            outln!(
                "simplified ({}): {} of {} sheets removed and {} merged across vanished curves, {} below the goal could not be; {} walks recomputed from the simplified complex, all equal to the transitions' results",
                s.goal.describe(),
                s.steps.len(),
                computed.sheets.len(),
                s.steps.iter().map(|t| t.merges.len()).sum::<usize>(),
                s.blocked.len(),
                s.checked
            );
        }
        for p in &rs.points {
            outln!("  P{:<4} {:<28} {:<40} {}", p.id, p.item.simplex, p.item.outcome.describe(), p.item.signature);
        }
        outln!("local = global: {} of {} singular points", rs.points.len() - disagree.len(), rs.points.len());
    }
    for p in &disagree {
        eprintln!(
            "DISAGREE {}: classify names {}, the Reeb space reads {}",
            p.item.simplex, p.item.signature, p.local_signature
        );
    }
    Ok(i32::from(!disagree.is_empty()))
}
