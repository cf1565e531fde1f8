//! Checks of joint vectors that every front end and kernel entry shares.
use super::ik::IkError;
use crate::model::Model;

/// The first joint value of `q` that no call should take, with why (a phrase that
/// follows the value's name: `is NaN, not a finite number`): not finite, or
/// beyond [`crate::limits::MAX_ANGLE`] rad (revolute) or [`crate::limits::MAX_LENGTH`]
/// m (prismatic). What every front end checks joint values with (the CLI's flags, the
/// Python arrays, batch calls).
pub fn joint_value_problem(model: &Model, q: &[f64]) -> Result<(), (usize, String)> {
    for (k, (j, &v)) in model.joints().iter().zip(q).enumerate() {
        let (max, unit) = match j.kind() {
            crate::model::JointKind::Revolute => (crate::limits::MAX_ANGLE, "rad"),
            crate::model::JointKind::Prismatic => (crate::limits::MAX_LENGTH, "m"),
        };
        if !v.is_finite() {
            return Err((k, format!("is {v}, not a finite number")));
        }
        if v.abs() > max {
            let text =
                crate::limits::exceeded("", format!("{v:e} {unit}"), format!("{max:e} {unit}"));
            return Err((k, text.trim_start().to_string()));
        }
    }
    Ok(())
}

/// Warnings for joint values about to be used as given (`q`, SI; `in_degrees[k]` whether
/// value `k` was written with a `d`): a revolute value written in radians beyond 2 pi
/// (the unit lint of `expr`: "30 rad (1719 deg): did you mean 30d?"), and a value
/// outside the joint's range. `label` names the values (`--joints`).
pub fn joint_value_warnings(
    model: &Model,
    q: &[f64],
    in_degrees: &[bool],
    label: &str,
) -> Vec<String> {
    let mut out = Vec::new();
    for (i, (j, &v)) in model.joints().iter().zip(q).enumerate() {
        let what = format!("{label} value {} ({})", i + 1, j.name());
        let bare = in_degrees.get(i).is_some_and(|d| !d);
        if j.kind() == crate::model::JointKind::Revolute && bare {
            if let Some(hint) = crate::expr::bare_angle_hint(v) {
                out.push(format!("{what}: {hint}"));
            }
        }
        let [lo, hi] = j.limits();
        if v < lo || v > hi {
            let units = model.display_units();
            out.push(format!(
                "{what} = {} is outside its range {}",
                units.joint_fixed(j.kind(), v),
                units.joint_range(j.kind(), j.limits())
            ));
        }
    }
    out
}

/// Checks that a joint vector has one value per joint.
pub(crate) fn check_len(model: &Model, q: &[f64]) -> Result<(), IkError> {
    if q.len() != model.dof() {
        return Err(IkError::WrongJointCount {
            expected: model.dof(),
            got: q.len(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::builtin_model;

    #[test]
    fn bare_big_angles_and_values_out_of_range_are_warned_of() {
        let model = builtin_model("eggplant").unwrap();
        let [_, hi] = model.joints()[1].limits();
        let q = [30.0, hi + 0.1, 0.0, 0.0];
        let w = joint_value_warnings(&model, &q, &[false, true, false, false], "--joints");
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w[0].starts_with("--joints value 1 ("), "{}", w[0]);
        assert!(w[0].contains("did you mean 30d?"), "{}", w[0]);
        assert!(w[1].starts_with("--joints value 1 (") && w[1].contains("is outside its range"));
        assert!(w[2].starts_with("--joints value 2 (") && w[2].contains("is outside its range"));
        // Written in degrees, the same 30 is only out of range.
        let w = joint_value_warnings(&model, &q, &[true, true, true, true], "--joints");
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(joint_value_warnings(&model, &[0.0; 4], &[false; 4], "q").is_empty());
    }
}
