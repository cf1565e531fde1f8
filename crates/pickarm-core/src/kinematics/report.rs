//! The report form of an IK outcome: what `pickarm ik --json` prints.
use super::ik;

/// How an IK request ended, in [`IkReport::status`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IkStatus {
    /// A solution within the joint limits was chosen.
    Solved,
    /// Solutions exist, none within the joint limits.
    OutsideLimits,
    /// The target is out of reach (proved: beyond the reach bound, or by a closed form).
    Unreachable,
    /// The position is reachable within the limits, but not with the approach.
    ApproachImpossible,
    /// The search found no solution after its starts: reachability unknown.
    NotFound,
    /// Another error (see [`IkReport::error`]).
    Failed,
}

/// A solution's closed-form branch in report form: the branch's fields
/// (`{"waist": "front", "elbow": "up"}`, `{"shoulder", "elbow", "wrist"}`), or
/// `{"numeric": true}` for a numeric solution.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(untagged)]
pub enum BranchReport {
    /// A closed-form branch.
    Closed(ik::SolutionBranch),
    /// A numeric solution.
    Numeric {
        /// Always true.
        numeric: bool,
    },
}

/// A joint outside its range, by name (SI: rad / m).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LimitViolationReport {
    /// The joint's name.
    pub joint: String,
    /// Its value.
    pub value: f64,
    /// Signed excess beyond the nearest limit (negative below the lower one).
    pub excess: f64,
}

/// One IK solution in report form (SI).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct IkSolutionReport {
    /// Joint values (rad / m).
    pub joints: Vec<f64>,
    /// Whether every joint is inside its range.
    pub within_limits: bool,
    /// The closed-form branch, or numeric.
    pub branch: BranchReport,
    /// The joints outside their range.
    pub violations: Vec<LimitViolationReport>,
    /// A singular configuration (`"shoulder"`, `"elbow"`, `"wrist"`), if any.
    pub singular: Option<ik::Singularity>,
    /// 7-DOF: the redundant joint's value (rad / m).
    pub redundant: Option<f64>,
    /// Gripper position error by forward kinematics (m).
    pub position_error: f64,
    /// Gripper orientation error (rad; beyond the cone for an approach cone).
    pub orientation_error: f64,
    /// Angle of the approach from the requested one (rad; 0 for free and full-pose goals).
    pub deviation: f64,
    /// The other joint values of this configuration within the joint ranges (whole-turn
    /// copies), when asked for (`--turns`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turns: Option<Vec<Vec<f64>>>,
}

/// The outcome of an IK request in report form: what `pickarm ik --json` prints. SI
/// throughout (joints rad / m, errors m / rad); `error` is a sentence with lengths in
/// the model's unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct IkReport {
    /// The model's name.
    pub model: String,
    /// The model's length unit, a display hint (the numbers are SI).
    pub length_unit: &'static str,
    /// `true` when solutions exist (in limits or not), `false` when the target is
    /// proved out of reach with its approach, `null` when unknown (nothing found, not
    /// proved).
    pub reachable: Option<bool>,
    /// How the request ended.
    pub status: IkStatus,
    /// The solver that ran.
    pub solver: ik::SolverUsed,
    /// Every solution found.
    pub solutions: Vec<IkSolutionReport>,
    /// Index into `solutions` of the chosen one (`null` when none is within the limits).
    pub chosen: Option<usize>,
    /// Why the numeric solver was used for an automatic request, or other remarks.
    pub note: Option<String>,
    /// Why there is no solution (only on an error).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// [`IkReport`] of `result`, the outcome of [`ik::solve_ik`] for `request` on `model`.
pub fn ik_report(
    model: &crate::model::Model,
    request: &ik::IkRequest,
    result: &Result<ik::IkAnswer, ik::IkError>,
) -> IkReport {
    let (answer, error) = match result {
        Ok(a) => (Some(a), None),
        Err(e) => (None, Some(e)),
    };
    let solutions = answer.map_or_else(Vec::new, |a| {
        a.solutions
            .iter()
            .map(|s| IkSolutionReport {
                joints: s.joints.clone(),
                within_limits: s.within_limits,
                branch: s.branch.map_or(
                    BranchReport::Numeric { numeric: true },
                    BranchReport::Closed,
                ),
                violations: s
                    .violations
                    .iter()
                    .map(|v| LimitViolationReport {
                        joint: model.joints()[v.joint].name().to_string(),
                        value: v.value,
                        excess: v.excess,
                    })
                    .collect(),
                singular: s.singular,
                redundant: s.redundant,
                position_error: s.position_error,
                orientation_error: s.orientation_error,
                deviation: s.deviation,
                turns: request.turns.then(|| s.turns.clone()),
            })
            .collect()
    });
    let chosen = answer.and_then(|a| a.chosen);
    let (reachable, status) = match error {
        None if chosen.is_some() => (Some(true), IkStatus::Solved),
        None => (Some(true), IkStatus::OutsideLimits),
        Some(e) => {
            let proved = e.is_unreachable().then_some(false);
            match e.unreached() {
                Some(ik::Unreached::OutOfReach | ik::Unreached::TooClose) => {
                    (Some(false), IkStatus::Unreachable)
                }
                Some(ik::Unreached::ApproachImpossible) => (proved, IkStatus::ApproachImpossible),
                Some(ik::Unreached::JointLimit) => (None, IkStatus::OutsideLimits),
                Some(ik::Unreached::NotFound) => (None, IkStatus::NotFound),
                None => (None, IkStatus::Failed),
            }
        }
    };
    IkReport {
        model: model.name().to_string(),
        length_unit: model.display_units().length.symbol(),
        reachable,
        status,
        solver: answer.map_or_else(|| ik::solver_for(model, request), |a| a.solver),
        solutions,
        chosen,
        note: answer.and_then(|a| a.note.clone()),
        error: error.map(|e| ik::describe_ik_error(model, e)),
    }
}

#[cfg(test)]
mod report_tests {
    use super::ik::{IkError, IkRequest, OrientationGoal, solve_ik};
    use super::*;
    use crate::kinematics::{gripper_pose, wrap_angle};
    use nalgebra::Vector3;

    fn request(position: Vector3<f64>) -> IkRequest {
        let model = crate::model::builtin_model("eggplant").unwrap();
        IkRequest::new(&model, position, OrientationGoal::Pitch(0.0))
    }

    #[test]
    fn ik_report_of_the_four_closed_form_solutions() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        // 600 mm from the waist axis at 30 deg azimuth, 500 mm up, horizontal approach.
        let target = Vector3::new(0.6 * 30f64.to_radians().cos(), 0.3, 0.5);
        let req = request(target);
        let result = solve_ik(&model, &req);
        let r = ik_report(&model, &req, &result);
        assert_eq!((r.reachable, r.status), (Some(true), IkStatus::Solved));
        assert_eq!(r.solutions.len(), 4);
        assert!(r.error.is_none());
        for s in &r.solutions {
            // Second route: forward kinematics of the reported joints.
            let p = gripper_pose(&model, &s.joints);
            assert!((p.translation - target).norm() < 1e-10, "{s:?}");
            // Horizontal approach: the last link's pitch q2 + q3 + q4 is 0 (mod 2 pi).
            let pitch = s.joints[1] + s.joints[2] + s.joints[3];
            assert!(wrap_angle(pitch).abs() < 1e-9 || !s.within_limits);
            assert!(matches!(s.branch, BranchReport::Closed(_)));
            // Violations carry names, and only out-of-limit solutions have them.
            assert_eq!(s.violations.is_empty(), s.within_limits);
            for v in &s.violations {
                let j = model.joint_index(&v.joint).unwrap();
                assert_eq!(v.value, s.joints[j]);
            }
        }
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(v["status"], "solved");
        assert_eq!(v["solver"], "analytic");
        assert!(v["solutions"][0]["branch"]["waist"].is_string());
        assert!(v.get("error").is_none());
    }

    #[test]
    fn ik_report_of_failures_says_why() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        // 2 m out at the shoulder's height: 2 m from the base origin (on the shoulder
        // axis), beyond the reach bound 0.35 + 0.35 + 0.18 = 0.88 m: proved.
        let req = request(Vector3::new(2.0, 0.0, 0.34));
        let result = solve_ik(&model, &req);
        let r = ik_report(&model, &req, &result);
        assert_eq!(
            (r.reachable, r.status),
            (Some(false), IkStatus::Unreachable)
        );
        assert!(r.solutions.is_empty() && r.chosen.is_none());
        let e = r.error.as_deref().unwrap();
        assert!(
            e.contains(
                "2000.0 mm from the base origin, beyond the arm's longest reach of 880.0 mm"
            ),
            "{e}"
        );
        // Inside the bound, beyond the annulus: 0.3 m out and 0.8 m above the shoulder
        // with a horizontal approach puts the wrist point at (0.12, 0.8) m from the
        // shoulder, 0.8090 - 0.70 = 0.1090 m outside the 350 + 350 mm arm's annulus.
        // Pointing up the arm gets there: the approach is impossible (proved), the
        // position is not.
        let req = request(Vector3::new(0.3, 0.0, 1.14));
        let r = ik_report(&model, &req, &solve_ik(&model, &req));
        assert_eq!(
            (r.reachable, r.status),
            (Some(false), IkStatus::ApproachImpossible)
        );
        let e = r.error.as_deref().unwrap();
        let d = (0.12f64.hypot(0.8) - 0.70) * 1e3;
        assert!(e.contains(&format!("{d:.1} mm outside the reachable annulus; the position alone is reachable within the joint limits")), "{e}");
        // A search that finds nothing leaves reachability unknown.
        let not_found = Err(IkError::NotFound {
            iterations: 100,
            starts: 8,
            position_error: 0.002,
            orientation_error: 0.1,
        });
        let r = ik_report(&model, &req, &not_found);
        assert_eq!((r.reachable, r.status), (None, IkStatus::NotFound));
        let e = r.error.unwrap();
        assert!(
            e.contains("no solution found after 8 numeric starts (best residual 2.000e0 mm"),
            "{e}"
        );
        let v = serde_json::to_value(ik_report(&model, &req, &not_found)).unwrap();
        assert_eq!(v["reachable"], serde_json::Value::Null);
        assert_eq!(v["status"], "not_found");
    }
}
