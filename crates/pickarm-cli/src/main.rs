//! The `pickarm` command line: argument parsing and printing only; every computation
//! is a call into `pickarm-core`.
mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
