//! `pickarm expr`: evaluate, differentiate and lint an ADAMS function expression.
use std::process::ExitCode;

use anyhow::{Result, anyhow, bail};
use pickarm_core::expr::{DriveFunction, Expr, ExprReport, LintMode, SplineTable, SplineTables};

/// How to lint the expression.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LintAs {
    /// Displacement drive of a revolute joint: the value is an angle (rad).
    #[default]
    Revolute,
    /// Displacement drive of a translational joint: the value is a length.
    Translational,
    /// No lint.
    None,
}

/// Arguments of `pickarm expr`.
///
/// Prints a table of time, value, first and second time derivative (raw values:
/// radians, seconds; derivatives are exact, from symbolic differentiation), then the
/// unit-lint warnings, on standard output. Exit code 0 (warnings allowed), 2 on a parse
/// or domain error (message with a caret on standard error).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Output: a table of time (s), value, d1 and d2 (raw values: radians for \
angles, per second and per second squared; derivatives are exact), then the unit-lint \
warnings, all on standard output (with --json, the warnings are in the JSON). \
Exit code 0 when the expression evaluates (warnings allowed), 2 on a parse or domain \
error, reported on standard error with a caret under the expression."
)]
pub struct ExprArgs {
    /// The expression, e.g. "180d*sin(75d*time - 90d) + 180d" (quote it for the shell).
    #[arg(allow_hyphen_values = true)]
    pub expression: String,
    /// Time grid START:END:STEP in seconds, END included. Default 0:5:0.5 (the paper's
    /// 5 s simulation) when neither --time nor --at is given.
    #[arg(
        long,
        value_name = "T0:T1:STEP",
        conflicts_with = "at",
        allow_hyphen_values = true
    )]
    pub time: Option<String>,
    /// Evaluate at this single time (s) instead of a grid.
    #[arg(long, value_name = "T", allow_negative_numbers = true, value_parser = super::common::finite)]
    pub at: Option<f64>,
    /// Print JSON: {"expression", "samples": [{"time", "value", "d1", "d2"}],
    /// "warnings": [{"message", "start", "end"}]} (byte offsets into the expression).
    #[arg(long)]
    pub json: bool,
    /// Lint the expression as the displacement drive of this kind of joint.
    #[arg(long = "as", value_enum, default_value_t = LintAs::Revolute)]
    pub lint_as: LintAs,
    /// A spline table for CUBSPL/AKISPL, as NAME=X:Y,X:Y,... (y may carry a `d`
    /// suffix for degrees). Repeat for several tables.
    #[arg(
        long = "table",
        value_name = "NAME=X:Y,...",
        allow_hyphen_values = true
    )]
    pub tables: Vec<String>,
    /// Also print the first and second derivative expressions.
    #[arg(long)]
    pub show_derivatives: bool,
}

/// Default grid: the paper's 5 s simulation.
const DEFAULT_GRID: (f64, f64, f64) = (0.0, 5.0, 0.5);

/// The parsed expression and its report (samples and warnings).
struct Evaluated {
    expr: Expr,
    report: ExprReport,
}

fn evaluate(args: &ExprArgs) -> Result<Evaluated> {
    let src = args.expression.as_str();
    let expr = Expr::parse(src).map_err(|e| anyhow!("{}", e.render(src)))?;
    let tables = parse_tables(&args.tables)?;
    let drive = DriveFunction::new(&expr, &tables).map_err(|e| anyhow!("{}", e.render(src)))?;
    let times = match (args.at, &args.time) {
        (Some(t), _) => vec![t],
        (None, Some(grid)) => parse_grid(grid)?,
        (None, None) => grid_times(DEFAULT_GRID.0, DEFAULT_GRID.1, DEFAULT_GRID.2)?,
    };
    let report = ExprReport::evaluate(src, &expr, &drive, &times, lint_mode(args.lint_as))
        .map_err(|e| anyhow!("{}", e.render(src)))?;
    Ok(Evaluated { expr, report })
}

fn lint_mode(lint_as: LintAs) -> LintMode {
    match lint_as {
        LintAs::Revolute => LintMode::Revolute,
        LintAs::Translational => LintMode::Translational,
        LintAs::None => LintMode::None,
    }
}

fn json_report(ev: &Evaluated) -> serde_json::Result<String> {
    serde_json::to_string_pretty(&ev.report)
}

/// Runs `pickarm expr`.
pub fn run(args: &ExprArgs) -> Result<ExitCode> {
    let ev = evaluate(args)?;
    if args.json {
        println!("{}", json_report(&ev)?);
        return Ok(ExitCode::SUCCESS);
    }
    let Evaluated { expr, report } = ev;
    println!("expression: {expr}");
    if args.show_derivatives {
        let d1 = expr.derivative();
        println!("d1:         {d1}");
        println!("d2:         {}", d1.derivative());
    }
    println!("{:>10} {:>20} {:>20} {:>20}", "time", "value", "d1", "d2");
    for s in &report.samples {
        println!(
            "{:>10.4} {:>20.12} {:>20.12} {:>20.12}",
            s.time, s.value, s.d1, s.d2
        );
    }
    for w in expr.lint(lint_mode(args.lint_as)) {
        println!("warning: {}", w.render(&args.expression));
    }
    Ok(ExitCode::SUCCESS)
}

/// Parses `T0:T1:STEP`.
fn parse_grid(text: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [t0, t1, step] = parts.as_slice() else {
        bail!("--time: expected T0:T1:STEP, got `{text}`");
    };
    let num = |s: &str| -> Result<f64> {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| anyhow!("--time: `{s}` is not a finite number"))
    };
    grid_times(num(t0)?, num(t1)?, num(step)?)
}

/// `t0, t0 + step, ...` up to `t1` included ([`pickarm_core::expr::grid_times`]).
fn grid_times(t0: f64, t1: f64, step: f64) -> Result<Vec<f64>> {
    pickarm_core::expr::grid_times(t0, t1, step).map_err(|e| anyhow!("--time: {e}"))
}

/// Parses `--table NAME=X:Y,X:Y,...` arguments.
fn parse_tables(args: &[String]) -> Result<SplineTables> {
    let mut tables = SplineTables::new();
    for arg in args {
        let (name, points) = arg
            .split_once('=')
            .ok_or_else(|| anyhow!("--table: expected NAME=X:Y,X:Y,..., got `{arg}`"))?;
        let name = name.trim();
        SplineTables::check_name(name).map_err(|e| anyhow!("--table: {e}"))?;
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for point in points.split(',') {
            let (x, y) = point
                .split_once(':')
                .ok_or_else(|| anyhow!("--table {name}: expected X:Y, got `{point}`"))?;
            xs.push(table_number(x, name)?);
            ys.push(table_number(y, name)?);
        }
        let table = SplineTable::new(xs, ys).map_err(|e| anyhow!("--table {name}: {e}"))?;
        tables.insert(name, table);
    }
    Ok(tables)
}

fn table_number(text: &str, table: &str) -> Result<f64> {
    let t = text.trim();
    let (body, degrees) = match t.strip_suffix(['d', 'D']) {
        Some(b) => (b, true),
        None => (t, false),
    };
    let v: f64 = body
        .parse()
        .map_err(|_| anyhow!("--table {table}: `{t}` is not a number"))?;
    Ok(if degrees { v.to_radians() } else { v })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(expression: &str) -> ExprArgs {
        ExprArgs {
            expression: expression.to_string(),
            time: None,
            at: None,
            json: true,
            lint_as: LintAs::Revolute,
            tables: Vec::new(),
            show_derivatives: false,
        }
    }

    #[test]
    fn json_shape_and_default_grid() {
        let a = args("180 * sin(75d * time - 90d) + 180d");
        let text = json_report(&evaluate(&a).unwrap()).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["expression"], "180 * sin(75d * time - 90d) + 180d");
        let samples = v["samples"].as_array().unwrap();
        assert_eq!(samples.len(), 11);
        assert_eq!(samples[10]["time"], 5.0);
        for key in ["time", "value", "d1", "d2"] {
            assert!(samples[0][key].is_number(), "{key}");
        }
        let w = v["warnings"].as_array().unwrap();
        assert_eq!(w.len(), 1);
        assert_eq!(w[0]["start"], 0);
        assert_eq!(w[0]["end"], 3);
        assert!(
            w[0]["message"]
                .as_str()
                .unwrap()
                .contains("did you mean 180d?")
        );
    }

    #[test]
    fn errors_carry_a_caret() {
        let e = evaluate(&args("stpe(time, 0, 0, 1, 1)"))
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("did you mean STEP?") && e.contains('^'), "{e}");
        let mut a = args("sqrt(1 - time)");
        a.at = Some(2.0);
        let e = evaluate(&a).err().unwrap().to_string();
        assert!(
            e.starts_with("at time 2 s, the value: SQRT of a negative number"),
            "{e}"
        );
        // The value of SQRT(TIME) exists at 0, its derivative does not: say which failed.
        let mut a = args("sqrt(time)");
        a.at = Some(0.0);
        let e = evaluate(&a).err().unwrap().to_string();
        assert!(
            e.starts_with("at time 0 s, the first derivative: division by zero"),
            "{e}"
        );
        let mut a = args("akispl(time, 0, cam)");
        a.tables = vec!["cam=0:0,1:1,2:0".to_string()];
        a.time = Some("0:2:1".to_string());
        assert_eq!(evaluate(&a).unwrap().report.samples.len(), 3);
        a.tables.clear();
        assert!(evaluate(&a).is_err());
    }

    #[test]
    fn grids() {
        assert_eq!(parse_grid("0:1:0.5").unwrap(), vec![0.0, 0.5, 1.0]);
        assert_eq!(parse_grid("0:5:0.5").unwrap().len(), 11);
        assert_eq!(parse_grid("0:0.3:0.1").unwrap().len(), 4);
        assert!(parse_grid("0:1").is_err());
        assert!(parse_grid("0:1:0").is_err());
        assert!(parse_grid("1:0:0.1").is_err());
        assert!(parse_grid("0:1e9:1e-9").is_err());
    }

    #[test]
    fn tables() {
        let t = parse_tables(&["cam=0:0,1:10d,2:0".to_string()]).unwrap();
        assert_eq!(t.get("CAM").unwrap().y()[1], 10f64.to_radians());
        assert!(parse_tables(&["cam".to_string()]).is_err());
        assert!(parse_tables(&["cam=0:0".to_string()]).is_err());
        assert!(parse_tables(&["c-m=0:0,1:1".to_string()]).is_err());
    }
}
