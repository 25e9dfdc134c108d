//! Spatial (6D) vector helpers in Featherstone's convention: motion vectors `[w; v]`, force
//! vectors `[n; f]`, all expressed in world coordinates about the world origin.
//!
//! Using one frame for every body (as MuJoCo does with its `c*` quantities) means the
//! articulated-body recursion needs no coordinate transforms between links.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Builds `[a; b]`.
#[inline(always)]
pub fn join(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// Angular (first) part of a spatial vector.
#[inline(always)]
pub fn top(v: &Vector6<f64>) -> Vector3<f64> {
    Vector3::new(v[0], v[1], v[2])
}

/// Linear (second) part of a spatial vector.
#[inline(always)]
pub fn bottom(v: &Vector6<f64>) -> Vector3<f64> {
    Vector3::new(v[3], v[4], v[5])
}

/// Spatial motion cross product `v x m`.
#[inline(always)]
pub fn cross_motion(v: &Vector6<f64>, m: &Vector6<f64>) -> Vector6<f64> {
    let (w, vl) = (top(v), bottom(v));
    let (mw, mv) = (top(m), bottom(m));
    join(&w.cross(&mw), &(w.cross(&mv) + vl.cross(&mw)))
}

/// Spatial force cross product `v x* f`.
#[inline(always)]
pub fn cross_force(v: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let (w, vl) = (top(v), bottom(v));
    let (n, ff) = (top(f), bottom(f));
    join(&(w.cross(&n) + vl.cross(&ff)), &w.cross(&ff))
}

/// ZYX Euler angles `(roll, pitch, yaw)` of a rotation `r = Rz(yaw) Ry(pitch) Rx(roll)`
/// (pitch in [-pi/2, pi/2]).
pub fn euler_zyx(r: &Matrix3<f64>) -> Vector3<f64> {
    let pitch = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    Vector3::new(roll, pitch, yaw)
}

/// Skew-symmetric matrix with `skew(a) b = a x b`.
#[inline(always)]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Spatial inertia about the world origin of a body of mass `m` (kg) with its COM at `c` (m,
/// world) and rotational inertia `ic` about the COM (kg m^2, world axes).
#[inline]
pub fn spatial_inertia(m: f64, c: &Vector3<f64>, ic: &Matrix3<f64>) -> Matrix6<f64> {
    let cx = skew(c);
    let mcx = cx * m;
    let tl = ic + mcx * cx.transpose();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&tl);
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&mcx);
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&mcx.transpose());
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&Matrix3::from_diagonal_element(m));
    out
}

/// Rotation matrix for angle `q` (rad) about unit `axis` (Rodrigues).
#[inline]
pub fn axis_rotation(axis: &Vector3<f64>, q: f64) -> Matrix3<f64> {
    let (s, c) = q.sin_cos();
    let t = 1.0 - c;
    let (x, y, z) = (axis.x, axis.y, axis.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn axis_rotation_matches_nalgebra() {
        let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
        for q in [-2.0, -0.1, 0.0, 0.7, 3.0] {
            let ours = axis_rotation(&axis, q);
            let theirs = Rotation3::from_axis_angle(&Unit::new_normalize(axis), q).into_inner();
            assert!((ours - theirs).norm() < 1e-14, "q {q}");
        }
    }

    #[test]
    fn spatial_inertia_gives_rigid_body_kinetic_energy() {
        let (m, c) = (2.5, Vector3::new(0.3, -1.2, 0.7));
        let ic = Matrix3::new(0.2, 0.01, 0.0, 0.01, 0.3, 0.02, 0.0, 0.02, 0.25);
        let (w, v_origin) = (Vector3::new(0.4, -1.0, 2.0), Vector3::new(1.0, 0.5, -0.3));
        let v_c = v_origin + w.cross(&c);
        let expect = 0.5 * m * v_c.norm_squared() + 0.5 * w.dot(&(ic * w));
        let v = join(&w, &v_origin);
        let got = 0.5 * v.dot(&(spatial_inertia(m, &c, &ic) * v));
        assert!((got - expect).abs() < 1e-12);
    }

    #[test]
    fn cross_products_are_dual() {
        // (v x m) . f = -m . (v x* f) for all v, m, f.
        let v = Vector6::new(0.1, -0.4, 0.9, 1.5, -0.2, 0.3);
        let m = Vector6::new(-0.7, 0.2, 0.5, 0.1, 1.1, -0.6);
        let f = Vector6::new(0.3, 0.8, -0.2, -1.0, 0.4, 0.9);
        assert!((cross_motion(&v, &m).dot(&f) + m.dot(&cross_force(&v, &f))).abs() < 1e-14);
    }
}
