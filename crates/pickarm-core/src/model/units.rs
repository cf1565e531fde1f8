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

    /// Decimals that show a length to 0.1 mm in this unit: 1 for mm, 4 for m.
    pub fn decimals(self) -> usize {
        match self {
            Self::Millimetre => 1,
            Self::Metre => 4,
        }
    }

    /// Checks coordinates given in this unit: each at most
    /// [`MAX_LENGTH`](crate::limits::MAX_LENGTH) (1000 km) in magnitude; the message
    /// names the first beyond it in this unit.
    pub fn check_coordinates(self, coordinates: &[f64]) -> Result<(), String> {
        let max = crate::limits::MAX_LENGTH;
        match coordinates.iter().find(|x| (*x * self.to_si()).abs() > max) {
            Some(x) => Err(crate::limits::exceeded(
                "a coordinate",
                format!("{x:e} {}", self.symbol()),
                format!("{:e} {} (1000 km)", max * self.from_si(), self.symbol()),
            )),
            None => Ok(()),
        }
    }

    /// The length `v` (m) in this unit to 0.1 mm, with the symbol: `425.0 mm`,
    /// `0.4250 m`.
    pub fn format(self, v: f64) -> String {
        format!("{} {}", self.number(v), self.symbol())
    }

    /// The length `v` (m) in this unit to 0.1 mm, without the symbol.
    pub fn number(self, v: f64) -> String {
        fixed(v * self.from_si(), self.decimals())
    }
}

/// `x` with at most `decimals` decimals, trailing zeros dropped (`0.7071`, `1`, `-0.5`).
pub fn fixed_trimmed(x: f64, decimals: usize) -> String {
    let s = fixed(x, decimals);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// `x` with `decimals` decimals, `-0` printed as `0` and infinities as `inf`.
pub fn fixed(x: f64, decimals: usize) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let s = format!("{x:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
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

    /// Decimals that show an angle to 0.01 deg in this unit: 2 for deg, 4 for rad.
    pub fn decimals(self) -> usize {
        match self {
            Self::Degree => 2,
            Self::Radian => 4,
        }
    }

    /// The angle `v` (rad) in this unit to 0.01 deg, with the symbol: `90.00 deg`,
    /// `1.5708 rad`.
    pub fn format(self, v: f64) -> String {
        format!("{} {}", self.number(v), self.symbol())
    }

    /// The angle `v` (rad) in this unit to 0.01 deg, without the symbol.
    pub fn number(self, v: f64) -> String {
        fixed(v * self.from_si(), self.decimals())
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

impl DisplayUnits {
    /// A length (m) in the display unit: [`LengthUnit::format`].
    pub fn length(&self, v: f64) -> String {
        self.length.format(v)
    }
    /// An angle (rad) in the display unit: [`AngleUnit::format`].
    pub fn angle(&self, v: f64) -> String {
        self.angle.format(v)
    }
    /// A joint value (rad for revolute, m for prismatic) in the display unit.
    pub fn joint(&self, kind: super::joint::JointKind, v: f64) -> String {
        match kind {
            super::joint::JointKind::Revolute => self.angle(v),
            super::joint::JointKind::Prismatic => self.length(v),
        }
    }
}

impl Default for DisplayUnits {
    fn default() -> Self {
        Self {
            length: LengthUnit::Metre,
            angle: AngleUnit::Radian,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::LengthUnit;

    #[test]
    fn coordinates_within_1000_km() {
        assert_eq!(
            LengthUnit::Millimetre.check_coordinates(&[1e9, -1e9, 0.0]),
            Ok(())
        );
        assert_eq!(
            LengthUnit::Millimetre
                .check_coordinates(&[0.0, 1e10, 0.0])
                .unwrap_err(),
            "a coordinate is 1e10 mm, more than the limit of 1e9 mm (1000 km) (see the README's Limits section)"
        );
        assert_eq!(LengthUnit::Metre.check_coordinates(&[1e6]), Ok(()));
        assert!(LengthUnit::Metre.check_coordinates(&[-1.5e6]).is_err());
    }
}
