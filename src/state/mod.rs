//! What glGet can return, grouped the way the GL 1.5 state tables (§6.2) group it.
//!
//! Each group's `Default` holds the specification's initial values. Values derived from
//! this state for drawing (the combined matrix, the viewport transform) are computed by
//! `pipeline::DrawState` when a batch is drawn, never stored here.

pub mod lighting;
pub mod transform;

use glam::{Vec3A, Vec4};

use crate::types::GLenum;

use crate::enums::{
    Capability, CullFaceMode, DepthFunc, FrontFace, HintMode, PolygonMode, ShadeModel,
};

pub use lighting::LightingState;
pub use transform::{DepthRange, MatrixStack, TransformState, Viewport};

/// The current vertex attributes (GL 1.5 table 6.5): what glColor and glNormal set.
#[derive(Clone, Copy, Debug)]
pub struct CurrentState {
    /// GL_CURRENT_COLOR. Default: (1, 1, 1, 1). Stored unclamped.
    pub color: Vec4,
    /// GL_CURRENT_NORMAL. Default: (0, 0, 1).
    pub normal: Vec3A,
    /// The current raster position (glRasterPos).
    pub raster_pos: crate::context::RasterPosition,
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: Vec4::ONE,
            normal: Vec3A::Z,
            raster_pos: crate::context::RasterPosition::default(),
        }
    }
}

/// Point, line and polygon rasterization state (GL 1.5 tables 6.11-6.13).
#[derive(Clone, Copy, Debug)]
pub struct RasterState {
    /// GL_SHADE_MODEL. Default: GL_SMOOTH.
    pub shade_model: ShadeModel,
    /// GL_POINT_SIZE. Default: 1.
    pub point_size: f32,
    /// GL_LINE_WIDTH. Default: 1.
    pub line_width: f32,
    /// GL_POINT_SMOOTH. Default: off.
    pub point_smooth: bool,
    /// GL_LINE_SMOOTH. Default: off.
    pub line_smooth: bool,
    /// GL_POLYGON_SMOOTH. Default: off.
    pub polygon_smooth: bool,
    /// GL_CULL_FACE. Default: off.
    pub cull_enabled: bool,
    /// GL_CULL_FACE_MODE. Default: GL_BACK.
    pub cull_face: CullFaceMode,
    /// GL_FRONT_FACE. Default: GL_CCW.
    pub front_face: FrontFace,
    /// GL_POLYGON_MODE for front (0) and back (1) faces. Default: GL_FILL, GL_FILL.
    pub polygon_mode: [PolygonMode; 2],
    /// GL_POLYGON_OFFSET_FACTOR. Default: 0.
    pub offset_factor: f32,
    /// GL_POLYGON_OFFSET_UNITS. Default: 0.
    pub offset_units: f32,
    /// GL_POLYGON_OFFSET_POINT, _LINE, _FILL. Default: all off.
    pub offset_enabled: [bool; 3],
    /// GL_LINE_STIPPLE. Default: off.
    pub line_stipple: bool,
    /// GL_LINE_STIPPLE_REPEAT (1..=256). Default: 1.
    pub stipple_repeat: i32,
    /// GL_LINE_STIPPLE_PATTERN. Default: all ones.
    pub stipple_pattern: u16,
    /// GL_POLYGON_STIPPLE. Default: off.
    pub polygon_stipple: bool,
    /// The polygon stipple pattern: 32 rows from the bottom, bit 31 the leftmost pixel.
    /// Default: all ones.
    pub stipple: [u32; 32],
}

impl Default for RasterState {
    fn default() -> Self {
        RasterState {
            shade_model: ShadeModel::Smooth,
            point_size: 1.0,
            line_width: 1.0,
            point_smooth: false,
            line_smooth: false,
            polygon_smooth: false,
            cull_enabled: false,
            cull_face: CullFaceMode::Back,
            front_face: FrontFace::Ccw,
            polygon_mode: [PolygonMode::Fill; 2],
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_enabled: [false; 3],
            line_stipple: false,
            stipple_repeat: 1,
            stipple_pattern: 0xffff,
            polygon_stipple: false,
            stipple: [u32::MAX; 32],
        }
    }
}

/// The depth buffer's state (GL 1.5 tables 6.18, 6.19).
#[derive(Clone, Copy, Debug)]
pub struct DepthState {
    /// GL_DEPTH_TEST. Default: off.
    pub test: bool,
    /// GL_DEPTH_FUNC. Default: GL_LESS.
    pub func: DepthFunc,
    /// GL_DEPTH_WRITEMASK. Default: GL_TRUE.
    pub write_mask: bool,
    /// GL_DEPTH_CLEAR_VALUE, clamped to [0, 1]. Default: 1.
    pub clear: f64,
}

impl Default for DepthState {
    fn default() -> Self {
        DepthState {
            test: false,
            func: DepthFunc::Less,
            write_mask: true,
            clear: 1.0,
        }
    }
}

/// Fog (GL 1.5 §3.10, table 6.10).
#[derive(Clone, Copy, Debug)]
pub struct FogState {
    /// GL_FOG. Default: off.
    pub enabled: bool,
    /// GL_FOG_MODE. Default: GL_EXP.
    pub mode: GLenum,
    /// GL_FOG_DENSITY. Default: 1.
    pub density: f32,
    /// GL_FOG_START. Default: 0.
    pub start: f32,
    /// GL_FOG_END. Default: 1.
    pub end: f32,
    /// GL_FOG_COLOR, clamped to [0, 1]. Default: (0, 0, 0, 0).
    pub color: Vec4,
    /// GL_FOG_INDEX. Default: 0.
    pub index: f32,
}

impl Default for FogState {
    fn default() -> Self {
        FogState {
            enabled: false,
            mode: crate::consts::GL_EXP,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            index: 0.0,
        }
    }
}

/// The stencil test and buffer state (GL 1.5 tables 6.17, 6.18).
#[derive(Clone, Copy, Debug)]
pub struct StencilState {
    /// GL_STENCIL_TEST. Default: off.
    pub test: bool,
    /// GL_STENCIL_FUNC. Default: GL_ALWAYS.
    pub func: DepthFunc,
    /// GL_STENCIL_REF. Default: 0.
    pub reference: i32,
    /// GL_STENCIL_VALUE_MASK. Default: all ones.
    pub value_mask: u32,
    /// GL_STENCIL_FAIL, GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS.
    /// Default: GL_KEEP.
    pub ops: [GLenum; 3],
    /// GL_STENCIL_WRITEMASK. Default: all ones.
    pub write_mask: u32,
    /// GL_STENCIL_CLEAR_VALUE. Default: 0.
    pub clear: i32,
}

impl Default for StencilState {
    fn default() -> Self {
        use crate::consts::GL_KEEP;
        StencilState {
            test: false,
            func: DepthFunc::Always,
            reference: 0,
            value_mask: u32::MAX,
            ops: [GL_KEEP; 3],
            write_mask: u32::MAX,
            clear: 0,
        }
    }
}

/// The colour buffer's state (GL 1.5 table 6.19) and the scissor (table 6.17).
#[derive(Clone, Copy, Debug)]
pub struct ColorBufferState {
    /// GL_COLOR_CLEAR_VALUE, clamped to [0, 1]. Default: (0, 0, 0, 0).
    pub clear_color: Vec4,
    /// GL_COLOR_WRITEMASK (r, g, b, a). Default: all true.
    pub color_mask: [bool; 4],
    /// GL_DITHER. Default: on (it has no visible effect here, as in Mesa llvmpipe).
    pub dither: bool,
    /// GL_SCISSOR_TEST. Default: off.
    pub scissor_test: bool,
    /// GL_SCISSOR_BOX (x, y, width, height). Default: the window, set at first make-current.
    pub scissor: [i32; 4],
    /// GL_BLEND. Default: off.
    pub blend: bool,
    /// GL_BLEND_SRC and GL_BLEND_DST. Default: GL_ONE, GL_ZERO.
    pub blend_func: [GLenum; 2],
    /// GL_BLEND_EQUATION. Default: GL_FUNC_ADD.
    pub blend_equation: GLenum,
    /// GL_BLEND_COLOR, clamped to [0, 1]. Default: (0, 0, 0, 0).
    pub blend_color: Vec4,
    /// GL_ALPHA_TEST. Default: off.
    pub alpha_test: bool,
    /// GL_ALPHA_TEST_FUNC. Default: GL_ALWAYS.
    pub alpha_func: DepthFunc,
    /// GL_ALPHA_TEST_REF, clamped to [0, 1]. Default: 0.
    pub alpha_ref: f32,
}

impl Default for ColorBufferState {
    fn default() -> Self {
        ColorBufferState {
            clear_color: Vec4::ZERO,
            color_mask: [true; 4],
            dither: true,
            scissor_test: false,
            scissor: [0, 0, 0, 0],
            blend: false,
            blend_func: [crate::consts::GL_ONE, crate::consts::GL_ZERO],
            blend_equation: crate::consts::GL_FUNC_ADD,
            blend_color: Vec4::ZERO,
            alpha_test: false,
            alpha_func: DepthFunc::Always,
            alpha_ref: 0.0,
        }
    }
}

/// Hints (GL 1.5 table 6.37). They are recorded and returned; none changes the pixels.
#[derive(Clone, Copy, Debug)]
pub struct HintState {
    /// GL_PERSPECTIVE_CORRECTION_HINT. Default: GL_DONT_CARE.
    pub perspective_correction: HintMode,
    /// GL_POINT_SMOOTH_HINT. Default: GL_DONT_CARE.
    pub point_smooth: HintMode,
    /// GL_LINE_SMOOTH_HINT. Default: GL_DONT_CARE.
    pub line_smooth: HintMode,
    /// GL_POLYGON_SMOOTH_HINT. Default: GL_DONT_CARE.
    pub polygon_smooth: HintMode,
    /// GL_FOG_HINT. Default: GL_DONT_CARE.
    pub fog: HintMode,
    /// GL_PHONG_HINT_WIN. Default: GL_DONT_CARE.
    pub phong: HintMode,
}

impl Default for HintState {
    fn default() -> Self {
        HintState {
            perspective_correction: HintMode::DontCare,
            point_smooth: HintMode::DontCare,
            line_smooth: HintMode::DontCare,
            polygon_smooth: HintMode::DontCare,
            fog: HintMode::DontCare,
            phong: HintMode::DontCare,
        }
    }
}

/// All GL state of a context that glGet can return.
#[derive(Clone, Debug, Default)]
pub struct State {
    /// Matrices, viewport and depth range.
    pub transform: TransformState,
    /// Current colour and normal.
    pub current: CurrentState,
    /// Shading, point size, line width.
    pub raster: RasterState,
    /// Depth test, function, mask and clear value.
    pub depth: DepthState,
    /// Clear colour, colour mask, scissor.
    pub color: ColorBufferState,
    /// Hints.
    pub hints: HintState,
    /// Lights, materials and the light model.
    pub lighting: LightingState,
    /// The stencil test.
    pub stencil: StencilState,
    /// Fog.
    pub fog: FogState,
}

/// Maps each capability to the flag that holds it, once for shared and once for
/// exclusive access.
macro_rules! capability_flags {
    ($($cap:ident => $($field:ident).+ $([$index:expr])?),+ $(,)?) => {
        impl State {
            /// Whether `cap` is enabled (glIsEnabled).
            pub fn enabled(&self, cap: Capability) -> bool {
                match cap {
                    $(Capability::$cap => self.$($field).+ $([$index])?),+
                }
            }

            /// The flag of `cap`, for glEnable and glDisable.
            pub fn enable_flag(&mut self, cap: Capability) -> &mut bool {
                match cap {
                    $(Capability::$cap => &mut self.$($field).+ $([$index])?),+
                }
            }
        }
    };
}

capability_flags! {
    DepthTest => depth.test,
    ScissorTest => color.scissor_test,
    Dither => color.dither,
    CullFace => raster.cull_enabled,
    PointSmooth => raster.point_smooth,
    LineSmooth => raster.line_smooth,
    PolygonSmooth => raster.polygon_smooth,
    Lighting => lighting.enabled,
    Normalize => lighting.normalize,
    RescaleNormal => lighting.rescale_normal,
    ColorMaterial => lighting.color_material_enabled,
    Light0 => lighting.light_enabled[0],
    Light1 => lighting.light_enabled[1],
    Light2 => lighting.light_enabled[2],
    Light3 => lighting.light_enabled[3],
    Light4 => lighting.light_enabled[4],
    Light5 => lighting.light_enabled[5],
    Light6 => lighting.light_enabled[6],
    Light7 => lighting.light_enabled[7],
    PolygonOffsetPoint => raster.offset_enabled[0],
    PolygonOffsetLine => raster.offset_enabled[1],
    PolygonOffsetFill => raster.offset_enabled[2],
    LineStipple => raster.line_stipple,
    PolygonStipple => raster.polygon_stipple,
    Blend => color.blend,
    StencilTest => stencil.test,
    AlphaTest => color.alpha_test,
    Fog => fog.enabled,
    ClipPlane0 => transform.clip_enabled[0],
    ClipPlane1 => transform.clip_enabled[1],
    ClipPlane2 => transform.clip_enabled[2],
    ClipPlane3 => transform.clip_enabled[3],
    ClipPlane4 => transform.clip_enabled[4],
    ClipPlane5 => transform.clip_enabled[5],
}
