//! Scenario files: the arm, the fruit (a CSV or a seeded greenhouse row), the approach,
//! fixed times, the bin, home, obstacles, the pick order and platform stops. TOML with
//! declared `[units]`, parsed with spans so every error names file, line and column,
//! converted to SI once here.
pub(crate) mod builtin;
pub(crate) mod checked;
pub(crate) mod checker;
pub(crate) mod fruit_csv;
pub(crate) mod objects;
pub(crate) mod parse;
mod sections;
pub(crate) mod spec;

pub use crate::limits::MAX_FRUITS;
pub use checked::{
    ApproachDirection, DEFAULT_DETACH, DEFAULT_GRIP, DEFAULT_RELEASE, PickOrder, Scenario,
    ScenarioPositions,
};
pub use fruit_csv::parse_fruit_csv;
pub use objects::{Fruit, Obstacle, Stem};
pub use parse::{load_scenario, parse_scenario_str};
