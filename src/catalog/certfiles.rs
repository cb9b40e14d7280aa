//! Certificate data files (`proofs/certificates/*.json`, THEORY §6) and the
//! counting formulas they are checked against.
//!
//! The formulas here are recomputed from first principles (plain integer
//! products), not through the enumeration's own helpers, so a bookkeeping bug in
//! the engine cannot hide behind a matching bug in the check:
//!
//! * outer pairings of `2p` exit points: `(2p − 1)!!`;
//! * labelled canonical DTPs per labelled sphere on `n` vertices: `(n − 1)! 2^(n − 2)`
//!   (proofs/dtp-count.md);
//! * crossings with no outer arc between the two edges: `(2k − 1)!! (2m − 1)!!`
//!   (each edge's exit points are matched among themselves);
//! * the crossing symmetry group `D_2k × D_2m` (× the edge swap when `k = m`):
//!   `16 k m`, doubled when `k = m`;
//! * partial pairings of `q` points (proofs/boundary.md, Lemma B1):
//!   `T(q) = Σ_j C(q, 2j) (2j − 1)!!`, summed here (the engine uses the recurrence);
//!   crossings reaching the boundary whose edges no exit–exit pair joins:
//!   `T(2k) T(2m) − (2k − 1)!! (2m − 1)!!`; the dihedral group of an edge: `4k`;
//! * sphere types on `n` vertices: OEIS A000109;
//! * a sphere automorphism (orientation-reversing allowed) is fixed by the image of
//!   one flag, so `|Aut|` divides the `4 (3n − 6)` flags.

use std::path::Path;

use serde_json::{json, Value};

use super::model::{Catalogue, CrossingBoundaryCert, CrossingCert, EdgeBoundaryCert, EdgeCert, VertexCert};
use crate::error::{Error, Result};

/// The files, in the order they are written; the last two only for a catalogue
/// with boundary kinds.
pub const FILES: [&str; 5] =
    ["edges.json", "crossings.json", "vertices.json", "edges-boundary.json", "crossings-boundary.json"];

/// OEIS A000109: triangulated 2-spheres (3-connected planar triangulations) on
/// `n = 4 … 13` vertices.
pub const A000109: [u64; 10] = [1, 1, 2, 5, 14, 50, 233, 1249, 7595, 49566];

/// `(q − 1)!!` for an even number `q` of points (1 for `q = 0`).
pub fn double_factorial_points(q: u64) -> u64 {
    (1..q).step_by(2).product()
}

/// `T(q) = Σ_j C(q, 2j) (2j − 1)!!`, the partial pairings of `q` points (Lemma B1);
/// `None` on overflow.
pub fn partial_pairings_points(q: u64) -> Option<u64> {
    let mut total: u64 = 0;
    for j in 0..=q / 2 {
        // C(q, 2j) by the multiplicative formula, exact at every step.
        let mut c: u128 = 1;
        for i in 0..2 * j {
            c = c * u128::from(q - i) / u128::from(i + 1);
        }
        let term = c.checked_mul(u128::from(double_factorial_points(2 * j)))?;
        total = total.checked_add(u64::try_from(term).ok()?)?;
    }
    Some(total)
}

/// Checks one boundary edge row against the formulas.
pub fn check_edge_boundary(c: &EdgeBoundaryCert, what: &str) -> Result<()> {
    let k = c.k as u64;
    let (t, perfect) = (partial_pairings_points(2 * k), double_factorial_points(2 * k));
    let name = format!("edge_boundary k={k}");
    if Some(c.partial_pairings) != t || c.orbit_sum != c.partial_pairings {
        return Err(fail(what, format!("{name}: {} partial pairings, orbit sum {}, T(2k) = {t:?}", c.partial_pairings, c.orbit_sum)));
    }
    if c.perfect != perfect || c.group_order != 4 * k {
        return Err(fail(what, format!("{name}: perfect {} (want {perfect}), group order {} (want {})", c.perfect, c.group_order, 4 * k)));
    }
    Ok(())
}

/// Checks one boundary crossing row against the formulas.
pub fn check_crossing_boundary(c: &CrossingBoundaryCert, what: &str) -> Result<()> {
    let (k, m) = (c.k as u64, c.m as u64);
    let name = format!("crossing_boundary ({k},{m})");
    let t = partial_pairings_points(2 * k + 2 * m);
    let perfect = double_factorial_points(2 * k + 2 * m);
    let sep = partial_pairings_points(2 * k)
        .zip(partial_pairings_points(2 * m))
        .and_then(|(a, b)| a.checked_mul(b))
        .map(|x| x - double_factorial_points(2 * k) * double_factorial_points(2 * m));
    if Some(c.partial_pairings) != t || c.orbit_sum != c.partial_pairings || c.perfect != perfect {
        return Err(fail(what, format!("{name}: {} partial pairings, orbit sum {}, perfect {}; T(2k+2m) = {t:?}, (2k+2m-1)!! = {perfect}", c.partial_pairings, c.orbit_sum, c.perfect)));
    }
    if Some(c.separated) != sep || c.group_order != crossing_group_order(k, m) {
        return Err(fail(what, format!("{name}: separated {} (want {sep:?}), group order {} (want {})", c.separated, c.group_order, crossing_group_order(k, m))));
    }
    Ok(())
}

/// `(n − 1)! 2^(n − 2)`.
pub fn dtps_per_sphere(n: u64) -> u64 {
    (1..n).product::<u64>() << (n - 2)
}

/// Order of the crossing symmetry group of types `k`, `m`.
pub fn crossing_group_order(k: u64, m: u64) -> u64 {
    16 * k * m * if k == m { 2 } else { 1 }
}

fn fail(what: &str, msg: String) -> Error {
    Error::Catalog(format!("{what}: {msg}"))
}

/// Checks one edge row against the formulas.
pub fn check_edge(c: &EdgeCert, what: &str) -> Result<()> {
    let want = double_factorial_points(2 * c.k as u64);
    if c.pairings != want {
        return Err(fail(
            what,
            format!("edge k={}: {} pairings, (2k-1)!! = {want}", c.k, c.pairings),
        ));
    }
    if let Some(s) = c.orbit_sum {
        if s != want {
            return Err(fail(
                what,
                format!(
                    "edge k={}: orbit-stabiliser sum {s} != (2k-1)!! = {want}",
                    c.k
                ),
            ));
        }
    }
    Ok(())
}

/// Checks one crossing row against the formulas.
pub fn check_crossing(c: &CrossingCert, what: &str) -> Result<()> {
    let (k, m) = (c.k as u64, c.m as u64);
    let want = double_factorial_points(2 * k + 2 * m);
    let sep = double_factorial_points(2 * k) * double_factorial_points(2 * m);
    let name = format!("crossing ({k},{m})");
    if c.pairings != want {
        return Err(fail(
            what,
            format!("{name}: {} pairings, (2k+2m-1)!! = {want}", c.pairings),
        ));
    }
    if c.separated != sep {
        return Err(fail(
            what,
            format!(
                "{name}: {} separated pairings, (2k-1)!!(2m-1)!! = {sep}",
                c.separated
            ),
        ));
    }
    if let Some(g) = c.group_order {
        if g != crossing_group_order(k, m) {
            return Err(fail(
                what,
                format!(
                    "{name}: group order {g}, expected {}",
                    crossing_group_order(k, m)
                ),
            ));
        }
    }
    if let Some(s) = c.orbit_sum {
        if s != want {
            return Err(fail(
                what,
                format!("{name}: orbit-stabiliser sum {s} != {want}"),
            ));
        }
    }
    Ok(())
}

/// Checks one vertex degree against the formulas.
pub fn check_vertex(c: &VertexCert, what: &str) -> Result<()> {
    let n = c.n as u64;
    let want = dtps_per_sphere(n);
    if c.dtps_per_sphere != want {
        return Err(fail(
            what,
            format!(
                "n={n}: {} DTPs per sphere, (n-1)!2^(n-2) = {want}",
                c.dtps_per_sphere
            ),
        ));
    }
    if let Some(&a) = A000109.get((n as usize).wrapping_sub(4)) {
        if c.spheres != a || c.per_sphere.len() as u64 != a {
            return Err(fail(
                what,
                format!(
                    "n={n}: {} sphere types ({} rows), OEIS A000109 says {a}",
                    c.spheres,
                    c.per_sphere.len()
                ),
            ));
        }
    }
    let flags = 4 * (3 * n - 6);
    let mut raw = 0u64;
    for s in &c.per_sphere {
        if s.dtp_orbit_sum != want {
            return Err(fail(
                what,
                format!(
                    "n={n}, sphere {}: DTP orbit sum {} != {want}",
                    s.sphere, s.dtp_orbit_sum
                ),
            ));
        }
        if s.automorphisms == 0 || flags % s.automorphisms != 0 {
            return Err(fail(
                what,
                format!(
                    "n={n}, sphere {}: |Aut| = {} does not divide {flags}",
                    s.sphere, s.automorphisms
                ),
            ));
        }
        // Orbits of a group of order at most 2|Aut| (with the mirror) have at most that size.
        if s.dtp_orbits * 2 * s.automorphisms < want || s.dtp_orbits > want {
            return Err(fail(
                what,
                format!(
                    "n={n}, sphere {}: {} DTP orbits is impossible",
                    s.sphere, s.dtp_orbits
                ),
            ));
        }
        raw += s.raw_configurations;
    }
    if raw != c.raw_configurations {
        return Err(fail(
            what,
            format!(
                "n={n}: per-sphere raw configurations sum to {raw}, total says {}",
                c.raw_configurations
            ),
        ));
    }
    if c.jacobi_free > c.raw_configurations || c.jacobi_free_multi_component > c.jacobi_free {
        return Err(fail(
            what,
            format!("n={n}: Jacobi-free counts exceed the raw count"),
        ));
    }
    if c.regular_ray_violations != 0 {
        return Err(fail(
            what,
            format!(
                "n={n}: {} regular-direction violations",
                c.regular_ray_violations
            ),
        ));
    }
    Ok(())
}

/// The contents of the three files for `cat`.
pub fn render(cat: &Catalogue) -> Vec<(&'static str, String)> {
    let head = |kind: &str, formula: &str, rows: Value| {
        let v = json!({
            "about": "orbit-stabiliser certificates of a reebcat catalogue (THEORY §6); checked by `reebcat catalog verify --certificates`",
            "kind": kind,
            "formula": formula,
            "catalogue_sha256": cat.content_sha256,
            "bounds": cat.bounds,
            "rows": rows,
        });
        let mut s = serde_json::to_string_pretty(&v).expect("certificate JSON serialises");
        s.push('\n');
        s
    };
    let c = &cat.certificates;
    let edges: Vec<Value> = c
        .edges
        .iter()
        .map(|e| {
            let mut v = serde_json::to_value(e).expect("serialises");
            v["expected_pairings"] = json!(double_factorial_points(2 * e.k as u64));
            v
        })
        .collect();
    let crossings: Vec<Value> = c
        .crossings
        .iter()
        .map(|x| {
            let mut v = serde_json::to_value(x).expect("serialises");
            let (k, m) = (x.k as u64, x.m as u64);
            v["expected_pairings"] = json!(double_factorial_points(2 * k + 2 * m));
            v["expected_separated"] =
                json!(double_factorial_points(2 * k) * double_factorial_points(2 * m));
            v["expected_group_order"] = json!(crossing_group_order(k, m));
            v
        })
        .collect();
    let vertices: Vec<Value> = c
        .vertices
        .iter()
        .map(|x| {
            let mut v = serde_json::to_value(x).expect("serialises");
            v["expected_dtps_per_sphere"] = json!(dtps_per_sphere(x.n as u64));
            v["expected_spheres"] = json!(A000109.get((x.n as usize).wrapping_sub(4)));
            v
        })
        .collect();
    let edge_boundary: Vec<Value> = c
        .edge_boundary
        .iter()
        .map(|e| {
            let mut v = serde_json::to_value(e).expect("serialises");
            let k = e.k as u64;
            v["expected_partial_pairings"] = json!(partial_pairings_points(2 * k));
            v["expected_perfect"] = json!(double_factorial_points(2 * k));
            v["expected_group_order"] = json!(4 * k);
            v
        })
        .collect();
    let crossing_boundary: Vec<Value> = c
        .crossing_boundary
        .iter()
        .map(|x| {
            let mut v = serde_json::to_value(x).expect("serialises");
            let (k, m) = (x.k as u64, x.m as u64);
            v["expected_partial_pairings"] = json!(partial_pairings_points(2 * k + 2 * m));
            v["expected_perfect"] = json!(double_factorial_points(2 * k + 2 * m));
            v["expected_separated"] = json!(partial_pairings_points(2 * k)
                .zip(partial_pairings_points(2 * m))
                .map(|(a, b)| a * b - double_factorial_points(2 * k) * double_factorial_points(2 * m)));
            v["expected_group_order"] = json!(crossing_group_order(k, m));
            v
        })
        .collect();
    let mut files = vec![
        ("edges.json", head("edge", "orbit_sum = pairings = (2k-1)!!", Value::Array(edges))),
        (
            "crossings.json",
            head(
                "crossing",
                "orbit_sum = pairings = (2k+2m-1)!!; separated = (2k-1)!!(2m-1)!!; group_order = |D_2k x D_2m| (x2 if k=m)",
                Value::Array(crossings),
            ),
        ),
        (
            "vertices.json",
            head(
                "vertex",
                "per sphere: dtp_orbit_sum = (n-1)! 2^(n-2); spheres = OEIS A000109(n); |Aut| divides 4(3n-6)",
                Value::Array(vertices),
            ),
        ),
    ];
    if cat.bounds.has_boundary_kinds() {
        files.push((
            "edges-boundary.json",
            head(
                "edge_boundary",
                "orbit_sum = partial_pairings = T(2k) = sum_j C(2k,2j)(2j-1)!!; perfect = (2k-1)!!; group_order = 4k; entries' multiplicities sum to partial_pairings - perfect (proofs/boundary.md, Lemmas B1, B4)",
                Value::Array(edge_boundary),
            ),
        ));
        files.push((
            "crossings-boundary.json",
            head(
                "crossing_boundary",
                "orbit_sum = partial_pairings = T(2k+2m); perfect = (2k+2m-1)!!; separated = T(2k)T(2m) - (2k-1)!!(2m-1)!!; group_order = |D_2k x D_2m| (x2 if k=m); entries' multiplicities sum to partial_pairings - perfect - separated (Lemma B6)",
                Value::Array(crossing_boundary),
            ),
        ));
    }
    files
}

/// Writes the three files into `dir`.
pub fn write(cat: &Catalogue, dir: &Path) -> Result<()> {
    for (name, text) in render(cat) {
        crate::io::write_atomic(&dir.join(name), text.as_bytes())?;
    }
    Ok(())
}

/// Checks the files in `dir`: each row against the formulas, then that they hold
/// exactly the certificates of `cat`. Returns the number of rows checked.
pub fn check(cat: &Catalogue, dir: &Path) -> Result<usize> {
    let mut rows = 0;
    for (name, want) in render(cat) {
        let path = dir.join(name);
        let what = path.display().to_string();
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        let v: Value =
            serde_json::from_str(&text).map_err(|e| fail(&what, format!("malformed JSON: {e}")))?;
        let list = v["rows"]
            .as_array()
            .ok_or_else(|| fail(&what, "no rows".into()))?;
        for (i, row) in list.iter().enumerate() {
            let bad = |e: serde_json::Error| fail(&what, format!("row {i}: {e}"));
            match name {
                "edges.json" => {
                    check_edge(&serde_json::from_value(row.clone()).map_err(bad)?, &what)?
                }
                "crossings.json" => {
                    check_crossing(&serde_json::from_value(row.clone()).map_err(bad)?, &what)?
                }
                "edges-boundary.json" => {
                    check_edge_boundary(&serde_json::from_value(row.clone()).map_err(bad)?, &what)?
                }
                "crossings-boundary.json" => {
                    check_crossing_boundary(&serde_json::from_value(row.clone()).map_err(bad)?, &what)?
                }
                _ => check_vertex(&serde_json::from_value(row.clone()).map_err(bad)?, &what)?,
            }
            rows += 1;
        }
        if v["catalogue_sha256"] != json!(cat.content_sha256) {
            return Err(fail(
                &what,
                format!(
                    "written for catalogue {}, not this one ({})",
                    v["catalogue_sha256"], cat.content_sha256
                ),
            ));
        }
        if text != want {
            return Err(fail(
                &what,
                "does not hold exactly this catalogue's certificates (regenerate it)".into(),
            ));
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_by_hand() {
        assert_eq!(double_factorial_points(0), 1);
        assert_eq!(double_factorial_points(6), 15);
        assert_eq!(dtps_per_sphere(4), 24);
        assert_eq!(dtps_per_sphere(8), 322_560);
        assert_eq!(crossing_group_order(2, 3), 96);
        assert_eq!(crossing_group_order(3, 3), 288);
        // proofs/boundary.md's table: T(4) = 10, T(6) = 76, T(16) = 46206736.
        assert_eq!(partial_pairings_points(4), Some(10));
        assert_eq!(partial_pairings_points(6), Some(76));
        assert_eq!(partial_pairings_points(16), Some(46_206_736));
    }
}
