//! The server attribute stack (GL 1.5 §6.1.14): glPushAttrib and glPopAttrib, for every
//! attribute group of the state litgl implements (table 6.x's "attribute" column). The
//! groups of state litgl does not have yet (fog, stencil, texture, evaluators, pixel
//! modes, accumulation) are accepted and save nothing.

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::enums::Capability;
use crate::error::GlError;
use crate::state::State;
use crate::types::GLbitfield;

/// GL_MAX_ATTRIB_STACK_DEPTH (Mesa's MAX_ATTRIB_STACK_DEPTH).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// Every capability glEnable knows, for GL_ENABLE_BIT.
const CAPABILITIES: [Capability; 34] = [
    Capability::DepthTest,
    Capability::ScissorTest,
    Capability::Dither,
    Capability::CullFace,
    Capability::Lighting,
    Capability::Normalize,
    Capability::RescaleNormal,
    Capability::ColorMaterial,
    Capability::Light0,
    Capability::Light1,
    Capability::Light2,
    Capability::Light3,
    Capability::Light4,
    Capability::Light5,
    Capability::Light6,
    Capability::Light7,
    Capability::PointSmooth,
    Capability::LineSmooth,
    Capability::PolygonSmooth,
    Capability::PolygonOffsetPoint,
    Capability::PolygonOffsetLine,
    Capability::PolygonOffsetFill,
    Capability::LineStipple,
    Capability::PolygonStipple,
    Capability::Blend,
    Capability::StencilTest,
    Capability::AlphaTest,
    Capability::Fog,
    Capability::ClipPlane0,
    Capability::ClipPlane1,
    Capability::ClipPlane2,
    Capability::ClipPlane3,
    Capability::ClipPlane4,
    Capability::ClipPlane5,
];

/// One entry of the attribute stack: the groups saved and the state they were saved from.
#[derive(Clone, Debug)]
pub struct SavedAttribs {
    mask: GLbitfield,
    state: Box<State>,
    list_base: u32,
    zoom: [f32; 2],
    eval: super::eval::EvalAttribs,
}

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        record!(self, Command::PushAttrib(mask));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            self.error(GlError::StackOverflow);
            return;
        }
        self.attrib_stack.push(SavedAttribs {
            mask,
            state: Box::new(self.state.clone()),
            list_base: self.lists.base(),
            zoom: self.zoom,
            eval: self.eval.attribs,
        });
    }

    /// glPopAttrib: restores the groups the matching glPushAttrib saved.
    pub fn pop_attrib(&mut self) {
        record!(self, Command::PopAttrib);
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        let Some(saved) = self.attrib_stack.pop() else {
            self.error(GlError::StackUnderflow);
            return;
        };
        self.flush_vertices();
        let (m, old) = (saved.mask, &*saved.state);
        let s = &mut self.state;
        let has = |bit: GLbitfield| m & bit != 0;
        if has(GL_CURRENT_BIT) {
            s.current = old.current;
        }
        if has(GL_POINT_BIT) {
            s.raster.point_size = old.raster.point_size;
            s.raster.point_smooth = old.raster.point_smooth;
        }
        if has(GL_LINE_BIT) {
            s.raster.line_width = old.raster.line_width;
            s.raster.line_smooth = old.raster.line_smooth;
            s.raster.line_stipple = old.raster.line_stipple;
            s.raster.stipple_repeat = old.raster.stipple_repeat;
            s.raster.stipple_pattern = old.raster.stipple_pattern;
        }
        if has(GL_POLYGON_BIT) {
            let (r, o) = (&mut s.raster, &old.raster);
            r.cull_enabled = o.cull_enabled;
            r.cull_face = o.cull_face;
            r.front_face = o.front_face;
            r.polygon_mode = o.polygon_mode;
            r.offset_factor = o.offset_factor;
            r.offset_units = o.offset_units;
            r.offset_enabled = o.offset_enabled;
            r.polygon_smooth = o.polygon_smooth;
            r.polygon_stipple = o.polygon_stipple;
        }
        if has(GL_POLYGON_STIPPLE_BIT) {
            s.raster.stipple = old.raster.stipple;
        }
        if has(GL_LIGHTING_BIT) {
            // GL_NORMALIZE and GL_RESCALE_NORMAL belong to the transform group.
            let keep = (s.lighting.normalize, s.lighting.rescale_normal);
            s.lighting = old.lighting.clone();
            (s.lighting.normalize, s.lighting.rescale_normal) = keep;
            s.raster.shade_model = old.raster.shade_model;
        }
        if has(GL_DEPTH_BUFFER_BIT) {
            s.depth = old.depth;
        }
        if has(GL_FOG_BIT) {
            s.fog = old.fog;
        }
        if has(GL_STENCIL_BUFFER_BIT) {
            s.stencil = old.stencil;
        }
        if has(GL_VIEWPORT_BIT) {
            s.transform.viewport = old.transform.viewport;
            s.transform.depth_range = old.transform.depth_range;
        }
        if has(GL_TRANSFORM_BIT) {
            s.transform.matrix_mode = old.transform.matrix_mode;
            s.transform.clip_planes = old.transform.clip_planes;
            s.transform.clip_enabled = old.transform.clip_enabled;
            s.lighting.normalize = old.lighting.normalize;
            s.lighting.rescale_normal = old.lighting.rescale_normal;
        }
        if has(GL_COLOR_BUFFER_BIT) {
            s.color.clear_color = old.color.clear_color;
            s.color.color_mask = old.color.color_mask;
            s.color.dither = old.color.dither;
            s.color.blend = old.color.blend;
            s.color.blend_func = old.color.blend_func;
            s.color.blend_equation = old.color.blend_equation;
            s.color.blend_color = old.color.blend_color;
            s.color.alpha_test = old.color.alpha_test;
            s.color.alpha_func = old.color.alpha_func;
            s.color.alpha_ref = old.color.alpha_ref;
        }
        if has(GL_HINT_BIT) {
            s.hints = old.hints;
        }
        if has(GL_SCISSOR_BIT) {
            s.color.scissor_test = old.color.scissor_test;
            s.color.scissor = old.color.scissor;
        }
        if has(GL_ENABLE_BIT) {
            for cap in CAPABILITIES {
                *s.enable_flag(cap) = old.enabled(cap);
            }
        }
        if has(GL_EVAL_BIT) {
            self.eval.attribs = saved.eval;
        }
        if has(GL_ENABLE_BIT) {
            let e = &mut self.eval.attribs;
            e.map1_enabled = saved.eval.map1_enabled;
            e.map2_enabled = saved.eval.map2_enabled;
            e.auto_normal = saved.eval.auto_normal;
        }
        if has(GL_PIXEL_MODE_BIT) {
            self.zoom = saved.zoom;
        }
        if has(GL_LIST_BIT) {
            self.lists.set_base(saved.list_base);
        }
    }

    /// The depth of the attribute stack (GL_ATTRIB_STACK_DEPTH).
    pub fn attrib_depth(&self) -> usize {
        self.attrib_stack.len()
    }
}
