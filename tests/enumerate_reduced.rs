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
    let bounds = Bounds { vertex_degree: 7, edge_degree: 0, crossing_type: 0 };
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
