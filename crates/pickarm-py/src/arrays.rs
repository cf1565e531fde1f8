//! Array arguments: anything numpy turns into float64 (arrays, lists, tuples, scalars),
//! checked for shape with errors that name the argument; and array results.
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pickarm_core::spatial::Pose;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyAny;

use crate::errors::value_error;

static ASCONTIGUOUS: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// `obj` as a C-contiguous float64 array, without a copy when it already is one.
/// Errors: `ValueError` naming `name` (`None`, strings, ragged lists, non-numbers).
pub fn float_array<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if obj.is_none() {
        return Err(value_error(format!(
            "{name}: expected an array of numbers, got None"
        )));
    }
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        if a.is_c_contiguous() {
            return a
                .try_readonly()
                .map_err(|e| value_error(format!("{name}: {e}")));
        }
    }
    if obj.is_instance_of::<pyo3::types::PyString>() || obj.is_instance_of::<pyo3::types::PyBytes>()
    {
        return Err(value_error(format!(
            "{name}: expected an array of numbers, got a string"
        )));
    }
    // numpy.asarray(obj, dtype=float64, order="C"): keeps the number of dimensions
    // (unlike ascontiguousarray, which makes a scalar 1-D). Read first as it is, so that
    // complex values (whose imaginary part the conversion would drop with a mere
    // warning) and objects are refused, not silently changed.
    let asarray = ASCONTIGUOUS.import(py, "numpy", "asarray")?;
    let plain = asarray.call1((obj,)).map_err(|e| {
        value_error(format!(
            "{name}: cannot be read as an array of numbers ({e})"
        ))
    })?;
    let kind: String = plain
        .getattr("dtype")
        .and_then(|d| d.getattr("kind"))
        .and_then(|k| k.extract())
        .unwrap_or_default();
    match kind.as_str() {
        "b" | "i" | "u" | "f" => {}
        "c" => {
            return Err(value_error(format!(
                "{name}: complex values are not joint values or lengths (give real numbers)"
            )));
        }
        other => {
            return Err(value_error(format!(
                "{name}: expected an array of numbers, got dtype kind `{other}`"
            )));
        }
    }
    let kwargs = pyo3::types::PyDict::new(py);
    kwargs.set_item("dtype", "float64")?;
    kwargs.set_item("order", "C")?;
    let converted = asarray.call((plain,), Some(&kwargs)).map_err(|e| {
        value_error(format!(
            "{name}: cannot be read as an array of numbers ({e})"
        ))
    })?;
    let a = converted
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| value_error(format!("{name}: cannot be read as an array of float64")))?;
    a.try_readonly()
        .map_err(|e| value_error(format!("{name}: {e}")))
}

/// The shape as numpy prints it: `(4,)`, `(10, 3)`.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A 1-D argument of exactly `n` values.
pub fn vector(py: Python<'_>, obj: &Bound<'_, PyAny>, n: usize, name: &str) -> PyResult<Vec<f64>> {
    let a = float_array(py, obj, name)?;
    if a.shape() != [n] {
        return Err(value_error(format!(
            "{name}: expected shape ({n},), got {}",
            shape_text(a.shape())
        )));
    }
    Ok(a.as_slice()
        .map_err(|e| value_error(format!("{name}: {e}")))?
        .to_vec())
}

/// A 1-D argument of exactly `n` finite values.
pub fn finite_vector(
    py: Python<'_>,
    obj: &Bound<'_, PyAny>,
    n: usize,
    name: &str,
) -> PyResult<Vec<f64>> {
    let v = vector(py, obj, n, name)?;
    if let Some((i, x)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
        return Err(value_error(format!(
            "{name}: value {i} is not a finite number ({x})"
        )));
    }
    Ok(v)
}

/// A 1-D argument of any length.
pub fn any_vector(py: Python<'_>, obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let a = float_array(py, obj, name)?;
    if a.ndim() != 1 {
        return Err(value_error(format!(
            "{name}: expected a 1-D array, got shape {}",
            shape_text(a.shape())
        )));
    }
    Ok(a.as_slice()
        .map_err(|e| value_error(format!("{name}: {e}")))?
        .to_vec())
}

/// A flat row-major buffer as an array of `shape`, without a copy.
pub fn array_from<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, data).reshape(shape)?.into_any())
}

/// A pose's 4 x 4 matrix, row by row.
pub fn push_pose(out: &mut Vec<f64>, pose: &Pose) {
    for row in pose.to_rows(1.0) {
        out.extend_from_slice(&row);
    }
}
