//! Figures of a picking run: the cycle-time histogram, the time breakdown, and top and
//! side maps of the fruit coloured by outcome with the gripper's path and the platform
//! stops.
use std::path::{Path, PathBuf};

mod breakdown;
mod cycle_histogram;
mod pick_map;
pub(crate) mod style;

pub use breakdown::Breakdown;
pub use cycle_histogram::CycleHistogram;
pub use pick_map::{MapView, PickMap, View};

use crate::error::Result;
use crate::figure::render::save_figure;
use pickarm_core::pick::{PickPlan, PickTask};

/// Writes every picking figure (SVG and PNG) into `dir`; returns the paths.
pub fn pick_figures(dir: &Path, task: &PickTask, plan: &PickPlan) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    out.extend(save_figure(
        &CycleHistogram::new(&plan.report),
        dir,
        "pick_cycle_times",
        (820, 480),
    )?);
    out.extend(save_figure(
        &Breakdown::new(&plan.report),
        dir,
        "pick_breakdown",
        (820, 420),
    )?);
    let map = PickMap::new(task, plan);
    out.extend(save_figure(
        &map.view(View::Top),
        dir,
        "pick_map_top",
        (1000, 620),
    )?);
    out.extend(save_figure(
        &map.view(View::Side),
        dir,
        "pick_map_side",
        (1000, 560),
    )?);
    Ok(out)
}
