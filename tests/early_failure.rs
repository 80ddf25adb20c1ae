//! A run whose shading by the drawing pool fails (`litgl::pipeline::early`; a panic, as
//! a bug would make, injected with `early::fail_shading_of_run`) is shaded again at its
//! batch's draw from its vertices, and the batch draws what it draws when no run is
//! shaded early. The scene makes that hard: the failed run's vertices come again in the
//! runs on either side, so a thread that kept its cache of them across runs would name
//! slots the draw numbers otherwise.

mod common;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::pipeline::SEALED_RUN;
use litgl::pipeline::early;

const W: i32 = 96;
const H: i32 = 80;

/// Three runs of unlit triangles and a few more: the first from set A, the second A
/// then B, the third B; a pause after each run is sealed lets the pool shade it.
fn triangles_over_runs() -> Vec<u8> {
    let c = Current::new(W, H);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for i in 0..3 * SEALED_RUN + 30 {
        let b = (SEALED_RUN + SEALED_RUN / 2..3 * SEALED_RUN).contains(&i);
        let (left, color) = if b {
            (0.1, [0.2, 0.9, 0.3])
        } else {
            (-0.9, [0.9, 0.2, 0.6])
        };
        let j = i % 300;
        let (t, k) = (j / 3, j % 3);
        let x = left + (t % 10) as f32 * 0.08 + [0.0, 0.05, 0.0][k];
        let y = -0.9 + (t / 10) as f32 * 0.18 + [0.0, 0.0, 0.06][k];
        glColor3f(color[0], color[1] * t as f32 / 100.0, color[2]);
        glVertex2f(x, y);
        if i % SEALED_RUN == 0 && i > 0 {
            std::thread::sleep(std::time::Duration::from_millis(60));
        }
    }
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    c.buf.clone()
}

#[test]
fn a_run_whose_shading_failed_is_shaded_again_at_the_draw() {
    // Two drawing threads whatever the machine has (runs are sealed only with a second
    // thread); set before this process draws anything (the only test here).
    unsafe { std::env::set_var("LITGL_THREADS", "2") };
    early::set_enabled(false);
    let reference = triangles_over_runs();
    early::set_enabled(true);
    let (sealed, drawn) = early::runs_sealed();
    early::fail_shading_of_run(Some(1));
    let image = triangles_over_runs();
    early::fail_shading_of_run(None);
    // Three runs sealed; the first and third drawn as the pool shaded them.
    assert_eq!(early::runs_sealed(), (sealed + 3, drawn + 2));
    let differing = reference
        .chunks_exact(4)
        .zip(image.chunks_exact(4))
        .filter(|(p, q)| p != q)
        .count();
    assert_eq!(differing, 0, "pixels differ");
    let lit = reference
        .chunks_exact(4)
        .filter(|p| p[..3] != [0, 0, 0])
        .count();
    // (Both sets of triangles drawn: 560 of the window's pixels.)
    assert!(lit > (W * H) as usize / 16, "{lit} pixels drawn");
}
