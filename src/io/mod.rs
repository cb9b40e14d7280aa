//! Mesh file formats, at the edge of the library (TTK-style: the combinatorics in
//! the middle know nothing of files).
//!
//! Every reader returns a [`MeshData`]: the validated [`Complex`], optional domain
//! positions, and named per-vertex scalar fields. Errors name the file and line.

mod tet;

pub use tet::{read_tet, write_tet};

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

/// Reads a mesh, choosing the format by the file extension (`.tet`).
pub fn read_mesh(path: &Path) -> Result<MeshData> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    match ext.as_str() {
        "tet" => read_tet(path),
        _ => Err(Error::Input(format!(
            "{}: unknown mesh format '.{ext}' (known: .tet)",
            path.display()
        ))),
    }
}

/// Writes `contents` to `path` atomically: a temporary file in the same folder,
/// then a rename, so an interrupted run never leaves a truncated file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    use std::io::Write;
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let mut f = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    f.write_all(contents).map_err(|e| Error::io(&tmp, e))?;
    f.sync_all().map_err(|e| Error::io(&tmp, e))?;
    drop(f);
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

/// Reads a whole text file, mapping failures to errors naming it.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::io(path, e))
}
