//! `pickarm pick`: will this arm pick the fruit in this scenario, and how fast?
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::pick::{PickReport, PickTask, load_pick_task_named, plan_picks};

use super::common::positive_seconds;
use crate::post::PostError;
use crate::post::study_picking::write_pick_outputs;

/// Arguments of `pickarm pick`.
#[derive(clap::Args, Debug)]
pub struct PickArgs {
    /// The scenario file (TOML): arm, fruit, approach, times, bin, home, obstacles,
    /// order, platform stops (see the README); or `eggplant-row`, the built-in example.
    scenario: String,
    /// Write picks.csv, summary.json, trajectory.csv and the figures into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Sample step of trajectory.csv (s).
    #[arg(long, default_value_t = 0.02, allow_negative_numbers = true, value_parser = positive_seconds, value_name = "S")]
    dt: f64,
    /// Print the report as JSON (SI units) instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm pick`.
pub fn run(args: &PickArgs) -> Result<ExitCode> {
    let task = load_pick_task_named(&args.scenario)?;
    // The arm's load warnings are the report's first warnings (printed with it).
    let plan = plan_picks(&task)?;
    let written = match &args.out {
        Some(dir) => {
            write_pick_outputs(dir, &task, &plan, args.dt)
                .map_err(|e| match e {
                    // The step is the flag at fault; a file error names its file.
                    PostError::Options(_) => {
                        anyhow::Error::new(e).context(format!("--dt {}", args.dt))
                    }
                    e => anyhow::Error::new(e).context(format!("--out {}", dir.display())),
                })?
                .files
        }
        None => Vec::new(),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&plan.report)?);
    } else {
        print!("{}", describe_picking(&task, &plan.report));
        for p in &written {
            println!("wrote {}", p.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The text answer: harvest, time, throughput, the order comparison, the breakdown and
/// the unpicked fruit with their reasons.
pub fn describe_picking(task: &PickTask, r: &PickReport) -> String {
    let mut s = String::new();
    let stops = task.scenario.platform_stops.len().max(1);
    let _ = writeln!(
        s,
        "scenario `{}`: arm `{}` ({} joints), {} fruit, {} platform stop{}",
        r.scenario,
        r.model,
        task.model.dof(),
        r.fruits,
        stops,
        if stops == 1 { "" } else { "s" }
    );
    let _ = writeln!(
        s,
        "picked {} of {} ({:.1} %) in {:.1} s",
        r.picked,
        r.fruits,
        100.0 * r.harvest_rate,
        r.total_time
    );
    if let Some(c) = r.mean_cycle_time {
        let _ = writeln!(
            s,
            "cycle time {:.2} s per fruit, {:.0} fruit per hour",
            c, r.fruit_per_hour
        );
    }
    let o = &r.order_times;
    let _ = writeln!(
        s,
        "order `{}`: given {:.1} s, nearest {:.1} s, optimized {:.1} s",
        serde_json::to_value(r.order_rule)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default(),
        o.given,
        o.nearest,
        o.optimized
    );
    if r.total_time > 0.0 {
        let _ = writeln!(s, "time breakdown:");
        for (kind, secs) in &r.breakdown {
            let _ = writeln!(
                s,
                "  {:<9} {:>8.2} s  {:>5.1} %",
                kind.name(),
                secs,
                100.0 * secs / r.total_time
            );
        }
    }
    let unpicked: Vec<_> = r.picks.iter().filter(|p| !p.picked).collect();
    if !unpicked.is_empty() {
        let _ = writeln!(s, "not picked ({}):", unpicked.len());
        for p in unpicked {
            let _ = writeln!(
                s,
                "  {}: {} ({})",
                p.id,
                p.reason.as_deref().unwrap_or("?"),
                p.detail.as_deref().unwrap_or("")
            );
        }
    }
    for w in &r.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    s
}
