//! `pickarm animate`: animated GIF and glTF of a simulation run.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Result, bail};

use super::common::ModelArg;
use crate::post::animation::{AnimationOptionError, AnimationOptions};
use crate::post::study::{simulate_model, write_animation};
use pickarm_core::limits::{MAX_FPS, MAX_FRAME_PIXELS, MIN_FRAME_PIXELS};

/// Arguments of `pickarm animate`.
#[derive(clap::Args, Debug)]
pub struct AnimateArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Output folder (created if missing; other files in it are kept).
    #[arg(long, short, default_value = "pickarm-out")]
    out: PathBuf,
    /// Frame width in pixels (16 to 4096).
    #[arg(long, default_value_t = 640, allow_negative_numbers = true, value_parser = super::common::pixels)]
    width: u16,
    /// Frame height in pixels (16 to 4096).
    #[arg(long, default_value_t = 480, allow_negative_numbers = true, value_parser = super::common::pixels)]
    height: u16,
    /// Frames per second (at most 100).
    #[arg(long, default_value_t = 25.0, allow_negative_numbers = true, value_parser = super::common::positive_number)]
    fps: f64,
}

/// Runs `pickarm animate`.
pub fn run(args: &AnimateArgs) -> Result<ExitCode> {
    let options = AnimationOptions {
        width: args.width,
        height: args.height,
        fps: args.fps,
        ..AnimationOptions::default()
    };
    match options.validate() {
        Err(AnimationOptionError::FrameSize) => {
            bail!("--width and --height must be {MIN_FRAME_PIXELS} to {MAX_FRAME_PIXELS} pixels")
        }
        Err(AnimationOptionError::FrameRate) => bail!("--fps must be in (0, {MAX_FPS}]"),
        Ok(()) => {}
    }
    let (mech, results) = simulate_model(&args.model.model, &args.model.urdf_options()?)?;
    for p in write_animation(&args.out, &mech, &results, &options)? {
        println!("wrote {}", p.display());
    }
    Ok(ExitCode::SUCCESS)
}
