//! Everything a C program can query of the current context, in one comparable value: every
//! `glGet` name litgl answers, lights, materials, clip planes, the polygon stipple,
//! evaluator maps, array pointers, display-list names, the current error-free state of the
//! attribute stacks (their depths are glGet names), and the colour and depth buffers. Two
//! snapshots compare bit for bit (NaN included), so "an erroring call changes nothing" is
//! `before == after`.
//!
//! Take a snapshot only outside glBegin/glEnd (queries are errors there) and with no error
//! pending; it leaves none. The stencil buffer is not in it: reading it back goes through
//! the pack state, which the calls under test may change.

use std::ffi::c_void;
use std::sync::OnceLock;

use litgl::consts::*;
use litgl::ffi::eval::*;
use litgl::ffi::gl::*;
use litgl::ffi::osmesa::*;
use litgl::types::*;

/// The most values any glGet name returns (a matrix).
const MAX_GET_VALUES: usize = 16;
/// Display-list names checked with glIsList.
const LIST_NAMES: u32 = 64;

/// The parameters of glLight.
pub const LIGHT_PARAMS: [GLenum; 10] = [
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_POSITION,
    GL_SPOT_DIRECTION,
    GL_SPOT_EXPONENT,
    GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION,
    GL_QUADRATIC_ATTENUATION,
];

const MATERIAL_PARAMS: [GLenum; 6] = [
    GL_AMBIENT,
    GL_DIFFUSE,
    GL_SPECULAR,
    GL_EMISSION,
    GL_SHININESS,
    GL_COLOR_INDEXES,
];

/// The evaluator targets (GL 1.5 table 5.1 and its two-dimensional twin).
pub const MAP_TARGETS: [GLenum; 18] = [
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP1_INDEX,
    GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_MAP2_INDEX,
    GL_MAP2_COLOR_4,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
];

const POINTER_NAMES: [GLenum; 4] = [
    GL_VERTEX_ARRAY_POINTER,
    GL_NORMAL_ARRAY_POINTER,
    GL_COLOR_ARRAY_POINTER,
    GL_TEXTURE_COORD_ARRAY_POINTER,
];

/// The queried state of the current context, as raw bits.
#[derive(Clone, PartialEq, Eq)]
pub struct Snapshot {
    /// (what, bits) per query, in a fixed order.
    values: Vec<(String, Vec<u64>)>,
    color: Vec<u8>,
    depth: Vec<u8>,
}

impl Snapshot {
    /// The first query whose value differs between `self` and `other`, for messages.
    pub fn first_difference(&self, other: &Snapshot) -> Option<String> {
        for (a, b) in self.values.iter().zip(&other.values) {
            if a != b {
                return Some(format!("{}: {:x?} -> {:x?}", a.0, a.1, b.1));
            }
        }
        if self.values.len() != other.values.len() {
            return Some("the set of queries".into());
        }
        if self.color != other.color {
            return Some("the colour buffer".into());
        }
        if self.depth != other.depth {
            return Some("the depth buffer".into());
        }
        None
    }
}

/// The glGet names litgl answers: every name below 0x10000 that glGetDoublev takes
/// without GL_INVALID_ENUM, found once per process (the set does not depend on state),
/// with how many values each returns.
fn get_names() -> &'static [(GLenum, usize)] {
    static NAMES: OnceLock<Vec<(GLenum, usize)>> = OnceLock::new();
    NAMES.get_or_init(|| {
        let mut names = Vec::new();
        for pname in 0..0x10000u32 {
            // Room for far more values than any name returns, so that the count check
            // below runs before anything could be written out of bounds.
            let mut v = [f64::from_bits(0x7FF8_DEAD_BEEF_0001); 4 * MAX_GET_VALUES];
            unsafe { glGetDoublev(pname, v.as_mut_ptr()) };
            if glGetError() == GL_NO_ERROR {
                let n = v
                    .iter()
                    .position(|x| x.to_bits() == 0x7FF8_DEAD_BEEF_0001)
                    .unwrap_or(v.len());
                assert!(n <= MAX_GET_VALUES, "glGet {pname:#x} returns {n} values");
                names.push((pname, n));
            }
        }
        assert!(
            names.len() > 150,
            "only {} glGet names answered",
            names.len()
        );
        names
    })
}

/// Takes a snapshot of the current context `ctx`, whose colour buffer is the `len` bytes
/// at `color` (the client buffer given to OSMesaMakeCurrent, read after a glFinish).
pub fn snapshot(ctx: OSMesaContext, color: *const u8, len: usize) -> Snapshot {
    assert_eq!(glGetError(), GL_NO_ERROR, "snapshot with an error pending");
    let mut values = Vec::new();
    let mut push = |what: String, bits: Vec<u64>| {
        let e = glGetError();
        assert_eq!(e, GL_NO_ERROR, "snapshot query {what} gave {e:#x}");
        values.push((what, bits))
    };
    for &(pname, n) in get_names() {
        let mut d = [0f64; MAX_GET_VALUES];
        let mut i = [0i32; MAX_GET_VALUES];
        let mut b = [0u8; MAX_GET_VALUES];
        unsafe {
            glGetDoublev(pname, d.as_mut_ptr());
            glGetIntegerv(pname, i.as_mut_ptr());
            glGetBooleanv(pname, b.as_mut_ptr());
        }
        let mut bits: Vec<u64> = d[..n].iter().map(|x| x.to_bits()).collect();
        bits.extend(i[..n].iter().map(|&x| x as u32 as u64));
        bits.extend(b[..n].iter().map(|&x| x as u64));
        push(format!("glGet {pname:#06x}"), bits);
    }
    for light in 0..8 {
        for p in LIGHT_PARAMS {
            let mut v = [0f32; 4];
            unsafe { glGetLightfv(GL_LIGHT0 + light, p, v.as_mut_ptr()) };
            push(format!("light {light} {p:#x}"), bits32(&v));
        }
    }
    for face in [GL_FRONT, GL_BACK] {
        for p in MATERIAL_PARAMS {
            let mut v = [0f32; 4];
            unsafe { glGetMaterialfv(face, p, v.as_mut_ptr()) };
            push(format!("material {face:#x} {p:#x}"), bits32(&v));
        }
    }
    for plane in 0..6 {
        let mut v = [0f64; 4];
        unsafe { glGetClipPlane(GL_CLIP_PLANE0 + plane, v.as_mut_ptr()) };
        push(
            format!("clip plane {plane}"),
            v.iter().map(|x| x.to_bits()).collect(),
        );
    }
    let mut stipple = [0u8; 128];
    unsafe { glGetPolygonStipple(stipple.as_mut_ptr()) };
    push(
        "polygon stipple".into(),
        stipple.iter().map(|&x| x as u64).collect(),
    );
    for target in MAP_TARGETS {
        let mut order = [0i32; 2];
        let mut domain = [0f64; 4];
        unsafe {
            glGetMapiv(target, GL_ORDER, order.as_mut_ptr());
            glGetMapdv(target, GL_DOMAIN, domain.as_mut_ptr());
        }
        let two_d = target >= GL_MAP2_COLOR_4;
        let points = if two_d {
            (order[0] * order[1]) as usize
        } else {
            order[0] as usize
        };
        let mut coeff = vec![0f64; points * 4];
        unsafe { glGetMapdv(target, GL_COEFF, coeff.as_mut_ptr()) };
        let mut bits: Vec<u64> = order.iter().map(|&x| x as u32 as u64).collect();
        bits.extend(domain.iter().map(|x| x.to_bits()));
        bits.extend(coeff.iter().map(|x| x.to_bits()));
        push(format!("map {target:#x}"), bits);
    }
    for p in POINTER_NAMES {
        let mut v: *mut c_void = std::ptr::null_mut();
        unsafe { glGetPointerv(p, &mut v) };
        push(format!("pointer {p:#x}"), vec![v as usize as u64]);
    }
    let lists = (1..=LIST_NAMES).map(|n| glIsList(n) as u64).collect();
    push("glIsList".into(), lists);
    assert_eq!(glGetError(), GL_NO_ERROR, "a snapshot query erred");

    glFinish();
    let mut w = 0;
    let mut h = 0;
    let mut bytes_per_value = 0;
    let mut p: *mut c_void = std::ptr::null_mut();
    let depth = unsafe {
        if OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bytes_per_value, &mut p) == GL_TRUE
            && !p.is_null()
        {
            let len = (w * h * bytes_per_value) as usize;
            std::slice::from_raw_parts(p as *const u8, len).to_vec()
        } else {
            Vec::new()
        }
    };
    // SAFETY: the caller's client buffer, `len` bytes, which the context writes only
    // during GL calls.
    let color = unsafe { std::slice::from_raw_parts(color, len) }.to_vec();
    Snapshot {
        values,
        color,
        depth,
    }
}

fn bits32(v: &[f32]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits() as u64).collect()
}
