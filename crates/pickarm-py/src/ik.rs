//! `Model.ik` and `Model.ik_report`: the request from their Python arguments, the solve
//! with the GIL released, and the solution list `ik` returns.
use nalgebra::Vector3;
use numpy::PyArray1;
use pickarm_core::kinematics::ik::{
    IkAnswer, IkError, IkMethod, IkOptions, IkRequest, OrientationGoal, OrientationKind,
    Redundancy, Selection, SelectionRule, solve_ik,
};
use pickarm_core::kinematics::{IkReport, describe_ik_error, ik_report};
use pickarm_core::model::Model;
use pickarm_core::spatial::rotation_from_rpy;
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::arrays;
use crate::convert::{report_to_dict, report_to_py};
use crate::errors::{guarded, pickarm_error, unreachable, value_error};

/// The arguments `ik` and `ik_report` share, as Python gave them.
pub struct IkArgs<'a, 'py> {
    /// Gripper centre (m, world).
    pub position: &'a Bound<'py, PyAny>,
    /// Approach direction (gripper z axis, world).
    pub approach: Option<&'a Bound<'py, PyAny>>,
    /// Full orientation, roll, pitch, yaw (rad).
    pub rpy: Option<&'a Bound<'py, PyAny>>,
    /// Approach pitch above the horizontal (rad).
    pub pitch: Option<f64>,
    /// Current configuration (default zeros).
    pub start: Option<&'a Bound<'py, PyAny>>,
    /// `"nearest"` or `"shortest"`.
    pub select: &'a str,
    /// Joint weights of `nearest`.
    pub weights: Option<&'a Bound<'py, PyAny>>,
    /// Speed of the joints without a limit, for `shortest`.
    pub default_speed: f64,
    /// `"auto"`, `"analytic"` or `"numeric"`.
    pub method: &'a str,
    /// Seed of the numeric solver's restarts.
    pub seed: u64,
    /// Half-angle of the approach cone (rad).
    pub approach_tolerance: f64,
    /// 7-DOF arms: the redundant joint's value.
    pub redundant: Option<f64>,
    /// 7-DOF arms: how many values of the redundant joint to try.
    pub redundant_samples: Option<usize>,
    /// List whole-turn copies too.
    pub turns: bool,
}

/// The request of `ik` / `ik_report`: the arrays parsed (finite, of their length), the
/// combinations checked by the core ([`OrientationKind::of`], [`Selection::with_rule`],
/// [`Redundancy::of`]); everything else is checked by [`IkRequest::validate`] when it
/// is solved, as for the CLI.
pub fn ik_request(py: Python<'_>, model: &Model, args: &IkArgs<'_, '_>) -> PyResult<IkRequest> {
    let dof = model.dof();
    let position = arrays::finite_vector(py, args.position, 3, "position")?;
    let orientation = orientation_goal(py, args)?;
    let from = match args.start {
        Some(s) => arrays::finite_vector(py, s, dof, "start")?,
        None => model.zero_configuration(),
    };
    let weights = match args.weights {
        None => None,
        Some(w) => Some(arrays::finite_vector(py, w, dof, "weights")?),
    };
    let rule = selection_rule(args.select)?;
    let selection = Selection::with_rule(rule, weights, args.default_speed)
        .map_err(|_| value_error("weights: the weights are for select=\"nearest\""))?;
    let method = ik_method(args.method)?;
    let redundancy = Redundancy::of(args.redundant, args.redundant_samples)
        .map_err(|_| value_error("give at most one of redundant and redundant_samples"))?;
    Ok(IkRequest {
        tolerance: args.approach_tolerance,
        from,
        method,
        selection,
        options: IkOptions {
            seed: args.seed,
            ..IkOptions::default()
        },
        redundancy,
        turns: args.turns,
        ..IkRequest::new(model, Vector3::from_column_slice(&position), orientation)
    })
}

/// The orientation goal of at most one of `approach` (gripper z axis), `pitch` and
/// `rpy`; none is position only.
fn orientation_goal(py: Python<'_>, args: &IkArgs<'_, '_>) -> PyResult<OrientationGoal> {
    let kind = OrientationKind::of(
        args.approach.is_some(),
        args.pitch.is_some(),
        args.rpy.is_some(),
    )
    .map_err(|_| value_error("give at most one of approach, rpy and pitch"))?;
    Ok(match (kind, args.approach, args.pitch, args.rpy) {
        (OrientationKind::Approach, Some(a), _, _) => OrientationGoal::Approach(
            Vector3::from_column_slice(&arrays::finite_vector(py, a, 3, "approach")?),
        ),
        (OrientationKind::Pitch, _, Some(p), _) => OrientationGoal::Pitch(p),
        (OrientationKind::Rotation, _, _, Some(r)) => {
            let r = arrays::finite_vector(py, r, 3, "rpy")?;
            OrientationGoal::Rotation(rotation_from_rpy([r[0], r[1], r[2]]))
        }
        _ => OrientationGoal::Free,
    })
}

/// `select="nearest"` or `"shortest"`.
fn selection_rule(select: &str) -> PyResult<SelectionRule> {
    match select {
        "nearest" => Ok(SelectionRule::Nearest),
        "shortest" => Ok(SelectionRule::Shortest),
        other => Err(value_error(format!(
            "select: expected \"nearest\" or \"shortest\", got {other:?}"
        ))),
    }
}

/// `method="auto"`, `"analytic"` or `"numeric"`.
fn ik_method(method: &str) -> PyResult<IkMethod> {
    match method {
        "auto" => Ok(IkMethod::Auto),
        "analytic" => Ok(IkMethod::Analytic),
        "numeric" => Ok(IkMethod::Numeric),
        other => Err(value_error(format!(
            "method: expected \"auto\", \"analytic\" or \"numeric\", got {other:?}"
        ))),
    }
}

/// The request of `args` solved ([`ik_request`], [`solve`]): what `ik` and `ik_report`
/// both answer from.
pub fn solve_args(
    py: Python<'_>,
    model: &Model,
    args: &IkArgs<'_, '_>,
) -> PyResult<(Result<IkAnswer, IkError>, IkReport)> {
    solve(py, model, &ik_request(py, model, args)?)
}

/// Solves, releasing the GIL; a malformed request (wrong joint count, a closed form
/// asked of an arm outside its family, a zero approach) is a `ValueError`.
pub fn solve(
    py: Python<'_>,
    model: &Model,
    request: &IkRequest,
) -> PyResult<(Result<IkAnswer, IkError>, IkReport)> {
    let (result, report) = py
        .detach(|| {
            guarded(|| {
                let result = solve_ik(model, request);
                let report = ik_report(model, request, &result);
                (result, report)
            })
        })
        .map_err(pickarm_error)?;
    if let Err(e) = &result {
        if let Some((argument, problem)) = e.argument_problem() {
            return Err(value_error(format!("{argument}: {problem}")));
        }
        if e.is_request_error() {
            return Err(value_error(e.to_string()));
        }
    }
    Ok((result, report))
}

/// `ik`'s answer: every solution's dictionary with its joints as an array and
/// `"chosen"` (only the chosen one unless `all`); `Unreachable`, carrying the report,
/// without a solution (or, unless `all`, without one within the joint limits).
pub fn solution_list<'py>(
    py: Python<'py>,
    model: &Model,
    result: &Result<IkAnswer, IkError>,
    report: &IkReport,
    all: bool,
) -> PyResult<Bound<'py, PyList>> {
    let answer = match result {
        Ok(a) => a,
        Err(e) => {
            let dict = report_to_py(py, report)?.unbind();
            return Err(unreachable(
                format!("no solution: {}", describe_ik_error(model, e)),
                dict,
            ));
        }
    };
    if !all && answer.chosen.is_none() {
        let dict = report_to_py(py, report)?.unbind();
        return Err(unreachable(
            format!(
                "no solution within the joint limits ({} found outside them)",
                answer.solutions.len()
            ),
            dict,
        ));
    }
    let list = PyList::empty(py);
    for (i, s) in report.solutions.iter().enumerate() {
        let chosen = report.chosen == Some(i);
        if !all && !chosen {
            continue;
        }
        let d = report_to_dict(py, s)?;
        d.set_item("joints", PyArray1::from_slice(py, &s.joints))?;
        d.set_item("chosen", chosen)?;
        list.append(d)?;
    }
    Ok(list)
}
