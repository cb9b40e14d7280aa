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
//!
//! **Boundary vertices** (proofs/boundary.md, Lemma B9): the link is a triangulated
//! disk `D` ([`StarFiber::for_disk`]). The inner triangles `C a b` over boundary
//! edges `ab` of `D`, and the central edges `C v` over boundary vertices `v`, lie
//! in `∂M`: a fiber point on one of them is an end of an arc. So a component of the
//! star fiber in a sector has two ends among the exit triangles and those faces
//! (or none: a circle), an exit triangle's inner arc may end on `∂M` (it is then its
//! own partner in [`RegularPart::inner`]), and an arc with both ends on `∂M` and no
//! exit is a *free arc*, tracked like a circle. A central edge `C v` with `v` on
//! `∂D` is an edge of `∂M`, typed by the sign changes along its link path
//! ([`crate::jacobi::disk_edge_labels`]); its ray is a Jacobi direction unless it
//! changes side once.

use crate::union_find::UnionFind;
use crate::dtp::sector::Dir;
use crate::dtp::Dtp;
use crate::disk::Disk;
use crate::jacobi::is_regular_label;
use crate::sphere::Sphere;

/// What one regular region contributes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegularPart {
    /// Inner matching of the exit triangles (indices into [`StarFiber::exits`]);
    /// at a boundary vertex an exit whose inner arc ends on `∂M` is its own partner.
    pub inner: Vec<u8>,
    /// Circles: (star component at the Jacobi region before, at the one after).
    pub circles: Vec<(u32, u32)>,
    /// Free arcs (both ends on `∂M`, no exit; boundary vertices only), as circles.
    pub free_arcs: Vec<(u32, u32)>,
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
    /// Per star component: whether it meets `∂M` inside the star (boundary
    /// vertices only; all `false` for a sphere link).
    pub on_boundary: Vec<bool>,
}

/// The star fiber of `(L, DTP)`, reduced per region (see the module docs).
#[derive(Clone, Debug)]
pub struct StarFiber {
    /// Exit triangles (indices into `sphere.triangles()`), in triangle order.
    pub exits: Vec<u32>,
    /// Whether the image of each exit triangle is positively oriented.
    pub exit_positive: Vec<bool>,
    /// Jacobi label of every central edge, by link vertex: its type `k`, or for an
    /// edge in `∂M` [`crate::jacobi::boundary_label`]`(j)`.
    pub edge_types: Vec<u8>,
    /// `R_0 … R_{m-1}`; for a vertex with no Jacobi edge, the single region.
    pub regular: Vec<RegularPart>,
    /// `J_0 … J_{m-1}` in clockwise order; `J_i` follows `R_i`.
    pub jacobi: Vec<JacobiPart>,
    /// Regular-edge directions across which the components did not map one-to-one
    /// (THEORY §4.5 asserts there are none; tests check it).
    pub regular_ray_violations: u32,
    /// Sectors in which some component had other than 0 or 2 ends (exit
    /// triangles and, at a boundary vertex, faces in `∂M`; impossible by the sector
    /// rule; tests check it).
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
    /// Number of link vertices and the link triangles (counterclockwise).
    n: usize,
    triangles: Vec<[u32; 3]>,
    edges: Vec<[u32; 2]>,
    /// Per link edge: whether it is on the link's boundary (one triangle), so that
    /// its inner triangle lies in `∂M`.
    boundary_edge: Vec<bool>,
    /// Per link vertex: whether it is on the link's boundary (its central edge
    /// lies in `∂M`).
    boundary_vertex: Vec<bool>,
    tri_edges: Vec<[u32; 3]>,
    /// The two triangles on either side of each edge.
    edge_tris: Vec<[u32; 2]>,
    /// One triangle at each vertex.
    tri_at: Vec<u32>,
}

impl StarShape {
    /// The shape of `C * sphere`.
    pub fn new(sphere: &Sphere) -> StarShape {
        StarShape::of_link(sphere.n(), sphere.triangles(), sphere.edges())
    }

    /// The shape of `C * disk`, a boundary vertex's star.
    pub fn of_disk(disk: &Disk) -> StarShape {
        StarShape::of_link(disk.n(), disk.triangles(), disk.edges())
    }

    fn of_link(n: usize, triangles: &[[u32; 3]], edges: Vec<[u32; 2]>) -> StarShape {
        let id = |a: u32, b: u32| -> u32 {
            let key = [a.min(b), a.max(b)];
            edges.binary_search(&key).expect("triangle side is an edge") as u32
        };
        let tri_edges: Vec<[u32; 3]> =
            triangles.iter().map(|t| [id(t[0], t[1]), id(t[1], t[2]), id(t[0], t[2])]).collect();
        let mut edge_tris = vec![[u32::MAX; 2]; edges.len()];
        for (t, sides) in tri_edges.iter().enumerate() {
            for &e in sides {
                let slot = &mut edge_tris[e as usize];
                slot[usize::from(slot[0] != u32::MAX)] = t as u32;
            }
        }
        let mut tri_at = vec![u32::MAX; n];
        for (t, tri) in triangles.iter().enumerate().rev() {
            for &v in tri {
                tri_at[v as usize] = t as u32;
            }
        }
        let boundary_edge: Vec<bool> = edge_tris.iter().map(|t| t[1] == u32::MAX).collect();
        let mut boundary_vertex = vec![false; n];
        for (e, &[a, b]) in edges.iter().enumerate() {
            if boundary_edge[e] {
                boundary_vertex[a as usize] = true;
                boundary_vertex[b as usize] = true;
            }
        }
        StarShape { n, triangles: triangles.to_vec(), edges, boundary_edge, boundary_vertex, tri_edges, edge_tris, tri_at }
    }

    /// Whether node `x` of the star's face graph (see [`n_nodes`]) lies in `∂M`.
    fn on_boundary(&self, x: usize) -> bool {
        let (nf, ne) = (self.triangles.len(), self.edges.len());
        (nf..nf + ne).contains(&x) && self.boundary_edge[x - nf] || x >= nf + ne && self.boundary_vertex[x - nf - ne]
    }

    /// The link edges as sorted pairs, sorted.
    pub fn edges(&self) -> &[[u32; 2]] {
        &self.edges
    }

    /// The two triangles on either side of each edge (a sphere's edge has two; a
    /// disk's boundary edge has one, then `u32::MAX`).
    pub fn edge_triangles(&self) -> &[[u32; 2]] {
        &self.edge_tris
    }

    /// A triangle containing vertex `v`.
    pub fn triangle_at(&self, v: usize) -> u32 {
        self.tri_at[v]
    }
}

/// The star's per-direction fiber computation on the faces of the star, with
/// scratch buffers reused for every direction: the plain construction that
/// [`super::coder::FiberCoder`] is checked against.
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
    fn prepare(&mut self, shape: &StarShape, dtp: &Dtp) {
        self.exit.clear();
        self.exit.extend(shape.triangles.iter().map(|&t| dtp.is_exit(t)));
        let nn = n_nodes(shape);
        // Each inner triangle's cone as (first direction, clockwise length), so that
        // membership is one subtraction (the same closed cone as `Dtp::in_cone2`).
        let m = 4 * shape.n;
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
        for v in 0..shape.n as u32 {
            self.vertex_at[dtp.ray(v)] = v;
        }
        self.active.resize(nn, false);
        self.edge_active.resize(shape.edges.len(), false);
        self.id_of_root.resize(nn, u32::MAX);
    }

    /// Writes the component of every node at direction `w` into `comp` and returns
    /// the number of components.
    fn fiber(&mut self, shape: &StarShape, w: Dir, comp: &mut [u32]) -> u32 {
        let nf = shape.triangles.len();
        let ne = shape.edges.len();
        let nn = n_nodes(shape);
        let m = self.vertex_at.len();
        self.uf.reset(nn);
        self.active[..nn].iter_mut().for_each(|a| *a = false);
        for (e, &(lo, len)) in self.cones.iter().enumerate() {
            let off = if w >= lo { w - lo } else { w + m - lo };
            self.edge_active[e] = off <= len;
        }
        // The inner edge `C v` is active exactly on its own ray.
        let ray_vertex = self.vertex_at[w];
        for (t, tri) in shape.triangles.iter().enumerate() {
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
fn n_nodes(shape: &StarShape) -> usize {
    shape.triangles.len() + shape.edges.len() + shape.n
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
        let labels: Vec<u8> = crate::jacobi::edge_types(sphere, dtp).into_iter().map(|t| t.k()).collect();
        StarFiber::build(shape, dtp, labels)
    }

    /// The reduced star fiber of a boundary vertex with link `disk` (module docs;
    /// proofs/boundary.md, Lemma B9). Exits index `disk.triangles()`.
    ///
    /// Complexity: O(n²), as [`StarFiber::new`].
    pub fn for_disk(disk: &Disk, dtp: &Dtp) -> StarFiber {
        StarFiber::for_disk_with_shape(disk, &StarShape::of_disk(disk), dtp)
    }

    /// [`StarFiber::for_disk`] with the disk's [`StarShape`] precomputed.
    pub fn for_disk_with_shape(disk: &Disk, shape: &StarShape, dtp: &Dtp) -> StarFiber {
        StarFiber::build(shape, dtp, crate::jacobi::disk_edge_labels(disk, dtp))
    }

    fn build(shape: &StarShape, dtp: &Dtp, edge_types: Vec<u8>) -> StarFiber {
        let n = shape.n;
        assert_eq!(dtp.n(), n, "link and DTP must have the same vertices");
        let mut star = Star::default();
        star.prepare(shape, dtp);
        let nn = n_nodes(shape);
        let exits: Vec<u32> = (0..shape.triangles.len() as u32).filter(|&t| star.exit[t as usize]).collect();
        let e = exits.len();
        let exit_positive: Vec<bool> = exits
            .iter()
            .map(|&t| dtp.exit_sign(shape.triangles[t as usize]) == crate::predicates::Sign::Positive)
            .collect();
        let rays = dtp.rays_clockwise();
        let sector_dir = |s: usize| rays[s % n].0 + 1;
        let jac: Vec<usize> = (0..n).filter(|&r| !is_regular_label(edge_types[rays[r].1 as usize])).collect();
        // All 2n fibers in one buffer: sectors first, then rays.
        let mut comps = vec![0u32; 2 * n * nn];
        let mut counts = vec![0u32; 2 * n];
        for (d, chunk) in comps.chunks_mut(nn).enumerate() {
            let w = if d < n { sector_dir(d) } else { rays[d - n].0 };
            counts[d] = star.fiber(shape, w, chunk);
        }
        let view = |d: usize| Fiber { comp: &comps[d * nn..(d + 1) * nn], n_comps: counts[d] };
        let sectors: Vec<Fiber> = (0..n).map(view).collect();
        let ray_fibers: Vec<Fiber> = (n..2 * n).map(view).collect();
        let mut sector_violations = 0;
        let mut regular_ray_violations = 0;

        // Per sector: inner matching of the exits (arc components; an exit whose arc
        // ends on ∂M its own partner), the circles and free arcs (no exit), and a
        // representative node of every component.
        struct SectorData {
            inner: Vec<u8>,
            circles: Vec<u32>,
            free_arcs: Vec<u32>,
            reps: Vec<u32>,
        }
        let sector_data: Vec<SectorData> = sectors
            .iter()
            .map(|f| {
                let nc = f.n_comps as usize;
                let mut first = vec![u8::MAX; nc];
                let mut count = vec![0u8; nc];
                let mut ends_on_boundary = vec![0u8; nc];
                let mut inner: Vec<u8> = (0..e as u8).collect();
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
                for (x, &c) in f.comp.iter().enumerate() {
                    if c != u32::MAX && shape.on_boundary(x) {
                        ends_on_boundary[c as usize] += 1;
                    }
                }
                // By the sector rule every component is an arc (2 ends) or a circle.
                sector_violations +=
                    (0..nc).filter(|&c| !matches!(count[c] + ends_on_boundary[c], 0 | 2)).count() as u32;
                let circles = (0..nc as u32).filter(|&c| count[c as usize] + ends_on_boundary[c as usize] == 0).collect();
                let free_arcs = (0..nc as u32).filter(|&c| count[c as usize] == 0 && ends_on_boundary[c as usize] > 0).collect();
                let mut reps = vec![u32::MAX; nc];
                for (x, &c) in f.comp.iter().enumerate() {
                    if c != u32::MAX && reps[c as usize] == u32::MAX {
                        reps[c as usize] = x as u32;
                    }
                }
                SectorData { inner, circles, free_arcs, reps }
            })
            .collect();

        // Across a regular edge direction (ray r, between sectors r-1 and r) the
        // components map one-to-one and arcs keep their exits (THEORY §4.5). Every
        // node active in a sector is active on its bounding rays (closed cones).
        let mut step = vec![Vec::new(); n];
        for r in 0..n {
            if !is_regular_label(edge_types[rays[r].1 as usize]) {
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
            regular.push(RegularPart {
                inner: d.inner.clone(),
                circles: d.circles.iter().map(|_| (0, 0)).collect(),
                free_arcs: d.free_arcs.iter().map(|_| (0, 0)).collect(),
            });
        } else {
            for &jr in &jac {
                let f = &ray_fibers[jr];
                let v = rays[jr].1;
                // Node ids: triangles, then link edges (inner triangles), then link
                // vertices (inner edges `C v`), as in `Star::fiber`.
                let inner_edge = shape.triangles.len() + shape.edges.len() + v as usize;
                let mut on_boundary = vec![false; f.n_comps as usize];
                for (x, &c) in f.comp.iter().enumerate() {
                    if c != u32::MAX && shape.on_boundary(x) {
                        on_boundary[c as usize] = true;
                    }
                }
                jacobi.push(JacobiPart {
                    vertex: v,
                    label: edge_types[v as usize],
                    comp_of_exit: exits.iter().map(|&t| f.comp[t as usize]).collect(),
                    n_comps: f.n_comps,
                    singular: f.comp[inner_edge],
                    on_boundary,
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
                // A circle or free arc, followed from the sector after J_{i-1} to the
                // one before J_i: its star components at both Jacobi directions.
                let mut ends = |c: u32| {
                    let lc = left_ray.comp[d.reps[c as usize] as usize];
                    let tc = track[c as usize];
                    let rc = if tc == u32::MAX {
                        regular_ray_violations += 1;
                        0
                    } else {
                        right_ray.comp[last.reps[tc as usize] as usize]
                    };
                    (lc, rc)
                };
                let circles = d.circles.iter().map(|&c| ends(c)).collect();
                let free_arcs = d.free_arcs.iter().map(|&c| ends(c)).collect();
                regular.push(RegularPart { inner: d.inner.clone(), circles, free_arcs });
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
