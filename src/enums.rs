//! Typed GL enums, built from raw `GLenum`s with `TryFrom` (a value outside the set is
//! GL_INVALID_ENUM), and turned back into raw values for glGet.

use crate::consts::*;
use crate::error::GlError;
use crate::types::GLenum;

macro_rules! gl_enum {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $variant:ident = $value:ident),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vdoc])* $variant),+
        }

        impl TryFrom<GLenum> for $name {
            type Error = GlError;
            fn try_from(raw: GLenum) -> Result<Self, GlError> {
                match raw {
                    $($value => Ok($name::$variant),)+
                    _ => Err(GlError::InvalidEnum),
                }
            }
        }

        impl $name {
            /// The raw GL value.
            pub fn raw(self) -> GLenum {
                match self {
                    $($name::$variant => $value),+
                }
            }
        }
    };
}

gl_enum! {
    /// The mode of glBegin (GL 1.5 §2.6.1).
    PrimitiveMode {
        /// GL_POINTS
        Points = GL_POINTS,
        /// GL_LINES
        Lines = GL_LINES,
        /// GL_LINE_LOOP
        LineLoop = GL_LINE_LOOP,
        /// GL_LINE_STRIP
        LineStrip = GL_LINE_STRIP,
        /// GL_TRIANGLES
        Triangles = GL_TRIANGLES,
        /// GL_TRIANGLE_STRIP
        TriangleStrip = GL_TRIANGLE_STRIP,
        /// GL_TRIANGLE_FAN
        TriangleFan = GL_TRIANGLE_FAN,
        /// GL_QUADS
        Quads = GL_QUADS,
        /// GL_QUAD_STRIP
        QuadStrip = GL_QUAD_STRIP,
        /// GL_POLYGON
        Polygon = GL_POLYGON,
    }
}

impl PrimitiveMode {
    /// Whether the primitive is made of polygons (and so has a facing).
    pub fn is_polygon(self) -> bool {
        !matches!(
            self,
            PrimitiveMode::Points
                | PrimitiveMode::Lines
                | PrimitiveMode::LineLoop
                | PrimitiveMode::LineStrip
        )
    }
}

gl_enum! {
    /// The target of glMatrixMode (GL 1.5 §2.11.2).
    MatrixMode {
        /// GL_MODELVIEW
        Modelview = GL_MODELVIEW,
        /// GL_PROJECTION
        Projection = GL_PROJECTION,
        /// GL_TEXTURE
        Texture = GL_TEXTURE,
    }
}

gl_enum! {
    /// The argument of glShadeModel (GL 1.5 §2.14.7, plus GL_WIN_phong_shading).
    ShadeModel {
        /// GL_FLAT: the provoking vertex's colour for the whole primitive.
        Flat = GL_FLAT,
        /// GL_SMOOTH: colours interpolated across the primitive (Gouraud).
        Smooth = GL_SMOOTH,
        /// GL_PHONG_WIN (GL_WIN_phong_shading): the lighting equation evaluated per
        /// fragment from interpolated normals and positions.
        Phong = GL_PHONG_WIN,
    }
}

gl_enum! {
    /// The comparison of glDepthFunc (GL 1.5 §4.1.5).
    DepthFunc {
        /// GL_NEVER
        Never = GL_NEVER,
        /// GL_LESS
        Less = GL_LESS,
        /// GL_EQUAL
        Equal = GL_EQUAL,
        /// GL_LEQUAL
        Lequal = GL_LEQUAL,
        /// GL_GREATER
        Greater = GL_GREATER,
        /// GL_NOTEQUAL
        Notequal = GL_NOTEQUAL,
        /// GL_GEQUAL
        Gequal = GL_GEQUAL,
        /// GL_ALWAYS
        Always = GL_ALWAYS,
    }
}

impl DepthFunc {
    /// Whether a fragment at depth `z` passes against the stored depth `stored`.
    #[inline]
    pub fn passes(self, z: u32, stored: u32) -> bool {
        match self {
            DepthFunc::Never => false,
            DepthFunc::Less => z < stored,
            DepthFunc::Equal => z == stored,
            DepthFunc::Lequal => z <= stored,
            DepthFunc::Greater => z > stored,
            DepthFunc::Notequal => z != stored,
            DepthFunc::Gequal => z >= stored,
            DepthFunc::Always => true,
        }
    }
}

gl_enum! {
    /// The capabilities of glEnable/glDisable/glIsEnabled that litgl implements.
    Capability {
        /// GL_DEPTH_TEST
        DepthTest = GL_DEPTH_TEST,
        /// GL_SCISSOR_TEST
        ScissorTest = GL_SCISSOR_TEST,
        /// GL_DITHER (enabled by default; no visible effect, as in Mesa llvmpipe)
        Dither = GL_DITHER,
        /// GL_CULL_FACE
        CullFace = GL_CULL_FACE,
        /// GL_LIGHTING
        Lighting = GL_LIGHTING,
        /// GL_NORMALIZE
        Normalize = GL_NORMALIZE,
        /// GL_RESCALE_NORMAL
        RescaleNormal = GL_RESCALE_NORMAL,
        /// GL_COLOR_MATERIAL
        ColorMaterial = GL_COLOR_MATERIAL,
        /// GL_LIGHT0
        Light0 = GL_LIGHT0,
        /// GL_LIGHT1
        Light1 = GL_LIGHT1,
        /// GL_LIGHT2
        Light2 = GL_LIGHT2,
        /// GL_LIGHT3
        Light3 = GL_LIGHT3,
        /// GL_LIGHT4
        Light4 = GL_LIGHT4,
        /// GL_LIGHT5
        Light5 = GL_LIGHT5,
        /// GL_LIGHT6
        Light6 = GL_LIGHT6,
        /// GL_LIGHT7
        Light7 = GL_LIGHT7,
        /// GL_POINT_SMOOTH (accepted and queryable; points stay aliased)
        PointSmooth = GL_POINT_SMOOTH,
        /// GL_LINE_SMOOTH (accepted and queryable; lines stay aliased)
        LineSmooth = GL_LINE_SMOOTH,
        /// GL_POLYGON_SMOOTH (accepted and queryable; polygons stay aliased)
        PolygonSmooth = GL_POLYGON_SMOOTH,
        /// GL_POLYGON_OFFSET_POINT
        PolygonOffsetPoint = GL_POLYGON_OFFSET_POINT,
        /// GL_POLYGON_OFFSET_LINE
        PolygonOffsetLine = GL_POLYGON_OFFSET_LINE,
        /// GL_POLYGON_OFFSET_FILL
        PolygonOffsetFill = GL_POLYGON_OFFSET_FILL,
        /// GL_LINE_STIPPLE
        LineStipple = GL_LINE_STIPPLE,
        /// GL_POLYGON_STIPPLE
        PolygonStipple = GL_POLYGON_STIPPLE,
        /// GL_BLEND
        Blend = GL_BLEND,
        /// GL_STENCIL_TEST
        StencilTest = GL_STENCIL_TEST,
        /// GL_ALPHA_TEST
        AlphaTest = GL_ALPHA_TEST,
        /// GL_FOG
        Fog = GL_FOG,
        /// GL_CLIP_PLANE0
        ClipPlane0 = GL_CLIP_PLANE0,
        /// GL_CLIP_PLANE1
        ClipPlane1 = GL_CLIP_PLANE1,
        /// GL_CLIP_PLANE2
        ClipPlane2 = GL_CLIP_PLANE2,
        /// GL_CLIP_PLANE3
        ClipPlane3 = GL_CLIP_PLANE3,
        /// GL_CLIP_PLANE4
        ClipPlane4 = GL_CLIP_PLANE4,
        /// GL_CLIP_PLANE5
        ClipPlane5 = GL_CLIP_PLANE5,
    }
}

gl_enum! {
    /// The target of glHint (GL 1.5 §5.6).
    HintTarget {
        /// GL_PERSPECTIVE_CORRECTION_HINT
        PerspectiveCorrection = GL_PERSPECTIVE_CORRECTION_HINT,
        /// GL_POINT_SMOOTH_HINT
        PointSmooth = GL_POINT_SMOOTH_HINT,
        /// GL_LINE_SMOOTH_HINT
        LineSmooth = GL_LINE_SMOOTH_HINT,
        /// GL_POLYGON_SMOOTH_HINT
        PolygonSmooth = GL_POLYGON_SMOOTH_HINT,
        /// GL_FOG_HINT
        Fog = GL_FOG_HINT,
        /// GL_PHONG_HINT_WIN (GL_WIN_phong_shading)
        Phong = GL_PHONG_HINT_WIN,
    }
}

gl_enum! {
    /// The mode of glHint.
    HintMode {
        /// GL_FASTEST
        Fastest = GL_FASTEST,
        /// GL_NICEST
        Nicest = GL_NICEST,
        /// GL_DONT_CARE
        DontCare = GL_DONT_CARE,
    }
}

gl_enum! {
    /// The argument of glCullFace (GL 1.5 §3.5.1).
    CullFaceMode {
        /// GL_FRONT
        Front = GL_FRONT,
        /// GL_BACK
        Back = GL_BACK,
        /// GL_FRONT_AND_BACK
        FrontAndBack = GL_FRONT_AND_BACK,
    }
}

gl_enum! {
    /// The argument of glFrontFace (GL 1.5 §2.14.1).
    FrontFace {
        /// GL_CW: clockwise polygons face the viewer.
        Cw = GL_CW,
        /// GL_CCW: counter-clockwise polygons face the viewer.
        Ccw = GL_CCW,
    }
}

gl_enum! {
    /// The mode of glPolygonMode (GL 1.5 §3.5.4).
    PolygonMode {
        /// GL_POINT: the polygon's vertices as points.
        Point = GL_POINT,
        /// GL_LINE: the polygon's edges as lines.
        Line = GL_LINE,
        /// GL_FILL: the polygon's interior.
        Fill = GL_FILL,
    }
}
