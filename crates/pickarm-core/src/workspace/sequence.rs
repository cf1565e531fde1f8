//! Deterministic low-discrepancy sampling of the joint space.
//!
//! The sequence is Roberts' R_d additive recurrence (M. Roberts, "The unreasonable
//! effectiveness of quasirandom sequences", 2018), a Kronecker sequence
//! `u_n = frac(s + n * alpha)` with `alpha_j = phi_d^-(j+1)` and `phi_d` the positive root
//! of `x^(d+1) = x + 1`. Its discrepancy is `O(log(N)^d / N)` like Halton's, but each
//! coordinate costs one integer addition: it is computed in 64-bit fixed point
//! (`u = (s + n * A) mod 2^64`), so it is exact, index-addressable (sample `n` can be
//! regenerated alone) and identical across platforms. The seed picks the shift `s`
//! (a Cranley-Patterson rotation), which keeps the low discrepancy.
use super::error::WorkspaceError;
use crate::model::{JointKind, Model};
use crate::rng::SplitMix64;

/// Joint-space sampler of a model: one low-discrepancy point per sample index, mapped
/// into each joint's range (revolute joints without limits, or with a range wider than a
/// turn, are sampled over one turn).
#[derive(Debug, Clone, PartialEq)]
pub struct JointSampler {
    lower: Vec<f64>,
    width: Vec<f64>,
    step: Vec<u64>,
    shift: Vec<u64>,
}

const TO_UNIT: f64 = 1.0 / (1u64 << 53) as f64;

impl JointSampler {
    /// A sampler for `model`'s joints, shifted by `seed`.
    ///
    /// Errors: [`WorkspaceError::UnboundedJoint`] for a prismatic joint without limits.
    pub fn new(model: &Model, seed: u64) -> Result<Self, WorkspaceError> {
        let n = model.dof();
        let mut lower = Vec::with_capacity(n);
        let mut width = Vec::with_capacity(n);
        for j in model.joints() {
            let [lo, hi] = j.limits();
            let (lo, hi) = match j.kind() {
                JointKind::Revolute => {
                    let tau = std::f64::consts::TAU;
                    if lo.is_finite() && hi.is_finite() {
                        (lo, hi.min(lo + tau))
                    } else if lo.is_finite() {
                        (lo, lo + tau)
                    } else if hi.is_finite() {
                        (hi - tau, hi)
                    } else {
                        (-std::f64::consts::PI, std::f64::consts::PI)
                    }
                }
                JointKind::Prismatic => {
                    if !(lo.is_finite() && hi.is_finite()) {
                        return Err(WorkspaceError::UnboundedJoint {
                            joint: j.name().to_string(),
                        });
                    }
                    (lo, hi)
                }
            };
            lower.push(lo);
            width.push(hi - lo);
        }
        let phi = crate::rng::plastic_root(n);
        let mut step = Vec::with_capacity(n);
        let mut a = 1.0;
        for _ in 0..n {
            a /= phi;
            step.push((a * 18_446_744_073_709_551_616.0) as u64);
        }
        let mut rng = SplitMix64::new(seed);
        let shift = (0..n).map(|_| rng.next_u64()).collect();
        Ok(Self {
            lower,
            width,
            step,
            shift,
        })
    }

    /// Number of joints.
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// The sampled range of joint `i`: `[lower, lower + width]` (rad or m).
    pub fn range(&self, i: usize) -> [f64; 2] {
        [self.lower[i], self.lower[i] + self.width[i]]
    }

    /// Writes sample `index` into `q` (`q.len() == dim()`).
    pub fn sample(&self, index: u64, q: &mut [f64]) {
        for (k, qk) in q.iter_mut().enumerate() {
            let u = self.shift[k].wrapping_add(index.wrapping_mul(self.step[k]));
            *qk = self.lower[k] + self.width[k] * ((u >> 11) as f64 * TO_UNIT);
        }
    }

    /// The fixed-point state of sample `index`, for [`JointSampler::advance`].
    pub(crate) fn state(&self, index: u64, state: &mut [u64]) {
        for (k, s) in state.iter_mut().enumerate() {
            *s = self.shift[k].wrapping_add(index.wrapping_mul(self.step[k]));
        }
    }

    /// Joint values of four consecutive samples (lanes) from `state`, then moves `state`
    /// four indices on. `q[k]` holds joint k; the same values as four [`Self::advance`].
    #[inline(always)]
    pub(crate) fn advance4(&self, state: &mut [u64], q: &mut [wide::f64x4]) {
        for k in 0..state.len() {
            let mut lanes = [0.0; 4];
            let mut u = state[k];
            for lane in &mut lanes {
                *lane = self.lower[k] + self.width[k] * ((u >> 11) as f64 * TO_UNIT);
                u = u.wrapping_add(self.step[k]);
            }
            q[k] = wide::f64x4::new(lanes);
            state[k] = u;
        }
    }

    /// Joint values of `state`, then moves `state` to the next index.
    #[inline(always)]
    pub(crate) fn advance(&self, state: &mut [u64], q: &mut [f64]) {
        for k in 0..state.len() {
            let u = state[k];
            q[k] = self.lower[k] + self.width[k] * ((u >> 11) as f64 * TO_UNIT);
            state[k] = u.wrapping_add(self.step[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_are_golden_and_plastic() {
        assert!((crate::rng::plastic_root(1) - 1.618_033_988_749_895).abs() < 1e-14);
        assert!((crate::rng::plastic_root(2) - 1.324_717_957_244_746).abs() < 1e-14);
    }

    #[test]
    fn samples_are_in_range_and_index_addressable() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        let s = JointSampler::new(&model, 3).unwrap();
        let mut q = [0.0; 4];
        let mut q2 = [0.0; 4];
        let mut st = [0u64; 4];
        s.state(1000, &mut st);
        for i in 1000..2000 {
            s.advance(&mut st, &mut q);
            s.sample(i, &mut q2);
            assert_eq!(q, q2);
            for (k, j) in model.joints().iter().enumerate() {
                assert!(j.within_limits(q[k]));
            }
        }
    }

    #[test]
    fn one_dimensional_sequence_is_evenly_spread() {
        // Every one of 100 equal bins gets 10 +- 2 of the first 1000 points.
        let model = crate::model::load_model_str(
            "name = \"r\"\n[units]\nlength = \"m\"\nangle = \"rad\"\n[robot]\n[[robot.links]]\nname = \"j\"\na = 1\nlimits = [0, 1]\n",
            "r.toml",
        )
        .unwrap();
        let s = JointSampler::new(&model, 9).unwrap();
        let mut bins = [0; 100];
        let mut q = [0.0];
        for i in 0..1000 {
            s.sample(i, &mut q);
            bins[(q[0] * 100.0) as usize] += 1;
        }
        assert!(bins.iter().all(|&b| (8..=12).contains(&b)), "{bins:?}");
    }
}
