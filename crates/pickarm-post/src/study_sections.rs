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
use pickarm_core::study::{IkSample, StudyDesign, StudyWorkspace, full_pose_targets};

use super::report::{Block, Section};
use super::study_blocks::{ang, figure_block, fmt, joint_number, point};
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
    let value = |v: f64, sc: f64| {
        let decimals = if sc > 100.0 && sc < 1000.0 {
            2 // deg
        } else if sc >= 1000.0 {
            1 // mm
        } else {
            4 // m, rad
        };
        fmt(v * sc, decimals)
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
                    value(*limit, sc),
                    value(*extreme, sc),
                    fmt(*extreme_time, 3)
                ),
            ]
        }
        Violation::Speed {
            joint,
            time,
            limit,
            peak,
            peak_time,
        } => {
            let (sc, u) = joint_scale(joint);
            vec![
                "joint speed".into(),
                joint.clone(),
                fmt(*time, 4),
                format!(
                    "max_velocity {} {u}/s exceeded; peak {} {u}/s at t = {} s",
                    value(*limit, sc),
                    value(*peak, sc),
                    fmt(*peak_time, 3)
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
            format!("floor ({})", subject.name()),
            name.clone(),
            fmt(*time, 4),
            format!(
                "{} {lsym} below the floor at t = {} s",
                results.display.length.number(*depth),
                fmt(*deepest_time, 3)
            ),
        ],
    }
}

/// The workspace section of a study and the map it computed (for the 3-D view).
pub(super) struct WorkspaceOutput {
    pub(super) section: Section,
    pub(super) map: Option<pickarm_core::workspace::WorkspaceMap>,
    /// Listed zone points (world, m) and whether the arm reaches them.
    pub(super) zone_points: Vec<(Vector3<f64>, bool)>,
}

pub(super) fn workspace_section(
    model: &Model,
    options: &StudyOptions,
    workspace: &StudyWorkspace,
    paper: bool,
    fruit_color: Option<[u8; 3]>,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
) -> Result<WorkspaceOutput> {
    use super::workspace_plots::section_figures;
    use pickarm_core::workspace::ZoneShape;
    let (ls, lsym) = (
        model.display_units().length.from_si(),
        model.display_units().length.symbol(),
    );
    let request = &workspace.request;
    let source = &workspace.zone_source;
    let approach_name = request.dexterity_requirement(model).to_string();
    let pickarm_core::workspace::WorkspaceAnalysis {
        map,
        dexterity: dex,
        coverage,
    } = &workspace.analysis;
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
                    model.display_units().length.number(map.reach),
                    String::new(),
                ],
                vec![
                    format!("cross-section area of the section plane [{lsym}²]"),
                    format!("{:.4e}", section.value * a2),
                    format!("{:.2e}", section.error_bound * a2),
                ],
                vec![
                    format!(
                        "part of it reachable with the required approach ({approach_name}) [{lsym}²]"
                    ),
                    format!("{:.4e}", approach.value * a2),
                    format!("{:.2e}", approach.error_bound * a2),
                ],
            ];
            if let Some(v) = map.volume() {
                let v3 = ls * ls * ls;
                rows.push(vec![
                    format!("reachable volume [{lsym}³]"),
                    format!("{:.4e}", v.value * v3),
                    format!("{:.2e}", v.error_bound * v3),
                ]);
            }
            rows
        },
    }];
    let mut missed = Vec::new();
    let mut zone_points = Vec::new();
    match (&request.zone, coverage, source) {
        (Some(z), Some(c), Some(source)) => {
            if let ZoneShape::Points(points) = &z.shape {
                missed = c.failures.iter().map(|(p, _)| p.position).collect();
                zone_points = points
                    .iter()
                    .map(|p| (p.position, !missed.contains(&p.position)))
                    .collect();
            }
            blocks.push(Block::Paragraph(format!(
                "Required zone ({source}): {} of {} check points reachable with the required approach inside the joint limits: coverage {:.2} %.",
                c.covered,
                c.points,
                c.fraction * 100.0
            )));
            if !c.uncovered.is_empty() {
                let rectangle = matches!(z.shape, ZoneShape::Rectangle { .. });
                blocks.push(Block::List(crate::text::uncovered_lines(
                    c, rectangle, ls, lsym,
                )));
            }
            summary.push(format!("zone coverage {:.2} %", c.fraction * 100.0));
        }
        _ => blocks.push(Block::Paragraph(
            "No required zone given, so zone coverage is left out and no approach is required (the \
             dexterity map is the reach with any approach). \
             Add `--zone FILE` (a zone file: a section rectangle, a world box or a CSV of fruit positions, \
             with the required approach; see `crates/pickarm-core/models/eggplant_zone.toml`) to check \
             coverage and draw the zone."
                .into(),
        )),
    }
    let (mut fig, mut heat) =
        section_figures(model, &map.section, dex, request.zone.as_ref(), fruit_color);
    let frame = pickarm_core::workspace::SectionFrame::of_model(model);
    fig.zone.set_missed(&frame, &missed);
    heat.zone.set_missed(&frame, &missed);
    blocks.push(figure_block(
        &fig,
        &options.out,
        "workspace_section",
        if paper {
            "Reachable cross-section (the paper's Fig. 1, computed) with the required zone".into()
        } else if request.zone.is_some() {
            "Reachable cross-section with the required zone".into()
        } else {
            "Reachable cross-section".into()
        },
        fig.size_for_width(800),
        files,
    )?);
    blocks.push(figure_block(
        &heat,
        &options.out,
        "workspace_manipulability",
        format!(
            "Yoshikawa manipulability (position rows of the Jacobian) where the required approach ({approach_name}) is reachable"
        ),
        heat.size_for_width(800),
        files,
    )?);
    summary.push(format!(
        "workspace section area {:.4e} {lsym}²",
        section.value * a2
    ));
    Ok(WorkspaceOutput {
        section: Section {
            title: "Workspace".into(),
            blocks,
        },
        map: Some(map.clone()),
        zone_points,
    })
}

pub(super) fn design_section(
    model: &Model,
    options: &StudyOptions,
    paper: bool,
    design: Option<&StudyDesign>,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
) -> Result<Section> {
    use super::workspace_plots::ObjectiveFigure;
    let title = "Link-length design optimization".to_string();
    let StudyDesign { study, report } = match design {
        Some(design) => design,
        None => {
            return Ok(Section {
                title,
                blocks: vec![Block::Paragraph(
                    "No design study given, so the link-length design is left out. Add `--study FILE` (a study \
                     file: the model, the required zone, the design variables with bounds, the objective and the \
                     rounding step; see `crates/pickarm-core/models/eggplant_study.toml`) to optimise the link \
                     lengths against the zone."
                        .into(),
                )],
            });
        }
    };
    let lunit = study.base.display_units().length;
    let (lsym, ld) = (lunit.symbol(), lunit.decimals());
    let show = |x: &[f64]| crate::text::design_values(study, x);
    let objective_text = |v: f64| crate::text::objective_value(study, v);
    let mut rows = vec![
        vec![
            "as built (model file)".into(),
            show(&report.initial.x),
            objective_text(report.initial.objective),
            format!("{:.2} %", report.initial.coverage * 100.0),
        ],
        vec![
            "optimum".into(),
            show(&report.optimum.x),
            objective_text(report.optimum.objective),
            format!("{:.2} %", report.optimum.coverage * 100.0),
        ],
    ];
    if let Some(r) = &report.rounded {
        rows.push(vec![
            format!(
                "rounded to {} {lsym}",
                pickarm_core::model::fixed_trimmed(study.rounding_step.unwrap_or(0.0), ld)
            ),
            show(&r.x),
            objective_text(r.objective),
            format!("{:.2} %", r.coverage * 100.0),
        ]);
    }
    let objective = study
        .objective
        .terms
        .iter()
        .map(|(t, w)| {
            if *w == 1.0 {
                t.name().to_string()
            } else {
                format!("{w}*{}", t.name())
            }
        })
        .collect::<Vec<_>>()
        .join(" + ");
    let other_model = if study.base.name() != model.name() {
        format!(" (its model is `{}`, not the report's)", study.base.name())
    } else {
        String::new()
    };
    let mut blocks = vec![
        Block::Paragraph(format!(
            "Study `{}`{other_model}: objective {objective}, coverage of the required zone >= {:.0} %, derivative-free search ({} evaluations).{}",
            study.file,
            study.min_coverage * 100.0,
            report.search.evaluations,
            if paper {
                " The paper reports X = [312, 335] mm for its own (unpublished) zone, rounded to 350/350."
            } else {
                ""
            }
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
    let fig = ObjectiveFigure::for_study(
        study,
        report,
        format!("{}: design objective", study.base.name()),
    );
    blocks.push(figure_block(
        &fig,
        &options.out,
        "design_objective",
        "Objective over the two main design variables, feasible region and optimum".into(),
        fig.size_for_width(800),
        files,
    )?);
    summary.push(format!("design optimum: {}", show(&report.optimum.x)));
    Ok(Section { title, blocks })
}

/// Inverse kinematics of sample targets: gripper poses of seeded random configurations
/// inside the joint limits (so every target is reachable by construction), above the
/// floor; every solution with its branch and whether it is within the limits.
pub(super) fn ik_section(model: &Model, options: &StudyOptions, samples: &[IkSample]) -> Section {
    let units = model.display_units();
    let lsym = units.length.symbol();
    let joints = model.joints();
    let joint_unit = |i: usize| match joints[i].kind() {
        pickarm_core::model::JointKind::Revolute => units.angle.symbol(),
        pickarm_core::model::JointKind::Prismatic => lsym,
    };
    let joint_value = |i: usize, v: f64| joint_number(units, joints[i].kind(), v);
    let full_pose = full_pose_targets(model);
    let mut blocks = vec![Block::Paragraph(format!(
        "{} sample targets from the arm's own workspace: the gripper {} of random configurations inside \
         the joint limits (seed {}), above the floor. Each is solved back by inverse kinematics; every \
         distinct configuration is listed once, with whether it respects the joint ranges.",
        options.ik_samples,
        if full_pose {
            "pose (position and orientation)"
        } else {
            "position and approach direction"
        },
        options.seed
    ))];
    for (k, sample) in samples.iter().enumerate() {
        let (found, pose, q) = (k + 1, &sample.pose, &sample.q);
        let approach = pose.rotation.column(2).into_owned();
        let rpy = pickarm_core::spatial::rpy_from_rotation(&pose.rotation);
        blocks.push(Block::Paragraph(format!(
            "Target {found} at {} {lsym}, {} (from q = [{}]):",
            point(units, &pose.translation),
            if full_pose {
                format!(
                    "roll-pitch-yaw [{}, {}, {}] {}",
                    ang(units, rpy[0]),
                    ang(units, rpy[1]),
                    ang(units, rpy[2]),
                    units.angle.symbol()
                )
            } else {
                format!(
                    "approach [{}, {}, {}]",
                    fmt(approach.x, 4),
                    fmt(approach.y, 4),
                    fmt(approach.z, 4)
                )
            },
            q.iter()
                .enumerate()
                .map(|(i, v)| format!("{} {}", joint_value(i, *v), joint_unit(i)))
                .collect::<Vec<_>>()
                .join(", ")
        )));
        match &sample.answer {
            Ok(answer) => blocks.push(Block::Table {
                header: std::iter::once("solution".to_string())
                    .chain(
                        joints
                            .iter()
                            .enumerate()
                            .map(|(i, j)| format!("{} [{}]", j.name(), joint_unit(i))),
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
                    .map(|(k, c)| {
                        let branch = c.branch.map_or("numeric".to_string(), |b| b.describe());
                        std::iter::once(branch)
                            .chain(c.joints.iter().enumerate().map(|(i, v)| joint_value(i, *v)))
                            .chain([
                                error_cell(c.position_error, units.length),
                                if c.within_limits {
                                    "yes".to_string()
                                } else {
                                    format!(
                                        "no ({} outside)",
                                        c.violations
                                            .iter()
                                            .map(|v| joints[v.joint].name())
                                            .collect::<Vec<_>>()
                                            .join(", ")
                                    )
                                },
                                if answer.chosen == Some(k) {
                                    "chosen (nearest, big joints weigh more)".into()
                                } else {
                                    String::new()
                                },
                            ])
                            .collect()
                    })
                    .collect(),
            }),
            Err(e) => blocks.push(Block::Paragraph(format!(
                "No solution: {}.",
                pickarm_core::kinematics::describe_ik_error(model, e)
            ))),
        }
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
