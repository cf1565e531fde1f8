//! Multibody kinematics and inverse dynamics, after ADAMS: parts, markers, joints and
//! motions; model verify; kinematic simulation with driver torques.
//!
//! A mechanism comes from a model file's `[mechanism]` section ([`load_mechanism`]) or
//! is generated from a D-H robot ([`mechanism_from_model`]: one part per link, markers at
//! the joint axes, revolute or translational joints). It compiles into an immutable
//! [`Mechanism`]; state and scratch live in a [`MechanismData`]; how to run it (time
//! grid, output markers, solver) in [`SimulationOptions`]. Loading a file gives a
//! [`LoadedMechanism`]: the mechanism, the file's `[simulation]` settings
//! ([`SimulationSettings`], turned into options by [`SimulationSettings::options`]) and
//! the rendered load warnings, kept apart from the mechanism.
//!
//! # Formulation
//!
//! Absolute coordinates: each moving part has the world position of its centre of mass
//! and its orientation as Euler parameters (a unit quaternion, singularity-free). The
//! normalisation constraint `p . p = 1` is kept exactly rather than solved for: Newton
//! steps are taken in the tangent space (a world-frame rotation `dpi` per part, applied
//! as `p <- exp(dpi / 2) p` and renormalised), so each part has 6 velocity coordinates
//! `(r_dot, omega)`. Each joint contributes its ADAMS equations (fixed 6, revolute 5,
//! translational 5, cylindrical 4, universal 4, spherical 3, planar 3), built from four
//! primitives (origin components, two kinds of perpendicularity, and the angle about
//! z_j), each motion one driver equation.
//!
//! Stages, each filling the data: [`assemble`] (rank of the constraint Jacobian ->
//! redundant equations dropped with their names; Newton from the declared positions;
//! the dropped equations checked), [`solve_position`] (Newton-Raphson to
//! [`SolverOptions::tolerance`], default 1e-10, with a Taylor predictor and reused LU
//! factors), [`solve_velocity`] (`J v = nu`, the drives' exact first derivatives),
//! [`solve_acceleration`] (`J a = gamma`, quadratic velocity terms plus the drives'
//! second derivatives), [`solve_forces`] (`J^T lambda = Q - M a`: driver torques and
//! joint reactions from the Lagrange multipliers, gravity and inertia included).
//! [`forward`] runs every stage at one instant in one call (as MuJoCo's `mj_forward`),
//! by the recursive joint-coordinate solver where it applies ([`Formulation`]).
//! [`simulate`] runs [`forward`] over a time grid into [`SimulationResults`]
//! ([`SimulationSummary`] is its JSON report), [`verify`] reports like ADAMS's model
//! verify and [`crosscheck`] compares with D-H kinematics.
//!
//! ```
//! use pickarm_core::mbd::{load_mechanism, verify, VerifyOptions};
//! let mech = load_mechanism("eggplant").unwrap();
//! let report = verify(&mech, &VerifyOptions::default());
//! assert_eq!((report.gruebler, report.dof), (0, 0));
//! ```

mod build;
mod compile;
mod compile_parts;
mod compile_values;
mod crosscheck;
mod crosscheck_text;
mod data;
mod element;
mod equations;
mod error;
mod forward;
mod function;
mod linalg;
mod mass;
mod mass_text;
mod mechanism;
mod recursive;
mod results_text;
mod run;
mod simulate;
mod solve;
mod stages;
mod summary;
#[cfg(test)]
mod tests;
mod tracker;
mod trajectory_drive;
mod tree;
mod verify;
mod violations;
mod violations_text;

pub use build::{
    ALUMINIUM_DENSITY, STANDARD_GRAVITY, hold_still, mechanism_from_model, sweep_motions,
    with_default_drive, with_default_drive_over,
};
pub use compile::{compile_mechanism, load_mechanism, load_mechanism_str, load_mechanism_with};
pub use crosscheck::{CrosscheckReport, CrosscheckVerdict, crosscheck};
pub use data::{
    MechanismData, SolverOptions, get_driver_force, get_joint_displacement, get_joint_reaction,
    get_marker_acceleration, get_marker_pose, get_marker_velocity, get_part_pose,
    get_part_velocity,
};
pub use element::{
    Freedom, Joint, JointId, JointType, Marker, MarkerId, MassOrigin, Motion, MotionId, MotionType,
    Part, PartId,
};
pub use error::MbdError;
pub use forward::{Formulation, ForwardOptions, forward};
pub use function::{ClosureFunction, Constant, MotionFunction, TimeFunction};
pub use mass::{PartMassProperties, has_default_masses, mass_properties_table};
pub use mass_text::mass_properties_text;
pub use mechanism::{
    DEFAULT_END_TIME, DEFAULT_STEPS, LoadedMechanism, Mechanism, SimulationSettings,
};
pub use run::{SimulationRun, simulate_loaded};
pub use simulate::{JointSeries, MarkerSeries, SimulationOptions, SimulationResults, simulate};
pub use solve::{
    Assembly, assemble, compute_constraint_jacobian, compute_residuals, displace, get_residuals,
    solve_position,
};
pub use stages::{get_joint_rates, solve_acceleration, solve_forces, solve_velocity};
pub use summary::{MarkerReading, PeakDriver, Reading, SimulationSummary, ViolationSummary};
pub use trajectory_drive::with_trajectory;
pub use verify::{RedundantEquation, VerifyOptions, VerifyReport, verify};
pub use violations::{FLOOR_TOLERANCE, FloorSubject, LIMIT_TOLERANCE, Violation};
