//! Times `reebcat classify`'s stages on a Freudenthal box (used by
//! scripts/bench-classify; figures in docs/PERFORMANCE.md).
//!
//! Usage: `cargo run --release --example bench_classify -- NX NY NZ smooth|noisy|random [SEED]`.
//!
//! * `smooth`: `f = x + a·u`, `g = sin(0.31x) + sin(0.23y) + sin(0.17z) + a·u'`
//!   with `u, u'` uniform in `[-1, 1)`, `a = 0.01`, as floats;
//! * `noisy`: the same with `a = 0.2` (many more singular simplices);
//! * `random`: `f, g` uniform in `[0, 1)`: the worst case. Every edge image is long,
//!   so the crossings are quadratic in the number of Jacobi edges and the fiber
//!   over a point meets a fixed fraction of all tetrahedra. The example first
//!   estimates both by sampling and runs the full census only when it is feasible.

use std::time::Instant;

use reebcat::bivariate::crossing::crossings;
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::JacobiSet;
use reebcat::bivariate::outer_walk::{
    crossing_outer_walked, edge_outer_walked, vertex_outer_walked,
};
use reebcat::classify::{classify, Outcome};
use reebcat::generate::{freudenthal_box, Rng};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::predicates::segments_cross_sos;

/// Crossings beyond which the census is not attempted (hours of work, and more
/// items than memory holds).
const CROSSING_LIMIT: f64 = 2e7;
/// Predicted outer-pairing work beyond which the census is not attempted.
const CPU_LIMIT: f64 = 1200.0;

fn secs(t: Instant) -> f64 {
    t.elapsed().as_secs_f64()
}

fn main() -> reebcat::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let dim = |i: usize| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(20usize);
    let (nx, ny, nz) = (dim(1), dim(2), dim(3));
    let kind = args
        .get(4)
        .map(String::as_str)
        .unwrap_or("smooth")
        .to_string();
    let seed: u64 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(1);
    let t = Instant::now();
    let raw = freudenthal_box(nx, ny, nz)?;
    let pos = raw.positions.clone().unwrap_or_default();
    let cx = Complex::build(raw.n_vertices, raw.tets, "box")?;
    println!(
        "box {nx}x{ny}x{nz}: {} vertices, {} edges, {} tetrahedra; built in {:.2} s; {} threads",
        cx.n_vertices(),
        cx.n_edges(),
        cx.n_tets(),
        secs(t),
        rayon::current_num_threads()
    );
    let mut rng = Rng::new(seed);
    let values: Vec<[f64; 2]> = pos
        .iter()
        .map(|&[x, y, z]| match kind.as_str() {
            "random" => [rng.unit(), rng.unit()],
            _ => {
                let a = if kind == "noisy" { 0.2 } else { 0.01 };
                let u = 2.0 * rng.unit() - 1.0;
                let w = 2.0 * rng.unit() - 1.0;
                [
                    x + a * u,
                    (0.31 * x).sin() + (0.23 * y).sin() + (0.17 * z).sin() + a * w,
                ]
            }
        })
        .collect();
    let map = BivariateMap::new(values)?;
    println!("map: {kind} (seed {seed})");

    let t = Instant::now();
    let mesh = BivariateMesh::new(&cx, &map)?;
    let t_mesh = secs(t);
    let t = Instant::now();
    let js = JacobiSet::new(&mesh);
    let jac = js.jacobi_edges();
    let t_js = secs(t);
    println!(
        "BivariateMesh::new {t_mesh:.2} s; Jacobi set {t_js:.2} s: {} Jacobi edges of {}",
        jac.len(),
        cx.n_edges()
    );

    // Estimate the crossings from random pairs before searching for them all.
    let samples = 200_000usize;
    let mut hits = 0usize;
    if jac.len() >= 2 {
        for _ in 0..samples {
            let (i, j) = (rng.below(jac.len()), rng.below(jac.len()));
            if i == j {
                continue;
            }
            let [a, b] = cx.edges()[jac[i] as usize];
            let [c, d] = cx.edges()[jac[j] as usize];
            if segments_cross_sos(mesh.values(), a, b, c, d) {
                hits += 1;
            }
        }
    }
    let pairs = jac.len() as f64 * (jac.len() as f64 - 1.0) / 2.0;
    let estimate = pairs * hits as f64 / samples as f64;
    println!("crossings estimated from {samples} random pairs: {estimate:.3e} ({hits} hits)");

    // Outer-pairing cost per simplex on a sample.
    let singular: Vec<u32> = (0..cx.n_vertices() as u32)
        .filter(|&v| {
            !cx.is_boundary_vertex(v)
                && cx
                    .vertex_edges(v)
                    .iter()
                    .any(|&e| js.edges[e as usize].is_jacobi())
        })
        .collect();
    let sample: Vec<u32> = (0..singular.len().min(200))
        .map(|_| singular[rng.below(singular.len())])
        .collect();
    let t = Instant::now();
    for &v in &sample {
        vertex_outer_walked(&mesh, v)?;
    }
    let per_vertex = secs(t) / sample.len().max(1) as f64;
    let esample: Vec<u32> = (0..jac.len().min(200))
        .map(|_| jac[rng.below(jac.len())])
        .collect();
    let t = Instant::now();
    for &e in &esample {
        edge_outer_walked(&mesh, &js.edges[e as usize])?;
    }
    let per_edge = secs(t) / esample.len().max(1) as f64;
    println!(
        "singular interior vertices {}; walked outer pairing {:.3} ms per vertex, {:.3} ms per Jacobi edge (sample of {}, one thread)",
        singular.len(),
        per_vertex * 1e3,
        per_edge * 1e3,
        sample.len()
    );
    // The reference path: one whole-mesh fiber per simplex.
    let t = Instant::now();
    let few = &sample[..sample.len().min(5)];
    for &v in few {
        reebcat::bivariate::outer::vertex_outer(&mesh, v)?;
    }
    println!(
        "whole-fiber outer pairing (bivariate::outer, the reference) {:.1} ms per vertex (sample of {})",
        secs(t) * 1e3 / few.len().max(1) as f64,
        few.len()
    );
    let vertices_and_edges = singular.len() as f64 * per_vertex + jac.len() as f64 * per_edge;
    if estimate > CROSSING_LIMIT {
        println!(
            "NOT RUN: about {estimate:.2e} crossings (> {CROSSING_LIMIT:.0e}); the vertices and edges alone would take about {vertices_and_edges:.0} CPU-s"
        );
        return Ok(());
    }
    let t = Instant::now();
    let xs = crossings(&mesh, &jac);
    println!("crossings {:.2} s: {} crossings", secs(t), xs.len());
    let csample: Vec<usize> = (0..xs.len().min(100))
        .map(|_| rng.below(xs.len()))
        .collect();
    let t = Instant::now();
    for &i in &csample {
        let c = &xs[i];
        crossing_outer_walked(&mesh, c, &js.edges[c.e1 as usize], &js.edges[c.e2 as usize])?;
    }
    let per_crossing = secs(t) / csample.len().max(1) as f64;
    let predicted = vertices_and_edges + xs.len() as f64 * per_crossing;
    println!(
        "walked outer pairing {:.3} ms per crossing (sample of {}); predicted census work {predicted:.0} CPU-s",
        per_crossing * 1e3,
        csample.len()
    );
    if predicted > CPU_LIMIT {
        println!("NOT RUN: the census would take about {predicted:.0} CPU-s (> {CPU_LIMIT:.0})");
        return Ok(());
    }
    let t = Instant::now();
    let census = classify(&cx, &map, None)?;
    let t_classify = secs(t);
    let count = |o: &Outcome| census.items.iter().filter(|i| &i.outcome == o).count();
    let by_kind = |k: reebcat::catalog::Kind| census.items.iter().filter(|i| i.kind == k).count();
    let classes: std::collections::HashSet<_> = census
        .items
        .iter()
        .map(|i| (i.kind, i.params.clone(), i.signature.clone()))
        .collect();
    println!(
        "classify (whole, from the map): {t_classify:.2} s: {} items ({} vertices, {} edges, {} crossings; {} distinct signatures), {} meet the boundary ({} of kinds not catalogued yet), {} separated crossings, {} boundary simplices",
        census.items.len(),
        by_kind(reebcat::catalog::Kind::Vertex),
        by_kind(reebcat::catalog::Kind::Edge),
        by_kind(reebcat::catalog::Kind::Crossing),
        classes.len(),
        census.items.iter().filter(|i| i.boundary_signature.is_some()).count(),
        count(&Outcome::Uncatalogued),
        census.separated_crossings,
        census.boundary_simplices
    );
    Ok(())
}
