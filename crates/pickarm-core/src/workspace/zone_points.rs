//! Points files of a zone: fruit positions as CSV, each with an optional approach.
use nalgebra::Vector3;

use super::error::{WorkspaceError, located};
use super::zone::ZonePoint;
use crate::csv_header::Row;

/// The columns a points file's header may name.
const POINT_COLUMNS: crate::csv_header::Columns<'static> = crate::csv_header::Columns {
    known: &["id", "x", "y", "z", "ax", "ay", "az"],
    required: &["x", "y", "z"],
    groups: &[("approach", &["ax", "ay", "az"])],
    expected: "x, y, z and optionally id, ax, ay, az",
};

/// Parses `x,y,z[,ax,ay,az]` rows (optional header naming the columns, in any order;
/// `#` comments; RFC 4180 quoting; a leading byte-order mark is skipped). An `id` column
/// (a picking scenario's fruit file is a zone file too) names the points in the coverage
/// report.
pub(super) fn parse_points_csv(
    text: &str,
    file: &str,
    ls: f64,
) -> Result<Vec<ZonePoint>, WorkspaceError> {
    use crate::csv_header::{check_header, rows, strip_bom};
    let text = strip_bom(text);
    let mut columns: Option<Vec<String>> = None;
    let mut out = Vec::new();
    for row in rows(text) {
        let row = row.map_err(|(at, message)| located(file, text, at, message))?;
        // The first row is a header when none of its cells is a number.
        if out.is_empty()
            && columns.is_none()
            && !row.cells.iter().any(|f| f.text.parse::<f64>().is_ok())
        {
            let names = check_header(&row, &POINT_COLUMNS)
                .map_err(|(at, message)| located(file, text, at, message))?;
            columns = Some(names);
            continue;
        }
        let row = PointRow {
            file,
            text,
            row: &row,
        };
        let names = row.column_names(columns.as_deref())?;
        let point = row.parse_point(&names, ls, out.len() + 1)?;
        out.push(point);
    }
    if out.is_empty() {
        return Err(located(file, text, 0, "points file has no points"));
    }
    Ok(out)
}

/// One data row of a points file, and the text it is in.
struct PointRow<'a> {
    file: &'a str,
    text: &'a str,
    row: &'a Row,
}

impl PointRow<'_> {
    /// The column of each cell: the header's, else x, y, z (and ax, ay, az) for a row of
    /// 3 (or 6) values.
    fn column_names<'n>(
        &self,
        columns: Option<&'n [String]>,
    ) -> Result<Vec<&'n str>, WorkspaceError> {
        let (file, text, start, fields) = (self.file, self.text, self.row.start, &self.row.cells);
        let all = ["x", "y", "z", "ax", "ay", "az"];
        match columns {
            Some(names) if names.len() == fields.len() => {
                Ok(names.iter().map(String::as_str).collect())
            }
            Some(names) => Err(located(
                file,
                text,
                start,
                format!(
                    "expected {n} comma-separated values (the header has {n} columns), got {}",
                    fields.len(),
                    n = names.len()
                ),
            )),
            None if fields.len() == 3 || fields.len() == 6 => Ok(all[..fields.len()].to_vec()),
            None => Err(located(
                file,
                text,
                start,
                format!(
                    "expected 3 (x,y,z) or 6 (x,y,z,ax,ay,az) comma-separated values, got {}",
                    fields.len()
                ),
            )),
        }
    }

    /// The row's point: finite coordinates (file unit, `ls` m each), an approach that is
    /// not zero, its `id` or else its number `index`.
    fn parse_point(
        &self,
        names: &[&str],
        ls: f64,
        index: usize,
    ) -> Result<ZonePoint, WorkspaceError> {
        let (file, text, start) = (self.file, self.text, self.row.start);
        let mut v = std::collections::HashMap::new();
        let mut id = None;
        for (name, f) in names.iter().zip(&self.row.cells) {
            if *name == "id" {
                id = Some(f.text.clone());
                continue;
            }
            let at = f.offset;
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
                        format!("`{}` is not a finite number", crate::text::excerpt(&f.text)),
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
        let id = id.unwrap_or_else(|| index.to_string());
        Ok(ZonePoint {
            id,
            position,
            approach,
        })
    }
}
