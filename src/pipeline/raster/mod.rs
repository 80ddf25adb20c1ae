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
    /// An edge inside of which no pixel lies (every edge function 0 or less): in place of
    /// the edges of a span set that has a mask (`Spans::mask`), which reads none.
    pub const NONE: Edge = Edge {
        dcdx: 0,
        dcdy: 0,
        c: 0,
    };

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
// Inlined: returned through memory, its four words were read back as two (perf put a
// tenth of the triangle loop's samples on that wait).
#[inline(always)]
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
    let (x0, x1) = centres(min_x, max_x, clip.x0, clip.x1);
    let (y0, y1) = centres(min_y, max_y, clip.y0, clip.y1);
    (x0 <= x1 && y0 <= y1).then_some((x0, x1, y0, y1))
}

/// The pixel centres (inclusive; empty when first > last) from fixed-point `min` to
/// `max`, cut to the clip range lo..hi. Centres sit at multiples of 256: the first at or
/// after the minimum, ceil(min / 256), the last at or before the maximum,
/// floor(max / 256) (an arithmetic shift floors).
#[inline(always)]
pub fn centres(min: i64, max: i64, lo: i32, hi: i32) -> (i64, i64) {
    (
        ((min + 255) >> 8).max(lo as i64),
        (max >> 8).min(hi as i64 - 1),
    )
}

/// The pixels a convex polygon covers within inclusive bounds, row by row.
///
/// A box of at most `SMALL_BOX` pixels is tested centre by centre when the spans are set
/// up (a finely tessellated mesh has many triangles that cover one centre or none, and
/// an empty mask lets them skip their attribute setup); a larger box has each row's run
/// solved from the edge functions. Both use the one definition, every edge function
/// positive at the centre, so they give the same pixels.
pub struct Spans<const N: usize> {
    edges: [Edge; N],
    bounds: (i64, i64, i64, i64),
    /// For a small box, bit `row · width + column` is set when that pixel is covered.
    mask: Option<u32>,
}

impl<const N: usize> Spans<N> {
    /// The spans of the polygon inside `edges` within `bounds`.
    // Inlined: a triangle's spans are then built where they are kept, and one found
    // empty drops them unbuilt (1.6% of sphere_tris_1's instructions).
    #[inline(always)]
    pub fn new(edges: [Edge; N], bounds: (i64, i64, i64, i64)) -> Spans<N> {
        let (x0, x1, y0, y1) = bounds;
        let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
        // (A match: through Option::or_else the stepped mask was called out of line, 3%
        // of the lecture scene's samples in the call.)
        let mask = match tiny_mask(&edges, x0, y0, w, h) {
            Some(m) => Some(m),
            None if w * h <= SMALL_BOX => Some(stepped_mask(&edges, x0, y0, w, h)),
            None => None,
        };
        Spans {
            edges,
            bounds,
            mask,
        }
    }

    /// Spans whose small-box mask (`mask`) is known already: `new`'s for the same edges
    /// and bounds (the sift keeps the mask and makes the edges again).
    #[inline(always)]
    pub fn from_parts(edges: [Edge; N], bounds: (i64, i64, i64, i64), mask: Option<u32>) -> Self {
        Spans {
            edges,
            bounds,
            mask,
        }
    }

    /// The inclusive pixel bounds (x0, x1, y0, y1).
    #[inline]
    pub fn bounds(&self) -> (i64, i64, i64, i64) {
        self.bounds
    }

    /// A small box's coverage mask (None for a larger box).
    #[inline]
    pub fn mask(&self) -> Option<u32> {
        self.mask
    }

    /// Whether no pixel is covered, when that is known without walking the rows (a small
    /// box); false otherwise.
    #[inline]
    pub fn known_empty(&self) -> bool {
        self.mask == Some(0)
    }

    /// Calls `span(py, x_first, x_last)` for each row's run of covered pixels, top row
    /// first.
    // Always inlined, with one call of `span` (so that the closure is inlined too): a
    // caller compiled for more CPU features (`triangle::draw_placed_native`) then has
    // them in its per-pixel code.
    #[inline(always)]
    pub fn for_each(&self, mut span: impl FnMut(i64, i64, i64)) {
        let (x0, x1, y0, y1) = self.bounds;
        // A small box's runs come from its mask; a larger one's are walked.
        let mut mask = self.mask.unwrap_or(0);
        let row_bits = (1u32 << (x1 - x0 + 1).min(31)) - 1;
        // (A loop: array::from_fn was compiled out of line, a twentieth of the lecture
        // scene's time in its calls and copies.)
        let mut walks = match self.edges.first() {
            Some(first) if self.mask.is_none() => {
                let mut walks = [EdgeWalk::new(first, x0, y0); N];
                for (w, e) in walks.iter_mut().zip(&self.edges).skip(1) {
                    *w = EdgeWalk::new(e, x0, y0);
                }
                Some(walks)
            }
            _ => None,
        };
        for py in y0..=y1 {
            let (lo, hi) = match &mut walks {
                Some(walks) => row_run(walks, x0, x1),
                None => {
                    // A convex polygon's centres on one row are contiguous: one run per
                    // row.
                    let bits = mask & row_bits;
                    mask >>= x1 - x0 + 1;
                    if bits == 0 {
                        continue;
                    }
                    let first = bits.trailing_zeros() as i64;
                    let last = 31 - bits.leading_zeros() as i64;
                    (x0 + first, x0 + last)
                }
            };
            if lo <= hi {
                span(py, lo, hi);
            }
        }
    }
}

/// The largest box `Spans` tests centre by centre (its mask has a bit per pixel).
const SMALL_BOX: i64 = 16;

/// The mask of `Spans` (bit `row · w + column`) for the box of w x h pixels from
/// (x0, y0), the edge functions stepped across it: the same integers as `Edge::at`.
// Always inlined: called, it cost the lecture scene 2% more instructions.
#[inline(always)]
fn stepped_mask<const N: usize>(edges: &[Edge; N], x0: i64, y0: i64, w: i64, h: i64) -> u32 {
    let mut mask = 0u32;
    let mut bit = 0;
    let mut row: [i64; N] = std::array::from_fn(|i| edges[i].at(x0, y0));
    for _ in 0..h {
        let mut f = row;
        for _ in 0..w {
            if f.iter().all(|&v| v > 0) {
                mask |= 1 << bit;
            }
            bit += 1;
            for (f, e) in f.iter_mut().zip(edges) {
                *f -= 256 * e.dcdx;
            }
        }
        for (r, e) in row.iter_mut().zip(edges) {
            *r += 256 * e.dcdy;
        }
    }
    mask
}

/// `stepped_mask` for a box of at most 2 x 2 pixels, the four centres' edge functions
/// written out (None for a larger box). A fine mesh's triangles mostly have such a box
/// (the benchmark sphere's cover 1-2 pixels): the stepped loop cost them ~160
/// instructions a call. The same integers as `Edge::at`, so the same pixels.
#[inline(always)]
fn tiny_mask<const N: usize>(edges: &[Edge; N], x0: i64, y0: i64, w: i64, h: i64) -> Option<u32> {
    if !(1..=2).contains(&w) || !(1..=2).contains(&h) {
        return None;
    }
    // Centres (0, 0), (1, 0), (0, 1) and (1, 1) of the box.
    let mut inside = [true; 4];
    for e in edges {
        let f = e.at(x0, y0);
        let (sx, sy) = (256 * e.dcdx, 256 * e.dcdy);
        inside[0] &= f > 0;
        inside[1] &= f - sx > 0;
        inside[2] &= f + sy > 0;
        inside[3] &= f - sx + sy > 0;
    }
    Some(box_mask(w, h, inside.map(u32::from)))
}

/// The mask of a box of w x h pixels, at most 2 x 2 (bit `row · w + column`), from
/// whether each of its four centres (0, 0), (1, 0), (0, 1), (1, 1) is covered (1 or 0;
/// those outside the box are ignored).
#[inline(always)]
pub fn box_mask(w: i64, h: i64, [a, b, c, d]: [u32; 4]) -> u32 {
    match (w, h) {
        (1, 1) => a,
        (2, 1) => a | b << 1,
        (1, 2) => a | c << 1,
        _ => a | b << 1 | c << 2 | d << 3,
    }
}

/// The run of the current row inside every edge (empty when lo > hi), within columns
/// x0..=x1, and steps the walks to the next row. Runs are solved exactly from the edge
/// functions: each edge's limit in a row is a floor division, carried from row to row as
/// a quotient and a remainder (the dividend grows by the same amount every row), so no
/// row divides.
#[inline(always)]
fn row_run<const N: usize>(walks: &mut [EdgeWalk; N], x0: i64, x1: i64) -> (i64, i64) {
    let mut lo = x0;
    let mut hi = x1;
    for w in walks {
        match w.side {
            Side::Upper => hi = hi.min(x0 + w.q),
            Side::Lower => lo = lo.max(x0 + w.q + 1),
            // A row where the edge function is constant: all inside or all outside.
            Side::Level => {
                if w.q <= 0 {
                    hi = lo - 1;
                }
            }
        }
        w.next_row();
    }
    (lo, hi)
}

/// Which limit an edge puts on a row's run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    /// The function falls along the row: the run ends at x0 + q.
    Upper,
    /// The function rises along the row: the run starts at x0 + q + 1.
    Lower,
    /// The function is constant along the row; `q` holds its value.
    Level,
}

/// One edge's limit on the rows of a box, row after row.
///
/// Along row py the function is f(px) = f(x0) − 256·dcdx·(px − x0), and it must stay
/// positive. With step = 256·dcdx:
/// - step > 0: f(x0) − step·k > 0 ⟺ k ≤ floor((f(x0) − 1) / step) (an f(x0) ≤ 0 gives
///   a negative limit, so an empty run);
/// - step < 0: f(x0) + |step|·k > 0 ⟺ k ≥ floor(−f(x0) / |step|) + 1.
///
/// The dividend, (f(x0) − 1) or −f(x0), changes by the same amount every row, so the
/// quotient `q` and remainder `r` of the floor division are updated by that amount's own
/// quotient and remainder, with one carry.
#[derive(Clone, Copy, Debug)]
struct EdgeWalk {
    side: Side,
    /// The floor quotient (or, for `Level`, the function's value).
    q: i64,
    /// The remainder, in 0..divisor.
    r: i64,
    /// The divisor, |step| (1 for `Level`).
    divisor: i64,
    /// The per-row change of the dividend, as a floor quotient and remainder.
    dq: i64,
    dr: i64,
}

impl EdgeWalk {
    fn new(e: &Edge, x0: i64, y0: i64) -> EdgeWalk {
        let f0 = e.at(x0, y0);
        let step = 256 * e.dcdx;
        let row = 256 * e.dcdy;
        let (side, dividend, divisor, per_row) = match step.signum() {
            1 => (Side::Upper, f0 - 1, step, row),
            -1 => (Side::Lower, -f0, -step, -row),
            _ => (Side::Level, f0, 1, row),
        };
        EdgeWalk {
            side,
            q: div_floor(dividend, divisor),
            r: dividend.rem_euclid(divisor),
            divisor,
            dq: div_floor(per_row, divisor),
            dr: per_row.rem_euclid(divisor),
        }
    }

    #[inline]
    fn next_row(&mut self) {
        self.q += self.dq;
        self.r += self.dr;
        if self.r >= self.divisor {
            self.r -= self.divisor;
            self.q += 1;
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

    /// The pixels `Spans` gives, checked against the row walk alone.
    fn covered<const N: usize>(edges: &[Edge; N], bounds: (i64, i64, i64, i64)) -> Vec<(i64, i64)> {
        let collect = |walk: bool| {
            let mut out = Vec::new();
            let push = |py, a, b| {
                for px in a..=b {
                    out.push((px, py));
                }
            };
            if walk {
                let walked = Spans {
                    edges: *edges,
                    bounds,
                    mask: None,
                };
                walked.for_each(push);
            } else {
                Spans::new(*edges, bounds).for_each(push);
            }
            out
        };
        let spans = collect(false);
        assert_eq!(spans, collect(true), "mask and walk differ");
        spans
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
            let edges: [Edge; 3] = std::array::from_fn(|i| {
                Edge::new(t[i].0, t[i].1, t[(i + 1) % 3].0, t[(i + 1) % 3].1)
            });
            let bounds = (-2, 14, -2, 14);
            let want = covered_by_definition(&edges, bounds);
            assert!(!want.is_empty());
            assert_eq!(covered(&edges, bounds), want);
        }
    }

    /// Every covered pixel by the definition: all edge functions positive at its centre.
    fn covered_by_definition<const N: usize>(
        edges: &[Edge; N],
        (x0, x1, y0, y1): (i64, i64, i64, i64),
    ) -> Vec<(i64, i64)> {
        let mut want = Vec::new();
        for py in y0..=y1 {
            for px in x0..=x1 {
                if edges.iter().all(|e| e.at(px, py) > 0) {
                    want.push((px, py));
                }
            }
        }
        want
    }

    #[test]
    fn spans_agree_with_the_definition_on_random_polygons() {
        // The small-box masks (2 x 2 and stepped) and the row walk with its row-to-row
        // carry against the per-pixel test, on random triangles and (possibly
        // non-convex) quadrilaterals: fine and coarse coordinates, axis-aligned edges
        // (a zero step), boxes reaching past the polygon, and negative coordinates.
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = |range: i64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % (2 * range as u64 + 1)) as i64 - range
        };
        // Covering triangles seen through the 2 x 2 mask, the stepped mask and the walk.
        let (mut tiny, mut masked, mut walked) = (0, 0, 0);
        for round in 0..8000 {
            // Boxes of one pixel to a few dozen, through the mask (up to 16 pixels,
            // mostly from the scales up to 300) and through the row walk.
            let scale = [3, 40, 150, 200, 250, 300, 700, 9000][round % 8];
            let mut p: [(i64, i64); 4] = std::array::from_fn(|_| (next(scale), next(scale)));
            // Flat and wide (up to 8 x 1 pixels), in a box without a margin: boxes of
            // 8 x 2 and the like, for the stepped mask.
            let flat = round % 9 == 4;
            if flat {
                p = std::array::from_fn(|_| (next(1000), next(100) + 256));
            }
            // Every third polygon's box has no margin either: boxes of 1 or 2 pixels a
            // side, for the 2 x 2 mask.
            let margin = if flat || round % 3 == 1 { 0 } else { 1 };
            if round % 5 == 0 {
                // An axis-aligned edge, horizontal or vertical.
                p[1].1 = p[0].1;
                p[2].0 = p[1].0;
            }
            let bounds = |n: usize| {
                let xs = p[..n].iter().map(|q| q.0);
                let ys = p[..n].iter().map(|q| q.1);
                let (lo, hi) = (xs.clone().min().unwrap(), xs.max().unwrap());
                let (bl, bh) = (ys.clone().min().unwrap(), ys.max().unwrap());
                (
                    (lo >> 8) - margin,
                    (hi >> 8) + margin,
                    (bl >> 8) - margin,
                    (bh >> 8) + margin,
                )
            };
            let tri: [Edge; 3] = std::array::from_fn(|i| {
                Edge::new(p[i].0, p[i].1, p[(i + 1) % 3].0, p[(i + 1) % 3].1)
            });
            let want = covered_by_definition(&tri, bounds(3));
            // Both masks against the definition wherever they apply (the 2 x 2 mask takes
            // the smallest boxes from the stepped loop, which still has the others).
            let (x0, x1, y0, y1) = bounds(3);
            let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
            let bits = |m: u32| {
                let mut v = Vec::new();
                for k in 0..w * h {
                    if m >> k & 1 == 1 {
                        v.push((x0 + k % w, y0 + k / w));
                    }
                }
                v
            };
            if w * h <= SMALL_BOX {
                assert_eq!(
                    bits(stepped_mask(&tri, x0, y0, w, h)),
                    want,
                    "stepped {p:?}"
                );
            }
            let two_by_two = tiny_mask(&tri, x0, y0, w, h);
            if let Some(m) = two_by_two {
                assert_eq!(bits(m), want, "2 x 2 {p:?}");
            }
            if !want.is_empty() {
                match Spans::new(tri, bounds(3)).mask {
                    _ if two_by_two.is_some() => tiny += 1,
                    Some(_) => masked += 1,
                    None => walked += 1,
                }
            }
            assert_eq!(covered(&tri, bounds(3)), want, "triangle {p:?}");
            let quad: [Edge; 4] = std::array::from_fn(|i| {
                Edge::new(p[i].0, p[i].1, p[(i + 1) % 4].0, p[(i + 1) % 4].1)
            });
            assert_eq!(
                covered(&quad, bounds(4)),
                covered_by_definition(&quad, bounds(4)),
                "quad {p:?}"
            );
        }
        // Each must have been tried on polygons that cover something.
        // (This seed gives 150, 726 and 733.)
        assert!(
            tiny > 100 && masked > 500 && walked > 500,
            "{tiny} {masked} {walked}"
        );
    }
}
