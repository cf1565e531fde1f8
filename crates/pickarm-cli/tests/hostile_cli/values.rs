//! Hostile values: wrong lengths, non-finite and absurd numbers, sizes beyond the limits, expressions.
use super::*;

#[test]
fn arrays_of_the_wrong_length_are_located_errors() {
    let dir = temp_dir("hostile-arrays");
    let cases = [
        (
            "limits = [-90, 90]",
            "limits = [-90, 0, 90]",
            "limits",
            2,
            3,
        ),
        ("limits = [-90, 90]", "limits = [-90]", "limits", 2, 1),
        (
            "gravity = [0, 0, -9.80665]",
            "gravity = [0, 0, -9.80665, 1]",
            "gravity",
            3,
            4,
        ),
        (
            "base = { translation = [0, 0, 340]",
            "base = { translation = [0, 0, 340, 7]",
            "translation",
            3,
            4,
        ),
        ("rpy = [0, 90, 0] }", "rpy = [0, 90, 0, 0] }", "rpy", 3, 4),
    ];
    for (k, (from, to, key, want, got)) in cases.iter().enumerate() {
        let (path, line) = variant(&dir, &format!("a{k}.toml"), from, to);
        let text = std::fs::read_to_string(&path).unwrap();
        let line_text = text.lines().nth(line - 1).unwrap();
        // The column of the array's `[`.
        let col = line_text.find(&format!("{key} = [")).unwrap() + key.len() + 4;
        for cmd in ["info", "verify"] {
            let out = pickarm(&[cmd, "--model", &path]);
            fails_with(
                &out,
                2,
                &format!("{path}:{line}:{col}: expected an array of {want} numbers, got {got}"),
            );
        }
    }
    // A marker position and a 7-number inertia in a mechanism of their own.
    let text = eggplant();
    let marker = text.replacen("position = [", "position = [1, ", 1);
    let path = write(&dir, "marker.toml", &marker);
    fails_with(
        &pickarm(&["verify", "--model", &path]),
        2,
        "expected an array of 3 numbers, got 4",
    );
    let inertia = text.replacen(
        "density = 2700\n",
        "mass = 1\ncm = [0, 0, 50]\ninertia = [1, 1, 1, 0, 0, 0, 0]\n",
        1,
    );
    let path = write(&dir, "inertia.toml", &inertia);
    fails_with(
        &pickarm(&["verify", "--model", &path]),
        2,
        "expected an array of 6 numbers, got 7",
    );
}

#[test]
fn non_finite_numbers_are_located_errors() {
    let dir = temp_dir("hostile-finite");
    let (path, line) = variant(
        &dir,
        "inf.toml",
        "limits = [-90, 90]",
        "limits = [-inf, inf]",
    );
    fails_with(
        &pickarm(&["info", "--model", &path]),
        2,
        &format!(
            "{path}:{line}:11: -inf is not a finite number (an unlimited joint leaves `limits` out"
        ),
    );
    let (path, line) = variant(&dir, "nan.toml", "a = 350 ", "a = nan ");
    fails_with(
        &pickarm(&["fk", "--model", &path, "--joints", "0,0,0,0"]),
        2,
        &format!("{path}:{line}:5: NaN is not a finite number"),
    );
    let (path, _) = variant(
        &dir,
        "g.toml",
        "gravity = [0, 0, -9.80665]",
        "gravity = [0, 0, -inf]",
    );
    fails_with(
        &pickarm(&["simulate", "--model", &path]),
        2,
        "-inf is not a finite number",
    );
}

// ---------------------------------------------------------------------------------------
// 2. Success claimed without checking: accepted inputs are ones the numerics honour, and
//    every returned solution is checked.

#[test]
fn huge_angle_offsets_are_reduced_exactly_and_ik_answers_are_verified() {
    let dir = temp_dir("hostile-theta");
    // 1e17 deg is 280 deg modulo a turn; the model must behave as with theta = 280.
    let (big, _) = variant(
        &dir,
        "big.toml",
        "theta = 0\nlimits = [-90, 90]",
        "theta = 1e17\nlimits = [-90, 90]",
    );
    let (small, _) = variant(
        &dir,
        "small.toml",
        "theta = 0\nlimits = [-90, 90]",
        "theta = 280\nlimits = [-90, 90]",
    );
    let q = "0.3,10d,-40d,20d";
    let fk_big = json(&pickarm(&["fk", "--model", &big, "--joints", q, "--json"]));
    let fk_small = json(&pickarm(&[
        "fk", "--model", &small, "--joints", q, "--json",
    ]));
    let p = |v: &serde_json::Value| -> Vec<f64> {
        v["tool"]["position"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (pb, ps) = (p(&fk_big), p(&fk_small));
    for k in 0..3 {
        assert!((pb[k] - ps[k]).abs() < 1e-9, "{pb:?} vs {ps:?}");
    }
    // IK of that pose: solved, and every solution reproduces it under FK.
    // `fk --json` is SI (m); `--position` takes the model's unit (mm).
    let target = format!("{},{},{}", pb[0] * 1e3, pb[1] * 1e3, pb[2] * 1e3);
    let m = &fk_big["tool"]["matrix"];
    let a: Vec<String> = (0..3)
        .map(|r| m[r][2].as_f64().unwrap().to_string())
        .collect();
    let out = pickarm(&[
        "ik",
        "--model",
        &big,
        "--position",
        &target,
        "--approach",
        &a.join(","),
        "--all",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v = json(&out);
    assert!(!v["solutions"].as_array().unwrap().is_empty());
    for s in v["solutions"].as_array().unwrap() {
        let joints: Vec<String> = s["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap().to_string())
            .collect();
        let back = json(&pickarm(&[
            "fk",
            "--model",
            &big,
            "--joints",
            &joints.join(","),
            "--json",
        ]));
        let pq = p(&back);
        for k in 0..3 {
            assert!((pq[k] - pb[k]).abs() < 1e-9, "{pq:?} vs {pb:?}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// 3. Crashes: absurd sizes are errors naming the limit, not panics or aborts.

#[test]
fn absurd_sizes_are_errors_not_crashes() {
    let dir = temp_dir("hostile-crash");
    let (path, line) = variant(
        &dir,
        "far.toml",
        "base = { translation = [0, 0, 340]",
        "base = { translation = [0, 0, 1e20]",
    );
    for cmd in [
        &["workspace", "--samples", "1000"][..],
        &["info"],
        &["fk", "--joints", "0,0,0,0"],
    ] {
        let mut args = cmd.to_vec();
        args.extend(["--model", &path]);
        fails_with(&pickarm(&args), 2, &format!("{path}:{line}:"));
        fails_with(
            &pickarm(&args),
            2,
            "more than the limit of 1e9 mm (1000 km)",
        );
    }
    fails_with(
        &pickarm(&["workspace", "--dexterity-cells", "1000000000"]),
        2,
        "invalid value '1000000000' for '--dexterity-cells <DEXTERITY_CELLS>': the value is 1000000000, more than the limit of 2048",
    );
    fails_with(
        &pickarm(&["simulate", "--steps", "100000000"]),
        2,
        "the value is 100000000, more than the limit of 1000000",
    );
    // The same limit in a model file, located.
    let text = eggplant();
    assert!(text.contains("[simulation]"));
    let steps = text.replacen("steps = 500", "steps = 100000000", 1);
    let path = write(&dir, "steps.toml", &steps);
    let out = pickarm(&["simulate", "--model", &path]);
    fails_with(
        &out,
        2,
        "steps is 100000000, more than the limit of 1000000",
    );
    fails_with(&out, 2, &format!("{path}:"));
}

// ---------------------------------------------------------------------------------------
// 4. Hangs: unbounded inputs are refused quickly.

#[test]
fn unbounded_inputs_are_refused() {
    let dir = temp_dir("hostile-hang");
    let (path, line) = variant(&dir, "long.toml", "a = 350 ", "a = 1e200 ");
    fails_with(
        &pickarm(&["plot", "--model", &path, "--out", dir.to_str().unwrap()]),
        2,
        &format!("{path}:{line}:5: link `shoulder`: a is 1e200 mm, more than the limit of 1e9 mm"),
    );
    fails_with(
        &pickarm(&["workspace", "--samples", "1000000000000"]),
        2,
        "more than the limit of 1000000000",
    );
    fails_with(
        &pickarm(&["info", "--model", "/dev/zero"]),
        2,
        "/dev/zero: cannot read: not a regular file",
    );
    // A file beyond the size limit (sparse: no disk space used).
    let big = dir.join("big.toml");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(64 * 1024 * 1024 + 1)
        .unwrap();
    fails_with(
        &pickarm(&["info", "--model", big.to_str().unwrap()]),
        2,
        "big.toml: cannot read: larger than the 67108864-byte limit",
    );
    // Many links: refused at the limit, with the line of the first one too many.
    let mut text =
        String::from("name = \"many\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n[robot]\n");
    for k in 0..1000 {
        text.push_str(&format!("[[robot.links]]\nname = \"j{k}\"\na = 10\n"));
    }
    let path = write(&dir, "many.toml", &text);
    let started = std::time::Instant::now();
    for cmd in ["info", "verify"] {
        fails_with(
            &pickarm(&[cmd, "--model", &path]),
            2,
            "the number of [[robot.links]] is 1000, more than the limit of 256",
        );
    }
    assert!(started.elapsed().as_secs() < 20);
}

// ---------------------------------------------------------------------------------------
// 5. Valid requests that failed.

#[test]
fn coarse_simulation_steps_solve() {
    for steps in ["1", "3", "5"] {
        let dir = temp_dir(&format!("hostile-coarse-{steps}"));
        let out = pickarm(&["simulate", "--steps", steps, "--out", dir.to_str().unwrap()]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "--steps {steps}: {}",
            stderr(&out)
        );
    }
}

#[test]
fn flat_sums_and_products_of_20000_terms_parse() {
    let sum = vec!["1"; 20_000].join(" + ");
    let out = pickarm(&["expr", &sum, "--at", "0", "--json", "--as", "none"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(json(&out)["samples"][0]["value"], 20000.0);
    let alternating: String = (0..20_000)
        .map(|k| if k % 2 == 0 { "time" } else { "2" })
        .collect::<Vec<_>>()
        .join(" - ");
    let out = pickarm(&["expr", &alternating, "--at", "1", "--json", "--as", "none"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    // `time`, then 10000 times `- 2` and 9999 times `- time`.
    let v = &json(&out)["samples"][0];
    assert_eq!(v["value"], 1.0 - 10_000.0 * 2.0 - 9999.0);
    assert_eq!(v["d1"], 1.0 - 9999.0);
    // time**10000 as a flat product of 20,000 factors (the command line takes 128 KiB).
    let product = vec!["time*1"; 10_000].join("*");
    let out = pickarm(&["expr", &product, "--at", "1.0001", "--json", "--as", "none"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v = &json(&out)["samples"][0];
    let exact = 1.0001f64.powi(10_000);
    assert!(
        (v["value"].as_f64().unwrap() / exact - 1.0).abs() < 1e-9,
        "{v}"
    );
    let d1 = 10_000.0 * 1.0001f64.powi(9_999);
    assert!((v["d1"].as_f64().unwrap() / d1 - 1.0).abs() < 1e-9, "{v}");
    // Real nesting is still limited, with its own message.
    let deep = format!("{}time{}", "(".repeat(200), ")".repeat(200));
    fails_with(
        &pickarm(&["expr", &deep]),
        2,
        "expression nested more than 128 levels deep",
    );
}

// ---------------------------------------------------------------------------------------
// 6. Wrong values reported as fine.

#[test]
fn non_finite_expression_values_are_errors_naming_the_sub_expression() {
    fails_with(
        &pickarm(&["expr", "10**400"]),
        2,
        "`10**400` is inf: the value is beyond the floating-point range",
    );
    fails_with(
        &pickarm(&["expr", "1 + exp(1000*time)", "--at", "1"]),
        2,
        "`exp(1000*time)` is inf",
    );
    let out = pickarm(&["expr", "1 + exp(1000*time)", "--at", "1", "--json"]);
    fails_with(&out, 2, "`exp(1000*time)` is inf");
    // In a derivative: named too.
    fails_with(
        &pickarm(&["expr", "1/exp(1000*time)", "--at", "1"]),
        2,
        "the first derivative: `exp(1000*time)` is inf",
    );
    // An overflow the value does not depend on is fine.
    let out = pickarm(&[
        "expr",
        "1/exp(1000) + time",
        "--at",
        "1",
        "--json",
        "--as",
        "none",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(json(&out)["samples"][0]["value"], 1.0);
}

#[test]
fn fk_warns_beyond_a_range_and_lints_bare_angles() {
    let out = pickarm(&["fk", "--joints", "0,100d,0,0"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        stderr(&out).contains(
            "warning: --joints value 2 (shoulder) = 100.0000 deg is outside its range [-90, 90] deg"
        ),
        "{}",
        stderr(&out)
    );
    let out = pickarm(&["fk", "--joints", "0.4,30,0,0"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        stderr(&out)
            .contains("warning: --joints value 2 (shoulder): 30 rad (1719 deg): did you mean 30d?"),
        "{}",
        stderr(&out)
    );
    let out = pickarm(&["fk", "--joints", "0.4,30d,0,0"]);
    assert_eq!(stderr(&out), "");
}

// ---------------------------------------------------------------------------------------
// 7. Poor messages.

#[test]
fn negative_and_non_finite_flags_say_what_is_wrong() {
    for (args, message) in [
        (
            &["simulate", "--end", "-1"][..],
            "invalid value '-1' for '--end <END>': must be positive",
        ),
        (
            &["simulate", "--steps", "-1"],
            "invalid value '-1' for '--steps <STEPS>': must be positive",
        ),
        (
            &["crosscheck", "--steps", "-5"],
            "'--steps <STEPS>': must be positive",
        ),
        (
            &["workspace", "--samples", "-1"],
            "invalid value '-1' for '--samples <SAMPLES>': must be positive",
        ),
        (&["workspace", "--seed", "-1"], "must not be negative"),
        (
            &["crosscheck", "--tolerance", "nan"],
            "'--tolerance <TOLERANCE>': must be a finite number, got `nan`",
        ),
        (&["crosscheck", "--tolerance", "-1"], "must not be negative"),
        (
            &[
                "traj", "--from", "0,0,0,0", "--to", "0,0,0,0", "--dt", "-0.1",
            ],
            "'--dt <S>': must be positive",
        ),
        (&["simulate", "--steps", "2.5"], "must be a whole number"),
        (&["expr", "time", "--at", "inf"], "must be a finite number"),
        (
            &["workspace", "--tolerance", "nan"],
            "must be a finite number",
        ),
        (
            &["animate", "--width", "-3"],
            "'--width <WIDTH>': must be positive",
        ),
    ] {
        let out = pickarm(args);
        fails_with(&out, 2, message);
        assert!(!stderr(&out).contains("unexpected argument"), "{args:?}");
    }
}

#[test]
fn absurd_positions_say_so() {
    fails_with(
        &pickarm(&["ik", "--position", "1e308,0,0", "--pitch", "0d"]),
        2,
        "--position: a coordinate is 1e308 mm, more than the limit of 1e9 mm (1000 km)",
    );
    let out = pickarm(&["ik", "--position", "1e7,0,0", "--pitch", "0d"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(!stderr(&out).contains("NaN"), "{}", stderr(&out));
}
