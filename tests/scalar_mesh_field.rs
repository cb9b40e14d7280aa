//! Contour trees of fields carried by a `MeshData` (the path the CLI takes for
//! mesh files once a reader with point data exists; `.tet` has no fields, so the
//! MeshData is built here).

use reebcat::io::MeshData;
use reebcat::mesh::Complex;
use reebcat::scalar::level_set::{count_components, regular_values};
use reebcat::scalar::*;

#[test]
fn field_of_a_mesh_data() {
    let g = Grid::new(4, 4, 3).unwrap();
    let complex = Complex::new(g.n_vertices(), g.tets()).unwrap();
    let height: Vec<f64> = (0..g.n_vertices() as u32)
        .map(|v| {
            let [x, y, z] = g.coords(v);
            ((x as f64 - 1.5).powi(2) - (y as f64 - 1.5).powi(2) + 0.3 * z as f64).round()
        })
        .collect();
    let md = MeshData {
        complex,
        positions: None,
        fields: vec![("h".into(), height)],
        name: "ball".into(),
    };
    let f = md.field("h").unwrap();
    let ct = contour_tree(&md.complex, f).unwrap();
    for c in regular_values(f) {
        let n = ct
            .arcs
            .iter()
            .filter(|a| f[a[0] as usize] < c && c < f[a[1] as usize])
            .count();
        assert_eq!(n, count_components(md.complex.tets(), f, c));
    }
    assert!(md.field("nope").is_err());
}
