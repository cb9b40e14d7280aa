//! Writes a small molecule-style tetrahedral mesh with boundary for the
//! catalogue benchmark (scripts/bench-catalog-lookup, docs/PERFORMANCE.md): the
//! Delaunay tetrahedralisation of points scattered round the ten atoms of
//! ethane-1,2-diol (HOCH2–CH2OH), with two fields such data carries — `f` an
//! electron-density-like sum of Gaussians, `g` a Coulomb-like potential of
//! partial charges. A Delaunay mesh of clustered points has vertex degrees far
//! beyond the catalogue's bounds (to 18 and more), so its census asks the
//! catalogue for the classes of every degree.
//!
//! Usage: `cargo run --release --example molecule_mesh -- OUT.vtk [POINTS_PER_ATOM] [SEED]`.
//!
//! The tetrahedra are found by brute force — every quadruple of points, in
//! positive orientation, whose circumsphere holds no other point — with
//! Shewchuk's exact `orient3d` and `insphere` (`robust`), so the result is the
//! Delaunay tetrahedralisation exactly for points in general position (random
//! floats are, almost surely); reebcat validates it (a 3-ball) when it reads it.

use std::path::PathBuf;

use robust::{insphere, orient3d, Coord3D};

/// Ethane-1,2-diol: approximate positions (ångström) and partial charges.
const ATOMS: [([f64; 3], f64); 10] = [
    ([0.00, 0.00, 0.00], -0.05),
    ([1.52, 0.00, 0.00], -0.05),
    ([-0.48, 1.35, 0.05], -0.65),
    ([2.00, -1.35, -0.05], -0.65),
    ([-0.36, -0.52, 0.89], 0.10),
    ([-0.36, -0.52, -0.89], 0.10),
    ([1.88, 0.52, 0.89], 0.10),
    ([1.88, 0.52, -0.89], 0.10),
    ([-1.44, 1.33, 0.05], 0.40),
    ([2.96, -1.33, -0.05], 0.40),
];

/// SplitMix64: a seeded generator with no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A normal deviate (Box–Muller).
    fn normal(&mut self, sigma: f64) -> f64 {
        let (u, v) = (self.next().max(1e-300), self.next());
        sigma * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}

fn c(p: [f64; 3]) -> Coord3D<f64> {
    Coord3D { x: p[0], y: p[1], z: p[2] }
}

/// The Delaunay tetrahedra of `p`, by brute force with exact predicates.
fn delaunay(p: &[[f64; 3]]) -> Vec<[u32; 4]> {
    let n = p.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            for cc in b + 1..n {
                for d in cc + 1..n {
                    let o = orient3d(c(p[a]), c(p[b]), c(p[cc]), c(p[d]));
                    if o == 0.0 {
                        continue;
                    }
                    // `insphere` wants positive orientation: robust's orient3d is
                    // positive when d lies below abc, so swap when it is not.
                    let t = if o > 0.0 { [a, b, cc, d] } else { [b, a, cc, d] };
                    let empty = (0..n).filter(|&e| !t.contains(&e)).all(|e| {
                        insphere(c(p[t[0]]), c(p[t[1]]), c(p[t[2]]), c(p[t[3]]), c(p[e])) < 0.0
                    });
                    if empty {
                        out.push([a as u32, b as u32, cc as u32, d as u32]);
                    }
                }
            }
        }
    }
    out
}

fn main() -> reebcat::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let out = PathBuf::from(args.get(1).ok_or_else(|| reebcat::Error::Input("usage: molecule_mesh OUT.vtk [POINTS_PER_ATOM] [SEED]".into()))?);
    let per_atom: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(4);
    let mut rng = Rng(args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1));
    let mut p: Vec<[f64; 3]> = ATOMS.iter().map(|(a, _)| a.map(|x| x + rng.normal(0.02))).collect();
    for (a, _) in ATOMS {
        for _ in 0..per_atom {
            p.push(a.map(|x| x + rng.normal(0.7)));
        }
    }
    let tets = delaunay(&p);
    let dist = |q: &[f64; 3], a: &[f64; 3]| ((q[0] - a[0]).powi(2) + (q[1] - a[1]).powi(2) + (q[2] - a[2]).powi(2)).sqrt();
    let f: Vec<f64> = p.iter().map(|q| ATOMS.iter().map(|(a, _)| (-dist(q, a).powi(2) / 0.5).exp()).sum()).collect();
    let g: Vec<f64> = p.iter().map(|q| ATOMS.iter().map(|(a, z)| z / dist(q, a).max(0.3)).sum()).collect();
    let complex = reebcat::mesh::Complex::new(p.len(), tets.clone())
        .map_err(|e| reebcat::Error::Input(format!("the Delaunay tetrahedra are no 3-manifold: {e:?}")))?;
    let mesh = reebcat::io::MeshData {
        complex,
        positions: Some(p.clone()),
        fields: vec![("f".into(), f), ("g".into(), g)],
        name: "ethane-1,2-diol style".into(),
    };
    reebcat::io::write_vtk(&out, &mesh)?;
    println!("wrote {}: {} points, {} tetrahedra", out.display(), p.len(), tets.len());
    Ok(())
}
