//! The `[[variables]]` of a scenario study: what each one sets (checked against the
//! arm and the task), its unit, and the values it may take.
use std::ops::Range;

use toml::Spanned;

use super::arm::ArmSource;
use super::spec::{CodesignSpec, VariableSpec};
use super::variable::{
    BaseField, DhField, Domain, OriginField, Quantity, Variable, VariableTarget,
};
use crate::design::DesignError;
use crate::design::study_source::StudySource as Src;
use crate::pick::PickTask;

/// `[[variables]]`: at least one, names unique, no two setting the same value.
pub(super) fn parse_variables(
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
        let name =
            src.variable_name(&v.get_ref().name, |n| variables.iter().any(|d| d.name == n))?;
        let entry = Entry::new(src, v)?;
        let (target, quantity, to_si, unit) = entry.target(arm, task)?;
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
        if target == VariableTarget::StopSpacing {
            check_stop_count(src, v, &task.scenario.platform_stops, bounds[0] * to_si)?;
        }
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

/// The platform stops a `stop_spacing` variable makes at its smallest step (SI) stay
/// within [`MAX_PLATFORM_STOPS`](crate::limits::MAX_PLATFORM_STOPS).
fn check_stop_count(
    src: &Src,
    v: &Spanned<VariableSpec>,
    stops: &[f64],
    smallest: f64,
) -> Result<(), DesignError> {
    let span = (stops[stops.len() - 1] - stops[0]).abs();
    let count = (span / smallest).ceil() + 1.0;
    let max = crate::limits::MAX_PLATFORM_STOPS;
    if count > max as f64 {
        let at = v.get_ref().bounds.as_ref().map_or(v.span(), |b| b.span());
        return Err(src.at(
            at,
            crate::limits::exceeded(
                "the platform stops at the smallest step",
                format!("{count:.0}"),
                max,
            ),
        ));
    }
    Ok(())
}

/// A target with its quantity, its unit's factor to SI and symbol.
type Target = (VariableTarget, Quantity, f64, String);

/// One `[[variables]]` entry being read, its kind decided.
struct Entry<'a> {
    src: &'a Src<'a>,
    v: &'a Spanned<VariableSpec>,
    kind: String,
    kind_span: Range<usize>,
}

impl<'a> Entry<'a> {
    /// The entry with its kind: `kind`, else `link` with `link =`, `joint` with `joint =`.
    fn new(src: &'a Src<'a>, v: &'a Spanned<VariableSpec>) -> Result<Self, DesignError> {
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
        Ok(Self {
            src,
            v,
            kind,
            kind_span,
        })
    }

    fn spec(&self) -> &VariableSpec {
        self.v.get_ref()
    }

    /// The index of `field` among `choices`.
    fn field(&self, choices: &[&str]) -> Result<usize, DesignError> {
        let Some(f) = &self.spec().field else {
            return Err(self.src.at(
                self.v.span(),
                format!(
                    "a `{}` variable needs `field` ({})",
                    self.kind,
                    quoted(choices)
                ),
            ));
        };
        choices
            .iter()
            .position(|c| c == f.get_ref())
            .ok_or_else(|| {
                self.src.at(
                    f.span(),
                    format!(
                        "unknown field `{}` of a `{}` variable (expected {})",
                        crate::text::excerpt(f.get_ref()),
                        self.kind,
                        quoted(choices)
                    ),
                )
            })
    }

    /// An error when the entry gives `link` (`joint`) and its kind takes none.
    fn takes_no(&self, link: bool, joint: bool) -> Result<(), DesignError> {
        let vs = self.spec();
        let given = [
            (link, "link", vs.link.as_ref().map(|l| l.span())),
            (joint, "joint", vs.joint.as_ref().map(|j| j.span())),
        ];
        for (checked, what, span) in given {
            if let (true, Some(span)) = (checked, span) {
                return Err(self.src.at(
                    span,
                    format!("a `{}` variable takes no `{what}`", self.kind),
                ));
            }
        }
        Ok(())
    }

    /// What the entry sets, checked against the arm and the task.
    fn target(&self, arm: &ArmSource, task: &PickTask) -> Result<Target, DesignError> {
        match self.kind.as_str() {
            "link" => self.link_target(arm, task),
            "joint" => self.joint_target(arm, task),
            "base" => self.base_target(task),
            "speed_scale" | "acceleration_scale" => self.scale_target(task),
            "stop_spacing" => self.stop_spacing_target(task),
            other => Err(self.src.at(self.kind_span.clone(), format!("unknown variable kind `{}` (expected \"link\", \"joint\", \"base\", \"speed_scale\", \"acceleration_scale\" or \"stop_spacing\")", crate::text::excerpt(other)))),
        }
    }

    /// A D-H field of a TOML arm's row (model units).
    fn link_target(&self, arm: &ArmSource, task: &PickTask) -> Result<Target, DesignError> {
        self.takes_no(false, true)?;
        let name = task.model.name();
        if arm.is_urdf() {
            return Err(self.src.at(self.kind_span.clone(), format!("the arm `{name}` is a URDF: vary its joints' origins with `joint = NAME` and `field` (\"x\", \"y\", \"z\", \"roll\", \"pitch\", \"yaw\")")));
        }
        let Some(l) = &self.spec().link else {
            return Err(self.src.at(
                self.v.span(),
                "a `link` variable needs `link` (1-based D-H row)".into(),
            ));
        };
        let rows = task.model.dof() as i64;
        let k = *l.get_ref();
        if k < 1 || k > rows {
            return Err(self.src.at(
                l.span(),
                format!("link {k} is not a D-H row of `{name}` (1..={rows})"),
            ));
        }
        let f = self.field(&["a", "d", "alpha", "theta"])?;
        let field = [DhField::A, DhField::D, DhField::Alpha, DhField::Theta][f];
        let target = VariableTarget::Dh {
            link: k as usize - 1,
            field,
        };
        let units = task.model.display_units();
        Ok(if f < 2 {
            let u = units.length;
            (target, Quantity::Length, u.to_si(), u.symbol().to_string())
        } else {
            let u = units.angle;
            (target, Quantity::Angle, u.to_si(), u.symbol().to_string())
        })
    }

    /// A URDF joint's origin field (m, rad).
    fn joint_target(&self, arm: &ArmSource, task: &PickTask) -> Result<Target, DesignError> {
        self.takes_no(true, false)?;
        let Some(j) = &self.spec().joint else {
            return Err(self.src.at(
                self.v.span(),
                "a `joint` variable needs `joint` (a URDF joint's name)".into(),
            ));
        };
        if !arm.is_urdf() {
            return Err(self.src.at(j.span(), format!("the arm `{}` is a TOML model: vary its D-H rows with `link = N` and `field` (\"a\", \"d\", \"alpha\", \"theta\")", task.model.name())));
        }
        let joint = arm
            .urdf_joint(j.get_ref())
            .map_err(|why| self.src.at(j.span(), why))?;
        let f = self.field(&["x", "y", "z", "roll", "pitch", "yaw"])?;
        let field = [
            OriginField::X,
            OriginField::Y,
            OriginField::Z,
            OriginField::Roll,
            OriginField::Pitch,
            OriginField::Yaw,
        ][f];
        let target = VariableTarget::Origin { joint, field };
        Ok(if f < 3 {
            (target, Quantity::Length, 1.0, "m".to_string())
        } else {
            (target, Quantity::Angle, 1.0, "rad".to_string())
        })
    }

    /// The mounting in the task's world (scenario units).
    fn base_target(&self, task: &PickTask) -> Result<Target, DesignError> {
        self.takes_no(true, true)?;
        let f = self.field(&["x", "y", "z", "yaw"])?;
        if f == 0 && !task.scenario.platform_stops.is_empty() {
            let span = self
                .spec()
                .field
                .as_ref()
                .map_or(self.v.span(), |f| f.span());
            return Err(self.src.at(span, "the scenario's [platform] stops set the base's x at every stop: vary them with `kind = \"stop_spacing\"`, not the base's x".into()));
        }
        let target =
            VariableTarget::Base([BaseField::X, BaseField::Y, BaseField::Z, BaseField::Yaw][f]);
        let s = &task.scenario;
        Ok(if f < 3 {
            let u = s.length_unit;
            (target, Quantity::Length, u.to_si(), u.symbol().to_string())
        } else {
            let u = s.angle_unit;
            (target, Quantity::Angle, u.to_si(), u.symbol().to_string())
        })
    }

    /// A factor on one joint's (or every joint's) velocity or acceleration limit.
    fn scale_target(&self, task: &PickTask) -> Result<Target, DesignError> {
        self.takes_no(true, false)?;
        if let Some(f) = &self.spec().field {
            return Err(self.src.at(f.span(), format!("a `{}` variable takes no `field` (`joint = NAME` scales one joint, none scales all)", self.kind)));
        }
        let model = &task.model;
        let joint = match &self.spec().joint {
            None => None,
            Some(j) => Some(
                model
                    .joints()
                    .iter()
                    .position(|mj| mj.name() == j.get_ref())
                    .ok_or_else(|| {
                        let names: Vec<&str> = model.joints().iter().map(|j| j.name()).collect();
                        self.src.at(
                            j.span(),
                            format!(
                                "the arm `{}` has no joint named `{}` (its joints: {})",
                                model.name(),
                                crate::text::excerpt(j.get_ref()),
                                names.join(", ")
                            ),
                        )
                    })?,
            ),
        };
        let target = if self.kind == "speed_scale" {
            VariableTarget::SpeedScale(joint)
        } else {
            VariableTarget::AccelerationScale(joint)
        };
        Ok((target, Quantity::Factor, 1.0, "1".to_string()))
    }

    /// The platform's step (scenario length unit).
    fn stop_spacing_target(&self, task: &PickTask) -> Result<Target, DesignError> {
        self.takes_no(true, true)?;
        let s = &task.scenario;
        if s.platform_stops.len() < 2 {
            return Err(self.src.at(self.kind_span.clone(), "a `stop_spacing` variable needs a scenario whose [platform] has at least two stops (the stops then run from the first one every `step` until the last one is reached or passed)".into()));
        }
        let u = s.length_unit;
        Ok((
            VariableTarget::StopSpacing,
            Quantity::Length,
            u.to_si(),
            u.symbol().to_string(),
        ))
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

/// How large (and how small) a variable's values may be: lengths and angles within the
/// length limit in the file's unit, factors up to 1e6; scales and steps at least
/// [`MIN_RATE`](crate::limits::MIN_RATE).
struct ValueRange {
    max: f64,
    positive: bool,
    kind: &'static str,
}

impl ValueRange {
    fn of(target: &VariableTarget, to_si: f64) -> Self {
        let scale = matches!(
            target,
            VariableTarget::SpeedScale(_) | VariableTarget::AccelerationScale(_)
        );
        Self {
            max: if scale {
                1e6
            } else {
                crate::limits::MAX_LENGTH / to_si
            },
            positive: scale || matches!(target, VariableTarget::StopSpacing),
            kind: target.kind(),
        }
    }

    fn check(&self, src: &Src, x: f64, span: Range<usize>) -> Result<(), DesignError> {
        if !x.is_finite() || x.abs() > self.max {
            return Err(src.at(span, format!("{x:e} is not a finite value within the limit of {:e} (see the README's Limits section)", self.max)));
        }
        if self.positive && x < crate::limits::MIN_RATE {
            return Err(src.at(
                span,
                format!(
                    "a {} is at least {:e}, got {x}",
                    self.kind,
                    crate::limits::MIN_RATE
                ),
            ));
        }
        Ok(())
    }
}

/// A variable's bounds and domain: `bounds` (with an optional `step`) or `values`.
fn parse_domain(
    src: &Src,
    v: &Spanned<VariableSpec>,
    target: &VariableTarget,
    to_si: f64,
) -> Result<([f64; 2], Domain), DesignError> {
    let vs = v.get_ref();
    let range = ValueRange::of(target, to_si);
    match (&vs.values, &vs.bounds) {
        (Some(values), _) => listed_domain(src, vs, values, &range),
        (None, Some(b)) => bounded_domain(src, vs, b, &range),
        (None, None) => Err(src.at(
            v.span(),
            format!(
                "variable `{}` needs `bounds = [lower, upper]` or `values = [...]`",
                vs.name.get_ref().trim()
            ),
        )),
    }
}

/// `values = [...]`: sorted, each once; the bounds are their range.
fn listed_domain(
    src: &Src,
    vs: &VariableSpec,
    values: &Spanned<Vec<f64>>,
    range: &ValueRange,
) -> Result<([f64; 2], Domain), DesignError> {
    if let Some(s) = &vs.step {
        return Err(src.at(s.span(), "give `values` or `step`, not both".into()));
    }
    if let Some(b) = &vs.bounds {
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
        range.check(src, x, values.span())?;
    }
    list.sort_by(f64::total_cmp);
    list.dedup();
    Ok(([list[0], list[list.len() - 1]], Domain::Values(list)))
}

/// `bounds = [lower, upper]` with an optional `step` within their width.
fn bounded_domain(
    src: &Src,
    vs: &VariableSpec,
    b: &Spanned<[f64; 2]>,
    range: &ValueRange,
) -> Result<([f64; 2], Domain), DesignError> {
    let [lo, hi] = *b.get_ref();
    range.check(src, lo, b.span())?;
    range.check(src, hi, b.span())?;
    if lo >= hi {
        return Err(src.at(
            b.span(),
            format!("bounds [{lo}, {hi}] must have lower < upper"),
        ));
    }
    let domain = match &vs.step {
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
