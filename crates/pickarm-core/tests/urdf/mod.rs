//! URDF import: forward kinematics of real arms against Pinocchio 4.1 (fixtures made by
//! `tools/fixtures/urdf_fk.py`), the chain options and every error case.
mod chains;
mod conversion;
mod errors;

use std::path::{Path, PathBuf};

use pickarm_core::kinematics::gripper_pose;
use pickarm_core::model::{
    ModelError, UrdfOptions, load_model_with, load_urdf_file, load_urdf_str,
};
use serde_json::Value;

pub fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

fn fk_fixture() -> Value {
    let text = std::fs::read_to_string(fixtures().join("urdf_fk.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn options(tip: &str) -> UrdfOptions {
    UrdfOptions {
        tip: Some(tip.to_string()),
        base: None,
        package_paths: vec![fixtures().join("urdf/packages")],
        tool: None,
    }
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn urdf_error(text: &str) -> String {
    load_urdf_str(text, "bad.urdf", None, &UrdfOptions::default())
        .unwrap_err()
        .to_string()
}
