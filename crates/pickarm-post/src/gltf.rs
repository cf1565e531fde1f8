//! glTF 2.0 binary (`.glb`) export of an animated [`Scene`]: one node and mesh per body,
//! one translation and one rotation channel per moving body, linear interpolation.
//!
//! glTF is Y-up (+Y up, +Z toward the viewer, metres); pickarm's world is Z-up, so every
//! point and frame is turned at export by `(x, y, z) -> (x, z, -y)` (a -90 deg rotation
//! about x): the arm stands upright in three.js, Blender and online viewers.
//!
//! The JSON chunk is a `gltf-json` document: the Khronos schema as Rust types, so a
//! missing required field, a wrong enum value or an index into the wrong array does not
//! compile. The binary chunk is written by hand. Conformance is also checked by the
//! Khronos glTF validator in the tests (spec:
//! <https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html>).
use std::collections::BTreeMap;

use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use json::{Index, accessor, animation, buffer, material, mesh, scene};
use nalgebra::{Rotation3, UnitQuaternion};

use super::scene::{Scene, body_mesh};

/// The document and the binary chunk it indexes, built up together.
struct Builder {
    root: json::Root,
    bin: Vec<u8>,
}

impl Builder {
    /// Appends `bytes` as a new buffer view (4-byte aligned) and returns its index.
    fn view(&mut self, bytes: &[u8], target: Option<buffer::Target>) -> Index<buffer::View> {
        pad_to_4(&mut self.bin);
        let view = buffer::View {
            buffer: Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(self.bin.len())),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        };
        self.bin.extend_from_slice(bytes);
        self.root.push(view)
    }

    /// An accessor of `count` elements of `kind` in `view`, with the bounds `min_max`
    /// (per component) when given.
    fn accessor(
        &mut self,
        view: Index<buffer::View>,
        component: accessor::ComponentType,
        count: usize,
        kind: accessor::Type,
        min_max: Option<(Vec<f32>, Vec<f32>)>,
    ) -> Index<json::Accessor> {
        let (min, max) = min_max
            .map(|(lo, hi)| (json::Value::from(lo), json::Value::from(hi)))
            .unzip();
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(kind),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }
}

fn pad_to_4(bin: &mut Vec<u8>) {
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
}

/// pickarm's Z-up world to glTF's Y-up: `(x, y, z) -> (x, z, -y)`.
pub fn y_up(v: [f32; 3]) -> [f32; 3] {
    [v[0], v[2], -v[1]]
}

/// A Z-up pose as the Y-up one: `C R C^T`, `C t` with `C` the map of [`y_up`].
pub fn y_up_pose(p: &pickarm_core::spatial::Pose) -> pickarm_core::spatial::Pose {
    let c = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0);
    pickarm_core::spatial::Pose::new(c * p.rotation * c.transpose(), c * p.translation)
}

fn f32_bytes(values: impl IntoIterator<Item = f32>) -> Vec<u8> {
    values.into_iter().flat_map(f32::to_le_bytes).collect()
}

/// The `.glb` bytes of `scene`. Times must be strictly increasing (glTF requires it for
/// animation inputs); bodies' meshes are in their body frames, nodes carry the poses.
pub fn scene_to_glb(scene: &Scene) -> Vec<u8> {
    let mut b = Builder {
        root: json::Root {
            asset: json::Asset {
                generator: Some(concat!("pickarm ", env!("CARGO_PKG_VERSION")).into()),
                ..Default::default()
            },
            scene: Some(Index::new(0)),
            ..Default::default()
        },
        bin: Vec::new(),
    };
    let nodes: Vec<Index<json::Node>> = (0..scene.bodies.len())
        .map(|i| {
            let node = body_node(&mut b, scene, i);
            b.root.push(node)
        })
        .collect();
    if let Some(animation) = simulation_animation(&mut b, scene) {
        b.root.push(animation);
    }
    pad_to_4(&mut b.bin);
    b.root.push(json::Scene {
        name: Some(scene.title.clone()),
        nodes,
        extensions: None,
        extras: Default::default(),
    });
    b.root.push(json::Buffer {
        byte_length: USize64::from(b.bin.len()),
        name: None,
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    glb_container(&b.root, &b.bin)
}

/// The node of body `i` at its first pose; a body with triangles also gets its mesh
/// (positions, normals, indices in `b`) and material.
fn body_node(b: &mut Builder, scene: &Scene, i: usize) -> json::Node {
    let body = &scene.bodies[i];
    let mut mesh = body_mesh(body, 32);
    for v in mesh.positions.iter_mut().chain(mesh.normals.iter_mut()) {
        *v = y_up(*v);
    }
    let mut node = json::Node {
        name: Some(body.name.clone()),
        ..Default::default()
    };
    if let Some(first) = scene.poses.first() {
        let (t, r) = pose_trs(&first[i]);
        node.translation = Some(t);
        node.rotation = Some(scene::UnitQuaternion(r));
    }
    if !mesh.indices.is_empty() {
        use accessor::{ComponentType, Type};
        let n = mesh.positions.len();
        let array = Some(buffer::Target::ArrayBuffer);
        let pv = b.view(&f32_bytes(mesh.positions.iter().flatten().copied()), array);
        let (lo, hi) = mesh.bounds();
        let pa = b.accessor(
            pv,
            ComponentType::F32,
            n,
            Type::Vec3,
            Some((lo.to_vec(), hi.to_vec())),
        );
        let nv = b.view(&f32_bytes(mesh.normals.iter().flatten().copied()), array);
        let na = b.accessor(nv, ComponentType::F32, n, Type::Vec3, None);
        let iv = b.view(
            &mesh
                .indices
                .iter()
                .flat_map(|i| i.to_le_bytes())
                .collect::<Vec<u8>>(),
            Some(buffer::Target::ElementArrayBuffer),
        );
        let ia = b.accessor(
            iv,
            ComponentType::U32,
            mesh.indices.len(),
            Type::Scalar,
            None,
        );
        let material = b.root.push(body_material(&body.name, body.color));
        let mesh = b.root.push(json::Mesh {
            name: Some(body.name.clone()),
            primitives: vec![mesh::Primitive {
                attributes: BTreeMap::from([
                    (Valid(mesh::Semantic::Positions), pa),
                    (Valid(mesh::Semantic::Normals), na),
                ]),
                indices: Some(ia),
                material: Some(material),
                mode: Valid(mesh::Mode::Triangles),
                targets: None,
                extensions: None,
                extras: Default::default(),
            }],
            weights: None,
            extensions: None,
            extras: Default::default(),
        });
        node.mesh = Some(mesh);
    }
    node
}

/// A body's material: its colour, a little metallic, fairly rough.
fn body_material(name: &str, [r, g, b]: [f32; 3]) -> json::Material {
    json::Material {
        name: Some(format!("{name}_material")),
        pbr_metallic_roughness: material::PbrMetallicRoughness {
            base_color_factor: material::PbrBaseColorFactor([r, g, b, 1.0]),
            metallic_factor: material::StrengthFactor(0.3),
            roughness_factor: material::StrengthFactor(0.6),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// The animation of the moving bodies (linear translation and rotation tracks over
/// the scene's times from 0); `None` for a still scene.
fn simulation_animation(b: &mut Builder, scene: &Scene) -> Option<json::Animation> {
    use accessor::{ComponentType, Type};
    if scene.times.len() < 2 {
        return None;
    }
    let t0 = scene.times[0] as f32;
    let times: Vec<f32> = scene.times.iter().map(|&t| t as f32 - t0).collect();
    let tv = b.view(&f32_bytes(times.iter().copied()), None);
    let ta = b.accessor(
        tv,
        ComponentType::F32,
        times.len(),
        Type::Scalar,
        Some((vec![times[0]], vec![*times.last().unwrap()])),
    );
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    for (i, body) in scene.bodies.iter().enumerate() {
        if !body.moving {
            continue;
        }
        let (translations, rotations) = pose_tracks(scene, i);
        for (path, data, kind, width) in [
            (
                animation::Property::Translation,
                translations,
                Type::Vec3,
                3,
            ),
            (animation::Property::Rotation, rotations, Type::Vec4, 4),
        ] {
            let v = b.view(&f32_bytes(data.iter().copied()), None);
            let output = b.accessor(v, ComponentType::F32, data.len() / width, kind, None);
            let sampler = Index::push(
                &mut samplers,
                animation::Sampler {
                    input: ta,
                    output,
                    interpolation: Valid(animation::Interpolation::Linear),
                    extensions: None,
                    extras: Default::default(),
                },
            );
            channels.push(animation::Channel {
                sampler,
                target: animation::Target {
                    node: Index::new(i as u32),
                    path: Valid(path),
                    extensions: None,
                    extras: Default::default(),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
    }
    (!channels.is_empty()).then(|| json::Animation {
        name: Some("simulation".into()),
        samplers,
        channels,
        extensions: None,
        extras: Default::default(),
    })
}

/// Body `i`'s translations and rotations over the frames, flattened.
fn pose_tracks(scene: &Scene, i: usize) -> (Vec<f32>, Vec<f32>) {
    let mut translations = Vec::with_capacity(scene.times.len() * 3);
    let mut rotations = Vec::with_capacity(scene.times.len() * 4);
    let mut previous: Option<[f32; 4]> = None;
    for frame in &scene.poses {
        let (t, mut r) = pose_trs(&frame[i]);
        // Keep consecutive quaternions in one hemisphere so interpolation takes the
        // short way.
        if let Some(p) = previous {
            if p.iter().zip(&r).map(|(a, b)| a * b).sum::<f32>() < 0.0 {
                r = r.map(|x| -x);
            }
        }
        previous = Some(r);
        translations.extend_from_slice(&t);
        rotations.extend_from_slice(&r);
    }
    (translations, rotations)
}

/// The binary glTF container: header, the JSON chunk (space-padded to 4 bytes) and
/// the binary chunk. The document goes to text through a JSON value, whose numbers
/// are the `f32`s widened to `f64`: printed in full, they read back as exactly the
/// numbers in the binary chunk in double precision too (JavaScript viewers), which the
/// shortest `f32` digits (`0.3` for `0.3f32`) would not.
fn glb_container(doc: &json::Root, bin: &[u8]) -> Vec<u8> {
    let value = doc.to_value().expect("glTF document of plain values");
    let mut json_bytes = serde_json::to_vec(&value).expect("JSON of plain values");
    while json_bytes.len() % 4 != 0 {
        json_bytes.push(b' ');
    }
    let total = 12 + 8 + json_bytes.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(bin);
    out
}

/// Translation and unit quaternion `[x, y, z, w]` of a (Z-up) pose, in glTF's Y-up.
fn pose_trs(p: &pickarm_core::spatial::Pose) -> ([f32; 3], [f32; 4]) {
    let p = &y_up_pose(p);
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(p.rotation));
    let t = p.translation;
    (
        [t.x as f32, t.y as f32, t.z as f32],
        [q.i as f32, q.j as f32, q.k as f32, q.w as f32],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Body;
    use nalgebra::Vector3;
    use pickarm_core::shape::Shape;
    use pickarm_core::spatial::Pose;
    use serde_json::Value;

    fn sample_scene() -> Scene {
        let bodies = vec![
            Body {
                name: "link".into(),
                shapes: vec![Shape::Cylinder {
                    from: Vector3::zeros(),
                    to: Vector3::new(0.3, 0.0, 0.0),
                    radius: 0.02,
                    inner_radius: 0.0,
                }],
                color: [0.8, 0.3, 0.2],
                moving: true,
            },
            Body {
                name: "ground".into(),
                shapes: vec![],
                color: [0.5; 3],
                moving: false,
            },
        ];
        let times: Vec<f64> = (0..5).map(|k| k as f64 * 0.25).collect();
        let poses = times
            .iter()
            .map(|&t| {
                let r = *Rotation3::from_axis_angle(&Vector3::z_axis(), t).matrix();
                vec![Pose::new(r, Vector3::new(0.0, 0.0, 0.3)), Pose::IDENTITY]
            })
            .collect();
        Scene {
            title: "t".into(),
            bodies,
            times,
            poses,
            joints: vec![],
            trace: vec![],
            floor: 0.0,
        }
    }

    #[test]
    fn glb_layout_is_consistent() {
        let glb = scene_to_glb(&sample_scene());
        assert_eq!(&glb[0..4], b"glTF");
        assert_eq!(
            u32::from_le_bytes(glb[8..12].try_into().unwrap()) as usize,
            glb.len()
        );
        let json_len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
        assert_eq!(&glb[16..20], b"JSON");
        let doc: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
        let bin_len =
            u32::from_le_bytes(glb[20 + json_len..24 + json_len].try_into().unwrap()) as usize;
        assert_eq!(
            doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
            bin_len
        );
        assert_eq!(json_len % 4, 0);
        assert_eq!(bin_len % 4, 0);
        // One moving body: a translation and a rotation channel.
        assert_eq!(
            doc["animations"][0]["channels"].as_array().unwrap().len(),
            2
        );
        // Rotation output at t = 1 s: 1 rad about pickarm's z, which is glTF's +y:
        // quaternion (0, sin 0.5, 0, cos 0.5).
        let acc = &doc["accessors"][doc["animations"][0]["samplers"][1]["output"]
            .as_u64()
            .unwrap() as usize];
        let view = &doc["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
        let off = 24 + json_len + 4 + view["byteOffset"].as_u64().unwrap() as usize + 4 * 4 * 4;
        let f =
            |k: usize| f32::from_le_bytes(glb[off + 4 * k..off + 4 * k + 4].try_into().unwrap());
        assert!((f(1) - 0.5f32.sin()).abs() < 1e-6 && (f(3) - 0.5f32.cos()).abs() < 1e-6);
        assert!(f(0).abs() < 1e-7 && f(2).abs() < 1e-7);
    }

    /// Runs the Khronos glTF validator (npm `gltf-validator`, installed into
    /// `tools/gltf-validator` by `npm ci` on first use) on `glb`; returns its report, or
    /// `None` when Node.js is not installed (the only case in which the check is skipped).
    pub(crate) fn khronos_validate(glb: &[u8]) -> Option<Value> {
        use std::process::Command;
        if Command::new("node").arg("--version").output().is_err() {
            // CI must validate: there a missing Node.js is a failure, not a skip.
            assert!(
                std::env::var_os("CI").is_none(),
                "CI: Node.js is required for the glTF validator"
            );
            eprintln!("SKIPPED glTF validation: Node.js (node) is not installed");
            return None;
        }
        let tool =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tools/gltf-validator");
        if !tool.join("node_modules/gltf-validator").exists() {
            let st = Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&tool)
                .status();
            assert!(
                st.map(|s| s.success()).unwrap_or(false),
                "npm ci in {} failed",
                tool.display()
            );
        }
        let path = std::env::temp_dir().join(format!(
            "pickarm-validate-{}-{}.glb",
            std::process::id(),
            glb.len()
        ));
        std::fs::write(&path, glb).unwrap();
        let out = Command::new("node")
            .arg(tool.join("validate.mjs"))
            .arg(&path)
            .output()
            .expect("run node");
        let _ = std::fs::remove_file(&path);
        let report: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
            panic!(
                "validator output ({e}): {}",
                String::from_utf8_lossy(&out.stderr)
            )
        });
        Some(report)
    }

    #[test]
    fn khronos_validator_finds_no_errors() {
        let scene = crate::animation::tests::eggplant_scene(1.0, 50);
        if let Some(report) = khronos_validate(&scene_to_glb(&scene)) {
            println!("validator: {report}");
            assert_eq!(report["errors"], 0, "{report}");
        }
        if let Some(report) = khronos_validate(&scene_to_glb(&sample_scene())) {
            assert_eq!(report["errors"], 0, "{report}");
        }
        // The paper's mechanism from a real simulation run.
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(100),
            ..Default::default()
        };
        let results = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        let scene = crate::scene::scene_from_simulation(&mech, &results);
        assert!(scene.bodies.iter().filter(|b| b.moving).count() >= 4);
        if let Some(report) = khronos_validate(&scene_to_glb(&scene)) {
            assert_eq!(report["errors"], 0, "{report}");
            assert_eq!(report["warnings"], 0, "{report}");
        }
    }
}

/// World bounds of a glb's meshes at the nodes' poses, read back with the `gltf` crate
/// (an independent glTF 2.0 reader).
#[cfg(test)]
pub(crate) fn glb_bounds(glb: &[u8]) -> ([f32; 3], [f32; 3]) {
    let doc = gltf::Gltf::from_slice(glb).expect("a valid glb");
    let blob = doc.blob.clone().expect("binary chunk");
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for node in doc.nodes() {
        let Some(mesh) = node.mesh() else { continue };
        let m = nalgebra::Matrix4::from(node.transform().matrix());
        for prim in mesh.primitives() {
            let reader = prim.reader(|_| Some(&blob));
            for p in reader.read_positions().expect("positions") {
                let w = m * nalgebra::Vector4::new(p[0], p[1], p[2], 1.0);
                for k in 0..3 {
                    lo[k] = lo[k].min(w[k]);
                    hi[k] = hi[k].max(w[k]);
                }
            }
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod y_up_tests {
    use super::*;

    /// Read back with the `gltf` crate (an independent glTF 2.0 reader): the eggplant arm
    /// at rest, arm out along +x at the 340 mm shoulder, spans y = 0 (the floor, bottom
    /// of the bed) to about 0.37 m and stays within the tube radii across z.
    #[test]
    fn the_eggplant_glb_is_y_up_for_a_gltf_reader() {
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(10),
            ..Default::default()
        };
        let results = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        let scene = crate::scene::scene_from_simulation(&mech, &results);
        let glb = scene_to_glb(&scene);
        let (lo, hi) = glb_bounds(&glb);
        assert!(
            lo[1].abs() < 1e-4 && (hi[1] - 0.37).abs() < 0.02,
            "y {lo:?} {hi:?}"
        );
        assert!(
            lo[0] > -0.11 && (hi[0] - 0.88).abs() < 0.01,
            "x {lo:?} {hi:?}"
        );
        assert!(lo[2] > -0.11 && hi[2] < 0.11, "z {lo:?} {hi:?}");
    }
}
