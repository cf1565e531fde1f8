//! Required-zone files: the crop's working space, as a section rectangle, a world box
//! or a list of fruit points, with the approach the gripper needs there.
//!
//! ```toml
//! [zone]
//! rectangle = { r = [450, 650], z = [200, 900] }  # gripper centre: r from the waist axis, z height
//! # or: box = { min = [x, y, z], max = [x, y, z] } (world coordinates)
//! # or: points = "fruit.csv"  (columns x,y,z and optional ax,ay,az; relative to this file)
//! approach = "horizontal"     # "horizontal" | "any" | [ax, ay, az]
//! tolerance = 0               # degrees allowed off the approach
//! unit = "mm"                 # optional: length unit of this table (default: the model's)
//! spacing = 5                 # optional: grid step of the coverage check (length unit)
//! ```
use std::path::Path;

use nalgebra::Vector3;
use serde::Deserialize;
use toml::Spanned;

use super::error::{WorkspaceError, located};
use super::reach::Approach;
use crate::model::LengthUnit;

/// The required zone's shape, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub enum ZoneShape {
    /// A rectangle of the section: `r` from the waist axis, `z` world height (m).
    Rectangle {
        /// `[r_min, r_max]` (m).
        r: [f64; 2],
        /// `[z_min, z_max]` (m).
        z: [f64; 2],
    },
    /// A world-aligned box (m).
    Box {
        /// Lower corner.
        min: Vector3<f64>,
        /// Upper corner.
        max: Vector3<f64>,
    },
    /// Listed points (fruit positions), each with an optional approach of its own.
    Points(Vec<ZonePoint>),
}

/// One listed zone point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZonePoint {
    /// World position of the gripper centre (m).
    pub position: Vector3<f64>,
    /// This point's approach (world), overriding the zone's.
    pub approach: Option<Vector3<f64>>,
}

/// A required zone, compiled to SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Zone {
    /// The shape.
    pub shape: ZoneShape,
    /// The required approach. For a rectangle a vector is read in section components
    /// `[radial (away from the waist axis), tangential, up]`; otherwise in world axes.
    pub approach: Approach,
    /// Largest angle off the approach (rad).
    pub tolerance: f64,
    /// Grid step of the coverage check (m): rectangle and box are checked on a grid
    /// including their edges and corners.
    pub spacing: f64,
    /// The unit the zone was written in (for printing).
    pub unit: LengthUnit,
}

/// Built-in zone names (what `--zone` accepts besides a path).
pub const BUILTIN_ZONES: &[&str] = &["eggplant"];

const EGGPLANT_ZONE: &str = include_str!("../../models/eggplant_zone.toml");

/// The text of a built-in zone file.
pub fn builtin_zone_source(name: &str) -> Option<&'static str> {
    match name {
        "eggplant" => Some(EGGPLANT_ZONE),
        _ => None,
    }
}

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

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ZoneFile {
    zone: Spanned<ZoneSpec>,
}

/// Parses zone-file text. `default_unit` applies when the table has no `unit`;
/// `base_dir` resolves a relative `points` path. Errors name `file:line:column`.
pub fn parse_zone_str(
    text: &str,
    file: &str,
    default_unit: LengthUnit,
    base_dir: Option<&Path>,
) -> Result<Zone, WorkspaceError> {
    let spec: ZoneFile = toml::from_str(text).map_err(|e| {
        located(
            file,
            text,
            e.span().map_or(0, |s| s.start),
            e.message().trim(),
        )
    })?;
    compile_zone(&spec.zone, text, file, default_unit, base_dir)
}

/// Reads a zone file (a relative `points` path is relative to the file).
pub fn load_zone_file(path: &Path, default_unit: LengthUnit) -> Result<Zone, WorkspaceError> {
    let file = path.display().to_string();
    let text = crate::model::read_model_text(path)?;
    parse_zone_str(&text, &file, default_unit, path.parent())
}

/// A built-in zone by name, else a zone file by path (what `--zone` takes).
pub fn load_zone(name_or_path: &str, default_unit: LengthUnit) -> Result<Zone, WorkspaceError> {
    if let Some(text) = builtin_zone_source(name_or_path) {
        return parse_zone_str(
            text,
            &format!("<builtin:{name_or_path}_zone>"),
            default_unit,
            None,
        );
    }
    let path = Path::new(name_or_path);
    // A file, or something there that is not one (a directory, a link loop): its error.
    if std::fs::symlink_metadata(path).is_ok() {
        return load_zone_file(path, default_unit);
    }
    Err(WorkspaceError::UnknownZone {
        name: name_or_path.to_string(),
        builtins: BUILTIN_ZONES.join(", "),
    })
}

/// Checks a `[zone]` table and converts it to SI.
pub(crate) fn compile_zone(
    spec: &Spanned<ZoneSpec>,
    text: &str,
    file: &str,
    default_unit: LengthUnit,
    base_dir: Option<&Path>,
) -> Result<Zone, WorkspaceError> {
    let at = |span: std::ops::Range<usize>, msg: String| located(file, text, span.start, msg);
    let z = spec.get_ref();
    let unit = match &z.unit {
        None => default_unit,
        Some(u) => LengthUnit::parse(u.get_ref()).ok_or_else(|| {
            at(
                u.span(),
                format!(
                    "unknown length unit `{}` (expected \"mm\" or \"m\")",
                    u.get_ref()
                ),
            )
        })?,
    };
    let ls = unit.to_si();
    let given = usize::from(z.rectangle.is_some())
        + usize::from(z.cuboid.is_some())
        + usize::from(z.points.is_some());
    if given != 1 {
        return Err(at(
            spec.span(),
            format!("a zone needs exactly one of `rectangle`, `box`, `points` (got {given})"),
        ));
    }
    // Finite, and within the length limit (a larger zone overflows the check grid).
    let max_length = crate::limits::MAX_LENGTH / ls;
    let finite =
        |v: &[f64], span: std::ops::Range<usize>, what: &str| -> Result<(), WorkspaceError> {
            if !v.iter().all(|x| x.is_finite()) {
                return Err(at(span, format!("{what} must be finite numbers")));
            }
            let worst = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if worst > max_length {
                return Err(at(
                    span,
                    crate::limits::exceeded(
                        &format!("a coordinate of {what}"),
                        format!("{worst:e} {}", unit.symbol()),
                        format!("{max_length:e} {} (1000 km)", unit.symbol()),
                    ),
                ));
            }
            Ok(())
        };
    let (shape, side) = if let Some(rect) = &z.rectangle {
        let rs = rect.get_ref();
        let [r0, r1] = *rs.r.get_ref();
        let [z0, z1] = *rs.z.get_ref();
        finite(&[r0, r1], rs.r.span(), "rectangle r")?;
        finite(&[z0, z1], rs.z.span(), "rectangle z")?;
        if r0 < 0.0 || r0 > r1 {
            return Err(at(
                rs.r.span(),
                format!("rectangle r = [{r0}, {r1}] must satisfy 0 <= r_min <= r_max"),
            ));
        }
        if z0 > z1 {
            return Err(at(
                rs.z.span(),
                format!("rectangle z = [{z0}, {z1}] is reversed"),
            ));
        }
        (
            ZoneShape::Rectangle {
                r: [r0 * ls, r1 * ls],
                z: [z0 * ls, z1 * ls],
            },
            ((r1 - r0).max(z1 - z0) * ls, 100.0),
        )
    } else if let Some(b) = &z.cuboid {
        let bs = b.get_ref();
        let (lo, hi) = (*bs.min.get_ref(), *bs.max.get_ref());
        finite(&lo, bs.min.span(), "box min")?;
        finite(&hi, bs.max.span(), "box max")?;
        if (0..3).any(|k| lo[k] > hi[k]) {
            return Err(at(
                bs.max.span(),
                format!("box max {hi:?} is below min {lo:?} in some coordinate"),
            ));
        }
        let side = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) * ls;
        (
            ZoneShape::Box {
                min: Vector3::from(lo) * ls,
                max: Vector3::from(hi) * ls,
            },
            (side, 20.0),
        )
    } else {
        let p = z.points.as_ref().expect("one shape is given");
        let rel = Path::new(p.get_ref());
        let path = match base_dir {
            Some(d) if rel.is_relative() => d.join(rel),
            _ => rel.to_path_buf(),
        };
        let csv_file = path.display().to_string();
        let csv = crate::model::read_model_text(&path).map_err(|e| {
            at(
                p.span(),
                format!("cannot read points file `{csv_file}`: {e}"),
            )
        })?;
        let points = parse_points_csv(&csv, &csv_file, ls)?;
        if points.len() > crate::limits::MAX_ZONE_POINTS {
            return Err(at(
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
            return Err(at(
                p.span(),
                crate::limits::exceeded(
                    &format!("a coordinate of point {} of `{csv_file}`", k + 1),
                    format!("{:e} {}", worst / ls, unit.symbol()),
                    format!("{max_length:e} {} (1000 km)", unit.symbol()),
                ),
            ));
        }
        (ZoneShape::Points(points), (0.0, 1.0))
    };
    let approach = match &z.approach {
        None => Approach::Horizontal,
        Some(a) => match a.get_ref() {
            ApproachSpec::Name(n) if n == "horizontal" => Approach::Horizontal,
            ApproachSpec::Name(n) if n == "any" => Approach::Any,
            ApproachSpec::Name(n) => {
                return Err(at(
                    a.span(),
                    format!(
                        "unknown approach `{n}` (expected \"horizontal\", \"any\" or [ax, ay, az])"
                    ),
                ));
            }
            ApproachSpec::Vector(v) => {
                let v = Vector3::from(*v);
                if !(v.iter().all(|x| x.is_finite()) && v.norm() > 0.0) {
                    return Err(at(
                        a.span(),
                        "approach vector must be finite and non-zero".to_string(),
                    ));
                }
                Approach::Vector(v.normalize())
            }
        },
    };
    let tolerance = match &z.tolerance {
        None => 0.0,
        Some(t) if t.get_ref().is_finite() && (0.0..=180.0).contains(t.get_ref()) => {
            t.get_ref().to_radians()
        }
        Some(t) => {
            return Err(at(
                t.span(),
                format!("tolerance must be in [0, 180] degrees, got {}", t.get_ref()),
            ));
        }
    };
    let spacing = match &z.spacing {
        None => {
            let (extent, n) = side;
            if extent > 0.0 { extent / n } else { 1e-3 }
        }
        Some(s) if s.get_ref().is_finite() && *s.get_ref() > 0.0 => s.get_ref() * ls,
        Some(s) => {
            return Err(at(
                s.span(),
                format!("spacing must be a positive length, got {}", s.get_ref()),
            ));
        }
    };
    if let Some(n) = grid_count(&shape, spacing) {
        if n > crate::limits::MAX_ZONE_POINTS as f64 {
            let span = z.spacing.as_ref().map_or(spec.span(), |s| s.span());
            return Err(at(
                span,
                crate::limits::exceeded(
                    "the number of check points the spacing gives",
                    format!("{n:.0}"),
                    crate::limits::MAX_ZONE_POINTS,
                ),
            ));
        }
    }
    Ok(Zone {
        shape,
        approach,
        tolerance,
        spacing,
        unit,
    })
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

/// Parses `x,y,z[,ax,ay,az]` lines (optional header naming the columns; `#` comments).
fn parse_points_csv(text: &str, file: &str, ls: f64) -> Result<Vec<ZonePoint>, WorkspaceError> {
    let mut columns: Option<Vec<String>> = None;
    let mut out = Vec::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let start = offset;
        offset += line.len();
        let body = line.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let fields: Vec<&str> = body.split(',').map(str::trim).collect();
        if out.is_empty() && columns.is_none() && fields.iter().any(|f| f.parse::<f64>().is_err()) {
            let names: Vec<String> = fields.iter().map(|f| f.to_ascii_lowercase()).collect();
            for need in ["x", "y", "z"] {
                if !names.iter().any(|n| n == need) {
                    return Err(located(
                        file,
                        text,
                        start,
                        format!("header has no `{need}` column"),
                    ));
                }
            }
            columns = Some(names);
            continue;
        }
        let names = columns.clone().unwrap_or_else(|| {
            let all = ["x", "y", "z", "ax", "ay", "az"];
            all[..fields.len().min(6)]
                .iter()
                .map(|s| s.to_string())
                .collect()
        });
        if fields.len() != names.len()
            || !(names.len() == 3 || names.len() >= 6 || columns.is_some())
        {
            return Err(located(
                file,
                text,
                start,
                format!(
                    "expected {} comma-separated values, got {}",
                    names.len().max(3),
                    fields.len()
                ),
            ));
        }
        let mut v = std::collections::HashMap::new();
        let mut col = 0;
        for (name, f) in names.iter().zip(&fields) {
            let x: f64 = f
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| {
                    located(
                        file,
                        text,
                        start + line.find(f).unwrap_or(col),
                        format!("`{f}` is not a finite number"),
                    )
                })?;
            v.insert(name.as_str(), x);
            col += f.len() + 1;
        }
        let get = |k: &str| v.get(k).copied();
        let position = Vector3::new(
            get("x").unwrap_or(0.0),
            get("y").unwrap_or(0.0),
            get("z").unwrap_or(0.0),
        ) * ls;
        let approach = match (get("ax"), get("ay"), get("az")) {
            (Some(a), Some(b), Some(c)) => {
                let a = Vector3::new(a, b, c);
                if a.norm() == 0.0 {
                    return Err(located(file, text, start, "approach (ax, ay, az) is zero"));
                }
                Some(a.normalize())
            }
            _ => None,
        };
        out.push(ZonePoint { position, approach });
    }
    if out.is_empty() {
        return Err(located(file, text, 0, "points file has no points"));
    }
    Ok(out)
}
