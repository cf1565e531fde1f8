//! The `[zone]` table of a zone or study file, checked and converted to SI, one
//! function per key.
use std::ops::Range;
use std::path::Path;

use nalgebra::Vector3;
use serde::Deserialize;
use toml::Spanned;

use super::error::{WorkspaceError, located};
use super::reach::Approach;
use super::zone::{Zone, ZoneShape};
use super::zone_points::parse_points_csv;
use crate::model::LengthUnit;

/// `[zone]` as written (file units, spans).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ZoneSpec {
    rectangle: Option<Spanned<RectangleSpec>>,
    #[serde(rename = "box")]
    cuboid: Option<Spanned<BoxSpec>>,
    points: Option<Spanned<String>>,
    approach: Option<Spanned<ApproachSpec>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    tolerance: Option<Spanned<f64>>,
    unit: Option<Spanned<String>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    spacing: Option<Spanned<f64>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RectangleSpec {
    #[serde(deserialize_with = "crate::model::numbers::array")]
    r: Spanned<[f64; 2]>,
    #[serde(deserialize_with = "crate::model::numbers::array")]
    z: Spanned<[f64; 2]>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxSpec {
    #[serde(deserialize_with = "crate::model::numbers::array")]
    min: Spanned<[f64; 3]>,
    #[serde(deserialize_with = "crate::model::numbers::array")]
    max: Spanned<[f64; 3]>,
}

#[derive(Debug, Clone)]
enum ApproachSpec {
    Name(String),
    Vector([f64; 3]),
}

/// A name or exactly three finite numbers (errors point at the value or the element).
impl<'de> Deserialize<'de> for ApproachSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = ApproachSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("\"horizontal\", \"any\" or an approach vector [ax, ay, az]")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<ApproachSpec, E> {
                Ok(ApproachSpec::Name(v.to_string()))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                seq: A,
            ) -> Result<ApproachSpec, A::Error> {
                let crate::model::numbers::Exact(v) =
                    Deserialize::deserialize(serde::de::value::SeqAccessDeserializer::new(seq))?;
                Ok(ApproachSpec::Vector(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// The `[zone]` table being compiled: where its errors point, and its length unit.
struct ZoneSource<'a> {
    text: &'a str,
    file: &'a str,
    unit: LengthUnit,
}

impl ZoneSource<'_> {
    /// The error `msg` located at the start of `span`.
    fn at(&self, span: Range<usize>, msg: String) -> WorkspaceError {
        located(self.file, self.text, span.start, msg)
    }

    /// Coordinates `v` (file unit) are finite, and within the length limit (a larger
    /// zone overflows the check grid).
    fn check_coordinates(
        &self,
        v: &[f64],
        span: Range<usize>,
        what: &str,
    ) -> Result<(), WorkspaceError> {
        let max_length = crate::limits::MAX_LENGTH / self.unit.to_si();
        if !v.iter().all(|x| x.is_finite()) {
            return Err(self.at(span, format!("{what} must be finite numbers")));
        }
        let worst = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if worst > max_length {
            return Err(self.at(
                span,
                crate::limits::exceeded(
                    &format!("a coordinate of {what}"),
                    format!("{worst:e} {}", self.unit.symbol()),
                    format!("{max_length:e} {} (1000 km)", self.unit.symbol()),
                ),
            ));
        }
        Ok(())
    }
}

/// The extent of a shape (m) and the number of steps of its default check spacing.
type DefaultSpacing = (f64, f64);

/// Checks a `[zone]` table and converts it to SI.
pub(crate) fn compile_zone(
    spec: &Spanned<ZoneSpec>,
    text: &str,
    file: &str,
    default_unit: LengthUnit,
    base_dir: Option<&Path>,
) -> Result<Zone, WorkspaceError> {
    let z = spec.get_ref();
    let unit = parse_zone_unit(text, file, z, default_unit)?;
    let src = ZoneSource { text, file, unit };
    let given = usize::from(z.rectangle.is_some())
        + usize::from(z.cuboid.is_some())
        + usize::from(z.points.is_some());
    if given != 1 {
        return Err(src.at(
            spec.span(),
            format!("a zone needs exactly one of `rectangle`, `box`, `points` (got {given})"),
        ));
    }
    let (shape, side) = if let Some(rect) = &z.rectangle {
        compile_rectangle(&src, rect.get_ref())?
    } else if let Some(b) = &z.cuboid {
        compile_box(&src, b.get_ref())?
    } else {
        let p = z.points.as_ref().expect("one shape is given");
        compile_points(&src, p, base_dir)?
    };
    let approach = parse_approach(&src, z.approach.as_ref())?;
    let tolerance = parse_tolerance(&src, z, &shape, approach)?;
    let spacing = parse_spacing(&src, z, side)?;
    check_check_point_count(&src, spec, &shape, spacing)?;
    Ok(Zone {
        shape,
        approach,
        tolerance,
        spacing,
        unit,
    })
}

/// `unit`: the table's length unit (default: the model's).
fn parse_zone_unit(
    text: &str,
    file: &str,
    z: &ZoneSpec,
    default_unit: LengthUnit,
) -> Result<LengthUnit, WorkspaceError> {
    match &z.unit {
        None => Ok(default_unit),
        Some(u) => LengthUnit::parse(u.get_ref()).ok_or_else(|| {
            located(
                file,
                text,
                u.span().start,
                format!(
                    "unknown length unit `{}` (expected \"mm\" or \"m\")",
                    u.get_ref()
                ),
            )
        }),
    }
}

/// `rectangle = { r, z }`: 0 <= r_min <= r_max, z_min <= z_max.
fn compile_rectangle(
    src: &ZoneSource,
    rs: &RectangleSpec,
) -> Result<(ZoneShape, DefaultSpacing), WorkspaceError> {
    let ls = src.unit.to_si();
    let [r0, r1] = *rs.r.get_ref();
    let [z0, z1] = *rs.z.get_ref();
    src.check_coordinates(&[r0, r1], rs.r.span(), "rectangle r")?;
    src.check_coordinates(&[z0, z1], rs.z.span(), "rectangle z")?;
    if r0 < 0.0 || r0 > r1 {
        return Err(src.at(
            rs.r.span(),
            format!("rectangle r = [{r0}, {r1}] must satisfy 0 <= r_min <= r_max"),
        ));
    }
    if z0 > z1 {
        return Err(src.at(
            rs.z.span(),
            format!("rectangle z = [{z0}, {z1}] is reversed"),
        ));
    }
    Ok((
        ZoneShape::Rectangle {
            r: [r0 * ls, r1 * ls],
            z: [z0 * ls, z1 * ls],
        },
        ((r1 - r0).max(z1 - z0) * ls, 100.0),
    ))
}

/// `box = { min, max }`: min <= max in every coordinate.
fn compile_box(
    src: &ZoneSource,
    bs: &BoxSpec,
) -> Result<(ZoneShape, DefaultSpacing), WorkspaceError> {
    let ls = src.unit.to_si();
    let (lo, hi) = (*bs.min.get_ref(), *bs.max.get_ref());
    src.check_coordinates(&lo, bs.min.span(), "box min")?;
    src.check_coordinates(&hi, bs.max.span(), "box max")?;
    if (0..3).any(|k| lo[k] > hi[k]) {
        return Err(src.at(
            bs.max.span(),
            format!("box max {hi:?} is below min {lo:?} in some coordinate"),
        ));
    }
    let side = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) * ls;
    Ok((
        ZoneShape::Box {
            min: Vector3::from(lo) * ls,
            max: Vector3::from(hi) * ls,
        },
        (side, 20.0),
    ))
}

/// `points = "fruit.csv"` (relative to the zone file): the listed points, within the
/// point count and length limits.
fn compile_points(
    src: &ZoneSource,
    p: &Spanned<String>,
    base_dir: Option<&Path>,
) -> Result<(ZoneShape, DefaultSpacing), WorkspaceError> {
    let ls = src.unit.to_si();
    let max_length = crate::limits::MAX_LENGTH / ls;
    let rel = Path::new(p.get_ref());
    let path = match base_dir {
        Some(d) if rel.is_relative() => d.join(rel),
        _ => rel.to_path_buf(),
    };
    let csv_file = path.display().to_string();
    let csv = crate::model::read_model_text(&path).map_err(|e| {
        src.at(
            p.span(),
            format!("cannot read points file `{csv_file}`: {e}"),
        )
    })?;
    let points = parse_points_csv(&csv, &csv_file, ls)?;
    if points.len() > crate::limits::MAX_ZONE_POINTS {
        return Err(src.at(
            p.span(),
            crate::limits::exceeded(
                &format!("the number of points in `{csv_file}`"),
                points.len(),
                crate::limits::MAX_ZONE_POINTS,
            ),
        ));
    }
    if let Some((k, worst)) = points
        .iter()
        .map(|q| q.position.amax())
        .enumerate()
        .find(|(_, m)| *m > crate::limits::MAX_LENGTH)
    {
        return Err(src.at(
            p.span(),
            crate::limits::exceeded(
                &format!("a coordinate of point {} of `{csv_file}`", k + 1),
                format!("{:e} {}", worst / ls, src.unit.symbol()),
                format!("{max_length:e} {} (1000 km)", src.unit.symbol()),
            ),
        ));
    }
    Ok((ZoneShape::Points(points), (0.0, 1.0)))
}

/// `approach`: a name or a direction (default horizontal).
fn parse_approach(
    src: &ZoneSource,
    approach: Option<&Spanned<ApproachSpec>>,
) -> Result<Approach, WorkspaceError> {
    let Some(a) = approach else {
        return Ok(Approach::Horizontal);
    };
    match a.get_ref() {
        ApproachSpec::Name(n) => Approach::named(n).ok_or_else(|| {
            src.at(
                a.span(),
                format!(
                    "unknown approach `{n}` (expected \"horizontal\" (or \"radial\"), \"any\" or [ax, ay, az])"
                ),
            )
        }),
        // A direction however large or small its components ([1e200, 0, 0]).
        ApproachSpec::Vector(v) => match crate::spatial::unit_direction(&Vector3::from(*v)) {
            Some(u) => Ok(Approach::Vector(u)),
            None => Err(src.at(
                a.span(),
                "approach vector must be finite and non-zero".to_string(),
            )),
        },
    }
}

/// `tolerance`: degrees in [0, 180] (rad once read); with `approach = "any"` only for
/// points with their own approach.
fn parse_tolerance(
    src: &ZoneSource,
    z: &ZoneSpec,
    shape: &ZoneShape,
    approach: Approach,
) -> Result<f64, WorkspaceError> {
    let tolerance = match &z.tolerance {
        None => 0.0,
        Some(t) if t.get_ref().is_finite() && (0.0..=180.0).contains(t.get_ref()) => {
            t.get_ref().to_radians()
        }
        Some(t) => {
            return Err(src.at(
                t.span(),
                format!("tolerance must be in [0, 180] degrees, got {}", t.get_ref()),
            ));
        }
    };
    let own_approaches =
        matches!(shape, ZoneShape::Points(p) if p.iter().any(|p| p.approach.is_some()));
    if let (Approach::Any, Some(t)) = (approach, &z.tolerance) {
        // Points with their own approach take the tolerance; otherwise it is meaningless.
        if tolerance > 0.0 && !own_approaches {
            return Err(src.at(
                t.span(),
                "tolerance: `approach = \"any\"` has no direction for a tolerance to widen"
                    .to_string(),
            ));
        }
    }
    Ok(tolerance)
}

/// `spacing`: the check grid's step (default: the extent over its number of steps, 1 mm
/// for a point).
fn parse_spacing(
    src: &ZoneSource,
    z: &ZoneSpec,
    (extent, n): DefaultSpacing,
) -> Result<f64, WorkspaceError> {
    match &z.spacing {
        None => Ok(if extent > 0.0 { extent / n } else { 1e-3 }),
        Some(s) if s.get_ref().is_finite() && *s.get_ref() > 0.0 => {
            Ok(s.get_ref() * src.unit.to_si())
        }
        Some(s) => Err(src.at(
            s.span(),
            format!("spacing must be a positive length, got {}", s.get_ref()),
        )),
    }
}

/// The check grid of a rectangle or box stays within the point limit.
fn check_check_point_count(
    src: &ZoneSource,
    spec: &Spanned<ZoneSpec>,
    shape: &ZoneShape,
    spacing: f64,
) -> Result<(), WorkspaceError> {
    let z = spec.get_ref();
    if let Some(n) = grid_count(shape, spacing) {
        if n > crate::limits::MAX_ZONE_POINTS as f64 {
            let span = z.spacing.as_ref().map_or(spec.span(), |s| s.span());
            return Err(src.at(
                span,
                crate::limits::exceeded(
                    "the number of check points the spacing gives",
                    format!("{n:.0}"),
                    crate::limits::MAX_ZONE_POINTS,
                ),
            ));
        }
    }
    Ok(())
}

/// Number of check points of a rectangle or box at `spacing` (as a float: it cannot
/// overflow, whatever the extent).
fn grid_count(shape: &ZoneShape, spacing: f64) -> Option<f64> {
    let n = |a: f64, b: f64| ((b - a) / spacing - 1e-9).ceil().max(0.0) + 1.0;
    match shape {
        ZoneShape::Rectangle { r, z } => Some(n(r[0], r[1]) * n(z[0], z[1])),
        ZoneShape::Box { min, max } => Some((0..3).map(|k| n(min[k], max[k])).product()),
        ZoneShape::Points(_) => None,
    }
}
