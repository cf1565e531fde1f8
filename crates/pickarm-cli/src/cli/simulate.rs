//! `pickarm simulate`: kinematic simulation, results table and violation report.
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{
    FloorSubject, Freedom, LoadedMechanism, SimulationResults, SimulationSummary, Violation,
    simulate_loaded,
};
use serde::Serialize;

use super::common::{ModelArg, TimeGridArg, trim_num};
use crate::post::csv::{results_csv, units};
use crate::post::write_atomic;

/// Arguments of `pickarm simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    model: ModelArg,
    #[command(flatten)]
    grid: TimeGridArg,
    /// Output directory for `results.csv` (created if missing).
    #[arg(long, default_value = "pickarm-out")]
    out: PathBuf,
    /// Print a JSON summary instead of text (SI units).
    #[arg(long)]
    json: bool,
}

/// `simulate --json`: the library's summary and the path of the results table.
#[derive(Serialize)]
struct SimulateOutput {
    #[serde(flatten)]
    summary: SimulationSummary,
    csv: String,
}

/// Runs `pickarm simulate`.
pub fn run(args: &SimulateArgs) -> Result<ExitCode> {
    let loaded = LoadedMechanism::load(&args.model.model, &args.model.urdf_options()?)?;
    let warnings = loaded.warnings.clone();
    let run = simulate_loaded(loaded, args.grid.options())?;
    if let Some(n) = &run.drive_note {
        eprintln!("note: {n}");
    }
    let res = &run.results;
    let csv = write_results(&args.out, res)?;
    if args.json {
        let out = SimulateOutput {
            summary: run.summary,
            csv: csv.display().to_string(),
        };
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print!("{}", describe(res, &csv, &warnings));
    }
    Ok(ExitCode::SUCCESS)
}

/// Writes `dir/results.csv` through a temporary file in the same directory and a
/// rename, so a reader never sees a partial file. Creates `dir` if missing.
pub(crate) fn write_results(dir: &Path, res: &SimulationResults) -> Result<PathBuf> {
    let path = dir.join("results.csv");
    write_atomic(&path, results_csv(res).as_bytes())?;
    Ok(path)
}

/// The text report: warnings (the loader's `load_warnings`, then the run's),
/// violations, then the marker readings at the start and end, in the model's units.
pub fn describe(res: &SimulationResults, csv: &Path, load_warnings: &[String]) -> String {
    let mut s = String::new();
    let end = res.times.last().copied().unwrap_or(0.0);
    let _ = writeln!(
        s,
        "model: {}, 0 to {} s in {} steps",
        res.name,
        trim_num(end),
        res.steps()
    );
    let _ = writeln!(s, "results: {} ({} rows)", csv.display(), res.times.len());
    for w in load_warnings.iter().chain(&res.warnings) {
        let _ = writeln!(s, "warning: {w}");
    }
    write_limit_violations(&mut s, res);
    write_speed_violations(&mut s, res);
    write_floor_violations(&mut s, res);
    write_readings(&mut s, res);
    write_peak_drivers(&mut s, res);
    s
}

/// The joint-limit verdict and every crossing, in the model's units.
fn write_limit_violations(s: &mut String, res: &SimulationResults) {
    let d = res.display;
    let limits: Vec<&Violation> = res
        .violations
        .iter()
        .filter(|v| matches!(v, Violation::JointLimit { .. }))
        .collect();
    let _ = writeln!(s);
    if limits.is_empty() {
        let _ = writeln!(s, "joint limits: respected");
    } else {
        let _ = writeln!(s, "joint-limit violations:");
    }
    for v in limits {
        if let Violation::JointLimit {
            joint,
            time,
            limit,
            extreme,
            extreme_time,
        } = v
        {
            let series = res.joint(joint);
            let (sc, u) = series
                .and_then(|j| j.freedom)
                .map_or((1.0, ""), |f| units(d, f));
            let _ = writeln!(
                s,
                "  {joint}: passes its limit {} {u} at t = {time:.6} s; extreme {} {u} at t = {:.4} s",
                trim_num(limit * sc),
                trim_num(extreme * sc),
                extreme_time
            );
        }
    }
}

/// Every speed-limit crossing (nothing when there is none).
fn write_speed_violations(s: &mut String, res: &SimulationResults) {
    let d = res.display;
    let speeds: Vec<&Violation> = res
        .violations
        .iter()
        .filter(|v| matches!(v, Violation::Speed { .. }))
        .collect();
    if !speeds.is_empty() {
        let _ = writeln!(s, "speed-limit violations:");
    }
    for v in speeds {
        if let Violation::Speed {
            joint,
            time,
            limit,
            peak,
            peak_time,
        } = v
        {
            let (sc, u) = res
                .joint(joint)
                .and_then(|j| j.freedom)
                .map_or((1.0, ""), |f| units(d, f));
            let _ = writeln!(
                s,
                "  {joint}: faster than its max_velocity {} {u}/s from t = {time:.6} s; peak {} {u}/s at t = {:.4} s",
                trim_num(limit * sc),
                trim_num(peak * sc),
                peak_time
            );
        }
    }
}

/// The floor-clearance verdict (when the model has a floor) and every crossing.
fn write_floor_violations(s: &mut String, res: &SimulationResults) {
    let d = res.display;
    let (ls, lsym) = (d.length.from_si(), d.length.symbol());
    let floors: Vec<&Violation> = res
        .violations
        .iter()
        .filter(|v| matches!(v, Violation::Floor { .. }))
        .collect();
    match res.floor {
        None => {}
        Some(_) if floors.is_empty() => {
            let _ = writeln!(s, "floor clearance: kept");
        }
        Some(z) => {
            let _ = writeln!(
                s,
                "floor-clearance violations (floor z = {} {lsym}):",
                trim_num(z * ls)
            );
        }
    }
    for v in floors {
        if let Violation::Floor {
            subject,
            name,
            part,
            time,
            depth,
            deepest_time,
        } = v
        {
            let what = match subject {
                FloorSubject::Part => format!("part {name}"),
                FloorSubject::Marker => format!("marker {name} (on {part})"),
            };
            let _ = writeln!(
                s,
                "  {what}: below the floor from t = {time:.6} s, deepest {:.3} {lsym} at t = {:.4} s",
                depth * ls,
                deepest_time
            );
        }
    }
}

/// Each output marker's position and velocity at the start and the end.
fn write_readings(s: &mut String, res: &SimulationResults) {
    let d = res.display;
    let (ls, lsym) = (d.length.from_si(), d.length.symbol());
    let _ = writeln!(s);
    for (label, k) in [("start", 0), ("end", res.steps())] {
        for m in &res.markers {
            // `+ 0.0` turns -0 into 0 for printing.
            let (p, v) = (
                m.position[k] * ls + nalgebra::Vector3::repeat(0.0),
                m.velocity[k] * ls + nalgebra::Vector3::repeat(0.0),
            );
            let _ = writeln!(
                s,
                "{m} at t = {} s ({label}): position [{:.3}, {:.3}, {:.3}] {lsym}, velocity [{:.3}, {:.3}, {:.3}] {lsym}/s",
                trim_num(res.times[k]),
                p.x,
                p.y,
                p.z,
                v.x,
                v.y,
                v.z,
                m = m.name
            );
        }
    }
}

/// The peak torque (or force) of each driven joint.
fn write_peak_drivers(s: &mut String, res: &SimulationResults) {
    for j in res.joints.iter().filter(|j| j.driven) {
        let (k, tq) = j.torque.iter().enumerate().fold((0, 0.0f64), |b, (k, t)| {
            if t.abs() > b.1.abs() { (k, *t) } else { b }
        });
        let unit = if j.freedom == Some(Freedom::Translational) {
            "N"
        } else {
            "N*m"
        };
        let _ = writeln!(
            s,
            "peak driver {}: {} {tq:.4} {unit} at t = {} s",
            if unit == "N" { "force" } else { "torque" },
            j.name,
            trim_num(res.times[k])
        );
    }
}
