//! Mass properties of part shapes, and the shapes' lowest points for floor checks.
use nalgebra::{Matrix3, Vector3};

use super::element::Geometry;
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
            Geometry::Cuboid { center, .. } | Geometry::Sphere { center, .. } => *center,
            Geometry::Mesh { .. } | Geometry::Compound(_) => self.mass_properties(1.0).cm,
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
            Geometry::Sphere { radius, .. } => 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3),
            Geometry::Mesh { .. } | Geometry::Compound(_) => self.mass_properties(1.0).mass,
        }
    }

    /// Mass properties at `density` (kg/m^3).
    pub fn mass_properties(&self, density: f64) -> MassProperties {
        match self {
            Geometry::Mesh { pose, scale, mesh } => {
                return mesh_mass_properties(pose, scale, mesh, density);
            }
            Geometry::Compound(parts) => {
                let mut total = crate::model::Inertial {
                    mass: 0.0,
                    cm: V3::zeros(),
                    inertia: Matrix3::zeros(),
                };
                for g in parts {
                    let mp = g.mass_properties(density);
                    total = total.combine(&crate::model::Inertial {
                        mass: mp.mass,
                        cm: mp.cm,
                        inertia: mp.inertia,
                    });
                }
                return MassProperties {
                    mass: total.mass,
                    cm: total.cm,
                    inertia: total.inertia,
                };
            }
            _ => {}
        }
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
            Geometry::Sphere { radius, .. } => Matrix3::identity() * (0.4 * mass * radius * radius),
            Geometry::Mesh { .. } | Geometry::Compound(_) => unreachable!("handled above"),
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
            Geometry::Sphere { center, radius } => Geometry::Sphere {
                center: d.transform_point(center),
                radius: *radius,
            },
            Geometry::Mesh { pose, scale, mesh } => Geometry::Mesh {
                pose: d.compose(pose),
                scale: *scale,
                mesh: mesh.clone(),
            },
            Geometry::Compound(parts) => {
                Geometry::Compound(parts.iter().map(|g| g.transformed(d)).collect())
            }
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
            Geometry::Sphere { center, radius } => center.z - radius,
            Geometry::Mesh { pose, scale, mesh } => {
                let (r, t) = (pose.rotation.row(2), pose.translation.z);
                mesh.triangles
                    .iter()
                    .flatten()
                    .map(|v| {
                        r[0] * scale.x * v.x as f64
                            + r[1] * scale.y * v.y as f64
                            + r[2] * scale.z * v.z as f64
                            + t
                    })
                    .fold(f64::INFINITY, f64::min)
            }
            Geometry::Compound(parts) => parts
                .iter()
                .map(Geometry::lowest_z)
                .fold(f64::INFINITY, f64::min),
        }
    }
}

/// Mass properties of a closed triangle mesh of uniform density: the sum over
/// triangles of the signed tetrahedra they form with the origin (volume `a.(b x c)/6`,
/// centroid `(a + b + c)/4`, second moment `V/20 (a a^T + b b^T + c c^T + s s^T)`
/// with `s = a + b + c`), in world coordinates.
fn mesh_mass_properties(
    pose: &Pose,
    scale: &V3,
    mesh: &crate::model::TriangleMesh,
    density: f64,
) -> MassProperties {
    let (mut vol, mut first, mut second) = (0.0, V3::zeros(), Matrix3::zeros());
    let world = |v: &nalgebra::Vector3<f32>| {
        pose.transform_point(&V3::new(
            v.x as f64 * scale.x,
            v.y as f64 * scale.y,
            v.z as f64 * scale.z,
        ))
    };
    for t in &mesh.triangles {
        let (a, b, c) = (world(&t[0]), world(&t[1]), world(&t[2]));
        let v = a.dot(&b.cross(&c)) / 6.0;
        let s = a + b + c;
        vol += v;
        first += s * (v / 4.0);
        second += (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose())
            * (v / 20.0);
    }
    if vol.abs() < 1e-300 {
        return MassProperties {
            mass: 0.0,
            cm: pose.translation,
            inertia: Matrix3::zeros(),
        };
    }
    let cm = first / vol;
    let central = second - cm * cm.transpose() * vol;
    let inertia = (Matrix3::identity() * central.trace() - central) * density;
    MassProperties {
        mass: density * vol,
        cm,
        inertia,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mesh_cube_matches_the_box_formula() {
        use crate::model::TriangleMesh;
        use nalgebra::Vector3 as V;
        // A closed, outward-wound unit cube from 12 triangles.
        let c = |x: f32, y: f32, z: f32| V::new(x, y, z);
        let p = [
            c(0., 0., 0.),
            c(1., 0., 0.),
            c(1., 1., 0.),
            c(0., 1., 0.),
            c(0., 0., 1.),
            c(1., 0., 1.),
            c(1., 1., 1.),
            c(0., 1., 1.),
        ];
        let faces = [
            [0, 3, 2],
            [0, 2, 1],
            [4, 5, 6],
            [4, 6, 7],
            [0, 1, 5],
            [0, 5, 4],
            [2, 3, 7],
            [2, 7, 6],
            [1, 2, 6],
            [1, 6, 5],
            [0, 4, 7],
            [0, 7, 3],
        ];
        let mesh = TriangleMesh {
            triangles: faces.iter().map(|f| [p[f[0]], p[f[1]], p[f[2]]]).collect(),
        };
        let pose = Pose::new(
            *nalgebra::Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix(),
            V3::new(0.5, -1.0, 2.0),
        );
        let g = Geometry::Mesh {
            pose,
            scale: V3::new(0.2, 0.4, 0.6),
            mesh: std::sync::Arc::new(mesh),
        };
        let b = Geometry::Cuboid {
            center: pose.transform_point(&V3::new(0.1, 0.2, 0.3)),
            size: V3::new(0.2, 0.4, 0.6),
            rotation: pose.rotation,
        };
        let (m1, m2) = (g.mass_properties(1000.0), b.mass_properties(1000.0));
        assert!((m1.mass - m2.mass).abs() < 1e-9, "{} {}", m1.mass, m2.mass);
        assert!((m1.cm - m2.cm).norm() < 1e-6);
        assert!((m1.inertia - m2.inertia).norm() < 1e-6 * m2.inertia.norm());
        assert!((g.lowest_z() - b.lowest_z()).abs() < 1e-6);
    }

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
