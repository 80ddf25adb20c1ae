//! The GLUT geometric shapes (all but the tea set, which is in `teapot`), generated as
//! freeglut 3.4 generates them and drawn with the same draw calls.
//!
//! freeglut builds, for each shape, an array of positions and an array of normals (three
//! `GLfloat`s per vertex each) and draws them through its GL 1.1 client-array path: one
//! `glDrawArrays` or `glDrawElements` (with `GLushort` indices) per part. Every such call
//! is one `GeometrySink::draw_indexed` here, with the same mode, the same arrays and the
//! same indices, so that the primitives reach the rasterizer split as Mesa would see them.
//! The arithmetic follows freeglut's C expression by expression: `float` where freeglut
//! computes in `GLfloat`, `f64` where C promotes to `double` (the `sin`/`cos` of the
//! circle tables, the cone's normal scale, the sponge's offsets), in the same order.
//!
//! What freeglut does with bad arguments carries over where it is defined: a sphere with
//! `slices == 0` or `stacks < 2`, a cone or cylinder with `slices == 0` or `stacks < 1`,
//! a torus with fewer than two sides or rings, a sponge with a negative level draw
//! nothing. Where freeglut reads or writes out of bounds or aborts (negative slice
//! counts, vertex or index counts that overflow a C `int`, failed allocations) nothing is
//! drawn. Counts above 65535 vertices are kept: indices wrap modulo 2^16 exactly as
//! freeglut's `GLushort` indices do.

use crate::consts::{GL_LINE_LOOP, GL_LINE_STRIP, GL_LINES, GL_TRIANGLE_STRIP, GL_TRIANGLES};
use crate::geometry::GeometrySink;

// ---------------------------------------------------------------------------------------
// Vertex arrays and draw calls
// ---------------------------------------------------------------------------------------

/// The largest count freeglut can hold in a C `int`.
const INT_MAX: i64 = i32::MAX as i64;

/// A count computed in wide arithmetic, accepted only if it fits the `int` freeglut
/// stores it in.
fn count(n: i64) -> Option<usize> {
    if (0..=INT_MAX).contains(&n) {
        usize::try_from(n).ok()
    } else {
        None
    }
}

/// A zeroed vector of `len` elements, or `None` if the memory is not available (where
/// freeglut's `malloc` fails and it exits).
fn zeroed<T: Clone + Default>(len: usize) -> Option<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).ok()?;
    v.resize(len, T::default());
    Some(v)
}

/// An index as freeglut stores it: truncated to a `GLushort`.
fn ushort(i: i64) -> u32 {
    u32::from(i as u16)
}

/// Positions and normals, three floats per vertex each: freeglut's vertex and normal
/// arrays.
struct Arrays {
    pos: Vec<f32>,
    nrm: Vec<f32>,
}

impl Arrays {
    /// Arrays for `n` vertices, all zero.
    fn new(n: usize) -> Option<Arrays> {
        let len = n.checked_mul(3)?;
        Some(Arrays {
            pos: zeroed(len)?,
            nrm: zeroed(len)?,
        })
    }

    /// Stores vertex `i`.
    fn set(&mut self, i: usize, p: [f32; 3], n: [f32; 3]) {
        self.pos[3 * i..3 * i + 3].copy_from_slice(&p);
        self.nrm[3 * i..3 * i + 3].copy_from_slice(&n);
    }

    /// The number of vertices.
    fn len(&self) -> usize {
        self.pos.len() / 3
    }
}

/// freeglut's `glDrawElements` loop: `parts` calls of `mode`, each over the next
/// `per_part` entries of `indices`.
fn draw_elements(
    sink: &mut impl GeometrySink,
    mode: u32,
    a: &Arrays,
    indices: &[u32],
    per_part: usize,
) {
    if per_part == 0 {
        return;
    }
    for part in indices.chunks_exact(per_part) {
        sink.draw_indexed(mode, &a.pos, &a.nrm, part);
    }
}

/// freeglut's `glDrawArrays(mode, first, count)`: the vertices `first..first + count` in
/// order.
fn draw_arrays(sink: &mut impl GeometrySink, mode: u32, a: &Arrays, first: usize, n: usize) {
    let Some(mut indices) = indices(n) else {
        return;
    };
    // The counts fit a C int, so every index fits a u32.
    indices.extend((first..first + n).map(|i| i as u32));
    sink.draw_indexed(mode, &a.pos, &a.nrm, &indices);
}

/// An empty index array with room for `len` indices, or `None` if the memory is not
/// available.
fn indices(len: usize) -> Option<Vec<u32>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).ok()?;
    Some(v)
}

/// freeglut's wire polyhedra: one `glDrawArrays(GL_LINE_LOOP)` per face, the faces'
/// vertices lying one after the other in the arrays.
fn draw_face_loops(sink: &mut impl GeometrySink, a: &Arrays, per_face: usize) {
    for face in 0..a.len() / per_face {
        draw_arrays(sink, GL_LINE_LOOP, a, face * per_face, per_face);
    }
}

// ---------------------------------------------------------------------------------------
// Circle tables
// ---------------------------------------------------------------------------------------

/// freeglut's circle table: sines and cosines of `|n| + 1` angles evenly spaced over a
/// full circle (or a half circle), going backwards when `n` is negative; the last entry
/// closes the loop (the first repeated, or exactly (sin, cos) = (0, -1) for the half
/// circle).
///
/// The step is computed in `GLfloat` (`(1 or 2) * (GLfloat)M_PI / (GLfloat)n`), each
/// angle as `step * (GLfloat)i`, and its sine and cosine in double before rounding to
/// float.
fn circle_table(n: i32, half_circle: bool) -> Option<(Vec<f32>, Vec<f32>)> {
    let size = usize::try_from(n.unsigned_abs()).ok()?;
    let pi = std::f64::consts::PI as f32;
    let turn: f32 = if half_circle { 1.0 } else { 2.0 };
    let divisor = if n == 0 { 1 } else { n };
    let step = turn * pi / divisor as f32;

    let mut sin: Vec<f32> = zeroed(size.checked_add(1)?)?;
    let mut cos: Vec<f32> = zeroed(size + 1)?;
    sin[0] = 0.0;
    cos[0] = 1.0;
    for i in 1..size {
        let angle = f64::from(step * i as f32);
        sin[i] = angle.sin() as f32;
        cos[i] = angle.cos() as f32;
    }
    if half_circle {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    Some((sin, cos))
}

// ---------------------------------------------------------------------------------------
// Sphere
// ---------------------------------------------------------------------------------------

/// The sphere's vertices: the north pole, `stacks - 1` rings of `slices` vertices from
/// north to south (each ring going clockwise seen from +z, as freeglut's table has a
/// negative count), and the south pole. Normals are the unit directions.
fn sphere_arrays(radius: f32, slices: i32, stacks: i32) -> Option<Arrays> {
    if slices == 0 || stacks < 2 || slices < 0 {
        return None;
    }
    let n_vert = count(i64::from(slices) * (i64::from(stacks) - 1) + 2)?;
    let (sin1, cos1) = circle_table(-slices, false)?;
    let (sin2, cos2) = circle_table(stacks, true)?;
    let mut a = Arrays::new(n_vert)?;

    a.set(0, [0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    let mut v = 1;
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cos1[j] * sin2[i];
            let y = sin1[j] * sin2[i];
            let z = cos2[i];
            a.set(v, [x * radius, y * radius, z * radius], [x, y, z]);
            v += 1;
        }
    }
    a.set(v, [0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    Some(a)
}

/// glutSolidSphere: `stacks` triangle strips of `2 * (slices + 1)` indices, from the
/// north cap to the south cap.
pub fn solid_sphere(sink: &mut impl GeometrySink, radius: f64, slices: i32, stacks: i32) {
    let Some(a) = sphere_arrays(radius as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let last = a.len() as i64 - 1;
    let Some(mut idx) = count((sl + 1) * 2 * st).and_then(indices) else {
        return;
    };
    // North cap: each ring vertex paired with the pole, the first repeated to close.
    for j in 0..sl {
        idx.extend([ushort(j + 1), ushort(0)]);
    }
    idx.extend([ushort(1), ushort(0)]);
    // Bands: the ring below, then the ring above, slice by slice.
    for i in 0..st - 2 {
        let first = 1 + i * sl;
        for j in 0..sl {
            idx.extend([ushort(first + j + sl), ushort(first + j)]);
        }
        idx.extend([ushort(first + sl), ushort(first)]);
    }
    // South cap: the pole, then the last ring.
    let first = 1 + (st - 2) * sl;
    for j in 0..sl {
        idx.extend([ushort(last), ushort(first + j)]);
    }
    idx.extend([ushort(last), ushort(first)]);

    draw_elements(sink, GL_TRIANGLE_STRIP, &a, &idx, (slices as usize + 1) * 2);
}

/// glutWireSphere: `slices` line strips of `stacks + 1` vertices from pole to pole (the
/// meridians), then `stacks - 1` line loops of `slices` vertices (the parallels).
pub fn wire_sphere(sink: &mut impl GeometrySink, radius: f64, slices: i32, stacks: i32) {
    let Some(a) = sphere_arrays(radius as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let last = a.len() as i64 - 1;
    let (Some(mut meridians), Some(mut parallels)) = (
        count(sl * (st + 1)).and_then(indices),
        count(sl * (st - 1)).and_then(indices),
    ) else {
        return;
    };
    for i in 0..sl {
        meridians.push(ushort(0));
        for j in 0..st - 1 {
            meridians.push(ushort(1 + i + j * sl));
        }
        meridians.push(ushort(last));
    }
    for i in 0..st - 1 {
        for j in 0..sl {
            parallels.push(ushort(1 + i * sl + j));
        }
    }
    draw_elements(sink, GL_LINE_STRIP, &a, &meridians, stacks as usize + 1);
    draw_elements(sink, GL_LINE_LOOP, &a, &parallels, slices as usize);
}

// ---------------------------------------------------------------------------------------
// Cone
// ---------------------------------------------------------------------------------------

/// The cone's vertices: the centre of the base, the base ring with downward normals, then
/// `stacks + 1` rings up the side (the last one shrunk to the apex) with the side's
/// normals.
fn cone_arrays(base: f32, height: f32, slices: i32, stacks: i32) -> Option<Arrays> {
    let divisor = if stacks > 0 { stacks } else { 1 } as f32;
    let z_step = height / divisor;
    let r_step = base / divisor;
    // freeglut sums the squares in float, then divides in double.
    let hyp = f64::from(height * height + base * base).sqrt();
    let cos_n = (f64::from(height) / hyp) as f32;
    let sin_n = (f64::from(base) / hyp) as f32;

    if slices == 0 || stacks < 1 || slices < 0 {
        return None;
    }
    let n_vert = count(i64::from(slices) * (i64::from(stacks) + 2) + 1)?;
    let (sin, cos) = circle_table(-slices, false)?;
    let mut a = Arrays::new(n_vert)?;

    let mut z: f32 = 0.0;
    let mut r = base;
    a.set(0, [0.0, 0.0, z], [0.0, 0.0, -1.0]);
    let mut v = 1;
    for j in 0..slices as usize {
        a.set(v, [cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
        v += 1;
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            a.set(
                v,
                [cos[j] * r, sin[j] * r, z],
                [cos[j] * cos_n, sin[j] * cos_n, sin_n],
            );
            v += 1;
        }
        z += z_step;
        r -= r_step;
    }
    Some(a)
}

/// glutSolidCone: `stacks + 1` triangle strips of `2 * (slices + 1)` indices: the base
/// (a strip around its centre), then one per stack up the side.
pub fn solid_cone(sink: &mut impl GeometrySink, base: f64, height: f64, slices: i32, stacks: i32) {
    let Some(a) = cone_arrays(base as f32, height as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let Some(mut idx) = count((sl + 1) * 2 * (st + 1)).and_then(indices) else {
        return;
    };
    for j in 0..sl {
        idx.extend([ushort(0), ushort(j + 1)]);
    }
    idx.extend([ushort(0), ushort(1)]);
    side_strips(&mut idx, sl, st);
    draw_elements(sink, GL_TRIANGLE_STRIP, &a, &idx, (slices as usize + 1) * 2);
}

/// The strips up the side of a cone or cylinder, whose side rings start at vertex
/// `1 + slices`: each pairs a ring with the ring above it.
fn side_strips(idx: &mut Vec<u32>, sl: i64, st: i64) {
    for i in 0..st {
        let first = 1 + (i + 1) * sl;
        for j in 0..sl {
            idx.extend([ushort(first + j), ushort(first + j + sl)]);
        }
        idx.extend([ushort(first), ushort(first + sl)]);
    }
}

/// The generators of a wire cone or cylinder: for each slice the segment from its
/// vertex on the first side ring to its vertex on side ring `stacks`.
fn generator_lines(sl: i64, st: i64) -> Option<Vec<u32>> {
    let mut idx = indices(count(sl * 2)?)?;
    for i in 0..sl {
        idx.extend([ushort(1 + i + sl), ushort(1 + i + (st + 1) * sl)]);
    }
    Some(idx)
}

/// The rings of a wire cone or cylinder: side rings `0..rings`, `slices` vertices each.
fn side_rings(sl: i64, rings: i64) -> Option<Vec<u32>> {
    let mut idx = indices(count(sl * rings)?)?;
    for i in 0..rings {
        for j in 0..sl {
            idx.push(ushort(1 + (i + 1) * sl + j));
        }
    }
    Some(idx)
}

/// glutWireCone: one `GL_LINES` call with a segment per slice from the base to the apex,
/// then `stacks` line loops of `slices` vertices (the base ring and the rings above it,
/// not the apex).
pub fn wire_cone(sink: &mut impl GeometrySink, base: f64, height: f64, slices: i32, stacks: i32) {
    let Some(a) = cone_arrays(base as f32, height as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let (Some(lines), Some(rings)) = (generator_lines(sl, st), side_rings(sl, st)) else {
        return;
    };
    draw_elements(sink, GL_LINES, &a, &lines, lines.len());
    draw_elements(sink, GL_LINE_LOOP, &a, &rings, slices as usize);
}

// ---------------------------------------------------------------------------------------
// Cylinder
// ---------------------------------------------------------------------------------------

/// The cylinder's vertices: the centre of the z = 0 cap, that cap's ring (normals -z),
/// `stacks + 1` side rings (radial normals), the z = height cap's ring (normals +z, at
/// the z the stacks' float steps reached) and that cap's centre (at exactly `height`).
fn cylinder_arrays(radius: f32, height: f32, slices: i32, stacks: i32) -> Option<Arrays> {
    let z_step = height / if stacks > 0 { stacks } else { 1 } as f32;
    if slices == 0 || stacks < 1 || slices < 0 {
        return None;
    }
    let n_vert = count(i64::from(slices) * (i64::from(stacks) + 3) + 2)?;
    let (sin, cos) = circle_table(-slices, false)?;
    let mut a = Arrays::new(n_vert)?;

    let mut z: f32 = 0.0;
    a.set(0, [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    let mut v = 1;
    for j in 0..slices as usize {
        a.set(v, [cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
        v += 1;
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            a.set(
                v,
                [cos[j] * radius, sin[j] * radius, z],
                [cos[j], sin[j], 0.0],
            );
            v += 1;
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices as usize {
        a.set(v, [cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
        v += 1;
    }
    a.set(v, [0.0, 0.0, height], [0.0, 0.0, 1.0]);
    Some(a)
}

/// glutSolidCylinder: `stacks + 2` triangle strips of `2 * (slices + 1)` indices: the
/// z = 0 cap, one per stack, and the z = height cap.
pub fn solid_cylinder(
    sink: &mut impl GeometrySink,
    radius: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    let Some(a) = cylinder_arrays(radius as f32, height as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let last = a.len() as i64 - 1;
    let Some(mut idx) = count((sl + 1) * 2 * (st + 2)).and_then(indices) else {
        return;
    };
    for j in 0..sl {
        idx.extend([ushort(0), ushort(j + 1)]);
    }
    idx.extend([ushort(0), ushort(1)]);
    side_strips(&mut idx, sl, st);
    let first = 1 + (st + 2) * sl;
    for j in 0..sl {
        idx.extend([ushort(first + j), ushort(last)]);
    }
    idx.extend([ushort(first), ushort(last)]);
    draw_elements(sink, GL_TRIANGLE_STRIP, &a, &idx, (slices as usize + 1) * 2);
}

/// glutWireCylinder: one `GL_LINES` call with a segment per slice from bottom to top,
/// then `stacks + 1` line loops of `slices` vertices (every side ring).
pub fn wire_cylinder(
    sink: &mut impl GeometrySink,
    radius: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    let Some(a) = cylinder_arrays(radius as f32, height as f32, slices, stacks) else {
        return;
    };
    let (sl, st) = (i64::from(slices), i64::from(stacks));
    let (Some(lines), Some(rings)) = (generator_lines(sl, st), side_rings(sl, st + 1)) else {
        return;
    };
    draw_elements(sink, GL_LINES, &a, &lines, lines.len());
    draw_elements(sink, GL_LINE_LOOP, &a, &rings, slices as usize);
}

// ---------------------------------------------------------------------------------------
// Torus
// ---------------------------------------------------------------------------------------

/// The torus's vertices: `rings` rings around the z axis (counter-clockwise), each of
/// `sides` vertices around the tube (the tube's angle going backwards), ring-major.
fn torus_arrays(inner: f32, outer: f32, sides: i32, rings: i32) -> Option<Arrays> {
    if sides < 2 || rings < 2 {
        return None;
    }
    let n_vert = count(i64::from(sides) * i64::from(rings))?;
    let (sin_psi, cos_psi) = circle_table(rings, false)?;
    let (sin_phi, cos_phi) = circle_table(-sides, false)?;
    let mut a = Arrays::new(n_vert)?;
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let r = outer + cos_phi[i] * inner;
            a.set(
                j * sides as usize + i,
                [cos_psi[j] * r, sin_psi[j] * r, sin_phi[i] * inner],
                [cos_psi[j] * cos_phi[i], sin_psi[j] * cos_phi[i], sin_phi[i]],
            );
        }
    }
    Some(a)
}

/// glutSolidTorus: `sides` triangle strips of `2 * (rings + 1)` indices, each going once
/// around the z axis between two neighbouring tube angles.
pub fn solid_torus(
    sink: &mut impl GeometrySink,
    inner_radius: f64,
    outer_radius: f64,
    sides: i32,
    rings: i32,
) {
    // freeglut narrows the radii to float, then widens them to double and back.
    let Some(a) = torus_arrays(inner_radius as f32, outer_radius as f32, sides, rings) else {
        return;
    };
    let (ns, nr) = (i64::from(sides), i64::from(rings));
    let Some(mut idx) = count((nr + 1) * 2 * ns).and_then(indices) else {
        return;
    };
    for i in 0..ns {
        // The last strip pairs the last tube angle with the first.
        let step = if i == ns - 1 { -i } else { 1 };
        for j in 0..nr {
            let v = j * ns + i;
            idx.extend([ushort(v), ushort(v + step)]);
        }
        idx.extend([ushort(i), ushort(i + step)]);
    }
    draw_elements(sink, GL_TRIANGLE_STRIP, &a, &idx, (rings as usize + 1) * 2);
}

/// glutWireTorus: `rings` line loops of `sides` vertices (around the tube), then `sides`
/// line loops of `rings` vertices (around the z axis).
pub fn wire_torus(
    sink: &mut impl GeometrySink,
    inner_radius: f64,
    outer_radius: f64,
    sides: i32,
    rings: i32,
) {
    let Some(a) = torus_arrays(inner_radius as f32, outer_radius as f32, sides, rings) else {
        return;
    };
    let (ns, nr) = (i64::from(sides), i64::from(rings));
    let tube: Vec<u32> = (0..nr)
        .flat_map(|j| (0..ns).map(move |i| ushort(j * ns + i)))
        .collect();
    let around: Vec<u32> = (0..ns)
        .flat_map(|i| (0..nr).map(move |j| ushort(j * ns + i)))
        .collect();
    draw_elements(sink, GL_LINE_LOOP, &a, &tube, sides as usize);
    draw_elements(sink, GL_LINE_LOOP, &a, &around, rings as usize);
}

// ---------------------------------------------------------------------------------------
// Polyhedra
// ---------------------------------------------------------------------------------------

/// A polyhedron as freeglut tabulates it: corner positions, the corners of each face
/// (counter-clockwise seen from outside), and one normal per face.
struct Polyhedron {
    corners: &'static [[f32; 3]],
    faces: &'static [&'static [u8]],
    normals: &'static [[f32; 3]],
}

/// How freeglut cuts a quad into triangles (indices into the face's corners).
const QUAD_TRIANGLES: [usize; 6] = [0, 1, 2, 0, 2, 3];
/// How freeglut cuts a pentagon into triangles.
const PENTAGON_TRIANGLES: [usize; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

impl Polyhedron {
    /// The arrays freeglut draws from: every face's corners in turn, each with the face's
    /// normal, positions multiplied by `scale` (in float) when given.
    fn arrays(&self, scale: Option<f32>) -> Arrays {
        let n: usize = self.faces.iter().map(|f| f.len()).sum();
        let mut a = Arrays {
            pos: Vec::with_capacity(3 * n),
            nrm: Vec::with_capacity(3 * n),
        };
        for (face, normal) in self.faces.iter().zip(self.normals) {
            for &c in face.iter() {
                let p = self.corners[usize::from(c)];
                match scale {
                    Some(s) => a.pos.extend(p.map(|x| s * x)),
                    None => a.pos.extend(p),
                }
                a.nrm.extend(normal);
            }
        }
        a
    }

    /// Solid: triangular faces are one `glDrawArrays(GL_TRIANGLES)` over all vertices;
    /// quads and pentagons are cut into triangles and drawn with one
    /// `glDrawElements(GL_TRIANGLES)`.
    fn solid(&self, sink: &mut impl GeometrySink, scale: Option<f32>) {
        let a = self.arrays(scale);
        let per_face = self.faces[0].len();
        let cut: &[usize] = match per_face {
            4 => &QUAD_TRIANGLES,
            5 => &PENTAGON_TRIANGLES,
            _ => {
                draw_arrays(sink, GL_TRIANGLES, &a, 0, a.len());
                return;
            }
        };
        let idx: Vec<u32> = (0..self.faces.len())
            .flat_map(|f| cut.iter().map(move |&k| (f * per_face + k) as u32))
            .collect();
        sink.draw_indexed(GL_TRIANGLES, &a.pos, &a.nrm, &idx);
    }

    /// Wire: one `glDrawArrays(GL_LINE_LOOP)` per face.
    fn wire(&self, sink: &mut impl GeometrySink, scale: Option<f32>) {
        let a = self.arrays(scale);
        draw_face_loops(sink, &a, self.faces[0].len());
    }
}

/// The unit cube (corners at ±0.5).
#[rustfmt::skip]
const CUBE: Polyhedron = Polyhedron {
    corners: &[
        [0.5, 0.5, 0.5], [-0.5, 0.5, 0.5], [-0.5, -0.5, 0.5], [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5], [0.5, 0.5, -0.5], [-0.5, 0.5, -0.5], [-0.5, -0.5, -0.5],
    ],
    faces: &[
        &[0, 1, 2, 3], &[0, 3, 4, 5], &[0, 5, 6, 1],
        &[1, 6, 7, 2], &[7, 4, 3, 2], &[4, 7, 6, 5],
    ],
    normals: &[
        [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0],
    ],
};

/// The dodecahedron: a cube's corners (±1) plus the rectangles' corners (0, ±φ, ±1/φ)
/// and their cyclic permutations; radius √3.
#[rustfmt::skip]
const DODECAHEDRON: Polyhedron = Polyhedron {
    corners: &[
        [0.0, 1.618034, 0.618034], [-1.0, 1.0, 1.0], [-0.618034, 0.0, 1.618034],
        [0.618034, 0.0, 1.618034], [1.0, 1.0, 1.0], [0.0, 1.618034, -0.618034],
        [1.0, 1.0, -1.0], [0.618034, 0.0, -1.618034], [-0.618034, 0.0, -1.618034],
        [-1.0, 1.0, -1.0], [0.0, -1.618034, 0.618034], [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0], [0.0, -1.618034, -0.618034], [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0], [1.618034, -0.618034, 0.0], [1.618034, 0.618034, 0.0],
        [-1.618034, 0.618034, 0.0], [-1.618034, -0.618034, 0.0],
    ],
    faces: &[
        &[0, 1, 2, 3, 4], &[5, 6, 7, 8, 9], &[10, 11, 3, 2, 12], &[13, 14, 8, 7, 15],
        &[3, 11, 16, 17, 4], &[2, 1, 18, 19, 12], &[7, 6, 17, 16, 15], &[8, 14, 19, 18, 9],
        &[17, 6, 5, 0, 4], &[16, 11, 10, 13, 15], &[18, 1, 0, 5, 9], &[19, 14, 13, 10, 12],
    ],
    normals: &[
        [0.0, 0.5257311, 0.8506508], [0.0, 0.5257311, -0.8506508],
        [0.0, -0.5257311, 0.8506508], [0.0, -0.5257311, -0.8506508],
        [0.8506508, 0.0, 0.5257311], [-0.8506508, 0.0, 0.5257311],
        [0.8506508, 0.0, -0.5257311], [-0.8506508, 0.0, -0.5257311],
        [0.5257311, 0.8506508, 0.0], [0.5257311, -0.8506508, 0.0],
        [-0.5257311, 0.8506508, 0.0], [-0.5257311, -0.8506508, 0.0],
    ],
};

/// The icosahedron of radius 1 with corners on the x axis.
#[rustfmt::skip]
const ICOSAHEDRON: Polyhedron = Polyhedron {
    corners: &[
        [1.0, 0.0, 0.0], [0.4472136, 0.8944272, 0.0], [0.4472136, 0.2763932, 0.8506508],
        [0.4472136, -0.7236068, 0.5257311], [0.4472136, -0.7236068, -0.5257311],
        [0.4472136, 0.2763932, -0.8506508], [-0.4472136, -0.8944272, 0.0],
        [-0.4472136, -0.2763932, 0.8506508], [-0.4472136, 0.7236068, 0.5257311],
        [-0.4472136, 0.7236068, -0.5257311], [-0.4472136, -0.2763932, -0.8506508],
        [-1.0, 0.0, 0.0],
    ],
    faces: &[
        &[0, 1, 2], &[0, 2, 3], &[0, 3, 4], &[0, 4, 5], &[0, 5, 1],
        &[1, 8, 2], &[2, 7, 3], &[3, 6, 4], &[4, 10, 5], &[5, 9, 1],
        &[1, 9, 8], &[2, 8, 7], &[3, 7, 6], &[4, 6, 10], &[5, 10, 9],
        &[11, 9, 10], &[11, 8, 9], &[11, 7, 8], &[11, 6, 7], &[11, 10, 6],
    ],
    normals: &[
        [0.7608452, 0.4702282, 0.3416408], [0.7608452, -0.17961119, 0.5527864],
        [0.7608452, -0.58123404, 0.0], [0.7608452, -0.17961119, -0.5527864],
        [0.7608452, 0.4702282, -0.3416408], [0.17961119, 0.7608452, 0.5527864],
        [0.17961119, -0.29061702, 0.8944272], [0.17961119, -0.9404564, 0.0],
        [0.17961119, -0.29061702, -0.8944272], [0.17961119, 0.7608452, -0.5527864],
        [-0.17961119, 0.9404564, 0.0], [-0.17961119, 0.29061702, 0.8944272],
        [-0.17961119, -0.7608452, 0.5527864], [-0.17961119, -0.7608452, -0.5527864],
        [-0.17961119, 0.29061702, -0.8944272], [-0.7608452, 0.17961119, -0.5527864],
        [-0.7608452, 0.58123404, 0.0], [-0.7608452, 0.17961119, 0.5527864],
        [-0.7608452, -0.4702282, 0.3416408], [-0.7608452, -0.4702282, -0.3416408],
    ],
};

/// The octahedron with corners at ±1 on the axes.
#[rustfmt::skip]
#[allow(clippy::approx_constant)]
const OCTAHEDRON: Polyhedron = Polyhedron {
    corners: &[
        [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0],
    ],
    faces: &[
        &[0, 1, 2], &[0, 5, 1], &[0, 2, 4], &[0, 4, 5],
        &[3, 2, 1], &[3, 1, 5], &[3, 4, 2], &[3, 5, 4],
    ],
    normals: &[
        [0.57735026, 0.57735026, 0.57735026], [0.57735026, 0.57735026, -0.57735026],
        [0.57735026, -0.57735026, 0.57735026], [0.57735026, -0.57735026, -0.57735026],
        [-0.57735026, 0.57735026, 0.57735026], [-0.57735026, 0.57735026, -0.57735026],
        [-0.57735026, -0.57735026, 0.57735026], [-0.57735026, -0.57735026, -0.57735026],
    ],
};

/// The rhombic dodecahedron with corners at (0, 0, ±1), (±√½, 0, ±½), (0, ±√½, ±½) and
/// (±√½, ±√½, 0).
#[rustfmt::skip]
#[allow(clippy::approx_constant)]
const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    corners: &[
        [0.0, 0.0, 1.0], [0.70710677, 0.0, 0.5], [0.0, 0.70710677, 0.5],
        [-0.70710677, 0.0, 0.5], [0.0, -0.70710677, 0.5], [0.70710677, 0.70710677, 0.0],
        [-0.70710677, 0.70710677, 0.0], [-0.70710677, -0.70710677, 0.0],
        [0.70710677, -0.70710677, 0.0], [0.70710677, 0.0, -0.5], [0.0, 0.70710677, -0.5],
        [-0.70710677, 0.0, -0.5], [0.0, -0.70710677, -0.5], [0.0, 0.0, -1.0],
    ],
    faces: &[
        &[0, 1, 5, 2], &[0, 2, 6, 3], &[0, 3, 7, 4], &[0, 4, 8, 1],
        &[5, 10, 6, 2], &[6, 11, 7, 3], &[7, 12, 8, 4], &[8, 9, 5, 1],
        &[5, 9, 13, 10], &[6, 10, 13, 11], &[7, 11, 13, 12], &[8, 12, 13, 9],
    ],
    normals: &[
        [0.35355338, 0.35355338, 0.5], [-0.35355338, 0.35355338, 0.5],
        [-0.35355338, -0.35355338, 0.5], [0.35355338, -0.35355338, 0.5],
        [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0],
        [0.35355338, 0.35355338, -0.5], [-0.35355338, 0.35355338, -0.5],
        [-0.35355338, -0.35355338, -0.5], [0.35355338, -0.35355338, -0.5],
    ],
};

/// The tetrahedron of radius 1 with a corner at (1, 0, 0); each face's normal is minus
/// the opposite corner.
#[rustfmt::skip]
const TETRAHEDRON: Polyhedron = Polyhedron {
    corners: &[
        [1.0, 0.0, 0.0], [-0.33333334, 0.94280905, 0.0],
        [-0.33333334, -0.47140452, 0.8164966], [-0.33333334, -0.47140452, -0.8164966],
    ],
    faces: &[&[1, 3, 2], &[0, 2, 3], &[0, 3, 1], &[0, 1, 2]],
    normals: &[
        [-1.0, 0.0, 0.0], [0.33333334, -0.94280905, 0.0],
        [0.33333334, 0.47140452, -0.8164966], [0.33333334, 0.47140452, 0.8164966],
    ],
};

/// glutSolidCube: the cube of edge `size`, 12 triangles in one `glDrawElements(GL_TRIANGLES)`.
pub fn solid_cube(sink: &mut impl GeometrySink, size: f64) {
    CUBE.solid(sink, Some(size as f32));
}

/// glutWireCube: six `GL_LINE_LOOP`s of four vertices.
pub fn wire_cube(sink: &mut impl GeometrySink, size: f64) {
    CUBE.wire(sink, Some(size as f32));
}

/// glutSolidTetrahedron: one `glDrawArrays(GL_TRIANGLES)` of 12 vertices.
pub fn solid_tetrahedron(sink: &mut impl GeometrySink) {
    TETRAHEDRON.solid(sink, None);
}

/// glutWireTetrahedron: four `GL_LINE_LOOP`s of three vertices.
pub fn wire_tetrahedron(sink: &mut impl GeometrySink) {
    TETRAHEDRON.wire(sink, None);
}

/// glutSolidOctahedron: one `glDrawArrays(GL_TRIANGLES)` of 24 vertices.
pub fn solid_octahedron(sink: &mut impl GeometrySink) {
    OCTAHEDRON.solid(sink, None);
}

/// glutWireOctahedron: eight `GL_LINE_LOOP`s of three vertices.
pub fn wire_octahedron(sink: &mut impl GeometrySink) {
    OCTAHEDRON.wire(sink, None);
}

/// glutSolidDodecahedron: 36 triangles (three per pentagon) in one
/// `glDrawElements(GL_TRIANGLES)`.
pub fn solid_dodecahedron(sink: &mut impl GeometrySink) {
    DODECAHEDRON.solid(sink, None);
}

/// glutWireDodecahedron: twelve `GL_LINE_LOOP`s of five vertices.
pub fn wire_dodecahedron(sink: &mut impl GeometrySink) {
    DODECAHEDRON.wire(sink, None);
}

/// glutSolidIcosahedron: one `glDrawArrays(GL_TRIANGLES)` of 60 vertices.
pub fn solid_icosahedron(sink: &mut impl GeometrySink) {
    ICOSAHEDRON.solid(sink, None);
}

/// glutWireIcosahedron: twenty `GL_LINE_LOOP`s of three vertices.
pub fn wire_icosahedron(sink: &mut impl GeometrySink) {
    ICOSAHEDRON.wire(sink, None);
}

/// glutSolidRhombicDodecahedron: 24 triangles in one `glDrawElements(GL_TRIANGLES)`.
pub fn solid_rhombic_dodecahedron(sink: &mut impl GeometrySink) {
    RHOMBIC_DODECAHEDRON.solid(sink, None);
}

/// glutWireRhombicDodecahedron: twelve `GL_LINE_LOOP`s of four vertices.
pub fn wire_rhombic_dodecahedron(sink: &mut impl GeometrySink) {
    RHOMBIC_DODECAHEDRON.wire(sink, None);
}

// ---------------------------------------------------------------------------------------
// Sierpinski sponge
// ---------------------------------------------------------------------------------------

/// The sponge's vertices: `4^levels` tetrahedra (each laid out as the tetrahedron's 12
/// vertices), the level-0 tetrahedron scaled by `scale` and moved to `offset`.
///
/// freeglut recurses depth first, halving the float scale and moving the offset (in
/// double, adding the float product `scale * corner`) towards each corner in turn.
fn sponge_arrays(levels: i32, offset: [f64; 3], scale: f32) -> Option<Arrays> {
    // freeglut's 4^levels in unsigned int arithmetic is 0 (nothing to draw) from level
    // 16 on; from level 14 on the vertex count overflows its int.
    if !(0..14).contains(&levels) {
        return None;
    }
    let tetrahedra = 1usize << (2 * levels);
    let mut a = Arrays::new(tetrahedra.checked_mul(12)?)?;
    sponge_fill(&mut a, 0, levels, offset, scale);
    Some(a)
}

/// Writes the tetrahedra of one sponge cell, starting at vertex `first`.
fn sponge_fill(a: &mut Arrays, first: usize, levels: i32, offset: [f64; 3], scale: f32) {
    if levels == 0 {
        let base = [offset[0] as f32, offset[1] as f32, offset[2] as f32];
        let mut v = first;
        for (face, normal) in TETRAHEDRON.faces.iter().zip(TETRAHEDRON.normals) {
            for &c in face.iter() {
                let p = TETRAHEDRON.corners[usize::from(c)];
                a.set(
                    v,
                    [
                        base[0] + scale * p[0],
                        base[1] + scale * p[1],
                        base[2] + scale * p[2],
                    ],
                    *normal,
                );
                v += 1;
            }
        }
        return;
    }
    let per_cell = 12usize << (2 * (levels - 1));
    let scale = (f64::from(scale) / 2.0) as f32;
    for (i, corner) in TETRAHEDRON.corners.iter().enumerate() {
        let moved = [
            offset[0] + f64::from(scale * corner[0]),
            offset[1] + f64::from(scale * corner[1]),
            offset[2] + f64::from(scale * corner[2]),
        ];
        sponge_fill(a, first + i * per_cell, levels - 1, moved, scale);
    }
}

/// glutSolidSierpinskiSponge: all `4^levels` tetrahedra in one
/// `glDrawArrays(GL_TRIANGLES)`. Nothing for a negative level.
pub fn solid_sierpinski_sponge(
    sink: &mut impl GeometrySink,
    num_levels: i32,
    offset: [f64; 3],
    scale: f64,
) {
    if let Some(a) = sponge_arrays(num_levels, offset, scale as f32) {
        draw_arrays(sink, GL_TRIANGLES, &a, 0, a.len());
    }
}

/// glutWireSierpinskiSponge: one `GL_LINE_LOOP` of three vertices per face.
pub fn wire_sierpinski_sponge(
    sink: &mut impl GeometrySink,
    num_levels: i32,
    offset: [f64; 3],
    scale: f64,
) {
    if let Some(a) = sponge_arrays(num_levels, offset, scale as f32) {
        draw_face_loops(sink, &a, 3);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Call, Recorder};

    /// One recorded primitive: its mode and its vertices (position, normal).
    #[derive(Debug)]
    struct Prim {
        mode: u32,
        verts: Vec<([f32; 3], [f32; 3])>,
    }

    /// The primitives a shape draws.
    fn prims(draw: impl FnOnce(&mut Recorder)) -> Vec<Prim> {
        let mut r = Recorder::default();
        draw(&mut r);
        let mut out = Vec::new();
        let mut normal = [f32::NAN; 3];
        for call in r.calls {
            match call {
                Call::Begin(mode) => out.push(Prim {
                    mode,
                    verts: Vec::new(),
                }),
                Call::Normal(n) => normal = n,
                Call::Vertex(v) => out.last_mut().unwrap().verts.push((v, normal)),
                Call::End | Call::TexCoord(_) => {}
            }
        }
        out
    }

    /// The modes and vertex counts of the primitives.
    fn structure(p: &[Prim]) -> Vec<(u32, usize)> {
        p.iter().map(|p| (p.mode, p.verts.len())).collect()
    }

    fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| f64::from(a[i]) - f64::from(b[i]))
    }

    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }

    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    /// The triangles of a filled primitive, in GL's winding (odd strip triangles
    /// swapped).
    fn triangles(p: &Prim) -> Vec<[([f32; 3], [f32; 3]); 3]> {
        let v = &p.verts;
        match p.mode {
            GL_TRIANGLES => v.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
            GL_TRIANGLE_STRIP => (2..v.len())
                .map(|k| {
                    if k % 2 == 0 {
                        [v[k - 2], v[k - 1], v[k]]
                    } else {
                        [v[k - 1], v[k - 2], v[k]]
                    }
                })
                .collect(),
            m => panic!("not a filled mode: {m}"),
        }
    }

    /// Checks that every non-degenerate triangle winds counter-clockwise seen from the
    /// side its vertex normals point to; returns how many triangles were checked.
    fn check_winding(p: &[Prim]) -> usize {
        let mut checked = 0;
        for prim in p {
            for t in triangles(prim) {
                let (e1, e2) = (sub(t[1].0, t[0].0), sub(t[2].0, t[0].0));
                let face = cross(e1, e2);
                let area = dot(face, face).sqrt();
                // Skip degenerate triangles and slivers (such as those at a cone's apex,
                // whose ring has a radius of float rounding error).
                if area <= 1e-6 * dot(e1, e1).max(dot(e2, e2)) {
                    continue;
                }
                let n = [0, 1, 2].map(|i| t.iter().map(|v| f64::from(v.1[i])).sum::<f64>());
                let d = dot(face, n) / area / dot(n, n).sqrt();
                assert!(d > 0.0, "triangle {t:?} winds against its normals ({d})");
                checked += 1;
            }
        }
        checked
    }

    /// Checks that every normal has one of the lengths `want`.
    fn check_normal_length(p: &[Prim], want: &[f64]) {
        for prim in p {
            for (_, n) in &prim.verts {
                let len = n.iter().map(|&x| f64::from(x) * f64::from(x)).sum::<f64>();
                let ok = want.iter().any(|w| (len.sqrt() - w).abs() < 1e-5);
                assert!(ok, "normal {n:?}: not {want:?} long");
            }
        }
    }

    fn check_unit_normals(p: &[Prim]) {
        check_normal_length(p, &[1.0]);
    }

    #[test]
    fn circle_table_matches_float_arithmetic() {
        let (sin, cos) = circle_table(-4, false).unwrap();
        assert_eq!(sin.len(), 5);
        // The step is -2 * (float)pi / 4 in float, a little beyond -pi/2: its sine rounds
        // to -1, its cosine is -4.371139e-8.
        let step = -2.0 * std::f64::consts::PI as f32 / 4.0;
        assert_eq!(sin[1], -1.0);
        assert_eq!(cos[1], f64::from(step).cos() as f32);
        assert_eq!(cos[1].to_bits(), 0xb33b_bd2e);
        assert_eq!((sin[4], cos[4]), (0.0, 1.0));
        let (sin, cos) = circle_table(3, true).unwrap();
        assert_eq!((sin[3], cos[3]), (0.0, -1.0));
        assert_eq!((sin[0], cos[0]), (0.0, 1.0));
    }

    #[test]
    fn sphere_matches_freeglut_bits() {
        // Vertices 2 and 5 of freeglut 3.4's glutSolidSphere(1, 4, 3), as captured from
        // the real library: float products of the float tables.
        let a = sphere_arrays(1.0, 4, 3).unwrap();
        let bits = |i: usize| [0, 1, 2].map(|k| a.pos[3 * i + k].to_bits());
        assert_eq!(bits(2), [0xb322_9634, 0xbf5d_b3d8, 0x3eff_ffff]);
        assert_eq!(bits(5), [0x3f5d_b3d7, 0x0000_0000, 0xbf00_0001]);
        assert_eq!(a.pos, a.nrm);
        // glutSolidTorus(0.3, 1, 12, 24): vertex 1 of the first strip is vertex 1.
        let p = prims(|r| solid_torus(r, 0.3, 1.0, 12, 24));
        let (v, n) = p[0].verts[1];
        assert_eq!(v.map(f32::to_bits), [0x3fa1_4160, 0, 0xbe19_999a]);
        assert_eq!(n.map(f32::to_bits), [0x3f5d_b3d7, 0, 0xbf00_0000]);
    }

    #[test]
    fn sphere_structure_and_values() {
        let p = prims(|r| solid_sphere(r, 1.0, 16, 8));
        assert_eq!(structure(&p), vec![(GL_TRIANGLE_STRIP, 34); 8]);
        // The first strip starts with the first vertex of the first ring, then the pole.
        let (v, n) = p[0].verts[0];
        let s = (std::f64::consts::PI as f32 / 8.0) as f64;
        assert_eq!(v, [(s.sin() as f32), 0.0, s.cos() as f32]);
        assert_eq!(n, v);
        assert_eq!(p[0].verts[1], ([0.0, 0.0, 1.0], [0.0, 0.0, 1.0]));
        assert_eq!(p[7].verts[0], ([0.0, 0.0, -1.0], [0.0, 0.0, -1.0]));
        check_unit_normals(&p);
        assert_eq!(check_winding(&p), 16 * 6 * 2 + 16 * 2);

        let p = prims(|r| wire_sphere(r, 2.0, 5, 4));
        let mut want = vec![(GL_LINE_STRIP, 5); 5];
        want.extend([(GL_LINE_LOOP, 5); 3]);
        assert_eq!(structure(&p), want);
        assert_eq!(p[0].verts[0].0, [0.0, 0.0, 2.0]);
        assert_eq!(p[0].verts[4].0, [0.0, 0.0, -2.0]);
    }

    #[test]
    fn sphere_bad_arguments_draw_nothing() {
        for (sl, st) in [
            (0, 5),
            (5, 1),
            (5, 0),
            (-3, 4),
            (i32::MIN, 3),
            (3, i32::MIN),
        ] {
            assert!(prims(|r| solid_sphere(r, 1.0, sl, st)).is_empty());
            assert!(prims(|r| wire_sphere(r, 1.0, sl, st)).is_empty());
        }
        // One slice is degenerate but drawn, as freeglut does.
        assert_eq!(prims(|r| solid_sphere(r, 1.0, 1, 2)).len(), 2);
    }

    #[test]
    fn sphere_indices_wrap_like_glushort() {
        // 300 slices, 300 stacks: 89702 vertices, more than a GLushort can index.
        let mut r = Recorder::default();
        solid_sphere(&mut r, 1.0, 300, 300);
        assert_eq!(r.vertex_count(), 300 * 602);
        // The south pole is index 89701, which wraps to 24165.
        let (a, _) = sphere_vertex(24165, 300);
        let p = prims(|r| solid_sphere(r, 1.0, 300, 300));
        assert_eq!(p[299].verts[0].0, a);
    }

    /// Vertex `i` of a unit sphere with `slices` slices and 300 stacks, computed directly.
    fn sphere_vertex(i: usize, slices: usize) -> ([f32; 3], [f32; 3]) {
        let a = sphere_arrays(1.0, slices as i32, 300).unwrap();
        let p = [a.pos[3 * i], a.pos[3 * i + 1], a.pos[3 * i + 2]];
        let n = [a.nrm[3 * i], a.nrm[3 * i + 1], a.nrm[3 * i + 2]];
        (p, n)
    }

    #[test]
    fn cone_structure_and_values() {
        let p = prims(|r| solid_cone(r, 1.0, 2.0, 8, 3));
        assert_eq!(structure(&p), vec![(GL_TRIANGLE_STRIP, 18); 4]);
        assert_eq!(p[0].verts[0], ([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]));
        assert_eq!(p[0].verts[1], ([1.0, 0.0, 0.0], [0.0, 0.0, -1.0]));
        // Side normal of the first slice: (cos n, 0, sin n) with cos n = 2/sqrt(5).
        let cos_n = (2.0 / 5f64.sqrt()) as f32;
        let sin_n = (1.0 / 5f64.sqrt()) as f32;
        assert_eq!(p[1].verts[0], ([1.0, 0.0, 0.0], [cos_n, 0.0, sin_n]));
        // The last strip ends on the apex ring: radius 1 - 3 * (1/3) in float steps.
        let r = 1.0f32 - 1.0 / 3.0 - 1.0 / 3.0 - 1.0 / 3.0;
        let z = 0.0f32 + 2.0 / 3.0 + 2.0 / 3.0 + 2.0 / 3.0;
        assert_eq!(p[3].verts[17].0, [r, 0.0, z]);
        check_unit_normals(&p);
        assert!(check_winding(&p) > 0);

        let p = prims(|r| wire_cone(r, 1.0, 2.0, 8, 3));
        let mut want = vec![(GL_LINES, 16)];
        want.extend([(GL_LINE_LOOP, 8); 3]);
        assert_eq!(structure(&p), want);

        assert!(prims(|r| solid_cone(r, 1.0, 1.0, 0, 3)).is_empty());
        assert!(prims(|r| wire_cone(r, 1.0, 1.0, 4, 0)).is_empty());
        assert!(prims(|r| wire_cone(r, 1.0, 1.0, -4, 2)).is_empty());
    }

    #[test]
    fn cylinder_structure_and_values() {
        let p = prims(|r| solid_cylinder(r, 0.5, 2.0, 6, 2));
        assert_eq!(structure(&p), vec![(GL_TRIANGLE_STRIP, 14); 4]);
        assert_eq!(p[0].verts[0], ([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]));
        assert_eq!(p[3].verts[1], ([0.0, 0.0, 2.0], [0.0, 0.0, 1.0]));
        assert_eq!(p[3].verts[0], ([0.5, 0.0, 2.0], [0.0, 0.0, 1.0]));
        assert_eq!(p[1].verts[1], ([0.5, 0.0, 1.0], [1.0, 0.0, 0.0]));
        check_unit_normals(&p);
        assert!(check_winding(&p) > 0);

        let p = prims(|r| wire_cylinder(r, 0.5, 2.0, 6, 2));
        let mut want = vec![(GL_LINES, 12)];
        want.extend([(GL_LINE_LOOP, 6); 3]);
        assert_eq!(structure(&p), want);
        assert!(prims(|r| solid_cylinder(r, 1.0, 1.0, 3, 0)).is_empty());
    }

    #[test]
    fn torus_structure_and_values() {
        let p = prims(|r| solid_torus(r, 0.25, 1.0, 6, 10));
        assert_eq!(structure(&p), vec![(GL_TRIANGLE_STRIP, 22); 6]);
        assert_eq!(p[0].verts[0], ([1.25, 0.0, 0.0], [1.0, 0.0, 0.0]));
        check_unit_normals(&p);
        assert_eq!(check_winding(&p), 6 * 20);

        let p = prims(|r| wire_torus(r, 0.25, 1.0, 6, 10));
        let mut want = vec![(GL_LINE_LOOP, 6); 10];
        want.extend([(GL_LINE_LOOP, 10); 6]);
        assert_eq!(structure(&p), want);
        assert!(prims(|r| solid_torus(r, 0.25, 1.0, 1, 10)).is_empty());
        assert!(prims(|r| wire_torus(r, 0.25, 1.0, 6, 1)).is_empty());
    }

    #[test]
    fn polyhedra_structure_and_winding() {
        type Draw = fn(&mut Recorder);
        let solids: [(Draw, usize); 7] = [
            (|r| solid_cube(r, 1.0), 36),
            (solid_tetrahedron, 12),
            (solid_octahedron, 24),
            (solid_dodecahedron, 108),
            (solid_icosahedron, 60),
            (solid_rhombic_dodecahedron, 72),
            (|r| solid_sierpinski_sponge(r, 2, [0.0; 3], 1.0), 16 * 12),
        ];
        for (k, (draw, n)) in solids.into_iter().enumerate() {
            let p = prims(draw);
            assert_eq!(structure(&p), vec![(GL_TRIANGLES, n)]);
            // freeglut's icosahedron normals and the slanted faces' normals of its
            // rhombic dodecahedron are not unit vectors (so GL_NORMALIZE changes them).
            let len: &[f64] = match k {
                4 => &[0.957_454_1],
                5 => &[1.0, 0.5f64.sqrt()],
                _ => &[1.0],
            };
            check_normal_length(&p, len);
            assert_eq!(check_winding(&p), n / 3);
            // Flat shading: the three vertices of a triangle share the face normal, and
            // it is the geometric normal of the triangle.
            for t in triangles(&p[0]) {
                assert!(t[0].1 == t[1].1 && t[1].1 == t[2].1);
                let face = cross(sub(t[1].0, t[0].0), sub(t[2].0, t[0].0));
                let n = t[0].1.map(f64::from);
                let c = dot(face, n) / dot(face, face).sqrt() / dot(n, n).sqrt();
                assert!((c - 1.0).abs() < 1e-6, "{t:?}");
            }
        }
        let wires: [(Draw, usize, usize); 7] = [
            (|r| wire_cube(r, 1.0), 6, 4),
            (wire_tetrahedron, 4, 3),
            (wire_octahedron, 8, 3),
            (wire_dodecahedron, 12, 5),
            (wire_icosahedron, 20, 3),
            (wire_rhombic_dodecahedron, 12, 4),
            (|r| wire_sierpinski_sponge(r, 1, [0.0; 3], 1.0), 16, 3),
        ];
        for (draw, faces, n) in wires {
            assert_eq!(structure(&prims(draw)), vec![(GL_LINE_LOOP, n); faces]);
        }
    }

    #[test]
    fn cube_values() {
        let p = prims(|r| solid_cube(r, 3.0));
        // Face 0 (+z) cut into (0, 1, 2) and (0, 2, 3).
        let v: Vec<[f32; 3]> = p[0].verts[..6].iter().map(|v| v.0).collect();
        assert_eq!(
            v,
            [
                [1.5, 1.5, 1.5],
                [-1.5, 1.5, 1.5],
                [-1.5, -1.5, 1.5],
                [1.5, 1.5, 1.5],
                [-1.5, -1.5, 1.5],
                [1.5, -1.5, 1.5],
            ]
        );
        let p = prims(solid_dodecahedron);
        // A pentagon's third triangle is corners (4, 2, 3) of face 0: (1,1,1), (-φ',0,φ),
        // (φ',0,φ).
        assert_eq!(p[0].verts[6].0, [1.0, 1.0, 1.0]);
        assert_eq!(p[0].verts[7].0, [-0.618034, 0.0, 1.618034]);
        assert_eq!(p[0].verts[8].0, [0.618034, 0.0, 1.618034]);
    }

    #[test]
    fn sponge_values() {
        let p = prims(|r| solid_sierpinski_sponge(r, 1, [1.0, 2.0, 3.0], 2.0));
        // The first cell sits at offset + 1 * corner 0 = (2, 2, 3) with scale 1; its first
        // vertex is corner 1 of the tetrahedron.
        let c = TETRAHEDRON.corners[1];
        assert_eq!(
            p[0].verts[0].0,
            [2.0 + c[0], 2.0 + c[1], 3.0 + c[2]],
            "first vertex"
        );
        assert!(prims(|r| solid_sierpinski_sponge(r, -1, [0.0; 3], 1.0)).is_empty());
        assert!(prims(|r| wire_sierpinski_sponge(r, 16, [0.0; 3], 1.0)).is_empty());
        let p = prims(|r| solid_sierpinski_sponge(r, 0, [0.5, 0.0, 0.0], 1.0));
        assert_eq!(p[0].verts.len(), 12);
        assert_eq!(p[0].verts[3].0, [1.5, 0.0, 0.0]);
    }
}
