//! Colour and depth storage, clearing, read-back, the copy into an OSMesa client buffer, and
//! PNG export.
//!
//! Rows are stored top row first ("y = 0 at the top"), the way Mesa's OSMesa renders into its
//! private resource: snapping and fill-rule ties are decided in that orientation (see
//! `pipeline::viewport`), so the rasterizer writes rows in the order it walks them. The one
//! row flip happens when pixels leave: in the copy to the client buffer (row 0 at the bottom
//! unless OSMESA_Y_UP is 0), in glReadPixels and in PNG export (top row first).

use crate::error::{GlError, GlResult};

/// The largest width or height of a framebuffer, as OSMESA_MAX_WIDTH/HEIGHT and
/// GL_MAX_VIEWPORT_DIMS in Mesa.
pub const MAX_DIMENSION: i32 = 16384;

/// Byte order of a client colour buffer (the OSMesa formats with GL_UNSIGNED_BYTE).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClientFormat {
    /// OSMESA_RGBA: bytes R, G, B, A.
    Rgba,
    /// OSMESA_BGRA: bytes B, G, R, A.
    Bgra,
    /// OSMESA_ARGB: bytes A, R, G, B.
    Argb,
    /// OSMESA_RGB: bytes R, G, B.
    Rgb,
}

impl ClientFormat {
    /// Bytes per pixel in the client buffer.
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            ClientFormat::Rgb => 3,
            _ => 4,
        }
    }
}

/// How the client buffer is laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientLayout {
    /// Byte order of a pixel.
    pub format: ClientFormat,
    /// Pixels per row (OSMESA_ROW_LENGTH; 0 means the width).
    pub row_length: usize,
    /// OSMESA_Y_UP: row 0 of the buffer is the bottom row.
    pub y_up: bool,
}

/// A rectangle of pixels in storage rows (row 0 at the top): x0..x1, y0..y1, half-open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// First column.
    pub x0: i32,
    /// First storage row.
    pub y0: i32,
    /// One past the last column.
    pub x1: i32,
    /// One past the last storage row.
    pub y1: i32,
}

impl PixelRect {
    /// Whether the rectangle holds no pixel.
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }

    /// The overlap of two rectangles.
    pub fn intersect(&self, other: &PixelRect) -> PixelRect {
        PixelRect {
            x0: self.x0.max(other.x0),
            y0: self.y0.max(other.y0),
            x1: self.x1.min(other.x1),
            y1: self.y1.min(other.y1),
        }
    }
}

/// The colour and depth buffers of a context.
#[derive(Clone, Debug, Default)]
pub struct Framebuffer {
    width: i32,
    height: i32,
    depth_bits: u32,
    /// RGBA bytes per pixel, storage rows.
    color: Vec<[u8; 4]>,
    /// Depth values in the low `depth_bits` bits; empty without a depth buffer.
    depth: Vec<u32>,
    /// Stencil values; empty without a stencil buffer.
    stencil: Vec<u8>,
}

/// `len` zeros, or GL_OUT_OF_MEMORY. A zeroed allocation: a large one comes from the
/// system untouched, where writing the zeros went over the whole buffer once more
/// before the first glClear did.
fn try_zeroed<T: bytemuck::Zeroable>(len: usize) -> GlResult<Vec<T>> {
    bytemuck::try_zeroed_vec(len).map_err(|_| GlError::OutOfMemory)
}

impl Framebuffer {
    /// A zero-filled framebuffer of `width` x `height` pixels with a depth buffer of
    /// `depth_bits` (0, 16 or 24) bits. GL_OUT_OF_MEMORY if the memory cannot be had;
    /// GL_INVALID_VALUE for sizes outside 1..=MAX_DIMENSION.
    pub fn new(width: i32, height: i32, depth_bits: u32) -> GlResult<Framebuffer> {
        Framebuffer::with_stencil(width, height, depth_bits, false)
    }

    /// A framebuffer like `new`'s, with an 8-bit stencil buffer when `stencil`.
    pub fn with_stencil(
        width: i32,
        height: i32,
        depth_bits: u32,
        stencil: bool,
    ) -> GlResult<Framebuffer> {
        if !(1..=MAX_DIMENSION).contains(&width) || !(1..=MAX_DIMENSION).contains(&height) {
            return Err(GlError::InvalidValue);
        }
        let n = width as usize * height as usize;
        let color = try_zeroed(n)?;
        let depth = if depth_bits > 0 {
            try_zeroed(n)?
        } else {
            Vec::new()
        };
        let stencil = if stencil { try_zeroed(n)? } else { Vec::new() };
        Ok(Framebuffer {
            width,
            height,
            depth_bits,
            color,
            depth,
            stencil,
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> i32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> i32 {
        self.height
    }

    /// Bits of the depth buffer (0 without one).
    pub fn depth_bits(&self) -> u32 {
        self.depth_bits
    }

    /// The largest depth value: 2^bits - 1.
    pub fn depth_max(&self) -> u32 {
        if self.depth_bits == 0 {
            0
        } else {
            ((1u64 << self.depth_bits) - 1) as u32
        }
    }

    /// The whole framebuffer as a rectangle.
    pub fn bounds(&self) -> PixelRect {
        PixelRect {
            x0: 0,
            y0: 0,
            x1: self.width,
            y1: self.height,
        }
    }

    /// Colour storage, row 0 at the top.
    pub fn color(&self) -> &[[u8; 4]] {
        &self.color
    }

    /// Depth storage, row 0 at the top (empty without a depth buffer).
    pub fn depth(&self) -> &[u32] {
        &self.depth
    }

    /// Colour and depth storage for the rasterizer, borrowed together.
    pub fn planes_mut(&mut self) -> (&mut [[u8; 4]], &mut [u32], &mut [u8]) {
        (&mut self.color, &mut self.depth, &mut self.stencil)
    }

    /// Whether there is a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        !self.stencil.is_empty()
    }

    /// Sets the stencil value of every pixel of `rect`, keeping the bits `mask` excludes.
    pub fn clear_stencil(&mut self, rect: PixelRect, value: u8, mask: u8) {
        let rect = rect.intersect(&self.bounds());
        if rect.is_empty() || self.stencil.is_empty() {
            return;
        }
        let w = self.width as usize;
        for y in rect.y0..rect.y1 {
            for s in &mut self.stencil[y as usize * w..][rect.x0 as usize..rect.x1 as usize] {
                *s = (*s & !mask) | (value & mask);
            }
        }
    }

    /// The stencil value at GL window position (x, y), row 0 at the bottom.
    pub fn stencil_at(&self, x: i32, y: i32) -> Option<u8> {
        if self.stencil.is_empty() {
            return None;
        }
        self.index_gl(x, y).map(|i| self.stencil[i])
    }

    /// Sets the colour of every pixel of `rect`, keeping the channels `mask` excludes.
    pub fn clear_color(&mut self, rect: PixelRect, value: [u8; 4], mask: [bool; 4]) {
        let rect = rect.intersect(&self.bounds());
        if rect.is_empty() {
            return;
        }
        let w = self.width as usize;
        for y in rect.y0..rect.y1 {
            let row = &mut self.color[y as usize * w..][rect.x0 as usize..rect.x1 as usize];
            if mask == [true; 4] {
                row.fill(value);
            } else {
                for px in row {
                    for c in 0..4 {
                        if mask[c] {
                            px[c] = value[c];
                        }
                    }
                }
            }
        }
    }

    /// Sets the depth of every pixel of `rect` to `value` (already quantised).
    pub fn clear_depth(&mut self, rect: PixelRect, value: u32) {
        let rect = rect.intersect(&self.bounds());
        if rect.is_empty() || self.depth.is_empty() {
            return;
        }
        let w = self.width as usize;
        for y in rect.y0..rect.y1 {
            self.depth[y as usize * w..][rect.x0 as usize..rect.x1 as usize].fill(value);
        }
    }

    /// The colour at GL window position (x, y), row 0 at the bottom.
    pub fn pixel(&self, x: i32, y: i32) -> Option<[u8; 4]> {
        self.index_gl(x, y).map(|i| self.color[i])
    }

    /// The stored depth at GL window position (x, y), row 0 at the bottom.
    pub fn depth_at(&self, x: i32, y: i32) -> Option<u32> {
        if self.depth.is_empty() {
            return None;
        }
        self.index_gl(x, y).map(|i| self.depth[i])
    }

    fn index_gl(&self, x: i32, y: i32) -> Option<usize> {
        if x < 0 || y < 0 || x >= self.width || y >= self.height {
            return None;
        }
        let row = (self.height - 1 - y) as usize;
        Some(row * self.width as usize + x as usize)
    }

    /// The number of bytes a client buffer with `layout` needs for this framebuffer.
    pub fn client_len(&self, layout: &ClientLayout) -> usize {
        let row_length = layout.row_length.max(self.width as usize);
        let bpp = layout.format.bytes_per_pixel();
        if self.height == 0 {
            return 0;
        }
        (self.height as usize - 1) * row_length * bpp + self.width as usize * bpp
    }

    /// Copies the colour buffer into a client buffer laid out as `layout` (Mesa copies on
    /// glFlush and glFinish). Does nothing if `dst` is too small.
    pub fn copy_to_client(&self, dst: &mut [u8], layout: &ClientLayout) {
        if dst.len() < self.client_len(layout) {
            return;
        }
        let w = self.width as usize;
        let row_length = layout.row_length.max(w);
        let bpp = layout.format.bytes_per_pixel();
        for row in 0..self.height as usize {
            // Storage row 0 is the top; with Y_UP the client's row 0 is the bottom.
            let client_row = if layout.y_up {
                self.height as usize - 1 - row
            } else {
                row
            };
            let src = &self.color[row * w..(row + 1) * w];
            let out = &mut dst[client_row * row_length * bpp..][..w * bpp];
            match layout.format {
                ClientFormat::Rgba => {
                    for (o, p) in out.chunks_exact_mut(4).zip(src) {
                        o.copy_from_slice(p);
                    }
                }
                ClientFormat::Bgra => {
                    for (o, p) in out.chunks_exact_mut(4).zip(src) {
                        o.copy_from_slice(&[p[2], p[1], p[0], p[3]]);
                    }
                }
                ClientFormat::Argb => {
                    for (o, p) in out.chunks_exact_mut(4).zip(src) {
                        o.copy_from_slice(&[p[3], p[0], p[1], p[2]]);
                    }
                }
                ClientFormat::Rgb => {
                    for (o, p) in out.chunks_exact_mut(3).zip(src) {
                        o.copy_from_slice(&p[..3]);
                    }
                }
            }
        }
    }

    /// Writes the colour buffer to a PNG file, top row first. With `opaque`, alpha is
    /// written as 255 (a window without an alpha channel).
    pub fn write_png(&self, path: &std::path::Path, opaque: bool) -> Result<(), String> {
        let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
        let mut encoder = png::Encoder::new(
            std::io::BufWriter::new(file),
            self.width as u32,
            self.height as u32,
        );
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        // Fast deflate with the Sub filter on every row: writing the image is a sizeable
        // part of a short GLUT program's run, and trying every filter per row (the
        // default, adaptive) cost over 40% of the encoding, for files ~12% smaller.
        // (set_compression picks a filter too: the filter is set after it.)
        encoder.set_compression(png::Compression::Fast);
        encoder.set_filter(png::Filter::Sub);
        let err = |e: png::EncodingError| e.to_string();
        let mut writer = encoder.write_header().map_err(err)?;
        // Row by row from the colour buffer, which is in the file's order already: a
        // whole-image copy was ~120 page faults of a 400 x 300 GLUT program's ~1200,
        // each ~3 us on this VM.
        let mut stream = writer.stream_writer().map_err(err)?;
        let mut row = Vec::new();
        for line in self.color.chunks_exact(self.width as usize) {
            let bytes = line.as_flattened();
            let bytes = if opaque {
                row.clear();
                row.extend_from_slice(bytes);
                row.chunks_exact_mut(4).for_each(|p| p[3] = 255);
                &row[..]
            } else {
                bytes
            };
            std::io::Write::write_all(&mut stream, bytes).map_err(|e| e.to_string())?;
        }
        stream.finish().map_err(err)?;
        writer.finish().map_err(err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn client_copy_puts_the_bottom_row_first_by_default() {
        let mut fb = Framebuffer::new(2, 2, 0).unwrap();
        // Storage row 0 is the top row.
        fb.color[0] = [1, 2, 3, 4];
        let layout = ClientLayout {
            format: ClientFormat::Rgba,
            row_length: 0,
            y_up: true,
        };
        let mut dst = vec![0u8; 16];
        fb.copy_to_client(&mut dst, &layout);
        assert_eq!(&dst[8..12], &[1, 2, 3, 4]);
        assert_eq!(fb.pixel(0, 1), Some([1, 2, 3, 4]));
    }

    #[test]
    fn client_formats_order_bytes() {
        let mut fb = Framebuffer::new(1, 1, 0).unwrap();
        fb.color[0] = [10, 20, 30, 40];
        let mut dst = vec![0u8; 4];
        for (format, want) in [
            (ClientFormat::Rgba, [10, 20, 30, 40]),
            (ClientFormat::Bgra, [30, 20, 10, 40]),
            (ClientFormat::Argb, [40, 10, 20, 30]),
        ] {
            let layout = ClientLayout {
                format,
                row_length: 0,
                y_up: true,
            };
            fb.copy_to_client(&mut dst, &layout);
            assert_eq!(dst, want);
        }
    }

    #[test]
    fn sizes_beyond_the_maximum_are_refused() {
        assert_eq!(
            Framebuffer::new(MAX_DIMENSION + 1, 1, 24).unwrap_err(),
            GlError::InvalidValue
        );
        assert_eq!(
            Framebuffer::new(0, 1, 24).unwrap_err(),
            GlError::InvalidValue
        );
    }
}
