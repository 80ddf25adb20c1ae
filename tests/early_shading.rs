//! Shading while recording (`litgl::pipeline::early`): a batch whose full runs of
//! vertices are shaded by the drawing pool while the application records the rest must
//! draw exactly what the same batch shaded at its draw does. Each scene is drawn on a
//! cleared window and compared whole; together they put across a run boundary what it
//! could break: glMaterial changes (one on the boundary itself) with the same vertices
//! coming again under other materials, meshes whose repeated vertices the cache finds
//! again in a later run (lit and unlit), quads that straddle runs, strips over runs
//! (a lit mesh of strips, and a flat quad strip partly clipped), a strip and a line
//! loop after sealed runs, per-vertex colours, display lists called inside glBegin/glEnd
//! (points whose batch goes on past a run after its sealed one, drawn with a tail longer
//! than a run, and quads ended inside the list, which take the batch's runs back), runs
//! that give their vertices back before the draw, with quads ended inside a list after
//! them, and a glFlush in the middle. The counts of runs sealed, drawn sealed and given
//! back show which path each took.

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

/// A grid mesh of `quads` quads as GL_TRIANGLES, each vertex sent by every triangle
/// that has it (as a lecture mesh does), with normals: the repeated-vertex cache finds
/// vertices of one run again in the next.
fn shared_mesh(quads: usize) {
    let cols = 120;
    let v = |i: usize, j: usize| {
        let (x, y) = (i as f32 / cols as f32 * 1.9 - 0.95, j as f32 / 70.0 - 0.95);
        glNormal3f(x * 0.5, y * 0.5, 1.0);
        glVertex3f(x, y, 0.3 * x * y);
    };
    glBegin(GL_TRIANGLES);
    for q in 0..quads {
        let (i, j) = (q % cols, q / cols);
        for (a, b) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
            v(i + a, j + b);
        }
    }
    glEnd();
}

/// A mesh of `rows` rows of `cols` quads, each row a GL_TRIANGLE_STRIP of its own (as a
/// lecture sphere sends them), lit on both sides: each vertex is sent by two strips, and
/// the cache finds it again one strip later, across runs.
fn strip_mesh(rows: usize, cols: usize) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    let v = |i: usize, j: usize| {
        let (x, y) = (
            i as f32 / cols as f32 * 1.9 - 0.95,
            j as f32 / rows as f32 * 1.9 - 0.95,
        );
        glNormal3f(x * 0.6, y * 0.6, 1.0);
        glVertex3f(x, y, 0.4 * x * y);
    };
    for j in 0..rows {
        glBegin(GL_TRIANGLE_STRIP);
        for i in 0..=cols {
            v(i, j);
            v(i, j + 1);
        }
        glEnd();
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glDisable(GL_LIGHTING);
}

/// One GL_QUAD_STRIP of `n` vertices, flat shaded with a colour per vertex, zigzagging
/// across the window and past its sides (so that some quads are clipped): its quads
/// straddle the runs' boundaries, and each takes its colour from its last vertex.
fn long_quad_strip(n: usize) {
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    for i in 0..n {
        let x = (i / 2 % 300) as f32 / 125.0 - 1.2;
        let y = (i / 600) as f32 / 12.0 - 0.9 + (i % 2) as f32 * 0.05 + x * 0.02;
        glColor3f((i % 11) as f32 / 11.0, 0.6, (i / 2 % 7) as f32 / 7.0);
        glVertex2f(x, y);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
}

/// A display list of one quad in `color`, then glEnd: called inside a
/// glBegin(GL_QUADS) begun outside it, it ends that primitive under list semantics.
fn list_ending_a_quad(color: [f32; 3], corners: [(f32, f32); 4]) -> u32 {
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(color[0], color[1], color[2]);
    for (x, y) in corners {
        glVertex2f(x, y);
    }
    glEnd();
    glEndList();
    list
}

/// Draws each scene into a fresh context, each on a cleared window; their pixels.
fn draw_all() -> Vec<Vec<u8>> {
    let c = Current::new(W, H);
    let mut shots = Vec::new();
    let mut shot = |draw: &mut dyn FnMut()| {
        glClearColor(0.05, 0.05, 0.1, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw();
        glFinish();
        shots.push(c.buf.clone());
    };
    glEnable(GL_DEPTH_TEST);
    let run = SEALED_RUN;
    // (No depth test: the grid's triangles come again, with other materials, and the
    // later ones must show.)
    shot(&mut || {
        glDisable(GL_DEPTH_TEST);
        lit_triangles(3 * run + 777, &[100, run, 2 * run + 1, 3 * run + 5]);
        glEnable(GL_DEPTH_TEST);
    });
    // A mesh of shared vertices, lit and then unlit, over several runs.
    shot(&mut || {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        shared_mesh(8000);
        glDisable(GL_LIGHTING);
    });
    shot(&mut || {
        glColor3f(0.3, 0.9, 0.6);
        shared_mesh(8000);
    });
    // Strips over two runs: a lit mesh of strips, and one long quad strip.
    shot(&mut || strip_mesh(30, 300));
    shot(&mut || long_quad_strip(2 * run + 300));
    // (A line loop is not sealed: a batch of its own, drawn as before.)
    shot(&mut || line_loop(2 * run + 123));
    // Quads over two runs, then a strip and a line loop after them in the same batch.
    shot(&mut || {
        coloured_quads_and_strip(run / 2 + 99, 1000);
        line_loop(500);
    });
    // Display lists called between glBegin and glEnd after a sealed run. Points: the
    // list's vertices come under list semantics, the vertices after the sealed run grow
    // past a run, and the batch is drawn unsealed. Quads ended inside the list: the
    // batch takes its runs back to split them as a list does.
    shot(&mut || {
        let list = glGenLists(2);
        glNewList(list, GL_COMPILE);
        for i in 0..(run + 50) {
            glVertex2f(
                (i % 300) as f32 / 150.0 - 1.0,
                (i / 300) as f32 / 60.0 - 0.5,
            );
        }
        glEndList();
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
    });
    shot(&mut || {
        let list = list_ending_a_quad(
            [1.0, 0.2, 0.2],
            [(-0.9, -0.9), (0.9, -0.8), (0.8, 0.9), (-0.9, 0.7)],
        );
        glShadeModel(GL_SMOOTH);
        glBegin(GL_QUADS);
        for i in 0..(run + 100) * 4 {
            glColor3f((i % 4) as f32 / 3.0, 0.2, 1.0 - (i % 4) as f32 / 3.0);
            let (x, y) = (
                (i / 4 % 40) as f32 / 20.0 - 1.0,
                (i / 160) as f32 / 410.0 - 1.0,
            );
            let (dx, dy) = [(0.0, 0.0), (0.05, 0.0), (0.05, 0.004), (0.0, 0.004)][i % 4];
            glVertex2f(x + dx, y + dy);
        }
        glCallList(list);
    });
    // Runs that give their vertices back while the batch is recorded (a pause after each
    // run is sealed lets the pool shade it before the next is), then quads over two runs
    // ended inside a display list: the batch takes back only the runs that hold them,
    // the first of which was shaded before the second was sealed, and kept.
    shot(&mut || {
        let list = list_ending_a_quad(
            [0.2, 1.0, 0.4],
            [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)],
        );
        glBegin(GL_TRIANGLES);
        for i in 0..3 * run {
            let t = i / 3;
            let (x, y) = (
                (t % 90) as f32 / 45.0 - 1.0,
                (t / 90 % 80) as f32 / 40.0 - 1.0,
            );
            let (dx, dy) = [(0.0, 0.0), (0.04, 0.0), (0.0, 0.05)][i % 3];
            glColor3f((i % 7) as f32 / 7.0, 0.4, (t % 5) as f32 / 5.0);
            glVertex2f(x + dx, y + dy);
            if i % run == 0 && i > 0 {
                std::thread::sleep(std::time::Duration::from_millis(30));
            }
        }
        glEnd();
        glBegin(GL_QUADS);
        for i in 0..2 * run + 400 {
            let q = i / 4;
            let (x, y) = ((q % 128) as f32 / 80.0 - 0.8, (q / 128) as f32 / 80.0 - 0.4);
            let (dx, dy) = [(0.0, 0.0), (0.01, 0.0), (0.01, 0.01), (0.0, 0.01)][i % 4];
            glColor3f(0.9, (i % 4) as f32 / 4.0, 0.1);
            glVertex2f(x + dx, y + dy);
            if i % run == 0 && i > 0 {
                std::thread::sleep(std::time::Duration::from_millis(30));
            }
        }
        glCallList(list);
    });
    // A flush in the middle of a batch of runs: the batch drawn so far, then the rest.
    shot(&mut || {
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
    });
    assert_eq!(glGetError(), GL_NO_ERROR);
    shots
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
    // Every run's shading dropped at the draw and done again there (as after a panic in
    // the pool): the same pixels, and no run counted as drawn sealed.
    early::set_shade_again_at_draw(true);
    let (runs_before, drawn_before) = early::runs_sealed();
    let shaded_again = draw_all();
    let (runs_after, drawn_after) = early::runs_sealed();
    early::set_shade_again_at_draw(false);
    // (Each mesh seals as many whole runs as its 6 x 8000 vertices make; the strips 2
    // runs each.)
    let mesh_runs = 6 * 8000 / SEALED_RUN;
    assert_eq!(
        (runs_after - runs_before, drawn_after - drawn_before),
        (20 + 2 * mesh_runs, 0)
    );
    let before = early::runs_sealed();
    let recycled = early::runs_recycled();
    let sealed = draw_all();
    let (runs, drawn) = early::runs_sealed();
    // Sealed: 3 runs of lit triangles, mesh_runs of each mesh, 2 of each strip scene,
    // none of the line loop, 2 of quads, 1 of points before the display list, 4 of quads
    // before theirs, 3 of triangles and 2 of quads before the next, 1 of lines before
    // the flush. Drawn so: all but the 4 and the 2 of quads taken back.
    let all = 20 + 2 * mesh_runs;
    assert_eq!((runs - before.0, drawn - before.1), (all, all - 6));
    // At least the first two runs of triangles gave their vertices back (each shaded
    // while the application paused after it).
    assert!(early::runs_recycled() >= recycled + 2);
    for (k, ((a, b), c)) in unsealed.iter().zip(&sealed).zip(&shaded_again).enumerate() {
        let again = a
            .chunks_exact(4)
            .zip(c.chunks_exact(4))
            .filter(|(p, q)| p != q);
        assert_eq!(again.count(), 0, "scene {k} shaded again: pixels differ");
        let differing = a
            .chunks_exact(4)
            .zip(b.chunks_exact(4))
            .filter(|(p, q)| p != q);
        assert_eq!(differing.count(), 0, "scene {k}: pixels differ");
        // Each scene drew over much of the window.
        let drawn = a.chunks_exact(4).filter(|p| p[..3] != [13, 13, 26]).count();
        assert!(
            drawn > (W * H) as usize / 8,
            "scene {k}: {drawn} pixels drawn"
        );
    }
}
