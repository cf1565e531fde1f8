//! The scene JSON of the interactive 3-D viewer that `report.html` embeds
//! (`assets/viewer/`, three.js): the glTF of a run (Y-up), the joints as world lines at
//! the reference configuration with their values over time, the bodies with their
//! reference poses, the marker trace, the workspace section and, when there is one, a
//! picking run. The data contract is `assets/viewer/README.md`.
//!
//! Everything here is built in pickarm's Z-up world (SI) and turned into glTF's Y-up by
//! the map of [`crate::gltf::y_up`] when serialised, so the viewer and the `.glb` agree.
use nalgebra::Vector3;
use pickarm_core::mbd::{Freedom, Mechanism, PartId, SimulationResults};
use pickarm_core::spatial::Pose;
use pickarm_core::workspace::{OccupancyGrid, SectionFrame, SectionKind};
use serde_json::{Value, json};

use crate::gltf::y_up_pose;
use crate::scene::Scene;

/// The viewer's stylesheet (inlined in a `<style>` by the report).
pub const VIEWER_CSS: &str = include_str!("../assets/viewer/viewer.css");
/// The viewer's script: three.js and the viewer as one IIFE (inlined in a `<script>`).
pub const VIEWER_JS: &str = include_str!("../assets/viewer/viewer.bundle.js");

/// One plant of a picking run: a vertical stem (world, Z-up, m).
#[derive(Debug, Clone, PartialEq)]
pub struct PlantView {
    /// Foot of the stem.
    pub base: Vector3<f64>,
    /// Stem height.
    pub height: f64,
    /// Stem radius.
    pub radius: f64,
}

/// What became of a fruit in a picking run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FruitOutcome {
    /// Picked (give [`FruitView::picked_at`]).
    Picked,
    /// Not picked: out of reach, outside the limits, no approach.
    Unreachable,
    /// Not picked for another reason (collision, not visited, ...).
    Skipped,
    /// A required zone point the arm reaches (no picking run: the study's zone).
    Reachable,
}

impl FruitOutcome {
    /// The contract's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Picked => "picked",
            Self::Unreachable => "unreachable",
            Self::Skipped => "skipped",
            Self::Reachable => "reachable",
        }
    }
}

/// One fruit of a picking run (world, Z-up, m; times in s of the run's timeline).
#[derive(Debug, Clone, PartialEq)]
pub struct FruitView {
    /// Fruit id (from the scenario).
    pub id: String,
    /// Centre.
    pub position: Vector3<f64>,
    /// Radius.
    pub radius: f64,
    /// When the gripper closes on it (it disappears from then on), if picked.
    pub picked_at: Option<f64>,
    /// The outcome.
    pub outcome: FruitOutcome,
}

/// A drop bin (world, Z-up, m).
#[derive(Debug, Clone, PartialEq)]
pub struct BinView {
    /// Centre of the box.
    pub center: Vector3<f64>,
    /// Full extents along world x, y, z.
    pub size: Vector3<f64>,
}

/// The picking part of a viewer scene: what a picking run (`pickarm_core::pick`) shows
/// besides the arm. The arm's motion is the run's own simulation, given to
/// [`viewer_scene`] as `mech` and `results`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PickingView {
    /// Plants (stems).
    pub plants: Vec<PlantView>,
    /// Fruit.
    pub fruits: Vec<FruitView>,
    /// Bins.
    pub bins: Vec<BinView>,
    /// Drawing colour (sRGB) of picked and reached fruit: the crop's; `None` for the
    /// generic crop's. Fruit not picked or not reached are dark grey.
    pub fruit_color: Option<[u8; 3]>,
}

/// The workspace section to draw: the section plane and its occupied cells.
#[derive(Debug, Clone, Copy)]
pub struct WorkspaceView<'a> {
    /// The section plane (from the workspace map).
    pub frame: &'a SectionFrame,
    /// The occupied cells over `(r, z)`.
    pub section: &'a OccupancyGrid,
}

/// What [`viewer_scene`] shows besides the run itself.
#[derive(Debug, Clone, Default)]
pub struct ViewerInputs<'a> {
    /// The workspace section, if computed.
    pub workspace: Option<WorkspaceView<'a>>,
    /// The picking run's plants, fruit and bins, if the run is a picking run.
    pub picking: Option<&'a PickingView>,
}

fn y_up(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.z, -v.y]
}

fn rounded(x: f64) -> f64 {
    // Round to 1e-9 (1 nm, 1 nrad): shorter JSON, exactness far beyond the viewer's.
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

fn vec_json(v: [f64; 3]) -> Value {
    json!([rounded(v[0]), rounded(v[1]), rounded(v[2])])
}

fn pose_json(p: &Pose) -> Value {
    let p = y_up_pose(p);
    let q = nalgebra::UnitQuaternion::from_rotation_matrix(
        &nalgebra::Rotation3::from_matrix_unchecked(p.rotation),
    );
    json!({
        "translation": vec_json([p.translation.x, p.translation.y, p.translation.z]),
        "rotation": [rounded(q.i), rounded(q.j), rounded(q.k), rounded(q.w)],
    })
}

/// Standard base64 (RFC 4648, with padding), by the `base64` crate.
pub fn base64(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// The joints of a serial chain, ground to tip, and for every moving part the index
/// (into that list) of the last joint that carries it (`-1`: fixed to ground). `None`
/// when the mechanism is not a tree whose moved parts all hang on one chain (closed
/// loops, branches): the viewer then gets no joints to pose with.
fn serial_chain(mech: &Mechanism, results: &SimulationResults) -> Option<(Vec<usize>, Vec<i64>)> {
    let nparts = mech.parts().len();
    // Adjacency: part -> (joint index, other part).
    let mut adj: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nparts];
    for (k, j) in mech.joints().iter().enumerate() {
        let a = mech.marker(j.i()).part().index();
        let b = mech.marker(j.j()).part().index();
        if a == b {
            continue;
        }
        adj[a].push((k, b));
        adj[b].push((k, a));
    }
    // Breadth-first from ground: each part's path of joints with a freedom.
    let mut path: Vec<Option<Vec<usize>>> = vec![None; nparts];
    path[PartId::GROUND.index()] = Some(Vec::new());
    let mut queue = std::collections::VecDeque::from([PartId::GROUND.index()]);
    let mut tree_edges = 0usize;
    while let Some(p) = queue.pop_front() {
        let here = path[p].clone().expect("visited");
        for &(k, q) in &adj[p] {
            if path[q].is_some() {
                continue;
            }
            tree_edges += 1;
            let mut next = here.clone();
            if mech.joints()[k].freedom().is_some() {
                next.push(k);
            }
            path[q] = Some(next);
            queue.push_back(q);
        }
    }
    let joined = mech
        .joints()
        .iter()
        .filter(|j| mech.marker(j.i()).part() != mech.marker(j.j()).part())
        .count();
    if joined != tree_edges {
        return None; // a closed loop
    }
    let chain = path
        .iter()
        .flatten()
        .max_by_key(|p| p.len())
        .cloned()
        .unwrap_or_default();
    let mut carried = Vec::with_capacity(results.part_names.len());
    for name in &results.part_names {
        let id = mech.part_id(name)?;
        let p = path[id.index()].as_ref()?;
        if chain.len() < p.len() || chain[..p.len()] != p[..] {
            return None; // a branch off the chain
        }
        carried.push(p.len() as i64 - 1);
    }
    Some((chain, carried))
}

/// The scene JSON of a run for the viewer (the contract of `assets/viewer/README.md`).
/// `scene` is the run's animated scene ([`crate::scene::scene_from_simulation`]) and
/// `glb` its glTF ([`crate::gltf::scene_to_glb`], the `mechanism.glb` written next to
/// the report), embedded base64.
pub fn viewer_scene(
    mech: &Mechanism,
    results: &SimulationResults,
    scene: &Scene,
    glb: &[u8],
    inputs: &ViewerInputs,
) -> Value {
    let display = results.display;
    let mut out = json!({
        "title": results.name,
        "length_unit": display.length.symbol(),
        "length_scale": display.length.from_si(),
        "angle_unit": if display.angle.symbol() == "rad" { "rad" } else { "deg" },
        "glb": base64(glb),
        "times": results.times.iter().map(|&t| rounded(t)).collect::<Vec<_>>(),
        // No floor in the model: null (the viewer draws its grid at the base plane).
        "floor": results.floor.map(rounded),
    });
    // Joints and bodies.
    let chain = serial_chain(mech, results);
    let mut joints = Vec::new();
    let mut bodies = Vec::new();
    if let Some((chain, _)) = &chain {
        for &k in chain {
            let j = &mech.joints()[k];
            let Some(series) = results.joint(j.name()) else {
                continue;
            };
            // The joint's line: z axis and origin of marker j at the declared positions
            // (the reference configuration: every joint displacement 0).
            let mj = mech.declared_marker_pose(j.j());
            let axis = mj.rotation.column(2).into_owned();
            let [lo, hi] = series.limits;
            joints.push(json!({
                "name": j.name(),
                "type": match j.freedom() { Some(Freedom::Translational) => "prismatic", _ => "revolute" },
                "axis": vec_json(y_up(&axis)),
                "point": vec_json(y_up(&mj.translation)),
                "limits": if lo.is_finite() && hi.is_finite() { json!([lo, hi]) } else { Value::Null },
                "values": series.displacement.iter().map(|&v| rounded(v)).collect::<Vec<_>>(),
            }));
        }
        // Every chain joint must have had its series; otherwise pose nothing.
        if joints.len() != chain.len() {
            joints.clear();
        }
    }
    for (b, body) in scene.bodies.iter().enumerate() {
        let part = results.part_names.iter().position(|n| *n == body.name);
        let (joint, reference) = match part {
            Some(p) => (
                match (&chain, joints.is_empty()) {
                    (Some((_, carried)), false) => carried[p],
                    _ => -1,
                },
                results.part_declared[p],
            ),
            // Ground-fixed shapes (a URDF base link): drawn where they are.
            None => (-1, scene.poses.first().map_or(Pose::IDENTITY, |f| f[b])),
        };
        bodies
            .push(json!({ "node": body.name, "joint": joint, "reference": pose_json(&reference) }));
    }
    out["joints"] = json!(joints);
    out["bodies"] = json!(bodies);
    out["trace"] = json!(
        scene
            .trace
            .iter()
            .map(|p| vec_json(y_up(p)))
            .collect::<Vec<_>>()
    );
    if let Some(w) = &inputs.workspace {
        out["workspace"] = workspace_json(w);
    }
    if let Some(p) = inputs.picking {
        out["picking"] = picking_json(p);
    }
    out
}

/// The scene JSON of an animated scene with no mechanism behind it (a picking run,
/// [`crate::pick_scene::pick_scene`]): its glTF plays on the timeline, the trace is the
/// gripper centre, and there are no joint sliders (the arm rides a moving platform, so
/// no fixed joint lines exist). Lengths read out in `length`.
pub fn animated_scene_json(
    scene: &Scene,
    glb: &[u8],
    length: pickarm_core::model::LengthUnit,
) -> Value {
    json!({
        "title": scene.title,
        "length_unit": length.symbol(),
        "length_scale": length.from_si(),
        "angle_unit": "deg",
        "glb": base64(glb),
        "times": scene.times.iter().map(|&t| rounded(t)).collect::<Vec<_>>(),
        "floor": rounded(scene.floor),
        "joints": [],
        "bodies": [],
        "trace": scene.trace.iter().map(|p| vec_json(y_up(p))).collect::<Vec<_>>(),
    })
}

/// The section cells as horizontal runs `[r0, h0, r1, h1]` (m), `h` the world height.
fn workspace_json(w: &WorkspaceView) -> Value {
    let g = w.section;
    let mut cells = Vec::new();
    for iz in 0..g.z.cells {
        let (h0, h1) = (
            g.z.min + g.z.cell * iz as f64,
            g.z.min + g.z.cell * (iz + 1) as f64,
        );
        let mut ir = 0;
        while ir < g.r.cells {
            if !g.get(ir, iz) {
                ir += 1;
                continue;
            }
            let start = ir;
            while ir + 1 < g.r.cells && g.get(ir + 1, iz) {
                ir += 1;
            }
            let r0 = g.r.min + g.r.cell * start as f64;
            let r1 = g.r.min + g.r.cell * (ir + 1) as f64;
            cells.push(json!([rounded(r0), rounded(h0), rounded(r1), rounded(h1)]));
            ir += 1;
        }
    }
    // `h` is measured from the origin's height: put the origin on z = 0 under the axis.
    let origin = Vector3::new(w.frame.origin.x, w.frame.origin.y, 0.0);
    json!({
        "kind": match w.frame.kind { SectionKind::Revolved => "revolved", SectionKind::Planar => "planar" },
        "origin": vec_json(y_up(&origin)),
        "direction": vec_json(y_up(&w.frame.direction)),
        "cells": cells,
    })
}

fn picking_json(p: &PickingView) -> Value {
    let [r, g, b] = p
        .fruit_color
        .unwrap_or(pickarm_core::pick::Crop::Generic.color());
    let [nr, ng, nb] = pickarm_core::pick::NOT_REACHED_COLOR;
    json!({
        "fruit_color": format!("#{r:02x}{g:02x}{b:02x}"),
        "not_reached_color": format!("#{nr:02x}{ng:02x}{nb:02x}"),
        "plants": p.plants.iter().map(|s| json!({
            "base": vec_json(y_up(&s.base)),
            "height": rounded(s.height),
            "radius": rounded(s.radius),
        })).collect::<Vec<_>>(),
        "fruits": p.fruits.iter().map(|f| json!({
            "id": f.id,
            "position": vec_json(y_up(&f.position)),
            "radius": rounded(f.radius),
            "picked_at": f.picked_at,
            "outcome": f.outcome.name(),
        })).collect::<Vec<_>>(),
        "bins": p.bins.iter().map(|b| json!({
            "position": vec_json(y_up(&b.center)),
            "size": vec_json([b.size.x.abs(), b.size.z.abs(), b.size.y.abs()]),
        })).collect::<Vec<_>>(),
    })
}

/// The scene JSON as text safe inside `<script type="application/json">`: every `<` and
/// `>` written as a JSON escape (the same string to a JSON parser, no tag or comment to
/// an HTML one).
pub fn scene_script_text(scene: &Value) -> String {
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
    use crate::scene::scene_from_simulation;
    use nalgebra::{Matrix3, Rotation3, Unit};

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
        let json = viewer_scene(&mech, &results, &scene, &glb, &ViewerInputs::default());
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
