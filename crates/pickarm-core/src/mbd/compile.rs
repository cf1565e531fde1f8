//! Model file -> [`Mechanism`]: checks, units to SI, errors located `file:line:column`.
use std::ops::Range;
use std::path::Path;

use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use toml::Spanned;

use super::build::{Draft, STANDARD_GRAVITY, Settings, draft_from_dh};
use super::function::MotionFunction;
use super::mechanism::{Freedom, Geometry, Joint, JointId, JointType, Mechanism, Motion, MotionType, Part, PartId};
use crate::expr::{DriveFunction, Expr, LintMode, SplineTables};
use crate::model::{
    AngleUnit, BUILTIN_NAMES, DisplayUnits, GeometrySpec, LengthUnit, MechanismFileSpec, MechanismSpec, Model,
    ModelError, SourcePos, builtin_source, load_model_str,
};
use crate::spatial::{Pose, rotation_from_rpy};

type V3 = Vector3<f64>;

struct Loc<'a> {
    file: &'a str,
    text: &'a str,
}

impl Loc<'_> {
    fn at(&self, span: Range<usize>, message: impl std::fmt::Display) -> ModelError {
        self.at_offset(span.start, message)
    }
    fn at_offset(&self, offset: usize, message: impl std::fmt::Display) -> ModelError {
        ModelError::Invalid {
            file: self.file.to_string(),
            pos: SourcePos::from_offset(self.text, offset),
            message: message.to_string(),
        }
    }
}

/// A built-in model name or a model-file path (what `--model` takes), compiled with its
/// mechanism: the file's `[mechanism]`, or the one generated from its D-H rows.
pub fn load_mechanism(name_or_path: &str) -> Result<Mechanism, ModelError> {
    if let Some(text) = builtin_source(name_or_path) {
        return load_mechanism_str(text, &format!("<builtin:{name_or_path}>"));
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        return Err(ModelError::UnknownModel { name: name_or_path.to_string(), builtins: BUILTIN_NAMES.join(", ") });
    }
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io { file: file.clone(), message: e.to_string() })?;
    load_mechanism_str(&text, &file)
}

/// Parses and compiles model-file text with its mechanism. The `[robot]` section is
/// optional here (a file may hold only a mechanism). `file` names the source in errors.
pub fn load_mechanism_str(text: &str, file: &str) -> Result<Mechanism, ModelError> {
    let spec = toml::from_str::<MechanismFileSpec>(text).map_err(|e| ModelError::Invalid {
        file: file.to_string(),
        pos: SourcePos::from_offset(text, e.span().map_or(0, |s| s.start)),
        message: e.message().trim().to_string(),
    })?;
    let robot = match spec.robot {
        Some(_) => Some(load_model_str(text, file)?),
        None => None,
    };
    compile_mechanism(&spec, robot, text, file)
}

/// Checks a mechanism spec and converts it to SI. `robot` is the file's compiled D-H
/// model, if any (it supplies joint limits by name, or the whole mechanism when
/// `[mechanism]` lists no parts). `text` and `file` place errors.
pub fn compile_mechanism(
    spec: &MechanismFileSpec,
    robot: Option<Model>,
    text: &str,
    file: &str,
) -> Result<Mechanism, ModelError> {
    let loc = Loc { file, text };
    let units = spec.units.get_ref();
    let length = LengthUnit::parse(units.length.get_ref())
        .ok_or_else(|| loc.at(units.length.span(), "unknown length unit (expected \"mm\" or \"m\")"))?;
    let angle = AngleUnit::parse(units.angle.get_ref())
        .ok_or_else(|| loc.at(units.angle.span(), "unknown angle unit (expected \"deg\" or \"rad\")"))?;
    let u = Units { ls: length.to_si(), as_: angle.to_si() };
    let empty = MechanismSpec {
        gravity: None,
        floor: None,
        parts: Vec::new(),
        markers: Vec::new(),
        joints: Vec::new(),
        motions: Vec::new(),
    };
    let mspec = spec.mechanism.as_ref().map_or(&empty, |m| m.get_ref());
    let from_dh = mspec.parts.is_empty();
    let mut draft = if from_dh {
        let Some(robot) = robot.as_ref() else {
            let span = spec.mechanism.as_ref().map_or(0..0, |m| m.span());
            return Err(loc.at(span, "no [[mechanism.parts]] and no [robot] to generate them from"));
        };
        if let Some(m) = mspec.markers.first().map(|m| m.span()).or(mspec.joints.first().map(|j| j.span())) {
            return Err(loc.at(m, "markers and joints need [[mechanism.parts]] (without parts the mechanism is generated from the robot)"));
        }
        draft_from_dh(robot)
    } else {
        let mut d = Draft::with_ground();
        compile_parts(&loc, mspec, u, &mut d)?;
        compile_markers(&loc, mspec, u, &mut d)?;
        compile_joints(&loc, mspec, u, robot.as_ref(), &mut d)?;
        d
    };
    let warnings = compile_motions(&loc, mspec, u, &mut draft)?;

    let gravity = match &mspec.gravity {
        None => V3::from(STANDARD_GRAVITY),
        Some(g) => V3::from(finite3(&loc, g, "gravity")?),
    };
    let floor = match &mspec.floor {
        None => None,
        Some(f) if f.get_ref().is_finite() => Some(f.get_ref() * u.ls),
        Some(f) => return Err(loc.at(f.span(), "floor must be a finite number")),
    };
    let sim = spec.simulation.as_ref().map(|s| s.get_ref());
    let end = match sim.and_then(|s| s.end.as_ref()) {
        None => 5.0,
        Some(e) if e.get_ref().is_finite() && *e.get_ref() > 0.0 => *e.get_ref(),
        Some(e) => return Err(loc.at(e.span(), format!("end must be a positive number of seconds, got {}", e.get_ref()))),
    };
    let steps = match sim.and_then(|s| s.steps.as_ref()) {
        None => 500,
        Some(n) if (1..=10_000_000).contains(n.get_ref()) => *n.get_ref() as usize,
        Some(n) => return Err(loc.at(n.span(), format!("steps must be 1 to 10000000, got {}", n.get_ref()))),
    };
    let outputs = match sim.and_then(|s| s.outputs.as_ref()) {
        None => None,
        Some(list) => {
            let mut ids = Vec::new();
            for name in list.get_ref() {
                let id = draft.marker_id(name.get_ref()).ok_or_else(|| {
                    loc.at(name.span(), format!("unknown output marker `{}`{}", name.get_ref(), suggest(name.get_ref(), draft.markers.iter().map(|m| m.0.as_str()))))
                })?;
                ids.push(id);
            }
            Some(ids)
        }
    };
    Ok(draft.finish(Settings {
        name: spec.name.get_ref().clone(),
        gravity,
        floor,
        end,
        steps,
        outputs,
        display: DisplayUnits { length, angle },
        robot,
        from_dh,
        warnings,
    }))
}

#[derive(Clone, Copy)]
struct Units {
    ls: f64,
    as_: f64,
}

fn suggest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> String {
    let all: Vec<&str> = candidates.collect();
    if all.is_empty() {
        return String::new();
    }
    let near: Vec<&str> = all.iter().copied().filter(|c| c.contains(name) || name.contains(*c)).collect();
    let shown = if near.is_empty() { &all } else { &near };
    let list: Vec<&str> = shown.iter().copied().take(8).collect();
    format!(" (known: {})", list.join(", "))
}

fn finite3(loc: &Loc, v: &Spanned<[f64; 3]>, what: &str) -> Result<[f64; 3], ModelError> {
    if v.get_ref().iter().all(|x| x.is_finite()) {
        Ok(*v.get_ref())
    } else {
        Err(loc.at(v.span(), format!("{what} must be three finite numbers")))
    }
}

fn point(loc: &Loc, v: &Spanned<[f64; 3]>, what: &str, u: Units) -> Result<V3, ModelError> {
    Ok(V3::from(finite3(loc, v, what)?) * u.ls)
}

fn positive(loc: &Loc, v: &Spanned<f64>, what: &str, scale: f64, allow_zero: bool) -> Result<f64, ModelError> {
    let x = *v.get_ref();
    if x.is_finite() && (x > 0.0 || (allow_zero && x == 0.0)) {
        Ok(x * scale)
    } else {
        let need = if allow_zero { "zero or positive" } else { "positive" };
        Err(loc.at(v.span(), format!("{what} must be a {need} finite number, got {x}")))
    }
}

fn compile_geometry(loc: &Loc, g: &Spanned<GeometrySpec>, part: &str, u: Units) -> Result<Geometry, ModelError> {
    let spec = g.get_ref();
    match (&spec.cylinder, &spec.cuboid) {
        (Some(c), None) => {
            let c = c.get_ref();
            let from = point(loc, &c.from, &format!("part `{part}`: cylinder from"), u)?;
            let to = point(loc, &c.to, &format!("part `{part}`: cylinder to"), u)?;
            if (to - from).norm() == 0.0 {
                return Err(loc.at(c.to.span(), format!("part `{part}`: cylinder has zero length")));
            }
            let radius = positive(loc, &c.radius, &format!("part `{part}`: radius"), u.ls, false)?;
            let inner_radius = match &c.inner_radius {
                None => 0.0,
                Some(r) => {
                    let ri = positive(loc, r, &format!("part `{part}`: inner_radius"), u.ls, true)?;
                    if ri >= radius {
                        return Err(loc.at(r.span(), format!("part `{part}`: inner_radius must be below radius")));
                    }
                    ri
                }
            };
            Ok(Geometry::Cylinder { from, to, radius, inner_radius })
        }
        (None, Some(b)) => {
            let b = b.get_ref();
            let center = point(loc, &b.center, &format!("part `{part}`: box center"), u)?;
            let size = finite3(loc, &b.size, &format!("part `{part}`: box size"))?;
            if size.iter().any(|s| *s <= 0.0) {
                return Err(loc.at(b.size.span(), format!("part `{part}`: box size must be positive")));
            }
            let rpy = match &b.rpy {
                None => [0.0; 3],
                Some(r) => finite3(loc, r, &format!("part `{part}`: box rpy"))?.map(|x| x * u.as_),
            };
            Ok(Geometry::Cuboid { center, size: V3::from(size) * u.ls, rotation: rotation_from_rpy(rpy) })
        }
        _ => Err(loc.at(g.span(), format!("part `{part}`: geometry needs exactly one of `cylinder` or `box`"))),
    }
}

fn compile_parts(loc: &Loc, m: &MechanismSpec, u: Units, d: &mut Draft) -> Result<(), ModelError> {
    for ps in &m.parts {
        let p = ps.get_ref();
        let name = p.name.get_ref().trim().to_string();
        if name.is_empty() || name == "ground" {
            return Err(loc.at(p.name.span(), "part name must be non-empty and not `ground` (ground exists implicitly)"));
        }
        if d.parts.iter().any(|q| q.name == name) {
            return Err(loc.at(p.name.span(), format!("duplicate part name `{name}`")));
        }
        let geometry = p.geometry.as_ref().map(|g| compile_geometry(loc, g, &name, u)).transpose()?;
        let (mass, cm, inertia) = if let Some(rho) = &p.density {
            let rho = positive(loc, rho, &format!("part `{name}`: density"), 1.0, false)?;
            let Some(g) = &geometry else {
                return Err(loc.at(ps.span(), format!("part `{name}`: density needs a geometry")));
            };
            for (given, field) in [(p.mass.is_some(), "mass"), (p.cm.is_some(), "cm"), (p.inertia.is_some(), "inertia")] {
                if given {
                    return Err(loc.at(ps.span(), format!("part `{name}`: `{field}` conflicts with `density` (which computes it from the geometry)")));
                }
            }
            let mp = g.mass_properties(rho);
            (Some(mp.mass), mp.cm, mp.inertia)
        } else {
            let mass = p.mass.as_ref().map(|x| positive(loc, x, &format!("part `{name}`: mass"), 1.0, true)).transpose()?;
            let cm = match (&p.cm, &geometry) {
                (Some(c), _) => point(loc, c, &format!("part `{name}`: cm"), u)?,
                (None, Some(g)) => g.centroid(),
                (None, None) => {
                    let own: Vec<V3> = m
                        .markers
                        .iter()
                        .filter(|mk| mk.get_ref().part.get_ref() == &name)
                        .filter_map(|mk| mk.get_ref().position.as_ref().map(|x| V3::from(*x.get_ref()) * u.ls))
                        .collect();
                    if own.is_empty() { V3::zeros() } else { own.iter().sum::<V3>() / own.len() as f64 }
                }
            };
            let inertia = match &p.inertia {
                None => Matrix3::zeros(),
                Some(i) => {
                    let v = *i.get_ref();
                    let s = u.ls * u.ls;
                    let t = Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]) * s;
                    let ok = v.iter().all(|x| x.is_finite())
                        && SymmetricEigen::new(t).eigenvalues.iter().all(|e| *e >= -1e-12 * t.trace().abs().max(1e-300));
                    if !ok {
                        return Err(loc.at(i.span(), format!("part `{name}`: inertia must be finite and positive semi-definite")));
                    }
                    t
                }
            };
            (mass, cm, inertia)
        };
        d.parts.push(Part { name, mass, cm, inertia, geometry });
    }
    Ok(())
}

fn compile_markers(loc: &Loc, m: &MechanismSpec, u: Units, d: &mut Draft) -> Result<(), ModelError> {
    for ms in &m.markers {
        let mk = ms.get_ref();
        let name = mk.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(loc.at(mk.name.span(), "marker name is empty"));
        }
        if d.marker_id(&name).is_some() {
            return Err(loc.at(mk.name.span(), format!("duplicate marker name `{name}`")));
        }
        let part = d.parts.iter().position(|p| &p.name == mk.part.get_ref()).map(PartId).ok_or_else(|| {
            loc.at(mk.part.span(), format!("marker `{name}`: unknown part `{}`{}", mk.part.get_ref(), suggest(mk.part.get_ref(), d.parts.iter().map(|p| p.name.as_str()))))
        })?;
        let pos = mk.position.as_ref().map(|p| point(loc, p, &format!("marker `{name}`: position"), u)).transpose()?.unwrap_or_default();
        let rpy = match &mk.rpy {
            None => [0.0; 3],
            Some(r) => finite3(loc, r, &format!("marker `{name}`: rpy"))?.map(|x| x * u.as_),
        };
        d.markers.push((name, part, Pose::new(rotation_from_rpy(rpy), pos)));
    }
    Ok(())
}

fn compile_joints(loc: &Loc, m: &MechanismSpec, u: Units, robot: Option<&Model>, d: &mut Draft) -> Result<(), ModelError> {
    for js in &m.joints {
        let j = js.get_ref();
        let name = j.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(loc.at(j.name.span(), "joint name is empty"));
        }
        if d.joints.iter().any(|x| x.name == name) {
            return Err(loc.at(j.name.span(), format!("duplicate joint name `{name}`")));
        }
        let kind = JointType::parse(j.kind.get_ref()).ok_or_else(|| {
            let all: Vec<&str> = JointType::ALL.iter().map(|t| t.name()).collect();
            loc.at(j.kind.span(), format!("joint `{name}`: unknown type `{}` (expected one of {})", j.kind.get_ref(), all.join(", ")))
        })?;
        let marker = |s: &Spanned<String>| {
            d.marker_id(s.get_ref()).ok_or_else(|| {
                loc.at(s.span(), format!("joint `{name}`: unknown marker `{}`{}", s.get_ref(), suggest(s.get_ref(), d.markers.iter().map(|m| m.0.as_str()))))
            })
        };
        let (i, jm) = (marker(&j.i)?, marker(&j.j)?);
        if d.markers[i.0].1 == d.markers[jm.0].1 {
            return Err(loc.at(j.j.span(), format!("joint `{name}`: markers `{}` and `{}` are on the same part", j.i.get_ref(), j.j.get_ref())));
        }
        let freedom = kind.natural_freedom();
        let scale = match freedom {
            Some(Freedom::Translational) => u.ls,
            _ => u.as_,
        };
        let limits = match (&j.limits, freedom) {
            (Some(l), Some(_)) => {
                let [lo, hi] = *l.get_ref();
                if lo.is_nan() || hi.is_nan() || lo > hi {
                    return Err(loc.at(l.span(), format!("joint `{name}`: limits must be [lower, upper] with lower <= upper")));
                }
                [lo * scale, hi * scale]
            }
            (Some(l), None) => return Err(loc.at(l.span(), format!("joint `{name}`: a {} joint has no scalar displacement to limit", kind.name()))),
            (None, _) => robot
                .and_then(|r| r.joint_index(&name).map(|k| &r.joints()[k]))
                .filter(|rj| {
                    let rk = match rj.kind() {
                        crate::model::JointKind::Revolute => Freedom::Rotational,
                        crate::model::JointKind::Prismatic => Freedom::Translational,
                    };
                    Some(rk) == freedom
                })
                .map_or([f64::NEG_INFINITY, f64::INFINITY], |rj| rj.limits()),
        };
        d.joints.push(Joint { name, kind, i, j: jm, freedom, limits });
    }
    Ok(())
}

/// Byte offset in the file of byte `inner` of a TOML string value at `span`, when the
/// string is written without escapes (else the start of the value).
fn string_offset(text: &str, span: &Range<usize>, value: &str, inner: usize) -> usize {
    let raw = text.get(span.clone()).unwrap_or("");
    for q in ["\"\"\"", "'''", "\"", "'"] {
        if raw.len() >= 2 * q.len() && raw.starts_with(q) && &raw[q.len()..raw.len() - q.len()] == value {
            return span.start + q.len() + inner;
        }
    }
    span.start
}

fn compile_motions(loc: &Loc, m: &MechanismSpec, u: Units, d: &mut Draft) -> Result<Vec<String>, ModelError> {
    let mut warnings = Vec::new();
    for ms in &m.motions {
        let mo = ms.get_ref();
        let jname = mo.joint.get_ref();
        let joint = d.joints.iter().position(|j| &j.name == jname).map(JointId).ok_or_else(|| {
            loc.at(mo.joint.span(), format!("motion: unknown joint `{jname}`{}", suggest(jname, d.joints.iter().map(|j| j.name.as_str()))))
        })?;
        let name = mo.name.as_ref().map_or_else(|| format!("{jname}_motion"), |n| n.get_ref().trim().to_string());
        if d.motions.iter().any(|x| x.name == name || x.joint == joint) {
            return Err(loc.at(ms.span(), format!("motion `{name}`: joint `{jname}` already has a motion (or the name is taken)")));
        }
        let kind = match mo.kind.as_ref().map(|k| k.get_ref().as_str()) {
            None | Some("displacement") => MotionType::Displacement,
            Some("velocity") => MotionType::Velocity,
            Some("acceleration") => MotionType::Acceleration,
            Some(other) => {
                return Err(loc.at(mo.kind.as_ref().map_or(0..0, |k| k.span()), format!("motion `{name}`: unknown type `{other}` (expected displacement, velocity or acceleration)")));
            }
        };
        let jt = d.joints[joint.0].kind;
        let freedom = match (jt, mo.freedom.as_ref().map(|f| (f.get_ref().as_str(), f.span()))) {
            (JointType::Revolute, None | Some(("rotational", _))) => Freedom::Rotational,
            (JointType::Translational, None | Some(("translational", _))) => Freedom::Translational,
            (JointType::Cylindrical, None | Some(("rotational", _))) => Freedom::Rotational,
            (JointType::Cylindrical, Some(("translational", _))) => Freedom::Translational,
            (_, Some((f, span))) if f != "rotational" && f != "translational" => {
                return Err(loc.at(span, format!("motion `{name}`: freedom must be \"rotational\" or \"translational\", got `{f}`")));
            }
            _ => {
                return Err(loc.at(ms.span(), format!("motion `{name}`: a {} joint cannot take this motion (motions drive the rotation of revolute and cylindrical joints or the translation of translational and cylindrical joints)", jt.name())));
            }
        };
        d.joints[joint.0].freedom = Some(freedom);
        let src = mo.function.get_ref();
        let span = mo.function.span();
        let expr = Expr::parse(src).map_err(|e| loc.at_offset(string_offset(loc.text, &span, src, e.span().start), format!("motion `{name}`: {e}")))?;
        let lint = match freedom {
            Freedom::Rotational if kind == MotionType::Displacement => LintMode::Revolute,
            _ => LintMode::Translational,
        };
        for w in expr.lint(lint) {
            let at = SourcePos::from_offset(loc.text, string_offset(loc.text, &span, src, w.span.start));
            warnings.push(format!("{}:{}:{}: warning: motion `{name}`: {}", loc.file, at.line, at.column, w.message));
        }
        let compiled = DriveFunction::new(&expr, SplineTables::empty())
            .map_err(|e| loc.at_offset(string_offset(loc.text, &span, src, e.span().map_or(0, |s| s.start)), format!("motion `{name}`: {e}")))?;
        let scale = match freedom {
            Freedom::Rotational => 1.0,
            Freedom::Translational => u.ls,
        };
        let unit = match freedom {
            Freedom::Rotational => u.as_,
            Freedom::Translational => u.ls,
        };
        let initial = mo.initial.as_ref().map(|x| finite(loc, x, &name, "initial", unit)).transpose()?;
        let initial_velocity = mo.initial_velocity.as_ref().map(|x| finite(loc, x, &name, "initial_velocity", unit)).transpose()?.unwrap_or(0.0);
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

fn finite(loc: &Loc, v: &Spanned<f64>, motion: &str, what: &str, scale: f64) -> Result<f64, ModelError> {
    if v.get_ref().is_finite() {
        Ok(v.get_ref() * scale)
    } else {
        Err(loc.at(v.span(), format!("motion `{motion}`: {what} must be a finite number")))
    }
}
