//! `pickarm model`: print a built-in model as a model file.
use std::process::ExitCode;

use anyhow::{Result, bail};
use pickarm_core::model::{BUILTIN_NAMES, builtin_source};

/// Arguments of `pickarm model`.
#[derive(clap::Args, Debug)]
pub struct ModelArgs {
    /// Built-in model name.
    #[arg(default_value = "eggplant")]
    name: String,
}

/// Runs `pickarm model`.
pub fn run(args: &ModelArgs) -> Result<ExitCode> {
    match builtin_source(&args.name) {
        Some(text) => {
            print!("{text}");
            Ok(ExitCode::SUCCESS)
        }
        None => bail!(
            "no built-in model `{}` (built-in models: {})",
            args.name,
            BUILTIN_NAMES.join(", ")
        ),
    }
}
