//! Mass properties of homogeneous shapes: a mechanism part's mass from a density.
use nalgebra::{Matrix3, Vector3};

use super::solid::{Shape, TriangleMesh};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Mass properties of a homogeneous body: mass (kg), centre of mass (m) and inertia
/// about the centre of mass (kg m^2), in the shape's coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass.
    pub mass: f64,
    /// Centre of mass.
    pub cm: V3,
    /// Inertia tensor about the centre of mass.
    pub inertia: Matrix3<f64>,
}

impl MassProperties {
    /// No mass at the origin.
    pub const ZERO: MassProperties = MassProperties {
        mass: 0.0,
        cm: V3::new(0.0, 0.0, 0.0),
        inertia: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The two bodies together (both in the same frame): masses add, the centre of mass
    /// is the mass-weighted mean, inertias move to it by the parallel-axis theorem.
    pub fn combine(&self, other: &MassProperties) -> MassProperties {
        let m = self.mass + other.mass;
        if m <= 0.0 {
            return MassProperties {
                mass: 0.0,
                cm: (self.cm + other.cm) / 2.0,
                inertia: self.inertia + other.inertia,
            };
        }
        let cm = (self.cm * self.mass + other.cm * other.mass) / m;
        let shift = |i: &MassProperties| {
            let d = i.cm - cm;
            i.inertia + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * i.mass
        };
        MassProperties {
            mass: m,
            cm,
            inertia: shift(self) + shift(other),
        }
    }
}

impl Shape {
    /// The centroid.
    pub fn centroid(&self) -> V3 {
        match self {
            Shape::Cylinder { from, to, .. } => (from + to) * 0.5,
            Shape::Cuboid { center, .. } | Shape::Sphere { center, .. } => *center,
            Shape::Mesh { .. } | Shape::Compound(_) => self.mass_properties(1.0).cm,
        }
    }

    /// Volume (m^3).
    pub fn volume(&self) -> f64 {
        match self {
            Shape::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            } => {
                std::f64::consts::PI
                    * (radius * radius - inner_radius * inner_radius)
                    * (to - from).norm()
            }
            Shape::Cuboid { size, .. } => size.x * size.y * size.z,
            Shape::Sphere { radius, .. } => 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3),
            Shape::Mesh { .. } | Shape::Compound(_) => self.mass_properties(1.0).mass,
        }
    }

    /// Mass properties at `density` (kg/m^3); a mesh that was not loaded has none.
    pub fn mass_properties(&self, density: f64) -> MassProperties {
        let mass = match self {
            Shape::Mesh {
                pose, scale, mesh, ..
            } => {
                return match mesh {
                    Some(mesh) => mesh_mass_properties(pose, scale, mesh, density),
                    None => no_mass_at(pose),
                };
            }
            Shape::Compound(parts) => {
                return parts.iter().fold(MassProperties::ZERO, |total, g| {
                    total.combine(&g.mass_properties(density))
                });
            }
            _ => density * self.volume(),
        };
        let inertia = match self {
            Shape::Cylinder {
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
            Shape::Cuboid { size, rotation, .. } => {
                let (a, b, c) = (size.x * size.x, size.y * size.y, size.z * size.z);
                let body = Matrix3::from_diagonal(&V3::new(b + c, a + c, a + b)) * (mass / 12.0);
                rotation * body * rotation.transpose()
            }
            Shape::Sphere { radius, .. } => Matrix3::identity() * (0.4 * mass * radius * radius),
            Shape::Mesh { .. } | Shape::Compound(_) => unreachable!("returned above"),
        };
        MassProperties {
            mass,
            cm: self.centroid(),
            inertia,
        }
    }
}

/// No mass, at the origin of `pose`.
fn no_mass_at(pose: &Pose) -> MassProperties {
    MassProperties {
        mass: 0.0,
        cm: pose.translation,
        inertia: Matrix3::zeros(),
    }
}

/// Mass properties of a closed triangle mesh of uniform density: the sum over
/// triangles of the signed tetrahedra they form with the origin (volume `a.(b x c)/6`,
/// centroid `(a + b + c)/4`, second moment `V/20 (a a^T + b b^T + c c^T + s s^T)`
/// with `s = a + b + c`), in the coordinates `pose` places the mesh in.
fn mesh_mass_properties(
    pose: &Pose,
    scale: &V3,
    mesh: &TriangleMesh,
    density: f64,
) -> MassProperties {
    let (mut vol, mut first, mut second) = (0.0, V3::zeros(), Matrix3::zeros());
    for [a, b, c] in mesh.placed(pose, scale) {
        let v = a.dot(&b.cross(&c)) / 6.0;
        let s = a + b + c;
        vol += v;
        first += s * (v / 4.0);
        second += (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose())
            * (v / 20.0);
    }
    if vol.abs() < 1e-300 {
        return no_mass_at(pose);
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
        let g = Shape::Mesh {
            filename: "cube.stl".into(),
            pose,
            scale: V3::new(0.2, 0.4, 0.6),
            mesh: Some(std::sync::Arc::new(mesh)),
        };
        let b = Shape::Cuboid {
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
        let g = Shape::Cylinder {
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
