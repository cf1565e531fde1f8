//! What an animation is rendered with: frame size and rate, camera, time stamp.
/// Options of [`render_gif`](super::render_gif).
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
