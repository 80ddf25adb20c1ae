//! An OSMesa context current on the calling thread, for the tests that call the C API
//! from Rust (`litgl::ffi`), destroyed on drop with a check that no panic reached the C
//! boundary.

use std::ptr;

use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;

/// A context current on this thread, with its client buffer.
pub struct Current {
    /// The context.
    pub ctx: OSMesaContext,
    /// The client buffer (RGBA, row 0 at the bottom).
    pub buf: Vec<u8>,
    width: i32,
}

impl Current {
    /// A `w` x `h` RGBA context with 24 depth bits and 8 stencil bits.
    pub fn new(w: i32, h: i32) -> Current {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, ptr::null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; (w * h * 4) as usize];
        let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, w, h) };
        assert_eq!(ok, GL_TRUE);
        Current { ctx, buf, width: w }
    }

    /// A 16 x 16 context with a pixel-aligned orthographic projection.
    pub fn ortho16() -> Current {
        let c = Current::new(16, 16);
        glMatrixMode(GL_PROJECTION);
        glOrtho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        c
    }

    /// The client pixel at (x, y), row 0 at the bottom (after a glFinish).
    pub fn pixel(&self, x: i32, y: i32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        self.buf[i..i + 4].try_into().unwrap()
    }

    /// Whether anything but black was drawn (after glFinish).
    pub fn drawn(&self) -> bool {
        glFinish();
        self.buf.chunks_exact(4).any(|p| p[..3] != [0, 0, 0])
    }

    /// Clears the colour buffer to black.
    pub fn clear(&mut self) {
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
        assert_eq!(
            litgl::ffi::caught_panics(),
            0,
            "a panic was caught at the C boundary"
        );
    }
}
