//! The seed paper's four joint drives (corrected), against closed forms.

use super::super::{DriveFunction, SplineTables};
use super::{close, expr};

/// Corrected drives with their closed forms: (text, amplitude, rate, offset), all in
/// degrees: `amplitude*sin(rate*t - 90) + offset`.
const DRIVES: [(&str, f64, f64, f64); 4] = [
    ("180d*sin(75d*time - 90d) + 180d", 180.0, 75.0, 180.0),
    ("-45d*sin(180d*time - 90d) - 45d", -45.0, 180.0, -45.0),
    ("-30d*sin(145d*time - 90d) - 30d", -30.0, 145.0, -30.0),
    ("80d*sin(145d*time - 90d) + 80d", 80.0, 145.0, 80.0),
];

fn rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Value, first and second derivative of `a*sin(w*t - 90 deg) + b` (degrees in).
fn closed_form(a: f64, w: f64, b: f64, t: f64) -> [f64; 3] {
    let (a, w, b) = (rad(a), rad(w), rad(b));
    let phase = w * t - rad(90.0);
    [
        a * phase.sin() + b,
        a * w * phase.cos(),
        -a * w * w * phase.sin(),
    ]
}

#[test]
fn drives_at_paper_times() {
    for (src, a, w, b) in DRIVES {
        let drive = DriveFunction::new(&expr(src), SplineTables::empty()).unwrap();
        for t in [0.0, 1.0, 2.4, 5.0] {
            let s = drive.eval(t).unwrap();
            let [v, d1, d2] = closed_form(a, w, b, t);
            close(s.value, v, 1e-14);
            close(s.d1, d1, 1e-14);
            close(s.d2, d2, 1e-14);
        }
        // All four start at the assembled pose.
        assert!(drive.eval(0.0).unwrap().value.abs() < 1e-15, "{src}");
    }
}

#[test]
fn waist_reaches_360_degrees_at_2_4_s() {
    let drive = DriveFunction::new(&expr(DRIVES[0].0), SplineTables::empty()).unwrap();
    close(
        drive.eval(2.4).unwrap().value,
        2.0 * std::f64::consts::PI,
        1e-15,
    );
    // Peak rate 180 * 75 * pi / 180 deg/s = 235.6 deg/s, at t = 1.2 s.
    close(drive.eval(1.2).unwrap().d1.to_degrees(), 235.619449, 1e-8);
    // Shoulder at 5 s: -90 deg.
    let shoulder = DriveFunction::new(&expr(DRIVES[1].0), SplineTables::empty()).unwrap();
    close(shoulder.eval(5.0).unwrap().value.to_degrees(), -90.0, 1e-12);
}

#[test]
fn drive_derivatives_match_central_differences() {
    let h = 1e-5;
    for (src, ..) in DRIVES {
        let drive = DriveFunction::new(&expr(src), SplineTables::empty()).unwrap();
        for i in 0..=200 {
            let t = 5.0 * f64::from(i) / 200.0;
            let s = drive.eval(t).unwrap();
            let (lo, hi) = (drive.eval(t - h).unwrap(), drive.eval(t + h).unwrap());
            let fd1 = (hi.value - lo.value) / (2.0 * h);
            let fd2 = (hi.d1 - lo.d1) / (2.0 * h);
            assert!((s.d1 - fd1).abs() < 1e-7, "{src} at {t}: {} vs {fd1}", s.d1);
            assert!((s.d2 - fd2).abs() < 1e-6, "{src} at {t}: {} vs {fd2}", s.d2);
        }
    }
}

#[test]
fn derivative_of_the_drive_stays_cheap() {
    let waist = expr(DRIVES[0].0);
    let d1 = waist.derivative();
    let d2 = d1.derivative();
    let k = rad(180.0) * rad(75.0);
    assert_eq!(d1.to_string(), format!("{k}*cos(75d*time - 90d)"));
    assert_eq!(
        d2.to_string(),
        format!("{}*sin(75d*time - 90d)", -k * rad(75.0))
    );
    let tables = SplineTables::empty();
    // time, *75d, -90d, sin, *180d, +180d
    assert_eq!(waist.compile(tables).unwrap().len(), 6);
    assert_eq!(d1.compile(tables).unwrap().len(), 5);
    assert_eq!(d2.compile(tables).unwrap().len(), 5);
}
