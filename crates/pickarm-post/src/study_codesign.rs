//! The report's section of a scenario study: the front, the design as written against
//! the chosen one (fruit per hour, harvest rate, cycle time and where it goes, size), each
//! variable against the first objective, and the chosen arm's picking time lapse. Its
//! files under `codesign/`.
use std::path::PathBuf;

use pickarm_core::codesign::{CodesignReport, DesignRecord};
use pickarm_core::pick::{PickReport, SegmentKind};
use pickarm_core::study::StudyCodesign;

use crate::design_plots::{FrontFigure, VariableEffects};
use crate::error::Result;
use crate::report::{Block, Section};
use crate::study_blocks::figure_block;
use crate::study_options::StudyOptions;
use crate::study_picking::write_pick_outputs;
use crate::viewer::base64;

/// The section, and the lines of the report's summary.
pub(super) fn codesign_section(
    c: &StudyCodesign,
    options: &StudyOptions,
    files: &mut Vec<PathBuf>,
    summary: &mut Vec<String>,
) -> Result<Section> {
    let r = &c.report;
    let mut blocks = vec![Block::Paragraph(search_paragraph(c))];
    if let Err(why) = &c.written {
        blocks.push(Block::Paragraph(format!(
            "The task as written cannot run: {why}"
        )));
    }
    let front = FrontFigure::new(r);
    blocks.push(figure_block(
        &front,
        &options.out,
        "codesign_front",
        "Every design evaluated over the objectives: the front (non-dominated feasible designs), the chosen design (the knee) and the design as written".into(),
        (1000, 800),
        files,
    )?);
    blocks.push(Block::Table {
        header: ["", "as written", "chosen"].map(String::from).to_vec(),
        rows: comparison_rows(c),
    });
    let effects = VariableEffects::new(r);
    blocks.push(figure_block(
        &effects,
        &options.out,
        "codesign_variables",
        "Each design variable against the first objective, over every feasible design (the front's projections)".into(),
        effects.size(),
        files,
    )?);
    if let Some((task, plan)) = &c.chosen {
        let dir = options.out.join("codesign");
        let outputs = write_pick_outputs(&dir, task, plan, 0.02)?;
        files.extend(outputs.files.iter().cloned());
        let gif = crate::animation::AnimationOptions::default();
        blocks.push(Block::Image {
            caption: "The chosen design's picking run: a time lapse of its task (codesign/pick.gif; codesign/ holds its picks.csv, summary.json, trajectory.csv, figures and pick.glb)".into(),
            mime: "image/gif".into(),
            base64: base64(&outputs.gif),
            file: "codesign/pick.gif".into(),
            size: (gif.width as u32, gif.height as u32),
        });
    }
    summary.push(match r.chosen_design() {
        Some(d) => format!(
            "co-design: {} designs, chosen {}",
            r.evaluations,
            c.study.describe(&d.values)
        ),
        None => format!("co-design: {} designs, none feasible", r.evaluations),
    });
    Ok(Section {
        title: "Co-design on the picking task".into(),
        blocks,
    })
}

/// What was searched and what was found.
fn search_paragraph(c: &StudyCodesign) -> String {
    let r = &c.report;
    let variables: Vec<String> = c
        .study
        .variables
        .iter()
        .map(|v| match v.unit.as_str() {
            "1" => format!("{} ({})", v.name, v.target.kind()),
            u => format!("{} ({}, {u})", v.name, v.target.kind()),
        })
        .collect();
    let objectives: Vec<String> = r
        .objectives
        .iter()
        .map(|o| {
            format!(
                "{} {}",
                if o.sense == pickarm_core::codesign::Sense::Max {
                    "maximise"
                } else {
                    "minimise"
                },
                o.metric.name()
            )
        })
        .collect();
    let constraints: Vec<String> = r.constraints.iter().map(|c| c.describe()).collect();
    format!(
        "Study `{}` on the picking task `{}`: {} over {}{}. NSGA-II (population {}, {} generations, seed {}) scored {} designs on the whole task ({} infeasible); the front holds {} designs{}. Every design is a variant of the model and scenario as written; the chosen design's files reproduce its numbers with `pickarm pick` (`pickarm optimize STUDY --out DIR` writes them).",
        r.study,
        r.scenario,
        objectives.join(" and "),
        variables.join(", "),
        if constraints.is_empty() {
            String::new()
        } else {
            format!(", subject to {}", constraints.join(", "))
        },
        r.population,
        r.generations,
        r.seed,
        r.evaluations,
        r.infeasible,
        r.pareto.iter().filter(|d| d.feasible).count(),
        r.hypervolume.map_or(String::new(), |hv| format!(
            ", hypervolume {hv:.6} against ({})",
            r.reference_point
                .iter()
                .map(|v| format!("{v}"))
                .collect::<Vec<_>>()
                .join(", ")
        )),
    )
}

/// The written design against the chosen one: variables (files' units), the pick's
/// numbers and breakdown, the study's metrics.
fn comparison_rows(c: &StudyCodesign) -> Vec<Vec<String>> {
    let r: &CodesignReport = &c.report;
    let chosen = r.chosen_design();
    let mut rows = Vec::new();
    for (k, v) in c.study.variables.iter().enumerate() {
        let cell = |d: Option<&DesignRecord>| {
            d.map_or("-".to_string(), |d| match v.unit.as_str() {
                "1" => format!("{}", d.values[k]),
                u => format!("{} {u}", d.values[k]),
            })
        };
        rows.push(vec![v.name.clone(), cell(Some(&r.base)), cell(chosen)]);
    }
    let written = c.written.as_ref().ok().map(|p| &p.report);
    let picked = c.chosen.as_ref().map(|(_, p)| &p.report);
    let line = |name: &str, f: &dyn Fn(&PickReport) -> String| {
        vec![
            name.to_string(),
            written.map_or("-".into(), f),
            picked.map_or("-".into(), f),
        ]
    };
    rows.push(line("fruit per hour", &|p| {
        format!("{:.1}", p.fruit_per_hour)
    }));
    rows.push(line("picked", &|p| {
        format!(
            "{} of {} ({:.1} %)",
            p.picked,
            p.fruits,
            100.0 * p.harvest_rate
        )
    }));
    rows.push(line("cycle time per fruit", &|p| {
        p.mean_cycle_time
            .map_or("-".into(), |t| format!("{t:.2} s"))
    }));
    rows.push(line("total time", &|p| format!("{:.1} s", p.total_time)));
    let kinds = written
        .iter()
        .chain(picked.iter())
        .flat_map(|p| p.breakdown.keys());
    let mut kinds: Vec<SegmentKind> = kinds.copied().collect();
    kinds.sort();
    kinds.dedup();
    for kind in kinds {
        rows.push(line(&format!("of which {}", kind.name()), &|p| {
            p.breakdown
                .get(&kind)
                .map_or("0 s".into(), |t| format!("{t:.1} s"))
        }));
    }
    for (name, _) in &r.base.metrics.0 {
        if matches!(
            name.as_str(),
            "fruit_per_hour" | "harvest_rate" | "total_time" | "mean_cycle_time" | "picked"
        ) {
            continue;
        }
        let unit = r
            .objectives
            .iter()
            .map(|o| o.metric)
            .chain(r.constraints.iter().map(|c| c.metric))
            .find(|m| m.name() == name)
            .map_or("", |m| m.unit());
        let cell = |d: Option<&DesignRecord>| {
            d.and_then(|d| d.metrics.get(name))
                .map_or("-".into(), |v| match unit {
                    "1" | "" => format!("{v:.4}"),
                    u => format!("{v:.4} {u}"),
                })
        };
        rows.push(vec![name.clone(), cell(Some(&r.base)), cell(chosen)]);
    }
    rows
}
