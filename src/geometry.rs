//! Where generated geometry goes: the GLU quadrics and the GLUT shapes produce their
//! vertices through `GeometrySink`, so that they can be tested on their own (a recording
//! sink) and drawn into a `Context` (which implements it with its glBegin/glNormal/
//! glVertex calls).

use crate::context::Context;
use crate::types::GLenum;

/// A receiver of immediate-mode geometry: the calls GLU and GLUT make on the GL.
pub trait GeometrySink {
    /// glBegin(mode).
    fn begin(&mut self, mode: GLenum);
    /// glEnd().
    fn end(&mut self);
    /// glNormal3f.
    fn normal(&mut self, x: f32, y: f32, z: f32);
    /// glTexCoord2f (accepted; litgl has no texturing yet, so a context ignores it).
    fn tex_coord(&mut self, s: f32, t: f32);
    /// glVertex3f.
    fn vertex(&mut self, x: f32, y: f32, z: f32);
    /// glDrawElements(mode, ...) / glDrawArrays over arrays of positions and normals
    /// (three floats per vertex each): drawn as one primitive of `mode` whose vertices
    /// are `indices` into the arrays, as freeglut draws its shapes.
    fn draw_indexed(&mut self, mode: GLenum, positions: &[f32], normals: &[f32], indices: &[u32]) {
        self.begin(mode);
        for &i in indices {
            let i = i as usize * 3;
            if i + 2 < normals.len() {
                self.normal(normals[i], normals[i + 1], normals[i + 2]);
            }
            if i + 2 < positions.len() {
                self.vertex(positions[i], positions[i + 1], positions[i + 2]);
            }
        }
        self.end();
    }
}

impl GeometrySink for Context {
    fn begin(&mut self, mode: GLenum) {
        Context::begin(self, mode);
    }

    fn end(&mut self) {
        Context::end(self);
    }

    fn normal(&mut self, x: f32, y: f32, z: f32) {
        Context::normal(self, x, y, z);
    }

    fn tex_coord(&mut self, _s: f32, _t: f32) {}

    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        Context::vertex(self, x, y, z, 1.0);
    }

    fn draw_indexed(&mut self, mode: GLenum, positions: &[f32], normals: &[f32], indices: &[u32]) {
        Context::draw_indexed(self, mode, positions, normals, indices);
    }
}

/// The GLUT fonts draw into a context with the GL calls freeglut makes.
impl crate::glut::fonts::FontSink for Context {
    fn push_unpack_defaults(&mut self) {
        use crate::consts::*;
        self.push_client_attrib(GL_CLIENT_PIXEL_STORE_BIT);
        for (pname, value) in [
            (GL_UNPACK_SWAP_BYTES, 0),
            (GL_UNPACK_LSB_FIRST, 0),
            (GL_UNPACK_ROW_LENGTH, 0),
            (GL_UNPACK_SKIP_ROWS, 0),
            (GL_UNPACK_SKIP_PIXELS, 0),
            (GL_UNPACK_ALIGNMENT, 1),
        ] {
            self.pixel_store(pname, value);
        }
    }

    fn pop_unpack(&mut self) {
        self.pop_client_attrib();
    }

    fn bitmap(
        &mut self,
        width: i32,
        height: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        bitmap: &[u8],
    ) {
        Context::bitmap(self, width, height, xorig, yorig, xmove, ymove, bitmap);
    }

    fn begin_line_strip(&mut self) {
        Context::begin(self, crate::consts::GL_LINE_STRIP);
    }

    fn vertex2(&mut self, x: f32, y: f32) {
        Context::vertex(self, x, y, 0.0, 1.0);
    }

    fn end(&mut self) {
        Context::end(self);
    }

    fn translate(&mut self, x: f32, y: f32, z: f32) {
        Context::translate(self, x, y, z);
    }
}

/// A sink that records every call, for tests.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recorder {
    /// The calls in order.
    pub calls: Vec<Call>,
}

/// One recorded call.
#[derive(Clone, Debug, PartialEq)]
pub enum Call {
    /// glBegin.
    Begin(GLenum),
    /// glEnd.
    End,
    /// glNormal3f.
    Normal([f32; 3]),
    /// glTexCoord2f.
    TexCoord([f32; 2]),
    /// glVertex3f.
    Vertex([f32; 3]),
}

impl GeometrySink for Recorder {
    fn begin(&mut self, mode: GLenum) {
        self.calls.push(Call::Begin(mode));
    }
    fn end(&mut self) {
        self.calls.push(Call::End);
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        self.calls.push(Call::Normal([x, y, z]));
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        self.calls.push(Call::TexCoord([s, t]));
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        self.calls.push(Call::Vertex([x, y, z]));
    }
}

impl Recorder {
    /// The number of vertices recorded.
    pub fn vertex_count(&self) -> usize {
        self.calls
            .iter()
            .filter(|c| matches!(c, Call::Vertex(_)))
            .count()
    }
}
