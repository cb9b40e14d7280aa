//! The catalogue's boundary kinds `edge_boundary` and `crossing_boundary`
//! (proofs/boundary.md, Lemmas B1–B6, Theorem B5; docs/CATALOG.md, "Boundary
//! kinds"): a catalogue built here for small bounds against a brute force over
//! every partial pairing (no symmetry, components by union-find written here),
//! against Theorem B5's class list and orientability rule, its certificates,
//! its file forms and `catalog verify`, and `classify` on Freudenthal boxes,
//! which must find an entry for every boundary-reaching edge and crossing
//! within the bounds. The kinds of `∂M` and the vertices reaching it
//! (`boundary_edge`, `boundary_crossing`, `boundary_vertex`, `vertex_boundary`;
//! Lemmas B7–B11) likewise: against plain counts with no symmetry, and against
//! the geometric oracle's marked signatures on meshes with boundary.

use std::collections::{BTreeMap, BTreeSet};

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::neighbourhood::edge_neighbourhood;
use reebcat::catalog::lookup::Index;
use reebcat::catalog::{build, codec, json, verify, Bounds, Catalogue, Entry, Kind, Site};
use reebcat::classify::{classify, Outcome};
use reebcat::enumerate::{crossing_boundary, Config};
use reebcat::generate::{freudenthal_box, random_map, MapKind};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::signature::{JacobiRegion, MarkedSignature, RawSignature, RegularRegion};

mod common;
use common::{find, involutions};

const EDGE_TYPE: u32 = 6;
const CROSSING_POINTS: u32 = 12;

fn bounds() -> Bounds {
    Bounds {
        vertex_degree: 0,
        edge_degree: 0,
        crossing_type: 0,
        edge_boundary_type: EDGE_TYPE,
        crossing_boundary_points: CROSSING_POINTS,
        ..Bounds::default()
    }
}

fn catalogue() -> Catalogue {
    let cfg = Config { bounds: bounds(), part: None, force: false, method: Default::default() };
    build::enumerate(&cfg, &|_, _| {}).expect("the boundary kinds enumerate")
}

/// (circles, arcs) of the graph on `2k` points with the inner pairs `{x, x^1}`
/// (above, `shift = 0`) or `{x, x+1}` for odd `x` (below, `shift = 1`) and the
/// pairs of `o`: a component is an arc iff it holds a point `o` fixes.
fn brute_side(k: usize, shift: usize, o: &[u8]) -> (u32, u32) {
    let q = 2 * k;
    let mut parent: Vec<usize> = (0..q).collect();
    for j in 0..k {
        let (x, y) = ((2 * j + shift) % q, (2 * j + 1 + shift) % q);
        let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
        parent[rx] = ry;
    }
    for (x, &y) in o.iter().enumerate() {
        let (rx, ry) = (find(&mut parent, x), find(&mut parent, y as usize));
        parent[rx] = ry;
    }
    let mut fixed: BTreeMap<usize, u32> = BTreeMap::new();
    for (x, &y) in o.iter().enumerate() {
        let r = find(&mut parent, x);
        *fixed.entry(r).or_default() += u32::from(y as usize == x);
    }
    let arcs = fixed.values().filter(|&&f| f > 0).count() as u32;
    (fixed.len() as u32 - arcs, arcs)
}

/// The marked signature of the edge class (`c_above`, `c_below`, `h`), built
/// by hand (Lemma B2: every sheet joins the single singular node on both sides).
fn edge_marked(k: u8, above: u32, below: u32, h: u32) -> MarkedSignature {
    let side = |c: u32| {
        let n = (c + h) as usize;
        (RegularRegion { left: vec![0; n], right: vec![0; n] }, (0..n).map(|x| x >= c as usize).collect::<Vec<_>>())
    };
    let ((ra, ma), (rb, mb)) = (side(above), side(below));
    MarkedSignature {
        graph: RawSignature { regular: vec![ra, rb], jacobi: vec![JacobiRegion { label: k, nodes: 1, singular: 0 }; 2] },
        regular_arcs: vec![ma, mb],
        jacobi_arcs: vec![vec![h > 0]; 2],
    }
}

/// Multiplicities per marked text of one site's entries.
fn by_text(cat: &Catalogue, site: Site) -> BTreeMap<String, (u64, u64)> {
    cat.entries
        .iter()
        .filter(|e| e.site() == site)
        .map(|e| (e.signature.text.clone(), (e.multiplicity.orientable, e.multiplicity.non_orientable)))
        .collect()
}

/// Whether a partial pairing of `2k` points has a point sent to `∂M`.
fn reaches(o: &[u8]) -> bool {
    o.iter().enumerate().any(|(x, &y)| x == y as usize)
}

#[test]
fn edge_entries_equal_a_brute_force_and_theorem_b5() {
    let cat = catalogue();
    for k in 2..=EDGE_TYPE as usize {
        // Brute force over all T(2k) involutions.
        let mut want: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        let (mut all, mut perfect) = (0u64, 0u64);
        for o in involutions(2 * k) {
            all += 1;
            if !reaches(&o) {
                perfect += 1;
                continue;
            }
            let ((ca, ha), (cb, hb)) = (brute_side(k, 0, &o), brute_side(k, 1, &o));
            assert_eq!(ha, hb);
            let text = edge_marked(k as u8, ca, cb, ha).canonical().unwrap().to_text();
            let ori = (0..2 * k).all(|x| o[x] as usize == x || (x + o[x] as usize) % 2 == 1);
            let w = want.entry(text).or_default();
            if ori {
                w.0 += 1;
            } else {
                w.1 += 1;
            }
        }
        assert_eq!(by_text(&cat, Site::EdgeBoundary { k: k as u32 }), want, "k={k}");
        let cert = cat.certificates.edge_boundary.iter().find(|c| c.k == k as u32).unwrap();
        assert_eq!((cert.partial_pairings, cert.perfect, cert.orbit_sum), (all, perfect, all), "k={k}");
        assert_eq!(cert.group_order, 4 * k as u64);

        // Theorem B5: classes ({c_A, c_B}, h), h >= 1, c_A + c_B + h <= k; with an
        // orientable pairing iff h >= 2 or c_A + c_B + 1 = k (mod 2), with a
        // non-orientable one iff c_A + c_B + h <= k - 1.
        let mut theorem: BTreeMap<String, (bool, bool)> = BTreeMap::new();
        for h in 1..=k as u32 {
            for a in 0..=k as u32 {
                for b in a..=k as u32 {
                    if a + b + h <= k as u32 {
                        let text = edge_marked(k as u8, a, b, h).canonical().unwrap().to_text();
                        let ori = h >= 2 || (a + b + 1) % 2 == k as u32 % 2;
                        theorem.insert(text, (ori, a + b + h < k as u32));
                    }
                }
            }
        }
        let got: BTreeMap<String, (bool, bool)> = cat
            .entries
            .iter()
            .filter(|e| e.site() == Site::EdgeBoundary { k: k as u32 })
            .map(|e| {
                assert_eq!(e.orientable, e.multiplicity.orientable > 0);
                (e.signature.text.clone(), (e.multiplicity.orientable > 0, e.multiplicity.non_orientable > 0))
            })
            .collect();
        assert_eq!(got, theorem, "k={k}: Theorem B5");
        let count: usize = (0..k).map(|s| (s + 2) * (s + 2) / 4).sum();
        assert_eq!(got.len(), count, "k={k}: Σ floor((s+2)²/4) classes");
    }
}

/// Pairings of `o` with a point to `∂M` whose two edges no exit–exit pair joins
/// (Lemma B6 (3)), counted directly.
fn separated(k: usize, o: &[u8]) -> bool {
    let q1 = 2 * k;
    !o.iter().enumerate().any(|(x, &y)| (x < q1) != ((y as usize) < q1))
}

#[test]
fn crossing_entries_equal_the_raw_tally_over_every_partial_pairing() {
    let cat = catalogue();
    let mut sites = 0;
    for k in 2..=(CROSSING_POINTS / 4) as usize {
        for m in k..=(CROSSING_POINTS as usize / 2 - k) {
            sites += 1;
            let mut want: BTreeMap<String, (u64, u64)> = BTreeMap::new();
            let (mut all, mut perfect, mut sep) = (0u64, 0u64, 0u64);
            for o in involutions(2 * (k + m)) {
                all += 1;
                if !reaches(&o) {
                    perfect += 1;
                    continue;
                }
                if separated(k, &o) {
                    sep += 1;
                    continue;
                }
                let c = crossing_boundary::evaluate(k, m, &o).unwrap();
                assert!(c.connected());
                let text = crossing_boundary::signature(k as u8, m as u8, &c).canonical().unwrap().to_text();
                let w = want.entry(text).or_default();
                if crossing_boundary::orientable(k, &o) {
                    w.0 += 1;
                } else {
                    w.1 += 1;
                }
            }
            let site = Site::CrossingBoundary { k: k as u32, m: m as u32 };
            assert_eq!(by_text(&cat, site), want, "{site}");
            let cert = cat.certificates.crossing_boundary.iter().find(|c| (c.k, c.m) == (k as u32, m as u32)).unwrap();
            assert_eq!((cert.partial_pairings, cert.perfect, cert.separated, cert.orbit_sum), (all, perfect, sep, all));
        }
    }
    // (2,2), (2,3), (2,4), (3,3) and nothing else.
    assert_eq!(sites, 4);
    assert_eq!(cat.certificates.crossing_boundary.len(), 4);
    assert!(cat.entries.iter().all(|e| cat.bounds.contains(&e.site())));
}

#[test]
fn ids_names_and_representatives_of_boundary_entries() {
    let cat = catalogue();
    let mut classes = BTreeSet::new();
    for e in cat.entries.iter().filter(|e| e.kind.is_marked()) {
        // Ids hash the kind with the marked text: never a closed id.
        assert_eq!(e.id, build::entry_id_of_text(build::group_key(e), &e.signature.text));
        assert_ne!(e.id, build::entry_id((Kind::Edge, e.k.unwrap(), 0), &e.signature.graph));
        assert_eq!(e.class, build::class_id_of_text(&e.signature.text));
        assert_ne!(e.class, build::class_id(&e.signature.graph));
        assert!(classes.insert(e.class.clone()));
        // One transition per sheet of the canonical marked graph, by the marked
        // rule (proofs/simplification.md), each result a marked entry or, with no
        // arc left, a closed one.
        let sheets: u32 = e.signature.graph.regular.iter().map(|r| r.nodes()).sum();
        assert_eq!(e.transitions.len(), sheets as usize, "{}", e.id);
        let mk = reebcat::signature::MarkedSignature::from_text(&e.signature.text).unwrap();
        for t in &e.transitions {
            let removal = reebcat::catalog::simplify::remove_sheets_marked(&mk, &[(t.region as usize, t.node as usize)]).unwrap();
            assert_eq!(t.regular, removal.is_regular(), "{} R{}.{}", e.id, t.region, t.node);
            for id in &t.result {
                let r = cat.entries.iter().find(|x| &x.id == id).unwrap();
                let reebcat::catalog::simplify::MarkedRemoval::Graph(g) = &removal else { panic!("{}: {removal:?}", e.id) };
                if r.kind.is_marked() {
                    assert_eq!(r.signature.text, g.to_text(), "{} R{}.{}", e.id, t.region, t.node);
                } else {
                    assert!(!g.has_arcs() && r.signature.graph == g.graph.canonical(), "{}", e.id);
                }
            }
        }
        // The representative is a partial pairing with a point to ∂M giving the entry.
        let points = 2 * (e.k.unwrap() + e.m.unwrap_or(0)) as usize;
        let o = build::partner_of_pairs(&e.representative.pairing, points).unwrap();
        assert!(reaches(&o), "{}", e.id);
        let marked = if e.kind == Kind::EdgeBoundary {
            let k = e.k.unwrap() as usize;
            let ((ca, h), (cb, _)) = (brute_side(k, 0, &o), brute_side(k, 1, &o));
            assert_eq!(e.name, format!("k={k}: {}-{} +{h} arc{}", ca.min(cb), ca.max(cb), if h == 1 { "" } else { "s" }));
            edge_marked(k as u8, ca, cb, h)
        } else {
            let (k, m) = (e.k.unwrap() as usize, e.m.unwrap() as usize);
            crossing_boundary::signature(k as u8, m as u8, &crossing_boundary::evaluate(k, m, &o).unwrap())
        };
        assert_eq!(marked.canonical().unwrap().to_text(), e.signature.text, "{}", e.id);
    }
    let names: BTreeSet<&str> = cat.entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names.len(), cat.entries.len(), "names are unique");
}

#[test]
fn the_file_forms_hold_the_boundary_kinds_and_verify_checks_them() {
    let cat = catalogue();
    let text = json::to_json(&cat);
    assert!(text.contains("\"edge_boundary_type\": ") || text.contains("\"edge_boundary_type\":"));
    assert_eq!(json::from_json(&text, "t").unwrap(), cat);
    let bin = codec::encode(&cat);
    assert!(bin.starts_with(b"REEBCAT\x03"));
    assert_eq!(codec::decode(&bin, "t").unwrap(), cat);
    let dir = std::env::temp_dir().join(format!("reebcat-boundary-split-{}", std::process::id()));
    let manifest = reebcat::catalog::shards::split(&cat, &dir).unwrap();
    let files: Vec<&str> = manifest.shards.iter().map(|s| s.file.as_str()).collect();
    assert_eq!(files, ["edges.json.gz", "edges-boundary.json.gz", "crossings-boundary.json.gz"]);
    assert_eq!(reebcat::catalog::shards::load(&dir, &|_, _| true).unwrap().0, cat);
    std::fs::remove_dir_all(&dir).ok();

    let report = verify::verify(&cat, "t", &verify::VerifyOptions::default()).unwrap();
    assert_eq!(report.entries, cat.entries.len());
    assert_eq!(report.certificates, 1 + (EDGE_TYPE as usize - 1) + 4);
    let sub = verify::VerifyOptions { subset: Some(Kind::CrossingBoundary), ..Default::default() };
    let n = cat.entries.iter().filter(|e| e.kind == Kind::CrossingBoundary).count();
    assert_eq!(verify::verify(&cat, "t", &sub).unwrap().entries, n);

    // Each of these edits must be caught.
    let first = cat.entries.iter().position(|e| e.kind == Kind::EdgeBoundary).unwrap();
    let edits: Vec<Box<dyn Fn(&mut Catalogue)>> = vec![
        Box::new(move |c| c.entries[first].multiplicity.orientable += 1),
        Box::new(move |c| {
            let e = &mut c.entries[first];
            let other = e.multiplicity.orientable;
            e.multiplicity.orientable = e.multiplicity.non_orientable;
            e.multiplicity.non_orientable = other;
        }),
        Box::new(move |c| c.entries[first].representative.pairing = vec![[0, 1], [2, 3], [4, 5], [6, 7]]),
        Box::new(|c| c.certificates.edge_boundary[0].orbit_sum += 1),
        Box::new(|c| {
            c.entries.retain(|e| e.kind != Kind::CrossingBoundary || e.k != Some(3));
        }),
    ];
    for (i, edit) in edits.iter().enumerate() {
        let mut bad = cat.clone();
        edit(&mut bad);
        json::seal(&mut bad);
        if bad == cat {
            continue;
        }
        assert!(verify::verify(&bad, "t", &verify::VerifyOptions::default()).is_err(), "edit {i} passed verify");
    }
    // A marked text that is not its graph's is refused on load.
    let mut bad = cat.clone();
    let e: &mut Entry = &mut bad.entries[first];
    e.signature.text = e.signature.text.replacen('*', "", 1);
    json::seal(&mut bad);
    assert!(json::from_json(&json::to_json(&bad), "t").is_err());
}

#[test]
fn classify_finds_an_entry_for_every_boundary_reaching_edge_and_crossing() {
    let index = Index::new(catalogue());
    let (mut edges, mut crossings, mut beyond) = (0, 0, 0);
    for seed in 0..6u64 {
        let raw = freudenthal_box(4, 3, 3).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = random_map(cx.n_vertices(), MapKind::Float, seed);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let census = classify(&cx, &map, Some(&index)).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        for it in &census.items {
            let Some(marked) = &it.boundary_signature else {
                continue;
            };
            let site = match it.kind {
                Kind::EdgeBoundary => Site::EdgeBoundary { k: it.params[0] },
                Kind::CrossingBoundary => Site::CrossingBoundary { k: it.params[0], m: it.params[1] },
                // The simplices of ∂M and the vertices reaching it have no entries yet.
                _ => {
                    assert_eq!(it.outcome, Outcome::Uncatalogued, "{}", it.simplex);
                    continue;
                }
            };
            if !index.bounds().contains(&site) {
                assert!(matches!(it.outcome, Outcome::New | Outcome::KnownClass { .. }), "{}: {:?}", it.simplex, it.outcome);
                beyond += 1;
                continue;
            }
            let Outcome::Found(id) = &it.outcome else { panic!("{} ({site}): {:?}", it.simplex, it.outcome) };
            let e = index.entry(id).unwrap().unwrap();
            assert_eq!((e.site(), &e.signature.text), (site, marked), "{}", it.simplex);
            if it.kind == Kind::EdgeBoundary {
                // The entry's marked graph is the walk-fiber oracle's (bivariate::neighbourhood).
                let eid = cx.edge_id(it.vertices[0], it.vertices[1]).unwrap() as u32;
                let oracle = edge_neighbourhood(&mesh, eid).unwrap().marked.canonical().unwrap();
                assert_eq!(oracle.to_text(), e.signature.text, "{}", it.simplex);
                edges += 1;
            } else {
                crossings += 1;
            }
        }
        let t = census.totals();
        let marked = census.items.iter().filter(|i| i.boundary_signature.is_some()).count() as u64;
        assert_eq!(t.marked, marked);
        assert_eq!(t.classified, census.items.len() as u64);
    }
    assert!(edges > 20 && crossings > 5, "{edges} edges, {crossings} crossings, {beyond} beyond the bounds");
}

// The kinds of ∂M and the vertices reaching it, with small bounds.
const BOUNDARY_EDGE_SIDES: u32 = 8;
const BOUNDARY_CROSSING_POINTS: u32 = 8;
const VERTEX_BOUNDARY_DEGREE: u32 = 6;
const BOUNDARY_VERTEX_DEGREE: u32 = 5;

fn simplex_bounds() -> Bounds {
    Bounds {
        // The closed vertices of those degrees: their perfect pairings are the
        // multiplicity target of vertex_boundary.
        vertex_degree: VERTEX_BOUNDARY_DEGREE,
        boundary_edge_sides: BOUNDARY_EDGE_SIDES,
        boundary_crossing_points: BOUNDARY_CROSSING_POINTS,
        vertex_boundary_degree: VERTEX_BOUNDARY_DEGREE,
        boundary_vertex_degree: BOUNDARY_VERTEX_DEGREE,
        ..Bounds::default()
    }
}

fn simplex_catalogue(b: Bounds) -> Catalogue {
    let cfg = Config { bounds: b, part: None, force: true, method: Default::default() };
    build::enumerate(&cfg, &|_, _| {}).expect("the kinds of the boundary enumerate")
}

/// Adds one raw configuration to a plain tally.
fn tally(t: &mut BTreeMap<String, (u64, u64)>, text: String, orientable: bool) {
    let w = t.entry(text).or_default();
    if orientable {
        w.0 += 1;
    } else {
        w.1 += 1;
    }
}

#[test]
fn kinds_of_the_boundary_equal_plain_counts_without_symmetry() {
    use reebcat::enumerate::{boundary_edge, vertex_boundary};
    use reebcat::fiber::star::StarFiber;
    let cat = simplex_catalogue(simplex_bounds());
    let c = &cat.certificates;
    // Edges of ∂M: every partial pairing of the j exit points, v_0 above.
    for j in std::iter::once(0).chain(2..=BOUNDARY_EDGE_SIDES as usize) {
        let mut want = BTreeMap::new();
        let mut all = 0u64;
        for o in involutions(j) {
            all += 1;
            let g = boundary_edge::signature(j, &boundary_edge::evaluate(j, true, &o).unwrap()).unwrap();
            // Lemma B8 by hand: exit–exit pairs join an even to an odd point.
            let ori = (0..j).all(|x| o[x] as usize == x || (x + o[x] as usize) % 2 == 1);
            tally(&mut want, g.canonical().unwrap().to_text(), ori);
        }
        assert_eq!(by_text(&cat, Site::BoundaryEdge { j: j as u32 }), want, "j={j}");
        let cert = c.boundary_edge.iter().find(|x| x.j == j as u32).unwrap();
        assert_eq!((cert.partial_pairings, cert.orbit_sum), (all, all), "j={j}");
    }
    assert_eq!(c.boundary_edge.len(), BOUNDARY_EDGE_SIDES as usize);
    // Crossings with an edge of ∂M: every partial pairing of both edges' points.
    let types = crossing_boundary::boundary_crossing_types(BOUNDARY_CROSSING_POINTS as usize);
    for &(e1, e2) in &types {
        let (mut want, mut all, mut sep) = (BTreeMap::new(), 0u64, 0u64);
        let q1 = e1.exits();
        for o in involutions(q1 + e2.exits()) {
            all += 1;
            // Lemma B11 with B6 (3): a singularity iff an exit–exit pair joins the edges.
            if !o.iter().enumerate().any(|(x, &y)| (x < q1) != ((y as usize) < q1)) {
                sep += 1;
                continue;
            }
            let x = crossing_boundary::evaluate_edges(e1, e2, &o).unwrap();
            let text = crossing_boundary::signature(e1.label(), e2.label(), &x).canonical().unwrap().to_text();
            tally(&mut want, text, crossing_boundary::orientable_split(q1, &o));
        }
        let (a, b) = (u32::from(e1.label()), u32::from(e2.label()));
        let site = Site::BoundaryCrossing { a: a.min(b), b: a.max(b) };
        assert!(cat.bounds.contains(&site), "{site}");
        assert_eq!(by_text(&cat, site), want, "{site}");
        let cert = c.boundary_crossing.iter().find(|x| (x.a, x.b) == (a.min(b), a.max(b))).unwrap();
        assert_eq!((cert.partial_pairings, cert.separated, cert.orbit_sum), (all, sep, all), "{site}");
    }
    assert_eq!(c.boundary_crossing.len(), types.len());
    // Vertices: every link type × every canonical DTP × every partial pairing.
    let plain_vertices = |stars: Vec<StarFiber>, reaching: bool| {
        let (mut want, mut raw) = (BTreeMap::new(), 0u64);
        for sf in stars {
            for o in involutions(sf.n_exits()) {
                raw += 1;
                if reaching && !reaches(&o) {
                    continue;
                }
                if let Some(g) = vertex_boundary::signature(&sf, &o).unwrap() {
                    tally(&mut want, g.canonical().unwrap().to_text(), vertex_boundary::orientable(&sf, &o));
                }
            }
        }
        (want, raw)
    };
    for n in 4..=VERTEX_BOUNDARY_DEGREE as usize {
        let mut stars = Vec::new();
        for s in reebcat::sphere::generate::all_spheres(n) {
            reebcat::dtp::enumerate::for_each_canonical(n, |d| stars.push(StarFiber::new(&s, d)));
        }
        let (want, raw) = plain_vertices(stars, true);
        assert_eq!(by_text(&cat, Site::VertexBoundary { n: n as u32 }), want, "vertex_boundary n={n}");
        assert_eq!(c.vertex_boundary.iter().find(|x| x.n == n as u32).unwrap().raw_configurations, raw);
    }
    for n in 3..=BOUNDARY_VERTEX_DEGREE as usize {
        let mut stars = Vec::new();
        for dt in reebcat::disk::generate::all_disks(n).unwrap() {
            reebcat::dtp::enumerate::for_each_canonical(n, |d| stars.push(StarFiber::for_disk(&dt.disk, d)));
        }
        let (want, raw) = plain_vertices(stars, false);
        assert_eq!(by_text(&cat, Site::BoundaryVertex { n: n as u32 }), want, "boundary_vertex n={n}");
        assert_eq!(c.boundary_vertex.iter().find(|x| x.n == n as u32).unwrap().raw_configurations, raw);
    }
    // Every entry is within the bounds, ids and classes hash the marked text.
    for e in &cat.entries {
        assert!(cat.bounds.contains(&e.site()), "{}", e.id);
        if e.kind.is_marked() {
            assert_eq!(e.id, build::entry_id_of_text(build::group_key(e), &e.signature.text));
            assert_eq!(e.class, build::class_id_of_text(&e.signature.text));
        }
    }
    // Names are unique per site (a vertex kind's, like the closed vertices', repeat
    // across degrees).
    let names: BTreeSet<(Site, &str)> = cat.entries.iter().map(|e| (e.site(), e.name.as_str())).collect();
    assert_eq!(names.len(), cat.entries.len(), "names are unique per site");

    // The file forms, the split form (one shard per degree of the vertex kinds) and verify.
    let text = json::to_json(&cat);
    assert_eq!(json::from_json(&text, "t").unwrap(), cat);
    assert_eq!(codec::decode(&codec::encode(&cat), "t").unwrap(), cat);
    let dir = std::env::temp_dir().join(format!("reebcat-boundary-simplex-split-{}", std::process::id()));
    let manifest = reebcat::catalog::shards::split(&cat, &dir).unwrap();
    let files: BTreeSet<&str> = manifest.shards.iter().map(|s| s.file.as_str()).collect();
    for f in ["vertices-boundary-5.json.gz", "vertices-boundary-6.json.gz", "boundary-vertices-5.json.gz", "boundary-edges.json.gz"] {
        assert!(files.contains(f), "{f} in {files:?}");
    }
    assert_eq!(reebcat::catalog::shards::load(&dir, &|_, _| true).unwrap().0, cat);
    // The index reads the shard an id names, and no other.
    let index = Index::load(&dir).unwrap();
    assert!(index.opened().is_empty());
    let vb5 = cat.entries.iter().find(|e| e.kind == Kind::VertexBoundary && e.n == Some(5)).unwrap();
    assert_eq!(index.entry(&vb5.id).unwrap(), Some(vb5));
    assert_eq!(index.opened(), vec![Some((Kind::VertexBoundary, Some(5)))]);
    std::fs::remove_dir_all(&dir).ok();
    let report = verify::verify(&cat, "t", &verify::VerifyOptions::default()).unwrap();
    assert_eq!(report.entries, cat.entries.len());
    // An edit of a multiplicity or of a certificate is caught.
    for kind in [Kind::BoundaryEdge, Kind::BoundaryCrossing, Kind::VertexBoundary, Kind::BoundaryVertex] {
        let i = cat.entries.iter().position(|e| e.kind == kind).unwrap();
        let mut bad = cat.clone();
        bad.entries[i].multiplicity.non_orientable += 1;
        json::seal(&mut bad);
        assert!(verify::check_multiplicities(&bad).is_err(), "{kind:?}");
    }
    let mut bad = cat.clone();
    bad.certificates.boundary_vertex[0].orbits += 1;
    assert!(verify::check_formulas(&bad.certificates).is_err());
}

/// Bounds that cover most of what small meshes with boundary have (the vertices of
/// a box's faces have degree 10, beyond them), cheap to enumerate.
fn mesh_bounds() -> Bounds {
    Bounds {
        boundary_edge_sides: 10,
        boundary_crossing_points: 10,
        vertex_boundary_degree: 7,
        boundary_vertex_degree: 6,
        ..Bounds::default()
    }
}

#[test]
fn the_oracle_finds_every_kind_of_the_boundary_in_the_catalogue() {
    use reebcat::bivariate::neighbourhood::survey;
    use reebcat::catalog::lookup::Placement;
    use reebcat::jacobi::boundary_type_of_label;
    let index = Index::new(simplex_catalogue(mesh_bounds()));
    let found: std::cell::RefCell<BTreeMap<Kind, u64>> = Default::default();
    let check = |site: Site, marked: &MarkedSignature, what: &str| {
        let text = marked.canonical().unwrap().to_text();
        match index.place_marked(&site, &text).unwrap() {
            Placement::Entry(e) => {
                assert_eq!((e.site(), &e.signature.text), (site, &text), "{what}");
                *found.borrow_mut().entry(site.kind()).or_default() += 1;
            }
            Placement::KnownClass { .. } | Placement::New if !index.bounds().contains(&site) => {}
            p => panic!("{what} ({site}, {text}): {p:?}"),
        }
    };
    // The first meshes of a verification run (boxes, a ball, a solid torus), then
    // balls cut from bistellar spheres (every `4 j + 2`-th mesh, small and with
    // interior vertices of low degree) until an interior vertex of degree at most 7
    // reaches the boundary.
    let vertex_boundary_found = |f: &BTreeMap<Kind, u64>| f.contains_key(&Kind::VertexBoundary);
    for i in (0..4u64).chain((6..400).step_by(4)) {
        if i >= 4 && vertex_boundary_found(&found.borrow()) {
            break;
        }
        let (name, cx, map) = reebcat::verify::nth_boundary_mesh(7, i).unwrap();
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let sv = survey(&mesh).unwrap();
        for v in &sv.boundary_vertices {
            check(Site::BoundaryVertex { n: v.local.disk.n() as u32 }, &v.marked, &format!("{name}: vertex {}", v.outer.center));
        }
        let reaching = |m: &MarkedSignature| m.regular_arcs.iter().chain(&m.jacobi_arcs).flatten().any(|&a| a);
        for v in sv.vertices.iter().filter(|v| reaching(&v.marked)) {
            check(Site::VertexBoundary { n: v.local.sphere.n() as u32 }, &v.marked, &format!("{name}: vertex {}", v.outer.center));
        }
        for e in &sv.boundary_edges {
            let j = boundary_type_of_label(e.marked.graph.jacobi[0].label).expect("an edge of ∂M has a boundary label");
            check(Site::BoundaryEdge { j: u32::from(j) }, &e.marked, &format!("{name}: boundary edge"));
        }
        // Separated crossings (two fiber components over the crossing point) are
        // no entries.
        for c in sv.boundary_crossings.iter().filter(|c| c.outer.center_components == 1) {
            let l = c.marked.graph.labels();
            let (a, bb) = (u32::from(l[0]), u32::from(l[1]));
            check(Site::BoundaryCrossing { a: a.min(bb), b: a.max(bb) }, &c.marked, &format!("{name}: crossing"));
        }
    }
    let found = found.into_inner();
    for kind in [Kind::BoundaryVertex, Kind::VertexBoundary, Kind::BoundaryEdge, Kind::BoundaryCrossing] {
        assert!(found.get(&kind).copied().unwrap_or(0) > 0, "no {kind:?} found: {found:?}");
    }
}

#[test]
fn classify_on_a_box_leaves_nothing_within_the_bounds_uncatalogued() {
    let b = Bounds { edge_boundary_type: 4, crossing_boundary_points: 8, ..mesh_bounds() };
    let index = Index::new(simplex_catalogue(b));
    let mut within = 0;
    for seed in 0..2u64 {
        let raw = freudenthal_box(4, 4, 4).unwrap();
        let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
        let (f, g) = random_map(cx.n_vertices(), MapKind::Float, seed);
        let map = BivariateMap::from_fields(&f, &g).unwrap();
        let census = classify(&cx, &map, Some(&index)).unwrap();
        for it in census.items.iter().filter(|i| i.boundary_signature.is_some()) {
            assert!(it.kind.is_marked(), "{}: a marked item of kind {:?}", it.simplex, it.kind);
            let site = Site::from_parts(it.kind, &it.params).unwrap();
            assert_ne!(it.outcome, Outcome::Uncatalogued, "{}", it.simplex);
            if b.contains(&site) {
                let Outcome::Found(id) = &it.outcome else { panic!("{} ({site}): {:?}", it.simplex, it.outcome) };
                assert_eq!(index.entry(id).unwrap().unwrap().signature.text, *it.boundary_signature.as_ref().unwrap());
                within += 1;
            } else {
                assert!(matches!(it.outcome, Outcome::New | Outcome::KnownClass { .. }), "{}: {:?}", it.simplex, it.outcome);
            }
        }
    }
    assert!(within > 10, "{within} items within the bounds");
}

/// [`reebcat::classify::Census::look_up_in`] reads the outcomes again from the
/// items' own signatures: a census made without a catalogue and looked up in one
/// must be the census made against it, item for item.
#[test]
fn a_census_looked_up_again_is_the_census_against_that_catalogue() {
    let index = Index::new(simplex_catalogue(Bounds { edge_boundary_type: 4, crossing_boundary_points: 8, ..mesh_bounds() }));
    let raw = freudenthal_box(4, 4, 3).unwrap();
    let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
    let (f, g) = random_map(cx.n_vertices(), MapKind::Float, 5);
    let map = BivariateMap::from_fields(&f, &g).unwrap();
    let direct = classify(&cx, &map, Some(&index)).unwrap();
    let mut again = classify(&cx, &map, None).unwrap();
    assert!(again.items.iter().all(|i| i.outcome == Outcome::Unchecked));
    again.look_up_in(&index).unwrap();
    assert_eq!(again, direct);
    let kinds: BTreeSet<&str> = direct
        .items
        .iter()
        .filter(|i| matches!(i.outcome, Outcome::Found(_)))
        .map(|i| i.kind.as_str())
        .collect();
    assert!(kinds.len() >= 4, "found items of the kinds {kinds:?} only");
}

/// `reebcat classify` with a split catalogue reads only what its items ask for
/// (the shards of the sites met, and beyond the bounds every shard of the item's
/// family), loading whole shards without an index and through the index with
/// one: both censuses must be the one the whole catalogue, one file, gives.
#[test]
fn classify_with_the_split_form_equals_classify_with_the_whole_file() {
    let b = Bounds { vertex_degree: 6, edge_degree: 6, crossing_type: 3, edge_boundary_type: 3, crossing_boundary_points: 8, ..mesh_bounds() };
    let cat = simplex_catalogue(b);
    let dir = std::env::temp_dir().join(format!("reebcat-split-classify-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let whole = dir.join("whole.json");
    std::fs::write(&whole, json::to_json(&cat)).unwrap();
    let split = dir.join("split");
    reebcat::catalog::shards::split(&cat, &split).unwrap();
    let indexed = dir.join("indexed");
    reebcat::catalog::indexed::split(&cat, &indexed).unwrap();
    assert!(indexed.join("index/index.json").is_file() && !split.join("index").exists());
    let bin = env!("CARGO_BIN_EXE_reebcat");
    let mesh = dir.join("box.vtu");
    let st = std::process::Command::new(bin)
        .args(["mesh", "generate", "grid", "--dims", "4,4,4", "--map", "smooth", "--out"])
        .arg(&mesh)
        .output()
        .unwrap();
    assert!(st.status.success(), "{}", String::from_utf8_lossy(&st.stderr));
    let census = |catalog: &std::path::Path| {
        let out = std::process::Command::new(bin)
            .args(["classify", "--fields", "f,g", "--json", "-q", "--catalog"])
            .arg(catalog)
            .arg(&mesh)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["items"].clone()
    };
    let (a, s, i) = (census(&whole), census(&split), census(&indexed));
    assert!(a.as_array().unwrap().iter().any(|i| i["outcome"]["status"] == "known_class"), "some item lies beyond the bounds");
    assert_eq!(a, s);
    assert_eq!(a, i);
    std::fs::remove_dir_all(&dir).ok();
}
