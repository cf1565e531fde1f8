//! The velocity, acceleration and force stages on the factored constraint Jacobian
//! that position solving leaves, and the joint rates they give.
use nalgebra::Vector3;

use super::data::MechanismData;
use super::element::JointId;
use super::equations::State;
use super::error::MbdError;
use super::mechanism::Mechanism;

type V3 = Vector3<f64>;

/// The motion index of equation `eq` when it is a driver equation (the motions' equations
/// come last).
pub(super) fn driver_index(mech: &Mechanism, eq: usize) -> Option<usize> {
    let first = mech.equations.len() - mech.motions.len();
    (eq >= first).then(|| eq - first)
}

/// Velocities from `J v = nu` (nu: the drives' exact time derivatives). Needs
/// [`solve_position`](super::solve_position) (or [`assemble`](super::assemble) with 0 DOF) at the current time.
pub fn solve_velocity(mech: &Mechanism, data: &mut MechanismData) -> Result<(), MbdError> {
    if !data.lu_valid || data.dof() > 0 {
        return Err(MbdError::NotKinematic { dof: data.dof() });
    }
    let nc = data.nc;
    for (i, &k) in data.rows.iter().enumerate() {
        data.rhs[i] = driver_index(mech, k).map_or(0.0, |m| data.drive[m][1]);
    }
    let mut rhs = std::mem::take(&mut data.rhs);
    data.lu.solve(&mut rhs[..nc]);
    for p in 1..data.r.len() {
        let c = 6 * (p - 1);
        data.v[p] = V3::new(rhs[c], rhs[c + 1], rhs[c + 2]);
        data.w[p] = V3::new(rhs[c + 3], rhs[c + 4], rhs[c + 5]);
    }
    data.rhs = rhs;
    data.level = 1;
    Ok(())
}

/// Accelerations from `J a = gamma` (quadratic velocity terms plus the drives' second
/// derivatives). Needs [`solve_velocity`] at the current time.
pub fn solve_acceleration(mech: &Mechanism, data: &mut MechanismData) -> Result<(), MbdError> {
    if data.level < 1 {
        return Err(MbdError::Options(
            "solve_acceleration needs solve_velocity first".into(),
        ));
    }
    let nc = data.nc;
    {
        let st = State {
            r: &data.r,
            rot: &data.rot,
            v: &data.v,
            w: &data.w,
        };
        for (i, &k) in data.rows.iter().enumerate() {
            let g = mech.equations[k].prim.gamma(&st);
            data.rhs[i] = g + driver_index(mech, k).map_or(0.0, |m| data.drive[m][2]);
        }
    }
    let mut rhs = std::mem::take(&mut data.rhs);
    data.lu.solve(&mut rhs[..nc]);
    for p in 1..data.r.len() {
        let c = 6 * (p - 1);
        data.a[p] = V3::new(rhs[c], rhs[c + 1], rhs[c + 2]);
        data.alpha[p] = V3::new(rhs[c + 3], rhs[c + 4], rhs[c + 5]);
    }
    data.rhs = rhs;
    data.level = 2;
    Ok(())
}

/// Inverse dynamics of the prescribed motion: the Lagrange multipliers from
/// `J^T lambda = Q - M a` (Newton-Euler per part at its centre of mass, world axes:
/// gravity, `m a`, `I alpha + omega x I omega`). Parts without mass contribute no
/// inertia. Redundant equations carry no force. Needs [`solve_acceleration`].
pub fn solve_forces(mech: &Mechanism, data: &mut MechanismData) -> Result<(), MbdError> {
    if data.level < 2 {
        return Err(MbdError::Options(
            "solve_forces needs solve_acceleration first".into(),
        ));
    }
    let nc = data.nc;
    let g = mech.gravity;
    for p in 1..data.r.len() {
        let part = &mech.parts[p];
        let c = 6 * (p - 1);
        let m = part.mass.unwrap_or(0.0);
        let f = (g - data.a[p]) * m;
        let inertia = data.rot[p] * part.inertia * data.rot[p].transpose();
        let w = data.w[p];
        let t = -w.cross(&(inertia * w)) - inertia * data.alpha[p];
        data.rhs[c..c + 3].copy_from_slice(f.as_slice());
        data.rhs[c + 3..c + 6].copy_from_slice(t.as_slice());
    }
    let mut rhs = std::mem::take(&mut data.rhs);
    data.lu.solve_transpose(&mut rhs[..nc]);
    data.lambda.iter_mut().for_each(|x| *x = 0.0);
    for (i, &k) in data.rows.iter().enumerate() {
        data.lambda[k] = rhs[i];
    }
    data.rhs = rhs;
    data.level = 3;
    data.tree_forces = false;
    Ok(())
}

/// The scalar displacement velocity and acceleration of joint `j` (rad/s, rad/s^2 or
/// m/s, m/s^2). Needs [`solve_acceleration`].
pub fn get_joint_rates(
    mech: &Mechanism,
    data: &MechanismData,
    joint: JointId,
) -> Option<(f64, f64)> {
    let prim = mech.measures[joint.0].as_ref()?;
    let st = State {
        r: &data.r,
        rot: &data.rot,
        v: &data.v,
        w: &data.w,
    };
    Some(prim.rates(&st, &data.a, &data.alpha))
}
