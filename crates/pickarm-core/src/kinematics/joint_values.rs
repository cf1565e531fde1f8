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
