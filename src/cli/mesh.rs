//! `reebcat mesh info` and `reebcat mesh generate`.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, Subcommand, ValueEnum};
use reebcat::generate::{self, MapKind, RawMesh, Walk};
use reebcat::io::{format_mesh, read_mesh, read_mesh_as, write_mesh, Format, MeshData};
use reebcat::map::{genericity_report, BivariateMap, GenericityReport};
use reebcat::mesh::MeshStats;
use reebcat::{Error, Result};

/// Mesh inspection and generation.
#[derive(Args, Debug)]
pub struct MeshArgs {
    #[command(subcommand)]
    command: MeshCommand,
}

#[derive(Subcommand, Debug)]
enum MeshCommand {
    /// Prints counts, boundary, orientability, degree histograms and, for a map
    /// (two fields), the genericity violations of thesis Def. 6.1.
    Info {
        /// The mesh file (.tet, .rsd, .vtk, .vtu).
        file: PathBuf,
        /// The two fields that form the map, `F,G` (default: `f,g`, or the file's only two fields).
        #[arg(long, value_delimiter = ',')]
        fields: Option<Vec<String>>,
        /// The file format, when the extension does not say (e.g. `rsd` for a `.txt`).
        #[arg(long)]
        format: Option<String>,
        /// Prints JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Writes a generated closed 3-manifold (or a box), optionally with a random map.
    Generate {
        /// What to generate.
        kind: Kind,
        /// Target vertex count (sphere, ball: random 1-4/2-3/3-2/4-1 moves until reached; a ball has one vertex less).
        #[arg(long)]
        vertices: Option<usize>,
        /// Number of random bistellar moves (any closed kind; default for sphere: 10 per vertex).
        #[arg(long)]
        moves: Option<usize>,
        /// Layers of a sphere bundle (at least 3).
        #[arg(long, default_value_t = 3)]
        layers: usize,
        /// Box size `X,Y,Z` in unit cubes (grid only).
        #[arg(long, value_delimiter = ',', default_value = "10,10,10")]
        dims: Vec<usize>,
        /// Seed of the random choices.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Adds a map as fields `f`, `g`: random integers (`int`, many ties), random
        /// floats, or (boxes) the smooth `f = x + y·z`, `g = sin x + y`, or `atoms`.
        #[arg(long)]
        map: Option<MapArg>,
        /// Number of Gaussian atoms of `--map atoms`.
        #[arg(long, default_value_t = 10)]
        atoms: usize,
        /// Largest integer value of an `int` map.
        #[arg(long, default_value_t = 3)]
        map_max: u32,
        /// Output format, when the extension does not say.
        #[arg(long)]
        format: Option<String>,
        /// Output file; the format is chosen by its extension (`-`: standard
        /// output, with --format).
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Kind {
    /// A random 3-sphere by bistellar moves from the boundary of the 4-simplex.
    Sphere,
    /// S^2 ×~ S^1 (non-orientable).
    Twisted,
    /// S^2 × S^1 (orientable).
    Untwisted,
    /// The boundary of the 4-simplex.
    Simplex,
    /// A Freudenthal-triangulated box (has boundary).
    Grid,
    /// A 3-ball: a random 3-sphere (as `sphere`) with the open star of vertex 0 cut
    /// out, whose link becomes the boundary.
    Ball,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum MapArg {
    Int,
    Float,
    /// `f = x + y·z`, `g = sin x + y` at the vertex positions (a box's grid points;
    /// the smooth map of issue 12).
    Smooth,
    /// `f = ln s`, `g = ln ρ` of a density `ρ` of `--atoms` Gaussian atoms placed by
    /// the seed, `s = |∇ρ|/ρ^{4/3}` its reduced gradient (like the ethane-diol data).
    Atoms,
}

/// Runs a `mesh` subcommand.
pub fn run(args: MeshArgs) -> Result<()> {
    match args.command {
        MeshCommand::Info {
            file,
            fields,
            format,
            json,
        } => info(&file, fields, format, json),
        MeshCommand::Generate {
            kind,
            vertices,
            moves,
            layers,
            dims,
            seed,
            map,
            atoms,
            map_max,
            format,
            out,
        } => {
            let raw = build(kind, vertices, moves, layers, &dims, seed)?;
            let name = format!("{kind:?} seed {seed}").to_lowercase();
            let mut mesh = raw.into_mesh_data(&name)?;
            let piped = super::out::is_stdout(&out);
            let fmt = match format {
                Some(f) => Format::from_name(&f)?,
                None if piped => {
                    return Err(Error::Input("--out - needs --format (tet, rsd, vtk or vtu)".into()))
                }
                None => Format::from_path(&out)?,
            };
            if let Some(m) = map {
                if fmt == Format::Tet {
                    return Err(Error::Input(format!(
                        "{}: the .tet format has no fields; use .rsd, .vtk or .vtu for --map",
                        out.display()
                    )));
                }
                let positions = |name: &str| {
                    mesh.positions.as_ref().ok_or_else(|| {
                        Error::Input(format!("--map {name} needs vertex positions, which a generated {kind:?} has not"))
                    })
                };
                let (f, g) = match m {
                    MapArg::Smooth => {
                        let pos = positions("smooth")?;
                        (pos.iter().map(|p| p[0] + p[1] * p[2]).collect(), pos.iter().map(|p| p[0].sin() + p[1]).collect())
                    }
                    MapArg::Atoms => generate::atoms_map(positions("atoms")?, atoms, seed).ok_or_else(|| {
                        Error::Input("--map atoms: a density gradient vanished at a grid point; try another --seed".into())
                    })?,
                    MapArg::Int => generate::random_map(mesh.complex.n_vertices(), MapKind::Int { max: map_max }, seed),
                    MapArg::Float => generate::random_map(mesh.complex.n_vertices(), MapKind::Float, seed),
                };
                mesh.fields = vec![("f".into(), f), ("g".into(), g)];
            }
            if piped {
                super::out::stdout_bytes(&format_mesh(&mesh, fmt)?)?;
            } else {
                write_mesh(&out, &mesh, fmt)?;
            }
            eprintln!(
                "wrote {}: {} vertices, {} tetrahedra",
                out.display(),
                mesh.complex.n_vertices(),
                mesh.complex.n_tets()
            );
            Ok(())
        }
    }
}

fn build(
    kind: Kind,
    vertices: Option<usize>,
    moves: Option<usize>,
    layers: usize,
    dims: &[usize],
    seed: u64,
) -> Result<RawMesh> {
    let walk = |base: RawMesh, target: usize, moves: usize| -> Result<RawMesh> {
        if target == 0 && moves == 0 {
            return Ok(base);
        }
        generate::random_walk(
            &base,
            Walk {
                target_vertices: target,
                moves,
                seed,
            },
        )
        .map(|(m, _)| m)
    };
    match kind {
        Kind::Sphere => {
            let target = vertices.unwrap_or(20);
            walk(
                generate::boundary_4simplex(),
                target,
                moves.unwrap_or(target.saturating_mul(10)),
            )
        }
        Kind::Ball => {
            let target = vertices.unwrap_or(20);
            let sphere = walk(generate::boundary_4simplex(), target, moves.unwrap_or(target.saturating_mul(10)))?;
            generate::cut_vertex_star(&sphere, 0)
        }
        Kind::Simplex => walk(
            generate::boundary_4simplex(),
            vertices.unwrap_or(0),
            moves.unwrap_or(0),
        ),
        Kind::Twisted | Kind::Untwisted => {
            let base = generate::sphere_bundle(layers, matches!(kind, Kind::Twisted))?;
            walk(base, vertices.unwrap_or(0), moves.unwrap_or(0))
        }
        Kind::Grid => match dims {
            [x, y, z] => generate::freudenthal_box(*x, *y, *z),
            _ => Err(Error::Input(format!(
                "--dims needs three sizes X,Y,Z, got {}",
                dims.len()
            ))),
        },
    }
}

/// Which two fields form the map, if any.
fn map_fields(mesh: &MeshData, fields: Option<Vec<String>>) -> Result<Option<(String, String)>> {
    match fields {
        Some(v) if v.len() == 2 => Ok(Some((v[0].clone(), v[1].clone()))),
        Some(v) => Err(Error::Input(format!(
            "--fields needs two names F,G, got {}",
            v.len()
        ))),
        None => {
            let has = |n: &str| mesh.fields.iter().any(|(m, _)| m == n);
            if has("f") && has("g") {
                Ok(Some(("f".into(), "g".into())))
            } else if mesh.fields.len() == 2 {
                Ok(Some((mesh.fields[0].0.clone(), mesh.fields[1].0.clone())))
            } else {
                Ok(None)
            }
        }
    }
}

fn histogram(h: &std::collections::BTreeMap<usize, usize>) -> String {
    h.iter()
        .map(|(d, n)| format!("{d}:{n}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn info(
    file: &std::path::Path,
    fields: Option<Vec<String>>,
    format: Option<String>,
    json: bool,
) -> Result<()> {
    let mesh = match format {
        Some(f) => read_mesh_as(file, Format::from_name(&f)?)?,
        None => read_mesh(file)?,
    };
    let stats = MeshStats::of(&mesh.complex);
    let names = map_fields(&mesh, fields)?;
    let report: Option<GenericityReport> = match &names {
        Some((f, g)) => {
            let map = BivariateMap::from_fields(mesh.field(f)?, mesh.field(g)?)
                .map_err(|e| Error::Input(format!("{}: {e}", file.display())))?;
            Some(genericity_report(&mesh.complex, &map))
        }
        None => None,
    };
    if json {
        let arrays: Vec<serde_json::Value> = mesh
            .fields
            .iter()
            .map(|(n, v)| serde_json::json!({"name": n, "values": v.len()}))
            .collect();
        let v = serde_json::json!({
            "file": file.display().to_string(),
            "stats": stats,
            "point_data": arrays,
            "fields": names.as_ref().map(|(f, g)| [f, g]),
            "genericity": report,
        });
        outln!(
            "{}",
            serde_json::to_string_pretty(&v).map_err(|e| Error::Internal(e.to_string()))?
        );
        return Ok(());
    }
    let mut s = String::new();
    let _ = writeln!(s, "file: {}", file.display());
    let _ = writeln!(s, "vertices: {}", stats.vertices);
    let _ = writeln!(s, "edges: {}", stats.edges);
    let _ = writeln!(s, "triangles: {}", stats.triangles);
    let _ = writeln!(s, "tetrahedra: {}", stats.tetrahedra);
    if stats.closed {
        let _ = writeln!(s, "closed: yes");
    } else {
        let _ = writeln!(
            s,
            "closed: no (boundary: {} triangles)",
            stats.boundary_triangles
        );
    }
    let _ = writeln!(
        s,
        "orientable: {}",
        if stats.orientable { "yes" } else { "no" }
    );
    let _ = writeln!(s, "euler characteristic: {}", stats.euler_characteristic);
    let _ = writeln!(s, "point-data arrays: {}", super::input::field_names(&mesh));
    let _ = writeln!(
        s,
        "edge degrees (degree:count): {}",
        histogram(&stats.edge_degrees)
    );
    let _ = writeln!(
        s,
        "vertex degrees (degree:count): {}",
        histogram(&stats.vertex_degrees)
    );
    if let (Some((f, g)), Some(r)) = (&names, &report) {
        let _ = writeln!(
            s,
            "genericity of ({f}, {g}) before perturbation (thesis Def. 6.1):"
        );
        let mut row = |what: &str, count: usize, ex: String| {
            let _ = writeln!(
                s,
                "  {what}: {count}{}",
                if count > 0 {
                    format!("  e.g. {ex}")
                } else {
                    String::new()
                }
            );
        };
        let pairs = |v: &[[u32; 2]]| {
            v.iter()
                .map(|[a, b]| format!("{a}-{b}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        row(
            "coincident vertex pairs",
            r.coincident_vertices.count,
            pairs(&r.coincident_vertices.examples),
        );
        row(
            &format!("edges with tied {f}"),
            r.f_ties_on_edges.count,
            pairs(&r.f_ties_on_edges.examples),
        );
        row(
            &format!("edges with tied {g}"),
            r.g_ties_on_edges.count,
            pairs(&r.g_ties_on_edges.examples),
        );
        row(
            "collinear triangles",
            r.collinear_triangles.count,
            r.collinear_triangles
                .examples
                .iter()
                .map(|[a, b, c]| format!("{a}-{b}-{c}"))
                .collect::<Vec<_>>()
                .join(" "),
        );
        row(
            "vertex on another edge",
            r.vertex_on_edge.count,
            r.vertex_on_edge
                .examples
                .iter()
                .map(|(v, [a, b])| format!("{v}@{a}-{b}"))
                .collect::<Vec<_>>()
                .join(" "),
        );
        let _ = writeln!(s, "  three edges through one non-vertex point: not checked");
    }
    out!("{s}");
    Ok(())
}
