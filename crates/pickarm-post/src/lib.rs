//! # pickarm-post
//!
//! Post-processing of pickarm runs, as a library the CLI and the Python package share:
//! figures (SVG and PNG; feature `plots`), the GIF animation (feature `gif`), glTF 2.0
//! export, the results CSV (written and read back), the HTML/Markdown report and the
//! one-command study ([`study::run_study`]). Generic helpers: [`Plot`],
//! [`save_figure`], [`write_atomic`]. Errors are [`PostError`].
#![warn(missing_docs)]
#[cfg(feature = "gif")]
pub mod animation;
pub mod csv;
pub mod error;
pub mod files;
#[cfg(feature = "plots")]
pub mod fonts;
pub mod gltf;
#[cfg(feature = "plots")]
pub mod pick_plots;
pub mod pick_scene;
pub mod report;
pub mod scene;
#[cfg(feature = "plots")]
pub mod sim_plots;
pub mod text;
pub mod viewer;
#[cfg(feature = "plots")]
pub mod workspace_plots;

pub use error::{PostError, Result};
#[cfg(any(feature = "plots", feature = "gif"))]
pub use figure::encode_png;
#[cfg(feature = "plots")]
pub use figure::{Plot, plot_err, save_figure};
pub use files::write_atomic;

#[cfg(any(feature = "plots", feature = "gif"))]
mod figure;

/// The bounding range of values with a 5 % margin (a unit range when degenerate).
pub fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5f64.max(lo.abs() * 0.05)
    };
    (lo - pad, hi + pad)
}

#[cfg(all(feature = "plots", feature = "gif"))]
pub mod study;
mod study_blocks;
#[cfg(all(feature = "plots", feature = "gif"))]
mod study_ik;
#[cfg(all(feature = "plots", feature = "gif"))]
pub mod study_mass;
pub mod study_options;
#[cfg(all(feature = "plots", feature = "gif"))]
mod study_paper;
#[cfg(all(feature = "plots", feature = "gif"))]
pub mod study_picking;
#[cfg(all(feature = "plots", feature = "gif"))]
pub mod study_sections;
