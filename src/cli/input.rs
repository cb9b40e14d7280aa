//! Mesh and map input shared by the subcommands that read a mesh with a bivariate
//! map (`classify`, `jacobi`, `fiber-surface`): the mesh in any format `io` reads,
//! the map from two point-data fields or a seeded random map.

use std::path::Path;

use clap::Args;

use reebcat::generate::random_integer_map;
use reebcat::io::{read_mesh, MeshData};
use reebcat::map::BivariateMap;
use reebcat::{Error, Result};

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
                "{}: give the map with --fields F,G or --random-map SEED",
                mesh.display()
            )))
        }
    };
    Ok((data, map))
}
