//! Mesh file formats, at the edge of the library (TTK-style: the combinatorics in
//! the middle know nothing of files).
//!
//! Every reader returns a [`MeshData`]: the validated [`Complex`], optional domain
//! positions, and named per-vertex scalar fields. Errors name the file and line.

mod atomic;
mod rsd;
pub mod tet;
mod tokens;
mod vtk;
mod vtu;
mod vtu_grid;

pub use atomic::{check_target, write_atomic, write_atomic_all, write_atomic_with, write_dir_atomic};
pub use rsd::{format_rsd, parse_rsd, read_rsd, write_rsd};
pub use tet::{format_tet, parse_tet, read_tet, write_tet};
pub use vtk::{format_vtk, parse_vtk, read_vtk, write_vtk};
pub use vtu::{parse_vtu, read_vtu, VtuEncoding};
pub use vtu_grid::{
    annotations, format_vtu, format_vtu_grid, parse_vtu_grid, read_vtu_grid, write_vtu, write_vtu_grid, DataArray,
    VtkType, VtuGrid,
};

use std::path::Path;

use crate::error::{Error, Result};
use crate::mesh::Complex;

/// A mesh read from a file.
#[derive(Clone, Debug)]
pub struct MeshData {
    /// The validated complex.
    pub complex: Complex,
    /// Domain positions in R^3, when the format has them.
    pub positions: Option<Vec<[f64; 3]>>,
    /// Named per-vertex scalar fields, in file order.
    pub fields: Vec<(String, Vec<f64>)>,
    /// A name for the mesh (from the file header, or the file name).
    pub name: String,
}

impl MeshData {
    /// The field called `name`, or an error listing the fields there are.
    pub fn field(&self, name: &str) -> Result<&[f64]> {
        self.fields.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_slice()).ok_or_else(|| {
            let names: Vec<&str> = self.fields.iter().map(|(n, _)| n.as_str()).collect();
            Error::Input(format!(
                "{}: no point-data field '{name}' (fields: {})",
                self.name,
                if names.is_empty() { "none".to_string() } else { names.join(", ") }
            ))
        })
    }
}

/// A mesh file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `.tet`: header and tetrahedra (the census fixtures of `fixtures/meshes/`).
    Tet,
    /// `.rsd`: the thesis's Reeb space data file (Figure 9.2).
    Rsd,
    /// `.vtk`: legacy VTK unstructured grid, ASCII or binary.
    Vtk,
    /// `.vtu`: VTK XML unstructured grid.
    Vtu,
}

impl Format {
    /// The format named `name` (`tet`, `rsd`, `vtk`, `vtu`).
    pub fn from_name(name: &str) -> Result<Format> {
        match name.to_ascii_lowercase().as_str() {
            "tet" => Ok(Format::Tet),
            "rsd" => Ok(Format::Rsd),
            "vtk" => Ok(Format::Vtk),
            "vtu" => Ok(Format::Vtu),
            _ => Err(Error::Input(format!("unknown mesh format '{name}' (known: tet, rsd, vtk, vtu)"))),
        }
    }

    /// The format of `path` by its extension. `.txt` is ambiguous (the thesis's
    /// data files are `.txt`): name the format explicitly for those.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        Format::from_name(&ext).map_err(|_| {
            Error::Input(format!(
                "{}: unknown mesh format '.{ext}' (known: .tet, .rsd, .vtk, .vtu; give the format explicitly for other names)",
                path.display()
            ))
        })
    }
}

/// Reads a mesh, choosing the format by the file extension.
pub fn read_mesh(path: &Path) -> Result<MeshData> {
    read_mesh_as(path, Format::from_path(path)?)
}

/// Reads a mesh in the given format, whatever the extension.
pub fn read_mesh_as(path: &Path, format: Format) -> Result<MeshData> {
    match format {
        Format::Tet => read_tet(path),
        Format::Rsd => read_rsd(path),
        Format::Vtk => read_vtk(path),
        Format::Vtu => read_vtu(path),
    }
}

/// Writes a mesh in `format` (atomically). `.rsd` needs the fields `f` and `g`;
/// `.tet` keeps no fields; VTK formats keep every field (`.vtu` binary appended
/// and zlib compressed, as VTK writes it: a tenth of the ASCII size or less, read
/// by VTK, ParaView and meshio alike).
pub fn write_mesh(path: &Path, mesh: &MeshData, format: Format) -> Result<()> {
    match format {
        Format::Tet => write_tet(path, &mesh.complex, &mesh.name),
        Format::Rsd => write_rsd(path, mesh, mesh.field("f")?, mesh.field("g")?),
        Format::Vtk => write_vtk(path, mesh),
        Format::Vtu => write_vtu(path, mesh, VtuEncoding::AppendedZlib),
    }
}

/// The bytes [`write_mesh`] writes, for writing elsewhere (e.g. standard output).
pub fn format_mesh(mesh: &MeshData, format: Format) -> Result<Vec<u8>> {
    Ok(match format {
        Format::Tet => format_tet(&mesh.complex, &mesh.name).into_bytes(),
        Format::Rsd => format_rsd(mesh, mesh.field("f")?, mesh.field("g")?)?.into_bytes(),
        Format::Vtk => format_vtk(mesh)?.into_bytes(),
        Format::Vtu => format_vtu(mesh, VtuEncoding::AppendedZlib)?,
    })
}

/// Validates tetrahedra read from `file`; `lines[t]` is where tetrahedron `t`
/// was read (a line number), so defects of one tetrahedron point at its line.
pub(crate) fn build_complex(n_vertices: usize, tets: Vec<[u32; 4]>, lines: &[usize], file: &str) -> Result<Complex> {
    // Checked before Complex::new allocates per-vertex tables: a header promising
    // billions of vertices for a few tetrahedra must not exhaust memory.
    if n_vertices > 4 * tets.len() {
        return Err(Error::NonManifold {
            context: file.to_string(),
            msg: format!("{n_vertices} vertices but only {} tetrahedra: some vertices lie in no tetrahedron", tets.len()),
        });
    }
    Complex::new(n_vertices, tets).map_err(|d| match d.tet().and_then(|t| lines.get(t)) {
        Some(&line) => Error::NonManifold { context: format!("{file}:{line}"), msg: d.to_string() },
        None => d.into_error(file),
    })
}

/// The 1-based line of byte offset `pos` in `bytes` (for errors in binary-capable readers).
pub(crate) fn line_at(bytes: &[u8], pos: usize) -> usize {
    1 + bytes[..pos.min(bytes.len())].iter().filter(|&&c| c == b'\n').count()
}

/// Reads a whole text file, mapping failures to errors naming it.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}
