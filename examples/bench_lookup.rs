//! Times `catalog::lookup::Index` queries on a catalogue file (used by
//! scripts/bench-lookup; figures in docs/PERFORMANCE.md).
//!
//! Usage: `cargo run --release --example bench_lookup -- FILE [ROUNDS]`.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use reebcat::catalog::lookup::Index;

fn time_per_query(label: &str, queries: usize, rounds: usize, mut f: impl FnMut() -> usize) {
    // Best of `rounds`: the machine is shared, the minimum is the least disturbed.
    let mut best = f64::INFINITY;
    let mut hits = 0;
    for _ in 0..rounds {
        let t = Instant::now();
        hits = black_box(f());
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!("{label:<44} {:>9.2} µs/query  ({queries} queries, {hits} hits, best of {rounds})", best * 1e6 / queries as f64);
}

fn main() -> reebcat::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let path = PathBuf::from(args.get(1).map(String::as_str).unwrap_or("catalog/v1/catalogue.json"));
    let rounds: usize = args.get(2).and_then(|r| r.parse().ok()).unwrap_or(5);
    let t = Instant::now();
    let idx = Index::load(&path)?;
    println!("load + index {} ({} entries): {:.1} ms", path.display(), idx.len(), t.elapsed().as_secs_f64() * 1e3);
    let entries = idx.entries()?;
    let canon: Vec<_> = entries.iter().map(|e| e.signature.graph.clone()).collect();
    let moved: Vec<_> = canon.iter().map(|g| g.rotated(1 % g.m()).reversed()).collect();
    let texts: Vec<String> = moved.iter().map(|g| g.to_text()).collect();
    let vertices: Vec<(String, String, String)> = entries
        .iter()
        .filter(|e| e.kind == reebcat::catalog::Kind::Vertex)
        .map(|e| {
            let p: Vec<String> = e.representative.pairing.iter().map(|[a, b]| format!("{a}-{b}")).collect();
            (e.representative.domain.clone(), e.representative.dtp.clone(), p.join(","))
        })
        .collect();
    time_per_query("by_canonical (hash only)", canon.len(), rounds, || canon.iter().map(|g| idx.by_canonical(g).map(|v| v.len()).unwrap_or(0)).sum());
    time_per_query("by_signature (canonical form + hash)", moved.len(), rounds, || moved.iter().map(|g| idx.by_signature(g).map(|v| v.len()).unwrap_or(0)).sum());
    time_per_query("by_text (parse + canonical form + hash)", texts.len(), rounds, || {
        texts.iter().map(|t| idx.by_text(t).map(|v| v.len()).unwrap_or(0)).sum()
    });
    time_per_query("by_vertex (parse sphere, DTP; star fiber; ...)", vertices.len(), rounds, || {
        vertices.iter().map(|(s, d, p)| idx.by_vertex(s, d, p).map(|v| v.len()).unwrap_or(0)).sum()
    });
    Ok(())
}
