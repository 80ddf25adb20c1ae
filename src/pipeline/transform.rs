//! Vertex processing: object space → clip space, the clip test, the perspective divide and
//! viewport mapping, and the vertex's attributes: its colour, lit or not, or, for
//! per-pixel (Phong) shading, its eye-space normal and position.
//!
//! The position arithmetic follows what Mesa's fixed-function vertex program compiles to
//! on llvmpipe (`ffvertex_prog.c`, then `draw_llvm.c`): a multiply of column 0 by x, then a
//! multiply and a separate add for each further column (llvmpipe lowers fused
//! multiply-adds in vertex programs), and the window position is fma(x·(1/w), scale,
//! translate). Colours are clamped to [0, 1] here, before any interpolation, as Mesa
//! clamps vertex colours in compatibility contexts.

use glam::{DMat3, DVec3, DVec4, Mat4, Vec4};

use super::assembly::{BatchVertex, MaterialChange};
use super::lighting::{
    BatchMaterial, LANES, Lane, LightingSetup, LitColor, LitLanes, MaterialTerms, VertexMaterial,
    lane, light_lanes, light_sides,
};
use super::viewport::{Attributes, MAX_ATTRS, WinVertex};
use super::{DrawState, Emulated, FusedMulAdd};
use crate::state::lighting::{ColorMaterial, LightingState, Material};

/// Where each attribute lives in `WinVertex::attr`.
pub mod slots {
    /// Front primary colour (RGBA); also the only colour when lighting is off.
    pub const FRONT: usize = 0;
    /// Back primary colour, with two-sided lighting.
    pub const BACK: usize = 4;
    /// Front secondary (specular) colour, with GL_SEPARATE_SPECULAR_COLOR.
    pub const FRONT_SECONDARY: usize = 8;
    /// Back secondary colour.
    pub const BACK_SECONDARY: usize = 12;
    /// Phong shading: the eye-space normal (3 values).
    pub const NORMAL: usize = 0;
    /// Phong shading: the eye-space position (3 values).
    pub const EYE: usize = 3;
    /// Phong shading: the vertex colour, for glColorMaterial (4 values).
    pub const COLOR: usize = 6;
    /// Phong shading: the number of slots used.
    pub const PHONG_COUNT: usize = 10;
    /// With fog: the eye-space z the fog coordinate comes from.
    pub const FOG: usize = 16;
}

/// A vertex after vertex processing: clip coordinates, the clip test's outcome, and
/// window coordinates with the attributes.
///
/// Its window position snapped to the rasterizer's fixed point is not here but in the
/// compact array beside the shaded vertices (`finish`'s `snapped`): snapped once per
/// vertex rather than in each triangle that shares it, and read there by every triangle.
///
/// Laid out (repr(C), aligned to 32 bytes: 128 bytes) so that what rasterizing reads of
/// it first, the window position and the front colour, is its first 32 bytes, always
/// within one cache line, the one the sift's draw asks for ahead (it straddled two half
/// the time; sphere_strip_1 took 0.93 of the time).
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(32))]
pub struct ShadedVertex {
    /// Window position (valid when `clip_mask` is 0) and attributes.
    pub win: WinVertex,
    /// Clip-space position (x, y, z, w).
    pub clip: [f32; 4],
    /// One bit per clip plane the vertex is outside of (see `clip::PLANES`); 0 inside.
    pub clip_mask: u16,
    /// Unused: the two bytes before `user` made a field, so that a shaded vertex has no
    /// padding and its buffer can hold it as plain 16-byte words (`ShadedBuffer`).
    pub pad: u16,
    /// The distances to the enabled user clip planes (bit 6 + i of the mask). Written
    /// only when some plane is enabled (`finish_position`): with none, they may hold
    /// anything, and nothing reads them.
    pub user: [f32; 6],
}

// The layout described above: one 32-byte-aligned block of four 32-byte pieces, with
// no padding (what the ffi layer's `bytemuck::Pod` for it relies on).
const _: () = assert!(std::mem::size_of::<ShadedVertex>() == 128);
const _: () = assert!(std::mem::size_of::<WinVertex>() == 4 * (4 + MAX_ATTRS));
const _: () = assert!(std::mem::size_of::<ShadedVertex>() == (4 + MAX_ATTRS + 4 + 1 + 6) * 4);
// `ShadedBuffer`'s words are 16 bytes, aligned to 16 (its slack counts on it).
const _: () = assert!(std::mem::align_of::<u128>() == 16);

/// Shaded vertices, each on two whole cache lines (64-byte aligned), in memory grown
/// zeroed: a large buffer the allocator maps fresh is then untouched, and only the pages
/// the shading writes are faulted in (see `super::grow_zeroed`). Not `Clone`: a copy's
/// words could start elsewhere against the 64-byte boundary. A `Vec<ShadedVertex>`
/// cannot be grown so: the system allocator zeroes a block aligned beyond 16 bytes by
/// writing it, and a run's buffer is a megabyte, of which a short program may write
/// little. The alignment is this buffer's own: glibc happened to give a large
/// `Vec<ShadedVertex>` 64 bytes; at 32, each vertex on three lines, sphere_tris_1 took
/// 1.075 of the time.
#[derive(Default)]
pub struct ShadedBuffer {
    /// The vertices as 16-byte words, `WORDS` a vertex, from the first word at a 64-byte
    /// boundary: `SLACK` words more than the vertices take, for a block that starts
    /// elsewhere.
    words: Vec<u128>,
}

impl ShadedBuffer {
    const WORDS: usize = std::mem::size_of::<ShadedVertex>() / 16;
    const LINE: usize = 64;
    const SLACK: usize = Self::LINE / 16 - 1;

    /// Makes it at least `n` vertices long (at least twice as long as it was):
    /// new vertices zero, those it held kept.
    pub fn grow(&mut self, n: usize) {
        if self.len() < n {
            let n = n.max(2 * self.len());
            let mut grown = ShadedBuffer {
                words: bytemuck::zeroed_vec(n * Self::WORDS + Self::SLACK),
            };
            grown[..self.len()].copy_from_slice(self);
            *self = grown;
        }
    }

    /// Keeps its first `n` vertices.
    pub fn truncate(&mut self, n: usize) {
        if self.len() > n {
            self.words.truncate(n * Self::WORDS + Self::SLACK);
        }
    }

    /// The first vertex's word, and how many vertices there are.
    fn span(&self) -> (usize, usize) {
        let past = self.words.as_ptr() as usize % Self::LINE;
        let start = (Self::LINE - past) % Self::LINE / 16;
        let n = self.words.len().saturating_sub(Self::SLACK) / Self::WORDS;
        (start, n)
    }
}

impl std::ops::Deref for ShadedBuffer {
    type Target = [ShadedVertex];

    fn deref(&self) -> &[ShadedVertex] {
        match self.span() {
            (_, 0) => &[],
            (start, n) => bytemuck::cast_slice(&self.words[start..start + n * Self::WORDS]),
        }
    }
}

impl std::ops::DerefMut for ShadedBuffer {
    fn deref_mut(&mut self) -> &mut [ShadedVertex] {
        match self.span() {
            (_, 0) => &mut [],
            (start, n) => bytemuck::cast_slice_mut(&mut self.words[start..start + n * Self::WORDS]),
        }
    }
}

impl std::fmt::Debug for ShadedBuffer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ShadedBuffer({} vertices)", self.len())
    }
}

/// `m · v` as Mesa's vertex program computes it on llvmpipe: column 0 times x, then for
/// each further column a multiply and a separate add.
#[inline]
pub fn transform_point(m: &Mat4, v: Vec4) -> [f32; 4] {
    let c = [m.x_axis, m.y_axis, m.z_axis, m.w_axis];
    let mut out = [0.0f32; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let mut r = c[0][i] * v.x;
        r += c[1][i] * v.y;
        r += c[2][i] * v.z;
        r += c[3][i] * v.w;
        *o = r;
    }
    out
}

/// The clip test of Mesa's draw module: bit i set when the vertex is outside plane i of
/// `clip::PLANES` (right, left, top, bottom, near, far). NaN compares false, so a NaN
/// coordinate sets no bit; such vertices are dropped later, at rasterization.
///
/// Four and two lanes compared at once: `0 > x + w` is `-x > w` (a rounded sum has the
/// sign of the exact one, and NaN is false both ways). (Six scalar compares, two adds
/// and the shifts were ~30 instructions; every shaded vertex takes one.)
#[inline(always)]
pub fn clip_mask(c: &[f32; 4]) -> u16 {
    let [x, y, z, w] = *c;
    let w4 = Vec4::splat(w);
    let xy = Vec4::new(x, -x, y, -y).cmpgt(w4).bitmask();
    let zz = Vec4::new(-z, z, f32::NEG_INFINITY, f32::NEG_INFINITY)
        .cmpgt(w4)
        .bitmask();
    (xy | zz << 4) as u16
}

/// The distances of position `c` to the user clip planes (given in the same space), as
/// the vertex shader's clip distances: each summed left to right; and the mask bits
/// (6 + i) of the planes it is outside of (negative or NaN distance).
#[inline]
pub fn user_clip(c: &[f32; 4], planes: &[(usize, [f32; 4])]) -> ([f32; 6], u16) {
    let mut d = [0.0f32; 6];
    let mut mask = 0u16;
    for &(i, p) in planes {
        let v = c[0] * p[0] + c[1] * p[1] + c[2] * p[2] + c[3] * p[3];
        d[i] = v;
        if v.is_nan() || v < 0.0 {
            mask |= 1 << (6 + i);
        }
    }
    (d, mask)
}

/// The enabled user clip planes in eye space: vertices are tested against them with
/// their eye-space position, which is what matches Mesa best (measured).
pub fn eye_planes(t: &crate::state::TransformState) -> Vec<(usize, [f32; 4])> {
    (0..6)
        .filter(|&i| t.clip_enabled[i])
        .map(|i| (i, t.clip_planes[i]))
        .collect()
}

/// The enabled user clip planes moved into clip space, as Mesa's glRasterPos tests them
/// (`_ClipUserPlane`: the eye plane times the inverse projection).
pub fn clip_space_planes(t: &crate::state::TransformState) -> Vec<(usize, [f32; 4])> {
    eye_planes(t)
        .into_iter()
        .map(|(i, e)| (i, crate::matrix::plane_times_inverse(e, t.projection.top())))
        .collect()
}

/// How vertices are lit in a batch.
#[derive(Clone, Debug)]
pub struct VertexLighting {
    /// The lights and light model.
    pub setup: LightingSetup,
    /// The modelview matrix (eye position = MV · v).
    pub modelview: Mat4,
    /// The inverse transpose of the modelview's upper 3×3, for normals.
    pub normal_matrix: DMat3,
    /// GL_NORMALIZE.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL's factor, when enabled (and GL_NORMALIZE is not).
    pub rescale: Option<f64>,
    /// glColorMaterial, when GL_COLOR_MATERIAL is enabled.
    pub color_material: Option<ColorMaterial>,
}

impl VertexLighting {
    /// The lighting of a batch drawn with `lighting` under `modelview`.
    pub fn new(lighting: &LightingState, modelview: &Mat4) -> VertexLighting {
        let upper = DMat3::from_mat4(modelview.as_dmat4());
        let inverse = upper.inverse();
        let inverse = if inverse.is_finite() {
            inverse
        } else {
            DMat3::ZERO
        };
        // GL 1.5 §2.11.3: rescale by 1 / |third row of the inverse|... applied to the
        // transformed normal, i.e. the length of the inverse's third column here.
        let row = inverse.row(2);
        let rescale = (lighting.rescale_normal && !lighting.normalize).then(|| {
            let len = row.length();
            if len > 0.0 { 1.0 / len } else { 1.0 }
        });
        VertexLighting {
            setup: LightingSetup::new(lighting),
            modelview: *modelview,
            normal_matrix: inverse.transpose(),
            normalize: lighting.normalize,
            rescale,
            color_material: lighting
                .color_material_enabled
                .then_some(lighting.color_material),
        }
    }

    /// The eye-space normal of an object-space normal.
    pub fn eye_normal(&self, n: glam::Vec3A) -> DVec3 {
        let n = self.normal_matrix * n.as_dvec3();
        if self.normalize {
            n * super::lighting::inverse_length(n.length())
        } else if let Some(f) = self.rescale {
            n * f
        } else {
            n
        }
    }

    /// The eye-space position of an object-space vertex.
    pub fn eye_position(&self, p: Vec4) -> DVec3 {
        let e = transform_point(&self.modelview, p);
        DVec3::new(e[0] as f64, e[1] as f64, e[2] as f64)
    }
}

/// The materials a vertex is lit with: the batch's current ones, with glColorMaterial's
/// tracked parameters replaced by the vertex colour.
pub fn vertex_materials(
    materials: &[Material; 2],
    color_material: Option<ColorMaterial>,
    color: Vec4,
) -> [Material; 2] {
    let mut m = *materials;
    if let Some(cm) = color_material {
        for (side, mat) in m.iter_mut().enumerate() {
            if cm.face.includes(side) {
                mat.set_color(cm.mode, color);
            }
        }
    }
    m
}

fn put(attr: &mut Attributes, slot: usize, v: DVec4) {
    let c = v.clamp(DVec4::ZERO, DVec4::ONE);
    for k in 0..4 {
        // NaN (from an infinite attenuation, say) becomes 0 like any other bad colour.
        attr[slot + k] = if c[k].is_nan() { 0.0 } else { c[k] as f32 };
    }
}

/// Writes into `out` the shaded vertex at clip position `clip` (of view-volume clip mask
/// `mask`, `clip_mask(&clip)`) with attributes `attr` (`finish_position` says what else
/// it writes), and its snapped position (or NOT_SNAPPED) into `snapped`, the compact copy
/// the sift reads (`pipeline::sift`). Vertices outside the clip volume get no window
/// position: only the clipper's new vertices, computed from clip coordinates, are ever
/// rasterized in their place. (Written in place: returned by value, the vertex was copied
/// twice on its way to the output, about 50 of a lit vertex's ~700 instructions.)
#[inline(always)]
fn finish<F: FusedMulAdd>(
    ds: &DrawState,
    clip: [f32; 4],
    mask: u16,
    attr: &Attributes,
    position: Vec4,
    (out, snapped): (&mut ShadedVertex, &mut [i32; 2]),
) {
    out.win.attr = *attr;
    finish_position::<F>(ds, clip, mask, position, (out, snapped));
}

/// `finish` for a vertex whose attributes are in `out` already: all of it but them.
///
/// The distances to the user clip planes are written only when some are enabled: they
/// are read only for the mask's bits of the enabled planes (`clip::plane_distance`), bits
/// that no vertex has with none enabled. (With some enabled, all six are written, and a
/// vertex the clipper makes interpolates them; those of planes not enabled are never
/// read.)
#[inline(always)]
fn finish_position<F: FusedMulAdd>(
    ds: &DrawState,
    clip: [f32; 4],
    mask: u16,
    position: Vec4,
    (out, snapped): (&mut ShadedVertex, &mut [i32; 2]),
) {
    let mut clip_mask = mask;
    if !ds.user_planes.is_empty() {
        let (user, user_mask) =
            user_clip(&transform_point(&ds.modelview, position), &ds.user_planes);
        out.user = user;
        clip_mask |= user_mask;
    }
    out.clip = clip;
    out.clip_mask = clip_mask;
    // (Outside, the window position is left as it was: nothing reads it, `ShadedVertex`.)
    *snapped = if clip_mask == 0 {
        ds.viewport.position_with::<F>(&clip, &mut out.win);
        super::raster::triangle::fixed(&out.win).unwrap_or(NOT_SNAPPED)
    } else {
        NOT_SNAPPED
    };
}

/// What the compact array of snapped positions beside the shaded vertices holds for a
/// vertex that has none (outside the view volume, or not rasterizable: `triangle::fixed`
/// gives None): a pair `triangle::fixed` never gives (its coordinates are below 2^29 in
/// magnitude).
pub const NOT_SNAPPED: [i32; 2] = [i32::MIN, i32::MIN];

/// A run of a batch's vertices to shade, and what shading them needs of the batch.
pub struct ShadeRun<'a> {
    /// The vertices.
    pub vertices: &'a [BatchVertex],
    /// The batch index of the first (which material changes apply).
    pub first: usize,
    /// What `map` adds to a slot of `out`.
    pub base: usize,
    /// The batch's materials before its first change (`Batch::material_changes`).
    pub materials_at_start: Option<&'a [Material; 2]>,
    /// The batch's material changes.
    pub changes: &'a [MaterialChange],
    /// The vertices are distinct already (an indexed draw's): no cache.
    pub distinct: bool,
    /// What the cache holds may be kept: vertices of the same batch shaded with the
    /// same materials (by an earlier call for another run), whose `map` entries stay
    /// valid (they name slots by `base` + slot).
    pub keep_cache: bool,
    /// Every vertex has the same colour (`Batch::color_varying` was false when the run
    /// was handed out): the cache's keys then leave the colour out.
    pub one_color: bool,
}

/// Transforms and shades the vertices of a run, one for each slot of `map`: each
/// distinct vertex once, into `out` from its first slot on, and `map[i]` = `run.base` +
/// the slot of out that holds `run.vertices[i]` (so with `out` the part of a buffer that
/// begins at `run.base`, `map` indexes the whole buffer; with `keep_cache`, an entry may
/// name a vertex shaded by an earlier call); `masks[i]` is that vertex's clip mask
/// against the view volume (`clip_mask`), and `snapped[s]` the snapped position of the
/// vertex in slot s of `out` (`finish`). Returns the number of slots of `out` written.
/// `cache` is the memory of the repeated-vertex cache (see below), kept between calls;
/// what it held before is used only with `keep_cache`.
pub fn shade_run(
    ds: &DrawState,
    run: &ShadeRun,
    out: &mut [ShadedVertex],
    snapped: &mut [[i32; 2]],
    map: &mut [u32],
    masks: &mut [u16],
    cache: &mut VertexCache,
) -> usize {
    match NATIVE_AVX2.get() {
        Some(native) => native(ds, run, (out, snapped), map, masks, cache),
        None => shade_run_with::<Emulated>(ds, run, out, snapped, map, masks, cache),
    }
}

/// `shade_run` for a CPU with AVX2 and FMA: the same code, compiled so that the lighting
/// of eight vertices at once (`light_lanes`) has its f64 lanes in four-lane registers, and
/// the viewport mapping's fused multiply-adds are the instruction. The same operations
/// on each lane, so the same results (the fused multiply-add's too, but for a window
/// coordinate within 2^-126 of zero, which rounds to the same pixel and depth).
///
/// # Safety
/// Only on a CPU with AVX2 and FMA (running it elsewhere is undefined):
/// `install_native_avx2`'s caller checks before it installs it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
pub fn shade_run_native(
    ds: &DrawState,
    run: &ShadeRun,
    (out, snapped): (&mut [ShadedVertex], &mut [[i32; 2]]),
    map: &mut [u32],
    masks: &mut [u16],
    cache: &mut VertexCache,
) -> usize {
    shade_run_with::<super::Native>(ds, run, out, snapped, map, masks, cache)
}

/// `shade_run_native` compiled for AVX-512 as well: the same operations, with 32 vector
/// registers instead of 16 (so fewer spills).
///
/// # Safety
/// Only on a CPU with AVX2, FMA, AVX-512F and AVX-512VL: `install_native_avx2`'s caller
/// checks.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
pub fn shade_run_avx512(
    ds: &DrawState,
    run: &ShadeRun,
    (out, snapped): (&mut [ShadedVertex], &mut [[i32; 2]]),
    map: &mut [u32],
    masks: &mut [u16],
    cache: &mut VertexCache,
) -> usize {
    shade_run_with::<super::Native>(ds, run, out, snapped, map, masks, cache)
}

/// The signature of `shade_run`.
pub type ShadeRunFn = for<'d, 'r, 'v, 'o, 's, 'm, 'k, 'c> fn(
    &'d DrawState,
    &'r ShadeRun<'v>,
    (&'o mut [ShadedVertex], &'s mut [[i32; 2]]),
    &'m mut [u32],
    &'k mut [u16],
    &'c mut VertexCache,
) -> usize;

/// The vertex shading `shade_run` uses instead of its portable one, once installed.
static NATIVE_AVX2: std::sync::OnceLock<ShadeRunFn> = std::sync::OnceLock::new();

/// Makes `shade_run` use `f`, which shades as it does (the C boundary installs
/// `shade_run_native` where the CPU has AVX2 and FMA, `shade_run_avx512` where it has
/// AVX-512 too). The first installation stays.
pub fn install_native_avx2(f: ShadeRunFn) {
    let _ = NATIVE_AVX2.set(f);
}

#[inline(always)]
fn shade_run_with<F: FusedMulAdd>(
    ds: &DrawState,
    run: &ShadeRun,
    out: &mut [ShadedVertex],
    snapped: &mut [[i32; 2]],
    map: &mut [u32],
    masks: &mut [u16],
    cache: &mut VertexCache,
) -> usize {
    let start = run.base;
    let range = run.first..run.first + run.vertices.len();
    let vertices = run.vertices;
    let mut written = 0;
    let Some(lit) = &ds.lighting else {
        // Unlit vertices that repeat are also taken from the cache (see below): the
        // result is as pure a function of the vertex.
        cache.start(run.distinct, run.keep_cache, !run.one_color);
        let mut offset = 0;
        while offset < vertices.len() {
            let (found, end, miss) =
                cache.take_hits_from(vertices, (map, masks), offset, usize::MAX);
            offset += found;
            if offset == end {
                continue;
            }
            let v = &vertices[offset];
            let clip = transform_point(&ds.mvp, v.position);
            let mut attr = [0.0; MAX_ATTRS];
            put(&mut attr, slots::FRONT, v.color.as_dvec4());
            if ds.fog {
                attr[slots::FOG] = transform_point(&ds.modelview, v.position)[2];
            }
            let mask = clip_mask(&clip);
            let slot = (&mut out[written], &mut snapped[written]);
            finish::<F>(ds, clip, mask, &attr, v.position, slot);
            map[offset] = (start + written) as u32;
            masks[offset] = mask;
            cache.put_miss(miss, start + written, mask);
            written += 1;
            offset += 1;
        }
        return written;
    };
    // Materials as they stood at this range's first vertex: the batch's starting ones
    // with every change made before it applied.
    let changes = run.changes;
    let mut materials = run.materials_at_start.copied().unwrap_or(ds.materials);
    let mut next_change = 0;
    while next_change < changes.len() && changes[next_change].vertex <= range.start {
        let c = &changes[next_change];
        apply_change(&mut materials, c);
        next_change += 1;
    }
    // Lit vertices that repeat (GL_TRIANGLES meshes send each vertex several times) are
    // shaded once: shading is a pure function of the vertex and the materials, so a
    // small cache keyed by the vertex's exact bits changes no result. It is dropped at
    // every material change.
    // Without glColorMaterial, the materials' per-light terms are the same for every
    // vertex until the next change: made once here and at each change.
    let two_side = lit.setup.two_side;
    let batch_terms = |m: &[Material; 2]| {
        (lit.color_material.is_none() && ds.phong.is_none()).then(|| {
            let back = two_side.then(|| BatchMaterial::new(&lit.setup, &m[1]));
            (BatchMaterial::new(&lit.setup, &m[0]), back)
        })
    };
    let mut terms = batch_terms(&materials);
    // Vertices lit with the batch's terms wait in `group` until LANES of them are lit
    // at once (`light_lanes`); their slots are taken when they are met, so that the
    // output is laid out as if each were shaded there.
    let mut group = LitGroup::default();
    // The eye-space position (a second matrix transform) only where something reads it.
    let needs_eye = lit.setup.uses_eye() || ds.fog || ds.phong.is_some();
    // The colour changes the shading only through glColorMaterial or per-fragment
    // lighting (which reads it): else the keys leave it out, as they do where every
    // vertex has the same one.
    let colors = !run.one_color && (lit.color_material.is_some() || ds.phong.is_some());
    cache.start(run.distinct, run.keep_cache, colors);
    let mut offset = 0;
    while offset < vertices.len() {
        let index = range.start + offset;
        if next_change < changes.len() && changes[next_change].vertex <= index {
            if let Some(terms) = &terms {
                group.light::<F>(ds, lit, terms, (out, snapped));
            }
            while next_change < changes.len() && changes[next_change].vertex <= index {
                apply_change(&mut materials, &changes[next_change]);
                next_change += 1;
            }
            cache.clear();
            terms = batch_terms(&materials);
        }
        // The hits up to the next material change at most (looked up one by one in the
        // loop that lights the misses, the shading of the sphere's triangle lists, five
        // vertices in six a hit, did 1.11x the instructions).
        let limit = match changes.get(next_change) {
            // (Past this vertex: the changes up to it were applied above.)
            Some(c) => c.vertex - range.start,
            None => usize::MAX,
        };
        let (found, end, miss) = cache.take_hits_from(vertices, (map, masks), offset, limit);
        offset += found;
        if offset == end {
            continue;
        }
        let v = &vertices[offset];
        let clip = transform_point(&ds.mvp, v.position);
        let eye = if needs_eye {
            lit.eye_position(v.position)
        } else {
            DVec3::ZERO
        };
        let n = lit.eye_normal(v.normal);
        if let Some(terms) = &terms {
            let mask = clip_mask(&clip);
            group.push(written, clip, mask, eye, n, v.position);
            if group.len == LANES {
                group.light::<F>(ds, lit, terms, (out, snapped));
            }
            map[offset] = (start + written) as u32;
            masks[offset] = mask;
            cache.put_miss(miss, start + written, mask);
            written += 1;
            offset += 1;
            continue;
        }
        let mut attr = [0.0; MAX_ATTRS];
        if ds.fog {
            attr[slots::FOG] = eye[2] as f32;
        }
        if ds.phong.is_some() {
            for k in 0..3 {
                attr[slots::NORMAL + k] = n[k] as f32;
                attr[slots::EYE + k] = eye[k] as f32;
            }
            for k in 0..4 {
                attr[slots::COLOR + k] = v.color[k];
            }
        } else {
            // With glColorMaterial each vertex has its own materials.
            let m = vertex_materials(&materials, lit.color_material, v.color);
            let front = VertexMaterial::new(&lit.setup, &m[0]);
            let back = two_side.then(|| VertexMaterial::new(&lit.setup, &m[1]));
            let front = light_front_back(&lit.setup, &front, back.as_ref(), eye, n, &mut attr);
            put(&mut attr, slots::FRONT, front.primary);
            put(&mut attr, slots::FRONT_SECONDARY, front.secondary);
        }
        let mask = clip_mask(&clip);
        let slot = (&mut out[written], &mut snapped[written]);
        finish::<F>(ds, clip, mask, &attr, v.position, slot);
        map[offset] = (start + written) as u32;
        masks[offset] = mask;
        cache.put_miss(miss, start + written, mask);
        written += 1;
        offset += 1;
    }
    if let Some(terms) = &terms {
        group.light::<F>(ds, lit, terms, (out, snapped));
    }
    written
}

/// Up to `LANES` vertices waiting to be lit with a batch's material terms: where each
/// goes in the output, and what was computed of it (the eye-space positions and normals
/// as lanes, the layout `light_lanes` takes: put there one vertex at a time, rather than
/// gathered from per-vertex vectors afterwards).
#[derive(Default)]
struct LitGroup {
    len: usize,
    slot: [usize; LANES],
    clip: [[f32; 4]; LANES],
    mask: [u16; LANES],
    eye: [Lane; 3],
    n: [Lane; 3],
    position: [Vec4; LANES],
}

impl LitGroup {
    #[inline(always)]
    fn push(
        &mut self,
        slot: usize,
        clip: [f32; 4],
        mask: u16,
        eye: DVec3,
        n: DVec3,
        position: Vec4,
    ) {
        let k = self.len;
        self.slot[k] = slot;
        self.clip[k] = clip;
        self.mask[k] = mask;
        for c in 0..3 {
            self.eye[c][k] = eye[c];
            self.n[c][k] = n[c];
        }
        self.position[k] = position;
        self.len += 1;
    }

    /// Lights the waiting vertices with `terms` (front, and back with two-sided
    /// lighting) and writes them to their slots of `out`.
    #[inline(always)]
    fn light<F: FusedMulAdd>(
        &mut self,
        ds: &DrawState,
        lit: &VertexLighting,
        terms: &(BatchMaterial, Option<BatchMaterial>),
        out: (&mut [ShadedVertex], &mut [[i32; 2]]),
    ) {
        if self.len == 0 {
            return;
        }
        // Lanes left over are given the first vertex again; their colours are dropped.
        for k in self.len..LANES {
            for c in 0..3 {
                self.eye[c][k] = self.eye[c][0];
                self.n[c][k] = self.n[c][0];
            }
        }
        match &terms.1 {
            Some(back) => {
                let minus = std::array::from_fn(|c| lane(|k| -self.n[c][k]));
                let sides = [&terms.0, back];
                let colours = light_lanes(&lit.setup, sides, &self.eye, &[self.n, minus]);
                self.write::<F, 2>(ds, &colours, out);
            }
            None => {
                let colours = light_lanes(&lit.setup, [&terms.0], &self.eye, &[self.n]);
                self.write::<F, 1>(ds, &colours, out);
            }
        }
        self.len = 0;
    }

    /// Writes the waiting vertices, lit with `colours` (S sides), to their slots.
    #[inline(always)]
    fn write<F: FusedMulAdd, const S: usize>(
        &self,
        ds: &DrawState,
        colours: &LitLanes<S>,
        out: (&mut [ShadedVertex], &mut [[i32; 2]]),
    ) {
        // Where the slots below `ds.attrs` are the lit primary colours alone (four a side:
        // no fog, secondary colour or Phong slots, `DrawState::new`), those are written
        // into the output alone, with no attributes built and copied, nor the slots above
        // zeroed, which nothing reads (sphere_strip_1's shading instructions 508.9M ->
        // 466.0M, with `finish_position` writing the user-plane distances only with
        // planes enabled; a loop for each, as the test of `lean` in one loop took 1.5%
        // more).
        if ds.attrs == 4 * S {
            self.write_as::<F, S, true>(ds, colours, out);
        } else {
            self.write_as::<F, S, false>(ds, colours, out);
        }
    }

    /// `write`, with only the primary colours if `LEAN`.
    #[inline(always)]
    fn write_as<F: FusedMulAdd, const S: usize, const LEAN: bool>(
        &self,
        ds: &DrawState,
        colours: &LitLanes<S>,
        (out, snapped): (&mut [ShadedVertex], &mut [[i32; 2]]),
    ) {
        for k in 0..self.len {
            let slot = self.slot[k];
            let (Some(o), Some(s)) = (out.get_mut(slot), snapped.get_mut(slot)) else {
                continue;
            };
            let front = colours.color(0, k);
            let back = (S == 2).then(|| colours.color(1, k));
            if !LEAN {
                // Every slot below `ds.attrs`, zero where nothing is lit into it.
                let mut attr = [0.0; MAX_ATTRS];
                if ds.fog {
                    attr[slots::FOG] = self.eye[2][k] as f32;
                }
                put(&mut attr, slots::FRONT_SECONDARY, front.secondary);
                if let Some(back) = &back {
                    put(&mut attr, slots::BACK_SECONDARY, back.secondary);
                }
                o.win.attr = attr;
            }
            put(&mut o.win.attr, slots::FRONT, front.primary);
            if let Some(back) = &back {
                put(&mut o.win.attr, slots::BACK, back.primary);
            }
            let (clip, mask) = (self.clip[k], self.mask[k]);
            finish_position::<F>(ds, clip, mask, self.position[k], (o, s));
        }
    }
}

/// Lights the front of a vertex with `front`, returning its colours, and with two-sided
/// lighting (a `back` material) its back with −n, putting those into `attr`.
#[inline(always)]
fn light_front_back<T: MaterialTerms>(
    setup: &LightingSetup,
    front: &T,
    back: Option<&T>,
    eye: DVec3,
    n: DVec3,
    attr: &mut Attributes,
) -> LitColor {
    match back {
        Some(back) => {
            let [front, back] = light_sides(setup, [front, back], eye, [n, -n]);
            put(attr, slots::BACK, back.primary);
            put(attr, slots::BACK_SECONDARY, back.secondary);
            front
        }
        None => {
            let [front] = light_sides(setup, [front], eye, [n]);
            front
        }
    }
}

/// A direct-mapped cache of shaded vertices, keyed by the bits of a vertex's position,
/// colour and normal: each entry holds where in the output that vertex was shaded (an
/// index, not a copy, so that the table stays small), and its key lies in a ring of keys
/// at that index (`keys`). The table is kept between batches (`Scratch`) and emptied by
/// a new stamp rather than rewritten: a batch of the lecture benchmark wrote 96-192 KiB
/// of empty entries per thread before.
///
/// An entry is eight bytes, so a run's 8192 entries take 64 KiB, where with the key in
/// each entry (a cache line) its 4096 took 256 KiB. The ring is 768 KiB a cache, but
/// its keys are written in the order shaded and read back mostly a strip or a row of
/// quads later, from lines written shortly before, so only its recent part is in use.
/// A hit reads two lines instead of one (the API scenes' shading, every vertex a hit,
/// took 1.055x the instructions), but with twice the entries the sphere benchmarks shade
/// fewer vertices (shading instructions: sphere_strip_8 1408M -> 1273M, sphere_strip_1
/// 577M -> 515-529M, sphere_tris_1 705M -> 672M), and took less time (medians of 14
/// pairs: sphere_tris_1 0.937, sphere_strip_8 0.965, sphere_strip_1 0.986,
/// api_offscreen 0.978, lecture 0.994). With the keys in the entries, 8192 entries
/// shaded as few vertices but took 1.03-1.07x the time of 4096. (The prefetch of a
/// block's entries before their lookups went with the large entries: 64 KiB of entries
/// stay in the second-level cache.)
///
/// A hit is always right: an entry is found only if the key at its index is the one
/// looked up. A later put of another vertex at an index congruent modulo KEY_RING (above
/// or below: a thread may shade runs out of order) overwrites that key and so loses the
/// entry (a miss, never a wrong vertex); and if the key there is the one looked up, the
/// put that wrote it also wrote this slot of the table (the slot is the key's), so the
/// entry is that put's (with the key's tag, `Entry::tag`), unless a later put to the
/// slot replaced it, and that put wrote its own key at its own index. This rests on two
/// things: the slot of a key never changes (the table's size is fixed), and a stamp is
/// not used again while a key in the ring carries it (`clear`'s wrap).
#[derive(Debug)]
pub struct VertexCache {
    /// The table: a fixed length, so that a slot needs no bounds test (64 KiB, written
    /// once, when the cache is made).
    entries: Box<[Entry; TABLE]>,
    /// The key of each vertex put, at its `at` modulo KEY_RING: an entry's key is read
    /// from here.
    keys: Box<[Key; KEY_RING]>,
    /// Whether the cache is on: off for a batch whose vertices are distinct already (an
    /// indexed draw's).
    on: bool,
    /// Whether the keys hold the colour (`key`): where it changes no result, they hold
    /// zero words in its place, and the lookups compare four words, not six (the API
    /// scenes' hits took ~47 instructions each with six).
    colors: bool,
    /// The stamp of the keys put since the last clear; a key with another one is found
    /// by no lookup.
    stamp: u16,
}

/// A vertex's bits: position, colour and normal, two words in each u64 (read straight
/// from the vertex, and compared without a call to memcmp), with the cache's stamp in
/// the high half of the last word, beside the normal's z (so that an entry of an earlier
/// run, or an empty one, fails the key's compare: no compare of its own, three
/// instructions a hit); words 2 and 3, the colour's, are zero in a cache that leaves it
/// out (`VertexCache::colors`).
type Key = [u64; 6];

/// How many keys `VertexCache::keys` holds: two sealed runs' (a sealed run's
/// `ShadeRun::base` is a multiple of SEALED_RUN), so that a run's keys leave those of the
/// run before and the run after in place, whichever order a thread shades them in. (A
/// longer run of `shade_parallel` only overwrites its own older keys: lost hits.) A
/// fixed length, so that its index needs no bounds test; zeroed by the allocator, and
/// touched where keys are written (all of it at the stamp's wrap, once in 2^16 clears).
const KEY_RING: usize = 2 * super::SEALED_RUN;

/// How many entries `VertexCache::entries` holds.
const TABLE: usize = 1 << VertexCache::BITS;

impl Default for VertexCache {
    fn default() -> VertexCache {
        let keys: Box<[Key]> = vec![Key::default(); KEY_RING].into_boxed_slice();
        let entries: Box<[Entry]> = vec![Entry::default(); TABLE].into_boxed_slice();
        VertexCache {
            entries: entries
                .try_into()
                .unwrap_or_else(|_| unreachable!("TABLE entries")),
            keys: keys
                .try_into()
                .unwrap_or_else(|_| unreachable!("KEY_RING keys")),
            on: false,
            colors: false,
            stamp: 0,
        }
    }
}

/// A vertex the cache was asked for and does not hold: its key, its slot and its tag.
#[derive(Clone, Copy, Debug)]
struct Miss {
    key: Key,
    slot: usize,
    tag: u16,
}

/// A table entry: its key is `VertexCache::keys[VertexCache::ring(at)]`.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    /// What `map` holds for the vertex: where it was shaded (`ShadeRun::base` + its
    /// slot of the output).
    at: u32,
    /// What `masks` holds for it (its clip mask against the view volume).
    mask: u16,
    /// The next 16 bits of its key's hash after the slot's (`VertexCache::slot_of`),
    /// in the two bytes the entry had spare. A lookup whose tag differs is a miss with
    /// no look at the ring's key: a miss's entry is mostly an older vertex's, whose key
    /// lies in a line long out of the caches (a strip's vertices are one in two a miss:
    /// 14 pairs, sphere_strip_1 took 0.934 of the time, sphere_strip_8 0.945,
    /// sphere_tris_1 0.999, api_offscreen 0.958; a hit takes three instructions more,
    /// the API scenes' shading 1.079x). It turns away no key that the ring's compare
    /// would take: an entry is written by the put of a key with that key's tag.
    tag: u16,
}

impl VertexCache {
    /// Slots: 8192 (64 KiB), a sealed run's vertices. A strip of a mesh meets its
    /// vertices again one strip later, a triangle list one row of quads later (about 800
    /// distinct vertices on for the benchmark's sphere); with 1024 slots fewer than half
    /// of those were still there, with 8192 about nine in ten (sphere_strip_8 did 20%
    /// fewer instructions than with 1024; 4096, the table of entries that held their
    /// keys, shaded 118.5k vertices of its 100.7k distinct, 8192 110.1k, by a model of
    /// the strips' sphere in one thread).
    ///
    /// Every run uses all of them, however short: the slot is then the hash's top 13
    /// bits, a shift by a constant, and below the table's length. (With as many slots
    /// as the run's vertices, up to 8192, a hit loaded the shift and the table's length
    /// from the stack and tested the slot against it: the API scenes, every vertex a
    /// hit, took 1.086x the shading instructions, and 14 pairs of api_offscreen 1.06x
    /// the time. The table's 16 pages are written when the cache is made, where a short
    /// program's small batches touched a few.)
    const BITS: u32 = 13;

    /// Starts a run, with nothing cached (none at all for an indexed draw, whose distinct
    /// elements were found before, `Batch::push_indexed`). With `keep`, a cache that is
    /// on (its last run was not an indexed draw's) and whose keys hold the colour or not
    /// as `colors` says keeps its entries.
    fn start(&mut self, distinct: bool, keep: bool, colors: bool) {
        if distinct {
            self.on = false;
            return;
        }
        if keep && self.on && self.colors == colors {
            return;
        }
        self.colors = colors;
        self.on = true;
        self.clear();
    }

    /// Forgets every vertex (at a material change, and at the start of a run).
    fn clear(&mut self) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            // Once in 2^16 clears: stamp 0 is the one no live key may carry.
            self.keys
                .iter_mut()
                .for_each(|k| k[5] &= u64::from(u32::MAX));
            self.stamp = 1;
        }
    }

    /// The key of `v` in this cache (with or without its colour, `colors`, and with its
    /// stamp).
    #[cfg(test)]
    #[inline(always)]
    fn key(&self, v: &BatchVertex) -> Key {
        if self.colors {
            self.key_with::<true>(v)
        } else {
            self.key_with::<false>(v)
        }
    }

    /// The key of `v`, with its colour if `COLORS`.
    #[inline(always)]
    fn key_with<const COLORS: bool>(&self, v: &BatchVertex) -> Key {
        let pair = |a: f32, b: f32| u64::from(a.to_bits()) | (u64::from(b.to_bits()) << 32);
        let (p, c, n) = (&v.position, &v.color, &v.normal);
        let (c0, c1) = if COLORS {
            (pair(c.x, c.y), pair(c.z, c.w))
        } else {
            (0, 0)
        };
        [
            pair(p.x, p.y),
            pair(p.z, p.w),
            c0,
            c1,
            pair(n.x, n.y),
            pair(n.z, f32::from_bits(self.stamp.into())),
        ]
    }

    /// The slot and the tag of a key, or None with the cache off (`slot_of`).
    #[cfg(test)]
    #[inline(always)]
    fn slot(&self, key: &Key) -> Option<(usize, u16)> {
        self.on.then(|| Self::slot_of(key))
    }

    /// The slot of a key and its tag (`Entry::tag`): the top 13 bits and the next 16 of
    /// one multiply-mix of the words that tell a mesh's vertices apart, the position,
    /// the normal's x and y and the colour's red and green (the full key is compared on
    /// a hit, so the hash only decides how often vertices are found, never what is
    /// drawn). The slot is below TABLE.
    #[inline(always)]
    fn slot_of(key: &Key) -> (usize, u16) {
        let h = key[0] ^ key[1].rotate_left(21) ^ key[4].rotate_left(42) ^ key[2].rotate_left(11);
        let h = h.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        (
            (h >> (64 - Self::BITS)) as usize,
            (h >> (48 - Self::BITS)) as u16,
        )
    }

    /// The shading loops' step over hits: the hits (`take_hits`) from vertex `at` of a
    /// run up to the run's end or `limit` (above `at`: the next material change, which
    /// may lie past the run), whichever is first. Returns how many it took, that end,
    /// and the miss: the vertex after the hits, for the caller to shade and `put_miss`
    /// when it comes before the end (None with the cache off).
    #[inline(always)]
    fn take_hits_from(
        &self,
        vertices: &[BatchVertex],
        (map, masks): (&mut [u32], &mut [u16]),
        at: usize,
        limit: usize,
    ) -> (usize, usize, Option<Miss>) {
        let end = limit.min(vertices.len());
        let (vertices, map, masks) = (&vertices[at..end], &mut map[at..end], &mut masks[at..end]);
        let (found, miss) = if self.colors {
            self.take_hits::<true>(vertices, map, masks)
        } else {
            self.take_hits::<false>(vertices, map, masks)
        };
        (found, end, miss)
    }

    /// Writes the `map` and `masks` entries of the first of `vertices` that the cache
    /// holds, up to the first it does not (or all); returns how many it wrote, and the
    /// key, slot and tag of the one it does not hold (that vertex's `put_miss` then
    /// neither builds its key nor hashes it again: sphere_strip_1's shading took 0.973 of
    /// the instructions). (Its own loop: within the shading loop, whose misses take many
    /// registers, a hit took ~68 instructions, with its pointers reloaded from the
    /// stack; out of line, its loop still kept the key's six words and its pointers in
    /// more registers than there are, and the shading took more instructions.)
    /// (`COLORS`: as `colors`, a loop for each.)
    #[inline(always)]
    fn take_hits<const COLORS: bool>(
        &self,
        vertices: &[BatchVertex],
        map: &mut [u32],
        masks: &mut [u16],
    ) -> (usize, Option<Miss>) {
        if !self.on {
            return (0, None);
        }
        let outputs = map.iter_mut().zip(masks.iter_mut());
        for (found, (v, (m, k))) in vertices.iter().zip(outputs).enumerate() {
            let key = self.key_with::<COLORS>(v);
            let (slot, tag) = Self::slot_of(&key);
            let Some(e) = self.find_at::<COLORS>(&key, (slot, tag)) else {
                return (found, Some(Miss { key, slot, tag }));
            };
            *m = e.at;
            *k = e.mask;
        }
        (vertices.len().min(map.len()).min(masks.len()), None)
    }

    /// The `map` and `masks` entries of a vertex with this key (`Entry::at`,
    /// `Entry::mask`), if the cache holds it, compared as `colors` says: for the tests
    /// (the shading takes its hits in `take_hits`).
    #[cfg(test)]
    fn get(&self, key: &Key) -> Option<(usize, u16)> {
        let e = if self.colors {
            self.find::<true>(key)
        } else {
            self.find::<false>(key)
        };
        e.map(|e| (e.at as usize, e.mask))
    }

    /// Where in `keys` the key of the vertex shaded at `at` lies: the one rule `put_miss`
    /// writes by and `find_at` reads by.
    #[inline(always)]
    fn ring(at: usize) -> usize {
        at % KEY_RING
    }

    /// The entry of this key, if the cache holds it; without `COLORS`, the colour words
    /// are not compared (zero in every key of a cache that leaves the colour out).
    #[cfg(test)]
    #[inline(always)]
    fn find<const COLORS: bool>(&self, key: &Key) -> Option<&Entry> {
        self.find_at::<COLORS>(key, self.slot(key)?)
    }

    /// `find` of a key whose slot and tag are `(slot, tag)`.
    #[inline(always)]
    fn find_at<const COLORS: bool>(&self, key: &Key, (slot, tag): (usize, u16)) -> Option<&Entry> {
        let e = self.entries.get(slot)?;
        if e.tag != tag {
            return None;
        }
        let stored = &self.keys[Self::ring(e.at as usize)];
        // Word by word, each compare a branch (as a fold of the differences without one,
        // it was vectorized: with AVX-512 into one masked load of the key, which waits
        // for the stores of an entry written just before to retire rather than taking
        // their values, and the API scenes, every vertex a hit on the one three before,
        // took 1.3x the time).
        let words = stored.iter().zip(key).enumerate();
        let same = words
            .filter(|(i, _)| COLORS || !matches!(i, 2 | 3))
            .all(|(_, (a, b))| a == b);
        same.then_some(e)
    }

    #[cfg(test)]
    #[inline(always)]
    fn put(&mut self, key: Key, at: usize, mask: u16) {
        if let Some((slot, tag)) = self.slot(&key) {
            self.put_miss(Some(Miss { key, slot, tag }), at, mask);
        }
    }

    /// Caches the vertex that `take_hits` did not find (nothing with None: the cache is
    /// off), shaded at `at` with clip mask `mask`.
    #[inline(always)]
    fn put_miss(&mut self, miss: Option<Miss>, at: usize, mask: u16) {
        // An index that does not fit (never: runs are far shorter) is simply not cached.
        if let (Ok(at32), Some(Miss { key, slot, tag })) = (u32::try_from(at), miss)
            && let Some(e) = self.entries.get_mut(slot)
        {
            *e = Entry {
                at: at32,
                mask,
                tag,
            };
            self.keys[Self::ring(at)] = key;
        }
    }
}

pub(crate) fn apply_change(materials: &mut [Material; 2], c: &super::assembly::MaterialChange) {
    for (side, m) in materials.iter_mut().enumerate() {
        if c.face.includes(side) {
            m.set_color(c.param, c.value);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shaded vertex's every value as bits (what two shadings into fresh buffers must
    /// agree on: a slot nothing reads keeps what the buffer held, zero in a fresh one).
    fn vertex_bits(v: &ShadedVertex) -> Vec<u32> {
        let w = &v.win;
        let mut b: Vec<u32> = [w.x, w.y, w.z, w.inv_w].map(f32::to_bits).to_vec();
        b.extend(w.attr.map(f32::to_bits));
        b.extend(v.clip.map(f32::to_bits));
        b.extend(v.user.map(f32::to_bits));
        b.push(u32::from(v.clip_mask));
        b
    }

    /// What the portable stage makes of `run` in fresh buffers, one slot per vertex: the
    /// shaded vertices written, their snapped positions, the map and the masks.
    fn shade_portable(
        ds: &DrawState,
        run: &ShadeRun,
    ) -> (Vec<ShadedVertex>, Vec<[i32; 2]>, Vec<u32>, Vec<u16>) {
        let n = run.vertices.len();
        let mut out = vec![ShadedVertex::default(); n];
        let mut snapped = vec![NOT_SNAPPED; n];
        let (mut map, mut masks) = (vec![0u32; n], vec![0u16; n]);
        let mut cache = VertexCache::default();
        let written = shade_run_with::<Emulated>(
            ds,
            run,
            &mut out,
            &mut snapped,
            &mut map,
            &mut masks,
            &mut cache,
        );
        out.truncate(written);
        snapped.truncate(written);
        (out, snapped, map, masks)
    }

    /// A vertex whose fields all differ from zero, numbered by `i`.
    fn numbered(i: usize) -> ShadedVertex {
        let mut v = ShadedVertex {
            clip: [i as f32, 1.0, 2.0, 3.0],
            clip_mask: 7,
            pad: 0,
            user: [5.0; 6],
            ..Default::default()
        };
        v.win.x = i as f32;
        v.win.attr = [9.0; MAX_ATTRS];
        v
    }

    #[test]
    fn a_shaded_buffer_grows_zeroed_keeps_its_vertices_and_lines_them_up() {
        let mut b = ShadedBuffer::default();
        assert!(b.is_empty());
        b.truncate(3);
        assert!(b.is_empty());
        for n in [5, 6, 200, 1000] {
            let keep = b.len();
            b.grow(n);
            // At least `n`, and at least twice what it held.
            assert_eq!(b.len(), n.max(2 * keep));
            assert_eq!(b.as_ptr() as usize % 64, 0, "vertex 0 on a line boundary");
            for (i, v) in b.iter().enumerate() {
                let want = if i < keep {
                    numbered(i)
                } else {
                    ShadedVertex::default()
                };
                assert_eq!(
                    bytemuck::bytes_of(v),
                    bytemuck::bytes_of(&want),
                    "vertex {i}"
                );
            }
            for (i, v) in b.iter_mut().enumerate() {
                *v = numbered(i);
            }
        }
        // Never shrinks; truncate keeps the first vertices.
        b.grow(10);
        assert_eq!(b.len(), 1000);
        b.truncate(10);
        assert_eq!(b.len(), 10);
        assert_eq!(b[9].clip[0], 9.0);
    }

    /// This thread's minor page faults so far (Linux).
    #[cfg(target_os = "linux")]
    fn minor_faults() -> u64 {
        let stat = std::fs::read_to_string("/proc/thread-self/stat").unwrap();
        // Field 10, counted after the command's closing parenthesis (field 2).
        let after = &stat[stat.rfind(')').unwrap() + 2..];
        after.split(' ').nth(7).unwrap().parse().unwrap()
    }

    /// The point of `ShadedBuffer`: growing it touches none of the new memory, so a
    /// short program faults in only the pages its shading writes. (64 MiB is past
    /// glibc's largest mmap threshold, so it comes straight from the system.)
    #[cfg(target_os = "linux")]
    #[test]
    fn growing_a_shaded_buffer_touches_none_of_it() {
        let n = (64 << 20) / std::mem::size_of::<ShadedVertex>();
        let before = minor_faults();
        let mut b = ShadedBuffer::default();
        b.grow(n);
        let grown = minor_faults() - before;
        b[n / 2] = numbered(1);
        assert_eq!(b[n / 2].clip[0], 1.0);
        // Written entry by entry, the 16384 pages would each fault.
        assert!(grown < 64, "{grown} page faults growing a 64 MiB buffer");
    }

    #[test]
    fn put_clamps_each_channel_and_makes_nan_zero() {
        let mut attr = [9.0; MAX_ATTRS];
        put(
            &mut attr,
            slots::BACK,
            DVec4::new(f64::NAN, -f64::INFINITY, 2.5, 0.25),
        );
        assert_eq!(attr[slots::BACK..slots::BACK + 4], [0.0, 0.0, 1.0, 0.25]);
        put(
            &mut attr,
            slots::FRONT,
            DVec4::new(f64::INFINITY, -0.5, 1.0, -f64::NAN),
        );
        assert_eq!(attr[..4], [1.0, 0.0, 1.0, 0.0]);
        // The slots after are left as they were.
        assert_eq!(
            attr[slots::FRONT_SECONDARY..],
            [9.0; MAX_ATTRS - slots::FRONT_SECONDARY]
        );
    }

    #[test]
    fn clip_mask_names_each_plane() {
        assert_eq!(clip_mask(&[0.0, 0.0, 0.0, 1.0]), 0);
        assert_eq!(clip_mask(&[2.0, 0.0, 0.0, 1.0]), 1);
        assert_eq!(clip_mask(&[-2.0, 0.0, 0.0, 1.0]), 2);
        assert_eq!(clip_mask(&[0.0, 2.0, 0.0, 1.0]), 4);
        assert_eq!(clip_mask(&[0.0, -2.0, 0.0, 1.0]), 8);
        assert_eq!(clip_mask(&[0.0, 0.0, -2.0, 1.0]), 16);
        assert_eq!(clip_mask(&[0.0, 0.0, 2.0, 1.0]), 32);
        // On the boundary is inside.
        assert_eq!(clip_mask(&[1.0, -1.0, 1.0, 1.0]), 0);
        // Behind the eye (w < 0) the point at the origin is outside every plane pair.
        assert_eq!(clip_mask(&[0.0, 0.0, 0.0, -1.0]), 63);
    }

    #[test]
    fn clip_mask_is_the_six_compares() {
        // Mesa's form of the test, one compare a plane, with sums where it has them.
        let plain = |[x, y, z, w]: [f32; 4]| {
            (x > w) as u16
                | ((0.0 > x + w) as u16) << 1
                | ((y > w) as u16) << 2
                | ((0.0 > y + w) as u16) << 3
                | ((0.0 > z + w) as u16) << 4
                | ((z > w) as u16) << 5
        };
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            1e-45,
        ];
        for &a in &specials {
            for &b in &specials {
                for c in [[a, b, a, b], [b, a, b, a], [a, a, b, b], [-a, b, a, b]] {
                    assert_eq!(clip_mask(&c), plain(c), "{c:?}");
                }
            }
        }
        let mut r = crate::pipeline::TestRng(0x2545_f491_4f6c_dd1d);
        for _ in 0..200_000 {
            // Random bits, and nearby values (where x + w rounds to zero or not).
            let bits = r.next();
            let w = f32::from_bits(bits as u32);
            let near = |d: u64| f32::from_bits((w.to_bits() as u64 ^ (d & 0xff)) as u32 ^ 1 << 31);
            let c = [
                near(bits >> 32),
                f32::from_bits((bits >> 32) as u32),
                near(bits >> 40),
                w,
            ];
            assert_eq!(clip_mask(&c), plain(c), "{c:?}");
        }
    }

    #[test]
    fn transform_point_applies_columns() {
        let m = Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(
            transform_point(&m, Vec4::new(1.0, 1.0, 1.0, 1.0)),
            [2.0, 3.0, 4.0, 1.0]
        );
    }

    #[test]
    fn normals_follow_the_inverse_transpose() {
        // A scale of 2 in x: a normal (1, 1, 0) becomes (1/2, 1, 0) before normalizing.
        let mut l = LightingState::default();
        let mv = Mat4::from_scale(glam::Vec3::new(2.0, 1.0, 1.0));
        let vl = VertexLighting::new(&l, &mv);
        let n = vl.eye_normal(glam::Vec3A::new(1.0, 1.0, 0.0));
        assert!((n - DVec3::new(0.5, 1.0, 0.0)).length() < 1e-12);
        l.normalize = true;
        let vl = VertexLighting::new(&l, &mv);
        assert!((vl.eye_normal(glam::Vec3A::Z).length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn rescale_normal_undoes_a_uniform_scale() {
        let l = LightingState {
            rescale_normal: true,
            ..LightingState::default()
        };
        let vl = VertexLighting::new(&l, &Mat4::from_scale(glam::Vec3::splat(2.0)));
        let n = vl.eye_normal(glam::Vec3A::Z);
        assert!((n - DVec3::Z).length() < 1e-12);
    }

    #[test]
    fn a_kept_vertex_cache_finds_only_this_runs_vertices() {
        let v = |x: f32| BatchVertex {
            position: Vec4::new(x, 2.0, 3.0, 1.0),
            color: Vec4::ONE,
            normal: glam::Vec3A::Z,
        };
        let (a, b) = (v(1.0), v(-1.0));
        let mut cache = VertexCache::default();
        // Looked up and put with their keys as the cache makes them now.
        let get = |c: &VertexCache, v: &BatchVertex| c.get(&c.key(v));
        let put = |c: &mut VertexCache, v: &BatchVertex, at| c.put(c.key(v), at, 0b10);
        cache.start(false, false, true);
        assert_eq!(get(&cache, &a), None);
        put(&mut cache, &a, 7);
        assert_eq!(get(&cache, &a), Some((7, 0b10)));
        assert_eq!(get(&cache, &b), None);
        // A material change, a new run, and the stamp's wrap each forget what was kept.
        cache.clear();
        assert_eq!(get(&cache, &a), None);
        put(&mut cache, &a, 8);
        cache.start(false, false, true);
        assert_eq!(get(&cache, &a), None);
        cache.stamp = u16::MAX;
        put(&mut cache, &b, 9);
        assert_eq!(get(&cache, &b), Some((9, 0b10)));
        cache.clear();
        assert_eq!((cache.stamp, get(&cache, &b)), (1, None));
        // (Stamp 1 again, after the wrap: an entry put under it before is not found.)
        put(&mut cache, &a, 3);
        for _ in 0..u16::MAX {
            cache.clear();
        }
        assert_eq!((cache.stamp, get(&cache, &a)), (1, None));
        // -0.0 and 0.0 are different vertices to the cache (it compares bits).
        put(&mut cache, &v(0.0), 1);
        assert_eq!(get(&cache, &v(-0.0)), None);
        assert_eq!(get(&cache, &v(0.0)), Some((1, 0b10)));
        // A kept cache whose keys left the colour out is not kept for a run whose keys
        // hold it (a later run of a batch whose colour began to vary): a vertex that
        // differs only in its colour is another vertex then. Nor is a cache kept through
        // an indexed draw's run, which turns it off.
        cache.start(false, false, false);
        put(&mut cache, &a, 4);
        let red = BatchVertex {
            color: Vec4::new(1.0, 0.0, 0.0, 1.0),
            ..a
        };
        assert_eq!(get(&cache, &red), Some((4, 0b10)));
        cache.start(false, true, true);
        assert_eq!(get(&cache, &red), None);
        put(&mut cache, &a, 5);
        cache.start(false, true, true);
        assert_eq!(get(&cache, &a), Some((5, 0b10)));
        cache.start(true, true, true);
        assert_eq!(get(&cache, &a), None);
        cache.start(false, true, true);
        assert_eq!(get(&cache, &a), None);
    }

    #[test]
    fn a_vertex_cache_entry_whose_key_was_overwritten_is_lost() {
        // Two vertices of different table slots, put at indices KEY_RING apart: the
        // second's key takes the first's place in the ring, so the first is no longer
        // found (its entry is still in the table, and must not be taken for its own).
        let v = |x: f32| BatchVertex {
            position: Vec4::new(x, 0.5, -2.0, 1.0),
            color: Vec4::ONE,
            normal: glam::Vec3A::Y,
        };
        let mut cache = VertexCache::default();
        cache.start(false, false, false);
        let slot = |c: &VertexCache, v: &BatchVertex| c.slot(&c.key(v));
        let a = v(1.0);
        let b = (2..100)
            .map(|k| v(k as f32))
            .find(|b| slot(&cache, b) != slot(&cache, &a))
            .expect("a vertex of another slot");
        cache.put(cache.key(&a), 5, 1);
        cache.put(cache.key(&b), 5 + KEY_RING, 2);
        assert_eq!(cache.get(&cache.key(&a)), None);
        assert_eq!(cache.get(&cache.key(&b)), Some((5 + KEY_RING, 2)));
        // Put again, the first is found again, and the second is lost in its turn.
        cache.put(cache.key(&a), 5, 1);
        assert_eq!(cache.get(&cache.key(&a)), Some((5, 1)));
        assert_eq!(cache.get(&cache.key(&b)), None);
    }

    #[test]
    fn every_vertex_cache_hit_is_the_last_put_of_its_key() {
        // Random puts, lookups, clears and starts (kept or not, with and without the
        // colour), against a model: the last put of each key since the stamp last
        // changed. Indices are random, or near multiples of KEY_RING and of half of it,
        // so that keys overwrite one another in the ring; and the 80 vertices share 16
        // of the table's slots, with their colour and without it, so that later puts
        // replace entries in the table as well. Every hit must be the model's (a wrong
        // ring index, a key left unchecked or a stamp not compared each give wrong hits
        // here), and a key must be found right after its put.
        let vertex = |p: u32, c: u32| BatchVertex {
            position: Vec4::new(p as f32, 0.5, -2.0, 1.0),
            color: Vec4::new(c as f32, 1.0, 1.0, 1.0),
            normal: glam::Vec3A::Y,
        };
        let mut probe = VertexCache::default();
        let mut slot = |colors: bool, v: &BatchVertex| {
            probe.start(false, false, colors);
            probe
                .slot(&probe.key(v))
                .map_or(usize::MAX, |(slot, _)| slot)
        };
        // 40 positions whose keys without the colour lie in slots 0-15, each with two
        // colours whose keys with it do.
        let positions: Vec<u32> = (0..)
            .filter(|&p| slot(false, &vertex(p, 0)) < 16)
            .take(40)
            .collect();
        let vertices: Vec<BatchVertex> = positions
            .iter()
            .flat_map(|&p| {
                let mut colours = (0..).filter(|&c| slot(true, &vertex(p, c)) < 16);
                [colours.next(), colours.next()].map(|c| vertex(p, c.unwrap_or(0)))
            })
            .collect();
        assert_eq!(vertices.len(), 80);
        let v = |x: u64| vertices[x as usize % 80];
        let mut r = crate::pipeline::TestRng(0xBEEF);
        let mut cache = VertexCache::default();
        cache.start(false, false, true);
        let mut model = std::collections::HashMap::new();
        let (mut wrong, mut hits, mut lost) = (0, 0, 0);
        for step in 0..400_000u32 {
            let stamp = cache.stamp;
            let key = cache.key(&v(r.below(80)));
            match r.below(1000) {
                0..=2 => cache.clear(),
                3..=9 => {
                    cache.start(false, r.below(2) == 0, r.below(3) != 0);
                }
                // Through the stamp's wrap now and then.
                10 => (0..r.below(20_000)).for_each(|_| cache.clear()),
                11..=400 => {
                    let at = match r.below(3) {
                        0 => r.below(1 << 20) as usize,
                        1 => r.below(6) as usize * KEY_RING + r.below(4) as usize,
                        _ => r.below(6) as usize * (KEY_RING / 2) + r.below(4) as usize,
                    };
                    let mask = step as u16;
                    cache.put(key, at, mask);
                    model.insert(key, (at, mask));
                    // The key just put is found (its tag is the one a lookup compares).
                    if cache.get(&key) != Some((at, mask)) {
                        lost += 1;
                    }
                }
                _ => {
                    if let Some(hit) = cache.get(&key) {
                        hits += 1;
                        if model.get(&key) != Some(&hit) {
                            wrong += 1;
                        }
                    }
                }
            }
            if cache.stamp != stamp {
                model.clear();
            }
        }
        assert!(hits > 10_000, "only {hits} hits");
        assert_eq!(wrong, 0, "wrong hits, of {hits}");
        assert_eq!(lost, 0, "keys not found right after their put");
    }

    /// A vertex sent again after a glMaterial call between glBegin and glEnd is lit
    /// again, with the new material: the shading's hits stop at the change. A row of
    /// lit quads, each with its own diffuse colour and sharing its left edge's vertices,
    /// bit for bit, with the quad before (changes at vertices 6, 12, 18, ..., inside a
    /// step over hits), draws the pixels of the same quads drawn one batch each.
    #[test]
    fn a_material_change_ends_the_hits_of_repeated_vertices() {
        use crate::consts::*;
        use crate::context::{Context, ContextConfig};
        let draw = |one_batch: bool| {
            let mut c = Context::new(ContextConfig::default());
            c.bind_framebuffer(96, 32).unwrap();
            c.matrix_mode(GL_PROJECTION);
            c.ortho(0.0, 12.0, 0.0, 4.0, -1.0, 1.0);
            c.set_enabled(GL_LIGHTING, true);
            c.set_enabled(GL_LIGHT0, true);
            c.light(GL_LIGHT0, GL_POSITION, &[0.2, 0.3, 1.0, 0.0]);
            let diffuse = |q: usize| {
                let t = q as f32 / 11.0;
                [t, 1.0 - t, 0.5 + 0.4 * (3.0 * t).sin(), 1.0]
            };
            let quad = |c: &mut Context, q: usize| {
                let (x0, x1) = (q as f32, q as f32 + 1.0);
                let corners = [(x0, 0.5), (x1, 0.5), (x1, 3.5), (x0, 3.5)];
                // (Ending on a corner sent before, so that the hits would run on into
                // the next quad's first corner, this one's second.)
                for k in [0, 1, 2, 2, 3, 0] {
                    let (x, y) = corners[k];
                    // (A function of the position: a corner shared with the quad before
                    // is the same vertex.)
                    c.normal((0.7 * x).sin() * 0.5, 0.1 * y, 1.0);
                    c.vertex(x, y, 0.0, 1.0);
                }
            };
            if one_batch {
                c.begin(GL_TRIANGLES);
                for q in 0..12 {
                    c.material(GL_FRONT, GL_DIFFUSE, &diffuse(q));
                    quad(&mut c, q);
                }
                c.end();
            } else {
                for q in 0..12 {
                    c.material(GL_FRONT, GL_DIFFUSE, &diffuse(q));
                    c.begin(GL_TRIANGLES);
                    quad(&mut c, q);
                    c.end();
                    c.finish();
                }
            }
            c.finish();
            c.framebuffer().color().to_vec()
        };
        let (batched, apart) = (draw(true), draw(false));
        let lit = apart.iter().filter(|p| **p != apart[0]).count();
        assert!(lit > 2000, "only {lit} pixels drawn");
        assert!(
            batched == apart,
            "a vertex after a material change was taken as a hit"
        );
    }

    /// The cache's keys leave the colour out only where it changes no result: lit
    /// without glColorMaterial, or with every vertex of one colour. Vertices that differ
    /// only in colour, each sent twice, shaded through the cache and each in its own
    /// slot (cache off), must agree everywhere; where the colour counts each is shaded
    /// once per colour, where it does not once per position.
    #[test]
    fn keys_leave_the_colour_out_only_where_it_changes_nothing() {
        use crate::state::State;
        let fb = crate::framebuffer::Framebuffer::new(32, 32, 24).unwrap();
        let colour = |k: usize| Vec4::new(0.1 * k as f32, 0.9 - 0.1 * k as f32, 0.5, 1.0);
        // 40 positions, each with colours 0..4 (or one), each vertex sent twice in a row
        // (so that what the cache finds never depends on what its table overwrote).
        let vertex = |i: usize, colours: bool| BatchVertex {
            position: Vec4::new(0.04 * (i / 4) as f32 - 0.8, 0.1, 0.3, 1.0),
            color: colour(if colours { i % 4 } else { 2 }),
            normal: glam::Vec3A::new(0.2, 0.3, 0.9).normalize(),
        };
        // (Lighting, glColorMaterial, colours per vertex, one_color, positions shaded
        // once each rather than once per colour. The last case breaks `one_color`'s
        // promise on purpose, to see that the keys then leave the colour out.)
        let cases = [
            (false, false, true, false, false),
            (false, false, false, true, true),
            (true, false, true, false, true),
            (true, true, true, false, false),
            (true, true, false, true, true),
            (false, false, true, true, true),
        ];
        for (case, &(lit, cm, colours, one_color, by_position)) in cases.iter().enumerate() {
            let mut state = State::default();
            state.transform.viewport.width = 32;
            state.transform.viewport.height = 32;
            let l = &mut state.lighting;
            l.enabled = lit;
            l.light_enabled[0] = true;
            l.color_material_enabled = cm;
            let ds = DrawState::new(&state, &fb);
            let vertices: Vec<BatchVertex> = (0..320).map(|i| vertex(i / 2, colours)).collect();
            let run = |distinct: bool| ShadeRun {
                vertices: &vertices,
                first: 0,
                base: 0,
                materials_at_start: None,
                changes: &[],
                distinct,
                keep_cache: false,
                one_color,
            };
            let (cached, _, map, _) = shade_portable(&ds, &run(false));
            let (single, ..) = shade_portable(&ds, &run(true));
            let promise_kept = !(one_color && colours);
            for (i, &at) in map.iter().enumerate().filter(|_| promise_kept) {
                let got = vertex_bits(&cached[at as usize]);
                assert!(got == vertex_bits(&single[i]), "case {case}, vertex {i}");
            }
            let want = if by_position { 40 } else { 160 };
            assert_eq!(cached.len(), want, "case {case}: vertices shaded");
        }
    }

    /// `take_hits` stops at the first vertex not cached and gives back its key, slot and
    /// tag, which `put_miss` caches it by.
    #[test]
    fn take_hits_stops_at_the_first_vertex_not_cached() {
        let v = |x: f32| BatchVertex {
            position: Vec4::new(x, 2.0, 3.0, 1.0),
            color: Vec4::ONE,
            normal: glam::Vec3A::Z,
        };
        let mut cache = VertexCache::default();
        cache.start(false, false, true);
        cache.put(cache.key(&v(1.0)), 7, 0b10);
        cache.put(cache.key(&v(2.0)), 8, 0b01);
        let vertices = [v(1.0), v(2.0), v(1.0), v(3.0), v(2.0)];
        let (mut map, mut masks) = ([0; 5], [0; 5]);
        let (found, miss) = cache.take_hits::<true>(&vertices, &mut map, &mut masks);
        assert_eq!((map, masks), ([7, 8, 7, 0, 0], [0b10, 0b01, 0b10, 0, 0]));
        let key = cache.key(&v(3.0));
        let slot = cache.slot(&key);
        assert_eq!(found, 3);
        assert!(miss.is_some_and(|m| m.key == key && Some((m.slot, m.tag)) == slot));
        // All found: all written, and no miss; none at the start: none.
        let hits = |c: &VertexCache, v: &[BatchVertex], map: &mut [u32], masks: &mut [u16]| {
            let (found, miss) = c.take_hits::<true>(v, map, masks);
            (found, miss.is_some())
        };
        assert_eq!(
            hits(&cache, &vertices[..3], &mut map, &mut masks),
            (3, false)
        );
        assert_eq!(
            hits(&cache, &vertices[3..], &mut map, &mut masks),
            (0, true)
        );
        // The miss put: found, at its index.
        cache.put_miss(miss, 9, 0b100);
        assert_eq!(cache.get(&key), Some((9, 0b100)));
        assert_eq!(hits(&cache, &vertices, &mut map, &mut masks), (5, false));
        assert_eq!((map[3], masks[3]), (9, 0b100));
        // With the cache off (an indexed draw's distinct vertices), nothing is found, and
        // no miss is given back (there is nothing to put it into).
        cache.start(true, false, true);
        assert_eq!(hits(&cache, &vertices, &mut map, &mut masks), (0, false));
    }

    /// The lit groups (`LitGroup`, taken with a batch's material terms) shade each vertex
    /// as the one-vertex path does (`light_front_back`, `put`, `finish`), bit for bit: the
    /// same vertices shaded with glColorMaterial tracking ambient and diffuse of both
    /// sides, from a vertex colour equal to those (so the same materials), take that
    /// path. Eight lights (spots, attenuation), a local viewer or not, one side and two,
    /// both colour controls, fog on and off.
    #[test]
    fn grouped_vertices_shade_as_single_ones() {
        use crate::state::State;
        use crate::state::lighting::{
            ColorControl, ColorMaterial, Light, MaterialFace, MaterialParam,
        };
        let fb = crate::framebuffer::Framebuffer::new(64, 48, 24).unwrap();
        let mut r = crate::pipeline::TestRng(0x6A0F_5EED);
        let colour = Vec4::new(0.7, 0.45, 0.3, 0.8);
        let vertices: Vec<BatchVertex> = (0..203)
            .map(|_| {
                let n = glam::Vec3A::new(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0));
                BatchVertex {
                    position: Vec4::new(r.f(-1.5, 1.5), r.f(-1.5, 1.5), r.f(-1.5, 1.5), 1.0),
                    color: colour,
                    normal: n.normalize_or_zero(),
                }
            })
            .collect();
        for setup in 0..16 {
            let (two_side, local, separate, fog) = (
                setup & 1 != 0,
                setup & 2 != 0,
                setup & 4 != 0,
                setup & 8 != 0,
            );
            let mut state = State::default();
            state.transform.viewport.width = 64;
            state.transform.viewport.height = 48;
            *state.transform.projection.top_mut() =
                crate::matrix::frustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
            *state.transform.modelview.top_mut() =
                Mat4::from_translation(glam::Vec3::new(0.0, 0.0, -4.0))
                    * Mat4::from_rotation_x(0.4);
            state.fog.enabled = fog;
            let l = &mut state.lighting;
            l.enabled = true;
            l.model.two_side = two_side;
            l.model.local_viewer = local;
            if separate {
                l.model.color_control = ColorControl::SeparateSpecular;
            }
            for (side, m) in l.materials.iter_mut().enumerate() {
                m.ambient = colour;
                m.diffuse = colour;
                m.specular = Vec4::new(0.8, 0.7, 0.6, 1.0);
                m.shininess = if side == 0 { 30.0 } else { 7.5 };
                m.emission = Vec4::new(0.05 * side as f32, 0.02, 0.0, 1.0);
            }
            for i in 0..8 {
                let a = i as f32;
                let mut light = Light::new(i);
                light.position = if i == 0 {
                    Vec4::new(0.3, 0.5, 1.0, 0.0)
                } else {
                    Vec4::new(3.0 * a.cos(), 3.0 * a.sin(), 1.5, 1.0)
                };
                light.diffuse = Vec4::new(0.3, 0.2 + 0.05 * a, 0.4, 1.0);
                light.specular = Vec4::ONE;
                light.linear_attenuation = 0.1;
                light.quadratic_attenuation = 0.02;
                if i == 1 || i == 2 {
                    light.spot_direction = -light.position.truncate();
                    light.spot_cutoff = 30.0;
                    light.spot_exponent = 8.0;
                }
                l.lights[i] = light;
                l.light_enabled[i] = true;
            }
            let shade = |state: &State| {
                let ds = DrawState::new(state, &fb);
                let run = ShadeRun {
                    vertices: &vertices,
                    first: 0,
                    base: 0,
                    materials_at_start: None,
                    changes: &[],
                    distinct: true,
                    keep_cache: false,
                    one_color: false,
                };
                let (out, snapped, _, masks) = shade_portable(&ds, &run);
                assert_eq!(out.len(), vertices.len());
                (
                    out.iter().map(vertex_bits).collect::<Vec<_>>(),
                    snapped,
                    masks,
                )
            };
            let grouped = shade(&state);
            state.lighting.color_material_enabled = true;
            state.lighting.color_material = ColorMaterial {
                face: MaterialFace::FrontAndBack,
                mode: MaterialParam::AmbientAndDiffuse,
            };
            let single = shade(&state);
            for (i, (g, s)) in grouped.0.iter().zip(&single.0).enumerate() {
                assert!(g == s, "vertex {i}, setup {setup}: {g:?} against {s:?}");
            }
            assert!(
                grouped.1 == single.1 && grouped.2 == single.2,
                "setup {setup}"
            );
            // (Lit at all, and with two sides a back colour of its own: not all zero.)
            let back = |b: &Vec<u32>| b[4 + slots::BACK..4 + slots::BACK + 3].to_vec();
            assert_eq!(
                grouped.0.iter().any(|b| back(b) != [0; 3]),
                two_side,
                "setup {setup}"
            );
            // (Most inside the view volume, so that their window positions and snapping
            // are compared: clip mask, the last word, 0.)
            let inside = grouped.0.iter().filter(|b| b.last() == Some(&0)).count();
            assert!(inside > 100, "{inside} vertices inside, setup {setup}");
        }
    }

    /// The vertex stage's copies compiled for AVX2 and for AVX-512 (each the CPU can
    /// run: `ffi::shade_kernels`) shade as the portable one does, bit for bit: random
    /// vertices inside the view volume and around it, a third of them repeated (the
    /// cache), unlit, lit by one directional light, and by eight lights (positional with
    /// attenuation, two spotlights, a local viewer, two-sided), lit with glMaterial
    /// changes through the run, which starts past the batch's first vertex; and the
    /// cache changes no vertex's shading (the same with it off).
    #[test]
    fn shade_kernels_shade_as_the_portable_stage() {
        use crate::state::State;
        use crate::state::lighting::{Light, MaterialFace, MaterialParam};
        crate::ffi::use_cpu_features();
        let kernels = crate::ffi::shade_kernels();
        let fb = crate::framebuffer::Framebuffer::new(64, 48, 24).unwrap();
        let mut r = crate::pipeline::TestRng(0x5AAD_E0FF);
        let mut compared = 0;
        for setup in 0..3 {
            let mut state = State::default();
            state.transform.viewport.width = 64;
            state.transform.viewport.height = 48;
            *state.transform.projection.top_mut() =
                crate::matrix::frustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
            *state.transform.modelview.top_mut() =
                Mat4::from_translation(glam::Vec3::new(0.0, 0.0, -4.0))
                    * Mat4::from_rotation_x(0.4);
            let l = &mut state.lighting;
            if setup > 0 {
                l.enabled = true;
                l.light_enabled[0] = true;
                l.lights[0].position = Vec4::new(0.3, 0.5, 1.0, 0.0);
                for m in &mut l.materials {
                    m.specular = Vec4::new(0.8, 0.8, 0.8, 1.0);
                    m.shininess = 30.0;
                }
            }
            if setup == 2 {
                l.model.local_viewer = true;
                l.model.two_side = true;
                l.materials[1].diffuse = Vec4::new(0.2, 0.3, 0.9, 1.0);
                for i in 1..8 {
                    let a = i as f32;
                    let mut light = Light::new(i);
                    light.position = Vec4::new(3.0 * a.cos(), 3.0 * a.sin(), 1.5, 1.0);
                    light.diffuse = Vec4::new(0.3, 0.2 + 0.05 * a, 0.4, 1.0);
                    light.specular = Vec4::ONE;
                    light.linear_attenuation = 0.1;
                    light.quadratic_attenuation = 0.02;
                    if i <= 2 {
                        light.spot_direction = -light.position.truncate();
                        light.spot_cutoff = 30.0;
                        light.spot_exponent = 8.0;
                    }
                    l.lights[i] = light;
                    l.light_enabled[i] = true;
                }
            }
            let ds = DrawState::new(&state, &fb);
            let mut vertices: Vec<BatchVertex> = Vec::new();
            for i in 0..3000 {
                if i % 3 == 2 {
                    // Any earlier vertex, or one of the last eight (found again across a
                    // material change just made, where that must not hit).
                    let back = match i % 2 {
                        0 => r.below(i as u64) as usize,
                        _ => i - 1 - r.below(i.min(8) as u64) as usize,
                    };
                    let again = vertices[back];
                    vertices.push(again);
                    continue;
                }
                let n = glam::Vec3A::new(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0));
                vertices.push(BatchVertex {
                    position: Vec4::new(r.f(-1.5, 1.5), r.f(-1.5, 1.5), r.f(-1.5, 1.5), 1.0),
                    color: Vec4::new(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0),
                    normal: n.normalize_or_zero(),
                });
            }
            // Lit, glMaterial calls within the batch, at vertices inside blocks and on
            // their bounds, some with a repeated vertex on either side: the run is the
            // batch's from vertex FIRST on, so the changes are numbered from there.
            const FIRST: usize = 100;
            let changes: Vec<MaterialChange> = if setup == 0 {
                Vec::new()
            } else {
                // (The last, k = 40, past the run's end: a later run's.)
                (0..41)
                    .map(|k| MaterialChange {
                        vertex: FIRST + 7 + 71 * k + (k % 3) * 3 + (k / 40) * 200,
                        face: if k % 2 == 0 {
                            MaterialFace::Front
                        } else {
                            MaterialFace::FrontAndBack
                        },
                        param: MaterialParam::Diffuse,
                        value: Vec4::new(0.2 + 0.02 * k as f32, 0.9 - 0.02 * k as f32, 0.5, 1.0),
                    })
                    .collect()
            };
            let run_with = |distinct: bool| ShadeRun {
                vertices: &vertices,
                first: FIRST,
                base: 0,
                materials_at_start: None,
                changes: &changes,
                distinct,
                keep_cache: false,
                one_color: false,
            };
            let run = run_with(false);
            let shade = |kernel: Option<ShadeRunFn>| {
                let n = vertices.len();
                let mut out = vec![ShadedVertex::default(); n];
                let mut snapped = vec![NOT_SNAPPED; n];
                let (mut map, mut masks) = (vec![0u32; n], vec![0u16; n]);
                let mut cache = VertexCache::default();
                let (o, s) = (&mut out[..], &mut snapped[..]);
                let written = match kernel {
                    Some(k) => k(&ds, &run, (o, s), &mut map, &mut masks, &mut cache),
                    None => shade_run_with::<Emulated>(
                        &ds, &run, o, s, &mut map, &mut masks, &mut cache,
                    ),
                };
                let shaded: Vec<Vec<u32>> = out[..written].iter().map(vertex_bits).collect();
                (shaded, snapped[..written].to_vec(), map, masks)
            };
            let portable = shade(None);
            assert!(portable.0.len() < 2700, "the repeats were shaded again");
            // The cache changes no vertex: shaded with it off (every vertex in its own
            // slot, lit with the materials at its index), each is the same.
            {
                let (out, ..) = shade_portable(&ds, &run_with(true));
                assert_eq!(out.len(), vertices.len());
                for (i, (v, &at)) in out.iter().zip(&portable.2).enumerate() {
                    let cached = &portable.0[at as usize];
                    assert!(*cached == vertex_bits(v), "vertex {i}, setup {setup}");
                }
            }
            // (Most inside the view volume: clip mask, the last word, 0.)
            let inside = portable.0.iter().filter(|b| b.last() == Some(&0)).count();
            assert!(inside > 1000, "{inside} vertices inside");
            for (name, kernel) in &kernels {
                assert!(shade(Some(*kernel)) == portable, "{name}, setup {setup}");
                compared += 1;
            }
        }
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            assert!(compared >= 3, "{compared} kernels compared");
        }
        let _ = compared;
    }
}
