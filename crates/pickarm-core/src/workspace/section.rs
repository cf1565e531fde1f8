//! The vertical cross-section plane of a model's workspace.
use nalgebra::Vector3;

use crate::kinematics::gripper_pose;
use crate::model::{JointKind, Model};

/// How world points map to the section's `(r, z)` coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SectionKind {
    /// The first joint is a waist (revolute about a vertical axis): `r` is the distance
    /// from the waist axis (>= 0), `z` the world height. The workspace at any waist angle
    /// is the same set turned about the axis, so every sample counts, whatever its
    /// azimuth; a point reached with the arm folded back counts at its distance `|r|`.
    /// With a waist range under a full turn, a cell is reachable at *some* azimuth.
    Revolved,
    /// No waist: the section is the vertical plane through the base origin along
    /// `direction`; `r` is the signed distance along it. Samples within half an r-cell
    /// of the plane count (every sample, for an arm moving in that plane).
    Planar,
}

/// The section plane of a model, derived from its geometry at the zero configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionFrame {
    /// Revolved (waist) or planar.
    pub kind: SectionKind,
    /// A point on the waist axis (revolved) or the base origin (planar), world (m).
    pub origin: Vector3<f64>,
    /// Unit horizontal direction of `r > 0` for the canonical plane: the arm's plane at
    /// waist angle 0 (revolved) or the section plane (planar).
    pub direction: Vector3<f64>,
    /// Waist range covers a full turn (revolved only).
    pub full_turn: bool,
}

impl SectionFrame {
    /// The section frame of `model`.
    pub fn of_model(model: &Model) -> Self {
        let q0 = model.zero_configuration();
        let (axis, origin) = model.joint_axis_world(&q0, 0);
        let first = &model.joints()[0];
        let waist = first.kind() == JointKind::Revolute && axis.x.hypot(axis.y) < 1e-9;
        let tip = gripper_pose(model, &q0).translation - origin;
        let horizontal = Vector3::new(tip.x, tip.y, 0.0);
        let direction = if horizontal.norm() > 1e-9 {
            horizontal.normalize()
        } else {
            Vector3::x()
        };
        let [lo, hi] = first.limits();
        Self {
            kind: if waist {
                SectionKind::Revolved
            } else {
                SectionKind::Planar
            },
            origin,
            direction,
            full_turn: waist && hi - lo >= std::f64::consts::TAU - 1e-9,
        }
    }

    /// `(r, z, lateral)` of a world point: `lateral` is the distance off the canonical
    /// plane for a planar section (0 for a revolved one).
    #[inline(always)]
    pub fn project(&self, p: &Vector3<f64>) -> (f64, f64, f64) {
        let dx = p.x - self.origin.x;
        let dy = p.y - self.origin.y;
        match self.kind {
            SectionKind::Revolved => ((dx * dx + dy * dy).sqrt(), p.z, 0.0),
            SectionKind::Planar => {
                let (ux, uy) = (self.direction.x, self.direction.y);
                (dx * ux + dy * uy, p.z, (uy * dx - ux * dy).abs())
            }
        }
    }

    /// The world point of section coordinates `(r, z)` in the canonical plane.
    pub fn world_point(&self, r: f64, z: f64) -> Vector3<f64> {
        Vector3::new(
            self.origin.x + r * self.direction.x,
            self.origin.y + r * self.direction.y,
            z,
        )
    }

    /// A world vector from section components: along `direction` (radial), across the
    /// plane (`z x direction`, tangential) and up.
    pub fn world_vector(&self, radial: f64, tangential: f64, up: f64) -> Vector3<f64> {
        let t = Vector3::z().cross(&self.direction);
        self.direction * radial + t * tangential + Vector3::z() * up
    }
}
