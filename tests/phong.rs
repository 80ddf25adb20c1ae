//! GL_WIN_phong_shading: glShadeModel(GL_PHONG_WIN) evaluates the lighting equation per
//! fragment from the interpolated eye-space normal and position. Checked against an
//! independent per-pixel evaluation written here, for a directional, a positional
//! (attenuated, local viewer) and a spot light, and for the back face under two-sided
//! lighting; and a highlight in the middle of one large triangle appears with Phong
//! shading where Gouraud shading misses it.

use glam::DVec3;
use litgl::Context;
use litgl::consts::*;

const SIZE: i32 = 96;

/// A light of the independent evaluation (eye space).
#[derive(Clone, Copy)]
struct RefLight {
    position: [f64; 4],
    spot_dir: [f64; 3],
    cutoff: f64,
    exponent: f64,
    atten: [f64; 3],
}

/// Diffuse 0.3 (light diffuse 1), specular 1 with shininess 40, no ambient, no emission:
/// the per-channel value of the lighting equation at eye position `p` with unit normal `n`.
fn reference(l: &RefLight, local_viewer: bool, p: DVec3, n: DVec3) -> f64 {
    let light = DVec3::new(l.position[0], l.position[1], l.position[2]);
    let (vp, att) = if l.position[3] != 0.0 {
        let d = light / l.position[3] - p;
        let dist = d.length();
        (
            d / dist,
            1.0 / (l.atten[0] + l.atten[1] * dist + l.atten[2] * dist * dist),
        )
    } else {
        (light.normalize(), 1.0)
    };
    let spot = if l.cutoff == 180.0 {
        1.0
    } else {
        let s = DVec3::from_array(l.spot_dir).normalize();
        let c = -vp.dot(s);
        if c >= l.cutoff.to_radians().cos() {
            c.powf(l.exponent)
        } else {
            0.0
        }
    };
    let eye_dir = if local_viewer {
        -p.normalize()
    } else {
        DVec3::Z
    };
    let h = (vp + eye_dir).normalize();
    let ndl = n.dot(vp);
    let spec = if ndl > 0.0 {
        n.dot(h).max(0.0).powf(40.0)
    } else {
        0.0
    };
    (att * spot * (0.3 * ndl.max(0.0) + spec)).clamp(0.0, 1.0)
}

fn setup(ctx: &mut Context, l: &RefLight, local_viewer: bool, shade: u32) {
    ctx.bind_framebuffer(SIZE, SIZE).unwrap();
    ctx.clear(GL_COLOR_BUFFER_BIT);
    ctx.matrix_mode(GL_PROJECTION);
    ctx.ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    ctx.matrix_mode(GL_MODELVIEW);
    ctx.set_enabled(GL_LIGHTING, true);
    ctx.set_enabled(GL_LIGHT0, true);
    // The vertex normals below are not unit length.
    ctx.set_enabled(GL_NORMALIZE, true);
    let p = l.position.map(|v| v as f32);
    ctx.light(GL_LIGHT0, GL_POSITION, &p);
    ctx.light(GL_LIGHT0, GL_SPOT_DIRECTION, &l.spot_dir.map(|v| v as f32));
    ctx.light(GL_LIGHT0, GL_SPOT_CUTOFF, &[l.cutoff as f32]);
    ctx.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[l.exponent as f32]);
    ctx.light(GL_LIGHT0, GL_CONSTANT_ATTENUATION, &[l.atten[0] as f32]);
    ctx.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &[l.atten[1] as f32]);
    ctx.light(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &[l.atten[2] as f32]);
    ctx.light_model(GL_LIGHT_MODEL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
    ctx.light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, &[local_viewer as i32 as f32]);
    for face in [GL_FRONT, GL_BACK] {
        ctx.material(face, GL_AMBIENT, &[0.0, 0.0, 0.0, 1.0]);
        ctx.material(face, GL_DIFFUSE, &[0.3, 0.3, 0.3, 1.0]);
        ctx.material(face, GL_SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
        ctx.material(face, GL_SHININESS, &[40.0]);
    }
    ctx.shade_model(shade);
}

/// The big triangle: object = eye coordinates (identity modelview), normals tilted
/// outwards so that no vertex sees the highlight in the middle.
const VERTS: [[f32; 3]; 3] = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
const NORMALS: [[f32; 3]; 3] = [[-0.7, -0.7, 1.0], [0.7, -0.7, 1.0], [0.0, 0.9, 1.0]];

fn draw(ctx: &mut Context, order: [usize; 3]) {
    ctx.begin(GL_TRIANGLES);
    for i in order {
        let n = NORMALS[i];
        ctx.normal(n[0], n[1], n[2]);
        let v = VERTS[i];
        ctx.vertex(v[0], v[1], v[2], 1.0);
    }
    ctx.end();
    ctx.finish();
}

/// Compares every covered pixel with the reference; returns (pixels compared, worst
/// difference in levels, value at the centre).
fn compare_with_reference(
    ctx: &Context,
    l: &RefLight,
    local_viewer: bool,
    flip: bool,
) -> (usize, i32, u8) {
    let fb = ctx.framebuffer();
    let win = |v: [f32; 3]| DVec3::new((v[0] as f64 + 1.0) * 48.0, (v[1] as f64 + 1.0) * 48.0, 0.0);
    let p: Vec<DVec3> = VERTS.iter().map(|&v| win(v)).collect();
    let area = (p[1] - p[0]).cross(p[2] - p[0]).z;
    let (mut count, mut worst) = (0, 0);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let c = DVec3::new(x as f64 + 0.5, y as f64 + 0.5, 0.0);
            let b = [
                (p[2] - p[1]).cross(c - p[1]).z / area,
                (p[0] - p[2]).cross(c - p[2]).z / area,
                (p[1] - p[0]).cross(c - p[0]).z / area,
            ];
            // Only pixels well inside, so that coverage rules do not enter.
            if b.iter().any(|&w| w < 0.02) {
                continue;
            }
            let mut n = DVec3::ZERO;
            let mut e = DVec3::ZERO;
            for i in 0..3 {
                // GL_NORMALIZE makes each vertex normal unit length before interpolation.
                n += DVec3::from_array(NORMALS[i].map(|v| v as f64)).normalize() * b[i];
                e += DVec3::from_array(VERTS[i].map(|v| v as f64)) * b[i];
            }
            let n = n.normalize() * if flip { -1.0 } else { 1.0 };
            let want = (reference(l, local_viewer, e, n) * 255.0).round() as i32;
            let got = fb.pixel(x, y).unwrap()[0] as i32;
            worst = worst.max((got - want).abs());
            count += 1;
        }
    }
    (count, worst, fb.pixel(SIZE / 2, SIZE / 2).unwrap()[0])
}

const DIRECTIONAL: RefLight = RefLight {
    position: [0.0, 0.0, 1.0, 0.0],
    spot_dir: [0.0, 0.0, -1.0],
    cutoff: 180.0,
    exponent: 0.0,
    atten: [1.0, 0.0, 0.0],
};

#[test]
fn phong_shows_the_highlight_gouraud_misses() {
    let mut gouraud = Context::new(Default::default());
    setup(&mut gouraud, &DIRECTIONAL, false, GL_SMOOTH);
    draw(&mut gouraud, [0, 1, 2]);
    let mut phong = Context::new(Default::default());
    setup(&mut phong, &DIRECTIONAL, false, GL_PHONG_WIN);
    draw(&mut phong, [0, 1, 2]);
    let centre = |c: &Context| c.framebuffer().pixel(SIZE / 2, SIZE / 2).unwrap()[0];
    // Every vertex sees n·h ≈ 0.7, so 0.7^40 ≈ 0: Gouraud interpolates a dim diffuse
    // colour; the interpolated normal points at the viewer near the middle.
    assert!(
        centre(&gouraud) < 100,
        "gouraud centre {}",
        centre(&gouraud)
    );
    assert!(centre(&phong) > 250, "phong centre {}", centre(&phong));
}

/// The independent evaluation interpolates in double precision at pixel centres; litgl
/// interpolates each attribute in float and then lights in double. One level of
/// difference is that rounding; none more is allowed.
const TOLERANCE: i32 = 1;

#[test]
fn phong_matches_an_independent_evaluation_for_every_light_type() {
    let lights = [
        (DIRECTIONAL, false),
        (
            RefLight {
                position: [0.2, 0.3, 1.5, 1.0],
                atten: [0.5, 0.3, 0.1],
                ..DIRECTIONAL
            },
            true,
        ),
        (
            RefLight {
                position: [0.0, 0.0, 2.0, 1.0],
                spot_dir: [0.1, 0.0, -1.0],
                cutoff: 25.0,
                exponent: 3.0,
                ..DIRECTIONAL
            },
            false,
        ),
    ];
    for (i, (l, local)) in lights.iter().enumerate() {
        let mut ctx = Context::new(Default::default());
        setup(&mut ctx, l, *local, GL_PHONG_WIN);
        draw(&mut ctx, [0, 1, 2]);
        let (count, worst, _) = compare_with_reference(&ctx, l, *local, false);
        assert!(count > 2000, "light {i}: only {count} pixels compared");
        assert!(worst <= TOLERANCE, "light {i}: off by {worst}");
        assert_eq!(ctx.pending_error(), None);
    }
}

#[test]
fn phong_lights_the_back_face_with_the_back_material_and_flipped_normal() {
    let mut ctx = Context::new(Default::default());
    setup(&mut ctx, &DIRECTIONAL, false, GL_PHONG_WIN);
    ctx.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]);
    // Normals negated, wound clockwise: a back face whose flipped normals are the
    // front-facing ones of the other tests.
    ctx.begin(GL_TRIANGLES);
    for i in [0, 2, 1] {
        let n = NORMALS[i];
        ctx.normal(-n[0], -n[1], -n[2]);
        let v = VERTS[i];
        ctx.vertex(v[0], v[1], v[2], 1.0);
    }
    ctx.end();
    ctx.finish();
    let (count, worst, centre) = compare_with_reference(&ctx, &DIRECTIONAL, false, false);
    assert!(count > 2000);
    assert!(worst <= TOLERANCE, "off by {worst}");
    assert!(centre > 250);
}

#[test]
fn phong_is_queryable_and_listed() {
    let mut ctx = Context::new(Default::default());
    ctx.bind_framebuffer(4, 4).unwrap();
    ctx.shade_model(GL_PHONG_WIN);
    assert_eq!(
        ctx.get(GL_SHADE_MODEL).unwrap().as_f64()[0] as u32,
        GL_PHONG_WIN
    );
    assert!(
        ctx.get_string(GL_EXTENSIONS)
            .unwrap()
            .contains("GL_WIN_phong_shading")
    );
}
