//! Entries from the enumeration's tallies: stable ids, readable names, sorting,
//! and the merge of split runs.

use std::collections::BTreeMap;

use rayon::prelude::*;

use super::json::{seal, sha256_hex};
use super::model::*;
use crate::enumerate::edge::edge_signature;
use crate::enumerate::tally::{ClassCount, Example, Tally};
pub use crate::enumerate::{GroupKey, MarkedCount, MarkedTally};
use crate::error::{Error, Result};
use crate::signature::{MarkedSignature, RawSignature};

/// Runs the enumeration ([`crate::enumerate::run`]) and seals its tallies into
/// a catalogue.
pub fn enumerate(cfg: &crate::enumerate::Config, progress: crate::enumerate::Progress) -> Result<Catalogue> {
    let e = crate::enumerate::run(cfg, progress)?;
    build_marked(e.bounds, e.part, &e.tallies, &e.marked, e.certificates)
}

/// Degree-independent class id of a canonical signature.
pub fn class_id(sig: &RawSignature) -> String {
    class_id_of_text(&sig.to_text())
}

/// [`class_id`] of a canonical signature given as its text (as a census item
/// holds it): `S-` and the first [`CLASS_ID_DIGITS`] hex digits of the text's SHA-256.
pub fn class_id_of_text(text: &str) -> String {
    format!("S-{}", &sha256_hex(text.as_bytes())[..CLASS_ID_DIGITS])
}

/// Hex digits of a class id: 64 bits. Classes do not depend on kind or degree, so
/// one catalogue holds every class of every degree, about 10⁶ with vertex degree 9;
/// 40 bits (the 10 digits of ids before degree 9 was enumerated) would collide with
/// probability near one half, 64 bits with about 3·10⁻⁸. A 10-digit class id written
/// before is the prefix of its class's id now.
pub const CLASS_ID_DIGITS: usize = 16;

/// Vertex degrees from which entry ids carry [`LONG_ID_DIGITS`] hex digits.
///
/// Ten hex digits (40 bits) made every id of catalogue v2 (vertex degree ≤ 8, about
/// 10⁴ entries) unique, but they collide at degree 9, where the classes run to about
/// 10⁶ (two degree-9 classes shared `V9-be0ac79910` in the first part of the run):
/// by the birthday bound, `N` ids of `b` bits collide with probability about
/// `N² / 2^(b+1)`. Sixteen digits make that about 3·10⁻⁸ at `N = 10⁶`, and no id
/// of the published degrees changes.
pub const LONG_ID_FROM_DEGREE: u32 = 9;
/// Hex digits of the longer entry ids.
pub const LONG_ID_DIGITS: usize = 16;

/// Stable entry id: derived from the kind, its parameters and the canonical form;
/// ten hex digits of SHA-256, or [`LONG_ID_DIGITS`] from vertex degree
/// [`LONG_ID_FROM_DEGREE`] on. Loading checks that ids are unique.
pub fn entry_id(key: GroupKey, sig: &RawSignature) -> String {
    entry_id_of_text(key, &sig.to_text())
}

/// [`entry_id`] of a canonical signature given as text: the canonical marked text
/// for the boundary kinds (proofs/boundary.md, Decided (a)). The kind's name is
/// hashed with the text, and the prefixes `EB`, `XB` differ from `E`, `X`, `V`,
/// so a boundary id never equals a closed one.
pub fn entry_id_of_text(key: GroupKey, text: &str) -> String {
    let digits = if key.0 == Kind::Vertex && key.1 >= LONG_ID_FROM_DEGREE { LONG_ID_DIGITS } else { 10 };
    let h = &sha256_hex(format!("{}|{}|{}|{}", key.0.as_str(), key.1, key.2, text).as_bytes())[..digits];
    match key.0 {
        Kind::Edge => format!("E{}-{h}", key.1),
        Kind::Crossing => format!("X{}.{}-{h}", key.1, key.2),
        Kind::Vertex => format!("V{}-{h}", key.1),
        Kind::EdgeBoundary => format!("EB{}-{h}", key.1),
        Kind::CrossingBoundary => format!("XB{}.{}-{h}", key.1, key.2),
        Kind::VertexBoundary => format!("VB{}-{h}", key.1),
        Kind::BoundaryVertex => format!("BV{}-{h}", key.1),
        Kind::BoundaryEdge => format!("BE{}-{h}", key.1),
        Kind::BoundaryCrossing => format!("BX{}.{}-{h}", key.1, key.2),
    }
}

/// The Jacobi labels read cyclically, canonical up to rotation and reversal, as
/// `(a,b,…)` (the vertex Jacobi type of THEORY §4.3 for vertices).
pub fn jacobi_type(labels: &[u8]) -> String {
    crate::jacobi::VertexType::canonical(labels).to_string()
}

/// If a vertex class has the neighbourhood of a point on a Jacobi edge, the
/// edge's (key, canonical signature).
fn edge_equivalent(sig: &RawSignature) -> Option<(GroupKey, RawSignature)> {
    if sig.m() != 2 || sig.jacobi[0].label != sig.jacobi[1].label {
        return None;
    }
    let k = sig.jacobi[0].label;
    let (a, b) = (sig.regular[0].nodes(), sig.regular[1].nodes());
    let e = edge_signature(k, a, b).canonical();
    (e == *sig).then_some(((Kind::Edge, k as u32, 0), e))
}

/// The least edge degree whose edge entries include every `equivalent_to` of
/// the vertex entries up to `vertex_degree` ([`edge_equivalent`]): such a vertex
/// lies on two Jacobi edges `vp`, `vq` of one type `k`, and the link of `vp` is
/// the link of `p` in the vertex's link sphere, a cycle of at most `n − 1`
/// vertices with `2k` sign changes, so `2k ≤ n − 1` (degree 5 names `k = 2`,
/// degree 9 up to `k = 4`; `k = 1` is a regular edge and `k = 0`, the definite
/// edge, is in every catalogue). An enumeration with a smaller edge degree would
/// write references its file lacks (issue 27, item 13).
pub fn equivalent_edge_degree(vertex_degree: u32) -> u32 {
    match vertex_degree.saturating_sub(1) / 2 {
        k @ 2.. => 2 * k,
        _ => 0,
    }
}

/// Letters `a, b, …, z, aa, ab, …`.
fn letter(i: usize) -> String {
    let mut s = String::new();
    let mut i = i + 1;
    while i > 0 {
        i -= 1;
        s.insert(0, (b'a' + (i % 26) as u8) as char);
        i /= 26;
    }
    s
}

/// The names of classes grouped by base name, each group in its order: the base
/// name alone for a group of one, else followed by a letter `a, b, …`.
fn lettered<T>(by_name: BTreeMap<String, Vec<T>>) -> Vec<(String, T)> {
    let mut out = Vec::new();
    for (name, list) in by_name {
        let several = list.len() > 1;
        for (i, x) in list.into_iter().enumerate() {
            out.push((if several { format!("{name} {}", letter(i)) } else { name.clone() }, x));
        }
    }
    out
}

fn base_name(key: GroupKey, sig: &RawSignature) -> String {
    let sheets = sig.sheets();
    match key.0 {
        Kind::Edge => {
            if key.1 == 0 {
                "k=0: definite".to_string()
            } else {
                let (a, b) = (sheets[0].min(sheets[2]), sheets[0].max(sheets[2]));
                format!("k={}: {a}-{b}", key.1)
            }
        }
        Kind::Crossing => {
            let q: Vec<String> = (0..4).map(|i| sheets[2 * i].to_string()).collect();
            format!("({},{}): {}", key.1, key.2, q.join("-"))
        }
        Kind::Vertex => jacobi_type(&sig.labels()),
        _ => unreachable!("marked kinds are named by marked_base_name"),
    }
}

/// Names of the boundary kinds (docs/CATALOG.md, "Boundary kinds"): edges
/// `k=3: 0-1 +2 arcs` (circle counts `c_A-c_B` of the two sides, smaller first,
/// and `h` arcs on each side: Theorem B5's triple); crossings
/// `(k,m): a-b-c-d arcs p-q-r-s` (components and, of them, arcs per quadrant
/// `R0 … R3`); edges of `∂M` `b4: 2-1 arcs 1-1`, crossings with them
/// `(2,b3): …` (labels, then nodes and arcs per regular region, [`region_counts`]),
/// vertices meeting `∂M` `(0,b2) 1-2 arcs 1-1` (the vertex Jacobi type, then
/// the same counts).
fn marked_base_name(key: GroupKey, sig: &MarkedSignature) -> String {
    let count = |i: usize| sig.arcs_and_circles(i);
    match key.0 {
        Kind::EdgeBoundary => {
            let ((h, a), (_, b)) = (count(0), count(1));
            format!("k={}: {}-{} +{h} arc{}", key.1, a.min(b), a.max(b), if h == 1 { "" } else { "s" })
        }
        Kind::CrossingBoundary => format!("({},{}): {}", key.1, key.2, region_counts(sig)),
        Kind::BoundaryEdge => format!("b{}: {}", key.1, region_counts(sig)),
        Kind::BoundaryCrossing => format!(
            "({},{}): {}",
            crate::jacobi::label_text(key.1 as u8),
            crate::jacobi::label_text(key.2 as u8),
            region_counts(sig)
        ),
        _ => format!("{} {}", jacobi_type(&sig.graph.labels()), region_counts(sig)),
    }
}

/// `a-b-… arcs p-q-…`: the nodes of every regular region in walk order and, of
/// them, the arcs.
fn region_counts(sig: &MarkedSignature) -> String {
    let m = sig.regular_arcs.len();
    let all: Vec<String> = (0..m).map(|i| sig.regular_arcs[i].len().to_string()).collect();
    let arcs: Vec<String> = (0..m).map(|i| sig.arcs_and_circles(i).0.to_string()).collect();
    format!("{} arcs {}", all.join("-"), arcs.join("-"))
}

/// Builds the sealed catalogue of the closed kinds from tallies and certificates.
pub fn build(
    bounds: Bounds,
    part: Option<String>,
    tallies: &BTreeMap<GroupKey, Tally>,
    certificates: Certificates,
) -> Catalogue {
    build_marked(bounds, part, tallies, &BTreeMap::new(), certificates).expect("no marked classes to parse")
}

/// Builds the sealed catalogue from the closed kinds' tallies, the boundary
/// kinds' marked tallies (canonical marked text → counts) and the certificates.
/// Fails only on a marked text that does not parse (an internal error).
pub fn build_marked(
    bounds: Bounds,
    part: Option<String>,
    tallies: &BTreeMap<GroupKey, Tally>,
    marked: &BTreeMap<GroupKey, MarkedTally>,
    certificates: Certificates,
) -> Result<Catalogue> {
    // Names are assigned in order; the entries themselves (texts, hashes, the edge
    // equivalents' canonical forms) are built on all threads — at vertex degree 9
    // there are about a million.
    let mut named: Vec<(GroupKey, String, &RawSignature, &ClassCount)> = Vec::new();
    for (&key, tally) in tallies {
        // Group by base name to assign letters in canonical order.
        let mut by_name: BTreeMap<String, Vec<(&RawSignature, &ClassCount)>> = BTreeMap::new();
        for (sig, count) in tally.sorted() {
            by_name
                .entry(base_name(key, sig))
                .or_default()
                .push((sig, count));
        }
        named.extend(lettered(by_name).into_iter().map(|(name, (sig, count))| (key, name, sig, count)));
    }
    let mut entries: Vec<Entry> =
        named.into_par_iter().map(|(key, name, sig, count)| entry(key, name, sig, count)).collect();
    entries.extend(marked_entries(marked)?);
    entries.sort_by(|a, b| {
        (a.kind, a.k.or(a.n), a.m, &a.name, &a.signature.text).cmp(&(
            b.kind,
            b.k.or(b.n),
            b.m,
            &b.name,
            &b.signature.text,
        ))
    });
    // A part's transitions would name the part's ids, which `merge` renumbers and
    // then recomputes the transitions over the whole: computing them here (the
    // largest cost of a part after its enumeration) would be thrown away.
    if part.is_none() {
        super::simplify::add_transitions(&mut entries)?;
    }
    let mut cat = Catalogue {
        schema_version: SCHEMA_VERSION,
        generator: Generator {
            name: "reebcat".into(),
            version: env!("CARGO_PKG_VERSION").into(),
        },
        bounds,
        part,
        conventions: conventions_for(&bounds),
        certificates,
        entries,
        content_sha256: String::new(),
    };
    seal(&mut cat);
    Ok(cat)
}

/// The entries of the boundary kinds, letters per base name in order of marked
/// text as for the closed kinds. Their `signature.graph` is the graph of the
/// canonical marked form without marks; `class` hashes the marked text.
fn marked_entries(marked: &BTreeMap<GroupKey, MarkedTally>) -> Result<Vec<Entry>> {
    let mut out = Vec::new();
    for (&key, tally) in marked {
        let mut by_name: BTreeMap<String, Vec<(MarkedSignature, &str, &MarkedCount)>> = BTreeMap::new();
        for (text, count) in tally {
            let sig = MarkedSignature::from_text(text)
                .map_err(|e| Error::Internal(format!("marked class '{text}': {e}")))?;
            by_name.entry(marked_base_name(key, &sig)).or_default().push((sig, text, count));
        }
        out.extend(lettered(by_name).into_iter().map(|(name, (sig, text, count))| marked_entry(key, name, &sig, text, count)));
    }
    Ok(out)
}

fn marked_entry(key: GroupKey, name: String, sig: &MarkedSignature, text: &str, count: &MarkedCount) -> Entry {
    let label = |l: u32| crate::jacobi::label_text(l as u8);
    let (domain, k, m, n) = match key.0 {
        Kind::EdgeBoundary => (format!("edge type {} reaching the boundary", key.1), Some(key.1), None, None),
        Kind::CrossingBoundary => {
            (format!("crossing of edge types {} and {} reaching the boundary", key.1, key.2), Some(key.1), Some(key.2), None)
        }
        Kind::BoundaryEdge => (format!("edge of the boundary of type b{} (v_0 above)", key.1), Some(key.1), None, None),
        Kind::BoundaryCrossing => (
            format!("crossing of edges {} and {}, edges of the boundary with v_0 above", label(key.1), label(key.2)),
            Some(key.1),
            Some(key.2),
            None,
        ),
        // Vertex kinds: the link's canonical code (a sphere's, or a disk's).
        _ => (count.example.link.clone(), None, None, Some(key.1)),
    };
    Entry {
        id: entry_id_of_text(key, text),
        name,
        kind: key.0,
        k,
        m,
        n,
        jacobi_type: jacobi_type(&sig.graph.labels()),
        sheets: sig.graph.sheets(),
        orientable: count.orientable > 0,
        multiplicity: Multiplicity { orientable: count.orientable, non_orientable: count.non_orientable },
        class: class_id_of_text(text),
        equivalent_to: None,
        signature: Signature { text: text.to_string(), graph: sig.graph.clone() },
        representative: Representative {
            domain,
            dtp: count.example.dtp.clone(),
            pairing: partial_pairs_of(&count.example.pairing),
        },
        transitions: Vec::new(),
    }
}

/// The pairs of a partial pairing, each once in increasing order of its first
/// point; a point sent to `∂M` (its own partner, Lemma B1) as `[x, x]`.
pub fn partial_pairs_of(partner: &[u8]) -> Vec<[u8; 2]> {
    (0..partner.len()).filter(|&x| (x as u8) <= partner[x]).map(|x| [x as u8, partner[x]]).collect()
}

/// The partner array of [`partial_pairs_of`]'s pairs on `points` points; `None`
/// when they do not pair every point exactly once.
pub fn partner_of_pairs(pairs: &[[u8; 2]], points: usize) -> Option<Vec<u8>> {
    let mut o = vec![u8::MAX; points];
    for &[x, y] in pairs {
        let (xu, yu) = (x as usize, y as usize);
        if xu >= points || yu >= points || o[xu] != u8::MAX || o[yu] != u8::MAX {
            return None;
        }
        o[xu] = y;
        o[yu] = x;
    }
    o.iter().all(|&p| p != u8::MAX).then_some(o)
}

/// The conventions recorded in a file with these bounds: [`conventions`], and
/// for a catalogue with boundary kinds one more, on them (so files without them,
/// the split form of degree 9 among them, keep theirs).
pub fn conventions_for(bounds: &Bounds) -> Vec<String> {
    let mut c = conventions();
    if bounds.has_boundary_kinds() {
        c.push(BOUNDARY_CONVENTION.to_string());
    }
    let b = bounds;
    if b.boundary_edge_sides + b.boundary_crossing_points + b.vertex_boundary_degree + b.boundary_vertex_degree > 0 {
        c.push(BOUNDARY_SIMPLEX_CONVENTION.to_string());
    }
    c
}

/// The convention of the kinds of `∂M` and the vertices reaching it
/// (proofs/boundary.md, Lemmas B7–B11; docs/CATALOG.md), recorded only in files
/// that have them (so files with the interior boundary kinds only keep theirs).
pub const BOUNDARY_SIMPLEX_CONVENTION: &str = "kinds of the boundary: boundary_edge (k = j, the side changes along the edge's link path, j != 1; label b<j>), boundary_crossing (k <= m the Jacobi labels of the two edges, an interior type or 128 + j for an edge of the boundary, at least one; both with exit points), vertex_boundary (interior vertices of degree n whose outer fiber reaches the boundary; perfect pairings are the kind vertex) and boundary_vertex (vertices of the boundary of degree n, link a disk); edges of the boundary are taken with v_0 above (exchanging the sides is a symmetry of the walk); representatives: edges and crossings the partial pairing of the exit points (the first edge's points first), vertices the link's canonical code (a sphere's or a disk's) in domain, the DTP in dtp and the partial pairing of the exit triangles of that star; multiplicity counts raw configurations (labelled links x canonical DTPs x partial pairings for vertices) by orientability";

/// The convention of the boundary kinds (proofs/boundary.md, docs/CATALOG.md).
pub const BOUNDARY_CONVENTION: &str = "boundary kinds: edge_boundary and crossing_boundary are interior edges and crossings whose outer fiber reaches the mesh boundary (a partial outer pairing, a point sent to the boundary being its own partner, written [x,x] in representatives); signature.text is the canonical marked signature (an arc regular node followed by *, a Jacobi region with arcs by * and their node numbers; equivalence keeps the marks), signature.graph that graph without marks, class the hash of the marked text; crossings only when some exit-exit pair joins the edges; multiplicity counts the partial pairings with a point on the boundary, by orientability (only exit-exit pairs constrain it); transitions of every marked kind by the removal rule with marks (proofs/simplification.md): a touched region's singular node of interior label becomes an arc iff a remaining partner is one, one of label b<j> stays an arc; a touched region becomes regular only if every node's two partners carry its mark; a passing node left with a partner on one side only is not permitted; regular=true also for one arc sheet; a result is looked up by its canonical marked signature (without arcs: among the closed entries)";

/// The conventions recorded in every file.
pub fn conventions() -> Vec<String> {
    [
        "walk: clockwise around the singular point; regions R0, J0, R1, J1, ...; J_i lies between R_i and R_{i+1}",
        "signature text: each regular region as R[l-r,...] listing every regular node's partner in the Jacobi region before (l) and after (r) it; each Jacobi region as J<label>:<nodes>, followed by @<s> when it has more than one node, s being its singular node",
        "singular node: every Jacobi region has exactly one, the fiber component through the point of the edge crossed (graph field jacobi[i].singular); the other nodes pass through with one partner on each side; schema 1 predates the mark",
        "labels: Jacobi type of the edge crossed, 0 definite, k>=2 indefinite of type k",
        "equivalence: rotation by whole R-J steps, reversal of the walk, permutation of nodes within a region (the singular mark moves with its node); the canonical form is the minimum over the 2m rotations/reversals of a colour-refinement/individualisation labelling",
        "edges: R0 above, J0 the edge towards b, R1 below, J1 the edge towards a; classes by {cycles(A+O), cycles(B+O)} (pair swap, Lemma 7.3)",
        "crossings: e1 horizontal, e2 vertical; R0=(above,above), J0 on e1, R1=(below,above), J1 on e2, R2=(below,below), J2 on e1, R3=(above,below), J3 on e2; only crossings where some outer arc joins e1 to e2 are entries (otherwise the two singular fibers are separate Reeb space points), the others are counted as 'separated' in the certificates",
        "vertices: classes per vertex degree n; a vertex whose signature is that of a point on a Jacobi edge records the edge entry in equivalent_to",
        "transitions: removing the sheet R<region>.<node> of the canonical signature deletes that regular node, then the partnerless nodes of the two Jacobi regions it touched (a deleted singular node takes the region's singular point with it); a touched Jacobi region whose remaining nodes all have one partner on each side becomes regular and its neighbouring regular regions merge; a touched region that lost its singular node without becoming regular leaves no local neighbourhood (not permitted); result lists every entry with the resulting canonical signature, regular=true when a single regular sheet is left; permitted iff regular or result is non-empty",
        "multiplicity: raw configurations (labelled link sphere types x labelled canonical DTPs x outer pairings for vertices; outer pairings for edges and crossings), split by orientability of the outer pairing",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn entry(key: GroupKey, name: String, sig: &RawSignature, count: &ClassCount) -> Entry {
    let (k, m, n) = match key.0 {
        Kind::Edge | Kind::EdgeBoundary | Kind::BoundaryEdge => (Some(key.1), None, None),
        Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing => (Some(key.1), Some(key.2), None),
        Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => (None, None, Some(key.1)),
    };
    let equivalent_to = if key.0 == Kind::Vertex {
        edge_equivalent(sig).map(|(ek, es)| entry_id(ek, &es))
    } else {
        None
    };
    Entry {
        id: entry_id(key, sig),
        name,
        kind: key.0,
        k,
        m,
        n,
        jacobi_type: jacobi_type(&sig.labels()),
        sheets: sig.sheets(),
        orientable: count.orientable > 0,
        multiplicity: Multiplicity {
            orientable: count.orientable,
            non_orientable: count.non_orientable,
        },
        class: class_id(sig),
        equivalent_to,
        signature: Signature {
            text: sig.to_text(),
            graph: sig.clone(),
        },
        representative: Representative {
            domain: count.example.domain.clone(),
            dtp: count.example.range.clone(),
            pairing: count.example.pairing.clone(),
        },
        transitions: Vec::new(),
    }
}

/// What is wrong with an entry whose fields derived from its signature are not
/// those the enumeration derives ([`entry`], [`marked_entry`]): id and class
/// (hashes of the kind, parameters and signature text), Jacobi type, sheets and
/// `equivalent_to`; `None` when they all agree. A file's hash proves only that it
/// is unchanged since it was sealed, and a shard's hash in its manifest not even
/// that, so loaders of the split form re-derive these ([`check_derived`]), as
/// `catalog merge` does for its parts (`partition`, which also recomputes the
/// canonical form: reading the vertex shards up to degree 9 takes 17 s on two
/// cores, these checks 5 s more, the canonical forms would add 28 s, and a graph
/// that is not canonical can only make queries miss it).
pub fn derived_mismatch(e: &Entry) -> Option<&'static str> {
    let key = group_key(e);
    let sig = &e.signature.graph;
    let (id, class, equivalent_to) = if e.kind.is_marked() {
        // Loading checked that the marked text is canonical and its graph is `sig`.
        let text = &e.signature.text;
        (entry_id_of_text(key, text), class_id_of_text(text), None)
    } else {
        let equivalent_to =
            if e.kind == Kind::Vertex { edge_equivalent(sig).map(|(ek, es)| entry_id(ek, &es)) } else { None };
        (entry_id(key, sig), class_id(sig), equivalent_to)
    };
    if e.id != id || e.class != class {
        Some("its id or class is not that of its signature")
    } else if e.jacobi_type != jacobi_type(&sig.labels()) || e.sheets != sig.sheets() {
        Some("its Jacobi type or sheets are not those of its signature")
    } else if e.equivalent_to != equivalent_to {
        Some("its equivalent_to is not the edge entry of its signature")
    } else {
        None
    }
}

/// Checks [`derived_mismatch`] for every entry and that the names are those the
/// enumeration gives (base name of the signature, then letters in canonical
/// order); `entries` must hold every entry of each kind and parameters it has
/// (a shard does). Errors name the entry. Complexity: two SHA-256 and a sort,
/// O(N log N) for N entries, on all threads (5 s for the 518,000 vertex entries up
/// to degree 9 on two cores).
pub fn check_derived(entries: &[Entry]) -> std::result::Result<(), String> {
    let bad = entries.par_iter().enumerate().find_map_first(|(i, e)| derived_mismatch(e).map(|m| (i, m)));
    if let Some((i, m)) = bad {
        return Err(format!("entry {i} ({}): {m} (the entry was edited)", entries[i].id));
    }
    let names = expected_names(entries)?;
    match entries.iter().zip(&names).position(|(e, n)| e.name != *n) {
        Some(i) => Err(format!(
            "entry {i} ({}): named '{}', but its signature's name is '{}' (the entry was edited)",
            entries[i].id, entries[i].name, names[i]
        )),
        None => Ok(()),
    }
}

/// The name [`build_marked`] gives each of `entries` (whole groups).
fn expected_names(entries: &[Entry]) -> std::result::Result<Vec<String>, String> {
    let bases: Vec<(GroupKey, String)> = entries
        .par_iter()
        .map(|e| Ok((group_key(e), base_name_of(e)?)))
        .collect::<std::result::Result<_, String>>()?;
    // Letters follow the canonical graph (closed kinds, `Tally::sorted`) or the
    // marked text (a `MarkedTally`'s order).
    let order = |a: usize, b: usize| {
        let (x, y) = (&entries[a].signature, &entries[b].signature);
        if entries[a].kind.is_marked() { x.text.cmp(&y.text) } else { x.graph.cmp(&y.graph) }
    };
    Ok(letter_names(&bases, &order))
}

/// The base name of an entry's class (before any letter): from its signature
/// graph, or for a marked kind from its marked text.
pub fn base_name_of(e: &Entry) -> std::result::Result<String, String> {
    let key = group_key(e);
    if !e.kind.is_marked() {
        return Ok(base_name(key, &e.signature.graph));
    }
    let sig = MarkedSignature::from_text(&e.signature.text).map_err(|m| format!("entry {}: {m}", e.id))?;
    Ok(marked_base_name(key, &sig))
}

/// Whether an entry's name is its base name ([`base_name_of`]), alone or with a
/// letter `a, b, …` (which one depends on the other entries of its group, so one
/// entry alone shows no more; [`check_derived`] checks the letters of a whole
/// shard).
pub fn has_its_base_name(e: &Entry) -> std::result::Result<bool, String> {
    let base = base_name_of(e)?;
    Ok(match e.name.strip_prefix(base.as_str()) {
        Some("") => true,
        Some(rest) => rest.strip_prefix(' ').is_some_and(|l| !l.is_empty() && l.bytes().all(|c| c.is_ascii_lowercase())),
        None => false,
    })
}

/// The names [`build_marked`] gives classes of group keys and base names `bases`:
/// per group and base name in the order `order` (of indexes into `bases`), the
/// base name alone for one class, else followed by the letters `a, b, …`.
pub fn letter_names(bases: &[(GroupKey, String)], order: &dyn Fn(usize, usize) -> std::cmp::Ordering) -> Vec<String> {
    let mut groups: BTreeMap<GroupKey, BTreeMap<&str, Vec<usize>>> = BTreeMap::new();
    for (i, (key, base)) in bases.iter().enumerate() {
        groups.entry(*key).or_default().entry(base.as_str()).or_default().push(i);
    }
    let mut names = vec![String::new(); bases.len()];
    for by_name in groups.into_values() {
        let by_name: BTreeMap<String, Vec<usize>> = by_name
            .into_iter()
            .map(|(base, mut v)| {
                v.sort_by(|&a, &b| order(a, b));
                (base.to_string(), v)
            })
            .collect();
        for (name, i) in lettered(by_name) {
            names[i] = name;
        }
    }
    names
}

/// An entry's tally key: `(kind, k, 0)`, `(kind, k, m)`, `(vertex, n, 0)`.
pub fn group_key(e: &Entry) -> GroupKey {
    match e.kind {
        Kind::Edge | Kind::EdgeBoundary | Kind::BoundaryEdge => (e.kind, e.k.unwrap_or(0), 0),
        Kind::Crossing | Kind::CrossingBoundary | Kind::BoundaryCrossing => (e.kind, e.k.unwrap_or(0), e.m.unwrap_or(0)),
        Kind::Vertex | Kind::VertexBoundary | Kind::BoundaryVertex => (e.kind, e.n.unwrap_or(0), 0),
    }
}

/// The marked tallies of a catalogue's boundary entries (their representatives
/// as partner arrays).
pub fn marked_tallies_of(cat: &Catalogue) -> Result<BTreeMap<GroupKey, MarkedTally>> {
    let mut t: BTreeMap<GroupKey, MarkedTally> = BTreeMap::new();
    for e in cat.entries.iter().filter(|e| e.kind.is_marked()) {
        let key = group_key(e);
        let pairing = partner_of_pairs(&e.representative.pairing, points_of_pairs(&e.representative.pairing))
            .ok_or_else(|| Error::Catalog(format!("entry {}: its representative is no partial pairing", e.id)))?;
        let (link, dtp) = match e.kind {
            Kind::VertexBoundary | Kind::BoundaryVertex => (e.representative.domain.clone(), e.representative.dtp.clone()),
            _ => (String::new(), String::new()),
        };
        let c = MarkedCount {
            orientable: e.multiplicity.orientable,
            non_orientable: e.multiplicity.non_orientable,
            example: crate::enumerate::MarkedExample { link, dtp, pairing },
        };
        crate::enumerate::add_marked(t.entry(key).or_default(), e.signature.text.clone(), c);
    }
    Ok(t)
}

/// The number of points [`partial_pairs_of`]'s pairs cover (a point sent to `∂M`
/// once, a pair twice).
pub fn points_of_pairs(pairs: &[[u8; 2]]) -> usize {
    pairs.iter().map(|[x, y]| if x == y { 1 } else { 2 }).sum()
}

/// The tallies a catalogue's closed entries were built from.
pub fn tallies_of(cat: &Catalogue) -> BTreeMap<GroupKey, Tally> {
    let mut t: BTreeMap<GroupKey, Tally> = BTreeMap::new();
    for e in cat.entries.iter().filter(|e| !e.kind.is_marked()) {
        let tally = t.entry(group_key(e)).or_default();
        let ex = Example {
            domain: e.representative.domain.clone(),
            range: e.representative.dtp.clone(),
            pairing: e.representative.pairing.clone(),
        };
        tally.add_canonical(
            e.signature.graph.clone(),
            e.multiplicity.orientable,
            true,
            || ex.clone(),
        );
        tally.add_canonical(
            e.signature.graph.clone(),
            e.multiplicity.non_orientable,
            false,
            || ex,
        );
    }
    t
}

/// Merges the parts of a split run into the catalogue a single run would write.
pub fn merge(parts: &[Catalogue]) -> Result<Catalogue> {
    let first = parts
        .first()
        .ok_or_else(|| Error::Input("nothing to merge".into()))?;
    let mut tallies: BTreeMap<GroupKey, Tally> = BTreeMap::new();
    let mut marked: BTreeMap<GroupKey, MarkedTally> = BTreeMap::new();
    let mut certs = Certificates::default();
    let mut seen_parts = Vec::new();
    for p in parts {
        if p.bounds != first.bounds {
            return Err(Error::Input(
                "the parts were run with different bounds".into(),
            ));
        }
        seen_parts.push(p.part.clone().unwrap_or_else(|| "1/1".into()));
        for (k, t) in tallies_of(p) {
            tallies.entry(k).or_default().merge(t);
        }
        for (k, t) in marked_tallies_of(p)? {
            let into = marked.entry(k).or_default();
            for (text, c) in t {
                crate::enumerate::add_marked(into, text, c);
            }
        }
        certs.boundary_edge.extend(p.certificates.boundary_edge.iter().cloned());
        certs.boundary_crossing.extend(p.certificates.boundary_crossing.iter().cloned());
        certs.vertex_boundary.extend(p.certificates.vertex_boundary.iter().cloned());
        certs.boundary_vertex.extend(p.certificates.boundary_vertex.iter().cloned());
        certs.edge_boundary.extend(p.certificates.edge_boundary.iter().cloned());
        certs.crossing_boundary.extend(p.certificates.crossing_boundary.iter().cloned());
        certs.edges.extend(p.certificates.edges.iter().cloned());
        certs
            .crossings
            .extend(p.certificates.crossings.iter().cloned());
        for v in &p.certificates.vertices {
            match certs.vertices.iter_mut().find(|x| x.n == v.n) {
                Some(x) => merge_vertex_cert(x, v),
                None => certs.vertices.push(v.clone()),
            }
        }
    }
    check_parts(&seen_parts)?;
    // Classes with zero weight are artefacts of the split bookkeeping.
    for t in tallies.values_mut() {
        t.classes.retain(|_, c| c.orientable + c.non_orientable > 0);
    }
    certs.edges.sort_by_key(|c| c.k);
    certs.crossings.sort_by_key(|c| (c.k, c.m));
    certs.vertices.sort_by_key(|c| c.n);
    certs.edge_boundary.sort_by_key(|c| c.k);
    certs.crossing_boundary.sort_by_key(|c| (c.k, c.m));
    crate::enumerate::sort_boundary_certificates(&mut certs);
    build_marked(first.bounds, None, &tallies, &marked, certs)
}

/// Extends `base` by what `new` enumerates beyond it: higher vertex degrees (a
/// degree enumerated on its own, `--edge-degree 0 --crossing-type 0`) and the
/// sites of the boundary kinds beyond `base`'s bounds (the kinds of `∂M` and the
/// vertices reaching it, enumerated with the closed bounds at their least) — how
/// such runs join the published catalogue without re-running it. Whatever both
/// cover must agree class by class and multiplicity by multiplicity, with equal
/// certificates (a cross-check of the two runs, which may use different methods);
/// the closed edges and crossings are the base's (`new` may not go beyond them).
/// Names, letters and transitions are recomputed over the whole result as a single
/// run would; the entries of `base` keep their ids (ids depend on kind, parameters
/// and canonical text only).
pub fn extend(base: &Catalogue, new: &Catalogue) -> Result<Catalogue> {
    let (b, nb) = (base.bounds, new.bounds);
    if base.part.is_some() || new.part.is_some() {
        return Err(Error::Input("merge the parts of a split run first (catalog merge)".into()));
    }
    if nb.edge_degree > b.edge_degree || nb.crossing_type > b.crossing_type {
        return Err(Error::Input(format!(
            "the new catalogue's edge degree {} or crossing type {} goes beyond the base's {} and {}: extend adds vertex degrees and boundary kinds only",
            nb.edge_degree, nb.crossing_type, b.edge_degree, b.crossing_type
        )));
    }
    let bounds = Bounds {
        vertex_degree: b.vertex_degree.max(nb.vertex_degree),
        edge_boundary_type: b.edge_boundary_type.max(nb.edge_boundary_type),
        crossing_boundary_points: b.crossing_boundary_points.max(nb.crossing_boundary_points),
        boundary_edge_sides: b.boundary_edge_sides.max(nb.boundary_edge_sides),
        boundary_crossing_points: b.boundary_crossing_points.max(nb.boundary_crossing_points),
        vertex_boundary_degree: b.vertex_boundary_degree.max(nb.vertex_boundary_degree),
        boundary_vertex_degree: b.boundary_vertex_degree.max(nb.boundary_vertex_degree),
        ..b
    };
    if bounds == b {
        return Err(Error::Input(format!(
            "the new catalogue (bounds {nb:?}) goes beyond the base (bounds {b:?}) in no vertex degree or boundary kind"
        )));
    }
    let mut tallies = tallies_of(base);
    let counts = |t: &Tally| -> BTreeMap<RawSignature, (u64, u64)> {
        t.classes.iter().map(|(s, c)| (s.clone(), (c.orientable, c.non_orientable))).collect()
    };
    for (key, t) in tallies_of(new) {
        if key.0 != Kind::Vertex {
            continue;
        }
        if key.1 <= b.vertex_degree {
            let same = tallies.get(&key).is_some_and(|bt| counts(bt) == counts(&t));
            if !same {
                return Err(Error::Catalog(format!(
                    "vertex degree {}: the two catalogues disagree on classes or multiplicities",
                    key.1
                )));
            }
        } else {
            tallies.insert(key, t);
        }
    }
    let mut marked = marked_tallies_of(base)?;
    let marked_counts = |t: &MarkedTally| -> BTreeMap<String, (u64, u64)> {
        t.iter().map(|(s, c)| (s.clone(), (c.orientable, c.non_orientable))).collect()
    };
    for (key, t) in marked_tallies_of(new)? {
        let site = Entry::<RawSignature>::site_of_key(key);
        if b.contains(&site) {
            let same = marked.get(&key).is_some_and(|bt| marked_counts(bt) == marked_counts(&t));
            if !same {
                return Err(Error::Catalog(format!("{site}: the two catalogues disagree on classes or multiplicities")));
            }
        } else {
            marked.insert(key, t);
        }
    }
    let mut certs = base.certificates.clone();
    for v in &new.certificates.vertices {
        match base.certificates.vertices.iter().find(|x| x.n == v.n) {
            Some(x) if x != v => {
                return Err(Error::Catalog(format!("vertex degree {}: the two catalogues' certificates differ", v.n)))
            }
            Some(_) => {}
            None => certs.vertices.push(v.clone()),
        }
    }
    certs.vertices.sort_by_key(|c| c.n);
    let (c, n) = (&mut certs, &new.certificates);
    join_rows(&mut c.edge_boundary, &n.edge_boundary, |x| x.k, "edge_boundary")?;
    join_rows(&mut c.crossing_boundary, &n.crossing_boundary, |x| (x.k, x.m), "crossing_boundary")?;
    join_rows(&mut c.boundary_edge, &n.boundary_edge, |x| x.j, "boundary_edge")?;
    join_rows(&mut c.boundary_crossing, &n.boundary_crossing, |x| (x.a, x.b), "boundary_crossing")?;
    join_rows(&mut c.vertex_boundary, &n.vertex_boundary, |x| x.n, "vertex_boundary")?;
    join_rows(&mut c.boundary_vertex, &n.boundary_vertex, |x| x.n, "boundary_vertex")?;
    build_marked(bounds, None, &tallies, &marked, certs)
}

/// Adds the certificate rows of `new` to `rows` (sorted by `key`); a row both
/// have must be equal.
fn join_rows<T: Clone + PartialEq, K: Ord + std::fmt::Debug>(
    rows: &mut Vec<T>,
    new: &[T],
    key: impl Fn(&T) -> K,
    what: &str,
) -> Result<()> {
    for r in new {
        match rows.iter().find(|x| key(x) == key(r)) {
            Some(x) if x != r => {
                return Err(Error::Catalog(format!("{what} {:?}: the two catalogues' certificates differ", key(r))))
            }
            Some(_) => {}
            None => rows.push(r.clone()),
        }
    }
    rows.sort_by_key(|x| key(x));
    Ok(())
}

fn merge_vertex_cert(x: &mut VertexCert, v: &VertexCert) {
    x.raw_configurations += v.raw_configurations;
    x.jacobi_free += v.jacobi_free;
    x.jacobi_free_multi_component += v.jacobi_free_multi_component;
    x.regular_ray_violations += v.regular_ray_violations;
    for s in &v.per_sphere {
        match x.per_sphere.iter_mut().find(|y| y.sphere == s.sphere) {
            Some(y) => {
                y.dtp_orbits += s.dtp_orbits;
                y.dtp_orbit_sum += s.dtp_orbit_sum;
                y.raw_configurations += s.raw_configurations;
            }
            None => x.per_sphere.push(s.clone()),
        }
    }
    x.per_sphere.sort_by(|a, b| a.sphere.cmp(&b.sphere));
}

/// The parts must be exactly `1/N … N/N`.
fn check_parts(parts: &[String]) -> Result<()> {
    let parsed: Vec<(u32, u32)> = parts
        .iter()
        .map(|p| crate::enumerate::parse_part(p))
        .collect::<Result<_>>()?;
    let n = parsed[0].1;
    let mut got: Vec<u32> = parsed
        .iter()
        .map(|&(i, nn)| if nn == n { i } else { 0 })
        .collect();
    got.sort_unstable();
    if got != (1..=n).collect::<Vec<_>>() {
        return Err(Error::Input(format!(
            "merge needs parts 1/{n} … {n}/{n} exactly once each; got {}",
            parts.join(", ")
        )));
    }
    Ok(())
}
