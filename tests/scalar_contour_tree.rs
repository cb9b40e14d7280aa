//! Contour trees, merge trees, hypersweeps and branch decompositions against
//! brute force: level-set component counts from the tetrahedra, sublevel-set
//! component counts from the edges, explicit subtree walks, explicit paths.

use proptest::prelude::*;
use reebcat::io::read_tet;
use reebcat::mesh::Complex;
use reebcat::generate::SplitMix64;
use reebcat::scalar::level_set::{count_components, regular_values};
use reebcat::scalar::*;

fn random_field(n: usize, seed: u64, levels: u64) -> Vec<f64> {
    let mut r = SplitMix64(seed);
    (0..n)
        .map(|_| {
            if levels == 0 {
                r.next_f64()
            } else {
                (r.next_u64() % levels) as f64
            }
        })
        .collect()
}

/// The contour tree has the right number of arcs crossing every regular value.
fn check_against_level_sets<G: Neighbours>(g: &G, tets: &[[u32; 4]], values: &[f64]) {
    let ct = contour_tree(g, values).unwrap();
    assert_eq!(ct.arcs.len() + 1, values.len());
    for a in &ct.arcs {
        assert!(ct.order.below(a[0], a[1]), "arc {a:?} not monotone");
    }
    let st = ct.supertree();
    for c in regular_values(values) {
        let want = count_components(tets, values, c);
        let aug = ct
            .arcs
            .iter()
            .filter(|a| values[a[0] as usize] < c && c < values[a[1] as usize])
            .count();
        let sup = st
            .arcs
            .iter()
            .filter(|a| {
                values[st.nodes[a.lo as usize] as usize] < c
                    && c < values[st.nodes[a.hi as usize] as usize]
            })
            .count();
        assert_eq!(aug, want, "augmented tree at level {c}");
        assert_eq!(sup, want, "supertree at level {c}");
    }
}

#[test]
fn grid_fields_match_level_sets() {
    for (seed, dims, levels) in [
        (1, [4, 4, 4], 0),
        (2, [5, 3, 4], 0),
        (3, [4, 4, 4], 3),
        (4, [6, 2, 3], 2),
        (5, [3, 3, 7], 4),
        (6, [5, 5, 2], 0),
    ] {
        let g = Grid::new(dims[0], dims[1], dims[2]).unwrap();
        let f = random_field(g.n_vertices(), seed, levels);
        check_against_level_sets(&g, &g.tets(), &f);
    }
}

#[test]
fn closed_three_spheres_match_level_sets() {
    for name in ["S3_bd4simplex", "S3_600cell"] {
        let md = read_tet(std::path::Path::new(&format!("fixtures/scalar/{name}.tet"))).unwrap();
        assert!(md.complex.is_closed());
        for seed in 0..4 {
            let f = random_field(
                md.complex.n_vertices(),
                seed,
                if seed % 2 == 0 { 0 } else { 3 },
            );
            check_against_level_sets(&md.complex, md.complex.tets(), &f);
        }
    }
}

#[test]
fn mesh_with_boundary_matches_level_sets() {
    // The Freudenthal tets of a 4x3x3 grid as an explicit Complex (a 3-ball).
    let g = Grid::new(4, 3, 3).unwrap();
    let cx = Complex::new(g.n_vertices(), g.tets()).unwrap();
    assert!(!cx.is_closed());
    for seed in 10..14 {
        let f = random_field(g.n_vertices(), seed, if seed % 2 == 0 { 0 } else { 2 });
        check_against_level_sets(&cx, cx.tets(), &f);
        // Same tree through the grid's implicit neighbours and the mesh's edges.
        let (a, b) = (
            contour_tree(&g, &f).unwrap(),
            contour_tree(&cx, &f).unwrap(),
        );
        let (mut x, mut y) = (a.arcs.clone(), b.arcs.clone());
        x.sort();
        y.sort();
        assert_eq!(x, y);
    }
}

/// Components of `{f <= c}` on the graph, counted directly.
fn sublevel_components(edges: &[[u32; 2]], values: &[f64], c: f64, above: bool) -> usize {
    let n = values.len();
    let inside = |v: u32| {
        if above {
            values[v as usize] > c
        } else {
            values[v as usize] < c
        }
    };
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for &[a, b] in edges {
        if inside(a) && inside(b) {
            let (x, y) = (find(&mut parent, a as usize), find(&mut parent, b as usize));
            parent[x] = y;
        }
    }
    (0..n as u32)
        .filter(|&v| inside(v) && find(&mut parent, v as usize) == v as usize)
        .count()
}

#[test]
fn merge_tree_pairs_count_sublevel_components() {
    for (seed, levels) in [(20, 0), (21, 3), (22, 2), (23, 0)] {
        let g = Grid::new(5, 4, 4).unwrap();
        let f = random_field(g.n_vertices(), seed, levels);
        let order = VertexOrder::new(&f).unwrap();
        let edges = g.edges();
        for (tree, above) in [
            (split_tree(&g, &order), false),
            (join_tree(&g, &order), true),
        ] {
            let pairs = tree.persistence_pairs(&order);
            for c in regular_values(&f) {
                // Pairs alive at c, plus the essential class once the set is non-empty.
                let alive = pairs
                    .iter()
                    .filter(|&&(b, d)| {
                        let (fb, fd) = (f[b as usize], f[d as usize]);
                        if above {
                            fd < c && c < fb
                        } else {
                            fb < c && c < fd
                        }
                    })
                    .count();
                let nonempty = f.iter().any(|&v| if above { v > c } else { v < c }) as usize;
                assert_eq!(
                    alive + nonempty,
                    sublevel_components(&edges, &f, c, above),
                    "level {c}"
                );
            }
        }
    }
}

fn measures_all_ways(ct: &ContourTree, st: &SuperTree) {
    let naive = subtree_measures_naive(st);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let par = pool.install(|| subtree_measures(st));
        assert_eq!(par, naive, "{threads} threads");
    }
    // Volumes of the two sides of an arc cover the tree (its regular nodes counted twice).
    for (i, a) in st.arcs.iter().enumerate() {
        assert_eq!(
            naive.up[i].volume + naive.down[i].volume,
            ct.n_vertices() as u64 + a.n_regular as u64
        );
    }
}

#[test]
fn hypersweep_equals_naive_reference() {
    for (seed, dims, levels) in [
        (30, [6, 6, 6], 0),
        (31, [7, 5, 3], 3),
        (32, [9, 9, 9], 0),
        (33, [4, 4, 4], 2),
        (34, [16, 16, 16], 0),
    ] {
        let g = Grid::new(dims[0], dims[1], dims[2]).unwrap();
        let f = random_field(g.n_vertices(), seed, levels);
        let ct = contour_tree(&g, &f).unwrap();
        measures_all_ways(&ct, &ct.supertree());
    }
}

/// Brute-force W-diameter: the most monotone pieces along any node-to-node path.
fn w_diameter_brute(st: &SuperTree) -> usize {
    let adj = st.adjacency();
    let mut best = 0;
    for s in 0..st.nodes.len() {
        // DFS with (node, parent, direction of last arc, pieces so far).
        let mut stack = vec![(s as u32, u32::MAX, None::<bool>, 0usize)];
        while let Some((v, p, dir, k)) = stack.pop() {
            best = best.max(k);
            for &(_, w, up) in &adj[v as usize] {
                if w != p {
                    let k2 = if dir == Some(up) { k } else { k + 1 };
                    stack.push((w, v, Some(up), k2));
                }
            }
        }
    }
    best
}

fn check_decomposition(ct: &ContourTree, st: &SuperTree, bd: &BranchDecomposition) {
    let n = bd.branches.len();
    let mut seen = vec![0; st.arcs.len()];
    for (i, b) in bd.branches.iter().enumerate() {
        for w in b.arcs.windows(2) {
            assert_eq!(
                st.arcs[w[0] as usize].hi, st.arcs[w[1] as usize].lo,
                "branch {i} not a path"
            );
        }
        for &a in &b.arcs {
            seen[a as usize] += 1;
        }
        let ends = [
            st.nodes[st.arcs[b.arcs[0] as usize].lo as usize],
            st.nodes[st.arcs[*b.arcs.last().unwrap() as usize].hi as usize],
        ];
        assert!(ends.contains(&b.extremum) && ends.contains(&b.saddle));
        assert!(matches!(ct.kind(b.extremum), NodeKind::Min | NodeKind::Max));
        match b.parent {
            None => assert_eq!(i, n - 1, "only the master (last) has no parent"),
            Some(p) => {
                assert!(p > i, "parents come after children");
                let on_parent = bd.branches[p].arcs.iter().any(|&a| {
                    let a = &st.arcs[a as usize];
                    st.nodes[a.lo as usize] == b.saddle || st.nodes[a.hi as usize] == b.saddle
                });
                assert!(on_parent, "branch {i}'s saddle is not on its parent");
                if bd.measure != Measure::Height {
                    // Local rule: the subtree behind a child lies inside its parent's.
                    assert!(b.importance <= bd.branches[p].importance);
                }
            }
        }
    }
    assert!(seen.iter().all(|&c| c == 1), "arcs not partitioned");
    // Leaves = number of branches + 1.
    let leaves = st
        .nodes
        .iter()
        .filter(|&&v| matches!(ct.kind(v), NodeKind::Min | NodeKind::Max))
        .count();
    assert_eq!(leaves, n + 1);
}

fn pairs_of(bd: &BranchDecomposition) -> Vec<(u32, u32)> {
    let mut p: Vec<(u32, u32)> = bd
        .branches
        .iter()
        .map(|b| (b.extremum.min(b.saddle), b.extremum.max(b.saddle)))
        .collect();
    p.sort();
    p
}

#[test]
fn branch_decompositions_are_valid_and_agree_without_w_structures() {
    let mut compared_w_free = 0;
    let mut differed = Vec::new();
    for seed in 0..60u64 {
        let dims = [
            3 + (seed % 4) as usize,
            3 + (seed % 3) as usize,
            2 + (seed % 2) as usize,
        ];
        let g = Grid::new(dims[0], dims[1], dims[2]).unwrap();
        let f = random_field(
            g.n_vertices(),
            100 + seed,
            if seed % 3 == 0 { 3 } else { 0 },
        );
        let ct = contour_tree(&g, &f).unwrap();
        let st = ct.supertree();
        if st.arcs.is_empty() {
            continue;
        }
        let ms = subtree_measures(&st);
        let wd = w_diameter(&st);
        assert_eq!(wd, w_diameter_brute(&st), "seed {seed}");
        let mut by = Vec::new();
        for m in [Measure::Height, Measure::Volume, Measure::SubtreeHeight] {
            let bd = branch_decomposition(&ct, &st, &ms, m).unwrap();
            check_decomposition(&ct, &st, &bd);
            for n in 1..=bd.branches.len() {
                let keep = bd.kept(Simplify::TopN(n));
                if m != Measure::Height {
                    assert_eq!(
                        keep.iter().filter(|&&k| k).count(),
                        n,
                        "top {n} is closed under parents"
                    );
                }
                let (nodes, arcs) = bd.simplified_tree(&st, &keep);
                assert_eq!(nodes.len(), arcs.len() + 1, "simplified tree is a tree");
            }
            by.push(bd);
        }
        if wd <= 2 {
            compared_w_free += 1;
            assert_eq!(
                pairs_of(&by[0]),
                pairs_of(&by[2]),
                "seed {seed}: height and subtree height differ without W"
            );
        } else if pairs_of(&by[0]) != pairs_of(&by[2]) {
            differed.push(wd);
        }
    }
    assert!(
        compared_w_free > 5,
        "too few W-free trees sampled ({compared_w_free})"
    );
    eprintln!("W-free trees compared: {compared_w_free}; decompositions differed at W-diameters {differed:?}");
}

/// A hand-made W-structure (diameter 3): the subtree behind the short branch to
/// Q holds a minimum m below the saddle s, reachable only by turning at t. The
/// expected pairings are derived by hand from the two definitions:
/// * classical: valid leaves P (height 10) and m (height 8 at t); prune m, then t
///   is regular and Q's branch reaches s with height 8 < 10, so Q pairs with s;
/// * subtree height at s: behind P the range is 10, behind t it is 8 − (−3) = 11,
///   so P pairs with s and Q–t–s–g is the master.
#[test]
fn w_structure_separates_height_from_subtree_height() {
    // vertices:  g      s    m     t    Q    P
    let f = vec![-20.0, 0.0, -3.0, 5.0, 8.0, 10.0];
    let (g, s, m, t, q, p) = (0u32, 1, 2, 3, 4, 5);
    let arcs = vec![[g, s], [s, p], [s, t], [m, t], [t, q]];
    let order = VertexOrder::new(&f).unwrap();
    let ct = ContourTree::from_arcs(f, order, arcs);
    let st = ct.supertree();
    assert_eq!(w_diameter(&st), 3);
    assert_eq!(w_diameter_brute(&st), 3);
    let ms = subtree_measures(&st);
    let h = branch_decomposition(&ct, &st, &ms, Measure::Height).unwrap();
    let sh = branch_decomposition(&ct, &st, &ms, Measure::SubtreeHeight).unwrap();
    check_decomposition(&ct, &st, &h);
    check_decomposition(&ct, &st, &sh);
    let norm = |v: Vec<(u32, u32)>| {
        let mut v: Vec<(u32, u32)> = v.into_iter().map(|(a, b)| (a.min(b), a.max(b))).collect();
        v.sort();
        v
    };
    assert_eq!(pairs_of(&h), norm(vec![(m, t), (q, s), (p, g)]));
    assert_eq!(pairs_of(&sh), norm(vec![(m, t), (p, s), (q, g)]));
    // Top-2 simplification keeps the same extrema but pairs them differently.
    let kept_pairs = |bd: &BranchDecomposition| {
        let k = bd.kept(Simplify::TopN(2));
        let mut e: Vec<(u32, u32)> = bd
            .branches
            .iter()
            .zip(&k)
            .filter(|x| *x.1)
            .map(|(b, _)| (b.extremum.min(b.saddle), b.extremum.max(b.saddle)))
            .collect();
        e.sort();
        e
    };
    assert_eq!(kept_pairs(&h), vec![(g, p), (s, q)]);
    assert_eq!(kept_pairs(&sh), vec![(g, q), (s, p)]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]
    #[test]
    fn random_tied_grids(vals in proptest::collection::vec(0u8..3, 27..=27), dims in 0usize..3) {
        let d = [[3usize, 3, 3], [9, 3, 1], [3, 9, 1]][dims];
        let g = Grid::new(d[0], d[1], d[2]).unwrap();
        let f: Vec<f64> = vals.iter().map(|&v| v as f64).collect();
        if d[2] == 1 {
            // Flat grid: a triangulated disk; check with triangles.
            let ct = contour_tree(&g, &f).unwrap();
            prop_assert_eq!(ct.arcs.len() + 1, f.len());
        } else {
            check_against_level_sets(&g, &g.tets(), &f);
        }
        let ct = contour_tree(&g, &f).unwrap();
        let st = ct.supertree();
        let ms = subtree_measures(&st);
        prop_assert_eq!(&ms, &subtree_measures_naive(&st));
        for m in [Measure::Height, Measure::Volume, Measure::SubtreeHeight] {
            let bd = branch_decomposition(&ct, &st, &ms, m).unwrap();
            if !st.arcs.is_empty() {
                check_decomposition(&ct, &st, &bd);
            }
        }
    }
}
