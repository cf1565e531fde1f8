//! The perspective camera of the animation, looking at the motion from the options'
//! azimuth and elevation.
use nalgebra::Vector3;

use super::options::AnimationOptions;

pub(super) struct Camera {
    pub(super) eye: Vector3<f64>,
    right: Vector3<f64>,
    up: Vector3<f64>,
    forward: Vector3<f64>,
    focal: f64,
    cx: f64,
    cy: f64,
}

impl Camera {
    pub(super) fn looking_at(target: Vector3<f64>, distance: f64, o: &AnimationOptions) -> Self {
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
    pub(super) fn project(&self, p: &Vector3<f64>) -> Option<(f64, f64, f64)> {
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
