//! Times the canonical labelling of signature graphs (`signature::canonical`) on the
//! published catalogue: every entry's graph, once per rotation of its regions (so
//! that the input is not already canonical). The canonical form is the largest cost
//! of the catalogue's transitions and of new raw keys in the enumeration
//! (docs/PERFORMANCE.md).
//!
//! `cargo run --release --example canonical_forms [-- CATALOGUE]`
fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "catalog/v2/catalogue.json".into());
    let cat = match reebcat::catalog::load(std::path::Path::new(&path)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("canonical_forms: {e}");
            std::process::exit(1);
        }
    };
    let start = std::time::Instant::now();
    let mut forms = 0u64;
    for e in &cat.entries {
        let g = &e.signature.graph;
        for s in 0..g.m() {
            assert_eq!(&g.rotated(s).canonical(), g, "{}: a stored graph is its own canonical form", e.id);
            forms += 1;
        }
    }
    let secs = start.elapsed().as_secs_f64();
    println!("{forms} canonical forms of {} graphs in {secs:.2} s: {:.1} µs each", cat.entries.len(), 1e6 * secs / forms as f64);
}
