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
        return NURBS_ERROR_STRINGS.get((code - GLU_NURBS_ERROR1) as usize).copied();
    }
    if (GLU_TESS_ERROR1..=GLU_TESS_ERROR6).contains(&code) {
        return TESS_ERROR_STRINGS.get((code - GLU_TESS_ERROR1) as usize).copied();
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
    LookAt { matrix: m, translation: [-eye[0], -eye[1], -eye[2]] }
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
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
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
/// ((vp[2] − 2(x − vp[0])) / Δx, (vp[3] − 2(y − vp[1])) / Δy, 0), scale
/// (vp[2] / Δx, vp[3] / Δy, 1).
pub fn pick_matrix(x: f64, y: f64, delta_x: f64, delta_y: f64, viewport: &[GLint; 4]) -> Option<PickMatrix> {
    if delta_x <= 0.0 || delta_y <= 0.0 {
        return None;
    }
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    Some(PickMatrix {
        translation: [((vw - 2.0 * (x - vx)) / delta_x) as f32, ((vh - 2.0 * (y - vy)) / delta_y) as f32, 0.0],
        scale: [(vw / delta_x) as f32, (vh / delta_y) as f32, 1.0],
    })
}

const IDENTITY_D: [f64; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

/// m · v for a column-major m, each component summed left to right:
/// ((v0·m[i] + v1·m[4+i]) + v2·m[8+i]) + v3·m[12+i].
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
            r[i * 4 + j] =
                a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j] + a[i * 4 + 3] * b[12 + j];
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
/// right), divide x, y, z by w, map each to v · 0.5 + 0.5, then x · vp[2] + vp[0] and
/// y · vp[3] + vp[1].
pub fn project(obj: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: &[GLint; 4]) -> Option<[f64; 3]> {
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
/// ((x − vp[0]) / vp[2] · 2 − 1, (y − vp[1]) / vp[3] · 2 − 1, z · 2 − 1, 1), then x, y, z
/// divided by w.
pub fn unproject(win: [f64; 3], model: &[f64; 16], proj: &[f64; 16], viewport: &[GLint; 4]) -> Option<[f64; 3]> {
    let inverse = invert(&mat_mul(model, proj))?;
    let [vx, vy, vw, vh] = viewport.map(f64::from);
    let v = [(win[0] - vx) / vw * 2.0 - 1.0, (win[1] - vy) / vh * 2.0 - 1.0, win[2] * 2.0 - 1.0, 1.0];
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
///   (t[stacks] · s, t'[stacks] · s, c), with t, t' the slice sine / cosine tables and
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
        Quadric { draw_style: GLU_FILL, normals: GLU_SMOOTH, orientation: GLU_OUTSIDE, texture: false }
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
        if which == GLU_ERROR { Ok(()) } else { Err(GLU_INVALID_ENUM) }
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
                            let (sa, ca) = if nt <= ns { (sin_a2[nt], cos_a2[nt]) } else { (0.0, 0.0) };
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
                        GLU_SMOOTH if out => ((sin_b2[j + 1], cos_b2[j + 1]), (sin_b2[j], cos_b2[j])),
                        GLU_SMOOTH => ((sin_b2[j], cos_b2[j]), (sin_b2[j + 1], cos_b2[j + 1])),
                        _ => ((0.0, 0.0), (0.0, 0.0)),
                    };
                    // Outside: the lower-index (+z side) row first... of the pair, the
                    // j+1 vertex comes first; inside, the j vertex.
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
                            GLU_SMOOTH => sink.normal(sin_a2[i] * second.0, cos_a2[i] * second.0, second.1),
                            GLU_FLAT => sink.normal(sin_a3[i] * second.0, cos_a3[i] * second.0, second.1),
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
                            GLU_FLAT => sink.normal(sin_a3[i] * sin_b2[j], cos_a3[i] * sin_b2[j], cos_b2[j]),
                            GLU_SMOOTH => sink.normal(sin_a2[i] * sin_b2[j], cos_a2[i] * sin_b2[j], cos_b2[j]),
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
                            GLU_FLAT => sink.normal(sin_a2[i] * sin_b3[j], cos_a2[i] * sin_b3[j], cos_b3[j]),
                            GLU_SMOOTH => sink.normal(sin_a2[i] * sin_b2[j], cos_a2[i] * sin_b2[j], cos_b2[j]),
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
        for t in [&mut sin_c, &mut cos_c, &mut sin_c2, &mut cos_c2, &mut sin_c3, &mut cos_c3] {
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
            ((f64::from(t * sin_c[i]) + 0.5) as f32, (f64::from(t * cos_c[i]) + 0.5) as f32)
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
                    let (t_lo, t_hi) = if tex { (tex_r(r_lo), tex_r(r_hi)) } else { (0.0, 0.0) };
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
                        sink.vertex((inner * f64::from(sin_c[i])) as f32, (inner * f64::from(cos_c[i])) as f32, 0.0);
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
