//! Forward kinematics against the corrected eq. 4; Jacobians against finite differences.
use approx::assert_relative_eq;
use nalgebra::{DMatrix, Matrix3, Vector3};
use pickarm_core::kinematics::{
    JacobianFrame, KinematicsData, compute_forward_kinematics, compute_jacobian, get_frame,
    get_gripper_pose, get_jacobian, gripper_pose, manipulability,
};
use pickarm_core::model::{Model, builtin_model};
use pickarm_core::rng::SplitMix64;
use pickarm_core::spatial::rotation_log;

use crate::common::{eggplant, modified_with_prismatic, random_q};

/// Eq. 4 of the seed paper with the a_y sign corrected and the 340 mm pedestal added.
fn eq4(q: &[f64]) -> (Vector3<f64>, Matrix3<f64>) {
    let (l2, l3, l4, l1) = (0.35, 0.35, 0.18, 0.34);
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (s23, c23) = (q[1] + q[2]).sin_cos();
    let (s234, c234) = (q[1] + q[2] + q[3]).sin_cos();
    let r = c2 * l2 + c23 * l3 + c234 * l4;
    let p = Vector3::new(c1 * r, s1 * r, l1 + s2 * l2 + s23 * l3 + s234 * l4);
    let n = Vector3::new(-c1 * s234, -s1 * s234, c234);
    let o = Vector3::new(s1, -c1, 0.0);
    let a = Vector3::new(c1 * c234, s1 * c234, s234);
    (p, Matrix3::from_columns(&[n, o, a]))
}

#[test]
fn eggplant_fk_equals_corrected_eq4_at_1000_configurations() {
    let model = eggplant();
    let mut rng = SplitMix64::new(1);
    let mut data = KinematicsData::new(&model);
    for _ in 0..1000 {
        let q = random_q(&model, &mut rng);
        let (p, r) = eq4(&q);
        let pose = gripper_pose(&model, &q);
        assert!(
            (pose.translation - p).norm() < 1e-12,
            "position off by {} m",
            (pose.translation - p).norm()
        );
        assert_relative_eq!(pose.rotation, r, epsilon = 1e-12);
        // n x o = a: a right-handed gripper frame (the paper's a_y sign breaks this).
        assert_relative_eq!(
            r.column(0).cross(&r.column(1)),
            r.column(2).into_owned(),
            epsilon = 1e-12
        );
        // The per-frame kernel and the planned gripper kernel agree to rounding.
        compute_forward_kinematics(&model, &mut data, &q);
        let frames = *get_gripper_pose(&data);
        assert!((frames.translation - pose.translation).norm() < 1e-15);
        assert!((frames.rotation - pose.rotation).abs().max() < 1e-15);
    }
}

/// The fast kernels (runs of parallel axes, SIMD sines) agree with plain 4 x 4 products
/// of the D-H rows to 1e-14, and with the chain of placements, on every built-in and on
/// a modified-D-H and a prismatic model; the planned Jacobian equals the per-link one.
#[test]
fn fast_kernels_agree_with_plain_products() {
    let mut models: Vec<_> = pickarm_core::model::BUILTIN_NAMES
        .iter()
        .map(|n| pickarm_core::model::builtin_model(n).unwrap())
        .collect();
    models.push(crate::common::general_family_arm());
    models.push(crate::common::modified_with_prismatic());
    // Standard D-H with a prismatic joint inside a run of parallel axes and a general twist.
    models.push(
        pickarm_core::model::load_model_str(
            "name = \"p\"\n[units]\nlength = \"m\"\nangle = \"rad\"\n[robot]\n\
             base = { translation = [0.1, 0.2, 0.3], rpy = [0.3, -0.2, 0.9] }\n\
             tool = { translation = [0.01, 0.02, 0.03], rpy = [0.4, 0.5, 0.6] }\n\
             [[robot.links]]\nname = \"a\"\na = 0.2\nd = 0.1\n\
             [[robot.links]]\nname = \"b\"\ntype = \"prismatic\"\na = 0.3\ntheta = 0.4\nlimits = [0, 0.5]\n\
             [[robot.links]]\nname = \"c\"\na = 0.1\nalpha = 0.77\nd = -0.05\n\
             [[robot.links]]\nname = \"d\"\nalpha = 3.141592653589793\na = 0.05\n\
             [[robot.links]]\nname = \"e\"\nalpha = -1.5707963267948966\n",
            "p.toml",
        )
        .unwrap(),
    );
    let mut rng = SplitMix64::new(4);
    for model in &models {
        let table = model.dh().unwrap();
        let ones = vec![1.0; model.dof()];
        let mut data = KinematicsData::new(model);
        for _ in 0..500 {
            let q = random_q(model, &mut rng);
            let fast = gripper_pose(model, &q);
            let plain = table.gripper_pose_plain(&q, &ones);
            let chain = model.gripper_pose_reference(&q);
            for other in [plain, chain] {
                assert!(
                    (fast.translation - other.translation).norm() < 1e-14,
                    "{}",
                    model.name()
                );
                assert!(
                    (fast.rotation - other.rotation).abs().max() < 1e-14,
                    "{}",
                    model.name()
                );
            }
            compute_jacobian(model, &mut data, &q, JacobianFrame::World);
            let j = get_jacobian(&data).clone();
            // Columns from the frames: z_(i-1) x (p - o_(i-1)); z_(i-1).
            compute_forward_kinematics(model, &mut data, &q);
            let p = get_gripper_pose(&data).translation;
            for (i, joint) in model.joints().iter().enumerate() {
                let f = match table.convention() {
                    pickarm_core::model::Convention::Standard => *get_frame(&data, i),
                    pickarm_core::model::Convention::Modified => *get_frame(&data, i + 1),
                };
                let z = f.rotation.column(2).into_owned();
                let (v, w) = match joint.kind() {
                    pickarm_core::model::JointKind::Revolute => (z.cross(&(p - f.translation)), z),
                    pickarm_core::model::JointKind::Prismatic => (z, Vector3::zeros()),
                };
                for r in 0..3 {
                    assert!((j[(r, i)] - v[r]).abs() < 1e-14, "{} col {i}", model.name());
                    assert!(
                        (j[(r + 3, i)] - w[r]).abs() < 1e-14,
                        "{} col {i}",
                        model.name()
                    );
                }
            }
        }
    }
}

#[test]
fn eggplant_zero_pose_is_880_0_340_mm_with_horizontal_approach() {
    let pose = gripper_pose(&eggplant(), &[0.0; 4]);
    assert_relative_eq!(
        pose.translation,
        Vector3::new(0.88, 0.0, 0.34),
        epsilon = 1e-15
    );
    assert_relative_eq!(
        pose.rotation.column(2).into_owned(),
        Vector3::x(),
        epsilon = 1e-15
    );
}

#[test]
fn frames_follow_the_chain() {
    let model = eggplant();
    let mut data = KinematicsData::new(&model);
    compute_forward_kinematics(&model, &mut data, &[0.0; 4]);
    let origins: Vec<Vector3<f64>> = (0..=4).map(|i| get_frame(&data, i).translation).collect();
    let expected = [
        [0.0, 0.0, 0.34],
        [0.0, 0.0, 0.34],
        [0.35, 0.0, 0.34],
        [0.70, 0.0, 0.34],
        [0.88, 0.0, 0.34],
    ];
    for (o, e) in origins.iter().zip(expected) {
        assert_relative_eq!(*o, Vector3::from(e), epsilon = 1e-15);
    }
}

/// Central finite differences of the gripper pose: linear velocity of the origin and
/// the angular velocity from `log(R(q+h) R(q-h)^T) / 2h`.
fn finite_difference_jacobian(model: &Model, q: &[f64]) -> DMatrix<f64> {
    let h = 1e-6;
    let n = q.len();
    let mut j = DMatrix::zeros(6, n);
    for i in 0..n {
        let mut qp = q.to_vec();
        let mut qm = q.to_vec();
        qp[i] += h;
        qm[i] -= h;
        let (tp, tm) = (gripper_pose(model, &qp), gripper_pose(model, &qm));
        let v = (tp.translation - tm.translation) / (2.0 * h);
        let w = rotation_log(&(tp.rotation * tm.rotation.transpose())) / (2.0 * h);
        for k in 0..3 {
            j[(k, i)] = v[k];
            j[(k + 3, i)] = w[k];
        }
    }
    j
}

fn check_jacobian(model: &Model, seed: u64) {
    let mut rng = SplitMix64::new(seed);
    let mut data = KinematicsData::new(model);
    for _ in 0..200 {
        let q = random_q(model, &mut rng);
        let fd = finite_difference_jacobian(model, &q);
        compute_jacobian(model, &mut data, &q, JacobianFrame::World);
        let jw = DMatrix::from_column_slice(6, q.len(), get_jacobian(&data).as_slice());
        assert!(
            (&jw - &fd).amax() < 1e-8,
            "world Jacobian vs finite differences: {}",
            (&jw - &fd).amax()
        );
        // Gripper-frame Jacobian: both blocks rotated by R^T.
        let rt = get_gripper_pose(&data).rotation.transpose();
        compute_jacobian(model, &mut data, &q, JacobianFrame::Gripper);
        let jg = get_jacobian(&data);
        for c in 0..q.len() {
            let v = rt * Vector3::new(fd[(0, c)], fd[(1, c)], fd[(2, c)]);
            let w = rt * Vector3::new(fd[(3, c)], fd[(4, c)], fd[(5, c)]);
            for k in 0..3 {
                assert!((jg[(k, c)] - v[k]).abs() < 1e-8);
                assert!((jg[(k + 3, c)] - w[k]).abs() < 1e-8);
            }
        }
    }
}

#[test]
fn jacobian_equals_finite_differences_eggplant() {
    check_jacobian(&eggplant(), 2);
}

#[test]
fn jacobian_equals_finite_differences_puma560_and_ur5() {
    check_jacobian(&builtin_model("puma560").unwrap(), 3);
    check_jacobian(&builtin_model("ur5").unwrap(), 4);
}

#[test]
fn jacobian_equals_finite_differences_modified_dh_with_prismatic() {
    check_jacobian(&modified_with_prismatic(), 5);
}

#[test]
fn manipulability_vanishes_at_the_stretched_out_pose() {
    let model = eggplant();
    let mut data = KinematicsData::new(&model);
    compute_jacobian(
        &model,
        &mut data,
        &[0.3, 0.0, 0.0, 0.0],
        JacobianFrame::World,
    );
    let j = DMatrix::from_column_slice(6, 4, get_jacobian(&data).as_slice());
    let m = manipulability(&j);
    assert!(m.yoshikawa < 1e-12, "w = {}", m.yoshikawa);
    assert!(m.is_singular(1e-9));
    // Position rows at a bent pose: 3 x 4, never singular for the 3 position DOF there.
    compute_jacobian(
        &model,
        &mut data,
        &[0.3, 0.4, -1.0, 0.2],
        JacobianFrame::World,
    );
    let j = DMatrix::from_column_slice(6, 4, get_jacobian(&data).as_slice());
    let m = manipulability(&j);
    assert!(m.yoshikawa > 1e-3 && !m.is_singular(1e-6) && m.condition_number.is_finite());
}

#[test]
fn planar_two_link_manipulability_matches_closed_form() {
    // Planar 2R: w = l1 l2 |sin q2| (Yoshikawa 1985), from the position rows x, y.
    let model = pickarm_core::model::load_model_str(
        "name='2r'\n[units]\nlength='m'\nangle='rad'\n[robot]\n[[robot.links]]\nname='a'\na=0.7\n[[robot.links]]\nname='b'\na=0.4\n",
        "2r.toml",
    )
    .unwrap();
    let mut data = KinematicsData::new(&model);
    for q2 in [0.3, 1.0, 2.5, -0.7] {
        compute_jacobian(&model, &mut data, &[0.4, q2], JacobianFrame::World);
        let full = get_jacobian(&data);
        let jxy = DMatrix::from_fn(2, 2, |r, c| full[(r, c)]);
        let w = manipulability(&jxy).yoshikawa;
        assert_relative_eq!(w, 0.7 * 0.4 * q2.sin().abs(), epsilon = 1e-12);
    }
}
