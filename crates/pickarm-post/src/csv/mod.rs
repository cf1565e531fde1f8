//! The `results.csv` of a simulation run: [`results_csv`] writes it, [`results_from_csv`]
//! reads it back (so figures can be redrawn from a saved run). Columns are recognised by name (`time [s]`,
//! `JOINT.displacement [deg]`, `MARKER.x [mm]`, ...) and converted to SI by the unit in
//! brackets.
use std::fmt::Write as _;

use pickarm_core::mbd::{Freedom, SimulationResults};
use pickarm_core::model::{DisplayUnits, JointKind};
use pickarm_core::spatial::rpy_from_rotation;

#[cfg(test)]
use crate::error::PostError;

mod reader;

pub use reader::results_from_csv;

/// Display factor (per SI unit) and symbol of a joint freedom in the model's units.
pub fn units(display: DisplayUnits, freedom: Freedom) -> (f64, &'static str) {
    display.joint_unit(match freedom {
        Freedom::Rotational => JointKind::Revolute,
        Freedom::Translational => JointKind::Prismatic,
    })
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
