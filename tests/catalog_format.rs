//! The catalogue file format: the JSON Schema of catalog/v1/, load errors, and
//! exact round trips of both forms.
//!
//! The schema check uses a small validator written here for the keywords the
//! schema uses (the `jsonschema` crate would add a large dependency tree to build
//! on a 2-core machine); it refuses any keyword it does not implement, so the
//! schema cannot silently use one it ignores.

use std::path::{Path, PathBuf};

use reebcat::catalog::{codec, json, Bounds, Catalogue};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::Config;
use reebcat::Error;
use serde_json::Value;

fn small() -> Catalogue {
    let bounds = Bounds {
        vertex_degree: 5,
        edge_degree: 6,
        crossing_type: 2,
        edge_boundary_type: 0,
        crossing_boundary_points: 0,
        boundary_edge_sides: 0,
        boundary_crossing_points: 0,
        vertex_boundary_degree: 0,
        boundary_vertex_degree: 0,
    };
    run(
        &Config {
            bounds,
            part: None,
            force: false,
            method: Default::default(),
        },
        &|_, _| {},
    )
    .expect("enumeration runs")
}

// ---------- a minimal JSON Schema (draft 2020-12) validator ----------

const KNOWN: [&str; 16] = [
    "$schema",
    "$id",
    "title",
    "description",
    "$defs",
    "$ref",
    "type",
    "required",
    "properties",
    "additionalProperties",
    "items",
    "enum",
    "const",
    "minimum",
    "minItems",
    "maxItems",
];

fn type_ok(t: &str, v: &Value) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "integer" => v.is_u64() || v.is_i64(),
        "number" => v.is_number(),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        _ => panic!("unknown type {t}"),
    }
}

fn validate(root: &Value, schema: &Value, v: &Value, at: &str) -> Result<(), String> {
    let s = schema.as_object().expect("schemas are objects");
    for k in s.keys() {
        assert!(
            KNOWN.contains(&k.as_str()),
            "schema keyword {k} is not implemented by this validator"
        );
    }
    if let Some(r) = s.get("$ref") {
        let name = r
            .as_str()
            .and_then(|r| r.strip_prefix("#/$defs/"))
            .expect("local $defs refs only");
        return validate(root, &root["$defs"][name], v, at);
    }
    if let Some(t) = s.get("type") {
        let ok = match t {
            Value::String(t) => type_ok(t, v),
            Value::Array(ts) => ts
                .iter()
                .any(|t| type_ok(t.as_str().expect("type name"), v)),
            _ => panic!("bad type"),
        };
        if !ok {
            return Err(format!("{at}: {v} is not of type {t}"));
        }
    }
    if let Some(c) = s.get("const") {
        if c != v {
            return Err(format!("{at}: {v} != const {c}"));
        }
    }
    if let Some(Value::Array(e)) = s.get("enum") {
        if !e.contains(v) {
            return Err(format!("{at}: {v} not in {e:?}"));
        }
    }
    if let (Some(min), Some(x)) = (s.get("minimum").and_then(Value::as_i64), v.as_i64()) {
        if x < min {
            return Err(format!("{at}: {x} < minimum {min}"));
        }
    }
    if let Value::Object(o) = v {
        for r in s
            .get("required")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            let r = r.as_str().expect("required names");
            if !o.contains_key(r) {
                return Err(format!("{at}: required field {r} missing"));
            }
        }
        let props = s.get("properties").and_then(Value::as_object);
        for (k, x) in o {
            match props.and_then(|p| p.get(k)) {
                Some(ps) => validate(root, ps, x, &format!("{at}.{k}"))?,
                None => {
                    if s.get("additionalProperties") == Some(&Value::Bool(false)) {
                        return Err(format!("{at}: unexpected field {k}"));
                    }
                }
            }
        }
    }
    if let Value::Array(a) = v {
        if let Some(n) = s.get("minItems").and_then(Value::as_u64) {
            if (a.len() as u64) < n {
                return Err(format!("{at}: fewer than {n} items"));
            }
        }
        if let Some(n) = s.get("maxItems").and_then(Value::as_u64) {
            if (a.len() as u64) > n {
                return Err(format!("{at}: more than {n} items"));
            }
        }
        if let Some(it) = s.get("items") {
            for (i, x) in a.iter().enumerate() {
                validate(root, it, x, &format!("{at}[{i}]"))?;
            }
        }
    }
    Ok(())
}

fn schema() -> Value {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/catalogue.schema.json");
    serde_json::from_str(&std::fs::read_to_string(p).expect("schema file")).expect("schema is JSON")
}

#[test]
fn fresh_catalogue_validates_against_the_schema() {
    let s = schema();
    assert_eq!(s["$schema"], "https://json-schema.org/draft/2020-12/schema");
    let v: Value = serde_json::from_str(&json::to_json(&small())).unwrap();
    validate(&s, &s, &v, "$").unwrap();
}

#[test]
fn schema_rejects_broken_catalogues() {
    let s = schema();
    let good: Value = serde_json::from_str(&json::to_json(&small())).unwrap();
    let mut v = good.clone();
    v["entries"][0].as_object_mut().unwrap().remove("sheets");
    assert!(validate(&s, &s, &v, "$").unwrap_err().contains("sheets"));
    let mut v = good.clone();
    v["entries"][0]["kind"] = "face".into();
    assert!(validate(&s, &s, &v, "$").is_err());
    let mut v = good.clone();
    v["entries"][0]["transitions"][0]["regular"] = 1.into();
    assert!(validate(&s, &s, &v, "$").is_err());
    let mut v = good.clone();
    v["schema_version"] = 1.into();
    assert!(validate(&s, &s, &v, "$").is_err());
    let mut v = good;
    v["entries"][0]["extra"] = 1.into();
    assert!(validate(&s, &s, &v, "$").unwrap_err().contains("extra"));
}

/// The published catalogue validates against the schema.
#[test]
fn published_catalogue_validates() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/catalogue.json");
    let text = std::fs::read_to_string(&p).expect("catalog/v2/catalogue.json is committed");
    let s = schema();
    let v: Value = serde_json::from_str(&text).unwrap();
    validate(&s, &s, &v, "$").unwrap();
}

// ---------- load errors and round trips ----------

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("reebcat-catalog-format-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn catalog_error(path: &Path) -> String {
    match reebcat::catalog::load(path) {
        Err(Error::Catalog(m)) => {
            assert!(
                m.contains(&path.display().to_string()),
                "error names the file: {m}"
            );
            m
        }
        Err(e) => panic!("expected a catalogue error, got {e}"),
        Ok(_) => panic!("{} loaded", path.display()),
    }
}

#[test]
fn json_round_trips_byte_identically() {
    let c = small();
    let text = json::to_json(&c);
    let back = json::from_json(&text, "mem").unwrap();
    assert_eq!(back, c);
    assert_eq!(json::to_json(&back), text);
}

#[test]
fn binary_round_trips_exactly() {
    let c = small();
    let bytes = codec::encode(&c);
    assert!(codec::is_binary(&bytes));
    let back = codec::decode(&bytes, "mem").unwrap();
    assert_eq!(back, c);
    assert_eq!(codec::encode(&back), bytes);
    let p = tmp("rt.bin");
    codec::save(&p, &c).unwrap();
    assert_eq!(reebcat::catalog::load(&p).unwrap(), c);
}

#[test]
fn unknown_schema_version_is_refused() {
    let c = small();
    let p = tmp("v99.json");
    let text = json::to_json(&c).replacen("\"schema_version\": 2", "\"schema_version\": 99", 1);
    std::fs::write(&p, text).unwrap();
    assert!(catalog_error(&p).contains("schema version 99"));
    let mut bytes = codec::encode(&c);
    bytes[8..12].copy_from_slice(&99u32.to_le_bytes());
    let p = tmp("v99.bin");
    std::fs::write(&p, bytes).unwrap();
    assert!(catalog_error(&p).contains("schema version 99"));
}

#[test]
fn edited_multiplicity_breaks_the_hash() {
    let mut c = small();
    let p = tmp("edited.json");
    let sealed = c.content_sha256.clone();
    c.entries[3].multiplicity.orientable += 1;
    c.content_sha256 = sealed.clone();
    std::fs::write(&p, json::to_json(&c)).unwrap();
    assert!(catalog_error(&p).contains("content hash mismatch"));
    let p = tmp("edited.bin");
    std::fs::write(&p, codec::encode(&c)).unwrap();
    assert!(catalog_error(&p).contains("content hash mismatch"));
}

#[test]
fn truncated_files_are_refused() {
    let c = small();
    let text = json::to_json(&c);
    let p = tmp("half.json");
    std::fs::write(&p, &text[..text.len() / 2]).unwrap();
    assert!(catalog_error(&p).contains("truncated"));
    let bytes = codec::encode(&c);
    let p = tmp("half.bin");
    std::fs::write(&p, &bytes[..bytes.len() / 2]).unwrap();
    assert!(catalog_error(&p).contains("truncated"));
    let p = tmp("header.bin");
    std::fs::write(&p, &bytes[..10]).unwrap();
    catalog_error(&p);
}

#[test]
fn trailing_garbage_is_refused() {
    let c = small();
    let p = tmp("trail.json");
    std::fs::write(&p, json::to_json(&c) + "{}\n").unwrap();
    assert!(catalog_error(&p).contains("malformed"));
    let mut bytes = codec::encode(&c);
    bytes.extend_from_slice(b"xyz");
    let p = tmp("trail.bin");
    std::fs::write(&p, bytes).unwrap();
    assert!(catalog_error(&p).contains("3 trailing bytes"));
}

#[test]
fn resealed_malformed_graphs_are_refused() {
    // A file with a valid hash can still come from another program: an out-of-range
    // partner must be a load error, not a panic later.
    let mut c = small();
    let i = c
        .entries
        .iter()
        .position(|e| e.signature.graph.regular[0].nodes() > 0)
        .unwrap();
    c.entries[i].signature.graph.regular[0].right[0] = 99;
    json::seal(&mut c);
    let p = tmp("graph.json");
    std::fs::write(&p, json::to_json(&c)).unwrap();
    assert!(catalog_error(&p).contains("invalid signature graph"));
    let p = tmp("graph.bin");
    std::fs::write(&p, codec::encode(&c)).unwrap();
    assert!(catalog_error(&p).contains("invalid signature graph"));
    let mut c = small();
    c.entries[1].id = c.entries[0].id.clone();
    json::seal(&mut c);
    let p = tmp("dup.json");
    std::fs::write(&p, json::to_json(&c)).unwrap();
    assert!(catalog_error(&p).contains("duplicate id"));
}

/// docs/CATALOG.md names every field the schema has.
#[test]
fn every_schema_field_is_documented() {
    let s = schema();
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/CATALOG.md"))
            .unwrap();
    let mut objects: Vec<&Value> = vec![&s];
    objects.extend(s["$defs"].as_object().unwrap().values());
    let mut missing = Vec::new();
    for o in objects {
        for k in o["properties"]
            .as_object()
            .into_iter()
            .flat_map(|p| p.keys())
        {
            if !doc.contains(&format!("`{k}`")) {
                missing.push(k.clone());
            }
        }
    }
    assert!(missing.is_empty(), "undocumented fields: {missing:?}");
}

/// The published catalogue loads (hash and structure checks) in both forms, and a
/// fresh enumeration reproduces its vertex entries up to degree 7 (the full check is
/// `reebcat catalog verify catalog/v2/catalogue.json`, minutes long).
#[test]
fn published_catalogue_reproduces_in_part() {
    use reebcat::catalog::verify::{verify, VerifyOptions};
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2");
    let cat = reebcat::catalog::load(&dir.join("catalogue.json")).unwrap();
    let bin = reebcat::catalog::load(&dir.join("catalogue.bin")).unwrap();
    assert_eq!(cat, bin);
    let opts = VerifyOptions { subset: Some(reebcat::catalog::Kind::Vertex), max_vertex_degree: Some(7), certificates: None };
    verify(&cat, "catalog/v2/catalogue.json", &opts).unwrap();
}

/// The schema-1 catalogue still loads, in both forms, for inspection and
/// migration, refuses to serve as a current one, and every v1 class maps to at
/// least one v2 class (the mark only refines).
#[test]
fn the_v1_catalogue_loads_and_maps_into_v2() {
    use reebcat::catalog::json::Loaded;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let v1 = match reebcat::catalog::load_any(&root.join("catalog/v1/catalogue.json")).unwrap() {
        Loaded::V1(c) => c,
        Loaded::Current(_) => panic!("catalog/v1 is schema 1"),
    };
    let Loaded::V1(bin) = reebcat::catalog::load_any(&root.join("catalog/v1/catalogue.bin")).unwrap() else {
        panic!("catalog/v1/catalogue.bin is schema 1")
    };
    assert_eq!(v1, bin);
    let err = reebcat::catalog::load(&root.join("catalog/v1/catalogue.json")).unwrap_err().to_string();
    assert!(err.contains("predates the singular-node mark"), "{err}");
    let v2 = reebcat::catalog::load(&root.join("catalog/v2/catalogue.json")).unwrap();
    let map = reebcat::catalog::legacy::id_map(&v1, &v2);
    assert_eq!(map.len(), v1.entries.len());
    assert!(map.iter().all(|m| !m.ids.is_empty()));
    let targets: std::collections::BTreeSet<&String> = map.iter().flat_map(|m| &m.ids).collect();
    // Schema 1 has no boundary kinds: every closed v2 entry comes from one v1 entry.
    let closed = v2.entries.iter().filter(|e| !e.kind.is_marked()).count();
    assert_eq!(targets.len(), closed, "every closed v2 entry comes from one v1 entry");
    assert!(closed < v2.entries.len(), "the published v2 has boundary kinds");
    assert!(map.iter().any(|m| m.ids.len() > 1), "some v1 class splits");
}
