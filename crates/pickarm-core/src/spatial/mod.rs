//! Rigid transforms and the small numeric kernels kinematics is built on.
//!
//! Transforms are named `a_from_b`: `world_from_gripper.transform_point(p_gripper)`
//! gives the point in world coordinates.

mod atan;
mod pose;
mod sincos;
mod sincos4;

pub use atan::atan2;
pub use pose::{Pose, rotation_from_rpy, rotation_log, rpy_from_rotation, skew};
pub use sincos::sin_cos;
pub use sincos4::{sin_cos_x4, sin_cos4};

use nalgebra::Vector3;

/// The unit vector along `v`, or None when `v` has no direction (a zero, NaN or
/// infinite component). Scaled by its largest component first, so that a vector of
/// huge finite components (`[1e200, 0, 0]`, whose norm overflows) keeps its direction
/// and a tiny one (`[1e-200, 0, 0]`, whose norm underflows) too. Inline: the analytic IK
/// kernels call it once per target, and out of line it costs them 3 % of their instructions.
#[inline]
pub fn unit_direction(v: &Vector3<f64>) -> Option<Vector3<f64>> {
    if !v.iter().all(|x| x.is_finite()) {
        return None;
    }
    let m = v.amax();
    if m == 0.0 {
        return None;
    }
    let s = v / m;
    let n = s.norm();
    (n.is_finite() && n > 0.0).then(|| s / n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_direction_keeps_the_direction_of_huge_and_tiny_vectors() {
        for scale in [1e-300, 1e-200, 1.0, 1e200, 1e300] {
            let u = unit_direction(&(Vector3::new(3.0, -4.0, 0.0) * scale)).unwrap();
            assert!(
                (u - Vector3::new(0.6, -0.8, 0.0)).norm() < 1e-15,
                "{scale:e}"
            );
        }
        assert_eq!(
            unit_direction(&Vector3::new(-1e308, 0.0, 0.0)),
            Some(Vector3::new(-1.0, 0.0, 0.0))
        );
        assert_eq!(unit_direction(&Vector3::zeros()), None);
        assert_eq!(unit_direction(&Vector3::new(f64::NAN, 1.0, 0.0)), None);
        assert_eq!(unit_direction(&Vector3::new(f64::INFINITY, 0.0, 0.0)), None);
    }
}
