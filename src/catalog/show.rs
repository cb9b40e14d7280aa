//! One entry as text (`reebcat show ID`): its walk region by region with every
//! sheet named `R<i>.<x>` — node `x` of regular region `R_i` of the canonical
//! signature, the name `reebcat simplify --sheet` takes — and every singular
//! component `J<i>.<y>`, the links of each sheet, and the transitions.
//!
//! The text is the picture of [`super::draw`] read in walk order: the walk runs
//! clockwise from the top through `R_0, J_0, R_1, J_1, …`; sheet `R_i.x` joins
//! component `J_{i-1}.left[x]` before it to `J_i.right[x]` after it.

use std::fmt::Write;

use super::html::degree_of;
use super::model::Entry;
use crate::signature::RawSignature;

/// Every sheet's name, `R<i>.<x>`, in walk order.
pub fn sheet_names(sig: &RawSignature) -> Vec<String> {
    let mut v = Vec::new();
    for (i, r) in sig.regular.iter().enumerate() {
        for x in 0..r.nodes() {
            v.push(format!("R{i}.{x}"));
        }
    }
    v
}

/// The Jacobi edge of a label: an interior edge of type `k`, or an edge of `∂M`
/// with `j` side changes, whose label carries the boundary bit
/// ([`crate::jacobi::boundary_label`]; printing the label as a number said "type 128").
fn edge_text(label: u8) -> String {
    match crate::jacobi::boundary_type_of_label(label) {
        Some(j) => format!("edge of the boundary of type b{j} ({j} side changes)"),
        None => format!("edge of type {label} ({})", if label == 0 { "definite" } else { "indefinite" }),
    }
}

/// The entry as text: header, walk (the picture), transitions.
pub fn entry_text(e: &Entry) -> String {
    let sig = &e.signature.graph;
    let m = sig.m();
    // The boundary kinds' marks (circle or arc), from the marked text; loading
    // checked that it parses.
    let marked = if e.kind.is_marked() { crate::signature::MarkedSignature::from_text(&e.signature.text).ok() } else { None };
    let arc = |i: usize, x: usize| marked.as_ref().is_some_and(|mk| mk.regular_arcs[i][x]);
    let mut s = String::new();
    let _ = writeln!(s, "{}  {}", e.id, e.name);
    let _ = writeln!(
        s,
        "{} {}, Jacobi type {}, {}; multiplicity {} orientable + {} non-orientable; class {}{}",
        e.kind.as_str(),
        degree_of(e),
        e.jacobi_type,
        if e.orientable { "orientable" } else { "non-orientable only" },
        e.multiplicity.orientable,
        e.multiplicity.non_orientable,
        e.class,
        e.equivalent_to.as_ref().map(|x| format!(", equivalent to {x}")).unwrap_or_default()
    );
    let _ = writeln!(s, "signature: {}", e.signature.text);
    let _ = writeln!(
        s,
        "walk, clockwise from the top (sheets R<i>.<x> by name; o = a component of a Jacobi region, * its singular one):"
    );
    for i in 0..m {
        let r = &sig.regular[i];
        let prev = (i + m - 1) % m;
        if r.nodes() == 0 {
            let _ = writeln!(s, "  R{i}   no sheets");
        }
        for x in 0..r.nodes() as usize {
            let _ = writeln!(
                s,
                "  {:<5} sheet  J{prev}.{} -- R{i}.{x} -- J{i}.{}{}",
                if x == 0 { format!("R{i}") } else { String::new() },
                r.left[x],
                r.right[x],
                if arc(i, x) { "  (arc: ends on the boundary)" } else { "" }
            );
        }
        let j = &sig.jacobi[i];
        let comps: Vec<String> = (0..j.nodes)
            .map(|y| format!("{}J{i}.{y}", if y == j.singular { "*" } else { "o" }))
            .collect();
        let _ = writeln!(
            s,
            "  J{i:<4} {}, {} component{}: {}",
            edge_text(j.label),
            j.nodes,
            if j.nodes == 1 { "" } else { "s" },
            comps.join(" ")
        );
    }
    let _ = writeln!(s, "sheets: {}", sheet_names(sig).join(" "));
    let _ = writeln!(s, "transitions (reebcat simplify {} --sheet R<i>.<x>):", e.id);
    if e.transitions.is_empty() {
        let _ = writeln!(s, "  none (no sheets)");
    }
    for t in &e.transitions {
        let what = if t.regular {
            "a regular sheet (permitted)".to_string()
        } else if t.result.is_empty() {
            "not permitted".to_string()
        } else {
            t.result.join(", ")
        };
        let _ = writeln!(s, "  remove R{}.{}: {what}", t.region, t.node);
    }
    s
}
