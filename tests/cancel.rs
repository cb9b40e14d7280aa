//! Issue 27, item 8: Python's `classify` ignored Ctrl-C until it finished (52 s on
//! a random 10³ box). The long computations poll a [`Cancel`] flag; the Python
//! package sets it on a signal (python/tests/test_interrupt.py). Here: a flag set
//! before the start stops each at once, and one set while it runs stops it within
//! a second, with `Error::Cancelled` (exit code 130, as a shell reports SIGINT).

use std::time::{Duration, Instant};

use reebcat::cancel::Cancel;
use reebcat::classify::classify_arrays;
use reebcat::generate::{freudenthal_box, random_map, MapKind};
use reebcat::reeb_space::reeb_space_arrays;
use reebcat::scalar::join_split::merge_trees_of_cancellable;
use reebcat::scalar::{Grid, VertexOrder};
use reebcat::Error;

/// A box of `n³` cubes as arrays, with a random float map.
fn arrays(n: usize) -> (usize, Vec<[i64; 4]>, Vec<f64>, Vec<f64>) {
    let raw = freudenthal_box(n, n, n).unwrap();
    let tets = raw.tets.iter().map(|t| t.map(i64::from)).collect();
    let (f, g) = random_map(raw.n_vertices, MapKind::Float, 7);
    (raw.n_vertices, tets, f, g)
}

/// Runs `work` with a flag set after `after`; the result and how long after
/// the flag was set it returned.
fn cancelled_after<T: Send>(after: Duration, work: impl FnOnce(&Cancel) -> reebcat::Result<T> + Send) -> (reebcat::Result<T>, Duration) {
    let cancel = Cancel::new();
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let r = work(&cancel);
            (r, Instant::now())
        });
        std::thread::sleep(after);
        let set = Instant::now();
        cancel.cancel();
        let (r, done) = worker.join().unwrap();
        (r, done.saturating_duration_since(set))
    })
}

#[test]
fn a_flag_set_before_the_start_stops_every_computation() {
    let (n, tets, f, g) = arrays(2);
    let c = Cancel::new();
    c.cancel();
    assert!(matches!(classify_arrays(n, &tets, &f, &g, None, &c), Err(Error::Cancelled)));
    assert!(matches!(reeb_space_arrays(n, &tets, &f, &g, None, None, &c), Err(Error::Cancelled)));
    let values: Vec<f64> = (0..1000).map(|i| ((i * 7919) % 1000) as f64).collect();
    let grid = Grid::new(10, 10, 10).unwrap();
    let order = VertexOrder::new(&values).unwrap();
    assert!(matches!(merge_trees_of_cancellable(&grid, &order, &c), Err(Error::Cancelled)));
    // Not set: the same calls complete.
    assert!(classify_arrays(n, &tets, &f, &g, None, Cancel::never()).is_ok());
    assert!(merge_trees_of_cancellable(&grid, &order, Cancel::never()).is_ok());
    assert_eq!(Error::Cancelled.exit_code(), 130);
    assert_eq!(Error::Cancelled.to_string(), "interrupted");
}

#[test]
fn a_flag_set_while_classify_runs_stops_it_within_a_second() {
    // A random 8³ box: tens of seconds of crossings to walk.
    let (n, tets, f, g) = arrays(8);
    let (r, took) = cancelled_after(Duration::from_millis(1500), |c| classify_arrays(n, &tets, &f, &g, None, c));
    assert!(matches!(r, Err(Error::Cancelled)), "the census finished before the flag: make the box larger");
    assert!(took < Duration::from_secs(1), "classify took {took:?} to stop");
}

#[test]
fn a_flag_set_while_the_reeb_space_is_computed_stops_it_within_a_second() {
    let (n, tets, f, g) = arrays(5);
    let (r, took) = cancelled_after(Duration::from_millis(1500), |c| reeb_space_arrays(n, &tets, &f, &g, None, None, c));
    assert!(matches!(r, Err(Error::Cancelled)), "the Reeb space finished before the flag: make the box larger");
    assert!(took < Duration::from_secs(1), "reeb_space took {took:?} to stop");
}
