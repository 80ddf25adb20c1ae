//! Triangles: llvmpipe's fixed-point coverage, its float attribute setup, and per-pixel
//! evaluation in its float arithmetic.
//!
//! Coverage: X = round_half_even((x − 0.5)·256) in float, as llvmpipe's SSE setup snaps
//! (`calc_fixed_position`); triangles of zero fixed-point area are dropped even when they
//! would not be culled; a negative area swaps v0 and v1 (last-vertex provoking).
//!
//! Attributes (verified bit for bit against Mesa 22.3.6 on millions of pixels): each is a
//! plane a(px, py) = A0 + dadx·px + dady·py set up in float from the unsnapped positions in
//! the swapped order, with 1/area a true division and no fused operations
//! (`lp_state_setup.c`); per pixel, at integer storage coordinates, the plane is evaluated
//! as fma(dady, py, fma(dadx, px, A0)) (`lp_bld_interp.c`). Colours are perspective
//! correct: the planes hold c/w, and the colour is (c/w)·(1/(1/w)), with the reciprocal a
//! true division. Depth is a plane of window z, evaluated the same way.

use super::{Edge, MAX_COORD, Spans, box_mask, centres};
use crate::enums::{CullFaceMode, DepthFunc};
use crate::framebuffer::PixelRect;
use crate::pipeline::fragment::{PLAIN_DEPTH_MAX, Target, quantize_depth, unorm8x4};
use crate::pipeline::viewport::{MAX_ATTRS, WinVertex};
use crate::pipeline::{Emulated, FusedMulAdd, Native, PolygonOffset};

/// Twice the signed area of the snapped triangle, in the orientation llvmpipe uses:
/// positive for a triangle wound counter-clockwise in GL window coordinates.
#[inline]
pub fn fixed_area(x: &[i64; 3], y: &[i64; 3]) -> i64 {
    (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1])
}

/// An attribute plane in float: value A0 + dadx·px + dady·py at pixel (px, py).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloatPlane {
    /// The value at pixel (0, 0)'s centre.
    pub a0: f32,
    /// Change per pixel in x.
    pub dadx: f32,
    /// Change per pixel in y.
    pub dady: f32,
}

impl FloatPlane {
    /// Whether the plane has the same value everywhere.
    #[inline]
    pub fn is_constant(&self) -> bool {
        self.dadx == 0.0 && self.dady == 0.0
    }

    /// The value at pixel (px, py), as llvmpipe's fragment code evaluates it.
    #[inline]
    pub fn at(&self, px: f32, py: f32) -> f32 {
        self.at_with::<Emulated>(px, py)
    }

    /// `at` with the fused multiply-add of `F`.
    #[inline(always)]
    pub fn at_with<F: FusedMulAdd>(&self, px: f32, py: f32) -> f32 {
        F::fma(self.dady, py, F::fma(self.dadx, px, self.a0))
    }
}

/// The window z of a triangle's fragments: its plane plus the polygon offset.
pub struct DepthPlane {
    plane: FloatPlane,
    offset: f32,
}

impl DepthPlane {
    #[inline(always)]
    fn at<F: FusedMulAdd>(&self, px: f32, py: f32) -> f32 {
        self.plane.at_with::<F>(px, py) + self.offset
    }
}

/// The per-triangle constants of the attribute setup.
#[derive(Clone, Copy, Debug)]
pub struct PlaneSetup {
    x0c: f32,
    y0c: f32,
    dx01o: f32,
    dy01o: f32,
    dx20o: f32,
    dy20o: f32,
}

impl PlaneSetup {
    /// The setup of a triangle whose (already reordered) window positions are `v`.
    pub fn new(v: [&WinVertex; 3]) -> PlaneSetup {
        let dx01 = v[0].x - v[1].x;
        let dy01 = v[0].y - v[1].y;
        let dx20 = v[2].x - v[0].x;
        let dy20 = v[2].y - v[0].y;
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0 / (e - f);
        PlaneSetup {
            x0c: v[0].x - 0.5,
            y0c: v[0].y - 0.5,
            dx01o: dx01 * ooa,
            dy01o: dy01 * ooa,
            dx20o: dx20 * ooa,
            dy20o: dy20 * ooa,
        }
    }

    /// The planes of the four attribute slots from `slot` on, each over w (`w` holds the
    /// vertices' 1/w): a colour's perspective-correct planes.
    #[inline(always)]
    fn channels(&self, v: [&WinVertex; 3], w: [f32; 3], slot: usize) -> [FloatPlane; 4] {
        [
            self.channel(v, w, slot),
            self.channel(v, w, slot + 1),
            self.channel(v, w, slot + 2),
            self.channel(v, w, slot + 3),
        ]
    }

    /// The plane of attribute slot `s` over w.
    #[inline(always)]
    fn channel(&self, v: [&WinVertex; 3], w: [f32; 3], s: usize) -> FloatPlane {
        self.plane([
            v[0].attr[s] * w[0],
            v[1].attr[s] * w[1],
            v[2].attr[s] * w[2],
        ])
    }

    /// The plane through the values `a` at the three vertices.
    #[inline(always)]
    pub fn plane(&self, a: [f32; 3]) -> FloatPlane {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20o - da20 * self.dy01o;
        let dady = da20 * self.dx01o - da01 * self.dx20o;
        let a0 = a[0] - (dadx * self.x0c + dady * self.y0c);
        FloatPlane { a0, dadx, dady }
    }
}

/// How a triangle's fragments get their colour, for one facing.
pub enum Shading<'a> {
    /// One colour for every fragment (flat shading), in 8 bits and as it was before the
    /// conversion (for the alpha test and fog).
    Flat([u8; 4], [f32; 4]),
    /// The colour in attribute slots `primary..primary + 4`, plus the secondary colour in
    /// `secondary..secondary + 4` if given, interpolated perspective-correctly.
    Smooth {
        /// The first slot of the primary colour.
        primary: usize,
        /// The first slot of the secondary colour.
        secondary: Option<usize>,
    },
    /// The colour computed per fragment from the interpolated attributes.
    PerFragment(&'a dyn Fn(&[f32; MAX_ATTRS]) -> [f32; 4], usize),
}

/// The planes a shading interpolates and the float colour they give at a pixel: the
/// general per-pixel path, shared by lines, fogged triangles and per-fragment (Phong)
/// shading (flat and smooth unfogged triangles keep their constant-colour shortcuts).
pub struct ShadingPlanes<'s, 'a> {
    shading: &'s Shading<'a>,
    /// The first `count` hold the planes (a fixed array: no allocation per primitive).
    planes: [FloatPlane; MAX_ATTRS],
    count: usize,
    attr: [f32; MAX_ATTRS],
}

impl<'s, 'a> ShadingPlanes<'s, 'a> {
    /// The planes `shading` needs, each built by `channel` from an attribute slot.
    pub fn new(shading: &'s Shading<'a>, channel: impl Fn(usize) -> FloatPlane) -> Self {
        let mut planes = [FloatPlane::default(); MAX_ATTRS];
        let count = match *shading {
            Shading::Flat(..) => 0,
            Shading::Smooth { primary, secondary } => {
                // (Loops over fixed ranges: through a chained iterator, building the planes
                // was a fifth of a wire teapot's line drawing.)
                for (k, p) in planes[..4].iter_mut().enumerate() {
                    *p = channel(primary + k);
                }
                match secondary {
                    Some(s) => {
                        for (k, p) in planes[4..8].iter_mut().enumerate() {
                            *p = channel(s + k);
                        }
                        8
                    }
                    None => 4,
                }
            }
            Shading::PerFragment(_, count) => {
                let count = count.min(MAX_ATTRS);
                for (slot, p) in planes[..count].iter_mut().enumerate() {
                    *p = channel(slot);
                }
                count
            }
        };
        ShadingPlanes {
            shading,
            planes,
            count,
            attr: [0.0; MAX_ATTRS],
        }
    }

    /// The colour at pixel (fx, fy), where the perspective factor 1/(1/w) is `oow`.
    #[inline]
    pub fn color(&mut self, fx: f32, fy: f32, oow: f32) -> [f32; 4] {
        self.color_with::<Emulated>(fx, fy, oow)
    }

    /// `color` with the fused multiply-add of `F` (inlined whole, so that a caller
    /// compiled for FMA has it per pixel).
    #[inline(always)]
    pub fn color_with<F: FusedMulAdd>(&mut self, fx: f32, fy: f32, oow: f32) -> [f32; 4] {
        match *self.shading {
            Shading::Flat(_, cf) => cf,
            Shading::Smooth { secondary, .. } => {
                let c = channels_at::<F>(&self.planes[..4], fx, fy, oow);
                if secondary.is_some() {
                    let s = channels_at::<F>(&self.planes[4..8], fx, fy, oow);
                    [c[0] + s[0], c[1] + s[1], c[2] + s[2], c[3] + s[3]]
                } else {
                    c
                }
            }
            Shading::PerFragment(shade, _) => {
                for (a, p) in self.attr.iter_mut().zip(&self.planes[..self.count]) {
                    *a = p.at_with::<F>(fx, fy) * oow;
                }
                shade(&self.attr)
            }
        }
    }
}

/// Four colour channels at pixel (fx, fy), each plane's value times the perspective
/// factor `oow`; written out, as it runs per pixel and the generic array builders are
/// not always inlined.
#[inline(always)]
fn channels_at<F: FusedMulAdd>(p: &[FloatPlane], fx: f32, fy: f32, oow: f32) -> [f32; 4] {
    [
        p[0].at_with::<F>(fx, fy) * oow,
        p[1].at_with::<F>(fx, fy) * oow,
        p[2].at_with::<F>(fx, fy) * oow,
        p[3].at_with::<F>(fx, fy) * oow,
    ]
}

/// A smooth triangle's colour: the planes of 1/w and of the colour channels over w.
pub struct SmoothColor {
    q: FloatPlane,
    prim: [FloatPlane; 4],
    sec: Option<[FloatPlane; 4]>,
}

impl SmoothColor {
    /// The colour at pixel (fx, fy) in 8 bits, and its alpha before the conversion.
    // Per pixel, and inlined into callers compiled for FMA (a closure was not).
    #[inline(always)]
    fn at<F: FusedMulAdd>(&self, fx: f32, fy: f32) -> ([u8; 4], f32) {
        let oow = 1.0 / self.q.at_with::<F>(fx, fy);
        let p = channels_at::<F>(&self.prim, fx, fy, oow);
        let c = match &self.sec {
            Some(sec) => {
                let s = channels_at::<F>(sec, fx, fy, oow);
                [p[0] + s[0], p[1] + s[1], p[2] + s[2], p[3] + s[3]]
            }
            None => p,
        };
        (unorm8x4(c), c[3])
    }
}

/// What decides a triangle's facing and its fate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Faces {
    /// GL_CULL_FACE's mode, when culling is enabled.
    pub cull: Option<CullFaceMode>,
    /// GL_FRONT_FACE is GL_CCW.
    pub front_ccw: bool,
}

impl Faces {
    /// Whether a triangle with counter-clockwise (GL window coordinates) winding `ccw` is
    /// front-facing, and whether it survives culling.
    pub fn classify(&self, ccw: bool) -> (bool, bool) {
        let front = ccw == self.front_ccw;
        let culled = match self.cull {
            None => false,
            Some(CullFaceMode::Front) => front,
            Some(CullFaceMode::Back) => !front,
            Some(CullFaceMode::FrontAndBack) => true,
        };
        (front, !culled)
    }
}

/// llvmpipe's polygon offset of a filled triangle (`lp_do_offset_tri`), from the
/// reordered vertices: factor × the larger depth slope plus units, added to each
/// fragment's interpolated z.
fn fill_offset(v: [&WinVertex; 3], o: &PolygonOffset) -> f32 {
    let (dx01, dy01, dz01) = (v[0].x - v[1].x, v[0].y - v[1].y, v[0].z - v[1].z);
    let (dx20, dy20, dz20) = (v[2].x - v[0].x, v[2].y - v[0].y, v[2].z - v[0].z);
    let ooa = 1.0 / (dx01 * dy20 - dy01 * dx20);
    let dzdx = ((dz20 * dy01 - dy20 * dz01) * ooa).abs();
    let dzdy = ((dx20 * dz01 - dz20 * dx01) * ooa).abs();
    // An unordered comparison: NaN picks dzdx.
    let max = if dzdx > dzdy || dzdx.is_nan() || dzdy.is_nan() {
        dzdx
    } else {
        dzdy
    };
    o.units + max * o.factor
}

/// A triangle snapped to llvmpipe's fixed point whose pixel box (cut by the clip
/// rectangle) is not empty and holds a row the target owns: the checks that drop most
/// of a fine mesh's triangles, made before their shadings are.
#[derive(Clone, Copy, Debug)]
pub struct Placed {
    x: [i64; 3],
    y: [i64; 3],
    bounds: (i64, i64, i64, i64),
}

impl Placed {
    /// The placement of the triangle `v` in `target`, or None when it can write no
    /// pixel there (a position not finite or too large, a zero area, no pixel centre in
    /// its box, or none of the box's rows owned by the target).
    #[inline]
    pub fn new(target: &Target, v: [&WinVertex; 3]) -> Option<Placed> {
        Placed::from_fixed(target, [fixed(v[0])?, fixed(v[1])?, fixed(v[2])?])
    }

    /// `new` for vertices snapped already (by `fixed`). The rows come first: with
    /// several threads, most triangles are another thread's.
    #[inline(always)]
    pub fn from_fixed(target: &Target, f: [[i32; 2]; 3]) -> Option<Placed> {
        Placed::in_rect(target.clip_rect(), f, |y0, y1| {
            target.is_whole() || target.owns_any_row(y0, y1)
        })
    }

    /// `from_fixed` in the clip rectangle `clip`, for a target that owns some of the
    /// rows y0..=y1 when `owns(y0, y1)`.
    #[inline(always)]
    pub fn in_rect(
        clip: PixelRect,
        f: [[i32; 2]; 3],
        owns: impl Fn(i64, i64) -> bool,
    ) -> Option<Placed> {
        let y = [f[0][1] as i64, f[1][1] as i64, f[2][1] as i64];
        // The box of `pixel_bounds`, rows first.
        let (y0, y1) = centres(
            y[0].min(y[1]).min(y[2]),
            y[0].max(y[1]).max(y[2]),
            clip.y0,
            clip.y1,
        );
        if y0 > y1 || !owns(y0, y1) {
            return None;
        }
        let x = [f[0][0] as i64, f[1][0] as i64, f[2][0] as i64];
        // Triangles of zero fixed-point area are dropped (whatever their box).
        if fixed_area(&x, &y) == 0 {
            return None;
        }
        let (x0, x1) = centres(
            x[0].min(x[1]).min(x[2]),
            x[0].max(x[1]).max(x[2]),
            clip.x0,
            clip.x1,
        );
        (x0 <= x1).then_some(Placed {
            x,
            y,
            bounds: (x0, x1, y0, y1),
        })
    }
}

/// A placed triangle that covers at least one pixel centre (or whose coverage is only
/// known row by row, for a large box) and survives culling: its facing, whether its
/// first two vertices swap places (llvmpipe's order for a negative area), and its spans.
/// Decided before the triangle's shadings are made: most triangles of a fine mesh stop
/// here.
pub struct Covered {
    front: bool,
    swap: bool,
    spans: Spans<3>,
}

impl Covered {
    /// The coverage of `placed` under `faces`, or None when it is culled, of zero area,
    /// or known to cover no pixel centre.
    // Always inlined: left to LLVM, it was called out of line from one of the two copies
    // of `draw_shaded`, and built its spans in memory (7% of sphere_strip_1's
    // instructions).
    #[inline(always)]
    pub fn new(placed: &Placed, faces: &Faces) -> Option<Covered> {
        let Placed {
            mut x,
            mut y,
            bounds,
        } = *placed;
        let area = fixed_area(&x, &y);
        if area == 0 {
            // (Placed::from_fixed drops these already: checked again here, where a zero
            // area would otherwise be taken as clockwise.)
            return None;
        }
        let (front, visible) = faces.classify(area > 0);
        if !visible {
            return None;
        }
        let swap = area < 0;
        if swap {
            // One orientation for the edge functions and, as in llvmpipe, for the
            // attribute setup too (the pixel box does not depend on the order).
            x.swap(0, 1);
            y.swap(0, 1);
        }
        let spans = Spans::new(
            [
                Edge::new(x[0], y[0], x[1], y[1]),
                Edge::new(x[1], y[1], x[2], y[2]),
                Edge::new(x[2], y[2], x[0], y[0]),
            ],
            bounds,
        );
        (!spans.known_empty()).then_some(Covered { front, swap, spans })
    }
}

/// What the sift (`pipeline::sift`) keeps of a covered triangle: its pixel box, a small
/// box's mask, its facing and vertex order. Its edges are made again from the snapped
/// vertices when it is drawn (three `Edge::new`, cheaper than keeping 72 bytes).
#[derive(Clone, Copy, Debug, Default)]
pub struct Kept {
    /// The pixel box, x0, x1, y0, y1 (inclusive).
    pub bounds: [i32; 4],
    /// A small box's mask (`Spans::mask`).
    mask: Option<u32>,
    front: bool,
    swap: bool,
}

impl Covered {
    /// What the sift keeps of it.
    #[inline(always)]
    pub fn kept(&self) -> Kept {
        let (x0, x1, y0, y1) = self.spans.bounds();
        Kept {
            // (The box lies inside the clip rectangle, whose bounds are i32.)
            bounds: [x0 as i32, x1 as i32, y0 as i32, y1 as i32],
            mask: self.spans.mask(),
            front: self.front,
            swap: self.swap,
        }
    }

    /// The coverage `kept` came from, of the triangle snapped to `f()` (in the order it
    /// was placed in; asked for only where the coverage has edges).
    #[inline(always)]
    pub fn from_kept(k: &Kept, f: impl FnOnce() -> [[i32; 2]; 3]) -> Covered {
        let [x0, x1, y0, y1] = k.bounds.map(i64::from);
        // A small box's mask is its coverage: its spans never read the edges (nor does
        // the drawing, which walks the mask), so they are not set up (a sphere's tiny
        // triangles spent ~35 instructions each on them, and ~15 on their positions).
        let edges = match k.mask {
            Some(_) => [Edge::NONE; 3],
            None => {
                let f = f();
                let mut x = [f[0][0] as i64, f[1][0] as i64, f[2][0] as i64];
                let mut y = [f[0][1] as i64, f[1][1] as i64, f[2][1] as i64];
                if k.swap {
                    x.swap(0, 1);
                    y.swap(0, 1);
                }
                [
                    Edge::new(x[0], y[0], x[1], y[1]),
                    Edge::new(x[1], y[1], x[2], y[2]),
                    Edge::new(x[2], y[2], x[0], y[0]),
                ]
            }
        };
        let spans = Spans::from_parts(edges, (x0, x1, y0, y1), k.mask);
        Covered {
            front: k.front,
            swap: k.swap,
            spans,
        }
    }
}

/// How many triangles `place_lanes` places at once: eight f64 lanes, two AVX2 registers
/// or one AVX-512 register (each call an indirect one through an installed kernel).
pub const PLACE_LANES: usize = 8;

/// Snapped positions of up to PLACE_LANES triangles inside the view volume, in the
/// order they were assembled: `x[vertex][lane]`, `y[vertex][lane]`.
#[derive(Clone, Copy, Debug, Default)]
pub struct LanePositions {
    /// Fixed-point x of each vertex of each lane.
    pub x: [[i32; PLACE_LANES]; 3],
    /// Fixed-point y.
    pub y: [[i32; PLACE_LANES]; 3],
}

/// What `place_lanes` found of one triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LanePlace {
    /// It writes no pixel: its box (within the clip rectangle) holds no pixel centre;
    /// or, in the lanes' exact range, its area is zero; or its box is at most 2 x 2
    /// pixels, in the exact range, and it covers none of the box's centres.
    Empty,
    /// Its box is at most 2 x 2 pixels and it covers a centre of it: it is placed, with
    /// its area's sign (positive is counter-clockwise in storage orientation,
    /// `fixed_area`), box and mask (not empty).
    Tiny {
        /// Whether its fixed-point area is positive.
        ccw: bool,
        /// Its pixel box, x0, x1, y0, y1 (inclusive).
        bounds: [i32; 4],
        /// Bit `row · width + column` for each covered centre of the box.
        mask: u32,
    },
    /// A larger box, or positions beyond the lanes' exact range: `Placed` and
    /// `Covered` decide.
    Scalar,
}

/// What `place_lanes` found of PLACE_LANES triangles: each lane's place, and which are
/// not empty (so that the caller walks those alone: most of the benchmark sphere's
/// lanes are empty).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LanePlaces {
    /// Each lane's place.
    pub places: [LanePlace; PLACE_LANES],
    /// Bit l set where lane l's place is not `LanePlace::Empty`.
    pub live: u32,
}

/// Lanes whose every snapped coordinate lies within ±EXACT_LANE (4096 pixels) are
/// placed in f64: every product and sum of the area and the edge functions stays below
/// 2^44, exact. Any other lane is left to the scalar placement (its f64 area could round
/// to zero: products of coordinates of 2^29 reach 2^60).
const EXACT_LANE: i32 = 1 << 20;

/// `Placed::in_rect` (every row owned) and `Covered::new`'s spans for PLACE_LANES
/// triangles at once, the edge functions of a box of at most 2 x 2 pixels evaluated in
/// f64 lanes (exact: see EXACT_LANE), so the same integers as `Edge::at` and the same
/// pixels. The facing and culling are left to the caller (`Kept::tiny`).
pub fn place_lanes(clip: PixelRect, p: &LanePositions) -> LanePlaces {
    match NATIVE_PLACE.get() {
        Some(native) => native(clip, p),
        None => place_lanes_with(clip, p, corners_portable),
    }
}

/// `place_lanes` with the edge functions in AVX2 registers.
///
/// # Safety
/// Only on a CPU with AVX2 (running it elsewhere is undefined): `install_native_place`'s
/// caller checks before it installs it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
pub fn place_lanes_native(clip: PixelRect, p: &LanePositions) -> LanePlaces {
    place_lanes_with(clip, p, |i| corners_avx2(i))
}

/// `place_lanes_native` compiled for AVX-512 as well: the same operations, with 32
/// vector registers instead of 16 (so fewer spills).
///
/// # Safety
/// Only on a CPU with AVX2, AVX-512F and AVX-512VL: `install_native_place`'s caller
/// checks.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512vl")]
pub fn place_lanes_avx512(clip: PixelRect, p: &LanePositions) -> LanePlaces {
    place_lanes_with(clip, p, |i| corners_avx512(i))
}

/// The signature of `place_lanes`.
pub type PlaceLanesFn = fn(PixelRect, &LanePositions) -> LanePlaces;

/// The kernel `place_lanes` uses instead of its portable one, once installed.
static NATIVE_PLACE: std::sync::OnceLock<PlaceLanesFn> = std::sync::OnceLock::new();

/// Makes `place_lanes` use `f`, which places as it does (the C boundary installs
/// `place_lanes_native` where the CPU has AVX2, `place_lanes_avx512` where it has
/// AVX-512 too). The first installation stays.
pub fn install_native_place(f: PlaceLanesFn) {
    let _ = NATIVE_PLACE.set(f);
}

/// What the f64 part of `place_lanes` finds, a bit per lane in each: which lanes have a
/// positive and which a zero area, and for each of the box's four centres (0, 0),
/// (1, 0), (0, 1), (1, 1), which lanes cover it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Corners {
    ccw: u32,
    zero: u32,
    covered: [u32; 4],
}

/// The snapped positions as f64 lanes (exact: i32), and each box's first centre in
/// fixed point.
type LaneInput<'a> = (&'a LanePositions, [i32; PLACE_LANES], [i32; PLACE_LANES]);

#[inline(always)]
fn place_lanes_with(
    clip: PixelRect,
    p: &LanePositions,
    corners: impl Fn(LaneInput) -> Corners,
) -> LanePlaces {
    const L: usize = PLACE_LANES;
    let (x, y) = (&p.x, &p.y);
    // The pixel box (`centres`), in i32: the coordinates are below 2^29 (MAX_COORD).
    let (mut bx0, mut bx1, mut by0, mut by1) = ([0i32; L], [0i32; L], [0i32; L], [0i32; L]);
    let mut exact = [true; L];
    for l in 0..L {
        let (xa, xb, xc) = (x[0][l], x[1][l], x[2][l]);
        let (ya, yb, yc) = (y[0][l], y[1][l], y[2][l]);
        bx0[l] = ((xa.min(xb).min(xc) + 255) >> 8).max(clip.x0);
        bx1[l] = (xa.max(xb).max(xc) >> 8).min(clip.x1 - 1);
        by0[l] = ((ya.min(yb).min(yc) + 255) >> 8).max(clip.y0);
        by1[l] = (ya.max(yb).max(yc) >> 8).min(clip.y1 - 1);
        let m = xa
            .abs()
            .max(xb.abs())
            .max(xc.abs())
            .max(ya.abs())
            .max(yb.abs())
            .max(yc.abs());
        exact[l] = m < EXACT_LANE;
    }
    // (bx0 · 256 stays inside i32: bx0 is at most the larger of 2^21, from a coordinate
    // below MAX_COORD's 2^29, and the clip rectangle's x0.)
    let ox = bx0.map(|v| v * 256);
    let oy = by0.map(|v| v * 256);
    let c = corners((p, ox, oy));
    // Empty: no centre in the box, or a zero area (known only in the exact range, where
    // the f64 area's zero is the area's). Found for every lane without a branch, then
    // only the others are walked, here and by the caller (`LanePlaces::live`: walking all
    // eight lanes, a branch each, sphere_tris_1's sift took 1.034x the instructions).
    // So is a tiny lane (exact, its box at most 2 x 2) that covers none of its box's
    // centres, the box's width and height telling which of the four are in it: the
    // benchmark sphere's tiny triangles cover none in about half their boxes, and each
    // was placed with its empty mask and then dropped by `Kept::tiny`.
    let (mut some, mut exact_bits) = (0u32, 0u32);
    let (mut small, mut wide, mut tall) = (0u32, 0u32, 0u32);
    for l in 0..L {
        let (w, h) = (bx1[l] - bx0[l] + 1, by1[l] - by0[l] + 1);
        some |= u32::from(w >= 1 && h >= 1) << l;
        exact_bits |= u32::from(exact[l]) << l;
        small |= u32::from(exact[l] && w <= 2 && h <= 2) << l;
        wide |= u32::from(w == 2) << l;
        tall |= u32::from(h == 2) << l;
    }
    let [a, b, cc, d] = c.covered;
    let covers = a | (b & wide) | (cc & tall) | (d & wide & tall);
    let live = some & !(c.zero & exact_bits) & (!small | covers);
    let mut places = [LanePlace::Empty; L];
    let mut rest = live;
    while rest != 0 {
        let l = rest.trailing_zeros() as usize % L;
        rest &= rest - 1;
        if (small >> l) & 1 == 0 {
            places[l] = LanePlace::Scalar;
            continue;
        }
        let (w, h) = (bx1[l] - bx0[l] + 1, by1[l] - by0[l] + 1);
        let mask = box_mask(w.into(), h.into(), c.covered.map(|k| (k >> l) & 1));
        places[l] = LanePlace::Tiny {
            ccw: (c.ccw >> l) & 1 != 0,
            bounds: [bx0[l], bx1[l], by0[l], by1[l]],
            mask,
        };
    }
    LanePlaces { places, live }
}

/// The f64 part of `place_lanes`, one lane after another: `fixed_area`, the swap of a
/// negative area's first two vertices (`Covered::new`), then each edge (`Edge::new`) at
/// the four centres of the box (`tiny_mask`). Every value is an integer below 2^44
/// (EXACT_LANE), so the f64 operations are exact and give `Edge::at`'s integers.
fn corners_portable((p, ox, oy): LaneInput) -> Corners {
    let mut out = Corners {
        ccw: 0,
        zero: 0,
        covered: [0; 4],
    };
    for l in 0..PLACE_LANES {
        let v = |c: &[[i32; PLACE_LANES]; 3], k: usize| c[k][l] as f64;
        let (mut x0, mut x1, x2) = (v(&p.x, 0), v(&p.x, 1), v(&p.x, 2));
        let (mut y0, mut y1, y2) = (v(&p.y, 0), v(&p.y, 1), v(&p.y, 2));
        let area = (x0 - x1) * (y2 - y0) - (x2 - x0) * (y0 - y1);
        out.ccw |= u32::from(area > 0.0) << l;
        out.zero |= u32::from(area == 0.0) << l;
        if area < 0.0 {
            (x0, x1) = (x1, x0);
            (y0, y1) = (y1, y0);
        }
        let (ox, oy) = (ox[l] as f64, oy[l] as f64);
        let mut least = [f64::INFINITY; 4];
        for ((xa, ya), (xb, yb)) in [
            ((x0, y0), (x1, y1)),
            ((x1, y1), (x2, y2)),
            ((x2, y2), (x0, y0)),
        ] {
            let dcdx = ya - yb;
            let dcdy = xa - xb;
            let biased = dcdx < 0.0 || (dcdx == 0.0 && dcdy < 0.0);
            let c = dcdx * xa - dcdy * ya + f64::from(u8::from(biased));
            let f00 = c - dcdx * ox + dcdy * oy;
            let (sx, sy) = (256.0 * dcdx, 256.0 * dcdy);
            for (m, f) in least
                .iter_mut()
                .zip([f00, f00 - sx, f00 + sy, f00 - sx + sy])
            {
                *m = m.min(f);
            }
        }
        for (k, m) in least.iter().enumerate() {
            out.covered[k] |= u32::from(*m > 0.0) << l;
        }
    }
    out
}

/// `corners_portable` in AVX2 registers, four lanes at once (the eight in two halves,
/// `corners_avx2_half`): the same operations
/// on each lane (no fused multiply-add), on exact integers, so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn corners_avx2((p, ox, oy): LaneInput) -> Corners {
    // Two halves of four lanes, one register each.
    let [low, high] = [0, 4].map(|h| corners_avx2_half((p, ox, oy), h));
    Corners {
        ccw: low.ccw | high.ccw << 4,
        zero: low.zero | high.zero << 4,
        covered: std::array::from_fn(|k| low.covered[k] | high.covered[k] << 4),
    }
}

/// `corners_avx2` for the four lanes from `h` on (their bits from bit 0). (Inlined into
/// it: called twice for each eight triangles, the sphere strips' place_lanes took 1.02x
/// the instructions.)
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn corners_avx2_half((p, ox, oy): LaneInput, h: usize) -> Corners {
    use std::arch::x86_64::*;
    let lanes = |v: &[i32; PLACE_LANES]| {
        _mm256_cvtepi32_pd(_mm_setr_epi32(v[h], v[h + 1], v[h + 2], v[h + 3]))
    };
    let (x0, x1, x2) = (lanes(&p.x[0]), lanes(&p.x[1]), lanes(&p.x[2]));
    let (y0, y1, y2) = (lanes(&p.y[0]), lanes(&p.y[1]), lanes(&p.y[2]));
    let zero = _mm256_setzero_pd();
    let area = _mm256_sub_pd(
        _mm256_mul_pd(_mm256_sub_pd(x0, x1), _mm256_sub_pd(y2, y0)),
        _mm256_mul_pd(_mm256_sub_pd(x2, x0), _mm256_sub_pd(y0, y1)),
    );
    let bits = |m: __m256d| _mm256_movemask_pd(m) as u32;
    let ccw = bits(_mm256_cmp_pd::<_CMP_GT_OQ>(area, zero));
    let zero_area = bits(_mm256_cmp_pd::<_CMP_EQ_OQ>(area, zero));
    let swap = _mm256_cmp_pd::<_CMP_LT_OQ>(area, zero);
    let (sx0, sx1) = (
        _mm256_blendv_pd(x0, x1, swap),
        _mm256_blendv_pd(x1, x0, swap),
    );
    let (sy0, sy1) = (
        _mm256_blendv_pd(y0, y1, swap),
        _mm256_blendv_pd(y1, y0, swap),
    );
    let (ox, oy) = (lanes(&ox), lanes(&oy));
    let (one, step) = (_mm256_set1_pd(1.0), _mm256_set1_pd(256.0));
    let mut least = [_mm256_set1_pd(f64::INFINITY); 4];
    for ((xa, ya), (xb, yb)) in [
        ((sx0, sy0), (sx1, sy1)),
        ((sx1, sy1), (x2, y2)),
        ((x2, y2), (sx0, sy0)),
    ] {
        let dcdx = _mm256_sub_pd(ya, yb);
        let dcdy = _mm256_sub_pd(xa, xb);
        let biased = _mm256_or_pd(
            _mm256_cmp_pd::<_CMP_LT_OQ>(dcdx, zero),
            _mm256_and_pd(
                _mm256_cmp_pd::<_CMP_EQ_OQ>(dcdx, zero),
                _mm256_cmp_pd::<_CMP_LT_OQ>(dcdy, zero),
            ),
        );
        let c = _mm256_add_pd(
            _mm256_sub_pd(_mm256_mul_pd(dcdx, xa), _mm256_mul_pd(dcdy, ya)),
            _mm256_and_pd(biased, one),
        );
        let f00 = _mm256_add_pd(
            _mm256_sub_pd(c, _mm256_mul_pd(dcdx, ox)),
            _mm256_mul_pd(dcdy, oy),
        );
        let (sx, sy) = (_mm256_mul_pd(step, dcdx), _mm256_mul_pd(step, dcdy));
        let f10 = _mm256_sub_pd(f00, sx);
        let f = [f00, f10, _mm256_add_pd(f00, sy), _mm256_add_pd(f10, sy)];
        for (m, f) in least.iter_mut().zip(f) {
            *m = _mm256_min_pd(*m, f);
        }
    }
    Corners {
        ccw,
        zero: zero_area,
        covered: least.map(|m| bits(_mm256_cmp_pd::<_CMP_GT_OQ>(m, zero))),
    }
}

/// `corners_avx2` on the eight lanes at once in one AVX-512 register each, the compares
/// giving their lanes' bits directly: the same operations on each lane, on exact
/// integers, so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512vl")]
fn corners_avx512((p, ox, oy): LaneInput) -> Corners {
    use std::arch::x86_64::*;
    let lanes = |v: &[i32; PLACE_LANES]| _mm512_cvtepi32_pd(bytemuck::cast::<_, __m256i>(*v));
    let (x0, x1, x2) = (lanes(&p.x[0]), lanes(&p.x[1]), lanes(&p.x[2]));
    let (y0, y1, y2) = (lanes(&p.y[0]), lanes(&p.y[1]), lanes(&p.y[2]));
    let zero = _mm512_setzero_pd();
    let area = _mm512_sub_pd(
        _mm512_mul_pd(_mm512_sub_pd(x0, x1), _mm512_sub_pd(y2, y0)),
        _mm512_mul_pd(_mm512_sub_pd(x2, x0), _mm512_sub_pd(y0, y1)),
    );
    let ccw = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(area, zero);
    let zero_area = _mm512_cmp_pd_mask::<_CMP_EQ_OQ>(area, zero);
    let swap = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(area, zero);
    // (mask_blend(k, a, b): b where k is set, as blendv's third operand chooses.)
    let (sx0, sx1) = (
        _mm512_mask_blend_pd(swap, x0, x1),
        _mm512_mask_blend_pd(swap, x1, x0),
    );
    let (sy0, sy1) = (
        _mm512_mask_blend_pd(swap, y0, y1),
        _mm512_mask_blend_pd(swap, y1, y0),
    );
    let (ox, oy) = (lanes(&ox), lanes(&oy));
    let (one, step) = (_mm512_set1_pd(1.0), _mm512_set1_pd(256.0));
    let mut least = [_mm512_set1_pd(f64::INFINITY); 4];
    for ((xa, ya), (xb, yb)) in [
        ((sx0, sy0), (sx1, sy1)),
        ((sx1, sy1), (x2, y2)),
        ((x2, y2), (sx0, sy0)),
    ] {
        let dcdx = _mm512_sub_pd(ya, yb);
        let dcdy = _mm512_sub_pd(xa, xb);
        let biased = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(dcdx, zero)
            | (_mm512_cmp_pd_mask::<_CMP_EQ_OQ>(dcdx, zero)
                & _mm512_cmp_pd_mask::<_CMP_LT_OQ>(dcdy, zero));
        let c = _mm512_add_pd(
            _mm512_sub_pd(_mm512_mul_pd(dcdx, xa), _mm512_mul_pd(dcdy, ya)),
            _mm512_maskz_mov_pd(biased, one),
        );
        let f00 = _mm512_add_pd(
            _mm512_sub_pd(c, _mm512_mul_pd(dcdx, ox)),
            _mm512_mul_pd(dcdy, oy),
        );
        let (sx, sy) = (_mm512_mul_pd(step, dcdx), _mm512_mul_pd(step, dcdy));
        let f10 = _mm512_sub_pd(f00, sx);
        let f = [f00, f10, _mm512_add_pd(f00, sy), _mm512_add_pd(f10, sy)];
        for (m, f) in least.iter_mut().zip(f) {
            *m = _mm512_min_pd(*m, f);
        }
    }
    Corners {
        ccw: ccw.into(),
        zero: zero_area.into(),
        covered: least.map(|m| _mm512_cmp_pd_mask::<_CMP_GT_OQ>(m, zero).into()),
    }
}

impl Kept {
    /// What the sift keeps of a lane `place_lanes` found Tiny, under `faces` (None when
    /// it is culled or covers no centre): what `Covered::new(..).kept()` gives.
    #[inline(always)]
    pub fn tiny(ccw: bool, bounds: [i32; 4], mask: u32, faces: &Faces) -> Option<Kept> {
        let (front, visible) = faces.classify(ccw);
        (visible && mask != 0).then_some(Kept {
            bounds,
            mask: Some(mask),
            front,
            swap: !ccw,
        })
    }
}

/// A window position snapped to llvmpipe's 24.8 fixed point with the pixel centre at 0
/// (`snap_within`: (c − 0.5)·256 rounded to nearest even), or None when the
/// vertex cannot be rasterized: x, y or 1/w not finite (NaN fails the comparisons), or x
/// or y beyond MAX_COORD (which keeps the snapped values inside i32 and every
/// fixed-point product inside 64 bits).
/// (A NaN or infinite x or y fails its bound already, so only 1/w is tested for being
/// finite: `WinVertex::is_finite`'s three tests and a rounding in float by comparison and
/// branch were ~55 of a shaded vertex's ~400 instructions.)
#[inline]
pub fn fixed(w: &WinVertex) -> Option<[i32; 2]> {
    (w.x.abs() < MAX_COORD && w.y.abs() < MAX_COORD && w.inv_w.is_finite())
        .then(|| [snap_within(w.x), snap_within(w.y)])
}

/// v = (c − 0.5)·256 rounded to nearest even, as an i32, for |c| < MAX_COORD: what
/// `round_even` of v in float gives (the tests' `snap`), here rounded in double
/// precision. v is below 2^30 in magnitude, so v + 1.5·2^52 lies in [2^52, 2^53), where
/// doubles are the integers: the addition rounds v to an integer r, to nearest even, and
/// the sum's mantissa bits are 2^51 + r, whose low 32 bits are r's.
#[inline(always)]
fn snap_within(c: f32) -> i32 {
    const ROUNDER: f64 = 6_755_399_441_055_744.0;
    let v = f64::from((c - 0.5) * 256.0);
    (v + ROUNDER).to_bits() as u32 as i32
}

/// Rasterizes one triangle. `shading[0]` shades it when front-facing, `shading[1]` when
/// back-facing; `offset` is GL_POLYGON_OFFSET_FILL's offset when enabled.
pub fn draw_triangle(
    target: &mut Target,
    v: [&WinVertex; 3],
    faces: &Faces,
    shading: [&Shading; 2],
    offset: Option<&PolygonOffset>,
) {
    if let Some(placed) = Placed::new(target, v)
        && let Some(covered) = Covered::new(&placed, faces)
    {
        draw_placed(
            target,
            &PlacedTriangle {
                v,
                covered: &covered,
                shading,
                offset,
            },
        );
    }
}

/// A covered triangle and how to draw it (the arguments of `draw_triangle`).
pub struct PlacedTriangle<'a, 's> {
    /// The window vertices.
    pub v: [&'a WinVertex; 3],
    /// Their coverage (`Covered::new`).
    pub covered: &'a Covered,
    /// The front and back shadings.
    pub shading: [&'a Shading<'s>; 2],
    /// GL_POLYGON_OFFSET_FILL's offset, when enabled.
    pub offset: Option<&'a PolygonOffset>,
}

/// Rasterizes a covered triangle (see `draw_triangle`).
pub fn draw_placed(target: &mut Target, t: &PlacedTriangle) {
    match NATIVE_FMA.get() {
        Some(native) => native(target, t),
        None => draw_placed_with::<Emulated, SmoothPlainFn>(target, t, None),
    }
}

/// `draw_placed` for a CPU with fused multiply-add: the same code compiled with the
/// instruction, whose result is the emulation's (`crate::pipeline::fma`), for a CPU
/// without AVX2 (the AVX2 and AVX-512 copies below draw with their span kernels).
///
/// # Safety
/// Only on a CPU with FMA (running it elsewhere is undefined): `install_native_fma`'s
/// caller checks before it installs it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
pub fn draw_placed_native(target: &mut Target, t: &PlacedTriangle) {
    draw_placed_with::<Native, SmoothPlainFn>(target, t, None)
}

/// `draw_placed_native` for a CPU with AVX2 and FMA, calling `smooth_plain_avx2` itself
/// (not through the installed kernel's trampoline, a second indirect call per
/// triangle drawn).
///
/// # Safety
/// Only on a CPU with AVX2 and FMA: `install_native_fma`'s caller checks.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
pub fn draw_placed_avx2(target: &mut Target, t: &PlacedTriangle) {
    let kernel = |tg: &mut Target, s: &Spans<3>, t: &SmoothTriangle| smooth_plain_avx2(tg, s, t);
    draw_placed_with::<Native, _>(target, t, Some(kernel))
}

/// `draw_placed_avx2` with `smooth_plain_avx512`, compiled for AVX-512 as well.
///
/// # Safety
/// Only on a CPU with AVX2, FMA, AVX-512F and AVX-512VL: `install_native_fma`'s caller
/// checks.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
pub fn draw_placed_avx512(target: &mut Target, t: &PlacedTriangle) {
    let kernel = |tg: &mut Target, s: &Spans<3>, t: &SmoothTriangle| smooth_plain_avx512(tg, s, t);
    draw_placed_with::<Native, _>(target, t, Some(kernel))
}

/// The signature of `draw_placed`.
pub type DrawPlaced = for<'t, 'f, 'r, 'a, 's> fn(&'t mut Target<'f>, &'r PlacedTriangle<'a, 's>);

/// The rasterizer `draw_placed` uses instead of its portable one, once installed.
static NATIVE_FMA: std::sync::OnceLock<DrawPlaced> = std::sync::OnceLock::new();

/// Makes `draw_placed` use `f`, a rasterizer that draws the pixels it would draw (the
/// C boundary installs `draw_placed_native` where the CPU has FMA, `draw_placed_avx2`
/// where it has AVX2 as well and `draw_placed_avx512` where it has AVX-512 too). The
/// first installation stays.
pub fn install_native_fma(f: DrawPlaced) {
    let _ = NATIVE_FMA.set(f);
}

/// The rasterizer of `draw_placed`, with `F`'s fused multiply-add in the per-pixel
/// evaluation of the planes (inlined whole, so that a caller compiled for FMA has it
/// in every loop), and `kernel` for a smooth triangle's plain spans when given.
#[inline(always)]
fn draw_placed_with<F: FusedMulAdd, K: Fn(&mut Target, &Spans<3>, &SmoothTriangle) -> bool>(
    target: &mut Target,
    t: &PlacedTriangle,
    kernel: Option<K>,
) {
    let &PlacedTriangle {
        v,
        covered,
        shading,
        offset,
    } = t;
    let Covered { front, swap, spans } = covered;
    let mut v = v;
    if *swap {
        v.swap(0, 1);
    }
    let shading = shading[if *front { 0 } else { 1 }];
    let zoffset = offset.map_or(0.0, |o| fill_offset(v, o));
    if let (Some(kernel), &Shading::Smooth { primary, secondary }, None) =
        (kernel, shading, &target.state.fog)
        && let Some(f @ (DepthFunc::Less | DepthFunc::Lequal)) = target.state.plain_depth()
    {
        let t = SmoothTriangle {
            v,
            z_offset: zoffset,
            primary,
            secondary,
            lequal: f == DepthFunc::Lequal,
        };
        if kernel(target, spans, &t) {
            return;
        }
    }
    let setup = PlaneSetup::new(v);
    let z_plane = setup.plane([v[0].z, v[1].z, v[2].z]);
    let z = DepthPlane {
        plane: z_plane,
        offset: zoffset,
    };
    let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
    // A plane with zero slopes evaluates to its a0 exactly at every pixel
    // (fma(0, y, fma(0, x, a0)) = a0), so constant depth and colour are computed once.
    let z_const = z.plane.is_constant().then(|| z.at::<F>(0.0, 0.0));
    if target.state.fog.is_some() || matches!(shading, Shading::PerFragment(..)) {
        float_color_triangle(target, v, &setup, &z, shading, spans);
        return;
    }
    let flat_color = match *shading {
        Shading::Flat(c, cf) => {
            if !target.state.alpha_passes(cf[3]) {
                return;
            }
            Some(c)
        }
        Shading::Smooth { primary, secondary } => {
            let q = setup.plane(w);
            // (Not array::from_fn over a closure: that was compiled out of line, outside
            // the FMA copy, with its planes copied back through memory.)
            let prim = setup.channels(v, w, primary);
            let sec = secondary.map(|s| setup.channels(v, w, s));
            let constant = q.is_constant()
                && prim.iter().all(FloatPlane::is_constant)
                && sec.iter().flatten().all(FloatPlane::is_constant);
            let smooth = SmoothColor { q, prim, sec };
            let color_at = |fx: f32, fy: f32| smooth.at::<F>(fx, fy);
            if constant {
                let (c, a) = color_at(0.0, 0.0);
                if !target.state.alpha_passes(a) {
                    return;
                }
                Some(c)
            } else {
                // The common state gets a loop without its per-fragment questions (the
                // lecture scene's fragments took ~100 instructions each before).
                match target.state.plain_depth() {
                    Some(DepthFunc::Less) => {
                        plain_spans::<F>(target, spans, &z, |q, d| q < d, |x, y| color_at(x, y).0);
                        return;
                    }
                    Some(DepthFunc::Lequal) => {
                        plain_spans::<F>(target, spans, &z, |q, d| q <= d, |x, y| color_at(x, y).0);
                        return;
                    }
                    _ => {}
                }
                let alpha_tested = target.state.alpha_test.is_some();
                spans.for_each(|py, x0, x1| {
                    let Some(mut row) = target.row(py) else {
                        return;
                    };
                    let fy = py as f32;
                    for px in x0..=x1 {
                        let fx = px as f32;
                        let x = px as usize;
                        if !row.stipple_passes(x) {
                            continue;
                        }
                        if alpha_tested {
                            let (c, a) = color_at(fx, fy);
                            if row.alpha_passes(a) && row.stencil_depth_test(x, z.at::<F>(fx, fy)) {
                                row.write_color(x, c);
                            }
                        } else if row.stencil_depth_test(x, z.at::<F>(fx, fy)) {
                            // Without the alpha test only the fragments that survive the
                            // depth test need their colour (the same value: a pure
                            // function of the pixel).
                            row.write_color(x, color_at(fx, fy).0);
                        }
                    }
                });
                None
            }
        }
        // Drawn by float_color_triangle above.
        Shading::PerFragment(..) => None,
    };
    if let Some(c) = flat_color {
        spans.for_each(|py, x0, x1| {
            let Some(mut row) = target.row(py) else {
                return;
            };
            match z_const {
                Some(zc) => row.fill_constant(x0 as usize, x1 as usize, zc, c),
                None => {
                    let fy = py as f32;
                    for px in x0..=x1 {
                        if row.stipple_passes(px as usize)
                            && row.stencil_depth_test(px as usize, z.at::<F>(px as f32, fy))
                        {
                            row.write_color(px as usize, c);
                        }
                    }
                }
            }
        });
    }
}

/// The spans of a triangle under a `FragmentState::plain_depth` state with depth
/// comparison `pass` (the quantized depth against the stored one): each fragment that
/// passes writes its depth and its colour `color_at` (computed only for those).
#[inline(always)]
fn plain_spans<F: FusedMulAdd>(
    target: &mut Target,
    spans: &Spans<3>,
    z: &DepthPlane,
    pass: impl Fn(u32, u32) -> bool,
    color_at: impl Fn(f32, f32) -> [u8; 4],
) {
    spans.for_each(|py, x0, x1| {
        let Some((depth, color)) = target
            .row(py)
            .and_then(|row| row.plain(x0 as usize, x1 as usize))
        else {
            return;
        };
        let fy = py as f32;
        for ((d, c), px) in depth.iter_mut().zip(color.iter_mut()).zip(x0..) {
            let fx = px as f32;
            let q = quantize_depth(z.at::<F>(fx, fy), PLAIN_DEPTH_MAX);
            if pass(q, *d) {
                *d = q;
                *c = color_at(fx, fy);
            }
        }
    });
}

/// A smooth triangle under a `FragmentState::plain_depth` state whose comparison is
/// GL_LESS or GL_LEQUAL, without fog: what `smooth_plain_avx2` draws.
pub struct SmoothTriangle<'a> {
    /// The window vertices, in the order of the plane setup (swapped already).
    pub v: [&'a WinVertex; 3],
    /// The polygon offset added to every fragment's z.
    pub z_offset: f32,
    /// The first attribute slot of the primary colour.
    pub primary: usize,
    /// The first slot of the secondary colour, if summed in.
    pub secondary: Option<usize>,
    /// The comparison is GL_LEQUAL (else GL_LESS).
    pub lequal: bool,
}

/// The signature of `smooth_plain_avx2`.
pub type SmoothPlainFn =
    for<'t, 'f, 's, 'r, 'a> fn(&'t mut Target<'f>, &'s Spans<3>, &'r SmoothTriangle<'a>) -> bool;

/// Defines a kernel drawing a `SmoothTriangle` (see `smooth_plain_avx2`) compiled for
/// `$features`: one body for AVX2 and for AVX-512, whose 32 vector registers save
/// spills. (`$dol` is a `$` for the macro inside.)
#[cfg(target_arch = "x86_64")]
macro_rules! smooth_plain_kernel {
    ($dol:tt, $(#[$doc:meta])* $name:ident, $features:literal) => {
        $(#[$doc])*
        #[target_feature(enable = $features)]
        pub fn $name(target: &mut Target, spans: &Spans<3>, t: &SmoothTriangle) -> bool {
            use std::arch::x86_64::*;
            const L: usize = 8;
            let v = t.v;
            let setup = PlaneSetup::new(v);
            // (The vertices' lanes written out: built by closures and array maps, they were
            // called, not inlined.)
            let (p, sec) = (
                t.primary.min(MAX_ATTRS - 4),
                t.secondary.map(|s| s.min(MAX_ATTRS - 4)),
            );
            // Per vertex: lanes 0-3 the primary colour's channels over w, 4-7 the secondary's
            // (zero without one); and lanes 0 and 1 z and 1/w.
            let mut vertex = [[_mm256_setzero_ps(); 3]; 2];
            for k in 0..3 {
                let (a, w) = (&v[k].attr, _mm_set1_ps(v[k].inv_w));
                let prim = _mm_mul_ps(_mm_setr_ps(a[p], a[p + 1], a[p + 2], a[p + 3]), w);
                let second = match sec {
                    Some(s) => _mm_mul_ps(_mm_setr_ps(a[s], a[s + 1], a[s + 2], a[s + 3]), w),
                    None => _mm_setzero_ps(),
                };
                vertex[0][k] = _mm256_set_m128(second, prim);
                vertex[1][k] = _mm256_setr_ps(v[k].z, v[k].inv_w, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            }
            let s = |x: f32| _mm256_set1_ps(x);
            // Each set's planes as (a0, dadx, dady) lanes (a loop: an array map's closure was
            // called).
            let mut planes = [(
                _mm256_setzero_ps(),
                _mm256_setzero_ps(),
                _mm256_setzero_ps(),
            ); 2];
            for (out, a) in planes.iter_mut().zip(&vertex) {
                let (da01, da20) = (_mm256_sub_ps(a[0], a[1]), _mm256_sub_ps(a[2], a[0]));
                let dadx = _mm256_sub_ps(
                    _mm256_mul_ps(da01, s(setup.dy20o)),
                    _mm256_mul_ps(da20, s(setup.dy01o)),
                );
                let dady = _mm256_sub_ps(
                    _mm256_mul_ps(da20, s(setup.dx01o)),
                    _mm256_mul_ps(da01, s(setup.dx20o)),
                );
                let a0 = _mm256_sub_ps(
                    a[0],
                    _mm256_add_ps(
                        _mm256_mul_ps(dadx, s(setup.x0c)),
                        _mm256_mul_ps(dady, s(setup.y0c)),
                    ),
                );
                *out = (a0, dadx, dady);
            }
            let [colour, zq] = planes;
            // The colour is constant when 1/w's and every summed channel's slopes are zero.
            let mut flat = [0; 2];
            for (f, (_, dadx, dady)) in flat.iter_mut().zip(planes) {
                *f = _mm256_movemask_ps(_mm256_and_ps(
                    _mm256_cmp_ps::<_CMP_EQ_OQ>(dadx, _mm256_setzero_ps()),
                    _mm256_cmp_ps::<_CMP_EQ_OQ>(dady, _mm256_setzero_ps()),
                ));
            }
            let [flat_c, flat_q] = flat;
            let summed = if t.secondary.is_some() { 0xff } else { 0x0f };
            if flat_q & 2 != 0 && flat_c & summed == summed {
                return false;
            }
            // A pixel or two of a small box (a fine mesh's triangles): each pixel's depth,
            // 1/w and channels from the planes' lanes as they are, with `plain_spans`'
            // operations in its order (the planes' fused multiply-adds, z plus the offset,
            // the true division for 1/w, each channel times it, the secondary added), so
            // the same bits. (Through `plain_spans`, with the planes taken out of their
            // lanes first, sphere_tris_1's drawing took 1.19x the instructions; through
            // groups of eight columns, sphere_strip_1's took 1.23x.)
            if let Some(m) = spans.mask
                && m.count_ones() <= 2
            {
                let (bx0, bx1, by0, _) = spans.bounds;
                // (A small box's mask has a bit per pixel, row by row from the top, as
                // `Spans::for_each` walks it: through its runs, sphere_tris_1's drawing
                // took 1.09x the instructions of this walk of the bits.)
                let w = (bx1 - bx0 + 1).clamp(1, 31) as u32;
                let mut bits = m;
                while bits != 0 {
                    let i = bits.trailing_zeros();
                    bits &= bits - 1;
                    let (px, py) = (bx0 + i64::from(i % w), by0 + i64::from(i / w));
                    let Ok(x) = usize::try_from(px) else {
                        continue;
                    };
                    let Some(row) = target.row(py) else {
                        continue;
                    };
                    let (depth, color) = row.plain_row();
                    let (Some(d), Some(c)) = (depth.get_mut(x), color.get_mut(x)) else {
                        continue;
                    };
                    let (fx, fy) = (s(px as f32), s(py as f32));
                    let zq_at = _mm256_castps256_ps128(_mm256_fmadd_ps(
                        zq.2,
                        fy,
                        _mm256_fmadd_ps(zq.1, fx, zq.0),
                    ));
                    let q = quantize_depth(_mm_cvtss_f32(zq_at) + t.z_offset, PLAIN_DEPTH_MAX);
                    if !(q < *d || (t.lequal && q == *d)) {
                        continue;
                    }
                    *d = q;
                    let oow = 1.0 / _mm_cvtss_f32(_mm_movehdup_ps(zq_at));
                    let at = _mm256_mul_ps(
                        _mm256_fmadd_ps(colour.2, fy, _mm256_fmadd_ps(colour.1, fx, colour.0)),
                        s(oow),
                    );
                    let prim = _mm256_castps256_ps128(at);
                    let sum = match t.secondary {
                        Some(_) => _mm_add_ps(prim, _mm256_extractf128_ps::<1>(at)),
                        None => prim,
                    };
                    *c = unorm8x4(bytemuck::cast(sum));
                }
                return true;
            }
            let (a0, dx, dy): ([f32; 8], [f32; 8], [f32; 8]) = (
                bytemuck::cast(colour.0),
                bytemuck::cast(colour.1),
                bytemuck::cast(colour.2),
            );
            let (za0, zdx, zdy): ([f32; 8], [f32; 8], [f32; 8]) = (
                bytemuck::cast(zq.0),
                bytemuck::cast(zq.1),
                bytemuck::cast(zq.2),
            );
            let plane = |k: usize| FloatPlane {
                a0: a0[k],
                dadx: dx[k],
                dady: dy[k],
            };
            let z = DepthPlane {
                plane: FloatPlane {
                    a0: za0[0],
                    dadx: zdx[0],
                    dady: zdy[0],
                },
                offset: t.z_offset,
            };
            let smooth = SmoothColor {
                q: FloatPlane {
                    a0: za0[1],
                    dadx: zdx[1],
                    dady: zdy[1],
                },
                prim: [0, 1, 2, 3].map(plane),
                sec: t.secondary.map(|_| [4, 5, 6, 7].map(plane)),
            };
            let lequal = t.lequal;
            let width = target.width();
            let (bx0, bx1, by0, by1) = spans.bounds;
            let (Ok(x0), Ok(x1)) = (usize::try_from(bx0), usize::try_from(bx1)) else {
                return true;
            };
            // A framebuffer narrower than eight pixels, or a box at its right edge, takes
            // the scalar loop.
            if width < L || x1 >= width {
                plain_spans::<Native>(
                    target,
                    spans,
                    &z,
                    |q, d| q < d || (lequal && q == d),
                    |x, y| smooth.at::<Native>(x, y).0,
                );
                return true;
            }
            let lane_f = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
            let lane_bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
            let (zero, one) = (_mm256_setzero_ps(), s(1.0));
            let at = |p: &FloatPlane, fx: __m256, fy: __m256| {
                _mm256_fmadd_ps(s(p.dady), fy, _mm256_fmadd_ps(s(p.dadx), fx, s(p.a0)))
            };
            // unorm8 of each lane: not above 0 (NaN included) is 0; the low byte of
            // x·255 + 2^23.
            let unorm = |c: __m256| {
                let x = _mm256_and_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(c, zero), _mm256_min_ps(c, one));
                let v = _mm256_add_ps(_mm256_mul_ps(x, s(255.0)), s(8_388_608.0));
                _mm256_and_si256(_mm256_castps_si256(v), _mm256_set1_epi32(0xff))
            };
            // Row py's columns ws..ws + 8, when it is this target's and holds them.
            type Group<'g> = (&'g mut [u32; L], &'g mut [[u8; 4]; L]);
            fn group<'g>(target: &'g mut Target, py: i64, ws: usize) -> Option<Group<'g>> {
                let (depth, color) = target.row(py)?.plain_row();
                let d = depth.get_mut(ws..ws + L)?.try_into().ok()?;
                let c = color.get_mut(ws..ws + L)?.try_into().ok()?;
                Some((d, c))
            }
            // The fragments of columns ws..ws + 8 of row py whose bit (column − ws) is set in
            // `bits`. (A macro: as a closure called from three places it was not inlined.)
            macro_rules! fragments {
                ($dol d:expr, $dol c:expr, $dol ws:expr, $dol py:expr, $dol bits:expr) => {{
                    let (d, c): Group = ($dol d, $dol c);
                    let in_span = _mm256_cmpeq_epi32(
                        _mm256_and_si256(_mm256_set1_epi32($dol bits as i32), lane_bit),
                        lane_bit,
                    );
                    let fx = _mm256_add_ps(s($dol ws as f32), lane_f);
                    let fy = s($dol py as f32);
                    let zf = _mm256_add_ps(at(&z.plane, fx, fy), s(z.offset));
                    let zc = _mm256_and_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(zf, zero), _mm256_min_ps(zf, one));
                    let q = _mm256_cvtps_epi32(_mm256_mul_ps(zc, s(PLAIN_DEPTH_MAX)));
                    // Both below 2^24: the signed comparison is the unsigned one.
                    let stored: __m256i = bytemuck::cast(*d);
                    let pass = if lequal {
                        _mm256_andnot_si256(_mm256_cmpgt_epi32(q, stored), in_span)
                    } else {
                        _mm256_and_si256(_mm256_cmpgt_epi32(stored, q), in_span)
                    };
                    if _mm256_testz_si256(pass, pass) == 0 {
                        *d = bytemuck::cast(_mm256_blendv_epi8(stored, q, pass));
                        let oow = _mm256_div_ps(one, at(&smooth.q, fx, fy));
                        let channel = |k: usize| {
                            let p = _mm256_mul_ps(at(&smooth.prim[k], fx, fy), oow);
                            match &smooth.sec {
                                Some(sec) => _mm256_add_ps(p, _mm256_mul_ps(at(&sec[k], fx, fy), oow)),
                                None => p,
                            }
                        };
                        let rgba = _mm256_or_si256(
                            _mm256_or_si256(unorm(channel(0)), _mm256_slli_epi32::<8>(unorm(channel(1)))),
                            _mm256_or_si256(
                                _mm256_slli_epi32::<16>(unorm(channel(2))),
                                _mm256_slli_epi32::<24>(unorm(channel(3))),
                            ),
                        );
                        let old: __m256i = bytemuck::cast(*c);
                        *c = bytemuck::cast(_mm256_blendv_epi8(old, rgba, pass));
                    }
                }};
            }
            if x1 - x0 < L {
                // One group of columns holds the box: its first column at bit `shift`.
                let ws = x0.min(width - L);
                let shift = x0 - ws;
                let w = x1 - x0 + 1;
                let box_bits = ((1u32 << w) - 1) << shift;
                // Each edge's function at the group's eight centres of the box's first row,
                // stepped a row at a time (unused with a mask).
                let mut rows = [(_mm256_setzero_si256(), _mm256_setzero_si256()); 3];
                let mut steps = [_mm256_setzero_si256(); 3];
                if spans.mask.is_none() {
                    for ((row, step), e) in rows.iter_mut().zip(&mut steps).zip(&spans.edges) {
                        let f = e.at(ws as i64, by0);
                        let sx = 256 * e.dcdx;
                        *row = (
                            _mm256_setr_epi64x(f, f - sx, f - 2 * sx, f - 3 * sx),
                            _mm256_setr_epi64x(f - 4 * sx, f - 5 * sx, f - 6 * sx, f - 7 * sx),
                        );
                        *step = _mm256_set1_epi64x(256 * e.dcdy);
                    }
                }
                let zero = _mm256_setzero_si256();
                let mut mask = spans.mask;
                for py in by0..=by1 {
                    let bits = match &mut mask {
                        Some(m) => {
                            let bits = (*m << shift) & box_bits;
                            *m >>= w;
                            bits
                        }
                        None => {
                            let (mut lo, mut hi) = (_mm256_set1_epi64x(-1), _mm256_set1_epi64x(-1));
                            for (row, step) in rows.iter_mut().zip(&steps) {
                                lo = _mm256_and_si256(lo, _mm256_cmpgt_epi64(row.0, zero));
                                hi = _mm256_and_si256(hi, _mm256_cmpgt_epi64(row.1, zero));
                                row.0 = _mm256_add_epi64(row.0, *step);
                                row.1 = _mm256_add_epi64(row.1, *step);
                            }
                            let covered = _mm256_movemask_pd(_mm256_castsi256_pd(lo)) as u32
                                | (_mm256_movemask_pd(_mm256_castsi256_pd(hi)) as u32) << 4;
                            covered & box_bits
                        }
                    };
                    if bits != 0
                        && let Some((d, c)) = group(target, py, ws)
                    {
                        fragments!(d, c, ws, py, bits);
                    }
                }
                return true;
            }
            spans.for_each(|py, lo, hi| {
                let (Ok(lo), Ok(hi)) = (usize::try_from(lo), usize::try_from(hi)) else {
                    return;
                };
                let mut x = lo;
                while x <= hi {
                    // Columns ws..ws + 8, of which x..=hi are the span's.
                    let ws = x.min(width - L);
                    let bits = ((1u32 << (hi + 1 - ws).min(L)) - 1) & !((1u32 << (x - ws)) - 1);
                    x = ws + L;
                    match group(target, py, ws) {
                        Some((d, c)) => fragments!(d, c, ws, py, bits),
                        None => return,
                    }
                }
            });
            true
        }
    };
}

#[cfg(target_arch = "x86_64")]
smooth_plain_kernel!(
    $,
    /// Draws a `SmoothTriangle` with AVX2 registers, or returns false, drawing nothing,
    /// when its colour is constant (the scalar path fills those).
    ///
    /// - The planes of z, 1/w and the colour channels over w are set up side by side in
    ///   lanes, each lane with `PlaneSetup::plane`'s operations in its order, unfused.
    /// - Fragments are done eight columns of a row at a time, each lane with the scalar
    ///   code's operations in its order (the planes' fused multiply-adds, the true division
    ///   for 1/w, `unorm8`'s separate multiply and add), so every lane's depth and colour
    ///   are the scalar ones' bits. The depth is rounded by the CPU's conversion, to
    ///   nearest even like `quantize_depth`'s double addition (z·(2^24 − 1) is below 2^24).
    /// - Each group of eight columns is read whole and written back whole, the columns
    ///   outside the triangle or failing the depth test with their own values: the rows are
    ///   this thread's alone.
    /// - A box at most eight pixels wide (most of a lecture mesh's triangles) is not walked
    ///   span by span: each row's coverage is the small box's mask, or the three edge
    ///   functions at the group's eight centres in i64 lanes (`Edge::at`'s integers, so the
    ///   same pixels).
    /// - A triangle of one or two pixels of a small box is drawn a pixel at a time from
    ///   the planes' lanes; a framebuffer narrower than eight pixels takes the scalar
    ///   loop (with the planes set up here).
    ///
    /// # Safety
    /// Only on a CPU with AVX2 and FMA (running it elsewhere is undefined):
    /// `install_native_fma`'s caller checks before it installs `draw_placed_avx2`.
    smooth_plain_avx2,
    "avx2,fma"
);

#[cfg(target_arch = "x86_64")]
smooth_plain_kernel!(
    $,
    /// `smooth_plain_avx2` compiled for AVX-512 as well: the same operations, with 32
    /// vector registers instead of 16 (so fewer spills).
    ///
    /// # Safety
    /// Only on a CPU with AVX2, FMA, AVX-512F and AVX-512VL (`draw_placed_avx512`, the
    /// caller, is installed only there).
    smooth_plain_avx512,
    "avx2,fma,avx512f,avx512vl"
);

/// A triangle whose fragments' colours are computed in float and converted last: with
/// fog (fogged at the interpolated eye-space z) or per-fragment (Phong) shading.
fn float_color_triangle(
    target: &mut Target,
    v: [&WinVertex; 3],
    setup: &PlaneSetup,
    z: &DepthPlane,
    shading: &Shading,
    spans: &Spans<3>,
) {
    let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
    let q = setup.plane(w);
    let channel = |slot: usize| setup.channel(v, w, slot);
    let fog = target
        .state
        .fog
        .map(|f| (f, channel(crate::pipeline::slots::FOG)));
    let mut colors = ShadingPlanes::new(shading, channel);
    spans.for_each(|py, x0, x1| {
        let Some(mut row) = target.row(py) else {
            return;
        };
        let fy = py as f32;
        for px in x0..=x1 {
            let fx = px as f32;
            // The colour is a pure function of the pixel: computed only past the stipple.
            if !row.stipple_passes(px as usize) {
                continue;
            }
            let oow = 1.0 / q.at(fx, fy);
            let c = colors.color(fx, fy, oow);
            let c = match &fog {
                Some((f, p)) => f.apply(c, p.at(fx, fy) * oow),
                None => c,
            };
            if row.alpha_passes(c[3])
                && row.stencil_depth_test(px as usize, z.at::<Emulated>(fx, fy))
            {
                row.write_color(px as usize, unorm8x4(c));
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::pipeline::fragment::{FragmentState, band_targets, split_targets, unorm8};

    const FACES: Faces = Faces {
        cull: None,
        front_ccw: true,
    };
    const WHITE: Shading<'static> = Shading::Flat([255; 4], [1.0; 4]);

    fn fragment_state(fb: &Framebuffer) -> FragmentState {
        FragmentState {
            clip_rect: fb.bounds(),
            depth_func: None,
            depth_write: true,
            depth_max: 16777215.0,
            color_mask: [true; 4],
            polygon_stipple: None,
            blend: None,
            stencil: None,
            alpha_test: None,
            fog: None,
        }
    }

    fn vertex(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            attr: [1.0; MAX_ATTRS],
        }
    }

    fn coverage(fb: &Framebuffer) -> Vec<u8> {
        fb.color().iter().map(|p| p[0] / 255).collect()
    }

    fn draw(fb: &mut Framebuffer, v: [&WinVertex; 3], faces: &Faces, shading: &Shading) {
        let st = fragment_state(fb);
        let mut t = Target::new(fb, &st);
        draw_triangle(&mut t, v, faces, [shading, shading], None);
    }

    /// Snaps a window coordinate to 24.8 fixed point with the pixel centre at 0, in float
    /// (`round_even`): the definition `snap_within` is checked against.
    fn snap(c: f32) -> i64 {
        crate::pipeline::round_even((c - 0.5) * 256.0) as i64
    }

    /// `fixed` as first written, with `snap`'s float rounding: what `snap_within`'s
    /// double rounding must give.
    fn fixed_by_snap(w: &WinVertex) -> Option<[i32; 2]> {
        (w.is_finite() && w.x.abs() < MAX_COORD && w.y.abs() < MAX_COORD)
            .then(|| [snap(w.x) as i32, snap(w.y) as i32])
    }

    #[test]
    fn fixed_snaps_as_snap_does() {
        let check = |x: f32, y: f32, inv_w: f32| {
            let w = WinVertex {
                x,
                y,
                inv_w,
                ..WinVertex::default()
            };
            assert_eq!(fixed(&w), fixed_by_snap(&w), "({x}, {y}, 1/w {inv_w})");
        };
        // Every tie of the 1/256 grid (and the values a float step either side) from
        // -64 to 64 pixels, and each 0.5 pixel's neighbourhood far out to MAX_COORD.
        for k in -(64 * 512)..=(64 * 512) {
            let c = k as f32 / 512.0;
            for v in [c, c.next_up(), c.next_down()] {
                check(v, -v, 1.0);
            }
        }
        // Every tie and its float neighbours in the first 512ths of each power of two up
        // to 2^14, the last whose floats hold the 512ths (beyond it (c − 0.5)·256 rounds
        // to an integer in f32 already).
        for k in 6..=14 {
            let base = (1u32 << k) as f32;
            for j in 0..1024 {
                let c = base + j as f32 / 512.0;
                for v in [c, c.next_up(), c.next_down(), -c, (-c).next_up()] {
                    check(v, 0.5, 1.0);
                    check(0.5, v, 2.0);
                }
            }
        }
        let mut far = 64.0f32;
        while far < 2.0 * MAX_COORD {
            for v in [far, far + 0.5, (far + 0.5).next_up(), far.next_down()] {
                check(v, 1.0, 1.0);
                check(-v, v, 0.5);
            }
            far *= 1.37;
        }
        for edge in [MAX_COORD, MAX_COORD.next_down(), MAX_COORD.next_up()] {
            check(edge, 0.0, 1.0);
            check(-edge, 0.0, 1.0);
            check(0.0, edge, 1.0);
            check(0.0, -edge, 1.0);
        }
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            check(bad, 1.0, 1.0);
            check(1.0, bad, 1.0);
            check(1.0, 1.0, bad);
        }
        let mut r = crate::pipeline::TestRng(0x51A9_0001);
        for _ in 0..200_000 {
            check(r.f(-3000.0, 3000.0), r.f(-3000.0, 3000.0), r.f(0.01, 10.0));
        }
    }

    #[test]
    fn square_from_2_5_to_10_5_covers_columns_2_to_9() {
        // Edges through pixel centres: left edges and GL-bottom edges are inside. In
        // storage rows (y down) the GL-bottom edge is the one at y = 10.5, so storage rows
        // 3..=10 are covered (GL rows 2..=9 of a 13-row window would be the same pixels).
        let mut fb = Framebuffer::new(16, 16, 0).unwrap();
        let (a, b, c, d) = (
            vertex(2.5, 2.5),
            vertex(10.5, 2.5),
            vertex(10.5, 10.5),
            vertex(2.5, 10.5),
        );
        draw(&mut fb, [&a, &b, &c], &FACES, &WHITE);
        draw(&mut fb, [&a, &c, &d], &FACES, &WHITE);
        let cov = coverage(&fb);
        for y in 0..16 {
            for x in 0..16 {
                let inside = (2..10).contains(&x) && (3..11).contains(&y);
                assert_eq!(cov[y * 16 + x] == 1, inside, "pixel {x},{y}");
            }
        }
    }

    #[test]
    fn shared_edges_cover_each_pixel_once() {
        let p = [
            vertex(0.3, 0.7),
            vertex(15.2, 1.9),
            vertex(14.6, 15.1),
            vertex(1.1, 13.3),
        ];
        let mut counts = vec![0u8; 256];
        for tri in [[0, 1, 2], [0, 2, 3]] {
            let mut fb = Framebuffer::new(16, 16, 0).unwrap();
            draw(
                &mut fb,
                [&p[tri[0]], &p[tri[1]], &p[tri[2]]],
                &FACES,
                &WHITE,
            );
            for (c, px) in counts.iter_mut().zip(coverage(&fb)) {
                *c += px;
            }
        }
        assert!(counts.iter().all(|&c| c <= 1));
        assert!(counts.iter().filter(|&&c| c == 1).count() > 150);
    }

    #[test]
    fn zero_area_after_snapping_draws_nothing() {
        let mut fb = Framebuffer::new(8, 8, 0).unwrap();
        let (a, b, c) = (vertex(1.0, 1.0), vertex(6.0, 6.0), vertex(3.5, 3.5001));
        draw(&mut fb, [&a, &b, &c], &FACES, &WHITE);
        assert!(coverage(&fb).iter().all(|&c| c == 0));
    }

    #[test]
    fn culling_removes_the_named_faces() {
        // In storage coordinates (y down) this triangle is counter-clockwise in GL terms
        // when it turns clockwise on screen: (1,1) → (1,7) → (7,1).
        let (a, b, c) = (vertex(1.0, 1.0), vertex(1.0, 7.0), vertex(7.0, 1.0));
        for (cull, front_ccw, drawn) in [
            (None, true, true),
            (Some(CullFaceMode::Back), true, true),
            (Some(CullFaceMode::Front), true, false),
            (Some(CullFaceMode::Front), false, true),
            (Some(CullFaceMode::FrontAndBack), true, false),
        ] {
            let mut fb = Framebuffer::new(8, 8, 0).unwrap();
            draw(&mut fb, [&a, &b, &c], &Faces { cull, front_ccw }, &WHITE);
            let any = coverage(&fb).contains(&1);
            assert_eq!(any, drawn, "cull {cull:?} front_ccw {front_ccw}");
        }
    }

    #[test]
    fn smooth_colour_at_a_centre_is_the_barycentric_value() {
        let mut fb = Framebuffer::new(4, 4, 0).unwrap();
        let mut a = vertex(0.0, 0.0);
        let mut b = vertex(4.0, 0.0);
        let mut c = vertex(0.0, 4.0);
        a.attr[..4].copy_from_slice(&[0.0, 0.0, 0.0, 1.0]);
        b.attr[..4].copy_from_slice(&[1.0, 0.0, 0.0, 1.0]);
        c.attr[..4].copy_from_slice(&[0.0, 1.0, 0.0, 1.0]);
        let smooth = Shading::Smooth {
            primary: 0,
            secondary: None,
        };
        draw(&mut fb, [&a, &b, &c], &FACES, &smooth);
        // Pixel (1, 0) has its centre at (1.5, 0.5): red 1.5/4, green 0.5/4.
        let px = fb.color()[1];
        assert_eq!(px[0], unorm8(1.5 / 4.0));
        assert_eq!(px[1], unorm8(0.5 / 4.0));
    }

    /// The AVX2 kernel (`smooth_plain_avx2`, in `draw_placed` once installed) draws the
    /// scalar code's pixels: the same colour and depth bits, over random smooth
    /// triangles from a pixel to the whole buffer (small boxes with their mask, narrow
    /// ones with lane coverage, wide ones walked, at the right edge), GL_LESS and
    /// GL_LEQUAL, with and without a secondary colour and a polygon offset, colours and
    /// depths beyond [0, 1] (NaN and infinities too), with and without a scissor
    /// rectangle, into one target, two of interleaved rows or bands of rows, and into a
    /// buffer narrower than eight pixels (the scalar fallback); the installed kernel and
    /// each other one the CPU can run (AVX2, AVX-512). On a CPU without AVX2 and FMA
    /// nothing is installed and the scalar loop is compared with itself.
    #[test]
    fn span_kernel_draws_the_scalar_pixels() {
        crate::ffi::use_cpu_features();
        // Every kernel the CPU can run, besides the installed one (`draw_placed`).
        let kernels = crate::ffi::span_kernels();
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
            && std::env::var_os("LITGL_NO_AVX2").is_none()
        {
            assert!(!kernels.is_empty(), "no span kernel for this CPU");
        }
        let odd = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 1e30];
        let mut r = crate::pipeline::TestRng(0x5BA4_C0DE);
        let (mut few, mut masked, mut narrow, mut wide) = (0, 0, 0, 0);
        for (w, h) in [(40, 30), (6, 12)] {
            for round in 0..300 {
                let lequal = round % 2 == 1;
                let mut fbs = [(); 2].map(|_| Framebuffer::new(w, h, 24).unwrap());
                let mut state = fragment_state(&fbs[0]);
                state.depth_func = Some(if lequal {
                    DepthFunc::Lequal
                } else {
                    DepthFunc::Less
                });
                if round % 4 == 1 && w > 10 {
                    // A scissor rectangle: boxes are cut to it, not to the buffer.
                    state.clip_rect = PixelRect {
                        x0: 3,
                        y0: 2,
                        x1: w - 5,
                        y1: h - 3,
                    };
                }
                let fill = r.below(1 << 24) as u32;
                for fb in &mut fbs {
                    fb.clear_depth(fb.bounds(), fill);
                }
                // Each kernel the CPU can run draws too, each into its own buffer.
                let mut others: Vec<Framebuffer> = kernels
                    .iter()
                    .map(|_| {
                        let mut fb = Framebuffer::new(w, h, 24).unwrap();
                        fb.clear_depth(fb.bounds(), fill);
                        fb
                    })
                    .collect();
                let secondary = (round % 3 == 0).then_some(4);
                let shading = Shading::Smooth {
                    primary: 0,
                    secondary,
                };
                let offset = PolygonOffset {
                    factor: 1.5,
                    units: 2.0 / 16777215.0,
                };
                let offset = (round % 5 == 0).then_some(&offset);
                let [reference, kernel] = &mut fbs;
                let mut whole = Target::new(reference, &state);
                let split_of = |fb| match round % 3 {
                    0 => split_targets(fb, &state, 1, 2),
                    1 => split_targets(fb, &state, 2, 2),
                    _ => band_targets(fb, &state, 4),
                };
                let mut split = split_of(kernel);
                let mut other_splits: Vec<_> = others.iter_mut().map(split_of).collect();
                for _ in 0..40 {
                    let spread = [2.0, 7.0, 40.0][r.below(3) as usize];
                    let (cx, cy) = (r.f(-2.0, w as f32 + 2.0), r.f(-2.0, h as f32 + 2.0));
                    let v: [WinVertex; 3] = std::array::from_fn(|_| {
                        let mut v = vertex(
                            cx + r.f(-spread, spread),
                            cy + r.f(-spread * 2.0, spread * 2.0),
                        );
                        v.z = r.f(-0.1, 1.1);
                        v.inv_w = r.f(0.25, 2.0);
                        for a in &mut v.attr[..8] {
                            *a = r.f(-0.2, 1.2);
                        }
                        if r.below(16) == 0 {
                            v.attr[r.below(8) as usize] = odd[r.below(5) as usize];
                            v.z = [v.z, f32::NAN, -0.0][r.below(3) as usize];
                        }
                        v
                    });
                    let v = [&v[0], &v[1], &v[2]];
                    let (Some(placed), faces) = (Placed::new(&whole, v), &FACES) else {
                        continue;
                    };
                    let Some(covered) = Covered::new(&placed, faces) else {
                        continue;
                    };
                    let (x0, x1, _, _) = covered.spans.bounds;
                    match (covered.spans.mask, x1 - x0 < 8) {
                        // A pixel or two are taken one at a time.
                        (Some(m), _) if m.count_ones() <= 2 => few += 1,
                        (Some(_), _) => masked += 1,
                        (None, true) => narrow += 1,
                        (None, false) => wide += 1,
                    }
                    let t = PlacedTriangle {
                        v,
                        covered: &covered,
                        shading: [&shading, &shading],
                        offset,
                    };
                    draw_placed_with::<Emulated, SmoothPlainFn>(&mut whole, &t, None);
                    for target in &mut split {
                        draw_placed(target, &t);
                    }
                    for (targets, (_, k)) in other_splits.iter_mut().zip(&kernels) {
                        for target in targets {
                            draw_placed_with::<Native, _>(target, &t, Some(*k));
                        }
                    }
                }
                drop((whole, split, other_splits));
                assert_eq!(reference.color(), kernel.color(), "{w}x{h} round {round}");
                assert_eq!(reference.depth(), kernel.depth(), "{w}x{h} round {round}");
                for (fb, (name, _)) in others.iter().zip(&kernels) {
                    let at = format!("{w}x{h} round {round}, {name}");
                    assert_eq!(reference.color(), fb.color(), "{at}");
                    assert_eq!(reference.depth(), fb.depth(), "{at}");
                }
            }
        }
        assert!(
            few > 1000 && masked > 1000 && narrow > 1000 && wide > 1000,
            "{few} {masked} {narrow} {wide}"
        );
    }

    /// `place_lanes` (the portable kernel, and the AVX2 and AVX-512 ones where the CPU has
    /// them) finds
    /// what `Placed::in_rect` and `Covered::new` do: the same empty triangles, and for a
    /// box of at most 2 x 2 pixels the same bounds, mask and facing (`Kept`), on random
    /// triangles of about a pixel, some of zero area, some beyond the lanes' exact range
    /// or the clip rectangle.
    #[test]
    fn place_lanes_is_placed_and_covered() {
        crate::ffi::use_cpu_features();
        // Every kernel the CPU can run, not only the installed one.
        let kernels = crate::ffi::place_kernels();
        let mut r = crate::pipeline::TestRng(0x5EED_1A7E);
        let faces = [
            Faces {
                cull: None,
                front_ccw: true,
            },
            Faces {
                cull: Some(CullFaceMode::Back),
                front_ccw: false,
            },
        ];
        let (mut tiny, mut scalar) = (0, 0);
        for round in 0..40_000 {
            let clip = PixelRect {
                x0: 3,
                y0: 2,
                x1: 60,
                y1: 50,
            };
            let mut p = LanePositions::default();
            for l in 0..PLACE_LANES {
                // Around a point of the clip rectangle (or beyond, or far away).
                let (cx, cy) = match r.below(8) {
                    0 => (
                        r.below(1 << 22) as i32 * 8 - (1 << 24),
                        r.below(1 << 22) as i32 * 8,
                    ),
                    _ => (
                        r.below(70 * 256) as i32 - 256,
                        r.below(60 * 256) as i32 - 256,
                    ),
                };
                let spread = [64, 300, 700][r.below(3) as usize];
                for k in 0..3 {
                    p.x[k][l] = cx + r.below(spread) as i32 - spread as i32 / 2;
                    p.y[k][l] = cy + r.below(spread) as i32 - spread as i32 / 2;
                }
                if r.below(10) == 0 {
                    // A repeated vertex: zero area.
                    (p.x[2][l], p.y[2][l]) = (p.x[0][l], p.y[0][l]);
                }
            }
            let portable = place_lanes_with(clip, &p, corners_portable);
            assert_eq!(
                place_lanes(clip, &p),
                portable,
                "round {round}: the kernels differ"
            );
            for (name, kernel) in &kernels {
                assert_eq!(kernel(clip, &p), portable, "round {round}: {name} differs");
            }
            for (l, place) in portable.places.iter().enumerate() {
                assert_eq!(
                    (portable.live >> l) & 1 == 1,
                    *place != LanePlace::Empty,
                    "round {round} lane {l}: live"
                );
                let f = std::array::from_fn(|k| [p.x[k][l], p.y[k][l]]);
                let placed = Placed::in_rect(clip, f, |_, _| true);
                let faces = &faces[round % 2];
                let expected = placed
                    .and_then(|pl| Covered::new(&pl, faces))
                    .map(|c| c.kept());
                match *place {
                    // No pixel, whichever faces are culled.
                    LanePlace::Empty => {
                        let any = placed.and_then(|pl| Covered::new(&pl, &FACES));
                        assert!(any.is_none(), "round {round} lane {l}: empty");
                    }
                    LanePlace::Tiny { ccw, bounds, mask } => {
                        tiny += 1;
                        assert_ne!(mask, 0, "round {round} lane {l}: an empty mask");
                        let got = Kept::tiny(ccw, bounds, mask, faces);
                        assert_eq!(got.is_some(), expected.is_some(), "round {round} lane {l}");
                        if let (Some(g), Some(e)) = (got, expected) {
                            assert_eq!(
                                (g.bounds, g.mask, g.front, g.swap),
                                (e.bounds, e.mask, e.front, e.swap),
                                "round {round} lane {l}"
                            );
                        }
                    }
                    // (Left to `Placed` and `Covered` themselves.)
                    LanePlace::Scalar => scalar += 1,
                }
            }
        }
        // Both outcomes are met often.
        assert!(
            tiny > 20_000 && scalar > 1_000,
            "{tiny} tiny, {scalar} scalar"
        );
    }
}
