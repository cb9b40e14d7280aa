//! Vertex neighbourhoods (THEORY §4): the orbit-reduced, streamed enumeration
//! against a labelled brute force over every canonical DTP of every sphere.

use std::collections::BTreeMap;

use reebcat::catalog::{Bounds, Kind};
use reebcat::dtp::for_each_canonical;
use reebcat::enumerate::vertex::{tally_star, KeyCache, RegularVertexStats};
use reebcat::catalog::build::enumerate as run;
use reebcat::enumerate::{Config, Tally};
use reebcat::fiber::star::StarFiber;
use reebcat::pairing::matchings_count;
use reebcat::sphere::generate::all_spheres;

fn labelled(n: usize) -> (BTreeMap<String, (u64, u64)>, u64, u32) {
    let mut tally = Tally::new();
    let mut reg = RegularVertexStats::default();
    let mut cache = KeyCache::default();
    let mut raw = 0u64;
    let mut violations = 0;
    for s in all_spheres(n) {
        for_each_canonical(n, |d| {
            let sf = StarFiber::new(&s, d);
            violations += sf.regular_ray_violations + sf.sector_violations;
            raw += matchings_count(sf.n_exits());
            tally_star(&sf, 1, "", "", &mut tally, &mut reg, &mut cache);
        });
    }
    assert_eq!(tally.total() + reg.configurations, raw);
    let classes = tally.sorted().into_iter().map(|(s, c)| (s.to_text(), (c.orientable, c.non_orientable))).collect();
    (classes, raw, violations)
}

#[test]
fn orbit_enumeration_equals_labelled_brute_force() {
    let cfg = Config { bounds: Bounds { vertex_degree: 6, edge_degree: 0, crossing_type: 0, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 }, part: None, force: false, method: Default::default() };
    let cat = run(&cfg, &|_, _| {}).unwrap();
    for n in 4..=6u32 {
        let (brute, raw, violations) = labelled(n as usize);
        assert_eq!(violations, 0, "n = {n}: sector rule or regular-direction violations");
        let got: BTreeMap<String, (u64, u64)> = cat
            .entries
            .iter()
            .filter(|e| e.kind == Kind::Vertex && e.n == Some(n))
            .map(|e| (e.signature.text.clone(), (e.multiplicity.orientable, e.multiplicity.non_orientable)))
            .collect();
        assert_eq!(got, brute, "n = {n}");
        let cert = cat.certificates.vertices.iter().find(|v| v.n == n).unwrap();
        assert_eq!(cert.raw_configurations, raw);
        for s in &cert.per_sphere {
            assert_eq!(s.dtp_orbit_sum, cert.dtps_per_sphere);
        }
    }
}

/// THEORY §4.6 targets that this enumeration confirms (see docs/RESULTS.md for the
/// ones it refutes): the cusp (0,2), (0,2,0,2), (0,0,2,0) occur at degree <= 6, and
/// (2,2,2,2) classes exist with and without orientable realisations.
#[test]
fn thesis_vertex_types_occur() {
    let cfg = Config { bounds: Bounds { vertex_degree: 6, edge_degree: 0, crossing_type: 0, edge_boundary_type: 0, crossing_boundary_points: 0, boundary_edge_sides: 0, boundary_crossing_points: 0, vertex_boundary_degree: 0, boundary_vertex_degree: 0 }, part: None, force: false, method: Default::default() };
    let cat = run(&cfg, &|_, _| {}).unwrap();
    let types: std::collections::BTreeSet<&str> =
        cat.entries.iter().filter(|e| e.kind == Kind::Vertex).map(|e| e.jacobi_type.as_str()).collect();
    for t in ["(0,2)", "(0,2,0,2)", "(0,0,0,2)", "(2,2,2,2)"] {
        assert!(types.contains(t), "{t} missing: {types:?}");
    }
    let quad: Vec<_> = cat.entries.iter().filter(|e| e.kind == Kind::Vertex && e.jacobi_type == "(2,2,2,2)").collect();
    assert!(quad.iter().any(|e| e.orientable) && quad.iter().any(|e| !e.orientable));
}
