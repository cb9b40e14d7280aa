use reebcat::scalar::grid::SplitMix64;
use reebcat::scalar::*;
fn main() {
    let seed = 0u64;
    let dims = [3 + (seed % 4) as usize, 3 + (seed % 3) as usize, 2 + (seed % 2) as usize];
    let g = Grid::new(dims[0], dims[1], dims[2]).unwrap();
    let mut r = SplitMix64(100 + seed);
    let f: Vec<f64> = (0..g.n_vertices()).map(|_| (r.next_u64() % 3) as f64).collect();
    let ct = contour_tree(&g, &f).unwrap();
    let st = ct.supertree();
    for (i, &v) in st.nodes.iter().enumerate() { println!("node {i}: v{v} f={} rank={} {:?}", f[v as usize], ct.order.rank[v as usize], ct.kind(v)); }
    for (i, a) in st.arcs.iter().enumerate() { println!("arc {i}: {} -> {} reg {}", a.lo, a.hi, a.n_regular); }
    let ms = subtree_measures(&ct, &st);
    for m in [Measure::Height, Measure::SubtreeHeight] {
        let bd = branch_decomposition(&ct, &st, &ms, m).unwrap();
        println!("{m:?}");
        for b in &bd.branches { println!("  {:?}", b); }
    }
    for i in 0..st.arcs.len() { println!("arc {i} up {:?} down {:?}", ms.up[i], ms.down[i]); }
}
