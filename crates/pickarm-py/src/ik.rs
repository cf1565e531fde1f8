//! `Model.ik` and `Model.ik_report`: the request from their Python arguments, the solve
//! with the GIL released, and the solution list `ik` returns.
use nalgebra::Vector3;
use numpy::PyArray1;
use pickarm_core::kinematics::ik::{
    IkAnswer, IkError, IkMethod, IkOptions, IkRequest, OrientationGoal, Redundancy, Selection,
    solve_ik,
};
use pickarm_core::kinematics::{IkReport, describe_ik_error, ik_report};
use pickarm_core::model::Model;
use pickarm_core::spatial::rotation_from_rpy;
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::arrays;
use crate::convert::{report_to_dict, report_to_py};
use crate::errors::{guarded, pickarm_error, unreachable, value_error};

/// The request of `ik` / `ik_report`: the arrays parsed (finite, of their length);
/// everything else is checked by [`IkRequest::validate`] when it is solved, as for
/// the CLI.
#[allow(clippy::too_many_arguments)]
pub fn ik_request(
    py: Python<'_>,
    model: &Model,
    position: &Bound<'_, PyAny>,
    approach: Option<&Bound<'_, PyAny>>,
    rpy: Option<&Bound<'_, PyAny>>,
    pitch: Option<f64>,
    start: Option<&Bound<'_, PyAny>>,
    select: &str,
    weights: Option<&Bound<'_, PyAny>>,
    default_speed: f64,
    method: &str,
    seed: u64,
    approach_tolerance: f64,
    redundant: Option<f64>,
    redundant_samples: Option<usize>,
    turns: bool,
) -> PyResult<IkRequest> {
    let dof = model.dof();
    let position = arrays::finite_vector(py, position, 3, "position")?;
    let orientation = orientation_goal(py, approach, rpy, pitch)?;
    let from = match start {
        Some(s) => arrays::finite_vector(py, s, dof, "start")?,
        None => model.zero_configuration(),
    };
    let weights = match weights {
        None => None,
        Some(w) => Some(arrays::finite_vector(py, w, dof, "weights")?),
    };
    let selection = selection_rule(select, weights, default_speed)?;
    let method = ik_method(method)?;
    let redundancy = redundancy(redundant, redundant_samples)?;
    Ok(IkRequest {
        tolerance: approach_tolerance,
        from,
        method,
        selection,
        options: IkOptions {
            seed,
            ..IkOptions::default()
        },
        redundancy,
        turns,
        ..IkRequest::new(model, Vector3::from_column_slice(&position), orientation)
    })
}

/// The orientation goal of at most one of `approach` (gripper z axis), `pitch` and
/// `rpy`; none is position only.
fn orientation_goal(
    py: Python<'_>,
    approach: Option<&Bound<'_, PyAny>>,
    rpy: Option<&Bound<'_, PyAny>>,
    pitch: Option<f64>,
) -> PyResult<OrientationGoal> {
    let given = [approach.is_some(), rpy.is_some(), pitch.is_some()];
    if given.iter().filter(|g| **g).count() > 1 {
        return Err(value_error(
            "give at most one of approach, rpy and pitch".to_string(),
        ));
    }
    Ok(if let Some(a) = approach {
        OrientationGoal::Approach(Vector3::from_column_slice(&arrays::finite_vector(
            py, a, 3, "approach",
        )?))
    } else if let Some(p) = pitch {
        OrientationGoal::Pitch(p)
    } else if let Some(r) = rpy {
        let r = arrays::finite_vector(py, r, 3, "rpy")?;
        OrientationGoal::Rotation(rotation_from_rpy([r[0], r[1], r[2]]))
    } else {
        OrientationGoal::Free
    })
}

/// `select="nearest"` (with optional joint `weights`) or `"shortest"` (timed at
/// `default_speed` for joints without a speed limit).
fn selection_rule(
    select: &str,
    weights: Option<Vec<f64>>,
    default_speed: f64,
) -> PyResult<Selection> {
    match select {
        "nearest" => Ok(Selection::Nearest(weights)),
        "shortest" if weights.is_some() => Err(value_error(
            "weights: the weights are for select=\"nearest\"",
        )),
        "shortest" => Ok(Selection::Shortest(default_speed)),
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

/// The redundant joint's handling: fixed at `redundant`, or `redundant_samples` values
/// tried (at most one of them).
fn redundancy(
    redundant: Option<f64>,
    redundant_samples: Option<usize>,
) -> PyResult<Option<Redundancy>> {
    match (redundant, redundant_samples) {
        (Some(_), Some(_)) => Err(value_error(
            "give at most one of redundant and redundant_samples",
        )),
        (Some(v), None) => Ok(Some(Redundancy::Fixed(v))),
        (None, Some(n)) => Ok(Some(Redundancy::Sampled(n))),
        (None, None) => Ok(None),
    }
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
    if let Err(IkError::ZeroApproach) = &result {
        return Err(value_error("approach: the vector has zero length"));
    }
    if let Err(e) = &result {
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
