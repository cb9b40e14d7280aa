//! Closed (or bounded) combinatorial 3-manifolds given as lists of tetrahedra.
//!
//! THEORY §1: the domain `M` is a finite simplicial complex in which every
//! triangle lies in one or two tetrahedra, every edge link is a cycle (a path on
//! the boundary) and every vertex link is a triangulated 2-sphere (a disk on the
//! boundary). [`Complex::new`] checks all of this in time linear in the mesh (up to
//! the sorts that identify shared faces) and, when the manifold is orientable,
//! reorders each tetrahedron's vertices so that all are coherently oriented.

mod links;
pub mod stats;

pub use links::{EdgeLink, VertexLink};
pub use stats::MeshStats;

use crate::error::{Error, Result};

/// Marker for "no tetrahedron" in [`Complex::triangle_tets`].
pub const NONE: u32 = u32::MAX;

/// A validated simplicial 3-complex that is a 3-manifold, possibly with boundary.
#[derive(Clone, Debug)]
pub struct Complex {
    n_vertices: usize,
    tets: Vec<[u32; 4]>,
    triangles: Vec<[u32; 3]>,
    tri_tets: Vec<[u32; 2]>,
    tet_tris: Vec<[u32; 4]>,
    edges: Vec<[u32; 2]>,
    edge_tet_off: Vec<u32>,
    edge_tet: Vec<u32>,
    vert_tet_off: Vec<u32>,
    vert_tet: Vec<u32>,
    vert_edge_off: Vec<u32>,
    vert_edge: Vec<u32>,
    orientable: bool,
    n_boundary_triangles: usize,
}

/// Why a list of tetrahedra is not a 3-manifold; `tet` indices refer to the input list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeshDefect {
    /// A vertex id is not below the vertex count.
    VertexOutOfRange { tet: usize, vertex: u32, n_vertices: usize },
    /// A tetrahedron repeats a vertex.
    DegenerateTet { tet: usize },
    /// Two tetrahedra have the same four vertices.
    RepeatedTet { tet: usize, first: usize },
    /// A triangle lies in more than two tetrahedra.
    TriangleInTooManyTets { triangle: [u32; 3], tets: Vec<usize> },
    /// The link of an edge is not a single cycle (interior) or path (boundary).
    EdgeLinkNotCycle { edge: [u32; 2], why: String },
    /// The link of a vertex is not a 2-sphere (interior) or a disk (boundary).
    VertexLinkNotSphere { vertex: u32, why: String },
    /// A vertex lies in no tetrahedron.
    IsolatedVertex { vertex: u32 },
    /// No tetrahedra at all.
    Empty,
}

impl std::fmt::Display for MeshDefect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshDefect::VertexOutOfRange { tet, vertex, n_vertices } => write!(
                f,
                "tetrahedron {tet} uses vertex {vertex}, but there are only {n_vertices} vertices"
            ),
            MeshDefect::DegenerateTet { tet } => write!(f, "tetrahedron {tet} repeats a vertex"),
            MeshDefect::RepeatedTet { tet, first } => {
                write!(f, "tetrahedron {tet} has the same vertices as tetrahedron {first}")
            }
            MeshDefect::TriangleInTooManyTets { triangle, tets } => write!(
                f,
                "triangle {:?} lies in {} tetrahedra {:?} (at most 2 allowed)",
                triangle,
                tets.len(),
                tets
            ),
            MeshDefect::EdgeLinkNotCycle { edge, why } => {
                write!(f, "the link of edge {:?} is not a cycle: {why}", edge)
            }
            MeshDefect::VertexLinkNotSphere { vertex, why } => {
                write!(f, "the link of vertex {vertex} is not a 2-sphere or disk: {why}")
            }
            MeshDefect::IsolatedVertex { vertex } => {
                write!(f, "vertex {vertex} lies in no tetrahedron")
            }
            MeshDefect::Empty => write!(f, "the mesh has no tetrahedra"),
        }
    }
}

impl MeshDefect {
    /// The input tetrahedron this defect is attributed to, if any (for line numbers).
    pub fn tet(&self) -> Option<usize> {
        match self {
            MeshDefect::VertexOutOfRange { tet, .. }
            | MeshDefect::DegenerateTet { tet }
            | MeshDefect::RepeatedTet { tet, .. } => Some(*tet),
            MeshDefect::TriangleInTooManyTets { tets, .. } => tets.get(2).copied(),
            _ => None,
        }
    }

    /// Converts into a crate [`Error`], naming `context` (usually the file).
    pub fn into_error(self, context: &str) -> Error {
        Error::NonManifold { context: context.to_string(), msg: self.to_string() }
    }
}

/// Parity (true = odd) of the permutation that sorts three distinct values.
fn parity3(a: u32, b: u32, c: u32) -> bool {
    let mut inv = 0;
    if a > b {
        inv += 1;
    }
    if a > c {
        inv += 1;
    }
    if b > c {
        inv += 1;
    }
    inv % 2 == 1
}

fn sorted3(mut t: [u32; 3]) -> [u32; 3] {
    t.sort_unstable();
    t
}

/// Builds a compressed incidence list (CSR) from `(key, value)` pairs.
fn csr(n_keys: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> (Vec<u32>, Vec<u32>) {
    let mut off = vec![0u32; n_keys + 1];
    for (k, _) in pairs.clone() {
        off[k as usize + 1] += 1;
    }
    for i in 0..n_keys {
        off[i + 1] += off[i];
    }
    let mut fill = off.clone();
    let mut vals = vec![0u32; off[n_keys] as usize];
    for (k, v) in pairs {
        vals[fill[k as usize] as usize] = v;
        fill[k as usize] += 1;
    }
    (off, vals)
}

const TET_EDGES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

impl Complex {
    /// Validates `tets` on vertices `0..n_vertices` and builds the complex.
    ///
    /// Returns the first defect found. Vertices that lie in no tetrahedron are a
    /// defect too: a mesh file should not carry them silently.
    ///
    /// Complexity: O(T log T) for T tetrahedra (the sorts that pair up faces).
    pub fn new(n_vertices: usize, tets: Vec<[u32; 4]>) -> std::result::Result<Complex, MeshDefect> {
        if tets.is_empty() {
            return Err(MeshDefect::Empty);
        }
        // Before any per-vertex table is allocated: T tetrahedra touch at most 4T
        // vertices, so a vertex count from a file (a witness's `n_vertices`, a
        // header) above that names an isolated vertex below 4T + 1, found in O(T).
        if n_vertices > 4 * tets.len() {
            let mut used = vec![false; 4 * tets.len() + 1];
            for &v in tets.iter().flatten() {
                if let Some(u) = used.get_mut(v as usize) {
                    *u = true;
                }
            }
            let vertex = used.iter().position(|&u| !u).unwrap_or(used.len()) as u32;
            return Err(MeshDefect::IsolatedVertex { vertex });
        }
        for (t, tet) in tets.iter().enumerate() {
            for &v in tet {
                if v as usize >= n_vertices {
                    return Err(MeshDefect::VertexOutOfRange { tet: t, vertex: v, n_vertices });
                }
            }
            let mut s = *tet;
            s.sort_unstable();
            if s[0] == s[1] || s[1] == s[2] || s[2] == s[3] {
                return Err(MeshDefect::DegenerateTet { tet: t });
            }
        }
        // Repeated tetrahedra.
        let mut keyed: Vec<([u32; 4], u32)> = tets
            .iter()
            .enumerate()
            .map(|(t, tet)| {
                let mut s = *tet;
                s.sort_unstable();
                (s, t as u32)
            })
            .collect();
        keyed.sort_unstable();
        for w in keyed.windows(2) {
            if w[0].0 == w[1].0 {
                return Err(MeshDefect::RepeatedTet { tet: w[1].1 as usize, first: w[0].1 as usize });
            }
        }
        drop(keyed);

        // Triangles: face opposite local vertex i of each tetrahedron.
        let mut faces: Vec<([u32; 3], u32, u8)> = Vec::with_capacity(tets.len() * 4);
        for (t, tet) in tets.iter().enumerate() {
            for i in 0..4 {
                let f = [tet[(i + 1) % 4], tet[(i + 2) % 4], tet[(i + 3) % 4]];
                faces.push((sorted3(f), t as u32, i as u8));
            }
        }
        faces.sort_unstable();
        let mut triangles = Vec::with_capacity(faces.len() / 2 + 1);
        let mut tri_tets: Vec<[u32; 2]> = Vec::with_capacity(faces.len() / 2 + 1);
        let mut tet_tris = vec![[NONE; 4]; tets.len()];
        let mut i = 0;
        while i < faces.len() {
            let mut j = i + 1;
            while j < faces.len() && faces[j].0 == faces[i].0 {
                j += 1;
            }
            if j - i > 2 {
                return Err(MeshDefect::TriangleInTooManyTets {
                    triangle: faces[i].0,
                    tets: faces[i..j].iter().map(|f| f.1 as usize).collect(),
                });
            }
            let id = triangles.len() as u32;
            triangles.push(faces[i].0);
            let second = if j - i == 2 { faces[i + 1].1 } else { NONE };
            tri_tets.push([faces[i].1, second]);
            for f in &faces[i..j] {
                tet_tris[f.1 as usize][f.2 as usize] = id;
            }
            i = j;
        }
        drop(faces);
        let n_boundary_triangles = tri_tets.iter().filter(|t| t[1] == NONE).count();

        // Edges.
        let mut ekeys: Vec<([u32; 2], u32)> = Vec::with_capacity(tets.len() * 6);
        for (t, tet) in tets.iter().enumerate() {
            for &(a, b) in &TET_EDGES {
                let (x, y) = (tet[a].min(tet[b]), tet[a].max(tet[b]));
                ekeys.push(([x, y], t as u32));
            }
        }
        ekeys.sort_unstable();
        let mut edges: Vec<[u32; 2]> = Vec::new();
        let mut edge_of: Vec<u32> = Vec::with_capacity(ekeys.len());
        for (k, _) in &ekeys {
            if edges.last() != Some(k) {
                edges.push(*k);
            }
            edge_of.push(edges.len() as u32 - 1);
        }
        let (edge_tet_off, edge_tet) =
            csr(edges.len(), ekeys.iter().zip(&edge_of).map(|((_, t), &e)| (e, *t)));
        drop(ekeys);
        let (vert_tet_off, vert_tet) = csr(
            n_vertices,
            tets.iter().enumerate().flat_map(|(t, tet)| tet.iter().map(move |&v| (v, t as u32))),
        );
        let (vert_edge_off, vert_edge) = csr(
            n_vertices,
            edges.iter().enumerate().flat_map(|(e, ed)| ed.iter().map(move |&v| (v, e as u32))),
        );
        for v in 0..n_vertices {
            if vert_tet_off[v] == vert_tet_off[v + 1] {
                return Err(MeshDefect::IsolatedVertex { vertex: v as u32 });
            }
        }

        let mut cx = Complex {
            n_vertices,
            tets,
            triangles,
            tri_tets,
            tet_tris,
            edges,
            edge_tet_off,
            edge_tet,
            vert_tet_off,
            vert_tet,
            vert_edge_off,
            vert_edge,
            orientable: false,
            n_boundary_triangles,
        };
        for e in 0..cx.edges.len() {
            cx.check_edge_link(e)?;
        }
        for v in 0..n_vertices {
            cx.check_vertex_link(v as u32)?;
        }
        cx.orient();
        Ok(cx)
    }

    /// Like [`Complex::new`], with the defect turned into an [`Error`] naming `context`.
    pub fn build(n_vertices: usize, tets: Vec<[u32; 4]>, context: &str) -> Result<Complex> {
        Complex::new(n_vertices, tets).map_err(|d| d.into_error(context))
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.n_vertices
    }
    /// Number of tetrahedra.
    pub fn n_tets(&self) -> usize {
        self.tets.len()
    }
    /// Number of triangles.
    pub fn n_triangles(&self) -> usize {
        self.triangles.len()
    }
    /// Number of edges.
    pub fn n_edges(&self) -> usize {
        self.edges.len()
    }
    /// The tetrahedra, in input order; coherently oriented when [`Complex::is_orientable`].
    pub fn tets(&self) -> &[[u32; 4]] {
        &self.tets
    }
    /// The triangles as sorted vertex triples.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
    /// The one or two tetrahedra of each triangle (second is [`NONE`] on the boundary).
    pub fn triangle_tets(&self) -> &[[u32; 2]] {
        &self.tri_tets
    }
    /// For each tetrahedron, the triangle opposite each of its four vertices.
    pub fn tet_triangles(&self) -> &[[u32; 4]] {
        &self.tet_tris
    }
    /// The edges as sorted vertex pairs.
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }
    /// Tetrahedra containing edge `e`.
    pub fn edge_tets(&self, e: usize) -> &[u32] {
        &self.edge_tet[self.edge_tet_off[e] as usize..self.edge_tet_off[e + 1] as usize]
    }
    /// Tetrahedra containing vertex `v` (its star).
    pub fn vertex_tets(&self, v: u32) -> &[u32] {
        let v = v as usize;
        &self.vert_tet[self.vert_tet_off[v] as usize..self.vert_tet_off[v + 1] as usize]
    }
    /// Edges containing vertex `v`.
    pub fn vertex_edges(&self, v: u32) -> &[u32] {
        let v = v as usize;
        &self.vert_edge[self.vert_edge_off[v] as usize..self.vert_edge_off[v + 1] as usize]
    }
    /// The neighbours of `v` (the vertices of its link), in increasing order.
    pub fn neighbours(&self, v: u32) -> impl Iterator<Item = u32> + '_ {
        self.vertex_edges(v).iter().map(move |&e| {
            let [a, b] = self.edges[e as usize];
            if a == v {
                b
            } else {
                a
            }
        })
    }
    /// Vertex degree: the number of edges at `v`.
    pub fn vertex_degree(&self, v: u32) -> usize {
        self.vertex_edges(v).len()
    }
    /// Edge degree: the number of tetrahedra at edge `e`.
    pub fn edge_degree(&self, e: usize) -> usize {
        self.edge_tets(e).len()
    }
    /// The id of edge `{a, b}`, if it exists. O(deg a).
    pub fn edge_id(&self, a: u32, b: u32) -> Option<usize> {
        let (x, y) = (a.min(b), a.max(b));
        self.vertex_edges(x).iter().map(|&e| e as usize).find(|&e| self.edges[e] == [x, y])
    }
    /// Whether no triangle is on the boundary.
    pub fn is_closed(&self) -> bool {
        self.n_boundary_triangles == 0
    }
    /// The boundary triangles (those in exactly one tetrahedron).
    pub fn boundary_triangles(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.triangles.len()).filter(|&t| self.tri_tets[t][1] == NONE)
    }
    /// Whether `e` is an edge of the boundary.
    pub fn is_boundary_edge(&self, e: usize) -> bool {
        let [a, b] = self.edges[e];
        self.edge_tets(e).iter().any(|&t| {
            let tet = self.tets[t as usize];
            (0..4).any(|i| {
                tet[i] != a
                    && tet[i] != b
                    && self.tri_tets[self.tet_tris[t as usize][i] as usize][1] == NONE
            })
        })
    }
    /// Whether `v` is a vertex of the boundary.
    pub fn is_boundary_vertex(&self, v: u32) -> bool {
        self.vertex_tets(v).iter().any(|&t| {
            let tet = self.tets[t as usize];
            (0..4).any(|i| tet[i] != v && self.tri_tets[self.tet_tris[t as usize][i] as usize][1] == NONE)
        })
    }
    /// Whether the manifold is orientable; if so, [`Complex::tets`] are coherently oriented.
    pub fn is_orientable(&self) -> bool {
        self.orientable
    }

    /// Orientation sign of the face opposite local vertex `i` of tetrahedron `t`,
    /// induced by the tetrahedron's vertex order, relative to the sorted triangle:
    /// `true` when they agree. The boundary of `[p0 p1 p2 p3]` is `Σ (−1)^i [.. p̂_i ..]`.
    fn face_agrees(&self, t: usize, i: usize) -> bool {
        let p = self.tets[t];
        // The other three vertices in order, without allocating (hot in `orient`).
        let rest: [u32; 3] = std::array::from_fn(|k| p[if k < i { k } else { k + 1 }]);
        let odd = parity3(rest[0], rest[1], rest[2]);
        (i % 2 == 1) == odd
    }

    /// Makes the tetrahedra coherently oriented if possible (BFS across triangles).
    fn orient(&mut self) {
        let nt = self.tets.len();
        let mut flip: Vec<i8> = vec![0; nt];
        let mut orientable = true;
        let mut queue = std::collections::VecDeque::new();
        for start in 0..nt {
            if flip[start] != 0 {
                continue;
            }
            flip[start] = 1;
            queue.push_back(start);
            while let Some(t) = queue.pop_front() {
                for i in 0..4 {
                    let tri = self.tet_tris[t][i] as usize;
                    let [a, b] = self.tri_tets[tri];
                    let u = if a as usize == t { b } else { a };
                    if u == NONE {
                        continue;
                    }
                    let u = u as usize;
                    let j = (0..4).find(|&j| self.tet_tris[u][j] as usize == tri).expect("shared face");
                    let st = if self.face_agrees(t, i) { 1 } else { -1 } * flip[t];
                    // Coherent: the two induced orientations of the shared face are opposite.
                    let want = -st * if self.face_agrees(u, j) { 1 } else { -1 };
                    if flip[u] == 0 {
                        flip[u] = want;
                        queue.push_back(u);
                    } else if flip[u] != want {
                        orientable = false;
                    }
                }
            }
        }
        self.orientable = orientable;
        if orientable {
            for t in 0..nt {
                if flip[t] < 0 {
                    self.tets[t].swap(0, 1);
                    self.tet_tris[t].swap(0, 1);
                }
            }
        }
    }

    fn check_edge_link(&self, e: usize) -> std::result::Result<(), MeshDefect> {
        let [a, b] = self.edges[e];
        let link = self.raw_edge_link(e);
        let defect = |why: String| MeshDefect::EdgeLinkNotCycle { edge: [a, b], why };
        // Degrees of link vertices.
        let mut deg: Vec<(u32, u32)> = Vec::with_capacity(link.len() * 2);
        for &(x, y) in &link {
            deg.push((x, 0));
            deg.push((y, 0));
        }
        deg.sort_unstable();
        let mut verts: Vec<(u32, u32)> = Vec::new();
        for (v, _) in deg {
            match verts.last_mut() {
                Some((w, c)) if *w == v => *c += 1,
                _ => verts.push((v, 1)),
            }
        }
        let ends = verts.iter().filter(|(_, c)| *c == 1).count();
        if let Some((v, c)) = verts.iter().find(|(_, c)| *c > 2) {
            return Err(defect(format!("link vertex {v} has {c} link neighbours")));
        }
        if ends != 0 && ends != 2 {
            return Err(defect(format!("{ends} loose ends")));
        }
        // Connected: a cycle has as many edges as vertices, a path one fewer; walk it.
        let expected = if ends == 0 { verts.len() } else { verts.len() - 1 };
        if link.len() != expected {
            return Err(defect("the link is not connected".into()));
        }
        let walked = links::walk_link(&link).len();
        if walked != verts.len() {
            return Err(defect("the link is not connected".into()));
        }
        Ok(())
    }

    fn check_vertex_link(&self, v: u32) -> std::result::Result<(), MeshDefect> {
        let star = self.vertex_tets(v);
        let n_faces = star.len() as i64;
        let n_verts = self.vertex_degree(v) as i64;
        // Link edges = triangles containing v. Each star tet has 3 of them; interior ones are shared.
        let mut tri_ids: Vec<u32> = Vec::with_capacity(star.len() * 3);
        let mut boundary_link_edges = 0i64;
        for &t in star {
            let tet = self.tets[t as usize];
            for i in 0..4 {
                if tet[i] != v {
                    tri_ids.push(self.tet_tris[t as usize][i]);
                }
            }
        }
        tri_ids.sort_unstable();
        tri_ids.dedup();
        for &tr in &tri_ids {
            if self.tri_tets[tr as usize][1] == NONE {
                boundary_link_edges += 1;
            }
        }
        let n_edges = tri_ids.len() as i64;
        let chi = n_verts - n_edges + n_faces;
        // Connectivity of the star across triangles containing v.
        // `star` is sorted (the CSR lists tetrahedra in input order), so a
        // position-indexed flag array replaces a hash set.
        let mut seen = vec![false; star.len()];
        let mut n_seen = 1;
        let mut stack = vec![star[0]];
        seen[0] = true;
        while let Some(t) = stack.pop() {
            let tet = self.tets[t as usize];
            for i in 0..4 {
                if tet[i] == v {
                    continue;
                }
                for &u in &self.tri_tets[self.tet_tris[t as usize][i] as usize] {
                    if u == NONE {
                        continue;
                    }
                    if let Ok(k) = star.binary_search(&u) {
                        if !seen[k] {
                            seen[k] = true;
                            n_seen += 1;
                            stack.push(u);
                        }
                    }
                }
            }
        }
        let defect = |why: String| MeshDefect::VertexLinkNotSphere { vertex: v, why };
        if n_seen != star.len() {
            return Err(defect("the link is not connected".into()));
        }
        if boundary_link_edges == 0 && chi != 2 {
            return Err(defect(format!("closed link with Euler characteristic {chi}, not 2")));
        }
        if boundary_link_edges > 0 && chi != 1 {
            return Err(defect(format!("link with boundary and Euler characteristic {chi}, not 1")));
        }
        Ok(())
    }

    /// The link edges `(x, y)` of edge `e`, one per tetrahedron `a b x y`, unordered.
    fn raw_edge_link(&self, e: usize) -> Vec<(u32, u32)> {
        let [a, b] = self.edges[e];
        self.edge_tets(e)
            .iter()
            .map(|&t| {
                let mut o = self.tets[t as usize].iter().copied().filter(|&x| x != a && x != b);
                (o.next().expect("tet has 4 vertices"), o.next().expect("tet has 4 vertices"))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_simplex_boundary_is_a_closed_orientable_sphere() {
        let cx = Complex::new(5, crate::generate::boundary_4simplex().tets).unwrap();
        assert!(cx.is_closed());
        assert!(cx.is_orientable());
        assert_eq!(cx.n_triangles(), 10);
        assert_eq!(cx.n_edges(), 10);
        for e in 0..cx.n_edges() {
            assert_eq!(cx.edge_degree(e), 3);
        }
    }

    #[test]
    fn single_tet_has_boundary() {
        let cx = Complex::new(4, vec![[0, 1, 2, 3]]).unwrap();
        assert!(!cx.is_closed());
        assert_eq!(cx.boundary_triangles().count(), 4);
    }

    #[test]
    fn defects_are_named() {
        assert_eq!(Complex::new(4, vec![[0, 1, 2, 2]]).unwrap_err(), MeshDefect::DegenerateTet { tet: 0 });
        assert!(matches!(
            Complex::new(4, vec![[0, 1, 2, 3], [3, 2, 1, 0]]).unwrap_err(),
            MeshDefect::RepeatedTet { tet: 1, first: 0 }
        ));
        assert!(matches!(
            Complex::new(6, vec![[0, 1, 2, 3], [0, 1, 2, 4], [0, 1, 2, 5]]).unwrap_err(),
            MeshDefect::TriangleInTooManyTets { .. }
        ));
        assert!(matches!(
            Complex::new(3, vec![[0, 1, 2, 3]]).unwrap_err(),
            MeshDefect::VertexOutOfRange { .. }
        ));
        // Two tetrahedra sharing only a vertex: its link is two triangles.
        assert!(matches!(
            Complex::new(7, vec![[0, 1, 2, 3], [0, 4, 5, 6]]).unwrap_err(),
            MeshDefect::VertexLinkNotSphere { vertex: 0, .. }
        ));
    }
}
