//! Hostile files and streams: unreadable models, closed and unwritable stdout, FIFOs and devices, planted outputs.
use super::*;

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
