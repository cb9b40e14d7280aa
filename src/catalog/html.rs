//! A static, browsable page of a whole catalogue: one `index.html` with an inline
//! SVG per entry (see [`super::draw`]), its multiplicities and simplification
//! transitions (links to the target entries), and plain-JS filters by kind,
//! degree, Jacobi type and orientability. No network, no external scripts.
//!
//! Every entry is a `div.entry` with `data-kind`, `data-degree`, `data-jacobi`
//! and `data-orientable` attributes; the filters hide entries by those, and
//! `#count` / `body[data-shown]` say how many are shown (scripts/test-html
//! checks them in headless Chromium).

use std::collections::BTreeSet;
use std::fmt::Write;
use std::path::Path;

use super::draw::{entry_svg, escape};
use super::model::{Catalogue, Entry, Kind};
use crate::error::Result;

/// The degree parameters of an entry as shown and filtered: `k=2`, `k=2,m=3`, `n=5`.
pub fn degree_of(e: &Entry) -> String {
    match e.kind {
        Kind::Edge => format!("k={}", e.k.unwrap_or(0)),
        Kind::Crossing => format!("k={},m={}", e.k.unwrap_or(0), e.m.unwrap_or(0)),
        Kind::Vertex => format!("n={}", e.n.unwrap_or(0)),
    }
}

fn options(id: &str, label: &str, values: &BTreeSet<String>) -> String {
    let mut s = format!(r#"<label>{label} <select id="{id}"><option value="">all</option>"#);
    for v in values {
        let _ = write!(s, r#"<option value="{0}">{0}</option>"#, escape(v));
    }
    s.push_str("</select></label>\n");
    s
}

const SCRIPT: &str = r#"
(function () {
  var keys = ['kind', 'degree', 'jacobi', 'orientable'];
  var selects = keys.map(function (k) { return document.getElementById('f-' + k); });
  var entries = Array.prototype.slice.call(document.querySelectorAll('.entry'));
  function apply() {
    var shown = 0;
    entries.forEach(function (e) {
      var ok = keys.every(function (k, i) { return !selects[i].value || e.dataset[k] === selects[i].value; });
      e.style.display = ok ? '' : 'none';
      if (ok) { shown += 1; }
    });
    document.getElementById('count').textContent = shown + ' of ' + entries.length + ' entries shown';
    document.body.setAttribute('data-shown', String(shown));
  }
  selects.forEach(function (s) { s.addEventListener('change', apply); });
  apply();
})();
"#;

const STYLE: &str = "body{font-family:sans-serif;margin:1em 2em;color:#222}\
#filters{position:sticky;top:0;background:#f4f4f4;padding:.5em;border-bottom:1px solid #ccc;z-index:1}\
#filters label{margin-right:1em}#count{font-weight:bold}\
.entry{display:inline-block;vertical-align:top;width:384px;margin:.25em;padding:.4em;border:1px solid #ddd;border-radius:4px}\
.entry h2{font-size:1em;margin:.2em 0}.entry table{font-size:.85em;border-collapse:collapse}\
.entry td{padding:0 .4em}.entry code{font-size:.85em}.transitions{font-size:.85em;padding-left:1.2em;margin:.3em 0}\
.np{color:#999}";

fn entry_html(e: &Entry) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<div class="entry" id="{id}" data-kind="{kind}" data-degree="{deg}" data-jacobi="{jt}" data-orientable="{or}">"#,
        id = escape(&e.id),
        kind = e.kind.as_str(),
        deg = escape(&degree_of(e)),
        jt = escape(&e.jacobi_type),
        or = if e.orientable { "yes" } else { "no" }
    );
    let _ = write!(
        s,
        "<h2>{} <code>{}</code></h2>",
        escape(&e.name),
        escape(&e.id)
    );
    s.push_str(&entry_svg(e));
    let _ = write!(
        s,
        "<table><tr><td>kind</td><td>{} {}</td></tr><tr><td>Jacobi type</td><td>{}</td></tr><tr><td>sheets</td><td>{:?}</td></tr>\
         <tr><td>multiplicity</td><td>{} orientable, {} non-orientable</td></tr><tr><td>signature</td><td><code>{}</code></td></tr>\
         <tr><td>class</td><td><code>{}</code></td></tr>",
        e.kind.as_str(),
        escape(&degree_of(e)),
        escape(&e.jacobi_type),
        e.sheets,
        e.multiplicity.orientable,
        e.multiplicity.non_orientable,
        escape(&e.signature.text),
        escape(&e.class)
    );
    if let Some(eq) = &e.equivalent_to {
        let _ = write!(
            s,
            r##"<tr><td>equivalent to</td><td><a href="#{0}">{0}</a></td></tr>"##,
            escape(eq)
        );
    }
    let _ = write!(
        s,
        "<tr><td>representative</td><td><code>{} {} {:?}</code></td></tr></table>",
        escape(&e.representative.domain),
        escape(&e.representative.dtp),
        e.representative.pairing
    );
    s.push_str(r#"<ul class="transitions">"#);
    for t in &e.transitions {
        let _ = write!(s, "<li>remove R{}.{} → ", t.region, t.node);
        if t.regular {
            s.push_str("regular sheet");
        } else if t.result.is_empty() {
            s.push_str(r#"<span class="np">not permitted</span>"#);
        } else {
            let links: Vec<String> = t
                .result
                .iter()
                .map(|id| format!(r##"<a href="#{0}">{0}</a>"##, escape(id)))
                .collect();
            s.push_str(&links.join(", "));
        }
        s.push_str("</li>");
    }
    s.push_str("</ul></div>\n");
    s
}

/// The page's HTML text.
pub fn render(cat: &Catalogue) -> String {
    let mut kinds = BTreeSet::new();
    let mut degrees = BTreeSet::new();
    let mut types = BTreeSet::new();
    for e in &cat.entries {
        kinds.insert(e.kind.as_str().to_string());
        degrees.insert(degree_of(e));
        types.insert(e.jacobi_type.clone());
    }
    let b = &cat.bounds;
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>reebcat catalogue</title><style>{STYLE}</style></head>\n<body>\n\
         <h1>Local Reeb space structures: the reebcat catalogue</h1>\n\
         <p>Schema {} · {} {} · vertex degree ≤ {}, edge degree ≤ {}, crossing type ≤ {} · {} entries · content SHA-256 <code>{}</code>. \
         Black nodes: regular sheets; white nodes on spokes: singular components of a Jacobi region; the walk runs clockwise from the top.</p>\n<div id=\"filters\">\n",
        cat.schema_version,
        escape(&cat.generator.name),
        escape(&cat.generator.version),
        b.vertex_degree,
        b.edge_degree,
        b.crossing_type,
        cat.entries.len(),
        escape(&cat.content_sha256)
    );
    s.push_str(&options("f-kind", "kind", &kinds));
    s.push_str(&options("f-degree", "degree", &degrees));
    s.push_str(&options("f-jacobi", "Jacobi type", &types));
    s.push_str(
        "<label>orientability <select id=\"f-orientable\"><option value=\"\">all</option>\
         <option value=\"yes\">orientable</option><option value=\"no\">non-orientable only</option></select></label>\n",
    );
    s.push_str("<span id=\"count\"></span></div>\n<div id=\"entries\">\n");
    for e in &cat.entries {
        s.push_str(&entry_html(e));
    }
    let _ = write!(s, "</div>\n<script>{SCRIPT}</script>\n</body></html>\n");
    s
}

/// Writes `DIR/index.html`.
pub fn write(cat: &Catalogue, dir: &Path) -> Result<()> {
    crate::io::write_atomic(&dir.join("index.html"), render(cat).as_bytes())
}
