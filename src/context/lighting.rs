//! The lighting and face calls of `Context`: glLight, glLightModel, glMaterial,
//! glColorMaterial and their queries (GL 1.5 §2.14), and glCullFace, glFrontFace,
//! glPolygonMode and glPolygonOffset (§3.5).

use glam::{Vec3, Vec4};

use super::Context;
use super::lists::{Command, record};
use crate::consts::*;
use crate::enums::{CullFaceMode, FrontFace, PolygonMode};
use crate::error::{GlError, GlResult};
use crate::query::QueryValue;
use crate::state::lighting::{
    ColorControl, MaterialFace, MaterialParam, check_light_scalar, light_index,
    light_model_param_count, light_param_count, material_param_count,
};
use crate::types::GLenum;

fn vec4(p: &[f32]) -> Vec4 {
    Vec4::new(p[0], p[1], p[2], p[3])
}

/// `m · p` for a point, each row summed left to right in float, as Mesa transforms light
/// positions (`TRANSFORM_POINT`).
fn transform_point(m: &glam::Mat4, p: Vec4) -> Vec4 {
    let a = m.to_cols_array();
    Vec4::from_array(std::array::from_fn(|i| {
        a[i] * p.x + a[4 + i] * p.y + a[8 + i] * p.z + a[12 + i] * p.w
    }))
}

/// The upper 3×3 of `m` times a direction, summed left to right in float.
fn transform_direction(m: &glam::Mat4, d: Vec3) -> Vec3 {
    let a = m.to_cols_array();
    Vec3::from_array(std::array::from_fn(|i| {
        a[i] * d.x + a[4 + i] * d.y + a[8 + i] * d.z
    }))
}

impl Context {
    /// glLight{f,i}v: `params` holds the values (as many as `light_param_count` names;
    /// integer colours already mapped to [-1, 1]).
    pub fn light(&mut self, light: GLenum, pname: GLenum, params: &[f32]) {
        record!(self, Command::Light(light, pname, params.to_vec()));
        let r = (|| {
            self.outside_begin_end()?;
            let i = light_index(light)?;
            let n = light_param_count(pname);
            if n == 0 || params.len() < n {
                return Err(GlError::InvalidEnum);
            }
            check_light_scalar(pname, params[0])?;
            self.flush_vertices();
            let mv = *self.state.transform.modelview.top();
            let l = &mut self.state.lighting.lights[i];
            match pname {
                GL_AMBIENT => l.ambient = vec4(params),
                GL_DIFFUSE => l.diffuse = vec4(params),
                GL_SPECULAR => l.specular = vec4(params),
                GL_POSITION => l.position = transform_point(&mv, vec4(params)),
                GL_SPOT_DIRECTION => {
                    l.spot_direction =
                        transform_direction(&mv, Vec3::new(params[0], params[1], params[2]))
                }
                GL_SPOT_EXPONENT => l.spot_exponent = params[0],
                GL_SPOT_CUTOFF => l.spot_cutoff = params[0],
                GL_CONSTANT_ATTENUATION => l.constant_attenuation = params[0],
                GL_LINEAR_ATTENUATION => l.linear_attenuation = params[0],
                _ => l.quadratic_attenuation = params[0],
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glLight{f,i}: only the single-valued parameters (GL_INVALID_ENUM for a vector
    /// one, as the specification says; Mesa 22.3 accepts those and sets (v, 0, 0, 0)).
    pub fn light_scalar(&mut self, light: GLenum, pname: GLenum, value: f32) {
        if light_param_count(pname) != 1 {
            self.outside_or(GlError::InvalidEnum);
            return;
        }
        self.light(light, pname, &[value]);
    }

    /// glGetLight{f,i}v.
    pub fn get_light(&mut self, light: GLenum, pname: GLenum) -> Option<QueryValue> {
        let r = (|| {
            self.outside_begin_end()?;
            let l = &self.state.lighting.lights[light_index(light)?];
            Ok(match pname {
                GL_AMBIENT => QueryValue::normalized(&l.ambient.to_array()),
                GL_DIFFUSE => QueryValue::normalized(&l.diffuse.to_array()),
                GL_SPECULAR => QueryValue::normalized(&l.specular.to_array()),
                GL_POSITION => QueryValue::floats(&l.position.to_array()),
                GL_SPOT_DIRECTION => QueryValue::floats(&l.spot_direction.to_array()),
                GL_SPOT_EXPONENT => QueryValue::floats(&[l.spot_exponent]),
                GL_SPOT_CUTOFF => QueryValue::floats(&[l.spot_cutoff]),
                GL_CONSTANT_ATTENUATION => QueryValue::floats(&[l.constant_attenuation]),
                GL_LINEAR_ATTENUATION => QueryValue::floats(&[l.linear_attenuation]),
                GL_QUADRATIC_ATTENUATION => QueryValue::floats(&[l.quadratic_attenuation]),
                _ => return Err(GlError::InvalidEnum),
            })
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// glLightModel{f,i}v.
    pub fn light_model(&mut self, pname: GLenum, params: &[f32]) {
        record!(self, Command::LightModel(pname, params.to_vec()));
        let r = (|| {
            self.outside_begin_end()?;
            let n = light_model_param_count(pname);
            if n == 0 || params.len() < n {
                return Err(GlError::InvalidEnum);
            }
            let model = &self.state.lighting.model;
            let mut new = *model;
            match pname {
                GL_LIGHT_MODEL_AMBIENT => new.ambient = vec4(params),
                GL_LIGHT_MODEL_LOCAL_VIEWER => new.local_viewer = params[0] != 0.0,
                GL_LIGHT_MODEL_TWO_SIDE => new.two_side = params[0] != 0.0,
                _ => {
                    new.color_control = match params[0] as GLenum {
                        v if v as f32 != params[0] => return Err(GlError::InvalidEnum),
                        GL_SINGLE_COLOR => ColorControl::SingleColor,
                        GL_SEPARATE_SPECULAR_COLOR => ColorControl::SeparateSpecular,
                        _ => return Err(GlError::InvalidEnum),
                    }
                }
            }
            if new != *model {
                self.flush_vertices();
                self.state.lighting.model = new;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glMaterial{f,i}v. Allowed between glBegin and glEnd, where it applies from the next
    /// vertex on. GL_INVALID_VALUE for a shininess outside [0, 128].
    pub fn material(&mut self, face: GLenum, pname: GLenum, params: &[f32]) {
        record!(self, Command::Material(face, pname, params.to_vec()));
        let r = (|| {
            let face = MaterialFace::from_raw(face)?;
            let param = MaterialParam::from_raw(pname)?;
            if params.len() < material_param_count(pname) {
                return Err(GlError::InvalidEnum);
            }
            let value = if param == MaterialParam::Shininess {
                if !(0.0..=128.0).contains(&params[0]) {
                    return Err(GlError::InvalidValue);
                }
                Vec4::new(params[0], 0.0, 0.0, 0.0)
            } else if param == MaterialParam::ColorIndexes {
                Vec4::new(params[0], params[1], params[2], 0.0)
            } else {
                vec4(params)
            };
            if param == MaterialParam::ColorIndexes {
                // Only kept for glGetMaterial (RGBA mode never reads it): no vertex needs
                // drawing first, and the batch records no material change for it.
            } else if self.batch.open_mode().is_some() {
                let materials = self.state.lighting.materials;
                self.batch.change_material(materials, face, param, value);
            } else {
                self.flush_vertices();
            }
            self.apply_material(face, param, value);
            Ok(())
        })();
        self.check(r);
    }

    /// glMaterial{f,i}: GL_SHININESS only.
    pub fn material_scalar(&mut self, face: GLenum, pname: GLenum, value: f32) {
        if pname != GL_SHININESS {
            self.error(GlError::InvalidEnum);
            return;
        }
        self.material(face, pname, &[value]);
    }

    fn apply_material(&mut self, face: MaterialFace, param: MaterialParam, value: Vec4) {
        for (side, m) in self.state.lighting.materials.iter_mut().enumerate() {
            if face.includes(side) {
                m.set_color(param, value);
            }
        }
    }

    /// Called by glColor: with GL_COLOR_MATERIAL enabled the tracked material parameters
    /// take the new current colour (GL 1.5 §2.14.3).
    pub(crate) fn track_color(&mut self) {
        let l = &self.state.lighting;
        if l.color_material_enabled {
            let cm = l.color_material;
            let c = self.state.current.color;
            self.apply_material(cm.face, cm.mode, c);
        }
    }

    /// glGetMaterial{f,i}v: `face` is GL_FRONT or GL_BACK.
    pub fn get_material(&mut self, face: GLenum, pname: GLenum) -> Option<QueryValue> {
        let r = (|| {
            self.outside_begin_end()?;
            let side = match face {
                GL_FRONT => 0,
                GL_BACK => 1,
                _ => return Err(GlError::InvalidEnum),
            };
            let m = &self.state.lighting.materials[side];
            Ok(match MaterialParam::from_raw(pname)? {
                MaterialParam::Ambient => QueryValue::normalized(&m.ambient.to_array()),
                MaterialParam::Diffuse => QueryValue::normalized(&m.diffuse.to_array()),
                MaterialParam::Specular => QueryValue::normalized(&m.specular.to_array()),
                MaterialParam::Emission => QueryValue::normalized(&m.emission.to_array()),
                MaterialParam::Shininess => QueryValue::floats(&[m.shininess]),
                MaterialParam::ColorIndexes => QueryValue::floats(&m.color_indexes.to_array()),
                MaterialParam::AmbientAndDiffuse => return Err(GlError::InvalidEnum),
            })
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// glColorMaterial: GL_INVALID_ENUM for a bad face or for GL_SHININESS.
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) {
        record!(self, Command::ColorMaterial(face, mode));
        let r = (|| {
            let face = MaterialFace::from_raw(face)?;
            let mode = MaterialParam::from_raw(mode)?;
            if matches!(mode, MaterialParam::Shininess | MaterialParam::ColorIndexes) {
                return Err(GlError::InvalidEnum);
            }
            self.outside_begin_end()?;
            self.flush_vertices();
            self.state.lighting.color_material.face = face;
            self.state.lighting.color_material.mode = mode;
            Ok(())
        })();
        self.check(r);
    }

    /// glCullFace.
    pub fn cull_face(&mut self, mode: GLenum) {
        record!(self, Command::CullFace(mode));
        let r = (|| {
            let mode = CullFaceMode::try_from(mode)?;
            self.outside_begin_end()?;
            if self.state.raster.cull_face != mode {
                self.flush_vertices();
                self.state.raster.cull_face = mode;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glFrontFace.
    pub fn front_face(&mut self, mode: GLenum) {
        record!(self, Command::FrontFace(mode));
        let r = (|| {
            let mode = FrontFace::try_from(mode)?;
            self.outside_begin_end()?;
            if self.state.raster.front_face != mode {
                self.flush_vertices();
                self.state.raster.front_face = mode;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glPolygonMode: `face` is GL_FRONT, GL_BACK or GL_FRONT_AND_BACK.
    pub fn polygon_mode(&mut self, face: GLenum, mode: GLenum) {
        record!(self, Command::PolygonMode(face, mode));
        let r = (|| {
            let face = MaterialFace::from_raw(face)?;
            let mode = PolygonMode::try_from(mode)?;
            self.outside_begin_end()?;
            let mut modes = self.state.raster.polygon_mode;
            for (side, m) in modes.iter_mut().enumerate() {
                if face.includes(side) {
                    *m = mode;
                }
            }
            if modes != self.state.raster.polygon_mode {
                self.flush_vertices();
                self.state.raster.polygon_mode = modes;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glPolygonOffset.
    pub fn polygon_offset(&mut self, factor: f32, units: f32) {
        record!(self, Command::PolygonOffset(factor, units));
        let r = (|| {
            self.outside_begin_end()?;
            self.flush_vertices();
            self.state.raster.offset_factor = factor;
            self.state.raster.offset_units = units;
            Ok(())
        })();
        self.check(r);
    }

    /// The glGet values of the lighting and face state, or None if `pname` is not one.
    pub(crate) fn query_lighting(&self, pname: GLenum) -> Option<GlResult<QueryValue>> {
        let l = &self.state.lighting;
        let r = &self.state.raster;
        let v = match pname {
            GL_LIGHT_MODEL_AMBIENT => QueryValue::normalized(&l.model.ambient.to_array()),
            GL_LIGHT_MODEL_LOCAL_VIEWER => QueryValue::bools(&[l.model.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => QueryValue::bools(&[l.model.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => QueryValue::ints(&[match l.model.color_control {
                ColorControl::SingleColor => GL_SINGLE_COLOR,
                ColorControl::SeparateSpecular => GL_SEPARATE_SPECULAR_COLOR,
            } as i64]),
            GL_COLOR_MATERIAL_FACE => QueryValue::ints(&[l.color_material.face.raw() as i64]),
            GL_COLOR_MATERIAL_PARAMETER => QueryValue::ints(&[l.color_material.mode.raw() as i64]),
            GL_CULL_FACE_MODE => QueryValue::ints(&[r.cull_face.raw() as i64]),
            GL_FRONT_FACE => QueryValue::ints(&[r.front_face.raw() as i64]),
            GL_POLYGON_MODE => QueryValue::ints(&[
                r.polygon_mode[0].raw() as i64,
                r.polygon_mode[1].raw() as i64,
            ]),
            GL_POLYGON_OFFSET_FACTOR => QueryValue::floats(&[r.offset_factor]),
            GL_POLYGON_OFFSET_UNITS => QueryValue::floats(&[r.offset_units]),
            _ => return None,
        };
        Some(Ok(v))
    }
}
