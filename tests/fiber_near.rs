//! [`fiber_near`] (fibers over offsets of one base sharing its star and edge
//! signs, the traversal's fast path) against [`fiber_unculled`] (exact
//! predicates on every tetrahedron, nothing shared), on random closed and
//! bounded meshes: every vertex base with the traversal's sector offsets
//! (along each edge, then a quarter turn either way), every crossing base
//! with offsets along both edges.

use reebcat::bivariate::crossing::crossings;
use reebcat::bivariate::exact::{Probe, SymVec};
use reebcat::bivariate::fiber::{fiber_near, fiber_unculled, BaseStar, BivariateMesh, Fiber};

fn same(a: &Fiber, b: &Fiber) -> bool {
    a.faces == b.faces && a.component == b.component && a.n_components == b.n_components
}

#[test]
fn fibers_near_a_shared_base_are_the_unshared_fibers() {
    let (mut probes, mut at_crossings) = (0usize, 0usize);
    for i in 0..16u64 {
        let (name, cx, map) = if i % 2 == 0 {
            reebcat::verify::nth_mesh(7, i / 2).unwrap()
        } else {
            reebcat::verify::nth_boundary_mesh(7, i / 2).unwrap()
        };
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let exact = mesh.exact();
        let all: Vec<u32> = (0..cx.n_tets() as u32).collect();
        let mut check = |base: &Probe, offsets: Vec<Probe>| {
            let star = BaseStar::new(&mesh, base, &all);
            for p in offsets {
                let (near, full) = (fiber_near(&mesh, &p, &star), fiber_unculled(&mesh, &p));
                assert!(same(&near, &full), "{name}: {}: {:?} vs {:?}", p.label(), near.faces, full.faces);
                probes += 1;
            }
        };
        for v in 0..cx.n_vertices() as u32 {
            let base = Probe::vertex(exact, v);
            let mut offs = Vec::new();
            for &e in cx.vertex_edges(v) {
                let [a, b] = cx.edges()[e as usize];
                let dir = SymVec::from_to(exact, v, if a == v { b } else { a });
                offs.push(base.offset(dir.clone()));
                offs.push(base.offset(dir.clone()).offset(dir.perp_ccw()));
                offs.push(base.offset(dir.clone()).offset(dir.perp_cw()));
            }
            check(&base, offs);
        }
        let edges: Vec<u32> = (0..cx.n_edges() as u32).collect();
        for c in crossings(&mesh, &edges) {
            let [a, b] = cx.edges()[c.e1 as usize];
            let [p, q] = cx.edges()[c.e2 as usize];
            let Ok(base) = Probe::crossing(exact, a, b, p, q) else { continue };
            let (u, w) = (SymVec::from_to(exact, a, b), SymVec::from_to(exact, p, q));
            let offs = [u.clone(), u.neg()]
                .into_iter()
                .flat_map(|d| [w.clone(), w.neg()].map(|x| base.offset(d.clone()).offset(x)))
                .collect();
            check(&base, offs);
            at_crossings += 1;
        }
    }
    // The comparison is not vacuous: both kinds of base were met.
    assert!(probes > 300 && at_crossings > 10, "{probes} probes, {at_crossings} crossings");
}
