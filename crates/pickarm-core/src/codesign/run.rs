//! A scenario study run on this machine: NSGA-II asks, rayon scores each generation's
//! new designs in parallel (collected in order, so the run does not depend on the
//! thread count), the report is built from the archive.
use rayon::prelude::*;

use super::evaluate::{DesignScore, evaluate_design, evaluate_written};
use super::nsga2::Nsga2;
use super::report::CodesignReport;
use super::study::CodesignStudy;
use crate::design::DesignError;

/// Runs `study`'s search with the designs scored in parallel here.
pub fn optimize_codesign(study: &CodesignStudy) -> Result<CodesignReport, DesignError> {
    run_search(study, |designs| {
        designs
            .par_iter()
            .map(|x| evaluate_design(study, x))
            .collect()
    })
}

/// Runs `study`'s search with `score` scoring each generation's new designs (in order):
/// the same front whoever scores them.
pub fn run_search(
    study: &CodesignStudy,
    mut score: impl FnMut(&[Vec<f64>]) -> Vec<DesignScore>,
) -> Result<CodesignReport, DesignError> {
    let mut search = Nsga2::new(study);
    while let Some(designs) = search.ask() {
        let scores = score(&designs);
        search.tell(scores).map_err(DesignError::Solver)?;
    }
    let base = evaluate_written(study);
    Ok(CodesignReport::new(study, &search, &base))
}
