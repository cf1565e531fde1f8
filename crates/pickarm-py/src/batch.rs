//! The arrays of `Model.fk_batch`: its `(n, dof)` configurations, refused past the batch
//! limit before a copy is made, and its `(n, 4, 4)` result (new, or the caller's
//! buffer).
use numpy::{PyArray3, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::arrays::{self, shape_text};
use crate::errors::value_error;

/// `qs` as a C-contiguous `(n, dof)` float64 array; more rows than one batch takes
/// ([`pickarm_core::values::check_batch`]) are refused before a copy is made.
pub fn configurations<'py>(
    py: Python<'py>,
    qs: &Bound<'py, PyAny>,
    dof: usize,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if let Ok(rows) = qs
        .getattr("shape")
        .and_then(|s| s.get_item(0))
        .and_then(|n| n.extract::<usize>())
    {
        pickarm_core::values::check_batch(rows).map_err(|e| value_error(format!("qs: {e}")))?;
    }
    let qa = arrays::float_array(py, qs, "qs")?;
    let shape = qa.shape();
    if shape.len() != 2 || shape[1] != dof {
        return Err(value_error(format!(
            "qs: expected shape (n, {dof}), got {}",
            shape_text(shape)
        )));
    }
    Ok(qa)
}

/// The `(n, 4, 4)` array the poses are written into: a new one, or `out` when it is a
/// C-contiguous float64 array of that shape.
pub fn pose_output<'py>(
    py: Python<'py>,
    out: Option<&Bound<'py, PyAny>>,
    n: usize,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let Some(o) = out else {
        return Ok(PyArray3::<f64>::zeros(py, [n, 4, 4], false));
    };
    let a = o.cast::<PyArray3<f64>>().map_err(|_| {
        value_error(format!(
            "out: expected a float64 numpy array of shape ({n}, 4, 4)"
        ))
    })?;
    if a.shape() != [n, 4, 4] {
        return Err(value_error(format!(
            "out: expected shape ({n}, 4, 4), got {}",
            shape_text(a.shape())
        )));
    }
    // A Fortran-ordered (or strided) array would be written in the wrong order: the
    // poses go in row-major memory.
    if !a.is_c_contiguous() {
        return Err(value_error(
            "out: expected a C-contiguous array (numpy.empty((n, 4, 4)), not order=\"F\" or a slice)",
        ));
    }
    Ok(a.clone())
}
