//! Library errors as Python exceptions, with the CLI's messages.
//!
//! The exception classes are defined in `pickarm/_errors.py` (so `ModelError` can be a
//! `PickarmError` and a `ValueError` at once):
//!
//! * `PickarmError(Exception)`: the base class; a run that failed (simulation did not
//!   converge, trajectory planning failed, an internal error).
//! * `ModelError(PickarmError, ValueError)`: a model, zone, study or scenario file (or
//!   name) that cannot be loaded; the message names the file, line and column.
//! * `Unreachable(PickarmError)`: inverse kinematics found no solution; `.report` is the
//!   `pickarm ik --json` dictionary.
//! * `ExprError(PickarmError, ValueError)`: an expression that does not parse or
//!   evaluate (the message has a caret under the expression).
//!
//! A message is the error's text as the CLI prints it after `error: ` (`{:#}` of its
//! `anyhow` error: the error, then each of its sources after `: `).
use pickarm_core::design::DesignError;
use pickarm_core::mbd::MbdError;
use pickarm_core::model::ModelError;
use pickarm_core::pick::PickError;
use pickarm_core::workspace::WorkspaceError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;

static PICKARM_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static MODEL_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static UNREACHABLE: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static EXPR_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// An exception of class `name` of `pickarm._errors`, built with `message` (and
/// `report`, when given); if the class cannot be found (the package is broken), a
/// `RuntimeError` saying so.
fn raise_with(
    cell: &'static PyOnceLock<Py<PyType>>,
    name: &str,
    message: String,
    report: Option<Py<PyAny>>,
) -> PyErr {
    Python::attach(|py| {
        let class = match cell.import(py, "pickarm._errors", name) {
            Ok(c) => c,
            Err(e) => {
                return PyRuntimeError::new_err(format!(
                    "pickarm is not installed correctly (pickarm._errors.{name}: {e})"
                ));
            }
        };
        let made = match report {
            Some(r) => class.call1((message, r)),
            None => class.call1((message,)),
        };
        match made {
            Ok(instance) => PyErr::from_value(instance),
            Err(e) => e,
        }
    })
}

/// `PickarmError(message)`.
pub fn pickarm_error(message: impl Into<String>) -> PyErr {
    raise_with(&PICKARM_ERROR, "PickarmError", message.into(), None)
}

/// `ModelError(message)`.
pub fn model_error_message(message: impl Into<String>) -> PyErr {
    raise_with(&MODEL_ERROR, "ModelError", message.into(), None)
}

/// `ExprError(message)`.
pub fn expr_error(message: impl Into<String>) -> PyErr {
    raise_with(&EXPR_ERROR, "ExprError", message.into(), None)
}

/// `Unreachable(message, report)`: `report` becomes the exception's `.report`.
pub fn unreachable(message: String, report: Py<PyAny>) -> PyErr {
    raise_with(&UNREACHABLE, "Unreachable", message, Some(report))
}

/// `ValueError(message)`.
pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// The error and its sources, as `anyhow`'s `{:#}` prints them.
pub fn chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        text.push_str(": ");
        text.push_str(&c.to_string());
        cause = c.source();
    }
    text
}

/// A model-file error.
pub fn model_error(e: &ModelError) -> PyErr {
    model_error_message(chain(e))
}

/// A workspace error: a file or name is a `ModelError`, a bad option a `ValueError`.
pub fn workspace_error(e: &WorkspaceError) -> PyErr {
    match e {
        WorkspaceError::Model(_) | WorkspaceError::UnknownZone { .. } => {
            model_error_message(chain(e))
        }
        WorkspaceError::InvalidOption(_) => value_error(chain(e)),
        WorkspaceError::Interrupted => pickarm_error(chain(e)),
        WorkspaceError::UnboundedJoint { .. } => pickarm_error(chain(e)),
    }
}

/// A design-study error: the study or its model is a `ModelError`.
pub fn design_error(e: &DesignError) -> PyErr {
    match e {
        DesignError::Workspace(w) => workspace_error(w),
        DesignError::UnknownStudy { .. }
        | DesignError::InvalidDesign { .. }
        | DesignError::Model(_) => model_error_message(chain(e)),
        DesignError::Solver(_) => pickarm_error(chain(e)),
    }
}

/// A multibody error: the file is a `ModelError`, bad options a `ValueError`, a run that
/// failed a `PickarmError`.
pub fn mbd_error(e: &MbdError) -> PyErr {
    match e {
        MbdError::Model(_) => model_error_message(chain(e)),
        MbdError::Options(_) => value_error(chain(e)),
        _ => pickarm_error(chain(e)),
    }
}

/// A picking-task error: the scenario (or its arm) is a `ModelError`.
pub fn pick_error(e: &PickError) -> PyErr {
    match e {
        PickError::Input(_) => model_error_message(chain(e)),
        PickError::Trajectory(_) | PickError::NonFinite { .. } => pickarm_error(chain(e)),
    }
}

/// Runs `f`, turning a panic into an error message instead of unwinding into Python.
///
/// The library does not panic on any input the bindings pass it (they check shapes and
/// ranges first); this is the last line of defence, so a defect surfaces as a
/// `PickarmError` naming itself instead of aborting or raising `PanicException`.
pub fn guarded<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).map_err(|payload| {
        let what = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("unknown panic");
        format!("internal error in pickarm (please report it): {what}")
    })
}

/// Runs `f` ([`guarded`], without the GIL) on a worker thread while this thread looks
/// for Python signals every 50 ms: Ctrl-C during a long call raises `KeyboardInterrupt`
/// at once. `f` gets a flag that turns true then, for computations that can stop early
/// (their progress callbacks read it); others finish in the background of the join.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    f: impl FnOnce(&std::sync::atomic::AtomicBool) -> T + Send,
) -> PyResult<Result<T, String>> {
    use std::sync::atomic::{AtomicBool, Ordering};
    let stop = AtomicBool::new(false);
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| guarded(|| f(&stop)));
        loop {
            let finished = py.detach(|| {
                let until = std::time::Instant::now() + std::time::Duration::from_millis(50);
                while !worker.is_finished() && std::time::Instant::now() < until {
                    std::thread::sleep(std::time::Duration::from_millis(2));
                }
                worker.is_finished()
            });
            if finished {
                return Ok(worker
                    .join()
                    .unwrap_or_else(|_| Err("internal error in pickarm (worker thread)".into())));
            }
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                py.detach(|| {
                    let _ = worker.join();
                });
                return Err(e);
            }
        }
    })
}

/// [`guarded`] with the panic as a `PickarmError`.
pub fn guard<T>(f: impl FnOnce() -> T) -> PyResult<T> {
    guarded(f).map_err(pickarm_error)
}

/// Emits each load warning as a Python `UserWarning`.
pub fn emit_warnings(py: Python<'_>, warnings: &[String]) -> PyResult<()> {
    let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
    for w in warnings {
        let text = std::ffi::CString::new(w.replace('\0', " "))
            .map_err(|e| pickarm_error(e.to_string()))?;
        PyErr::warn(py, category.as_any(), &text, 1)?;
    }
    Ok(())
}
