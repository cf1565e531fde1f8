//! The animated scene of a picking run (for the GIF and the glTF): the arm drawn as the
//! capsules its collision checks use, the platform, the stems, and the fruit, which
//! leave their plant when detached, ride in the gripper and land in the bin (or in the
//! on-board store at the base).
use nalgebra::{Matrix3, Rotation3, Vector3};
use pickarm_core::kinematics::{
    KinematicsData, compute_forward_kinematics, get_frame, get_gripper_pose,
};
use pickarm_core::pick::{PickPlan, PickTask, SegmentKind, Stem};
use pickarm_core::shape::Shape;
use pickarm_core::spatial::Pose;

use crate::scene::{Body, Scene};

const ARM: [[f32; 3]; 2] = [[0.85, 0.45, 0.20], [0.20, 0.50, 0.80]];
const PLATFORM: [f32; 3] = [0.55, 0.55, 0.60];
const STEM: [f32; 3] = [0.30, 0.70, 0.35];

/// An sRGB colour as the scene's floats.
fn rgb(c: [u8; 3]) -> [f32; 3] {
    c.map(|v| f32::from(v) / 255.0)
}

/// The capsule end points of the arm at `q` (robot world): frame origins without
/// repeats, then the gripper centre.
fn arm_points(task: &PickTask, data: &mut KinematicsData, q: &[f64]) -> Vec<Vector3<f64>> {
    compute_forward_kinematics(&task.model, data, q);
    let mut pts: Vec<Vector3<f64>> = Vec::new();
    for i in 0..=task.model.dof() {
        let p = get_frame(data, i).translation;
        if pts.last().is_none_or(|l| (p - l).norm() > 1e-9) {
            pts.push(p);
        }
    }
    let g = get_gripper_pose(data).translation;
    if pts.last().is_none_or(|l| (g - l).norm() > 1e-9) {
        pts.push(g);
    }
    pts
}

/// A rotation taking z to `d` (unit).
fn z_to(d: &Vector3<f64>) -> Matrix3<f64> {
    Rotation3::rotation_between(&Vector3::z(), d)
        .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI))
        .into_inner()
}

/// The scene of the run between 0 and `until` (s of the run), `frames` frames evenly
/// spaced; `playback` (s) is the length the frames are stamped over (a time lapse when
/// shorter than the run, real time when equal).
pub fn pick_scene(
    task: &PickTask,
    plan: &PickPlan,
    until: f64,
    frames: usize,
    playback: f64,
) -> Scene {
    let s = &task.scenario;
    let w = s.world_from_robot;
    let frames = frames.max(2);
    let until = until.clamp(0.0, plan.report.total_time);
    let mut data = KinematicsData::new(&task.model);
    // Link segments and their lengths at home (fixed for revolute chains).
    let home_pts = arm_points(task, &mut data, &task.home);
    let r = task.link_radius;
    let floor = s.floor.unwrap_or(0.0);
    let mut bodies = link_bodies(&home_pts, r);
    let links = bodies.len();
    let shown = shown_fruit(task, plan, until);
    bodies.push(platform_body(task, r));
    bodies.push(stems_body(task, plan, until));
    let fruit0 = bodies.len();
    bodies.extend(shown.iter().map(|&i| fruit_body(task, plan, i)));
    let (taken, landed) = fruit_times(task, plan);
    let drop_at = {
        let d = arm_points(task, &mut data, &task.drop);
        *d.last().expect("gripper")
    };
    let world_at = |x: f64| {
        Pose::new(
            w.rotation,
            w.translation + Vector3::new(x - w.translation.x, 0.0, 0.0),
        )
    };
    let mut times = Vec::with_capacity(frames);
    let mut poses = Vec::with_capacity(frames);
    let mut joints = Vec::with_capacity(frames);
    let mut trace = Vec::with_capacity(frames);
    for k in 0..frames {
        let t = until * k as f64 / (frames - 1) as f64;
        let state = plan.state_at(task, t);
        let world = world_at(state.platform_x);
        let pts: Vec<Vector3<f64>> = arm_points(task, &mut data, &state.joints)
            .iter()
            .map(|p| world.transform_point(p))
            .collect();
        let mut frame = Vec::with_capacity(bodies.len());
        frame.extend(link_poses(&pts, links));
        let shift = Pose::new(Matrix3::identity(), world.translation - w.translation);
        frame.push(shift.compose(&w));
        frame.push(w);
        let gripper = *pts.last().expect("gripper");
        let bin = world.transform_point(&drop_at);
        frame.extend(fruit_poses(
            task,
            &shown,
            (&taken, &landed),
            t,
            gripper,
            bin,
        ));
        debug_assert_eq!(frame.len(), fruit0 + shown.len());
        times.push(playback * k as f64 / (frames - 1) as f64);
        poses.push(frame);
        joints.push(pts.clone());
        trace.push(gripper);
    }
    Scene {
        title: format!("{} ({})", s.name, task.model.name()),
        bodies,
        times,
        poses,
        joints,
        trace,
        floor,
    }
}

/// Where each shown fruit is at time `t`: on its plant (world), in the gripper once
/// taken, and once landed in a pile at the bin (or the store), a fruit diameter apart.
fn fruit_poses(
    task: &PickTask,
    shown: &[usize],
    (taken, landed): (&[f64], &[f64]),
    t: f64,
    gripper: Vector3<f64>,
    bin: Vector3<f64>,
) -> Vec<Pose> {
    let s = &task.scenario;
    let w = s.world_from_robot;
    let mut stored = 0usize;
    shown
        .iter()
        .map(|&i| {
            let at = if t >= landed[i] {
                stored += 1;
                bin + Vector3::new(0.0, 0.0, -2.0 * s.fruit_radius * (1 + stored % 3) as f64)
            } else if t >= taken[i] {
                gripper
            } else {
                w.transform_point(&s.fruits[i].position)
            };
            Pose::new(Matrix3::identity(), at)
        })
        .collect()
}

/// One moving body per link: a cylinder along its local z of the link's length at
/// home, and a sphere at its joint.
fn link_bodies(home_pts: &[Vector3<f64>], r: f64) -> Vec<Body> {
    home_pts
        .windows(2)
        .enumerate()
        .map(|(k, p)| Body {
            name: format!("link {}", k + 1),
            shapes: vec![
                Shape::Cylinder {
                    from: Vector3::zeros(),
                    to: Vector3::new(0.0, 0.0, (p[1] - p[0]).norm()),
                    radius: r,
                    inner_radius: 0.0,
                },
                Shape::Sphere {
                    center: Vector3::zeros(),
                    radius: r * 1.15,
                },
            ],
            color: ARM[k % 2],
            moving: true,
        })
        .collect()
}

/// The platform stops (their x along the row) the animated part of the run visits.
fn visited_stops(plan: &PickPlan, until: f64) -> Vec<f64> {
    plan.segments
        .iter()
        .filter(|seg| seg.start <= until)
        .map(|seg| plan.stops[seg.stop].x)
        .chain(std::iter::once(plan.stops[0].x))
        .collect()
}

/// Whether a point (robot frame) is within reach of a stop the animated part of the run
/// visits: only that is drawn (a long row would be too small to see and too slow to
/// render).
fn near_visited(task: &PickTask, plan: &PickPlan, until: f64) -> impl Fn(&Vector3<f64>) -> bool {
    let w = task.scenario.world_from_robot;
    let reach = task.model.reach_bound();
    let visited = visited_stops(plan, until);
    move |p: &Vector3<f64>| {
        let x = w.transform_point(p).x;
        visited.iter().any(|v| (x - v).abs() <= reach + 0.3)
    }
}

/// The fruit drawn: those near the visited stops.
fn shown_fruit(task: &PickTask, plan: &PickPlan, until: f64) -> Vec<usize> {
    let near = near_visited(task, plan, until);
    let fruits = &task.scenario.fruits;
    (0..fruits.len())
        .filter(|&i| near(&fruits[i].position))
        .collect()
}

/// The platform: a slab on the floor and the pedestal up to the base frame.
fn platform_body(task: &PickTask, r: f64) -> Body {
    let s = &task.scenario;
    let floor = s.floor.unwrap_or(0.0);
    let base = task.model.world_from_base().translation;
    let reach = task.model.reach_bound();
    Body {
        name: "platform".into(),
        shapes: vec![
            Shape::Cuboid {
                center: Vector3::new(base.x, base.y, floor + 0.03),
                size: Vector3::new(0.6 * reach, 0.5 * reach, 0.06),
                rotation: Matrix3::identity(),
            },
            Shape::Cylinder {
                from: Vector3::new(base.x, base.y, floor + 0.06),
                to: base,
                radius: 1.6 * r,
                inner_radius: 0.0,
            },
        ],
        color: PLATFORM,
        moving: !s.platform_stops.is_empty(),
    }
}

/// The plants' stems near the visited stops.
fn stems_body(task: &PickTask, plan: &PickPlan, until: f64) -> Body {
    let near = near_visited(task, plan, until);
    Body {
        name: "stems".into(),
        shapes: task
            .scenario
            .stems
            .iter()
            .filter(|st| near(&st.base))
            .map(Stem::shape)
            .collect(),
        color: STEM,
        moving: false,
    }
}

/// Fruit `i`: in its crop's colour when the run picks it, in dark grey when not.
fn fruit_body(task: &PickTask, plan: &PickPlan, i: usize) -> Body {
    let s = &task.scenario;
    let f = &s.fruits[i];
    let picked = plan.report.picks.get(i).is_some_and(|p| p.picked);
    Body {
        name: format!("fruit {}", f.id),
        shapes: vec![Shape::Sphere {
            center: Vector3::zeros(),
            radius: s.fruit_radius,
        }],
        color: rgb(if picked {
            s.fruit_color
        } else {
            pickarm_core::pick::NOT_REACHED_COLOR
        }),
        moving: true,
    }
}

/// When each picked fruit leaves its plant (end of detach) and when it lands (end of
/// its release, or of its retreat with on-board storage); infinite for the others.
fn fruit_times(task: &PickTask, plan: &PickPlan) -> (Vec<f64>, Vec<f64>) {
    let s = &task.scenario;
    let mut taken = vec![f64::INFINITY; s.fruits.len()];
    let mut landed = vec![f64::INFINITY; s.fruits.len()];
    for seg in &plan.segments {
        let end = seg.start + seg.duration;
        match seg.kind {
            SegmentKind::Detach => taken[seg.fruit] = taken[seg.fruit].min(end),
            SegmentKind::Release => landed[seg.fruit] = landed[seg.fruit].min(end),
            SegmentKind::Retreat if s.drop_every == 0 => {
                landed[seg.fruit] = landed[seg.fruit].min(end)
            }
            _ => {}
        }
    }
    (taken, landed)
}

/// Each link's pose in a frame: at its joint point, its z along the link.
fn link_poses(pts: &[Vector3<f64>], links: usize) -> impl Iterator<Item = Pose> + '_ {
    (0..links).map(move |l| {
        let (a, b) = (pts[l], pts.get(l + 1).copied().unwrap_or(pts[l]));
        let d = b - a;
        let rot = if d.norm() > 1e-12 {
            z_to(&d.normalize())
        } else {
            Matrix3::identity()
        };
        Pose::new(rot, a)
    })
}

/// What [`write_pick_animation`] wrote.
#[cfg(feature = "gif")]
pub struct PickAnimation {
    /// `pick.gif` and `pick.glb`.
    pub files: Vec<std::path::PathBuf>,
    /// The GIF's bytes.
    pub gif: Vec<u8>,
    /// The glTF's bytes (Y-up).
    pub glb: Vec<u8>,
    /// The real-time scene the glTF holds.
    pub realtime: Scene,
}

/// Frames per second of the picking GIF.
pub const GIF_FPS: f64 = 10.0;
/// The GIF plays the first three platform stops (the whole run when it has no more)
/// in at most this many seconds.
pub const GIF_SECONDS: f64 = 30.0;

/// The end of the first three stops' segments (s of the run).
pub fn first_stops_end(plan: &PickPlan, stops: usize) -> f64 {
    plan.segments
        .iter()
        .filter(|seg| seg.stop < stops)
        .map(|seg| seg.start + seg.duration)
        .fold(0.0, f64::max)
}

/// Writes `DIR/pick.gif` (a time lapse of the first three stops) and `DIR/pick.glb`
/// (the whole run in real time, sampled every 0.1 s, at most 3000 frames).
#[cfg(feature = "gif")]
pub fn write_pick_animation(
    dir: &std::path::Path,
    task: &PickTask,
    plan: &PickPlan,
) -> crate::Result<PickAnimation> {
    use crate::animation::{AnimationOptions, render_gif};
    let until = first_stops_end(plan, 3);
    let playback = until.clamp(1.0, GIF_SECONDS);
    let frames = (playback * GIF_FPS).floor() as usize + 1;
    let scene = pick_scene(task, plan, until, frames, playback);
    let options = AnimationOptions {
        fps: GIF_FPS,
        time_scale: until.max(1e-9) / playback,
        ..AnimationOptions::default()
    };
    let mut gif = Vec::new();
    render_gif(&scene, &options, &mut gif)?;
    let gif_path = dir.join("pick.gif");
    crate::write_atomic(&gif_path, &gif)?;
    let total = plan.report.total_time;
    let frames = ((total / 0.1).ceil() as usize + 1).clamp(2, 3000);
    let realtime = pick_scene(task, plan, total, frames, total.max(1e-3));
    let glb = crate::gltf::scene_to_glb(&realtime);
    let glb_path = dir.join("pick.glb");
    crate::write_atomic(&glb_path, &glb)?;
    Ok(PickAnimation {
        files: vec![gif_path, glb_path],
        gif,
        glb,
        realtime,
    })
}
