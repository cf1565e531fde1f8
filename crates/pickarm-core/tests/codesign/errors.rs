//! Study-file errors name the file, line and column and say what is wrong.
use pickarm_core::codesign::parse_codesign_str;

fn error_of(text: &str) -> String {
    parse_codesign_str(text, "s.toml", None)
        .unwrap_err()
        .to_string()
}

const HEAD: &str = "scenario = \"eggplant-row\"\n";
const VAR: &str = "[[variables]]\nname = \"u\"\nlink = 2\nfield = \"a\"\nbounds = [300, 400]\n";
const OBJ: &str = "[[objectives]]\nmetric = \"fruit_per_hour\"\nsense = \"max\"\n";

#[test]
fn unknown_metric_names_the_line_and_the_choices() {
    let e = error_of(&format!(
        "{HEAD}{VAR}[[objectives]]\nmetric = \"fruit\"\nsense = \"max\"\n"
    ));
    assert!(e.starts_with("s.toml:8:"), "{e}");
    assert!(
        e.contains("unknown metric `fruit`") && e.contains("fruit_per_hour"),
        "{e}"
    );
}

#[test]
fn coverage_needs_a_zone_and_reach_sum_a_length() {
    let e = error_of(&format!(
        "{HEAD}{VAR}[[objectives]]\nmetric = \"coverage\"\nsense = \"max\"\n"
    ));
    assert!(e.contains("needs a [zone]"), "{e}");
    let speed = "[[variables]]\nname = \"s\"\nkind = \"speed_scale\"\nbounds = [0.5, 2]\n";
    let e = error_of(&format!(
        "{HEAD}{speed}[[objectives]]\nmetric = \"reach_sum\"\nsense = \"min\"\n"
    ));
    assert!(e.contains("sum of the varied arm lengths"), "{e}");
}

#[test]
fn variable_errors_point_at_the_value() {
    let e = error_of(&format!(
        "{HEAD}[[variables]]\nname = \"u\"\nlink = 9\nfield = \"a\"\nbounds = [1, 2]\n{OBJ}"
    ));
    assert!(
        e.starts_with("s.toml:4:8:") && e.contains("not a D-H row"),
        "{e}"
    );
    let e = error_of(&format!(
        "{HEAD}[[variables]]\nname = \"u\"\nlink = 2\nfield = \"b\"\nbounds = [1, 2]\n{OBJ}"
    ));
    assert!(e.contains("unknown field `b`"), "{e}");
    let e = error_of(&format!(
        "{HEAD}[[variables]]\nname = \"u\"\nlink = 2\nfield = \"a\"\nbounds = [2, 1]\n{OBJ}"
    ));
    assert!(e.contains("lower < upper"), "{e}");
    let e = error_of(&format!(
        "{HEAD}[[variables]]\nname = \"s\"\nkind = \"speed_scale\"\nbounds = [0, 1]\n{OBJ}"
    ));
    assert!(e.contains("at least"), "{e}");
    let e = error_of(&format!(
        "{HEAD}[[variables]]\nname = \"u\"\njoint = \"j\"\nfield = \"x\"\nbounds = [1, 2]\n{OBJ}"
    ));
    assert!(e.contains("is a TOML model"), "{e}");
    let e = error_of(&format!("{HEAD}{VAR}{VAR}{OBJ}"));
    assert!(e.contains("empty or repeated"), "{e}");
}

#[test]
fn search_settings_are_held_to_their_limits() {
    let e = error_of(&format!("{HEAD}{VAR}{OBJ}[search]\npopulation = 2\n"));
    assert!(e.contains("search population must be in 4..=10000"), "{e}");
    let e = error_of(&format!("{HEAD}{VAR}{OBJ}[search]\nmethod = \"moead\"\n"));
    assert!(e.contains("unknown search method"), "{e}");
    let e = error_of(&format!("{HEAD}{VAR}{OBJ}[search]\nmax_evaluations = 0\n"));
    assert!(e.contains("max_evaluations"), "{e}");
}

#[test]
fn a_missing_scenario_names_the_study_line() {
    let e = error_of(&format!("scenario = \"nowhere.toml\"\n{VAR}{OBJ}"));
    assert!(
        e.starts_with("s.toml:1:12:") && e.contains("nowhere.toml"),
        "{e}"
    );
    let e = error_of(&format!("{HEAD}{VAR}"));
    assert!(e.contains("at least one [[objectives]]"), "{e}");
}

#[test]
fn the_platform_sets_the_base_x_and_stop_spacing_is_bounded() {
    let x = "[[variables]]\nname = \"x\"\nkind = \"base\"\nfield = \"x\"\nbounds = [0, 100]\n";
    let e = error_of(&format!("{HEAD}{x}{OBJ}"));
    assert!(
        e.starts_with("s.toml:5:") && e.contains("stop_spacing"),
        "{e}"
    );
    let tiny = "[[variables]]\nname = \"s\"\nkind = \"stop_spacing\"\nbounds = [0.01, 100]\n";
    let e = error_of(&format!("{HEAD}{tiny}{OBJ}"));
    assert!(
        e.contains("platform stops at the smallest step is 160001"),
        "{e}"
    );
}
