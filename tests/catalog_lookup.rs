//! Lookup, simplification transitions, verify, certificate files and the page.

use std::collections::BTreeMap;
use std::path::PathBuf;

use reebcat::catalog::lookup::{sorted_sphere, Index};
use reebcat::catalog::simplify::{irreducible, remove_sheet, Removal};
use reebcat::catalog::verify::{verify, VerifyOptions};
use reebcat::catalog::{certfiles, draw, html, json, Bounds, Catalogue, Kind};
use reebcat::enumerate::edge::edge_signature;
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::{sphere_text, Config};
use reebcat::fiber::star::StarFiber;
use reebcat::pairing::for_each_matching;
use reebcat::signature::RawSignature;

fn catalogue(vertex_degree: u32) -> Catalogue {
    let bounds = Bounds {
        vertex_degree,
        edge_degree: 8,
        crossing_type: 3,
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

fn pairing_text(o: &[u8]) -> String {
    (0..o.len())
        .filter(|&x| (x as u8) < o[x])
        .map(|x| format!("{x}-{}", o[x]))
        .collect::<Vec<_>>()
        .join(",")
}

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "reebcat-catalog-lookup-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every labelled configuration of degree <= 5, looked up through the text API
/// (sphere text, DTP word, pairing text), lands in exactly one vertex entry of its
/// degree, and the per-entry counts are the multiplicities — counted here over all
/// labelled canonical DTPs, not over orbits as the enumeration does.
#[test]
fn every_vertex_configuration_is_found_with_its_multiplicity() {
    let idx = Index::new(catalogue(5));
    for n in 4..=5usize {
        let mut hits: BTreeMap<String, u64> = BTreeMap::new();
        let mut regular = 0u64;
        for s in reebcat::sphere::generate::all_spheres(n) {
            let text = sphere_text(&s);
            let sorted = sorted_sphere(&s).unwrap();
            reebcat::dtp::for_each_canonical(n, |d| {
                let exits = StarFiber::new(&sorted, d).n_exits();
                let word = d.to_string();
                for_each_matching(exits, |o| {
                    let found = idx.by_vertex(&text, &word, &pairing_text(o)).unwrap();
                    let mine: Vec<_> = found
                        .iter()
                        .filter(|e| e.kind == Kind::Vertex && e.n == Some(n as u32))
                        .collect();
                    if found.is_empty() {
                        regular += 1;
                    } else {
                        assert_eq!(mine.len(), 1, "one vertex entry of degree {n}");
                        *hits.entry(mine[0].id.clone()).or_default() += 1;
                    }
                });
            });
        }
        let cat = catalogue(5);
        let want: BTreeMap<String, u64> = cat
            .entries
            .iter()
            .filter(|e| e.kind == Kind::Vertex && e.n == Some(n as u32))
            .map(|e| {
                (
                    e.id.clone(),
                    e.multiplicity.orientable + e.multiplicity.non_orientable,
                )
            })
            .collect();
        assert_eq!(hits, want, "n = {n}");
        let cert = cat
            .certificates
            .vertices
            .iter()
            .find(|v| v.n == n as u32)
            .unwrap();
        assert_eq!(regular, cert.jacobi_free);
    }
}

#[test]
fn every_edge_pairing_is_found_with_its_multiplicity() {
    let idx = Index::new(catalogue(4));
    for k in 2..=4u32 {
        let mut hits: BTreeMap<String, u64> = BTreeMap::new();
        for_each_matching(2 * k as usize, |o| {
            let found = idx.by_edge(k, &pairing_text(o)).unwrap();
            let edges: Vec<_> = found.iter().filter(|e| e.kind == Kind::Edge).collect();
            assert_eq!(edges.len(), 1);
            *hits.entry(edges[0].id.clone()).or_default() += 1;
        });
        let want: BTreeMap<String, u64> = idx
            .entries()
            .unwrap()
            .into_iter()
            .filter(|e| e.kind == Kind::Edge && e.k == Some(k))
            .map(|e| {
                (
                    e.id.clone(),
                    e.multiplicity.orientable + e.multiplicity.non_orientable,
                )
            })
            .collect();
        assert_eq!(hits, want, "k = {k}");
    }
    assert!(idx.by_edge(1, "0-1").unwrap().is_empty());
    assert!(idx.by_edge(2, "0-1").is_err());
}

/// A class appears as every entry with its signature: the 1-2 edge of type 2 and
/// the vertices equivalent to it, whatever labelling the query uses.
#[test]
fn signature_queries_return_every_entry_of_the_class() {
    let idx = Index::new(catalogue(6));
    let raw = edge_signature(2, 2, 1); // "above 2, below 1": not the canonical orientation
    let found = idx.by_signature(&raw).unwrap();
    let kinds: Vec<(Kind, Option<u32>)> = found.iter().map(|e| (e.kind, e.n)).collect();
    assert_eq!(
        kinds,
        vec![
            (Kind::Edge, None),
            (Kind::Vertex, Some(5)),
            (Kind::Vertex, Some(6))
        ]
    );
    for e in &found[1..] {
        assert_eq!(e.equivalent_to.as_deref(), Some(found[0].id.as_str()));
    }
    // Every entry is found from its own text, from a rotated and reversed copy, and from JSON.
    for e in idx.entries().unwrap() {
        let g = &e.signature.graph;
        let moved = g.rotated(1 % g.m()).reversed();
        assert!(idx.by_signature(&moved).unwrap().iter().any(|f| f.id == e.id));
        assert!(idx
            .by_text(&e.signature.text)
            .unwrap()
            .iter()
            .any(|f| f.id == e.id));
        let via_json: RawSignature =
            serde_json::from_str(&serde_json::to_string(&moved).unwrap()).unwrap();
        assert!(idx.by_signature(&via_json).unwrap().iter().any(|f| f.id == e.id));
    }
    assert!(idx.by_text("R[0-0] J7:1 R[0-0] J7:1").unwrap().is_empty());
    assert!(idx.by_text("R[0-3] J2:1").is_err());
}

/// The representative input of every vertex entry reproduces it through lookup.
/// Ignored until the engine numbers the representative's exit triangles in the
/// sorted-triangle order that its `domain` text implies (see docs/CATALOG.md).
#[test]
fn vertex_representatives_reproduce_their_entries() {
    let idx = Index::new(catalogue(6));
    for e in idx
        .entries()
        .unwrap()
        .into_iter()
        .filter(|e| e.kind == Kind::Vertex)
    {
        let r = &e.representative;
        let p: Vec<String> = r.pairing.iter().map(|[a, b]| format!("{a}-{b}")).collect();
        let found = idx.by_vertex(&r.domain, &r.dtp, &p.join(",")).unwrap();
        assert!(found.iter().any(|f| f.id == e.id), "{}", e.id);
    }
}

// ---------- simplification ----------

/// The catalogue's transitions look results up by fixed-order keys
/// (`simplify::add_transitions`); a second computation looks each result's
/// canonical form up among the entries' signatures.
#[test]
fn transitions_equal_lookups_by_canonical_form() {
    let cat = catalogue(7);
    let ids = reebcat::catalog::simplify::ids_by_signature(&cat.entries);
    let mut with_result = 0;
    for e in &cat.entries {
        let direct = reebcat::catalog::simplify::transitions_of(&e.signature.graph, &|g| {
            ids.get(g).cloned().unwrap_or_default()
        });
        assert_eq!(direct, e.transitions, "{}", e.id);
        with_result += direct.iter().filter(|t| !t.result.is_empty()).count();
    }
    assert!(with_result > 100, "the check looks results up: {with_result}");
}

#[test]
fn transitions_of_hand_checked_entries() {
    let cat = catalogue(5);
    let idx = Index::new(cat.clone());
    let by_text = |t: &str| idx.by_text(t).unwrap();
    // Edge k = 2, 1-2: R0 holds one sheet, R1 two. Removing either lower sheet
    // leaves one sheet through both singular nodes, each now with one partner per
    // side: a regular sheet. Removing the upper sheet leaves a type-2 region with
    // all sheets on one side, which is no entry.
    let e12 = by_text("R[0-0] J2:1 R[0-0,0-0] J2:1")[0];
    assert_eq!(e12.name, "k=2: 1-2");
    let t: Vec<(u32, u32, bool, bool)> = e12
        .transitions
        .iter()
        .map(|t| (t.region, t.node, t.regular, t.result.is_empty()))
        .collect();
    assert_eq!(
        t,
        vec![(0, 0, false, true), (1, 0, true, true), (1, 1, true, true)]
    );
    // The cusp (0,2), by hand: R0 one sheet from the fold's passing node to the
    // type-2 region, R1 two sheets from the type-2 region to the fold, one to its
    // passing node, one to its singular point. Canonically it reads
    // R[0-1] J0:2@0 R[0-0,1-0] J2:1: R0 from J1 (type 2) to the passing node 1 of
    // the fold J0, R1 from the fold's nodes 0 (singular) and 1 to J1. Removing
    // R1.0, the sheet ending at the singular fold point, deletes that point and
    // makes both regions one-to-one: a regular sheet. R1.1 leaves the fold's
    // passing node with a partner on one side only, R0.0 a type-2 region with
    // sheets on one side: no entries.
    let cusp = by_text("R[0-0] J2:1 R[0-0,0-1] J0:2@1")[0];
    assert_eq!(cusp.name, "(0,2)");
    assert_eq!(cusp.signature.text, "R[0-1] J0:2@0 R[0-0,1-0] J2:1");
    let t: Vec<(u32, u32, bool, bool)> = cusp
        .transitions
        .iter()
        .map(|t| (t.region, t.node, t.regular, t.result.is_empty()))
        .collect();
    assert_eq!(
        t,
        vec![(0, 0, false, true), (1, 0, true, true), (1, 1, false, true)]
    );
    // With the mark on the passing node instead, the graph is no neighbourhood.
    assert!(idx.by_text("R[0-0] J2:1 R[0-0,0-1] J0:2@0").unwrap().is_empty());
    // (0,0,0,2): removing R2.0 makes J1 and J2 one-to-one (J2 loses its node 0),
    // leaving a sheet born at J0 and dying at J3: the definite fold, which is the
    // k = 0 edge and the (0,0) vertices of every degree.
    let v = by_text("R[] J0:1 R[0-0] J2:1 R[0-0,0-1] J0:2@0 R[1-0] J0:1")[0];
    let fold = edge_signature(0, 1, 0).canonical();
    let fold_ids: Vec<String> = idx
        .by_canonical(&fold)
        .unwrap()
        .iter()
        .map(|e| e.id.clone())
        .collect();
    assert_eq!(fold_ids.len(), 3);
    assert_eq!(
        remove_sheet(&v.signature.graph, 2, 0),
        Some(Removal::Graph(fold))
    );
    let t2 = v
        .transitions
        .iter()
        .find(|t| (t.region, t.node) == (2, 0))
        .unwrap();
    assert_eq!(t2.result, fold_ids);
    assert!(v
        .transitions
        .iter()
        .filter(|t| (t.region, t.node) != (2, 0))
        .all(|t| !t.permitted()));
    // Irreducible: the 1-1 edge (its sheet removal leaves a half-empty type-2 region).
    let irr: Vec<&str> = irreducible(&cat.entries)
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    assert!(irr.contains(&"k=2: 1-1"));
    assert!(!irr.contains(&"k=2: 1-2"));
    // Every result id exists, and the result's signature is the removal's.
    for e in &cat.entries {
        for t in &e.transitions {
            for id in &t.result {
                let target = idx.entry(id).unwrap().expect("target exists");
                let Some(Removal::Graph(g)) =
                    remove_sheet(&e.signature.graph, t.region as usize, t.node as usize)
                else {
                    panic!("{}: graph expected", e.id)
                };
                assert_eq!(target.signature.graph, g);
            }
        }
        let sheets: u32 = e.signature.graph.regular.iter().map(|r| r.nodes()).sum();
        assert_eq!(e.transitions.len() as u32, sheets);
    }
}

// ---------- verify and certificate files ----------

fn reseal(c: &mut Catalogue) {
    json::seal(c);
}

#[test]
fn verify_accepts_a_fresh_catalogue_and_names_the_first_difference() {
    let cat = catalogue(5);
    let r = verify(&cat, "fresh", &VerifyOptions::default()).unwrap();
    assert_eq!(r.entries, cat.entries.len());
    assert!(r.summary().starts_with("verified:"));
    let r = verify(
        &cat,
        "fresh",
        &VerifyOptions {
            subset: Some(Kind::Vertex),
            max_vertex_degree: Some(4),
            certificates: None,
        },
    )
    .unwrap();
    assert_eq!(
        r.entries,
        cat.entries
            .iter()
            .filter(|e| e.kind == Kind::Vertex && e.n == Some(4))
            .count()
    );

    let mut bad = cat.clone();
    bad.entries[2].name.push('x');
    reseal(&mut bad);
    let err = verify(&bad, "renamed", &VerifyOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("renamed") && err.contains(&bad.entries[2].id) && err.contains("name"),
        "{err}"
    );

    let mut bad = cat.clone();
    bad.entries[2].multiplicity.orientable += 1;
    reseal(&mut bad);
    assert!(verify(&bad, "m", &VerifyOptions::default())
        .unwrap_err()
        .to_string()
        .contains("multiplicities"));

    let mut bad = cat.clone();
    let i = bad
        .entries
        .iter()
        .position(|e| !e.transitions.is_empty())
        .unwrap();
    bad.entries[i].transitions[0].regular = !bad.entries[i].transitions[0].regular;
    reseal(&mut bad);
    assert!(verify(&bad, "t", &VerifyOptions::default())
        .unwrap_err()
        .to_string()
        .contains("transitions"));

    let mut bad = cat.clone();
    bad.certificates.vertices[0].per_sphere[0].dtp_orbit_sum += 1;
    reseal(&mut bad);
    assert!(verify(&bad, "c", &VerifyOptions::default())
        .unwrap_err()
        .to_string()
        .contains("DTP orbit sum"));

    let mut bad = cat.clone();
    bad.conventions[0].push_str(" (edited)");
    reseal(&mut bad);
    assert!(verify(&bad, "v", &VerifyOptions::default()).unwrap_err().to_string().contains("conventions differ"));

    let mut bad = cat.clone();
    bad.certificates.crossings[0].separated += 1;
    reseal(&mut bad);
    assert!(verify(&bad, "s", &VerifyOptions::default())
        .unwrap_err()
        .to_string()
        .contains("separated"));
}

#[test]
fn certificate_files_are_written_and_checked() {
    let cat = catalogue(5);
    let dir = tmpdir("certs");
    certfiles::write(&cat, &dir).unwrap();
    assert_eq!(
        certfiles::check(&cat, &dir).unwrap(),
        cat.certificates.edges.len()
            + cat.certificates.crossings.len()
            + cat.certificates.vertices.len()
    );
    let opts = VerifyOptions {
        certificates: Some(dir.clone()),
        ..Default::default()
    };
    assert!(verify(&cat, "x", &opts).unwrap().certificate_file_rows > 0);
    // A file for another catalogue is refused.
    let other = catalogue(4);
    assert!(certfiles::check(&other, &dir)
        .unwrap_err()
        .to_string()
        .contains("written for catalogue"));
    // An edited number fails the formula check first.
    let p = dir.join("vertices.json");
    let text = std::fs::read_to_string(&p).unwrap();
    std::fs::write(
        &p,
        text.replacen("\"dtp_orbit_sum\": 192", "\"dtp_orbit_sum\": 191", 1),
    )
    .unwrap();
    assert!(certfiles::check(&cat, &dir)
        .unwrap_err()
        .to_string()
        .contains("DTP orbit sum 191"));
}

// ---------- pictures and the page ----------

#[test]
fn page_holds_every_entry_and_links_resolve() {
    let cat = catalogue(5);
    let files = html::site(&cat);
    assert_eq!(files[0].0, "index.html");
    assert!(files[0].1.contains("src=\"data/index.js\""));
    // Every entry once, in one chunk; the page itself holds none.
    assert_eq!(files[0].1.matches("<div class=\"entry\"").count(), 0);
    let page: String = files.iter().skip(2).map(|(_, t)| t.as_str()).collect();
    assert!(files.iter().skip(2).all(|(p, t)| p.starts_with("data/") && t.starts_with("reebcatChunk(")));
    assert_eq!(page.matches("<div class=\"entry\"").count(), cat.entries.len());
    assert_eq!(page.matches("<svg").count(), cat.entries.len());
    for e in &cat.entries {
        assert!(files[1].1.contains(&format!("['{}',", e.id)), "{} in the index", e.id);
    }
    for e in &cat.entries {
        assert!(page.contains(&format!("id=\"{}\"", e.id)));
        for t in &e.transitions {
            for id in &t.result {
                assert!(page.contains(&format!("href=\"#{id}\"")));
            }
        }
        let svg = draw::entry_svg(e);
        let nodes: u32 = e.sheets.iter().sum();
        assert_eq!(
            (svg.matches("r=\"5\"/>").count() + svg.matches("r=\"4.5\"/>").count()) as u32,
            nodes
        );
    }
}
