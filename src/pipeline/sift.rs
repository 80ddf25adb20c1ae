//! Triangle setup done once per batch and shared by the drawing threads.
//!
//! In the interleaved layout every drawing thread owns bands of rows, and without this
//! stage each thread walks every triangle of the batch up to the test of its rows: on a
//! finely tessellated mesh (the benchmark sphere's triangles cover a pixel or none) that
//! walk was most of the rasterizer's work, done once per thread. The sift splits the
//! triangles among the threads instead: each decides, for its share, which triangles can
//! write a pixel at all (the view volume, the snapped positions, the pixel box, the
//! area, culling, a small box's coverage) and for which targets, and keeps those in a list
//! per target. Then each thread draws its own lists, the shares in order, so every pixel
//! still sees its triangles in primitive order and the image is the one the other layouts
//! draw, for any number of threads.
//!
//! Only filled triangles, strips, fans, quads and quad strips with no user clip plane
//! are sifted: the others keep the walk of `draw_shaded` (polygon modes and line
//! stipple need the draw's order, user planes the clipper; a polygon is left to it too).

use super::raster::triangle::{
    self, Covered, Kept, LanePlace, LanePositions, PLACE_LANES, PlacedTriangle,
};
use super::{Draw, DrawState, VertexSource, draw_polygon, with_shadings};
use crate::enums::PrimitiveMode;
use crate::framebuffer::PixelRect;
use crate::pipeline::assembly::ALL_EDGES;
use crate::pipeline::fragment::Target;
use crate::pipeline::transform::NOT_SNAPPED;

/// Batches with fewer triangles are walked by every thread (`draw_shaded`): the sift's
/// second hand-off to the pool costs more than it saves.
pub(super) const SIFT_TRIANGLES: usize = 4096;

/// A triangle that may write pixels of a target: its vertices (map entries, in the
/// order `for_each_triangle` gives them), its provoking vertex, and either its coverage
/// or the mark that it needs the clipper.
#[derive(Clone, Copy, Debug)]
pub(super) struct Survivor {
    ids: [u32; 3],
    provoking: u32,
    /// None: a vertex lies outside the view volume, so it takes `draw_polygon`.
    kept: Option<Kept>,
}

/// Whether `draws` are sifted: filled triangles of the sifted modes without user
/// planes, at least SIFT_TRIANGLES of them.
pub(super) fn applies(ds: &DrawState, draws: &[Draw]) -> bool {
    if !enabled() || ds.needs_pipeline() || !ds.user_planes.is_empty() {
        return false;
    }
    #[cfg(test)]
    let least = FORCE
        .with(std::cell::Cell::get)
        .map_or(SIFT_TRIANGLES, |_| 1);
    #[cfg(not(test))]
    let least = SIFT_TRIANGLES;
    let mut total = 0;
    for d in draws {
        match triangles(d) {
            Some(n) => total += n,
            None => return false,
        }
    }
    total >= least
}

/// Whether the sift is used: LITGL_SIFT=0 turns it off (for comparing), as does a
/// unit test's `FORCE` of false.
fn enabled() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    #[cfg(test)]
    if let Some(on) = FORCE.with(std::cell::Cell::get) {
        return on;
    }
    *ON.get_or_init(|| std::env::var_os("LITGL_SIFT").is_none_or(|v| v != "0"))
}

#[cfg(test)]
thread_local! {
    /// The unit tests' choice on this thread: sift every batch that may be (Some(true),
    /// whatever its size) or none (Some(false)).
    pub(super) static FORCE: std::cell::Cell<Option<bool>> = const { std::cell::Cell::new(None) };
}

/// How many triangles a draw of a sifted mode decomposes into (None for other modes).
fn triangles(d: &Draw) -> Option<usize> {
    match d.mode {
        PrimitiveMode::Triangles => Some(d.count / 3),
        PrimitiveMode::TriangleStrip | PrimitiveMode::TriangleFan => {
            Some(d.count.saturating_sub(2))
        }
        PrimitiveMode::Quads => Some(d.count / 4 * 2),
        PrimitiveMode::QuadStrip => Some(d.count.saturating_sub(2) / 2 * 2),
        _ => None,
    }
}

/// How a draw's triangles are numbered: its mode, and for quads and quad strips the
/// split Mesa takes (`assembly::Path`: the pipeline's when a vertex of the draw lies
/// outside the view volume; for quads also whenever shading is flat).
#[derive(Clone, Copy)]
struct Decomposition {
    mode: PrimitiveMode,
    direct: bool,
    flat: bool,
}

/// Triangle `i` of a draw (of a sifted mode): its vertices by draw index, in
/// `assembly::for_each_triangle`'s order, and its provoking vertex.
#[inline(always)]
fn triangle_at(d: Decomposition, i: usize) -> ([usize; 3], usize) {
    match d.mode {
        PrimitiveMode::Triangles => ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2),
        PrimitiveMode::TriangleStrip if i % 2 == 1 => ([i + 1, i, i + 2], i + 2),
        PrimitiveMode::TriangleStrip => ([i, i + 1, i + 2], i + 2),
        PrimitiveMode::Quads => {
            let q = 4 * (i / 2);
            let (second, v3) = (i % 2 == 1, q + 3);
            match (d.direct && !d.flat, second) {
                (true, false) => ([q, q + 1, q + 2], v3),
                (true, true) => ([q, q + 2, v3], v3),
                (false, false) => ([q, q + 1, v3], v3),
                (false, true) => ([q + 1, q + 2, v3], v3),
            }
        }
        PrimitiveMode::QuadStrip => {
            let q = 2 * (i / 2);
            let (a, b, c, dd) = (q, q + 1, q + 2, q + 3);
            // Direct: [a, b, d] then [c, a, d]; the pipeline's the other way round.
            if i.is_multiple_of(2) == d.direct {
                ([a, b, dd], dd)
            } else {
                ([c, a, dd], dd)
            }
        }
        _ => ([0, i + 1, i + 2], i + 2),
    }
}

/// Sifts share `share` of `shares` of the triangles of `draws` into `lists`, one per
/// target of `targets` (cleared first; they own interleaved bands of `band` rows, as
/// `fragment::split_targets` makes them): each triangle that can write a pixel a target
/// owns goes to that target's list, in primitive order.
pub(super) fn sift_share<'a, V: VertexSource<'a>>(
    ds: &DrawState,
    draws: &[Draw],
    vertices: impl Fn(&Draw) -> V,
    (targets, band): (&[Target], usize),
    (share, shares): (usize, usize),
    lists: &mut [Vec<Survivor>],
) {
    for l in lists.iter_mut() {
        l.clear();
    }
    let total: usize = draws.iter().filter_map(triangles).sum();
    let per = total.div_ceil(shares.max(1));
    let (lo, hi) = (share * per, ((share + 1) * per).min(total));
    let Some(clip) = targets.first().map(Target::clip_rect) else {
        return;
    };
    // The draws' triangles numbered in turn: this share takes lo..hi.
    let mut first = 0;
    let mut pending = Pending::default();
    let dest = Destination {
        ds,
        clip,
        targets,
        band: band as i32,
    };
    for d in draws {
        let n = triangles(d).unwrap_or(0);
        let (from, to) = (
            lo.max(first) - first,
            hi.min(first + n).saturating_sub(first),
        );
        first += n;
        if from >= to {
            continue;
        }
        let v = vertices(d);
        let (map, masks) = (v.map(), v.masks());
        let splits = matches!(d.mode, PrimitiveMode::Quads | PrimitiveMode::QuadStrip);
        let how = Decomposition {
            mode: d.mode,
            // (As `draw_shaded` decides it: filled, so only the clip masks count.)
            direct: !(splits && masks.iter().any(|&k| k != 0)),
            flat: ds.flat,
        };
        if d.mode == PrimitiveMode::Triangles {
            // A list's triangles are its map's and masks' triples, walked as such
            // (through `triangle_at`, the API benchmark's triangles, all dropped here,
            // took 1.7x the instructions of `draw_shaded`'s walk of the triples).
            let range = 3 * from..3 * to;
            let (Some(m), Some(k)) = (map.get(range.clone()), masks.get(range)) else {
                continue;
            };
            for (m, k) in m.chunks_exact(3).zip(k.chunks_exact(3)) {
                let (ids, k) = ([m[0], m[1], m[2]], [k[0], k[1], k[2]]);
                sift_one(&v, ids, m[2], k, &mut pending, &dest, lists);
            }
            continue;
        }
        for i in from..to {
            let (t, p) = triangle_at(how, i);
            let (Some(&a), Some(&b), Some(&c), Some(&p)) =
                (map.get(t[0]), map.get(t[1]), map.get(t[2]), map.get(p))
            else {
                continue;
            };
            let (Some(&ka), Some(&kb), Some(&kc)) =
                (masks.get(t[0]), masks.get(t[1]), masks.get(t[2]))
            else {
                continue;
            };
            sift_one(&v, [a, b, c], p, [ka, kb, kc], &mut pending, &dest, lists);
        }
    }
    pending.place(&dest, lists);
}

/// Sifts one triangle (map entries `ids`, provoking `p`, clip masks `k`): dropped, or
/// handed on as crossing the view volume, or left in `pending` to be placed.
#[inline(always)]
fn sift_one<'a, V: VertexSource<'a>>(
    v: &V,
    ids: [u32; 3],
    p: u32,
    k: [u16; 3],
    pending: &mut Pending,
    dest: &Destination,
    lists: &mut [Vec<Survivor>],
) {
    if k[0] & k[1] & k[2] != 0 {
        // Wholly outside one plane of the view volume: no pixel.
        return;
    }
    if k[0] | k[1] | k[2] != 0 {
        // Crossing the view volume: every target clips it for itself (after the
        // triangles before it).
        pending.place(dest, lists);
        for l in lists.iter_mut() {
            l.push(Survivor {
                ids,
                provoking: p,
                kept: None,
            });
        }
        return;
    }
    let [a, b, c] = ids;
    if a == b || b == c || a == c {
        // A vertex twice (a repeated vertex is shaded once: equal map entries): zero
        // area, no pixel (filled, as every sifted triangle is), known without a look at
        // the positions. (The API benchmark's degenerate triangles took 1.5x the
        // instructions before this test.)
        return;
    }
    let f = [v.snapped(a), v.snapped(b), v.snapped(c)];
    if f.contains(&NOT_SNAPPED) {
        // A position that cannot be rasterized: no pixel.
        return;
    }
    if pending.add(ids, p, f) {
        pending.place(dest, lists);
    }
}

/// Lists grown past this many survivors (10 MiB) by a huge batch are let go once it is
/// drawn, rather than held for the context's life.
const KEPT_SURVIVORS: usize = 1 << 18;

/// Lets go of the lists a huge batch grew (see KEPT_SURVIVORS).
pub(super) fn trim(lists: &mut [Vec<Survivor>]) {
    for l in lists {
        if l.capacity() > KEPT_SURVIVORS {
            *l = Vec::new();
        }
    }
}

/// Where sifted triangles go: the targets (interleaved bands of `band` rows) and what
/// their placement needs.
#[derive(Clone, Copy)]
struct Destination<'d, 't, 'f> {
    ds: &'d DrawState,
    clip: PixelRect,
    targets: &'t [Target<'f>],
    band: i32,
}

/// Triangles inside the view volume waiting to be placed PLACE_LANES at a time.
#[derive(Default)]
struct Pending {
    positions: LanePositions,
    ids: [[u32; 3]; PLACE_LANES],
    provoking: [u32; PLACE_LANES],
    count: usize,
}

impl Pending {
    /// Adds a triangle; true when the lanes are full.
    #[inline(always)]
    fn add(&mut self, ids: [u32; 3], provoking: u32, f: [[i32; 2]; 3]) -> bool {
        let l = self.count;
        for (k, v) in f.iter().enumerate() {
            self.positions.x[k][l] = v[0];
            self.positions.y[k][l] = v[1];
        }
        self.ids[l] = ids;
        self.provoking[l] = provoking;
        self.count += 1;
        self.count == PLACE_LANES
    }

    /// Places the waiting triangles and pushes each that can write a pixel onto the
    /// list of every target that owns one of its rows.
    fn place(&mut self, to: &Destination, lists: &mut [Vec<Survivor>]) {
        let Destination {
            ds,
            clip,
            targets,
            band,
        } = *to;
        if self.count == 0 {
            return;
        }
        let placed = triangle::place_lanes(clip, &self.positions);
        for (l, place) in placed.iter().enumerate().take(self.count) {
            let kept = match *place {
                LanePlace::Empty => None,
                LanePlace::Tiny { ccw, bounds, mask } => Kept::tiny(ccw, bounds, mask, &ds.faces),
                LanePlace::Scalar => {
                    let p = &self.positions;
                    let f = std::array::from_fn(|k| [p.x[k][l], p.y[k][l]]);
                    triangle::Placed::in_rect(clip, f, |_, _| true)
                        .and_then(|placed| Covered::new(&placed, &ds.faces))
                        .map(|c| c.kept())
                }
            };
            let Some(kept) = kept else { continue };
            let s = Survivor {
                ids: self.ids[l],
                provoking: self.provoking[l],
                kept: Some(kept),
            };
            let [_, _, y0, y1] = kept.bounds;
            if y1 - y0 < band {
                // Rows in at most two bands: their owners (`fragment::owns_row`), without
                // a division where the band and the target count are powers of two (two
                // divisions a triangle were a tenth of this function's time).
                let n = lists.len();
                let owner = |y: i32| {
                    let b = if band.count_ones() == 1 {
                        (y >> band.trailing_zeros()) as usize
                    } else {
                        (y / band) as usize
                    };
                    if n.is_power_of_two() {
                        b & (n - 1)
                    } else {
                        b % n
                    }
                };
                let (first, last) = (owner(y0), owner(y1));
                lists[first].push(s);
                if last != first {
                    lists[last].push(s);
                }
                continue;
            }
            for (list, target) in lists.iter_mut().zip(targets) {
                if target.owns_any_row(y0.into(), y1.into()) {
                    list.push(s);
                }
            }
        }
        self.count = 0;
    }
}

/// Draws the lists kept for `target` (its list of every share, in share order); `v` is
/// any draw's vertices (map entries name the same vertex in every draw of a batch).
pub(super) fn draw_lists<'a, 'l, V: VertexSource<'a>>(
    ds: &DrawState,
    target: &mut Target,
    v: V,
    lists: impl Iterator<Item = &'l Vec<Survivor>>,
) {
    let offset = ds.offset[2].as_ref();
    // The vertices a few survivors ahead are asked for while this one is drawn: the
    // shaded vertices of a large batch are far beyond the caches, and drawing waited on
    // their first loads for about half its time.
    const AHEAD: usize = 6;
    for list in lists {
        for (k, s) in list.iter().enumerate() {
            if let Some(next) = list.get(k + AHEAD) {
                // (The line of each window position: its colour mostly shares it.)
                for &id in &next.ids {
                    super::prefetch(&v.at(id).win);
                }
            }
            draw_survivor(ds, target, v, s, offset);
        }
    }
}

/// Draws one survivor of the sift.
#[inline(always)]
fn draw_survivor<'a, V: VertexSource<'a>>(
    ds: &DrawState,
    target: &mut Target,
    v: V,
    s: &Survivor,
    offset: Option<&crate::pipeline::PolygonOffset>,
) {
    let t = [v.at(s.ids[0]), v.at(s.ids[1]), v.at(s.ids[2])];
    let Some(kept) = &s.kept else {
        // (A filled triangle: no edge flags or stipple to carry.)
        let mut stipple = 0.0;
        with_shadings(ds, &v.at(s.provoking).win, |sh| {
            draw_polygon(ds, target, t, ALL_EDGES, sh, &mut stipple)
        });
        return;
    };
    // (The snapped positions from the compact array the sift read, not from the
    // vertices: their window positions and colours then lie in one or two cache
    // lines of each vertex, where `fixed` lies in another. Kept triangles have no
    // NOT_SNAPPED vertex.)
    let f = [
        v.snapped(s.ids[0]),
        v.snapped(s.ids[1]),
        v.snapped(s.ids[2]),
    ];
    let covered = Covered::from_kept(kept, f);
    with_shadings(ds, &v.at(s.provoking).win, |sh| {
        let t = PlacedTriangle {
            v: [&t[0].win, &t[1].win, &t[2].win],
            covered: &covered,
            shading: sh,
            offset,
        };
        triangle::draw_placed(target, &t)
    });
}

#[cfg(test)]
mod tests {
    use crate::consts::*;
    use crate::context::{Context, ContextConfig};
    use crate::pipeline::{FORCE_LAYOUT, Layout, TestRng};

    /// Quads and quad strips, flat and smooth, inside the view volume and crossing it,
    /// non-planar (so that the diagonal a quad is split on shows in the depth buffer):
    /// sifted, they draw the colours and depths of the walk in `draw_shaded`.
    #[test]
    fn sifted_quads_split_as_drawn() {
        let draw = |sift: bool| {
            FORCE_LAYOUT.with(|f| f.set(Some(Layout::Interleaved)));
            super::FORCE.with(|f| f.set(Some(sift)));
            let mut r = TestRng(0x0A0D_5EED);
            let mut c = Context::new(ContextConfig {
                depth_bits: 24,
                stencil_bits: 0,
                accum_bits: 0,
            });
            c.bind_framebuffer(96, 80).unwrap();
            c.matrix_mode(GL_PROJECTION);
            c.frustum(-1.0, 1.0, -0.8, 0.8, 1.0, 10.0);
            c.set_enabled(GL_DEPTH_TEST, true);
            c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            for round in 0..16 {
                c.shade_model(if round % 2 == 0 { GL_FLAT } else { GL_SMOOTH });
                let scale = if round % 4 < 2 { 0.8 } else { 3.0 };
                c.begin(if round % 8 < 4 {
                    GL_QUADS
                } else {
                    GL_QUAD_STRIP
                });
                for _ in 0..80 {
                    c.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
                    c.vertex(r.f(-scale, scale), r.f(-scale, scale), r.f(-6.0, -1.5), 1.0);
                }
                c.end();
                c.finish();
            }
            FORCE_LAYOUT.with(|f| f.set(None));
            super::FORCE.with(|f| f.set(None));
            let fb = c.framebuffer();
            (fb.color().to_vec(), fb.depth().to_vec())
        };
        let (walked, sifted) = (draw(false), draw(true));
        let drawn = walked.0.iter().filter(|p| **p != walked.0[0]).count();
        assert!(drawn > 1000, "only {drawn} pixels drawn");
        assert!(walked == sifted, "the sift draws other pixels");
    }
}
