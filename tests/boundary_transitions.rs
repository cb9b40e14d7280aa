//! Issue 25, item 3: the removal rule with marks (proofs/simplification.md):
//! Lemma S1 on the published marked entries, the published transitions against
//! recomputed ones, and the rule with all-circle marks against the closed rule. (The geometric check of realised
//! removals is not here yet: proofs/simplification.md, "Checked against
//! geometry", says why.)

use reebcat::catalog::simplify::check_marks;
use reebcat::signature::MarkedSignature;

/// Lemma S1 (proofs/simplification.md) on every marked entry of the published
/// split catalogue but the largest shard of each vertex kind, and that every
/// marked entry has an arc (so results without arcs are closed entries).
#[test]
fn published_marked_entries_obey_lemma_s1() {
    let dir = std::path::Path::new("catalog/v2/split");
    let want = |k: reebcat::catalog::Kind, d: Option<u32>| k.is_marked() && d.is_none_or(|d| d <= 6);
    let (cat, _) = reebcat::catalog::shards::load(dir, &want).unwrap();
    let mut n = 0;
    for e in &cat.entries {
        let m = MarkedSignature::from_text(&e.signature.text).unwrap();
        assert!(m.has_arcs(), "{}: no arc", e.id);
        check_marks(&m).unwrap_or_else(|x| panic!("{}: {x}", e.id));
        n += 1;
    }
    assert!(n > 1000, "{n}");
    // The check can fail: an arc singular node of interior label between circles.
    let bad = MarkedSignature::from_text("R[0-0] J2:1*0 R[0-0] J2:1*0").unwrap();
    assert!(check_marks(&bad).is_err());
}

/// The published shards of the marked kinds carry the transitions the rule gives
/// now. `catalog verify` recomputes all of them over the whole split form; this
/// test loads the shards up to degree 7 (8 for the closed vertices), recomputes,
/// and compares each stored transition (closed kinds too) with the recomputed one, results restricted
/// to the loaded shards (a result in an unloaded shard cannot be found here).
#[test]
fn published_marked_transitions_are_the_rules() {
    use reebcat::catalog::Kind;
    let dir = std::path::Path::new("catalog/v2/split");
    let want = |k: Kind, d: Option<u32>| d.is_none_or(|d| d <= 7 || (k == Kind::Vertex && d == 8));
    let (cat, _) = reebcat::catalog::shards::load(dir, &want).unwrap();
    let mut entries = cat.entries.clone();
    reebcat::catalog::simplify::add_transitions(&mut entries).unwrap();
    let loaded = |id: &String| reebcat::catalog::lookup::site_of_id(id).is_some_and(|(k, d)| want(k, d));
    let (mut checked, mut permitted) = (0, 0);
    for (a, b) in cat.entries.iter().zip(&entries) {
        assert_eq!(a.transitions.len(), b.transitions.len(), "{}", a.id);
        for (x, y) in a.transitions.iter().zip(&b.transitions) {
            let stored: Vec<&String> = x.result.iter().filter(|id| loaded(id)).collect();
            assert_eq!(stored, y.result.iter().collect::<Vec<_>>(), "{}: R{}.{}", a.id, x.region, x.node);
            assert_eq!((x.region, x.node, x.regular), (y.region, y.node, y.regular), "{}", a.id);
            if a.kind.is_marked() {
                permitted += usize::from(x.permitted());
                checked += 1;
            }
        }
    }
    assert!(checked > 10000 && permitted > 1000, "{checked} transitions, {permitted} permitted");
}

/// With every node a circle, the marked rule is the unmarked one
/// (proofs/simplification.md, "Decided"): on every sheet of every closed entry
/// of the published shards up to vertex degree 6, removed alone.
#[test]
fn all_circle_marks_give_the_closed_rule_on_published_entries() {
    use reebcat::catalog::simplify::{remove_sheet, remove_sheets_marked, MarkedRemoval, Removal};
    use reebcat::catalog::Kind;
    let dir = std::path::Path::new("catalog/v2/split");
    let want = |k: Kind, d: Option<u32>| !k.is_marked() && d.is_none_or(|d| d <= 6);
    let (cat, _) = reebcat::catalog::shards::load(dir, &want).unwrap();
    let mut checked = 0;
    for e in &cat.entries {
        let g = &e.signature.graph;
        let sig = MarkedSignature::circles(g.clone());
        for (i, r) in g.regular.iter().enumerate() {
            for x in 0..r.nodes() as usize {
                let plain = remove_sheet(g, i, x).unwrap();
                let marked = remove_sheets_marked(&sig, &[(i, x)]).unwrap();
                let same = match (&plain, &marked) {
                    (Removal::Graph(a), MarkedRemoval::Graph(b)) => *a == b.graph.canonical() && !b.has_arcs(),
                    (Removal::Sheets(c), MarkedRemoval::Sheets { circles, arcs: 0 }) => c == circles,
                    (Removal::NotLocal, MarkedRemoval::LostSingular { .. }) => true,
                    (Removal::Graph(a), MarkedRemoval::CutPassing { .. }) => a.check_passing_nodes().is_err(),
                    _ => false,
                };
                assert!(same, "{} R{i}.{x}: {plain:?} against {marked:?}", e.id);
                checked += 1;
            }
        }
    }
    assert!(checked > 1000, "{checked}");
}
