//! The cases of the security audits, each ending in a clear answer.
use super::*;

/// Classes 1, 3, 5, 7: a joint's markers apart as declared are named; crosscheck agrees
/// at coarse steps; pick's `--dt` and simulate's `--end` have limits; absurd joint values,
/// waypoints and motion limits are named.
#[test]
fn second_audit_cases_end_in_clear_answers() {
    let dir = temp_dir("hostile-audit2");
    // A joint marker 50 mm off its partner: verify says so (and still verifies).
    let text = eggplant();
    let at = text.find("name = \"upper_arm_at_elbow\"").expect("marker");
    let pos = at + text[at..].find("position = [").unwrap() + "position = [".len();
    let end = pos + text[pos..].find(']').unwrap();
    let coords: Vec<f64> = text[pos..end]
        .split(',')
        .map(|s| s.trim().parse().unwrap())
        .collect();
    let moved = format!(
        "{}{}, {}, {}{}",
        &text[..pos],
        coords[0],
        coords[1] + 50.0,
        coords[2],
        &text[end..]
    );
    let path = write(&dir, "gap.toml", &moved);
    let o = pickarm(&["verify", "--model", &path]);
    assert!(
        stdout(&o).contains("joint `elbow`: markers `forearm_at_elbow` and `upper_arm_at_elbow` are 50.000 mm apart as declared"),
        "{}",
        stdout(&o)
    );
    let v = json(&pickarm(&["verify", "--model", &path, "--json"]));
    assert!(
        v["warnings"][0]
            .as_str()
            .unwrap()
            .contains("50.000 mm apart")
    );
    // Coarse crosscheck steps stay on the branch.
    for steps in ["2", "5", "10"] {
        let o = pickarm(&["crosscheck", "--steps", steps]);
        assert_eq!(o.status.code(), Some(0), "--steps {steps}: {}", stdout(&o));
    }
    fails_with(
        &pickarm(&[
            "pick",
            "eggplant-row",
            "--dt",
            "1e-9",
            "--out",
            dir.join("p").to_str().unwrap(),
        ]),
        2,
        "--dt 0.000000001: the number of trajectory.csv rows at a step of 1e-9 s is",
    );
    assert!(!dir.join("p").exists(), "no partial output");
    fails_with(
        &pickarm(&["simulate", "--end", "1e300", "--steps", "5"]),
        2,
        "the end time is 1e300 s, more than the limit of 1e6 s",
    );
    fails_with(
        &pickarm(&["fk", "--joints", "0,1e300,0,0"]),
        2,
        "--joints value 2 (shoulder) is 1e300 rad, more than the limit of 1e6 rad",
    );
    fails_with(
        &pickarm(&["traj", "--from", "0,0,0,0", "--to", "0,0,0,1e300"]),
        2,
        "--to value 4 (wrist) is 1e300 rad, more than the limit of 1e6 rad",
    );
    let slow = text.replacen(
        "name = \"waist\"",
        "name = \"waist\"\nmax_velocity = 1e-300",
        1,
    );
    let path = write(&dir, "slow.toml", &slow);
    fails_with(
        &pickarm(&[
            "traj", "--model", &path, "--from", "0,0,0,0", "--to", "1,0,0,0",
        ]),
        2,
        "max velocity 1.7453292519943295e-302 must be a finite number from 1e-9 to 1e12",
    );
    for args in [
        vec!["report", "--samples", "-1"],
        vec!["report", "--payload", "-1"],
        vec!["pick", "eggplant-row", "--dt", "-1"],
    ] {
        let o = pickarm(&args);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            !stderr(&o).contains("unexpected argument"),
            "{args:?}: {}",
            stderr(&o)
        );
    }
    // Huge approach components still give a direction (45 deg out of the arm plane: no
    // solution, said so, exit 1).
    let o = pickarm(&[
        "ik",
        "--position",
        "600,0,500",
        "--approach",
        "1e308,1e308,0",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let said = format!("{}{}", stdout(&o), stderr(&o));
    assert!(
        said.contains("45.0000 deg out of the arm's vertical plane"),
        "{said}"
    );
}

/// The built-in study and scenario files, as a user would copy them.
fn shipped(name: &str) -> String {
    let path = format!(
        "{}/../pickarm-core/models/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The third audit (about 730 inputs over every command): one case per class found.
#[test]
fn third_audit_cases_end_in_clear_answers() {
    let dir = temp_dir("hostile-audit3");
    // Crash: a link name of 70,000 characters made `info` panic while padding its table.
    let long = "n".repeat(70_000);
    let (path, _) = variant(
        &dir,
        "long.toml",
        "name = \"waist\"",
        &format!("name = \"{long}\""),
    );
    let o = pickarm(&["info", "--model", &path]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains(&long));

    // Wrong success: a subnormal limit scale or speed gave NaN times (or a panic); now a
    // located error naming the key.
    let row = shipped("eggplant_row.toml");
    for (key, value, needle) in [
        (
            "[limits]\nvelocity_scale",
            "1e-310",
            "limits velocity_scale is 1e-310, less than the smallest accepted 1e-6",
        ),
        (
            "[limits]\njerk_scale",
            "1e-300",
            "limits jerk_scale is 1e-300, less than the smallest accepted 1e-6",
        ),
    ] {
        let text = format!("{row}\n{key} = {value}\n");
        let line = text.lines().count();
        let path = write(&dir, "slow.toml", &text);
        let o = pickarm(&["pick", &path]);
        fails_with(&o, 2, &format!("slow.toml:{line}:"));
        fails_with(&o, 2, needle);
    }
    let text = row.replacen(
        "speed = 200                        # along",
        "speed = 1e-320 # along",
        1,
    );
    let path = write(&dir, "approach.toml", &text);
    fails_with(
        &pickarm(&["pick", &path]),
        2,
        "approach speed is 1e-320, less than the smallest accepted 1e-6",
    );

    // Hang: a coarse grid of 1001 points over two variables with 3 evaluations ran for
    // hours; now refused at `grid`. Wrong success: weights of 1e308 gave objective inf.
    let study = shipped("eggplant_study.toml");
    let text = format!("{study}\n[solver]\ngrid = 1001\nmax_evaluations = 3\n");
    let line = text.lines().count() - 1;
    let path = write(&dir, "grid.toml", &text);
    let o = pickarm(&["optimize", &path]);
    fails_with(
        &o,
        2,
        &format!(
            "grid.toml:{line}:8: a coarse grid of 1001 points per variable over 2 variables is 1002001 designs, more than solver max_evaluations = 3"
        ),
    );
    let text = study.replacen(
        "objective = \"paper\"",
        "objective = { area = 1e308, volume = 1e308 }",
        1,
    );
    let path = write(&dir, "weights.toml", &text);
    fails_with(
        &pickarm(&["optimize", &path]),
        2,
        "the weight of `area` is 1e308, more than the limit of 1e6",
    );

    // Valid request that failed: a vertical pitch on the waist axis.
    let o = pickarm(&["ik", "--position", "0,0,1220", "--pitch", "90d", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        json(&o)["solutions"]
            .as_array()
            .is_some_and(|s| !s.is_empty())
    );

    // Wrong value: an approach of huge components was read as a zero vector.
    let area = |approach: &str| {
        let o = pickarm(&[
            "workspace",
            "--samples",
            "20000",
            "--approach",
            approach,
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        json(&o)["approach_area"].as_f64().unwrap()
    };
    let unit = area("1,0,0");
    assert!(unit > 0.0);
    assert_eq!(area("1e200,0,0"), unit);

    // Exit code: a position solve that does not converge is a run failure (1).
    let (path, _) = variant(
        &dir,
        "exp.toml",
        "function = \"180d*sin(75d*time - 90d) + 180d\"",
        "function = \"exp(1000*time)\"",
    );
    let out = dir.join("exp-out");
    let o = pickarm(&[
        "simulate",
        "--model",
        &path,
        "--steps",
        "50",
        "--out",
        out.to_str().unwrap(),
    ]);
    fails_with(&o, 1, "position solve did not converge");

    // Poor message: a folder that cannot be created is named as --out, not --dt.
    let file = write(&dir, "afile", "x");
    let o = pickarm(&["pick", "eggplant-row", "--out", &file]);
    fails_with(&o, 2, &format!("--out {file}"));
    assert!(!stderr(&o).contains("--dt"), "{}", stderr(&o));
}

/// The re-audit after the fixes: hangs and wrong successes it found, one case each.
#[test]
fn fourth_audit_cases_end_in_clear_answers() {
    let dir = temp_dir("hostile-audit4");
    // Hang: a long [simulation] end made `animate` render end x fps frames.
    let (path, _) = variant(&dir, "long.toml", "end = 5 ", "end = 1000 ");
    let out = dir.join("anim");
    let o = pickarm(&[
        "animate",
        "--model",
        &path,
        "--width",
        "16",
        "--height",
        "16",
        "--out",
        out.to_str().unwrap(),
    ]);
    fails_with(&o, 2, "the number of animation frames");
    fails_with(&o, 2, "more than the limit of 10000");

    // Hang: 20,000 obstacle boxes; a blank box name gave blank messages.
    let row = shipped("eggplant_row.toml");
    let boxes: Vec<String> = (0..1001)
        .map(|k| {
            format!(
                "{{ center = [{}, -900, 100], size = [10, 10, 10] }}",
                k * 20
            )
        })
        .collect();
    let text = row.replacen(
        "[obstacles]\n",
        &format!("[obstacles]\nboxes = [{}]\n", boxes.join(", ")),
        1,
    );
    let path = write(&dir, "boxes.toml", &text);
    fails_with(
        &pickarm(&["pick", &path]),
        2,
        "the number of obstacle boxes is 1001, more than the limit of 1000",
    );
    let text = row.replacen(
        "[obstacles]\n",
        "[obstacles]\nboxes = [{ name = \" \", center = [0, -900, 100], size = [10, 10, 10] }]\n",
        1,
    );
    let path = write(&dir, "blank.toml", &text);
    fails_with(&pickarm(&["pick", &path]), 2, "box name is empty");

    // Wrong success: an infeasible design study is "no solution" (exit 1).
    let study = shipped("eggplant_study.toml").replace("bounds = [200, 500]", "bounds = [10, 20]");
    let path = write(&dir, "infeasible.toml", &study);
    let o = pickarm(&["optimize", &path]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stdout(&o).contains("INFEASIBLE"), "{}", stdout(&o));

    // Caught late: a URDF speed limit of 1e-320 loaded and failed in traj, unlocated.
    let urdf = dir.join("egg.urdf");
    let o = pickarm(&[
        "convert",
        "eggplant",
        "--to",
        "urdf",
        "--out",
        urdf.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&urdf).unwrap().replacen(
        "velocity=\"0\"",
        "velocity=\"1e-320\"",
        1,
    );
    let path = write(&dir, "slow.urdf", &text);
    fails_with(
        &pickarm(&["info", "--model", &path]),
        2,
        "limit velocity 1e-320 is below the smallest accepted 1e-9",
    );
}

// ---------------------------------------------------------------------------------------
// Issue 19's battery, by class: each ends in a clear error or a correct answer.
