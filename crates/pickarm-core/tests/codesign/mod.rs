//! Co-design on the picking task: variants, reproduction by `pick`, determinism, the
//! search against a brute-force grid, infeasible designs, study-file errors.
mod errors;
mod reproduce;
mod search;
mod variants;

use pickarm_core::codesign::{CodesignStudy, parse_codesign_str};

use crate::common::TempDir;

/// A scenario study on the built-in eggplant row: the upper arm (listed lengths) and the
/// speed scale (listed), fruit per hour against the reach sum; `search` is appended.
pub fn eggplant_grid_study(search: &str) -> String {
    format!(
        r#"scenario = "eggplant-row"
[[variables]]
name = "upper_arm"
link = 2
field = "a"
values = [300, 350, 400]
[[variables]]
name = "speed"
kind = "speed_scale"
values = [0.75, 1.0, 1.25, 1.5]
[[objectives]]
metric = "fruit_per_hour"
sense = "max"
[[objectives]]
metric = "reach_sum"
sense = "min"
reference = 0.5
{search}
"#
    )
}

/// Parses study text written into `dir` (so relative paths resolve there).
pub fn study_in(dir: &TempDir, text: &str) -> CodesignStudy {
    let path = dir.write("study.toml", text);
    parse_codesign_str(text, &path.display().to_string(), Some(dir.path()))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The apple wall example study, its search cut to `population` x `generations`.
pub fn apple_wall_study(population: usize, generations: usize) -> CodesignStudy {
    let examples = concat!(env!("CARGO_MANIFEST_DIR"), "/models/examples");
    let text = std::fs::read_to_string(format!("{examples}/apple_wall_study.toml")).unwrap();
    let cut = text
        .replace("population = 40", &format!("population = {population}"))
        .replace("generations = 25", &format!("generations = {generations}"));
    parse_codesign_str(
        &cut,
        &format!("{examples}/apple_wall_study.toml"),
        Some(std::path::Path::new(examples)),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}
