//! Workspace analysis, zone coverage and design optimization (issue 6).
use std::f64::consts::PI;

use nalgebra::Vector3;
use pickarm_core::design::{
    Evaluation, SearchOptions, minimize, optimize_study, paper_objective, parse_study_str,
};
use pickarm_core::model::{LengthUnit, Model, load_model_str};
use pickarm_core::rng::SplitMix64;
use pickarm_core::workspace::{
    Approach, ApproachRequirement, DexterityOptions, ReachChecker, SectionKind, UnreachableReason,
    WorkspaceError, WorkspaceOptions, compute_coverage, compute_dexterity, compute_workspace,
    parse_zone_str,
};

use crate::common::eggplant;

/// A planar 2R arm moving in the world x-z plane (joint axes along y), base at z = 1 m.
fn planar_2r(l1: f64, l2: f64, lim1: [f64; 2], lim2: [f64; 2]) -> Model {
    let text = format!(
        "name = \"2r\"\n[units]\nlength = \"m\"\nangle = \"deg\"\n[robot]\nbase = {{ translation = [0, 0, 1], rpy = [90, 0, 0] }}\n\
         [[robot.links]]\nname = \"j1\"\na = {l1}\nlimits = [{}, {}]\n[[robot.links]]\nname = \"j2\"\na = {l2}\nlimits = [{}, {}]\n",
        lim1[0], lim1[1], lim2[0], lim2[1]
    );
    load_model_str(&text, "2r.toml").unwrap()
}

fn options(samples: u64) -> WorkspaceOptions {
    WorkspaceOptions {
        samples,
        section_cells: 200,
        voxel_cells: 0,
        ..WorkspaceOptions::default()
    }
}

#[test]
fn planar_2r_full_range_section_area_is_the_annulus() {
    let (l1, l2) = (0.3, 0.2);
    let model = planar_2r(l1, l2, [-180.0, 180.0], [-180.0, 180.0]);
    let map = compute_workspace(&model, &options(400_000)).unwrap();
    assert_eq!(map.frame.kind, SectionKind::Planar);
    let exact = PI * ((l1 + l2).powi(2) - (l1 - l2).powi(2));
    let a = map.section_area();
    assert!(
        (a.value - exact).abs() <= a.error_bound,
        "area {} vs {exact}, bound {}",
        a.value,
        a.error_bound
    );
    assert!(
        a.error_bound < 0.05 * exact,
        "bound {} too loose",
        a.error_bound
    );
    assert!(
        (a.value - exact).abs() < 0.01 * exact,
        "area {} vs {exact}",
        a.value
    );
    assert!((map.reach - (l1 + l2)).abs() < 1e-3);
}

#[test]
fn few_samples_coarsen_the_grid_so_the_bound_still_holds() {
    // A fine grid over few samples would leave holes and understate the area far beyond
    // its bound; the grid is coarsened to about 16 samples per cell instead.
    let (l1, l2) = (0.3, 0.2);
    let model = planar_2r(l1, l2, [-180.0, 180.0], [-180.0, 180.0]);
    let exact = PI * ((l1 + l2).powi(2) - (l1 - l2).powi(2));
    for samples in [500, 2_000, 20_000] {
        let a = compute_workspace(&model, &options(samples))
            .unwrap()
            .section_area();
        assert!(
            (a.value - exact).abs() <= a.error_bound,
            "{samples} samples: {} vs {exact} +- {}",
            a.value,
            a.error_bound
        );
    }
}

/// Independent decision for the planar 2R arm: closed-form IK of (x, z) in its plane.
fn reaches_2r(l1: f64, l2: f64, lim1: [f64; 2], lim2: [f64; 2], x: f64, y: f64) -> bool {
    let d2 = x * x + y * y;
    let c2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    if c2.abs() > 1.0 {
        return false;
    }
    let inside = |q: f64, lim: [f64; 2]| {
        let (lo, hi) = (lim[0].to_radians(), lim[1].to_radians());
        [q - 2.0 * PI, q, q + 2.0 * PI]
            .iter()
            .any(|v| *v >= lo && *v <= hi)
    };
    [1.0, -1.0].iter().any(|s| {
        let q2 = s * c2.acos();
        let q1 = y.atan2(x) - (l2 * q2.sin()).atan2(l1 + l2 * q2.cos());
        inside(q1, lim1) && inside(q2, lim2)
    })
}

#[test]
fn planar_2r_limited_ranges_match_an_independent_monte_carlo() {
    let (l1, l2, lim1, lim2) = (0.3, 0.2, [-30.0, 120.0], [-90.0, 150.0]);
    let model = planar_2r(l1, l2, lim1, lim2);
    let map = compute_workspace(&model, &options(400_000)).unwrap();
    let a = map.section_area();
    let mut rng = SplitMix64::new(77);
    let n = 200_000;
    let hits = (0..n)
        .filter(|_| {
            reaches_2r(
                l1,
                l2,
                lim1,
                lim2,
                rng.uniform(-0.5, 0.5),
                rng.uniform(-0.5, 0.5),
            )
        })
        .count();
    let p = hits as f64 / n as f64;
    let mc = p; // box area 1 m^2
    let sigma = (p * (1.0 - p) / n as f64).sqrt();
    assert!(
        (a.value - mc).abs() <= a.error_bound + 4.0 * sigma,
        "grid {} +- {} vs MC {mc} +- {sigma}",
        a.value,
        a.error_bound
    );
}

#[test]
fn eggplant_section_is_revolved_and_volume_agrees_with_pappus() {
    let model = eggplant();
    let opts = WorkspaceOptions {
        samples: 300_000,
        section_cells: 128,
        voxel_cells: 48,
        ..WorkspaceOptions::default()
    };
    let map = compute_workspace(&model, &opts).unwrap();
    assert_eq!(map.frame.kind, SectionKind::Revolved);
    assert!(map.frame.full_turn);
    assert!((map.reach - 0.88).abs() < 2e-3, "reach {}", map.reach);
    let v = map.volume().unwrap();
    let pappus = map.section.revolved_volume();
    assert!(
        (v.value - pappus.value).abs() <= v.error_bound + pappus.error_bound,
        "{v:?} vs {pappus:?}"
    );
    // Same seed, same map, whatever the scheduling.
    let again = compute_workspace(&model, &opts).unwrap();
    assert_eq!(again.section, map.section);
}

#[test]
fn dexterity_map_is_inside_the_section_and_has_manipulability() {
    let model = eggplant();
    let map = compute_workspace(
        &model,
        &WorkspaceOptions {
            samples: 200_000,
            section_cells: 96,
            voxel_cells: 0,
            ..Default::default()
        },
    )
    .unwrap();
    let dex = compute_dexterity(
        &model,
        &map,
        &DexterityOptions {
            cells: 48,
            ..Default::default()
        },
    );
    assert!(dex.analytic);
    let approach = dex.approach_area();
    let section = map.section_area();
    assert!(
        approach.value > 0.1 * section.value
            && approach.value <= section.value + section.error_bound
    );
    assert!(dex.max_manipulability() > 0.0);
}

fn zone(text: &str) -> pickarm_core::workspace::Zone {
    parse_zone_str(text, "zone.toml", LengthUnit::Millimetre, None).unwrap()
}

#[test]
fn coverage_inside_partly_outside_and_fully_outside() {
    let model = eggplant();
    let inside = compute_coverage(
        &model,
        &zone("[zone]\nrectangle = { r = [500, 600], z = [300, 500] }\nspacing = 10\n"),
    );
    assert!(inside.analytic);
    assert_eq!(inside.fraction, 1.0, "{:?}", inside.uncovered);

    let outside = compute_coverage(
        &model,
        &zone("[zone]\nrectangle = { r = [1000, 1100], z = [300, 400] }\nspacing = 20\n"),
    );
    assert_eq!(outside.covered, 0);
    assert!(
        outside
            .failures
            .iter()
            .all(|(_, r)| *r == UnreachableReason::OutOfReach)
    );

    // Horizontal approach at shoulder height range: the wrist point is 180 mm short of
    // the gripper, so a point is reached iff it is within L2 + L3 = 700 mm of the shoulder.
    let partly = compute_coverage(
        &model,
        &zone("[zone]\nrectangle = { r = [700, 1000], z = [300, 400] }\nspacing = 10\n"),
    );
    let mut expected = 0;
    for zk in 0..=10 {
        for rk in 0..=30 {
            let (r, z) = (700.0 + 10.0 * rk as f64, 300.0 + 10.0 * zk as f64);
            expected += usize::from(((r - 180.0).powi(2) + (z - 340.0).powi(2)).sqrt() <= 700.0);
        }
    }
    assert_eq!(partly.points, 31 * 11);
    assert_eq!(partly.covered, expected);
    assert!(partly.fraction > 0.2 && partly.fraction < 0.9);
    assert_eq!(partly.uncovered[0].reason, UnreachableReason::OutOfReach);
}

#[test]
fn unreachable_reasons_are_told_apart() {
    let model = eggplant();
    let checker = ReachChecker::new(&model, ApproachRequirement::default());
    let mut data = pickarm_core::kinematics::KinematicsData::new(&model);
    let reason = |p: Vector3<f64>, data: &mut _| match checker.check(data, p, None, false) {
        pickarm_core::workspace::Reachability::Unreachable(r) => Some(r),
        _ => None,
    };
    // Too high for a horizontal approach, reachable pointing up.
    assert_eq!(
        reason(Vector3::new(0.2, 0.0, 1.1), &mut data),
        Some(UnreachableReason::ApproachImpossible)
    );
    // Wrist point 100 mm from the shoulder: needs the elbow beyond 150 deg.
    assert_eq!(
        reason(Vector3::new(0.28, 0.0, 0.34), &mut data),
        Some(UnreachableReason::JointLimit)
    );
    assert_eq!(
        reason(Vector3::new(2.0, 0.0, 0.34), &mut data),
        Some(UnreachableReason::OutOfReach)
    );
    // An arm with L2 = 400, L3 = 200 cannot fold the wrist point closer than 200 mm.
    let text = pickarm_core::model::builtin_source("eggplant")
        .unwrap()
        .replacen("a = 350", "a = 400", 1)
        .replacen("a = 350", "a = 200", 1);
    let uneven = load_model_str(&text, "uneven.toml").unwrap();
    let checker = ReachChecker::new(
        &uneven,
        ApproachRequirement {
            approach: Approach::Any,
            tolerance: 0.0,
        },
    );
    let mut data = pickarm_core::kinematics::KinematicsData::new(&uneven);
    let r = checker.check(&mut data, Vector3::new(0.01, 0.0, 0.34), None, false);
    assert_eq!(
        r,
        pickarm_core::workspace::Reachability::Unreachable(UnreachableReason::TooClose)
    );
}

#[test]
fn zone_file_errors_name_line_and_column() {
    let err = |text: &str| {
        parse_zone_str(text, "zone.toml", LengthUnit::Millimetre, None)
            .unwrap_err()
            .to_string()
    };
    let e =
        err("[zone]\nrectangle = { r = [450, 650], z = [200, 900] }\napproach = \"diagonal\"\n");
    assert!(
        e.starts_with("zone.toml:3:12:") && e.contains("unknown approach"),
        "{e}"
    );
    let e = err("[zone]\nrectangle = { r = [650, 450], z = [200, 900] }\n");
    assert!(
        e.starts_with("zone.toml:2:19:") && e.contains("r_min <= r_max"),
        "{e}"
    );
    let e = err(
        "[zone]\nrectangle = { r = [450, 650], z = [200, 900] }\nbox = { min = [0, 0, 0], max = [1, 1, 1] }\n",
    );
    assert!(
        e.starts_with("zone.toml:1:1:") && e.contains("exactly one"),
        "{e}"
    );
    let e = err("[zone]\nrectangle = { r = [450, 650], z = [200, 900] }\ncolour = 3\n");
    assert!(
        e.starts_with("zone.toml:3:1:") && e.contains("colour"),
        "{e}"
    );
    let e = err("[zone]\nrectangle = { r = [450, 650], z = [200, 900] }\ntolerance = -5\n");
    assert!(e.starts_with("zone.toml:3:13:"), "{e}");
    assert!(matches!(
        pickarm_core::workspace::load_zone("no-such-zone", LengthUnit::Millimetre),
        Err(WorkspaceError::UnknownZone { .. })
    ));
}

#[test]
fn points_zone_reads_a_csv_relative_to_the_zone_file() {
    let dir = std::env::temp_dir().join(format!("pickarm-zone-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("fruit.csv"),
        "x,y,z\n550,0,400\n0,550,600\n5000,0,400\n",
    )
    .unwrap();
    std::fs::write(dir.join("zone.toml"), "[zone]\npoints = \"fruit.csv\"\n").unwrap();
    let z = pickarm_core::workspace::load_zone_file(&dir.join("zone.toml"), LengthUnit::Millimetre)
        .unwrap();
    let report = compute_coverage(&eggplant(), &z);
    assert_eq!((report.points, report.covered), (3, 2));
    std::fs::write(dir.join("fruit.csv"), "x,y,z\n550,0,400\n1,2,oops\n").unwrap();
    let e = pickarm_core::workspace::load_zone_file(&dir.join("zone.toml"), LengthUnit::Millimetre)
        .unwrap_err()
        .to_string();
    assert!(e.contains("fruit.csv:3:5:"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn minimizer_finds_a_known_constrained_optimum() {
    // min (x - 3)^2 + (y - 2)^2 subject to x + y >= 6: optimum (3.5, 2.5) on the diagonal.
    let eval = |x: &[f64]| {
        let ok = x[0] + x[1] >= 6.0;
        Ok(Evaluation {
            x: x.to_vec(),
            objective: (x[0] - 3.0).powi(2) + (x[1] - 2.0).powi(2),
            coverage: f64::from(u8::from(ok)),
            feasible: ok,
        })
    };
    let options = SearchOptions {
        grid_points: 11,
        min_step: 1e-6,
        max_evaluations: 20_000,
        seed: 5,
    };
    let r = minimize(&[[0.0, 10.0], [0.0, 10.0]], &options, &eval).unwrap();
    assert!(
        r.best.feasible && r.best.objective < 0.5 + 1e-3,
        "{:?}",
        r.best
    );
    assert!(
        (r.best.x[0] - 3.5).abs() < 0.03 && (r.best.x[1] - 2.5).abs() < 0.03,
        "{:?}",
        r.best
    );
}

const STUDY: &str = r#"
model = "eggplant"
objective = "paper"
[zone]
unit = "mm"
box = { min = [800, 0, 340], max = [800, 0, 340] }
approach = "horizontal"
[[variables]]
name = "x1"
link = 2
field = "a"
bounds = [200, 500]
[[variables]]
name = "x2"
link = 3
field = "a"
bounds = [200, 500]
[rounding]
step = 50
[solver]
grid = 11
min_step = 0.001
"#;

#[test]
fn eq1_study_with_a_known_answer() {
    // One fruit 800 mm out at shoulder height, horizontal approach: the wrist point is
    // 620 mm from the shoulder, so feasibility is x1 + x2 >= 620. Eq. 1 increases in both
    // lengths and is concave along that line, so the optimum is the end of the feasible
    // segment with the shorter forearm: x2 = 200, x1 = 420.
    let study = parse_study_str(STUDY, "study.toml", None).unwrap();
    let report = optimize_study(&study).unwrap();
    let x = &report.optimum.x;
    assert!(
        (x[0] - 420.0).abs() < 0.05 && (x[1] - 200.0).abs() < 0.05,
        "{x:?}"
    );
    assert!((report.optimum.objective - paper_objective(420.0, 200.0)).abs() < 100.0);
    assert!(
        report.active.iter().any(|a| a.starts_with("coverage")),
        "{:?}",
        report.active
    );
    assert!(
        report.active.iter().any(|a| a.starts_with("x2 >= 200")),
        "{:?}",
        report.active
    );
    let rounded = report.rounded.unwrap();
    assert_eq!(rounded.x, vec![450.0, 200.0]);
    assert_eq!(rounded.coverage, 1.0);
}

#[test]
fn study_errors_name_line_and_column() {
    let bad = STUDY.replace(
        "field = \"a\"\nbounds = [200, 500]\n[[variables]]",
        "field = \"length\"\nbounds = [200, 500]\n[[variables]]",
    );
    let e = parse_study_str(&bad, "study.toml", None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("study.toml:11:9:") && e.contains("unknown field"),
        "{e}"
    );
    let bad = STUDY.replace("link = 3", "link = 9");
    let e = parse_study_str(&bad, "study.toml", None)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("study.toml:15:8:"), "{e}");
}
