//! A census ([`crate::classify`]) as two VTK XML unstructured grids a ParaView or
//! TTK user can open (`reebcat classify MESH --out census.vtu`; the arrays and codes
//! are in docs/CATALOG.md, "classify --out FILE.vtu"):
//!
//! * the mesh (`census.vtu`): its points and tetrahedra, and per vertex the map
//!   (`f`, `g`) and what the census says of it (`kind`, `item`, `outcome`,
//!   `jacobi_type`, `entry`, `class`);
//! * the Jacobi set (`census.jacobi.vtu`, [`jacobi_path`]), the role TTK's
//!   JacobiSet output plays: one line cell per Jacobi edge of the census and, per
//!   crossing, one vertex cell on each of its two edges, with the same arrays as
//!   cell data.
//!
//! A crossing is one point of the range but two points of the mesh, one on each
//! edge, over the crossing point of the two edge images: two vertex cells, first
//! the one on the crossing's first edge. Their positions are rounded (`f64`
//! arithmetic on the images); nothing the census decides depends on them.
//!
//! Strings are coded: each coded array holds an index into the names its
//! field-data annotations give (`<name>=<string>` holding the index, see
//! [`crate::io::annotations`]), −1 for none. The names of entries, classes and
//! Jacobi types are the sorted distinct strings of the whole census, the same in
//! both files.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::catalog::build::class_id_of_text;
use crate::catalog::Kind;
use crate::classify::{Census, Item, Outcome};
use crate::error::{Error, Result};
use crate::io::{annotations, format_vtu_grid, write_atomic_all, DataArray, VtkType, VtuEncoding, VtuGrid};
use crate::map::BivariateMap;
use crate::mesh::Complex;

/// `kind` of a mesh vertex: interior, and no census item (see `kind_names`).
pub const VERTEX_INTERIOR: i32 = 0;
/// `kind` of a mesh vertex that is a census item (a singular vertex, interior or
/// of `∂M`).
pub const VERTEX_ITEM: i32 = 1;
/// `kind` of a boundary vertex that is no census item (all its central edges regular).
pub const VERTEX_BOUNDARY: i32 = 2;
/// The mesh file's `kind_names`, indexed by the codes above.
pub const VERTEX_KINDS: [&str; 3] = ["interior", "vertex", "boundary"];

/// `kind` of a Jacobi-file cell: a Jacobi edge (a VTK line).
pub const CELL_EDGE: i32 = 0;
/// `kind` of a Jacobi-file cell: one of a crossing's two points (a VTK vertex).
pub const CELL_CROSSING: i32 = 1;
/// The Jacobi file's `kind_names`.
pub const CELL_KINDS: [&str; 2] = ["edge", "crossing"];

/// `outcome` codes: the index of [`Outcome::name`] here (`outcome_names`).
pub const OUTCOMES: [&str; 6] = ["found", "known_class", "new", "missing", "unchecked", "uncatalogued"];

/// VTK cell types used.
const VTK_VERTEX: u8 = 1;
const VTK_LINE: u8 = 3;
const VTK_TETRA: u8 = 10;

/// The two grids of a census.
#[derive(Clone, Debug, PartialEq)]
pub struct CensusGrids {
    /// The mesh with per-vertex arrays.
    pub mesh: VtuGrid,
    /// Jacobi edges and crossings with per-cell arrays.
    pub jacobi: VtuGrid,
}

/// Where the Jacobi file of `out` goes: `census.vtu` → `census.jacobi.vtu` (the
/// extension kept as given).
pub fn jacobi_path(out: &Path) -> PathBuf {
    let ext = out.extension().and_then(|e| e.to_str()).unwrap_or("vtu");
    let stem = out.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    out.with_file_name(format!("{stem}.jacobi.{ext}"))
}

/// Sorted distinct strings, and the index of each.
struct Table(Vec<String>);

impl Table {
    fn new<'a>(strings: impl Iterator<Item = &'a str>) -> Table {
        Table(strings.collect::<BTreeSet<_>>().into_iter().map(str::to_string).collect())
    }
    fn code(&self, s: Option<&str>) -> i32 {
        s.and_then(|s| self.0.binary_search_by(|t| t.as_str().cmp(s)).ok()).map_or(-1, |i| i as i32)
    }
}

/// The coded strings of one item.
struct Codes {
    outcome: i32,
    jacobi_type: i32,
    entry: i32,
    class: i32,
}

/// The tables of a census and the codes of its items.
struct Tables {
    jacobi_types: Table,
    entries: Table,
    classes: Table,
}

/// The entry id of a found item.
fn entry_of(it: &Item) -> Option<&str> {
    match &it.outcome {
        Outcome::Found(id) => Some(id),
        _ => None,
    }
}

/// The class id of an item's signature (the catalogue's `class` of it, whatever the
/// outcome); none without a signature.
fn class_of(it: &Item) -> Option<String> {
    // Whatever meets ∂M is classed by its marked signature, as the boundary
    // kinds' entries record it; the rest by the canonical signature.
    match &it.boundary_signature {
        Some(marked) => Some(class_id_of_text(marked)),
        None => (!it.signature.is_empty()).then(|| class_id_of_text(&it.signature)),
    }
}

impl Tables {
    fn new(census: &Census) -> Tables {
        let classes: Vec<String> = census.items.iter().filter_map(class_of).collect();
        Tables {
            jacobi_types: Table::new(census.items.iter().map(|it| it.jacobi_type.as_str())),
            entries: Table::new(census.items.iter().filter_map(entry_of)),
            classes: Table::new(classes.iter().map(String::as_str)),
        }
    }

    fn codes(&self, it: &Item) -> Codes {
        Codes {
            outcome: OUTCOMES.iter().position(|&o| o == it.outcome.name()).map_or(-1, |i| i as i32),
            jacobi_type: self.jacobi_types.code(Some(&it.jacobi_type)),
            entry: self.entries.code(entry_of(it)),
            class: self.classes.code(class_of(it).as_deref()),
        }
    }

    /// The field data of a file whose `kind` codes are named by `kinds`.
    fn field_data(&self, kinds: &[&str]) -> Vec<DataArray> {
        let own = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        [
            annotations("kind", &own(kinds)),
            annotations("outcome", &own(&OUTCOMES)),
            annotations("jacobi_type", &self.jacobi_types.0),
            annotations("entry", &self.entries.0),
            annotations("class", &self.classes.0),
        ]
        .concat()
    }
}

/// Per-element coded arrays, filled element by element.
struct Columns {
    kind: Vec<i32>,
    item: Vec<i32>,
    outcome: Vec<i32>,
    jacobi_type: Vec<i32>,
    entry: Vec<i32>,
    class: Vec<i32>,
}

impl Columns {
    fn new(n: usize, kind: i32) -> Columns {
        Columns {
            kind: vec![kind; n],
            item: vec![-1; n],
            outcome: vec![-1; n],
            jacobi_type: vec![-1; n],
            entry: vec![-1; n],
            class: vec![-1; n],
        }
    }
    fn set(&mut self, at: usize, kind: i32, item: usize, c: &Codes) {
        self.kind[at] = kind;
        self.item[at] = item as i32;
        self.outcome[at] = c.outcome;
        self.jacobi_type[at] = c.jacobi_type;
        self.entry[at] = c.entry;
        self.class[at] = c.class;
    }
    fn arrays(&self) -> Vec<DataArray> {
        [
            ("kind", &self.kind),
            ("item", &self.item),
            ("outcome", &self.outcome),
            ("jacobi_type", &self.jacobi_type),
            ("entry", &self.entry),
            ("class", &self.class),
        ]
        .into_iter()
        .map(|(n, v)| DataArray::int32(n, v))
        .collect()
    }
}

/// Where on segment `a`–`b` of the range the segment `c`–`d` crosses it, as the
/// parameter in `[0, 1]` (`0.5` when the rounded images are parallel: a crossing
/// of symbolically perturbed images).
fn crossing_parameter(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let cross = |u: [f64; 2], v: [f64; 2]| u[0] * v[1] - u[1] * v[0];
    let sub = |u: [f64; 2], v: [f64; 2]| [u[0] - v[0], u[1] - v[1]];
    let s = cross(sub(c, a), sub(d, c)) / cross(sub(b, a), sub(d, c));
    if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.5
    }
}

/// The two grids of `census`, the census of `(cx, map)`; `positions` are the
/// mesh's points (the origin for all when the format has none, as `mesh convert`
/// writes them).
pub fn census_grids(cx: &Complex, positions: Option<&[[f64; 3]]>, map: &BivariateMap, census: &Census) -> Result<CensusGrids> {
    let n = cx.n_vertices();
    if map.len() != n || positions.is_some_and(|p| p.len() != n) {
        return Err(Error::Input(format!(
            "census export: {n} vertices, but {} map values and {} positions",
            map.len(),
            positions.map_or(n, <[_]>::len)
        )));
    }
    let pos = |v: u32| positions.map_or([0.0; 3], |p| p[v as usize]);
    let val = |v: u32| map.value(v);
    let tables = Tables::new(census);
    let bad_item = |it: &Item| Error::Internal(format!("census item '{}' has vertices {:?}", it.simplex, it.vertices));

    let mut vertex = Columns::new(n, VERTEX_INTERIOR);
    for v in (0..n as u32).filter(|&v| cx.is_boundary_vertex(v)) {
        vertex.kind[v as usize] = VERTEX_BOUNDARY;
    }
    // Jacobi file: line cells first (census order), then the crossings' vertex cells.
    let mut points: Vec<u32> = Vec::new();
    let mut point_of = vec![u32::MAX; n];
    let mut mesh_point = |v: u32, points: &mut Vec<u32>| -> u32 {
        if point_of[v as usize] == u32::MAX {
            point_of[v as usize] = points.len() as u32;
            points.push(v);
        }
        point_of[v as usize]
    };
    let mut lines: Vec<(usize, [u32; 2])> = Vec::new();
    let mut crossings: Vec<(usize, [u32; 4])> = Vec::new();
    for (i, it) in census.items.iter().enumerate() {
        let c = tables.codes(it);
        match (it.kind, it.vertices.as_slice()) {
            // Every kind by its simplex: a vertex (interior, reaching ∂M, or of ∂M), an
            // edge (a Jacobi line, interior or of ∂M), a crossing.
            (Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex, &[v]) if (v as usize) < n => {
                vertex.set(v as usize, VERTEX_ITEM, i, &c)
            }
            (Kind::Edge | Kind::EdgeBoundary | Kind::BoundaryEdge, &[a, b]) if a.max(b) < n as u32 => {
                lines.push((i, [mesh_point(a, &mut points), mesh_point(b, &mut points)]));
            }
            (Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing, &[a, b, p, q])
                if a.max(b).max(p).max(q) < n as u32 =>
            {
                crossings.push((i, [a, b, p, q]))
            }
            _ => return Err(bad_item(it)),
        }
    }
    let mut jpos: Vec<[f64; 3]> = points.iter().map(|&v| pos(v)).collect();
    let mut jval: Vec<[f64; 2]> = points.iter().map(|&v| val(v)).collect();
    let mut jvertex: Vec<i32> = points.iter().map(|&v| v as i32).collect();
    let mut cells: Vec<(u8, Vec<u32>)> = lines.iter().map(|(_, l)| (VTK_LINE, l.to_vec())).collect();
    let mut cell = Columns::new(lines.len() + 2 * crossings.len(), CELL_EDGE);
    for (at, (i, _)) in lines.iter().enumerate() {
        cell.set(at, CELL_EDGE, *i, &tables.codes(&census.items[*i]));
    }
    for (x, (i, [a, b, p, q])) in crossings.iter().enumerate() {
        let c = tables.codes(&census.items[*i]);
        for (side, ([u, w], [y, z])) in [([*a, *b], [*p, *q]), ([*p, *q], [*a, *b])].into_iter().enumerate() {
            let s = crossing_parameter(val(u), val(w), val(y), val(z));
            let lerp = |x: f64, y: f64| x + s * (y - x);
            let (pu, pw, fu, fw) = (pos(u), pos(w), val(u), val(w));
            jpos.push([lerp(pu[0], pw[0]), lerp(pu[1], pw[1]), lerp(pu[2], pw[2])]);
            jval.push([lerp(fu[0], fw[0]), lerp(fu[1], fw[1])]);
            jvertex.push(-1);
            cells.push((VTK_VERTEX, vec![jpos.len() as u32 - 1]));
            cell.set(lines.len() + 2 * x + side, CELL_CROSSING, *i, &c);
        }
    }
    // Edge type k, and m for crossings (the census's params, k ≤ m); −1 where none.
    let param = |it: &Item, j: usize| it.params.get(j).map_or(-1, |&p| p as i32);
    let item_of = |at: usize| &census.items[cell.item[at] as usize];
    let ks: Vec<i32> = (0..cells.len()).map(|at| param(item_of(at), 0)).collect();
    let ms: Vec<i32> = (0..cells.len()).map(|at| if cell.kind[at] == CELL_CROSSING { param(item_of(at), 1) } else { -1 }).collect();

    let fg = |vals: &[[f64; 2]]| -> Vec<DataArray> {
        ["f", "g"]
            .into_iter()
            .enumerate()
            .map(|(j, name)| DataArray::scalars(name, VtkType::Float64, vals.iter().map(|v| v[j]).collect()))
            .collect()
    };
    let mesh = VtuGrid {
        points: (0..n as u32).map(pos).collect(),
        cells: cx.tets().iter().map(|t| (VTK_TETRA, t.to_vec())).collect(),
        point_data: fg(map.values()).into_iter().chain(vertex.arrays()).collect(),
        cell_data: Vec::new(),
        field_data: tables.field_data(&VERTEX_KINDS),
    };
    let mut cell_data = cell.arrays();
    cell_data.push(DataArray::int32("k", &ks));
    cell_data.push(DataArray::int32("m", &ms));
    let mut point_data = vec![DataArray::int32("vertex", &jvertex)];
    point_data.extend(fg(&jval));
    let jacobi = VtuGrid { points: jpos, cells, point_data, cell_data, field_data: tables.field_data(&CELL_KINDS) };
    Ok(CensusGrids { mesh, jacobi })
}

/// Writes the grids as `.vtu` files (binary appended, zlib compressed) to `out` and
/// [`jacobi_path`]`(out)`,
/// atomically and together ([`write_atomic_all`]): both are formatted and both
/// temporary files written before either target is replaced, so a refused
/// target, a full disk or a signal never leaves one file of this run beside one of
/// an earlier run (issue 27, item 4). Returns the two paths.
pub fn write_census_vtu(out: &Path, grids: &CensusGrids) -> Result<[PathBuf; 2]> {
    let paths = [out.to_path_buf(), jacobi_path(out)];
    let bytes = [
        format_vtu_grid(&grids.mesh, VtuEncoding::AppendedZlib)?,
        format_vtu_grid(&grids.jacobi, VtuEncoding::AppendedZlib)?,
    ];
    write_atomic_all(&[(&paths[0], &bytes[0]), (&paths[1], &bytes[1])])?;
    Ok(paths)
}
