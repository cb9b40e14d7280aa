//! The 2-sheets without the all-edges arrangement (THEORY §9.3, "the method that
//! scales"): arrange only the Jacobi edges (and a few regular *connector* edges
//! that make the drawing connected), and carry fiber components across the
//! crossings of regular edges by *markers*, one triangle per component.
//!
//! **Lemma (markers).** Along a path of the range that crosses images of regular
//! edges only, a fiber component can be followed by one triangle `τ` of it: `τ`
//! stays in the fiber until the path crosses the image of one of its edges `r`
//! on the side of its third vertex; there the component is the one component that
//! meets `star(r)` on each side (`r` is regular, THEORY §9.3), so any triangle
//! `(r, w')` with `w'` on the side entered follows it. Every component of the fiber
//! at the path's start arrives as the component of its marker at the end.
//!
//! **The traversal.** `A'` is the arrangement of the Jacobi edges `J` and the
//! connectors `S` (the edges of shortest mesh paths joining the components of `J`'s
//! endpoints, so `A'` is connected). Every half-edge `h` of `A'` has the sample of
//! [`Arrangement::left_of`], with its fiber computed over the tetrahedra a grid of
//! bounding boxes names; nodes are `(h, component)`. For every `h`:
//! 1. the markers of its sample's components are carried along `h` to its end,
//!    crossing the regular edges whose images cross `h`'s edge between `h`'s nodes
//!    (found by [`crossings_where`] and ordered by [`sort_along`]);
//! 2. *across* `h` at its end, against the sample of its twin: a connector is
//!    regular, so every marker (moved across `h`'s edge if it is in its star) names
//!    its component on the other side; for a Jacobi edge `e` a component is in
//!    `star(e)`'s part iff its marker is a triangle of `star(e)` or lands in a
//!    component meeting `star(e)` on the other side, the others continue, and one
//!    such component on each side are glued (the rule of §9.3);
//! 3. *round* the end node, clockwise from `h` to the next half-edge of its face,
//!    crossing the regular edges that leave a vertex image in between, the markers
//!    name their components in the next half-edge's sample.
//!
//! Step 3 links the samples round every face of `A'` (and round a face that is not
//! simply connected it finds the monodromy, as a union); step 2 is the rule of the
//! definition on the arcs of Jacobi edges; regular arcs of the all-edges
//! arrangement are never faces here, they are crossed by markers. So the classes
//! are the definition's sheets restricted to the faces next to `A'`, and every
//! sheet has such a face (its region is bounded, and every face of `A'` with a
//! fiber has a boundary half-edge): `tests/reeb_space.rs` compares the two on
//! random meshes, closed and with boundary.
//!
//! Complexity: the arrangement of `J ∪ S`; one fiber per half-edge of `A'`
//! (output-sensitive: the tetrahedra of the grid cell); one marker step per
//! crossing of a Jacobi or connector edge with a regular edge, and per edge
//! leaving a vertex image of `A'`.

use std::borrow::Cow;
use std::collections::{HashMap, VecDeque};

use rayon::prelude::*;

use crate::bivariate::crossing::crossings_where;
use crate::bivariate::exact::{Probe, SymVec};
use crate::bivariate::fiber::{fiber_near, BaseStar, BivariateMesh, UnionFind};
use crate::error::{Error, Result};
use crate::mesh::Complex;
use crate::predicates::Sign;

use super::arrangement::{sort_ccw, sort_along, Arrangement, Node};
use super::sheets::{components_of, Component};
use super::tet_grid::TetGrid;
use super::walk::Sectors;

/// The sheets found by the traversal.
pub struct Traversal {
    /// The arrangement of the Jacobi and connector edges.
    pub arr: Arrangement,
    /// Per half-edge of `arr`: the components of its sample's fiber.
    pub fibers: Vec<Vec<Component>>,
    /// Per half-edge, the number of its first node.
    pub offset: Vec<usize>,
    /// Per node `(h, c)`, its sheet (numbered in order of first node).
    pub sheet: Vec<u32>,
    pub n_sheets: usize,
    /// The connector edges added to the Jacobi edges.
    pub connectors: Vec<u32>,
    grid: TetGrid,
    /// Per vertex image of the arrangement: every mesh edge leaving it, counterclockwise.
    rotations: HashMap<u32, Vec<u32>>,
}

impl Traversal {
    /// The sheet of component `c` of half-edge `h`'s sample.
    pub fn of(&self, h: u32, c: usize) -> u32 {
        self.sheet[self.offset[h as usize] + c]
    }

    /// The sectors round node `n` of the arrangement for the walk
    /// ([`super::walk`]): at a crossing its four half-edges; at a vertex image
    /// every edge leaving it, the sector left of an edge that is not arranged
    /// sampled just past it (`F(v) + ε(F(w) − F(v))`, then to the left) with
    /// sheets unknown there — every region of the walk begins left of a Jacobi
    /// edge, which is arranged.
    pub fn sectors(&self, mesh: &BivariateMesh, n: u32) -> Result<Sectors<'_>> {
        let arr = &self.arr;
        let Node::Vertex(v) = arr.nodes[n as usize] else {
            return Ok(super::walk::arrangement_sectors(arr, n, &|h| &self.fibers[h as usize], &|h, c| self.of(h, c)));
        };
        let cx = mesh.complex();
        let exact = mesh.exact();
        let mut out = Sectors { edges: Vec::new(), fibers: Vec::new(), sheets: Vec::new() };
        let base = Probe::vertex(exact, v);
        let mut star: Option<BaseStar> = None;
        for &e in &self.rotations[&v] {
            out.edges.push(e);
            match arr.rotation[n as usize].iter().find(|&&h| arr.half_edges[h as usize].edge == e) {
                Some(&h) => {
                    out.fibers.push(Cow::Borrowed(&self.fibers[h as usize][..]));
                    out.sheets.push(Some((0..self.fibers[h as usize].len()).map(|c| self.of(h, c)).collect()));
                }
                None => {
                    let dir = SymVec::from_to(exact, v, other_end(cx, e, v));
                    let probe = base.offset(dir.clone()).offset(dir.perp_ccw());
                    let star = star.get_or_insert_with(|| BaseStar::new(mesh, &base, &self.grid.candidates(base.approx())));
                    out.fibers.push(Cow::Owned(slim(components_of(cx, &fiber_near(mesh, &probe, star), &probe)?)));
                    out.sheets.push(None);
                }
            }
        }
        Ok(out)
    }
}

/// Every mesh edge leaving vertex `v`, counterclockwise round `F(v)`.
fn full_rotation(mesh: &BivariateMesh, v: u32) -> Vec<u32> {
    let cx = mesh.complex();
    let edges = cx.vertex_edges(v).to_vec();
    let far: Vec<u32> = edges.iter().map(|&e| other_end(cx, e, v)).collect();
    sort_ccw(mesh.exact(), v, &far).into_iter().map(|i| edges[i]).collect()
}

/// The end of edge `e` other than `v`.
fn other_end(cx: &Complex, e: u32, v: u32) -> u32 {
    let [a, b] = cx.edges()[e as usize];
    if a == v {
        b
    } else {
        a
    }
}

/// Edges of shortest mesh paths that join the components of the graph of
/// `jacobi` edges (a multi-source breadth-first search from their endpoints,
/// then Kruskal over the edges where two searches meet): with them the images
/// form one connected drawing.
pub fn connectors(cx: &Complex, jacobi: &[u32]) -> Vec<u32> {
    let n = cx.n_vertices();
    let mut uf = UnionFind::new(n);
    let mut dist = vec![u32::MAX; n];
    let mut parent = vec![u32::MAX; n]; // the edge towards the source
    let mut queue = VecDeque::new();
    for &e in jacobi {
        let [a, b] = cx.edges()[e as usize];
        uf.union(a, b);
        for v in [a, b] {
            if dist[v as usize] == u32::MAX {
                dist[v as usize] = 0;
                queue.push_back(v);
            }
        }
    }
    while let Some(v) = queue.pop_front() {
        for &e in cx.vertex_edges(v) {
            let [a, b] = cx.edges()[e as usize];
            let w = if a == v { b } else { a };
            if dist[w as usize] == u32::MAX {
                dist[w as usize] = dist[v as usize] + 1;
                parent[w as usize] = e;
                queue.push_back(w);
            }
        }
    }
    // The source component of every reached vertex.
    let mut order: Vec<u32> = (0..n as u32).filter(|&v| dist[v as usize] != u32::MAX).collect();
    order.sort_by_key(|&v| dist[v as usize]);
    let mut source = vec![u32::MAX; n];
    for &v in &order {
        source[v as usize] = if dist[v as usize] == 0 {
            v
        } else {
            let [a, b] = cx.edges()[parent[v as usize] as usize];
            source[(if a == v { b } else { a }) as usize]
        };
    }
    let mut meeting: Vec<(u32, u32)> = (0..cx.n_edges() as u32)
        .filter_map(|e| {
            let [a, b] = cx.edges()[e as usize];
            let (da, db) = (dist[a as usize], dist[b as usize]);
            (da != u32::MAX && db != u32::MAX).then_some((da + db, e))
        })
        .collect();
    meeting.sort_unstable();
    let mut out = Vec::new();
    for (_, e) in meeting {
        let [a, b] = cx.edges()[e as usize];
        let (sa, sb) = (source[a as usize], source[b as usize]);
        if uf.find(sa) == uf.find(sb) {
            continue;
        }
        uf.union(sa, sb);
        out.push(e);
        for mut v in [a, b] {
            while dist[v as usize] > 0 {
                let pe = parent[v as usize];
                out.push(pe);
                let [x, y] = cx.edges()[pe as usize];
                v = if x == v { y } else { x };
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out.retain(|e| !jacobi.contains(e));
    out
}

/// Fiber components as the traversal keeps them: triangles only (the
/// tetrahedra are the definition's domain regions; here they would be most of
/// the memory).
fn slim(mut comps: Vec<Component>) -> Vec<Component> {
    for c in &mut comps {
        c.tets = Vec::new();
        c.triangles.shrink_to_fit();
    }
    comps
}

/// Moves the markers across the image of regular edge `r = cd` from the side
/// `leaving` of its line (the sign of `orient(c, d, ·)`): a marker `(c, d, w)` with
/// `w` on that side is replaced by a triangle `(c, d, w')` on the other (Lemma).
fn cross(mesh: &BivariateMesh, markers: &mut [u32], r: u32, leaving: Sign) -> Result<()> {
    let cx = mesh.complex();
    let [c, d] = cx.edges()[r as usize];
    let third = |t: u32| {
        let tri = cx.triangles()[t as usize];
        (tri.contains(&c) && tri.contains(&d)).then(|| tri.into_iter().find(|&x| x != c && x != d).unwrap_or(c))
    };
    for m in markers.iter_mut() {
        let Some(w) = third(*m) else { continue };
        if mesh.exact().orient(c, d, w) != leaving {
            continue;
        }
        let next = cx.edge_tets(r as usize).iter().find_map(|&t| {
            cx.tet_triangles()[t as usize]
                .iter()
                .copied()
                .find(|&tr| third(tr).is_some_and(|w2| mesh.exact().orient(c, d, w2) == leaving.flip()))
        });
        *m = next.ok_or_else(|| {
            Error::Internal(format!("crossing the image of edge {c}-{d}: no triangle of its star on the side entered"))
        })?;
    }
    Ok(())
}

/// The component of `fibers` holding triangle `t`.
fn component_of(comps: &[Component], t: u32) -> Option<usize> {
    comps.iter().position(|c| c.triangles.binary_search(&t).is_ok())
}

/// The sheets of `mesh`'s map by the traversal (module doc); `label(e)` is the
/// Jacobi label of edge `e` (`None`: regular).
pub fn traverse(mesh: &BivariateMesh, label: &(dyn Fn(u32) -> Option<u8> + Sync)) -> Result<Traversal> {
    let cx = mesh.complex();
    let exact = mesh.exact();
    let jacobi: Vec<u32> = (0..cx.n_edges() as u32).filter(|&e| label(e).is_some()).collect();
    let connectors = connectors(cx, &jacobi);
    let mut arranged: Vec<u32> = jacobi.iter().chain(&connectors).copied().collect();
    arranged.sort_unstable();
    let mut in_arr = vec![false; cx.n_edges()];
    for &e in &arranged {
        in_arr[e as usize] = true;
    }
    let arr = Arrangement::new(mesh, &arranged)?;
    // Crossings of arranged edges with regular ones: the marker events.
    let all: Vec<u32> = (0..cx.n_edges() as u32).collect();
    let events = crossings_where(mesh, &all, &|a, b| in_arr[a as usize] != in_arr[b as usize]);
    // Per arranged edge, the regular edges crossing it; their crossing points are
    // built edge by edge below (a `Probe` is large: never all of them at once).
    let mut on_edge: HashMap<u32, Vec<u32>> = HashMap::new();
    for c in &events {
        let (e, r) = if in_arr[c.e1 as usize] { (c.e1, c.e2) } else { (c.e2, c.e1) };
        on_edge.entry(e).or_default().push(r);
    }
    drop(events);
    // Per arc (forward half-edge / 2): its regular crossings in order a → b.
    let n_arcs = arr.half_edges.len() / 2;
    let mut runs: Vec<(u32, usize, usize)> = Vec::new();
    let mut arc = 0;
    while arc < n_arcs {
        let e = arr.half_edges[2 * arc].edge;
        let first = arc;
        while arc < n_arcs && arr.half_edges[2 * arc].edge == e {
            arc += 1;
        }
        runs.push((e, first, arc));
    }
    let per_run: Vec<Vec<Vec<u32>>> = runs
        .par_iter()
        .map(|&(e, first, end)| -> Result<Vec<Vec<u32>>> {
            let [a, b] = cx.edges()[e as usize];
            // Arrangement nodes inside the edge, with the regular crossings, in order.
            let mut items: Vec<(Option<u32>, Probe, [u32; 2])> = Vec::new();
            for x in first + 1..end {
                let node = arr.half_edges[2 * x].origin;
                let Node::Crossing { e1, e2 } = arr.nodes[node as usize] else {
                    return Err(Error::Internal("arrangement: a vertex inside an edge".into()));
                };
                let other = if e1 == e { e2 } else { e1 };
                items.push((None, arr.node_probe(exact, node), cx.edges()[other as usize]));
            }
            for &r in on_edge.get(&e).map_or(&[][..], |v| v.as_slice()) {
                let [p, q] = cx.edges()[r as usize];
                items.push((Some(r), Probe::crossing(exact, a, b, p, q)?, [p, q]));
            }
            let probes: Vec<&Probe> = items.iter().map(|i| &i.1).collect();
            let lines: Vec<[u32; 2]> = items.iter().map(|i| i.2).collect();
            let mut out = vec![Vec::new(); end - first];
            let mut k = 0;
            for i in sort_along(exact, a, &probes, &lines) {
                match items[i].0 {
                    None => k += 1,
                    Some(r) => out[k].push(r),
                }
            }
            Ok(out)
        })
        .collect::<Result<_>>()?;
    drop(on_edge);
    let arc_events: Vec<Vec<u32>> = per_run.into_iter().flatten().collect();
    // Fibers at every half-edge's sample.
    let grid = TetGrid::new(mesh);
    // The samples of the half-edges leaving one node share its base: its star
    // and edge signs are found once ([`BaseStar`]).
    let per_node: Vec<Vec<(u32, Vec<Component>)>> = (0..arr.nodes.len() as u32)
        .into_par_iter()
        .map(|n| -> Result<Vec<(u32, Vec<Component>)>> {
            let base = arr.node_probe(exact, n);
            let star = BaseStar::new(mesh, &base, &grid.candidates(base.approx()));
            arr.rotation[n as usize]
                .iter()
                .map(|&h| {
                    let probe = arr.left_of(mesh, h);
                    Ok((h, slim(components_of(cx, &fiber_near(mesh, &probe, &star), &probe)?)))
                })
                .collect()
        })
        .collect::<Result<_>>()?;
    let mut fibers: Vec<Vec<Component>> = vec![Vec::new(); arr.half_edges.len()];
    for (h, comps) in per_node.into_iter().flatten() {
        fibers[h as usize] = comps;
    }
    let mut offset = Vec::with_capacity(fibers.len());
    let mut n = 0usize;
    for f in &fibers {
        offset.push(n);
        n += f.len();
    }
    // The full counterclockwise rotation of every vertex node of A', sorted once
    // (step 3 and the walks read it).
    let rotations: HashMap<u32, Vec<u32>> = arr
        .nodes
        .par_iter()
        .filter_map(|n| match *n {
            Node::Vertex(v) => Some((v, full_rotation(mesh, v))),
            Node::Crossing { .. } => None,
        })
        .collect();
    let links: Vec<Vec<(usize, usize)>> = (0..arr.half_edges.len() as u32)
        .into_par_iter()
        .map(|h| -> Result<Vec<(usize, usize)>> {
            let node = |hh: u32, c: usize| offset[hh as usize] + c;
            let he = &arr.half_edges[h as usize];
            let twin = h ^ 1;
            let e = he.edge;
            let [a, b] = cx.edges()[e as usize];
            let from = if he.forward { a } else { b };
            let mut markers: Vec<u32> = fibers[h as usize].iter().map(|c| c.triangles[0]).collect();
            let mut out = Vec::new();
            // 1. Along h.
            let evs = &arc_events[(h / 2) as usize];
            let ordered: Box<dyn Iterator<Item = &u32>> = if he.forward { Box::new(evs.iter()) } else { Box::new(evs.iter().rev()) };
            for &r in ordered {
                let [c, d] = cx.edges()[r as usize];
                cross(mesh, &mut markers, r, exact.orient(c, d, from))?;
            }
            // 2. Across h at its end, against the twin's sample.
            let left = if he.forward { Sign::Positive } else { Sign::Negative };
            let rf = &fibers[twin as usize];
            let star = |comp: &Component| comp.touches(cx.triangles(), a, b);
            if label(e).is_none() {
                let mut moved = markers.clone();
                cross(mesh, &mut moved, e, left)?;
                for (c, &m) in moved.iter().enumerate() {
                    let j = component_of(rf, m)
                        .ok_or_else(|| Error::Internal(format!("across edge {a}-{b}: a marker leaves the fiber")))?;
                    out.push((node(h, c), node(twin, j)));
                }
            } else {
                let mut touching = Vec::new();
                for (c, &m) in markers.iter().enumerate() {
                    let tri = cx.triangles()[m as usize];
                    if tri.contains(&a) && tri.contains(&b) {
                        touching.push(c);
                        continue;
                    }
                    let j = component_of(rf, m)
                        .ok_or_else(|| Error::Internal(format!("across edge {a}-{b}: a marker leaves the fiber")))?;
                    if star(&rf[j]) {
                        touching.push(c);
                    } else {
                        out.push((node(h, c), node(twin, j)));
                    }
                }
                let right: Vec<usize> = (0..rf.len()).filter(|&j| star(&rf[j])).collect();
                if let ([c], [j]) = (&touching[..], &right[..]) {
                    out.push((node(h, *c), node(twin, *j)));
                }
            }
            // 3. Round the end node, clockwise to the next half-edge of the face.
            let next = he.next;
            let end = arr.half_edges[twin as usize].origin;
            if let Node::Vertex(v) = arr.nodes[end as usize] {
                let rot = &rotations[&v];
                let d = rot.len();
                let at = |edge: u32| rot.iter().position(|&x| x == edge);
                let (i0, i1) = (at(e), at(arr.half_edges[next as usize].edge));
                let (Some(i0), Some(i1)) = (i0, i1) else {
                    return Err(Error::Internal(format!("vertex {v}: an arranged edge is not in its rotation")));
                };
                let mut i = (i0 + d - 1) % d;
                while i != i1 {
                    let r = rot[i];
                    // Clockwise past the ray v → w, from its left side: in the
                    // edge's stored order [c, d] that side is orient(c, d, ·) > 0
                    // when c = v, < 0 when the edge is stored w → v.
                    let c = cx.edges()[r as usize][0];
                    cross(mesh, &mut markers, r, if c == v { Sign::Positive } else { Sign::Negative })?;
                    i = (i + d - 1) % d;
                }
            }
            let nf = &fibers[next as usize];
            for (c, &m) in markers.iter().enumerate() {
                let j = component_of(nf, m).ok_or_else(|| {
                    Error::Internal(format!("round the end of edge {a}-{b}: a marker leaves the fiber"))
                })?;
                out.push((node(h, c), node(next, j)));
            }
            Ok(out)
        })
        .collect::<Result<_>>()?;
    let mut uf = UnionFind::new(n);
    for l in links.iter().flatten() {
        uf.union(l.0 as u32, l.1 as u32);
    }
    let (sheet, n_sheets) = uf.labels();
    Ok(Traversal { arr, fibers, offset, sheet, n_sheets, connectors, grid, rotations })
}

