//! `demo`, `report`, `plot`, `animate`: files written, their contents, safety of outputs.
use crate::run::{stderr, stdout, temp_dir};

fn run_in(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_pickarm"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

#[test]
fn demo_runs_the_whole_study_into_the_default_folder() {
    let dir = temp_dir("demo");
    // A file of the user's in the output folder must survive.
    std::fs::create_dir_all(dir.join("pickarm-out")).unwrap();
    std::fs::write(dir.join("pickarm-out/notes.txt"), "mine").unwrap();
    let o = run_in(&dir, &["demo"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("pickarm-out");
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    for f in [
        "report.html",
        "report.md",
        "results.csv",
        "animation.gif",
        "mechanism.glb",
        "figures/mark_21_displacement.svg",
        "figures/mark_21_velocity.png",
        "figures/joint_angles.svg",
        "figures/workspace_section.svg",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    // No temporary files left behind.
    assert!(
        std::fs::read_dir(&out).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains(".tmp-"))
    );
    let s = stdout(&o);
    assert!(
        s.contains("position p = [880.0000, 0.0000, 340.0000] mm"),
        "{s}"
    );
    assert!(
        s.contains("4 solution(s) (analytic)") && s.contains("CHOSEN"),
        "{s}"
    );
    assert!(s.contains("verify: 0 DOF, Gruebler 0, verified"), "{s}");
    assert!(s.contains("report: pickarm-out/report.html"), "{s}");

    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    for needle in [
        "degrees of freedom:  0",
        "Model verified successfully",
        "| start | 0.000 | 790.0 | 0.0 | 340.0 |",
        "| end | 5.000 |",
        "## Differences from the paper",
        "a_y = +0.4330 = +S1*C234",
        "at most 4",
        "180 rad (10313 deg): did you mean 180d?",
        "seconds added to an angle: did you mean 145d*time?",
        "wrist leaves its 120 deg limit at t = 0.8276 s",
        "waist leaves its 180 deg limit at t = 1.2000 s",
        "waist 235.6 deg/s",
        "verify computes 0 DOF",
    ] {
        assert!(md.contains(needle), "report.md lacks `{needle}`");
    }
    assert!(!md.contains("NaN") && !html_text(&html).contains("NaN"));
    // Every section has content.
    for part in md.split("\n## ").skip(1) {
        let body = part.split_once('\n').map_or("", |x| x.1).trim();
        assert!(
            !body.is_empty(),
            "empty section: {}",
            part.lines().next().unwrap_or("")
        );
    }
    // HTML: self-contained (figures inlined, the 3-D viewer and its scene inlined, the
    // GIF as a data URL), nothing loaded from the network.
    assert!(html.contains("<svg") && !html.contains("src=\"http") && !html.contains("<script src"));
    assert!(html.contains("<script type=\"application/json\" id=\"pickarm-scene\">"));
    assert!(html.contains("<img src=\"data:image/gif;base64,"));
    assert!(html.contains("name=\"viewport\""));
    assert!(html.matches("<figure>").count() >= 8);
}

#[test]
fn plot_from_a_saved_results_file_and_animate() {
    let dir = temp_dir("plot");
    let o = run_in(&dir, &["simulate", "--steps", "100", "--out", "run"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run_in(
        &dir,
        &["plot", "--results", "run/results.csv", "--out", "figs"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let svg = std::fs::read_to_string(dir.join("figs/figures/mark_21_displacement.svg")).unwrap();
    roxmltree::Document::parse(&svg).expect("SVG parses as XML");
    assert!(svg.contains("mark_21 displacement"));
    let png = std::fs::read(dir.join("figs/figures/joint_speeds.png")).unwrap();
    let reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .unwrap();
    // Anti-aliased PNG at twice the SVG's 900 x 560.
    assert_eq!((reader.info().width, reader.info().height), (1800, 1120));

    let o = run_in(
        &dir,
        &[
            "animate", "--out", "anim", "--width", "200", "--height", "150", "--fps", "10",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let gif = std::fs::read(dir.join("anim/animation.gif")).unwrap();
    let mut d = gif::DecodeOptions::new().read_info(gif.as_slice()).unwrap();
    assert_eq!((d.width(), d.height()), (200, 150));
    let mut frames = 0;
    while d.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert_eq!(frames, 51); // 5 s at 10 fps, both ends included
    assert!(dir.join("anim/mechanism.glb").exists());
}

#[test]
fn bad_results_file_is_a_located_error() {
    let dir = temp_dir("badcsv");
    std::fs::write(
        dir.join("r.csv"),
        "time [s],m.x [mm],m.y [mm],m.z [mm]\n0,1,2,3\n1,1,oops,3\n",
    )
    .unwrap();
    let o = run_in(&dir, &["plot", "--results", "r.csv", "--out", "f"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("r.csv:3: column 5: `oops` is not a number"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("f").exists(), "no partial output");
}

/// The HTML without its scripts (viewer, scene JSON) and data URLs (the GIF): the text
/// a reader sees, where e.g. `NaN` must not appear (base64 may spell it by chance).
fn html_text(html: &str) -> String {
    let mut out = String::new();
    let mut rest = html;
    while let Some(i) = rest.find("<script") {
        out.push_str(&rest[..i]);
        rest = rest[i..]
            .find("</script>")
            .map_or("", |j| &rest[i + j + 9..]);
    }
    out.push_str(rest);
    out.split("data:image/gif;base64,")
        .enumerate()
        .map(|(k, part)| {
            if k == 0 {
                part
            } else {
                part.split_once('"').map_or("", |x| x.1)
            }
        })
        .collect()
}

fn examples() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../pickarm-core/models/examples")
}

/// A user's own 5-DOF arm with its zone and design study: a report without the paper's
/// captions, with coverage (26 of 30 apples: tools/fixtures/apple5_coverage.py), the
/// design, mass properties with the payload, the viewer.
#[test]
fn report_of_a_custom_five_dof_arm_with_zone_and_study() {
    let dir = temp_dir("apple5");
    let ex = examples();
    let model = ex.join("apple5.toml");
    let zone = ex.join("apple5_zone.toml");
    let study = ex.join("apple5_study.toml");
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            model.to_str().unwrap(),
            "--zone",
            zone.to_str().unwrap(),
            "--study",
            study.to_str().unwrap(),
            "--payload",
            "0.25@0,0,40",
            "--gripper",
            "0.6",
            "--samples",
            "200000",
            "--out",
            "out",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(s.contains("zone coverage 86.67 %"), "{s}");
    assert!(s.contains("design optimum: upper_arm = "), "{s}");
    let md = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    let html = std::fs::read_to_string(dir.join("out/report.html")).unwrap();
    for needle in [
        "# pickarm study: apple5",
        "## Denavit-Hartenberg parameters\n",
        "## Inverse kinematics of sample targets",
        "Required zone (zone file",
        "coverage 86.67 %",
        "## Link-length design optimization",
        "rounded to 25 mm",
        "## Mass properties",
        "default (made up)",
        "+ payload (on wrist_roll_link)",
        "+ gripper (on wrist_roll_link)",
        "its mass is 1.902 kg with them",
        "Torques and reactions are estimates",
        "## Animation and 3-D view",
        "## Picking",
    ] {
        assert!(md.contains(needle), "report.md lacks `{needle}`");
    }
    // The paper's captions and comparisons only for the paper's arm.
    for absent in [
        "Table 1",
        "Fig. 1",
        "Differences from the paper",
        "the paper's",
        "NaN",
        "No solution",
    ] {
        assert!(!md.contains(absent), "report.md has `{absent}`");
    }
    assert!(html.contains("<script type=\"application/json\" id=\"pickarm-scene\">"));
    let svg = std::fs::read_to_string(dir.join("out/figures/driver_torques.svg")).unwrap();
    assert!(svg.contains("made-up defaults") && svg.contains("payload 0.250 kg"));
    let svg = std::fs::read_to_string(dir.join("out/figures/workspace_section.svg")).unwrap();
    assert!(svg.contains("required fruit, not reached with the approach"));
}

/// The same arm without zone and study: those sections say how to add them, the rest
/// of the study runs.
#[test]
fn report_of_a_custom_arm_without_zone_or_study_says_how_to_add_them() {
    let dir = temp_dir("apple5-bare");
    let model = examples().join("apple5.toml");
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            model.to_str().unwrap(),
            "--samples",
            "100000",
            "--out",
            "out",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(md.contains("No required zone given") && md.contains("`--zone FILE`"));
    assert!(md.contains("No design study given") && md.contains("`--study FILE`"));
    assert!(md.contains("No picking scenario given") && md.contains("`--scenario FILE`"));
    assert!(!dir.join("out/picking").exists());
    assert!(!md.contains("Required zone ("));
    assert!(!dir.join("out/figures/design_objective.svg").exists());
    assert!(dir.join("out/figures/workspace_section.png").exists());

    // A bad scenario is a located error (exit 2) before anything is written.
    std::fs::write(dir.join("row.toml"), "name = \"row\"\n").unwrap();
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            model.to_str().unwrap(),
            "--samples",
            "20000",
            "--scenario",
            "row.toml",
            "--out",
            "out2",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("row.toml:1:1: missing field"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("out2").exists());
    // A scenario of another arm runs on its own arm, and the section says so.
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            model.to_str().unwrap(),
            "--samples",
            "20000",
            "--scenario",
            "eggplant-row",
            "--out",
            "out3",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(dir.join("out3/report.md")).unwrap();
    assert!(md.contains("## Picking task") && md.contains("runs on its own arm `eggplant`"));
    assert!(dir.join("out3/picking/summary.json").is_file());
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            model.to_str().unwrap(),
            "--scenario",
            "none.toml",
        ],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--scenario none.toml: no such file"),
        "{}",
        stderr(&o)
    );
}

/// `report --json` carries every analysis's numbers, and they are what the commands of
/// each analysis print for the same arm: pick, verify, workspace, simulate.
#[test]
fn report_json_says_what_each_analysis_command_says() {
    let dir = temp_dir("report-json");
    let o = run_in(
        &dir,
        &["report", "--samples", "20000", "--json", "--out", "rep"],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.join("rep/report.html").exists());
    let study: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let alone = |args: &[&str]| -> serde_json::Value {
        let o = run_in(&dir, args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        serde_json::from_str(&stdout(&o)).unwrap()
    };
    assert_eq!(study["pick"], alone(&["pick", "eggplant-row", "--json"]));
    assert_eq!(study["verify"], alone(&["verify", "--json"]));
    // `simulate` adds the results file it wrote; the study's is in its folder.
    let mut simulation = alone(&["simulate", "--json"]);
    simulation.as_object_mut().unwrap().remove("csv");
    assert_eq!(study["simulation"], simulation);
    let ws = alone(&["workspace", "-n", "20000", "--zone", "eggplant", "--json"]);
    for key in [
        "samples",
        "seed",
        "section_area",
        "volume",
        "coverage",
        "dexterity",
    ] {
        assert_eq!(study["workspace"][key], ws[key], "{key}");
    }
    assert_eq!(study["model"], alone(&["info", "--json"]));
    assert_eq!(study["ik_samples"].as_array().unwrap().len(), 3);
}

/// `report --study` with a scenario study: the co-design section, and `report --json`'s
/// `codesign` is what `optimize --json` prints for the study.
#[test]
fn report_with_a_scenario_study_has_the_codesign_of_optimize() {
    let dir = temp_dir("report-codesign");
    let examples = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../pickarm-core/models/examples"
    );
    let text = std::fs::read_to_string(format!("{examples}/apple_wall_study.toml"))
        .unwrap()
        .replace("population = 40", "population = 6")
        .replace("generations = 25", "generations = 1")
        .replace(
            "scenario = \"apple_wall.toml\"",
            &format!("scenario = \"{examples}/apple_wall.toml\""),
        );
    std::fs::write(dir.join("study.toml"), text).unwrap();
    let model = format!("{examples}/apple5.toml");
    let scenario = format!("{examples}/apple_wall.toml");
    let o = run_in(
        &dir,
        &[
            "report",
            "--model",
            &model,
            "--scenario",
            &scenario,
            "--study",
            "study.toml",
            "--samples",
            "20000",
            "--json",
            "--out",
            "rep",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let study: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let o = run_in(&dir, &["optimize", "study.toml", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let optimize: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(study["codesign"], optimize);
    assert!(study["design"].is_null());
    let md = std::fs::read_to_string(dir.join("rep/report.md")).unwrap();
    assert!(md.contains("## Co-design on the picking task"), "{md}");
    assert!(md.contains("| fruit per hour |"), "{md}");
    for f in [
        "rep/figures/codesign_front.svg",
        "rep/figures/codesign_variables.svg",
        "rep/codesign/pick.gif",
    ] {
        assert!(dir.join(f).is_file(), "{f}");
    }
}
