//! Vertex processing: object space → clip space, the clip test, the perspective divide and
//! viewport mapping, and the vertex colour.
//!
//! The arithmetic follows what Mesa's fixed-function vertex program compiles to on
//! llvmpipe (`ffvertex_prog.c`, then `draw_llvm.c`): the position is a chain of fused
//! multiply-adds over the columns of P×MV, and the window position is
//! fma(x·(1/w), scale, translate). Vertex colours are clamped to [0, 1] here, before any
//! interpolation, as Mesa clamps vertex colours in compatibility contexts.

use glam::Vec4;

use super::DrawState;
use super::assembly::BatchVertex;
use super::viewport::WinVertex;

/// A vertex after vertex processing: clip coordinates, the clip test's outcome, and
/// window coordinates with the colour.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShadedVertex {
    /// Clip-space position (x, y, z, w).
    pub clip: [f32; 4],
    /// One bit per clip plane the vertex is outside of (see `clip::PLANES`); 0 inside.
    pub clip_mask: u8,
    /// Window position (valid when `clip_mask` is 0) and colour.
    pub win: WinVertex,
}

/// `m · v` as Mesa's vertex program computes it: column 0 times x, then fused
/// multiply-adds of columns 1, 2 and 3.
#[inline]
pub fn transform_point(m: &glam::Mat4, v: Vec4) -> [f32; 4] {
    let c = [m.x_axis, m.y_axis, m.z_axis, m.w_axis];
    let mut out = [0.0f32; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let mut r = c[0][i] * v.x;
        r = c[1][i].mul_add(v.y, r);
        r = c[2][i].mul_add(v.z, r);
        r = c[3][i].mul_add(v.w, r);
        *o = r;
    }
    out
}

/// The clip test of Mesa's draw module: bit i set when the vertex is outside plane i of
/// `clip::PLANES` (right, left, top, bottom, near, far). NaN compares false, so a NaN
/// coordinate sets no bit; such vertices are dropped later, at rasterization.
#[inline]
pub fn clip_mask(c: &[f32; 4]) -> u8 {
    let [x, y, z, w] = *c;
    (x > w) as u8
        | ((x < -w) as u8) << 1
        | ((y > w) as u8) << 2
        | ((y < -w) as u8) << 3
        | ((z < -w) as u8) << 4
        | ((z > w) as u8) << 5
}

/// Transforms `vertices` and appends the results to `out`.
pub fn shade_vertices(ds: &DrawState, vertices: &[BatchVertex], out: &mut Vec<ShadedVertex>) {
    out.reserve(vertices.len());
    for v in vertices {
        let clip = transform_point(&ds.mvp, v.position);
        let color = v.color.clamp(Vec4::ZERO, Vec4::ONE).to_array();
        out.push(ShadedVertex {
            clip,
            clip_mask: clip_mask(&clip),
            win: ds.viewport.to_window(&clip, color),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn transform_point_applies_columns() {
        let m = glam::Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(
            transform_point(&m, Vec4::new(1.0, 1.0, 1.0, 1.0)),
            [2.0, 3.0, 4.0, 1.0]
        );
    }
}
