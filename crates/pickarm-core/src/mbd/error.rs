//! The error enum of the multibody module.
use crate::model::ModelError;

/// Why a multibody analysis failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MbdError {
    /// The model file (robot or mechanism) is invalid; located at file:line:column.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A kinematic run needs exactly as many independent driver and joint equations as
    /// coordinates.
    #[error(
        "the mechanism has {dof} degree(s) of freedom: a kinematic simulation needs 0 \
         (add a motion for each free joint coordinate; run `verify` for the details)"
    )]
    NotKinematic {
        /// The true degrees of freedom (from the rank of the constraint Jacobian).
        dof: usize,
    },
    /// Newton-Raphson did not bring every constraint below the tolerance.
    #[error(
        "position solve did not converge at t = {time} s after {iterations} iterations: \
         residual {residual:.3e} in {equation}"
    )]
    NotConverged {
        /// Simulation time (s).
        time: f64,
        /// Iterations made.
        iterations: usize,
        /// Largest constraint residual left (m or rad).
        residual: f64,
        /// The equation with that residual (`joint `shoulder`: z_i . x_j`).
        equation: String,
    },
    /// The constraint Jacobian became singular: the mechanism locks up (or reaches a
    /// singular configuration) and cannot follow its motions.
    #[error("the mechanism locks up at t = {time} s: {equation} became dependent on the others")]
    LockUp {
        /// Simulation time (s).
        time: f64,
        /// The first equation that became dependent.
        equation: String,
    },
    /// A redundant equation is not satisfied by the others: the constraints contradict.
    #[error(
        "inconsistent constraints at t = {time} s: redundant equation {equation} has \
         residual {residual:.3e} once the others are satisfied"
    )]
    Inconsistent {
        /// Simulation time (s).
        time: f64,
        /// The redundant equation.
        equation: String,
        /// Its residual (m or rad).
        residual: f64,
    },
    /// A motion function could not be evaluated.
    #[error("motion `{motion}` at t = {time} s: {message}")]
    Function {
        /// Motion name.
        motion: String,
        /// Time (s).
        time: f64,
        /// What went wrong.
        message: String,
    },
    /// Bad simulation or solver options.
    #[error("invalid options: {0}")]
    Options(String),
    /// The D-H robot and the mechanism cannot be compared.
    #[error("cannot cross-check: {0}")]
    Crosscheck(String),
}
