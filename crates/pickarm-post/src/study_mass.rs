//! Mass properties in a study: the table of every part, and a payload (the fruit) and
//! a gripper added to the arm's last part.
//!
//! The added masses are given in the gripper frame (the model's tool frame at the
//! declared configuration, every joint at 0) and combined with the part's own mass
//! properties by the parallel-axis theorem ([`Inertial::combine`]). The mechanism is
//! immutable, so the combined part is written into the model file's spec and the
//! mechanism compiled again: a file with `[[mechanism.parts]]` gets that part's `mass`,
//! `cm` and `inertia` replaced; a file whose mechanism is generated from the robot
//! chain gets its generated parts, markers and joints written out first (same names,
//! same geometry). URDF models are not supported yet (the report says so).
use nalgebra::{Matrix3, Vector3};
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::mbd::{
    Geometry, JointType, LoadedMechanism, MassOrigin, Mechanism, PartId, mass_properties_table,
};
use pickarm_core::model::{
    CylinderSpec, GeometrySpec, Inertial, MarkerSpec, MechanismJointSpec, MechanismSpec, Model,
    PartSpec, compile, parse_spec, resolve_model_source,
};
use pickarm_core::spatial::rpy_from_rotation;
use toml::Spanned;

use crate::error::{PostError, Result};
use crate::report::Block;
use crate::study::fmt;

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

    fn check(&self, what: &str) -> Result<()> {
        let ok = self.mass.is_finite()
            && self.mass >= 0.0
            && self.cm.iter().all(|x| x.is_finite())
            && self.inertia.iter().all(|x| x.is_finite());
        if ok {
            Ok(())
        } else {
            Err(PostError::Options(format!(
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
    /// The mechanism with the masses added (`None`: not applied, see `note`).
    pub loaded: Option<LoadedMechanism>,
    /// The part they were added to.
    pub part: String,
    /// Rows for the mass table: `(what, mass, world cm)`.
    pub rows: Vec<(String, f64, Vector3<f64>)>,
    /// A sentence for the report.
    pub note: String,
}

/// The model's mechanism with `added` (name, mass) combined into the gripper's part.
/// `model` is the model the study runs; `loaded` its mechanism as loaded.
pub fn with_added_masses(
    model_source: &str,
    model: &Model,
    loaded: &LoadedMechanism,
    added: &[(&str, &AddedMass)],
) -> Result<AddedMasses> {
    for (what, m) in added {
        m.check(what)?;
    }
    let mech = &loaded.mechanism;
    let part_id = gripper_part(mech);
    let part = mech.part(part_id);
    let world_from_gripper = gripper_pose(model, &model.zero_configuration());
    let mut total = Inertial {
        mass: part.mass().unwrap_or(0.0),
        cm: part.cm(),
        inertia: *part.inertia(),
    };
    let mut rows = Vec::new();
    for (what, m) in added {
        let r = world_from_gripper.rotation;
        let world = Inertial {
            mass: m.mass,
            cm: world_from_gripper.transform_point(&m.cm),
            inertia: r * m.inertia * r.transpose(),
        };
        rows.push((what.to_string(), m.mass, world.cm));
        total = total.combine(&world);
    }
    let names = added.iter().map(|a| a.0).collect::<Vec<_>>().join(" and ");
    let source = resolve_model_source(model_source)?;
    if source.urdf {
        return Ok(AddedMasses {
            loaded: None,
            part: part.name().to_string(),
            rows,
            note: format!(
                "The {names} could not be added: adding masses to a URDF model is not supported yet \
                 (add them to the tip link's <inertial> in the URDF)."
            ),
        });
    }
    let mut spec = parse_spec(&source.text, &source.file)?;
    let ls = model.display_units().length.from_si();
    let asc = model.display_units().angle.from_si();
    let generated = spec
        .mechanism
        .as_ref()
        .is_none_or(|m| m.get_ref().parts.is_empty());
    let mut mspec = spec.mechanism.take().map_or_else(
        || MechanismSpec {
            gravity: None,
            floor: None,
            parts: Vec::new(),
            markers: Vec::new(),
            joints: Vec::new(),
            motions: Vec::new(),
        },
        |m| m.into_inner(),
    );
    if generated {
        write_generated(mech, &mut mspec, ls, asc)?;
    }
    let target = mspec
        .parts
        .iter_mut()
        .find(|p| p.get_ref().name.get_ref() == part.name())
        .ok_or_else(|| {
            PostError::Other(format!(
                "part `{}` not found in the model file's mechanism",
                part.name()
            ))
        })?;
    let p = target.get_mut();
    let t = total.inertia * (ls * ls);
    p.mass = Some(sp(total.mass));
    p.cm = Some(sp([total.cm.x * ls, total.cm.y * ls, total.cm.z * ls]));
    p.inertia = Some(sp([
        t[(0, 0)],
        t[(1, 1)],
        t[(2, 2)],
        t[(0, 1)],
        t[(0, 2)],
        t[(1, 2)],
    ]));
    p.density = None;
    spec.mechanism = Some(sp(mspec));
    let robot = match spec.robot {
        Some(_) => Some(compile(&spec, &source.text, &source.file)?),
        None => None,
    };
    let mut recompiled =
        pickarm_core::mbd::compile_mechanism(&spec, robot, &source.text, &source.file)?;
    // The same run as before: grid and output markers (a written-out generated
    // mechanism would otherwise report every marker).
    let outputs: Option<Vec<_>> = loaded
        .settings
        .outputs
        .iter()
        .map(|&id| recompiled.mechanism.marker_id(mech.marker(id).name()))
        .collect();
    recompiled.settings.end = loaded.settings.end;
    recompiled.settings.steps = loaded.settings.steps;
    if let Some(outputs) = outputs {
        recompiled.settings.outputs = outputs;
    }
    if recompiled.mechanism.parts().len() != mech.parts().len()
        || recompiled.mechanism.joints().len() != mech.joints().len()
    {
        return Err(PostError::Other(
            "adding the masses changed the mechanism's structure".into(),
        ));
    }
    let (recompiled, _) = recompiled.with_default_drive();
    let lsym = model.display_units().length.symbol();
    Ok(AddedMasses {
        loaded: Some(recompiled),
        part: part.name().to_string(),
        note: format!(
            "The {names} ({}) are added to part `{}`: its mass is {} kg with them, centre of mass \
             [{}, {}, {}] {lsym} at the reference configuration (parallel-axis theorem); torques \
             and reactions include them.",
            rows.iter()
                .map(|(w, m, _)| format!("{w} {} kg", fmt(*m, 3)))
                .collect::<Vec<_>>()
                .join(", "),
            part.name(),
            fmt(total.mass, 3),
            fmt(total.cm.x * ls, 1),
            fmt(total.cm.y * ls, 1),
            fmt(total.cm.z * ls, 1),
        ),
        rows,
    })
}

fn sp<T>(v: T) -> Spanned<T> {
    Spanned::new(0..0, v)
}

/// Writes a generated mechanism's parts (mass properties and cylinder), markers and
/// joints into `m` in file units, so that one part can be edited.
fn write_generated(mech: &Mechanism, m: &mut MechanismSpec, ls: f64, asc: f64) -> Result<()> {
    let v3 = |v: &Vector3<f64>| [v.x * ls, v.y * ls, v.z * ls];
    for p in &mech.parts()[1..] {
        let geometry = match p.geometry() {
            Some(Geometry::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            }) => Some(sp(GeometrySpec {
                cylinder: Some(sp(CylinderSpec {
                    from: sp(v3(from)),
                    to: sp(v3(to)),
                    radius: sp(radius * ls),
                    inner_radius: (*inner_radius > 0.0).then(|| sp(inner_radius * ls)),
                })),
                cuboid: None,
            })),
            _ => None,
        };
        let t = p.inertia() * (ls * ls);
        m.parts.push(sp(PartSpec {
            name: sp(p.name().to_string()),
            mass: p.mass().map(sp),
            cm: Some(sp(v3(&p.cm()))),
            inertia: Some(sp([
                t[(0, 0)],
                t[(1, 1)],
                t[(2, 2)],
                t[(0, 1)],
                t[(0, 2)],
                t[(1, 2)],
            ])),
            geometry,
            density: None,
        }));
    }
    for (k, mk) in mech.markers().iter().enumerate() {
        let id = mech
            .marker_id(mk.name())
            .filter(|id| id.index() == k)
            .ok_or_else(|| PostError::Other(format!("marker `{}` is ambiguous", mk.name())))?;
        let pose = mech.declared_marker_pose(id);
        m.markers.push(sp(MarkerSpec {
            name: sp(mk.name().to_string()),
            part: sp(mech.part(mk.part()).name().to_string()),
            position: Some(sp(v3(&pose.translation))),
            rpy: Some(sp(rpy_from_rotation(&pose.rotation).map(|a| a * asc))),
        }));
    }
    for j in mech.joints() {
        let kind = match j.kind() {
            JointType::Revolute => "revolute",
            JointType::Translational => "translational",
            JointType::Fixed => "fixed",
            other => {
                return Err(PostError::Other(format!(
                    "generated joint `{}` of type {} cannot be written",
                    j.name(),
                    other.name()
                )));
            }
        };
        m.joints.push(sp(MechanismJointSpec {
            name: sp(j.name().to_string()),
            kind: sp(kind.to_string()),
            i: sp(mech.marker(j.i()).name().to_string()),
            j: sp(mech.marker(j.j()).name().to_string()),
            limits: None,
        }));
    }
    Ok(())
}

/// The mass-properties table of a mechanism in the model's units (kg, length unit,
/// kg·unit²), with the added masses as extra rows, and the sentences under it.
pub fn mass_blocks(
    mech: &Mechanism,
    ls: f64,
    lsym: &str,
    added: Option<&AddedMasses>,
) -> Vec<Block> {
    let table = mass_properties_table(mech);
    let origin = |o: MassOrigin| match o {
        MassOrigin::Declared => "declared",
        MassOrigin::Density => "from geometry and density",
        MassOrigin::Default => "default (made up)",
    };
    let i2 = ls * ls;
    let mut rows: Vec<Vec<String>> = table
        .iter()
        .map(|p| {
            let i = p.inertia;
            vec![
                p.name.clone(),
                p.mass.map_or("-".into(), |m| fmt(m, 3)),
                fmt(p.cm[0] * ls, 1),
                fmt(p.cm[1] * ls, 1),
                fmt(p.cm[2] * ls, 1),
                sci(i[0][0] * i2),
                sci(i[1][1] * i2),
                sci(i[2][2] * i2),
                sci(i[0][1] * i2),
                sci(i[0][2] * i2),
                sci(i[1][2] * i2),
                origin(p.origin).into(),
            ]
        })
        .collect();
    if let Some(a) = added {
        for (what, m, cm) in &a.rows {
            let mut row = vec![
                format!("+ {what} (on {})", a.part),
                fmt(*m, 3),
                fmt(cm.x * ls, 1),
                fmt(cm.y * ls, 1),
                fmt(cm.z * ls, 1),
            ];
            row.extend(std::iter::repeat_n(String::new(), 6));
            row.push("study option".into());
            rows.push(row);
        }
    }
    let mut blocks = vec![Block::Table {
        header: [
            "part".to_string(),
            "mass [kg]".into(),
            format!("cm x [{lsym}]"),
            format!("cm y [{lsym}]"),
            format!("cm z [{lsym}]"),
            format!("Ixx [kg·{lsym}²]"),
            format!("Iyy [kg·{lsym}²]"),
            format!("Izz [kg·{lsym}²]"),
            format!("Ixy [kg·{lsym}²]"),
            format!("Ixz [kg·{lsym}²]"),
            format!("Iyz [kg·{lsym}²]"),
            "source".into(),
        ]
        .to_vec(),
        rows,
    }];
    blocks.push(Block::Paragraph(
        "Centres of mass (cm) in world coordinates at the reference configuration; inertias about the \
         centre of mass, world axes (tensor entries)."
            .into(),
    ));
    if table.iter().any(|p| p.origin == MassOrigin::Default) {
        blocks.push(Block::Paragraph(default_masses_sentence()));
    }
    if let Some(a) = added {
        blocks.push(Block::Paragraph(a.note.clone()));
    }
    blocks
}

/// The caveat for made-up masses.
pub fn default_masses_sentence() -> String {
    "Parts marked \"default\" had no mass properties in the model file and were made up as solid \
     aluminium cylinders along the links: every torque and reaction of this report is an estimate. \
     Give `mass`, `cm` and `inertia` (or `density` with a geometry) in `[[mechanism.parts]]` for real numbers."
        .into()
}

fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pickarm_core::mbd::LoadedMechanism;

    fn apple5() -> String {
        format!(
            "{}/../pickarm-core/models/examples/apple5.toml",
            env!("CARGO_MANIFEST_DIR")
        )
    }

    fn added(source: &str, masses: &[(&str, &AddedMass)]) -> (Model, LoadedMechanism, AddedMasses) {
        let model = pickarm_core::model::load_model_with(source, &Default::default())
            .unwrap()
            .0;
        let (loaded, _) = LoadedMechanism::load(source, &Default::default())
            .unwrap()
            .with_default_drive();
        let a = with_added_masses(source, &model, &loaded, masses).unwrap();
        (model, loaded, a)
    }

    /// A generated mechanism (apple5: no parts in the file) is written out and the
    /// payload combined into its last part: masses add, the centre of mass moves to the
    /// mass-weighted mean, and the run keeps its outputs and grid.
    #[test]
    fn a_payload_is_added_to_a_generated_mechanism() {
        let payload = AddedMass::sphere(0.3, 0.04, Vector3::new(0.0, 0.0, 0.05));
        let (model, before, a) = added(&apple5(), &[("payload", &payload)]);
        let after = a.loaded.expect("applied");
        let (p0, p1) = (
            gripper_part(&before.mechanism),
            gripper_part(&after.mechanism),
        );
        let (m0, m1) = (before.mechanism.part(p0), after.mechanism.part(p1));
        assert_eq!(m0.name(), "wrist_roll_link");
        assert!((m1.mass().unwrap() - m0.mass().unwrap() - 0.3).abs() < 1e-12);
        let tip = gripper_pose(&model, &model.zero_configuration()).transform_point(&payload.cm);
        let want = (m0.cm() * m0.mass().unwrap() + tip * 0.3) / (m0.mass().unwrap() + 0.3);
        assert!((m1.cm() - want).norm() < 1e-9, "{} vs {want}", m1.cm());
        assert_eq!(after.settings.outputs.len(), before.settings.outputs.len());
        assert_eq!(
            after.mechanism.motions().len(),
            before.mechanism.motions().len()
        );
        // Every other part unchanged; the shoulder torque grows by about m g r at t = 0
        // (arm straight out: the payload 1.2 m from the shoulder axis; the drives'
        // starting accelerations add a few per cent).
        for (a, b) in before.mechanism.parts().iter().zip(after.mechanism.parts()) {
            if a.name() != m0.name() {
                assert!((a.cm() - b.cm()).norm() < 1e-9 && a.mass() == b.mass());
            }
        }
        let run = |l: &LoadedMechanism| {
            let mut o = l.simulation_options();
            o.steps = Some(4);
            pickarm_core::mbd::simulate(&l.mechanism, &o).unwrap()
        };
        let (r0, r1) = (run(&before), run(&after));
        let shoulder =
            |r: &pickarm_core::mbd::SimulationResults| r.joint("shoulder").unwrap().torque[0];
        let extra = shoulder(&r1) - shoulder(&r0);
        let arm = tip.x;
        assert!(
            (extra.abs() - 0.3 * 9.80665 * arm).abs() < 0.05 * 0.3 * 9.80665 * arm,
            "{extra} vs {}",
            0.3 * 9.80665 * arm
        );
    }

    /// A file with declared parts (the paper's arm: parts from density) gets the part's
    /// mass properties replaced; gripper and payload both count.
    #[test]
    fn masses_are_added_to_a_declared_part() {
        let gripper = AddedMass::point(0.5, Vector3::new(0.0, 0.0, -0.02));
        let payload = AddedMass::point(0.2, Vector3::zeros());
        let (_, before, a) = added("eggplant", &[("gripper", &gripper), ("payload", &payload)]);
        let after = a.loaded.clone().expect("applied");
        let p = gripper_part(&before.mechanism);
        assert_eq!(before.mechanism.part(p).name(), "end_effector");
        let m0 = before.mechanism.part(p).mass().unwrap();
        let m1 = after
            .mechanism
            .part(gripper_part(&after.mechanism))
            .mass()
            .unwrap();
        assert!((m1 - m0 - 0.7).abs() < 1e-12);
        assert_eq!(a.rows.len(), 2);
        assert!(a.note.contains("end_effector"));
        let blocks = mass_blocks(&before.mechanism, 1000.0, "mm", Some(&a));
        let Block::Table { rows, .. } = &blocks[0] else {
            panic!()
        };
        assert_eq!(rows.len(), 5 + 2);
        assert!(rows[5][0].starts_with("+ gripper"));
    }
}
