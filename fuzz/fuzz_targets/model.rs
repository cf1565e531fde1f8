//! Fuzz target for model files (TOML): parse, check and compile; for whatever loads,
//! forward kinematics at zero and at the limits, the info report and the TOML
//! conversion. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::kinematics::{KinematicsData, compute_forward_kinematics, get_gripper_pose};
use pickarm_core::model::{ModelError, load_model_str, model_info};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let model = match load_model_str(&text, "fuzz.toml") {
        Ok(m) => m,
        Err(ModelError::Invalid { pos, .. }) => {
            // A located error points into the file.
            assert!(pos.line >= 1 && pos.column >= 1);
            assert!(pos.line <= text.lines().count().max(1) + 1);
            return;
        }
        Err(_) => return,
    };
    let mut kin = KinematicsData::new(&model);
    let zero = model.zero_configuration();
    compute_forward_kinematics(&model, &mut kin, &zero);
    let p = get_gripper_pose(&kin).translation;
    assert!(
        p.iter().all(|x| x.is_finite()),
        "FK at zero is not finite: {p:?}"
    );
    let limits: Vec<f64> = model
        .joints()
        .iter()
        .map(|j| {
            let [lo, hi] = j.limits();
            if hi.is_finite() {
                hi
            } else if lo.is_finite() {
                lo
            } else {
                1.0
            }
        })
        .collect();
    compute_forward_kinematics(&model, &mut kin, &limits);
    let _ = model_info(&model, None);
    let _ = pickarm_core::convert::model_to_toml(
        &model,
        None,
        pickarm_core::model::Convention::Standard,
    );
});
