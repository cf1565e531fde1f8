//! Required-zone files: the crop's working space, as a section rectangle, a world box
//! or a list of fruit points, with the approach the gripper needs there.
//!
//! ```toml
//! [zone]
//! rectangle = { r = [450, 650], z = [200, 900] }  # gripper centre: r from the waist axis, z height
//! # or: box = { min = [x, y, z], max = [x, y, z] } (world coordinates)
//! # or: points = "fruit.csv"  (columns x,y,z and optional ax,ay,az; relative to this file)
//! approach = "horizontal"     # "horizontal" (or "radial") | "any" | [ax, ay, az]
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
#[derive(Debug, Clone, PartialEq)]
pub struct ZonePoint {
    /// The point's name: its `id` cell, else its data row's number (`1`, `2`, ...), as a
    /// picking scenario names the fruit of the same file.
    pub id: String,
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
            ApproachSpec::Name(n) => match Approach::named(n) {
                Some(a) => a,
                None => {
                    return Err(at(
                        a.span(),
                        format!(
                            "unknown approach `{n}` (expected \"horizontal\" (or \"radial\"), \"any\" or [ax, ay, az])"
                        ),
                    ));
                }
            },
            ApproachSpec::Vector(v) => {
                // A direction however large or small its components ([1e200, 0, 0]).
                match crate::spatial::unit_direction(&Vector3::from(*v)) {
                    Some(u) => Approach::Vector(u),
                    None => {
                        return Err(at(
                            a.span(),
                            "approach vector must be finite and non-zero".to_string(),
                        ));
                    }
                }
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
    let own_approaches =
        matches!(&shape, ZoneShape::Points(p) if p.iter().any(|p| p.approach.is_some()));
    if let (Approach::Any, Some(t)) = (approach, &z.tolerance) {
        // Points with their own approach take the tolerance; otherwise it is meaningless.
        if tolerance > 0.0 && !own_approaches {
            return Err(at(
                t.span(),
                "tolerance: `approach = \"any\"` has no direction for a tolerance to widen"
                    .to_string(),
            ));
        }
    }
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

/// The columns a points file's header may name.
const POINT_COLUMNS: crate::csv_header::Columns<'static> = crate::csv_header::Columns {
    known: &["id", "x", "y", "z", "ax", "ay", "az"],
    required: &["x", "y", "z"],
    groups: &[("approach", &["ax", "ay", "az"])],
    expected: "x, y, z and optionally id, ax, ay, az",
};

/// Parses `x,y,z[,ax,ay,az]` lines (optional header naming the columns, in any order;
/// `#` comments; a leading byte-order mark is skipped). An `id` column (a picking
/// scenario's fruit file is a zone file too) names the points in the coverage report.
fn parse_points_csv(text: &str, file: &str, ls: f64) -> Result<Vec<ZonePoint>, WorkspaceError> {
    use crate::csv_header::{cells, check_header, strip_bom};
    let text = strip_bom(text);
    let mut columns: Option<Vec<String>> = None;
    let mut out = Vec::new();
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let start = offset;
        offset += line.len();
        let body = line.split('#').next().unwrap_or("");
        if body.trim().is_empty() {
            continue;
        }
        let fields = cells(body);
        // The first line is a header when none of its cells is a number.
        if out.is_empty()
            && columns.is_none()
            && !fields.iter().any(|f| f.text.parse::<f64>().is_ok())
        {
            let names = check_header(&fields, &POINT_COLUMNS)
                .map_err(|(at, message)| located(file, text, start + at, message))?;
            columns = Some(names);
            continue;
        }
        let all = ["x", "y", "z", "ax", "ay", "az"];
        let names: Vec<&str> = match &columns {
            Some(names) if names.len() == fields.len() => {
                names.iter().map(String::as_str).collect()
            }
            Some(names) => {
                return Err(located(
                    file,
                    text,
                    start,
                    format!(
                        "expected {n} comma-separated values (the header has {n} columns), got {}",
                        fields.len(),
                        n = names.len()
                    ),
                ));
            }
            None if fields.len() == 3 || fields.len() == 6 => all[..fields.len()].to_vec(),
            None => {
                return Err(located(
                    file,
                    text,
                    start,
                    format!(
                        "expected 3 (x,y,z) or 6 (x,y,z,ax,ay,az) comma-separated values, got {}",
                        fields.len()
                    ),
                ));
            }
        };
        let mut v = std::collections::HashMap::new();
        let mut id = None;
        for (name, f) in names.iter().zip(&fields) {
            if *name == "id" {
                id = Some(f.text.to_string());
                continue;
            }
            let at = start + f.offset;
            if f.text.is_empty() {
                return Err(located(
                    file,
                    text,
                    at,
                    format!("empty value in column `{name}` (expected a finite number)"),
                ));
            }
            let x: f64 = f
                .text
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| {
                    located(
                        file,
                        text,
                        at,
                        format!("`{}` is not a finite number", crate::text::excerpt(f.text)),
                    )
                })?;
            v.insert(*name, x);
        }
        let get = |k: &str| v.get(k).copied();
        let position = Vector3::new(
            get("x").unwrap_or(0.0),
            get("y").unwrap_or(0.0),
            get("z").unwrap_or(0.0),
        ) * ls;
        let approach = match (get("ax"), get("ay"), get("az")) {
            (Some(a), Some(b), Some(c)) => {
                match crate::spatial::unit_direction(&Vector3::new(a, b, c)) {
                    Some(u) => Some(u),
                    None => {
                        return Err(located(file, text, start, "approach (ax, ay, az) is zero"));
                    }
                }
            }
            _ => None,
        };
        let id = id.unwrap_or_else(|| (out.len() + 1).to_string());
        out.push(ZonePoint {
            id,
            position,
            approach,
        });
    }
    if out.is_empty() {
        return Err(located(file, text, 0, "points file has no points"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The error of a points CSV read as `p.csv` (file unit mm).
    fn points_err(text: &str) -> String {
        parse_points_csv(text, "p.csv", 1e-3)
            .unwrap_err()
            .to_string()
    }

    /// An approach of huge or tiny components keeps its direction (the norm of
    /// [1e200, 0, 0] overflows: it was read as a zero vector, coverage 0).
    #[test]
    fn approaches_of_huge_or_tiny_components_keep_their_direction() {
        let p = parse_points_csv(
            "x,y,z,ax,ay,az\n1,2,3,1e200,0,0\n4,5,6,0,-1e-200,0\n",
            "p.csv",
            1e-3,
        )
        .unwrap();
        assert_eq!(p[0].approach, Some(Vector3::new(1.0, 0.0, 0.0)));
        assert_eq!(p[1].approach, Some(Vector3::new(0.0, -1.0, 0.0)));
        let zone = |approach: &str| {
            let text = format!(
                "[zone]\nunit = \"mm\"\nrectangle = {{ r = [450, 650], z = [200, 900] }}\napproach = {approach}\nspacing = 50\n"
            );
            parse_zone_str(&text, "z.toml", LengthUnit::Millimetre, None).map(|z| z.approach)
        };
        assert_eq!(
            zone("[1e200, 0, 0]").unwrap(),
            Approach::Vector(Vector3::new(1.0, 0.0, 0.0))
        );
        assert_eq!(
            zone("[0, 0, -1e300]").unwrap(),
            Approach::Vector(Vector3::new(0.0, 0.0, -1.0))
        );
        assert!(zone("[0, 0, 0]").is_err());
    }

    #[test]
    fn header_duplicate_partial_and_unknown_columns_are_errors_at_their_cell() {
        assert_eq!(
            points_err("x,x,y,z\n1,2,3,4\n"),
            "p.csv:1:3: column `x` appears twice in the header (fields 1 and 2)"
        );
        assert_eq!(
            points_err("x, y,z,Y\n1,2,3,4\n"),
            "p.csv:1:8: column `Y` appears twice in the header (fields 2 and 4)"
        );
        assert_eq!(
            points_err("x,y,z,ax\n1,2,3,1\n"),
            "p.csv:1:7: approach columns must be all of `ax`, `ay`, `az` or none: \
             the header has `ax` but no `ay`"
        );
        assert_eq!(
            points_err("x,y,z,  ay,az\n1,2,3,1,0\n"),
            "p.csv:1:9: approach columns must be all of `ax`, `ay`, `az` or none: \
             the header has `ay` but no `ax`"
        );
        assert_eq!(
            points_err("x,y,z,foo\n1,2,3,4\n"),
            "p.csv:1:7: unknown column `foo` (expected x, y, z and optionally id, ax, ay, az)"
        );
        assert_eq!(
            points_err("x,y,,z\n1,2,3,4\n"),
            "p.csv:1:5: empty column name in the header \
             (expected x, y, z and optionally id, ax, ay, az)"
        );
        // A missing coordinate is still reported (at the header line).
        assert_eq!(
            points_err("x,y\n1,2\n"),
            "p.csv:1:1: header has no `z` column"
        );
        // A complete header in any order, any case, reads.
        let p = parse_points_csv("Z, ay,y,az,x,AX\n3,0,2,1,1,0\n", "p.csv", 1e-3).unwrap();
        assert_eq!(p[0].position, Vector3::new(1e-3, 2e-3, 3e-3));
        assert_eq!(p[0].approach, Some(Vector3::new(0.0, 0.0, 1.0)));
    }

    #[test]
    fn a_row_of_the_wrong_length_says_how_many_values_are_expected() {
        for (row, n) in [
            ("1,2,3,4", 4),
            ("1,2,3,4,5", 5),
            ("1,2,3,4,5,6,7", 7),
            ("1,2", 2),
        ] {
            assert_eq!(
                points_err(&format!("1,2,3\n{row}\n")),
                format!(
                    "p.csv:2:1: expected 3 (x,y,z) or 6 (x,y,z,ax,ay,az) comma-separated \
                     values, got {n}"
                ),
                "{row}"
            );
        }
        assert_eq!(
            points_err("x,y,z\n1,2,3\n1,2,3,4\n"),
            "p.csv:3:1: expected 3 comma-separated values (the header has 3 columns), got 4"
        );
        assert_eq!(
            points_err("x,y,z,ax,ay,az\n1,2,3\n"),
            "p.csv:2:1: expected 6 comma-separated values (the header has 6 columns), got 3"
        );
        // Without a header, rows of 3 and 6 values read.
        let p = parse_points_csv("1,2,3\n4,5,6,0,0,2\n", "p.csv", 1.0).unwrap();
        assert_eq!(p.len(), 2);
        assert_eq!(p[1].approach, Some(Vector3::new(0.0, 0.0, 1.0)));
    }

    #[test]
    fn a_bad_value_is_located_at_its_own_column() {
        // An empty field.
        assert_eq!(
            points_err("x,y,z\n550,0,400\n\n600,,500\n"),
            "p.csv:4:5: empty value in column `y` (expected a finite number)"
        );
        assert_eq!(
            points_err("600,0,\n"),
            "p.csv:1:7: empty value in column `z` (expected a finite number)"
        );
        // Text that also occurs earlier in the line.
        assert_eq!(
            points_err("x,y,z\n1e5,2,e5\n"),
            "p.csv:2:7: `e5` is not a finite number"
        );
        // A first line with numbers is a row, not a header: its bad value is named.
        assert_eq!(
            points_err("550,0,4OO\n"),
            "p.csv:1:7: `4OO` is not a finite number"
        );
        // After spaces: the value itself.
        assert_eq!(
            points_err("x,y,z\n1,  2, oops\n"),
            "p.csv:2:8: `oops` is not a finite number"
        );
        assert_eq!(
            points_err("x,y,z\n550,0,400\n1,2,oops\n"),
            "p.csv:3:5: `oops` is not a finite number"
        );
    }

    #[test]
    fn a_leading_byte_order_mark_is_not_part_of_the_first_column() {
        let p = parse_points_csv("\u{feff}x,y,z\n550,0,400\n", "p.csv", 1e-3).unwrap();
        assert_eq!(p[0].position, Vector3::new(0.55, 0.0, 0.4));
        // Without a header.
        let p = parse_points_csv("\u{feff}550,0,400\n", "p.csv", 1e-3).unwrap();
        assert_eq!(p[0].position, Vector3::new(0.55, 0.0, 0.4));
        // Columns are counted without it.
        assert_eq!(
            points_err("\u{feff}x,y,foo\n"),
            "p.csv:1:5: unknown column `foo` (expected x, y, z and optionally id, ax, ay, az)"
        );
        assert_eq!(
            points_err("\u{feff}x,y,z\n1,2,oops\n"),
            "p.csv:2:5: `oops` is not a finite number"
        );
        // Through a zone file that points at it.
        let dir = std::env::temp_dir().join(format!("pickarm-zone-bom-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("fruit.csv"), "\u{feff}x,y,z\n550,0,400\n").unwrap();
        std::fs::write(dir.join("zone.toml"), "[zone]\npoints = \"fruit.csv\"\n").unwrap();
        let z = load_zone_file(&dir.join("zone.toml"), LengthUnit::Millimetre);
        std::fs::remove_dir_all(&dir).ok();
        match z.unwrap().shape {
            ZoneShape::Points(p) => assert_eq!(p[0].position, Vector3::new(0.55, 0.0, 0.4)),
            other => panic!("expected points, got {other:?}"),
        }
    }
}
