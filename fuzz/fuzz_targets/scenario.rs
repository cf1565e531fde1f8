//! Fuzz target for picking-scenario files: parse and check the scenario, compile the
//! picking task (arm, home, drop, limits, obstacles) for what parses, and plan the
//! picks when there are few fruit (at most 8, to keep each run short: planning
//! costs about a millisecond per fruit under coverage instrumentation). Nothing may
//! panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::pick::{compile_pick_task, parse_scenario_str, plan_picks};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(scenario) = parse_scenario_str(&text, "fuzz.toml", None) else {
        return;
    };
    let few = scenario.fruits.len() <= 8;
    let Ok(task) = compile_pick_task(scenario) else {
        return;
    };
    if few {
        let _ = plan_picks(&task);
    }
});
