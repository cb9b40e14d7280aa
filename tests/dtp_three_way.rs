//! Three-way agreement (THEORY §4.4): the sector rule, exact geometry on realised
//! coordinates with a symbolic walk direction, and the regular-like pattern matcher
//! must give the same active simplices in every region of the walk. Also: Jacobi
//! types and exit signs against exact orient2d.

mod dtp_support;

use dtp_support::{random_dtp, random_sphere, Rng};
use reebcat::dtp::active::{self, ActiveSet, Region};
use reebcat::dtp::realise::{direction, realise};
use reebcat::dtp::Dtp;
use reebcat::jacobi::{edge_types, EdgeType};
use reebcat::pattern::{families, Matcher, Pattern, Reading};
use reebcat::predicates::{cross_sign, orient2d, Point, Sign};
use reebcat::sphere::Sphere;

const C: Point = [0.0, 0.0];

fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1]]
}

/// Sign of `orient2d(x, y, c + eps u)` for infinitesimal `eps > 0`.
fn orient_q(x: Point, y: Point, u: Point) -> Sign {
    let s = orient2d(x, y, C);
    if s != Sign::Zero {
        s
    } else {
        cross_sign(sub(y, x), u)
    }
}

/// Whether `q = c + eps u` lies in the closed triangle `x y z` (non-degenerate).
fn q_in_triangle(x: Point, y: Point, z: Point, u: Point) -> bool {
    if orient2d(x, y, z) == Sign::Zero {
        // A segment: `c` is never on a line through two images, so `q` is off it.
        return false;
    }
    let s = [orient_q(x, y, u), orient_q(y, z, u), orient_q(z, x, u)];
    !(s.contains(&Sign::Positive) && s.contains(&Sign::Negative))
}

/// Geometric answers for one direction.
struct Geo {
    pts: Vec<Point>,
}

impl Geo {
    fn exit(&self, t: [u32; 3]) -> bool {
        let [a, b, d] = t.map(|v| self.pts[v as usize]);
        let s = [orient2d(a, b, C), orient2d(b, d, C), orient2d(d, a, C)];
        assert!(
            !s.contains(&Sign::Zero),
            "c on a line through two link images"
        );
        s[0] == s[1] && s[1] == s[2]
    }
    fn active(&self, s: &Sphere, u: Point) -> ActiveSet {
        let p = |v: u32| self.pts[v as usize];
        let inner_edges = (0..self.pts.len() as u32)
            .filter(|&v| {
                orient_q(C, p(v), u) == Sign::Zero && p(v)[0] * u[0] + p(v)[1] * u[1] > 0.0
            })
            .collect();
        let inner_triangles = s
            .edges()
            .into_iter()
            .filter(|&[a, b]| q_in_triangle(C, p(a), p(b), u))
            .collect();
        let tets = s
            .sorted_triangles()
            .into_iter()
            .filter(|&t| {
                let [a, b, d] = t.map(p);
                let in_hull = q_in_triangle(C, a, b, u)
                    || q_in_triangle(C, b, d, u)
                    || q_in_triangle(C, a, d, u)
                    || q_in_triangle(a, b, d, u);
                assert!(
                    !self.exit(t) || in_hull,
                    "an exit tetrahedron must be active everywhere"
                );
                in_hull && !self.exit(t)
            })
            .collect();
        ActiveSet {
            inner_edges,
            inner_triangles,
            tets,
        }
    }
}

fn check_case(s: &Sphere, d: &Dtp) {
    let n = d.n();
    let geo = Geo { pts: realise(d) };
    let m = Matcher::new(d);
    for &t in s.triangles() {
        let g = geo.exit(t);
        assert_eq!(d.is_exit(t), g, "sector rule exit {t:?} for {d}");
        assert_eq!(families::is_exit(&m, t), g, "pattern exit {t:?} for {d}");
        if g {
            let [a, b, c] = t.map(|v| geo.pts[v as usize]);
            assert_eq!(d.exit_sign(t), orient2d(a, b, c), "exit sign {t:?} for {d}");
        }
    }
    let regions = active::active_per_region(s, d);
    assert_eq!(regions.len(), 2 * n);
    for r in &regions {
        let g = geo.active(s, direction(n, r.dir));
        assert_eq!(
            r.active,
            g,
            "sector rule vs geometry in {:?} for {d} on {:?}",
            r.region,
            s.triangles()
        );
        let p = families::active_in_region(s, &m, r.region);
        assert_eq!(
            p,
            g,
            "patterns vs geometry in {:?} for {d} on {:?}",
            r.region,
            s.triangles()
        );
    }
    // Jacobi types: sides by exact orient2d of (c, F(v_i), F(v_j)).
    let types = edge_types(s, d);
    for i in 0..n as u32 {
        let pi = geo.pts[i as usize];
        let side = |j: u32| orient2d(C, pi, geo.pts[j as usize]);
        let cyc = s.neighbours(i);
        for &j in cyc {
            // Clockwise of r_i within a half-turn is the right side of c -> F(v_i).
            assert_eq!(d.clockwise_of(i, j), side(j) == Sign::Negative);
        }
        let changes = (0..cyc.len())
            .filter(|&k| side(cyc[k]) != side(cyc[(k + 1) % cyc.len()]))
            .count();
        assert_eq!(changes % 2, 0);
        assert_eq!(
            types[i as usize],
            EdgeType::from_half_changes(changes / 2),
            "edge C v{i} for {d}"
        );
    }
}

#[test]
fn three_way_agreement_on_random_spheres_and_dtps() {
    let mut rng = Rng::new(20261212);
    let mut cases = 0;
    for n in 4..=10 {
        for _ in 0..60 {
            let s = random_sphere(n, 4 * n, &mut rng);
            for _ in 0..12 {
                let d = random_dtp(n, &mut rng);
                check_case(&s, &d);
                check_case(&s, &d.canonical());
                cases += 2;
            }
        }
    }
    assert_eq!(cases, 7 * 60 * 24);
}

#[test]
fn three_way_agreement_exhaustive_small() {
    for n in 4..=6 {
        for s in dtp_support::fixture_spheres(n) {
            reebcat::dtp::for_each_canonical(n, |d| check_case(&s, d));
        }
    }
}

// ---- Pinning the match semantics: each alternative reading fails somewhere. ----

/// Counts cases (over random spheres and DTPs) where `alt` disagrees with geometry
/// on the active inner triangles of some sector.
fn sector_disagreements(alt: impl Fn(&Matcher, [u32; 2], u32, u32) -> bool) -> usize {
    let mut rng = Rng::new(7);
    let mut bad = 0;
    for n in 4..=8 {
        for _ in 0..40 {
            let s = random_sphere(n, 3 * n, &mut rng);
            let d = random_dtp(n, &mut rng);
            let m = Matcher::new(&d);
            for r in active::active_per_region(&s, &d) {
                if let Region::Sector { start, end } = r.region {
                    let got: Vec<[u32; 2]> = s
                        .edges()
                        .into_iter()
                        .filter(|&e| alt(&m, e, start, end))
                        .collect();
                    if got != r.active.inner_triangles {
                        bad += 1;
                    }
                }
            }
        }
    }
    bad
}

#[test]
fn sector_family_needs_clockwise_reading_and_coincident_bindings() {
    let pats = families::sector_patterns();
    // Reference (the chosen semantics) agrees everywhere.
    assert_eq!(sector_disagreements(families::inner_triangle_in_sector), 0);
    // Reading in both directions with the same binding gives false positives.
    let both = |m: &Matcher, e: [u32; 2], a: u32, b: u32| {
        pats.iter().any(|p| m.matches(p, &[a, b, e[0], e[1]]))
    };
    assert!(sector_disagreements(both) > 0);
    // The thesis's literal reading, v2 and v3 distinct from v0 and v1, misses the
    // triangles incident to the sector's bounding edges.
    let distinct = |m: &Matcher, e: [u32; 2], a: u32, b: u32| {
        !e.contains(&a)
            && !e.contains(&b)
            && pats
                .iter()
                .any(|p| m.matches_in(p, &[a, b, e[0], e[1]], Reading::Clockwise))
    };
    assert!(sector_disagreements(distinct) > 0);
    // An open half-turn (the antipode of the first symbol excluded) misses `C v0 x`.
    let open = |m: &Matcher, e: [u32; 2], a: u32, b: u32| {
        let d = m.dtp();
        let n = d.n();
        pats.iter().any(|p| {
            let bind = [a, b, e[0], e[1]];
            let last = p.symbols()[3];
            let slot = (d.slot(bind[last.var]) + if last.barred { n } else { 0 }) % (2 * n);
            m.matches_in(p, &bind, Reading::Clockwise) && (slot + 2 * n - d.slot(a)) % (2 * n) < n
        })
    };
    assert!(sector_disagreements(open) > 0);
}

#[test]
fn exit_pattern_needs_all_bindings_or_both_readings() {
    let p: Pattern = "(v0, ~v2, v1)".parse().unwrap();
    let mut rng = Rng::new(11);
    let (mut cyclic_cw_only_wrong, mut total_exit) = (0, 0);
    for n in 4..=8 {
        for _ in 0..60 {
            let s = random_sphere(n, 3 * n, &mut rng);
            let d = random_dtp(n, &mut rng);
            let m = Matcher::new(&d);
            for &[a, b, c] in s.triangles() {
                let truth = d.is_exit([a, b, c]);
                total_exit += truth as usize;
                // Only the three rotations of the sphere's orientation, clockwise only.
                let cw = [[a, b, c], [b, c, a], [c, a, b]]
                    .iter()
                    .any(|bind| m.matches_in(&p, bind, Reading::Clockwise));
                cyclic_cw_only_wrong += (cw != truth) as usize;
                // The three rotations with both readings are already complete.
                let both = [[a, b, c], [b, c, a], [c, a, b]]
                    .iter()
                    .any(|bind| m.matches(&p, bind));
                assert_eq!(both, truth);
            }
        }
    }
    assert!(total_exit > 0);
    assert!(
        cyclic_cw_only_wrong > 0,
        "the clockwise-only reading should miss mirrored exit triangles"
    );
}

#[test]
fn pattern_questions_are_mirror_invariant() {
    let mut rng = Rng::new(5);
    for n in 4..=9 {
        for _ in 0..20 {
            let s = random_sphere(n, 3 * n, &mut rng);
            let d = random_dtp(n, &mut rng);
            let dm = d.mirror();
            let (m, mm) = (Matcher::new(&d), Matcher::new(&dm));
            for e in s.edges() {
                for r in active::regions(&d) {
                    let mirrored = match r.0 {
                        Region::Ray { vertex } => Region::Ray { vertex },
                        Region::Sector { start, end } => Region::Sector {
                            start: end,
                            end: start,
                        },
                    };
                    assert_eq!(
                        families::inner_triangle_active(&m, e, r.0),
                        families::inner_triangle_active(&mm, e, mirrored)
                    );
                }
            }
        }
    }
}

/// The random generator must actually explore: several degree sequences per `n`.
#[test]
fn random_spheres_are_varied() {
    let mut rng = Rng::new(99);
    for n in 7..=10 {
        let mut seqs = std::collections::BTreeSet::new();
        for _ in 0..60 {
            let s = random_sphere(n, 4 * n, &mut rng);
            let mut deg: Vec<usize> = (0..n as u32).map(|v| s.degree(v)).collect();
            deg.sort_unstable();
            seqs.insert(deg);
        }
        assert!(
            seqs.len() >= 5,
            "n = {n}: only {} degree sequences",
            seqs.len()
        );
    }
}

/// Thesis §7.3.4 treats a regular region as having one active set. It is constant only
/// on elementary sectors: some regular region has sectors with different active sets.
#[test]
fn active_sets_vary_inside_a_regular_region() {
    use reebcat::dtp::active::{walk_regions, WalkRegion};
    let mut rng = Rng::new(42);
    let mut varying = 0;
    for n in 5..=8 {
        for _ in 0..30 {
            let s = random_sphere(n, 3 * n, &mut rng);
            let d = random_dtp(n, &mut rng);
            let types = edge_types(&s, &d);
            let per: std::collections::HashMap<Region, ActiveSet> =
                active::active_per_region(&s, &d)
                    .into_iter()
                    .map(|r| (r.region, r.active))
                    .collect();
            for w in walk_regions(&d, &types) {
                if let WalkRegion::Regular { pieces } = w {
                    let sets: std::collections::HashSet<&Vec<[u32; 2]>> = pieces
                        .iter()
                        .filter(|r| matches!(r, Region::Sector { .. }))
                        .map(|r| &per[r].inner_triangles)
                        .collect();
                    varying += (sets.len() > 1) as usize;
                }
            }
        }
    }
    assert!(varying > 0);
}
