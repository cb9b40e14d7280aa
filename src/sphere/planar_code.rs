//! plantri's binary `planar_code` (Brinkmann & McKay, plantri manual, "planar_code").
//!
//! A file starts with the header `>>planar_code<<`; then each graph is its vertex
//! count `n` as one byte, followed, for each vertex `1..=n`, by its neighbours
//! (1-based) in **clockwise** order and a 0 byte (reebcat writes each list
//! starting at the smallest neighbour). reebcat's rotations are
//! counterclockwise, so lists are reversed on the way in and out. Only the
//! one-byte form is supported: writing refuses `n > 255`, and reading refuses the
//! two-byte forms (`>>planar_code le<<`, `>>planar_code be<<`, or a leading 0 byte)
//! with a clear error.
//!
//! Complexity: linear in the file size (plus sphere validation on reading).

use super::Sphere;
use crate::error::{Error, Result};

/// The file header.
pub const HEADER: &[u8] = b">>planar_code<<";

/// Appends one sphere's planar code (without header) to `out`.
pub fn write_one(s: &Sphere, out: &mut Vec<u8>) -> Result<()> {
    let n = s.n();
    if n > 255 {
        return Err(Error::Input(format!(
            "planar_code: a sphere with {n} vertices needs the two-byte format, which reebcat does not write"
        )));
    }
    out.push(n as u8);
    for v in 0..n as u32 {
        // Clockwise, starting at the smallest neighbour (as plantri's lists often do).
        let r = s.neighbours(v);
        let m = (0..r.len()).min_by_key(|&i| r[i]).unwrap_or(0);
        out.extend((0..r.len()).map(|t| (r[(m + r.len() - t) % r.len()] + 1) as u8));
        out.push(0);
    }
    Ok(())
}

/// The planar code of a list of spheres, with header.
pub fn write_all<'a>(spheres: impl IntoIterator<Item = &'a Sphere>) -> Result<Vec<u8>> {
    let mut out = HEADER.to_vec();
    for s in spheres {
        write_one(s, &mut out)?;
    }
    Ok(out)
}

/// Reads every sphere of a planar_code byte string (header optional). `name` is
/// used in error messages, which give the graph number (1-based) and byte offset.
pub fn read_all(bytes: &[u8], name: &str) -> Result<Vec<Sphere>> {
    let err = |graph: usize, at: usize, msg: String| {
        Error::Input(format!("{name}: planar_code graph {graph} (byte {at}): {msg}"))
    };
    let mut at = 0;
    if bytes.starts_with(b">>planar_code le<<") || bytes.starts_with(b">>planar_code be<<") {
        return Err(err(1, 0, "two-byte planar_code is not supported".into()));
    }
    if bytes.starts_with(HEADER) {
        at = HEADER.len();
    } else if bytes.starts_with(b">>") {
        return Err(err(1, 0, "unknown header (expected >>planar_code<<)".into()));
    }
    let mut out = Vec::new();
    while at < bytes.len() {
        let g = out.len() + 1;
        let start = at;
        let n = bytes[at] as usize;
        at += 1;
        if n == 0 {
            return Err(err(
                g,
                start,
                "vertex count 0 (two-byte entries are not supported)".into(),
            ));
        }
        let mut rot = Vec::with_capacity(n);
        for v in 0..n {
            let mut list = Vec::new();
            loop {
                let Some(&b) = bytes.get(at) else {
                    return Err(err(g, at, format!("file ends inside the list of vertex {}", v + 1)));
                };
                at += 1;
                if b == 0 {
                    break;
                }
                if b as usize > n {
                    return Err(err(g, at - 1, format!("vertex {} has neighbour {b} > n = {n}", v + 1)));
                }
                list.push(b as u32 - 1);
            }
            list.reverse();
            rot.push(list);
        }
        let s = Sphere::from_rotation(&rot).map_err(|e| err(g, start, e.to_string()))?;
        out.push(s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tetrahedron_matches_plantri_bytes() {
        // `plantri 4` writes exactly these bytes.
        let plantri: &[u8] = b">>planar_code<<\x04\x02\x03\x04\x00\x01\x04\x03\x00\x01\x02\x04\x00\x01\x03\x02\x00";
        let s = read_all(plantri, "k4").unwrap();
        assert_eq!(s.len(), 1);
        assert_eq!(write_all(&s).unwrap(), plantri);
        assert!(read_all(&plantri[..plantri.len() - 1], "cut").is_err());
        assert!(read_all(b">>planar_code le<<", "le").is_err());
    }
}
