//! Violations as text, one renderer for both forms: the lines `simulate` and `traj`
//! print and the rows of the report's violation table. Both read the
//! [`ViolationSummary`] of a violation, in the run's display units.
use std::fmt::Write;

use super::element::Freedom;
use super::simulate::SimulationResults;
use super::summary::ViolationSummary;
use super::violations::Violation;
use crate::model::trimmed;

/// How a violation's value reads: display units per SI unit, the symbol (`/s` added
/// for a speed), and the decimals of the report's table (0.1 mm, else 4).
#[derive(Clone, Copy)]
struct Scale {
    per_si: f64,
    unit: &'static str,
    decimals: usize,
}

impl Scale {
    /// The run's display length unit.
    fn length(results: &SimulationResults) -> Self {
        let l = results.display.length;
        Self {
            per_si: l.from_si(),
            unit: l.symbol(),
            decimals: l.decimals(),
        }
    }

    /// The unit of `joint`'s values (SI without a unit for a joint without a freedom).
    fn joint(results: &SimulationResults, joint: Option<&str>) -> Self {
        let freedom = joint.and_then(|j| results.joint(j)).and_then(|j| j.freedom);
        match freedom {
            Some(Freedom::Translational) => Self::length(results),
            Some(Freedom::Rotational) => Self {
                per_si: results.display.angle.from_si(),
                unit: results.display.angle.symbol(),
                decimals: 4,
            },
            None => Self {
                per_si: 1.0,
                unit: "",
                decimals: 4,
            },
        }
    }

    /// `v` trimmed (the CLI's lines).
    fn trimmed(self, v: f64) -> String {
        trimmed(v * self.per_si)
    }

    /// `v` at the table's decimals (the report's rows).
    fn fixed(self, v: f64) -> String {
        crate::model::fixed(v * self.per_si, self.decimals)
    }
}

/// The floor violation's subject: `part NAME` or `marker NAME (on PART)`.
fn floor_subject(s: &ViolationSummary) -> String {
    let part = s.part.as_deref().unwrap_or("");
    match &s.marker {
        Some(m) => format!("marker {m} (on {part})"),
        None => format!("part {part}"),
    }
}

impl SimulationResults {
    /// One indented line on `v`, as `simulate` prints it: when it starts (to 1 µs), the
    /// limit and the extreme, in the display units.
    pub fn violation_line(&self, v: &Violation) -> String {
        let s = ViolationSummary::new(v, self);
        let when = s.extreme_time.or(s.peak_time).or(s.deepest_time);
        let (time, when) = (s.time, when.unwrap_or(0.0));
        let joint = s.joint.as_deref().unwrap_or("");
        let k = Scale::joint(self, s.joint.as_deref());
        let (limit, value) = (k.trimmed(s.limit.unwrap_or(0.0)), k.trimmed(s.value));
        let u = k.unit;
        match v {
            Violation::JointLimit { .. } => format!(
                "  {joint}: passes its limit {limit} {u} at t = {time:.6} s; extreme {value} {u} at t = {when:.4} s"
            ),
            Violation::Speed { .. } => format!(
                "  {joint}: faster than its max_velocity {limit} {u}/s from t = {time:.6} s; peak {value} {u}/s at t = {when:.4} s"
            ),
            Violation::Floor { .. } => format!(
                "  {}: below the floor from t = {time:.6} s, deepest {} {} at t = {when:.4} s",
                floor_subject(&s),
                self.display.length.number_to(s.value, 3),
                self.display.length.symbol()
            ),
        }
    }

    /// The report table's row on `v`: kind, subject, first time, and what happened.
    pub fn violation_row(&self, v: &Violation) -> Vec<String> {
        let s = ViolationSummary::new(v, self);
        let when = s.extreme_time.or(s.peak_time).or(s.deepest_time);
        let when = crate::model::fixed(when.unwrap_or(0.0), 3);
        let k = Scale::joint(self, s.joint.as_deref());
        let (limit, value) = (k.fixed(s.limit.unwrap_or(0.0)), k.fixed(s.value));
        let u = k.unit;
        let (kind, what) = match v {
            Violation::JointLimit { .. } => (
                "joint limit".to_string(),
                format!("limit {limit} {u} crossed; extreme {value} {u} at t = {when} s"),
            ),
            Violation::Speed { .. } => (
                "joint speed".to_string(),
                format!("max_velocity {limit} {u}/s exceeded; peak {value} {u}/s at t = {when} s"),
            ),
            Violation::Floor { subject, .. } => (
                format!("floor ({})", subject.name()),
                format!(
                    "{} {} below the floor at t = {when} s",
                    self.display.length.number(s.value),
                    self.display.length.symbol()
                ),
            ),
        };
        vec![
            kind,
            v.name().to_string(),
            crate::model::fixed(s.time, 4),
            what,
        ]
    }

    /// The joint-limit verdict, the speed and floor violations (with the floor verdict
    /// when the model has a floor), one line each, as `simulate` and `traj` print them.
    pub fn violations_text(&self) -> String {
        let of = |kind: &str| -> Vec<&Violation> {
            self.violations
                .iter()
                .filter(|v| v.kind() == kind)
                .collect()
        };
        let (limits, speeds, floors) = (of("joint_limit"), of("speed"), of("floor"));
        let mut s = String::from(if limits.is_empty() {
            "\njoint limits: respected\n"
        } else {
            "\njoint-limit violations:\n"
        });
        let lines = |s: &mut String, vs: &[&Violation]| {
            for v in vs {
                let _ = writeln!(s, "{}", self.violation_line(v));
            }
        };
        lines(&mut s, &limits);
        if !speeds.is_empty() {
            s.push_str("speed-limit violations:\n");
        }
        lines(&mut s, &speeds);
        match self.floor {
            None => {}
            Some(_) if floors.is_empty() => s.push_str("floor clearance: kept\n"),
            Some(z) => {
                let _ = writeln!(
                    s,
                    "floor-clearance violations (floor z = {} {}):",
                    self.display.length_trimmed(z),
                    self.display.length.symbol()
                );
            }
        }
        lines(&mut s, &floors);
        s
    }
}
