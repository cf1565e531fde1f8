//! A loaded mechanism's simulation as one call (the stages `simulate` composes, with the
//! file's settings and the default drive): what `pickarm simulate` and Python's
//! `simulate` run, so both give the same run of the same file.
use super::{
    LoadedMechanism, MbdError, Mechanism, SimulationOptions, SimulationResults, SimulationSummary,
    simulate, with_default_drive_over,
};

/// The results of [`simulate_loaded`].
#[derive(Debug, Clone)]
pub struct SimulationRun {
    /// The mechanism that ran (swept by the default drive when it had no motions): what
    /// a figure or animation of the run draws.
    pub mechanism: Mechanism,
    /// Every time series of the run.
    pub results: SimulationResults,
    /// The serializable summary (`simulate --json`), with the load warnings.
    pub summary: SimulationSummary,
    /// Said when the mechanism had no motions and the default drive swept its joints.
    pub drive_note: Option<String>,
}

/// Simulates `loaded` with `options`, every `None` taken from the file's `[simulation]`
/// settings; a mechanism without motions is swept over the whole run
/// ([`with_default_drive_over`], its note returned).
pub fn simulate_loaded(
    loaded: LoadedMechanism,
    options: SimulationOptions,
) -> Result<SimulationRun, MbdError> {
    let options = options.or_settings(&loaded.settings);
    let end = options.end.unwrap_or(loaded.settings.end);
    let (mechanism, drive_note) = with_default_drive_over(loaded.mechanism, end);
    let results = simulate(&mechanism, &options)?;
    let summary = SimulationSummary::new(&results, &loaded.warnings);
    Ok(SimulationRun {
        mechanism,
        results,
        summary,
        drive_note,
    })
}
