//! Scenario study files read and checked into a [`CodesignStudy`], one function per
//! section; every error names the file, line and column.
//!
//! ```toml
//! scenario = "apple_wall.toml"        # the picking task (relative to this file)
//! [[variables]]
//! name = "upper_arm"
//! link = 2                            # 1-based D-H row of a TOML arm ...
//! field = "a"                         # "a" | "d" | "alpha" | "theta" (model units)
//! bounds = [400, 750]
//! step = 10                           # optional: lower + k * step
//! [[variables]]
//! name = "wall_distance"
//! kind = "base"                       # the mounting: "x" | "y" | "z" | "yaw" (scenario units)
//! field = "x"
//! values = [300, 400, 500]            # or a list of values
//! [[variables]]
//! name = "speed"
//! kind = "speed_scale"                # or "acceleration_scale"; joint = "NAME" for one
//! bounds = [0.5, 1.5]
//! [[objectives]]
//! metric = "fruit_per_hour"
//! sense = "max"
//! reference = 0                       # optional: the hypervolume reference (SI)
//! [[constraints]]
//! metric = "harvest_rate"
//! min = 0.9
//! [search]
//! method = "nsga2"
//! population = 40
//! generations = 25
//! seed = 1
//! max_evaluations = 1040
//! ```
use std::path::Path;

use toml::Spanned;

use super::arm::ArmSource;
use super::load_goals::{parse_constraints, parse_objectives, parse_search, parse_workspace};
use super::load_variables::parse_variables;
use super::metric::Metric;
use super::spec::CodesignSpec;
use super::study::CodesignStudy;
use super::task::TaskSource;
use super::variable::{BaseField, Variable, VariableTarget};
use crate::design::DesignError;
use crate::design::study_source::StudySource as Src;
use crate::model::read_model_text;
use crate::pick::scenario::builtin::builtin_scenario_source;
use crate::pick::scenario::parse::{read_spec, scenario_from_spec};
use crate::pick::{PickTask, compile_pick_task};
use crate::workspace::compile_zone;

pub use super::load_goals::{DEFAULT_GENERATIONS, DEFAULT_POPULATION};

/// Whether study text names a picking task (`scenario = ...`): a scenario study.
pub fn is_scenario_study(text: &str) -> bool {
    text.parse::<toml::Table>()
        .map(|t| t.contains_key("scenario"))
        .unwrap_or(false)
}

/// A study file of either kind.
#[derive(Debug, Clone)]
pub enum AnyStudy {
    /// A zone study (`[zone]`, link lengths, the paper's objective and its kin).
    Zone(Box<crate::design::Study>),
    /// A scenario study (`scenario = ...`, co-design on the picking task).
    Scenario(Box<CodesignStudy>),
}

/// A built-in study by name, else a study file by path, of whichever kind its text is
/// (a scenario study names `scenario`).
pub fn load_any_study(name_or_path: &str) -> Result<AnyStudy, DesignError> {
    let path = Path::new(name_or_path);
    if crate::design::builtin_study_source(name_or_path).is_none() && path.is_file() {
        let text = read_model_text(path)?;
        let file = path.display().to_string();
        if is_scenario_study(&text) {
            return Ok(AnyStudy::Scenario(Box::new(parse_codesign_str(
                &text,
                &file,
                path.parent(),
            )?)));
        }
        return Ok(AnyStudy::Zone(Box::new(crate::design::parse_study_str(
            &text,
            &file,
            path.parent(),
        )?)));
    }
    Ok(AnyStudy::Zone(Box::new(crate::design::load_study(
        name_or_path,
    )?)))
}

/// Reads and checks a scenario study file.
pub fn load_codesign_study(path: &Path) -> Result<CodesignStudy, DesignError> {
    let text = read_model_text(path)?;
    parse_codesign_str(&text, &path.display().to_string(), path.parent())
}

/// Parses and checks scenario study text; `base_dir` resolves the scenario's and the
/// zone's paths.
pub fn parse_codesign_str(
    text: &str,
    file: &str,
    base_dir: Option<&Path>,
) -> Result<CodesignStudy, DesignError> {
    let src = Src { text, file };
    let spec: CodesignSpec = toml::from_str(text)
        .map_err(|e| src.at(e.span().unwrap_or(0..0), e.message().trim().to_string()))?;
    let (task_source, base_task) = load_task(&src, &spec.scenario, base_dir)?;
    let arm = ArmSource::load(&base_task.scenario)?;
    let variables = parse_variables(&src, &spec, &arm, &base_task)?;
    let objectives = parse_objectives(&src, &spec, &variables)?;
    let constraints = parse_constraints(&src, &spec, &variables)?;
    let search = parse_search(&src, spec.search.as_ref())?;
    let zone = match &spec.zone {
        Some(z) => Some(compile_zone(
            z,
            text,
            file,
            base_task.model.display_units().length,
            base_dir,
        )?),
        None => None,
    };
    let workspace = parse_workspace(&src, &spec, search.seed)?;
    let mut metrics: Vec<Metric> = objectives
        .iter()
        .map(|o| o.metric)
        .chain(constraints.iter().map(|c| c.metric))
        .collect();
    metrics.sort();
    metrics.dedup();
    let written_values = variables
        .iter()
        .map(|v| written_value(v, &arm, &task_source))
        .collect();
    Ok(CodesignStudy {
        file: file.to_string(),
        scenario_name: spec.scenario.get_ref().clone(),
        model_name: base_task.model.name().to_string(),
        variables,
        objectives,
        constraints,
        search,
        zone,
        workspace,
        metrics,
        written_values,
        base_task,
        arm,
        task: task_source,
    })
}

/// `scenario`: a built-in name or a path relative to the study; read as written and
/// compiled against its arm (the base design). Its own errors name its own lines.
fn load_task(
    src: &Src,
    name: &Spanned<String>,
    base_dir: Option<&Path>,
) -> Result<(TaskSource, PickTask), DesignError> {
    let n = name.get_ref();
    let (text, file, dir) = match builtin_scenario_source(n) {
        Some(t) => (t.to_string(), format!("<builtin:{n}>"), None),
        None => {
            let rel = Path::new(n);
            let path = match base_dir {
                Some(d) if rel.is_relative() => d.join(rel),
                _ => rel.to_path_buf(),
            };
            if !path.is_file() {
                return Err(src.at(
                    name.span(),
                    format!(
                        "scenario `{n}`: no built-in scenario (eggplant-row) or file at {}",
                        path.display()
                    ),
                ));
            }
            let text = read_model_text(&path)?;
            (
                text,
                path.display().to_string(),
                path.parent().map(Path::to_path_buf),
            )
        }
    };
    let spec = read_spec(&text, &file)?;
    let scenario = scenario_from_spec(&spec, &text, &file, dir.as_deref())?;
    let task = compile_pick_task(scenario).map_err(|e| match e {
        crate::pick::PickError::Input(m) => DesignError::Model(m),
        other => DesignError::Solver(format!("scenario `{n}`: {other:#}")),
    })?;
    Ok((TaskSource::new(spec, text, file, dir, &task), task))
}

/// A variable's value in the design as written (file units): the arm's field, the
/// mounting, 1 for a scale, the first step between the platform stops.
fn written_value(v: &Variable, arm: &ArmSource, task: &TaskSource) -> f64 {
    if let Some(x) = arm.written_value(&v.target) {
        return x;
    }
    let spec = &task.spec;
    match v.target {
        VariableTarget::Base(field) => {
            let frame = spec.base.as_ref().map(|b| b.get_ref());
            let (list, k) = match field {
                BaseField::X => (frame.and_then(|f| f.translation.as_ref()), 0),
                BaseField::Y => (frame.and_then(|f| f.translation.as_ref()), 1),
                BaseField::Z => (frame.and_then(|f| f.translation.as_ref()), 2),
                BaseField::Yaw => (frame.and_then(|f| f.rpy.as_ref()), 2),
            };
            list.and_then(|l| l.get_ref().get(k).copied())
                .unwrap_or(0.0)
        }
        VariableTarget::StopSpacing => spec
            .platform
            .as_ref()
            .map(|p| p.get_ref().stops.get_ref())
            .and_then(|s| Some(s.get(1)? - s.first()?))
            .unwrap_or(0.0),
        _ => 1.0,
    }
}
