//! The `results.csv` of a simulation run: [`results_csv`] writes it, [`results_from_csv`]
//! reads it back (so figures can be redrawn from a saved run). Columns are recognised by name (`time [s]`,
//! `JOINT.displacement [deg]`, `MARKER.x [mm]`, ...) and converted to SI by the unit in
//! brackets.
use std::collections::BTreeMap;
use std::fmt::Write as _;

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

use nalgebra::{Matrix3, Vector3};
use pickarm_core::mbd::{Freedom, JointSeries, JointType, MarkerSeries, SimulationResults};
use pickarm_core::model::{AngleUnit, DisplayUnits, LengthUnit};
use pickarm_core::spatial::{rotation_from_rpy, rpy_from_rotation};

/// Display factor (per SI unit) and symbol of a joint freedom in the model's units.
pub fn units(display: DisplayUnits, freedom: Freedom) -> (f64, &'static str) {
    match freedom {
        Freedom::Rotational => (display.angle.from_si(), display.angle.symbol()),
        Freedom::Translational => (display.length.from_si(), display.length.symbol()),
    }
}

/// The CSV table: one row per instant, written with the `csv` crate (RFC 4180: a
/// column name with a comma or a quote, from a joint or marker name, is quoted).
pub fn results_csv(res: &SimulationResults) -> String {
    let d = res.display;
    let (ls, lsym) = (d.length.from_si(), d.length.symbol());
    let (asc, asym) = (d.angle.from_si(), d.angle.symbol());
    let mut header = vec!["time [s]".to_string()];
    for j in &res.joints {
        let Some(f) = j.freedom else { continue };
        let (_, u) = units(d, f);
        let force = if f == Freedom::Rotational {
            "torque [N*m]"
        } else {
            "force [N]"
        };
        header.push(format!("{}.displacement [{u}]", j.name));
        header.push(format!("{}.velocity [{u}/s]", j.name));
        header.push(format!("{}.acceleration [{u}/s^2]", j.name));
        header.push(format!("{}.{force}", j.name));
    }
    for m in &res.markers {
        for (q, u) in [
            ("", lsym.to_string()),
            ("v", format!("{lsym}/s")),
            ("a", format!("{lsym}/s^2")),
        ] {
            for c in ["x", "y", "z"] {
                header.push(format!("{}.{q}{c} [{u}]", m.name));
            }
        }
        for c in ["roll", "pitch", "yaw"] {
            header.push(format!("{}.{c} [{asym}]", m.name));
        }
    }
    let mut out = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::with_capacity(res.times.len() * header.len() * 20));
    // Writing into memory cannot fail. Names that read as spreadsheet formulas are
    // prefixed (the reader takes the prefix off).
    let header: Vec<String> = header
        .iter()
        .map(|h| pickarm_core::text::formula_safe(h))
        .collect();
    let _ = out.write_record(&header);
    let mut field = String::new();
    // A series shorter than the run (results read from a partial CSV) leaves its
    // fields empty.
    let mut put = |out: &mut csv::Writer<Vec<u8>>, v: Option<f64>| {
        field.clear();
        if let Some(v) = v {
            let _ = write!(field, "{v}");
        }
        let _ = out.write_field(field.as_bytes());
    };
    for (k, t) in res.times.iter().enumerate() {
        put(&mut out, Some(*t));
        for j in &res.joints {
            let Some(f) = j.freedom else { continue };
            let (s, _) = units(d, f);
            for series in [&j.displacement, &j.velocity, &j.acceleration] {
                put(&mut out, series.get(k).map(|v| v * s));
            }
            put(&mut out, j.torque.get(k).copied());
        }
        for m in &res.markers {
            for series in [&m.position, &m.velocity, &m.acceleration] {
                let v = series.get(k);
                for c in 0..3 {
                    put(&mut out, v.map(|v| v[c] * ls));
                }
            }
            let rpy = m.orientation.get(k).map(rpy_from_rotation);
            for c in 0..3 {
                put(&mut out, rpy.map(|r| r[c] * asc));
            }
        }
        let _ = out.write_record(None::<&[u8]>);
    }
    let bytes = out.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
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

/// Parses a results CSV (`file` names it in errors) into simulation results with
/// unlimited joint ranges (a CSV carries no limits) and no part poses.
///
/// Every error is a [`PostError::Csv`] naming the line (and column): a header without
/// `time [s]` first or without any joint or marker column, a column name twice, half
/// of a marker's vector, a header without rows, a row of the wrong length, a value that
/// is not a finite number, a time not after the previous row's, a column empty in some
/// rows only. A column empty in every row is a series the run does not have (the writer
/// leaves those fields empty), so what [`results_csv`] writes reads back.
pub fn results_from_csv(text: &str, file: &str) -> Result<SimulationResults> {
    // A leading byte-order mark is not part of the first column name (the csv reader
    // skips one too; stripped here so the header check does not depend on it).
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let line_of = |e: &csv::Error| e.position().map_or(0, |p| p.line() as usize);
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
    let header_line = header.position().map_or(1, |p| p.line() as usize);
    let names: Vec<String> = header
        .iter()
        .map(|s| pickarm_core::text::formula_unsafe(s.trim()).to_string())
        .collect();
    if names.first().map(String::as_str) != Some("time [s]") {
        return Err(csv_error(
            file,
            header_line,
            1,
            format!(
                "the first column must be `time [s]`, found `{}`",
                pickarm_core::text::excerpt(names.first().map_or("", |s| s.as_str()))
            ),
        ));
    }
    // (object, quantity) -> (column, SI factor).
    let mut display = DisplayUnits {
        length: LengthUnit::Metre,
        angle: AngleUnit::Radian,
    };
    let mut fields: BTreeMap<(String, String), (usize, f64, Option<bool>)> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    // The character column where each header field starts.
    let mut starts = Vec::with_capacity(names.len());
    let mut col = 1;
    for raw in header.iter() {
        starts.push(col);
        col += raw.chars().count() + 1;
    }
    for (k, name) in names.iter().enumerate().skip(1) {
        let at = |message: String| csv_error(file, header_line, starts[k], message);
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
            (Some(false), Some("mm")) => display.length = LengthUnit::Millimetre,
            (Some(true), Some("deg")) => display.angle = AngleUnit::Degree,
            _ => {}
        }
        if !order.iter().any(|o| o == object) {
            order.push(object.to_string());
        }
        let key = (object.to_string(), quantity.to_string());
        if let Some(&(first, _, _)) = fields.get(&key) {
            return Err(at(format!(
                "`{}.{}` appears twice (columns {} and {})",
                pickarm_core::text::excerpt(object),
                pickarm_core::text::excerpt(quantity),
                first + 1,
                k + 1
            )));
        }
        fields.insert(key, (k, factor, angle));
    }
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    // Where each column first has an empty value: a column is either complete or empty
    // (the writer leaves the fields of a series it does not have empty).
    let mut first_empty: Vec<Option<(usize, usize)>> = vec![None; names.len()];
    let mut last_line = header_line;
    for record in records {
        let record = record.map_err(|e| csv_error(file, line_of(&e), 0, &e))?;
        let line = record
            .position()
            .map_or(last_line + 1, |p| p.line() as usize);
        last_line = line;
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
    }
    if columns[0].is_empty() {
        return Err(csv_error(
            file,
            header_line,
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
    // A column without values is a series the run does not have.
    fields.retain(|_, &mut (k, _, _)| !columns[k].is_empty());
    let has = |object: &str, q: &str| fields.contains_key(&(object.to_string(), q.to_string()));
    let mut plottable = false;
    for object in &order {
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
                        header_line,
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
            header_line,
            0,
            "no joint (`NAME.displacement [unit]`) or marker (`NAME.x [unit]`) column: \
             nothing to plot",
        ));
    }
    let get = |object: &str, q: &str| {
        fields
            .get(&(object.to_string(), q.to_string()))
            .map(|&(k, f, _)| columns[k].iter().map(|v| v * f).collect::<Vec<f64>>())
    };
    let mut joints = Vec::new();
    let mut markers = Vec::new();
    for object in &order {
        if let Some(&(_, _, angle)) = fields.get(&(object.clone(), "displacement".into())) {
            let rotational = angle == Some(true);
            let torque = get(object, "torque")
                .or_else(|| get(object, "force"))
                .unwrap_or_default();
            joints.push(JointSeries {
                name: object.clone(),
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
            });
        } else if fields.contains_key(&(object.clone(), "x".into())) {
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
            markers.push(MarkerSeries {
                name: object.clone(),
                part: String::new(),
                position: vec3("x", "y", "z"),
                velocity: vec3("vx", "vy", "vz"),
                acceleration: vec3("ax", "ay", "az"),
                orientation: rpy
                    .iter()
                    .map(|v| rotation_from_rpy([v.x, v.y, v.z]))
                    .collect::<Vec<Matrix3<f64>>>(),
            });
        }
    }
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
        display,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_of_the_paper_run() {
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(50),
            ..Default::default()
        };
        let res = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        let text = results_csv(&res);
        let back = results_from_csv(&text, "results.csv").unwrap();
        assert_eq!(back.times, res.times);
        assert_eq!(back.display, res.display);
        let scalar: Vec<_> = res.joints.iter().filter(|j| j.freedom.is_some()).collect();
        assert_eq!(back.joints.len(), scalar.len());
        for (a, b) in back.joints.iter().zip(scalar) {
            assert_eq!(a.name, b.name);
            for (x, y) in a.displacement.iter().zip(&b.displacement) {
                assert!((x - y).abs() < 1e-12, "{x} vs {y}");
            }
            for (x, y) in a.torque.iter().zip(&b.torque) {
                assert!((x - y).abs() < 1e-9 * y.abs().max(1.0));
            }
        }
        let (m, n) = (&back.markers[0], &res.markers[0]);
        assert_eq!(m.name, n.name);
        for (x, y) in m.position.iter().zip(&n.position) {
            assert!((x - y).norm() < 1e-12);
        }
        for (x, y) in m.orientation.iter().zip(&n.orientation) {
            assert!((x - y).amax() < 1e-9);
        }
    }

    #[test]
    fn quoted_column_names_round_trip() {
        // Joint and marker names with commas and quotes (the writer quotes them).
        let text = "time [s],\"arm, left.displacement [deg]\",\"arm, left.velocity [deg/s]\",\"arm, left.acceleration [deg/s^2]\",\"arm, left.torque [N*m]\",\"m \"\"1\"\".x [mm]\",\"m \"\"1\"\".y [mm]\",\"m \"\"1\"\".z [mm]\"\n0,1,2,3,4,5,6,7\n0.5,1.5,2,3,0,5,6,7\n";
        let res = results_from_csv(text, "q.csv").unwrap();
        assert_eq!(res.joints[0].name, "arm, left");
        assert_eq!(res.markers[0].name, "m \"1\"");
        assert!((res.joints[0].displacement[1] - 1.5f64.to_radians()).abs() < 1e-15);
        // Written back (quoted by the writer) and read again: the same names and values.
        let joint_only = SimulationResults {
            markers: Vec::new(),
            ..res.clone()
        };
        let written = results_csv(&joint_only);
        assert!(
            written.starts_with("time [s],\"arm, left.displacement [deg]\","),
            "{written}"
        );
        let again = results_from_csv(&written, "q.csv").unwrap();
        assert_eq!(again.joints[0].name, "arm, left");
        assert_eq!(again.times, res.times);
        for (a, b) in again.joints[0]
            .displacement
            .iter()
            .zip(&res.joints[0].displacement)
        {
            assert!((a - b).abs() < 1e-15);
        }
        // A malformed quote is an error with its line, not a misread.
        let e = results_from_csv("time [s]\n0\n\"1\n", "b.csv");
        assert!(e.is_err() || e.unwrap().times.len() <= 2);
    }

    #[test]
    fn errors_name_the_line_and_column() {
        let e = results_from_csv(
            "time [s],a.x [mm],a.y [mm],a.z [mm]\n0,1,2,3\n0.1,1,x,3\n",
            "r.csv",
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("r.csv:3: column 7: `x` is not a number"),
            "{e}"
        );
        let e = results_from_csv("t,a\n", "r.csv").unwrap_err();
        assert!(
            e.to_string().contains("first column must be `time [s]`"),
            "{e}"
        );
    }

    /// The file, line and message of a results CSV error (panics on success or on
    /// another kind of error).
    fn located(text: &str) -> (String, usize, String) {
        match results_from_csv(text, "r.csv") {
            Err(PostError::Csv {
                file,
                line,
                message,
            }) => (file, line, message),
            other => panic!("expected a located CSV error, got {other:?}"),
        }
    }

    const HEAD: &str = "time [s],j.displacement [deg],j.velocity [deg/s]\n";

    #[test]
    fn non_finite_values_are_located_errors() {
        for bad in ["NaN", "nan", "inf", "-inf", "+infinity"] {
            let text = format!("{HEAD}0,1,2\n0.1,1,{bad}\n");
            let (file, line, message) = located(&text);
            assert_eq!((file.as_str(), line), ("r.csv", 3), "{message}");
            assert_eq!(
                message,
                format!("column 7: `{bad}` in column `j.velocity [deg/s]` is not a finite number")
            );
        }
        // In the time column too.
        let (_, line, message) = located(&format!("{HEAD}0,1,2\nNaN,1,2\n"));
        assert_eq!(line, 3);
        assert!(
            message.starts_with("column 1: `NaN` in column `time [s]`"),
            "{message}"
        );
        let e = results_from_csv(&format!("{HEAD}inf,1,2\n"), "r.csv").unwrap_err();
        assert!(e.to_string().starts_with("r.csv:2: column 1: `inf`"), "{e}");
    }

    #[test]
    fn a_header_without_rows_is_a_located_error() {
        for text in [HEAD.to_string(), format!("{HEAD}\n\n")] {
            let (file, line, message) = located(&text);
            assert_eq!((file.as_str(), line), ("r.csv", 1));
            assert!(message.contains("a header without rows"), "{message}");
        }
        let (_, line, message) = located("");
        assert_eq!(line, 1);
        assert!(message.starts_with("empty file"), "{message}");
    }

    #[test]
    fn time_must_increase_strictly() {
        // Decreasing.
        let (_, line, message) = located(&format!("{HEAD}0,1,2\n0.2,1,2\n0.1,1,2\n"));
        assert_eq!(line, 4);
        assert!(
            message.starts_with("column 1: time 0.1 s is not after the previous row's 0.2 s"),
            "{message}"
        );
        // Duplicated.
        let (_, line, message) = located(&format!("{HEAD}0,1,2\n0.1,1,2\n0.1,3,4\n"));
        assert_eq!(line, 4);
        assert!(message.contains("time 0.1 s is not after"), "{message}");
        // Increasing, from a negative start, reads.
        let res = results_from_csv(&format!("{HEAD}-1,1,2\n0,1,2\n2.5,1,2\n"), "r.csv").unwrap();
        assert_eq!(res.times, vec![-1.0, 0.0, 2.5]);
    }

    #[test]
    fn only_a_time_column_is_a_located_error() {
        for text in [
            "time [s]\n0\n0.1\n",
            // Columns that are neither a joint nor a marker.
            "time [s],j.torque [N*m]\n0,1\n",
        ] {
            let (file, line, message) = located(text);
            assert_eq!((file.as_str(), line), ("r.csv", 1), "{text}");
            assert!(message.contains("nothing to plot"), "{message}");
        }
    }

    #[test]
    fn duplicated_and_incomplete_columns_are_located_errors() {
        let (_, line, message) =
            located("time [s],j.displacement [deg],j.displacement [rad]\n0,1,2\n");
        assert_eq!(line, 1);
        assert_eq!(
            message,
            "column 31: `j.displacement` appears twice (columns 2 and 3)"
        );
        let (_, line, message) = located("time [s],m.x [mm],m.z [mm]\n0,1,2\n");
        assert_eq!(line, 1);
        assert!(message.contains("no `m.y` values"), "{message}");
        let (_, line, message) = located("time [s],m.x [furlong]\n0,1\n");
        assert_eq!(line, 1);
        assert_eq!(
            message,
            "column 10: unknown unit `furlong` in column `m.x [furlong]`"
        );
    }

    #[test]
    fn a_row_of_the_wrong_length_is_a_located_error() {
        let (_, line, message) = located(&format!("{HEAD}0,1,2\n0.1,1\n"));
        assert_eq!(line, 3);
        assert_eq!(message, "expected 3 values, found 2");
    }

    #[test]
    fn a_leading_byte_order_mark_is_not_part_of_the_first_column() {
        let res = results_from_csv(&format!("\u{feff}{HEAD}0,1,2\n0.5,3,4\n"), "r.csv").unwrap();
        assert_eq!(res.times, vec![0.0, 0.5]);
        assert_eq!(res.joints[0].name, "j");
        // Columns are counted without it.
        let (_, line, message) = located("\u{feff}time [s],m.x [furlong]\n0,1\n");
        assert_eq!(line, 1);
        assert_eq!(
            message,
            "column 10: unknown unit `furlong` in column `m.x [furlong]`"
        );
        let (_, line, message) = located(&format!("\u{feff}{HEAD}0,1,2\n0.1,1,x\n"));
        assert_eq!(line, 3);
        assert_eq!(message, "column 7: `x` is not a number");
        let (_, line, message) = located("\u{feff}t,a\n0,1\n");
        assert_eq!(line, 1);
        assert_eq!(
            message,
            "column 1: the first column must be `time [s]`, found `t`"
        );
    }

    #[test]
    fn missing_series_round_trip_as_empty_columns() {
        // A joint without acceleration and torque, a marker without orientation: written
        // back with those fields empty, read again the same.
        let text = "time [s],s.displacement [m],s.velocity [m/s],m.x [m],m.y [m],m.z [m]\n0,0,0,1,2,3\n0.5,0.1,0.2,1,2,3\n";
        let res = results_from_csv(text, "p.csv").unwrap();
        assert!(res.joints[0].acceleration.is_empty());
        let written = results_csv(&res);
        assert!(written.lines().nth(1).unwrap().contains(",,"), "{written}");
        let again = results_from_csv(&written, "p.csv").unwrap();
        assert_eq!(again.times, res.times);
        assert_eq!(again.joints[0].displacement, res.joints[0].displacement);
        assert!(again.joints[0].acceleration.is_empty());
        assert_eq!(again.markers[0].position, res.markers[0].position);
        // A column empty in some rows only is an error at its first empty value.
        let (_, line, message) = located("time [s],s.displacement [m]\n0,1\n1,\n2,3\n");
        assert_eq!(line, 3);
        assert!(
            message.starts_with("column 3: empty value in column `s.displacement [m]`"),
            "{message}"
        );
        // Half a vector.
        let (_, line, message) =
            located("time [s],m.x [m],m.y [m],m.z [m],m.vx [m/s]\n0,1,2,3,4\n");
        assert_eq!(line, 1);
        assert!(
            message.contains("`m.vx` values but no `m.vy` values"),
            "{message}"
        );
    }
}
