//! Counting certificates for DTP enumeration and orbits (THEORY §4.2, §6).

mod dtp_support;

use dtp_support::{brute_force_group, fixture_spheres, random_sphere, Rng};
use reebcat::dtp::orbit::{act, burnside, sphere_group_by_search};
use reebcat::dtp::{all_canonical, canonical_count, for_each_canonical, orbits, Dtp};
use reebcat::jacobi::vertex_type;
use std::collections::{BTreeMap, BTreeSet};

/// `(n-1)! 2^(n-2)` by a product written out independently of the library.
fn formula(n: u64) -> u64 {
    (1..n).product::<u64>() * (1u64 << (n - 2))
}

#[test]
fn canonical_dtp_counts() {
    let expected = [(4, 24), (5, 192), (6, 1920), (7, 23040), (8, 322560)];
    for (n, want) in expected {
        let mut count = 0u64;
        let mut prev: Option<Vec<u16>> = None;
        for_each_canonical(n, |d| {
            count += 1;
            assert!(d.is_canonical());
            // Lexicographic order of positions, strictly.
            if let Some(p) = &prev {
                assert!(p.as_slice() < d.positions());
            }
            prev = Some(d.positions().to_vec());
        });
        assert_eq!(count, want, "n = {n}");
        assert_eq!(formula(n as u64), want);
        assert_eq!(canonical_count(n), Some(want));
    }
}

#[test]
fn group_search_matches_brute_force() {
    for n in 4..=7 {
        for s in fixture_spheres(n) {
            let mut g = sphere_group_by_search(&s);
            assert_eq!(g[0], (0..n as u32).collect::<Vec<_>>());
            g.sort();
            assert_eq!(g, brute_force_group(&s), "{:?}", s.triangles());
        }
    }
    let mut rng = Rng::new(3);
    for n in 5..=8 {
        for _ in 0..5 {
            let s = random_sphere(n, 3 * n, &mut rng);
            let mut g = sphere_group_by_search(&s);
            g.sort();
            assert_eq!(g, brute_force_group(&s));
        }
    }
}

#[test]
fn burnside_certificates_for_fixture_spheres() {
    for n in 4..=7 {
        for s in fixture_spheres(n) {
            let g = brute_force_group(&s);
            let o = orbits(n, &g).unwrap();
            let total: u64 = o.iter().map(|x| x.orbit_size).sum();
            assert_eq!(total, formula(n as u64), "orbit sizes sum, n = {n}");
            let (fix, order) = burnside(n, &g).unwrap();
            assert_eq!(fix % order, 0);
            assert_eq!(o.len() as u64, fix / order, "Burnside, n = {n}");
            for x in &o {
                assert_eq!(x.orbit_size * x.stabiliser.len() as u64, g.len() as u64);
                for &k in &x.stabiliser {
                    assert_eq!(act(&x.rep, &g[k]), x.rep);
                }
            }
        }
    }
}

/// Orbits by closure (breadth-first over the group action, all DTPs listed),
/// compared with the minimal-representative enumeration.
#[test]
fn orbits_match_explicit_closure() {
    for n in 4..=6 {
        for s in fixture_spheres(n) {
            let g = brute_force_group(&s);
            let mut seen: BTreeSet<Dtp> = BTreeSet::new();
            let mut closure: Vec<(Dtp, usize)> = Vec::new();
            for d in all_canonical(n) {
                if seen.contains(&d) {
                    continue;
                }
                let mut orbit = BTreeSet::from([d.clone()]);
                let mut stack = vec![d.clone()];
                while let Some(x) = stack.pop() {
                    for h in &g {
                        // Relabel then canonicalise, by the Dtp methods.
                        let y = x.relabel(h).canonical();
                        if orbit.insert(y.clone()) {
                            stack.push(y);
                        }
                    }
                }
                closure.push((orbit.iter().next().unwrap().clone(), orbit.len()));
                seen.extend(orbit);
            }
            closure.sort();
            let o = orbits(n, &g).unwrap();
            let got: Vec<(Dtp, usize)> = o
                .iter()
                .map(|x| (x.rep.clone(), x.orbit_size as usize))
                .collect();
            assert_eq!(got, closure);
            // The vertex Jacobi type is an invariant of the orbit.
            let mut by_rep = BTreeMap::new();
            for x in &o {
                by_rep.insert(x.rep.clone(), vertex_type(&s, &x.rep));
            }
            for x in &o {
                for h in &g {
                    let y = x.rep.relabel(h).canonical();
                    let ty = vertex_type(&s, &y);
                    assert_eq!(ty, by_rep[&x.rep]);
                }
            }
        }
    }
}

/// Thesis Fig. 9.5 names the vertex types `(0,2)`, `(0,2,0,2)`, `(0,0,2,0)` and
/// `(2,2,2,2)` among vertex degree <= 6; each must occur for some sphere on 6 vertices.
#[test]
fn thesis_vertex_types_occur_at_degree_6() {
    let mut types = BTreeSet::new();
    for s in fixture_spheres(6) {
        let g = brute_force_group(&s);
        for x in orbits(6, &g).unwrap() {
            types.insert(vertex_type(&s, &x.rep).to_string());
        }
    }
    eprintln!("vertex types at n = 6: {types:?}");
    for t in ["(0,2)", "(0,2,0,2)", "(0,0,0,2)", "(2,2,2,2)"] {
        assert!(types.contains(t), "{t} missing from {types:?}");
    }
}

/// Thesis Fig. 7.9/7.11: the DTP `v0 ~v4 ~v5 v1 ~v2 v3` on the running example (a
/// sphere on 6 vertices) has vertex Jacobi type `[2, 2, 2, 2]`. The figure's labelling
/// is not in the text, so look for a labelling of a 6-vertex sphere that gives it.
#[test]
fn thesis_running_example_type_is_realised_by_some_labelling() {
    let d: Dtp = "v0 ~v4 ~v5 v1 ~v2 v3".parse().unwrap();
    let mut found = Vec::new();
    for (k, s) in fixture_spheres(6).into_iter().enumerate() {
        let mut p: Vec<u32> = (0..6).collect();
        // All 720 labellings, by repeated next-permutation.
        loop {
            if vertex_type(&s.relabel(&p), &d).to_string() == "(2,2,2,2)" {
                found.push((k, p.clone()));
            }
            let Some(i) = (0..5).rev().find(|&i| p[i] < p[i + 1]) else {
                break;
            };
            let j = (i + 1..6).rev().find(|&j| p[j] > p[i]).unwrap();
            p.swap(i, j);
            p[i + 1..].reverse();
        }
    }
    eprintln!(
        "labellings giving (2,2,2,2): {} (first {:?})",
        found.len(),
        found.first()
    );
    assert!(!found.is_empty());
}
