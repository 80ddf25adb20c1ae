//! The glGet table: which `pname`s litgl answers and with what (GL 1.5 §6.2, tables 6.4
//! onwards), for the state implemented. Limits are Mesa 22.3 llvmpipe's where the
//! specification gives only a minimum (mesa-behavior.md §9).

use crate::consts::*;
use crate::context::Context;
use crate::enums::Capability;
use crate::error::{GlError, GlResult};
use crate::framebuffer::MAX_DIMENSION;
use crate::query::QueryValue;
use crate::state::transform::{MAX_MATRIX_STACK_DEPTH, MAX_TEXTURE_STACK_DEPTH};
use crate::types::GLenum;

/// The range of point sizes and line widths (GL_POINT_SIZE_RANGE, GL_LINE_WIDTH_RANGE,
/// GL_ALIASED_*): 1 to 255, as llvmpipe reports.
pub const WIDTH_RANGE: [f32; 2] = [1.0, 255.0];

/// The values of `pname` in `ctx`; GL_INVALID_ENUM for a name litgl does not know.
pub fn query(ctx: &Context, pname: GLenum) -> GlResult<QueryValue> {
    let s = ctx.state();
    let fb = ctx.framebuffer();
    let t = &s.transform;
    if let Ok(cap) = Capability::try_from(pname) {
        return Ok(QueryValue::bools(&[s.enabled(cap)]));
    }
    if let Some(v) = ctx.query_lighting(pname) {
        return v;
    }
    if let Some(v) = ctx.query_arrays(pname) {
        return Ok(v);
    }
    if let Some(v) = ctx.query_eval(pname) {
        return Ok(v);
    }
    if let Some(v) = ctx.query_lists(pname) {
        return Ok(v);
    }
    if let Some(v) = ctx.query_raster(pname) {
        return Ok(v);
    }
    if let Some(v) = ctx.pixel_store_state().get(pname) {
        return Ok(QueryValue::ints(&[v]));
    }
    let ints = |v: &[i64]| Ok(QueryValue::ints(v));
    let enum_ = |v: GLenum| Ok(QueryValue::ints(&[v as i64]));
    let matrix = |m: &glam::Mat4| Ok(QueryValue::floats(&m.to_cols_array()));
    let config = ctx.config();
    match pname {
        GL_MATRIX_MODE => enum_(t.matrix_mode.raw()),
        GL_LINE_STIPPLE_PATTERN => ints(&[s.raster.stipple_pattern as i64]),
        GL_BLEND_SRC => enum_(s.color.blend_func[0]),
        GL_ZOOM_X => Ok(QueryValue::floats(&[ctx.zoom()[0]])),
        GL_ZOOM_Y => Ok(QueryValue::floats(&[ctx.zoom()[1]])),
        GL_STENCIL_FUNC => enum_(s.stencil.func.raw()),
        GL_ALPHA_TEST_FUNC => enum_(s.color.alpha_func.raw()),
        GL_FOG_MODE => enum_(s.fog.mode),
        GL_FOG_DENSITY => Ok(QueryValue::floats(&[s.fog.density])),
        GL_FOG_START => Ok(QueryValue::floats(&[s.fog.start])),
        GL_FOG_END => Ok(QueryValue::floats(&[s.fog.end])),
        GL_FOG_INDEX => Ok(QueryValue::floats(&[s.fog.index])),
        GL_FOG_COLOR => Ok(QueryValue::normalized(&s.fog.color.to_array())),
        GL_ALPHA_TEST_REF => Ok(QueryValue::normalized(&[s.color.alpha_ref])),
        GL_STENCIL_REF => ints(&[s.stencil.reference as i64]),
        GL_STENCIL_VALUE_MASK => ints(&[s.stencil.value_mask as i64]),
        GL_STENCIL_FAIL => enum_(s.stencil.ops[0]),
        GL_STENCIL_PASS_DEPTH_FAIL => enum_(s.stencil.ops[1]),
        GL_STENCIL_PASS_DEPTH_PASS => enum_(s.stencil.ops[2]),
        GL_STENCIL_WRITEMASK => ints(&[s.stencil.write_mask as i64]),
        GL_STENCIL_CLEAR_VALUE => ints(&[s.stencil.clear as i64]),
        GL_BLEND_DST => enum_(s.color.blend_func[1]),
        GL_BLEND_EQUATION => enum_(s.color.blend_equation),
        GL_BLEND_COLOR => Ok(QueryValue::normalized(&s.color.blend_color.to_array())),
        GL_LINE_STIPPLE_REPEAT => ints(&[s.raster.stipple_repeat as i64]),
        GL_MODELVIEW_MATRIX => matrix(t.modelview.top()),
        GL_PROJECTION_MATRIX => matrix(t.projection.top()),
        GL_TEXTURE_MATRIX => matrix(t.texture.top()),
        GL_MODELVIEW_STACK_DEPTH => ints(&[t.modelview.depth() as i64]),
        GL_PROJECTION_STACK_DEPTH => ints(&[t.projection.depth() as i64]),
        GL_TEXTURE_STACK_DEPTH => ints(&[t.texture.depth() as i64]),
        GL_MAX_MODELVIEW_STACK_DEPTH | GL_MAX_PROJECTION_STACK_DEPTH => {
            ints(&[MAX_MATRIX_STACK_DEPTH as i64])
        }
        GL_MAX_TEXTURE_STACK_DEPTH => ints(&[MAX_TEXTURE_STACK_DEPTH as i64]),
        GL_VIEWPORT => {
            let v = t.viewport;
            ints(&[v.x as i64, v.y as i64, v.width as i64, v.height as i64])
        }
        GL_MAX_VIEWPORT_DIMS => ints(&[MAX_DIMENSION as i64, MAX_DIMENSION as i64]),
        GL_DEPTH_RANGE => Ok(QueryValue::new(
            crate::query::ValueKind::Normalized,
            &[t.depth_range.near, t.depth_range.far],
        )),
        GL_CURRENT_COLOR => Ok(QueryValue::normalized(&s.current.color.to_array())),
        GL_CURRENT_NORMAL => Ok(QueryValue::floats(&s.current.normal.to_array())),
        GL_SHADE_MODEL => enum_(s.raster.shade_model.raw()),
        GL_POINT_SIZE => Ok(QueryValue::floats(&[s.raster.point_size])),
        GL_LINE_WIDTH => Ok(QueryValue::floats(&[s.raster.line_width])),
        GL_POINT_SIZE_RANGE
        | GL_LINE_WIDTH_RANGE
        | GL_ALIASED_POINT_SIZE_RANGE
        | GL_ALIASED_LINE_WIDTH_RANGE => Ok(QueryValue::floats(&WIDTH_RANGE)),
        GL_POINT_SIZE_GRANULARITY | GL_LINE_WIDTH_GRANULARITY => Ok(QueryValue::floats(&[0.1])),
        GL_DEPTH_FUNC => enum_(s.depth.func.raw()),
        GL_DEPTH_WRITEMASK => Ok(QueryValue::bools(&[s.depth.write_mask])),
        GL_DEPTH_CLEAR_VALUE => Ok(QueryValue::new(
            crate::query::ValueKind::Normalized,
            &[s.depth.clear],
        )),
        GL_COLOR_CLEAR_VALUE => Ok(QueryValue::normalized(&s.color.clear_color.to_array())),
        GL_COLOR_WRITEMASK => Ok(QueryValue::bools(&s.color.color_mask)),
        GL_SCISSOR_BOX => {
            let b = s.color.scissor.map(|v| v as i64);
            ints(&b)
        }
        GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => ints(&[8]),
        GL_DEPTH_BITS => ints(&[config.depth_bits as i64]),
        GL_STENCIL_BITS => ints(&[config.stencil_bits as i64]),
        GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
            ints(&[config.accum_bits as i64])
        }
        GL_INDEX_BITS | GL_AUX_BUFFERS => ints(&[0]),
        GL_SUBPIXEL_BITS => ints(&[8]),
        GL_DOUBLEBUFFER | GL_STEREO | GL_INDEX_MODE => Ok(QueryValue::bools(&[false])),
        GL_RGBA_MODE => Ok(QueryValue::bools(&[true])),
        GL_DRAW_BUFFER | GL_READ_BUFFER => enum_(GL_FRONT),
        GL_MAX_LIGHTS => ints(&[crate::state::lighting::MAX_LIGHTS as i64]),
        GL_MAX_CLIP_PLANES => ints(&[8]),
        GL_PERSPECTIVE_CORRECTION_HINT => enum_(s.hints.perspective_correction.raw()),
        GL_POINT_SMOOTH_HINT => enum_(s.hints.point_smooth.raw()),
        GL_LINE_SMOOTH_HINT => enum_(s.hints.line_smooth.raw()),
        GL_POLYGON_SMOOTH_HINT => enum_(s.hints.polygon_smooth.raw()),
        GL_FOG_HINT => enum_(s.hints.fog.raw()),
        GL_PHONG_HINT_WIN => enum_(s.hints.phong.raw()),
        GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => ints(&[3000]),
        _ => {
            let _ = fb;
            Err(GlError::InvalidEnum)
        }
    }
}
