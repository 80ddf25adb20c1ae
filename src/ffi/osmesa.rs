//! The OSMesa API (Mesa's off-screen rendering interface), as Mesa 22.3's gallium OSMesa
//! front end behaves, except where that behaviour is a crash: there litgl returns a
//! failure value instead, as the README's C contract says.
//!
//! A context renders into its own framebuffer and copies it into the caller's buffer on
//! glFlush and glFinish, and when another context is made current, if anything was drawn
//! since the last copy. Contexts are tracked in a registry, so a pointer that is not a
//! live context (NULL, destroyed, garbage) is refused rather than dereferenced.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::os::raw::{c_char, c_int, c_void};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use super::{boundary, current_ptr, set_current_ptr, write_array};
use crate::consts::*;
use crate::context::{Context, ContextConfig};
use crate::framebuffer::{ClientFormat, ClientLayout, MAX_DIMENSION};
use crate::types::*;

/// Color-index format (accepted by OSMesaCreateContext, refused by OSMesaMakeCurrent).
pub const OSMESA_COLOR_INDEX: GLenum = GL_COLOR_INDEX;
/// Bytes R, G, B, A.
pub const OSMESA_RGBA: GLenum = GL_RGBA;
/// Bytes B, G, R, A.
pub const OSMESA_BGRA: GLenum = 0x1;
/// Bytes A, R, G, B.
pub const OSMESA_ARGB: GLenum = 0x2;
/// Bytes R, G, B.
pub const OSMESA_RGB: GLenum = GL_RGB;
/// Bytes B, G, R (accepted by OSMesaCreateContext, refused by OSMesaMakeCurrent).
pub const OSMESA_BGR: GLenum = 0x4;
/// 16-bit 5-6-5 pixels (accepted by OSMesaCreateContext, refused by OSMesaMakeCurrent).
pub const OSMESA_RGB_565: GLenum = 0x5;
/// OSMesaPixelStore: pixels per row of the client buffer (0: the width).
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
/// OSMesaPixelStore: non-zero if row 0 of the client buffer is the bottom row.
pub const OSMESA_Y_UP: GLint = 0x11;
/// OSMesaGetIntegerv: width of the bound buffer.
pub const OSMESA_WIDTH: GLint = 0x20;
/// OSMesaGetIntegerv: height of the bound buffer.
pub const OSMESA_HEIGHT: GLint = 0x21;
/// OSMesaGetIntegerv: the context's format.
pub const OSMESA_FORMAT: GLint = 0x22;
/// OSMesaGetIntegerv: the type of the bound buffer.
pub const OSMESA_TYPE: GLint = 0x23;
/// OSMesaGetIntegerv: the largest buffer width.
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
/// OSMesaGetIntegerv: the largest buffer height.
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
/// OSMesaCreateContextAttribs: depth bits.
pub const OSMESA_DEPTH_BITS: c_int = 0x30;
/// OSMesaCreateContextAttribs: stencil bits.
pub const OSMESA_STENCIL_BITS: c_int = 0x31;
/// OSMesaCreateContextAttribs: accumulation bits.
pub const OSMESA_ACCUM_BITS: c_int = 0x32;
/// OSMesaCreateContextAttribs: the profile.
pub const OSMESA_PROFILE: c_int = 0x33;
/// A core profile (not available: litgl is a compatibility-profile GL 1.x).
pub const OSMESA_CORE_PROFILE: c_int = 0x34;
/// A compatibility profile.
pub const OSMESA_COMPAT_PROFILE: c_int = 0x35;
/// OSMesaCreateContextAttribs: the major version requested.
pub const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
/// OSMesaCreateContextAttribs: the minor version requested.
pub const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;
/// The version of the OSMesa API implemented (Mesa 22.3's header says 11.2).
pub const OSMESA_MAJOR_VERSION: c_int = 11;
/// The version of the OSMesa API implemented.
pub const OSMESA_MINOR_VERSION: c_int = 2;
/// The version of the OSMesa API implemented.
pub const OSMESA_PATCH_VERSION: c_int = 0;

/// An OSMesa context (opaque to C).
#[allow(non_camel_case_types)]
pub struct osmesa_context {
    pub(crate) core: Context,
    format: GLenum,
    buffer: *mut u8,
    buffer_type: GLenum,
    width: i32,
    height: i32,
    row_length: i32,
    y_up: bool,
    /// The thread the context is current on (0: none).
    owner: AtomicU64,
    /// The copy OSMesaGetDepthBuffer hands out, refreshed at each copy to the client.
    depth_copy: Option<Vec<u8>>,
}

/// A pointer to an OSMesa context.
pub type OSMesaContext = *mut osmesa_context;

/// A function pointer as OSMesaGetProcAddress returns it.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// Live contexts, by address.
static LIVE: Mutex<Vec<usize>> = Mutex::new(Vec::new());

fn is_live(p: OSMesaContext) -> bool {
    !p.is_null()
        && LIVE
            .lock()
            .map(|l| l.contains(&(p as usize)))
            .unwrap_or(false)
}

fn thread_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    thread_local! {
        static ID: u64 = NEXT.fetch_add(1, Ordering::Relaxed);
    }
    ID.with(|id| *id)
}

fn client_format(format: GLenum) -> Option<ClientFormat> {
    match format {
        OSMESA_RGBA => Some(ClientFormat::Rgba),
        OSMESA_BGRA => Some(ClientFormat::Bgra),
        OSMESA_ARGB => Some(ClientFormat::Argb),
        OSMESA_RGB => Some(ClientFormat::Rgb),
        _ => None,
    }
}

impl osmesa_context {
    fn layout(&self) -> Option<ClientLayout> {
        Some(ClientLayout {
            format: client_format(self.format)?,
            row_length: self.row_length.max(0) as usize,
            y_up: self.y_up,
        })
    }

    /// Copies the framebuffer to the client buffer if anything was drawn since the last
    /// copy, and refreshes the depth copy.
    fn copy_to_client(&mut self) {
        if !self.core.take_dirty() || self.buffer.is_null() {
            return;
        }
        let Some(layout) = self.layout() else { return };
        let len = self.core.framebuffer().client_len(&layout);
        // SAFETY: OSMesaMakeCurrent's caller gave a buffer of width × height pixels (rows
        // of OSMESA_ROW_LENGTH pixels when set) in the context's format, and keeps it
        // alive while the context uses it; `len` is exactly what that layout spans.
        let dst = unsafe { std::slice::from_raw_parts_mut(self.buffer, len) };
        self.core.copy_to_client(dst, &layout);
        if self.depth_copy.is_some() {
            self.refresh_depth_copy();
        }
    }

    fn refresh_depth_copy(&mut self) {
        let fb = self.core.framebuffer();
        let bytes = if fb.depth_bits() == 16 { 2 } else { 4 };
        let (w, h) = (fb.width() as usize, fb.height() as usize);
        let mut out = Vec::with_capacity(w * h * bytes);
        // Rows bottom-up, whatever OSMESA_Y_UP says (as Mesa).
        for row in (0..h).rev() {
            for &z in &fb.depth()[row * w..(row + 1) * w] {
                if bytes == 2 {
                    out.extend_from_slice(&(z as u16).to_ne_bytes());
                } else {
                    out.extend_from_slice(&z.to_ne_bytes());
                }
            }
        }
        self.depth_copy = Some(out);
    }
}

/// Copies the current context's drawing to its client buffer (glFlush, glFinish).
pub(crate) fn copy_current_to_client() {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    boundary("glFlush", || {
        // SAFETY: the current pointer is a live context current on this thread only.
        let ctx = unsafe { &mut *p };
        ctx.copy_to_client();
    })
}

/// Creates a context of `format` with 24 depth and 8 stencil bits. Returns NULL for an
/// unknown format. `sharelist` is accepted and ignored (no shared objects exist yet).
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

/// Creates a context of `format` with depth, stencil and accumulation buffers mapped as
/// Mesa maps them (depth ≥ 24, or any depth with stencil: 24 bits; 16..23: 16 bits; less:
/// none). Returns NULL for an unknown format or negative sizes.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    let _ = sharelist;
    boundary("OSMesaCreateContextExt", || {
        let known = matches!(
            format,
            OSMESA_COLOR_INDEX
                | OSMESA_RGBA
                | OSMESA_BGRA
                | OSMESA_ARGB
                | OSMESA_RGB
                | OSMESA_BGR
                | OSMESA_RGB_565
        );
        let Some(config) = ContextConfig::from_request(depthBits, stencilBits, accumBits) else {
            return std::ptr::null_mut();
        };
        if !known {
            return std::ptr::null_mut();
        }
        create_context(format, config)
    })
}

/// A new context of a known `format` with the buffers of `config`, registered as live.
pub(crate) fn create_context(format: GLenum, config: ContextConfig) -> OSMesaContext {
    super::use_cpu_features();
    boundary("OSMesaCreateContextExt", || {
        let ctx = Box::new(osmesa_context {
            core: Context::new(config),
            format,
            buffer: std::ptr::null_mut(),
            buffer_type: 0,
            width: 0,
            height: 0,
            row_length: 0,
            y_up: true,
            owner: AtomicU64::new(0),
            depth_copy: None,
        });
        let p = Box::into_raw(ctx);
        match LIVE.lock() {
            Ok(mut live) => live.push(p as usize),
            Err(_) => {
                // SAFETY: `p` came from Box::into_raw just above and is not shared.
                drop(unsafe { Box::from_raw(p) });
                return std::ptr::null_mut();
            }
        }
        p
    })
}

/// Creates a context from a zero-terminated list of (attribute, value) pairs. Returns NULL
/// for a NULL list, an unknown attribute, a core profile or a version above 1.5 (litgl is
/// a compatibility GL 1.x), or the failures of OSMesaCreateContextExt. Lists longer than
/// 256 pairs without a terminator are refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribList: *const c_int,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    if attribList.is_null() {
        return std::ptr::null_mut();
    }
    let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 0, 0, 0);
    let (mut major, mut minor) = (1, 0);
    for i in 0..256 {
        // SAFETY: the caller passes a list of pairs ending with a 0 attribute.
        let key = unsafe { attribList.add(2 * i).read_unaligned() };
        if key == 0 {
            if major != 1 || !(0..=5).contains(&minor) {
                return std::ptr::null_mut();
            }
            return OSMesaCreateContextExt(format, depth, stencil, accum, sharelist);
        }
        // SAFETY: as above; every non-zero attribute is followed by its value.
        let value = unsafe { attribList.add(2 * i + 1).read_unaligned() };
        match key {
            0x22 => format = value as GLenum,
            OSMESA_DEPTH_BITS => depth = value,
            OSMESA_STENCIL_BITS => stencil = value,
            OSMESA_ACCUM_BITS => accum = value,
            OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
            OSMESA_CONTEXT_MAJOR_VERSION => major = value,
            OSMESA_CONTEXT_MINOR_VERSION => minor = value,
            _ => return std::ptr::null_mut(),
        }
    }
    std::ptr::null_mut()
}

/// Destroys a context. NULL or a pointer that is not a live context does nothing. If the
/// context is current on this thread, nothing is current afterwards (pending drawing is
/// not copied, as in Mesa); a context current on another thread is not destroyed.
// The pointer is looked up in the registry of live contexts before it is dereferenced,
// so any value a caller passes is safe.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    boundary("OSMesaDestroyContext", || {
        let Ok(mut live) = LIVE.lock() else { return };
        let Some(i) = live.iter().position(|&p| p == ctx as usize) else {
            return;
        };
        // SAFETY: `ctx` is live (registered and not yet freed).
        let owner = unsafe { (*ctx).owner.load(Ordering::Acquire) };
        if owner != 0 && owner != thread_id() {
            eprintln!("OSMesaDestroyContext: the context is current on another thread");
            return;
        }
        if current_ptr() == ctx {
            set_current_ptr(std::ptr::null_mut());
        }
        live.swap_remove(i);
        let last = live.is_empty();
        // (Released before the drawing threads are joined: other threads' OSMesa calls
        // need it meanwhile.)
        drop(live);
        // SAFETY: `ctx` came from Box::into_raw in OSMesaCreateContextExt, was live, and
        // is now neither registered nor current anywhere.
        drop(unsafe { Box::from_raw(ctx) });
        if last {
            crate::pipeline::stop_drawing_threads();
        }
    })
}

/// Releases the current context of this thread after copying its drawing.
fn release_current() {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    // SAFETY: the current pointer is a live context current on this thread only.
    let ctx = unsafe { &mut *p };
    ctx.core.flush_vertices();
    ctx.copy_to_client();
    ctx.owner.store(0, Ordering::Release);
    set_current_ptr(std::ptr::null_mut());
}

/// Makes `ctx` current on this thread, rendering into `buffer` (`width` × `height` pixels
/// of the context's format, GL_UNSIGNED_BYTE). `OSMesaMakeCurrent(NULL, NULL, …)` releases
/// the current context and returns GL_TRUE. Returns GL_FALSE (changing nothing) for one
/// NULL argument, a size below 1 or above 16384, a type other than GL_UNSIGNED_BYTE, a
/// format other than RGBA/BGRA/ARGB/RGB, a context current on another thread, or when the
/// framebuffer cannot be allocated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    boundary("OSMesaMakeCurrent", || {
        if ctx.is_null() && buffer.is_null() {
            release_current();
            return GL_TRUE;
        }
        if ctx.is_null() || buffer.is_null() || width < 1 || height < 1 {
            return GL_FALSE;
        }
        if width > MAX_DIMENSION || height > MAX_DIMENSION || !is_live(ctx) {
            return GL_FALSE;
        }
        // SAFETY: `ctx` is live; it is only read here until we know it is not current on
        // another thread.
        let (format, owner) = unsafe { ((*ctx).format, (*ctx).owner.load(Ordering::Acquire)) };
        if type_ != GL_UNSIGNED_BYTE || client_format(format).is_none() {
            eprintln!("OSMesaMakeCurrent(unsupported format/type)");
            return GL_FALSE;
        }
        let me = thread_id();
        if owner != 0 && owner != me {
            return GL_FALSE;
        }
        if current_ptr() != ctx {
            release_current();
        }
        // SAFETY: `ctx` is live and not current on any other thread.
        let c = unsafe { &mut *ctx };
        if c.owner
            .compare_exchange(owner, me, Ordering::AcqRel, Ordering::Acquire)
            .is_err()
        {
            return GL_FALSE;
        }
        if c.core.bind_framebuffer(width, height).is_err() {
            c.owner.store(0, Ordering::Release);
            return GL_FALSE;
        }
        c.buffer = buffer.cast();
        c.buffer_type = type_;
        c.width = width;
        c.height = height;
        if c.depth_copy.is_some() {
            c.refresh_depth_copy();
        }
        set_current_ptr(ctx);
        GL_TRUE
    })
}

/// The context current on this thread, or NULL.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    current_ptr()
}

/// Sets OSMESA_ROW_LENGTH (≥ 0) or OSMESA_Y_UP (non-zero: row 0 is the bottom) of the
/// current context. Other names, negative row lengths, or no current context: no effect.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    let p = current_ptr();
    if p.is_null() {
        return;
    }
    // SAFETY: the current pointer is a live context current on this thread only.
    let c = unsafe { &mut *p };
    match pname {
        OSMESA_ROW_LENGTH if value >= 0 => c.row_length = value,
        OSMESA_Y_UP => c.y_up = value != 0,
        _ => eprintln!("Invalid pname in OSMesaPixelStore()"),
    }
}

/// Reads an OSMesa value into `*value`. Without a current context only OSMESA_WIDTH and
/// OSMESA_HEIGHT (0) and the maximum sizes are written. NULL `value` writes nothing.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    let p = current_ptr();
    // SAFETY: the current pointer is null or a live context current on this thread.
    let c = unsafe { p.as_ref() };
    let v = match (pname, c) {
        (OSMESA_WIDTH, c) => Some(c.map_or(0, |c| c.width)),
        (OSMESA_HEIGHT, c) => Some(c.map_or(0, |c| c.height)),
        (OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT, _) => Some(MAX_DIMENSION),
        (OSMESA_FORMAT, Some(c)) => Some(c.format as GLint),
        (OSMESA_TYPE, Some(c)) => Some(c.buffer_type as GLint),
        (OSMESA_ROW_LENGTH, Some(c)) => Some(c.row_length),
        (OSMESA_Y_UP, Some(c)) => Some(c.y_up as GLint),
        (OSMESA_FORMAT | OSMESA_TYPE | OSMESA_ROW_LENGTH | OSMESA_Y_UP, None) => None,
        _ => {
            eprintln!("Invalid pname in OSMesaGetIntegerv()");
            None
        }
    };
    if let Some(v) = v {
        // SAFETY: the caller passes NULL or room for one GLint.
        unsafe { write_array(value, [v]) }
    }
}

/// Describes the context's depth buffer: its size, bytes per value (2 for 16 bits, 4 for
/// 24 bits in the low bits of each word) and a pointer to a copy with row 0 at the bottom,
/// refreshed at each glFlush/glFinish. Returns GL_FALSE (writing zeros and NULL) when the
/// context has no depth buffer or was never made current, or is not a live context.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let result = boundary("OSMesaGetDepthBuffer", || {
        if !is_live(c) {
            return None;
        }
        // SAFETY: `c` is live, and it is current on no thread or on this one, so nothing
        // else uses it during this call.
        let owner = unsafe { (*c).owner.load(Ordering::Acquire) };
        if owner != 0 && owner != thread_id() {
            return None;
        }
        // SAFETY: as above.
        let ctx = unsafe { &mut *c };
        let fb = ctx.core.framebuffer();
        if fb.depth_bits() == 0 || fb.width() == 0 {
            return None;
        }
        let (w, h, bytes) = (
            fb.width(),
            fb.height(),
            if fb.depth_bits() == 16 { 2 } else { 4 },
        );
        ctx.core.flush_vertices();
        ctx.refresh_depth_copy();
        let ptr = ctx
            .depth_copy
            .as_mut()
            .map(|v| v.as_mut_ptr().cast::<c_void>())?;
        Some((w, h, bytes, ptr))
    });
    let (w, h, b, p, ok) = match result {
        Some((w, h, b, p)) => (w, h, b, p, GL_TRUE),
        None => (0, 0, 0, std::ptr::null_mut(), GL_FALSE),
    };
    // SAFETY: each output is NULL or room for one value.
    unsafe {
        write_array(width, [w]);
        write_array(height, [h]);
        write_array(bytesPerValue, [b]);
        write_array(buffer, [p]);
    }
    ok
}

/// Describes the client colour buffer the context renders into: its size, the context's
/// format and the buffer pointer. Returns GL_FALSE (writing zeros and NULL) when the
/// context was never made current or is not a live context.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let info = boundary("OSMesaGetColorBuffer", || {
        if !is_live(c) {
            return None;
        }
        // SAFETY: `c` is live; only plain fields are read.
        let ctx = unsafe { &*c };
        (!ctx.buffer.is_null()).then(|| {
            (
                ctx.width,
                ctx.height,
                ctx.format as GLint,
                ctx.buffer.cast::<c_void>(),
            )
        })
    });
    let (w, h, f, p, ok) = match info {
        Some((w, h, f, p)) => (w, h, f, p, GL_TRUE),
        None => (0, 0, 0, std::ptr::null_mut(), GL_FALSE),
    };
    // SAFETY: each output is NULL or room for one value.
    unsafe {
        write_array(width, [w]);
        write_array(height, [h]);
        write_array(format, [f]);
        write_array(buffer, [p]);
    }
    ok
}

/// The address of a GL or OSMesa function litgl exports, by name; NULL for NULL or a name
/// litgl does not export.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: the caller passes a NUL-terminated string.
    let name = unsafe { std::ffi::CStr::from_ptr(funcName) };
    super::procs::lookup(name.to_bytes())
}

/// Accepted for compatibility: litgl's colour buffers hold 8-bit channels, which are
/// always clamped.
#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    let _ = enable;
}
