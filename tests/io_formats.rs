//! Mesh file formats against an independent writer (meshio, see
//! `scripts/make-vtk-fixtures.py`), round trips through our writers, and one test
//! per kind of bad input.

use std::path::{Path, PathBuf};

use reebcat::io::{
    format_vtk, format_vtu, parse_vtk, parse_vtu, read_mesh, read_mesh_as, Format, MeshData,
    VtuEncoding,
};

fn fixture(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(p)
}

/// The thesis's example, read from the `.rsd` text by a reader independent of VTK.
fn reference() -> MeshData {
    read_mesh(&fixture("thesis_fig9_2.rsd")).unwrap()
}

fn sorted_tets(m: &MeshData) -> Vec<[u32; 4]> {
    let mut t: Vec<[u32; 4]> = m
        .complex
        .tets()
        .iter()
        .map(|t| {
            let mut s = *t;
            s.sort_unstable();
            s
        })
        .collect();
    t.sort_unstable();
    t
}

fn same_mesh(a: &MeshData, b: &MeshData) {
    assert_eq!(sorted_tets(a), sorted_tets(b));
    assert_eq!(a.positions, b.positions);
    for name in ["f", "g"] {
        assert_eq!(
            a.field(name).unwrap(),
            b.field(name).unwrap(),
            "field {name}"
        );
    }
}

#[test]
fn meshio_files_agree_with_the_thesis_example() {
    let r = reference();
    for f in [
        "cube_ascii.vtu",
        "cube_zlib.vtu",
        "cube_base64.vtu",
        "cube_ascii42.vtk",
        "cube_binary42.vtk",
    ] {
        let m = read_mesh(&fixture(&format!("vtk/{f}"))).unwrap_or_else(|e| panic!("{f}: {e}"));
        same_mesh(&r, &m);
        assert!(!m.complex.is_closed(), "{f}");
    }
}

#[test]
fn round_trips_through_our_writers() {
    let r = reference();
    let vtk = format_vtk(&r).unwrap();
    same_mesh(&r, &parse_vtk(vtk.as_bytes(), "x.vtk").unwrap());
    for enc in [
        VtuEncoding::Ascii,
        VtuEncoding::Base64,
        VtuEncoding::Base64Zlib,
        VtuEncoding::AppendedRaw,
        VtuEncoding::AppendedZlib,
    ] {
        let bytes = format_vtu(&r, enc).unwrap();
        same_mesh(
            &r,
            &parse_vtu(&bytes, "x.vtu").unwrap_or_else(|e| panic!("{enc:?}: {e}")),
        );
    }
}

#[test]
fn txt_needs_an_explicit_format() {
    let dir = std::env::temp_dir().join(format!("reebcat-io-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("fig.txt");
    std::fs::copy(fixture("thesis_fig9_2.rsd"), &p).unwrap();
    let e = read_mesh(&p).unwrap_err();
    assert!(e.to_string().contains("unknown mesh format '.txt'"), "{e}");
    let m = read_mesh_as(&p, Format::Rsd).unwrap();
    same_mesh(&reference(), &m);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A hand-made big-endian, UInt64-header, appended-raw file (no writer of ours
/// makes big-endian data), with the two fields as one 2-component array.
#[test]
fn big_endian_appended_uint64_header() {
    let r = reference();
    let n = 8usize;
    let mut app = Vec::new();
    let mut arr = |bytes: Vec<u8>| -> usize {
        let off = app.len();
        app.extend_from_slice(&(bytes.len() as u64).to_be_bytes());
        app.extend_from_slice(&bytes);
        off
    };
    let pos = r.positions.as_ref().unwrap();
    let p_off = arr(pos
        .iter()
        .flatten()
        .flat_map(|x| (*x as f32).to_be_bytes())
        .collect());
    let fg: Vec<u8> = (0..n)
        .flat_map(|v| [r.field("f").unwrap()[v], r.field("g").unwrap()[v]])
        .flat_map(|x| x.to_be_bytes())
        .collect();
    let fg_off = arr(fg);
    let c_off = arr(r
        .complex
        .tets()
        .iter()
        .flatten()
        .flat_map(|v| (*v as i32).to_be_bytes())
        .collect());
    let o_off = arr((1..=6u32).flat_map(|i| (4 * i).to_be_bytes()).collect());
    let t_off = arr(vec![10u8; 6]);
    let mut s = format!(
        "<?xml version=\"1.0\"?>\n<!-- hand-made -->\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"BigEndian\" header_type=\"UInt64\">\n\
<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"6\">\n\
<PointData><DataArray type=\"Float64\" Name=\"fg\" NumberOfComponents=\"2\" format=\"appended\" offset=\"{fg_off}\"/></PointData>\n\
<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{p_off}\"/></Points>\n\
<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"{c_off}\"/>\n\
<DataArray type=\"UInt32\" Name=\"offsets\" format=\"appended\" offset=\"{o_off}\"/>\n\
<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{t_off}\"/></Cells>\n\
</Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n   _"
    )
    .into_bytes();
    s.extend_from_slice(&app);
    s.extend_from_slice(b"\n</AppendedData></VTKFile>\n");
    let m = parse_vtu(&s, "be.vtu").unwrap();
    assert_eq!(m.field("fg[0]").unwrap(), r.field("f").unwrap());
    assert_eq!(m.field("fg[1]").unwrap(), r.field("g").unwrap());
    assert_eq!(sorted_tets(&m), sorted_tets(&r));
    assert_eq!(m.positions, r.positions);
}

#[test]
fn legacy_version5_offsets_connectivity_layout() {
    let r = reference();
    let mut s = String::from(
        "# vtk DataFile Version 5.1\nv5\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n",
    );
    for p in r.positions.as_ref().unwrap() {
        s += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    s += "CELLS 7 24\nOFFSETS vtktypeint64\n0 4 8 12 16 20 24\nCONNECTIVITY vtktypeint64\n";
    for t in r.complex.tets() {
        s += &format!("{} {} {} {}\n", t[0], t[1], t[2], t[3]);
    }
    s += "CELL_TYPES 6\n10 10 10 10 10 10\nCELL_DATA 6\nSCALARS c int 1\nLOOKUP_TABLE default\n0 1 2 3 4 5\n";
    s += "POINT_DATA 8\nFIELD FieldData 1\nfg 2 8 double\n";
    for v in 0..8 {
        s += &format!(
            "{} {}\n",
            r.field("f").unwrap()[v],
            r.field("g").unwrap()[v]
        );
    }
    let m = parse_vtk(s.as_bytes(), "v5.vtk").unwrap();
    assert_eq!(m.field("fg[0]").unwrap(), r.field("f").unwrap());
    assert_eq!(m.field("fg[1]").unwrap(), r.field("g").unwrap());
    assert_eq!(sorted_tets(&m), sorted_tets(&r));
    assert_eq!(m.fields.len(), 2, "cell data is dropped");
}

fn err_of(r: reebcat::Result<MeshData>) -> reebcat::Error {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

#[test]
fn non_tetra_cells_are_rejected_with_cell_and_type() {
    for f in ["hexahedron.vtu", "hexahedron.vtk"] {
        let e = err_of(read_mesh(&fixture(&format!("vtk/{f}"))));
        let s = e.to_string();
        assert!(s.contains("cell 0") && s.contains("hexahedron"), "{f}: {s}");
        assert_eq!(e.exit_code(), 2);
    }
}

#[test]
fn bad_legacy_inputs() {
    let good = std::fs::read_to_string(fixture("vtk/cube_ascii42.vtk")).unwrap();
    // NaN in a point-data field: the line of the value.
    let fline = good
        .lines()
        .position(|l| l.starts_with("9.0 1.0 4.0"))
        .unwrap()
        + 1;
    let e = err_of(parse_vtk(
        good.replacen("9.0 1.0 4.0", "9.0 nan 4.0", 1).as_bytes(),
        "b.vtk",
    ))
    .to_string();
    assert!(
        e.starts_with(&format!("b.vtk:{fline}:")) && e.contains("NaN") && e.contains("array f"),
        "{e}"
    );
    // Vertex id out of range.
    let e = err_of(parse_vtk(
        good.replacen("4\n0\n7\n1\n3\n", "4\n0\n9\n1\n3\n", 1)
            .as_bytes(),
        "b.vtk",
    ))
    .to_string();
    assert!(e.contains("vertex id 9 out of range 0..8"), "{e}");
    // A missing CELL_TYPES section.
    let cut = good.find("CELL_TYPES").unwrap();
    let e = err_of(parse_vtk(&good.as_bytes()[..cut], "b.vtk")).to_string();
    assert!(e.contains("no CELL_TYPES"), "{e}");
    // Truncated binary: the byte offset is named.
    let bin = std::fs::read(fixture("vtk/cube_binary42.vtk")).unwrap();
    let e = err_of(parse_vtk(&bin[..200], "b.vtk")).to_string();
    assert!(e.contains("byte offset"), "{e}");
    // Another dataset type.
    let e = err_of(parse_vtk(
        good.replace("UNSTRUCTURED_GRID", "POLYDATA").as_bytes(),
        "b.vtk",
    ))
    .to_string();
    assert_eq!(
        e,
        "b.vtk:4: dataset type POLYDATA is not supported: only UNSTRUCTURED_GRID (of tetrahedra)"
    );
}

#[test]
fn bad_xml_inputs() {
    let good = std::fs::read_to_string(fixture("vtk/cube_ascii.vtu")).unwrap();
    // A missing field is an error when it is asked for, listing what there is.
    let m = parse_vtu(good.as_bytes(), "c.vtu").unwrap();
    let e = m.field("h").unwrap_err().to_string();
    assert!(
        e.contains("no point-data field 'h'") && e.contains("f, g"),
        "{e}"
    );
    // Infinity in a field, on its line.
    let i = good.find("Name=\"g\"").unwrap();
    let j = i + good[i..].find('\n').unwrap() + 1;
    let line = good[..j].lines().count() + 1;
    let tok_end = j + good[j..].find(|c: char| c.is_whitespace()).unwrap();
    let bad = format!("{}inf{}", &good[..j], &good[tok_end..]);
    let e = err_of(parse_vtu(bad.as_bytes(), "c.vtu")).to_string();
    assert!(
        e.starts_with(&format!("c.vtu:{line}:")) && e.contains("'g'") && e.contains("infinite"),
        "{e}"
    );
    // Unclosed element.
    let e = err_of(parse_vtu(good.replace("</Cells>", "").as_bytes(), "c.vtu")).to_string();
    assert!(e.contains("closes <Cells>"), "{e}");
    // Corrupt compressed data.
    let z = std::fs::read_to_string(fixture("vtk/cube_zlib.vtu")).unwrap();
    let e = err_of(parse_vtu(z.replacen("eJxj", "eJxk", 1).as_bytes(), "z.vtu")).to_string();
    assert!(
        e.starts_with("z.vtu:") && e.contains("compressed block 0"),
        "{e}"
    );
    // Vertex id out of range.
    let r = reference();
    let mut bytes = format_vtu(&r, VtuEncoding::Ascii).unwrap();
    let s = String::from_utf8(bytes.clone()).unwrap();
    let k = s.find("Name=\"connectivity\"").unwrap();
    let k = k + s[k..].find('>').unwrap() + 2;
    bytes[k] = b'9';
    let e = err_of(parse_vtu(&bytes, "c.vtu")).to_string();
    assert!(
        e.contains("vertex id 9") && e.contains("out of range"),
        "{e}"
    );
}

mod no_panics {
    //! A poor man's fuzzer that runs in CI: mutated fixtures must give `Ok` or
    //! an `Err`, never a panic (the real fuzz target is in `fuzz/`).
    use super::fixture;
    use proptest::prelude::*;

    fn seeds() -> Vec<Vec<u8>> {
        [
            "vtk/cube_ascii.vtu",
            "vtk/cube_zlib.vtu",
            "vtk/cube_base64.vtu",
            "vtk/cube_ascii42.vtk",
            "vtk/cube_binary42.vtk",
            "thesis_fig9_2.rsd",
            "meshes/RP3.tet",
        ]
        .iter()
        .map(|f| std::fs::read(fixture(f)).unwrap())
        .collect()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]
        #[test]
        fn mutated_inputs_never_panic(which in 0usize..7, edits in prop::collection::vec((any::<usize>(), any::<u8>(), 0u8..4), 1..6)) {
            let mut b = seeds()[which].clone();
            for (pos, byte, op) in edits {
                if b.is_empty() { break; }
                let p = pos % b.len();
                match op {
                    0 => b[p] = byte,
                    1 => b.truncate(p),
                    2 => b.insert(p, b"0123456789 -.e\n<>\"_="[byte as usize % 20]),
                    _ => { b.remove(p); }
                }
            }
            let _ = reebcat::io::parse_vtk(&b, "m.vtk");
            let _ = reebcat::io::parse_vtu(&b, "m.vtu");
            if let Ok(t) = std::str::from_utf8(&b) {
                let _ = reebcat::io::parse_rsd(t, "m.rsd");
                let _ = reebcat::io::parse_tet(t, "m.tet");
            }
        }
    }

    #[test]
    fn absurd_headers_fail_cleanly() {
        let e = reebcat::io::parse_tet("99999999999 1 1 x\n0 1 2 3\n", "h.tet")
            .unwrap_err()
            .to_string();
        assert!(e.contains("lie in no tetrahedron"), "{e}");
        let e = reebcat::io::parse_rsd("99999999999 99999999999\n", "h.rsd")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unexpected end of file"), "{e}");
        let v = std::fs::read_to_string(fixture("vtk/cube_ascii.vtu"))
            .unwrap()
            .replace(
                "NumberOfPoints=\"8\"",
                "NumberOfPoints=\"9223372036854775807\"",
            );
        assert!(reebcat::io::parse_vtu(v.as_bytes(), "h.vtu").is_err());
    }
}
