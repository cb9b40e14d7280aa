//! `classify MESH --out census.vtu` (issue 12, item 5): the two VTK files read back
//! with the project's grid reader and compared with `classify --json` on the same
//! mesh, parsed here: points and tetrahedra against the input, boundary vertices
//! computed here from the tetrahedra, class ids as SHA-256 of the signature text
//! computed here and against the catalogue file, and the CLI's conventions for
//! `--out`. The independent reader (meshio) is `python/tests/test_census_vtu.py`.

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

use reebcat::io::{annotations, format_vtu_grid, parse_vtu_grid, read_mesh, read_vtu_grid, DataArray, VtkType, VtuEncoding, VtuGrid};
use serde_json::Value;
use sha2::{Digest, Sha256};

const BIN: &str = env!("CARGO_BIN_EXE_reebcat");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn catalog() -> String {
    root().join("catalog/v2/catalogue.bin").display().to_string()
}

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(BIN).args(args).current_dir(root()).env_remove("REEBCAT_CATALOG").output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-census-vtu-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `classify --json` of the mesh with `map` arguments, parsed.
fn json_census(mesh: &Path, map: &[&str]) -> Value {
    let mut args = vec!["classify", s(mesh), "--catalog"];
    let cat = catalog();
    args.push(&cat);
    args.extend_from_slice(map);
    args.extend_from_slice(&["--json", "-q"]);
    let (code, out, err) = run(&args);
    assert!(code == 0 || code == 1, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

/// `classify --out DIR/census.vtu`, read back: (mesh grid, Jacobi grid, stdout).
fn vtu_census(mesh: &Path, map: &[&str], dir: &Path) -> (VtuGrid, VtuGrid, String) {
    let out = dir.join("census.vtu");
    let cat = catalog();
    let mut args = vec!["classify", s(mesh), "--catalog", &cat];
    args.extend_from_slice(map);
    args.extend_from_slice(&["--out", s(&out)]);
    let (code, stdout, err) = run(&args);
    assert!(code == 0 || code == 1, "{args:?}: {err}");
    let mesh = read_vtu_grid(&out).unwrap();
    let jacobi = read_vtu_grid(&dir.join("census.jacobi.vtu")).unwrap();
    (mesh, jacobi, stdout)
}

/// The strings of coded array `name` of `arrays`, through the annotations
/// `{name}=<string>` of the grid's field data (`None` for −1).
fn decoded(grid: &VtuGrid, arrays: &[DataArray], name: &str) -> Vec<Option<String>> {
    let table = grid.names(name, "grid").unwrap();
    let a = arrays.iter().find(|a| a.name == name).unwrap_or_else(|| panic!("no array {name}"));
    assert_eq!(a.ty, VtkType::Int32, "{name}");
    a.values.iter().map(|&c| (c >= 0.0).then(|| table[c as usize].clone())).collect()
}

fn ints(arrays: &[DataArray], name: &str) -> Vec<i64> {
    arrays.iter().find(|a| a.name == name).unwrap_or_else(|| panic!("no array {name}")).values.iter().map(|&x| x as i64).collect()
}

fn floats<'a>(arrays: &'a [DataArray], name: &str) -> &'a [f64] {
    &arrays.iter().find(|a| a.name == name).unwrap_or_else(|| panic!("no array {name}")).values
}

/// What the census file must say of one vertex or cell, from the JSON.
#[derive(Debug, PartialEq)]
struct Row {
    kind: Option<String>,
    item: i64,
    outcome: Option<String>,
    jacobi_type: Option<String>,
    entry: Option<String>,
    class: Option<String>,
}

fn class_of_signature(sig: &str) -> String {
    let h: String = Sha256::digest(sig.as_bytes()).iter().map(|b| format!("{b:02x}")).collect();
    format!("S-{}", &h[..16])
}

fn row_of_item(kind: &str, i: usize, it: &Value) -> Row {
    let o = &it["outcome"];
    Row {
        kind: Some(kind.into()),
        item: i as i64,
        outcome: Some(o["status"].as_str().unwrap().into()),
        jacobi_type: Some(it["jacobi_type"].as_str().unwrap().into()),
        entry: o["entry"].as_str().map(String::from),
        // Whatever meets the boundary: the class of its marked signature.
        class: it["boundary_signature"].as_str().or(it["signature"].as_str()).map(class_of_signature),
    }
}

fn rows(grid: &VtuGrid, arrays: &[DataArray]) -> Vec<Row> {
    let cols: Vec<_> = ["kind", "outcome", "jacobi_type", "entry", "class"].iter().map(|n| decoded(grid, arrays, n)).collect();
    let item = ints(arrays, "item");
    (0..item.len())
        .map(|i| Row {
            kind: cols[0][i].clone(),
            item: item[i],
            outcome: cols[1][i].clone(),
            jacobi_type: cols[2][i].clone(),
            entry: cols[3][i].clone(),
            class: cols[4][i].clone(),
        })
        .collect()
}

/// Boundary vertices, computed here: those of a triangle in only one tetrahedron.
fn boundary_vertices(tets: &[[u32; 4]]) -> BTreeSet<u32> {
    let mut faces: HashMap<[u32; 3], u32> = HashMap::new();
    for t in tets {
        let mut t = *t;
        t.sort_unstable();
        for skip in 0..4 {
            let f: Vec<u32> = (0..4).filter(|&i| i != skip).map(|i| t[i]).collect();
            *faces.entry([f[0], f[1], f[2]]).or_default() += 1;
        }
    }
    faces.into_iter().filter(|&(_, n)| n == 1).flat_map(|(f, _)| f).collect()
}

fn tet_set(tets: impl Iterator<Item = Vec<u32>>) -> BTreeSet<Vec<u32>> {
    tets.map(|mut t| {
        t.sort_unstable();
        t
    })
    .collect()
}

/// `lo ≤ x ≤ hi` for the two ends' values: a point on the segment between them.
fn between(x: f64, a: f64, b: f64) -> bool {
    a.min(b) <= x && x <= a.max(b)
}

/// Every check against the JSON census `js` of the mesh with tetrahedra `tets`.
fn check(js: &Value, mesh: &VtuGrid, jacobi: &VtuGrid, tets: &[[u32; 4]]) {
    let items = js["items"].as_array().unwrap();
    let n = mesh.points.len();
    // The mesh: the input's tetrahedra (orientation may be made coherent), VTK_TETRA.
    assert!(mesh.cells.iter().all(|(t, ids)| *t == 10 && ids.len() == 4));
    assert_eq!(tet_set(mesh.cells.iter().map(|c| c.1.clone())), tet_set(tets.iter().map(|t| t.to_vec())));
    // Per vertex: boundary from the tetrahedra, census vertices from the JSON.
    let boundary = boundary_vertices(tets);
    let mut want: Vec<Row> = (0..n as u32)
        .map(|v| Row {
            kind: Some(if boundary.contains(&v) { "boundary" } else { "interior" }.into()),
            item: -1,
            outcome: None,
            jacobi_type: None,
            entry: None,
            class: None,
        })
        .collect();
    let of = |kinds: &'static [&'static str]| move |it: &&Value| kinds.iter().any(|k| it["kind"] == *k);
    let is_vertex = of(&["vertex", "vertex_boundary", "boundary_vertex"]);
    let is_edge = of(&["edge", "edge_boundary", "boundary_edge"]);
    let is_crossing = of(&["crossing", "crossing_boundary", "boundary_crossing"]);
    for (i, it) in items.iter().enumerate().filter(|(_, it)| is_vertex(it)) {
        let v = it["simplex"][0].as_u64().unwrap() as usize;
        // A census vertex is of ∂M iff its kind says so.
        assert_eq!(boundary.contains(&(v as u32)), it["kind"] == "boundary_vertex", "vertex {v}");
        want[v] = row_of_item("vertex", i, it);
    }
    assert_eq!(rows(mesh, &mesh.point_data), want);
    // The Jacobi file: lines are the JSON's edges in order, through `vertex`.
    let vertex = ints(&jacobi.point_data, "vertex");
    let (f, g) = (floats(&mesh.point_data, "f"), floats(&mesh.point_data, "g"));
    let (jf, jg) = (floats(&jacobi.point_data, "f"), floats(&jacobi.point_data, "g"));
    let edges: Vec<(usize, &Value)> = items.iter().enumerate().filter(|(_, it)| is_edge(it)).collect();
    let crossings: Vec<(usize, &Value)> = items.iter().enumerate().filter(|(_, it)| is_crossing(it)).collect();
    assert_eq!(jacobi.cells.len(), edges.len() + 2 * crossings.len());
    let mut want = Vec::new();
    let (ks, ms) = (ints(&jacobi.cell_data, "k"), ints(&jacobi.cell_data, "m"));
    for (c, (i, it)) in edges.iter().enumerate() {
        let (ty, ids) = &jacobi.cells[c];
        assert_eq!(*ty, 3, "a VTK line");
        let ends: Vec<u64> = ids.iter().map(|&p| vertex[p as usize] as u64).collect();
        let simplex: Vec<u64> = it["simplex"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap()).collect();
        assert_eq!(ends, simplex, "cell {c}");
        for &p in ids {
            let v = vertex[p as usize] as usize;
            assert_eq!(jacobi.points[p as usize], mesh.points[v]);
            assert_eq!((jf[p as usize], jg[p as usize]), (f[v], g[v]));
        }
        assert_eq!((ks[c], ms[c]), (it["params"][0].as_i64().unwrap(), -1));
        want.push(row_of_item("edge", *i, it));
    }
    for (x, (i, it)) in crossings.iter().enumerate() {
        let sx: Vec<usize> = it["simplex"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
        for side in 0..2 {
            let c = edges.len() + 2 * x + side;
            let (ty, ids) = &jacobi.cells[c];
            assert_eq!((*ty, ids.len()), (1, 1), "a VTK vertex");
            let p = ids[0] as usize;
            assert_eq!(vertex[p], -1, "a crossing point is no mesh vertex");
            // On its edge: between the ends, in the domain and in the range.
            let (a, b) = (sx[2 * side], sx[2 * side + 1]);
            for d in 0..3 {
                assert!(between(jacobi.points[p][d], mesh.points[a][d], mesh.points[b][d]), "cell {c}");
            }
            assert!(between(jf[p], f[a], f[b]) && between(jg[p], g[a], g[b]), "cell {c}");
            let params = it["params"].as_array().unwrap();
            assert_eq!((ks[c], ms[c]), (params[0].as_i64().unwrap(), params[1].as_i64().unwrap()));
            want.push(row_of_item("crossing", *i, it));
        }
    }
    assert_eq!(rows(jacobi, &jacobi.cell_data), want);
    // The tables: the census's distinct strings, sorted, the same in both files.
    let distinct = |f: &dyn Fn(&Value) -> Option<String>| -> Vec<String> {
        items.iter().filter_map(f).collect::<BTreeSet<_>>().into_iter().collect()
    };
    let tables = [
        ("entry", distinct(&|it| it["outcome"]["entry"].as_str().map(String::from))),
        ("class", distinct(&|it| it["boundary_signature"].as_str().or(it["signature"].as_str()).map(class_of_signature))),
        ("jacobi_type", distinct(&|it| it["jacobi_type"].as_str().map(String::from))),
    ];
    for (name, want) in tables {
        assert_eq!(mesh.names(name, "mesh").unwrap(), want, "{name}");
        assert_eq!(jacobi.names(name, "jacobi").unwrap(), want, "{name}");
    }
    assert_eq!(mesh.names("kind", "m").unwrap(), ["interior", "vertex", "boundary"]);
    assert_eq!(jacobi.names("kind", "j").unwrap(), ["edge", "crossing"]);
}

/// The catalogue's class of every entry, from the JSON file.
fn catalogue_classes() -> HashMap<String, String> {
    let cat: Value = serde_json::from_str(&std::fs::read_to_string(root().join("catalog/v2/catalogue.json")).unwrap()).unwrap();
    cat["entries"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["id"].as_str().unwrap().to_string(), e["class"].as_str().unwrap().to_string()))
        .collect()
}

/// The grid survives every encoding of the writer exactly.
fn round_trips(grid: &VtuGrid) {
    for enc in [VtuEncoding::Ascii, VtuEncoding::Base64, VtuEncoding::Base64Zlib, VtuEncoding::AppendedRaw, VtuEncoding::AppendedZlib] {
        let bytes = format_vtu_grid(grid, enc).unwrap();
        assert_eq!(&parse_vtu_grid(&bytes, "x.vtu").unwrap(), grid, "{enc:?}");
    }
}

#[test]
fn a_box_census_reads_back_as_the_json_says() {
    let d = temp_dir("box");
    let mesh = d.join("box.vtu");
    let (code, _, err) = run(&["mesh", "generate", "grid", "--dims", "4,3,3", "--map", "float", "--seed", "2", "--out", s(&mesh)]);
    assert_eq!(code, 0, "{err}");
    let map = ["--fields", "f,g"];
    let js = json_census(&mesh, &map);
    let (grid, jacobi, stdout) = vtu_census(&mesh, &map, &d);
    let input = read_mesh(&mesh).unwrap();
    assert_eq!(Some(&grid.points), input.positions.as_ref());
    for name in ["f", "g"] {
        assert_eq!(floats(&grid.point_data, name), input.field(name).unwrap(), "{name}");
    }
    check(&js, &grid, &jacobi, input.complex.tets());
    let items = js["items"].as_array().unwrap();
    for kind in ["vertex", "edge", "crossing"] {
        assert!(items.iter().any(|it| it["kind"] == kind), "the box has a {kind}");
    }
    assert!(items.iter().any(|it| it["outcome"]["status"] == "uncatalogued"));
    // Found entries' classes are the catalogue's.
    let classes = catalogue_classes();
    let class_col = decoded(&jacobi, &jacobi.cell_data, "class");
    let entry_col = decoded(&jacobi, &jacobi.cell_data, "entry");
    let mut found = 0;
    for (e, c) in entry_col.iter().zip(&class_col) {
        if let Some(e) = e {
            assert_eq!(Some(&classes[e]), c.as_ref(), "{e}");
            found += 1;
        }
    }
    assert!(found > 0);
    // The note of each file written, in the table's output.
    assert!(stdout.contains(&format!("wrote {}", s(&d.join("census.vtu")))), "{stdout}");
    assert!(stdout.contains(&format!("wrote {}", s(&d.join("census.jacobi.vtu")))), "{stdout}");
    round_trips(&grid);
    round_trips(&jacobi);
}

#[test]
fn a_closed_census_reads_back_and_classifies_again_to_the_same_census() {
    let d = temp_dir("closed");
    let mesh = root().join("fixtures/meshes/T3.tet");
    let map = ["--random-map", "1"];
    let js = json_census(&mesh, &map);
    let (grid, jacobi, _) = vtu_census(&mesh, &map, &d);
    // The .tet file, parsed here: header line, then one tetrahedron per line.
    let text = std::fs::read_to_string(&mesh).unwrap();
    let mut lines = text.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let nv: usize = lines.next().unwrap().split_whitespace().next().unwrap().parse().unwrap();
    let tets: Vec<[u32; 4]> = lines
        .map(|l| {
            let v: Vec<u32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2], v[3]]
        })
        .collect();
    assert_eq!(grid.points, vec![[0.0; 3]; nv], "a .tet mesh has no positions: the origin");
    check(&js, &grid, &jacobi, &tets);
    let items = js["items"].as_array().unwrap();
    assert!(items.iter().any(|it| it["kind"] == "crossing"), "T3's census has crossings");
    // The map written is the map classified: the census of census.vtu is the same.
    let again = json_census(&d.join("census.vtu"), &["--fields", "f,g"]);
    assert_eq!(again["items"], js["items"]);
    // And the mesh reader reads it: the coded arrays are fields too.
    let m = read_mesh(&d.join("census.vtu")).unwrap();
    assert_eq!(m.field("kind").unwrap().len(), nv);
}

#[test]
fn out_must_name_a_vtu_file_and_nothing_is_left_behind() {
    let d = temp_dir("errors");
    let mesh = root().join("fixtures/meshes/T3.tet");
    let m = s(&mesh);
    let (code, out, err) = run(&["classify", m, "--random-map", "1", "--out", "-"]);
    assert_eq!(code, 2);
    assert!(out.is_empty() && err.contains("--out -: the census for ParaView is two files"), "{err}");
    let json = d.join("c.json");
    let (code, _, err) = run(&["classify", m, "--random-map", "1", "--out", s(&json)]);
    assert_eq!(code, 2);
    assert!(err.contains(&format!("--out {}: classify writes .vtu files", s(&json))), "{err}");
    // A folder where the Jacobi file goes: refused before either file is written.
    std::fs::create_dir(d.join("c.jacobi.vtu")).unwrap();
    let (code, _, err) = run(&["classify", m, "--random-map", "1", "--out", s(&d.join("c.vtu")), "--catalog", &catalog()]);
    assert_eq!(code, 2);
    assert!(err.contains("c.jacobi.vtu: is a directory"), "{err}");
    let left: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, ["c.jacobi.vtu"], "no file and no temporary file written");
}

#[test]
fn notes_go_to_stderr_with_json_and_away_with_q() {
    let d = temp_dir("notes");
    let mesh = root().join("fixtures/meshes/T3.tet");
    let out = d.join("x.vtu");
    let cat = catalog();
    let base = ["classify", s(&mesh), "--random-map", "1", "--catalog", &cat, "--out", s(&out)];
    let (code, stdout, err) = run(&[&base[..], &["--json"]].concat());
    assert_eq!(code, 0, "{err}");
    serde_json::from_str::<Value>(&stdout).expect("standard output is the JSON census");
    assert!(err.contains(&format!("wrote {}", s(&d.join("x.jacobi.vtu")))), "{err}");
    let (_, stdout, err) = run(&[&base[..], &["-q"]].concat());
    assert!(!stdout.contains("wrote") && !err.contains("wrote"), "{stdout}{err}");
    assert!(out.exists() && d.join("x.jacobi.vtu").exists());
}

#[test]
fn the_grid_writer_refuses_values_its_types_cannot_hold() {
    let grid = |a: DataArray| VtuGrid { points: vec![[0.0; 3]; 2], cells: vec![(3, vec![0, 1])], point_data: vec![a], ..VtuGrid::default() };
    let e = format_vtu_grid(&grid(DataArray::scalars("k", VtkType::Int32, vec![0.0, 0.5])), VtuEncoding::Ascii).unwrap_err();
    assert!(e.to_string().contains("point-data array 'k': value 1 (0.5) is not a Int32 value"), "{e}");
    let e = format_vtu_grid(&grid(DataArray::scalars("b", VtkType::UInt8, vec![256.0, 0.0])), VtuEncoding::Ascii).unwrap_err();
    assert!(e.to_string().contains("value 0 (256)"), "{e}");
    let e = format_vtu_grid(&grid(DataArray::scalars("s", VtkType::Float32, vec![0.1, 0.0])), VtuEncoding::Ascii).unwrap_err();
    assert!(e.to_string().contains("is not a Float32 value"), "{e}");
    let e = format_vtu_grid(&grid(DataArray::int32("short", &[1])), VtuEncoding::Ascii).unwrap_err();
    assert!(e.to_string().contains("1 tuples, expected 2"), "{e}");
    let mut g = grid(DataArray::int32("k", &[1, 2]));
    g.cells.push((1, vec![2]));
    assert!(format_vtu_grid(&g, VtuEncoding::Ascii).unwrap_err().to_string().contains("cell 1 uses point 2"));
    // Float32 values that are f32s, and every integer type at its ends, round trip.
    let mut g = grid(DataArray::scalars("s", VtkType::Float32, vec![f64::from(0.1f32), -3.5]));
    for (ty, lo, hi) in [
        (VtkType::Int8, -128.0, 127.0),
        (VtkType::UInt16, 0.0, 65535.0),
        (VtkType::Int32, -2147483648.0, 2147483647.0),
        (VtkType::Int64, -(2f64.powi(63)), 2f64.powi(53)),
    ] {
        g.point_data.push(DataArray::scalars(ty.name(), ty, vec![lo, hi]));
    }
    g.field_data.extend(annotations("k", &["a".into(), "é(2,b3)".into(), "S-0f".into()]));
    round_trips(&g);
    assert_eq!(g.names("k", "g").unwrap(), ["a", "é(2,b3)", "S-0f"]);
    // A name VTK cannot hold in an array name is refused by the writer.
    let mut bad = grid(DataArray::int32("k", &[0, 1]));
    bad.field_data.extend(annotations("k", &["a b".into()]));
    let e = format_vtu_grid(&bad, VtuEncoding::AppendedZlib).unwrap_err().to_string();
    assert!(e.contains("'k=a b' cannot be written"), "{e}");
    // An array larger than one compressed block (32 KiB) is split into several,
    // each inflated on its own, and reads back.
    let big: Vec<f64> = (0..20_000).map(|i| f64::from(i * 7919 % 100_003)).collect();
    let mut g = grid(DataArray::int32("k", &[0, 1]));
    g.field_data.push(DataArray::scalars("big", VtkType::Float64, big));
    let bytes = format_vtu_grid(&g, VtuEncoding::AppendedZlib).unwrap();
    let blocks = u64::from_le_bytes(appended(&bytes, "big")[..8].try_into().unwrap());
    assert_eq!(blocks, 5, "160,000 bytes in blocks of 32,768");
    round_trips(&g);
}

#[test]
fn grid_reader_errors_name_the_file_line_and_array() {
    let good = String::from_utf8(
        format_vtu_grid(
            &VtuGrid {
                points: vec![[0.0; 3]; 2],
                cells: vec![(3, vec![0, 1]), (1, vec![1])],
                cell_data: vec![DataArray::int32("kind", &[0, 1])],
                field_data: vec![legacy_table("kind_names", &["edge", "crossing"])],
                ..VtuGrid::default()
            },
            VtuEncoding::Ascii,
        )
        .unwrap(),
    )
    .unwrap();
    let g = parse_vtu_grid(good.as_bytes(), "j.vtu").unwrap();
    assert_eq!(g.cells, [(3, vec![0, 1]), (1, vec![1])]);
    let e = parse_vtu_grid(good.replace(" NumberOfTuples=\"14\"", "").as_bytes(), "j.vtu").unwrap_err().to_string();
    assert!(e.starts_with("j.vtu:5:") && e.contains("without a valid NumberOfTuples"), "{e}");
    let e = parse_vtu_grid(good.replace("0 1 \n</DataArray>\n</CellData>", "0 \n</DataArray>\n</CellData>").as_bytes(), "j.vtu").unwrap_err().to_string();
    assert!(e.contains("DataArray 'kind': 1 values, expected 2"), "{e}");
    let offsets = "Name=\"offsets\" NumberOfComponents=\"1\" format=\"ascii\">\n2 3";
    assert!(good.contains(offsets));
    let e = parse_vtu_grid(good.replace(offsets, &offsets.replace("2 3", "2 2")).as_bytes(), "j.vtu").unwrap_err().to_string();
    assert!(e.contains("offsets: cell 1 ends at 2, not after the previous cell's end 2"), "{e}");
    // The table of a file of an earlier version still names the codes.
    assert_eq!(g.names("kind", "j.vtu").unwrap(), ["edge", "crossing"]);
    assert_eq!(g.names("missing", "j.vtu").unwrap(), Vec::<String>::new());
    let mut bad = g.clone();
    bad.field_data[0].values.pop();
    let e = bad.names("kind", "j.vtu").unwrap_err().to_string();
    assert!(e.contains("does not end with a 0 byte"), "{e}");
    // Annotations must code 0, 1, … once each, one Int32 each.
    let mut two = g.clone();
    two.field_data = vec![DataArray::int32("kind=edge", &[0]), DataArray::int32("kind=crossing", &[0])];
    let e = two.names("kind", "j.vtu").unwrap_err().to_string();
    assert!(e.contains("j.vtu: the annotations of 'kind': 'kind=edge' holds code 0; the 2 codes must be 0 to 1 once each"), "{e}");
    two.field_data[1] = DataArray::scalars("kind=crossing", VtkType::Float64, vec![1.0]);
    let e = two.names("kind", "j.vtu").unwrap_err().to_string();
    assert!(e.contains("'kind=crossing' must hold one non-negative Int32 code"), "{e}");
    // The mesh reader still refuses cells other than tetrahedra.
    let e = reebcat::io::parse_vtu(good.as_bytes(), "j.vtu").unwrap_err().to_string();
    assert!(e.contains("cell 0 has VTK type 3 (line); only tetrahedra (type 10) are supported"), "{e}");
}

/// A string table as files of earlier versions wrote it: UInt8 bytes, each string
/// followed by a 0.
fn legacy_table(name: &str, strings: &[&str]) -> DataArray {
    DataArray::scalars(name, VtkType::UInt8, strings.iter().flat_map(|s| s.bytes().chain([0]).map(f64::from)).collect())
}

/// The raw appended bytes of array `name` of a document written with an
/// appended encoding, from its `offset` (read here, not by the crate's reader).
fn appended<'a>(doc: &'a [u8], name: &str) -> &'a [u8] {
    let text = String::from_utf8_lossy(doc);
    let at = text.find(&format!("Name=\"{name}\"")).unwrap();
    let off: usize = text[at..].split("offset=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap();
    let start = doc.windows(2).position(|w| w == b"\n_").unwrap() + 2;
    &doc[start + off..]
}
