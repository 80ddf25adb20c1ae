//! The C API called from Rust through the exports, as a C program would call it: OSMesa
//! contexts, the sticky error flag, calls refused between glBegin and glEnd, bad enums and
//! values, glGet round trips, NULL pointers, and threads.

mod common;

use std::ptr;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;
use litgl::types::*;

fn get_int(pname: GLenum) -> i32 {
    let mut v = [-7i32; 16];
    unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

fn get_floats<const N: usize>(pname: GLenum) -> [f32; N] {
    let mut v = [f32::NAN; N];
    unsafe { glGetFloatv(pname, v.as_mut_ptr()) };
    v
}

#[test]
fn without_a_current_context_calls_do_nothing() {
    // This test's thread has no context.
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0, 0.0, 0.0);
    glEnd();
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(glGetString(GL_VERSION).is_null());
    let mut v = [-7i32; 4];
    unsafe { glGetIntegerv(GL_VIEWPORT, v.as_mut_ptr()) };
    assert_eq!(v, [-7; 4]);
    assert!(OSMesaGetCurrentContext().is_null());
    let mut w = -1;
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, &mut w) };
    assert_eq!(w, 0);
}

#[test]
fn error_is_sticky_until_read() {
    let _c = Current::new(8, 8);
    glEnable(0xdead);
    glViewport(0, 0, -1, 4);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn calls_between_begin_and_end_are_invalid_operation_and_change_nothing() {
    let _c = Current::new(8, 8);
    let illegal: [(&str, fn()); 14] = [
        ("glEnable", || glEnable(GL_DEPTH_TEST)),
        ("glClear", || glClear(GL_COLOR_BUFFER_BIT)),
        ("glLoadIdentity", || glLoadIdentity()),
        ("glMatrixMode", || glMatrixMode(GL_PROJECTION)),
        ("glPushMatrix", || glPushMatrix()),
        ("glShadeModel", || glShadeModel(GL_FLAT)),
        ("glDepthFunc", || glDepthFunc(GL_ALWAYS)),
        ("glViewport", || glViewport(1, 1, 2, 2)),
        ("glFinish", || glFinish()),
        ("glOrtho", || glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0)),
        ("glScissor", || glScissor(0, 0, 1, 1)),
        ("glLineWidth", || glLineWidth(2.0)),
        ("glBegin", || glBegin(GL_POINTS)),
        ("glClearColor", || glClearColor(1.0, 0.0, 0.0, 1.0)),
    ];
    for (name, call) in illegal {
        glBegin(GL_TRIANGLES);
        call();
        // glGetError inside begin/end returns 0 and records INVALID_OPERATION (Mesa).
        assert_eq!(glGetError(), GL_NO_ERROR, "{name}");
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "{name}");
    }
    assert_eq!(get_int(GL_SHADE_MODEL), GL_SMOOTH as i32);
    assert_eq!(get_int(GL_MATRIX_MODE), GL_MODELVIEW as i32);
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    let mut vp = [0i32; 4];
    unsafe { glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr()) };
    assert_eq!(vp, [0, 0, 8, 8]);
    // Colour, normal and vertex are legal inside.
    glBegin(GL_POINTS);
    glColor3f(1.0, 0.0, 0.0);
    glNormal3f(0.0, 1.0, 0.0);
    glVertex2f(0.0, 0.0);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}

#[test]
fn bad_enums_and_values_get_the_spec_error() {
    let _c = Current::new(8, 8);
    let cases: [(GLenum, fn()); 12] = [
        (GL_INVALID_ENUM, || glBegin(0x20)),
        (GL_INVALID_ENUM, || glShadeModel(GL_LINE)),
        (GL_INVALID_ENUM, || glMatrixMode(GL_LIGHT0)),
        (GL_INVALID_ENUM, || glDepthFunc(GL_FRONT)),
        (GL_INVALID_ENUM, || glHint(GL_FOG_HINT, GL_FRONT)),
        (GL_INVALID_ENUM, || unsafe {
            glGetIntegerv(0xffff, ptr::null_mut())
        }),
        (GL_INVALID_VALUE, || glClear(0x1)),
        (GL_INVALID_VALUE, || glLineWidth(0.0)),
        (GL_INVALID_VALUE, || glPointSize(-1.0)),
        (GL_INVALID_VALUE, || glScissor(0, 0, -1, 1)),
        (GL_INVALID_VALUE, || {
            glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0)
        }),
        (GL_INVALID_VALUE, || glOrtho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0)),
    ];
    for (i, (want, call)) in cases.into_iter().enumerate() {
        call();
        assert_eq!(glGetError(), want, "case {i}");
    }
    assert_eq!(get_floats::<1>(GL_LINE_WIDTH), [1.0]);
    assert_eq!(get_floats::<1>(GL_POINT_SIZE), [1.0]);
    let p = get_floats::<16>(GL_PROJECTION_MATRIX);
    assert_eq!(p, glam::Mat4::IDENTITY.to_cols_array());
}

#[test]
fn matrix_stacks_overflow_and_underflow() {
    let _c = Current::new(8, 8);
    glPopMatrix();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    for _ in 0..31 {
        glPushMatrix();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(get_int(GL_MODELVIEW_STACK_DEPTH), 32);
    glPushMatrix();
    assert_eq!(glGetError(), GL_STACK_OVERFLOW);
    assert_eq!(get_int(GL_MODELVIEW_STACK_DEPTH), 32);
}

#[test]
fn defaults_match_the_spec_and_mesa() {
    let _c = Current::new(8, 8);
    assert_eq!(get_floats::<4>(GL_CURRENT_COLOR), [1.0; 4]);
    assert_eq!(get_floats::<3>(GL_CURRENT_NORMAL), [0.0, 0.0, 1.0]);
    assert_eq!(get_int(GL_DEPTH_FUNC), GL_LESS as i32);
    assert_eq!(get_floats::<2>(GL_DEPTH_RANGE), [0.0, 1.0]);
    assert_eq!(get_floats::<4>(GL_COLOR_CLEAR_VALUE), [0.0; 4]);
    assert_eq!(get_floats::<1>(GL_DEPTH_CLEAR_VALUE), [1.0]);
    assert_eq!(glIsEnabled(GL_DITHER), GL_TRUE);
    assert_eq!(get_int(GL_SUBPIXEL_BITS), 8);
    assert_eq!(get_int(GL_DEPTH_BITS), 24);
    assert_eq!(get_int(GL_MAX_LIGHTS), 8);
    assert_eq!(get_int(GL_DOUBLEBUFFER), 0);
    assert_eq!(get_int(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
    let mut dims = [0i32; 2];
    unsafe { glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims.as_mut_ptr()) };
    assert_eq!(dims, [16384, 16384]);
    let v = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_VERSION).cast()) };
    assert!(v.to_str().unwrap().starts_with("1.1 "));
    assert!(glGetString(0x1234).is_null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn get_converts_between_types() {
    let _c = Current::new(8, 8);
    glClearColor(1.0, 0.5, 0.0, 2.0);
    let mut i = [0i32; 4];
    unsafe { glGetIntegerv(GL_COLOR_CLEAR_VALUE, i.as_mut_ptr()) };
    // Colours map [0, 1] onto the integer range; the value was clamped to 1.
    assert_eq!(i[0], i32::MAX);
    assert_eq!(i[2], 0);
    assert_eq!(i[3], i32::MAX);
    let mut b = [9u8; 4];
    unsafe { glGetBooleanv(GL_COLOR_CLEAR_VALUE, b.as_mut_ptr()) };
    assert_eq!(b, [1, 1, 0, 1]);
    glTranslatef(2.5, 0.0, 0.0);
    let mut m = [0f64; 16];
    unsafe { glGetDoublev(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 2.5);
    let mut mi = [0i32; 16];
    unsafe { glGetIntegerv(GL_MODELVIEW_MATRIX, mi.as_mut_ptr()) };
    assert_eq!(mi[12], 3);
}

#[test]
fn drawing_reaches_the_client_buffer_on_flush() {
    let c = Current::new(4, 4);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    // Mesa copies into the client buffer only on glFlush/glFinish.
    assert_eq!(c.pixel(0, 0), [0, 0, 0, 0]);
    glFlush();
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    let mut rgba = [0u8; 4];
    unsafe {
        glReadPixels(
            3,
            3,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            rgba.as_mut_ptr().cast(),
        )
    };
    assert_eq!(rgba, [255, 0, 0, 255]);
}

#[test]
fn read_pixels_of_depth_and_bad_arguments() {
    let _c = Current::new(4, 4);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    let mut z = [0u32; 1];
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT,
            z.as_mut_ptr().cast(),
        )
    };
    assert_eq!(z[0], 0x80000080);
    let mut f = [0f32; 1];
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            f.as_mut_ptr().cast(),
        )
    };
    assert_eq!(f[0], 0x800000 as f32 / 16777215.0);
    unsafe { glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ptr::null_mut()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_LINES, ptr::null_mut()) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Outside the framebuffer nothing is written.
    let mut out = [7u8; 8];
    unsafe {
        glReadPixels(
            -1,
            0,
            2,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&out[..4], &[7; 4]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn null_pointers_do_nothing() {
    let _c = Current::new(4, 4);
    unsafe {
        glVertex3fv(ptr::null());
        glColor4ubv(ptr::null());
        glNormal3dv(ptr::null());
        glLoadMatrixf(ptr::null());
        glMultMatrixd(ptr::null());
        glGetFloatv(GL_MODELVIEW_MATRIX, ptr::null_mut());
        glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, ptr::null_mut());
        assert_eq!(litglWritePNG(ptr::null()), GL_FALSE);
        OSMesaGetIntegerv(OSMESA_WIDTH, ptr::null_mut());
        assert_eq!(
            OSMesaGetColorBuffer(
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut()
            ),
            GL_FALSE
        );
        assert!(OSMesaGetProcAddress(ptr::null()).is_none());
        assert!(OSMesaCreateContextAttribs(ptr::null(), ptr::null_mut()).is_null());
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(get_floats::<16>(GL_MODELVIEW_MATRIX)[0], 1.0);
}

#[test]
fn osmesa_refuses_bad_arguments_and_keeps_the_current_context() {
    let c = Current::new(4, 4);
    let mut buf = vec![0u8; 64];
    let p = buf.as_mut_ptr().cast();
    unsafe {
        assert_eq!(
            OSMesaMakeCurrent(c.ctx, ptr::null_mut(), GL_UNSIGNED_BYTE, 4, 4),
            GL_FALSE
        );
        assert_eq!(
            OSMesaMakeCurrent(c.ctx, p, GL_UNSIGNED_BYTE, 0, 4),
            GL_FALSE
        );
        assert_eq!(OSMesaMakeCurrent(c.ctx, p, GL_FLOAT, 4, 4), GL_FALSE);
        assert_eq!(
            OSMesaMakeCurrent(c.ctx, p, GL_UNSIGNED_BYTE, 16385, 1),
            GL_FALSE
        );
        // Not a context at all.
        let bogus = 0x1000 as OSMesaContext;
        assert_eq!(
            OSMesaMakeCurrent(bogus, p, GL_UNSIGNED_BYTE, 4, 4),
            GL_FALSE
        );
        OSMesaDestroyContext(bogus);
    }
    assert_eq!(OSMesaGetCurrentContext(), c.ctx);
    assert!(OSMesaCreateContextExt(0x1234, 24, 0, 0, ptr::null_mut()).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, ptr::null_mut()).is_null());
    let (mut w, mut h, mut f) = (0, 0, 0);
    let mut b: *mut std::ffi::c_void = ptr::null_mut();
    let ok = unsafe { OSMesaGetColorBuffer(c.ctx, &mut w, &mut h, &mut f, &mut b) };
    assert_eq!((ok, w, h, f as GLenum), (GL_TRUE, 4, 4, OSMESA_RGBA));
    assert!(unsafe { OSMesaGetProcAddress(c"glClear".as_ptr()) }.is_some());
    assert!(unsafe { OSMesaGetProcAddress(c"glNoSuchThing".as_ptr()) }.is_none());
}

#[test]
fn destroying_the_current_context_leaves_none_current() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, ptr::null_mut());
    let mut buf = vec![0u8; 16];
    unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    OSMesaDestroyContext(ctx);
    assert!(OSMesaGetCurrentContext().is_null());
    // A second destroy of the same pointer is refused, not a double free.
    OSMesaDestroyContext(ctx);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn switching_contexts_copies_the_old_one() {
    let a = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
    let b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
    let mut ba = vec![0u8; 16];
    let mut bb = vec![0u8; 16];
    unsafe { OSMesaMakeCurrent(a, ba.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    unsafe { OSMesaMakeCurrent(b, bb.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 2, 2) };
    assert_eq!(&ba[..4], &[0, 255, 0, 255]);
    assert_eq!(&bb[..4], &[0, 0, 0, 0]);
    // Each context keeps its own state.
    assert_eq!(get_floats::<4>(GL_COLOR_CLEAR_VALUE), [0.0; 4]);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
}

#[test]
fn a_context_current_on_another_thread_is_refused() {
    let c = Current::new(4, 4);
    let ctx = c.ctx as usize;
    let refused = std::thread::spawn(move || {
        let mut buf = vec![0u8; 64];
        let r = unsafe {
            OSMesaMakeCurrent(
                ctx as OSMesaContext,
                buf.as_mut_ptr().cast(),
                GL_UNSIGNED_BYTE,
                4,
                4,
            )
        };
        // Destroying it from here is refused too.
        OSMesaDestroyContext(ctx as OSMesaContext);
        r
    })
    .join()
    .unwrap();
    assert_eq!(refused, GL_FALSE);
    assert_eq!(OSMesaGetCurrentContext(), c.ctx);
}
