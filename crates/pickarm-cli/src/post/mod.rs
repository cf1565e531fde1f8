//! Post-processing: figures (SVG and PNG) and file exports. Generic helpers
//! ([`Plot`], [`save_figure`], [`write_atomic`]) plus the workspace and
//! optimization figures.
pub mod animation;
pub mod csv;
pub mod files;
pub mod fonts;
pub mod gltf;
pub mod report;
pub mod scene;
pub mod sim_plots;
pub mod workspace_plots;

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;

pub use files::write_atomic;

/// Something that draws itself onto any plotters backend.
pub trait Plot {
    /// Draws onto `area` (already filled white).
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Maps a plotters error into anyhow.
pub fn plot_err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("drawing failed: {e:?}")
}

/// Renders `plot` as `DIR/NAME.svg` and `DIR/NAME.png` (size in pixels), written
/// atomically; returns the paths written.
pub fn save_figure(
    plot: &impl Plot,
    dir: &Path,
    name: &str,
    size: (u32, u32),
) -> Result<Vec<PathBuf>> {
    fonts::register();
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        area.fill(&WHITE).map_err(plot_err)?;
        plot.draw(&area)?;
        area.present().map_err(plot_err)?;
    }
    let mut rgb = vec![255u8; size.0 as usize * size.1 as usize * 3];
    {
        let area = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        area.fill(&WHITE).map_err(plot_err)?;
        plot.draw(&area)?;
        area.present().map_err(plot_err)?;
    }
    let svg_path = dir.join(format!("{name}.svg"));
    let png_path = dir.join(format!("{name}.png"));
    write_atomic(&svg_path, svg.as_bytes())?;
    write_atomic(&png_path, &encode_png(&rgb, size)?)?;
    Ok(vec![svg_path, png_path])
}

/// Encodes an RGB8 buffer as PNG.
pub fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header()?;
        w.write_image_data(rgb)?;
    }
    Ok(out)
}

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

pub mod study;
pub mod study_sections;
