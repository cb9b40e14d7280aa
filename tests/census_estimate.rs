//! Issue 27, item 14: `classify` of a random map on a 25³ box passed 6.1 GB at
//! 120 s without a word. The census now streams its crossings (memory holds the
//! items only) and estimates its cost after the Jacobi set; `--max-memory`
//! refuses a run estimated above it, and a run estimated above the memory
//! available is warned of. These tests hold the estimate to the census it
//! predicts, and the CLI to its flag.

mod cli_support;

use std::sync::Mutex;

use cli_support::{reebcat, s, scratch};
use reebcat::catalog::Kind;
use reebcat::classify::{classify_with, Census, Estimate, Hooks};
use reebcat::generate::{freudenthal_box, random_map, MapKind};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::Error;

/// A Freudenthal box of `n³` cubes with a random float map.
fn random_box(n: usize, seed: u64) -> (Complex, BivariateMap) {
    let raw = freudenthal_box(n, n, n).unwrap();
    let cx = Complex::new(raw.n_vertices, raw.tets).unwrap();
    let (f, g) = random_map(cx.n_vertices(), MapKind::Float, seed);
    let map = BivariateMap::from_fields(&f, &g).unwrap();
    (cx, map)
}

/// The census and the estimate its hook was given.
fn census_and_estimate(cx: &Complex, map: &BivariateMap) -> (Census, Estimate) {
    let seen = Mutex::new(None);
    let hook = |e: &Estimate| {
        *seen.lock().unwrap() = Some(e.clone());
        Ok(())
    };
    let census = classify_with(cx, map, None, &Hooks { estimate: Some(&hook), ..Hooks::none() }).unwrap();
    let e = seen.into_inner().unwrap().expect("the hook is called");
    (census, e)
}

/// Crossings the census met: its crossing items and the separated ones.
fn crossings_of(c: &Census) -> u64 {
    let items = c.items.iter().filter(|it| matches!(it.kind, Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing));
    items.count() as u64 + c.separated_crossings
}

#[test]
fn with_every_pair_tested_the_estimate_counts_the_crossings_exactly() {
    let (cx, map) = random_box(2, 3);
    let (census, e) = census_and_estimate(&cx, &map);
    assert!(e.crossings > 0);
    assert_eq!(e.crossings, crossings_of(&census), "{e:?}");
    assert_eq!(e.sampled, e.crossings, "every pair was tested: {e:?}");
}

/// A sample of cells (the first version) missed three in four crossings of a
/// random 12³ box: the grid of long edge images has a few crowded cells whose
/// crossings per pair differ. Pairs drawn uniformly give the count within a few
/// percent (400,000 pairs: about 1% for a crossing share near 20%).
#[test]
fn a_sampled_estimate_is_within_five_percent_of_the_crossings() {
    for seed in [1, 2] {
        let (cx, map) = random_box(5, seed);
        let (census, e) = census_and_estimate(&cx, &map);
        let actual = crossings_of(&census) as f64;
        assert!(e.pairs_tested < e.crossings * 10, "a sample, not every pair: {e:?}");
        let err = (e.crossings as f64 - actual).abs() / actual;
        assert!(err < 0.05, "seed {seed}: estimated {} crossings, the census met {actual} ({:.1}%)", e.crossings, 100.0 * err);
        let items = census.items.len() as f64;
        assert!((e.items as f64) > 0.5 * items && (e.items as f64) < 2.0 * items, "seed {seed}: {} items, {items} in the census", e.items);
    }
}

#[test]
fn an_error_of_the_estimate_hook_stops_the_run() {
    let (cx, map) = random_box(2, 3);
    let hook = |_: &Estimate| Err(Error::Input("too big".into()));
    let got = classify_with(&cx, &map, None, &Hooks { estimate: Some(&hook), ..Hooks::none() });
    assert!(matches!(got, Err(Error::Input(m)) if m == "too big"));
}

#[test]
fn max_memory_refuses_a_run_estimated_above_it_and_runs_one_below() {
    let d = scratch("census_estimate", "cli");
    let mesh = d.join("box.vtu");
    let (code, _, err) = reebcat(&["mesh", "generate", "grid", "--dims", "3,3,3", "--map", "float", "--out", s(&mesh)]);
    assert_eq!(code, 0, "{err}");
    let run = |max: &str| reebcat(&["classify", s(&mesh), "--fields", "f,g", "--max-memory", max, "--json", "-q"]);
    let (code, out, err) = run("1K");
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty(), "nothing printed: {out}");
    assert!(
        err.starts_with("error: classify: the census needs about ") && err.contains("more than --max-memory 1.0 kB: not started"),
        "{err}"
    );
    let (code, out, err) = run("64G");
    assert!(code == 0 || code == 1, "{err}");
    assert!(out.contains("\"items\""), "{out}");
    let (code, _, err) = reebcat(&["classify", s(&mesh), "--fields", "f,g", "--max-memory", "lots"]);
    assert_eq!(code, 2);
    assert!(err.contains("'lots': expected a size such as 4G"), "{err}");
    // reeb-space shares the flag (its census is the same).
    let (code, _, err) = reebcat(&["reeb-space", s(&mesh), "--fields", "f,g", "--max-memory", "1K", "-q"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("more than --max-memory"), "{err}");
}
