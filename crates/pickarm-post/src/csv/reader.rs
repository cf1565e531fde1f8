//! Reads a `results.csv` back into simulation results, one function per step: the
//! header, the column names, the rows, the completeness checks, the series.
use std::collections::BTreeMap;

use nalgebra::{Matrix3, Vector3};
use pickarm_core::mbd::{Freedom, JointSeries, JointType, MarkerSeries, SimulationResults};
use pickarm_core::model::{AngleUnit, DisplayUnits, LengthUnit};
use pickarm_core::spatial::rotation_from_rpy;

use crate::error::{PostError, Result};

/// A located error of a results CSV: `line` is 1-based; `column` (1-based character
/// column, 0 for the whole line) starts the message as `column N: `.
fn csv_error(file: &str, line: usize, column: usize, message: impl std::fmt::Display) -> PostError {
    PostError::Csv {
        file: file.to_string(),
        line: line.max(1),
        message: if column == 0 {
            message.to_string()
        } else {
            format!("column {column}: {message}")
        },
    }
}

/// The line a csv reader's error is on (0 when it names none).
fn line_of(e: &csv::Error) -> usize {
    e.position().map_or(0, |p| p.line() as usize)
}

/// SI factor of a unit written in a column name, and whether it is an angle unit.
fn unit_factor(unit: &str) -> Option<(f64, Option<bool>)> {
    let base = unit.split('/').next().unwrap_or("");
    Some(match base {
        "s" => (1.0, None),
        "mm" => (1e-3, Some(false)),
        "m" => (1.0, Some(false)),
        "deg" => (std::f64::consts::PI / 180.0, Some(true)),
        "rad" => (1.0, Some(true)),
        "N*m" | "N" => (1.0, None),
        _ => return None,
    })
}

/// (object, quantity) -> (column, SI factor, whether the unit is an angle unit).
type Fields = BTreeMap<(String, String), (usize, f64, Option<bool>)>;

/// What the header row says: its line, the column names, and the columns it names.
struct Header {
    line: usize,
    names: Vec<String>,
    /// The display units the columns' units imply.
    display: DisplayUnits,
    fields: Fields,
    /// The objects (joints and markers) in the order of their first column.
    order: Vec<String>,
}

/// Parses a results CSV (`file` names it in errors) into simulation results with
/// unlimited joint ranges (a CSV carries no limits) and no part poses.
///
/// Every error is a [`PostError::Csv`] naming the line (and column): a header without
/// `time [s]` first or without any joint or marker column, a column name twice, half
/// of a marker's vector, a header without rows, a row of the wrong length, a value that
/// is not a finite number, a time not after the previous row's, a column empty in some
/// rows only. A column empty in every row is a series the run does not have (the writer
/// leaves those fields empty), so what [`results_csv`](super::results_csv) writes reads
/// back.
pub fn results_from_csv(text: &str, file: &str) -> Result<SimulationResults> {
    // A leading byte-order mark is not part of the first column name (the csv reader
    // skips one too; stripped here so the header check does not depend on it).
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let mut header = read_header(&mut records, file)?;
    let columns = read_rows(records, &header, file)?;
    // A column without values is a series the run does not have.
    header
        .fields
        .retain(|_, &mut (k, _, _)| !columns[k].is_empty());
    check_plottable(&header, file)?;
    let (joints, markers) = series_of(&header, &columns);
    let name = std::path::Path::new(file)
        .file_stem()
        .map_or("results".into(), |s| s.to_string_lossy().into_owned());
    Ok(SimulationResults {
        name,
        times: columns[0].clone(),
        joints,
        markers,
        part_names: Vec::new(),
        part_geometry: Vec::new(),
        part_declared: Vec::new(),
        part_poses: Vec::new(),
        violations: Vec::new(),
        warnings: Vec::new(),
        floor: None,
        display: header.display,
    })
}

/// The header row: `time [s]` first, then `OBJECT.QUANTITY [unit]` columns.
fn read_header(records: &mut csv::StringRecordsIter<'_, &[u8]>, file: &str) -> Result<Header> {
    let header = match records.next() {
        None => {
            return Err(csv_error(
                file,
                1,
                0,
                "empty file: expected a header `time [s],...`",
            ));
        }
        Some(Err(e)) => return Err(csv_error(file, line_of(&e), 0, &e)),
        Some(Ok(h)) => h,
    };
    let line = header.position().map_or(1, |p| p.line() as usize);
    let names: Vec<String> = header
        .iter()
        .map(|s| pickarm_core::text::formula_unsafe(s.trim()).to_string())
        .collect();
    if names.first().map(String::as_str) != Some("time [s]") {
        return Err(csv_error(
            file,
            line,
            1,
            format!(
                "the first column must be `time [s]`, found `{}`",
                pickarm_core::text::excerpt(names.first().map_or("", |s| s.as_str()))
            ),
        ));
    }
    // The character column where each header field starts.
    let mut starts = Vec::with_capacity(names.len());
    let mut col = 1;
    for raw in header.iter() {
        starts.push(col);
        col += raw.chars().count() + 1;
    }
    let mut parsed = Header {
        line,
        names,
        display: DisplayUnits {
            length: LengthUnit::Metre,
            angle: AngleUnit::Radian,
        },
        fields: BTreeMap::new(),
        order: Vec::new(),
    };
    for (k, &start) in starts.iter().enumerate().skip(1) {
        parse_column_name(&mut parsed, k, start, file)?;
    }
    Ok(parsed)
}

/// Column `k` of the header (starting at character column `start`): its object,
/// quantity and unit, recorded in `header`.
fn parse_column_name(header: &mut Header, k: usize, start: usize, file: &str) -> Result<()> {
    let at = |message: String| csv_error(file, header.line, start, message);
    let name = &header.names[k];
    let shown = pickarm_core::text::excerpt(name);
    let (head, unit) = name
        .rsplit_once(" [")
        .and_then(|(h, u)| u.strip_suffix(']').map(|u| (h, u)))
        .ok_or_else(|| at(format!("column `{shown}` has no [unit]")))?;
    let (object, quantity) = head
        .rsplit_once('.')
        .ok_or_else(|| at(format!("column `{shown}` is not OBJECT.QUANTITY [unit]")))?;
    let (factor, angle) = unit_factor(unit).ok_or_else(|| {
        at(format!(
            "unknown unit `{}` in column `{shown}`",
            pickarm_core::text::excerpt(unit)
        ))
    })?;
    match (angle, unit.split('/').next()) {
        (Some(false), Some("mm")) => header.display.length = LengthUnit::Millimetre,
        (Some(true), Some("deg")) => header.display.angle = AngleUnit::Degree,
        _ => {}
    }
    if !header.order.iter().any(|o| o == object) {
        header.order.push(object.to_string());
    }
    let key = (object.to_string(), quantity.to_string());
    if let Some(&(first, _, _)) = header.fields.get(&key) {
        return Err(at(format!(
            "`{}.{}` appears twice (columns {} and {})",
            pickarm_core::text::excerpt(object),
            pickarm_core::text::excerpt(quantity),
            first + 1,
            k + 1
        )));
    }
    header.fields.insert(key, (k, factor, angle));
    Ok(())
}

/// The rows' values, one vector per column: at least one row, and each column either
/// complete or empty (the writer leaves the fields of a series it does not have empty).
fn read_rows(
    records: csv::StringRecordsIter<'_, &[u8]>,
    header: &Header,
    file: &str,
) -> Result<Vec<Vec<f64>>> {
    let names = &header.names;
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    // Where each column first has an empty value.
    let mut first_empty: Vec<Option<(usize, usize)>> = vec![None; names.len()];
    let mut last_line = header.line;
    for record in records {
        let record = record.map_err(|e| csv_error(file, line_of(&e), 0, &e))?;
        let line = record
            .position()
            .map_or(last_line + 1, |p| p.line() as usize);
        last_line = line;
        read_row(&record, line, names, &mut columns, &mut first_empty, file)?;
    }
    if columns[0].is_empty() {
        return Err(csv_error(
            file,
            header.line,
            0,
            "a header without rows: no instant to plot",
        ));
    }
    for (k, at) in first_empty.iter().enumerate() {
        if let (Some((line, col)), false) = (at, columns[k].is_empty()) {
            return Err(csv_error(
                file,
                *line,
                *col,
                format!(
                    "empty value in column `{}`, which has values in other rows \
                     (a column is either complete or empty)",
                    names[k]
                ),
            ));
        }
    }
    Ok(columns)
}

/// One row (on `line`): as many values as names, each a finite number or empty (noted
/// in `first_empty`), the time after the previous row's; its values go to `columns`.
fn read_row(
    record: &csv::StringRecord,
    line: usize,
    names: &[String],
    columns: &mut [Vec<f64>],
    first_empty: &mut [Option<(usize, usize)>],
    file: &str,
) -> Result<()> {
    if record.len() != names.len() {
        return Err(csv_error(
            file,
            line,
            0,
            format!("expected {} values, found {}", names.len(), record.len()),
        ));
    }
    let mut col = 1;
    for (k, c) in record.iter().enumerate() {
        if k > 0 && c.trim().is_empty() {
            first_empty[k].get_or_insert((line, col));
            col += c.chars().count() + 1;
            continue;
        }
        let v: f64 = c.trim().parse().map_err(|_| {
            csv_error(
                file,
                line,
                col,
                format!(
                    "`{}` is not a number",
                    pickarm_core::text::excerpt(c.trim())
                ),
            )
        })?;
        if !v.is_finite() {
            return Err(csv_error(
                file,
                line,
                col,
                format!(
                    "`{}` in column `{}` is not a finite number",
                    pickarm_core::text::excerpt(c.trim()),
                    pickarm_core::text::excerpt(&names[k])
                ),
            ));
        }
        if k == 0 {
            if let Some(&prev) = columns[0].last() {
                if v <= prev {
                    return Err(csv_error(
                        file,
                        line,
                        col,
                        format!(
                            "time {v} s is not after the previous row's {prev} s \
                             (times must increase from row to row)"
                        ),
                    ));
                }
            }
        }
        columns[k].push(v);
        col += c.chars().count() + 1;
    }
    Ok(())
}

/// Some joint or marker has values, and every marker's vectors are whole.
fn check_plottable(header: &Header, file: &str) -> Result<()> {
    let has = |object: &str, q: &str| {
        header
            .fields
            .contains_key(&(object.to_string(), q.to_string()))
    };
    let mut plottable = false;
    for object in &header.order {
        if has(object, "displacement") {
            plottable = true;
        } else if has(object, "x") {
            plottable = true;
            // A marker's vectors are read whole (or not at all).
            for group in [
                ["x", "y", "z"],
                ["vx", "vy", "vz"],
                ["ax", "ay", "az"],
                ["roll", "pitch", "yaw"],
            ] {
                let Some(given) = group.iter().find(|q| has(object, q)) else {
                    continue;
                };
                if let Some(q) = group.iter().find(|q| !has(object, q)) {
                    return Err(csv_error(
                        file,
                        header.line,
                        0,
                        format!(
                            "marker `{object}` has `{object}.{given}` values but no \
                             `{object}.{q}` values"
                        ),
                    ));
                }
            }
        }
    }
    if !plottable {
        return Err(csv_error(
            file,
            header.line,
            0,
            "no joint (`NAME.displacement [unit]`) or marker (`NAME.x [unit]`) column: \
             nothing to plot",
        ));
    }
    Ok(())
}

/// The joints (objects with a displacement) and markers (objects with a position), in
/// SI units.
fn series_of(header: &Header, columns: &[Vec<f64>]) -> (Vec<JointSeries>, Vec<MarkerSeries>) {
    let fields = &header.fields;
    let get = |object: &str, q: &str| {
        fields
            .get(&(object.to_string(), q.to_string()))
            .map(|&(k, f, _)| columns[k].iter().map(|v| v * f).collect::<Vec<f64>>())
    };
    let mut joints = Vec::new();
    let mut markers = Vec::new();
    for object in &header.order {
        if let Some(&(_, _, angle)) = fields.get(&(object.clone(), "displacement".into())) {
            joints.push(joint_series(object, angle == Some(true), &get));
        } else if fields.contains_key(&(object.clone(), "x".into())) {
            markers.push(marker_series(object, &get));
        }
    }
    (joints, markers)
}

/// A joint's series, rotational when its displacement is in an angle unit; driven
/// when some torque or force is not zero.
fn joint_series(
    object: &str,
    rotational: bool,
    get: &dyn Fn(&str, &str) -> Option<Vec<f64>>,
) -> JointSeries {
    let torque = get(object, "torque")
        .or_else(|| get(object, "force"))
        .unwrap_or_default();
    JointSeries {
        name: object.to_string(),
        kind: if rotational {
            JointType::Revolute
        } else {
            JointType::Translational
        },
        freedom: Some(if rotational {
            Freedom::Rotational
        } else {
            Freedom::Translational
        }),
        limits: [f64::NEG_INFINITY, f64::INFINITY],
        driven: torque.iter().any(|&v| v != 0.0),
        displacement: get(object, "displacement").unwrap_or_default(),
        velocity: get(object, "velocity").unwrap_or_default(),
        acceleration: get(object, "acceleration").unwrap_or_default(),
        torque,
        reaction_force: Vec::new(),
        reaction_torque: Vec::new(),
    }
}

/// A marker's series; a vector the file does not have is empty.
fn marker_series(object: &str, get: &dyn Fn(&str, &str) -> Option<Vec<f64>>) -> MarkerSeries {
    let vec3 = |a: &str, b: &str, c: &str| -> Vec<Vector3<f64>> {
        match (get(object, a), get(object, b), get(object, c)) {
            (Some(x), Some(y), Some(z)) => x
                .iter()
                .zip(&y)
                .zip(&z)
                .map(|((x, y), z)| Vector3::new(*x, *y, *z))
                .collect(),
            _ => Vec::new(),
        }
    };
    let rpy = vec3("roll", "pitch", "yaw");
    MarkerSeries {
        name: object.to_string(),
        part: String::new(),
        position: vec3("x", "y", "z"),
        velocity: vec3("vx", "vy", "vz"),
        acceleration: vec3("ax", "ay", "az"),
        orientation: rpy
            .iter()
            .map(|v| rotation_from_rpy([v.x, v.y, v.z]))
            .collect::<Vec<Matrix3<f64>>>(),
    }
}
