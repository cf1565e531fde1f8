//! Fuzz target for picking-scenario files: parse and check the scenario. Nothing may
//! panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::pick::parse_scenario_str;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = parse_scenario_str(&text, "fuzz.toml", None);
});
