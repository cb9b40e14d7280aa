//! Geometric oracles for bivariate PL maps (THEORY §7, §8): exact fibers over
//! symbolic points, the Jacobi set and its crossings, outer pairings read off the
//! mesh, signature graphs computed from fibers over walk points, and fiber surfaces.
//!
//! For `reebcat verify`: [`neighbourhood::survey`] returns, for every singular
//! simplex, (a) the raw local data an engine predicts from — link sphere with local
//! labels, DTP read by exact angular comparisons (raw and canonical, with the
//! mirror flag), exit triangles with signs, edge link sides and exit tetrahedra —
//! plus the outer pairing read off the mesh ([`outer`]); and (b) the signature
//! graph computed from walk fibers ([`neighbourhood`]), as a
//! [`crate::signature::RawSignature`].
//!
//! Independence is the point: nothing here calls the combinatorial enumeration;
//! everything is decided per simplex from exact orientation predicates with
//! simulation of simplicity.
//!
//! | concept | module |
//! |---|---|
//! | exact symbolic probe points, SoS expansion | [`exact`] |
//! | fibers through the whole mesh | [`fiber`] |
//! | Jacobi edge types (Lemma 7.2) | [`jacobi`] |
//! | crossings of Jacobi edge images | [`crossing`] |
//! | outer pairings of vertices, edges, crossings | [`outer`] |
//! | the same, output-sensitive, by walking the fiber arcs | [`outer_walk`] |
//! | signature graphs from walk fibers | [`neighbourhood`] |
//! | fiber surfaces and Cartesian fiber surfaces | [`fiber_surface`] |
//! | signature graphs from the Reeb graph of the angle on a fiber surface (second oracle) | [`reeb_oracle`] |

pub mod crossing;
pub mod exact;
pub mod fiber;
pub mod fiber_surface;
pub mod jacobi;
pub mod neighbourhood;
pub mod outer;
pub mod outer_walk;
pub mod reeb_oracle;

use crate::map::BivariateMap;

/// A seeded random map with integer values in `0..range` (splitmix64), for tests
/// and for `--random-map` on meshes without fields. Small ranges make ties and
/// collinearities common, which exercises simulation of simplicity.
pub fn random_integer_map(n_vertices: usize, seed: u64, range: u64) -> BivariateMap {
    let mut s = seed;
    let mut next = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let range = range.max(1);
    let values = (0..n_vertices)
        .map(|_| [(next() % range) as f64, (next() % range) as f64])
        .collect();
    BivariateMap::new(values).expect("integer values are finite")
}
