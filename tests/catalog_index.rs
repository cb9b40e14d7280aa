//! Issue 26, item 1: the index of a split catalogue (`catalog::indexed`,
//! docs/CATALOG.md, "Index") answers every query as the whole catalogue in memory
//! does, reads only the shards a query names, and is never believed when it is
//! corrupt, forged or stale: a flipped byte anywhere in a table, an edited record
//! or key page with every hash recomputed, a table outside the folder, a
//! manifest changed since the build.

mod cli_support;

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use cli_support::{reebcat, s, scratch};
use reebcat::catalog::indexed::format::{Head, Keys, FOOTER_BYTES};
use reebcat::catalog::indexed::{self, IndexManifest};
use reebcat::catalog::lookup::{Index, Placement};
use reebcat::catalog::{self, shards, Bounds, Catalogue, Entry, Kind, Site};
use reebcat::enumerate::Config;
use serde_json::Value;

/// A catalogue of every kind, closed and of the boundary.
fn small() -> Catalogue {
    let bounds = Bounds {
        vertex_degree: 6,
        edge_degree: 6,
        crossing_type: 2,
        edge_boundary_type: 3,
        crossing_boundary_points: 8,
        boundary_edge_sides: 4,
        boundary_crossing_points: 6,
        vertex_boundary_degree: 5,
        boundary_vertex_degree: 5,
    };
    catalog::build::enumerate(&Config { bounds, part: None, force: true, method: Default::default() }, &|_, _| {}).unwrap()
}

/// `cat` in the split form with its index, in a scratch folder.
fn indexed_split(cat: &Catalogue, name: &str) -> PathBuf {
    let dir = scratch("index", name).join("cat");
    indexed::split(cat, &dir).unwrap();
    dir
}

/// Every answer of an index about the entries of `cat`, as text: by id, by
/// signature, by text, by site within the bounds and beyond them.
fn answers(index: &Index, cat: &Catalogue) -> reebcat::Result<Vec<String>> {
    let ids = |v: Vec<&Entry>| v.iter().map(|e| e.id.clone()).collect::<Vec<_>>().join(",");
    let mut out = Vec::new();
    for e in &cat.entries {
        out.push(format!("{:?}", index.entry(&e.id)?.map(|f| f == e)));
        let text = &e.signature.text;
        if e.kind.is_marked() {
            out.push(ids(index.by_marked_canonical(text)?));
            out.push(format!("{:?}", index.place_marked(&e.site(), text)?));
            out.push(format!("{:?}", index.place_marked(&Site::VertexBoundary { n: 12 }, text)?));
        } else {
            out.push(ids(index.by_canonical(&e.signature.graph)?));
            out.push(format!("{:?}", index.place(&e.site(), &e.signature.graph)?));
            out.push(format!("{:?}", index.place(&Site::Vertex { n: 12 }, &e.signature.graph)?));
        }
        out.push(ids(index.by_text(text)?));
    }
    for id in ["E2-0000000000", "V5-zz", "S-3b77d85d71f2011e", "nonsense", ""] {
        out.push(format!("{:?}", index.entry(id)?));
    }
    Ok(out)
}

/// The published single-file catalogue (15,420 entries of every kind it has) in
/// the split form: the index and the shards loaded whole give every answer the
/// catalogue in memory gives, entry for entry, and the header.
#[test]
fn indexed_answers_are_the_full_parse_answers_for_every_published_entry() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cat = catalog::load(&root.join("catalog/v2/catalogue.json")).unwrap();
    let dir = indexed_split(&cat, "published");
    let plain = scratch("index", "published-plain").join("cat");
    shards::split(&cat, &plain).unwrap();
    let memory = Index::new(cat.clone());
    let table = Index::load(&dir).unwrap();
    let lazy = Index::load(&plain).unwrap();
    assert!(table.note().is_none() && lazy.note().is_some_and(|n| n.contains("catalog index")));
    assert_eq!(table.header(), memory.header());
    assert_eq!(lazy.header(), memory.header());
    let want = answers(&memory, &cat).unwrap();
    assert_eq!(answers(&table, &cat).unwrap(), want);
    assert_eq!(answers(&lazy, &cat).unwrap(), want);
    let all: Vec<Entry> = table.entries().unwrap().into_iter().cloned().collect();
    assert_eq!(all, cat.entries);
    // The kinds compared: the file's nine sites' kinds, and entries of them all.
    let kinds: std::collections::BTreeSet<Kind> = cat.entries.iter().map(|e| e.kind).collect();
    assert!(kinds.len() >= 6, "{kinds:?}");
}

/// Every kind, closed and of the boundary, per entry; and a query reads the shard
/// it names only.
#[test]
fn indexed_answers_are_the_full_parse_answers_for_every_kind() {
    let cat = small();
    let kinds: std::collections::BTreeSet<Kind> = cat.entries.iter().map(|e| e.kind).collect();
    assert_eq!(kinds.len(), 9, "{kinds:?}");
    let dir = indexed_split(&cat, "kinds");
    let memory = Index::new(cat.clone());
    let table = Index::load(&dir).unwrap();
    assert_eq!(answers(&table, &cat).unwrap(), answers(&memory, &cat).unwrap());
    // Opening reads the manifest and the index manifest only; an id query one table.
    let fresh = Index::load(&dir).unwrap();
    assert!(fresh.opened().is_empty());
    let v6 = cat.entries.iter().find(|e| e.kind == Kind::Vertex && e.n == Some(6)).unwrap();
    assert_eq!(fresh.entry(&v6.id).unwrap(), Some(v6));
    assert_eq!(fresh.opened(), vec![Some((Kind::Vertex, Some(6)))]);
    // A site within the bounds: the site's shard.
    let e = cat.entries.iter().find(|e| e.kind == Kind::Crossing).unwrap();
    assert_eq!(fresh.place(&e.site(), &e.signature.graph).unwrap(), Placement::Entry(e));
    assert_eq!(fresh.opened(), vec![Some((Kind::Crossing, None)), Some((Kind::Vertex, Some(6)))]);
}

// ------------------------------------------------------------ forging tables

fn index_manifest(dir: &Path) -> IndexManifest {
    serde_json::from_str(&std::fs::read_to_string(dir.join("index/index.json")).unwrap()).unwrap()
}

fn write_index_manifest(dir: &Path, im: &IndexManifest) {
    std::fs::write(dir.join("index/index.json"), serde_json::to_string_pretty(im).unwrap()).unwrap();
}

/// A table file split into body, head and footer.
struct TableFile {
    body: Vec<u8>,
    head: Head,
}

fn read_table(dir: &Path, file: &str) -> TableFile {
    let bytes = std::fs::read(dir.join("index").join(file)).unwrap();
    let n = bytes.len();
    let head_len = u64::from_le_bytes(bytes[n - 16..n - 8].try_into().unwrap()) as usize;
    let body_end = n - FOOTER_BYTES as usize - head_len;
    let head = Head::decode(&bytes[body_end..n - 16], body_end as u64, file).unwrap();
    TableFile { body: bytes[..body_end].to_vec(), head }
}

/// Writes `t` back as `file`, and records its size and head hash in index.json:
/// the edit of a hand that recomputes every hash.
fn write_table(dir: &Path, file: &str, t: &TableFile) {
    let head = t.head.encode();
    let mut bytes = t.body.clone();
    bytes.extend_from_slice(&head);
    bytes.extend_from_slice(&(head.len() as u64).to_le_bytes());
    bytes.extend_from_slice(indexed::format::MAGIC);
    std::fs::write(dir.join("index").join(file), &bytes).unwrap();
    let mut im = index_manifest(dir);
    let r = im.tables.iter_mut().find(|r| r.file == file).unwrap();
    r.bytes = bytes.len() as u64;
    r.head_sha256 = catalog::json::sha256_hex(&head);
    write_index_manifest(dir, &im);
}

fn inflate(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    flate2::read::DeflateDecoder::new(bytes).read_to_end(&mut out).unwrap();
    out
}

fn deflate(bytes: &[u8]) -> Vec<u8> {
    let mut e = flate2::write::DeflateEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(bytes).unwrap();
    e.finish().unwrap()
}

/// Replaces record 0 of block 0 of table `file` by `edit` of it (as JSON), all
/// hashes recomputed: the new block goes at the end of the body.
fn forge_record(dir: &Path, file: &str, edit: impl FnOnce(&mut Value)) {
    let mut t = read_table(dir, file);
    let b = t.head.blocks[0].clone();
    let text = inflate(&t.body[b.offset as usize..(b.offset + u64::from(b.clen)) as usize]);
    let mut lines: Vec<Vec<u8>> = text.strip_suffix(b"\n").unwrap().split(|&c| c == b'\n').map(<[u8]>::to_vec).collect();
    let mut v: Value = serde_json::from_slice(&lines[0]).unwrap();
    edit(&mut v);
    lines[0] = serde_json::to_vec(&v).unwrap();
    let mut text = lines.join(&b'\n');
    text.push(b'\n');
    let c = deflate(&text);
    let block = &mut t.head.blocks[0];
    block.offset = t.body.len() as u64;
    block.clen = c.len() as u32;
    block.ulen = text.len() as u32;
    block.sha256 = indexed::format::sha256(&c);
    t.body.extend_from_slice(&c);
    // The pages lie before the new block; the body grew at its end only.
    write_table(dir, file, &t);
}

/// The error of opening `dir` and asking it everything about `cat`.
fn error_of(dir: &Path, cat: &Catalogue) -> Option<String> {
    match Index::load(dir).and_then(|i| answers(&i, cat).map(|_| ())) {
        Ok(()) => None,
        Err(e) => Some(e.to_string()),
    }
}

/// A byte flipped anywhere in a table — a block, a key page, the head, the
/// footer, the magic — is found by the queries that read it: every position,
/// every query of every entry.
#[test]
fn a_flipped_byte_anywhere_in_a_table_is_detected() {
    let cat = small();
    let dir = indexed_split(&cat, "flip");
    let want = answers(&Index::new(cat.clone()), &cat).unwrap();
    for file in ["edges.idx", "vertices-5.idx", "boundary-edges.idx"] {
        let path = dir.join("index").join(file);
        let good = std::fs::read(&path).unwrap();
        let step = (good.len() / 400).max(1);
        let mut tried = 0;
        for at in (0..good.len()).step_by(step).chain([good.len() - 1]) {
            let mut bad = good.clone();
            bad[at] ^= 0x20;
            std::fs::write(&path, &bad).unwrap();
            // Either refused, or answered exactly as the catalogue would: never a wrong answer.
            match Index::load(&dir).and_then(|i| answers(&i, &cat)) {
                Err(e) => assert!(e.to_string().contains("catalog index"), "{file} byte {at}: {e}"),
                Ok(got) => panic!("{file}: byte {at} flipped, and the index was believed ({})", got == want),
            }
            tried += 1;
        }
        std::fs::write(&path, &good).unwrap();
        assert!(tried > 20, "{file}: {tried} positions");
    }
    assert!(error_of(&dir, &cat).is_none());
}

/// A record edited with every hash recomputed is refused by what its signature
/// gives: the id, the class, the name, the kind and degree of its shard, the
/// orientable flag.
#[test]
fn an_edited_record_with_every_hash_recomputed_is_refused() {
    let cat = small();
    type Edit = fn(&mut Value);
    let edits: [(&str, Edit, &str); 6] = [
        ("id", |v| v["id"] = "E2-0000000000".into(), "id or class"),
        ("class", |v| v["class"] = "S-0000000000000000".into(), "id or class"),
        ("name", |v| v["name"] = "k=0: another".into(), "name"),
        ("sheets", |v| v["sheets"][0] = 7.into(), "sheets"),
        ("degree", |v| v["k"] = 3.into(), "id or class"),
        ("orientable", |v| v["orientable"] = (!v["orientable"].as_bool().unwrap()).into(), "orientable"),
    ];
    for (what, edit, says) in edits {
        let dir = indexed_split(&cat, "forged");
        forge_record(&dir, "edges.idx", edit);
        let e = error_of(&dir, &cat).unwrap_or_else(|| panic!("{what}: a forged record was believed"));
        assert!(e.contains("edges.idx") && e.contains("record 0") && e.contains(says), "{what}: {e}");
        assert!(e.contains("rebuild it with `reebcat catalog index"), "{e}");
    }
    // An entry of another kind in the vertex shard.
    let dir = indexed_split(&cat, "forged-kind");
    let edge = serde_json::to_value(cat.entries.iter().find(|e| e.kind == Kind::Edge).unwrap()).unwrap();
    forge_record(&dir, "vertices-5.idx", move |v| *v = edge);
    let e = error_of(&dir, &cat).unwrap();
    assert!(e.contains("not of the shard's kind and degree"), "{e}");
}

/// A key page edited with its hash recomputed sends a lookup to the wrong
/// record: refused, as the record's own key is not the one it was found by.
#[test]
fn a_forged_key_page_is_refused() {
    let cat = small();
    for keys in [Keys::Id, Keys::Signature] {
        let dir = indexed_split(&cat, "forged-page");
        let mut t = read_table(&dir, "crossings.idx");
        let page = t.head.pages[keys as usize][0].clone();
        let at = page.offset as usize;
        // The first pair's record becomes the second's (pairs stay sorted by key).
        let second = t.body[at + 20..at + 24].to_vec();
        t.body[at + 8..at + 12].copy_from_slice(&second);
        t.head.pages[keys as usize][0].sha256 = indexed::format::sha256(&t.body[at..at + page.len() as usize]);
        write_table(&dir, "crossings.idx", &t);
        let e = error_of(&dir, &cat).unwrap_or_else(|| panic!("{keys:?}: a forged page was believed"));
        assert!(e.contains("crossings.idx") && e.contains("sends key"), "{keys:?}: {e}");
    }
}

/// A multiplicity edited with every hash recomputed depends on nothing a record
/// shows: `catalog index --check` (a rebuild from the shards, compared byte for
/// byte) finds it, and a rebuild repairs it.
#[test]
fn check_finds_what_no_record_shows_and_a_rebuild_repairs_it() {
    let cat = small();
    let dir = indexed_split(&cat, "check");
    let (code, out, err) = reebcat(&["catalog", "index", s(&dir), "--check"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("checked: the shards give exactly"), "{out}");
    forge_record(&dir, "edges.idx", |v| v["multiplicity"]["non_orientable"] = 12345.into());
    assert!(error_of(&dir, &cat).is_none(), "the forged multiplicity is no record's own contradiction");
    let (code, _, err) = reebcat(&["catalog", "index", s(&dir), "--check"]);
    assert_eq!(code, 2);
    assert!(err.contains("edges.idx") && err.contains("differs from the index its shards give"), "{err}");
    let (code, _, err) = reebcat(&["catalog", "index", s(&dir)]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(Index::load(&dir).unwrap().entries().unwrap().into_iter().cloned().collect::<Vec<_>>(), cat.entries);
    // Anything else in the index folder: --check names it, a build refuses to replace it.
    std::fs::write(dir.join("index/notes.txt"), "mine").unwrap();
    let (code, _, err) = reebcat(&["catalog", "index", s(&dir), "--check"]);
    assert!(code == 2 && err.contains("notes.txt"), "{err}");
    let (code, _, err) = reebcat(&["catalog", "index", s(&dir)]);
    assert!(code == 2 && err.contains("notes.txt"), "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("index/notes.txt")).unwrap(), "mine");
}

/// An index built from another manifest, of other shards, of another version,
/// or without its manifest is refused, naming the remedy.
#[test]
fn stale_and_incomplete_indexes_are_refused() {
    let cat = small();
    let stale = |dir: &Path| {
        let e = Index::load(dir).unwrap_err().to_string();
        assert!(e.contains("rebuild it with `reebcat catalog index"), "{e}");
        e
    };
    // The manifest changed (the same catalogue, written again as compact JSON).
    let dir = indexed_split(&cat, "stale");
    let m: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    std::fs::write(dir.join("manifest.json"), serde_json::to_string(&m).unwrap()).unwrap();
    assert!(stale(&dir).contains("stale"));
    let (code, _, err) = reebcat(&["show", &cat.entries[0].id, "--catalog", s(&dir)]);
    assert!(code == 2 && err.contains("stale"), "{err}");
    // A rebuild makes it answer again.
    indexed::build(&dir).unwrap();
    assert!(error_of(&dir, &cat).is_none());
    // A table record of another shard, another count, a missing table.
    let mut im = index_manifest(&dir);
    im.tables[0].shard_sha256 = "0".repeat(64);
    write_index_manifest(&dir, &im);
    assert!(stale(&dir).contains("stale"));
    let mut im2 = im.clone();
    im2.tables.pop();
    write_index_manifest(&dir, &im2);
    assert!(stale(&dir).contains("tables for the manifest's"));
    let mut im3 = im.clone();
    im3.version = 99;
    write_index_manifest(&dir, &im3);
    assert!(stale(&dir).contains("version 99"));
    std::fs::remove_file(dir.join("index/index.json")).unwrap();
    assert!(stale(&dir).contains("incomplete"));
}

/// A table's file is a regular file inside the catalogue's folder of exactly its
/// recorded size, as a shard is.
#[test]
#[cfg(unix)]
fn table_files_are_regular_files_of_the_folder() {
    let cat = small();
    let dir = indexed_split(&cat, "files");
    let id = cat.entries.iter().find(|e| e.kind == Kind::Edge).unwrap().id.clone();
    let ask = |dir: &Path| Index::load(dir).and_then(|i| i.entry(&id).map(|_| ())).map_err(|e| e.to_string());
    let good = index_manifest(&dir);
    for (file, says) in [("../manifest.json", "must be a path inside"), ("/etc/passwd", "must be a path inside"), ("gone.idx", "missing")] {
        let mut im = good.clone();
        im.tables[0].file = file.into();
        write_index_manifest(&dir, &im);
        let e = ask(&dir).unwrap_err();
        assert!(e.contains(says), "{file}: {e}");
    }
    // A symlink leading out of the folder, a wrong size.
    let outside = dir.parent().unwrap().join("edges-copy.idx");
    std::fs::copy(dir.join("index/edges.idx"), &outside).unwrap();
    std::os::unix::fs::symlink(&outside, dir.join("index/out.idx")).unwrap();
    let mut im = good.clone();
    im.tables[0].file = "out.idx".into();
    write_index_manifest(&dir, &im);
    assert!(ask(&dir).unwrap_err().contains("outside the catalogue's folder"));
    std::fs::remove_file(dir.join("index/out.idx")).unwrap();
    let mut im = good.clone();
    im.tables[0].bytes += 1;
    write_index_manifest(&dir, &im);
    let e = ask(&dir).unwrap_err();
    assert!(e.contains("edges.idx") && e.contains("bytes"), "{e}");
    write_index_manifest(&dir, &good);
    ask(&dir).unwrap();
}

// ------------------------------------------------------------ the manifest's site counts

/// `catalog summary` of the split form reads its manifest alone (every shard may
/// be gone), and prints what the whole catalogue gives; site counts edited in the
/// manifest are refused by every load of the shard and by the index build.
#[test]
fn the_summary_of_the_split_form_needs_the_manifest_alone() {
    let cat = small();
    let d = scratch("index", "summary");
    let file = d.join("cat.json");
    catalog::json::save(&file, &cat).unwrap();
    let dir = d.join("split");
    shards::split(&cat, &dir).unwrap();
    let (_, whole, _) = reebcat(&["catalog", "summary", s(&file), "--json"]);
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "gz") {
            std::fs::remove_file(p).unwrap();
        }
    }
    let (code, split, err) = reebcat(&["catalog", "summary", s(&dir), "--json"]);
    assert_eq!(code, 0, "{err}");
    let strip = |t: &str| {
        let mut v: Value = serde_json::from_str(t).unwrap();
        v["file"] = Value::Null;
        v
    };
    assert_eq!(strip(&split), strip(&whole));
    // Edited counts.
    shards::split(&cat, &dir).unwrap();
    let text = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    let mut m: Value = serde_json::from_str(&text).unwrap();
    let first = &mut m["shards"][0]["sites"][0]["classes"];
    *first = (first.as_u64().unwrap() + 1).into();
    std::fs::write(dir.join("manifest.json"), serde_json::to_string_pretty(&m).unwrap()).unwrap();
    let e = shards::load(&dir, &|_, _| true).unwrap_err().to_string();
    assert!(e.contains("edges.json.gz") && e.contains("site counts"), "{e}");
    let e = indexed::build(&dir).unwrap_err().to_string();
    assert!(e.contains("site counts"), "{e}");
}

/// The build is deterministic and checks the whole catalogue's content hash.
#[test]
fn the_build_is_deterministic_and_checks_the_content_hash() {
    let cat = small();
    let a = indexed_split(&cat, "det-a");
    let b = indexed_split(&cat, "det-b");
    for t in index_manifest(&a).tables {
        assert_eq!(std::fs::read(a.join("index").join(&t.file)).unwrap(), std::fs::read(b.join("index").join(&t.file)).unwrap());
    }
    assert_eq!(std::fs::read(a.join("index/index.json")).unwrap(), std::fs::read(b.join("index/index.json")).unwrap());
    // A manifest whose content hash is not its shards' is refused by the build.
    let text = std::fs::read_to_string(a.join("manifest.json")).unwrap();
    let mut m: Value = serde_json::from_str(&text).unwrap();
    m["content_sha256"] = "0".repeat(64).into();
    std::fs::write(a.join("manifest.json"), serde_json::to_string_pretty(&m).unwrap()).unwrap();
    let e = indexed::build(&a).unwrap_err().to_string();
    assert!(e.contains("content hash mismatch"), "{e}");
}

/// `reebcat catalog split` writes the index with the shards; `show`, `lookup` and
/// `classify` answer from it as from the single file.
#[test]
fn the_cli_answers_from_the_index_as_from_the_file() {
    let cat = small();
    let d = scratch("index", "cli");
    let file = d.join("cat.json");
    catalog::json::save(&file, &cat).unwrap();
    let dir = d.join("split");
    let (code, out, err) = reebcat(&["catalog", "split", s(&file), "--out", s(&dir)]);
    assert_eq!(code, 0, "{err}");
    assert!(dir.join("index/index.json").is_file(), "{out}");
    let v5 = cat.entries.iter().find(|e| e.kind == Kind::Vertex && e.n == Some(5)).unwrap();
    let marked = cat.entries.iter().find(|e| e.kind == Kind::BoundaryVertex).unwrap();
    let queries: [Vec<&str>; 4] = [
        vec!["show", &v5.id, "--json"],
        vec!["lookup", "--signature", &v5.signature.text, "--json"],
        vec!["lookup", "--signature", &marked.signature.text, "--json"],
        vec!["lookup", "--edge", "2", "--pairing", "0-1,2-3", "--json"],
    ];
    for q in &queries {
        let run = |c: &Path| reebcat(&[&q[..], &["--catalog", s(c)]].concat());
        let (a, b) = (run(&file), run(&dir));
        assert_eq!(a.0, 0, "{q:?}: {}", a.2);
        assert_eq!(a, b, "{q:?}");
    }
}

// ------------------------------------------------------------ installing the catalogue

/// Issue 26, item 4: `reebcat catalog install` copies a split catalogue with every
/// shard checked and builds its index there; a binary away from any build tree
/// (as `cargo install` leaves it) finds the catalogue installed in its prefix's
/// `share/reebcat/catalogue` or in the user's data folder, from any working
/// directory. A tampered shard installs nothing, and a folder of the user's is
/// not replaced.
#[test]
fn an_installed_catalogue_is_found_by_a_binary_away_from_its_build_tree() {
    let cat = small();
    let d = scratch("index", "install");
    let src = d.join("src");
    shards::split(&cat, &src).unwrap();
    let prefix = d.join("prefix");
    let share = prefix.join("share/reebcat/catalogue");
    let (code, out, err) = reebcat(&["catalog", "install", s(&src), "--to", s(&share)]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("installed") && share.join("index/index.json").is_file(), "{out}");
    assert_eq!(std::fs::read(share.join("manifest.json")).unwrap(), std::fs::read(src.join("manifest.json")).unwrap());
    // The installed copy answers through its index, as the source does in memory.
    let installed = Index::load(&share).unwrap();
    assert!(installed.note().is_none());
    assert_eq!(installed.entries().unwrap().into_iter().cloned().collect::<Vec<_>>(), cat.entries);
    // A copy of the binary in PREFIX/bin, run from elsewhere, with no catalogue in
    // the environment or the user's data folder.
    std::fs::create_dir_all(prefix.join("bin")).unwrap();
    let bin = prefix.join("bin/reebcat");
    std::fs::copy(env!("CARGO_BIN_EXE_reebcat"), &bin).unwrap();
    let away = d.join("elsewhere");
    std::fs::create_dir_all(&away).unwrap();
    let v5 = cat.entries.iter().find(|e| e.kind == Kind::Vertex && e.n == Some(5)).unwrap();
    let run = |data: &Path, args: &[&str]| {
        let out = std::process::Command::new(&bin)
            .args(args)
            .current_dir(&away)
            .env_remove("REEBCAT_CATALOG")
            .env("XDG_DATA_HOME", data)
            .output()
            .unwrap();
        (out.status.code(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
    };
    let show = |data: &Path| run(data, &["show", &v5.id, "--json"]);
    let (code, out, err) = show(&d.join("no-data"));
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains(&v5.id) && err.is_empty(), "{out}{err}");
    // The catalogue read is the installed one, not the source tree's (edge degree
    // 20): an edge of type 4 is beyond its edge degree 6.
    let (code, out, err) = run(&d.join("no-data"), &["lookup", "--edge", "4", "--pairing", "0-1,2-3,4-5,6-7"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("beyond the catalogue's edge degree 6"), "{out}");
    // Installed into the user's data folder (the default of `--to`), it comes first.
    let data = d.join("data");
    // (Another catalogue: vertex degree 4 only, so without the entry shown.)
    let bounds = Bounds { vertex_degree: 4, edge_degree: 4, crossing_type: 2, ..Bounds::default() };
    let other = catalog::build::enumerate(&Config { bounds, part: None, force: true, method: Default::default() }, &|_, _| {}).unwrap();
    let other_src = d.join("other");
    shards::split(&other, &other_src).unwrap();
    let (code, _, err) = cli_support::reebcat_env(&["catalog", "install", s(&other_src)], &[("XDG_DATA_HOME", &data)]);
    assert_eq!(code, 0, "{err}");
    assert!(data.join("reebcat/catalogue/index/index.json").is_file());
    let (code, _, err) = show(&data);
    assert!(code == Some(2) && err.contains("no entry") && err.contains("reebcat/catalogue"), "{err}");
    // A tampered shard installs nothing; a folder of the user's is not replaced.
    let shard = src.join("edges.json.gz");
    let mut bytes = std::fs::read(&shard).unwrap();
    let last = bytes.len() - 1;
    bytes[last] ^= 1;
    std::fs::write(&shard, &bytes).unwrap();
    let before = std::fs::read(share.join("index/index.json")).unwrap();
    let (code, _, err) = reebcat(&["catalog", "install", s(&src), "--to", s(&share)]);
    assert!(code == 2 && err.contains("edges.json.gz") && err.contains("SHA-256"), "{err}");
    assert_eq!(std::fs::read(share.join("index/index.json")).unwrap(), before);
    let mine = d.join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("notes.txt"), "mine").unwrap();
    let (code, _, err) = reebcat(&["catalog", "install", s(&other_src), "--to", s(&mine)]);
    assert!(code == 2 && err.contains("notes.txt"), "{err}");
    assert!(mine.join("notes.txt").is_file());
}
