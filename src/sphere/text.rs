//! The triangles text format of the sphere fixtures: `"0 1 2;0 1 3;0 2 3;1 2 3"`.
//!
//! Triangles are separated by `;`, vertices by whitespace or commas; vertices are
//! `0..n` with `n` one more than the largest vertex named. Orientation is not needed:
//! the triangles are oriented coherently from the first one.

use super::Sphere;
use crate::error::{Error, Result};

/// Parses a sphere from triangles text, validating that it is a triangulated 2-sphere
/// (every vertex used, links single cycles, Euler characteristic 2).
///
/// Complexity: `O(n log n)`.
pub fn parse_triangles(text: &str) -> Result<Sphere> {
    let mut tris = Vec::new();
    for (k, part) in text.split(';').enumerate() {
        let part = part.trim();
        if part.is_empty() {
            continue;
        }
        let vs: Vec<u32> = part
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|x| !x.is_empty())
            .map(|x| {
                x.parse::<u32>().map_err(|_| {
                    Error::Input(format!(
                        "sphere text: triangle {} ('{part}'): '{x}' is not a vertex number",
                        k + 1
                    ))
                })
            })
            .collect::<Result<_>>()?;
        let [a, b, c] = vs[..] else {
            return Err(Error::Input(format!(
                "sphere text: triangle {} ('{part}') has {} vertices, not 3",
                k + 1,
                vs.len()
            )));
        };
        tris.push([a, b, c]);
    }
    if tris.is_empty() {
        return Err(Error::Input("sphere text: no triangles".into()));
    }
    let max = tris.iter().flatten().copied().max().unwrap_or(0);
    if max > 10_000 {
        return Err(Error::Input(format!(
            "sphere text: vertex {max} is too large"
        )));
    }
    let n = max as usize + 1;
    Sphere::from_triangles(n, &tris)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_fixture_lines_and_rejects_non_spheres() {
        let s = parse_triangles("0 1 2;0 1 3;0 2 3;1 2 3").unwrap();
        assert_eq!(s.n(), 4);
        assert!(parse_triangles("0 1 2;0 1 3;0 2 3").is_err());
        assert!(parse_triangles("0 1;0 1 3").is_err());
        assert!(parse_triangles("0 1 x").is_err());
        assert!(parse_triangles("").is_err());
        // Two tetrahedron boundaries sharing nothing: not connected.
        assert!(parse_triangles("0 1 2;0 1 3;0 2 3;1 2 3;4 5 6;4 5 7;4 6 7;5 6 7").is_err());
    }
}
