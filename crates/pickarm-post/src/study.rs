//! The one-command study of a model, laid out like the seed paper's results: structure,
//! D-H table, kinematics, workspace and design optimization, verify, simulation curves,
//! violations, animation, glTF, and what the tool found wrong in the paper. Every
//! number in the report is computed here, at run time.
use std::path::{Path, PathBuf};

use crate::error::{PostError, Result};
use nalgebra::Vector3;
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{IkRequest, OrientationGoal, solve_ik};
use pickarm_core::mbd::{
    self, Mechanism, SimulationOptions, SimulationResults, VerifyOptions, VerifyReport,
};
use pickarm_core::model::{JointKind, Model};

use super::animation::{AnimationOptions, render_gif};
use super::gltf::scene_to_glb;
use super::report::{Block, Report};
use super::scene::scene_from_simulation;
use super::sim_plots::simulation_figures;
use super::study_sections::{
    design_section, paper_differences, verify_text, violation_row, workspace_section,
};
use super::{Plot, save_figure, write_atomic};

/// The paper's drives as printed (eqs. 7-10), for the lint comparison.
pub const PRINTED_DRIVES: [(&str, &str); 4] = [
    ("waist", "180 * sin(75d * time - 90d) + 180d"),
    ("shoulder", "-45 * sin(180d * time - 90d) - 45d"),
    ("elbow", "-30d * sin(145d * time - 90d) - 30d"),
    ("wrist", "80d * sin(145d - time - 90d) + 80d"),
];

/// What a study wrote and found.
#[derive(Debug, Clone)]
pub struct StudyOutput {
    /// Every file written.
    pub files: Vec<PathBuf>,
    /// `report.html`.
    pub report_html: PathBuf,
    /// Short summary lines for the terminal.
    pub summary: Vec<String>,
}

/// Options of [`run_study`].
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// Built-in model name or path.
    pub model: String,
    /// The chain of a URDF model (`--tip`, `--base`, `--package-path`).
    pub urdf: pickarm_core::model::UrdfOptions,
    /// Output folder (created; existing files other than the study's are kept).
    pub out: PathBuf,
    /// Animation settings.
    pub animation: AnimationOptions,
    /// Joint-space samples of the workspace map.
    pub workspace_samples: u64,
    /// Seed of every sampled part of the study.
    pub seed: u64,
}

impl Default for StudyOptions {
    fn default() -> Self {
        Self {
            model: "eggplant".into(),
            urdf: Default::default(),
            out: PathBuf::from("pickarm-out"),
            animation: AnimationOptions::default(),
            workspace_samples: 4_000_000,
            seed: pickarm_core::rng::DEFAULT_SEED,
        }
    }
}

pub(super) fn fmt(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Simulates the model's mechanism (as [`mbd::simulate`] with the file's settings).
pub fn simulate_model(
    model: &str,
    urdf: &pickarm_core::model::UrdfOptions,
) -> Result<(Mechanism, SimulationResults)> {
    let (mech, _) = mbd::with_default_drive(mbd::load_mechanism_with(model, urdf)?);
    let results = mbd::simulate(&mech, &SimulationOptions::default())?;
    Ok((mech, results))
}

/// Writes the animation (`animation.gif`) and glTF (`mechanism.glb`) of a run.
pub fn write_animation(
    dir: &Path,
    mech: &Mechanism,
    results: &SimulationResults,
    options: &AnimationOptions,
) -> Result<Vec<PathBuf>> {
    let scene = scene_from_simulation(mech, results);
    let mut gif = Vec::new();
    render_gif(&scene, options, &mut gif)?;
    let gif_path = dir.join("animation.gif");
    write_atomic(&gif_path, &gif)?;
    let glb_path = dir.join("mechanism.glb");
    write_atomic(&glb_path, &scene_to_glb(&scene))?;
    Ok(vec![gif_path, glb_path])
}

/// Saves every simulation figure into `dir/figures`; returns the report blocks
/// (figures inlined) and the files.
pub fn write_simulation_figures(
    dir: &Path,
    results: &SimulationResults,
) -> Result<(Vec<Block>, Vec<PathBuf>)> {
    let fig_dir = dir.join("figures");
    let mut blocks = Vec::new();
    let mut files = Vec::new();
    for f in simulation_figures(results) {
        let written = save_figure(&f.figure, &fig_dir, &f.name, (900, 560))?;
        let svg =
            std::fs::read_to_string(&written[0]).map_err(|e| PostError::io(&written[0], e))?;
        blocks.push(Block::Figure {
            caption: f.caption,
            svg,
            file: format!("figures/{}.svg", f.name),
        });
        files.extend(written);
    }
    Ok((blocks, files))
}

pub(super) fn figure_block(
    plot: &impl Plot,
    dir: &Path,
    name: &str,
    caption: String,
    size: (u32, u32),
    files: &mut Vec<PathBuf>,
) -> Result<Block> {
    let written = save_figure(plot, &dir.join("figures"), name, size)?;
    let svg = std::fs::read_to_string(&written[0]).map_err(|e| PostError::io(&written[0], e))?;
    files.extend(written);
    Ok(Block::Figure {
        caption,
        svg,
        file: format!("figures/{name}.svg"),
    })
}

fn joint_unit(model: &Model, i: usize) -> (f64, &'static str) {
    let u = model.display_units();
    match model.joints()[i].kind() {
        JointKind::Revolute => (u.angle.from_si(), u.angle.symbol()),
        JointKind::Prismatic => (u.length.from_si(), u.length.symbol()),
    }
}

/// Runs the whole study, reporting each stage through `progress` (stage name, stages
/// done, stages in all).
pub fn run_study(options: &StudyOptions, progress: &dyn Fn(&str, u64, u64)) -> Result<StudyOutput> {
    const STAGES: u64 = 8;
    let dir = &options.out;
    std::fs::create_dir_all(dir).map_err(|e| PostError::io(dir, format!("cannot create: {e}")))?;
    let (model, _) = pickarm_core::model::load_model_with(&options.model, &options.urdf)?;
    let (ls, lsym) = (
        model.display_units().length.from_si(),
        model.display_units().length.symbol(),
    );
    let mut files = Vec::new();
    let mut summary = Vec::new();
    let mut report = Report {
        title: format!("pickarm study: {}", model.name()),
        summary: format!(
            "Kinematic design and virtual prototype of the `{}` arm, computed by pickarm {} in one run: \
             structure, D-H model, forward and inverse kinematics, workspace and link-length design, \
             multibody verify and simulation, and the differences from the seed paper.",
            model.name(),
            env!("CARGO_PKG_VERSION")
        ),
        sections: Vec::new(),
    };

    // 1. Structure and D-H parameters.
    progress("kinematics", 0, STAGES);
    let joints = model.joints();
    let Some(table) = model.dh_given().or(model.dh()) else {
        return Err(PostError::Other(format!(
            "model `{}` has no accurate D-H table",
            model.name()
        )));
    };
    let base = table.world_from_base().translation * ls;
    let s = report.section("Structure parameters");
    s.push(Block::Table {
        header: vec!["quantity".into(), "value".into()],
        rows: std::iter::once(vec![
            format!("pedestal (base height)"),
            format!("{} {lsym}", fmt(base.z, 1)),
        ])
        .chain(joints.iter().enumerate().map(|(i, j)| {
            let (sc, u) = joint_unit(&model, i);
            let [lo, hi] = j.limits();
            vec![
                format!("{} range", j.name()),
                format!("{} .. {} {u}", fmt(lo * sc, 1), fmt(hi * sc, 1)),
            ]
        }))
        .chain(
            joints
                .iter()
                .zip(table.rows())
                .filter(|(_, r)| r.a() != 0.0)
                .map(|(j, r)| {
                    vec![
                        format!("{} link length a", j.name()),
                        format!("{} {lsym}", fmt(r.a() * ls, 1)),
                    ]
                }),
        )
        .collect(),
    });
    let s = report.section("Denavit-Hartenberg parameters (Table 1)");
    let asc = model.display_units().angle.from_si();
    s.push(Block::Table {
        header: [
            "i",
            "joint",
            "type",
            "theta offset",
            "alpha",
            "a",
            "d",
            "range",
        ]
        .map(String::from)
        .to_vec(),
        rows: joints
            .iter()
            .zip(table.rows())
            .enumerate()
            .map(|(i, (j, r))| {
                let (sc, u) = joint_unit(&model, i);
                let [lo, hi] = j.limits();
                vec![
                    (i + 1).to_string(),
                    j.name().into(),
                    j.kind().name().into(),
                    fmt(r.theta() * asc, 1),
                    fmt(r.alpha() * asc, 1),
                    fmt(r.a() * ls, 1),
                    fmt(r.d() * ls, 1),
                    format!("{} .. {} {u}", fmt(lo * sc, 1), fmt(hi * sc, 1)),
                ]
            })
            .collect(),
    });
    s.push(Block::Paragraph(format!(
        "{} convention; angles in {}, lengths in {lsym}. Base (world -> frame 0) translation [{}, {}, {}] {lsym}.",
        table.convention().name(),
        model.display_units().angle.symbol(),
        fmt(base.x, 1),
        fmt(base.y, 1),
        fmt(base.z, 1)
    )));

    // 2. Forward kinematics at zero.
    let zero = gripper_pose(&model, &model.zero_configuration());
    let rows = zero.to_rows(ls);
    let s = report.section("Forward kinematics at the zero configuration");
    s.push(Block::Paragraph(format!(
        "world_from_gripper at q = 0 (translation in {lsym}; columns n, o, a, p):"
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
        "gripper at zero: [{}, {}, {}] {lsym}",
        fmt(zero.translation.x * ls, 1),
        fmt(zero.translation.y * ls, 1),
        fmt(zero.translation.z * ls, 1)
    ));

    // 3. Inverse kinematics of sample fruits.
    let s = report.section("Inverse kinematics of sample fruits");
    let reach = model.reach_bound();
    let fruits = [(0.7, 20.0, 0.55), (0.6, -35.0, 0.35), (0.68, 60.0, 0.8)];
    for (r_frac, azimuth, z_frac) in fruits {
        let (r, z) = (r_frac * reach, z_frac * reach);
        let az = f64::to_radians(azimuth);
        let position = Vector3::new(r * az.cos(), r * az.sin(), z);
        let request = IkRequest {
            position,
            orientation: OrientationGoal::Pitch(0.0),
            from: model.zero_configuration(),
            method: Default::default(),
            selection: Default::default(),
            options: Default::default(),
            redundancy: Default::default(),
        };
        s.push(Block::Paragraph(format!(
            "Fruit at [{}, {}, {}] {lsym}, horizontal approach:",
            fmt(position.x * ls, 1),
            fmt(position.y * ls, 1),
            fmt(position.z * ls, 1)
        )));
        match solve_ik(&model, &request) {
            Ok(answer) => s.push(Block::Table {
                header: std::iter::once("solution".to_string())
                    .chain(
                        joints
                            .iter()
                            .enumerate()
                            .map(|(i, j)| format!("{} [{}]", j.name(), joint_unit(&model, i).1)),
                    )
                    .chain(["within limits".to_string(), "chosen".to_string()])
                    .collect(),
                rows: answer
                    .solutions
                    .iter()
                    .enumerate()
                    .map(|(k, c)| {
                        let branch = c.branch.map_or("numeric".to_string(), |b| b.describe());
                        std::iter::once(branch)
                            .chain(
                                c.joints
                                    .iter()
                                    .enumerate()
                                    .map(|(i, v)| fmt(v * joint_unit(&model, i).0, 2)),
                            )
                            .chain([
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
            Err(e) => s.push(Block::Paragraph(format!("No solution: {e}."))),
        }
    }

    // 4. Workspace and design.
    progress("workspace", 1, STAGES);
    let ws_section = workspace_section(&model, options, &mut files, &mut summary)?;
    report.sections.push(ws_section);
    progress("design optimization", 2, STAGES);
    if let Some(sec) = design_section(&model, options, &mut files, &mut summary)? {
        report.sections.push(sec);
    }

    // 5. Verify.
    progress("verify", 3, STAGES);
    let (mech, drive_note) =
        mbd::with_default_drive(mbd::load_mechanism_with(&options.model, &options.urdf)?);
    let verify = mbd::verify(&mech, &VerifyOptions::default());
    let s = report.section("Model verify");
    s.push(Block::Pre(verify_text(&verify)));
    summary.push(format!(
        "verify: {} DOF, Gruebler {}, {}",
        verify.dof,
        verify.gruebler,
        if verify.verified {
            "verified"
        } else {
            "NOT verified"
        }
    ));

    // 6. Simulation (a mechanism with free coordinates cannot run kinematically: the
    // report then says why and skips the simulation parts).
    progress("simulation", 4, STAGES);
    if let Some(note) = drive_note {
        report
            .section("Simulation")
            .push(Block::Paragraph(format!("Note: {note}.")));
    }
    match mbd::simulate(&mech, &SimulationOptions::default()) {
        Ok(results) => simulation_sections(
            &mut report,
            &model,
            &mech,
            &verify,
            &results,
            options,
            &mut files,
            &mut summary,
            progress,
        )?,
        Err(e) => {
            let s = report.section("Simulation");
            s.push(Block::Paragraph(format!("Not run: {e}.")));
            summary.push(format!("simulation not run: {e}"));
        }
    }

    let html_path = dir.join("report.html");
    write_atomic(&html_path, report.to_html().as_bytes())?;
    let md_path = dir.join("report.md");
    write_atomic(&md_path, report.to_markdown().as_bytes())?;
    files.push(md_path);
    files.push(html_path.clone());
    progress("done", STAGES, STAGES);
    Ok(StudyOutput {
        files,
        report_html: html_path,
        summary,
    })
}

#[allow(clippy::too_many_arguments)]
fn simulation_sections(
    report: &mut Report,
    model: &Model,
    mech: &Mechanism,
    verify: &VerifyReport,
    results: &SimulationResults,
    options: &StudyOptions,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
    progress: &dyn Fn(&str, u64, u64),
) -> Result<()> {
    const STAGES: u64 = 8;
    let dir = &options.out;
    let (ls, lsym) = (
        results.display.length.from_si(),
        results.display.length.symbol(),
    );
    let csv_path = dir.join("results.csv");
    write_atomic(&csv_path, mbd_csv(results).as_bytes())?;
    files.push(csv_path);
    progress("figures", 5, STAGES);
    let (figure_blocks, figure_files) = write_simulation_figures(dir, results)?;
    files.extend(figure_files);
    let s = report.section("Simulation: curves and readings");
    s.push(Block::Paragraph(format!(
        "Kinematic run from 0 to {} s in {} steps (positions by Newton-Raphson, velocities and accelerations by linear solves with the drives' exact derivatives, torques by inverse dynamics).",
        fmt(*results.times.last().unwrap_or(&0.0), 2),
        results.steps()
    )));
    for m in &results.markers {
        let k_end = results.times.len() - 1;
        let row = |k: usize, label: &str| {
            let p = m.position[k] * ls;
            let v = m.velocity[k] * ls;
            vec![
                label.to_string(),
                fmt(results.times[k], 3),
                fmt(p.x, 2),
                fmt(p.y, 2),
                fmt(p.z, 2),
                fmt(v.x, 2),
                fmt(v.y, 2),
                fmt(v.z, 2),
            ]
        };
        s.push(Block::Paragraph(format!(
            "Marker {} on {} (the paper's post-processor readings):",
            m.name, m.part
        )));
        s.push(Block::Table {
            header: [
                "reading",
                "t [s]",
                &format!("x [{lsym}]"),
                &format!("y [{lsym}]"),
                &format!("z [{lsym}]"),
                &format!("vx [{lsym}/s]"),
                &format!("vy [{lsym}/s]"),
                &format!("vz [{lsym}/s]"),
            ]
            .map(String::from)
            .to_vec(),
            rows: vec![row(0, "start"), row(k_end, "end")],
        });
        let p0 = m.position[0] * ls;
        let p1 = m.position[k_end] * ls;
        summary.push(format!(
            "{}: start [{}, {}, {}] {lsym}, end [{}, {}, {}] {lsym}",
            m.name,
            fmt(p0.x, 1),
            fmt(p0.y, 1),
            fmt(p0.z, 1),
            fmt(p1.x, 1),
            fmt(p1.y, 1),
            fmt(p1.z, 1)
        ));
    }
    s.extend(figure_blocks);
    let s = report.section("Joint-limit and floor violations");
    if results.violations.is_empty() {
        s.push(Block::Paragraph(
            "None: every joint stays in its range and nothing goes below the floor.".into(),
        ));
    } else {
        s.push(Block::Table {
            header: ["kind", "joint / part / marker", "first time [s]", "detail"]
                .map(String::from)
                .to_vec(),
            rows: results
                .violations
                .iter()
                .map(|v| violation_row(v, results))
                .collect(),
        });
    }
    summary.push(format!(
        "{} violation(s) of joint limits or floor clearance",
        results.violations.len()
    ));

    progress("animation", 6, STAGES);
    files.extend(write_animation(dir, mech, results, &options.animation)?);
    let s = report.section("Animation");
    s.push(Block::Paragraph(
        "animation.gif: the arm through the whole run (perspective, floor grid, joint centres, fading trace of the first output marker). \
         mechanism.glb: glTF 2.0 with one translation and one rotation channel per moving part (Blender, three.js, desktop viewers)."
            .into(),
    ));

    progress("report", 7, STAGES);
    if model.name() == "eggplant" {
        let diffs = paper_differences(model, verify, results);
        let s = report.section("Differences from the paper");
        s.push(Block::List(diffs));
    }
    Ok(())
}

/// The CSV the `simulate` command writes.
fn mbd_csv(results: &SimulationResults) -> String {
    super::csv::results_csv(results)
}
