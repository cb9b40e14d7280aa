//! `reebcat jacobi`: the Jacobi set of a bivariate map on a mesh, read geometrically.

use std::path::PathBuf;

use clap::Args;

use super::input::{load, MapSource};
use serde_json::json;

use reebcat::bivariate::crossing::crossings;
use reebcat::bivariate::fiber::BivariateMesh;
use reebcat::bivariate::jacobi::JacobiSet;
use reebcat::bivariate::neighbourhood::{regular_counts, vertex_jacobi_type, vertex_neighbourhood};
use reebcat::bivariate::outer::crossing_outer;
use reebcat::{Error, Result};


/// Arguments of `reebcat jacobi`.
#[derive(Args, Debug)]
pub struct JacobiArgs {
    /// The mesh file (.tet, .rsd, .vtk or .vtu).
    pub mesh: PathBuf,
    #[command(flatten)]
    pub map: MapSource,
    /// Also compute, for every singular vertex, the signature graph from walk
    /// fibers, and for every crossing whether its fiber is one component.
    #[arg(long)]
    pub signatures: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

fn type_name(k: u32) -> String {
    match k {
        0 => "definite".into(),
        1 => "regular".into(),
        k => format!("indefinite-{k}"),
    }
}

/// Runs `reebcat jacobi`.
pub fn run(args: JacobiArgs) -> Result<()> {
    let (data, map) = load(&args.mesh, &args.map)?;
    let cx = &data.complex;
    let mesh = BivariateMesh::new(cx, &map)?;
    let js = JacobiSet::new(&mesh);
    let jac = js.jacobi_edges();
    let cr = crossings(&mesh, &jac);
    let mut vertices = Vec::new();
    for v in 0..cx.n_vertices() as u32 {
        if cx.is_boundary_vertex(v) {
            continue;
        }
        if let Some(t) = vertex_jacobi_type(&mesh, v)? {
            let counts = if args.signatures {
                let nb = vertex_neighbourhood(&mesh, v)?.ok_or_else(|| {
                    Error::Internal(format!("vertex {v} has a Jacobi type but no neighbourhood"))
                })?;
                Some((
                    regular_counts(&nb.signature),
                    nb.signature
                        .jacobi
                        .iter()
                        .map(|j| j.nodes)
                        .collect::<Vec<_>>(),
                    nb.signature.to_text(),
                ))
            } else {
                None
            };
            vertices.push((v, cx.vertex_degree(v), t, counts));
        }
    }
    let mut crossing_rows = Vec::new();
    if args.signatures {
        for c in &cr {
            crossing_rows.push(crossing_outer(&mesh, c)?.center_components);
        }
    }
    let shared = cr.iter().filter(|c| c.shared_tet.is_some()).count();
    if args.json {
        let edges: Vec<_> = js
            .counts()
            .iter()
            .map(|&(k, n)| json!({"type": k, "name": type_name(k), "count": n}))
            .collect();
        let verts: Vec<_> = vertices
            .iter()
            .map(|(v, deg, t, counts)| {
                let mut o = json!({"vertex": v, "degree": deg, "jacobi_type": t});
                if let Some((r, j, text)) = counts {
                    o["regular_region_nodes"] = json!(r);
                    o["jacobi_region_nodes"] = json!(j);
                    o["signature"] = json!(text);
                }
                o
            })
            .collect();
        let crosses: Vec<_> = cr
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let [a, b] = cx.edges()[c.e1 as usize];
                let [p, q] = cx.edges()[c.e2 as usize];
                let mut o = json!({"e1": [a, b], "e2": [p, q], "types": [js.k(c.e1), js.k(c.e2)], "shared_tet": c.shared_tet});
                if let Some(n) = crossing_rows.get(i) {
                    o["center_components"] = json!(n);
                }
                o
            })
            .collect();
        let out = json!({
            "mesh": data.name,
            "vertices": cx.n_vertices(),
            "tets": cx.n_tets(),
            "orientable": cx.is_orientable(),
            "closed": cx.is_closed(),
            "edge_types": edges,
            "boundary_edges": js.n_boundary(),
            "jacobi_edges": jac.len(),
            "crossings": crosses,
            "singular_vertices": verts,
        });
        outln!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| Error::Internal(e.to_string()))?
        );
        return Ok(());
    }
    outln!(
        "mesh {}: {} vertices, {} tetrahedra, {}, {}",
        data.name,
        cx.n_vertices(),
        cx.n_tets(),
        if cx.is_orientable() {
            "orientable"
        } else {
            "non-orientable"
        },
        if cx.is_closed() {
            "closed"
        } else {
            "with boundary"
        }
    );
    outln!("edges by type:");
    for (k, n) in js.counts() {
        outln!("  {:<14} (k = {k}): {n}", type_name(k));
    }
    if js.n_boundary() > 0 {
        outln!("  boundary (unclassified): {}", js.n_boundary());
    }
    outln!("jacobi edges: {}", jac.len());
    out!(
        "crossings of jacobi edge images: {} ({shared} of opposite edges of one tetrahedron)",
        cr.len()
    );
    if args.signatures {
        let one = crossing_rows.iter().filter(|&&n| n == 1).count();
        out!(", {one} with a connected fiber over the crossing");
    }
    outln!();
    outln!("singular vertices: {}", vertices.len());
    for (v, deg, t, counts) in &vertices {
        let ts: Vec<String> = t.iter().map(|k| k.to_string()).collect();
        out!(
            "  vertex {v:>6}  degree {deg:>3}  jacobi type ({})",
            ts.join(",")
        );
        if let Some((_, _, text)) = counts {
            out!("  walk signature {text}");
        }
        outln!();
    }
    Ok(())
}
