//! The search: the same front on any number of threads and whoever scores the designs,
//! the exact front of a small grid found, NSGA-II on ZDT1 near its known front.
use pickarm_core::codesign::{
    DesignScore, Domain, Nsga2, Problem, Quantity, SearchMethod, SearchSettings, Sense, Variable,
    VariableTarget, evaluate_design, front_indices, hypervolume, optimize_codesign, run_search,
};

use super::{eggplant_grid_study, study_in};
use crate::common::TempDir;

const SMALL_SEARCH: &str = "[search]\npopulation = 6\ngenerations = 12\nseed = 3\n";

fn json(r: &pickarm_core::codesign::CodesignReport) -> String {
    serde_json::to_string(r).unwrap() + &r.pareto_csv()
}

/// One thread or two, rayon or a plain loop scoring the designs: the same report, bit
/// for bit (the JSON and every design of pareto.csv).
#[test]
fn the_front_does_not_depend_on_threads_or_on_who_scores() {
    let dir = TempDir::new("codesign-threads");
    let study = study_in(&dir, &eggplant_grid_study(SMALL_SEARCH));
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let one = pool(1).install(|| optimize_codesign(&study).unwrap());
    let two = pool(2).install(|| optimize_codesign(&study).unwrap());
    let serial = run_search(&study, |designs| {
        designs.iter().map(|x| evaluate_design(&study, x)).collect()
    })
    .unwrap();
    assert_eq!(json(&one), json(&two));
    assert_eq!(json(&one), json(&serial));
}

/// A 3 x 4 grid of listed values: the search's front is the brute-force front of the
/// twelve designs, point for point.
#[test]
fn the_front_of_a_small_grid_is_the_brute_force_front() {
    let dir = TempDir::new("codesign-grid");
    let study = study_in(&dir, &eggplant_grid_study(SMALL_SEARCH));
    let report = optimize_codesign(&study).unwrap();
    let mut grid: Vec<DesignScore> = Vec::new();
    for a in [300.0, 350.0, 400.0] {
        for s in [0.75, 1.0, 1.25, 1.5] {
            grid.push(evaluate_design(&study, &[a, s]));
        }
    }
    let mut expected: Vec<Vec<f64>> = front_indices(&study, &grid)
        .into_iter()
        .map(|i| grid[i].values.clone())
        .collect();
    let mut got: Vec<Vec<f64>> = report.pareto.iter().map(|p| p.values.clone()).collect();
    expected.sort_by(|a, b| a.partial_cmp(b).unwrap());
    got.sort_by(|a, b| a.partial_cmp(b).unwrap());
    assert_eq!(got, expected);
    assert_eq!(report.evaluations, 12);
    // Reach sum is the upper arm alone (m); fruit per hour grows with the speed.
    for p in &report.pareto {
        let reach = p.metrics.get("reach_sum").unwrap();
        assert!((reach - p.values[0] / 1000.0).abs() < 1e-15, "{reach}");
    }
}

fn zdt1_variables(n: usize) -> Vec<Variable> {
    (0..n)
        .map(|k| Variable {
            name: format!("x{k}"),
            target: VariableTarget::SpeedScale(Some(k)),
            bounds: [0.0, 1.0],
            domain: Domain::Continuous,
            quantity: Quantity::Factor,
            to_si: 1.0,
            unit: "1".into(),
        })
        .collect()
}

/// ZDT1 (Zitzler, Deb and Thiele 2000): f1 = x0, f2 = g (1 - sqrt(f1 / g)),
/// g = 1 + 9 mean(x1..). Its front is f2 = 1 - sqrt(f1), of hypervolume 2/3 against
/// (1, 1); NSGA-II at 40 x 100 comes within 3 % of it.
#[test]
fn nsga2_on_zdt1_comes_near_the_known_front() {
    let n = 6;
    let settings = SearchSettings {
        method: SearchMethod::Nsga2,
        population: 40,
        generations: 100,
        seed: 11,
        max_evaluations: 100_000,
    };
    let problem = Problem {
        variables: zdt1_variables(n),
        objectives: vec![(0, Sense::Min), (1, Sense::Min)],
        metric_count: 2,
    };
    let mut search = Nsga2::for_problem(problem, &settings, &vec![0.5; n]);
    while let Some(designs) = search.ask() {
        let scores = designs
            .iter()
            .map(|x| {
                let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1) as f64;
                let f2 = g * (1.0 - (x[0] / g).sqrt());
                DesignScore {
                    values: x.clone(),
                    metrics: vec![x[0], f2],
                    feasible: true,
                    violation: 0.0,
                    reason: None,
                }
            })
            .collect();
        search.tell(scores).unwrap();
    }
    let front: Vec<Vec<f64>> = search
        .population()
        .iter()
        .map(|&d| search.archive()[d].metrics.clone())
        .collect();
    let hv = hypervolume(&front, &[1.0, 1.0]);
    assert!(
        hv > 0.97 * 2.0 / 3.0 && hv <= 2.0 / 3.0 + 1e-12,
        "hypervolume {hv}"
    );
    assert_eq!(search.generations_done(), 100);
}

/// `tell` refuses scores of other designs than asked, and a wrong count.
#[test]
fn tell_refuses_scores_of_other_designs() {
    let dir = TempDir::new("codesign-tell");
    let study = study_in(&dir, &eggplant_grid_study(SMALL_SEARCH));
    let mut search = Nsga2::new(&study);
    let asked = search.ask().unwrap();
    let mut scores: Vec<DesignScore> = asked.iter().map(|x| evaluate_design(&study, x)).collect();
    assert!(
        search
            .tell(scores[1..].to_vec())
            .unwrap_err()
            .contains("got")
    );
    scores.swap(0, 1);
    assert!(search.tell(scores).unwrap_err().contains("asked for"));
}
