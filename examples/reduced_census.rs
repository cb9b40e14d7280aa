//! Per vertex degree: DTP orbits, distinct star fibers, distinct reduced star
//! fibers (up to renumbering the exits and rotating the regions), and the outer
//! pairings each level has to evaluate — issue 13's "measure first", printed as
//! a row of the table in docs/PERFORMANCE.md.
//!
//! `cargo run --release --example reduced_census -- 8`; `-- 9 orbits` only counts the
//! DTP orbits (the full row at n = 9 takes hours); `-- 8 codes` also computes every
//! orbit's star fiber code and reports the time per orbit.
use std::collections::{HashMap, HashSet};

use reebcat::enumerate::reduced::reduce;
use reebcat::fiber::coder::FiberCoder;
use reebcat::fiber::star::{StarFiber, StarShape};
use reebcat::pairing::matchings_count;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(7);
    let mode = std::env::args().nth(2);
    let orbits_only = mode.as_deref() == Some("orbits");
    let codes_only = mode.as_deref() == Some("codes");
    let start = std::time::Instant::now();
    let (mut orbits, mut pairings) = (0u64, 0u64);
    let mut exact: HashMap<Vec<u8>, Box<[u8]>> = HashMap::new();
    let mut reduced: HashSet<Box<[u8]>> = HashSet::new();
    let (mut pairings_exact, mut pairings_reduced) = (0u64, 0u64);
    let (mut coder, mut code) = (FiberCoder::default(), Vec::new());
    for s in reebcat::sphere::generate::all_spheres(n) {
        let s = reebcat::sphere::Sphere::from_triangles(n, &s.sorted_triangles()).expect("a sphere");
        let group: Vec<Vec<u32>> = s.automorphisms().into_iter().map(|a| a.perm).collect();
        let shape = StarShape::new(&s);
        reebcat::dtp::orbit::for_each_orbit_with_prefix(n, &group, &[], |rep, _| {
            orbits += 1;
            if orbits_only {
                return;
            }
            if codes_only {
                pairings += coder.code(&s, &shape, rep, &mut code).expect("small star").exits as u64;
                return;
            }
            let coded = coder.code(&s, &shape, rep, &mut code).expect("small star");
            let e = matchings_count(coded.exits);
            pairings += e;
            if !exact.contains_key(&code) {
                pairings_exact += e;
                let red = reduce(&StarFiber::with_shape(&s, &shape, rep)).expect("small star");
                if reduced.insert(red.code.clone()) {
                    pairings_reduced += e;
                }
                exact.insert(code.clone(), red.code);
            }
        });
    }
    if codes_only {
        let secs = start.elapsed().as_secs_f64();
        println!("n = {n}: {orbits} orbits coded in {secs:.1} s, {:.2} µs per orbit ({pairings} exits)", 1e6 * secs / orbits as f64);
        return;
    }
    if orbits_only {
        println!("| {n} | {orbits} | — | — | — | — | — | {:.1} s (orbits only) |", start.elapsed().as_secs_f64());
        return;
    }
    println!(
        "| {n} | {orbits} | {} | {} | {pairings} | {pairings_exact} | {pairings_reduced} | {:.1} s |",
        exact.len(),
        reduced.len(),
        start.elapsed().as_secs_f64()
    );
}
