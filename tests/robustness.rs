//! Bad data through the C API, deterministically (the fuzz tests cover the same ground at
//! random): hostile coordinates, colours and normals, w = 0 and w < 0, slivers,
//! zero-area and oversized viewports, reads outside the framebuffer, and OSMesa buffers
//! at and beyond the size limits. Each case must give no panic, only the errors the
//! specification names, and leave the context drawing exactly as a fresh one does.
//!
//! "Bounded work" has no timed assertion here (benchmarks measure time, tests do not): a
//! rasterizer whose work followed the coordinates rather than the viewport would not
//! finish these tests at all.

mod common;

use std::ptr;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;
use litgl::types::GLenum;

const W: i32 = 32;
const H: i32 = 24;

/// Lit, depth-tested, perspective: the paths hostile values can reach.
fn lit_perspective_state() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -3.0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    let pos = [0.5f32, 1.0, 1.0, 1.0];
    let dir = [0.0f32, 0.0, -1.0];
    unsafe {
        glLightfv(GL_LIGHT1, GL_POSITION, pos.as_ptr());
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir.as_ptr());
    }
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.5);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/// One ordinary lit triangle: what a usable context must still draw.
fn honest_triangle() {
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex3f(-1.0, -0.8, 0.0);
    glVertex3f(1.0, -0.6, 0.2);
    glVertex3f(0.1, 0.9, -0.3);
    glEnd();
    glFinish();
}

/// The honest triangle's pixels in a fresh context.
fn reference() -> Vec<u8> {
    let c = Current::new(W, H);
    lit_perspective_state();
    honest_triangle();
    assert!(c.drawn(), "the reference triangle drew nothing");
    c.buf.clone()
}

/// After hostile calls: no error other than `allowed`, no panic, and the state reset to
/// the reference state draws the reference pixels.
fn assert_usable(c: &Current, allowed: &[GLenum], what: &str) {
    let e = glGetError();
    assert!(
        e == GL_NO_ERROR || allowed.contains(&e),
        "{what}: error {e:#x}"
    );
    assert_eq!(glGetError(), GL_NO_ERROR, "{what}: a second error");
    glViewport(0, 0, W, H);
    lit_perspective_state();
    honest_triangle();
    assert!(
        c.buf == reference(),
        "{what}: the context no longer draws as a fresh one"
    );
}

const NASTY: [f32; 12] = [
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    1e30,
    -1e30,
    f32::MAX,
    -f32::MAX,
    f32::MIN_POSITIVE,
    1e-30,
    -0.0,
    0.0,
    0.5,
];

#[test]
fn nan_infinite_and_huge_vertices_colours_and_normals_draw_nothing_wrong() {
    let c = Current::new(W, H);
    lit_perspective_state();
    for mode in [
        GL_TRIANGLES,
        GL_TRIANGLE_STRIP,
        GL_QUADS,
        GL_POLYGON,
        GL_LINES,
        GL_POINTS,
    ] {
        glBegin(mode);
        for (i, &a) in NASTY.iter().enumerate() {
            for &b in &NASTY {
                glColor4f(a, b, 0.5, a);
                glNormal3f(b, a, 1.0);
                glVertex4f(a * 0.1, b, 0.5, if i % 3 == 0 { a } else { 1.0 });
            }
        }
        glEnd();
    }
    glFinish();
    assert_usable(&c, &[], "nasty values");
}

#[test]
fn w_zero_negative_w_and_slivers_are_clipped_and_bounded() {
    let c = Current::new(W, H);
    lit_perspective_state();
    glBegin(GL_TRIANGLES);
    // w = 0 and w < 0 (behind the eye after the projection: clipped away).
    glVertex4f(0.0, 0.0, 0.0, 0.0);
    glVertex4f(1.0, 0.0, 0.0, 0.0);
    glVertex4f(0.0, 1.0, 0.0, 0.0);
    glVertex4f(-1.0, -1.0, 0.0, -1.0);
    glVertex4f(1.0, -1.0, 0.0, -1.0);
    glVertex4f(0.0, 1.0, 0.0, -1.0);
    // Slivers a billion units long and a millionth wide, across and beside the view.
    for k in 0..200 {
        let y = -1.0 + k as f32 * 0.01;
        glVertex3f(-1e9, y, 0.0);
        glVertex3f(1e9, y + 1e-6, 0.0);
        glVertex3f(1e9, y, 0.0);
        glVertex3f(-1e30, y, -1e30);
        glVertex3f(1e30, y, 1e30);
        glVertex3f(0.0, 1e30, 0.0);
    }
    // Degenerate: all three vertices equal, and collinear.
    glVertex3f(0.2, 0.2, 0.0);
    glVertex3f(0.2, 0.2, 0.0);
    glVertex3f(0.2, 0.2, 0.0);
    glVertex3f(0.0, 0.0, 0.0);
    glVertex3f(0.5, 0.5, 0.0);
    glVertex3f(1.0, 1.0, 0.0);
    glEnd();
    // Wide lines and big points at huge coordinates.
    glLineWidth(255.0);
    glPointSize(255.0);
    glBegin(GL_LINES);
    glVertex3f(-1e30, 0.0, 0.0);
    glVertex3f(1e30, 1e-3, 0.0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(1e20, 1e20, 0.0);
    glVertex3f(0.0, 0.0, 0.0);
    glEnd();
    glLineWidth(1.0);
    glPointSize(1.0);
    glFinish();
    assert_usable(&c, &[], "w <= 0 and slivers");
}

#[test]
fn zero_area_and_oversized_viewports_are_accepted_and_clamped() {
    let c = Current::new(W, H);
    lit_perspective_state();
    let mut vp = [0i32; 4];
    let mut dims = [0i32; 2];
    unsafe { glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims.as_mut_ptr()) };
    for (x, y, w, h) in [
        (0, 0, 0, 0),
        (5, 5, 0, 10),
        (i32::MIN, i32::MIN, i32::MAX, i32::MAX),
        (i32::MAX, i32::MAX, i32::MAX, i32::MAX),
        (-100_000, -100_000, 200_000, 200_000),
        (0, 0, dims[0], dims[1]),
        (0, 0, dims[0] + 1, dims[1] + 1),
    ] {
        glViewport(x, y, w, h);
        assert_eq!(glGetError(), GL_NO_ERROR, "glViewport({x}, {y}, {w}, {h})");
        unsafe { glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr()) };
        // GL 1.5 §2.11.1: the width and height are clamped to GL_MAX_VIEWPORT_DIMS.
        assert_eq!(vp, [x, y, w.min(dims[0]), h.min(dims[1])]);
        glScissor(x, y, w, h);
        glEnable(GL_SCISSOR_TEST);
        honest_triangle();
        glDisable(GL_SCISSOR_TEST);
        let rect = [1.0f32, 1.0];
        unsafe { glRectfv(rect.as_ptr(), [-1.0f32, -1.0].as_ptr()) };
    }
    glViewport(0, 0, -1, 4);
    assert_usable(&c, &[GL_INVALID_VALUE], "viewports");
}

#[test]
fn read_pixels_outside_the_framebuffer_writes_only_what_is_inside() {
    let c = Current::new(W, H);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    // A 40 x 40 read starting 4 pixels left of and below the buffer: the part inside is
    // the clear colour; the part outside is left as it was (Mesa writes nothing there).
    let (x0, y0, n) = (-4, -4, 40);
    let mut out = vec![7u8; (n * n * 4) as usize];
    unsafe {
        glReadPixels(
            x0,
            y0,
            n,
            n,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        );
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    for j in 0..n {
        for i in 0..n {
            let (x, y) = (x0 + i, y0 + j);
            let k = ((j * n + i) * 4) as usize;
            let inside = (0..W).contains(&x) && (0..H).contains(&y);
            let want = if inside { [255, 0, 0, 255] } else { [7; 4] };
            assert_eq!(out[k..k + 4], want, "({x}, {y})");
        }
    }
    // Entirely outside, and at the far corners of the integer range.
    for (x, y) in [
        (1000, 1000),
        (-1000, 5),
        (i32::MAX, i32::MAX),
        (i32::MIN, i32::MIN),
    ] {
        let mut px = [9u8; 4];
        unsafe {
            glReadPixels(
                x,
                y,
                1,
                1,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                px.as_mut_ptr().cast(),
            )
        };
        assert_eq!(px, [9; 4], "({x}, {y})");
    }
    let mut px = [9u8; 16];
    unsafe {
        glReadPixels(
            i32::MAX - 1,
            0,
            4,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    assert_eq!(px, [9; 16]);
    assert_usable(&c, &[], "reads outside");
}

#[test]
fn osmesa_sizes_at_and_beyond_the_limit_are_refused_not_aborted() {
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    let mut max = [0i32; 2];
    // At the limit in one dimension (16384 x 1 and 1 x 16384) a buffer is accepted.
    let mut buf = vec![0u8; 16384 * 4];
    for (w, h) in [(16384, 1), (1, 16384)] {
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h) };
        assert_eq!(ok, GL_TRUE, "{w} x {h}");
        unsafe { glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max.as_mut_ptr()) };
        assert_eq!(max, [16384, 16384]);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glFinish();
        assert_eq!(glGetError(), GL_NO_ERROR);
    }
    // Beyond it, or negative, or absurd: refused, and the context stays current.
    for (w, h) in [
        (16385, 1),
        (1, 16385),
        (i32::MAX, i32::MAX),
        (-1, 4),
        (4, 0),
    ] {
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h) };
        assert_eq!(ok, GL_FALSE, "{w} x {h}");
        assert_eq!(OSMesaGetCurrentContext(), ctx);
    }
    // Made current twice on the same buffer, and a second context on that buffer too.
    let mut small = vec![0u8; 4 * 4 * 4];
    for _ in 0..2 {
        let ok =
            unsafe { OSMesaMakeCurrent(ctx, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        assert_eq!(ok, GL_TRUE);
    }
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    let other = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
    let ok = unsafe { OSMesaMakeCurrent(other, small.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    assert_eq!(ok, GL_TRUE);
    // The first context's drawing reached the shared buffer when it was switched away.
    assert_eq!(small[..4], [0, 255, 0, 255]);
    OSMesaDestroyContext(other);
    assert!(OSMesaGetCurrentContext().is_null());
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(ptr::null_mut());
    assert_eq!(litgl::ffi::caught_panics(), 0);
}

/// A lecture-like frame at 192 x 160 (large enough that each context also shades and
/// rasterizes on its own worker threads): lights, a spotlight, a display list, a GLUT
/// teapot and a GLU sphere, varied by `seed`.
fn lecture_frame(seed: u32) -> Vec<u8> {
    use litgl::ffi::glu::*;
    use litgl::ffi::glut::*;
    let c = Current::new(192, 160);
    lit_perspective_state();
    let angle = seed as f32 * 23.0;
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushMatrix();
    glRotatef(angle, 0.3, 1.0, 0.2);
    glutSolidTeapot(0.6);
    glPopMatrix();
    glEndList();
    for k in 0..3 {
        glPushMatrix();
        glTranslatef(k as f32 * 0.4 - 0.4, 0.0, -(k as f32) * 0.5);
        let diffuse = [0.2 + 0.2 * k as f32, 0.5, 1.0 - 0.1 * seed as f32, 1.0];
        unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse.as_ptr()) };
        glCallList(list);
        glPopMatrix();
    }
    let q = gluNewQuadric();
    glTranslatef(0.0, -0.6, 0.5);
    gluSphere(q, 0.3, 24, 16);
    gluDeleteQuadric(q);
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    c.buf.clone()
}

#[test]
fn contexts_on_eight_threads_draw_what_they_draw_one_after_another() {
    const THREADS: u32 = 8;
    let serial: Vec<Vec<u8>> = (0..THREADS).map(lecture_frame).collect();
    for _ in 0..2 {
        let parallel: Vec<Vec<u8>> = std::thread::scope(|s| {
            let hs: Vec<_> = (0..THREADS)
                .map(|i| s.spawn(move || lecture_frame(i)))
                .collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for (i, (a, b)) in serial.iter().zip(&parallel).enumerate() {
            assert!(a == b, "frame {i} differs when drawn concurrently");
        }
    }
    assert!(
        serial[0] != serial[1],
        "the frames should differ from each other"
    );
}
