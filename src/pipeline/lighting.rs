//! The lighting equation of GL 1.5 §2.14.1, per vertex, as pure functions.
//!
//! Mesa evaluates it in float in its fixed-function vertex program (`ffvertex_prog.c`);
//! a double-precision evaluation of the same equation reproduces its 8-bit results
//! exactly (mesa-behavior.md §1.2, probe p08), so this module works in f64 and hands
//! f32 colours on. Per-light values that do not depend on the vertex (eye-space vectors,
//! cos(cutoff), the half vector of a directional light seen by a viewer at infinity) are
//! computed once per batch in `LightingSetup`.
//!
//! Symbols follow the specification: `vp` is the unit vector from the vertex to the
//! light, `h` the half vector, `n_dot_vp` and `n_dot_h` the cosines, `spot` the spot
//! factor and `attenuation` the distance attenuation.

use glam::{DVec3, DVec4, Vec4};

use crate::state::lighting::{ColorControl, LightingState, Material};

/// One enabled light, in the form the equation uses.
#[derive(Clone, Copy, Debug)]
pub struct EyeLight {
    /// Eye-space position; w = 0 for a directional light.
    pub position: DVec4,
    /// Unit spot direction, normalized in float as Mesa does.
    pub spot_direction: glam::Vec3,
    /// cos(GL_SPOT_CUTOFF) in float, at least 0, or None for cutoff 180 (no spot).
    pub cos_cutoff: Option<f32>,
    /// GL_SPOT_EXPONENT.
    pub spot_exponent: f64,
    /// Constant, linear and quadratic attenuation.
    pub attenuation: [f64; 3],
    /// Light ambient, diffuse and specular colours.
    pub ambient: DVec4,
    /// Light diffuse colour.
    pub diffuse: DVec4,
    /// Light specular colour.
    pub specular: DVec4,
    /// For a directional light, the vectors that do not depend on the vertex: VP (the
    /// unit direction to the light) and the half vector for a viewer at infinity,
    /// computed once per batch with the same operations the per-vertex code would use.
    pub directional: Option<(DVec3, DVec3)>,
    /// For a positional light, its position divided by its w (once per batch).
    pub point: DVec3,
}

/// The lighting state of a batch, prepared for per-vertex evaluation.
#[derive(Clone, Debug)]
pub struct LightingSetup {
    /// The enabled lights, in index order.
    pub lights: Vec<EyeLight>,
    /// GL_LIGHT_MODEL_AMBIENT.
    pub model_ambient: DVec4,
    /// GL_LIGHT_MODEL_LOCAL_VIEWER.
    pub local_viewer: bool,
    /// GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
    /// GL_LIGHT_MODEL_TWO_SIDE.
    pub two_side: bool,
}

impl LightingSetup {
    /// Whether lighting a vertex reads its eye-space position: for a local viewer or a
    /// positional light (directional lights and an infinite viewer have their vectors
    /// fixed for the batch).
    pub fn uses_eye(&self) -> bool {
        self.local_viewer || self.lights.iter().any(|l| l.directional.is_none())
    }
}

fn d4(v: Vec4) -> DVec4 {
    v.as_dvec4()
}

impl LightingSetup {
    /// Prepares the enabled lights of `state`.
    pub fn new(state: &LightingState) -> LightingSetup {
        let lights = state
            .lights
            .iter()
            .zip(state.light_enabled)
            .filter(|(_, on)| *on)
            .map(|(l, _)| EyeLight {
                position: d4(l.position),
                spot_direction: normalize_f32(l.spot_direction),
                // Mesa: cosf of the angle in radians rounded to float, clamped at 0
                // (`light.c`).
                cos_cutoff: (l.spot_cutoff != 180.0).then(|| {
                    let radians = (l.spot_cutoff as f64 * std::f64::consts::PI / 180.0) as f32;
                    radians.cos().max(0.0)
                }),
                spot_exponent: l.spot_exponent as f64,
                attenuation: [
                    l.constant_attenuation as f64,
                    l.linear_attenuation as f64,
                    l.quadratic_attenuation as f64,
                ],
                ambient: d4(l.ambient),
                diffuse: d4(l.diffuse),
                specular: d4(l.specular),
                point: d4(l.position).truncate() / l.position.w as f64,
                directional: (l.position.w == 0.0).then(|| {
                    let vp = unit(d4(l.position).truncate());
                    (vp, unit(vp + DVec3::Z))
                }),
            })
            .collect();
        LightingSetup {
            lights,
            model_ambient: d4(state.model.ambient),
            local_viewer: state.model.local_viewer,
            separate_specular: state.model.color_control == ColorControl::SeparateSpecular,
            two_side: state.model.two_side,
        }
    }
}

/// The lit colours of one side of a vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitColor {
    /// The primary colour (RGBA), not yet clamped; alpha is the material's diffuse alpha.
    pub primary: DVec4,
    /// The secondary (specular) colour with GL_SEPARATE_SPECULAR_COLOR, else zero.
    pub secondary: DVec4,
}

/// Normalizes `v` in float, multiplying by 1/|v| (Mesa's NORMALIZE_3FV).
fn normalize_f32(v: glam::Vec3) -> glam::Vec3 {
    let len = v.dot(v).sqrt();
    if len > 0.0 { v * (1.0 / len) } else { v }
}

/// x^e for the lighting equation's exponents (GL limits shininess and the spot exponent
/// to [0, 128]): an integer exponent, the usual case, by repeated squaring; any other
/// through libm's pow. Squaring is a few multiplications, libm's pow a fifth of the
/// 8-light benchmark's instructions; the two agree to n·2^-53 relative (under 10^-14),
/// where an f32 colour holds 6 parts in 10^8: a vertex colour changes only if its exact
/// value lies that close to a float's rounding boundary (none did in the tests and
/// benchmarks; see `power_agrees_with_pow`).
trait PowFast {
    fn powf_fast(self, e: f64) -> f64;
}

/// libm's pow, out of line. Inlined into the lighting loops, `f64::powf` (an LLVM
/// intrinsic without side effects) was called for integer exponents too, its result
/// computed ahead of the exponent test and then dropped (seen with gdb: pow(x, 30) once
/// per vertex, 8% of sphere_strip_1's instructions, once `light_sides` became generic).
#[cold]
#[inline(never)]
fn libm_pow(x: f64, e: f64) -> f64 {
    x.powf(e)
}

impl PowFast for f64 {
    #[inline]
    fn powf_fast(self, e: f64) -> f64 {
        let n = e as u32;
        if n as f64 != e || n > 128 {
            return libm_pow(self, e);
        }
        let (mut base, mut n, mut r) = (self, n, 1.0);
        while n > 0 {
            if n & 1 == 1 {
                r *= base;
            }
            base *= base;
            n >>= 1;
        }
        r
    }
}

/// Normalizes `v`, leaving a zero vector as it is: multiplied by the reciprocal of
/// its length (in double; Mesa's vertex program also multiplies, by RSQ's float
/// result; a division per component was a third of the 8-light benchmark's lighting
/// time). GL_NORMALIZE's normals are normalized the same way
/// (`transform::VertexLighting::eye_normal`).
fn unit(v: DVec3) -> DVec3 {
    v * inverse_length(v.length())
}

/// What `unit` multiplies by for a vector of length `len`: 1/len, or 1 for a zero
/// (or NaN) length, which leaves the vector as it is.
#[inline(always)]
pub(crate) fn inverse_length(len: f64) -> f64 {
    if len > 0.0 { 1.0 / len } else { 1.0 }
}

/// Lights a vertex at eye position `eye` with (already transformed and, if asked,
/// normalized) normal `n` and material `m`. For the back side the caller passes −n and
/// the back material.
pub fn light_vertex(setup: &LightingSetup, m: &Material, eye: DVec3, n: DVec3) -> LitColor {
    let [c] = light_sides(setup, [&VertexMaterial::new(setup, m)], eye, [n]);
    c
}

/// What the lighting equation takes from a material: the material in double precision
/// and, for each light, its products with the light's colours. `VertexMaterial` makes
/// the products per vertex and light, `BatchMaterial` once per batch: the same values.
pub trait MaterialTerms {
    /// The material.
    fn material(&self) -> &VertexMaterial;
    /// For light `i` (`l`): material ambient × light ambient, diffuse × diffuse, and
    /// specular × specular.
    #[inline(always)]
    fn products(&self, _i: usize, l: &EyeLight) -> [DVec4; 3] {
        let m = self.material();
        [
            m.ambient * l.ambient,
            m.diffuse * l.diffuse,
            m.specular * l.specular,
        ]
    }
}

/// A material in double precision, with the part of its colour that no light adds to
/// (for one vertex with glColorMaterial or per fragment; `BatchMaterial` keeps one for a
/// batch).
#[derive(Clone, Debug)]
pub struct VertexMaterial {
    ambient: DVec4,
    diffuse: DVec4,
    specular: DVec4,
    shininess: f64,
    /// Emission plus ambient × the light model's ambient.
    base: DVec4,
}

impl VertexMaterial {
    /// `m` in double precision, under `setup`'s light model.
    #[inline]
    pub fn new(setup: &LightingSetup, m: &Material) -> VertexMaterial {
        let ambient = d4(m.ambient);
        VertexMaterial {
            ambient,
            diffuse: d4(m.diffuse),
            specular: d4(m.specular),
            shininess: m.shininess as f64,
            base: d4(m.emission) + ambient * setup.model_ambient,
        }
    }
}

impl MaterialTerms for VertexMaterial {
    #[inline(always)]
    fn material(&self) -> &VertexMaterial {
        self
    }
}

/// A material with its products for every light of a batch, made once per batch (and
/// again at each glMaterial change inside it) instead of per vertex.
#[derive(Clone, Debug)]
pub struct BatchMaterial {
    material: VertexMaterial,
    products: Vec<[DVec4; 3]>,
}

impl BatchMaterial {
    /// The terms of `m` under `setup`'s lights.
    pub fn new(setup: &LightingSetup, m: &Material) -> BatchMaterial {
        let material = VertexMaterial::new(setup, m);
        let products = (setup.lights.iter().enumerate())
            .map(|(i, l)| material.products(i, l))
            .collect();
        BatchMaterial { material, products }
    }
}

impl MaterialTerms for BatchMaterial {
    #[inline(always)]
    fn material(&self) -> &VertexMaterial {
        &self.material
    }
    #[inline(always)]
    fn products(&self, i: usize, _: &EyeLight) -> [DVec4; 3] {
        // Made for the same setup: one entry per light.
        debug_assert!(i < self.products.len(), "a BatchMaterial of another setup");
        self.products.get(i).copied().unwrap_or([DVec4::ZERO; 3])
    }
}

/// The specular factor of a light: (n·h)^shininess, given as `power`, where the light
/// falls on the surface; zero where it is behind it (f = 0 for n·VP ≤ 0); 0^0 counts
/// as 1.
#[inline(always)]
fn specular_factor(
    n_dot_vp: f64,
    n_dot_h: f64,
    shininess: f64,
    power: impl FnOnce() -> f64,
) -> f64 {
    if n_dot_vp > 0.0 {
        if n_dot_h > 0.0 {
            power()
        } else if shininess == 0.0 {
            1.0
        } else {
            0.0
        }
    } else {
        0.0
    }
}

/// Lights a vertex for `S` sides at once: side s with material terms `m[s]` and normal
/// `n[s]` (two-sided lighting passes the front's and the back's, n and −n). What does
/// not depend on the side (the direction to each light, its attenuation and spot factor,
/// the half vector) is computed once; each side's colour is what `light_vertex` gives
/// for it alone, operation for operation.
#[inline(always)]
pub fn light_sides<T: MaterialTerms, const S: usize>(
    setup: &LightingSetup,
    m: [&T; S],
    eye: DVec3,
    n: [DVec3; S],
) -> [LitColor; S] {
    // The accumulated colours of each side.
    let mut sides = [(DVec4::ZERO, DVec4::ZERO); S];
    for (side, m) in sides.iter_mut().zip(m) {
        side.0 = m.material().base;
    }
    // The unit vector to a local viewer, the same for every light.
    let to_viewer = setup.local_viewer.then(|| unit(-eye));
    for (i, l) in setup.lights.iter().enumerate() {
        let (vp, attenuation) = match l.directional {
            None => {
                let to_light = l.point - eye;
                let d = to_light.length();
                let [k0, k1, k2] = l.attenuation;
                // unit(to_light), whose length is d: computed once.
                let vp = to_light * inverse_length(d);
                (vp, 1.0 / (k0 + k1 * d + k2 * d * d))
            }
            Some((vp, _)) => (vp, 1.0),
        };
        let spot = match l.cos_cutoff {
            None => 1.0,
            Some(cos_cutoff) => {
                // Inside the cone when −VP·d exceeds cos(cutoff), strictly, compared in
                // float as Mesa's vertex program does (SLT); the factor itself is
                // evaluated in double.
                let vp32 = normalize_f32(vp.as_vec3());
                let cos32 = -vp32.dot(l.spot_direction);
                if cos32 > cos_cutoff {
                    (-vp.dot(l.spot_direction.as_dvec3()))
                        .abs()
                        .powf_fast(l.spot_exponent)
                } else {
                    0.0
                }
            }
        };
        let h = match (to_viewer, l.directional) {
            (Some(to_viewer), _) => unit(vp + to_viewer),
            (None, Some((_, h))) => h,
            (None, None) => unit(vp + DVec3::Z),
        };
        let scale = attenuation * spot;
        for ((side, n), m) in sides.iter_mut().zip(n).zip(m) {
            let n_dot_vp = n.dot(vp);
            let n_dot_h = n.dot(h);
            let shininess = m.material().shininess;
            let specular_factor = specular_factor(n_dot_vp, n_dot_h, shininess, || {
                n_dot_h.powf_fast(shininess)
            });
            // (ambient·ambient) + (diffuse·diffuse)·n·VP and (specular·specular)·f: the
            // products as the equation is written left to right.
            let [ambient, diffuse, specular] = m.products(i, l);
            let ambient_diffuse = ambient + diffuse * n_dot_vp.max(0.0);
            let specular = specular * specular_factor;
            if setup.separate_specular {
                side.0 += ambient_diffuse * scale;
                side.1 += specular * scale;
            } else {
                side.0 += (ambient_diffuse + specular) * scale;
            }
        }
    }
    // The lit alpha is the diffuse alpha (GL 1.5 §2.14.1); emission, ambient and specular
    // alphas do not enter it.
    let mut out = [LitColor {
        primary: DVec4::ZERO,
        secondary: DVec4::ZERO,
    }; S];
    for ((o, s), m) in out.iter_mut().zip(&sides).zip(m) {
        let mut primary = s.0;
        primary.w = m.material().diffuse.w;
        *o = LitColor {
            primary,
            secondary: DVec4::new(s.1.x, s.1.y, s.1.z, 0.0),
        };
    }
    out
}

/// How many vertices `light_lanes` lights at once: eight f64 lanes, two AVX registers
/// (or four SSE ones). Two independent registers of each value hide each other's
/// latency: with four lanes, one register, sphere_strip_8 took 1.06x the time with AVX2
/// and with SSE2 alike.
pub const LANES: usize = 8;

/// One value for each of `LANES` vertices.
pub(crate) type Lane = [f64; LANES];

/// A lane value from a function of the lane index (unrolled, so that LLVM makes one
/// vector operation of them).
#[inline(always)]
pub(crate) fn lane(f: impl Fn(usize) -> f64) -> Lane {
    std::array::from_fn(f)
}

/// `x^e` in every lane, as `powf_fast` computes it for each: the exponent is the same
/// for all, so are the squarings.
#[inline(always)]
fn pow_lanes(x: Lane, e: f64) -> Lane {
    let n = e as u32;
    if n as f64 != e || n > 128 {
        return lane(|k| libm_pow(x[k], e));
    }
    let (mut base, mut n, mut r) = (x, n, [1.0; LANES]);
    while n > 0 {
        if n & 1 == 1 {
            r = lane(|k| r[k] * base[k]);
        }
        base = lane(|k| base[k] * base[k]);
        n >>= 1;
    }
    r
}

/// The dot product of two vectors given by lanes, in `DVec3::dot`'s order.
#[inline(always)]
fn dot_lanes(a: &[Lane; 3], b: &[Lane; 3]) -> Lane {
    lane(|k| (a[0][k] * b[0][k]) + (a[1][k] * b[1][k]) + (a[2][k] * b[2][k]))
}

/// `unit` in every lane: times the reciprocal of the length, a zero vector left as it
/// is.
#[inline(always)]
fn unit_lanes(v: &[Lane; 3]) -> [Lane; 3] {
    let squared = dot_lanes(v, v);
    let len = lane(|k| squared[k].sqrt());
    let inv = lane(|k| inverse_length(len[k]));
    std::array::from_fn(|c| lane(|k| v[c][k] * inv[k]))
}

/// The spot factor in every lane, as `light_sides` computes it for one vertex: the cone
/// test in float on VP normalized in float, the factor in double.
#[inline(always)]
fn spot_lanes(l: &EyeLight, cos_cutoff: f32, vp: &[Lane; 3]) -> Lane {
    let d = l.spot_direction;
    // `normalize_f32` and the dot product in f32 lanes, the same operations in order
    // (through `normalize_f32` for each lane, each took a scalar square root and
    // division).
    let v: [[f32; LANES]; 3] = std::array::from_fn(|c| std::array::from_fn(|k| vp[c][k] as f32));
    let squared: [f32; LANES] =
        std::array::from_fn(|k| (v[0][k] * v[0][k]) + (v[1][k] * v[1][k]) + (v[2][k] * v[2][k]));
    let len: [f32; LANES] = std::array::from_fn(|k| squared[k].sqrt());
    let inv: [f32; LANES] = std::array::from_fn(|k| 1.0 / len[k]);
    // (Loops: as nested `array::from_fn`s, the inner one was a call for each
    // component, about 3% of sphere_strip_8's shading instructions.)
    let mut unit = v;
    for (u, v) in unit.iter_mut().zip(&v) {
        for k in 0..LANES {
            if len[k] > 0.0 {
                u[k] = v[k] * inv[k];
            }
        }
    }
    let inside: [bool; LANES] = std::array::from_fn(|k| {
        -((unit[0][k] * d.x) + (unit[1][k] * d.y) + (unit[2][k] * d.z)) > cos_cutoff
    });
    let d64 = d.as_dvec3();
    let cos = lane(|k| (-((vp[0][k] * d64.x) + (vp[1][k] * d64.y) + (vp[2][k] * d64.z))).abs());
    let factor = pow_lanes(cos, l.spot_exponent);
    lane(|k| if inside[k] { factor[k] } else { 0.0 })
}

/// What `light_lanes` gives for each lane: per side, the primary and secondary colours'
/// red, green and blue, each as lanes (alpha is the material's; see `LitLanes::color`).
pub struct LitLanes<const S: usize> {
    sides: [([Lane; 3], [Lane; 3]); S],
    alpha: [f64; S],
}

impl<const S: usize> LitLanes<S> {
    /// Side `s` of lane `k`, as `light_sides` returns it.
    #[inline(always)]
    pub fn color(&self, s: usize, k: usize) -> LitColor {
        let (p, q) = &self.sides[s];
        LitColor {
            primary: DVec4::new(p[0][k], p[1][k], p[2][k], self.alpha[s]),
            secondary: DVec4::new(q[0][k], q[1][k], q[2][k], 0.0),
        }
    }
}

/// `light_sides` for `LANES` vertices at once, with a batch's material terms: side s of
/// lane k is what `light_sides(setup, m, eye[k], n[s][k])` gives for side s, bit for bit.
/// Each lane runs the same operations in the same order; a branch of the one-vertex code
/// that depends on the vertex becomes a choice between both outcomes, computed for every
/// lane. Only red, green and blue are summed: the lit alpha is the diffuse alpha.
#[inline(always)]
pub fn light_lanes<const S: usize>(
    setup: &LightingSetup,
    m: [&BatchMaterial; S],
    eye: &[Lane; 3],
    n: &[[Lane; 3]; S],
) -> LitLanes<S> {
    let mut sides: [([Lane; 3], [Lane; 3]); S] = [([[0.0; LANES]; 3], [[0.0; LANES]; 3]); S];
    for (side, m) in sides.iter_mut().zip(m) {
        let base = m.material().base;
        side.0 = std::array::from_fn(|c| [base[c]; LANES]);
    }
    // (Not `bool::then`: its closure was called, and its 192-byte result copied.)
    let to_viewer = if setup.local_viewer {
        let minus: [Lane; 3] = std::array::from_fn(|c| lane(|k| -eye[c][k]));
        Some(unit_lanes(&minus))
    } else {
        None
    };
    for (i, l) in setup.lights.iter().enumerate() {
        let (vp, attenuation) = match l.directional {
            None => {
                let to_light: [Lane; 3] = std::array::from_fn(|c| lane(|k| l.point[c] - eye[c][k]));
                let squared = dot_lanes(&to_light, &to_light);
                let d = lane(|k| squared[k].sqrt());
                let [k0, k1, k2] = l.attenuation;
                let inv = lane(|k| inverse_length(d[k]));
                let vp = std::array::from_fn(|c| lane(|k| to_light[c][k] * inv[k]));
                (vp, lane(|k| 1.0 / (k0 + k1 * d[k] + k2 * d[k] * d[k])))
            }
            Some((vp, _)) => (std::array::from_fn(|c| [vp[c]; LANES]), [1.0; LANES]),
        };
        let spot = match l.cos_cutoff {
            None => [1.0; LANES],
            Some(cos_cutoff) => spot_lanes(l, cos_cutoff, &vp),
        };
        let h: [Lane; 3] = match (&to_viewer, l.directional) {
            (Some(to_viewer), _) => unit_lanes(&std::array::from_fn(|c| {
                lane(|k| vp[c][k] + to_viewer[c][k])
            })),
            (None, Some((_, h))) => std::array::from_fn(|c| [h[c]; LANES]),
            (None, None) => {
                let z = DVec3::Z;
                unit_lanes(&std::array::from_fn(|c| lane(|k| vp[c][k] + z[c])))
            }
        };
        let scale = lane(|k| attenuation[k] * spot[k]);
        for ((side, n), m) in sides.iter_mut().zip(n).zip(m) {
            let n_dot_vp = dot_lanes(n, &vp);
            let n_dot_h = dot_lanes(n, &h);
            let shininess = m.material().shininess;
            let power = pow_lanes(n_dot_h, shininess);
            // `specular_factor` as two choices per lane (its branches on each lane were
            // compiled as branches, a fifth of the 8-light benchmark's lighting
            // instructions): where n·h ≤ 0 the factor is 0^0's 1 or 0, the same for all.
            let unlit_power = if shininess == 0.0 { 1.0 } else { 0.0 };
            let specular_factor = lane(|k| {
                let f = if n_dot_h[k] > 0.0 {
                    power[k]
                } else {
                    unlit_power
                };
                if n_dot_vp[k] > 0.0 { f } else { 0.0 }
            });
            let [ambient, diffuse, specular] = m.products(i, l);
            let lambert = lane(|k| n_dot_vp[k].max(0.0));
            for c in 0..3 {
                let ambient_diffuse = lane(|k| ambient[c] + diffuse[c] * lambert[k]);
                let specular = lane(|k| specular[c] * specular_factor[k]);
                if setup.separate_specular {
                    side.0[c] = lane(|k| side.0[c][k] + ambient_diffuse[k] * scale[k]);
                    side.1[c] = lane(|k| side.1[c][k] + specular[k] * scale[k]);
                } else {
                    side.0[c] =
                        lane(|k| side.0[c][k] + (ambient_diffuse[k] + specular[k]) * scale[k]);
                }
            }
        }
    }
    LitLanes {
        sides,
        alpha: std::array::from_fn(|s| m[s].material().diffuse.w),
    }
}

/// Two sides' colours for each of `LANES` vertices (the back's zero with one side).
#[cfg(test)]
pub type LitBatch = [[LitColor; 2]; LANES];

/// Lights `LANES` vertices at eye positions `eye` with normals `n` and a batch's
/// materials: the front with `front`, and with a `back` material the back with −n.
/// Each colour is `light_sides`'s for that vertex. For the tests, which compare it with
/// `light_sides`: the shading (`transform::LitGroup`) keeps its vertices as lanes and
/// takes `light_lanes`'s lanes as they are.
#[cfg(test)]
pub fn light_batch(
    setup: &LightingSetup,
    front: &BatchMaterial,
    back: Option<&BatchMaterial>,
    eye: &[DVec3; LANES],
    n: &[DVec3; LANES],
) -> LitBatch {
    let eye: [Lane; 3] = std::array::from_fn(|c| lane(|k| eye[k][c]));
    let n: [Lane; 3] = std::array::from_fn(|c| lane(|k| n[k][c]));
    let zero = LitColor {
        primary: DVec4::ZERO,
        secondary: DVec4::ZERO,
    };
    match back {
        Some(back) => {
            let minus = std::array::from_fn(|c| lane(|k| -n[c][k]));
            let lit = light_lanes(setup, [front, back], &eye, &[n, minus]);
            std::array::from_fn(|k| [lit.color(0, k), lit.color(1, k)])
        }
        None => {
            let lit = light_lanes(setup, [front], &eye, &[n]);
            std::array::from_fn(|k| [lit.color(0, k), zero])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::lighting::Light;

    fn state_with(lights: &[(usize, Light)]) -> LightingState {
        let mut s = LightingState::default();
        for &(i, l) in lights {
            s.lights[i] = l;
            s.light_enabled[i] = true;
        }
        s
    }

    /// A local viewer or not, separate specular colour or not.
    fn set_model(s: &mut LightingState, local: bool, separate: bool) {
        s.model.local_viewer = local;
        s.model.color_control = if separate {
            ColorControl::SeparateSpecular
        } else {
            ColorControl::SingleColor
        };
    }

    fn close(a: DVec4, b: [f64; 4]) -> bool {
        (a - DVec4::from_array(b)).abs().max_element() < 1e-5
    }

    /// `LightingSetup::uses_eye` is false only where the eye position changes no colour:
    /// random lights (directional or positional, spotlights, attenuation), local viewer
    /// or not, each lit at two eye positions; shading skips the position then
    /// (`transform::shade_run`), so a wrong answer would change pixels.
    #[test]
    fn uses_eye_only_when_the_eye_position_matters() {
        let mut r = crate::pipeline::TestRng(0xE7E5);
        let (mut skipped, mut used) = (0, 0);
        for round in 0..400 {
            let mut lights = Vec::new();
            for i in 0..1 + r.below(3) as usize {
                let mut l = Light::new(0);
                let w = if r.below(2) == 0 { 0.0 } else { 1.0 };
                l.position = Vec4::new(r.f(-3.0, 3.0), r.f(-3.0, 3.0), r.f(0.5, 3.0), w);
                l.specular = Vec4::ONE;
                if r.below(3) == 0 {
                    l.spot_cutoff = r.f(10.0, 80.0);
                    l.spot_exponent = r.f(0.0, 20.0);
                    l.spot_direction = glam::Vec3::new(r.f(-1.0, 1.0), r.f(-1.0, 1.0), -1.0);
                }
                l.linear_attenuation = r.f(0.0, 0.5);
                lights.push((i, l));
            }
            let mut s = state_with(&lights);
            set_model(&mut s, round % 2 == 1, round % 3 == 0);
            let setup = LightingSetup::new(&s);
            let m = Material {
                specular: Vec4::ONE,
                shininess: 20.0,
                ..Default::default()
            };
            let n = DVec3::new(0.3, 0.4, 0.866).normalize();
            let at = |eye: DVec3| light_vertex(&setup, &m, eye, n);
            let (a, b) = (
                at(DVec3::new(0.5, -0.25, -4.0)),
                at(DVec3::new(-1.0, 2.0, -9.0)),
            );
            if setup.uses_eye() {
                // (Not asserted to differ: a spotlight's cone may leave both unlit.)
                used += 1;
            } else {
                skipped += 1;
                assert_eq!(a.primary, b.primary, "round {round}");
                assert_eq!(a.secondary, b.secondary, "round {round}");
            }
        }
        assert!(skipped > 50 && used > 50, "{skipped} {used}");
    }

    #[test]
    fn power_agrees_with_pow() {
        // Integer exponents by squaring: within a few units in the last place of libm's
        // pow, and the same f32 (what a vertex colour keeps) for every base tried.
        let mut x = 0.0f64;
        let mut differ = 0;
        while x <= 1.0 {
            for e in [0.0, 1.0, 2.0, 8.0, 10.0, 30.0, 64.0, 100.0, 128.0] {
                let (a, b) = (x.powf_fast(e), x.powf(e));
                // Each squaring doubles the relative error it is given: n·2^-53 at most.
                let bound = (e + 1.0) * f64::EPSILON / 2.0 * b.abs();
                assert!((a - b).abs() <= bound.max(f64::MIN_POSITIVE), "{x}^{e}");
                if a as f32 != b as f32 {
                    differ += 1;
                }
            }
            x += 1.0 / 4099.0;
        }
        assert!(differ <= 1, "{differ} f32 results differ");
        // Other exponents are libm's.
        assert_eq!(0.7f64.powf_fast(2.5), 0.7f64.powf(2.5));
        assert_eq!(0.7f64.powf_fast(129.0), 0.7f64.powf(129.0));
        assert_eq!(0.0f64.powf_fast(0.0), 1.0);
        assert_eq!(0.0f64.powf_fast(3.0), 0.0);
    }

    #[test]
    fn default_light_facing_the_normal_gives_0_84() {
        // emission 0 + 0.2 (material ambient) * 0.2 (model ambient)
        //   + light 0: ambient 0 + 1 (n·L) * 0.8 (material diffuse) * 1 (light diffuse)
        // = 0.04 + 0.8 = 0.84, alpha = diffuse alpha 1.
        let s = state_with(&[(0, Light::new(0))]);
        let c = light_vertex(
            &LightingSetup::new(&s),
            &Material::default(),
            DVec3::ZERO,
            DVec3::Z,
        );
        assert!(close(c.primary, [0.84, 0.84, 0.84, 1.0]));
    }

    #[test]
    fn normal_at_90_degrees_leaves_the_ambient_0_04() {
        // n·L = 0: only 0.2 * 0.2 = 0.04 of scene ambient remains.
        let s = state_with(&[(0, Light::new(0))]);
        let c = light_vertex(
            &LightingSetup::new(&s),
            &Material::default(),
            DVec3::ZERO,
            DVec3::X,
        );
        assert!(close(c.primary, [0.04, 0.04, 0.04, 1.0]));
    }

    fn spot_light() -> Light {
        // At (0, 0, 10), pointing down -z, cutoff 45, exponent 2, white diffuse.
        Light {
            position: Vec4::new(0.0, 0.0, 10.0, 1.0),
            spot_direction: -glam::Vec3::Z,
            spot_cutoff: 45.0,
            spot_exponent: 2.0,
            ..Light::new(0)
        }
    }

    fn diffuse_only() -> Material {
        Material {
            ambient: Vec4::ZERO,
            diffuse: Vec4::ONE,
            ..Material::default()
        }
    }

    #[test]
    fn spot_light_30_degrees_off_axis_gives_cos_squared() {
        // The vertex sits 30° off the spot axis: spot = cos²30° = 0.75. The normal points
        // at the light, so n·VP = 1; no ambient: colour = 0.75.
        let mut s = state_with(&[(0, spot_light())]);
        s.model.ambient = Vec4::ZERO;
        let eye = DVec3::new(10.0 * 30f64.to_radians().tan(), 0.0, 0.0);
        let n = (DVec3::new(0.0, 0.0, 10.0) - eye).normalize();
        let c = light_vertex(&LightingSetup::new(&s), &diffuse_only(), eye, n);
        assert!(close(c.primary, [0.75, 0.75, 0.75, 1.0]), "{:?}", c.primary);
    }

    #[test]
    fn spot_outside_cutoff_contributes_nothing() {
        // 60° off the axis of a 45° cone.
        let mut s = state_with(&[(0, spot_light())]);
        s.model.ambient = Vec4::ZERO;
        let eye = DVec3::new(10.0 * 60f64.to_radians().tan(), 0.0, 0.0);
        let n = (DVec3::new(0.0, 0.0, 10.0) - eye).normalize();
        let c = light_vertex(&LightingSetup::new(&s), &diffuse_only(), eye, n);
        assert!(close(c.primary, [0.0, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn attenuation_1_half_0_at_distance_2_halves_the_light() {
        // 1 / (1 + 0.5 * 2 + 0 * 4) = 0.5.
        let l = Light {
            position: Vec4::new(0.0, 0.0, 2.0, 1.0),
            linear_attenuation: 0.5,
            ..Light::new(0)
        };
        let mut s = state_with(&[(0, l)]);
        s.model.ambient = Vec4::ZERO;
        let c = light_vertex(
            &LightingSetup::new(&s),
            &diffuse_only(),
            DVec3::ZERO,
            DVec3::Z,
        );
        assert!(close(c.primary, [0.5, 0.5, 0.5, 1.0]));
    }

    #[test]
    fn shininess_0_facing_the_light_gives_full_specular() {
        // n·L = 1 > 0 and shininess 0: (n·h)^0 = 1, so specular = 1 * 1 * 1 = 1 on top of
        // diffuse 0 and ambient 0.
        let mut s = state_with(&[(0, Light::new(0))]);
        s.model.ambient = Vec4::ZERO;
        let m = Material {
            ambient: Vec4::ZERO,
            diffuse: Vec4::new(0.0, 0.0, 0.0, 1.0),
            specular: Vec4::ONE,
            ..Material::default()
        };
        let c = light_vertex(&LightingSetup::new(&s), &m, DVec3::ZERO, DVec3::Z);
        assert!(close(c.primary, [1.0, 1.0, 1.0, 1.0]));
        // And with the normal away from the light, no specular at all.
        let c = light_vertex(&LightingSetup::new(&s), &m, DVec3::ZERO, -DVec3::Z);
        assert!(close(c.primary, [0.0, 0.0, 0.0, 1.0]));
    }

    #[test]
    fn separate_specular_goes_to_the_secondary_colour() {
        let mut s = state_with(&[(0, Light::new(0))]);
        s.model.color_control = ColorControl::SeparateSpecular;
        let m = Material {
            specular: Vec4::ONE,
            shininess: 10.0,
            ..Material::default()
        };
        let c = light_vertex(&LightingSetup::new(&s), &m, DVec3::ZERO, DVec3::Z);
        // Facing the light with the viewer at infinity along +z, h = n: (n·h)^10 = 1.
        assert!(close(c.primary, [0.84, 0.84, 0.84, 1.0]));
        assert!(close(c.secondary, [1.0, 1.0, 1.0, 0.0]));
    }

    #[test]
    fn lit_alpha_is_the_diffuse_alpha() {
        let s = state_with(&[(0, Light::new(0))]);
        let m = Material {
            diffuse: Vec4::new(0.5, 0.5, 0.5, 0.25),
            ambient: Vec4::new(0.5, 0.5, 0.5, 0.75),
            emission: Vec4::new(0.0, 0.0, 0.0, 0.9),
            ..Material::default()
        };
        let c = light_vertex(&LightingSetup::new(&s), &m, DVec3::ZERO, DVec3::Z);
        assert_eq!(c.primary.w, 0.25);
    }

    #[test]
    fn batch_terms_light_exactly_as_per_vertex_materials() {
        // Three lights (directional, positional with attenuation, a spot), both sides,
        // both colour controls, a local viewer or not: the batch's precomputed terms
        // must give the same bits as the per-vertex material.
        let point = Light {
            position: Vec4::new(-1.0, 2.0, 3.0, 1.0),
            ambient: Vec4::new(0.1, 0.2, 0.3, 1.0),
            specular: Vec4::new(0.9, 0.8, 0.7, 1.0),
            linear_attenuation: 0.3,
            quadratic_attenuation: 0.05,
            ..Light::new(0)
        };
        let mut s = state_with(&[(0, Light::new(0)), (2, point), (5, spot_light())]);
        let m = [
            Material {
                ambient: Vec4::new(0.3, 0.1, 0.2, 1.0),
                diffuse: Vec4::new(0.7, 0.5, 0.2, 0.6),
                specular: Vec4::new(0.5, 0.5, 0.5, 1.0),
                emission: Vec4::new(0.05, 0.0, 0.1, 1.0),
                shininess: 37.0,
                ..Material::default()
            },
            Material {
                shininess: 2.5,
                ..diffuse_only()
            },
        ];
        let mut checked = 0;
        for (local, separate) in [(false, false), (true, false), (false, true), (true, true)] {
            set_model(&mut s, local, separate);
            let setup = LightingSetup::new(&s);
            let t = [
                BatchMaterial::new(&setup, &m[0]),
                BatchMaterial::new(&setup, &m[1]),
            ];
            for k in 0..50 {
                let a = k as f64 * 0.37;
                let eye = DVec3::new(a.sin(), a.cos() * 0.5, -2.0 - a.cos());
                let n = DVec3::new(a.cos(), (a * 1.7).sin(), (a * 0.3).cos()).normalize();
                let v = [
                    VertexMaterial::new(&setup, &m[0]),
                    VertexMaterial::new(&setup, &m[1]),
                ];
                let per_vertex = light_sides(&setup, [&v[0], &v[1]], eye, [n, -n]);
                let batch = light_sides(&setup, [&t[0], &t[1]], eye, [n, -n]);
                assert_eq!(per_vertex[0], light_vertex(&setup, &m[0], eye, n));
                assert_eq!(per_vertex, batch, "local {local}, separate {separate}, {k}");
                checked += 1;
            }
        }
        assert_eq!(checked, 200);
    }

    #[test]
    fn lanes_light_as_one_vertex_does() {
        // `light_batch` against `light_sides`, bit for bit, on varied vertices: lights
        // of every kind (spot exponents integer and not), shininess 0, integer and not,
        // one side and two, both colour controls, a local viewer or not; among the
        // vertices one at a light's position, one at the eye, a zero normal and a NaN.
        let spot = |exponent: f32| Light {
            spot_exponent: exponent,
            spot_cutoff: 60.0,
            position: Vec4::new(0.5, -1.0, 2.0, 1.0),
            spot_direction: glam::Vec3::new(0.0, 0.3, -1.0),
            linear_attenuation: 0.2,
            ..spot_light()
        };
        let point = Light {
            position: Vec4::new(-1.0, 2.0, 3.0, 1.0),
            specular: Vec4::new(0.9, 0.8, 0.7, 1.0),
            quadratic_attenuation: 0.05,
            ..Light::new(0)
        };
        let directional = Light {
            position: Vec4::new(1.0, 1.0, 1.0, 0.0),
            ..Light::new(0)
        };
        let mut s = state_with(&[(0, directional), (1, point), (2, spot(3.0)), (3, spot(2.5))]);
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
        };
        let mut checked = 0;
        for shininess in [0.0, 20.0, 50.5] {
            for (local, separate) in [(false, false), (true, false), (false, true), (true, true)] {
                set_model(&mut s, local, separate);
                let setup = LightingSetup::new(&s);
                let m = Material {
                    specular: Vec4::new(0.5, 0.6, 0.7, 1.0),
                    shininess,
                    ..Material::default()
                };
                let t = [
                    BatchMaterial::new(&setup, &m),
                    BatchMaterial::new(&setup, &diffuse_only()),
                ];
                for round in 0..40 {
                    let mut eye = [DVec3::ZERO; LANES];
                    let mut n = [DVec3::ZERO; LANES];
                    for k in 0..LANES {
                        eye[k] = DVec3::new(next(), next(), next() - 2.0);
                        n[k] = DVec3::new(next(), next(), next()).normalize();
                    }
                    match round {
                        0 => eye[1] = DVec3::new(-1.0, 2.0, 3.0),
                        1 => eye[2] = DVec3::ZERO,
                        2 => n[3] = DVec3::ZERO,
                        3 => n[0] = DVec3::new(f64::NAN, 0.0, 1.0),
                        // At the spotlights' position: a zero VP in the cone test.
                        4 => eye[5] = DVec3::new(0.5, -1.0, 2.0),
                        _ => {}
                    }
                    for back in [None, Some(&t[1])] {
                        let lanes = light_batch(&setup, &t[0], back, &eye, &n);
                        for k in 0..LANES {
                            let one = match back {
                                Some(b) => light_sides(&setup, [&t[0], b], eye[k], [n[k], -n[k]]),
                                None => {
                                    [light_sides(&setup, [&t[0]], eye[k], [n[k]])[0], lanes[k][1]]
                                }
                            };
                            for side in 0..2 {
                                let bits = |c: LitColor| {
                                    (
                                        c.primary.to_array().map(f64::to_bits),
                                        c.secondary.to_array().map(f64::to_bits),
                                    )
                                };
                                assert_eq!(
                                    bits(lanes[k][side]),
                                    bits(one[side]),
                                    "shininess {shininess}, local {local}, separate {separate}, round {round}, lane {k}, side {side}"
                                );
                            }
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 3 * 4 * 40 * 2 * LANES);
    }
}
