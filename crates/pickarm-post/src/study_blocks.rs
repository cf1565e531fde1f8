//! The study report's building blocks: numbers in the model's display units, and a
//! figure saved to `figures/` with the report block that shows it.
use std::path::{Path, PathBuf};

use crate::error::{PostError, Result};
use crate::report::Block;
use crate::{Plot, save_figure};

/// A length (m) in the display unit to 0.1 mm, number only:
/// [`DisplayUnits::length_number`](pickarm_core::model::DisplayUnits::length_number).
pub(super) fn len(u: pickarm_core::model::DisplayUnits, v: f64) -> String {
    u.length_number(v)
}

/// `[x, y, z]` of a point (m) in the display unit:
/// [`DisplayUnits::point`](pickarm_core::model::DisplayUnits::point).
pub(super) fn point(u: pickarm_core::model::DisplayUnits, p: &nalgebra::Vector3<f64>) -> String {
    u.point((*p).into())
}

/// `x` with `digits` decimals (no `-0`), for quantities without a display unit.
pub(super) fn fmt(x: f64, digits: usize) -> String {
    pickarm_core::model::fixed(x, digits)
}

/// Saves `plot` as `figures/NAME.svg` (and its PNG) under `dir`, adds the files to
/// `files`, and returns the figure block with the SVG inlined.
pub(super) fn figure_block(
    plot: &impl Plot,
    dir: &Path,
    name: &str,
    caption: String,
    size: (u32, u32),
    files: &mut Vec<PathBuf>,
) -> Result<Block> {
    let written = save_figure(plot, &dir.join("figures"), name, size)?;
    let svg = std::fs::read_to_string(&written[0]).map_err(|e| PostError::io(&written[0], e))?;
    files.extend(written);
    Ok(Block::Figure {
        caption,
        svg,
        file: format!("figures/{name}.svg"),
    })
}
