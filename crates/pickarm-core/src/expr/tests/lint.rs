//! The unit lint on the paper's printed drives and their corrections.

use super::super::{LintMode, Span, Warning};
use super::expr;

fn messages(src: &str, mode: LintMode) -> Vec<(String, &str)> {
    expr(src)
        .lint(mode)
        .into_iter()
        .map(|w: Warning| (w.message, &src[w.span.range()]))
        .collect()
}

#[test]
fn printed_waist_drive_lacks_the_degree_unit() {
    let src = "180 * sin(75d * time - 90d) + 180d";
    let w = expr(src).lint(LintMode::Revolute);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].message
            .contains("180 rad (10313 deg): did you mean 180d?"),
        "{}",
        w[0].message
    );
    assert_eq!(w[0].span, Span::new(0, 3));
    assert_eq!(
        w[0].render(src),
        format!("{}\n  {src}\n  ^^^", w[0].message)
    );
}

#[test]
fn printed_shoulder_drive_lacks_the_degree_unit() {
    let m = messages("-45 * sin(180d * time - 90d) - 45d", LintMode::Revolute);
    assert_eq!(m.len(), 1, "{m:?}");
    assert!(
        m[0].0.contains("-45 rad (-2578 deg): did you mean -45d?"),
        "{}",
        m[0].0
    );
    assert_eq!(m[0].1, "-45");
}

#[test]
fn printed_wrist_drive_adds_seconds_to_an_angle() {
    let m = messages("80d * sin(145d - time - 90d) + 80d", LintMode::Revolute);
    assert_eq!(
        m,
        vec![(
            "seconds added to an angle: did you mean 145d*time?".to_string(),
            "145d - time"
        )]
    );
}

#[test]
fn printed_elbow_drive_and_all_corrected_drives_are_clean() {
    for src in [
        "-30d * sin(145d * time - 90d) - 30d",
        "180d*sin(75d*time - 90d) + 180d",
        "-45d*sin(180d*time - 90d) - 45d",
        "-30d*sin(145d*time - 90d) - 30d",
        "80d*sin(145d*time - 90d) + 80d",
    ] {
        assert_eq!(expr(src).lint(LintMode::Revolute), vec![], "{src}");
        assert_eq!(expr(src).lint(LintMode::Translational), vec![], "{src}");
    }
}

#[test]
fn trig_of_bare_time() {
    let m = messages("0.5*sin(time) + cos(-TIME)", LintMode::Revolute);
    assert_eq!(m.len(), 2, "{m:?}");
    assert_eq!(m[0].1, "sin(time)");
    assert!(m[0].0.starts_with("sin of bare TIME"));
    assert_eq!(m[1].1, "cos(-TIME)");
    // A rate is fine.
    assert!(
        expr("sin(2*time) + cos(30d*time)")
            .lint(LintMode::Revolute)
            .is_empty()
    );
}

#[test]
fn other_angle_positions_and_modes() {
    // Offsets, STEP ends, SHF amplitude in a revolute drive.
    let m = messages(
        "step(time, 0, 0, 1, 90) + shf(time, 0, 45, 1, 0, 0) + 200",
        LintMode::Revolute,
    );
    let spans: Vec<&str> = m.iter().map(|(_, s)| *s).collect();
    assert_eq!(spans, vec!["90", "45", "200"], "{m:?}");
    assert!(m[0].0.contains("90 rad (5157 deg): did you mean 90d?"));
    // Small bare angles and unit-carrying products are fine.
    assert!(
        expr("0.5*sin(2*time) + 1")
            .lint(LintMode::Revolute)
            .is_empty()
    );
    assert!(
        expr("180*dtor*sin(2*time)")
            .lint(LintMode::Revolute)
            .is_empty()
    );
    assert!(expr("10*pi*time").lint(LintMode::Revolute).is_empty());
    // Translational: lengths are not angles, but the TIME rules hold.
    let printed = "180 * sin(75d * time - 90d) + 180d";
    assert!(expr(printed).lint(LintMode::Translational).is_empty());
    assert_eq!(
        messages("100*sin(30d - time)", LintMode::Translational).len(),
        1
    );
    assert!(expr(printed).lint(LintMode::None).is_empty());
    assert!(
        expr("sin(time) + 145d - time")
            .lint(LintMode::None)
            .is_empty()
    );
    // TIME plus a compound angle suggests a parenthesised rate.
    let m = messages("sin(time + 2*pi)", LintMode::Revolute);
    assert_eq!(m[0].0, "seconds added to an angle: did you mean 2*pi*time?");
}
