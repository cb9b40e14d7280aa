//! Issue 27, items 11, 13 and 15: what the CLI answers about entries and bounds.
//! `simplify` on a boundary entry answers by the marked rule as `show` does; `show` names
//! an edge of `∂M` by its type `b<j>`, not by its label's byte; `enumerate`
//! refuses bounds whose vertex entries would name edge entries the file lacks.

mod cli_support;

use std::path::{Path, PathBuf};

use cli_support::{reebcat, s, scratch};

use reebcat::catalog::build::enumerate as run;
use reebcat::catalog::{json, Bounds, Catalogue, Kind};
use reebcat::enumerate::Config;




/// A small catalogue with interior edges reaching `∂M` and edges of `∂M`, saved.
fn boundary_catalogue(d: &Path) -> (Catalogue, PathBuf) {
    let bounds = Bounds { vertex_degree: 4, edge_degree: 4, edge_boundary_type: 2, boundary_edge_sides: 2, ..Bounds::default() };
    let cat = run(&Config { bounds, part: None, force: false, method: Default::default() }, &|_, _| {}).unwrap();
    let p = d.join("cat.json");
    json::save(&p, &cat).unwrap();
    (cat, p)
}

/// Item 11: `simplify EB2-… --sheet R0.0` said "permitted" (the removal rule run on
/// the graph without its marks). Since the marked rule is decided
/// (proofs/simplification.md), `simplify` answers with it: what the entry's
/// stored transition says, which `show` prints too.
#[test]
fn simplify_of_a_boundary_entry_answers_by_the_marked_rule() {
    let d = scratch("answers", "simplify");
    let (cat, p) = boundary_catalogue(&d);
    let marked: Vec<_> = cat.entries.iter().filter(|e| e.kind.is_marked() && e.sheets.iter().any(|&x| x > 0)).collect();
    assert!(marked.iter().any(|e| e.kind == Kind::EdgeBoundary) && marked.iter().any(|e| e.kind == Kind::BoundaryEdge));
    let (mut permitted, mut refused) = (0, 0);
    for e in marked {
        assert!(!e.transitions.is_empty(), "{}", e.id);
        let (_, shown, _) = reebcat(&["show", &e.id, "--catalog", s(&p)]);
        assert!(!shown.contains("not decided"), "{shown}");
        for t in &e.transitions {
            let sheet = format!("R{}.{}", t.region, t.node);
            let (code, out, err) = reebcat(&["simplify", &e.id, "--sheet", &sheet, "--catalog", s(&p), "--json"]);
            assert_eq!(code, 0, "{err}");
            let v: serde_json::Value = serde_json::from_str(&out).unwrap();
            // The command's answer is the catalogue's transition (marks and all).
            assert_eq!(v["permitted"], t.permitted(), "{} {sheet}: {out}", e.id);
            let ids: Vec<&str> = v["entries"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
            assert_eq!(ids, t.result, "{} {sheet}: {out}", e.id);
            assert_eq!(v["result"] == "regular sheet", t.regular, "{} {sheet}: {out}", e.id);
            let (_, text, _) = reebcat(&["simplify", &e.id, "--sheet", &sheet, "--catalog", s(&p)]);
            assert!(!text.contains("not decided") && text.contains("permitted"), "{text}");
            assert!(shown.contains(&format!("remove {sheet}: ")), "{shown}");
            if t.permitted() {
                permitted += 1;
            } else {
                refused += 1;
            }
        }
    }
    assert!(permitted > 0 && refused > 0, "{permitted} permitted, {refused} not");
    // A sheet the entry lacks is still an input error.
    let e = cat.entries.iter().find(|e| e.kind == Kind::EdgeBoundary).unwrap();
    let (code, _, err) = reebcat(&["simplify", &e.id, "--sheet", "R9.9", "--catalog", s(&p)]);
    assert_eq!(code, 2, "{err}");
}

/// Item 15: `show BE0-…` printed "edge of type 128" (the boundary bit of the label).
#[test]
fn show_names_edges_of_the_boundary_by_their_type() {
    let d = scratch("answers", "show");
    let (cat, p) = boundary_catalogue(&d);
    for e in cat.entries.iter().filter(|e| e.kind == Kind::BoundaryEdge) {
        let (code, out, err) = reebcat(&["show", &e.id, "--catalog", s(&p)]);
        assert_eq!(code, 0, "{err}");
        let j = e.k.unwrap();
        assert!(out.contains(&format!("edge of the boundary of type b{j}")), "{out}");
        assert!(!out.contains("type 128") && !out.contains("type 130"), "{out}");
    }
}

/// Item 13: `enumerate --vertex-degree 5 --edge-degree 0` wrote vertex entries
/// `equivalent_to` edge ids the file lacks. Such bounds are refused, saying why;
/// the least edge degree accepted keeps every reference resolvable.
#[test]
fn enumerate_refuses_bounds_that_leave_equivalent_to_unresolved() {
    let d = scratch("answers", "bounds");
    let out = d.join("c.json");
    let (code, _, err) = reebcat(&["enumerate", "--vertex-degree", "5", "--edge-degree", "0", "-q", "--out", s(&out)]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--edge-degree 4") && err.contains("equivalent_to"), "{err}");
    assert!(!out.exists());
    for (v, e) in [("4", "0"), ("5", "4"), ("7", "6")] {
        let (code, _, err) = reebcat(&[
            "enumerate", "--vertex-degree", v, "--edge-degree", e, "--crossing-type", "0", "-q", "--out", s(&out),
        ]);
        assert_eq!(code, 0, "{v}/{e}: {err}");
        let cat = reebcat::catalog::load(&out).unwrap();
        let ids: std::collections::HashSet<&str> = cat.entries.iter().map(|e| e.id.as_str()).collect();
        for x in cat.entries.iter().filter_map(|e| e.equivalent_to.as_deref()) {
            assert!(ids.contains(x), "{v}/{e}: equivalent_to {x} is not in the file");
        }
    }
    // One below the least accepted edge degree at degree 7 is refused.
    let (code, _, err) =
        reebcat(&["enumerate", "--vertex-degree", "7", "--edge-degree", "5", "-q", "--out", s(&out)]);
    assert_eq!(code, 2, "{err}");
}

/// Item 10: the parts of `enumerate --vertex-degree 5 --vertex-boundary-degree 5`
/// were refused by `catalog merge` ("total multiplicity 150, but the certificates
/// count 276": a part's closed vertex row of a shared degree is its share only).
/// They now merge byte for byte into the single run's file.
#[test]
fn vertex_boundary_parts_merge_as_one_run() {
    let d = scratch("answers", "merge");
    let bounds = ["enumerate", "--vertex-degree", "5", "--vertex-boundary-degree", "5", "-q", "--out"];
    let whole = d.join("whole.json");
    assert_eq!(reebcat(&[&bounds[..], &[s(&whole)]].concat()).0, 0);
    for n in [2, 3] {
        let parts: Vec<PathBuf> = (1..=n).map(|i| d.join(format!("p{i}of{n}.json"))).collect();
        for (i, p) in parts.iter().enumerate() {
            let part = format!("{}/{n}", i + 1);
            let (code, _, err) = reebcat(&[&bounds[..], &[s(p), "--part", &part]].concat());
            assert_eq!(code, 0, "{err}");
        }
        let merged = d.join(format!("merged{n}.json"));
        let mut args = vec!["catalog", "merge"];
        args.extend(parts.iter().map(|p| s(p)));
        args.extend(["--out", s(&merged)]);
        let (code, _, err) = reebcat(&args);
        assert_eq!(code, 0, "{n} parts: {err}");
        assert_eq!(std::fs::read(&merged).unwrap(), std::fs::read(&whole).unwrap(), "{n} parts");
    }
}

/// Issue 26 item 3 (the Python package's `lookup(edge=k)` as the CLI's): `lookup
/// --edge K` without a pairing listed every class of type K beyond the file's edge
/// degree, but within it refused the empty pairing ("point 0 is unpaired"); now
/// it lists the type's entries from the file, in catalogue order.
#[test]
fn lookup_of_an_edge_type_without_a_pairing_lists_its_classes() {
    let cat = concat!(env!("CARGO_MANIFEST_DIR"), "/catalog/v2/catalogue.bin");
    let index = reebcat::catalog::lookup::Index::load(Path::new(cat)).unwrap();
    for k in [0u32, 2, 3] {
        let (code, out, err) = reebcat(&["lookup", "--catalog", cat, "--edge", &k.to_string(), "--json"]);
        assert_eq!(code, 0, "k = {k}: {err}");
        let got: Vec<String> = serde_json::from_str::<Vec<serde_json::Value>>(&out)
            .unwrap()
            .iter()
            .map(|e| e["id"].as_str().unwrap().to_string())
            .collect();
        let want: Vec<String> =
            index.entries().unwrap().into_iter().filter(|e| e.kind == Kind::Edge && e.k == Some(k)).map(|e| e.id.clone()).collect();
        assert!(!want.is_empty() && got == want, "k = {k}: {got:?}");
    }
}

/// Issue 26 item 5: `draw ID` without `--out` refused to run ("--out is
/// required"); it prints the SVG on standard output as every command prints.
#[test]
fn draw_without_out_prints_the_svg() {
    let cat = concat!(env!("CARGO_MANIFEST_DIR"), "/catalog/v2/catalogue.bin");
    let (code, out, err) = reebcat(&["draw", "E2-9c1df2e058", "--catalog", cat]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("<svg") || out.starts_with("<?xml"), "{}", &out[..out.len().min(80)]);
    assert!(out.trim_end().ends_with("</svg>"));
    let (_, to_dash, _) = reebcat(&["draw", "E2-9c1df2e058", "--catalog", cat, "--out", "-"]);
    assert_eq!(out, to_dash);
}
