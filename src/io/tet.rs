//! The plain `.tet` format of the census fixtures (`fixtures/meshes/`): a header line
//! `n_vertices n_tets orientable(0/1) name`, then one tetrahedron per line as four
//! 0-based vertex ids. Blank lines and `#` comments are ignored.

use std::path::Path;

use super::{read_text, write_atomic, MeshData};
use crate::error::{Error, Result};
use crate::mesh::Complex;

/// Reads a `.tet` file. The header's orientability flag is kept in the name only;
/// orientability is computed, never trusted.
pub fn read_tet(path: &Path) -> Result<MeshData> {
    let file = path.display().to_string();
    let text = read_text(path)?;
    parse_tet(&text, &file)
}

/// Parses `.tet` text; `file` names it in errors.
pub fn parse_tet(text: &str, file: &str) -> Result<MeshData> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let (hline, header) = lines.next().ok_or_else(|| Error::parse(file, 1, "empty file: expected a header 'n_vertices n_tets orientable name'"))?;
    let mut h = header.split_whitespace();
    let num = |tok: Option<&str>, what: &str| -> Result<usize> {
        tok.ok_or_else(|| Error::parse(file, hline, format!("header: missing {what}")))?
            .parse::<usize>()
            .map_err(|_| Error::parse(file, hline, format!("header: {what} is not a non-negative integer")))
    };
    let nv = num(h.next(), "vertex count")?;
    let nt = num(h.next(), "tetrahedron count")?;
    let _orientable_flag = h.next();
    let name = h.collect::<Vec<_>>().join(" ");
    // Do not trust the header for allocations: a tetrahedron line has at least 8 bytes.
    let mut tets = Vec::with_capacity(nt.min(text.len() / 8));
    let mut tet_lines = Vec::with_capacity(nt.min(text.len() / 8));
    for (ln, l) in lines {
        let ids: Vec<&str> = l.split_whitespace().collect();
        if ids.len() != 4 {
            return Err(Error::parse(file, ln, format!("expected 4 vertex ids, found {}", ids.len())));
        }
        let mut t = [0u32; 4];
        for (k, s) in ids.iter().enumerate() {
            let v: u32 = s
                .parse()
                .map_err(|_| Error::parse(file, ln, format!("'{s}' is not a vertex id")))?;
            if v as usize >= nv {
                return Err(Error::parse(file, ln, format!("vertex id {v} out of range 0..{nv}")));
            }
            t[k] = v;
        }
        tets.push(t);
        tet_lines.push(ln);
    }
    if tets.len() != nt {
        let last = tet_lines.last().copied().unwrap_or(hline);
        return Err(Error::parse(file, last, format!("header promises {nt} tetrahedra, file has {}", tets.len())));
    }
    let complex = super::build_complex(nv, tets, &tet_lines, file)?;
    let name = if name.is_empty() { file.to_string() } else { name };
    Ok(MeshData { complex, positions: None, fields: Vec::new(), name })
}

/// Writes a complex as `.tet` (atomically).
pub fn write_tet(path: &Path, complex: &Complex, name: &str) -> Result<()> {
    write_atomic(path, format_tet(complex, name).as_bytes())
}

/// The `.tet` text of a complex.
pub fn format_tet(complex: &Complex, name: &str) -> String {
    let mut s = format!(
        "{} {} {} {}\n",
        complex.n_vertices(),
        complex.n_tets(),
        u8::from(complex.is_orientable()),
        name
    );
    for t in complex.tets() {
        s.push_str(&format!("{} {} {} {}\n", t[0], t[1], t[2], t[3]));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_line() {
        let e = parse_tet("5 2 1 x\n0 1 2 3\n0 1 2\n", "m.tet").unwrap_err();
        assert_eq!(e.to_string(), "m.tet:3: expected 4 vertex ids, found 3");
        let e = parse_tet("4 1 1 x\n0 1 2 9\n", "m.tet").unwrap_err();
        assert!(e.to_string().starts_with("m.tet:2:"));
        assert_eq!(e.exit_code(), 2);
    }
}
