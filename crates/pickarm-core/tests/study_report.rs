//! `StudyResults::report` against the analyses run on their own: the study's JSON must
//! say what `pickarm ik`, `workspace`, `verify`, `simulate` and `pick` say of the same
//! arm (two commands never disagree about the same question).
use pickarm_core::design::{OptimizationSummary, load_study, optimize_study};
use pickarm_core::kinematics::ik::solve_ik;
use pickarm_core::kinematics::ik_report;
use pickarm_core::mbd::{LoadedMechanism, SimulationSummary, VerifyOptions, simulate};
use pickarm_core::model::{UrdfOptions, builtin_model};
use pickarm_core::pick::{load_pick_task_named, plan_picks};
use pickarm_core::study::{StudyRequest, run};
use pickarm_core::workspace::analyze_workspace;

#[test]
fn the_study_report_equals_each_analysis_run_alone() {
    let request = StudyRequest {
        workspace_samples: 20_000,
        ..StudyRequest::default()
    };
    let results = run(&request, &|_, _, _| {}).unwrap();
    let report = results.report();
    let model = builtin_model("eggplant").unwrap();

    assert_eq!(report.ik_samples.len(), request.ik_samples);
    for (sample, got) in results.ik_samples.iter().zip(&report.ik_samples) {
        let alone = ik_report(&model, &sample.request, &solve_ik(&model, &sample.request));
        assert_eq!(got.answer, alone);
        assert_eq!(got.position, <[f64; 3]>::from(sample.pose.translation));
    }

    let ws = &results.workspace;
    let alone = analyze_workspace(&model, &ws.request, &|_| true).unwrap();
    assert_eq!(report.workspace.report, alone.report(&model, &ws.request));
    assert!(
        report.workspace.report.coverage.is_some(),
        "the paper's zone is covered"
    );

    let task = load_pick_task_named("eggplant-row").unwrap();
    let plan = plan_picks(&task).unwrap();
    assert_eq!(report.pick.as_ref(), Some(&plan.report));

    let (loaded, _) = LoadedMechanism::load("eggplant", &UrdfOptions::default())
        .unwrap()
        .with_default_drive();
    let sim = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
    assert_eq!(
        report.simulation.as_ref(),
        Some(&SimulationSummary::new(&sim, &loaded.warnings))
    );
    assert_eq!(report.simulation_error, None);
    assert_eq!(report.verify, loaded.verify(&VerifyOptions::default()));
    let study = load_study("eggplant").unwrap();
    let design = optimize_study(&study).unwrap();
    assert_eq!(
        report.design,
        Some(OptimizationSummary::new(&study, &design))
    );

    let json = serde_json::to_value(&report).unwrap();
    for key in [
        "model",
        "ik_samples",
        "workspace",
        "verify",
        "simulation",
        "pick",
    ] {
        assert!(!json[key].is_null(), "{key} is in the JSON");
    }
    assert_eq!(json["workspace"]["samples"], 20_000);
}
