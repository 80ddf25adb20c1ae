//! The perspective divide and the viewport and depth-range mapping (GL 1.5 §2.11.1), into
//! storage orientation.
//!
//! Mesa's OSMesa framebuffer is a window-system buffer with y = 0 at the top, so gallium
//! maps the viewport with a negated y scale: y_s = y_ndc·(−h/2) + (H − (y + h/2)), H being
//! the framebuffer height (`st_atom_viewport.c`). Sub-pixel snapping and fill-rule ties are
//! decided in that orientation; doing the same here is what makes edges land on the same
//! pixels. Everything after this module works in storage coordinates (x right, y down).

use crate::state::{DepthRange, Viewport};

/// A vertex in window space, storage orientation. (repr(C): its fields in this order,
/// what `ShadedVertex`'s layout and its `bytemuck::Pod` rely on.)
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct WinVertex {
    /// Window x (pixels from the left edge).
    pub x: f32,
    /// Window y in storage orientation (pixels from the top edge).
    pub y: f32,
    /// Window z in [near, far] of the depth range.
    pub z: f32,
    /// 1 / w_clip, for perspective-correct interpolation.
    pub inv_w: f32,
    /// The vertex's attributes (colours, or normal and position for Phong shading), laid
    /// out as `super::slots` says. Only the slots below the draw's `DrawState::attrs` are
    /// read; those from it on may hold anything (a shaded vertex keeps there what an
    /// earlier batch wrote).
    pub attr: Attributes,
}

/// The number of attribute slots a vertex carries.
pub const MAX_ATTRS: usize = 17;

/// A vertex's attributes.
pub type Attributes = [f32; MAX_ATTRS];

impl WinVertex {
    /// Whether the position can be rasterized (no NaN or infinity in x, y and 1/w). The
    /// depth may be anything: a NaN depth (from the polygon offset of a degenerate
    /// triangle, say) is rasterized, and tested as depth 0, as llvmpipe does.
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.inv_w.is_finite()
    }
}

/// Scale and translation of the viewport mapping, in storage orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportTransform {
    /// Per-axis scale (x, y, z).
    pub scale: [f32; 3],
    /// Per-axis translation (x, y, z).
    pub translate: [f32; 3],
}

impl ViewportTransform {
    /// The mapping for `viewport` and `depth` in a framebuffer `fb_height` pixels high,
    /// computed in the precision Mesa uses (`_mesa_get_viewport_xform`).
    pub fn new(viewport: &Viewport, depth: &DepthRange, fb_height: i32) -> ViewportTransform {
        let half_w = 0.5f32 * viewport.width as f32;
        let half_h = 0.5f32 * viewport.height as f32;
        let ty = half_h + viewport.y as f32;
        ViewportTransform {
            scale: [half_w, -half_h, (0.5 * (depth.far - depth.near)) as f32],
            translate: [
                half_w + viewport.x as f32,
                fb_height as f32 - ty,
                (0.5 * (depth.near + depth.far)) as f32,
            ],
        }
    }

    /// Window coordinates of an unclipped vertex (`position_with`, with the emulated
    /// fused multiply-add), for the tests.
    #[cfg(test)]
    pub fn to_window(&self, clip: &[f32; 4], attr: Attributes) -> WinVertex {
        let mut w = WinVertex {
            attr,
            ..WinVertex::default()
        };
        self.position_with::<super::Emulated>(clip, &mut w);
        w
    }

    /// Writes the window position of an unclipped vertex into `w`, leaving its
    /// attributes as they are: the divide as a multiply by 1/w, then `F`'s fused
    /// multiply-add, as llvmpipe's generated vertex code does (`draw_llvm.c`).
    #[inline(always)]
    pub fn position_with<F: super::FusedMulAdd>(&self, clip: &[f32; 4], w: &mut WinVertex) {
        let oow = 1.0 / clip[3];
        w.x = F::fma(clip[0] * oow, self.scale[0], self.translate[0]);
        w.y = F::fma(clip[1] * oow, self.scale[1], self.translate[1]);
        w.z = F::fma(clip[2] * oow, self.scale[2], self.translate[2]);
        w.inv_w = oow;
    }

    /// Window coordinates of a vertex made by the clipper: Mesa's clip stage computes these
    /// in C, with a separate multiply and add (`draw_pipe_clip.c`).
    #[inline]
    pub fn to_window_clipped(&self, clip: &[f32; 4], attr: Attributes) -> WinVertex {
        let oow = 1.0 / clip[3];
        WinVertex {
            x: clip[0] * oow * self.scale[0] + self.translate[0],
            y: clip[1] * oow * self.scale[1] + self.translate[1],
            z: clip[2] * oow * self.scale[2] + self.translate[2],
            inv_w: oow,
            attr,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewport_maps_ndc_corners_to_storage_corners() {
        let vp = Viewport {
            x: 0,
            y: 0,
            width: 64,
            height: 32,
        };
        let t = ViewportTransform::new(&vp, &DepthRange::default(), 32);
        let lower_left = t.to_window(&[-1.0, -1.0, -1.0, 1.0], [0.0; MAX_ATTRS]);
        // GL's lower-left corner is storage row 32 (the bottom edge), depth 0.
        assert_eq!((lower_left.x, lower_left.y, lower_left.z), (0.0, 32.0, 0.0));
        let upper_right = t.to_window(&[1.0, 1.0, 1.0, 1.0], [0.0; MAX_ATTRS]);
        assert_eq!(
            (upper_right.x, upper_right.y, upper_right.z),
            (64.0, 0.0, 1.0)
        );
    }

    #[test]
    fn offset_viewport_in_a_taller_framebuffer() {
        let vp = Viewport {
            x: 10,
            y: 5,
            width: 20,
            height: 10,
        };
        let t = ViewportTransform::new(
            &vp,
            &DepthRange {
                near: 0.2,
                far: 0.8,
            },
            100,
        );
        let c = t.to_window(&[0.0, 0.0, 0.0, 1.0], [0.0; MAX_ATTRS]);
        // Centre of the viewport: x = 20, GL y = 10, storage y = 100 - 10 = 90, z = 0.5.
        assert_eq!((c.x, c.y, c.z), (20.0, 90.0, 0.5));
    }
}
