//! The drawing pipeline: what happens to a batch of glBegin/glEnd vertices when it is drawn.
//!
//! Stages, in the order data flows (one module each):
//! `assembly` (batches and primitive decomposition) → `transform` (object → clip space,
//! vertex colour) → `clip` (homogeneous clipping) → `viewport` (divide, viewport, snapping
//! conventions) → `raster` (triangles, lines, points) → `fragment` (depth test, colour write).
//!
//! The reference for every pixel the specification leaves open is Mesa 22.3.6 llvmpipe,
//! so the pipeline follows its structure where that changes pixels: a draw whose vertices
//! all pass the clip test goes straight to rasterization with llvmpipe's own primitive
//! decomposition; a draw with any vertex outside the clip volume goes through the clipper
//! with Mesa's draw-module decomposition, which splits quads on the other diagonal
//! (see `assembly`). State is read once per batch into a `DrawState`.

pub mod assembly;
pub mod clip;
pub mod fragment;
pub mod lighting;
pub mod raster;
pub mod transform;
pub mod viewport;

use glam::Mat4;

use crate::enums::{PrimitiveMode, ShadeModel};
use crate::framebuffer::{Framebuffer, PixelRect};
use crate::state::State;

pub use assembly::{Batch, BatchVertex, Draw};
pub use fragment::FragmentState;
pub use transform::ShadedVertex;
pub use viewport::ViewportTransform;

/// Everything the pipeline needs from the GL state, computed once per batch.
#[derive(Clone, Debug)]
pub struct DrawState {
    /// Projection × modelview, multiplied in float as Mesa does on the CPU.
    pub mvp: Mat4,
    /// The viewport and depth-range mapping in storage orientation.
    pub viewport: ViewportTransform,
    /// Depth test, masks, scissor.
    pub fragment: FragmentState,
    /// GL_FLAT: every primitive takes its provoking vertex's colour.
    pub flat: bool,
    /// GL_POINT_SIZE.
    pub point_size: f32,
    /// GL_LINE_WIDTH.
    pub line_width: f32,
}

impl DrawState {
    /// Reads the state a batch is drawn with.
    pub fn new(state: &State, fb: &Framebuffer) -> DrawState {
        let t = &state.transform;
        DrawState {
            mvp: *t.projection.top() * *t.modelview.top(),
            viewport: ViewportTransform::new(&t.viewport, &t.depth_range, fb.height()),
            fragment: FragmentState::new(state, fb),
            flat: state.raster.shade_model == ShadeModel::Flat,
            point_size: state.raster.point_size,
            line_width: state.raster.line_width,
        }
    }
}

/// Reusable per-batch memory, so that drawing allocates nothing once warmed up.
#[derive(Debug, Default)]
pub struct Scratch {
    shaded: Vec<ShadedVertex>,
}

/// Draws every draw of `batch` into `fb`.
pub fn draw_batch(ds: &DrawState, fb: &mut Framebuffer, batch: &Batch, scratch: &mut Scratch) {
    if ds.fragment.clip_rect.is_empty() {
        return;
    }
    for draw in batch.draws() {
        let vertices = &batch.vertices()[draw.start..draw.start + draw.count];
        scratch.shaded.clear();
        transform::shade_vertices(ds, vertices, &mut scratch.shaded);
        draw_shaded(ds, fb, draw.mode, &scratch.shaded);
    }
}

/// Decomposes one draw of shaded vertices and rasterizes its primitives.
fn draw_shaded(ds: &DrawState, fb: &mut Framebuffer, mode: PrimitiveMode, v: &[ShadedVertex]) {
    let any_clipped = v.iter().any(|s| s.clip_mask != 0);
    let mut target = fragment::Target::new(fb, &ds.fragment);
    match mode {
        PrimitiveMode::Points => {
            for s in v {
                if s.clip_mask == 0 {
                    raster::point::draw_point(&mut target, s, ds.point_size);
                }
            }
        }
        PrimitiveMode::Lines | PrimitiveMode::LineStrip | PrimitiveMode::LineLoop => {
            assembly::for_each_line(mode, v.len(), |a, b| {
                let flat = ds.flat.then_some(v[b].win.color);
                draw_line(ds, &mut target, &v[a], &v[b], flat);
            });
        }
        _ => {
            // Mesa's draw module takes the whole draw through its pipeline (and so its
            // decomposition) as soon as one vertex needs clipping: draw_pt_fetch_shade_pipeline_llvm.c.
            let path = if any_clipped {
                assembly::Path::Pipeline
            } else {
                assembly::Path::Direct
            };
            assembly::for_each_triangle(mode, v.len(), path, ds.flat, |tri, provoking| {
                let flat = ds.flat.then_some(v[provoking].win.color);
                draw_triangle(ds, &mut target, [&v[tri[0]], &v[tri[1]], &v[tri[2]]], flat);
            });
        }
    }
}

fn draw_triangle(
    ds: &DrawState,
    target: &mut fragment::Target,
    tri: [&ShadedVertex; 3],
    flat: Option<[f32; 4]>,
) {
    let or = tri[0].clip_mask | tri[1].clip_mask | tri[2].clip_mask;
    if or == 0 {
        raster::triangle::draw_triangle(target, [&tri[0].win, &tri[1].win, &tri[2].win], flat);
        return;
    }
    if tri[0].clip_mask & tri[1].clip_mask & tri[2].clip_mask != 0 {
        return;
    }
    let mut polygon = clip::ClipPolygon::default();
    if !clip::clip_triangle(tri, or, &ds.viewport, &mut polygon) {
        return;
    }
    // The clipper emits a fan whose last vertex is the polygon's first (Mesa emit_poly
    // with last-vertex provoking); flat colour comes from the original provoking vertex.
    let p = polygon.vertices();
    for i in 2..p.len() {
        raster::triangle::draw_triangle(target, [&p[i - 1], &p[i], &p[0]], flat);
    }
}

fn draw_line(
    ds: &DrawState,
    target: &mut fragment::Target,
    a: &ShadedVertex,
    b: &ShadedVertex,
    flat: Option<[f32; 4]>,
) {
    if a.clip_mask | b.clip_mask == 0 {
        raster::line::draw_line(target, &a.win, &b.win, ds.line_width, flat);
        return;
    }
    if a.clip_mask & b.clip_mask != 0 {
        return;
    }
    if let Some((wa, wb)) = clip::clip_line(a, b, &ds.viewport) {
        raster::line::draw_line(target, &wa, &wb, ds.line_width, flat);
    }
}

/// The pixels a batch may touch: the framebuffer, cut by the scissor box when enabled.
pub fn clip_rect(state: &State, fb: &Framebuffer) -> PixelRect {
    let bounds = fb.bounds();
    if !state.color.scissor_test {
        return bounds;
    }
    let [x, y, w, h] = state.color.scissor;
    // The scissor box is in GL window coordinates (y up); storage rows run top down.
    let x0 = x.max(0);
    let x1 = (x as i64 + w.max(0) as i64).min(fb.width() as i64) as i32;
    let gy0 = y.max(0);
    let gy1 = (y as i64 + h.max(0) as i64).min(fb.height() as i64) as i32;
    PixelRect {
        x0,
        x1,
        y0: fb.height() - gy1,
        y1: fb.height() - gy0,
    }
    .intersect(&bounds)
}
