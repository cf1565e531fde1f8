//! Spec -> Model: checking and conversion to SI.
use std::path::Path;

use toml::Spanned;

use super::builtin::{BUILTIN_NAMES, builtin_source};
use super::error::{Locator, ModelError, SourcePos};
use nalgebra::Vector3;

use super::body::Body;
use super::dh::{Convention, DhRow, DhTable, dh_from_chain};
use super::robot::{Joint, JointKind, Kernel, Model, ModelFormat};
use super::spec::{FrameSpec, ModelSpec, UnitsSpec};
use super::units::{AngleUnit, DisplayUnits, LengthUnit};
use super::urdf::{UrdfOptions, load_urdf_str};
use crate::kinematics::ik::{ArmGeometry, LockedJoint, RedundantJoint, SixGeometry};
use crate::spatial::Pose;

/// Parses model-file text into a spec (no checks beyond the schema).
/// `file` names the source in error messages.
/// `file` names the source in error messages. Besides the schema (exact array lengths,
/// finite numbers), the sizes of [`crate::limits`] are checked: the number of links and
/// of mechanism items, and the magnitude of every length.
pub fn parse_spec(text: &str, file: &str) -> Result<ModelSpec, ModelError> {
    let spec = toml::from_str::<ModelSpec>(text).map_err(|e| {
        let pos = SourcePos::from_offset(text, e.span().map_or(0, |s| s.start));
        ModelError::Invalid {
            file: file.to_string(),
            pos,
            message: e.message().trim().to_string(),
        }
    })?;
    let loc = Locator { file, text };
    check_sizes(&spec, &loc)?;
    check_names(&spec, &loc)?;
    Ok(spec)
}

/// Every name in a parsed spec is printable ([`crate::text::name_problem`]): no control
/// character reaches a terminal, a CSV header or a report from a model file.
fn check_names(spec: &ModelSpec, loc: &Locator) -> Result<(), ModelError> {
    let check = |n: &Spanned<String>, what: &str| -> Result<(), ModelError> {
        match crate::text::name_problem(n.get_ref()) {
            Some(p) => Err(loc.at(n.span(), format!("{what} {p}"))),
            None => Ok(()),
        }
    };
    check(&spec.name, "the model name")?;
    if let Some(robot) = &spec.robot {
        let r = robot.get_ref();
        for l in &r.links {
            check(&l.get_ref().name, "a link name")?;
        }
        for n in [&r.base_link, &r.tip_link].into_iter().flatten() {
            check(n, "a frame name")?;
        }
    }
    if let Some(m) = &spec.mechanism {
        let m = m.get_ref();
        for p in &m.parts {
            check(&p.get_ref().name, "a part name")?;
        }
        for mk in &m.markers {
            check(&mk.get_ref().name, "a marker name")?;
        }
        for j in &m.joints {
            check(&j.get_ref().name, "a joint name")?;
        }
        for mo in &m.motions {
            if let Some(n) = &mo.get_ref().name {
                check(n, "a motion name")?;
            }
        }
    }
    Ok(())
}

/// The limits of [`crate::limits`] on a parsed spec: counts, and lengths in the file's
/// unit (skipped when the unit is unknown: [`compile_units`] reports that).
fn check_sizes(spec: &ModelSpec, loc: &Locator) -> Result<(), ModelError> {
    use crate::limits::{MAX_JOINTS, MAX_LENGTH, MAX_MARKERS, MAX_MECHANISM_ITEMS, exceeded};
    if let Some(robot) = &spec.robot {
        let n = robot.get_ref().links.len();
        if n > MAX_JOINTS {
            let at = robot.get_ref().links[MAX_JOINTS].span();
            return Err(loc.at(at, exceeded("the number of [[robot.links]]", n, MAX_JOINTS)));
        }
    }
    if let Some(m) = &spec.mechanism {
        let m = m.get_ref();
        for (what, spans, max) in [
            (
                "[[mechanism.parts]]",
                m.parts.iter().map(|p| p.span()).collect::<Vec<_>>(),
                MAX_MECHANISM_ITEMS,
            ),
            (
                "[[mechanism.markers]]",
                m.markers.iter().map(|p| p.span()).collect(),
                MAX_MARKERS,
            ),
            (
                "[[mechanism.joints]]",
                m.joints.iter().map(|p| p.span()).collect(),
                MAX_MECHANISM_ITEMS,
            ),
            (
                "[[mechanism.motions]]",
                m.motions.iter().map(|p| p.span()).collect(),
                MAX_MECHANISM_ITEMS,
            ),
        ] {
            if spans.len() > max {
                return Err(loc.at(
                    spans[max].clone(),
                    exceeded(&format!("the number of {what}"), spans.len(), max),
                ));
            }
        }
    }
    let Some(length) = LengthUnit::parse(spec.units.get_ref().length.get_ref()) else {
        return Ok(());
    };
    let max = MAX_LENGTH * length.from_si();
    let unit = length.symbol();
    let check = |v: &Spanned<f64>, what: &str| -> Result<(), ModelError> {
        let x = *v.get_ref();
        if x.abs() > max {
            Err(loc.at(
                v.span(),
                exceeded(
                    what,
                    format!("{x:e} {unit}"),
                    format!("{max:e} {unit} (1000 km)"),
                ),
            ))
        } else {
            Ok(())
        }
    };
    let check3 = |v: &Spanned<[f64; 3]>, what: &str| -> Result<(), ModelError> {
        let worst = v.get_ref().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if worst > max {
            Err(loc.at(
                v.span(),
                exceeded(
                    &format!("a coordinate of {what}"),
                    format!("{worst:e} {unit}"),
                    format!("{max:e} {unit} (1000 km)"),
                ),
            ))
        } else {
            Ok(())
        }
    };
    if let Some(robot) = &spec.robot {
        let r = robot.get_ref();
        for (f, what) in [
            (&r.base, "the base translation"),
            (&r.tool, "the tool translation"),
        ] {
            if let Some(t) = f.as_ref().and_then(|f| f.get_ref().translation.as_ref()) {
                check3(t, what)?;
            }
        }
        for link in &r.links {
            let l = link.get_ref();
            let name = l.name.get_ref();
            for (v, field) in [(&l.a, "a"), (&l.d, "d")] {
                if let Some(v) = v {
                    check(v, &format!("link `{name}`: {field}"))?;
                }
            }
            if l.kind.as_ref().is_some_and(|k| k.get_ref() == "prismatic") {
                if let Some(lim) = &l.limits {
                    let worst = lim.get_ref().iter().fold(0.0f64, |m, x| m.max(x.abs()));
                    if worst > max {
                        return Err(loc.at(
                            lim.span(),
                            exceeded(
                                &format!("link `{name}`: a limit"),
                                format!("{worst:e} {unit}"),
                                format!("{max:e} {unit} (1000 km)"),
                            ),
                        ));
                    }
                }
            }
        }
    }
    if let Some(m) = &spec.mechanism {
        let m = m.get_ref();
        if let Some(f) = &m.floor {
            check(f, "the floor height")?;
        }
        for p in &m.parts {
            let p = p.get_ref();
            let name = p.name.get_ref();
            if let Some(cm) = &p.cm {
                check3(cm, &format!("part `{name}`: cm"))?;
            }
            if let Some(g) = &p.geometry {
                let g = g.get_ref();
                if let Some(c) = &g.cylinder {
                    let c = c.get_ref();
                    check3(&c.from, &format!("part `{name}`: cylinder from"))?;
                    check3(&c.to, &format!("part `{name}`: cylinder to"))?;
                    check(&c.radius, &format!("part `{name}`: cylinder radius"))?;
                }
                if let Some(b) = &g.cuboid {
                    let b = b.get_ref();
                    check3(&b.center, &format!("part `{name}`: box center"))?;
                    check3(&b.size, &format!("part `{name}`: box size"))?;
                }
            }
        }
        for mk in &m.markers {
            let mk = mk.get_ref();
            if let Some(p) = &mk.position {
                check3(p, &format!("marker `{}`: position", mk.name.get_ref()))?;
            }
        }
    }
    Ok(())
}

/// Parses, checks and compiles model-file text.
pub fn load_model_str(text: &str, file: &str) -> Result<Model, ModelError> {
    let spec = parse_spec(text, file)?;
    compile(&spec, text, file)
}

/// Largest model, zone, study or scenario file read (bytes):
/// [`limits::MAX_FILE_BYTES`](crate::limits::MAX_FILE_BYTES).
pub const MAX_MODEL_FILE_BYTES: u64 = crate::limits::MAX_FILE_BYTES;

/// Reads a text file of at most [`MAX_MODEL_FILE_BYTES`]: a larger file (or a device that
/// never ends) and a file that is not UTF-8 are errors naming the file (and the line and
/// column of the first bad byte).
pub fn read_model_text(path: &Path) -> Result<String, ModelError> {
    use std::io::Read;
    let file = path.display().to_string();
    let io = |e: std::io::Error| ModelError::Io {
        file: file.clone(),
        message: e.to_string(),
    };
    // A FIFO, a device or a directory is refused before it is opened: opening a FIFO
    // blocks until something writes to it, and a device never ends.
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(ModelError::Io {
            file,
            message: "not a regular file".into(),
        });
    }
    let f = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    f.take(MAX_MODEL_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_MODEL_FILE_BYTES {
        return Err(ModelError::Io {
            file,
            message: format!("larger than the {MAX_MODEL_FILE_BYTES}-byte limit for model files"),
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let prefix = String::from_utf8_lossy(&e.as_bytes()[..good]).into_owned();
        ModelError::Invalid {
            file: file.clone(),
            pos: SourcePos::from_offset(&prefix, good),
            message: "not UTF-8 text".into(),
        }
    })
}

/// Reads, checks and compiles a model file (TOML).
pub fn load_model_file(path: &Path) -> Result<Model, ModelError> {
    let file = path.display().to_string();
    let text = read_model_text(path)?;
    load_model_str(&text, &file)
}

/// A built-in model by name, else a model file by path (what `--model` takes): TOML, or
/// URDF when the file name ends in `.urdf` (`.xml`) or the text starts with `<`.
pub fn load_model(name_or_path: &str) -> Result<Model, ModelError> {
    load_model_with(name_or_path, &UrdfOptions::default()).map(|(m, _)| m)
}

/// The text of a model, found by [`resolve_model_source`]: a built-in, a TOML file or a
/// URDF file.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSource {
    /// The file's text.
    pub text: String,
    /// The name errors give: the path as written, or `<builtin:NAME>`.
    pub file: String,
    /// The folder relative paths in the file are resolved against (None for built-ins).
    pub dir: Option<std::path::PathBuf>,
    /// Whether the text is URDF (else a TOML model file).
    pub urdf: bool,
}

/// The one resolver for "a built-in name or a path" that every loader uses (models,
/// mechanisms, studies, scenarios): a built-in model's text, else the file's text (at
/// most [`MAX_MODEL_FILE_BYTES`], UTF-8). A file is URDF when its name ends in `.urdf`
/// (or `.xml`) or its text starts with `<`.
pub fn resolve_model_source(name_or_path: &str) -> Result<ModelSource, ModelError> {
    if let Some(text) = builtin_source(name_or_path) {
        return Ok(ModelSource {
            text: text.to_string(),
            file: format!("<builtin:{name_or_path}>"),
            dir: None,
            urdf: false,
        });
    }
    let path = Path::new(name_or_path);
    if path.is_file() {
        let text = read_model_text(path)?;
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let urdf =
            matches!(ext.as_deref(), Some("urdf" | "xml")) || text.trim_start().starts_with('<');
        return Ok(ModelSource {
            text,
            file: name_or_path.to_string(),
            dir: path.parent().map(Path::to_path_buf),
            urdf,
        });
    }
    if std::fs::symlink_metadata(path).is_ok() {
        // A directory, a dangling link or a link loop: say what the OS says.
        let message = match std::fs::metadata(path) {
            Err(e) => e.to_string(),
            Ok(m) if m.is_dir() => "is a directory, not a model file".to_string(),
            Ok(_) => "not a regular file".to_string(),
        };
        return Err(ModelError::Io {
            file: name_or_path.to_string(),
            message,
        });
    }
    Err(ModelError::UnknownModel {
        name: name_or_path.to_string(),
        builtins: BUILTIN_NAMES.join(", "),
    })
}

/// `--tip` / `--base` given for a TOML model: an error.
pub(crate) fn check_toml_options(
    source: &ModelSource,
    options: &UrdfOptions,
) -> Result<(), ModelError> {
    if !source.urdf && (options.tip.is_some() || options.base.is_some()) {
        return Err(ModelError::Options {
            message: format!(
                "--tip and --base choose a chain in a URDF file; `{}` is a TOML model",
                source.file
            ),
        });
    }
    if !source.urdf && options.tool.is_some() {
        return Err(ModelError::Options {
            message: format!(
                "--tool adds a tool frame to a URDF arm; the model file `{}` sets its own in [robot] tool",
                source.file
            ),
        });
    }
    Ok(())
}

/// [`load_model`] with the URDF chain options (`--tip`, `--base`, `--package-path`);
/// returns the model and its load warnings. The options are errors for TOML models.
pub fn load_model_with(
    name_or_path: &str,
    options: &UrdfOptions,
) -> Result<(Model, Vec<String>), ModelError> {
    let source = resolve_model_source(name_or_path)?;
    check_toml_options(&source, options)?;
    if source.urdf {
        return load_urdf_str(&source.text, &source.file, source.dir.as_deref(), options);
    }
    Ok((load_model_str(&source.text, &source.file)?, Vec::new()))
}

/// The declared `[units]` of a spec, checked (errors point at the unit's value).
pub(crate) fn compile_units(spec: &ModelSpec, loc: &Locator) -> Result<DisplayUnits, ModelError> {
    check_units(&spec.units, loc)
}

/// A `[units]` table checked (model files and scenario files declare the same one).
pub(crate) fn check_units(
    units: &Spanned<UnitsSpec>,
    loc: &Locator,
) -> Result<DisplayUnits, ModelError> {
    let units = units.get_ref();
    let length = LengthUnit::parse(units.length.get_ref()).ok_or_else(|| {
        loc.at(
            units.length.span(),
            format!(
                "unknown length unit `{}` (expected \"mm\" or \"m\")",
                units.length.get_ref()
            ),
        )
    })?;
    let angle = AngleUnit::parse(units.angle.get_ref()).ok_or_else(|| {
        loc.at(
            units.angle.span(),
            format!(
                "unknown angle unit `{}` (expected \"deg\" or \"rad\")",
                units.angle.get_ref()
            ),
        )
    })?;
    Ok(DisplayUnits { length, angle })
}

/// Checks a spec and converts it to an SI [`Model`]. `text` and `file` are the source
/// the spec was parsed from, used to place errors.
pub fn compile(spec: &ModelSpec, text: &str, file: &str) -> Result<Model, ModelError> {
    let loc = Locator { file, text };
    let DisplayUnits { length, angle } = compile_units(spec, &loc)?;
    let (ls, as_) = (length.to_si(), angle.to_si());
    let Some(robot_spec) = &spec.robot else {
        return Err(loc.at(
            0..0,
            "no [robot] section: kinematics needs the arm's D-H rows ([[robot.links]])",
        ));
    };
    let robot = robot_spec.get_ref();

    let convention = match &robot.convention {
        None => Convention::Standard,
        Some(c) => match c.get_ref().as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                return Err(loc.at(
                    c.span(),
                    format!("unknown convention `{other}` (expected \"standard\" or \"modified\")"),
                ));
            }
        },
    };
    if spec.name.get_ref().trim().is_empty() {
        return Err(loc.at(spec.name.span(), "model name is empty"));
    }

    let frame = |f: &Option<Spanned<FrameSpec>>, what: &str| -> Result<Pose, ModelError> {
        let Some(f) = f else {
            return Ok(Pose::IDENTITY);
        };
        let f = f.get_ref();
        let xyz = finite3(&loc, f.translation.as_ref(), &format!("{what} translation"))?;
        let rpy = finite3(&loc, f.rpy.as_ref(), &format!("{what} rpy"))?;
        Ok(Pose::from_xyz_rpy(
            xyz.map(|v| v * ls),
            rpy.map(|v| v * as_),
        ))
    };
    let world_from_base = frame(&robot.base, "base")?;
    let last_from_gripper = frame(&robot.tool, "tool")?;

    if robot.links.is_empty() {
        return Err(loc.at(
            robot_spec.span(),
            "robot has no links: add at least one [[robot.links]]",
        ));
    }
    let mut rows = Vec::with_capacity(robot.links.len());
    let mut joints = Vec::with_capacity(robot.links.len());
    let mut seen = std::collections::HashSet::with_capacity(robot.links.len());
    for (i, link) in robot.links.iter().enumerate() {
        let l = link.get_ref();
        let name = l.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(loc.at(l.name.span(), format!("link {} has an empty name", i + 1)));
        }
        if !seen.insert(name.clone()) {
            return Err(loc.at(l.name.span(), format!("duplicate link name `{name}`")));
        }
        let kind = match l.kind.as_ref().map(|k| k.get_ref().as_str()) {
            None | Some("revolute") => JointKind::Revolute,
            Some("prismatic") => JointKind::Prismatic,
            Some(other) => {
                return Err(loc.at(
                    l.kind.as_ref().unwrap().span(),
                    format!("link `{name}`: unknown joint type `{other}` (expected \"revolute\" or \"prismatic\")"),
                ));
            }
        };
        let num = |v: &Option<Spanned<f64>>, field: &str, scale: f64| -> Result<f64, ModelError> {
            match v {
                None => Ok(0.0),
                Some(v) if v.get_ref().is_finite() => Ok(v.get_ref() * scale),
                Some(v) => Err(loc.at(
                    v.span(),
                    format!(
                        "link `{name}`: {field} is {} (must be a finite number)",
                        v.get_ref()
                    ),
                )),
            }
        };
        let a = num(&l.a, "a", ls)?;
        // Angles are reduced to one turn exactly: `theta + q` must keep the joint value
        // (an offset of 1e17 would swallow it).
        let alpha = reduce_turn(num(&l.alpha, "alpha", 1.0)?, angle);
        let d = num(&l.d, "d", ls)?;
        let theta = reduce_turn(num(&l.theta, "theta", 1.0)?, angle);
        let value_scale = match kind {
            JointKind::Revolute => as_,
            JointKind::Prismatic => ls,
        };
        let limits = match &l.limits {
            None => [f64::NEG_INFINITY, f64::INFINITY],
            Some(lim) => {
                let [lo, hi] = *lim.get_ref();
                if lo.is_nan() || hi.is_nan() {
                    return Err(loc.at(lim.span(), format!("link `{name}`: limits contain NaN")));
                }
                if lo > hi {
                    return Err(loc.at(
                        lim.span(),
                        format!("link `{name}`: limits reversed: lower {lo} > upper {hi}"),
                    ));
                }
                let worst = lo.abs().max(hi.abs()) * value_scale;
                if kind == JointKind::Revolute && worst > crate::limits::MAX_ANGLE {
                    return Err(loc.at(
                        lim.span(),
                        crate::limits::exceeded(
                            &format!("link `{name}`: a limit"),
                            format!("{worst:e} rad"),
                            format!(
                                "{:e} rad; an unlimited joint leaves `limits` out",
                                crate::limits::MAX_ANGLE
                            ),
                        ),
                    ));
                }
                [lo * value_scale, hi * value_scale]
            }
        };
        let rate = |v: &Option<Spanned<f64>>, field: &str| -> Result<Option<f64>, ModelError> {
            match v {
                None => Ok(None),
                Some(v) if v.get_ref().is_finite() && *v.get_ref() > 0.0 => {
                    Ok(Some(v.get_ref() * value_scale))
                }
                Some(v) => Err(loc.at(
                    v.span(),
                    format!(
                        "link `{name}`: {field} must be a positive finite number, got {}",
                        v.get_ref()
                    ),
                )),
            }
        };
        rows.push(DhRow::new(kind, a, alpha, d, theta));
        let (max_velocity, max_acceleration, max_jerk) = (
            rate(&l.max_velocity, "max_velocity")?,
            rate(&l.max_acceleration, "max_acceleration")?,
            rate(&l.max_jerk, "max_jerk")?,
        );
        let max_effort = match &l.max_effort {
            None => None,
            Some(v) if v.get_ref().is_finite() && *v.get_ref() >= 0.0 => {
                (*v.get_ref() > 0.0).then_some(*v.get_ref())
            }
            Some(v) => {
                return Err(loc.at(
                    v.span(),
                    format!(
                        "link `{name}`: max_effort must be a finite number, 0 or more (N m or N), got {}",
                        v.get_ref()
                    ),
                ));
            }
        };
        let mut joint = Joint::new(name, kind, Pose::IDENTITY, Vector3::z(), limits);
        joint.max_velocity = max_velocity;
        joint.max_acceleration = max_acceleration;
        joint.max_jerk = max_jerk;
        joint.max_effort = max_effort;
        joints.push(joint);
    }

    let table = DhTable::new(convention, rows, world_from_base, last_from_gripper);
    let (placements, chain_tool) = table.chain();
    for (j, p) in joints.iter_mut().zip(placements) {
        j.parent_from_joint = p;
    }
    let frame_name =
        |v: &Option<Spanned<String>>, default: &str, what: &str| -> Result<String, ModelError> {
            match v {
                None => Ok(default.to_string()),
                Some(n) if n.get_ref().trim().is_empty() => {
                    Err(loc.at(n.span(), format!("{what} is empty")))
                }
                Some(n) => Ok(n.get_ref().trim().to_string()),
            }
        };
    let base_link = frame_name(&robot.base_link, "base", "base_link")?;
    let tip_link = frame_name(&robot.tip_link, "gripper", "tip_link")?;
    let bodies = (0..=joints.len())
        .map(|k| Body {
            name: if k == 0 {
                base_link.clone()
            } else {
                format!("{}_link", joints[k - 1].name)
            },
            ..Body::default()
        })
        .collect();
    Ok(assemble_model(ModelParts {
        name: spec.name.get_ref().clone(),
        format: ModelFormat::Toml,
        world_from_base,
        joints,
        last_from_gripper: chain_tool,
        bodies,
        base_link,
        tip_link,
        dh_given: Some(table),
        display: DisplayUnits { length, angle },
    }))
}

/// Everything a [`Model`] is compiled from, whatever the file format.
pub(crate) struct ModelParts {
    pub name: String,
    pub format: ModelFormat,
    pub world_from_base: Pose,
    pub joints: Vec<Joint>,
    pub last_from_gripper: Pose,
    pub bodies: Vec<Body>,
    pub base_link: String,
    pub tip_link: String,
    pub dh_given: Option<DhTable>,
    pub display: DisplayUnits,
}

/// Finishes a model: the forward-kinematics kernel (the given D-H rows, else rows
/// converted from the chain, else the chain itself) and the closed-form classification.
pub(crate) fn assemble_model(p: ModelParts) -> Model {
    let kernel = match &p.dh_given {
        Some(t) => Kernel::Dh(t.clone()),
        None => match dh_from_chain(
            &p.world_from_base,
            &p.joints,
            &p.last_from_gripper,
            Convention::Standard,
            false,
        ) {
            Ok(c) => Kernel::Dh(c.table),
            Err(_) => Kernel::Chain,
        },
    };
    let mut locked = None;
    let (arm, six, redundant, arm_reason) = match p.joints.len() {
        4 => match ArmGeometry::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(g) => (Some(g), None, None, String::new()),
            Err(reason) => (None, None, None, reason),
        },
        5 => match LockedJoint::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(l) => {
                locked = Some(l);
                (None, None, None, String::new())
            }
            Err(reason) => (None, None, None, reason),
        },
        6 => match SixGeometry::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(g) => (None, Some(g), None, String::new()),
            Err(reason) => (None, None, None, reason),
        },
        7 => match RedundantJoint::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(r) => (None, None, Some(r), String::new()),
            Err(reason) => (None, None, None, reason),
        },
        n => (
            None,
            None,
            None,
            format!("it has {n} joints; the closed forms are for 4- to 7-joint arms"),
        ),
    };
    Model {
        name: p.name,
        format: p.format,
        world_from_base: p.world_from_base,
        joints: p.joints,
        last_from_gripper: p.last_from_gripper,
        bodies: p.bodies,
        base_link: p.base_link,
        tip_link: p.tip_link,
        kernel,
        dh_given: p.dh_given,
        arm,
        six,
        redundant,
        locked,
        arm_reason,
        display: p.display,
    }
}

/// An angle written in `unit`, in radians, reduced exactly to within one turn when it
/// is beyond one: degrees by `%` 360 (exact in floating point), radians by the exact
/// argument reduction of `sin` and `cos`. Angles within a turn are kept as written.
pub(crate) fn reduce_turn(x: f64, unit: AngleUnit) -> f64 {
    match unit {
        AngleUnit::Degree if x.abs() > 360.0 => (x % 360.0) * unit.to_si(),
        AngleUnit::Degree => x * unit.to_si(),
        AngleUnit::Radian if x.abs() > std::f64::consts::TAU => x.sin().atan2(x.cos()),
        AngleUnit::Radian => x,
    }
}

fn finite3(
    loc: &Locator,
    v: Option<&Spanned<[f64; 3]>>,
    what: &str,
) -> Result<[f64; 3], ModelError> {
    match v {
        None => Ok([0.0; 3]),
        Some(v) if v.get_ref().iter().all(|x| x.is_finite()) => Ok(*v.get_ref()),
        Some(v) => Err(loc.at(
            v.span(),
            format!("{what} must be three finite numbers, got {:?}", v.get_ref()),
        )),
    }
}
