//! The enumeration engine: every local Reeb space neighbourhood up to given
//! degrees (thesis §8.2; THEORY §2–§6).
//!
//! * [`edge`]: edges of type `k` (pair swap, dihedral orbits of outer pairings).
//! * [`edge_boundary`]: edges of type `k` whose outer fiber reaches `∂M`
//!   (partial pairings, marked signatures; proofs/boundary.md).
//! * [`boundary_edge`]: edges lying in `∂M` whose link path changes side `j ≠ 1`
//!   times (proofs/boundary.md, Lemmas B7–B8).
//! * [`boundary_vertex`]: vertices of `∂M` — disk types × DTP orbits × partial
//!   pairings (proofs/boundary.md, Lemmas B9–B10).
//! * [`crossing`]: crossings of two Jacobi edges.
//! * [`crossing_boundary`]: crossings whose outer fiber reaches `∂M`.
//! * [`vertex`]: vertex stars — sphere types × DTP orbits × outer pairings.
//! * [`vertex_boundary`]: vertex stars meeting `∂M` (partial pairings, disk links;
//!   proofs/boundary.md, Lemmas B9–B10).
//! * [`run`] drives all three (in parallel with rayon, optionally one part of a
//!   split run) and returns their tallies with counting certificates, which
//!   [`crate::catalog::build`] turns into a sealed catalogue.

pub mod boundary_edge;
pub mod boundary_vertex;
pub mod crossing;
pub mod crossing_boundary;
pub mod cycle_dfs;
pub mod edge;
pub mod edge_boundary;
pub mod edge_classes;
pub mod fxhash;
pub mod reduced;
pub mod shortcut;
pub mod tally;
pub mod vertex;
pub mod vertex_boundary;

use std::collections::BTreeMap;

use rayon::prelude::*;

pub use tally::{ClassCount, Example, Tally};

/// Counts of one marked class of a boundary kind, with its least representative.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MarkedCount {
    pub orientable: u64,
    pub non_orientable: u64,
    pub example: MarkedExample,
}

/// A representative of a marked class: the partial pairing (a partner array, a
/// point sent to `∂M` its own partner) and, for the vertex kinds, the link (its
/// canonical code: a sphere's, or a disk's for a vertex of `∂M`) and the DTP
/// (half word); empty for the edge and crossing kinds. Ordered by link, DTP, then
/// pairing, so the least example of a class is well defined.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct MarkedExample {
    pub link: String,
    pub dtp: String,
    pub pairing: Vec<u8>,
}

impl MarkedCount {
    /// The counts of an edge or crossing class (no link, no DTP).
    pub fn of_pairing(c: edge_boundary::ClassCount) -> MarkedCount {
        MarkedCount {
            orientable: c.orientable,
            non_orientable: c.non_orientable,
            example: MarkedExample { pairing: c.example, ..MarkedExample::default() },
        }
    }

    /// The counts of a vertex class of [`boundary_vertex`] (its example names the
    /// link by canonical code and the DTP by its slots).
    pub fn of_vertex(c: boundary_vertex::ClassCount) -> Result<MarkedCount> {
        let (link, slots, pairing) = c.example;
        let dtp = crate::dtp::Dtp::from_positions(slots)?.to_string();
        Ok(MarkedCount { orientable: c.orientable, non_orientable: c.non_orientable, example: MarkedExample { link, dtp, pairing } })
    }
}
/// The marked classes of one boundary site, by canonical marked signature text
/// (proofs/boundary.md, Decided (a)).
pub type MarkedTally = BTreeMap<String, MarkedCount>;

use crate::catalog::{
    BoundaryCrossingCert, BoundaryEdgeCert, BoundaryVertexCert, Bounds, Certificates, CrossingBoundaryCert, CrossingCert,
    EdgeBoundaryCert, EdgeCert, Kind, SphereCert, VertexCert,
};
use crate::error::{Error, Result};
use crate::fiber::star::{StarFiber, StarShape};
use crate::pairing::matchings_count;
use crate::sphere::Sphere;

/// What to enumerate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Config {
    pub bounds: Bounds,
    /// `(i, n)`: run only part `i` of `n` (1-based), for split runs.
    pub part: Option<(u32, u32)>,
    /// Run even when the estimated cost is huge.
    pub force: bool,
    /// How vertex stars are evaluated.
    pub method: Method,
}

/// How the outer pairings of vertex stars are evaluated. Both give the same
/// classes, multiplicities and certificates (tests/enumerate_reduced.rs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// Once per reduced star fiber ([`reduced`]), shared by the DTP orbits that
    /// have it.
    #[default]
    Reduced,
    /// Once per DTP orbit: the reference the reduced method is tested against.
    Reference,
}

/// Parses `I/N` with `1 <= I <= N`.
pub fn parse_part(s: &str) -> Result<(u32, u32)> {
    let bad = || Error::Input(format!("bad part '{s}': expected I/N with 1 <= I <= N"));
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let (i, n): (u32, u32) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if i == 0 || n == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}

/// Vertex work items split the DTPs of one sphere by the slots of `v1, v2`
/// (public for `catalog::partition`, which recomputes what each part owns).
pub const PREFIX_LEN: usize = 2;

/// Work items, numbered globally so that parts can take every `n`-th one.
#[derive(Clone, Debug)]
enum Item {
    Edge(usize),
    Crossing(usize, usize),
    /// Vertex degree, sphere index, DTP prefix index (a slice of the DTPs).
    Vertex(usize, usize, usize),
    /// An edge type with partial outer pairings (`edge_boundary`).
    EdgeBoundary(usize),
    /// A crossing type pair with partial outer pairings (`crossing_boundary`).
    CrossingBoundary(usize, usize),
    /// An edge of `∂M` with `j` side changes (`boundary_edge`).
    BoundaryEdge(usize),
    /// A crossing with an edge of `∂M` (`boundary_crossing`).
    BoundaryCrossing(crossing_boundary::CrossingEdge, crossing_boundary::CrossingEdge),
    /// Interior vertices of degree `n` reaching `∂M` (`vertex_boundary`), one item
    /// per degree (the enumeration is parallel inside).
    VertexBoundary(usize),
    /// Vertices of `∂M` of degree `n` (`boundary_vertex`).
    BoundaryVertex(usize),
}

/// The boundary edge types and crossing type pairs of `b`, in work-item order
/// (after every closed item, so the closed items keep their numbers and parts).
pub fn boundary_items(b: &Bounds) -> (Vec<usize>, Vec<(usize, usize)>) {
    let edges = (2..=b.edge_boundary_type as usize).collect();
    let mut crossings = Vec::new();
    for k in 2..=b.crossing_boundary_points as usize / 4 {
        for m in k..=(b.crossing_boundary_points as usize / 2).saturating_sub(k) {
            crossings.push((k, m));
        }
    }
    (edges, crossings)
}

/// The types `j` of edges of `∂M` within `b`: `0` and `2..=boundary_edge_sides`
/// (`j = 1` is regular, Lemma B7).
pub fn boundary_edge_items(b: &Bounds) -> Vec<usize> {
    if b.boundary_edge_sides == 0 {
        return Vec::new();
    }
    std::iter::once(0).chain(2..=b.boundary_edge_sides as usize).collect()
}

/// The crossings with an edge of `∂M` within `b`
/// ([`crossing_boundary::boundary_crossing_types`]).
pub fn boundary_crossing_items(b: &Bounds) -> Vec<(crossing_boundary::CrossingEdge, crossing_boundary::CrossingEdge)> {
    crossing_boundary::boundary_crossing_types(b.boundary_crossing_points as usize)
}

/// The site key `(a, b)` of a crossing of `e1`, `e2`: their Jacobi labels, least first.
pub fn boundary_crossing_key(e1: &crossing_boundary::CrossingEdge, e2: &crossing_boundary::CrossingEdge) -> (u32, u32) {
    let (a, b) = (u32::from(e1.label()), u32::from(e2.label()));
    (a.min(b), a.max(b))
}

/// Progress reporting: called with (items done, items total).
pub type Progress<'a> = &'a (dyn Fn(u64, u64) + Sync);

/// Estimated raw configurations of vertex degree `n` (measured for `n <= 9`,
/// extrapolated by the last ratio beyond): the basis of the cost refusal.
pub fn estimated_vertex_configurations(n: u32) -> f64 {
    const MEASURED: [f64; 6] = [12.0 + 12.0, 228.0, 6864.0, 3.0e5, 2.3e7, 2.7e9];
    if n < 4 {
        return 0.0;
    }
    let i = (n - 4) as usize;
    if i < MEASURED.len() {
        MEASURED[i]
    } else {
        MEASURED[5] * 120f64.powi(i as i32 - 5)
    }
}

/// A rough running time estimate in seconds on this 2-core class of machine,
/// from the raw configurations and measured throughput; used to refuse runs
/// that would take hours unless `--force`.
pub fn estimated_seconds(b: &Bounds) -> f64 {
    let vertex: f64 = (4..=b.vertex_degree).map(estimated_vertex_configurations).sum::<f64>() / 5.0e6;
    let edge = matchings_count(2 * (b.edge_degree as usize / 2)) as f64 / 1.0e8;
    // Partial pairings: T(16) = 4.6·10⁷ took 6.7 s (proofs/boundary.md).
    let partial = |q: usize| crate::pairing::partial_matchings_count(q).map_or(f64::INFINITY, |t| t as f64 / 7.0e6);
    let boundary = partial(2 * b.edge_boundary_type as usize) + partial(b.crossing_boundary_points as usize & !1);
    let k = b.crossing_type as usize;
    let crossing = if k >= 2 { matchings_count(4 * k) as f64 / 3.0e7 } else { 0.0 };
    // The simplices of ∂M and the vertices reaching it, from the times of
    // proofs/boundary.md's tables (vertex_boundary n = 8: 235 s, boundary_vertex
    // n = 7: 20 s), extrapolated by the ratios between their last two degrees.
    let edges_of_boundary = partial(b.boundary_edge_sides as usize);
    let crossings_of_boundary: f64 = boundary_crossing_items(b).iter().map(|(e1, e2)| partial(e1.exits() + e2.exits())).sum();
    let grow = |n: u32, at: u32, secs: f64, ratio: f64| if n == 0 { 0.0 } else { secs * ratio.powi(n as i32 - at as i32) };
    let vertex_kinds = grow(b.vertex_boundary_degree, 8, 235.0, 400.0) + grow(b.boundary_vertex_degree, 7, 20.0, 60.0);
    vertex + edge + crossing + boundary + edges_of_boundary + crossings_of_boundary + vertex_kinds
}

/// Largest bounds accepted at all (beyond them the counts overflow the encodings).
pub const MAX_VERTEX_DEGREE: u32 = 12;
/// Largest edge degree accepted.
pub const MAX_EDGE_DEGREE: u32 = 26;
/// Largest crossing type accepted.
pub const MAX_CROSSING_TYPE: u32 = 7;

/// Which tally an entry belongs to: `(kind, a, b)` = edge `(k, 0)`, crossing
/// `(k, m)`, vertex `(n, 0)`.
pub type GroupKey = (Kind, u32, u32);

/// What a run found: the classes per group with their counts, and the
/// certificates.
#[derive(Clone, Debug)]
pub struct Enumeration {
    pub bounds: Bounds,
    /// `"I/N"` for one part of a split run.
    pub part: Option<String>,
    pub tallies: BTreeMap<GroupKey, Tally>,
    /// The boundary kinds' marked classes.
    pub marked: BTreeMap<GroupKey, MarkedTally>,
    pub certificates: Certificates,
}

/// Runs the enumeration.
///
/// Output is independent of the number of threads: tallies are merged by
/// canonical signature and examples are chosen by a total order.
pub fn run(cfg: &Config, progress: Progress) -> Result<Enumeration> {
    let b = cfg.bounds;
    if b.vertex_degree > MAX_VERTEX_DEGREE
        || b.edge_degree > MAX_EDGE_DEGREE
        || b.crossing_type > MAX_CROSSING_TYPE
        || b.edge_boundary_type as usize > edge_boundary::MAX_K
        || b.crossing_boundary_points as usize > crossing_boundary::MAX_POINTS
        || b.boundary_edge_sides as usize > boundary_edge::MAX_ENUMERATED
        || b.boundary_crossing_points as usize > crossing_boundary::MAX_POINTS
        || b.vertex_boundary_degree as usize > boundary_vertex::MAX_N_REACHING
        || b.boundary_vertex_degree as usize > boundary_vertex::MAX_N
    {
        return Err(Error::Input(format!(
            "bounds beyond what reebcat supports (vertex degree <= {MAX_VERTEX_DEGREE}, edge degree <= {MAX_EDGE_DEGREE}, crossing type <= {MAX_CROSSING_TYPE}, edge boundary type <= {}, crossing boundary points <= {}, boundary edge sides <= {}, boundary crossing points <= {}, vertex boundary degree <= {}, boundary vertex degree <= {})",
            edge_boundary::MAX_K,
            crossing_boundary::MAX_POINTS,
            boundary_edge::MAX_ENUMERATED,
            crossing_boundary::MAX_POINTS,
            boundary_vertex::MAX_N_REACHING,
            boundary_vertex::MAX_N,
        )));
    }
    let est = estimated_seconds(&b);
    if est > 3600.0 && !cfg.force {
        return Err(Error::Input(format!(
            "estimated cost is about {:.1e} s ({:.1} h) on 2 cores; split it with --part I/N or pass --force",
            est,
            est / 3600.0
        )));
    }
    let (part_i, part_n) = cfg.part.unwrap_or((1, 1));
    let mine = |idx: usize| idx % part_n as usize == (part_i - 1) as usize;

    // Vertex inputs: sphere types with their automorphism groups. DTP orbits are
    // streamed per prefix of the DTP word, so memory does not grow with them.
    type WithGroup = (Sphere, Vec<Vec<u32>>);
    let mut spheres: BTreeMap<usize, Vec<WithGroup>> = BTreeMap::new();
    let mut prefixes: BTreeMap<usize, Vec<Vec<u16>>> = BTreeMap::new();
    for n in 4..=b.vertex_degree as usize {
        let list = crate::sphere::generate::all_spheres(n);
        let with_groups: Vec<_> = list
            .into_iter()
            .map(|s| {
                // Triangles in sorted order, so that exit-triangle indices in the
                // representatives refer to the sorted triangle list printed as `domain`.
                let s = Sphere::from_triangles(n, &s.sorted_triangles()).expect("a re-listed sphere is a sphere");
                let group: Vec<Vec<u32>> = s.automorphisms().into_iter().map(|a| a.perm).collect();
                (s, group)
            })
            .collect();
        spheres.insert(n, with_groups);
        prefixes.insert(n, crate::dtp::enumerate::prefixes(n, PREFIX_LEN.min(n - 2)));
    }
    let mut items = Vec::new();
    for k in std::iter::once(0).chain(2..=b.edge_degree as usize / 2) {
        items.push(Item::Edge(k));
    }
    for k in 2..=b.crossing_type as usize {
        for m in k..=b.crossing_type as usize {
            items.push(Item::Crossing(k, m));
        }
    }
    for (&n, list) in &spheres {
        for si in 0..list.len() {
            for pi in 0..prefixes[&n].len() {
                items.push(Item::Vertex(n, si, pi));
            }
        }
    }
    let (boundary_edges, boundary_crossings) = boundary_items(&b);
    items.extend(boundary_edges.into_iter().map(Item::EdgeBoundary));
    items.extend(boundary_crossings.into_iter().map(|(k, m)| Item::CrossingBoundary(k, m)));
    // The kinds of ∂M and the vertices reaching it, after every earlier item, so
    // those keep their numbers and parts.
    items.extend(boundary_edge_items(&b).into_iter().map(Item::BoundaryEdge));
    items.extend(boundary_crossing_items(&b).into_iter().map(|(e1, e2)| Item::BoundaryCrossing(e1, e2)));
    items.extend((4..=b.vertex_boundary_degree as usize).map(Item::VertexBoundary));
    items.extend((3..=b.boundary_vertex_degree as usize).map(Item::BoundaryVertex));
    let shapes: BTreeMap<usize, Vec<StarShape>> =
        spheres.iter().map(|(&n, l)| (n, l.iter().map(|(s, _)| StarShape::new(s)).collect())).collect();
    let sphere_texts: BTreeMap<usize, Vec<String>> =
        spheres.iter().map(|(&n, l)| (n, l.iter().map(|(s, _)| sphere_text(s)).collect())).collect();
    let mine_items: Vec<&Item> = items.iter().enumerate().filter(|(i, _)| mine(*i)).map(|(_, it)| it).collect();
    let done = std::sync::atomic::AtomicU64::new(0);

    // Each item adds to its group's tally and yields a certificate fragment.
    // Threads fold into their own tallies (bounded memory), merged at the end.
    enum Frag {
        Edge(EdgeCert),
        Crossing(CrossingCert),
        Vertex { n: usize, si: usize, orbits: u64, weight: u64, raw: u64, free: u64, multi: u64, viol: u64 },
        EdgeBoundary(EdgeBoundaryCert, MarkedTally),
        CrossingBoundary(CrossingBoundaryCert, MarkedTally),
        BoundaryEdge(BoundaryEdgeCert, MarkedTally),
        BoundaryCrossing(BoundaryCrossingCert, MarkedTally),
        VertexBoundary(BoundaryVertexCert, MarkedTally),
        BoundaryVertex(BoundaryVertexCert, MarkedTally),
    }
    type Acc = (BTreeMap<GroupKey, Tally>, Vec<Frag>);
    // One memo per worker thread for the whole run: rayon folds into a fresh
    // accumulator for every split of the work (17 of them for a 1/256 part of degree
    // 9 on two threads), and a memo per accumulator recomputed the same canonical forms
    // and star fibers for each. A thread only ever locks its own memo.
    let caches: Vec<std::sync::Mutex<vertex::KeyCache>> =
        (0..rayon::current_num_threads()).map(|_| Default::default()).collect();
    let process = |acc: &mut Acc, item: &Item| -> Result<()> {
        let (tallies, frags) = acc;
        let mut cache = caches[rayon::current_thread_index().unwrap_or(0) % caches.len()]
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let cache = &mut *cache;
        match *item {
            Item::Edge(k) => {
                let c = edge::tally_edges(k, tallies.entry((Kind::Edge, k as u32, 0)).or_default())?;
                frags.push(Frag::Edge(EdgeCert {
                    k: k as u32,
                    pairings: c.pairings,
                    dihedral_orbits: c.orbits.map(|o| o.0),
                    orbit_sum: c.orbits.map(|o| o.1),
                }));
            }
            Item::Crossing(k, m) => {
                let t = tallies.entry((Kind::Crossing, k as u32, m as u32)).or_default();
                let c = crossing::tally_crossings(k, m, t)?;
                frags.push(Frag::Crossing(CrossingCert {
                    k: k as u32,
                    m: m as u32,
                    pairings: c.pairings,
                    separated: c.separated,
                    group_order: c.orbits.map(|o| o.0),
                    orbits: c.orbits.map(|o| o.1),
                    orbit_sum: c.orbits.map(|o| o.2),
                }));
            }
            Item::EdgeBoundary(k) => {
                let (classes, c) = edge_boundary::enumerate(k)?;
                let mut t = MarkedTally::new();
                for count in classes.into_values() {
                    let e = edge_boundary::evaluate(k, &count.example)?;
                    let text = edge_boundary::signature(k as u8, &e)
                        .canonical()
                        .map_err(|e| Error::Internal(format!("edge_boundary k={k}: {e}")))?
                        .to_text();
                    add_marked(&mut t, text, MarkedCount::of_pairing(count));
                }
                frags.push(Frag::EdgeBoundary(
                    EdgeBoundaryCert {
                        k: c.k,
                        partial_pairings: c.partial_pairings,
                        perfect: c.perfect,
                        group_order: c.group_order,
                        orbits: c.orbits,
                        orbit_sum: c.orbit_sum,
                    },
                    t,
                ));
            }
            Item::CrossingBoundary(k, m) => {
                let (classes, c) = crossing_boundary::enumerate(k, m)?;
                frags.push(Frag::CrossingBoundary(
                    CrossingBoundaryCert {
                        k: c.k,
                        m: c.m,
                        partial_pairings: c.partial_pairings,
                        perfect: c.perfect,
                        separated: c.separated,
                        group_order: c.group_order,
                        orbits: c.orbits,
                        orbit_sum: c.orbit_sum,
                    },
                    classes.into_iter().map(|(t, c)| (t, MarkedCount::of_pairing(c))).collect(),
                ));
            }
            Item::BoundaryEdge(j) => {
                let (classes, c) = boundary_edge::enumerate(j)?;
                let t = classes
                    .into_iter()
                    .map(|(text, (orientable, non_orientable, example))| {
                        (text, MarkedCount::of_pairing(edge_boundary::ClassCount { orientable, non_orientable, example }))
                    })
                    .collect();
                frags.push(Frag::BoundaryEdge(
                    BoundaryEdgeCert {
                        j: c.j,
                        partial_pairings: c.partial_pairings,
                        group_order: c.group_order,
                        orbits: c.orbits,
                        orbit_sum: c.orbit_sum,
                    },
                    t,
                ));
            }
            Item::BoundaryCrossing(e1, e2) => {
                let (classes, c) = crossing_boundary::enumerate_edges(e1, e2)?;
                let (a, b) = boundary_crossing_key(&e1, &e2);
                frags.push(Frag::BoundaryCrossing(
                    BoundaryCrossingCert {
                        a,
                        b,
                        points: (e1.exits() + e2.exits()) as u32,
                        partial_pairings: c.partial_pairings,
                        separated: c.separated,
                        group_order: c.group_order,
                        orbits: c.orbits,
                        orbit_sum: c.orbit_sum,
                    },
                    classes.into_iter().map(|(t, c)| (t, MarkedCount::of_pairing(c))).collect(),
                ));
            }
            Item::VertexBoundary(n) | Item::BoundaryVertex(n) => {
                let reaching = matches!(item, Item::VertexBoundary(_));
                let (classes, c) =
                    if reaching { boundary_vertex::enumerate_reaching(n)? } else { boundary_vertex::enumerate(n)? };
                let t = classes
                    .into_iter()
                    .map(|(text, c)| Ok((text, MarkedCount::of_vertex(c)?)))
                    .collect::<Result<MarkedTally>>()?;
                let cert = BoundaryVertexCert {
                    n: c.n,
                    links: c.disks,
                    dtps_per_link: c.dtps_per_disk,
                    orbits: c.orbits,
                    orbits_by_burnside: c.orbits_by_burnside,
                    raw_configurations: c.raw_configurations,
                    jacobi_free: c.jacobi_free,
                    reduced_fibers: c.reduced_fibers,
                    violations: c.violations,
                };
                frags.push(if reaching { Frag::VertexBoundary(cert, t) } else { Frag::BoundaryVertex(cert, t) });
            }
            Item::Vertex(n, si, pi) => {
                let (sphere, group) = &spheres[&n][si];
                let shape = &shapes[&n][si];
                let mut reg = vertex::RegularVertexStats::default();
                let t = tallies.entry((Kind::Vertex, n as u32, 0)).or_default();
                let c = match cfg.method {
                    Method::Reduced => vertex::tally_slice_reduced(
                        sphere,
                        shape,
                        group,
                        &prefixes[&n][pi],
                        &sphere_texts[&n][si],
                        t,
                        &mut reg,
                        cache,
                    ),
                    Method::Reference => {
                        let mut c = vertex::SliceCounts::default();
                        crate::dtp::orbit::for_each_orbit_with_prefix(n, group, &prefixes[&n][pi], |rep, size| {
                            let sf = StarFiber::with_shape(sphere, shape, rep);
                            vertex::tally_star(&sf, size, &sphere_texts[&n][si], &rep.to_string(), t, &mut reg, cache);
                            c.orbits += 1;
                            c.weight += size;
                            c.raw += size * matchings_count(sf.n_exits());
                            c.violations += (sf.regular_ray_violations + sf.sector_violations) as u64;
                        });
                        c
                    }
                };
                if c.coder_mismatches > 0 {
                    return Err(Error::Internal(format!(
                        "vertex degree {n}: {} star fibers coded differently from the plain computation",
                        c.coder_mismatches
                    )));
                }
                let (orbits, weight, raw, viol) = (c.orbits, c.weight, c.raw, c.violations);
                frags.push(Frag::Vertex {
                    n,
                    si,
                    orbits,
                    weight,
                    raw,
                    free: reg.configurations,
                    multi: reg.multi_component,
                    viol,
                });
            }
        }
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(d, mine_items.len() as u64);
        Ok(())
    };
    let folded: Result<(BTreeMap<GroupKey, Tally>, Vec<Frag>)> = mine_items
        .par_iter()
        .try_fold(
            || (BTreeMap::new(), Vec::new()),
            |mut acc, item| {
                process(&mut acc, item)?;
                Ok(acc)
            },
        )
        .try_reduce(
            || (BTreeMap::new(), Vec::new()),
            |(mut ta, mut fa), (tb, fb)| {
                for (k, t) in tb {
                    ta.entry(k).or_default().merge(t);
                }
                fa.extend(fb);
                Ok((ta, fa))
            },
        );
    let (tallies, frags) = folded?;

    let mut certs = Certificates::default();
    let mut marked: BTreeMap<GroupKey, MarkedTally> = BTreeMap::new();
    let mut vcerts: BTreeMap<usize, VertexCert> = BTreeMap::new();
    for (&n, list) in &spheres {
        vcerts.insert(
            n,
            VertexCert {
                n: n as u32,
                spheres: list.len() as u64,
                dtps_per_sphere: crate::dtp::enumerate::canonical_count(n).unwrap_or(0),
                per_sphere: list
                    .iter()
                    .map(|(s, group)| SphereCert {
                        sphere: sphere_text(s),
                        automorphisms: group.len() as u64,
                        dtp_orbits: 0,
                        dtp_orbit_sum: 0,
                        raw_configurations: 0,
                    })
                    .collect(),
                raw_configurations: 0,
                jacobi_free: 0,
                jacobi_free_multi_component: 0,
                regular_ray_violations: 0,
            },
        );
    }
    for frag in frags {
        match frag {
            Frag::Edge(c) => certs.edges.push(c),
            Frag::Crossing(c) => certs.crossings.push(c),
            Frag::EdgeBoundary(c, t) => {
                marked.insert((Kind::EdgeBoundary, c.k, 0), t);
                certs.edge_boundary.push(c);
            }
            Frag::CrossingBoundary(c, t) => {
                marked.insert((Kind::CrossingBoundary, c.k, c.m), t);
                certs.crossing_boundary.push(c);
            }
            Frag::BoundaryEdge(c, t) => {
                marked.insert((Kind::BoundaryEdge, c.j, 0), t);
                certs.boundary_edge.push(c);
            }
            Frag::BoundaryCrossing(c, t) => {
                marked.insert((Kind::BoundaryCrossing, c.a, c.b), t);
                certs.boundary_crossing.push(c);
            }
            Frag::VertexBoundary(c, t) => {
                marked.insert((Kind::VertexBoundary, c.n, 0), t);
                certs.vertex_boundary.push(c);
            }
            Frag::BoundaryVertex(c, t) => {
                marked.insert((Kind::BoundaryVertex, c.n, 0), t);
                certs.boundary_vertex.push(c);
            }
            Frag::Vertex { n, si, orbits, weight, raw, free, multi, viol } => {
                let vc = vcerts.get_mut(&n).expect("degree present");
                let sc = &mut vc.per_sphere[si];
                sc.dtp_orbits += orbits;
                sc.dtp_orbit_sum += weight;
                sc.raw_configurations += raw;
                vc.raw_configurations += raw;
                vc.jacobi_free += free;
                vc.jacobi_free_multi_component += multi;
                vc.regular_ray_violations += viol;
            }
        }
    }
    for vc in vcerts.values_mut() {
        vc.per_sphere.sort_by(|a, b| a.sphere.cmp(&b.sphere));
    }
    certs.edges.sort_by_key(|c| c.k);
    certs.crossings.sort_by_key(|c| (c.k, c.m));
    certs.edge_boundary.sort_by_key(|c| c.k);
    certs.crossing_boundary.sort_by_key(|c| (c.k, c.m));
    sort_boundary_certificates(&mut certs);
    certs.vertices = vcerts.into_values().collect();
    if cfg.part.is_none() {
        check_certificates(&certs)?;
    }
    let part = cfg.part.map(|(i, n)| format!("{i}/{n}"));
    Ok(Enumeration { bounds: b, part, tallies, marked, certificates: certs })
}

/// Sorts the certificate rows of the kinds of `∂M` and of the vertices reaching it
/// by their keys (as the entries are sorted).
pub fn sort_boundary_certificates(c: &mut Certificates) {
    c.boundary_edge.sort_by_key(|x| x.j);
    c.boundary_crossing.sort_by_key(|x| (x.a, x.b));
    c.vertex_boundary.sort_by_key(|x| x.n);
    c.boundary_vertex.sort_by_key(|x| x.n);
}

/// Adds one class's counts to a marked tally, keeping the least example.
pub fn add_marked(t: &mut MarkedTally, text: String, c: MarkedCount) {
    match t.get_mut(&text) {
        Some(x) => {
            x.orientable += c.orientable;
            x.non_orientable += c.non_orientable;
            x.example = x.example.clone().min(c.example);
        }
        None => {
            t.insert(text, c);
        }
    }
}

/// A sphere as its sorted triangles `a b c;d e f;…` (the fixtures' format).
pub fn sphere_text(s: &Sphere) -> String {
    s.sorted_triangles().iter().map(|t| format!("{} {} {}", t[0], t[1], t[2])).collect::<Vec<_>>().join(";")
}

/// Checks the orbit–stabiliser sums of a complete run (THEORY §6).
pub fn check_certificates(c: &Certificates) -> Result<()> {
    for e in &c.edges {
        let want = matchings_count(2 * e.k as usize);
        if e.pairings != want || e.orbit_sum.is_some_and(|s| s != want) {
            return Err(Error::Internal(format!("edge k={}: pairing certificate fails", e.k)));
        }
    }
    // Boundary kinds: orbit sums against T(2k), T(2k + 2m), the perfect pairings'
    // weight against (2k − 1)!!, (2k + 2m − 1)!! (proofs/boundary.md, Lemmas B4, B6).
    for e in &c.edge_boundary {
        let q = 2 * e.k as usize;
        let t = crate::pairing::partial_matchings_count(q);
        if t != Some(e.partial_pairings) || e.orbit_sum != e.partial_pairings || e.perfect != matchings_count(q) {
            return Err(Error::Internal(format!("edge_boundary k={}: partial pairing certificate fails", e.k)));
        }
    }
    for x in &c.crossing_boundary {
        let q = 2 * (x.k + x.m) as usize;
        let t = crate::pairing::partial_matchings_count(q);
        if t != Some(x.partial_pairings) || x.orbit_sum != x.partial_pairings || x.perfect != matchings_count(q) {
            return Err(Error::Internal(format!(
                "crossing_boundary ({},{}): partial pairing certificate fails",
                x.k, x.m
            )));
        }
    }
    // Edges of ∂M and crossings with them: orbit sums against T(j), T(points)
    // (Lemmas B7, B11).
    for e in &c.boundary_edge {
        let t = crate::pairing::partial_matchings_count(e.j as usize);
        if t != Some(e.partial_pairings) || e.orbit_sum != e.partial_pairings {
            return Err(Error::Internal(format!("boundary_edge j={}: partial pairing certificate fails", e.j)));
        }
    }
    for x in &c.boundary_crossing {
        let t = crate::pairing::partial_matchings_count(x.points as usize);
        if t != Some(x.partial_pairings) || x.orbit_sum != x.partial_pairings || x.separated > x.partial_pairings {
            return Err(Error::Internal(format!(
                "boundary_crossing ({},{}): partial pairing certificate fails",
                crate::jacobi::label_text(x.a as u8),
                crate::jacobi::label_text(x.b as u8)
            )));
        }
    }
    // Vertex kinds meeting ∂M: DTP orbits equal Burnside's count, no violations.
    for (what, rows) in [("vertex_boundary", &c.vertex_boundary), ("boundary_vertex", &c.boundary_vertex)] {
        for v in rows {
            if v.orbits != v.orbits_by_burnside || v.violations != 0 {
                return Err(Error::Internal(format!(
                    "{what} n={}: {} DTP orbits, Burnside {}, {} violations",
                    v.n, v.orbits, v.orbits_by_burnside, v.violations
                )));
            }
        }
    }
    for x in &c.crossings {
        let want = matchings_count(2 * (x.k + x.m) as usize);
        if x.pairings != want || x.orbit_sum.is_some_and(|s| s != want) {
            return Err(Error::Internal(format!("crossing ({},{}): pairing certificate fails", x.k, x.m)));
        }
    }
    for v in &c.vertices {
        for s in &v.per_sphere {
            if s.dtp_orbit_sum != v.dtps_per_sphere {
                return Err(Error::Internal(format!(
                    "n={}: DTP orbit sum {} != {} for sphere {}",
                    v.n, s.dtp_orbit_sum, v.dtps_per_sphere, s.sphere
                )));
            }
        }
        if v.regular_ray_violations != 0 {
            return Err(Error::Internal(format!("n={}: {} regular-direction violations", v.n, v.regular_ray_violations)));
        }
    }
    Ok(())
}
