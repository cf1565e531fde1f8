//! Joint-limit, joint-speed and floor-clearance violations found during a simulation,
//! in report form; `tracker.rs` finds them.
/// Depth below the floor (m) tolerated before a clearance violation is reported.
pub const FLOOR_TOLERANCE: f64 = 1e-9;

/// Excess over a joint limit (rad or m) tolerated before a violation is reported (a
/// drive that just reaches its limit, like the paper's shoulder at -90 deg, is not one).
pub const LIMIT_TOLERANCE: f64 = 1e-9;

/// What went below the floor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FloorSubject {
    /// A part's geometry (its lowest point).
    Part,
    /// A marker's origin.
    Marker,
}

impl FloorSubject {
    /// `part` or `marker`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Part => "part",
            Self::Marker => "marker",
        }
    }
}

/// A violation found by [`simulate`](super::simulate). Times in s, values SI.
#[derive(Debug, Clone, PartialEq)]
pub enum Violation {
    /// A joint left its range.
    JointLimit {
        /// Joint name.
        joint: String,
        /// First time outside the range (root-found between steps).
        time: f64,
        /// The limit crossed first (rad or m).
        limit: f64,
        /// The most extreme displacement over the run (rad or m).
        extreme: f64,
        /// When it was reached.
        extreme_time: f64,
    },
    /// A joint moved faster than its declared `max_velocity`.
    Speed {
        /// Joint name.
        joint: String,
        /// First time above the limit (root-found between steps).
        time: f64,
        /// The speed limit (rad/s or m/s).
        limit: f64,
        /// The highest speed over the run (rad/s or m/s, a magnitude).
        peak: f64,
        /// When it was reached.
        peak_time: f64,
    },
    /// A part or marker went below the floor.
    Floor {
        /// Part or marker.
        subject: FloorSubject,
        /// Its name.
        name: String,
        /// The part (the marker's part, or the part itself).
        part: String,
        /// First time below the floor (root-found between steps).
        time: f64,
        /// Greatest depth below the floor over the run (m).
        depth: f64,
        /// When it was reached.
        deepest_time: f64,
    },
}

impl Violation {
    /// `"joint_limit"`, `"speed"` or `"floor"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::JointLimit { .. } => "joint_limit",
            Self::Speed { .. } => "speed",
            Self::Floor { .. } => "floor",
        }
    }
    /// First time of the violation (s).
    pub fn time(&self) -> f64 {
        match self {
            Self::JointLimit { time, .. } | Self::Speed { time, .. } | Self::Floor { time, .. } => {
                *time
            }
        }
    }
    /// The joint, part or marker name.
    pub fn name(&self) -> &str {
        match self {
            Self::JointLimit { joint, .. } | Self::Speed { joint, .. } => joint,
            Self::Floor { name, .. } => name,
        }
    }
}
