//! `pickarm expr` (placeholder until the expression language lands).
use std::process::ExitCode;

/// Arguments of `pickarm expr`.
#[derive(clap::Args, Debug)]
pub struct ExprArgs {
    /// The expression.
    pub expression: String,
}

/// Runs `pickarm expr`.
pub fn run(_args: &ExprArgs) -> anyhow::Result<ExitCode> {
    anyhow::bail!("the expression language is not built yet")
}
