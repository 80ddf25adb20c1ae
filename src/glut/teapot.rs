//! The GLUT tea set (glutSolidTeapot / glutWireTeapot, the teacup and the teaspoon),
//! tessellated as freeglut 3.4 tessellates it.
//!
//! The data are the classic Newell tea set's bicubic Bézier patches as freeglut ships
//! them: control points already scaled to freeglut's teapot size, duplicate points
//! removed, and patches that are rotated or mirrored copies of others left out (the
//! teapot also gets a bottom). freeglut evaluates every input patch on a regular grid of
//! 8 × 8 (solid) or 10 × 10 (wire) parameter values with precomputed Bernstein weights,
//! takes the normal from the cross product of the two partial derivatives, and then
//! makes the missing copies: the first six patches of the teapot and the teacup are
//! turned by 90°, 180° and 270° about the y axis, the others mirrored in z (with the
//! rows reversed to keep the winding). The teaspoon's patches are used as they are.
//!
//! The arithmetic here is freeglut's, in `f32` and in the same order; the control points
//! have the old glRotate(270°, x) / glScale(size / 2) / glTranslate(-z offset) folded in
//! as freeglut folds them. Solid: one `glDrawElements(GL_TRIANGLES)` over two triangles
//! per grid cell, with texture coordinates (the grid parameters); it is sent as one
//! glBegin/glEnd with glTexCoord per vertex because `GeometrySink::draw_indexed` carries
//! no texture coordinates. Wire: one `glDrawElements(GL_LINE_STRIP)` per grid line, first
//! the lines of constant v of every patch, then those of constant u.
//!
//! freeglut caches the tessellation and computes the normals on the first call only,
//! with that call's size; these functions compute everything for the size they are
//! given, which is the same as long as a program draws a tea set piece at one size (any
//! power-of-two multiple of it too).

use crate::consts::{GL_LINE_STRIP, GL_TRIANGLES};
use crate::geometry::GeometrySink;

/// Grid points per patch side for the solid pieces.
const SOLID_GRID: usize = 8;
/// Grid points per patch side for the wire pieces.
const WIRE_GRID: usize = 10;

/// One piece of the tea set.
struct Piece {
    points: &'static [[f32; 3]],
    patches: &'static [[u8; 16]],
    /// Teapot only: the first grid row of input patch 3 (the knob's tip) and of patch 5
    /// (the centre of the bottom) is degenerate, so freeglut sets those normals to +y and
    /// -y.
    fix_poles: bool,
    /// Teapot and teacup: the first six input patches get three turned copies, the others
    /// one mirrored copy.
    copies: bool,
    /// The height freeglut subtracts to centre the piece (before scaling).
    z_offset: f32,
    /// freeglut divides the teacup's and the teaspoon's size by 2.5.
    shrink: bool,
}

const TEAPOT: Piece = Piece {
    points: &TEAPOT_POINTS,
    patches: &TEAPOT_PATCHES,
    fix_poles: true,
    copies: true,
    z_offset: 1.575,
    shrink: false,
};

const TEACUP: Piece = Piece {
    points: &TEACUP_POINTS,
    patches: &TEACUP_PATCHES,
    fix_poles: false,
    copies: true,
    z_offset: 1.5121,
    shrink: true,
};

const TEASPOON: Piece = Piece {
    points: &TEASPOON_POINTS,
    patches: &TEASPOON_PATCHES,
    fix_poles: false,
    copies: false,
    z_offset: -0.0315,
    shrink: true,
};

/// The cubic Bernstein polynomials B0..B3 and their derivatives at `n` evenly spaced
/// parameters in [0, 1], as freeglut tabulates them (in float, its operation order).
fn bernstein(n: usize) -> Vec<([f32; 4], [f32; 4])> {
    (0..n)
        .map(|s| {
            let x = s as f32 / (n as f32 - 1.0);
            let ix = 1.0 - x;
            let (ix2, x2) = (ix * ix, x * x);
            (
                [ix * ix2, 3.0 * x * ix2, 3.0 * x2 * ix, x * x2],
                [
                    -3.0 * ix2,
                    3.0 * ix2 - 6.0 * x * ix,
                    6.0 * x * ix - 3.0 * x2,
                    3.0 * x2,
                ],
            )
        })
        .collect()
}

/// The tessellated piece: `n * n` grid vertices per output patch, patch after patch.
struct Mesh {
    pos: Vec<f32>,
    nrm: Vec<f32>,
}

impl Piece {
    /// The number of patches drawn: input patches plus their copies.
    fn patch_count(&self) -> usize {
        if self.copies {
            6 * 4 + (self.patches.len() - 6) * 2
        } else {
            self.patches.len()
        }
    }

    /// Evaluates every patch on an `n` × `n` grid for the GLUT size `size`.
    fn tessellate(&self, size: f64, n: usize) -> Mesh {
        let scale = if self.shrink {
            size as f32 / 2.5
        } else {
            size as f32
        };
        let bern = bernstein(n);
        let total = self.patch_count() * n * n * 3;
        let mut mesh = Mesh {
            pos: Vec::with_capacity(total),
            nrm: Vec::with_capacity(total),
        };
        for (p, patch) in self.patches.iter().enumerate() {
            // Control points with the old draw transform folded in: (x, z - offset, -y),
            // times the size, halved.
            let cp: [[[f32; 3]; 4]; 4] = std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let q = self.points[usize::from(patch[i * 4 + j])];
                    [
                        q[0] * scale / 2.0,
                        (q[2] - self.z_offset) * scale / 2.0,
                        -q[1] * scale / 2.0,
                    ]
                })
            });
            let start = mesh.pos.len();
            eval_patch(&cp, &bern, &mut mesh);
            if self.fix_poles && (p == 3 || p == 5) {
                let y = if p == 3 { 1.0 } else { -1.0 };
                for v in mesh.nrm[start..start + 3 * n].chunks_exact_mut(3) {
                    v.copy_from_slice(&[0.0, y, 0.0]);
                }
            }
            if self.copies {
                if p < 6 {
                    turn_copies(&mut mesh.pos, start);
                    turn_copies(&mut mesh.nrm, start);
                } else {
                    mirror_copy(&mut mesh.pos, start, n);
                    mirror_copy(&mut mesh.nrm, start, n);
                }
            }
        }
        mesh
    }
}

/// Appends one patch's grid to `mesh`: rows follow the first control-point index (u),
/// columns the second (v). Each point is summed row by row from zero, as freeglut sums
/// it, and its normal is (dP/dv × dP/du) normalised.
fn eval_patch(cp: &[[[f32; 3]; 4]; 4], bern: &[([f32; 4], [f32; 4])], mesh: &mut Mesh) {
    for (bu, du) in bern {
        for (bv, dv) in bern {
            let mut pos = [0.0f32; 3];
            let mut tan_v = [0.0f32; 3];
            let mut tan_u = [0.0f32; 3];
            for i in 0..4 {
                // The curve of control row i at v, and its derivative in v.
                let mut c = [0.0f32; 3];
                let mut dc = [0.0f32; 3];
                for j in 0..4 {
                    for k in 0..3 {
                        c[k] += bv[j] * cp[i][j][k];
                        dc[k] += dv[j] * cp[i][j][k];
                    }
                }
                for k in 0..3 {
                    pos[k] += bu[i] * c[k];
                    tan_v[k] += bu[i] * dc[k];
                    tan_u[k] += du[i] * c[k];
                }
            }
            let mut nrm = [
                tan_v[1] * tan_u[2] - tan_v[2] * tan_u[1],
                tan_v[2] * tan_u[0] - tan_v[0] * tan_u[2],
                tan_v[0] * tan_u[1] - tan_v[1] * tan_u[0],
            ];
            let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
            for x in &mut nrm {
                *x /= len;
            }
            mesh.pos.extend(pos);
            mesh.nrm.extend(nrm);
        }
    }
}

/// Appends the copies of the patch at `vals[start..]` turned about the y axis by 90°,
/// 180° and 270°: (z, y, -x), (-x, y, -z), (-z, y, x).
fn turn_copies(vals: &mut Vec<f32>, start: usize) {
    let end = vals.len();
    for turn in 0..3 {
        for o in (start..end).step_by(3) {
            let (x, y, z) = (vals[o], vals[o + 1], vals[o + 2]);
            vals.extend(match turn {
                0 => [z, y, -x],
                1 => [-x, y, -z],
                _ => [-z, y, x],
            });
        }
    }
}

/// Appends the mirror image (z negated) of the `n` × `n` patch at `vals[start..]`, its
/// rows in reverse order so that it winds the same way.
fn mirror_copy(vals: &mut Vec<f32>, start: usize, n: usize) {
    for row in (0..n).rev() {
        let from = start + row * n * 3;
        for o in (from..from + n * 3).step_by(3) {
            let (x, y, z) = (vals[o], vals[o + 1], vals[o + 2]);
            vals.extend([x, y, -z]);
        }
    }
}

/// The solid piece: the grid of every patch cut into cells of two triangles,
/// (p, below, below-right) and (p, below-right, right), all in one `GL_TRIANGLES` draw,
/// each vertex with its grid parameters (row / (n - 1), column / (n - 1)) as texture
/// coordinates.
fn solid(sink: &mut impl GeometrySink, piece: &Piece, size: f64) {
    let n = SOLID_GRID;
    let mesh = piece.tessellate(size, n);
    let step = |i: usize| i as f32 / (n as f32 - 1.0);
    sink.begin(GL_TRIANGLES);
    for patch in 0..piece.patch_count() {
        let base = patch * n * n;
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let a = base + r * n + c;
                let b = a + n;
                for v in [a, b, b + 1, a, b + 1, a + 1] {
                    let local = v - base;
                    sink.tex_coord(step(local / n), step(local % n));
                    sink.normal(mesh.nrm[3 * v], mesh.nrm[3 * v + 1], mesh.nrm[3 * v + 2]);
                    sink.vertex(mesh.pos[3 * v], mesh.pos[3 * v + 1], mesh.pos[3 * v + 2]);
                }
            }
        }
    }
    sink.end();
}

/// The wire piece: `GL_LINE_STRIP`s of `n` vertices, first down every column of every
/// patch, then along every row of every patch.
fn wire(sink: &mut impl GeometrySink, piece: &Piece, size: f64) {
    let n = WIRE_GRID;
    let mesh = piece.tessellate(size, n);
    let patches = piece.patch_count();
    let mut strip = Vec::with_capacity(n);
    for down in [true, false] {
        for patch in 0..patches {
            let base = patch * n * n;
            for line in 0..n {
                strip.clear();
                strip.extend((0..n).map(|k| {
                    let (r, c) = if down { (k, line) } else { (line, k) };
                    (base + r * n + c) as u32
                }));
                sink.draw_indexed(GL_LINE_STRIP, &mesh.pos, &mesh.nrm, &strip);
            }
        }
    }
}

/// glutSolidTeapot: 32 patches, 3136 triangles in one draw.
pub fn solid_teapot(sink: &mut impl GeometrySink, size: f64) {
    solid(sink, &TEAPOT, size);
}

/// glutWireTeapot: 640 line strips of 10 vertices.
pub fn wire_teapot(sink: &mut impl GeometrySink, size: f64) {
    wire(sink, &TEAPOT, size);
}

/// glutSolidTeacup: 26 patches, 2548 triangles in one draw.
pub fn solid_teacup(sink: &mut impl GeometrySink, size: f64) {
    solid(sink, &TEACUP, size);
}

/// glutWireTeacup: 520 line strips of 10 vertices.
pub fn wire_teacup(sink: &mut impl GeometrySink, size: f64) {
    wire(sink, &TEACUP, size);
}

/// glutSolidTeaspoon: 16 patches, 1568 triangles in one draw.
pub fn solid_teaspoon(sink: &mut impl GeometrySink, size: f64) {
    solid(sink, &TEASPOON, size);
}

/// glutWireTeaspoon: 320 line strips of 10 vertices.
pub fn wire_teaspoon(sink: &mut impl GeometrySink, size: f64) {
    wire(sink, &TEASPOON, size);
}

/// The teapot's control points (x, y, z), in freeglut 3.4's scaled coordinates.
#[rustfmt::skip]
static TEAPOT_POINTS: [[f32; 3]; 129] = [
    [1.4, 0.0, 2.4],
    [1.4, -0.784, 2.4],
    [0.784, -1.4, 2.4],
    [0.0, -1.4, 2.4],
    [1.3375, 0.0, 2.53125],
    [1.3375, -0.749, 2.53125],
    [0.749, -1.3375, 2.53125],
    [0.0, -1.3375, 2.53125],
    [1.4375, 0.0, 2.53125],
    [1.4375, -0.805, 2.53125],
    [0.805, -1.4375, 2.53125],
    [0.0, -1.4375, 2.53125],
    [1.5, 0.0, 2.4],
    [1.5, -0.84, 2.4],
    [0.84, -1.5, 2.4],
    [0.0, -1.5, 2.4],
    [1.75, 0.0, 1.875],
    [1.75, -0.98, 1.875],
    [0.98, -1.75, 1.875],
    [0.0, -1.75, 1.875],
    [2.0, 0.0, 1.35],
    [2.0, -1.12, 1.35],
    [1.12, -2.0, 1.35],
    [0.0, -2.0, 1.35],
    [2.0, 0.0, 0.9],
    [2.0, -1.12, 0.9],
    [1.12, -2.0, 0.9],
    [0.0, -2.0, 0.9],
    [2.0, 0.0, 0.45],
    [2.0, -1.12, 0.45],
    [1.12, -2.0, 0.45],
    [0.0, -2.0, 0.45],
    [1.5, 0.0, 0.225],
    [1.5, -0.84, 0.225],
    [0.84, -1.5, 0.225],
    [0.0, -1.5, 0.225],
    [1.5, 0.0, 0.15],
    [1.5, -0.84, 0.15],
    [0.84, -1.5, 0.15],
    [0.0, -1.5, 0.15],
    [0.0, 0.0, 3.15],
    [0.0, -0.002, 3.15],
    [0.002, 0.0, 3.15],
    [0.8, 0.0, 3.15],
    [0.8, -0.45, 3.15],
    [0.45, -0.8, 3.15],
    [0.0, -0.8, 3.15],
    [0.0, 0.0, 2.85],
    [0.2, 0.0, 2.7],
    [0.2, -0.112, 2.7],
    [0.112, -0.2, 2.7],
    [0.0, -0.2, 2.7],
    [0.4, 0.0, 2.55],
    [0.4, -0.224, 2.55],
    [0.224, -0.4, 2.55],
    [0.0, -0.4, 2.55],
    [1.3, 0.0, 2.55],
    [1.3, -0.728, 2.55],
    [0.728, -1.3, 2.55],
    [0.0, -1.3, 2.55],
    [1.3, 0.0, 2.4],
    [1.3, -0.728, 2.4],
    [0.728, -1.3, 2.4],
    [0.0, -1.3, 2.4],
    [0.0, 0.0, 0.0],
    [0.0, -1.425, 0.0],
    [0.798, -1.425, 0.0],
    [1.425, -0.798, 0.0],
    [1.425, 0.0, 0.0],
    [0.0, -1.5, 0.075],
    [0.84, -1.5, 0.075],
    [1.5, -0.84, 0.075],
    [1.5, 0.0, 0.075],
    [-1.6, 0.0, 2.025],
    [-1.6, -0.3, 2.025],
    [-1.5, -0.3, 2.25],
    [-1.5, 0.0, 2.25],
    [-2.3, 0.0, 2.025],
    [-2.3, -0.3, 2.025],
    [-2.5, -0.3, 2.25],
    [-2.5, 0.0, 2.25],
    [-2.7, 0.0, 2.025],
    [-2.7, -0.3, 2.025],
    [-3.0, -0.3, 2.25],
    [-3.0, 0.0, 2.25],
    [-2.7, 0.0, 1.8],
    [-2.7, -0.3, 1.8],
    [-3.0, -0.3, 1.8],
    [-3.0, 0.0, 1.8],
    [-2.7, 0.0, 1.575],
    [-2.7, -0.3, 1.575],
    [-3.0, -0.3, 1.35],
    [-3.0, 0.0, 1.35],
    [-2.5, 0.0, 1.125],
    [-2.5, -0.3, 1.125],
    [-2.65, -0.3, 0.9375],
    [-2.65, 0.0, 0.9375],
    [-2.0, 0.0, 0.9],
    [-2.0, -0.3, 0.9],
    [-1.9, -0.3, 0.6],
    [-1.9, 0.0, 0.6],
    [1.7, 0.0, 1.425],
    [1.7, -0.66, 1.425],
    [1.7, -0.66, 0.6],
    [1.7, 0.0, 0.6],
    [2.6, 0.0, 1.425],
    [2.6, -0.66, 1.425],
    [3.1, -0.66, 0.825],
    [3.1, 0.0, 0.825],
    [2.3, 0.0, 2.1],
    [2.3, -0.25, 2.1],
    [2.4, -0.25, 2.025],
    [2.4, 0.0, 2.025],
    [2.7, 0.0, 2.4],
    [2.7, -0.25, 2.4],
    [3.3, -0.25, 2.4],
    [3.3, 0.0, 2.4],
    [2.8, 0.0, 2.475],
    [2.8, -0.25, 2.475],
    [3.525, -0.25, 2.49375],
    [3.525, 0.0, 2.49375],
    [2.9, 0.0, 2.475],
    [2.9, -0.15, 2.475],
    [3.45, -0.15, 2.5125],
    [3.45, 0.0, 2.5125],
    [2.8, 0.0, 2.4],
    [2.8, -0.15, 2.4],
    [3.2, -0.15, 2.4],
    [3.2, 0.0, 2.4],
];

/// The teapot's input patches: 16 indices into `TEAPOT_POINTS` each, row by row.
#[rustfmt::skip]
static TEAPOT_PATCHES: [[u8; 16]; 10] = [
    [  0,   1,   2,   3,   4,   5,   6,   7,   8,   9,  10,  11,  12,  13,  14,  15],
    [ 12,  13,  14,  15,  16,  17,  18,  19,  20,  21,  22,  23,  24,  25,  26,  27],
    [ 24,  25,  26,  27,  28,  29,  30,  31,  32,  33,  34,  35,  36,  37,  38,  39],
    [ 40,  41,  42,  40,  43,  44,  45,  46,  47,  47,  47,  47,  48,  49,  50,  51],
    [ 48,  49,  50,  51,  52,  53,  54,  55,  56,  57,  58,  59,  60,  61,  62,  63],
    [ 64,  64,  64,  64,  65,  66,  67,  68,  69,  70,  71,  72,  39,  38,  37,  36],
    [ 73,  74,  75,  76,  77,  78,  79,  80,  81,  82,  83,  84,  85,  86,  87,  88],
    [ 85,  86,  87,  88,  89,  90,  91,  92,  93,  94,  95,  96,  97,  98,  99, 100],
    [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116],
    [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128],
];

/// The teacup's control points (x, y, z), in freeglut 3.4's scaled coordinates.
#[rustfmt::skip]
static TEACUP_POINTS: [[f32; 3]; 92] = [
    [1.44205, 0.0, 2.72386],
    [1.44205, -0.80755, 2.72386],
    [0.80755, -1.44205, 2.72386],
    [0.0, -1.44205, 2.72386],
    [1.44205, 0.0, 3.12443],
    [1.44205, -0.80755, 3.12443],
    [0.80755, -1.44205, 3.12443],
    [0.0, -1.44205, 3.12443],
    [1.60227, 0.0, 3.12443],
    [1.60227, -0.89727, 3.12443],
    [0.89727, -1.60227, 3.12443],
    [0.0, -1.60227, 3.12443],
    [1.60227, 0.0, 2.72386],
    [1.60227, -0.89727, 2.72386],
    [0.89727, -1.60227, 2.72386],
    [0.0, -1.60227, 2.72386],
    [1.60227, 0.0, 1.92273],
    [1.60227, -0.89727, 1.92273],
    [0.89727, -1.60227, 1.92273],
    [0.0, -1.60227, 1.92273],
    [1.60227, 0.0, 0.96136],
    [1.60227, -0.89727, 0.96136],
    [0.89727, -1.60227, 0.96136],
    [0.0, -1.60227, 0.96136],
    [1.12159, 0.0, 0.16023],
    [1.12159, -0.62809, 0.16023],
    [0.62809, -1.12159, 0.16023],
    [0.0, -1.12159, 0.16023],
    [0.96136, 0.0, 0.16023],
    [0.96136, -0.53836, 0.16023],
    [0.53836, -0.96136, 0.16023],
    [0.0, -0.96136, 0.16023],
    [1.44205, 0.0, 0.96136],
    [1.44205, -0.80755, 0.96136],
    [0.80755, -1.44205, 0.96136],
    [0.0, -1.44205, 0.96136],
    [1.44205, 0.0, 1.92273],
    [1.44205, -0.80755, 1.92273],
    [0.80755, -1.44205, 1.92273],
    [0.0, -1.44205, 1.92273],
    [1.92273, 0.0, 0.16023],
    [1.92273, -1.07673, 0.16023],
    [1.07673, -1.92273, 0.16023],
    [0.0, -1.92273, 0.16023],
    [2.56364, 0.0, 0.48068],
    [2.56364, -1.43564, 0.48068],
    [1.43564, -2.56364, 0.48068],
    [0.0, -2.56364, 0.48068],
    [3.20455, 0.0, 0.48068],
    [3.20455, -1.79455, 0.48068],
    [1.79455, -3.20455, 0.48068],
    [0.0, -3.20455, 0.48068],
    [3.525, 0.0, 0.48068],
    [3.525, -1.974, 0.48068],
    [1.974, -3.525, 0.48068],
    [0.0, -3.525, 0.48068],
    [3.525, 0.0, 0.32045],
    [3.525, -1.974, 0.32045],
    [1.974, -3.525, 0.32045],
    [0.0, -3.525, 0.32045],
    [3.20455, 0.0, 0.32045],
    [3.20455, -1.79455, 0.32045],
    [1.79455, -3.20455, 0.32045],
    [0.0, -3.20455, 0.32045],
    [2.56364, 0.0, 0.32045],
    [2.56364, -1.43564, 0.32045],
    [1.43564, -2.56364, 0.32045],
    [0.0, -2.56364, 0.32045],
    [1.92273, 0.0, 0.0],
    [1.92273, -1.07673, 0.0],
    [1.07673, -1.92273, 0.0],
    [0.0, -1.92273, 0.0],
    [1.12159, 0.0, 0.0],
    [1.12159, -0.62809, 0.0],
    [0.62809, -1.12159, 0.0],
    [0.0, -1.12159, 0.0],
    [-1.60227, 0.0, 2.48352],
    [-1.60227, -0.16023, 2.48352],
    [-1.60227, -0.16023, 2.72386],
    [-1.60227, 0.0, 2.72386],
    [-2.72386, 0.0, 3.04432],
    [-2.72386, -0.16023, 3.04432],
    [-2.88409, -0.16023, 3.36477],
    [-2.88409, 0.0, 3.36477],
    [-2.72386, 0.0, 1.84261],
    [-2.72386, -0.16023, 1.84261],
    [-3.20455, -0.16023, 1.68239],
    [-3.20455, 0.0, 1.68239],
    [-1.44205, 0.0, 1.28182],
    [-1.44205, -0.16023, 1.28182],
    [-1.44205, -0.16023, 1.04148],
    [-1.44205, 0.0, 1.04148],
];

/// The teacup's input patches: 16 indices into `TEACUP_POINTS` each, row by row.
#[rustfmt::skip]
static TEACUP_PATCHES: [[u8; 16]; 7] = [
    [  0,   1,   2,   3,   4,   5,   6,   7,   8,   9,  10,  11,  12,  13,  14,  15],
    [ 12,  13,  14,  15,  16,  17,  18,  19,  20,  21,  22,  23,  24,  25,  26,  27],
    [ 28,  29,  30,  31,  32,  33,  34,  35,  36,  37,  38,  39,   0,   1,   2,   3],
    [ 24,  25,  26,  27,  40,  41,  42,  43,  44,  45,  46,  47,  48,  49,  50,  51],
    [ 48,  49,  50,  51,  52,  53,  54,  55,  56,  57,  58,  59,  60,  61,  62,  63],
    [ 60,  61,  62,  63,  64,  65,  66,  67,  68,  69,  70,  71,  72,  73,  74,  75],
    [ 76,  77,  78,  79,  80,  81,  82,  83,  84,  85,  86,  87,  88,  89,  90,  91],
];

/// The teaspoon's control points (x, y, z), in freeglut 3.4's scaled coordinates.
#[rustfmt::skip]
static TEASPOON_POINTS: [[f32; 3]; 144] = [
    [-0.37768, 0.0, -0.06295],
    [-0.15737, 0.0, -0.31473],
    [0.15737, 0.0, -0.31473],
    [0.37768, 0.0, -0.06295],
    [-0.37768, 0.33573, -0.06295],
    [-0.15737, 0.33573, -0.31473],
    [0.15737, 0.33573, -0.31473],
    [0.37768, 0.33573, -0.06295],
    [-0.18884, 0.72388, 0.0],
    [-0.07851, 0.62946, -0.18834],
    [0.07851, 0.62946, -0.18834],
    [0.18884, 0.72388, 0.0],
    [-0.0, 0.72388, 0.0],
    [0.0, 0.69241, -0.06295],
    [0.43276, 0.0, 0.0],
    [0.50357, 0.0, 0.01574],
    [0.44062, 0.0, -0.06295],
    [0.43276, 0.33573, 0.0],
    [0.50357, 0.33573, 0.01574],
    [0.44062, 0.33573, -0.06295],
    [0.21642, 0.74749, 0.04708],
    [0.25179, 0.77896, 0.05508],
    [0.22031, 0.75536, 0.0],
    [0.0, 0.73175, 0.01574],
    [0.0, 0.76323, 0.01574],
    [0.0, 0.75536, 0.0],
    [-0.44062, 0.0, -0.06295],
    [-0.50357, 0.0, 0.01574],
    [-0.43276, 0.0, 0.0],
    [-0.44062, 0.33573, -0.06295],
    [-0.50357, 0.33573, 0.01574],
    [-0.43276, 0.33573, 0.0],
    [-0.22031, 0.75536, 0.0],
    [-0.25179, 0.77896, 0.05508],
    [-0.21642, 0.74749, 0.04708],
    [0.18884, 0.0, -0.37768],
    [-0.18884, 0.0, -0.37768],
    [0.18884, 0.33573, -0.37768],
    [-0.18884, 0.33573, -0.37768],
    [0.09442, 0.66094, -0.22031],
    [-0.09442, 0.66094, -0.22031],
    [0.0, 0.72388, -0.06295],
    [-0.04721, -0.88125, 0.18884],
    [-0.01966, -0.88125, 0.18884],
    [0.01966, -0.88125, 0.18884],
    [0.04721, -0.88125, 0.18884],
    [-0.04721, -0.56652, 0.13638],
    [-0.01966, -0.56652, 0.13638],
    [0.01966, -0.56652, 0.13638],
    [0.04721, -0.56652, 0.13638],
    [-0.37768, -0.50357, -0.06295],
    [-0.15737, -0.50357, -0.31473],
    [0.15737, -0.50357, -0.31473],
    [0.37768, -0.50357, -0.06295],
    [0.0541, -0.88125, 0.18884],
    [0.06295, -0.88125, 0.16327],
    [0.05508, -0.88125, 0.15737],
    [0.0541, -0.56652, 0.13638],
    [0.06295, -0.56652, 0.11081],
    [0.05508, -0.56652, 0.10491],
    [0.43276, -0.50357, 0.0],
    [0.50357, -0.50357, 0.01574],
    [0.44062, -0.50357, -0.06295],
    [0.0236, -0.88125, 0.13376],
    [-0.02753, -0.88125, 0.12589],
    [-0.05508, -0.88125, 0.15737],
    [0.0236, -0.56652, 0.0813],
    [-0.02753, -0.56652, 0.07343],
    [-0.05508, -0.56652, 0.10491],
    [0.18884, -0.50357, -0.37768],
    [-0.18884, -0.50357, -0.37768],
    [-0.44062, -0.50357, -0.06295],
    [-0.06196, -0.88125, 0.16523],
    [-0.0541, -0.88125, 0.18884],
    [-0.06196, -0.56652, 0.11277],
    [-0.0541, -0.56652, 0.13638],
    [-0.50357, -0.50357, 0.01574],
    [-0.43276, -0.50357, 0.0],
    [-0.15737, -3.02143, 0.12589],
    [-0.03147, -3.02143, 0.15737],
    [0.03147, -3.02143, 0.15737],
    [0.15737, -3.02143, 0.12589],
    [-0.15737, -2.39196, 0.18884],
    [-0.03147, -2.39196, 0.22031],
    [0.03147, -2.39196, 0.22031],
    [0.15737, -2.39196, 0.18884],
    [-0.04721, -1.63648, 0.31473],
    [-0.01966, -1.63648, 0.31473],
    [0.01966, -1.63648, 0.31473],
    [0.04721, -1.63648, 0.31473],
    [0.18884, -3.02143, 0.11802],
    [0.18884, -3.02143, 0.05508],
    [0.15737, -3.02143, 0.06295],
    [0.18884, -2.39196, 0.18097],
    [0.18884, -2.39196, 0.11802],
    [0.15737, -2.39196, 0.12589],
    [0.0541, -1.63661, 0.31473],
    [0.06295, -1.63648, 0.28916],
    [0.05508, -1.63648, 0.28326],
    [0.03147, -3.02143, 0.09442],
    [-0.03147, -3.02143, 0.09442],
    [-0.15737, -3.02143, 0.06295],
    [0.03147, -2.39196, 0.15737],
    [-0.03147, -2.39196, 0.15737],
    [-0.15737, -2.39196, 0.12589],
    [0.0236, -1.63661, 0.25965],
    [-0.02753, -1.63648, 0.25179],
    [-0.05508, -1.63648, 0.28326],
    [-0.18884, -3.02143, 0.05508],
    [-0.18884, -3.02143, 0.11802],
    [-0.18884, -2.39196, 0.11802],
    [-0.18884, -2.39196, 0.18097],
    [-0.06196, -1.63661, 0.29113],
    [-0.0541, -1.63661, 0.31473],
    [-0.00126, -3.525, 0.06295],
    [0.00126, -3.525, 0.06295],
    [0.0, -3.525, 0.06295],
    [-0.1901, -3.52374, 0.06295],
    [0.00126, -3.52374, 0.06295],
    [0.0, -3.52374, 0.06295],
    [0.18884, -3.52374, 0.06295],
    [-0.15737, -3.27321, 0.10071],
    [-0.03147, -3.27321, 0.13219],
    [0.03147, -3.27321, 0.13219],
    [0.15737, -3.27321, 0.10071],
    [0.00126, -3.525, 0.0],
    [0.23605, -3.52374, 0.06295],
    [0.23731, -3.52374, 0.0],
    [0.1901, -3.52374, 0.0],
    [0.18884, -3.27321, 0.09285],
    [0.18884, -3.27321, 0.0299],
    [0.15737, -3.27321, 0.03777],
    [-0.00126, -3.525, 0.0],
    [0.00126, -3.52374, 0.0],
    [-0.00126, -3.52374, 0.0],
    [-0.1901, -3.52374, 0.0],
    [0.03147, -3.27321, 0.06924],
    [-0.03147, -3.27321, 0.06924],
    [-0.15737, -3.27321, 0.03777],
    [-0.00189, -3.525, 0.06295],
    [-0.23731, -3.52374, 0.0],
    [-0.23794, -3.52374, 0.06295],
    [-0.18884, -3.27321, 0.0299],
    [-0.18884, -3.27321, 0.09285],
];

/// The teaspoon's input patches: 16 indices into `TEASPOON_POINTS` each, row by row.
#[rustfmt::skip]
static TEASPOON_PATCHES: [[u8; 16]; 16] = [
    [  0,   1,   2,   3,   4,   5,   6,   7,   8,   9,  10,  11,  12,  13,  13,  12],
    [  3,  14,  15,  16,   7,  17,  18,  19,  11,  20,  21,  22,  12,  23,  24,  25],
    [ 26,  27,  28,   0,  29,  30,  31,   4,  32,  33,  34,   8,  25,  24,  23,  12],
    [ 16,  35,  36,  26,  19,  37,  38,  29,  22,  39,  40,  32,  25,  41,  41,  25],
    [ 42,  43,  44,  45,  46,  47,  48,  49,  50,  51,  52,  53,   0,   1,   2,   3],
    [ 45,  54,  55,  56,  49,  57,  58,  59,  53,  60,  61,  62,   3,  14,  15,  16],
    [ 56,  63,  64,  65,  59,  66,  67,  68,  62,  69,  70,  71,  16,  35,  36,  26],
    [ 65,  72,  73,  42,  68,  74,  75,  46,  71,  76,  77,  50,  26,  27,  28,   0],
    [ 78,  79,  80,  81,  82,  83,  84,  85,  86,  87,  88,  89,  42,  43,  44,  45],
    [ 81,  90,  91,  92,  85,  93,  94,  95,  89,  96,  97,  98,  45,  54,  55,  56],
    [ 92,  99, 100, 101,  95, 102, 103, 104,  98, 105, 106, 107,  56,  63,  64,  65],
    [101, 108, 109,  78, 104, 110, 111,  82, 107, 112, 113,  86,  65,  72,  73,  42],
    [114, 115, 116, 116, 117, 118, 119, 120, 121, 122, 123, 124,  78,  79,  80,  81],
    [116, 116, 125, 125, 120, 126, 127, 128, 124, 129, 130, 131,  81,  90,  91,  92],
    [125, 125, 132, 132, 128, 133, 134, 135, 131, 136, 137, 138,  92,  99, 100, 101],
    [132, 132, 139, 114, 135, 140, 141, 117, 138, 142, 143, 121, 101, 108, 109,  78],
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Call, Recorder};

    /// One vertex as drawn: position, normal and texture coordinates (if any).
    type Vert = ([f32; 3], [f32; 3], Option<[f32; 2]>);

    /// The primitives a piece draws: mode and vertices.
    fn prims(draw: impl FnOnce(&mut Recorder)) -> Vec<(u32, Vec<Vert>)> {
        let mut r = Recorder::default();
        draw(&mut r);
        let mut out: Vec<(u32, Vec<Vert>)> = Vec::new();
        let (mut n, mut t) = ([f32::NAN; 3], None);
        for call in r.calls {
            match call {
                Call::Begin(mode) => out.push((mode, Vec::new())),
                Call::Normal(v) => n = v,
                Call::TexCoord(v) => t = Some(v),
                Call::Vertex(v) => out.last_mut().unwrap().1.push((v, n, t)),
                Call::End => t = None,
            }
        }
        out
    }

    fn bits3(v: [f32; 3]) -> [u32; 3] {
        v.map(f32::to_bits)
    }

    #[test]
    fn draw_structure() {
        type Draw = fn(&mut Recorder);
        let solids: [(Draw, usize); 3] = [
            (|r| solid_teapot(r, 1.0), 32),
            (|r| solid_teacup(r, 1.0), 26),
            (|r| solid_teaspoon(r, 1.0), 16),
        ];
        for (draw, patches) in solids {
            let p = prims(draw);
            assert_eq!(p.len(), 1);
            assert_eq!(p[0].0, GL_TRIANGLES);
            assert_eq!(p[0].1.len(), patches * 7 * 7 * 6);
            assert!(p[0].1.iter().all(|v| v.2.is_some()));
        }
        let wires: [(Draw, usize); 3] = [
            (|r| wire_teapot(r, 1.0), 32),
            (|r| wire_teacup(r, 1.0), 26),
            (|r| wire_teaspoon(r, 1.0), 16),
        ];
        for (draw, patches) in wires {
            let p = prims(draw);
            assert_eq!(p.len(), patches * 20);
            assert!(p.iter().all(|(m, v)| *m == GL_LINE_STRIP && v.len() == 10));
            assert!(p.iter().flat_map(|s| &s.1).all(|v| v.2.is_none()));
        }
    }

    #[test]
    fn matches_freeglut_bits() {
        // Vertices captured from freeglut 3.4's glutSolidTeapot(0.5) and
        // glutSolidTeaspoon(1.0) (elements 0, 98, 4998 and 0, 998 of the triangle list).
        let p = prims(|r| solid_teapot(r, 0.5));
        let v = &p[0].1;
        assert_eq!(bits3(v[0].0), [0x3eb3_3333, 0x3e53_3334, 0]);
        assert_eq!(bits3(v[0].1), [0xbf67_21dc, 0xbedc_204a, 0]);
        assert_eq!(v[0].2, Some([0.0, 0.0]));
        assert_eq!(bits3(v[98].0), [0x3e8b_9c1e, 0x3e6b_e2bb, 0x3e60_4418]);
        assert_eq!(bits3(v[98].1), [0xbea9_0868, 0x3f68_03c2, 0xbe87_1675]);
        let t = v[98].2.unwrap().map(f32::to_bits);
        assert_eq!(t, [0x3edb_6db7, 0x3edb_6db7]);
        // A turned copy of a patch: its x normal is -0.0, the negation of a zero.
        assert_eq!(bits3(v[4998].0), [0, 0x3e90_0000, 0xbd4c_cccd]);
        assert_eq!(bits3(v[4998].1), [0x8000_0000, 0x3f4c_ccca, 0xbf19_999d]);

        let p = prims(|r| solid_teaspoon(r, 1.0));
        let v = &p[0].1;
        assert_eq!(bits3(v[0].0), [0xbd9a_b29f, 0xbbce_1c58, 0]);
        assert_eq!(bits3(v[0].1), [0x3f40_a8a0, 0x3f28_9409, 0]);
        assert_eq!(bits3(v[998].0), [0xbd4b_d486, 0xbcaa_8945, 0xbdae_a8e7]);
        assert_eq!(bits3(v[998].1), [0xbf18_4a71, 0xbf38_9ae4, 0xbeb5_d187]);
    }

    #[test]
    fn copies_and_pole_normals() {
        let n = SOLID_GRID;
        let m = TEAPOT.tessellate(1.0, n);
        let at = |v: &[f32], i: usize| [v[3 * i], v[3 * i + 1], v[3 * i + 2]];
        let per = n * n;
        for i in 0..per {
            let [x, y, z] = at(&m.pos, i);
            assert_eq!(at(&m.pos, per + i), [z, y, -x]);
            assert_eq!(at(&m.pos, 2 * per + i), [-x, y, -z]);
            assert_eq!(at(&m.pos, 3 * per + i), [-z, y, x]);
        }
        // Input patch 6 (the first mirrored one) is output patch 24; its copy is 25,
        // with the rows reversed.
        for r in 0..n {
            for c in 0..n {
                let [x, y, z] = at(&m.pos, 24 * per + r * n + c);
                assert_eq!(at(&m.pos, 25 * per + (n - 1 - r) * n + c), [x, y, -z]);
            }
        }
        // The knob's tip (input patch 3, output 12..16) and the bottom's centre (input
        // patch 5, output 20..24) get fixed normals on their first row.
        for (patch, y) in [(12, 1.0), (20, -1.0)] {
            for c in 0..n {
                let nrm = at(&m.nrm, patch * per + c);
                assert_eq!(nrm, [0.0, y, 0.0]);
            }
        }
    }

    #[test]
    fn normals_are_unit_and_faces_clockwise() {
        // Like GLUT's, freeglut's tea set has clockwise front faces: seen from the side
        // its normals point to, almost every triangle winds clockwise. The teaspoon has
        // a few 0 / 0 normals (its handle's tip is a degenerate patch edge), as in
        // freeglut.
        type Draw = fn(&mut Recorder);
        let pieces: [(Draw, usize, usize, usize); 3] = [
            (|r| solid_teapot(r, 1.0), 0, 12, 3108),
            (|r| solid_teacup(r, 1.0), 0, 0, 2548),
            (|r| solid_teaspoon(r, 1.0), 9, 0, 1554),
        ];
        for (draw, nans, ccw, checked) in pieces {
            let p = prims(draw);
            let v = &p[0].1;
            let mut nan = 0;
            for (_, n, _) in v {
                if n.iter().any(|x| x.is_nan()) {
                    nan += 1;
                    continue;
                }
                let len = n.iter().map(|x| x * x).sum::<f32>().sqrt();
                assert!((len - 1.0).abs() < 1e-5, "normal {n:?}");
            }
            assert_eq!(nan, nans);
            let (mut agree, mut total) = (0, 0);
            for t in v.chunks_exact(3) {
                let d = |a: usize, b: usize| [0, 1, 2].map(|k| t[a].0[k] - t[b].0[k]);
                let (e1, e2) = (d(1, 0), d(2, 0));
                let f = [
                    e1[1] * e2[2] - e1[2] * e2[1],
                    e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0],
                ];
                let area = f.iter().map(|x| x * x).sum::<f32>().sqrt();
                let n = [0, 1, 2].map(|k| t[0].1[k] + t[1].1[k] + t[2].1[k]);
                if area < 1e-7 || n.iter().any(|x| x.is_nan()) {
                    continue;
                }
                total += 1;
                if f[0] * n[0] + f[1] * n[1] + f[2] * n[2] > 0.0 {
                    agree += 1;
                }
            }
            assert_eq!((agree, total), (ccw, checked));
        }
    }

    #[test]
    fn size_scales_positions() {
        // A power-of-two size scales every position exactly and leaves the normals.
        let a = TEACUP.tessellate(1.0, WIRE_GRID);
        let b = TEACUP.tessellate(4.0, WIRE_GRID);
        assert!(a.pos.iter().zip(&b.pos).all(|(x, y)| 4.0 * x == *y));
        assert_eq!(a.nrm, b.nrm);
        // Size 0 gives a point and normals of 0 / 0, as in freeglut.
        let z = TEASPOON.tessellate(0.0, SOLID_GRID);
        assert!(z.pos.iter().all(|&x| x == 0.0));
        assert!(z.nrm.iter().all(|x| x.is_nan()));
    }
}
