//! The current raster position and bitmaps (GL 1.5 §2.13, §3.7): glRasterPos, glBitmap,
//! and the client attribute stack the GLUT fonts save the pixel-store state on
//! (glPushClientAttrib / glPopClientAttrib, §6.1.14).
//!
//! glRasterPos follows Mesa's fixed-function path (`main/rastpos.c`, which st/mesa uses
//! when no vertex program is bound) rather than the vertex pipeline: the position is
//! multiplied by the modelview and then by the projection matrix separately, in float,
//! each component summed left to right; the point is clipped against the view volume
//! (|x|, |y|, |z| ≤ w), divided by w (1 for w = 0) and mapped with a separate multiply
//! and add. With lighting on, the raster colour is the front colour litgl's lighting
//! computes for a vertex there (Mesa lights it with its own float code; the two agree to
//! within about 1e-6 of a colour component).
//!
//! glBitmap draws at floor(x_r − x_orig + 10⁻⁴), floor(y_r − y_orig + 10⁻⁴), the epsilon
//! Mesa adds (`main/drawpix.c`), so that positions computed as n − ε still land on n.
//! Its fragments take the raster colour and depth and go through the scissor, depth test
//! and colour mask, as Mesa's textured-quad bitmaps do (`st_cb_bitmap.c`); the depth goes
//! to normalized device z and back as there.
//!
//! Following Mesa rather than the spec's order of operations: st/mesa collects bitmaps
//! that fit a 512 × 32 window-aligned cache (`accum_bitmap`) and draws them only when
//! the cache is flushed: when a bitmap does not fit it or changes the colour, depth or
//! scissor enable, before the next draw or clear, and at glFlush, glFinish, glReadPixels
//! and buffer swaps. The cached bitmaps are then drawn with the per-fragment state
//! (depth test, colour mask, scissor box) Mesa last validated: at the last glBitmap or
//! draw. So text drawn with the depth test disabled and followed by
//! glEnable(GL_DEPTH_TEST) and a swap is still drawn without it, but one followed by
//! glEnable and a draw is depth tested, as in Mesa.

use glam::Vec4;

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::pipeline::fragment::{Target, unorm8x4};
use crate::pipeline::{FragmentState, VertexLighting, fma};
use crate::readpixels::PixelStore;
use crate::types::{GLbitfield, GLenum};

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (Mesa's MAX_CLIENT_ATTRIB_STACK_DEPTH).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// The current raster position (GL 1.5 table 6.5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPosition {
    /// GL_CURRENT_RASTER_POSITION: window x, y (y up from the bottom), z, and clip w.
    pub window: Vec4,
    /// GL_CURRENT_RASTER_COLOR.
    pub color: Vec4,
    /// GL_CURRENT_RASTER_DISTANCE: the eye-space distance of the point.
    pub distance: f32,
    /// GL_CURRENT_RASTER_POSITION_VALID.
    pub valid: bool,
}

impl Default for RasterPosition {
    fn default() -> Self {
        RasterPosition {
            window: Vec4::new(0.0, 0.0, 0.0, 1.0),
            color: Vec4::ONE,
            distance: 0.0,
            valid: true,
        }
    }
}

/// The bitmap cache's size (Mesa's BITMAP_CACHE_WIDTH × BITMAP_CACHE_HEIGHT).
const CACHE_WIDTH: usize = 512;
const CACHE_HEIGHT: usize = 32;
/// How far apart two raster depths may be and still share the cache (Mesa's Z_EPSILON).
const Z_EPSILON: f64 = 1e-6;

/// Where and how a bit pattern is drawn.
#[derive(Clone, Copy, Debug)]
struct Spot {
    /// The window position of the pattern's lower-left corner.
    x: i64,
    y: i64,
    /// The raster depth.
    z: f32,
    /// The raster colour.
    color: Vec4,
    /// Whether the scissor test was enabled when the pattern was started.
    scissor: bool,
}

/// Bitmaps drawn but not yet on the framebuffer (Mesa's st/mesa bitmap cache): a
/// 512 × 32 pattern, drawn as one when the cache is flushed.
#[derive(Clone, Debug)]
pub struct BitmapCache {
    spot: Spot,
    /// Row-major bits, row 0 at the bottom.
    bits: Vec<bool>,
}

/// The per-fragment state of Mesa's last validation, which a bitmap-cache flush draws
/// with.
#[derive(Clone, Copy, Debug)]
pub struct Validated {
    depth: crate::state::DepthState,
    color: crate::state::ColorBufferState,
    stencil: crate::state::StencilState,
}

impl Validated {
    /// The per-fragment part of `state`.
    pub fn of(state: &crate::state::State) -> Validated {
        Validated {
            depth: state.depth,
            color: state.color,
            stencil: state.stencil,
        }
    }
}

/// A client bitmap with its layout.
struct Bits<'a> {
    layout: BitmapLayout,
    data: &'a [u8],
    width: usize,
    height: usize,
}

impl Bits<'_> {
    fn get(&self, i: usize, j: usize) -> bool {
        let (byte, bit) = self.layout.offset(j, i);
        self.data.get(byte).is_some_and(|b| b & (1 << bit) != 0)
    }
}

/// One saved entry of the client attribute stack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClientAttribs {
    mask: GLbitfield,
    pixel_store: PixelStore,
    arrays: super::ClientArrays,
}

/// `m · v` in float as Mesa's TRANSFORM_POINT: each row summed left to right.
fn transform(m: &glam::Mat4, v: Vec4) -> Vec4 {
    let c = m.to_cols_array();
    let row = |i: usize| c[i] * v.x + c[4 + i] * v.y + c[8 + i] * v.z + c[12 + i] * v.w;
    Vec4::new(row(0), row(1), row(2), row(3))
}

impl Context {
    /// glRasterPos4f (the other forms fill in z = 0, w = 1).
    pub fn raster_pos(&mut self, x: f32, y: f32, z: f32, w: f32) {
        record!(self, Command::RasterPos([x, y, z, w]));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let s = &self.state;
        let obj = Vec4::new(x, y, z, w);
        let eye = transform(s.transform.modelview.top(), obj);
        let clip = transform(s.transform.projection.top(), eye);
        let inside = |a: f32| a <= clip.w && a >= -clip.w;
        if !(inside(clip.x) && inside(clip.y) && inside(clip.z)) {
            self.state.current.raster_pos.valid = false;
            return;
        }
        // The user clip planes too (Mesa's userclip_point, in clip space).
        let planes = crate::pipeline::transform::clip_space_planes(&s.transform);
        let (_, outside) = crate::pipeline::transform::user_clip(&clip.to_array(), &planes);
        if outside != 0 {
            self.state.current.raster_pos.valid = false;
            return;
        }
        let d = if clip.w == 0.0 { 1.0 } else { 1.0 / clip.w };
        let vp = &s.transform.viewport;
        let (half_w, half_h) = (0.5 * vp.width as f32, 0.5 * vp.height as f32);
        let dr = &s.transform.depth_range;
        let (z_scale, z_translate) = (
            (0.5 * (dr.far - dr.near)) as f32,
            (0.5 * (dr.far + dr.near)) as f32,
        );
        let window = Vec4::new(
            clip.x * d * half_w + (half_w + vp.x as f32),
            clip.y * d * half_h + (half_h + vp.y as f32),
            clip.z * d * z_scale + z_translate,
            clip.w,
        );
        let distance = ((eye.x * eye.x + eye.y * eye.y + eye.z * eye.z) as f64).sqrt() as f32;
        let color = if s.lighting.enabled {
            let lit = VertexLighting::new(&s.lighting, s.transform.modelview.top());
            let m = crate::pipeline::transform::vertex_materials(
                &s.lighting.materials,
                lit.color_material,
                s.current.color,
            );
            let e = lit.eye_position(obj);
            let n = lit.eye_normal(s.current.normal);
            let c = crate::pipeline::lighting::light_vertex(&lit.setup, &m[0], e, n).primary;
            let c = c.clamp(glam::DVec4::ZERO, glam::DVec4::ONE);
            Vec4::from_array(
                c.to_array()
                    .map(|v| if v.is_nan() { 0.0 } else { v as f32 }),
            )
        } else {
            s.current.color
        };
        self.state.current.raster_pos = RasterPosition {
            window,
            color,
            distance,
            valid: true,
        };
    }

    /// The number of bytes glBitmap reads for a `width` × `height` bitmap under the
    /// current unpack state (0 for an empty or invalid size).
    pub fn bitmap_len(&self, width: i32, height: i32) -> usize {
        let Some(layout) = BitmapLayout::new(&self.pixel_store, width, height) else {
            return 0;
        };
        if width == 0 || height == 0 {
            return 0;
        }
        layout
            .offset(height as usize - 1, width as usize - 1)
            .0
            .saturating_add(1)
    }

    /// glBitmap: draws `width` × `height` bits from `data` (rows as the unpack state
    /// lays them out, `bitmap_len` bytes, or empty for a NULL bitmap) at the raster
    /// position, then moves it by (`xmove`, `ymove`). Nothing at all happens while the
    /// raster position is invalid.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        width: i32,
        height: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        data: &[u8],
    ) {
        record!(
            self,
            Command::Bitmap {
                size: [width, height],
                moves: [xorig, yorig, xmove, ymove],
                bits: self.pack_bitmap(width, height, data)
            }
        );
        let r = (|| -> GlResult {
            self.outside_begin_end()?;
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            Ok(())
        })();
        if let Err(e) = r {
            self.error(e);
            return;
        }
        if !self.state.current.raster_pos.valid {
            return;
        }
        self.flush_vertices();
        let rp = self.state.current.raster_pos;
        let epsilon = 0.0001f32;
        let x0 = (rp.window.x + epsilon - xorig).floor();
        let y0 = (rp.window.y + epsilon - yorig).floor();
        let layout = BitmapLayout::new(&self.pixel_store, width, height);
        if let Some(layout) = layout
            && width > 0
            && height > 0
            && data.len() >= self.bitmap_len(width, height)
            && x0.is_finite()
            && y0.is_finite()
        {
            // Mesa validates its state on every glBitmap: a cached bitmap flushed from
            // here on is drawn with the state as it is now.
            self.validated = Some(Validated::of(&self.state));
            let bits = Bits {
                layout,
                data,
                width: width as usize,
                height: height as usize,
            };
            let (x, y) = (
                x0.clamp(i32::MIN as f32, i32::MAX as f32) as i64,
                y0.clamp(i32::MIN as f32, i32::MAX as f32) as i64,
            );
            if !self.accumulate_bitmap(x, y, &bits) {
                let spot = Spot {
                    x,
                    y,
                    z: rp.window.z,
                    color: rp.color,
                    scissor: self.state.color.scissor_test,
                };
                self.draw_bits(&spot, |i, j| bits.get(i, j), bits.width, bits.height);
            }
        }
        self.state.current.raster_pos.window.x += xmove;
        self.state.current.raster_pos.window.y += ymove;
    }

    /// Adds a bitmap to the bitmap cache, as Mesa's `accum_bitmap` does, flushing the
    /// cache first when the bitmap does not fit it or differs in colour, depth or
    /// scissor enable. False (cache untouched) for a bitmap larger than the cache.
    fn accumulate_bitmap(&mut self, x: i64, y: i64, bits: &Bits) -> bool {
        let (w, h) = (bits.width as i64, bits.height as i64);
        if w > CACHE_WIDTH as i64 || h > CACHE_HEIGHT as i64 {
            return false;
        }
        let rp = self.state.current.raster_pos;
        let scissor = self.state.color.scissor_test;
        if let Some(c) = &self.bitmap_cache {
            let (px, py) = (x - c.spot.x, y - c.spot.y);
            let fits =
                px >= 0 && px + w <= CACHE_WIDTH as i64 && py >= 0 && py + h <= CACHE_HEIGHT as i64;
            let same = rp.color == c.spot.color
                && scissor == c.spot.scissor
                && ((rp.window.z - c.spot.z).abs() as f64) <= Z_EPSILON;
            if !(fits && same) {
                self.flush_bitmap_cache();
            }
        }
        let cache = self.bitmap_cache.get_or_insert_with(|| {
            // A new cache is placed with the bitmap centred vertically in it.
            let py = (CACHE_HEIGHT as i64 - h) / 2;
            Box::new(BitmapCache {
                spot: Spot {
                    x,
                    y: y - py,
                    z: rp.window.z,
                    color: rp.color,
                    scissor,
                },
                bits: vec![false; CACHE_WIDTH * CACHE_HEIGHT],
            })
        });
        let (px, py) = ((x - cache.spot.x) as usize, (y - cache.spot.y) as usize);
        for j in 0..bits.height {
            for i in 0..bits.width {
                if bits.get(i, j) {
                    cache.bits[(py + j) * CACHE_WIDTH + px + i] = true;
                }
            }
        }
        true
    }

    /// Draws the bitmap cache, if anything is in it, with the state Mesa last validated
    /// (see the module documentation), and empties it.
    pub(crate) fn flush_bitmap_cache(&mut self) {
        let Some(cache) = self.bitmap_cache.take() else {
            return;
        };
        let bits = &cache.bits;
        self.draw_bits(
            &cache.spot,
            |i, j| bits[j * CACHE_WIDTH + i],
            CACHE_WIDTH,
            CACHE_HEIGHT,
        );
    }

    /// Draws the set pixels of a `width` × `height` bit pattern with its lower-left
    /// corner at window (`spot.x`, `spot.y`), with the last validated state.
    fn draw_bits(
        &mut self,
        spot: &Spot,
        bit: impl Fn(usize, usize) -> bool,
        width: usize,
        height: usize,
    ) {
        let v = self.validated.unwrap_or(Validated::of(&self.state));
        let mut state = crate::state::State {
            depth: v.depth,
            color: v.color,
            stencil: v.stencil,
            ..Default::default()
        };
        state.color.scissor_test = spot.scissor;
        let color = unorm8x4(spot.color.to_array());
        // Mesa draws a quad at NDC z = 2z − 1 through a viewport with depth scale and
        // offset ½ (the vertex code's fused multiply-add).
        let z = fma(spot.z * 2.0 - 1.0, 0.5, 0.5);
        let fragment = FragmentState::new(&state, &self.fb);
        if !fragment.alpha_passes(spot.color.w) {
            return;
        }
        let fb_height = self.fb.height() as i64;
        let mut target = Target::new(&mut self.fb, &fragment);
        let rect = target.clip_rect();
        // Only the part inside the clip rectangle is visited. GL row y + j is storage
        // row H − 1 − (y + j).
        let clamp = |v: i64, hi: i64| v.clamp(0, hi) as usize;
        let (w, h) = (width as i64, height as i64);
        let (x0, y0) = (spot.x, spot.y);
        let i_range = clamp(rect.x0 as i64 - x0, w)..clamp(rect.x1 as i64 - x0, w);
        let j_range =
            clamp(fb_height - rect.y1 as i64 - y0, h)..clamp(fb_height - rect.y0 as i64 - y0, h);
        for j in j_range {
            let storage_y = fb_height - 1 - (y0 + j as i64);
            let Some(mut row) = target.row(storage_y) else {
                continue;
            };
            for i in i_range.clone() {
                let x = (x0 + i as i64) as usize;
                if bit(i, j) && row.stencil_depth_test(x, z) {
                    row.write_color(x, color);
                }
            }
        }
        self.dirty = true;
    }

    /// Bit (`i`, `j`) of a `width` × `height` bitmap in `data` under the current unpack
    /// state (row 0 at the bottom).
    pub(crate) fn bitmap_bit(
        &self,
        data: &[u8],
        width: i32,
        height: i32,
        i: usize,
        j: usize,
    ) -> bool {
        BitmapLayout::new(&self.pixel_store, width, height).is_some_and(|layout| {
            let (byte, bit) = layout.offset(j, i);
            data.get(byte).is_some_and(|b| b & (1 << bit) != 0)
        })
    }

    /// glPolygonStipple: the 32 × 32 pattern in `data`, read as a 32 × 32 bitmap under the
    /// unpack state (`bitmap_len(32, 32)` bytes).
    pub fn polygon_stipple(&mut self, data: &[u8]) {
        if data.len() < self.bitmap_len(32, 32) {
            return;
        }
        let mut rows = [0u32; 32];
        for (j, row) in rows.iter_mut().enumerate() {
            for i in 0..32 {
                if self.bitmap_bit(data, 32, 32, i, j) {
                    *row |= 0x8000_0000 >> i;
                }
            }
        }
        self.set_polygon_stipple(&rows);
    }

    /// Sets the unpacked polygon stipple pattern (rows from the bottom, bit 31 leftmost).
    pub fn set_polygon_stipple(&mut self, rows: &[u32; 32]) {
        record!(self, Command::PolygonStipple(Box::new(*rows)));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.flush_vertices();
        self.state.raster.stipple = *rows;
    }

    /// glGetPolygonStipple: the pattern as 128 bytes, four per row from the bottom, the
    /// most significant bit first (the default pack state's layout).
    /// None (GL_INVALID_OPERATION) between glBegin and glEnd.
    pub fn get_polygon_stipple(&mut self) -> Option<[u8; 128]> {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return None;
        }
        let mut out = [0u8; 128];
        for (j, row) in self.state.raster.stipple.iter().enumerate() {
            out[j * 4..j * 4 + 4].copy_from_slice(&row.to_be_bytes());
        }
        Some(out)
    }

    /// glPushClientAttrib.
    pub fn push_client_attrib(&mut self, mask: GLbitfield) {
        // As glEnableClientState: an error between glBegin and glEnd (§2.6.3 allows it).
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        if self.client_stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            self.error(GlError::StackOverflow);
            return;
        }
        self.client_stack.push(ClientAttribs {
            mask,
            pixel_store: self.pixel_store,
            arrays: *self.client_arrays(),
        });
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let Some(saved) = self.client_stack.pop() else {
            self.error(GlError::StackUnderflow);
            return;
        };
        if saved.mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixel_store = saved.pixel_store;
        }
        if saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.set_client_arrays(saved.arrays);
        }
    }

    /// The depth of the client attribute stack (GL_CLIENT_ATTRIB_STACK_DEPTH).
    pub fn client_attrib_depth(&self) -> usize {
        self.client_stack.len()
    }

    /// The raster-position queries, or None for another name.
    pub(crate) fn query_raster(&self, pname: GLenum) -> Option<crate::query::QueryValue> {
        use crate::query::QueryValue;
        let rp = &self.state.current.raster_pos;
        Some(match pname {
            GL_CURRENT_RASTER_POSITION => QueryValue::floats(&rp.window.to_array()),
            GL_CURRENT_RASTER_COLOR => QueryValue::normalized(&rp.color.to_array()),
            GL_CURRENT_RASTER_DISTANCE => QueryValue::floats(&[rp.distance]),
            GL_CURRENT_RASTER_POSITION_VALID => QueryValue::bools(&[rp.valid]),
            GL_CURRENT_RASTER_TEXTURE_COORDS => QueryValue::floats(&[0.0, 0.0, 0.0, 1.0]),
            GL_CLIENT_ATTRIB_STACK_DEPTH => QueryValue::ints(&[self.client_attrib_depth() as i64]),
            GL_ATTRIB_STACK_DEPTH => QueryValue::ints(&[self.attrib_depth() as i64]),
            GL_MAX_ATTRIB_STACK_DEPTH => QueryValue::ints(&[super::MAX_ATTRIB_STACK_DEPTH as i64]),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => {
                QueryValue::ints(&[MAX_CLIENT_ATTRIB_STACK_DEPTH as i64])
            }
            _ => return None,
        })
    }
}

/// Where the bits of a bitmap are under the unpack state (GL 1.5 §3.6.4 with the
/// bitmap rules of §3.7): rows of `row_length` (or the width) bits, padded to the
/// alignment in bytes, after `skip_rows` rows and `skip_pixels` bits.
#[derive(Clone, Copy, Debug)]
struct BitmapLayout {
    row_bytes: usize,
    skip_rows: usize,
    skip_pixels: usize,
    lsb_first: bool,
}

impl BitmapLayout {
    fn new(p: &PixelStore, width: i32, height: i32) -> Option<BitmapLayout> {
        if width < 0 || height < 0 {
            return None;
        }
        let row_length = if p.unpack_row_length > 0 {
            p.unpack_row_length as usize
        } else {
            width as usize
        };
        let align = p.unpack_alignment.max(1) as usize;
        let bytes = row_length.div_ceil(8);
        Some(BitmapLayout {
            row_bytes: bytes.div_ceil(align) * align,
            skip_rows: p.unpack_skip_rows.max(0) as usize,
            skip_pixels: p.unpack_skip_pixels.max(0) as usize,
            lsb_first: p.flags[3],
        })
    }

    /// The byte and the bit in it of pixel `i` of row `j` (row 0 is the bottom).
    fn offset(&self, j: usize, i: usize) -> (usize, u32) {
        // Saturating: absurd sizes give an absurd length, which the caller's data then
        // fails to cover, instead of an overflow.
        let bit_index = self.skip_pixels.saturating_add(i);
        let byte = self
            .skip_rows
            .saturating_add(j)
            .saturating_mul(self.row_bytes)
            .saturating_add(bit_index / 8);
        let k = (bit_index % 8) as u32;
        (byte, if self.lsb_first { k } else { 7 - k })
    }
}
