//! Times the steps after the enumeration on a sealed catalogue file: transitions,
//! the content hash and the JSON text (`cargo run --release --example
//! catalogue_post -- FILE`), as a degree-9 run performs them.
use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).expect("usage: catalogue_post FILE");
    let t = Instant::now();
    let mut cat = match reebcat::catalog::load(std::path::Path::new(&path)) {
        Ok(c) => c,
        Err(e) => panic!("{path}: {e}"),
    };
    println!("load {:.1} s ({} entries)", t.elapsed().as_secs_f64(), cat.entries.len());
    let t = Instant::now();
    if let Err(e) = reebcat::catalog::simplify::add_transitions(&mut cat.entries) {
        panic!("{path}: {e}");
    }
    println!("transitions {:.1} s", t.elapsed().as_secs_f64());
    let t = Instant::now();
    let h = reebcat::catalog::json::content_hash(&cat);
    println!("content hash {:.1} s ({h})", t.elapsed().as_secs_f64());
    let t = Instant::now();
    let text = reebcat::catalog::json::to_json(&cat);
    println!("JSON text {:.1} s ({} bytes)", t.elapsed().as_secs_f64(), text.len());
}
