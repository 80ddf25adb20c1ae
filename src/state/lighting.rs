//! Lighting state (GL 1.5 §2.14, tables 6.9 and 6.10): eight lights, the light model, the
//! front and back materials and glColorMaterial, with the specification's defaults and
//! the validation of glLight, glLightModel and glMaterial parameters.
//!
//! Light positions and spot directions are stored in eye space, transformed by the
//! modelview matrix current when glLight was called, which is also what glGetLight returns.

use glam::{Vec3, Vec4};

use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::types::GLenum;

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

/// One light source (GL 1.5 table 2.10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// GL_AMBIENT. Default: (0, 0, 0, 1).
    pub ambient: Vec4,
    /// GL_DIFFUSE. Default: (1, 1, 1, 1) for light 0, (0, 0, 0, 1) for the others.
    pub diffuse: Vec4,
    /// GL_SPECULAR. Default: as the diffuse.
    pub specular: Vec4,
    /// GL_POSITION in eye space; w = 0 is a directional light. Default: (0, 0, 1, 0).
    pub position: Vec4,
    /// GL_SPOT_DIRECTION in eye space. Default: (0, 0, -1).
    pub spot_direction: Vec3,
    /// GL_SPOT_EXPONENT in [0, 128]. Default: 0.
    pub spot_exponent: f32,
    /// GL_SPOT_CUTOFF in [0, 90], or 180 (no spot). Default: 180.
    pub spot_cutoff: f32,
    /// GL_CONSTANT_ATTENUATION ≥ 0. Default: 1.
    pub constant_attenuation: f32,
    /// GL_LINEAR_ATTENUATION ≥ 0. Default: 0.
    pub linear_attenuation: f32,
    /// GL_QUADRATIC_ATTENUATION ≥ 0. Default: 0.
    pub quadratic_attenuation: f32,
}

impl Light {
    /// The initial state of light `index` (light 0 is white, the others black).
    pub fn new(index: usize) -> Light {
        let color = if index == 0 { Vec4::ONE } else { Vec4::W };
        Light {
            ambient: Vec4::W,
            diffuse: color,
            specular: color,
            position: Vec4::Z,
            spot_direction: -Vec3::Z,
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
        }
    }
}

/// A material (GL 1.5 table 2.11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// GL_AMBIENT. Default: (0.2, 0.2, 0.2, 1).
    pub ambient: Vec4,
    /// GL_DIFFUSE. Default: (0.8, 0.8, 0.8, 1).
    pub diffuse: Vec4,
    /// GL_SPECULAR. Default: (0, 0, 0, 1).
    pub specular: Vec4,
    /// GL_EMISSION. Default: (0, 0, 0, 1).
    pub emission: Vec4,
    /// GL_SHININESS in [0, 128]. Default: 0.
    pub shininess: f32,
    /// GL_COLOR_INDEXES (ambient, diffuse, specular indexes; unused in RGBA mode, kept
    /// for glGetMaterial). Default: (0, 1, 1).
    pub color_indexes: Vec3,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::W,
            emission: Vec4::W,
            shininess: 0.0,
            color_indexes: Vec3::new(0.0, 1.0, 1.0),
        }
    }
}

/// GL_LIGHT_MODEL_COLOR_CONTROL.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorControl {
    /// GL_SINGLE_COLOR: specular is added into the primary colour.
    SingleColor,
    /// GL_SEPARATE_SPECULAR_COLOR: specular goes to a secondary colour added after
    /// interpolation.
    SeparateSpecular,
}

/// The light model (GL 1.5 table 2.12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    /// GL_LIGHT_MODEL_AMBIENT. Default: (0.2, 0.2, 0.2, 1).
    pub ambient: Vec4,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER. Default: false.
    pub local_viewer: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE. Default: false.
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL. Default: GL_SINGLE_COLOR.
    pub color_control: ColorControl,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}

/// A face argument of glMaterial and glColorMaterial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialFace {
    /// GL_FRONT.
    Front,
    /// GL_BACK.
    Back,
    /// GL_FRONT_AND_BACK.
    FrontAndBack,
}

impl MaterialFace {
    /// From a raw GL face; GL_INVALID_ENUM otherwise.
    pub fn from_raw(face: GLenum) -> GlResult<MaterialFace> {
        match face {
            GL_FRONT => Ok(MaterialFace::Front),
            GL_BACK => Ok(MaterialFace::Back),
            GL_FRONT_AND_BACK => Ok(MaterialFace::FrontAndBack),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// The raw GL value.
    pub fn raw(self) -> GLenum {
        match self {
            MaterialFace::Front => GL_FRONT,
            MaterialFace::Back => GL_BACK,
            MaterialFace::FrontAndBack => GL_FRONT_AND_BACK,
        }
    }

    /// Whether the face includes the front (index 0) or the back (index 1) material.
    pub fn includes(self, side: usize) -> bool {
        match self {
            MaterialFace::Front => side == 0,
            MaterialFace::Back => side == 1,
            MaterialFace::FrontAndBack => true,
        }
    }
}

/// A material parameter of glMaterial, or the mode of glColorMaterial.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialParam {
    /// GL_AMBIENT.
    Ambient,
    /// GL_DIFFUSE.
    Diffuse,
    /// GL_SPECULAR.
    Specular,
    /// GL_EMISSION.
    Emission,
    /// GL_AMBIENT_AND_DIFFUSE.
    AmbientAndDiffuse,
    /// GL_SHININESS (glMaterial only).
    Shininess,
    /// GL_COLOR_INDEXES (glMaterial only).
    ColorIndexes,
}

impl MaterialParam {
    /// From a raw GL name; GL_INVALID_ENUM otherwise.
    pub fn from_raw(pname: GLenum) -> GlResult<MaterialParam> {
        Ok(match pname {
            GL_AMBIENT => MaterialParam::Ambient,
            GL_DIFFUSE => MaterialParam::Diffuse,
            GL_SPECULAR => MaterialParam::Specular,
            GL_EMISSION => MaterialParam::Emission,
            GL_AMBIENT_AND_DIFFUSE => MaterialParam::AmbientAndDiffuse,
            GL_SHININESS => MaterialParam::Shininess,
            GL_COLOR_INDEXES => MaterialParam::ColorIndexes,
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// The raw GL value.
    pub fn raw(self) -> GLenum {
        match self {
            MaterialParam::Ambient => GL_AMBIENT,
            MaterialParam::Diffuse => GL_DIFFUSE,
            MaterialParam::Specular => GL_SPECULAR,
            MaterialParam::Emission => GL_EMISSION,
            MaterialParam::AmbientAndDiffuse => GL_AMBIENT_AND_DIFFUSE,
            MaterialParam::Shininess => GL_SHININESS,
            MaterialParam::ColorIndexes => GL_COLOR_INDEXES,
        }
    }
}

impl Material {
    /// Sets a colour parameter (not GL_SHININESS).
    pub fn set_color(&mut self, param: MaterialParam, c: Vec4) {
        match param {
            MaterialParam::Ambient => self.ambient = c,
            MaterialParam::Diffuse => self.diffuse = c,
            MaterialParam::Specular => self.specular = c,
            MaterialParam::Emission => self.emission = c,
            MaterialParam::AmbientAndDiffuse => {
                self.ambient = c;
                self.diffuse = c;
            }
            MaterialParam::Shininess => self.shininess = c.x,
            MaterialParam::ColorIndexes => self.color_indexes = c.truncate(),
        }
    }
}

/// glColorMaterial's face and mode. Default: GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    /// Which materials track the colour.
    pub face: MaterialFace,
    /// Which parameter tracks it (never GL_SHININESS).
    pub mode: MaterialParam,
}

impl Default for ColorMaterial {
    fn default() -> Self {
        ColorMaterial {
            face: MaterialFace::FrontAndBack,
            mode: MaterialParam::AmbientAndDiffuse,
        }
    }
}

/// The lighting state of a context.
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    /// GL_LIGHTING. Default: off.
    pub enabled: bool,
    /// The lights.
    pub lights: [Light; MAX_LIGHTS],
    /// GL_LIGHTi. Default: all off.
    pub light_enabled: [bool; MAX_LIGHTS],
    /// The light model.
    pub model: LightModel,
    /// Front (0) and back (1) materials.
    pub materials: [Material; 2],
    /// glColorMaterial's face and mode.
    pub color_material: ColorMaterial,
    /// GL_COLOR_MATERIAL. Default: off.
    pub color_material_enabled: bool,
    /// GL_NORMALIZE. Default: off.
    pub normalize: bool,
    /// GL_RESCALE_NORMAL. Default: off.
    pub rescale_normal: bool,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            enabled: false,
            lights: std::array::from_fn(Light::new),
            light_enabled: [false; MAX_LIGHTS],
            model: LightModel::default(),
            materials: [Material::default(); 2],
            color_material: ColorMaterial::default(),
            color_material_enabled: false,
            normalize: false,
            rescale_normal: false,
        }
    }
}

/// How many values glLight*v reads for `pname` (0 for an unknown name).
pub fn light_param_count(pname: GLenum) -> usize {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_POSITION => 4,
        GL_SPOT_DIRECTION => 3,
        GL_SPOT_EXPONENT
        | GL_SPOT_CUTOFF
        | GL_CONSTANT_ATTENUATION
        | GL_LINEAR_ATTENUATION
        | GL_QUADRATIC_ATTENUATION => 1,
        _ => 0,
    }
}

/// Whether a glLight parameter is a colour (integer forms map to [-1, 1]).
pub fn light_param_is_color(pname: GLenum) -> bool {
    matches!(pname, GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR)
}

/// How many values glLightModel*v reads for `pname` (0 for an unknown name).
pub fn light_model_param_count(pname: GLenum) -> usize {
    match pname {
        GL_LIGHT_MODEL_AMBIENT => 4,
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => 0,
    }
}

/// How many values glMaterial*v reads for `pname` (0 for an unknown name).
pub fn material_param_count(pname: GLenum) -> usize {
    match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => 4,
        GL_COLOR_INDEXES => 3,
        GL_SHININESS => 1,
        _ => 0,
    }
}

/// The light index of GL_LIGHTi; GL_INVALID_ENUM otherwise.
pub fn light_index(light: GLenum) -> GlResult<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    if i < MAX_LIGHTS {
        Ok(i)
    } else {
        Err(GlError::InvalidEnum)
    }
}

/// Checks a single-valued glLight parameter's range (GL 1.5 §2.14.2).
pub fn check_light_scalar(pname: GLenum, v: f32) -> GlResult {
    let ok = match pname {
        GL_SPOT_EXPONENT => (0.0..=128.0).contains(&v),
        GL_SPOT_CUTOFF => (0.0..=90.0).contains(&v) || v == 180.0,
        GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => v >= 0.0,
        _ => true,
    };
    if ok {
        Ok(())
    } else {
        Err(GlError::InvalidValue)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_zero_is_white_and_the_others_black() {
        let s = LightingState::default();
        assert_eq!(s.lights[0].diffuse, Vec4::ONE);
        assert_eq!(s.lights[0].specular, Vec4::ONE);
        assert_eq!(s.lights[3].diffuse, Vec4::W);
        assert_eq!(s.lights[7].spot_cutoff, 180.0);
    }

    #[test]
    fn out_of_range_scalars_are_invalid_values() {
        assert_eq!(
            check_light_scalar(GL_SPOT_CUTOFF, 91.0),
            Err(GlError::InvalidValue)
        );
        assert_eq!(check_light_scalar(GL_SPOT_CUTOFF, 180.0), Ok(()));
        assert_eq!(
            check_light_scalar(GL_SPOT_EXPONENT, 129.0),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            check_light_scalar(GL_LINEAR_ATTENUATION, -0.1),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            check_light_scalar(GL_SPOT_CUTOFF, f32::NAN),
            Err(GlError::InvalidValue)
        );
        assert_eq!(light_index(GL_LIGHT0 + 8), Err(GlError::InvalidEnum));
    }
}
