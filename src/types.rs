//! The C types of the GL API (GL 1.5 §2.4, table 2.2), spelled as the C headers spell them.
//!
//! They live in the core rather than in `ffi` because the core's entry points take the raw
//! GL values (enums, sizes) exactly as C passes them, and validate them there.

use std::os::raw::{c_double, c_float, c_int, c_schar, c_short, c_uchar, c_uint, c_ushort};

/// An enumerated GL value.
pub type GLenum = c_uint;
/// GL_TRUE or GL_FALSE.
pub type GLboolean = c_uchar;
/// A set of bits, e.g. the mask of glClear.
pub type GLbitfield = c_uint;
/// A signed 8-bit integer.
pub type GLbyte = c_schar;
/// A signed 16-bit integer.
pub type GLshort = c_short;
/// A signed 32-bit integer.
pub type GLint = c_int;
/// An unsigned 8-bit integer.
pub type GLubyte = c_uchar;
/// An unsigned 16-bit integer.
pub type GLushort = c_ushort;
/// An unsigned 32-bit integer.
pub type GLuint = c_uint;
/// A non-negative size or count.
pub type GLsizei = c_int;
/// A single-precision float.
pub type GLfloat = c_float;
/// A single-precision float clamped to [0, 1] where it is used.
pub type GLclampf = c_float;
/// A double-precision float.
pub type GLdouble = c_double;
/// A double-precision float clamped to [0, 1] where it is used.
pub type GLclampd = c_double;
