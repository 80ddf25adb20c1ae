//! Points: GL's non-sprite ("legacy") square points as llvmpipe draws them
//! (`lp_setup_point.c`), checked against Mesa in 810 cases (mesa-behavior.md §5.3).
//!
//! In GL window coordinates, with the position snapped to 1/256 pixel (ties away from
//! zero): a point of odd width w is the w×w square centred on the pixel that holds it; of
//! even width, the square centred on the pixel corner nearest to it. The width is the
//! size rounded half down, at least 1. Points whose centre was outside the clip volume
//! never get here.

use super::MAX_COORD;
use super::line::round_away;
use super::triangle::Shading;
use crate::pipeline::fragment::{Target, unorm8};
use crate::pipeline::viewport::WinVertex;

/// The point's width in whole pixels for a GL_POINT_SIZE of `size`.
pub fn point_width(size: f32) -> i64 {
    let fixed = (round_away(size.min(MAX_COORD) * 256.0) + 127) & !255;
    (fixed >> 8).max(1)
}

/// The colour of a point, or of any fragment of a primitive with one vertex, from its
/// shading.
pub fn vertex_color(w: &WinVertex, shading: &Shading) -> [u8; 4] {
    match *shading {
        Shading::Flat(c) => c,
        Shading::Smooth { primary, secondary } => std::array::from_fn(|k| {
            let s = secondary.map_or(0.0, |s| w.attr[s + k]);
            unorm8(w.attr[primary + k] + s)
        }),
        Shading::PerFragment(shade, _) => shade(&w.attr).map(unorm8),
    }
}

/// Rasterizes one point of `size` pixels at `w`.
pub fn draw_point(target: &mut Target, w: &WinVertex, size: f32, shading: &Shading) {
    if !w.is_finite() || w.x.abs() >= MAX_COORD || w.y.abs() >= MAX_COORD {
        return;
    }
    let width = point_width(size);
    let fb_height = target.height() as i64;
    // Back to GL window coordinates (y up) for the placement rule.
    let xs = round_away(w.x * 256.0);
    let ys = round_away((fb_height as f32 - w.y) * 256.0);
    let (x0, y0) = if width & 1 == 1 {
        ((xs >> 8) - (width - 1) / 2, (ys >> 8) - (width - 1) / 2)
    } else {
        (((xs + 128) >> 8) - width / 2, ((ys + 128) >> 8) - width / 2)
    };
    let clip = target.clip_rect();
    let c = vertex_color(w, shading);
    let z = w.z;
    // GL rows y0..y0+width, limited to the storage rows of the clip rectangle.
    let first = y0.max(fb_height - clip.y1 as i64);
    let last = (y0 + width).min(fb_height - clip.y0 as i64);
    for gy in first..last {
        let row = fb_height - 1 - gy;
        for px in x0.max(clip.x0 as i64)..(x0 + width).min(clip.x1 as i64) {
            let i = target.index(px as i32, row as i32);
            if target.depth_test(i, z) {
                target.write_color(i, c);
            }
        }
    }
}
