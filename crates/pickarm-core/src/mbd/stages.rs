//! The velocity, acceleration and force stages, [`forward`] composing every stage in
//! one call, and readers of the constraint state.
use nalgebra::Vector3;

use super::data::{MechanismData, SolverOptions};
use super::equations::State;
use super::error::MbdError;
use super::mechanism::{JointId, Mechanism};
use super::recursive::{Tree, solve_tree};
use super::solve::{apply_step, assemble, driver_index, eval_jacobian, eval_phi, solve_position};

type V3 = Vector3<f64>;

/// How a kinematic run is solved at each step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// The recursive (joint-coordinate) solver for open chains with every joint driven
    /// by a displacement motion ([`Mechanism::is_recursive`]), else the Cartesian one.
    #[default]
    Auto,
    /// Absolute coordinates with Newton-Raphson on the constraint equations (any
    /// mechanism with 0 degrees of freedom: closed loops, velocity motions).
    Cartesian,
    /// The recursive solver (an error when the mechanism does not allow it).
    Recursive,
}

/// Options of [`forward`]: the solver settings and the formulation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForwardOptions {
    /// Newton-Raphson and rank settings of the Cartesian stages.
    pub solver: SolverOptions,
    /// Which formulation solves the instant (default: recursive where it applies).
    pub formulation: Formulation,
}

/// The recursive solver's tree when `formulation` selects it for `mech`; an error when
/// [`Formulation::Recursive`] is asked for a mechanism it does not apply to.
pub(crate) fn recursive_tree(
    mech: &Mechanism,
    formulation: Formulation,
) -> Result<Option<&Tree>, MbdError> {
    match formulation {
        Formulation::Cartesian => Ok(None),
        Formulation::Auto => Ok(mech.tree.as_ref()),
        Formulation::Recursive => mech.tree.as_ref().map(Some).ok_or_else(|| {
            MbdError::Options(
                "the recursive solver needs an open chain with every joint driven by a displacement motion".into(),
            )
        }),
    }
}

/// Every stage at `time` (s) in one call, as MuJoCo's `mj_forward`: positions,
/// velocities, accelerations and forces (driver torques and joint reactions by inverse
/// dynamics), into `data`, which then holds everything the `get_*` readers read
/// (level 3).
///
/// With the recursive solver ([`Formulation::Auto`] on a [`Mechanism::is_recursive`]
/// mechanism, or [`Formulation::Recursive`]) the instant is computed outright from the
/// drives. Otherwise the Cartesian stages run: [`assemble`](super::assemble) first when
/// `data` has not been assembled (at its own time, 0 for a new `data`), then
/// [`solve_position`](super::solve_position) from the current state when `time` differs
/// from it (Newton-Raphson with a predictor: call it in time order for the best
/// starting points), [`solve_velocity`], [`solve_acceleration`], [`solve_forces`].
///
/// Errors: `data` made for another mechanism or a non-finite `time`
/// ([`MbdError::Options`]), degrees of freedom left ([`MbdError::NotKinematic`]), and
/// the stages' own (no convergence, a drive failing at `time`, a lock-up).
pub fn forward(
    mech: &Mechanism,
    data: &mut MechanismData,
    time: f64,
    opts: &ForwardOptions,
) -> Result<(), MbdError> {
    if data.r.len() != mech.parts.len()
        || data.disp.len() != mech.joints.len()
        || data.drive.len() != mech.motions.len()
        || data.phi.len() != mech.equations.len()
    {
        return Err(MbdError::Options(
            "forward: the data was made for another mechanism (MechanismData::new)".into(),
        ));
    }
    if !time.is_finite() {
        return Err(MbdError::Options(format!(
            "forward: the time must be finite, got {time}"
        )));
    }
    if let Some(tree) = recursive_tree(mech, opts.formulation)? {
        return solve_tree(mech, tree, data, time);
    }
    data.sync_quaternions();
    if !data.assembled {
        let assembly = assemble(mech, data, &opts.solver)?;
        if assembly.dof > 0 {
            return Err(MbdError::NotKinematic { dof: assembly.dof });
        }
    }
    if time != data.time || !data.lu_valid {
        solve_position(mech, data, time, &opts.solver)?;
    }
    solve_velocity(mech, data)?;
    solve_acceleration(mech, data)?;
    solve_forces(mech, data)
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

/// Evaluates every residual at the current state (for checks); returns the largest
/// over all equations, redundant included.
pub fn compute_residuals(mech: &Mechanism, data: &mut MechanismData) -> f64 {
    eval_phi(mech, data);
    data.phi.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// The full constraint Jacobian at the current positions: row-major, one row per
/// equation, 6 columns per moving part (`dr`, then the world rotation `dpi`).
pub fn compute_constraint_jacobian<'a>(mech: &Mechanism, data: &'a mut MechanismData) -> &'a [f64] {
    eval_jacobian(mech, data);
    &data.jac
}

/// Residuals of every equation at the current state (after [`compute_residuals`]).
pub fn get_residuals(data: &MechanismData) -> &[f64] {
    &data.phi
}

/// Moves every part by the virtual displacement `dx` (6 per moving part, as the
/// Jacobian's columns): positions add, orientations turn by `exp(dpi)` (for tests and
/// finite differences).
pub fn displace(data: &mut MechanismData, dx: &[f64]) {
    apply_step(data, dx, 1.0);
}
