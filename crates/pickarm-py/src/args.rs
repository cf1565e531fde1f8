//! Text and small-vector arguments: paths and names, the URDF tool frame, the
//! workspace's approach.
use nalgebra::Vector3;
use pickarm_core::spatial::Pose;
use pickarm_core::workspace::Approach;
use pyo3::prelude::*;

use crate::arrays;
use crate::errors::value_error;

/// A path or name argument (`str` or `os.PathLike`) as text.
pub fn path_text(path: &std::path::Path, what: &str) -> PyResult<String> {
    path.to_str()
        .map(str::to_string)
        .ok_or_else(|| value_error(format!("{what}: the path is not valid UTF-8")))
}

/// `tool`: `x, y, z, roll, pitch, yaw` (m, rad), the gripper frame beyond the tip link.
pub fn tool_arg(py: Python<'_>, tool: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Pose>> {
    let Some(t) = tool else {
        return Ok(None);
    };
    let v = arrays::finite_vector(py, t, 6, "tool")?;
    Ok(Some(Pose::from_xyz_rpy(
        [v[0], v[1], v[2]],
        [v[3], v[4], v[5]],
    )))
}

/// `"horizontal"` (or `"radial"`), `"any"` or a 3-vector.
pub fn approach_arg(py: Python<'_>, a: &Bound<'_, PyAny>) -> PyResult<Approach> {
    if let Ok(s) = a.extract::<String>() {
        return Approach::named(&s).ok_or_else(|| {
            value_error(format!(
                "approach: expected \"horizontal\" (or \"radial\"), \"any\" or a 3-vector, got {s:?}"
            ))
        });
    }
    let v = Vector3::from_column_slice(&arrays::finite_vector(py, a, 3, "approach")?);
    Approach::along(&v).ok_or_else(|| value_error("approach: the vector is zero"))
}
