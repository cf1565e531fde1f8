//! The sections of a study report that stand on their own: workspace, design and
//! violation rows (inverse kinematics in `study_ik`, the paper in `study_paper`).
use std::path::PathBuf;

use crate::error::Result;
use nalgebra::Vector3;
use pickarm_core::design::{OptimizationReport, Study};
use pickarm_core::mbd::{SimulationResults, Violation};
use pickarm_core::model::Model;
use pickarm_core::study::{StudyDesign, StudyWorkspace};
use pickarm_core::workspace::WorkspaceAnalysis;

use super::report::{Block, Section};
use super::study_blocks::figure_block;
pub(super) use super::study_ik::ik_section;
use super::study_options::StudyOptions;
pub use super::study_paper::{PRINTED_DRIVES, paper_differences};

/// A row of the report's violation table: [`SimulationResults::violation_row`], the
/// renderer `simulate` prints its lines with.
pub(super) fn violation_row(v: &Violation, results: &SimulationResults) -> Vec<String> {
    results.violation_row(v)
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
    let (ls, lsym) = (
        model.display_units().length.from_si(),
        model.display_units().length.symbol(),
    );
    let map = &workspace.analysis.map;
    let mut blocks = vec![workspace_table(model, workspace)];
    let zone = zone_blocks(model, workspace, summary);
    blocks.extend(zone.blocks);
    let figures = WorkspaceFigures {
        paper,
        fruit_color,
        missed: &zone.missed,
    };
    blocks.extend(figures.blocks(model, options, workspace, files)?);
    summary.push(format!(
        "workspace section area {:.4e} {lsym}²",
        map.section_area().value * ls * ls
    ));
    Ok(WorkspaceOutput {
        section: Section {
            title: "Workspace".into(),
            blocks,
        },
        map: Some(map.clone()),
        zone_points: zone.zone_points,
    })
}

/// The workspace's numbers: samples, reach, section and approach areas, volume, each
/// area and volume with its error bound.
fn workspace_table(model: &Model, workspace: &StudyWorkspace) -> Block {
    let (ls, lsym) = (
        model.display_units().length.from_si(),
        model.display_units().length.symbol(),
    );
    let approach_name = workspace.request.dexterity_requirement(model).to_string();
    let WorkspaceAnalysis { map, dexterity, .. } = &workspace.analysis;
    let section = map.section_area();
    let approach = dexterity.approach_area();
    let a2 = ls * ls;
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
            format!("part of it reachable with the required approach ({approach_name}) [{lsym}²]"),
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
    Block::Table {
        header: vec!["quantity".into(), "value".into(), "error bound".into()],
        rows,
    }
}

/// The required zone's part of the workspace section: its blocks, the listed points the
/// arm misses (world, m) and every listed point with whether it is reached.
struct ZoneBlocks {
    blocks: Vec<Block>,
    missed: Vec<Vector3<f64>>,
    zone_points: Vec<(Vector3<f64>, bool)>,
}

/// The zone's coverage sentence and uncovered parts, or how to give a zone.
fn zone_blocks(model: &Model, workspace: &StudyWorkspace, summary: &mut Vec<String>) -> ZoneBlocks {
    use pickarm_core::workspace::ZoneShape;
    let mut zone = ZoneBlocks {
        blocks: Vec::new(),
        missed: Vec::new(),
        zone_points: Vec::new(),
    };
    let coverage = &workspace.analysis.coverage;
    match (&workspace.request.zone, coverage, &workspace.zone_source) {
        (Some(z), Some(c), Some(source)) => {
            if let ZoneShape::Points(points) = &z.shape {
                zone.missed = c.failures.iter().map(|(p, _)| p.position).collect();
                zone.zone_points = points
                    .iter()
                    .map(|p| (p.position, !zone.missed.contains(&p.position)))
                    .collect();
            }
            zone.blocks.push(Block::Paragraph(format!(
                "Required zone ({source}): {} of {} check points reachable with the required approach inside the joint limits: coverage {:.2} %.",
                c.covered,
                c.points,
                c.fraction * 100.0
            )));
            if !c.uncovered.is_empty() {
                let rectangle = matches!(z.shape, ZoneShape::Rectangle { .. });
                zone.blocks.push(Block::List(pickarm_core::workspace::uncovered_lines(
                    c,
                    rectangle,
                    model.display_units().length,
                )));
            }
            summary.push(format!("zone coverage {:.2} %", c.fraction * 100.0));
        }
        _ => zone.blocks.push(Block::Paragraph(
            "No required zone given, so zone coverage is left out and no approach is required (the \
             dexterity map is the reach with any approach). \
             Add `--zone FILE` (a zone file: a section rectangle, a world box or a CSV of fruit positions, \
             with the required approach; see `crates/pickarm-core/models/eggplant_zone.toml`) to check \
             coverage and draw the zone."
                .into(),
        )),
    }
    zone
}

/// How the workspace figures are drawn: the paper's caption or not, the fruit colour,
/// and the zone points to mark as missed.
struct WorkspaceFigures<'a> {
    paper: bool,
    fruit_color: Option<[u8; 3]>,
    missed: &'a [Vector3<f64>],
}

impl WorkspaceFigures<'_> {
    /// The reachable cross-section and the manipulability heat map, saved to `figures/`.
    fn blocks(
        &self,
        model: &Model,
        options: &StudyOptions,
        workspace: &StudyWorkspace,
        files: &mut Vec<PathBuf>,
    ) -> Result<Vec<Block>> {
        use super::workspace_plots::section_figures;
        let request = &workspace.request;
        let approach_name = request.dexterity_requirement(model).to_string();
        let WorkspaceAnalysis { map, dexterity, .. } = &workspace.analysis;
        let (mut fig, mut heat) = section_figures(
            model,
            &map.section,
            dexterity,
            request.zone.as_ref(),
            self.fruit_color,
        );
        let frame = pickarm_core::workspace::SectionFrame::of_model(model);
        fig.zone.set_missed(&frame, self.missed);
        heat.zone.set_missed(&frame, self.missed);
        let section = figure_block(
            &fig,
            &options.out,
            "workspace_section",
            if self.paper {
                "Reachable cross-section (the paper's Fig. 1, computed) with the required zone"
                    .into()
            } else if request.zone.is_some() {
                "Reachable cross-section with the required zone".into()
            } else {
                "Reachable cross-section".into()
            },
            fig.size_for_width(800),
            files,
        )?;
        let manipulability = figure_block(
            &heat,
            &options.out,
            "workspace_manipulability",
            format!(
                "Yoshikawa manipulability (position rows of the Jacobian) where the required approach ({approach_name}) is reachable"
            ),
            heat.size_for_width(800),
            files,
        )?;
        Ok(vec![section, manipulability])
    }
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
    let Some(StudyDesign { study, report }) = design else {
        return Ok(Section {
            title,
            blocks: vec![no_design_paragraph()],
        });
    };
    let mut blocks = vec![
        design_paragraph(model, study, report, paper),
        Block::Table {
            header: ["design", "variables", "objective", "coverage"]
                .map(String::from)
                .to_vec(),
            rows: design_rows(study, report),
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
    summary.push(format!(
        "design optimum: {}",
        pickarm_core::design::design_values(study, &report.optimum.x)
    ));
    Ok(Section { title, blocks })
}

/// How to add a design study, for a report without one.
fn no_design_paragraph() -> Block {
    Block::Paragraph(
        "No design study given, so the link-length design is left out. Add `--study FILE` (a study \
         file: the model, the required zone, the design variables with bounds, the objective and the \
         rounding step; see `crates/pickarm-core/models/eggplant_study.toml`) to optimise the link \
         lengths against the zone."
            .into(),
    )
}

/// The study's file, objective, coverage bound and search effort (and the paper's own
/// optimum for the paper's arm).
fn design_paragraph(
    model: &Model,
    study: &Study,
    report: &OptimizationReport,
    paper: bool,
) -> Block {
    let other_model = if study.base.name() != model.name() {
        format!(" (its model is `{}`, not the report's)", study.base.name())
    } else {
        String::new()
    };
    Block::Paragraph(format!(
        "Study `{}`{other_model}: objective {}, coverage of the required zone >= {:.0} %, derivative-free search ({} evaluations).{}",
        study.file,
        study.objective.formula(),
        study.min_coverage * 100.0,
        report.search.evaluations,
        if paper {
            " The paper reports X = [312, 335] mm for its own (unpublished) zone, rounded to 350/350."
        } else {
            ""
        }
    ))
}

/// The as-built, optimum and (with a rounding step) rounded designs: variables,
/// objective and coverage.
fn design_rows(study: &Study, report: &OptimizationReport) -> Vec<Vec<String>> {
    let lunit = study.base.display_units().length;
    let (lsym, ld) = (lunit.symbol(), lunit.decimals());
    let row = |name: String, x: &[f64], objective: f64, coverage: f64| {
        vec![
            name,
            pickarm_core::design::design_values(study, x),
            pickarm_core::design::objective_text(study, objective),
            format!("{:.2} %", coverage * 100.0),
        ]
    };
    let mut rows = vec![
        row(
            "as built (model file)".into(),
            &report.initial.x,
            report.initial.objective,
            report.initial.coverage,
        ),
        row(
            "optimum".into(),
            &report.optimum.x,
            report.optimum.objective,
            report.optimum.coverage,
        ),
    ];
    if let Some(r) = &report.rounded {
        rows.push(row(
            format!(
                "rounded to {} {lsym}",
                pickarm_core::model::fixed_trimmed(study.rounding_step.unwrap_or(0.0), ld)
            ),
            &r.x,
            r.objective,
            r.coverage,
        ));
    }
    rows
}
