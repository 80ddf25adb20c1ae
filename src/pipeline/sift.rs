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
//! Only filled polygon modes (triangles, strips, fans, quads, quad strips, polygons)
//! with no user clip plane are sifted, decomposed as `draw_shaded` decomposes them
//! (`assembly::triangle`): the others keep its walk (unfilled polygon modes and line
//! stipple need the draw's order, user planes the clipper).

use super::raster::triangle::{
    self, Covered, Kept, LanePlace, LanePositions, PLACE_LANES, PlacedTriangle, Shading,
};
use super::{Draw, DrawState, VertexSource, batch_shadings, draw_polygon, with_shadings_of};
use crate::enums::PrimitiveMode;
use crate::framebuffer::PixelRect;
use crate::pipeline::assembly::{self, ALL_EDGES};
use crate::pipeline::fragment::{Target, band_index, band_owner};
use crate::pipeline::transform::NOT_SNAPPED;

/// Batches with fewer triangles are walked by every thread (`draw_shaded`): the sift's
/// second hand-off to the pool costs more than it saves.
pub(super) const SIFT_TRIANGLES: usize = 4096;

/// A triangle that may write pixels of a target: its vertices (map entries, in the
/// order `assembly::triangle` gives them), its provoking vertex, and either its coverage
/// or the mark that it needs the clipper.
#[derive(Clone, Copy, Debug)]
pub(super) struct Survivor {
    ids: [u32; 3],
    provoking: u32,
    /// None: a vertex lies outside the view volume, so it takes `draw_polygon`.
    kept: Option<Kept>,
}

/// Whether `draws` are sifted: filled polygon modes without user planes, at least
/// SIFT_TRIANGLES triangles of them.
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
        if !is_polygon_mode(d.mode) {
            return false;
        }
        total += assembly::triangle_count(d.mode, d.count);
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

/// Whether `mode` decomposes into triangles (a draw of it may still hold none).
fn is_polygon_mode(mode: PrimitiveMode) -> bool {
    !matches!(
        mode,
        PrimitiveMode::Points
            | PrimitiveMode::Lines
            | PrimitiveMode::LineLoop
            | PrimitiveMode::LineStrip
    )
}

/// Sifts share `share` of `shares` of the triangles of `draws` into `lists`, one per
/// target (cleared first; the targets own interleaved bands of `band` rows, as
/// `fragment::split_targets` makes them, within the clip rectangle `clip`): each
/// triangle that can write a pixel a target owns goes to that target's list, in
/// primitive order.
pub(super) fn sift_share<'a, V: VertexSource<'a>>(
    ds: &DrawState,
    draws: &[Draw],
    vertices: impl Fn(&Draw) -> V,
    (clip, band): (PixelRect, usize),
    (share, shares): (usize, usize),
    lists: &mut [Vec<Survivor>],
) {
    for l in lists.iter_mut() {
        l.clear();
    }
    let total: usize = draws
        .iter()
        .map(|d| assembly::triangle_count(d.mode, d.count))
        .sum();
    let per = total.div_ceil(shares.max(1));
    let (lo, hi) = (share * per, ((share + 1) * per).min(total));
    // The draws' triangles numbered in turn: this share takes lo..hi.
    let mut first = 0;
    let mut pending = Pending::default();
    let dest = Destination { ds, clip, band };
    for d in draws {
        let n = assembly::triangle_count(d.mode, d.count);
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
        // (Filled, so only the clip masks count; without user planes they are the
        // vertices' clip masks.)
        let path = assembly::Path::of_draw(d.mode, true, || masks.iter().any(|&k| k != 0));
        if d.mode == PrimitiveMode::Triangles {
            // A list's triangles are its map's and masks' triples, walked as such
            // (through `assembly::triangle`, the API benchmark's triangles, all dropped
            // here, took 1.7x the instructions of `draw_shaded`'s walk of the triples).
            let range = 3 * from..3 * to;
            let (Some(m), Some(k)) = (map.get(range.clone()), masks.get(range)) else {
                continue;
            };
            let chunk = 3 * OUTSIDE_CHUNK;
            for (m, k) in m.chunks(chunk).zip(k.chunks(chunk)) {
                if outside_one_plane(k) || each_inside_with_a_vertex_twice(m, k) {
                    continue;
                }
                for (m, k) in m.chunks_exact(3).zip(k.chunks_exact(3)) {
                    let (ids, k) = ([m[0], m[1], m[2]], [k[0], k[1], k[2]]);
                    sift_one(&v, ids, m[2], k, &mut pending, &dest, lists);
                }
            }
            continue;
        }
        if d.mode == PrimitiveMode::TriangleStrip {
            // Triangle i of a strip has vertices i, i + 1 and i + 2 only: walked as
            // windows of the map and masks, each ordered by `assembly::triangle` (with a
            // lookup and bounds test in the whole map for each of its seven entries, the
            // sphere strips' sift took 1.07x the instructions). (The masks' order does
            // not count: `sift_one` only ands and ors them.)
            let range = from..to + 2;
            let (Some(m), Some(k)) = (map.get(range.clone()), masks.get(range)) else {
                continue;
            };
            // Chunks of OUTSIDE_CHUNK triangles: those of c0..c1 have the vertices
            // c0..c1 + 2 (relative to `from`).
            for c0 in (0..to - from).step_by(OUTSIDE_CHUNK) {
                let c1 = (c0 + OUTSIDE_CHUNK).min(to - from);
                let (Some(m), Some(k)) = (m.get(c0..c1 + 2), k.get(c0..c1 + 2)) else {
                    continue;
                };
                if outside_one_plane(k) {
                    continue;
                }
                for (j, (m, k)) in m.windows(3).zip(k.windows(3)).enumerate() {
                    let i = from + c0 + j;
                    // (Its vertices and provoking vertex as `assembly::triangle` orders
                    // them, within the window that starts at vertex i.)
                    let (t, p, _) = assembly::triangle(d.mode, d.count, path, ds.flat, i);
                    let at = |x: usize| m[x.wrapping_sub(i) % 3];
                    let ids = t.map(at);
                    sift_one(
                        &v,
                        ids,
                        at(p),
                        [k[0], k[1], k[2]],
                        &mut pending,
                        &dest,
                        lists,
                    );
                }
            }
            continue;
        }
        for i in from..to {
            let (t, p, _) = assembly::triangle(d.mode, d.count, path, ds.flat, i);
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

/// How many triangles of a list or a strip `sift_share` tests at once for lying wholly
/// outside one plane of the view volume (`outside_one_plane`).
const OUTSIDE_CHUNK: usize = 256;

/// Whether every vertex of `masks` (clip masks) is outside one same plane of the view
/// volume: then so is every triangle of them, and `sift_one` drops each. (The masks of
/// a sifted batch have no user-plane bits, `applies`.) For triangles off the screen, as
/// a program sends for an object out of view, `sift_one`'s test took ~14 instructions a
/// triangle; this and of the masks is vectorized, and where the first vertex is inside
/// (a visible mesh's are, mostly) it is not made at all.
#[inline(always)]
fn outside_one_plane(masks: &[u16]) -> bool {
    masks.first().is_some_and(|&k| k != 0) && masks.iter().fold(u16::MAX, |a, &b| a & b) != 0
}

/// Whether each triangle of a list's map entries `m` and masks `k` (triples) lies
/// inside the view volume and names a vertex twice: `sift_one` drops every one of them
/// then (`super::draws_nothing`), as the API benchmark's degenerate ones. (The entries
/// are tested up to the first triangle without a vertex twice, for a mesh's the first;
/// the masks, an or, only then. Tested triangle by triangle with `draws_nothing`, the
/// degenerate scene's sift took as many instructions as `sift_one`'s.)
#[inline(always)]
fn each_inside_with_a_vertex_twice(m: &[u32], k: &[u16]) -> bool {
    m.chunks_exact(3)
        .all(|t| t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        && k.iter().fold(0, |a, &b| a | b) == 0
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
    // What the map entries and masks alone tell draws nothing, known without a look at
    // the positions (filled, with no user plane: the sifted batches', `applies`).
    if super::draws_nothing(ids, k, true) {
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

/// What placing sifted triangles needs: the draw state, the clip rectangle, and the
/// height of the bands of rows the targets own in turn (`fragment::split_targets`).
#[derive(Clone, Copy)]
struct Destination<'d> {
    ds: &'d DrawState,
    clip: PixelRect,
    band: usize,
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
        let Destination { ds, clip, band } = *to;
        if self.count == 0 {
            return;
        }
        let placed = triangle::place_lanes(clip, &self.positions);
        // The lanes not empty, in order, of the `count` filled.
        let mut live = placed.live & ((1 << self.count) - 1);
        while live != 0 {
            let l = live.trailing_zeros() as usize % PLACE_LANES;
            live &= live - 1;
            let kept = match placed.places[l] {
                // (Not met: an empty lane is not live.)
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
            // The owners of its rows (`fragment::owns_row`): of fewer bands than targets,
            // each band's, else every target. (The box lies in the clip rectangle: its
            // rows are not negative.)
            let [_, _, y0, y1] = kept.bounds.map(|v| v.max(0) as usize);
            let (b0, b1) = (band_index(y0, band), band_index(y1, band));
            let n = lists.len();
            if b1 - b0 + 1 >= n {
                for list in lists.iter_mut() {
                    list.push(s);
                }
            } else {
                for b in b0..=b1 {
                    lists[band_owner(b, n)].push(s);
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
    // (Made for each triangle, its two shadings were ~30 instructions of each one drawn
    // of the sphere benchmark's.)
    let shadings = batch_shadings(ds);
    // The vertices a few survivors ahead are asked for while this one is drawn: the
    // shaded vertices of a large batch are far beyond the caches, and drawing waited on
    // their first loads for about half its time.
    const AHEAD: usize = 6;
    for list in lists {
        for (k, s) in list.iter().enumerate() {
            if let Some(next) = list.get(k + AHEAD) {
                // (The line of each window position: its colour mostly shares it.)
                super::prefetch_all(next.ids.map(|id| &v.at(id).win));
            }
            draw_survivor(ds, target, v, s, (shadings.as_ref(), offset));
        }
    }
}

/// Draws one survivor of the sift, with the batch's shadings when they are the same for
/// every triangle (`super::batch_shadings`), else those of its provoking vertex.
#[inline(always)]
fn draw_survivor<'a, V: VertexSource<'a>>(
    ds: &DrawState,
    target: &mut Target,
    v: V,
    s: &Survivor,
    (shadings, offset): (
        Option<&[Shading; 2]>,
        Option<&crate::pipeline::PolygonOffset>,
    ),
) {
    let t = [v.at(s.ids[0]), v.at(s.ids[1]), v.at(s.ids[2])];
    let provoking = || &v.at(s.provoking).win;
    let Some(kept) = &s.kept else {
        // (A filled triangle: no edge flags or stipple to carry.)
        let mut stipple = 0.0;
        with_shadings_of(ds, shadings, provoking, |sh| {
            draw_polygon(ds, target, t, ALL_EDGES, sh, &mut stipple)
        });
        return;
    };
    // (The snapped positions from the compact array the sift read, not from the
    // vertices: their window positions and colours then lie in one or two cache
    // lines of each vertex, where `fixed` lies in another. Kept triangles have no
    // NOT_SNAPPED vertex.)
    let covered = Covered::from_kept(kept, || s.ids.map(|id| v.snapped(id)));
    with_shadings_of(ds, shadings, provoking, |sh| {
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

    /// What `scene` draws into a `width` x `height` framebuffer (colour and depth), its
    /// numbers from `seed`, walked by every thread (`draw_shaded`) and sifted: the same
    /// pixels, at least `least` of them drawn, or the test fails.
    fn sifts_as_walked(
        seed: u64,
        (width, height): (i32, i32),
        least: usize,
        scene: impl Fn(&mut Context, &mut TestRng),
    ) {
        let draw = |sift: bool| {
            FORCE_LAYOUT.with(|f| f.set(Some(Layout::Interleaved)));
            super::FORCE.with(|f| f.set(Some(sift)));
            let mut r = TestRng(seed);
            let mut c = Context::new(ContextConfig {
                depth_bits: 24,
                stencil_bits: 0,
                accum_bits: 0,
            });
            c.bind_framebuffer(width, height).unwrap();
            scene(&mut c, &mut r);
            FORCE_LAYOUT.with(|f| f.set(None));
            super::FORCE.with(|f| f.set(None));
            let fb = c.framebuffer();
            (fb.color().to_vec(), fb.depth().to_vec())
        };
        let (walked, sifted) = (draw(false), draw(true));
        let drawn = walked.0.iter().filter(|p| **p != walked.0[0]).count();
        assert!(drawn > least, "only {drawn} pixels drawn");
        assert!(walked == sifted, "the sift draws other pixels");
    }

    /// Quads and quad strips, flat and smooth, inside the view volume and crossing it,
    /// non-planar (so that the diagonal a quad is split on shows in the depth buffer):
    /// sifted, they draw the colours and depths of the walk in `draw_shaded`. So do
    /// triangle strips and fans, with back faces culled in half the rounds (so that the
    /// winding of each strip triangle counts, also in a share that starts at an odd
    /// one).
    #[test]
    fn sifted_quads_split_as_drawn() {
        // (200 rows: bands past the threads' count are drawn too.)
        sifts_as_walked(0x0A0D_5EED, (96, 200), 1000, |c, r| {
            c.matrix_mode(GL_PROJECTION);
            c.frustum(-1.0, 1.0, -0.8, 0.8, 1.0, 10.0);
            c.set_enabled(GL_DEPTH_TEST, true);
            c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            for round in 0..64 {
                c.shade_model(if round % 2 == 0 { GL_FLAT } else { GL_SMOOTH });
                let scale = if round % 4 < 2 { 0.8 } else { 3.0 };
                c.set_enabled(GL_CULL_FACE, round % 32 >= 16);
                c.begin(
                    [GL_QUADS, GL_QUAD_STRIP, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN][round % 16 / 4],
                );
                // (71 to 74 vertices: with eight shares or sixteen, some start at an odd
                // triangle of a strip.)
                for _ in 0..71 + round % 4 {
                    c.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
                    c.vertex(r.f(-scale, scale), r.f(-scale, scale), r.f(-6.0, -1.5), 1.0);
                }
                c.end();
                c.finish();
            }
        });
    }

    /// Triangle lists and strips whose stretches lie wholly outside one plane of the
    /// view volume (passed over a chunk at a time, `outside_one_plane`), inside it, or
    /// outside a different plane at each vertex (triangles that cross the view volume,
    /// which must be drawn), in stretches not aligned to the chunks: sifted, they draw
    /// the pixels of the walk in `draw_shaded`.
    #[test]
    fn sifted_chunks_outside_a_plane_draw_as_walked() {
        sifts_as_walked(0x0C4A_11ED, (80, 150), 6000, |c, r| {
            c.set_enabled(GL_DEPTH_TEST, true);
            c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            for mode in [GL_TRIANGLES, GL_TRIANGLE_STRIP] {
                c.begin(mode);
                let mut n = 0;
                for stretch in 0..40 {
                    // A stretch in five outside the right plane (x > w); one inside, then
                    // one inside with every vertex sent twice (so that each list triangle
                    // names a vertex twice: zero area; chunks across the two hold both
                    // kinds); one with each vertex beyond the left or the right plane by
                    // turns (so that its triangles span the view), then the same with
                    // every vertex sent twice.
                    let kind = stretch % 5;
                    let mut last = None;
                    // (Vertices: 100 to 900, three a triangle of a list, one of a
                    // strip, so that stretches start anywhere in a chunk.)
                    for _ in 0..100 + r.f(0.0, 800.0) as usize {
                        let v = match last.take() {
                            Some(v) => v,
                            None => {
                                let x = match kind {
                                    0 => r.f(1.5, 3.0),
                                    1 | 2 => r.f(-0.9, 0.9),
                                    _ if n % 2 == 0 => r.f(-3.0, -1.2),
                                    _ => r.f(1.2, 3.0),
                                };
                                n += 1;
                                let (y, z) = (r.f(-0.9, 0.9), r.f(-0.9, 0.9));
                                let v = ([r.f(0.0, 1.0), r.f(0.0, 1.0)], [x, y, z]);
                                if kind == 2 || kind == 4 {
                                    last = Some(v);
                                }
                                v
                            }
                        };
                        c.color(v.0[0], v.0[1], 0.5, 1.0);
                        c.vertex(v.1[0], v.1[1], v.1[2], 1.0);
                    }
                }
                c.end();
                c.finish();
            }
            // Strips of 64 triangles, each a batch, outside the right plane up to vertex
            // `inside` and inside from it on: for some, the first vertex inside is the
            // last of a share's last triangle (whichever the thread count, the shares
            // are 4 to 16 triangles long), which that triangle's chunk must test too.
            for inside in 2..66 {
                c.begin(GL_TRIANGLE_STRIP);
                for i in 0..66 {
                    let x = if i < inside {
                        r.f(1.5, 3.0)
                    } else {
                        r.f(-0.9, 0.9)
                    };
                    c.color(r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0);
                    c.vertex(x, r.f(-0.9, 0.9), r.f(-0.9, 0.9), 1.0);
                }
                c.end();
                c.finish();
            }
        });
    }
}
