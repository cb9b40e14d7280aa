//! Vertices of `∂M` (boundary vertices): every local structure of a boundary
//! vertex of degree `n` (proofs/boundary.md, Lemmas B9–B10; THEORY §9.1; thesis
//! §11.3); and, by the same loop over sphere links, every interior vertex whose
//! outer fiber reaches `∂M` ([`enumerate_reaching`]).
//!
//! Disk types on `n` vertices ([`crate::disk::generate`], each once with its
//! automorphism group) × DTP orbits under the group ([`crate::dtp::orbit`]; the
//! mirror of the plane is quotiented by the canonical DTP, under which marked
//! canonical graphs are invariant since it reverses the walk) × every partial
//! pairing of the exit triangles (an exit's outer arc may run into `∂M` elsewhere,
//! Lemma B1). Each star fiber is computed once per orbit
//! ([`StarFiber::for_disk`]), reduced ([`super::reduced`]: renumbering the exits
//! keeps every class), and the partial pairings are evaluated once per reduced
//! fiber ([`super::vertex_boundary::signature`]), memoised per worker thread.
//!
//! Certificates: for each disk type the orbit sizes sum to the number of
//! canonical DTPs `(n − 1)!·2^(n−2)` and the orbit count equals Burnside's count
//! from fixed points; the star fibers obey the sector rule and map one to one
//! across regular rays (violations counted, must be 0).

use std::collections::{BTreeMap, HashMap};

use rayon::prelude::*;

use super::reduced::{code_of, pairing_on_star, reduce};
use super::vertex_boundary::{orientable, signature};
use crate::disk::generate::all_disks;
use crate::dtp::enumerate::canonical_count;
use crate::dtp::orbit::{burnside, for_each_orbit_with_prefix};
use crate::error::{Error, Result};
use crate::dtp::Dtp;
use crate::fiber::star::{StarFiber, StarShape};
use crate::pairing::{for_each_partial_matching, partial_matchings_count};
use crate::signature::MarkedSignature;
pub use crate::sphere::generate::Part;

/// Weights of one class and a raw example giving it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClassCount {
    /// Raw configurations (labelled disk × canonical DTP × partial pairing, summed
    /// over disk types) with an orientable / non-orientable pairing.
    pub orientable: u64,
    pub non_orientable: u64,
    /// The disk's canonical code, the DTP's slots and the partial pairing.
    pub example: (String, Vec<u16>, Vec<u8>),
}

/// Marked classes by canonical text.
pub type Classes = BTreeMap<String, ClassCount>;

/// The counting certificate of one degree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    pub n: u32,
    /// Disk types on `n` vertices.
    pub disks: u64,
    /// `(n − 1)!·2^(n−2)` canonical DTPs per labelled disk.
    pub dtps_per_disk: u64,
    /// DTP orbits in all, and Burnside's count of them.
    pub orbits: u64,
    pub orbits_by_burnside: u64,
    /// Raw configurations `Σ_disk Σ_orbit |orbit| · T(e)`, and the stars (disk ×
    /// DTP, weighted) without a Jacobi direction.
    pub raw_configurations: u64,
    pub jacobi_free: u64,
    /// Distinct reduced star fibers evaluated.
    pub reduced_fibers: u64,
    /// Sector-rule and regular-ray violations (must be 0).
    pub violations: u64,
}

/// Largest degree enumerated.
pub const MAX_N: usize = 8;

/// What one reduced fiber gives: per class text, weights per DTP of the fiber, and
/// the pairing (on the reduced numbering) of its first occurrence.
type Evaluated = Vec<(String, u64, u64, Vec<u8>)>;

/// One link type: how to build its star fiber, its group, its text.
struct Link {
    star: Box<dyn Fn(&Dtp) -> StarFiber + Sync>,
    group: Vec<Vec<u32>>,
    code: String,
}

/// Every marked class of a boundary vertex of degree `n` (`3 ≤ n ≤ MAX_N`).
pub fn enumerate(n: usize) -> Result<(Classes, Certificate)> {
    enumerate_part(n, Part::WHOLE)
}

/// [`enumerate`] restricted to the disk types numbered `part.index (mod
/// part.count)` in [`all_disks`]'s order: the parts are disjoint, and adding their
/// weights and certificates gives the whole (`docs/SPLIT-RUNS.md`).
pub fn enumerate_part(n: usize, part: Part) -> Result<(Classes, Certificate)> {
    if !(3..=MAX_N).contains(&n) {
        return Err(Error::Input(format!("boundary vertices are enumerated for 3 <= n <= {MAX_N}")));
    }
    check_part(part)?;
    let links = all_disks(n)?
        .into_iter()
        .enumerate()
        .filter(|(k, _)| k % part.count == part.index)
        .map(|(_, dt)| {
            let (group, code) = (dt.group(), dt.code().to_string());
            let shape = StarShape::of_disk(&dt.disk);
            let disk = dt.disk;
            Link { star: Box::new(move |d: &Dtp| StarFiber::for_disk_with_shape(&disk, &shape, d)), group, code }
        })
        .collect();
    enumerate_links(n, links, false)
}

/// Largest degree of interior vertices reaching `∂M` enumerated.
pub const MAX_N_REACHING: usize = 8;

/// Every marked class of an interior vertex of degree `n` (`4 ≤ n ≤
/// MAX_N_REACHING`) whose outer fiber reaches `∂M`: sphere types × DTP orbits ×
/// partial pairings with at least one point sent to `∂M` (Lemma B10; the perfect
/// pairings are the closed catalogue's vertices). Examples name the sphere by its
/// canonical code.
pub fn enumerate_reaching(n: usize) -> Result<(Classes, Certificate)> {
    enumerate_reaching_part(n, Part::WHOLE)
}

/// [`enumerate_reaching`] restricted to the sphere types numbered `part.index (mod
/// part.count)`, as [`enumerate_part`].
pub fn enumerate_reaching_part(n: usize, part: Part) -> Result<(Classes, Certificate)> {
    if !(4..=MAX_N_REACHING).contains(&n) {
        return Err(Error::Input(format!("vertices reaching the boundary are enumerated for 4 <= n <= {MAX_N_REACHING}")));
    }
    check_part(part)?;
    let links = crate::sphere::generate::all_spheres(n)
        .into_iter()
        .enumerate()
        .filter(|(k, _)| k % part.count == part.index)
        .map(|(_, s)| {
            let group = s.automorphisms().into_iter().map(|a| a.perm).collect();
            let code = s.canonical_code().to_string();
            let shape = StarShape::new(&s);
            Link { star: Box::new(move |d: &Dtp| StarFiber::with_shape(&s, &shape, d)), group, code }
        })
        .collect();
    enumerate_links(n, links, true)
}

fn check_part(part: Part) -> Result<()> {
    if part.index >= part.count {
        return Err(Error::Input(format!("part {part}: expected I/N with 0 <= I < N")));
    }
    Ok(())
}

/// The loop shared by both: per link type, DTP orbits, one reduced fiber at a
/// time, its partial pairings (only those with a point sent to `∂M` when
/// `reaching`).
fn enumerate_links(n: usize, links: Vec<Link>, reaching: bool) -> Result<(Classes, Certificate)> {
    let disks = links;
    let per_disk = canonical_count(n).ok_or_else(|| Error::Internal("DTP count overflows".into()))?;
    struct Part {
        classes: Classes,
        orbits: u64,
        burnside: u64,
        raw: u64,
        jacobi_free: u64,
        reduced: u64,
        violations: u64,
        orbit_sum: u64,
    }
    let parts: Vec<Result<Part>> = disks
        .par_iter()
        .map(|dt| {
            let group = &dt.group;
            let code = dt.code.clone();
            let (fixed, order) = burnside(n, group)?;
            let mut memo: HashMap<Box<[u8]>, Evaluated> = HashMap::new();
            let mut canon: HashMap<MarkedSignature, String> = HashMap::new();
            let mut p = Part {
                classes: Classes::new(),
                orbits: 0,
                burnside: fixed / order,
                raw: 0,
                jacobi_free: 0,
                reduced: 0,
                violations: 0,
                orbit_sum: 0,
            };
            let mut key = Vec::new();
            let mut failure = None;
            for_each_orbit_with_prefix(n, group, &[], |d, size| {
                p.orbits += 1;
                p.orbit_sum += size;
                let sf = (dt.star)(d);
                p.violations += u64::from(sf.sector_violations + sf.regular_ray_violations);
                let pairings = partial_matchings_count(sf.n_exits()).unwrap_or(u64::MAX);
                p.raw = p.raw.saturating_add(size.saturating_mul(pairings));
                if sf.jacobi.is_empty() {
                    p.jacobi_free += size;
                    return;
                }
                let Some(red) = reduce(&sf) else {
                    failure.get_or_insert(Error::Internal(format!("disk {code}: star too large for the reduced code")));
                    return;
                };
                // The reduced code does not carry what only disks have; append it.
                if code_of(&red.fiber, &mut key).is_none() {
                    failure.get_or_insert(Error::Internal(format!("disk {code}: star too large for the reduced code")));
                    return;
                }
                for rp in &red.fiber.regular {
                    key.push(rp.free_arcs.len() as u8);
                    for &(a, b) in &rp.free_arcs {
                        key.extend([a as u8, b as u8]);
                    }
                }
                for jp in &red.fiber.jacobi {
                    key.extend(jp.on_boundary.iter().map(|&b| u8::from(b)));
                }
                let ev = memo.entry(key.as_slice().into()).or_insert_with(|| {
                    p.reduced += 1;
                    let mut by_text: BTreeMap<String, (u64, u64, Vec<u8>)> = BTreeMap::new();
                    for_each_partial_matching(red.fiber.n_exits(), |o| {
                        if reaching && (0..o.len()).all(|x| o[x] as usize != x) {
                            return;
                        }
                        let g = match signature(&red.fiber, o) {
                            Ok(Some(g)) => g,
                            Ok(None) => return,
                            Err(e) => {
                                failure.get_or_insert(e);
                                return;
                            }
                        };
                        let text = match canon.get(&g) {
                            Some(t) => t.clone(),
                            None => match g.canonical() {
                                Ok(c) => {
                                    let t = c.to_text();
                                    canon.insert(g, t.clone());
                                    t
                                }
                                Err(m) => {
                                    failure.get_or_insert(Error::Internal(format!("disk {code}: marked graph: {m}")));
                                    return;
                                }
                            },
                        };
                        let c = by_text.entry(text).or_insert_with(|| (0, 0, o.to_vec()));
                        if orientable(&red.fiber, o) {
                            c.0 += 1;
                        } else {
                            c.1 += 1;
                        }
                    });
                    by_text.into_iter().map(|(t, (a, b, o))| (t, a, b, o)).collect()
                });
                for (text, a, b, o) in ev.iter() {
                    let c = p.classes.entry(text.clone()).or_insert_with(|| ClassCount {
                        orientable: 0,
                        non_orientable: 0,
                        example: (code.clone(), d.positions().to_vec(), pairing_on_star(&red.order, o)),
                    });
                    c.orientable += a * size;
                    c.non_orientable += b * size;
                }
            });
            if let Some(e) = failure {
                return Err(e);
            }
            if p.orbit_sum != per_disk || p.orbits != p.burnside {
                return Err(Error::Internal(format!(
                    "disk {code}: orbit sum {} (want {per_disk}), {} orbits (Burnside {})",
                    p.orbit_sum, p.orbits, p.burnside
                )));
            }
            Ok(p)
        })
        .collect();
    let mut classes = Classes::new();
    let mut cert = Certificate {
        n: n as u32,
        disks: disks.len() as u64,
        dtps_per_disk: per_disk,
        orbits: 0,
        orbits_by_burnside: 0,
        raw_configurations: 0,
        jacobi_free: 0,
        reduced_fibers: 0,
        violations: 0,
    };
    for p in parts {
        let p = p?;
        cert.orbits += p.orbits;
        cert.orbits_by_burnside += p.burnside;
        cert.raw_configurations = cert.raw_configurations.saturating_add(p.raw);
        cert.jacobi_free += p.jacobi_free;
        cert.reduced_fibers += p.reduced;
        cert.violations += p.violations;
        for (t, c) in p.classes {
            // Disk types are visited in order, so the first example kept is the
            // smallest disk's: deterministic whatever the thread schedule.
            let e = classes.entry(t).or_insert(ClassCount { orientable: 0, non_orientable: 0, example: c.example.clone() });
            e.orientable += c.orientable;
            e.non_orientable += c.non_orientable;
        }
    }
    if cert.violations != 0 {
        return Err(Error::Internal(format!("boundary vertices n={n}: {} sector or regular-ray violations", cert.violations)));
    }
    Ok((classes, cert))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dtp::enumerate::for_each_canonical;

    /// The orbit reduction and the memo by reduced fiber against a plain count:
    /// every disk type × every canonical DTP × every partial pairing, evaluated on
    /// the star itself.
    #[test]
    fn orbits_and_reduced_fibers_give_the_plain_counts() {
        for n in 3..=5 {
            let (classes, cert) = enumerate(n).unwrap();
            let mut plain: BTreeMap<String, (u64, u64)> = BTreeMap::new();
            let mut raw = 0u64;
            for dt in all_disks(n).unwrap() {
                for_each_canonical(n, |d| {
                    let sf = StarFiber::for_disk(&dt.disk, d);
                    for_each_partial_matching(sf.n_exits(), |o| {
                        raw += 1;
                        if let Some(g) = signature(&sf, o).unwrap() {
                            let c = plain.entry(g.canonical().unwrap().to_text()).or_default();
                            if orientable(&sf, o) {
                                c.0 += 1;
                            } else {
                                c.1 += 1;
                            }
                        }
                    });
                });
            }
            assert_eq!(raw, cert.raw_configurations, "n={n}");
            let got: BTreeMap<String, (u64, u64)> =
                classes.iter().map(|(t, c)| (t.clone(), (c.orientable, c.non_orientable))).collect();
            assert_eq!(got, plain, "n={n}");
            // Every example reproduces its class on the star it names.
            check_examples(&classes, |code, d| StarFiber::for_disk(&crate::disk::Disk::from_code(code).unwrap(), d));
        }
    }

    /// Every example of `classes` reproduces its class on the star `star(code, dtp)`.
    fn check_examples(classes: &Classes, star: impl Fn(&str, &crate::dtp::Dtp) -> StarFiber) {
        for (text, c) in classes {
            let d = crate::dtp::Dtp::from_positions(c.example.1.clone()).unwrap();
            let sf = star(&c.example.0, &d);
            let g = signature(&sf, &c.example.2).unwrap().unwrap();
            assert_eq!(&g.canonical().unwrap().to_text(), text);
        }
    }

    #[test]
    fn interior_vertices_reaching_the_boundary_give_the_plain_counts() {
        for n in 4..=6 {
            let (classes, cert) = enumerate_reaching(n).unwrap();
            let mut plain: BTreeMap<String, (u64, u64)> = BTreeMap::new();
            let mut raw = 0u64;
            for s in crate::sphere::generate::all_spheres(n) {
                for_each_canonical(n, |d| {
                    let sf = StarFiber::new(&s, d);
                    for_each_partial_matching(sf.n_exits(), |o| {
                        raw += 1;
                        if (0..o.len()).all(|x| o[x] as usize != x) {
                            return;
                        }
                        if let Some(g) = signature(&sf, o).unwrap() {
                            let c = plain.entry(g.canonical().unwrap().to_text()).or_default();
                            if orientable(&sf, o) {
                                c.0 += 1;
                            } else {
                                c.1 += 1;
                            }
                        }
                    });
                });
            }
            assert_eq!(raw, cert.raw_configurations, "n={n}");
            let got: BTreeMap<String, (u64, u64)> =
                classes.iter().map(|(t, c)| (t.clone(), (c.orientable, c.non_orientable))).collect();
            assert_eq!(got, plain, "n={n}");
            // Every class has an arc: some point goes to ∂M.
            assert!(classes.keys().all(|t| t.contains('*')));
            check_examples(&classes, |code, d| StarFiber::new(&crate::sphere::Sphere::from_code(code).unwrap(), d));
        }
    }
}
