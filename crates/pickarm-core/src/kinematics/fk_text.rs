//! [`FkReport`] as text: what `pickarm fk` and `demo` print.
use std::fmt::Write;

use nalgebra::Matrix3;

use super::fk::{FkReport, PoseReport};
use crate::model::{DisplayUnits, Model};

/// A pose given as 4 rows (translation in m): position in the display length unit,
/// the n/o/a axes, and roll-pitch-yaw in degrees.
fn pose_rows_text(label: &str, m: &[[f64; 4]; 4], units: DisplayUnits) -> String {
    let mut s = String::new();
    let column = |k: usize| format!("[{:.6}, {:.6}, {:.6}]", m[0][k], m[1][k], m[2][k]);
    let rotation = Matrix3::from_fn(|i, k| m[i][k]);
    let rpy = crate::spatial::rpy_from_rotation(&rotation).map(f64::to_degrees);
    let _ = writeln!(s, "{label}:");
    let _ = writeln!(
        s,
        "  position p = {} {}",
        units.point_to([m[0][3], m[1][3], m[2][3]], 4),
        units.length.symbol()
    );
    let _ = writeln!(s, "  n (x axis) = {}", column(0));
    let _ = writeln!(s, "  o (y axis) = {}", column(1));
    let _ = writeln!(s, "  a (z axis, approach) = {}", column(2));
    let _ = writeln!(
        s,
        "  rpy = [{:.4}, {:.4}, {:.4}] deg",
        rpy[0], rpy[1], rpy[2]
    );
    s
}

impl PoseReport {
    /// The pose under `label`: position, n/o/a axes and roll-pitch-yaw (degrees).
    pub fn to_text(&self, label: &str, units: DisplayUnits) -> String {
        pose_rows_text(label, &self.matrix, units)
    }
}

impl FkReport {
    /// The model, the joint values in its units, the gripper pose and (when the report
    /// has them) every joint frame.
    pub fn to_text(&self, model: &Model) -> String {
        let units = model.display_units();
        let joints: Vec<String> = model
            .joints()
            .iter()
            .zip(&self.joints)
            .map(|(j, &q)| format!("{} = {}", j.name(), units.joint_fixed(j.kind(), q)))
            .collect();
        let mut s = format!("model: {}\njoints: {}\n", self.model, joints.join(", "));
        s.push_str(&self.tool.to_text("gripper", units));
        for (i, f) in self.frames.iter().flatten().enumerate() {
            let label = format!("frame {i} ({})", f.name);
            s.push_str(&pose_rows_text(&label, &f.matrix, units));
        }
        s
    }
}
