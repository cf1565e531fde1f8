//! `pickarm model`: print a built-in model as a model file.
use std::process::ExitCode;

use anyhow::{Result, anyhow};
use pickarm_core::model::builtin_source_named;

/// Arguments of `pickarm model`.
#[derive(clap::Args, Debug)]
pub struct ModelArgs {
    /// Built-in model name.
    #[arg(default_value = "eggplant")]
    name: String,
}

/// Runs `pickarm model`.
pub fn run(args: &ModelArgs) -> Result<ExitCode> {
    let text = builtin_source_named(&args.name).map_err(|e| anyhow!(e))?;
    print!("{text}");
    Ok(ExitCode::SUCCESS)
}
