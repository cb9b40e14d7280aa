//! The Reeb space in the range as a VTK XML grid for ParaView (THEORY §9.3): one
//! polygon cell (VTK type 7) per sheet over each face of the method's arrangement
//! it covers, one line cell (3) per arc of a Jacobi edge, one vertex cell (1) per
//! singular point, in the plane `z = 0` (`f`, `g` as `x`, `y`). Cell arrays, `-1`
//! where they do not apply: `SheetId`, `CurveId`, `JacobiLabel` (`k`, or `128 + j`
//! for an edge of `∂M`), `PointId`, and `Part` (0 sheet, 1 Jacobi arc, 2 singular
//! point) whose names are field-data annotations (`Part=sheet`, `Part=jacobi_arc`,
//! `Part=singular_point`, [`crate::io::annotations`]). Colour by
//! `SheetId` and threshold `Part` to see the sheets under the curves.

use crate::io::{annotations, DataArray, VtuGrid};
use crate::reeb_space::ReebSpace;

/// The names of the `Part` codes, written as the annotations `Part=sheet`, … .
pub const PARTS: [&str; 3] = ["sheet", "jacobi_arc", "singular_point"];

/// The grid of the range picture.
pub fn range_grid(rs: &ReebSpace) -> VtuGrid {
    let pic = &rs.range;
    let mut g = VtuGrid::default();
    let (mut sheet, mut curve, mut label, mut point, mut part) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let add_point = |g: &mut VtuGrid, p: &[f64; 2]| {
        g.points.push([p[0], p[1], 0.0]);
        g.points.len() as u32 - 1
    };
    for (poly, sheets) in &pic.faces {
        for &s in sheets {
            let ids = poly.iter().map(|p| add_point(&mut g, p)).collect();
            g.cells.push((7, ids));
            sheet.push(s as i32);
            curve.push(-1);
            label.push(-1);
            point.push(-1);
            part.push(0);
        }
    }
    for (a, b, l, c) in &pic.arcs {
        let ids = vec![add_point(&mut g, a), add_point(&mut g, b)];
        g.cells.push((3, ids));
        sheet.push(-1);
        curve.push(if *c == u32::MAX { -1 } else { *c as i32 });
        label.push(i32::from(*l));
        point.push(-1);
        part.push(1);
    }
    for (p, at) in rs.points.iter().zip(&pic.points) {
        let id = add_point(&mut g, at);
        g.cells.push((1, vec![id]));
        sheet.push(-1);
        curve.push(-1);
        label.push(-1);
        point.push(p.id as i32);
        part.push(2);
    }
    g.cell_data = vec![
        DataArray::int32("SheetId", &sheet),
        DataArray::int32("CurveId", &curve),
        DataArray::int32("JacobiLabel", &label),
        DataArray::int32("PointId", &point),
        DataArray::int32("Part", &part),
    ];
    g.field_data = annotations("Part", &PARTS.map(String::from));
    g
}
