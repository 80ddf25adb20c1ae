//! The drawing pipeline: what happens to a batch of glBegin/glEnd vertices when it is drawn.
//!
//! Stages, in the order data flows (one module each):
//! `assembly` (batches and primitive decomposition) → `transform` (object → clip space,
//! per-vertex lighting by `lighting`) → `clip` (homogeneous clipping) → `viewport`
//! (divide, viewport, snapping conventions) → facing, culling and polygon mode (here) →
//! `raster` (triangles, lines, points) → `fragment` (depth test, colour write).
//!
//! The reference for every pixel the specification leaves open is Mesa 22.3.6 llvmpipe,
//! so the pipeline follows its structure where that changes pixels: a draw whose vertices
//! all pass the clip test goes straight to rasterization with llvmpipe's own primitive
//! decomposition; a draw with any vertex outside the clip volume, or drawn with a polygon
//! mode other than GL_FILL or with polygon offset, goes through the draw module's
//! pipeline, which splits quads on the other diagonal (see `assembly`). State is read
//! once per batch into a `DrawState`.

pub mod assembly;
pub mod blend;
pub mod clip;
pub mod early;
pub mod fragment;
pub mod lighting;
pub mod raster;
mod sift;
pub mod transform;
pub mod viewport;

use std::sync::atomic::{AtomicU64, Ordering};

use glam::{DVec3, DVec4, Mat4, Vec4};

use crate::enums::{CullFaceMode, FrontFace, PolygonMode, PrimitiveMode, ShadeModel};
use crate::framebuffer::{Framebuffer, PixelRect};
use crate::state::State;
use crate::state::lighting::Material;

pub use assembly::{Batch, BatchVertex, Draw, SEALED_RUN};
pub use fragment::FragmentState;
pub use transform::{ShadedVertex, VertexLighting, slots};
pub use viewport::{MAX_ATTRS, ViewportTransform, WinVertex};

use raster::triangle::{Faces, Shading};

/// A fused multiply-add, a·b + c with one rounding, as llvmpipe's generated code uses it
/// for the viewport transform and for evaluating attribute planes.
///
/// `f32::mul_add` is a library call on CPUs built for without FMA, far too slow per
/// pixel, so this computes it in double precision instead: a·b is exact in f64, and the
/// one rounding of the f64 sum can only make the final rounding to f32 wrong when the sum
/// lands exactly half-way between two floats; then the sum's rounding error (TwoSum)
/// tells which way the exact value lies. The result equals the true fused operation for
/// every normal f32 result, on every machine.
#[inline]
pub fn fma(a: f32, b: f32, c: f32) -> f32 {
    let p = a as f64 * b as f64;
    let c = c as f64;
    let s = p + c;
    let r = s as f32;
    // Half-way between two floats: the low 29 of the 52 mantissa bits are 1000...0.
    if s.to_bits() & 0x1fff_ffff != 0x1000_0000 {
        return r;
    }
    let bb = s - p;
    let err = (p - (s - bb)) + (c - bb);
    if err == 0.0 || !r.is_finite() {
        return r;
    }
    // The exact value lies beyond s in the direction of err: take the neighbour of
    // larger magnitude if err points away from zero, else the smaller one.
    let want_larger = (err > 0.0) == (s > 0.0);
    let is_larger = (r as f64).abs() > s.abs();
    match (want_larger, is_larger) {
        (true, false) => f32::from_bits(r.to_bits() + 1),
        (false, true) => f32::from_bits(r.to_bits() - 1),
        _ => r,
    }
}

/// A fused multiply-add, for code generic over how it is computed.
pub trait FusedMulAdd {
    /// a·b + c with one rounding.
    fn fma(a: f32, b: f32, c: f32) -> f32;
}

/// `fma` in double precision, on any CPU.
pub struct Emulated;

impl FusedMulAdd for Emulated {
    #[inline(always)]
    fn fma(a: f32, b: f32, c: f32) -> f32 {
        fma(a, b, c)
    }
}

/// The CPU's fused multiply-add: one instruction in code compiled for it (a library call
/// elsewhere). The same result as `Emulated` for every normal f32 result.
pub struct Native;

impl FusedMulAdd for Native {
    #[inline(always)]
    fn fma(a: f32, b: f32, c: f32) -> f32 {
        a.mul_add(b, c)
    }
}

/// `x` rounded to the nearest integer, ties to even: `f32::round_ties_even`, which is a
/// software library call on CPUs built for without SSE4.1 (the x86-64 baseline), done
/// here with the FPU's own rounding: below 2^23 in magnitude, adding and subtracting 2^23
/// rounds to an integer in the default round-to-nearest-even mode; from 2^23 on every
/// float is an integer already (and NaN and the infinities pass through). For the tests
/// only, as the float rounding that the snapping (`raster::triangle::fixed`) and the
/// depth quantization (`fragment::quantize_depth`) replaced and are checked against.
#[cfg(test)]
pub(crate) fn round_even(x: f32) -> f32 {
    const TWO_23: f32 = 8_388_608.0;
    if x.abs() < TWO_23 {
        let m = TWO_23.copysign(x);
        // -0.5 < x < 0 gives +0.0 where round_ties_even gives -0.0: equal as numbers,
        // and every caller converts to an integer.
        (x + m) - m
    } else {
        x
    }
}

/// Polygon offset (GL 1.5 §3.5.5) as it applies to one polygon mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonOffset {
    /// GL_POLYGON_OFFSET_FACTOR.
    pub factor: f32,
    /// GL_POLYGON_OFFSET_UNITS times twice the depth buffer's resolution, as gallium
    /// scales it (`offset_units * mrd * 2`).
    pub units: f32,
}

/// Everything the pipeline needs from the GL state, computed once per batch.
#[derive(Clone, Debug)]
pub struct DrawState {
    /// Projection × modelview, multiplied in float as Mesa does on the CPU.
    pub mvp: Mat4,
    /// The viewport and depth-range mapping in storage orientation.
    pub viewport: ViewportTransform,
    /// Depth test, masks, scissor.
    pub fragment: FragmentState,
    /// GL_FLAT: every primitive takes its provoking vertex's colour.
    pub flat: bool,
    /// Per-vertex lighting, when GL_LIGHTING is enabled.
    pub lighting: Option<VertexLighting>,
    /// The materials current when the batch is drawn.
    pub materials: [Material; 2],
    /// GL_PHONG_WIN with lighting: the lighting equation per fragment.
    pub phong: Option<()>,
    /// Two-sided lighting: back faces take the back colours.
    pub two_sided: bool,
    /// GL_SEPARATE_SPECULAR_COLOR: a secondary colour is added after interpolation.
    pub separate_specular: bool,
    /// Facing and culling.
    pub faces: Faces,
    /// GL_POLYGON_MODE of front (0) and back (1) faces.
    pub polygon_mode: [PolygonMode; 2],
    /// Polygon offset for polygons drawn as points, lines and filled (None when off).
    pub offset: [Option<PolygonOffset>; 3],
    /// How many attribute slots vertices carry (what the clipper interpolates): the
    /// slots from here on are read by nothing, and a shaded vertex may hold anything there.
    pub attrs: usize,
    /// GL_POINT_SIZE, clamped to the supported range.
    pub point_size: f32,
    /// GL_LINE_WIDTH, clamped to the supported range.
    pub line_width: f32,
    /// Unlit batches whose colour is not a per-vertex attribute: that colour, for every
    /// fragment (see `Batch::color_varying`).
    pub constant_color: Option<([u8; 4], [f32; 4])>,
    /// GL_LINE_STIPPLE: the pattern and its repeat factor.
    pub stipple: Option<(u16, i32)>,
    /// GL_FOG: vertices carry their eye-space z in `slots::FOG`.
    pub fog: bool,
    /// The enabled user clip planes, in eye space (index, plane).
    pub user_planes: Vec<(usize, [f32; 4])>,
    /// The modelview matrix (for the fog coordinate of unlit vertices).
    pub modelview: Mat4,
}

impl DrawState {
    /// Reads the state a batch is drawn with.
    pub fn new(state: &State, fb: &Framebuffer) -> DrawState {
        let t = &state.transform;
        let r = &state.raster;
        let l = &state.lighting;
        let lighting = l.enabled.then(|| VertexLighting::new(l, t.modelview.top()));
        let phong = (lighting.is_some() && r.shade_model == ShadeModel::Phong).then_some(());
        let two_sided = lighting.is_some() && l.model.two_side;
        let separate_specular = lighting.as_ref().is_some_and(|v| v.setup.separate_specular);
        let attrs = if state.fog.enabled {
            slots::FOG + 1
        } else if phong.is_some() {
            slots::PHONG_COUNT
        } else if separate_specular {
            slots::BACK_SECONDARY + 4
        } else if two_sided {
            slots::BACK + 4
        } else {
            4
        };
        // The depth buffer's resolution, 1 / (2^bits - 1) (24 bits without a depth
        // buffer, as gallium assumes).
        let resolution = 1.0 / fb.depth_max().max(1) as f64;
        let resolution = if fb.depth_bits() > 0 {
            resolution
        } else {
            1.0 / 16777215.0
        };
        let offset = |on: bool| {
            on.then_some(PolygonOffset {
                factor: r.offset_factor,
                units: (r.offset_units as f64 * resolution * 2.0) as f32,
            })
        };
        let [range_min, range_max] = crate::get::WIDTH_RANGE;
        DrawState {
            mvp: crate::matrix::mul(t.projection.top(), t.modelview.top()),
            viewport: ViewportTransform::new(&t.viewport, &t.depth_range, fb.height()),
            fragment: FragmentState::new(state, fb),
            flat: r.shade_model == ShadeModel::Flat,
            lighting,
            materials: l.materials,
            phong,
            two_sided,
            separate_specular,
            faces: Faces {
                cull: r.cull_enabled.then_some(r.cull_face),
                front_ccw: r.front_face == FrontFace::Ccw,
            },
            polygon_mode: r.polygon_mode,
            offset: [
                offset(r.offset_enabled[0]),
                offset(r.offset_enabled[1]),
                offset(r.offset_enabled[2]),
            ],
            attrs,
            point_size: r.point_size.clamp(range_min, range_max),
            line_width: r.line_width.clamp(range_min, range_max),
            constant_color: None,
            stipple: r
                .line_stipple
                .then_some((r.stipple_pattern, r.stipple_repeat)),
            fog: state.fog.enabled,
            user_planes: transform::eye_planes(t),
            modelview: *t.modelview.top(),
        }
    }

    /// Whether polygons must take Mesa's draw pipeline even without clipping: llvmpipe
    /// leaves unfilled polygons to the draw module (`lp_state_rasterizer.c`), but does
    /// polygon offset of filled ones itself.
    fn needs_pipeline(&self) -> bool {
        self.polygon_mode != [PolygonMode::Fill; 2]
    }

    /// The colour slots of one facing: (primary, secondary).
    fn color_slots(&self, front: bool) -> (usize, Option<usize>) {
        let back = !front && self.two_sided;
        let primary = if back { slots::BACK } else { slots::FRONT };
        let secondary = self.separate_specular.then_some(if back {
            slots::BACK_SECONDARY
        } else {
            slots::FRONT_SECONDARY
        });
        (primary, secondary)
    }
}

/// Reusable per-batch memory, so that drawing allocates nothing once warmed up.
#[derive(Debug, Default)]
pub struct Scratch {
    shaded: transform::ShadedBuffer,
    /// Beside `shaded`, each slot's snapped position (`triangle::fixed` of its window
    /// position, or `transform::NOT_SNAPPED`; zero in slots not written yet, which
    /// nothing reads: only slots a map names are read): 8 bytes a vertex for the
    /// triangles to read, where a shaded vertex is 128 (reading those, the sift waited on
    /// memory for most of its time).
    snapped: Vec<[i32; 2]>,
    /// For each batch vertex, the slot of `shaded` that holds it (a u32: a batch of 2^32
    /// vertices would hold 192 GiB of them, far beyond what one can be given).
    map: Vec<u32>,
    /// For each position of an indexed draw, the slot of `shaded` that holds it; for a
    /// batch with sealed runs, each vertex of the tail's part and slot (`RunVertices`),
    /// before they are copied after the runs' (`early::BatchMaps`).
    indexed_map: Vec<u32>,
    /// Beside `map`, each batch vertex's clip mask against the view volume (the user
    /// planes left out): read with the map, it lets a triangle of a list (GL_TRIANGLES)
    /// wholly outside one plane be dropped without a look at its vertices. Beside
    /// `indexed_map`, the same for its positions: `indexed_masks`.
    masks: Vec<u16>,
    indexed_masks: Vec<u16>,
    /// The repeated-vertex cache of each shading thread (`shade_parallel`'s).
    caches: Vec<transform::VertexCache>,
    /// The runs of the batch being recorded that are shaded meanwhile.
    pub early: early::EarlyShading,
    /// The sift's lists (`sift`), share by share, target by target.
    sifted: Vec<Vec<sift::Survivor>>,
}

impl Scratch {
    /// Makes the shaded buffer `n` vertices long at least, every value of it `v` (the
    /// user-plane distances -v, and every clip mask all ones): what a slot may hold from
    /// an earlier batch.
    #[cfg(test)]
    pub(crate) fn fill_shaded_with(&mut self, n: usize, v: f32) {
        self.shaded.grow(n);
        self.shaded.fill(ShadedVertex {
            win: WinVertex {
                x: v,
                y: v,
                z: v,
                inv_w: v,
                attr: [v; MAX_ATTRS],
            },
            clip: [v; 4],
            clip_mask: u16::MAX,
            pad: u16::MAX,
            user: [-v; 6],
        });
    }
}

/// The CPU's prefetch hint, once the C boundary installs it (`install_prefetch`).
static PREFETCH: std::sync::OnceLock<PrefetchFn> = std::sync::OnceLock::new();

/// The signature of the prefetch hint: the lines of all the addresses given, in one
/// call (a call of its own for each of a triangle's three vertices was an indirect call
/// each).
pub type PrefetchFn = fn(&[*const u8]);

/// Makes `prefetch_all` call `f`, which must only hint the CPU to load the cache line at
/// each address it is given (the C boundary installs the x86 PREFETCHT0 instruction,
/// whose intrinsic takes a raw pointer). The first installation stays.
pub fn install_prefetch(f: PrefetchFn) {
    let _ = PREFETCH.set(f);
}

/// Hints the CPU to bring the cache lines holding each of `xs` in, in one call of the
/// hint: a hint only, with no effect on any result (nothing without an installed hint).
/// Used where the next data to read is known ahead and its loads would wait on memory.
#[inline(always)]
pub(crate) fn prefetch_all<T, const N: usize>(xs: [&T; N]) {
    if let Some(f) = PREFETCH.get() {
        f(&xs.map(|x| (x as *const T).cast()))
    }
}

/// How many threads draw: LITGL_THREADS if set (at least 1), else the machine's cores.
pub fn thread_count() -> usize {
    static COUNT: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *COUNT.get_or_init(|| {
        std::env::var("LITGL_THREADS")
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .clamp(1, MAX_THREADS)
    })
}

/// The drawing threads: a rayon pool (thread_count() − 1 threads, at least one for the
/// unit tests' forced layouts) whose threads litgl starts itself, so that it can join
/// them (`stop_drawing_threads`).
struct DrawingPool {
    pool: rayon_core::ThreadPool,
    threads: Vec<std::thread::JoinHandle<()>>,
    /// The process that started the threads: a child made by fork() has none of them.
    process: u32,
}

/// The pool's state: not started (None), started, or failed to start (Some(None)).
type PoolState = Option<Option<std::sync::Arc<DrawingPool>>>;
static POOL: std::sync::Mutex<PoolState> = std::sync::Mutex::new(None);

impl DrawingPool {
    fn start() -> Option<DrawingPool> {
        let threads = std::sync::Mutex::new(Vec::new());
        let pool = rayon_core::ThreadPoolBuilder::new()
            .num_threads(thread_count().saturating_sub(1).max(1))
            .spawn_handler(|t| {
                let name = format!("litgl-draw-{}", t.index());
                let handle = std::thread::Builder::new().name(name).spawn(|| t.run())?;
                if let Ok(mut threads) = threads.lock() {
                    threads.push(handle);
                }
                Ok(())
            })
            .build()
            .ok()?;
        let threads = threads.into_inner().unwrap_or_default();
        Some(DrawingPool {
            pool,
            threads,
            process: std::process::id(),
        })
    }
}

/// Forgets a pool inherited through fork(): its threads live only in the parent, so it
/// can neither run work nor be joined here (waiting on it would hang, joining it panics);
/// its memory is left as it is.
fn forget_if_inherited(state: &mut PoolState, process: u32) {
    let inherited = matches!(state, Some(Some(p)) if p.process != process);
    if inherited && let Some(Some(p)) = state.take() {
        std::mem::forget(p);
    }
}

/// The drawing pool, started on first use and kept until `stop_drawing_threads` (and
/// started again in a child process after fork()); None when its threads could not be
/// started (everything is then drawn on the calling thread).
fn drawing_pool() -> Option<std::sync::Arc<DrawingPool>> {
    drawing_pool_of(std::process::id())
}

/// `drawing_pool` for a caller that knows its process's id (`std::process::id()`, a
/// system call each time).
fn drawing_pool_of(process: u32) -> Option<std::sync::Arc<DrawingPool>> {
    let mut state = POOL.lock().ok()?;
    forget_if_inherited(&mut state, process);
    state
        .get_or_insert_with(|| DrawingPool::start().map(std::sync::Arc::new))
        .clone()
}

/// Ends the drawing threads (when the last context is destroyed, and before GLUT ends the
/// process) and waits for them to exit, so that a program done drawing leaves no thread
/// of litgl's behind; the next draw starts them again. If a draw on another thread still
/// holds the pool, that draw ends it when done, and its threads then exit without being
/// waited for.
pub fn stop_drawing_threads() {
    let pool = match POOL.lock() {
        Ok(mut state) => {
            forget_if_inherited(&mut state, std::process::id());
            state.take().flatten()
        }
        Err(_) => None,
    };
    if let Some(DrawingPool { pool, threads, .. }) = pool.and_then(std::sync::Arc::into_inner) {
        // Dropping the pool tells its threads to exit once out of work (no draw holds
        // it; a run some thread is shading while its batch is recorded is finished
        // first, and one never started is shaded at its batch's draw).
        drop(pool);
        for t in threads {
            let _ = t.join();
        }
    }
}

/// How many times `run_parallel` has handed work to the pool.
static PARALLEL_CALLS: AtomicU64 = AtomicU64::new(0);

/// How long a pool thread done with its part of a `run_parallel` waits, spinning, for
/// the next one. A draw hands work out two or three times in quick succession (shading,
/// sift, drawing), and the pool's threads slept between them: 90% of the parts given
/// to the second thread in the lecture scene started 15-100 us late, woken each time
/// (with the wait, two thirds start within 5 us).
const LINGER: std::time::Duration = std::time::Duration::from_micros(60);

/// Dropped at the end of a pool thread's part of `run_parallel` call `call`: queues on
/// that thread a job that spins until the next call or for `LINGER`, whichever is first.
/// (A job of its own, after the part: the call returns when the parts are done.)
struct LingerAfter<'p> {
    pool: &'p rayon_core::ThreadPool,
    call: u64,
}

impl Drop for LingerAfter<'_> {
    fn drop(&mut self) {
        let call = self.call;
        self.pool.spawn(move || {
            let start = std::time::Instant::now();
            while PARALLEL_CALLS.load(Ordering::Relaxed) == call && start.elapsed() < LINGER {
                // Work queued meanwhile (an early shading run, another part) is run at
                // once, and ends the wait.
                if let Some(rayon_core::Yield::Executed) = rayon_core::yield_now() {
                    return;
                }
                std::hint::spin_loop();
            }
        });
    }
}

/// Runs `work` on each of `items` and returns when all are done: the first on the
/// calling thread, the others on the drawing pool (or in turn on the calling thread when
/// there is no pool). Which thread runs an item never changes what it computes: every
/// split is fixed before the work starts.
pub(crate) fn run_parallel<T: Send>(items: impl Iterator<Item = T>, work: impl Fn(T) + Sync) {
    let mut items = items.peekable();
    let Some(first) = items.next() else {
        return;
    };
    // (One item needs no pool: it is not even started.)
    match items.peek().and_then(|_| drawing_pool()) {
        Some(p) => {
            let call = PARALLEL_CALLS.fetch_add(1, Ordering::Relaxed) + 1;
            p.pool.in_place_scope(|s| {
                let work = &work;
                for item in items {
                    let pool = &p.pool;
                    s.spawn(move |_| {
                        let _linger = LingerAfter { pool, call };
                        work(item)
                    });
                }
                work(first);
            })
        }
        None => {
            work(first);
            items.for_each(work);
        }
    }
}

/// Runs `work(state, i, item)` for each item i of `items`, on one thread for each of
/// `states` (at most; `run_parallel`), each thread with the state it was given and
/// taking the next item no thread has taken yet until none is left: a thread that gets
/// through its items sooner takes more of them. For work whose outcome does not depend
/// on which thread does which item. (`states` must not be empty: then nothing runs.)
pub(crate) fn run_claimed<T: Send, S: Send>(
    items: impl IntoIterator<Item = T>,
    states: &mut [S],
    work: impl Fn(&mut S, usize, &mut T) + Sync,
) {
    let items: Vec<std::sync::Mutex<T>> = items.into_iter().map(std::sync::Mutex::new).collect();
    debug_assert!(
        !states.is_empty() || items.is_empty(),
        "no thread to run them"
    );
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = states.len().min(items.len());
    run_parallel(states[..threads].iter_mut(), |state| {
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some(item) = items.get(i) else {
                break;
            };
            // (Each item's lock is taken once, by the thread that claimed it.)
            let mut item = item
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            work(state, i, &mut item);
        }
    });
}

/// The most threads that draw.
const MAX_THREADS: usize = 64;
/// Rows per band when a batch is drawn band by band (`Layout::Bands`).
const BAND_ROWS: usize = 16;
/// Rows per band when threads share the framebuffer in interleaved bands
/// (`Layout::Interleaved`). A triangle across a band's edge is set up by both threads,
/// and sifted into both: at 16 rows the lecture scene (512 x 512, triangles of tens of
/// pixels) drew on two threads in 0.9 of one thread's time; at 64 it takes 0.91 of 16's
/// (paired medians of 12; 32: 0.92, 128: slower again, 4 bands for 2 threads), the
/// spheres and fill unchanged.
const INTERLEAVED_ROWS: usize = 64;
/// Fewer items than this (a batch's vertices to shade, an indexed draw's elements to
/// read or indices to mark and gather) are worked on by one thread (`parallel_part`).
const PARALLEL_VERTICES: usize = 2048;
/// Shares of a sifted batch's triangles per drawing thread (`rasterize`).
const SIFT_SHARES: usize = 4;
/// Parts of an indexed draw's distinct vertices per drawing thread (`shade_parallel`).
const SHADE_SHARES: usize = 4;

/// How long each part of `n` items is when they are shared among the drawing threads
/// (`run_parallel`): one part per thread from PARALLEL_VERTICES items on, else one.
pub(crate) fn parallel_part(n: usize) -> usize {
    let threads = thread_count();
    if threads > 1 && n >= PARALLEL_VERTICES {
        n.div_ceil(threads)
    } else {
        n.max(1)
    }
}

/// Batches whose primitives cover fewer pixels than this (by their bounding box) are
/// rasterized on one thread: handing work to a second thread costs more than it saves.
/// (128 x 128: the lecture benchmark's objects at 512 x 512, about 2 ms of rasterizing
/// each, gained ~12% on two threads from here, measured when every batch started its own
/// threads; with the kept pool the break-even may lie lower, not measured again.)
const PARALLEL_PIXELS: f32 = 16384.0;
/// ... unless they have this many vertices: then the per-triangle work alone pays for a
/// second thread (each thread rejects the triangles outside its bands after the bounds).
/// (16384 before: the lecture benchmark's sphere and torus, ~4900 and ~3700 vertices,
/// drew on one thread in about a quarter of the frames, those where their box fell
/// below PARALLEL_PIXELS; at 2048 the scene took 0.97 of the time, interleaved medians
/// of 11.)
const PARALLEL_RASTER_VERTICES: usize = 2048;
/// Batches of at most this many vertices that cover PARALLEL_PIXELS are drawn band by
/// band (`fragment::band_targets`): with so few primitives, setting each up once per
/// band costs less than sweeping the whole framebuffer through the cache per primitive.
const BAND_MAJOR_VERTICES: usize = 256;

/// How a batch's primitives are rasterized. Every layout writes the same pixels: each
/// pixel is written by one target only, and sees the primitives in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Layout {
    /// One target, the whole framebuffer, on the calling thread.
    Whole,
    /// One target per thread, each owning interleaved bands of rows
    /// (`fragment::split_targets`); every thread walks every primitive.
    Interleaved,
    /// One target per band (`fragment::band_targets`), the bands dealt out to the
    /// threads; every primitive is walked once per band, while that band's pixels stay
    /// in cache.
    Bands,
}

/// The unit tests' random numbers: xorshift64, from a non-zero seed.
#[cfg(test)]
pub(crate) struct TestRng(pub(crate) u64);

#[cfg(test)]
impl TestRng {
    pub(crate) fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    pub(crate) fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    /// In [lo, hi), in steps of (hi − lo)/2^20.
    pub(crate) fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.below(1 << 20) as f32 / (1 << 20) as f32)
    }

    pub(crate) fn pick(&mut self, v: &[u32]) -> u32 {
        v[self.below(v.len() as u64) as usize]
    }
}

#[cfg(test)]
thread_local! {
    /// A layout the unit tests impose on this thread's draws.
    pub(crate) static FORCE_LAYOUT: std::cell::Cell<Option<Layout>> =
        const { std::cell::Cell::new(None) };
}

/// The layout for a batch of `total` vertices shaded as `shaded`, on `threads` threads.
fn choose_layout<'a, I: Iterator<Item = &'a [ShadedVertex]>>(
    total: usize,
    shaded: impl Fn() -> I,
    threads: usize,
) -> Layout {
    #[cfg(test)]
    if let Some(l) = FORCE_LAYOUT.with(std::cell::Cell::get) {
        return l;
    }
    // The covered area is only looked at when it can decide (it walks every vertex).
    let large = || covered_area(shaded().flatten()) >= PARALLEL_PIXELS;
    if total <= BAND_MAJOR_VERTICES {
        // Bands only for few primitives that lie inside the clip volume (a clipped one
        // would be clipped again in every band; with every vertex inside, the area is a
        // real box).
        if !large() {
            Layout::Whole
        } else if shaded().flatten().all(|s| s.clip_mask == 0) {
            Layout::Bands
        } else if threads > 1 {
            Layout::Interleaved
        } else {
            Layout::Whole
        }
    } else if threads > 1 && (total >= PARALLEL_RASTER_VERTICES || large()) {
        Layout::Interleaved
    } else {
        Layout::Whole
    }
}

/// Draws every draw of `batch` into `fb`.
///
/// Vertices are shaded once (in parallel chunks for large batches, and the runs sealed
/// while the batch was recorded by the drawing pool meanwhile: `early`); then the
/// primitives are rasterized, in order, in one of the `Layout`s: on one target, on one
/// target per thread owning interleaved bands of rows, or band by band. Each pixel is
/// written by one thread only and in primitive order, so the image is the same for any
/// number of threads and any layout.
pub fn draw_batch(ds: &DrawState, fb: &mut Framebuffer, batch: &Batch, scratch: &mut Scratch) {
    if ds.fragment.clip_rect.is_empty() {
        return;
    }
    if batch.sealed().is_empty() {
        let total = batch.vertices().len();
        let written = shade_parallel(ds, batch, batch.vertices(), 0, scratch);
        let (shaded, mut map) = (&scratch.shaded[..total], &scratch.map[..total]);
        let mut masks = &scratch.masks[..total];
        // An indexed draw's positions name batch vertices; its map names their slots.
        let positions = match batch.elements() {
            Some(e) => {
                let (m, k) = (&mut scratch.indexed_map, &mut scratch.indexed_masks);
                k.clear();
                k.resize(e.len(), 0);
                let gather = |(k, e): (&mut [u16], &[u32])| {
                    for (k, &i) in k.iter_mut().zip(e) {
                        *k = masks.get(i as usize).copied().unwrap_or(0);
                    }
                };
                // On every thread for a large draw: on the calling thread alone, the
                // gather of the sphere benchmark's 1.2M masks was 3% of its frame.
                let part = parallel_part(e.len());
                run_parallel(k.chunks_mut(part).zip(e.chunks(part)), gather);
                // An indexed draw's vertices are distinct, shaded each in its own slot
                // (no cache): the map is then the identity, and the positions are their
                // own map (a pass over the map instead of a gather of every position).
                if map.iter().enumerate().all(|(i, &slot)| slot as usize == i) {
                    // (Every position names a vertex: `Context::draw_indexed_vertices`
                    // draws nothing otherwise, and `Context::draw_elements` has it from
                    // `DistinctElements::find`, with one vertex per element.)
                    debug_assert!(e.iter().all(|&i| (i as usize) < total));
                    map = e;
                } else {
                    m.clear();
                    m.extend(e.iter().map(|&i| map.get(i as usize).copied().unwrap_or(0)));
                    map = &m[..];
                }
                masks = &k[..];
                e.len()
            }
            None => total,
        };
        let runs = || written.iter().map(|r| &shaded[r.clone()]);
        let snapped = &scratch.snapped[..total];
        let vertices = |d: &Draw| Vertices {
            shaded,
            snapped,
            map: &map[d.start..d.start + d.count],
            masks: &masks[d.start..d.start + d.count],
        };
        let layout = choose_layout(positions, runs, thread_count());
        rasterize(ds, fb, batch, layout, vertices, &mut scratch.sifted);
        return;
    }
    // Runs were sealed: their shadings, and the vertices after them (any number, in
    // parts a run long). A run whose shading failed, or cannot be had after fork(), is
    // shaded again here (its vertices were kept: a run's are given back only once it
    // is shaded, `EarlyShading::run_done`).
    let runs = scratch.early.finish();
    if runs.len() != batch.sealed().len() {
        // (Never: every run sealed is handed out, `Context::seal_run`.)
        debug_assert!(
            false,
            "{} runs shaded for {} sealed",
            runs.len(),
            batch.sealed().len()
        );
        scratch.early.recycle(runs.into_iter().flatten().collect());
        if let Some(unsealed) = batch.unsealed() {
            draw_batch(ds, fb, &unsealed, scratch);
        }
        return;
    }
    let mut shaded_runs = Vec::with_capacity(runs.len());
    for (k, run) in runs.into_iter().enumerate() {
        match run.or_else(|| shade_run_here(ds, batch, k, scratch)) {
            Some(r) => shaded_runs.push(r),
            None => {
                // (Never: its vertices were kept.)
                debug_assert!(false, "run {k} neither shaded nor kept");
                scratch.early.recycle(shaded_runs);
                return;
            }
        }
    }
    let runs = shaded_runs;
    let first = batch.len() - batch.vertices().len();
    let written = shade_parallel(ds, batch, batch.vertices(), first, scratch);
    let tail = batch.vertices().len();
    // One map for the whole batch, each entry naming a part and a slot there (looking
    // each vertex up through its run's own map cost ~30 instructions a triangle per
    // thread). The runs' maps name them so already, and were copied in by the threads
    // that shaded them (a run that was not, after fork(), is copied here); the tail's
    // entries follow.
    let (generation, mut maps) = scratch.early.take_maps();
    for (part, r) in runs.iter().enumerate() {
        if r.placed != Some(generation) {
            let snapped = r.snapped.get(..r.written).unwrap_or(&[]);
            maps.place(part * SEALED_RUN, &r.map, &r.masks, snapped);
        }
    }
    let sealed = runs.len() * SEALED_RUN;
    // The tail's slots follow the runs' parts: part runs.len() + slot / SEALED_RUN, at
    // slot % SEALED_RUN (so a sum, where a tail no longer than a run could take an or).
    let tag = (runs.len() as u32) << early::RUN_SHIFT;
    let tail_map = &mut scratch.indexed_map;
    tail_map.clear();
    tail_map.extend(scratch.map[..tail].iter().map(|&slot| slot + tag));
    maps.place(
        sealed,
        tail_map,
        &scratch.masks[..tail],
        &scratch.snapped[..tail],
    );
    // Every part a whole run long (the tail's buffer grown to whole runs, at least one),
    // so that a map entry's slot, its low bits, needs no bounds check: `RunVertices::at`
    // is made for every vertex of every triangle on every drawing thread.
    let tail_parts = tail.div_ceil(SEALED_RUN).max(1);
    scratch.shaded.grow(tail_parts * SEALED_RUN);
    let parts: Vec<&[ShadedVertex; SEALED_RUN]> = runs
        .iter()
        .filter_map(|r| r.shaded.first_chunk())
        .chain(scratch.shaded.as_chunks().0.iter().take(tail_parts))
        .collect();
    let short = runs.iter().any(|r| r.snapped.len() < r.written);
    if parts.len() != runs.len() + tail_parts || short {
        // (Never: each run's buffers hold a whole run, `RunJob::claim_and_run`; and a run
        // whose snapped positions were shorter than its shading would have placed none.)
        debug_assert!(false, "a run's buffers hold less than a run");
        drop(parts);
        scratch.early.put_maps(maps);
        scratch.early.recycle(runs);
        return;
    }
    let distinct = || {
        let sealed = runs.iter().map(|r| &r.shaded[..r.written]);
        sealed.chain(written.iter().map(|r| &scratch.shaded[r.clone()]))
    };
    let layout = choose_layout(batch.len(), distinct, thread_count());
    let (map, masks) = (&maps.map[..batch.len()], &maps.masks[..batch.len()]);
    let vertices = |d: &Draw| RunVertices {
        parts: &parts,
        snapped: &maps.snapped,
        map: &map[d.start..d.start + d.count],
        masks: &masks[d.start..d.start + d.count],
    };
    rasterize(ds, fb, batch, layout, vertices, &mut scratch.sifted);
    drop(parts);
    scratch.early.put_maps(maps);
    scratch.early.recycle(runs);
}

/// Shades sealed run `k` of `batch` on this thread (its shading by the pool failed, or
/// cannot be had after fork()), as the pool would have: None if its vertices were given
/// back (never: see `draw_batch`).
fn shade_run_here(
    ds: &DrawState,
    batch: &Batch,
    k: usize,
    scratch: &mut Scratch,
) -> Option<early::ShadedRun> {
    let vertices = batch.sealed().get(k).filter(|v| v.len() == SEALED_RUN)?;
    let mut out = scratch.early.spare_run();
    out.fit(SEALED_RUN);
    // The batch's materials and all its changes: the shading applies those before the
    // run's first vertex first.
    let (materials_at_start, changes) = batch.material_changes();
    let run = transform::ShadeRun {
        vertices,
        first: k * SEALED_RUN,
        base: k << early::RUN_SHIFT,
        materials_at_start,
        changes,
        distinct: false,
        keep_cache: false,
        one_color: !batch.color_varying(),
    };
    if scratch.caches.is_empty() {
        scratch.caches.push(Default::default());
    }
    let early::ShadedRun {
        shaded,
        snapped,
        map,
        masks,
        ..
    } = &mut out;
    out.written = transform::shade_run(
        ds,
        &run,
        shaded,
        snapped,
        map,
        masks,
        &mut scratch.caches[0],
    );
    out.placed = None;
    Some(out)
}

/// Makes `v` at least `n` entries long (at least twice as long as it was, so that a
/// batch growing frame by frame does not copy each time), the new entries zero. It grows
/// into a zeroed allocation (the entries it held copied over) instead of writing every
/// new entry: a large block the allocator maps fresh (as glibc does for large ones,
/// while its threshold for them is low) is then untouched, and only the pages written
/// later are faulted in. Each entry of the vertex buffers is written before it is read,
/// and most of a run-long buffer may never be. Each first touch of a page took 2.3 us on
/// this VM; grown entry by entry, the buffers (with `transform::ShadedBuffer`) cost a
/// GLUT teapot program 270 of its 1360 page faults.
pub(crate) fn grow_zeroed<T: bytemuck::Zeroable + Clone>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        let mut grown = bytemuck::zeroed_vec(n.max(2 * v.len()));
        grown[..v.len()].clone_from_slice(v);
        *v = grown;
    }
}

/// Shades `vertices`, the batch's vertices from index `first` on, into `scratch.shaded`
/// (and their snapped positions into `scratch.snapped`), `scratch.map` and
/// `scratch.masks` (in parallel chunks for many); returns the runs of distinct vertices
/// written, one per chunk.
fn shade_parallel(
    ds: &DrawState,
    batch: &Batch,
    vertices: &[BatchVertex],
    first: usize,
    scratch: &mut Scratch,
) -> [std::ops::Range<usize>; MAX_THREADS] {
    let threads = thread_count();
    let total = vertices.len();
    // Shading writes what it needs of these before anything reads it, so they are only
    // grown, never cleared (each on its own: a batch with sealed runs grows `shaded` to
    // a whole run).
    scratch.shaded.grow(total);
    grow_zeroed(&mut scratch.snapped, total);
    grow_zeroed(&mut scratch.map, total);
    grow_zeroed(&mut scratch.masks, total);
    let shaded = &mut scratch.shaded[..total];
    let snapped = &mut scratch.snapped[..total];
    let map = &mut scratch.map[..total];
    let masks = &mut scratch.masks[..total];
    if scratch.caches.len() < threads {
        scratch.caches.resize_with(threads, Default::default);
    }
    let (materials_at_start, changes) = batch.material_changes();
    let run = |start: usize, len: usize| transform::ShadeRun {
        vertices: &vertices[start..start + len],
        first: first + start,
        base: start,
        materials_at_start,
        changes,
        distinct: batch.elements().is_some(),
        keep_cache: false,
        one_color: !batch.color_varying(),
    };
    // Each chunk of the batch is shaded into the same range of `shaded`, its distinct
    // vertices from the range's start on; `written` holds those runs.
    let mut written: [std::ops::Range<usize>; MAX_THREADS] = std::array::from_fn(|_| 0..0);
    // An indexed draw's distinct vertices, which no cache serves, in SHADE_SHARES parts
    // per thread, others' in one part per thread (`parallel_part`: a part of a mesh is
    // served by its thread's cache); each part taken by the next thread free, which
    // shades it with its own cache (with a part per thread dealt out, an indexed draw
    // waited for the slower thread).
    let chunk = match parallel_part(total) {
        chunk if chunk < total && batch.elements().is_some() => {
            total.div_ceil((threads * SHADE_SHARES).min(MAX_THREADS))
        }
        chunk => chunk,
    };
    let parts = shaded
        .chunks_mut(chunk)
        .zip(snapped.chunks_mut(chunk))
        .zip(map.chunks_mut(chunk).zip(masks.chunks_mut(chunk)))
        .zip(written.iter_mut());
    let caches = &mut scratch.caches[..threads];
    run_claimed(parts, caches, |cache, i, (((out, s), (m, k)), w)| {
        let n = transform::shade_run(ds, &run(i * chunk, m.len()), out, s, m, k, cache);
        **w = i * chunk..i * chunk + n;
    });
    written
}

/// Rasterizes every draw of `batch` in `layout`, each draw's shaded vertices given by
/// `vertices`.
fn rasterize<'a, V: VertexSource<'a>>(
    ds: &DrawState,
    fb: &mut Framebuffer,
    batch: &Batch,
    layout: Layout,
    vertices: impl Fn(&Draw) -> V + Sync,
    sifted: &mut Vec<Vec<sift::Survivor>>,
) {
    let threads = thread_count();
    let draw_all = |target: &mut fragment::Target| {
        for draw in batch.draws() {
            draw_shaded(ds, target, draw.mode, vertices(draw));
        }
    };
    match layout {
        Layout::Bands => {
            let bands = fragment::band_targets(fb, &ds.fragment, BAND_ROWS);
            let mut groups: Vec<Vec<fragment::Target>> = (0..threads).map(|_| Vec::new()).collect();
            for (i, t) in bands.into_iter().enumerate() {
                groups[i % threads].push(t);
            }
            run_parallel(groups.iter_mut(), |g| g.iter_mut().for_each(draw_all));
        }
        Layout::Interleaved => {
            let mut targets =
                fragment::split_targets(fb, &ds.fragment, threads.max(2), INTERLEAVED_ROWS);
            let draws = batch.draws();
            match draws.first() {
                Some(d) if sift::applies(ds, draws) => {
                    // The triangles in SIFT_SHARES shares per thread, each sifted for
                    // every target, each thread taking the next share no thread has
                    // (a mesh's cost varies along it, and so do the threads' speeds:
                    // with shares t, t + n, t + 2n, ... for thread t, the pool's thread
                    // sifted the benchmark sphere for up to twice as long as the drawing
                    // thread, which then waited). Then each thread draws its target's
                    // lists of every share, in share order: which thread sifted a share
                    // changes nothing drawn.
                    let n = targets.len();
                    let k = n * SIFT_SHARES;
                    if sifted.len() < k * n {
                        sifted.resize_with(k * n, Vec::new);
                    }
                    let rows = (ds.fragment.clip_rect, INTERLEAVED_ROWS);
                    // (One unit state a thread: no allocation.)
                    let shares = sifted[..k * n].chunks_mut(n);
                    run_claimed(shares, &mut vec![(); n], |_, share, lists| {
                        sift::sift_share(ds, draws, &vertices, rows, (share, k), lists)
                    });
                    let lists = &sifted[..k * n];
                    run_parallel(targets.iter_mut().enumerate(), |(i, target)| {
                        let lists = lists.iter().skip(i).step_by(n);
                        sift::draw_lists(ds, target, vertices(d), lists)
                    });
                    sift::trim(sifted);
                }
                _ => run_parallel(targets.iter_mut(), draw_all),
            }
        }
        Layout::Whole => draw_all(&mut fragment::Target::new(fb, &ds.fragment)),
    }
}

/// The area of the bounding box of the vertices inside the clip volume, a cheap bound
/// on the work of rasterizing them (vertices outside count as covering the window).
fn covered_area<'a>(v: impl Iterator<Item = &'a ShadedVertex>) -> f32 {
    let (mut x0, mut y0, mut x1, mut y1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
    for (i, s) in v.enumerate() {
        if s.clip_mask != 0 {
            return f32::MAX;
        }
        x0 = x0.min(s.win.x);
        x1 = x1.max(s.win.x);
        y0 = y0.min(s.win.y);
        y1 = y1.max(s.win.y);
        // Enough is known once the bound passes the threshold.
        if i % 256 == 255 && (x1 - x0) * (y1 - y0) >= PARALLEL_PIXELS {
            return PARALLEL_PIXELS;
        }
    }
    if x1 < x0 { 0.0 } else { (x1 - x0) * (y1 - y0) }
}

/// The per-fragment lighting of GL_PHONG_WIN for one facing: the interpolated normal is
/// renormalized and the lighting equation evaluated at the interpolated eye position.
fn phong_color(ds: &DrawState, front: bool, attr: &[f32; MAX_ATTRS]) -> [f32; 4] {
    let Some(lit) = &ds.lighting else {
        return [0.0; 4];
    };
    let v3 = |s: usize| DVec3::new(attr[s] as f64, attr[s + 1] as f64, attr[s + 2] as f64);
    let mut n = v3(slots::NORMAL);
    let len = n.length();
    if len > 0.0 {
        n /= len;
    }
    let eye = v3(slots::EYE);
    let color = Vec4::from_slice(&attr[slots::COLOR..slots::COLOR + 4]);
    let m = transform::vertex_materials(&ds.materials, lit.color_material, color);
    let back = !front && ds.two_sided;
    let (material, n) = if back { (&m[1], -n) } else { (&m[0], n) };
    let c = lighting::light_vertex(&lit.setup, material, eye, n);
    let sum = (c.primary.clamp(DVec4::ZERO, DVec4::ONE)
        + c.secondary.clamp(DVec4::ZERO, DVec4::ONE))
    .to_array();
    sum.map(|v| v as f32)
}

/// The two shadings (front, back) of a primitive whose provoking vertex is `provoking`.
#[inline]
fn with_shadings<R>(
    ds: &DrawState,
    provoking: &WinVertex,
    f: impl FnOnce([&Shading; 2]) -> R,
) -> R {
    if ds.phong.is_some() {
        let front = |a: &[f32; MAX_ATTRS]| phong_color(ds, true, a);
        let back = |a: &[f32; MAX_ATTRS]| phong_color(ds, false, a);
        let s = [
            Shading::PerFragment(&front, slots::PHONG_COUNT),
            Shading::PerFragment(&back, slots::PHONG_COUNT),
        ];
        return f([&s[0], &s[1]]);
    }
    let make = |front: bool| {
        facing_shading(ds, front).unwrap_or_else(|| {
            let (primary, secondary) = ds.color_slots(front);
            let cf: [f32; 4] = std::array::from_fn(|k| {
                provoking.attr[primary + k] + secondary.map_or(0.0, |s| provoking.attr[s + k])
            });
            Shading::Flat(cf.map(fragment::unorm8), cf)
        })
    };
    let s = [make(true), make(false)];
    f([&s[0], &s[1]])
}

/// One facing's shading (`with_shadings`) where the provoking vertex does not decide
/// it: smooth, or a constant colour; None for a flat shading of the vertex colours, or
/// with per-fragment lighting.
#[inline]
fn facing_shading(ds: &DrawState, front: bool) -> Option<Shading<'static>> {
    if ds.phong.is_some() {
        return None;
    }
    let (primary, secondary) = ds.color_slots(front);
    match ds.constant_color {
        Some((c, cf)) => Some(Shading::Flat(c, cf)),
        None => (!ds.flat).then_some(Shading::Smooth { primary, secondary }),
    }
}

/// Both shadings (front, back) when they are the same for every primitive of the batch
/// (`facing_shading`), made once rather than per primitive.
fn batch_shadings(ds: &DrawState) -> Option<[Shading<'static>; 2]> {
    Some([facing_shading(ds, true)?, facing_shading(ds, false)?])
}

/// `with_shadings` with the batch's shadings `same` when they were made
/// (`batch_shadings`; the provoking vertex is then not looked up).
#[inline(always)]
fn with_shadings_of<'v, R>(
    ds: &DrawState,
    same: Option<&[Shading; 2]>,
    provoking: impl FnOnce() -> &'v WinVertex,
    f: impl FnOnce([&Shading; 2]) -> R,
) -> R {
    match same {
        Some([front, back]) => f([front, back]),
        None => with_shadings(ds, provoking(), f),
    }
}

/// The shaded vertices of one draw, by the draw's own index, through a map with an
/// entry per vertex.
trait VertexSource<'a>: Copy {
    /// The map.
    fn map(&self) -> &'a [u32];

    /// Each vertex's clip mask against the view volume (`Scratch::masks`).
    fn masks(&self) -> &'a [u16];

    /// How many.
    #[inline(always)]
    fn len(&self) -> usize {
        self.map().len()
    }

    /// The vertex a map entry names (the same vertex for any draw of the batch).
    fn at(&self, id: u32) -> &'a ShadedVertex;

    /// Its snapped position (`triangle::fixed` of `at(id).win`, or
    /// `transform::NOT_SNAPPED`), from the compact array beside the vertices.
    fn snapped(&self, id: u32) -> [i32; 2];

    /// Vertex i.
    #[inline(always)]
    fn get(&self, i: usize) -> &'a ShadedVertex {
        self.at(self.map()[i])
    }

    /// All of them, in order.
    fn iter(&self) -> impl Iterator<Item = &'a ShadedVertex> {
        (0..self.len()).map(|i| self.get(i))
    }
}

/// The shaded vertices of one draw: its vertex i is `shaded[map[i]]` (repeated vertices
/// are shaded once).
#[derive(Clone, Copy)]
struct Vertices<'a> {
    shaded: &'a [ShadedVertex],
    /// Beside `shaded`: `Scratch::snapped`.
    snapped: &'a [[i32; 2]],
    map: &'a [u32],
    masks: &'a [u16],
}

impl<'a> VertexSource<'a> for Vertices<'a> {
    #[inline(always)]
    fn map(&self) -> &'a [u32] {
        self.map
    }

    #[inline(always)]
    fn masks(&self) -> &'a [u16] {
        self.masks
    }

    #[inline(always)]
    fn at(&self, id: u32) -> &'a ShadedVertex {
        &self.shaded[id as usize]
    }

    #[inline(always)]
    fn snapped(&self, id: u32) -> [i32; 2] {
        self.snapped[id as usize]
    }
}

/// The shaded vertices of one draw of a batch with sealed runs, in parts (the runs, then
/// the vertices after them, each a whole run long): its vertex i is in part
/// `map[i] >> RUN_SHIFT`, at the slot of the low bits.
#[derive(Clone, Copy)]
struct RunVertices<'a> {
    parts: &'a [&'a [ShadedVertex; SEALED_RUN]],
    /// The snapped position of each map entry (`early::BatchMaps::snapped`).
    snapped: &'a [[i32; 2]],
    map: &'a [u32],
    masks: &'a [u16],
}

impl<'a> VertexSource<'a> for RunVertices<'a> {
    #[inline(always)]
    fn map(&self) -> &'a [u32] {
        self.map
    }

    #[inline(always)]
    fn masks(&self) -> &'a [u16] {
        self.masks
    }

    #[inline(always)]
    fn at(&self, id: u32) -> &'a ShadedVertex {
        let id = id as usize;
        &self.parts[id >> early::RUN_SHIFT][id & (SEALED_RUN - 1)]
    }

    #[inline(always)]
    fn snapped(&self, id: u32) -> [i32; 2] {
        self.snapped[id as usize]
    }
}

/// Decomposes one draw of shaded vertices and rasterizes its primitives.
fn draw_shaded<'a>(
    ds: &DrawState,
    target: &mut fragment::Target,
    mode: PrimitiveMode,
    v: impl VertexSource<'a>,
) {
    match mode {
        PrimitiveMode::Points => {
            for s in v.iter() {
                if s.clip_mask == 0 {
                    with_shadings(ds, &s.win, |sh| {
                        raster::point::draw_point(target, &s.win, ds.point_size, sh[0])
                    });
                }
            }
        }
        PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            // The stipple counter starts again at every independent segment, and once per
            // strip (Mesa's DRAW_PIPE_RESET_STIPPLE).
            let mut counter = 0.0f32;
            let mut first = true;
            assembly::for_each_line(mode, v.len(), |a, b| {
                if mode == PrimitiveMode::Lines || first {
                    counter = 0.0;
                }
                first = false;
                with_shadings(ds, &v.get(b).win, |sh| {
                    draw_line(ds, target, v.get(a), v.get(b), sh[0], &mut counter)
                });
            });
        }
        _ => {
            // (Only quads' and quad strips' draws look at every vertex's clip mask for
            // their path: a pass over the draw's shaded vertices.)
            let filled = !ds.needs_pipeline();
            let path = assembly::Path::of_draw(mode, filled, || v.iter().any(|s| s.clip_mask != 0));
            // The line stipple of polygon edges starts again at every triangle but the
            // second of a quad and all but the first of a polygon (Mesa's decomposition
            // flags, `draw_decompose_tmp.h`).
            let mut stipple = 0.0f32;
            // A list of triangles is first screened by what the map and the masks alone
            // tell, before a look at the vertices (`draws_nothing`; one wholly outside
            // one plane touches no stipple either). (The API benchmark's triangles are
            // all dropped so; this took their walk from ~80 instructions a triangle, on
            // each drawing thread, to ~15. The other modes go without: a strip's
            // triangles share vertices, and on screen the sifting cost a lit sphere's
            // strip ~6%.)
            let inside_only = filled && ds.user_planes.is_empty();
            let dropped = |m: &[u32], k: &[u16]| {
                draws_nothing([m[0], m[1], m[2]], [k[0], k[1], k[2]], inside_only)
            };
            // (A triangle by its vertices' map entries; the shadings made once when the
            // same for all.)
            let shadings = batch_shadings(ds);
            let mut draw = |ids: [u32; 3], provoking: u32, edges, stipple: &mut f32| {
                let t = [v.at(ids[0]), v.at(ids[1]), v.at(ids[2])];
                if t[0].clip_mask & t[1].clip_mask & t[2].clip_mask != 0 {
                    // Wholly outside one clip plane: as above (a list's triangles were
                    // sifted for the view volume's already, not for the user planes).
                    return;
                }
                if filled && t[0].clip_mask | t[1].clip_mask | t[2].clip_mask == 0 {
                    // A filled triangle inside the clip volume goes straight to the
                    // rasterizer (draw_polygon would pass it on unchanged), placed
                    // before its shadings are made: one that can write no pixel of this
                    // target (most of a fine mesh's, and those of other threads' rows)
                    // is dropped first.
                    let f = ids.map(|id| v.snapped(id));
                    if f.contains(&transform::NOT_SNAPPED) {
                        // A position that cannot be rasterized: no pixel.
                        return;
                    }
                    // Then its coverage: one that covers no pixel centre (most of a
                    // fine mesh's) or is culled is dropped before its shadings are made.
                    let placed = raster::triangle::Placed::from_fixed(target, f);
                    if let Some(covered) = placed
                        .as_ref()
                        .and_then(|p| raster::triangle::Covered::new(p, &ds.faces))
                    {
                        let offset = ds.offset[2].as_ref();
                        let provoking = || &v.at(provoking).win;
                        with_shadings_of(ds, shadings.as_ref(), provoking, |sh| {
                            let t = raster::triangle::PlacedTriangle {
                                v: [&t[0].win, &t[1].win, &t[2].win],
                                covered: &covered,
                                shading: sh,
                                offset,
                            };
                            raster::triangle::draw_placed(target, &t)
                        });
                    }
                    return;
                }
                with_shadings(ds, &v.at(provoking).win, |sh| {
                    draw_polygon(ds, target, t, edges, sh, stipple)
                });
            };
            if mode == PrimitiveMode::Triangles {
                // (for_each_triangle's order, with the stipple reset at every triangle.)
                let (map, masks) = (v.map(), v.masks());
                debug_assert_eq!(map.len(), masks.len());
                let triangles = map.chunks_exact(3).zip(masks.chunks_exact(3));
                for (m, k) in triangles {
                    if !dropped(m, k) {
                        stipple = 0.0;
                        draw([m[0], m[1], m[2]], m[2], assembly::ALL_EDGES, &mut stipple);
                    }
                }
                return;
            }
            let mut index = 0usize;
            assembly::for_each_triangle(mode, v.len(), path, ds.flat, |tri, provoking, edges| {
                let reset = match mode {
                    PrimitiveMode::Quads | PrimitiveMode::QuadStrip => index.is_multiple_of(2),
                    PrimitiveMode::Polygon => index == 0,
                    _ => true,
                };
                index += 1;
                if reset {
                    stipple = 0.0;
                }
                let map = v.map();
                let ids = [map[tri[0]], map[tri[1]], map[tri[2]]];
                draw(ids, map[provoking], edges, &mut stipple);
            });
        }
    }
}

/// Whether a triangle draws nothing, known from its vertices' map entries `m` and clip
/// masks `k` alone: wholly outside one plane of the clip volume (draw_polygon would draw
/// nothing); or, with `inside_only` (filled, and no user plane: the masks then hold the
/// view volume's planes alone), inside the volume with a vertex twice (a repeated vertex
/// is shaded once: equal map entries), so of zero area.
#[inline(always)]
fn draws_nothing(m: [u32; 3], k: [u16; 3], inside_only: bool) -> bool {
    k[0] & k[1] & k[2] != 0
        || (inside_only
            && k[0] | k[1] | k[2] == 0
            && (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]))
}

/// Clips a triangle if needed, then draws the resulting convex polygon as a fan.
fn draw_polygon(
    ds: &DrawState,
    target: &mut fragment::Target,
    tri: [&ShadedVertex; 3],
    edges: assembly::EdgeFlags,
    shading: [&Shading; 2],
    stipple: &mut f32,
) {
    let or = tri[0].clip_mask | tri[1].clip_mask | tri[2].clip_mask;
    if or == 0 {
        let w = [&tri[0].win, &tri[1].win, &tri[2].win];
        draw_fan_triangle(ds, target, w, edges, shading, stipple);
        return;
    }
    // (A triangle wholly outside one plane never gets here: draw_shaded drops it.)
    let mut polygon = clip::ClipPolygon::default();
    if !clip::clip_triangle(tri, or, &ds.viewport, ds.attrs, edges, &mut polygon) {
        return;
    }
    // The clipper emits a fan whose last vertex is the polygon's first (Mesa emit_poly
    // with last-vertex provoking); flat colour comes from the original provoking vertex.
    // Each fan triangle keeps the polygon edges it holds: p[i-1]→p[i] always, p[i]→p[0]
    // for the last triangle, p[0]→p[i-1] (that is p[0]→p[1]) for the first.
    let (p, e) = (polygon.vertices(), polygon.edges());
    let n = p.len();
    for i in 2..n {
        let flags = e[i - 1] as u8
            | if i == n - 1 { (e[i] as u8) << 1 } else { 0 }
            | if i == 2 { (e[0] as u8) << 2 } else { 0 };
        draw_fan_triangle(
            ds,
            target,
            [&p[i - 1], &p[i], &p[0]],
            flags,
            shading,
            stipple,
        );
    }
}

/// The facing of a triangle from its float window positions, as Mesa's draw pipeline
/// decides it for polygon modes and offset (`draw_pipe_cull.c`): counter-clockwise in GL
/// window coordinates is a negative determinant in storage (y-down) coordinates.
fn float_det(v: [&WinVertex; 3]) -> f32 {
    let (ex, ey) = (v[0].x - v[2].x, v[0].y - v[2].y);
    let (fx, fy) = (v[1].x - v[2].x, v[1].y - v[2].y);
    ex * fy - ey * fx
}

/// The polygon offset of a triangle of an unfilled polygon (GL 1.5 §3.5.5): factor × the
/// largest depth slope plus units, computed from its window positions in float as Mesa's
/// draw module does (`draw_pipe_offset.c`), which then adds it to each vertex's z.
fn depth_offset(offset: Option<PolygonOffset>, v: [&WinVertex; 3]) -> f32 {
    let Some(o) = offset else { return 0.0 };
    let (ex, ey, ez) = (v[0].x - v[2].x, v[0].y - v[2].y, v[0].z - v[2].z);
    let (fx, fy, fz) = (v[1].x - v[2].x, v[1].y - v[2].y, v[1].z - v[2].z);
    let det = ex * fy - ey * fx;
    // Following Mesa: a zero determinant is not special-cased, so a degenerate triangle
    // gets an infinite or NaN slope, and its offset pushes it to a depth-range limit (or
    // makes its depth NaN, which the depth test then takes as 0).
    let inv_det = 1.0 / det;
    let a = ey * fz - ez * fy;
    let b = ez * fx - ex * fz;
    let dzdx = (a * inv_det).abs();
    let dzdy = (b * inv_det).abs();
    // Mesa's MAX2: a NaN slope wins whichever side it is on.
    let max = if dzdx > dzdy { dzdx } else { dzdy };
    o.units + max * o.factor
}

/// Draws one triangle after clipping: filled, or as its flagged edges or vertices.
#[inline]
fn draw_fan_triangle(
    ds: &DrawState,
    target: &mut fragment::Target,
    v: [&WinVertex; 3],
    edges: assembly::EdgeFlags,
    shading: [&Shading; 2],
    stipple: &mut f32,
) {
    if ds.polygon_mode == [PolygonMode::Fill; 2] {
        let offset = ds.offset[2].as_ref();
        raster::triangle::draw_triangle(target, v, &ds.faces, shading, offset);
        return;
    }
    // The draw module's stages, in its order: cull, then offset, then unfilled.
    let det = float_det(v);
    let (front, mut visible) = ds.faces.classify(det < 0.0);
    if det == 0.0 {
        // Mesa's cull stage takes a zero-area triangle as back-facing whatever the
        // front-face winding (`draw_pipe_cull.c`), while the unfilled stage below picks
        // its mode as for a clockwise one.
        visible = !matches!(
            ds.faces.cull,
            Some(CullFaceMode::Back | CullFaceMode::FrontAndBack)
        );
    }
    if !visible {
        return;
    }
    let side = if front { 0 } else { 1 };
    let mode = ds.polygon_mode[side];
    // The two-sided colour is chosen by the draw module's twoside stage, which takes a
    // zero determinant as front-facing while culling and the polygon mode take it as
    // back-facing (`draw_pipe_twoside.c`, `draw_pipe_cull.c`): a degenerate triangle is
    // drawn in the back face's mode with the front colours.
    let back_colors = if ds.faces.front_ccw {
        det > 0.0
    } else {
        det < 0.0
    };
    let sh = shading[if back_colors { 1 } else { 0 }];
    let offset_index = match mode {
        PolygonMode::Point => 0,
        PolygonMode::Line => 1,
        PolygonMode::Fill => 2,
    };
    let zoffset = depth_offset(ds.offset[offset_index], v);
    // As Mesa's CLAMP macro, NaN stays NaN (f32::clamp lets it through too).
    let clamp = |z: f32| z.clamp(0.0, 1.0);
    let moved = v.map(|w| WinVertex {
        z: clamp(w.z + zoffset),
        ..*w
    });
    let v = [&moved[0], &moved[1], &moved[2]];
    match mode {
        PolygonMode::Fill => {
            // Culling was decided above; the fill rasterizer must not undo the choice of
            // face, so it gets this face's shading for both facings.
            let faces = Faces {
                cull: None,
                ..ds.faces
            };
            raster::triangle::draw_triangle(target, v, &faces, [sh, sh], None);
        }
        PolygonMode::Line => {
            // Mesa's unfilled stage draws the edges in the order v2→v0, v0→v1, v1→v2
            // (`draw_pipe_unfilled.c`); where they overlap, the last one drawn wins.
            // The stipple counter runs on from edge to edge.
            for k in [2, 0, 1] {
                if edges & (1 << k) != 0 {
                    let (a, b) = (v[k], v[(k + 1) % 3]);
                    stippled_line(ds, target, a, b, sh, stipple);
                }
            }
        }
        PolygonMode::Point => {
            for (k, w) in v.iter().enumerate() {
                if edges & (1 << k) != 0 {
                    raster::point::draw_point(target, w, ds.point_size, sh);
                }
            }
        }
    }
}

fn draw_line(
    ds: &DrawState,
    target: &mut fragment::Target,
    a: &ShadedVertex,
    b: &ShadedVertex,
    shading: &Shading,
    counter: &mut f32,
) {
    if a.clip_mask | b.clip_mask == 0 {
        stippled_line(ds, target, &a.win, &b.win, shading, counter);
        return;
    }
    if a.clip_mask & b.clip_mask != 0 {
        return;
    }
    if let Some((wa, wb)) = clip::clip_line(a, b, &ds.viewport, ds.attrs) {
        stippled_line(ds, target, &wa, &wb, shading, counter);
    }
}

/// Draws a line in window coordinates, cut into the dashes of the line stipple when it is
/// enabled, as Mesa's draw module cuts it (`draw_pipe_stipple.c`): one pattern bit per
/// pixel along the major axis, starting at `counter`, each dash a line of its own between
/// points interpolated linearly in window space.
fn stippled_line(
    ds: &DrawState,
    target: &mut fragment::Target,
    a: &WinVertex,
    b: &WinVertex,
    shading: &Shading,
    counter: &mut f32,
) {
    let Some((pattern, factor)) = ds.stipple else {
        raster::line::draw_line(target, a, b, ds.line_width, shading);
        return;
    };
    let dx = if a.x > b.x { a.x - b.x } else { b.x - a.x };
    let dy = if a.y > b.y { a.y - b.y } else { b.y - a.y };
    let length = if dx > dy { dx } else { dy };
    let at = |t: f32| -> WinVertex {
        let lerp = |p: f32, q: f32| p + t * (q - p);
        let mut v = WinVertex {
            x: lerp(a.x, b.x),
            y: lerp(a.y, b.y),
            z: lerp(a.z, b.z),
            inv_w: lerp(a.inv_w, b.inv_w),
            attr: a.attr,
        };
        for k in 0..ds.attrs.min(MAX_ATTRS) {
            v.attr[k] = lerp(a.attr[k], b.attr[k]);
        }
        v
    };
    let mut segment = |t0: f32, t1: f32| {
        let p = if t0 > 0.0 { at(t0) } else { *a };
        let q = if t1 < 1.0 { at(t1) } else { *b };
        raster::line::draw_line(target, &p, &q, ds.line_width, shading);
    };
    let base = *counter as i32;
    let on = |i: i32| pattern & (1 << ((base.wrapping_add(i) / factor) & 0xf)) != 0;
    let (mut start, mut state) = (0.0f32, false);
    // The window bounds the length of a drawn line; the cap only guards the loop.
    let mut i = 0i32;
    while (i as f32) < length && i < 1 << 20 {
        let result = on(i);
        if result != state {
            if state {
                if start != i as f32 {
                    segment(start / length, i as f32 / length);
                }
            } else {
                start = i as f32;
            }
            state = result;
        }
        i += 1;
    }
    if state && start < length {
        segment(start / length, 1.0);
    }
    *counter += length;
}

/// The pixels a batch may touch: the framebuffer, cut by the scissor box when enabled.
pub fn clip_rect(state: &State, fb: &Framebuffer) -> PixelRect {
    let bounds = fb.bounds();
    if !state.color.scissor_test {
        return bounds;
    }
    let [x, y, w, h] = state.color.scissor;
    // The scissor box is in GL window coordinates (y up); storage rows run top down.
    let x0 = x.max(0);
    let x1 = (x as i64 + w.max(0) as i64).min(fb.width() as i64) as i32;
    let gy0 = y.max(0);
    // Clamped below at 0 too: `fb.height() - gy1` overflows for y near i32::MIN.
    let gy1 = (y as i64 + h.max(0) as i64).clamp(0, fb.height() as i64) as i32;
    PixelRect {
        x0,
        x1,
        y0: fb.height() - gy1,
        y1: fb.height() - gy0,
    }
    .intersect(&bounds)
}

#[cfg(test)]
mod tests {
    use super::{FORCE_LAYOUT, Layout, fma, grow_zeroed, round_even};

    #[test]
    fn grow_zeroed_keeps_the_entries_and_zeroes_the_new_ones() {
        let mut v: Vec<[i32; 2]> = Vec::new();
        grow_zeroed(&mut v, 3);
        assert_eq!(v, [[0, 0]; 3]);
        v[1] = [4, 5];
        grow_zeroed(&mut v, 100_000);
        assert_eq!(v.len(), 100_000);
        assert_eq!(v[..3], [[0, 0], [4, 5], [0, 0]]);
        assert!(v[3..].iter().all(|&e| e == [0, 0]));
        // It never shrinks, and grows to at least twice its length.
        grow_zeroed(&mut v, 2);
        assert_eq!(v.len(), 100_000);
        grow_zeroed(&mut v, 100_001);
        assert_eq!(v.len(), 200_000);
    }

    /// `run_claimed` does every item once, whatever the number of threads and items;
    /// and with a pool, items that take a while are spread over its threads too (the
    /// calling thread does not take them all: tried up to 20 times, since the tests
    /// running beside this one share the pool, and may keep its threads busy).
    #[test]
    fn run_claimed_does_each_item_once() {
        use std::sync::Mutex;
        let run = |threads: usize, count: usize, pause: u64| {
            let done: Vec<Mutex<Vec<std::thread::ThreadId>>> =
                (0..count).map(|_| Mutex::default()).collect();
            super::run_claimed(0..count, &mut vec![(); threads], |_, i, item| {
                assert_eq!(i, *item, "item {i} given as {item}");
                std::thread::sleep(std::time::Duration::from_millis(pause));
                done[i].lock().unwrap().push(std::thread::current().id());
            });
            let runs: Vec<Vec<_>> = done.into_iter().map(|m| m.into_inner().unwrap()).collect();
            assert!(
                runs.iter().all(|r| r.len() == 1),
                "{threads} threads, {count} items"
            );
            runs.iter().map(|r| r[0]).collect::<Vec<_>>()
        };
        for threads in 1..4 {
            for count in [0, 1, 2, 7, 100] {
                run(threads, count, 0);
            }
        }
        if super::drawing_pool().is_some() {
            let me = std::thread::current().id();
            let spread = (0..20).any(|_| run(2, 7, 3).iter().any(|&t| t != me));
            assert!(spread, "every item on the calling thread, 20 times");
        }
    }

    /// The same random batches drawn in each layout must leave the same colour, depth and
    /// stencil: random depth functions and masks, stencil, blending, colour masks,
    /// polygon and line stipple, the alpha test, scissor boxes, polygon modes and offset,
    /// flat and smooth shading; triangles, quads, strips, lines and points, large and
    /// small, some crossing the clip volume.
    #[test]
    fn every_layout_draws_the_same_pixels() {
        use crate::consts::*;
        use crate::context::{Context, ContextConfig};
        // (300 rows: five bands of `INTERLEAVED_ROWS`, so that bands past the threads'
        // count are drawn too.)
        let (w, h) = (150, 300);
        let draw = |seed: u64| {
            let mut r = super::TestRng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
            let config = ContextConfig {
                depth_bits: 24,
                stencil_bits: 8,
                accum_bits: 0,
            };
            let mut c = Context::new(config);
            c.bind_framebuffer(w, h).unwrap();
            c.matrix_mode(GL_PROJECTION);
            c.frustum(-1.0, 1.0, -0.8, 0.8, 1.0, 10.0);
            c.matrix_mode(GL_MODELVIEW);
            c.clear_color(0.1, 0.2, 0.3, 0.4);
            c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            for _ in 0..12 {
                let depth = [GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL];
                c.set_enabled(GL_DEPTH_TEST, r.below(4) != 0);
                c.depth_func(r.pick(&depth));
                c.depth_mask(r.below(3) != 0);
                c.set_enabled(GL_STENCIL_TEST, r.below(3) == 0);
                c.stencil_func(r.pick(&[GL_ALWAYS, GL_EQUAL, GL_GREATER]), 1, 0xff);
                c.stencil_op(GL_KEEP, GL_INCR, r.pick(&[GL_REPLACE, GL_INVERT, GL_INCR]));
                c.set_enabled(GL_BLEND, r.below(3) == 0);
                c.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
                let m = r.below(16);
                let mask = [m & 1 != 0, m & 2 != 0, m & 4 != 0, m & 8 != 0];
                c.color_mask(mask[0] || m > 11, mask[1], mask[2] || m > 11, mask[3]);
                c.set_enabled(GL_POLYGON_STIPPLE, r.below(4) == 0);
                let stipple: Vec<u8> = (0..128).map(|_| r.next() as u8).collect();
                c.polygon_stipple(&stipple);
                c.set_enabled(GL_LINE_STIPPLE, r.below(4) == 0);
                c.line_stipple(1 + r.below(3) as i32, r.next() as u16);
                c.set_enabled(GL_ALPHA_TEST, r.below(4) == 0);
                c.alpha_func(GL_GREATER, 0.4);
                c.set_enabled(GL_SCISSOR_TEST, r.below(3) == 0);
                // (Rows scaled to the height, as drawn at 110 rows.)
                let tall = |v: i32| v * h / 110;
                let (sx, sy) = (r.below(100) as i32 - 20, tall(r.below(80) as i32 - 20));
                c.scissor(
                    sx,
                    sy,
                    30 + r.below(120) as i32,
                    tall(20 + r.below(100) as i32),
                );
                c.polygon_mode(GL_FRONT_AND_BACK, r.pick(&[GL_FILL, GL_FILL, GL_LINE]));
                c.set_enabled(GL_POLYGON_OFFSET_FILL, r.below(4) == 0);
                c.polygon_offset(1.0, 2.0);
                c.shade_model(r.pick(&[GL_SMOOTH, GL_FLAT]));
                let mode = r.pick(&[
                    GL_TRIANGLES,
                    GL_QUADS,
                    GL_QUAD_STRIP,
                    GL_TRIANGLE_STRIP,
                    GL_TRIANGLE_FAN,
                    GL_POLYGON,
                    GL_LINES,
                    GL_POINTS,
                ]);
                // Large primitives, smaller ones, and ones of about a pixel (the sift
                // places boxes of up to 2 x 2 pixels in lanes).
                let (scale, n) = match r.below(3) {
                    0 => (4.0, 12),
                    1 => (0.3, 300),
                    _ => (0.01, 900),
                };
                c.begin(mode);
                for _ in 0..n {
                    c.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0));
                    let x = r.f(-scale, scale);
                    let y = r.f(-scale, scale);
                    c.vertex(x, y, r.f(-6.0, -0.5), 1.0);
                }
                c.end();
                c.finish();
            }
            let fb = c.framebuffer();
            let stencil: Vec<Option<u8>> =
                (0..w * h).map(|i| fb.stencil_at(i % w, i / w)).collect();
            (fb.color().to_vec(), fb.depth().to_vec(), stencil)
        };
        for seed in 0..24 {
            let mut images = Vec::new();
            for (layout, sift) in [
                (Layout::Whole, false),
                (Layout::Interleaved, false),
                (Layout::Bands, false),
                (Layout::Interleaved, true),
            ] {
                FORCE_LAYOUT.with(|f| f.set(Some(layout)));
                super::sift::FORCE.with(|f| f.set(Some(sift)));
                images.push(draw(seed));
            }
            FORCE_LAYOUT.with(|f| f.set(None));
            super::sift::FORCE.with(|f| f.set(None));
            let drawn = images[0].0.iter().filter(|p| **p != images[0].0[0]).count();
            assert!(drawn > 100, "seed {seed}: only {drawn} pixels drawn");
            assert!(
                images[0] == images[1],
                "seed {seed}: interleaved bands differ"
            );
            assert!(images[0] == images[2], "seed {seed}: band by band differs");
            assert!(images[0] == images[3], "seed {seed}: the sift differs");
        }
    }

    /// What a shaded vertex holds that its state does not read may be anything: the
    /// attribute slots from `DrawState::attrs` on (which the lit groups' shading leaves
    /// as an earlier batch wrote them, `LitGroup::write`), and the user-plane distances
    /// with no plane enabled (which no shading writes then, `finish_position`). Drawn
    /// after every value of the shaded buffer was made 0.73 (and every distance -0.73:
    /// outside), the pixels are those drawn with a fresh buffer, in 32 states that take
    /// each of these both ways: lighting, two-sided lighting, the separate specular
    /// colour, fog, glColorMaterial, a user clip plane (in every other batch); each
    /// shade model (smooth, flat, Phong) and polygon mode (filled, lines, points); with
    /// triangles, strips, lines and points, some of them crossing the view volume. (The
    /// buffers of runs shaded while a batch is recorded, `early::ShadedRun`, are reused
    /// the same way; they are not filled here.)
    #[test]
    fn values_a_state_does_not_read_may_hold_anything() {
        use crate::consts::*;
        use crate::context::{Context, ContextConfig};
        let draw = |state: u32, poison: bool| {
            let on = |bit: u32| state & bit != 0;
            let mut c = Context::new(ContextConfig::default());
            c.bind_framebuffer(64, 48).unwrap();
            if poison {
                // (Not NaN, nor 0: a NaN colour is drawn as 0, as a fresh buffer's.)
                c.scratch_mut().fill_shaded_with(4096, 0.73);
            }
            c.matrix_mode(GL_PROJECTION);
            c.frustum(-1.0, 1.0, -0.75, 0.75, 1.0, 10.0);
            c.matrix_mode(GL_MODELVIEW);
            c.set_enabled(GL_DEPTH_TEST, true);
            c.set_enabled(GL_LIGHTING, on(1));
            c.set_enabled(GL_LIGHT0, true);
            c.light(GL_LIGHT0, GL_POSITION, &[0.3, 0.5, 1.0, 0.0]);
            c.light(GL_LIGHT0, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0]);
            c.material(GL_FRONT_AND_BACK, GL_SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
            c.material_scalar(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
            c.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[f32::from(u8::from(on(2)))]);
            let control = if on(4) {
                GL_SEPARATE_SPECULAR_COLOR
            } else {
                GL_SINGLE_COLOR
            };
            c.light_model(GL_LIGHT_MODEL_COLOR_CONTROL, &[control as f32]);
            c.material(GL_BACK, GL_DIFFUSE, &[0.2, 0.9, 0.3, 1.0]);
            c.set_enabled(GL_FOG, on(8));
            c.fog(GL_FOG_MODE, &[GL_LINEAR as f32]);
            c.fog(GL_FOG_END, &[8.0]);
            c.set_enabled(GL_COLOR_MATERIAL, on(16));
            let shade = [GL_SMOOTH, GL_FLAT, GL_PHONG_WIN][state as usize % 3];
            c.shade_model(shade);
            let mode = [GL_FILL, GL_LINE, GL_POINT][state as usize / 3 % 3];
            c.polygon_mode(GL_FRONT_AND_BACK, mode);
            c.clip_plane(GL_CLIP_PLANE0, [0.3, 1.0, 0.0, 1.0]);
            c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            let mut r = super::TestRng(0x5EED_0FAA + u64::from(state));
            let modes = [GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_LINES, GL_POINTS];
            for (batch, primitive) in modes.into_iter().enumerate() {
                c.set_enabled(GL_CLIP_PLANE0, batch % 2 == 1);
                c.begin(primitive);
                for _ in 0..300 {
                    c.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
                    c.normal(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0));
                    // Some vertices beside or behind the view volume: clipped triangles.
                    c.vertex(r.f(-5.0, 5.0), r.f(-4.0, 4.0), r.f(-8.0, -0.2), 1.0);
                }
                c.end();
                c.finish();
            }
            let fb = c.framebuffer();
            (fb.color().to_vec(), fb.depth().to_vec())
        };
        for state in 0..32 {
            let fresh = draw(state, false);
            let drawn = fresh.0.iter().filter(|p| p[..3] != [0, 0, 0]).count();
            assert!(drawn > 100, "state {state}: only {drawn} pixels drawn");
            assert!(
                fresh == draw(state, true),
                "state {state}: the pixels differ"
            );
        }
    }

    /// The triangles `draw_shaded` drops from the map and the masks alone are those that
    /// draw nothing: wholly outside one plane, or filled with a vertex twice; the same
    /// vertex twice still draws its edges in GL_LINE mode, and a triangle with a vertex
    /// outside still draws its part inside.
    #[test]
    fn triangles_dropped_unseen_are_those_that_draw_nothing() {
        use crate::consts::*;
        use crate::context::{Context, ContextConfig};
        let drawn = |mode: u32, tri: [[f32; 2]; 3]| {
            let mut c = Context::new(ContextConfig::default());
            c.bind_framebuffer(32, 32).unwrap();
            c.clear(GL_COLOR_BUFFER_BIT);
            c.polygon_mode(GL_FRONT_AND_BACK, mode);
            c.begin(GL_TRIANGLES);
            // The degenerate triangle first and last, so that the batch repeats it.
            for [x, y] in tri
                .iter()
                .chain(&[[0.9, 0.9], [0.8, 0.9], [0.9, 0.8]])
                .chain(&tri)
            {
                c.vertex(*x, *y, 0.0, 1.0);
            }
            c.end();
            c.finish();
            let fb = c.framebuffer().color();
            // (Storage row 0 is the top: the small triangle at the top right, in rows
            // 3 to 6, always draws and is not counted.)
            (8 * 32..32 * 32).filter(|&i| fb[i] != [0, 0, 0, 0]).count()
        };
        let twice = [[-0.5, -0.5], [0.5, -0.5], [-0.5, -0.5]];
        assert_eq!(drawn(GL_FILL, twice), 0);
        assert!(drawn(GL_LINE, twice) > 10);
        let crossing = [[0.0, -0.5], [3.0, -0.5], [0.0, -0.2]];
        assert!(drawn(GL_FILL, crossing) > 10);
        let outside = [[2.0, -0.5], [3.0, -0.5], [2.0, -0.2]];
        assert_eq!(drawn(GL_FILL, outside), 0);
        assert_eq!(drawn(GL_LINE, outside), 0);
    }

    #[test]
    fn round_even_equals_round_ties_even() {
        let same = |x: f32| {
            let (a, b) = (round_even(x), x.round_ties_even());
            // Equal as numbers (the sign of a zero may differ), or both NaN.
            a == b || (a.is_nan() && b.is_nan())
        };
        // Every tie and its neighbours from -2^13 to 2^13, in quarter steps.
        for k in -32768..=32768 {
            let x = k as f32 * 0.25;
            for y in [
                x,
                f32::from_bits(x.to_bits() + 1),
                f32::from_bits(x.to_bits().max(1) - 1),
            ] {
                assert!(same(y), "{y}");
            }
        }
        // Around 2^22, 2^23 and 2^24, and the specials.
        for base in [4_194_304.0f32, 8_388_608.0, 16_777_216.0] {
            for d in -64..64 {
                let x = base + d as f32 * 0.5;
                assert!(same(x) && same(-x), "{x}");
            }
        }
        for x in [
            0.0,
            -0.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            f32::MIN,
        ] {
            assert!(same(x), "{x}");
        }
        // Random bit patterns.
        let mut r = super::TestRng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..1_000_000 {
            let x = f32::from_bits(r.next() as u32);
            assert!(same(x), "{x:e}");
        }
    }

    #[test]
    fn fma_equals_the_fused_operation() {
        let mut rng = super::TestRng(0x1234_5678_9abc_def0);
        let mut next = || rng.next();
        let mut checked = 0;
        for i in 0..2_000_000 {
            let r = next();
            // Values of the kinds the pipeline uses: plane slopes and offsets, pixel
            // coordinates, and random bit patterns of moderate exponent.
            let a =
                f32::from_bits(((r as u32) & 0x807f_ffff) | (((r >> 32) as u32 % 40 + 107) << 23));
            let b = if i % 2 == 0 {
                (r >> 40) as u16 as f32
            } else {
                f32::from_bits(
                    ((r >> 16) as u32 & 0x807f_ffff) | (((r >> 50) as u32 % 40 + 107) << 23),
                )
            };
            let c =
                f32::from_bits((next() as u32 & 0x807f_ffff) | ((next() as u32 % 40 + 107) << 23));
            assert_eq!(
                fma(a, b, c).to_bits(),
                a.mul_add(b, c).to_bits(),
                "{a:e} {b:e} {c:e}"
            );
            checked += 1;
        }
        // Ties of the f64 sum, where a plain double evaluation rounds twice: 1.5 × b is
        // exactly 1 + 2^-22 + 2^-24, half-way between two floats, and c = ±2^-60 is lost
        // in the f64 sum but decides the correct result.
        let b = 5592407.0 * 2f32.powi(-23);
        let up = 1.0 + 3.0 * 2f32.powi(-23);
        let down = 1.0 + 2f32.powi(-22);
        assert_eq!(fma(1.5, b, 2f32.powi(-60)), up);
        assert_eq!(fma(1.5, b, -(2f32.powi(-60))), down);
        assert_eq!(1.5f32.mul_add(b, 2f32.powi(-60)), up);
        assert_eq!(
            (1.5 * b as f64 + 2f64.powi(-60)) as f32,
            down,
            "the naive form fails here"
        );
        assert!(checked > 0);
    }
}
