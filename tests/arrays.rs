//! Vertex arrays through the C API: pointer state and its queries, glGetPointerv, the
//! argument errors of the pointer and draw calls, NULL arrays and indices, draws
//! between glBegin and glEnd, glInterleavedArrays' enables, and
//! glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT). Pixels are compared with Mesa by the
//! array_draws scene.

mod common;

use std::ffi::c_void;
use std::ptr;

use common::context::Current;
use litgl::consts::*;
use litgl::ffi::gl::*;
use litgl::types::*;

fn int(pname: GLenum) -> i32 {
    let mut v = -1;
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

static QUAD: [f32; 8] = [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];

#[test]
fn pointer_state_is_kept_and_queried() {
    let _c = Current::new(16, 16);
    glVertexPointer(2, GL_FLOAT, 8, QUAD.as_ptr().cast());
    assert_eq!(int(GL_VERTEX_ARRAY_SIZE), 2);
    assert_eq!(int(GL_VERTEX_ARRAY_TYPE), GL_FLOAT as i32);
    assert_eq!(int(GL_VERTEX_ARRAY_STRIDE), 8);
    let mut p: *mut c_void = ptr::null_mut();
    unsafe { glGetPointerv(GL_VERTEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as *const f32, QUAD.as_ptr());
    unsafe { glGetPointerv(0x1234, &mut p) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
    glEnableClientState(GL_VERTEX_ARRAY);
    assert_eq!(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
    glEnableClientState(GL_LIGHTING);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Errors leave the pointer as it was.
    glVertexPointer(5, GL_FLOAT, 0, ptr::null());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glVertexPointer(2, GL_UNSIGNED_BYTE, 0, ptr::null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glColorPointer(4, GL_FLOAT, -4, ptr::null());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glNormalPointer(GL_UNSIGNED_BYTE, 0, ptr::null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(int(GL_VERTEX_ARRAY_SIZE), 2);
    assert_eq!(int(GL_VERTEX_ARRAY_STRIDE), 8);
    // Interleaved arrays enable what the format has and disable the rest.
    glEnableClientState(GL_NORMAL_ARRAY);
    glInterleavedArrays(GL_C4UB_V3F, 0, ptr::null());
    assert_eq!(glIsEnabled(GL_COLOR_ARRAY), GL_TRUE);
    assert_eq!(glIsEnabled(GL_NORMAL_ARRAY), GL_FALSE);
    assert_eq!(int(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_BYTE as i32);
    assert_eq!(int(GL_VERTEX_ARRAY_STRIDE), 16);
    glInterleavedArrays(0x1234, 0, ptr::null());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // The client attribute stack saves the arrays.
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(4, GL_DOUBLE, 0, ptr::null());
    glPopClientAttrib();
    assert_eq!(glIsEnabled(GL_COLOR_ARRAY), GL_TRUE);
    assert_eq!(int(GL_VERTEX_ARRAY_SIZE), 3);
}

#[test]
fn draws_check_their_arguments_and_survive_null() {
    let c = Current::new(16, 16);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, QUAD.as_ptr().cast());
    unsafe {
        glDrawArrays(0x1234, 0, 4);
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glDrawArrays(GL_QUADS, 0, -1);
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glDrawElements(GL_QUADS, 4, GL_FLOAT, [0u8; 16].as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glDrawRangeElements(
            GL_QUADS,
            3,
            1,
            4,
            GL_UNSIGNED_BYTE,
            [0u8, 1, 2, 3].as_ptr().cast(),
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        // NULL indices draw nothing.
        glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, ptr::null());
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert!(!c.drawn());
        // Inside glBegin/glEnd a draw is GL_INVALID_OPERATION.
        glBegin(GL_POINTS);
        glDrawArrays(GL_QUADS, 0, 4);
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION);
        assert!(!c.drawn());
        // An enabled NULL colour array is skipped, not read.
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, ptr::null());
        glDrawArrays(GL_QUADS, 0, 4);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert!(c.drawn(), "the quad was not drawn");
    }
}

#[test]
fn array_draws_leave_the_current_colour_and_normal() {
    let _c = Current::new(16, 16);
    let colors = [0.5f32; 16];
    let normals = [0.25f32; 12];
    glColor4f(0.1, 0.2, 0.3, 0.4);
    glNormal3f(0.0, 1.0, 0.0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, QUAD.as_ptr().cast());
    glColorPointer(4, GL_FLOAT, 0, colors.as_ptr().cast());
    glNormalPointer(GL_FLOAT, 0, normals.as_ptr().cast());
    unsafe { glDrawArrays(GL_QUADS, 0, 4) };
    let mut c = [0.0f32; 4];
    let mut n = [0.0f32; 3];
    unsafe {
        glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr());
        glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr());
    }
    assert_eq!(c, [0.1, 0.2, 0.3, 0.4]);
    assert_eq!(n, [0.0, 1.0, 0.0]);
    // glArrayElement sets them, like the calls it stands for.
    glBegin(GL_POINTS);
    unsafe { glArrayElement(2) };
    glEnd();
    unsafe {
        glGetFloatv(GL_CURRENT_COLOR, c.as_mut_ptr());
        glGetFloatv(GL_CURRENT_NORMAL, n.as_mut_ptr());
    }
    assert_eq!(c, [0.5; 4]);
    assert_eq!(n, [0.25; 3]);
}

/// glDrawElements draws what its elements written out between glBegin and glEnd draw,
/// whichever way it reads them (`DistinctElements::find`): the range of indices from 0
/// (the positions are the indices), a range from further on, indices spread wider than
/// the draw (a table of first uses), each with and without a colour array, and
/// compiled into a display list with GL_COMPILE and GL_COMPILE_AND_EXECUTE; of a small
/// grid, and of one large enough that its elements are read and marked in parts on the
/// drawing threads (`pipeline::parallel_part`), and its vertices shaded in parts each
/// thread takes in turn (`pipeline::run_claimed`).
#[test]
fn indexed_draws_draw_their_elements_written_out() {
    let mut c = Current::new(48, 48);
    for side in [9u32, 65] {
        indexed_draws_of_a_grid(&mut c, side);
    }
}

fn indexed_draws_of_a_grid(c: &mut Current, side: u32) {
    // A lit side x side grid of vertices with normals and colours, drawn as triangles.
    let (mut pos, mut nrm, mut col) = (Vec::new(), Vec::new(), Vec::new());
    let last = (side - 1) as f32;
    for y in 0..side {
        for x in 0..side {
            let (fx, fy) = (x as f32 / last * 2.0 - 1.0, y as f32 / last * 2.0 - 1.0);
            pos.extend([fx * 0.9, fy * 0.9, 0.3 * (fx * 2.0).sin() * fy]);
            nrm.extend([-0.5 * fx, 0.4 * fy, 1.0]);
            col.extend([x as f32 / last, y as f32 / last, 0.5, 1.0]);
        }
    }
    // The quads of rows `rows` of the grid, every `step`th in each direction.
    let quads = |rows: std::ops::Range<u32>, step: usize| {
        let mut idx = Vec::new();
        for y in rows.step_by(step) {
            for x in (0..side - 1).step_by(step) {
                let a = y * side + x;
                idx.extend([a, a + side, a + side + 1, a, a + side + 1, a + 1]);
            }
        }
        idx
    };
    let light = [0.3f32, 0.5, 1.0, 0.0];
    let draw = |c: &mut Current, idx: &[u32], colors: bool, how: u32| -> Vec<u8> {
        c.clear();
        glClear(GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        unsafe { glLightfv(GL_LIGHT0, GL_POSITION, light.as_ptr()) };
        if colors {
            glEnable(GL_COLOR_MATERIAL);
        }
        glVertexPointer(3, GL_FLOAT, 0, pos.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 0, nrm.as_ptr().cast());
        glColorPointer(4, GL_FLOAT, 0, col.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        if colors {
            glEnableClientState(GL_COLOR_ARRAY);
        }
        let n = idx.len() as i32;
        let elements =
            || unsafe { glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, idx.as_ptr().cast()) };
        match how {
            // Immediate mode, element by element.
            0 => {
                glBegin(GL_TRIANGLES);
                for &i in idx {
                    unsafe { glArrayElement(i as i32) };
                }
                glEnd();
            }
            1 => elements(),
            2 | 3 => {
                let list = glGenLists(1);
                glNewList(
                    list,
                    if how == 2 {
                        GL_COMPILE
                    } else {
                        GL_COMPILE_AND_EXECUTE
                    },
                );
                elements();
                glEndList();
                if how == 2 {
                    glCallList(list);
                }
                glDeleteLists(list, 1);
            }
            _ => unreachable!(),
        }
        glDisableClientState(GL_COLOR_ARRAY);
        glDisable(GL_COLOR_MATERIAL);
        glFinish();
        c.buf.clone()
    };
    // The range from 0, a range from further on (the grid's upper rows), and every
    // fourth quad each way, whose indices span more than the draw.
    let rows = 0..side - 1;
    for idx in [
        quads(rows.clone(), 1),
        quads(3..side - 1, 1),
        quads(rows, 4),
    ] {
        for colors in [false, true] {
            let written = draw(c, &idx, colors, 0);
            let lit = written
                .chunks_exact(4)
                .filter(|p| p[..3] != [0, 0, 0])
                .count();
            assert!(lit > 60, "{lit} pixels drawn");
            for how in 1..4 {
                assert!(
                    draw(c, &idx, colors, how) == written,
                    "side {side}, indices from {}, colours {colors}, way {how}",
                    idx[0]
                );
            }
        }
    }
}

#[cfg(target_os = "linux")]
unsafe extern "C" {
    fn mmap(addr: *mut c_void, len: usize, prot: i32, flags: i32, fd: i32, off: i64)
    -> *mut c_void;
    fn mprotect(addr: *mut c_void, len: usize, prot: i32) -> i32;
    fn munmap(addr: *mut c_void, len: usize) -> i32;
}

/// glDrawElements reads only the elements its indices name: with a stride of a page,
/// elements 0 and 2 readable and element 1 on a page that cannot be read, indices
/// 0, 2, 0, 2, ... (a range no longer than the draw, with a hole) draw without a fault.
#[cfg(target_os = "linux")]
#[test]
fn indexed_draws_read_only_the_elements_they_name() {
    const PAGE: usize = 4096;
    // PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS (Linux).
    let (rw, private_anonymous) = (3, 0x22);
    let _c = Current::new(16, 16);
    unsafe {
        let base = mmap(ptr::null_mut(), 3 * PAGE, rw, private_anonymous, -1, 0).cast::<u8>();
        assert!(!base.is_null() && base as isize != -1, "mmap failed");
        assert_eq!(
            mprotect(base.add(PAGE).cast(), PAGE, 0),
            0,
            "mprotect failed"
        );
        // Element k at first + k pages: 0 at the end of the first page, 2 in the third.
        let first = base.add(PAGE - 12);
        for k in [0usize, 2] {
            let p = first.add(k * PAGE).cast::<f32>();
            for (c, v) in [0.5f32, -0.5, 0.0].into_iter().enumerate() {
                p.add(c).write_unaligned(v);
            }
        }
        glVertexPointer(3, GL_FLOAT, PAGE as i32, first.cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        let idx: [u32; 6] = [0, 2, 0, 2, 0, 2];
        glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx.as_ptr().cast());
        glFinish();
        glDisableClientState(GL_VERTEX_ARRAY);
        assert_eq!(munmap(base.cast(), 3 * PAGE), 0);
    }
}
