//! Model file -> [`Mechanism`]: checks, units to SI, errors located `file:line:column`.
use std::ops::Range;

use nalgebra::Vector3;
use toml::Spanned;

use super::build::{Draft, STANDARD_GRAVITY, Settings, draft_from_model};
use super::compile_parts;
use super::compile_values::{Loc, Units, finite3, suggest};
use super::element::{Freedom, JointId, JointType, MarkerId, Motion, MotionType};
use super::function::MotionFunction;
use super::mechanism::{
    DEFAULT_END_TIME, DEFAULT_STEPS, LoadedMechanism, Mechanism, SimulationSettings,
};
use crate::expr::{DriveFunction, Expr, LintMode, SplineTables};
use crate::model::{
    DisplayUnits, MechanismSpec, Model, ModelError, ModelSpec, MotionSpec, SimulationSpec,
    SourcePos, UrdfOptions, check_toml_options, compile, compile_units, load_urdf_str, parse_spec,
    resolve_model_source,
};

type V3 = Vector3<f64>;

/// A built-in model name or a model-file path (what `--model` takes), compiled with its
/// mechanism: the file's `[mechanism]`, or the one generated from its robot chain. The
/// mechanism only: [`LoadedMechanism::load`] also gives the file's `[simulation]`
/// settings and the load warnings.
pub fn load_mechanism(name_or_path: &str) -> Result<Mechanism, ModelError> {
    load_mechanism_with(name_or_path, &UrdfOptions::default())
}

/// [`load_mechanism`] with the URDF chain options; a URDF model's mechanism is generated
/// from its chain (parts with the URDF's inertials). The mechanism only (see
/// [`LoadedMechanism::load`]).
pub fn load_mechanism_with(
    name_or_path: &str,
    options: &UrdfOptions,
) -> Result<Mechanism, ModelError> {
    Ok(load(name_or_path, options)?.mechanism)
}

/// Parses and compiles model-file text with its mechanism. The `[robot]` section is
/// optional here (a file may hold only a mechanism). `file` names the source in errors.
/// The mechanism only (see [`LoadedMechanism::parse`]).
pub fn load_mechanism_str(text: &str, file: &str) -> Result<Mechanism, ModelError> {
    Ok(parse(text, file)?.mechanism)
}

/// [`LoadedMechanism::load`].
pub(super) fn load(
    name_or_path: &str,
    options: &UrdfOptions,
) -> Result<LoadedMechanism, ModelError> {
    let source = resolve_model_source(name_or_path)?;
    check_toml_options(&source, options)?;
    if source.urdf {
        let (model, warnings) =
            load_urdf_str(&source.text, &source.file, source.dir.as_deref(), options)?;
        let mechanism = super::build::mechanism_from_model(&model);
        return Ok(LoadedMechanism {
            settings: SimulationSettings::defaults(&mechanism),
            mechanism,
            warnings,
        });
    }
    parse(&source.text, &source.file)
}

/// [`LoadedMechanism::parse`].
pub(super) fn parse(text: &str, file: &str) -> Result<LoadedMechanism, ModelError> {
    let spec = parse_spec(text, file)?;
    let robot = match spec.robot {
        Some(_) => Some(compile(&spec, text, file)?),
        None => None,
    };
    compile_mechanism(&spec, robot, text, file)
}

/// Checks a mechanism spec and converts it to SI. `robot` is the file's compiled D-H
/// model, if any (it supplies joint limits by name, or the whole mechanism when
/// `[mechanism]` lists no parts). `text` and `file` place errors. Returns the
/// mechanism with the `[simulation]` settings and the load warnings.
pub fn compile_mechanism(
    spec: &ModelSpec,
    robot: Option<Model>,
    text: &str,
    file: &str,
) -> Result<LoadedMechanism, ModelError> {
    let loc = Loc { file, text };
    let DisplayUnits { length, angle } = compile_units(spec, &loc)?;
    let u = Units {
        ls: length.to_si(),
        as_: angle.to_si(),
    };
    let empty = MechanismSpec {
        gravity: None,
        floor: None,
        parts: Vec::new(),
        markers: Vec::new(),
        joints: Vec::new(),
        motions: Vec::new(),
    };
    let mspec = spec.mechanism.as_ref().map_or(&empty, |m| m.get_ref());
    let generated = mspec.parts.is_empty();
    let (mut draft, mut warnings) = if generated {
        generate_draft(&loc, spec, mspec, robot.as_ref())?
    } else {
        (
            compile_declared_draft(&loc, mspec, u, robot.as_ref())?,
            Vec::new(),
        )
    };
    warnings.extend(compile_motions(&loc, mspec, u, &mut draft)?);

    let gravity = compile_gravity(&loc, mspec)?;
    let floor = compile_floor(&loc, mspec, u)?;
    let sim = spec.simulation.as_ref().map(|s| s.get_ref());
    let end = compile_end_time(&loc, sim)?;
    let steps = compile_steps(&loc, sim)?;
    let outputs = compile_outputs(&loc, sim, &draft)?;
    let mechanism = draft.finish(Settings {
        name: spec.name.get_ref().clone(),
        gravity,
        floor,
        display: DisplayUnits { length, angle },
        robot,
        generated,
    });
    let outputs = outputs.unwrap_or_else(|| mechanism.default_outputs());
    warnings.extend(declared_joint_gaps(&mechanism));
    Ok(LoadedMechanism {
        mechanism,
        settings: SimulationSettings {
            end,
            steps,
            outputs,
        },
        warnings,
    })
}

/// A `[mechanism]` without parts is generated from the robot chain, so it needs a
/// `[robot]` and may declare no markers or joints (they would have no parts to sit on).
/// Returns the draft with the generation warnings.
fn generate_draft(
    loc: &Loc,
    spec: &ModelSpec,
    mspec: &MechanismSpec,
    robot: Option<&Model>,
) -> Result<(Draft, Vec<String>), ModelError> {
    let Some(robot) = robot else {
        let span = spec.mechanism.as_ref().map_or(0..0, |m| m.span());
        return Err(loc.at(
            span,
            "no [[mechanism.parts]] and no [robot] to generate them from",
        ));
    };
    if let Some(m) = mspec
        .markers
        .first()
        .map(|m| m.span())
        .or(mspec.joints.first().map(|j| j.span()))
    {
        return Err(loc.at(m, "markers and joints need [[mechanism.parts]] (without parts the mechanism is generated from the robot)"));
    }
    Ok(draft_from_model(robot))
}

/// The declared parts, then markers (which name parts), then joints (which name markers).
fn compile_declared_draft(
    loc: &Loc,
    mspec: &MechanismSpec,
    u: Units,
    robot: Option<&Model>,
) -> Result<Draft, ModelError> {
    let mut d = Draft::with_ground();
    compile_parts::compile_parts(loc, mspec, u, &mut d)?;
    compile_parts::compile_markers(loc, mspec, u, &mut d)?;
    compile_parts::compile_joints(loc, mspec, u, robot, &mut d)?;
    Ok(d)
}

/// `gravity`, taken as SI (not scaled by the file's length unit); standard gravity when
/// absent.
fn compile_gravity(loc: &Loc, mspec: &MechanismSpec) -> Result<V3, ModelError> {
    Ok(match &mspec.gravity {
        None => V3::from(STANDARD_GRAVITY),
        Some(g) => V3::from(finite3(loc, g, "gravity")?),
    })
}

/// `floor`, a height in the file's length unit; none when absent.
fn compile_floor(loc: &Loc, mspec: &MechanismSpec, u: Units) -> Result<Option<f64>, ModelError> {
    Ok(match &mspec.floor {
        None => None,
        Some(f) if f.get_ref().is_finite() => Some(f.get_ref() * u.ls),
        Some(f) => return Err(loc.at(f.span(), "floor must be a finite number")),
    })
}

/// `[simulation] end`: positive seconds, at most the end-time limit.
fn compile_end_time(loc: &Loc, sim: Option<&SimulationSpec>) -> Result<f64, ModelError> {
    Ok(match sim.and_then(|s| s.end.as_ref()) {
        None => DEFAULT_END_TIME,
        Some(e) if e.get_ref().is_finite() && *e.get_ref() > crate::limits::MAX_END_TIME => {
            return Err(loc.at(
                e.span(),
                crate::limits::exceeded(
                    "the end time",
                    format!("{:e} s", e.get_ref()),
                    format!("{:e} s", crate::limits::MAX_END_TIME),
                ),
            ));
        }
        Some(e) if e.get_ref().is_finite() && *e.get_ref() > 0.0 => *e.get_ref(),
        Some(e) => {
            return Err(loc.at(
                e.span(),
                format!(
                    "end must be a positive number of seconds, got {}",
                    e.get_ref()
                ),
            ));
        }
    })
}

/// `[simulation] steps`: 1 to the step limit.
fn compile_steps(loc: &Loc, sim: Option<&SimulationSpec>) -> Result<usize, ModelError> {
    Ok(match sim.and_then(|s| s.steps.as_ref()) {
        None => DEFAULT_STEPS,
        // `numbers::opt_steps` has held the value to 1..=MAX_STEPS already.
        Some(n) if (1..=crate::limits::MAX_STEPS as i64).contains(n.get_ref()) => {
            *n.get_ref() as usize
        }
        Some(n) => {
            return Err(loc.at(
                n.span(),
                format!(
                    "steps must be 1 to {}, got {}",
                    crate::limits::MAX_STEPS,
                    n.get_ref()
                ),
            ));
        }
    })
}

/// `[simulation] outputs`: marker names resolved to ids; none when absent (the
/// mechanism's default outputs are taken once it is finished).
fn compile_outputs(
    loc: &Loc,
    sim: Option<&SimulationSpec>,
    draft: &Draft,
) -> Result<Option<Vec<MarkerId>>, ModelError> {
    let Some(list) = sim.and_then(|s| s.outputs.as_ref()) else {
        return Ok(None);
    };
    let mut ids = Vec::new();
    for name in list.get_ref() {
        let id = draft.marker_id(name.get_ref()).ok_or_else(|| {
            loc.at(
                name.span(),
                format!(
                    "unknown output marker `{}`{}",
                    name.get_ref(),
                    suggest(name.get_ref(), draft.markers.iter().map(|m| m.0.as_str()))
                ),
            )
        })?;
        ids.push(id);
    }
    Ok(Some(ids))
}

/// Byte offset in the file of byte `inner` of a TOML string value at `span`, when the
/// string is written without escapes (else the start of the value).
fn string_offset(text: &str, span: &Range<usize>, value: &str, inner: usize) -> usize {
    let raw = text.get(span.clone()).unwrap_or("");
    for q in ["\"\"\"", "'''", "\"", "'"] {
        if raw.len() >= 2 * q.len()
            && raw.starts_with(q)
            && &raw[q.len()..raw.len() - q.len()] == value
        {
            return span.start + q.len() + inner;
        }
    }
    span.start
}

/// Each `[[mechanism.motions]]` entry, in file order: its joint, name, type and freedom,
/// then its function and initial values. Returns the function lint warnings.
fn compile_motions(
    loc: &Loc,
    m: &MechanismSpec,
    u: Units,
    d: &mut Draft,
) -> Result<Vec<String>, ModelError> {
    let mut warnings = Vec::new();
    for ms in &m.motions {
        let mo = ms.get_ref();
        let jname = mo.joint.get_ref();
        let joint = motion_joint(loc, mo, d)?;
        let name = mo.name.as_ref().map_or_else(
            || format!("{jname}_motion"),
            |n| n.get_ref().trim().to_string(),
        );
        if d.motions.iter().any(|x| x.name == name || x.joint == joint) {
            return Err(loc.at(
                ms.span(),
                format!(
                    "motion `{name}`: joint `{jname}` already has a motion (or the name is taken)"
                ),
            ));
        }
        let kind = motion_type(loc, mo, &name)?;
        let freedom = motion_freedom(loc, ms, &name, d.joints[joint.0].kind)?;
        d.joints[joint.0].freedom = Some(freedom);
        let src = mo.function.get_ref();
        let compiled = compile_motion_function(loc, mo, &name, kind, freedom, &mut warnings)?;
        let scale = match freedom {
            Freedom::Rotational => 1.0,
            Freedom::Translational => u.ls,
        };
        let unit = match freedom {
            Freedom::Rotational => u.as_,
            Freedom::Translational => u.ls,
        };
        let initial = mo
            .initial
            .as_ref()
            .map(|x| finite(loc, x, &name, "initial", unit))
            .transpose()?;
        let initial_velocity = mo
            .initial_velocity
            .as_ref()
            .map(|x| finite(loc, x, &name, "initial_velocity", unit))
            .transpose()?
            .unwrap_or(0.0);
        d.motions.push(Motion {
            name,
            joint,
            kind,
            freedom,
            function: MotionFunction::new(src.clone(), scale, std::sync::Arc::new(compiled)),
            initial,
            initial_velocity,
        });
    }
    Ok(warnings)
}

/// The joint a motion drives, by name among the joints compiled so far.
fn motion_joint(loc: &Loc, mo: &MotionSpec, d: &Draft) -> Result<JointId, ModelError> {
    let jname = mo.joint.get_ref();
    d.joints
        .iter()
        .position(|j| &j.name == jname)
        .map(JointId)
        .ok_or_else(|| {
            loc.at(
                mo.joint.span(),
                format!(
                    "motion: unknown joint `{jname}`{}",
                    suggest(jname, d.joints.iter().map(|j| j.name.as_str()))
                ),
            )
        })
}

/// The motion's `type`: displacement when absent.
fn motion_type(loc: &Loc, mo: &MotionSpec, name: &str) -> Result<MotionType, ModelError> {
    match mo.kind.as_ref().map(|k| k.get_ref().as_str()) {
        None | Some("displacement") => Ok(MotionType::Displacement),
        Some("velocity") => Ok(MotionType::Velocity),
        Some("acceleration") => Ok(MotionType::Acceleration),
        Some(other) => Err(loc.at(mo.kind.as_ref().map_or(0..0, |k| k.span()), format!("motion `{name}`: unknown type `{other}` (expected displacement, velocity or acceleration)"))),
    }
}

/// Which freedom of the joint the motion drives: the joint's own one, or the one named
/// by `freedom` on a cylindrical joint (which has both).
fn motion_freedom(
    loc: &Loc,
    ms: &Spanned<MotionSpec>,
    name: &str,
    jt: JointType,
) -> Result<Freedom, ModelError> {
    let mo = ms.get_ref();
    match (
        jt,
        mo.freedom
            .as_ref()
            .map(|f| (f.get_ref().as_str(), f.span())),
    ) {
        (JointType::Revolute, None | Some(("rotational", _))) => Ok(Freedom::Rotational),
        (JointType::Translational, None | Some(("translational", _))) => {
            Ok(Freedom::Translational)
        }
        (JointType::Cylindrical, None | Some(("rotational", _))) => Ok(Freedom::Rotational),
        (JointType::Cylindrical, Some(("translational", _))) => Ok(Freedom::Translational),
        (_, Some((f, span))) if f != "rotational" && f != "translational" => {
            Err(loc.at(span, format!("motion `{name}`: freedom must be \"rotational\" or \"translational\", got `{f}`")))
        }
        _ => Err(loc.at(ms.span(), format!("motion `{name}`: a {} joint cannot take this motion (motions drive the rotation of revolute and cylindrical joints or the translation of translational and cylindrical joints)", jt.name()))),
    }
}

/// Parses, lints and compiles the motion's function of `time`; errors and lint
/// warnings point into the string value (see [`string_offset`]). The lint mode follows
/// what the function gives: an angle for a rotational displacement, else a plain value.
fn compile_motion_function(
    loc: &Loc,
    mo: &MotionSpec,
    name: &str,
    kind: MotionType,
    freedom: Freedom,
    warnings: &mut Vec<String>,
) -> Result<DriveFunction, ModelError> {
    let src = mo.function.get_ref();
    let span = mo.function.span();
    let expr = Expr::parse(src).map_err(|e| {
        loc.at_offset(
            string_offset(loc.text, &span, src, e.span().start),
            format!("motion `{name}`: {e}"),
        )
    })?;
    let lint = match freedom {
        Freedom::Rotational if kind == MotionType::Displacement => LintMode::Revolute,
        _ => LintMode::Translational,
    };
    for w in expr.lint(lint) {
        let at =
            SourcePos::from_offset(loc.text, string_offset(loc.text, &span, src, w.span.start));
        warnings.push(format!(
            "{}:{}:{}: motion `{name}`: {}",
            loc.file, at.line, at.column, w.message
        ));
    }
    DriveFunction::new(&expr, SplineTables::empty()).map_err(|e| {
        loc.at_offset(
            string_offset(loc.text, &span, src, e.span().map_or(0, |s| s.start)),
            format!("motion `{name}`: {e}"),
        )
    })
}

fn finite(
    loc: &Loc,
    v: &Spanned<f64>,
    motion: &str,
    what: &str,
    scale: f64,
) -> Result<f64, ModelError> {
    if v.get_ref().is_finite() {
        Ok(v.get_ref() * scale)
    } else {
        Err(loc.at(
            v.span(),
            format!("motion `{motion}`: {what} must be a finite number"),
        ))
    }
}

/// Joints whose markers do not meet where they are declared: the origins of a fixed,
/// revolute, spherical or universal joint apart, or a translational or cylindrical
/// joint's origins off its axis (by more than 1 um, or 1 mrad between the axes of a
/// fixed, revolute, cylindrical or translational joint). Assembly closes such gaps by
/// moving parts, so the model that runs is not the one written: each gap is a warning.
pub(crate) fn declared_joint_gaps(mech: &Mechanism) -> Vec<String> {
    let unit = mech.display_units().length;
    let mut out = Vec::new();
    for j in mech.joints() {
        let pi = mech.declared_marker_pose(j.i());
        let pj = mech.declared_marker_pose(j.j());
        let d = pi.translation - pj.translation;
        let zj = pj.rotation.column(2).into_owned();
        let zi = pi.rotation.column(2).into_owned();
        let gap = match j.kind() {
            JointType::Translational | JointType::Cylindrical => (d - zj * zj.dot(&d)).norm(),
            JointType::Planar => zj.dot(&d).abs(),
            _ => d.norm(),
        };
        let tilt = match j.kind() {
            JointType::Fixed
            | JointType::Revolute
            | JointType::Cylindrical
            | JointType::Translational => zi.cross(&zj).norm().asin(),
            _ => 0.0,
        };
        let marker = |id| mech.marker(id).name().to_string();
        if gap > 1e-6 {
            out.push(format!(
                "joint `{}`: markers `{}` and `{}` are {:.3} {} apart as declared; assembly moves the parts to close the gap, so the parts do not start where the file puts them",
                j.name(),
                marker(j.i()),
                marker(j.j()),
                gap * unit.from_si(),
                unit.symbol()
            ));
        }
        if tilt > 1e-3 {
            out.push(format!(
                "joint `{}`: the z axes of markers `{}` and `{}` are {:.3} deg apart as declared; assembly turns the parts to align them",
                j.name(),
                marker(j.i()),
                marker(j.j()),
                tilt.to_degrees()
            ));
        }
    }
    out
}

impl LoadedMechanism {
    /// A built-in model name or a model-file path (TOML or URDF), with the URDF chain
    /// options; see [`load_mechanism_with`](super::load_mechanism_with).
    pub fn load(name_or_path: &str, options: &UrdfOptions) -> Result<Self, ModelError> {
        load(name_or_path, options)
    }

    /// Parses and compiles model-file text (`file` names it in errors); see
    /// [`load_mechanism_str`](super::load_mechanism_str).
    pub fn parse(text: &str, file: &str) -> Result<Self, ModelError> {
        parse(text, file)
    }
}
