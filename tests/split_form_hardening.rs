//! Issue 27, items 2, 3 and 15: the split form's manifest can no longer point
//! anywhere (only regular files inside the catalogue's folder, at most the
//! manifest's `bytes` read, the inflated size bounded), a shard edited and
//! re-hashed in the manifest is refused on every load path (ids, classes and names
//! re-derived from the signatures), a manifest must list the shards of
//! everything its certificates count, and the CLI reads the split form from
//! `$REEBCAT_CATALOG` as from `--catalog`.

mod cli_support;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use cli_support::{reebcat, reebcat_env};

use reebcat::catalog::build::enumerate as run;
use reebcat::catalog::json::sha256_hex;
use reebcat::catalog::lookup::Index;
use reebcat::catalog::{shards, Bounds, Catalogue, Kind};
use reebcat::enumerate::Config;
use serde_json::Value;


fn catalogue() -> Catalogue {
    let bounds = Bounds { vertex_degree: 6, edge_degree: 6, crossing_type: 2, boundary_edge_sides: 2, ..Bounds::default() };
    run(&Config { bounds, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap()
}

/// A fresh split form of [`catalogue`] in a scratch folder.
fn split(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-split-hardening-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    shards::split(&catalogue(), &d.join("cat")).unwrap();
    d.join("cat")
}

fn manifest(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap()
}

fn write_manifest(dir: &Path, m: &Value) {
    std::fs::write(dir.join("manifest.json"), serde_json::to_string_pretty(m).unwrap()).unwrap();
}

/// The manifest's record of `file`.
fn record<'a>(m: &'a mut Value, file: &str) -> &'a mut Value {
    m["shards"].as_array_mut().unwrap().iter_mut().find(|s| s["file"] == file).unwrap()
}

/// Replaces shard `file` by `bytes` and updates its `bytes` and `sha256` in the
/// manifest: the edit a careless or hostile hand makes.
fn replace_shard(dir: &Path, file: &str, bytes: &[u8]) {
    std::fs::write(dir.join(file), bytes).unwrap();
    let mut m = manifest(dir);
    let r = record(&mut m, file);
    r["bytes"] = bytes.len().into();
    r["sha256"] = sha256_hex(bytes).into();
    write_manifest(dir, &m);
}

fn gzip(text: &str) -> Vec<u8> {
    let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    gz.write_all(text.as_bytes()).unwrap();
    gz.finish().unwrap()
}

/// Edits the entries of shard `file` (as JSON values) and re-hashes it.
fn edit_shard(dir: &Path, file: &str, edit: impl FnOnce(&mut Vec<Value>)) {
    let mut text = String::new();
    flate2::read::GzDecoder::new(std::fs::File::open(dir.join(file)).unwrap()).read_to_string(&mut text).unwrap();
    let mut entries: Vec<Value> = serde_json::from_str(&text).unwrap();
    edit(&mut entries);
    replace_shard(dir, file, &gzip(&serde_json::to_string(&entries).unwrap()));
}

/// Reads the edge shard only, as `lookup --edge` does.
fn load_edges(dir: &Path) -> reebcat::Result<Index> {
    load_shards(dir, &|k, _| k == Kind::Edge)
}

/// Opens the split catalogue in `dir` and reads the shards `want` selects.
fn load_shards(dir: &Path, want: &dyn Fn(Kind, Option<u32>) -> bool) -> reebcat::Result<Index> {
    let index = Index::load(dir)?;
    index.entries_where(want)?;
    Ok(index)
}

fn err_of<T: std::fmt::Debug>(r: reebcat::Result<T>) -> String {
    r.unwrap_err().to_string()
}

// ------------------------------------------------------------------ item 2

#[test]
fn shard_files_outside_the_folder_are_refused() {
    let dir = split("outside");
    std::fs::write(dir.parent().unwrap().join("other.json.gz"), b"x").unwrap();
    let mut before = "edges.json.gz";
    for file in ["../other.json.gz", "/etc/passwd", "./edges.json.gz", ""] {
        let mut m = manifest(&dir);
        record(&mut m, before)["file"] = file.into();
        before = file;
        write_manifest(&dir, &m);
        let e = err_of(load_edges(&dir));
        assert!(e.contains("must be a path inside the catalogue's folder"), "{file}: {e}");
        assert!(!e.contains("SHA-256"), "{file} was read: {e}");
    }
}

#[test]
#[cfg(unix)]
fn symlinks_leaving_the_folder_and_non_regular_files_are_refused() {
    let dir = split("links");
    let real = std::fs::read(dir.join("edges.json.gz")).unwrap();
    let outside = dir.parent().unwrap().join("edges-copy.json.gz");
    std::fs::write(&outside, &real).unwrap();
    for (name, to) in [("out.json.gz", outside.as_path()), ("zero.json.gz", Path::new("/dev/zero"))] {
        std::os::unix::fs::symlink(to, dir.join(name)).unwrap();
        let mut m = manifest(&dir);
        record(&mut m, "edges.json.gz")["file"] = name.into();
        write_manifest(&dir, &m);
        let e = err_of(load_edges(&dir));
        assert!(e.contains("outside the catalogue's folder"), "{name}: {e}");
        record(&mut m, name)["file"] = "edges.json.gz".into();
        write_manifest(&dir, &m);
    }
    // A symlink inside the folder to a shard of the folder is fine.
    std::fs::rename(dir.join("edges.json.gz"), dir.join("edges-real.json.gz")).unwrap();
    std::os::unix::fs::symlink("edges-real.json.gz", dir.join("edges.json.gz")).unwrap();
    load_edges(&dir).unwrap();
    // A FIFO would block a plain open forever: the load runs on a thread, and must
    // answer at once.
    std::fs::remove_file(dir.join("edges.json.gz")).unwrap();
    let fifo = dir.join("edges.json.gz");
    let st = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(st.success());
    let (tx, rx) = std::sync::mpsc::channel();
    let d = dir.clone();
    std::thread::spawn(move || tx.send(err_of(load_edges(&d))).unwrap());
    let e = rx.recv_timeout(std::time::Duration::from_secs(30)).expect("a FIFO shard hangs the load");
    assert!(e.contains("not a regular file"), "{e}");
    // A folder in the shard's place.
    std::fs::remove_file(&fifo).unwrap();
    std::fs::create_dir(&fifo).unwrap();
    assert!(err_of(load_edges(&dir)).contains("not a regular file"));
}

/// Item 2 and 15: the manifest's `bytes` is checked (it never was), before the
/// file is read.
#[test]
fn the_manifest_bytes_is_checked() {
    let dir = split("bytes");
    let mut m = manifest(&dir);
    let r = record(&mut m, "edges.json.gz");
    r["bytes"] = (r["bytes"].as_u64().unwrap() - 1).into();
    write_manifest(&dir, &m);
    let e = err_of(load_edges(&dir));
    assert!(e.contains("edges.json.gz") && e.contains("bytes"), "{e}");
}

/// Item 2: a shard padded with 20 MB of spaces (valid JSON, the same entries)
/// inflates a thousand times; it was read whole, and is now refused.
#[test]
fn a_shard_inflating_far_beyond_its_size_is_refused() {
    let dir = split("inflate");
    let mut text = String::new();
    let f = std::fs::File::open(dir.join("edges.json.gz")).unwrap();
    flate2::read::GzDecoder::new(f).read_to_string(&mut text).unwrap();
    let padded = format!("[{}{}", " ".repeat(20 << 20), &text[1..]);
    replace_shard(&dir, "edges.json.gz", &gzip(&padded));
    let e = err_of(load_edges(&dir));
    assert!(e.contains("inflates to more than"), "{e}");
}

// ------------------------------------------------------------------ item 3

/// An edited shard, re-hashed in the manifest, was believed by the partial
/// loads of `classify` and `lookup --edge`.
#[test]
fn an_edited_and_rehashed_shard_is_refused_by_partial_loads() {
    type Edit = fn(&mut Vec<Value>);
    let edits: [(&str, Edit); 4] = [
        ("id", |v| v[1]["id"] = "E2-0000000000".into()),
        ("name", |v| v[1]["name"] = "k=2: 9-9".into()),
        ("signatures swapped", |v| {
            let (a, b) = (v[1]["signature"].clone(), v[2]["signature"].clone());
            v[1]["signature"] = b;
            v[2]["signature"] = a;
        }),
        ("class", |v| v[1]["class"] = "S-0000000000000000".into()),
    ];
    for (what, edit) in edits {
        let dir = split("edited");
        edit_shard(&dir, "edges.json.gz", edit);
        let e = err_of(load_edges(&dir));
        assert!(e.contains("edges.json.gz") && e.contains("was edited"), "{what}: {e}");
        let (code, _, err) =
            reebcat(&["lookup", "--catalog", dir.to_str().unwrap(), "--edge", "2", "--pairing", "0-1,2-3"]);
        assert_eq!(code, 2, "{what}: {err}");
    }
    // The vertex shards of a census too.
    let dir = split("edited-vertex");
    edit_shard(&dir, "vertices-5.json.gz", |v| v[0]["id"] = "V5-0000000000".into());
    let e = err_of(load_shards(&dir, &|k, d| k == Kind::Vertex && d == Some(5)));
    assert!(e.contains("vertices-5.json.gz") && e.contains("was edited"), "{e}");
}

/// A manifest missing a shard record made `classify` report the shard's
/// neighbourhoods MISSING and exit 0: every load now refuses it.
#[test]
fn a_manifest_must_list_the_shards_its_certificates_count() {
    for file in ["vertices-5.json.gz", "edges.json.gz", "boundary-edges.json.gz"] {
        let dir = split("uncovered");
        let mut m = manifest(&dir);
        m["shards"].as_array_mut().unwrap().retain(|s| s["file"] != file);
        write_manifest(&dir, &m);
        let e = err_of(Index::load(&dir));
        assert!(e.contains("does not cover its bounds"), "{file}: {e}");
    }
}

// ------------------------------------------------------------------ item 15

#[test]
fn reebcat_catalog_may_name_a_split_folder() {
    let dir = split("env");
    let cat = catalogue();
    let id = &cat.entries.iter().find(|e| e.kind == Kind::Edge && e.k == Some(2)).unwrap().id;
    let (code, out, err) = reebcat_env(&["show", id], &[("REEBCAT_CATALOG", &dir)]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with(id.as_str()), "{out}");
    let (flag, _, _) = reebcat(&["show", id, "--catalog", dir.to_str().unwrap()]);
    assert_eq!(flag, 0);
}

/// A missing shard suggested `scripts/regenerate-degree-9`, which makes the
/// degree-9 vertex shard only.
#[test]
fn a_missing_shard_names_its_own_remedy() {
    let dir = split("missing");
    std::fs::remove_file(dir.join("edges.json.gz")).unwrap();
    let e = err_of(load_edges(&dir));
    assert!(e.contains("edges.json.gz") && e.contains("missing"), "{e}");
    assert!(!e.contains("regenerate-degree-9"), "{e}");
    // A degree-9 vertex shard listed but not made: the one the script makes.
    let mut m = manifest(&dir);
    let mut nine = record(&mut m, "vertices-6.json.gz").clone();
    nine["degree"] = 9.into();
    nine["file"] = "vertices-9.json.gz".into();
    m["shards"].as_array_mut().unwrap().push(nine);
    write_manifest(&dir, &m);
    let e = err_of(load_shards(&dir, &|k, d| k == Kind::Vertex && d == Some(9)));
    assert!(e.contains("regenerate-degree-9"), "{e}");
}

// ------------------------------------------------------------------ item 6

/// `catalog split … --out EXISTING` failing part way (a full disk while the
/// manifest is written; here a catalogue whose entries are out of order, which
/// fails after several shards) left new shards beside the old manifest, and the
/// old catalogue no longer loaded. The new form is written beside and swapped in.
#[test]
fn a_failed_split_over_an_existing_one_leaves_it_loading() {
    let dir = split("replace");
    let old = reebcat::catalog::load(&dir).unwrap();
    let bounds = Bounds { vertex_degree: 6, edge_degree: 4, crossing_type: 2, ..Bounds::default() };
    let mut new = run(&Config { bounds, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap();
    let i = new.entries.iter().position(|e| e.kind == Kind::Vertex && e.n == Some(5)).unwrap();
    let moved = new.entries.remove(i);
    new.entries.push(moved);
    let e = err_of(shards::split(&new, &dir));
    assert!(e.contains("not sorted"), "{e}");
    assert_eq!(reebcat::catalog::load(&dir).unwrap(), old, "the old split catalogue must load as before");
    let siblings: Vec<String> = std::fs::read_dir(dir.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".new") || n.ends_with(".old"))
        .collect();
    assert!(siblings.is_empty(), "{siblings:?}");
    // A split that succeeds replaces it whole: no shard of the old one is left.
    let good = run(&Config { bounds, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap();
    shards::split(&good, &dir).unwrap();
    assert_eq!(reebcat::catalog::load(&dir).unwrap(), good);
    assert!(!dir.join("boundary-edges.json.gz").exists(), "the old folder's shards went with it");
    // A folder holding anything else is not replaced.
    let other = dir.parent().unwrap().join("mine");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::write(other.join("notes.txt"), "keep").unwrap();
    assert!(err_of(shards::split(&good, &other)).contains("notes.txt"));
    assert_eq!(std::fs::read_to_string(other.join("notes.txt")).unwrap(), "keep");
}
