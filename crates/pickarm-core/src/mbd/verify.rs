//! Model verify, as in ADAMS: Gruebler count, true degrees of freedom from the rank of
//! the constraint Jacobian, redundant equations, unconnected and massless parts, and
//! whether the mechanism assembles.
use std::fmt::Write;

use super::data::{MechanismData, SolverOptions};
use super::element::JointType;
use super::equations::Source;
use super::mechanism::{LoadedMechanism, Mechanism};
use super::solve::assemble;

/// Options of [`verify`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VerifyOptions {
    /// Solver settings for the assembly.
    pub solver: SolverOptions,
    /// Whether dynamic quantities (torques) are asked for: then parts without mass fail
    /// the verify instead of only being listed.
    pub dynamics: bool,
}

/// A redundant equation, dropped by the solver.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct RedundantEquation {
    /// The joint it belongs to (for a motion's driver equation, the driven joint).
    pub joint: String,
    /// Which equation (`z_i . x_j`, `x position`, `motion rotation`).
    pub equation: String,
}

/// What [`verify`] found. Serializes as the JSON of `pickarm verify --json`, with
/// `joints` as an object from type name to count (`{"fixed": 1, "revolute": 4}`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct VerifyReport {
    /// The model's name.
    pub model: String,
    /// Gruebler count: 6 x moving parts - joint equations - motions (may be negative).
    pub gruebler: i64,
    /// True degrees of freedom: 6 x moving parts - rank of the constraint Jacobian.
    pub dof: usize,
    /// Moving parts (all but ground; parts fixed to ground count, as in ADAMS).
    pub moving_parts: usize,
    /// Joints by type, in [`JointType::ALL`] order, types present only.
    #[serde(serialize_with = "joints_by_name")]
    pub joints: Vec<(JointType, usize)>,
    /// Number of motions.
    pub motions: usize,
    /// Redundant equations (consistent with the others), in model order.
    pub redundant: Vec<RedundantEquation>,
    /// Parts without mass.
    pub massless_parts: Vec<String>,
    /// Parts with no chain of joints to ground.
    pub unconnected_parts: Vec<String>,
    /// Whether the mechanism assembled at t = 0.
    pub assembled: bool,
    /// Why it did not assemble.
    pub assembly_error: Option<String>,
    /// Everything that failed (empty when verified).
    pub failures: Vec<String>,
    /// Load warnings (likely unit mistakes in motion functions): empty from [`verify`],
    /// which sees only the mechanism; [`LoadedMechanism::verify`](super::LoadedMechanism::verify)
    /// fills them in from the loader.
    pub warnings: Vec<String>,
    /// True when nothing failed: the mechanism assembles, is connected to ground and
    /// has 0 degrees of freedom (and masses, when dynamics is asked for).
    pub verified: bool,
    /// Every moving part's mass, centre of mass and inertia (SI, world axes at the
    /// assembly positions), with where each came from.
    pub mass_properties: Vec<super::PartMassProperties>,
    /// Whether any part's mass properties were made up from defaults (torques and
    /// reactions are then estimates).
    pub default_masses: bool,
    /// Gravity acceleration (m/s^2, world): the model's `[mechanism] gravity`, else
    /// standard gravity 9.80665 m/s^2 down (-z).
    pub gravity: [f64; 3],
}

fn joints_by_name<S: serde::Serializer>(
    joints: &[(JointType, usize)],
    s: S,
) -> Result<S::Ok, S::Error> {
    s.collect_map(joints.iter().map(|(t, n)| (t.name(), n)))
}

/// Verifies a mechanism (assembles a fresh [`MechanismData`] at t = 0).
pub fn verify(mech: &Mechanism, options: &VerifyOptions) -> VerifyReport {
    let moving = mech.moving_parts();
    let gruebler = gruebler_count(mech);
    let joints = joints_by_type(mech);

    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, &options.solver);
    let (assembled, assembly_error) = match &assembly {
        Ok(_) => (true, None),
        Err(e) => (false, Some(e.to_string())),
    };
    let dof = data.dof();
    let redundant = redundant_equations(mech, &data);

    let massless_parts: Vec<String> = mech.parts[1..]
        .iter()
        .filter(|p| !p.mass.is_some_and(|m| m > 0.0))
        .map(|p| p.name.clone())
        .collect();
    let unconnected_parts = unconnected(mech);

    let failures = verify_failures(
        mech,
        options,
        assembly_error.as_deref(),
        &unconnected_parts,
        dof,
        &massless_parts,
    );
    let mass_properties = super::mass_properties_table(mech);
    let default_masses = mass_properties
        .iter()
        .any(|p| p.origin == super::MassOrigin::Default);
    VerifyReport {
        gravity: [mech.gravity.x, mech.gravity.y, mech.gravity.z],
        mass_properties,
        default_masses,
        model: mech.name.clone(),
        gruebler,
        dof,
        moving_parts: moving,
        joints,
        motions: mech.motions.len(),
        redundant,
        massless_parts,
        unconnected_parts,
        assembled,
        assembly_error,
        verified: failures.is_empty(),
        failures,
        warnings: Vec::new(),
    }
}

/// Gruebler count: 6 x moving parts - joint equations - motions (Gruebler-Kutzbach in
/// space; negative when over-constrained, which the rank-based `dof` corrects).
fn gruebler_count(mech: &Mechanism) -> i64 {
    let removed: usize = mech
        .joints
        .iter()
        .map(|j| j.kind.constraint_count())
        .sum::<usize>()
        + mech.motions.len();
    6 * mech.moving_parts() as i64 - removed as i64
}

/// Joint counts by type, in [`JointType::ALL`] order, types present only.
fn joints_by_type(mech: &Mechanism) -> Vec<(JointType, usize)> {
    JointType::ALL
        .iter()
        .map(|&t| (t, mech.joints.iter().filter(|j| j.kind == t).count()))
        .filter(|&(_, n)| n > 0)
        .collect()
}

/// The equations the solver dropped as redundant, named by their joint (a motion's by
/// the joint it drives).
fn redundant_equations(mech: &Mechanism, data: &MechanismData) -> Vec<RedundantEquation> {
    data.redundant_equations()
        .iter()
        .map(|&k| {
            let eq = &mech.equations[k];
            match eq.source {
                Source::Joint(j) => RedundantEquation {
                    joint: mech.joints[j.0].name.clone(),
                    equation: eq.label.to_string(),
                },
                Source::Motion(m) => RedundantEquation {
                    joint: mech.joints[mech.motions[m.0].joint.0].name.clone(),
                    equation: format!("motion {}", eq.label),
                },
            }
        })
        .collect()
}

/// What fails the verify, in report order: no assembly, parts not connected to
/// ground, degrees of freedom left, and parts without mass when dynamics is asked for.
fn verify_failures(
    mech: &Mechanism,
    options: &VerifyOptions,
    assembly_error: Option<&str>,
    unconnected_parts: &[String],
    dof: usize,
    massless_parts: &[String],
) -> Vec<String> {
    let mut failures = Vec::new();
    if let Some(e) = assembly_error {
        failures.push(format!("the model does not assemble: {e}"));
    }
    if !unconnected_parts.is_empty() {
        failures.push(format!(
            "parts not connected to ground: {}",
            unconnected_parts.join(", ")
        ));
    }
    if dof > 0 {
        let hint = if mech.generated && mech.motions.is_empty() {
            let names: Vec<&str> = mech.joints.iter().map(|j| j.name.as_str()).collect();
            format!(
                "; the mechanism is generated from the D-H rows: add a [[mechanism.motions]] for each of {}",
                names.join(", ")
            )
        } else {
            String::new()
        };
        failures.push(format!(
            "{dof} degree(s) of freedom remain: a kinematic simulation needs 0 (add a motion for each free joint coordinate){hint}"
        ));
    }
    if options.dynamics && !massless_parts.is_empty() {
        failures.push(format!(
            "parts without mass (dynamics asked for): {}",
            massless_parts.join(", ")
        ));
    }
    failures
}

/// Names of the moving parts with no chain of joints to ground.
fn unconnected(mech: &Mechanism) -> Vec<String> {
    let n = mech.parts.len();
    let mut reached = vec![false; n];
    reached[0] = true;
    let mut changed = true;
    while changed {
        changed = false;
        for j in &mech.joints {
            let (a, b) = (mech.markers[j.i.0].part.0, mech.markers[j.j.0].part.0);
            if reached[a] != reached[b] {
                reached[a] = true;
                reached[b] = true;
                changed = true;
            }
        }
    }
    (1..n)
        .filter(|&k| !reached[k])
        .map(|k| mech.parts[k].name.clone())
        .collect()
}

impl VerifyReport {
    /// The report as text, ending with the verdict: what `pickarm verify` prints and the
    /// study report shows.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        self.write_counts(&mut s);
        self.write_redundant(&mut s);
        self.write_checks(&mut s);
        self.write_verdict(&mut s);
        s
    }

    /// Parts, joints, motions, the Gruebler count worked out, and the true degrees of
    /// freedom.
    fn write_counts(&self, s: &mut String) {
        let r = self;
        let joints: Vec<String> = r
            .joints
            .iter()
            .map(|(t, n)| format!("{n} {}", t.name()))
            .collect();
        let equations: usize = r.joints.iter().map(|(t, n)| t.constraint_count() * n).sum();
        let _ = writeln!(
            s,
            "moving parts:        {} (ground not counted)",
            r.moving_parts
        );
        let _ = writeln!(
            s,
            "joints:              {}",
            if joints.is_empty() {
                "none".into()
            } else {
                joints.join(", ")
            }
        );
        let _ = writeln!(s, "motions:             {}", r.motions);
        let _ = writeln!(
            s,
            "Gruebler count:      {} (6 x {} moving parts - {equations} joint equations - {} motions)",
            r.gruebler, r.moving_parts, r.motions
        );
        let _ = writeln!(
            s,
            "degrees of freedom:  {} (from the rank of the constraint Jacobian)",
            r.dof
        );
    }

    /// The redundant equations, one a line, or `none`.
    fn write_redundant(&self, s: &mut String) {
        if self.redundant.is_empty() {
            let _ = writeln!(s, "redundant equations: none");
        } else {
            let _ = writeln!(
                s,
                "redundant equations: {} (dropped, as ADAMS does):",
                self.redundant.len()
            );
            for e in &self.redundant {
                let _ = writeln!(s, "  joint {}: {}", e.joint, e.equation);
            }
        }
    }

    /// Massless and unconnected parts, the assembly result and gravity.
    fn write_checks(&self, s: &mut String) {
        let r = self;
        let none = |v: &[String]| {
            if v.is_empty() {
                "none".to_string()
            } else {
                v.join(", ")
            }
        };
        let _ = writeln!(s, "parts without mass:  {}", none(&r.massless_parts));
        let _ = writeln!(
            s,
            "parts not connected to ground: {}",
            none(&r.unconnected_parts)
        );
        let _ = writeln!(
            s,
            "assembly at t = 0:   {}",
            if r.assembled { "ok" } else { "failed" }
        );
        let g = r.gravity;
        let _ = writeln!(
            s,
            "gravity:             [{}, {}, {}] m/s^2{}",
            g[0],
            g[1],
            g[2],
            if g == super::STANDARD_GRAVITY {
                " (standard gravity, 9.80665 m/s^2 down)"
            } else {
                ""
            }
        );
    }

    /// The load warnings, then the verdict with the failures.
    fn write_verdict(&self, s: &mut String) {
        for w in &self.warnings {
            let _ = writeln!(s, "{w}");
        }
        if self.verified {
            let _ = writeln!(s, "Model verified successfully");
        } else {
            let _ = writeln!(s, "Model verification failed:");
            for f in &self.failures {
                let _ = writeln!(s, "  - {f}");
            }
        }
    }
}

impl LoadedMechanism {
    /// [`verify`] of the mechanism, with the load warnings in the report.
    pub fn verify(&self, options: &VerifyOptions) -> VerifyReport {
        let mut report = verify(&self.mechanism, options);
        report.warnings.splice(0..0, self.warnings.iter().cloned());
        report
    }
}

#[cfg(test)]
mod report_tests {
    use crate::mbd::{LoadedMechanism, VerifyOptions, verify};

    #[test]
    fn verify_report_serializes_joints_by_type_and_takes_the_load_warnings() {
        let loaded = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
        let r = loaded.verify(&VerifyOptions::default());
        // Gruebler by hand: 6 x 5 moving parts - 6 (fixed bed) - 4 x 5 (revolutes) - 4
        // motions = 0.
        assert_eq!((r.gruebler, r.dof, r.moving_parts), (0, 0, 5));
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(
            v["joints"],
            serde_json::json!({ "fixed": 1, "revolute": 4 })
        );
        assert_eq!(v["model"], "eggplant");
        assert_eq!(v["verified"], true);
        assert_eq!(v["redundant"], serde_json::json!([]));
        // The printed paper drive `180*sin(...)` warns at load; the mechanism does not
        // carry it, the loaded verify reports it.
        let text = crate::model::builtin_source("eggplant").unwrap().replacen(
            "180d*sin(75d*time - 90d) + 180d",
            "180*sin(75d*time - 90d) + 180d",
            1,
        );
        let loaded = LoadedMechanism::parse(&text, "printed.toml").unwrap();
        assert_eq!(loaded.warnings.len(), 1, "{:?}", loaded.warnings);
        assert!(loaded.warnings[0].starts_with("printed.toml:"));
        assert!(
            verify(&loaded.mechanism, &VerifyOptions::default())
                .warnings
                .is_empty()
        );
        assert_eq!(
            loaded.verify(&VerifyOptions::default()).warnings,
            loaded.warnings
        );
    }
}
