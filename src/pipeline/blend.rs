//! Blending (GL 1.5 §4.1.8), as llvmpipe blends into 8-bit colour buffers: in unsigned
//! normalized 8-bit arithmetic after the fragment colour has been converted to 8 bits
//! (`lp_bld_blend_aos.c`, `lp_bld_blend.c`, `lp_bld_arit.c`).
//!
//! - A product of two 8-bit values is (t + (t >> 8) + 128) >> 8 with t = a·b
//!   (`lp_build_mul_norm`): a·b / 255 rounded, except that a few products just above a
//!   half round down (152 · 229 gives 136, not 137), as in Mesa; sums and differences
//!   saturate.
//! - Both terms are always computed and summed, complementary factors included
//!   (measured: 22.3.6 does not use the single-interpolation shortcut newer llvmpipe
//!   applies to GL_SRC_ALPHA with GL_ONE_MINUS_SRC_ALPHA; its results would differ by one).

use crate::consts::*;
use crate::types::GLenum;

/// A blend factor, numbered as gallium numbers them (`PIPE_BLENDFACTOR_*`): the inverse
/// of factor f is f ^ 0x10.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Factor(u8);

impl Factor {
    /// The factor of a GL blend-function enum, or None.
    pub fn from_gl(f: GLenum) -> Option<Factor> {
        Some(Factor(match f {
            GL_ONE => 0x01,
            GL_SRC_COLOR => 0x02,
            GL_SRC_ALPHA => 0x03,
            GL_DST_ALPHA => 0x04,
            GL_DST_COLOR => 0x05,
            GL_SRC_ALPHA_SATURATE => 0x06,
            GL_CONSTANT_COLOR => 0x07,
            GL_CONSTANT_ALPHA => 0x08,
            GL_ZERO => 0x11,
            GL_ONE_MINUS_SRC_COLOR => 0x12,
            GL_ONE_MINUS_SRC_ALPHA => 0x13,
            GL_ONE_MINUS_DST_ALPHA => 0x14,
            GL_ONE_MINUS_DST_COLOR => 0x15,
            GL_ONE_MINUS_CONSTANT_COLOR => 0x17,
            GL_ONE_MINUS_CONSTANT_ALPHA => 0x18,
            _ => return None,
        }))
    }

    /// The factor's four channels for source `s`, destination `d` and constant `c`.
    fn value(self, s: [u8; 4], d: [u8; 4], c: [u8; 4]) -> [u8; 4] {
        let splat = |v: u8| [v; 4];
        let base = match self.0 & 0x0f {
            0x01 => splat(255),
            0x02 => s,
            0x03 => splat(s[3]),
            0x04 => splat(d[3]),
            0x05 => d,
            0x06 => {
                let f = s[3].min(255 - d[3]);
                [f, f, f, 255]
            }
            0x07 => c,
            0x08 => splat(c[3]),
            _ => splat(255),
        };
        if self.0 & 0x10 != 0 {
            // ZERO is the inverse of ONE.
            base.map(|v| 255 - v)
        } else {
            base
        }
    }
}

/// The blend equation (glBlendEquation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Equation {
    /// GL_FUNC_ADD
    Add,
    /// GL_FUNC_SUBTRACT
    Subtract,
    /// GL_FUNC_REVERSE_SUBTRACT
    ReverseSubtract,
    /// GL_MIN
    Min,
    /// GL_MAX
    Max,
}

impl Equation {
    /// The equation of a GL enum, or None.
    pub fn from_gl(e: GLenum) -> Option<Equation> {
        Some(match e {
            GL_FUNC_ADD => Equation::Add,
            GL_FUNC_SUBTRACT => Equation::Subtract,
            GL_FUNC_REVERSE_SUBTRACT => Equation::ReverseSubtract,
            GL_MIN => Equation::Min,
            GL_MAX => Equation::Max,
            _ => return None,
        })
    }
}

/// What a batch blends with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Blend {
    /// The source factor.
    pub src: Factor,
    /// The destination factor.
    pub dst: Factor,
    /// The equation.
    pub equation: Equation,
    /// GL_BLEND_COLOR in 8 bits.
    pub constant: [u8; 4],
}

/// a·b / 255 as llvmpipe's normalized 8-bit multiply computes it (see the module doc).
#[inline]
fn mul(a: u8, b: u8) -> u8 {
    let t = a as u32 * b as u32;
    ((t + (t >> 8) + 0x80) >> 8) as u8
}

impl Blend {
    /// The blended colour of source `s` over destination `d`.
    #[inline]
    pub fn apply(&self, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
        let c = self.constant;
        let (fs, fd) = (self.src.value(s, d, c), self.dst.value(s, d, c));
        std::array::from_fn(|k| {
            let (a, b) = (mul(s[k], fs[k]), mul(d[k], fd[k]));
            match self.equation {
                Equation::Add => a.saturating_add(b),
                Equation::Subtract => a.saturating_sub(b),
                Equation::ReverseSubtract => b.saturating_sub(a),
                Equation::Min => s[k].min(d[k]),
                Equation::Max => s[k].max(d[k]),
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalized_multiply_is_off_by_at_most_half_a_level_and_exact_at_the_ends() {
        for a in 0..=255u32 {
            assert_eq!(mul(a as u8, 0), 0);
            assert_eq!(mul(a as u8, 255) as u32, a);
            for b in 0..=255u32 {
                let exact = (a * b) as f64 / 255.0;
                let got = mul(a as u8, b as u8) as f64;
                // Half a level, plus the 0.002 by which the formula's rounding of a
                // product just above a half falls the other way (152 · 229 / 255 =
                // 136.502 gives 136: 0.502 off).
                assert!((got - exact).abs() <= 0.503, "{a} * {b} = {got}, {exact}");
            }
        }
        // The rounding llvmpipe's formula gives where exact rounding would go up.
        assert_eq!(mul(152, 229), 136);
    }

    #[test]
    fn one_zero_writes_the_source_and_zero_one_keeps_the_destination() {
        let f = |a, b| Blend {
            src: Factor::from_gl(a).unwrap(),
            dst: Factor::from_gl(b).unwrap(),
            equation: Equation::Add,
            constant: [0; 4],
        };
        let (s, d) = ([10, 200, 30, 90], [250, 5, 128, 40]);
        assert_eq!(f(GL_ONE, GL_ZERO).apply(s, d), s);
        assert_eq!(f(GL_ZERO, GL_ONE).apply(s, d), d);
        assert_eq!(f(GL_ONE, GL_ONE).apply(s, d), [255, 205, 158, 130]);
    }
}
