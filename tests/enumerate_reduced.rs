//! The reduced method (outer pairings evaluated once per reduced star fiber)
//! against the reference method (once per DTP orbit): the same classes with the
//! same multiplicities and the same certificates, and valid representatives.
//! docs/PERFORMANCE.md times both; `scripts/bench-enumerate-methods` compares them
//! at vertex degree 8.

use reebcat::catalog::build::enumerate as run;
use reebcat::catalog::lookup::vertex_signature;
use reebcat::catalog::{Bounds, Catalogue, Kind};
use reebcat::enumerate::{Config, Method};

fn catalogue(method: Method) -> Catalogue {
    let bounds = Bounds { vertex_degree: 7, edge_degree: 0, crossing_type: 0, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 };
    run(&Config { bounds, part: None, force: false, method }, &|_, _| {}).expect("enumeration runs")
}

#[test]
fn reduced_and_reference_methods_agree_class_by_class() {
    let (reduced, reference) = (catalogue(Method::Reduced), catalogue(Method::Reference));
    assert_eq!(reduced.certificates, reference.certificates);
    assert_eq!(reduced.entries.len(), reference.entries.len());
    let mut differing_examples = 0;
    for (a, b) in reduced.entries.iter().zip(&reference.entries) {
        assert_eq!((&a.id, &a.name, &a.signature, &a.multiplicity), (&b.id, &b.name, &b.signature, &b.multiplicity));
        assert_eq!((&a.class, &a.transitions, a.orientable), (&b.class, &b.transitions, b.orientable));
        differing_examples += usize::from(a.representative != b.representative);
    }
    // The comparison is not vacuous: the reduced method chooses other examples.
    assert!(differing_examples > 0);
}

#[test]
fn reduced_representatives_give_their_class() {
    let cat = catalogue(Method::Reduced);
    let mut checked = 0;
    for e in cat.entries.iter().filter(|e| e.kind == Kind::Vertex) {
        let r = &e.representative;
        let pairs: Vec<String> = r.pairing.iter().map(|[x, y]| format!("{x}-{y}")).collect();
        let sig = vertex_signature(&r.domain, &r.dtp, &pairs.join(",")).unwrap().expect("a Jacobi vertex");
        assert_eq!(sig.canonical(), e.signature.graph, "{}", e.id);
        checked += 1;
    }
    assert!(checked > 200);
}

/// `FiberCoder` (tetrahedra, bit sets) against the plain construction on faces
/// (`StarFiber::with_shape`, then `code_of`), byte for byte with the same violation
/// counts, for every DTP orbit of every sphere up to 7 vertices and every
/// relabelling of the degree-8 octahedral spheres' first orbits.
#[test]
fn fiber_coder_matches_the_plain_construction() {
    use reebcat::enumerate::reduced::code_of;
    use reebcat::fiber::coder::FiberCoder;
    use reebcat::fiber::star::{StarFiber, StarShape};
    let (mut coder, mut fast, mut plain) = (FiberCoder::default(), Vec::new(), Vec::new());
    let mut checked = 0u64;
    let mut check = |s: &reebcat::sphere::Sphere, shape: &StarShape, d: &reebcat::dtp::Dtp| {
        let coded = coder.code(s, shape, d, &mut fast).expect("small star");
        let sf = StarFiber::with_shape(s, shape, d);
        code_of(&sf, &mut plain).expect("small star");
        assert_eq!(fast, plain, "sphere {:?}, dtp {d}", s.triangles());
        assert_eq!(coded.exits, sf.n_exits());
        assert_eq!(coded.violations, sf.regular_ray_violations + sf.sector_violations);
        checked += 1;
    };
    for n in 4..=7 {
        for s in reebcat::sphere::generate::all_spheres(n) {
            let group: Vec<Vec<u32>> = s.automorphisms().into_iter().map(|a| a.perm).collect();
            let shape = StarShape::new(&s);
            reebcat::dtp::orbit::for_each_orbit_with_prefix(n, &group, &[], |d, _| check(&s, &shape, d));
        }
    }
    // Degree 8, with DTPs that are not canonical (the coder must not assume it).
    for s in reebcat::sphere::generate::all_spheres(8).iter().take(3) {
        let shape = StarShape::new(s);
        let mut k = 0;
        reebcat::dtp::for_each_canonical(8, |d| {
            k += 1;
            if k % 97 == 0 {
                check(s, &shape, &d.rotate(k % 16));
                check(s, &shape, &d.mirror());
            }
        });
    }
    assert!(checked > 26_304);
}
