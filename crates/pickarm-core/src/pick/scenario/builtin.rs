//! The built-in scenarios, named like the built-in models and zones.
use std::path::Path;

use super::checked::Scenario;
use super::parse::{load_scenario, parse_scenario_str};
use crate::model::ModelError;

/// The built-in example scenario (`models/eggplant_row.toml`): the seed paper's arm on a
/// platform along a generated eggplant row; `pickarm demo` runs it.
const EGGPLANT_ROW: &str = include_str!("../../../models/eggplant_row.toml");

/// The text of a built-in scenario (`eggplant-row`), if `name` is one.
pub fn builtin_scenario_source(name: &str) -> Option<&'static str> {
    match name {
        "eggplant-row" => Some(EGGPLANT_ROW),
        _ => None,
    }
}

/// Reads a scenario given as a built-in name (`eggplant-row`) or a path, the same
/// resolution models and zones use: a built-in name wins, anything else is a path.
pub fn load_scenario_named(name_or_path: &str) -> Result<Scenario, ModelError> {
    match builtin_scenario_source(name_or_path) {
        Some(text) => parse_scenario_str(text, &format!("<builtin:{name_or_path}>"), None),
        None => load_scenario(Path::new(name_or_path)),
    }
}
