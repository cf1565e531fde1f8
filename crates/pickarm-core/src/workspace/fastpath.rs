//! A position-only forward kinematics for the waist-shoulder-elbow-wrist family, used
//! by the sampler: four `sin_cos` of angle sums instead of four full frame updates.
//!
//! With standard D-H and alpha = (90, 0, 0, 90) deg, links 2-4 move in the plane of
//! frame 1 (axes `x1 = (C1, S1, 0)`, `y1 = z0`, `z1 = (S1, -C1, 0)`), and with the tool
//! offset `t` in frame 4 the gripper centre in frame 0 is
//! `o1 + R x1 + Z y1 + L z1` with
//! `R = a2 C2 + a3 C23 + (a4 + tx) C234 + tz S234`,
//! `Z = a2 S2 + a3 S23 + (a4 + tx) S234 - tz C234`, `L = d2 + d3 + d4 + ty`,
//! `o1 = (a1 C1, a1 S1, d1)`. It is checked against the general FK in the tests.
use nalgebra::Vector3;

use crate::model::{Convention, JointKind, Model};
use crate::spatial::{Pose, sin_cos};

/// Precomputed constants of a family arm.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FamilyFk {
    world_from_base: Pose,
    offsets: [f64; 4],
    a1: f64,
    d1: f64,
    a2: f64,
    a3: f64,
    w: f64,
    tz: f64,
    lateral: f64,
}

impl FamilyFk {
    /// The fast path for `model`, if it is in the family.
    pub(crate) fn new(model: &Model) -> Option<Self> {
        if model.dof() != 4 || model.convention() != Convention::Standard {
            return None;
        }
        let j = model.joints();
        if j.iter().any(|j| j.kind() != JointKind::Revolute) {
            return None;
        }
        let expect = [(0.0, 1.0), (1.0, 0.0), (1.0, 0.0), (0.0, 1.0)]; // (cos, sin) of 90, 0, 0, 90
        if j.iter().zip(expect).any(|(j, e)| j.cs_alpha() != e) {
            return None;
        }
        let t = model.last_from_gripper().translation;
        Some(Self {
            world_from_base: *model.world_from_base(),
            offsets: [j[0].theta(), j[1].theta(), j[2].theta(), j[3].theta()],
            a1: j[0].a(),
            d1: j[0].d(),
            a2: j[1].a(),
            a3: j[2].a(),
            w: j[3].a() + t.x,
            tz: t.z,
            lateral: j[1].d() + j[2].d() + j[3].d() + t.y,
        })
    }

    /// Gripper centre in world coordinates at `q`.
    #[inline(always)]
    pub(crate) fn position(&self, q: &[f64]) -> Vector3<f64> {
        let t1 = q[0] + self.offsets[0];
        let t2 = q[1] + self.offsets[1];
        let t23 = t2 + q[2] + self.offsets[2];
        let t234 = t23 + q[3] + self.offsets[3];
        let (s1, c1) = sin_cos(t1);
        let (s2, c2) = sin_cos(t2);
        let (s23, c23) = sin_cos(t23);
        let (s234, c234) = sin_cos(t234);
        let r = self.a1 + self.a2 * c2 + self.a3 * c23 + self.w * c234 + self.tz * s234;
        let z = self.d1 + self.a2 * s2 + self.a3 * s23 + self.w * s234 - self.tz * c234;
        let p = Vector3::new(r * c1 + self.lateral * s1, r * s1 - self.lateral * c1, z);
        self.world_from_base.transform_point(&p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::gripper_pose;
    use crate::rng::SplitMix64;

    #[test]
    fn matches_general_fk_on_eggplant_and_an_offset_arm() {
        let offset = crate::model::load_model_str(
            "name = \"g\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n[robot]\nbase = { translation = [100, -50, 300], rpy = [0, 0, 25] }\n\
             tool = { translation = [20, 7, 15], rpy = [0, 70, 0] }\n\
             [[robot.links]]\nname = \"w\"\na = 40\nalpha = 90\nd = 120\ntheta = 10\n\
             [[robot.links]]\nname = \"s\"\na = 420\nd = 30\ntheta = -5\n\
             [[robot.links]]\nname = \"e\"\na = 310\nd = -12\ntheta = 20\n\
             [[robot.links]]\nname = \"r\"\na = 150\nalpha = 90\nd = 8\n",
            "g.toml",
        )
        .unwrap();
        for model in [crate::model::builtin_model("eggplant").unwrap(), offset] {
            let fk = FamilyFk::new(&model).expect("family");
            let mut rng = SplitMix64::new(11);
            for _ in 0..1000 {
                let q: Vec<f64> = (0..4).map(|_| rng.uniform(-3.0, 3.0)).collect();
                let d = (fk.position(&q) - gripper_pose(&model, &q).translation).norm();
                assert!(d < 1e-12, "{d}");
            }
        }
        assert!(FamilyFk::new(&crate::model::builtin_model("ur5").unwrap()).is_none());
    }
}
