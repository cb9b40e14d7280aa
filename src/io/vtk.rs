//! Legacy VTK files (`.vtk`): `DATASET UNSTRUCTURED_GRID` with tetrahedral cells
//! (VTK cell type 10), ASCII or BINARY (big-endian).
//!
//! Read: `POINTS`, `CELLS` (the classic `n size` layout and the version-5
//! `OFFSETS`/`CONNECTIVITY` layout), `CELL_TYPES`, and `POINT_DATA` with `SCALARS`,
//! `VECTORS`, `NORMALS` and `FIELD` arrays (every component becomes a field; a
//! multi-component array `v` gives `v[0]`, `v[1]`, ...). `CELL_DATA` is parsed and
//! dropped. Any cell that is not a tetrahedron is an error naming the cell and its
//! type. ASCII errors name the line; binary errors name the byte offset too.
//!
//! We parse VTK ourselves rather than through `vtkio`: we need one dataset type
//! and one cell type, we want every error to carry file, line or byte offset and
//! the offending cell, and it keeps the dependency tree small.
//! Complexity: linear in the file size, plus [`crate::mesh::Complex::new`].

use std::fmt::Write as _;
use std::path::Path;

use super::{build_complex, write_atomic, MeshData};
use crate::error::{Error, Result};

/// VTK's name for a cell type id, for error messages.
pub(crate) fn cell_type_name(t: i64) -> &'static str {
    match t {
        1 => "vertex",
        2 => "poly-vertex",
        3 => "line",
        4 => "poly-line",
        5 => "triangle",
        6 => "triangle strip",
        7 => "polygon",
        8 => "pixel",
        9 => "quad",
        10 => "tetrahedron",
        11 => "voxel",
        12 => "hexahedron",
        13 => "wedge",
        14 => "pyramid",
        24 => "quadratic tetrahedron",
        _ => "unknown",
    }
}

/// Reads a legacy VTK file.
pub fn read_vtk(path: &Path) -> Result<MeshData> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse_vtk(&bytes, &file)
}

/// A cursor over the bytes of a legacy file; text parts are ASCII.
struct Cur<'a> {
    b: &'a [u8],
    pos: usize,
    file: &'a str,
    binary: bool,
}

impl<'a> Cur<'a> {
    fn line_at(&self, pos: usize) -> usize {
        super::line_at(self.b, pos)
    }
    fn err(&self, pos: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.file, self.line_at(pos), msg)
    }
    /// One raw line (without the newline), advancing past it.
    fn raw_line(&mut self) -> Option<&'a [u8]> {
        if self.pos >= self.b.len() {
            return None;
        }
        let start = self.pos;
        while self.pos < self.b.len() && self.b[self.pos] != b'\n' {
            self.pos += 1;
        }
        let l = &self.b[start..self.pos];
        if self.pos < self.b.len() {
            self.pos += 1;
        }
        Some(l.strip_suffix(b"\r").unwrap_or(l))
    }
    fn skip_ws(&mut self) {
        while self.pos < self.b.len() && self.b[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }
    /// The next whitespace-delimited word and its start position.
    fn word(&mut self) -> Option<(&'a str, usize)> {
        self.skip_ws();
        let start = self.pos;
        while self.pos < self.b.len() && !self.b[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        if start == self.pos {
            return None;
        }
        let w = std::str::from_utf8(&self.b[start..self.pos]).unwrap_or("\u{fffd}");
        Some((w, start))
    }
    fn expect_word(&mut self, what: &str) -> Result<(&'a str, usize)> {
        let end = self.b.len();
        self.word()
            .ok_or_else(|| self.err(end, format!("unexpected end of file: expected {what}")))
    }
    fn peek_word(&mut self) -> Option<&'a str> {
        let save = self.pos;
        let w = self.word().map(|(w, _)| w);
        self.pos = save;
        w
    }
    fn count(&mut self, what: &str) -> Result<usize> {
        let (w, p) = self.expect_word(what)?;
        w.parse::<usize>().map_err(|_| {
            self.err(
                p,
                format!("expected {what} (a non-negative integer), found '{w}'"),
            )
        })
    }
    /// Moves to the start of the binary block after a section header line.
    fn begin_binary(&mut self) {
        while self.pos < self.b.len() && self.b[self.pos] != b'\n' {
            self.pos += 1;
        }
        if self.pos < self.b.len() {
            self.pos += 1;
        }
    }

    /// Reads `n` numbers of VTK type `ty`. Each value is passed to `check`
    /// (with its index) which may reject it; the error names line or byte offset.
    fn numbers(
        &mut self,
        n: usize,
        ty: &str,
        what: &str,
        check: impl Fn(f64) -> std::result::Result<(), String>,
    ) -> Result<Vec<f64>> {
        let size = type_size(ty)
            .ok_or_else(|| self.err(self.pos, format!("{what}: unknown data type '{ty}'")))?;
        let int = !matches!(ty, "float" | "double");
        if self.binary {
            self.begin_binary();
            let start = self.pos;
            let need = n
                .checked_mul(size)
                .ok_or_else(|| self.err(start, format!("{what}: {n} values is too many")))?;
            if self.b.len() - start < need {
                return Err(self.err(
                    start,
                    format!(
                        "{what}: binary block at byte offset {start} needs {need} bytes, the file has {}",
                        self.b.len() - start
                    ),
                ));
            }
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                let at = start + i * size;
                let x = decode_be(&self.b[at..at + size], ty);
                check(x).map_err(|m| {
                    self.err(start, format!("{what}, value {i} at byte offset {at}: {m}"))
                })?;
                out.push(x);
            }
            self.pos = start + need;
            Ok(out)
        } else {
            // Every value takes at least two bytes; do not trust huge counts.
            let mut out = Vec::with_capacity(n.min(self.b.len() / 2 + 1));
            for i in 0..n {
                let (w, p) = self.expect_word(&format!("{what}, value {i}"))?;
                let x = if int {
                    w.parse::<i64>()
                        .map(|v| v as f64)
                        .map_err(|_| format!("expected an integer, found '{w}'"))
                } else {
                    w.parse::<f64>()
                        .map_err(|_| format!("expected a number, found '{w}'"))
                };
                let x = x.map_err(|m| self.err(p, format!("{what}, value {i}: {m}")))?;
                check(x).map_err(|m| self.err(p, format!("{what}, value {i}: {m}")))?;
                out.push(x);
            }
            Ok(out)
        }
    }
}

fn type_size(ty: &str) -> Option<usize> {
    Some(match ty {
        "bit" => return None,
        "char" | "unsigned_char" => 1,
        "short" | "unsigned_short" => 2,
        "int" | "unsigned_int" | "float" => 4,
        "long" | "unsigned_long" | "double" | "vtktypeint64" | "vtktypeuint64" | "vtkIdType" => 8,
        _ => return None,
    })
}

fn decode_be(b: &[u8], ty: &str) -> f64 {
    let mut a = [0u8; 8];
    a[..b.len()].copy_from_slice(b);
    match ty {
        "char" => b[0] as i8 as f64,
        "unsigned_char" => b[0] as f64,
        "short" => i16::from_be_bytes([b[0], b[1]]) as f64,
        "unsigned_short" => u16::from_be_bytes([b[0], b[1]]) as f64,
        "int" => i32::from_be_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "unsigned_int" => u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "float" => f32::from_be_bytes([b[0], b[1], b[2], b[3]]) as f64,
        "double" => f64::from_be_bytes(a),
        "unsigned_long" | "vtktypeuint64" => u64::from_be_bytes(a) as f64,
        _ => i64::from_be_bytes(a) as f64,
    }
}

fn finite(x: f64) -> std::result::Result<(), String> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(format!(
            "{} is not allowed (only finite values)",
            if x.is_nan() {
                "NaN"
            } else {
                "an infinite value"
            }
        ))
    }
}

fn non_negative_int(x: f64) -> std::result::Result<(), String> {
    if x >= 0.0 && x.fract() == 0.0 && x <= u32::MAX as f64 {
        Ok(())
    } else {
        Err(format!("{x} is not a valid count or vertex id"))
    }
}

/// Parses a legacy VTK file's bytes; `file` names it in errors.
pub fn parse_vtk(bytes: &[u8], file: &str) -> Result<MeshData> {
    let mut c = Cur {
        b: bytes,
        pos: 0,
        file,
        binary: false,
    };
    let l1 = c.raw_line().unwrap_or(b"");
    if !l1.starts_with(b"# vtk DataFile") {
        return Err(c.err(
            0,
            "expected the legacy VTK header '# vtk DataFile Version x.y'",
        ));
    }
    let title = String::from_utf8_lossy(c.raw_line().unwrap_or(b""))
        .trim()
        .to_string();
    let enc_pos = c.pos;
    let enc = String::from_utf8_lossy(c.raw_line().unwrap_or(b""))
        .trim()
        .to_ascii_uppercase();
    c.binary = match enc.as_str() {
        "ASCII" => false,
        "BINARY" => true,
        _ => {
            return Err(c.err(
                enc_pos,
                format!("expected ASCII or BINARY on line 3, found '{enc}'"),
            ))
        }
    };
    let (w, p) = c.expect_word("DATASET")?;
    if w != "DATASET" {
        return Err(c.err(p, format!("expected DATASET, found '{w}'")));
    }
    let (w, p) = c.expect_word("the dataset type")?;
    if w != "UNSTRUCTURED_GRID" {
        return Err(c.err(
            p,
            format!("dataset type {w} is not supported: only UNSTRUCTURED_GRID (of tetrahedra)"),
        ));
    }

    let mut points: Option<Vec<f64>> = None;
    let mut cells: Option<(Vec<[u32; 4]>, Vec<usize>)> = None;
    let mut types: Option<(Vec<f64>, usize)> = None;
    let mut fields: Vec<(String, Vec<f64>)> = Vec::new();
    // What the current attribute section is: (point data?, tuple count).
    let mut section: Option<(bool, usize)> = None;

    while let Some((kw, kp)) = c.word() {
        match kw {
            "POINTS" => {
                let n = c.count("the point count")?;
                let (ty, _) = c.expect_word("the point data type")?;
                points = Some(c.numbers(n.saturating_mul(3), ty, "POINTS", finite)?);
            }
            "CELLS" => {
                let n = c.count("the cell count")?;
                let size = c.count("the CELLS size")?;
                if c.peek_word() == Some("OFFSETS") {
                    // Version 5: `CELLS n_offsets n_connectivity`, then two arrays.
                    c.word();
                    let (ty, _) = c.expect_word("the OFFSETS data type")?;
                    let offsets = c.numbers(n, ty, "OFFSETS", non_negative_int)?;
                    let (w, p) = c.expect_word("CONNECTIVITY")?;
                    if w != "CONNECTIVITY" {
                        return Err(c.err(p, format!("expected CONNECTIVITY, found '{w}'")));
                    }
                    let (ty, cp) = c.expect_word("the CONNECTIVITY data type")?;
                    let conn = c.numbers(size, ty, "CONNECTIVITY", non_negative_int)?;
                    let line = c.line_at(cp);
                    let mut tets = Vec::with_capacity(n.saturating_sub(1));
                    for i in 0..n.saturating_sub(1) {
                        let (a, b) = (offsets[i] as usize, offsets[i + 1] as usize);
                        if b < a || b > conn.len() {
                            return Err(c.err(cp, format!("OFFSETS of cell {i} ({a}..{b}) are outside the connectivity array")));
                        }
                        if b - a != 4 {
                            return Err(c.err(cp, format!("cell {i} has {} vertices; only tetrahedra (4 vertices) are supported", b - a)));
                        }
                        tets.push([conn[a] as u32, conn[a + 1] as u32, conn[a + 2] as u32, conn[a + 3] as u32]);
                    }
                    cells = Some((tets, vec![line; n.saturating_sub(1)]));
                } else {
                    let ty = "int";
                    let raw = if c.binary {
                        c.numbers(size, ty, "CELLS", non_negative_int)?
                    } else {
                        Vec::new()
                    };
                    let mut tets = Vec::with_capacity(n.min(bytes.len() / 8 + 1));
                    let mut lines = Vec::with_capacity(tets.capacity());
                    let mut k = 0;
                    for i in 0..n {
                        let (cnt, line) = if c.binary {
                            let cnt = *raw.get(k).ok_or_else(|| c.err(kp, format!("CELLS: size {size} is too small for {n} cells")))?;
                            k += 1;
                            (cnt as usize, c.line_at(kp))
                        } else {
                            let (w, p) = c.expect_word(&format!("the vertex count of cell {i}"))?;
                            let cnt = w.parse::<usize>().map_err(|_| c.err(p, format!("cell {i}: expected a vertex count, found '{w}'")))?;
                            (cnt, c.line_at(p))
                        };
                        if cnt != 4 {
                            return Err(Error::parse(file, line, format!("cell {i} has {cnt} vertices; only tetrahedra (4 vertices) are supported")));
                        }
                        let mut t = [0u32; 4];
                        for (j, x) in t.iter_mut().enumerate() {
                            let v = if c.binary {
                                let v = *raw.get(k).ok_or_else(|| c.err(kp, format!("CELLS: size {size} is too small for {n} cells")))?;
                                k += 1;
                                v
                            } else {
                                let (w, p) = c.expect_word(&format!("vertex {j} of cell {i}"))?;
                                w.parse::<u32>().map_err(|_| c.err(p, format!("cell {i}: expected a vertex id, found '{w}'")))? as f64
                            };
                            *x = v as u32;
                        }
                        tets.push(t);
                        lines.push(line);
                    }
                    cells = Some((tets, lines));
                }
            }
            "CELL_TYPES" => {
                let n = c.count("the cell type count")?;
                let line = c.line_at(kp);
                types = Some((c.numbers(n, "int", "CELL_TYPES", |_| Ok(()))?, line));
            }
            "POINT_DATA" | "CELL_DATA" => {
                let n = c.count("the tuple count")?;
                section = Some((kw == "POINT_DATA", n));
            }
            "SCALARS" | "VECTORS" | "NORMALS" | "FIELD" | "TENSORS" | "TEXTURE_COORDINATES" | "LOOKUP_TABLE" | "COLOR_SCALARS" | "GLOBAL_IDS" | "PEDIGREE_IDS" => {
                let (is_point, n) = section.ok_or_else(|| c.err(kp, format!("{kw} outside POINT_DATA or CELL_DATA")))?;
                let keep = |name: String, ncomp: usize, vals: Vec<f64>, fields: &mut Vec<(String, Vec<f64>)>| {
                    if !is_point {
                        return;
                    }
                    if ncomp == 1 {
                        fields.push((name, vals));
                    } else {
                        for k in 0..ncomp {
                            fields.push((format!("{name}[{k}]"), vals.iter().skip(k).step_by(ncomp).copied().collect()));
                        }
                    }
                };
                let check = if is_point { finite } else { |_| Ok(()) };
                match kw {
                    "SCALARS" => {
                        let (name, _) = c.expect_word("the SCALARS name")?;
                        let (ty, _) = c.expect_word("the SCALARS data type")?;
                        // Optional component count on the same line.
                        let save = c.pos;
                        let rest = c.raw_line().unwrap_or(b"");
                        let ncomp = match std::str::from_utf8(rest).unwrap_or("").trim() {
                            "" => 1,
                            s => s.parse::<usize>().map_err(|_| c.err(save, format!("SCALARS {name}: bad component count '{s}'")))?,
                        };
                        c.pos = save;
                        if !std::str::from_utf8(rest).unwrap_or("").trim().is_empty() {
                            c.word();
                        }
                        if c.peek_word() == Some("LOOKUP_TABLE") {
                            c.word();
                            c.expect_word("the lookup table name")?;
                        }
                        let vals = c.numbers(n.saturating_mul(ncomp), ty, &format!("SCALARS {name}"), check)?;
                        keep(name.to_string(), ncomp, vals, &mut fields);
                    }
                    "VECTORS" | "NORMALS" | "TENSORS" => {
                        let (name, _) = c.expect_word("the array name")?;
                        let (ty, _) = c.expect_word("the data type")?;
                        let ncomp = if kw == "TENSORS" { 9 } else { 3 };
                        let vals = c.numbers(n.saturating_mul(ncomp), ty, &format!("{kw} {name}"), check)?;
                        keep(name.to_string(), ncomp, vals, &mut fields);
                    }
                    "TEXTURE_COORDINATES" => {
                        let (name, _) = c.expect_word("the array name")?;
                        let dim = c.count("the dimension")?;
                        let (ty, _) = c.expect_word("the data type")?;
                        c.numbers(n.saturating_mul(dim), ty, &format!("{kw} {name}"), |_| Ok(()))?;
                    }
                    "GLOBAL_IDS" | "PEDIGREE_IDS" => {
                        let (name, _) = c.expect_word("the array name")?;
                        let (ty, _) = c.expect_word("the data type")?;
                        c.numbers(n, ty, &format!("{kw} {name}"), |_| Ok(()))?;
                    }
                    "LOOKUP_TABLE" => {
                        let (name, _) = c.expect_word("the table name")?;
                        let size = c.count("the table size")?;
                        let ty = if c.binary { "unsigned_char" } else { "float" };
                        c.numbers(size.saturating_mul(4), ty, &format!("LOOKUP_TABLE {name}"), |_| Ok(()))?;
                    }
                    "COLOR_SCALARS" => {
                        let (name, _) = c.expect_word("the array name")?;
                        let nv = c.count("the value count")?;
                        let ty = if c.binary { "unsigned_char" } else { "float" };
                        c.numbers(n.saturating_mul(nv), ty, &format!("COLOR_SCALARS {name}"), |_| Ok(()))?;
                    }
                    _ => {
                        // FIELD name n_arrays, then `name n_comp n_tuples type` + values per array.
                        c.expect_word("the FIELD name")?;
                        let k = c.count("the FIELD array count")?;
                        for _ in 0..k {
                            let (name, _) = c.expect_word("a FIELD array name")?;
                            let ncomp = c.count("the component count")?;
                            let nt = c.count("the tuple count")?;
                            let (ty, tp) = c.expect_word("the data type")?;
                            if is_point && nt != n {
                                return Err(c.err(tp, format!("FIELD array {name} has {nt} tuples, POINT_DATA has {n}")));
                            }
                            let vals = c.numbers(nt.saturating_mul(ncomp), ty, &format!("FIELD array {name}"), check)?;
                            keep(name.to_string(), ncomp, vals, &mut fields);
                        }
                    }
                }
            }
            "METADATA" => {
                // Information blocks end at an empty line.
                c.raw_line();
                while let Some(l) = c.raw_line() {
                    if l.iter().all(|b| b.is_ascii_whitespace()) {
                        break;
                    }
                }
            }
            _ => return Err(c.err(kp, format!("unexpected '{kw}': expected a section keyword (POINTS, CELLS, CELL_TYPES, POINT_DATA, ...)"))),
        }
    }

    let points = points.ok_or_else(|| c.err(bytes.len(), "no POINTS section"))?;
    let nv = points.len() / 3;
    let (tets, lines) = cells.ok_or_else(|| c.err(bytes.len(), "no CELLS section"))?;
    let (types, tline) = types.ok_or_else(|| c.err(bytes.len(), "no CELL_TYPES section"))?;
    if types.len() != tets.len() {
        return Err(Error::parse(
            file,
            tline,
            format!(
                "CELL_TYPES has {} entries for {} cells",
                types.len(),
                tets.len()
            ),
        ));
    }
    if let Some((i, &t)) = types.iter().enumerate().find(|(_, &t)| t != 10.0) {
        return Err(Error::parse(
            file,
            tline,
            format!(
                "cell {i} has VTK type {t} ({}); only tetrahedra (type 10) are supported",
                cell_type_name(t as i64)
            ),
        ));
    }
    for (i, t) in tets.iter().enumerate() {
        if let Some(&v) = t.iter().find(|&&v| v as usize >= nv) {
            return Err(Error::parse(
                file,
                lines[i],
                format!("cell {i}: vertex id {v} out of range 0..{nv}"),
            ));
        }
    }
    for (name, v) in &fields {
        if v.len() != nv {
            return Err(c.err(
                bytes.len(),
                format!(
                    "point-data array '{name}' has {} values for {nv} points",
                    v.len()
                ),
            ));
        }
    }
    let complex = build_complex(nv, tets, &lines, file)?;
    let positions = points.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    let name = if title.is_empty() {
        file.to_string()
    } else {
        title
    };
    Ok(MeshData {
        complex,
        positions: Some(positions),
        fields,
        name,
    })
}

/// Checks that a field name can be written in a VTK file (no whitespace).
pub(crate) fn check_name(name: &str) -> Result<()> {
    if name.is_empty()
        || name
            .chars()
            .any(|c| c.is_whitespace() || c == '"' || c == '<' || c == '&')
    {
        return Err(Error::Input(format!(
            "field name '{name}' cannot be written to a VTK file"
        )));
    }
    Ok(())
}

/// Formats a mesh as an ASCII legacy VTK file (version 4.2 layout). Missing domain
/// positions are written as the origin.
pub fn format_vtk(mesh: &MeshData) -> Result<String> {
    let cx = &mesh.complex;
    let n = cx.n_vertices();
    let mut s = String::with_capacity(n * 40 + cx.n_tets() * 24);
    let title: String = mesh.name.chars().filter(|c| *c != '\n').take(255).collect();
    let _ = write!(s, "# vtk DataFile Version 4.2\n{title}\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS {n} double\n");
    for v in 0..n {
        let p = mesh
            .positions
            .as_ref()
            .and_then(|p| p.get(v))
            .copied()
            .unwrap_or([0.0; 3]);
        let _ = writeln!(s, "{} {} {}", p[0], p[1], p[2]);
    }
    let _ = writeln!(s, "CELLS {} {}", cx.n_tets(), cx.n_tets() * 5);
    for t in cx.tets() {
        let _ = writeln!(s, "4 {} {} {} {}", t[0], t[1], t[2], t[3]);
    }
    let _ = writeln!(s, "CELL_TYPES {}", cx.n_tets());
    for _ in 0..cx.n_tets() {
        s.push_str("10\n");
    }
    if !mesh.fields.is_empty() {
        let _ = writeln!(s, "POINT_DATA {n}");
        for (name, vals) in &mesh.fields {
            check_name(name)?;
            if vals.len() != n || vals.iter().any(|x| !x.is_finite()) {
                return Err(Error::Input(format!(
                    "field '{name}' needs {n} finite values"
                )));
            }
            let _ = writeln!(s, "SCALARS {name} double 1\nLOOKUP_TABLE default");
            for x in vals {
                let _ = writeln!(s, "{x}");
            }
        }
    }
    Ok(s)
}

/// Writes a mesh as an ASCII legacy VTK file (atomically).
pub fn write_vtk(path: &Path, mesh: &MeshData) -> Result<()> {
    write_atomic(path, format_vtk(mesh)?.as_bytes())
}
