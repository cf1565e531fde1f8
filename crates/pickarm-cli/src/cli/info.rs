//! `pickarm info`: joints, D-H table, limits, DOF, reach and mass properties of a model.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::info::{ModelInfo, model_info};
use pickarm_core::model::{Model, ModelFormat};

use super::common::{ModelArg, length_scale, limits_display, trim_num};

/// Arguments of `pickarm info`.
#[derive(clap::Args, Debug)]
pub struct InfoArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Print JSON (SI units) instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm info`.
pub fn run(args: &InfoArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let mech = args.model.load_mechanism().ok();
    let info = model_info(&model, mech.as_ref());
    if args.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", describe(&model, &info));
    }
    Ok(ExitCode::SUCCESS)
}

/// A table with columns padded to their widest cell (right-aligned numbers).
fn table(header: &[String], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let mut w = vec![0; n];
    for r in std::iter::once(header).chain(rows.iter().map(Vec::as_slice)) {
        for (k, c) in r.iter().enumerate() {
            w[k] = w[k].max(c.chars().count());
        }
    }
    let line = |r: &[String]| {
        let cells: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(k, c)| {
                // Padded by hand: `{:width$}` panics for widths beyond u16::MAX (a
                // 65,536-character link name).
                let pad = " ".repeat(w[k] - c.chars().count());
                if k < 3 {
                    format!("{c}{pad}")
                } else {
                    format!("{pad}{c}")
                }
            })
            .collect();
        format!("{}\n", cells.join("  ").trim_end())
    };
    let mut s = line(header);
    for r in rows {
        s.push_str(&line(r));
    }
    s
}

/// A number in short scientific notation, 0 as `0` (inertias span many decades).
fn sci(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0".into()
    } else {
        format!("{x:.3e}")
    }
}

/// The text `pickarm info` prints (also used by `demo`).
pub fn describe(model: &Model, info: &ModelInfo) -> String {
    use std::fmt::Write;
    let (ls, lsym) = length_scale(model);
    let mut s = String::new();
    s.push_str(&header_text(model));
    if model.format() == &ModelFormat::Urdf {
        s.push_str(&urdf_joints_text(model, info));
        let _ = writeln!(s);
    }
    s.push_str(&dh_table_text(model));
    let _ = writeln!(
        s,
        "reach (sum of link offsets from the base): {} {lsym}",
        trim_num(model.reach_bound() * ls)
    );
    let family = match &info.analytic_family {
        Some(f) => format!("yes, {f} (closed form)"),
        None => format!(
            "no ({}); numeric IK is used",
            info.analytic_reason.as_deref().unwrap_or("")
        ),
    };
    let _ = writeln!(s, "analytic IK: {family}");
    if !info.parts.is_empty() {
        let _ = writeln!(s);
        s.push_str(&mass_table_text(&info.parts, info.default_masses, ls, lsym));
    }
    s
}

/// The model's name, source, DOF and display units, and a blank line.
fn header_text(model: &Model) -> String {
    use std::fmt::Write;
    let (_, lsym) = length_scale(model);
    let asym = model.display_units().angle.symbol();
    let mut s = String::new();
    let source = match model.format() {
        ModelFormat::Urdf => format!("URDF chain {} -> {}", model.base_link(), model.tip_link()),
        ModelFormat::Toml => "D-H model file".to_string(),
    };
    let _ = writeln!(s, "model: {} ({source}, {} DOF)", model.name(), model.dof());
    let _ = writeln!(s, "units: length {lsym}, angle {asym}");
    let _ = writeln!(s);
    s
}

/// The joint table of a URDF chain: axis, placement in the parent joint frame and range.
fn urdf_joints_text(model: &Model, info: &ModelInfo) -> String {
    let units = model.display_units();
    let (ls, lsym) = length_scale(model);
    let asc = units.angle.from_si();
    let asym = units.angle.symbol();
    let mut s = String::from("joints (placement: parent joint frame -> joint frame at q = 0):\n");
    let rows: Vec<Vec<String>> = model
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let p = &info.joints[i].placement;
            let v3 = |v: [f64; 3], k: f64| {
                format!(
                    "{} {} {}",
                    trim_num(v[0] * k),
                    trim_num(v[1] * k),
                    trim_num(v[2] * k)
                )
            };
            vec![
                (i + 1).to_string(),
                j.name().into(),
                j.kind().name().into(),
                v3(info.joints[i].axis, 1.0),
                v3(p.translation, ls),
                v3(p.rpy, asc),
                limits_display(model, i),
            ]
        })
        .collect();
    let header = [
        "i",
        "joint",
        "type",
        "axis",
        &format!("xyz [{lsym}]"),
        &format!("rpy [{asym}]"),
        "range",
    ]
    .map(String::from);
    s.push_str(&table(&header, &rows));
    s
}

/// The D-H table (given, or converted from the chain) with the base and tool
/// translations, or why there is none.
fn dh_table_text(model: &Model) -> String {
    use std::fmt::Write;
    let units = model.display_units();
    let (ls, lsym) = length_scale(model);
    let asc = units.angle.from_si();
    let asym = units.angle.symbol();
    let mut s = String::new();
    let Some(table_dh) = model.dh_given().or(model.dh()) else {
        let _ = writeln!(
            s,
            "D-H table: none (nearly parallel joint axes have no accurate D-H form; kinematics runs on the chain)"
        );
        return s;
    };
    let _ = writeln!(
        s,
        "D-H table ({}{}):",
        table_dh.convention().name(),
        if model.dh_given().is_some() {
            ""
        } else {
            ", converted from the chain"
        }
    );
    let rows: Vec<Vec<String>> = model
        .joints()
        .iter()
        .zip(table_dh.rows())
        .enumerate()
        .map(|(i, (j, r))| {
            vec![
                (i + 1).to_string(),
                j.name().into(),
                j.kind().name().into(),
                trim_num(r.a() * ls),
                trim_num(r.alpha() * asc),
                trim_num(r.d() * ls),
                trim_num(r.theta() * asc),
                limits_display(model, i),
            ]
        })
        .collect();
    let header = [
        "i".to_string(),
        "joint".into(),
        "type".into(),
        format!("a [{lsym}]"),
        format!("alpha [{asym}]"),
        format!("d [{lsym}]"),
        format!("theta [{asym}]"),
        "range".into(),
    ];
    s.push_str(&table(&header, &rows));
    let b = table_dh.world_from_base().translation * ls;
    let t = table_dh.last_from_gripper().translation * ls;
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
    s
}

/// The mass-properties table `info` and `verify` print: every part's mass, centre of
/// mass (model length unit) and inertia about it (kg·m²), where each came from, and the
/// caveat when some were made up.
pub(crate) fn mass_table_text(
    parts: &[pickarm_core::mbd::PartMassProperties],
    default_masses: bool,
    ls: f64,
    lsym: &str,
) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "mass properties (world axes at q = 0; CoM in {lsym}, inertia about the CoM in kg·m²):"
    );
    let rows: Vec<Vec<String>> = parts
        .iter()
        .map(|p| {
            let i = p.inertia;
            vec![
                p.name.clone(),
                format!("{:?}", p.origin).to_lowercase(),
                String::new(),
                p.mass.map_or("-".into(), |m| format!("{m:.4}")),
                format!(
                    "{:.dig$} {:.dig$} {:.dig$}",
                    p.cm[0] * ls,
                    p.cm[1] * ls,
                    p.cm[2] * ls,
                    dig = if ls < 10.0 { 4 } else { 1 }
                ),
                [i[0][0], i[1][1], i[2][2]].map(sci).join(" "),
                [i[0][1], i[0][2], i[1][2]].map(sci).join(" "),
            ]
        })
        .collect();
    let header = [
        "part",
        "from",
        "",
        "mass [kg]",
        "CoM",
        "Ixx Iyy Izz",
        "Ixy Ixz Iyz",
    ]
    .map(String::from);
    s.push_str(&table(&header, &rows));
    if default_masses {
        let _ = writeln!(
            s,
            "note: parts marked `default` were made up (solid aluminium cylinders along the links): torques are estimates"
        );
    }
    s
}
