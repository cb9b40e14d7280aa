//! Issue #15, "no panic, no silent acceptance, exact at every magnitude": one
//! regression test per reproducer (the CLI as users run it, or the library where
//! that is closer to the cause), and bounded property runs of the parsers so CI
//! guards what the fuzz targets in `fuzz/` explore at length.

use std::path::{Path, PathBuf};
use std::process::Command;

use proptest::prelude::*;

use reebcat::catalog::{codec, json, shards, Catalogue, Kind};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::io::{format_vtu, parse_vtu, MeshData, VtuEncoding};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::witness::Witness;

fn reebcat(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat")).args(args).output().expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-hardening-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// An input error: exit code 2, no panic, not claimed internal, naming `what`.
fn assert_input_error((code, out, err): (i32, String, String), what: &str) {
    assert_eq!(code, 2, "stdout: {out}\nstderr: {err}");
    assert!(!err.contains("panicked") && !err.contains("internal error"), "{err}");
    assert!(err.contains(what), "expected '{what}' in: {err}");
}

fn leftover_temporaries(d: &Path) -> Vec<String> {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".tmp"))
        .collect()
}

// ---------------------------------------------------------------- bincode lengths

/// A binary catalogue whose first string (the generator name) claims `len` bytes.
fn binary_with_string_length(len: u64) -> Vec<u8> {
    let mut b = codec::MAGIC.to_vec();
    b.extend_from_slice(&reebcat::catalog::SCHEMA_VERSION.to_le_bytes());
    b.push(reebcat::catalog::SCHEMA_VERSION as u8); // schema_version, varint
    b.push(253); // varint marker: a u64 follows
    b.extend_from_slice(&len.to_le_bytes());
    b.extend_from_slice(b"reebcat");
    b
}

#[test]
fn bincode_string_length_u64_max_is_an_input_error_in_every_loader() {
    let d = scratch("bincode");
    for (i, len) in [u64::MAX, 1 << 40].into_iter().enumerate() {
        let f = d.join(format!("bad{i}.bin"));
        std::fs::write(&f, binary_with_string_length(len)).unwrap();
        let e = codec::decode(&std::fs::read(&f).unwrap(), s(&f)).unwrap_err();
        assert!(e.to_string().contains("length field"), "{e}");
        assert_input_error(reebcat(&["catalog", "summary", s(&f)]), s(&f));
        assert_input_error(reebcat(&["catalog", "verify", s(&f)]), s(&f));
        assert_input_error(reebcat(&["lookup", "--catalog", s(&f), "--edge", "2", "--pairing", "0-2,1-3"]), s(&f));
        assert_input_error(
            reebcat(&["classify", "fixtures/meshes/T3.tet", "--random-map", "1", "--catalog", s(&f)]),
            s(&f),
        );
    }
}

#[test]
fn bincode_limit_accepts_real_catalogues() {
    let cat = small(None);
    let back = codec::decode(&codec::encode(&cat), "small.bin").unwrap();
    assert_eq!(back, cat);
}

// ---------------------------------------------------------------- size limits

#[test]
fn verify_count_and_generator_sizes_have_limits() {
    let d = scratch("limits");
    let out = d.join("m.tet");
    for count in ["18446744073709551615", "1000000000"] {
        assert_input_error(reebcat(&["verify", "--count", count]), "--count");
    }
    for layers in ["18446744073709551615", "100000000"] {
        assert_input_error(
            reebcat(&["mesh", "generate", "untwisted", "--layers", layers, "--out", s(&out)]),
            "too many",
        );
    }
    assert_input_error(
        reebcat(&["mesh", "generate", "sphere", "--vertices", "18446744073709551615", "--out", s(&out)]),
        "too large",
    );
    assert_input_error(reebcat(&["enumerate", "--threads", "18446744073709551615", "-q"]), "--threads");
    assert!(!out.exists());
}

#[test]
fn witness_with_a_huge_vertex_count_is_refused_before_allocating() {
    let d = scratch("witness");
    let text = std::fs::read_to_string("proofs/witnesses/E2-6f4853dafd.json").unwrap();
    let mut w: serde_json::Value = serde_json::from_str(&text).unwrap();
    w["n_vertices"] = serde_json::json!(u64::MAX / 2);
    std::fs::write(d.join("E2-6f4853dafd.json"), w.to_string()).unwrap();
    let (code, out, err) = reebcat(&["witness", "check", "--catalog", "catalog/v2/catalogue.json", s(&d)]);
    assert_ne!(code, 0, "{out}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(format!("{out}{err}").contains("lies in no tetrahedron"), "{out}{err}");
    // The library check itself: O(T), not O(V).
    let e = Complex::new(usize::MAX / 8, vec![[0, 1, 2, 3]]).unwrap_err();
    assert!(e.to_string().contains("vertex 4 lies in no tetrahedron"), "{e}");
}

// ---------------------------------------------------------------- output files

#[test]
fn out_naming_a_device_writes_in_place_and_a_directory_is_refused() {
    let d = scratch("out");
    let args = |out: &Path| {
        reebcat(&["enumerate", "--vertex-degree", "4", "--edge-degree", "4", "--crossing-type", "2", "-q", "--out", s(out)])
    };
    // A directory: refused, no temporary file left behind.
    let dir = d.join("dir.json");
    std::fs::create_dir(&dir).unwrap();
    assert_input_error(args(&dir), "is a directory");
    assert!(leftover_temporaries(&d).is_empty());
    // A character device of our own (a copy of /dev/null): written in place, never
    // renamed over. Needs root for mknod; skipped otherwise.
    let dev = d.join("null");
    let made = Command::new("mknod").args([s(&dev), "c", "1", "3"]).status().is_ok_and(|st| st.success());
    if made {
        let (code, _, err) = args(&dev);
        assert_eq!(code, 0, "{err}");
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::symlink_metadata(&dev).unwrap().file_type().is_char_device());
        assert!(leftover_temporaries(&d).is_empty());
    } else {
        eprintln!("mknod failed (not root?): device case skipped");
    }
}

// ---------------------------------------------------------------- silent acceptance

const CUBE: &str = "fixtures/vtk/cube_ascii.vtu";

/// The cube VTU with the first token of the array `name` replaced by `tok`.
fn cube_with(name: &str, tok: &str) -> String {
    cube_with_in(&std::fs::read_to_string(CUBE).unwrap(), name, tok)
}

/// `text` with the first token of the array `name` replaced by `tok`.
fn cube_with_in(text: &str, name: &str, tok: &str) -> String {
    let at = text.find(&format!("Name=\"{name}\"")).unwrap();
    let start = at + text[at..].find('>').unwrap() + 1;
    let tok_at = start + text[start..].find(|c: char| !c.is_whitespace()).unwrap();
    let tok_end = tok_at + text[tok_at..].find(char::is_whitespace).unwrap();
    format!("{}{tok}{}", &text[..tok_at], &text[tok_end..])
}

#[test]
fn vtu_ascii_integer_arrays_must_hold_integers() {
    for tok in ["nan", "0.5", "1e0", "inf"] {
        let e = parse_vtu(cube_with("connectivity", tok).as_bytes(), "c.vtu").unwrap_err().to_string();
        assert!(e.contains("connectivity") && e.contains("expected an integer") && e.contains(tok), "{e}");
        assert!(e.starts_with("c.vtu:"), "{e}");
    }
    let e = parse_vtu(cube_with("offsets", "4.5").as_bytes(), "c.vtu").unwrap_err().to_string();
    assert!(e.contains("offsets") && e.contains("expected an integer"), "{e}");
    // The unchanged file still reads.
    parse_vtu(std::fs::read_to_string(CUBE).unwrap().as_bytes(), "c.vtu").unwrap();
}

#[test]
fn vtu_float_connectivity_must_be_integral() {
    let text = std::fs::read_to_string(CUBE).unwrap();
    let text = text.replacen("type=\"Int64\" Name=\"connectivity\"", "type=\"Float64\" Name=\"connectivity\"", 1);
    let e = parse_vtu(cube_with_in(&text, "connectivity", "0.5").as_bytes(), "c.vtu").unwrap_err().to_string();
    assert!(e.contains("vertex id 0.5 is not an integer"), "{e}");
    let e = parse_vtu(cube_with_in(&text, "connectivity", "nan").as_bytes(), "c.vtu").unwrap_err().to_string();
    assert!(e.contains("vertex id NaN is not an integer"), "{e}");
}

#[test]
fn zlib_block_header_is_checked_before_inflating() {
    // A zlib VTU whose block header claims 1 GiB for an array that needs a few
    // bytes: refused from the header alone (it used to inflate everything first).
    let mesh = reebcat::io::read_mesh(Path::new(CUBE)).unwrap();
    let bytes = format_vtu(&mesh, VtuEncoding::Base64Zlib).unwrap();
    let text = String::from_utf8(bytes).unwrap();
    use base64::Engine;
    let b64 = base64::engine::general_purpose::STANDARD;
    // The first binary array's header block: [nb, block, last, sizes...] as UInt64.
    let at = text.find("format=\"binary\"").unwrap();
    let start = at + text[at..].find('>').unwrap() + 1;
    let end = start + text[start..].find('<').unwrap();
    let payload = text[start..end].trim();
    let header_len = b64.encode([0u8; 32]).len(); // nb = 1: four u64 words
    let mut header = b64.decode(&payload[..header_len]).unwrap();
    assert_eq!(u64::from_le_bytes(header[..8].try_into().unwrap()), 1, "one block");
    header[8..16].copy_from_slice(&(1u64 << 30).to_le_bytes());
    header[16..24].copy_from_slice(&(1u64 << 30).to_le_bytes());
    let patched = format!("{}{}{}{}", &text[..start], b64.encode(&header), &payload[header_len..], &text[end..]);
    let e = parse_vtu(patched.as_bytes(), "z.vtu").unwrap_err().to_string();
    assert!(e.contains("declares 1073741824 uncompressed bytes"), "{e}");
}

#[test]
fn raw_volume_with_infinity_is_refused_with_its_index() {
    let d = scratch("raw");
    let f = d.join("v.raw");
    let vals = [1.0f64, 2.0, f64::INFINITY, 0.0, 3.0, 4.0, 5.0, 6.0];
    std::fs::write(&f, vals.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>()).unwrap();
    assert_input_error(reebcat(&["contour-tree", "--grid", "2x2x2", "--dtype", "f64", s(&f)]), "sample 2");
}

// ---------------------------------------------------------------- merge of parts

const SMALL: reebcat::catalog::Bounds = reebcat::catalog::Bounds { vertex_degree: 5, edge_degree: 6, crossing_type: 3, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 };

fn small(part: Option<(u32, u32)>) -> Catalogue {
    run(&Config { bounds: SMALL, part, force: false, method: Default::default() }, &|_, _| {}).unwrap()
}

fn save(d: &Path, name: &str, mut c: Catalogue) -> PathBuf {
    json::seal(&mut c);
    let p = d.join(name);
    json::save(&p, &c).unwrap();
    p
}

fn merge(parts: &[&Path], out: &Path) -> (i32, String, String) {
    let mut args = vec!["catalog", "merge"];
    args.extend(parts.iter().map(|p| s(p)));
    args.extend(["--out", s(out)]);
    reebcat(&args)
}

#[test]
fn merge_refuses_parts_that_do_not_partition_the_run() {
    let d = scratch("merge");
    let parts: Vec<Catalogue> = (1..=3).map(|i| small(Some((i, 3)))).collect();
    let files: Vec<PathBuf> = parts.iter().enumerate().map(|(i, p)| save(&d, &format!("p{}.json", i + 1), p.clone())).collect();
    let out = d.join("merged.json");
    let (code, _, err) = merge(&[&files[0], &files[1], &files[2]], &out);
    assert_eq!(code, 0, "{err}");
    assert_eq!(reebcat::catalog::load(&out).unwrap(), small(None), "the merge is the single run");

    // The same part twice instead of another.
    let dup = save(&d, "dup.json", parts[0].clone());
    assert_input_error(merge(&[&files[0], &dup, &files[2]], &out), "given twice");

    // Overlap: part 2 also carries part 1's edge entries and certificates.
    let mut over = parts[1].clone();
    over.entries.extend(parts[0].entries.iter().filter(|e| e.kind == Kind::Edge).cloned());
    over.certificates.edges.extend(parts[0].certificates.edges.iter().cloned());
    over.certificates.edges.sort_by_key(|c| c.k);
    let over = save(&d, "over.json", over);
    assert_input_error(merge(&[&files[0], &over, &files[2]], &out), "over.json");

    // A part carrying another part's certificates (it used to be "internal error").
    let mut foreign = parts[1].clone();
    foreign.certificates = parts[0].certificates.clone();
    let foreign = save(&d, "foreign.json", foreign);
    assert_input_error(merge(&[&files[0], &foreign, &files[2]], &out), "foreign.json");

    // Deleted and edited entries, resealed.
    for (name, edit) in [
        ("deleted.json", (|c: &mut Catalogue| drop(c.entries.remove(0))) as fn(&mut Catalogue)),
        ("edited.json", |c: &mut Catalogue| c.entries[0].multiplicity.orientable += 1),
        ("renamed.json", |c: &mut Catalogue| c.entries[0].signature = c.entries[1].signature.clone()),
    ] {
        let mut c = parts[0].clone();
        edit(&mut c);
        let f = save(&d, name, c);
        assert_input_error(merge(&[&f, &files[1], &files[2]], &out), name);
    }

    // A vertex entry present in two parts with conflicting data.
    let ids0: std::collections::HashSet<&String> =
        parts[0].entries.iter().filter(|e| e.kind == Kind::Vertex).map(|e| &e.id).collect();
    let mut conflict = parts[1].clone();
    let shared = conflict.entries.iter_mut().find(|e| ids0.contains(&e.id));
    let shared = shared.expect("some vertex class occurs in parts 1 and 2");
    shared.jacobi_type.push('x');
    let conflict = save(&d, "conflict.json", conflict);
    // Every field compared is derived from the signature, which each part's entries
    // are now checked against first (issue 27, item 3): refused as an edited entry.
    assert_input_error(merge(&[&files[0], &conflict, &files[2]], &out), "conflict.json");

    // Missing part.
    assert_input_error(merge(&[&files[0], &files[2]], &out), "missing 2/3");
    assert!(leftover_temporaries(&d).is_empty());
}

// ---------------------------------------------------------------- exactness

/// The witness meshes (small closed meshes with integer maps).
fn witness(name: &str) -> (Complex, BivariateMap) {
    let text = std::fs::read_to_string(format!("proofs/witnesses/{name}.json")).unwrap();
    serde_json::from_str::<Witness>(&text).unwrap().mesh().unwrap()
}

fn scaled(map: &BivariateMap, k: i32) -> BivariateMap {
    let s = 2f64.powi(k.clamp(-1000, 1000)) * 2f64.powi(k - k.clamp(-1000, 1000));
    let v: Vec<[f64; 2]> = map.values().iter().map(|p| [p[0] * s, p[1] * s]).collect();
    assert!(v.iter().flatten().zip(map.values().iter().flatten()).all(|(a, b)| *a / s == *b), "exact scaling");
    BivariateMap::new(v).unwrap()
}

fn write_with_map(path: &Path, cx: &Complex, map: &BivariateMap) {
    let (f, g): (Vec<f64>, Vec<f64>) = map.values().iter().map(|p| (p[0], p[1])).unzip();
    let mesh = MeshData {
        complex: cx.clone(),
        positions: None,
        fields: vec![("f".into(), f), ("g".into(), g)],
        name: "scaled".into(),
    };
    std::fs::write(path, format_vtu(&mesh, VtuEncoding::Base64).unwrap()).unwrap();
}

#[test]
fn scaling_by_powers_of_two_changes_nothing_in_the_cli() {
    let d = scratch("scale");
    let (cx, map) = witness("V5-3b85609da9");
    let run_all = |k: i32| {
        let f = d.join(format!("m{k}.vtu"));
        write_with_map(&f, &cx, &scaled(&map, k));
        let (c1, info, e1) = reebcat(&["mesh", "info", s(&f), "--json"]);
        assert_eq!(c1, 0, "{e1}");
        let info: serde_json::Value = serde_json::from_str(&info).unwrap();
        let (c2, census, e2) =
            reebcat(&["classify", s(&f), "--fields", "f,g", "--catalog", "catalog/v2/catalogue.json", "--json"]);
        assert_eq!(c2, 0, "2^{k}: {e2}");
        // A square around the first vertex image (the maps are integers, so it
        // holds no other), scaled like the map.
        let p = map.values()[0];
        let sc = |x: f64| x * 2f64.powi(k);
        let (a, b, c, e) = (sc(p[0] - 0.5), sc(p[0] + 0.5), sc(p[1] - 0.5), sc(p[1] + 0.5));
        let poly = format!("{a:e},{c:e} {b:e},{c:e} {b:e},{e:e} {a:e},{e:e}");
        let obj = d.join(format!("s{k}.obj"));
        let (c3, _, e3) = reebcat(&["fiber-surface", s(&f), "--fields", "f,g", &format!("--polygon={poly}"), "--out", s(&obj)]);
        assert_eq!(c3, 0, "{e3}");
        let faces = std::fs::read_to_string(&obj).unwrap().lines().filter(|l| l.starts_with("f ")).count();
        (info["genericity"].clone(), census, faces)
    };
    let base = run_all(0);
    assert!(base.2 > 0, "the polygon meets the mesh");
    for k in [511, 600, -540, -600] {
        assert_eq!(run_all(k), base, "scaled by 2^{k}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Library level: the genericity report and the census are invariant under
    /// scaling the map by 2^k, |k| ≤ 600, biased to the magnitudes where the
    /// adaptive filter alone overflows or underflows (random small spheres with
    /// integer maps, which are full of the ties where inexact predicates go wrong).
    #[test]
    fn scaling_leaves_genericity_and_census_unchanged(
        seed in 0u64..1000,
        k in prop_oneof![-600i32..=-520, 500i32..=600, -600i32..=600],
    ) {
        let walk = reebcat::generate::Walk { target_vertices: 12, moves: 60, seed };
        let raw = reebcat::generate::random_sphere(walk).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = reebcat::generate::random_map(cx.n_vertices(), reebcat::generate::MapKind::Int { max: 4 }, seed);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let big = scaled(&map, k);
        prop_assert_eq!(
            reebcat::map::genericity::genericity_report(&cx, &big),
            reebcat::map::genericity::genericity_report(&cx, &map)
        );
        prop_assert_eq!(
            reebcat::classify::classify(&cx, &big, None).unwrap(),
            reebcat::classify::classify(&cx, &map, None).unwrap()
        );
    }
}

// ---------------------------------------------------------------- parser properties

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn bincode_catalogue_loader_never_panics(body in proptest::collection::vec(any::<u8>(), 0..256)) {
        let mut b = codec::MAGIC.to_vec();
        b.extend_from_slice(&reebcat::catalog::SCHEMA_VERSION.to_le_bytes());
        b.extend_from_slice(&body);
        let _ = codec::decode(&b, "p.bin");
    }

    #[test]
    fn bincode_catalogue_loader_survives_byte_flips(at in 12usize..4096, byte in any::<u8>()) {
        let mut b = codec::encode(&tiny());
        let at = at.min(b.len() - 1);
        b[at] = byte;
        let _ = codec::decode(&b, "p.bin");
    }

    #[test]
    fn json_catalogue_loader_never_panics(cut in 0usize..4096, at in 0usize..4096, byte in 32u8..127) {
        let mut t = json::to_json(&tiny()).into_bytes();
        let at = at.min(t.len() - 1);
        t[at] = byte;
        t.truncate(cut.max(1).min(t.len()));
        let _ = json::from_json(&String::from_utf8_lossy(&t), "p.json");
    }

    #[test]
    fn witness_loader_never_panics(n in any::<u64>(), v in any::<u32>(), x in any::<f64>()) {
        let text = format!(
            r#"{{"entry":"E0","name":"n","simplex":"edge 0-1","origin":"o","orientable":true,"n_vertices":{n},"tets":[[0,1,2,{v}]],"f":[{x:?},0,0,0],"g":[0,0,0,0]}}"#
        );
        if let Ok(w) = serde_json::from_str::<Witness>(&text) {
            let _ = w.mesh();
        }
    }

    #[test]
    fn planar_code_reader_never_panics(body in proptest::collection::vec(any::<u8>(), 0..128)) {
        let mut b = b">>planar_code<<".to_vec();
        b.extend_from_slice(&body);
        let _ = reebcat::sphere::planar_code::read_all(&b, "p.pc");
        let _ = reebcat::sphere::planar_code::read_all(&body, "p.pc");
    }
}

// ------------------------------------------------- split form: manifest and shards

/// The split form of [`tiny`] in a scratch folder, made once: (folder, manifest
/// text, the edge shard's inflated JSON and its record).
fn tiny_split() -> &'static (PathBuf, String, String, shards::Shard) {
    use std::io::Read;
    use std::sync::OnceLock;
    static S: OnceLock<(PathBuf, String, String, shards::Shard)> = OnceLock::new();
    S.get_or_init(|| {
        let d = scratch("split").join("cat");
        let m = shards::split(&tiny(), &d).unwrap();
        let manifest = std::fs::read_to_string(d.join("manifest.json")).unwrap();
        let shard = m.shards.iter().find(|s| s.kind == Kind::Edge).unwrap().clone();
        let mut text = String::new();
        flate2::read::GzDecoder::new(std::fs::File::open(d.join(&shard.file)).unwrap()).read_to_string(&mut text).unwrap();
        (d, manifest, text, shard)
    })
}

fn gzip(bytes: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    gz.write_all(bytes).unwrap();
    gz.finish().unwrap()
}

/// A copy of the tiny split form in a fresh folder with its edge shard replaced
/// by `bytes`, the manifest's record updated to match (size and hash: what a
/// careless or hostile hand does), loaded in full and edges only. Never a panic.
fn load_with_edge_shard(case: &str, bytes: &[u8]) {
    let (src, manifest, _, shard) = tiny_split();
    let d = scratch(&format!("split-case-{case}"));
    for e in std::fs::read_dir(src).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), d.join(e.file_name())).unwrap();
    }
    std::fs::write(d.join(&shard.file), bytes).unwrap();
    let mut m: shards::Manifest = serde_json::from_str(manifest).unwrap();
    for s in m.shards.iter_mut().filter(|s| s.file == shard.file) {
        s.bytes = bytes.len() as u64;
        s.sha256 = reebcat::catalog::json::sha256_hex(bytes);
    }
    std::fs::write(d.join("manifest.json"), serde_json::to_string_pretty(&m).unwrap()).unwrap();
    let _ = shards::load(&d, &|_, _| true);
    let _ = shards::load(&d, &|k, _| k == Kind::Edge);
    let _ = std::fs::remove_dir_all(&d);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// The manifest reader on mutated and truncated manifests: an error, never a
    /// panic (the fuzz target `catalog_manifest` runs it at length).
    #[test]
    fn split_manifest_reader_never_panics(cut in 0usize..8192, at in 0usize..8192, byte in any::<u8>()) {
        let mut t = tiny_split().1.clone().into_bytes();
        let at = at.min(t.len() - 1);
        t[at] = byte;
        t.truncate(cut.max(1).min(t.len()));
        let _ = shards::parse_manifest(&String::from_utf8_lossy(&t), "p/manifest.json");
    }

    /// A manifest's numbers are where hostile values go: every shard's `entries`
    /// and `bytes`, and the certificates, replaced by extreme values.
    #[test]
    fn split_manifest_numbers_never_panic(x in prop_oneof![Just(u64::MAX), Just(0u64), Just(1u64 << 63), any::<u64>()], which in 0usize..64) {
        let text = &tiny_split().1;
        let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
        let mut numbers = Vec::new();
        fn walk<'a>(v: &'a mut serde_json::Value, out: &mut Vec<&'a mut serde_json::Value>) {
            match v {
                serde_json::Value::Number(_) => out.push(v),
                serde_json::Value::Array(a) => a.iter_mut().for_each(|x| walk(x, out)),
                serde_json::Value::Object(o) => o.values_mut().for_each(|x| walk(x, out)),
                _ => {}
            }
        }
        walk(&mut v, &mut numbers);
        let n = numbers.len();
        *numbers.swap_remove(which % n) = x.into();
        let _ = shards::parse_manifest(&v.to_string(), "p/manifest.json");
    }

    /// The shard reader on arbitrary bytes whose hash the manifest matches (so they
    /// reach the inflater), and on gzip'd arbitrary bytes (so they reach the JSON
    /// parser): an error, never a panic (the fuzz target `catalog_shard`).
    #[test]
    fn split_shard_reader_never_panics(body in proptest::collection::vec(any::<u8>(), 0..512)) {
        let shard = &tiny_split().3;
        for bytes in [body.clone(), gzip(&body)] {
            let s = shards::Shard { bytes: bytes.len() as u64, sha256: reebcat::catalog::json::sha256_hex(&bytes), ..shard.clone() };
            prop_assert!(shards::decode_shard(&bytes, &s, "p/edges.json.gz").is_err());
        }
    }

    /// A shard whose inflated JSON is mutated and truncated, re-compressed and
    /// re-hashed into its manifest, loaded in full and partially from a folder:
    /// the checks past parsing (structure, derived ids and names, the content
    /// hash) refuse it or accept an unchanged catalogue, never panic.
    #[test]
    fn split_form_with_an_edited_shard_never_panics(cut in 0usize..16384, at in 0usize..16384, byte in 32u8..127) {
        let mut t = tiny_split().2.clone().into_bytes();
        let at = at.min(t.len() - 1);
        t[at] = byte;
        t.truncate(cut.max(1).min(t.len()));
        load_with_edge_shard(&format!("{cut}-{at}-{byte}"), &gzip(&t));
    }
}

/// A catalogue small enough to mutate byte by byte.
fn tiny() -> Catalogue {
    use std::sync::OnceLock;
    static C: OnceLock<Catalogue> = OnceLock::new();
    C.get_or_init(|| {
        let b = reebcat::catalog::Bounds { vertex_degree: 4, edge_degree: 4, crossing_type: 2, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 };
        run(&Config { bounds: b, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap()
    })
    .clone()
}
