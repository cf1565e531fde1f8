//! Mass properties of part shapes, and the shapes' lowest points for floor checks.
use nalgebra::{Matrix3, Vector3};

use super::mechanism::Geometry;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Mass properties of a homogeneous body: mass (kg), centre of mass (m) and inertia
/// about the centre of mass (kg m^2), in the geometry's coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass.
    pub mass: f64,
    /// Centre of mass.
    pub cm: V3,
    /// Inertia tensor about the centre of mass.
    pub inertia: Matrix3<f64>,
}

impl Geometry {
    /// The centroid.
    pub fn centroid(&self) -> V3 {
        match self {
            Geometry::Cylinder { from, to, .. } => (from + to) * 0.5,
            Geometry::Cuboid { center, .. } => *center,
        }
    }

    /// Volume (m^3).
    pub fn volume(&self) -> f64 {
        match self {
            Geometry::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            } => {
                std::f64::consts::PI
                    * (radius * radius - inner_radius * inner_radius)
                    * (to - from).norm()
            }
            Geometry::Cuboid { size, .. } => size.x * size.y * size.z,
        }
    }

    /// Mass properties at `density` (kg/m^3).
    pub fn mass_properties(&self, density: f64) -> MassProperties {
        let mass = density * self.volume();
        let inertia = match self {
            Geometry::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            } => {
                let axis = to - from;
                let len = axis.norm();
                let u = if len > 0.0 { axis / len } else { V3::z() };
                let rr = radius * radius + inner_radius * inner_radius;
                let axial = mass * rr / 2.0;
                let transverse = mass * (3.0 * rr + len * len) / 12.0;
                let uu = u * u.transpose();
                (Matrix3::identity() - uu) * transverse + uu * axial
            }
            Geometry::Cuboid { size, rotation, .. } => {
                let (a, b, c) = (size.x * size.x, size.y * size.y, size.z * size.z);
                let body = Matrix3::from_diagonal(&V3::new(b + c, a + c, a + b)) * (mass / 12.0);
                rotation * body * rotation.transpose()
            }
        };
        MassProperties {
            mass,
            cm: self.centroid(),
            inertia,
        }
    }

    /// The shape moved by the rigid displacement `d` (`d.transform_point` applied to
    /// every point): with `d = world_from_part * declared_pose.inverse()` this is the
    /// shape at a simulated instant.
    pub fn transformed(&self, d: &Pose) -> Geometry {
        match self {
            Geometry::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            } => Geometry::Cylinder {
                from: d.transform_point(from),
                to: d.transform_point(to),
                radius: *radius,
                inner_radius: *inner_radius,
            },
            Geometry::Cuboid {
                center,
                size,
                rotation,
            } => Geometry::Cuboid {
                center: d.transform_point(center),
                size: *size,
                rotation: d.rotation * rotation,
            },
        }
    }

    /// The lowest world z of the shape (the solid, not only its axis).
    pub fn lowest_z(&self) -> f64 {
        match self {
            Geometry::Cylinder {
                from, to, radius, ..
            } => {
                let axis = to - from;
                let len = axis.norm();
                // The lowest point of a cylinder lies on one of its end circles.
                let uz = if len > 0.0 { axis.z / len } else { 1.0 };
                let drop = radius * (1.0 - uz * uz).max(0.0).sqrt();
                from.z.min(to.z) - drop
            }
            Geometry::Cuboid {
                center,
                size,
                rotation,
            } => {
                let half = size * 0.5;
                let mut low = f64::INFINITY;
                for k in 0..8 {
                    let s = V3::new(
                        if k & 1 == 0 { -half.x } else { half.x },
                        if k & 2 == 0 { -half.y } else { half.y },
                        if k & 4 == 0 { -half.z } else { half.z },
                    );
                    low = low.min((center + rotation * s).z);
                }
                low
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tube_inertia_matches_the_textbook() {
        let g = Geometry::Cylinder {
            from: V3::zeros(),
            to: V3::new(0.35, 0.0, 0.0),
            radius: 0.03,
            inner_radius: 0.026,
        };
        let mp = g.mass_properties(2700.0);
        let m = 2700.0 * std::f64::consts::PI * (0.03f64.powi(2) - 0.026f64.powi(2)) * 0.35;
        assert!((mp.mass - m).abs() < 1e-12);
        assert!(
            (mp.inertia[(0, 0)] - m * (0.03f64.powi(2) + 0.026f64.powi(2)) / 2.0).abs() < 1e-15
        );
        let it = m * (3.0 * (0.03f64.powi(2) + 0.026f64.powi(2)) + 0.35 * 0.35) / 12.0;
        assert!((mp.inertia[(1, 1)] - it).abs() < 1e-15 && (mp.inertia[(2, 2)] - it).abs() < 1e-15);
        assert!((g.lowest_z() + 0.03).abs() < 1e-15);
    }
}
