//! The second oracle (THEORY §7 third bullet): signature graphs from the Reeb graph
//! of the angle on the exact fiber surface of a small polygon, against the first
//! oracle (exact fibers over symbolic walk points) and the engine, plus the
//! topology of the fiber surface against the Jacobi types read from edge links.

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::edge_type;
use reebcat::bivariate::neighbourhood::{survey, vertex_neighbourhood};
use reebcat::bivariate::reeb_oracle::{
    angle_surface, reeb_oracle, reeb_signature, Centre, Outcome, ReebOracle,
};
use reebcat::dtp::{for_each_canonical, realise};
use reebcat::generate::{random_map, random_sphere, MapKind, Walk};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::sphere::generate::all_spheres;
use reebcat::verify::{nth_mesh, verify_mesh};

fn float_mesh(seed: u64, target: usize) -> (Complex, BivariateMap) {
    let raw = random_sphere(Walk {
        target_vertices: target,
        moves: 3 * target,
        seed,
    })
    .unwrap();
    let cx = Complex::build(raw.n_vertices, raw.tets, "test sphere").unwrap();
    let (f, g) = random_map(cx.n_vertices(), MapKind::Float, seed ^ 77);
    (cx, BivariateMap::from_fields(&f, &g).unwrap())
}

/// Every singular simplex of a mesh with its walk-oracle signature.
fn centres(mesh: &BivariateMesh) -> Vec<(Centre, reebcat::signature::RawSignature)> {
    let sv = survey(mesh).unwrap();
    let mut out: Vec<_> = sv
        .vertices
        .iter()
        .map(|v| (Centre::Vertex(v.outer.center), v.signature.clone()))
        .collect();
    out.extend(
        sv.edges
            .iter()
            .map(|e| (Centre::Edge(e.outer.ty.edge), e.signature.clone())),
    );
    out.extend(
        sv.crossings
            .iter()
            .filter(|c| c.outer.center_components == 1)
            .map(|c| {
                (
                    Centre::Crossing(c.outer.edges[0].edge, c.outer.edges[1].edge),
                    c.signature.clone(),
                )
            }),
    );
    out
}

#[test]
fn float_meshes_agree_with_the_walk_oracle_everywhere() {
    let mut checked = [0usize; 3];
    for seed in 1..=2u64 {
        let (cx, map) = float_mesh(seed, 10 + 2 * seed as usize);
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        for (c, walk) in centres(&mesh) {
            // Float maps are generic with probability 1: everything is checkable.
            let Outcome::Signature(s) = reeb_signature(&mesh, &c).unwrap() else {
                panic!("seed {seed}: {c:?} not checkable on a float map");
            };
            assert_eq!(s.canonical(), walk.canonical(), "seed {seed}: {c:?}");
            checked[match c {
                Centre::Vertex(_) => 0,
                Centre::Edge(_) => 1,
                Centre::Crossing(..) => 2,
            }] += 1;
        }
    }
    assert!(checked.iter().all(|&k| k >= 5), "{checked:?}");
}

/// The number of sign changes of `θ − θ(x)` around the link of surface vertex `x`.
fn prongs(o: &ReebOracle, x: u32) -> usize {
    let s = &o.surface;
    // x lies on a central edge, never over corner 0, so the cut surface is whole
    // around it and keeps the angles of its neighbours over corner 0 on the right side.
    // The link of x as a cycle: walk the triangles around it.
    let mut link: Vec<[u32; 2]> = s
        .triangles
        .iter()
        .filter(|t| t.contains(&x))
        .map(|t| {
            let o: Vec<u32> = t.iter().copied().filter(|&v| v != x).collect();
            [o[0], o[1]]
        })
        .collect();
    let mut cycle = vec![link[0][0], link[0][1]];
    link.swap_remove(0);
    while !link.is_empty() {
        let last = *cycle.last().unwrap();
        let i = link
            .iter()
            .position(|e| e.contains(&last))
            .expect("the link is a cycle");
        let e = link.swap_remove(i);
        cycle.push(if e[0] == last { e[1] } else { e[0] });
    }
    assert_eq!(cycle.first(), cycle.last(), "the link closes");
    cycle.pop();
    let t0 = &s.theta[x as usize];
    let up: Vec<bool> = cycle.iter().map(|&v| &s.theta[v as usize] > t0).collect();
    assert!(
        cycle.iter().all(|&v| &s.theta[v as usize] != t0),
        "a neighbour at the critical angle"
    );
    (0..up.len())
        .filter(|&i| up[i] != up[(i + 1) % up.len()])
        .count()
}

#[test]
fn fiber_surfaces_are_closed_with_the_topology_the_edge_links_predict() {
    // Independent of the Reeb graph: the surface's Euler characteristic against
    // Σ (1 − k) over the Jacobi crossings, and at each crossing vertex 2k level-set
    // prongs (a definite edge: an extremum, no prong; type 2: four prongs, two arcs
    // on either side becoming one singular fiber), k from the side counts of the
    // edge's link (Lemma 7.2).
    let mut seen = [0usize; 3];
    for seed in [5u64] {
        let (cx, map) = float_mesh(seed, 12);
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        for (c, _) in centres(&mesh) {
            let o = reeb_oracle(&mesh, &c).unwrap().unwrap();
            assert!(o.surface.is_closed(), "{c:?}");
            let mut chi = 0;
            for x in &o.crossings {
                let k = edge_type(&mesh, x.edge).k.unwrap() as usize;
                assert_eq!(prongs(&o, x.vertex), 2 * k, "{c:?}, edge {}", x.edge);
                chi += 1 - k as i64;
                seen[k.min(2)] += 1;
            }
            assert_eq!(o.surface.euler_characteristic(), chi, "{c:?}");
        }
    }
    assert!(seen.iter().all(|&k| k > 0), "{seen:?}");
}

#[test]
fn suspended_stars_of_every_dtp_on_small_spheres() {
    // The star of C realised from (L, DTP) (dtp::realise), closed up by a second cone
    // point C' far away: a 3-sphere in which C has exactly the given DTP.
    let mut checked = 0;
    for n in [4usize, 5] {
        for l in all_spheres(n) {
            let (c, c2) = (n as u32, n as u32 + 1);
            let tets: Vec<[u32; 4]> = l
                .triangles()
                .iter()
                .flat_map(|t| [[c, t[0], t[1], t[2]], [c2, t[0], t[1], t[2]]])
                .collect();
            let cx = Complex::new(n + 2, tets).unwrap();
            for_each_canonical(n, |d| {
                let mut pts = realise(d);
                pts.push([0.0, 0.0]);
                pts.push([1003.0, 311.0]);
                let map = BivariateMap::new(pts).unwrap();
                let mesh = BivariateMesh::new(&cx, &map).unwrap();
                let Some(nb) = vertex_neighbourhood(&mesh, c).unwrap() else {
                    return;
                };
                match reeb_signature(&mesh, &Centre::Vertex(c)).unwrap() {
                    Outcome::Signature(s) => {
                        assert_eq!(
                            s.canonical(),
                            nb.signature.canonical(),
                            "n = {n}, DTP {d:?}"
                        );
                        checked += 1;
                    }
                    Outcome::NotCheckable(why) => panic!("n = {n}, DTP {d:?}: {why}"),
                }
            });
        }
    }
    assert!(checked > 100, "only {checked}");
}

#[test]
fn verify_counts_every_neighbourhood_once() {
    // Integer maps (ties everywhere): many neighbourhoods are not checkable; they are
    // counted, and together with the agreeing ones they are all the neighbourhoods.
    let (mut not_checkable, mut agree) = (0, 0);
    for i in [3u64, 4, 8] {
        let (name, cx, map) = nth_mesh(3, i).unwrap();
        let r = verify_mesh(&cx, &map, None).unwrap();
        assert!(r.disagreements.is_empty(), "{name}: {:?}", r.disagreements);
        assert!(r.oracle_errors.is_empty(), "{name}: {:?}", r.oracle_errors);
        assert_eq!(r.reeb_checked + r.reeb_not_checkable, r.checked(), "{name}");
        not_checkable += r.reeb_not_checkable;
        agree += r.reeb_checked;
    }
    assert!(
        not_checkable > 0 && agree > 0,
        "{agree} agree, {not_checkable} not checkable"
    );
}

#[test]
fn the_restriction_to_the_star_matters() {
    // Without restricting to components that meet the closed star, the far cylinders
    // around regular fibers add nodes to every region: the comparison would fail.
    let (cx, map) = float_mesh(9, 12);
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let mut differ = 0;
    for (c, walk) in centres(&mesh) {
        let o = reeb_oracle(&mesh, &c).unwrap().unwrap();
        let full = ReebOracle {
            surface: angle_surface(&mesh, &o.polygon).unwrap(),
            ..o.clone()
        };
        if full.signature().map(|s| s.canonical()).ok() != Some(walk.canonical()) {
            differ += 1;
        }
    }
    assert!(differ > 0);
}
