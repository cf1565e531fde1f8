use nalgebra::{Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3};

/// A rigid transform: rotation matrix plus translation (SI lengths).
///
/// Stored as a 3 x 3 matrix rather than a quaternion because D-H chains compose
/// matrices column by column (see `kinematics::fk`), which is cheaper than
/// quaternion products followed by a conversion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Rotation part; columns are the frame's x, y, z axes in the parent frame.
    pub rotation: Matrix3<f64>,
    /// Origin of the frame in the parent frame.
    pub translation: Vector3<f64>,
}

impl Default for Pose {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Pose {
    /// The identity transform.
    pub const IDENTITY: Pose = Pose {
        rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        translation: Vector3::new(0.0, 0.0, 0.0),
    };

    /// A transform from a rotation and a translation.
    pub fn new(rotation: Matrix3<f64>, translation: Vector3<f64>) -> Self {
        Self {
            rotation,
            translation,
        }
    }

    /// A pure translation.
    pub fn from_translation(translation: Vector3<f64>) -> Self {
        Self {
            rotation: Matrix3::identity(),
            translation,
        }
    }

    /// A transform from URDF-style `xyz` and `rpy` (fixed-axis roll, pitch, yaw).
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self {
            rotation: rotation_from_rpy(rpy),
            translation: Vector3::new(xyz[0], xyz[1], xyz[2]),
        }
    }

    /// The composition `self * other` (`a_from_b * b_from_c = a_from_c`).
    #[inline]
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// The inverse transform (`a_from_b` becomes `b_from_a`).
    #[inline]
    pub fn inverse(&self) -> Pose {
        let rt = self.rotation.transpose();
        Pose {
            rotation: rt,
            translation: -(rt * self.translation),
        }
    }

    /// Maps a point given in the child frame into the parent frame.
    #[inline]
    pub fn transform_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * p + self.translation
    }

    /// Maps a direction given in the child frame into the parent frame.
    #[inline]
    pub fn transform_vector(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.rotation * v
    }

    /// The 4 x 4 homogeneous matrix.
    pub fn to_homogeneous(&self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }

    /// Rows of the 4 x 4 homogeneous matrix, with the translation scaled by
    /// `length_scale` (to print in a model's length unit).
    pub fn to_rows(&self, length_scale: f64) -> [[f64; 4]; 4] {
        let r = &self.rotation;
        let t = self.translation * length_scale;
        [
            [r[(0, 0)], r[(0, 1)], r[(0, 2)], t.x],
            [r[(1, 0)], r[(1, 1)], r[(1, 2)], t.y],
            [r[(2, 0)], r[(2, 1)], r[(2, 2)], t.z],
            [0.0, 0.0, 0.0, 1.0],
        ]
    }
}

impl std::ops::Mul for Pose {
    type Output = Pose;
    fn mul(self, rhs: Pose) -> Pose {
        self.compose(&rhs)
    }
}

/// URDF's fixed-axis roll-pitch-yaw: `R = Rz(yaw) * Ry(pitch) * Rx(roll)`, angles in rad.
pub fn rotation_from_rpy(rpy: [f64; 3]) -> Matrix3<f64> {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// The inverse of [`rotation_from_rpy`]: `[roll, pitch, yaw]` in rad, pitch in
/// `[-pi/2, pi/2]`. At pitch = +-pi/2 (gimbal lock) roll is set to 0.
pub fn rpy_from_rotation(r: &Matrix3<f64>) -> [f64; 3] {
    let sp = (-r[(2, 0)]).clamp(-1.0, 1.0);
    let pitch = sp.asin();
    if (1.0 - sp.abs()) < 1e-12 {
        // Gimbal lock: only yaw - roll (or yaw + roll) is defined.
        let yaw = (-r[(0, 1)]).atan2(r[(1, 1)]);
        [0.0, pitch, yaw]
    } else {
        let roll = r[(2, 1)].atan2(r[(2, 2)]);
        let yaw = r[(1, 0)].atan2(r[(0, 0)]);
        [roll, pitch, yaw]
    }
}

/// The rotation vector (axis times angle, angle in `[0, pi]`) of a rotation matrix:
/// the SO(3) logarithm. Goes through a unit quaternion (Shepperd's method), which keeps
/// full relative precision for small angles, where `acos((trace - 1) / 2)` loses half
/// the digits, and stays defined near pi.
pub fn rotation_log(r: &Matrix3<f64>) -> Vector3<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    let (w, v) = (q.w, q.imag());
    let (w, v) = if w < 0.0 { (-w, -v) } else { (w, v) };
    let s = v.norm();
    if s < 1e-300 {
        return Vector3::zeros();
    }
    v * (2.0 * s.atan2(w) / s)
}

/// The cross-product matrix: `skew(a) * b == a.cross(&b)`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Unit;

    #[test]
    fn rotation_log_small_and_large_angles() {
        let axis = Unit::new_normalize(Vector3::new(0.3, -1.0, 0.4));
        for angle in [1e-9, 1e-5, 0.3, 2.0, std::f64::consts::PI - 1e-7] {
            let r = Rotation3::from_axis_angle(&axis, angle);
            let v = rotation_log(r.matrix());
            assert!(
                (v - axis.into_inner() * angle).norm() < 1e-15 + 1e-12 * angle,
                "{angle}"
            );
        }
        assert_eq!(rotation_log(&Matrix3::identity()), Vector3::zeros());
    }

    #[test]
    fn rpy_matches_fixed_axis_product() {
        let rpy = [0.3, -0.7, 1.9];
        let expected = Rotation3::from_axis_angle(&Vector3::z_axis(), rpy[2])
            * Rotation3::from_axis_angle(&Vector3::y_axis(), rpy[1])
            * Rotation3::from_axis_angle(&Vector3::x_axis(), rpy[0]);
        assert_relative_eq!(rotation_from_rpy(rpy), *expected.matrix(), epsilon = 1e-15);
        let back = rpy_from_rotation(&rotation_from_rpy(rpy));
        for k in 0..3 {
            assert_relative_eq!(back[k], rpy[k], epsilon = 1e-12);
        }
    }

    #[test]
    fn pitch_ninety_turns_x_into_minus_z() {
        let r = rotation_from_rpy([0.0, std::f64::consts::FRAC_PI_2, 0.0]);
        assert_relative_eq!(r * Vector3::x(), -Vector3::z(), epsilon = 1e-15);
        assert_relative_eq!(r * Vector3::z(), Vector3::x(), epsilon = 1e-15);
    }

    #[test]
    fn inverse_and_compose() {
        let axis = Unit::new_normalize(Vector3::new(1.0, 2.0, -0.5));
        let a = Pose::new(
            *Rotation3::from_axis_angle(&axis, 0.8).matrix(),
            Vector3::new(0.1, -0.2, 0.3),
        );
        let id = a.compose(&a.inverse());
        assert_relative_eq!(id.rotation, Matrix3::identity(), epsilon = 1e-15);
        assert_relative_eq!(id.translation, Vector3::zeros(), epsilon = 1e-15);
        let h = a.to_homogeneous() * a.to_homogeneous();
        assert_relative_eq!((a * a).to_homogeneous(), h, epsilon = 1e-15);
    }
}
