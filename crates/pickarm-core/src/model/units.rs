use serde::{Deserialize, Serialize};

/// A length unit a model file may declare.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LengthUnit {
    /// Millimetre (what most arm drawings and the seed paper use).
    #[serde(rename = "mm")]
    Millimetre,
    /// Metre (SI; what URDF uses).
    #[serde(rename = "m")]
    Metre,
}

impl LengthUnit {
    /// Parses a unit name as written in a model file (`"mm"`, `"m"`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "mm" => Some(Self::Millimetre),
            "m" => Some(Self::Metre),
            _ => None,
        }
    }

    /// Metres per unit.
    pub fn to_si(self) -> f64 {
        match self {
            Self::Millimetre => 1e-3,
            Self::Metre => 1.0,
        }
    }

    /// Units per metre (for printing SI values in this unit).
    pub fn from_si(self) -> f64 {
        match self {
            Self::Millimetre => 1e3,
            Self::Metre => 1.0,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Millimetre => "mm",
            Self::Metre => "m",
        }
    }
}

/// An angle unit a model file may declare.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AngleUnit {
    /// Degree.
    #[serde(rename = "deg")]
    Degree,
    /// Radian (SI).
    #[serde(rename = "rad")]
    Radian,
}

impl AngleUnit {
    /// Parses a unit name as written in a model file (`"deg"`, `"rad"`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "deg" => Some(Self::Degree),
            "rad" => Some(Self::Radian),
            _ => None,
        }
    }

    /// Radians per unit.
    pub fn to_si(self) -> f64 {
        match self {
            Self::Degree => std::f64::consts::PI / 180.0,
            Self::Radian => 1.0,
        }
    }

    /// Units per radian.
    pub fn from_si(self) -> f64 {
        match self {
            Self::Degree => 180.0 / std::f64::consts::PI,
            Self::Radian => 1.0,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Degree => "deg",
            Self::Radian => "rad",
        }
    }
}

/// The units a model file was written in: used only to print results the way the
/// user wrote the model (values inside the [`Model`](super::Model) are SI).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DisplayUnits {
    /// Length unit of the file.
    pub length: LengthUnit,
    /// Angle unit of the file.
    pub angle: AngleUnit,
}

impl Default for DisplayUnits {
    fn default() -> Self {
        Self {
            length: LengthUnit::Metre,
            angle: AngleUnit::Radian,
        }
    }
}
