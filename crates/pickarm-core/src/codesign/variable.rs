//! Design variables of a scenario study: what each one sets (a D-H field, a URDF joint's
//! origin, the mounting, the drives, the platform's step) and the values it may take.
use serde::Serialize;

/// A D-H field of a model-file row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DhField {
    /// Link length `a` (length unit).
    A,
    /// Link offset `d` (length unit).
    D,
    /// Link twist `alpha` (angle unit).
    Alpha,
    /// Joint angle offset `theta` (angle unit).
    Theta,
}

impl DhField {
    /// The key in a model file's `[[robot.links]]` row.
    pub fn key(self) -> &'static str {
        match self {
            Self::A => "a",
            Self::D => "d",
            Self::Alpha => "alpha",
            Self::Theta => "theta",
        }
    }
}

/// A field of a URDF joint's `<origin>` (m and rad, as URDF writes them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OriginField {
    /// `xyz[0]`.
    X,
    /// `xyz[1]`.
    Y,
    /// `xyz[2]`.
    Z,
    /// `rpy[0]`.
    Roll,
    /// `rpy[1]`.
    Pitch,
    /// `rpy[2]`.
    Yaw,
}

impl OriginField {
    /// The index into `xyz` (0..3) or `rpy` (3..6).
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A field of the robot's mounting in the task's world (the scenario's `[base]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseField {
    /// `translation[0]`: along the row.
    X,
    /// `translation[1]`: across the aisle (the distance to the plant line).
    Y,
    /// `translation[2]`: the platform height.
    Z,
    /// `rpy[2]`: the heading about the vertical.
    Yaw,
}

/// What a design variable sets.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableTarget {
    /// A D-H field of row `link` (0-based) of a TOML model.
    Dh {
        /// 0-based D-H row.
        link: usize,
        /// The field.
        field: DhField,
    },
    /// A URDF joint's origin field; `joint` indexes the URDF's joints as written.
    Origin {
        /// Index into the URDF's joints.
        joint: usize,
        /// The field.
        field: OriginField,
    },
    /// The robot's mounting in the task's world.
    Base(BaseField),
    /// A factor on the velocity limit of one joint (chain index) or of all.
    SpeedScale(Option<usize>),
    /// A factor on the acceleration limit of one joint (chain index) or of all.
    AccelerationScale(Option<usize>),
    /// The platform's step along the row: stops from the first one every `step` until
    /// the scenario's last stop is reached or passed.
    StopSpacing,
}

impl VariableTarget {
    /// The kind's name in study files.
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Dh { .. } => "link",
            Self::Origin { .. } => "joint",
            Self::Base(_) => "base",
            Self::SpeedScale(_) => "speed_scale",
            Self::AccelerationScale(_) => "acceleration_scale",
            Self::StopSpacing => "stop_spacing",
        }
    }
}

/// What a variable's value is in SI.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// A length (m).
    Length,
    /// An angle (rad).
    Angle,
    /// A factor (1).
    Factor,
}

impl Quantity {
    /// The SI unit's symbol.
    pub fn si_unit(self) -> &'static str {
        match self {
            Self::Length => "m",
            Self::Angle => "rad",
            Self::Factor => "1",
        }
    }
}

/// The values a variable may take within its bounds.
#[derive(Debug, Clone, PartialEq)]
pub enum Domain {
    /// Any value.
    Continuous,
    /// `lower + k * step`.
    Step(f64),
    /// One of the listed values (ascending).
    Values(Vec<f64>),
}

/// A design variable of a scenario study.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name used in reports.
    pub name: String,
    /// What it sets.
    pub target: VariableTarget,
    /// `[lower, upper]` in the file's unit of the quantity (the model's for arm fields,
    /// the scenario's for the mounting and the platform).
    pub bounds: [f64; 2],
    /// The values it may take.
    pub domain: Domain,
    /// What the value is.
    pub quantity: Quantity,
    /// Factor from the file's unit to SI.
    pub to_si: f64,
    /// The file unit's symbol (`mm`, `deg`, `1`).
    pub unit: String,
}

impl Variable {
    /// `x` moved onto the domain: clamped into the bounds, then to the nearest step or
    /// listed value (ties to the lower one).
    pub fn snap(&self, x: f64) -> f64 {
        let [lo, hi] = self.bounds;
        let x = x.clamp(lo, hi);
        match &self.domain {
            Domain::Continuous => x,
            Domain::Step(step) => {
                let k = ((x - lo) / step).round();
                let top = ((hi - lo) / step + 1e-9).floor();
                lo + k.min(top) * step
            }
            Domain::Values(values) => {
                let mut best = values[0];
                for &v in values {
                    if (v - x).abs() < (best - x).abs() {
                        best = v;
                    }
                }
                best
            }
        }
    }

    /// Whether the variable is one of the arm's lengths (counted by `reach_sum`).
    pub fn is_arm_length(&self) -> bool {
        match self.target {
            VariableTarget::Dh { field, .. } => matches!(field, DhField::A | DhField::D),
            VariableTarget::Origin { field, .. } => {
                matches!(field, OriginField::X | OriginField::Y | OriginField::Z)
            }
            _ => false,
        }
    }
}
