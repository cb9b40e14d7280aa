//! `classify::classify_arrays` (the Python package's entry point) against
//! `classify` on the same complex, `Item::vertices` against the simplex text, and
//! the array checks' errors.

use reebcat::classify::{classify, classify_arrays};
use reebcat::generate::{freudenthal_box, random_map, MapKind};
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;

/// `vertex 12` -> [12], `edge 3-7` -> [3, 7], `crossing 3-7 x 1-9` -> [3, 7, 1, 9].
fn ids_of(simplex: &str) -> Vec<u32> {
    let (_, rest) = simplex.split_once(' ').unwrap();
    rest.replace(" x ", "-").split('-').map(|v| v.parse().unwrap()).collect()
}

#[test]
fn arrays_give_the_census_of_the_complex() {
    let raw = freudenthal_box(4, 3, 3).unwrap();
    let (f, g) = random_map(raw.n_vertices, MapKind::Float, 5);
    let map = BivariateMap::from_fields(&f, &g).unwrap();
    let tets: Vec<[i64; 4]> = raw.tets.iter().map(|t| t.map(i64::from)).collect();
    let cx = Complex::build(raw.n_vertices, raw.tets.clone(), "box").unwrap();
    let want = classify(&cx, &map, None).unwrap();
    let got = classify_arrays(raw.n_vertices, &tets, &f, &g, None, reebcat::cancel::Cancel::never()).unwrap();
    assert_eq!(got, want);
    assert!(!got.items.is_empty());
    for it in &got.items {
        assert_eq!(it.vertices, ids_of(&it.simplex), "{}", it.simplex);
    }
}

#[test]
fn array_checks_name_the_fault() {
    let raw = freudenthal_box(1, 1, 1).unwrap();
    let n = raw.n_vertices;
    let mut tets: Vec<[i64; 4]> = raw.tets.iter().map(|t| t.map(i64::from)).collect();
    let z = vec![0.0; n];
    let msg = |t: &[[i64; 4]], f: &[f64], g: &[f64]| classify_arrays(n, t, f, g, None, reebcat::cancel::Cancel::never()).unwrap_err().to_string();
    assert_eq!(msg(&tets, &z, &z[..3]), "mesh: field 'g' has 3 values for 8 vertices");
    assert_eq!(msg(&tets, &z[..2], &z), "mesh: field 'f' has 2 values for 8 vertices");
    tets[1][2] = -4;
    assert_eq!(msg(&tets, &z, &z), "mesh: tetrahedron 1 uses vertex -4, but there are only 8 vertices");
    tets[1][2] = 8;
    assert_eq!(msg(&tets, &z, &z), "mesh: tetrahedron 1 uses vertex 8, but there are only 8 vertices");
    tets[1] = tets[0];
    assert!(msg(&tets, &z, &z).starts_with("mesh: not a 3-manifold: "));
}
