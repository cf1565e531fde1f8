//! Library reports to Python objects, through the same JSON the CLI prints.
//!
//! Every dictionary this module returns is a library report type serialized with
//! `serde_json` (exactly as `pickarm ... --json` does) and then turned into Python
//! objects: objects become `dict`s (in the report's field order), arrays `list`s,
//! integers `int`, other numbers `float`, `null` `None`. So a binding dictionary equals
//! `json.loads` of the CLI's output, including the CLI's `null` for a non-finite number.
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::Serialize;
use serde_json::Value;

/// `value` as Python objects.
pub fn value_to_py<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    match value {
        Value::Null => Ok(py.None().into_bound(py)),
        Value::Bool(b) => b.into_bound_py_any(py),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_bound_py_any(py)
            } else if let Some(u) = n.as_u64() {
                u.into_bound_py_any(py)
            } else {
                // serde_json numbers are finite; `as_f64` is `Some` for every other one.
                n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)
            }
        }
        Value::String(s) => s.into_bound_py_any(py),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(value_to_py(py, item)?)?;
            }
            Ok(list.into_any())
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, value_to_py(py, v)?)?;
            }
            Ok(dict.into_any())
        }
    }
}

/// The JSON value of a report (what the CLI prints), or a `PickarmError` if it cannot
/// be serialized (it always can: reports hold only strings, numbers and containers).
pub fn to_json<T: Serialize>(report: &T) -> PyResult<Value> {
    serde_json::to_value(report)
        .map_err(|e| crate::errors::pickarm_error(format!("cannot serialize the report: {e}")))
}

/// A report as a Python dictionary (or whatever its JSON is).
pub fn report_to_py<'py, T: Serialize>(py: Python<'py>, report: &T) -> PyResult<Bound<'py, PyAny>> {
    value_to_py(py, &to_json(report)?)
}

/// A report as a Python `dict` (for reports that serialize to a JSON object).
pub fn report_to_dict<'py, T: Serialize>(
    py: Python<'py>,
    report: &T,
) -> PyResult<Bound<'py, PyDict>> {
    report_to_py(py, report)?
        .cast_into::<PyDict>()
        .map_err(|_| crate::errors::pickarm_error("the report is not a JSON object"))
}
