//! The matrices of glRotate, glTranslate, glScale, glOrtho and glFrustum (GL 1.5 §2.11.2),
//! and matrix products, in single precision with Mesa's operation order (`m_matrix.c`),
//! so that vertex positions round as Mesa's do.
//!
//! Matrices are glam `Mat4`s, column-major like GL's 16-float arrays.

use glam::Mat4;

/// `a × b`, each element summed left to right as ((a0·b0 + a1·b1) + a2·b2) + a3·b3.
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let a = a.to_cols_array();
    let b = b.to_cols_array();
    let mut p = [0.0f32; 16];
    for j in 0..4 {
        for i in 0..4 {
            p[j * 4 + i] = a[i] * b[j * 4]
                + a[4 + i] * b[j * 4 + 1]
                + a[8 + i] * b[j * 4 + 2]
                + a[12 + i] * b[j * 4 + 3];
        }
    }
    Mat4::from_cols_array(&p)
}

/// `m × translate(x, y, z)`, computed in place as Mesa does.
pub fn translate(m: &Mat4, x: f32, y: f32, z: f32) -> Mat4 {
    let mut a = m.to_cols_array();
    for i in 0..4 {
        // Mesa sums ((m0·x + m4·y) + m8·z) + m12; addition commutes exactly.
        a[12 + i] += a[i] * x + a[4 + i] * y + a[8 + i] * z;
    }
    Mat4::from_cols_array(&a)
}

/// `m × scale(x, y, z)`.
pub fn scale(m: &Mat4, x: f32, y: f32, z: f32) -> Mat4 {
    let mut a = m.to_cols_array();
    for i in 0..4 {
        a[i] *= x;
        a[4 + i] *= y;
        a[8 + i] *= z;
    }
    Mat4::from_cols_array(&a)
}

/// The rotation of glRotate: `angle` degrees about (x, y, z). Rotations about a
/// coordinate axis are built directly, so their zero entries stay exactly zero, and an
/// axis shorter than 1e-4 leaves the matrix unchanged (both as Mesa does). Returns None
/// when there is no rotation to apply.
pub fn rotation(angle: f32, x: f32, y: f32, z: f32) -> Option<Mat4> {
    // Mesa takes sinf/cosf of the angle in radians computed in double and rounded to
    // float (`m_matrix.c`); so do we, so that cos 60° is 0.49999997 here too.
    let radians = (angle as f64 * std::f64::consts::PI / 180.0) as f32;
    let s = radians.sin();
    let c = radians.cos();
    let mut m = Mat4::IDENTITY.to_cols_array();
    // m[col * 4 + row]
    let at = |row: usize, col: usize| col * 4 + row;
    if x == 0.0 && y == 0.0 && z != 0.0 {
        m[at(0, 0)] = c;
        m[at(1, 1)] = c;
        if z < 0.0 {
            m[at(0, 1)] = s;
            m[at(1, 0)] = -s;
        } else {
            m[at(0, 1)] = -s;
            m[at(1, 0)] = s;
        }
    } else if x == 0.0 && z == 0.0 && y != 0.0 {
        m[at(0, 0)] = c;
        m[at(2, 2)] = c;
        if y < 0.0 {
            m[at(0, 2)] = -s;
            m[at(2, 0)] = s;
        } else {
            m[at(0, 2)] = s;
            m[at(2, 0)] = -s;
        }
    } else if y == 0.0 && z == 0.0 && x != 0.0 {
        m[at(1, 1)] = c;
        m[at(2, 2)] = c;
        if x < 0.0 {
            m[at(1, 2)] = s;
            m[at(2, 1)] = -s;
        } else {
            m[at(1, 2)] = -s;
            m[at(2, 1)] = s;
        }
    } else {
        let mag = (x * x + y * y + z * z).sqrt();
        if mag.is_nan() || mag <= 1.0e-4 {
            return None;
        }
        let (x, y, z) = (x / mag, y / mag, z / mag);
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, yz, zx) = (x * y, y * z, z * x);
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let one_c = 1.0 - c;
        m[at(0, 0)] = (one_c * xx) + c;
        m[at(0, 1)] = (one_c * xy) - zs;
        m[at(0, 2)] = (one_c * zx) + ys;
        m[at(1, 0)] = (one_c * xy) + zs;
        m[at(1, 1)] = (one_c * yy) + c;
        m[at(1, 2)] = (one_c * yz) - xs;
        m[at(2, 0)] = (one_c * zx) - ys;
        m[at(2, 1)] = (one_c * yz) + xs;
        m[at(2, 2)] = (one_c * zz) + c;
    }
    Some(Mat4::from_cols_array(&m))
}

/// The matrix of glOrtho, in float from float bounds.
pub fn ortho(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let mut m = Mat4::IDENTITY.to_cols_array();
    m[0] = 2.0 / (r - l);
    m[12] = -(r + l) / (r - l);
    m[5] = 2.0 / (t - b);
    m[13] = -(t + b) / (t - b);
    m[10] = -2.0 / (f - n);
    m[14] = -(f + n) / (f - n);
    Mat4::from_cols_array(&m)
}

/// The matrix of glFrustum, in float from float bounds.
pub fn frustum(l: f32, r: f32, b: f32, t: f32, n: f32, f: f32) -> Mat4 {
    let mut m = [0.0f32; 16];
    m[0] = (2.0 * n) / (r - l);
    m[8] = (r + l) / (r - l);
    m[5] = (2.0 * n) / (t - b);
    m[9] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n);
    m[14] = -(2.0 * f * n) / (f - n);
    m[11] = -1.0;
    Mat4::from_cols_array(&m)
}

/// A plane (row vector) `e` times the inverse of `m`, as Mesa moves clip planes between
/// spaces (`_mesa_transform_vector` with the inverse matrix): u_c = e · column c, summed
/// left to right in float. litgl inverts in double and rounds (Mesa inverts in float, so
/// the result may differ in its last bits); a singular matrix gives a zero plane.
pub fn plane_times_inverse(e: [f32; 4], m: &Mat4) -> [f32; 4] {
    let inv = m.as_dmat4().inverse();
    let inv = if inv.is_finite() {
        inv.as_mat4()
    } else {
        Mat4::ZERO
    };
    let m = inv.to_cols_array();
    std::array::from_fn(|c| {
        e[0] * m[c * 4] + e[1] * m[c * 4 + 1] + e[2] * m[c * 4 + 2] + e[3] * m[c * 4 + 3]
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    #[test]
    fn product_matches_glam_for_exact_values() {
        let a = Mat4::from_cols_array(&std::array::from_fn(|i| i as f32));
        let b = Mat4::from_cols_array(&std::array::from_fn(|i| (i * 3 % 7) as f32));
        assert_eq!(mul(&a, &b), a * b);
    }

    #[test]
    fn rotation_about_z_by_90_maps_x_to_y() {
        let m = rotation(90.0, 0.0, 0.0, 1.0).unwrap();
        let v = m * Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((v - Vec4::new(0.0, 1.0, 0.0, 1.0)).abs().max_element() < 1e-6);
        // Axis rotations keep exact zeros off the rotated plane.
        assert_eq!(m.z_axis, Vec4::Z);
    }

    #[test]
    fn rotation_about_a_tiny_axis_is_no_rotation() {
        assert!(rotation(30.0, 1e-5, 1e-5, 1e-5).is_none());
        assert!(rotation(30.0, 0.0, 0.0, 0.0).is_none());
    }

    #[test]
    fn general_axis_rotation_is_orthonormal() {
        let m = rotation(37.0, 1.0, 2.0, 3.0).unwrap();
        let p = m * m.transpose();
        assert!(
            (p - Mat4::IDENTITY)
                .to_cols_array()
                .iter()
                .all(|d| d.abs() < 1e-6)
        );
    }

    #[test]
    fn ortho_maps_bounds_to_the_unit_cube() {
        let m = ortho(0.0, 64.0, 0.0, 32.0, -1.0, 1.0);
        assert_eq!(
            m * Vec4::new(64.0, 32.0, -1.0, 1.0),
            Vec4::new(1.0, 1.0, 1.0, 1.0)
        );
        assert_eq!(
            m * Vec4::new(0.0, 0.0, 1.0, 1.0),
            Vec4::new(-1.0, -1.0, -1.0, 1.0)
        );
    }

    #[test]
    fn frustum_maps_the_near_plane_to_minus_one() {
        let m = frustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        let v = m * Vec4::new(1.0, 1.0, -1.0, 1.0);
        let ndc = v / v.w;
        assert!((ndc - Vec4::new(1.0, 1.0, -1.0, 1.0)).abs().max_element() < 1e-6);
    }
}
