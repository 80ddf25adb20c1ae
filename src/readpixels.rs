//! glReadPixels (GL 1.5 §4.3.2) and the pixel-store parameters that lay out its result
//! (§3.6.1, table 3.1).
//!
//! Colours are read from the 8-bit colour buffer and depths from the depth buffer, and
//! converted to the requested type the way Mesa converts them: an unsigned integer type
//! replicates the stored bits (depth 0x800000 reads as 0x80000080 with GL_UNSIGNED_INT),
//! GL_FLOAT divides by the largest stored value. Pixels outside the framebuffer are left
//! as they are in the caller's memory.

use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::framebuffer::Framebuffer;
use crate::types::GLenum;

/// Pixel-store state (glPixelStorei).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStore {
    /// GL_PACK_ALIGNMENT (1, 2, 4 or 8). Default: 4.
    pub pack_alignment: i32,
    /// GL_PACK_ROW_LENGTH. Default: 0 (the width).
    pub pack_row_length: i32,
    /// GL_PACK_SKIP_ROWS. Default: 0.
    pub pack_skip_rows: i32,
    /// GL_PACK_SKIP_PIXELS. Default: 0.
    pub pack_skip_pixels: i32,
    /// GL_UNPACK_ALIGNMENT (1, 2, 4 or 8). Default: 4.
    pub unpack_alignment: i32,
    /// GL_UNPACK_ROW_LENGTH. Default: 0.
    pub unpack_row_length: i32,
    /// GL_UNPACK_SKIP_ROWS. Default: 0.
    pub unpack_skip_rows: i32,
    /// GL_UNPACK_SKIP_PIXELS. Default: 0.
    pub unpack_skip_pixels: i32,
    /// GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST.
    pub flags: [bool; 4],
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore {
            pack_alignment: 4,
            pack_row_length: 0,
            pack_skip_rows: 0,
            pack_skip_pixels: 0,
            unpack_alignment: 4,
            unpack_row_length: 0,
            unpack_skip_rows: 0,
            unpack_skip_pixels: 0,
            flags: [false; 4],
        }
    }
}

impl PixelStore {
    /// glPixelStorei: GL_INVALID_ENUM for an unknown name, GL_INVALID_VALUE for a negative
    /// value or an alignment other than 1, 2, 4, 8.
    pub fn set(&mut self, pname: GLenum, value: i32) -> GlResult {
        let alignment = |v: i32| {
            if matches!(v, 1 | 2 | 4 | 8) {
                Ok(v)
            } else {
                Err(GlError::InvalidValue)
            }
        };
        let count = |v: i32| {
            if v < 0 {
                Err(GlError::InvalidValue)
            } else {
                Ok(v)
            }
        };
        match pname {
            GL_PACK_ALIGNMENT => self.pack_alignment = alignment(value)?,
            GL_UNPACK_ALIGNMENT => self.unpack_alignment = alignment(value)?,
            GL_PACK_ROW_LENGTH => self.pack_row_length = count(value)?,
            GL_PACK_SKIP_ROWS => self.pack_skip_rows = count(value)?,
            GL_PACK_SKIP_PIXELS => self.pack_skip_pixels = count(value)?,
            GL_UNPACK_ROW_LENGTH => self.unpack_row_length = count(value)?,
            GL_UNPACK_SKIP_ROWS => self.unpack_skip_rows = count(value)?,
            GL_UNPACK_SKIP_PIXELS => self.unpack_skip_pixels = count(value)?,
            GL_PACK_SWAP_BYTES => self.flags[0] = value != 0,
            GL_PACK_LSB_FIRST => self.flags[1] = value != 0,
            GL_UNPACK_SWAP_BYTES => self.flags[2] = value != 0,
            GL_UNPACK_LSB_FIRST => self.flags[3] = value != 0,
            _ => return Err(GlError::InvalidEnum),
        }
        Ok(())
    }

    /// The value of a pixel-store parameter, for glGet.
    pub fn get(&self, pname: GLenum) -> Option<i64> {
        Some(match pname {
            GL_PACK_ALIGNMENT => self.pack_alignment,
            GL_UNPACK_ALIGNMENT => self.unpack_alignment,
            GL_PACK_ROW_LENGTH => self.pack_row_length,
            GL_PACK_SKIP_ROWS => self.pack_skip_rows,
            GL_PACK_SKIP_PIXELS => self.pack_skip_pixels,
            GL_UNPACK_ROW_LENGTH => self.unpack_row_length,
            GL_UNPACK_SKIP_ROWS => self.unpack_skip_rows,
            GL_UNPACK_SKIP_PIXELS => self.unpack_skip_pixels,
            GL_PACK_SWAP_BYTES => self.flags[0] as i32,
            GL_PACK_LSB_FIRST => self.flags[1] as i32,
            GL_UNPACK_SWAP_BYTES => self.flags[2] as i32,
            GL_UNPACK_LSB_FIRST => self.flags[3] as i32,
            _ => return None,
        } as i64)
    }
}

/// Which values a pixel holds, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    /// Colour channels by index (0 = R ... 3 = A); 4 is luminance (R + G + B, clamped).
    Color([u8; 4], usize),
    /// The depth value.
    Depth,
    /// The stencil value (0 without a stencil buffer).
    Stencil,
}

/// A validated glReadPixels call.
#[derive(Clone, Copy, Debug)]
pub struct Request {
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    source: Source,
    ty: GLenum,
    type_size: usize,
}

impl Request {
    /// Validates the arguments: GL_INVALID_ENUM for a bad format or type, GL_INVALID_VALUE
    /// for a negative size, GL_INVALID_OPERATION for depth or stencil without that buffer.
    pub fn new(
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        fb: &Framebuffer,
    ) -> GlResult<Request> {
        let source = match format {
            GL_RGBA => Source::Color([0, 1, 2, 3], 4),
            GL_RGB => Source::Color([0, 1, 2, 0], 3),
            GL_BGRA => Source::Color([2, 1, 0, 3], 4),
            GL_BGR => Source::Color([2, 1, 0, 0], 3),
            GL_RED => Source::Color([0; 4], 1),
            GL_GREEN => Source::Color([1; 4], 1),
            GL_BLUE => Source::Color([2; 4], 1),
            GL_ALPHA => Source::Color([3; 4], 1),
            GL_LUMINANCE => Source::Color([4; 4], 1),
            GL_LUMINANCE_ALPHA => Source::Color([4, 3, 0, 0], 2),
            GL_DEPTH_COMPONENT => Source::Depth,
            GL_STENCIL_INDEX => Source::Stencil,
            GL_COLOR_INDEX => return Err(GlError::InvalidOperation),
            _ => return Err(GlError::InvalidEnum),
        };
        let type_size = match ty {
            GL_UNSIGNED_BYTE | GL_BYTE => 1,
            GL_UNSIGNED_SHORT | GL_SHORT => 2,
            GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
            _ => return Err(GlError::InvalidEnum),
        };
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        if source == Source::Depth && fb.depth_bits() == 0 {
            return Err(GlError::InvalidOperation);
        }
        if source == Source::Stencil && ty == GL_FLOAT {
            return Err(GlError::InvalidOperation);
        }
        Ok(Request {
            x,
            y,
            width,
            height,
            source,
            ty,
            type_size,
        })
    }

    fn components(&self) -> usize {
        match self.source {
            Source::Color(_, n) => n,
            Source::Depth | Source::Stencil => 1,
        }
    }

    fn pixel_bytes(&self) -> usize {
        self.components() * self.type_size
    }

    fn stride(&self, ps: &PixelStore) -> usize {
        let row_pixels = if ps.pack_row_length > 0 {
            ps.pack_row_length as usize
        } else {
            self.width as usize
        };
        let bytes = row_pixels * self.pixel_bytes();
        let align = ps.pack_alignment as usize;
        if self.type_size >= align {
            bytes
        } else {
            bytes.div_ceil(align) * align
        }
    }

    /// Bytes the call writes into, from the start of the caller's buffer.
    pub fn len(&self, ps: &PixelStore) -> usize {
        if self.width == 0 || self.height == 0 {
            return 0;
        }
        let stride = self.stride(ps);
        (ps.pack_skip_rows as usize + self.height as usize - 1) * stride
            + (ps.pack_skip_pixels as usize + self.width as usize) * self.pixel_bytes()
    }

    /// Reads the pixels into `dst`; does nothing if `dst` is shorter than `len`.
    pub fn read(&self, fb: &Framebuffer, ps: &PixelStore, dst: &mut [u8]) {
        if dst.len() < self.len(ps) || self.width == 0 || self.height == 0 {
            return;
        }
        let stride = self.stride(ps);
        let pixel_bytes = self.pixel_bytes();
        let depth_bits = fb.depth_bits();
        for r in 0..self.height as usize {
            let gy = self.y as i64 + r as i64;
            let row = (ps.pack_skip_rows as usize + r) * stride;
            for c in 0..self.width as usize {
                let gx = self.x as i64 + c as i64;
                let (Ok(gx), Ok(gy)) = (i32::try_from(gx), i32::try_from(gy)) else {
                    continue;
                };
                let at = row + (ps.pack_skip_pixels as usize + c) * pixel_bytes;
                let out = &mut dst[at..at + pixel_bytes];
                match self.source {
                    Source::Color(map, n) => {
                        let Some(p) = fb.pixel(gx, gy) else { continue };
                        for (k, &ch) in map.iter().take(n).enumerate() {
                            let v = if ch == 4 {
                                (p[0] as u32 + p[1] as u32 + p[2] as u32).min(255) as u8
                            } else {
                                p[ch as usize]
                            };
                            write_unorm(&mut out[k * self.type_size..], self.ty, v as u32, 8);
                        }
                    }
                    Source::Depth => {
                        let Some(z) = fb.depth_at(gx, gy) else {
                            continue;
                        };
                        write_unorm(out, self.ty, z, depth_bits);
                    }
                    Source::Stencil => {
                        if fb.pixel(gx, gy).is_none() {
                            continue;
                        }
                        write_index(out, self.ty, fb.stencil_at(gx, gy).unwrap_or(0) as u32);
                    }
                }
            }
        }
    }
}

/// Replicates the top bits of a `bits`-bit value to fill `to` bits.
fn replicate(v: u32, bits: u32, to: u32) -> u64 {
    let mut out: u64 = 0;
    let mut filled = 0;
    while filled < to {
        out = (out << bits) | v as u64;
        filled += bits;
    }
    out >> (filled - to)
}

/// Writes a normalized value `v` of `bits` bits as one component of type `ty`.
fn write_unorm(out: &mut [u8], ty: GLenum, v: u32, bits: u32) {
    let max = ((1u64 << bits) - 1) as f32;
    let f = v as f32 * (1.0 / max);
    match ty {
        GL_UNSIGNED_BYTE => out[0] = replicate(v, bits, 8) as u8,
        GL_UNSIGNED_SHORT => {
            out[..2].copy_from_slice(&(replicate(v, bits, 16) as u16).to_ne_bytes())
        }
        GL_UNSIGNED_INT => out[..4].copy_from_slice(&(replicate(v, bits, 32) as u32).to_ne_bytes()),
        GL_FLOAT => out[..4].copy_from_slice(&f.to_ne_bytes()),
        GL_BYTE => out[0] = (f * 127.0).round() as i8 as u8,
        GL_SHORT => out[..2].copy_from_slice(&((f * 32767.0).round() as i16).to_ne_bytes()),
        _ => out[..4].copy_from_slice(&((f as f64 * 2147483647.0).round() as i32).to_ne_bytes()),
    }
}

/// Writes an index value (stencil) as type `ty`.
fn write_index(out: &mut [u8], ty: GLenum, v: u32) {
    match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => out[0] = v as u8,
        GL_UNSIGNED_SHORT | GL_SHORT => out[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
        _ => out[..4].copy_from_slice(&v.to_ne_bytes()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_bits_are_replicated_into_wider_types() {
        assert_eq!(replicate(0x800000, 24, 32), 0x80000080);
        assert_eq!(replicate(0xffffff, 24, 16), 0xffff);
        assert_eq!(replicate(0xab, 8, 16), 0xabab);
    }

    #[test]
    fn rows_are_padded_to_the_pack_alignment() {
        let fb = Framebuffer::new(3, 2, 24).unwrap();
        let r = Request::new(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, &fb).unwrap();
        let ps = PixelStore::default();
        // 9 bytes a row, padded to 12; the last row is not padded.
        assert_eq!(r.len(&ps), 12 + 9);
        let ps1 = PixelStore {
            pack_alignment: 1,
            ..PixelStore::default()
        };
        assert_eq!(r.len(&ps1), 18);
    }

    #[test]
    fn bad_arguments_are_refused() {
        let fb = Framebuffer::new(3, 2, 0).unwrap();
        let e = |f, t, w| Request::new(0, 0, w, 1, f, t, &fb).unwrap_err();
        assert_eq!(e(GL_RGBA, GL_LINES, 1), GlError::InvalidEnum);
        assert_eq!(e(GL_TRIANGLES, GL_FLOAT, 1), GlError::InvalidEnum);
        assert_eq!(e(GL_RGBA, GL_FLOAT, -1), GlError::InvalidValue);
        assert_eq!(
            e(GL_DEPTH_COMPONENT, GL_FLOAT, 1),
            GlError::InvalidOperation
        );
    }
}
