//! The current context is per thread, also on the fast path that keeps one thread's
//! current pointer outside thread-local storage (`litgl::ffi`, module `fast`): a thread
//! with no current context draws nothing, even when it was given the thread pointer of
//! the exited thread that owned that path.
//!
//! One test in its own binary, so that the first thread to make a context current, the
//! owner, is the one this test starts.

use std::ptr;

use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;

unsafe extern "C" {
    /// glibc's thread handle, which on x86-64 Linux is the thread pointer itself.
    fn pthread_self() -> usize;
}

fn this_thread() -> usize {
    // SAFETY: pthread_self has no preconditions.
    unsafe { pthread_self() }
}

/// Clears the current context's colour buffer to `c` and finishes.
fn clear_to(c: [f32; 4]) {
    glClearColor(c[0], c[1], c[2], c[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
}

/// A 4 x 4 RGBA context made current on this thread, drawing into `buf`.
fn make_current(buf: &mut [u8]) -> OSMesaContext {
    assert_eq!(buf.len(), 64);
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, ptr::null_mut());
    assert!(!ctx.is_null());
    // SAFETY: `buf` holds 4 x 4 RGBA pixels and outlives every use of the context here.
    let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4) };
    assert_eq!(ok, GL_TRUE);
    ctx
}

fn all_pixels(buf: &[u8], want: [u8; 4]) -> bool {
    buf.chunks_exact(4).all(|p| p == want)
}

#[test]
fn a_thread_without_a_context_draws_nothing_even_on_a_reused_thread_pointer() {
    const RED: [u8; 4] = [255, 0, 0, 255];
    // Context A: made current by a thread that then exits without releasing it. That
    // thread is the first in this process to make a context current, so it owns the
    // fast path.
    let mut a_buf = vec![0u8; 64];
    let a_addr = a_buf.as_mut_ptr() as usize;
    let owner = std::thread::spawn(move || {
        // SAFETY: the buffer stays alive in the test's frame for the whole test.
        let buf = unsafe { std::slice::from_raw_parts_mut(a_addr as *mut u8, 64) };
        make_current(buf);
        clear_to([1.0, 0.0, 0.0, 1.0]);
        this_thread()
    })
    .join()
    .unwrap();
    assert!(all_pixels(&a_buf, RED));

    // glibc hands a joined thread's stack, and so its thread pointer, to the next
    // thread it starts; look for a thread with the owner's pointer (bounded).
    let mut reused = false;
    for _ in 0..32 {
        let (tp, error) = std::thread::spawn(|| {
            let tp = this_thread();
            // No context is current here: these must be silent no-ops.
            clear_to([0.0, 1.0, 0.0, 1.0]);
            glBegin(GL_POINTS);
            glVertex2f(0.0, 0.0);
            glNormal3f(0.0, 0.0, 1.0);
            glVertex3f(0.5, 0.5, 0.0);
            glEnd();
            glFinish();
            (tp, glGetError())
        })
        .join()
        .unwrap();
        assert_eq!(error, GL_NO_ERROR);
        assert!(
            all_pixels(&a_buf, RED),
            "a thread without a context drew into A"
        );
        if tp == owner {
            reused = true;
            break;
        }
    }
    assert!(
        reused,
        "no later thread was given the owner's thread pointer"
    );

    // This thread has no context either; then it makes its own, which draws only there.
    clear_to([0.0, 0.0, 1.0, 1.0]);
    assert!(all_pixels(&a_buf, RED));
    let mut b_buf = vec![0u8; 64];
    let b = make_current(&mut b_buf);
    clear_to([0.0, 0.0, 1.0, 1.0]);
    assert!(all_pixels(&b_buf, [0, 0, 255, 255]));
    assert!(all_pixels(&a_buf, RED));
    // glVertex3f and glNormal3f take their common case through the owner's slot only:
    // from this thread, which does not own it, they take the general case, and draw.
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex3f(-1.0, -1.0, 0.0);
    glVertex3f(3.0, -1.0, 0.0);
    glVertex3f(-1.0, 3.0, 0.0);
    glEnd();
    glFinish();
    const YELLOW: [u8; 4] = [255, 255, 0, 255];
    assert!(all_pixels(&b_buf, YELLOW), "{b_buf:?}");
    assert!(all_pixels(&a_buf, RED));
    // SAFETY: releasing takes no pointers.
    unsafe { OSMesaMakeCurrent(ptr::null_mut(), ptr::null_mut(), 0, 0, 0) };
    clear_to([0.0, 1.0, 0.0, 1.0]);
    assert!(all_pixels(&b_buf, YELLOW));
    OSMesaDestroyContext(b);
    assert_eq!(litgl::ffi::caught_panics(), 0);
}
