//! Whether an arm is the seed paper's: a study adds the paper's captions, zone, design
//! study, picking row and the differences from the paper only for it.
use crate::model::Model;

/// Whether `model` and `mech` are the seed paper's eggplant arm: the same D-H table,
/// base, tool and ranges as the built-in `eggplant`, and the same mechanism (parts with
/// their masses, joints, drives), within 1e-9. Decided by structure, not by the name.
pub fn is_paper_model(model: &Model, mech: &crate::mbd::Mechanism) -> bool {
    let (Some(paper), Ok(paper_mech)) = (
        crate::model::builtin_model("eggplant"),
        crate::mbd::load_mechanism("eggplant"),
    ) else {
        return false;
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
    let pose_close = |a: &crate::spatial::Pose, b: &crate::spatial::Pose| {
        (a.translation - b.translation).norm() < 1e-9 && (a.rotation - b.rotation).norm() < 1e-9
    };
    let (Some(t), Some(p)) = (
        model.dh_given().or(model.dh()),
        paper.dh_given().or(paper.dh()),
    ) else {
        return false;
    };
    let same_robot = model.dof() == paper.dof()
        && t.convention() == p.convention()
        && t.rows().len() == p.rows().len()
        && t.rows().iter().zip(p.rows()).all(|(a, b)| {
            close(a.a(), b.a())
                && close(a.alpha(), b.alpha())
                && close(a.d(), b.d())
                && close(a.theta(), b.theta())
        })
        && pose_close(t.world_from_base(), p.world_from_base())
        && pose_close(t.last_from_gripper(), p.last_from_gripper())
        && model.joints().iter().zip(paper.joints()).all(|(a, b)| {
            a.kind() == b.kind()
                && close(a.limits()[0], b.limits()[0])
                && close(a.limits()[1], b.limits()[1])
        });
    if !same_robot {
        return false;
    }
    let parts_same = mech.parts().len() == paper_mech.parts().len()
        && mech.parts().iter().zip(paper_mech.parts()).all(|(a, b)| {
            let mass = match (a.mass(), b.mass()) {
                (Some(x), Some(y)) => close(x, y),
                (None, None) => true,
                _ => false,
            };
            mass && (a.cm() - b.cm()).norm() < 1e-9
        });
    let joints_same = mech.joints().len() == paper_mech.joints().len()
        && mech
            .joints()
            .iter()
            .zip(paper_mech.joints())
            .all(|(a, b)| a.kind() == b.kind());
    let motions_same = mech.motions().len() == paper_mech.motions().len()
        && mech
            .motions()
            .iter()
            .zip(paper_mech.motions())
            .all(|(a, b)| {
                a.joint().index() == b.joint().index()
                    && [0.0, 0.37, 1.1, 2.9, 4.4].iter().all(|&t| {
                        match (a.function().value(t), b.function().value(t)) {
                            (Ok(x), Ok(y)) => close(x, y),
                            _ => false,
                        }
                    })
            });
    parts_same && joints_same && motions_same
}
