//! The solids and their change of frame.
use std::sync::Arc;

use nalgebra::{Matrix3, Vector3};

use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// A triangle mesh loaded from a file (vertices in the mesh's own frame, unscaled).
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    /// Triangles as three corners each (m).
    pub triangles: Vec<[Vector3<f32>; 3]>,
}

impl TriangleMesh {
    /// The triangles with every corner scaled by `scale` per mesh axis, then placed by
    /// `pose`; corners in file order.
    pub fn placed<'a>(
        &'a self,
        pose: &'a Pose,
        scale: &'a V3,
    ) -> impl Iterator<Item = [V3; 3]> + 'a {
        self.triangles
            .iter()
            .map(move |t| t.map(|v| mesh_point(pose, scale, &v)))
    }
}

/// A mesh vertex scaled per mesh axis, then placed by `pose`.
fn mesh_point(pose: &Pose, scale: &V3, v: &Vector3<f32>) -> V3 {
    pose.transform_point(&V3::new(
        v.x as f64 * scale.x,
        v.y as f64 * scale.y,
        v.z as f64 * scale.z,
    ))
}

/// Whether `scale` mirrors the mesh (a negative product): its placed triangles then wind
/// the other way.
pub fn mirrors(scale: &V3) -> bool {
    scale.x * scale.y * scale.z < 0.0
}

/// A solid, in the coordinates of the frame its holder names (m).
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A cylinder between two end-face centres, hollow when `inner_radius > 0`.
    Cylinder {
        /// Centre of one end face.
        from: V3,
        /// Centre of the other end face.
        to: V3,
        /// Outer radius.
        radius: f64,
        /// Inner radius (0 for a solid cylinder).
        inner_radius: f64,
    },
    /// A rectangular box.
    Cuboid {
        /// Centre.
        center: V3,
        /// Edge lengths along the box axes.
        size: V3,
        /// Box axes (columns).
        rotation: Matrix3<f64>,
    },
    /// A sphere.
    Sphere {
        /// Centre.
        center: V3,
        /// Radius.
        radius: f64,
    },
    /// A triangle mesh from a file (URDF `<mesh>`), kept in its own frame; `mesh` is
    /// `None` when the file could not be loaded (a mechanism then draws the part's
    /// stand-in primitive).
    Mesh {
        /// The file name as written in the model.
        filename: String,
        /// Placement of the mesh frame.
        pose: Pose,
        /// Scale per mesh axis, applied before `pose`.
        scale: V3,
        /// The loaded triangles, in the mesh frame.
        mesh: Option<Arc<TriangleMesh>>,
    },
    /// Several shapes of one part (a URDF link with several visuals).
    Compound(Vec<Shape>),
}

impl Shape {
    /// A box centred on the frame's origin along its axes (URDF `<box>`).
    pub fn centred_box(size: V3) -> Shape {
        Shape::Cuboid {
            center: V3::zeros(),
            size,
            rotation: Matrix3::identity(),
        }
    }

    /// A solid cylinder centred on the frame's origin along its z (URDF `<cylinder>`):
    /// its end faces at `-length / 2` and `length / 2`.
    pub fn centred_cylinder(radius: f64, length: f64) -> Shape {
        Shape::Cylinder {
            from: V3::new(0.0, 0.0, -(length / 2.0)),
            to: V3::new(0.0, 0.0, length / 2.0),
            radius,
            inner_radius: 0.0,
        }
    }

    /// A sphere centred on the frame's origin (URDF `<sphere>`).
    pub fn centred_sphere(radius: f64) -> Shape {
        Shape::Sphere {
            center: V3::zeros(),
            radius,
        }
    }

    /// The shape moved by the rigid displacement `d` (`d.transform_point` applied to
    /// every point): with `d = b_from_a` the shape given in frame a, in frame b.
    pub fn transformed(&self, d: &Pose) -> Shape {
        match self {
            Shape::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            } => Shape::Cylinder {
                from: d.transform_point(from),
                to: d.transform_point(to),
                radius: *radius,
                inner_radius: *inner_radius,
            },
            Shape::Cuboid {
                center,
                size,
                rotation,
            } => Shape::Cuboid {
                center: d.transform_point(center),
                size: *size,
                rotation: d.rotation * rotation,
            },
            Shape::Sphere { center, radius } => Shape::Sphere {
                center: d.transform_point(center),
                radius: *radius,
            },
            Shape::Mesh {
                filename,
                pose,
                scale,
                mesh,
            } => Shape::Mesh {
                filename: filename.clone(),
                pose: d.compose(pose),
                scale: *scale,
                mesh: mesh.clone(),
            },
            Shape::Compound(parts) => {
                Shape::Compound(parts.iter().map(|g| g.transformed(d)).collect())
            }
        }
    }

    /// The lowest z of the shape (the solid, not only its axis); infinite for a mesh
    /// that was not loaded.
    pub fn lowest_z(&self) -> f64 {
        match self {
            Shape::Cylinder {
                from, to, radius, ..
            } => {
                let axis = to - from;
                let len = axis.norm();
                // The lowest point of a cylinder lies on one of its end circles.
                let uz = if len > 0.0 { axis.z / len } else { 1.0 };
                let drop = radius * (1.0 - uz * uz).max(0.0).sqrt();
                from.z.min(to.z) - drop
            }
            Shape::Cuboid {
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
            Shape::Sphere { center, radius } => center.z - radius,
            Shape::Mesh {
                pose, scale, mesh, ..
            } => {
                let (r, t) = (pose.rotation.row(2), pose.translation.z);
                mesh.iter()
                    .flat_map(|m| m.triangles.iter().flatten())
                    .map(|v| {
                        r[0] * scale.x * v.x as f64
                            + r[1] * scale.y * v.y as f64
                            + r[2] * scale.z * v.z as f64
                            + t
                    })
                    .fold(f64::INFINITY, f64::min)
            }
            Shape::Compound(parts) => parts
                .iter()
                .map(Shape::lowest_z)
                .fold(f64::INFINITY, f64::min),
        }
    }
}
