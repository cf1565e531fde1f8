//! Study files: the model, the zone, the design variables, the objective and constraints,
//! read and checked into a [`Study`], one function per section of the file.
//!
//! ```toml
//! model = "eggplant"                 # built-in name or path (relative to the study file)
//! objective = "paper"                # "paper" (eq. 1) | "area" | "volume" | "reach"
//!                                    # or weights: { area = 1.0, reach = 100.0 }
//! [zone]                             # as in a zone file
//! rectangle = { r = [450, 650], z = [200, 900] }
//! approach = "horizontal"
//! [[variables]]
//! name = "x1"
//! link = 2                           # 1-based D-H row (not for base_z)
//! field = "a"                        # "a" | "d" | "base_z"
//! bounds = [200, 500]                # model length unit
//! [constraints]
//! coverage = 1.0                     # required covered fraction (default 1)
//! [rounding]
//! step = 50                          # manufacturing step (model length unit)
//! [solver]                           # optional
//! grid = 21                          # coarse grid points per variable
//! min_step = 0.01                    # final mesh size (model length unit)
//! max_evaluations = 5000
//! seed = 1
//! [workspace]                        # optional, for "area" / "volume"
//! samples = 200000
//! section_cells = 200
//! voxel_cells = 64
//! ```
use std::path::Path;

use toml::Spanned;

use super::error::DesignError;
use super::objective::{Objective, ObjectiveTerm};
use super::search::coarse_grid_points;
use super::study::{DesignVariable, SolverOptions, Study, VariableField};
use super::study_source::StudySource;
use super::study_spec::{
    ConstraintSpec, ObjectiveSpec, RoundingSpec, SolverSpec, StudySpec, VariableSpec, WorkspaceSpec,
};
use crate::model::{
    LengthUnit, Model, UrdfOptions, builtin_source, compile, load_urdf_str, parse_spec,
    resolve_model_source,
};
use crate::workspace::{WorkspaceOptions, compile_zone};

/// Built-in study names.
pub const BUILTIN_STUDIES: &[&str] = &["eggplant"];

const EGGPLANT_STUDY: &str = include_str!("../../models/eggplant_study.toml");

/// The text of a built-in study.
pub fn builtin_study_source(name: &str) -> Option<&'static str> {
    match name {
        "eggplant" => Some(EGGPLANT_STUDY),
        _ => None,
    }
}

/// A built-in study by name, else a study file by path.
pub fn load_study(name_or_path: &str) -> Result<Study, DesignError> {
    if let Some(text) = builtin_study_source(name_or_path) {
        return parse_study_str(text, &format!("<builtin:{name_or_path}_study>"), None);
    }
    let path = Path::new(name_or_path);
    // A file, or something there that is not one (a directory, a link loop): its error.
    if std::fs::symlink_metadata(path).is_ok() {
        let file = path.display().to_string();
        let text = crate::model::read_model_text(path)?;
        return parse_study_str(&text, &file, path.parent());
    }
    Err(DesignError::UnknownStudy {
        name: name_or_path.to_string(),
        builtins: BUILTIN_STUDIES.join(", "),
    })
}

/// Parses and checks study text; `base_dir` resolves relative model and points paths.
pub fn parse_study_str(
    text: &str,
    file: &str,
    base_dir: Option<&Path>,
) -> Result<Study, DesignError> {
    let src = StudySource { text, file };
    let spec: StudySpec = toml::from_str(text)
        .map_err(|e| src.at(e.span().unwrap_or(0..0), e.message().trim().to_string()))?;
    let model = load_study_model(&src, &spec, base_dir)?;
    let model_spec = parse_spec(&model.text, &model.file)?;
    let base = compile(&model_spec, &model.text, &model.file)?;
    let unit = base.display_units().length;
    let zone = compile_zone(&spec.zone, text, file, unit, base_dir)?;
    let objective = parse_objective(&src, spec.objective.as_ref())?;
    let variables = parse_variables(&src, &spec, &base)?;
    check_paper_variables(&src, &spec, &objective, &variables)?;
    let min_coverage = parse_min_coverage(&src, spec.constraints.as_ref())?;
    let rounding_step = parse_rounding_step(&src, spec.rounding.as_ref(), unit)?;
    let solver = parse_solver_options(&src, spec.solver.as_ref(), unit)?;
    check_coarse_grid_fits(&src, &spec, &solver, variables.len())?;
    let workspace = parse_workspace_options(&src, spec.workspace.as_ref(), solver.seed)?;
    Ok(Study {
        file: file.to_string(),
        model_name: model.name,
        base,
        objective,
        zone,
        variables,
        min_coverage,
        rounding_step,
        solver,
        workspace,
        spec: model_spec,
        model_text: model.text,
        model_file: model.file,
    })
}

/// The model a study varies, as D-H model-file text.
struct StudyModel {
    /// The model as the study names it.
    name: String,
    /// The model file's text (a URDF arm converted to D-H rows).
    text: String,
    /// The model file's name.
    file: String,
}

/// `model`, `tip` and `base`: the named model (built-in, or a path relative to the study
/// file). Design varies D-H rows, so a URDF arm is converted to its D-H model file first
/// (exact: the conversion checks its forward kinematics).
fn load_study_model(
    src: &StudySource,
    spec: &StudySpec,
    base_dir: Option<&Path>,
) -> Result<StudyModel, DesignError> {
    let model_name = spec
        .model
        .as_ref()
        .map_or("eggplant".to_string(), |m| m.get_ref().clone());
    let span = spec.model.as_ref().map_or(0..0, |m| m.span());
    let resolved = match builtin_source(&model_name) {
        Some(_) => resolve_model_source(&model_name),
        None => {
            let rel = Path::new(&model_name);
            let path = match base_dir {
                Some(d) if rel.is_relative() => d.join(rel),
                _ => rel.to_path_buf(),
            };
            resolve_model_source(&path.display().to_string())
        }
    }
    .map_err(|e| src.at(span.clone(), format!("model `{model_name}`: {e}")))?;
    let urdf_options = UrdfOptions {
        tip: spec.tip.as_ref().map(|t| t.get_ref().clone()),
        base: spec.base.as_ref().map(|b| b.get_ref().clone()),
        package_paths: Vec::new(),
        tool: None,
    };
    let (text, file) = if resolved.urdf {
        let (m, _) = load_urdf_str(
            &resolved.text,
            &resolved.file,
            resolved.dir.as_deref(),
            &urdf_options,
        )?;
        let mech = crate::mbd::load_mechanism_with(&resolved.file, &urdf_options).ok();
        let (text, _) =
            crate::convert::model_to_toml(&m, mech.as_ref(), crate::model::Convention::Standard)
                .map_err(|e| src.at(span.clone(), format!("model `{model_name}`: {e}")))?;
        (text, format!("{} (as D-H rows)", resolved.file))
    } else {
        if let Some(t) = spec.tip.as_ref().or(spec.base.as_ref()) {
            return Err(src.at(t.span(), "`tip` and `base` choose a chain in a URDF model; this study's model is a TOML model".into()));
        }
        (resolved.text, resolved.file)
    };
    Ok(StudyModel {
        name: model_name,
        text,
        file,
    })
}

/// `objective`: a term's name, or a table of weights (default: the paper's eq. 1).
fn parse_objective(
    src: &StudySource,
    objective: Option<&Spanned<ObjectiveSpec>>,
) -> Result<Objective, DesignError> {
    let Some(o) = objective else {
        return Ok(Objective {
            terms: vec![(ObjectiveTerm::Paper, 1.0)],
        });
    };
    match o.get_ref() {
        ObjectiveSpec::Name(n) => {
            let t = ObjectiveTerm::parse(n).ok_or_else(|| {
                src.at(o.span(), format!("unknown objective `{n}` (expected \"paper\", \"area\", \"volume\", \"reach\" or a table of weights)"))
            })?;
            Ok(Objective {
                terms: vec![(t, 1.0)],
            })
        }
        ObjectiveSpec::Weights(w) => {
            let mut terms = Vec::new();
            for (k, v) in w {
                let t = ObjectiveTerm::parse(k)
                    .ok_or_else(|| src.at(o.span(), format!("unknown objective term `{k}`")))?;
                if !v.is_finite() {
                    return Err(src.at(o.span(), format!("weight of `{k}` is not finite")));
                }
                if v.abs() > crate::limits::MAX_OBJECTIVE_WEIGHT {
                    return Err(src.at(
                        o.span(),
                        crate::limits::exceeded(
                            &format!("the weight of `{k}`"),
                            format!("{v:e}"),
                            format!("{:e}", crate::limits::MAX_OBJECTIVE_WEIGHT),
                        ),
                    ));
                }
                terms.push((t, *v));
            }
            if terms.is_empty() {
                return Err(src.at(o.span(), "objective weights table is empty".into()));
            }
            Ok(Objective { terms })
        }
    }
}

/// `[[variables]]`: at least one, each checked against the model.
fn parse_variables(
    src: &StudySource,
    spec: &StudySpec,
    base: &Model,
) -> Result<Vec<DesignVariable>, DesignError> {
    if spec.variables.is_empty() {
        return Err(src.at(
            spec.zone.span(),
            "a study needs at least one [[variables]] entry".into(),
        ));
    }
    let mut variables = Vec::new();
    for v in &spec.variables {
        let variable = parse_variable(src, v, base, &variables)?;
        variables.push(variable);
    }
    Ok(variables)
}

/// One `[[variables]]` entry: a new name, the field, its D-H row, finite bounds within
/// the length limit.
fn parse_variable(
    src: &StudySource,
    v: &Spanned<VariableSpec>,
    base: &Model,
    earlier: &[DesignVariable],
) -> Result<DesignVariable, DesignError> {
    let vs = v.get_ref();
    let name = src.variable_name(&vs.name, |n| earlier.iter().any(|d| d.name == n))?;
    let field = match vs.field.get_ref().as_str() {
        "a" => VariableField::A,
        "d" => VariableField::D,
        "base_z" => VariableField::BaseZ,
        other => {
            return Err(src.at(
                vs.field.span(),
                format!("unknown field `{other}` (expected \"a\", \"d\" or \"base_z\")"),
            ));
        }
    };
    let link = parse_variable_link(src, v, &name, field, base)?;
    let bounds = check_variable_bounds(src, &vs.bounds, base)?;
    Ok(DesignVariable {
        name,
        link,
        field,
        bounds,
    })
}

/// A variable's `link`: the 0-based D-H row for `a` and `d`, none for `base_z`.
fn parse_variable_link(
    src: &StudySource,
    v: &Spanned<VariableSpec>,
    name: &str,
    field: VariableField,
    base: &Model,
) -> Result<Option<usize>, DesignError> {
    match (&v.get_ref().link, field) {
        (None, VariableField::BaseZ) => Ok(None),
        (Some(l), VariableField::BaseZ) => Err(src.at(l.span(), "`base_z` takes no `link`".into())),
        (None, _) => Err(src.at(
            v.span(),
            format!("variable `{name}` needs `link` (1-based D-H row)"),
        )),
        (Some(l), _) => {
            let k = *l.get_ref();
            let rows = base.dof() as i64;
            if k < 1 || k > rows {
                return Err(src.at(
                    l.span(),
                    format!(
                        "link {k} is not a D-H row of `{}` (1..={rows})",
                        base.name()
                    ),
                ));
            }
            Ok(Some(k as usize - 1))
        }
    }
}

/// A variable's `bounds`: finite, lower below upper, within the length limit.
fn check_variable_bounds(
    src: &StudySource,
    bounds: &Spanned<[f64; 2]>,
    base: &Model,
) -> Result<[f64; 2], DesignError> {
    let [lo, hi] = *bounds.get_ref();
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(src.at(
            bounds.span(),
            format!("bounds [{lo}, {hi}] must be finite with lower < upper"),
        ));
    }
    let unit = base.display_units().length;
    let max = crate::limits::MAX_LENGTH * unit.from_si();
    if lo.abs().max(hi.abs()) > max {
        return Err(src.at(
            bounds.span(),
            crate::limits::exceeded(
                "a design bound",
                format!("{:e} {}", lo.abs().max(hi.abs()), unit.symbol()),
                format!("{max:e} {} (1000 km)", unit.symbol()),
            ),
        ));
    }
    Ok([lo, hi])
}

/// The paper's eq. 1 is a function of two link lengths: it needs exactly two `a`
/// variables.
fn check_paper_variables(
    src: &StudySource,
    spec: &StudySpec,
    objective: &Objective,
    variables: &[DesignVariable],
) -> Result<(), DesignError> {
    if objective
        .terms
        .iter()
        .any(|(t, _)| *t == ObjectiveTerm::Paper)
        && !(variables.len() == 2 && variables.iter().all(|v| v.field == VariableField::A))
    {
        let span = spec.objective.as_ref().map_or(0..0, |o| o.span());
        return Err(src.at(span, "objective \"paper\" (eq. 1) is written for two link lengths: give exactly two variables with field = \"a\" (x1 upper arm, x2 forearm)".into()));
    }
    Ok(())
}

/// `[constraints] coverage`: the required covered fraction (default 1).
fn parse_min_coverage(
    src: &StudySource,
    constraints: Option<&ConstraintSpec>,
) -> Result<f64, DesignError> {
    match constraints.and_then(|c| c.coverage.as_ref()) {
        None => Ok(1.0),
        Some(c) if (0.0..=1.0).contains(c.get_ref()) => Ok(*c.get_ref()),
        Some(c) => Err(src.at(
            c.span(),
            format!("coverage is a fraction in [0, 1], got {}", c.get_ref()),
        )),
    }
}

/// The range of steps (rounding, final mesh): 1 um to the length limit, in the model's
/// length unit.
fn step_range(unit: LengthUnit) -> (f64, f64) {
    (
        1e-6 * unit.from_si(),
        crate::limits::MAX_LENGTH * unit.from_si(),
    )
}

/// `[rounding] step`: the manufacturing step (model length unit).
fn parse_rounding_step(
    src: &StudySource,
    rounding: Option<&RoundingSpec>,
    unit: LengthUnit,
) -> Result<Option<f64>, DesignError> {
    let (step_min, step_max) = step_range(unit);
    match rounding {
        None => Ok(None),
        Some(r)
            if r.step.get_ref().is_finite() && (step_min..=step_max).contains(r.step.get_ref()) =>
        {
            Ok(Some(*r.step.get_ref()))
        }
        Some(r) => Err(src.at(
            r.step.span(),
            format!(
                "rounding step must be between {step_min:e} and {step_max:e} {} (1 um to 1000 km), got {:e}",
                unit.symbol(),
                r.step.get_ref()
            ),
        )),
    }
}

/// `[solver]`: grid, final mesh size, evaluation budget, seed.
fn parse_solver_options(
    src: &StudySource,
    solver_spec: Option<&SolverSpec>,
    unit: LengthUnit,
) -> Result<SolverOptions, DesignError> {
    let (step_min, step_max) = step_range(unit);
    let mut solver = SolverOptions::default();
    let Some(s) = solver_spec else {
        return Ok(solver);
    };
    if let Some(g) = src.int_in(s.grid.as_ref(), 2, 1001, "solver grid")? {
        solver.grid = g as usize;
    }
    if let Some(m) = &s.min_step {
        if !(m.get_ref().is_finite() && (step_min..=step_max).contains(m.get_ref())) {
            return Err(src.at(
                m.span(),
                format!(
                    "solver min_step must be between {step_min:e} and {step_max:e} {} (1 um to 1000 km), got {:e}",
                    unit.symbol(),
                    m.get_ref()
                ),
            ));
        }
        solver.min_step = *m.get_ref();
    }
    if let Some(e) = src.int_in(
        s.max_evaluations.as_ref(),
        1,
        10_000_000,
        "solver max_evaluations",
    )? {
        solver.max_evaluations = e as usize;
    }
    if let Some(seed) = src.int_in(s.seed.as_ref(), 0, i64::MAX, "solver seed")? {
        solver.seed = seed as u64;
    }
    Ok(solver)
}

/// The coarse grid must fit the evaluation budget (1001 points over 3 variables is 1e9
/// designs): the error points at `grid`, else `max_evaluations`, else the last variable.
fn check_coarse_grid_fits(
    src: &StudySource,
    spec: &StudySpec,
    solver: &SolverOptions,
    variables: usize,
) -> Result<(), DesignError> {
    if let Err(message) = coarse_grid_points(solver.grid, variables, solver.max_evaluations) {
        let s = spec.solver.as_ref();
        let span = s
            .and_then(|s| s.grid.as_ref().or(s.max_evaluations.as_ref()))
            .map(|g| g.span())
            .or_else(|| spec.variables.last().map(|v| v.span()));
        return Err(src.at(span.unwrap_or(0..0), message));
    }
    Ok(())
}

/// `[workspace]`: the sampling of area and volume objectives (seeded as the solver).
fn parse_workspace_options(
    src: &StudySource,
    workspace_spec: Option<&WorkspaceSpec>,
    seed: u64,
) -> Result<WorkspaceOptions, DesignError> {
    src.workspace_options(
        workspace_spec.and_then(|w| w.samples.as_ref()),
        workspace_spec.and_then(|w| w.section_cells.as_ref()),
        workspace_spec.and_then(|w| w.voxel_cells.as_ref()),
        seed,
    )
}
