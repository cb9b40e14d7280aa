//! SVG pictures of catalogue entries in the style of the thesis (Fig. 8.6).
//!
//! The walk is a circle read clockwise from the top: `R_0, J_0, R_1, J_1, …` at
//! equal angles. A Jacobi region is a spoke carrying its singular components as
//! white nodes; a regular region carries its sheets as black nodes; every link
//! between a sheet and its partner on either side is an arc that follows the
//! walk. Outside the circle each region shows its sheet count (Jacobi regions also
//! the type of the edge crossed). Every sheet is labelled with its name
//! `R<i>.<x>` (as `reebcat simplify --sheet` takes it). The title is the entry's
//! name and id; stand-alone pictures ([`entry_svg`]) carry a legend below, the
//! pictures of the site ([`entry_svg_inline`]) share one ([`legend_svg`]).
//!
//! Complexity: O(nodes + links); output is deterministic text.

use std::f64::consts::PI;
use std::fmt::Write;

use super::model::Entry;
use crate::signature::RawSignature;

/// Escapes text for XML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const SIZE: f64 = 380.0;
const CX: f64 = SIZE / 2.0;
const CY: f64 = SIZE / 2.0 + 18.0;
const WALK: f64 = 112.0;

/// A coordinate, written with one decimal (whatever the format's precision):
/// integer formatting, several times faster than `{:.1}` of an `f64`, which
/// matters for the site's tens of thousands of pictures.
#[derive(Clone, Copy)]
struct Coord(f64);

impl std::fmt::Display for Coord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = (self.0 * 10.0).round() as i64;
        let sign = if t < 0 { "-" } else { "" };
        write!(f, "{sign}{}.{}", t.abs() / 10, t.abs() % 10)
    }
}

fn point(angle: f64, r: f64) -> (Coord, Coord) {
    (Coord(CX + r * angle.cos()), Coord(CY + r * angle.sin()))
}

/// Text anchor for a label outside the walk at `angle`: away from the circle.
fn anchor(angle: f64) -> &'static str {
    match angle.cos() {
        c if c > 0.3 => "start",
        c if c < -0.3 => "end",
        _ => "middle",
    }
}

/// Radius of node `k` of `n` in a region: spread between the centre and the walk.
fn radius(k: usize, n: usize) -> f64 {
    30.0 + (k as f64 + 0.5) * (WALK - 40.0) / n.max(1) as f64
}

/// An arc from `(a1, r1)` to `(a2, r2)` bulging along the walk: a quadratic Bézier
/// whose control point lies on the bisecting angle.
fn arc(a1: f64, r1: f64, a2: f64, r2: f64) -> String {
    let (x1, y1) = point(a1, r1);
    let (x2, y2) = point(a2, r2);
    let half = (a2 - a1) / 2.0;
    let (cx, cy) = point(a1 + half, (r1 + r2) / 2.0 / half.cos().max(0.3));
    format!("M{x1} {y1} Q{cx} {cy} {x2} {y2}")
}

/// Height of the legend strip of a stand-alone picture.
const LEGEND_H: f64 = 62.0;

/// The legend's symbols, drawn at vertical offset `y`.
fn legend_items(y: f64) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<g font-size="10"><circle cx="14" cy="{a:.1}" r="4" fill="black"/><text x="24" y="{at:.1}">sheet R&lt;i&gt;.&lt;x&gt;: node x of regular region R_i (black)</text>
<circle cx="14" cy="{b:.1}" r="5" fill="#fff" stroke="black" stroke-width="1.5"/><text x="24" y="{bt:.1}">component of a Jacobi region J_i (white, on its spoke); J_i: count (k = edge type)</text>
<line x1="4" y1="{c:.1}" x2="24" y2="{c:.1}" stroke="#bbb" stroke-dasharray="4 3"/><text x="30" y="{ct:.1}">the walk, clockwise from the top: R0, J0, R1, J1, …; arcs link a sheet to its components</text></g>"##,
        a = y + 6.0,
        at = y + 9.5,
        b = y + 24.0,
        bt = y + 27.5,
        c = y + 42.0,
        ct = y + 45.5
    );
    s
}

/// The legend alone, as a small SVG (the site shows it once).
pub fn legend_svg() -> String {
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="560" height="54" viewBox="0 0 560 54" font-family="sans-serif">{}</svg>"#,
        legend_items(0.0)
    )
}

/// Draws a signature graph with a title.
pub fn svg_of(sig: &RawSignature, title: &str, subtitle: &str) -> String {
    svg_with(sig, title, subtitle, false)
}

/// Draws a signature graph with a title, with a legend below when `legend`.
pub fn svg_with(sig: &RawSignature, title: &str, subtitle: &str, legend: bool) -> String {
    let m = sig.m();
    let step = PI / m as f64; // half of one R–J pair
    let angle = |p: usize| -PI / 2.0 + p as f64 * step; // p = 2i for R_i, 2i + 1 for J_i
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="11">"#,
        w = if legend { 470.0 } else { SIZE },
        h = SIZE + 24.0 + if legend { LEGEND_H } else { 0.0 }
    );
    let _ = write!(
        s,
        r#"<text x="{CX}" y="14" text-anchor="middle" font-size="13" font-weight="bold">{}</text>"#,
        escape(title)
    );
    let _ = write!(
        s,
        r##"<text x="{CX}" y="28" text-anchor="middle" fill="#555">{}</text>"##,
        escape(subtitle)
    );
    let _ = write!(
        s,
        r##"<circle cx="{CX}" cy="{CY}" r="{WALK}" fill="none" stroke="#bbb" stroke-dasharray="4 3"/>"##
    );
    // Links first (one path of arcs, so pictures stay small), nodes on top.
    let mut links = String::new();
    for (i, r) in sig.regular.iter().enumerate() {
        let n = r.nodes() as usize;
        let prev = (i + m - 1) % m;
        for x in 0..n {
            let rr = radius(x, n);
            let (a, al, ar) = (angle(2 * i), angle(2 * i) - step, angle(2 * i) + step);
            let nl = sig.jacobi[prev].nodes as usize;
            let nr = sig.jacobi[i].nodes as usize;
            links.push_str(&arc(al, radius(r.left[x] as usize, nl), a, rr));
            links.push_str(&arc(a, rr, ar, radius(r.right[x] as usize, nr)));
        }
    }
    if !links.is_empty() {
        let _ = write!(s, r##"<path d="{links}" fill="none" stroke="#333" stroke-width="1.2"/>"##);
    }
    // Nodes in groups that carry their style: white (Jacobi components), black (sheets).
    let mut white = String::new();
    for (i, j) in sig.jacobi.iter().enumerate() {
        let a = angle(2 * i + 1);
        let (x0, y0) = point(a, 18.0);
        let (x1, y1) = point(a, WALK + 6.0);
        let _ = write!(
            s,
            r##"<line x1="{x0:.1}" y1="{y0:.1}" x2="{x1:.1}" y2="{y1:.1}" stroke="#888" stroke-width="3"/>"##
        );
        for k in 0..j.nodes as usize {
            let (x, y) = point(a, radius(k, j.nodes as usize));
            let _ = write!(white, r#"<circle cx="{x:.1}" cy="{y:.1}" r="5"/>"#);
        }
        let (tx, ty) = point(a, WALK + 12.0);
        let _ = write!(
            s,
            r#"<text x="{tx:.1}" y="{ty:.1}" text-anchor="{}" dominant-baseline="middle" font-size="10">J{i}: {} (k={})</text>"#,
            anchor(a),
            j.nodes,
            j.label
        );
    }
    let _ = write!(s, r#"<g fill="white" stroke="black" stroke-width="1.5">{white}</g>"#);
    let mut black = String::new();
    let mut names = String::new();
    for (i, r) in sig.regular.iter().enumerate() {
        let a = angle(2 * i);
        let n = r.nodes() as usize;
        for x in 0..n {
            let (px, py) = point(a, radius(x, n));
            let _ = write!(black, r#"<circle cx="{px:.1}" cy="{py:.1}" r="4.5"/>"#);
            // The sheet's name, beside its node (after the walk direction).
            let (lx, ly) = point(a + 0.09, radius(x, n));
            let _ = write!(names, r#"<text x="{lx:.1}" y="{ly:.1}">R{i}.{x}</text>"#);
        }
        let (tx, ty) = point(a, WALK + 12.0);
        let _ = write!(
            s,
            r#"<text x="{tx:.1}" y="{ty:.1}" text-anchor="{}" dominant-baseline="middle" font-weight="bold">R{i}: {n}</text>"#,
            anchor(a)
        );
    }
    let _ = write!(s, r#"<g fill="black">{black}</g>"#);
    if !names.is_empty() {
        let _ = write!(s, r##"<g class="sheet" font-size="8" fill="#a33" dominant-baseline="middle">{names}</g>"##);
    }
    if legend {
        s.push_str(&legend_items(SIZE + 24.0));
    }
    s.push_str("</svg>\n");
    s
}

/// Draws a catalogue entry (its canonical signature), titled by name and id, with
/// a legend: the stand-alone picture of `reebcat draw`.
pub fn entry_svg(e: &Entry) -> String {
    entry_picture(e, true)
}

/// [`entry_svg`] without the legend, for pages that show the legend once.
pub fn entry_svg_inline(e: &Entry) -> String {
    entry_picture(e, false)
}

fn entry_picture(e: &Entry, legend: bool) -> String {
    let title = format!("{} — {}", e.name, e.id);
    let sub = format!(
        "{} {} · {}",
        e.kind.as_str(),
        e.jacobi_type,
        if e.orientable {
            "orientable"
        } else {
            "non-orientable only"
        }
    );
    svg_with(&e.signature.graph, &title, &sub, legend)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enumerate::edge::edge_signature;

    #[test]
    fn one_node_per_component_and_two_arcs_per_sheet() {
        let sig = edge_signature(2, 1, 2);
        let svg = svg_of(&sig, "k=2: 1-2", "edge");
        // 2 white Jacobi nodes + 3 black sheets (plus the dashed walk circle).
        assert_eq!(svg.matches(r#"r="5"/>"#).count(), 2);
        assert_eq!(svg.matches(r#"r="4.5"/>"#).count(), 3);
        assert_eq!(svg.matches("<path").count(), 1);
        assert_eq!(svg.matches(" Q").count(), 6);
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        // Every sheet is named on the picture.
        for name in ["R0.0", "R1.0", "R1.1"] {
            assert!(svg.contains(&format!(">{name}</text>")), "{name}");
        }
    }
}
