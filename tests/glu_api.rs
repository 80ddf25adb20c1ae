//! GLU, GLUT shapes and fonts, and the raster position called through the exports as a C
//! program calls them: quadric handles (bad, freed and NULL ones are ignored), the error
//! callback, gluProject/gluUnProject round trips and NULL arguments, glRasterPos
//! validity and queries, glBitmap errors, and the client attribute stack.

mod common;

use std::ptr;
use std::sync::atomic::{AtomicU32, Ordering};

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::ffi::glu::*;
use litgl::ffi::glut::*;
use litgl::glu::{GLU_ERROR, GLU_FILL, GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_VERSION};
use litgl::types::*;

/// A GLUT font handle: the small integer freeglut's headers cast to a pointer.
fn font(n: usize) -> *mut std::os::raw::c_void {
    std::ptr::without_provenance_mut(n)
}

static LAST_ERROR: AtomicU32 = AtomicU32::new(0);
static ERRORS: AtomicU32 = AtomicU32::new(0);

extern "C" fn on_error(code: GLenum) {
    LAST_ERROR.store(code, Ordering::SeqCst);
    ERRORS.fetch_add(1, Ordering::SeqCst);
}

fn as_callback(f: extern "C" fn(GLenum)) -> GluCallback {
    // A C program casts its callback to the generic type in the same way.
    Some(unsafe { std::mem::transmute::<extern "C" fn(GLenum), unsafe extern "C" fn()>(f) })
}

#[test]
fn quadrics_report_errors_through_their_callback_and_bad_handles_are_ignored() {
    let _c = Current::new(32, 32);
    let q = gluNewQuadric();
    assert!(!q.is_null());
    gluQuadricCallback(q, GLU_ERROR, as_callback(on_error));
    let before = ERRORS.load(Ordering::SeqCst);
    gluQuadricDrawStyle(q, 12345);
    assert_eq!(LAST_ERROR.load(Ordering::SeqCst), GLU_INVALID_ENUM);
    gluSphere(q, -1.0, 8, 8);
    assert_eq!(LAST_ERROR.load(Ordering::SeqCst), GLU_INVALID_VALUE);
    gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
    gluDisk(q, 2.0, 1.0, 8, 1);
    gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0);
    assert_eq!(ERRORS.load(Ordering::SeqCst) - before, 5);
    // A good draw reports nothing and draws.
    gluQuadricDrawStyle(q, GLU_FILL);
    gluSphere(q, 0.5, 12, 8);
    assert_eq!(ERRORS.load(Ordering::SeqCst) - before, 5);
    assert_eq!(glGetError(), GL_NO_ERROR);
    gluDeleteQuadric(q);
    // Freed, NULL and made-up handles are ignored, never dereferenced.
    for bad in [q, ptr::null_mut(), 0x1234usize as *mut GLUquadric] {
        gluSphere(bad, 1.0, 8, 8);
        gluQuadricNormals(bad, 0);
        gluQuadricCallback(bad, GLU_ERROR, as_callback(on_error));
        gluDeleteQuadric(bad);
    }
    assert_eq!(ERRORS.load(Ordering::SeqCst) - before, 5);
}

#[test]
fn project_and_unproject_round_trip_and_refuse_null() {
    let model: [f64; 16] = [
        1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0., 0.5, -0.25, -3., 1.,
    ];
    let mut proj = [0.0f64; 16];
    let _c = Current::new(64, 48);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(60.0, 4.0 / 3.0, 1.0, 10.0);
    unsafe { glGetDoublev(GL_PROJECTION_MATRIX, proj.as_mut_ptr()) };
    let view = [0, 0, 64, 48];
    let (mut wx, mut wy, mut wz) = (0.0, 0.0, 0.0);
    let ok = unsafe {
        gluProject(
            0.2,
            0.3,
            0.4,
            model.as_ptr(),
            proj.as_ptr(),
            view.as_ptr(),
            &mut wx,
            &mut wy,
            &mut wz,
        )
    };
    assert_eq!(ok, 1);
    assert!((0.0..64.0).contains(&wx) && (0.0..48.0).contains(&wy) && (0.0..1.0).contains(&wz));
    let (mut ox, mut oy, mut oz) = (0.0, 0.0, 0.0);
    let ok = unsafe {
        gluUnProject(
            wx,
            wy,
            wz,
            model.as_ptr(),
            proj.as_ptr(),
            view.as_ptr(),
            &mut ox,
            &mut oy,
            &mut oz,
        )
    };
    assert_eq!(ok, 1);
    assert!((ox - 0.2).abs() < 1e-9 && (oy - 0.3).abs() < 1e-9 && (oz - 0.4).abs() < 1e-9);
    let ok = unsafe {
        gluProject(
            0.2,
            0.3,
            0.4,
            ptr::null(),
            proj.as_ptr(),
            view.as_ptr(),
            &mut wx,
            &mut wy,
            &mut wz,
        )
    };
    assert_eq!(ok, 0);
    let ok = unsafe {
        gluUnProject(
            wx,
            wy,
            wz,
            model.as_ptr(),
            proj.as_ptr(),
            view.as_ptr(),
            ptr::null_mut(),
            &mut oy,
            &mut oz,
        )
    };
    assert_eq!(ok, 0);
    // Strings.
    assert!(!gluGetString(GLU_VERSION).is_null());
    assert!(gluGetString(0).is_null());
    assert!(!gluErrorString(GL_INVALID_ENUM).is_null());
    assert!(gluErrorString(0x1234_5678).is_null());
    assert_eq!(
        unsafe { gluCheckExtension(c"GLU_X".as_ptr().cast(), c"GLU_Y GLU_X".as_ptr().cast()) },
        1
    );
    assert_eq!(
        unsafe { gluCheckExtension(c"GLU_X".as_ptr().cast(), ptr::null()) },
        0
    );
}

#[test]
fn raster_position_is_transformed_clipped_and_queried() {
    let _c = Current::new(64, 48);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, 64.0, 0.0, 48.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glColor3f(0.25, 0.5, 0.75);
    glRasterPos2i(10, 20);
    let mut p = [0.0f32; 4];
    let mut valid = 0;
    unsafe {
        glGetFloatv(GL_CURRENT_RASTER_POSITION, p.as_mut_ptr());
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &mut valid);
    }
    assert_eq!(p, [10.0, 20.0, 0.5, 1.0]);
    assert_eq!(valid, 1);
    let mut c = [0.0f32; 4];
    unsafe { glGetFloatv(GL_CURRENT_RASTER_COLOR, c.as_mut_ptr()) };
    assert_eq!(c, [0.25, 0.5, 0.75, 1.0]);
    // A NULL bitmap moves the raster position.
    unsafe { glBitmap(0, 0, 0.0, 0.0, 3.0, -4.0, ptr::null()) };
    unsafe { glGetFloatv(GL_CURRENT_RASTER_POSITION, p.as_mut_ptr()) };
    assert_eq!(&p[..2], &[13.0, 16.0]);
    // Outside the view volume the position is invalid, and glBitmap does nothing.
    glRasterPos3f(10.0, 20.0, 5.0);
    unsafe {
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &mut valid);
        glBitmap(0, 0, 0.0, 0.0, 3.0, -4.0, ptr::null());
        glGetFloatv(GL_CURRENT_RASTER_POSITION, p.as_mut_ptr());
    }
    assert_eq!(valid, 0);
    assert_eq!(&p[..2], &[13.0, 16.0]);
    // Negative sizes are GL_INVALID_VALUE; NaN positions draw nothing and do not crash.
    glRasterPos2i(1, 1);
    unsafe { glBitmap(-1, 8, 0.0, 0.0, 0.0, 0.0, [0xffu8; 8].as_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glRasterPos2f(f32::NAN, 1.0);
    unsafe {
        glBitmap(
            8,
            1,
            f32::INFINITY,
            0.0,
            f32::NAN,
            0.0,
            [0xffu8; 1].as_ptr(),
        )
    };
    glRasterPos2f(1.0, 1.0);
    unsafe { glBitmap(8, 1, -1e30, 1e30, 0.0, 0.0, [0xffu8; 1].as_ptr()) };
    glFinish();
    // Inside glBegin/glEnd both are refused.
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}

#[test]
fn client_attrib_stack_saves_the_pixel_store_and_reports_overflow() {
    let _c = Current::new(8, 8);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPopClientAttrib();
    let mut v = 0;
    unsafe { glGetIntegerv(GL_UNPACK_ALIGNMENT, &mut v) };
    assert_eq!(v, 2);
    glPopClientAttrib();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    assert_eq!(glGetError(), GL_STACK_OVERFLOW);
}

#[test]
fn shapes_and_fonts_without_a_context_or_with_bad_arguments_do_nothing() {
    // No context: silent no-ops.
    glutSolidTeapot(1.0);
    glutWireSphere(1.0, 8, 8);
    glutBitmapCharacter(font(7), b'A' as i32);
    unsafe { glutBitmapString(font(2), c"hello".as_ptr().cast()) };
    let _c = Current::new(16, 16);
    glutSolidSphere(f64::NAN, -5, i32::MAX);
    glutSolidTorus(1.0, 2.0, i32::MIN, 3);
    glutWireCone(1.0, 1.0, 0, 0);
    unsafe { glutSolidSierpinskiSponge(40, ptr::null(), 1.0) };
    unsafe { glutWireSierpinskiSponge(-1, ptr::null(), f64::INFINITY) };
    // Unknown font handles draw and measure nothing.
    let bogus = font(0xdead_beef);
    glutBitmapCharacter(bogus, b'A' as i32);
    unsafe { glutStrokeString(bogus, c"x".as_ptr().cast()) };
    assert_eq!(glutBitmapWidth(bogus, b'A' as i32), 0);
    assert_eq!(unsafe { glutBitmapLength(bogus, ptr::null()) }, 0);
    assert_eq!(glutStrokeHeight(bogus), 0.0);
    // Real fonts measure as freeglut's do.
    assert_eq!(glutBitmapHeight(font(5)), 29);
    assert_eq!(glutStrokeWidth(font(1), b'M' as i32), 105);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn huge_bitmaps_images_and_lists_are_refused_or_bounded() {
    let _c = Current::new(16, 16);
    let tiny = [0xffu8; 16];
    glRasterPos2i(1, 1);
    unsafe {
        // Sizes that would overflow a byte count: nothing is read beyond what the
        // arithmetic allows, nothing panics.
        glPixelStorei(GL_UNPACK_ROW_LENGTH, i32::MAX);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, i32::MAX);
        glBitmap(i32::MAX, i32::MAX, 0.0, 0.0, 0.0, 0.0, ptr::null());
        glDrawPixels(i32::MAX, i32::MAX, GL_RGBA, GL_UNSIGNED_BYTE, ptr::null());
        assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        let l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glBitmap(1 << 20, 1 << 20, 0.0, 0.0, 1.0, 0.0, ptr::null());
        glBitmap(8, 2, 0.0, 0.0, 1.0, 0.0, tiny.as_ptr());
        glEndList();
        glCallList(l);
        glDrawPixels(2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, tiny.as_ptr().cast());
        glDrawPixels(2, 2, GL_RGBA, GL_FLOAT, tiny.as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, tiny.as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_VALUE);
    }
    glFinish();
}
