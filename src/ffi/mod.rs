//! The C ABI: GL and OSMesa entry points, the current context, and the panic boundary.
//!
//! This module is the only place with `unsafe`. Each export has the same shape: read the
//! C arguments into Rust values (pointers through the helpers below), find the current
//! context, call one core method. With no current context every GL call is a silent
//! no-op, as the GL leaves it undefined and Mesa does nothing.
//!
//! The current context is a thread-local pointer to a context owned by the OSMesa layer.
//! A context is current on at most one thread at a time (OSMesaMakeCurrent refuses a
//! context current elsewhere), so the `&mut` handed to the core is never shared. The core
//! never calls back into C while it holds that borrow.

pub mod eval;
pub mod gl;
pub mod glu;
pub mod glut;
pub mod osmesa;
pub mod procs;

use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::context::Context;

pub use osmesa::osmesa_context;

thread_local! {
    static CURRENT: Cell<*mut osmesa_context> = const { Cell::new(std::ptr::null_mut()) };
}

static PANICS: AtomicUsize = AtomicUsize::new(0);

/// How many panics the C boundary has caught in this process (tests require 0).
pub fn caught_panics() -> usize {
    PANICS.load(Ordering::Relaxed)
}

fn report_panic(what: &str) {
    if PANICS.fetch_add(1, Ordering::Relaxed) == 0 {
        eprintln!("litgl: internal error (panic) in {what}; the call was abandoned");
    }
}

/// Runs `f` and stops any panic from unwinding into C, returning `R::default()` instead.
pub(crate) fn boundary<R: Default>(what: &str, f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(_) => {
            report_panic(what);
            R::default()
        }
    }
}

/// Lets the core use what this CPU offers beyond the x86-64 baseline: the triangle and
/// line rasterizers compiled for fused multiply-add, and the vertex shading, triangle
/// placement, triangle rasterizer, span kernel and index range compiled for AVX2 (and
/// all but the last for AVX-512 too), where the CPU has them (the pixels are the same;
/// LITGL_NO_FMA=1 and LITGL_NO_AVX2=1 keep the portable ones, LITGL_NO_AVX512=1 the AVX2
/// ones, for comparing them). Once per process.
pub(crate) fn use_cpu_features() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        #[cfg(target_arch = "x86_64")]
        install_kernels(Cpu::detect(true));
    });
}

/// What the kernels are compiled for, as this CPU has it: fused multiply-add; AVX2 with
/// FMA (every AVX2 kernel needs both); AVX-512 F and VL besides (the AVX-512 copies).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Cpu {
    fma: bool,
    avx2: bool,
    avx512: bool,
}

#[cfg(target_arch = "x86_64")]
impl Cpu {
    /// The CPU's features; with `env`, less what LITGL_NO_FMA, LITGL_NO_AVX2 and
    /// LITGL_NO_AVX512 turn off (LITGL_NO_AVX2 the AVX-512 copies too).
    fn detect(env: bool) -> Cpu {
        let off = |name: &str| env && std::env::var_os(name).is_some();
        let fma = std::is_x86_feature_detected!("fma");
        let avx2 = fma && std::is_x86_feature_detected!("avx2") && !off("LITGL_NO_AVX2");
        let avx512 = avx2
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512vl")
            && !off("LITGL_NO_AVX512");
        Cpu {
            fma: fma && !off("LITGL_NO_FMA"),
            avx2,
            avx512,
        }
    }
}

/// Installs the kernels `cpu` allows (the first installation of each stays).
#[cfg(target_arch = "x86_64")]
fn install_kernels(cpu: Cpu) {
    use crate::pipeline::raster::{line, triangle};
    use crate::pipeline::transform;
    if cpu.fma {
        // The rasterizer: with AVX2 (and AVX-512) the copy that calls the span kernel
        // itself, else the FMA one with the portable spans.
        if cpu.avx512 {
            // SAFETY: the CPU has FMA, AVX2, AVX-512F and AVX-512VL, the features
            // `draw_placed_avx512` is compiled for.
            triangle::install_native_fma(|tg, t| unsafe { triangle::draw_placed_avx512(tg, t) });
        } else if cpu.avx2 {
            // SAFETY: the CPU has FMA and AVX2, those of `draw_placed_avx2`.
            triangle::install_native_fma(|tg, t| unsafe { triangle::draw_placed_avx2(tg, t) });
        } else {
            // SAFETY: the CPU has FMA, the one feature `draw_placed_native` is compiled
            // for.
            triangle::install_native_fma(|tg, t| unsafe { triangle::draw_placed_native(tg, t) });
        }
        line::install_native_fma(|target, a, b, width, shading| {
            // SAFETY: as above, for `draw_line_native`.
            unsafe { line::draw_line_native(target, a, b, width, shading) }
        });
    }
    if std::env::var_os("LITGL_NO_PREFETCH").is_none() {
        crate::pipeline::install_prefetch(|lines| {
            for p in lines {
                // SAFETY: SSE is part of x86-64; a prefetch reads nothing and cannot
                // fault, whatever the address.
                unsafe {
                    std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.cast())
                }
            }
        });
    }
    if cpu.avx2 {
        // (AVX-512 adds vector registers to the AVX2 kernels: the same operations, the
        // same pixels.)
        if let Some((_, place)) = place_kernel_list(cpu).pop() {
            triangle::install_native_place(place);
        }
        if let Some((_, shade)) = shade_kernel_list(cpu).pop() {
            transform::install_native_avx2(shade);
        }
        crate::context::install_native_range(|indices| {
            // SAFETY: the CPU has AVX2, the feature `index_range_avx2` is compiled for.
            unsafe { crate::context::index_range_avx2(indices) }
        });
    }
}

/// The span kernels `cpu` can run, by name, the widest last (for the tests: the AVX2
/// and AVX-512 rasterizers call theirs directly).
#[cfg(all(test, target_arch = "x86_64"))]
fn span_kernel_list(
    cpu: Cpu,
) -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::SmoothPlainFn,
)> {
    use crate::pipeline::raster::triangle::{
        SmoothPlainFn, smooth_plain_avx2, smooth_plain_avx512,
    };
    let mut kernels: Vec<(&str, SmoothPlainFn)> = Vec::new();
    if cpu.avx2 {
        // SAFETY: the CPU has AVX2 and FMA, the features of `smooth_plain_avx2`.
        kernels.push(("avx2", |tg, s, t| unsafe { smooth_plain_avx2(tg, s, t) }));
    }
    if cpu.avx512 {
        // SAFETY: and AVX-512F and VL, those of `smooth_plain_avx512`.
        kernels.push(("avx512", |tg, s, t| unsafe {
            smooth_plain_avx512(tg, s, t)
        }));
    }
    kernels
}

/// The triangle placement kernels `cpu` can run, by name, the widest last.
#[cfg(target_arch = "x86_64")]
fn place_kernel_list(
    cpu: Cpu,
) -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::PlaceLanesFn,
)> {
    use crate::pipeline::raster::triangle::{PlaceLanesFn, place_lanes_avx512, place_lanes_native};
    let mut kernels: Vec<(&str, PlaceLanesFn)> = Vec::new();
    if cpu.avx2 {
        // SAFETY: the CPU has AVX2, the feature of `place_lanes_native`.
        kernels.push(("avx2", |c, p| unsafe { place_lanes_native(c, p) }));
    }
    if cpu.avx512 {
        // SAFETY: and AVX-512F and VL, those of `place_lanes_avx512`.
        kernels.push(("avx512", |c, p| unsafe { place_lanes_avx512(c, p) }));
    }
    kernels
}

/// The copies of the vertex stage `cpu` can run, by name, the widest last.
#[cfg(target_arch = "x86_64")]
fn shade_kernel_list(cpu: Cpu) -> Vec<(&'static str, crate::pipeline::transform::ShadeRunFn)> {
    use crate::pipeline::transform::{ShadeRunFn, shade_run_avx512, shade_run_native};
    let mut kernels: Vec<(&str, ShadeRunFn)> = Vec::new();
    if cpu.avx2 {
        // SAFETY: the CPU has AVX2 and FMA, the features of `shade_run_native`.
        kernels.push(("avx2", |ds, run, out, map, masks, cache| unsafe {
            shade_run_native(ds, run, out, map, masks, cache)
        }));
    }
    if cpu.avx512 {
        // SAFETY: and AVX-512F and VL, those of `shade_run_avx512`.
        kernels.push(("avx512", |ds, run, out, map, masks, cache| unsafe {
            shade_run_avx512(ds, run, out, map, masks, cache)
        }));
    }
    kernels
}

/// Every span kernel this CPU can run (whatever the environment asks), by name: for the
/// tests that check each against the scalar code.
#[cfg(test)]
pub(crate) fn span_kernels() -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::SmoothPlainFn,
)> {
    #[cfg(target_arch = "x86_64")]
    return span_kernel_list(Cpu::detect(false));
    #[cfg(not(target_arch = "x86_64"))]
    Vec::new()
}

/// Every triangle placement kernel this CPU can run, by name, as `span_kernels`.
#[cfg(test)]
pub(crate) fn place_kernels() -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::PlaceLanesFn,
)> {
    #[cfg(target_arch = "x86_64")]
    return place_kernel_list(Cpu::detect(false));
    #[cfg(not(target_arch = "x86_64"))]
    Vec::new()
}

/// Every copy of the vertex stage this CPU can run, by name, as `span_kernels`.
#[cfg(test)]
pub(crate) fn shade_kernels() -> Vec<(&'static str, crate::pipeline::transform::ShadeRunFn)> {
    #[cfg(target_arch = "x86_64")]
    return shade_kernel_list(Cpu::detect(false));
    #[cfg(not(target_arch = "x86_64"))]
    Vec::new()
}

/// The thread's current context pointer (null if none).
#[inline]
pub(crate) fn current_ptr() -> *mut osmesa_context {
    fast::owned().unwrap_or_else(|| CURRENT.with(|c| c.get()))
}

pub(crate) fn set_current_ptr(p: *mut osmesa_context) {
    CURRENT.with(|c| c.set(p));
    fast::set(p);
}

// SAFETY: a shaded vertex is repr(C) of f32s, two u16s and arrays of f32 (its
// `WinVertex` of f32s), with no padding (asserted beside it): every bit pattern is a
// valid value, all-zero included, and every byte is initialised. The core keeps its
// shaded vertices as 16-byte words through this (`pipeline::transform::ShadedBuffer`).
unsafe impl bytemuck::Zeroable for crate::pipeline::transform::ShadedVertex {}
// SAFETY: as above.
unsafe impl bytemuck::Pod for crate::pipeline::transform::ShadedVertex {}

/// A copy of one thread's current pointer outside thread-local storage.
///
/// A thread-local in a shared library is reached through `__tls_get_addr`, a call that
/// costs about a quarter of a glVertex3f. Programs draw from one thread; the first thread
/// that makes a context current becomes the owner, and its current pointer is also kept
/// in a global that only the owner writes and only the owner reads. A thread knows it is
/// the owner by its thread pointer, which is unique among live threads; when the owner
/// exits, a thread-local destructor retires the slot for good, so a later thread given the
/// same thread pointer takes the thread-local path. Every other thread always does.
mod fast {
    use std::sync::atomic::{AtomicPtr, AtomicUsize, Ordering};

    use super::osmesa_context;

    /// The owner's thread pointer; `NONE` before any thread claimed it, `RETIRED` after
    /// the owner exited (thread pointers are never 0 or 1).
    pub static OWNER: AtomicUsize = AtomicUsize::new(NONE);
    /// The owner's current context, written by the owner only.
    pub static CONTEXT: AtomicPtr<osmesa_context> = AtomicPtr::new(std::ptr::null_mut());
    const NONE: usize = 0;
    const RETIRED: usize = 1;

    /// The calling thread's thread pointer, where it can be read directly.
    #[cfg(all(target_arch = "x86_64", target_os = "linux"))]
    #[inline(always)]
    pub fn thread_pointer() -> Option<usize> {
        let tp: usize;
        // SAFETY: on x86-64 Linux (glibc and musl alike) fs:0 holds the thread control
        // block's pointer to itself, present for every thread from its start (the TLS
        // ABI's variant II, which glibc's own THREAD_SELF reads); the load touches no
        // other memory.
        unsafe {
            std::arch::asm!(
                "mov {}, qword ptr fs:[0]",
                out(reg) tp,
                options(nostack, preserves_flags, readonly, pure)
            );
        }
        Some(tp)
    }

    /// Elsewhere every thread takes the thread-local path.
    #[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
    #[inline(always)]
    pub fn thread_pointer() -> Option<usize> {
        None
    }

    /// Retires the slot when its owner thread exits.
    struct Retire(usize);

    impl Drop for Retire {
        fn drop(&mut self) {
            let _ = OWNER.compare_exchange(self.0, RETIRED, Ordering::Relaxed, Ordering::Relaxed);
        }
    }

    thread_local! {
        static RETIRE: std::cell::Cell<Option<Retire>> = const { std::cell::Cell::new(None) };
    }

    /// The owner's current pointer (null if none), on the owner thread only; None on
    /// any other, which keeps its own in thread-local storage.
    #[inline(always)]
    pub fn owned() -> Option<*mut osmesa_context> {
        let tp = thread_pointer()?;
        (OWNER.load(Ordering::Relaxed) == tp).then(|| CONTEXT.load(Ordering::Relaxed))
    }

    /// Records the calling thread's new current pointer, claiming the slot if it is free.
    pub fn set(p: *mut osmesa_context) {
        let Some(tp) = thread_pointer() else { return };
        let owner = OWNER.load(Ordering::Relaxed);
        if owner == tp {
            CONTEXT.store(p, Ordering::Relaxed);
            return;
        }
        if owner != NONE || p.is_null() {
            return;
        }
        // The destructor that retires the slot is registered before the claim (if
        // thread-locals are already being torn down, no claim is made). Only the owner
        // ever writes CONTEXT, and only after its claim succeeded.
        if RETIRE.try_with(|r| r.set(Some(Retire(tp)))).is_err() {
            return;
        }
        if OWNER
            .compare_exchange(NONE, tp, Ordering::Relaxed, Ordering::Relaxed)
            .is_ok()
        {
            CONTEXT.store(p, Ordering::Relaxed);
            // A child of fork() keeps only the forking thread; should that not be the
            // owner, a thread the child starts later could be given the owner's thread
            // pointer, so the child retires the slot.
            // SAFETY: registers a handler that only touches atomics; the arguments are
            // null or a valid function.
            #[cfg(target_os = "linux")]
            unsafe {
                pthread_atfork(None, None, Some(retire_in_child));
            }
        }
    }

    #[cfg(target_os = "linux")]
    extern "C" fn retire_in_child() {
        if thread_pointer() != Some(OWNER.load(Ordering::Relaxed)) {
            OWNER.store(RETIRED, Ordering::Relaxed);
        }
    }

    #[cfg(target_os = "linux")]
    unsafe extern "C" {
        fn pthread_atfork(
            prepare: Option<extern "C" fn()>,
            parent: Option<extern "C" fn()>,
            child: Option<extern "C" fn()>,
        ) -> i32;
    }
}

/// Runs `f` on the current context inside the panic boundary; without a current context
/// it does nothing and returns `R::default()`.
#[inline]
pub(crate) fn with_current<R: Default>(what: &str, f: impl FnOnce(&mut Context) -> R) -> R {
    let p = current_ptr();
    if p.is_null() {
        return R::default();
    }
    // SAFETY: a non-null current pointer refers to a live context (OSMesaDestroyContext
    // clears it before freeing) that is current on this thread only, and no other borrow
    // of it exists while an entry point runs.
    let ctx = unsafe { &mut (*p).core };
    match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
        Ok(r) => r,
        Err(_) => {
            report_panic(what);
            // SAFETY: as above; the panicking borrow has ended.
            let ctx = unsafe { &mut (*p).core };
            let _ = catch_unwind(AssertUnwindSafe(|| ctx.recover_after_panic()));
            R::default()
        }
    }
}

/// The current context, for an entry point's common case that cannot panic (the
/// general case goes through `with_current`): through the owner's slot (`fast`) only,
/// None without a context or on a thread that does not own the slot, where the general
/// case finds it in thread-local storage. (With that lookup inlined beside it, the
/// common case of glVertex3f made a stack frame on every call, and its general case
/// was a call rather than a jump.)
#[inline(always)]
pub(crate) fn current_core<'a>() -> Option<&'a mut Context> {
    let p = fast::owned()?;
    // SAFETY: as in `with_current`: a non-null current pointer refers to a live context,
    // current on this thread only, and the caller holds the borrow only for the call.
    (!p.is_null()).then(|| unsafe { &mut (*p).core })
}

/// Reads `N` values from a C array, or None for a NULL pointer.
///
/// # Safety
/// `p` is NULL or points to at least `N` readable values (the GL API's contract for the
/// vector forms of its commands).
#[inline]
pub(crate) unsafe fn read_array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller promises N readable values; read_unaligned tolerates any
    // alignment a C caller might pass.
    Some(std::array::from_fn(|i| unsafe {
        p.add(i).read_unaligned()
    }))
}

/// Writes `values` to a C array, doing nothing for a NULL pointer.
///
/// # Safety
/// `p` is NULL or points to room for `values.len()` values.
pub(crate) unsafe fn write_array<T: Copy>(p: *mut T, values: impl IntoIterator<Item = T>) {
    if p.is_null() {
        return;
    }
    for (i, v) in values.into_iter().enumerate() {
        // SAFETY: the caller promises room for every value written.
        unsafe { p.add(i).write_unaligned(v) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consts::*;
    use crate::ffi::gl::*;
    use crate::ffi::osmesa::*;

    /// A panic inside a GL call (forced here: the library has none to trigger) is caught
    /// at the boundary, counted, reported once, and leaves the context usable: the
    /// abandoned primitive is dropped and the next calls draw normally.
    #[test]
    fn a_panic_is_caught_counted_and_leaves_the_context_usable() {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, std::ptr::null_mut());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: the buffer is 4 x 4 RGBA bytes and outlives the context's use of it.
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
        assert_eq!(ok, GL_TRUE);
        let before = caught_panics();
        glBegin(GL_TRIANGLES);
        glVertex2f(-1.0, -1.0);
        let r: u32 = with_current("test", |_| panic!("forced"));
        assert_eq!(r, 0);
        assert_eq!(caught_panics(), before + 1);
        // The abandoned call reads as GL_OUT_OF_MEMORY ("state undefined"); the open
        // primitive was dropped, so glEnd is now an error and drawing works again.
        assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        glClearColor(0.0, 0.0, 1.0, 1.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(buf[..4], [0, 0, 255, 255]);
        let r: u32 = boundary("test", || panic!("forced outside a context"));
        assert_eq!(r, 0);
        assert_eq!(caught_panics(), before + 2);
        OSMesaDestroyContext(ctx);
    }
}
