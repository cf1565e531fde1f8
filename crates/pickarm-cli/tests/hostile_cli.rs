//! Hostile inputs (issue 14): each class of failure a hostile user found, with the exact
//! exit code and message the command must give now. Classes: silently changed models,
//! success claimed without checking, crashes, hangs, valid requests that failed, wrong
//! values reported as fine, poor messages, housekeeping; and every command under an
//! 8 GiB address-space limit.
use std::path::Path;
use std::process::{Command, Output, Stdio};

use crate::run::{pickarm, stderr, stdout, temp_dir};

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(out)).unwrap_or_else(|e| panic!("bad JSON ({e}): {}", stdout(out)))
}

/// The built-in eggplant model file.
fn eggplant() -> String {
    stdout(&pickarm(&["model", "eggplant"]))
}

/// Writes `text` to `dir/name` and returns the path as a string.
fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// The eggplant with the first occurrence of `from` replaced by `to`; the file's path and
/// the 1-based line of the replacement.
fn variant(dir: &Path, name: &str, from: &str, to: &str) -> (String, usize) {
    let text = eggplant();
    assert!(text.contains(from), "`{from}` not in the eggplant model");
    let changed = text.replacen(from, to, 1);
    let at = changed.find(to).unwrap();
    let line = changed[..at].matches('\n').count() + 1;
    (write(dir, name, &changed), line)
}

/// Asserts exit code `code` and that stderr contains `needle`.
#[track_caller]
fn fails_with(out: &Output, code: i32, needle: &str) {
    assert_eq!(
        out.status.code(),
        Some(code),
        "exit code; stderr: {}",
        stderr(out)
    );
    assert!(
        stderr(out).contains(needle),
        "stderr lacks `{needle}`: {}",
        stderr(out)
    );
}

// ---------------------------------------------------------------------------------------
// 1. Silently changed models: every fixed-length array has exactly its length, every
//    number is finite, and the error names file:line:column.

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

#[test]
fn unreadable_model_files_are_named() {
    let dir = temp_dir("hostile-files");
    // Not UTF-8: the line and column of the first bad byte.
    let mut bytes = eggplant().into_bytes();
    let at = bytes.windows(5).position(|w| w == b"waist").unwrap();
    bytes[at] = 0xff;
    let path = dir.join("latin.toml");
    std::fs::write(&path, &bytes).unwrap();
    let line = bytes[..at].iter().filter(|&&b| b == b'\n').count() + 1;
    let col = at - bytes[..at].iter().rposition(|&b| b == b'\n').unwrap();
    fails_with(
        &pickarm(&["info", "--model", path.to_str().unwrap()]),
        2,
        &format!("{}:{line}:{col}: not UTF-8 text", path.display()),
    );
    // A symlink loop and a directory: what the OS says, not "no built-in model".
    let a = dir.join("loop-a.toml");
    let b = dir.join("loop-b.toml");
    std::os::unix::fs::symlink(&b, &a).unwrap();
    std::os::unix::fs::symlink(&a, &b).unwrap();
    for cmd in [
        &["info"][..],
        &["simulate"],
        &["workspace", "--samples", "100"],
    ] {
        let mut args = cmd.to_vec();
        args.extend(["--model", a.to_str().unwrap()]);
        fails_with(
            &pickarm(&args),
            2,
            &format!("{}: cannot read:", a.display()),
        );
    }
    fails_with(
        &pickarm(&[
            "workspace",
            "--samples",
            "100",
            "--zone",
            a.to_str().unwrap(),
        ]),
        2,
        &format!("{}: cannot read:", a.display()),
    );
    fails_with(
        &pickarm(&["optimize", a.to_str().unwrap()]),
        2,
        &format!("{}: cannot read:", a.display()),
    );
    fails_with(
        &pickarm(&["info", "--model", dir.to_str().unwrap()]),
        2,
        "is a directory",
    );
}

#[test]
fn a_closed_stdout_ends_the_run_quietly() {
    for args in [
        &["info", "--json"][..],
        &["model", "eggplant"],
        &["expr", "sin(time)", "--time", "0:100:0.001"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_pickarm"))
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Read nothing: close the pipe at once.
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
        assert!(!stderr(&out).contains("panicked"), "{}", stderr(&out));
        assert_eq!(stderr(&out), "", "{args:?}");
    }
}

// ---------------------------------------------------------------------------------------
// A second audit's cases, by class: each ends in a clear error or a correct answer.

/// Class 3: zone, study and scenario numbers beyond the length limit are located errors
/// (a zone to 1e20 mm used to overflow the check grid's capacity and panic).
#[test]
fn huge_zone_study_and_scenario_lengths_are_located_errors() {
    let dir = temp_dir("hostile-huge-zone");
    let zone = write(
        &dir,
        "z.toml",
        "[zone]\nunit = \"mm\"\nrectangle = { r = [450, 1e20], z = [200, 800] }\n",
    );
    for cmd in [
        vec!["workspace", "--samples", "20000", "--zone", zone.as_str()],
        vec!["report", "--zone", zone.as_str(), "--out", "/nonexistent/x"],
    ] {
        fails_with(
            &pickarm(&cmd),
            2,
            &format!(
                "{zone}:3:19: a coordinate of rectangle r is 1e20 mm, more than the limit of 1e9 mm"
            ),
        );
    }
    let boxed = write(
        &dir,
        "b.toml",
        "[zone]\nunit = \"mm\"\nbox = { min = [0, 0, 0], max = [1e20, 10, 10] }\n",
    );
    fails_with(
        &pickarm(&["workspace", "--samples", "20000", "--zone", &boxed]),
        2,
        "a coordinate of box max is 1e20 mm",
    );
    // A study's design bounds.
    let study = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../pickarm-core/models/eggplant_study.toml"
    ))
    .unwrap();
    let text = study.replacen("bounds = [200, 500]", "bounds = [200, 1e20]", 1);
    assert_ne!(text, study);
    let path = write(&dir, "s.toml", &text);
    fails_with(
        &pickarm(&["optimize", &path]),
        2,
        "a design bound is 1e20 mm, more than the limit of 1e9 mm",
    );
    // A scenario's base far away, and a fruit CSV coordinate.
    let row = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../pickarm-core/models/eggplant_row.toml"
    );
    let text = std::fs::read_to_string(row).unwrap();
    let far = text.replacen("stops = [0, 800, 1600]", "stops = [0, 1e300, 1600]", 1);
    assert_ne!(far, text);
    let path = write(&dir, "far.toml", &far);
    fails_with(
        &pickarm(&["pick", &path]),
        2,
        "platform stops is 1e300, more than the limit",
    );
    write(&dir, "f.csv", "id,x,y,z\na,500,0,400\nb,1e300,0,400\n");
    let csv = "name = \"x\"\nmodel = \"eggplant\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n\
               [fruits]\nfile = \"f.csv\"\n[home]\njoints = [0, 30, -60, 30]\n\
               [drop]\njoints = [90, 0, -30, 30]\n";
    let path = write(&dir, "csv.toml", csv);
    fails_with(
        &pickarm(&["pick", &path]),
        2,
        "f.csv:3:3: a coordinate is 1e300",
    );
}

/// Class 4: a FIFO given as a zone, study, scenario or results file is refused at once
/// (opening it used to block forever); outputs never replace a FIFO or a device.
#[test]
fn fifos_and_devices_are_refused_in_and_out() {
    let dir = temp_dir("hostile-fifo");
    let fifo = dir.join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        return; // no mkfifo here
    }
    let f = fifo.to_str().unwrap();
    let started = std::time::Instant::now();
    for cmd in [
        vec!["workspace", "--samples", "1000", "--zone", f],
        vec!["optimize", f],
        vec!["pick", f],
        vec!["plot", "--results", f, "--out", dir.to_str().unwrap()],
    ] {
        fails_with(&pickarm(&cmd), 2, "not a regular file");
    }
    assert!(started.elapsed().as_secs() < 20, "a loader blocked");
    fails_with(
        &pickarm(&["convert", "eggplant", "--to", "urdf", "--out", f]),
        2,
        "not a regular file (a folder, device or FIFO is never replaced)",
    );
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo_like()
    );
    // A symbolic link where the output goes is refused (never written through); the
    // file it points to is untouched and the link stays.
    let real = dir.join("real.urdf");
    std::fs::write(&real, "").unwrap();
    let link = dir.join("link.urdf");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    fails_with(
        &pickarm(&[
            "convert",
            "eggplant",
            "--to",
            "urdf",
            "--out",
            link.to_str().unwrap(),
        ]),
        2,
        "it is a symbolic link (pickarm never writes through a link in an output folder",
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(&real).unwrap(), "");
}

trait FifoLike {
    fn is_fifo_like(&self) -> bool;
}

impl FifoLike for std::fs::FileType {
    fn is_fifo_like(&self) -> bool {
        use std::os::unix::fs::FileTypeExt;
        self.is_fifo()
    }
}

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

/// Output files cannot be planted: a symbolic link where an output goes is refused and
/// its target untouched; a user's file that looks like an old temporary survives.
#[cfg(unix)]
#[test]
fn issue_19_outputs_cannot_be_planted() {
    let dir = temp_dir("i19-planted");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let precious = dir.join("precious.txt");
    std::fs::write(&precious, "keep").unwrap();
    std::os::unix::fs::symlink(&precious, out.join("results.csv")).unwrap();
    let notes = out.join(".notes.tmp-4194000");
    std::fs::write(&notes, "mine").unwrap();
    fails_with(
        &pickarm(&["simulate", "--out", out.to_str().unwrap(), "--steps", "10"]),
        2,
        "is a symbolic link",
    );
    assert_eq!(std::fs::read_to_string(&precious).unwrap(), "keep");
    assert_eq!(std::fs::read_to_string(&notes).unwrap(), "mine");
}

/// Names with control characters are refused where they stand (no terminal escape,
/// line break or C1 reaches a terminal, CSV or report); loaders quote file contents only
/// as a short escaped excerpt.
#[test]
fn issue_19_names_and_echoed_contents_are_safe() {
    let dir = temp_dir("i19-names");
    let (m, line) = variant(
        &dir,
        "esc.toml",
        "name = \"waist\"",
        "name = \"wa\\u001b]0;owned\\u0007ist\"",
    );
    fails_with(
        &pickarm(&["info", "--model", &m]),
        2,
        &format!(":{line}:8: a link name contains the control character U+001B"),
    );
    let o = pickarm(&["info", "--model", &m]);
    assert!(!stderr(&o).contains('\u{1b}'), "{:?}", stderr(&o));
    // A fruit file whose first line is an environment dump: 40 characters, escaped.
    let env: String = (0..200).map(|k| format!("VAR{k}=secret\0")).collect();
    let fruit = write(&dir, "environ", &env);
    let scenario = write(
        &dir,
        "s.toml",
        &format!(
            "name = \"s\"\nmodel = \"eggplant\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n[fruits]\nfile = \"{}\"\n\
             [home]\njoints = [0, 90, -150, 60]\n[drop]\njoints = [0, 90, -150, 60]\n",
            fruit.replace('\\', "\\\\")
        ),
    );
    let o = pickarm(&["pick", &scenario]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(!e.contains("VAR10=") && !e.contains('\0'), "{e}");
    assert!(e.contains("characters)"), "{e}");
    // A header-only fruit CSV is located in the CSV, not the scenario.
    let empty = write(&dir, "empty.csv", "id,x,y,z\n");
    let scenario = write(
        &dir,
        "s2.toml",
        &format!(
            "name = \"s\"\nmodel = \"eggplant\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n[fruits]\nfile = \"{}\"\n\
             [home]\njoints = [0, 90, -150, 60]\n[drop]\njoints = [0, 90, -150, 60]\n",
            empty.replace('\\', "\\\\")
        ),
    );
    fails_with(
        &pickarm(&["pick", &scenario]),
        2,
        "empty.csv:1:1: the fruit file has a header but no fruit rows",
    );
}

/// A standard output that cannot be written is an error that says so (exit 2), never a
/// panic or a silent success.
#[cfg(target_os = "linux")]
#[test]
fn issue_19_an_unwritable_stdout_is_an_error() {
    for args in [
        &["info"][..],
        &["fk", "--joints", "0,0,0,0"],
        &["ik", "--position", "600,0,500", "--pitch", "0", "--json"],
        &["model", "eggplant"],
        &["expr", "sin(time)", "--at", "1"],
        &["convert", "eggplant", "--to", "urdf"],
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_pickarm"))
            .args(args)
            .stdout(Stdio::from(full))
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("cannot write to standard output: No space left on device"),
            "{args:?}: {}",
            stderr(&o)
        );
        assert!(!stderr(&o).contains("panicked"));
    }
}

/// Options are acted on or refused: a zone gives its own approach, a redundant joint is
/// for 7-DOF arms, a pitch must be an angle, weights must not all be zero.
#[test]
fn issue_19_options_act_or_refuse() {
    fails_with(
        &pickarm(&[
            "workspace",
            "--zone",
            "eggplant",
            "--tolerance",
            "30",
            "--samples",
            "1000",
        ]),
        2,
        "cannot be used with",
    );
    fails_with(
        &pickarm(&[
            "workspace",
            "--approach",
            "any",
            "--tolerance",
            "10",
            "--samples",
            "1000",
        ]),
        2,
        "has no direction for a tolerance to widen",
    );
    fails_with(
        &pickarm(&[
            "ik",
            "--position",
            "600,0,500",
            "--pitch",
            "0",
            "--redundant",
            "0.3",
        ]),
        2,
        "the redundant joint options apply to 7-DOF arms",
    );
    fails_with(
        &pickarm(&["ik", "--position", "600,0,500", "--pitch", "1e308"]),
        2,
        "the pitch must be a finite angle",
    );
    fails_with(
        &pickarm(&[
            "ik",
            "--position",
            "600,0,500",
            "--pitch",
            "0",
            "--weights",
            "0,0,0,0",
        ]),
        2,
        "the joint weights are all zero",
    );
}
