//! The fuzz decoder of the C API, shared by the seeded run in tests/fuzz_calls.rs and the
//! cargo-fuzz target in fuzz/: a source of decisions (a seeded xorshift generator, or the
//! fuzzer's bytes) decodes into calls on a current OSMesa context (glBegin/glEnd in any
//! order, vertices and colours with NaN, infinities and huge values, matrices with
//! degenerate arguments and stack overflows, random enables, lights and materials,
//! rasterization state, display lists, vertex arrays, bitmaps and pixels, evaluators, GLU
//! quadrics and GLUT shapes, the attribute stacks and glReadPixels). Every pointer passed
//! points into a buffer the decoder owns and keeps alive, sized for everything the call
//! may read or write.
//!
//! Properties checked after every call: the error is one the GL defines, no panic was
//! caught at the C boundary, and a call that is one GL command and gives an error (other
//! than GL_OUT_OF_MEMORY) changes no queried state (tests/common/snapshot.rs). The same
//! decisions give the same bytes.

use std::ffi::c_void;
use std::ptr;

use litgl::consts::*;
use litgl::ffi::eval::*;
use litgl::ffi::gl::*;
use litgl::ffi::glu::*;
use litgl::ffi::glut::*;
use litgl::ffi::osmesa::*;
use litgl::glu::{
    GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE,
    GLU_SMOOTH,
};
use litgl::types::*;

use super::snapshot::{LIGHT_PARAMS as LIGHT_PNAMES, Snapshot, snapshot};

const W: i32 = 64;
const H: i32 = 48;
/// The largest array element index any draw names (the array buffers hold it).
const MAX_INDEX: u32 = 63;
/// The largest array stride the test passes, and the largest element (4 doubles).
const MAX_STRIDE: i32 = 64;
const ARRAY_BYTES: usize = (MAX_INDEX as usize) * (MAX_STRIDE as usize) + 32;
/// Bytes for the biggest glReadPixels the test makes (W x H GL_RGBA GL_FLOAT).
const READ_BYTES: usize = (W * H * 16) as usize;

const ERRORS: [GLenum; 7] = [
    GL_NO_ERROR,
    GL_INVALID_ENUM,
    GL_INVALID_VALUE,
    GL_INVALID_OPERATION,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    GL_OUT_OF_MEMORY,
];

/// Where the decoder's decisions come from: a seeded xorshift64* generator, or a
/// fuzzer's bytes (read from the front; zeros once they run out).
enum Source {
    Xorshift(u64),
    Bytes { data: Vec<u8>, at: usize },
}

/// The decoder's decisions.
pub struct Rng(Source);

impl Rng {
    /// Decisions from a seed.
    pub fn new(seed: u64) -> Rng {
        Rng(Source::Xorshift(
            seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1,
        ))
    }
    /// Decisions read from `data`.
    pub fn from_bytes(data: &[u8]) -> Rng {
        Rng(Source::Bytes {
            data: data.to_vec(),
            at: 0,
        })
    }
    /// Whether a byte source has been read to its end (never, for a seed).
    pub fn exhausted(&self) -> bool {
        match &self.0 {
            Source::Xorshift(_) => false,
            Source::Bytes { data, at } => *at >= data.len(),
        }
    }
    fn take(&mut self, bytes: usize) -> u64 {
        match &mut self.0 {
            Source::Xorshift(x) => {
                *x ^= *x >> 12;
                *x ^= *x << 25;
                *x ^= *x >> 27;
                x.wrapping_mul(0x2545_F491_4F6C_DD1D)
            }
            Source::Bytes { data, at } => {
                let mut v = 0u64;
                for _ in 0..bytes {
                    v = (v << 8) | data.get(*at).copied().unwrap_or(0) as u64;
                    *at += 1;
                }
                v
            }
        }
    }
    fn next(&mut self) -> u64 {
        self.take(8)
    }
    /// A value below `n`: one byte of a byte source when `n` fits in one.
    fn below(&mut self, n: u32) -> u32 {
        let v = match self.0 {
            Source::Xorshift(_) => self.take(8) >> 32,
            Source::Bytes { .. } if n <= 256 => self.take(1),
            Source::Bytes { .. } => self.take(4),
        };
        (v % n as u64) as u32
    }
    fn range(&mut self, lo: i32, hi: i32) -> i32 {
        lo + self.below((hi - lo + 1) as u32) as i32
    }
    fn chance(&mut self, one_in: u32) -> bool {
        self.below(one_in) == 0
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len() as u32) as usize]
    }
    /// A float, often a nasty one.
    fn f(&mut self) -> f32 {
        if self.chance(6) {
            self.pick(&[
                f32::NAN,
                f32::INFINITY,
                f32::NEG_INFINITY,
                1e30,
                -1e30,
                -0.0,
                0.0,
                1.0,
                -1.0,
                f32::MIN_POSITIVE,
                f32::MAX,
                1e-30,
            ])
        } else if self.chance(4) {
            (self.range(-1000, 1000) as f32) * 0.1
        } else {
            (self.range(-2000, 2000) as f32) * 0.001
        }
    }
    fn d(&mut self) -> f64 {
        self.f() as f64
    }
    fn f4(&mut self) -> [f32; 4] {
        [self.f(), self.f(), self.f(), self.f()]
    }
    /// An integer for state-only calls: small, or at the edges of the type.
    fn int(&mut self) -> i32 {
        if self.chance(5) {
            self.pick(&[i32::MAX, i32::MIN, i32::MAX / 2, -1, 0, 1 << 20, -(1 << 20)])
        } else {
            self.range(-8, 80)
        }
    }
    /// An enum from `valid`, or now and then an arbitrary value.
    fn en(&mut self, valid: &[GLenum]) -> GLenum {
        if self.chance(8) {
            if self.chance(2) {
                self.next() as u32
            } else {
                self.below(0x10000)
            }
        } else {
            self.pick(valid)
        }
    }
}

const MODES: [GLenum; 10] = [
    GL_POINTS,
    GL_LINES,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_TRIANGLES,
    GL_TRIANGLE_STRIP,
    GL_TRIANGLE_FAN,
    GL_QUADS,
    GL_QUAD_STRIP,
    GL_POLYGON,
];

const CAPS: [GLenum; 50] = [
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT7,
    GL_DEPTH_TEST,
    GL_CULL_FACE,
    GL_BLEND,
    GL_STENCIL_TEST,
    GL_ALPHA_TEST,
    GL_FOG,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE5,
    GL_SCISSOR_TEST,
    GL_LINE_STIPPLE,
    GL_POLYGON_STIPPLE,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL,
    GL_POINT_SMOOTH,
    GL_LINE_SMOOTH,
    GL_POLYGON_SMOOTH,
    GL_DITHER,
    GL_COLOR_LOGIC_OP,
    GL_TEXTURE_2D,
    GL_AUTO_NORMAL,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_2,
    GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY,
    GL_TEXTURE_COORD_ARRAY,
    GL_INDEX_ARRAY,
    GL_EDGE_FLAG_ARRAY,
    GL_CLIP_PLANE3,
    GL_LIGHT5,
    GL_TEXTURE_1D,
    GL_INDEX_LOGIC_OP,
];

const FUNCS: [GLenum; 8] = [
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
];

const BLEND: [GLenum; 15] = [
    GL_ZERO,
    GL_ONE,
    GL_SRC_COLOR,
    GL_ONE_MINUS_SRC_COLOR,
    GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA,
    GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA,
    GL_SRC_ALPHA_SATURATE,
    GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA,
    GL_ONE_MINUS_CONSTANT_ALPHA,
];

const STENCIL_OPS: [GLenum; 8] = [
    GL_KEEP,
    GL_ZERO,
    GL_REPLACE,
    GL_INCR,
    GL_DECR,
    GL_INVERT,
    GL_INCR_WRAP,
    GL_DECR_WRAP,
];

const FACES: [GLenum; 3] = [GL_FRONT, GL_BACK, GL_FRONT_AND_BACK];

const LIGHTS: [GLenum; 8] = [
    GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
];

const MATERIAL_PNAMES: [GLenum; 7] = [
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_EMISSION,
    GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE,
    GL_COLOR_INDEXES,
];

const ARRAY_TYPES: [GLenum; 8] = [
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_DOUBLE,
];

const LIST_TYPES: [GLenum; 10] = [
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_2_BYTES,
    GL_3_BYTES,
    GL_4_BYTES,
];

const MAP1_TARGETS: [GLenum; 9] = [
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL,
    GL_MAP1_INDEX,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
];

const MAP2_TARGETS: [GLenum; 9] = [
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_NORMAL,
    GL_MAP2_INDEX,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
];

/// One fuzz run: the context, the client memory every pointer points into, and what the
/// test tracks to keep the work bounded.
pub struct Fuzz {
    rng: Rng,
    ctx: OSMesaContext,
    color: Vec<u8>,
    /// The vertex, normal, colour and texture-coordinate arrays (never reallocated: the
    /// context keeps their addresses).
    arrays: [Vec<u8>; 4],
    read: Vec<u8>,
    points: Vec<f32>,
    quadrics: Vec<*mut GLUquadric>,
    /// The list being compiled, and how many calls it has recorded.
    compiling: Option<(GLuint, u32)>,
    /// Whether the list being compiled already calls another list.
    list_calls: bool,
    /// The error codes seen, folded together (part of what the determinism check compares).
    trace: u64,
    /// The last calls made, for the failure message.
    last: Vec<String>,
    step: usize,
    seed: u64,
    /// The queried state after the last call, when it was taken outside glBegin/glEnd.
    before: Option<Snapshot>,
    /// How many erroring calls were checked to have changed nothing.
    unchanged_checks: usize,
    /// Print every call (LITGL_FUZZ_TRACE set), to find the one that hangs or crashes.
    verbose: bool,
}

impl Fuzz {
    /// A run whose decisions come from `seed`.
    pub fn new(seed: u64) -> Fuzz {
        Fuzz::with(Rng::new(seed), seed)
    }

    /// A run whose decisions are the fuzzer's `data`.
    pub fn from_bytes(data: &[u8]) -> Fuzz {
        Fuzz::with(Rng::from_bytes(data), 0)
    }

    fn with(mut rng: Rng, seed: u64) -> Fuzz {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, ptr::null_mut());
        assert!(!ctx.is_null());
        let mut color = vec![0u8; (W * H * 4) as usize];
        let ok =
            unsafe { OSMesaMakeCurrent(ctx, color.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, W, H) };
        assert_eq!(ok, GL_TRUE);
        // Array contents and control points come from a generator seeded by the source,
        // so that a byte source spends its bytes on calls.
        let mut bulk = Rng::new(rng.next());
        let mut bytes = |n: usize| (0..n).map(|_| bulk.next() as u8).collect::<Vec<u8>>();
        let arrays = [
            bytes(ARRAY_BYTES),
            bytes(ARRAY_BYTES),
            bytes(ARRAY_BYTES),
            bytes(ARRAY_BYTES),
        ];
        let mut f = Fuzz {
            rng,
            ctx,
            color,
            arrays,
            read: vec![0u8; READ_BYTES],
            points: Vec::new(),
            quadrics: Vec::new(),
            compiling: None,
            list_calls: false,
            trace: 0,
            last: Vec::new(),
            step: 0,
            seed,
            before: None,
            unchanged_checks: 0,
            verbose: std::env::var_os("LITGL_FUZZ_TRACE").is_some(),
        };
        // Control points for the evaluators: enough for orders up to 40 at stride 4 in
        // one dimension and 8 x 8 at strides (32, 4) in two.
        f.points = (0..4096).map(|_| bulk.f()).collect();
        // Bitmaps and images below are tightly packed.
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        f.check("setup");
        f
    }

    fn check(&mut self, what: &str) {
        let e = glGetError();
        self.trace = self.trace.rotate_left(5) ^ e as u64;
        if self.last.len() == 24 {
            self.last.remove(0);
        }
        self.last.push(format!("{what} -> {e:#x}"));
        if self.verbose {
            eprintln!("seed {} step {}: {what} -> {e:#x}", self.seed, self.step);
        }
        assert!(
            ERRORS.contains(&e),
            "seed {} step {}: {what} left error {e:#x}; last calls:\n{}",
            self.seed,
            self.step,
            self.last.join("\n")
        );
        let panics = litgl::ffi::caught_panics();
        assert_eq!(
            panics,
            0,
            "seed {} step {}: a panic was caught in {what}; last calls:\n{}",
            self.seed,
            self.step,
            self.last.join("\n")
        );
        // Between glBegin and glEnd a query is itself an error that writes nothing (and
        // glGetError reads nothing there: the errors surface after glEnd), and there is
        // nothing to compare with.
        let mut mode = -1;
        unsafe { glGetIntegerv(GL_MATRIX_MODE, &mut mode) };
        if mode == -1 {
            self.before = None;
            return;
        }
        let now = snapshot(self.ctx, self.color.as_ptr(), self.color.len());
        // GL_OUT_OF_MEMORY leaves the state undefined (GL 1.5 §2.5).
        if e != GL_NO_ERROR
            && e != GL_OUT_OF_MEMORY
            && one_command(what)
            && let Some(before) = &self.before
        {
            self.unchanged_checks += 1;
            if let Some(d) = before.first_difference(&now) {
                panic!(
                    "seed {} step {}: {what} gave {e:#x} but changed {d}; last calls:\n{}",
                    self.seed,
                    self.step,
                    self.last.join("\n")
                );
            }
        }
        self.before = Some(now);
    }

    /// The start of array buffer `k`, or now and then NULL (never drawn from).
    fn array_ptr(&mut self, k: usize) -> *const c_void {
        if self.rng.chance(10) {
            return ptr::null();
        }
        // Element MAX_INDEX at the largest stride starts MAX_INDEX * MAX_STRIDE bytes in,
        // and an element is at most 32 bytes (4 doubles): all inside ARRAY_BYTES.
        self.arrays[k].as_ptr().cast()
    }

    fn stride(&mut self) -> GLsizei {
        if self.rng.chance(12) {
            return self.rng.pick(&[-1, -64, i32::MIN]);
        }
        self.rng
            .pick(&[0, 0, 0, 4, 8, 12, 16, 24, 32, 48, MAX_STRIDE])
    }

    fn index(&mut self) -> u32 {
        self.rng.below(MAX_INDEX + 1)
    }

    fn list_name(&mut self) -> GLuint {
        if self.rng.chance(16) {
            self.rng.pick(&[0, u32::MAX, u32::MAX - 1, 1 << 31])
        } else {
            self.rng.range(1, 40) as u32
        }
    }

    /// Makes up to `calls` calls (fewer when a byte source runs out), then ends any
    /// primitive and list and frees the quadrics.
    pub fn run(&mut self, calls: usize) {
        for step in 0..calls {
            if self.rng.exhausted() {
                break;
            }
            self.step = step;
            let what = self.one();
            self.check(&what);
            if let Some((name, n)) = &mut self.compiling {
                *n += 1;
                // Keep lists short, so that calling them stays cheap.
                if *n > 60 {
                    let name = *name;
                    // glEndList fails between an executed glBegin and glEnd.
                    glEnd();
                    glEndList();
                    self.check(&format!("glEnd glEndList (of {name}, forced)"));
                    if self.list_index() == Some(0) {
                        self.compiling = None;
                    }
                }
            }
        }
        glEnd();
        self.check("glEnd (final)");
        if self.compiling.take().is_some() {
            glEndList();
            self.check("glEndList (final)");
        }
        for q in std::mem::take(&mut self.quadrics) {
            gluDeleteQuadric(q);
        }
        glFinish();
        self.check("glFinish");
        if self.verbose {
            let lit = self
                .color
                .chunks_exact(4)
                .filter(|p| p[..3] != [0, 0, 0])
                .count();
            eprintln!("seed {}: {lit} of {} pixels not black", self.seed, W * H);
        }
    }

    /// Makes one random call (sometimes a few) and returns its description.
    fn one(&mut self) -> String {
        let r = &mut self.rng;
        match r.below(64) {
            0..=3 => {
                let m = r.en(&MODES);
                glBegin(m);
                format!("glBegin({m:#x})")
            }
            4..=6 => {
                glEnd();
                "glEnd".into()
            }
            7..=12 => {
                // A few vertices.
                let n = r.range(1, 6);
                for _ in 0..n {
                    match r.below(4) {
                        0 => glVertex2f(r.f(), r.f()),
                        1 => glVertex3f(r.f(), r.f(), r.f()),
                        2 => glVertex4f(r.f(), r.f(), r.f(), r.f()),
                        _ => glVertex3d(r.d(), r.d(), r.d()),
                    }
                }
                format!("{n} x glVertex")
            }
            13 => {
                let c = r.f4();
                match r.below(3) {
                    0 => glColor4f(c[0], c[1], c[2], c[3]),
                    1 => glColor3f(c[0], c[1], c[2]),
                    _ => glColor4ub(r.next() as u8, r.next() as u8, r.next() as u8, 255),
                }
                format!("glColor {c:?}")
            }
            14 => {
                let n = [r.f(), r.f(), r.f()];
                if r.chance(2) {
                    glNormal3f(n[0], n[1], n[2]);
                } else {
                    glNormal3b(r.next() as i8, r.next() as i8, r.next() as i8);
                }
                format!("glNormal {n:?}")
            }
            15 => {
                let m = r.en(&[GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE]);
                glMatrixMode(m);
                format!("glMatrixMode({m:#x})")
            }
            16 => match r.below(8) {
                0 => {
                    glLoadIdentity();
                    "glLoadIdentity".into()
                }
                1 => {
                    let v = [r.f(), r.f(), r.f()];
                    glTranslatef(v[0], v[1], v[2]);
                    format!("glTranslatef {v:?}")
                }
                2 => {
                    let v = r.f4();
                    glRotatef(v[0], v[1], v[2], v[3]);
                    format!("glRotatef {v:?}")
                }
                3 => {
                    let v = [r.f(), r.f(), r.f()];
                    glScalef(v[0], v[1], v[2]);
                    format!("glScalef {v:?}")
                }
                4 => {
                    let v: Vec<f64> = (0..6).map(|_| r.d()).collect();
                    glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
                    format!("glFrustum {v:?}")
                }
                5 => {
                    let v: Vec<f64> = (0..6).map(|_| r.d()).collect();
                    glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
                    format!("glOrtho {v:?}")
                }
                6 => {
                    let m: Vec<f32> = (0..16).map(|_| r.f()).collect();
                    unsafe { glMultMatrixf(m.as_ptr()) };
                    "glMultMatrixf".into()
                }
                _ => {
                    unsafe { glLoadMatrixf(ptr::null()) };
                    "glLoadMatrixf(NULL)".into()
                }
            },
            17 => {
                let n = r.range(1, 40);
                for _ in 0..n {
                    glPushMatrix();
                }
                format!("{n} x glPushMatrix")
            }
            18 => {
                let n = r.range(1, 40);
                for _ in 0..n {
                    glPopMatrix();
                }
                format!("{n} x glPopMatrix")
            }
            19 | 20 => {
                let c = r.en(&CAPS);
                if r.chance(2) {
                    glEnable(c);
                    format!("glEnable({c:#x})")
                } else {
                    glDisable(c);
                    format!("glDisable({c:#x})")
                }
            }
            21 => {
                let l = r.en(&LIGHTS);
                let p = r.en(&LIGHT_PNAMES);
                let v = r.f4();
                if r.chance(6) {
                    unsafe { glLightfv(l, p, ptr::null()) };
                    format!("glLightfv({l:#x}, {p:#x}, NULL)")
                } else if r.chance(4) {
                    glLightf(l, p, v[0]);
                    format!("glLightf({l:#x}, {p:#x}, {})", v[0])
                } else {
                    unsafe { glLightfv(l, p, v.as_ptr()) };
                    format!("glLightfv({l:#x}, {p:#x}, {v:?})")
                }
            }
            22 => {
                let face = r.en(&FACES);
                let p = r.en(&MATERIAL_PNAMES);
                let v = r.f4();
                if r.chance(6) {
                    unsafe { glMaterialfv(face, p, ptr::null()) };
                    format!("glMaterialfv({face:#x}, {p:#x}, NULL)")
                } else {
                    unsafe { glMaterialfv(face, p, v.as_ptr()) };
                    format!("glMaterialfv({face:#x}, {p:#x}, {v:?})")
                }
            }
            23 => {
                let p = r.en(&[
                    GL_LIGHT_MODEL_AMBIENT,
                    GL_LIGHT_MODEL_LOCAL_VIEWER,
                    GL_LIGHT_MODEL_TWO_SIDE,
                    GL_LIGHT_MODEL_COLOR_CONTROL,
                ]);
                let v = r.f4();
                if r.chance(3) {
                    let m = r.en(&[GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR]);
                    glLightModeli(p, m as i32);
                } else {
                    unsafe {
                        glLightModelfv(p, if r.chance(6) { ptr::null() } else { v.as_ptr() })
                    };
                }
                let face = r.en(&FACES);
                let mode = r.en(&[
                    GL_EMISSION,
                    GL_AMBIENT,
                    GL_DIFFUSE,
                    GL_SPECULAR,
                    GL_AMBIENT_AND_DIFFUSE,
                ]);
                glColorMaterial(face, mode);
                format!("glLightModel({p:#x}), glColorMaterial({face:#x}, {mode:#x})")
            }
            24 => {
                let face = r.en(&FACES);
                let mode = r.en(&[GL_POINT, GL_LINE, GL_FILL]);
                glPolygonMode(face, mode);
                let cull = r.en(&FACES);
                glCullFace(cull);
                let ff = r.en(&[GL_CW, GL_CCW]);
                glFrontFace(ff);
                let sm = r.en(&[GL_FLAT, GL_SMOOTH]);
                glShadeModel(sm);
                format!(
                    "glPolygonMode({face:#x}, {mode:#x}) glCullFace({cull:#x}) glFrontFace({ff:#x}) glShadeModel({sm:#x})"
                )
            }
            25 => {
                let (a, b) = (r.f(), r.f());
                glPolygonOffset(a, b);
                format!("glPolygonOffset({a}, {b})")
            }
            26 => {
                let v = r.f();
                if r.chance(2) {
                    glLineWidth(v);
                    format!("glLineWidth({v})")
                } else {
                    glPointSize(v);
                    format!("glPointSize({v})")
                }
            }
            27 => {
                let v = [r.int(), r.int(), r.int(), r.int()];
                if r.chance(2) {
                    glViewport(v[0], v[1], v[2], v[3]);
                    format!("glViewport {v:?}")
                } else {
                    glScissor(v[0], v[1], v[2], v[3]);
                    format!("glScissor {v:?}")
                }
            }
            28 => {
                let bits = [
                    GL_COLOR_BUFFER_BIT,
                    GL_DEPTH_BUFFER_BIT,
                    GL_STENCIL_BUFFER_BIT,
                    GL_ACCUM_BUFFER_BIT,
                ];
                let mask = if r.chance(8) {
                    r.next() as u32
                } else {
                    bits.iter().filter(|_| r.chance(2)).fold(0, |m, b| m | b)
                };
                let values = if r.chance(3) {
                    let c = r.f4();
                    glClearColor(c[0], c[1], c[2], c[3]);
                    glClearDepth(r.d());
                    glClearStencil(r.int());
                    "glClearColor glClearDepth glClearStencil "
                } else {
                    ""
                };
                glClear(mask);
                format!("{values}glClear({mask:#x})")
            }
            29 | 30 => self.lists(),
            31..=34 => self.vertex_arrays(),
            35 => {
                let r = &mut self.rng;
                let v = r.f4();
                match r.below(4) {
                    0 => glRasterPos2f(v[0], v[1]),
                    1 => glRasterPos3f(v[0], v[1], v[2]),
                    2 => glRasterPos4f(v[0], v[1], v[2], v[3]),
                    _ => glRasterPos2i(r.range(-10, 70), r.range(-10, 60)),
                }
                format!("glRasterPos {v:?}")
            }
            36 => {
                let (w, h) = (r.range(-2, 40), r.range(-2, 40));
                let len = (w.max(0) as usize).div_ceil(8) * h.max(0) as usize;
                let bits: Vec<u8> = (0..len).map(|_| r.next() as u8).collect();
                let m = [r.f(), r.f(), r.f(), r.f()];
                let p = if r.chance(8) {
                    ptr::null()
                } else {
                    bits.as_ptr()
                };
                unsafe { glBitmap(w, h, m[0], m[1], m[2], m[3], p) };
                format!("glBitmap({w}, {h}, {m:?}, null: {})", p.is_null())
            }
            37 => {
                let (w, h) = (r.range(-2, 70), r.range(-2, 50));
                let len = (w.max(0) * h.max(0) * 4) as usize;
                let px: Vec<u8> = (0..len).map(|_| r.next() as u8).collect();
                let zoom = r.chance(4).then(|| {
                    let z = [r.f(), r.f()];
                    glPixelZoom(z[0], z[1]);
                    z
                });
                let (format, ty, p) = if r.chance(8) {
                    (r.next() as u32, r.next() as u32, ptr::null())
                } else {
                    let format = r.en(&[
                        GL_RGBA,
                        GL_RGB,
                        GL_LUMINANCE,
                        GL_LUMINANCE_ALPHA,
                        GL_ALPHA,
                        GL_RED,
                        GL_GREEN,
                        GL_BLUE,
                        GL_DEPTH_COMPONENT,
                        GL_STENCIL_INDEX,
                    ]);
                    (format, GL_UNSIGNED_BYTE, px.as_ptr().cast::<c_void>())
                };
                unsafe { glDrawPixels(w, h, format, ty, p) };
                let zoom = zoom.map_or(String::new(), |z| format!("glPixelZoom({z:?}) "));
                format!("{zoom}glDrawPixels({w}, {h}, {format:#x}, {ty:#x})")
            }
            38 => {
                let (a, b) = (r.en(&BLEND), r.en(&BLEND));
                glBlendFunc(a, b);
                let e = r.en(&[
                    GL_FUNC_ADD,
                    GL_FUNC_SUBTRACT,
                    GL_FUNC_REVERSE_SUBTRACT,
                    GL_MIN,
                    GL_MAX,
                ]);
                glBlendEquation(e);
                let c = r.f4();
                glBlendColor(c[0], c[1], c[2], c[3]);
                format!("glBlendFunc({a:#x}, {b:#x}) glBlendEquation({e:#x}) glBlendColor({c:?})")
            }
            39 => {
                let f = r.en(&FUNCS);
                let (rf, m) = (r.int(), r.next() as u32);
                glStencilFunc(f, rf, m);
                let ops = [r.en(&STENCIL_OPS), r.en(&STENCIL_OPS), r.en(&STENCIL_OPS)];
                glStencilOp(ops[0], ops[1], ops[2]);
                glStencilMask(r.next() as u32);
                format!("glStencilFunc({f:#x}, {rf}, {m:#x}) glStencilOp({ops:x?})")
            }
            40 => {
                let f = r.en(&FUNCS);
                let v = r.f();
                glAlphaFunc(f, v);
                let d = r.en(&FUNCS);
                glDepthFunc(d);
                glDepthMask(r.below(2) as u8);
                let range = [r.d(), r.d()];
                glDepthRange(range[0], range[1]);
                let cm: Vec<u8> = (0..4).map(|_| r.below(2) as u8).collect();
                glColorMask(cm[0], cm[1], cm[2], cm[3]);
                format!("glAlphaFunc({f:#x}, {v}) glDepthFunc({d:#x}) glDepthRange({range:?})")
            }
            41 => {
                let p = r.en(&[
                    GL_FOG_MODE,
                    GL_FOG_DENSITY,
                    GL_FOG_START,
                    GL_FOG_END,
                    GL_FOG_COLOR,
                    GL_FOG_INDEX,
                ]);
                let v = r.f4();
                match r.below(4) {
                    0 => {
                        let m = r.en(&[GL_LINEAR, GL_EXP, GL_EXP2]);
                        glFogi(p, m as i32);
                    }
                    1 => glFogf(p, v[0]),
                    2 => unsafe { glFogfv(p, ptr::null()) },
                    _ => unsafe { glFogfv(p, v.as_ptr()) },
                }
                format!("glFog({p:#x}, {v:?})")
            }
            42 => {
                let plane = r.en(&[
                    GL_CLIP_PLANE0,
                    GL_CLIP_PLANE1,
                    GL_CLIP_PLANE2,
                    GL_CLIP_PLANE3,
                    GL_CLIP_PLANE4,
                    GL_CLIP_PLANE5,
                ]);
                let eq = [r.d(), r.d(), r.d(), r.d()];
                let p = if r.chance(6) {
                    ptr::null()
                } else {
                    eq.as_ptr()
                };
                unsafe { glClipPlane(plane, p) };
                format!("glClipPlane({plane:#x}, {eq:?})")
            }
            43 => {
                if r.chance(2) {
                    let (f, p) = (r.int(), r.next() as u16);
                    glLineStipple(f, p);
                    format!("glLineStipple({f}, {p:#x})")
                } else {
                    let mask: Vec<u8> = (0..128).map(|_| r.next() as u8).collect();
                    let p = if r.chance(6) {
                        ptr::null()
                    } else {
                        mask.as_ptr()
                    };
                    unsafe { glPolygonStipple(p) };
                    "glPolygonStipple".into()
                }
            }
            44 | 45 => self.evaluators(),
            46 | 47 => self.quadrics(),
            48 | 49 => self.glut_shapes(),
            50 => {
                let mask = if r.chance(4) {
                    r.next() as u32
                } else {
                    r.pick(&[
                        GL_ALL_ATTRIB_BITS,
                        GL_CURRENT_BIT,
                        GL_ENABLE_BIT,
                        GL_LIGHTING_BIT,
                        GL_POLYGON_BIT,
                        GL_TRANSFORM_BIT,
                        GL_VIEWPORT_BIT,
                        GL_COLOR_BUFFER_BIT,
                        GL_DEPTH_BUFFER_BIT,
                        GL_STENCIL_BUFFER_BIT,
                        GL_LIST_BIT,
                        GL_EVAL_BIT,
                        GL_FOG_BIT,
                        GL_POINT_BIT,
                        GL_LINE_BIT,
                        GL_SCISSOR_BIT,
                        GL_PIXEL_MODE_BIT,
                        GL_HINT_BIT,
                    ])
                };
                let n = r.range(1, 20);
                for _ in 0..n {
                    glPushAttrib(mask);
                }
                format!("{n} x glPushAttrib({mask:#x})")
            }
            51 => {
                let n = r.range(1, 20);
                for _ in 0..n {
                    glPopAttrib();
                }
                format!("{n} x glPopAttrib")
            }
            52 => {
                // The client stack: only the array state changes under it (the pixel
                // store is never changed after setup).
                if r.chance(2) {
                    let mask = r.pick(&[
                        GL_CLIENT_ALL_ATTRIB_BITS,
                        GL_CLIENT_VERTEX_ARRAY_BIT,
                        GL_CLIENT_PIXEL_STORE_BIT,
                    ]);
                    glPushClientAttrib(mask);
                    format!("glPushClientAttrib({mask:#x})")
                } else {
                    glPopClientAttrib();
                    "glPopClientAttrib".into()
                }
            }
            53 => {
                let (x, y) = (r.range(-70, 70), r.range(-50, 50));
                let (format, ty) = r.pick(&[
                    (GL_RGBA, GL_UNSIGNED_BYTE),
                    (GL_RGB, GL_UNSIGNED_BYTE),
                    (GL_RGBA, GL_FLOAT),
                    (GL_DEPTH_COMPONENT, GL_UNSIGNED_INT),
                    (GL_DEPTH_COMPONENT, GL_FLOAT),
                    (GL_STENCIL_INDEX, GL_UNSIGNED_BYTE),
                    (GL_ALPHA, GL_UNSIGNED_BYTE),
                    (GL_LUMINANCE, GL_UNSIGNED_BYTE),
                    (0x1234, GL_UNSIGNED_BYTE),
                    (GL_RGBA, 0x1234),
                ]);
                let p: *mut c_void = if r.chance(8) {
                    ptr::null_mut()
                } else {
                    self.read.as_mut_ptr().cast()
                };
                // Whole-buffer or single-pixel reads only: both fit READ_BYTES with any
                // pack alignment.
                if self.rng.chance(2) {
                    unsafe { glReadPixels(0, 0, W, H, format, ty, p) };
                    format!("glReadPixels(0, 0, {W}, {H}, {format:#x}, {ty:#x})")
                } else {
                    unsafe { glReadPixels(x, y, 1, 1, format, ty, p) };
                    format!("glReadPixels({x}, {y}, 1, 1, {format:#x}, {ty:#x})")
                }
            }
            54 => {
                let v = [r.f(), r.f(), r.f(), r.f()];
                glRectf(v[0], v[1], v[2], v[3]);
                format!("glRectf {v:?}")
            }
            55 => {
                let t = r.en(&[
                    GL_PERSPECTIVE_CORRECTION_HINT,
                    GL_POINT_SMOOTH_HINT,
                    GL_LINE_SMOOTH_HINT,
                    GL_POLYGON_SMOOTH_HINT,
                    GL_FOG_HINT,
                ]);
                let m = r.en(&[GL_FASTEST, GL_NICEST, GL_DONT_CARE]);
                glHint(t, m);
                format!("glHint({t:#x}, {m:#x})")
            }
            56 => {
                glFlush();
                if r.chance(4) {
                    glFinish();
                }
                "glFlush".into()
            }
            57 => {
                // Queries must not disturb anything either.
                let mut v = [0f64; 16];
                let p = r.en(&[
                    GL_MODELVIEW_MATRIX,
                    GL_PROJECTION_MATRIX,
                    GL_VIEWPORT,
                    GL_CURRENT_COLOR,
                    GL_CURRENT_RASTER_POSITION,
                    GL_LIST_INDEX,
                    GL_MAX_EVAL_ORDER,
                    GL_POINT_SIZE,
                    GL_LINE_WIDTH,
                    GL_DEPTH_RANGE,
                    GL_FOG_COLOR,
                ]);
                unsafe { glGetDoublev(p, v.as_mut_ptr()) };
                format!("glGetDoublev({p:#x})")
            }
            58 => {
                let (a, b) = (r.f(), r.f());
                match r.below(3) {
                    0 => glEvalCoord1f(a),
                    1 => glEvalCoord2f(a, b),
                    _ => glEvalPoint2(r.range(-2, 20), r.range(-2, 20)),
                }
                format!("glEvalCoord({a}, {b})")
            }
            59 => {
                let i = self.index() as i32;
                unsafe { glArrayElement(i) };
                format!("glArrayElement({i})")
            }
            60 => {
                let c = r.en(&CAPS);
                let on = glIsEnabled(c);
                format!("glIsEnabled({c:#x}) = {on}")
            }
            62 | 63 => self.osmesa(),
            _ => {
                let c = r.en(&CAPS);
                if r.chance(2) {
                    glEnableClientState(c);
                    format!("glEnableClientState({c:#x})")
                } else {
                    glDisableClientState(c);
                    format!("glDisableClientState({c:#x})")
                }
            }
        }
    }

    /// OSMesa calls. The main context ends current again, bound to the decoder's colour
    /// buffer at a size that fits it (the caller's side of the contract: a buffer holds
    /// what its size says); sizes that do not fit are only passed where they are refused.
    fn osmesa(&mut self) -> String {
        let r = &mut self.rng;
        let p = self.color.as_mut_ptr().cast::<c_void>();
        match r.below(8) {
            0 => {
                // A new size within the buffer, or a refused one (too big, zero, negative).
                let (w, h) = if r.chance(4) {
                    r.pick(&[
                        (0, 4),
                        (4, -1),
                        (16385, 1),
                        (1, 16385),
                        (i32::MAX, i32::MAX),
                    ])
                } else {
                    (r.range(1, W), r.range(1, H))
                };
                let ok = unsafe { OSMesaMakeCurrent(self.ctx, p, GL_UNSIGNED_BYTE, w, h) };
                format!("OSMesaMakeCurrent({w}, {h}) = {ok}")
            }
            1 => {
                let v = r.range(0, W);
                let pname = r.pick(&[OSMESA_ROW_LENGTH, OSMESA_Y_UP, 0x7FFF]);
                let v = if pname == OSMESA_Y_UP { v & 1 } else { v };
                OSMesaPixelStore(pname, v);
                format!("OSMesaPixelStore({pname:#x}, {v})")
            }
            2 => {
                let raw = r.next() as i32;
                let pname = r.pick(&[
                    OSMESA_WIDTH,
                    OSMESA_HEIGHT,
                    OSMESA_FORMAT,
                    OSMESA_TYPE,
                    OSMESA_ROW_LENGTH,
                    OSMESA_Y_UP,
                    OSMESA_MAX_WIDTH,
                    OSMESA_MAX_HEIGHT,
                    raw,
                ]);
                let mut v = 0;
                unsafe {
                    OSMesaGetIntegerv(pname, if r.chance(8) { ptr::null_mut() } else { &mut v })
                };
                format!("OSMesaGetIntegerv({pname:#x}) = {v}")
            }
            3 => {
                let (mut w, mut h, mut b) = (0, 0, 0);
                let mut q: *mut c_void = ptr::null_mut();
                let ok = unsafe {
                    if r.chance(2) {
                        OSMesaGetDepthBuffer(self.ctx, &mut w, &mut h, &mut b, &mut q)
                    } else {
                        OSMesaGetColorBuffer(self.ctx, &mut w, &mut h, &mut b, &mut q)
                    }
                };
                format!("OSMesaGet*Buffer = {ok} ({w} x {h})")
            }
            4 => {
                // A second context made current on the same buffer, then destroyed while
                // current (or released first); the main one is made current again.
                let fmt = r.en(&[
                    OSMESA_RGBA,
                    OSMESA_BGRA,
                    OSMESA_ARGB,
                    OSMESA_RGB,
                    OSMESA_BGR,
                ]);
                let depth = r.pick(&[0, 16, 24, 32, -1]);
                let other = OSMesaCreateContextExt(fmt, depth, r.pick(&[0, 8]), 0, ptr::null_mut());
                let (w, h) = (r.range(1, W), r.range(1, H));
                let ok = unsafe { OSMesaMakeCurrent(other, p, GL_UNSIGNED_BYTE, w, h) };
                glClear(GL_COLOR_BUFFER_BIT);
                if r.chance(2) {
                    unsafe { OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0) };
                }
                OSMesaDestroyContext(other);
                OSMesaDestroyContext(other);
                let back = unsafe { OSMesaMakeCurrent(self.ctx, p, GL_UNSIGNED_BYTE, W, H) };
                format!("OSMesa second context {fmt:#x}/{depth} ({ok}), back = {back}")
            }
            5 => {
                let names = [
                    c"glVertex3f",
                    c"glClear",
                    c"gluSphere",
                    c"glNoSuchThing",
                    c"",
                ];
                let name = r.pick(&names);
                let f = unsafe { OSMesaGetProcAddress(name.as_ptr()) };
                format!("OSMesaGetProcAddress({name:?}) = {}", f.is_some())
            }
            6 => {
                // Released and made current again.
                unsafe { OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0) };
                glClear(GL_COLOR_BUFFER_BIT);
                let back = unsafe { OSMesaMakeCurrent(self.ctx, p, GL_UNSIGNED_BYTE, W, H) };
                format!("OSMesa release and make current = {back}")
            }
            _ => {
                OSMesaDestroyContext(ptr::null_mut());
                let c = OSMesaGetCurrentContext();
                format!("OSMesaDestroyContext(NULL); current = {}", !c.is_null())
            }
        }
    }

    /// GL_LIST_INDEX, or None when the query fails (between an executed glBegin and
    /// glEnd, where glGetError reports nothing either).
    fn list_index(&mut self) -> Option<GLuint> {
        let mut v = -1;
        unsafe { glGetIntegerv(GL_LIST_INDEX, &mut v) };
        let e = glGetError();
        self.trace = self.trace.rotate_left(3) ^ e as u64;
        (v >= 0).then_some(v as GLuint)
    }

    fn lists(&mut self) -> String {
        let r = &mut self.rng;
        match r.below(7) {
            0 => {
                let name = self.list_name();
                let mode = self.rng.en(&[GL_COMPILE, GL_COMPILE_AND_EXECUTE]);
                glNewList(name, mode);
                // Whether compiling started: a new list while none is open, with a valid
                // name and mode (an error otherwise). When the query fails, assume a list
                // is open that may call no other list.
                let current = self.list_index();
                if self.compiling.is_none() {
                    match current {
                        Some(0) => {}
                        Some(n) => {
                            self.compiling = Some((n, 0));
                            self.list_calls = false;
                        }
                        None => {
                            self.compiling = Some((1, 0));
                            self.list_calls = true;
                        }
                    }
                }
                format!("glNewList({name}, {mode:#x}), index {current:?}")
            }
            1 => {
                glEndList();
                if self.list_index() == Some(0) {
                    self.compiling = None;
                }
                "glEndList".into()
            }
            2 | 3 => {
                // While compiling, a list calls at most one list with a lower name, so
                // that executing lists is a chain, not a tree, and never a cycle.
                if self.list_index() != Some(0) && self.compiling.is_none() {
                    return "glCallList (skipped: state unknown)".into();
                }
                let name = match self.compiling {
                    Some((current, _)) => {
                        if self.list_calls || current <= 1 {
                            return "glCallList (skipped)".into();
                        }
                        self.list_calls = true;
                        self.rng.below(current.min(41) - 1) + 1
                    }
                    None => self.list_name(),
                };
                glCallList(name);
                format!("glCallList({name})")
            }
            4 => {
                if self.compiling.is_some() || self.list_index() != Some(0) {
                    return "glCallLists (skipped)".into();
                }
                let r = &mut self.rng;
                let ty = r.en(&LIST_TYPES);
                let n = if r.chance(10) { -1 } else { r.range(0, 16) };
                let mut buf = [0u8; 16 * 4];
                for b in buf.iter_mut() {
                    // Mostly small names, so that something gets called.
                    *b = if r.chance(3) { r.next() as u8 } else { 0 };
                }
                for k in 0..16 {
                    match ty {
                        GL_BYTE | GL_UNSIGNED_BYTE => buf[k] = r.below(42) as u8,
                        GL_SHORT | GL_UNSIGNED_SHORT => {
                            buf[2 * k] = r.below(42) as u8;
                            buf[2 * k + 1] = 0;
                        }
                        GL_INT | GL_UNSIGNED_INT => {
                            buf[4 * k..4 * k + 4].copy_from_slice(&(r.below(42)).to_le_bytes())
                        }
                        GL_FLOAT => buf[4 * k..4 * k + 4]
                            .copy_from_slice(&(r.below(42) as f32).to_le_bytes()),
                        _ => {}
                    }
                }
                let p = if r.chance(8) {
                    ptr::null()
                } else {
                    buf.as_ptr().cast::<c_void>()
                };
                let base = if r.chance(3) {
                    r.pick(&[0, 1, 5, u32::MAX])
                } else {
                    0
                };
                glListBase(base);
                unsafe { glCallLists(n, ty, p) };
                glListBase(0);
                format!("glListBase({base}) glCallLists({n}, {ty:#x})")
            }
            5 => {
                let range = if r.chance(4) { r.int() } else { r.range(0, 8) };
                let first = glGenLists(range);
                format!("glGenLists({range}) = {first}")
            }
            _ => {
                let list = self.list_name();
                let range = if self.rng.chance(4) {
                    self.rng.int()
                } else {
                    self.rng.range(0, 8)
                };
                glDeleteLists(list, range);
                let is = glIsList(list);
                format!("glDeleteLists({list}, {range}) glIsList = {is}")
            }
        }
    }

    fn vertex_arrays(&mut self) -> String {
        let r = &mut self.rng;
        match r.below(7) {
            0 => {
                let size = if r.chance(8) {
                    r.range(-1, 6)
                } else {
                    r.range(2, 4)
                };
                let ty = r.en(&[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]);
                let stride = self.stride();
                let p = self.array_ptr(0);
                glVertexPointer(size, ty, stride, p);
                format!(
                    "glVertexPointer({size}, {ty:#x}, {stride}, null: {})",
                    p.is_null()
                )
            }
            1 => {
                let ty = r.en(&[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]);
                let stride = self.stride();
                let p = self.array_ptr(1);
                glNormalPointer(ty, stride, p);
                format!("glNormalPointer({ty:#x}, {stride}, null: {})", p.is_null())
            }
            2 => {
                let size = if r.chance(8) {
                    r.range(-1, 6)
                } else {
                    r.range(3, 4)
                };
                let ty = r.en(&ARRAY_TYPES);
                let stride = self.stride();
                let p = self.array_ptr(2);
                glColorPointer(size, ty, stride, p);
                format!(
                    "glColorPointer({size}, {ty:#x}, {stride}, null: {})",
                    p.is_null()
                )
            }
            3 => {
                let size = if r.chance(8) {
                    r.range(-1, 6)
                } else {
                    r.range(1, 4)
                };
                let ty = r.en(&[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]);
                let stride = self.stride();
                let p = self.array_ptr(3);
                glTexCoordPointer(size, ty, stride, p);
                format!("glTexCoordPointer({size}, {ty:#x}, {stride})")
            }
            4 => {
                let a = r.pick(&[
                    GL_VERTEX_ARRAY,
                    GL_NORMAL_ARRAY,
                    GL_COLOR_ARRAY,
                    GL_TEXTURE_COORD_ARRAY,
                ]);
                if r.chance(3) {
                    glDisableClientState(a);
                } else {
                    glEnableClientState(a);
                }
                format!("glEnable/DisableClientState({a:#x})")
            }
            5 => {
                let mode = r.en(&MODES);
                let first = if r.chance(10) {
                    -1
                } else {
                    self.index() as i32
                };
                let count = if self.rng.chance(10) {
                    -1
                } else {
                    self.rng.range(0, (MAX_INDEX as i32 + 1) - first.max(0))
                };
                unsafe { glDrawArrays(mode, first, count) };
                format!("glDrawArrays({mode:#x}, {first}, {count})")
            }
            _ => {
                let mode = r.en(&MODES);
                let count = if r.chance(10) { -1 } else { r.range(0, 48) };
                let ty = r.en(&[GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT]);
                let idx: Vec<u32> = (0..48).map(|_| self.index()).collect();
                let b8: Vec<u8> = idx.iter().map(|&i| i as u8).collect();
                let b16: Vec<u16> = idx.iter().map(|&i| i as u16).collect();
                let p: *const c_void = if self.rng.chance(10) {
                    ptr::null()
                } else {
                    match ty {
                        GL_UNSIGNED_BYTE => b8.as_ptr().cast(),
                        GL_UNSIGNED_SHORT => b16.as_ptr().cast(),
                        // An invalid type reads nothing; pass the widest buffer anyway.
                        _ => idx.as_ptr().cast(),
                    }
                };
                if self.rng.chance(4) {
                    let (s, e) = (self.index(), self.index());
                    unsafe { glDrawRangeElements(mode, s, e, count, ty, p) };
                } else {
                    unsafe { glDrawElements(mode, count, ty, p) };
                }
                format!(
                    "glDrawElements({mode:#x}, {count}, {ty:#x}, null: {})",
                    p.is_null()
                )
            }
        }
    }

    fn evaluators(&mut self) -> String {
        let r = &mut self.rng;
        let pts = self.points.as_ptr();
        match r.below(5) {
            0 => {
                let t = r.en(&MAP1_TARGETS);
                let (u1, u2) = (r.f(), r.f());
                let order = if r.chance(8) {
                    r.pick(&[0, -1, 31, 40])
                } else {
                    r.range(1, 8)
                };
                let stride = if r.chance(8) { r.range(-1, 3) } else { 4 };
                let p = if r.chance(8) { ptr::null() } else { pts };
                unsafe { glMap1f(t, u1, u2, stride, order, p) };
                format!("glMap1f({t:#x}, {u1}, {u2}, {stride}, {order})")
            }
            1 => {
                let t = r.en(&MAP2_TARGETS);
                let (u1, u2, v1, v2) = (r.f(), r.f(), r.f(), r.f());
                let uorder = if r.chance(8) {
                    r.pick(&[0, -1, 9])
                } else {
                    r.range(1, 8)
                };
                let vorder = if r.chance(8) {
                    r.pick(&[0, -1, 9])
                } else {
                    r.range(1, 8)
                };
                // uorder, vorder <= 9 at strides (4 x 9, 4): 8 * 36 + 8 * 4 + 4 floats.
                let (us, vs) = if r.chance(8) {
                    (r.range(-1, 3), 1)
                } else {
                    (36, 4)
                };
                let p = if r.chance(8) { ptr::null() } else { pts };
                unsafe { glMap2f(t, u1, u2, us, uorder, v1, v2, vs, vorder, p) };
                format!("glMap2f({t:#x}, {u1}, {u2}, {us}, {uorder}, {v1}, {v2}, {vs}, {vorder})")
            }
            2 => {
                let n = if r.chance(8) {
                    r.pick(&[0, -1, i32::MAX])
                } else {
                    r.range(1, 16)
                };
                let m = if r.chance(8) {
                    r.pick(&[0, -1, i32::MAX])
                } else {
                    r.range(1, 16)
                };
                let v = r.f4();
                if r.chance(2) {
                    glMapGrid1f(n, v[0], v[1]);
                } else {
                    glMapGrid2f(n, v[0], v[1], m, v[2], v[3]);
                }
                format!("glMapGrid({n}, {m}, {v:?})")
            }
            3 => {
                let mode = r.en(&[GL_POINT, GL_LINE]);
                let (a, b) = (r.range(-4, 20), r.range(-4, 20));
                glEvalMesh1(mode, a, b);
                format!("glEvalMesh1({mode:#x}, {a}, {b})")
            }
            _ => {
                let mode = r.en(&[GL_POINT, GL_LINE, GL_FILL]);
                let v = [
                    r.range(-4, 20),
                    r.range(-4, 20),
                    r.range(-4, 20),
                    r.range(-4, 20),
                ];
                glEvalMesh2(mode, v[0], v[1], v[2], v[3]);
                format!("glEvalMesh2({mode:#x}, {v:?})")
            }
        }
    }

    fn quadrics(&mut self) -> String {
        let r = &mut self.rng;
        if self.quadrics.is_empty() || r.chance(10) {
            let q = gluNewQuadric();
            assert!(!q.is_null());
            self.quadrics.push(q);
            return "gluNewQuadric".into();
        }
        let k = r.below(self.quadrics.len() as u32) as usize;
        let q = self.quadrics[k];
        let count = |r: &mut Rng| {
            if r.chance(8) {
                r.pick(&[0, -1, 1, 2])
            } else {
                r.range(1, 64)
            }
        };
        match r.below(8) {
            0 => {
                gluDeleteQuadric(q);
                self.quadrics.swap_remove(k);
                "gluDeleteQuadric".into()
            }
            1 => {
                let s = r.en(&[GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT]);
                gluQuadricDrawStyle(q, s);
                let n = r.en(&[GLU_SMOOTH, GLU_FLAT, GLU_NONE]);
                gluQuadricNormals(q, n);
                let o = r.en(&[GLU_OUTSIDE, GLU_INSIDE]);
                gluQuadricOrientation(q, o);
                gluQuadricTexture(q, r.below(2) as u8);
                format!("gluQuadric style {s} normals {n} orientation {o}")
            }
            2 | 3 => {
                let (rad, sl, st) = (r.d(), count(r), count(r));
                gluSphere(q, rad, sl, st);
                format!("gluSphere({rad}, {sl}, {st})")
            }
            4 | 5 => {
                let (b, t, h, sl, st) = (r.d(), r.d(), r.d(), count(r), count(r));
                gluCylinder(q, b, t, h, sl, st);
                format!("gluCylinder({b}, {t}, {h}, {sl}, {st})")
            }
            6 => {
                let (i, o, sl, lo) = (r.d(), r.d(), count(r), count(r));
                gluDisk(q, i, o, sl, lo);
                format!("gluDisk({i}, {o}, {sl}, {lo})")
            }
            _ => {
                let (i, o, sl, lo, s, w) = (r.d(), r.d(), count(r), count(r), r.d(), r.d());
                gluPartialDisk(q, i, o, sl, lo, s, w);
                format!("gluPartialDisk({i}, {o}, {sl}, {lo}, {s}, {w})")
            }
        }
    }

    fn glut_shapes(&mut self) -> String {
        let r = &mut self.rng;
        let size = r.d();
        let count = |r: &mut Rng| {
            if r.chance(8) {
                r.pick(&[0, -1, 1])
            } else {
                r.range(1, 24)
            }
        };
        let (a, b) = (count(r), count(r));
        let k = r.below(16);
        match k {
            0 => glutSolidTeapot(size),
            1 => glutWireTeapot(size),
            2 => glutSolidSphere(size, a, b),
            3 => glutWireSphere(size, a, b),
            4 => glutSolidCone(size, r.d(), a, b),
            5 => glutWireCone(size, r.d(), a, b),
            6 => glutSolidTorus(size, r.d(), a, b),
            7 => glutWireTorus(size, r.d(), a, b),
            8 => glutSolidCube(size),
            9 => glutWireCube(size),
            10 => glutSolidCylinder(size, r.d(), a, b),
            11 => glutWireCylinder(size, r.d(), a, b),
            12 => glutSolidIcosahedron(),
            13 => glutWireDodecahedron(),
            14 => {
                let off = [r.d(), r.d(), r.d()];
                let levels = r.range(-1, 3);
                unsafe { glutSolidSierpinskiSponge(levels, off.as_ptr(), size) };
            }
            _ => glutSolidTeacup(size),
        }
        format!("glut shape {k} ({size}, {a}, {b})")
    }

    /// How many erroring calls were checked to have changed nothing.
    pub fn unchanged_checks(&self) -> usize {
        self.unchanged_checks
    }

    /// Ends the run: destroys the context and returns the client bytes it left.
    pub fn finish(mut self) -> (Vec<u8>, Vec<u8>, u64) {
        OSMesaDestroyContext(self.ctx);
        assert_eq!(litgl::ffi::caught_panics(), 0, "a panic was caught");
        (
            std::mem::take(&mut self.color),
            std::mem::take(&mut self.read),
            self.trace,
        )
    }
}

/// Whether a call's description names exactly one GL command (the decoder sometimes
/// makes a few calls in one step, and GLU, GLUT and glCallList make many): the property
/// "an erroring call changes nothing" is checked for these.
fn one_command(what: &str) -> bool {
    let mut depth = 0;
    let mut outer = String::new();
    for ch in what.chars() {
        match ch {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ if depth == 0 => outer.push(ch),
            _ => {}
        }
    }
    let commands = outer
        .split_whitespace()
        .filter(|w| w.starts_with("gl"))
        .count();
    commands == 1
        && what.starts_with("gl")
        && !what.starts_with("glu")
        && !what.starts_with("glCallList")
        && !outer.contains(',')
}
