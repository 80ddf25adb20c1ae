//! GLU 1.3 as Mesa's libGLU 9.0 computes it: the matrix helpers (gluPerspective,
//! gluLookAt, gluOrtho2D, gluPickMatrix), gluProject / gluUnProject / gluUnProject4, the
//! strings of gluErrorString / gluGetString / gluCheckExtension, the GLU constants, and the
//! quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk).
//!
//! Everything here is meant to reproduce libGLU 9.0.x bit for bit, so every computation
//! keeps libGLU's precision (which intermediate values are `float` and which are `double`
//! in its C code) and its operation order. Where libGLU reads a value it never computed
//! (an uninitialised stack array, see [`Quadric`]), this module uses the value libGLU
//! evidently meant, and says so.
//!
//! The matrix helpers do not touch any GL state: each returns the arguments of the GL
//! calls libGLU would make, and documents which calls (`glMultMatrixd`, `glMultMatrixf`
//! plus `glTranslated`, `glOrtho`, `glTranslatef` plus `glScalef`), so that a context can
//! make the very same calls. The quadrics draw through a [`GeometrySink`], with the same
//! glBegin / glNormal3f / glTexCoord2f / glVertex3f calls, in the same order, as libGLU.
//!
//! Nothing here panics, whatever the input (NaN, infinities, negative or huge counts).

use std::ffi::CStr;

use crate::consts::{GL_LINE_STRIP, GL_POINTS, GL_QUAD_STRIP, GL_TRIANGLE_FAN};
use crate::geometry::GeometrySink;
use crate::types::{GLdouble, GLenum, GLint};

// ---------------------------------------------------------------------------------------
// Constants (values from GL/glu.h of libGLU 9.0)
// ---------------------------------------------------------------------------------------

/// GLU_EXT_object_space_tess is in this GLU.
pub const GLU_EXT_OBJECT_SPACE_TESS: GLint = 1;
/// GLU_EXT_nurbs_tessellator is in this GLU.
pub const GLU_EXT_NURBS_TESSELLATOR: GLint = 1;

/// Boolean false.
pub const GLU_FALSE: GLint = 0;
/// Boolean true.
pub const GLU_TRUE: GLint = 1;

/// The GLU 1.1 interface is present.
pub const GLU_VERSION_1_1: GLint = 1;
/// The GLU 1.2 interface is present.
pub const GLU_VERSION_1_2: GLint = 1;
/// The GLU 1.3 interface is present.
pub const GLU_VERSION_1_3: GLint = 1;

/// gluGetString: the version.
pub const GLU_VERSION: GLenum = 100800;
/// gluGetString: the extensions.
pub const GLU_EXTENSIONS: GLenum = 100801;

/// Error: an enum argument is not one of the accepted values.
pub const GLU_INVALID_ENUM: GLenum = 100900;
/// Error: a numeric argument is out of range.
pub const GLU_INVALID_VALUE: GLenum = 100901;
/// Error: out of memory.
pub const GLU_OUT_OF_MEMORY: GLenum = 100902;
/// Error: the GL is too old for the call.
pub const GLU_INCOMPATIBLE_GL_VERSION: GLenum = 100903;
/// Error: the call is not allowed in the current state.
pub const GLU_INVALID_OPERATION: GLenum = 100904;

/// NURBS display mode: outline polygons.
pub const GLU_OUTLINE_POLYGON: GLenum = 100240;
/// NURBS display mode: outline patches.
pub const GLU_OUTLINE_PATCH: GLenum = 100241;

/// NURBS callback: error.
pub const GLU_NURBS_ERROR: GLenum = 100103;
/// Quadric / NURBS / tessellator callback: error.
pub const GLU_ERROR: GLenum = 100103;
/// NURBS callback: begin.
pub const GLU_NURBS_BEGIN: GLenum = 100164;
/// NURBS callback: begin (EXT name).
pub const GLU_NURBS_BEGIN_EXT: GLenum = 100164;
/// NURBS callback: vertex.
pub const GLU_NURBS_VERTEX: GLenum = 100165;
/// NURBS callback: vertex (EXT name).
pub const GLU_NURBS_VERTEX_EXT: GLenum = 100165;
/// NURBS callback: normal.
pub const GLU_NURBS_NORMAL: GLenum = 100166;
/// NURBS callback: normal (EXT name).
pub const GLU_NURBS_NORMAL_EXT: GLenum = 100166;
/// NURBS callback: colour.
pub const GLU_NURBS_COLOR: GLenum = 100167;
/// NURBS callback: colour (EXT name).
pub const GLU_NURBS_COLOR_EXT: GLenum = 100167;
/// NURBS callback: texture coordinate.
pub const GLU_NURBS_TEXTURE_COORD: GLenum = 100168;
/// NURBS callback: texture coordinate (EXT name).
pub const GLU_NURBS_TEX_COORD_EXT: GLenum = 100168;
/// NURBS callback: end.
pub const GLU_NURBS_END: GLenum = 100169;
/// NURBS callback: end (EXT name).
pub const GLU_NURBS_END_EXT: GLenum = 100169;
/// NURBS callback: begin, with user data.
pub const GLU_NURBS_BEGIN_DATA: GLenum = 100170;
/// NURBS callback: begin, with user data (EXT name).
pub const GLU_NURBS_BEGIN_DATA_EXT: GLenum = 100170;
/// NURBS callback: vertex, with user data.
pub const GLU_NURBS_VERTEX_DATA: GLenum = 100171;
/// NURBS callback: vertex, with user data (EXT name).
pub const GLU_NURBS_VERTEX_DATA_EXT: GLenum = 100171;
/// NURBS callback: normal, with user data.
pub const GLU_NURBS_NORMAL_DATA: GLenum = 100172;
/// NURBS callback: normal, with user data (EXT name).
pub const GLU_NURBS_NORMAL_DATA_EXT: GLenum = 100172;
/// NURBS callback: colour, with user data.
pub const GLU_NURBS_COLOR_DATA: GLenum = 100173;
/// NURBS callback: colour, with user data (EXT name).
pub const GLU_NURBS_COLOR_DATA_EXT: GLenum = 100173;
/// NURBS callback: texture coordinate, with user data.
pub const GLU_NURBS_TEXTURE_COORD_DATA: GLenum = 100174;
/// NURBS callback: texture coordinate, with user data (EXT name).
pub const GLU_NURBS_TEX_COORD_DATA_EXT: GLenum = 100174;
/// NURBS callback: end, with user data.
pub const GLU_NURBS_END_DATA: GLenum = 100175;
/// NURBS callback: end, with user data (EXT name).
pub const GLU_NURBS_END_DATA_EXT: GLenum = 100175;

/// NURBS error 1.
pub const GLU_NURBS_ERROR1: GLenum = 100251;
/// NURBS error 2.
pub const GLU_NURBS_ERROR2: GLenum = 100252;
/// NURBS error 3.
pub const GLU_NURBS_ERROR3: GLenum = 100253;
/// NURBS error 4.
pub const GLU_NURBS_ERROR4: GLenum = 100254;
/// NURBS error 5.
pub const GLU_NURBS_ERROR5: GLenum = 100255;
/// NURBS error 6.
pub const GLU_NURBS_ERROR6: GLenum = 100256;
/// NURBS error 7.
pub const GLU_NURBS_ERROR7: GLenum = 100257;
/// NURBS error 8.
pub const GLU_NURBS_ERROR8: GLenum = 100258;
/// NURBS error 9.
pub const GLU_NURBS_ERROR9: GLenum = 100259;
/// NURBS error 10.
pub const GLU_NURBS_ERROR10: GLenum = 100260;
/// NURBS error 11.
pub const GLU_NURBS_ERROR11: GLenum = 100261;
/// NURBS error 12.
pub const GLU_NURBS_ERROR12: GLenum = 100262;
/// NURBS error 13.
pub const GLU_NURBS_ERROR13: GLenum = 100263;
/// NURBS error 14.
pub const GLU_NURBS_ERROR14: GLenum = 100264;
/// NURBS error 15.
pub const GLU_NURBS_ERROR15: GLenum = 100265;
/// NURBS error 16.
pub const GLU_NURBS_ERROR16: GLenum = 100266;
/// NURBS error 17.
pub const GLU_NURBS_ERROR17: GLenum = 100267;
/// NURBS error 18.
pub const GLU_NURBS_ERROR18: GLenum = 100268;
/// NURBS error 19.
pub const GLU_NURBS_ERROR19: GLenum = 100269;
/// NURBS error 20.
pub const GLU_NURBS_ERROR20: GLenum = 100270;
/// NURBS error 21.
pub const GLU_NURBS_ERROR21: GLenum = 100271;
/// NURBS error 22.
pub const GLU_NURBS_ERROR22: GLenum = 100272;
/// NURBS error 23.
pub const GLU_NURBS_ERROR23: GLenum = 100273;
/// NURBS error 24.
pub const GLU_NURBS_ERROR24: GLenum = 100274;
/// NURBS error 25.
pub const GLU_NURBS_ERROR25: GLenum = 100275;
/// NURBS error 26.
pub const GLU_NURBS_ERROR26: GLenum = 100276;
/// NURBS error 27.
pub const GLU_NURBS_ERROR27: GLenum = 100277;
/// NURBS error 28.
pub const GLU_NURBS_ERROR28: GLenum = 100278;
/// NURBS error 29.
pub const GLU_NURBS_ERROR29: GLenum = 100279;
/// NURBS error 30.
pub const GLU_NURBS_ERROR30: GLenum = 100280;
/// NURBS error 31.
pub const GLU_NURBS_ERROR31: GLenum = 100281;
/// NURBS error 32.
pub const GLU_NURBS_ERROR32: GLenum = 100282;
/// NURBS error 33.
pub const GLU_NURBS_ERROR33: GLenum = 100283;
/// NURBS error 34.
pub const GLU_NURBS_ERROR34: GLenum = 100284;
/// NURBS error 35.
pub const GLU_NURBS_ERROR35: GLenum = 100285;
/// NURBS error 36.
pub const GLU_NURBS_ERROR36: GLenum = 100286;
/// NURBS error 37.
pub const GLU_NURBS_ERROR37: GLenum = 100287;

/// NURBS property: load the matrices from the GL.
pub const GLU_AUTO_LOAD_MATRIX: GLenum = 100200;
/// NURBS property: culling.
pub const GLU_CULLING: GLenum = 100201;
/// NURBS property: sampling tolerance.
pub const GLU_SAMPLING_TOLERANCE: GLenum = 100203;
/// NURBS property: display mode.
pub const GLU_DISPLAY_MODE: GLenum = 100204;
/// NURBS property: parametric tolerance.
pub const GLU_PARAMETRIC_TOLERANCE: GLenum = 100202;
/// NURBS property: sampling method.
pub const GLU_SAMPLING_METHOD: GLenum = 100205;
/// NURBS property: u step.
pub const GLU_U_STEP: GLenum = 100206;
/// NURBS property: v step.
pub const GLU_V_STEP: GLenum = 100207;
/// NURBS property: mode.
pub const GLU_NURBS_MODE: GLenum = 100160;
/// NURBS property: mode (EXT name).
pub const GLU_NURBS_MODE_EXT: GLenum = 100160;
/// NURBS mode: tessellate only.
pub const GLU_NURBS_TESSELLATOR: GLenum = 100161;
/// NURBS mode: tessellate only (EXT name).
pub const GLU_NURBS_TESSELLATOR_EXT: GLenum = 100161;
/// NURBS mode: render.
pub const GLU_NURBS_RENDERER: GLenum = 100162;
/// NURBS mode: render (EXT name).
pub const GLU_NURBS_RENDERER_EXT: GLenum = 100162;

/// NURBS sampling method: object-space parametric error.
pub const GLU_OBJECT_PARAMETRIC_ERROR: GLenum = 100208;
/// NURBS sampling method: object-space parametric error (EXT name).
pub const GLU_OBJECT_PARAMETRIC_ERROR_EXT: GLenum = 100208;
/// NURBS sampling method: object-space path length.
pub const GLU_OBJECT_PATH_LENGTH: GLenum = 100209;
/// NURBS sampling method: object-space path length (EXT name).
pub const GLU_OBJECT_PATH_LENGTH_EXT: GLenum = 100209;
/// NURBS sampling method: path length.
pub const GLU_PATH_LENGTH: GLenum = 100215;
/// NURBS sampling method: parametric error.
pub const GLU_PARAMETRIC_ERROR: GLenum = 100216;
/// NURBS sampling method: domain distance.
pub const GLU_DOMAIN_DISTANCE: GLenum = 100217;

/// NURBS trim curve type: 2D.
pub const GLU_MAP1_TRIM_2: GLenum = 100210;
/// NURBS trim curve type: 3D (homogeneous).
pub const GLU_MAP1_TRIM_3: GLenum = 100211;

/// Quadric draw style: points.
pub const GLU_POINT: GLenum = 100010;
/// Quadric draw style: lines.
pub const GLU_LINE: GLenum = 100011;
/// Quadric draw style: filled polygons.
pub const GLU_FILL: GLenum = 100012;
/// Quadric draw style: silhouette lines.
pub const GLU_SILHOUETTE: GLenum = 100013;

/// Quadric normals: one per vertex.
pub const GLU_SMOOTH: GLenum = 100000;
/// Quadric normals: one per face.
pub const GLU_FLAT: GLenum = 100001;
/// Quadric normals: none.
pub const GLU_NONE: GLenum = 100002;

/// Quadric orientation: normals point outwards.
pub const GLU_OUTSIDE: GLenum = 100020;
/// Quadric orientation: normals point inwards.
pub const GLU_INSIDE: GLenum = 100021;

/// Tessellator callback: begin.
pub const GLU_TESS_BEGIN: GLenum = 100100;
/// Tessellator callback: begin (GLU 1.1 name).
pub const GLU_BEGIN: GLenum = 100100;
/// Tessellator callback: vertex.
pub const GLU_TESS_VERTEX: GLenum = 100101;
/// Tessellator callback: vertex (GLU 1.1 name).
pub const GLU_VERTEX: GLenum = 100101;
/// Tessellator callback: end.
pub const GLU_TESS_END: GLenum = 100102;
/// Tessellator callback: end (GLU 1.1 name).
pub const GLU_END: GLenum = 100102;
/// Tessellator callback: error.
pub const GLU_TESS_ERROR: GLenum = 100103;
/// Tessellator callback: edge flag.
pub const GLU_TESS_EDGE_FLAG: GLenum = 100104;
/// Tessellator callback: edge flag (GLU 1.1 name).
pub const GLU_EDGE_FLAG: GLenum = 100104;
/// Tessellator callback: combine.
pub const GLU_TESS_COMBINE: GLenum = 100105;
/// Tessellator callback: begin, with polygon data.
pub const GLU_TESS_BEGIN_DATA: GLenum = 100106;
/// Tessellator callback: vertex, with polygon data.
pub const GLU_TESS_VERTEX_DATA: GLenum = 100107;
/// Tessellator callback: end, with polygon data.
pub const GLU_TESS_END_DATA: GLenum = 100108;
/// Tessellator callback: error, with polygon data.
pub const GLU_TESS_ERROR_DATA: GLenum = 100109;
/// Tessellator callback: edge flag, with polygon data.
pub const GLU_TESS_EDGE_FLAG_DATA: GLenum = 100110;
/// Tessellator callback: combine, with polygon data.
pub const GLU_TESS_COMBINE_DATA: GLenum = 100111;

/// GLU 1.1 tessellator contour type: clockwise.
pub const GLU_CW: GLenum = 100120;
/// GLU 1.1 tessellator contour type: counter-clockwise.
pub const GLU_CCW: GLenum = 100121;
/// GLU 1.1 tessellator contour type: interior.
pub const GLU_INTERIOR: GLenum = 100122;
/// GLU 1.1 tessellator contour type: exterior.
pub const GLU_EXTERIOR: GLenum = 100123;
/// GLU 1.1 tessellator contour type: unknown.
pub const GLU_UNKNOWN: GLenum = 100124;

/// Tessellator property: winding rule.
pub const GLU_TESS_WINDING_RULE: GLenum = 100140;
/// Tessellator property: boundary only.
pub const GLU_TESS_BOUNDARY_ONLY: GLenum = 100141;
/// Tessellator property: tolerance.
pub const GLU_TESS_TOLERANCE: GLenum = 100142;

/// Tessellator error 1.
pub const GLU_TESS_ERROR1: GLenum = 100151;
/// Tessellator error 2.
pub const GLU_TESS_ERROR2: GLenum = 100152;
/// Tessellator error 3.
pub const GLU_TESS_ERROR3: GLenum = 100153;
/// Tessellator error 4.
pub const GLU_TESS_ERROR4: GLenum = 100154;
/// Tessellator error 5.
pub const GLU_TESS_ERROR5: GLenum = 100155;
/// Tessellator error 6.
pub const GLU_TESS_ERROR6: GLenum = 100156;
/// Tessellator error 7 (no string: gluErrorString returns NULL for it).
pub const GLU_TESS_ERROR7: GLenum = 100157;
/// Tessellator error 8 (no string: gluErrorString returns NULL for it).
pub const GLU_TESS_ERROR8: GLenum = 100158;
/// Tessellator error: gluTessBeginPolygon missing.
pub const GLU_TESS_MISSING_BEGIN_POLYGON: GLenum = 100151;
/// Tessellator error: gluTessBeginContour missing.
pub const GLU_TESS_MISSING_BEGIN_CONTOUR: GLenum = 100152;
/// Tessellator error: gluTessEndPolygon missing.
pub const GLU_TESS_MISSING_END_POLYGON: GLenum = 100153;
/// Tessellator error: gluTessEndContour missing.
pub const GLU_TESS_MISSING_END_CONTOUR: GLenum = 100154;
/// Tessellator error: a coordinate is larger than GLU_TESS_MAX_COORD.
pub const GLU_TESS_COORD_TOO_LARGE: GLenum = 100155;
/// Tessellator error: a combine callback is needed.
pub const GLU_TESS_NEED_COMBINE_CALLBACK: GLenum = 100156;

/// Winding rule: odd.
pub const GLU_TESS_WINDING_ODD: GLenum = 100130;
/// Winding rule: non-zero.
pub const GLU_TESS_WINDING_NONZERO: GLenum = 100131;
/// Winding rule: positive.
pub const GLU_TESS_WINDING_POSITIVE: GLenum = 100132;
/// Winding rule: negative.
pub const GLU_TESS_WINDING_NEGATIVE: GLenum = 100133;
/// Winding rule: absolute value at least two.
pub const GLU_TESS_WINDING_ABS_GEQ_TWO: GLenum = 100134;

/// The largest coordinate the tessellator accepts.
pub const GLU_TESS_MAX_COORD: GLdouble = 1.0e150;

// ---------------------------------------------------------------------------------------
// Strings: gluErrorString, gluGetString, gluCheckExtension
// ---------------------------------------------------------------------------------------
//
// The texts are stored with their terminating NUL, so that the C entry points can return
// pointers to them directly (the `_c` functions); the `&str` functions return them
// without it.

/// The errors gluErrorString looks up first, in libGLU's order: the GL errors, then the
/// GLU errors. (libGLU knows GL_INVALID_FRAMEBUFFER_OPERATION too.)
pub const ERROR_STRINGS: &[(GLenum, &str)] = &[
    (0x0000, "no error\0"),
    (0x0500, "invalid enumerant\0"),
    (0x0501, "invalid value\0"),
    (0x0502, "invalid operation\0"),
    (0x0503, "stack overflow\0"),
    (0x0504, "stack underflow\0"),
    (0x0505, "out of memory\0"),
    (0x8031, "table too large\0"),
    (0x0506, "invalid framebuffer operation\0"),
    (GLU_INVALID_ENUM, "invalid enumerant\0"),
    (GLU_INVALID_VALUE, "invalid value\0"),
    (GLU_OUT_OF_MEMORY, "out of memory\0"),
    (GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version\0"),
    (GLU_INVALID_OPERATION, "invalid operation\0"),
];

/// The texts of GLU_NURBS_ERROR1 ..= GLU_NURBS_ERROR37, spelled as libGLU spells them
/// (typos included: "encounteed").
pub const NURBS_ERROR_STRINGS: [&str; 37] = [
    "spline order un-supported\0",
    "too few knots\0",
    "valid knot range is empty\0",
    "decreasing knot sequence knot\0",
    "knot multiplicity greater than order of spline\0",
    "gluEndCurve() must follow gluBeginCurve()\0",
    "gluBeginCurve() must precede gluEndCurve()\0",
    "missing or extra geometric data\0",
    "can't draw piecewise linear trimming curves\0",
    "missing or extra domain data\0",
    "missing or extra domain data\0",
    "gluEndTrim() must precede gluEndSurface()\0",
    "gluBeginSurface() must precede gluEndSurface()\0",
    "curve of improper type passed as trim curve\0",
    "gluBeginSurface() must precede gluBeginTrim()\0",
    "gluEndTrim() must follow gluBeginTrim()\0",
    "gluBeginTrim() must precede gluEndTrim()\0",
    "invalid or missing trim curve\0",
    "gluBeginTrim() must precede gluPwlCurve()\0",
    "piecewise linear trimming curve referenced twice\0",
    "piecewise linear trimming curve and nurbs curve mixed\0",
    "improper usage of trim data type\0",
    "nurbs curve referenced twice\0",
    "nurbs curve and piecewise linear trimming curve mixed\0",
    "nurbs surface referenced twice\0",
    "invalid property\0",
    "gluEndSurface() must follow gluBeginSurface()\0",
    "intersecting or misoriented trim curves\0",
    "intersecting trim curves\0",
    "UNUSED\0",
    "unconnected trim curves\0",
    "unknown knot error\0",
    "negative vertex count encountered\0",
    "negative byte-stride encounteed\0",
    "unknown type descriptor\0",
    "null control point reference\0",
    "duplicate point on piecewise linear trimming curve\0",
];

/// The texts of GLU_TESS_ERROR1 ..= GLU_TESS_ERROR6 (libGLU has none for 7 and 8).
pub const TESS_ERROR_STRINGS: [&str; 6] = [
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()\0",
    "gluTessBeginContour() must precede a gluTessEndContour()\0",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()\0",
    "gluTessEndContour() must follow a gluTessBeginContour()\0",
    "a coordinate is too large\0",
    "need combine callback\0",
];

/// What gluGetString(GLU_VERSION) returns.
pub const VERSION_STRING: &str = "1.3\0";
/// What gluGetString(GLU_EXTENSIONS) returns: libGLU's list, trailing space included.
pub const EXTENSIONS_STRING: &str = "GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess \0";

/// A stored text without its NUL.
fn text(s: &'static str) -> &'static str {
    s.strip_suffix('\0').unwrap_or(s)
}

/// A stored text as a C string (None only if a table entry lacked its NUL).
fn c_text(s: &'static str) -> Option<&'static CStr> {
    CStr::from_bytes_with_nul(s.as_bytes()).ok()
}

/// The stored (NUL-terminated) text of gluErrorString(code).
fn error_text(code: GLenum) -> Option<&'static str> {
    // libGLU searches its GL/GLU table first, then the NURBS and tessellator ranges.
    if let Some(&(_, s)) = ERROR_STRINGS.iter().find(|&&(c, _)| c == code) {
        return Some(s);
    }
    if (GLU_NURBS_ERROR1..=GLU_NURBS_ERROR37).contains(&code) {
        return NURBS_ERROR_STRINGS
            .get((code - GLU_NURBS_ERROR1) as usize)
            .copied();
    }
    if (GLU_TESS_ERROR1..=GLU_TESS_ERROR6).contains(&code) {
        return TESS_ERROR_STRINGS
            .get((code - GLU_TESS_ERROR1) as usize)
            .copied();
    }
    None
}

/// gluErrorString(code): the text libGLU returns, or None where it returns NULL.
pub fn error_string(code: GLenum) -> Option<&'static str> {
    error_text(code).map(text)
}

/// gluErrorString(code) as the NUL-terminated string the C entry point returns.
pub fn error_string_c(code: GLenum) -> Option<&'static CStr> {
    error_text(code).and_then(c_text)
}

/// The stored text of gluGetString(name).
fn get_text(name: GLenum) -> Option<&'static str> {
    match name {
        GLU_VERSION => Some(VERSION_STRING),
        GLU_EXTENSIONS => Some(EXTENSIONS_STRING),
        _ => None,
    }
}

/// gluGetString(name): "1.3" for GLU_VERSION, libGLU's extension list for
/// GLU_EXTENSIONS, None (NULL) for anything else. libGLU reports no error for a bad name.
pub fn get_string(name: GLenum) -> Option<&'static str> {
    get_text(name).map(text)
}

/// gluGetString(name) as the NUL-terminated string the C entry point returns.
pub fn get_string_c(name: GLenum) -> Option<&'static CStr> {
    get_text(name).and_then(c_text)
}

/// gluCheckExtension(name, extensions): whether `name` is one of the words of
/// `extensions` (None for a NULL string). As in libGLU, words are separated by spaces
/// only (a tab is part of a word), and an empty name is never found. Both arguments are
/// the bytes before the terminating NUL.
pub fn check_extension(name: &[u8], extensions: Option<&[u8]>) -> bool {
    match extensions {
        None => false,
        Some(list) => list
            .split(|&b| b == b' ')
            .any(|word| !word.is_empty() && word == name),
    }
}

// ---------------------------------------------------------------------------------------
// Matrices
// ---------------------------------------------------------------------------------------

/// The value of pi libGLU uses (its `__glPi` / `PI`, the double nearest to pi).
const PI: f64 = std::f64::consts::PI;

/// gluPerspective(fovy, aspect, near, far): the matrix libGLU passes to
/// **`glMultMatrixd`** (column-major, 16 doubles), or None where libGLU returns without
/// any GL call: when `far == near`, when sin(fovy/2) is 0, or when `aspect` is 0. (NaN
/// arguments pass those tests, as in libGLU, and give a matrix with NaNs.)
///
/// libGLU works in double throughout: radians = fovy / 2 · π / 180, cotangent =
/// cos / sin of it, then x scale cotangent / aspect, y scale cotangent, z row
/// −(far + near) / (far − near) and −2·near·far / (far − near), w row −1.
pub fn perspective(fovy: f64, aspect: f64, z_near: f64, z_far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = IDENTITY_D;
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    m[15] = 0.0;
    Some(m)
}

/// gluOrtho2D(left, right, bottom, top): the arguments libGLU passes to **`glOrtho`**:
/// `(left, right, bottom, top, -1, 1)`.
pub fn ortho_2d(left: f64, right: f64, bottom: f64, top: f64) -> [f64; 6] {
    [left, right, bottom, top, -1.0, 1.0]
}

/// The two GL calls of gluLookAt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LookAt {
    /// First call **`glMultMatrixf(matrix)`** (column-major, single precision).
    pub matrix: [f32; 16],
    /// Then call **`glTranslated(translation[0], translation[1], translation[2])`**: the
    /// eye position negated, still in double.
    pub translation: [f64; 3],
}

/// gluLookAt(eye, center, up): the matrix for `glMultMatrixf` and the vector for
/// `glTranslated` that libGLU uses (see [`LookAt`]); apply them in that order.
///
/// libGLU works in float: forward = center − eye (each difference taken in double, then
/// rounded), up rounded to float, forward normalised, side = forward × up normalised,
/// up' = side × forward (not normalised). A zero-length vector is left as it is. The rows
/// of the matrix are side, up' and −forward.
pub fn look_at(eye: [f64; 3], center: [f64; 3], up: [f64; 3]) -> LookAt {
    let mut forward = [
        (center[0] - eye[0]) as f32,
        (center[1] - eye[1]) as f32,
        (center[2] - eye[2]) as f32,
    ];
    let up = [up[0] as f32, up[1] as f32, up[2] as f32];
    normalize_f(&mut forward);
    let mut side = cross_f(&forward, &up);
    normalize_f(&mut side);
    let up = cross_f(&side, &forward);

    let mut m = [0.0f32; 16];
    // Column-major: element (row r, column c) is m[c * 4 + r].
    for c in 0..3 {
        m[c * 4] = side[c];
        m[c * 4 + 1] = up[c];
        m[c * 4 + 2] = -forward[c];
    }
    m[15] = 1.0;
    LookAt {
        matrix: m,
        translation: [-eye[0], -eye[1], -eye[2]],
    }
}

/// libGLU's float normalisation: the length is the float square root of the float sum
/// (x² + y²) + z²; a zero length leaves the vector unchanged.
fn normalize_f(v: &mut [f32; 3]) {
    let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if r == 0.0 {
        return;
    }
    for x in v.iter_mut() {
        *x /= r;
    }
}

/// The float cross product a × b, each component a difference of two float products.
fn cross_f(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The two GL calls of gluPickMatrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PickMatrix {
    /// First call **`glTranslatef(translation[0], translation[1], translation[2])`**.
    pub translation: [f32; 3],
    /// Then call **`glScalef(scale[0], scale[1], scale[2])`**.
    pub scale: [f32; 3],
}

/// gluPickMatrix(x, y, width, height, viewport): the `glTranslatef` and `glScalef`
/// arguments libGLU uses (see [`PickMatrix`]), or None where libGLU returns without a GL
/// call (`delta_x <= 0` or `delta_y <= 0`; NaN passes that test as in libGLU).
///
/// libGLU computes in double and rounds each argument to float: translation
/// ((vp\[2\] − 2(x − vp\[0\])) / Δx, (vp\[3\] − 2(y − vp\[1\])) / Δy, 0), scale
/// (vp\[2\] / Δx, vp\[3\] / Δy, 1).
pub fn pick_matrix(
    x: f64,
    y: f64,
    delta_x: f64,
    delta_y: f64,
    viewport: &[GLint; 4],
) -> Option<PickMatrix> {
    if delta_x <= 0.0 || delta_y <= 0.0 {
        return None;
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    Some(PickMatrix {
        translation: [
            ((vw - 2.0 * (x - vx)) / delta_x) as f32,
            ((vh - 2.0 * (y - vy)) / delta_y) as f32,
            0.0,
        ],
        scale: [(vw / delta_x) as f32, (vh / delta_y) as f32, 1.0],
    })
}

const IDENTITY_D: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// m · v for a column-major m, each component summed left to right:
/// `((v0·m[i] + v1·m[4+i]) + v2·m[8+i]) + v3·m[12+i]`.
fn mat_vec(m: &[f64; 16], v: &[f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        *o = v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i];
    }
    out
}

/// The product libGLU forms in gluUnProject from (model, proj): element [i*4+j] is
/// the left-to-right sum over k of a[i*4+k]·b[k*4+j], which for column-major matrices is
/// proj × model.
fn mat_mul(a: &[f64; 16], b: &[f64; 16]) -> [f64; 16] {
    let mut r = [0.0; 16];
    for i in 0..4 {
        for j in 0..4 {
            r[i * 4 + j] = a[i * 4] * b[j]
                + a[i * 4 + 1] * b[4 + j]
                + a[i * 4 + 2] * b[8 + j]
                + a[i * 4 + 3] * b[12 + j];
        }
    }
    r
}

/// The inverse as libGLU computes it (the cofactor expansion from Mesa bug 6748): each
/// cofactor is a sum of six triple products taken left to right in a fixed order, the
/// determinant is the first column of m against the first cofactors, and every cofactor
/// is multiplied by 1 / det. None when det is exactly 0 (a NaN determinant passes).
fn invert(m: &[f64; 16]) -> Option<[f64; 16]> {
    // Each cofactor: the six terms (sign, i, j, k) meaning ±m[i]·m[j]·m[k], summed in
    // this order. A minus sign on the first term is a negated first factor.
    type Term = (f64, usize, usize, usize);
    #[rustfmt::skip]
    const COFACTORS: [[Term; 6]; 16] = [
        [(1., 5, 10, 15), (-1., 5, 11, 14), (-1., 9, 6, 15), (1., 9, 7, 14), (1., 13, 6, 11), (-1., 13, 7, 10)],
        [(-1., 1, 10, 15), (1., 1, 11, 14), (1., 9, 2, 15), (-1., 9, 3, 14), (-1., 13, 2, 11), (1., 13, 3, 10)],
        [(1., 1, 6, 15), (-1., 1, 7, 14), (-1., 5, 2, 15), (1., 5, 3, 14), (1., 13, 2, 7), (-1., 13, 3, 6)],
        [(-1., 1, 6, 11), (1., 1, 7, 10), (1., 5, 2, 11), (-1., 5, 3, 10), (-1., 9, 2, 7), (1., 9, 3, 6)],
        [(-1., 4, 10, 15), (1., 4, 11, 14), (1., 8, 6, 15), (-1., 8, 7, 14), (-1., 12, 6, 11), (1., 12, 7, 10)],
        [(1., 0, 10, 15), (-1., 0, 11, 14), (-1., 8, 2, 15), (1., 8, 3, 14), (1., 12, 2, 11), (-1., 12, 3, 10)],
        [(-1., 0, 6, 15), (1., 0, 7, 14), (1., 4, 2, 15), (-1., 4, 3, 14), (-1., 12, 2, 7), (1., 12, 3, 6)],
        [(1., 0, 6, 11), (-1., 0, 7, 10), (-1., 4, 2, 11), (1., 4, 3, 10), (1., 8, 2, 7), (-1., 8, 3, 6)],
        [(1., 4, 9, 15), (-1., 4, 11, 13), (-1., 8, 5, 15), (1., 8, 7, 13), (1., 12, 5, 11), (-1., 12, 7, 9)],
        [(-1., 0, 9, 15), (1., 0, 11, 13), (1., 8, 1, 15), (-1., 8, 3, 13), (-1., 12, 1, 11), (1., 12, 3, 9)],
        [(1., 0, 5, 15), (-1., 0, 7, 13), (-1., 4, 1, 15), (1., 4, 3, 13), (1., 12, 1, 7), (-1., 12, 3, 5)],
        [(-1., 0, 5, 11), (1., 0, 7, 9), (1., 4, 1, 11), (-1., 4, 3, 9), (-1., 8, 1, 7), (1., 8, 3, 5)],
        [(-1., 4, 9, 14), (1., 4, 10, 13), (1., 8, 5, 14), (-1., 8, 6, 13), (-1., 12, 5, 10), (1., 12, 6, 9)],
        [(1., 0, 9, 14), (-1., 0, 10, 13), (-1., 8, 1, 14), (1., 8, 2, 13), (1., 12, 1, 10), (-1., 12, 2, 9)],
        [(-1., 0, 5, 14), (1., 0, 6, 13), (1., 4, 1, 14), (-1., 4, 2, 13), (-1., 12, 1, 6), (1., 12, 2, 5)],
        [(1., 0, 5, 10), (-1., 0, 6, 9), (-1., 4, 1, 10), (1., 4, 2, 9), (1., 8, 1, 6), (-1., 8, 2, 5)],
    ];
    let mut inv = [0.0f64; 16];
    for (out, terms) in inv.iter_mut().zip(COFACTORS.iter()) {
        let (s0, i0, j0, k0) = terms[0];
        // The first term's sign is part of its first factor (exact either way).
        let mut sum = s0 * m[i0] * m[j0] * m[k0];
        for &(s, i, j, k) in &terms[1..] {
            let p = m[i] * m[j] * m[k];
            sum = if s > 0.0 { sum + p } else { sum - p };
        }
        *out = sum;
    }
    let det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
    if det == 0.0 {
        return None;
    }
    let det = 1.0 / det;
    Some(inv.map(|x| x * det))
}

/// gluProject: the window coordinates of an object-space point, or None where libGLU
/// returns GL_FALSE (the clip w is exactly 0).
///
/// As libGLU: eye = model · (x, y, z, 1), clip = proj · eye (each row summed left to
/// right), divide x, y, z by w, map each to v · 0.5 + 0.5, then x · vp\[2\] + vp\[0\] and
/// y · vp\[3\] + vp\[1\].
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[GLint; 4],
) -> Option<[f64; 3]> {
    let eye = mat_vec(model, &[obj[0], obj[1], obj[2], 1.0]);
    let clip = mat_vec(proj, &eye);
    if clip[3] == 0.0 {
        return None;
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    let ndc = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
    let unit = ndc.map(|v| v * 0.5 + 0.5);
    Some([unit[0] * vw + vx, unit[1] * vh + vy, unit[2]])
}

/// gluUnProject: the object coordinates of a window point, or None where libGLU
/// returns GL_FALSE (proj × model has a zero determinant, or the resulting w is 0).
///
/// As libGLU: the inverse of proj × model (see `mat_mul` / `invert`), applied to
/// ((x − vp\[0\]) / vp\[2\] · 2 − 1, (y − vp\[1\]) / vp\[3\] · 2 − 1, z · 2 − 1, 1), then x, y, z
/// divided by w.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[GLint; 4],
) -> Option<[f64; 3]> {
    let inverse = invert(&mat_mul(model, proj))?;
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    let v = [
        (win[0] - vx) / vw * 2.0 - 1.0,
        (win[1] - vy) / vh * 2.0 - 1.0,
        win[2] * 2.0 - 1.0,
        1.0,
    ];
    let out = mat_vec(&inverse, &v);
    if out[3] == 0.0 {
        return None;
    }
    Some([out[0] / out[3], out[1] / out[3], out[2] / out[3]])
}

/// gluUnProject4: like [`unproject`] with a given clip w (`win[3]`) and depth range
/// (`near`, `far`): z maps as (z − near) / (far − near) · 2 − 1, and the result is the
/// homogeneous (x, y, z, w), not divided. None where libGLU returns GL_FALSE (a zero
/// determinant, or w exactly 0).
pub fn unproject4(
    win: [f64; 4],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[GLint; 4],
    near: f64,
    far: f64,
) -> Option<[f64; 4]> {
    let inverse = invert(&mat_mul(model, proj))?;
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    let v = [
        (win[0] - vx) / vw * 2.0 - 1.0,
        (win[1] - vy) / vh * 2.0 - 1.0,
        (win[2] - near) / (far - near) * 2.0 - 1.0,
        win[3],
    ];
    let out = mat_vec(&inverse, &v);
    if out[3] == 0.0 {
        return None;
    }
    Some(out)
}

// ---------------------------------------------------------------------------------------
// Quadrics
// ---------------------------------------------------------------------------------------

/// libGLU's table size: slices (and a sphere's stacks) are clamped to `CACHE_SIZE - 1`.
const CACHE_SIZE: usize = 240;
/// The largest slice count libGLU draws (larger counts are clamped to it silently).
pub const MAX_SLICES: GLint = CACHE_SIZE as GLint - 1;
/// The largest sphere stack count libGLU draws (larger counts are clamped silently).
pub const MAX_SPHERE_STACKS: GLint = CACHE_SIZE as GLint - 1;
/// litgl's own limit on a cylinder's stacks and a disk's loops, which libGLU does not
/// clamp: larger counts are drawn as this many, so that one call cannot emit billions of
/// vertices (with 239 slices this is still about 7.8 million). Below it the output is
/// libGLU's exactly.
pub const MAX_STACKS: GLint = 1 << 14;

/// The state of a GLU quadric object (gluNewQuadric's defaults: GLU_FILL, GLU_SMOOTH,
/// GLU_OUTSIDE, no texture coordinates). The error callback is not stored here: every
/// function that would call it returns the error code instead (`Err(GLU_INVALID_VALUE)`
/// or `Err(GLU_INVALID_ENUM)`), for the caller to hand to the callback it keeps.
///
/// libGLU 9.0 reads some never-computed ("uninitialised") normal tables in a few cases;
/// here those tables hold the values libGLU computes when it does fill them (the smooth
/// normals for the same quadric and orientation):
/// - GLU_FLAT normals with GLU_POINT (sphere and cylinder) or GLU_SILHOUETTE (sphere
///   normals, and the cylinder's lengthwise lines) use the smooth normals;
/// - a filled, untextured GLU_SMOOTH sphere gives its −z pole the normal
///   (t\[stacks\] · s, t'\[stacks\] · s, c), with t, t' the slice sine / cosine tables and
///   s, c the (oriented) sine and cosine of the pole angle π rounded to float; with more
///   stacks than slices libGLU reads past the filled part of t, t', and this module takes
///   those entries as 0, giving (±0, ±0, c): libGLU gives x, y of about 1e-7 or less
///   there (s is about ∓8.7e-8), whatever was in its stack memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quadric {
    draw_style: GLenum,
    normals: GLenum,
    orientation: GLenum,
    texture: bool,
}

impl Default for Quadric {
    fn default() -> Self {
        Self::new()
    }
}

/// sin and cos of a float angle, in double, as libGLU's `SIN(angle)`, `COS(angle)`
/// (glibc's sin and cos of the angle widened to double).
fn sin_cos(angle: f32) -> (f64, f64) {
    let a = f64::from(angle);
    (a.sin(), a.cos())
}

/// The angle libGLU stores in a float: `2π · k / n` evaluated in double.
fn turn(k: f64, n: GLint) -> f32 {
    (2.0 * PI * k / f64::from(n)) as f32
}

/// The float ratio `(float) k / n` libGLU uses for texture coordinates and radii.
fn ratio(k: GLint, n: GLint) -> f32 {
    k as f32 / n as f32
}

impl Quadric {
    /// gluNewQuadric: GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture coordinates.
    pub const fn new() -> Self {
        Quadric {
            draw_style: GLU_FILL,
            normals: GLU_SMOOTH,
            orientation: GLU_OUTSIDE,
            texture: false,
        }
    }

    /// The draw style (GLU_FILL, GLU_LINE, GLU_POINT or GLU_SILHOUETTE).
    pub fn draw_style(&self) -> GLenum {
        self.draw_style
    }

    /// The normals (GLU_SMOOTH, GLU_FLAT or GLU_NONE).
    pub fn normals(&self) -> GLenum {
        self.normals
    }

    /// The orientation (GLU_OUTSIDE or GLU_INSIDE).
    pub fn orientation(&self) -> GLenum {
        self.orientation
    }

    /// Whether texture coordinates are generated.
    pub fn texture(&self) -> bool {
        self.texture
    }

    /// gluQuadricDrawStyle: Err(GLU_INVALID_ENUM), the state unchanged, for anything but
    /// GLU_POINT, GLU_LINE, GLU_FILL or GLU_SILHOUETTE.
    pub fn set_draw_style(&mut self, style: GLenum) -> Result<(), GLenum> {
        match style {
            GLU_POINT | GLU_LINE | GLU_FILL | GLU_SILHOUETTE => {
                self.draw_style = style;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricNormals: Err(GLU_INVALID_ENUM), the state unchanged, for anything but
    /// GLU_SMOOTH, GLU_FLAT or GLU_NONE.
    pub fn set_normals(&mut self, normals: GLenum) -> Result<(), GLenum> {
        match normals {
            GLU_SMOOTH | GLU_FLAT | GLU_NONE => {
                self.normals = normals;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricOrientation: Err(GLU_INVALID_ENUM), the state unchanged, for anything but
    /// GLU_OUTSIDE or GLU_INSIDE.
    pub fn set_orientation(&mut self, orientation: GLenum) -> Result<(), GLenum> {
        match orientation {
            GLU_OUTSIDE | GLU_INSIDE => {
                self.orientation = orientation;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    /// gluQuadricTexture: libGLU stores the GLboolean as given, so any non-zero value
    /// turns texture coordinates on (pass `flag != 0`).
    pub fn set_texture(&mut self, texture: bool) {
        self.texture = texture;
    }

    /// gluQuadricCallback(which, fn): libGLU accepts only GLU_ERROR (and then stores the
    /// callback); for anything else it reports GLU_INVALID_ENUM through the callback
    /// already stored, keeping it. Returns that error.
    pub fn check_callback(which: GLenum) -> Result<(), GLenum> {
        if which == GLU_ERROR {
            Ok(())
        } else {
            Err(GLU_INVALID_ENUM)
        }
    }

    fn outside(&self) -> bool {
        self.orientation == GLU_OUTSIDE
    }

    /// gluSphere(radius, slices, stacks): a sphere about the z axis centred on the origin,
    /// slices around z, stacks from +z to −z. Slices and stacks above 239 are drawn as 239
    /// (as libGLU does); fewer than 2 slices, fewer than 1 stack or a negative radius give
    /// Err(GLU_INVALID_VALUE) and draw nothing.
    ///
    /// What libGLU draws, by style:
    /// - GLU_FILL: without texture coordinates, a GL_TRIANGLE_FAN around each pole then
    ///   one GL_QUAD_STRIP per remaining stack; with them, a GL_QUAD_STRIP per stack;
    /// - GLU_POINT: one GL_POINTS of every (stack boundary, slice) point;
    /// - GLU_LINE and GLU_SILHOUETTE (the same): a GL_LINE_STRIP per inner stack
    ///   boundary, then one per slice from pole to pole.
    pub fn sphere<S: GeometrySink + ?Sized>(
        &self,
        sink: &mut S,
        radius: f64,
        slices: GLint,
        stacks: GLint,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        let stacks = stacks.min(MAX_SPHERE_STACKS);
        if slices < 2 || stacks < 1 || radius < 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let (ns, nt) = (slices as usize, stacks as usize);
        let out = self.outside();
        // Orientation sign of the normal tables (negating a float is exact).
        let flip = |v: f32| if out { v } else { -v };

        // Around z (index i, 0 ..= slices): positions, smooth normals, face normals.
        let mut sin_a = [0.0f32; CACHE_SIZE];
        let mut cos_a = [0.0f32; CACHE_SIZE];
        let mut sin_a3 = [0.0f32; CACHE_SIZE];
        let mut cos_a3 = [0.0f32; CACHE_SIZE];
        for i in 0..ns {
            let (s, c) = sin_cos(turn(i as f64, slices));
            sin_a[i] = s as f32;
            cos_a[i] = c as f32;
            let (s, c) = sin_cos(turn(i as f64 - 0.5, slices));
            sin_a3[i] = s as f32;
            cos_a3[i] = c as f32;
        }
        sin_a[ns] = sin_a[0];
        cos_a[ns] = cos_a[0];
        sin_a3[ns] = sin_a3[0];
        cos_a3[ns] = cos_a3[0];
        // libGLU's smooth-normal table around z is a copy of the position table.
        let (sin_a2, cos_a2) = (sin_a, cos_a);

        // Down from +z (index j, 0 ..= stacks): radius·sin / radius·cos for positions,
        // oriented sin / cos for smooth normals and, at half steps, face normals.
        let mut sin_b = [0.0f32; CACHE_SIZE];
        let mut cos_b = [0.0f32; CACHE_SIZE];
        let mut sin_b2 = [0.0f32; CACHE_SIZE];
        let mut cos_b2 = [0.0f32; CACHE_SIZE];
        let mut sin_b3 = [0.0f32; CACHE_SIZE];
        let mut cos_b3 = [0.0f32; CACHE_SIZE];
        for j in 0..=nt {
            let angle = (PI * j as f64 / f64::from(stacks)) as f32;
            let (s, c) = sin_cos(angle);
            sin_b2[j] = flip(s as f32);
            cos_b2[j] = flip(c as f32);
            sin_b[j] = (radius * s) as f32;
            cos_b[j] = (radius * c) as f32;
            let angle = (PI * (j as f64 - 0.5) / f64::from(stacks)) as f32;
            let (s, c) = sin_cos(angle);
            sin_b3[j] = flip(s as f32);
            cos_b3[j] = flip(c as f32);
        }
        // libGLU forces the poles onto the axis.
        sin_b[0] = 0.0;
        sin_b[nt] = 0.0;

        let normals = self.normals;
        let tex = self.texture;
        let tex_s = |i: usize| 1.0 - ratio(i as GLint, slices);
        let tex_t = |j: usize| 1.0 - ratio(j as GLint, stacks);

        match self.draw_style {
            GLU_FILL => {
                let rows = if !tex {
                    // The +z cap: a fan from the pole round the first stack boundary.
                    let ring_r = sin_b[1];
                    let ring_z = cos_b[1];
                    let (ns3, nc3) = match normals {
                        GLU_FLAT => (sin_b3[1], cos_b3[1]),
                        GLU_SMOOTH => {
                            sink.normal(sin_a2[0] * sin_b2[0], cos_a2[0] * sin_b2[0], cos_b2[0]);
                            (sin_b2[1], cos_b2[1])
                        }
                        _ => (0.0, 0.0),
                    };
                    sink.begin(GL_TRIANGLE_FAN);
                    sink.vertex(0.0, 0.0, radius as f32);
                    // Outside: round from i = slices down to 0, each face's normal before
                    // the vertex that closes it; inside: up from 0.
                    let cap_vertex = |sink: &mut S, i: usize, face: Option<usize>| {
                        match normals {
                            GLU_SMOOTH => sink.normal(sin_a2[i] * ns3, cos_a2[i] * ns3, nc3),
                            GLU_FLAT => {
                                if let Some(f) = face {
                                    sink.normal(sin_a3[f] * ns3, cos_a3[f] * ns3, nc3);
                                }
                            }
                            _ => {}
                        }
                        sink.vertex(ring_r * sin_a[i], ring_r * cos_a[i], ring_z);
                    };
                    if out {
                        for i in (0..=ns).rev() {
                            cap_vertex(sink, i, (i != ns).then_some(i + 1));
                        }
                    } else {
                        for i in 0..=ns {
                            cap_vertex(sink, i, Some(i));
                        }
                    }
                    sink.end();

                    // The −z cap: a fan from the pole round the last stack boundary.
                    let ring_r = sin_b[nt - 1];
                    let ring_z = cos_b[nt - 1];
                    let (ns3, nc3) = match normals {
                        GLU_FLAT => (sin_b3[nt], cos_b3[nt]),
                        GLU_SMOOTH => {
                            // libGLU takes the slice-table entry `stacks` here (see the
                            // type's documentation for stacks > slices).
                            let (sa, ca) = if nt <= ns {
                                (sin_a2[nt], cos_a2[nt])
                            } else {
                                (0.0, 0.0)
                            };
                            sink.normal(sa * sin_b2[nt], ca * sin_b2[nt], cos_b2[nt]);
                            (sin_b2[nt - 1], cos_b2[nt - 1])
                        }
                        _ => (0.0, 0.0),
                    };
                    sink.begin(GL_TRIANGLE_FAN);
                    sink.vertex(0.0, 0.0, -radius as f32);
                    let cap_vertex = |sink: &mut S, i: usize, face: Option<usize>| {
                        match normals {
                            GLU_SMOOTH => sink.normal(sin_a2[i] * ns3, cos_a2[i] * ns3, nc3),
                            GLU_FLAT => {
                                if let Some(f) = face {
                                    sink.normal(sin_a3[f] * ns3, cos_a3[f] * ns3, nc3);
                                }
                            }
                            _ => {}
                        }
                        sink.vertex(ring_r * sin_a[i], ring_r * cos_a[i], ring_z);
                    };
                    if out {
                        for i in 0..=ns {
                            cap_vertex(sink, i, Some(i));
                        }
                    } else {
                        for i in (0..=ns).rev() {
                            cap_vertex(sink, i, (i != ns).then_some(i + 1));
                        }
                    }
                    sink.end();
                    1..nt - 1
                } else {
                    0..nt
                };

                for j in rows {
                    let (z_lo, z_hi) = (cos_b[j], cos_b[j + 1]);
                    let (r_lo, r_hi) = (sin_b[j], sin_b[j + 1]);
                    // First and second normal of each pair: (sin, cos) down the sphere.
                    let (first, second) = match normals {
                        GLU_FLAT => ((0.0, 0.0), (sin_b3[j + 1], cos_b3[j + 1])),
                        GLU_SMOOTH if out => {
                            ((sin_b2[j + 1], cos_b2[j + 1]), (sin_b2[j], cos_b2[j]))
                        }
                        GLU_SMOOTH => ((sin_b2[j], cos_b2[j]), (sin_b2[j + 1], cos_b2[j + 1])),
                        _ => ((0.0, 0.0), (0.0, 0.0)),
                    };
                    // Each pair: outside, the vertex on boundary j+1 (further from +z)
                    // first; inside, the one on boundary j first.
                    let (row_a, row_b) = if out { (j + 1, j) } else { (j, j + 1) };
                    let pos = |k: usize| if k == j { (r_lo, z_lo) } else { (r_hi, z_hi) };
                    sink.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        if normals == GLU_SMOOTH {
                            sink.normal(sin_a2[i] * first.0, cos_a2[i] * first.0, first.1);
                        }
                        if tex {
                            sink.tex_coord(tex_s(i), tex_t(row_a));
                        }
                        let (r, z) = pos(row_a);
                        sink.vertex(r * sin_a[i], r * cos_a[i], z);
                        match normals {
                            GLU_SMOOTH => {
                                sink.normal(sin_a2[i] * second.0, cos_a2[i] * second.0, second.1)
                            }
                            GLU_FLAT => {
                                sink.normal(sin_a3[i] * second.0, cos_a3[i] * second.0, second.1)
                            }
                            _ => {}
                        }
                        if tex {
                            sink.tex_coord(tex_s(i), tex_t(row_b));
                        }
                        let (r, z) = pos(row_b);
                        sink.vertex(r * sin_a[i], r * cos_a[i], z);
                    }
                    sink.end();
                }
            }
            GLU_POINT => {
                sink.begin(GL_POINTS);
                for j in 0..=nt {
                    for i in 0..ns {
                        if normals == GLU_FLAT || normals == GLU_SMOOTH {
                            sink.normal(sin_a2[i] * sin_b2[j], cos_a2[i] * sin_b2[j], cos_b2[j]);
                        }
                        if tex {
                            sink.tex_coord(tex_s(i), tex_t(j));
                        }
                        sink.vertex(sin_b[j] * sin_a[i], sin_b[j] * cos_a[i], cos_b[j]);
                    }
                }
                sink.end();
            }
            GLU_LINE | GLU_SILHOUETTE => {
                // Circles of latitude at the inner stack boundaries.
                for j in 1..nt {
                    sink.begin(GL_LINE_STRIP);
                    for i in 0..=ns {
                        match normals {
                            GLU_FLAT => {
                                sink.normal(sin_a3[i] * sin_b2[j], cos_a3[i] * sin_b2[j], cos_b2[j])
                            }
                            GLU_SMOOTH => {
                                sink.normal(sin_a2[i] * sin_b2[j], cos_a2[i] * sin_b2[j], cos_b2[j])
                            }
                            _ => {}
                        }
                        if tex {
                            sink.tex_coord(tex_s(i), tex_t(j));
                        }
                        sink.vertex(sin_b[j] * sin_a[i], sin_b[j] * cos_a[i], cos_b[j]);
                    }
                    sink.end();
                }
                // Meridians from pole to pole.
                for i in 0..ns {
                    sink.begin(GL_LINE_STRIP);
                    for j in 0..=nt {
                        match normals {
                            GLU_FLAT => {
                                sink.normal(sin_a2[i] * sin_b3[j], cos_a2[i] * sin_b3[j], cos_b3[j])
                            }
                            GLU_SMOOTH => {
                                sink.normal(sin_a2[i] * sin_b2[j], cos_a2[i] * sin_b2[j], cos_b2[j])
                            }
                            _ => {}
                        }
                        if tex {
                            sink.tex_coord(tex_s(i), tex_t(j));
                        }
                        sink.vertex(sin_a[i] * sin_b[j], cos_a[i] * sin_b[j], cos_b[j]);
                    }
                    sink.end();
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// gluCylinder(base, top, height, slices, stacks): a (possibly conical) tube along +z
    /// from z = 0 (radius `base`) to z = `height` (radius `top`), without end caps.
    /// Slices above 239 are drawn as 239 (as libGLU does), stacks above [`MAX_STACKS`]
    /// as that many (litgl's limit). Fewer than 2 slices, fewer than 1 stack, a negative
    /// radius or height, or base == top with height 0 give Err(GLU_INVALID_VALUE) and
    /// draw nothing.
    ///
    /// What libGLU draws, by style: GLU_FILL a GL_QUAD_STRIP per stack; GLU_POINT one
    /// GL_POINTS, slice by slice; GLU_LINE a GL_LINE_STRIP circle per stack boundary
    /// (inner ones first, then z = 0 and z = height) and one GL_LINE_STRIP per slice;
    /// GLU_SILHOUETTE the same without the inner circles.
    pub fn cylinder<S: GeometrySink + ?Sized>(
        &self,
        sink: &mut S,
        base: f64,
        top: f64,
        height: f64,
        slices: GLint,
        stacks: GLint,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let stacks = stacks.min(MAX_STACKS);
        // libGLU: deltaRadius is a float; its square is a float product, added to
        // height² in double; the root is rounded to float.
        let delta = (base - top) as f32;
        let length = (f64::from(delta * delta) + height * height).sqrt() as f32;
        if length == 0.0 {
            return Err(GLU_INVALID_VALUE);
        }
        let z_normal = delta / length;
        let xy_ratio = (height / f64::from(length)) as f32;
        let xy_oriented = if self.outside() { xy_ratio } else { -xy_ratio };

        let ns = slices as usize;
        let mut sin_c = [0.0f32; CACHE_SIZE];
        let mut cos_c = [0.0f32; CACHE_SIZE];
        let mut sin_c2 = [0.0f32; CACHE_SIZE];
        let mut cos_c2 = [0.0f32; CACHE_SIZE];
        let mut sin_c3 = [0.0f32; CACHE_SIZE];
        let mut cos_c3 = [0.0f32; CACHE_SIZE];
        for i in 0..ns {
            let (s, c) = sin_cos(turn(i as f64, slices));
            sin_c[i] = s as f32;
            cos_c[i] = c as f32;
            sin_c2[i] = (f64::from(xy_oriented) * s) as f32;
            cos_c2[i] = (f64::from(xy_oriented) * c) as f32;
            let (s, c) = sin_cos(turn(i as f64 - 0.5, slices));
            sin_c3[i] = (f64::from(xy_oriented) * s) as f32;
            cos_c3[i] = (f64::from(xy_oriented) * c) as f32;
        }
        for t in [
            &mut sin_c,
            &mut cos_c,
            &mut sin_c2,
            &mut cos_c2,
            &mut sin_c3,
            &mut cos_c3,
        ] {
            t[ns] = t[0];
        }

        let normals = self.normals;
        let tex = self.texture;
        // Height and radius at stack boundary j, and its texture coordinate t.
        let z_at = |j: GLint| (f64::from(j) * height / f64::from(stacks)) as f32;
        let r_at = |j: GLint| (base - f64::from(delta * ratio(j, stacks))) as f32;
        let tex_s = |i: usize| 1.0 - ratio(i as GLint, slices);
        // The normal before each vertex of a circle: face (flat) or vertex (smooth).
        let ring_normal = |sink: &mut S, i: usize| match normals {
            GLU_FLAT => sink.normal(sin_c3[i], cos_c3[i], z_normal),
            GLU_SMOOTH => sink.normal(sin_c2[i], cos_c2[i], z_normal),
            _ => {}
        };
        let circle = |sink: &mut S, j: GLint| {
            let (z, r) = (z_at(j), r_at(j));
            sink.begin(GL_LINE_STRIP);
            for i in 0..=ns {
                ring_normal(sink, i);
                if tex {
                    sink.tex_coord(tex_s(i), ratio(j, stacks));
                }
                sink.vertex(r * sin_c[i], r * cos_c[i], z);
            }
            sink.end();
        };

        match self.draw_style {
            GLU_FILL => {
                for j in 0..stacks {
                    let (z_lo, z_hi) = (z_at(j), z_at(j + 1));
                    let (r_lo, r_hi) = (r_at(j), r_at(j + 1));
                    // Outside: the z = low vertex of each pair first; inside: the high one.
                    let pair = if self.outside() {
                        [(j, r_lo, z_lo), (j + 1, r_hi, z_hi)]
                    } else {
                        [(j + 1, r_hi, z_hi), (j, r_lo, z_lo)]
                    };
                    sink.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        ring_normal(sink, i);
                        for &(k, r, z) in &pair {
                            if tex {
                                sink.tex_coord(tex_s(i), ratio(k, stacks));
                            }
                            sink.vertex(r * sin_c[i], r * cos_c[i], z);
                        }
                    }
                    sink.end();
                }
            }
            GLU_POINT => {
                sink.begin(GL_POINTS);
                for i in 0..ns {
                    if normals == GLU_FLAT || normals == GLU_SMOOTH {
                        sink.normal(sin_c2[i], cos_c2[i], z_normal);
                    }
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if tex {
                            sink.tex_coord(tex_s(i), ratio(j, stacks));
                        }
                        sink.vertex(r * sin_c[i], r * cos_c[i], z);
                    }
                }
                sink.end();
            }
            GLU_LINE | GLU_SILHOUETTE => {
                if self.draw_style == GLU_LINE {
                    for j in 1..stacks {
                        circle(sink, j);
                    }
                }
                circle(sink, 0);
                circle(sink, stacks);
                // Lengthwise lines, with the smooth normal flattened into the xy plane.
                for i in 0..ns {
                    if normals == GLU_FLAT || normals == GLU_SMOOTH {
                        sink.normal(sin_c2[i], cos_c2[i], 0.0);
                    }
                    sink.begin(GL_LINE_STRIP);
                    for j in 0..=stacks {
                        let (z, r) = (z_at(j), r_at(j));
                        if tex {
                            sink.tex_coord(tex_s(i), ratio(j, stacks));
                        }
                        sink.vertex(r * sin_c[i], r * cos_c[i], z);
                    }
                    sink.end();
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// gluDisk(inner, outer, slices, loops): gluPartialDisk from 0° sweeping 360°.
    pub fn disk<S: GeometrySink + ?Sized>(
        &self,
        sink: &mut S,
        inner: f64,
        outer: f64,
        slices: GLint,
        loops: GLint,
    ) -> Result<(), GLenum> {
        self.partial_disk(sink, inner, outer, slices, loops, 0.0, 360.0)
    }

    /// gluPartialDisk(inner, outer, slices, loops, start, sweep): the part of the annulus
    /// inner ≤ r ≤ outer in the z = 0 plane from `start` degrees (clockwise from +y)
    /// sweeping `sweep` degrees. Slices above 239 are drawn as 239 (as libGLU does), loops
    /// above [`MAX_STACKS`] as that many (litgl's limit). Fewer than 2 slices, fewer than
    /// 1 loop, outer ≤ 0, inner < 0 or inner > outer give Err(GLU_INVALID_VALUE) and draw
    /// nothing.
    ///
    /// As libGLU: a sweep below −360 becomes +360 and one above 360 becomes 360; a
    /// negative sweep runs from start + sweep the other way. With GLU_FLAT or GLU_SMOOTH a
    /// single normal (0, 0, ±1) is given before anything is drawn. GLU_FILL draws a
    /// GL_TRIANGLE_FAN for the innermost loop when inner is 0, and a GL_QUAD_STRIP per
    /// (other) loop; GLU_POINT one GL_POINTS; GLU_LINE GL_LINE_STRIPs round every loop
    /// boundary then along every slice edge (one strip when inner == outer); GLU_SILHOUETTE
    /// the two straight edges (partial disks only) then the inner and outer arcs.
    #[allow(clippy::too_many_arguments)]
    pub fn partial_disk<S: GeometrySink + ?Sized>(
        &self,
        sink: &mut S,
        inner: f64,
        outer: f64,
        slices: GLint,
        loops: GLint,
        start: f64,
        sweep: f64,
    ) -> Result<(), GLenum> {
        let slices = slices.min(MAX_SLICES);
        if slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer {
            return Err(GLU_INVALID_VALUE);
        }
        let loops = loops.min(MAX_STACKS);
        let (mut start, mut sweep) = (start, sweep);
        // libGLU's clamping: note that below −360 it becomes +360, not −360.
        if sweep < -360.0 {
            sweep = 360.0;
        }
        if sweep > 360.0 {
            sweep = 360.0;
        }
        if sweep < 0.0 {
            start += sweep;
            sweep = -sweep;
        }
        let full = sweep == 360.0;
        let ns = slices as usize;
        // Slice edges drawn by the point and line styles: a full disk has `slices`
        // distinct ones, a partial disk one more.
        let edges = if full { ns } else { ns + 1 };
        let delta = (outer - inner) as f32;

        let offset = (start / 180.0 * PI) as f32;
        let step = PI * sweep / 180.0;
        let mut sin_c = [0.0f32; CACHE_SIZE];
        let mut cos_c = [0.0f32; CACHE_SIZE];
        for i in 0..=ns {
            let angle = (f64::from(offset) + step * i as f64 / f64::from(slices)) as f32;
            let (s, c) = sin_cos(angle);
            sin_c[i] = s as f32;
            cos_c[i] = c as f32;
        }
        if full {
            sin_c[ns] = sin_c[0];
            cos_c[ns] = cos_c[0];
        }

        match self.normals {
            GLU_FLAT | GLU_SMOOTH => {
                if self.outside() {
                    sink.normal(0.0, 0.0, 1.0);
                } else {
                    sink.normal(0.0, 0.0, -1.0);
                }
            }
            _ => {}
        }

        let tex = self.texture;
        // Radius of loop boundary j (0 is the outer edge), and its texture radius.
        let r_at = |j: GLint| (outer - f64::from(delta * ratio(j, loops))) as f32;
        let tex_r = |r: f32| (f64::from(r) / outer / 2.0) as f32;
        let tex_at = |t: f32, i: usize| {
            (
                (f64::from(t * sin_c[i]) + 0.5) as f32,
                (f64::from(t * cos_c[i]) + 0.5) as f32,
            )
        };
        let put = |sink: &mut S, r: f32, t: f32, i: usize| {
            if tex {
                let (s, t) = tex_at(t, i);
                sink.tex_coord(s, t);
            }
            sink.vertex(r * sin_c[i], r * cos_c[i], 0.0);
        };
        let arc = |sink: &mut S, j: GLint| {
            let r = r_at(j);
            let t = tex_r(r);
            sink.begin(GL_LINE_STRIP);
            for i in 0..=ns {
                put(sink, r, t, i);
            }
            sink.end();
        };
        let edge = |sink: &mut S, i: usize| {
            sink.begin(GL_LINE_STRIP);
            for j in 0..=loops {
                let r = r_at(j);
                put(sink, r, tex_r(r), i);
            }
            sink.end();
        };

        match self.draw_style {
            GLU_FILL => {
                let rings = if inner == 0.0 {
                    // The centre: a fan round the innermost loop boundary.
                    sink.begin(GL_TRIANGLE_FAN);
                    if tex {
                        sink.tex_coord(0.5, 0.5);
                    }
                    sink.vertex(0.0, 0.0, 0.0);
                    let r = (outer - f64::from(delta * ratio(loops - 1, loops))) as f32;
                    let t = if tex { tex_r(r) } else { 0.0 };
                    if self.outside() {
                        for i in (0..=ns).rev() {
                            put(sink, r, t, i);
                        }
                    } else {
                        for i in 0..=ns {
                            put(sink, r, t, i);
                        }
                    }
                    sink.end();
                    loops - 1
                } else {
                    loops
                };
                for j in 0..rings {
                    let (r_lo, r_hi) = (r_at(j), r_at(j + 1));
                    let (t_lo, t_hi) = if tex {
                        (tex_r(r_lo), tex_r(r_hi))
                    } else {
                        (0.0, 0.0)
                    };
                    sink.begin(GL_QUAD_STRIP);
                    for i in 0..=ns {
                        if self.outside() {
                            put(sink, r_lo, t_lo, i);
                            put(sink, r_hi, t_hi, i);
                        } else {
                            put(sink, r_hi, t_hi, i);
                            put(sink, r_lo, t_lo, i);
                        }
                    }
                    sink.end();
                }
            }
            GLU_POINT => {
                sink.begin(GL_POINTS);
                for i in 0..edges {
                    for j in 0..=loops {
                        let r = r_at(j);
                        put(sink, r, tex_r(r), i);
                    }
                }
                sink.end();
            }
            GLU_LINE => {
                if inner == outer {
                    // A single circle (or arc) at the common radius, computed from the
                    // double radius rather than a float one.
                    sink.begin(GL_LINE_STRIP);
                    for i in 0..=ns {
                        if tex {
                            sink.tex_coord(
                                (f64::from(sin_c[i] / 2.0) + 0.5) as f32,
                                (f64::from(cos_c[i] / 2.0) + 0.5) as f32,
                            );
                        }
                        sink.vertex(
                            (inner * f64::from(sin_c[i])) as f32,
                            (inner * f64::from(cos_c[i])) as f32,
                            0.0,
                        );
                    }
                    sink.end();
                } else {
                    for j in 0..=loops {
                        arc(sink, j);
                    }
                    for i in 0..edges {
                        edge(sink, i);
                    }
                }
            }
            GLU_SILHOUETTE => {
                if sweep < 360.0 {
                    edge(sink, 0);
                    edge(sink, ns);
                }
                arc(sink, 0);
                if inner != outer {
                    arc(sink, loops);
                }
            }
            _ => {}
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Call, Recorder};

    fn f(bits: u32) -> f32 {
        f32::from_bits(bits)
    }

    /// The calls of a recorder with floats as bit patterns (so that −0 ≠ +0 and NaN = NaN).
    fn bits(r: &Recorder) -> Vec<(char, [u32; 3])> {
        r.calls
            .iter()
            .map(|c| match c {
                Call::Begin(m) => ('B', [*m, 0, 0]),
                Call::End => ('E', [0; 3]),
                Call::Normal(v) => ('N', v.map(f32::to_bits)),
                Call::TexCoord(v) => ('T', [v[0].to_bits(), v[1].to_bits(), 0]),
                Call::Vertex(v) => ('V', v.map(f32::to_bits)),
            })
            .collect()
    }

    fn count(r: &Recorder, mode: GLenum) -> usize {
        r.calls.iter().filter(|c| **c == Call::Begin(mode)).count()
    }

    fn quadric(style: GLenum, normals: GLenum, orientation: GLenum, texture: bool) -> Quadric {
        let mut q = Quadric::new();
        q.set_draw_style(style).unwrap();
        q.set_normals(normals).unwrap();
        q.set_orientation(orientation).unwrap();
        q.set_texture(texture);
        q
    }

    #[test]
    fn perspective_90_degrees_square_near_1_far_3() {
        let m = perspective(90.0, 1.0, 1.0, 3.0).unwrap();
        // cot 45° in double: cos(π/4) / sin(π/4) = 0.7071067811865476 / 0.7071067811865475,
        // one ulp above 1, as libGLU gets it.
        let cot = f64::from_bits(0x3ff0_0000_0000_0001);
        assert_eq!(m[0], cot);
        assert_eq!(m[5], cot);
        // −(3 + 1) / 2 and −2·1·3 / 2.
        assert_eq!(m[10], -2.0);
        assert_eq!(m[14], -3.0);
        assert_eq!(m[11], -1.0);
        assert_eq!(m[15], 0.0);
        for i in [1, 2, 3, 4, 6, 7, 8, 9, 12, 13] {
            assert_eq!(m[i], 0.0, "entry {i}");
        }
        // aspect 2 halves the x scale.
        assert_eq!(perspective(90.0, 2.0, 1.0, 3.0).unwrap()[0], cot / 2.0);
    }

    #[test]
    fn perspective_rejects_what_libglu_rejects() {
        assert_eq!(perspective(45.0, 1.0, 2.0, 2.0), None); // far == near
        assert_eq!(perspective(0.0, 1.0, 1.0, 10.0), None); // sin 0 = 0
        assert_eq!(perspective(45.0, 0.0, 1.0, 10.0), None); // aspect 0
        // sin(π) in double is 1.2e-16, not 0: libGLU goes ahead with a huge cotangent.
        let m = perspective(360.0, 1.0, 1.0, 10.0).unwrap();
        assert!(m[5] < -1e15);
        // NaN passes every test, as in libGLU.
        assert!(perspective(f64::NAN, 1.0, 1.0, 10.0).unwrap()[0].is_nan());
        assert!(perspective(60.0, f64::NAN, 1.0, 10.0).unwrap()[0].is_nan());
    }

    #[test]
    fn look_at_from_plus_z() {
        let l = look_at([0.0, 0.0, 5.0], [0.0; 3], [0.0, 1.0, 0.0]);
        // Captured from libGLU 9.0.2: side (1, −0, 0), up (0, 1, 0), −forward (−0, −0, 1).
        let expect = [
            0x3f80_0000,
            0,
            0x8000_0000,
            0,
            0x8000_0000,
            0x3f80_0000,
            0x8000_0000,
            0,
            0,
            0,
            0x3f80_0000,
            0,
            0,
            0,
            0,
            0x3f80_0000,
        ];
        assert_eq!(l.matrix.map(f32::to_bits), expect);
        assert_eq!(
            l.translation.map(f64::to_bits),
            [
                (-0.0f64).to_bits(),
                (-0.0f64).to_bits(),
                (-5.0f64).to_bits()
            ]
        );
    }

    #[test]
    fn look_at_degenerate_vectors_stay_finite() {
        // Eye at the centre: forward is 0, normalisation leaves it so, the 3x3 is all 0.
        let l = look_at([1.0, 2.0, 3.0], [1.0, 2.0, 3.0], [0.0, 1.0, 0.0]);
        assert!(l.matrix[..15].iter().all(|&x| x == 0.0));
        assert_eq!(l.matrix[15], 1.0);
        assert_eq!(l.translation, [-1.0, -2.0, -3.0]);
        // Up parallel to forward: side is 0, so is the new up; only −forward remains.
        let l = look_at([0.0, 0.0, 5.0], [0.0; 3], [0.0, 0.0, 1.0]);
        assert_eq!(l.matrix[10], 1.0);
        assert!([0, 1, 4, 5, 8, 9].iter().all(|&i| l.matrix[i] == 0.0));
        // NaN does not panic.
        assert!(look_at([f64::NAN; 3], [0.0; 3], [0.0, 1.0, 0.0]).matrix[0].is_nan());
    }

    #[test]
    fn look_at_normalises_in_float() {
        // forward (3, 4, 0) / 5 = (0.6, 0.8, 0) in float; up z: side = f × up = (0.8, −0.6, 0).
        let l = look_at([0.0; 3], [3.0, 4.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(l.matrix[2], -0.6f32);
        assert_eq!(l.matrix[6], -0.8f32);
        assert_eq!(l.matrix[0], 0.8f32);
        assert_eq!(l.matrix[4], -0.6f32);
        // up' = side × forward = (0, 0, 0.8·0.8 + 0.6·0.6) in float.
        assert_eq!(l.matrix[9], 0.8f32 * 0.8 - (-0.6f32) * 0.6);
    }

    #[test]
    fn ortho_2d_is_glortho_with_unit_depth() {
        assert_eq!(
            ortho_2d(0.0, 640.0, 0.0, 480.0),
            [0.0, 640.0, 0.0, 480.0, -1.0, 1.0]
        );
    }

    #[test]
    fn pick_matrix_values() {
        let vp = [0, 0, 100, 100];
        // Centred pick: no translation, scale 100 / 10.
        let p = pick_matrix(50.0, 50.0, 10.0, 10.0, &vp).unwrap();
        assert_eq!(p.translation, [0.0, 0.0, 0.0]);
        assert_eq!(p.scale, [10.0, 10.0, 1.0]);
        // (100 − 2·25) / 10 = 5, (100 − 2·75) / 10 = −5.
        let p = pick_matrix(25.0, 75.0, 10.0, 10.0, &vp).unwrap();
        assert_eq!(p.translation, [5.0, -5.0, 0.0]);
        // The viewport origin is subtracted first: (200 − 2·(30 − 10)) / 4 = 40.
        let p = pick_matrix(30.0, 10.0, 4.0, 2.0, &[10, 10, 200, 100]).unwrap();
        assert_eq!(p.translation, [40.0, 50.0, 0.0]);
        assert_eq!(p.scale, [50.0, 50.0, 1.0]);
        assert_eq!(pick_matrix(1.0, 1.0, 0.0, 1.0, &vp), None);
        assert_eq!(pick_matrix(1.0, 1.0, 1.0, -1.0, &vp), None);
        assert!(pick_matrix(1.0, 1.0, f64::NAN, 1.0, &vp).unwrap().scale[0].is_nan());
    }

    #[test]
    fn project_and_unproject() {
        let vp = [0, 0, 100, 50];
        assert_eq!(
            project([0.0; 3], &IDENTITY_D, &IDENTITY_D, &vp),
            Some([50.0, 25.0, 0.5])
        );
        assert_eq!(
            project([1.0, -1.0, 1.0], &IDENTITY_D, &IDENTITY_D, &vp),
            Some([100.0, 0.0, 1.0])
        );
        // A point in the eye plane of a perspective projection has clip w = 0.
        let proj = perspective(90.0, 1.0, 1.0, 3.0).unwrap();
        assert_eq!(project([1.0, 1.0, 0.0], &IDENTITY_D, &proj, &vp), None);
        // Round trip through a translation and a perspective.
        let mut model = IDENTITY_D;
        model[12] = 0.25;
        model[14] = -2.0;
        let win = project([0.5, -0.25, 0.0], &model, &proj, &vp).unwrap();
        let obj = unproject(win, &model, &proj, &vp).unwrap();
        for (a, b) in obj.iter().zip([0.5, -0.25, 0.0]) {
            assert!((a - b).abs() < 1e-12, "{obj:?}");
        }
        let obj4 = unproject4([win[0], win[1], win[2], 1.0], &model, &proj, &vp, 0.0, 1.0).unwrap();
        let w = obj4[3];
        assert!((obj4[0] / w - 0.5).abs() < 1e-12);
        // Singular products fail.
        assert_eq!(unproject([1.0; 3], &[0.0; 16], &proj, &vp), None);
        assert_eq!(
            unproject4([1.0; 4], &IDENTITY_D, &[0.0; 16], &vp, 0.0, 1.0),
            None
        );
        // Clip w 0 on input to unproject4 gives a zero w out of a linear map: None.
        assert_eq!(
            unproject4(
                [50.0, 25.0, 0.5, 0.0],
                &IDENTITY_D,
                &IDENTITY_D,
                &vp,
                0.0,
                1.0
            ),
            None
        );
        // A zero-sized viewport divides by zero without failing (NaN / inf), as in libGLU.
        assert!(unproject([1.0; 3], &IDENTITY_D, &IDENTITY_D, &[0, 0, 0, 0]).is_some());
    }

    #[test]
    fn inverse_of_a_known_matrix() {
        // diag(2, 4, 8, 1) with a translation (1, 2, 3): the inverse is diag(1/2, 1/4, 1/8)
        // with translation (−1/2, −1/2, −3/8), all exact in double.
        let m = [
            2.0, 0.0, 0.0, 0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 8.0, 0.0, 1.0, 2.0, 3.0, 1.0,
        ];
        let inv = invert(&m).unwrap();
        let expect = [
            0.5, 0.0, 0.0, 0.0, 0.0, 0.25, 0.0, 0.0, 0.0, 0.0, 0.125, 0.0, -0.5, -0.5, -0.375, 1.0,
        ];
        assert_eq!(inv, expect);
        // The product libGLU forms is proj × model for column-major matrices.
        let mut t = IDENTITY_D;
        t[12] = 3.0;
        let p = mat_mul(&t, &m);
        assert_eq!(p[12], 2.0 * 3.0 + 1.0);
    }

    #[test]
    fn strings() {
        assert_eq!(error_string(0), Some("no error"));
        assert_eq!(error_string(0x0500), Some("invalid enumerant"));
        assert_eq!(error_string(0x0506), Some("invalid framebuffer operation"));
        assert_eq!(error_string(0x8031), Some("table too large"));
        assert_eq!(error_string(GLU_INVALID_VALUE), Some("invalid value"));
        assert_eq!(
            error_string(GLU_INCOMPATIBLE_GL_VERSION),
            Some("incompatible gl version")
        );
        assert_eq!(
            error_string(GLU_NURBS_ERROR1),
            Some("spline order un-supported")
        );
        assert_eq!(
            error_string(GLU_NURBS_ERROR34),
            Some("negative byte-stride encounteed")
        );
        assert_eq!(
            error_string(GLU_NURBS_ERROR37),
            Some("duplicate point on piecewise linear trimming curve")
        );
        assert_eq!(
            error_string(GLU_TESS_MISSING_BEGIN_POLYGON),
            Some("gluTessBeginPolygon() must precede a gluTessEndPolygon()")
        );
        assert_eq!(
            error_string(GLU_TESS_NEED_COMBINE_CALLBACK),
            Some("need combine callback")
        );
        for none in [
            1,
            0x0507,
            GLU_TESS_ERROR7,
            GLU_TESS_ERROR8,
            GLU_NURBS_ERROR1 - 1,
            GLU_NURBS_ERROR37 + 1,
            u32::MAX,
        ] {
            assert_eq!(error_string(none), None, "{none}");
            assert_eq!(error_string_c(none), None);
        }
        assert_eq!(error_string_c(GLU_OUT_OF_MEMORY), Some(c"out of memory"));
        assert_eq!(get_string(GLU_VERSION), Some("1.3"));
        assert_eq!(
            get_string(GLU_EXTENSIONS),
            Some("GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess ")
        );
        assert_eq!(get_string_c(GLU_VERSION), Some(c"1.3"));
        assert_eq!(get_string(0x1F00), None);
        // Every table entry is NUL-terminated exactly once.
        let all = ERROR_STRINGS
            .iter()
            .map(|e| e.1)
            .chain(NURBS_ERROR_STRINGS)
            .chain(TESS_ERROR_STRINGS);
        for s in all.chain([VERSION_STRING, EXTENSIONS_STRING]) {
            assert!(c_text(s).is_some(), "{s:?}");
        }
    }

    #[test]
    fn check_extension_matches_whole_space_separated_words() {
        let list = get_string(GLU_EXTENSIONS).map(str::as_bytes);
        assert!(check_extension(b"GLU_EXT_nurbs_tessellator", list));
        assert!(check_extension(b"GLU_EXT_object_space_tess", list));
        assert!(!check_extension(b"GLU_EXT", list));
        assert!(!check_extension(b"", list));
        assert!(!check_extension(b"", Some(b" ")));
        assert!(!check_extension(b"a", None));
        // A tab does not separate words.
        assert!(!check_extension(b"A", Some(b"A\tB")));
        assert!(check_extension(b"B", Some(b"  A  B ")));
    }

    #[test]
    fn quadric_state() {
        let mut q = Quadric::default();
        assert_eq!(
            (q.draw_style(), q.normals(), q.orientation(), q.texture()),
            (GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, false)
        );
        assert_eq!(q.set_normals(GLU_FILL), Err(GLU_INVALID_ENUM));
        assert_eq!(q.set_draw_style(GLU_SMOOTH), Err(GLU_INVALID_ENUM));
        assert_eq!(q.set_orientation(0), Err(GLU_INVALID_ENUM));
        assert_eq!(q, Quadric::new());
        q.set_draw_style(GLU_SILHOUETTE).unwrap();
        q.set_normals(GLU_NONE).unwrap();
        q.set_orientation(GLU_INSIDE).unwrap();
        q.set_texture(true);
        assert_eq!(
            (q.draw_style(), q.normals(), q.orientation(), q.texture()),
            (GLU_SILHOUETTE, GLU_NONE, GLU_INSIDE, true)
        );
        assert_eq!(Quadric::check_callback(GLU_ERROR), Ok(()));
        assert_eq!(
            Quadric::check_callback(GLU_TESS_BEGIN),
            Err(GLU_INVALID_ENUM)
        );
    }

    #[test]
    fn sphere_4_slices_2_stacks_as_libglu_draws_it() {
        let mut r = Recorder::default();
        Quadric::new().sphere(&mut r, 1.0, 4, 2).unwrap();
        // Captured from libGLU 9.0.2. 0xb33bbd2e is cos(π/2 rounded to float), −4.37e-8
        // (the equator's z, and the x, y of slice 1), 0xb3bbbd2e sin(π rounded to float),
        // 0x324cde2e cos(3π/2 rounded to float); the +z fan runs round from slice 4 = 0.
        let n = |x, y, z| ('N', [x, y, z]);
        let v = |x, y, z| ('V', [x, y, z]);
        let (b, e) = (('B', [GL_TRIANGLE_FAN, 0, 0]), ('E', [0; 3]));
        let z = 0xb33b_bd2e;
        let ring = [
            [0, 0x3f80_0000, z],
            [0xbf80_0000, 0x324c_de2e, z],
            [0xb3bb_bd2e, 0xbf80_0000, z],
            [0x3f80_0000, 0xb33b_bd2e, z],
            [0, 0x3f80_0000, z],
        ];
        let mut expect = vec![n(0, 0, 0x3f80_0000), b, v(0, 0, 0x3f80_0000)];
        for p in ring {
            expect.push(n(p[0], p[1], p[2]));
            expect.push(v(p[0], p[1], p[2]));
        }
        expect.push(e);
        // The −z pole's normal: (sin π · sin π, cos π · sin π, −1) in float.
        expect.extend([
            n(0x2809_aded, 0x33bb_bd2e, 0xbf80_0000),
            b,
            v(0, 0, 0xbf80_0000),
        ]);
        for p in [ring[4], ring[3], ring[2], ring[1], ring[0]] {
            expect.push(n(p[0], p[1], p[2]));
            expect.push(v(p[0], p[1], p[2]));
        }
        expect.push(e);
        assert_eq!(bits(&r), expect);
        assert_eq!(
            f(0xb33b_bd2e),
            (std::f64::consts::FRAC_PI_2 as f32 as f64).cos() as f32
        );
    }

    #[test]
    fn cylinder_flat_inside_textured_as_libglu_draws_it() {
        let mut r = Recorder::default();
        quadric(GLU_FILL, GLU_FLAT, GLU_INSIDE, true)
            .cylinder(&mut r, 1.0, 0.5, 2.0, 3, 1)
            .unwrap();
        // Captured from libGLU 9.0.2 (first two of the four vertex pairs).
        let expect_start = [
            ('B', [GL_QUAD_STRIP, 0, 0]),
            ('N', [0x3f57_1542, 0xbef8_5b42, 0x3e78_5b43]),
            ('T', [0x3f80_0000, 0x3f80_0000, 0]),
            ('V', [0, 0x3f00_0000, 0x4000_0000]),
            ('T', [0x3f80_0000, 0, 0]),
            ('V', [0, 0x3f80_0000, 0]),
            ('N', [0xbf57_1542, 0xbef8_5b42, 0x3e78_5b43]),
            ('T', [0x3f2a_aaaa, 0x3f80_0000, 0]),
            ('V', [0x3edd_b3d7, 0xbe80_0001, 0x4000_0000]),
            ('T', [0x3f2a_aaaa, 0, 0]),
            ('V', [0x3f5d_b3d7, 0xbf00_0001, 0]),
        ];
        let got = bits(&r);
        assert_eq!(got[..expect_start.len()], expect_start);
        // z normal (1 − 0.5) / √(0.25 + 4) and the xy ratio 2 / √4.25 (inside: negated).
        let length = (0.25f64 + 4.0).sqrt() as f32;
        assert_eq!(f(0x3e78_5b43), 0.5 / length);
        assert_eq!(r.vertex_count(), 8);
        assert_eq!(got.last(), Some(&('E', [0; 3])));
    }

    #[test]
    fn partial_disk_lines_as_libglu_draws_them() {
        let mut r = Recorder::default();
        quadric(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, false)
            .partial_disk(&mut r, 0.5, 1.0, 2, 1, 0.0, 90.0)
            .unwrap();
        let one = 0x3f80_0000;
        let half = 0x3f00_0000;
        let (d1, d2) = (0x3f35_04f3, 0x3eb5_04f3); // √½ and √½ / 2 in float
        let (c1, c2) = (0xb33b_bd2e, 0xb2bb_bd2e); // cos(π/2 in float), and half of it
        let strip = |pts: &[[u32; 2]]| {
            let mut v = vec![('B', [GL_LINE_STRIP, 0, 0])];
            v.extend(pts.iter().map(|p| ('V', [p[0], p[1], 0])));
            v.push(('E', [0; 3]));
            v
        };
        let mut expect = vec![('N', [0, 0, one])];
        expect.extend(strip(&[[0, one], [d1, d1], [one, c1]]));
        expect.extend(strip(&[[0, half], [d2, d2], [half, c2]]));
        expect.extend(strip(&[[0, one], [0, half]]));
        expect.extend(strip(&[[d1, d1], [d2, d2]]));
        expect.extend(strip(&[[one, c1], [half, c2]]));
        assert_eq!(bits(&r), expect);
    }

    #[test]
    fn vertex_counts_per_style() {
        let (n, m) = (7usize, 5usize);
        let count_of = |style, tex, shape: &dyn Fn(&Quadric, &mut Recorder)| {
            let mut r = Recorder::default();
            shape(&quadric(style, GLU_SMOOTH, GLU_OUTSIDE, tex), &mut r);
            r
        };
        let sphere = |q: &Quadric, r: &mut Recorder| q.sphere(r, 1.0, n as i32, m as i32).unwrap();
        let r = count_of(GLU_FILL, false, &sphere);
        assert_eq!(r.vertex_count(), 2 * (n + 2) + (m - 2) * 2 * (n + 1));
        assert_eq!(
            (count(&r, GL_TRIANGLE_FAN), count(&r, GL_QUAD_STRIP)),
            (2, m - 2)
        );
        let r = count_of(GLU_FILL, true, &sphere);
        assert_eq!(r.vertex_count(), m * 2 * (n + 1));
        assert_eq!(count(&r, GL_QUAD_STRIP), m);
        assert_eq!(
            count_of(GLU_POINT, false, &sphere).vertex_count(),
            (m + 1) * n
        );
        let r = count_of(GLU_LINE, false, &sphere);
        assert_eq!(r.vertex_count(), (m - 1) * (n + 1) + n * (m + 1));
        assert_eq!(count(&r, GL_LINE_STRIP), m - 1 + n);
        assert_eq!(bits(&count_of(GLU_SILHOUETTE, false, &sphere)), bits(&r));

        let cylinder = |q: &Quadric, r: &mut Recorder| {
            q.cylinder(r, 1.0, 0.5, 2.0, n as i32, m as i32).unwrap()
        };
        assert_eq!(
            count_of(GLU_FILL, false, &cylinder).vertex_count(),
            m * 2 * (n + 1)
        );
        assert_eq!(
            count_of(GLU_POINT, false, &cylinder).vertex_count(),
            n * (m + 1)
        );
        assert_eq!(
            count_of(GLU_LINE, false, &cylinder).vertex_count(),
            (m + 1) * (n + 1) + n * (m + 1)
        );
        assert_eq!(
            count_of(GLU_SILHOUETTE, false, &cylinder).vertex_count(),
            2 * (n + 1) + n * (m + 1)
        );

        let disk = |q: &Quadric, r: &mut Recorder| q.disk(r, 0.0, 1.0, n as i32, m as i32).unwrap();
        let r = count_of(GLU_FILL, false, &disk);
        assert_eq!(r.vertex_count(), (n + 2) + (m - 1) * 2 * (n + 1));
        assert_eq!(
            (count(&r, GL_TRIANGLE_FAN), count(&r, GL_QUAD_STRIP)),
            (1, m - 1)
        );
        let annulus =
            |q: &Quadric, r: &mut Recorder| q.disk(r, 0.5, 1.0, n as i32, m as i32).unwrap();
        assert_eq!(
            count_of(GLU_FILL, false, &annulus).vertex_count(),
            m * 2 * (n + 1)
        );
        assert_eq!(
            count_of(GLU_POINT, false, &annulus).vertex_count(),
            n * (m + 1)
        );
        assert_eq!(
            count_of(GLU_LINE, false, &annulus).vertex_count(),
            (m + 1) * (n + 1) + n * (m + 1)
        );
        assert_eq!(
            count_of(GLU_SILHOUETTE, false, &annulus).vertex_count(),
            2 * (n + 1)
        );
        let arc = |q: &Quadric, r: &mut Recorder| {
            q.partial_disk(r, 0.5, 1.0, n as i32, m as i32, 10.0, 90.0)
                .unwrap()
        };
        assert_eq!(
            count_of(GLU_POINT, false, &arc).vertex_count(),
            (n + 1) * (m + 1)
        );
        assert_eq!(
            count_of(GLU_SILHOUETTE, false, &arc).vertex_count(),
            2 * (m + 1) + 2 * (n + 1)
        );
        // Inner == outer: one strip in line style, one arc in silhouette style.
        let ring = |q: &Quadric, r: &mut Recorder| q.disk(r, 1.0, 1.0, n as i32, m as i32).unwrap();
        assert_eq!(count_of(GLU_LINE, false, &ring).vertex_count(), n + 1);
        assert_eq!(count_of(GLU_SILHOUETTE, false, &ring).vertex_count(), n + 1);
    }

    #[test]
    fn normals_per_setting() {
        let normals_of = |normals, shape: &dyn Fn(&Quadric, &mut Recorder)| {
            let mut r = Recorder::default();
            shape(&quadric(GLU_FILL, normals, GLU_OUTSIDE, false), &mut r);
            r.calls
                .iter()
                .filter(|c| matches!(c, Call::Normal(_)))
                .count()
        };
        let sphere = |q: &Quadric, r: &mut Recorder| q.sphere(r, 1.0, 6, 4).unwrap();
        assert_eq!(normals_of(GLU_NONE, &sphere), 0);
        // Smooth: one per vertex plus one for each pole.
        assert_eq!(normals_of(GLU_SMOOTH, &sphere), 2 * 8 + 2 * 2 * 7);
        // Flat: one per face (the +z fan's first ring vertex has none).
        assert_eq!(normals_of(GLU_FLAT, &sphere), 6 + 7 + 2 * 7);
        let disk = |q: &Quadric, r: &mut Recorder| q.disk(r, 0.0, 1.0, 6, 4).unwrap();
        assert_eq!(normals_of(GLU_SMOOTH, &disk), 1);
        assert_eq!(normals_of(GLU_NONE, &disk), 0);
        let mut r = Recorder::default();
        quadric(GLU_FILL, GLU_FLAT, GLU_INSIDE, false)
            .disk(&mut r, 0.0, 1.0, 6, 4)
            .unwrap();
        assert_eq!(r.calls[0], Call::Normal([0.0, 0.0, -1.0]));
    }

    #[test]
    fn bad_arguments_draw_nothing() {
        let q = Quadric::new();
        let mut r = Recorder::default();
        let bad = Err(GLU_INVALID_VALUE);
        assert_eq!(q.sphere(&mut r, 1.0, 1, 4), bad);
        assert_eq!(q.sphere(&mut r, 1.0, 4, 0), bad);
        assert_eq!(q.sphere(&mut r, -1.0, 4, 4), bad);
        assert_eq!(q.sphere(&mut r, 1.0, i32::MIN, 4), bad);
        assert_eq!(q.cylinder(&mut r, -1.0, 1.0, 1.0, 4, 4), bad);
        assert_eq!(q.cylinder(&mut r, 1.0, -1.0, 1.0, 4, 4), bad);
        assert_eq!(q.cylinder(&mut r, 1.0, 1.0, -1.0, 4, 4), bad);
        assert_eq!(q.cylinder(&mut r, 1.0, 1.0, 1.0, 1, 4), bad);
        assert_eq!(q.cylinder(&mut r, 1.0, 1.0, 1.0, 4, 0), bad);
        assert_eq!(q.cylinder(&mut r, 2.0, 2.0, 0.0, 4, 4), bad); // zero length
        assert_eq!(q.disk(&mut r, 0.0, 0.0, 4, 4), bad);
        assert_eq!(q.disk(&mut r, -0.5, 1.0, 4, 4), bad);
        assert_eq!(q.disk(&mut r, 2.0, 1.0, 4, 4), bad);
        assert_eq!(q.disk(&mut r, 0.0, 1.0, 1, 4), bad);
        assert_eq!(q.disk(&mut r, 0.0, 1.0, 4, 0), bad);
        assert_eq!(q.partial_disk(&mut r, 0.0, 1.0, 4, -3, 0.0, 90.0), bad);
        assert!(r.calls.is_empty());
        // A zero-radius sphere and a zero-height cone are fine.
        assert_eq!(q.sphere(&mut r, 0.0, 4, 4), Ok(()));
        assert_eq!(q.cylinder(&mut r, 1.0, 0.0, 0.0, 4, 4), Ok(()));
    }

    #[test]
    fn counts_are_clamped() {
        let q = quadric(GLU_POINT, GLU_NONE, GLU_OUTSIDE, false);
        let mut r = Recorder::default();
        // libGLU draws at most 239 slices and 239 sphere stacks.
        q.sphere(&mut r, 1.0, i32::MAX, i32::MAX).unwrap();
        assert_eq!(r.vertex_count(), 240 * 239);
        // Cylinder stacks and disk loops are clamped by litgl only.
        let mut r = Recorder::default();
        q.cylinder(&mut r, 1.0, 1.0, 1.0, 2, i32::MAX).unwrap();
        assert_eq!(r.vertex_count(), 2 * (MAX_STACKS as usize + 1));
        let mut r = Recorder::default();
        q.disk(&mut r, 0.5, 1.0, 2, i32::MAX).unwrap();
        assert_eq!(r.vertex_count(), 2 * (MAX_STACKS as usize + 1));
    }

    #[test]
    fn sweep_angles_are_normalised_as_in_libglu() {
        let q = quadric(GLU_LINE, GLU_NONE, GLU_OUTSIDE, false);
        let draw = |start, sweep| {
            let mut r = Recorder::default();
            q.partial_disk(&mut r, 0.5, 1.0, 8, 2, start, sweep)
                .unwrap();
            bits(&r)
        };
        // Below −360 becomes a full +360 turn, above 360 is 360.
        assert_eq!(draw(0.0, -400.0), draw(0.0, 360.0));
        assert_eq!(draw(30.0, 1000.0), draw(30.0, 360.0));
        assert_eq!(draw(0.0, 360.0), {
            let mut r = Recorder::default();
            q.disk(&mut r, 0.5, 1.0, 8, 2).unwrap();
            bits(&r)
        });
        // A negative sweep starts at start + sweep.
        assert_eq!(draw(0.0, -90.0), draw(-90.0, 90.0));
        // −360 exactly becomes 360 from −360, which is a full disk (slices edges only).
        let mut r = Recorder::default();
        q.partial_disk(&mut r, 0.5, 1.0, 8, 2, 0.0, -360.0).unwrap();
        assert_eq!(count(&r, GL_LINE_STRIP), 3 + 8);
    }

    #[test]
    fn nan_and_infinite_inputs_do_not_panic() {
        for style in [GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE] {
            for normals in [GLU_SMOOTH, GLU_FLAT, GLU_NONE] {
                for orientation in [GLU_OUTSIDE, GLU_INSIDE] {
                    for tex in [false, true] {
                        let q = quadric(style, normals, orientation, tex);
                        let mut r = Recorder::default();
                        for x in [f64::NAN, f64::INFINITY, f64::MAX, 0.0] {
                            let _ = q.sphere(&mut r, x, 5, 239);
                            let _ = q.cylinder(&mut r, x, 1.0, x, 5, 3);
                            let _ = q.cylinder(&mut r, 1.0, x, 1.0, 239, 2);
                            let _ = q.partial_disk(&mut r, 0.0, x, 5, 3, x, x);
                            let _ = q.partial_disk(&mut r, x, x, 5, 3, 0.0, x);
                            let _ = q.disk(&mut r, x, 1.0, 2, 1);
                        }
                    }
                }
            }
        }
        let nan = [f64::NAN; 16];
        assert_eq!(
            project([f64::NAN; 3], &nan, &nan, &[0, 0, 1, 1]).map(|v| v[0].is_nan()),
            Some(true)
        );
        assert!(unproject([0.0; 3], &nan, &nan, &[0, 0, 1, 1]).is_some());
        let _ = unproject(
            [0.0; 3],
            &[f64::INFINITY; 16],
            &IDENTITY_D,
            &[i32::MIN, i32::MAX, 0, -1],
        );
        let _ = pick_matrix(
            f64::INFINITY,
            f64::NAN,
            1.0,
            1.0,
            &[i32::MIN, i32::MAX, i32::MIN, i32::MAX],
        );
    }

    /// One quadric call of the comparison with libGLU.
    #[derive(Clone, Copy, Debug)]
    enum Shape {
        /// gluSphere(radius, slices, stacks).
        Sphere(f64, GLint, GLint),
        /// gluCylinder(base, top, height, slices, stacks).
        Cylinder(f64, f64, f64, GLint, GLint),
        /// gluDisk(inner, outer, slices, loops).
        Disk(f64, f64, GLint, GLint),
        /// gluPartialDisk(inner, outer, slices, loops, start, sweep).
        PartialDisk(f64, f64, GLint, GLint, f64, f64),
    }

    /// The combinations of a shape and quadric state where libGLU 9.0 reads normal tables
    /// it never filled (see [`Quadric`]): its output there depends on stack garbage, so they
    /// are left out of the comparison. Sphere and cylinder with GLU_FLAT in GLU_POINT or
    /// GLU_SILHOUETTE style; a filled, untextured, GLU_SMOOTH sphere with more stacks than
    /// slices (after the clamp to 239).
    fn excluded(shape: Shape, style: GLenum, normals: GLenum, texture: bool) -> bool {
        let flat_unfilled = normals == GLU_FLAT && (style == GLU_POINT || style == GLU_SILHOUETTE);
        match shape {
            Shape::Cylinder(..) => flat_unfilled,
            Shape::Sphere(_, slices, stacks) => {
                flat_unfilled
                    || (style == GLU_FILL
                        && normals == GLU_SMOOTH
                        && !texture
                        && stacks.min(MAX_SPHERE_STACKS) > slices.min(MAX_SLICES))
            }
            Shape::Disk(..) | Shape::PartialDisk(..) => false,
        }
    }

    /// 64-bit FNV-1a.
    struct Fnv(u64);

    impl Fnv {
        fn byte(&mut self, b: u8) {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
        fn word(&mut self, w: u32) {
            w.to_le_bytes().into_iter().for_each(|b| self.byte(b));
        }
        fn floats(&mut self, v: &[f32]) {
            v.iter().for_each(|x| self.word(x.to_bits()));
        }
    }

    /// The digest of one draw style of one shape, as the tracer below computes it: for
    /// every normals (GLU_SMOOTH, GLU_FLAT, GLU_NONE) × orientation (GLU_OUTSIDE,
    /// GLU_INSIDE) × texture (off, on) in that nesting order, unless [`excluded`], the
    /// byte `Q`, then each call (`B` mode, `E`, `N` x y z, `T` s t, `V` x y z, every value
    /// a little-endian u32, floats as their bits), then `X` and the error code (0 if
    /// none). Returns the number of GL calls and the hash.
    fn libglu_digest(shape: Shape, style: GLenum) -> (usize, u64) {
        let mut h = Fnv(0xcbf2_9ce4_8422_2325);
        let mut calls = 0;
        for normals in [GLU_SMOOTH, GLU_FLAT, GLU_NONE] {
            for orientation in [GLU_OUTSIDE, GLU_INSIDE] {
                for texture in [false, true] {
                    if excluded(shape, style, normals, texture) {
                        continue;
                    }
                    let q = quadric(style, normals, orientation, texture);
                    let mut r = Recorder::default();
                    let result = match shape {
                        Shape::Sphere(radius, slices, stacks) => {
                            q.sphere(&mut r, radius, slices, stacks)
                        }
                        Shape::Cylinder(base, top, height, slices, stacks) => {
                            q.cylinder(&mut r, base, top, height, slices, stacks)
                        }
                        Shape::Disk(inner, outer, slices, loops) => {
                            q.disk(&mut r, inner, outer, slices, loops)
                        }
                        Shape::PartialDisk(inner, outer, slices, loops, start, sweep) => {
                            q.partial_disk(&mut r, inner, outer, slices, loops, start, sweep)
                        }
                    };
                    h.byte(b'Q');
                    for call in &r.calls {
                        match call {
                            Call::Begin(mode) => {
                                h.byte(b'B');
                                h.word(*mode);
                            }
                            Call::End => h.byte(b'E'),
                            Call::Normal(v) => {
                                h.byte(b'N');
                                h.floats(v);
                            }
                            Call::TexCoord(v) => {
                                h.byte(b'T');
                                h.floats(v);
                            }
                            Call::Vertex(v) => {
                                h.byte(b'V');
                                h.floats(v);
                            }
                        }
                    }
                    h.byte(b'X');
                    h.word(result.err().unwrap_or(0));
                    calls += r.calls.len();
                }
            }
        }
        (calls, h.0)
    }

    /// Each shape with the (number of calls, digest) per draw style (GLU_FILL, GLU_POINT,
    /// GLU_LINE, GLU_SILHOUETTE) that libGLU 9.0.2 (Debian bookworm's libglu1-mesa
    /// 9.0.2-1.1, x86-64) gives, computed by this C program with the rows of this table
    /// as its input:
    ///
    /// ```text
    /// grep -o '^ *(Shape::[^)]*)' src/glu.rs | sed 's/^ *(//' | ./trace
    /// ```
    ///
    /// It defines glBegin, glEnd, glNormal3f, glTexCoord2f and glVertex3f itself, so that
    /// the dynamic linker binds libGLU's calls to them rather than to libGL's (every GL
    /// call of libGLU's quadrics is one of these five), and prints the rows below:
    ///
    /// ```c
    /// // cc -rdynamic trace.c -lGLU -lGL -o trace
    /// #include <GL/glu.h>
    /// #include <stdint.h>
    /// #include <stdio.h>
    /// #include <stdlib.h>
    /// #include <string.h>
    /// static uint64_t h; static unsigned long n; static GLenum err;
    /// static void b(unsigned x) { h = (h ^ (uint8_t)x) * 0x100000001b3ULL; }
    /// static void w(uint32_t x) { for (int i = 0; i < 32; i += 8) b(x >> i); }
    /// static void f(float x) { uint32_t u; memcpy(&u, &x, 4); w(u); }
    /// void glBegin(GLenum m) { n++; b('B'); w(m); }
    /// void glEnd(void) { n++; b('E'); }
    /// void glNormal3f(float x, float y, float z) { n++; b('N'); f(x); f(y); f(z); }
    /// void glTexCoord2f(float s, float t) { n++; b('T'); f(s); f(t); }
    /// void glVertex3f(float x, float y, float z) { n++; b('V'); f(x); f(y); f(z); }
    /// static void GLAPIENTRY on_error(GLenum e) { err = e; }
    /// int main(void) {
    ///     GLenum st[] = {GLU_FILL, GLU_POINT, GLU_LINE, GLU_SILHOUETTE};
    ///     GLenum nm[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE}, ori[] = {GLU_OUTSIDE, GLU_INSIDE};
    ///     GLUquadric *q = gluNewQuadric();
    ///     gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    ///     char line[256], kind[16];
    ///     while (fgets(line, sizeof line, stdin)) {
    ///         double a[6] = {0}; int k = 0; char *p = strchr(line, '(');
    ///         if (!p || sscanf(line, "Shape::%15[A-Za-z]", kind) != 1) continue;
    ///         for (*strchr(p, ')') = 0, p++; k < 6 && *p; k++) a[k] = strtod(p, &p), p += *p == ',' ? 2 : 0;
    ///         int sph = !strcmp(kind, "Sphere"), cyl = !strcmp(kind, "Cylinder");
    ///         int sl = (int)a[sph ? 1 : cyl ? 3 : 2], stk = (int)a[sph ? 2 : cyl ? 4 : 3];
    ///         printf("        (%s), [", line);
    ///         for (int s = 0; s < 4; s++) {
    ///             h = 0xcbf29ce484222325ULL; n = 0;
    ///             gluQuadricDrawStyle(q, st[s]);
    ///             for (int i = 0; i < 12; i++) {
    ///                 int t = i & 1, o = i >> 1 & 1, m = i >> 2;
    ///                 /* Skipped: libGLU reads normal tables it never filled (see `excluded`). */
    ///                 if ((sph || cyl) && nm[m] == GLU_FLAT && (st[s] == GLU_POINT || st[s] == GLU_SILHOUETTE)) continue;
    ///                 if (sph && st[s] == GLU_FILL && nm[m] == GLU_SMOOTH && !t && (stk > 239 ? 239 : stk) > (sl > 239 ? 239 : sl)) continue;
    ///                 gluQuadricNormals(q, nm[m]); gluQuadricOrientation(q, ori[o]); gluQuadricTexture(q, t);
    ///                 b('Q'); err = 0;
    ///                 if (sph) gluSphere(q, a[0], sl, stk);
    ///                 else if (cyl) gluCylinder(q, a[0], a[1], a[2], sl, stk);
    ///                 else if (!strcmp(kind, "Disk")) gluDisk(q, a[0], a[1], sl, stk);
    ///                 else gluPartialDisk(q, a[0], a[1], sl, stk, a[4], a[5]);
    ///                 b('X'); w(err);
    ///             }
    ///             printf("(%lu, 0x%016llx)%s", n, (unsigned long long)h, s < 3 ? ", " : "]),\n");
    ///         }
    ///     }
    ///     return 0;
    /// }
    /// ```
    #[rustfmt::skip]
    const LIBGLU_CASES: &[(Shape, [(usize, u64); 4])] = &[
        (Shape::Cylinder(1.0, 0.5, 2.0, 3, 1), [(200, 0x2756c81c6f17c107), (100, 0xd36e6076f1956e11), (460, 0x6cd074720e496391), (292, 0x7fb377525ae2ab39)]),
        (Shape::Cylinder(1.0, 1.0, 1.0, 8, 4), [(1680, 0x55fb704f7d888c8b), (528, 0xd586f62033e1e6c1), (2266, 0x507608b6810947df), (960, 0xdef493b95829fd45)]),
        (Shape::Cylinder(0.0, 1.5, 2.5, 7, 3), [(1128, 0xf904055235465171), (380, 0x7cb1e6cc1ef28d95), (1656, 0x9ef05cd0d69b6c85), (764, 0x1ea32efee5747015)]),
        (Shape::Cylinder(0.75, 0.0, 1.0, 12, 5), [(2980, 0x2123baa40bb32373), (928, 0x0e165b7cd6d0d335), (3852, 0x7a87d309af8c9d8d), (1552, 0x9bc8ef6b36b91345)]),
        (Shape::Cylinder(1.0, 0.0, 0.0, 5, 2), [(576, 0x40a5a94bcdc3a40b), (216, 0x899e6cb2fff5619d), (970, 0x638034c78b74359d), (504, 0xb52842edf40c0b85)]),
        (Shape::Cylinder(0.3, 0.7, 0.1, 2, 2), [(312, 0xe4689ae10ef296c5), (96, 0x0239ac23d303c935), (478, 0x8f3da73eeb162975), (240, 0x0fcd33a75da595e1)]),
        (Shape::Cylinder(1.0, 0.5, 2.0, 400, 2), [(21168, 0xee1ecad9e5f13221), (9576, 0xb5db45c100146f79), (39346, 0x2ebf79ff96976855), (21096, 0x9f13660a15ffdafd)]),
        (Shape::Cylinder(2.0, 1.0, 3.0, 17, 300), [(244800, 0x972ca3aa233275a5), (61488, 0x4329eddf4d205ced), (240742, 0x3fc1d6611fd4a323), (62352, 0xeb2c5ae5ef158b3d)]),
        (Shape::Cylinder(0.123, 4.56, 7.89, 13, 11), [(7040, 0x9bc7ab8192379fa5), (1940, 0x7369486289416581), (7880, 0x17ad05381a7c5a21), (2612, 0x83ea416d28ae8e9d)]),
        (Shape::Cylinder(1e-3, 2.5e3, 0.333, 239, 1), [(10584, 0xe27e6f4a3e507a9b), (6708, 0xa94b771a5d5392a5), (28780, 0xcec8d051b81a83f5), (18228, 0x13f790d147bb62c5)]),
        (Shape::Cylinder(1.0, 1.0, 1.0, 1, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(1.0, 1.0, 1.0, -5, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(1.0, 1.0, 1.0, 4, 0), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(-1.0, 1.0, 1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(1.0, -1.0, 1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(1.0, 1.0, -1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Cylinder(2.0, 2.0, 0.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Sphere(1.0, 8, 4), [(1694, 0x27a24886cf1226b2), (656, 0xafae6adcbe7c50f1), (2006, 0xce215b669fcbf571), (1248, 0x6245f43f72b5b295)]),
        (Shape::Sphere(1.5, 3, 1), [(250, 0x85b79c607f31087d), (112, 0x59ed3e965112dd59), (228, 0x27e21dca39c09945), (144, 0xbc955a0a25c098b5)]),
        (Shape::Sphere(0.5, 2, 2), [(302, 0xc4fd2a1d649a2313), (112, 0x0f5d5623df09a5ad), (306, 0x1230a1db1e22d653), (192, 0xe890c2eca4d479f5)]),
        (Shape::Sphere(2.0, 12, 7), [(4342, 0x7da98d5e152b5809), (1552, 0x7aaa525cf046af59), (4956, 0x46505db15b3d8eb9), (3072, 0x66ae9ef30f48d795)]),
        (Shape::Sphere(1.0, 5, 9), [(2298, 0x6fd7225122b94b99), (816, 0x6a1002f5daef6d65), (2860, 0x093372223fccf02d), (1776, 0xd2027c21c4a8fc65)]),
        (Shape::Sphere(0.0, 4, 3), [(726, 0xbf65a525317a382b), (272, 0x2cd5fb90ef2b6625), (820, 0xb76ae548efcee759), (512, 0xc76a83007cd3c815)]),
        (Shape::Sphere(1.0, 250, 3), [(30806, 0x2b1b5ba8017dc62f), (15312, 0xa389f98cb2298f35), (43120, 0x1d8f53e478616355), (26832, 0xb82b5250ee22dd15)]),
        (Shape::Sphere(1.0, 3, 250), [(42994, 0x4ed5699d64d7e895), (11536, 0x74b69a6b1971282d), (49256, 0xd1e9e40acc8da8bd), (30608, 0xed2824efb2574125)]),
        (Shape::Sphere(3.7, 13, 6), [(3966, 0xd75e08108e014e20), (1472, 0x4a043a34e4972309), (4618, 0xc01150fbce9a9e2f), (2864, 0x1475a3df4e46d38d)]),
        (Shape::Sphere(0.01, 16, 16), [(13182, 0xd5764a97eb668d0c), (4368, 0xecb62c8280aae075), (14446, 0x16bdd86b40b97233), (8928, 0xe140b18fc12b6361)]),
        (Shape::Sphere(1.0, 1, 4), [(0, 0xd5ca76cd9a561021), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Sphere(1.0, 4, 0), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Sphere(-1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55), (0, 0x394be81fb60e621d), (0, 0xd182f34e12da1a55)]),
        (Shape::Disk(0.0, 1.0, 8, 3), [(908, 0xf2b81755f5f5ad75), (608, 0x9f318d08947addcd), (1520, 0x0886522600a74059), (380, 0xfd4e911a5748646d)]),
        (Shape::Disk(0.5, 1.0, 7, 2), [(632, 0x3ed206150e493ab9), (410, 0xd8f61ad9d74db015), (1058, 0xe029b4c2c218ad65), (344, 0xb0f9b72c28ed6e81)]),
        (Shape::Disk(1.0, 1.0, 6, 3), [(836, 0x9e064e7d3877689d), (464, 0xba3c4a86a8e7f155), (158, 0x86040114759668c1), (158, 0x86040114759668c1)]),
        (Shape::Disk(0.0, 2.0, 2, 1), [(104, 0xc360d39159fa6b95), (104, 0xb5da36a6b9a9a605), (284, 0x50687a04714ba305), (164, 0xe8d736ff3bb03841)]),
        (Shape::Disk(0.25, 3.0, 300, 4), [(34664, 0x6b2ce7f564f949a5), (21542, 0xf4dfe9bbd857d98b), (48974, 0xd6f6f7e345c3ba23), (8696, 0xe747a1e8f464833d)]),
        (Shape::Disk(0.0, 1.0, 5, 1), [(158, 0x8fd009cdec384f3d), (212, 0x2d91948ad2785d91), (572, 0x4e1f8305ecad5185), (272, 0x2e6728e8c74421f1)]),
        (Shape::Disk(0.0, 0.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
        (Shape::Disk(-0.5, 1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
        (Shape::Disk(2.0, 1.0, 4, 4), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
        (Shape::Disk(0.0, 1.0, 1, 4), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
        (Shape::Disk(0.0, 1.0, 4, 0), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
        (Shape::PartialDisk(0.5, 1.0, 6, 2, 10.0, 90.0), [(560, 0xe5174482e3c5865b), (410, 0x046765911e7bb313), (1004, 0xa796a201d02b6101), (464, 0xb6c31699fdbaf8f9)]),
        (Shape::PartialDisk(0.0, 1.0, 8, 3, 30.0, -120.0), [(908, 0xe267a096be8f000f), (680, 0x252050285558901d), (1616, 0xcc29226bb04e41ed), (572, 0x6f9c1a1bd67a62c1)]),
        (Shape::PartialDisk(0.5, 1.0, 5, 2, 0.0, 400.0), [(488, 0x2909c5d725294dfd), (302, 0x7a28cde91fa7c925), (794, 0x4b7e71fa23d2409d), (272, 0x0a7496b93b765bcd)]),
        (Shape::PartialDisk(0.5, 1.0, 5, 2, 45.0, -400.0), [(488, 0x47208e9f98ebfb0d), (302, 0x8a79890e34087ecd), (794, 0xe10718dcaf8127f5), (272, 0xc3e6d0f9046f4a09)]),
        (Shape::PartialDisk(1.0, 1.0, 7, 3, 20.0, 200.0), [(944, 0x2bf6116782e9c02d), (608, 0x185f72797d25b0dd), (176, 0xfb952c25c5430b71), (368, 0xfe675f1390d76ef1)]),
        (Shape::PartialDisk(0.0, 2.0, 9, 4, -75.0, 270.0), [(1382, 0x1df769e3b443a553), (932, 0xfb37d0d9b02860a1), (2168, 0x94fd6bb71c12f175), (644, 0x2a6661ecb4304759)]),
        (Shape::PartialDisk(0.3, 0.9, 4, 1, 0.0, 360.0), [(212, 0xf74477a795e9204d), (176, 0x4ba0c769f00879ad), (476, 0x807d31922a5cf145), (236, 0x31b606c013ab5edd)]),
        (Shape::PartialDisk(0.0, 1.0, 3, 2, 0.0, -360.0), [(290, 0xccb0d84d768cc991), (194, 0x30ce456494349ba5), (530, 0xd469426da863d21d), (200, 0x51908295e7c76cb1)]),
        (Shape::PartialDisk(0.2, 1.0, 10, 3, 123.4, 0.0), [(1268, 0x124888e0c02d1b01), (824, 0x6129b8566baa68e5), (1952, 0x6ea52143c789d04d), (644, 0x4f2137405491907d)]),
        (Shape::PartialDisk(0.0, 1.0, 6, 2, 90.0, 360.0), [(452, 0x6a928f2d1ec4b55f), (356, 0xce7ea404e1610fc1), (926, 0xb68ca15221058359), (308, 0x89c4dbd1326b5e6d)]),
        (Shape::PartialDisk(1.0, 1.0, 5, 2, 0.0, 360.0), [(488, 0xa67ca3764f69745d), (302, 0x12126d25384555db), (140, 0x1587f8323b859b55), (140, 0x1587f8323b859b55)]),
        (Shape::PartialDisk(0.7, 2.5, 11, 5, -33.3, -77.7), [(2288, 0x009ddbfa305dead3), (1328, 0x50aad6edb9930049), (3032, 0xde19ce708635b8ed), (752, 0xd1f2f1447c0cf1bd)]),
        (Shape::PartialDisk(0.0, 1.0, 400, 2, 5.0, 355.0), [(13034, 0xbf7119807674f4d7), (12992, 0xdd4b76e97cac7f8d), (31760, 0x894338356cd7bc89), (8852, 0x1d0010cae28cbbbd)]),
        (Shape::PartialDisk(0.5, 1.0, 4, 2, 0.0, -90.0), [(416, 0x429c0562d52d6f69), (302, 0x9d8ebf0019afa3ed), (740, 0x1ceaa2d36f024235), (392, 0xf13f2de37fc02d0d)]),
        (Shape::PartialDisk(0.5, 1.0, 4, 0, 0.0, 90.0), [(0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d), (0, 0x394be81fb60e621d)]),
    ];

    #[test]
    fn quadrics_match_libglu_call_for_call() {
        let styles = [GLU_FILL, GLU_POINT, GLU_LINE, GLU_SILHOUETTE];
        let mut mismatches = Vec::new();
        for (k, &(shape, expect)) in LIBGLU_CASES.iter().enumerate() {
            for (&style, &want) in styles.iter().zip(expect.iter()) {
                let got = libglu_digest(shape, style);
                if got != want {
                    mismatches.push(format!(
                        "row {k} {shape:?} style {style}: libGLU {want:x?}, litgl {got:x?}"
                    ));
                }
            }
        }
        assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
    }

    /// The matrix helpers and gluProject / gluUnProject / gluUnProject4 against libGLU
    /// 9.0.2 (the same Debian build as [`LIBGLU_CASES`]): 500 pseudo-random argument sets
    /// and the rejected cases, hashed as this C program hashes libGLU's GL calls (its own
    /// glMultMatrixd, glMultMatrixf, glTranslated, glTranslatef, glScalef and glOrtho take
    /// libGLU's calls) and results; it prints the expected (calls, hash):
    ///
    /// ```c
    /// /* cc -rdynamic mtrace.c -lGLU -lGL -o mtrace */
    /// #include <GL/glu.h>
    /// #include <stdint.h>
    /// #include <stdio.h>
    /// #include <string.h>
    /// static uint64_t h = 0xcbf29ce484222325ULL, rng = 1; static unsigned long n;
    /// static void b(unsigned x) { h = (h ^ (uint8_t)x) * 0x100000001b3ULL; }
    /// static void w(uint32_t x) { for (int i = 0; i < 32; i += 8) b(x >> i); }
    /// static void f(float x) { uint32_t u; memcpy(&u, &x, 4); w(u); }
    /// static void d(double x) { uint64_t u; memcpy(&u, &x, 8); w((uint32_t)u); w(u >> 32); }
    /// void glMultMatrixd(const double *m) { n++; b('D'); for (int i = 0; i < 16; i++) d(m[i]); }
    /// void glMultMatrixf(const float *m) { n++; b('F'); for (int i = 0; i < 16; i++) f(m[i]); }
    /// void glTranslated(double x, double y, double z) { n++; b('t'); d(x); d(y); d(z); }
    /// void glTranslatef(float x, float y, float z) { n++; b('T'); f(x); f(y); f(z); }
    /// void glScalef(float x, float y, float z) { n++; b('S'); f(x); f(y); f(z); }
    /// void glOrtho(double l, double r, double bo, double t, double ne, double fa) {
    ///     n++; b('O'); d(l); d(r); d(bo); d(t); d(ne); d(fa); }
    /// /* uniform in [lo, lo + span) */
    /// static double u(double lo, double span) {
    ///     rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    ///     return lo + (double)(rng >> 11) / 9007199254740992.0 * span;
    /// }
    /// int main(void) {
    ///     for (int k = 0; k < 500; k++) {
    ///         double a[16], m[16], p[16], o[4]; GLint vp[4];
    ///         for (int i = 0; i < 16; i++) a[i] = u(-10, 20);
    ///         for (int i = 0; i < 16; i++) m[i] = u(-2, 4);
    ///         for (int i = 0; i < 16; i++) p[i] = u(-2, 4);
    ///         for (int i = 0; i < 4; i++) vp[i] = (GLint)u(i < 2 ? -50 : 1, i < 2 ? 100 : 999);
    ///         gluPerspective(a[0] * 9 + 90, a[1] / 4 + 2.5, a[2] + 10, a[3] * k / 100);
    ///         gluLookAt(a[4], a[5], a[6], a[7], a[8], a[9], a[10], a[11], a[12]);
    ///         gluPickMatrix(a[13], a[14], a[15] / 2, a[0] - 5, vp);
    ///         gluOrtho2D(a[1], a[2], a[3], a[4]);
    ///         GLint r = gluProject(a[5], a[6], a[7], m, p, vp, &o[0], &o[1], &o[2]);
    ///         b('P'); w(r); if (r) { d(o[0]); d(o[1]); d(o[2]); }
    ///         r = gluUnProject(a[8], a[9], a[10], m, p, vp, &o[0], &o[1], &o[2]);
    ///         b('U'); w(r); if (r) { d(o[0]); d(o[1]); d(o[2]); }
    ///         r = gluUnProject4(a[11], a[12], a[13], a[14], m, p, vp, a[15], a[0], &o[0], &o[1], &o[2], &o[3]);
    ///         b('4'); w(r); if (r) { d(o[0]); d(o[1]); d(o[2]); d(o[3]); }
    ///     }
    ///     /* What libGLU rejects: no GL call, GL_FALSE. */
    ///     double z[16] = {0}, id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, o[4];
    ///     GLint vp[4] = {0, 0, 100, 100};
    ///     gluPerspective(0, 1, 1, 2); gluPerspective(45, 0, 1, 2); gluPerspective(45, 1, 2, 2);
    ///     gluPerspective(360, 1, 1, 10); gluPickMatrix(1, 1, 0, 1, vp); gluPickMatrix(1, 1, 1, -1, vp);
    ///     b('P'); w(gluProject(1, 2, 3, id, z, vp, &o[0], &o[1], &o[2]));
    ///     b('U'); w(gluUnProject(1, 2, 3, z, id, vp, &o[0], &o[1], &o[2]));
    ///     b('4'); w(gluUnProject4(1, 2, 3, 0, id, id, vp, 0, 1, &o[0], &o[1], &o[2], &o[3]));
    ///     printf("(%lu, 0x%016llx)\n", n, (unsigned long long)h);
    ///     return 0;
    /// }
    /// ```
    #[test]
    fn matrices_and_projection_match_libglu() {
        let mut h = Fnv(0xcbf2_9ce4_8422_2325);
        let mut calls = 0usize;
        let mut rng = 1u64;
        let mut u = |lo: f64, span: f64| {
            rng = rng
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            lo + (rng >> 11) as f64 / 9_007_199_254_740_992.0 * span
        };
        let doubles = |h: &mut Fnv, v: &[f64]| {
            for x in v {
                let bits = x.to_bits();
                h.word(bits as u32);
                h.word((bits >> 32) as u32);
            }
        };
        let result = |h: &mut Fnv, tag: u8, v: Option<&[f64]>| {
            h.byte(tag);
            h.word(u32::from(v.is_some()));
            if let Some(v) = v {
                doubles(h, v);
            }
        };
        for k in 0..500 {
            let a: [f64; 16] = std::array::from_fn(|_| u(-10.0, 20.0));
            let m: [f64; 16] = std::array::from_fn(|_| u(-2.0, 4.0));
            let p: [f64; 16] = std::array::from_fn(|_| u(-2.0, 4.0));
            // As C's (GLint) cast: truncated towards zero.
            let vp: [GLint; 4] = std::array::from_fn(|i| {
                (if i < 2 {
                    u(-50.0, 100.0)
                } else {
                    u(1.0, 999.0)
                }) as GLint
            });
            let far = a[3] * f64::from(k) / 100.0;
            if let Some(pm) = perspective(a[0] * 9.0 + 90.0, a[1] / 4.0 + 2.5, a[2] + 10.0, far) {
                calls += 1;
                h.byte(b'D');
                doubles(&mut h, &pm);
            }
            let l = look_at(
                [a[4], a[5], a[6]],
                [a[7], a[8], a[9]],
                [a[10], a[11], a[12]],
            );
            calls += 2;
            h.byte(b'F');
            h.floats(&l.matrix);
            h.byte(b't');
            doubles(&mut h, &l.translation);
            if let Some(pick) = pick_matrix(a[13], a[14], a[15] / 2.0, a[0] - 5.0, &vp) {
                calls += 2;
                h.byte(b'T');
                h.floats(&pick.translation);
                h.byte(b'S');
                h.floats(&pick.scale);
            }
            calls += 1;
            h.byte(b'O');
            doubles(&mut h, &ortho_2d(a[1], a[2], a[3], a[4]));
            let o = project([a[5], a[6], a[7]], &m, &p, &vp);
            result(&mut h, b'P', o.as_ref().map(|v| &v[..]));
            let o = unproject([a[8], a[9], a[10]], &m, &p, &vp);
            result(&mut h, b'U', o.as_ref().map(|v| &v[..]));
            let o = unproject4([a[11], a[12], a[13], a[14]], &m, &p, &vp, a[15], a[0]);
            result(&mut h, b'4', o.as_ref().map(|v| &v[..]));
        }
        // What libGLU rejects: no GL call, GL_FALSE.
        let vp = [0, 0, 100, 100];
        assert_eq!(perspective(0.0, 1.0, 1.0, 2.0), None);
        assert_eq!(perspective(45.0, 0.0, 1.0, 2.0), None);
        assert_eq!(perspective(45.0, 1.0, 2.0, 2.0), None);
        let pm = perspective(360.0, 1.0, 1.0, 10.0).unwrap();
        calls += 1;
        h.byte(b'D');
        doubles(&mut h, &pm);
        assert_eq!(pick_matrix(1.0, 1.0, 0.0, 1.0, &vp), None);
        assert_eq!(pick_matrix(1.0, 1.0, 1.0, -1.0, &vp), None);
        let zero = [0.0; 16];
        let o = project([1.0, 2.0, 3.0], &IDENTITY_D, &zero, &vp);
        result(&mut h, b'P', o.as_ref().map(|v| &v[..]));
        let o = unproject([1.0, 2.0, 3.0], &zero, &IDENTITY_D, &vp);
        result(&mut h, b'U', o.as_ref().map(|v| &v[..]));
        let o = unproject4(
            [1.0, 2.0, 3.0, 0.0],
            &IDENTITY_D,
            &IDENTITY_D,
            &vp,
            0.0,
            1.0,
        );
        result(&mut h, b'4', o.as_ref().map(|v| &v[..]));
        assert_eq!((calls, h.0), (2123, 0x790b_ba0e_bb77_2498));
    }
}
