//! glVertex3f's common case (`litgl::ffi`, module `fast`: no general path, no panic
//! boundary) under display lists: it is taken only by the thread that owns the fast slot,
//! the first in the process to make a context current, so this is one test in its own
//! binary, whose thread is that one. (The list_basic scene checks the same in a C
//! program.)

mod common;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;

/// glVertex3f is recorded by both modes, and drawn at once by GL_COMPILE_AND_EXECUTE
/// only; outside glBegin/glEnd it is ignored, and after glEndList drawn as before.
#[test]
fn vertex3f_is_compiled_in_both_modes() {
    let quad3 = || {
        glColor3f(1.0, 1.0, 1.0);
        glBegin(GL_QUADS);
        glVertex3f(0.0, 0.0, 0.0);
        glVertex3f(16.0, 0.0, 0.0);
        glVertex3f(16.0, 16.0, 0.0);
        glVertex3f(0.0, 16.0, 0.0);
        glEnd();
    };
    let mut c = Current::ortho16();
    for (mode, draws) in [(GL_COMPILE, false), (GL_COMPILE_AND_EXECUTE, true)] {
        c.clear();
        let l = glGenLists(1);
        glNewList(l, mode);
        quad3();
        glEndList();
        assert_eq!(c.drawn(), draws, "mode {mode:#x}");
        c.clear();
        glCallList(l);
        assert!(c.drawn(), "mode {mode:#x}: the list holds no quad");
        // Outside glBegin/glEnd: nothing, and no error.
        glVertex3f(1.0, 1.0, 0.0);
        assert_eq!(glGetError(), GL_NO_ERROR);
        c.clear();
        quad3();
        assert!(c.drawn(), "mode {mode:#x}: nothing drawn after glEndList");
    }
}
