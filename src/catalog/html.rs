//! A static, browsable site of a whole catalogue that opens fast from `file://`
//! whatever its size (docs/CATALOG.md, "The browsable site"):
//!
//! * `index.html`: the page, small; its filters (kind, degree narrowed by kind,
//!   orientability), a search box over ids, names, classes and Jacobi types, and
//!   the legend of the pictures;
//! * `data/index.js`: the chunks (file, kind, degree) and one short row per
//!   entry (id, name, class, Jacobi type, orientability, chunk, place in it), loaded by a `<script>` tag after the
//!   page has painted;
//! * `data/<kind>-<degree>-<part>.js`: the entries' HTML (picture with the sheet
//!   names `R<i>.<x>`, multiplicities, transitions) in chunks of at most
//!   [`CHUNK`] entries of one kind and degree, loaded by `<script>` tags only when
//!   a page of results needs them (`fetch` of local files is blocked on
//!   `file://`; a script calling a registered callback is not).
//!
//! Degrees are sorted numerically (`k=2` before `k=10`, [`natural_cmp`]); results
//! are shown [`PAGE`] at a time. Every rendered entry is a `div.entry` with
//! `data-kind`, `data-degree`, `data-jacobi` and `data-orientable`; `#count` and
//! `body[data-shown]` say how many entries match, `body[data-rendered]` how many
//! are on the page; `scripts/test-html` checks them in headless Chromium.

use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

use super::draw::{entry_svg_inline, escape, legend_svg};
use super::model::{Catalogue, Entry, Kind};
use crate::error::{Error, Result};

/// Most entries per data chunk.
pub const CHUNK: usize = 200;
/// Entries rendered per page of results.
pub const PAGE: usize = 60;

/// The degree parameters of an entry as shown and filtered: `k=2`, `k=2,m=3`, `n=5`.
pub fn degree_of(e: &Entry) -> String {
    match e.kind {
        Kind::Edge | Kind::EdgeBoundary => format!("k={}", e.k.unwrap_or(0)),
        Kind::BoundaryEdge => format!("j={}", e.k.unwrap_or(0)),
        Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing => {
            format!("k={},m={}", e.k.unwrap_or(0), e.m.unwrap_or(0))
        }
        Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => format!("n={}", e.n.unwrap_or(0)),
    }
}

/// Compares text with its digit runs as numbers: `n=4 < n=10`, `k=2,m=3 < k=10,m=1`.
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    fn runs(s: &str) -> Vec<(bool, &str)> {
        let mut v = Vec::new();
        let mut start = 0;
        let b = s.as_bytes();
        for i in 1..=b.len() {
            if i == b.len() || b[i].is_ascii_digit() != b[start].is_ascii_digit() {
                v.push((b[start].is_ascii_digit(), &s[start..i]));
                start = i;
            }
        }
        v
    }
    let (ra, rb) = (runs(a), runs(b));
    for (x, y) in ra.iter().zip(&rb) {
        let o = match (x, y) {
            ((true, p), (true, q)) => {
                let (p, q) = (p.trim_start_matches('0'), q.trim_start_matches('0'));
                p.len().cmp(&q.len()).then_with(|| p.cmp(q))
            }
            ((_, p), (_, q)) => p.cmp(q),
        };
        if o != Ordering::Equal {
            return o;
        }
    }
    ra.len().cmp(&rb.len()).then_with(|| a.cmp(b))
}

/// One entry's HTML block (picture, table, transitions).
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
    let _ = write!(s, "<h2>{} <code>{}</code></h2>", escape(&e.name), escape(&e.id));
    s.push_str(&entry_svg_inline(e));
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
        let _ = write!(s, r##"<tr><td>equivalent to</td><td><a href="#{0}">{0}</a></td></tr>"##, escape(eq));
    }
    let _ = write!(
        s,
        "<tr><td>representative</td><td><code>{} {} {:?}</code></td></tr></table>",
        escape(&e.representative.domain),
        escape(&e.representative.dtp),
        e.representative.pairing
    );
    // Transitions: those to entries one by one, the others by outcome.
    s.push_str(r#"<ul class="transitions">"#);
    let (mut regular, mut refused) = (Vec::new(), Vec::new());
    for t in &e.transitions {
        let sheet = format!("R{}.{}", t.region, t.node);
        if t.regular {
            regular.push(sheet);
        } else if t.result.is_empty() {
            refused.push(sheet);
        } else {
            let links: Vec<String> =
                t.result.iter().map(|id| format!(r##"<a href="#{0}">{0}</a>"##, escape(id))).collect();
            let _ = write!(s, "<li>remove {sheet} → {}</li>", links.join(", "));
        }
    }
    if !regular.is_empty() {
        let _ = write!(s, "<li>remove {} → regular sheet</li>", regular.join(", "));
    }
    if !refused.is_empty() {
        let _ = write!(s, r#"<li>remove {} → <span class="np">not permitted</span></li>"#, refused.join(", "));
    }
    s.push_str("</ul></div>");
    s
}

/// A JavaScript string literal in single quotes (the HTML inside quotes its
/// attributes with double quotes, which then need no escaping).
fn js_string(s: &str) -> String {
    let b = s.as_bytes();
    let mut o = String::with_capacity(s.len() + 2);
    o.push('\'');
    let mut from = 0;
    let mut i = 0;
    while i < b.len() {
        // Every character to escape is ASCII but U+2028 and U+2029 (E2 80 A8/A9).
        let (esc, len) = match b[i] {
            b'\\' => ("\\\\", 1),
            b'\'' => ("\\'", 1),
            b'\n' => ("\\n", 1),
            b'\r' => ("\\r", 1),
            0xE2 if b.get(i + 1) == Some(&0x80) && b.get(i + 2) == Some(&0xA8) => ("\\u2028", 3),
            0xE2 if b.get(i + 1) == Some(&0x80) && b.get(i + 2) == Some(&0xA9) => ("\\u2029", 3),
            _ => {
                i += 1;
                continue;
            }
        };
        o.push_str(&s[from..i]);
        o.push_str(esc);
        i += len;
        from = i;
    }
    o.push_str(&s[from..]);
    o.push('\'');
    o
}

/// The groups of entries by (kind, degree): every kind its own group, in the
/// order of [`Kind`] (the catalogue's entry order: edge, crossing, vertex, then the
/// kinds of meshes with boundary), degrees numerically; entries in file order
/// within a group. Grouping by the kind itself, not by a list of known kinds,
/// so that a kind added later gets its own menu item rather than another's.
fn groups(cat: &Catalogue) -> Vec<(Kind, String, Vec<&Entry>)> {
    let mut by: BTreeMap<(Kind, String), Vec<&Entry>> = BTreeMap::new();
    for e in &cat.entries {
        by.entry((e.kind, degree_of(e))).or_default().push(e);
    }
    let mut v: Vec<(Kind, String, Vec<&Entry>)> = by.into_iter().map(|((k, d), es)| (k, d, es)).collect();
    v.sort_by(|a, b| a.0.cmp(&b.0).then_with(|| natural_cmp(&a.1, &b.1)));
    v
}

/// The file name of a chunk: `data/vertex-n8-3.js`.
fn chunk_file(kind: Kind, degree: &str, part: usize) -> String {
    let d: String = degree.chars().filter(|c| c.is_ascii_alphanumeric() || *c == ',').map(|c| if c == ',' { '_' } else { c }).collect();
    format!("data/{}-{d}-{part}.js", kind.as_str())
}

const STYLE: &str = "body{font-family:sans-serif;margin:1em 2em;color:#222}\
#filters{position:sticky;top:0;background:#f4f4f4;padding:.5em;border-bottom:1px solid #ccc;z-index:1}\
#filters label{margin-right:1em}#count{font-weight:bold}#q{width:22em}\
.entry{display:inline-block;vertical-align:top;width:384px;margin:.25em;padding:.4em;border:1px solid #ddd;border-radius:4px}\
.entry h2{font-size:1em;margin:.2em 0}.entry table{font-size:.85em;border-collapse:collapse}\
.entry td{padding:0 .4em}.entry code{font-size:.85em}.transitions{font-size:.85em;padding-left:1.2em;margin:.3em 0}\
.np{color:#999}#legend{display:flex;align-items:center;gap:1em;font-size:.9em}#more{margin:1em;padding:.4em 1em}";

/// The page script: loads the index, builds the menus, filters and searches it,
/// loads the chunks a page of results needs and renders them.
const SCRIPT: &str = r#"
(function () {
  'use strict';
  var PAGE = __PAGE__;
  var idx = null, rows = [], chunks = {}, waiting = {}, matches = [], rendered = 0, want = 0, token = 0;
  var $ = function (id) { return document.getElementById(id); };
  var fk = $('f-kind'), fd = $('f-degree'), fo = $('f-orientable'), q = $('q');
  window.reebcatChunk = function (n, html) {
    chunks[n] = html;
    (waiting[n] || []).forEach(function (f) { f(); });
    delete waiting[n];
  };
  function load(n, done) {
    if (chunks[n]) { done(); return; }
    if (waiting[n]) { waiting[n].push(done); return; }
    waiting[n] = [done];
    var s = document.createElement('script');
    s.src = idx.chunks[n].file;
    s.onerror = function () { $('count').textContent = 'could not load ' + idx.chunks[n].file; };
    document.head.appendChild(s);
  }
  window.reebcatIndex = function (data) {
    idx = data;
    rows = data.entries.map(function (r) {
      return { id: r[0], name: r[1], chunk: r[5], pos: r[6], orientable: r[4] ? 'yes' : 'no',
               kind: data.chunks[r[5]].kind, degree: data.chunks[r[5]].degree,
               text: (r[0] + ' ' + r[1] + ' ' + r[2] + ' ' + r[3]).toLowerCase() };
    });
    var kinds = [];
    data.chunks.forEach(function (c) { if (kinds.indexOf(c.kind) < 0) { kinds.push(c.kind); } });
    kinds.forEach(function (k) { var o = document.createElement('option'); o.value = k; o.textContent = k; fk.appendChild(o); });
    degrees();
    [fk, fd, fo].forEach(function (s) { s.addEventListener('change', function () { if (s === fk) { degrees(); } apply(); }); });
    q.addEventListener('input', apply);
    $('more').addEventListener('click', function () { show(rendered + PAGE); });
    window.addEventListener('hashchange', jump);
    if (location.hash.length > 1) { jump(); } else { apply(); }
  };
  // Degree menu: the kind's degrees, in the (numeric) order of the chunks.
  function degrees() {
    var keep = fd.value, seen = {};
    while (fd.options.length > 1) { fd.remove(1); }
    idx.chunks.forEach(function (c) {
      if ((fk.value && c.kind !== fk.value) || seen[c.degree]) { return; }
      seen[c.degree] = 1;
      var o = document.createElement('option'); o.value = c.degree; o.textContent = fk.value ? c.degree : c.kind + ' ' + c.degree;
      fd.appendChild(o);
    });
    fd.value = seen[keep] ? keep : '';
  }
  function apply() {
    var words = q.value.toLowerCase().split(/\s+/).filter(function (w) { return w; });
    matches = rows.filter(function (r) {
      return (!fk.value || r.kind === fk.value) && (!fd.value || r.degree === fd.value) &&
             (!fo.value || r.orientable === fo.value) &&
             words.every(function (w) { return r.text.indexOf(w) >= 0; });
    });
    $('count').textContent = matches.length + ' of ' + rows.length + ' entries match';
    document.body.setAttribute('data-shown', String(matches.length));
    $('entries').innerHTML = '';
    rendered = 0;
    token += 1;
    show(PAGE);
  }
  // Renders matches[rendered .. n), loading their chunks first.
  function show(n, then) {
    var my = token, upto = Math.min(n, matches.length), need = {}, left = 0;
    want = upto;
    for (var i = rendered; i < upto; i++) { need[matches[i].chunk] = 1; }
    var ns = Object.keys(need);
    left = ns.length;
    function ready() {
      if (my !== token || want !== upto) { return; }
      var html = [];
      for (var i = rendered; i < upto; i++) { html.push(chunks[matches[i].chunk][matches[i].pos]); }
      $('entries').insertAdjacentHTML('beforeend', html.join(''));
      rendered = upto;
      document.body.setAttribute('data-rendered', String(rendered));
      $('more').style.display = rendered < matches.length ? '' : 'none';
      if (!window.reebcatPainted) { window.reebcatPainted = performance.now(); performance.mark('entries-rendered'); }
      if (then) { then(); }
    }
    if (!left) { ready(); return; }
    ns.forEach(function (c) { load(+c, function () { left -= 1; if (!left) { ready(); } }); });
  }
  // #ID: show that entry (a transition link), clearing the filters.
  function jump() {
    var id = decodeURIComponent(location.hash.slice(1));
    if (!rows.some(function (r) { return r.id === id; })) { apply(); return; }
    fk.value = ''; degrees(); fo.value = ''; q.value = id;
    apply();
    var tries = 0;
    (function scroll() {
      var el = document.getElementById(id);
      if (el) { el.scrollIntoView(); } else if (tries++ < 100) { setTimeout(scroll, 20); }
    })();
  }
})();
"#;

/// The site's files: `(path relative to the folder, contents)`, `index.html` first.
pub fn site(cat: &Catalogue) -> Vec<(String, String)> {
    let b = &cat.bounds;
    let mut files = Vec::new();
    // (kind, degree, part, entries) per chunk, numbered in order.
    let mut blocks: Vec<(Kind, String, usize, Vec<&Entry>)> = Vec::new();
    for (kind, degree, entries) in groups(cat) {
        for (part, block) in entries.chunks(CHUNK).enumerate() {
            blocks.push((kind, degree.clone(), part, block.to_vec()));
        }
    }
    use rayon::prelude::*;
    // Per chunk: (file, script, its line of the chunk list, its index rows).
    let built: Vec<(String, String, String, String)> = blocks
        .par_iter()
        .enumerate()
        .map(|(n_chunk, (kind, degree, part, block))| {
            let file = chunk_file(*kind, degree, *part);
            let mut js = format!("reebcatChunk({n_chunk},[\n");
            let mut rows = String::new();
            for (pos, e) in block.iter().enumerate() {
                js.push_str(&js_string(&entry_html(e)));
                js.push_str(",\n");
                let _ = writeln!(
                    rows,
                    "[{},{},{},{},{},{n_chunk},{pos}],",
                    js_string(&e.id),
                    js_string(&e.name),
                    js_string(&e.class),
                    js_string(&e.jacobi_type),
                    u8::from(e.orientable)
                );
            }
            js.push_str("]);\n");
            let meta = format!(
                "{{\"file\":{},\"kind\":\"{}\",\"degree\":{},\"count\":{}}},\n",
                js_string(&file),
                kind.as_str(),
                js_string(degree),
                block.len()
            );
            (file, js, meta, rows)
        })
        .collect();
    let mut chunk_meta = String::new();
    let mut rows = String::new();
    for (file, js, meta, r) in built {
        chunk_meta.push_str(&meta);
        rows.push_str(&r);
        files.push((file, js));
    }
    let index_js = format!("reebcatIndex({{\"chunks\":[\n{chunk_meta}],\n\"entries\":[\n{rows}]}});\n");
    let mut page = String::new();
    let _ = write!(
        page,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>reebcat catalogue</title><style>{STYLE}</style></head>\n<body data-shown=\"0\" data-rendered=\"0\">\n\
         <h1>Local Reeb space structures: the reebcat catalogue</h1>\n\
         <p>Schema {} · {} {} · vertex degree ≤ {}, edge degree ≤ {}, crossing type ≤ {} · {} entries · content SHA-256 <code>{}</code>. \
         Sheets are named <code>R&lt;i&gt;.&lt;x&gt;</code> (node x of regular region R<sub>i</sub>) as <code>reebcat simplify ID --sheet R1.0</code> takes them; \
         <code>reebcat show ID</code> prints an entry as text.</p>\n\
         <div id=\"legend\">{}</div>\n<div id=\"filters\">\n\
         <label>search <input id=\"q\" type=\"search\" placeholder=\"id, name, class or Jacobi type\"></label>\
         <label>kind <select id=\"f-kind\"><option value=\"\">all</option></select></label>\
         <label>degree <select id=\"f-degree\"><option value=\"\">all</option></select></label>\
         <label>orientability <select id=\"f-orientable\"><option value=\"\">all</option>\
         <option value=\"yes\">orientable</option><option value=\"no\">non-orientable only</option></select></label>\n\
         <span id=\"count\">loading the index …</span></div>\n<div id=\"entries\"></div>\n\
         <button id=\"more\" style=\"display:none\">show {PAGE} more</button>\n\
         <script>{}</script>\n<script src=\"data/index.js\"></script>\n</body></html>\n",
        cat.schema_version,
        escape(&cat.generator.name),
        escape(&cat.generator.version),
        b.vertex_degree,
        b.edge_degree,
        b.crossing_type,
        cat.entries.len(),
        escape(&cat.content_sha256),
        legend_svg(),
        SCRIPT.replace("__PAGE__", &PAGE.to_string())
    );
    files.insert(0, ("index.html".to_string(), page));
    files.insert(1, ("data/index.js".to_string(), index_js));
    files
}

/// Writes the site into `dir` (each file atomically; stale chunks of an earlier
/// site in `dir/data` are removed); returns the number of files written.
pub fn write(cat: &Catalogue, dir: &Path) -> Result<usize> {
    let files = site(cat);
    let data = dir.join("data");
    std::fs::create_dir_all(&data).map_err(|e| Error::io(&data, e))?;
    let keep: std::collections::HashSet<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
    if let Ok(rd) = std::fs::read_dir(&data) {
        for f in rd.flatten() {
            let name = format!("data/{}", f.file_name().to_string_lossy());
            if name.ends_with(".js") && !keep.contains(name.as_str()) {
                let _ = std::fs::remove_file(f.path());
            }
        }
    }
    use rayon::prelude::*;
    files.par_iter().try_for_each(|(p, text)| crate::io::write_atomic(&dir.join(p), text.as_bytes()))?;
    Ok(files.len())
}

#[cfg(test)]
mod tests {
    use super::natural_cmp;

    #[test]
    fn degrees_sort_numerically() {
        let mut v = vec!["k=10", "k=2", "n=10", "n=4", "k=2,m=3", "k=10,m=1", "k=2,m=10"];
        v.sort_by(|a, b| natural_cmp(a, b));
        assert_eq!(v, ["k=2", "k=2,m=3", "k=2,m=10", "k=10", "k=10,m=1", "n=4", "n=10"]);
    }
}
