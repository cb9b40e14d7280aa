use reebcat::enumerate::{crossing, edge, Tally};
fn main() {
    for k in [0usize, 2, 3, 4, 5] {
        let mut t = Tally::new();
        let c = edge::tally_edges(k, &mut t).unwrap();
        println!("edge k={k}: {:?}", c);
        for (s, cc) in t.sorted() { println!("   sheets {:?} o={} no={}", s.sheets(), cc.orientable, cc.non_orientable); }
    }
    for (k, m) in [(2usize, 2usize), (2, 3), (3, 3)] {
        let mut t = Tally::new();
        let c = crossing::tally_crossings(k, m, &mut t).unwrap();
        println!("crossing {k},{m}: {:?} classes {}", c, t.classes.len());
        for (s, cc) in t.sorted() { println!("   sheets {:?} o={} no={}", s.sheets(), cc.orientable, cc.non_orientable); }
    }
    let t0 = std::time::Instant::now();
    let c = edge::count_pairings(8);
    println!("k=8 {:?} classes {}", t0.elapsed(), c.len());
}
