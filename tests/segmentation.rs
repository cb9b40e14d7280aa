//! The domain segmentation (THEORY §9.3, "Domain segmentation";
//! `reeb_space::segmentation`), checked three independent ways on random meshes,
//! closed and with boundary (`verify::nth_mesh`, `verify::nth_boundary_mesh`):
//!
//! * against the definition's own list of every sheet's tetrahedra (the union of
//!   the fiber components over every face of the all-edges arrangement), which
//!   shares nothing with the fiber surfaces, cells and unions of the
//!   segmentation: a tetrahedron holds a piece of sheet `s` iff the definition
//!   lists it for `s`;
//! * between the two methods: the traversal's segmentation is the definition's,
//!   piece for piece, under a one-to-one correspondence of their sheets;
//! * by exact volume: the sheets' volumes sum to the mesh's (the vertices are at
//!   random positions; labels do not depend on them, volumes do).

use std::collections::{BTreeMap, BTreeSet};

use num_traits::Zero;
use reebcat::bivariate::exact::Rational;
use reebcat::classify::classify;
use reebcat::map::BivariateMap;
use reebcat::mesh::Complex;
use reebcat::reeb_space::segmentation::{tet_volume, Segmentation, TetLabel};
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::reeb_space::arrangement::Arrangement;
use reebcat::reeb_space::sheets::{face_fibers, glue};
use reebcat::reeb_space::{reeb_space_with, Method, Options, ReebSpace};

/// Pseudo-random positions in the unit cube (a 64-bit LCG; the segmentation's
/// labels do not depend on positions, only its volumes and solids).
fn positions(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut x = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    let mut next = || {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| [next(), next(), next()]).collect()
}

/// Per sheet, the tetrahedra holding a piece of it.
fn tets_per_sheet(seg: &Segmentation, n_sheets: usize) -> Vec<BTreeSet<u32>> {
    let mut out = vec![BTreeSet::new(); n_sheets];
    for (t, l) in seg.tets.iter().enumerate() {
        if let TetLabel::Sheet(s) = l {
            out[*s as usize].insert(t as u32);
        }
    }
    for p in &seg.pieces {
        out[p.sheet.unwrap() as usize].insert(p.tet);
    }
    out
}

/// Per tetrahedron, its pieces as (polygon text, sheet), sorted; a whole one as one piece.
fn pieces_by_tet(seg: &Segmentation) -> BTreeMap<u32, Vec<(String, u32)>> {
    let mut out: BTreeMap<u32, Vec<(String, u32)>> = BTreeMap::new();
    for (t, l) in seg.tets.iter().enumerate() {
        if let TetLabel::Sheet(s) = l {
            out.entry(t as u32).or_default().push(("whole".into(), *s));
        }
    }
    for p in &seg.pieces {
        let mut pts: Vec<String> = p.polygon.iter().map(|q| format!("{},{}", q[0], q[1])).collect();
        pts.sort();
        out.entry(p.tet).or_default().push((pts.join(" "), p.sheet.unwrap()));
    }
    for v in out.values_mut() {
        v.sort();
    }
    out
}

/// Checks one mesh; returns (pieces, sheets compared, whether some piece was
/// unnamed: allowed on maps with ties only).
fn check(name: &str, cx: &Complex, map: &BivariateMap, seed: u64) -> (usize, usize, bool) {
    let census = classify(cx, map, None).unwrap_or_else(|e| panic!("{name}: classify: {e}"));
    let pos = positions(cx.n_vertices(), seed);
    let opts = Options { segmentation: Some(&pos) };
    let run = |m: Method| -> ReebSpace { reeb_space_with(cx, map, &census, m, &opts).unwrap_or_else(|e| panic!("{name}: {}: {e}", m.name())) };
    let (def, tr) = (run(Method::Definition), run(Method::Traverse));
    let (ds, ts) = (def.segmentation.as_ref().unwrap(), tr.segmentation.as_ref().unwrap());

    // Exact volumes: the sheets' regions fill the mesh.
    let total: Rational = (0..cx.n_tets()).map(|t| tet_volume(&pos, cx.tets()[t])).fold(Rational::zero(), |a, b| a + b);
    for (what, seg) in [("definition", ds), ("traverse", ts)] {
        let sum = seg.volume.iter().fold(&seg.flat_volume + &seg.unnamed_volume, |a, b| a + b);
        assert_eq!(sum, total, "{name}: {what}: the sheets' volumes do not add up to the mesh's");
        assert!(seg.pieces.iter().all(|p| p.volume > Rational::zero()), "{name}: {what}: a piece without volume");
    }
    if ds.unnamed + ts.unnamed > 0 {
        assert!(!reebcat::map::genericity_report(cx, map).is_generic(), "{name}: unnamed pieces on a generic map");
        return (0, 0, true);
    }

    // Against the definition: the tetrahedra its fiber components pass through
    // over the faces of positive area of the all-edges arrangement (a face of
    // zero area, from ties broken symbolically, holds no piece of positive
    // volume), per sheet (the definition's sheet ids are those of `glue`).
    let mesh = BivariateMesh::new(cx, map).unwrap();
    let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
    let arr = Arrangement::new(&mesh, &all).unwrap();
    let fibers = face_fibers(&mesh, &arr).unwrap();
    let glued = glue(&mesh, &arr, &fibers).unwrap();
    assert_eq!(glued.n_sheets, def.sheets.len(), "{name}: sheets");
    let mut want = vec![BTreeSet::new(); glued.n_sheets];
    for f in 0..arr.n_faces() as u32 {
        if arr.face_area(mesh.exact(), f) <= Rational::zero() {
            continue;
        }
        for (c, comp) in fibers[f as usize].iter().enumerate() {
            want[glued.of(f, c) as usize].extend(comp.tets.iter().copied());
        }
    }
    let listed = tets_per_sheet(ds, def.sheets.len());
    assert_eq!(listed, want, "{name}: the segmentation's tetrahedra per sheet differ from the definition's");
    let compared = want.iter().filter(|w| !w.is_empty()).count();

    // Traverse = definition, piece for piece, sheets corresponding one to one.
    let (a, b) = (pieces_by_tet(ts), pieces_by_tet(ds));
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>(), "{name}: not the same tetrahedra");
    let mut to_def: BTreeMap<u32, u32> = BTreeMap::new();
    let mut from_def: BTreeMap<u32, u32> = BTreeMap::new();
    for (t, pa) in &a {
        let pb = &b[t];
        assert_eq!(pa.len(), pb.len(), "{name}: tetrahedron {t}: pieces");
        let geom = |v: &Vec<(String, u32)>| v.iter().map(|(g, _)| g.clone()).collect::<BTreeSet<_>>();
        assert_eq!(geom(pa), geom(pb), "{name}: tetrahedron {t}: the pieces differ");
        for (g, s) in pa {
            let d = pb.iter().find(|(h, _)| h == g).unwrap().1;
            assert_eq!(*to_def.entry(*s).or_insert(d), d, "{name}: traverse sheet {s} in two definition sheets");
            assert_eq!(*from_def.entry(d).or_insert(*s), *s, "{name}: definition sheet {d} in two traverse sheets");
        }
    }
    (ds.pieces.len(), compared, false)
}

#[test]
fn the_segmentation_is_the_definitions_on_random_meshes() {
    let (mut meshes, mut bounded, mut pieces, mut sheets, mut unnamed) = (0, 0, 0, 0, 0);
    for i in 0..360u64 {
        let (name, cx, map) = if i % 2 == 0 {
            reebcat::verify::nth_mesh(47, i / 2).unwrap()
        } else {
            reebcat::verify::nth_boundary_mesh(47, i / 2).unwrap()
        };
        if cx.n_edges() > 60 {
            continue;
        }
        let (p, s, u) = check(&name, &cx, &map, i);
        pieces += p;
        sheets += s;
        unnamed += usize::from(u);
        meshes += 1;
        bounded += usize::from(!cx.is_closed());
    }
    assert!(meshes >= 55 && bounded >= 20, "{meshes} meshes ({bounded} with boundary)");
    assert!(unnamed * 20 <= meshes, "{unnamed} of {meshes} meshes with unnamed pieces");
    eprintln!("{meshes} meshes ({bounded} with boundary), {pieces} pieces, {sheets} sheets compared, {unnamed} with unnamed pieces (ties)");
    assert!(pieces > 500 && sheets > 500, "{pieces} pieces, {sheets} sheets compared");
}

mod cli_support;

/// Simplifying by the domain volume: every simplified sheet's volume is the sum of
/// the input sheets it became or absorbed, the relabelled segmentation is the
/// input's with every label mapped so, and the volumes still fill the mesh.
#[test]
fn the_volume_measure_and_the_relabelled_segmentation() {
    use reebcat::reeb_space::simplify::{simplify, Goal};
    let cat = reebcat::catalog::lookup::Index::load(&cli_support::published_with_index()).unwrap();
    let (mut steps, mut meshes) = (0, 0);
    for i in 0..120u64 {
        let (name, cx, map) = reebcat::verify::nth_boundary_mesh(53, i).unwrap();
        if cx.n_edges() > 80 {
            continue;
        }
        let census = classify(&cx, &map, Some(&cat)).unwrap();
        let pos = positions(cx.n_vertices(), i);
        let rs = reeb_space_with(&cx, &map, &census, Method::Traverse, &Options { segmentation: Some(&pos) }).unwrap();
        let seg = rs.segmentation.as_ref().unwrap();
        let mut vols: Vec<Rational> = rs.sheets.iter().map(|s| s.volume.clone().unwrap()).collect();
        vols.sort();
        let goal = Goal::parse(&format!("volume:{}", vols[vols.len() / 2])).unwrap();
        let out = simplify(&rs, &cat, &goal).unwrap_or_else(|e| panic!("{name}: {e}"));
        let to = |s: u32| out.map.sheet_of[s as usize].or(out.map.absorbed_by[s as usize]);
        let mut want = vec![Rational::zero(); out.reeb.sheets.len()];
        for (s, sh) in rs.sheets.iter().enumerate() {
            if let Some(x) = to(s as u32) {
                want[x as usize] += sh.volume.as_ref().unwrap();
            }
        }
        let got: Vec<Rational> = out.reeb.sheets.iter().map(|s| s.volume.clone().unwrap()).collect();
        assert_eq!(got, want, "{name}: the simplified sheets' volumes");
        let relabelled = out.reeb.segmentation.as_ref().unwrap();
        for (t, (a, b)) in seg.tets.iter().zip(&relabelled.tets).enumerate() {
            let mapped = match a {
                TetLabel::Sheet(s) => to(*s).map_or(TetLabel::Removed, TetLabel::Sheet),
                other => *other,
            };
            assert_eq!(mapped, *b, "{name}: tetrahedron {t}");
        }
        for (p, q) in seg.pieces.iter().zip(&relabelled.pieces) {
            assert_eq!(p.sheet.and_then(to), q.sheet, "{name}: a piece of tetrahedron {}", p.tet);
        }
        // Each removed sheet's measure was below the goal.
        for st in &out.steps {
            assert!(goal.wants(&st.measure, usize::MAX), "{name}: removed a sheet of volume {}", st.measure);
        }
        steps += out.steps.len();
        meshes += 1;
    }
    assert!(meshes >= 20 && steps >= 20, "{meshes} meshes, {steps} removals");
    eprintln!("{meshes} meshes, {steps} removals by volume");
}
