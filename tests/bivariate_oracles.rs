//! Geometric oracles on whole meshes (THEORY §7): internal consistency, and agreement
//! with the theory's predictions computed here from first principles (cycles of
//! inner ∪ outer pairings), never with numbers copied from the code's output.

use std::path::Path;

use reebcat::bivariate::crossing::{crossings, crossings_brute_force};
use reebcat::bivariate::exact::{Probe, SymVec};
use reebcat::bivariate::fiber::{fiber, BivariateMesh, Face};
use reebcat::bivariate::fiber_surface::{cartesian_fiber_surface, fiber_surface, Factor, Polygon};
use reebcat::bivariate::jacobi::{edge_type, JacobiSet};
use reebcat::bivariate::neighbourhood::{
    crossing_neighbourhood, edge_neighbourhood, regular_counts, vertex_neighbourhood,
};
use reebcat::bivariate::outer::{vertex_outer, Partner};
use reebcat::generate::random_integer_map;
use reebcat::io::read_mesh;
use reebcat::mesh::Complex;
use reebcat::predicates::Sign;

fn load(name: &str) -> Complex {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/meshes")
        .join(name);
    read_mesh(&p).unwrap().complex
}

const MESHES: [&str; 5] = [
    "S3_bd4simplex.tet",
    "S3_join_C4_C5.tet",
    "RP3.tet",
    "S2xtS1.tet",
    "L3_1.tet",
];

/// Number of cycles of the union of two perfect matchings given as partner arrays.
fn cycles(m1: &[usize], m2: &[usize]) -> usize {
    let n = m1.len();
    let mut seen = vec![false; n];
    let mut c = 0;
    for s in 0..n {
        if seen[s] {
            continue;
        }
        c += 1;
        let mut x = s;
        loop {
            seen[x] = true;
            let y = m1[x];
            seen[y] = true;
            x = m2[y];
            if x == s {
                break;
            }
        }
    }
    c
}

/// The two inner pairings of Lemma 7.3 on 2k exit points in circular order, offset by `base`.
fn inner(k: usize, base: usize, shift: usize) -> Vec<(usize, usize)> {
    (0..k)
        .map(|i| {
            (
                base + (2 * i + shift) % (2 * k),
                base + (2 * i + 1 + shift) % (2 * k),
            )
        })
        .collect()
}

fn partner_array(n: usize, pairs: &[(usize, usize)]) -> Vec<usize> {
    let mut p = vec![usize::MAX; n];
    for &(a, b) in pairs {
        p[a] = b;
        p[b] = a;
    }
    p
}

fn outer_array(partner: &[Partner]) -> Vec<usize> {
    partner
        .iter()
        .map(|p| match p {
            Partner::Exit(j) => *j,
            Partner::Boundary => panic!("closed meshes have no boundary partners"),
        })
        .collect()
}

#[test]
fn edges_vertices_and_crossings_agree_with_the_theory_on_closed_meshes() {
    let mut seen_edges = 0;
    let mut seen_crossings = 0;
    let mut seen_vertices = 0;
    let mut indefinite = 0;
    let mut crossings_checked = 0;
    let mut forced = 0;
    let mut two_centers = 0;
    let mut non_orientable_pairings = 0;
    for name in MESHES {
        let cx = load(name);
        for seed in 0..3u64 {
            let range = if seed == 0 { 4 } else { 1000 };
            let map = random_integer_map(cx.n_vertices(), seed * 31 + 5, range);
            let mesh = BivariateMesh::new(&cx, &map).unwrap();
            let js = JacobiSet::new(&mesh);
            for t in &js.edges {
                // Lemma 7.2.
                assert_eq!(t.exits.len() % 2, 0);
            }
            let jac = js.jacobi_edges();
            assert_eq!(
                crossings(&mesh, &jac),
                crossings_brute_force(&mesh, &jac),
                "{name} seed {seed}"
            );

            for &e in &jac {
                let nb = edge_neighbourhood(&mesh, e).unwrap();
                seen_edges += 1;
                let k = nb.outer.ty.k.unwrap() as usize;
                let sig = &nb.signature;
                sig.validate().unwrap();
                let counts = regular_counts(sig);
                assert!(
                    sig.jacobi.iter().all(|j| j.nodes == 1),
                    "{name} edge {e}: one singular component"
                );
                if k == 0 {
                    let mut c = counts.clone();
                    c.sort_unstable();
                    assert_eq!(
                        c,
                        vec![0, 1],
                        "{name} edge {e}: a definite edge has a circle on one side"
                    );
                } else {
                    if k >= 2 {
                        indefinite += 1;
                    }
                    let o = outer_array(&nb.outer.partner);
                    let a = partner_array(2 * k, &inner(k, 0, 0));
                    let b = partner_array(2 * k, &inner(k, 0, 1));
                    let mut want = vec![cycles(&a, &o), cycles(&b, &o)];
                    want.sort_unstable();
                    let mut got = counts.clone();
                    got.sort_unstable();
                    assert_eq!(got, want, "{name} edge {e} (k = {k})");
                    if !cx.is_orientable() && o.iter().enumerate().any(|(i, &j)| (i + j) % 2 == 0) {
                        non_orientable_pairings += 1;
                    }
                    if cx.is_orientable() {
                        // THEORY §2: an orientable outer pairing joins odd and even exit indices.
                        for (i, &j) in o.iter().enumerate() {
                            assert_eq!(
                                (i + j) % 2,
                                1,
                                "{name} edge {e}: non-orientable pair ({i}, {j})"
                            );
                        }
                    }
                }
                for r in &sig.regular {
                    assert!(r.left.iter().chain(&r.right).all(|&x| x == 0));
                }
            }

            for c in crossings(&mesh, &jac) {
                let nb = crossing_neighbourhood(&mesh, &c).unwrap();
                seen_crossings += 1;
                let k1 = nb.outer.edges[0].k.unwrap() as usize;
                let k2 = nb.outer.edges[1].k.unwrap() as usize;
                let n = 2 * k1 + 2 * k2;
                let o = outer_array(&nb.outer.partner);
                assert_eq!(o.len(), n);
                nb.signature.validate().unwrap();
                let got = regular_counts(&nb.signature);
                // Quadrant (s1, s2) holds the cycles of M1(s1) ∪ M2(s2) ∪ O; which of the two
                // inner pairings lies above is a matter of geometry: try both for each edge.
                let comps = |shift1: usize, shift2: usize, s: (Sign, Sign)| -> usize {
                    let up1 = s.0 == Sign::Positive;
                    let up2 = s.1 == Sign::Positive;
                    let mut m: Vec<(usize, usize)> = Vec::new();
                    if k1 > 0 {
                        m.extend(inner(k1, 0, (shift1 + usize::from(!up1)) % 2));
                    }
                    if k2 > 0 {
                        m.extend(inner(k2, 2 * k1, (shift2 + usize::from(!up2)) % 2));
                    }
                    let mut inn = partner_array(n, &m);
                    // Definite edges contribute circles, not arcs: handled below.
                    for (i, x) in inn.iter_mut().enumerate() {
                        if *x == usize::MAX {
                            *x = i;
                        }
                    }
                    if n == 0 {
                        0
                    } else {
                        cycles(&inn, &o)
                    }
                };
                if k1 > 0 && k2 > 0 {
                    let ok = (0..2).any(|s1| {
                        (0..2).any(|s2| {
                            nb.quadrants
                                .iter()
                                .zip(&got)
                                .all(|(&q, &g)| comps(s1, s2, q) == g)
                        })
                    });
                    crossings_checked += 1;
                    assert!(
                        ok,
                        "{name} crossing {c:?}: counts {got:?} quadrants {:?}",
                        nb.quadrants
                    );
                }
                assert!(nb.outer.center_components == 1 || nb.outer.center_components == 2);
                if nb.outer.center_components == 2 {
                    two_centers += 1;
                }
                if nb.outer.forced.is_some() {
                    forced += 1;
                    // Opposite edges of one tetrahedron: one singular fiber over the crossing.
                    assert_eq!(nb.outer.center_components, 1);
                }
            }

            for v in 0..cx.n_vertices() as u32 {
                let vo = vertex_outer(&mesh, v).unwrap();
                // THEORY §4.5: as many positive as negative exit triangles.
                let pos = vo
                    .exit_signs
                    .iter()
                    .filter(|&&s| s == Sign::Positive)
                    .count();
                assert_eq!(2 * pos, vo.exit_signs.len(), "{name} vertex {v}");
                let o = outer_array(&vo.partner);
                for (i, &j) in o.iter().enumerate() {
                    assert_eq!(o[j], i);
                    assert_ne!(i, j);
                    if cx.is_orientable() {
                        assert_ne!(
                            vo.exit_signs[i], vo.exit_signs[j],
                            "{name} vertex {v}: orientable pairs join opposite signs"
                        );
                    }
                }
                if let Some(nb) = vertex_neighbourhood(&mesh, v).unwrap() {
                    seen_vertices += 1;
                    let sig = &nb.signature;
                    sig.validate().unwrap();
                    assert_eq!(sig.jacobi.len(), nb.local.jacobi_rays.len());
                    for (i, r) in sig.regular.iter().enumerate() {
                        let m = sig.jacobi.len();
                        let before = sig.jacobi[(i + m - 1) % m].nodes;
                        let after = sig.jacobi[i].nodes;
                        assert!(
                            r.left.iter().all(|&x| x < before)
                                && r.right.iter().all(|&x| x < after)
                        );
                    }
                    // Sector counts: constant between consecutive Jacobi rays (regular rays
                    // do not change the topology), equal to the region's node count.
                    let n = nb.sector_counts.len();
                    let mut order: Vec<u32> = (0..n as u32).collect();
                    order.sort_by_key(|&i| nb.local.dtp_raw.slot(i));
                    let jpos: Vec<usize> = nb
                        .local
                        .jacobi_rays
                        .iter()
                        .map(|r| order.iter().position(|x| x == r).unwrap())
                        .collect();
                    let m = jpos.len();
                    for i in 0..m {
                        let mut j = jpos[(i + m - 1) % m];
                        let want = sig.regular[i].left.len();
                        loop {
                            assert_eq!(nb.sector_counts[j], want, "{name} vertex {v} sector {j}");
                            j = (j + 1) % n;
                            if j == jpos[i] {
                                break;
                            }
                        }
                    }
                    assert_eq!(nb.local.dtp.n(), n);
                    assert!(nb.local.dtp.is_canonical());
                }
            }
        }
    }
    eprintln!(
        "jacobi edges {seen_edges} (indefinite {indefinite}), crossings {seen_crossings} (quadrant-checked {crossings_checked}, forced {forced}, two centre components {two_centers}), singular vertices {seen_vertices}, non-orientable edge pairings in non-orientable meshes {non_orientable_pairings}"
    );
    assert!(indefinite > 0 && crossings_checked > 0 && forced > 0);
    assert!(
        seen_edges > 50 && seen_crossings > 20 && seen_vertices > 10,
        "{seen_edges} {seen_crossings} {seen_vertices}"
    );
}

#[test]
fn geometry_agrees_with_the_sector_rule_of_the_dtp() {
    // THEORY §4.4: tetrahedron C*t active at direction u iff t is an exit triangle or
    // u lies in the cone of its rays; inner triangle C a b iff u in cone(r_a, r_b).
    for name in ["S3_join_C4_C5.tet", "RP3.tet"] {
        let cx = load(name);
        for seed in 0..3u64 {
            let map = random_integer_map(
                cx.n_vertices(),
                100 + seed,
                if seed == 0 { 3 } else { 1 << 20 },
            );
            let mesh = BivariateMesh::new(&cx, &map).unwrap();
            for v in 0..cx.n_vertices() as u32 {
                let link = cx.vertex_link(v);
                let pos = reebcat::bivariate::neighbourhood::ray_slots(&mesh, v, &link.vertices);
                let dtp = reebcat::dtp::Dtp::from_positions(pos).unwrap();
                for i in 0..link.vertices.len() as u32 {
                    let r = SymVec::from_to(mesh.exact(), v, link.vertices[i as usize]);
                    let at_ray = Probe::vertex(mesh.exact(), v).offset(r.clone());
                    let after = at_ray.offset(r.perp_cw());
                    for (probe, w) in [(&at_ray, dtp.ray(i)), (&after, dtp.ray(i) + 1)] {
                        let fib = fiber(&mesh, probe);
                        for (ti, tri) in link.triangles.iter().enumerate() {
                            let active = fib.tets.iter().any(|a| a.tet == link.tets[ti]);
                            assert_eq!(
                                active,
                                dtp.tet_active(*tri, w),
                                "{name} v{v} tri {tri:?} w {w}"
                            );
                        }
                        let sphere = link.to_sphere().unwrap();
                        for [a, bl] in sphere.edges() {
                            let mut s = [v, link.vertices[a as usize], link.vertices[bl as usize]];
                            s.sort_unstable();
                            let tri = cx.triangles().binary_search(&s).unwrap() as u32;
                            assert_eq!(
                                fib.is_active(Face::Triangle(tri)),
                                dtp.in_cone2(a, bl, w),
                                "{name} v{v} inner {a} {bl} w {w}"
                            );
                        }
                        for a in 0..link.vertices.len() as u32 {
                            let e = cx.edge_id(v, link.vertices[a as usize]).unwrap() as u32;
                            assert_eq!(fib.is_active(Face::Edge(e)), dtp.inner_edge_active(a, w));
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn opposite_edges_of_one_tetrahedron_cross_with_a_forced_pair() {
    // The 4-simplex boundary with tetrahedron 0123 mapped to a convex quadrilateral
    // whose diagonals are 0-2 and 1-3: they cross inside it.
    let cx = load("S3_bd4simplex.tet");
    let map = reebcat::map::BivariateMap::new(vec![
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 4.0],
        [0.0, 4.0],
        [9.0, 7.0],
    ])
    .unwrap();
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
    let e02 = cx.edge_id(0, 2).unwrap() as u32;
    let e13 = cx.edge_id(1, 3).unwrap() as u32;
    let c = crossings(&mesh, &all)
        .into_iter()
        .find(|c| c.e1 == e02.min(e13) && c.e2 == e02.max(e13))
        .unwrap();
    assert!(c.shared_tet.is_some());
    let out = reebcat::bivariate::outer::crossing_outer(&mesh, &c).unwrap();
    let (i, j) = out.forced.unwrap();
    assert_eq!(out.partner[i], Partner::Exit(j));
    assert_eq!(out.center_components, 1);
}

#[test]
fn meshes_with_boundary_pair_to_the_boundary() {
    // Remove one tetrahedron from the join C4*C5: a ball. Interior vertices still classify.
    let full = load("S3_join_C4_C5.tet");
    let tets = full.tets()[1..].to_vec();
    let cx = Complex::new(full.n_vertices(), tets).unwrap();
    assert!(!cx.is_closed());
    let mut boundary_partners = 0;
    for seed in 0..10u64 {
        let map = random_integer_map(cx.n_vertices(), seed, 1000);
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        for v in 0..cx.n_vertices() as u32 {
            let vo = vertex_outer(&mesh, v).unwrap();
            for (i, p) in vo.partner.iter().enumerate() {
                match p {
                    Partner::Exit(j) => assert_eq!(vo.partner[*j], Partner::Exit(i)),
                    Partner::Boundary => boundary_partners += 1,
                }
            }
        }
    }
    assert!(boundary_partners > 0);
}

/// Euler characteristic of the full subcomplex on `inside` vertices.
fn chi_full_subcomplex(cx: &Complex, inside: &[bool]) -> i64 {
    let inn = |vs: &[u32]| vs.iter().all(|&v| inside[v as usize]);
    let v = inside.iter().filter(|&&x| x).count() as i64;
    let e = cx.edges().iter().filter(|s| inn(&s[..])).count() as i64;
    let t = cx.triangles().iter().filter(|s| inn(&s[..])).count() as i64;
    let k = cx.tets().iter().filter(|s| inn(&s[..])).count() as i64;
    v - e + t - k
}

#[test]
fn fiber_surfaces_are_closed_with_the_euler_characteristic_of_a_neighbourhood_boundary() {
    for name in MESHES {
        let cx = load(name);
        for seed in 0..6u64 {
            let map = random_integer_map(cx.n_vertices(), seed + 7, 16);
            let f: Vec<f64> = map.values().iter().map(|p| p[0]).collect();
            let g: Vec<f64> = map.values().iter().map(|p| p[1]).collect();
            let polys = [
                "3.5,3.5 12.5,4 8,12.5",
                "0.5,0.5 15.5,0.5 15.5,7.5 0.5,7.5",
                "4,4 12,4 12,12 4,12",
            ];
            let poly = Polygon::parse(polys[seed as usize % 3]).unwrap();
            let s = fiber_surface(&cx, &f, &g, &poly).unwrap();
            assert!(s.is_closed(), "{name} seed {seed}");
            let inside: Vec<bool> = (0..cx.n_vertices())
                .map(|v| poly.contains([f[v], g[v]]))
                .collect();
            // The surface bounds a regular neighbourhood N of the inside subcomplex K:
            // chi(dN) = 2 chi(N) = 2 chi(K) for a compact 3-manifold N.
            assert_eq!(
                s.euler_characteristic(),
                2 * chi_full_subcomplex(&cx, &inside),
                "{name} seed {seed}"
            );
            // Cartesian: the polygon intersected with an interval of a third field.
            let h: Vec<f64> = (0..cx.n_vertices())
                .map(|v| ((v * 7 + seed as usize) % 11) as f64)
                .collect();
            let c = cartesian_fiber_surface(
                &cx,
                &[
                    Factor::Polygon {
                        f: &f,
                        g: &g,
                        polygon: poly.clone(),
                    },
                    Factor::Interval {
                        h: &h,
                        lo: 2.0,
                        hi: 8.0,
                    },
                ],
            )
            .unwrap();
            assert!(c.is_closed());
            let inside2: Vec<bool> = (0..cx.n_vertices())
                .map(|v| inside[v] && h[v] > 2.0 && h[v] < 8.0)
                .collect();
            assert_eq!(
                c.euler_characteristic(),
                2 * chi_full_subcomplex(&cx, &inside2)
            );
        }
    }
}

#[test]
fn survey_covers_every_singular_simplex_with_and_without_boundary() {
    use reebcat::bivariate::neighbourhood::{survey, vertex_jacobi_type};
    let full = load("S2xtS1.tet");
    let bounded = Complex::new(full.n_vertices(), full.tets()[2..].to_vec()).unwrap();
    for cx in [&full, &bounded] {
        for seed in 0..2u64 {
            let map = random_integer_map(cx.n_vertices(), seed + 40, 50);
            let mesh = BivariateMesh::new(cx, &map).unwrap();
            let s = survey(&mesh).unwrap();
            let singular = (0..cx.n_vertices() as u32)
                .filter(|&v| {
                    !cx.is_boundary_vertex(v) && vertex_jacobi_type(&mesh, v).unwrap().is_some()
                })
                .count();
            assert_eq!(s.vertices.len(), singular);
            let js = JacobiSet::new(&mesh);
            assert_eq!(s.edges.len(), js.jacobi_edges().len());
            // Crossings with a definite (type 0) edge are counted, not surveyed.
            let definite = |e: u32| edge_type(&mesh, e).k == Some(0);
            let all = crossings(&mesh, &js.jacobi_edges());
            let with_definite = all.iter().filter(|c| definite(c.e1) || definite(c.e2)).count();
            assert_eq!(s.definite_crossings, with_definite);
            assert_eq!(s.crossings.len() + with_definite, all.len());
            assert!(s.crossings.iter().all(|c| c.outer.edges.iter().all(|t| t.k != Some(0))));
            for nb in &s.vertices {
                assert_eq!(
                    nb.local.jacobi_type,
                    vertex_jacobi_type(&mesh, nb.outer.center).unwrap().unwrap()
                );
            }
            assert_eq!(s.skipped_boundary > 0, !cx.is_closed());
        }
    }
}
