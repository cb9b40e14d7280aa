//! Random bistellar (Pachner) moves on a closed simplicial 3-manifold.
//!
//! The four moves replace a subcomplex by the complementary part of the boundary
//! of a 4-simplex, so the manifold (its PL type and orientability) is unchanged:
//!
//! * 1-4: a tetrahedron `abcd` becomes the cone `v * ∂(abcd)` (new vertex `v`).
//! * 4-1: the star of a vertex `v` with link `∂(abcd)` becomes `abcd`;
//!   allowed only if `abcd` is not already a tetrahedron.
//! * 2-3: tetrahedra `abcx`, `abcy` become `abxy`, `bcxy`, `acxy`;
//!   allowed only if the edge `xy` does not exist yet.
//! * 3-2: the three tetrahedra around an edge `xy` of degree 3 with link `abc`
//!   become `abcx`, `abcy`; allowed only if the triangle `abc` does not exist yet.
//!
//! Those link conditions are exactly what keeps the result a simplicial complex
//! (no two simplices on one vertex set). Moves are drawn by rejection sampling:
//! pick a random tetrahedron and a random face of the needed dimension, try the
//! move. Each move is O(1) expected time with hash maps.

use std::collections::HashMap;

use super::rng::Rng;
use super::RawMesh;
use crate::error::{Error, Result};

const NONE: u32 = u32::MAX;

/// The ratio T/V of tetrahedra to vertices that 2-3 and 3-2 moves steer towards.
const DENSITY: f64 = 3.6;
/// Vertex degrees above this cost energy in [`Moves::accept`].
const SOFT_VERTEX: i64 = 11;
/// Edge degrees above this cost energy in [`Moves::accept`].
const SOFT_EDGE: i64 = 7;
/// Inverse temperature of [`Moves::accept`].
const BETA: f64 = 0.4;

/// Parameters of a random bistellar walk.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Walk {
    /// Keep going until the complex has at least this many vertices.
    pub target_vertices: usize,
    /// Keep going until at least this many moves have been made.
    pub moves: usize,
    /// The seed of the random choices.
    pub seed: u64,
}

/// How many moves of each kind a walk made: `[1-4, 4-1, 2-3, 3-2]`.
pub type MoveCounts = [usize; 4];

fn s3(mut t: [u32; 3]) -> [u32; 3] {
    t.sort_unstable();
    t
}
fn s4(mut t: [u32; 4]) -> [u32; 4] {
    t.sort_unstable();
    t
}
fn e2(a: u32, b: u32) -> [u32; 2] {
    [a.min(b), a.max(b)]
}

/// A closed 3-complex under bistellar moves, with the incidences the link
/// conditions need.
struct Moves {
    tets: Vec<[u32; 4]>,
    index: HashMap<[u32; 4], usize>,
    /// The (at most two) apexes of each triangle.
    tri: HashMap<[u32; 3], [u32; 2]>,
    edge_deg: HashMap<[u32; 2], u32>,
    /// Number of tetrahedra at each vertex (0 = deleted).
    vert_tets: Vec<u32>,
    /// Number of edges at each vertex (the vertex degree).
    vert_deg: Vec<u32>,
    free: Vec<u32>,
}

impl Moves {
    fn new(mesh: &RawMesh) -> Result<Moves> {
        let mut m = Moves {
            tets: Vec::new(),
            index: HashMap::new(),
            tri: HashMap::new(),
            edge_deg: HashMap::new(),
            vert_tets: vec![0; mesh.n_vertices],
            vert_deg: vec![0; mesh.n_vertices],
            free: Vec::new(),
        };
        for &t in &mesh.tets {
            m.add(t);
        }
        if let Some((t, _)) = m.tri.iter().find(|(_, a)| a[1] == NONE) {
            return Err(Error::Input(format!(
                "bistellar moves need a closed complex; triangle {t:?} is on the boundary"
            )));
        }
        Ok(m)
    }

    fn add(&mut self, t: [u32; 4]) {
        let t = s4(t);
        self.index.insert(t, self.tets.len());
        self.tets.push(t);
        for i in 0..4 {
            let f = s3([t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4]]);
            let a = self.tri.entry(f).or_insert([NONE, NONE]);
            if a[0] == NONE {
                a[0] = t[i];
            } else {
                a[1] = t[i];
            }
            self.vert_tets[t[i] as usize] += 1;
        }
        for i in 0..4 {
            for j in i + 1..4 {
                let d = self.edge_deg.entry([t[i], t[j]]).or_insert(0);
                *d += 1;
                if *d == 1 {
                    self.vert_deg[t[i] as usize] += 1;
                    self.vert_deg[t[j] as usize] += 1;
                }
            }
        }
    }

    fn remove(&mut self, t: [u32; 4]) {
        let t = s4(t);
        let Some(k) = self.index.remove(&t) else {
            return;
        };
        self.tets.swap_remove(k);
        if k < self.tets.len() {
            self.index.insert(self.tets[k], k);
        }
        for i in 0..4 {
            let f = s3([t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4]]);
            if let Some(a) = self.tri.get_mut(&f) {
                if a[0] == t[i] {
                    a[0] = a[1];
                }
                a[1] = NONE;
                if a[0] == NONE {
                    self.tri.remove(&f);
                }
            }
            self.vert_tets[t[i] as usize] -= 1;
        }
        for i in 0..4 {
            for j in i + 1..4 {
                let e = [t[i], t[j]];
                if let Some(d) = self.edge_deg.get_mut(&e) {
                    *d -= 1;
                    if *d == 0 {
                        self.edge_deg.remove(&e);
                        self.vert_deg[t[i] as usize] -= 1;
                        self.vert_deg[t[j] as usize] -= 1;
                    }
                }
            }
        }
    }

    /// The apex of triangle `f` other than `not`.
    fn other_apex(&self, f: [u32; 3], not: u32) -> u32 {
        let a = self.tri.get(&s3(f)).copied().unwrap_or([NONE, NONE]);
        if a[0] == not {
            a[1]
        } else {
            a[0]
        }
    }

    /// Metropolis acceptance of a move that changes the degrees of the listed
    /// vertices and edges by the given amounts (new simplices, born with low
    /// degree, are left out). The energy penalises only degrees above
    /// [`SOFT_VERTEX`] and [`SOFT_EDGE`], so ordinary moves always pass while
    /// high-degree hubs (which random 1-4 moves would grow by preferential
    /// attachment) become rare.
    fn accept(&self, rng: &mut Rng, verts: &[(u32, i32)], edges: &[([u32; 2], i32)]) -> bool {
        let pen = |d: i64, soft: i64| (d - soft).max(0).pow(2);
        let mut delta = 0i64;
        for &(v, c) in verts {
            let d = self.vert_deg[v as usize] as i64;
            delta += pen(d + c as i64, SOFT_VERTEX) - pen(d, SOFT_VERTEX);
        }
        for &(e, c) in edges {
            let d = self.edge_deg.get(&e2(e[0], e[1])).copied().unwrap_or(0) as i64;
            delta += pen(d + c as i64, SOFT_EDGE) - pen(d, SOFT_EDGE);
        }
        delta <= 0 || rng.unit() < (-BETA * delta as f64).exp()
    }

    fn move_1_4(&mut self, t: [u32; 4], rng: &mut Rng) -> bool {
        let edges: Vec<([u32; 2], i32)> = (0..4)
            .flat_map(|i| (i + 1..4).map(move |j| ([t[i], t[j]], 1)))
            .collect();
        if !self.accept(rng, &t.map(|v| (v, 1)), &edges) {
            return false;
        }
        let v = match self.free.pop() {
            Some(v) => v,
            None => {
                self.vert_tets.push(0);
                self.vert_deg.push(0);
                self.vert_tets.len() as u32 - 1
            }
        };
        self.remove(t);
        for i in 0..4 {
            let mut n = t;
            n[i] = v;
            self.add(n);
        }
        true
    }

    /// 4-1 at vertex `v` of tetrahedron `t`, if its star is 4 tetrahedra and the result is new.
    fn move_4_1(&mut self, t: [u32; 4], v: u32, rng: &mut Rng) -> bool {
        if self.vert_tets[v as usize] != 4 {
            return false;
        }
        let o: Vec<u32> = t.iter().copied().filter(|&x| x != v).collect();
        let d = self.other_apex([v, o[0], o[1]], o[2]);
        let new = s4([o[0], o[1], o[2], d]);
        if d == NONE || self.index.contains_key(&new) {
            return false;
        }
        let edges: Vec<([u32; 2], i32)> = (0..4)
            .flat_map(|i| (i + 1..4).map(move |j| ([new[i], new[j]], -1)))
            .collect();
        if !self.accept(rng, &new.map(|v| (v, -1)), &edges) {
            return false;
        }
        for skip in 0..4 {
            let mut q = new;
            q[skip] = v;
            self.remove(q);
        }
        self.add(new);
        self.free.push(v);
        true
    }

    /// 2-3 across face `f` of tetrahedron `t` (apex `x`), if the new edge is new.
    fn move_2_3(&mut self, t: [u32; 4], x: u32, rng: &mut Rng) -> bool {
        let f: Vec<u32> = t.iter().copied().filter(|&v| v != x).collect();
        let y = self.other_apex([f[0], f[1], f[2]], x);
        if y == NONE || self.edge_deg.contains_key(&e2(x, y)) {
            return false;
        }
        // The triangle's edges lose a tetrahedron, the six edges to x and y gain one.
        let mut edges: Vec<([u32; 2], i32)> =
            vec![([f[0], f[1]], -1), ([f[1], f[2]], -1), ([f[0], f[2]], -1)];
        edges.extend(f.iter().flat_map(|&a| [([a, x], 1), ([a, y], 1)]));
        if !self.accept(rng, &[(x, 1), (y, 1)], &edges) {
            return false;
        }
        self.remove(t);
        self.remove([f[0], f[1], f[2], y]);
        for skip in 0..3 {
            let mut q = [f[0], f[1], f[2], x];
            q[skip] = y;
            self.add(q);
        }
        true
    }

    /// 3-2 at edge `xy` of tetrahedron `t`, if it has degree 3 and the new triangle is new.
    fn move_3_2(&mut self, t: [u32; 4], x: u32, y: u32, rng: &mut Rng) -> bool {
        if self.edge_deg.get(&e2(x, y)) != Some(&3) {
            return false;
        }
        let o: Vec<u32> = t.iter().copied().filter(|&v| v != x && v != y).collect();
        let (a, b) = (o[0], o[1]);
        let c = self.other_apex([x, y, a], b);
        if c == NONE || self.tri.contains_key(&s3([a, b, c])) {
            return false;
        }
        let mut edges: Vec<([u32; 2], i32)> = vec![([a, b], 1), ([b, c], 1), ([a, c], 1)];
        edges.extend([a, b, c].iter().flat_map(|&u| [([u, x], -1), ([u, y], -1)]));
        if !self.accept(rng, &[(x, -1), (y, -1)], &edges) {
            return false;
        }
        self.remove([x, y, a, b]);
        self.remove([x, y, a, c]);
        self.remove([x, y, b, c]);
        self.add([a, b, c, x]);
        self.add([a, b, c, y]);
        true
    }

    fn n_vertices(&self) -> usize {
        self.vert_tets.len() - self.free.len()
    }

    /// The complex with vertices renumbered `0..n` in order of first use.
    fn finish(self) -> RawMesh {
        let mut map = vec![NONE; self.vert_tets.len()];
        let mut n = 0u32;
        let mut tets = self.tets;
        tets.sort_unstable();
        for t in tets.iter_mut() {
            for v in t.iter_mut() {
                if map[*v as usize] == NONE {
                    map[*v as usize] = n;
                    n += 1;
                }
                *v = map[*v as usize];
            }
        }
        RawMesh {
            n_vertices: n as usize,
            tets,
            positions: None,
        }
    }
}

/// The largest vertex target of [`random_walk`]: vertex ids are `u32`, and 2^24
/// vertices (about 100 million tetrahedra) is far beyond any test mesh; a larger
/// target is an input error, not a walk that looks "stuck".
pub const MAX_WALK_VERTICES: usize = 1 << 24;
/// The most moves of [`random_walk`] (ten per vertex at the largest target).
pub const MAX_WALK_MOVES: usize = 10 << 24;

/// Applies random bistellar moves to the closed complex `mesh` until it has at
/// least `walk.target_vertices` vertices and `walk.moves` moves were made.
///
/// While below the target, 1-4 moves are likely; 2-3 and 3-2 moves shuffle the
/// degrees (2-3 raises the degree of the new edge's ends and of the six edges
/// from them to the shared triangle, and lowers the triangle's edges; 3-2 does
/// the opposite) while keeping T/V near a fixed density, a Metropolis rule
/// keeps hubs rare,
/// and occasional 4-1 moves remove vertices. Returns the new complex and the number of moves of each kind.
/// Complexity: O(moves) expected (each attempt is O(1); attempts are capped).
pub fn random_walk(mesh: &RawMesh, walk: Walk) -> Result<(RawMesh, MoveCounts)> {
    if walk.target_vertices > MAX_WALK_VERTICES || walk.moves > MAX_WALK_MOVES {
        return Err(Error::Input(format!(
            "a random walk to {} vertices with {} moves is too large: at most {MAX_WALK_VERTICES} vertices and {MAX_WALK_MOVES} moves",
            walk.target_vertices, walk.moves
        )));
    }
    let mut m = Moves::new(mesh)?;
    let mut rng = Rng::new(walk.seed);
    let mut counts = [0usize; 4];
    let want = walk
        .moves
        .saturating_add(walk.target_vertices.saturating_sub(m.n_vertices()));
    let max_attempts = 200usize.saturating_mul(want).saturating_add(1000);
    let mut attempts = 0;
    while m.n_vertices() < walk.target_vertices || counts.iter().sum::<usize>() < walk.moves {
        attempts += 1;
        if attempts > max_attempts {
            return Err(Error::Internal(format!(
                "random bistellar walk stuck after {attempts} attempts"
            )));
        }
        let t = m.tets[rng.below(m.tets.len())];
        let below = m.n_vertices() < walk.target_vertices;
        // 1-4 mostly while below the target and rarely after it (on the 4-simplex
        // boundary no other move applies), rare 4-1; otherwise 2-3 or 3-2, more
        // often (3 : 1) the one that moves T/V towards DENSITY (E = V + T in a closed 3-manifold, so the mean
        // vertex degree is 2 + 2T/V ≈ 9 and the mean edge degree 6T/(V+T) ≈ 4.7).
        let r = rng.below(1000);
        let sparse = (m.tets.len() as f64) < DENSITY * m.n_vertices() as f64;
        let kind = if (below && r < 350) || (!below && r < 50) {
            0
        } else if r >= 950 {
            1
        } else if sparse == (rng.below(4) != 0) {
            2
        } else {
            3
        };
        let done = match kind {
            0 => m.move_1_4(t, &mut rng),
            1 => {
                let v = t[rng.below(4)];
                m.move_4_1(t, v, &mut rng)
            }
            2 => {
                let x = t[rng.below(4)];
                m.move_2_3(t, x, &mut rng)
            }
            _ => {
                let (i, j) = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)][rng.below(6)];
                m.move_3_2(t, t[i], t[j], &mut rng)
            }
        };
        if done {
            counts[kind] += 1;
        }
    }
    Ok((m.finish(), counts))
}

/// A random triangulated 3-sphere: random moves from the boundary of the 4-simplex.
pub fn random_sphere(walk: Walk) -> Result<RawMesh> {
    random_walk(&super::boundary_4simplex(), walk).map(|(m, _)| m)
}

/// A 3-ball: a closed 3-manifold `raw` with the open star of vertex `v` removed
/// (for a 3-sphere, the complement of an open ball). The remaining vertices are
/// renumbered in order; `v`'s link becomes the boundary. O(T).
pub fn cut_vertex_star(raw: &RawMesh, v: u32) -> Result<RawMesh> {
    if v as usize >= raw.n_vertices {
        return Err(Error::Input(format!("vertex {v} is not in a mesh of {} vertices", raw.n_vertices)));
    }
    let tets: Vec<[u32; 4]> = raw.tets.iter().filter(|t| !t.contains(&v)).copied().collect();
    let mut used = vec![false; raw.n_vertices];
    for t in &tets {
        for &x in t {
            used[x as usize] = true;
        }
    }
    let mut new_id = vec![u32::MAX; raw.n_vertices];
    let mut n = 0u32;
    for (x, &u) in used.iter().enumerate() {
        if u {
            new_id[x] = n;
            n += 1;
        }
    }
    let tets = tets.iter().map(|t| t.map(|x| new_id[x as usize])).collect();
    let positions = raw.positions.as_ref().map(|p| p.iter().enumerate().filter(|(x, _)| used[*x]).map(|(_, &q)| q).collect());
    Ok(RawMesh { n_vertices: n as usize, tets, positions })
}

#[cfg(test)]
mod cut_tests {
    use super::*;
    use crate::mesh::Complex;

    #[test]
    fn cutting_a_vertex_star_from_a_sphere_leaves_a_ball() {
        for seed in 0..5 {
            let raw = random_sphere(Walk { target_vertices: 12 + seed as usize, moves: 60, seed }).unwrap();
            let degree = raw.tets.iter().filter(|t| t.contains(&0)).count();
            let ball = cut_vertex_star(&raw, 0).unwrap();
            assert_eq!(ball.tets.len(), raw.tets.len() - degree);
            let cx = Complex::build(ball.n_vertices, ball.tets.clone(), "ball").unwrap();
            let (v, e, f, t) = (cx.n_vertices() as i64, cx.n_edges() as i64, cx.n_triangles() as i64, cx.n_tets() as i64);
            assert_eq!(v - e + f - t, 1);
            // The boundary is the removed vertex's link, a 2-sphere: χ = 2.
            let bv = (0..cx.n_vertices() as u32).filter(|&x| cx.is_boundary_vertex(x)).count() as i64;
            let be = (0..cx.n_edges()).filter(|&x| cx.is_boundary_edge(x)).count() as i64;
            assert_eq!(bv - be + cx.boundary_triangles().count() as i64, 2);
            assert_eq!(cx.boundary_triangles().count(), degree);
        }
        assert!(cut_vertex_star(&random_sphere(Walk { target_vertices: 8, moves: 10, seed: 1 }).unwrap(), 99).is_err());
    }
}
