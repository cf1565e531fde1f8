//! The scene JSON of the interactive 3-D viewer that `report.html` embeds
//! (`assets/viewer/`, three.js): the glTF of a run (Y-up), the joints as world lines at
//! the reference configuration with their values over time, the bodies with their
//! reference poses, the marker trace, the workspace section and, when there is one, a
//! picking run. The data contract is `assets/viewer/README.md`.
//!
//! Everything here is built in pickarm's Z-up world (SI) and turned into glTF's Y-up by
//! the map of [`crate::gltf::y_up`] when serialised, so the viewer and the `.glb` agree.
use pickarm_core::mbd::{Freedom, Mechanism, SimulationResults};
use pickarm_core::spatial::Pose;
use serde::Serialize;

use crate::scene::Scene;
use chain::serial_chain;
use contract::{rounded, y_up};

mod chain;
mod contract;
mod inputs;

pub use contract::{
    ViewerBin, ViewerBody, ViewerFruit, ViewerJoint, ViewerJointType, ViewerPicking, ViewerPlant,
    ViewerPose, ViewerScene, ViewerSectionKind, ViewerWorkspace,
};
pub use inputs::{
    BinView, FruitOutcome, FruitView, PickingView, PlantView, ViewerInputs, WorkspaceView,
};

/// The viewer's stylesheet (inlined in a `<style>` by the report).
pub const VIEWER_CSS: &str = include_str!("../../assets/viewer/viewer.css");
/// The viewer's script: three.js and the viewer as one IIFE (inlined in a `<script>`).
pub const VIEWER_JS: &str = include_str!("../../assets/viewer/viewer.bundle.js");

/// Standard base64 (RFC 4648, with padding), by the `base64` crate: the one encoding of
/// the report's embedded files (the viewer's glb, the GIF).
pub fn base64(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// The viewer scene of a run (the contract of `assets/viewer/README.md`).
/// `scene` is the run's animated scene ([`crate::scene::scene_from_simulation`]) and
/// `glb` its glTF ([`crate::gltf::scene_to_glb`], the `mechanism.glb` written next to
/// the report), embedded base64.
pub fn viewer_scene(
    mech: &Mechanism,
    results: &SimulationResults,
    scene: &Scene,
    glb: &[u8],
    inputs: &ViewerInputs,
) -> ViewerScene {
    let display = results.display;
    let chain = serial_chain(mech, results);
    let joints = chain
        .as_ref()
        .map(|(chain, _)| chain_joints(mech, results, chain))
        .unwrap_or_default();
    let carried = match &chain {
        Some((_, carried)) if !joints.is_empty() => Some(&carried[..]),
        _ => None,
    };
    ViewerScene {
        angle_unit: if display.angle.symbol() == "rad" {
            "rad"
        } else {
            "deg"
        },
        bodies: bodies(results, scene, carried),
        floor: results.floor.map(rounded),
        glb: base64(glb),
        joints,
        length_scale: display.length.from_si(),
        length_unit: display.length.symbol(),
        picking: inputs.picking.map(ViewerPicking::of),
        times: results.times.iter().map(|&t| rounded(t)).collect(),
        title: results.name.clone(),
        trace: scene.trace.iter().map(y_up).collect(),
        workspace: inputs.workspace.as_ref().map(ViewerWorkspace::of),
    }
}

/// The sliders of a serial chain's joints, ground to tip; none unless every chain joint
/// has its series (a partial chain would pose the bodies wrongly).
fn chain_joints(
    mech: &Mechanism,
    results: &SimulationResults,
    chain: &[usize],
) -> Vec<ViewerJoint> {
    let mut joints = Vec::with_capacity(chain.len());
    for &k in chain {
        let j = &mech.joints()[k];
        let Some(series) = results.joint(j.name()) else {
            return Vec::new();
        };
        // The joint's line: z axis and origin of marker j at the declared positions
        // (the reference configuration: every joint displacement 0).
        let mj = mech.declared_marker_pose(j.j());
        let axis = mj.rotation.column(2).into_owned();
        let [lo, hi] = series.limits;
        joints.push(ViewerJoint {
            axis: y_up(&axis),
            limits: (lo.is_finite() && hi.is_finite()).then_some([lo, hi]),
            name: j.name().to_string(),
            point: y_up(&mj.translation),
            kind: match j.freedom() {
                Some(Freedom::Translational) => ViewerJointType::Prismatic,
                _ => ViewerJointType::Revolute,
            },
            values: series.displacement.iter().map(|&v| rounded(v)).collect(),
        });
    }
    joints
}

/// Every body of the scene with its reference pose and, when the sliders can pose it,
/// the last joint carrying it (`carried`, by part of `results`).
fn bodies(results: &SimulationResults, scene: &Scene, carried: Option<&[i64]>) -> Vec<ViewerBody> {
    let bodies = scene.bodies.iter().enumerate().map(|(b, body)| {
        let part = results.part_names.iter().position(|n| *n == body.name);
        let (joint, reference) = match part {
            Some(p) => (carried.map_or(-1, |c| c[p]), results.part_declared[p]),
            // Ground-fixed shapes (a URDF base link): drawn where they are.
            None => (-1, scene.poses.first().map_or(Pose::IDENTITY, |f| f[b])),
        };
        ViewerBody {
            joint,
            node: body.name.clone(),
            reference: ViewerPose::of(&reference),
        }
    });
    bodies.collect()
}

/// The viewer scene of an animated scene with no mechanism behind it (a picking run,
/// [`crate::pick_scene::pick_scene`]): its glTF plays on the timeline, the trace is the
/// gripper centre, and there are no joint sliders (the arm rides a moving platform, so
/// no fixed joint lines exist). Lengths read out in `length`.
pub fn animated_viewer_scene(
    scene: &Scene,
    glb: &[u8],
    length: pickarm_core::model::LengthUnit,
) -> ViewerScene {
    ViewerScene {
        angle_unit: "deg",
        bodies: Vec::new(),
        floor: Some(rounded(scene.floor)),
        glb: base64(glb),
        joints: Vec::new(),
        length_scale: length.from_si(),
        length_unit: length.symbol(),
        picking: None,
        times: scene.times.iter().map(|&t| rounded(t)).collect(),
        title: scene.title.clone(),
        trace: scene.trace.iter().map(y_up).collect(),
        workspace: None,
    }
}

/// The scene JSON as text safe inside `<script type="application/json">`: every `<` and
/// `>` written as a JSON escape (the same string to a JSON parser, no tag or comment to
/// an HTML one).
pub fn scene_script_text(scene: &impl Serialize) -> String {
    // `<` appears in JSON only inside strings, where `\u003c` means the same: no `</script>`,
    // `<!--` or `<script` from a name can then end or hide the page's scripts.
    serde_json::to_string(scene)
        .expect("JSON of plain values")
        .replace('<', "\\u003c")
        .replace('>', "\\u003e")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gltf::y_up_pose;
    use crate::scene::scene_from_simulation;
    use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
    use serde_json::{Value, json};

    #[test]
    fn base64_matches_rfc_4648_vectors() {
        for (input, expected) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(input.as_bytes()), expected);
        }
        assert_eq!(base64(&[0xff, 0xfe, 0xfd]), "//79");
    }

    fn v3(v: &Value) -> Vector3<f64> {
        Vector3::new(
            v[0].as_f64().unwrap(),
            v[1].as_f64().unwrap(),
            v[2].as_f64().unwrap(),
        )
    }

    /// The viewer's forward kinematics (product of exponentials over the joint lines
    /// times the reference pose) reproduces the glTF animation's poses (the simulation's
    /// part poses, Y-up), as `assets/viewer/README.md` requires.
    #[test]
    fn viewer_forward_kinematics_matches_the_animation() {
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(50),
            ..Default::default()
        };
        let results = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        let scene = scene_from_simulation(&mech, &results);
        let glb = crate::gltf::scene_to_glb(&scene);
        let json = serde_json::to_value(viewer_scene(
            &mech,
            &results,
            &scene,
            &glb,
            &ViewerInputs::default(),
        ))
        .unwrap();
        let joints = json["joints"].as_array().unwrap();
        assert_eq!(joints.len(), 4);
        assert_eq!(json["bodies"].as_array().unwrap().len(), 5);
        // The waist axis is vertical: +y in glTF.
        assert!((v3(&joints[0]["axis"]) - Vector3::y()).norm() < 1e-9);
        let mut worst: f64 = 0.0;
        for k in [0, 7, 19, 33, 50] {
            for (b, body) in json["bodies"].as_array().unwrap().iter().enumerate() {
                let r = &body["reference"];
                let q = &r["rotation"];
                let quat = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                    q[3].as_f64().unwrap(),
                    q[0].as_f64().unwrap(),
                    q[1].as_f64().unwrap(),
                    q[2].as_f64().unwrap(),
                ));
                let mut pose =
                    Pose::new(*quat.to_rotation_matrix().matrix(), v3(&r["translation"]));
                let last = body["joint"].as_i64().unwrap();
                for j in (0..=last).rev() {
                    let jt = &joints[j as usize];
                    let value = jt["values"][k].as_f64().unwrap();
                    let axis = Unit::new_normalize(v3(&jt["axis"]));
                    let e = if jt["type"] == "prismatic" {
                        Pose::new(Matrix3::identity(), axis.into_inner() * value)
                    } else {
                        let rot = *Rotation3::from_axis_angle(&axis, value).matrix();
                        let p = v3(&jt["point"]);
                        Pose::new(rot, p - rot * p)
                    };
                    pose = e.compose(&pose);
                }
                let anim = y_up_pose(&scene.poses[k][b]);
                worst = worst
                    .max((pose.translation - anim.translation).norm())
                    .max((pose.rotation - anim.rotation).abs().max());
            }
        }
        assert!(worst < 1e-6, "viewer FK vs animation: {worst}");
    }

    #[test]
    fn script_text_cannot_close_its_element() {
        // Neither a closing tag nor a comment opener (which would hide the page's later
        // scripts from an HTML parser) survives; the JSON reads back the same.
        let v = json!({"title": "a</script><b>", "name": "<!--<script>"});
        let s = scene_script_text(&v);
        assert!(!s.contains('<') && !s.contains('>'), "{s}");
        let back: Value = serde_json::from_str(&s).unwrap();
        assert_eq!(back, v);
    }
}
