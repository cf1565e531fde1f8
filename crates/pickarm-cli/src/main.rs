//! The `pickarm` command line: argument parsing and printing only; every computation
//! is a call into `pickarm-core`.
mod cli;
/// The post-processing library, under the name the commands use.
pub(crate) use pickarm_post as post;

fn main() -> std::process::ExitCode {
    cli::main()
}
