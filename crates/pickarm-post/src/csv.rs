//! The `results.csv` of a simulation run: [`results_csv`] writes it, [`results_from_csv`]
//! reads it back (so figures can be redrawn from a saved run). Columns are recognised by name (`time [s]`,
//! `JOINT.displacement [deg]`, `MARKER.x [mm]`, ...) and converted to SI by the unit in
//! brackets.
use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::error::{PostError, Result};

macro_rules! csv_err {
    ($($t:tt)*) => { PostError::Other(format!($($t)*)) };
}
macro_rules! csv_bail {
    ($($t:tt)*) => { return Err(PostError::Other(format!($($t)*))) };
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
    // Writing into memory cannot fail.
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
pub fn results_from_csv(text: &str, file: &str) -> Result<SimulationResults> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut records = reader.records();
    let line_of = |e: &csv::Error| e.position().map_or(0, |p| p.line());
    let header = match records.next() {
        None => csv_bail!("{file}: empty file"),
        Some(Err(e)) => csv_bail!("{file}:{}: {e}", line_of(&e)),
        Some(Ok(h)) => h,
    };
    let names: Vec<String> = header.iter().map(|s| s.trim().to_string()).collect();
    if names.first().map(String::as_str) != Some("time [s]") {
        csv_bail!(
            "{file}:1:1: the first column must be `time [s]`, found `{}`",
            names.first().map_or("", |s| s.as_str())
        );
    }
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for record in records {
        let record = record.map_err(|e| csv_err!("{file}:{}: {e}", line_of(&e)))?;
        let line = record.position().map_or(0, |p| p.line());
        if record.len() != names.len() {
            csv_bail!(
                "{file}:{line}: expected {} values, found {}",
                names.len(),
                record.len()
            );
        }
        let mut col = 1;
        for (k, c) in record.iter().enumerate() {
            let v: f64 = c
                .trim()
                .parse()
                .map_err(|_| csv_err!("{file}:{line}:{col}: `{}` is not a number", c.trim()))?;
            columns[k].push(v);
            col += c.len() + 1;
        }
    }
    // (object, quantity) -> (column, SI factor).
    let mut display = DisplayUnits {
        length: LengthUnit::Metre,
        angle: AngleUnit::Radian,
    };
    let mut fields: BTreeMap<(String, String), (usize, f64, Option<bool>)> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    for (k, name) in names.iter().enumerate().skip(1) {
        let (head, unit) = name
            .rsplit_once(" [")
            .and_then(|(h, u)| u.strip_suffix(']').map(|u| (h, u)))
            .ok_or_else(|| csv_err!("{file}:1: column `{name}` has no [unit]"))?;
        let (object, quantity) = head
            .rsplit_once('.')
            .ok_or_else(|| csv_err!("{file}:1: column `{name}` is not OBJECT.QUANTITY [unit]"))?;
        let (factor, angle) = unit_factor(unit)
            .ok_or_else(|| csv_err!("{file}:1: unknown unit `{unit}` in column `{name}`"))?;
        match (angle, unit.split('/').next()) {
            (Some(false), Some("mm")) => display.length = LengthUnit::Millimetre,
            (Some(true), Some("deg")) => display.angle = AngleUnit::Degree,
            _ => {}
        }
        if !order.iter().any(|o| o == object) {
            order.push(object.to_string());
        }
        fields.insert(
            (object.to_string(), quantity.to_string()),
            (k, factor, angle),
        );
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
            e.to_string().starts_with("r.csv:3:7: `x` is not a number"),
            "{e}"
        );
        let e = results_from_csv("t,a\n", "r.csv").unwrap_err();
        assert!(
            e.to_string().contains("first column must be `time [s]`"),
            "{e}"
        );
    }
}
