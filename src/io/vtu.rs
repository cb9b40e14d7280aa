//! VTK XML unstructured grids (`.vtu`) of tetrahedra (VTK cell type 10).
//!
//! Read: `DataArray`s in `format="ascii"`, `format="binary"` (base64, with a
//! `UInt32` or `UInt64` block header as `header_type` says, optionally zlib
//! compressed when `compressor="vtkZLibDataCompressor"`) and `format="appended"`
//! (raw `AppendedData` after the `_` marker), little- or big-endian
//! (`byte_order`). Point-data arrays become fields (component `k` of a
//! multi-component array `v` is the field `v[k]`); cell data is ignored.
//! Write: ASCII, base64, base64 + zlib, or appended raw.
//!
//! The XML is read by a small scanner that knows only what VTK writes (elements,
//! attributes, comments, processing instructions): enough for `.vtu` files, and
//! every error names the line of the tag (and the byte offset for binary data).
//! Complexity: linear in the file size, plus [`crate::mesh::Complex::new`].

use std::fmt::Write as _;
use std::io::{Read, Write as _};
use std::path::Path;

use base64::Engine as _;

use super::tokens::parse_finite;
use super::vtk::{cell_type_name, check_name};
use super::{build_complex, write_atomic, MeshData};
use crate::error::{Error, Result};

/// How [`format_vtu`] encodes data arrays.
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

struct Doc<'a> {
    b: &'a [u8],
    file: &'a str,
    elems: Vec<Elem>,
    /// Start of the raw appended data (just after `_`), if any.
    appended: Option<usize>,
}

impl Doc<'_> {
    fn line_at(&self, pos: usize) -> usize {
        super::line_at(self.b, pos)
    }
    fn err(&self, pos: usize, msg: impl Into<String>) -> Error {
        Error::parse(self.file, self.line_at(pos), msg)
    }
    fn attr<'s>(&'s self, e: usize, name: &str) -> Option<&'s str> {
        self.elems[e]
            .attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }
    fn children<'s>(&'s self, e: usize, name: &'s str) -> impl Iterator<Item = usize> + 's {
        (0..self.elems.len())
            .filter(move |&i| self.elems[i].parent == Some(e) && self.elems[i].name == name)
    }
    fn child(&self, e: usize, name: &str) -> Result<usize> {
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
struct Layout {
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

/// Parses the bytes of a `.vtu` file; `file` names it in errors.
pub fn parse_vtu(bytes: &[u8], file: &str) -> Result<MeshData> {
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
    let nv = count("NumberOfPoints")?;
    let nc = count("NumberOfCells")?;

    let read = |e: usize, n_tuples: usize, finite: bool| -> Result<(String, usize, Vec<f64>)> {
        read_array(&doc, e, lay, n_tuples, finite)
    };
    let points_el = doc.child(doc.child(piece, "Points")?, "DataArray")?;
    let (_, pc, points) = read(points_el, nv, true)?;
    if pc != 3 {
        return Err(doc.err(
            doc.elems[points_el].at,
            format!("Points have {pc} components, expected 3"),
        ));
    }
    let cells_el = doc.child(piece, "Cells")?;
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
    let (_, _, types) = read(ty_el, nc, false)?;
    if let Some((i, &t)) = types.iter().enumerate().find(|(_, &t)| t != 10.0) {
        return Err(doc.err(
            doc.elems[ty_el].at,
            format!(
                "cell {i} has VTK type {t} ({}); only tetrahedra (type 10) are supported",
                cell_type_name(t as i64)
            ),
        ));
    }
    let (_, _, offsets) = read(off_el, nc, false)?;
    let (_, _, conn) = read(conn_el, nc.saturating_mul(4), false)?;
    let conn_line = doc.line_at(doc.elems[conn_el].at);
    let mut tets = Vec::with_capacity(nc);
    let mut prev = 0usize;
    for (i, &of) in offsets.iter().enumerate() {
        // Compared as f64: an offset that is not an integer (NaN, 4.5 in a float
        // array) is never prev + 4, and `as usize` would truncate it to one that is.
        if of != (prev + 4) as f64 {
            return Err(doc.err(
                doc.elems[off_el].at,
                format!("offsets: cell {i} has {} vertices; a tetrahedron has 4", of - prev as f64),
            ));
        }
        let o = prev + 4;
        let t = [conn[prev], conn[prev + 1], conn[prev + 2], conn[prev + 3]];
        if let Some(&v) = t.iter().find(|&&v| !is_index(v, nv)) {
            return Err(Error::parse(
                file,
                conn_line,
                if v.fract() == 0.0 {
                    format!("connectivity: cell {i}: vertex id {v} out of range 0..{nv}")
                } else {
                    format!("connectivity: cell {i}: vertex id {v} is not an integer")
                },
            ));
        }
        tets.push(t.map(|v| v as u32));
        prev = o;
    }
    let mut fields = Vec::new();
    if let Some(pd) = doc.children(piece, "PointData").next() {
        for e in doc.children(pd, "DataArray") {
            let (name, ncomp, vals) = read(e, nv, true)?;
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
    }
    let lines = vec![conn_line; tets.len()];
    let complex = build_complex(nv, tets, &lines, file)?;
    let positions = points.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    Ok(MeshData {
        complex,
        positions: Some(positions),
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
fn read_array(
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

/// Little-endian bytes of a sequence of values of one VTK type.
enum Payload<'a> {
    F64(&'a [f64]),
    I64(Vec<i64>),
    U8(Vec<u8>),
}

impl Payload<'_> {
    fn ty(&self) -> &'static str {
        match self {
            Payload::F64(_) => "Float64",
            Payload::I64(_) => "Int64",
            Payload::U8(_) => "UInt8",
        }
    }
    fn bytes(&self) -> Vec<u8> {
        match self {
            Payload::F64(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Payload::I64(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Payload::U8(v) => v.clone(),
        }
    }
    fn ascii(&self) -> String {
        let mut s = String::new();
        let mut push = |t: String, i: usize| {
            s.push_str(&t);
            s.push(if i % 12 == 11 { '\n' } else { ' ' });
        };
        match self {
            Payload::F64(v) => v
                .iter()
                .enumerate()
                .for_each(|(i, x)| push(x.to_string(), i)),
            Payload::I64(v) => v
                .iter()
                .enumerate()
                .for_each(|(i, x)| push(x.to_string(), i)),
            Payload::U8(v) => v
                .iter()
                .enumerate()
                .for_each(|(i, x)| push(x.to_string(), i)),
        }
        s
    }
}

/// Formats a mesh as a `.vtu` document with every field as point data.
/// Missing domain positions are written as the origin.
pub fn format_vtu(mesh: &MeshData, enc: VtuEncoding) -> Result<Vec<u8>> {
    let cx = &mesh.complex;
    let n = cx.n_vertices();
    let pts: Vec<f64> = (0..n)
        .flat_map(|v| {
            mesh.positions
                .as_ref()
                .and_then(|p| p.get(v))
                .copied()
                .unwrap_or([0.0; 3])
        })
        .collect();
    for (name, vals) in &mesh.fields {
        check_name(name)?;
        if vals.len() != n || vals.iter().any(|x| !x.is_finite()) {
            return Err(Error::Input(format!(
                "field '{name}' needs {n} finite values"
            )));
        }
    }
    let conn: Vec<i64> = cx.tets().iter().flat_map(|t| t.map(i64::from)).collect();
    let offs: Vec<i64> = (1..=cx.n_tets() as i64).map(|i| 4 * i).collect();
    let types = vec![10u8; cx.n_tets()];
    let mut appended: Vec<u8> = Vec::new();
    let mut array = |s: &mut String, name: &str, ncomp: usize, p: Payload| {
        let _ = write!(
            s,
            "<DataArray type=\"{}\" Name=\"{name}\" NumberOfComponents=\"{ncomp}\"",
            p.ty()
        );
        let bytes = p.bytes();
        let b64 = base64::engine::general_purpose::STANDARD;
        match enc {
            VtuEncoding::Ascii => {
                let _ = write!(s, " format=\"ascii\">\n{}\n</DataArray>\n", p.ascii());
            }
            VtuEncoding::Base64 => {
                let mut block = (bytes.len() as u64).to_le_bytes().to_vec();
                block.extend_from_slice(&bytes);
                let _ = write!(
                    s,
                    " format=\"binary\">\n{}\n</DataArray>\n",
                    b64.encode(&block)
                );
            }
            VtuEncoding::Base64Zlib => {
                let mut z =
                    flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
                // Writing to a Vec cannot fail.
                let _ = z.write_all(&bytes);
                let comp = z.finish().unwrap_or_default();
                let nb: u64 = if bytes.is_empty() { 0 } else { 1 };
                let header: Vec<u8> = [
                    nb,
                    bytes.len() as u64,
                    bytes.len() as u64,
                    comp.len() as u64,
                ][..3 + nb as usize]
                    .iter()
                    .flat_map(|x| x.to_le_bytes())
                    .collect();
                let body = if nb == 0 {
                    String::new()
                } else {
                    b64.encode(&comp)
                };
                let _ = write!(
                    s,
                    " format=\"binary\">\n{}{}\n</DataArray>\n",
                    b64.encode(&header),
                    body
                );
            }
            VtuEncoding::AppendedRaw => {
                let _ = writeln!(s, " format=\"appended\" offset=\"{}\"/>", appended.len());
                appended.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
                appended.extend_from_slice(&bytes);
            }
        }
    };
    let mut s = String::new();
    let comp = if enc == VtuEncoding::Base64Zlib {
        " compressor=\"vtkZLibDataCompressor\""
    } else {
        ""
    };
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(s, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"{comp}>");
    let _ = writeln!(
        s,
        "<UnstructuredGrid>\n<Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{}\">",
        cx.n_tets()
    );
    if !mesh.fields.is_empty() {
        s.push_str("<PointData>\n");
        for (name, vals) in &mesh.fields {
            array(&mut s, name, 1, Payload::F64(vals));
        }
        s.push_str("</PointData>\n");
    }
    s.push_str("<Points>\n");
    array(&mut s, "Points", 3, Payload::F64(&pts));
    s.push_str("</Points>\n<Cells>\n");
    array(&mut s, "connectivity", 1, Payload::I64(conn));
    array(&mut s, "offsets", 1, Payload::I64(offs));
    array(&mut s, "types", 1, Payload::U8(types));
    s.push_str("</Cells>\n</Piece>\n</UnstructuredGrid>\n");
    let mut out = s.into_bytes();
    if enc == VtuEncoding::AppendedRaw {
        out.extend_from_slice(b"<AppendedData encoding=\"raw\">\n_");
        out.extend_from_slice(&appended);
        out.extend_from_slice(b"\n</AppendedData>\n");
    }
    out.extend_from_slice(b"</VTKFile>\n");
    Ok(out)
}

/// Writes a mesh as `.vtu` (atomically).
pub fn write_vtu(path: &Path, mesh: &MeshData, enc: VtuEncoding) -> Result<()> {
    write_atomic(path, &format_vtu(mesh, enc)?)
}
