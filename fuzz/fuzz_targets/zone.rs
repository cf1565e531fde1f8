//! Fuzz target for zone files: parse and check the `[zone]` table, then lay out its
//! check points for the eggplant arm. Nothing may panic or hang.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use pickarm_core::model::{LengthUnit, Model, builtin_model};
use pickarm_core::workspace::{parse_zone_str, zone_check_points};

fn model() -> &'static Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL.get_or_init(|| builtin_model("eggplant").expect("built-in model"))
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(zone) = parse_zone_str(&text, "fuzz.toml", LengthUnit::Millimetre, None) else {
        return;
    };
    let points = zone_check_points(model(), &zone);
    assert!(points.len() <= pickarm_core::limits::MAX_ZONE_POINTS + 1);
});
