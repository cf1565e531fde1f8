//! The `pickarm` command line: argument parsing and printing only; every computation
//! is a call into `pickarm-core`.
mod cli;
mod post;

fn main() -> std::process::ExitCode {
    cli::main()
}
