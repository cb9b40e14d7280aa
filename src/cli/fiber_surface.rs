//! `reebcat fiber-surface`: the preimage of a control polygon, as OBJ or VTK.

use std::path::PathBuf;

use clap::Args;

use reebcat::bivariate::fiber_surface::{fiber_surface, Polygon};
use reebcat::{Error, Result};

use super::input::{load, MapSource};
use super::out::{is_stdout, write_output};

/// Arguments of `reebcat fiber-surface`.
#[derive(Args, Debug)]
pub struct FiberSurfaceArgs {
    /// The mesh file.
    pub mesh: PathBuf,
    #[command(flatten)]
    pub map: MapSource,
    /// The closed control polygon, e.g. "0,0 1,0 1,1".
    #[arg(long)]
    pub polygon: String,
    /// Output file: `.obj` (Wavefront) or `.vtk` (legacy VTK, triangles); `-` for
    /// standard output (with --format).
    #[arg(long)]
    pub out: PathBuf,
    /// The output format, `obj` or `vtk`, when the file name does not say.
    #[arg(long, value_name = "obj|vtk")]
    pub format: Option<String>,
}

/// Runs `reebcat fiber-surface`.
pub fn run(args: FiberSurfaceArgs) -> Result<()> {
    let ext = match &args.format {
        Some(f) => f.to_ascii_lowercase(),
        None => args
            .out
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase(),
    };
    if ext != "obj" && ext != "vtk" {
        return Err(Error::Input(format!(
            "{}: output must end in .obj or .vtk (or give --format obj|vtk)",
            args.out.display()
        )));
    }
    let polygon = Polygon::parse(&args.polygon)?;
    let (data, map) = load(&args.mesh, &args.map)?;
    let cx = &data.complex;
    let f: Vec<f64> = map.values().iter().map(|p| p[0]).collect();
    let g: Vec<f64> = map.values().iter().map(|p| p[1]).collect();
    let s = fiber_surface(cx, &f, &g, &polygon)?;
    let (positions, note) = match &data.positions {
        Some(pos) => (
            s.positions(|v| pos[v as usize]),
            "coordinates: domain positions".to_string(),
        ),
        None => (
            s.positions(|v| [f[v as usize], g[v as usize], 0.0]),
            "the mesh has no domain positions: coordinates are range values (f, g, 0)".to_string(),
        ),
    };
    let title = format!(
        "reebcat fiber surface of {} over polygon {}",
        data.name, args.polygon
    );
    let text = if ext == "obj" {
        s.to_obj(&positions, &format!("{title}\n{note}"))
    } else {
        s.to_vtk(&positions, &title)
    };
    write_output(&args.out, text.as_bytes())?;
    super::out::note(is_stdout(&args.out), &format!(
        "{}: {} vertices, {} triangles, {}, Euler characteristic {} ({note})",
        args.out.display(),
        s.vertices.len(),
        s.triangles.len(),
        if s.is_closed() {
            "closed"
        } else {
            "not closed"
        },
        s.euler_characteristic()
    ))?;
    Ok(())
}
