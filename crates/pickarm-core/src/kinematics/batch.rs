//! Forward kinematics of many configurations at once: row-major joint arrays in,
//! row-major poses or positions out, in parallel (rayon) over chunks, with no allocation
//! per configuration. What the Python `Model.fk_batch` and sampling studies call.
use rayon::prelude::*;

use super::fk::gripper_pose;
use crate::model::Model;

/// Configurations per parallel task (large enough that scheduling costs nothing).
const CHUNK: usize = 512;

/// Why a batch call refuses its arrays.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BatchError {
    /// `qs` is not a whole number of configurations.
    #[error("the joint array has {len} values, not a multiple of the {dof} joints")]
    RaggedJoints {
        /// Values given.
        len: usize,
        /// Joints of the model.
        dof: usize,
    },
    /// A joint value is not finite or beyond [`crate::limits::MAX_ANGLE`] rad /
    /// [`crate::limits::MAX_LENGTH`] m.
    #[error("configuration {row}, joint `{joint}`: the value {reason}")]
    BadJointValue {
        /// Configuration (0-based row).
        row: usize,
        /// The joint's name.
        joint: String,
        /// What is wrong.
        reason: String,
    },
    /// More configurations than [`crate::limits::MAX_BATCH`].
    #[error(
        "{n} configurations: {}",
        crate::limits::exceeded("a batch", n, crate::limits::MAX_BATCH)
    )]
    TooMany {
        /// Configurations given.
        n: usize,
    },
    /// The output has the wrong length.
    #[error("the output has {got} values, expected {expected} ({n} configurations x {per})")]
    OutputLength {
        /// Values in the output.
        got: usize,
        /// Values needed.
        expected: usize,
        /// Configurations.
        n: usize,
        /// Values per configuration.
        per: usize,
    },
}

fn check(model: &Model, qs: &[f64], out: &[f64], per: usize) -> Result<usize, BatchError> {
    let dof = model.dof();
    if dof == 0 || qs.len() % dof != 0 {
        return Err(BatchError::RaggedJoints { len: qs.len(), dof });
    }
    let n = qs.len() / dof;
    if n > crate::limits::MAX_BATCH {
        return Err(BatchError::TooMany { n });
    }
    for (row, q) in qs.chunks_exact(dof).enumerate() {
        if let Err((k, reason)) = super::joint_values::joint_value_problem(model, q) {
            return Err(BatchError::BadJointValue {
                row,
                joint: model.joints()[k].name().to_string(),
                reason,
            });
        }
    }
    if out.len() != n * per {
        return Err(BatchError::OutputLength {
            got: out.len(),
            expected: n * per,
            n,
            per,
        });
    }
    Ok(n)
}

/// Gripper poses of `n` configurations: `qs` is `n x dof` row-major (rad / m), `out`
/// receives `n` homogeneous 4 x 4 matrices `world_from_gripper`, each row-major
/// (16 values). Returns `n`. Each pose is [`gripper_pose`]'s, bit for bit.
///
/// ```
/// use pickarm_core::kinematics::{fk_batch, gripper_pose};
/// let model = pickarm_core::model::builtin_model("eggplant").unwrap();
/// let qs = [0.1, 0.2, -0.3, 0.4, 0.0, 0.5, -1.0, 0.2];
/// let mut out = vec![0.0; 2 * 16];
/// assert_eq!(fk_batch(&model, &qs, &mut out).unwrap(), 2);
/// let p = gripper_pose(&model, &qs[4..]).translation;
/// assert_eq!([out[16 + 3], out[16 + 7], out[16 + 11]], [p.x, p.y, p.z]);
/// ```
pub fn fk_batch(model: &Model, qs: &[f64], out: &mut [f64]) -> Result<usize, BatchError> {
    let n = check(model, qs, out, 16)?;
    let dof = model.dof();
    out.par_chunks_mut(CHUNK * 16)
        .zip(qs.par_chunks(CHUNK * dof))
        .for_each(|(o, q)| {
            for (m, qk) in o.chunks_exact_mut(16).zip(q.chunks_exact(dof)) {
                let pose = gripper_pose(model, qk);
                let (r, t) = (&pose.rotation, &pose.translation);
                for i in 0..3 {
                    m[4 * i] = r[(i, 0)];
                    m[4 * i + 1] = r[(i, 1)];
                    m[4 * i + 2] = r[(i, 2)];
                    m[4 * i + 3] = t[i];
                }
                m[12..16].copy_from_slice(&[0.0, 0.0, 0.0, 1.0]);
            }
        });
    Ok(n)
}

/// Gripper centres of `n` configurations: `qs` is `n x dof` row-major, `out` receives
/// `n x 3` (m). Returns `n`.
pub fn gripper_positions_batch(
    model: &Model,
    qs: &[f64],
    out: &mut [f64],
) -> Result<usize, BatchError> {
    let n = check(model, qs, out, 3)?;
    let dof = model.dof();
    out.par_chunks_mut(CHUNK * 3)
        .zip(qs.par_chunks(CHUNK * dof))
        .for_each(|(o, q)| {
            for (p, qk) in o.chunks_exact_mut(3).zip(q.chunks_exact(dof)) {
                let t = gripper_pose(model, qk).translation;
                p.copy_from_slice(&[t.x, t.y, t.z]);
            }
        });
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_equal_single_calls_and_refuse_bad_shapes() {
        let model = crate::model::builtin_model("puma560").unwrap();
        let mut rng = crate::rng::SplitMix64::new(3);
        let n = 1500; // three chunks, the last one partial
        let qs: Vec<f64> = (0..n * 6).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let mut poses = vec![0.0; n * 16];
        let mut points = vec![0.0; n * 3];
        assert_eq!(fk_batch(&model, &qs, &mut poses).unwrap(), n);
        assert_eq!(
            gripper_positions_batch(&model, &qs, &mut points).unwrap(),
            n
        );
        for k in [0, 511, 512, 1499] {
            let p = gripper_pose(&model, &qs[6 * k..6 * k + 6]);
            let m = &poses[16 * k..16 * k + 16];
            for i in 0..3 {
                for j in 0..3 {
                    assert_eq!(m[4 * i + j], p.rotation[(i, j)]);
                }
                assert_eq!(m[4 * i + 3], p.translation[i]);
                assert_eq!(points[3 * k + i], p.translation[i]);
            }
            assert_eq!(&m[12..], &[0.0, 0.0, 0.0, 1.0]);
        }
        assert!(matches!(
            fk_batch(&model, &qs[..7], &mut poses),
            Err(BatchError::RaggedJoints { .. })
        ));
        assert!(matches!(
            fk_batch(&model, &qs, &mut poses[..16]),
            Err(BatchError::OutputLength { .. })
        ));
    }
}
