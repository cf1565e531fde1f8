//! The report's inverse-kinematics section: sample targets from the arm's own
//! workspace, each solved back, every distinct solution with its branch and limits.
use pickarm_core::kinematics::ik::{IkAnswer, IkCandidate};
use pickarm_core::model::Model;
use pickarm_core::study::{IkSample, full_pose_targets};

use super::report::{Block, Section};
use super::study_blocks::fmt;
use super::study_options::StudyOptions;

/// A position error (m) in the model's unit, for a table whose header carries the unit:
/// `< 1e-9` (mm) below the 1e-12 m that counts as exact, else in scientific notation.
fn error_cell(e: f64, unit: pickarm_core::model::LengthUnit) -> String {
    if e < 1e-12 {
        format!("< {:.0e}", 1e-12 * unit.from_si())
    } else {
        format!("{:.1e}", e * unit.from_si())
    }
}

/// The display unit symbol of joint `i`'s values.
fn joint_unit(model: &Model, i: usize) -> &'static str {
    model.display_units().joint_unit(model.joints()[i].kind()).1
}

/// Joint `i`'s value (rad or m) in the display unit, number only.
fn joint_value(model: &Model, i: usize, v: f64) -> String {
    model
        .display_units()
        .joint_number(model.joints()[i].kind(), v)
}

/// Inverse kinematics of sample targets: gripper poses of seeded random configurations
/// inside the joint limits (so every target is reachable by construction), above the
/// floor; every solution with its branch and whether it is within the limits.
pub(super) fn ik_section(model: &Model, options: &StudyOptions, samples: &[IkSample]) -> Section {
    let full_pose = full_pose_targets(model);
    let mut blocks = vec![Block::Paragraph(format!(
        "{} sample targets from the arm's own workspace: the gripper {} of random configurations inside \
         the joint limits (seed {}), above the floor. Each is solved back by inverse kinematics; every \
         distinct configuration is listed once, with whether it respects the joint ranges.",
        options.request.ik_samples,
        if full_pose {
            "pose (position and orientation)"
        } else {
            "position and approach direction"
        },
        options.request.seed
    ))];
    for (k, sample) in samples.iter().enumerate() {
        blocks.push(ik_target_paragraph(model, k + 1, sample, full_pose));
        blocks.push(match &sample.answer {
            Ok(answer) => ik_solutions_table(model, answer),
            Err(e) => Block::Paragraph(format!(
                "No solution: {}.",
                pickarm_core::kinematics::describe_ik_error(model, e)
            )),
        });
    }
    if samples.is_empty() {
        blocks.push(Block::Paragraph(
            "No configuration inside the limits puts the gripper above the floor: no targets."
                .into(),
        ));
    }
    Section {
        title: "Inverse kinematics of sample targets".into(),
        blocks,
    }
}

/// Target `found`: its position, its orientation (roll-pitch-yaw for full-pose targets,
/// else the approach direction) and the configuration it was made from.
fn ik_target_paragraph(model: &Model, found: usize, sample: &IkSample, full_pose: bool) -> Block {
    let units = model.display_units();
    let (pose, q) = (&sample.pose, &sample.q);
    let orientation = if full_pose {
        let rpy = pickarm_core::spatial::rpy_from_rotation(&pose.rotation);
        format!(
            "roll-pitch-yaw [{}, {}, {}] {}",
            units.angle_number(rpy[0]),
            units.angle_number(rpy[1]),
            units.angle_number(rpy[2]),
            units.angle.symbol()
        )
    } else {
        let approach = pose.rotation.column(2).into_owned();
        format!(
            "approach [{}, {}, {}]",
            fmt(approach.x, 4),
            fmt(approach.y, 4),
            fmt(approach.z, 4)
        )
    };
    Block::Paragraph(format!(
        "Target {found} at {} {}, {orientation} (from q = [{}]):",
        units.point(pose.translation.into()),
        units.length.symbol(),
        q.iter()
            .enumerate()
            .map(|(i, v)| format!("{} {}", joint_value(model, i, *v), joint_unit(model, i)))
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// Every distinct solution of a target: branch, joints, position error, whether it is
/// within the limits and which one is chosen.
fn ik_solutions_table(model: &Model, answer: &IkAnswer) -> Block {
    let lsym = model.display_units().length.symbol();
    Block::Table {
        header: std::iter::once("solution".to_string())
            .chain(
                model
                    .joints()
                    .iter()
                    .enumerate()
                    .map(|(i, j)| format!("{} [{}]", j.name(), joint_unit(model, i))),
            )
            .chain([
                format!("position error [{lsym}]"),
                "within limits".to_string(),
                "chosen".to_string(),
            ])
            .collect(),
        rows: answer
            .solutions
            .iter()
            .enumerate()
            .map(|(k, c)| ik_solution_row(model, c, answer.chosen == Some(k)))
            .collect(),
    }
}

fn ik_solution_row(model: &Model, c: &IkCandidate, chosen: bool) -> Vec<String> {
    let branch = c.branch.map_or("numeric".to_string(), |b| b.describe());
    std::iter::once(branch)
        .chain(
            c.joints
                .iter()
                .enumerate()
                .map(|(i, v)| joint_value(model, i, *v)),
        )
        .chain([
            error_cell(c.position_error, model.display_units().length),
            if c.within_limits {
                "yes".to_string()
            } else {
                format!(
                    "no ({} outside)",
                    c.violations
                        .iter()
                        .map(|v| model.joints()[v.joint].name())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            },
            if chosen {
                "chosen (nearest, big joints weigh more)".into()
            } else {
                String::new()
            },
        ])
        .collect()
}
