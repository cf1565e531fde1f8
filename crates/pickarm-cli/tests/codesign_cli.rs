//! `optimize` on a scenario study: the JSON contract, the files of `--out`, the chosen
//! design reproduced by `pick` on the written files, located errors and exit codes.
use crate::run::{pickarm, stderr, stdout, temp_dir};
use serde_json::Value;

const EXAMPLES: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../pickarm-core/models/examples"
);

/// The apple-wall example study with a small search, written into `dir`.
fn small_study(dir: &std::path::Path) -> std::path::PathBuf {
    let text = std::fs::read_to_string(format!("{EXAMPLES}/apple_wall_study.toml")).unwrap();
    let text = text
        .replace("population = 40", "population = 8")
        .replace("generations = 25", "generations = 3")
        .replace(
            "scenario = \"apple_wall.toml\"",
            &format!("scenario = \"{EXAMPLES}/apple_wall.toml\""),
        );
    let path = dir.join("study.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn optimize_json_contract_and_the_chosen_design_reproduces_with_pick() {
    let dir = temp_dir("codesign-cli");
    let study = small_study(&dir);
    let out = dir.join("out");
    let o = pickarm(&[
        "optimize",
        study.to_str().unwrap(),
        "--json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in [
        "study",
        "model",
        "scenario",
        "objectives",
        "constraints",
        "pareto",
        "evaluations",
        "infeasible",
        "hypervolume",
        "reference_point",
        "seed",
        "method",
        "chosen",
        "base",
    ] {
        assert!(r.get(key).is_some(), "missing {key}");
    }
    assert_eq!(r["method"], "nsga2");
    assert_eq!(r["objectives"][0]["unit"], "1/h");
    assert_eq!(r["objectives"][1]["sense"], "min");
    let k = r["chosen"].as_u64().unwrap() as usize;
    let chosen = &r["pareto"][k];
    assert_eq!(chosen["feasible"], true);
    for f in [
        "pareto.csv",
        "front.svg",
        "front.png",
        "chosen_model.toml",
        "chosen_scenario.toml",
    ] {
        assert!(out.join(f).is_file(), "{f} not written");
    }
    let csv = std::fs::read_to_string(out.join("pareto.csv")).unwrap();
    assert!(
        csv.starts_with("design,upper_arm [m],forearm [m],"),
        "{csv}"
    );
    assert_eq!(
        csv.lines().count(),
        1 + r["evaluations"].as_u64().unwrap() as usize
    );
    // Every front design's files, and the chosen one's run by pick.
    for p in r["pareto"].as_array().unwrap() {
        let f = format!("front/design{}_scenario.toml", p["design"]);
        assert!(out.join(&f).is_file(), "{f} not written");
    }
    let o = pickarm(&[
        "pick",
        out.join("chosen_scenario.toml").to_str().unwrap(),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let pick: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for m in ["fruit_per_hour", "harvest_rate"] {
        let (a, b) = (
            pick[m].as_f64().unwrap(),
            chosen["metrics"][m].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-9 * b.abs(),
            "{m}: pick {a}, optimize {b}"
        );
    }
}

#[test]
fn optimize_text_names_the_front_and_the_written_design() {
    let dir = temp_dir("codesign-cli-text");
    let study = small_study(&dir);
    let o = pickarm(&["optimize", study.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("NSGA-II, population 8, 3 generations"),
        "{text}"
    );
    assert!(text.contains("Hypervolume"), "{text}");
    assert!(
        text.contains("As written: upper_arm = 550 mm, forearm = 450 mm"),
        "{text}"
    );
    assert!(text.contains("Chosen (the knee of the front)"), "{text}");
}

#[test]
fn scenario_study_errors_name_the_line_and_exit_2() {
    let dir = temp_dir("codesign-cli-errors");
    let study = small_study(&dir);
    let text = std::fs::read_to_string(&study)
        .unwrap()
        .replace("\"reach_sum\"", "\"reach\"");
    std::fs::write(&study, text).unwrap();
    let o = pickarm(&["optimize", study.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("study.toml:") && e.contains("unknown metric `reach`"),
        "{e}"
    );
}

/// No design meets the constraints: the least-violating designs, exit 1.
#[test]
fn no_feasible_design_is_exit_1() {
    let dir = temp_dir("codesign-cli-infeasible");
    let study = small_study(&dir);
    let text = std::fs::read_to_string(&study)
        .unwrap()
        .replace("min = 0.5", "min = 1.0");
    std::fs::write(&study, text).unwrap();
    let o = pickarm(&["optimize", study.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(r["chosen"].is_null() && r["hypervolume"].is_null());
    assert!(
        r["pareto"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["feasible"] == false)
    );
}
