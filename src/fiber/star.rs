//! The combinatorial fiber of a vertex star `C * L` over every region of the walk
//! (THEORY §4.4–4.5; thesis §7.3, §8.1.4, §8.2.5).
//!
//! For a walk direction `u` (doubled slot coordinates, see [`crate::dtp::sector`])
//! the active faces are the exit triangles (always), the inner triangles `C a b`
//! with `u` in `cone(r_a, r_b)` and the inner edge `C a` when `u = r_a`. Every
//! active tetrahedron unites all of its active faces: the fiber inside one
//! tetrahedron is connected (a point or a segment), and every active face holds a
//! point of it. Union-find over these unions gives the fiber components of the star.
//!
//! [`StarFiber`] reduces this to what the outer pairing `O` acts on:
//! * each regular region `R_i` has an inner matching on the exit triangles (its arc
//!   components) and a list of circles (components without exit points) with the
//!   Jacobi-region components they touch on either side;
//! * each Jacobi region `J_i` has a partition of the exit triangles into star
//!   components, and a count of all its star components.
//!
//! The components of a region with `O` added are then found with a union-find on at
//! most `2n − 4` exit points, without revisiting the star.

use crate::union_find::UnionFind;
use crate::dtp::sector::Dir;
use crate::dtp::Dtp;
use crate::sphere::Sphere;

/// What one regular region contributes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegularPart {
    /// Inner matching of the exit triangles (indices into [`StarFiber::exits`]).
    pub inner: Vec<u8>,
    /// Circles: (star component at the Jacobi region before, at the one after).
    pub circles: Vec<(u32, u32)>,
}

/// What one Jacobi region contributes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JacobiPart {
    /// The central vertex whose edge the walk crosses here.
    pub vertex: u32,
    /// The Jacobi type of that edge (0 or `k >= 2`).
    pub label: u8,
    /// Star component of each exit triangle at this direction.
    pub comp_of_exit: Vec<u32>,
    /// Number of star components at this direction (with and without exits).
    pub n_comps: u32,
    /// The star component through the central edge `C v` itself: the singular
    /// node of this region (THEORY §4.5).
    pub singular: u32,
}

/// The star fiber of `(L, DTP)`, reduced per region (see the module docs).
#[derive(Clone, Debug)]
pub struct StarFiber {
    /// Exit triangles (indices into `sphere.triangles()`), in triangle order.
    pub exits: Vec<u32>,
    /// Whether the image of each exit triangle is positively oriented.
    pub exit_positive: Vec<bool>,
    /// Type of every central edge, by link vertex.
    pub edge_types: Vec<u8>,
    /// `R_0 … R_{m-1}`; for a vertex with no Jacobi edge, the single region.
    pub regular: Vec<RegularPart>,
    /// `J_0 … J_{m-1}` in clockwise order; `J_i` follows `R_i`.
    pub jacobi: Vec<JacobiPart>,
    /// Regular-edge directions across which the components did not map one-to-one
    /// (THEORY §4.5 asserts there are none; tests check it).
    pub regular_ray_violations: u32,
    /// Sectors in which some component had other than 0 or 2 exit triangles
    /// (impossible by the sector rule; tests check it).
    pub sector_violations: u32,
}

/// Components of the star fiber at one direction.
#[derive(Clone, Copy)]
struct Fiber<'b> {
    /// Component of each node, or `u32::MAX` when inactive.
    comp: &'b [u32],
    n_comps: u32,
}

/// The parts of a star that depend on the sphere only: its edges and the edge ids
/// of each triangle's sides. Compute once per sphere, reuse for every DTP.
#[derive(Clone, Debug)]
pub struct StarShape {
    edges: Vec<[u32; 2]>,
    tri_edges: Vec<[u32; 3]>,
}

impl StarShape {
    /// The shape of `C * sphere`.
    pub fn new(sphere: &Sphere) -> StarShape {
        let edges = sphere.edges();
        let id = |a: u32, b: u32| -> u32 {
            let key = [a.min(b), a.max(b)];
            edges.binary_search(&key).expect("triangle side is an edge") as u32
        };
        let tri_edges =
            sphere.triangles().iter().map(|t| [id(t[0], t[1]), id(t[1], t[2]), id(t[0], t[2])]).collect();
        StarShape { edges, tri_edges }
    }
}

impl StarShape {
    /// Writes into `out` everything [`StarFiber::with_shape`] reads from the DTP:
    /// the clockwise order of the rays, each triangle's exit flag and sign, the
    /// central edge types, and the active link edges at each of the `2n` walk
    /// directions (sectors, then rays). Equal keys on one sphere therefore give
    /// equal star fibers, which lets the enumeration compute the fiber once per key
    /// rather than once per DTP orbit (`enumerate::vertex`).
    ///
    /// Complexity: O(n²), with a small constant (no union-find).
    pub fn input_key(&self, sphere: &Sphere, dtp: &Dtp, out: &mut Vec<u8>) {
        let n = sphere.n();
        out.clear();
        let rays = dtp.rays_clockwise();
        out.push(n as u8);
        out.extend(rays.iter().map(|r| r.1 as u8));
        for &t in sphere.triangles() {
            let exit = dtp.is_exit(t);
            let positive = exit && dtp.exit_sign(t) == crate::predicates::Sign::Positive;
            out.push(u8::from(exit) | (u8::from(positive) << 1));
        }
        out.extend(crate::jacobi::edge_types(sphere, dtp).into_iter().map(|t| t.k()));
        let dirs = (0..n).map(|s| rays[s].0 + 1).chain(rays.iter().map(|r| r.0));
        for w in dirs {
            let mut mask = 0u64;
            for (e, &[a, b]) in self.edges.iter().enumerate() {
                if dtp.in_cone2(a, b, w) {
                    mask |= 1 << e;
                }
            }
            out.extend_from_slice(&mask.to_le_bytes()[..self.edges.len().div_ceil(8)]);
        }
    }
}

/// The star's per-direction fiber computation, with scratch buffers that are
/// reused for every direction and, through [`FiberCoder`], for every star.
#[derive(Default)]
struct Star {
    exit: Vec<bool>,
    /// Per link edge: its inner triangle's cone as (first direction, length).
    cones: Vec<(Dir, Dir)>,
    /// Per direction: the vertex whose ray it is, or `u32::MAX`.
    vertex_at: Vec<u32>,
    uf: UnionFind,
    active: Vec<bool>,
    edge_active: Vec<bool>,
    id_of_root: Vec<u32>,
}

impl Star {
    fn prepare(&mut self, sphere: &Sphere, shape: &StarShape, dtp: &Dtp) {
        self.exit.clear();
        self.exit.extend(sphere.triangles().iter().map(|&t| dtp.is_exit(t)));
        let nn = n_nodes(sphere, shape);
        // Each inner triangle's cone as (first direction, clockwise length), so that
        // membership is one subtraction (the same closed cone as `Dtp::in_cone2`).
        let m = 4 * sphere.n();
        self.cones.clear();
        self.cones.extend(shape.edges.iter().map(|&[a, b]| {
            let (ra, rb) = (dtp.ray(a), dtp.ray(b));
            let d = (rb + m - ra) % m;
            if d < m / 2 {
                (ra, d)
            } else {
                (rb, m - d)
            }
        }));
        self.vertex_at.clear();
        self.vertex_at.resize(m, u32::MAX);
        for v in 0..sphere.n() as u32 {
            self.vertex_at[dtp.ray(v)] = v;
        }
        self.active.resize(nn, false);
        self.edge_active.resize(shape.edges.len(), false);
        self.id_of_root.resize(nn, u32::MAX);
    }

    /// Writes the component of every node at direction `w` into `comp` and returns
    /// the number of components.
    fn fiber(&mut self, sphere: &Sphere, shape: &StarShape, w: Dir, comp: &mut [u32]) -> u32 {
        let nf = sphere.triangles().len();
        let ne = shape.edges.len();
        let nn = n_nodes(sphere, shape);
        let m = self.vertex_at.len();
        self.uf.reset(nn);
        self.active[..nn].iter_mut().for_each(|a| *a = false);
        for (e, &(lo, len)) in self.cones.iter().enumerate() {
            let off = if w >= lo { w - lo } else { w + m - lo };
            self.edge_active[e] = off <= len;
        }
        // The inner edge `C v` is active exactly on its own ray.
        let ray_vertex = self.vertex_at[w];
        for (t, tri) in sphere.triangles().iter().enumerate() {
            let mut faces: [u32; 7] = [0; 7];
            let mut k = 0;
            if self.exit[t] {
                faces[k] = t as u32;
                k += 1;
            }
            for &e in &shape.tri_edges[t] {
                if self.edge_active[e as usize] {
                    faces[k] = (nf + e as usize) as u32;
                    k += 1;
                }
            }
            if tri.contains(&ray_vertex) {
                faces[k] = (nf + ne + ray_vertex as usize) as u32;
                k += 1;
            }
            // Active tetrahedron iff it has an active face (sector rule).
            if k > 0 {
                self.active[faces[0] as usize] = true;
            }
            for &f in &faces[1..k.max(1)] {
                self.active[f as usize] = true;
                self.uf.union(faces[0], f);
            }
        }
        self.id_of_root[..nn].iter_mut().for_each(|r| *r = u32::MAX);
        let mut next = 0u32;
        for x in 0..nn {
            comp[x] = u32::MAX;
            if self.active[x] {
                let r = self.uf.find(x as u32) as usize;
                if self.id_of_root[r] == u32::MAX {
                    self.id_of_root[r] = next;
                    next += 1;
                }
                comp[x] = self.id_of_root[r];
            }
        }
        next
    }
}

/// Nodes of the star's face graph: triangles, then link edges (inner triangles),
/// then link vertices (inner edges `C v`).
fn n_nodes(sphere: &Sphere, shape: &StarShape) -> usize {
    sphere.triangles().len() + shape.edges.len() + sphere.n()
}

impl StarFiber {
    /// Computes the reduced star fiber of `(sphere, dtp)`.
    ///
    /// Complexity: O(n²) — one union-find pass over the `O(n)` faces of the star for
    /// each of the `O(n)` directions.
    pub fn new(sphere: &Sphere, dtp: &Dtp) -> StarFiber {
        StarFiber::with_shape(sphere, &StarShape::new(sphere), dtp)
    }

    /// [`StarFiber::new`] with the sphere's [`StarShape`] precomputed.
    pub fn with_shape(sphere: &Sphere, shape: &StarShape, dtp: &Dtp) -> StarFiber {
        let n = sphere.n();
        let mut star = Star::default();
        star.prepare(sphere, shape, dtp);
        let nn = n_nodes(sphere, shape);
        let exits: Vec<u32> = (0..sphere.triangles().len() as u32).filter(|&t| star.exit[t as usize]).collect();
        let e = exits.len();
        let exit_positive: Vec<bool> = exits
            .iter()
            .map(|&t| dtp.exit_sign(sphere.triangles()[t as usize]) == crate::predicates::Sign::Positive)
            .collect();
        let edge_types: Vec<u8> = crate::jacobi::edge_types(sphere, dtp).into_iter().map(|t| t.k()).collect();
        let rays = dtp.rays_clockwise();
        let sector_dir = |s: usize| rays[s % n].0 + 1;
        let jac: Vec<usize> = (0..n).filter(|&r| edge_types[rays[r].1 as usize] != 1).collect();
        // All 2n fibers in one buffer: sectors first, then rays.
        let mut comps = vec![0u32; 2 * n * nn];
        let mut counts = vec![0u32; 2 * n];
        for (d, chunk) in comps.chunks_mut(nn).enumerate() {
            let w = if d < n { sector_dir(d) } else { rays[d - n].0 };
            counts[d] = star.fiber(sphere, shape, w, chunk);
        }
        let view = |d: usize| Fiber { comp: &comps[d * nn..(d + 1) * nn], n_comps: counts[d] };
        let sectors: Vec<Fiber> = (0..n).map(view).collect();
        let ray_fibers: Vec<Fiber> = (n..2 * n).map(view).collect();
        let mut sector_violations = 0;
        let mut regular_ray_violations = 0;

        // Per sector: inner matching of the exits (arc components), the circle
        // components (no exit), and a representative node of every component.
        struct SectorData {
            inner: Vec<u8>,
            circles: Vec<u32>,
            reps: Vec<u32>,
        }
        let sector_data: Vec<SectorData> = sectors
            .iter()
            .map(|f| {
                let nc = f.n_comps as usize;
                let mut first = vec![u8::MAX; nc];
                let mut count = vec![0u8; nc];
                let mut inner = vec![0u8; e];
                for (i, &t) in exits.iter().enumerate() {
                    let c = f.comp[t as usize] as usize;
                    count[c] += 1;
                    if first[c] == u8::MAX {
                        first[c] = i as u8;
                    } else {
                        inner[i] = first[c];
                        inner[first[c] as usize] = i as u8;
                    }
                }
                // By the sector rule every component is an arc (2 exits) or a circle.
                sector_violations += count.iter().filter(|&&k| k != 0 && k != 2).count() as u32;
                let circles = (0..nc as u32).filter(|&c| count[c as usize] == 0).collect();
                let mut reps = vec![u32::MAX; nc];
                for (x, &c) in f.comp.iter().enumerate() {
                    if c != u32::MAX && reps[c as usize] == u32::MAX {
                        reps[c as usize] = x as u32;
                    }
                }
                SectorData { inner, circles, reps }
            })
            .collect();

        // Across a regular edge direction (ray r, between sectors r-1 and r) the
        // components map one-to-one and arcs keep their exits (THEORY §4.5). Every
        // node active in a sector is active on its bounding rays (closed cones).
        let mut step = vec![Vec::new(); n];
        for r in 0..n {
            if edge_types[rays[r].1 as usize] != 1 {
                continue;
            }
            let (a, b, ray) = (&sector_data[(r + n - 1) % n], &sector_data[r], &ray_fibers[r]);
            let mut from_ray_b = vec![u32::MAX; ray.n_comps as usize];
            for (cb, &x) in b.reps.iter().enumerate() {
                let rc = ray.comp[x as usize] as usize;
                if from_ray_b[rc] != u32::MAX {
                    regular_ray_violations += 1;
                }
                from_ray_b[rc] = cb as u32;
            }
            if a.reps.len() != b.reps.len() || a.reps.len() != ray.n_comps as usize || a.inner != b.inner {
                regular_ray_violations += 1;
            }
            step[r] = a.reps.iter().map(|&x| from_ray_b[ray.comp[x as usize] as usize]).collect();
        }

        let m = jac.len();
        let mut regular = Vec::new();
        let mut jacobi = Vec::new();
        if m == 0 {
            let d = &sector_data[0];
            regular.push(RegularPart { inner: d.inner.clone(), circles: d.circles.iter().map(|_| (0, 0)).collect() });
        } else {
            for &jr in &jac {
                let f = &ray_fibers[jr];
                let v = rays[jr].1;
                // Node ids: triangles, then link edges (inner triangles), then link
                // vertices (inner edges `C v`), as in `Star::fiber`.
                let inner_edge = sphere.triangles().len() + shape.edges.len() + v as usize;
                jacobi.push(JacobiPart {
                    vertex: v,
                    label: edge_types[v as usize],
                    comp_of_exit: exits.iter().map(|&t| f.comp[t as usize]).collect(),
                    n_comps: f.n_comps,
                    singular: f.comp[inner_edge],
                });
            }
            for i in 0..m {
                // R_i runs from ray jac[i-1] to ray jac[i] clockwise: sectors
                // start .. end-1, crossing the regular rays start+1 .. end-1.
                let start = jac[(i + m - 1) % m];
                let end = jac[i];
                let len = (end + n - start - 1) % n + 1;
                let d = &sector_data[start];
                let mut track: Vec<u32> = (0..d.reps.len() as u32).collect();
                for t in 1..len {
                    let map = &step[(start + t) % n];
                    track = track.iter().map(|&c| if c == u32::MAX { c } else { map[c as usize] }).collect();
                }
                let last = &sector_data[(start + len - 1) % n];
                let (left_ray, right_ray) = (&ray_fibers[start], &ray_fibers[end]);
                let circles = d
                    .circles
                    .iter()
                    .map(|&c| {
                        let lc = left_ray.comp[d.reps[c as usize] as usize];
                        let tc = track[c as usize];
                        let rc = if tc == u32::MAX {
                            regular_ray_violations += 1;
                            0
                        } else {
                            right_ray.comp[last.reps[tc as usize] as usize]
                        };
                        (lc, rc)
                    })
                    .collect();
                regular.push(RegularPart { inner: d.inner.clone(), circles });
            }
        }
        StarFiber {
            exits,
            exit_positive,
            edge_types,
            regular,
            jacobi,
            regular_ray_violations,
            sector_violations,
        }
    }

    /// Number of exit triangles `e` (even).
    pub fn n_exits(&self) -> usize {
        self.exits.len()
    }
}

/// What [`FiberCoder::code`] learnt of a star besides its code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CodedStar {
    /// Number of exit triangles.
    pub exits: usize,
    /// `regular_ray_violations + sector_violations` of the star fiber.
    pub violations: u32,
}

/// Writes the code of a star fiber ([`crate::enumerate::reduced::code_of`] of
/// [`StarFiber::with_shape`]) without building the fiber: the same computation,
/// step for step, on scratch buffers kept from star to star. The enumeration
/// looks the code up in its memo and builds the [`StarFiber`] only for codes it has
/// not seen, checking there that both agree (`enumerate::vertex`).
#[derive(Default)]
pub struct FiberCoder {
    star: Star,
    exits: Vec<u32>,
    edge_types: Vec<u8>,
    rays: Vec<(Dir, u32)>,
    jac: Vec<usize>,
    comps: Vec<u32>,
    counts: Vec<u32>,
    /// Per sector, flattened: inner matchings (`n · e`), representative node of
    /// each component (`n · nn`, first `counts[s]` used), circle components.
    inner: Vec<u8>,
    reps: Vec<u32>,
    circles: Vec<Vec<u32>>,
    first: Vec<u8>,
    count: Vec<u8>,
    /// Per regular ray `r`: sector `r − 1` component → sector `r` component (`n · nn`).
    step: Vec<u32>,
    from_ray_b: Vec<u32>,
    track: Vec<u32>,
}

impl FiberCoder {
    /// Writes the code of `(sphere, dtp)` into `out`; `None` when a count does not
    /// fit the byte code (then use [`StarFiber::with_shape`]).
    pub fn code(&mut self, sphere: &Sphere, shape: &StarShape, dtp: &Dtp, out: &mut Vec<u8>) -> Option<CodedStar> {
        let n = sphere.n();
        let nn = n_nodes(sphere, shape);
        let byte = |v: usize| u8::try_from(v).ok();
        self.star.prepare(sphere, shape, dtp);
        self.exits.clear();
        self.exits.extend((0..sphere.triangles().len() as u32).filter(|&t| self.star.exit[t as usize]));
        let e = self.exits.len();
        self.edge_types.clear();
        self.edge_types.extend((0..n as u32).map(|v| {
            crate::jacobi::EdgeType::from_half_changes(crate::jacobi::sign_changes(sphere, dtp, v) / 2).k()
        }));
        self.rays.clear();
        self.rays.extend((0..n as u32).map(|i| (dtp.ray(i), i)));
        self.rays.sort_unstable();
        self.jac.clear();
        self.jac.extend((0..n).filter(|&r| self.edge_types[self.rays[r].1 as usize] != 1));
        self.comps.resize(2 * n * nn, 0);
        self.counts.resize(2 * n, 0);
        for d in 0..2 * n {
            let w = if d < n { self.rays[d].0 + 1 } else { self.rays[d - n].0 };
            self.counts[d] = self.star.fiber(sphere, shape, w, &mut self.comps[d * nn..(d + 1) * nn]);
        }
        let mut violations = 0u32;
        // Sector data, as in `StarFiber::with_shape`.
        self.inner.resize(n * e, 0);
        self.reps.resize(n * nn, u32::MAX);
        self.circles.resize(n, Vec::new());
        for s in 0..n {
            let comp = &self.comps[s * nn..(s + 1) * nn];
            let nc = self.counts[s] as usize;
            self.first.clear();
            self.first.resize(nc, u8::MAX);
            self.count.clear();
            self.count.resize(nc, 0);
            let inner = &mut self.inner[s * e..(s + 1) * e];
            for (i, &t) in self.exits.iter().enumerate() {
                let c = comp[t as usize] as usize;
                self.count[c] += 1;
                if self.first[c] == u8::MAX {
                    self.first[c] = i as u8;
                } else {
                    inner[i] = self.first[c];
                    inner[self.first[c] as usize] = i as u8;
                }
            }
            violations += self.count.iter().filter(|&&k| k != 0 && k != 2).count() as u32;
            self.circles[s].clear();
            self.circles[s].extend((0..nc as u32).filter(|&c| self.count[c as usize] == 0));
            let reps = &mut self.reps[s * nn..s * nn + nc];
            reps.iter_mut().for_each(|r| *r = u32::MAX);
            for (x, &c) in comp.iter().enumerate() {
                if c != u32::MAX && reps[c as usize] == u32::MAX {
                    reps[c as usize] = x as u32;
                }
            }
        }
        // Regular rays: one-to-one maps between neighbouring sectors.
        self.step.resize(n * nn, u32::MAX);
        for r in 0..n {
            if self.edge_types[self.rays[r].1 as usize] != 1 {
                continue;
            }
            let (sa, sb) = ((r + n - 1) % n, r);
            let (na, nb) = (self.counts[sa] as usize, self.counts[sb] as usize);
            let ray = &self.comps[(n + r) * nn..(n + r + 1) * nn];
            let ray_n = self.counts[n + r] as usize;
            self.from_ray_b.clear();
            self.from_ray_b.resize(ray_n, u32::MAX);
            for cb in 0..nb {
                let rc = ray[self.reps[sb * nn + cb] as usize] as usize;
                if self.from_ray_b[rc] != u32::MAX {
                    violations += 1;
                }
                self.from_ray_b[rc] = cb as u32;
            }
            if na != nb || na != ray_n || self.inner[sa * e..(sa + 1) * e] != self.inner[sb * e..(sb + 1) * e] {
                violations += 1;
            }
            for ca in 0..na {
                self.step[r * nn + ca] = self.from_ray_b[ray[self.reps[sa * nn + ca] as usize] as usize];
            }
        }
        let m = self.jac.len();
        out.clear();
        out.push(byte(e)?);
        out.push(byte(m.max(1))?);
        out.push(byte(m)?);
        if m == 0 {
            out.extend_from_slice(&self.inner[..e]);
            out.push(byte(self.circles[0].len())?);
            for _ in &self.circles[0] {
                out.extend_from_slice(&[0, 0]);
            }
        }
        for i in 0..m {
            let start = self.jac[(i + m - 1) % m];
            let end = self.jac[i];
            let len = (end + n - start - 1) % n + 1;
            out.extend_from_slice(&self.inner[start * e..(start + 1) * e]);
            out.push(byte(self.circles[start].len())?);
            if !self.circles[start].is_empty() {
                self.track.clear();
                self.track.extend(0..self.counts[start]);
                for t in 1..len {
                    let r = (start + t) % n;
                    for c in self.track.iter_mut() {
                        if *c != u32::MAX {
                            *c = self.step[r * nn + *c as usize];
                        }
                    }
                }
                let last = (start + len - 1) % n;
                let left_ray = &self.comps[(n + start) * nn..(n + start + 1) * nn];
                let right_ray = &self.comps[(n + end) * nn..(n + end + 1) * nn];
                for &c in &self.circles[start] {
                    let lc = left_ray[self.reps[start * nn + c as usize] as usize];
                    let tc = self.track[c as usize];
                    let rc = if tc == u32::MAX {
                        violations += 1;
                        0
                    } else {
                        right_ray[self.reps[last * nn + tc as usize] as usize]
                    };
                    out.push(byte(lc as usize)?);
                    out.push(byte(rc as usize)?);
                }
            }
            // The Jacobi part of the ray `end`.
            let v = self.rays[end].1;
            let f = &self.comps[(n + end) * nn..(n + end + 1) * nn];
            out.push(self.edge_types[v as usize]);
            out.push(byte(self.counts[n + end] as usize)?);
            let inner_edge = sphere.triangles().len() + shape.edges.len() + v as usize;
            out.push(byte(f[inner_edge] as usize)?);
            for &t in &self.exits {
                out.push(byte(f[t as usize] as usize)?);
            }
        }
        let tris = sphere.triangles();
        out.extend(
            self.exits.iter().map(|&t| u8::from(dtp.exit_sign(tris[t as usize]) == crate::predicates::Sign::Positive)),
        );
        Some(CodedStar { exits: e, violations })
    }
}
