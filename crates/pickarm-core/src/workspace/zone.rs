//! A crop's required zone, compiled to SI: a section rectangle, a world box or listed
//! fruit points, with the approach the gripper needs there.
use nalgebra::Vector3;

use super::reach::Approach;
use crate::model::LengthUnit;

/// The required zone's shape, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub enum ZoneShape {
    /// A rectangle of the section: `r` from the waist axis, `z` world height (m).
    Rectangle {
        /// `[r_min, r_max]` (m).
        r: [f64; 2],
        /// `[z_min, z_max]` (m).
        z: [f64; 2],
    },
    /// A world-aligned box (m).
    Box {
        /// Lower corner.
        min: Vector3<f64>,
        /// Upper corner.
        max: Vector3<f64>,
    },
    /// Listed points (fruit positions), each with an optional approach of its own.
    Points(Vec<ZonePoint>),
}

/// One listed zone point.
#[derive(Debug, Clone, PartialEq)]
pub struct ZonePoint {
    /// The point's name: its `id` cell, else its data row's number (`1`, `2`, ...), as a
    /// picking scenario names the fruit of the same file.
    pub id: String,
    /// World position of the gripper centre (m).
    pub position: Vector3<f64>,
    /// This point's approach (world), overriding the zone's.
    pub approach: Option<Vector3<f64>>,
}

/// A required zone, compiled to SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    /// The shape.
    pub shape: ZoneShape,
    /// The required approach. For a rectangle a vector is read in section components
    /// `[radial (away from the waist axis), tangential, up]`; otherwise in world axes.
    pub approach: Approach,
    /// Largest angle off the approach (rad).
    pub tolerance: f64,
    /// Grid step of the coverage check (m): rectangle and box are checked on a grid
    /// including their edges and corners.
    pub spacing: f64,
    /// The unit the zone was written in (for printing).
    pub unit: LengthUnit,
}
