//! Shading while recording (`litgl::pipeline::early`): a batch whose full runs of
//! vertices are shaded by the drawing pool while the application records the rest must
//! draw exactly what the same batch shaded at its draw does. The scenes put what a run
//! boundary could break across one: glMaterial changes (one on the boundary itself),
//! quads that straddle runs, a strip and a line loop after sealed runs, per-vertex
//! colours, a display list called inside glBegin/glEnd (whose semantics stop the
//! sealing, so the batch is drawn unsealed), and a glFlush in the middle.

mod common;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::pipeline::SEALED_RUN;
use litgl::pipeline::early;

const W: i32 = 96;
const H: i32 = 80;

/// A grid of `n` small triangles spread over the window, lit, with material changes at
/// given vertex counts (`at` includes a run boundary exactly).
fn lit_triangles(n: usize, at: &[usize]) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glBegin(GL_TRIANGLES);
    for i in 0..n {
        if at.contains(&i) {
            let c = [(i % 7) as f32 / 7.0, 0.5, 1.0 - (i % 5) as f32 / 5.0, 1.0];
            unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c.as_ptr()) };
            glMaterialf(GL_FRONT, GL_SHININESS, (i % 50) as f32);
        }
        let t = i / 3;
        let (x, y) = (
            (t % 97) as f32 / 48.5 - 1.0,
            (t / 97 % 83) as f32 / 41.5 - 1.0,
        );
        let k = (i % 3) as f32;
        glNormal3f(0.3 * k - 0.3, 0.2, 1.0);
        glVertex3f(x + 0.03 * (k % 2.0), y + 0.025 * (k / 2.0).floor(), 0.1 * k);
    }
    glEnd();
    glDisable(GL_LIGHTING);
}

/// A line loop of `n` vertices: a corner, then a spiral, closed back to the corner.
fn line_loop(n: usize) {
    glColor3f(1.0, 0.8, 0.2);
    glBegin(GL_LINE_LOOP);
    glVertex2f(0.9, -0.9);
    for i in 1..n {
        let a = i as f32 * 0.013;
        let r = 0.95 - i as f32 / n as f32 * 0.8;
        glVertex2f(r * a.cos(), r * a.sin());
    }
    glEnd();
}

/// Quads, then a triangle strip, with a colour per vertex (unlit, smooth).
fn coloured_quads_and_strip(quads: usize, strip: usize) {
    glBegin(GL_QUADS);
    for i in 0..quads * 4 {
        let q = i / 4;
        let (x, y) = (
            (q % 61) as f32 / 30.5 - 1.0,
            (q / 61 % 53) as f32 / 26.5 - 1.0,
        );
        let (dx, dy) = [(0.0, 0.0), (0.04, 0.0), (0.04, 0.035), (0.0, 0.035)][i % 4];
        glColor3f((i % 11) as f32 / 11.0, (i % 13) as f32 / 13.0, 0.5);
        glVertex2f(x + dx, y + dy);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for i in 0..strip {
        let x = (i / 2 % 200) as f32 / 100.0 - 1.0;
        let y = (i / 400) as f32 / 50.0 - 0.9 + (i % 2) as f32 * 0.02;
        glColor3f(0.2, (i % 17) as f32 / 17.0, 0.9);
        glVertex2f(x, y);
    }
    glEnd();
}

/// Draws every scene into a fresh context; its pixels.
fn draw_all() -> Vec<u8> {
    let c = Current::new(W, H);
    glClearColor(0.05, 0.05, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    let run = SEALED_RUN;
    lit_triangles(3 * run + 777, &[100, run, 2 * run + 1, 3 * run + 5]);
    // (A line loop is not sealed: a batch of its own, drawn as before.)
    glFlush();
    line_loop(2 * run + 123);
    // Quads over two runs, then a strip and a line loop after them in the same batch.
    glFlush();
    coloured_quads_and_strip(run / 2 + 99, 1000);
    line_loop(500);
    // A display list called between glBegin and glEnd after a sealed run: its vertices
    // come under list semantics, the run after the sealed one grows past a run, and the
    // batch is drawn unsealed.
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    for i in 0..(run + 50) {
        glVertex2f(
            (i % 300) as f32 / 150.0 - 1.0,
            (i / 300) as f32 / 60.0 - 0.5,
        );
    }
    glEndList();
    glPointSize(1.0);
    glColor3f(0.9, 0.9, 0.9);
    glBegin(GL_POINTS);
    for i in 0..run + 10 {
        glVertex2f(
            (i % 250) as f32 / 125.0 - 1.0,
            (i / 250) as f32 / 80.0 + 0.1,
        );
    }
    glCallList(list);
    glEnd();
    // A flush in the middle of a batch of runs (a batch of its own after the flush that
    // ends the one before): the batch drawn so far, then the rest.
    glFlush();
    glBegin(GL_LINES);
    for i in 0..2 * run + 2 {
        if i == run + 6 {
            glEnd();
            glFlush();
            glBegin(GL_LINES);
        }
        glColor3f(0.1, 1.0, (i % 9) as f32 / 9.0);
        glVertex2f(
            (i % 400) as f32 / 200.0 - 1.0,
            (i / 400) as f32 / 70.0 - 0.95,
        );
    }
    glEnd();
    glFinish();
    assert_eq!(glGetError(), GL_NO_ERROR);
    c.buf.clone()
}

#[test]
fn shading_while_recording_draws_what_shading_at_the_draw_does() {
    // Two drawing threads whatever the machine has: runs are sealed only with a second
    // thread to shade them. (Set before this process draws anything; the only test here.)
    unsafe { std::env::set_var("LITGL_THREADS", "2") };
    early::set_enabled(false);
    let before = early::runs_sealed();
    let unsealed = draw_all();
    assert_eq!(early::runs_sealed(), before, "sealed while turned off");
    early::set_enabled(true);
    let sealed = draw_all();
    // 3 runs of lit triangles, none of the line loop, 2 of quads, 1 of points before the
    // display list (none of its vertices), 1 of lines before the flush and none after it.
    assert_eq!(early::runs_sealed() - before, 7);
    let differing = unsealed
        .chunks_exact(4)
        .zip(sealed.chunks_exact(4))
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "{differing} pixels differ");
    // The scenes drew something in every part of the window.
    let lit = unsealed
        .chunks_exact(4)
        .filter(|p| p[..3] != [13, 13, 26])
        .count();
    assert!(lit > (W * H) as usize / 2, "{lit} pixels drawn");
}
