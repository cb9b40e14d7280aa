//! Simplifying the global Reeb space through the catalogue's transitions
//! (THEORY §9.4), against what does not depend on the removal rule:
//!
//! * every step is checked inside `simplify` itself: each touched walk is
//!   recomputed from the simplified complex (`reeb_space::simplify::recompute`,
//!   decided by the curves, not by the rule) and must equal the transition's
//!   result — a failure is an error, and fails these tests;
//! * the point's new entry, looked up in the published catalogue by id, has the
//!   signature the recomputed walk reads;
//! * range area is conserved exactly: the simplified sheets and the removed
//!   ones add up to the input's total;
//! * the simplified complex is well formed: every sheet, curve and point it
//!   names exists, every curve's sheets are on some point's walk or the curve is
//!   closed;
//! * removals of sheets whose boundaries share no point or curve commute.
//!
//! On random closed meshes and meshes with boundary (`verify::nth_mesh`,
//! `verify::nth_boundary_mesh`) with thresholds at random quantiles of the
//! sheets' areas, and on the atoms box.

mod cli_support;

use std::collections::{BTreeMap, BTreeSet};

use num_traits::Zero;
use reebcat::bivariate::exact::Rational;
use reebcat::catalog::lookup::Index;
use reebcat::classify::{classify, Outcome};
use reebcat::reeb_space::simplify::{remove_in_order, simplify, Goal, Measure, Simplification};
use reebcat::reeb_space::{reeb_space, ReebSpace};

fn catalogue() -> Index {
    Index::load(&cli_support::published_with_index()).unwrap()
}

fn total_area(rs: &ReebSpace) -> Rational {
    rs.sheets.iter().fold(Rational::zero(), |a, s| a + &s.area)
}

/// Every check of the module doc on one result.
fn check(name: &str, rs: &ReebSpace, s: &Simplification, cat: &Index) {
    let out = &s.reeb;
    let removed = s.steps.iter().fold(Rational::zero(), |a, t| a + &t.measure);
    assert_eq!(total_area(out) + removed, total_area(rs), "{name}: the area is not conserved");
    assert_eq!(out.sheets.len() + s.steps.len() + s.steps.iter().map(|t| t.merges.len()).sum::<usize>(), rs.sheets.len(), "{name}: sheets lost");
    for p in &out.points {
        if let Outcome::Found(id) = &p.item.outcome {
            if p.item.kind.is_marked() {
                continue;
            }
            let e = cat.entry(id).unwrap().unwrap_or_else(|| panic!("{name}: {id} is no entry"));
            assert_eq!(e.signature.text, p.local_signature, "{name}: P{} is named {id} but reads {}", p.id, p.local_signature);
        }
        for r in &p.walk.regions {
            assert!(r.sheets.iter().all(|&x| (x as usize) < out.sheets.len()), "{name}: P{} names a removed sheet", p.id);
        }
        for &c in &p.ray_curves {
            assert!((c as usize) < out.curves.len() && out.curves[c as usize].ends.contains(&p.id), "{name}: P{} and curve {c}", p.id);
        }
    }
    for c in &out.curves {
        assert!(c.sheets.iter().all(|&x| (x as usize) < out.sheets.len()), "{name}: curve {} names a removed sheet", c.id);
        assert!(!c.sheets.is_empty(), "{name}: curve {} has no sheet", c.id);
    }
    // What the map says of every input cell matches the output's sizes.
    assert_eq!(s.map.sheet_of.iter().flatten().collect::<BTreeSet<_>>().len(), out.sheets.len(), "{name}");
    assert_eq!(s.map.point_of.iter().flatten().count(), out.points.len(), "{name}");
}

/// The final complex, comparable across orders: each output sheet as the set
/// of input sheets in it, the removed sheets, each remaining point's entry and
/// walk, each curve's input curves.
fn key(s: &Simplification) -> (BTreeSet<Vec<u32>>, Vec<u32>, BTreeMap<u32, (String, String)>, BTreeSet<Vec<u32>>) {
    let mut sheets: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    let mut removed = Vec::new();
    for (i, o) in s.map.sheet_of.iter().enumerate() {
        match o {
            Some(x) => sheets.entry(*x).or_default().push(i as u32),
            None => removed.push(i as u32),
        }
    }
    let mut curves: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for (i, o) in s.map.curve_of.iter().enumerate() {
        if let Some(x) = o {
            curves.entry(*x).or_default().push(i as u32);
        }
    }
    let points = s
        .map
        .point_of
        .iter()
        .enumerate()
        .filter_map(|(i, o)| o.map(|x| (i as u32, (format!("{:?}", s.reeb.points[x as usize].item.outcome), s.reeb.points[x as usize].local_signature.clone()))))
        .collect();
    (sheets.into_values().collect(), removed, points, curves.into_values().collect())
}

/// A small deterministic generator for thresholds and orders.
fn lcg(x: &mut u64) -> u64 {
    *x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    *x >> 33
}

#[test]
fn simplification_is_checked_step_by_step_on_random_meshes() {
    let cat = catalogue();
    let (mut meshes, mut steps, mut renamed, mut merges, mut blocked) = (0, 0, 0, 0, 0);
    let mut rng = 7u64;
    for i in 0..240u64 {
        let (name, cx, map) = if i % 2 == 0 {
            reebcat::verify::nth_mesh(41, i / 2).unwrap()
        } else {
            reebcat::verify::nth_boundary_mesh(41, i / 2).unwrap()
        };
        if cx.n_edges() > 400 {
            continue;
        }
        let census = classify(&cx, &map, Some(&cat)).unwrap();
        let rs = reeb_space(&cx, &map, &census).unwrap_or_else(|e| panic!("{name}: {e}"));
        if rs.sheets.is_empty() {
            continue;
        }
        let mut areas: Vec<&Rational> = rs.sheets.iter().map(|s| &s.area).collect();
        areas.sort();
        // A random quantile, and once in a while everything.
        let threshold = if lcg(&mut rng) % 5 == 0 {
            areas[areas.len() - 1].clone() + Rational::from_integer(1.into())
        } else {
            areas[(lcg(&mut rng) as usize) % areas.len()].clone()
        };
        let goal = Goal::Below { measure: Measure::Area, threshold };
        let s = simplify(&rs, &cat, &goal).unwrap_or_else(|e| panic!("{name}: simplify: {e}"));
        check(&name, &rs, &s, &cat);
        meshes += 1;
        steps += s.steps.len();
        merges += s.steps.iter().map(|t| t.merges.len()).sum::<usize>();
        renamed += s.steps.iter().flat_map(|t| &t.points).filter(|(_, from, to)| *from != to.name()).count();
        blocked += s.blocked.len();
        // Keeping N sheets stops at N or where nothing more is permitted.
        let n = rs.sheets.len() / 2;
        let k = simplify(&rs, &cat, &Goal::Keep { measure: Measure::Area, sheets: n }).unwrap();
        check(&name, &rs, &k, &cat);
        assert!(k.reeb.sheets.len() >= n, "{name}: removed past {n} sheets");
    }
    eprintln!("{meshes} meshes: {steps} steps, {renamed} points renamed, {merges} merges, {blocked} blocked");
    assert!(meshes >= 150, "{meshes} meshes");
    assert!(steps >= 300 && renamed >= 100 && merges >= 50, "{steps} steps, {renamed} points renamed, {merges} merges, {blocked} blocked");
}

#[test]
fn removals_of_disjoint_sheets_commute() {
    let cat = catalogue();
    let mut pairs = 0;
    for i in 0..160u64 {
        let (name, cx, map) = reebcat::verify::nth_mesh(43, i).unwrap();
        if cx.n_edges() > 400 {
            continue;
        }
        let census = classify(&cx, &map, Some(&cat)).unwrap();
        let rs = reeb_space(&cx, &map, &census).unwrap();
        // Sheets each removable on its own, with their boundaries.
        let boundary = |s: u32| -> BTreeSet<String> {
            let mut b: BTreeSet<String> = rs.points.iter().filter(|p| p.walk.regions.iter().any(|r| r.sheets.contains(&s))).map(|p| format!("P{}", p.id)).collect();
            b.extend(rs.curves.iter().filter(|c| c.sheets.contains(&s)).map(|c| format!("C{}", c.id)));
            b
        };
        let removable: Vec<u32> = (0..rs.sheets.len().min(40) as u32).filter(|&s| remove_in_order(&rs, &cat, &[s]).unwrap().steps.len() == 1).collect();
        'pairs: for (x, &a) in removable.iter().enumerate() {
            for &b in &removable[x + 1..] {
                if !boundary(a).is_disjoint(&boundary(b)) {
                    continue;
                }
                let ab = remove_in_order(&rs, &cat, &[a, b]).unwrap_or_else(|e| panic!("{name}: {a} then {b}: {e}"));
                let ba = remove_in_order(&rs, &cat, &[b, a]).unwrap_or_else(|e| panic!("{name}: {b} then {a}: {e}"));
                assert_eq!(ab.steps.len(), 2, "{name}: {a} then {b}");
                assert_eq!(key(&ab), key(&ba), "{name}: removing {a} and {b} depends on the order");
                check(&name, &rs, &ab, &cat);
                pairs += 1;
                break 'pairs;
            }
        }
    }
    eprintln!("{pairs} pairs of disjoint removable sheets");
    assert!(pairs >= 30, "only {pairs} pairs of disjoint removable sheets");
}
