//! The domain segmentation for ParaView (THEORY §9.3, "Domain segmentation";
//! `reeb-space --segmentation FILE.vtu`): every tetrahedron that one domain
//! region holds whole, on the mesh's own points, and every piece of a cut
//! tetrahedron as the tetrahedra of its solid (`f64`, for drawing). Cell arrays:
//! `SheetId` (the sheet of the Reeb space written beside it — the simplified one
//! after `--simplify`; `-1`: no sheet, where a removed sheet had no neighbour
//! left or a region no sample names; `-2`: a tetrahedron whose image has no
//! area, in no region),
//! `TetId` (the mesh tetrahedron) and `Piece` (0 whole, 1 piece of a cut
//! tetrahedron; annotations `Piece=whole`, `Piece=cut`). Colour by `SheetId`, as
//! TTK's `3-SheetId`.

use crate::io::{annotations, DataArray, VtuGrid};
use crate::mesh::Complex;
use crate::reeb_space::segmentation::{Segmentation, TetLabel};

/// The names of the `Piece` codes.
pub const PIECES: [&str; 2] = ["whole", "cut"];

/// The grid of the segmentation of the mesh `cx` at `positions`.
pub fn segmentation_grid(seg: &Segmentation, cx: &Complex, positions: &[[f64; 3]]) -> VtuGrid {
    let mut g = VtuGrid { points: positions.to_vec(), ..VtuGrid::default() };
    let (mut sheet, mut tet, mut piece) = (Vec::new(), Vec::new(), Vec::new());
    for (t, l) in seg.tets.iter().enumerate() {
        let id = match *l {
            TetLabel::Sheet(s) => s as i32,
            TetLabel::Removed | TetLabel::Unnamed => -1,
            TetLabel::Flat => -2,
            TetLabel::Cut => continue,
        };
        g.cells.push((10, cx.tets()[t].to_vec()));
        sheet.push(id);
        tet.push(t as i32);
        piece.push(0);
    }
    for p in &seg.pieces {
        for solid in &p.solid {
            let base = g.points.len() as u32;
            g.points.extend_from_slice(solid);
            g.cells.push((10, (base..base + 4).collect()));
            sheet.push(p.sheet.map_or(-1, |s| s as i32));
            tet.push(p.tet as i32);
            piece.push(1);
        }
    }
    g.cell_data = vec![DataArray::int32("SheetId", &sheet), DataArray::int32("TetId", &tet), DataArray::int32("Piece", &piece)];
    g.field_data = annotations("Piece", &PIECES.map(String::from));
    g
}
