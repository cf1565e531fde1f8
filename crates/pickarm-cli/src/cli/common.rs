//! Helpers shared by the subcommands: model lookup and value parsing.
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
    /// URDF: a tool frame beyond the tip link, `x,y,z,roll,pitch,yaw` (m; rad or
    /// degrees with `d`): the gripper frame everything uses (its z axis the approach),
    /// for arms whose tip frame does not approach along z.
    #[arg(long, value_name = "X,Y,Z,R,P,Y", allow_hyphen_values = true)]
    pub tool: Option<String>,
}

impl ModelArg {
    /// The URDF chain options of these arguments.
    pub fn urdf_options(&self) -> Result<UrdfOptions> {
        let tool = match &self.tool {
            None => None,
            Some(t) => {
                let items = parse_list(t, 6, "--tool")?;
                let mut v = [0.0; 6];
                for (k, item) in items.iter().enumerate() {
                    v[k] = parse_number(item, k >= 3, "--tool")?;
                }
                Some(pickarm_core::spatial::Pose::from_xyz_rpy(
                    [v[0], v[1], v[2]],
                    [v[3], v[4], v[5]],
                ))
            }
        };
        Ok(UrdfOptions {
            tip: self.tip.clone(),
            base: self.base.clone(),
            package_paths: self.package_path.clone(),
            tool,
        })
    }

    /// Loads and compiles the model; load warnings go to stderr.
    pub fn load(&self) -> Result<Model> {
        let (model, warnings) = load_model_with(&self.model, &self.urdf_options()?)?;
        for w in warnings {
            eprintln!("warning: {}", pickarm_core::text::terminal(&w));
        }
        Ok(model)
    }

    /// Loads the model's mechanism (its `[mechanism]`, or generated from the chain).
    pub fn load_mechanism(&self) -> Result<pickarm_core::mbd::Mechanism> {
        Ok(pickarm_core::mbd::load_mechanism_with(
            &self.model,
            &self.urdf_options()?,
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
    #[arg(long, allow_negative_numbers = true, value_parser = positive_seconds)]
    pub end: Option<f64>,
    /// Number of steps, 1 to 1000000 (default: the model's `[simulation] steps`, else 500).
    #[arg(long, allow_negative_numbers = true, value_parser = steps)]
    pub steps: Option<usize>,
}

// Value parsers of numeric flags: clap reports their messages as
// "invalid value '-1' for '--steps <STEPS>': must be positive ..." and exits 2. The flags
// take negative numbers as values (`allow_negative_numbers`), so `--steps -1` reaches
// these instead of "unexpected argument '-1'".

/// A whole number in `[min, max]` ([`pickarm_core::values::whole_number`]).
fn count_in(text: &str, min: u64, max: u64) -> Result<u64, String> {
    pickarm_core::values::whole_number(text, min, max)
}

/// `--steps`: 1 to [`MAX_STEPS`](pickarm_core::limits::MAX_STEPS).
pub fn steps(text: &str) -> Result<usize, String> {
    count_in(text, 1, pickarm_core::limits::MAX_STEPS as u64).map(|n| n as usize)
}

/// `--samples`: 1 to [`MAX_SAMPLES`](pickarm_core::limits::MAX_SAMPLES).
pub fn samples(text: &str) -> Result<u64, String> {
    count_in(text, 1, pickarm_core::limits::MAX_SAMPLES)
}

/// `--section-cells`: 4 to [`MAX_SECTION_CELLS`](pickarm_core::limits::MAX_SECTION_CELLS).
pub fn section_cells(text: &str) -> Result<usize, String> {
    count_in(text, 4, pickarm_core::limits::MAX_SECTION_CELLS as u64).map(|n| n as usize)
}

/// `--voxel-cells`: 0 (no volume) to [`MAX_VOXEL_CELLS`](pickarm_core::limits::MAX_VOXEL_CELLS).
pub fn voxel_cells(text: &str) -> Result<usize, String> {
    count_in(text, 0, pickarm_core::limits::MAX_VOXEL_CELLS as u64).map(|n| n as usize)
}

/// `--dexterity-cells`: 4 to [`MAX_DEXTERITY_CELLS`](pickarm_core::limits::MAX_DEXTERITY_CELLS).
pub fn dexterity_cells(text: &str) -> Result<usize, String> {
    count_in(text, 4, pickarm_core::limits::MAX_DEXTERITY_CELLS as u64).map(|n| n as usize)
}

/// `--cloud`: 0 to [`MAX_CLOUD_POINTS`](pickarm_core::limits::MAX_CLOUD_POINTS).
pub fn cloud_points(text: &str) -> Result<u64, String> {
    count_in(text, 0, pickarm_core::limits::MAX_CLOUD_POINTS)
}

/// A seed: a whole number 0 to 2^64 - 1.
pub fn seed(text: &str) -> Result<u64, String> {
    count_in(text, 0, u64::MAX)
}

/// `--redundant-samples`: 1 to [`MAX_REDUNDANT_SAMPLES`](pickarm_core::limits::MAX_REDUNDANT_SAMPLES).
pub fn redundant_samples(text: &str) -> Result<usize, String> {
    count_in(text, 1, pickarm_core::limits::MAX_REDUNDANT_SAMPLES as u64).map(|n| n as usize)
}

fn finite_number(text: &str) -> Result<f64, String> {
    let t = text.trim();
    match t.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(format!("must be a finite number, got `{t}`")),
        Err(_) => Err(format!("must be a number, got `{t}`")),
    }
}

/// A finite number (`expr --at`).
pub fn finite(text: &str) -> Result<f64, String> {
    finite_number(text)
}

/// Frame size in pixels: 16 to 4096 ([`pickarm_core::values::frame_side`]).
pub fn pixels(text: &str) -> Result<u16, String> {
    pickarm_core::values::frame_side(text)
}

/// A positive finite number of seconds (`--end`, `--dt`).
pub fn positive_seconds(text: &str) -> Result<f64, String> {
    pickarm_core::values::positive_seconds(finite_number(text)?, text.trim())
}

/// A positive finite number (`--default-speed`, `--fps`).
pub fn positive_number(text: &str) -> Result<f64, String> {
    pickarm_core::values::positive_number(finite_number(text)?, text.trim())
}

/// A finite number at least zero (`--tolerance`).
pub fn non_negative_number(text: &str) -> Result<f64, String> {
    pickarm_core::values::non_negative_number(finite_number(text)?, text.trim())
}

/// An angle in degrees from 0 to 180 (`--tolerance`, `--approach-tolerance`).
pub fn tolerance_degrees(text: &str) -> Result<f64, String> {
    pickarm_core::values::tolerance_degrees(finite_number(text)?, text.trim())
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
    let q = model
        .joints()
        .iter()
        .zip(&items)
        .enumerate()
        .map(|(i, (j, s))| {
            let what = format!("{flag} value {} ({})", i + 1, j.name());
            Ok(match j.kind() {
                JointKind::Revolute => parse_number(s, true, &what)?,
                JointKind::Prismatic => parse_number(s, false, &what)? * ls,
            })
        })
        .collect::<Result<Vec<f64>>>()?;
    if let Err((k, reason)) = pickarm_core::kinematics::joint_value_problem(model, &q) {
        bail!(
            "{flag} value {} ({}) {reason}",
            k + 1,
            model.joints()[k].name()
        );
    }
    Ok(q)
}

/// Warnings for joint values about to be used as given
/// ([`joint_value_warnings`](pickarm_core::kinematics::joint_value_warnings)); `text` tells
/// which values were written in degrees.
pub fn joint_warnings(model: &Model, text: &str, q: &[f64], flag: &str) -> Vec<String> {
    let in_degrees: Vec<bool> = text
        .split(',')
        .map(|s| s.trim().ends_with(['d', 'D']))
        .collect();
    pickarm_core::kinematics::joint_value_warnings(model, q, &in_degrees, flag)
}

/// Parses `x,y,z` lengths in the model's length unit into metres; each coordinate is
/// at most [`MAX_LENGTH`](pickarm_core::limits::MAX_LENGTH) in magnitude
/// ([`LengthUnit::check_coordinates`](pickarm_core::model::LengthUnit::check_coordinates)).
pub fn parse_position(model: &Model, text: &str, flag: &str) -> Result<Vector3<f64>> {
    let unit = model.display_units().length;
    let v = parse_vector(text, flag)?;
    unit.check_coordinates(v.as_slice())
        .map_err(|e| anyhow!("{flag}: {e}"))?;
    Ok(v * unit.to_si())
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
