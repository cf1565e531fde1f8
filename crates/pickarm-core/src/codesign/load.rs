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
use std::ops::Range;
use std::path::Path;

use toml::Spanned;

use super::arm::ArmSource;
use super::metric::{DesignObjective, METRICS, Metric, MetricConstraint, Sense};
use super::spec::{CodesignSpec, ConstraintSpec, ObjectiveSpec, SearchSpec, VariableSpec};
use super::study::{CodesignStudy, SearchMethod, SearchSettings};
use super::task::TaskSource;
use super::variable::{
    BaseField, DhField, Domain, OriginField, Quantity, Variable, VariableTarget,
};
use crate::design::DesignError;
use crate::model::{ModelError, SourcePos, read_model_text};
use crate::pick::scenario::builtin::builtin_scenario_source;
use crate::pick::scenario::parse::{read_spec, scenario_from_spec};
use crate::pick::{PickTask, compile_pick_task};
use crate::workspace::{WorkspaceOptions, compile_zone};

/// Default designs per generation.
pub const DEFAULT_POPULATION: usize = 40;
/// Default generations.
pub const DEFAULT_GENERATIONS: usize = 25;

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

/// The study text being read: where its errors point.
struct Src<'a> {
    text: &'a str,
    file: &'a str,
}

impl Src<'_> {
    fn at(&self, span: Range<usize>, message: String) -> DesignError {
        DesignError::Model(ModelError::Invalid {
            file: self.file.to_string(),
            pos: SourcePos::from_offset(self.text, span.start),
            message,
        })
    }

    /// An optional integer in `lo..=hi`.
    fn int_in(
        &self,
        v: Option<&Spanned<i64>>,
        lo: i64,
        hi: i64,
        what: &str,
    ) -> Result<Option<i64>, DesignError> {
        match v {
            None => Ok(None),
            Some(x) if (lo..=hi).contains(x.get_ref()) => Ok(Some(*x.get_ref())),
            Some(x) => Err(self.at(
                x.span(),
                format!("{what} must be in {lo}..={hi}, got {}", x.get_ref()),
            )),
        }
    }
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

/// `[[variables]]`: at least one, names unique.
fn parse_variables(
    src: &Src,
    spec: &CodesignSpec,
    arm: &ArmSource,
    task: &PickTask,
) -> Result<Vec<Variable>, DesignError> {
    if spec.variables.is_empty() {
        return Err(src.at(
            spec.scenario.span(),
            "a study needs at least one [[variables]] entry".into(),
        ));
    }
    let mut variables: Vec<Variable> = Vec::new();
    for v in &spec.variables {
        let vs = v.get_ref();
        let name = vs.name.get_ref().trim().to_string();
        if name.is_empty() || variables.iter().any(|d| d.name == name) {
            return Err(src.at(
                vs.name.span(),
                format!(
                    "variable name `{}` is empty or repeated",
                    crate::text::excerpt(&name)
                ),
            ));
        }
        if let Some(p) = crate::text::name_problem(&name) {
            return Err(src.at(vs.name.span(), format!("the variable name {p}")));
        }
        let (target, quantity, to_si, unit) = parse_target(src, v, arm, task)?;
        if let Some(earlier) = variables.iter().find(|e| e.target == target) {
            return Err(src.at(
                v.span(),
                format!(
                    "variable `{name}` sets the same value as `{}`",
                    earlier.name
                ),
            ));
        }
        let (bounds, domain) = parse_domain(src, v, &target, to_si)?;
        variables.push(Variable {
            name,
            target,
            bounds,
            domain,
            quantity,
            to_si,
            unit,
        });
    }
    Ok(variables)
}

/// A variable's target with its quantity, its unit's factor to SI and symbol.
fn parse_target(
    src: &Src,
    v: &Spanned<VariableSpec>,
    arm: &ArmSource,
    task: &PickTask,
) -> Result<(VariableTarget, Quantity, f64, String), DesignError> {
    let vs = v.get_ref();
    let kind = match (&vs.kind, &vs.link, &vs.joint) {
        (Some(k), _, _) => k.get_ref().clone(),
        (None, Some(_), _) => "link".to_string(),
        (None, None, Some(_)) => "joint".to_string(),
        (None, None, None) => {
            return Err(src.at(v.span(), "a variable needs `kind` (\"link\", \"joint\", \"base\", \"speed_scale\", \"acceleration_scale\", \"stop_spacing\"), or `link` / `joint` with a `field`".into()));
        }
    };
    let kind_span = vs.kind.as_ref().map_or(v.span(), |k| k.span());
    let field = |choices: &[&str]| -> Result<(usize, Range<usize>), DesignError> {
        let Some(f) = &vs.field else {
            return Err(src.at(
                v.span(),
                format!("a `{kind}` variable needs `field` ({})", quoted(choices)),
            ));
        };
        choices
            .iter()
            .position(|c| c == f.get_ref())
            .map(|k| (k, f.span()))
            .ok_or_else(|| {
                src.at(
                    f.span(),
                    format!(
                        "unknown field `{}` of a `{kind}` variable (expected {})",
                        f.get_ref(),
                        quoted(choices)
                    ),
                )
            })
    };
    let model_units = task.model.display_units();
    let s = &task.scenario;
    let no_extra = |what: &str, given: Option<Range<usize>>| match given {
        Some(span) => Err(src.at(span, format!("a `{kind}` variable takes no `{what}`"))),
        None => Ok(()),
    };
    let link_span = vs.link.as_ref().map(|l| l.span());
    let joint_span = vs.joint.as_ref().map(|j| j.span());
    match kind.as_str() {
        "link" => {
            no_extra("joint", joint_span)?;
            if arm.is_urdf() {
                return Err(src.at(kind_span, format!("the arm `{}` is a URDF: vary its joints' origins with `joint = NAME` and `field` (\"x\", \"y\", \"z\", \"roll\", \"pitch\", \"yaw\")", task.model.name())));
            }
            let Some(l) = &vs.link else {
                return Err(src.at(v.span(), "a `link` variable needs `link` (1-based D-H row)".into()));
            };
            let rows = task.model.dof() as i64;
            let k = *l.get_ref();
            if k < 1 || k > rows {
                return Err(src.at(
                    l.span(),
                    format!("link {k} is not a D-H row of `{}` (1..={rows})", task.model.name()),
                ));
            }
            let (f, _) = field(&["a", "d", "alpha", "theta"])?;
            let dh = [DhField::A, DhField::D, DhField::Alpha, DhField::Theta][f];
            let target = VariableTarget::Dh { link: k as usize - 1, field: dh };
            Ok(if f < 2 {
                (target, Quantity::Length, model_units.length.to_si(), model_units.length.symbol().to_string())
            } else {
                (target, Quantity::Angle, model_units.angle.to_si(), model_units.angle.symbol().to_string())
            })
        }
        "joint" => {
            no_extra("link", link_span)?;
            let Some(j) = &vs.joint else {
                return Err(src.at(v.span(), "a `joint` variable needs `joint` (a URDF joint's name)".into()));
            };
            if !arm.is_urdf() {
                return Err(src.at(j.span(), format!("the arm `{}` is a TOML model: vary its D-H rows with `link = N` and `field` (\"a\", \"d\", \"alpha\", \"theta\")", task.model.name())));
            }
            let Some(index) = arm.urdf_joint(j.get_ref()) else {
                return Err(src.at(j.span(), format!("the URDF has no joint named `{}`", crate::text::excerpt(j.get_ref()))));
            };
            let (f, _) = field(&["x", "y", "z", "roll", "pitch", "yaw"])?;
            let of = [OriginField::X, OriginField::Y, OriginField::Z, OriginField::Roll, OriginField::Pitch, OriginField::Yaw][f];
            let target = VariableTarget::Origin { joint: index, field: of };
            Ok(if f < 3 {
                (target, Quantity::Length, 1.0, "m".to_string())
            } else {
                (target, Quantity::Angle, 1.0, "rad".to_string())
            })
        }
        "base" => {
            no_extra("link", link_span)?;
            no_extra("joint", joint_span)?;
            let (f, _) = field(&["x", "y", "z", "yaw"])?;
            let b = [BaseField::X, BaseField::Y, BaseField::Z, BaseField::Yaw][f];
            Ok(if f < 3 {
                (VariableTarget::Base(b), Quantity::Length, s.length_unit.to_si(), s.length_unit.symbol().to_string())
            } else {
                (VariableTarget::Base(b), Quantity::Angle, s.angle_unit.to_si(), s.angle_unit.symbol().to_string())
            })
        }
        "speed_scale" | "acceleration_scale" => {
            no_extra("link", link_span)?;
            if let Some(f) = &vs.field {
                return Err(src.at(f.span(), format!("a `{kind}` variable takes no `field` (`joint = NAME` scales one joint, none scales all)")));
            }
            let joint = match &vs.joint {
                None => None,
                Some(j) => Some(
                    task.model
                        .joints()
                        .iter()
                        .position(|mj| mj.name() == j.get_ref())
                        .ok_or_else(|| {
                            src.at(j.span(), format!("the arm `{}` has no joint named `{}` (its joints: {})", task.model.name(), crate::text::excerpt(j.get_ref()), task.model.joints().iter().map(|j| j.name()).collect::<Vec<_>>().join(", ")))
                        })?,
                ),
            };
            let target = if kind == "speed_scale" {
                VariableTarget::SpeedScale(joint)
            } else {
                VariableTarget::AccelerationScale(joint)
            };
            Ok((target, Quantity::Factor, 1.0, "1".to_string()))
        }
        "stop_spacing" => {
            no_extra("link", link_span)?;
            no_extra("joint", joint_span)?;
            if s.platform_stops.len() < 2 {
                return Err(src.at(kind_span, "a `stop_spacing` variable needs a scenario whose [platform] has at least two stops (the first and the last are kept; the step between is varied)".into()));
            }
            Ok((VariableTarget::StopSpacing, Quantity::Length, s.length_unit.to_si(), s.length_unit.symbol().to_string()))
        }
        other => Err(src.at(kind_span, format!("unknown variable kind `{other}` (expected \"link\", \"joint\", \"base\", \"speed_scale\", \"acceleration_scale\" or \"stop_spacing\")"))),
    }
}

/// `"a", "d"` for messages.
fn quoted(choices: &[&str]) -> String {
    choices
        .iter()
        .map(|c| format!("\"{c}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A variable's bounds and domain: `bounds` (with an optional `step`) or `values`.
fn parse_domain(
    src: &Src,
    v: &Spanned<VariableSpec>,
    target: &VariableTarget,
    to_si: f64,
) -> Result<([f64; 2], Domain), DesignError> {
    let vs = v.get_ref();
    let positive = matches!(
        target,
        VariableTarget::SpeedScale(_)
            | VariableTarget::AccelerationScale(_)
            | VariableTarget::StopSpacing
    );
    let max = if matches!(
        target,
        VariableTarget::SpeedScale(_) | VariableTarget::AccelerationScale(_)
    ) {
        1e6
    } else {
        crate::limits::MAX_LENGTH / to_si
    };
    let check = |x: f64, span: Range<usize>| -> Result<(), DesignError> {
        if !x.is_finite() || x.abs() > max {
            return Err(src.at(span, format!("{x:e} is not a finite value within the limit of {max:e} (see the README's Limits section)")));
        }
        if positive && x < crate::limits::MIN_RATE {
            return Err(src.at(
                span,
                format!(
                    "a {} is at least {:e}, got {x}",
                    target.kind(),
                    crate::limits::MIN_RATE
                ),
            ));
        }
        Ok(())
    };
    match (&vs.values, &vs.bounds, &vs.step) {
        (Some(values), bounds, step) => {
            if let Some(s) = step {
                return Err(src.at(s.span(), "give `values` or `step`, not both".into()));
            }
            if let Some(b) = bounds {
                return Err(src.at(
                    b.span(),
                    "give `values` or `bounds`, not both (the values' range is the bounds)".into(),
                ));
            }
            let mut list = values.get_ref().clone();
            if list.is_empty() {
                return Err(src.at(values.span(), "`values` is empty".into()));
            }
            for &x in &list {
                check(x, values.span())?;
            }
            list.sort_by(f64::total_cmp);
            list.dedup();
            Ok(([list[0], list[list.len() - 1]], Domain::Values(list)))
        }
        (None, Some(b), step) => {
            let [lo, hi] = *b.get_ref();
            check(lo, b.span())?;
            check(hi, b.span())?;
            if lo >= hi {
                return Err(src.at(
                    b.span(),
                    format!("bounds [{lo}, {hi}] must have lower < upper"),
                ));
            }
            let domain = match step {
                None => Domain::Continuous,
                Some(s) => {
                    let st = *s.get_ref();
                    if !(st > 0.0 && st <= hi - lo) {
                        return Err(src.at(
                            s.span(),
                            format!(
                                "step must be above 0 and at most the bounds' width {}, got {st}",
                                hi - lo
                            ),
                        ));
                    }
                    Domain::Step(st)
                }
            };
            Ok(([lo, hi], domain))
        }
        (None, None, _) => Err(src.at(
            v.span(),
            format!(
                "variable `{}` needs `bounds = [lower, upper]` or `values = [...]`",
                vs.name.get_ref().trim()
            ),
        )),
    }
}

/// A metric named in an objective or constraint, usable with this study's variables.
fn parse_metric(
    src: &Src,
    m: &Spanned<String>,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Metric, DesignError> {
    let metric = Metric::parse(m.get_ref()).ok_or_else(|| {
        src.at(
            m.span(),
            format!(
                "unknown metric `{}` (expected one of {})",
                crate::text::excerpt(m.get_ref()),
                METRICS
                    .iter()
                    .map(|m| m.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })?;
    if metric == Metric::Coverage && spec.zone.is_none() {
        return Err(src.at(
            m.span(),
            "metric `coverage` needs a [zone] in the study (the required zone, as in zone studies)"
                .into(),
        ));
    }
    if metric == Metric::ReachSum && !variables.iter().any(Variable::is_arm_length) {
        return Err(src.at(m.span(), "metric `reach_sum` is the sum of the varied arm lengths: give a variable of a D-H `a`/`d` or a URDF origin x/y/z".into()));
    }
    Ok(metric)
}

/// `[[objectives]]`: at least one, each metric once.
fn parse_objectives(
    src: &Src,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Vec<DesignObjective>, DesignError> {
    if spec.objectives.is_empty() {
        return Err(src.at(
            spec.scenario.span(),
            "a scenario study needs at least one [[objectives]] entry (metric, sense)".into(),
        ));
    }
    let mut out: Vec<DesignObjective> = Vec::new();
    for o in &spec.objectives {
        let ObjectiveSpec {
            metric,
            sense,
            reference,
        } = o.get_ref();
        let m = parse_metric(src, metric, spec, variables)?;
        if out.iter().any(|e| e.metric == m) {
            return Err(src.at(
                metric.span(),
                format!("metric `{}` is already an objective", m.name()),
            ));
        }
        let sense_value = match sense.get_ref().as_str() {
            "min" => Sense::Min,
            "max" => Sense::Max,
            other => {
                return Err(src.at(
                    sense.span(),
                    format!(
                        "unknown sense `{}` (expected \"min\" or \"max\")",
                        crate::text::excerpt(other)
                    ),
                ));
            }
        };
        out.push(DesignObjective {
            metric: m,
            sense: sense_value,
            unit: m.unit(),
            reference: reference.as_ref().map(|r| *r.get_ref()),
        });
    }
    Ok(out)
}

/// `[[constraints]]`: a metric with `min` and / or `max`.
fn parse_constraints(
    src: &Src,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Vec<MetricConstraint>, DesignError> {
    let mut out = Vec::new();
    for c in &spec.constraints {
        let ConstraintSpec { metric, min, max } = c.get_ref();
        let m = parse_metric(src, metric, spec, variables)?;
        let (lo, hi) = (
            min.as_ref().map(|v| *v.get_ref()),
            max.as_ref().map(|v| *v.get_ref()),
        );
        match (lo, hi) {
            (None, None) => {
                return Err(src.at(
                    c.span(),
                    format!("constraint on `{}` needs `min` or `max`", m.name()),
                ));
            }
            (Some(a), Some(b)) if a > b => {
                return Err(src.at(
                    c.span(),
                    format!("constraint on `{}`: min {a} is above max {b}", m.name()),
                ));
            }
            _ => {}
        }
        out.push(MetricConstraint {
            metric: m,
            min: lo,
            max: hi,
            unit: m.unit(),
        });
    }
    Ok(out)
}

/// `[search]`: method, population, generations, seed, budget.
fn parse_search(src: &Src, s: Option<&Spanned<SearchSpec>>) -> Result<SearchSettings, DesignError> {
    let s = s.map(|s| s.get_ref());
    if let Some(m) = s.and_then(|s| s.method.as_ref()) {
        if m.get_ref() != "nsga2" {
            return Err(src.at(
                m.span(),
                format!(
                    "unknown search method `{}` (expected \"nsga2\")",
                    crate::text::excerpt(m.get_ref())
                ),
            ));
        }
    }
    let population = src
        .int_in(
            s.and_then(|s| s.population.as_ref()),
            4,
            crate::limits::MAX_POPULATION as i64,
            "search population",
        )?
        .map_or(DEFAULT_POPULATION, |v| v as usize);
    let generations = src
        .int_in(
            s.and_then(|s| s.generations.as_ref()),
            0,
            crate::limits::MAX_GENERATIONS as i64,
            "search generations",
        )?
        .map_or(DEFAULT_GENERATIONS, |v| v as usize);
    let seed = src
        .int_in(s.and_then(|s| s.seed.as_ref()), 0, i64::MAX, "search seed")?
        .map_or(crate::rng::DEFAULT_SEED, |v| v as u64);
    let full = population
        .saturating_mul(generations + 1)
        .min(crate::limits::MAX_DESIGN_EVALUATIONS);
    let max_evaluations = src
        .int_in(
            s.and_then(|s| s.max_evaluations.as_ref()),
            1,
            crate::limits::MAX_DESIGN_EVALUATIONS as i64,
            "search max_evaluations",
        )?
        .map_or(full, |v| v as usize);
    Ok(SearchSettings {
        method: SearchMethod::Nsga2,
        population,
        generations,
        seed,
        max_evaluations,
    })
}

/// `[workspace]`: the sampling of the `volume` metric (seeded as the search).
fn parse_workspace(
    src: &Src,
    spec: &CodesignSpec,
    seed: u64,
) -> Result<WorkspaceOptions, DesignError> {
    let mut options = WorkspaceOptions {
        samples: 200_000,
        section_cells: 200,
        voxel_cells: 64,
        seed,
    };
    if let Some(w) = &spec.workspace {
        let w = w.get_ref();
        if let Some(n) = src.int_in(
            w.samples.as_ref(),
            1,
            crate::limits::MAX_SAMPLES as i64,
            "workspace samples",
        )? {
            options.samples = n as u64;
        }
        if let Some(n) = src.int_in(
            w.voxel_cells.as_ref(),
            4,
            crate::limits::MAX_VOXEL_CELLS as i64,
            "workspace voxel_cells",
        )? {
            options.voxel_cells = n as usize;
        }
    }
    Ok(options)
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
