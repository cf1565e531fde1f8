//! The mass-properties table as text: what `info` and `verify` print.
use crate::model::DisplayUnits;

use super::mass::PartMassProperties;
use super::mechanism::Mechanism;
use super::verify::VerifyReport;

/// A number in short scientific notation, 0 as `0` (inertias span many decades).
fn sci(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0".into()
    } else {
        format!("{x:.3e}")
    }
}

/// Every part's mass, centre of mass (display length unit) and inertia about it
/// (kg·m²), where each came from, and the caveat when some were made up.
pub fn mass_properties_text(
    parts: &[PartMassProperties],
    default_masses: bool,
    units: DisplayUnits,
) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "mass properties (world axes at q = 0; CoM in {}, inertia about the CoM in kg·m²):",
        units.length.symbol()
    );
    let rows: Vec<Vec<String>> = parts
        .iter()
        .map(|p| {
            let i = p.inertia;
            let cm = p.cm.map(|c| units.length_to(c, units.length.decimals()));
            vec![
                p.name.clone(),
                format!("{:?}", p.origin).to_lowercase(),
                String::new(),
                p.mass.map_or("-".into(), |m| format!("{m:.4}")),
                cm.join(" "),
                [i[0][0], i[1][1], i[2][2]].map(sci).join(" "),
                [i[0][1], i[0][2], i[1][2]].map(sci).join(" "),
            ]
        })
        .collect();
    let header = [
        "part",
        "from",
        "",
        "mass [kg]",
        "CoM",
        "Ixx Iyy Izz",
        "Ixy Ixz Iyz",
    ]
    .map(String::from);
    s.push_str(&crate::text::table(&header, &rows, 3));
    if default_masses {
        let _ = writeln!(
            s,
            "note: parts marked `default` were made up (solid aluminium cylinders along the links): torques are estimates"
        );
    }
    s
}

impl VerifyReport {
    /// What `pickarm verify` prints: the mechanism (and whether it was generated), its
    /// mass properties, then [`VerifyReport::to_text`].
    pub fn to_text_with_parts(&self, mech: &Mechanism) -> String {
        let mut s = format!(
            "model: {}{}\n",
            mech.name(),
            if mech.is_generated() {
                " (mechanism generated from the D-H rows)"
            } else {
                ""
            }
        );
        s.push_str(&mass_properties_text(
            &self.mass_properties,
            self.default_masses,
            mech.display_units(),
        ));
        s.push_str(&self.to_text());
        s
    }
}
