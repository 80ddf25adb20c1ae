//! The gl* entry points, grouped by GL 1.5 chapter. Each one converts its C arguments,
//! finds the current context and calls one `Context` method; the suffix variants
//! (2/3/4, s/i/f/d, v) all land in the same core method.
//!
//! Vector forms given a NULL pointer do nothing (the GL names no error for it; Mesa would
//! crash). Doubles become floats before use, as Mesa converts them.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::os::raw::{c_char, c_void};

use super::{current_core, read_array, with_current, write_array};
use crate::consts::*;
use crate::context::ArrayVertex;
use crate::context::color_conv as cc;
use crate::types::*;

// ---- Begin/End (GL 1.5 §2.6) ----------------------------------------------------------

/// Starts a primitive of the given mode.
#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    with_current("glBegin", |c| c.begin(mode))
}

/// Ends the primitive started by glBegin.
#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    with_current("glEnd", |c| c.end())
}

// ---- Vertex specification (GL 1.5 §2.7) -------------------------------------------

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) {
    with_current("glVertex2s", |c| c.vertex(x as f32, y as f32, 0.0, 1.0))
}

/// Specifies a vertex from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 2>(v) } {
        with_current("glVertex2sv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2i(x: GLint, y: GLint) {
    with_current("glVertex2i", |c| c.vertex(x as f32, y as f32, 0.0, 1.0))
}

/// Specifies a vertex from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 2>(v) } {
        with_current("glVertex2iv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) {
    with_current("glVertex2f", |c| c.vertex(x, y, 0.0, 1.0))
}

/// Specifies a vertex from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 2>(v) } {
        with_current("glVertex2fv", |c| c.vertex(v[0], v[1], 0.0, 1.0))
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) {
    with_current("glVertex2d", |c| c.vertex(x as f32, y as f32, 0.0, 1.0))
}

/// Specifies a vertex from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 2>(v) } {
        with_current("glVertex2dv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) {
    with_current("glVertex3s", |c| {
        c.vertex(x as f32, y as f32, z as f32, 1.0)
    })
}

/// Specifies a vertex from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 3>(v) } {
        with_current("glVertex3sv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) {
    with_current("glVertex3i", |c| {
        c.vertex(x as f32, y as f32, z as f32, 1.0)
    })
}

/// Specifies a vertex from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 3>(v) } {
        with_current("glVertex3iv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    // The call most programs make most often: its common case is taken without the
    // panic boundary (it cannot panic: field reads and a push within capacity).
    if let Some(c) = current_core()
        && c.vertex3_fast(x, y, z)
    {
        return;
    }
    vertex3f_general(x, y, z)
}

/// glVertex3f's general case, with the panic boundary. (The C calling convention, as
/// glVertex3f's own, so that glVertex3f jumps here: through a call, with the Rust one,
/// it kept a stack frame for it on every call.)
#[cold]
#[inline(never)]
extern "C" fn vertex3f_general(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current("glVertex3f", |c| c.vertex(x, y, z, 1.0))
}

/// Specifies a vertex from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 3>(v) } {
        with_current("glVertex3fv", |c| c.vertex(v[0], v[1], v[2], 1.0))
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current("glVertex3d", |c| {
        c.vertex(x as f32, y as f32, z as f32, 1.0)
    })
}

/// Specifies a vertex from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 3>(v) } {
        with_current("glVertex3dv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    with_current("glVertex4s", |c| {
        c.vertex(x as f32, y as f32, z as f32, w as f32)
    })
}

/// Specifies a vertex from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 4>(v) } {
        with_current("glVertex4sv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    with_current("glVertex4i", |c| {
        c.vertex(x as f32, y as f32, z as f32, w as f32)
    })
}

/// Specifies a vertex from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 4>(v) } {
        with_current("glVertex4iv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    with_current("glVertex4f", |c| c.vertex(x, y, z, w))
}

/// Specifies a vertex from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 4>(v) } {
        with_current("glVertex4fv", |c| c.vertex(v[0], v[1], v[2], v[3]))
    }
}

/// Specifies a vertex.
#[unsafe(no_mangle)]
pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    with_current("glVertex4d", |c| {
        c.vertex(x as f32, y as f32, z as f32, w as f32)
    })
}

/// Specifies a vertex from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 4>(v) } {
        with_current("glVertex4dv", |c| {
            c.vertex(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}

/// Sets the current normal.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) {
    with_current("glNormal3b", |c| {
        c.normal(cc::from_i8(nx), cc::from_i8(ny), cc::from_i8(nz))
    })
}

/// Sets the current normal from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLbyte, 3>(v) } {
        with_current("glNormal3bv", |c| {
            c.normal(cc::from_i8(v[0]), cc::from_i8(v[1]), cc::from_i8(v[2]))
        })
    }
}

/// Sets the current normal.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) {
    with_current("glNormal3s", |c| {
        c.normal(cc::from_i16(nx), cc::from_i16(ny), cc::from_i16(nz))
    })
}

/// Sets the current normal from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 3>(v) } {
        with_current("glNormal3sv", |c| {
            c.normal(cc::from_i16(v[0]), cc::from_i16(v[1]), cc::from_i16(v[2]))
        })
    }
}

/// Sets the current normal.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) {
    with_current("glNormal3i", |c| {
        c.normal(cc::from_i32(nx), cc::from_i32(ny), cc::from_i32(nz))
    })
}

/// Sets the current normal from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 3>(v) } {
        with_current("glNormal3iv", |c| {
            c.normal(cc::from_i32(v[0]), cc::from_i32(v[1]), cc::from_i32(v[2]))
        })
    }
}

/// Sets the current normal.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    // As glVertex3f: the common case without the panic boundary.
    if let Some(c) = current_core()
        && c.normal_fast(nx, ny, nz)
    {
        return;
    }
    normal3f_general(nx, ny, nz)
}

/// glNormal3f's general case (the C calling convention: see `vertex3f_general`).
#[cold]
#[inline(never)]
extern "C" fn normal3f_general(nx: GLfloat, ny: GLfloat, nz: GLfloat) {
    with_current("glNormal3f", |c| c.normal(nx, ny, nz))
}

/// Sets the current normal from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 3>(v) } {
        with_current("glNormal3fv", |c| c.normal(v[0], v[1], v[2]))
    }
}

/// Sets the current normal.
#[unsafe(no_mangle)]
pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) {
    with_current("glNormal3d", |c| c.normal(nx as f32, ny as f32, nz as f32))
}

/// Sets the current normal from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 3>(v) } {
        with_current("glNormal3dv", |c| {
            c.normal(v[0] as f32, v[1] as f32, v[2] as f32)
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) {
    with_current("glColor3b", |c| {
        c.color(cc::from_i8(red), cc::from_i8(green), cc::from_i8(blue), 1.0)
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLbyte, 3>(v) } {
        with_current("glColor3bv", |c| {
            c.color(cc::from_i8(v[0]), cc::from_i8(v[1]), cc::from_i8(v[2]), 1.0)
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) {
    with_current("glColor3s", |c| {
        c.color(
            cc::from_i16(red),
            cc::from_i16(green),
            cc::from_i16(blue),
            1.0,
        )
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 3>(v) } {
        with_current("glColor3sv", |c| {
            c.color(
                cc::from_i16(v[0]),
                cc::from_i16(v[1]),
                cc::from_i16(v[2]),
                1.0,
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) {
    with_current("glColor3i", |c| {
        c.color(
            cc::from_i32(red),
            cc::from_i32(green),
            cc::from_i32(blue),
            1.0,
        )
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 3>(v) } {
        with_current("glColor3iv", |c| {
            c.color(
                cc::from_i32(v[0]),
                cc::from_i32(v[1]),
                cc::from_i32(v[2]),
                1.0,
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) {
    with_current("glColor3f", |c| c.color(red, green, blue, 1.0))
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 3>(v) } {
        with_current("glColor3fv", |c| c.color(v[0], v[1], v[2], 1.0))
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) {
    with_current("glColor3d", |c| {
        c.color(red as f32, green as f32, blue as f32, 1.0)
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 3>(v) } {
        with_current("glColor3dv", |c| {
            c.color(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) {
    with_current("glColor3ub", |c| {
        c.color(cc::from_u8(red), cc::from_u8(green), cc::from_u8(blue), 1.0)
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLubyte, 3>(v) } {
        with_current("glColor3ubv", |c| {
            c.color(cc::from_u8(v[0]), cc::from_u8(v[1]), cc::from_u8(v[2]), 1.0)
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) {
    with_current("glColor3us", |c| {
        c.color(
            cc::from_u16(red),
            cc::from_u16(green),
            cc::from_u16(blue),
            1.0,
        )
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3usv(v: *const GLushort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLushort, 3>(v) } {
        with_current("glColor3usv", |c| {
            c.color(
                cc::from_u16(v[0]),
                cc::from_u16(v[1]),
                cc::from_u16(v[2]),
                1.0,
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) {
    with_current("glColor3ui", |c| {
        c.color(
            cc::from_u32(red),
            cc::from_u32(green),
            cc::from_u32(blue),
            1.0,
        )
    })
}

/// Sets the current colour from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLuint, 3>(v) } {
        with_current("glColor3uiv", |c| {
            c.color(
                cc::from_u32(v[0]),
                cc::from_u32(v[1]),
                cc::from_u32(v[2]),
                1.0,
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) {
    with_current("glColor4b", |c| {
        c.color(
            cc::from_i8(red),
            cc::from_i8(green),
            cc::from_i8(blue),
            cc::from_i8(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLbyte, 4>(v) } {
        with_current("glColor4bv", |c| {
            c.color(
                cc::from_i8(v[0]),
                cc::from_i8(v[1]),
                cc::from_i8(v[2]),
                cc::from_i8(v[3]),
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) {
    with_current("glColor4s", |c| {
        c.color(
            cc::from_i16(red),
            cc::from_i16(green),
            cc::from_i16(blue),
            cc::from_i16(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 4>(v) } {
        with_current("glColor4sv", |c| {
            c.color(
                cc::from_i16(v[0]),
                cc::from_i16(v[1]),
                cc::from_i16(v[2]),
                cc::from_i16(v[3]),
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) {
    with_current("glColor4i", |c| {
        c.color(
            cc::from_i32(red),
            cc::from_i32(green),
            cc::from_i32(blue),
            cc::from_i32(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 4>(v) } {
        with_current("glColor4iv", |c| {
            c.color(
                cc::from_i32(v[0]),
                cc::from_i32(v[1]),
                cc::from_i32(v[2]),
                cc::from_i32(v[3]),
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    with_current("glColor4f", |c| c.color(red, green, blue, alpha))
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 4>(v) } {
        with_current("glColor4fv", |c| c.color(v[0], v[1], v[2], v[3]))
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) {
    with_current("glColor4d", |c| {
        c.color(red as f32, green as f32, blue as f32, alpha as f32)
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 4>(v) } {
        with_current("glColor4dv", |c| {
            c.color(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) {
    with_current("glColor4ub", |c| {
        c.color(
            cc::from_u8(red),
            cc::from_u8(green),
            cc::from_u8(blue),
            cc::from_u8(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLubyte, 4>(v) } {
        with_current("glColor4ubv", |c| {
            c.color(
                cc::from_u8(v[0]),
                cc::from_u8(v[1]),
                cc::from_u8(v[2]),
                cc::from_u8(v[3]),
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) {
    with_current("glColor4us", |c| {
        c.color(
            cc::from_u16(red),
            cc::from_u16(green),
            cc::from_u16(blue),
            cc::from_u16(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4usv(v: *const GLushort) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLushort, 4>(v) } {
        with_current("glColor4usv", |c| {
            c.color(
                cc::from_u16(v[0]),
                cc::from_u16(v[1]),
                cc::from_u16(v[2]),
                cc::from_u16(v[3]),
            )
        })
    }
}

/// Sets the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) {
    with_current("glColor4ui", |c| {
        c.color(
            cc::from_u32(red),
            cc::from_u32(green),
            cc::from_u32(blue),
            cc::from_u32(alpha),
        )
    })
}

/// Sets the current colour from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLuint, 4>(v) } {
        with_current("glColor4uiv", |c| {
            c.color(
                cc::from_u32(v[0]),
                cc::from_u32(v[1]),
                cc::from_u32(v[2]),
                cc::from_u32(v[3]),
            )
        })
    }
}

// ---- Coordinate transformations (GL 1.5 §2.11) --------------------------------------

/// Selects the matrix stack later matrix calls change.
#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    with_current("glMatrixMode", |c| c.matrix_mode(mode))
}

/// Replaces the current matrix with the identity.
#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    with_current("glLoadIdentity", |c| c.load_identity())
}

/// Replaces the current matrix with 16 column-major values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    if let Some(m) = unsafe { read_array::<GLfloat, 16>(m) } {
        with_current("glLoadMatrixf", |c| c.load_matrix(&m))
    }
}

/// Replaces the current matrix with 16 column-major values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    if let Some(m) = unsafe { read_array::<GLdouble, 16>(m) } {
        with_current("glLoadMatrixd", |c| c.load_matrix(&m.map(|v| v as f32)))
    }
}

/// Multiplies the current matrix by 16 column-major values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: the caller passes NULL or 16 readable values.
    if let Some(m) = unsafe { read_array::<GLfloat, 16>(m) } {
        with_current("glMultMatrixf", |c| c.mult_matrix(&m))
    }
}

/// Multiplies the current matrix by 16 column-major values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: the caller passes NULL or 16 readable values.
    if let Some(m) = unsafe { read_array::<GLdouble, 16>(m) } {
        with_current("glMultMatrixd", |c| c.mult_matrix(&m.map(|v| v as f32)))
    }
}

/// Multiplies the current matrix by a translation.
#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current("glTranslatef", |c| c.translate(x, y, z))
}

/// Multiplies the current matrix by a translation.
#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current("glTranslated", |c| {
        c.translate(x as f32, y as f32, z as f32)
    })
}

/// Multiplies the current matrix by a scale.
#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current("glScalef", |c| c.scale(x, y, z))
}

/// Multiplies the current matrix by a scale.
#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current("glScaled", |c| c.scale(x as f32, y as f32, z as f32))
}

/// Multiplies the current matrix by a rotation of `angle` degrees about (x, y, z).
#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current("glRotatef", |c| c.rotate(angle, x, y, z))
}

/// Multiplies the current matrix by a rotation of `angle` degrees about (x, y, z).
#[unsafe(no_mangle)]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current("glRotated", |c| {
        c.rotate(angle as f32, x as f32, y as f32, z as f32)
    })
}

/// Multiplies the current matrix by a perspective projection.
#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    with_current("glFrustum", |c| {
        c.frustum(left, right, bottom, top, near_val, far_val)
    })
}

/// Multiplies the current matrix by an orthographic projection.
#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(
    left: GLdouble,
    right: GLdouble,
    bottom: GLdouble,
    top: GLdouble,
    near_val: GLdouble,
    far_val: GLdouble,
) {
    with_current("glOrtho", |c| {
        c.ortho(left, right, bottom, top, near_val, far_val)
    })
}

/// Pushes a copy of the current matrix.
#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    with_current("glPushMatrix", |c| c.push_matrix())
}

/// Pops the current matrix stack.
#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    with_current("glPopMatrix", |c| c.pop_matrix())
}

/// Sets the viewport.
#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_current("glViewport", |c| c.viewport(x, y, width, height))
}

/// Sets the window z of the near and far planes.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(near_val: GLclampd, far_val: GLclampd) {
    with_current("glDepthRange", |c| c.depth_range(near_val, far_val))
}

// ---- Enables, queries and control (GL 1.5 §2.11.3, §5.5, §5.6, §6.1) ----------------

/// Enables a capability.
#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    with_current("glEnable", |c| c.set_enabled(cap, true))
}

/// Disables a capability.
#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    with_current("glDisable", |c| c.set_enabled(cap, false))
}

/// Whether a capability is enabled.
#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_current("glIsEnabled", |c| c.is_enabled(cap) as GLboolean)
}

/// Returns and clears the first error recorded since the last call.
#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_current("glGetError", |c| c.get_error())
}

/// Writes the values of a state variable as booleans. NULL `params` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    if let Some(v) = with_current("glGetBooleanv", |c| c.get(pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_bools().map(|b| b as GLboolean)) }
    }
}

/// Writes the values of a state variable as integers. NULL `params` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current("glGetIntegerv", |c| c.get(pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_ints()) }
    }
}

/// Writes the values of a state variable as floats. NULL `params` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current("glGetFloatv", |c| c.get(pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_f64().iter().map(|&f| f as f32)) }
    }
}

/// Writes the values of a state variable as doubles. NULL `params` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    if let Some(v) = with_current("glGetDoublev", |c| c.get(pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_f64().iter().copied()) }
    }
}

/// Returns a static string describing the implementation, or NULL for a bad name or
/// without a current context.
#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    let s = with_current("glGetString", |c| c.get_string(name));
    match s {
        Some(s) => super::procs::c_string(s).cast(),
        None => std::ptr::null(),
    }
}

/// Draws everything pending and copies it to the OSMesa buffer.
#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    with_current("glFlush", |c| c.flush());
    super::osmesa::copy_current_to_client();
}

/// Draws everything pending and copies it to the OSMesa buffer.
#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    with_current("glFinish", |c| c.finish());
    super::osmesa::copy_current_to_client();
}

/// Records a hint.
#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_current("glHint", |c| c.hint(target, mode))
}

// ---- Rasterization (GL 1.5 chapter 3) -------------------------------------------------

/// Selects flat or smooth shading.
#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_current("glShadeModel", |c| c.shade_model(mode))
}

/// Sets the point size in pixels.
#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_current("glPointSize", |c| c.point_size(size))
}

/// Sets the line width in pixels.
#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_current("glLineWidth", |c| c.line_width(width))
}

// ---- Per-fragment operations and the framebuffer (GL 1.5 chapter 4) -----------------

/// Sets the depth comparison.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_current("glDepthFunc", |c| c.depth_func(func))
}

/// Enables or disables writing depth.
#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_current("glDepthMask", |c| c.depth_mask(flag != 0))
}

/// Sets the value glClear writes into the depth buffer.
#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    with_current("glClearDepth", |c| c.clear_depth(depth))
}

/// Sets the colour glClear writes.
#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_current("glClearColor", |c| c.clear_color(red, green, blue, alpha))
}

/// Clears the buffers named by `mask`.
#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_current("glClear", |c| c.clear(mask))
}

/// Enables or disables writing each colour channel.
#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    with_current("glColorMask", |c| {
        c.color_mask(red != 0, green != 0, blue != 0, alpha != 0)
    })
}

/// Sets the scissor box.
#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_current("glScissor", |c| c.scissor(x, y, width, height))
}

/// Sets a pixel-store parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_current("glPixelStorei", |c| c.pixel_store(pname, param))
}

/// Sets a pixel-store parameter (rounded to an integer).
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    let v = if param.is_nan() {
        -1
    } else {
        param.round() as GLint
    };
    with_current("glPixelStoref", |c| c.pixel_store(pname, v))
}

/// Reads a rectangle of pixels into `pixels`, laid out by the pack parameters.
/// NULL `pixels` reads nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut c_void,
) {
    with_current("glReadPixels", |c| {
        let len = c.read_pixels_len(width, height, format, type_);
        if pixels.is_null() || len == 0 {
            // Validate and record any error; nothing to write into.
            c.read_pixels(x, y, width, height, format, type_, &mut []);
            return;
        }
        // SAFETY: the caller passes a buffer large enough for the pixels the arguments and
        // the pack parameters describe, which is `len` bytes (GL 1.5 §4.3.2).
        let dst = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), len) };
        c.read_pixels(x, y, width, height, format, type_, dst);
    })
}

// ---- Raster position and bitmaps (GL 1.5 §2.13, §3.7) -----------------------------
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) {
    with_current("glRasterPos2s", |c| {
        c.raster_pos(x as f32, y as f32, 0.0, 1.0)
    })
}
/// Sets the current raster position from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 2>(v) } {
        with_current("glRasterPos2sv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) {
    with_current("glRasterPos2i", |c| {
        c.raster_pos(x as f32, y as f32, 0.0, 1.0)
    })
}
/// Sets the current raster position from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 2>(v) } {
        with_current("glRasterPos2iv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) {
    with_current("glRasterPos2f", |c| c.raster_pos(x, y, 0.0, 1.0))
}
/// Sets the current raster position from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 2>(v) } {
        with_current("glRasterPos2fv", |c| c.raster_pos(v[0], v[1], 0.0, 1.0))
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) {
    with_current("glRasterPos2d", |c| {
        c.raster_pos(x as f32, y as f32, 0.0, 1.0)
    })
}
/// Sets the current raster position from an array of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 2>(v) } {
        with_current("glRasterPos2dv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) {
    with_current("glRasterPos3s", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, 1.0)
    })
}
/// Sets the current raster position from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 3>(v) } {
        with_current("glRasterPos3sv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) {
    with_current("glRasterPos3i", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, 1.0)
    })
}
/// Sets the current raster position from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 3>(v) } {
        with_current("glRasterPos3iv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) {
    with_current("glRasterPos3f", |c| c.raster_pos(x, y, z, 1.0))
}
/// Sets the current raster position from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 3>(v) } {
        with_current("glRasterPos3fv", |c| c.raster_pos(v[0], v[1], v[2], 1.0))
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) {
    with_current("glRasterPos3d", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, 1.0)
    })
}
/// Sets the current raster position from an array of 3 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 3 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 3>(v) } {
        with_current("glRasterPos3dv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) {
    with_current("glRasterPos4s", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, w as f32)
    })
}
/// Sets the current raster position from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLshort, 4>(v) } {
        with_current("glRasterPos4sv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) {
    with_current("glRasterPos4i", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, w as f32)
    })
}
/// Sets the current raster position from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLint, 4>(v) } {
        with_current("glRasterPos4iv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) {
    with_current("glRasterPos4f", |c| c.raster_pos(x, y, z, w))
}
/// Sets the current raster position from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLfloat, 4>(v) } {
        with_current("glRasterPos4fv", |c| c.raster_pos(v[0], v[1], v[2], v[3]))
    }
}
/// Sets the current raster position.
#[unsafe(no_mangle)]
pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) {
    with_current("glRasterPos4d", |c| {
        c.raster_pos(x as f32, y as f32, z as f32, w as f32)
    })
}
/// Sets the current raster position from an array of 4 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(v) = unsafe { read_array::<GLdouble, 4>(v) } {
        with_current("glRasterPos4dv", |c| {
            c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32)
        })
    }
}
/// Draws a bitmap at the raster position and moves the raster position.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    with_current("glBitmap", |c| {
        let len = c.bitmap_len(width, height);
        let data: &[u8] = if bitmap.is_null() || len == 0 || len > isize::MAX as usize {
            &[]
        } else {
            // SAFETY: the caller passes a bitmap of the size the arguments and the unpack
            // parameters describe, which is `len` bytes (GL 1.5 §3.7).
            unsafe { std::slice::from_raw_parts(bitmap, len) }
        };
        c.bitmap(width, height, xorig, yorig, xmove, ymove, data)
    })
}

/// Saves client state (GL_CLIENT_PIXEL_STORE_BIT: the pixel-store parameters).
#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_current("glPushClientAttrib", |c| c.push_client_attrib(mask))
}

/// Restores the client state saved by the matching glPushClientAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    with_current("glPopClientAttrib", |c| c.pop_client_attrib())
}

// ---- Display lists (GL 1.5 §5.4) -----------------------------------------------------

/// Reserves `range` consecutive unused display-list names and returns the first.
#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_current("glGenLists", |c| c.gen_lists(range))
}

/// Starts compiling display list `list` (GL_COMPILE or GL_COMPILE_AND_EXECUTE).
#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_current("glNewList", |c| c.new_list(list, mode))
}

/// Ends the display list being compiled.
#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    with_current("glEndList", |c| c.end_list())
}

/// Executes a display list.
#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    with_current("glCallList", |c| c.call_list(list))
}

/// Executes the display lists named by `n` values of `type_` (offsets from the list
/// base). A NULL array does nothing beyond the argument checks.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const c_void) {
    with_current("glCallLists", |c| {
        let size = crate::Context::call_lists_size(type_).unwrap_or(0);
        let len = (n.max(0) as usize).saturating_mul(size);
        let bytes: &[u8] = if lists.is_null() || len == 0 || len > isize::MAX as usize {
            &[]
        } else {
            // SAFETY: the caller passes `n` names of type `type_`, which is `len` bytes
            // (GL 1.5 §5.4).
            unsafe { std::slice::from_raw_parts(lists.cast::<u8>(), len) }
        };
        c.call_lists_raw(n, type_, bytes)
    })
}

/// Sets the offset glCallLists adds to its names.
#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    with_current("glListBase", |c| c.list_base(base))
}

/// Deletes `range` display lists starting at `list`.
#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_current("glDeleteLists", |c| c.delete_lists(list, range))
}

/// Whether `list` names a display list.
#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_current("glIsList", |c| c.is_list(list)) as GLboolean
}

// ---- Vertex arrays (GL 1.5 §2.8) -----------------------------------------------------

/// Reads component `k` of the element at `addr` as a float, with `normalized` integer
/// types converted as glColor / glNormal convert them and the others as glVertex does.
///
/// # Safety
/// `addr` points to an element of the array's type with at least `k + 1` components.
unsafe fn component(addr: usize, ty: GLenum, k: usize, normalized: bool) -> f32 {
    // SAFETY: the caller's array holds this component (GL 1.5 §2.8).
    unsafe {
        match ty {
            GL_BYTE => {
                let v = (addr as *const i8).add(k).read_unaligned();
                if normalized { cc::from_i8(v) } else { v as f32 }
            }
            GL_UNSIGNED_BYTE => {
                let v = (addr as *const u8).add(k).read_unaligned();
                if normalized { cc::from_u8(v) } else { v as f32 }
            }
            GL_SHORT => {
                let v = (addr as *const i16).add(k).read_unaligned();
                if normalized {
                    cc::from_i16(v)
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_SHORT => {
                let v = (addr as *const u16).add(k).read_unaligned();
                if normalized {
                    cc::from_u16(v)
                } else {
                    v as f32
                }
            }
            GL_INT => {
                let v = (addr as *const i32).add(k).read_unaligned();
                if normalized {
                    cc::from_i32(v)
                } else {
                    v as f32
                }
            }
            GL_UNSIGNED_INT => {
                let v = (addr as *const u32).add(k).read_unaligned();
                if normalized {
                    cc::from_u32(v)
                } else {
                    v as f32
                }
            }
            GL_DOUBLE => (addr as *const f64).add(k).read_unaligned() as f32,
            _ => (addr as *const f32).add(k).read_unaligned(),
        }
    }
}

/// Element `i` of an array, `n` components (missing ones from `fill`).
///
/// # Safety
/// The array's memory holds element `i`.
#[inline(always)]
unsafe fn element<const N: usize>(
    a: &crate::context::ArrayPointer,
    i: u32,
    normalized: bool,
    fill: [f32; N],
) -> [f32; N] {
    let addr = a.address.wrapping_add((i as usize).wrapping_mul(a.step()));
    let mut out = fill;
    let n = (a.size.max(0) as usize).min(N);
    if a.ty == GL_FLOAT && n >= 3 {
        // The commonest arrays (3 or 4 floats): each component read on its own. (Read
        // as one [f32; 3], the three went through the stack as an 8- and a 4-byte store
        // and came back as one 8-byte load, which waited for both: half of
        // glDrawElements' samples on reading its elements.)
        let p = addr as *const f32;
        // SAFETY: as the caller promises (n components, n <= size).
        unsafe {
            out[0] = p.read_unaligned();
            out[1] = p.add(1).read_unaligned();
            out[2] = p.add(2).read_unaligned();
            if n == 4 {
                out[3] = p.add(3).read_unaligned();
            }
        }
        return out;
    }
    if a.ty == GL_FLOAT {
        // The common case, without the per-component dispatch on the type.
        for (k, o) in out.iter_mut().enumerate().take(n) {
            // SAFETY: as the caller promises.
            *o = unsafe { (addr as *const f32).add(k).read_unaligned() };
        }
        return out;
    }
    for (k, o) in out.iter_mut().enumerate().take(n) {
        // SAFETY: as the caller promises.
        *o = unsafe { component(addr, a.ty, k, normalized) };
    }
    out
}

/// Appends to `out` the array element `i` as a draw uses it; nothing without a usable
/// vertex array. (It writes into the vector itself: returned as an Option, the vertex
/// came back through memory and the caller's test of it waited on those stores, half of
/// glDrawElements' own samples.)
///
/// # Safety
/// Every enabled, non-NULL array holds element `i`.
unsafe fn push_array_vertex(a: &crate::context::ClientArrays, i: u32, out: &mut Vec<ArrayVertex>) {
    if a.vertex.used() {
        // SAFETY: as the caller promises.
        out.push(unsafe { array_vertex(a, i) });
    }
}

/// The array element `i` as a draw uses it.
///
/// # Safety
/// The vertex array is used (`ArrayPointer::used`), and every enabled, non-NULL array
/// holds element `i`.
#[inline(always)]
unsafe fn array_vertex(a: &crate::context::ClientArrays, i: u32) -> ArrayVertex {
    // SAFETY: as the caller promises.
    unsafe {
        let p = element(&a.vertex, i, false, [0.0, 0.0, 0.0, 1.0]);
        let normal = a
            .normal
            .used()
            .then(|| element(&a.normal, i, true, [0.0; 3]))
            .map(glam::Vec3::from_array);
        let color = a
            .color
            .used()
            .then(|| element(&a.color, i, true, [0.0, 0.0, 0.0, 1.0]))
            .map(glam::Vec4::from_array);
        ArrayVertex {
            position: glam::Vec4::from_array(p),
            normal,
            color,
        }
    }
}

/// The most elements one array draw reads (a bound on the work a single call can ask for).
const MAX_ARRAY_DRAW: usize = 1 << 26;

/// Draws the array elements `indices` (shared by glDrawArrays and glDrawElements).
///
/// # Safety
/// Every enabled, non-NULL array holds every element in `indices`.
unsafe fn draw_elements_of(
    c: &mut crate::Context,
    mode: GLenum,
    indices: impl Iterator<Item = u32>,
    indexed: bool,
) {
    let arrays = *c.client_arrays();
    if !arrays.vertex.used() {
        // No vertex array: nothing is drawn (GL 1.5 §2.8), but the call is still a draw.
        c.draw_array_vertices(mode, &[], indexed);
        return;
    }
    // The context's buffer, reused from draw to draw: a large draw then costs no fresh
    // pages (and their faults) every frame.
    let mut v = c.take_array_buffer();
    v.reserve(indices.size_hint().0.min(MAX_ARRAY_DRAW));
    for i in indices.take(MAX_ARRAY_DRAW) {
        // SAFETY: as the caller promises.
        unsafe { push_array_vertex(&arrays, i, &mut v) };
    }
    c.draw_array_vertices(mode, &v, indexed);
    c.return_array_buffer(v);
}

/// Draws the array elements named by `d.indices`, each element named read once (`d`
/// holds the buffers, kept between draws; `DistinctElements::find` says which are
/// read: only named ones).
///
/// # Safety
/// Every enabled, non-NULL array holds every element in `d.indices`.
unsafe fn draw_indexed(
    c: &mut crate::Context,
    mode: GLenum,
    d: &mut crate::context::DistinctElements,
) {
    let arrays = *c.client_arrays();
    if !arrays.vertex.used() {
        // SAFETY: with no vertex array no element is read.
        unsafe { draw_elements_of(c, mode, std::iter::empty(), true) };
        return;
    }
    if c.compiling_list() {
        d.find();
        let mut v = c.take_array_buffer();
        v.reserve(d.distinct.len());
        for &i in &d.distinct {
            // SAFETY: as the caller promises (`distinct` holds only indices of
            // `indices`: `DistinctElements::find`).
            unsafe { push_array_vertex(&arrays, i, &mut v) };
        }
        c.draw_indexed_vertices(mode, &v, &d.elements);
        c.return_array_buffer(v);
        return;
    }
    // One loop here, `array_vertex` inlined into it: through a closure called for each
    // element the vertex came back through memory (the stall `push_array_vertex`
    // avoids), 1.09x glDrawElements' frame. A large draw's elements are read in parts
    // on the drawing threads, each into its own slots (read on the calling thread
    // alone, the sphere benchmark's 100k took a tenth of its frame, the pool idle).
    let fill = |distinct: &[u32], color, normal, out: &mut Vec<crate::pipeline::BatchVertex>| {
        let (len, n) = (out.len(), distinct.len());
        out.reserve(n);
        let slots = &mut out.spare_capacity_mut()[..n];
        let read = |(slots, part): (&mut [std::mem::MaybeUninit<_>], &[u32])| {
            for (slot, &i) in slots.iter_mut().zip(part) {
                // SAFETY: the vertex array is used, and as for `push_array_vertex`
                // above (the arrays are only read, while the call lasts).
                slot.write(unsafe { array_vertex(&arrays, i) }.with_current(color, normal));
            }
        };
        let part = crate::pipeline::parallel_part(n);
        crate::pipeline::run_parallel(slots.chunks_mut(part).zip(distinct.chunks(part)), read);
        // SAFETY: `run_parallel` returned, so each part's slots were all written (a part
        // of `slots` and one of `distinct` are as long), and the n slots after `len`,
        // within the capacity reserved, hold vertices.
        unsafe { out.set_len(len + n) };
    };
    c.draw_elements(mode, d, arrays.color.used(), fill);
}

/// Defines the vertex array.
#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const c_void,
) {
    with_current("glVertexPointer", |c| {
        c.vertex_pointer(size, type_, stride, pointer as usize)
    })
}

/// Defines the normal array.
#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_current("glNormalPointer", |c| {
        c.normal_pointer(type_, stride, pointer as usize)
    })
}

/// Defines the colour array.
#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const c_void,
) {
    with_current("glColorPointer", |c| {
        c.color_pointer(size, type_, stride, pointer as usize)
    })
}

/// Defines the texture-coordinate array (accepted; litgl has no texturing).
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    pointer: *const c_void,
) {
    with_current("glTexCoordPointer", |c| {
        c.tex_coord_pointer(size, type_, stride, pointer as usize)
    })
}

/// Sets up the arrays of an interleaved format at once.
#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const c_void) {
    with_current("glInterleavedArrays", |c| {
        c.interleaved_arrays(format, stride, pointer as usize)
    })
}

/// Enables a client array.
#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(array: GLenum) {
    with_current("glEnableClientState", |c| c.client_state(array, true))
}

/// Disables a client array.
#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(array: GLenum) {
    with_current("glDisableClientState", |c| c.client_state(array, false))
}

/// Returns the address of an array.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    if let Some(p) = with_current("glGetPointerv", |c| c.get_pointer(pname)) {
        // SAFETY: the caller passes NULL or room for one pointer.
        unsafe { write_array(params, [p as *mut c_void]) }
    }
}

/// Specifies a vertex from element `i` of the enabled arrays (colour, normal, then
/// the vertex, as the calls glColor, glNormal and glVertex would).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    with_current("glArrayElement", |c| {
        let arrays = *c.client_arrays();
        if i < 0 {
            return;
        }
        // SAFETY: the caller's enabled arrays hold element `i` (GL 1.5 §2.8).
        unsafe {
            if arrays.color.used() {
                let [r, g, b, a] = element(&arrays.color, i as u32, true, [0.0, 0.0, 0.0, 1.0]);
                c.color(r, g, b, a);
            }
            if arrays.normal.used() {
                let [x, y, z] = element(&arrays.normal, i as u32, true, [0.0; 3]);
                c.normal(x, y, z);
            }
            if arrays.vertex.used() {
                let [x, y, z, w] = element(&arrays.vertex, i as u32, false, [0.0, 0.0, 0.0, 1.0]);
                c.vertex(x, y, z, w);
            }
        }
    })
}

/// Draws `count` consecutive array elements from `first`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_current("glDrawArrays", |c| {
        if !c.check_array_draw(mode, count) {
            return;
        }
        if first < 0 {
            return;
        }
        let end = (first as u64 + count as u64).min(u32::MAX as u64) as u32;
        // SAFETY: the caller's arrays hold elements first..first + count.
        unsafe { draw_elements_of(c, mode, first as u32..end, false) }
    })
}

/// Reads `count` indices of `type_` (GL_UNSIGNED_BYTE, _SHORT or _INT) from `indices`
/// into `out` (emptied first; a kept buffer, so a large draw costs no fresh pages every
/// frame); false for another type (GL_INVALID_ENUM).
///
/// # Safety
/// `indices` is NULL or holds `count` indices of `type_`.
unsafe fn read_indices(
    out: &mut Vec<u32>,
    count: GLsizei,
    type_: GLenum,
    indices: *const c_void,
) -> bool {
    out.clear();
    if !matches!(
        type_,
        GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT
    ) {
        return false;
    }
    if indices.is_null() {
        return true;
    }
    let n = (count.max(0) as usize).min(MAX_ARRAY_DRAW);
    // SAFETY: as the caller promises.
    unsafe {
        match type_ {
            GL_UNSIGNED_BYTE => {
                out.extend((0..n).map(|k| indices.cast::<u8>().add(k).read_unaligned() as u32))
            }
            GL_UNSIGNED_SHORT => {
                out.extend((0..n).map(|k| indices.cast::<u16>().add(k).read_unaligned() as u32))
            }
            _ => out.extend((0..n).map(|k| indices.cast::<u32>().add(k).read_unaligned())),
        }
    }
    true
}

/// Draws the array elements named by `count` indices.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    type_: GLenum,
    indices: *const c_void,
) {
    with_current("glDrawElements", |c| {
        if !c.check_array_draw(mode, count) {
            return;
        }
        let mut d = c.take_distinct_elements();
        // SAFETY: the caller passes `count` indices of `type_`.
        if unsafe { read_indices(&mut d.indices, count, type_, indices) } {
            // SAFETY: the caller's arrays hold every element the indices name.
            unsafe { draw_indexed(c, mode, &mut d) }
        } else {
            c.report_invalid_enum()
        }
        c.return_distinct_elements(d);
    })
}

/// glDrawElements with the promise that every index is in start..=end.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const c_void,
) {
    if end < start {
        with_current("glDrawRangeElements", |c| c.report_invalid_value());
        return;
    }
    // SAFETY: the caller passes what glDrawElements takes.
    unsafe { glDrawElements(mode, count, type_, indices) }
}

// ---- Rectangles (GL 1.5 §2.9) --------------------------------------------------------
/// Draws a rectangle.
#[unsafe(no_mangle)]
pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) {
    with_current("glRects", |c| {
        c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
    })
}

/// Draws a rectangle from two corner arrays of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) {
    // SAFETY: the caller passes NULL or 2 readable values for each corner.
    let (a, b) = unsafe { (read_array::<GLshort, 2>(v1), read_array::<GLshort, 2>(v2)) };
    if let (Some(a), Some(b)) = (a, b) {
        with_current("glRectsv", |c| {
            c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32)
        })
    }
}
/// Draws a rectangle.
#[unsafe(no_mangle)]
pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) {
    with_current("glRecti", |c| {
        c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
    })
}

/// Draws a rectangle from two corner arrays of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) {
    // SAFETY: the caller passes NULL or 2 readable values for each corner.
    let (a, b) = unsafe { (read_array::<GLint, 2>(v1), read_array::<GLint, 2>(v2)) };
    if let (Some(a), Some(b)) = (a, b) {
        with_current("glRectiv", |c| {
            c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32)
        })
    }
}
/// Draws a rectangle.
#[unsafe(no_mangle)]
pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) {
    with_current("glRectf", |c| c.rect(x1, y1, x2, y2))
}

/// Draws a rectangle from two corner arrays of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) {
    // SAFETY: the caller passes NULL or 2 readable values for each corner.
    let (a, b) = unsafe { (read_array::<GLfloat, 2>(v1), read_array::<GLfloat, 2>(v2)) };
    if let (Some(a), Some(b)) = (a, b) {
        with_current("glRectfv", |c| c.rect(a[0], a[1], b[0], b[1]))
    }
}
/// Draws a rectangle.
#[unsafe(no_mangle)]
pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) {
    with_current("glRectd", |c| {
        c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32)
    })
}

/// Draws a rectangle from two corner arrays of 2 values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) {
    // SAFETY: the caller passes NULL or 2 readable values for each corner.
    let (a, b) = unsafe { (read_array::<GLdouble, 2>(v1), read_array::<GLdouble, 2>(v2)) };
    if let (Some(a), Some(b)) = (a, b) {
        with_current("glRectdv", |c| {
            c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32)
        })
    }
}

// ---- The attribute stack (GL 1.5 §6.1.14) --------------------------------------------

/// Saves the attribute groups in `mask`.
#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    with_current("glPushAttrib", |c| c.push_attrib(mask))
}

/// Restores the attribute groups saved by the matching glPushAttrib.
#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    with_current("glPopAttrib", |c| c.pop_attrib())
}

/// Sets the line stipple pattern and its repeat factor.
#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    with_current("glLineStipple", |c| c.line_stipple(factor, pattern))
}

/// Sets the polygon stipple pattern from a 32 x 32 bitmap (read with the unpack state).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    if mask.is_null() {
        return;
    }
    with_current("glPolygonStipple", |c| {
        let len = c.bitmap_len(32, 32);
        // SAFETY: the caller passes a 32 x 32 bitmap laid out as the unpack state says,
        // which is `len` bytes (GL 1.5 §3.5.6).
        let data = unsafe { std::slice::from_raw_parts(mask, len) };
        c.polygon_stipple(data)
    })
}

/// Returns the polygon stipple pattern as 128 bytes (four per row, bottom row first).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    if let Some(p) = with_current("glGetPolygonStipple", |c| c.get_polygon_stipple()) {
        // SAFETY: the caller passes NULL or room for 128 bytes.
        unsafe { write_array(mask, p) }
    }
}

// ---- Blending (GL 1.5 §4.1.8) --------------------------------------------------------

/// Sets the source and destination blend factors.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    with_current("glBlendFunc", |c| c.blend_func(sfactor, dfactor))
}

/// Sets the blend equation.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_current("glBlendEquation", |c| c.blend_equation(mode))
}

/// Sets the constant blend colour.
#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_current("glBlendColor", |c| c.blend_color(red, green, blue, alpha))
}

// ---- The stencil test (GL 1.5 §4.1.5) ------------------------------------------------

/// Sets the stencil comparison, reference value and mask.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    with_current("glStencilFunc", |c| c.stencil_func(func, ref_, mask))
}

/// Sets what stencil fail, depth fail and depth pass do to the stencil buffer.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    with_current("glStencilOp", |c| c.stencil_op(fail, zfail, zpass))
}

/// Sets which stencil bits are written.
#[unsafe(no_mangle)]
pub extern "C" fn glStencilMask(mask: GLuint) {
    with_current("glStencilMask", |c| c.stencil_mask(mask))
}

/// Sets the value glClear writes into the stencil buffer.
#[unsafe(no_mangle)]
pub extern "C" fn glClearStencil(s: GLint) {
    with_current("glClearStencil", |c| c.clear_stencil(s))
}

// ---- Drawing pixels (GL 1.5 §3.6.4) --------------------------------------------------

/// Draws an image at the raster position (GL_RGB, GL_RGBA, GL_LUMINANCE,
/// GL_LUMINANCE_ALPHA; GL_UNSIGNED_BYTE).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const c_void,
) {
    with_current("glDrawPixels", |c| {
        let len = c.draw_pixels_len(width, height, format, type_);
        let data: &[u8] = if pixels.is_null() || len == 0 || len > isize::MAX as usize {
            &[]
        } else {
            // SAFETY: the caller passes an image of the size the arguments and the unpack
            // parameters describe, which is `len` bytes (GL 1.5 §3.6.4).
            unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), len) }
        };
        c.draw_pixels(width, height, format, type_, data)
    })
}

/// Sets the zoom factors of glDrawPixels.
#[unsafe(no_mangle)]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    with_current("glPixelZoom", |c| c.pixel_zoom(xfactor, yfactor))
}

/// Sets the alpha test's comparison and reference value.
#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    with_current("glAlphaFunc", |c| c.alpha_func(func, ref_))
}

// ---- Fog (GL 1.5 §3.10) --------------------------------------------------------------

/// The number of values glFog{f,i}v reads for `pname`.
fn fog_count(pname: GLenum) -> usize {
    if pname == GL_FOG_COLOR { 4 } else { 1 }
}

/// Sets a single-valued fog parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    with_current("glFogf", |c| {
        if pname == GL_FOG_COLOR {
            c.report_invalid_enum();
        } else {
            c.fog(pname, &[param])
        }
    })
}

/// Sets a single-valued fog parameter from an integer.
#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    glFogf(pname, param as GLfloat)
}

/// Sets a fog parameter from an array (four values for GL_FOG_COLOR).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    let n = fog_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        with_current("glFogfv", |c| c.fog(pname, &v[..n]))
    }
}

/// Sets a fog parameter from an integer array (colours map [-2^31, 2^31-1] to [-1, 1]).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    let n = fog_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        let f: Vec<f32> = if pname == GL_FOG_COLOR {
            v[..n].iter().map(|&x| cc::from_i32(x)).collect()
        } else {
            v[..n].iter().map(|&x| x as f32).collect()
        };
        with_current("glFogiv", |c| c.fog(pname, &f))
    }
}

// ---- User clip planes (GL 1.5 §2.12) -------------------------------------------------

/// Sets a user clip plane (in object coordinates; kept in eye coordinates).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    // SAFETY: the caller passes NULL or 4 readable values.
    if let Some(e) = unsafe { read_array::<GLdouble, 4>(equation) } {
        with_current("glClipPlane", |c| c.clip_plane(plane, e))
    }
}

/// Returns a user clip plane's eye-space equation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    if let Some(e) = with_current("glGetClipPlane", |c| c.get_clip_plane(plane)) {
        // SAFETY: the caller passes NULL or room for 4 values.
        unsafe { write_array(equation, e) }
    }
}

// ---- litgl extensions ---------------------------------------------------------------

/// Writes the current context's colour buffer to a PNG file at `path`, top row first.
/// Draws everything pending first. Returns GL_TRUE on success; GL_FALSE with no current
/// context, a NULL or non-UTF-8 path, or when the file cannot be written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn litglWritePNG(path: *const c_char) -> GLboolean {
    if path.is_null() {
        return 0;
    }
    // SAFETY: the caller passes a NUL-terminated string.
    let path = unsafe { std::ffi::CStr::from_ptr(path) };
    let Ok(path) = path.to_str() else {
        return 0;
    };
    with_current("litglWritePNG", |c| {
        match c.write_png(std::path::Path::new(path)) {
            Ok(()) => 1,
            Err(e) => {
                eprintln!("litglWritePNG: {e}");
                0
            }
        }
    })
}

// ---- Lighting (GL 1.5 §2.14) ----------------------------------------------------------

/// Reads the `n` values a parameter name takes from a C array, or None for NULL.
///
/// # Safety
/// `p` is NULL or points to at least `n` values (`n` is at most 4).
unsafe fn read_params<T: Copy + Default>(p: *const T, n: usize) -> Option<[T; 4]> {
    if p.is_null() {
        return None;
    }
    let mut out = [T::default(); 4];
    for (i, o) in out.iter_mut().enumerate().take(n.min(4)) {
        // SAFETY: the caller promises `n` readable values.
        *o = unsafe { p.add(i).read_unaligned() };
    }
    Some(out)
}

/// Sets a single-valued light parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    with_current("glLightf", |c| c.light_scalar(light, pname, param))
}

/// Sets a single-valued light parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    with_current("glLighti", |c| c.light_scalar(light, pname, param as f32))
}

/// Sets a light parameter from an array.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    let n = crate::state::lighting::light_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        with_current("glLightfv", |c| c.light(light, pname, &v[..n]))
    }
}

/// Sets a light parameter from an integer array (colours map [-2^31, 2^31-1] to [-1, 1]).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    let n = crate::state::lighting::light_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        let color = crate::state::lighting::light_param_is_color(pname);
        let f = v.map(|i| if color { cc::from_i32(i) } else { i as f32 });
        with_current("glLightiv", |c| c.light(light, pname, &f[..n]))
    }
}

/// Writes a light parameter as floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current("glGetLightfv", |c| c.get_light(light, pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_f64().iter().map(|&f| f as f32)) }
    }
}

/// Writes a light parameter as integers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current("glGetLightiv", |c| c.get_light(light, pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_ints()) }
    }
}

/// Sets a single-valued light-model parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    with_current("glLightModelf", |c| c.light_model(pname, &[param]))
}

/// Sets a single-valued light-model parameter.
#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    with_current("glLightModeli", |c| c.light_model(pname, &[param as f32]))
}

/// Sets a light-model parameter from an array.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    let n = crate::state::lighting::light_model_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        with_current("glLightModelfv", |c| c.light_model(pname, &v[..n]))
    }
}

/// Sets a light-model parameter from an integer array (the ambient colour maps
/// [-2^31, 2^31-1] to [-1, 1]).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    let n = crate::state::lighting::light_model_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        let color = pname == crate::consts::GL_LIGHT_MODEL_AMBIENT;
        let f = v.map(|i| if color { cc::from_i32(i) } else { i as f32 });
        with_current("glLightModeliv", |c| c.light_model(pname, &f[..n]))
    }
}

/// Sets GL_SHININESS.
#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    with_current("glMaterialf", |c| c.material_scalar(face, pname, param))
}

/// Sets GL_SHININESS.
#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    with_current("glMateriali", |c| {
        c.material_scalar(face, pname, param as f32)
    })
}

/// Sets a material parameter from an array.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    let n = crate::state::lighting::material_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        with_current("glMaterialfv", |c| c.material(face, pname, &v[..n]))
    }
}

/// Sets a material parameter from an integer array (colours map [-2^31, 2^31-1] to
/// [-1, 1]).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    let n = crate::state::lighting::material_param_count(pname);
    // SAFETY: the caller passes NULL or as many values as `pname` takes.
    if let Some(v) = unsafe { read_params(params, n) } {
        // Colours are normalized; the shininess and the colour indexes are not.
        let color = !matches!(
            pname,
            crate::consts::GL_SHININESS | crate::consts::GL_COLOR_INDEXES
        );
        let f = v.map(|i| if color { cc::from_i32(i) } else { i as f32 });
        with_current("glMaterialiv", |c| c.material(face, pname, &f[..n]))
    }
}

/// Writes a material parameter of GL_FRONT or GL_BACK as floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    if let Some(v) = with_current("glGetMaterialfv", |c| c.get_material(face, pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_f64().iter().map(|&f| f as f32)) }
    }
}

/// Writes a material parameter of GL_FRONT or GL_BACK as integers.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current("glGetMaterialiv", |c| c.get_material(face, pname)) {
        // SAFETY: the caller passes NULL or room for every value of `pname`.
        unsafe { write_array(params, v.as_ints()) }
    }
}

/// Selects which material parameters track the current colour.
#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    with_current("glColorMaterial", |c| c.color_material(face, mode))
}

// ---- Faces and polygons (GL 1.5 §3.5) -------------------------------------------------

/// Selects which faces culling removes.
#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_current("glCullFace", |c| c.cull_face(mode))
}

/// Selects which winding faces the viewer.
#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_current("glFrontFace", |c| c.front_face(mode))
}

/// Selects how front or back polygons are drawn: points, edges or filled.
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    with_current("glPolygonMode", |c| c.polygon_mode(face, mode))
}

/// Sets the depth offset of polygons.
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    with_current("glPolygonOffset", |c| c.polygon_offset(factor, units))
}
