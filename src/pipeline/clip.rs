//! Clipping in homogeneous clip space against the six frustum planes (GL 1.5 §2.12).
//!
//! There is no guard band: Mesa's OSMesa path through llvmpipe clips every triangle and
//! line that crosses a plane, so new vertices (and so new snapped positions) appear exactly
//! where the clipper puts them. The algorithm follows Mesa's draw module
//! (`draw_pipe_clip.c`): Sutherland–Hodgman over the planes in the order right, left, top,
//! bottom, near, far, each intersection computed from the inside vertex's side, attributes
//! interpolated linearly in clip space, and any NaN or infinite plane distance discarding
//! the primitive.

use super::transform::ShadedVertex;
use super::viewport::{MAX_ATTRS, ViewportTransform, WinVertex};

/// The clip planes as (a, b, c, d): inside when a·x + b·y + c·z + d·w ≥ 0. Bit i of a
/// vertex's clip mask refers to `PLANES[i]`.
pub const PLANES: [[f32; 4]; 6] = [
    [-1.0, 0.0, 0.0, 1.0],
    [1.0, 0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0, 1.0],
    [0.0, 1.0, 0.0, 1.0],
    [0.0, 0.0, 1.0, 1.0],
    [0.0, 0.0, -1.0, 1.0],
];

/// The most vertices a triangle can have after six planes: each plane adds at most one.
const MAX_VERTICES: usize = 3 + 6 + 1;

#[derive(Clone, Copy, Debug, Default)]
struct ClipPoint {
    clip: [f32; 4],
    /// The distances to the user clip planes.
    user: [f32; 6],
    win: WinVertex,
    /// Whether the edge from this vertex to the next is an edge of the original polygon.
    edge: bool,
}

/// The convex polygon left of a clipped triangle, in window coordinates.
#[derive(Clone, Debug, Default)]
pub struct ClipPolygon {
    len: usize,
    vertices: [WinVertex; MAX_VERTICES],
    edges: [bool; MAX_VERTICES],
}

impl ClipPolygon {
    /// The polygon's vertices, in the order the clipper produced them.
    pub fn vertices(&self) -> &[WinVertex] {
        &self.vertices[..self.len]
    }

    /// For each vertex, whether the edge to the next vertex is part of an edge of the
    /// original triangle that was flagged (edges made along a clip plane never are, as in
    /// Mesa, so polygon mode GL_LINE does not outline the frustum).
    pub fn edges(&self) -> &[bool] {
        &self.edges[..self.len]
    }
}

/// The signed distance to a plane, summed left to right as Mesa's `dot4` does.
#[inline]
fn distance(c: &[f32; 4], plane: &[f32; 4]) -> f32 {
    c[0] * plane[0] + c[1] * plane[1] + c[2] * plane[2] + c[3] * plane[3]
}

/// The distance of a point to plane `index`: one of the six frustum planes, or (6 + i)
/// user plane i, whose distance the vertex carries (Mesa's clip distances, interpolated
/// for the clipper's new vertices).
#[inline]
fn plane_distance(p: &ClipPoint, index: usize) -> f32 {
    if index < 6 {
        distance(&p.clip, &PLANES[index])
    } else {
        p.user[index - 6]
    }
}

#[inline]
fn lerp4(t: f32, out: &[f32; 4], inside: &[f32; 4]) -> [f32; 4] {
    let mut r = [0.0; 4];
    for i in 0..4 {
        r[i] = out[i] + t * (inside[i] - out[i]);
    }
    r
}

/// A new vertex at parameter `t` from `out` towards `inside`.
fn interpolate(
    t: f32,
    out: &ClipPoint,
    inside: &ClipPoint,
    vt: &ViewportTransform,
    attrs: usize,
) -> ClipPoint {
    let clip = lerp4(t, &out.clip, &inside.clip);
    let mut user = [0.0f32; 6];
    for (k, u) in user.iter_mut().enumerate() {
        *u = out.user[k] + t * (inside.user[k] - out.user[k]);
    }
    let mut attr = [0.0; MAX_ATTRS];
    for (k, a) in attr.iter_mut().enumerate().take(attrs) {
        let (o, i) = (out.win.attr[k], inside.win.attr[k]);
        *a = o + t * (i - o);
    }
    ClipPoint {
        clip,
        user,
        win: vt.to_window_clipped(&clip, attr),
        edge: false,
    }
}

/// Clips a triangle against the planes named in `mask`, interpolating the first `attrs`
/// attributes. Returns false when nothing is left (or a distance was NaN or infinite);
/// otherwise `out` holds a convex polygon.
pub fn clip_triangle(
    tri: [&ShadedVertex; 3],
    mask: u16,
    vt: &ViewportTransform,
    attrs: usize,
    edges: super::assembly::EdgeFlags,
    out: &mut ClipPolygon,
) -> bool {
    let mut a = [ClipPoint::default(); MAX_VERTICES + 1];
    let mut b = [ClipPoint::default(); MAX_VERTICES + 1];
    for (i, (slot, v)) in a.iter_mut().zip(tri).enumerate() {
        *slot = ClipPoint {
            clip: v.clip,
            user: v.user,
            win: v.win,
            edge: edges & (1 << i) != 0,
        };
    }
    let (mut input, mut output) = (&mut a, &mut b);
    let mut n = 3;
    for plane_index in 0..12 {
        if mask & (1 << plane_index) == 0 {
            continue;
        }
        if n < 3 {
            break;
        }
        let mut prev = input[0];
        let mut dp_prev = plane_distance(&prev, plane_index);
        if !dp_prev.is_finite() {
            return false;
        }
        input[n] = input[0];
        let mut count = 0;
        for &vert in &input[1..=n] {
            let dp = plane_distance(&vert, plane_index);
            if !dp.is_finite() {
                return false;
            }
            let different_sign;
            if dp_prev >= 0.0 {
                output[count] = prev;
                count += 1;
                different_sign = dp < 0.0;
            } else {
                different_sign = dp >= 0.0;
            }
            if different_sign {
                let denom = dp - dp_prev;
                // Divide from the side of the vertex nearer the plane, as Mesa does, so
                // that t stays in [0, 1/2] and the division is well conditioned.
                let mut new = if dp < 0.0 {
                    if -dp < dp_prev {
                        interpolate(dp / denom, &vert, &prev, vt, attrs)
                    } else {
                        interpolate(-dp_prev / denom, &prev, &vert, vt, attrs)
                    }
                } else if -dp_prev < dp {
                    interpolate(-dp_prev / denom, &prev, &vert, vt, attrs)
                } else {
                    interpolate(dp / denom, &vert, &prev, vt, attrs)
                };
                // Leaving, the new vertex starts an edge along the plane (not drawn);
                // entering, it starts the rest of the edge prev → vert.
                new.edge = dp >= 0.0 && prev.edge;
                output[count] = new;
                count += 1;
            }
            prev = vert;
            dp_prev = dp;
        }
        std::mem::swap(&mut input, &mut output);
        n = count;
    }
    if n < 3 {
        return false;
    }
    out.len = n;
    for (i, p) in input[..n].iter().enumerate() {
        out.vertices[i] = p.win;
        out.edges[i] = p.edge;
    }
    true
}

/// Clips a line, interpolating the first `attrs` attributes; returns its new end points,
/// or None when nothing is left.
pub fn clip_line(
    v0: &ShadedVertex,
    v1: &ShadedVertex,
    vt: &ViewportTransform,
    attrs: usize,
) -> Option<(WinVertex, WinVertex)> {
    let mask = v0.clip_mask | v1.clip_mask;
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    let point = |v: &ShadedVertex| ClipPoint {
        clip: v.clip,
        user: v.user,
        win: v.win,
        edge: true,
    };
    let (p0, p1) = (point(v0), point(v1));
    for plane_index in 0..12 {
        if mask & (1 << plane_index) == 0 {
            continue;
        }
        let dp0 = plane_distance(&p0, plane_index);
        let dp1 = plane_distance(&p1, plane_index);
        if !dp0.is_finite() || !dp1.is_finite() {
            return None;
        }
        if dp1 < 0.0 {
            t1 = t1.max(dp1 / (dp1 - dp0));
        }
        if dp0 < 0.0 {
            t0 = t0.max(dp0 / (dp0 - dp1));
        }
        if t0 + t1 >= 1.0 {
            return None;
        }
    }
    let w0 = if v0.clip_mask != 0 {
        interpolate(t0, &p0, &p1, vt, attrs).win
    } else {
        v0.win
    };
    let w1 = if v1.clip_mask != 0 {
        interpolate(t1, &p1, &p0, vt, attrs).win
    } else {
        v1.win
    };
    Some((w0, w1))
}

#[cfg(test)]
mod tests {
    use super::super::transform::clip_mask;
    use super::*;
    use crate::state::{DepthRange, Viewport};

    fn vt() -> ViewportTransform {
        let vp = Viewport {
            x: 0,
            y: 0,
            width: 100,
            height: 100,
        };
        ViewportTransform::new(&vp, &DepthRange::default(), 100)
    }

    fn vertex(clip: [f32; 4]) -> ShadedVertex {
        ShadedVertex {
            clip,
            clip_mask: clip_mask(&clip),
            pad: 0,
            user: [0.0; 6],
            win: vt().to_window(&clip, [1.0; MAX_ATTRS]),
        }
    }

    #[test]
    fn triangle_crossing_the_right_plane_gains_a_vertex() {
        let t = [
            vertex([0.0, 0.0, 0.0, 1.0]),
            vertex([3.0, 0.0, 0.0, 1.0]),
            vertex([0.0, 0.5, 0.0, 1.0]),
        ];
        let mask = t[0].clip_mask | t[1].clip_mask | t[2].clip_mask;
        assert_eq!(mask, 1);
        let mut p = ClipPolygon::default();
        assert!(clip_triangle(
            [&t[0], &t[1], &t[2]],
            mask,
            &vt(),
            4,
            0b111,
            &mut p
        ));
        let xs: Vec<f32> = p.vertices().iter().map(|v| v.x).collect();
        assert_eq!(p.vertices().len(), 4);
        // The right plane x = w maps to window x = 100.
        assert!(xs.iter().all(|&x| x <= 100.0));
        assert_eq!(xs.iter().filter(|&&x| x == 100.0).count(), 2);
    }

    #[test]
    fn triangle_outside_one_plane_entirely_is_dropped_by_the_clipper() {
        let t = [
            vertex([2.0, 0.0, 0.0, 1.0]),
            vertex([3.0, 0.0, 0.0, 1.0]),
            vertex([2.0, 0.5, 0.0, 1.0]),
        ];
        let mut p = ClipPolygon::default();
        assert!(!clip_triangle(
            [&t[0], &t[1], &t[2]],
            1,
            &vt(),
            4,
            0b111,
            &mut p
        ));
    }

    #[test]
    fn nan_distance_discards_the_triangle() {
        let t = [
            vertex([f32::NAN, 0.0, 0.0, 1.0]),
            vertex([3.0, 0.0, 0.0, 1.0]),
            vertex([0.0, 0.5, 0.0, 1.0]),
        ];
        let mut p = ClipPolygon::default();
        assert!(!clip_triangle(
            [&t[0], &t[1], &t[2]],
            1,
            &vt(),
            4,
            0b111,
            &mut p
        ));
    }

    #[test]
    fn line_is_cut_at_both_ends() {
        let a = vertex([-2.0, 0.0, 0.0, 1.0]);
        let b = vertex([2.0, 0.0, 0.0, 1.0]);
        let (wa, wb) = clip_line(&a, &b, &vt(), 4).unwrap();
        assert_eq!((wa.x, wb.x), (0.0, 100.0));
    }

    #[test]
    fn line_outside_is_dropped() {
        let a = vertex([-2.0, 2.0, 0.0, 1.0]);
        let b = vertex([2.0, 4.0, 0.0, 1.0]);
        assert!(clip_line(&a, &b, &vt(), 4).is_none());
    }
}
