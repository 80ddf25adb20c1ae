//! Lines: llvmpipe 22.3.6's non-antialiased lines, drawn as a parallelogram with the
//! triangle edge functions (`lp_setup_line.c`, `try_setup_line`).
//!
//! - The line is x-major when |dx| ≥ |dy|, else y-major; the parallelogram extends
//!   ±width/2 along the minor axis only (so wide diagonal lines are thinner than nominal).
//! - The width is rounded to a whole number of pixels, ties away from zero, at least 1.
//! - The ends are moved by ±1/2 pixel along the line where needed to follow the
//!   diamond-exit rule: the first pixel is drawn when the start lies inside its diamond or
//!   the line leaves the diamond through its far side; the last pixel only when the line
//!   reaches beyond it. The "is it needed" test is 22.3.6's sign test (newer Mesa differs).
//! - Line snapping rounds ties away from zero, unlike triangles.
//! - Attributes vary along the major axis only, perspective-correct for colours.

use super::triangle::Shading;
use super::{Edge, MAX_COORD, for_each_span, pixel_bounds};
use crate::pipeline::fragment::{Target, unorm8};
use crate::pipeline::viewport::WinVertex;

/// Rounds to the nearest integer, ties away from zero, in float (Mesa's `util_iround`).
#[inline]
pub fn round_away(f: f32) -> i64 {
    if f >= 0.0 {
        (f + 0.5) as i64
    } else {
        (f - 0.5) as i64
    }
}

/// Snaps to 24.8 fixed point, ties away from zero.
#[inline]
fn snap_away(v: f32) -> i64 {
    round_away(v * 256.0)
}

/// "Is non-negative", the sign convention of the end-point tests.
#[inline]
fn sgn(v: f32) -> bool {
    v >= 0.0
}

/// The four corners of the line's parallelogram in fixed point, in edge order.
fn parallelogram(a: &WinVertex, b: &WinVertex, width: f32) -> Option<([i64; 4], [i64; 4])> {
    let (mut x1, mut y1, mut x2, mut y2) = (a.x, a.y, b.x, b.y);
    let dx = x1 - x2;
    let dy = y1 - y2;
    if dx * dx + dy * dy == 0.0 {
        return None;
    }
    // Position of each end inside its pixel, relative to the pixel centre.
    let x1d = x1 - x1.floor() - 0.5;
    let y1d = y1 - y1.floor() - 0.5;
    let x2d = x2 - x2.floor() - 0.5;
    let mut y2d = y2 - y2.floor() - 0.5;
    let fw = round_away(width.max(1.0)) * 256;
    let (mut xo, mut yo, mut xoe, mut yoe) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    let xs;
    let ys;
    if dx.abs() >= dy.abs() {
        let m = dy / dx;
        if y2d == -0.5 && dy < 0.0 {
            y2d = 0.5;
        }
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if sgn(x1d) == sgn(-dx) {
            false
        } else if sgn(-y1d) != sgn(dy) {
            true
        } else {
            let t = (y1 - y1.floor()) + x1d * m;
            t < 1.0 && t > 0.0
        };
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 || sgn(x2d) != sgn(-dx) {
            false
        } else if sgn(-y2d) == sgn(dy) {
            true
        } else {
            let t = (y2 - y2.floor()) + x2d * m;
            t < 1.0 && t > 0.0
        };
        // Would the plain parallelogram already include (or exclude) the end pixels?
        let will_start = sgn(-x1d) != sgn(dx);
        let will_end = sgn(x2d) == sgn(-dx) || x2d == 0.0;
        if dx < 0.0 {
            std::mem::swap(&mut x1, &mut x2);
            std::mem::swap(&mut y1, &mut y2);
            if will_start != draw_start {
                xoe = -x1d - 0.5;
                yoe = xoe * m;
            }
            if will_end != draw_end {
                xo = -x2d - 0.5;
                yo = xo * m;
            }
        } else {
            if will_start != draw_start {
                xo = -x1d + 0.5;
                yo = xo * m;
            }
            if will_end != draw_end {
                xoe = -x2d + 0.5;
                yoe = xoe * m;
            }
        }
        let sx1 = snap_away(x1 + xo - 0.5);
        let sx2 = snap_away(x2 + xoe - 0.5);
        let sy1 = snap_away(y1 + yo - 0.5);
        let sy2 = snap_away(y2 + yoe - 0.5);
        xs = [sx1, sx2, sx2, sx1];
        ys = [sy1 - fw / 2, sy2 - fw / 2, sy2 + fw / 2, sy1 + fw / 2];
    } else {
        let m = dx / dy;
        let mut x2d = x2d;
        if x2d == -0.5 && dx < 0.0 {
            x2d = 0.5;
        }
        let draw_start = if x1d.abs() + y1d.abs() < 0.5 {
            true
        } else if sgn(-y1d) == sgn(dy) {
            false
        } else if sgn(x1d) != sgn(-dx) {
            true
        } else {
            let t = (x1 - x1.floor()) + y1d * m;
            t < 1.0 && t > 0.0
        };
        let draw_end = if x2d.abs() + y2d.abs() < 0.5 || sgn(-y2d) != sgn(dy) {
            false
        } else if sgn(x2d) == sgn(-dx) {
            true
        } else {
            let t = (x2 - x2.floor()) + y2d * m;
            (0.0..1.0).contains(&t)
        };
        let will_start = sgn(y1d) == sgn(dy);
        let will_end = sgn(-y2d) == sgn(dy) || y2d == 0.0;
        if dy > 0.0 {
            std::mem::swap(&mut x1, &mut x2);
            std::mem::swap(&mut y1, &mut y2);
            if will_start != draw_start {
                yoe = -y1d + 0.5;
                xoe = yoe * m;
            }
            if will_end != draw_end {
                yo = -y2d + 0.5;
                xo = yo * m;
            }
        } else {
            if will_start != draw_start {
                yo = -y1d - 0.5;
                xo = yo * m;
            }
            if will_end != draw_end {
                yoe = -y2d - 0.5;
                xoe = yoe * m;
            }
        }
        let sx1 = snap_away(x1 + xo - 0.5);
        let sx2 = snap_away(x2 + xoe - 0.5);
        let sy1 = snap_away(y1 + yo - 0.5);
        let sy2 = snap_away(y2 + yoe - 0.5);
        xs = [sx1 - fw / 2, sx2 - fw / 2, sx2 + fw / 2, sx1 + fw / 2];
        ys = [sy1, sy2, sy2, sy1];
    }
    Some((xs, ys))
}

/// Rasterizes the line from `a` to `b`, `width` pixels wide, coloured by `shading`
/// (flat or smooth; lines are always front-facing).
pub fn draw_line(target: &mut Target, a: &WinVertex, b: &WinVertex, width: f32, shading: &Shading) {
    let ok = |v: &WinVertex| v.is_finite() && v.x.abs() < MAX_COORD && v.y.abs() < MAX_COORD;
    if !ok(a) || !ok(b) || !width.is_finite() {
        return;
    }
    let Some((xs, ys)) = parallelogram(a, b, width.min(MAX_COORD)) else {
        return;
    };
    let edges: [Edge; 4] =
        std::array::from_fn(|i| Edge::new(xs[i], ys[i], xs[(i + 1) % 4], ys[(i + 1) % 4]));
    let Some(bounds) = pixel_bounds(&xs, &ys, &target.clip_rect()) else {
        return;
    };
    // Attributes are a function of the major-axis coordinate of the pixel centre only.
    let x_major = (a.x - b.x).abs() >= (a.y - b.y).abs();
    let (start, end) = if x_major { (a.x, b.x) } else { (a.y, b.y) };
    let (start, len) = (start as f64, (end - start) as f64);
    let param = |px: i64, py: i64| {
        let c = if x_major { px } else { py } as f64 + 0.5;
        (c - start) / len
    };
    let lerp = |t: f64, p: f32, q: f32| p as f64 + t * (q as f64 - p as f64);
    let (za, zb) = (a.z, b.z);
    let channel = |t: f64, q: f64, slot: usize| {
        let ca = a.attr[slot] * a.inv_w;
        let cb = b.attr[slot] * b.inv_w;
        lerp(t, ca, cb) / q
    };
    for_each_span(&edges, bounds, |py, x0, x1| {
        for px in x0..=x1 {
            let t = param(px, py);
            let i = target.index(px as i32, py as i32);
            if !target.depth_test(i, lerp(t, za, zb) as f32) {
                continue;
            }
            let c = match *shading {
                Shading::Flat(c) => c,
                Shading::Smooth { primary, secondary } => {
                    let q = lerp(t, a.inv_w, b.inv_w);
                    std::array::from_fn(|k| {
                        let mut c = channel(t, q, primary + k);
                        if let Some(s) = secondary {
                            c += channel(t, q, s + k);
                        }
                        unorm8(c as f32)
                    })
                }
                Shading::PerFragment(shade, count) => {
                    let q = lerp(t, a.inv_w, b.inv_w);
                    let mut attr = [0.0f32; crate::pipeline::viewport::MAX_ATTRS];
                    for (slot, v) in attr.iter_mut().enumerate().take(count) {
                        *v = channel(t, q, slot) as f32;
                    }
                    shade(&attr).map(unorm8)
                }
            };
            target.write_color(i, c);
        }
    });
}
