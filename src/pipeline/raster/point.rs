//! Points: GL's non-sprite ("legacy") square points as llvmpipe draws them
//! (`lp_setup_point.c`), checked against Mesa in 810 cases (mesa-behavior.md §5.3).
//!
//! With the position snapped to 1/256 pixel (ties away from zero): a point of odd width w
//! is the w×w square centred on the pixel that holds it; of even width, the square
//! centred on the pixel corner nearest to it. The width is the size rounded half down, at
//! least 1. The rule is applied in storage (y-down) coordinates, which decides ties as
//! llvmpipe does (mesa-behavior.md §5.3 states it in GL coordinates, which is one row off
//! at a y tie). Points whose centre was outside the clip volume never get here.

use super::MAX_COORD;
use super::line::round_away;
use super::triangle::Shading;
use crate::pipeline::fragment::{Target, unorm8x4};
use crate::pipeline::viewport::WinVertex;

/// The point's width in whole pixels for a GL_POINT_SIZE of `size`.
pub fn point_width(size: f32) -> i64 {
    let fixed = (round_away(size.min(MAX_COORD) * 256.0) + 127) & !255;
    (fixed >> 8).max(1)
}

/// The colour of a point from its shading, before conversion to 8 bits: a smooth colour
/// makes a round trip through 1/w, as llvmpipe's perspective interpolation of a point's
/// constant plane does ((c·q)·(1/q)); a flat one is the colour itself.
pub fn point_color(w: &WinVertex, shading: &Shading) -> [f32; 4] {
    let q = w.inv_w;
    let oow = 1.0 / q;
    match *shading {
        Shading::Flat(_, cf) => cf,
        Shading::Smooth { primary, secondary } => std::array::from_fn(|k| {
            let mut c = (w.attr[primary + k] * q) * oow;
            if let Some(s) = secondary {
                c += (w.attr[s + k] * q) * oow;
            }
            c
        }),
        Shading::PerFragment(shade, _) => shade(&w.attr),
    }
}

/// Rasterizes one point of `size` pixels at `w`.
pub fn draw_point(target: &mut Target, w: &WinVertex, size: f32, shading: &Shading) {
    if !w.is_finite() || w.x.abs() >= MAX_COORD || w.y.abs() >= MAX_COORD {
        return;
    }
    let width = point_width(size);
    // Snapped with ties away from zero in storage coordinates; the row is taken one
    // fixed-point step up, which puts ties on the row llvmpipe picks.
    let xs = round_away(w.x * 256.0);
    let ys = round_away(w.y * 256.0) - 1;
    let first = |s: i64| {
        if width & 1 == 1 {
            (s >> 8) - (width - 1) / 2
        } else {
            ((s + 128) >> 8) - width / 2
        }
    };
    let (x0, y0) = (first(xs), first(ys));
    let clip = target.clip_rect();
    let mut cf = point_color(w, shading);
    if !target.state.alpha_passes(cf[3]) {
        return;
    }
    if let Some(fog) = target.state.fog {
        // The fog coordinate is constant over the point too, through the same round trip.
        let q = w.inv_w;
        let z = (w.attr[crate::pipeline::slots::FOG] * q) * (1.0 / q);
        cf = fog.apply(cf, z);
    }
    let c = match *shading {
        Shading::Flat(c, _) if target.state.fog.is_none() => c,
        _ => unorm8x4(cf),
    };
    for py in y0.max(clip.y0 as i64)..(y0 + width).min(clip.y1 as i64) {
        let Some(mut row) = target.row(py) else {
            continue;
        };
        for px in x0.max(clip.x0 as i64)..(x0 + width).min(clip.x1 as i64) {
            if row.stencil_depth_test(px as usize, w.z) {
                row.write_color(px as usize, c);
            }
        }
    }
}
