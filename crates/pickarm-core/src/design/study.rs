//! Study files: the model, the zone, the design variables, the objective and constraints.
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
use std::collections::BTreeMap;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::error::DesignError;
use crate::model::{
    FrameSpec, Model, ModelError, ModelSpec, SourcePos, UrdfOptions, builtin_source, compile,
    load_urdf_str, parse_spec, resolve_model_source,
};
use crate::rng::DEFAULT_SEED;
use crate::workspace::{WorkspaceOptions, Zone, ZoneSpec, compile_zone};

/// One term of an objective.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObjectiveTerm {
    /// The seed paper's eq. 1 of the two lengths (unit^2).
    Paper,
    /// The section area from the workspace sampling (unit^2).
    Area,
    /// The voxel volume from the workspace sampling (unit^3).
    Volume,
    /// Total reach: the sum of the link offsets and the tool offset, `Model::reach_bound` (unit).
    Reach,
}

impl ObjectiveTerm {
    fn parse(s: &str) -> Option<Self> {
        match s {
            "paper" => Some(Self::Paper),
            "area" => Some(Self::Area),
            "volume" => Some(Self::Volume),
            "reach" => Some(Self::Reach),
            _ => None,
        }
    }
    /// The name used in study files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::Area => "area",
            Self::Volume => "volume",
            Self::Reach => "reach",
        }
    }
}

/// What a design minimises: a weighted sum of terms (one term with weight 1 for a plain
/// objective), in the model's units.
#[derive(Debug, Clone, PartialEq)]
pub struct Objective {
    /// `(term, weight)` pairs.
    pub terms: Vec<(ObjectiveTerm, f64)>,
}

/// Which model number a design variable sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableField {
    /// Link length `a` of a D-H row.
    A,
    /// Link offset `d` of a D-H row.
    D,
    /// Height of the base frame (pedestal): the z of the robot's `base` translation.
    BaseZ,
}

/// A design variable.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignVariable {
    /// Name used in reports (`x1`).
    pub name: String,
    /// 0-based D-H row (None for `base_z`).
    pub link: Option<usize>,
    /// The field.
    pub field: VariableField,
    /// `[lower, upper]` in the model's length unit.
    pub bounds: [f64; 2],
}

/// Solver settings of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverOptions {
    /// Coarse grid points per variable (0: 41, 21, 9, 5, 3 for 1, 2, 3, 4, more variables).
    pub grid: usize,
    /// Final mesh size in the model's length unit (0: 1e-5 of the widest range).
    pub min_step: f64,
    /// Evaluation budget of the whole search.
    pub max_evaluations: usize,
    /// Seed of the poll directions (and of the workspace sampling's shift).
    pub seed: u64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            grid: 0,
            min_step: 0.0,
            max_evaluations: 5000,
            seed: DEFAULT_SEED,
        }
    }
}

/// A loaded study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The study file name.
    pub file: String,
    /// The model as the file names it.
    pub model_name: String,
    /// The model as written (the starting design).
    pub base: Model,
    /// The objective.
    pub objective: Objective,
    /// The required zone.
    pub zone: Zone,
    /// The design variables.
    pub variables: Vec<DesignVariable>,
    /// Required covered fraction of the zone.
    pub min_coverage: f64,
    /// Manufacturing step (model length unit).
    pub rounding_step: Option<f64>,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Sampling settings for area and volume objectives.
    pub workspace: WorkspaceOptions,
    spec: ModelSpec,
    model_text: String,
    model_file: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudySpec {
    model: Option<Spanned<String>>,
    /// URDF models: the chain's end link.
    tip: Option<Spanned<String>>,
    /// URDF models: the chain's base link.
    base: Option<Spanned<String>>,
    objective: Option<Spanned<ObjectiveSpec>>,
    zone: Spanned<ZoneSpec>,
    #[serde(default)]
    variables: Vec<Spanned<VariableSpec>>,
    constraints: Option<ConstraintSpec>,
    rounding: Option<RoundingSpec>,
    solver: Option<SolverSpec>,
    workspace: Option<WorkspaceSpec>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum ObjectiveSpec {
    Name(String),
    Weights(BTreeMap<String, f64>),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct VariableSpec {
    name: Spanned<String>,
    link: Option<Spanned<i64>>,
    field: Spanned<String>,
    #[serde(deserialize_with = "crate::model::numbers::array")]
    bounds: Spanned<[f64; 2]>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConstraintSpec {
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    coverage: Option<Spanned<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RoundingSpec {
    #[serde(deserialize_with = "crate::model::numbers::number")]
    step: Spanned<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SolverSpec {
    grid: Option<Spanned<i64>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    min_step: Option<Spanned<f64>>,
    max_evaluations: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct WorkspaceSpec {
    samples: Option<Spanned<i64>>,
    section_cells: Option<Spanned<i64>>,
    voxel_cells: Option<Spanned<i64>>,
}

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
    let at = |span: std::ops::Range<usize>, message: String| {
        DesignError::Model(ModelError::Invalid {
            file: file.to_string(),
            pos: SourcePos::from_offset(text, span.start),
            message,
        })
    };
    let spec: StudySpec = toml::from_str(text)
        .map_err(|e| at(e.span().unwrap_or(0..0), e.message().trim().to_string()))?;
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
    .map_err(|e| at(span.clone(), format!("model `{model_name}`: {e}")))?;
    let urdf_options = UrdfOptions {
        tip: spec.tip.as_ref().map(|t| t.get_ref().clone()),
        base: spec.base.as_ref().map(|b| b.get_ref().clone()),
        package_paths: Vec::new(),
        tool: None,
    };
    let (model_text, model_file) = if resolved.urdf {
        // Design varies D-H rows: a URDF arm is converted to its D-H model file first
        // (exact: the conversion checks its forward kinematics).
        let (m, _) = load_urdf_str(
            &resolved.text,
            &resolved.file,
            resolved.dir.as_deref(),
            &urdf_options,
        )?;
        let mech = crate::mbd::load_mechanism_with(&resolved.file, &urdf_options).ok();
        let (text, _) =
            crate::convert::model_to_toml(&m, mech.as_ref(), crate::model::Convention::Standard)
                .map_err(|e| at(span.clone(), format!("model `{model_name}`: {e}")))?;
        (text, format!("{} (as D-H rows)", resolved.file))
    } else {
        if let Some(t) = spec.tip.as_ref().or(spec.base.as_ref()) {
            return Err(at(t.span(), "`tip` and `base` choose a chain in a URDF model; this study's model is a TOML model".into()));
        }
        (resolved.text, resolved.file)
    };
    let model_spec = parse_spec(&model_text, &model_file)?;
    let base = compile(&model_spec, &model_text, &model_file)?;
    let unit = base.display_units().length;
    let zone = compile_zone(&spec.zone, text, file, unit, base_dir)?;

    let objective = match &spec.objective {
        None => Objective {
            terms: vec![(ObjectiveTerm::Paper, 1.0)],
        },
        Some(o) => match o.get_ref() {
            ObjectiveSpec::Name(n) => {
                let t = ObjectiveTerm::parse(n).ok_or_else(|| {
                    at(o.span(), format!("unknown objective `{n}` (expected \"paper\", \"area\", \"volume\", \"reach\" or a table of weights)"))
                })?;
                Objective {
                    terms: vec![(t, 1.0)],
                }
            }
            ObjectiveSpec::Weights(w) => {
                let mut terms = Vec::new();
                for (k, v) in w {
                    let t = ObjectiveTerm::parse(k)
                        .ok_or_else(|| at(o.span(), format!("unknown objective term `{k}`")))?;
                    if !v.is_finite() {
                        return Err(at(o.span(), format!("weight of `{k}` is not finite")));
                    }
                    if v.abs() > crate::limits::MAX_OBJECTIVE_WEIGHT {
                        return Err(at(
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
                    return Err(at(o.span(), "objective weights table is empty".into()));
                }
                Objective { terms }
            }
        },
    };

    if spec.variables.is_empty() {
        return Err(at(
            spec.zone.span(),
            "a study needs at least one [[variables]] entry".into(),
        ));
    }
    let mut variables = Vec::new();
    for v in &spec.variables {
        let vs = v.get_ref();
        let name = vs.name.get_ref().trim().to_string();
        if name.is_empty() || variables.iter().any(|d: &DesignVariable| d.name == name) {
            return Err(at(
                vs.name.span(),
                format!(
                    "variable name `{}` is empty or repeated",
                    crate::text::excerpt(&name)
                ),
            ));
        }
        if let Some(p) = crate::text::name_problem(&name) {
            return Err(at(vs.name.span(), format!("the variable name {p}")));
        }
        let field = match vs.field.get_ref().as_str() {
            "a" => VariableField::A,
            "d" => VariableField::D,
            "base_z" => VariableField::BaseZ,
            other => {
                return Err(at(
                    vs.field.span(),
                    format!("unknown field `{other}` (expected \"a\", \"d\" or \"base_z\")"),
                ));
            }
        };
        let link = match (&vs.link, field) {
            (None, VariableField::BaseZ) => None,
            (Some(l), VariableField::BaseZ) => {
                return Err(at(l.span(), "`base_z` takes no `link`".into()));
            }
            (None, _) => {
                return Err(at(
                    v.span(),
                    format!("variable `{name}` needs `link` (1-based D-H row)"),
                ));
            }
            (Some(l), _) => {
                let k = *l.get_ref();
                let rows = base.dof() as i64;
                if k < 1 || k > rows {
                    return Err(at(
                        l.span(),
                        format!(
                            "link {k} is not a D-H row of `{}` (1..={rows})",
                            base.name()
                        ),
                    ));
                }
                Some(k as usize - 1)
            }
        };
        let [lo, hi] = *vs.bounds.get_ref();
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(at(
                vs.bounds.span(),
                format!("bounds [{lo}, {hi}] must be finite with lower < upper"),
            ));
        }
        let unit = base.display_units().length;
        let max = crate::limits::MAX_LENGTH * unit.from_si();
        if lo.abs().max(hi.abs()) > max {
            return Err(at(
                vs.bounds.span(),
                crate::limits::exceeded(
                    "a design bound",
                    format!("{:e} {}", lo.abs().max(hi.abs()), unit.symbol()),
                    format!("{max:e} {} (1000 km)", unit.symbol()),
                ),
            ));
        }
        variables.push(DesignVariable {
            name,
            link,
            field,
            bounds: [lo, hi],
        });
    }
    if objective
        .terms
        .iter()
        .any(|(t, _)| *t == ObjectiveTerm::Paper)
        && !(variables.len() == 2 && variables.iter().all(|v| v.field == VariableField::A))
    {
        let span = spec.objective.as_ref().map_or(0..0, |o| o.span());
        return Err(at(span, "objective \"paper\" (eq. 1) is written for two link lengths: give exactly two variables with field = \"a\" (x1 upper arm, x2 forearm)".into()));
    }
    let min_coverage = match spec.constraints.as_ref().and_then(|c| c.coverage.as_ref()) {
        None => 1.0,
        Some(c) if (0.0..=1.0).contains(c.get_ref()) => *c.get_ref(),
        Some(c) => {
            return Err(at(
                c.span(),
                format!("coverage is a fraction in [0, 1], got {}", c.get_ref()),
            ));
        }
    };
    // Steps between 1 um and the length limit, in the model's length unit.
    let unit = base.display_units().length;
    let (step_min, step_max) = (
        1e-6 * unit.from_si(),
        crate::limits::MAX_LENGTH * unit.from_si(),
    );
    let rounding_step = match &spec.rounding {
        None => None,
        Some(r)
            if r.step.get_ref().is_finite() && (step_min..=step_max).contains(r.step.get_ref()) =>
        {
            Some(*r.step.get_ref())
        }
        Some(r) => {
            return Err(at(
                r.step.span(),
                format!(
                    "rounding step must be between {step_min:e} and {step_max:e} {} (1 um to 1000 km), got {:e}",
                    unit.symbol(),
                    r.step.get_ref()
                ),
            ));
        }
    };
    let int = |v: &Option<Spanned<i64>>,
               lo: i64,
               hi: i64,
               what: &str|
     -> Result<Option<i64>, DesignError> {
        match v {
            None => Ok(None),
            Some(x) if (lo..=hi).contains(x.get_ref()) => Ok(Some(*x.get_ref())),
            Some(x) => Err(at(
                x.span(),
                format!("{what} must be in {lo}..={hi}, got {}", x.get_ref()),
            )),
        }
    };
    let mut solver = SolverOptions::default();
    if let Some(s) = &spec.solver {
        if let Some(g) = int(&s.grid, 2, 1001, "solver grid")? {
            solver.grid = g as usize;
        }
        if let Some(m) = &s.min_step {
            if !(m.get_ref().is_finite() && (step_min..=step_max).contains(m.get_ref())) {
                return Err(at(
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
        if let Some(e) = int(&s.max_evaluations, 1, 10_000_000, "solver max_evaluations")? {
            solver.max_evaluations = e as usize;
        }
        if let Some(seed) = int(&s.seed, 0, i64::MAX, "solver seed")? {
            solver.seed = seed as u64;
        }
    }
    // The coarse grid must fit the evaluation budget (1001 points over 3 variables is
    // 1e9 designs): the error points at `grid`, else `max_evaluations`, else the last
    // variable.
    if let Err(message) =
        super::optimize::coarse_grid_points(solver.grid, variables.len(), solver.max_evaluations)
    {
        let s = spec.solver.as_ref();
        let span = s
            .and_then(|s| s.grid.as_ref().or(s.max_evaluations.as_ref()))
            .map(|g| g.span())
            .or_else(|| spec.variables.last().map(|v| v.span()));
        return Err(at(span.unwrap_or(0..0), message));
    }
    let mut workspace = WorkspaceOptions {
        samples: 200_000,
        section_cells: 200,
        voxel_cells: 64,
        seed: solver.seed,
    };
    if let Some(w) = &spec.workspace {
        if let Some(n) = int(&w.samples, 1, 1_000_000_000, "workspace samples")? {
            workspace.samples = n as u64;
        }
        if let Some(n) = int(&w.section_cells, 4, 8192, "workspace section_cells")? {
            workspace.section_cells = n as usize;
        }
        if let Some(n) = int(&w.voxel_cells, 4, 1024, "workspace voxel_cells")? {
            workspace.voxel_cells = n as usize;
        }
    }
    Ok(Study {
        file: file.to_string(),
        model_name,
        base,
        objective,
        zone,
        variables,
        min_coverage,
        rounding_step,
        solver,
        workspace,
        spec: model_spec,
        model_text,
        model_file,
    })
}

impl Study {
    /// The design variables' values in the model as written (model length unit).
    pub fn initial_values(&self) -> Vec<f64> {
        let ls = self.base.display_units().length.from_si();
        let table = self
            .base
            .dh_given()
            .expect("a study's model is a D-H model file");
        self.variables
            .iter()
            .map(|v| match (v.field, v.link) {
                (VariableField::A, Some(k)) => table.rows()[k].a() * ls,
                (VariableField::D, Some(k)) => table.rows()[k].d() * ls,
                _ => table.world_from_base().translation.z * ls,
            })
            .collect()
    }

    /// `x1 = 300, x2 = 250` for reports.
    pub fn describe(&self, x: &[f64]) -> String {
        self.variables
            .iter()
            .zip(x)
            .map(|(v, x)| format!("{} = {x}", v.name))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The model with the design variables set to `x` (model length unit): the spec is
    /// edited and compiled again (models are immutable).
    pub fn model_at(&self, x: &[f64]) -> Result<Model, DesignError> {
        let mut spec = self.spec.clone();
        let Some(robot) = spec.robot.as_mut().map(Spanned::get_mut) else {
            return Err(DesignError::Model(ModelError::Invalid {
                file: self.file.clone(),
                pos: SourcePos { line: 1, column: 1 },
                message: "the study's model has no [robot] section".into(),
            }));
        };
        for (v, &value) in self.variables.iter().zip(x) {
            match (v.field, v.link) {
                (VariableField::BaseZ, _) => {
                    let base = robot.base.get_or_insert_with(|| {
                        Spanned::new(
                            0..0,
                            FrameSpec {
                                translation: None,
                                rpy: None,
                            },
                        )
                    });
                    let t = base
                        .get_mut()
                        .translation
                        .get_or_insert_with(|| Spanned::new(0..0, [0.0; 3]));
                    let span = t.span();
                    let mut xyz = *t.get_ref();
                    xyz[2] = value;
                    *t = Spanned::new(span, xyz);
                }
                (field, Some(k)) => {
                    let link = robot.links[k].get_mut();
                    let slot = if field == VariableField::A {
                        &mut link.a
                    } else {
                        &mut link.d
                    };
                    let span = slot.as_ref().map_or(0..0, |s| s.span());
                    *slot = Some(Spanned::new(span, value));
                }
                (_, None) => unreachable!("checked at load: a and d variables have a link"),
            }
        }
        compile(&spec, &self.model_text, &self.model_file).map_err(|source| {
            DesignError::InvalidDesign {
                design: self.describe(x),
                source,
            }
        })
    }
}
