//! Parts, markers and joints of a `[mechanism]` section: checks and conversion to SI.
use nalgebra::{Matrix3, Vector3};
use toml::Spanned;

use super::build::Draft;
use super::compile_values::{Loc, Units, finite3, point, positive, suggest};
use super::element::{Freedom, Joint, JointType, MarkerId, MassOrigin, Part, PartId};
use crate::model::{GeometrySpec, MechanismJointSpec, MechanismSpec, Model, ModelError, PartSpec};
use crate::shape::Shape;
use crate::spatial::{Pose, rotation_from_rpy};

type V3 = Vector3<f64>;

fn compile_geometry(
    loc: &Loc,
    g: &Spanned<GeometrySpec>,
    part: &str,
    u: Units,
) -> Result<Shape, ModelError> {
    let spec = g.get_ref();
    match (&spec.cylinder, &spec.cuboid) {
        (Some(c), None) => {
            let c = c.get_ref();
            let from = point(loc, &c.from, &format!("part `{part}`: cylinder from"), u)?;
            let to = point(loc, &c.to, &format!("part `{part}`: cylinder to"), u)?;
            if (to - from).norm() == 0.0 {
                return Err(loc.at(
                    c.to.span(),
                    format!("part `{part}`: cylinder has zero length"),
                ));
            }
            let radius = positive(
                loc,
                &c.radius,
                &format!("part `{part}`: radius"),
                u.ls,
                false,
            )?;
            let inner_radius = match &c.inner_radius {
                None => 0.0,
                Some(r) => {
                    let ri = positive(loc, r, &format!("part `{part}`: inner_radius"), u.ls, true)?;
                    if ri >= radius {
                        return Err(loc.at(
                            r.span(),
                            format!("part `{part}`: inner_radius must be below radius"),
                        ));
                    }
                    ri
                }
            };
            Ok(Shape::Cylinder {
                from,
                to,
                radius,
                inner_radius,
            })
        }
        (None, Some(b)) => {
            let b = b.get_ref();
            let center = point(loc, &b.center, &format!("part `{part}`: box center"), u)?;
            let size = finite3(loc, &b.size, &format!("part `{part}`: box size"))?;
            if size.iter().any(|s| *s <= 0.0) {
                return Err(loc.at(
                    b.size.span(),
                    format!("part `{part}`: box size must be positive"),
                ));
            }
            let rpy = match &b.rpy {
                None => [0.0; 3],
                Some(r) => finite3(loc, r, &format!("part `{part}`: box rpy"))?.map(|x| x * u.as_),
            };
            Ok(Shape::Cuboid {
                center,
                size: V3::from(size) * u.ls,
                rotation: rotation_from_rpy(rpy),
            })
        }
        _ => Err(loc.at(
            g.span(),
            format!("part `{part}`: geometry needs exactly one of `cylinder` or `box`"),
        )),
    }
}

/// Mass, centre of mass, inertia and where they came from.
type MassProperties = (Option<f64>, V3, Matrix3<f64>, MassOrigin);

/// Each `[[mechanism.parts]]` entry, in file order: its name, geometry, then its mass
/// properties (computed from `density`, or as declared).
pub(super) fn compile_parts(
    loc: &Loc,
    m: &MechanismSpec,
    u: Units,
    d: &mut Draft,
) -> Result<(), ModelError> {
    for ps in &m.parts {
        let p = ps.get_ref();
        let name = p.name.get_ref().trim().to_string();
        if name.is_empty() || name == "ground" {
            return Err(loc.at(
                p.name.span(),
                "part name must be non-empty and not `ground` (ground exists implicitly)",
            ));
        }
        if d.parts.iter().any(|q| q.name == name) {
            return Err(loc.at(p.name.span(), format!("duplicate part name `{name}`")));
        }
        let geometry = p
            .geometry
            .as_ref()
            .map(|g| compile_geometry(loc, g, &name, u))
            .transpose()?;
        let mass = if let Some(rho) = &p.density {
            density_mass(loc, ps, rho, &name, geometry.as_ref())?
        } else {
            declared_mass(loc, m, p, &name, geometry.as_ref(), u)?
        };
        d.parts.push(Part {
            name,
            mass: mass.0,
            cm: mass.1,
            inertia: mass.2,
            geometry,
            mass_origin: mass.3,
        });
    }
    Ok(())
}

/// Mass properties from `density` over the geometry, which then must exist, and which
/// excludes declared `mass`, `cm` or `inertia` (two sources would disagree).
fn density_mass(
    loc: &Loc,
    ps: &Spanned<PartSpec>,
    rho: &Spanned<f64>,
    name: &str,
    geometry: Option<&Shape>,
) -> Result<MassProperties, ModelError> {
    let p = ps.get_ref();
    let rho = positive(loc, rho, &format!("part `{name}`: density"), 1.0, false)?;
    let Some(g) = geometry else {
        return Err(loc.at(
            ps.span(),
            format!("part `{name}`: density needs a geometry"),
        ));
    };
    for (given, field) in [
        (p.mass.is_some(), "mass"),
        (p.cm.is_some(), "cm"),
        (p.inertia.is_some(), "inertia"),
    ] {
        if given {
            return Err(loc.at(ps.span(), format!("part `{name}`: `{field}` conflicts with `density` (which computes it from the geometry)")));
        }
    }
    let mp = g.mass_properties(rho);
    Ok((Some(mp.mass), mp.cm, mp.inertia, MassOrigin::Density))
}

/// Mass properties as declared: `mass` (none when absent), `cm` (the geometry's
/// centroid, else the mean of the part's marker positions, else the part origin) and
/// `inertia` (zero when absent).
fn declared_mass(
    loc: &Loc,
    m: &MechanismSpec,
    p: &PartSpec,
    name: &str,
    geometry: Option<&Shape>,
    u: Units,
) -> Result<MassProperties, ModelError> {
    let mass = p
        .mass
        .as_ref()
        .map(|x| positive(loc, x, &format!("part `{name}`: mass"), 1.0, true))
        .transpose()?;
    let cm = match (&p.cm, geometry) {
        (Some(c), _) => point(loc, c, &format!("part `{name}`: cm"), u)?,
        (None, Some(g)) => g.centroid(),
        (None, None) => mean_marker_position(m, name, u),
    };
    let inertia = match &p.inertia {
        None => Matrix3::zeros(),
        Some(i) => {
            let v = *i.get_ref();
            let s = u.ls * u.ls;
            let t = Matrix3::new(v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]) * s;
            if let Err(message) = crate::model::body::check_inertia(&t) {
                return Err(loc.at(i.span(), format!("part `{name}`: {message}")));
            }
            t
        }
    };
    Ok((mass, cm, inertia, MassOrigin::Declared))
}

/// The mean of the declared positions of the part's markers (the origin when it has
/// none): a cm guess for a part with neither `cm` nor geometry.
fn mean_marker_position(m: &MechanismSpec, name: &str, u: Units) -> V3 {
    let own: Vec<V3> = m
        .markers
        .iter()
        .filter(|mk| mk.get_ref().part.get_ref() == name)
        .filter_map(|mk| {
            mk.get_ref()
                .position
                .as_ref()
                .map(|x| V3::from(*x.get_ref()) * u.ls)
        })
        .collect();
    if own.is_empty() {
        V3::zeros()
    } else {
        own.iter().sum::<V3>() / own.len() as f64
    }
}

pub(super) fn compile_markers(
    loc: &Loc,
    m: &MechanismSpec,
    u: Units,
    d: &mut Draft,
) -> Result<(), ModelError> {
    for ms in &m.markers {
        let mk = ms.get_ref();
        let name = mk.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(loc.at(mk.name.span(), "marker name is empty"));
        }
        if d.marker_id(&name).is_some() {
            return Err(loc.at(mk.name.span(), format!("duplicate marker name `{name}`")));
        }
        let part = d
            .parts
            .iter()
            .position(|p| &p.name == mk.part.get_ref())
            .map(PartId)
            .ok_or_else(|| {
                loc.at(
                    mk.part.span(),
                    format!(
                        "marker `{name}`: unknown part `{}`{}",
                        mk.part.get_ref(),
                        suggest(mk.part.get_ref(), d.parts.iter().map(|p| p.name.as_str()))
                    ),
                )
            })?;
        let pos = mk
            .position
            .as_ref()
            .map(|p| point(loc, p, &format!("marker `{name}`: position"), u))
            .transpose()?
            .unwrap_or_default();
        let rpy = match &mk.rpy {
            None => [0.0; 3],
            Some(r) => finite3(loc, r, &format!("marker `{name}`: rpy"))?.map(|x| x * u.as_),
        };
        d.markers
            .push((name, part, Pose::new(rotation_from_rpy(rpy), pos)));
    }
    Ok(())
}

/// Each `[[mechanism.joints]]` entry, in file order: its name, type, the two markers
/// (on different parts) and its limits.
pub(super) fn compile_joints(
    loc: &Loc,
    m: &MechanismSpec,
    u: Units,
    robot: Option<&Model>,
    d: &mut Draft,
) -> Result<(), ModelError> {
    for js in &m.joints {
        let j = js.get_ref();
        let name = j.name.get_ref().trim().to_string();
        if name.is_empty() {
            return Err(loc.at(j.name.span(), "joint name is empty"));
        }
        if d.joints.iter().any(|x| x.name == name) {
            return Err(loc.at(j.name.span(), format!("duplicate joint name `{name}`")));
        }
        let kind = joint_type(loc, j, &name)?;
        let (i, jm) = joint_markers(loc, j, &name, d)?;
        let freedom = kind.natural_freedom();
        let limits = joint_limits(loc, j, &name, kind, freedom, u, robot)?;
        d.joints.push(Joint {
            name,
            kind,
            i,
            j: jm,
            freedom,
            limits,
        });
    }
    Ok(())
}

/// The joint's `type`, one of [`JointType::ALL`] by name.
fn joint_type(loc: &Loc, j: &MechanismJointSpec, name: &str) -> Result<JointType, ModelError> {
    JointType::parse(j.kind.get_ref()).ok_or_else(|| {
        let all: Vec<&str> = JointType::ALL.iter().map(|t| t.name()).collect();
        loc.at(
            j.kind.span(),
            format!(
                "joint `{name}`: unknown type `{}` (expected one of {})",
                j.kind.get_ref(),
                all.join(", ")
            ),
        )
    })
}

/// The joint's markers `i` and `j`, which must sit on different parts (a joint within
/// one part constrains nothing).
fn joint_markers(
    loc: &Loc,
    j: &MechanismJointSpec,
    name: &str,
    d: &Draft,
) -> Result<(MarkerId, MarkerId), ModelError> {
    let marker = |s: &Spanned<String>| {
        d.marker_id(s.get_ref()).ok_or_else(|| {
            loc.at(
                s.span(),
                format!(
                    "joint `{name}`: unknown marker `{}`{}",
                    s.get_ref(),
                    suggest(s.get_ref(), d.markers.iter().map(|m| m.0.as_str()))
                ),
            )
        })
    };
    let (i, jm) = (marker(&j.i)?, marker(&j.j)?);
    if d.markers[i.0].1 == d.markers[jm.0].1 {
        return Err(loc.at(
            j.j.span(),
            format!(
                "joint `{name}`: markers `{}` and `{}` are on the same part",
                j.i.get_ref(),
                j.j.get_ref()
            ),
        ));
    }
    Ok((i, jm))
}

/// The joint's `[lower, upper]` limits in SI, only on a joint with one scalar freedom;
/// when absent, the limits of the robot joint of the same name and freedom, else none
/// (infinite).
fn joint_limits(
    loc: &Loc,
    j: &MechanismJointSpec,
    name: &str,
    kind: JointType,
    freedom: Option<Freedom>,
    u: Units,
    robot: Option<&Model>,
) -> Result<[f64; 2], ModelError> {
    let scale = match freedom {
        Some(Freedom::Translational) => u.ls,
        _ => u.as_,
    };
    Ok(match (&j.limits, freedom) {
        (Some(l), Some(_)) => {
            let [lo, hi] = *l.get_ref();
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(loc.at(
                    l.span(),
                    format!("joint `{name}`: limits must be [lower, upper] with lower <= upper"),
                ));
            }
            [lo * scale, hi * scale]
        }
        (Some(l), None) => {
            return Err(loc.at(
                l.span(),
                format!(
                    "joint `{name}`: a {} joint has no scalar displacement to limit",
                    kind.name()
                ),
            ));
        }
        (None, _) => robot
            .and_then(|r| r.joint_index(name).map(|k| &r.joints()[k]))
            .filter(|rj| {
                let rk = match rj.kind() {
                    crate::model::JointKind::Revolute => Freedom::Rotational,
                    crate::model::JointKind::Prismatic => Freedom::Translational,
                };
                Some(rk) == freedom
            })
            .map_or([f64::NEG_INFINITY, f64::INFINITY], |rj| rj.limits()),
    })
}
