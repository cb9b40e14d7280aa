//! Geometric oracles for bivariate PL maps (THEORY §7, §8): exact fibers over
//! symbolic points, the Jacobi set and its crossings, outer pairings read off the
//! mesh, signature graphs computed from fibers over walk points, and fiber surfaces.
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
//! | signature graphs from walk fibers | [`neighbourhood`] |
//! | fiber surfaces and Cartesian fiber surfaces | [`fiber_surface`] |

pub mod exact;
pub mod fiber;
