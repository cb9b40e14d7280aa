//! Reading VTK XML unstructured grids (`.vtu`): meshes of tetrahedra (VTK cell type
//! 10) here, grids of any cells with cell and field data in [`super::vtu_grid`],
//! which also holds the writers, through the scanner and array reader below.
//!
//! Read: `DataArray`s in `format="ascii"`, `format="binary"` (base64, with a
//! `UInt32` or `UInt64` block header as `header_type` says, optionally zlib
//! compressed when `compressor="vtkZLibDataCompressor"`) and `format="appended"`
//! (raw `AppendedData` after the `_` marker), little- or big-endian
//! (`byte_order`). Point-data arrays become fields (component `k` of a
//! multi-component array `v` is the field `v[k]`); cell data is ignored.
//! Write ([`super::vtu_grid`]): ASCII, base64, base64 + zlib, appended raw, or
//! appended zlib (what the commands write).
//!
//! The XML is read by a small scanner that knows only what VTK writes (elements,
//! attributes, comments, processing instructions): enough for `.vtu` files, and
//! every error names the line of the tag (and the byte offset for binary data).
//! Complexity: linear in the file size, plus [`crate::mesh::Complex::new`].

use std::io::Read;
use std::path::Path;

use base64::Engine as _;

use super::tokens::parse_finite;
use super::vtk::cell_type_name;
use super::{build_complex, MeshData};
use crate::error::{Error, Result};

/// How [`super::format_vtu`] and [`super::format_vtu_grid`] encode data arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VtuEncoding {
    /// `format="ascii"`.
    Ascii,
    /// `format="binary"`: base64 with a `UInt64` byte-count header.
    Base64,
    /// `format="binary"` with `compressor="vtkZLibDataCompressor"`.
    Base64Zlib,
    /// `format="appended"` into a raw `AppendedData` section.
    AppendedRaw,
    /// `format="appended"` into a raw `AppendedData` section, each array zlib
    /// compressed in blocks (`compressor="vtkZLibDataCompressor"`): what VTK and
    /// ParaView write by default, and what every reebcat command writes — the
    /// smallest file that VTK, ParaView and meshio all read.
    AppendedZlib,
}

/// Reads a `.vtu` file.
pub fn read_vtu(path: &Path) -> Result<MeshData> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse_vtu(&bytes, &file)
}

#[derive(Debug)]
struct Elem {
    name: String,
    attrs: Vec<(String, String)>,
    /// Byte offset of the `<` of the start tag.
    at: usize,
    /// Byte range of the text content (up to the first child or the end tag).
    content: (usize, usize),
    parent: Option<usize>,
}

pub(super) struct Doc<'a> {
    b: &'a [u8],
    file: &'a str,
    elems: Vec<Elem>,
    /// Start of the raw appended data (just after `_`), if any.
    appended: Option<usize>,
}

impl Doc<'_> {
    pub(super) fn line_at(&self, pos: usize) -> usize {
        super::line_at(self.b, pos)
    }
    pub(super) fn err(&self, pos: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.file, self.line_at(pos), msg)
    }
    pub(super) fn attr<'s>(&'s self, e: usize, name: &str) -> Option<&'s str> {
        self.elems[e]
            .attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
    pub(super) fn children<'s>(&'s self, e: usize, name: &'s str) -> impl Iterator<Item = usize> + 's {
        (0..self.elems.len())
            .filter(move |&i| self.elems[i].parent == Some(e) && self.elems[i].name == name)
    }
    /// Where element `e` starts (for errors).
    pub(super) fn at(&self, e: usize) -> usize {
        self.elems[e].at
    }
    pub(super) fn child(&self, e: usize, name: &str) -> Result<usize> {
        self.children(e, name).next().ok_or_else(|| {
            self.err(
                self.elems[e].at,
                format!("<{}> has no <{name}> element", self.elems[e].name),
            )
        })
    }
}

fn find(b: &[u8], from: usize, pat: &[u8]) -> Option<usize> {
    if from > b.len() {
        return None;
    }
    b[from..]
        .windows(pat.len())
        .position(|w| w == pat)
        .map(|p| p + from)
}

fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// Scans the XML into a flat element list; stops at raw appended data.
fn scan<'a>(b: &'a [u8], file: &'a str) -> Result<Doc<'a>> {
    let mut doc = Doc {
        b,
        file,
        elems: Vec::new(),
        appended: None,
    };
    let mut stack: Vec<usize> = Vec::new();
    let mut pos = 0;
    while let Some(lt) = find(b, pos, b"<") {
        let close_content = |doc: &mut Doc, stack: &Vec<usize>| {
            if let Some(&top) = stack.last() {
                if doc.elems[top].content.1 == usize::MAX {
                    doc.elems[top].content.1 = lt;
                }
            }
        };
        if b[lt..].starts_with(b"<?") {
            pos = find(b, lt, b"?>").ok_or_else(|| doc.err(lt, "unterminated <? ... ?>"))? + 2;
            continue;
        }
        if b[lt..].starts_with(b"<!--") {
            pos = find(b, lt, b"-->").ok_or_else(|| doc.err(lt, "unterminated comment"))? + 3;
            continue;
        }
        if b[lt..].starts_with(b"<!") {
            pos = find(b, lt, b">").ok_or_else(|| doc.err(lt, "unterminated <! ... >"))? + 1;
            continue;
        }
        close_content(&mut doc, &stack);
        let gt = find(b, lt, b">").ok_or_else(|| doc.err(lt, "unterminated tag"))?;
        let inner = std::str::from_utf8(&b[lt + 1..gt])
            .map_err(|_| doc.err(lt, "tag is not valid UTF-8"))?;
        if let Some(name) = inner.strip_prefix('/') {
            let name = name.trim();
            let top = stack
                .pop()
                .ok_or_else(|| doc.err(lt, format!("</{name}> closes nothing")))?;
            if doc.elems[top].name != name {
                return Err(doc.err(
                    lt,
                    format!(
                        "</{name}> closes <{}> (opened on line {})",
                        doc.elems[top].name,
                        doc.line_at(doc.elems[top].at)
                    ),
                ));
            }
            pos = gt + 1;
            continue;
        }
        let self_closing = inner.ends_with('/');
        let inner = inner.strip_suffix('/').unwrap_or(inner);
        let name_end = inner
            .find(|c: char| c.is_whitespace())
            .unwrap_or(inner.len());
        let name = inner[..name_end].to_string();
        if name.is_empty() {
            return Err(doc.err(lt, "a tag without a name"));
        }
        let mut attrs = Vec::new();
        let mut rest = inner[name_end..].trim_start();
        while !rest.is_empty() {
            let eq = rest.find('=').ok_or_else(|| {
                doc.err(
                    lt,
                    format!("<{name}>: attribute without a value near '{rest}'"),
                )
            })?;
            let key = rest[..eq].trim().to_string();
            let after = rest[eq + 1..].trim_start();
            let q = after
                .chars()
                .next()
                .filter(|c| *c == '"' || *c == '\'')
                .ok_or_else(|| doc.err(lt, format!("<{name}>: attribute {key} is not quoted")))?;
            let end = after[1..].find(q).ok_or_else(|| {
                doc.err(
                    lt,
                    format!("<{name}>: attribute {key} has no closing quote"),
                )
            })?;
            attrs.push((key, unescape(&after[1..1 + end])));
            rest = after[end + 2..].trim_start();
        }
        let id = doc.elems.len();
        doc.elems.push(Elem {
            name: name.clone(),
            attrs,
            at: lt,
            content: (gt + 1, usize::MAX),
            parent: stack.last().copied(),
        });
        pos = gt + 1;
        if self_closing {
            doc.elems[id].content.1 = gt + 1;
            continue;
        }
        stack.push(id);
        if name == "AppendedData" {
            let enc = doc.attr(id, "encoding").unwrap_or("raw").to_string();
            if enc != "raw" {
                return Err(doc.err(
                    lt,
                    format!("AppendedData encoding '{enc}' is not supported (only raw)"),
                ));
            }
            let us = find(b, pos, b"_")
                .ok_or_else(|| doc.err(lt, "AppendedData without the '_' marker"))?;
            if !b[pos..us].iter().all(|c| c.is_ascii_whitespace()) {
                return Err(doc.err(lt, "AppendedData must start with '_'"));
            }
            doc.appended = Some(us + 1);
            doc.elems[id].content.1 = b.len();
            return Ok(doc);
        }
    }
    if let Some(&top) = stack.last() {
        return Err(doc.err(
            doc.elems[top].at,
            format!("<{}> is never closed", doc.elems[top].name),
        ));
    }
    Ok(doc)
}

/// Decodes base64 text that may be several padded streams one after another (VTK
/// encodes a compressed array's header and its blocks separately).
fn base64_concat(text: &[u8]) -> std::result::Result<Vec<u8>, String> {
    let clean: Vec<u8> = text
        .iter()
        .copied()
        .filter(|c| !c.is_ascii_whitespace())
        .collect();
    let mut out = Vec::with_capacity(clean.len() / 4 * 3);
    let mut start = 0;
    let mut i = 0;
    while i < clean.len() {
        if clean[i] == b'=' {
            while i < clean.len() && clean[i] == b'=' {
                i += 1;
            }
            base64::engine::general_purpose::STANDARD
                .decode_vec(&clean[start..i], &mut out)
                .map_err(|e| format!("bad base64 data: {e}"))?;
            start = i;
        } else {
            i += 1;
        }
    }
    if start < clean.len() {
        base64::engine::general_purpose::STANDARD
            .decode_vec(&clean[start..], &mut out)
            .map_err(|e| format!("bad base64 data: {e}"))?;
    }
    Ok(out)
}

/// How binary numbers are laid out.
#[derive(Clone, Copy)]
pub(super) struct Layout {
    big_endian: bool,
    header64: bool,
    zlib: bool,
}

fn uint(b: &[u8], big: bool) -> u64 {
    let mut a = [0u8; 8];
    if big {
        a[8 - b.len()..].copy_from_slice(b);
        u64::from_be_bytes(a)
    } else {
        a[..b.len()].copy_from_slice(b);
        u64::from_le_bytes(a)
    }
}

fn type_size(ty: &str) -> Option<usize> {
    Some(match ty {
        "Int8" | "UInt8" => 1,
        "Int16" | "UInt16" => 2,
        "Int32" | "UInt32" | "Float32" => 4,
        "Int64" | "UInt64" | "Float64" => 8,
        _ => return None,
    })
}

fn decode_value(b: &[u8], ty: &str, big: bool) -> f64 {
    let u = uint(b, big);
    match ty {
        "Int8" => u as u8 as i8 as f64,
        "UInt8" => u as u8 as f64,
        "Int16" => u as u16 as i16 as f64,
        "UInt16" => u as u16 as f64,
        "Int32" => u as u32 as i32 as f64,
        "UInt32" => u as u32 as f64,
        "Float32" => f32::from_bits(u as u32) as f64,
        "Float64" => f64::from_bits(u),
        "Int64" => u as i64 as f64,
        _ => u as f64,
    }
}

/// Unpacks one binary array (`header + data`) starting at `data[0]`. Returns the
/// payload bytes. `base` is the file offset of `data[0]` for messages (`None` when
/// the bytes came from base64). `expected` is the payload size the array's declared
/// tuple count and type require: a header claiming anything else is refused before
/// a byte is inflated, so a small file cannot make the reader inflate a gigabyte
/// only to find the size wrong.
fn unpack(data: &[u8], lay: Layout, expected: usize) -> std::result::Result<Vec<u8>, String> {
    let hs = if lay.header64 { 8 } else { 4 };
    let word = |i: usize| -> std::result::Result<u64, String> {
        data.get(i * hs..(i + 1) * hs)
            .map(|w| uint(w, lay.big_endian))
            .ok_or_else(|| format!("truncated block header ({} bytes)", data.len()))
    };
    if !lay.zlib {
        let n = word(0)? as usize;
        return data
            .get(hs..hs.saturating_add(n))
            .map(<[u8]>::to_vec)
            .ok_or_else(|| {
                format!(
                    "header promises {n} bytes, only {} follow",
                    data.len().saturating_sub(hs)
                )
            });
    }
    let nb = word(0)? as usize;
    let block = word(1)? as usize;
    let last = word(2)? as usize;
    if nb > data.len() {
        return Err(format!(
            "header promises {nb} compressed blocks, more than the data can hold"
        ));
    }
    let total = match nb {
        0 => Some(0),
        _ => (nb - 1).checked_mul(block).and_then(|t| t.checked_add(if last != 0 { last } else { block })),
    };
    if total != Some(expected) {
        return Err(format!(
            "the block header declares {} uncompressed bytes, the array needs {expected}",
            total.map_or("more than 2^64".to_string(), |t| t.to_string())
        ));
    }
    let mut sizes = Vec::with_capacity(nb);
    for i in 0..nb {
        sizes.push(word(3 + i)? as usize);
    }
    let mut at = (3 + nb) * hs;
    let mut out = Vec::new();
    for (i, &cs) in sizes.iter().enumerate() {
        let chunk = data
            .get(at..at.saturating_add(cs))
            .ok_or_else(|| format!("compressed block {i} ({cs} bytes) runs past the data"))?;
        let want = if i + 1 == nb && last != 0 {
            last
        } else {
            block
        };
        let before = out.len();
        flate2::read::ZlibDecoder::new(chunk)
            .take((want as u64).saturating_add(1))
            .read_to_end(&mut out)
            .map_err(|e| format!("compressed block {i}: {e}"))?;
        if out.len() - before != want {
            return Err(format!(
                "compressed block {i} inflates to {} bytes, the header says {want}",
                out.len() - before
            ));
        }
        at += cs;
    }
    Ok(out)
}

/// What every reader of a `.vtu` document needs first: the layout of binary data,
/// the one `<Piece>` and its counts, and the points.
pub(super) struct Opened<'a> {
    pub(super) doc: Doc<'a>,
    pub(super) lay: Layout,
    pub(super) grid: usize,
    pub(super) piece: usize,
    pub(super) n_points: usize,
    pub(super) n_cells: usize,
    pub(super) points: Vec<[f64; 3]>,
}

/// Scans `bytes` and reads the header, the piece's counts and its points.
pub(super) fn open<'a>(bytes: &'a [u8], file: &'a str) -> Result<Opened<'a>> {
    let doc = scan(bytes, file)?;
    let root = doc
        .elems
        .iter()
        .position(|e| e.parent.is_none())
        .ok_or_else(|| doc.err(0, "no XML element"))?;
    if doc.elems[root].name != "VTKFile" {
        return Err(doc.err(
            doc.elems[root].at,
            format!("expected <VTKFile>, found <{}>", doc.elems[root].name),
        ));
    }
    let ty = doc.attr(root, "type").unwrap_or("");
    if ty != "UnstructuredGrid" {
        return Err(doc.err(
            doc.elems[root].at,
            format!("VTKFile type '{ty}' is not supported: only UnstructuredGrid"),
        ));
    }
    let lay = Layout {
        big_endian: match doc.attr(root, "byte_order").unwrap_or("LittleEndian") {
            "LittleEndian" => false,
            "BigEndian" => true,
            o => return Err(doc.err(doc.elems[root].at, format!("unknown byte_order '{o}'"))),
        },
        header64: match doc.attr(root, "header_type").unwrap_or("UInt32") {
            "UInt32" => false,
            "UInt64" => true,
            o => {
                return Err(doc.err(
                    doc.elems[root].at,
                    format!("header_type '{o}' is not supported (UInt32 or UInt64)"),
                ))
            }
        },
        zlib: match doc.attr(root, "compressor") {
            None | Some("") => false,
            Some("vtkZLibDataCompressor") => true,
            Some(o) => {
                return Err(doc.err(
                    doc.elems[root].at,
                    format!("compressor '{o}' is not supported (only vtkZLibDataCompressor)"),
                ))
            }
        },
    };
    let grid = doc.child(root, "UnstructuredGrid")?;
    let mut pieces = doc.children(grid, "Piece");
    let piece = pieces
        .next()
        .ok_or_else(|| doc.err(doc.elems[grid].at, "<UnstructuredGrid> has no <Piece>"))?;
    if let Some(p2) = pieces.next() {
        return Err(doc.err(
            doc.elems[p2].at,
            "files with several <Piece>s are not supported",
        ));
    }
    drop(pieces);
    let count = |name: &str| -> Result<usize> {
        let v = doc
            .attr(piece, name)
            .ok_or_else(|| doc.err(doc.elems[piece].at, format!("<Piece> has no {name}")))?;
        v.trim().parse::<usize>().map_err(|_| {
            doc.err(
                doc.elems[piece].at,
                format!("<Piece> {name}='{v}' is not a count"),
            )
        })
    };
    let n_points = count("NumberOfPoints")?;
    let n_cells = count("NumberOfCells")?;
    let points_el = doc.child(doc.child(piece, "Points")?, "DataArray")?;
    let (_, pc, points) = read_array(&doc, points_el, lay, n_points, true)?;
    if pc != 3 {
        return Err(doc.err(
            doc.elems[points_el].at,
            format!("Points have {pc} components, expected 3"),
        ));
    }
    let points = points.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    Ok(Opened { doc, lay, grid, piece, n_points, n_cells, points })
}

/// The cells of a piece: VTK type and point ids of each.
pub(super) struct Cells {
    pub(super) types: Vec<u8>,
    /// Cell `i`'s point ids are `connectivity[offsets[i - 1]..offsets[i]]`.
    pub(super) offsets: Vec<usize>,
    pub(super) connectivity: Vec<u32>,
    /// The line of the connectivity array (for errors about one cell).
    pub(super) line: usize,
}

/// Reads `<Cells>`. With `only_tets` (a mesh reader), any type but the tetrahedron
/// (10) is refused and every cell must have 4 points; otherwise each cell has at
/// least one point.
pub(super) fn read_cells(o: &Opened, only_tets: bool) -> Result<Cells> {
    let doc = &o.doc;
    let file = doc.file;
    let (nv, nc) = (o.n_points, o.n_cells);
    let cells_el = doc.child(o.piece, "Cells")?;
    let named = |n: &str| -> Result<usize> {
        doc.children(cells_el, "DataArray")
            .find(|&e| doc.attr(e, "Name") == Some(n))
            .ok_or_else(|| {
                doc.err(
                    doc.elems[cells_el].at,
                    format!("<Cells> has no DataArray named '{n}'"),
                )
            })
    };
    let (conn_el, off_el, ty_el) = (named("connectivity")?, named("offsets")?, named("types")?);
    let (_, _, types) = read_array(doc, ty_el, o.lay, nc, false)?;
    let bad_type = |i: usize, t: f64| match only_tets {
        true => (t != 10.0).then(|| {
            format!(
                "cell {i} has VTK type {t} ({}); only tetrahedra (type 10) are supported",
                cell_type_name(t as i64)
            )
        }),
        false => (t.fract() != 0.0 || !(0.0..=255.0).contains(&t))
            .then(|| format!("cell {i} has VTK type {t}, not a cell type")),
    };
    if let Some(m) = types.iter().enumerate().find_map(|(i, &t)| bad_type(i, t)) {
        return Err(doc.err(doc.elems[ty_el].at, m));
    }
    let (_, _, offsets) = read_array(doc, off_el, o.lay, nc, false)?;
    let mut ends = Vec::with_capacity(nc);
    let mut prev = 0usize;
    for (i, &of) in offsets.iter().enumerate() {
        // Compared as f64: an offset that is not an integer (NaN, 4.5 in a float
        // array) is never prev + 4, and `as usize` would truncate it to one that is.
        let bad = match only_tets {
            true => (of != (prev + 4) as f64)
                .then(|| format!("offsets: cell {i} has {} vertices; a tetrahedron has 4", of - prev as f64)),
            false => (!(of > prev as f64 && of.fract() == 0.0 && of <= u32::MAX as f64))
                .then(|| format!("offsets: cell {i} ends at {of}, not after the previous cell's end {prev}")),
        };
        if let Some(m) = bad {
            return Err(doc.err(doc.elems[off_el].at, m));
        }
        prev = of as usize;
        ends.push(prev);
    }
    let (_, _, conn) = read_array(doc, conn_el, o.lay, prev, false)?;
    let line = doc.line_at(doc.elems[conn_el].at);
    let mut start = 0;
    for (i, &end) in ends.iter().enumerate() {
        if let Some(&v) = conn[start..end].iter().find(|&&v| !is_index(v, nv)) {
            return Err(Error::parse(
                file,
                line,
                if v.fract() == 0.0 {
                    format!("connectivity: cell {i}: vertex id {v} out of range 0..{nv}")
                } else {
                    format!("connectivity: cell {i}: vertex id {v} is not an integer")
                },
            ));
        }
        start = end;
    }
    Ok(Cells {
        types: types.iter().map(|&t| t as u8).collect(),
        offsets: ends,
        connectivity: conn.iter().map(|&v| v as u32).collect(),
        line,
    })
}

/// The `DataArray`s of section `name` (`PointData`, `CellData`) of the piece, each
/// with `n_tuples` tuples: (name, components, values).
pub(super) fn read_section(o: &Opened, name: &str, n_tuples: usize) -> Result<Vec<(String, usize, Vec<f64>)>> {
    let mut out = Vec::new();
    if let Some(sec) = o.doc.children(o.piece, name).next() {
        for e in o.doc.children(sec, "DataArray") {
            out.push(read_array(&o.doc, e, o.lay, n_tuples, true)?);
        }
    }
    Ok(out)
}

/// Parses the bytes of a `.vtu` file; `file` names it in errors.
pub fn parse_vtu(bytes: &[u8], file: &str) -> Result<MeshData> {
    let o = open(bytes, file)?;
    let cells = read_cells(&o, true)?;
    let tets: Vec<[u32; 4]> = cells.connectivity.chunks_exact(4).map(|t| [t[0], t[1], t[2], t[3]]).collect();
    let mut fields = Vec::new();
    for (name, ncomp, vals) in read_section(&o, "PointData", o.n_points)? {
        if ncomp == 1 {
            fields.push((name, vals));
        } else {
            for k in 0..ncomp {
                fields.push((
                    format!("{name}[{k}]"),
                    vals.iter().skip(k).step_by(ncomp).copied().collect(),
                ));
            }
        }
    }
    let lines = vec![cells.line; tets.len()];
    let complex = build_complex(o.n_points, tets, &lines, file)?;
    Ok(MeshData {
        complex,
        positions: Some(o.points),
        fields,
        name: file.to_string(),
    })
}

/// An ASCII value of an integer-typed array: `nan` or `0.5` in a connectivity
/// array must not become vertex 0.
fn parse_integer(tok: &str, ty: &str) -> std::result::Result<f64, String> {
    tok.parse::<i128>()
        .map(|v| v as f64)
        .map_err(|_| format!("expected an integer ({ty}), found '{tok}'"))
}

/// Whether `v` is a vertex id in `0..n` (an integer that fits the `u32` ids:
/// NaN, fractions and ids that `as u32` would truncate are not).
fn is_index(v: f64, n: usize) -> bool {
    v >= 0.0 && v < n as f64 && v <= u32::MAX as f64 && v.fract() == 0.0
}

/// Reads one `DataArray` with `n_tuples` tuples: (name, components, values).
pub(super) fn read_array(
    doc: &Doc,
    e: usize,
    lay: Layout,
    n_tuples: usize,
    finite: bool,
) -> Result<(String, usize, Vec<f64>)> {
    let at = doc.elems[e].at;
    let name = doc.attr(e, "Name").unwrap_or("").to_string();
    let label = if name.is_empty() {
        "DataArray".to_string()
    } else {
        format!("DataArray '{name}'")
    };
    let ty = doc.attr(e, "type").unwrap_or("");
    let size = type_size(ty).ok_or_else(|| doc.err(at, format!("{label}: unknown type '{ty}'")))?;
    let ncomp = match doc.attr(e, "NumberOfComponents") {
        None => 1,
        Some(s) => s
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|&c| c > 0)
            .ok_or_else(|| doc.err(at, format!("{label}: bad NumberOfComponents '{s}'")))?,
    };
    let n = n_tuples
        .checked_mul(ncomp)
        .ok_or_else(|| doc.err(at, format!("{label}: too many values")))?;
    let check = |x: f64| -> std::result::Result<(), String> {
        if finite && !x.is_finite() {
            Err(format!(
                "{} is not allowed (only finite values)",
                if x.is_nan() {
                    "NaN"
                } else {
                    "an infinite value"
                }
            ))
        } else {
            Ok(())
        }
    };
    let format = doc.attr(e, "format").unwrap_or("ascii");
    let mut out = Vec::with_capacity(n.min(doc.b.len()));
    if format == "ascii" {
        let (s, t) = doc.elems[e].content;
        let text = std::str::from_utf8(&doc.b[s..t])
            .map_err(|_| doc.err(at, format!("{label}: text is not UTF-8")))?;
        let mut off = s;
        for tok in text.split_ascii_whitespace() {
            // Byte offset of the token, for its line number.
            let p = off
                + doc.b[off..]
                    .windows(tok.len())
                    .position(|w| w == tok.as_bytes())
                    .unwrap_or(0);
            off = p + tok.len();
            if out.len() == n {
                return Err(doc.err(p, format!("{label}: more than the {n} values expected")));
            }
            let x = if ty.contains("Int") {
                parse_integer(tok, ty)
            } else {
                parse_finite(tok).or_else(|m| tok.parse::<f64>().map_err(|_| m))
            }
            .map_err(|m| doc.err(p, format!("{label}, value {}: {m}", out.len())))?;
            check(x).map_err(|m| doc.err(p, format!("{label}, value {}: {m}", out.len())))?;
            out.push(x);
        }
        if out.len() != n {
            return Err(doc.err(at, format!("{label}: {} values, expected {n}", out.len())));
        }
        return Ok((name, ncomp, out));
    }
    let expected = n
        .checked_mul(size)
        .ok_or_else(|| doc.err(at, format!("{label}: too many values")))?;
    let (payload, base) = match format {
        "binary" => {
            let (s, t) = doc.elems[e].content;
            let raw =
                base64_concat(&doc.b[s..t]).map_err(|m| doc.err(at, format!("{label}: {m}")))?;
            (
                unpack(&raw, lay, expected).map_err(|m| {
                    doc.err(at, format!("{label} (base64 at byte offset {s}): {m}"))
                })?,
                None,
            )
        }
        "appended" => {
            let start = doc.appended.ok_or_else(|| {
                doc.err(
                    at,
                    format!("{label}: format appended but no raw <AppendedData>"),
                )
            })?;
            let off = doc
                .attr(e, "offset")
                .and_then(|o| o.trim().parse::<usize>().ok())
                .ok_or_else(|| {
                    doc.err(
                        at,
                        format!("{label}: appended array without a valid offset"),
                    )
                })?;
            let pos = start.saturating_add(off);
            let data = doc.b.get(pos..).ok_or_else(|| {
                doc.err(
                    at,
                    format!("{label}: offset {off} is past the end of the file"),
                )
            })?;
            (
                unpack(data, lay, expected).map_err(|m| {
                    doc.err(
                        at,
                        format!("{label} (appended data at byte offset {pos}): {m}"),
                    )
                })?,
                Some(pos),
            )
        }
        f => return Err(doc.err(at, format!("{label}: unknown format '{f}'"))),
    };
    if Some(payload.len()) != n.checked_mul(size) {
        return Err(doc.err(
            at,
            format!(
                "{label}: {} bytes of data, expected {n} values of {ty}",
                payload.len()
            ),
        ));
    }
    for (i, w) in payload.chunks_exact(size).enumerate() {
        let x = decode_value(w, ty, lay.big_endian);
        check(x).map_err(|m| {
            let where_ = match base {
                Some(b) => format!(
                    " at byte offset {}",
                    b + (if lay.header64 { 8 } else { 4 }) + i * size
                ),
                None => String::new(),
            };
            doc.err(at, format!("{label}, value {i}{where_}: {m}"))
        })?;
        out.push(x);
    }
    Ok((name, ncomp, out))
}
