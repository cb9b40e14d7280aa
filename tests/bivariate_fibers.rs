//! Properties of exact fibers that hold by the geometry of PL maps (THEORY §1, §7.1).

use std::path::Path;

use proptest::prelude::*;
use reebcat::bivariate::exact::{ratio, Probe};
use reebcat::bivariate::fiber::{fiber, BivariateMesh, Face};
use reebcat::generate::random_integer_map;
use reebcat::io::read_mesh;
use reebcat::mesh::Complex;

fn load(name: &str) -> Complex {
    read_mesh(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fixtures/meshes")
            .join(name),
    )
    .unwrap()
    .complex
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Over a point that is no vertex image and on no edge image (a rational point
    /// with an odd denominator, the map being integer valued, is on an edge image
    /// only by accident, and SoS then moves the edge off it), the fiber is a
    /// 1-manifold: triangles only, two per active tetrahedron, two tetrahedra per
    /// triangle in a closed mesh.
    #[test]
    fn regular_fibers_are_closed_one_manifolds(seed in 0u64..1000, px in 0i64..64, py in 0i64..64, mesh_i in 0usize..3) {
        let cx = load(["S3_join_C4_C5.tet", "RP3.tet", "S2xtS1.tet"][mesh_i]);
        let map = random_integer_map(cx.n_vertices(), seed, 8);
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let q = Probe::point(ratio(2 * px + 1, 16), ratio(2 * py + 1, 16));
        let f = fiber(&mesh, &q);
        prop_assert!(f.faces.iter().all(|x| matches!(x, Face::Triangle(_))));
        for at in &f.tets {
            prop_assert_eq!(at.faces.len(), 2);
        }
        let mut uses = vec![0; f.faces.len()];
        for at in &f.tets {
            for &i in &at.faces {
                uses[i] += 1;
            }
        }
        prop_assert!(uses.iter().all(|&u| u == 2));
        let lines = f.polylines(&mesh, None);
        prop_assert_eq!(lines.len(), f.n_components);
        prop_assert!(lines.iter().all(|l| l.closed));
    }

    /// Over a point inside an edge image, the edge and its whole star are active, and
    /// every active face is in the closure of the faces of the active tetrahedra.
    #[test]
    fn edge_points_activate_the_star(seed in 0u64..1000, e_pick in 0usize..1000, t_num in 1i64..7) {
        let cx = load("S3_join_C4_C5.tet");
        let map = random_integer_map(cx.n_vertices(), seed, 5);
        let mesh = BivariateMesh::new(&cx, &map).unwrap();
        let e = e_pick % cx.n_edges();
        let [a, b] = cx.edges()[e];
        let q = Probe::on_edge(mesh.exact(), a, b, &ratio(t_num, 7)).unwrap();
        let f = fiber(&mesh, &q);
        prop_assert!(f.is_active(Face::Edge(e as u32)));
        for &t in cx.edge_tets(e) {
            prop_assert!(f.tets.iter().any(|x| x.tet == t));
        }
        // The only active edge is e (SoS keeps every other edge image off q).
        let edges: Vec<Face> = f.faces.iter().copied().filter(|x| matches!(x, Face::Edge(_))).collect();
        prop_assert_eq!(edges, vec![Face::Edge(e as u32)]);
    }
}
