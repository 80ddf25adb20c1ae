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
//! - Attributes vary along the major axis only, perspective-correct for colours, with
//!   llvmpipe's float setup and the same per-pixel evaluation as triangles (verified bit
//!   for bit against Mesa on millions of pixels).

use super::triangle::{FloatPlane, Shading, ShadingPlanes};
use super::{Edge, MAX_COORD, Spans, pixel_bounds};
use crate::pipeline::fragment::{Target, unorm8x4};
use crate::pipeline::viewport::WinVertex;
use crate::pipeline::{Emulated, FusedMulAdd, Native};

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
// Inlined, into the FMA copy too: called out of line it was ~15% of a line's cost.
#[inline(always)]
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

/// The attribute planes of a line (`lp_setup_line.c`, 22.3.6): built from the first
/// vertex as submitted (the end-point swap of the edge setup does not apply), with the
/// gradient along the major axis only, in this float order.
struct LineSetup {
    gx: f32,
    gy: f32,
    ooa: f32,
    x1c: f32,
    y1c: f32,
}

impl LineSetup {
    fn new(a: &WinVertex, b: &WinVertex) -> LineSetup {
        let dx = a.x - b.x;
        let dy = a.y - b.y;
        let ooa = 1.0 / (dx * dx + dy * dy);
        let (gx, gy) = if dx.abs() >= dy.abs() {
            let m = dy / dx;
            (dx * (1.0 + m * m), 0.0)
        } else {
            let m = dx / dy;
            (0.0, dy * (1.0 + m * m))
        };
        LineSetup {
            gx,
            gy,
            ooa,
            x1c: a.x - 0.5,
            y1c: a.y - 0.5,
        }
    }

    /// The plane of values `a1` at the first vertex and `a2` at the second.
    fn plane(&self, a1: f32, a2: f32) -> FloatPlane {
        let da = a1 - a2;
        let dadx = (da * self.gx) * self.ooa;
        let dady = (da * self.gy) * self.ooa;
        FloatPlane {
            a0: a1 - (dadx * self.x1c + dady * self.y1c),
            dadx,
            dady,
        }
    }
}

/// Rasterizes the line from `a` to `b`, `width` pixels wide, coloured by `shading`
/// (flat or smooth; lines are always front-facing).
pub fn draw_line(target: &mut Target, a: &WinVertex, b: &WinVertex, width: f32, shading: &Shading) {
    match NATIVE_FMA.get() {
        Some(native) => native(target, a, b, width, shading),
        None => draw_line_with::<Emulated>(target, a, b, width, shading),
    }
}

/// `draw_line` for a CPU with fused multiply-add: the same code compiled with the
/// instruction, whose result is the emulation's (`crate::pipeline::fma`). A wire
/// teapot's lines were a third of a GLUT program's instructions with the emulation.
///
/// # Safety
/// Only on a CPU with FMA (running it elsewhere is undefined): `install_native_fma`'s
/// caller checks before it installs it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
pub fn draw_line_native(
    target: &mut Target,
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    shading: &Shading,
) {
    draw_line_with::<Native>(target, a, b, width, shading)
}

/// The signature of `draw_line`.
pub type DrawLine = for<'t, 'f, 'v, 's, 'a> fn(
    &'t mut Target<'f>,
    &'v WinVertex,
    &'v WinVertex,
    f32,
    &'s Shading<'a>,
);

/// The rasterizer `draw_line` uses instead of its portable one, once installed.
static NATIVE_FMA: std::sync::OnceLock<DrawLine> = std::sync::OnceLock::new();

/// Makes `draw_line` use `f`, a rasterizer that draws the pixels it would draw (the C
/// boundary installs `draw_line_native` where the CPU has FMA). The first installation
/// stays.
pub fn install_native_fma(f: DrawLine) {
    let _ = NATIVE_FMA.set(f);
}

/// The line rasterizer, with `F`'s fused multiply-add in the per-pixel evaluation of
/// the planes.
#[inline(always)]
fn draw_line_with<F: FusedMulAdd>(
    target: &mut Target,
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    shading: &Shading,
) {
    let ok = |v: &WinVertex| v.is_finite() && v.x.abs() < MAX_COORD && v.y.abs() < MAX_COORD;
    if !ok(a) || !ok(b) || !width.is_finite() {
        return;
    }
    let Some((xs, ys)) = parallelogram(a, b, width.min(MAX_COORD)) else {
        return;
    };
    // (Written out: array::from_fn was called out of line, ~80 instructions a line.)
    let edge = |i: usize, j: usize| Edge::new(xs[i], ys[i], xs[j], ys[j]);
    let edges: [Edge; 4] = [edge(0, 1), edge(1, 2), edge(2, 3), edge(3, 0)];
    let Some(bounds) = pixel_bounds(&xs, &ys, &target.clip_rect()) else {
        return;
    };
    if !target.owns_any_row(bounds.2, bounds.3) {
        return;
    }
    let setup = LineSetup::new(a, b);
    let z = setup.plane(a.z, b.z);
    let q = setup.plane(a.inv_w, b.inv_w);
    let channel = |slot: usize| setup.plane(a.attr[slot] * a.inv_w, b.attr[slot] * b.inv_w);
    if let Shading::Flat(_, cf) = *shading
        && !target.state.alpha_passes(cf[3])
    {
        return;
    }
    let mut colors = ShadingPlanes::new(shading, channel);
    let fog = target
        .state
        .fog
        .map(|f| (f, channel(crate::pipeline::slots::FOG)));
    Spans::new(edges, bounds).for_each(|py, x0, x1| {
        let Some(mut row) = target.row(py) else {
            return;
        };
        let fy = py as f32;
        for px in x0..=x1 {
            let fx = px as f32;
            let oow = 1.0 / q.at_with::<F>(fx, fy);
            let cf = colors.color_with::<F>(fx, fy, oow);
            let cf = match &fog {
                Some((f, p)) => f.apply(cf, p.at_with::<F>(fx, fy) * oow),
                None => cf,
            };
            let (c, a) = (unorm8x4(cf), cf[3]);
            let z = z.at_with::<F>(fx, fy) + 0.0;
            if !row.alpha_passes(a) || !row.stencil_depth_test(px as usize, z) {
                continue;
            }
            row.write_color(px as usize, c);
        }
    });
}
