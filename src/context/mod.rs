//! `Context`: one GL context's state, framebuffer, pending vertices and error flag, with
//! one method per GL call.
//!
//! Every entry method follows the same steps (GL 1.5 §2.5): refuse calls the spec forbids
//! between glBegin and glEnd, turn raw enums into typed ones and range-check values, and
//! only then change anything; the first failure is recorded in the error flag and the call
//! has no other effect. A state change that affects drawing first draws the vertices
//! waiting in the batch, so that they are drawn with the state they were specified under
//! (Mesa's FLUSH_VERTICES).

mod arrays;
mod attrib;
mod eval;
mod lighting;
mod lists;
mod pixels;
mod raster;

#[cfg(target_arch = "x86_64")]
pub use arrays::index_range_avx2;
pub use arrays::{ArrayPointer, ArrayVertex, ClientArrays, DistinctElements, install_native_range};
pub use attrib::MAX_ATTRIB_STACK_DEPTH;
pub use lists::MAX_LIST_NESTING;
use lists::{Command, IndexedDraw, record};

pub use raster::{MAX_CLIENT_ATTRIB_STACK_DEPTH, RasterPosition};

use glam::{Mat4, Vec3A, Vec4};

use crate::consts::*;
use crate::enums::{
    Capability, DepthFunc, HintMode, HintTarget, MatrixMode, PrimitiveMode, ShadeModel,
};
use crate::error::{ErrorFlag, GlError, GlResult};
use crate::framebuffer::{ClientLayout, Framebuffer, MAX_DIMENSION, PixelRect};
use crate::matrix;
use crate::pipeline::{self, Batch, BatchVertex, DrawState, Scratch};
use crate::query::QueryValue;
use crate::readpixels::{self, PixelStore};
use crate::state::State;
use crate::types::{GLbitfield, GLenum};

/// What a context was created with (OSMesaCreateContextExt's arguments, mapped as Mesa maps
/// them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextConfig {
    /// Depth buffer bits: 0, 16 or 24.
    pub depth_bits: u32,
    /// Stencil bits: 0 or 8.
    pub stencil_bits: u32,
    /// Accumulation buffer bits per channel: 0 or 16.
    pub accum_bits: u32,
}

impl ContextConfig {
    /// The buffers Mesa 22.3's OSMesa makes for a request (`osmesa.c`): depth ≥ 24 or any
    /// depth with stencil gives 24 bits; 16..23 gives 16; less gives none. Any stencil gives
    /// 8 bits; any accumulation buffer 16 bits per channel.
    pub fn from_request(depth: i32, stencil: i32, accum: i32) -> Option<ContextConfig> {
        if depth < 0 || stencil < 0 || accum < 0 {
            return None;
        }
        let depth_bits = if depth > 0 && stencil > 0 || depth >= 24 {
            24
        } else if depth >= 16 {
            16
        } else {
            0
        };
        Some(ContextConfig {
            depth_bits,
            stencil_bits: if stencil > 0 { 8 } else { 0 },
            accum_bits: if accum > 0 { 16 } else { 0 },
        })
    }
}

impl ContextConfig {
    /// The buffers of a GLUT window asking for a depth, stencil or accumulation buffer,
    /// as Mesa's GLX visuals give them (measured with freeglut under Xvfb): a 32-bit depth
    /// buffer alone, or 24 depth bits beside an 8-bit stencil buffer.
    pub fn window(depth: bool, stencil: bool, accum: bool) -> ContextConfig {
        ContextConfig {
            depth_bits: match (depth, stencil) {
                (true, false) => 32,
                (true, true) => 24,
                _ => 0,
            },
            stencil_bits: if stencil { 8 } else { 0 },
            accum_bits: if accum { 16 } else { 0 },
        }
    }
}

impl Default for ContextConfig {
    /// OSMesaCreateContext's buffers: 24 depth bits and 8 stencil bits.
    fn default() -> Self {
        ContextConfig {
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 0,
        }
    }
}

/// A GL context: everything one OSMesa context owns, usable from Rust directly.
#[derive(Debug)]
pub struct Context {
    state: State,
    errors: ErrorFlag,
    config: ContextConfig,
    fb: Framebuffer,
    batch: Batch,
    scratch: Scratch,
    /// The elements of the last array draw, kept for its capacity.
    array_buffer: Vec<ArrayVertex>,
    /// The last indexed draw's distinct elements, kept for their capacity.
    distinct_elements: DistinctElements,
    pixel_store: PixelStore,
    client_stack: Vec<raster::ClientAttribs>,
    attrib_stack: Vec<attrib::SavedAttribs>,
    bitmap_cache: Option<Box<raster::BitmapCache>>,
    lists: lists::DisplayLists,
    arrays: arrays::ClientArrays,
    zoom: [f32; 2],
    eval: eval::EvalState,
    /// The state as of the last draw or glBitmap (Mesa's last state validation).
    validated: Option<raster::Validated>,
    ever_bound: bool,
    dirty: bool,
}

/// The strings of glGetString.
pub mod strings {
    /// GL_VENDOR.
    pub const VENDOR: &str = "litgl";
    /// GL_RENDERER.
    pub const RENDERER: &str = "litgl software rasterizer";
    /// GL_VERSION, in the spec's "major.minor vendor-info" form. 1.1 is the version whose
    /// features litgl covers without gaps that matter here; the text names the rest.
    pub const VERSION: &str =
        "1.1 litgl 0.1.0 (OpenGL 1.5 fixed-function subset: no textures, selection or feedback)";
    /// GL_EXTENSIONS: per-pixel lighting with glShadeModel(GL_PHONG_WIN).
    pub const EXTENSIONS: &str = "GL_WIN_phong_shading";
}

impl Context {
    /// A new context with the spec's initial state and no framebuffer yet.
    pub fn new(config: ContextConfig) -> Context {
        Context {
            state: State::default(),
            errors: ErrorFlag::default(),
            config,
            fb: Framebuffer::default(),
            batch: Batch::default(),
            scratch: Scratch::default(),
            array_buffer: Vec::new(),
            distinct_elements: DistinctElements::default(),
            pixel_store: PixelStore::default(),
            client_stack: Vec::new(),
            attrib_stack: Vec::new(),
            bitmap_cache: None,
            lists: lists::DisplayLists::default(),
            arrays: arrays::ClientArrays::default(),
            zoom: [1.0, 1.0],
            eval: eval::EvalState::default(),
            validated: None,
            ever_bound: false,
            dirty: false,
        }
    }

    /// The buffers this context was created with.
    pub fn config(&self) -> ContextConfig {
        self.config
    }

    /// All queryable state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The memory the draws reuse (for a test to fill it first).
    #[cfg(test)]
    pub(crate) fn scratch_mut(&mut self) -> &mut Scratch {
        &mut self.scratch
    }

    /// The framebuffer (after `finish`, it holds everything drawn so far).
    pub fn framebuffer(&self) -> &Framebuffer {
        &self.fb
    }

    /// The pending error, without clearing it.
    pub fn pending_error(&self) -> Option<GlError> {
        self.errors.peek()
    }

    /// Puts the context back in a usable state after a call was abandoned by a panic:
    /// drops the pending vertices and records GL_OUT_OF_MEMORY, the error whose meaning
    /// ("the state of the GL is undefined") fits an abandoned command.
    pub fn recover_after_panic(&mut self) {
        self.scratch.early.reset();
        self.batch.clear();
        self.scratch = Scratch::default();
        self.error(GlError::OutOfMemory);
    }

    fn error(&mut self, e: GlError) {
        self.errors.record(e);
    }

    /// Records the error of a failed step.
    fn check(&mut self, r: GlResult) {
        if let Err(e) = r {
            self.error(e);
        }
    }

    fn outside_begin_end(&self) -> GlResult {
        if self.batch.open_mode().is_some() {
            Err(GlError::InvalidOperation)
        } else {
            Ok(())
        }
    }

    /// Draws the vertices waiting in the batch.
    pub fn flush_vertices(&mut self) {
        if self.batch.is_empty() {
            return;
        }
        // Mesa flushes its bitmap cache before a draw validates the new state.
        self.flush_bitmap_cache();
        self.validated = Some(raster::Validated::of(&self.state));
        let mut ds = DrawState::new(&self.state, &self.fb);
        if ds.lighting.is_none() && !self.batch.color_varying() {
            // The colour is the same current value for every vertex: Mesa's fragment
            // program reads it as a constant, so it is never interpolated.
            ds.constant_color = self.batch.first_vertex().map(|v| {
                let c = v.color.clamp(Vec4::ZERO, Vec4::ONE).to_array();
                (pipeline::fragment::unorm8x4(c), c)
            });
        }
        pipeline::draw_batch(&ds, &mut self.fb, &self.batch, &mut self.scratch);
        self.scratch.early.reset();
        self.batch.clear();
        self.dirty = true;
    }

    // ---- Framebuffer binding (OSMesaMakeCurrent) -------------------------------------

    /// Binds a framebuffer of `width` x `height` pixels. A different size makes a new,
    /// zero-filled one (the old contents are lost, as in Mesa); the first binding sets the
    /// viewport and scissor box to the whole buffer.
    pub fn bind_framebuffer(&mut self, width: i32, height: i32) -> GlResult {
        self.flush_vertices();
        self.flush_bitmap_cache();
        if width != self.fb.width() || height != self.fb.height() {
            let stencil = self.config.stencil_bits > 0;
            self.fb = Framebuffer::with_stencil(width, height, self.config.depth_bits, stencil)?;
        }
        if !self.ever_bound {
            self.ever_bound = true;
            let vp = &mut self.state.transform.viewport;
            vp.width = width.min(MAX_DIMENSION);
            vp.height = height.min(MAX_DIMENSION);
            self.state.color.scissor = [0, 0, width, height];
        }
        Ok(())
    }

    /// Whether anything was drawn since the last `take_dirty`: Mesa copies to the client
    /// buffer only then.
    pub fn take_dirty(&mut self) -> bool {
        std::mem::take(&mut self.dirty)
    }

    /// Copies the colour buffer into a client buffer.
    pub fn copy_to_client(&self, dst: &mut [u8], layout: &ClientLayout) {
        self.fb.copy_to_client(dst, layout);
    }

    // ---- Begin/End and vertex data (GL 1.5 §2.6, §2.7) -------------------------------

    /// glBegin.
    pub fn begin(&mut self, mode: GLenum) {
        record!(self, Command::Begin(mode));
        let r = (|| {
            let mode = PrimitiveMode::try_from(mode)?;
            self.outside_begin_end()?;
            self.batch.begin(mode);
            Ok(())
        })();
        self.check(r);
    }

    /// glEnd.
    pub fn end(&mut self) {
        record!(self, Command::End);
        if self.batch.open_mode().is_none() {
            self.error(GlError::InvalidOperation);
            return;
        }
        self.close_primitive();
    }

    /// Closes the open primitive; under a display list's semantics its quads are split
    /// first, as Mesa's display-list vertex buffers split them.
    fn close_primitive(&mut self) {
        if self.lists.list_semantics() {
            if let Some((PrimitiveMode::Quads, start)) = self.batch.open()
                && self.batch.open_primitive_sealed()
            {
                // A primitive begun outside the list, sealed in part, ended inside it:
                // its quads are rewritten, so the batch takes the runs that hold it back
                // (never given back while it was open: `seal_run`), and lets go of their
                // shadings.
                if self.batch.unseal_from(start) {
                    self.scratch.early.truncate(start / pipeline::SEALED_RUN);
                }
            }
            self.batch.split_quads_as_list();
        }
        self.batch.end();
    }

    /// glVertex4f (the other glVertex forms reach this with z = 0, w = 1 filled in).
    /// Outside glBegin/glEnd it is ignored.
    #[inline]
    pub fn vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        record!(self, Command::Vertex([x, y, z, w]));
        if self.batch.open_mode().is_none() {
            return;
        }
        if self.batch.run_full() {
            self.seal_run();
        }
        self.batch.push(self.current_vertex(Vec4::new(x, y, z, w)));
    }

    /// Hands the batch's full run of vertices to the drawing pool to be shaded while the
    /// application records the next (`pipeline::early`): with more than one drawing
    /// thread, and not under a display list's semantics (which rewrite a primitive's
    /// vertices at glEnd).
    ///
    /// Only in the list modes (points, lines, triangles, quads) and the strips of
    /// triangles and quads. The lists' meshes send each vertex several times, so
    /// recording is a large share of the work and the cache lets the shading keep pace
    /// with it: sphere_tris_1 took 0.91x the time, sphere_tris_8 0.84x and the
    /// off-screen API scene 0.90x. A mesh's strips send each vertex twice: the overlap
    /// first saved less than the runs cost (the strip spheres took 1.02-1.06x), and
    /// since the sift reads the snapped positions from one array
    /// (`early::BatchMaps::snapped`), it saves more (sphere_strip_1 0.944 of the time
    /// unsealed, faster in 26 of 30 interleaved pairs; sphere_strip_8 0.991, 18 of 30).
    /// Fans, line strips and loops and polygons are left as they were: they send each
    /// vertex once, and no benchmark measures them.
    #[cold]
    fn seal_run(&mut self) {
        let list_mode = matches!(
            self.batch.open_mode(),
            Some(
                PrimitiveMode::Points
                    | PrimitiveMode::Lines
                    | PrimitiveMode::Triangles
                    | PrimitiveMode::Quads
                    | PrimitiveMode::TriangleStrip
                    | PrimitiveMode::QuadStrip
            )
        );
        if !list_mode || !pipeline::early::enabled() || self.lists.list_semantics() {
            return;
        }
        // The runs shaded already give their vertices back, for this one and the next
        // to be recorded into (the recorded vertices then stay in the CPU's caches:
        // the off-screen API scene's 1M vertices went to 61 vectors of 16384 in turn,
        // 48 MB, and storing them took ~1.3x the time of storing into a vector that
        // stays in cache; which vector given back a run takes is the batch's choice,
        // `assembly::RunBuffers`). Not those holding a vertex of an open GL_QUADS
        // primitive, which a display list may still take back to rewrite
        // (`close_primitive`).
        let keep_from = match self.batch.open() {
            Some((PrimitiveMode::Quads, start)) => start / pipeline::SEALED_RUN,
            _ => usize::MAX,
        };
        while self.batch.recycled() < keep_from.min(self.batch.sealed().len())
            && self.scratch.early.run_done(self.batch.recycled())
        {
            if self.batch.recycle_next_run() {
                pipeline::early::note_recycled();
            }
        }
        if let Some((first, run)) = self.batch.seal() {
            let early = &mut self.scratch.early;
            early.start(&self.state, &self.fb, &self.batch, first, run);
        }
    }

    /// A vertex at `position` with the current colour and normal.
    #[inline(always)]
    fn current_vertex(&self, position: Vec4) -> BatchVertex {
        BatchVertex {
            position,
            color: self.state.current.color,
            normal: self.state.current.normal,
        }
    }

    /// glVertex3f's common case, done without a call: a vertex between glBegin and
    /// glEnd while no display list is compiled, with room in the batch. False, with
    /// nothing done, when the call must take `vertex`: the batch has no room outside
    /// glBegin/glEnd or while a list is compiled (`Batch::set_slow`), so that the room
    /// is the one test here (with the two others, glVertex3f took 31 instructions, not 26).
    #[inline(always)]
    pub fn vertex3_fast(&mut self, x: f32, y: f32, z: f32) -> bool {
        let v = self.current_vertex(Vec4::new(x, y, z, 1.0));
        self.batch.push_within_capacity(v)
    }

    /// glNormal3f's common case (no display list compiled), done without a call; false,
    /// with nothing done, when the call must take `normal`.
    #[inline(always)]
    pub fn normal_fast(&mut self, x: f32, y: f32, z: f32) -> bool {
        if self.lists.recording() {
            return false;
        }
        self.set_normal(x, y, z);
        true
    }

    /// glColor4f (integer forms are converted by `color_from_*` first).
    #[inline]
    pub fn color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        record!(self, Command::Color([r, g, b, a]));
        let c = Vec4::new(r, g, b, a);
        if self.batch.open_mode().is_some() {
            self.batch.mark_color_varying();
        } else if !self.batch.color_varying() && c != self.state.current.color {
            // Following Mesa's vbo: outside glBegin/glEnd the colour is a current value,
            // not a vertex attribute; what was drawn with the old one is drawn first.
            self.flush_vertices();
        }
        self.state.current.color = c;
        if self.state.lighting.color_material_enabled {
            self.track_color();
        }
    }

    /// glNormal3f.
    #[inline]
    pub fn normal(&mut self, x: f32, y: f32, z: f32) {
        record!(self, Command::Normal([x, y, z]));
        self.set_normal(x, y, z);
    }

    #[inline(always)]
    fn set_normal(&mut self, x: f32, y: f32, z: f32) {
        // A 16-byte vector, written with one store: glVertex reads it back whole, and a
        // read that spans several narrower stores waits until they retire.
        self.state.current.normal = Vec3A::new(x, y, z);
    }

    /// glDrawElements(mode, ...) over client arrays of positions and normals (three
    /// floats per vertex each), as GLUT draws its shapes: one primitive of `mode` whose
    /// vertices are `indices` into the arrays. As with GL 1.1 vertex arrays, the current
    /// normal is left as it was (array elements do not change current attributes), and a
    /// call between glBegin and glEnd is GL_INVALID_OPERATION.
    pub fn draw_indexed(
        &mut self,
        mode: GLenum,
        positions: &[f32],
        normals: &[f32],
        indices: &[u32],
    ) {
        record!(
            self,
            Command::DrawIndexed(Box::new(IndexedDraw {
                mode,
                positions: positions.to_vec(),
                normals: normals.to_vec(),
                indices: indices.to_vec()
            }))
        );
        let r = (|| {
            self.outside_begin_end()?;
            PrimitiveMode::try_from(mode)
        })();
        let mode = match r {
            Ok(m) => m,
            Err(e) => {
                self.error(e);
                return;
            }
        };
        // Straight into the batch, not through glBegin/glVertex (which a display list
        // compiled with GL_COMPILE_AND_EXECUTE would record a second time).
        let (color, mut normal) = (self.state.current.color, self.state.current.normal);
        self.batch.begin(mode);
        for &i in indices {
            let i = i as usize * 3;
            if let Some(n) = normals.get(i..i + 3) {
                normal = Vec3A::new(n[0], n[1], n[2]);
            }
            if let Some(p) = positions.get(i..i + 3) {
                self.batch.push(BatchVertex {
                    position: Vec4::new(p[0], p[1], p[2], 1.0),
                    color,
                    normal,
                });
            }
        }
        self.close_primitive();
    }

    /// glLineStipple: the repeat factor is clamped to [1, 256].
    pub fn line_stipple(&mut self, factor: i32, pattern: u16) {
        record!(self, Command::LineStipple(factor, pattern));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.flush_vertices();
        self.state.raster.stipple_repeat = factor.clamp(1, 256);
        self.state.raster.stipple_pattern = pattern;
    }

    /// glBlendFunc (GL_SRC_ALPHA_SATURATE is a source factor only).
    pub fn blend_func(&mut self, src: GLenum, dst: GLenum) {
        record!(self, Command::BlendFunc(src, dst));
        let r = (|| {
            self.outside_begin_end()?;
            use crate::pipeline::blend::Factor;
            if Factor::from_gl(src).is_none()
                || Factor::from_gl(dst).is_none()
                || dst == GL_SRC_ALPHA_SATURATE
            {
                return Err(GlError::InvalidEnum);
            }
            self.flush_vertices();
            self.state.color.blend_func = [src, dst];
            Ok(())
        })();
        self.check(r);
    }

    /// glBlendEquation.
    pub fn blend_equation(&mut self, mode: GLenum) {
        record!(self, Command::BlendEquation(mode));
        let r = (|| {
            self.outside_begin_end()?;
            crate::pipeline::blend::Equation::from_gl(mode).ok_or(GlError::InvalidEnum)?;
            self.flush_vertices();
            self.state.color.blend_equation = mode;
            Ok(())
        })();
        self.check(r);
    }

    /// glBlendColor (clamped to [0, 1], as GL 1.5 stores it).
    pub fn blend_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        record!(self, Command::BlendColor([r, g, b, a]));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.flush_vertices();
        let c = Vec4::new(r, g, b, a);
        self.state.color.blend_color = if c.is_nan() {
            Vec4::ZERO
        } else {
            c.clamp(Vec4::ZERO, Vec4::ONE)
        };
    }

    /// glClipPlane: the plane in object coordinates, kept in eye coordinates (times the
    /// inverse of the current modelview matrix).
    pub fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) {
        record!(self, Command::ClipPlane(plane, equation));
        let r = (|| {
            self.outside_begin_end()?;
            let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
            if i >= 6 {
                return Err(GlError::InvalidEnum);
            }
            self.flush_vertices();
            let e = equation.map(|v| v as f32);
            self.state.transform.clip_planes[i] =
                matrix::plane_times_inverse(e, self.state.transform.modelview.top());
            Ok(())
        })();
        self.check(r);
    }

    /// glGetClipPlane: the eye-space equation of a clip plane.
    pub fn get_clip_plane(&mut self, plane: GLenum) -> Option<[f64; 4]> {
        let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return None;
        }
        if i >= 6 {
            self.error(GlError::InvalidEnum);
            return None;
        }
        Some(self.state.transform.clip_planes[i].map(|v| v as f64))
    }

    /// glFog{f,i}\[v\]: `params` holds one value, or four for GL_FOG_COLOR.
    pub fn fog(&mut self, pname: GLenum, params: &[f32]) {
        record!(self, Command::Fog(pname, params.to_vec()));
        let r = (|| {
            self.outside_begin_end()?;
            let v = *params.first().ok_or(GlError::InvalidEnum)?;
            let f = &mut self.state.fog;
            let mut next = *f;
            match pname {
                GL_FOG_MODE => match v as GLenum {
                    m @ (GL_LINEAR | GL_EXP | GL_EXP2) if v == m as f32 => next.mode = m,
                    _ => return Err(GlError::InvalidEnum),
                },
                GL_FOG_DENSITY if v < 0.0 => return Err(GlError::InvalidValue),
                GL_FOG_DENSITY => next.density = v,
                GL_FOG_START => next.start = v,
                GL_FOG_END => next.end = v,
                GL_FOG_INDEX => next.index = v,
                GL_FOG_COLOR if params.len() >= 4 => {
                    let c = Vec4::new(params[0], params[1], params[2], params[3]);
                    next.color = if c.is_nan() {
                        Vec4::ZERO
                    } else {
                        c.clamp(Vec4::ZERO, Vec4::ONE)
                    };
                }
                _ => return Err(GlError::InvalidEnum),
            }
            self.flush_vertices();
            self.state.fog = next;
            Ok(())
        })();
        self.check(r);
    }

    /// glAlphaFunc (the reference value is clamped to [0, 1]).
    pub fn alpha_func(&mut self, func: GLenum, reference: f32) {
        record!(self, Command::AlphaFunc(func, reference));
        let r = (|| {
            self.outside_begin_end()?;
            let f = DepthFunc::try_from(func)?;
            self.flush_vertices();
            self.state.color.alpha_func = f;
            self.state.color.alpha_ref = if reference > 0.0 {
                reference.min(1.0)
            } else {
                0.0
            };
            Ok(())
        })();
        self.check(r);
    }

    /// glStencilFunc.
    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        record!(self, Command::StencilFunc(func, reference, mask));
        let r = (|| {
            self.outside_begin_end()?;
            let f = DepthFunc::try_from(func)?;
            self.flush_vertices();
            let s = &mut self.state.stencil;
            (s.func, s.reference, s.value_mask) = (f, reference, mask);
            Ok(())
        })();
        self.check(r);
    }

    /// glStencilOp: GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT,
    /// GL_INCR_WRAP, GL_DECR_WRAP.
    pub fn stencil_op(&mut self, fail: GLenum, zfail: GLenum, zpass: GLenum) {
        record!(self, Command::StencilOp([fail, zfail, zpass]));
        let r = (|| {
            self.outside_begin_end()?;
            let ok = |op: GLenum| {
                matches!(
                    op,
                    GL_KEEP
                        | GL_ZERO
                        | GL_REPLACE
                        | GL_INCR
                        | GL_DECR
                        | GL_INVERT
                        | GL_INCR_WRAP
                        | GL_DECR_WRAP
                )
            };
            if !(ok(fail) && ok(zfail) && ok(zpass)) {
                return Err(GlError::InvalidEnum);
            }
            self.flush_vertices();
            self.state.stencil.ops = [fail, zfail, zpass];
            Ok(())
        })();
        self.check(r);
    }

    /// glStencilMask.
    pub fn stencil_mask(&mut self, mask: u32) {
        record!(self, Command::StencilMask(mask));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.flush_vertices();
        self.state.stencil.write_mask = mask;
    }

    /// glClearStencil.
    pub fn clear_stencil(&mut self, s: i32) {
        record!(self, Command::ClearStencil(s));
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.state.stencil.clear = s;
    }

    /// glRect: the rectangle with corners (x1, y1) and (x2, y2) at z = 0. Following
    /// Mesa (`vbo_exec_Rectf`), drawn as one GL_QUADS quad (the spec's polygon looks the
    /// same, every vertex having the current attributes).
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.begin(GL_QUADS);
        self.vertex(x1, y1, 0.0, 1.0);
        self.vertex(x2, y1, 0.0, 1.0);
        self.vertex(x2, y2, 0.0, 1.0);
        self.vertex(x1, y2, 0.0, 1.0);
        self.end();
    }

    // ---- Matrices (GL 1.5 §2.11.2) ---------------------------------------------------

    fn matrix_op(&mut self, f: impl FnOnce(&Mat4) -> Option<Mat4>) {
        if let Err(e) = self.outside_begin_end() {
            self.error(e);
            return;
        }
        self.flush_vertices();
        let top = self.state.transform.current_stack_mut().top_mut();
        if let Some(m) = f(top) {
            *top = m;
        }
    }

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: GLenum) {
        record!(self, Command::MatrixMode(mode));
        let r = (|| {
            let mode = MatrixMode::try_from(mode)?;
            self.outside_begin_end()?;
            self.state.transform.matrix_mode = mode;
            Ok(())
        })();
        self.check(r);
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) {
        record!(self, Command::LoadIdentity);
        self.matrix_op(|_| Some(Mat4::IDENTITY));
    }

    /// glLoadMatrixf: `m` in GL's column-major order.
    pub fn load_matrix(&mut self, m: &[f32; 16]) {
        record!(self, Command::LoadMatrix(*m));
        let m = Mat4::from_cols_array(m);
        self.matrix_op(|_| Some(m));
    }

    /// glMultMatrixf: the current matrix becomes current × m.
    pub fn mult_matrix(&mut self, m: &[f32; 16]) {
        record!(self, Command::MultMatrix(*m));
        let m = Mat4::from_cols_array(m);
        self.matrix_op(|top| Some(matrix::mul(top, &m)));
    }

    /// glTranslatef.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        record!(self, Command::Translate([x, y, z]));
        self.matrix_op(|top| Some(matrix::translate(top, x, y, z)));
    }

    /// glScalef.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        record!(self, Command::Scale([x, y, z]));
        self.matrix_op(|top| Some(matrix::scale(top, x, y, z)));
    }

    /// glRotatef: `angle` degrees about (x, y, z).
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        record!(self, Command::Rotate([angle, x, y, z]));
        self.matrix_op(|top| matrix::rotation(angle, x, y, z).map(|r| matrix::mul(top, &r)));
    }

    /// glOrtho. GL_INVALID_VALUE when left = right, bottom = top or near = far.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        record!(self, Command::Ortho([l, r, b, t, n, f]));
        if l == r || b == t || n == f {
            self.outside_or(GlError::InvalidValue);
            return;
        }
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        self.matrix_op(|top| Some(matrix::mul(top, &matrix::ortho(l, r, b, t, n, f))));
    }

    /// glFrustum. GL_INVALID_VALUE when near or far ≤ 0, left = right, bottom = top or
    /// near = far.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        record!(self, Command::Frustum([l, r, b, t, n, f]));
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            self.outside_or(GlError::InvalidValue);
            return;
        }
        let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
        self.matrix_op(|top| Some(matrix::mul(top, &matrix::frustum(l, r, b, t, n, f))));
    }

    /// Records GL_INVALID_OPERATION inside glBegin/glEnd, else `e`.
    fn outside_or(&mut self, e: GlError) {
        match self.outside_begin_end() {
            Err(inside) => self.error(inside),
            Ok(()) => self.error(e),
        }
    }

    /// glPushMatrix.
    pub fn push_matrix(&mut self) {
        record!(self, Command::PushMatrix);
        let r = (|| {
            self.outside_begin_end()?;
            self.state.transform.current_stack_mut().push()
        })();
        self.check(r);
    }

    /// glPopMatrix.
    pub fn pop_matrix(&mut self) {
        record!(self, Command::PopMatrix);
        let r = (|| {
            self.outside_begin_end()?;
            if self.state.transform.current_stack().depth() > 1 {
                self.flush_vertices();
            }
            self.state.transform.current_stack_mut().pop()
        })();
        self.check(r);
    }

    /// glViewport. Sizes are clamped to GL_MAX_VIEWPORT_DIMS; negative ones are
    /// GL_INVALID_VALUE.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        record!(self, Command::Viewport([x, y, width, height]));
        let r = (|| {
            self.outside_begin_end()?;
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            self.flush_vertices();
            let vp = &mut self.state.transform.viewport;
            vp.x = x;
            vp.y = y;
            vp.width = width.min(MAX_DIMENSION);
            vp.height = height.min(MAX_DIMENSION);
            Ok(())
        })();
        self.check(r);
    }

    /// glDepthRange: both values clamped to [0, 1].
    pub fn depth_range(&mut self, near: f64, far: f64) {
        record!(self, Command::DepthRange(near, far));
        let r = (|| {
            self.outside_begin_end()?;
            self.flush_vertices();
            self.state.transform.depth_range.near = clamp01(near);
            self.state.transform.depth_range.far = clamp01(far);
            Ok(())
        })();
        self.check(r);
    }

    // ---- Enables (GL 1.5 §2.11.3 and the state tables) -------------------------------

    /// glEnable / glDisable.
    pub fn set_enabled(&mut self, cap: GLenum, on: bool) {
        record!(self, Command::Enable(cap, on));
        if self.eval_capability(cap, on) {
            return;
        }
        let r = (|| {
            let cap = Capability::try_from(cap)?;
            self.outside_begin_end()?;
            if self.enabled(cap) != on {
                self.flush_vertices();
                *self.enable_flag(cap) = on;
                // Enabling colour material makes the tracked parameters take the current
                // colour at once (GL 1.5 §2.14.3; Mesa 22.3 waits for the next glColor,
                // which draws the same pixels but reads back differently).
                if cap == Capability::ColorMaterial && on {
                    self.track_color();
                }
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glIsEnabled.
    pub fn is_enabled(&mut self, cap: GLenum) -> bool {
        if let Some(on) = self.client_state_enabled(cap) {
            return on;
        }
        if let Some(on) = self.eval_enabled(cap) {
            return on;
        }
        let r = (|| {
            let cap = Capability::try_from(cap)?;
            self.outside_begin_end()?;
            Ok(self.enabled(cap))
        })();
        r.unwrap_or_else(|e| {
            self.error(e);
            false
        })
    }

    fn enabled(&self, cap: Capability) -> bool {
        self.state.enabled(cap)
    }

    fn enable_flag(&mut self, cap: Capability) -> &mut bool {
        self.state.enable_flag(cap)
    }

    // ---- Rasterization state (GL 1.5 §3.3-3.5, §2.14.7) -----------------------------

    /// glShadeModel.
    pub fn shade_model(&mut self, mode: GLenum) {
        record!(self, Command::ShadeModel(mode));
        let r = (|| {
            let mode = ShadeModel::try_from(mode)?;
            self.outside_begin_end()?;
            if self.state.raster.shade_model != mode {
                self.flush_vertices();
                self.state.raster.shade_model = mode;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glPointSize: GL_INVALID_VALUE unless size > 0.
    pub fn point_size(&mut self, size: f32) {
        record!(self, Command::PointSize(size));
        let r = (|| {
            self.outside_begin_end()?;
            if size.is_nan() || size <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            if self.state.raster.point_size != size {
                self.flush_vertices();
                self.state.raster.point_size = size;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glLineWidth: GL_INVALID_VALUE unless width > 0.
    pub fn line_width(&mut self, width: f32) {
        record!(self, Command::LineWidth(width));
        let r = (|| {
            self.outside_begin_end()?;
            if width.is_nan() || width <= 0.0 {
                return Err(GlError::InvalidValue);
            }
            if self.state.raster.line_width != width {
                self.flush_vertices();
                self.state.raster.line_width = width;
            }
            Ok(())
        })();
        self.check(r);
    }

    // ---- Per-fragment state and buffers (GL 1.5 §4.1, §4.2) ---------------------------

    /// glDepthFunc.
    pub fn depth_func(&mut self, func: GLenum) {
        record!(self, Command::DepthFunc(func));
        let r = (|| {
            let func = DepthFunc::try_from(func)?;
            self.outside_begin_end()?;
            if self.state.depth.func != func {
                self.flush_vertices();
                self.state.depth.func = func;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glDepthMask.
    pub fn depth_mask(&mut self, on: bool) {
        record!(self, Command::DepthMask(on));
        let r = (|| {
            self.outside_begin_end()?;
            if self.state.depth.write_mask != on {
                self.flush_vertices();
                self.state.depth.write_mask = on;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glClearDepth: clamped to [0, 1].
    pub fn clear_depth(&mut self, depth: f64) {
        record!(self, Command::ClearDepth(depth));
        let r = (|| {
            self.outside_begin_end()?;
            self.state.depth.clear = clamp01(depth);
            Ok(())
        })();
        self.check(r);
    }

    /// glClearColor: each channel clamped to [0, 1].
    pub fn clear_color(&mut self, r: f32, g: f32, b: f32, a: f32) {
        record!(self, Command::ClearColor([r, g, b, a]));
        let res = (|| {
            self.outside_begin_end()?;
            self.state.color.clear_color = Vec4::new(r, g, b, a).map(|c| clamp01(c as f64) as f32);
            Ok(())
        })();
        self.check(res);
    }

    /// glColorMask.
    pub fn color_mask(&mut self, r: bool, g: bool, b: bool, a: bool) {
        record!(self, Command::ColorMask([r, g, b, a]));
        let res = (|| {
            self.outside_begin_end()?;
            let mask = [r, g, b, a];
            if self.state.color.color_mask != mask {
                self.flush_vertices();
                self.state.color.color_mask = mask;
            }
            Ok(())
        })();
        self.check(res);
    }

    /// glScissor: GL_INVALID_VALUE for a negative size.
    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        record!(self, Command::Scissor([x, y, width, height]));
        let r = (|| {
            self.outside_begin_end()?;
            if width < 0 || height < 0 {
                return Err(GlError::InvalidValue);
            }
            let b = [x, y, width, height];
            if self.state.color.scissor != b {
                self.flush_vertices();
                self.state.color.scissor = b;
            }
            Ok(())
        })();
        self.check(r);
    }

    /// glClear: GL_INVALID_VALUE for bits other than the four buffer bits.
    pub fn clear(&mut self, mask: GLbitfield) {
        record!(self, Command::Clear(mask));
        let r = (|| {
            self.outside_begin_end()?;
            let known = GL_COLOR_BUFFER_BIT
                | GL_DEPTH_BUFFER_BIT
                | GL_STENCIL_BUFFER_BIT
                | GL_ACCUM_BUFFER_BIT;
            if mask & !known != 0 {
                return Err(GlError::InvalidValue);
            }
            self.flush_vertices();
            self.flush_bitmap_cache();
            let rect: PixelRect = pipeline::clip_rect(&self.state, &self.fb);
            if mask & GL_COLOR_BUFFER_BIT != 0 {
                let c = self.state.color.clear_color.to_array();
                let value = pipeline::fragment::unorm8x4(c);
                self.fb
                    .clear_color(rect, value, self.state.color.color_mask);
            }
            if mask & GL_STENCIL_BUFFER_BIT != 0 {
                let s = &self.state.stencil;
                self.fb
                    .clear_stencil(rect, s.clear as u8, s.write_mask as u8);
            }
            if mask & GL_DEPTH_BUFFER_BIT != 0 && self.state.depth.write_mask {
                let max = self.fb.depth_max() as f32;
                let value = pipeline::fragment::quantize_depth(self.state.depth.clear as f32, max);
                self.fb.clear_depth(rect, value);
            }
            self.dirty = true;
            Ok(())
        })();
        self.check(r);
    }

    // ---- Other state -----------------------------------------------------------------

    /// glHint.
    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        record!(self, Command::Hint(target, mode));
        let r = (|| {
            let target = HintTarget::try_from(target)?;
            let mode = HintMode::try_from(mode)?;
            self.outside_begin_end()?;
            let h = &mut self.state.hints;
            *match target {
                HintTarget::PerspectiveCorrection => &mut h.perspective_correction,
                HintTarget::PointSmooth => &mut h.point_smooth,
                HintTarget::LineSmooth => &mut h.line_smooth,
                HintTarget::PolygonSmooth => &mut h.polygon_smooth,
                HintTarget::Fog => &mut h.fog,
                HintTarget::Phong => &mut h.phong,
            } = mode;
            Ok(())
        })();
        self.check(r);
    }

    /// glPixelStorei (the pack and unpack alignments and row lengths).
    pub fn pixel_store(&mut self, pname: GLenum, value: i32) {
        let r = (|| {
            self.outside_begin_end()?;
            self.pixel_store.set(pname, value)
        })();
        self.check(r);
    }

    /// glFlush: draws everything pending.
    pub fn flush(&mut self) {
        match self.outside_begin_end() {
            Ok(()) => {
                self.flush_vertices();
                self.flush_bitmap_cache();
            }
            Err(e) => self.error(e),
        }
    }

    /// glFinish: draws everything pending (drawing is synchronous, so this is glFlush).
    pub fn finish(&mut self) {
        self.flush();
    }

    /// glGetError: the pending error, cleared. Inside glBegin/glEnd it returns
    /// GL_NO_ERROR and records GL_INVALID_OPERATION, as Mesa does.
    pub fn get_error(&mut self) -> GLenum {
        if self.outside_begin_end().is_err() {
            self.error(GlError::InvalidOperation);
            return GL_NO_ERROR;
        }
        self.errors.take()
    }

    /// glGetString: None (and GL_INVALID_ENUM) for an unknown name.
    pub fn get_string(&mut self, name: GLenum) -> Option<&'static str> {
        let r = (|| {
            self.outside_begin_end()?;
            match name {
                GL_VENDOR => Ok(strings::VENDOR),
                GL_RENDERER => Ok(strings::RENDERER),
                GL_VERSION => Ok(strings::VERSION),
                GL_EXTENSIONS => Ok(strings::EXTENSIONS),
                _ => Err(GlError::InvalidEnum),
            }
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// glGet*v: the values of `pname`, or None (and the error recorded).
    pub fn get(&mut self, pname: GLenum) -> Option<QueryValue> {
        let r = (|| {
            self.outside_begin_end()?;
            crate::get::query(self, pname)
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    pub(crate) fn pixel_store_state(&self) -> &PixelStore {
        &self.pixel_store
    }

    /// glReadPixels, into `dst`. `dst_len` tells how many bytes the caller's buffer holds;
    /// use `read_pixels_len` to learn how many the call needs.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
        dst: &mut [u8],
    ) {
        let r = (|| {
            self.outside_begin_end()?;
            let req = readpixels::Request::new(x, y, width, height, format, ty, &self.fb)?;
            self.flush_vertices();
            self.flush_bitmap_cache();
            req.read(&self.fb, &self.pixel_store, dst);
            Ok(())
        })();
        self.check(r);
    }

    /// The number of bytes glReadPixels writes for these arguments (0 when they are in
    /// error; the call itself then records the error).
    pub fn read_pixels_len(&self, width: i32, height: i32, format: GLenum, ty: GLenum) -> usize {
        readpixels::Request::new(0, 0, width, height, format, ty, &self.fb)
            .map(|r| r.len(&self.pixel_store))
            .unwrap_or(0)
    }

    /// litglWritePNG: draws everything pending and writes the colour buffer to `path`.
    pub fn write_png(&mut self, path: &std::path::Path) -> Result<(), String> {
        self.write_png_as(path, false)
    }

    /// Writes the colour buffer to `path` like `write_png`, with alpha 255 when `opaque`
    /// (how a window without an alpha channel reads back).
    pub fn write_png_as(&mut self, path: &std::path::Path, opaque: bool) -> Result<(), String> {
        if self.outside_begin_end().is_err() {
            self.error(GlError::InvalidOperation);
            return Err("called between glBegin and glEnd".into());
        }
        self.flush_vertices();
        self.flush_bitmap_cache();
        if self.fb.width() == 0 {
            return Err("no framebuffer is bound".into());
        }
        self.fb.write_png(path, opaque)
    }
}

fn clamp01(v: f64) -> f64 {
    if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) }
}

/// GL's integer-to-float colour conversions (GL 1.5 table 2.9), in the precision Mesa
/// 22.3 uses for glColor (`macros.h`): unsigned c / (2^n − 1); signed (2c + 1) / (2^n − 1).
pub mod color_conv {
    /// GLubyte.
    pub fn from_u8(c: u8) -> f32 {
        c as f32 / 255.0
    }
    /// GLbyte.
    pub fn from_i8(c: i8) -> f32 {
        (2.0 * c as f32 + 1.0) * (1.0 / 255.0)
    }
    /// GLushort.
    pub fn from_u16(c: u16) -> f32 {
        c as f32 * (1.0 / 65535.0)
    }
    /// GLshort.
    pub fn from_i16(c: i16) -> f32 {
        (2.0 * c as f32 + 1.0) * (1.0 / 65535.0)
    }
    /// GLuint.
    pub fn from_u32(c: u32) -> f32 {
        (c as f64 * (1.0 / 4294967295.0)) as f32
    }
    /// GLint.
    pub fn from_i32(c: i32) -> f32 {
        ((2.0 * c as f64 + 1.0) * (1.0 / 4294967295.0)) as f32
    }

    #[cfg(test)]
    mod tests {
        use super::*;
        use crate::pipeline::fragment::unorm8;

        #[test]
        fn integer_colours_convert_as_mesa_draws_them() {
            // glColor4b(127, 64, -128, 1) -> 255 129 0 3 (mesa-behavior.md §7).
            let b = [127i8, 64, -128, 1].map(|c| unorm8(from_i8(c)));
            assert_eq!(b, [255, 129, 0, 3]);
            // glColor4s(16384, 32767, -1, 0) -> 128 255 0 0.
            let s = [16384i16, 32767, -1, 0].map(|c| unorm8(from_i16(c)));
            assert_eq!(s, [128, 255, 0, 0]);
            // glColor4us(0x8080, 0x7f7f, 0x0101, 0xffff) -> 128 127 1 255.
            let us = [0x8080u16, 0x7f7f, 0x0101, 0xffff].map(|c| unorm8(from_u16(c)));
            assert_eq!(us, [128, 127, 1, 255]);
            assert!((0..=255u8).all(|c| unorm8(from_u8(c)) == c));
        }
    }
}
