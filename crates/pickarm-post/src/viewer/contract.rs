//! The scene JSON of `assets/viewer/README.md` as types: what the viewer reads, in the
//! glTF Y-up world (m, rad), and how pickarm's Z-up inputs become it.
//!
//! Every struct declares its fields in alphabetical order of their keys, so the scene is
//! written with sorted keys: the bytes a `serde_json::Value` of it would give, which keeps
//! `report.html` stable whichever way a scene is built. Lengths and angles are rounded
//! to 1e-9 (1 nm, 1 nrad): shorter JSON, exactness far beyond the viewer's.
use nalgebra::Vector3;
use pickarm_core::spatial::Pose;
use pickarm_core::workspace::SectionKind;
use serde::Serialize;

use super::inputs::{FruitOutcome, PickingView, WorkspaceView};
use crate::gltf::y_up_pose;
use crate::grid_runs::runs;

/// The whole scene of one viewer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerScene {
    /// `"deg"`: revolute readouts in degrees; `"rad"`: in radians.
    pub angle_unit: &'static str,
    /// Every body node of the glb with its reference pose.
    pub bodies: Vec<ViewerBody>,
    /// Height of the floor grid; `None` (written `null`) when the model has no floor and
    /// the viewer draws its grid at the base plane.
    pub floor: Option<f64>,
    /// The binary glTF of the run, standard base64.
    pub glb: String,
    /// The joint sliders, ground to tip; empty when the run is no serial chain.
    pub joints: Vec<ViewerJoint>,
    /// Readouts show metres times this.
    pub length_scale: f64,
    /// The unit of the readouts' lengths.
    pub length_unit: &'static str,
    /// Plants, fruit and bins, when there are any (the key is left out otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub picking: Option<ViewerPicking>,
    /// The sample times (s) of the animation, of every joint's `values` and of `trace`.
    pub times: Vec<f64>,
    /// The run's name.
    pub title: String,
    /// The traced point, one per time.
    pub trace: Vec<[f64; 3]>,
    /// The workspace section, when computed (the key is left out otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub workspace: Option<ViewerWorkspace>,
}

/// How a joint slider moves its bodies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ViewerJointType {
    /// A rotation about the joint's line.
    Revolute,
    /// A translation along the joint's axis.
    Prismatic,
}

/// One joint: its world line at the reference configuration (every joint 0) and its
/// values over time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerJoint {
    /// Direction of the line (unit).
    pub axis: [f64; 3],
    /// The slider's range; `None` (written `null`) when a limit is not finite.
    pub limits: Option<[f64; 2]>,
    /// The joint's name.
    pub name: String,
    /// A point of the line.
    pub point: [f64; 3],
    /// Rotation or translation.
    #[serde(rename = "type")]
    pub kind: ViewerJointType,
    /// The joint's displacement at every time.
    pub values: Vec<f64>,
}

/// One body node of the glb and the joints that carry it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerBody {
    /// Index of the last joint (into `joints`) that carries the body; `-1` puts it at
    /// `reference` whatever the sliders say.
    pub joint: i64,
    /// The glTF node's name.
    pub node: String,
    /// The body's glTF pose at all joints 0.
    pub reference: ViewerPose,
}

/// A pose: quaternion `[x, y, z, w]` and translation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerPose {
    /// The rotation as a unit quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
    /// The translation.
    pub translation: [f64; 3],
}

/// How the section's plane sits in the world.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ViewerSectionKind {
    /// A half-plane revolved about the vertical axis through `origin`.
    Revolved,
    /// A fixed vertical plane.
    Planar,
}

/// The workspace section: rectangles `[r0, h0, r1, h1]` of the points
/// `origin + r * direction + h * up`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerWorkspace {
    /// One rectangle per run of occupied cells along a row.
    pub cells: Vec<[f64; 4]>,
    /// Horizontal direction of `r`.
    pub direction: [f64; 3],
    /// Revolved or planar.
    pub kind: ViewerSectionKind,
    /// On the floor under the axis, so that `h` is the world height.
    pub origin: [f64; 3],
}

/// The picking part of a scene.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerPicking {
    /// The drop bins.
    pub bins: Vec<ViewerBin>,
    /// Colour of picked and reached fruit, `#rrggbb`.
    pub fruit_color: String,
    /// The fruit.
    pub fruits: Vec<ViewerFruit>,
    /// Colour of fruit not picked or not reached, `#rrggbb`.
    pub not_reached_color: String,
    /// The stems.
    pub plants: Vec<ViewerPlant>,
}

/// A stem: a vertical cylinder from `base` up `height`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerPlant {
    /// Foot of the stem.
    pub base: [f64; 3],
    /// Stem height.
    pub height: f64,
    /// Stem radius.
    pub radius: f64,
}

/// A fruit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerFruit {
    /// Fruit id (from the scenario).
    pub id: String,
    /// What became of it.
    pub outcome: FruitOutcome,
    /// When it was picked (hidden from then on); `None` (written `null`) if not picked.
    pub picked_at: Option<f64>,
    /// Centre.
    pub position: [f64; 3],
    /// Radius.
    pub radius: f64,
}

/// A drop bin: a box.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ViewerBin {
    /// Centre of the box.
    pub position: [f64; 3],
    /// Full extents along the viewer's x, y, z.
    pub size: [f64; 3],
}

/// Rounded to 1e-9, with `-0` written as `0`.
pub(super) fn rounded(x: f64) -> f64 {
    let r = (x * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r }
}

/// A Z-up vector in the viewer's Y-up world, rounded.
pub(super) fn y_up(v: &Vector3<f64>) -> [f64; 3] {
    rounded3([v.x, v.z, -v.y])
}

fn rounded3(v: [f64; 3]) -> [f64; 3] {
    v.map(rounded)
}

impl ViewerPose {
    /// A Z-up pose in the viewer's Y-up world.
    pub(super) fn of(p: &Pose) -> Self {
        let p = y_up_pose(p);
        let q = nalgebra::UnitQuaternion::from_rotation_matrix(
            &nalgebra::Rotation3::from_matrix_unchecked(p.rotation),
        );
        Self {
            rotation: [q.i, q.j, q.k, q.w].map(rounded),
            translation: rounded3([p.translation.x, p.translation.y, p.translation.z]),
        }
    }
}

impl ViewerWorkspace {
    /// The section's occupied cells as horizontal runs, `h` the world height.
    pub(super) fn of(w: &WorkspaceView) -> Self {
        let g = w.section;
        let cells = runs(g, 1.0, |ir, iz| g.get(ir, iz).then_some(0.0))
            .into_iter()
            .map(|(r0, r1, h0, h1, _)| [r0, h0, r1, h1].map(rounded))
            .collect();
        // `h` is measured from the origin's height: put the origin on z = 0 under the axis.
        let origin = Vector3::new(w.frame.origin.x, w.frame.origin.y, 0.0);
        Self {
            cells,
            direction: y_up(&w.frame.direction),
            kind: match w.frame.kind {
                SectionKind::Revolved => ViewerSectionKind::Revolved,
                SectionKind::Planar => ViewerSectionKind::Planar,
            },
            origin: y_up(&origin),
        }
    }
}

fn hex_color([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

impl ViewerPicking {
    /// The plants, fruit and bins of a picking run in the viewer's world.
    pub(super) fn of(p: &PickingView) -> Self {
        let fruit_color = p
            .fruit_color
            .unwrap_or(pickarm_core::pick::Crop::Generic.color());
        let plants = p.plants.iter().map(|s| ViewerPlant {
            base: y_up(&s.base),
            height: rounded(s.height),
            radius: rounded(s.radius),
        });
        let fruits = p.fruits.iter().map(|f| ViewerFruit {
            id: f.id.clone(),
            outcome: f.outcome,
            picked_at: f.picked_at,
            position: y_up(&f.position),
            radius: rounded(f.radius),
        });
        let bins = p.bins.iter().map(|b| ViewerBin {
            position: y_up(&b.center),
            // Extents are lengths: swapped into Y-up, never negated.
            size: rounded3([b.size.x.abs(), b.size.z.abs(), b.size.y.abs()]),
        });
        Self {
            bins: bins.collect(),
            fruit_color: hex_color(fruit_color),
            fruits: fruits.collect(),
            not_reached_color: hex_color(pickarm_core::pick::NOT_REACHED_COLOR),
            plants: plants.collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scene with every optional part present and every nullable field `None`.
    fn full_scene() -> ViewerScene {
        let pose = ViewerPose {
            rotation: [0.0, 0.0, 0.0, 1.0],
            translation: [0.0, 0.22, 0.0],
        };
        let fruit = |id: &str, outcome, picked_at| ViewerFruit {
            id: id.into(),
            outcome,
            picked_at,
            position: [0.5, 0.3, -0.1],
            radius: 0.04,
        };
        ViewerScene {
            angle_unit: "deg",
            bodies: vec![ViewerBody {
                joint: -1,
                node: "base".into(),
                reference: pose,
            }],
            floor: None,
            glb: "Zm9v".into(),
            joints: vec![ViewerJoint {
                axis: [0.0, 1.0, 0.0],
                limits: None,
                name: "slide".into(),
                point: [0.0, 0.0, 0.0],
                kind: ViewerJointType::Prismatic,
                values: vec![0.0, 0.1],
            }],
            length_scale: 1000.0,
            length_unit: "mm",
            picking: Some(ViewerPicking {
                bins: vec![ViewerBin {
                    position: [1.0, 0.2, 0.0],
                    size: [0.3, 0.2, 0.4],
                }],
                fruit_color: "#6a2c91".into(),
                fruits: vec![
                    fruit("a", FruitOutcome::Picked, Some(1.25)),
                    fruit("b", FruitOutcome::Unreachable, None),
                    fruit("c", FruitOutcome::Skipped, None),
                    fruit("d", FruitOutcome::Reachable, None),
                ],
                not_reached_color: "#404040".into(),
                plants: vec![ViewerPlant {
                    base: [0.6, 0.0, 0.0],
                    height: 1.5,
                    radius: 0.01,
                }],
            }),
            times: vec![0.0, 0.5],
            title: "t".into(),
            trace: vec![[0.79, 0.34, 0.0], [0.8, 0.34, 0.0]],
            workspace: Some(ViewerWorkspace {
                cells: vec![[0.1, 0.0, 0.2, 0.05]],
                direction: [1.0, 0.0, 0.0],
                kind: ViewerSectionKind::Revolved,
                origin: [0.0, 0.0, 0.0],
            }),
        }
    }

    /// Written with sorted keys at every level: the same bytes as through a
    /// `serde_json::Value`, whose maps sort.
    #[test]
    fn keys_are_written_sorted_at_every_level() {
        let scene = full_scene();
        let direct = serde_json::to_string(&scene).unwrap();
        let via_value = serde_json::to_string(&serde_json::to_value(&scene).unwrap()).unwrap();
        assert_eq!(direct, via_value);
    }

    /// Missing values are written `null`, as a `serde_json::Value` scene writes them;
    /// absent sections are left out.
    #[test]
    fn nullable_fields_are_written_null_and_absent_sections_left_out() {
        let s = serde_json::to_string(&full_scene()).unwrap();
        for needle in [
            "\"floor\":null",
            "\"limits\":null",
            "\"picked_at\":null",
            "\"picked_at\":1.25",
            "\"type\":\"prismatic\"",
            "\"kind\":\"revolved\"",
            "\"outcome\":\"picked\"",
            "\"outcome\":\"unreachable\"",
            "\"outcome\":\"skipped\"",
            "\"outcome\":\"reachable\"",
        ] {
            assert!(s.contains(needle), "{needle} not in {s}");
        }
        let bare = ViewerScene {
            picking: None,
            workspace: None,
            ..full_scene()
        };
        let s = serde_json::to_string(&bare).unwrap();
        assert!(
            !s.contains("\"picking\"") && !s.contains("\"workspace\""),
            "{s}"
        );
    }

    #[test]
    fn rounding_drops_noise_and_negative_zero() {
        assert_eq!(rounded(0.1 + 0.2), 0.3);
        assert_eq!(rounded(-1e-12).to_bits(), 0.0f64.to_bits());
        assert_eq!(y_up(&Vector3::new(1.0, 2.0, 3.0)), [1.0, 3.0, -2.0]);
    }
}
