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

use serde::Deserialize;
use toml::Spanned;

use super::error::{WorkspaceError, located};
use super::zone::Zone;
use super::zone_table::{ZoneSpec, compile_zone};
use crate::model::LengthUnit;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::workspace::reach::Approach;
    use crate::workspace::zone::ZoneShape;
    use crate::workspace::zone_points::parse_points_csv;
    use nalgebra::Vector3;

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
