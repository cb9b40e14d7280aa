//! Regressions of the geometric oracle (src/bivariate) on meshes from
//! `reebcat verify --seed 1` where it failed.
//!
//! Bug: the crossing point of two edge images whose *unperturbed* images are
//! collinear and overlap has `X = Y = W = 0` at `ε_s = 0`; its limit point is the
//! ratio of the leading terms, but the oracle approximated it by `F(a)` and culled
//! tetrahedra by bounding box around that wrong point, so the fiber over the
//! crossing missed tetrahedra (missing exit tetrahedra, outer arcs ending nowhere).
//! Each test checks that the configuration is that degenerate one (so it keeps
//! testing the bug), that the culled fiber over the crossing equals the unculled
//! one, that `survey` succeeds and that the engine agrees with it.

use reebcat::bivariate::exact::Probe;
use reebcat::bivariate::fiber::{fiber, fiber_unculled, BivariateMesh};
use reebcat::predicates::orient2d;
use reebcat::verify::{nth_mesh, verify_mesh};

/// Mesh `i` of seed 1, whose crossing of `a-b` and `p-q` was mishandled.
fn check(i: u64, a: u32, b: u32, p: u32, q: u32) {
    let (name, cx, map) = nth_mesh(1, i).unwrap();
    let mesh = BivariateMesh::new(&cx, &map).unwrap();
    let v = mesh.values();
    let [fa, fb, fp, fq] = [a, b, p, q].map(|x| v[x as usize]);
    // The raw images of the four endpoints are collinear: the degenerate case.
    assert_eq!(
        orient2d(fa, fb, fp),
        reebcat::predicates::Sign::Zero,
        "{name}"
    );
    assert_eq!(
        orient2d(fa, fb, fq),
        reebcat::predicates::Sign::Zero,
        "{name}"
    );
    // The culled fiber over the crossing equals the fiber computed with exact
    // predicates on every tetrahedron.
    let probe = Probe::crossing(mesh.exact(), a, b, p, q).unwrap();
    let full = fiber(&mesh, &probe);
    let unculled = fiber_unculled(&mesh, &probe);
    assert_eq!(
        full.faces, unculled.faces,
        "{name}: culling lost active faces"
    );
    // verify_mesh runs the survey (an oracle failure is an Err) and compares the
    // engine with it.
    let r =
        verify_mesh(&cx, &map, None).unwrap_or_else(|e| panic!("{name}: the oracle failed: {e}"));
    assert!(r.crossings + r.separated_crossings > 0, "{name}");
    assert!(r.disagreements.is_empty(), "{name}: {:?}", r.disagreements);
    assert!(r.oracle_errors.is_empty(), "{name}: {:?}", r.oracle_errors);
}

#[test]
fn collinear_crossing_approx_s2xs1_mesh2() {
    check(2, 3, 7, 5, 6);
}

#[test]
fn collinear_crossing_approx_bistellar_mesh10() {
    check(10, 2, 9, 6, 10);
}

#[test]
fn collinear_crossing_approx_twisted_bundle_mesh12() {
    check(12, 0, 3, 1, 2);
}

#[test]
fn collinear_crossing_approx_n_txi_mesh13() {
    check(13, 0, 15, 3, 7);
}

#[test]
fn collinear_crossing_approx_t3_mesh29() {
    check(29, 4, 9, 7, 13);
}
