//! Per-fragment operations (GL 1.5 chapter 4): the scissor (as a rectangle the rasterizer
//! never leaves), the depth test, and the colour write with its mask.
//!
//! Conversions follow Mesa llvmpipe: a colour becomes 8 bits by clamping to [0, 1] and
//! rounding c·255 to nearest-even in float; a window z becomes a depth value by rounding
//! z·(2^bits − 1) to nearest-even in float.

use crate::enums::DepthFunc;
use crate::framebuffer::{Framebuffer, PixelRect};
use crate::state::State;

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
}

impl FragmentState {
    /// Reads the fragment state from `state` for drawing into `fb`.
    pub fn new(state: &State, fb: &Framebuffer) -> FragmentState {
        let has_depth = fb.depth_bits() > 0;
        FragmentState {
            clip_rect: super::clip_rect(state, fb),
            depth_func: (state.depth.test && has_depth).then_some(state.depth.func),
            depth_write: state.depth.write_mask,
            depth_max: fb.depth_max() as f32,
            color_mask: state.color.color_mask,
        }
    }
}

/// A colour channel in [0, 1] as 8 bits: clamp, then round to nearest-even in float
/// (Mesa llvmpipe's float-to-unorm8 conversion; NaN becomes 0).
#[inline]
pub fn unorm8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

/// An RGBA colour as 8-bit channels.
#[inline]
pub fn unorm8x4(c: [f32; 4]) -> [u8; 4] {
    [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
}

/// A window z as a depth value of a buffer whose largest value is `max`, clamped to
/// [0, 1] first (NaN becomes 0). 24 bits: z·(2^24 − 1) rounded to nearest-even in float;
/// 16 bits: llvmpipe's conversion, z·(1 − 2^-16) + 128 in float, whose low 16 mantissa
/// bits are the value (round-to-nearest-even of z·65535.99...).
#[inline]
pub fn quantize_depth(z: f32, max: f32) -> u32 {
    let z = if z > 0.0 { z.min(1.0) } else { 0.0 };
    if max == 65535.0 {
        let t = z * (1.0 - 1.0 / 65536.0) + 128.0;
        t.to_bits() & 0xffff
    } else {
        (z * max).round_ties_even() as u32
    }
}

/// Where fragments go: the framebuffer's planes and the operations applied on the way.
pub struct Target<'a> {
    color: &'a mut [[u8; 4]],
    depth: &'a mut [u32],
    width: usize,
    height: i32,
    /// The fragment operations.
    pub state: FragmentState,
}

impl<'a> Target<'a> {
    /// A target writing into `fb` with `state`.
    pub fn new(fb: &'a mut Framebuffer, state: &FragmentState) -> Target<'a> {
        let width = fb.width() as usize;
        let height = fb.height();
        let (color, depth) = fb.planes_mut();
        Target {
            color,
            depth,
            width,
            height,
            state: *state,
        }
    }

    /// The framebuffer's height in pixels.
    #[inline]
    pub fn height(&self) -> i32 {
        self.height
    }

    /// The rectangle fragments may land in.
    #[inline]
    pub fn clip_rect(&self) -> PixelRect {
        self.state.clip_rect
    }

    /// The storage index of pixel (x, y); the caller keeps (x, y) inside `clip_rect`.
    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        y as usize * self.width + x as usize
    }

    /// The depth test at `index` for window depth `z`: returns whether the fragment
    /// survives, and writes its depth when it does and the mask allows.
    #[inline]
    pub fn depth_test(&mut self, index: usize, z: f32) -> bool {
        let Some(func) = self.state.depth_func else {
            return true;
        };
        let q = quantize_depth(z, self.state.depth_max);
        if !func.passes(q, self.depth[index]) {
            return false;
        }
        if self.state.depth_write {
            self.depth[index] = q;
        }
        true
    }

    /// Writes a fragment's colour at `index`, honouring the colour mask.
    #[inline]
    pub fn write_color(&mut self, index: usize, c: [u8; 4]) {
        let m = self.state.color_mask;
        if m == [true; 4] {
            self.color[index] = c;
        } else {
            let px = &mut self.color[index];
            for i in 0..4 {
                if m[i] {
                    px[i] = c[i];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
