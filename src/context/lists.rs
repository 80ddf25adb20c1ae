//! Display lists (GL 1.5 §5.4): glGenLists, glNewList, glEndList, glCallList,
//! glCallLists, glListBase, glDeleteLists, glIsList.
//!
//! Every command the specification allows in a list is recorded by the `Context` method
//! that implements it (the `record!` calls), with its arguments as given, and replayed
//! through the same methods, so a list draws what the calls would. Commands that are
//! not compiled (glGenLists, glDeleteLists, glFinish, glFlush, glIsList, glGet*,
//! glIsEnabled, glPixelStore, glReadPixels, glPushClientAttrib, glPopClientAttrib, the
//! OSMesa and GLUT window calls) run immediately, as the specification says. Errors are
//! reported when a command is executed, not when it is compiled.
//!
//! Following Mesa rather than leaving it open (`vbo_save_api.c`): the vertices of a list
//! are drawn as Mesa's display-list vertex buffers draw them, which splits each GL_QUADS
//! quad (a, b, c, d) into the triangles (a, b, d) and (b, c, d), where immediate mode
//! splits it as llvmpipe does. This holds while a list is compiled with
//! GL_COMPILE_AND_EXECUTE too, since Mesa draws the compiled vertices then.

use std::collections::BTreeMap;
use std::sync::Arc;

use super::Context;
use crate::consts::*;
use crate::error::{GlError, GlResult};
use crate::types::{GLbitfield, GLenum};

/// GL_MAX_LIST_NESTING (Mesa's MAX_LIST_NESTING).
pub const MAX_LIST_NESTING: usize = 64;

/// One recorded command.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// glBegin.
    Begin(GLenum),
    /// glEnd.
    End,
    /// glVertex4f.
    Vertex([f32; 4]),
    /// glColor4f.
    Color([f32; 4]),
    /// glNormal3f.
    Normal([f32; 3]),
    /// glMatrixMode.
    MatrixMode(GLenum),
    /// glLoadIdentity.
    LoadIdentity,
    /// glLoadMatrixf.
    LoadMatrix([f32; 16]),
    /// glMultMatrixf.
    MultMatrix([f32; 16]),
    /// glTranslatef.
    Translate([f32; 3]),
    /// glScalef.
    Scale([f32; 3]),
    /// glRotatef.
    Rotate([f32; 4]),
    /// glOrtho.
    Ortho([f64; 6]),
    /// glFrustum.
    Frustum([f64; 6]),
    /// glPushMatrix.
    PushMatrix,
    /// glPopMatrix.
    PopMatrix,
    /// glViewport.
    Viewport([i32; 4]),
    /// glDepthRange.
    DepthRange(f64, f64),
    /// glEnable (true) or glDisable (false).
    Enable(GLenum, bool),
    /// glShadeModel.
    ShadeModel(GLenum),
    /// glPointSize.
    PointSize(f32),
    /// glLineWidth.
    LineWidth(f32),
    /// glDepthFunc.
    DepthFunc(GLenum),
    /// glDepthMask.
    DepthMask(bool),
    /// glClearDepth.
    ClearDepth(f64),
    /// glClearColor.
    ClearColor([f32; 4]),
    /// glColorMask.
    ColorMask([bool; 4]),
    /// glScissor.
    Scissor([i32; 4]),
    /// glClear.
    Clear(GLbitfield),
    /// glHint.
    Hint(GLenum, GLenum),
    /// glLightfv.
    Light(GLenum, GLenum, Vec<f32>),
    /// glLightModelfv.
    LightModel(GLenum, Vec<f32>),
    /// glMaterialfv.
    Material(GLenum, GLenum, Vec<f32>),
    /// glColorMaterial.
    ColorMaterial(GLenum, GLenum),
    /// glCullFace.
    CullFace(GLenum),
    /// glFrontFace.
    FrontFace(GLenum),
    /// glPolygonMode.
    PolygonMode(GLenum, GLenum),
    /// glPolygonOffset.
    PolygonOffset(f32, f32),
    /// glRasterPos4f.
    RasterPos([f32; 4]),
    /// glBitmap, with the bits unpacked at compile time into rows of ceil(width / 8)
    /// bytes, most significant bit first (GL 1.5 §5.4: pixel data is unpacked when the
    /// list is compiled).
    Bitmap {
        /// Width and height in pixels.
        size: [i32; 2],
        /// xorig, yorig, xmove, ymove.
        moves: [f32; 4],
        /// The bits, empty for a NULL bitmap.
        bits: Vec<u8>,
    },
    /// glCallList.
    CallList(u32),
    /// glCallLists, with the list offsets as read (the base applies when executed).
    CallLists(Vec<u32>),
    /// glListBase.
    ListBase(u32),
    /// A client-array draw (how GLUT draws its shapes), with the arrays as they were.
    DrawIndexed(Box<IndexedDraw>),
    /// glDrawArrays / glDrawElements: the array elements as they were when compiled.
    ArrayDraw(GLenum, Vec<super::ArrayVertex>),
    /// glLineStipple.
    LineStipple(i32, u16),
    /// glBlendFunc.
    BlendFunc(GLenum, GLenum),
    /// glStencilFunc.
    StencilFunc(GLenum, i32, u32),
    /// glDrawPixels, the image unpacked when compiled.
    DrawImage(Box<super::pixels::Image>),
    /// glPixelZoom.
    PixelZoom(f32, f32),
    /// glStencilOp.
    StencilOp([GLenum; 3]),
    /// glAlphaFunc.
    AlphaFunc(GLenum, f32),
    /// glFog.
    Fog(GLenum, Vec<f32>),
    /// glClipPlane.
    ClipPlane(GLenum, [f64; 4]),
    /// glStencilMask.
    StencilMask(u32),
    /// glClearStencil.
    ClearStencil(i32),
    /// glBlendEquation.
    BlendEquation(GLenum),
    /// glBlendColor.
    BlendColor([f32; 4]),
    /// glPolygonStipple, unpacked when compiled.
    PolygonStipple(Box<[u32; 32]>),
    /// glPushAttrib.
    PushAttrib(GLbitfield),
    /// glPopAttrib.
    PopAttrib,
    /// An evaluator command (glMap, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh).
    Eval(Box<super::eval::EvalCommand>),
}

/// The arrays of a recorded client-array draw.
#[derive(Clone, Debug, PartialEq)]
pub struct IndexedDraw {
    /// The primitive mode.
    pub mode: GLenum,
    /// Positions, three floats per vertex.
    pub positions: Vec<f32>,
    /// Normals, three floats per vertex.
    pub normals: Vec<f32>,
    /// The vertex indices.
    pub indices: Vec<u32>,
}

/// A list being compiled.
#[derive(Debug)]
struct Compiling {
    name: u32,
    execute: bool,
    commands: Vec<Command>,
}

/// A context's display lists.
#[derive(Debug, Default)]
pub struct DisplayLists {
    lists: BTreeMap<u32, Arc<[Command]>>,
    compiling: Option<Compiling>,
    /// How deep glCallList is nested right now (0: not executing a list).
    depth: usize,
    /// GL_LIST_BASE.
    base: u32,
}

impl DisplayLists {
    /// Whether commands are being recorded (a list is open and none is executing).
    #[inline]
    pub fn recording(&self) -> bool {
        self.compiling.is_some() && self.depth == 0
    }

    /// GL_LIST_BASE.
    pub fn base(&self) -> u32 {
        self.base
    }

    /// Sets GL_LIST_BASE (glPopAttrib).
    pub fn set_base(&mut self, base: u32) {
        self.base = base;
    }

    /// Whether vertices are drawn with display-list semantics (see the module doc).
    pub fn list_semantics(&self) -> bool {
        self.depth > 0 || self.compiling.as_ref().is_some_and(|c| c.execute)
    }
}

/// Records `$cmd` when a list is being compiled, and returns from the method unless the
/// list is compiled with GL_COMPILE_AND_EXECUTE.
macro_rules! record {
    ($ctx:expr, $cmd:expr) => {
        if $ctx.lists.recording() && $ctx.record($cmd) {
            return;
        }
    };
}
pub(crate) use record;

/// The most names one glGenLists reserves (a larger range is GL_OUT_OF_MEMORY).
const MAX_GEN_LISTS: i32 = 1 << 16;

impl Context {
    /// Records a command in the list being compiled; true when it must not also run.
    pub(crate) fn record(&mut self, cmd: Command) -> bool {
        match &mut self.lists.compiling {
            Some(c) => {
                c.commands.push(cmd);
                !c.execute
            }
            None => false,
        }
    }

    /// glGenLists: the first of `range` consecutive unused list names, now in use (0 for
    /// a range of 0, or when there are not that many free names).
    pub fn gen_lists(&mut self, range: i32) -> u32 {
        let r = (|| -> GlResult<u32> {
            self.outside_begin_end()?;
            if range < 0 {
                return Err(GlError::InvalidValue);
            }
            if range == 0 {
                return Ok(0);
            }
            // Each name gets an entry: a range this large would exhaust memory (Mesa
            // allocates a list per name too). GL 1.5 §2.5 allows GL_OUT_OF_MEMORY.
            if range > MAX_GEN_LISTS {
                return Err(GlError::OutOfMemory);
            }
            // The first gap of `range` names after 0.
            let mut first: u64 = 1;
            for &name in self.lists.lists.keys() {
                if (name as u64) >= first + range as u64 {
                    break;
                }
                if name as u64 >= first {
                    first = name as u64 + 1;
                }
            }
            if first + range as u64 - 1 > u32::MAX as u64 {
                return Ok(0);
            }
            let empty: Arc<[Command]> = Arc::from(Vec::new());
            for name in first..first + range as u64 {
                self.lists.lists.insert(name as u32, empty.clone());
            }
            Ok(first as u32)
        })();
        match r {
            Ok(v) => v,
            Err(e) => {
                self.error(e);
                0
            }
        }
    }

    /// glNewList.
    pub fn new_list(&mut self, name: u32, mode: GLenum) {
        let r = (|| {
            self.outside_begin_end()?;
            if name == 0 {
                return Err(GlError::InvalidValue);
            }
            let execute = match mode {
                GL_COMPILE => false,
                GL_COMPILE_AND_EXECUTE => true,
                _ => return Err(GlError::InvalidEnum),
            };
            if self.lists.compiling.is_some() {
                return Err(GlError::InvalidOperation);
            }
            self.flush_vertices();
            self.lists.compiling = Some(Compiling {
                name,
                execute,
                commands: Vec::new(),
            });
            // (The commands are recorded by `Context::vertex`: glVertex3f's common case
            // must not take them, `Context::vertex3_fast`.)
            self.batch.set_slow(true);
            Ok(())
        })();
        self.check(r);
    }

    /// glEndList: the list replaces any list of the same name.
    pub fn end_list(&mut self) {
        let r = (|| {
            self.outside_begin_end()?;
            let c = self
                .lists
                .compiling
                .take()
                .ok_or(GlError::InvalidOperation)?;
            self.batch.set_slow(false);
            self.flush_vertices();
            self.lists.lists.insert(c.name, Arc::from(c.commands));
            Ok(())
        })();
        self.check(r);
    }

    /// glIsList.
    pub fn is_list(&mut self, name: u32) -> bool {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return false;
        }
        self.lists.lists.contains_key(&name)
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, first: u32, range: i32) {
        let r = (|| {
            self.outside_begin_end()?;
            if range < 0 {
                return Err(GlError::InvalidValue);
            }
            let last = first as u64 + range as u64;
            let names: Vec<u32> = self
                .lists
                .lists
                .range(first..)
                .map(|(&n, _)| n)
                .take_while(|&n| (n as u64) < last)
                .collect();
            for n in names {
                self.lists.lists.remove(&n);
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glListBase.
    pub fn list_base(&mut self, base: u32) {
        record!(self, Command::ListBase(base));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.lists.base = base;
    }

    /// glCallList: executes list `name` (nothing for a name that is not a list, or
    /// beyond GL_MAX_LIST_NESTING levels of nesting).
    pub fn call_list(&mut self, name: u32) {
        record!(self, Command::CallList(name));
        let Some(list) = self.lists.lists.get(&name).cloned() else {
            return;
        };
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        self.lists.depth += 1;
        for cmd in list.iter() {
            self.execute(cmd);
        }
        self.lists.depth -= 1;
    }

    /// glCallLists: executes list base + offset for each offset.
    pub fn call_lists(&mut self, offsets: &[u32]) {
        record!(self, Command::CallLists(offsets.to_vec()));
        for &o in offsets {
            self.call_list(self.lists.base.wrapping_add(o));
        }
    }

    /// The size in bytes of one glCallLists name of type `ty` (None for a bad type).
    pub fn call_lists_size(ty: GLenum) -> Option<usize> {
        Some(match ty {
            GL_BYTE | GL_UNSIGNED_BYTE => 1,
            GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
            GL_3_BYTES => 3,
            GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
            _ => return None,
        })
    }

    /// glCallLists(n, type, lists) with the `n` names as bytes in memory order:
    /// GL_INVALID_VALUE for a negative `n`, GL_INVALID_ENUM for a bad type.
    pub fn call_lists_raw(&mut self, n: i32, ty: GLenum, bytes: &[u8]) {
        if n < 0 {
            self.error(GlError::InvalidValue);
            return;
        }
        let Some(size) = Self::call_lists_size(ty) else {
            self.error(GlError::InvalidEnum);
            return;
        };
        let be = |b: &[u8]| b.iter().fold(0u32, |v, &x| (v << 8) | x as u32);
        let offsets: Vec<u32> = bytes
            .chunks_exact(size)
            .take(n as usize)
            .map(|b| match ty {
                GL_BYTE => b[0] as i8 as i32 as u32,
                GL_UNSIGNED_BYTE => b[0] as u32,
                GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
                GL_INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
                GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                // Mesa converts float names to GLint first, as C does.
                GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i32 as u32,
                _ => be(b),
            })
            .collect();
        self.call_lists(&offsets);
    }

    /// The display-list queries, or None for another name.
    pub(crate) fn query_lists(&self, pname: GLenum) -> Option<crate::query::QueryValue> {
        use crate::query::QueryValue;
        let c = self.lists.compiling.as_ref();
        Some(match pname {
            GL_LIST_INDEX => QueryValue::ints(&[c.map_or(0, |c| c.name as i64)]),
            GL_LIST_MODE => QueryValue::ints(&[c.map_or(0, |c| {
                if c.execute {
                    GL_COMPILE_AND_EXECUTE as i64
                } else {
                    GL_COMPILE as i64
                }
            })]),
            GL_LIST_BASE => QueryValue::ints(&[self.lists.base as i64]),
            GL_MAX_LIST_NESTING => QueryValue::ints(&[MAX_LIST_NESTING as i64]),
            _ => return None,
        })
    }

    /// Runs one recorded command.
    fn execute(&mut self, cmd: &Command) {
        use Command as C;
        match cmd {
            C::Begin(m) => self.begin(*m),
            C::End => self.end(),
            C::Vertex([x, y, z, w]) => self.vertex(*x, *y, *z, *w),
            C::Color([r, g, b, a]) => self.color(*r, *g, *b, *a),
            C::Normal([x, y, z]) => self.normal(*x, *y, *z),
            C::MatrixMode(m) => self.matrix_mode(*m),
            C::LoadIdentity => self.load_identity(),
            C::LoadMatrix(m) => self.load_matrix(m),
            C::MultMatrix(m) => self.mult_matrix(m),
            C::Translate([x, y, z]) => self.translate(*x, *y, *z),
            C::Scale([x, y, z]) => self.scale(*x, *y, *z),
            C::Rotate([a, x, y, z]) => self.rotate(*a, *x, *y, *z),
            C::Ortho([l, r, b, t, n, f]) => self.ortho(*l, *r, *b, *t, *n, *f),
            C::Frustum([l, r, b, t, n, f]) => self.frustum(*l, *r, *b, *t, *n, *f),
            C::PushMatrix => self.push_matrix(),
            C::PopMatrix => self.pop_matrix(),
            C::Viewport([x, y, w, h]) => self.viewport(*x, *y, *w, *h),
            C::DepthRange(n, f) => self.depth_range(*n, *f),
            C::Enable(cap, on) => self.set_enabled(*cap, *on),
            C::ShadeModel(m) => self.shade_model(*m),
            C::PointSize(s) => self.point_size(*s),
            C::LineWidth(w) => self.line_width(*w),
            C::DepthFunc(f) => self.depth_func(*f),
            C::DepthMask(on) => self.depth_mask(*on),
            C::ClearDepth(d) => self.clear_depth(*d),
            C::ClearColor([r, g, b, a]) => self.clear_color(*r, *g, *b, *a),
            C::ColorMask([r, g, b, a]) => self.color_mask(*r, *g, *b, *a),
            C::Scissor([x, y, w, h]) => self.scissor(*x, *y, *w, *h),
            C::Clear(mask) => self.clear(*mask),
            C::Hint(t, m) => self.hint(*t, *m),
            C::Light(l, p, v) => self.light(*l, *p, v),
            C::LightModel(p, v) => self.light_model(*p, v),
            C::Material(f, p, v) => self.material(*f, *p, v),
            C::ColorMaterial(f, m) => self.color_material(*f, *m),
            C::CullFace(m) => self.cull_face(*m),
            C::FrontFace(m) => self.front_face(*m),
            C::PolygonMode(f, m) => self.polygon_mode(*f, *m),
            C::PolygonOffset(f, u) => self.polygon_offset(*f, *u),
            C::RasterPos([x, y, z, w]) => self.raster_pos(*x, *y, *z, *w),
            C::Bitmap { size, moves, bits } => {
                // The bits were unpacked when compiled: draw them with the unpack
                // defaults (and alignment 1), whatever the unpack state is now.
                let saved = self.pixel_store;
                self.pixel_store = crate::readpixels::PixelStore {
                    unpack_alignment: 1,
                    ..Default::default()
                };
                let [xo, yo, xm, ym] = *moves;
                self.bitmap(size[0], size[1], xo, yo, xm, ym, bits);
                self.pixel_store = saved;
            }
            C::CallList(n) => self.call_list(*n),
            C::CallLists(v) => self.call_lists(v),
            C::ListBase(b) => self.list_base(*b),
            C::DrawIndexed(d) => self.draw_indexed(d.mode, &d.positions, &d.normals, &d.indices),
            C::ArrayDraw(mode, v) => self.draw_array_vertices(*mode, v, false),
            C::Eval(e) => self.execute_eval(e),
            C::PushAttrib(m) => self.push_attrib(*m),
            C::LineStipple(f, p) => self.line_stipple(*f, *p),
            C::BlendFunc(s, d) => self.blend_func(*s, *d),
            C::StencilFunc(f, r, m) => self.stencil_func(*f, *r, *m),
            C::DrawImage(i) => self.draw_image(i),
            C::PixelZoom(x, y) => self.pixel_zoom(*x, *y),
            C::StencilOp([a, b, c]) => self.stencil_op(*a, *b, *c),
            C::AlphaFunc(f, r) => self.alpha_func(*f, *r),
            C::Fog(p, v) => self.fog(*p, v),
            C::ClipPlane(p, e) => self.clip_plane(*p, *e),
            C::StencilMask(m) => self.stencil_mask(*m),
            C::ClearStencil(s) => self.clear_stencil(*s),
            C::BlendEquation(m) => self.blend_equation(*m),
            C::BlendColor([r, g, b, a]) => self.blend_color(*r, *g, *b, *a),
            C::PolygonStipple(p) => self.set_polygon_stipple(p),
            C::PopAttrib => self.pop_attrib(),
        }
    }

    /// The bits of a bitmap as glBitmap would read them now, repacked into rows of
    /// ceil(width / 8) bytes, most significant bit first (for recording).
    pub(crate) fn pack_bitmap(&self, width: i32, height: i32, data: &[u8]) -> Vec<u8> {
        if width <= 0 || height <= 0 || data.is_empty() {
            return Vec::new();
        }
        let (w, h) = (width as usize, height as usize);
        let row = w.div_ceil(8);
        // A bitmap too large to keep is compiled as none (it could not be drawn anyway).
        if row.saturating_mul(h) > 1 << 26 {
            return Vec::new();
        }
        let mut out = vec![0u8; row * h];
        for j in 0..h {
            for i in 0..w {
                if self.bitmap_bit(data, width, height, i, j) {
                    out[j * row + i / 8] |= 0x80 >> (i % 8);
                }
            }
        }
        out
    }
}
