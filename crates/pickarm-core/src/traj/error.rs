//! The error enum of the trajectory module.

/// Why a trajectory could not be planned or sampled. Waypoints are numbered from 0
/// (the start); joints are named by [`MotionLimits::name`](super::MotionLimits::name)
/// (or their 1-based position when unnamed).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrajError {
    /// No joints: the limits list is empty.
    #[error("no joints: a trajectory needs the limits of at least one joint")]
    NoJoints,
    /// Fewer than two waypoints (a start and a goal are needed).
    #[error("{count} waypoint(s) given: a trajectory needs at least a start and a goal")]
    TooFewWaypoints {
        /// Waypoints given.
        count: usize,
    },
    /// A waypoint has a different number of values than there are joints.
    #[error("waypoint {waypoint} ({role}) has {got} joint value(s), expected {expected}")]
    WrongJointCount {
        /// Waypoint index (0 = start).
        waypoint: usize,
        /// `start`, `via 1`, ..., `goal`.
        role: String,
        /// Number of joints (of limits).
        expected: usize,
        /// Values the waypoint has.
        got: usize,
    },
    /// A waypoint value is NaN or infinite.
    #[error(
        "waypoint {waypoint} ({role}), joint {joint}: {value:e} is not a finite number within 1e6 (rad or m; see the README's Limits section)"
    )]
    NonFinite {
        /// Waypoint index (0 = start).
        waypoint: usize,
        /// `start`, `via 1`, ..., `goal`.
        role: String,
        /// The joint.
        joint: String,
        /// The value.
        value: f64,
    },
    /// A velocity, acceleration or jerk limit is not a positive finite number.
    #[error(
        "joint {joint}: max {which} {value:e} must be a finite number from 1e-9 to 1e12 (SI: rad or m per s, s², s³)"
    )]
    InvalidLimit {
        /// The joint.
        joint: String,
        /// `velocity`, `acceleration` or `jerk`.
        which: &'static str,
        /// The limit given.
        value: f64,
    },
    /// A waypoint lies outside its joint's range.
    #[error(
        "waypoint {waypoint} ({role}), joint {joint}: {value} {unit} is outside the joint range \
         [{lower}, {upper}] {unit}"
    )]
    OutsideRange {
        /// Waypoint index (0 = start).
        waypoint: usize,
        /// `start`, `via 1`, ..., `goal`.
        role: String,
        /// The joint.
        joint: String,
        /// The joint's index (0 = the first joint).
        index: usize,
        /// The value (rad or m).
        value: f64,
        /// Lower end of the range (rad or m).
        lower: f64,
        /// Upper end of the range (rad or m).
        upper: f64,
        /// `rad` or `m`.
        unit: &'static str,
    },
    /// Ruckig could not compute a segment; its message.
    #[error("segment {segment} (waypoint {segment} to {}): Ruckig failed: {message}", .segment + 1)]
    Ruckig {
        /// Segment index (0 = from the start to the next waypoint).
        segment: usize,
        /// Ruckig's message.
        message: String,
    },
    /// Every waypoint the same: nothing moves, so there is nothing to simulate.
    #[error("the trajectory has zero duration (every waypoint is the same): nothing to simulate")]
    ZeroDuration,
    /// A sample step that is not a positive finite number of seconds.
    #[error("sample step must be a positive number of seconds, got {dt}")]
    InvalidStep {
        /// The step given (s).
        dt: f64,
    },
    /// The sample step is so small that the samples would not fit in memory.
    #[error(
        "a step of {dt} s over {duration} s gives {samples} samples, more than {max}: use a larger step"
    )]
    TooManySamples {
        /// The step (s).
        dt: f64,
        /// The trajectory's duration (s).
        duration: f64,
        /// Samples it would take.
        samples: f64,
        /// The most allowed ([`MAX_SAMPLES`](super::MAX_SAMPLES)).
        max: usize,
    },
    /// A caller buffer of the wrong length.
    #[error("buffer `{buffer}` has {got} entries, the trajectory has {expected} joints")]
    BufferLength {
        /// `q`, `qd` or `qdd`.
        buffer: &'static str,
        /// The trajectory's joint count.
        expected: usize,
        /// The buffer's length.
        got: usize,
    },
}
