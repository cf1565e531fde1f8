//! The solver stages: assembly, position (Newton-Raphson), velocity, acceleration and
//! forces (Lagrange multipliers), each filling a [`MechanismData`].
use nalgebra::{UnitQuaternion, Vector3};

use super::data::{MechanismData, SolverOptions};
use super::element::{Freedom, MotionType};
use super::equations::{Primitive, Source, State};
use super::error::MbdError;
use super::function::integrate;
use super::linalg::{DenseLu, independent_rows};
use super::mechanism::Mechanism;
use super::stages::{solve_acceleration, solve_velocity};
use crate::kinematics::wrap_angle;

type V3 = Vector3<f64>;

/// What [`assemble`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// True degrees of freedom: coordinates minus the rank of the constraint Jacobian.
    pub dof: usize,
    /// Redundant equations dropped (indices for [`Mechanism::equation_name`]).
    pub redundant: Vec<usize>,
    /// Newton iterations used.
    pub iterations: usize,
    /// Largest residual of the independent equations after assembly.
    pub residual: f64,
}

pub(crate) fn update_rotations(data: &mut MechanismData) {
    for (rot, q) in data.rot.iter_mut().zip(&data.quat).skip(1) {
        *rot = *q.to_rotation_matrix().matrix();
    }
}

/// Prescribed displacement, velocity and acceleration of every motion at `time`,
/// integrating velocity and acceleration motions from their last committed state.
fn update_drives(mech: &Mechanism, data: &mut MechanismData, time: f64) -> Result<(), MbdError> {
    for (k, m) in mech.motions.iter().enumerate() {
        let err = |message: String| MbdError::Function {
            motion: m.name.clone(),
            time,
            message,
        };
        let f = &m.function;
        data.drive[k] = match m.kind {
            MotionType::Displacement => f.eval(time).map_err(err)?,
            MotionType::Velocity => {
                let (tb, xb, _) = data.base[k];
                let (i0, _) = integrate(f, tb, time).map_err(err)?;
                let [v, a, _] = f.eval(time).map_err(err)?;
                [xb + i0, v, a]
            }
            MotionType::Acceleration => {
                let (tb, xb, vb) = data.base[k];
                let (i0, i1) = integrate(f, tb, time).map_err(err)?;
                let a = f.value(time).map_err(err)?;
                [xb + vb * (time - tb) + i1, vb + i0, a]
            }
        };
    }
    Ok(())
}

fn commit_drives(data: &mut MechanismData, time: f64) {
    for (b, d) in data.base.iter_mut().zip(&data.drive) {
        *b = (time, d[0], d[1]);
    }
}

/// Fills `phi` with every equation's residual.
pub(super) fn eval_phi(mech: &Mechanism, data: &mut MechanismData) {
    let st = State {
        r: &data.r,
        rot: &data.rot,
        v: &data.v,
        w: &data.w,
    };
    for (k, eq) in mech.equations.iter().enumerate() {
        let v = eq.prim.value(&st);
        data.phi[k] = match eq.source {
            Source::Motion(m) => {
                let x = data.drive[m.0][0];
                match eq.prim {
                    Primitive::Angle { .. } => wrap_angle(v - x),
                    _ => v - x,
                }
            }
            Source::Joint(_) => v,
        };
    }
}

/// Fills `jac` (every equation x 6 per moving part).
pub(super) fn eval_jacobian(mech: &Mechanism, data: &mut MechanismData) {
    let st = State {
        r: &data.r,
        rot: &data.rot,
        v: &data.v,
        w: &data.w,
    };
    data.jac.iter_mut().for_each(|x| *x = 0.0);
    let nc = data.nc;
    for (k, eq) in mech.equations.iter().enumerate() {
        eq.prim.jacobian(&st, &mut data.jac[k * nc..(k + 1) * nc]);
    }
}

/// Largest residual over the kept rows and its equation.
fn residual(data: &MechanismData) -> (f64, usize) {
    let mut worst = (0.0, data.rows.first().copied().unwrap_or(0));
    for &k in &data.rows {
        let v = data.phi[k].abs();
        // NaN counts as the worst.
        if v > worst.0 || v.is_nan() {
            worst = (v, k);
        }
    }
    worst
}

pub(super) fn apply_step(data: &mut MechanismData, dx: &[f64], scale: f64) {
    for p in 1..data.r.len() {
        let c = 6 * (p - 1);
        data.r[p] += V3::new(dx[c], dx[c + 1], dx[c + 2]) * scale;
        let dpi = V3::new(dx[c + 3], dx[c + 4], dx[c + 5]) * scale;
        let q = UnitQuaternion::from_scaled_axis(dpi) * data.quat[p];
        data.quat[p] = UnitQuaternion::new_normalize(q.into_inner());
    }
    update_rotations(data);
}

fn column_scale(mech: &Mechanism, nc: usize) -> Vec<f64> {
    let l = mech
        .markers
        .iter()
        .map(|m| m.part_from_marker.translation.norm())
        .fold(1e-6, f64::max);
    (0..nc)
        .map(|c| if c % 6 < 3 { 1.0 } else { 1.0 / l })
        .collect()
}

/// Splits the equations into independent and redundant rows at the current positions.
fn analyse(mech: &Mechanism, data: &mut MechanismData, opts: &SolverOptions) {
    eval_jacobian(mech, data);
    let m = mech.equations.len();
    let (kept, redundant) = independent_rows(
        &data.jac,
        m,
        data.nc,
        &column_scale(mech, data.nc),
        opts.rank_tolerance,
    );
    data.rows = band_order(mech, kept);
    data.redundant = redundant;
}

/// Orders the kept rows along the parts (by the highest, then the lowest part an
/// equation involves), so a chain's Jacobian is block-banded for the LU.
fn band_order(mech: &Mechanism, mut rows: Vec<usize>) -> Vec<usize> {
    let parts = |k: usize| {
        let (a, b) = mech.equations[k].prim.parts();
        (a.max(b), a.min(b), k)
    };
    rows.sort_by_key(|&k| parts(k));
    rows
}

/// The first of the kept equations that depends on the ones before it (for lock-up).
fn first_dependent(mech: &Mechanism, data: &MechanismData, opts: &SolverOptions) -> String {
    let nc = data.nc;
    let mut rows = data.rows.clone();
    rows.sort_unstable();
    let mut sub = Vec::with_capacity(rows.len() * nc);
    for &k in &rows {
        sub.extend_from_slice(&data.jac[k * nc..(k + 1) * nc]);
    }
    let tol = opts.rank_tolerance.max(opts.singular_tolerance.sqrt());
    let (_, dep) = independent_rows(&sub, rows.len(), nc, &column_scale(mech, nc), tol);
    match dep.first() {
        Some(&i) => mech.equation_name(rows[i]),
        None => "a constraint".to_string(),
    }
}

/// Factorises the square Jacobian of the kept rows at the current positions.
fn factor(
    mech: &Mechanism,
    data: &mut MechanismData,
    opts: &SolverOptions,
) -> Result<(), MbdError> {
    eval_jacobian(mech, data);
    let nc = data.nc;
    for (i, &k) in data.rows.iter().enumerate() {
        data.square[i * nc..(i + 1) * nc].copy_from_slice(&data.jac[k * nc..(k + 1) * nc]);
    }
    data.lu_valid = false;
    if data
        .lu
        .factor(&data.square, opts.singular_tolerance)
        .is_err()
    {
        return Err(MbdError::LockUp {
            time: data.time,
            equation: first_dependent(mech, data, opts),
        });
    }
    data.lu_valid = true;
    Ok(())
}

fn not_converged(mech: &Mechanism, data: &MechanismData, time: f64, iterations: usize) -> MbdError {
    let (res, k) = residual(data);
    MbdError::NotConverged {
        time,
        iterations,
        residual: res,
        equation: mech.equation_name(k),
    }
}

fn check_redundant(
    mech: &Mechanism,
    data: &MechanismData,
    time: f64,
    opts: &SolverOptions,
) -> Result<(), MbdError> {
    let limit = (100.0 * opts.tolerance).max(1e-8);
    for &k in &data.redundant {
        let r = data.phi[k].abs();
        if r > limit || r.is_nan() {
            return Err(MbdError::Inconsistent {
                time,
                equation: mech.equation_name(k),
                residual: data.phi[k].abs(),
            });
        }
    }
    Ok(())
}

/// Measures every joint displacement, continuous over turns.
fn update_displacements(mech: &Mechanism, data: &mut MechanismData) {
    let st = State {
        r: &data.r,
        rot: &data.rot,
        v: &data.v,
        w: &data.w,
    };
    for (j, joint) in mech.joints.iter().enumerate() {
        let Some(prim) = &mech.measures[j] else {
            continue;
        };
        let v = prim.value(&st);
        data.disp[j] = match joint.freedom {
            Some(Freedom::Rotational) => {
                let reference = match mech.motions.iter().position(|m| m.joint.0 == j) {
                    Some(m) if mech.motions[m].freedom == Freedom::Rotational => data.drive[m][0],
                    _ => data.disp[j],
                };
                reference + wrap_angle(v - reference)
            }
            _ => v,
        };
    }
}

/// Newton-Raphson on the kept rows (minimum-norm steps when there are fewer rows than
/// coordinates), with step halving; used to assemble.
fn newton_assembly(
    mech: &Mechanism,
    data: &mut MechanismData,
    opts: &SolverOptions,
) -> Result<usize, MbdError> {
    let (nc, nr) = (data.nc, data.rows.len());
    let max_iter = 4 * opts.max_iterations;
    let mut normal = DenseLu::new(nr);
    let mut jjt = vec![0.0; nr * nr];
    let mut y = vec![0.0; nr];
    let mut dx = vec![0.0; nc];
    for iter in 0..=max_iter {
        eval_phi(mech, data);
        let (res, _) = residual(data);
        if res <= opts.tolerance {
            return Ok(iter);
        }
        if iter == max_iter || !res.is_finite() {
            return Err(not_converged(mech, data, data.time, iter));
        }
        eval_jacobian(mech, data);
        let row = |k: usize| &data.jac[k * nc..(k + 1) * nc];
        for a in 0..nr {
            for b in 0..nr {
                jjt[a * nr + b] = row(data.rows[a])
                    .iter()
                    .zip(row(data.rows[b]))
                    .map(|(x, z)| x * z)
                    .sum();
            }
            y[a] = -data.phi[data.rows[a]];
        }
        if normal.factor(&jjt, 1e-14).is_err() {
            return Err(MbdError::LockUp {
                time: data.time,
                equation: first_dependent(mech, data, opts),
            });
        }
        normal.solve(&mut y);
        dx.iter_mut().for_each(|x| *x = 0.0);
        for (a, &k) in data.rows.iter().enumerate() {
            for (d, j) in dx.iter_mut().zip(row(k)) {
                *d += j * y[a];
            }
        }
        // Halve the step while it makes the residual worse.
        let (r0, q0) = (data.r.clone(), data.quat.clone());
        let mut scale = 1.0;
        for _ in 0..12 {
            apply_step(data, &dx, scale);
            eval_phi(mech, data);
            if residual(data).0 < res {
                break;
            }
            data.r.clone_from(&r0);
            data.quat.clone_from(&q0);
            update_rotations(data);
            scale *= 0.5;
        }
        if scale < 0.5f64.powi(11) {
            apply_step(data, &dx, scale);
        }
    }
    Err(not_converged(mech, data, data.time, max_iter))
}

/// Assembles the mechanism at the time in `data` (0 for a new `data`) from the declared
/// positions: finds the redundant equations from the rank of the constraint Jacobian,
/// solves the independent ones (with the motions at that time), checks that the
/// redundant ones hold too, and measures the joint displacements. Works for any number
/// of degrees of freedom (minimum-norm Newton steps); velocity and later stages need 0.
pub fn assemble(
    mech: &Mechanism,
    data: &mut MechanismData,
    opts: &SolverOptions,
) -> Result<Assembly, MbdError> {
    let time = data.time;
    update_rotations(data);
    // Velocity and acceleration motions start from `initial`, else from the displacement
    // at the declared positions.
    let st = State {
        r: &data.r,
        rot: &data.rot,
        v: &data.v,
        w: &data.w,
    };
    for (k, m) in mech.motions.iter().enumerate() {
        let measured = || {
            mech.measures[m.joint.0]
                .as_ref()
                .map_or(0.0, |p| p.value(&st))
        };
        let err = |message: String| MbdError::Function {
            motion: m.name.clone(),
            time,
            message,
        };
        data.base[k] = match m.kind {
            MotionType::Displacement => (time, 0.0, 0.0),
            MotionType::Velocity => (
                time,
                m.initial.unwrap_or_else(measured),
                m.function.value(time).map_err(err)?,
            ),
            MotionType::Acceleration => {
                (time, m.initial.unwrap_or_else(measured), m.initial_velocity)
            }
        };
    }
    update_drives(mech, data, time)?;
    data.rows = (0..mech.equations.len()).collect();
    analyse(mech, data, opts);
    let mut iterations = newton_assembly(mech, data, opts)?;
    let before = data.rows.clone();
    analyse(mech, data, opts);
    if data.rows != before {
        iterations += newton_assembly(mech, data, opts)?;
    }
    eval_phi(mech, data);
    check_redundant(mech, data, time, opts)?;
    let res = residual(data).0;
    data.disp.iter_mut().for_each(|d| *d = 0.0);
    update_displacements(mech, data);
    commit_drives(data, time);
    data.assembled = true;
    data.level = 0;
    data.lu_valid = false;
    if data.dof() == 0 {
        factor(mech, data, opts)?;
    }
    Ok(Assembly {
        dof: data.dof(),
        redundant: data.redundant.clone(),
        iterations,
        residual: res,
    })
}

/// Solves the positions at `time` (s) by Newton-Raphson from the current state, with a
/// second-order Taylor predictor from the last velocities and accelerations and the
/// Jacobian factors of the last solve (refreshed when convergence slows). Needs
/// [`assemble`] first and 0 degrees of freedom. Leaves the Jacobian factored at the
/// solution for [`solve_velocity`], [`solve_acceleration`] and [`solve_forces`](super::solve_forces).
///
/// When Newton does not converge over a long step, the step is retried as two halves
/// (down to 1/1024 of it), velocities and accelerations refreshed in between.
///
/// A coarse step can also converge onto a spurious assembly (a revolute joint's axes
/// anti-parallel instead of aligned: its equations hold, its Jacobian is singular): a
/// lock-up found over a step is retried the same way, and reported only when it stays
/// at 1/1024 of the step (a real lock-up does).
pub fn solve_position(
    mech: &Mechanism,
    data: &mut MechanismData,
    time: f64,
    opts: &SolverOptions,
) -> Result<(), MbdError> {
    solve_in_steps(mech, data, time, opts, 0, true)
}

/// [`newton_position`] with continuation: when Newton does not converge over the step
/// from `data.time` to `time`, it is retried as two halves (down to 1/1024 of it),
/// velocities and accelerations refreshed in between.
pub(crate) fn position_in_steps(
    mech: &Mechanism,
    data: &mut MechanismData,
    time: f64,
    opts: &SolverOptions,
    depth: u32,
) -> Result<(), MbdError> {
    solve_in_steps(mech, data, time, opts, depth, false)
}

/// The continuation of [`solve_position`] and [`position_in_steps`]; `factored` asks
/// for the Jacobian factored at the solution (a singular one is retried like a Newton
/// failure: the step converged onto a spurious assembly).
fn solve_in_steps(
    mech: &Mechanism,
    data: &mut MechanismData,
    time: f64,
    opts: &SolverOptions,
    depth: u32,
    factored: bool,
) -> Result<(), MbdError> {
    let t0 = data.time;
    data.save();
    let solved = newton_position(mech, data, time, opts).and_then(|()| {
        if factored {
            factor(mech, data, opts)
        } else {
            Ok(())
        }
    });
    match solved {
        // An iterate that lands on a singular configuration is a step too coarse as
        // much as one that does not converge.
        Err(MbdError::NotConverged { .. } | MbdError::LockUp { .. })
            if depth < 10 && time != t0 && data.assembled && data.dof() == 0 =>
        {
            data.restore();
            let mid = 0.5 * (t0 + time);
            solve_in_steps(mech, data, mid, opts, depth + 1, true)?;
            solve_velocity(mech, data)?;
            solve_acceleration(mech, data)?;
            solve_in_steps(mech, data, time, opts, depth + 1, factored)
        }
        other => other,
    }
}

/// [`solve_position`] without the final factorisation (the LU stays the chord
/// Jacobian it was), for root-finding where only positions are read.
pub(crate) fn newton_position(
    mech: &Mechanism,
    data: &mut MechanismData,
    time: f64,
    opts: &SolverOptions,
) -> Result<(), MbdError> {
    if !data.assembled {
        return Err(MbdError::Options(
            "solve_position needs `assemble` first".into(),
        ));
    }
    if data.dof() > 0 {
        return Err(MbdError::NotKinematic { dof: data.dof() });
    }
    update_drives(mech, data, time)?;
    let h = time - data.time;
    if h != 0.0 {
        let (use_v, use_a) = (data.level >= 1, data.level >= 2);
        for p in 1..data.r.len() {
            let mut dr = V3::zeros();
            let mut dpi = V3::zeros();
            if use_v {
                dr += data.v[p] * h;
                dpi += data.w[p] * h;
            }
            if use_a {
                dr += data.a[p] * (0.5 * h * h);
                dpi += data.alpha[p] * (0.5 * h * h);
            }
            data.r[p] += dr;
            data.quat[p] = UnitQuaternion::from_scaled_axis(dpi) * data.quat[p];
        }
        update_rotations(data);
    }
    data.time = time;
    data.level = 0;
    let nc = data.nc;
    let mut prev = f64::INFINITY;
    for iter in 0..=opts.max_iterations {
        eval_phi(mech, data);
        let (res, _) = residual(data);
        if res <= opts.tolerance {
            break;
        }
        if iter == opts.max_iterations || !res.is_finite() {
            return Err(not_converged(mech, data, time, iter));
        }
        // Chord steps with the last factors while they converge fast; Newton otherwise.
        if !data.lu_valid || res > 0.25 * prev {
            factor(mech, data, opts)?;
        }
        for (i, &k) in data.rows.iter().enumerate() {
            data.rhs[i] = -data.phi[k];
        }
        let mut rhs = std::mem::take(&mut data.rhs);
        data.lu.solve(&mut rhs[..nc]);
        apply_step(data, &rhs[..nc], 1.0);
        data.rhs = rhs;
        prev = res;
    }
    check_redundant(mech, data, time, opts)?;
    update_displacements(mech, data);
    commit_drives(data, time);
    Ok(())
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
