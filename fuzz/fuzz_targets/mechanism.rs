//! Fuzz target for model files with a `[mechanism]` and `[simulation]`: parse and
//! compile the mechanism; for small ones (the solvers factor dense Jacobians), model
//! verify and a short simulation. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::mbd::{
    SimulationOptions, VerifyOptions, load_mechanism_str, simulate, verify, with_default_drive,
};

/// Largest mechanism assembled and simulated per input (keeps each run well under 1 s).
const MAX_PARTS: usize = 12;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok(mech) = load_mechanism_str(&text, "fuzz.toml") else {
        return;
    };
    if mech.parts().len() > MAX_PARTS {
        return;
    }
    let _ = verify(&mech, &VerifyOptions::default());
    let (mech, _) = with_default_drive(mech);
    let options = SimulationOptions {
        steps: Some(3),
        end: Some(1.0),
        ..Default::default()
    };
    if let Ok(res) = simulate(&mech, &options) {
        for j in &res.joints {
            assert!(j.displacement.iter().all(|x| x.is_finite()), "{}", j.name);
        }
    }
});
