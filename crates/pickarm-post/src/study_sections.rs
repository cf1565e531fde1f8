//! The sections of a study report that stand on their own: workspace, design,
//! verify text, violation rows, and the differences from the seed paper.
use std::path::PathBuf;

use crate::error::Result;
use nalgebra::Vector3;
use pickarm_core::expr::{Expr, LintMode};
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{ArmGeometry, GripperTarget, TargetOrientation, solve_arm};
use pickarm_core::kinematics::wrap_angle;
use pickarm_core::mbd::{SimulationResults, VerifyReport, Violation};
use pickarm_core::model::Model;
use pickarm_core::rng::SplitMix64;

use super::report::{Block, Section};
use super::study::{PRINTED_DRIVES, StudyOptions, figure_block, fmt};

/// The verify report as ADAMS-like text.
pub fn verify_text(v: &VerifyReport) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "moving parts:        {}", v.moving_parts);
    for (t, n) in &v.joints {
        let _ = writeln!(s, "{:<20} {n}", format!("{} joints:", t.name()));
    }
    let _ = writeln!(s, "motions:             {}", v.motions);
    let _ = writeln!(s, "Gruebler count:      {}", v.gruebler);
    let _ = writeln!(
        s,
        "degrees of freedom:  {} (rank of the constraint Jacobian)",
        v.dof
    );
    for r in &v.redundant {
        let _ = writeln!(s, "redundant:           {} {}", r.joint, r.equation);
    }
    for f in &v.failures {
        let _ = writeln!(s, "FAILED:              {f}");
    }
    let _ = writeln!(
        s,
        "{}",
        if v.verified {
            "Model verified successfully"
        } else {
            "Model verification failed"
        }
    );
    s
}

pub(super) fn violation_row(v: &Violation, results: &SimulationResults) -> Vec<String> {
    let (ls, lsym) = (
        results.display.length.from_si(),
        results.display.length.symbol(),
    );
    let joint_scale = |name: &str| {
        results
            .joint(name)
            .and_then(|j| j.freedom)
            .map_or((ls, lsym), |f| super::csv::units(results.display, f))
    };
    match v {
        Violation::JointLimit {
            joint,
            time,
            limit,
            extreme,
            extreme_time,
        } => {
            let (sc, u) = joint_scale(joint);
            vec![
                "joint limit".into(),
                joint.clone(),
                fmt(*time, 4),
                format!(
                    "limit {} {u} crossed; extreme {} {u} at t = {} s",
                    fmt(limit * sc, 1),
                    fmt(extreme * sc, 2),
                    fmt(*extreme_time, 3)
                ),
            ]
        }
        Violation::Floor {
            subject,
            name,
            time,
            depth,
            deepest_time,
            ..
        } => vec![
            format!("floor ({})", format!("{subject:?}").to_lowercase()),
            name.clone(),
            fmt(*time, 4),
            format!(
                "{} {lsym} below the floor at t = {} s",
                fmt(depth * ls, 1),
                fmt(*deepest_time, 3)
            ),
        ],
    }
}

pub(super) fn workspace_section(
    model: &Model,
    options: &StudyOptions,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
) -> Result<Section> {
    use super::workspace_plots::section_figures;
    use pickarm_core::workspace::{
        DexterityOptions, WorkspaceOptions, ZoneShape, compute_coverage, compute_dexterity,
        compute_workspace, load_zone, zone_requirement,
    };
    let (ls, lsym) = (
        model.display_units().length.from_si(),
        model.display_units().length.symbol(),
    );
    let zone = load_zone(model.name(), model.display_units().length).ok();
    let ws = WorkspaceOptions {
        samples: options.workspace_samples,
        seed: options.seed,
        ..WorkspaceOptions::default()
    };
    let map = compute_workspace(model, &ws)?;
    let mut dex_options = DexterityOptions::default();
    if let Some(z) = &zone {
        dex_options.requirement = zone_requirement(model, z);
    }
    let dex = compute_dexterity(model, &map, &dex_options);
    let section = map.section_area();
    let approach = dex.approach_area();
    let a2 = ls * ls;
    let mut blocks = vec![Block::Table {
        header: vec!["quantity".into(), "value".into(), "error bound".into()],
        rows: {
            let mut rows = vec![
                vec![
                    "joint samples".into(),
                    map.samples.to_string(),
                    String::new(),
                ],
                vec![
                    format!("reach from the base origin [{lsym}]"),
                    fmt(map.reach * ls, 1),
                    String::new(),
                ],
                vec![
                    format!("cross-section area through the waist axis [{lsym}^2]"),
                    format!("{:.4e}", section.value * a2),
                    format!("{:.2e}", section.error_bound * a2),
                ],
                vec![
                    format!("part of it reachable with the required approach [{lsym}^2]"),
                    format!("{:.4e}", approach.value * a2),
                    format!("{:.2e}", approach.error_bound * a2),
                ],
            ];
            if let Some(v) = map.volume() {
                let v3 = ls * ls * ls;
                rows.push(vec![
                    format!("reachable volume [{lsym}^3]"),
                    format!("{:.4e}", v.value * v3),
                    format!("{:.2e}", v.error_bound * v3),
                ]);
            }
            rows
        },
    }];
    if let Some(z) = &zone {
        let c = compute_coverage(model, z);
        blocks.push(Block::Paragraph(format!(
            "Required zone (built-in `{}` zone file, assumptions in its comments): {} of {} check points reachable with the required approach inside the joint limits: coverage {:.2} %.",
            model.name(),
            c.covered,
            c.points,
            c.fraction * 100.0
        )));
        if !c.uncovered.is_empty() {
            let rectangle = matches!(z.shape, ZoneShape::Rectangle { .. });
            blocks.push(Block::List(
                c.uncovered
                    .iter()
                    .map(|u| super::workspace_plots::uncovered_text(u, rectangle, ls, lsym))
                    .collect(),
            ));
        }
        summary.push(format!("zone coverage {:.2} %", c.fraction * 100.0));
    }
    let (fig, heat) = section_figures(model, &map.section, &dex, zone.as_ref());
    blocks.push(figure_block(
        &fig,
        &options.out,
        "workspace_section",
        "Reachable cross-section (the paper's Fig. 1, computed) with the required zone".into(),
        (800, 800),
        files,
    )?);
    blocks.push(figure_block(
        &heat,
        &options.out,
        "workspace_manipulability",
        "Yoshikawa manipulability where the required approach is reachable".into(),
        (800, 800),
        files,
    )?);
    summary.push(format!(
        "workspace section area {:.4e} {lsym}^2",
        section.value * a2
    ));
    Ok(Section {
        title: "Workspace".into(),
        blocks,
    })
}

pub(super) fn design_section(
    model: &Model,
    options: &StudyOptions,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
) -> Result<Option<Section>> {
    use super::workspace_plots::ObjectiveFigure;
    use pickarm_core::design::{load_study, optimize_study};
    let Ok(study) = load_study(model.name()) else {
        return Ok(None);
    };
    let report = optimize_study(&study)?;
    let lsym = model.display_units().length.symbol();
    let show = |x: &[f64]| {
        report
            .variables
            .iter()
            .zip(x)
            .map(|(n, v)| format!("{n} = {} {lsym}", fmt(*v, 1)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut rows = vec![
        vec![
            "as built (model file)".into(),
            show(&report.initial.x),
            format!("{:.5e}", report.initial.objective),
            format!("{:.2} %", report.initial.coverage * 100.0),
        ],
        vec![
            "optimum".into(),
            show(&report.optimum.x),
            format!("{:.5e}", report.optimum.objective),
            format!("{:.2} %", report.optimum.coverage * 100.0),
        ],
    ];
    if let Some(r) = &report.rounded {
        rows.push(vec![
            format!(
                "rounded to {} {lsym}",
                fmt(study.rounding_step.unwrap_or(0.0), 0)
            ),
            show(&r.x),
            format!("{:.5e}", r.objective),
            format!("{:.2} %", r.coverage * 100.0),
        ]);
    }
    let mut blocks = vec![
        Block::Paragraph(format!(
            "Study `{}`: objective {}, coverage of the required zone >= {:.0} %, derivative-free search ({} evaluations). \
             The paper reports X = [312, 335] mm for its own (unpublished) zone, rounded to 350/350.",
            study.file,
            study
                .objective
                .terms
                .iter()
                .map(|(t, w)| if *w == 1.0 {
                    t.name().to_string()
                } else {
                    format!("{w}*{}", t.name())
                })
                .collect::<Vec<_>>()
                .join(" + "),
            study.min_coverage * 100.0,
            report.search.evaluations
        )),
        Block::Table {
            header: ["design", "variables", "objective", "coverage"]
                .map(String::from)
                .to_vec(),
            rows,
        },
    ];
    if !report.active.is_empty() {
        blocks.push(Block::Paragraph(format!(
            "Active constraints at the optimum: {}.",
            report.active.join("; ")
        )));
    }
    let o = &report.optimum.x;
    let fig = ObjectiveFigure {
        title: format!("{}: design objective", model.name()),
        map: &report.map,
        optimum: (o[0], o.get(1).copied().unwrap_or(0.5)),
        rounded: report
            .rounded
            .as_ref()
            .map(|r| (r.x[0], r.x.get(1).copied().unwrap_or(0.5))),
        unit: lsym,
    };
    blocks.push(figure_block(
        &fig,
        &options.out,
        "design_objective",
        "Objective over the two main design variables, feasible region and optimum".into(),
        (800, 700),
        files,
    )?);
    summary.push(format!("design optimum: {}", show(&report.optimum.x)));
    Ok(Some(Section {
        title: "Link-length design optimization".into(),
        blocks,
    }))
}

/// What the tool finds wrong in the seed paper, each item with the number computed now.
pub fn paper_differences(
    model: &Model,
    verify: &VerifyReport,
    results: &SimulationResults,
) -> Vec<String> {
    let mut out = Vec::new();
    // Eq. 4, a_y.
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
    out.push(format!(
        "Eq. 4 prints a_y = -S1*C234. At q = (30, 20, -30, 40) deg the computed approach has a_y = {:+.4} = +S1*C234; \
         the printed sign gives {:+.4}, and the printed [n o a] is then no rotation: det = {:.4} instead of 1 (a is not n x o).",
        r[(1, 2)],
        printed.y,
        det_printed
    ));
    // 8 vs 4 IK solutions.
    if let Ok(geo) = ArmGeometry::from_model(model) {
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
        out.push(format!(
            "The paper counts 8 inverse solutions. Over {trials} random configurations the closed form finds at most {max_solutions} \
             (waist front/back x elbow up/down) and recovers the original configuration in {recovered} of {trials}: theta2 is fixed \
             once theta1 and theta3 are."
        ));
    }
    // Drive typos, found by the unit lint.
    let mut typos = Vec::new();
    for (joint, printed) in PRINTED_DRIVES {
        if let Ok(e) = Expr::parse(printed) {
            for w in e.lint(LintMode::Revolute) {
                typos.push(format!("{joint} `{printed}`: {}", w.message));
            }
        }
    }
    out.push(format!(
        "The printed drives (eqs. 7-10) trip {} unit-lint warning(s): {}. The model uses the intended forms.",
        typos.len(),
        typos.join("; ")
    ));
    // Limits broken by the paper's own drives.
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
    out.push(format!(
        "The paper's drives violate its own joint ranges: {}.",
        if limit_breaks.is_empty() {
            "none found".into()
        } else {
            limit_breaks.join("; ")
        }
    ));
    // 30 deg/s.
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
    out.push(format!("\"Rotational speed of each joint 30 deg/s\" contradicts the drives; computed peak joint speeds: {}.", peaks.join(", ")));
    // Verify.
    out.push(format!(
        "The English text reports \"degrees of freedom for model..1\"; model verify computes {} DOF (Gruebler count {}), as the Chinese text says.",
        verify.dof, verify.gruebler
    ));
    // Floor.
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
    if !floor.is_empty() {
        out.push(format!(
            "With the 340 mm pedestal the motion drives the arm below the floor: {}.",
            floor.join("; ")
        ));
    }
    // Marker readings.
    if let Some(m) = results.markers.first() {
        let p = m.position[0] * 1e3;
        out.push(format!(
            "The paper's marker reading at t = 0 (x = -66, y = 113, z = -897 mm) is in an undefined ADAMS frame; in the world frame of this model {} starts at [{:.1}, {:.1}, {:.1}] mm.",
            m.name, p.x, p.y, p.z
        ));
    }
    out
}
