//! The table of GL errors: every GL entry point litgl exports, with a call that succeeds
//! and each error the GL 1.5 specification names for it (§2.5, §2.6.3 and each command's
//! section). For every entry the test checks that:
//! - the valid call gives no error outside glBegin/glEnd;
//! - between glBegin and glEnd it gives GL_INVALID_OPERATION and changes no queried
//!   state, unless it is one of the commands §2.6.3 allows there (vertex attributes,
//!   glMaterial, glArrayElement, glEvalCoord/glEvalPoint, glCallList(s)), which give none;
//! - each error case gives exactly its error, once, and changes no queried state
//!   (tests/common/snapshot.rs: every glGet name, lights, materials, maps, clip planes,
//!   stipple, pointers, list names, the colour and depth buffers) and writes nothing to
//!   the caller's output memory;
//! - the valid call with every pointer argument NULL gives no error (except where Mesa
//!   gives one, listed in `NULL_ERRORS`), does not crash, and changes nothing (except
//!   the calls in `NULL_CHANGES_STATE`, which record the pointer or move the raster
//!   position).
//!
//! A further test reads the exported names out of src/ffi/gl.rs and src/ffi/eval.rs, so an
//! entry point added without a row here fails.
//!
//! Where litgl follows Mesa rather than the spec, the row says so. §2.6.3 leaves the
//! client-state commands (glPixelStore, the array pointers, glEnable/DisableClientState,
//! glPush/PopClientAttrib, glInterleavedArrays) free to give an error or not between
//! glBegin and glEnd; litgl gives GL_INVALID_OPERATION for all of them, so nothing
//! undefined happens.

#![allow(unused_unsafe)]

mod common;

use std::cell::{Cell, RefCell};
use std::collections::BTreeSet;

use common::context::Current;
use common::snapshot::snapshot;
use litgl::consts::*;
use litgl::ffi::eval::*;
use litgl::ffi::gl::*;
use litgl::types::*;

static F: [GLfloat; 64] = [0.5; 64];
static D: [GLdouble; 64] = [0.5; 64];
static I: [GLint; 64] = [1; 64];
static S: [GLshort; 64] = [1; 64];
static B: [GLbyte; 64] = [1; 64];
static UB: [GLubyte; 256] = [0; 256];
static US: [GLushort; 64] = [1; 64];
static UI: [GLuint; 64] = [1; 64];
/// Out-of-range parameters for the vector forms.
static F_NEG: [GLfloat; 4] = [-1.0; 4];
static F_200: [GLfloat; 4] = [200.0; 4];
static I_NEG: [GLint; 4] = [-1; 4];
static I_200: [GLint; 4] = [200; 4];
static I_EXP: [GLint; 1] = [GL_EXP as GLint];
static I_BAD: [GLint; 1] = [GL_FRONT as GLint];

/// Bytes of the output buffer the query cases write into.
const OUT_BYTES: usize = 4096;
/// What the output buffer holds before each call: an erroring call must leave it so.
const UNWRITTEN: u8 = 0xA5;

thread_local! {
    static OUT: RefCell<Vec<u64>> = RefCell::new(vec![0; OUT_BYTES / 8]);
    /// Whether every pointer the calls pass is NULL instead.
    static NULLS: Cell<bool> = const { Cell::new(false) };
}

/// The output buffer for query calls (8-byte aligned, OUT_BYTES long), or NULL.
fn out<T>() -> *mut T {
    if NULLS.get() {
        return std::ptr::null_mut();
    }
    OUT.with(|o| o.borrow_mut().as_mut_ptr().cast())
}

/// The input array `a`, or NULL.
fn p<T>(a: &'static [T]) -> *const T {
    if NULLS.get() {
        std::ptr::null()
    } else {
        a.as_ptr()
    }
}

fn fill_out() {
    OUT.with(|o| o.borrow_mut().fill(u64::from_ne_bytes([UNWRITTEN; 8])));
}

fn out_unwritten() -> bool {
    OUT.with(|o| {
        o.borrow()
            .iter()
            .all(|&w| w == u64::from_ne_bytes([UNWRITTEN; 8]))
    })
}

/// One error case: state set up first, then the call and the error it must give.
struct Case {
    expect: GLenum,
    setup: fn(),
    call: fn(),
    what: &'static str,
}

/// One entry point.
struct Entry {
    name: &'static str,
    /// Whether §2.6.3 allows it between glBegin and glEnd.
    in_begin_end: bool,
    /// State the valid call needs (for glEndList, a list being compiled).
    setup: fn(),
    valid: fn(),
    /// The valid call's source text.
    valid_text: &'static str,
    errors: Vec<Case>,
}

fn nothing() {}

/// An entry point illegal between glBegin and glEnd: `entry!(name, valid call, [cases])`,
/// a case being `ERROR => call` or `ERROR, after setup => call`.
macro_rules! entry {
    ($name:ident, $valid:expr $(, [$($cases:tt)*])?) => {
        entry!(@ $name, false, nothing, $valid $(, [$($cases)*])?)
    };
    (@ $name:ident, $inside:expr, $setup:expr, $valid:expr $(, [$($cases:tt)*])?) => {
        Entry {
            name: stringify!($name),
            in_begin_end: $inside,
            setup: $setup,
            valid: || unsafe {
                $valid;
            },
            valid_text: stringify!($valid),
            errors: {
                #[allow(unused_mut)]
                let mut v: Vec<Case> = Vec::new();
                $(cases!(v; $($cases)*);)?
                v
            },
        }
    };
}

/// An entry point §2.6.3 allows between glBegin and glEnd.
macro_rules! inside {
    ($name:ident, $valid:expr $(, [$($cases:tt)*])?) => {
        entry!(@ $name, true, nothing, $valid $(, [$($cases)*])?)
    };
}

/// An entry point illegal between glBegin and glEnd with no error cases of its own.
macro_rules! outside {
    ($name:ident, $valid:expr) => {
        entry!($name, $valid)
    };
}

macro_rules! cases {
    ($v:ident;) => {};
    ($v:ident; $err:ident, after $setup:block => $call:expr $(, $($rest:tt)*)?) => {
        $v.push(Case {
            expect: $err,
            setup: || unsafe { $setup },
            call: || unsafe {
                $call;
            },
            what: stringify!($call),
        });
        cases!($v; $($($rest)*)?);
    };
    ($v:ident; $err:ident => $call:expr $(, $($rest:tt)*)?) => {
        $v.push(Case {
            expect: $err,
            setup: nothing,
            call: || unsafe {
                $call;
            },
            what: stringify!($call),
        });
        cases!($v; $($($rest)*)?);
    };
}

/// GL_INVALID_ENUM, GL_INVALID_VALUE and friends, short.
const ENUM: GLenum = GL_INVALID_ENUM;
const VALUE: GLenum = GL_INVALID_VALUE;
const OPERATION: GLenum = GL_INVALID_OPERATION;
const OVERFLOW: GLenum = GL_STACK_OVERFLOW;
const UNDERFLOW: GLenum = GL_STACK_UNDERFLOW;
const MEMORY: GLenum = GL_OUT_OF_MEMORY;
/// An enum no GL command takes.
const BAD: GLenum = 0x7FFF;

fn table() -> Vec<Entry> {
    vec![
        // §2.7-2.8: matrices and the viewport.
        entry!(glMatrixMode, glMatrixMode(GL_PROJECTION), [ENUM => glMatrixMode(GL_LIGHT0)]),
        outside!(glLoadIdentity, glLoadIdentity()),
        outside!(glLoadMatrixf, glLoadMatrixf(p(&F))),
        outside!(glLoadMatrixd, glLoadMatrixd(p(&D))),
        outside!(glMultMatrixf, glMultMatrixf(p(&F))),
        outside!(glMultMatrixd, glMultMatrixd(p(&D))),
        outside!(glTranslatef, glTranslatef(1.0, 2.0, 3.0)),
        outside!(glTranslated, glTranslated(1.0, 2.0, 3.0)),
        outside!(glScalef, glScalef(1.0, 2.0, 3.0)),
        outside!(glScaled, glScaled(1.0, 2.0, 3.0)),
        outside!(glRotatef, glRotatef(30.0, 0.0, 0.0, 1.0)),
        outside!(glRotated, glRotated(30.0, 0.0, 0.0, 1.0)),
        entry!(glFrustum, glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0), [
            VALUE => glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0),
            VALUE => glFrustum(-1.0, 1.0, -1.0, 1.0, -1.0, 10.0),
            VALUE => glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, -10.0),
            VALUE => glFrustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0),
            VALUE => glFrustum(-1.0, 1.0, 1.0, 1.0, 1.0, 10.0),
            VALUE => glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0),
        ]),
        entry!(glOrtho, glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0), [
            VALUE => glOrtho(1.0, 1.0, -1.0, 1.0, -1.0, 1.0),
            VALUE => glOrtho(-1.0, 1.0, 1.0, 1.0, -1.0, 1.0),
            VALUE => glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 1.0),
        ]),
        entry!(glPushMatrix, glPushMatrix(), [
            OVERFLOW, after { for _ in 0..31 { glPushMatrix() } } => glPushMatrix(),
            OVERFLOW, after { glMatrixMode(GL_PROJECTION); for _ in 0..31 { glPushMatrix() } }
                => glPushMatrix(),
            OVERFLOW, after { glMatrixMode(GL_TEXTURE); for _ in 0..9 { glPushMatrix() } }
                => glPushMatrix(),
        ]),
        Entry {
            setup: || glPushMatrix(),
            ..entry!(glPopMatrix, glPopMatrix(), [
                UNDERFLOW => glPopMatrix(),
                UNDERFLOW, after { glPushMatrix(); glPopMatrix() } => glPopMatrix(),
                UNDERFLOW, after { glMatrixMode(GL_PROJECTION) } => glPopMatrix(),
                UNDERFLOW, after { glMatrixMode(GL_TEXTURE) } => glPopMatrix(),
            ])
        },
        entry!(glViewport, glViewport(1, 1, 4, 4), [
            VALUE => glViewport(0, 0, -1, 4),
            VALUE => glViewport(0, 0, 4, -1),
        ]),
        outside!(glDepthRange, glDepthRange(0.25, 0.75)),
        // §2.11-2.12, §4.1: enables and per-fragment state.
        entry!(glEnable, glEnable(GL_LIGHTING), [
            ENUM => glEnable(BAD),
            ENUM => glEnable(GL_VERTEX_ARRAY),
        ]),
        entry!(glDisable, glDisable(GL_DITHER), [ENUM => glDisable(BAD)]),
        entry!(glIsEnabled, glIsEnabled(GL_LIGHTING), [ENUM => glIsEnabled(BAD)]),
        entry!(glGetBooleanv, glGetBooleanv(GL_VIEWPORT, out()), [
            ENUM => glGetBooleanv(BAD, out()),
        ]),
        entry!(glGetIntegerv, glGetIntegerv(GL_VIEWPORT, out()), [
            ENUM => glGetIntegerv(BAD, out()),
        ]),
        entry!(glGetFloatv, glGetFloatv(GL_VIEWPORT, out()), [
            ENUM => glGetFloatv(BAD, out()),
        ]),
        entry!(glGetDoublev, glGetDoublev(GL_VIEWPORT, out()), [
            ENUM => glGetDoublev(BAD, out()),
        ]),
        entry!(glGetString, glGetString(GL_VENDOR), [ENUM => glGetString(BAD)]),
        outside!(glFlush, glFlush()),
        outside!(glFinish, glFinish()),
        entry!(glHint, glHint(GL_FOG_HINT, GL_NICEST), [
            ENUM => glHint(BAD, GL_NICEST),
            ENUM => glHint(GL_FOG_HINT, BAD),
        ]),
        entry!(glShadeModel, glShadeModel(GL_FLAT), [ENUM => glShadeModel(GL_LINE)]),
        entry!(glPointSize, glPointSize(2.0), [
            VALUE => glPointSize(0.0),
            VALUE => glPointSize(-1.0),
        ]),
        entry!(glLineWidth, glLineWidth(2.0), [
            VALUE => glLineWidth(0.0),
            VALUE => glLineWidth(-1.0),
        ]),
        entry!(glDepthFunc, glDepthFunc(GL_ALWAYS), [ENUM => glDepthFunc(GL_FRONT)]),
        outside!(glDepthMask, glDepthMask(GL_FALSE)),
        outside!(glClearDepth, glClearDepth(0.5)),
        outside!(glClearColor, glClearColor(0.1, 0.2, 0.3, 0.4)),
        entry!(glClear, glClear(GL_COLOR_BUFFER_BIT), [
            VALUE => glClear(0x1),
            VALUE => glClear(GL_COLOR_BUFFER_BIT | 0x8000_0000),
        ]),
        outside!(glColorMask, glColorMask(1, 0, 1, 0)),
        entry!(glScissor, glScissor(1, 1, 4, 4), [
            VALUE => glScissor(0, 0, -1, 4),
            VALUE => glScissor(0, 0, 4, -1),
        ]),
        // §3.6.1, §4.3: pixel storage, reading and drawing pixels.
        entry!(glPixelStorei, glPixelStorei(GL_UNPACK_ALIGNMENT, 1), [
            ENUM => glPixelStorei(BAD, 1),
            VALUE => glPixelStorei(GL_UNPACK_ALIGNMENT, 3),
            VALUE => glPixelStorei(GL_PACK_ALIGNMENT, 0),
            VALUE => glPixelStorei(GL_UNPACK_ROW_LENGTH, -1),
            VALUE => glPixelStorei(GL_PACK_SKIP_ROWS, -1),
            VALUE => glPixelStorei(GL_UNPACK_SKIP_PIXELS, -1),
        ]),
        entry!(glPixelStoref, glPixelStoref(GL_PACK_ALIGNMENT, 2.0), [
            ENUM => glPixelStoref(BAD, 1.0),
            VALUE => glPixelStoref(GL_PACK_ALIGNMENT, 5.0),
            VALUE => glPixelStoref(GL_PACK_ROW_LENGTH, -1.0),
        ]),
        entry!(glReadPixels, glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, out()), [
            VALUE => glReadPixels(0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, out()),
            VALUE => glReadPixels(0, 0, 2, -1, GL_RGBA, GL_UNSIGNED_BYTE, out()),
            ENUM => glReadPixels(0, 0, 2, 2, BAD, GL_UNSIGNED_BYTE, out()),
            ENUM => glReadPixels(0, 0, 2, 2, GL_RGBA, BAD, out()),
            ENUM => glReadPixels(0, 0, 2, 2, GL_RGBA, GL_BITMAP, out()),
            OPERATION => glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out()),
        ]),
        entry!(glDrawPixels, glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, p(&UB).cast()), [
            VALUE => glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, p(&UB).cast()),
            VALUE => glDrawPixels(2, -1, GL_RGBA, GL_UNSIGNED_BYTE, p(&UB).cast()),
            ENUM => glDrawPixels(2, 2, BAD, GL_UNSIGNED_BYTE, p(&UB).cast()),
            ENUM => glDrawPixels(2, 2, GL_RGBA, BAD, p(&UB).cast()),
            ENUM => glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, p(&UB).cast()),
        ]),
        outside!(glPixelZoom, glPixelZoom(2.0, 2.0)),
        entry!(glBitmap, glBitmap(8, 1, 0.0, 0.0, 1.0, 0.0, p(&UB)), [
            VALUE => glBitmap(-1, 1, 0.0, 0.0, 1.0, 0.0, p(&UB)),
            VALUE => glBitmap(8, -1, 0.0, 0.0, 1.0, 0.0, p(&UB)),
        ]),
        // §6.1.14: the attribute stacks.
        entry!(glPushAttrib, glPushAttrib(GL_ALL_ATTRIB_BITS), [
            OVERFLOW, after { for _ in 0..16 { glPushAttrib(GL_ALL_ATTRIB_BITS) } }
                => glPushAttrib(GL_LIGHTING_BIT),
        ]),
        Entry {
            setup: || glPushAttrib(GL_ALL_ATTRIB_BITS),
            ..entry!(glPopAttrib, glPopAttrib(), [UNDERFLOW => glPopAttrib()])
        },
        entry!(glPushClientAttrib, glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS), [
            OVERFLOW, after { for _ in 0..16 { glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS) } }
                => glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT),
        ]),
        Entry {
            setup: || glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS),
            ..entry!(glPopClientAttrib, glPopClientAttrib(), [UNDERFLOW => glPopClientAttrib()])
        },
        // §5.4: display lists.
        entry!(glGenLists, glGenLists(2), [
            VALUE => glGenLists(-1),
            MEMORY => glGenLists(i32::MAX),
        ]),
        entry!(glNewList, glNewList(1, GL_COMPILE), [
            VALUE => glNewList(0, GL_COMPILE),
            ENUM => glNewList(1, BAD),
            OPERATION, after { glNewList(1, GL_COMPILE) } => glNewList(2, GL_COMPILE),
        ]),
        Entry {
            setup: || glNewList(1, GL_COMPILE_AND_EXECUTE),
            ..entry!(glEndList, glEndList(), [OPERATION => glEndList()])
        },
        inside!(glCallList, glCallList(1)),
        inside!(glCallLists, glCallLists(2, GL_UNSIGNED_BYTE, p(&UB).cast()), [
            VALUE => glCallLists(-1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            ENUM => glCallLists(2, BAD, p(&UB).cast()),
        ]),
        outside!(glListBase, glListBase(3)),
        entry!(glDeleteLists, glDeleteLists(1, 2), [VALUE => glDeleteLists(1, -1)]),
        outside!(glIsList, glIsList(1)),
        // §2.8: vertex arrays.
        entry!(glVertexPointer, glVertexPointer(3, GL_FLOAT, 0, p(&F).cast()), [
            VALUE => glVertexPointer(1, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glVertexPointer(5, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glVertexPointer(3, GL_FLOAT, -1, p(&F).cast()),
            ENUM => glVertexPointer(3, GL_UNSIGNED_BYTE, 0, p(&F).cast()),
        ]),
        entry!(glNormalPointer, glNormalPointer(GL_FLOAT, 0, p(&F).cast()), [
            VALUE => glNormalPointer(GL_FLOAT, -1, p(&F).cast()),
            ENUM => glNormalPointer(GL_UNSIGNED_BYTE, 0, p(&F).cast()),
        ]),
        entry!(glColorPointer, glColorPointer(4, GL_UNSIGNED_BYTE, 0, p(&UB).cast()), [
            VALUE => glColorPointer(2, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glColorPointer(5, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glColorPointer(3, GL_FLOAT, -1, p(&F).cast()),
            ENUM => glColorPointer(3, BAD, 0, p(&F).cast()),
        ]),
        entry!(glTexCoordPointer, glTexCoordPointer(2, GL_FLOAT, 0, p(&F).cast()), [
            VALUE => glTexCoordPointer(0, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glTexCoordPointer(5, GL_FLOAT, 0, p(&F).cast()),
            VALUE => glTexCoordPointer(2, GL_FLOAT, -1, p(&F).cast()),
            ENUM => glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, p(&F).cast()),
        ]),
        entry!(glInterleavedArrays, glInterleavedArrays(GL_N3F_V3F, 0, p(&F).cast()), [
            ENUM => glInterleavedArrays(BAD, 0, p(&F).cast()),
            VALUE => glInterleavedArrays(GL_V3F, -1, p(&F).cast()),
        ]),
        entry!(glEnableClientState, glEnableClientState(GL_VERTEX_ARRAY), [
            ENUM => glEnableClientState(GL_LIGHTING),
        ]),
        entry!(glDisableClientState, glDisableClientState(GL_NORMAL_ARRAY), [
            ENUM => glDisableClientState(BAD),
        ]),
        entry!(glGetPointerv, glGetPointerv(GL_VERTEX_ARRAY_POINTER, out()), [
            ENUM => glGetPointerv(BAD, out()),
        ]),
        inside!(glArrayElement, glArrayElement(0)),
        entry!(glDrawArrays, glDrawArrays(GL_POINTS, 0, 1), [
            ENUM => glDrawArrays(BAD, 0, 1),
            VALUE => glDrawArrays(GL_POINTS, 0, -1),
        ]),
        entry!(glDrawElements, glDrawElements(GL_POINTS, 1, GL_UNSIGNED_BYTE, p(&UB).cast()), [
            ENUM => glDrawElements(BAD, 1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            VALUE => glDrawElements(GL_POINTS, -1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            ENUM => glDrawElements(GL_POINTS, 1, GL_FLOAT, p(&UB).cast()),
        ]),
        entry!(glDrawRangeElements,
            glDrawRangeElements(GL_POINTS, 0, 0, 1, GL_UNSIGNED_BYTE, p(&UB).cast()), [
            ENUM => glDrawRangeElements(BAD, 0, 0, 1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            VALUE => glDrawRangeElements(GL_POINTS, 0, 0, -1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            VALUE => glDrawRangeElements(GL_POINTS, 1, 0, 1, GL_UNSIGNED_BYTE, p(&UB).cast()),
            ENUM => glDrawRangeElements(GL_POINTS, 0, 0, 1, GL_FLOAT, p(&UB).cast()),
        ]),
        // §3.4-3.5: stipples, polygons, culling.
        outside!(glLineStipple, glLineStipple(2, 0xF0F0)),
        outside!(glPolygonStipple, glPolygonStipple(p(&UB))),
        outside!(glGetPolygonStipple, glGetPolygonStipple(out())),
        entry!(glCullFace, glCullFace(GL_FRONT), [ENUM => glCullFace(GL_LEFT)]),
        entry!(glFrontFace, glFrontFace(GL_CW), [ENUM => glFrontFace(GL_FRONT)]),
        entry!(glPolygonMode, glPolygonMode(GL_FRONT, GL_LINE), [
            ENUM => glPolygonMode(GL_LEFT, GL_LINE),
            ENUM => glPolygonMode(GL_FRONT, GL_FRONT),
        ]),
        outside!(glPolygonOffset, glPolygonOffset(1.0, 1.0)),
        // §4.1: per-fragment operations.
        entry!(glBlendFunc, glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), [
            ENUM => glBlendFunc(GL_LEFT, GL_ZERO),
            ENUM => glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE),
        ]),
        entry!(glBlendEquation, glBlendEquation(GL_FUNC_SUBTRACT), [
            ENUM => glBlendEquation(GL_ONE),
        ]),
        outside!(glBlendColor, glBlendColor(0.1, 0.2, 0.3, 0.4)),
        entry!(glStencilFunc, glStencilFunc(GL_EQUAL, 1, 0xFF), [
            ENUM => glStencilFunc(GL_KEEP, 1, 0xFF),
        ]),
        entry!(glStencilOp, glStencilOp(GL_KEEP, GL_INCR, GL_DECR), [
            ENUM => glStencilOp(BAD, GL_KEEP, GL_KEEP),
            ENUM => glStencilOp(GL_KEEP, BAD, GL_KEEP),
            ENUM => glStencilOp(GL_KEEP, GL_KEEP, GL_LESS),
        ]),
        outside!(glStencilMask, glStencilMask(0x0F)),
        outside!(glClearStencil, glClearStencil(3)),
        entry!(glAlphaFunc, glAlphaFunc(GL_GREATER, 0.5), [ENUM => glAlphaFunc(GL_KEEP, 0.5)]),
        // §3.10: fog.
        entry!(glFogf, glFogf(GL_FOG_DENSITY, 0.5), [
            ENUM => glFogf(BAD, 0.5),
            VALUE => glFogf(GL_FOG_DENSITY, -1.0),
            ENUM => glFogf(GL_FOG_MODE, 0.5),
        ]),
        entry!(glFogi, glFogi(GL_FOG_MODE, GL_LINEAR as GLint), [
            ENUM => glFogi(BAD, 1),
            ENUM => glFogi(GL_FOG_MODE, GL_FRONT as GLint),
            VALUE => glFogi(GL_FOG_DENSITY, -1),
        ]),
        entry!(glFogfv, glFogfv(GL_FOG_COLOR, p(&F)), [
            ENUM => glFogfv(BAD, p(&F)),
            VALUE => glFogfv(GL_FOG_DENSITY, p(&F_NEG)),
        ]),
        entry!(glFogiv, glFogiv(GL_FOG_MODE, p(&I_EXP)), [
            ENUM => glFogiv(BAD, p(&I)),
            ENUM => glFogiv(GL_FOG_MODE, p(&I_BAD)),
            VALUE => glFogiv(GL_FOG_DENSITY, p(&I_NEG)),
        ]),
        // §2.12: clip planes.
        entry!(glClipPlane, glClipPlane(GL_CLIP_PLANE0, p(&D)), [
            ENUM => glClipPlane(GL_CLIP_PLANE0 + 6, p(&D)),
            ENUM => glClipPlane(BAD, p(&D)),
        ]),
        entry!(glGetClipPlane, glGetClipPlane(GL_CLIP_PLANE5, out()), [
            ENUM => glGetClipPlane(GL_CLIP_PLANE0 + 6, out()),
        ]),
        // §2.14: lighting.
        entry!(glLightf, glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0), [
            ENUM => glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 2.0),
            ENUM => glLightf(GL_LIGHT0, GL_SHININESS, 2.0),
            // A vector parameter through the scalar form: INVALID_ENUM by the spec, which
            // litgl follows; Mesa accepts it as (value, 0, 0, 0) (shared/mesa/
            // mesa-behavior.md §10, beside the repository).
            ENUM => glLightf(GL_LIGHT0, GL_AMBIENT, 0.5),
            VALUE => glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0),
            VALUE => glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0),
            VALUE => glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0),
            VALUE => glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91.0),
            VALUE => glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1.0),
            VALUE => glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0),
            VALUE => glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -1.0),
        ]),
        entry!(glLighti, glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45), [
            ENUM => glLighti(GL_LIGHT0 - 1, GL_SPOT_CUTOFF, 45),
            VALUE => glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 100),
            VALUE => glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 200),
        ]),
        entry!(glLightfv, glLightfv(GL_LIGHT0, GL_DIFFUSE, p(&F)), [
            ENUM => glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, p(&F)),
            ENUM => glLightfv(GL_LIGHT0, GL_EMISSION, p(&F)),
            VALUE => glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, p(&F_200)),
            VALUE => glLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, p(&F_NEG)),
        ]),
        entry!(glLightiv, glLightiv(GL_LIGHT7, GL_POSITION, p(&I)), [
            ENUM => glLightiv(BAD, GL_POSITION, p(&I)),
            ENUM => glLightiv(GL_LIGHT7, BAD, p(&I)),
            VALUE => glLightiv(GL_LIGHT7, GL_SPOT_EXPONENT, p(&I_200)),
            VALUE => glLightiv(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, p(&I_NEG)),
        ]),
        entry!(glGetLightfv, glGetLightfv(GL_LIGHT0, GL_POSITION, out()), [
            ENUM => glGetLightfv(GL_LIGHT0 + 8, GL_POSITION, out()),
            ENUM => glGetLightfv(GL_LIGHT0, GL_SHININESS, out()),
        ]),
        entry!(glGetLightiv, glGetLightiv(GL_LIGHT0, GL_DIFFUSE, out()), [
            ENUM => glGetLightiv(BAD, GL_DIFFUSE, out()),
            ENUM => glGetLightiv(GL_LIGHT0, BAD, out()),
        ]),
        entry!(glLightModelf, glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0), [
            ENUM => glLightModelf(BAD, 1.0),
            ENUM => glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 0.5),
        ]),
        entry!(glLightModeli, glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1), [
            ENUM => glLightModeli(BAD, 1),
            ENUM => glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT as GLint),
        ]),
        entry!(glLightModelfv, glLightModelfv(GL_LIGHT_MODEL_AMBIENT, p(&F)), [
            ENUM => glLightModelfv(BAD, p(&F)),
        ]),
        entry!(glLightModeliv, glLightModeliv(GL_LIGHT_MODEL_AMBIENT, p(&I)), [
            ENUM => glLightModeliv(BAD, p(&I)),
        ]),
        inside!(glMaterialf, glMaterialf(GL_FRONT, GL_SHININESS, 10.0), [
            ENUM => glMaterialf(GL_LEFT, GL_SHININESS, 10.0),
            ENUM => glMaterialf(GL_FRONT, GL_COLOR_INDEXES, 1.0),
            VALUE => glMaterialf(GL_FRONT, GL_SHININESS, -1.0),
            VALUE => glMaterialf(GL_FRONT, GL_SHININESS, 129.0),
        ]),
        inside!(glMateriali, glMateriali(GL_BACK, GL_SHININESS, 10), [
            ENUM => glMateriali(BAD, GL_SHININESS, 10),
            VALUE => glMateriali(GL_BACK, GL_SHININESS, 200),
        ]),
        inside!(glMaterialfv, glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, p(&F)), [
            ENUM => glMaterialfv(GL_LEFT, GL_AMBIENT, p(&F)),
            ENUM => glMaterialfv(GL_FRONT, GL_POSITION, p(&F)),
            VALUE => glMaterialfv(GL_FRONT, GL_SHININESS, p(&F_200)),
        ]),
        inside!(glMaterialiv, glMaterialiv(GL_FRONT, GL_EMISSION, p(&I)), [
            ENUM => glMaterialiv(GL_FRONT, BAD, p(&I)),
            VALUE => glMaterialiv(GL_FRONT, GL_SHININESS, p(&I_NEG)),
        ]),
        entry!(glGetMaterialfv, glGetMaterialfv(GL_BACK, GL_SPECULAR, out()), [
            ENUM => glGetMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, out()),
            ENUM => glGetMaterialfv(GL_FRONT, GL_POSITION, out()),
        ]),
        entry!(glGetMaterialiv, glGetMaterialiv(GL_FRONT, GL_SHININESS, out()), [
            ENUM => glGetMaterialiv(BAD, GL_SHININESS, out()),
            ENUM => glGetMaterialiv(GL_FRONT, BAD, out()),
        ]),
        entry!(glColorMaterial, glColorMaterial(GL_FRONT, GL_DIFFUSE), [
            ENUM => glColorMaterial(GL_LEFT, GL_DIFFUSE),
            ENUM => glColorMaterial(GL_FRONT, GL_SHININESS),
            ENUM => glColorMaterial(GL_FRONT, GL_COLOR_INDEXES),
        ]),
        // §5.1: evaluators.
        entry!(glMap1f, glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, p(&F)), [
            ENUM => glMap1f(BAD, 0.0, 1.0, 3, 2, p(&F)),
            ENUM => glMap1f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, p(&F)),
            VALUE => glMap1f(GL_MAP1_VERTEX_3, 1.0, 1.0, 3, 2, p(&F)),
            VALUE => glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 2, 2, p(&F)),
            VALUE => glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 0, p(&F)),
            VALUE => glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 31, p(&F)),
        ]),
        entry!(glMap1d, glMap1d(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, p(&D)), [
            ENUM => glMap1d(BAD, 0.0, 1.0, 4, 2, p(&D)),
            VALUE => glMap1d(GL_MAP1_COLOR_4, 0.0, 0.0, 4, 2, p(&D)),
            VALUE => glMap1d(GL_MAP1_COLOR_4, 0.0, 1.0, 3, 2, p(&D)),
        ]),
        entry!(glMap2f, glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p(&F)), [
            ENUM => glMap2f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p(&F)),
            VALUE => glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 1.0, 1.0, 6, 2, p(&F)),
            VALUE => glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 2, 2, p(&F)),
            VALUE => glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 0, p(&F)),
            VALUE => glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 0, 0.0, 1.0, 6, 2, p(&F)),
        ]),
        entry!(glMap2d, glMap2d(GL_MAP2_NORMAL, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p(&D)), [
            ENUM => glMap2d(BAD, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, p(&D)),
            VALUE => glMap2d(GL_MAP2_NORMAL, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 31, p(&D)),
        ]),
        entry!(glGetMapfv, glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, out()), [
            ENUM => glGetMapfv(BAD, GL_DOMAIN, out()),
            ENUM => glGetMapfv(GL_MAP1_VERTEX_3, BAD, out()),
        ]),
        entry!(glGetMapdv, glGetMapdv(GL_MAP2_VERTEX_3, GL_COEFF, out()), [
            ENUM => glGetMapdv(BAD, GL_COEFF, out()),
        ]),
        entry!(glGetMapiv, glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, out()), [
            ENUM => glGetMapiv(GL_MAP2_VERTEX_3, BAD, out()),
        ]),
        entry!(glMapGrid1f, glMapGrid1f(4, 0.0, 1.0), [VALUE => glMapGrid1f(0, 0.0, 1.0)]),
        entry!(glMapGrid1d, glMapGrid1d(4, 0.0, 1.0), [VALUE => glMapGrid1d(-1, 0.0, 1.0)]),
        entry!(glMapGrid2f, glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0), [
            VALUE => glMapGrid2f(0, 0.0, 1.0, 4, 0.0, 1.0),
            VALUE => glMapGrid2f(4, 0.0, 1.0, 0, 0.0, 1.0),
        ]),
        entry!(glMapGrid2d, glMapGrid2d(4, 0.0, 1.0, 4, 0.0, 1.0), [
            VALUE => glMapGrid2d(4, 0.0, 1.0, -4, 0.0, 1.0),
        ]),
        entry!(glEvalMesh1, glEvalMesh1(GL_LINE, 0, 4), [ENUM => glEvalMesh1(GL_FILL, 0, 4)]),
        entry!(glEvalMesh2, glEvalMesh2(GL_FILL, 0, 4, 0, 4), [
            ENUM => glEvalMesh2(BAD, 0, 4, 0, 4),
        ]),
        // §2.7: current vertex attributes, raster positions and rectangles.
        inside!(glVertex2s, glVertex2s(1, 1)),
        inside!(glVertex2sv, glVertex2sv(p(&S))),
        inside!(glVertex2i, glVertex2i(1, 1)),
        inside!(glVertex2iv, glVertex2iv(p(&I))),
        inside!(glVertex2f, glVertex2f(0.5, 0.5)),
        inside!(glVertex2fv, glVertex2fv(p(&F))),
        inside!(glVertex2d, glVertex2d(0.5, 0.5)),
        inside!(glVertex2dv, glVertex2dv(p(&D))),
        inside!(glVertex3s, glVertex3s(1, 1, 1)),
        inside!(glVertex3sv, glVertex3sv(p(&S))),
        inside!(glVertex3i, glVertex3i(1, 1, 1)),
        inside!(glVertex3iv, glVertex3iv(p(&I))),
        inside!(glVertex3f, glVertex3f(0.5, 0.5, 0.5)),
        inside!(glVertex3fv, glVertex3fv(p(&F))),
        inside!(glVertex3d, glVertex3d(0.5, 0.5, 0.5)),
        inside!(glVertex3dv, glVertex3dv(p(&D))),
        inside!(glVertex4s, glVertex4s(1, 1, 1, 1)),
        inside!(glVertex4sv, glVertex4sv(p(&S))),
        inside!(glVertex4i, glVertex4i(1, 1, 1, 1)),
        inside!(glVertex4iv, glVertex4iv(p(&I))),
        inside!(glVertex4f, glVertex4f(0.5, 0.5, 0.5, 0.5)),
        inside!(glVertex4fv, glVertex4fv(p(&F))),
        inside!(glVertex4d, glVertex4d(0.5, 0.5, 0.5, 0.5)),
        inside!(glVertex4dv, glVertex4dv(p(&D))),
        inside!(glNormal3b, glNormal3b(1, 1, 1)),
        inside!(glNormal3bv, glNormal3bv(p(&B))),
        inside!(glNormal3s, glNormal3s(1, 1, 1)),
        inside!(glNormal3sv, glNormal3sv(p(&S))),
        inside!(glNormal3i, glNormal3i(1, 1, 1)),
        inside!(glNormal3iv, glNormal3iv(p(&I))),
        inside!(glNormal3f, glNormal3f(0.5, 0.5, 0.5)),
        inside!(glNormal3fv, glNormal3fv(p(&F))),
        inside!(glNormal3d, glNormal3d(0.5, 0.5, 0.5)),
        inside!(glNormal3dv, glNormal3dv(p(&D))),
        inside!(glColor3b, glColor3b(1, 1, 1)),
        inside!(glColor3bv, glColor3bv(p(&B))),
        inside!(glColor3s, glColor3s(1, 1, 1)),
        inside!(glColor3sv, glColor3sv(p(&S))),
        inside!(glColor3i, glColor3i(1, 1, 1)),
        inside!(glColor3iv, glColor3iv(p(&I))),
        inside!(glColor3f, glColor3f(0.5, 0.5, 0.5)),
        inside!(glColor3fv, glColor3fv(p(&F))),
        inside!(glColor3d, glColor3d(0.5, 0.5, 0.5)),
        inside!(glColor3dv, glColor3dv(p(&D))),
        inside!(glColor3ub, glColor3ub(1, 1, 1)),
        inside!(glColor3ubv, glColor3ubv(p(&UB))),
        inside!(glColor3us, glColor3us(1, 1, 1)),
        inside!(glColor3usv, glColor3usv(p(&US))),
        inside!(glColor3ui, glColor3ui(1, 1, 1)),
        inside!(glColor3uiv, glColor3uiv(p(&UI))),
        inside!(glColor4b, glColor4b(1, 1, 1, 1)),
        inside!(glColor4bv, glColor4bv(p(&B))),
        inside!(glColor4s, glColor4s(1, 1, 1, 1)),
        inside!(glColor4sv, glColor4sv(p(&S))),
        inside!(glColor4i, glColor4i(1, 1, 1, 1)),
        inside!(glColor4iv, glColor4iv(p(&I))),
        inside!(glColor4f, glColor4f(0.5, 0.5, 0.5, 0.5)),
        inside!(glColor4fv, glColor4fv(p(&F))),
        inside!(glColor4d, glColor4d(0.5, 0.5, 0.5, 0.5)),
        inside!(glColor4dv, glColor4dv(p(&D))),
        inside!(glColor4ub, glColor4ub(1, 1, 1, 1)),
        inside!(glColor4ubv, glColor4ubv(p(&UB))),
        inside!(glColor4us, glColor4us(1, 1, 1, 1)),
        inside!(glColor4usv, glColor4usv(p(&US))),
        inside!(glColor4ui, glColor4ui(1, 1, 1, 1)),
        inside!(glColor4uiv, glColor4uiv(p(&UI))),
        outside!(glRasterPos2s, glRasterPos2s(1, 1)),
        outside!(glRasterPos2sv, glRasterPos2sv(p(&S))),
        outside!(glRasterPos2i, glRasterPos2i(1, 1)),
        outside!(glRasterPos2iv, glRasterPos2iv(p(&I))),
        outside!(glRasterPos2f, glRasterPos2f(0.5, 0.5)),
        outside!(glRasterPos2fv, glRasterPos2fv(p(&F))),
        outside!(glRasterPos2d, glRasterPos2d(0.5, 0.5)),
        outside!(glRasterPos2dv, glRasterPos2dv(p(&D))),
        outside!(glRasterPos3s, glRasterPos3s(1, 1, 1)),
        outside!(glRasterPos3sv, glRasterPos3sv(p(&S))),
        outside!(glRasterPos3i, glRasterPos3i(1, 1, 1)),
        outside!(glRasterPos3iv, glRasterPos3iv(p(&I))),
        outside!(glRasterPos3f, glRasterPos3f(0.5, 0.5, 0.5)),
        outside!(glRasterPos3fv, glRasterPos3fv(p(&F))),
        outside!(glRasterPos3d, glRasterPos3d(0.5, 0.5, 0.5)),
        outside!(glRasterPos3dv, glRasterPos3dv(p(&D))),
        outside!(glRasterPos4s, glRasterPos4s(1, 1, 1, 1)),
        outside!(glRasterPos4sv, glRasterPos4sv(p(&S))),
        outside!(glRasterPos4i, glRasterPos4i(1, 1, 1, 1)),
        outside!(glRasterPos4iv, glRasterPos4iv(p(&I))),
        outside!(glRasterPos4f, glRasterPos4f(0.5, 0.5, 0.5, 0.5)),
        outside!(glRasterPos4fv, glRasterPos4fv(p(&F))),
        outside!(glRasterPos4d, glRasterPos4d(0.5, 0.5, 0.5, 0.5)),
        outside!(glRasterPos4dv, glRasterPos4dv(p(&D))),
        outside!(glRects, glRects(1, 1, 1, 1)),
        outside!(glRectsv, glRectsv(p(&S), p(&S))),
        outside!(glRecti, glRecti(1, 1, 1, 1)),
        outside!(glRectiv, glRectiv(p(&I), p(&I))),
        outside!(glRectf, glRectf(0.5, 0.5, 0.5, 0.5)),
        outside!(glRectfv, glRectfv(p(&F), p(&F))),
        outside!(glRectd, glRectd(0.5, 0.5, 0.5, 0.5)),
        outside!(glRectdv, glRectdv(p(&D), p(&D))),
        inside!(glEvalCoord1f, glEvalCoord1f(0.5)),
        inside!(glEvalCoord1d, glEvalCoord1d(0.5)),
        inside!(glEvalCoord1fv, glEvalCoord1fv(p(&F))),
        inside!(glEvalCoord1dv, glEvalCoord1dv(p(&D))),
        inside!(glEvalCoord2f, glEvalCoord2f(0.5, 0.5)),
        inside!(glEvalCoord2d, glEvalCoord2d(0.5, 0.5)),
        inside!(glEvalCoord2fv, glEvalCoord2fv(p(&F))),
        inside!(glEvalCoord2dv, glEvalCoord2dv(p(&D))),
        inside!(glEvalPoint1, glEvalPoint1(1)),
        inside!(glEvalPoint2, glEvalPoint2(1, 1)),
    ]
}

/// The entry points tested by hand below rather than through the table.
const SPECIAL: [&str; 3] = ["glBegin", "glEnd", "glGetError"];

/// A fresh 8x8 context (with depth and stencil) for one check.
fn context() -> Current {
    Current::new(8, 8)
}

fn snap(c: &Current) -> common::snapshot::Snapshot {
    snapshot(c.ctx, c.buf.as_ptr(), c.buf.len())
}

#[test]
fn every_valid_call_gives_no_error() {
    let mut failures = Vec::new();
    for e in table() {
        let _c = context();
        (e.setup)();
        (e.valid)();
        let got = glGetError();
        if got != GL_NO_ERROR {
            failures.push(format!("{}: valid call gave {got:#x}", e.name));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn between_begin_and_end_only_the_allowed_commands_work() {
    let mut failures = Vec::new();
    for e in table() {
        let c = context();
        (e.setup)();
        assert_eq!(glGetError(), GL_NO_ERROR, "{}: setup", e.name);
        let before = snap(&c);
        glBegin(GL_POINTS);
        fill_out();
        (e.valid)();
        let unwritten = out_unwritten();
        glEnd();
        let got = glGetError();
        if e.in_begin_end {
            if got != GL_NO_ERROR {
                failures.push(format!(
                    "{}: allowed between glBegin/glEnd, gave {got:#x}",
                    e.name
                ));
            }
            continue;
        }
        if got != GL_INVALID_OPERATION {
            failures.push(format!("{}: between glBegin/glEnd gave {got:#x}", e.name));
            continue;
        }
        if let Some(d) = before.first_difference(&snap(&c)) {
            failures.push(format!("{}: between glBegin/glEnd changed {d}", e.name));
        }
        if !unwritten {
            failures.push(format!(
                "{}: between glBegin/glEnd wrote its output",
                e.name
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn each_error_case_gives_its_error_once_and_changes_nothing() {
    let mut failures = Vec::new();
    let mut cases = 0;
    for e in table() {
        for case in &e.errors {
            cases += 1;
            let c = context();
            (case.setup)();
            assert_eq!(
                glGetError(),
                GL_NO_ERROR,
                "{}: setup of {}",
                e.name,
                case.what
            );
            let before = snap(&c);
            fill_out();
            (case.call)();
            let unwritten = out_unwritten();
            let got = glGetError();
            let what = format!("{}: {}", e.name, case.what);
            if got != case.expect {
                failures.push(format!("{what}: gave {got:#x}, want {:#x}", case.expect));
                continue;
            }
            let again = glGetError();
            if again != GL_NO_ERROR {
                failures.push(format!("{what}: a second error {again:#x}"));
            }
            // GL_OUT_OF_MEMORY leaves the state undefined (§2.5); litgl still changes nothing.
            if let Some(d) = before.first_difference(&snap(&c)) {
                failures.push(format!("{what}: changed {d}"));
            }
            if !unwritten {
                failures.push(format!("{what}: wrote its output"));
            }
        }
    }
    assert!(cases > 150, "only {cases} error cases");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn begin_end_and_get_error_follow_the_begin_end_rules() {
    let c = context();
    let before = snap(&c);
    glBegin(BAD);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION, "glEnd without glBegin");
    glBegin(GL_LINES);
    glBegin(GL_POINTS);
    // glGetError between glBegin and glEnd is itself an error: it returns 0 and records
    // GL_INVALID_OPERATION (a nested glBegin recorded the same already).
    assert_eq!(glGetError(), GL_NO_ERROR);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glBegin(GL_TRIANGLES);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glEnd();
    assert_eq!(
        glGetError(),
        GL_INVALID_OPERATION,
        "glGetError inside glBegin/glEnd"
    );
    assert!(before.first_difference(&snap(&c)).is_none());
    // All ten primitive modes are accepted.
    for mode in GL_POINTS..=GL_POLYGON {
        glBegin(mode);
        glEnd();
        assert_eq!(glGetError(), GL_NO_ERROR, "mode {mode:#x}");
    }
}

#[test]
fn the_first_error_is_kept_until_read() {
    let _c = context();
    glEnable(BAD);
    glLineWidth(-1.0);
    glPopMatrix();
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// The entry points whose valid call, given NULL pointers, still changes state: the array
/// pointers are set to NULL (a legal address to record; drawing from it is the caller's
/// error), and glBitmap with no image still moves the raster position (the idiom
/// `glBitmap(0, 0, 0, 0, dx, dy, NULL)`). glMap2 with NULL points defines the map with no
/// control points, as Mesa's `map2` does (main/eval.c checks nothing of `points`).
const NULL_CHANGES_STATE: [&str; 8] = [
    "glVertexPointer",
    "glNormalPointer",
    "glColorPointer",
    "glTexCoordPointer",
    "glInterleavedArrays",
    "glBitmap",
    "glMap2f",
    "glMap2d",
];

/// The entry points whose NULL pointer is an error: glMap1 refuses NULL points with
/// GL_INVALID_VALUE, as Mesa's `map1` does (the spec names no error for it).
const NULL_ERRORS: [(&str, GLenum); 2] = [("glMap1f", VALUE), ("glMap1d", VALUE)];

#[test]
fn null_pointers_give_no_error_and_change_nothing() {
    let mut failures = Vec::new();
    let mut tested = 0;
    for e in table() {
        if !e.valid_text.contains("p(&") && !e.valid_text.contains("out()") {
            continue;
        }
        tested += 1;
        let c = context();
        (e.setup)();
        if e.in_begin_end {
            glBegin(GL_POINTS);
        }
        let before = (!e.in_begin_end).then(|| snap(&c));
        NULLS.set(true);
        (e.valid)();
        NULLS.set(false);
        if e.in_begin_end {
            glEnd();
        }
        let got = glGetError();
        let want = NULL_ERRORS
            .iter()
            .find(|(name, _)| *name == e.name)
            .map_or(GL_NO_ERROR, |&(_, err)| err);
        if got != want {
            failures.push(format!("{}: with NULL pointers gave {got:#x}", e.name));
        }
        if let Some(before) = before
            && !NULL_CHANGES_STATE.contains(&e.name)
            && let Some(d) = before.first_difference(&snap(&c))
        {
            failures.push(format!("{}: with NULL pointers changed {d}", e.name));
        }
    }
    assert!(tested > 80, "only {tested} entry points take pointers");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The names exported in the given source file: `extern "C" fn gl...`.
fn exported(src: &str) -> Vec<String> {
    src.split("extern \"C\" fn ")
        .skip(1)
        .filter_map(|rest| {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            name.starts_with("gl").then_some(name)
        })
        .collect()
}

#[test]
fn the_table_covers_every_exported_gl_entry_point() {
    let mut exports: Vec<String> = exported(include_str!("../src/ffi/gl.rs"));
    exports.extend(exported(include_str!("../src/ffi/eval.rs")));
    let exports: BTreeSet<String> = exports.into_iter().collect();
    let mut tested: BTreeSet<String> = SPECIAL.iter().map(|s| s.to_string()).collect();
    for e in table() {
        assert!(tested.insert(e.name.to_string()), "{} has two rows", e.name);
    }
    let missing: Vec<_> = exports.difference(&tested).collect();
    let stale: Vec<_> = tested.difference(&exports).collect();
    assert!(
        missing.is_empty(),
        "entry points without a row: {missing:?}"
    );
    assert!(
        stale.is_empty(),
        "rows for entry points not exported: {stale:?}"
    );
    assert!(exports.len() > 200, "found only {} exports", exports.len());
}

#[test]
fn errors_of_compiled_commands_surface_when_the_list_runs() {
    let c = context();
    // GL 1.5 §5.4: a command compiled into a list is checked when the list executes;
    // the commands that are not compiled (queries, glGenLists, client state) act, and
    // err, at once.
    glNewList(1, GL_COMPILE);
    glLineWidth(-1.0);
    glEnable(BAD);
    glBegin(GL_POINTS);
    glEnd();
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR, "compiling reports nothing");
    glGenLists(-1);
    assert_eq!(glGetError(), GL_INVALID_VALUE, "glGenLists is not compiled");
    glEnableClientState(BAD);
    assert_eq!(
        glGetError(),
        GL_INVALID_ENUM,
        "client state is not compiled"
    );
    glEndList();
    assert_eq!(glGetError(), GL_NO_ERROR);
    let before = snap(&c);
    glCallList(1);
    // The first of the list's errors is kept; the failing commands changed nothing.
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert!(before.first_difference(&snap(&c)).is_none());
}

#[test]
fn material_colour_indexes_are_kept_unnormalized() {
    let _c = context();
    let mut v = [0i32; 3];
    unsafe { glGetMaterialiv(GL_BACK, GL_COLOR_INDEXES, v.as_mut_ptr()) };
    assert_eq!(v, [0, 1, 1], "the default");
    let set = [3i32, 7, 12];
    unsafe { glMaterialiv(GL_FRONT, GL_COLOR_INDEXES, set.as_ptr()) };
    let mut f = [0f32; 3];
    unsafe {
        glGetMaterialiv(GL_FRONT, GL_COLOR_INDEXES, v.as_mut_ptr());
        glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, f.as_mut_ptr());
    }
    assert_eq!(v, set);
    assert_eq!(f, [3.0, 7.0, 12.0]);
    // Between glBegin and glEnd too, as every glMaterial.
    glBegin(GL_TRIANGLES);
    unsafe { glMaterialfv(GL_BACK, GL_COLOR_INDEXES, [1.5f32, 2.0, 4.0].as_ptr()) };
    glEnd();
    unsafe { glGetMaterialfv(GL_BACK, GL_COLOR_INDEXES, f.as_mut_ptr()) };
    assert_eq!(f, [1.5, 2.0, 4.0]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
