//! Fuzz target for design-study files: parse and check the study (model, objective,
//! zone, variables, constraints, rounding, solver and workspace settings) and build the
//! model at the lower bounds of its variables. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::design::parse_study_str;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(study) = parse_study_str(&text, "fuzz.toml", None) else {
        return;
    };
    let lower: Vec<f64> = study.variables.iter().map(|v| v.bounds[0]).collect();
    let _ = study.model_at(&lower);
});
