//! Model files: units, conversion to SI, and errors that point at the file position.
use pickarm_core::model::{JointKind, ModelError, SourcePos, builtin_model, load_model_str};

const GOOD: &str = r#"name = "t"
[units]
length = "mm"
angle = "deg"
[robot]
base = { translation = [0, 0, 340], rpy = [0, 0, 90] }
[[robot.links]]
name = "waist"
alpha = 90
limits = [-180, 180]
[[robot.links]]
name = "slide"
type = "prismatic"
a = 350
limits = [0, 200]
max_velocity = 100
"#;

fn err_at(text: &str) -> (SourcePos, String) {
    match load_model_str(text, "bad.toml") {
        Err(e @ ModelError::Invalid { .. }) => {
            let msg = e.to_string();
            assert!(msg.starts_with("bad.toml:"), "{msg}");
            (e.pos().unwrap(), msg)
        }
        other => panic!("expected a located error, got {other:?}"),
    }
}

#[test]
fn values_are_converted_to_si_at_load() {
    let m = load_model_str(GOOD, "good.toml").unwrap();
    assert_eq!(m.dof(), 2);
    let j = &m.joints()[1];
    assert_eq!(j.kind(), JointKind::Prismatic);
    let rows = m.dh_given().expect("a D-H file").rows();
    assert!((rows[1].a() - 0.35).abs() < 1e-15);
    assert_eq!(j.limits(), [0.0, 0.2]);
    assert!((j.max_velocity().unwrap() - 0.1).abs() < 1e-15);
    let w = &m.joints()[0];
    assert!((rows[0].alpha() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert!((w.limits()[1] - std::f64::consts::PI).abs() < 1e-15);
    assert!((m.world_from_base().translation.z - 0.34).abs() < 1e-15);
    // rpy yaw 90 deg turns x into y.
    assert!((m.world_from_base().rotation[(1, 0)] - 1.0).abs() < 1e-15);
}

#[test]
fn builtin_models_compile() {
    for name in pickarm_core::model::BUILTIN_NAMES {
        let m = builtin_model(name).unwrap();
        assert!(m.dof() >= 4);
    }
    let e = builtin_model("eggplant").unwrap();
    let lim: Vec<f64> = e
        .joints()
        .iter()
        .map(|j| j.limits()[1].to_degrees())
        .collect();
    for (a, b) in lim.iter().zip([180.0, 90.0, 150.0, 120.0]) {
        assert!((a - b).abs() < 1e-12);
    }
}

#[test]
fn unknown_unit_points_at_the_value() {
    let text = GOOD.replace("length = \"mm\"", "length = \"cm\"");
    let (pos, msg) = err_at(&text);
    assert_eq!(
        pos,
        SourcePos {
            line: 3,
            column: 10
        }
    );
    assert!(msg.contains("unknown length unit `cm`"), "{msg}");
}

#[test]
fn reversed_limits_point_at_the_array() {
    let text = GOOD.replace("limits = [0, 200]", "limits = [200, 0]");
    let (pos, msg) = err_at(&text);
    assert_eq!(
        pos,
        SourcePos {
            line: 15,
            column: 10
        }
    );
    assert!(msg.contains("limits reversed"), "{msg}");
}

#[test]
fn nan_is_refused() {
    let text = GOOD.replace("a = 350", "a = nan");
    let (pos, msg) = err_at(&text);
    assert_eq!(pos.line, 14);
    assert!(msg.contains("finite"), "{msg}");
}

#[test]
fn missing_field_is_reported() {
    let text = GOOD.replace("name = \"waist\"\n", "");
    let (pos, msg) = err_at(&text);
    assert!(msg.contains("missing field `name`"), "{msg}");
    assert_eq!(pos.line, 7); // the [[robot.links]] header of the table missing it
}

#[test]
fn unknown_field_is_reported_where_it_is() {
    let text = GOOD.replace("alpha = 90", "alpah = 90");
    let (pos, msg) = err_at(&text);
    assert_eq!(pos, SourcePos { line: 9, column: 1 });
    assert!(msg.contains("unknown field `alpah`"), "{msg}");
}

#[test]
fn syntax_error_has_line_and_column() {
    let text = GOOD.replace("a = 350", "a = = 350");
    let (pos, _) = err_at(&text);
    assert_eq!(pos.line, 14);
}

#[test]
fn duplicate_names_and_bad_types() {
    let (_, msg) = err_at(&GOOD.replace("name = \"slide\"", "name = \"waist\""));
    assert!(msg.contains("duplicate link name `waist`"), "{msg}");
    let (_, msg) = err_at(&GOOD.replace("\"prismatic\"", "\"helical\""));
    assert!(msg.contains("unknown joint type `helical`"), "{msg}");
    let (_, msg) = err_at(&GOOD.replace("max_velocity = 100", "max_velocity = -1"));
    assert!(msg.contains("max_velocity"), "{msg}");
}

#[test]
fn unknown_model_name_lists_the_builtins() {
    let e = pickarm_core::model::load_model("no-such-model").unwrap_err();
    assert!(e.to_string().contains("eggplant"), "{e}");
}
