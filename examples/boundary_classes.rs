//! The classes of interior edges and crossings whose outer fiber reaches the
//! boundary (proofs/boundary.md, Theorem B5, Lemma B6), with certificates and the
//! time each type took:
//!
//! ```sh
//! cargo run --release --example boundary_classes -- 8 3
//! ```
//!
//! prints, per edge type `k <= K` (first argument, default 6), the partial pairings
//! `T(2k)`, the dihedral orbits and their sum, the classes with a point to `∂M`,
//! and per crossing type `2 <= k <= m` with `2k + 2m <= 14` and `m <= M` (second
//! argument, default 3) the same with the separated pairings; and per type
//! `j ≤ K + 4` of an edge of `∂M` (Lemma B7) its partial pairings `T(j)`, orbits
//! under the path's reversal and classes.

use std::time::Instant;

use reebcat::enumerate::{boundary_edge, crossing_boundary, edge_boundary};

fn arg(i: usize, default: usize) -> Result<usize, String> {
    match std::env::args().nth(i) {
        None => Ok(default),
        Some(s) => s.parse().map_err(|_| format!("argument {i}: '{s}' is not a number")),
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (kmax, mmax) = (arg(1, 6)?, arg(2, 3)?);
    println!("edges: k  T(2k)  (2k-1)!!  orbits  orbit_sum  classes  orientable  non-orientable  seconds");
    for k in 2..=kmax {
        let t = Instant::now();
        let (classes, c) = edge_boundary::enumerate(k)?;
        let ori = classes.values().filter(|x| x.orientable > 0).count();
        let non = classes.values().filter(|x| x.non_orientable > 0).count();
        println!(
            "       {k}  {}  {}  {}  {}  {}  {ori}  {non}  {:.3}",
            c.partial_pairings,
            c.perfect,
            c.orbits,
            c.orbit_sum,
            classes.len(),
            t.elapsed().as_secs_f64()
        );
    }
    println!("edges of dM: j  T(j)  group  orbits  orbit_sum  classes  orientable  non-orientable  seconds");
    for j in (0..=kmax + 4).filter(|&j| j != 1 && j <= boundary_edge::MAX_ENUMERATED) {
        let t = Instant::now();
        let (classes, c) = boundary_edge::enumerate(j)?;
        let ori = classes.values().filter(|x| x.0 > 0).count();
        let non = classes.values().filter(|x| x.1 > 0).count();
        println!(
            "             {j}  {}  {}  {}  {}  {}  {ori}  {non}  {:.3}",
            c.partial_pairings,
            c.group_order,
            c.orbits,
            c.orbit_sum,
            classes.len(),
            t.elapsed().as_secs_f64()
        );
    }
    println!("crossings: k m  T(2k+2m)  perfect  separated  group  orbits  orbit_sum  classes  orientable  seconds");
    for k in 2..=mmax {
        for m in k..=mmax {
            if 2 * (k + m) > crossing_boundary::MAX_POINTS {
                continue;
            }
            let t = Instant::now();
            let (classes, c) = crossing_boundary::enumerate(k, m)?;
            let ori = classes.values().filter(|x| x.orientable > 0).count();
            println!(
                "           {k} {m}  {}  {}  {}  {}  {}  {}  {}  {ori}  {:.3}",
                c.partial_pairings,
                c.perfect,
                c.separated,
                c.group_order,
                c.orbits,
                c.orbit_sum,
                classes.len(),
                t.elapsed().as_secs_f64()
            );
        }
    }
    println!("crossings with an edge of dM: e1 e2  T(q)  separated  group  orbits  orbit_sum  classes  orientable  seconds");
    let label = |e: &crossing_boundary::CrossingEdge| match *e {
        crossing_boundary::CrossingEdge::Interior { k } => format!("{k}"),
        crossing_boundary::CrossingEdge::Boundary { j, .. } => format!("b{j}"),
    };
    for (e1, e2) in crossing_boundary::boundary_crossing_types(2 * (mmax + 2)) {
        let t = Instant::now();
        let (classes, c) = crossing_boundary::enumerate_edges(e1, e2)?;
        let ori = classes.values().filter(|x| x.orientable > 0).count();
        println!(
            "           {} {}  {}  {}  {}  {}  {}  {}  {ori}  {:.3}",
            label(&e1),
            label(&e2),
            c.partial_pairings,
            c.separated,
            c.group_order,
            c.orbits,
            c.orbit_sum,
            classes.len(),
            t.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
