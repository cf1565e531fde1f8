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
        "| start | 0.000 | 790.00 | 0.00 | 340.00 |",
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
    assert!(!md.contains("NaN") && !html.contains("NaN"));
    // Every section has content.
    for part in md.split("\n## ").skip(1) {
        let body = part.split_once('\n').map_or("", |x| x.1).trim();
        assert!(
            !body.is_empty(),
            "empty section: {}",
            part.lines().next().unwrap_or("")
        );
    }
    // HTML: self-contained, figures inlined.
    assert!(html.contains("<svg") && !html.contains("src=\"http") && !html.contains("<script"));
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
    assert_eq!((reader.info().width, reader.info().height), (900, 560));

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
        stderr(&o).contains("r.csv:3:5: `oops` is not a number"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("f").exists(), "no partial output");
}
