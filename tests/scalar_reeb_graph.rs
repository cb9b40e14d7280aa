//! Reeb graphs of functions on surfaces against brute force (level-set component
//! counts at regular values), against topology (loops of a height function on a
//! torus = genus) and against the contour tree on spheres.

use reebcat::mesh::Complex;
use reebcat::generate::SplitMix64;
use reebcat::scalar::level_set::{count_components, regular_values};
use reebcat::scalar::*;

/// An `n × m` triangulated torus and its vertex positions in R^3.
fn torus(n: usize, m: usize) -> (Vec<[u32; 3]>, Vec<[f64; 3]>) {
    let id = |i: usize, j: usize| ((i % n) * m + (j % m)) as u32;
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..m {
            tris.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            tris.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let (big, small) = (3.0, 1.0);
    let mut pos = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                std::f64::consts::TAU * i as f64 / n as f64,
                std::f64::consts::TAU * j as f64 / m as f64,
            );
            pos.push([
                (big + small * v.cos()) * u.cos(),
                (big + small * v.cos()) * u.sin(),
                small * v.sin(),
            ]);
        }
    }
    (tris, pos)
}

/// A triangulated 2-sphere: the boundary of a Freudenthal 3-ball.
fn sphere() -> (usize, Vec<[u32; 3]>) {
    let g = Grid::new(4, 3, 3).unwrap();
    let cx = Complex::new(g.n_vertices(), g.tets()).unwrap();
    let tris: Vec<[u32; 3]> = cx.boundary_triangles().map(|t| cx.triangles()[t]).collect();
    (g.n_vertices(), tris)
}

fn check_brute(n: usize, tris: &[[u32; 3]], f: &[f64]) -> ReebGraph {
    let rg = reeb_graph(n, tris, f).unwrap();
    for c in regular_values(f) {
        assert_eq!(
            rg.arcs_crossing(c),
            count_components(tris, f, c),
            "level {c}"
        );
    }
    for a in &rg.arcs {
        assert!(rg.nodes[a[0]].value <= rg.nodes[a[1]].value);
    }
    rg
}

#[test]
fn torus_height_function_has_one_loop() {
    let (tris, pos) = torus(12, 8);
    let f: Vec<f64> = pos
        .iter()
        .map(|p| p[0] + 0.013 * p[1] + 0.0071 * p[2])
        .collect();
    let rg = check_brute(pos.len(), &tris, &f);
    assert_eq!(rg.betti1(), 1, "genus 1");
    let count = |k: NodeKind| rg.nodes.iter().filter(|n| n.kind == k).count();
    assert_eq!(
        (
            count(NodeKind::Min),
            count(NodeKind::Max),
            count(NodeKind::Saddle)
        ),
        (1, 1, 2)
    );
}

#[test]
fn torus_random_and_tied_fields() {
    let (tris, pos) = torus(7, 5);
    for seed in 0..20u64 {
        let mut r = SplitMix64(seed);
        let f: Vec<f64> = (0..pos.len())
            .map(|_| {
                if seed % 2 == 0 {
                    r.next_f64()
                } else {
                    (r.next_u64() % 3) as f64
                }
            })
            .collect();
        let rg = check_brute(pos.len(), &tris, &f);
        assert!(
            rg.betti1() <= 1,
            "a Reeb graph of a torus has at most genus many loops"
        );
        assert_eq!(rg.components(), 1);
    }
}

#[test]
fn sphere_reeb_graph_is_the_contour_tree() {
    let (n, tris) = sphere();
    let used: Vec<u32> = {
        let mut u: Vec<u32> = tris.iter().flatten().copied().collect();
        u.sort();
        u.dedup();
        u
    };
    assert_eq!(used.len(), n - 2, "the 4x3x3 ball has 2 interior vertices");
    for seed in 0..10u64 {
        let mut r = SplitMix64(50 + seed);
        let f: Vec<f64> = (0..n).map(|_| (r.next_u64() % 4) as f64).collect();
        let rg = check_brute(n, &tris, &f);
        assert_eq!(rg.betti1(), 0);
        // Contour tree of the same surface: renumber the used vertices densely.
        let mut dense = vec![u32::MAX; n];
        for (i, &v) in used.iter().enumerate() {
            dense[v as usize] = i as u32;
        }
        let t2: Vec<[u32; 3]> = tris.iter().map(|t| t.map(|v| dense[v as usize])).collect();
        let f2: Vec<f64> = used.iter().map(|&v| f[v as usize]).collect();
        let g = EdgeGraph::from_triangles(used.len(), &t2).unwrap();
        let ct = contour_tree(&g, &f2).unwrap();
        let st = ct.supertree();
        let mut a: Vec<(u32, u32)> = st
            .arcs
            .iter()
            .map(|a| {
                (
                    used[st.nodes[a.lo as usize] as usize],
                    used[st.nodes[a.hi as usize] as usize],
                )
            })
            .collect();
        let mut b: Vec<(u32, u32)> = rg
            .arcs
            .iter()
            .map(|a| (rg.nodes[a[0]].vertex, rg.nodes[a[1]].vertex))
            .collect();
        a.sort();
        b.sort();
        assert_eq!(a, b, "seed {seed}");
    }
}

#[test]
fn surfaces_with_boundary() {
    // An annulus: a cylinder of 6 around × 4 along, open at both ends.
    let (around, along) = (6usize, 4usize);
    let id = |i: usize, j: usize| ((i % around) + around * j) as u32;
    let mut tris = Vec::new();
    for i in 0..around {
        for j in 0..along - 1 {
            tris.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            tris.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let n = around * along;
    // Height across the axis: level sets are pairs of arcs around the tube → one loop.
    let f: Vec<f64> = (0..n)
        .map(|v| {
            let (i, j) = (v % around, v / around);
            (std::f64::consts::TAU * i as f64 / around as f64).cos()
                + 0.01 * j as f64
                + 0.001 * i as f64
        })
        .collect();
    let rg = check_brute(n, &tris, &f);
    assert_eq!(rg.betti1(), 1);
    for seed in 0..10u64 {
        let mut r = SplitMix64(80 + seed);
        let f: Vec<f64> = (0..n).map(|_| (r.next_u64() % 3) as f64).collect();
        let rg = check_brute(n, &tris, &f);
        assert!(rg.betti1() <= 1);
    }
}

#[test]
fn non_manifold_edge_and_errors() {
    // Three triangles on one edge (a "book"), plus input errors.
    let tris = [[0, 1, 2], [0, 1, 3], [0, 1, 4]];
    let f = [0.0, 4.0, 1.0, 2.0, 3.0];
    check_brute(5, &tris, &f);
    assert!(reeb_graph(5, &[[0, 0, 1]], &f).is_err());
    assert!(reeb_graph(5, &[[0, 1, 9]], &f).is_err());
    assert!(reeb_graph(4, &tris, &f).is_err());
    assert!(reeb_graph(5, &tris, &[0.0, f64::NAN, 1.0, 2.0, 3.0]).is_err());
}
