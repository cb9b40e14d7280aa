//! The edge-class theorem (proofs/edge-classes.md) against the enumeration: for every
//! edge type of the published catalogue (`k ≤ 10`, counted over all `(2k − 1)!!`
//! pairings), the theorem's entries are the catalogue's; beyond it, `lookup` and
//! `classify` answer from the theorem.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

use reebcat::catalog::lookup::{edge_signature_of, Index, Placement};
use reebcat::catalog::{Entry, Kind, Site};

fn published() -> Index {
    Index::load(Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/catalogue.json").as_path())
        .expect("the published catalogue loads")
}

/// An entry's fields that the theorem determines, with its transitions as a set.
type Summary = (String, String, String, bool, String, BTreeSet<(u32, u32, Vec<String>, bool)>);

fn summary(e: &Entry) -> Summary {
    let transitions = e
        .transitions
        .iter()
        .map(|t| {
            let mut r = t.result.clone();
            r.sort();
            (t.region, t.node, r, t.regular)
        })
        .collect();
    (e.id.clone(), e.name.clone(), e.class.clone(), e.orientable, e.signature.text.clone(), transitions)
}

#[test]
fn the_theorem_gives_the_enumerated_edge_classes() {
    let index = published();
    let max_k = index.bounds().edge_degree / 2;
    assert!(max_k >= 10);
    for k in 2..=max_k {
        let mut from_file: Vec<&Entry> =
            index.entries().unwrap().into_iter().filter(|e| e.kind == Kind::Edge && e.k == Some(k)).collect();
        from_file.sort_by(|a, b| a.id.cmp(&b.id));
        let mut from_theorem = index.theorem_edge_entries(k).unwrap();
        from_theorem.sort_by(|a, b| a.id.cmp(&b.id));
        assert_eq!(from_file.len(), from_theorem.len(), "k = {k}");
        for (f, t) in from_file.iter().zip(&from_theorem) {
            assert_eq!(summary(f), summary(t), "k = {k}");
            // Which orientabilities occur: counted by the enumeration, predicted by
            // the theorem (the representative has the predicted one).
            assert_eq!(f.multiplicity.orientable > 0, t.orientable, "{}", f.id);
            let [ref first, ..] = t.representative.pairing[..] else { panic!("empty pairing") };
            assert!(first[0] < first[1]);
            let text: Vec<String> = t.representative.pairing.iter().map(|[x, y]| format!("{x}-{y}")).collect();
            let sig = edge_signature_of(k, &text.join(",")).unwrap().unwrap();
            assert_eq!(sig.canonical(), t.signature.graph, "the representative of {} gives its class", t.id);
        }
        // Non-orientable pairings exist exactly when a + b <= k.
        for e in &from_file {
            let (a, b) = (e.sheets[0], e.sheets[2]);
            assert_eq!(e.multiplicity.non_orientable > 0, a + b <= k, "{}", e.id);
        }
    }
}

#[test]
fn edges_beyond_the_bounds_are_placed_by_the_theorem() {
    let index = published();
    let k = 40;
    // The pairing (0 1)(2 3)…: 40 sheets above, 1 below.
    let pairing: Vec<String> = (0..k).map(|i| format!("{}-{}", 2 * i, 2 * i + 1)).collect();
    let sig = edge_signature_of(k, &pairing.join(",")).unwrap().unwrap();
    match index.place(&Site::Edge { k }, &sig.canonical()).unwrap() {
        Placement::Theorem(e) => {
            assert_eq!(e.name, "k=40: 1-40");
            assert!(e.orientable);
        }
        other => panic!("expected the theorem's entry, got {other:?}"),
    }
}

#[test]
fn lookup_answers_edge_40_from_the_theorem() {
    let catalog = Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/catalogue.json");
    // A cross-cap on (0 1): 0-2,1-3 then the rest in consecutive pairs.
    let mut pairs = vec!["0-2".to_string(), "1-3".to_string()];
    pairs.extend((2..40).map(|i| format!("{}-{}", 2 * i, 2 * i + 1)));
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(["lookup", "--catalog"])
        .arg(&catalog)
        .args(["--edge", "40", "--pairing", &pairs.join(",")])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.contains("edge-class theorem"), "{text}");
    // Counted independently: the cycles of A ∪ O and B ∪ O for this pairing.
    let o = reebcat::catalog::lookup::parse_pairing(&pairs.join(","), 80).unwrap();
    let a = reebcat::pairing::count_cycles(&reebcat::fiber::edge::inner_above(40), &o);
    let b = reebcat::pairing::count_cycles(&reebcat::fiber::edge::inner_below(40), &o);
    let name = format!("k=40: {}-{}", a.min(b), a.max(b));
    assert!(text.contains(&name), "expected {name} in {text}");
    // Without a pairing: every class of type 40, floor(41^2 / 4) of them.
    let out = Command::new(env!("CARGO_BIN_EXE_reebcat"))
        .args(["lookup", "--catalog"])
        .arg(&catalog)
        .args(["--edge", "40"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.matches("k=40: ").count(), 41 * 41 / 4, "{text}");
}
