//! [`CrosscheckVerdict`] as text: what `pickarm crosscheck` prints.
use std::fmt::Write;

use super::crosscheck::CrosscheckVerdict;
use crate::model::{DisplayUnits, trimmed};

impl CrosscheckVerdict {
    /// The comparison (markers, joint axes, the largest position and orientation
    /// differences and where) with lengths in `units`, then the verdict.
    pub fn to_text(&self, units: DisplayUnits) -> String {
        let r = &self.report;
        let (ls, lsym) = (units.length.from_si(), units.length.symbol());
        let mut s = String::new();
        let _ = writeln!(
            s,
            "model: {}: multibody mechanism vs D-H forward kinematics, {} steps",
            r.model, r.steps
        );
        let _ = writeln!(s, "compared markers: {}", r.compared.join(", "));
        let _ = writeln!(
            s,
            "joint axes at assembly: largest offset {:.3e} {lsym}, largest angle {:.3e} rad",
            r.axis_offset * ls,
            r.axis_angle
        );
        let _ = writeln!(
            s,
            "largest position difference:    {:.3e} m ({:.2e} of the reach {} {lsym}) at t = {} s ({})",
            r.max_position_error,
            self.max_position_error_relative,
            units.length_trimmed(r.reach),
            trimmed(r.max_position_at.0),
            r.max_position_at.1
        );
        let _ = writeln!(
            s,
            "largest orientation difference: {:.3e} rad at t = {} s ({})",
            r.max_orientation_error,
            trimmed(r.max_orientation_at.0),
            r.max_orientation_at.1
        );
        let _ = writeln!(
            s,
            "{}",
            if self.pass {
                format!("agree within {:e} of the reach", self.tolerance)
            } else {
                format!(
                    "DISAGREE: more than {:e} of the reach (or rad)",
                    self.tolerance
                )
            }
        );
        s
    }
}
