//! Mass properties in a study: the table of every part, with the payload (the fruit)
//! and the gripper that [`pickarm_core::study::with_added_masses`] added to the arm's
//! last part.
use pickarm_core::mbd::{MassOrigin, Mechanism, PartMassProperties, mass_properties_table};
pub use pickarm_core::study::{AddedMass, AddedMasses, gripper_part, with_added_masses};

use crate::report::Block;
use crate::study_blocks::fmt;

/// The mass-properties table of a mechanism in the model's units (kg, length unit,
/// kg·unit²), with the added masses as extra rows, and the sentences under it.
pub fn mass_blocks(
    mech: &Mechanism,
    ls: f64,
    lsym: &str,
    added: Option<&AddedMasses>,
) -> Vec<Block> {
    let table = mass_properties_table(mech);
    let mut rows: Vec<Vec<String>> = table.iter().map(|p| part_row(p, ls)).collect();
    if let Some(a) = added {
        rows.extend(added_rows(a, ls));
    }
    let mut blocks = vec![Block::Table {
        header: mass_header(lsym),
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

/// Decimals of a length scaled by `ls`, to 0.1 mm: 1 in mm, 4 in m.
fn length_decimals(ls: f64) -> usize {
    if ls >= 1000.0 { 1 } else { 4 }
}

/// The table's columns: part, mass, centre of mass, the six tensor entries, source.
fn mass_header(lsym: &str) -> Vec<String> {
    [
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
    .to_vec()
}

/// One part's row: mass, centre of mass, inertia tensor entries and where they came from.
fn part_row(p: &PartMassProperties, ls: f64) -> Vec<String> {
    let origin = match p.origin {
        MassOrigin::Declared => "declared",
        MassOrigin::Density => "from geometry and density",
        MassOrigin::Default => "default (made up)",
    };
    let i2 = ls * ls;
    let ld = length_decimals(ls);
    let i = p.inertia;
    // Entries below 1e-9 of the tensor's largest are rounding from the rotation
    // into world axes: 0.
    let big = i.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    let entry = |x: f64| sci(if x.abs() <= 1e-9 * big { 0.0 } else { x * i2 });
    vec![
        p.name.clone(),
        p.mass.map_or("-".into(), |m| fmt(m, 3)),
        fmt(p.cm[0] * ls, ld),
        fmt(p.cm[1] * ls, ld),
        fmt(p.cm[2] * ls, ld),
        entry(i[0][0]),
        entry(i[1][1]),
        entry(i[2][2]),
        entry(i[0][1]),
        entry(i[0][2]),
        entry(i[1][2]),
        origin.into(),
    ]
}

/// The added masses as rows: mass and centre of mass, no tensor entries.
fn added_rows(a: &AddedMasses, ls: f64) -> Vec<Vec<String>> {
    let ld = length_decimals(ls);
    a.rows
        .iter()
        .map(|(what, m, cm)| {
            let mut row = vec![
                format!("+ {what} (on {})", a.part),
                fmt(*m, 3),
                fmt(cm.x * ls, ld),
                fmt(cm.y * ls, ld),
                fmt(cm.z * ls, ld),
            ];
            row.extend(std::iter::repeat_n(String::new(), 6));
            row.push("study option".into());
            row
        })
        .collect()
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
    use nalgebra::Vector3;
    use pickarm_core::kinematics::gripper_pose;
    use pickarm_core::mbd::LoadedMechanism;
    use pickarm_core::model::Model;

    fn apple5() -> String {
        format!(
            "{}/../pickarm-core/models/examples/apple5.toml",
            env!("CARGO_MANIFEST_DIR")
        )
    }

    fn added_with(
        source: &str,
        options: &pickarm_core::model::UrdfOptions,
        masses: &[(&str, &AddedMass)],
    ) -> (Model, LoadedMechanism, AddedMasses) {
        let model = pickarm_core::model::load_model_with(source, options)
            .unwrap()
            .0;
        let (loaded, _) = LoadedMechanism::load(source, options)
            .unwrap()
            .with_default_drive();
        let a = with_added_masses(&model, &loaded, masses).unwrap();
        (model, loaded, a)
    }

    fn added(source: &str, masses: &[(&str, &AddedMass)]) -> (Model, LoadedMechanism, AddedMasses) {
        added_with(source, &Default::default(), masses)
    }

    /// The shoulder torque at t = 0 of the default drive, before and after.
    fn shoulder_torques(
        before: &LoadedMechanism,
        after: &LoadedMechanism,
        joint: &str,
    ) -> (f64, f64) {
        let run = |l: &LoadedMechanism| {
            let mut o = l.simulation_options();
            o.steps = Some(4);
            pickarm_core::mbd::simulate(&l.mechanism, &o).unwrap()
        };
        let (r0, r1) = (run(before), run(after));
        let t = |r: &pickarm_core::mbd::SimulationResults| r.joint(joint).unwrap().torque[0];
        (t(&r0), t(&r1))
    }

    /// A URDF arm (UR5 with its tool0 tip) takes a payload as a TOML arm does: its
    /// shoulder-lift torque at rest-like t = 0 grows by about m g r (the tool 0.8173 m
    /// out from the shoulder-lift axis at zero, UR5's a2 + a3; the drives' starting
    /// accelerations add a few per cent), and every other part stays as it was.
    #[test]
    fn a_payload_is_added_to_a_urdf_arm() {
        let file = format!(
            "{}/../pickarm-core/tests/fixtures/urdf/ur5/ur5_robot.urdf",
            env!("CARGO_MANIFEST_DIR")
        );
        let options = pickarm_core::model::UrdfOptions {
            tip: Some("tool0".into()),
            ..Default::default()
        };
        let payload = AddedMass::point(1.0, Vector3::zeros());
        let (model, before, a) = added_with(&file, &options, &[("payload", &payload)]);
        let after = &a.loaded;
        let p = gripper_part(&before.mechanism);
        let (m0, m1) = (before.mechanism.part(p), after.mechanism.part(p));
        assert!((m1.mass().unwrap() - m0.mass().unwrap() - 1.0).abs() < 1e-12);
        for (x, y) in before.mechanism.parts().iter().zip(after.mechanism.parts()) {
            if x.name() != m0.name() {
                assert!((x.cm() - y.cm()).norm() < 1e-12 && x.mass() == y.mass());
            }
        }
        let tip = gripper_pose(&model, &model.zero_configuration()).translation;
        let (t0, t1) = shoulder_torques(&before, after, "shoulder_lift_joint");
        let want = 9.80665 * tip.x.hypot(tip.y);
        assert!(
            ((t1 - t0).abs() - want).abs() < 0.05 * want,
            "{} vs {want}",
            t1 - t0
        );
    }

    /// A generated mechanism (apple5: no parts in the file) is written out and the
    /// payload combined into its last part: masses add, the centre of mass moves to the
    /// mass-weighted mean, and the run keeps its outputs and grid.
    #[test]
    fn a_payload_is_added_to_a_generated_mechanism() {
        let payload = AddedMass::sphere(0.3, 0.04, Vector3::new(0.0, 0.0, 0.05));
        let (model, before, a) = added(&apple5(), &[("payload", &payload)]);
        let after = a.loaded.clone();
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
        let (t0, t1) = shoulder_torques(&before, &after, "shoulder");
        let extra = t1 - t0;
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
        let after = a.loaded.clone();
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
