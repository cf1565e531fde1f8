//! In-process animated GIF of a [`Scene`]: a small software rasteriser (perspective
//! camera, z-buffer, flat Lambert shading) drawing the bodies as solid meshes over a
//! floor grid, with joint centres marked, a fading trace of the marker path and a time
//! stamp. Pixels are palette indices from the start (every colour drawn is one of the
//! palette's shade ramps), so no colour quantisation is needed.
use std::io::Write;

use nalgebra::Vector3;

use super::scene::{Mesh, Scene, body_mesh};

mod camera;
mod options;
mod palette;
mod raster;

use camera::Camera;
pub use options::{AnimationOptionError, AnimationOptions};
use palette::{FIRST_BODY, GRID, JOINT, SHADES, TRACE_LEVELS, TRACE0, palette};
use raster::{Canvas, text};

/// Number of frames [`render_gif`] writes for `scene` at `fps`.
pub fn frame_count(scene: &Scene, fps: f64) -> usize {
    match (scene.times.first(), scene.times.last()) {
        // Saturates for absurd spans (then refused by the frame limit).
        (Some(a), Some(b)) => (((b - a) * fps).floor() as usize).saturating_add(1),
        _ => 0,
    }
}

/// Renders `scene` as an animated GIF (looping) into `out`.
pub fn render_gif(
    scene: &Scene,
    options: &AnimationOptions,
    out: impl Write,
) -> crate::error::Result<()> {
    check_animation(scene, options)?;
    let meshes: Vec<Mesh> = scene.bodies.iter().map(|b| body_mesh(b, 20)).collect();
    let (colors, slots) = color_slots(scene)?;
    let (center, radius) = motion_bounds(scene);
    let camera = Camera::looking_at(center, radius / (options.fov / 2.0).sin() * 1.05, options);
    let light = Vector3::new(0.4, -0.5, 0.77).normalize();

    let (w, h) = (options.width as usize, options.height as usize);
    let mut canvas = Canvas {
        w,
        h,
        pixels: vec![0; w * h],
        depth: vec![0.0; w * h],
    };
    let gif_err =
        |e: gif::EncodingError| crate::error::PostError::Other(format!("GIF encoding failed: {e}"));
    let mut enc = gif::Encoder::new(out, options.width, options.height, &palette(&colors))
        .map_err(gif_err)?;
    enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
    let delay = (100.0 / options.fps).round().max(1.0) as u16;
    let t0 = scene.times[0];
    let grid_half = (radius * 1.2 / 0.1).ceil() as i64;

    for frame in 0..frame_count(scene, options.fps) {
        let t = t0 + frame as f64 / options.fps;
        let k = scene
            .times
            .partition_point(|&s| s < t)
            .min(scene.times.len() - 1);
        canvas.clear();
        draw_floor_grid(&mut canvas, &camera, center, grid_half, scene.floor);
        draw_bodies(
            &mut canvas,
            &camera,
            &meshes,
            &scene.poses[k],
            &slots,
            &light,
        );
        // Fading marker trace up to now, then joints and the time stamp on top.
        draw_trace_and_joints(&mut canvas, &camera, scene, k);
        text(
            &mut canvas,
            &format!("t = {:.2} s", (scene.times[k] - t0) * options.time_scale),
            10,
            10,
            2,
        );
        let frame = gif::Frame {
            width: options.width,
            height: options.height,
            delay,
            buffer: std::borrow::Cow::Borrowed(&canvas.pixels),
            ..gif::Frame::default()
        };
        enc.write_frame(&frame).map_err(gif_err)?;
    }
    Ok(())
}

/// The options and the scene make an animation: a frame of 16 to 4096 px each side, a
/// frame rate in (0, 100] ([`AnimationOptions::validate`]), frames, and not more of
/// them than the limit.
fn check_animation(scene: &Scene, options: &AnimationOptions) -> crate::error::Result<()> {
    options
        .validate()
        .map_err(|e| crate::error::PostError::Options(e.to_string()))?;
    if scene.times.is_empty() || scene.poses.len() != scene.times.len() {
        return Err(crate::error::PostError::Options(
            "scene has no frames".into(),
        ));
    }
    let frames = frame_count(scene, options.fps);
    let max = pickarm_core::limits::MAX_ANIMATION_FRAMES;
    if frames > max {
        return Err(crate::error::PostError::Options(
            pickarm_core::limits::exceeded(
                &format!(
                    "the number of animation frames ({:e} s at {} fps)",
                    scene.times.last().unwrap_or(&0.0) - scene.times[0],
                    options.fps
                ),
                frames,
                max,
            ),
        ));
    }
    Ok(())
}

/// The scene's distinct body colours and each body's slot among them: bodies of one
/// colour share their shades in the palette, which has room for a limited number.
fn color_slots(scene: &Scene) -> crate::error::Result<(Vec<[f32; 3]>, Vec<usize>)> {
    let mut colors: Vec<[f32; 3]> = Vec::new();
    let slots: Vec<usize> = scene
        .bodies
        .iter()
        .map(|b| match colors.iter().position(|c| *c == b.color) {
            Some(k) => k,
            None => {
                colors.push(b.color);
                colors.len() - 1
            }
        })
        .collect();
    if colors.len() > (256 - FIRST_BODY) / SHADES {
        return Err(crate::error::PostError::Options(format!(
            "at most {} body colours",
            (256 - FIRST_BODY) / SHADES
        )));
    }
    Ok((colors, slots))
}

/// The centre and radius (at least 0.2 m) that frame the whole motion: the bounds of
/// every joint centre, trace point and body origin, down to the floor.
fn motion_bounds(scene: &Scene) -> (Vector3<f64>, f64) {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in scene
        .joints
        .iter()
        .flatten()
        .chain(&scene.trace)
        .chain(scene.poses.iter().flatten().map(|p| &p.translation))
    {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    lo.z = lo.z.min(scene.floor);
    let center = (lo + hi) / 2.0;
    let radius = ((hi - lo).norm() / 2.0).max(0.2);
    (center, radius)
}

/// Floor grid, 100 mm pitch, `grid_half` lines each side of `center`.
fn draw_floor_grid(
    canvas: &mut Canvas,
    camera: &Camera,
    center: Vector3<f64>,
    grid_half: i64,
    floor: f64,
) {
    for i in -grid_half..=grid_half {
        let (gx, gy) = (center.x + i as f64 * 0.1, center.y + i as f64 * 0.1);
        let span = grid_half as f64 * 0.1;
        for (a, b) in [
            (
                Vector3::new(gx, center.y - span, floor),
                Vector3::new(gx, center.y + span, floor),
            ),
            (
                Vector3::new(center.x - span, gy, floor),
                Vector3::new(center.x + span, gy, floor),
            ),
        ] {
            if let (Some(pa), Some(pb)) = (camera.project(&a), camera.project(&b)) {
                canvas.line((pa.0, pa.1), (pb.0, pb.1), GRID);
            }
        }
    }
}

/// The bodies at their poses of one frame: front-facing triangles, Lambert-shaded in
/// their colour slot's shades.
fn draw_bodies(
    canvas: &mut Canvas,
    camera: &Camera,
    meshes: &[Mesh],
    poses: &[pickarm_core::spatial::Pose],
    slots: &[usize],
    light: &Vector3<f64>,
) {
    for (bi, mesh) in meshes.iter().enumerate() {
        let pose = &poses[bi];
        for tri in mesh.indices.chunks(3) {
            let v = |i: u32| {
                let p = mesh.positions[i as usize];
                pose.transform_point(&Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64))
            };
            let (a, b, c) = (v(tri[0]), v(tri[1]), v(tri[2]));
            let n = (b - a).cross(&(c - a));
            let nn = n.norm();
            if nn <= 0.0 || n.dot(&(a - camera.eye)) >= 0.0 {
                continue; // degenerate or facing away
            }
            let lambert = (n / nn).dot(light).max(0.0);
            let shade = ((0.25 + 0.75 * lambert) * (SHADES - 1) as f64).round() as usize;
            let (Some(pa), Some(pb), Some(pc)) =
                (camera.project(&a), camera.project(&b), camera.project(&c))
            else {
                continue;
            };
            canvas.triangle(
                [pa, pb, pc],
                (FIRST_BODY + slots[bi] * SHADES + shade.min(SHADES - 1)) as u8,
            );
        }
    }
}

/// The marker trace up to frame `k`, fading with age, and the joint centres on top.
fn draw_trace_and_joints(canvas: &mut Canvas, camera: &Camera, scene: &Scene, k: usize) {
    for s in 1..=k.min(scene.trace.len().saturating_sub(1)) {
        let age = (k - s) as f64 / (k.max(1)) as f64;
        let level = ((age * TRACE_LEVELS as f64) as usize).min(TRACE_LEVELS - 1);
        if let (Some(a), Some(b)) = (
            camera.project(&scene.trace[s - 1]),
            camera.project(&scene.trace[s]),
        ) {
            canvas.line((a.0, a.1), (b.0, b.1), TRACE0 + level as u8);
        }
    }
    if let Some(joints) = scene.joints.get(k) {
        for j in joints {
            if let Some(p) = camera.project(j) {
                canvas.disc(p.0, p.1, 3.5, JOINT);
            }
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::scene::Body;
    use pickarm_core::kinematics::{KinematicsData, compute_forward_kinematics, get_frame};
    use pickarm_core::model::builtin_model;
    use pickarm_core::shape::Shape;
    use pickarm_core::spatial::Pose;

    /// The eggplant arm driven through a simple motion, as a scene (one body per link,
    /// shapes in body frames taken at q = 0).
    pub(crate) fn eggplant_scene(seconds: f64, steps: usize) -> Scene {
        let model = builtin_model("eggplant").unwrap();
        let mut data = KinematicsData::new(&model);
        compute_forward_kinematics(&model, &mut data, &[0.0; 4]);
        let zero: Vec<Pose> = (0..=4).map(|i| *get_frame(&data, i)).collect();
        let colors = [
            [0.55, 0.55, 0.6],
            [0.85, 0.45, 0.2],
            [0.2, 0.5, 0.8],
            [0.3, 0.7, 0.35],
            [0.8, 0.7, 0.2],
        ];
        let mut bodies = vec![Body {
            name: "pedestal".into(),
            shapes: vec![Shape::Cylinder {
                from: Vector3::zeros(),
                to: Vector3::new(0.0, 0.0, 0.34),
                radius: 0.06,
                inner_radius: 0.0,
            }],
            color: colors[0],
            moving: false,
        }];
        for i in 1..=4 {
            // Link i spans frame i-1 origin -> frame i origin; body frame = frame i.
            let inv = zero[i].inverse();
            let from = inv.transform_point(&zero[i - 1].translation);
            let to = Vector3::zeros();
            bodies.push(Body {
                name: model.joints()[i - 1].name().into(),
                shapes: vec![Shape::Cylinder {
                    from,
                    to,
                    radius: 0.03,
                    inner_radius: 0.0,
                }],
                color: colors[i],
                moving: true,
            });
        }
        let times: Vec<f64> = (0..=steps)
            .map(|k| seconds * k as f64 / steps as f64)
            .collect();
        let mut poses = Vec::new();
        let mut joints = Vec::new();
        let mut trace = Vec::new();
        for &t in &times {
            let q = [0.5 * t, -0.3 * t, 0.6 * t, 0.2 * t];
            compute_forward_kinematics(&model, &mut data, &q);
            let mut frame = vec![Pose::IDENTITY];
            frame.extend((1..=4).map(|i| *get_frame(&data, i)));
            poses.push(frame);
            joints.push((0..4).map(|i| get_frame(&data, i).translation).collect());
            trace.push(get_frame(&data, 4).translation);
        }
        Scene {
            title: "eggplant".into(),
            bodies,
            times,
            poses,
            joints,
            trace,
            floor: 0.0,
        }
    }

    #[test]
    fn gif_has_the_expected_frames_and_size() {
        let scene = eggplant_scene(2.0, 200);
        let options = AnimationOptions {
            width: 320,
            height: 240,
            ..AnimationOptions::default()
        };
        let mut bytes = Vec::new();
        render_gif(&scene, &options, &mut bytes).unwrap();
        let mut decoder = gif::DecodeOptions::new();
        decoder.set_color_output(gif::ColorOutput::Indexed);
        let mut d = decoder.read_info(bytes.as_slice()).unwrap();
        assert_eq!((d.width(), d.height()), (320, 240));
        let mut frames = 0;
        let mut body_pixels = 0;
        while let Some(f) = d.read_next_frame().unwrap() {
            assert_eq!(f.delay, 4); // 25 fps
            body_pixels += f
                .buffer
                .iter()
                .filter(|&&p| p as usize >= FIRST_BODY)
                .count();
            frames += 1;
        }
        // 2 s at 25 fps: frames at 0, 0.04, ..., 2.00 s.
        assert_eq!(frames, 51);
        assert_eq!(frame_count(&scene, 25.0), 51);
        assert!(
            body_pixels > 51 * 500,
            "the arm is drawn ({body_pixels} px)"
        );
        if let Ok(path) = std::env::var("PICKARM_KEEP_GIF") {
            std::fs::write(path, &bytes).unwrap();
        }
    }
}
