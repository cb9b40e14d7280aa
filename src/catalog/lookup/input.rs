//! Raw inputs of a lookup — a vertex star `(sphere, DTP, outer pairing)` or an
//! edge `(k, outer pairing)` — and the signature graphs they give (THEORY §2,
//! §4.5), as `reebcat lookup --vertex` and `--edge` read them.

use crate::dtp::Dtp;
use crate::error::{Error, Result};
use crate::predict::{predict, LocalData};
use crate::signature::RawSignature;
use crate::sphere::Sphere;

/// Parses a sphere given as triangles text (`0 1 2;0 1 3;…`) or as a sphere code
/// (`n:lists`, see `sphere::canonical`; recognised by its `:`).
pub fn parse_sphere(text: &str) -> Result<Sphere> {
    if text.contains(':') {
        Sphere::from_code(text.trim())
    } else {
        crate::sphere::text::parse_triangles(text)
    }
}

/// The same labelled sphere with its triangles in sorted order (the exit numbering
/// of [`vertex_signature`]).
pub fn sorted_sphere(s: &Sphere) -> Result<Sphere> {
    Sphere::from_triangles(s.n(), &s.sorted_triangles())
}

/// Parses an outer pairing `0-3,1-2` on `points` points into a partner array,
/// checking that it is a perfect matching.
pub fn parse_pairing(text: &str, points: usize) -> Result<Vec<u8>> {
    let bad = |m: String| Error::Input(format!("pairing '{text}': {m}"));
    let mut partner = vec![u8::MAX; points];
    for pair in text
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|p| !p.is_empty())
    {
        let (a, b) = pair
            .split_once('-')
            .ok_or_else(|| bad(format!("'{pair}' is not a pair a-b")))?;
        let num = |x: &str| -> Result<usize> {
            let v: usize = x
                .trim()
                .parse()
                .map_err(|_| bad(format!("'{x}' is not a number")))?;
            if v >= points {
                return Err(bad(format!("point {v} out of range 0..{points}")));
            }
            Ok(v)
        };
        let (a, b) = (num(a)?, num(b)?);
        if a == b || partner[a] != u8::MAX || partner[b] != u8::MAX {
            return Err(bad(format!(
                "point {} is paired twice",
                if partner[a] != u8::MAX || a == b {
                    a
                } else {
                    b
                }
            )));
        }
        partner[a] = b as u8;
        partner[b] = a as u8;
    }
    if let Some(x) = partner.iter().position(|&p| p == u8::MAX) {
        return Err(bad(format!(
            "point {x} is unpaired ({points} points need {} pairs)",
            points / 2
        )));
    }
    Ok(partner)
}

/// The signature graph of a vertex star: `sphere` (triangles text or code), `dtp`
/// (half word, e.g. `v0 v1 ~v2 v3`), and the outer pairing of the exit triangles.
///
/// Exit triangles are numbered in the order of [`StarFiber::exits`] for the
/// sphere with its triangles in *sorted* order (sorted vertex triples, sorted), so
/// the numbering depends only on the labelled sphere, not on how its triangles
/// were listed; for the sorted triangles text of a representative it is the
/// order of `StarFiber::new(parse_triangles(text), dtp).exits`.
/// `None` for a vertex without Jacobi edges.
pub fn vertex_signature(sphere: &str, dtp: &str, pairing: &str) -> Result<Option<RawSignature>> {
    let s = sorted_sphere(&parse_sphere(sphere)?)?;
    let d: Dtp = dtp.parse()?;
    if d.n() != s.n() {
        return Err(Error::Input(format!(
            "the DTP has {} symbols but the sphere {} vertices",
            d.n(),
            s.n()
        )));
    }
    let exits = crate::fiber::star::StarFiber::new(&s, &d).n_exits();
    let o = parse_pairing(pairing, exits)?;
    Ok(predict(&LocalData::Vertex { sphere: &s, dtp: &d }, &o)?.graph().cloned())
}

/// The signature graph of an edge of type `k` with outer pairing `pairing` on its
/// `2k` exit points (pair swap, Lemma 7.3); `k = 0` is the definite edge (empty
/// pairing). `None` for `k = 1`, a regular edge.
pub fn edge_signature_of(k: u32, pairing: &str) -> Result<Option<RawSignature>> {
    let o = parse_pairing(pairing, 2 * k as usize)?;
    Ok(predict(&LocalData::Edge { k }, &o)?.graph().cloned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairings_parse_and_reject() {
        assert_eq!(parse_pairing("0-3,1-2", 4).unwrap(), vec![3, 2, 1, 0]);
        assert!(parse_pairing("0-3", 4).is_err());
        assert!(parse_pairing("0-1,1-2", 4).is_err());
        assert!(parse_pairing("0-4,1-2", 4).is_err());
        assert!(parse_pairing("0:1", 2).is_err());
        assert_eq!(parse_pairing("", 0).unwrap(), Vec::<u8>::new());
    }

    #[test]
    fn edge_signatures_follow_the_worked_k2_example() {
        // THEORY §2: O = {(1,2),(3,4)} (0-based 0-1,2-3) gives 2 above and 1 below.
        let s = edge_signature_of(2, "0-1,2-3").unwrap().unwrap();
        assert_eq!(s.sheets(), vec![2, 1, 1, 1]);
        let s = edge_signature_of(2, "0-2,1-3").unwrap().unwrap();
        assert_eq!(s.sheets(), vec![1, 1, 1, 1]);
        assert!(edge_signature_of(1, "0-1").unwrap().is_none());
    }
}
