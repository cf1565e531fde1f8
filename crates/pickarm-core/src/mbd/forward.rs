//! [`forward`]: every stage at one instant in one call (MuJoCo's `mj_forward`), by the
//! recursive solver where it applies, else the Cartesian stages.
use super::data::{MechanismData, SolverOptions};
use super::error::MbdError;
use super::mechanism::Mechanism;
use super::recursive::solve_tree;
use super::solve::{assemble, solve_position};
use super::stages::{solve_acceleration, solve_forces, solve_velocity};
use super::tree::Tree;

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
