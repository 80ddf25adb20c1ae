//! Triangles: llvmpipe's fixed-point coverage, and attributes evaluated at pixel centres.
//!
//! Snapping is X = round_half_even((x − 0.5)·256) in float, as llvmpipe's SSE setup does
//! (`calc_fixed_position`); triangles of zero fixed-point area are dropped even when they
//! would not be culled. Colours are interpolated perspective-correctly (llvmpipe turns GL
//! colour interpolation into perspective interpolation), in double precision from the
//! unsnapped window positions: Mesa's own float evaluation differs from the exact value
//! only within about 1e-5 of a rounding boundary (mesa-behavior.md §6). Depth is linear in
//! window space.

use super::{Edge, MAX_COORD, Plane, for_each_span, pixel_bounds};
use crate::pipeline::fragment::{Target, unorm8, unorm8x4};
use crate::pipeline::viewport::WinVertex;

/// Snaps a window coordinate to 24.8 fixed point with the pixel centre at 0.
#[inline]
pub fn snap(c: f32) -> i64 {
    ((c - 0.5) * 256.0).round_ties_even() as i64
}

/// Twice the signed area of the snapped triangle, in the orientation llvmpipe uses:
/// positive for a triangle wound counter-clockwise in GL window coordinates.
#[inline]
pub fn fixed_area(x: &[i64; 3], y: &[i64; 3]) -> i64 {
    (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1])
}

/// The plane through three values at three window positions.
fn plane(pos: &[(f64, f64); 3], det: f64, a: [f64; 3]) -> Plane {
    let (x0, y0) = pos[0];
    let (x1, y1) = pos[1];
    let (x2, y2) = pos[2];
    let (da1, da2) = (a[1] - a[0], a[2] - a[0]);
    let dx = (da1 * (y2 - y0) - da2 * (y1 - y0)) / det;
    let dy = (da2 * (x1 - x0) - da1 * (x2 - x0)) / det;
    // Pixel centres are at (px + 0.5, py + 0.5).
    Plane {
        base: a[0] + dx * (0.5 - x0) + dy * (0.5 - y0),
        dx,
        dy,
    }
}

/// Rasterizes one triangle. `flat` is the colour of the whole triangle under GL_FLAT;
/// otherwise the vertex colours are interpolated.
pub fn draw_triangle(target: &mut Target, v: [&WinVertex; 3], flat: Option<[f32; 4]>) {
    if !v
        .iter()
        .all(|w| w.is_finite() && w.x.abs() < MAX_COORD && w.y.abs() < MAX_COORD)
    {
        return;
    }
    let mut x = [snap(v[0].x), snap(v[1].x), snap(v[2].x)];
    let mut y = [snap(v[0].y), snap(v[1].y), snap(v[2].y)];
    let area = fixed_area(&x, &y);
    if area == 0 {
        return;
    }
    if area < 0 {
        // One orientation for the edge functions; attributes keep the original order.
        x.swap(0, 1);
        y.swap(0, 1);
    }
    let edges = [
        Edge::new(x[0], y[0], x[1], y[1]),
        Edge::new(x[1], y[1], x[2], y[2]),
        Edge::new(x[2], y[2], x[0], y[0]),
    ];
    let Some(bounds) = pixel_bounds(&x, &y, &target.clip_rect()) else {
        return;
    };

    let pos = [0, 1, 2].map(|i| (v[i].x as f64, v[i].y as f64));
    let det = (pos[1].0 - pos[0].0) * (pos[2].1 - pos[0].1)
        - (pos[2].0 - pos[0].0) * (pos[1].1 - pos[0].1);
    let degenerate = det == 0.0 || !det.is_finite();
    let make = |a: [f64; 3]| {
        if degenerate {
            Plane::constant(a[2])
        } else {
            plane(&pos, det, a)
        }
    };
    let z = make([v[0].z as f64, v[1].z as f64, v[2].z as f64]);

    match flat {
        Some(color) => {
            let c = unorm8x4(color);
            for_each_span(&edges, bounds, |py, x0, x1| {
                let mut zv = z.at(x0, py);
                for px in x0..=x1 {
                    let i = target.index(px as i32, py as i32);
                    if target.depth_test(i, zv as f32) {
                        target.write_color(i, c);
                    }
                    zv += z.dx;
                }
            });
        }
        None => {
            let w = [v[0].inv_w as f64, v[1].inv_w as f64, v[2].inv_w as f64];
            let q = make(w);
            let channel = |k: usize| make([0, 1, 2].map(|i| v[i].color[k] as f64 * w[i]));
            let planes = [channel(0), channel(1), channel(2), channel(3)];
            for_each_span(&edges, bounds, |py, x0, x1| {
                let mut zv = z.at(x0, py);
                let mut qv = q.at(x0, py);
                let mut cv = planes.map(|p| p.at(x0, py));
                for px in x0..=x1 {
                    let i = target.index(px as i32, py as i32);
                    if target.depth_test(i, zv as f32) {
                        let c = cv.map(|a| unorm8((a / qv) as f32));
                        target.write_color(i, c);
                    }
                    zv += z.dx;
                    qv += q.dx;
                    for (c, p) in cv.iter_mut().zip(&planes) {
                        *c += p.dx;
                    }
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::pipeline::fragment::FragmentState;

    fn fragment_state(fb: &Framebuffer) -> FragmentState {
        FragmentState {
            clip_rect: fb.bounds(),
            depth_func: None,
            depth_write: true,
            depth_max: 16777215.0,
            color_mask: [true; 4],
        }
    }

    fn vertex(x: f32, y: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: [1.0, 1.0, 1.0, 1.0],
        }
    }

    fn coverage(fb: &Framebuffer) -> Vec<u8> {
        fb.color().iter().map(|p| p[0] / 255).collect()
    }

    #[test]
    fn square_from_2_5_to_10_5_covers_columns_2_to_9() {
        // Edges through pixel centres: left edges and GL-bottom edges are inside. In
        // storage rows (y down) the GL-bottom edge is the one at y = 10.5, so storage rows
        // 3..=10 are covered (GL rows 2..=9 of a 13-row window would be the same pixels).
        let mut fb = Framebuffer::new(16, 16, 0).unwrap();
        let st = fragment_state(&fb);
        let mut t = Target::new(&mut fb, &st);
        let (a, b, c, d) = (
            vertex(2.5, 2.5),
            vertex(10.5, 2.5),
            vertex(10.5, 10.5),
            vertex(2.5, 10.5),
        );
        draw_triangle(&mut t, [&a, &b, &c], Some([1.0; 4]));
        draw_triangle(&mut t, [&a, &c, &d], Some([1.0; 4]));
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
            let st = fragment_state(&fb);
            let mut t = Target::new(&mut fb, &st);
            draw_triangle(&mut t, [&p[tri[0]], &p[tri[1]], &p[tri[2]]], Some([1.0; 4]));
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
        let st = fragment_state(&fb);
        let mut t = Target::new(&mut fb, &st);
        let (a, b, c) = (vertex(1.0, 1.0), vertex(6.0, 6.0), vertex(3.5, 3.5001));
        draw_triangle(&mut t, [&a, &b, &c], Some([1.0; 4]));
        assert!(coverage(&fb).iter().all(|&c| c == 0));
    }

    #[test]
    fn smooth_colour_at_a_centre_is_the_exact_barycentric_value() {
        let mut fb = Framebuffer::new(4, 4, 0).unwrap();
        let st = fragment_state(&fb);
        let mut t = Target::new(&mut fb, &st);
        let mut a = vertex(0.0, 0.0);
        let mut b = vertex(4.0, 0.0);
        let mut c = vertex(0.0, 4.0);
        a.color = [0.0, 0.0, 0.0, 1.0];
        b.color = [1.0, 0.0, 0.0, 1.0];
        c.color = [0.0, 1.0, 0.0, 1.0];
        draw_triangle(&mut t, [&a, &b, &c], None);
        // Pixel (1, 0) has its centre at (1.5, 0.5): red 1.5/4, green 0.5/4.
        let px = fb.color()[1];
        assert_eq!(px[0], unorm8(1.5 / 4.0));
        assert_eq!(px[1], unorm8(0.5 / 4.0));
    }
}
