//! Per-fragment operations (GL 1.5 chapter 4): the scissor (as a rectangle the rasterizer
//! never leaves), the depth test, and the colour write with its mask.
//!
//! Conversions follow Mesa llvmpipe: a colour becomes 8 bits by clamping to [0, 1] and
//! rounding c·255 to nearest-even in float; a window z becomes a depth value by rounding
//! z·(2^bits − 1) to nearest-even in float.

use crate::enums::DepthFunc;
use crate::framebuffer::{Framebuffer, PixelRect};
use crate::state::State;
use crate::types::GLenum;

/// The fragment operations a batch is drawn with.
#[derive(Clone, Copy, Debug)]
pub struct FragmentState {
    /// The pixels that may be written: the framebuffer, cut by the scissor box.
    pub clip_rect: PixelRect,
    /// The depth comparison, or None when the test is off or there is no depth buffer
    /// (GL 1.5 §4.1.5: then the test always passes and depth is not written).
    pub depth_func: Option<DepthFunc>,
    /// GL_DEPTH_WRITEMASK.
    pub depth_write: bool,
    /// The largest depth value, 2^bits − 1, as a float.
    pub depth_max: f32,
    /// GL_COLOR_WRITEMASK.
    pub color_mask: [bool; 4],
    /// GL_POLYGON_STIPPLE: the pattern's rows for storage rows y ≡ 0..32 (mod 32), bit 31
    /// for column x ≡ 0 (mod 32). Only polygons test it.
    pub polygon_stipple: Option<[u32; 32]>,
    /// GL_BLEND: how fragments combine with the colour buffer.
    pub blend: Option<super::blend::Blend>,
    /// GL_STENCIL_TEST, when enabled and there is a stencil buffer.
    pub stencil: Option<Stencil>,
    /// GL_ALPHA_TEST: the comparison and the reference value in 8 bits.
    pub alpha_test: Option<(DepthFunc, u8)>,
    /// GL_FOG.
    pub fog: Option<Fog>,
}

/// Fog as Mesa's fixed-function fragment program computes it per fragment from the
/// interpolated eye-space z (`STATE_FOG_PARAMS_OPTIMIZED`): GL_LINEAR
/// f = clamp(|z|·(−1/(end − start)) + end/(end − start)), GL_EXP f = 2^−(|z|·d/ln 2),
/// GL_EXP2 f = 2^−((z·d/√ln 2)²), then colour = fog + f·(colour − fog) for red, green
/// and blue. (llvmpipe's 2^x is a polynomial; litgl's is the exact one, which may round
/// a colour one level apart.)
#[derive(Clone, Copy, Debug)]
pub struct Fog {
    mode: GLenum,
    params: [f32; 4],
    color: [f32; 3],
}

impl Fog {
    fn new(f: &crate::state::FogState) -> Fog {
        let scale = if f.end == f.start {
            1.0
        } else {
            -1.0 / (f.end - f.start)
        };
        Fog {
            mode: f.mode,
            params: [
                scale,
                f.end * -scale,
                f.density * std::f32::consts::LOG2_E,
                f.density * (1.0 / std::f32::consts::LN_2.sqrt()),
            ],
            color: [f.color.x, f.color.y, f.color.z],
        }
    }

    /// The colour `c` of a fragment at eye-space depth `z`, fogged.
    #[inline]
    pub fn apply(&self, c: [f32; 4], z: f32) -> [f32; 4] {
        use crate::consts::*;
        let p = &self.params;
        let f = match self.mode {
            GL_LINEAR => super::fma(z.abs(), p[0], p[1]),
            GL_EXP => (-(z.abs() * p[2])).exp2(),
            _ => {
                let t = z * p[3];
                (-(t * t)).exp2()
            }
        };
        let f = if f > 0.0 { f.min(1.0) } else { 0.0 };
        let mut out = c;
        for k in 0..3 {
            out[k] = super::fma(f, c[k] - self.color[k], self.color[k]);
        }
        out
    }
}

/// The stencil test of a batch (GL 1.5 §4.1.5), on an 8-bit stencil buffer.
#[derive(Clone, Copy, Debug)]
pub struct Stencil {
    func: DepthFunc,
    /// The reference value clamped to [0, 255], masked with the value mask.
    reference: u8,
    /// The clamped reference, which GL_REPLACE writes.
    replace: u8,
    value_mask: u8,
    write_mask: u8,
    /// The operations on stencil fail, depth fail and depth pass.
    ops: [GLenum; 3],
}

impl Stencil {
    fn new(s: &crate::state::StencilState) -> Stencil {
        let reference = s.reference.clamp(0, 255) as u8;
        Stencil {
            func: s.func,
            reference: reference & s.value_mask as u8,
            replace: reference,
            value_mask: s.value_mask as u8,
            write_mask: s.write_mask as u8,
            ops: s.ops,
        }
    }

    /// The stencil value after operation `k` (0: stencil fail, 1: depth fail, 2: pass).
    #[inline]
    fn update(&self, value: u8, k: usize) -> u8 {
        use crate::consts::*;
        let new = match self.ops[k] {
            GL_ZERO => 0,
            GL_REPLACE => self.replace,
            GL_INCR => value.saturating_add(1),
            GL_DECR => value.saturating_sub(1),
            GL_INVERT => !value,
            GL_INCR_WRAP => value.wrapping_add(1),
            GL_DECR_WRAP => value.wrapping_sub(1),
            _ => value,
        };
        (value & !self.write_mask) | (new & self.write_mask)
    }
}

impl FragmentState {
    /// The alpha test of a fragment whose alpha (before conversion to 8 bits) is `a`.
    /// Following Mesa (measured): llvmpipe tests the alpha after its conversion to the
    /// colour buffer's 8 bits, against the reference converted the same way.
    #[inline]
    pub fn alpha_passes(&self, a: f32) -> bool {
        match self.alpha_test {
            None => true,
            Some((func, r)) => {
                let a = unorm8(a);
                match func {
                    DepthFunc::Never => false,
                    DepthFunc::Less => a < r,
                    DepthFunc::Equal => a == r,
                    DepthFunc::Lequal => a <= r,
                    DepthFunc::Greater => a > r,
                    DepthFunc::Notequal => a != r,
                    DepthFunc::Gequal => a >= r,
                    DepthFunc::Always => true,
                }
            }
        }
    }

    /// The depth comparison when a fragment that passes the (ungated) depth test simply
    /// takes its colour and 24-bit depth, and one that fails changes nothing: no
    /// stencil, blending, stipple, alpha test or colour mask, depth written. What a span
    /// loop for it (`RowMut::plain`) need not ask per fragment.
    pub fn plain_depth(&self) -> Option<DepthFunc> {
        let plain = self.plain_writes()
            && self.alpha_test.is_none()
            && self.depth_write
            && self.depth_max == PLAIN_DEPTH_MAX;
        self.depth_func.filter(|_| plain)
    }

    /// Whether a polygon's fragment that passes the depth test is written as it is: no
    /// stencil, blending, polygon stipple or colour mask.
    pub fn plain_writes(&self) -> bool {
        self.stencil.is_none()
            && self.blend.is_none()
            && self.polygon_stipple.is_none()
            && self.color_mask == [true; 4]
    }

    /// Reads the fragment state from `state` for drawing into `fb`.
    pub fn new(state: &State, fb: &Framebuffer) -> FragmentState {
        let has_depth = fb.depth_bits() > 0;
        FragmentState {
            clip_rect: super::clip_rect(state, fb),
            depth_func: (state.depth.test && has_depth).then_some(state.depth.func),
            depth_write: state.depth.write_mask,
            depth_max: fb.depth_max() as f32,
            color_mask: state.color.color_mask,
            blend: blend_state(state),
            fog: state.fog.enabled.then(|| Fog::new(&state.fog)),
            alpha_test: state
                .color
                .alpha_test
                .then(|| (state.color.alpha_func, unorm8(state.color.alpha_ref))),
            stencil: (state.stencil.test && fb.has_stencil()).then(|| Stencil::new(&state.stencil)),
            polygon_stipple: state.raster.polygon_stipple.then(|| {
                // GL counts the pattern's rows from the bottom of the window; storage row
                // y is window row H - 1 - y (as st/mesa flips it, `st_atom_stipple.c`).
                let h = fb.height() as i64;
                std::array::from_fn(|y| {
                    state.raster.stipple[((h - 1 - y as i64).rem_euclid(32)) as usize]
                })
            }),
        }
    }
}

/// The blending of `state`, when GL_BLEND is on.
fn blend_state(state: &State) -> Option<super::blend::Blend> {
    use super::blend::{Blend, Equation, Factor};
    let c = &state.color;
    if !c.blend {
        return None;
    }
    Some(Blend {
        src: Factor::from_gl(c.blend_func[0])?,
        dst: Factor::from_gl(c.blend_func[1])?,
        equation: Equation::from_gl(c.blend_equation)?,
        constant: unorm8x4(c.blend_color.to_array()),
    })
}

/// A colour channel in [0, 1] as 8 bits: clamp, then round to nearest-even in float
/// (Mesa llvmpipe's float-to-unorm8 conversion; NaN becomes 0).
///
/// Per pixel, so done without a conversion instruction: x = clamp(c)·255 lies in
/// [0, 255], where x + 2^23 rounds x to an integer (ties to even, the FPU's mode) and
/// holds it in the low mantissa bits, as `f32::round_ties_even` would. The clamp is written so
/// that NaN fails the comparison and becomes 0.
#[inline]
pub fn unorm8(c: f32) -> u8 {
    let x = if c > 0.0 { c.min(1.0) } else { 0.0 };
    ((x * 255.0 + 8_388_608.0).to_bits() & 0xff) as u8
}

/// An RGBA colour as 8-bit channels: `unorm8` of each, the four at once (once per
/// written fragment).
#[inline(always)]
pub fn unorm8x4(c: [f32; 4]) -> [u8; 4] {
    let c = glam::Vec4::from_array(c);
    // As unorm8: a channel not above 0 (NaN included) is 0.
    let x = glam::Vec4::select(
        c.cmpgt(glam::Vec4::ZERO),
        c.min(glam::Vec4::ONE),
        glam::Vec4::ZERO,
    );
    (x * 255.0 + 8_388_608.0)
        .to_array()
        .map(|v| (v.to_bits() & 0xff) as u8)
}

/// A window z as a depth value of a buffer whose largest value is `max`, clamped to
/// [0, 1] first (NaN becomes 0). 24 bits: z·(2^24 − 1) rounded to nearest-even in float;
/// 16 bits: llvmpipe's conversion, z·(1 − 2^-16) + 128 in float, whose low 16 mantissa
/// bits are the value (round-to-nearest-even of z·65535.99...).
///
/// The 24-bit product, below 2^24 and exact in double precision, is rounded to an
/// integer, ties to even, by adding 2^52, where doubles are one apart: the float
/// product rounded to even (the same real number), without a branch, and its low bits
/// are the value. (Once per depth-tested fragment: with a float rounding and a saturating
/// conversion it was ~15% of the lecture scene's rasterizing.)
#[inline(always)]
pub fn quantize_depth(z: f32, max: f32) -> u32 {
    let z = if z > 0.0 { z.min(1.0) } else { 0.0 };
    if max > 16777216.0 {
        // 32 bits: llvmpipe scales by 2^32 in float and truncates (measured through GLX
        // windows, whose depth buffers are Z32_UNORM); 1.0 saturates.
        (z * 4294967296.0) as u32
    } else if max == 65535.0 {
        let t = z * (1.0 - 1.0 / 65536.0) + 128.0;
        t.to_bits() & 0xffff
    } else {
        ((z * max) as f64 + 4_503_599_627_370_496.0).to_bits() as u32
    }
}

/// The largest value of the 24-bit depth buffers that `FragmentState::plain_depth` takes.
pub const PLAIN_DEPTH_MAX: f32 = 16_777_215.0;

/// One row of a target's pixels.
type RowSlices<'a> = (&'a mut [[u8; 4]], &'a mut [u32], &'a mut [u8]);

/// Where fragments go: rows of the framebuffer's planes, and the operations applied on
/// the way. A target may own only some rows (each drawing thread owns bands of rows);
/// primitives are clipped to the rows it owns.
pub struct Target<'a> {
    /// Rows `first_row..first_row + rows.len()`, each when this target owns it.
    rows: Vec<Option<RowSlices<'a>>>,
    /// Which of `rows` it owns, bit i of word i / 64 for row i: what `owns_any_row`
    /// reads for every primitive (a word or two, where the rows' slices were 56 bytes
    /// each).
    owned: Vec<u64>,
    first_row: usize,
    height: i32,
    /// The framebuffer's width: every row's length in pixels.
    width: usize,
    /// Whether it owns every row of the framebuffer (`Target::new`).
    whole: bool,
    /// The fragment operations.
    pub state: FragmentState,
}

/// The rows of height `band` that thread `index` of `count` owns: bands are dealt out
/// in turn, so that any part of the framebuffer is spread over all threads.
pub fn owns_row(row: usize, band: usize, index: usize, count: usize) -> bool {
    band_owner(band_index(row, band), count) == index
}

/// The band of `band` rows that row `row` lies in (a shift for a power of two: the
/// sift asks for every pixel-sized triangle, where two divisions were a tenth of its
/// placement's time).
#[inline(always)]
pub fn band_index(row: usize, band: usize) -> usize {
    if band.is_power_of_two() {
        row >> band.trailing_zeros()
    } else {
        row / band
    }
}

/// Which of `count` threads owns band `b` (`owns_row`).
#[inline(always)]
pub fn band_owner(b: usize, count: usize) -> usize {
    if count.is_power_of_two() {
        b & (count - 1)
    } else {
        b % count
    }
}

/// The rows of `fb`'s colour, depth and stencil planes, top first (a plane the buffer
/// lacks gives empty rows).
fn plane_rows(fb: &mut Framebuffer) -> impl Iterator<Item = RowSlices<'_>> {
    let width = (fb.width() as usize).max(1);
    let (color, depth, stencil) = fb.planes_mut();
    let mut depth_rows = depth.chunks_mut(width);
    let mut stencil_rows = stencil.chunks_mut(width);
    color.chunks_mut(width).map(move |color_row| {
        let depth_row: &mut [u32] = depth_rows.next().unwrap_or_default();
        let stencil_row: &mut [u8] = stencil_rows.next().unwrap_or_default();
        (color_row, depth_row, stencil_row)
    })
}

/// Splits `fb` into `count` targets that own interleaved bands of `band` rows.
pub fn split_targets<'a>(
    fb: &'a mut Framebuffer,
    state: &FragmentState,
    count: usize,
    band: usize,
) -> Vec<Target<'a>> {
    let height = fb.height();
    let mut targets: Vec<Target<'a>> = (0..count)
        .map(|_| Target {
            rows: Vec::with_capacity(height as usize),
            owned: Vec::new(),
            first_row: 0,
            height,
            width: fb.width() as usize,
            whole: count == 1,
            state: *state,
        })
        .collect();
    if fb.width() == 0 {
        return targets;
    }
    for (row, slices) in plane_rows(fb).enumerate() {
        let owner = band_owner(band_index(row, band), count);
        let mut slices = Some(slices);
        for (t, target) in targets.iter_mut().enumerate() {
            target.push_row(if t == owner { slices.take() } else { None });
        }
    }
    targets
}

/// Splits `fb` into one target per band of `band` rows, each owning its band only and
/// with its clip rectangle cut to it, so that primitives outside are rejected at their
/// bounds. Drawing a batch band after band keeps a band's pixels in cache while every
/// primitive of the batch passes over it; each pixel still sees the primitives in order.
pub fn band_targets<'a>(
    fb: &'a mut Framebuffer,
    state: &FragmentState,
    band: usize,
) -> Vec<Target<'a>> {
    let (width, height) = (fb.width() as usize, fb.height());
    let mut targets: Vec<Target<'a>> = Vec::new();
    if fb.width() == 0 || band == 0 {
        return targets;
    }
    for (row, slices) in plane_rows(fb).enumerate() {
        if row % band == 0 {
            let mut state = *state;
            let (start, end) = (row as i32, (row + band) as i32);
            state.clip_rect.y0 = state.clip_rect.y0.max(start);
            state.clip_rect.y1 = state.clip_rect.y1.min(end);
            targets.push(Target {
                rows: Vec::with_capacity(band),
                owned: Vec::new(),
                first_row: row,
                whole: false,
                height,
                width,
                state,
            });
        }
        if let Some(t) = targets.last_mut() {
            t.push_row(Some(slices));
        }
    }
    targets
}

impl<'a> Target<'a> {
    /// A target writing every row of `fb` with `state`.
    pub fn new(fb: &'a mut Framebuffer, state: &FragmentState) -> Target<'a> {
        split_targets(fb, state, 1, 1).pop().expect("one target")
    }

    /// Whether this target owns every row of the framebuffer.
    #[inline]
    pub fn is_whole(&self) -> bool {
        self.whole
    }

    /// The framebuffer's height in pixels.
    #[inline]
    pub fn height(&self) -> i32 {
        self.height
    }

    /// The framebuffer's width in pixels.
    #[inline]
    pub fn width(&self) -> usize {
        self.width
    }

    /// The rectangle fragments may land in.
    #[inline]
    pub fn clip_rect(&self) -> PixelRect {
        self.state.clip_rect
    }

    /// Adds the next row, owned when it has slices.
    fn push_row(&mut self, slices: Option<RowSlices<'a>>) {
        let i = self.rows.len();
        if i.is_multiple_of(64) {
            self.owned.push(0);
        }
        if let (Some(_), Some(word)) = (&slices, self.owned.last_mut()) {
            *word |= 1 << (i % 64);
        }
        self.rows.push(slices);
    }

    /// Whether this target owns any of the rows `y0..=y1`: a primitive whose rows it
    /// owns none of writes nothing here, so its setup can be skipped.
    #[inline(always)]
    pub fn owns_any_row(&self, y0: i64, y1: i64) -> bool {
        let first = self.first_row as i64;
        let lo = y0.saturating_sub(first).max(0);
        let hi = y1.saturating_sub(first).min(self.rows.len() as i64 - 1);
        if lo > hi {
            // An empty or inverted range, or one outside the rows, owns nothing.
            return false;
        }
        let (lo, hi) = (lo as usize, hi as usize);
        let (low_bits, high_bits) = (u64::MAX << (lo % 64), u64::MAX >> (63 - hi % 64));
        let word = |i: usize| self.owned.get(i).copied().unwrap_or(0);
        if lo / 64 == hi / 64 {
            return word(lo / 64) & low_bits & high_bits != 0;
        }
        word(lo / 64) & low_bits != 0
            || (lo / 64 + 1..hi / 64).any(|i| word(i) != 0)
            || word(hi / 64) & high_bits != 0
    }

    /// Row `y` for writing fragments, if this target owns it.
    #[inline]
    pub fn row(&mut self, y: i64) -> Option<RowMut<'_>> {
        let state = &self.state;
        let i = usize::try_from(y).ok()?.checked_sub(self.first_row)?;
        let (color, depth, stencil) = self.rows.get_mut(i)?.as_mut()?;
        let stipple = state.polygon_stipple.map(|p| p[(y & 31) as usize]);
        Some(RowMut {
            color,
            depth,
            stencil,
            state,
            stipple,
        })
    }
}

/// One row of a target, borrowed for writing fragments into.
pub struct RowMut<'r> {
    color: &'r mut [[u8; 4]],
    depth: &'r mut [u32],
    stencil: &'r mut [u8],
    state: &'r FragmentState,
    /// This row of the polygon stipple, when it is enabled.
    stipple: Option<u32>,
}

impl<'r> RowMut<'r> {
    /// Columns `x0..=x1` of the depth and colour planes, for a span drawn under a
    /// `FragmentState::plain_depth` state (None if the row does not hold them).
    #[inline(always)]
    pub fn plain(self, x0: usize, x1: usize) -> Option<(&'r mut [u32], &'r mut [[u8; 4]])> {
        let depth = self.depth.get_mut(x0..=x1)?;
        let color = self.color.get_mut(x0..=x1)?;
        Some((depth, color))
    }

    /// The row's whole depth and colour planes, for a kernel that reads and writes
    /// columns beside its span unchanged (`triangle::smooth_plain_avx2`); as `plain`, for
    /// a `FragmentState::plain_depth` state only.
    #[inline(always)]
    pub fn plain_row(self) -> (&'r mut [u32], &'r mut [[u8; 4]]) {
        (self.depth, self.color)
    }
}

impl RowMut<'_> {
    /// The alpha test of a fragment whose unconverted alpha is `a`.
    #[inline]
    pub fn alpha_passes(&self, a: f32) -> bool {
        self.state.alpha_passes(a)
    }

    /// Whether a polygon's fragment at column `x` passes the polygon stipple.
    #[inline]
    pub fn stipple_passes(&self, x: usize) -> bool {
        self.stipple
            .is_none_or(|row| row & (0x8000_0000 >> (x & 31)) != 0)
    }

    /// The stencil test (when enabled) and the depth test at column `x` for window depth
    /// `z`: returns whether the fragment survives, and writes its depth (and stencil)
    /// when it does and the masks allow.
    // Per fragment: always inlined (the compiler kept it out of line).
    #[inline(always)]
    pub fn stencil_depth_test(&mut self, x: usize, z: f32) -> bool {
        if let Some(s) = self.state.stencil {
            return self.stencil_then_depth(x, z, &s);
        }
        let Some(func) = self.state.depth_func else {
            return true;
        };
        let q = quantize_depth(z, self.state.depth_max);
        if !func.passes(q, self.depth[x]) {
            return false;
        }
        if self.state.depth_write {
            self.depth[x] = q;
        }
        true
    }

    /// The stencil test then the depth test (GL 1.5 §4.1.5, §4.1.6), with the stencil
    /// operation their outcome selects.
    fn stencil_then_depth(&mut self, x: usize, z: f32, s: &Stencil) -> bool {
        let value = self.stencil[x];
        if !s
            .func
            .passes(s.reference as u32, (value & s.value_mask) as u32)
        {
            self.stencil[x] = s.update(value, 0);
            return false;
        }
        if let Some(func) = self.state.depth_func {
            let q = quantize_depth(z, self.state.depth_max);
            if !func.passes(q, self.depth[x]) {
                self.stencil[x] = s.update(value, 1);
                return false;
            }
            if self.state.depth_write {
                self.depth[x] = q;
            }
        }
        self.stencil[x] = s.update(value, 2);
        true
    }

    /// Writes a fragment's colour at column `x`, honouring the colour mask.
    // Per fragment: always inlined (the compiler kept it out of line).
    #[inline(always)]
    pub fn write_color(&mut self, x: usize, c: [u8; 4]) {
        let c = match &self.state.blend {
            Some(b) => b.apply(c, self.color[x]),
            None => c,
        };
        let m = self.state.color_mask;
        if m == [true; 4] {
            self.color[x] = c;
        } else {
            let px = &mut self.color[x];
            for i in 0..4 {
                if m[i] {
                    px[i] = c[i];
                }
            }
        }
    }

    /// Columns `x0..=x1` of one depth and one colour: the common case of flat or
    /// constant-colour polygons at constant depth, in a loop the compiler can vectorize.
    pub fn fill_constant(&mut self, x0: usize, x1: usize, z: f32, c: [u8; 4]) {
        if !self.state.plain_writes() {
            for x in x0..=x1 {
                if self.stipple_passes(x) && self.stencil_depth_test(x, z) {
                    self.write_color(x, c);
                }
            }
            return;
        }
        let color = &mut self.color[x0..=x1];
        let Some(func) = self.state.depth_func else {
            color.fill(c);
            return;
        };
        let q = quantize_depth(z, self.state.depth_max);
        let depth = &mut self.depth[x0..=x1];
        let write = self.state.depth_write;
        // One loop per comparison, so that each compiles to straight-line vector code.
        // Runs of 16 pixels are tested first, by counting the passing pixels in a
        // fixed-size array (a sum the compiler keeps in vector registers): none passing
        // (an occluded span) stores nothing, all passing stores without a test, and a
        // mixed run stores every pixel, its old value where the test fails (this target
        // owns the row, so rewriting a value changes nothing), which needs no branch.
        const RUN: usize = 16;
        macro_rules! run {
            ($pass:expr) => {{
                let pass = $pass;
                let mixed = |d_run: &mut [u32], px_run: &mut [[u8; 4]]| {
                    for (d, px) in d_run.iter_mut().zip(px_run.iter_mut()) {
                        let p = pass(q, *d);
                        if write {
                            *d = if p { q } else { *d };
                        }
                        *px = if p { c } else { *px };
                    }
                };
                let mut d_runs = depth.chunks_exact_mut(RUN);
                let mut px_runs = color.chunks_exact_mut(RUN);
                for (d_run, px_run) in (&mut d_runs).zip(&mut px_runs) {
                    // Always RUN long (exact chunks); the array type lets the count below
                    // compile to vector code.
                    let Ok(d16) = <&mut [u32; RUN]>::try_from(d_run) else {
                        break;
                    };
                    let passing: u32 = d16.iter().map(|&d| pass(q, d) as u32).sum();
                    if passing == 0 {
                        continue;
                    }
                    if passing == RUN as u32 {
                        if write {
                            d16.fill(q);
                        }
                        px_run.fill(c);
                        continue;
                    }
                    mixed(d16, px_run);
                }
                mixed(d_runs.into_remainder(), px_runs.into_remainder());
            }};
        }
        match func {
            DepthFunc::Never => {}
            DepthFunc::Less => run!(|a: u32, b: u32| a < b),
            DepthFunc::Equal => run!(|a: u32, b: u32| a == b),
            DepthFunc::Lequal => run!(|a: u32, b: u32| a <= b),
            DepthFunc::Greater => run!(|a: u32, b: u32| a > b),
            DepthFunc::Notequal => run!(|a: u32, b: u32| a != b),
            DepthFunc::Gequal => run!(|a: u32, b: u32| a >= b),
            DepthFunc::Always => run!(|_: u32, _: u32| true),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_is_the_clamped_product_rounded_to_nearest_even() {
        // The definition: clamp to [0, 1] (NaN to 0), times 255, ties to even.
        let reference = |c: f32| {
            if c.is_nan() {
                0
            } else {
                (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
            }
        };
        // Every 97th bit pattern (all signs, exponents, NaNs and infinities), and every
        // float near each half-way value k + 0.5 of the product.
        let mut checked = 0;
        for bits in (0..=u32::MAX).step_by(97) {
            let c = f32::from_bits(bits);
            assert_eq!(unorm8(c), reference(c), "{c:e} ({bits:#x})");
            checked += 1;
        }
        for k in 0..255 {
            let half = (k as f32 + 0.5) / 255.0;
            for d in -64i32..=64 {
                let c = f32::from_bits((half.to_bits() as i32 + d) as u32);
                assert_eq!(unorm8(c), reference(c), "{c:e}");
            }
        }
        assert!(checked > 40_000_000);
        assert_eq!(unorm8(f32::NAN), 0);
        assert_eq!(unorm8(-f32::NAN), 0);
    }

    #[test]
    fn unorm8x4_is_unorm8_of_each_channel() {
        let mut r = crate::pipeline::TestRng(0x2b99_2ddf_a232_49d6);
        let specials = [
            0.0,
            -0.0,
            1.0,
            0.5,
            2.0,
            -1.0,
            f32::NAN,
            -f32::NAN,
            f32::INFINITY,
        ];
        for i in 0..4_000_000u64 {
            let mut c = [0.0f32; 4];
            for v in &mut c {
                let bits = r.next();
                *v = match i % 3 {
                    // Any bits, colours in and near [0, 1], and the special values.
                    0 => f32::from_bits(bits as u32),
                    1 => (bits >> 40) as f32 / (1u64 << 24) as f32 * 1.2 - 0.1,
                    _ => specials[(bits % specials.len() as u64) as usize],
                };
            }
            assert_eq!(unorm8x4(c), c.map(unorm8), "{c:?}");
        }
    }

    #[test]
    fn a_target_owns_the_rows_of_its_bands_only() {
        let mut fb = Framebuffer::new(4, 64, 0).unwrap();
        let state = FragmentState::new(&State::default(), &fb);
        let targets = split_targets(&mut fb, &state, 2, 16);
        // Target 0 owns rows 0-15 and 32-47, target 1 rows 16-31 and 48-63.
        let (a, b) = (&targets[0], &targets[1]);
        assert!(a.owns_any_row(0, 0) && a.owns_any_row(15, 16) && a.owns_any_row(20, 40));
        assert!(!a.owns_any_row(16, 31) && !a.owns_any_row(48, 63));
        assert!(b.owns_any_row(31, 31) && b.owns_any_row(10, 20) && b.owns_any_row(60, 1000));
        assert!(!b.owns_any_row(0, 15) && !b.owns_any_row(-20, 15));
        // Empty, inverted and outside ranges own nothing; a range reaching in does.
        assert!(!a.owns_any_row(5, 4) && !a.owns_any_row(-3, -1) && !a.owns_any_row(64, 90));
        assert!(a.owns_any_row(-5, 0));
        drop(targets);
        // A band target starts at its first row.
        let bands = band_targets(&mut fb, &state, 16);
        assert!(bands[1].owns_any_row(0, 16) && !bands[1].owns_any_row(0, 15));
        assert!(!bands[1].owns_any_row(32, 40) && bands[3].owns_any_row(63, 70));
        drop(bands);
        // Every range, against owns_row, over several words of rows and odd bands.
        let mut fb = Framebuffer::new(2, 300, 0).unwrap();
        for (count, band) in [(2, 16), (3, 7), (2, 100), (1, 1)] {
            let targets = split_targets(&mut fb, &state, count, band);
            for (index, t) in targets.iter().enumerate() {
                for y0 in -3..305i64 {
                    for y1 in y0 - 1..(y0 + 140).min(306) {
                        let owns = (y0.max(0)..=y1.min(299))
                            .any(|y| owns_row(y as usize, band, index, count));
                        assert_eq!(t.owns_any_row(y0, y1), owns, "{count} {band} {y0} {y1}");
                    }
                }
            }
        }
        let bands = band_targets(&mut fb, &state, 70);
        assert!(bands[1].owns_any_row(139, 139) && !bands[1].owns_any_row(140, 200));
        assert!(bands[4].owns_any_row(299, 400) && !bands[4].owns_any_row(0, 279));
    }

    #[test]
    fn depth_24_without_a_branch_is_the_product_rounded_to_even() {
        // The definition: clamp to [0, 1] (NaN to 0), times 2^24 - 1, ties to even.
        let check = |z: f32| {
            let clamped = if z > 0.0 { z.min(1.0) } else { 0.0 };
            let reference = crate::pipeline::round_even(clamped * PLAIN_DEPTH_MAX) as u32;
            assert_eq!(quantize_depth(z, PLAIN_DEPTH_MAX), reference, "{z:e}");
        };
        for z in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            2.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ] {
            check(z);
        }
        // Every depth near each tie k + 1/2 of the product, and random bits in [0, 1].
        for k in (0..16_777_215u32).step_by(4099) {
            let tie = (k as f64 + 0.5) / PLAIN_DEPTH_MAX as f64;
            let z = tie as f32;
            for d in -3i32..=3 {
                check(f32::from_bits(z.to_bits().wrapping_add_signed(d)));
            }
        }
        let mut r = crate::pipeline::TestRng(0x51_7cc1_b727_220a);
        for _ in 0..2_000_000 {
            check(f32::from_bits(r.next() as u32 % 0x3f80_0001));
        }
    }

    #[test]
    fn colour_conversion_rounds_half_to_even() {
        // 0.5/255 and 2.5/255 are exact halves: ties go to the even value (Mesa p02).
        assert_eq!(unorm8(0.5 / 255.0), 0);
        assert_eq!(unorm8(2.5 / 255.0), 2);
        assert_eq!(unorm8(0.3), 76); // 0.3f * 255 = 76.5 -> 76
        assert_eq!(unorm8(0.9), 230);
        assert_eq!(unorm8(1.5), 255);
        assert_eq!(unorm8(-1.0), 0);
        assert_eq!(unorm8(f32::NAN), 0);
    }

    #[test]
    fn depth_of_the_middle_is_0x800000() {
        // z_eye = 0 in a [-1, 1] ortho gives window z 0.5 -> 0x800000 (Mesa p06).
        assert_eq!(quantize_depth(0.5, 16777215.0), 0x800000);
        assert_eq!(quantize_depth(1.0, 16777215.0), 0xffffff);
        assert_eq!(quantize_depth(2.0, 65535.0), 0xffff);
    }
}
