//! The 2-sheets of THEORY §9.3 by the definition: fiber components over every face
//! of the arrangement of all edge images, glued across every arc.
//!
//! Over a face `φ` the fiber meets exactly the triangles whose image contains
//! `φ`; its components ([`crate::bivariate::fiber`], over the face's sample probe)
//! are the classes of those triangles under "share a tetrahedron". Across an arc
//! of the image of edge `e` from `φ` to `ψ`:
//! * a component containing no triangle of `star(e)` continues: the same
//!   triangles on both sides (checked, an internal error otherwise);
//! * if exactly one component on each side contains triangles of `star(e)`, the
//!   two are the same sheet (a regular edge always; a Jacobi edge's 1→1 passage);
//! * every other component begins or ends a sheet there.
//!
//! The sheets are the classes of the pairs `(φ, c)` under these identifications
//! (union-find).
//!
//! Complexity: O(F · T) for the face fibers (each an O(T) scan of the mesh), run in
//! parallel over faces, then O(Σ fiber sizes) for the gluing.

use std::collections::HashMap;

use rayon::prelude::*;

use crate::bivariate::exact::Probe;
use crate::bivariate::fiber::{fiber, BivariateMesh, Face, Fiber};
use crate::error::{Error, Result};
use crate::mesh::NONE;
use crate::bivariate::fiber::UnionFind;

use super::arrangement::Arrangement;

/// One fiber component over a face.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Component {
    /// The triangles it meets, increasing.
    pub triangles: Vec<u32>,
    /// The tetrahedra it passes through, increasing (the sheet's domain
    /// region); the traversal leaves it empty, as the triangles determine it.
    pub tets: Vec<u32>,
    /// Whether it is an arc (ends on `∂M`) rather than a circle.
    pub arc: bool,
}

impl Component {
    /// Whether it meets a triangle containing both `a` and `b` (a triangle of the
    /// star of edge `ab`), or, with `a == b`, a triangle containing `a`.
    pub fn touches(&self, tris: &[[u32; 3]], a: u32, b: u32) -> bool {
        self.triangles.iter().any(|&t| {
            let t = tris[t as usize];
            t.contains(&a) && t.contains(&b)
        })
    }
}

/// The components of `fib`, the fiber over `probe` (named in errors): a sample
/// inside a face meets triangles only, anything else is an internal error.
pub fn components_of(cx: &crate::mesh::Complex, fib: &Fiber, probe: &Probe) -> Result<Vec<Component>> {
    let mut comps: Vec<Component> =
        (0..fib.n_components).map(|_| Component { triangles: Vec::new(), tets: Vec::new(), arc: false }).collect();
    for (i, face) in fib.faces.iter().enumerate() {
        let c = &mut comps[fib.component[i] as usize];
        match *face {
            Face::Triangle(t) => {
                c.triangles.push(t);
                c.arc |= cx.triangle_tets()[t as usize][1] == NONE;
            }
            other => {
                return Err(Error::Internal(format!(
                    "the sample probe {} meets {other:?}, not only triangles",
                    probe.label()
                )))
            }
        }
    }
    for at in &fib.tets {
        comps[fib.component[at.faces[0]] as usize].tets.push(at.tet);
    }
    // Triangles come sorted from the fiber; tetrahedra increasing too.
    Ok(comps)
}

/// The fiber components over every face of the arrangement.
pub fn face_fibers(mesh: &BivariateMesh, arr: &Arrangement) -> Result<Vec<Vec<Component>>> {
    (0..arr.n_faces() as u32)
        .into_par_iter()
        .map(|f| {
            let probe = arr.face_probe(mesh, f);
            components_of(mesh.complex(), &fiber(mesh, &probe), &probe)
        })
        .collect()
}

/// The sheets of the definition: node `(face, component)` numbered
/// `offset[face] + component`, and each node's sheet.
#[derive(Clone, Debug)]
pub struct SheetLabels {
    /// Per face, the number of its first node.
    pub offset: Vec<usize>,
    /// Per node, its sheet (numbered in order of first node).
    pub sheet: Vec<u32>,
    pub n_sheets: usize,
}

impl SheetLabels {
    /// The sheet of component `c` over face `f`.
    pub fn of(&self, f: u32, c: usize) -> u32 {
        self.sheet[self.offset[f as usize] + c]
    }
}

/// Glues the face fibers across every arc (module doc).
pub fn glue(mesh: &BivariateMesh, arr: &Arrangement, fibers: &[Vec<Component>]) -> Result<SheetLabels> {
    let cx = mesh.complex();
    let tris = cx.triangles();
    let mut offset = Vec::with_capacity(fibers.len());
    let mut n = 0usize;
    for f in fibers {
        offset.push(n);
        n += f.len();
    }
    let mut uf = UnionFind::new(n);
    for h in (0..arr.half_edges.len() as u32).step_by(2) {
        let he = &arr.half_edges[h as usize];
        let (phi, psi) = (he.face, arr.right_face(h));
        if phi == psi {
            return Err(Error::Internal(format!("arrangement: arc {} has one face on both sides", h / 2)));
        }
        let [a, b] = cx.edges()[he.edge as usize];
        let (left, right) = (&fibers[phi as usize], &fibers[psi as usize]);
        let by_first: HashMap<u32, usize> =
            right.iter().enumerate().filter_map(|(i, c)| c.triangles.first().map(|&t| (t, i))).collect();
        let mut touching = [Vec::new(), Vec::new()];
        for (i, c) in left.iter().enumerate() {
            if c.touches(tris, a, b) {
                touching[0].push(i);
                continue;
            }
            let j = c.triangles.first().and_then(|t| by_first.get(t)).copied();
            match j {
                Some(j) if right[j] == *c => {
                    uf.union((offset[phi as usize] + i) as u32, (offset[psi as usize] + j) as u32)
                }
                _ => {
                    return Err(Error::Internal(format!(
                        "across the image of edge {a}-{b}: a component away from its star does not continue"
                    )))
                }
            }
        }
        for (j, c) in right.iter().enumerate() {
            if c.touches(tris, a, b) {
                touching[1].push(j);
            }
        }
        if let ([i], [j]) = (&touching[0][..], &touching[1][..]) {
            uf.union((offset[phi as usize] + i) as u32, (offset[psi as usize] + j) as u32);
        }
    }
    let (sheet, n_sheets) = uf.labels();
    Ok(SheetLabels { offset, sheet, n_sheets })
}
