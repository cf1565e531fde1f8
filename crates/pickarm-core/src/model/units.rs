use serde::{Deserialize, Serialize};

use super::joint::JointKind;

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

    /// The length `v` (m) in this unit with `decimals` decimals as Rust prints it (a
    /// tiny negative value keeps its `-`), without the symbol: the CLI's columns.
    pub fn number_to(self, v: f64, decimals: usize) -> String {
        format!("{:.decimals$}", v * self.from_si())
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

/// Every unit-bearing number the front ends and the report print goes through these
/// methods, so the CLI text, `report.md` and the HTML say a value the same way.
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
    pub fn joint(&self, kind: JointKind, v: f64) -> String {
        match kind {
            JointKind::Revolute => self.angle(v),
            JointKind::Prismatic => self.length(v),
        }
    }
    /// Display units per SI unit of a joint kind's values, and the symbol.
    pub fn joint_unit(&self, kind: JointKind) -> (f64, &'static str) {
        match kind {
            JointKind::Revolute => (self.angle.from_si(), self.angle.symbol()),
            JointKind::Prismatic => (self.length.from_si(), self.length.symbol()),
        }
    }
    /// A length (m) to 0.1 mm, number only: [`LengthUnit::number`].
    pub fn length_number(&self, v: f64) -> String {
        self.length.number(v)
    }
    /// An angle (rad) to 0.01 deg, number only: [`AngleUnit::number`].
    pub fn angle_number(&self, v: f64) -> String {
        self.angle.number(v)
    }
    /// A joint value (rad or m) to 0.01 deg or 0.1 mm, number only.
    pub fn joint_number(&self, kind: JointKind, v: f64) -> String {
        match kind {
            JointKind::Revolute => self.angle_number(v),
            JointKind::Prismatic => self.length_number(v),
        }
    }
    /// `[x, y, z]` of a point (m) to 0.1 mm, numbers only.
    pub fn point(&self, p: [f64; 3]) -> String {
        let [x, y, z] = p.map(|c| self.length_number(c));
        format!("[{x}, {y}, {z}]")
    }
    /// A length (m) with `decimals` decimals: [`LengthUnit::number_to`].
    pub fn length_to(&self, v: f64, decimals: usize) -> String {
        self.length.number_to(v, decimals)
    }
    /// `[x, y, z]` of a point (m) with `decimals` decimals ([`Self::length_to`]).
    pub fn point_to(&self, p: [f64; 3], decimals: usize) -> String {
        let [x, y, z] = p.map(|c| self.length_to(c, decimals));
        format!("[{x}, {y}, {z}]")
    }
    /// A length (m) in the display unit, trailing zeros dropped ([`trimmed`]).
    pub fn length_trimmed(&self, v: f64) -> String {
        trimmed(v * self.length.from_si())
    }
    /// An angle (rad) in the display unit, trailing zeros dropped ([`trimmed`]).
    pub fn angle_trimmed(&self, v: f64) -> String {
        trimmed(v * self.angle.from_si())
    }
    /// A joint value with its symbol at fixed decimals: `30.0000 deg`, `12.000 mm` (4
    /// for angles, 3 for lengths, whatever the unit), as the CLI lists joints.
    pub fn joint_fixed(&self, kind: JointKind, v: f64) -> String {
        let (scale, symbol) = self.joint_unit(kind);
        match kind {
            JointKind::Revolute => format!("{:.4} {symbol}", v * scale),
            JointKind::Prismatic => format!("{:.3} {symbol}", v * scale),
        }
    }
    /// A joint range `[lo, hi] unit` with trimmed numbers, or `unlimited` when both ends
    /// are infinite.
    pub fn joint_range(&self, kind: JointKind, [lo, hi]: [f64; 2]) -> String {
        if lo.is_infinite() && hi.is_infinite() {
            return "unlimited".into();
        }
        let (scale, symbol) = self.joint_unit(kind);
        format!(
            "[{}, {}] {symbol}",
            trimmed(lo * scale),
            trimmed(hi * scale)
        )
    }
}

/// `x` with at most 6 decimals, trailing zeros dropped (`180`, `-0.5`, `12.35`): a
/// number read back exactly as written in a model file.
pub fn trimmed(x: f64) -> String {
    fixed_trimmed(x, 6)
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
