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
//! | Jacobi edge types (Lemma 7.2), boundary types `j` of edges in `∂M` | [`jacobi`] |
//! | crossings of Jacobi edge images | [`crossing`] |
//! | outer pairings of vertices, edges, crossings | [`outer`] |
//! | the same, output-sensitive, by walking the fiber arcs | [`outer_walk`] |
//! | signature graphs from walk fibers | [`neighbourhood`] |
//! | fiber surfaces and Cartesian fiber surfaces | [`fiber_surface`] |
//! | signature graphs from the Reeb graph of the angle on a fiber surface (second oracle) | [`reeb_oracle`] |

pub mod crossing;
pub mod dyadic;
pub mod exact;
pub mod exponent;
pub mod fiber;
pub mod fiber_surface;
pub mod jacobi;
pub mod neighbourhood;
pub mod outer;
pub mod outer_walk;
pub mod reeb_oracle;
