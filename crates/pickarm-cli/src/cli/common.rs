//! Helpers shared by the subcommands: model lookup, value parsing, unit formatting.
use anyhow::{Context, Result, anyhow, bail};
use nalgebra::Vector3;
use pickarm_core::model::{JointKind, Model, UrdfOptions, load_model_with};

/// The `--model` argument: a built-in name or a path, and for URDF files the chain.
#[derive(clap::Args, Debug, Clone)]
pub struct ModelArg {
    /// Built-in model name, or a path to a model file (TOML) or a URDF file (.urdf).
    #[arg(long, short, default_value = "eggplant")]
    pub model: String,
    /// URDF: the end link of the chain (default: the only end link of the longest chain
    /// of movable joints).
    #[arg(long, value_name = "LINK")]
    pub tip: Option<String>,
    /// URDF: the base link of the chain (default: the root link).
    #[arg(long, value_name = "LINK")]
    pub base: Option<String>,
    /// URDF: a directory `package://PKG/...` mesh names are found in (as DIR/PKG/...);
    /// may be repeated.
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_path: Vec<std::path::PathBuf>,
}

impl ModelArg {
    /// The URDF chain options of these arguments.
    pub fn urdf_options(&self) -> UrdfOptions {
        UrdfOptions {
            tip: self.tip.clone(),
            base: self.base.clone(),
            package_paths: self.package_path.clone(),
        }
    }

    /// Loads and compiles the model; load warnings go to stderr.
    pub fn load(&self) -> Result<Model> {
        let (model, warnings) = load_model_with(&self.model, &self.urdf_options())?;
        for w in warnings {
            eprintln!("warning: {w}");
        }
        Ok(model)
    }

    /// Loads the model's mechanism (its `[mechanism]`, or generated from the chain).
    pub fn load_mechanism(&self) -> Result<pickarm_core::mbd::Mechanism> {
        Ok(pickarm_core::mbd::load_mechanism_with(
            &self.model,
            &self.urdf_options(),
        )?)
    }

    /// The mechanism to simulate: a generated one without motions gets the default
    /// drive, with a note on stderr.
    pub fn load_driven_mechanism(&self) -> Result<pickarm_core::mbd::Mechanism> {
        let (mech, note) = pickarm_core::mbd::with_default_drive(self.load_mechanism()?);
        if let Some(n) = note {
            eprintln!("note: {n}");
        }
        Ok(mech)
    }
}

/// The time grid of a simulation run (`--end`, `--steps`).
#[derive(clap::Args, Debug, Clone)]
pub struct TimeGridArg {
    /// End time in s (default: the model's `[simulation] end`, else 5).
    #[arg(long)]
    pub end: Option<f64>,
    /// Number of steps (default: the model's `[simulation] steps`, else 500).
    #[arg(long)]
    pub steps: Option<usize>,
}

impl TimeGridArg {
    /// Simulation options with this grid and the other settings at their defaults.
    pub fn options(&self) -> pickarm_core::mbd::SimulationOptions {
        pickarm_core::mbd::SimulationOptions {
            end: self.end,
            steps: self.steps,
            ..Default::default()
        }
    }
}

/// Parses one number, with an optional `d` suffix meaning degrees (ADAMS convention).
/// Returns the value in radians when `angle`, else the bare number.
pub fn parse_number(text: &str, angle: bool, what: &str) -> Result<f64> {
    let t = text.trim();
    let (body, degrees) = match t.strip_suffix(['d', 'D']) {
        Some(b) => (b, true),
        None => (t, false),
    };
    if degrees && !angle {
        bail!("{what}: `{t}` has a `d` (degrees) suffix but is not an angle");
    }
    let v: f64 = body
        .parse()
        .map_err(|_| anyhow!("{what}: `{t}` is not a number"))?;
    if !v.is_finite() {
        bail!("{what}: `{t}` is not a finite number");
    }
    Ok(if degrees { v.to_radians() } else { v })
}

/// Parses a comma-separated list of exactly `n` numbers.
pub fn parse_list(text: &str, n: usize, what: &str) -> Result<Vec<String>> {
    let items: Vec<String> = text.split(',').map(|s| s.trim().to_string()).collect();
    if items.len() != n {
        bail!(
            "{what}: expected {n} comma-separated values, got {} (`{text}`)",
            items.len()
        );
    }
    Ok(items)
}

/// Parses joint values: revolute in rad or with a `d` suffix in degrees; prismatic in
/// the model's length unit. Returns SI values.
pub fn parse_joints(model: &Model, text: &str, flag: &str) -> Result<Vec<f64>> {
    let items = parse_list(text, model.dof(), flag)?;
    let ls = model.display_units().length.to_si();
    model
        .joints()
        .iter()
        .zip(&items)
        .enumerate()
        .map(|(i, (j, s))| {
            let what = format!("{flag} value {} ({})", i + 1, j.name());
            match j.kind() {
                JointKind::Revolute => parse_number(s, true, &what),
                JointKind::Prismatic => Ok(parse_number(s, false, &what)? * ls),
            }
        })
        .collect()
}

/// Parses `x,y,z` lengths in the model's length unit into metres.
pub fn parse_position(model: &Model, text: &str, flag: &str) -> Result<Vector3<f64>> {
    let ls = model.display_units().length.to_si();
    let v = parse_vector(text, flag)?;
    Ok(v * ls)
}

/// Parses a plain `x,y,z` vector.
pub fn parse_vector(text: &str, flag: &str) -> Result<Vector3<f64>> {
    let items = parse_list(text, 3, flag)?;
    let mut v = [0.0; 3];
    for (k, s) in items.iter().enumerate() {
        v[k] = parse_number(s, false, flag).with_context(|| format!("component {}", k + 1))?;
    }
    Ok(Vector3::from(v))
}

/// Model length unit per metre, and its symbol.
pub fn length_scale(model: &Model) -> (f64, &'static str) {
    let u = model.display_units().length;
    (u.from_si(), u.symbol())
}

/// A joint value in the model's units, for printing (`30.0000 deg`, `12.000 mm`).
pub fn joint_display(model: &Model, i: usize, q: f64) -> String {
    let units = model.display_units();
    match model.joints()[i].kind() {
        JointKind::Revolute => format!("{:.4} {}", q * units.angle.from_si(), units.angle.symbol()),
        JointKind::Prismatic => format!(
            "{:.3} {}",
            q * units.length.from_si(),
            units.length.symbol()
        ),
    }
}

/// Formats a limit pair in the model's units (`unlimited` when infinite).
pub fn limits_display(model: &Model, i: usize) -> String {
    let j = &model.joints()[i];
    let [lo, hi] = j.limits();
    if lo.is_infinite() && hi.is_infinite() {
        return "unlimited".into();
    }
    let units = model.display_units();
    let (s, sym) = match j.kind() {
        JointKind::Revolute => (units.angle.from_si(), units.angle.symbol()),
        JointKind::Prismatic => (units.length.from_si(), units.length.symbol()),
    };
    format!("[{}, {}] {sym}", trim_num(lo * s), trim_num(hi * s))
}

/// A number without trailing zeros (`180`, `-0.5`, `12.35`), at most 6 decimals.
pub fn trim_num(x: f64) -> String {
    if x.is_infinite() {
        return if x > 0.0 { "inf".into() } else { "-inf".into() };
    }
    let s = format!("{:.6}", x);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}
