//! Fuzz target for URDF files: parse, select the chain, build the model (fixed joints
//! merged, inertials combined); for whatever loads, forward kinematics, the info report,
//! the generated mechanism and the conversion back to URDF. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pickarm_core::kinematics::{KinematicsData, compute_forward_kinematics};
use pickarm_core::model::{UrdfOptions, load_urdf_str, model_info};

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let Ok((model, _warnings)) = load_urdf_str(&text, "fuzz.urdf", None, &UrdfOptions::default())
    else {
        return;
    };
    let mut kin = KinematicsData::new(&model);
    compute_forward_kinematics(&model, &mut kin, &model.zero_configuration());
    let mech = pickarm_core::mbd::mechanism_from_model(&model);
    let _ = model_info(&model, Some(&mech));
    let _ = pickarm_core::convert::model_to_urdf(&model, Some(&mech));
});
