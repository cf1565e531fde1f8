//! [`SimulationResults`] as text: what `pickarm simulate` and `traj --out` print.
use std::fmt::Write;

use super::element::Freedom;
use super::simulate::SimulationResults;
use crate::model::trimmed;

impl SimulationResults {
    /// The run (model, time span, steps, where the table went: `results_file`, with its
    /// rows), the warnings (`load_warnings`, the loader's, then the run's), the
    /// violations, the marker readings at the start and end, and the peak drivers, in
    /// the model's units.
    pub fn to_text(&self, results_file: &std::path::Path, load_warnings: &[String]) -> String {
        let mut s = String::new();
        let end = self.times.last().copied().unwrap_or(0.0);
        let _ = writeln!(
            s,
            "model: {}, 0 to {} s in {} steps",
            self.name,
            trimmed(end),
            self.steps()
        );
        let _ = writeln!(
            s,
            "results: {} ({} rows)",
            results_file.display(),
            self.times.len()
        );
        for w in load_warnings.iter().chain(&self.warnings) {
            let _ = writeln!(s, "warning: {w}");
        }
        s.push_str(&self.violations_text());
        s.push_str(&self.readings_text());
        s.push_str(&self.peak_drivers_text());
        s
    }

    /// Each output marker's position and velocity at the start and the end.
    fn readings_text(&self) -> String {
        let d = self.display;
        let lsym = d.length.symbol();
        let mut s = String::from("\n");
        for (label, k) in [("start", 0), ("end", self.steps())] {
            for m in &self.markers {
                // `+ 0.0` turns -0 into 0 for printing.
                let (p, v) = (m.position[k].add_scalar(0.0), m.velocity[k].add_scalar(0.0));
                let _ = writeln!(
                    s,
                    "{} at t = {} s ({label}): position {} {lsym}, velocity {} {lsym}/s",
                    m.name,
                    trimmed(self.times[k]),
                    d.point_to([p.x, p.y, p.z], 3),
                    d.point_to([v.x, v.y, v.z], 3),
                );
            }
        }
        s
    }

    /// The peak torque (or force) of each driven joint.
    fn peak_drivers_text(&self) -> String {
        let mut s = String::new();
        for j in self.joints.iter().filter(|j| j.driven) {
            let (k, tq) = j.torque.iter().enumerate().fold((0, 0.0f64), |b, (k, t)| {
                if t.abs() > b.1.abs() { (k, *t) } else { b }
            });
            let (what, unit) = if j.freedom == Some(Freedom::Translational) {
                ("force", "N")
            } else {
                ("torque", "N*m")
            };
            let _ = writeln!(
                s,
                "peak driver {what}: {} {tq:.4} {unit} at t = {} s",
                j.name,
                trimmed(self.times[k])
            );
        }
        s
    }
}
