//! Evaluators through the C API: the errors of glMap, glMapGrid, glEvalMesh and
//! glGetMap (in Mesa 22.3's order), glGetMap round trips in every type, the initial
//! maps and grids, the enables and queries, NULL pointers, huge and non-finite
//! arguments, the current values evaluation leaves alone, and display lists. The pixels
//! of evaluators are compared with Mesa by the eval_* scenes.

mod common;

use std::ptr;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::eval::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;
use litgl::types::*;

fn error() -> GLenum {
    glGetError()
}

fn map_f(target: GLenum, query: GLenum, n: usize) -> Vec<f32> {
    let mut v = vec![-99.0f32; n];
    unsafe { glGetMapfv(target, query, v.as_mut_ptr()) };
    v
}

fn map_d(target: GLenum, query: GLenum, n: usize) -> Vec<f64> {
    let mut v = vec![-99.0f64; n];
    unsafe { glGetMapdv(target, query, v.as_mut_ptr()) };
    v
}

fn map_i(target: GLenum, query: GLenum, n: usize) -> Vec<i32> {
    let mut v = vec![-99i32; n];
    unsafe { glGetMapiv(target, query, v.as_mut_ptr()) };
    v
}

fn floats(pname: GLenum, n: usize) -> Vec<f32> {
    let mut v = vec![-99.0f32; n];
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

fn ints(pname: GLenum, n: usize) -> Vec<i32> {
    let mut v = vec![-99i32; n];
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v
}

/// A cubic across the buffer: (1, 8) to (15, 8).
const CUBIC: [f32; 12] = [
    1.0, 8.0, 0.0, 5.0, 14.0, 0.0, 11.0, 2.0, 0.0, 15.0, 8.0, 0.0,
];

/// A bilinear patch covering the buffer.
const PATCH: [f32; 12] = [
    0.0, 0.0, 0.0, 0.0, 16.0, 0.0, 16.0, 0.0, 0.0, 16.0, 16.0, 0.0,
];

const MAP1_TARGETS: [(GLenum, usize); 9] = [
    (GL_MAP1_COLOR_4, 4),
    (GL_MAP1_INDEX, 1),
    (GL_MAP1_NORMAL, 3),
    (GL_MAP1_TEXTURE_COORD_1, 1),
    (GL_MAP1_TEXTURE_COORD_2, 2),
    (GL_MAP1_TEXTURE_COORD_3, 3),
    (GL_MAP1_TEXTURE_COORD_4, 4),
    (GL_MAP1_VERTEX_3, 3),
    (GL_MAP1_VERTEX_4, 4),
];

#[test]
fn initial_maps_and_grids_are_the_specs() {
    let _c = Current::ortho16();
    let initial = |target: GLenum| -> Vec<f32> {
        match target {
            GL_MAP1_COLOR_4 | GL_MAP2_COLOR_4 => vec![1.0, 1.0, 1.0, 1.0],
            GL_MAP1_INDEX | GL_MAP2_INDEX => vec![1.0],
            GL_MAP1_NORMAL | GL_MAP2_NORMAL => vec![0.0, 0.0, 1.0],
            _ => vec![0.0, 0.0, 0.0, 1.0],
        }
    };
    for (target, k) in MAP1_TARGETS {
        let target2 = target + (GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4);
        for t in [target, target2] {
            let coeff = map_f(t, GL_COEFF, 4);
            assert_eq!(coeff[..k], initial(t)[..k], "{t:#x}");
            assert!(
                coeff[k..].iter().all(|&v| v == -99.0),
                "{t:#x} wrote too much"
            );
        }
        assert_eq!(map_i(target, GL_ORDER, 2), vec![1, -99]);
        assert_eq!(map_i(target2, GL_ORDER, 3), vec![1, 1, -99]);
        assert_eq!(map_f(target, GL_DOMAIN, 2), vec![0.0, 1.0]);
        assert_eq!(map_f(target2, GL_DOMAIN, 4), vec![0.0, 1.0, 0.0, 1.0]);
        assert_eq!(glIsEnabled(target), GL_FALSE);
        assert_eq!(glIsEnabled(target2), GL_FALSE);
    }
    assert_eq!(glIsEnabled(GL_AUTO_NORMAL), GL_FALSE);
    assert_eq!(floats(GL_MAP1_GRID_DOMAIN, 2), vec![0.0, 1.0]);
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![1]);
    assert_eq!(floats(GL_MAP2_GRID_DOMAIN, 4), vec![0.0, 1.0, 0.0, 1.0]);
    assert_eq!(ints(GL_MAP2_GRID_SEGMENTS, 2), vec![1, 1]);
    assert_eq!(ints(GL_MAX_EVAL_ORDER, 1), vec![30]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn map1_round_trips_with_strides_in_every_type() {
    let _c = Current::ortho16();
    // Three points of a VERTEX_3 map, five floats apart: the padding is not copied.
    let padded: [f32; 13] = [
        1.0, 2.0, 3.0, -1.0, -1.0, 4.0, 5.0, 6.0, -1.0, -1.0, 7.0, 8.5, -9.5,
    ];
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 2.0, -3.0, 5, 3, padded.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    let want = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.5, -9.5];
    assert_eq!(map_f(GL_MAP1_VERTEX_3, GL_COEFF, 10)[..9], want);
    assert_eq!(map_d(GL_MAP1_VERTEX_3, GL_COEFF, 9), want.map(f64::from));
    // Integers are rounded, halves away from zero.
    assert_eq!(
        map_i(GL_MAP1_VERTEX_3, GL_COEFF, 9),
        vec![1, 2, 3, 4, 5, 6, 7, 9, -10]
    );
    assert_eq!(map_i(GL_MAP1_VERTEX_3, GL_ORDER, 1), vec![3]);
    assert_eq!(map_d(GL_MAP1_VERTEX_3, GL_ORDER, 1), vec![3.0]);
    assert_eq!(map_f(GL_MAP1_VERTEX_3, GL_DOMAIN, 2), vec![2.0, -3.0]);
    // glMap1d stores floats: 1/3 comes back as the float nearest it.
    let third = [1.0 / 3.0f64];
    unsafe { glMap1d(GL_MAP1_INDEX, 0.1, 1.0 / 3.0, 1, 1, third.as_ptr()) };
    assert_eq!(
        map_d(GL_MAP1_INDEX, GL_COEFF, 1),
        vec![(1.0f64 / 3.0) as f32 as f64]
    );
    assert_eq!(
        map_d(GL_MAP1_INDEX, GL_DOMAIN, 2),
        vec![0.1f32 as f64, (1.0f64 / 3.0) as f32 as f64]
    );
    // Mesa's lroundf then GLint: 1e10 keeps its low 32 bits; NaN gives 0.
    let odd = [2.5f32, -2.5, 1e10, f32::NAN];
    unsafe { glMap1f(GL_MAP1_INDEX, 0.0, 1.0, 1, 4, odd.as_ptr()) };
    assert_eq!(
        map_i(GL_MAP1_INDEX, GL_COEFF, 4),
        vec![3, -3, 1_410_065_408, 0]
    );
    assert_eq!(map_i(GL_MAP1_INDEX, GL_DOMAIN, 2), vec![0, 1]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn map2_copies_points_in_u_major_order() {
    let _c = Current::ortho16();
    // A 2 x 3 net of COLOR_4 points laid out with v varying slowest (vstride 10,
    // ustride 4): the copy holds point (i, j) at (i * 3 + j) * 4.
    let mut net = [0.0f32; 40];
    for i in 0..2 {
        for j in 0..3 {
            for c in 0..4 {
                net[j * 10 + i * 4 + c] = (100 * i + 10 * j + c) as f32;
            }
        }
    }
    unsafe {
        glMap2f(
            GL_MAP2_COLOR_4,
            0.0,
            1.0,
            4,
            2,
            -1.0,
            2.0,
            10,
            3,
            net.as_ptr(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    let coeff = map_f(GL_MAP2_COLOR_4, GL_COEFF, 25);
    for i in 0..2 {
        for j in 0..3 {
            for c in 0..4 {
                assert_eq!(coeff[(i * 3 + j) * 4 + c], (100 * i + 10 * j + c) as f32);
            }
        }
    }
    assert_eq!(coeff[24], -99.0);
    assert_eq!(map_i(GL_MAP2_COLOR_4, GL_ORDER, 2), vec![2, 3]);
    assert_eq!(
        map_f(GL_MAP2_COLOR_4, GL_DOMAIN, 4),
        vec![0.0, 1.0, -1.0, 2.0]
    );
    let d: Vec<f64> = (0..6).map(|i| i as f64 + 0.25).collect();
    unsafe {
        glMap2d(
            GL_MAP2_TEXTURE_COORD_2,
            0.0,
            1.0,
            2,
            3,
            0.0,
            1.0,
            6,
            1,
            d.as_ptr(),
        )
    };
    assert_eq!(
        map_f(GL_MAP2_TEXTURE_COORD_2, GL_COEFF, 6),
        vec![0.25, 1.25, 2.25, 3.25, 4.25, 5.25]
    );
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn map_errors_follow_mesas_order_and_change_nothing() {
    let _c = Current::ortho16();
    let p = CUBIC.as_ptr();
    let unchanged = || {
        assert_eq!(map_i(GL_MAP1_VERTEX_3, GL_ORDER, 1), vec![1]);
        assert_eq!(map_f(GL_MAP1_VERTEX_3, GL_DOMAIN, 2), vec![0.0, 1.0]);
    };
    let cases: [(GLenum, f32, f32, GLint, GLint, *const f32, GLenum); 9] = [
        (GL_MAP1_VERTEX_3, 0.5, 0.5, 3, 4, p, GL_INVALID_VALUE),
        // u1 = u2 is checked before the target.
        (0x1234, 0.5, 0.5, 3, 4, p, GL_INVALID_VALUE),
        (0x1234, 0.0, 1.0, 3, 4, p, GL_INVALID_ENUM),
        (GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, p, GL_INVALID_ENUM),
        (GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 0, p, GL_INVALID_VALUE),
        (GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 31, p, GL_INVALID_VALUE),
        (GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 4, p, GL_INVALID_VALUE),
        (GL_MAP1_VERTEX_3, 0.0, 1.0, -3, 4, p, GL_INVALID_VALUE),
        // NULL points: GL_INVALID_VALUE for glMap1, as Mesa.
        (
            GL_MAP1_VERTEX_3,
            0.0,
            1.0,
            3,
            4,
            ptr::null(),
            GL_INVALID_VALUE,
        ),
    ];
    for (target, u1, u2, stride, order, pts, want) in cases {
        unsafe { glMap1f(target, u1, u2, stride, order, pts) };
        assert_eq!(error(), want, "{target:#x} {u1} {u2} {stride} {order}");
        unchanged();
    }
    // Inside glBegin/glEnd.
    glBegin(GL_POINTS);
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, p) };
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    unchanged();
    // The largest order is accepted.
    let many = [0.5f32; 30];
    unsafe { glMap1f(GL_MAP1_INDEX, 0.0, 1.0, 1, 30, many.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(map_i(GL_MAP1_INDEX, GL_ORDER, 1), vec![30]);
}

#[test]
fn map2_errors_and_a_null_pointer() {
    let _c = Current::ortho16();
    let p = PATCH.as_ptr();
    let cases: [(GLenum, [f32; 4], [GLint; 4], GLenum); 8] = [
        (
            GL_MAP2_VERTEX_3,
            [0.0, 0.0, 0.0, 1.0],
            [6, 2, 3, 2],
            GL_INVALID_VALUE,
        ),
        (
            GL_MAP2_VERTEX_3,
            [0.0, 1.0, 2.0, 2.0],
            [6, 2, 3, 2],
            GL_INVALID_VALUE,
        ),
        (0x1234, [0.0, 1.0, 0.0, 0.0], [6, 2, 3, 2], GL_INVALID_VALUE),
        (
            GL_MAP1_VERTEX_3,
            [0.0, 1.0, 0.0, 1.0],
            [6, 2, 3, 2],
            GL_INVALID_ENUM,
        ),
        (
            GL_MAP2_VERTEX_3,
            [0.0, 1.0, 0.0, 1.0],
            [6, 0, 3, 2],
            GL_INVALID_VALUE,
        ),
        (
            GL_MAP2_VERTEX_3,
            [0.0, 1.0, 0.0, 1.0],
            [6, 2, 3, 31],
            GL_INVALID_VALUE,
        ),
        (
            GL_MAP2_VERTEX_3,
            [0.0, 1.0, 0.0, 1.0],
            [2, 2, 3, 2],
            GL_INVALID_VALUE,
        ),
        (
            GL_MAP2_VERTEX_3,
            [0.0, 1.0, 0.0, 1.0],
            [6, 2, 1, 2],
            GL_INVALID_VALUE,
        ),
    ];
    for (target, [u1, u2, v1, v2], [us, uo, vs, vo], want) in cases {
        unsafe { glMap2f(target, u1, u2, us, uo, v1, v2, vs, vo, p) };
        assert_eq!(
            error(),
            want,
            "{target:#x} {u1} {u2} {v1} {v2} {us} {uo} {vs} {vo}"
        );
        assert_eq!(map_i(GL_MAP2_VERTEX_3, GL_ORDER, 2), vec![1, 1]);
    }
    // Mesa takes a NULL net: the orders and domain change and the map has no points.
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            2.0,
            6,
            2,
            0.0,
            1.0,
            3,
            2,
            ptr::null(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(map_i(GL_MAP2_VERTEX_3, GL_ORDER, 2), vec![2, 2]);
    assert_eq!(
        map_f(GL_MAP2_VERTEX_3, GL_DOMAIN, 4),
        vec![0.0, 2.0, 0.0, 1.0]
    );
    assert_eq!(map_f(GL_MAP2_VERTEX_3, GL_COEFF, 2), vec![-99.0, -99.0]);
    // Evaluating it draws nothing (Mesa would read through NULL).
    let c = Current::ortho16();
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            6,
            2,
            0.0,
            1.0,
            3,
            2,
            ptr::null(),
        )
    };
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    glBegin(GL_TRIANGLES);
    glEvalCoord2f(0.5, 0.5);
    glEvalPoint2(1, 1);
    glEnd();
    assert!(!c.drawn());
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn grid_errors_and_queries() {
    let _c = Current::ortho16();
    glMapGrid1f(0, 0.0, 1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glMapGrid2f(1, 0.0, 1.0, -1, 0.0, 1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glMapGrid2d(0, 0.0, 1.0, 1, 0.0, 1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glBegin(GL_POINTS);
    glMapGrid1f(3, 0.0, 1.0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![1]);

    glMapGrid1f(3, 2.4, -1.6);
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![3]);
    assert_eq!(floats(GL_MAP1_GRID_DOMAIN, 2), vec![2.4, -1.6]);
    assert_eq!(ints(GL_MAP1_GRID_DOMAIN, 2), vec![2, -2]);
    glMapGrid2d(7, 0.5, 1.5, 9, -1.0, 1.0 / 3.0);
    assert_eq!(ints(GL_MAP2_GRID_SEGMENTS, 2), vec![7, 9]);
    let mut d = [0.0f64; 4];
    unsafe { glGetDoublev(GL_MAP2_GRID_DOMAIN, d.as_mut_ptr()) };
    assert_eq!(d, [0.5, 1.5, -1.0, (1.0f64 / 3.0) as f32 as f64]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn get_map_errors_and_null_outputs() {
    let _c = Current::ortho16();
    let mut v = [0.0f32; 4];
    unsafe { glGetMapfv(0x1234, GL_COEFF, v.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER + 7, v.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetMapiv(GL_AUTO_NORMAL, GL_ORDER, ptr::null_mut()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    unsafe { glGetMapdv(GL_MAP1_VERTEX_3, GL_ORDER, ptr::null_mut()) };
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    // NULL outputs write nothing and are not an error.
    unsafe {
        glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, ptr::null_mut());
        glGetMapdv(GL_MAP2_COLOR_4, GL_DOMAIN, ptr::null_mut());
        glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, ptr::null_mut());
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn enables_are_queryable_and_refused_inside_begin_end() {
    let _c = Current::ortho16();
    for cap in [
        GL_MAP1_VERTEX_3,
        GL_MAP2_TEXTURE_COORD_4,
        GL_AUTO_NORMAL,
        GL_MAP2_INDEX,
    ] {
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), GL_TRUE);
        let mut b = [9u8; 1];
        unsafe { glGetBooleanv(cap, b.as_mut_ptr()) };
        assert_eq!(b[0], GL_TRUE);
        glDisable(cap);
        assert_eq!(glIsEnabled(cap), GL_FALSE);
    }
    assert_eq!(error(), GL_NO_ERROR);
    glBegin(GL_POINTS);
    glEnable(GL_AUTO_NORMAL);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(glIsEnabled(GL_AUTO_NORMAL), GL_FALSE);
    glBegin(GL_POINTS);
    assert_eq!(glIsEnabled(GL_MAP1_COLOR_4), GL_FALSE);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Neighbouring values are not evaluator capabilities.
    glEnable(GL_MAP1_GRID_DOMAIN);
    assert_eq!(error(), GL_INVALID_ENUM);
}

#[test]
fn meshes_check_the_mode_and_need_a_vertex_map() {
    let mut c = Current::ortho16();
    glEvalMesh1(GL_FILL, 0, 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEvalMesh2(GL_FILL + 1, 0, 4, 0, 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 4);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glEvalMesh2(GL_POINT, 0, 4, 0, 4);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);

    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, CUBIC.as_ptr()) };
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            6,
            2,
            0.0,
            1.0,
            3,
            2,
            PATCH.as_ptr(),
        )
    };
    glMapGrid1f(8, 0.0, 1.0);
    glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0);
    // No vertex map enabled: nothing drawn, no error.
    glEvalMesh1(GL_LINE, 0, 8);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    assert!(!c.drawn());
    glEnable(GL_MAP1_VERTEX_3);
    glEvalMesh1(GL_LINE, 0, 8);
    assert!(c.drawn());
    c.clear();
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_3);
    // An empty range draws nothing.
    glEvalMesh2(GL_FILL, 3, 2, 0, 4);
    glEvalMesh2(GL_FILL, 0, 4, 2, 2);
    assert!(!c.drawn());
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    assert!(c.drawn());
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn evaluation_leaves_the_current_colour_and_normal() {
    let c = Current::ortho16();
    let color = [1.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0];
    let normal = [1.0f32, 0.0, 0.0];
    unsafe {
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, CUBIC.as_ptr());
        glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, color.as_ptr());
        glMap1f(GL_MAP1_NORMAL, 0.0, 1.0, 3, 1, normal.as_ptr());
    }
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_NORMAL);
    glColor4f(0.25, 0.5, 0.75, 1.0);
    glNormal3f(0.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5);
    glEnd();
    glEvalCoord1f(0.5);
    glMapGrid1f(4, 0.0, 1.0);
    glEvalMesh1(GL_POINT, 0, 4);
    assert_eq!(floats(GL_CURRENT_COLOR, 4), vec![0.25, 0.5, 0.75, 1.0]);
    assert_eq!(floats(GL_CURRENT_NORMAL, 3), vec![0.0, 1.0, 0.0]);
    // The points were drawn with the evaluated colour (red into blue), never the
    // current one.
    glFinish();
    let lit: Vec<&[u8]> = c
        .buf
        .chunks_exact(4)
        .filter(|p| p[..3] != [0, 0, 0])
        .collect();
    assert!(!lit.is_empty());
    assert!(lit.iter().all(|p| p[1] == 0), "{lit:?}");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn null_vectors_are_ignored() {
    let c = Current::ortho16();
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            6,
            2,
            0.0,
            1.0,
            3,
            2,
            PATCH.as_ptr(),
        )
    };
    glEnable(GL_MAP2_VERTEX_3);
    glBegin(GL_TRIANGLES);
    unsafe {
        glEvalCoord1fv(ptr::null());
        glEvalCoord1dv(ptr::null());
        glEvalCoord2fv(ptr::null());
        glEvalCoord2dv(ptr::null());
    }
    glEnd();
    assert!(!c.drawn());
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn huge_and_non_finite_arguments_never_crash() {
    let c = Current::ortho16();
    let p = CUBIC.as_ptr();
    // Huge orders are refused before any point is read.
    unsafe {
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, i32::MAX, p);
        assert_eq!(error(), GL_INVALID_VALUE);
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, i32::MIN, 2, p);
        assert_eq!(error(), GL_INVALID_VALUE);
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            i32::MAX,
            i32::MAX,
            0.0,
            1.0,
            3,
            2,
            p,
        );
        assert_eq!(error(), GL_INVALID_VALUE);
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            3,
            2,
            0.0,
            1.0,
            i32::MIN,
            i32::MIN,
            p,
        );
        assert_eq!(error(), GL_INVALID_VALUE);
        // A huge stride is fine when only the first point is read.
        glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, i32::MAX, 1, p);
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            i32::MAX,
            1,
            0.0,
            1.0,
            i32::MAX,
            1,
            p,
        );
        assert_eq!(error(), GL_NO_ERROR);
        assert_eq!(map_f(GL_MAP2_VERTEX_3, GL_COEFF, 3), vec![1.0, 8.0, 0.0]);
    }
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_3);
    // Order 1 with GL_AUTO_NORMAL (undefined reads in Mesa; a zero normal here).
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_LIGHTING);
    glMapGrid2f(2, 0.0, 1.0, 2, 0.0, 1.0);
    glEvalMesh2(GL_POINT, 0, 2, 0, 2);
    // Huge grids and indices; meshes over huge ranges with nothing to draw.
    glMapGrid1f(i32::MAX, -1e30, 1e30);
    glMapGrid2f(
        i32::MAX,
        f32::MIN,
        f32::MAX,
        i32::MAX,
        f32::NAN,
        f32::INFINITY,
    );
    glBegin(GL_POINTS);
    glEvalPoint1(i32::MAX);
    glEvalPoint1(i32::MIN);
    glEvalPoint2(i32::MIN, i32::MAX);
    glEvalCoord1f(f32::NAN);
    glEvalCoord2f(f32::INFINITY, f32::NEG_INFINITY);
    glEnd();
    glEvalMesh1(GL_LINE, i32::MAX, i32::MIN);
    glEvalMesh2(GL_FILL, i32::MAX, i32::MIN, i32::MIN, i32::MAX);
    glEvalMesh1(GL_POINT, i32::MAX - 2, i32::MAX);
    glEvalMesh2(GL_LINE, i32::MAX - 1, i32::MAX, i32::MIN, i32::MIN + 1);
    // Non-finite domains: NaN is not equal to itself, so Mesa accepts it.
    unsafe {
        glMap1f(GL_MAP1_VERTEX_3, f32::NAN, f32::NAN, 3, 4, p);
        assert_eq!(error(), GL_NO_ERROR);
        glMap1f(GL_MAP1_VERTEX_3, 0.0, f32::INFINITY, 3, 4, p);
        glMap2d(
            GL_MAP2_VERTEX_4,
            f64::MAX,
            -f64::MAX,
            4,
            1,
            0.0,
            1e300,
            4,
            1,
            [1.0f64, 2.0, 3.0, 0.0].as_ptr(),
        );
    }
    glEnable(GL_MAP2_VERTEX_4);
    glMapGrid1f(4, 0.0, 1.0);
    glEvalMesh1(GL_LINE, 0, 4);
    glEvalMesh2(GL_FILL, 0, 2, 0, 2);
    let _ = c.drawn();
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn lists_record_evaluator_commands_with_copied_points() {
    let mut c = Current::ortho16();
    let mut pts = CUBIC;
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, pts.as_ptr()) };
    glMapGrid1f(8, 0.0, 1.0);
    glMapGrid1f(0, 0.0, 1.0); // an error when executed, not when compiled
    glEnable(GL_MAP1_VERTEX_3);
    glEvalMesh1(GL_LINE, 0, 8);
    glEndList();
    // Compiling changed nothing and drew nothing; glGetMap ran at once.
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(map_i(GL_MAP1_VERTEX_3, GL_ORDER, 1), vec![1]);
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![1]);
    assert_eq!(glIsEnabled(GL_MAP1_VERTEX_3), GL_FALSE);
    assert!(!c.drawn());
    // The list holds the points as they were.
    pts[1] = -50.0;
    std::hint::black_box(&pts);
    glCallList(list);
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(map_f(GL_MAP1_VERTEX_3, GL_COEFF, 12), CUBIC.to_vec());
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![8]);
    assert_eq!(glIsEnabled(GL_MAP1_VERTEX_3), GL_TRUE);
    assert!(c.drawn());
    c.clear();

    // glEvalCoord, glEvalPoint and glMap2 with an error in the recorded arguments.
    let coords = glGenLists(1);
    glNewList(coords, GL_COMPILE);
    unsafe {
        glMap2f(
            GL_MAP2_VERTEX_3,
            0.0,
            1.0,
            2,
            2,
            0.0,
            1.0,
            3,
            2,
            PATCH.as_ptr(),
        )
    };
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5);
    glEvalPoint1(3);
    glEnd();
    glEndList();
    assert!(!c.drawn());
    glCallList(coords);
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(map_i(GL_MAP2_VERTEX_3, GL_ORDER, 2), vec![1, 1]);
    assert!(c.drawn());
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn compile_and_execute_draws_once_now_and_again_when_called() {
    let mut c = Current::ortho16();
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, CUBIC.as_ptr()) };
    glEnable(GL_MAP1_VERTEX_3);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glMapGrid1f(8, 0.0, 1.0);
    glEvalMesh1(GL_LINE, 0, 8);
    glEndList();
    assert!(c.drawn());
    c.clear();
    glMapGrid1f(1, 0.0, 0.0);
    glDisable(GL_MAP1_VERTEX_3);
    glCallList(list);
    assert!(!c.drawn(), "the map's enable is not part of the list");
    glEnable(GL_MAP1_VERTEX_3);
    glCallList(list);
    assert!(c.drawn());
    assert_eq!(ints(GL_MAP1_GRID_SEGMENTS, 1), vec![8]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn entry_points_are_in_the_proc_table() {
    let _c = Current::ortho16();
    for name in [
        "glMap1f",
        "glMap1d",
        "glMap2f",
        "glMap2d",
        "glMapGrid1f",
        "glMapGrid2d",
        "glEvalCoord1f",
        "glEvalCoord2dv",
        "glEvalPoint2",
        "glEvalMesh1",
        "glEvalMesh2",
        "glGetMapiv",
    ] {
        let cname = std::ffi::CString::new(name).unwrap();
        let p = unsafe { OSMesaGetProcAddress(cname.as_ptr()) };
        assert!(p.is_some(), "{name}");
    }
}
