//! NumPy input of the bindings, checked before anything is copied (issue 27,
//! items 1 and 12):
//!
//! * every argument is taken as `numpy.asarray(x)` (no copy of an array), and
//!   its shape and length checked first — a broadcast view of 2⁴⁰ values costs
//!   nothing until it is copied;
//! * vertex ids must have an integer dtype: a float array is refused even when
//!   its values are whole (`T.astype(float) + 0.4` was truncated silently), and a
//!   `uint64` id beyond `int64` is reported as its value (not `-1`);
//! * fields must be real numbers converting to `float64` exactly: floats of at
//!   most 64 bits, booleans, and integers of magnitude at most 2⁵³ (others are
//!   refused naming the vertex); complex, `longdouble`, strings and objects are
//!   refused (NumPy's `same_kind` and unsafe casts are never made silently);
//! * copies are allocated fallibly: an allocation that fails is a
//!   [`crate::ReebcatError`], not an aborted interpreter.

use numpy::{PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::input;

/// `numpy.asarray(obj)`: the array itself when `obj` is one, no copy.
pub fn ndarray<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyUntypedArray>> {
    let a = obj.py().import("numpy")?.call_method1("asarray", (obj,))?;
    a.cast_into::<PyUntypedArray>().map_err(|_| input(format!("{what}: not convertible to a NumPy array")))
}

/// The array as a `dtype` array (`numpy.asarray(a, dtype=dtype)`: a copy only when
/// the dtype differs), for reading.
fn as_dtype<'py, T: numpy::Element>(a: &Bound<'py, PyUntypedArray>, dtype: &str) -> PyResult<Bound<'py, PyArrayDyn<T>>> {
    let converted = a.py().import("numpy")?.call_method1("asarray", (a, dtype))?;
    Ok(converted.cast_into::<PyArrayDyn<T>>()?)
}

/// An empty vector with room for `n` items, or an error naming `what`.
pub fn room<T>(n: usize, what: &str) -> PyResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| input(format!("{what}: cannot allocate memory for {n} values")))?;
    Ok(v)
}

/// The dtype's name, as NumPy prints it (`float64`, `<U3`).
fn dtype_name(a: &Bound<'_, PyUntypedArray>) -> String {
    a.dtype().to_string()
}

/// The number of vertices of `points` (one row per vertex; only its length is used).
pub fn vertex_count(points: &Bound<'_, PyAny>) -> PyResult<usize> {
    let a = ndarray(points, "points")?;
    a.shape().first().copied().ok_or_else(|| input("points: expected an array with one row per vertex".into()))
}

/// The vertices' positions: `points` as an (n, 3) array of real numbers, each
/// converted exactly as the fields are.
pub fn positions(points: &Bound<'_, PyAny>, n_vertices: usize) -> PyResult<Vec<[f64; 3]>> {
    let a = ndarray(points, "points")?;
    if a.shape() != [n_vertices, 3] {
        return Err(input(format!("points: the domain segmentation needs the positions, an array of shape ({n_vertices}, 3); got shape {:?}", a.shape())));
    }
    let flat = real_values(&a, "points", &|i| format!("vertex {}, coordinate {}", i / 3, i % 3))?;
    if let Some(i) = flat.iter().position(|x| !x.is_finite()) {
        return Err(input(format!("points: vertex {}, coordinate {} is not finite ({})", i / 3, i % 3, flat[i])));
    }
    Ok(flat.chunks(3).map(|c| [c[0], c[1], c[2]]).collect())
}

/// The most tetrahedra a 3-manifold (with boundary) on `n` vertices can have:
/// each triangle bounds at most two, and a tetrahedron has four, so at most
/// `2·C(n, 3)/4 = n(n−1)(n−2)/12`.
fn max_tetrahedra(n: usize) -> u128 {
    let n = n as u128;
    n * n.saturating_sub(1) * n.saturating_sub(2) / 12
}

/// The tetrahedra as vertex ids, from an `(m, 4)` integer array on `n_vertices`
/// vertices (the ids' range is checked by the library, `mesh_from_arrays`).
pub fn tetrahedra(obj: &Bound<'_, PyAny>, n_vertices: usize) -> PyResult<Vec<[i64; 4]>> {
    let a = ndarray(obj, "tetrahedra")?;
    let shape = a.shape().to_vec();
    if shape.len() != 2 || shape[1] != 4 {
        let got = shape.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", ");
        return Err(input(format!("tetrahedra: expected an array of shape (m, 4), got ({got})")));
    }
    let m = shape[0];
    if m as u128 > max_tetrahedra(n_vertices) {
        return Err(input(format!(
            "tetrahedra: {m} tetrahedra on {n_vertices} vertices, but a 3-manifold on n vertices has at most \
             n(n-1)(n-2)/12 = {} (each triangle bounds at most two)",
            max_tetrahedra(n_vertices)
        )));
    }
    let dtype = a.dtype();
    let mut out = room::<[i64; 4]>(m, "tetrahedra")?;
    match (dtype.kind(), dtype.itemsize()) {
        // uint64 ids beyond int64 are reported as themselves.
        (b'u', 8) => {
            let ids = as_dtype::<u64>(&a, "uint64")?;
            let ids = ids.readonly();
            let view = ids.as_array();
            for (t, row) in view.outer_iter().enumerate() {
                let mut tet = [0i64; 4];
                for (slot, &v) in tet.iter_mut().zip(row.iter()) {
                    *slot = i64::try_from(v).map_err(|_| crate::err(reebcat::classify::vertex_id_error(t, v, n_vertices)))?;
                }
                out.push(tet);
            }
        }
        (b'i' | b'u', _) => {
            let ids = as_dtype::<i64>(&a, "int64")?;
            let ids = ids.readonly();
            for row in ids.as_array().outer_iter() {
                let r: Vec<i64> = row.iter().copied().collect();
                out.push([r[0], r[1], r[2], r[3]]);
            }
        }
        _ => {
            return Err(input(format!(
                "tetrahedra: vertex ids of dtype {}; vertex ids must be integers (a float array is refused even when \
                 its values are whole: a fraction would be truncated; convert with .astype(np.int64) after checking)",
                dtype_name(&a)
            )))
        }
    }
    Ok(out)
}

/// The length of a field given as a one-dimensional array (or one column, `(n, 1)`).
pub fn field_len(a: &Bound<'_, PyUntypedArray>, what: &str) -> PyResult<usize> {
    match a.shape() {
        [n] | [n, 1] => Ok(*n),
        s => Err(input(format!("{what}: expected one value per vertex (a one-dimensional array), got shape {s:?}"))),
    }
}

/// The values of `a` as `f64`, each exactly (see the module doc); `what` names
/// the argument, `place(i)` the `i`-th value in messages.
pub fn real_values(a: &Bound<'_, PyUntypedArray>, what: &str, place: &dyn Fn(usize) -> String) -> PyResult<Vec<f64>> {
    let dtype = a.dtype();
    let mut out = room::<f64>(a.len(), what)?;
    match (dtype.kind(), dtype.itemsize()) {
        (b'f', 0..=8) | (b'b', _) => {
            let v = as_dtype::<f64>(a, "float64")?;
            out.extend(v.readonly().as_array().iter().copied());
        }
        (b'i', _) | (b'u', 0..=4) => {
            let v = as_dtype::<i64>(a, "int64")?;
            for (i, &x) in v.readonly().as_array().iter().enumerate() {
                out.push(exact(x as i128, what, i, place)?);
            }
        }
        (b'u', _) => {
            let v = as_dtype::<u64>(a, "uint64")?;
            for (i, &x) in v.readonly().as_array().iter().enumerate() {
                out.push(exact(x as i128, what, i, place)?);
            }
        }
        (b'f', _) => {
            return Err(input(format!(
                "{what}: values of dtype {} do not convert to float64 exactly; convert them yourself \
                 (.astype(np.float64)) if the rounding is acceptable",
                dtype_name(a)
            )))
        }
        (b'c', _) => {
            return Err(input(format!(
                "{what}: complex values (dtype {}); the map's values are real: give the real part (.real) if that is meant",
                dtype_name(a)
            )))
        }
        _ => return Err(input(format!("{what}: values of dtype {} are not numbers", dtype_name(a)))),
    }
    Ok(out)
}

/// `x` as an `f64` if it is one exactly (`|x| ≤ 2⁵³`, or representable).
fn exact(x: i128, what: &str, i: usize, place: &dyn Fn(usize) -> String) -> PyResult<f64> {
    let f = x as f64;
    if f as i128 == x && f.is_finite() {
        Ok(f)
    } else {
        Err(input(format!(
            "{what}: {} is the integer {x}, which float64 does not hold exactly (it would round to {f})",
            place(i)
        )))
    }
}
