//! In-process animated GIF of a [`Scene`]: a small software rasteriser (perspective
//! camera, z-buffer, flat Lambert shading) drawing the bodies as solid meshes over a
//! floor grid, with joint centres marked, a fading trace of the marker path and a time
//! stamp. Pixels are palette indices from the start (every colour drawn is one of the
//! palette's shade ramps), so no colour quantisation is needed.
use std::io::Write;

use nalgebra::Vector3;

use super::scene::{Mesh, Scene, body_mesh};

/// Options of [`render_gif`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnimationOptions {
    /// Frame width (px).
    pub width: u16,
    /// Frame height (px).
    pub height: u16,
    /// Frames per second (the GIF delay is rounded to whole centiseconds).
    pub fps: f64,
    /// Camera azimuth about the world z axis (rad), 0 looking along +y.
    pub azimuth: f64,
    /// Camera elevation above the horizontal (rad).
    pub elevation: f64,
    /// Vertical field of view (rad).
    pub fov: f64,
    /// Seconds of the run per second of the scene's times, for the time stamp (a time
    /// lapse stamps its frames with the run's time).
    pub time_scale: f64,
}

impl Default for AnimationOptions {
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            fps: 25.0,
            azimuth: -0.9,
            elevation: 0.45,
            fov: 0.8,
            time_scale: 1.0,
        }
    }
}

const SHADES: usize = 24;
const BACKGROUND: u8 = 0;
const GRID: u8 = 1;
const INK: u8 = 2;
const JOINT: u8 = 3;
const TRACE0: u8 = 4; // 8 fading levels: TRACE0 (newest) .. TRACE0 + 7
const TRACE_LEVELS: usize = 8;
const FIRST_BODY: usize = 16;

fn palette(bodies: &[[f32; 3]]) -> Vec<u8> {
    let bg = [250u8, 250, 246];
    let mut p = vec![0u8; 256 * 3];
    let mut set = |i: usize, c: [u8; 3]| p[3 * i..3 * i + 3].copy_from_slice(&c);
    set(BACKGROUND as usize, bg);
    set(GRID as usize, [205, 205, 200]);
    set(INK as usize, [20, 20, 20]);
    set(JOINT as usize, [30, 30, 30]);
    let trace = [200.0f32, 30.0, 30.0];
    for k in 0..TRACE_LEVELS {
        let f = k as f32 / TRACE_LEVELS as f32 * 0.85;
        let c = [0, 1, 2].map(|i| (trace[i] * (1.0 - f) + bg[i] as f32 * f) as u8);
        set(TRACE0 as usize + k, c);
    }
    for (b, color) in bodies.iter().enumerate() {
        for s in 0..SHADES {
            let light = 0.3 + 0.7 * s as f32 / (SHADES - 1) as f32;
            let c = color.map(|x| (x * light * 255.0).clamp(0.0, 255.0) as u8);
            set(FIRST_BODY + b * SHADES + s, c);
        }
    }
    p
}

struct Camera {
    eye: Vector3<f64>,
    right: Vector3<f64>,
    up: Vector3<f64>,
    forward: Vector3<f64>,
    focal: f64,
    cx: f64,
    cy: f64,
}

impl Camera {
    fn looking_at(target: Vector3<f64>, distance: f64, o: &AnimationOptions) -> Self {
        let dir = Vector3::new(
            o.elevation.cos() * o.azimuth.sin(),
            -o.elevation.cos() * o.azimuth.cos(),
            o.elevation.sin(),
        );
        let eye = target + dir * distance;
        let forward = (target - eye).normalize();
        let right = forward.cross(&Vector3::z()).normalize();
        let up = right.cross(&forward);
        let focal = (o.height as f64 / 2.0) / (o.fov / 2.0).tan();
        Self {
            eye,
            right,
            up,
            forward,
            focal,
            cx: o.width as f64 / 2.0,
            cy: o.height as f64 / 2.0,
        }
    }

    /// Screen x, y (px) and depth (m) of a world point; None behind the camera.
    fn project(&self, p: &Vector3<f64>) -> Option<(f64, f64, f64)> {
        let d = p - self.eye;
        let z = d.dot(&self.forward);
        if z <= 1e-3 {
            return None;
        }
        Some((
            self.cx + self.focal * d.dot(&self.right) / z,
            self.cy - self.focal * d.dot(&self.up) / z,
            z,
        ))
    }
}

struct Canvas {
    w: usize,
    h: usize,
    pixels: Vec<u8>,
    depth: Vec<f32>,
}

impl Canvas {
    fn clear(&mut self) {
        self.pixels.fill(BACKGROUND);
        self.depth.fill(f32::INFINITY);
    }

    fn put(&mut self, x: i64, y: i64, c: u8) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            self.pixels[y as usize * self.w + x as usize] = c;
        }
    }

    fn line(&mut self, a: (f64, f64), b: (f64, f64), c: u8) {
        let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().max(1.0) as usize;
        if steps > 4 * (self.w + self.h) {
            return;
        }
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            self.put(
                (a.0 + (b.0 - a.0) * t).round() as i64,
                (a.1 + (b.1 - a.1) * t).round() as i64,
                c,
            );
        }
    }

    fn disc(&mut self, x: f64, y: f64, r: f64, c: u8) {
        let ri = r.ceil() as i64;
        for dy in -ri..=ri {
            for dx in -ri..=ri {
                if (dx * dx + dy * dy) as f64 <= r * r {
                    self.put(x.round() as i64 + dx, y.round() as i64 + dy, c);
                }
            }
        }
    }

    /// Fills a triangle with depth test; depth interpolated as 1/z (perspective-correct).
    fn triangle(&mut self, p: [(f64, f64, f64); 3], c: u8) {
        let min_x = p
            .iter()
            .map(|v| v.0)
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let max_x = p
            .iter()
            .map(|v| v.0)
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .min(self.w as f64 - 1.0);
        let min_y = p
            .iter()
            .map(|v| v.1)
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let max_y = p
            .iter()
            .map(|v| v.1)
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .min(self.h as f64 - 1.0);
        if max_x < 0.0 || max_y < 0.0 {
            return;
        }
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        if area.abs() < 1e-12 {
            return;
        }
        let inv = [1.0 / p[0].2, 1.0 / p[1].2, 1.0 / p[2].2];
        for y in min_y..=max_y as usize {
            for x in min_x..=max_x as usize {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let e = |a: usize, b: usize| {
                    (p[b].0 - p[a].0) * (py - p[a].1) - (px - p[a].0) * (p[b].1 - p[a].1)
                };
                let (w0, w1, w2) = (e(1, 2) / area, e(2, 0) / area, e(0, 1) / area);
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let z = (1.0 / (w0 * inv[0] + w1 * inv[1] + w2 * inv[2])) as f32;
                let i = y * self.w + x;
                if z < self.depth[i] {
                    self.depth[i] = z;
                    self.pixels[i] = c;
                }
            }
        }
    }
}

/// A 5 x 7 bitmap font for the time stamp ("t = 1.24 s").
fn glyph(ch: char) -> [u8; 7] {
    match ch {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        't' => [0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06],
        's' => [0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E],
        _ => [0; 7],
    }
}

fn text(canvas: &mut Canvas, s: &str, x0: i64, y0: i64, scale: i64) {
    for (k, ch) in s.chars().enumerate() {
        let g = glyph(ch);
        for (row, bits) in g.iter().enumerate() {
            for col in 0..5 {
                if bits & (0x10 >> col) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            canvas.put(
                                x0 + (k as i64 * 6 + col) * scale + dx,
                                y0 + row as i64 * scale + dy,
                                INK,
                            );
                        }
                    }
                }
            }
        }
    }
}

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
    if !(options.width >= 16 && options.height >= 16) {
        return Err(crate::error::PostError::Options(
            "frame size must be at least 16 x 16 px".into(),
        ));
    }
    if !(options.fps > 0.0 && options.fps <= 100.0) {
        return Err(crate::error::PostError::Options(
            "frames per second must be in (0, 100]".into(),
        ));
    }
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
    let meshes: Vec<Mesh> = scene.bodies.iter().map(|b| body_mesh(b, 20)).collect();
    // Bodies of one colour share their shades in the palette.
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

    // Frame the whole motion: bounds of every joint centre and trace point, and the base.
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
        // Floor grid, 100 mm pitch, centred under the mechanism.
        for i in -grid_half..=grid_half {
            let (gx, gy) = (center.x + i as f64 * 0.1, center.y + i as f64 * 0.1);
            let span = grid_half as f64 * 0.1;
            for (a, b) in [
                (
                    Vector3::new(gx, center.y - span, scene.floor),
                    Vector3::new(gx, center.y + span, scene.floor),
                ),
                (
                    Vector3::new(center.x - span, gy, scene.floor),
                    Vector3::new(center.x + span, gy, scene.floor),
                ),
            ] {
                if let (Some(pa), Some(pb)) = (camera.project(&a), camera.project(&b)) {
                    canvas.line((pa.0, pa.1), (pb.0, pb.1), GRID);
                }
            }
        }
        // Bodies.
        for (bi, mesh) in meshes.iter().enumerate() {
            let pose = &scene.poses[k][bi];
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
                let lambert = (n / nn).dot(&light).max(0.0);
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
        // Fading marker trace up to now, then joints and the time stamp on top.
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::scene::{Body, Shape};
    use pickarm_core::kinematics::{KinematicsData, compute_forward_kinematics, get_frame};
    use pickarm_core::model::builtin_model;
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
