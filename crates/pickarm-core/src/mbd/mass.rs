//! The mass-properties table of a mechanism (what `info` and `verify` print).
use serde::Serialize;

use super::element::MassOrigin;
use super::mechanism::Mechanism;

/// One part's mass properties, SI, world axes at the declared (assembly) positions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartMassProperties {
    /// Part name.
    pub name: String,
    /// Mass (kg); `None` when the file gave none (kinematics only).
    pub mass: Option<f64>,
    /// Centre of mass, world (m).
    pub cm: [f64; 3],
    /// Inertia about the centre of mass, world axes (kg m^2), rows.
    pub inertia: [[f64; 3]; 3],
    /// Where the numbers came from: `declared`, `density` or `default` (made up: a solid
    /// aluminium cylinder along the link; torques are then estimates).
    pub origin: MassOrigin,
}

/// Every moving part's mass properties (ground excluded), in part order.
pub fn mass_properties_table(mech: &Mechanism) -> Vec<PartMassProperties> {
    mech.parts[1..]
        .iter()
        .map(|p| PartMassProperties {
            name: p.name.clone(),
            mass: p.mass,
            cm: [p.cm.x, p.cm.y, p.cm.z],
            inertia: [0, 1, 2].map(|r| [0, 1, 2].map(|c| p.inertia[(r, c)])),
            origin: p.mass_origin,
        })
        .collect()
}

/// Whether any part's mass properties were made up from defaults.
pub fn has_default_masses(mech: &Mechanism) -> bool {
    mech.parts[1..]
        .iter()
        .any(|p| p.mass_origin == MassOrigin::Default)
}
