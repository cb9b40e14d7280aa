//! `reebcat contour-tree`: the contour tree of a scalar field on a mesh or a raw
//! volume, with optional branch decomposition and simplification. Only parses
//! and prints; the work is in [`reebcat::scalar`].

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use serde_json::{json, Value};

use reebcat::error::{Error, Result};
use reebcat::scalar::contour_tree::merge_trees;
use reebcat::scalar::grid::read_raw;
use reebcat::scalar::{
    branch_decomposition, merge_trees_of, subtree_measures, w_diameter, ContourTree, Dtype, Grid,
    Measure, Neighbours, NodeKind, Simplify, VertexOrder,
};

/// Arguments of `reebcat contour-tree`.
#[derive(Args, Debug)]
pub struct ContourTreeArgs {
    /// A mesh (.tet, .rsd, .vtk or .vtu, by extension) or, with --grid, a raw volume.
    pub file: PathBuf,
    /// The point-data field of the mesh to use.
    #[arg(long)]
    pub field: Option<String>,
    /// Read FILE as a raw little-endian volume of NXxNYxNZ samples (x fastest),
    /// triangulated by the six Freudenthal tetrahedra of each cube.
    #[arg(long, value_name = "NXxNYxNZ")]
    pub grid: Option<String>,
    /// Sample type of the raw volume.
    #[arg(long, default_value = "f32", value_name = "u8|u16|f32|f64")]
    pub dtype: String,
    /// Branch measure: height, volume or subtree-height (the default when only
    /// --branches or --threshold is given). Implies a branch decomposition.
    #[arg(long)]
    pub measure: Option<String>,
    /// Simplify to the N most important branches.
    #[arg(long, value_name = "N")]
    pub branches: Option<usize>,
    /// Simplify to the branches of importance at least T.
    #[arg(long, value_name = "T", conflicts_with = "branches")]
    pub threshold: Option<f64>,
    /// Print the tree (and branches) as JSON instead of a summary.
    #[arg(long)]
    pub json: bool,
    /// With --json, print the augmented tree: every vertex a node (id = vertex,
    /// kind `regular` inside arcs), arcs between vertices; branches then name
    /// vertices and omit their superarc lists.
    #[arg(long)]
    pub augmented: bool,
    /// Add the 0-dimensional persistence pairs [birth, death] of the sublevel and
    /// superlevel filtrations to the JSON output, and the essential pair (global
    /// minimum with global maximum, as TTK pairs it; gudhi writes [min, inf]).
    /// Naming as Carr et al.: reebcat's split tree follows sublevel sets (leaves
    /// are minima; TTK calls it the join tree, gudhi's lower-star persistence), its
    /// join tree superlevel sets (leaves are maxima; TTK's split tree).
    #[arg(long)]
    pub pairs: bool,
    /// Print phase timings to stderr.
    #[arg(long)]
    pub timings: bool,
    /// Print the contour tree's supertree as Graphviz DOT instead of a summary.
    #[arg(long, conflicts_with = "json")]
    pub dot: bool,
}

struct Timer {
    on: bool,
    phases: Vec<(&'static str, f64)>,
    t: Instant,
}

impl Timer {
    fn lap(&mut self, name: &'static str) {
        let now = Instant::now();
        self.phases.push((name, (now - self.t).as_secs_f64()));
        self.t = now;
    }
    fn get(&self, name: &str) -> f64 {
        self.phases
            .iter()
            .filter(|p| p.0 == name)
            .map(|p| p.1)
            .sum()
    }
}

/// The contour tree phase by phase (for --timings), and the merge-tree
/// persistence pairs when asked.
fn build<G: Neighbours>(
    g: &G,
    values: Vec<f64>,
    pairs: bool,
    tm: &mut Timer,
) -> Result<(ContourTree, Value)> {
    let order = VertexOrder::new(&values)?;
    tm.lap("sort");
    let (join, split) = merge_trees_of(g, &order);
    tm.lap("join+split");
    let persistence = if pairs {
        let pairs = |t: &reebcat::scalar::MergeTree| -> Vec<[f64; 2]> {
            t.persistence_pairs(&order)
                .iter()
                .map(|&(b, d)| [values[b as usize], values[d as usize]])
                .collect()
        };
        let (lo, hi) = (order.sorted[0] as usize, order.sorted[order.sorted.len() - 1] as usize);
        json!({
            "sublevel": pairs(&split),
            "superlevel": pairs(&join),
            "essential": [values[lo], values[hi]],
            "naming": "sublevel = reebcat's split tree (TTK: join tree; gudhi: lower-star persistence); superlevel = reebcat's join tree (TTK: split tree); essential = [global min, global max] (TTK's pairing; gudhi: [min, inf])",
        })
    } else {
        Value::Null
    };
    tm.t = Instant::now();
    let ct = merge_trees(&join, &split, order, values)?;
    tm.lap("merge");
    Ok((ct, persistence))
}

/// Grid coordinates `(i, j, k)` of vertex `v` of a volume of `dims` samples, x fastest.
fn ijk(dims: [usize; 3], v: u32) -> [usize; 3] {
    let v = v as usize;
    [v % dims[0], (v / dims[0]) % dims[1], v / (dims[0] * dims[1])]
}

/// Runs the subcommand.
pub fn run(args: ContourTreeArgs) -> Result<()> {
    let mut tm = Timer {
        on: args.timings,
        phases: Vec::new(),
        t: Instant::now(),
    };
    let file = args.file.display().to_string();
    let measure = args.measure.as_deref().map(Measure::parse).transpose()?;
    if let Some(t) = args.threshold {
        if t.is_nan() {
            return Err(Error::Input("--threshold is NaN".into()));
        }
    }
    let mut grid_dims: Option<[usize; 3]> = None;
    let (ct, persistence, domain) = match (&args.grid, &args.field) {
        (Some(_), Some(_)) => {
            return Err(Error::Input(
                "give either --grid (raw volume) or --field (mesh), not both".into(),
            ))
        }
        (Some(spec), None) => {
            let grid = Grid::parse(spec)?;
            let dtype = Dtype::parse(&args.dtype)?;
            let values = read_raw(&args.file, grid, dtype)?;
            grid_dims = Some(grid.dims);
            tm.lap("read");
            let (ct, p) = build(&grid, values, args.pairs, &mut tm)?;
            (ct, p, format!("grid {spec} ({})", args.dtype))
        }
        (None, Some(name)) => {
            let md = reebcat::io::read_mesh(&args.file)?;
            let values = md.field(name)?.to_vec();
            if let Some(i) = values.iter().position(|v| v.is_nan()) {
                return Err(Error::Input(format!(
                    "{file}: field '{name}' is NaN at vertex {i}"
                )));
            }
            tm.lap("read");
            let (ct, p) = build(&md.complex, values, args.pairs, &mut tm)?;
            (
                ct,
                p,
                format!("mesh {} ({} tetrahedra)", md.name, md.complex.n_tets()),
            )
        }
        (None, None) => {
            return Err(Error::Input(format!(
                "{file}: give --field NAME for a mesh or --grid NXxNYxNZ for a raw volume"
            )))
        }
    };
    let st = ct.supertree();
    tm.lap("supertree");
    let want_branches = measure.is_some() || args.branches.is_some() || args.threshold.is_some();
    let measure = measure.unwrap_or(Measure::SubtreeHeight);
    let ms = subtree_measures(&st);
    tm.lap("hypersweep");
    let bd = if want_branches || args.timings {
        Some(branch_decomposition(&ct, &st, &ms, measure)?)
    } else {
        None
    };
    tm.lap("branch decomposition");
    let simplify = match (args.branches, args.threshold) {
        (Some(n), _) => Some(Simplify::TopN(n)),
        (None, Some(t)) => Some(Simplify::Threshold(t)),
        _ => None,
    };
    let wd = w_diameter(&st);
    let count = |k: NodeKind| st.nodes.iter().filter(|&&v| ct.kind(v) == k).count();
    if args.dot {
        out!("{}", reebcat::export::supertree_dot(&ct, &st));
        return Ok(());
    }
    if args.json {
        let node_json = |i: usize, v: u32| {
            let mut n = json!({"id": i, "vertex": v, "value": ct.values[v as usize], "kind": ct.kind(v).as_str()});
            if let Some(d) = grid_dims {
                n["ijk"] = json!(ijk(d, v));
            }
            n
        };
        let nodes: Vec<Value> = if args.augmented {
            (0..ct.n_vertices() as u32)
                .map(|v| node_json(v as usize, v))
                .collect()
        } else {
            st.nodes
                .iter()
                .enumerate()
                .map(|(i, &v)| node_json(i, v))
                .collect()
        };
        let arcs: Vec<Value> = if args.augmented {
            ct.arcs
                .iter()
                .map(|a| json!({"from": a[0], "to": a[1]}))
                .collect()
        } else {
            st.arcs
                .iter()
                .map(|a| json!({"from": a.lo, "to": a.hi, "regular": a.n_regular}))
                .collect()
        };
        // Node ids: vertex ids in the augmented tree, supernode indices otherwise.
        let id = |v: u32| {
            if args.augmented {
                v
            } else {
                st.node_of[v as usize]
            }
        };
        let mut out = json!({
            "domain": domain,
            "vertices": ct.n_vertices(),
            "w_diameter": wd,
            "nodes": nodes,
            "arcs": arcs,
        });
        if let (true, Some(bd)) = (want_branches, &bd) {
            let branches: Vec<Value> = bd
                .branches
                .iter()
                .enumerate()
                .map(|(i, b)| {
                    let mut j = json!({
                        "id": i,
                        "extremum": id(b.extremum),
                        "saddle": id(b.saddle),
                        "parent": b.parent,
                        "importance": if b.importance.is_finite() { json!(b.importance) } else { Value::Null },
                    });
                    if !args.augmented {
                        j["arcs"] = json!(b.arcs);
                    }
                    j
                })
                .collect();
            out["measure"] = json!(measure.as_str());
            out["branches"] = json!(branches);
            if let Some(how) = simplify {
                let keep = bd.kept(how);
                let (snodes, sarcs) = bd.simplified_tree(&st, &keep);
                out["simplified"] = json!({
                    "branches": (0..keep.len()).filter(|&i| keep[i]).collect::<Vec<_>>(),
                    "nodes": snodes.iter().map(|&v| id(v)).collect::<Vec<_>>(),
                    "arcs": sarcs.iter().map(|a| json!({"from": id(a[0]), "to": id(a[1])})).collect::<Vec<_>>(),
                });
            }
        }
        if args.pairs {
            out["persistence"] = persistence;
        }
        outln!(
            "{}",
            serde_json::to_string(&out).map_err(|e| Error::Internal(e.to_string()))?
        );
    } else {
        outln!("{file}: {domain}, {} vertices", ct.n_vertices());
        outln!(
            "contour tree: {} nodes ({} min, {} max, {} saddle), {} arcs, W-diameter {wd}",
            st.nodes.len(),
            count(NodeKind::Min),
            count(NodeKind::Max),
            count(NodeKind::Saddle),
            st.arcs.len()
        );
        if let (true, Some(bd)) = (want_branches, &bd) {
            let keep = simplify
                .map(|h| bd.kept(h))
                .unwrap_or_else(|| vec![true; bd.branches.len()]);
            let kept = keep.iter().filter(|&&k| k).count();
            outln!(
                "branches by {}: {} ({} kept)",
                measure.as_str(),
                bd.branches.len(),
                kept
            );
            for (i, b) in bd
                .branches
                .iter()
                .enumerate()
                .rev()
                .filter(|(i, _)| keep[*i])
                .take(20)
            {
                // Value, and (i, j, k) on a grid.
                let v = |x: u32| match grid_dims {
                    Some(d) => {
                        let [i, j, k] = ijk(d, x);
                        format!("{} at ({i}, {j}, {k})", ct.values[x as usize])
                    }
                    None => ct.values[x as usize].to_string(),
                };
                outln!(
                    "  branch {i}: extremum {} ({}) to {} ({}), importance {}, parent {}",
                    b.extremum,
                    v(b.extremum),
                    b.saddle,
                    v(b.saddle),
                    if b.importance.is_finite() {
                        b.importance.to_string()
                    } else {
                        "master".into()
                    },
                    b.parent.map_or("-".into(), |p| p.to_string())
                );
            }
            if kept > 20 {
                outln!("  ... ({} more)", kept - 20);
            }
        }
    }
    if tm.on {
        let ct_time = tm.get("sort") + tm.get("join+split") + tm.get("merge") + tm.get("supertree");
        eprintln!("timings ({} threads):", rayon::current_num_threads());
        for (name, t) in &tm.phases {
            eprintln!("  {name:<22} {:>10.4} s", t);
        }
        eprintln!("  {:<22} {:>10.4} s", "contour tree total", ct_time);
        eprintln!(
            "  hypersweep / CT        {:>9.2} %\n  branch decomp / CT     {:>9.2} %",
            100.0 * tm.get("hypersweep") / ct_time,
            100.0 * tm.get("branch decomposition") / ct_time
        );
        eprintln!(
            "  supernodes {} of {} vertices",
            st.nodes.len(),
            ct.n_vertices()
        );
    }
    Ok(())
}
