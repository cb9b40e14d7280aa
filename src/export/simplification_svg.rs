//! The simplification hierarchy as a plot (THEORY §9.4): sheets left against the
//! threshold, the persistence-diagram-like summary users pick a threshold from.
//!
//! A threshold `τ` removes every step whose running maximum of measures is below
//! `τ` (a sheet blocked at first may be removed after a larger one, when the
//! larger one's removal frees it), so the curve is the staircase of
//! `(max_{j ≤ i} m_j, sheets left after step i)`. The threshold axis is
//! logarithmic; coordinates are `f64` (output only).

use std::fmt::Write;

use num_traits::ToPrimitive;

use crate::reeb_space::simplify::Simplification;

/// The SVG text, `width` pixels wide; `input_sheets` is the count before step one.
pub fn hierarchy_svg(s: &Simplification, input_sheets: usize, width: f64) -> String {
    let height = width * 0.6;
    let (left, right, top, bottom) = (70.0, 20.0, 30.0, 50.0);
    let mut stairs: Vec<(f64, usize)> = Vec::with_capacity(s.steps.len());
    let mut run = f64::NEG_INFINITY;
    for t in &s.steps {
        let m = t.measure.to_f64().unwrap_or(f64::NAN);
        if m > 0.0 && m.is_finite() {
            run = run.max(m.log10());
        }
        if run.is_finite() {
            stairs.push((run, t.sheets_left));
        }
    }
    let (x0, x1) = match (stairs.first(), stairs.last()) {
        (Some(a), Some(b)) if b.0 > a.0 => (a.0.floor(), b.0.ceil()),
        (Some(a), _) => (a.0.floor() - 1.0, a.0.floor() + 1.0),
        _ => (0.0, 1.0),
    };
    let y1 = input_sheets.max(1) as f64;
    let px = |x: f64| left + (x - x0) / (x1 - x0) * (width - left - right);
    let py = |y: f64| top + (1.0 - y / y1) * (height - top - bottom);
    let mut out = String::new();
    let _ = writeln!(out, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="12">"#);
    let _ = writeln!(out, r#"<title>sheets left against the {} threshold ({})</title>"#, s.goal.measure().name(), s.goal.describe());
    let _ = writeln!(out, r##"<rect width="100%" height="100%" fill="#fff"/>"##);
    // Axes with decades and sheet counts.
    let _ = writeln!(out, r##"<path d="M{l:.1},{t:.1}V{b:.1}H{r:.1}" stroke="#000" fill="none"/>"##, l = left, t = top, b = height - bottom, r = width - right);
    let mut d = x0;
    while d <= x1 + 1e-9 {
        let _ = writeln!(out, r##"<text x="{:.1}" y="{:.1}" text-anchor="middle">1e{d:.0}</text>"##, px(d), height - bottom + 18.0);
        d += 1.0;
    }
    for k in 0..=4 {
        let y = y1 * f64::from(k) / 4.0;
        let _ = writeln!(out, r##"<text x="{:.1}" y="{:.1}" text-anchor="end">{y:.0}</text>"##, left - 6.0, py(y) + 4.0);
    }
    let _ = writeln!(out, r##"<text x="{:.1}" y="{:.1}" text-anchor="middle">{} threshold (log scale)</text>"##, (left + width - right) / 2.0, height - 10.0, s.goal.measure().name());
    let _ = writeln!(out, r##"<text x="14" y="{:.1}" transform="rotate(-90 14 {:.1})" text-anchor="middle">sheets left</text>"##, (top + height - bottom) / 2.0, (top + height - bottom) / 2.0);
    // The staircase: input_sheets up to the first step, then each step's count.
    let mut path = format!("M{:.1},{:.1}", px(x0), py(input_sheets as f64));
    for &(x, n) in &stairs {
        let _ = write!(path, "H{:.1}V{:.1}", px(x), py(n as f64));
    }
    let _ = write!(path, "H{:.1}", px(x1));
    let _ = writeln!(out, r##"<path d="{path}" stroke="#c8102e" stroke-width="2" fill="none"/>"##);
    let _ = writeln!(out, r##"<text x="{:.1}" y="{:.1}" text-anchor="end">{} removals, {} sheets left, {} blocked</text>"##, width - right, top - 10.0, s.steps.len(), s.reeb.sheets.len(), s.blocked.len());
    out.push_str("</svg>\n");
    out
}
