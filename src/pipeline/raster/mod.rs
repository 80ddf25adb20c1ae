//! Rasterization: which pixels a primitive covers, and its attributes there.
//!
//! Coverage follows Mesa llvmpipe exactly (`lp_setup_tri.c`, `lp_setup_line.c`,
//! `lp_setup_point.c`, as of 22.3.6): positions are snapped to 1/256 pixel with the pixel
//! centre at the origin of each fixed-point cell, and a pixel is covered when every edge
//! function, evaluated in 64-bit integers at its centre, is positive, with a +1 bias on one
//! side that makes shared edges belong to exactly one primitive. Rather than testing every
//! pixel, each row's covered run is solved from the edge functions exactly, so the inner
//! loops walk only covered pixels.

pub mod line;
pub mod point;
pub mod triangle;

use crate::framebuffer::PixelRect;

/// Positions beyond this many pixels from the origin are not rasterized: clipping keeps
/// every vertex within the viewport, so only an absurd viewport offset gets here, and the
/// limit keeps all fixed-point products inside 64 bits.
pub const MAX_COORD: f32 = (1 << 21) as f32;

/// One edge of a convex polygon in 24.8 fixed point: inside where
/// `c − dcdx·X + dcdy·Y > 0` at the fixed-point pixel centre (X, Y) = (256·px, 256·py).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Change of the function per fixed-point step in x (negated).
    pub dcdx: i64,
    /// Change of the function per fixed-point step in y.
    pub dcdy: i64,
    /// The constant, fill-rule bias included.
    pub c: i64,
}

impl Edge {
    /// The edge from (xa, ya) to (xb, yb), oriented so that the inside of a polygon wound
    /// like llvmpipe's is positive, with the bias of its "bottom edge rule" (OSMesa's
    /// framebuffer is y-down, so llvmpipe sets bottom_edge_rule).
    pub fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Edge {
        let dcdx = ya - yb;
        let dcdy = xa - xb;
        let mut c = dcdx * xa - dcdy * ya;
        if dcdx < 0 || (dcdx == 0 && dcdy < 0) {
            c += 1;
        }
        Edge { dcdx, dcdy, c }
    }

    /// The edge function at pixel (px, py).
    #[inline]
    pub fn at(&self, px: i64, py: i64) -> i64 {
        self.c - self.dcdx * (px * 256) + self.dcdy * (py * 256)
    }
}

/// Floor division for a positive divisor.
#[inline]
fn div_floor(a: i64, b: i64) -> i64 {
    debug_assert!(b > 0);
    a.div_euclid(b)
}

/// The pixel rectangle (inclusive bounds) spanned by fixed-point coordinates, cut by `clip`.
pub fn pixel_bounds<const N: usize>(
    xs: &[i64; N],
    ys: &[i64; N],
    clip: &PixelRect,
) -> Option<(i64, i64, i64, i64)> {
    let (mut min_x, mut max_x, mut min_y, mut max_y) = (xs[0], xs[0], ys[0], ys[0]);
    for i in 1..N {
        min_x = min_x.min(xs[i]);
        max_x = max_x.max(xs[i]);
        min_y = min_y.min(ys[i]);
        max_y = max_y.max(ys[i]);
    }
    // Pixel centres sit at multiples of 256: the first centre at or after the minimum,
    // ceil(min / 256), and the last at or before the maximum, floor(max / 256) (an
    // arithmetic shift floors).
    let x0 = ((min_x + 255) >> 8).max(clip.x0 as i64);
    let x1 = (max_x >> 8).min(clip.x1 as i64 - 1);
    let y0 = ((min_y + 255) >> 8).max(clip.y0 as i64);
    let y1 = (max_y >> 8).min(clip.y1 as i64 - 1);
    (x0 <= x1 && y0 <= y1).then_some((x0, x1, y0, y1))
}

/// Whether a box of at most `SMALL_BOX` pixels holds a pixel centre inside every edge,
/// tested centre by centre. The same test as `for_each_span`'s (every edge function
/// positive), so when it says no, no span would be found: a finely tessellated mesh
/// has many triangles that cover no centre, and this lets them skip their setup.
pub fn small_box_covers_nothing(edges: &[Edge], bounds: (i64, i64, i64, i64)) -> bool {
    let (x0, x1, y0, y1) = bounds;
    if (x1 - x0 + 1) * (y1 - y0 + 1) > SMALL_BOX {
        return false;
    }
    for py in y0..=y1 {
        for px in x0..=x1 {
            if edges.iter().all(|e| e.at(px, py) > 0) {
                return false;
            }
        }
    }
    true
}

/// The largest box `small_box_covers_nothing` tests.
const SMALL_BOX: i64 = 16;

/// Calls `span(py, x_first, x_last)` for each row's run of pixels inside every edge,
/// within the inclusive bounds. Runs are solved exactly from the edge functions.
pub fn for_each_span(
    edges: &[Edge],
    bounds: (i64, i64, i64, i64),
    mut span: impl FnMut(i64, i64, i64),
) {
    let (x0, x1, y0, y1) = bounds;
    for py in y0..=y1 {
        let mut lo = x0;
        let mut hi = x1;
        for e in edges {
            // Along the row the function is f(px) = f(x0) − 256·dcdx·(px − x0) and must
            // stay > 0.
            let f0 = e.at(x0, py);
            let step = 256 * e.dcdx;
            if step == 0 {
                if f0 <= 0 {
                    hi = lo - 1;
                    break;
                }
            } else if step > 0 {
                // f0 − step·k > 0  ⟺  k ≤ floor((f0 − 1) / step)
                if f0 <= 0 {
                    hi = lo - 1;
                    break;
                }
                hi = hi.min(x0 + div_floor(f0 - 1, step));
            } else {
                // f0 + |step|·k > 0  ⟺  k ≥ floor(−f0 / |step|) + 1
                lo = lo.max(x0 + div_floor(-f0, -step) + 1);
            }
        }
        if lo <= hi {
            span(py, lo, hi);
        }
    }
}

/// An attribute's plane over the window, in double precision: the value at pixel centre
/// (px, py) is `base + dx·px + dy·py`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Plane {
    /// The value at the centre of pixel (0, 0).
    pub base: f64,
    /// Change per pixel in x.
    pub dx: f64,
    /// Change per pixel in y.
    pub dy: f64,
}

impl Plane {
    /// A constant.
    pub fn constant(v: f64) -> Plane {
        Plane {
            base: v,
            dx: 0.0,
            dy: 0.0,
        }
    }

    /// The value at pixel (px, py).
    #[inline]
    pub fn at(&self, px: i64, py: i64) -> f64 {
        self.base + self.dx * px as f64 + self.dy * py as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covered(edges: &[Edge], bounds: (i64, i64, i64, i64)) -> Vec<(i64, i64)> {
        let mut out = Vec::new();
        for_each_span(edges, bounds, |py, a, b| {
            for px in a..=b {
                out.push((px, py));
            }
        });
        out
    }

    #[test]
    fn spans_agree_with_testing_every_pixel() {
        // A few triangles with awkward slopes, compared with the per-pixel definition.
        let tris: [[(i64, i64); 3]; 3] = [
            [(0, 0), (2560, 700), (300, 2900)],
            [(-100, 5), (3000, 3000), (2999, -7)],
            [(128, 128), (129, 3000), (3000, 129)],
        ];
        for t in tris {
            let mut t = t;
            let area =
                (t[0].0 - t[1].0) * (t[2].1 - t[0].1) - (t[2].0 - t[0].0) * (t[0].1 - t[1].1);
            if area < 0 {
                t.swap(0, 1);
            }
            let edges: Vec<Edge> = (0..3)
                .map(|i| Edge::new(t[i].0, t[i].1, t[(i + 1) % 3].0, t[(i + 1) % 3].1))
                .collect();
            let bounds = (-2, 14, -2, 14);
            let mut want = Vec::new();
            for py in -2..=14 {
                for px in -2..=14 {
                    if edges.iter().all(|e| e.at(px, py) > 0) {
                        want.push((px, py));
                    }
                }
            }
            assert!(!want.is_empty());
            assert_eq!(covered(&edges, bounds), want);
        }
    }
}
