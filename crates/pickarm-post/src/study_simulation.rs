//! The simulation part of the study report: the results table, curves and readings,
//! violations, the animation and glTF, and the interactive 3-D view.
use std::path::PathBuf;

use std::path::Path;

use pickarm_core::mbd::{
    self, LoadedMechanism, MarkerSeries, Mechanism, SimulationResults, VerifyReport,
};
use pickarm_core::model::Model;

use crate::animation::{AnimationOptions, render_gif};
use crate::error::{PostError, Result};
use crate::gltf::scene_to_glb;
use crate::report::{Block, Report};
use crate::scene::{Scene, scene_from_simulation};
use crate::sim_plots::{SimFigureOptions, simulation_figures};
use crate::study_blocks::{fmt, len, point};
use crate::study_mass::AddedMasses;
use crate::study_options::StudyOptions;
use crate::study_sections::{paper_differences, violation_row};
use crate::viewer::{
    FruitOutcome, FruitView, PickingView, ViewerInputs, WorkspaceView, base64, scene_script_text,
    viewer_scene,
};
use crate::{save_figure, write_atomic};

/// Simulates the model's mechanism as `pickarm simulate` does with the file's settings
/// ([`mbd::simulate_loaded`]): the mechanism that ran, and its results.
pub fn simulate_model(
    model: &str,
    urdf: &pickarm_core::model::UrdfOptions,
) -> Result<(Mechanism, SimulationResults)> {
    let loaded = LoadedMechanism::load(model, urdf)?;
    let run = mbd::simulate_loaded(loaded, mbd::SimulationOptions::default())?;
    Ok((run.mechanism, run.results))
}

/// Writes the animation (`animation.gif`) and glTF (`mechanism.glb`) of a run.
pub fn write_animation(
    dir: &Path,
    mech: &Mechanism,
    results: &SimulationResults,
    options: &AnimationOptions,
) -> Result<Vec<PathBuf>> {
    Ok(write_animation_files(dir, mech, results, options)?.files)
}

/// What [`write_animation_files`] wrote, with the bytes for the report.
pub struct AnimationFiles {
    /// `animation.gif` and `mechanism.glb`.
    pub files: Vec<PathBuf>,
    /// The animated scene.
    pub scene: Scene,
    /// The GIF's bytes.
    pub gif: Vec<u8>,
    /// The glTF's bytes (Y-up).
    pub glb: Vec<u8>,
}

/// [`write_animation`], returning the scene and the bytes written.
pub fn write_animation_files(
    dir: &Path,
    mech: &Mechanism,
    results: &SimulationResults,
    options: &AnimationOptions,
) -> Result<AnimationFiles> {
    let scene = scene_from_simulation(mech, results);
    let mut gif = Vec::new();
    render_gif(&scene, options, &mut gif)?;
    let gif_path = dir.join("animation.gif");
    write_atomic(&gif_path, &gif)?;
    let glb = scene_to_glb(&scene);
    let glb_path = dir.join("mechanism.glb");
    write_atomic(&glb_path, &glb)?;
    Ok(AnimationFiles {
        files: vec![gif_path, glb_path],
        scene,
        gif,
        glb,
    })
}

/// Saves every simulation figure into `dir/figures`; returns the report blocks
/// (figures inlined) and the files.
pub fn write_simulation_figures(
    dir: &Path,
    results: &SimulationResults,
) -> Result<(Vec<Block>, Vec<PathBuf>)> {
    write_simulation_figures_with(dir, results, &SimFigureOptions::default())
}

/// [`write_simulation_figures`] with figure options (the torque caveat).
pub fn write_simulation_figures_with(
    dir: &Path,
    results: &SimulationResults,
    options: &SimFigureOptions,
) -> Result<(Vec<Block>, Vec<PathBuf>)> {
    let fig_dir = dir.join("figures");
    let mut blocks = Vec::new();
    let mut files = Vec::new();
    for f in simulation_figures(results, options) {
        let written = save_figure(&f.figure, &fig_dir, &f.name, f.figure.size(900))?;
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

/// The caveat on torque figures: made-up masses, added masses.
pub(crate) fn torque_note(default_masses: bool, added: Option<&AddedMasses>) -> Option<String> {
    let mut notes = Vec::new();
    if default_masses {
        notes.push(
            "Estimates: some masses are made-up defaults (aluminium cylinders), see Mass properties"
                .to_string(),
        );
    }
    if let Some(a) = added {
        notes.push(format!(
            "with {} on {}",
            a.rows
                .iter()
                .map(|(w, m, _)| format!("{w} {} kg", fmt(*m, 3)))
                .collect::<Vec<_>>()
                .join(" and "),
            a.part
        ));
    }
    (!notes.is_empty()).then(|| notes.join("; "))
}

/// What the simulation sections need from the rest of the study.
pub(crate) struct SimulationContext<'a> {
    pub(crate) model: &'a Model,
    pub(crate) verify: &'a VerifyReport,
    pub(crate) paper: bool,
    pub(crate) default_masses: bool,
    pub(crate) torque_note: Option<String>,
    pub(crate) workspace: Option<&'a pickarm_core::workspace::WorkspaceMap>,
    pub(crate) zone_points: &'a [(nalgebra::Vector3<f64>, bool)],
    /// The scenario's fruit colour, when a scenario runs.
    pub(crate) fruit_color: Option<[u8; 3]>,
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn simulation_sections(
    report: &mut Report,
    context: &SimulationContext,
    mech: &Mechanism,
    results: &SimulationResults,
    options: &StudyOptions,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
    progress: &dyn Fn(&str, u64, u64),
) -> Result<()> {
    const STAGES: u64 = 9;
    let dir = &options.out;
    let csv_path = dir.join("results.csv");
    write_atomic(&csv_path, mbd_csv(results).as_bytes())?;
    files.push(csv_path);
    progress("figures", 5, STAGES);
    let figure_options = SimFigureOptions {
        torque_note: context.torque_note.clone(),
    };
    let (figure_blocks, figure_files) =
        write_simulation_figures_with(dir, results, &figure_options)?;
    files.extend(figure_files);
    let s = report.section("Simulation: curves and readings");
    s.push(Block::Paragraph(format!(
        "Kinematic run from 0 to {} s in {} steps (positions by Newton-Raphson, velocities and accelerations by linear solves with the drives' exact derivatives, torques by inverse dynamics).",
        fmt(*results.times.last().unwrap_or(&0.0), 2),
        results.steps()
    )));
    if context.default_masses {
        s.push(Block::Paragraph(
            "Torques and reactions are estimates: some masses are made-up defaults (see Mass properties)."
                .into(),
        ));
    }
    for m in &results.markers {
        s.extend(marker_readings(context, m, results, summary));
    }
    s.extend(figure_blocks);
    violations_section(report, results, summary);

    progress("animation", 6, STAGES);
    let animation = write_animation_files(dir, mech, results, &options.animation)?;
    files.extend(animation.files.iter().cloned());
    animation_section(report, context, mech, results, options, &animation);

    progress("report", 7, STAGES);
    if context.paper {
        let diffs = paper_differences(context.model, context.verify, results);
        let s = report.section("Differences from the paper");
        s.push(Block::List(diffs));
    }
    Ok(())
}

/// An output marker's position and velocity at the start and the end of the run, as a
/// paragraph and a table, and its line of the terminal summary.
fn marker_readings(
    context: &SimulationContext,
    m: &MarkerSeries,
    results: &SimulationResults,
    summary: &mut Vec<String>,
) -> Vec<Block> {
    let lsym = results.display.length.symbol();
    let mut s = Vec::new();
    let k_end = results.times.len() - 1;
    let u = results.display;
    let row = |k: usize, label: &str| {
        let (p, v) = (m.position[k], m.velocity[k]);
        vec![
            label.to_string(),
            fmt(results.times[k], 3),
            len(u, p.x),
            len(u, p.y),
            len(u, p.z),
            len(u, v.x),
            len(u, v.y),
            len(u, v.z),
        ]
    };
    s.push(Block::Paragraph(format!(
        "Marker {} on {}{}:",
        m.name,
        m.part,
        if context.paper {
            " (the paper's post-processor readings)"
        } else {
            ""
        }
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
    summary.push(format!(
        "{}: start {} {lsym}, end {} {lsym}",
        m.name,
        point(u, &m.position[0]),
        point(u, &m.position[k_end])
    ));
    s
}

/// Joint-limit and floor violations: a table, or the sentence that there are none.
fn violations_section(report: &mut Report, results: &SimulationResults, summary: &mut Vec<String>) {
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
}

/// The animation and the interactive 3-D view of the run, with the zone's fruit.
fn animation_section(
    report: &mut Report,
    context: &SimulationContext,
    mech: &Mechanism,
    results: &SimulationResults,
    options: &StudyOptions,
    animation: &AnimationFiles,
) {
    let s = report.section("Animation and 3-D view");
    let workspace = context.workspace.map(|w| WorkspaceView {
        frame: &w.frame,
        section: &w.section,
    });
    let zone_fruit = zone_fruit_view(context);
    let scene = viewer_scene(
        mech,
        results,
        &animation.scene,
        &animation.glb,
        &ViewerInputs {
            workspace,
            picking: zone_fruit.as_ref(),
        },
    );
    s.push(Block::Paragraph(
        "Interactive view of the run (mechanism.glb, glTF 2.0, Y-up): drag to orbit, right-drag or two fingers \
         to pan, scroll or pinch to zoom. The timeline plays, pauses and scrubs the simulation; the joint \
         sliders pose the arm by forward kinematics; the marker trace and the workspace section (translucent; \
         \"Revolve\" sweeps it about the waist axis) can be shown or hidden."
            .into(),
    ));
    if zone_fruit.is_some() {
        s.push(Block::Paragraph(
            "The required zone's fruit are shown as spheres (the viewer's \"Zone points\" layer; the picking run \
             itself is in the section \"Picking task\" and picking/pick.glb): in the fruit colour where the arm reaches them \
             with the required approach, dark grey where it does not (as in the section figure: a disc where reached, a \
             cross where not); hover or tap one for its position."
                .into(),
        ));
    }
    s.push(Block::Viewer {
        scene: scene_script_text(&scene),
        note: "Interactive 3-D view: open report.html in a browser (it needs WebGL 2), or load mechanism.glb in \
               any glTF viewer."
            .into(),
    });
    s.push(Block::Image {
        caption: format!(
            "animation.gif: the arm through the whole run ({} s; perspective, floor grid, joint centres, fading trace of the first output marker)",
            fmt(*results.times.last().unwrap_or(&0.0), 2)
        ),
        mime: "image/gif".into(),
        base64: base64(&animation.gif),
        file: "animation.gif".into(),
        size: (
            options.animation.width as u32,
            options.animation.height as u32,
        ),
    });
    s.push(Block::Paragraph(
        "mechanism.glb: glTF 2.0 (Y-up, metres) with one node per part and one translation and one rotation \
         channel per moving part, for Blender, three.js and desktop viewers."
            .into(),
    ));
}

/// The viewer plays the simulation; the zone's listed fruit are shown with it (in the
/// fruit colour: reached with the required approach; dark grey: not reached). The
/// picking run has its own section, GIF and glTF (picking/pick.glb).
fn zone_fruit_view(context: &SimulationContext) -> Option<PickingView> {
    (!context.zone_points.is_empty()).then(|| PickingView {
        fruits: context
            .zone_points
            .iter()
            .enumerate()
            .map(|(k, (p, reached))| FruitView {
                id: format!("zone point {}", k + 1),
                position: *p,
                radius: 0.035,
                picked_at: None,
                outcome: if *reached {
                    FruitOutcome::Reachable
                } else {
                    FruitOutcome::Unreachable
                },
            })
            .collect(),
        fruit_color: context.fruit_color,
        ..PickingView::default()
    })
}

/// The CSV the `simulate` command writes.
fn mbd_csv(results: &SimulationResults) -> String {
    super::csv::results_csv(results)
}
