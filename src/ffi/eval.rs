//! The evaluator entry points (GL 1.5 §5.1; the behaviour is in `context::eval`).
//!
//! glMap1 and glMap2 read their control points here, at call time, with the caller's
//! strides, into k values per point with no gaps; the core then owns the copy. Points
//! are read only when the target, orders and strides are valid (otherwise the call
//! fails and nothing needs reading), so a huge order or stride never makes this layer
//! read memory the GL would not. Doubles become floats as they are read, as Mesa
//! converts them.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::{read_array, with_current, write_array};
use crate::Context;
use crate::types::*;

/// Reads `counts[0]` × `counts[1]` control points of `k` values each, point (i, j)
/// starting `i × strides[0] + j × strides[1]` values after `p`, as floats.
///
/// # Safety
/// `p` points to an array holding every value so addressed (what glMap's caller promises,
/// GL 1.5 §5.1).
unsafe fn read_points<T: Copy + Into<f64>>(
    p: *const T,
    k: usize,
    strides: [usize; 2],
    counts: [usize; 2],
) -> Vec<f32> {
    let mut out = Vec::with_capacity(counts[0] * counts[1] * k);
    for i in 0..counts[0] {
        for j in 0..counts[1] {
            let first = i * strides[0] + j * strides[1];
            for c in 0..k {
                // SAFETY: the caller promises this value is readable; read_unaligned
                // tolerates any alignment a C caller might pass.
                let v = unsafe { p.add(first + c).read_unaligned() };
                out.push(v.into() as f32);
            }
        }
    }
    out
}

/// The control points of glMap1: None for NULL, empty when the arguments are invalid
/// (the core reports the error), else `order` points.
///
/// # Safety
/// `points` is NULL or holds `order` points `stride` values apart.
unsafe fn map1_points<T: Copy + Into<f64>>(
    target: GLenum,
    stride: GLint,
    order: GLint,
    points: *const T,
) -> Option<Vec<f32>> {
    if points.is_null() {
        return None;
    }
    Some(match Context::map1_components(target, stride, order) {
        // SAFETY: the caller's array holds `order` points `stride` values apart.
        Some(k) => unsafe { read_points(points, k, [stride as usize, 0], [order as usize, 1]) },
        None => Vec::new(),
    })
}

/// The control points of glMap2, as `map1_points` gives them for glMap1.
///
/// # Safety
/// `points` is NULL or holds `uorder` × `vorder` points at the given strides.
unsafe fn map2_points<T: Copy + Into<f64>>(
    target: GLenum,
    strides: [GLint; 2],
    orders: [GLint; 2],
    points: *const T,
) -> Option<Vec<f32>> {
    if points.is_null() {
        return None;
    }
    Some(match Context::map2_components(target, strides, orders) {
        Some(k) => {
            let strides = strides.map(|s| s as usize);
            let orders = orders.map(|o| o as usize);
            // SAFETY: the caller's array holds the points at these strides.
            unsafe { read_points(points, k, strides, orders) }
        }
        None => Vec::new(),
    })
}

// ---- Maps ---------------------------------------------------------------------------

/// Defines a one-dimensional evaluator map: `order` control points, `stride` floats
/// apart, over the domain [u1, u2]. The points are copied before the call returns.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    with_current("glMap1f", |c| {
        // SAFETY: the caller passes NULL or `order` points `stride` values apart.
        let p = unsafe { map1_points(target, stride, order, points) };
        c.map1(target, u1, u2, stride, order, p.as_deref())
    })
}

/// glMap1f with double-precision arguments (converted to float).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    with_current("glMap1d", |c| {
        // SAFETY: the caller passes NULL or `order` points `stride` values apart.
        let p = unsafe { map1_points(target, stride, order, points) };
        c.map1(target, u1 as f32, u2 as f32, stride, order, p.as_deref())
    })
}

/// Defines a two-dimensional evaluator map: `uorder` × `vorder` control points, point
/// (i, j) at i × `ustride` + j × `vstride` floats, over [u1, u2] × [v1, v2]. The points
/// are copied before the call returns.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    with_current("glMap2f", |c| {
        // SAFETY: the caller passes NULL or the points at these strides.
        let p = unsafe { map2_points(target, [ustride, vstride], [uorder, vorder], points) };
        c.map2(
            target,
            u1,
            u2,
            ustride,
            uorder,
            v1,
            v2,
            vstride,
            vorder,
            p.as_deref(),
        )
    })
}

/// glMap2f with double-precision arguments (converted to float).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    with_current("glMap2d", |c| {
        // SAFETY: the caller passes NULL or the points at these strides.
        let p = unsafe { map2_points(target, [ustride, vstride], [uorder, vorder], points) };
        c.map2(
            target,
            u1 as f32,
            u2 as f32,
            ustride,
            uorder,
            v1 as f32,
            v2 as f32,
            vstride,
            vorder,
            p.as_deref(),
        )
    })
}

/// Writes a map's control points (GL_COEFF), orders (GL_ORDER) or domain (GL_DOMAIN).
/// NULL `v` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    if let Some(values) = with_current("glGetMapfv", |c| c.get_map(target, query)) {
        // SAFETY: the caller passes NULL or room for every value of the query.
        unsafe { write_array(v, values) }
    }
}

/// glGetMapfv, as doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    if let Some(values) = with_current("glGetMapdv", |c| c.get_map(target, query)) {
        // SAFETY: the caller passes NULL or room for every value of the query.
        unsafe { write_array(v, values.into_iter().map(f64::from)) }
    }
}

/// glGetMapfv, rounded to the nearest integers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    if let Some(values) = with_current("glGetMapiv", |c| c.get_map_ints(target, query)) {
        // SAFETY: the caller passes NULL or room for every value of the query.
        unsafe { write_array(v, values) }
    }
}

// ---- Grids --------------------------------------------------------------------------

/// Defines the grid of glEvalMesh1 and glEvalPoint1: `un` steps from u1 to u2.
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    with_current("glMapGrid1f", |c| c.map_grid1(un, u1, u2))
}

/// glMapGrid1f with double-precision bounds (converted to float).
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    with_current("glMapGrid1d", |c| c.map_grid1(un, u1 as f32, u2 as f32))
}

/// Defines the grid of glEvalMesh2 and glEvalPoint2: `un` × `vn` steps over
/// [u1, u2] × [v1, v2].
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(
    un: GLint,
    u1: GLfloat,
    u2: GLfloat,
    vn: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    with_current("glMapGrid2f", |c| c.map_grid2(un, u1, u2, vn, v1, v2))
}

/// glMapGrid2f with double-precision bounds (converted to float).
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(
    un: GLint,
    u1: GLdouble,
    u2: GLdouble,
    vn: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    with_current("glMapGrid2d", |c| {
        c.map_grid2(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
    })
}

// ---- Evaluation ---------------------------------------------------------------------

/// Evaluates the enabled one-dimensional maps at u (a vertex, between glBegin and glEnd,
/// when a vertex map is enabled).
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    with_current("glEvalCoord1f", |c| c.eval_coord1(u))
}

/// glEvalCoord1f with a double (converted to float).
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    with_current("glEvalCoord1d", |c| c.eval_coord1(u as f32))
}

/// glEvalCoord1f from an array of 1 value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: the caller passes NULL or 1 readable value.
    if let Some([u]) = unsafe { read_array::<GLfloat, 1>(u) } {
        with_current("glEvalCoord1fv", |c| c.eval_coord1(u))
    }
}

/// glEvalCoord1d from an array of 1 value.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: the caller passes NULL or 1 readable value.
    if let Some([u]) = unsafe { read_array::<GLdouble, 1>(u) } {
        with_current("glEvalCoord1dv", |c| c.eval_coord1(u as f32))
    }
}

/// Evaluates the enabled two-dimensional maps at (u, v).
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    with_current("glEvalCoord2f", |c| c.eval_coord2(u, v))
}

/// glEvalCoord2f with doubles (converted to float).
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    with_current("glEvalCoord2d", |c| c.eval_coord2(u as f32, v as f32))
}

/// glEvalCoord2f from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([u, v]) = unsafe { read_array::<GLfloat, 2>(u) } {
        with_current("glEvalCoord2fv", |c| c.eval_coord2(u, v))
    }
}

/// glEvalCoord2d from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some([u, v]) = unsafe { read_array::<GLdouble, 2>(u) } {
        with_current("glEvalCoord2dv", |c| c.eval_coord2(u as f32, v as f32))
    }
}

/// Evaluates the one-dimensional maps at grid point i of glMapGrid1.
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(i: GLint) {
    with_current("glEvalPoint1", |c| c.eval_point1(i))
}

/// Evaluates the two-dimensional maps at grid point (i, j) of glMapGrid2.
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    with_current("glEvalPoint2", |c| c.eval_point2(i, j))
}

/// Evaluates the one-dimensional maps over grid points i1..=i2 as GL_POINT or GL_LINE.
#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    with_current("glEvalMesh1", |c| c.eval_mesh1(mode, i1, i2))
}

/// Evaluates the two-dimensional maps over grid points (i1..=i2) × (j1..=j2) as
/// GL_POINT, GL_LINE or GL_FILL.
#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    with_current("glEvalMesh2", |c| c.eval_mesh2(mode, i1, i2, j1, j2))
}
