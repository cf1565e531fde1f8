//! A neutral description of an animated mechanism (shapes, per-frame poses, a marker
//! trace), shared by the GIF renderer and the glTF writer.
use nalgebra::{Matrix3, Vector3};
use pickarm_core::shape::{Shape, mirrors};
use pickarm_core::spatial::Pose;

/// One rigid body of the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name (becomes the glTF node name).
    pub name: String,
    /// Shapes in the body frame (no compounds: [`push_shapes`] flattens them).
    pub shapes: Vec<Shape>,
    /// RGB colour, 0..1.
    pub color: [f32; 3],
    /// Whether the body moves (ground-fixed bodies get no animation channel).
    pub moving: bool,
}

/// An animated scene: bodies, their `world_from_body` pose at each time, joint
/// centres to mark, and the path of a marker to trace.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Title (model name).
    pub title: String,
    /// Bodies.
    pub bodies: Vec<Body>,
    /// Sample times (s), increasing.
    pub times: Vec<f64>,
    /// `poses[k][b]`: pose of body b at `times[k]`.
    pub poses: Vec<Vec<Pose>>,
    /// `joints[k]`: joint centres (world) at `times[k]`.
    pub joints: Vec<Vec<Vector3<f64>>>,
    /// `trace[k]`: the traced marker's position at `times[k]`.
    pub trace: Vec<Vector3<f64>>,
    /// Floor height (world z), drawn as a grid.
    pub floor: f64,
}

/// A triangle mesh with per-vertex normals (flat shading: vertices are not shared
/// across faces with different normals).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Vertex normals (unit).
    pub normals: Vec<[f32; 3]>,
    /// Triangle corner indices, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

impl Mesh {
    fn push_triangle(
        &mut self,
        a: Vector3<f64>,
        b: Vector3<f64>,
        c: Vector3<f64>,
        n: Vector3<f64>,
    ) {
        let base = self.positions.len() as u32;
        for p in [a, b, c] {
            self.positions.push([p.x as f32, p.y as f32, p.z as f32]);
            self.normals.push([n.x as f32, n.y as f32, n.z as f32]);
        }
        self.indices.extend_from_slice(&[base, base + 1, base + 2]);
    }

    fn push_quad(
        &mut self,
        a: Vector3<f64>,
        b: Vector3<f64>,
        c: Vector3<f64>,
        d: Vector3<f64>,
        n: Vector3<f64>,
    ) {
        self.push_triangle(a, b, c, n);
        self.push_triangle(a, c, d, n);
    }

    /// Appends the triangulation of `shape` (cylinders with `segments` sides; a hollow
    /// cylinder is drawn by its outside, a mesh that was not loaded not at all).
    pub fn add_shape(&mut self, shape: &Shape, segments: usize) {
        match shape {
            Shape::Cylinder {
                from, to, radius, ..
            } => self.add_cylinder(from, to, *radius, segments.max(3)),
            Shape::Cuboid {
                center,
                size,
                rotation,
            } => self.add_cuboid(center, size, rotation),
            Shape::Sphere { center, radius } => self.add_sphere(center, *radius, segments.max(6)),
            Shape::Mesh {
                pose,
                scale,
                mesh: Some(mesh),
                ..
            } => {
                // A mirroring scale turns the file's winding: keep the triangles outward.
                let mirrored = mirrors(scale);
                for [a, b, c] in mesh.placed(pose, scale) {
                    let (b, c) = if mirrored { (c, b) } else { (b, c) };
                    let n = (b - a).cross(&(c - a));
                    if n.norm() > 0.0 {
                        self.push_triangle(a, b, c, n.normalize());
                    }
                }
            }
            Shape::Mesh { mesh: None, .. } => {}
            Shape::Compound(parts) => {
                for s in parts {
                    self.add_shape(s, segments);
                }
            }
        }
    }

    fn add_sphere(&mut self, center: &Vector3<f64>, radius: f64, segments: usize) {
        if radius <= 0.0 {
            return;
        }
        let rings = segments / 2;
        let point = |i: usize, j: usize| {
            let theta = std::f64::consts::PI * i as f64 / rings as f64;
            let phi = std::f64::consts::TAU * j as f64 / segments as f64;
            Vector3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            )
        };
        for i in 0..rings {
            for j in 0..segments {
                let (a, b, c, d) = (
                    point(i, j),
                    point(i + 1, j),
                    point(i + 1, j + 1),
                    point(i, j + 1),
                );
                let n = (a + b + c + d).normalize();
                let at = |u: Vector3<f64>| center + u * radius;
                if i > 0 {
                    self.push_triangle(at(a), at(b), at(d), n);
                }
                if i + 1 < rings {
                    self.push_triangle(at(b), at(c), at(d), n);
                }
            }
        }
    }

    fn add_cylinder(
        &mut self,
        from: &Vector3<f64>,
        to: &Vector3<f64>,
        radius: f64,
        segments: usize,
    ) {
        let axis = to - from;
        let len = axis.norm();
        if len <= 0.0 || radius <= 0.0 {
            return;
        }
        let w = axis / len;
        let helper = if w.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let u = w.cross(&helper).normalize();
        let v = w.cross(&u);
        let ring = |k: usize| {
            let a = std::f64::consts::TAU * k as f64 / segments as f64;
            u * a.cos() + v * a.sin()
        };
        for k in 0..segments {
            let (r0, r1) = (ring(k), ring(k + 1));
            let (a, b) = (from + r0 * radius, from + r1 * radius);
            let (c, d) = (to + r1 * radius, to + r0 * radius);
            let n = (r0 + r1).normalize();
            self.push_quad(a, b, c, d, n);
            self.push_triangle(*to, d, c, w);
            self.push_triangle(*from, b, a, -w);
        }
    }

    fn add_cuboid(&mut self, center: &Vector3<f64>, size: &Vector3<f64>, rotation: &Matrix3<f64>) {
        let h = size * 0.5;
        let axes = [
            rotation.column(0).into_owned(),
            rotation.column(1).into_owned(),
            rotation.column(2).into_owned(),
        ];
        for k in 0..3 {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            for sign in [1.0, -1.0] {
                let n = axes[k] * sign;
                let c = center + n * h[k];
                let (a, b) = (axes[i] * h[i], axes[j] * h[j] * sign);
                self.push_quad(c - a - b, c + a - b, c + a + b, c - a + b, n);
            }
        }
    }

    /// Axis-aligned bounds of the positions `(min, max)`; zeros when empty.
    pub fn bounds(&self) -> ([f32; 3], [f32; 3]) {
        if self.positions.is_empty() {
            return ([0.0; 3], [0.0; 3]);
        }
        let mut lo = [f32::INFINITY; 3];
        let mut hi = [f32::NEG_INFINITY; 3];
        for p in &self.positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (lo, hi)
    }
}

/// The mesh of a body (all its shapes).
pub fn body_mesh(body: &Body, segments: usize) -> Mesh {
    let mut m = Mesh::default();
    for s in &body.shapes {
        m.add_shape(s, segments);
    }
    m
}

/// Colours for bodies, cycled: distinct in colour and in grey level.
const BODY_COLORS: [[f32; 3]; 8] = [
    [0.55, 0.55, 0.60],
    [0.85, 0.45, 0.20],
    [0.20, 0.50, 0.80],
    [0.30, 0.70, 0.35],
    [0.80, 0.70, 0.20],
    [0.60, 0.35, 0.70],
    [0.25, 0.70, 0.75],
    [0.75, 0.30, 0.45],
];

/// Scene shapes (in a body frame, `body_from_world`) of a part's world geometry, a
/// compound's members one by one.
pub fn push_shapes(g: &Shape, body_from_world: &Pose, out: &mut Vec<Shape>) {
    match g {
        Shape::Compound(parts) => {
            for g in parts {
                push_shapes(g, body_from_world, out);
            }
        }
        g => out.push(g.transformed(body_from_world)),
    }
}

/// The animated scene of a simulation run: one body per moving part (its geometry in
/// the part frame), the joint centres (marker i of every joint) and the path of the
/// first output marker.
pub fn scene_from_simulation(
    mech: &pickarm_core::mbd::Mechanism,
    results: &pickarm_core::mbd::SimulationResults,
) -> Scene {
    let mut bodies = moving_part_bodies(results);
    // Shapes fixed to ground (a URDF base link's visuals) as one still body, last.
    let mut poses = results.part_poses.clone();
    if let Some(still) = ground_body(mech, results, &bodies) {
        bodies.push(still);
        for frame in &mut poses {
            frame.push(pickarm_core::spatial::Pose::IDENTITY);
        }
    }
    let trace = results
        .markers
        .first()
        .map(|m| m.position.clone())
        .unwrap_or_default();
    Scene {
        title: results.name.clone(),
        bodies,
        times: results.times.clone(),
        poses,
        joints: joint_centres(mech, results),
        trace,
        floor: results.floor.unwrap_or(0.0),
    }
}

/// One body per moving part: its geometry in the part frame; moving when its pose
/// changes during the run.
fn moving_part_bodies(results: &pickarm_core::mbd::SimulationResults) -> Vec<Body> {
    results
        .part_names
        .iter()
        .enumerate()
        .map(|(p, name)| {
            let body_from_world = results.part_declared[p].inverse();
            let mut shapes = Vec::new();
            if let Some(g) = &results.part_geometry[p] {
                push_shapes(g, &body_from_world, &mut shapes);
            }
            let moving = (0..results.times.len())
                .any(|k| results.part_poses[k][p] != results.part_poses[0][p]);
            Body {
                name: name.clone(),
                shapes,
                color: BODY_COLORS[p % BODY_COLORS.len()],
                moving,
            }
        })
        .collect()
}

/// The still body fixed to ground: the ground's shapes, or for a robot whose base
/// stands above the floor with nothing drawn under it (a generated mechanism) a
/// pedestal column from the floor to the base origin, so the arm does not float.
fn ground_body(
    mech: &pickarm_core::mbd::Mechanism,
    results: &pickarm_core::mbd::SimulationResults,
    bodies: &[Body],
) -> Option<Body> {
    use pickarm_core::mbd::PartId;
    let ground = mech.part(PartId::GROUND);
    let lowest = bodies
        .iter()
        .enumerate()
        .flat_map(|(p, b)| {
            let pose = results.part_poses.first().map(|f| f[p]);
            body_mesh(b, 8).positions.into_iter().map(move |v| {
                let v = Vector3::new(v[0] as f64, v[1] as f64, v[2] as f64);
                pose.map_or(v, |q| q.transform_point(&v)).z
            })
        })
        .fold(f64::INFINITY, f64::min);
    let pedestal = match (ground.geometry(), mech.robot()) {
        (None, Some(robot)) => {
            let top = robot.world_from_base().translation;
            let floor = results.floor.unwrap_or(0.0);
            let radius = (robot.reach_bound() / 25.0).clamp(0.01, 0.08);
            (top.z - floor > 2.0 * radius && lowest > floor + radius).then(|| Shape::Cylinder {
                from: Vector3::new(top.x, top.y, floor),
                to: top,
                radius,
                inner_radius: 0.0,
            })
        }
        _ => None,
    };
    let g = ground.geometry().or(pedestal.as_ref())?;
    let mut shapes = Vec::new();
    push_shapes(g, &pickarm_core::spatial::Pose::IDENTITY, &mut shapes);
    Some(Body {
        name: if ground.geometry().is_some() {
            "base".into()
        } else {
            "pedestal".into()
        },
        shapes,
        color: BODY_COLORS[0],
        moving: false,
    })
}

/// Per frame the joint centres: marker i of every joint, carried by its moving part
/// (or where it was declared, on ground).
fn joint_centres(
    mech: &pickarm_core::mbd::Mechanism,
    results: &pickarm_core::mbd::SimulationResults,
) -> Vec<Vec<Vector3<f64>>> {
    use pickarm_core::mbd::PartId;
    // Moving part index of a part id (ground has none).
    let index_of = |id: PartId| {
        results
            .part_names
            .iter()
            .position(|n| n == mech.part(id).name())
    };
    (0..results.times.len())
        .map(|k| {
            mech.joints()
                .iter()
                .map(|j| {
                    let m = mech.marker(j.i());
                    match index_of(m.part()) {
                        Some(p) => results.part_poses[k][p]
                            .transform_point(&m.part_from_marker().translation),
                        None => mech.declared_marker_pose(j.i()).translation,
                    }
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Divergence theorem: volume = 1/3 sum over faces of (centroid . normal) * area.
    fn volume(m: &Mesh) -> f64 {
        m.indices
            .chunks(3)
            .map(|t| {
                let p = |i: u32| {
                    let v = m.positions[i as usize];
                    Vector3::new(v[0] as f64, v[1] as f64, v[2] as f64)
                };
                let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn cylinder_mesh_is_closed_outward_with_the_polygon_volume() {
        let mut m = Mesh::default();
        let n = 24;
        m.add_shape(
            &Shape::Cylinder {
                from: Vector3::new(0.1, 0.2, 0.3),
                to: Vector3::new(0.5, 0.2, 0.3),
                radius: 0.05,
                inner_radius: 0.0,
            },
            n,
        );
        // A regular n-gon prism: area n/2 r^2 sin(2 pi / n) times the length.
        let expected =
            0.5 * n as f64 * 0.05f64.powi(2) * (std::f64::consts::TAU / n as f64).sin() * 0.4;
        assert!(
            (volume(&m) - expected).abs() < 1e-8 * expected.max(1.0),
            "{} vs {expected}",
            volume(&m)
        );
    }

    #[test]
    fn cuboid_mesh_volume_and_bounds() {
        let mut m = Mesh::default();
        m.add_shape(
            &Shape::Cuboid {
                center: Vector3::new(1.0, 0.0, 0.0),
                size: Vector3::new(0.2, 0.4, 0.6),
                rotation: Matrix3::identity(),
            },
            8,
        );
        assert!((volume(&m) - 0.048).abs() < 1e-7);
        let (lo, hi) = m.bounds();
        assert!((lo[0] - 0.9).abs() < 1e-6 && (hi[2] - 0.3).abs() < 1e-6);
    }
}
