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
        if std::is_x86_feature_detected!("fma") && std::env::var_os("LITGL_NO_FMA").is_none() {
            use crate::pipeline::raster::triangle::{
                draw_placed_avx2, draw_placed_avx512, draw_placed_native, install_native_fma,
            };
            let avx2 = std::is_x86_feature_detected!("avx2")
                && std::env::var_os("LITGL_NO_AVX2").is_none();
            let avx512 = avx2
                && std::is_x86_feature_detected!("avx512f")
                && std::is_x86_feature_detected!("avx512vl")
                && std::env::var_os("LITGL_NO_AVX512").is_none();
            // With AVX2 (and AVX-512), the rasterizer that calls the span kernel itself.
            if avx512 {
                // SAFETY: the CPU has FMA, AVX2, AVX-512F and AVX-512VL, the features
                // `draw_placed_avx512` is compiled for.
                install_native_fma(|target, t| unsafe { draw_placed_avx512(target, t) });
            } else if avx2 {
                // SAFETY: the CPU has FMA and AVX2, those of `draw_placed_avx2`.
                install_native_fma(|target, t| unsafe { draw_placed_avx2(target, t) });
            } else {
                // SAFETY: installed only once the CPU was found to have FMA, the one
                // feature `draw_placed_native` is compiled for.
                install_native_fma(|target, t| unsafe { draw_placed_native(target, t) });
            }
            crate::pipeline::raster::line::install_native_fma(|target, a, b, width, shading| {
                // SAFETY: as above, for `draw_line_native`.
                unsafe {
                    crate::pipeline::raster::line::draw_line_native(target, a, b, width, shading)
                }
            });
        }
        #[cfg(target_arch = "x86_64")]
        if std::env::var_os("LITGL_NO_PREFETCH").is_none() {
            crate::pipeline::install_prefetch(|lines| {
                for p in lines {
                    // SAFETY: SSE is part of x86-64; a prefetch reads nothing and cannot
                    // fault, whatever the address.
                    unsafe {
                        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(
                            p.cast(),
                        )
                    }
                }
            });
        }
        // AVX-512 (F and VL) adds vector registers to the AVX2 kernels: the same
        // operations, the same pixels (LITGL_NO_AVX512=1 keeps the AVX2 ones).
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512vl")
            && std::env::var_os("LITGL_NO_AVX2").is_none()
            && std::env::var_os("LITGL_NO_AVX512").is_none()
        {
            crate::pipeline::raster::triangle::install_native_place(|clip, p| {
                // SAFETY: installed only once the CPU was found to have AVX2, AVX-512F
                // and AVX-512VL, the features `place_lanes_avx512` is compiled for.
                unsafe { crate::pipeline::raster::triangle::place_lanes_avx512(clip, p) }
            });
            crate::pipeline::raster::triangle::install_native_spans(|target, spans, t| {
                // SAFETY: as above, with FMA, for `smooth_plain_avx512`.
                unsafe { crate::pipeline::raster::triangle::smooth_plain_avx512(target, spans, t) }
            });
            crate::pipeline::transform::install_native_avx2(|ds, run, out, map, masks, cache| {
                // SAFETY: as above, for `shade_run_avx512`.
                unsafe {
                    crate::pipeline::transform::shade_run_avx512(ds, run, out, map, masks, cache)
                }
            });
        }
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
            && std::env::var_os("LITGL_NO_AVX2").is_none()
        {
            crate::pipeline::raster::triangle::install_native_place(|clip, p| {
                // SAFETY: installed only once the CPU was found to have AVX2, the
                // feature `place_lanes_native` is compiled for.
                unsafe { crate::pipeline::raster::triangle::place_lanes_native(clip, p) }
            });
            crate::pipeline::raster::triangle::install_native_spans(|target, spans, t| {
                // SAFETY: installed only once the CPU was found to have AVX2 and FMA,
                // the features `smooth_plain_avx2` is compiled for.
                unsafe { crate::pipeline::raster::triangle::smooth_plain_avx2(target, spans, t) }
            });
            crate::context::install_native_range(|indices| {
                // SAFETY: installed only once the CPU was found to have AVX2, the
                // feature `index_range_avx2` is compiled for.
                unsafe { crate::context::index_range_avx2(indices) }
            });
            crate::pipeline::transform::install_native_avx2(|ds, run, out, map, masks, cache| {
                // SAFETY: installed only once the CPU was found to have AVX2 and FMA,
                // the features `shade_run_native` is compiled for.
                unsafe {
                    crate::pipeline::transform::shade_run_native(ds, run, out, map, masks, cache)
                }
            });
        }
    });
}

/// Every span kernel (`triangle::install_native_spans`) this CPU can run, by name,
/// whichever is installed: for the tests that check each against the scalar code.
#[cfg(test)]
pub(crate) fn span_kernels() -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::SmoothPlainFn,
)> {
    #[allow(unused_mut)]
    let mut kernels: Vec<(&str, crate::pipeline::raster::triangle::SmoothPlainFn)> = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        use crate::pipeline::raster::triangle::{smooth_plain_avx2, smooth_plain_avx512};
        let (avx2, fma) = (
            std::is_x86_feature_detected!("avx2"),
            std::is_x86_feature_detected!("fma"),
        );
        let avx512 =
            std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl");
        if avx2 && fma {
            // SAFETY: the CPU has AVX2 and FMA, the features of `smooth_plain_avx2`.
            kernels.push(("avx2", |tg, s, t| unsafe { smooth_plain_avx2(tg, s, t) }));
            if avx512 {
                // SAFETY: and AVX-512F and VL, those of `smooth_plain_avx512`.
                kernels.push(("avx512", |tg, s, t| unsafe {
                    smooth_plain_avx512(tg, s, t)
                }));
            }
        }
    }
    kernels
}

/// Every triangle placement kernel (`triangle::install_native_place`) this CPU can run,
/// by name, as `span_kernels`.
#[cfg(test)]
pub(crate) fn place_kernels() -> Vec<(
    &'static str,
    crate::pipeline::raster::triangle::PlaceLanesFn,
)> {
    #[allow(unused_mut)]
    let mut kernels: Vec<(&str, crate::pipeline::raster::triangle::PlaceLanesFn)> = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        use crate::pipeline::raster::triangle::{place_lanes_avx512, place_lanes_native};
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, the feature of `place_lanes_native`.
            kernels.push(("avx2", |c, p| unsafe { place_lanes_native(c, p) }));
            if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl")
            {
                // SAFETY: and AVX-512F and VL, those of `place_lanes_avx512`.
                kernels.push(("avx512", |c, p| unsafe { place_lanes_avx512(c, p) }));
            }
        }
    }
    kernels
}

/// Every copy of the vertex stage (`transform::install_native_avx2`) this CPU can run,
/// by name, as `span_kernels`.
#[cfg(test)]
pub(crate) fn shade_kernels() -> Vec<(&'static str, crate::pipeline::transform::ShadeRunFn)> {
    #[allow(unused_mut)]
    let mut kernels: Vec<(&str, crate::pipeline::transform::ShadeRunFn)> = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        use crate::pipeline::transform::{shade_run_avx512, shade_run_native};
        if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
            // SAFETY: the CPU has AVX2 and FMA, the features of `shade_run_native`.
            kernels.push(("avx2", |ds, run, out, map, masks, cache| unsafe {
                shade_run_native(ds, run, out, map, masks, cache)
            }));
            if std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl")
            {
                // SAFETY: and AVX-512F and VL, those of `shade_run_avx512`.
                kernels.push(("avx512", |ds, run, out, map, masks, cache| unsafe {
                    shade_run_avx512(ds, run, out, map, masks, cache)
                }));
            }
        }
    }
    kernels
}

/// The thread's current context pointer (null if none).
#[inline]
pub(crate) fn current_ptr() -> *mut osmesa_context {
    if let Some(tp) = fast::thread_pointer()
        && fast::OWNER.load(Ordering::Relaxed) == tp
    {
        return fast::CONTEXT.load(Ordering::Relaxed);
    }
    CURRENT.with(|c| c.get())
}

pub(crate) fn set_current_ptr(p: *mut osmesa_context) {
    CURRENT.with(|c| c.set(p));
    fast::set(p);
}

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
/// general case goes through `with_current`); None without one.
#[inline(always)]
pub(crate) fn current_core<'a>() -> Option<&'a mut Context> {
    let p = current_ptr();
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
