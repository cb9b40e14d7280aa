//! The thesis's *Reeb space data file* (thesis §9.1.1, Figure 9.2), extension `.rsd`.
//!
//! ```text
//! # comment lines start with '#'
//! n_vertices n_tets
//! x y z          (n_vertices domain positions in R^3)
//! f g            (n_vertices range positions in R^2)
//! a b c d        (n_tets tetrahedra, 0-based vertex ids)
//! ```
//!
//! The file is read as a token stream (the thesis's example puts one vertex or
//! tetrahedron per line, but nothing depends on that); errors name the line of the
//! offending token. The range positions become the fields `f` and `g`.
//! Complexity: linear in the file size, plus [`Complex::new`].

use std::fmt::Write as _;
use std::path::Path;

use super::tokens::Tokens;
use super::{build_complex, read_text, write_atomic, MeshData};
use crate::error::{Error, Result};

/// Reads a Reeb space data file.
pub fn read_rsd(path: &Path) -> Result<MeshData> {
    let file = path.display().to_string();
    let text = read_text(path)?;
    parse_rsd(&text, &file)
}

/// Parses Reeb space data text; `file` names it in errors.
pub fn parse_rsd(text: &str, file: &str) -> Result<MeshData> {
    let mut tk = Tokens::new(text, file, true);
    let nv = tk.usize("the vertex count")?;
    let nt = tk.usize("the tetrahedron count")?;
    // Do not trust the header for allocations: every entry takes at least 2 bytes.
    let cap = text.len() / 2;
    let mut positions = Vec::with_capacity(nv.min(cap));
    for v in 0..nv {
        let mut p = [0.0; 3];
        for (k, c) in p.iter_mut().enumerate() {
            *c = tk.finite(&format!(
                "domain coordinate {} of vertex {v}",
                ["x", "y", "z"][k]
            ))?;
        }
        positions.push(p);
    }
    let mut f = Vec::with_capacity(nv.min(cap));
    let mut g = Vec::with_capacity(nv.min(cap));
    for v in 0..nv {
        f.push(tk.finite(&format!("range value f of vertex {v}"))?);
        g.push(tk.finite(&format!("range value g of vertex {v}"))?);
    }
    let mut tets = Vec::with_capacity(nt.min(cap));
    let mut lines = Vec::with_capacity(nt.min(cap));
    for t in 0..nt {
        let mut tet = [0u32; 4];
        let mut line = 0;
        for (k, x) in tet.iter_mut().enumerate() {
            let (v, l) = tk.vertex_id(nv, &format!("vertex {k} of tetrahedron {t}"))?;
            *x = v;
            line = l;
        }
        tets.push(tet);
        lines.push(line);
    }
    if let Some((tok, line)) = tk.next_token() {
        return Err(Error::parse(
            file,
            line,
            format!("unexpected '{tok}' after the {nt} tetrahedra the header promises"),
        ));
    }
    let complex = build_complex(nv, tets, &lines, file)?;
    Ok(MeshData {
        complex,
        positions: Some(positions),
        fields: vec![("f".to_string(), f), ("g".to_string(), g)],
        name: file.to_string(),
    })
}

/// Formats a mesh as Reeb space data with range values `f`, `g` (one per vertex).
/// Without domain positions, every vertex is written at the origin (and a comment says so).
pub fn format_rsd(mesh: &MeshData, f: &[f64], g: &[f64]) -> Result<String> {
    let cx = &mesh.complex;
    let n = cx.n_vertices();
    if f.len() != n || g.len() != n {
        return Err(Error::Input(format!(
            "{}: range values for {} and {} vertices, the mesh has {n}",
            mesh.name,
            f.len(),
            g.len()
        )));
    }
    if let Some(v) = (0..n).find(|&v| !f[v].is_finite() || !g[v].is_finite()) {
        return Err(Error::Input(format!(
            "{}: vertex {v} has a non-finite range value",
            mesh.name
        )));
    }
    let mut s = String::with_capacity(n * 40 + cx.n_tets() * 24);
    let _ = writeln!(
        s,
        "# Reeb space data file (thesis Figure 9.2), written by reebcat: {}",
        mesh.name
    );
    let _ = writeln!(
        s,
        "# The first two integers are the number of vertices and number of tetrahedra."
    );
    let _ = writeln!(s, "{} {}", n, cx.n_tets());
    match &mesh.positions {
        Some(p) => {
            let _ = writeln!(s, "# Domain positions of the vertices in R3.");
            for q in p {
                let _ = writeln!(s, "{} {} {}", q[0], q[1], q[2]);
            }
        }
        None => {
            let _ = writeln!(
                s,
                "# Domain positions of the vertices in R3 (unknown: all at the origin)."
            );
            for _ in 0..n {
                s.push_str("0 0 0\n");
            }
        }
    }
    let _ = writeln!(s, "# Range positions of the vertices in R2.");
    for v in 0..n {
        let _ = writeln!(s, "{} {}", f[v], g[v]);
    }
    let _ = writeln!(s, "# Tetrahedra.");
    for t in cx.tets() {
        let _ = writeln!(s, "{} {} {} {}", t[0], t[1], t[2], t[3]);
    }
    Ok(s)
}

/// Writes a mesh as Reeb space data (atomically); see [`format_rsd`].
pub fn write_rsd(path: &Path, mesh: &MeshData, f: &[f64], g: &[f64]) -> Result<()> {
    write_atomic(path, format_rsd(mesh, f, g)?.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIG_9_2: &str = include_str!("../../fixtures/thesis_fig9_2.rsd");

    #[test]
    fn thesis_example_is_a_cube_with_boundary() {
        let m = parse_rsd(FIG_9_2, "fig.rsd").unwrap();
        assert_eq!(m.complex.n_vertices(), 8);
        assert_eq!(m.complex.n_tets(), 6);
        assert!(!m.complex.is_closed());
        // A cube's surface: 6 squares, two triangles each.
        assert_eq!(m.complex.boundary_triangles().count(), 12);
        assert_eq!(m.field("f").unwrap()[6], 6.5);
        assert_eq!(m.field("g").unwrap()[6], 3.5);
        assert_eq!(m.positions.as_ref().unwrap()[5], [1.0, 0.0, 1.0]);
    }

    #[test]
    fn round_trip() {
        let m = parse_rsd(FIG_9_2, "fig.rsd").unwrap();
        let s = format_rsd(&m, m.field("f").unwrap(), m.field("g").unwrap()).unwrap();
        let m2 = parse_rsd(&s, "again.rsd").unwrap();
        assert_eq!(m2.complex.tets(), m.complex.tets());
        assert_eq!(m2.fields, m.fields);
        assert_eq!(m2.positions, m.positions);
    }

    #[test]
    fn bad_inputs_name_line_and_reason() {
        let base = "2 1\n0 0 0\n1 1 1\n";
        let e = parse_rsd("8 x\n", "a.rsd").unwrap_err();
        assert_eq!(
            e.to_string(),
            "a.rsd:1: expected the tetrahedron count (a non-negative integer), found 'x'"
        );
        // NaN and infinity.
        let text = FIG_9_2.replacen("6.5 3.5", "NaN 3.5", 1);
        let e = parse_rsd(&text, "a.rsd").unwrap_err().to_string();
        assert!(
            e.contains("range value f of vertex 6") && e.contains("NaN"),
            "{e}"
        );
        let line = FIG_9_2.lines().position(|l| l == "6.5 3.5").unwrap() + 1;
        assert!(e.starts_with(&format!("a.rsd:{line}:")), "{e}");
        let text = FIG_9_2.replacen("6.5 3.5", "6.5 inf", 1);
        let e = parse_rsd(&text, "a.rsd").unwrap_err().to_string();
        assert!(e.contains("infinite"), "{e}");
        // Vertex id out of range.
        let text = FIG_9_2.replacen("0 7 4 6", "0 7 4 8", 1);
        let e = parse_rsd(&text, "a.rsd").unwrap_err();
        assert!(
            e.to_string().contains("vertex id 8 out of range 0..8"),
            "{e}"
        );
        assert_eq!(e.exit_code(), 2);
        // Truncated.
        let e = parse_rsd(base, "a.rsd").unwrap_err().to_string();
        assert_eq!(
            e,
            "a.rsd:3: unexpected end of file: expected range value f of vertex 0"
        );
        // Trailing garbage.
        let e = parse_rsd(&format!("{FIG_9_2}\n1 2 3\n"), "a.rsd")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unexpected '1' after the 6 tetrahedra"), "{e}");
        // Non-manifold: the error names the tetrahedron's line.
        let text = FIG_9_2.replacen("0 7 4 6", "0 7 1 3", 1);
        let e = parse_rsd(&text, "a.rsd").unwrap_err().to_string();
        let line = FIG_9_2.lines().position(|l| l == "0 7 4 6").unwrap() + 1;
        assert!(e.starts_with(&format!("a.rsd:{line}:")), "{e}");
    }
}
