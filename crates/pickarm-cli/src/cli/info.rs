//! `pickarm info`: the D-H table, limits, DOF and reach of a model.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::kinematics::ik::ArmGeometry;
use pickarm_core::model::Model;

use super::common::{ModelArg, length_scale, limits_display, trim_num};

/// Arguments of `pickarm info`.
#[derive(clap::Args, Debug)]
pub struct InfoArgs {
    #[command(flatten)]
    model: ModelArg,
}

/// Runs `pickarm info`.
pub fn run(args: &InfoArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    print!("{}", describe(&model));
    Ok(ExitCode::SUCCESS)
}

/// The text `pickarm info` prints (also used by `demo`).
pub fn describe(model: &Model) -> String {
    use std::fmt::Write;
    let units = model.display_units();
    let (ls, lsym) = length_scale(model);
    let asc = units.angle.from_si();
    let asym = units.angle.symbol();
    let mut s = String::new();
    let Some(table) = model.dh_given().or(model.dh()) else {
        return format!(
            "model: {} ({} DOF, no D-H form)\n",
            model.name(),
            model.dof()
        );
    };
    let _ = writeln!(
        s,
        "model: {} ({} D-H, {} DOF)",
        model.name(),
        table.convention().name(),
        model.dof()
    );
    let _ = writeln!(s, "units: length {lsym}, angle {asym}");
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{:>2}  {:<12} {:<10} {:>10} {:>10} {:>10} {:>10}  range",
        "i",
        "joint",
        "type",
        format!("a [{lsym}]"),
        format!("alpha [{asym}]"),
        format!("d [{lsym}]"),
        format!("theta [{asym}]"),
    );
    for (i, (j, r)) in model.joints().iter().zip(table.rows()).enumerate() {
        let _ = writeln!(
            s,
            "{:>2}  {:<12} {:<10} {:>10} {:>10} {:>10} {:>10}  {}",
            i + 1,
            j.name(),
            j.kind().name(),
            trim_num(r.a() * ls),
            trim_num(r.alpha() * asc),
            trim_num(r.d() * ls),
            trim_num(r.theta() * asc),
            limits_display(model, i)
        );
    }
    let b = table.world_from_base().translation * ls;
    let t = table.last_from_gripper().translation * ls;
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "base translation: [{}, {}, {}] {lsym}",
        trim_num(b.x),
        trim_num(b.y),
        trim_num(b.z)
    );
    let _ = writeln!(
        s,
        "tool translation: [{}, {}, {}] {lsym}",
        trim_num(t.x),
        trim_num(t.y),
        trim_num(t.z)
    );
    let _ = writeln!(
        s,
        "reach (sum of link offsets from joint 1): {} {lsym}",
        trim_num(model.reach_bound() * ls)
    );
    let family = match ArmGeometry::from_model(model) {
        Ok(_) => "yes (closed form, up to 4 solutions)".to_string(),
        Err(e) => format!("no: {e}; numeric IK is used"),
    };
    let _ = writeln!(
        s,
        "analytic IK (waist-shoulder-elbow-wrist family): {family}"
    );
    s
}
