//! Display lists through the C API: names from glGenLists, the errors of glNewList,
//! glEndList, glGenLists, glDeleteLists and glCallLists, commands that are not compiled,
//! GL_COMPILE (records without drawing) against GL_COMPILE_AND_EXECUTE, the list queries,
//! and the nesting limit. The pixels of lists are compared with Mesa by the list_* scenes.

mod common;

use std::ptr;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::types::*;

fn int(pname: GLenum) -> i32 {
    let mut v = -1;
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

fn quad() {
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_QUADS);
    glVertex2f(0.0, 0.0);
    glVertex2f(16.0, 0.0);
    glVertex2f(16.0, 16.0);
    glVertex2f(0.0, 16.0);
    glEnd();
}

#[test]
fn gen_lists_reserves_consecutive_unused_names() {
    let _c = Current::ortho16();
    let a = glGenLists(3);
    assert!(a > 0);
    assert!((0..3).all(|i| glIsList(a + i) == GL_TRUE));
    let b = glGenLists(2);
    assert!(b >= a + 3);
    assert_eq!(glGenLists(0), 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glGenLists(-1), 0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glDeleteLists(a, 3);
    assert!((0..3).all(|i| glIsList(a + i) == GL_FALSE));
    // Freed names are handed out again.
    assert_eq!(glGenLists(2), a);
    glDeleteLists(a, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
}

#[test]
fn compile_records_without_drawing_and_call_draws() {
    let c = Current::ortho16();
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    assert_eq!(int(GL_LIST_INDEX), l as i32);
    assert_eq!(int(GL_LIST_MODE), GL_COMPILE as i32);
    quad();
    glTranslatef(100.0, 0.0, 0.0);
    glEndList();
    assert_eq!(int(GL_LIST_INDEX), 0);
    assert!(!c.drawn(), "GL_COMPILE drew");
    let mut m = [0.0f32; 16];
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 0.0, "GL_COMPILE changed the matrix");
    glCallList(l);
    assert!(c.drawn(), "glCallList drew nothing");
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 100.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn compile_and_execute_draws_at_once() {
    let c = Current::ortho16();
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    quad();
    glEndList();
    assert!(c.drawn());
}

#[test]
fn list_errors_and_commands_that_are_not_compiled() {
    let _c = Current::ortho16();
    glNewList(0, GL_COMPILE);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glNewList(1, 0x1234);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glEndList();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glNewList(5, GL_COMPILE);
    glNewList(6, GL_COMPILE);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // glPixelStorei is not compiled: it takes effect now.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    assert_eq!(int(GL_UNPACK_ALIGNMENT), 2);
    // A bad enum in a list is reported when the list runs, not when it is compiled.
    glEnable(0x9999);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glEndList();
    assert_eq!(glIsList(5), GL_TRUE);
    assert_eq!(glIsList(6), GL_FALSE);
    glCallList(5);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // glCallLists argument errors; NULL names do nothing.
    unsafe { glCallLists(-1, GL_UNSIGNED_BYTE, ptr::null()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe { glCallLists(1, GL_DOUBLE, [0u8; 8].as_ptr().cast()) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe { glCallLists(4, GL_UNSIGNED_INT, ptr::null()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Calling a name that is not a list does nothing.
    glCallList(999_999);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(int(GL_MAX_LIST_NESTING), 64);
}

#[test]
fn call_lists_adds_the_base_and_reads_every_type() {
    let _c = Current::ortho16();
    let base = glGenLists(3);
    for i in 0..3 {
        glNewList(base + i, GL_COMPILE);
        glTranslatef(1.0 + i as f32, 0.0, 0.0);
        glEndList();
    }
    glListBase(base);
    assert_eq!(int(GL_LIST_BASE), base as i32);
    let x = || {
        let mut m = [0.0f32; 16];
        unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
        glLoadIdentity();
        m[12]
    };
    unsafe {
        glCallLists(3, GL_UNSIGNED_BYTE, [0u8, 1, 2].as_ptr().cast());
        assert_eq!(x(), 6.0);
        glCallLists(2, GL_SHORT, [2i16, 2].as_ptr().cast());
        assert_eq!(x(), 6.0);
        glCallLists(2, GL_FLOAT, [1.0f32, 0.0].as_ptr().cast());
        assert_eq!(x(), 3.0);
        glCallLists(1, GL_2_BYTES, [0u8, 2].as_ptr().cast());
        assert_eq!(x(), 3.0);
        glCallLists(1, GL_4_BYTES, [0u8, 0, 0, 1].as_ptr().cast());
        assert_eq!(x(), 2.0);
    }
}

#[test]
fn nesting_stops_at_the_limit() {
    let _c = Current::ortho16();
    // A list that calls itself: execution stops at GL_MAX_LIST_NESTING levels.
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(l);
    glEndList();
    glCallList(l);
    let mut m = [0.0f32; 16];
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 64.0);
}

#[test]
fn attribute_stack_errors_and_depth() {
    let _c = Current::ortho16();
    glPopAttrib();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    }
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
    glPushAttrib(GL_CURRENT_BIT);
    assert_eq!(glGetError(), GL_STACK_OVERFLOW);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
    // A push and pop in a display list run when the list does.
    glMatrixMode(GL_MODELVIEW);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPopAttrib();
    glEndList();
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 16);
    glCallList(l);
    assert_eq!(int(GL_ATTRIB_STACK_DEPTH), 15);
    assert_eq!(int(GL_MAX_ATTRIB_STACK_DEPTH), 16);
}

#[test]
fn compile_and_execute_records_shapes_once() {
    // With additive blending a shape drawn twice would come out brighter.
    let draw = |in_list: bool| -> [u8; 4] {
        let c = Current::ortho16();
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        glColor4f(0.25, 0.25, 0.25, 0.25);
        glTranslatef(8.0, 8.0, 0.0);
        glScalef(8.0, 8.0, 0.5);
        if in_list {
            let l = glGenLists(1);
            glNewList(l, GL_COMPILE_AND_EXECUTE);
            litgl::ffi::glut::glutSolidCube(1.0);
            glEndList();
            glClear(GL_COLOR_BUFFER_BIT);
            glCallList(l);
        } else {
            litgl::ffi::glut::glutSolidCube(1.0);
        }
        glFinish();
        c.pixel(8, 8)
    };
    assert_eq!(draw(true), draw(false));
}
