//! A payload (the fruit) and a gripper added to the arm's last part, for a study's
//! mass properties, torques and reactions.
//!
//! The added masses are given in the gripper frame (the model's tool frame at the
//! declared configuration, every joint at 0) and combined with the part's own mass
//! properties by the parallel-axis theorem ([`Inertial::combine`]) in a new mechanism
//! ([`Mechanism::with_added_mass`]), for TOML and URDF models alike: the masses are a
//! parameter of the run, the model file is not touched.
use nalgebra::{Matrix3, Vector3};

use super::error::StudyError;
use crate::kinematics::gripper_pose;
use crate::mbd::{LoadedMechanism, Mechanism, PartId};
use crate::model::{Inertial, Model, fixed};

/// A rigid mass added to the arm's last part: the gripper, or the fruit it holds.
#[derive(Debug, Clone, PartialEq)]
pub struct AddedMass {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the gripper (tool) frame (m).
    pub cm: Vector3<f64>,
    /// Inertia about the centre of mass, gripper-frame axes (kg m^2); zero for a point
    /// mass.
    pub inertia: Matrix3<f64>,
}

impl AddedMass {
    /// A point mass `mass` (kg) at `cm` (gripper frame, m).
    pub fn point(mass: f64, cm: Vector3<f64>) -> Self {
        Self {
            mass,
            cm,
            inertia: Matrix3::zeros(),
        }
    }

    /// A solid sphere of `mass` (kg) and `radius` (m) centred at `cm` (a fruit).
    pub fn sphere(mass: f64, radius: f64, cm: Vector3<f64>) -> Self {
        Self {
            mass,
            cm,
            inertia: Matrix3::identity() * (0.4 * mass * radius * radius),
        }
    }

    /// A mass as a front end was given it (kg): 0 to
    /// [`MAX_ADDED_MASS`](crate::limits::MAX_ADDED_MASS) (`report --payload`,
    /// `--gripper`).
    pub fn check_mass(mass: f64) -> Result<f64, String> {
        let max = crate::limits::MAX_ADDED_MASS;
        if (0.0..=max).contains(&mass) {
            Ok(mass)
        } else {
            Err(format!("the mass must be 0 to {max} kg, got {mass}"))
        }
    }

    /// Finite mass (kg, not negative), centre of mass and inertia: `what` names it.
    pub(super) fn check(&self, what: &str) -> Result<(), StudyError> {
        let ok = self.mass.is_finite()
            && self.mass >= 0.0
            && self.cm.iter().all(|x| x.is_finite())
            && self.inertia.iter().all(|x| x.is_finite());
        if ok {
            Ok(())
        } else {
            Err(StudyError::Options(format!(
                "{what}: mass must be finite and >= 0, centre of mass and inertia finite"
            )))
        }
    }
}

/// The part that carries the gripper: the part of the marker `gripper` if there is
/// one, else the last moving part.
pub fn gripper_part(mech: &Mechanism) -> PartId {
    mech.marker_id("gripper")
        .map(|m| mech.marker(m).part())
        .filter(|p| *p != PartId::GROUND)
        .unwrap_or_else(|| {
            mech.part_id(mech.parts().last().map_or("ground", |p| p.name()))
                .unwrap_or(PartId::GROUND)
        })
}

/// What [`with_added_masses`] did.
#[derive(Debug, Clone)]
pub struct AddedMasses {
    /// The mechanism with the masses added.
    pub loaded: LoadedMechanism,
    /// The part they were added to.
    pub part: String,
    /// Rows for the mass table: `(what, mass, world cm)`.
    pub rows: Vec<(String, f64, Vector3<f64>)>,
    /// A sentence for the report.
    pub note: String,
}

/// The model's mechanism with `added` (name, mass) combined into the gripper's part,
/// for any model format: [`Mechanism::with_added_mass`] (the masses are a parameter of
/// the run; the model file is not touched). `model` is the model the study runs;
/// `loaded` its mechanism as loaded.
pub fn with_added_masses(
    model: &Model,
    loaded: &LoadedMechanism,
    added: &[(&str, &AddedMass)],
) -> Result<AddedMasses, StudyError> {
    for (what, m) in added {
        m.check(what)?;
    }
    let mech = &loaded.mechanism;
    let part_id = gripper_part(mech);
    if part_id == PartId::GROUND {
        return Err(StudyError::Options(
            "the gripper and payload go on the arm's last moving part, and this mechanism has none"
                .into(),
        ));
    }
    let world_from_gripper = gripper_pose(model, &model.zero_configuration());
    let mut rows = Vec::new();
    let mut with_masses = mech.clone();
    for (what, m) in added {
        let r = world_from_gripper.rotation;
        let world = Inertial {
            mass: m.mass,
            cm: world_from_gripper.transform_point(&m.cm),
            inertia: r * m.inertia * r.transpose(),
        };
        rows.push((what.to_string(), m.mass, world.cm));
        with_masses = with_masses.with_added_mass(part_id, &world);
    }
    let part = with_masses.part(part_id);
    let names = added.iter().map(|a| a.0).collect::<Vec<_>>().join(" and ");
    let units = model.display_units();
    let cm = part.cm();
    let note = format!(
        "The {names} ({}) are added to part `{}`: its mass is {} kg with them, centre of mass \
         [{}, {}, {}] {} at the reference configuration (parallel-axis theorem); torques \
         and reactions include them.",
        rows.iter()
            .map(|(w, m, _)| format!("{w} {} kg", fixed(*m, 3)))
            .collect::<Vec<_>>()
            .join(", "),
        part.name(),
        fixed(part.mass().unwrap_or(0.0), 3),
        units.length.number(cm.x),
        units.length.number(cm.y),
        units.length.number(cm.z),
        units.length.symbol(),
    );
    let part = part.name().to_string();
    Ok(AddedMasses {
        loaded: LoadedMechanism {
            mechanism: with_masses,
            ..loaded.clone()
        },
        part,
        rows,
        note,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_added_mass_is_0_to_10000_kg() {
        assert_eq!(AddedMass::check_mass(0.0), Ok(0.0));
        assert_eq!(AddedMass::check_mass(1e4), Ok(1e4));
        assert_eq!(
            AddedMass::check_mass(10000.5).unwrap_err(),
            "the mass must be 0 to 10000 kg, got 10000.5"
        );
        assert_eq!(
            AddedMass::check_mass(-1.0).unwrap_err(),
            "the mass must be 0 to 10000 kg, got -1"
        );
        assert!(AddedMass::check_mass(f64::NAN).is_err());
    }
}
