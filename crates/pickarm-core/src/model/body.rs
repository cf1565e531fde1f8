//! The rigid bodies of a chain: mass properties and shapes, in each body's own frame.
use std::sync::Arc;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::spatial::Pose;

/// Mass properties of a body (URDF `<inertial>`), SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub cm: Vector3<f64>,
    /// Inertia tensor about the centre of mass, body-frame axes (kg m^2).
    pub inertia: Matrix3<f64>,
}

impl Inertial {
    /// The inertial of `self` and `other` together (both in the same frame): masses
    /// add, the centre of mass is the mass-weighted mean, inertias move to it by the
    /// parallel-axis theorem.
    pub fn combine(&self, other: &Inertial) -> Inertial {
        let m = self.mass + other.mass;
        if m <= 0.0 {
            return Inertial {
                mass: 0.0,
                cm: (self.cm + other.cm) / 2.0,
                inertia: self.inertia + other.inertia,
            };
        }
        let cm = (self.cm * self.mass + other.cm * other.mass) / m;
        let shift = |i: &Inertial| {
            let d = i.cm - cm;
            i.inertia + (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * i.mass
        };
        Inertial {
            mass: m,
            cm,
            inertia: shift(self) + shift(other),
        }
    }

    /// The same mass properties expressed in a parent frame (`parent_from_self`).
    pub fn transformed(&self, parent_from_self: &Pose) -> Inertial {
        let r = parent_from_self.rotation;
        Inertial {
            mass: self.mass,
            cm: parent_from_self.transform_point(&self.cm),
            inertia: r * self.inertia * r.transpose(),
        }
    }
}

/// A triangle mesh loaded from a file (vertices in the mesh's own frame, scaled).
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    /// Triangles as three corners each (m).
    pub triangles: Vec<[Vector3<f32>; 3]>,
}

/// A shape (URDF `<geometry>`), in the frame of its visual.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A box centred on the origin with these edge lengths (m).
    Box {
        /// Edge lengths along x, y, z.
        size: Vector3<f64>,
    },
    /// A cylinder along z, centred on the origin.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length (m).
        length: f64,
    },
    /// A sphere centred on the origin.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A mesh file; `mesh` is `None` when it could not be loaded (then drawn as the
    /// body's stand-in primitive).
    Mesh {
        /// The file name as written in the URDF.
        filename: String,
        /// Scale per axis.
        scale: Vector3<f64>,
        /// The loaded triangles.
        mesh: Option<Arc<TriangleMesh>>,
    },
}

/// A shape placed in a body frame, with an optional colour.
#[derive(Debug, Clone, PartialEq)]
pub struct Visual {
    /// Body frame -> shape frame.
    pub origin: Pose,
    /// The shape.
    pub shape: Shape,
    /// RGBA colour (0..1), if the file gave one.
    pub color: Option<[f32; 4]>,
}

/// One rigid body of the chain: everything rigidly attached behind one joint (URDF links
/// joined by fixed joints are merged into it).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Body {
    /// Name (the first URDF link of the body, or `<joint>_link`).
    pub name: String,
    /// The URDF links merged into this body.
    pub links: Vec<String>,
    /// Mass properties in the body frame, if the file gave any.
    pub inertial: Option<Inertial>,
    /// Shapes to draw, in the body frame.
    pub visuals: Vec<Visual>,
    /// Shapes for collision checks, in the body frame.
    pub collisions: Vec<Visual>,
}

/// The checks a body's inertia tensor (kg m², about its centre of mass) must pass, as
/// the model file loader applies them to a `[[mechanism.parts]]` inertia: finite,
/// positive semi-definite, and principal moments that a rigid body can have (each at most
/// the sum of the other two, with 10 % allowed for rounding). Errors with the reason, to
/// be prefixed with what the inertia belongs to.
pub(crate) fn check_inertia(t: &Matrix3<f64>) -> Result<(), String> {
    if !t.iter().all(|x| x.is_finite()) {
        return Err("inertia must be finite and positive semi-definite".into());
    }
    let eig = SymmetricEigen::new(*t).eigenvalues;
    let tol = 1e-12 * t.trace().abs().max(1e-300);
    if !eig.iter().all(|e| *e >= -tol) {
        return Err("inertia must be finite and positive semi-definite".into());
    }
    // Real files round and estimate inertias, so only a clear breach (10 %) is an error.
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    let over = |x: f64, y: f64, z: f64| x > 1.1 * (y + z) + tol;
    if over(a, b, c) || over(b, a, c) || over(c, a, b) {
        return Err(format!(
            "no rigid body has this inertia: its principal moments {a:.4e}, {b:.4e}, {c:.4e} kg m² break the triangle inequality (each must be at most the sum of the other two; 10 % is allowed for rounding)"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combining_two_point_masses_gives_the_dumbbell_inertia() {
        let a = Inertial {
            mass: 2.0,
            cm: Vector3::new(-0.5, 0.0, 0.0),
            inertia: Matrix3::zeros(),
        };
        let b = Inertial {
            mass: 2.0,
            cm: Vector3::new(0.5, 0.0, 0.0),
            inertia: Matrix3::zeros(),
        };
        let c = a.combine(&b);
        assert_eq!(c.mass, 4.0);
        assert!(c.cm.norm() < 1e-15);
        // I_yy = I_zz = sum m r^2 = 2 * 0.25 * 2 = 1, I_xx = 0.
        assert!((c.inertia - Matrix3::from_diagonal(&Vector3::new(0.0, 1.0, 1.0))).norm() < 1e-15);
    }
}
