//! The differences from the seed paper: each item is a claim of the paper set against
//! the number the tool computes now for the same model and run.
use nalgebra::Vector3;
use pickarm_core::expr::{Expr, LintMode};
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{ArmGeometry, GripperTarget, TargetOrientation, solve_arm};
use pickarm_core::kinematics::wrap_angle;
use pickarm_core::mbd::{SimulationResults, VerifyReport, Violation};
use pickarm_core::model::Model;
use pickarm_core::rng::SplitMix64;

/// The paper's drives as printed (eqs. 7-10), for the lint comparison.
pub const PRINTED_DRIVES: [(&str, &str); 4] = [
    ("waist", "180 * sin(75d * time - 90d) + 180d"),
    ("shoulder", "-45 * sin(180d * time - 90d) - 45d"),
    ("elbow", "-30d * sin(145d * time - 90d) - 30d"),
    ("wrist", "80d * sin(145d - time - 90d) + 80d"),
];

/// What the tool finds wrong in the seed paper, each item with the number computed now.
pub fn paper_differences(
    model: &Model,
    verify: &VerifyReport,
    results: &SimulationResults,
) -> Vec<String> {
    let mut out = vec![approach_sign_difference(model)];
    out.extend(ik_solution_count_difference(model));
    out.push(drive_typos_difference());
    out.push(joint_range_difference(results));
    out.push(joint_speed_difference(results));
    out.push(dof_difference(verify));
    out.extend(floor_difference(results));
    out.extend(marker_difference(results));
    out
}

/// Eq. 4 prints a_y with the wrong sign: the approach at a sample configuration, and the
/// determinant of the printed [n o a] (1 for a rotation).
fn approach_sign_difference(model: &Model) -> String {
    let q = [
        30f64.to_radians(),
        20f64.to_radians(),
        -30f64.to_radians(),
        40f64.to_radians(),
    ];
    let pose = gripper_pose(model, &q);
    let (s1, c234) = (q[0].sin(), (q[1] + q[2] + q[3]).cos());
    let r = pose.rotation;
    let printed = Vector3::new(r[(0, 2)], -s1 * c234, r[(2, 2)]);
    let det_printed = r.column(0).cross(&r.column(1)).dot(&printed);
    format!(
        "Eq. 4 prints a_y = -S1*C234. At q = (30, 20, -30, 40) deg the computed approach has a_y = {:+.4} = +S1*C234; \
         the printed sign gives {:+.4}, and the printed [n o a] is then no rotation: det = {:.4} instead of 1 (a is not n x o).",
        r[(1, 2)],
        printed.y,
        det_printed
    )
}

/// The paper counts 8 inverse solutions: the most the closed form finds over seeded
/// random configurations, and how often it recovers the one it started from.
fn ik_solution_count_difference(model: &Model) -> Option<String> {
    let geo = ArmGeometry::from_model(model).ok()?;
    let mut rng = SplitMix64::new(2024);
    let (mut max_solutions, mut recovered, trials) = (0, 0, 2000);
    for _ in 0..trials {
        let q: Vec<f64> = (0..4).map(|_| rng.uniform(-3.1, 3.1)).collect();
        let p = gripper_pose(model, &q);
        let t = GripperTarget {
            position: p.translation,
            orientation: TargetOrientation::Approach(p.rotation.column(2).into()),
        };
        if let Ok(sols) = solve_arm(&geo, &t) {
            max_solutions = max_solutions.max(sols.len());
            if sols.as_slice().iter().any(|s| {
                s.joints
                    .iter()
                    .zip(&q)
                    .all(|(a, b)| wrap_angle(a - b).abs() < 1e-6)
            }) {
                recovered += 1;
            }
        }
    }
    Some(format!(
        "The paper counts 8 inverse solutions. Over {trials} random configurations the closed form finds at most {max_solutions} \
         (waist front/back x elbow up/down) and recovers the original configuration in {recovered} of {trials}: theta2 is fixed \
         once theta1 and theta3 are."
    ))
}

/// The typos in the printed drives, as the unit lint finds them.
fn drive_typos_difference() -> String {
    let mut typos = Vec::new();
    for (joint, printed) in PRINTED_DRIVES {
        if let Ok(e) = Expr::parse(printed) {
            for w in e.lint(LintMode::Revolute) {
                typos.push(format!("{joint} `{printed}`: {}", w.message));
            }
        }
    }
    format!(
        "The printed drives (eqs. 7-10) trip {} unit-lint warning(s): {}. The model uses the intended forms.",
        typos.len(),
        typos.join("; ")
    )
}

/// The joint ranges the paper's own drives break.
fn joint_range_difference(results: &SimulationResults) -> String {
    let limit_breaks: Vec<String> = results
        .violations
        .iter()
        .filter_map(|v| match v {
            Violation::JointLimit {
                joint,
                time,
                limit,
                extreme,
                ..
            } => Some(format!(
                "{joint} leaves its {:.0} deg limit at t = {:.4} s (reaches {:.1} deg)",
                limit.to_degrees(),
                time,
                extreme.to_degrees()
            )),
            _ => None,
        })
        .collect();
    format!(
        "The paper's drives violate its own joint ranges: {}.",
        if limit_breaks.is_empty() {
            "none found".into()
        } else {
            limit_breaks.join("; ")
        }
    )
}

/// The paper's "30 deg/s" against the computed peak speed of each driven joint.
fn joint_speed_difference(results: &SimulationResults) -> String {
    let peaks: Vec<String> = results
        .joints
        .iter()
        .filter(|j| j.driven && !j.velocity.is_empty())
        .map(|j| {
            format!(
                "{} {:.1} deg/s",
                j.name,
                j.velocity
                    .iter()
                    .fold(0.0f64, |m, v| m.max(v.abs()))
                    .to_degrees()
            )
        })
        .collect();
    format!(
        "\"Rotational speed of each joint 30 deg/s\" contradicts the drives; computed peak joint speeds: {}.",
        peaks.join(", ")
    )
}

/// The English text's degrees of freedom against `model verify`.
fn dof_difference(verify: &VerifyReport) -> String {
    format!(
        "The English text reports \"degrees of freedom for model..1\"; model verify computes {} DOF (Gruebler count {}), as the Chinese text says.",
        verify.dof, verify.gruebler
    )
}

/// Where the motion drives the arm below the floor (none: no item).
fn floor_difference(results: &SimulationResults) -> Option<String> {
    let floor: Vec<String> = results
        .violations
        .iter()
        .filter_map(|v| match v {
            Violation::Floor {
                name, time, depth, ..
            } => Some(format!(
                "{name} from t = {time:.3} s ({:.0} mm deep)",
                depth * 1e3
            )),
            _ => None,
        })
        .collect();
    (!floor.is_empty()).then(|| {
        format!(
            "With the 340 mm pedestal the motion drives the arm below the floor: {}.",
            floor.join("; ")
        )
    })
}

/// The paper's marker reading at t = 0 against the first marker in the world frame.
fn marker_difference(results: &SimulationResults) -> Option<String> {
    let m = results.markers.first()?;
    let p = m.position[0] * 1e3;
    Some(format!(
        "The paper's marker reading at t = 0 (x = -66, y = 113, z = -897 mm) is in an undefined ADAMS frame; in the world frame of this model {} starts at [{:.1}, {:.1}, {:.1}] mm.",
        m.name, p.x, p.y, p.z
    ))
}
