//! The browsable site's kind menu (issue 26, item 6): the page builds its kind menu
//! from the kinds of the chunks listed in `data/index.js`, so every kind of the
//! catalogue must have chunks of its own, and every chunk must hold only entries of
//! the kind it is listed under (boundary edges were filed under "edge"). Checked on
//! a small catalogue holding all nine kinds, against the entries' own kinds as
//! each entry's HTML states them.

use std::collections::{BTreeMap, BTreeSet};

use reebcat::catalog::{build, html, Bounds, Catalogue, Kind};
use reebcat::enumerate::Config;

/// Every kind with small bounds: a few hundred entries, seconds to enumerate.
fn every_kind() -> Catalogue {
    let bounds = Bounds {
        vertex_degree: 5,
        edge_degree: 4,
        crossing_type: 2,
        edge_boundary_type: 2,
        crossing_boundary_points: 8,
        boundary_edge_sides: 4,
        boundary_crossing_points: 6,
        vertex_boundary_degree: 5,
        boundary_vertex_degree: 4,
    };
    let cfg = Config { bounds, part: None, force: true, method: Default::default() };
    build::enumerate(&cfg, &|_, _| {}).expect("every kind enumerates")
}

/// The value of `"key":'…'` (a string, as the site quotes them), `"key":"…"` or
/// `"key":N` in one line of `data/index.js`.
fn field<'a>(line: &'a str, key: &str) -> &'a str {
    let rest = line.split(&format!("\"{key}\":")).nth(1).unwrap_or_else(|| panic!("no {key} in {line}"));
    match rest.chars().next() {
        Some(q @ ('\'' | '"')) => {
            let body = &rest[1..];
            &body[..body.find(q).unwrap()]
        }
        _ => &rest[..rest.find([',', '}']).unwrap()],
    }
}

#[test]
fn the_kind_menu_lists_every_kind_and_each_chunk_holds_its_own_kind() {
    let cat = every_kind();
    let mut want: BTreeMap<&str, usize> = BTreeMap::new();
    for e in &cat.entries {
        *want.entry(e.kind.as_str()).or_default() += 1;
    }
    let all: BTreeSet<&str> = [
        Kind::Edge,
        Kind::Crossing,
        Kind::Vertex,
        Kind::EdgeBoundary,
        Kind::CrossingBoundary,
        Kind::VertexBoundary,
        Kind::BoundaryVertex,
        Kind::BoundaryEdge,
        Kind::BoundaryCrossing,
    ]
    .into_iter()
    .map(Kind::as_str)
    .collect();
    assert_eq!(want.keys().copied().collect::<BTreeSet<_>>(), all, "the test catalogue holds every kind");

    let files: BTreeMap<String, String> = html::site(&cat).into_iter().collect();
    let index = &files["data/index.js"];
    let chunks: Vec<&str> = index.lines().filter(|l| l.starts_with("{\"file\":")).collect();
    let mut got: BTreeMap<&str, usize> = BTreeMap::new();
    let mut menu: Vec<&str> = Vec::new();
    for c in &chunks {
        let (file, kind, count) = (field(c, "file"), field(c, "kind"), field(c, "count").parse::<usize>().unwrap());
        // The entries' HTML says its kind: every one in the chunk is of the chunk's kind.
        let body = &files[file];
        let kinds: Vec<&str> = body.split("data-kind=\"").skip(1).map(|r| &r[..r.find('"').unwrap()]).collect();
        assert_eq!(kinds.len(), count, "{file}");
        assert!(kinds.iter().all(|&k| k == kind), "{file} is listed as {kind} but holds {kinds:?}");
        *got.entry(kind).or_default() += count;
        if !menu.contains(&kind) {
            menu.push(kind);
        }
    }
    assert_eq!(got, want, "entries per kind in the site's chunks");
    // The menu's order is the catalogue's: the closed kinds first.
    assert_eq!(&menu[..3], ["edge", "crossing", "vertex"]);
    assert_eq!(menu.len(), 9);
}
