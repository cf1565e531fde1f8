//! Subcommands. Each module parses its arguments, calls the library and prints.
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod animate;
mod common;
mod convert;
mod crosscheck;
mod demo;
mod expr;
mod fk;
mod ik;
mod info;
mod model;
mod optimize;
mod pick;
mod plot;
mod report;
mod simulate;
mod traj;
mod verify;
mod workspace;

/// pickarm: kinematic design and virtual prototyping of fruit- and vegetable-picking arms.
#[derive(Parser, Debug)]
#[command(name = "pickarm", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run the built-in eggplant study end to end into ./pickarm-out (report.html, figures, GIF, GLB).
    Demo(demo::DemoArgs),
    /// Print a model: D-H table, limits, DOF, reach.
    Info(info::InfoArgs),
    /// Print a built-in model (eggplant, puma560, ur5) as a model file, to start your own from.
    Model(model::ModelArgs),
    /// Convert a model (built-in, TOML or URDF) to URDF or to a D-H model file, checking its FK.
    Convert(convert::ConvertArgs),
    /// Forward kinematics: gripper pose (and every joint frame) at given joint values.
    Fk(fk::FkArgs),
    /// Inverse kinematics: joint values that put the gripper at a target.
    Ik(ik::IkArgs),
    /// Reachable workspace: section area, volume, dexterity map, coverage of a required zone.
    Workspace(workspace::WorkspaceArgs),
    /// Link-length design optimization against a required zone (default: the built-in eggplant study).
    Optimize(optimize::OptimizeArgs),
    /// Evaluate and lint an ADAMS function expression (value, first and second time derivative).
    Expr(expr::ExprArgs),
    /// Model verify of the mechanism (ADAMS style): Gruebler count, true DOF, redundant equations.
    Verify(verify::VerifyArgs),
    /// Kinematic simulation of the mechanism: results.csv, joint-limit and floor violations, torques.
    Simulate(simulate::SimulateArgs),
    /// Picking task from a scenario file: which fruit the arm picks, in what order, how fast (cycle time and its breakdown).
    Pick(pick::PickArgs),
    /// Time-optimal, jerk-limited joint trajectory through waypoints (Ruckig); --out simulates it.
    Traj(traj::TrajArgs),
    /// Compare the multibody mechanism with D-H forward kinematics at every step.
    Crosscheck(crosscheck::CrosscheckArgs),
    /// Simulation figures (SVG and PNG) from a run or a saved results.csv.
    Plot(plot::PlotArgs),
    /// Animated GIF and glTF (.glb) of the mechanism moving through the simulation.
    Animate(animate::AnimateArgs),
    /// The full study of a model as report.html (self-contained) and report.md.
    Report(report::ReportArgs),
}

/// Parses the command line, runs the subcommand and maps errors to exit code 2.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Demo(a) => demo::run(a),
        Command::Info(a) => info::run(a),
        Command::Model(a) => model::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Fk(a) => fk::run(a),
        Command::Ik(a) => ik::run(a),
        Command::Expr(a) => expr::run(a),
        Command::Verify(a) => verify::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Traj(a) => traj::run(a),
        Command::Pick(a) => pick::run(a),
        Command::Crosscheck(a) => crosscheck::run(a),
        Command::Workspace(a) => workspace::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Animate(a) => animate::run(a),
        Command::Report(a) => report::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
