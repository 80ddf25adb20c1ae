//! glDrawPixels and glPixelZoom (GL 1.5 §3.6.4, §3.6.5) for GL_RGB, GL_RGBA,
//! GL_LUMINANCE and GL_LUMINANCE_ALPHA unsigned bytes.
//!
//! Following Mesa (`main/drawpix.c`, `st_cb_drawpixels.c`): the image's lower-left corner
//! is the raster position rounded to the nearest integer (ties away from zero), and it is
//! drawn as a textured quad from there to (x + zoom_x·width, y + zoom_y·height), so a
//! pixel is written when its centre is inside the quad, with the texel the centre falls
//! on (nearest sampling; on a boundary, the texel on the lower window-coordinate side). Fragments take the raster depth and go through the scissor,
//! stencil, depth test, blending and masks. The image is read with the unpack state when
//! the call is made (or compiled into a list).

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::error::GlError;
use crate::pipeline::fma;
use crate::pipeline::fragment::{FragmentState, Target};
use crate::types::GLenum;

/// The largest image glDrawPixels unpacks (2^26 pixels, 256 MiB); larger ones are
/// GL_OUT_OF_MEMORY.
const MAX_IMAGE_PIXELS: usize = 1 << 26;

/// An image unpacked to RGBA bytes, rows from the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width and height in pixels.
    pub size: [usize; 2],
    /// RGBA bytes, row by row.
    pub rgba: Vec<[u8; 4]>,
}

impl Context {
    /// The number of bytes glDrawPixels reads for these arguments under the current unpack
    /// state (0 for an unsupported format or type, or an empty image).
    pub fn draw_pixels_len(&self, width: i32, height: i32, format: GLenum, ty: GLenum) -> usize {
        let Some(n) = components(format) else {
            return 0;
        };
        if ty != GL_UNSIGNED_BYTE || width <= 0 || height <= 0 {
            return 0;
        }
        let l = self.layout(width as usize, n);
        l.offset(height as usize - 1, width as usize - 1)
            .saturating_add(n)
    }

    fn layout(&self, width: usize, components: usize) -> Layout {
        let p = &self.pixel_store;
        let row_length = if p.unpack_row_length > 0 {
            p.unpack_row_length as usize
        } else {
            width
        };
        let align = p.unpack_alignment.max(1) as usize;
        Layout {
            row_bytes: (row_length * components).div_ceil(align) * align,
            skip: p.unpack_skip_rows.max(0) as usize,
            skip_pixels: p.unpack_skip_pixels.max(0) as usize,
            components,
        }
    }

    /// glDrawPixels with the image in `data` (`draw_pixels_len` bytes, empty for NULL).
    pub fn draw_pixels(
        &mut self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        data: &[u8],
    ) {
        let r = (|| {
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let n = components(format).ok_or(GlError::InvalidEnum)?;
            if ty != GL_UNSIGNED_BYTE {
                return Err(GlError::InvalidEnum);
            }
            Ok(n)
        })();
        let n = match r {
            Ok(n) => n,
            Err(e) => {
                self.error(e);
                return;
            }
        };
        let (w, h) = (width as usize, height as usize);
        if w.saturating_mul(h) > MAX_IMAGE_PIXELS {
            self.error(GlError::OutOfMemory);
            return;
        }
        let mut rgba = Vec::new();
        if w > 0 && h > 0 && data.len() >= self.draw_pixels_len(width, height, format, ty) {
            let l = self.layout(w, n);
            rgba.reserve(w * h);
            for j in 0..h {
                for i in 0..w {
                    let o = l.offset(j, i);
                    let p = &data[o..o + n];
                    rgba.push(match format {
                        GL_RGB => [p[0], p[1], p[2], 255],
                        GL_LUMINANCE => [p[0], p[0], p[0], 255],
                        GL_LUMINANCE_ALPHA => [p[0], p[0], p[0], p[1]],
                        _ => [p[0], p[1], p[2], p[3]],
                    });
                }
            }
        }
        self.draw_image(&Image { size: [w, h], rgba });
    }

    /// Draws an unpacked image at the raster position (the executing half of
    /// glDrawPixels, recorded in display lists).
    pub fn draw_image(&mut self, image: &Image) {
        record!(self, Command::DrawImage(Box::new(image.clone())));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let rp = self.state.current.raster_pos;
        let [w, h] = image.size;
        if !rp.valid || w == 0 || h == 0 || image.rgba.len() < w * h {
            return;
        }
        self.flush_vertices();
        self.flush_bitmap_cache();
        self.validated = Some(super::raster::Validated::of(&self.state));
        let round = |v: f32| {
            if v >= 0.0 {
                (v + 0.5).floor()
            } else {
                (v - 0.5).ceil()
            }
        };
        let (x, y) = (round(rp.window.x), round(rp.window.y));
        if !x.is_finite() || !y.is_finite() {
            return;
        }
        let [zx, zy] = self.zoom;
        let (x0, x1) = (x, x + zx * w as f32);
        let (y0, y1) = (y, y + zy * h as f32);
        let z = fma(rp.window.z * 2.0 - 1.0, 0.5, 0.5);
        let state = FragmentState::new(&self.state, &self.fb);
        let fb_height = self.fb.height() as i64;
        let mut target = Target::new(&mut self.fb, &state);
        let rect = target.clip_rect();
        // The window pixels whose centres are inside the quad (either orientation).
        let span = |a: f32, b: f32, lo: i32, hi: i32| {
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            let first = ((a - 0.5).ceil() as i64).max(lo as i64);
            // Saturating: b is -inf (as i64: i64::MIN) for an infinite zoom.
            let last = ((b - 0.5).ceil() as i64)
                .saturating_sub(1)
                .min(hi as i64 - 1);
            first..=last
        };
        // The texel a pixel centre falls on; a centre exactly on a texel boundary takes
        // the texel on the lower window-coordinate side (measured on Mesa, whose
        // interpolated texture coordinate lands just below such boundaries).
        let texel = |c: f32, origin: f32, zoom: f32| {
            let t = (c - origin) / zoom;
            if zoom > 0.0 {
                t.ceil() - 1.0
            } else {
                t.floor()
            }
        };
        let gl_rows = span(
            y0,
            y1,
            fb_height as i32 - rect.y1,
            fb_height as i32 - rect.y0,
        );
        for gy in gl_rows {
            let j = texel(gy as f32 + 0.5, y0, zy);
            if !(0.0..h as f32).contains(&j) {
                continue;
            }
            let Some(mut row) = target.row(fb_height - 1 - gy) else {
                continue;
            };
            for gx in span(x0, x1, rect.x0, rect.x1) {
                let i = texel(gx as f32 + 0.5, x0, zx);
                if !(0.0..w as f32).contains(&i) {
                    continue;
                }
                let c = image.rgba[j as usize * w + i as usize];
                if row.alpha_passes(c[3] as f32 / 255.0) && row.stencil_depth_test(gx as usize, z) {
                    row.write_color(gx as usize, c);
                }
            }
        }
        self.dirty = true;
    }

    /// glPixelZoom.
    pub fn pixel_zoom(&mut self, x: f32, y: f32) {
        record!(self, Command::PixelZoom(x, y));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.zoom = [x, y];
    }

    /// GL_ZOOM_X and GL_ZOOM_Y.
    pub fn zoom(&self) -> [f32; 2] {
        self.zoom
    }
}

/// The components per pixel of a glDrawPixels format litgl reads, or None.
fn components(format: GLenum) -> Option<usize> {
    Some(match format {
        GL_RGBA => 4,
        GL_RGB => 3,
        GL_LUMINANCE => 1,
        GL_LUMINANCE_ALPHA => 2,
        _ => return None,
    })
}

/// Where the pixels of an unsigned-byte image are under the unpack state.
struct Layout {
    row_bytes: usize,
    skip: usize,
    skip_pixels: usize,
    components: usize,
}

impl Layout {
    /// The first byte of pixel `i` of row `j` (row 0 at the bottom).
    fn offset(&self, j: usize, i: usize) -> usize {
        // Saturating, as for bitmaps: absurd sizes never overflow.
        self.skip
            .saturating_add(j)
            .saturating_mul(self.row_bytes)
            .saturating_add(
                self.skip_pixels
                    .saturating_add(i)
                    .saturating_mul(self.components),
            )
    }
}
