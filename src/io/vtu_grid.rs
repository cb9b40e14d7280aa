//! VTK XML unstructured grids of any cells, with point, cell and field data: what
//! results for ParaView need (`classify --out census.vtu`, [`crate::export::census_vtu`]),
//! where a mesh reader ([`super::read_vtu`]) wants tetrahedra and point fields only.
//!
//! [`parse_vtu_grid`] reads every encoding [`super::read_vtu`] reads, with the same
//! scanner and the same errors (file and line); [`format_vtu_grid`] writes every
//! [`VtuEncoding`], and [`super::format_vtu`] is written through it. Values are held
//! as `f64`, exact for every integer type up to 2^53 and for `Float32`; the writer
//! refuses a value its array's type cannot hold exactly, so a grid written and
//! read back is the same grid.
//!
//! Category names (what the codes of an integer array mean) are *annotations*:
//! one one-tuple `Int32` field-data array per name, called `<array>=<name>` and
//! holding the code ([`annotations`], [`VtuGrid::names`]), e.g. `outcome=found`
//! holding 0. ParaView lists them by name beside the coded array (Information
//! panel), meshio returns them in `field_data`, and no reader meets an array type
//! it does not know: VTK's own `type="String"` arrays, the other way ParaView shows
//! names, make meshio's reader refuse the whole file (`Illegal data type
//! 'String'`). Files of earlier versions held a `<array>_names` table of UInt8
//! bytes, each name followed by a 0; [`VtuGrid::names`] still reads those.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

use base64::Engine as _;

use super::vtk::check_name;
use super::vtu::{open, read_array, read_cells, Opened, VtuEncoding};
use super::{write_atomic, MeshData};
use crate::error::{Error, Result};

/// The value type of a VTK data array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VtkType {
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Float32,
    Float64,
}

impl VtkType {
    const ALL: [VtkType; 10] = [
        VtkType::Int8,
        VtkType::UInt8,
        VtkType::Int16,
        VtkType::UInt16,
        VtkType::Int32,
        VtkType::UInt32,
        VtkType::Int64,
        VtkType::UInt64,
        VtkType::Float32,
        VtkType::Float64,
    ];

    /// The name in `type="..."`.
    pub fn name(self) -> &'static str {
        match self {
            VtkType::Int8 => "Int8",
            VtkType::UInt8 => "UInt8",
            VtkType::Int16 => "Int16",
            VtkType::UInt16 => "UInt16",
            VtkType::Int32 => "Int32",
            VtkType::UInt32 => "UInt32",
            VtkType::Int64 => "Int64",
            VtkType::UInt64 => "UInt64",
            VtkType::Float32 => "Float32",
            VtkType::Float64 => "Float64",
        }
    }

    /// The type called `name`.
    pub fn from_name(name: &str) -> Option<VtkType> {
        VtkType::ALL.into_iter().find(|t| t.name() == name)
    }

    /// Whether the type holds `x` exactly (and it is finite).
    fn holds(self, x: f64) -> bool {
        // Integers in `lo..hi`, the bounds powers of two (exact in f64).
        let int = |lo: f64, hi: f64| x.fract() == 0.0 && lo <= x && x < hi;
        let p = |e: i32| 2f64.powi(e);
        match self {
            VtkType::Int8 => int(-p(7), p(7)),
            VtkType::UInt8 => int(0.0, p(8)),
            VtkType::Int16 => int(-p(15), p(15)),
            VtkType::UInt16 => int(0.0, p(16)),
            VtkType::Int32 => int(-p(31), p(31)),
            VtkType::UInt32 => int(0.0, p(32)),
            VtkType::Int64 => int(-p(63), p(63)),
            VtkType::UInt64 => int(0.0, p(64)),
            VtkType::Float32 => x.is_finite() && f64::from(x as f32) == x,
            VtkType::Float64 => x.is_finite(),
        }
    }

    /// `x` (which the type holds) as little-endian bytes and as ASCII text.
    fn encode(self, x: f64, bytes: &mut Vec<u8>, text: &mut String) {
        let _ = match self {
            VtkType::Float64 => {
                bytes.extend_from_slice(&x.to_le_bytes());
                write!(text, "{x}")
            }
            VtkType::Float32 => {
                bytes.extend_from_slice(&(x as f32).to_le_bytes());
                // The f64 digits: an exact decimal of the f32 value, read back as
                // the same f64 (the f32's shortest digits would not be).
                write!(text, "{x}")
            }
            VtkType::UInt64 => {
                bytes.extend_from_slice(&(x as u64).to_le_bytes());
                write!(text, "{}", x as u64)
            }
            t => {
                let v = x as i64;
                let n = match t {
                    VtkType::Int8 | VtkType::UInt8 => 1,
                    VtkType::Int16 | VtkType::UInt16 => 2,
                    VtkType::Int32 | VtkType::UInt32 => 4,
                    _ => 8,
                };
                bytes.extend_from_slice(&v.to_le_bytes()[..n]);
                write!(text, "{v}")
            }
        };
    }
}

/// One data array: `components` values per tuple, tuple after tuple.
#[derive(Clone, Debug, PartialEq)]
pub struct DataArray {
    pub name: String,
    pub ty: VtkType,
    pub components: usize,
    pub values: Vec<f64>,
}

impl DataArray {
    /// A one-component array.
    pub fn scalars(name: &str, ty: VtkType, values: Vec<f64>) -> DataArray {
        DataArray { name: name.to_string(), ty, components: 1, values }
    }

    /// An `Int32` array of `values`.
    pub fn int32(name: &str, values: &[i32]) -> DataArray {
        DataArray::scalars(name, VtkType::Int32, values.iter().map(|&v| f64::from(v)).collect())
    }
}

/// The names of the codes `0, 1, …` of the integer array `array`, as field-data
/// annotations (see the module doc): `<array>=<name>` holding the code. A name
/// must be a valid array-name suffix (no whitespace, `"`, `<` or `&`: the writer
/// refuses it) and the names distinct.
pub fn annotations(array: &str, names: &[String]) -> Vec<DataArray> {
    names.iter().enumerate().map(|(code, name)| DataArray::int32(&format!("{array}={name}"), &[code as i32])).collect()
}

/// A VTK XML unstructured grid with one piece.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VtuGrid {
    pub points: Vec<[f64; 3]>,
    /// Each cell's VTK type (1 vertex, 3 line, 10 tetrahedron, …) and point ids.
    pub cells: Vec<(u8, Vec<u32>)>,
    /// One tuple per point.
    pub point_data: Vec<DataArray>,
    /// One tuple per cell.
    pub cell_data: Vec<DataArray>,
    /// Arrays of any length that belong to the whole grid (`<FieldData>`).
    pub field_data: Vec<DataArray>,
}

/// The array called `name` in `arrays`, or an error naming `file` and `what`
/// (`point data`) and the arrays there are.
fn named<'a>(arrays: &'a [DataArray], name: &str, file: &str, what: &str) -> Result<&'a DataArray> {
    arrays.iter().find(|a| a.name == name).ok_or_else(|| {
        let names: Vec<&str> = arrays.iter().map(|a| a.name.as_str()).collect();
        Error::Input(format!(
            "{file}: no {what} array '{name}' (arrays: {})",
            if names.is_empty() { "none".to_string() } else { names.join(", ") }
        ))
    })
}

impl VtuGrid {
    /// The point-data array `name`; `file` names the grid in the error.
    pub fn point_array(&self, name: &str, file: &str) -> Result<&DataArray> {
        named(&self.point_data, name, file, "point-data")
    }

    /// The cell-data array `name`.
    pub fn cell_array(&self, name: &str, file: &str) -> Result<&DataArray> {
        named(&self.cell_data, name, file, "cell-data")
    }

    /// The field-data array `name`.
    pub fn field_array(&self, name: &str, file: &str) -> Result<&DataArray> {
        named(&self.field_data, name, file, "field-data")
    }

    /// The names of the codes of the integer array `array`, indexed by code: from
    /// its annotations (`<array>=<name>`, see [`annotations`]), or in a file of an
    /// earlier version from its UInt8 table `<array>_names`; none when the file
    /// names no code. Refused: annotations that are not one `Int32` code each, or
    /// whose codes are not `0, 1, …` once each.
    pub fn names(&self, array: &str, file: &str) -> Result<Vec<String>> {
        let prefix = format!("{array}=");
        let bad = |m: String| Error::Input(format!("{file}: the annotations of '{array}': {m}"));
        let mut coded: Vec<(usize, String)> = Vec::new();
        for a in self.field_data.iter().filter(|a| a.name.starts_with(&prefix)) {
            let code = match (a.ty, a.values.as_slice()) {
                (VtkType::Int32, &[c]) if c >= 0.0 => c as usize,
                _ => return Err(bad(format!("'{}' must hold one non-negative Int32 code", a.name))),
            };
            coded.push((code, a.name[prefix.len()..].to_string()));
        }
        if coded.is_empty() {
            let legacy = format!("{array}_names");
            return match self.field_data.iter().any(|a| a.name == legacy) {
                true => self.legacy_table(&legacy, file),
                false => Ok(Vec::new()),
            };
        }
        coded.sort();
        if let Some((c, name)) = coded.iter().enumerate().find(|(i, (c, _))| c != i).map(|(_, x)| x) {
            return Err(bad(format!("'{array}={name}' holds code {c}; the {} codes must be 0 to {} once each", coded.len(), coded.len() - 1)));
        }
        Ok(coded.into_iter().map(|(_, n)| n).collect())
    }

    /// The strings of the UInt8 field-data table `name` of files written before
    /// annotations: each string's bytes and a 0.
    fn legacy_table(&self, name: &str, file: &str) -> Result<Vec<String>> {
        let a = self.field_array(name, file)?;
        let bad = |m: &str| Error::Input(format!("{file}: field-data array '{name}' is not a string table: {m}"));
        if a.ty != VtkType::UInt8 || a.components != 1 {
            return Err(bad("it must be UInt8 with one component"));
        }
        let bytes: Vec<u8> = a.values.iter().map(|&b| b as u8).collect();
        let Some(body) = bytes.strip_suffix(&[0]) else {
            return if bytes.is_empty() { Ok(Vec::new()) } else { Err(bad("it does not end with a 0 byte")) };
        };
        body.split(|&b| b == 0)
            .map(|s| String::from_utf8(s.to_vec()).map_err(|_| bad("a string is not UTF-8")))
            .collect()
    }
}

/// Reads a `.vtu` file as a grid.
pub fn read_vtu_grid(path: &Path) -> Result<VtuGrid> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse_vtu_grid(&bytes, &path.display().to_string())
}

/// The data arrays of element `sec`; `n_tuples` gives each array's tuple count (from
/// the piece, or `None`: the array's `NumberOfTuples`, as field data has).
fn arrays_of(o: &Opened, sec: usize, n_tuples: Option<usize>) -> Result<Vec<DataArray>> {
    let doc = &o.doc;
    let mut out = Vec::new();
    for e in doc.children(sec, "DataArray") {
        let n = match n_tuples {
            Some(n) => n,
            None => {
                let v = doc.attr(e, "NumberOfTuples").unwrap_or("");
                v.trim().parse::<usize>().map_err(|_| {
                    doc.err(doc.at(e), format!("field-data array without a valid NumberOfTuples ('{v}')"))
                })?
            }
        };
        let (name, components, values) = read_array(doc, e, o.lay, n, true)?;
        // read_array has checked the type name.
        let ty = VtkType::from_name(doc.attr(e, "type").unwrap_or(""))
            .ok_or_else(|| Error::Internal("a data array type read_array accepted".into()))?;
        out.push(DataArray { name, ty, components, values });
    }
    Ok(out)
}

/// Parses the bytes of a `.vtu` file as a grid; `file` names it in errors.
pub fn parse_vtu_grid(bytes: &[u8], file: &str) -> Result<VtuGrid> {
    let o = open(bytes, file)?;
    let cells = read_cells(&o, false)?;
    let mut start = 0;
    let cell_list = cells
        .types
        .iter()
        .zip(&cells.offsets)
        .map(|(&t, &end)| {
            let c = (t, cells.connectivity[start..end].to_vec());
            start = end;
            c
        })
        .collect();
    let section = |name: &str, n: usize| -> Result<Vec<DataArray>> {
        match o.doc.children(o.piece, name).next() {
            Some(sec) => arrays_of(&o, sec, Some(n)),
            None => Ok(Vec::new()),
        }
    };
    let point_data = section("PointData", o.n_points)?;
    let cell_data = section("CellData", o.n_cells)?;
    let field_data = match o.doc.children(o.grid, "FieldData").next() {
        Some(sec) => arrays_of(&o, sec, None)?,
        None => Vec::new(),
    };
    Ok(VtuGrid { points: o.points, cells: cell_list, point_data, cell_data, field_data })
}

/// Checks that `a` has `n` tuples of values its type holds.
fn check_array(a: &DataArray, n: Option<usize>, what: &str) -> Result<()> {
    check_name(&a.name)?;
    let bad = |m: String| Err(Error::Input(format!("{what} array '{}': {m}", a.name)));
    if a.components == 0 || a.values.len() % a.components != 0 {
        return bad(format!("{} values do not make tuples of {} components", a.values.len(), a.components));
    }
    if let Some(n) = n.filter(|&n| n * a.components != a.values.len()) {
        return bad(format!("{} tuples, expected {n}", a.values.len() / a.components));
    }
    if let Some((i, x)) = a.values.iter().enumerate().find(|(_, &x)| !a.ty.holds(x)) {
        return bad(format!("value {i} ({x}) is not a {} value", a.ty.name()));
    }
    Ok(())
}

/// Formats a grid as a `.vtu` document, data arrays encoded as `enc` says.
pub fn format_vtu_grid(grid: &VtuGrid, enc: VtuEncoding) -> Result<Vec<u8>> {
    let (np, nc) = (grid.points.len(), grid.cells.len());
    for (i, (_, ids)) in grid.cells.iter().enumerate() {
        if let Some(v) = ids.iter().find(|&&v| v as usize >= np) {
            return Err(Error::Input(format!("cell {i} uses point {v}, but there are only {np} points")));
        }
    }
    for a in &grid.point_data {
        check_array(a, Some(np), "point-data")?;
    }
    for a in &grid.cell_data {
        check_array(a, Some(nc), "cell-data")?;
    }
    for a in &grid.field_data {
        check_array(a, None, "field-data")?;
    }
    let pts = DataArray {
        name: "Points".into(),
        ty: VtkType::Float64,
        components: 3,
        values: grid.points.iter().flatten().copied().collect(),
    };
    check_array(&pts, Some(np), "point")?;
    let conn: Vec<f64> = grid.cells.iter().flat_map(|(_, ids)| ids.iter().map(|&v| f64::from(v))).collect();
    let mut end = 0usize;
    let offs: Vec<f64> = grid
        .cells
        .iter()
        .map(|(_, ids)| {
            end += ids.len();
            end as f64
        })
        .collect();
    let types: Vec<f64> = grid.cells.iter().map(|(t, _)| f64::from(*t)).collect();

    let mut w = Writer { enc, s: String::new(), appended: Vec::new() };
    let zlib = matches!(enc, VtuEncoding::Base64Zlib | VtuEncoding::AppendedZlib);
    let comp = if zlib { " compressor=\"vtkZLibDataCompressor\"" } else { "" };
    let _ = writeln!(w.s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(w.s, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"{comp}>");
    w.s.push_str("<UnstructuredGrid>\n");
    if !grid.field_data.is_empty() {
        w.s.push_str("<FieldData>\n");
        for a in &grid.field_data {
            w.array(a, true)?;
        }
        w.s.push_str("</FieldData>\n");
    }
    let _ = writeln!(w.s, "<Piece NumberOfPoints=\"{np}\" NumberOfCells=\"{nc}\">");
    for (tag, arrays) in [("PointData", &grid.point_data), ("CellData", &grid.cell_data)] {
        if !arrays.is_empty() {
            let _ = writeln!(w.s, "<{tag}>");
            for a in arrays {
                w.array(a, false)?;
            }
            let _ = writeln!(w.s, "</{tag}>");
        }
    }
    w.s.push_str("<Points>\n");
    w.array(&pts, false)?;
    w.s.push_str("</Points>\n<Cells>\n");
    w.array(&DataArray::scalars("connectivity", VtkType::Int64, conn), false)?;
    w.array(&DataArray::scalars("offsets", VtkType::Int64, offs), false)?;
    w.array(&DataArray::scalars("types", VtkType::UInt8, types), false)?;
    w.s.push_str("</Cells>\n</Piece>\n</UnstructuredGrid>\n");
    let mut out = w.s.into_bytes();
    if matches!(enc, VtuEncoding::AppendedRaw | VtuEncoding::AppendedZlib) {
        out.extend_from_slice(b"<AppendedData encoding=\"raw\">\n_");
        out.extend_from_slice(&w.appended);
        out.extend_from_slice(b"\n</AppendedData>\n");
    }
    out.extend_from_slice(b"</VTKFile>\n");
    Ok(out)
}

/// Writes a grid as `.vtu` (atomically).
pub fn write_vtu_grid(path: &Path, grid: &VtuGrid, enc: VtuEncoding) -> Result<()> {
    write_atomic(path, &format_vtu_grid(grid, enc)?)
}

/// The document being written, and the raw appended data.
struct Writer {
    enc: VtuEncoding,
    s: String,
    appended: Vec<u8>,
}

impl Writer {
    /// One `DataArray` element (checked by [`check_array`]); field data also says
    /// its `NumberOfTuples`, which VTK requires there.
    fn array(&mut self, a: &DataArray, tuples: bool) -> Result<()> {
        let s = &mut self.s;
        let _ = write!(
            s,
            "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"",
            a.ty.name(),
            a.name,
            a.components
        );
        if tuples {
            let _ = write!(s, " NumberOfTuples=\"{}\"", a.values.len() / a.components);
        }
        let mut bytes = Vec::new();
        let mut text = String::new();
        for (i, &x) in a.values.iter().enumerate() {
            a.ty.encode(x, &mut bytes, &mut text);
            text.push(if i % 12 == 11 { '\n' } else { ' ' });
        }
        let b64 = base64::engine::general_purpose::STANDARD;
        match self.enc {
            VtuEncoding::Ascii => {
                let _ = write!(s, " format=\"ascii\">\n{text}\n</DataArray>\n");
            }
            VtuEncoding::Base64 => {
                let mut block = (bytes.len() as u64).to_le_bytes().to_vec();
                block.extend_from_slice(&bytes);
                let _ = write!(s, " format=\"binary\">\n{}\n</DataArray>\n", b64.encode(&block));
            }
            VtuEncoding::Base64Zlib => {
                // VTK encodes the header and the compressed blocks separately.
                let (header, body) = zlib_blocks(&bytes)?;
                let _ = write!(s, " format=\"binary\">\n{}{}\n</DataArray>\n", b64.encode(&header), b64.encode(&body));
            }
            VtuEncoding::AppendedRaw => {
                let _ = writeln!(s, " format=\"appended\" offset=\"{}\"/>", self.appended.len());
                self.appended.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                self.appended.extend_from_slice(&bytes);
            }
            VtuEncoding::AppendedZlib => {
                let _ = writeln!(s, " format=\"appended\" offset=\"{}\"/>", self.appended.len());
                let (header, body) = zlib_blocks(&bytes)?;
                self.appended.extend_from_slice(&header);
                self.appended.extend_from_slice(&body);
            }
        }
        Ok(())
    }
}

/// The uncompressed size of a block of VTK's compressed layout (VTK's default).
const ZLIB_BLOCK: usize = 1 << 15;

/// `bytes` in VTK's compressed layout with a `UInt64` header: the header
/// `[number of blocks, block size, size of the last block, compressed size of each
/// block…]` and the blocks, each compressed on its own by zlib (so a reader may
/// inflate them independently). An empty array has no block.
fn zlib_blocks(bytes: &[u8]) -> Result<(Vec<u8>, Vec<u8>)> {
    let blocks: Vec<&[u8]> = bytes.chunks(ZLIB_BLOCK).collect();
    let mut header = vec![blocks.len() as u64, ZLIB_BLOCK as u64, blocks.last().map_or(0, |b| b.len() as u64)];
    let mut body = Vec::new();
    for b in &blocks {
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        let comp = z.write_all(b).and_then(|()| z.finish()).map_err(|e| Error::Internal(format!("zlib: {e}")))?;
        header.push(comp.len() as u64);
        body.extend_from_slice(&comp);
    }
    Ok((header.iter().flat_map(|x| x.to_le_bytes()).collect(), body))
}

/// Formats a mesh as a `.vtu` document with every field as point data
/// (through [`format_vtu_grid`]). Missing domain positions are written as the origin.
pub fn format_vtu(mesh: &MeshData, enc: VtuEncoding) -> Result<Vec<u8>> {
    let cx = &mesh.complex;
    let n = cx.n_vertices();
    for (name, vals) in &mesh.fields {
        check_name(name)?;
        if vals.len() != n || vals.iter().any(|x| !x.is_finite()) {
            return Err(Error::Input(format!(
                "field '{name}' needs {n} finite values"
            )));
        }
    }
    let grid = VtuGrid {
        points: (0..n)
            .map(|v| mesh.positions.as_ref().and_then(|p| p.get(v)).copied().unwrap_or([0.0; 3]))
            .collect(),
        cells: cx.tets().iter().map(|t| (10, t.to_vec())).collect(),
        point_data: mesh
            .fields
            .iter()
            .map(|(name, vals)| DataArray::scalars(name, VtkType::Float64, vals.clone()))
            .collect(),
        ..VtuGrid::default()
    };
    format_vtu_grid(&grid, enc)
}

/// Writes a mesh as `.vtu` (atomically).
pub fn write_vtu(path: &Path, mesh: &MeshData, enc: VtuEncoding) -> Result<()> {
    write_atomic(path, &format_vtu(mesh, enc)?)
}
