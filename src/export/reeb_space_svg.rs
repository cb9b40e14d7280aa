//! The Reeb space in the range as SVG (THEORY §9.3): every sheet over the faces it
//! covers, translucent so that sheets over one face darken it, the Jacobi curves
//! drawn over them by type, and the singular points, each with its simplex and
//! catalogue outcome as a tooltip. Coordinates are the `f64` images (output only).

use std::fmt::Write;

use crate::reeb_space::ReebSpace;

/// The colour of sheet `s`: hues a golden angle apart.
fn colour(s: u32) -> String {
    format!("hsl({:.0},70%,55%)", (f64::from(s) * 137.507_764) % 360.0)
}

/// The stroke of a Jacobi label: definite black, indefinite red, of `∂M` blue.
fn stroke(label: u8) -> &'static str {
    if label >= crate::jacobi::BOUNDARY_LABEL {
        "#1f4fd1"
    } else if label == 0 {
        "#000"
    } else {
        "#c8102e"
    }
}

/// The SVG text, `width` pixels wide.
pub fn reeb_space_svg(rs: &ReebSpace, width: f64) -> String {
    let pic = &rs.range;
    let pts = pic.faces.iter().flat_map(|(p, _)| p.iter()).chain(pic.arcs.iter().flat_map(|(a, b, _, _)| [a, b]));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for p in pts {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    if !x0.is_finite() {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    let span = (x1 - x0).max(y1 - y0).max(f64::MIN_POSITIVE);
    let margin = 20.0;
    let scale = (width - 2.0 * margin) / span;
    let height = (y1 - y0) * scale + 2.0 * margin + 40.0;
    // The range's g axis points up.
    let tx = |p: &[f64; 2]| (margin + (p[0] - x0) * scale, margin + (y1 - p[1]) * scale);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#fff"/>"##);
    let _ = writeln!(s, r#"<g id="sheets" stroke="none" fill-opacity="0.35">"#);
    for (poly, sheets) in &pic.faces {
        let d: Vec<String> = poly.iter().map(|p| tx(p)).map(|(x, y)| format!("{x:.2},{y:.2}")).collect();
        for &sh in sheets {
            let _ = writeln!(s, r#"<polygon points="{}" fill="{}"><title>S{sh}</title></polygon>"#, d.join(" "), colour(sh));
        }
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(s, r#"<g id="jacobi-curves" stroke-width="1.5" stroke-linecap="round">"#);
    for (a, b, label, curve) in &pic.arcs {
        let ((xa, ya), (xb, yb)) = (tx(a), tx(b));
        let _ = writeln!(
            s,
            r#"<line x1="{xa:.2}" y1="{ya:.2}" x2="{xb:.2}" y2="{yb:.2}" stroke="{}"><title>C{curve} J{}</title></line>"#,
            stroke(*label),
            crate::jacobi::label_text(*label)
        );
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(s, r##"<g id="singular-points" fill="#000">"##);
    for (p, at) in rs.points.iter().zip(&pic.points) {
        let (x, y) = tx(at);
        let what = format!("P{}: {} — {}", p.id, p.item.simplex, p.item.outcome.describe()).replace('&', "&amp;").replace('<', "&lt;");
        let _ = writeln!(s, r#"<circle cx="{x:.2}" cy="{y:.2}" r="2.5"><title>{what}</title></circle>"#);
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(
        s,
        r##"<text x="{margin}" y="{:.0}">{} sheets, {} Jacobi curves (black definite, red indefinite, blue of ∂M), {} singular points</text>"##,
        height - 15.0,
        rs.sheets.len(),
        rs.curves.len(),
        rs.points.len()
    );
    s.push_str("</svg>\n");
    s
}
