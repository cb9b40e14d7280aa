//! Canonical form of signature graphs (THEORY §4.5): invariant under every
//! symmetry, and equal exactly when a brute-force search finds an isomorphism.

use itertools::Itertools;
use proptest::prelude::*;
use reebcat::signature::{JacobiRegion, RawSignature, RegularRegion};

fn arb_signature(max_m: usize, max_j: u32, max_r: usize) -> impl Strategy<Value = RawSignature> {
    (1..=max_m)
        .prop_flat_map(move |m| {
            let region = (0u8..3, 1..=max_j).prop_flat_map(|(label, nodes)| (Just(label), Just(nodes), 0..nodes));
            (prop::collection::vec(region, m), Just(m))
        })
        .prop_flat_map(move |(js, m)| {
            let regs: Vec<_> = (0..m)
                .map(|i| {
                    let before = js[(i + m - 1) % m].1;
                    let after = js[i].1;
                    prop::collection::vec((0..before, 0..after), 0..=max_r)
                })
                .collect();
            (Just(js), regs)
        })
        .prop_map(|(js, regs)| RawSignature {
            regular: regs
                .into_iter()
                .map(|nodes| RegularRegion {
                    left: nodes.iter().map(|p| p.0).collect(),
                    right: nodes.iter().map(|p| p.1).collect(),
                })
                .collect(),
            jacobi: js.into_iter().map(|(label, nodes, singular)| JacobiRegion { label, nodes, singular }).collect(),
        })
}

/// Multiset of regular nodes per region: the graph with region order fixed and
/// node names fixed, up to the order of regular nodes.
fn normal(s: &RawSignature) -> Vec<Vec<(u32, u32)>> {
    s.regular
        .iter()
        .map(|r| {
            let mut v: Vec<(u32, u32)> = r.left.iter().copied().zip(r.right.iter().copied()).collect();
            v.sort_unstable();
            v
        })
        .collect()
}

/// Isomorphism by brute force: every rotation, reversal and permutation of the
/// Jacobi nodes of every region; the singular marks must correspond.
fn isomorphic(a: &RawSignature, b: &RawSignature) -> bool {
    if a.m() != b.m() {
        return false;
    }
    let m = a.m();
    let target = normal(b);
    let rev = a.reversed();
    for base in [a.clone(), rev] {
        for s in 0..m {
            let t = base.rotated(s);
            let shape = |s: &RawSignature| s.jacobi.iter().map(|j| (j.label, j.nodes)).collect::<Vec<_>>();
            if shape(&t) != shape(b) || t.sheets() != b.sheets() {
                continue;
            }
            let perms: Vec<Vec<Vec<u32>>> = t
                .jacobi
                .iter()
                .map(|j| (0..j.nodes).permutations(j.nodes as usize).collect())
                .collect();
            for choice in perms.iter().multi_cartesian_product() {
                let jperm: Vec<Vec<u32>> = choice.into_iter().cloned().collect();
                let rperm: Vec<Vec<u32>> = t.regular.iter().map(|r| (0..r.nodes()).collect()).collect();
                let p = t.permuted(&jperm, &rperm);
                if p.jacobi == b.jacobi && normal(&p) == target {
                    return true;
                }
            }
        }
    }
    false
}

fn random_symmetry(s: &RawSignature, seed: u64) -> RawSignature {
    let mut x = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut next = |n: u64| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x % n.max(1)
    };
    let mut t = if next(2) == 1 { s.reversed() } else { s.clone() };
    t = t.rotated(next(t.m() as u64) as usize);
    let shuffle = |n: u32, next: &mut dyn FnMut(u64) -> u64| {
        let mut p: Vec<u32> = (0..n).collect();
        for i in (1..p.len()).rev() {
            p.swap(i, next(i as u64 + 1) as usize);
        }
        p
    };
    let jperm: Vec<Vec<u32>> = t.jacobi.iter().map(|j| shuffle(j.nodes, &mut next)).collect();
    let rperm: Vec<Vec<u32>> = t.regular.iter().map(|r| shuffle(r.nodes(), &mut next)).collect();
    t.permuted(&jperm, &rperm)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn canonical_form_is_invariant(s in arb_signature(4, 3, 4), seed in any::<u64>()) {
        let t = random_symmetry(&s, seed);
        prop_assert!(isomorphic(&s, &t));
        prop_assert_eq!(s.canonical(), t.canonical());
    }

    #[test]
    fn canonical_form_is_an_isomorph(s in arb_signature(4, 3, 4)) {
        let c = s.canonical();
        prop_assert!(c.validate().is_ok());
        prop_assert!(isomorphic(&s, &c));
        prop_assert_eq!(c.canonical(), c.clone());
    }

    #[test]
    fn equal_canonical_forms_iff_isomorphic(a in arb_signature(3, 3, 3), b in arb_signature(3, 3, 3)) {
        prop_assert_eq!(a.canonical() == b.canonical(), isomorphic(&a, &b));
    }
}

/// The keys `canonical_form_seeing_keys` shows for `s`.
fn candidate_keys(s: &RawSignature) -> Vec<Vec<u8>> {
    let mut keys = Vec::new();
    reebcat::signature::canonical_form_seeing_keys(s, |k| keys.push(k.to_vec()));
    keys
}

fn fixed_key(s: &RawSignature) -> Vec<u8> {
    let mut k = Vec::new();
    reebcat::signature::fixed_order_key(s, &mut k);
    k
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The memo of the enumeration and the transitions' index rely on this: every
    /// isomorph of a graph has as fixed-order key one of the graph's candidate keys,
    /// and the form computed while showing them is the canonical form.
    #[test]
    fn every_isomorph_has_a_candidate_key(s in arb_signature(4, 3, 4), seed in any::<u64>()) {
        let keys = candidate_keys(&s);
        prop_assert_eq!(keys.len(), 2 * s.m());
        let t = random_symmetry(&s, seed);
        prop_assert!(keys.contains(&fixed_key(&t)));
        let mut seen = 0;
        let form = reebcat::signature::canonical_form_seeing_keys(&s, |_| seen += 1);
        prop_assert_eq!(form, s.canonical());
        prop_assert_eq!(seen, 2 * s.m());
    }

    /// Equal fixed-order keys mean isomorphic graphs (checked by brute force), so a
    /// key hit never names the wrong class.
    #[test]
    fn equal_fixed_order_keys_only_for_isomorphs(a in arb_signature(3, 3, 3), b in arb_signature(3, 3, 3)) {
        let shared = candidate_keys(&a).iter().any(|k| candidate_keys(&b).contains(k));
        prop_assert_eq!(shared, isomorphic(&a, &b));
        if fixed_key(&a) == fixed_key(&b) {
            prop_assert!(isomorphic(&a, &b));
        }
    }
}

/// Exhaustive check on tiny graphs: two Jacobi regions of at most 2 nodes, label
/// fixed, at most 2 regular nodes each — every pair compared.
#[test]
fn exhaustive_small_graphs() {
    let mut all = Vec::new();
    for j0 in 1..=2u32 {
        for j1 in 1..=2u32 {
            let nodes0: Vec<(u32, u32)> = (0..j1).cartesian_product(0..j0).collect();
            let nodes1: Vec<(u32, u32)> = (0..j0).cartesian_product(0..j1).collect();
            for r0 in 0..=2usize {
                for r1 in 0..=2usize {
                    for a in nodes0.iter().combinations_with_replacement(r0) {
                        for b in nodes1.iter().combinations_with_replacement(r1) {
                            for (s0, s1) in (0..j0).cartesian_product(0..j1) {
                                all.push(RawSignature {
                                    regular: vec![
                                        RegularRegion { left: a.iter().map(|p| p.0).collect(), right: a.iter().map(|p| p.1).collect() },
                                        RegularRegion { left: b.iter().map(|p| p.0).collect(), right: b.iter().map(|p| p.1).collect() },
                                    ],
                                    jacobi: vec![
                                        JacobiRegion { label: 2, nodes: j0, singular: s0 },
                                        JacobiRegion { label: 2, nodes: j1, singular: s1 },
                                    ],
                                });
                            }
                        }
                    }
                }
            }
        }
    }
    let canon: Vec<RawSignature> = all.iter().map(|s| s.canonical()).collect();
    for i in 0..all.len() {
        for j in i..all.len() {
            assert_eq!(canon[i] == canon[j], isomorphic(&all[i], &all[j]), "{} vs {}", all[i].to_text(), all[j].to_text());
        }
    }
}

#[test]
fn text_round_trip() {
    let s = RawSignature::from_text("R[0-0,1-0] J2:1 R[0-0,0-1] J0:2@1").unwrap();
    assert_eq!(s.jacobi[1].singular, 1);
    assert_eq!(RawSignature::from_text(&s.to_text()).unwrap(), s);
    assert_eq!(s.to_text(), "R[0-0,1-0] J2:1 R[0-0,0-1] J0:2@1");
    assert!(RawSignature::from_text("R[0-5] J2:1").is_err());
    // A region of several nodes must say which is singular, and in range.
    assert!(RawSignature::from_text("R[0-0,1-0] J2:1 R[0-0,0-1] J0:2").is_err());
    assert!(RawSignature::from_text("R[0-0,1-0] J2:1 R[0-0,0-1] J0:2@2").is_err());
    assert_eq!(RawSignature::from_text("R[0-0] J2:1@0 R[0-0] J2:1").unwrap().to_text(), "R[0-0] J2:1 R[0-0] J2:1");
}

/// The cusp with its singular node on the circle's side and on the passing sheet:
/// equal without the mark, different classes with it.
#[test]
fn the_mark_separates_classes() {
    let a = RawSignature::from_text("R[0-0] J2:1 R[0-0,0-1] J0:2@1").unwrap();
    let b = a.with_singular(1, 0);
    assert_ne!(a.canonical(), b.canonical());
    assert!(!isomorphic(&a, &b));
    assert_eq!(reebcat::signature::unmarked_canonical_form(&a), reebcat::signature::unmarked_canonical_form(&b));
    // Only the first is a neighbourhood: node 0 of J1 in `b` has partners (1, 1)
    // but node 1, not singular there, has one partner only.
    assert!(a.check_passing_nodes().is_ok());
    assert!(b.check_passing_nodes().is_err());
}

/// Hostile node counts are refused before anything is allocated.
#[test]
fn huge_node_counts_are_refused() {
    for text in ["R[0-0] J2:4294967295 R[0-0] J2:1", "R[0-0] J2:4097@0 R[0-0] J2:1", "R[0-0] J2:99999999999 R[0-0] J2:1"] {
        assert!(RawSignature::from_text(text).is_err(), "{text}");
    }
    let many = (0..5000).map(|_| "R[] J2:1").collect::<Vec<_>>().join(" ");
    assert!(RawSignature::from_text(&many).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The unmarked form (schema 1's) is an invariant of the graph without its
    /// marks: moving marks around or applying a symmetry does not change it.
    #[test]
    fn unmarked_form_ignores_the_marks(s in arb_signature(4, 3, 4), seed in any::<u64>(), marks in prop::collection::vec(any::<u32>(), 4)) {
        use reebcat::signature::unmarked_canonical_form;
        let mut t = random_symmetry(&s, seed);
        for (j, r) in t.jacobi.iter_mut().enumerate() {
            r.singular = marks[j % marks.len()] % r.nodes;
        }
        prop_assert_eq!(unmarked_canonical_form(&s), unmarked_canonical_form(&t));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The text parser on arbitrary tokens of its alphabet (the fuzz target
    /// `signature_text`, bounded): an error or a valid graph that round-trips.
    #[test]
    fn signature_text_parser_never_panics(text in "(R\\[[0-9,\\-]{0,12}\\] J[0-9]{1,3}:[0-9]{1,11}(@[0-9]{1,11})? ?){1,4}") {
        if let Ok(sig) = RawSignature::from_text(&text) {
            prop_assert!(sig.validate().is_ok());
            let c = sig.canonical();
            prop_assert_eq!(RawSignature::from_text(&c.to_text()).unwrap(), c);
        }
    }
}

/// The published catalogue's graphs were canonicalised by earlier versions of the
/// labelling; every faster version must give the same forms (ids and hashes depend
/// on them). Each stored graph is its own canonical form, and so is a random
/// isomorph of it, for every entry of catalog/v2.
#[test]
fn published_canonical_forms_are_reproduced() {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("catalog/v2/catalogue.json");
    let cat = reebcat::catalog::load(&p).expect("catalog/v2/catalogue.json is committed");
    let mut checked = 0;
    for (i, e) in cat.entries.iter().enumerate() {
        let g = &e.signature.graph;
        if e.kind.is_marked() {
            // The boundary kinds store the canonical marked form (its graph without
            // marks need not be the unmarked canonical form): reproduce that.
            let m = reebcat::signature::MarkedSignature::from_text(&e.signature.text).unwrap();
            assert_eq!(m.canonical().unwrap(), m, "{}", e.id);
            assert_eq!(m.rotated(1 + i % 3).reversed().canonical().unwrap(), m, "{}", e.id);
            assert_eq!(&m.graph, g, "{}", e.id);
            continue;
        }
        assert_eq!(&g.canonical(), g, "{}", e.id);
        assert_eq!(&random_symmetry(g, i as u64).canonical(), g, "{}", e.id);
        checked += 1;
    }
    assert!(checked > 10_000);
}
