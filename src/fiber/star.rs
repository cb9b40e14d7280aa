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

use super::union_find::UnionFind;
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
struct Fiber {
    /// Component of each node, or `u32::MAX` when inactive.
    comp: Vec<u32>,
    n_comps: u32,
}

struct Star<'a> {
    sphere: &'a Sphere,
    dtp: &'a Dtp,
    /// Edge ids of each triangle's three sides.
    tri_edges: Vec<[u32; 3]>,
    edges: Vec<[u32; 2]>,
    exit: Vec<bool>,
}

impl<'a> Star<'a> {
    fn new(sphere: &'a Sphere, dtp: &'a Dtp) -> Self {
        let edges = sphere.edges();
        let id = |a: u32, b: u32| -> u32 {
            let key = [a.min(b), a.max(b)];
            edges.binary_search(&key).expect("triangle side is an edge") as u32
        };
        let tri_edges =
            sphere.triangles().iter().map(|t| [id(t[0], t[1]), id(t[1], t[2]), id(t[0], t[2])]).collect();
        let exit = sphere.triangles().iter().map(|&t| dtp.is_exit(t)).collect();
        Star { sphere, dtp, tri_edges, edges, exit }
    }

    fn n_nodes(&self) -> usize {
        self.sphere.triangles().len() + self.edges.len() + self.sphere.n()
    }

    fn fiber(&self, w: Dir) -> Fiber {
        let nf = self.sphere.triangles().len();
        let ne = self.edges.len();
        let mut uf = UnionFind::new(self.n_nodes());
        let mut active = vec![false; self.n_nodes()];
        let edge_active: Vec<bool> =
            self.edges.iter().map(|&[a, b]| self.dtp.in_cone2(a, b, w)).collect();
        for (t, tri) in self.sphere.triangles().iter().enumerate() {
            let mut faces: [u32; 7] = [0; 7];
            let mut k = 0;
            if self.exit[t] {
                faces[k] = t as u32;
                k += 1;
            }
            for &e in &self.tri_edges[t] {
                if edge_active[e as usize] {
                    faces[k] = (nf + e as usize) as u32;
                    k += 1;
                }
            }
            for &v in tri {
                if self.dtp.inner_edge_active(v, w) {
                    faces[k] = (nf + ne + v as usize) as u32;
                    k += 1;
                }
            }
            // Active tetrahedron iff it has an active face (sector rule).
            for i in 0..k {
                active[faces[i] as usize] = true;
                uf.union(faces[0], faces[i]);
            }
        }
        let mut comp = vec![u32::MAX; self.n_nodes()];
        let mut root_id = std::collections::HashMap::new();
        for x in 0..self.n_nodes() {
            if active[x] {
                let r = uf.find(x as u32);
                let next = root_id.len() as u32;
                comp[x] = *root_id.entry(r).or_insert(next);
            }
        }
        Fiber { comp, n_comps: root_id.len() as u32 }
    }
}

impl StarFiber {
    /// Computes the reduced star fiber of `(sphere, dtp)`.
    ///
    /// Complexity: O(n²) — one union-find pass over the `O(n)` faces of the star for
    /// each of the `O(n)` directions.
    pub fn new(sphere: &Sphere, dtp: &Dtp) -> StarFiber {
        let n = sphere.n();
        let star = Star::new(sphere, dtp);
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
        let sectors: Vec<Fiber> = (0..n).map(|s| star.fiber(sector_dir(s))).collect();
        let ray_fibers: Vec<Fiber> = (0..n).map(|r| star.fiber(rays[r].0)).collect();
        let mut sector_violations = 0;
        let mut regular_ray_violations = 0;

        // Inner matching of a sector, and its circle components.
        let inner_of = |f: &Fiber, viol: &mut u32| -> (Vec<u8>, Vec<u32>) {
            let mut by_comp: Vec<Vec<u8>> = vec![Vec::new(); f.n_comps as usize];
            for (i, &t) in exits.iter().enumerate() {
                by_comp[f.comp[t as usize] as usize].push(i as u8);
            }
            let mut inner = vec![0u8; e];
            let mut circles = Vec::new();
            for (c, xs) in by_comp.iter().enumerate() {
                match xs.len() {
                    0 => circles.push(c as u32),
                    2 => {
                        inner[xs[0] as usize] = xs[1];
                        inner[xs[1] as usize] = xs[0];
                    }
                    _ => *viol += 1,
                }
            }
            (inner, circles)
        };
        // A representative node of every component of a fiber.
        let reps = |f: &Fiber| -> Vec<u32> {
            let mut r = vec![u32::MAX; f.n_comps as usize];
            for (x, &c) in f.comp.iter().enumerate() {
                if c != u32::MAX && r[c as usize] == u32::MAX {
                    r[c as usize] = x as u32;
                }
            }
            r
        };

        // Map sector-s components to sector-(s+1) components across ray s+1.
        // Every node active in a sector is active on both bounding rays (closed cones).
        let step = |s: usize, viol: &mut u32| -> Vec<u32> {
            let (a, b) = (&sectors[s % n], &sectors[(s + 1) % n]);
            let ray = &ray_fibers[(s + 1) % n];
            let to_ray_a: Vec<u32> = reps(a).iter().map(|&x| ray.comp[x as usize]).collect();
            let mut from_ray_b = vec![u32::MAX; ray.n_comps as usize];
            for (cb, &x) in reps(b).iter().enumerate() {
                let rc = ray.comp[x as usize] as usize;
                if from_ray_b[rc] != u32::MAX {
                    *viol += 1;
                }
                from_ray_b[rc] = cb as u32;
            }
            if a.n_comps != b.n_comps || a.n_comps != ray.n_comps {
                *viol += 1;
            }
            to_ray_a.iter().map(|&rc| from_ray_b[rc as usize]).collect()
        };

        let m = jac.len();
        let mut regular = Vec::new();
        let mut jacobi = Vec::new();
        if m == 0 {
            let (inner, circles) = inner_of(&sectors[0], &mut sector_violations);
            for s in 1..n {
                inner_of(&sectors[s], &mut sector_violations);
            }
            for s in 0..n {
                step(s, &mut regular_ray_violations);
            }
            regular.push(RegularPart { inner, circles: circles.iter().map(|_| (0, 0)).collect() });
        } else {
            for &jr in &jac {
                let f = &ray_fibers[jr];
                let v = rays[jr].1;
                jacobi.push(JacobiPart {
                    vertex: v,
                    label: edge_types[v as usize],
                    comp_of_exit: exits.iter().map(|&t| f.comp[t as usize]).collect(),
                    n_comps: f.n_comps,
                });
            }
            for i in 0..m {
                // R_i runs from ray jac[i-1] to ray jac[i] clockwise.
                let start = jac[(i + m - 1) % m];
                let end = jac[i];
                let len = (end + n - start - 1) % n + 1; // number of sectors, >= 1
                let first = start;
                let (inner, circles) = inner_of(&sectors[first], &mut sector_violations);
                // Track every component from the first to the last sector.
                let mut track: Vec<u32> = (0..sectors[first].n_comps).collect();
                for t in 0..len - 1 {
                    let s = (first + t) % n;
                    let map = step(s, &mut regular_ray_violations);
                    // Arcs keep their exit points across a regular edge direction.
                    if inner_of(&sectors[(s + 1) % n], &mut sector_violations).0 != inner {
                        regular_ray_violations += 1;
                    }
                    track = track.iter().map(|&c| if c == u32::MAX { c } else { map[c as usize] }).collect();
                }
                let last = (first + len - 1) % n;
                let first_reps = reps(&sectors[first]);
                let last_reps = reps(&sectors[last]);
                let left_ray = &ray_fibers[start];
                let right_ray = &ray_fibers[end];
                let circles = circles
                    .iter()
                    .map(|&c| {
                        let lc = left_ray.comp[first_reps[c as usize] as usize];
                        let tc = track[c as usize];
                        let rc = if tc == u32::MAX {
                            regular_ray_violations += 1;
                            0
                        } else {
                            right_ray.comp[last_reps[tc as usize] as usize]
                        };
                        (lc, rc)
                    })
                    .collect();
                regular.push(RegularPart { inner, circles });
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
