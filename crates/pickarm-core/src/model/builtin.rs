//! Built-in models, shipped inside the binary (no files needed at run time).
use super::compile::load_model_str;
use super::robot::Model;

const EGGPLANT: &str = include_str!("../../models/eggplant.toml");
const PUMA560: &str = include_str!("../../models/puma560.toml");
const UR5: &str = include_str!("../../models/ur5.toml");

/// Names accepted by [`builtin_model`] and by `--model`: the seed paper's arm, and two
/// published 6-DOF arms for general (numeric) kinematics.
pub const BUILTIN_NAMES: &[&str] = &["eggplant", "puma560", "ur5"];

/// The model-file text of a built-in model (what `pickarm model NAME` prints).
pub fn builtin_source(name: &str) -> Option<&'static str> {
    match name {
        "eggplant" => Some(EGGPLANT),
        "puma560" => Some(PUMA560),
        "ur5" => Some(UR5),
        _ => None,
    }
}

/// The model-file text of a built-in model, or why there is none: `no built-in model
/// `NAME` (built-in models: eggplant, puma560, ur5)`.
pub fn builtin_source_named(name: &str) -> Result<&'static str, String> {
    builtin_source(name).ok_or_else(|| {
        format!(
            "no built-in model `{name}` (built-in models: {})",
            BUILTIN_NAMES.join(", ")
        )
    })
}

/// A built-in model, compiled.
pub fn builtin_model(name: &str) -> Option<Model> {
    let text = builtin_source(name)?;
    // The built-in files are tested to compile; a failure here is a build defect.
    Some(load_model_str(text, &format!("<builtin:{name}>")).expect("built-in model compiles"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_built_in_lists_the_names() {
        assert_eq!(builtin_source_named("ur5"), Ok(UR5));
        assert_eq!(
            builtin_source_named("nope").unwrap_err(),
            "no built-in model `nope` (built-in models: eggplant, puma560, ur5)"
        );
    }
}
