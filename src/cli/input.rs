//! Mesh and map input shared by the subcommands that read a mesh with a bivariate
//! map (`classify`, `jacobi`, `fiber-surface`): the mesh in any format `io` reads,
//! the map from two point-data fields or a seeded random map.

use std::path::Path;

use clap::Args;

use reebcat::generate::random_integer_map;
use reebcat::io::{read_mesh, MeshData};
use reebcat::map::BivariateMap;
use reebcat::{Error, Result};

/// A mesh, its map, and the catalogue its neighbourhoods are named in (the input of
/// `classify` and `reeb-space`).
#[derive(Args, Debug)]
pub struct MeshInput {
    /// The mesh (.tet, .rsd, .vtk, .vtu).
    pub mesh: std::path::PathBuf,
    /// The catalogue to look neighbourhoods up in [default: $REEBCAT_CATALOG, else the
    /// published catalogue if found; without one, signatures only].
    #[arg(long)]
    pub catalog: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub map: MapSource,
    /// Refuse a run whose census is estimated to need more memory than this (e.g.
    /// 4G, 512M; estimated after the Jacobi set, from a sample of the crossings).
    /// Without it, a run estimated above the memory available gets a warning.
    #[arg(long, value_name = "SIZE", value_parser = super::memory::parse_size)]
    pub max_memory: Option<u64>,
}

/// Where the map comes from: two named point-data fields, or a seeded random map.
#[derive(Args, Debug, Clone)]
pub struct MapSource {
    /// Two point-data fields of the mesh as the map's components, e.g. `--fields f,g`.
    #[arg(long, value_name = "F,G", conflicts_with = "random_map")]
    pub fields: Option<String>,
    /// A random integer map (values in 0..1000, seeded), for meshes without fields.
    #[arg(long, value_name = "SEED")]
    pub random_map: Option<u64>,
}

/// Reads a mesh and builds the map the arguments ask for.
pub fn load(mesh: &Path, src: &MapSource) -> Result<(MeshData, BivariateMap)> {
    let data = read_mesh(mesh)?;
    let map = match (&src.fields, src.random_map) {
        (Some(spec), None) => {
            let (f, g) = spec.split_once(',').ok_or_else(|| {
                Error::Input(format!(
                    "--fields expects two field names separated by a comma, got '{spec}'"
                ))
            })?;
            let (fv, gv) = (data.field(f.trim())?, data.field(g.trim())?);
            if fv.len() != data.complex.n_vertices() {
                return Err(Error::Input(format!(
                    "{}: field '{f}' has {} values for {} vertices",
                    data.name,
                    fv.len(),
                    data.complex.n_vertices()
                )));
            }
            BivariateMap::from_fields(fv, gv)?
        }
        (None, Some(seed)) => random_integer_map(data.complex.n_vertices(), seed, 1000),
        _ => {
            return Err(Error::Input(format!(
                "{}: give the map with --fields F,G or --random-map SEED (the file's point-data arrays: {})",
                mesh.display(),
                field_names(&data)
            )))
        }
    };
    Ok((data, map))
}

/// The names of a mesh's point-data arrays, `none` when it has none.
pub fn field_names(data: &MeshData) -> String {
    if data.fields.is_empty() {
        return "none".into();
    }
    data.fields.iter().map(|(n, v)| format!("{n} ({} values)", v.len())).collect::<Vec<_>>().join(", ")
}

/// What the map's ties cost: the genericity violations (thesis Def. 6.1) that
/// simulation of simplicity had to break, as `(what, count)`; empty when generic.
pub fn ties(data: &MeshData, map: &BivariateMap) -> Vec<(&'static str, usize)> {
    let r = reebcat::map::genericity_report(&data.complex, map);
    [
        ("coincident vertex pairs", r.coincident_vertices.count),
        ("edges with tied first component", r.f_ties_on_edges.count),
        ("edges with tied second component", r.g_ties_on_edges.count),
        ("collinear triangles", r.collinear_triangles.count),
        ("vertices on another edge", r.vertex_on_edge.count),
    ]
    .into_iter()
    .filter(|(_, n)| *n > 0)
    .collect()
}
