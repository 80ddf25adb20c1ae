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
//! Only filled triangles of the modes that decompose without a path choice (triangles,
//! strips, fans) with no user clip plane are sifted: the others keep the walk of
//! `draw_shaded` (quads split by the path Mesa's draw module takes, polygon modes and
//! line stipple need the draw's order, user planes the clipper).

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
        _ => None,
    }
}

/// Triangle `i` of a draw of `mode` (a sifted one): its vertices by draw index, in
/// `assembly::for_each_triangle`'s order, and its provoking vertex (the last).
#[inline(always)]
fn triangle_at(mode: PrimitiveMode, i: usize) -> ([usize; 3], usize) {
    match mode {
        PrimitiveMode::Triangles => ([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2),
        PrimitiveMode::TriangleStrip if i % 2 == 1 => ([i + 1, i, i + 2], i + 2),
        PrimitiveMode::TriangleStrip => ([i, i + 1, i + 2], i + 2),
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
        for i in from..to {
            let (t, p) = triangle_at(d.mode, i);
            let (Some(&a), Some(&b), Some(&c), Some(&p)) =
                (map.get(t[0]), map.get(t[1]), map.get(t[2]), map.get(p))
            else {
                continue;
            };
            let ids = [a, b, c];
            let (Some(&ka), Some(&kb), Some(&kc)) =
                (masks.get(t[0]), masks.get(t[1]), masks.get(t[2]))
            else {
                continue;
            };
            if ka & kb & kc != 0 {
                // Wholly outside one plane of the view volume: no pixel.
                continue;
            }
            if ka | kb | kc != 0 {
                // Crossing the view volume: every target clips it for itself (after
                // the triangles before it).
                pending.place(&dest, lists);
                for l in lists.iter_mut() {
                    l.push(Survivor {
                        ids,
                        provoking: p,
                        kept: None,
                    });
                }
                continue;
            }
            let f = [v.snapped(a), v.snapped(b), v.snapped(c)];
            if f.contains(&NOT_SNAPPED) {
                // A position that cannot be rasterized: no pixel.
                continue;
            }
            if pending.add(ids, p, f) {
                pending.place(&dest, lists);
            }
        }
    }
    pending.place(&dest, lists);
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
                // Rows in at most two bands: their owners (`fragment::owns_row`).
                let n = lists.len();
                let (first, last) = ((y0 / band) as usize % n, (y1 / band) as usize % n);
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
    for s in lists.flatten() {
        let t = [v.at(s.ids[0]), v.at(s.ids[1]), v.at(s.ids[2])];
        let Some(kept) = &s.kept else {
            // (A filled triangle: no edge flags or stipple to carry.)
            let mut stipple = 0.0;
            with_shadings(ds, &v.at(s.provoking).win, |sh| {
                draw_polygon(ds, target, t, ALL_EDGES, sh, &mut stipple)
            });
            continue;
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
}
