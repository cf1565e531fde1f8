//! Joint-space trajectories: per-joint motion limits (velocity, acceleration, jerk) and
//! time-optimal, jerk-limited, time-synchronised motion through waypoints, computed by
//! Ruckig (the rsruckig port).
//!
//! [`motion_limits`] reads a model's `max_velocity`, `max_acceleration` and `max_jerk`
//! (with documented defaults, [`MotionLimits::of_joint`]); [`MotionLimits::scaled`],
//! [`MotionLimits::time_scaled`] and the `with_*` methods adjust them.
//! [`plan_trajectory`] computes one rest-to-rest [`Segment`] per pair of consecutive
//! waypoints (the arm stops at every via) into a [`Trajectory`], which samples positions,
//! velocities and accelerations at any time ([`Trajectory::sample`],
//! [`Trajectory::sample_into`] without allocating, [`Trajectory::samples`] on a grid).
//! [`TrajectoryReport`] is its serialisable form. To drive a multibody mechanism with a
//! trajectory, see [`mbd::with_trajectory`](crate::mbd::with_trajectory).
//!
//! SI units throughout: s, rad or m (per s, s^2, s^3).
//!
//! ```
//! use pickarm_core::model::builtin_model;
//! use pickarm_core::traj::{motion_limits, plan_trajectory};
//! let model = builtin_model("eggplant").unwrap();
//! let limits = motion_limits(&model);
//! let start = vec![0.0; 4];
//! let via = vec![0.5, 0.3, -0.4, 0.2];
//! let traj = plan_trajectory(&limits, &[start.clone(), via.clone(), start]).unwrap();
//! assert_eq!(traj.segments().len(), 2);
//! let (q, qd, _) = traj.sample(traj.segments()[1].start_time());
//! assert_eq!(q, via); // at rest at the via
//! assert!(qd.iter().all(|v| *v == 0.0));
//! ```

mod error;
mod limits;
mod plan;
mod text;
mod trajectory;

pub use error::TrajError;
pub use limits::{
    DEFAULT_ACCELERATION_PER_VELOCITY, DEFAULT_JERK_PER_ACCELERATION, DEFAULT_PRISMATIC_VELOCITY,
    DEFAULT_REVOLUTE_VELOCITY, MotionLimits, defaulted_limits, defaulted_limits_note,
    motion_limits,
};
pub use plan::plan_trajectory;
pub use trajectory::{MAX_SAMPLES, Segment, TrajSample, Trajectory, TrajectoryReport};
