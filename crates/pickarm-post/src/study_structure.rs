//! The structure sections of the study report: the structure parameters, the D-H table
//! and the gripper pose at the zero configuration.
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::model::Model;
use pickarm_core::study::StudyResults;

use crate::report::{Block, Report};
use crate::study_blocks::fmt;

fn joint_unit(model: &Model, i: usize) -> (f64, &'static str) {
    model.display_units().joint_unit(model.joints()[i].kind())
}

/// Structure parameters and the D-H table, with how the table was found and which
/// inverse kinematics the arm gets.
pub(crate) fn structure_sections(report: &mut Report, results: &StudyResults) {
    let model = &results.model;
    let paper = results.paper;
    let joints = model.joints();
    let table = &results.dh;
    let units = model.display_units();
    let base = table.world_from_base().translation;
    let s = report.section("Structure parameters");
    s.push(Block::Table {
        header: vec!["quantity".into(), "value".into()],
        rows: std::iter::once(vec![
            "base height (world z of frame 0)".to_string(),
            units.length(base.z),
        ])
        .chain(joints.iter().enumerate().map(|(i, j)| {
            let (_, u) = joint_unit(model, i);
            vec![format!("{} range", j.name()), range_text(j, units, u)]
        }))
        .chain(
            joints
                .iter()
                .zip(table.rows())
                .filter(|(_, r)| r.a() != 0.0)
                .map(|(j, r)| vec![format!("{} link length a", j.name()), units.length(r.a())]),
        )
        .chain(std::iter::once(vec![
            "reach bound (sum of the link offsets)".to_string(),
            units.length(model.reach_bound()),
        ]))
        .collect(),
    });
    let s = report.section(if paper {
        "Denavit-Hartenberg parameters (Table 1)"
    } else {
        "Denavit-Hartenberg parameters"
    });
    let (asym, lsym) = (units.angle.symbol(), units.length.symbol());
    s.push(Block::Table {
        header: [
            "i".to_string(),
            "joint".into(),
            "type".into(),
            format!("theta offset [{asym}]"),
            format!("alpha [{asym}]"),
            format!("a [{lsym}]"),
            format!("d [{lsym}]"),
            "range".into(),
        ]
        .to_vec(),
        rows: joints
            .iter()
            .zip(table.rows())
            .enumerate()
            .map(|(i, (j, r))| {
                let (_, u) = joint_unit(model, i);
                vec![
                    (i + 1).to_string(),
                    j.name().into(),
                    j.kind().name().into(),
                    units.angle_number(r.theta()),
                    units.angle_number(r.alpha()),
                    units.length_number(r.a()),
                    units.length_number(r.d()),
                    range_text(j, units, u),
                ]
            })
            .collect(),
    });
    s.push(Block::Paragraph(format!(
        "{} convention{}; angles in {}, lengths in {lsym}. Base (world -> frame 0) translation {} {lsym}.{}",
        table.convention().name(),
        if model.dh_given().is_some() { " (as given in the model file)" } else { " (converted from the joint axes)" },
        units.angle.symbol(),
        units.point(base.into()),
        match model.analytic_family() {
            Some(f) => format!(" Closed-form inverse kinematics: {f}."),
            None => format!(" Inverse kinematics is numeric ({}).", model.analytic_reason()),
        }
    )));
}

/// `world_from_gripper` at the zero configuration.
pub(crate) fn zero_pose_section(
    report: &mut Report,
    results: &StudyResults,
    summary: &mut Vec<String>,
) {
    let model = &results.model;
    let paper = results.paper;
    let units = model.display_units();
    let (ls, lsym) = (units.length.from_si(), units.length.symbol());
    let zero = gripper_pose(model, &model.zero_configuration());
    let rows = zero.to_rows(ls);
    let s = report.section("Forward kinematics at the zero configuration");
    s.push(Block::Paragraph(format!(
        "world_from_gripper at q = 0 (translation in {lsym}; columns n, o, a, p){}:",
        if paper {
            ", the paper's eq. 4 with the corrected a_y sign"
        } else {
            ""
        }
    )));
    s.push(Block::Table {
        header: vec!["".into(), "n".into(), "o".into(), "a".into(), "p".into()],
        rows: ["x", "y", "z", ""]
            .iter()
            .zip(rows.iter())
            .map(|(axis, r)| {
                std::iter::once(axis.to_string())
                    .chain(r.iter().map(|v| fmt(*v, 4)))
                    .collect()
            })
            .collect(),
    });
    summary.push(format!(
        "gripper at zero: {} {lsym}",
        units.point(zero.translation.into())
    ));
}

fn range_text(
    j: &pickarm_core::model::Joint,
    units: pickarm_core::model::DisplayUnits,
    u: &str,
) -> String {
    if j.is_unlimited() {
        "unlimited".into()
    } else {
        let [lo, hi] = j.limits();
        format!(
            "{} .. {} {u}",
            units.joint_number(j.kind(), lo),
            units.joint_number(j.kind(), hi)
        )
    }
}
