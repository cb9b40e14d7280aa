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
//! fiber ([`super::vertex_boundary::signature`]), memoised per worker thread
//! across link types (the reduced key does not depend on the link); class texts
//! are interned once and tallied by id, so memory is one run's classes plus bounded
//! memos (docs/PERFORMANCE.md, "Boundary vertices"). [`enumerate_part`] runs a
//! part of the link types, for samples and split runs.
//!
//! Certificates: for each disk type the orbit sizes sum to the number of
//! canonical DTPs `(n − 1)!·2^(n−2)` and the orbit count equals Burnside's count
//! from fixed points; the star fibers obey the sector rule and map one to one
//! across regular rays (violations counted, must be 0).

use std::collections::{BTreeMap, HashMap};
use std::sync::Mutex;

use rayon::prelude::*;

use super::fxhash::FxBuild;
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
    /// Distinct reduced star fibers of each link type, summed over the link types
    /// (the memo shared across link types evaluates fewer).
    pub reduced_fibers: u64,
    /// Sector-rule and regular-ray violations (must be 0).
    pub violations: u64,
}

/// Largest degree enumerated.
pub const MAX_N: usize = 8;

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
    enumerate_links(n, disk_links(n, part)?, false)
}

/// The disk types on `n` vertices in `part`, as links.
fn disk_links(n: usize, part: Part) -> Result<Vec<Link>> {
    Ok(all_disks(n)?
        .into_iter()
        .enumerate()
        .filter(|(k, _)| k % part.count == part.index)
        .map(|(_, dt)| {
            let (group, code) = (dt.group(), dt.code().to_string());
            let shape = StarShape::of_disk(&dt.disk);
            let disk = dt.disk;
            Link { star: Box::new(move |d: &Dtp| StarFiber::for_disk_with_shape(&disk, &shape, d)), group, code }
        })
        .collect())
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
///
/// Memory is what one run needs, not the sum over link types: class texts are
/// interned once ([`Interner`]) and tallied by id in one table per worker thread
/// ([`Worker`]), and the memos of a worker are shared by every link type it visits
/// (a reduced fiber's key holds everything its evaluation reads, so it is
/// independent of the link) and emptied between link types once past
/// [`Worker::LIMIT`] — which costs recomputation, never a count.
fn enumerate_links(n: usize, links: Vec<Link>, reaching: bool) -> Result<(Classes, Certificate)> {
    enumerate_links_with_limit(n, links, reaching, Worker::LIMIT)
}

/// [`enumerate_links`] with the memos' bound `limit` (tests empty them between
/// every two link types to check that this changes nothing).
fn enumerate_links_with_limit(n: usize, links: Vec<Link>, reaching: bool, limit: usize) -> Result<(Classes, Certificate)> {
    let per_disk = canonical_count(n).ok_or_else(|| Error::Internal("DTP count overflows".into()))?;
    let interner = Interner::default();
    let workers: Vec<Mutex<Worker>> = (0..rayon::current_num_threads().max(1)).map(|_| Mutex::default()).collect();
    let counts: Vec<Result<LinkCounts>> = links
        .par_iter()
        .enumerate()
        .map(|(k, link)| {
            // One link type runs on one thread from start to end and calls nothing
            // parallel, so the lock is never contended nor held across a steal.
            let slot = rayon::current_thread_index().unwrap_or(0) % workers.len();
            let mut w = workers[slot].lock().map_err(|_| Error::Internal("a worker panicked".into()))?;
            w.trim(limit);
            tally_link(n, k as u32, link, reaching, &mut w, &interner)
        })
        .collect();
    let mut cert = Certificate {
        n: n as u32,
        disks: links.len() as u64,
        dtps_per_disk: per_disk,
        orbits: 0,
        orbits_by_burnside: 0,
        raw_configurations: 0,
        jacobi_free: 0,
        reduced_fibers: 0,
        violations: 0,
    };
    for (c, link) in counts.into_iter().zip(&links) {
        let c = c?;
        if c.orbit_sum != per_disk || c.orbits != c.burnside {
            return Err(Error::Internal(format!(
                "link {}: orbit sum {} (want {per_disk}), {} orbits (Burnside {})",
                link.code, c.orbit_sum, c.orbits, c.burnside
            )));
        }
        cert.orbits += c.orbits;
        cert.orbits_by_burnside += c.burnside;
        cert.raw_configurations = cert.raw_configurations.saturating_add(c.raw);
        cert.jacobi_free += c.jacobi_free;
        cert.reduced_fibers += c.reduced;
        cert.violations += c.violations;
    }
    if cert.violations != 0 {
        return Err(Error::Internal(format!("boundary vertices n={n}: {} sector or regular-ray violations", cert.violations)));
    }
    // Merge the workers' tallies by class id; the example kept is the one of the
    // smallest link type, as a sequential run over the link types would keep.
    let texts = interner.into_texts()?;
    let mut total: Vec<Tallied> = vec![Tallied::default(); texts.len()];
    for w in workers {
        let w = w.into_inner().map_err(|_| Error::Internal("a worker panicked".into()))?;
        for (id, t) in w.tally.into_iter().enumerate() {
            total[id].add(t);
        }
    }
    let mut classes = Classes::new();
    for (text, t) in texts.into_iter().zip(total) {
        let (k, dtp, pairing) = t.example.ok_or_else(|| Error::Internal(format!("class {text}: no example")))?;
        let example = (links[k as usize].code.clone(), dtp.into_vec(), pairing.into_vec());
        classes.insert(text.into_string(), ClassCount { orientable: t.orientable, non_orientable: t.non_orientable, example });
    }
    Ok((classes, cert))
}

/// What one link type contributes to the certificate.
#[derive(Default)]
struct LinkCounts {
    orbits: u64,
    burnside: u64,
    raw: u64,
    jacobi_free: u64,
    /// Distinct reduced fibers among this link type's stars.
    reduced: u64,
    violations: u64,
    orbit_sum: u64,
}

/// Class texts, each stored once, numbered in the order first met.
#[derive(Default)]
struct Interner(Mutex<HashMap<Box<str>, u32>>);

impl Interner {
    fn id(&self, text: String) -> Result<u32> {
        let mut ids = self.0.lock().map_err(|_| Error::Internal("a worker panicked".into()))?;
        let next = u32::try_from(ids.len()).map_err(|_| Error::Internal("more than 2^32 classes".into()))?;
        Ok(*ids.entry(text.into_boxed_str()).or_insert(next))
    }

    /// The texts by id.
    fn into_texts(self) -> Result<Vec<Box<str>>> {
        let ids = self.0.into_inner().map_err(|_| Error::Internal("a worker panicked".into()))?;
        let mut texts = vec![Box::<str>::from(""); ids.len()];
        for (t, id) in ids {
            texts[id as usize] = t;
        }
        Ok(texts)
    }
}

/// A class's weights in one worker, and its example: (link index, DTP slots,
/// pairing on the star's exits), from the first orbit of the smallest link type.
#[derive(Clone, Default)]
struct Tallied {
    orientable: u64,
    non_orientable: u64,
    example: Option<Example>,
}

/// (link index, DTP slots, pairing on the star's exits).
type Example = (u32, Box<[u16]>, Box<[u8]>);

impl Tallied {
    fn add(&mut self, other: Tallied) {
        self.orientable += other.orientable;
        self.non_orientable += other.non_orientable;
        if let Some(e) = other.example {
            if self.example.as_ref().is_none_or(|s| e.0 < s.0) {
                self.example = Some(e);
            }
        }
    }
}

/// What one reduced fiber gives, unweighted: per class (id, orientable pairings,
/// non-orientable pairings) and its first pairing (on the reduced numbering), the
/// pairings laid end to end `e` bytes each.
struct Evaluated {
    classes: Vec<(u32, u64, u64)>,
    first: Vec<u8>,
}

/// One worker thread's memos and tally (see [`enumerate_links`]).
#[derive(Default)]
struct Worker {
    /// A star's key (its fiber code as computed, [`fiber_key`]) → index into
    /// `star_entries`: most DTP orbits repeat a star fiber exactly, and this skips
    /// the reduction for them.
    stars: HashMap<Box<[u8]>, u32, FxBuild>,
    /// Per star: its reduced numbering (`order`) and reduced fiber id.
    star_entries: Vec<(Box<[u8]>, u32)>,
    /// Reduced key → reduced fiber id, indexing `evaluated`.
    fibers: HashMap<Box<[u8]>, u32, FxBuild>,
    evaluated: Vec<Evaluated>,
    /// Class entries held in `evaluated`.
    entries: usize,
    /// Per reduced fiber id: 1 + the last link type that met it (its distinct
    /// reduced fibers are the certificate's count).
    met: Vec<u32>,
    /// A marked graph as computed ([`marked_key`]) → class id.
    canon: HashMap<Box<[u8]>, u32, FxBuild>,
    /// Class id → weights and example.
    tally: Vec<Tallied>,
    /// Class id → position in the evaluation under way (`u32::MAX`: none).
    slot: Vec<u32>,
}

impl Worker {
    /// Entries above which a memo is emptied (between link types, so that reduced
    /// fiber ids stay valid within one), as `enumerate::vertex::KeyCache::LIMIT`.
    const LIMIT: usize = 1 << 21;

    fn trim(&mut self, limit: usize) {
        if self.stars.len() > limit || self.entries > 8 * limit {
            self.stars.clear();
            self.star_entries.clear();
            self.fibers.clear();
            self.evaluated.clear();
            self.met.clear();
            self.entries = 0;
        }
        if self.canon.len() > limit {
            self.canon.clear();
        }
    }
}

/// The key of a star fiber as numbered: [`code_of`] followed by what only disks
/// have (free arcs, components meeting `∂M`), so equal keys mean equal fibers for
/// everything [`signature`] and [`orientable`] read; `None` when a count does not
/// fit a byte.
fn fiber_key(f: &StarFiber, key: &mut Vec<u8>) -> Option<()> {
    code_of(f, key)?;
    for rp in &f.regular {
        key.push(u8::try_from(rp.free_arcs.len()).ok()?);
        for &(a, b) in &rp.free_arcs {
            key.extend([u8::try_from(a).ok()?, u8::try_from(b).ok()?]);
        }
    }
    for jp in &f.jacobi {
        key.extend(jp.on_boundary.iter().map(|&b| u8::from(b)));
    }
    Some(())
}

/// A marked graph as computed, as bytes (equal bytes ⇔ equal graphs), or `None`
/// when a node number does not fit a byte.
fn marked_key(g: &MarkedSignature, key: &mut Vec<u8>) -> Option<()> {
    let byte = |v: u32| u8::try_from(v).ok();
    key.clear();
    key.push(byte(g.graph.jacobi.len() as u32)?);
    for (i, (r, j)) in g.graph.regular.iter().zip(&g.graph.jacobi).enumerate() {
        key.push(byte(r.left.len() as u32)?);
        for (x, (&a, &b)) in r.left.iter().zip(&r.right).enumerate() {
            key.extend([byte(a)?, byte(b)?, u8::from(g.regular_arcs[i][x])]);
        }
        key.extend([j.label, byte(j.nodes)?, byte(j.singular)?]);
        key.extend(g.jacobi_arcs[i].iter().map(|&a| u8::from(a)));
    }
    Some(())
}

/// Every DTP orbit of one link type (index `k`), tallied into `w`.
fn tally_link(n: usize, k: u32, link: &Link, reaching: bool, w: &mut Worker, interner: &Interner) -> Result<LinkCounts> {
    let (fixed, order) = burnside(n, &link.group)?;
    let mut c = LinkCounts { burnside: fixed / order, ..LinkCounts::default() };
    let (mut key, mut reduced_key) = (Vec::new(), Vec::new());
    let mut failure = None;
    let too_large = || Error::Internal(format!("link {}: star too large for the reduced code", link.code));
    for_each_orbit_with_prefix(n, &link.group, &[], |d, size| {
        if failure.is_some() {
            return;
        }
        c.orbits += 1;
        c.orbit_sum += size;
        let sf = (link.star)(d);
        c.violations += u64::from(sf.sector_violations + sf.regular_ray_violations);
        let pairings = partial_matchings_count(sf.n_exits()).unwrap_or(u64::MAX);
        c.raw = c.raw.saturating_add(size.saturating_mul(pairings));
        if sf.jacobi.is_empty() {
            c.jacobi_free += size;
            return;
        }
        if fiber_key(&sf, &mut key).is_none() {
            failure = Some(too_large());
            return;
        }
        let star = match w.stars.get(key.as_slice()) {
            Some(&star) => star,
            None => {
                let Some(red) = reduce(&sf) else {
                    failure = Some(too_large());
                    return;
                };
                if fiber_key(&red.fiber, &mut reduced_key).is_none() {
                    failure = Some(too_large());
                    return;
                }
                let id = match w.fibers.get(reduced_key.as_slice()) {
                    Some(&id) => id,
                    None => match evaluate(&red.fiber, reaching, w, interner) {
                        Ok(ev) => {
                            let id = w.evaluated.len() as u32;
                            w.entries += ev.classes.len();
                            w.evaluated.push(ev);
                            w.met.push(0);
                            w.fibers.insert(reduced_key.as_slice().into(), id);
                            id
                        }
                        Err(e) => {
                            failure = Some(e);
                            return;
                        }
                    },
                };
                w.star_entries.push((red.order.into_boxed_slice(), id));
                let star = (w.star_entries.len() - 1) as u32;
                w.stars.insert(key.as_slice().into(), star);
                star
            }
        };
        let (order, id) = &w.star_entries[star as usize];
        if w.met[*id as usize] != k + 1 {
            w.met[*id as usize] = k + 1;
            c.reduced += 1;
        }
        let ev = &w.evaluated[*id as usize];
        let e = sf.n_exits();
        for (x, &(class, a, b)) in ev.classes.iter().enumerate() {
            let t = &mut w.tally[class as usize];
            t.orientable += a * size;
            t.non_orientable += b * size;
            // Within one link type the first orbit wins (one thread runs it in
            // enumeration order); across link types the smallest index.
            if t.example.as_ref().is_none_or(|s| k < s.0) {
                let first = &ev.first[x * e..(x + 1) * e];
                t.example = Some((k, d.positions().into(), pairing_on_star(order, first).into()));
            }
        }
    });
    match failure {
        Some(e) => Err(e),
        None => Ok(c),
    }
}

/// Every partial pairing of a reduced fiber (those with a point sent to `∂M` when
/// `reaching`), by class id; a class's first pairing is its first in
/// [`for_each_partial_matching`]'s order.
fn evaluate(fiber: &StarFiber, reaching: bool, w: &mut Worker, interner: &Interner) -> Result<Evaluated> {
    let mut ev = Evaluated { classes: Vec::new(), first: Vec::new() };
    let mut key = Vec::new();
    let mut failure = None;
    for_each_partial_matching(fiber.n_exits(), |o| {
        if failure.is_some() || (reaching && (0..o.len()).all(|x| o[x] as usize != x)) {
            return;
        }
        let g = match signature(fiber, o) {
            Ok(Some(g)) => g,
            Ok(None) => return,
            Err(e) => {
                failure = Some(e);
                return;
            }
        };
        let known = match marked_key(&g, &mut key) {
            Some(()) => w.canon.get(key.as_slice()).copied(),
            None => None,
        };
        let class = match known {
            Some(class) => class,
            None => {
                let text = match g.canonical() {
                    Ok(c) => c.to_text(),
                    Err(m) => {
                        failure = Some(Error::Internal(format!("marked graph: {m}")));
                        return;
                    }
                };
                let class = match interner.id(text) {
                    Ok(class) => class,
                    Err(e) => {
                        failure = Some(e);
                        return;
                    }
                };
                if marked_key(&g, &mut key).is_some() {
                    w.canon.insert(key.as_slice().into(), class);
                }
                class
            }
        };
        let class = class as usize;
        if w.slot.len() <= class {
            w.slot.resize(class + 1, u32::MAX);
            w.tally.resize(class + 1, Tallied::default());
        }
        if w.slot[class] == u32::MAX {
            w.slot[class] = ev.classes.len() as u32;
            ev.classes.push((class as u32, 0, 0));
            ev.first.extend_from_slice(o);
        }
        let entry = &mut ev.classes[w.slot[class] as usize];
        if orientable(fiber, o) {
            entry.1 += 1;
        } else {
            entry.2 += 1;
        }
    });
    for &(class, _, _) in &ev.classes {
        w.slot[class as usize] = u32::MAX;
    }
    match failure {
        Some(e) => Err(e),
        None => Ok(ev),
    }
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
            let disks = all_disks(n).unwrap();
            let (plain, raw) = plain_count(n, disks.iter().map(|dt| move |d: &Dtp| StarFiber::for_disk(&dt.disk, d)), false);
            assert_eq!(raw, cert.raw_configurations, "n={n}");
            assert_eq!(weights(&classes), plain, "n={n}");
            // Every example reproduces its class on the star it names.
            check_examples(&classes, |code, d| StarFiber::for_disk(&crate::disk::Disk::from_code(code).unwrap(), d));
        }
    }

    /// The plain count: every link × every canonical DTP × every partial pairing
    /// (those with a point sent to `∂M` when `reaching`), evaluated on the star
    /// itself, tallied by canonical text; and the number of raw configurations.
    fn plain_count<S: Fn(&Dtp) -> StarFiber>(
        n: usize,
        links: impl Iterator<Item = S>,
        reaching: bool,
    ) -> (BTreeMap<String, (u64, u64)>, u64) {
        let mut plain: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        let mut raw = 0u64;
        for star in links {
            for_each_canonical(n, |d| {
                let sf = star(d);
                for_each_partial_matching(sf.n_exits(), |o| {
                    raw += 1;
                    if reaching && (0..o.len()).all(|x| o[x] as usize != x) {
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
        (plain, raw)
    }

    /// The weights of `classes` by text.
    fn weights(classes: &Classes) -> BTreeMap<String, (u64, u64)> {
        classes.iter().map(|(t, c)| (t.clone(), (c.orientable, c.non_orientable))).collect()
    }

    /// Emptying the memos between every two link types, and splitting the link
    /// types into parts, change no class, weight, example or certificate count.
    #[test]
    fn bounded_memos_and_parts_give_the_whole() {
        let n = 6;
        let (whole, cert) = enumerate(n).unwrap();
        let (bounded, bounded_cert) = enumerate_links_with_limit(n, disk_links(n, Part::WHOLE).unwrap(), false, 0).unwrap();
        assert_eq!(bounded, whole);
        assert_eq!(bounded_cert, cert);
        let mut sum: BTreeMap<String, (u64, u64)> = BTreeMap::new();
        let (mut orbits, mut raw, mut reduced, mut links) = (0, 0, 0, 0);
        for index in 0..3 {
            let (classes, c) = enumerate_part(n, Part { index, count: 3 }).unwrap();
            for (t, c) in classes {
                let e = sum.entry(t).or_default();
                e.0 += c.orientable;
                e.1 += c.non_orientable;
            }
            (orbits, raw, reduced, links) = (orbits + c.orbits, raw + c.raw_configurations, reduced + c.reduced_fibers, links + c.disks);
        }
        assert_eq!(sum, weights(&whole));
        assert_eq!((orbits, raw, reduced, links), (cert.orbits, cert.raw_configurations, cert.reduced_fibers, cert.disks));
        assert!(enumerate_part(n, Part { index: 3, count: 3 }).is_err());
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
            let spheres = crate::sphere::generate::all_spheres(n);
            let (plain, raw) = plain_count(n, spheres.iter().map(|s| move |d: &Dtp| StarFiber::new(s, d)), true);
            assert_eq!(raw, cert.raw_configurations, "n={n}");
            assert_eq!(weights(&classes), plain, "n={n}");
            // Every class has an arc: some point goes to ∂M.
            assert!(classes.keys().all(|t| t.contains('*')));
            check_examples(&classes, |code, d| StarFiber::new(&crate::sphere::Sphere::from_code(code).unwrap(), d));
        }
    }
}
