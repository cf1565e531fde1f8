//! Picking tasks (issue 11): move times against Ruckig's fixtures, every kind of
//! unpicked fruit with its reason, FK at every grasp, straight approaches that stay on
//! their line, moves whose durations are Ruckig's, segments back to back from home to
//! home, the order rules against a brute-force best order, and located scenario errors.
use std::path::{Path, PathBuf};

use crate::common::TempDir as Scratch;

use pickarm_core::kinematics::gripper_pose;
use pickarm_core::model::builtin_source;
use pickarm_core::pick::{
    PickPlan, PickTask, SegmentKind, SegmentMotion, compile_pick_task, joint_min_time,
    load_pick_task, move_time, parse_scenario_str, plan_picks,
};
use pickarm_core::traj::{MotionLimits, plan_trajectory};

/// The eggplant arm with its waist limited to [-90, 90] deg (so fruit behind it need
/// joints outside their ranges).
fn narrow_waist_eggplant(dir: &Scratch) -> PathBuf {
    let text = builtin_source("eggplant").unwrap().replacen(
        "limits = [-180, 180]",
        "limits = [-90, 90]",
        1,
    );
    assert!(text.contains("limits = [-90, 90]"));
    dir.write("narrow.toml", &text)
}

const TAIL: &str = r#"
[approach]
direction = "radial"
pre_grasp = 60
speed = 200
acceleration = 1000
[times]
detect = 0.1
grip = 0.5
detach = 1.0
release = 0.3
[home]
joints = [0, 90, -150, 60]
[drop]
joints = [-30, 60, -120, 60]
every = 1
"#;

/// Checks every invariant of a run that does not depend on the scenario.
fn check_run(task: &PickTask, plan: &PickPlan) {
    let r = &plan.report;
    let s = &task.scenario;
    // FK at every grasp equals the fruit (robot frame at its stop).
    for p in r.picks.iter().filter(|p| p.picked) {
        let i = s.fruits.iter().position(|f| f.id == p.id).unwrap();
        let stop = plan.stops[p.stop.unwrap()];
        let fruit = s.fruits[i].position - stop.shift;
        let g = gripper_pose(&task.model, p.joints.as_ref().unwrap()).translation;
        assert!(
            (g - fruit).norm() < 1e-9,
            "{}: grasp misses the fruit by {}",
            p.id,
            (g - fruit).norm()
        );
        assert!(
            task.model
                .joints()
                .iter()
                .zip(p.joints.as_ref().unwrap())
                .all(|(j, q)| j.within_limits(*q))
        );
    }
    // Segments back to back from 0 to the total; motion segments continuous.
    let mut clock = 0.0;
    let mut q = task.home.clone();
    for seg in &plan.segments {
        assert!(
            (seg.start - clock).abs() < 1e-9,
            "{:?} starts at {} not {clock}",
            seg.kind,
            seg.start
        );
        let (from, to) = seg.endpoints();
        let gap = from
            .iter()
            .zip(&q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(gap < 1e-9, "{:?} at {} jumps by {gap}", seg.kind, seg.start);
        q = to;
        clock += seg.duration;
    }
    assert!((clock - r.total_time).abs() < 1e-9);
    let homed = q.iter().zip(&task.home).all(|(a, b)| (a - b).abs() < 1e-12);
    assert!(homed || plan.segments.is_empty(), "the run ends at home");
    let sum: f64 = r.breakdown.values().sum();
    assert!((sum - r.total_time).abs() < 1e-9 * r.total_time.max(1.0));
    // The report's segments are the plan's, per pick, and sum to its cycle time.
    let listed: usize = r.picks.iter().map(|p| p.segments.len()).sum();
    assert_eq!(listed, plan.segments.len());
    for p in r.picks.iter().filter(|p| p.picked) {
        let t: f64 = p.segments.iter().map(|x| x.duration).sum();
        assert!((t - p.cycle_time.unwrap()).abs() < 1e-9);
    }
    for seg in &plan.segments {
        match &seg.motion {
            // Every move lasts what Ruckig (and the closed form) says for its ends.
            SegmentMotion::Move(_) => {
                let (from, to) = seg.endpoints();
                let ruckig = plan_trajectory(&task.limits, &[from.clone(), to.clone()])
                    .unwrap()
                    .duration();
                assert!(
                    (seg.duration - ruckig).abs() < 1e-9,
                    "{} vs {ruckig}",
                    seg.duration
                );
                let closed = move_time(&from, &to, &task.limits);
                assert!(
                    (closed - ruckig).abs() < 1e-9 * ruckig.max(1.0),
                    "{closed} vs {ruckig}"
                );
            }
            // Straight lines: every point on the segment from the pre-grasp point to the
            // fruit, the approach axis held, joint speeds within the limits.
            SegmentMotion::Line(line) => {
                let first = gripper_pose(&task.model, &line.joints[0]);
                let last = gripper_pose(&task.model, line.joints.last().unwrap());
                let (a, b) = (first.translation, last.translation);
                let dir = (b - a).normalize();
                for (k, qk) in line.joints.iter().enumerate() {
                    let g = gripper_pose(&task.model, qk);
                    let off = g.translation - a;
                    let dev = (off - dir * off.dot(&dir)).norm();
                    assert!(dev < 1e-8, "line point {k} is {dev} m off the line");
                    let along = off.dot(&dir);
                    assert!(along > -1e-9 && along < (b - a).norm() + 1e-9);
                    let axis = g.rotation.column(2).dot(&first.rotation.column(2));
                    assert!(axis > 1.0 - 1e-9, "approach axis turns on the line");
                }
                for w in line.joints.windows(2).zip(line.times.windows(2)) {
                    let dt = w.1[1] - w.1[0];
                    for ((x, y), l) in w.0[0].iter().zip(&w.0[1]).zip(&task.limits) {
                        assert!((y - x).abs() <= l.velocity * dt * (1.0 + 1e-9) + 1e-12);
                    }
                }
                let len = (b - a).norm();
                assert!(
                    (len - task.scenario.pre_grasp).abs() < 1e-9,
                    "line length {len}"
                );
            }
            SegmentMotion::Hold(_) | SegmentMotion::Platform { .. } => {}
        }
    }
    // The three orders pick the same fruit, and `optimized` is never slower.
    let o = r.order_times;
    assert!(
        o.optimized <= o.given + 1e-9 && o.optimized <= o.nearest + 1e-9,
        "{o:?}"
    );
}

#[test]
fn move_times_match_ruckig_fixtures() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/ruckig_durations.json");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    let cases = v["cases"].as_array().unwrap();
    assert!(cases.len() >= 50);
    for c in cases {
        let (vm, am, jm) = (
            nums(&c["max_velocity"]),
            nums(&c["max_acceleration"]),
            nums(&c["max_jerk"]),
        );
        let limits: Vec<MotionLimits> = (0..vm.len())
            .map(|k| MotionLimits::new(vm[k], am[k], jm[k]))
            .collect();
        let (start, target) = (nums(&c["start"]), nums(&c["target"]));
        let expected = c["duration"].as_f64().unwrap();
        let t = move_time(&start, &target, &limits);
        assert!(
            (t - expected).abs() < 1e-9 * expected.max(1.0),
            "{t} vs Ruckig {expected}"
        );
        // Each joint alone: Ruckig's independent minimum durations.
        for (k, d) in nums(&c["independent_min_durations"]).iter().enumerate() {
            let tk = joint_min_time(target[k] - start[k], &limits[k]);
            assert!((tk - d).abs() < 1e-9 * d.max(1.0), "joint {k}: {tk} vs {d}");
        }
    }
}

/// A scenario with one fruit of each outcome.
fn reasons_scenario(dir: &Scratch, platform: bool) -> PathBuf {
    let model = narrow_waist_eggplant(dir);
    dir.write(
        "fruits.csv",
        "id,x,y,z\nok1,500,200,500\nok2,450,-100,300\nfar,1500,0,500\nbehind,-500,0,500\nboxed,250,-433,500\n",
    );
    dir.write("plane.csv", "id,x,y,z,ax,ay,az\nplane,500,300,500,0,1,0\n");
    let platform = if platform {
        "[platform]\nstops = [0]\nspeed = 100\n"
    } else {
        ""
    };
    let text = format!(
        "name = \"reasons\"\nmodel = \"{}\"\norder = \"optimized\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n\
         [fruits]\nfile = \"fruits.csv\"\n{TAIL}\n[obstacles]\nfloor = 0\nlink_radius = 25\n\
         boxes = [{{ name = \"crate\", center = [150, -260, 500], size = [80, 80, 80] }}]\n{platform}",
        model.display()
    );
    dir.write("reasons.toml", &text)
}

#[test]
fn every_kind_of_unpicked_fruit_has_its_reason() {
    let dir = Scratch::new("reasons");
    let task = load_pick_task(&reasons_scenario(&dir, false)).unwrap();
    let plan = plan_picks(&task).unwrap();
    check_run(&task, &plan);
    let r = &plan.report;
    let reason = |id: &str| r.picks.iter().find(|p| p.id == id).unwrap().reason.clone();
    assert_eq!(reason("ok1"), None);
    assert_eq!(reason("ok2"), None);
    assert_eq!(reason("far").as_deref(), Some("out of reach"));
    assert_eq!(
        reason("behind").as_deref(),
        Some("outside the joint limits")
    );
    assert_eq!(reason("boxed").as_deref(), Some("collision with crate"));
    assert_eq!(r.picked, 2);
    assert_eq!(r.fruits, 5);
    assert!((r.harvest_rate - 0.4).abs() < 1e-12);
    assert!((r.fruit_per_hour - 3600.0 * 2.0 / r.total_time).abs() < 1e-9);
    assert_eq!(r.order.len(), 2);
    // The same fruit with a platform: out of reach from every stop.
    let task = load_pick_task(&reasons_scenario(&dir, true)).unwrap();
    let plan = plan_picks(&task).unwrap();
    let far = plan.report.picks.iter().find(|p| p.id == "far").unwrap();
    assert_eq!(
        far.reason.as_deref(),
        Some("not covered by any platform stop")
    );
    // A CSV approach out of the 4-DOF arm's plane: approach impossible; within a wide
    // enough tolerance cone it is projected into the plane and picked.
    let text = std::fs::read_to_string(dir.join("reasons.toml"))
        .unwrap()
        .replace("fruits.csv", "plane.csv");
    let task =
        compile_pick_task(parse_scenario_str(&text, "plane.toml", Some(dir.path())).unwrap())
            .unwrap();
    let plan = plan_picks(&task).unwrap();
    assert_eq!(
        plan.report.picks[0].reason.as_deref(),
        Some("approach impossible")
    );
    let wide = text.replace(
        "direction = \"radial\"",
        "direction = \"radial\"\ntolerance = 60",
    );
    let task =
        compile_pick_task(parse_scenario_str(&wide, "plane.toml", Some(dir.path())).unwrap())
            .unwrap();
    let plan = plan_picks(&task).unwrap();
    let p = &plan.report.picks[0];
    assert!(p.picked, "{:?}", p.detail);
    // The deviation is the angle between (0, 1, 0) and the radial direction.
    let radial = (300.0f64).atan2(500.0);
    let expected = std::f64::consts::FRAC_PI_2 - radial;
    assert!(
        (p.approach_deviation.unwrap() - expected).abs() < 1e-9,
        "{:?} vs {expected}",
        p.approach_deviation
    );
    check_run(&task, &plan);
}

/// Fruit on an arc at one radius and height, at waist angles `deg`, on-board storage:
/// the pick order is the only freedom.
fn arc_scenario(deg: &[f64], order: &str, dir: &Scratch) -> String {
    let mut csv = String::from("id,x,y,z\n");
    for (k, a) in deg.iter().enumerate() {
        let a = a.to_radians();
        csv.push_str(&format!(
            "f{k},{},{},500\n",
            600.0 * a.cos(),
            600.0 * a.sin()
        ));
    }
    let name = "arc.csv";
    dir.write(name, &csv);
    format!(
        "name = \"arc\"\nmodel = \"eggplant\"\norder = \"{order}\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n\
         [fruits]\nfile = \"{name}\"\n{}",
        TAIL.replace("every = 1", "every = 0")
    )
}

#[test]
fn optimized_order_is_the_brute_force_best() {
    // The moves turn the waist (the other joints barely move): from home (waist 0)
    // nearest neighbour takes 20, then -40 (60 deg away, nearer than 85), then 85 and
    // back, sweeping 20 + 60 + 125 + 85 deg; -40, 20, 85 sweeps 40 + 60 + 65 + 85.
    // Brute force over all six orders.
    let deg = [20.0, -40.0, 85.0];
    let dir = Scratch::new("arc-best");
    let run = |order: &str| {
        let text = arc_scenario(&deg, order, &dir);
        let task =
            compile_pick_task(parse_scenario_str(&text, "arc.toml", Some(dir.path())).unwrap())
                .unwrap();
        let plan = plan_picks(&task).unwrap();
        check_run(&task, &plan);
        (task, plan)
    };
    let (task, optimized) = run("optimized");
    let (_, given) = run("given");
    let (_, nearest) = run("nearest");
    assert_eq!(optimized.report.picked, 3);
    let t = |p: &PickPlan| p.report.total_time;
    assert!(
        t(&optimized) <= t(&nearest) + 1e-9 && t(&nearest) <= t(&given) + 1e-9,
        "{} {} {}",
        t(&optimized),
        t(&nearest),
        t(&given)
    );
    assert!((given.report.order_times.given - t(&given)).abs() < 1e-12);
    // Brute force: each fruit's pre-grasp configuration (start of its approach), the
    // move times between them, the fixed part of the cycle the same for every order.
    let pre: Vec<Vec<f64>> = (0..3)
        .map(|k| {
            let id = format!("f{k}");
            let p = optimized.report.picks.iter().find(|p| p.id == id).unwrap();
            p.segments
                .iter()
                .find(|s| s.kind == SegmentKind::Approach)
                .unwrap()
                .from
                .clone()
                .unwrap()
        })
        .collect();
    let mv = |a: &[f64], b: &[f64]| move_time(a, b, &task.limits);
    let fixed: f64 = optimized
        .report
        .breakdown
        .iter()
        .filter(|(k, _)| **k != SegmentKind::Move)
        .map(|(_, v)| v)
        .sum();
    let mut best = f64::INFINITY;
    let mut perm = vec![0usize, 1, 2];
    permutations(&mut perm, 0, &mut |p| {
        let mut c = mv(&task.home, &pre[p[0]]);
        for w in p.windows(2) {
            c += mv(&pre[w[0]], &pre[w[1]]);
        }
        c += mv(&pre[p[p.len() - 1]], &task.home);
        best = best.min(c + fixed);
    });
    assert!(
        (t(&optimized) - best).abs() < 1e-9,
        "optimized {} vs best {best}",
        t(&optimized)
    );
    assert!(
        t(&nearest) > best + 1e-3,
        "nearest {} should be worse than {best}: {:?} {:?} {:?} {:?}",
        t(&nearest),
        nearest.report.order,
        optimized.report.order,
        optimized.report.order_times,
        pre
    );
}

fn permutations(p: &mut Vec<usize>, k: usize, f: &mut dyn FnMut(&[usize])) {
    if k == p.len() {
        f(p);
        return;
    }
    for i in k..p.len() {
        p.swap(k, i);
        permutations(p, k + 1, f);
        p.swap(k, i);
    }
}

#[test]
fn the_example_row_is_picked_from_home_to_home() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/eggplant_row.toml");
    let task = load_pick_task(&path).unwrap();
    let plan = plan_picks(&task).unwrap();
    check_run(&task, &plan);
    let r = &plan.report;
    assert!(
        r.picked * 10 >= r.fruits * 7,
        "{} of {}",
        r.picked,
        r.fruits
    );
    assert!(r.breakdown.contains_key(&SegmentKind::Platform));
    // Deterministic: the same file gives the same run; another seed another row.
    let again = plan_picks(&load_pick_task(&path).unwrap()).unwrap();
    assert_eq!(again.report, plan.report);
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("seed = 7", "seed = 8");
    let other = parse_scenario_str(&text, "row.toml", path.parent()).unwrap();
    assert_ne!(other.fruits, task.scenario.fruits);
}

#[test]
fn scenario_errors_name_file_line_and_column() {
    let dir = Scratch::new("arc-errors");
    let base = arc_scenario(&[10.0], "given", &dir);
    let err = |text: &str| match parse_scenario_str(text, "s.toml", Some(dir.path())) {
        Ok(s) => match compile_pick_task(s) {
            Ok(_) => panic!("accepted"),
            Err(e) => e.to_string(),
        },
        Err(e) => e.to_string(),
    };
    let line_of =
        |text: &str, needle: &str| text.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let bad_order = base.replace("order = \"given\"", "order = \"fastest\"");
    let e = err(&bad_order);
    assert!(
        e.starts_with(&format!("s.toml:{}:", line_of(&bad_order, "fastest")))
            && e.contains("unknown order"),
        "{e}"
    );
    let bad_home = base.replace("joints = [0, 90, -150, 60]", "joints = [0, 90, -150]");
    let e = err(&bad_home);
    assert!(
        e.starts_with(&format!("s.toml:{}:", line_of(&bad_home, "[0, 90, -150]")))
            && e.contains("4 joints, got 3"),
        "{e}"
    );
    let out_of_range = base.replace("joints = [0, 90, -150, 60]", "joints = [0, 95, -150, 60]");
    let e = err(&out_of_range);
    assert!(
        e.contains("joint `shoulder` = 95 is outside its range [-90, 90]"),
        "{e}"
    );
    let unknown = base.replace("[times]", "[times]\nwait = 3");
    let e = err(&unknown);
    assert!(
        e.starts_with(&format!("s.toml:{}:", line_of(&unknown, "wait = 3"))),
        "{e}"
    );
    let negative = base.replace("speed = 200", "speed = -1");
    let e = err(&negative);
    assert!(
        e.starts_with(&format!("s.toml:{}:", line_of(&negative, "speed = -1")))
            && e.contains("positive"),
        "{e}"
    );
    let no_model = base.replace("model = \"eggplant\"", "model = \"no-such-arm\"");
    let e = err(&no_model);
    assert!(e.starts_with("s.toml:2:9:"), "{e}");
    // The fruit CSV's own line and column.
    dir.write("bad.csv", "id,x,y,z\na,1,2,3\nb,1,two,3\n");
    let bad_csv = base.replace("arc.csv", "bad.csv");
    let e = err(&bad_csv);
    assert!(
        e.contains(":3:5:") && e.contains("`two` is not a number"),
        "{e}"
    );
}
