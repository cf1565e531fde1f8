//! Model-file text -> spec: the schema, the sizes of [`crate::limits`] and printable
//! names, checked before anything is compiled.
use toml::Spanned;

use super::error::{Locator, ModelError, SourcePos};
use super::mechanism_spec::MechanismSpec;
use super::spec::{ModelSpec, RobotSpec};
use super::units::LengthUnit;
use crate::limits::{MAX_JOINTS, MAX_LENGTH, MAX_MARKERS, MAX_MECHANISM_ITEMS, exceeded};

/// Parses model-file text into a spec. `file` names the source in error messages.
/// Besides the schema (exact array lengths, finite numbers), the sizes of
/// [`crate::limits`] are checked: the number of links and of mechanism items, and the
/// magnitude of every length.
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
/// unit (skipped when the unit is unknown: [`compile_units`](super::compile::compile_units)
/// reports that).
fn check_sizes(spec: &ModelSpec, loc: &Locator) -> Result<(), ModelError> {
    check_counts(spec, loc)?;
    let Some(length) = LengthUnit::parse(spec.units.get_ref().length.get_ref()) else {
        return Ok(());
    };
    let bound = LengthBound {
        loc,
        max: MAX_LENGTH * length.from_si(),
        unit: length.symbol(),
    };
    if let Some(robot) = &spec.robot {
        check_robot_lengths(robot.get_ref(), &bound)?;
    }
    if let Some(m) = &spec.mechanism {
        check_mechanism_lengths(m.get_ref(), &bound)?;
    }
    Ok(())
}

/// The number of links and of mechanism items; the error points at the first one too
/// many.
fn check_counts(spec: &ModelSpec, loc: &Locator) -> Result<(), ModelError> {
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
    Ok(())
}

/// The largest length magnitude a file may write ([`MAX_LENGTH`], 1000 km) in the
/// file's unit.
struct LengthBound<'a> {
    loc: &'a Locator<'a>,
    max: f64,
    unit: &'static str,
}

impl LengthBound<'_> {
    fn too_long(&self, span: std::ops::Range<usize>, x: f64, what: &str) -> ModelError {
        let unit = self.unit;
        self.loc.at(
            span,
            exceeded(
                what,
                format!("{x:e} {unit}"),
                format!("{:e} {unit} (1000 km)", self.max),
            ),
        )
    }

    fn value(&self, v: &Spanned<f64>, what: &str) -> Result<(), ModelError> {
        let x = *v.get_ref();
        if x.abs() > self.max {
            Err(self.too_long(v.span(), x, what))
        } else {
            Ok(())
        }
    }

    fn point(&self, v: &Spanned<[f64; 3]>, what: &str) -> Result<(), ModelError> {
        let worst = v.get_ref().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if worst > self.max {
            Err(self.too_long(v.span(), worst, &format!("a coordinate of {what}")))
        } else {
            Ok(())
        }
    }
}

/// The base and tool translations, the links' `a` and `d`, and prismatic limits.
fn check_robot_lengths(r: &RobotSpec, bound: &LengthBound) -> Result<(), ModelError> {
    for (f, what) in [
        (&r.base, "the base translation"),
        (&r.tool, "the tool translation"),
    ] {
        if let Some(t) = f.as_ref().and_then(|f| f.get_ref().translation.as_ref()) {
            bound.point(t, what)?;
        }
    }
    for link in &r.links {
        let l = link.get_ref();
        let name = l.name.get_ref();
        for (v, field) in [(&l.a, "a"), (&l.d, "d")] {
            if let Some(v) = v {
                bound.value(v, &format!("link `{name}`: {field}"))?;
            }
        }
        if l.kind.as_ref().is_some_and(|k| k.get_ref() == "prismatic") {
            if let Some(lim) = &l.limits {
                let worst = lim.get_ref().iter().fold(0.0f64, |m, x| m.max(x.abs()));
                if worst > bound.max {
                    return Err(bound.too_long(
                        lim.span(),
                        worst,
                        &format!("link `{name}`: a limit"),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The floor height, the parts' centres of mass and geometry, the markers' positions.
fn check_mechanism_lengths(m: &MechanismSpec, bound: &LengthBound) -> Result<(), ModelError> {
    if let Some(f) = &m.floor {
        bound.value(f, "the floor height")?;
    }
    for p in &m.parts {
        let p = p.get_ref();
        let name = p.name.get_ref();
        if let Some(cm) = &p.cm {
            bound.point(cm, &format!("part `{name}`: cm"))?;
        }
        if let Some(g) = &p.geometry {
            let g = g.get_ref();
            if let Some(c) = &g.cylinder {
                let c = c.get_ref();
                bound.point(&c.from, &format!("part `{name}`: cylinder from"))?;
                bound.point(&c.to, &format!("part `{name}`: cylinder to"))?;
                bound.value(&c.radius, &format!("part `{name}`: cylinder radius"))?;
            }
            if let Some(b) = &g.cuboid {
                let b = b.get_ref();
                bound.point(&b.center, &format!("part `{name}`: box center"))?;
                bound.point(&b.size, &format!("part `{name}`: box size"))?;
            }
        }
    }
    for mk in &m.markers {
        let mk = mk.get_ref();
        if let Some(p) = &mk.position {
            bound.point(p, &format!("marker `{}`: position", mk.name.get_ref()))?;
        }
    }
    Ok(())
}
