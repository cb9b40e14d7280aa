//! Times the Reeb-graph oracle (`bivariate::reeb_oracle`) against the walk-fiber
//! survey on the meshes of a `reebcat verify` run (figures in docs/PERFORMANCE.md).
//!
//! Usage: `cargo run --release --example bench_reeb_oracle -- [SEED] [COUNT]`.

use std::time::Instant;

use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::neighbourhood::survey;
use reebcat::bivariate::reeb_oracle::{reeb_signature, Centre, Outcome};

fn main() -> reebcat::Result<()> {
    let mut args = std::env::args().skip(1);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(5);
    let count: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(6);
    let (mut t_survey, mut t_reeb, mut ok, mut not_checkable) = (0.0, 0.0, 0, 0);
    for i in 0..count {
        let (_, cx, map) = reebcat::verify::nth_mesh(seed, i)?;
        let mesh = BivariateMesh::new(&cx, &map)?;
        let t = Instant::now();
        let sv = survey(&mesh)?;
        t_survey += t.elapsed().as_secs_f64();
        let mut centres: Vec<Centre> = sv
            .vertices
            .iter()
            .map(|v| Centre::Vertex(v.outer.center))
            .collect();
        centres.extend(sv.edges.iter().map(|e| Centre::Edge(e.outer.ty.edge)));
        centres.extend(
            sv.crossings
                .iter()
                .map(|c| Centre::Crossing(c.outer.edges[0].edge, c.outer.edges[1].edge)),
        );
        let t = Instant::now();
        for c in &centres {
            match reeb_signature(&mesh, c)? {
                Outcome::Signature(_) => ok += 1,
                Outcome::NotCheckable(_) => not_checkable += 1,
            }
        }
        t_reeb += t.elapsed().as_secs_f64();
    }
    println!(
        "{count} meshes (seed {seed}): walk-fiber survey {t_survey:.2} s; Reeb-graph oracle {t_reeb:.2} s \
         ({ok} signatures, {not_checkable} not checkable)"
    );
    Ok(())
}
