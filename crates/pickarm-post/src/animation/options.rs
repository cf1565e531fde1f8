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

/// Why [`AnimationOptions`] cannot make an animation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum AnimationOptionError {
    /// A side outside [`MIN_FRAME_PIXELS`](pickarm_core::limits::MIN_FRAME_PIXELS) to
    /// [`MAX_FRAME_PIXELS`](pickarm_core::limits::MAX_FRAME_PIXELS).
    #[error(
        "frame size must be {} to {} px each side",
        pickarm_core::limits::MIN_FRAME_PIXELS,
        pickarm_core::limits::MAX_FRAME_PIXELS
    )]
    FrameSize,
    /// A frame rate outside (0, [`MAX_FPS`](pickarm_core::limits::MAX_FPS)].
    #[error("frames per second must be in (0, {}]", pickarm_core::limits::MAX_FPS)]
    FrameRate,
}

impl AnimationOptions {
    /// The frame size (each side 16 to 4096 px) and the frame rate (above 0, at most
    /// 100 fps), against [`pickarm_core::limits`].
    pub fn validate(&self) -> Result<(), AnimationOptionError> {
        if !pickarm_core::values::frame_size_ok(self.width, self.height) {
            return Err(AnimationOptionError::FrameSize);
        }
        if !(self.fps > 0.0 && self.fps <= pickarm_core::limits::MAX_FPS) {
            return Err(AnimationOptionError::FrameRate);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_size_and_rate_at_their_bounds() {
        let ok = |width, height, fps| {
            AnimationOptions {
                width,
                height,
                fps,
                ..AnimationOptions::default()
            }
            .validate()
        };
        assert_eq!(ok(16, 16, 100.0), Ok(()));
        assert_eq!(ok(4096, 4096, 1e-3), Ok(()));
        assert_eq!(ok(15, 480, 25.0), Err(AnimationOptionError::FrameSize));
        assert_eq!(ok(640, 4097, 25.0), Err(AnimationOptionError::FrameSize));
        assert_eq!(ok(640, 480, 0.0), Err(AnimationOptionError::FrameRate));
        assert_eq!(ok(640, 480, 100.5), Err(AnimationOptionError::FrameRate));
        assert_eq!(ok(640, 480, f64::NAN), Err(AnimationOptionError::FrameRate));
        assert_eq!(
            AnimationOptionError::FrameSize.to_string(),
            "frame size must be 16 to 4096 px each side"
        );
        assert_eq!(
            AnimationOptionError::FrameRate.to_string(),
            "frames per second must be in (0, 100]"
        );
    }
}
