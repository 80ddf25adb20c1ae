//! The GLU entry points: the matrix helpers, gluProject / gluUnProject, the strings, and
//! the quadrics, each making on the current context the very GL calls libGLU 9.0 makes
//! (see `crate::glu` for what those are and how they are computed).
//!
//! A quadric object is a handle: gluNewQuadric returns the address of a boxed value kept
//! in a process-wide registry, and every other call looks the handle up there first. A
//! pointer that is not a live quadric (NULL, freed, or anything else) is ignored, where
//! libGLU would read or free through it. The registry lock is never held while GL draws
//! or while the quadric's error callback runs.

#![allow(non_snake_case)]
#![allow(non_camel_case_types)]
#![allow(clippy::missing_safety_doc)]

use std::collections::BTreeMap;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::sync::Mutex;

use super::{read_array, with_current, write_array};
use crate::glu::{self, GLU_ERROR, Quadric};
use crate::types::{GLboolean, GLdouble, GLenum, GLint, GLubyte};

/// A GLU quadric object (opaque to C).
pub struct GLUquadric {
    _private: u8,
}

/// The callback type of gluQuadricCallback (declared in glu.h's preamble as
/// `_GLUfuncptr`); the error callback it stores takes the GLU error code.
pub type GluCallback = Option<unsafe extern "C" fn()>;

#[derive(Clone, Copy)]
struct Entry {
    quadric: Quadric,
    on_error: GluCallback,
}

/// Live quadrics: handle address -> (the box the handle points at, its state). A B-tree
/// rather than a hash table: a quadric the program never deletes is then plainly
/// reachable at exit, where memcheck calls a hash table's interior-pointed block
/// "possibly lost".
type Registry = BTreeMap<usize, (Box<GLUquadric>, Entry)>;

static QUADRICS: Mutex<Registry> = Mutex::new(BTreeMap::new());

fn with_registry<R>(f: impl FnOnce(&mut Registry) -> R) -> R {
    let mut guard = QUADRICS.lock().unwrap_or_else(|e| e.into_inner());
    f(&mut guard)
}

fn entry(q: *mut GLUquadric) -> Option<Entry> {
    with_registry(|r| r.get(&(q as usize)).map(|(_, e)| *e))
}

fn update(q: *mut GLUquadric, f: impl FnOnce(&mut Entry)) {
    with_registry(|r| {
        if let Some((_, e)) = r.get_mut(&(q as usize)) {
            f(e)
        }
    })
}

/// Calls the quadric's error callback (libGLU's gluQuadricError) with `code`.
fn report(on_error: GluCallback, code: GLenum) {
    if let Some(f) = on_error {
        // SAFETY: the program stored this function as the GLU_ERROR callback, whose type
        // is `void (*)(GLenum)`; glu.h declares the parameter as the generic function
        // pointer type, and converting it back to its real type is what C does too.
        let f: unsafe extern "C" fn(GLenum) = unsafe { std::mem::transmute(f) };
        // SAFETY: a C function of that type, called with a GLenum.
        unsafe { f(code) }
    }
}

/// Draws with the quadric's state on the current context, then reports an error, if
/// any, to its callback (outside the context borrow).
fn draw(
    q: *mut GLUquadric,
    what: &str,
    f: impl FnOnce(&Quadric, &mut crate::Context) -> Result<(), GLenum>,
) {
    let Some(e) = entry(q) else { return };
    let r = with_current(what, |c| Some(f(&e.quadric, c)));
    if let Some(Err(code)) = r {
        report(e.on_error, code);
    }
}

// ---- Matrices ------------------------------------------------------------------------

/// gluPerspective: multiplies the current matrix by a perspective projection
/// (glMultMatrixd, as libGLU).
#[unsafe(no_mangle)]
pub extern "C" fn gluPerspective(
    fovy: GLdouble,
    aspect: GLdouble,
    zNear: GLdouble,
    zFar: GLdouble,
) {
    if let Some(m) = glu::perspective(fovy, aspect, zNear, zFar) {
        with_current("gluPerspective", |c| c.mult_matrix(&m.map(|v| v as f32)))
    }
}

/// gluOrtho2D: glOrtho(left, right, bottom, top, -1, 1).
#[unsafe(no_mangle)]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    let [l, r, b, t, n, f] = glu::ortho_2d(left, right, bottom, top);
    with_current("gluOrtho2D", |c| c.ortho(l, r, b, t, n, f))
}

/// gluLookAt: multiplies the current matrix by a viewing transformation (glMultMatrixf
/// then glTranslated, as libGLU).
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluLookAt(
    eyeX: GLdouble,
    eyeY: GLdouble,
    eyeZ: GLdouble,
    centerX: GLdouble,
    centerY: GLdouble,
    centerZ: GLdouble,
    upX: GLdouble,
    upY: GLdouble,
    upZ: GLdouble,
) {
    let l = glu::look_at(
        [eyeX, eyeY, eyeZ],
        [centerX, centerY, centerZ],
        [upX, upY, upZ],
    );
    with_current("gluLookAt", |c| {
        c.mult_matrix(&l.matrix);
        let [x, y, z] = l.translation;
        c.translate(x as f32, y as f32, z as f32);
    })
}

/// gluPickMatrix: restricts drawing to a region of the viewport (glTranslatef then
/// glScalef, as libGLU). A NULL viewport does nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPickMatrix(
    x: GLdouble,
    y: GLdouble,
    delX: GLdouble,
    delY: GLdouble,
    viewport: *mut GLint,
) {
    // SAFETY: the caller passes NULL or 4 readable values.
    let Some(vp) = (unsafe { read_array::<GLint, 4>(viewport) }) else {
        return;
    };
    if let Some(p) = glu::pick_matrix(x, y, delX, delY, &vp) {
        with_current("gluPickMatrix", |c| {
            let [tx, ty, tz] = p.translation;
            c.translate(tx, ty, tz);
            let [sx, sy, sz] = p.scale;
            c.scale(sx, sy, sz);
        })
    }
}

/// Reads the matrices and viewport of gluProject / gluUnProject (None for any NULL).
unsafe fn read_mvp(
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
) -> Option<([f64; 16], [f64; 16], [GLint; 4])> {
    // SAFETY: the caller passes NULL or 16, 16 and 4 readable values.
    unsafe {
        Some((
            read_array::<GLdouble, 16>(model)?,
            read_array::<GLdouble, 16>(proj)?,
            read_array::<GLint, 4>(view)?,
        ))
    }
}

/// Writes a result of gluProject / gluUnProject; GL_FALSE if there is none or any
/// output pointer is NULL.
unsafe fn write_out(v: &[f64], out: &[*mut GLdouble]) -> GLint {
    if out.iter().any(|p| p.is_null()) {
        return 0;
    }
    for (p, &x) in out.iter().zip(v) {
        // SAFETY: each output pointer is non-null and points to one writable double.
        unsafe { write_array(*p, [x]) };
    }
    1
}

/// gluProject: object to window coordinates. GL_FALSE (nothing written) where libGLU
/// returns it, or for a NULL argument.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluProject(
    objX: GLdouble,
    objY: GLdouble,
    objZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    winX: *mut GLdouble,
    winY: *mut GLdouble,
    winZ: *mut GLdouble,
) -> GLint {
    // SAFETY: the caller passes NULL or arrays of the sizes gluProject takes.
    let Some((m, p, v)) = (unsafe { read_mvp(model, proj, view) }) else {
        return 0;
    };
    match glu::project([objX, objY, objZ], &m, &p, &v) {
        // SAFETY: the outputs are NULL or point to one double each.
        Some(w) => unsafe { write_out(&w, &[winX, winY, winZ]) },
        None => 0,
    }
}

/// gluUnProject: window to object coordinates. GL_FALSE (nothing written) where libGLU
/// returns it, or for a NULL argument.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
) -> GLint {
    // SAFETY: the caller passes NULL or arrays of the sizes gluUnProject takes.
    let Some((m, p, v)) = (unsafe { read_mvp(model, proj, view) }) else {
        return 0;
    };
    match glu::unproject([winX, winY, winZ], &m, &p, &v) {
        // SAFETY: the outputs are NULL or point to one double each.
        Some(o) => unsafe { write_out(&o, &[objX, objY, objZ]) },
        None => 0,
    }
}

/// gluUnProject4: window (with clip w) to homogeneous object coordinates.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject4(
    winX: GLdouble,
    winY: GLdouble,
    winZ: GLdouble,
    clipW: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    view: *const GLint,
    nearVal: GLdouble,
    farVal: GLdouble,
    objX: *mut GLdouble,
    objY: *mut GLdouble,
    objZ: *mut GLdouble,
    objW: *mut GLdouble,
) -> GLint {
    // SAFETY: the caller passes NULL or arrays of the sizes gluUnProject4 takes.
    let Some((m, p, v)) = (unsafe { read_mvp(model, proj, view) }) else {
        return 0;
    };
    match glu::unproject4([winX, winY, winZ, clipW], &m, &p, &v, nearVal, farVal) {
        // SAFETY: the outputs are NULL or point to one double each.
        Some(o) => unsafe { write_out(&o, &[objX, objY, objZ, objW]) },
        None => 0,
    }
}

// ---- Strings -------------------------------------------------------------------------

/// gluErrorString: the text of a GL or GLU error code, NULL for an unknown code.
#[unsafe(no_mangle)]
pub extern "C" fn gluErrorString(error: GLenum) -> *const GLubyte {
    glu::error_string_c(error).map_or(std::ptr::null(), |s| s.as_ptr().cast())
}

/// gluGetString: GLU_VERSION or GLU_EXTENSIONS; NULL for anything else.
#[unsafe(no_mangle)]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    glu::get_string_c(name).map_or(std::ptr::null(), |s| s.as_ptr().cast())
}

/// gluCheckExtension: whether `extName` is a word of `extString` (GL_FALSE for NULL).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluCheckExtension(
    extName: *const GLubyte,
    extString: *const GLubyte,
) -> GLboolean {
    if extName.is_null() {
        return 0;
    }
    // SAFETY: both are NULL or NUL-terminated strings (the GLU contract).
    let name = unsafe { CStr::from_ptr(extName as *const c_char) }.to_bytes();
    let list = (!extString.is_null())
        // SAFETY: as above.
        .then(|| unsafe { CStr::from_ptr(extString as *const c_char) }.to_bytes());
    glu::check_extension(name, list) as GLboolean
}

// ---- Quadrics ------------------------------------------------------------------------

/// gluNewQuadric: a quadric with GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture
/// coordinates and no error callback.
#[unsafe(no_mangle)]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    super::boundary("gluNewQuadric", || {
        let mut b = Box::new(GLUquadric { _private: 0 });
        let p: *mut GLUquadric = &mut *b;
        let e = Entry {
            quadric: Quadric::default(),
            on_error: None,
        };
        with_registry(|r| r.insert(p as usize, (b, e)));
        Some(p)
    })
    .unwrap_or(std::ptr::null_mut())
}

/// gluDeleteQuadric: frees a quadric; anything but a live quadric is ignored.
#[unsafe(no_mangle)]
pub extern "C" fn gluDeleteQuadric(quad: *mut GLUquadric) {
    let _ = with_registry(|r| r.remove(&(quad as usize)));
}

/// gluQuadricDrawStyle: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT; anything else
/// reports GLU_INVALID_ENUM to the error callback.
#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricDrawStyle(quad: *mut GLUquadric, draw: GLenum) {
    set(quad, |q| q.set_draw_style(draw));
}

/// gluQuadricNormals: GLU_SMOOTH, GLU_FLAT or GLU_NONE; anything else reports
/// GLU_INVALID_ENUM.
#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricNormals(quad: *mut GLUquadric, normal: GLenum) {
    set(quad, |q| q.set_normals(normal));
}

/// gluQuadricOrientation: GLU_OUTSIDE or GLU_INSIDE; anything else reports
/// GLU_INVALID_ENUM.
#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricOrientation(quad: *mut GLUquadric, orientation: GLenum) {
    set(quad, |q| q.set_orientation(orientation));
}

/// gluQuadricTexture: whether texture coordinates are generated (they are given to the
/// GL, which has no texturing yet).
#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricTexture(quad: *mut GLUquadric, texture: GLboolean) {
    set(quad, |q| {
        q.set_texture(texture != 0);
        Ok(())
    });
}

/// gluQuadricCallback: GLU_ERROR stores the error callback; anything else reports
/// GLU_INVALID_ENUM to the callback already stored.
#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricCallback(
    quad: *mut GLUquadric,
    which: GLenum,
    CallBackFunc: GluCallback,
) {
    let Some(e) = entry(quad) else { return };
    match Quadric::check_callback(which) {
        Ok(()) => {
            debug_assert_eq!(which, GLU_ERROR);
            update(quad, |e| e.on_error = CallBackFunc);
        }
        Err(code) => report(e.on_error, code),
    }
}

fn set(quad: *mut GLUquadric, f: impl FnOnce(&mut Quadric) -> Result<(), GLenum>) {
    let mut result = Ok(());
    let mut on_error = None;
    update(quad, |e| {
        result = f(&mut e.quadric);
        on_error = e.on_error;
    });
    if let Err(code) = result {
        report(on_error, code);
    }
}

/// gluSphere: a sphere about the z axis, as libGLU tessellates it.
#[unsafe(no_mangle)]
pub extern "C" fn gluSphere(quad: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
    draw(quad, "gluSphere", |q, c| {
        q.sphere(c, radius, slices, stacks)
    });
}

/// gluCylinder: a cylinder or cone along the z axis, as libGLU tessellates it.
#[unsafe(no_mangle)]
pub extern "C" fn gluCylinder(
    quad: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw(quad, "gluCylinder", |q, c| {
        q.cylinder(c, base, top, height, slices, stacks)
    });
}

/// gluDisk: a disk or annulus in the z = 0 plane, as libGLU tessellates it.
#[unsafe(no_mangle)]
pub extern "C" fn gluDisk(
    quad: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
) {
    draw(quad, "gluDisk", |q, c| {
        q.disk(c, inner, outer, slices, loops)
    });
}

/// gluPartialDisk: a sector of a disk or annulus, as libGLU tessellates it.
#[unsafe(no_mangle)]
pub extern "C" fn gluPartialDisk(
    quad: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    draw(quad, "gluPartialDisk", |q, c| {
        q.partial_disk(c, inner, outer, slices, loops, start, sweep)
    });
}
