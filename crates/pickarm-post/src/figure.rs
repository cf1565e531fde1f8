//! Figures rendered to SVG and PNG, and the PNG encoder.
#[cfg(feature = "plots")]
use std::path::{Path, PathBuf};

#[cfg(feature = "plots")]
use plotters::coord::Shift;
#[cfg(feature = "plots")]
use plotters::prelude::*;

use crate::error::{PostError, Result};
#[cfg(feature = "plots")]
use crate::{fonts, write_atomic};

/// Something that draws itself onto any plotters backend.
#[cfg(feature = "plots")]
pub trait Plot {
    /// Draws onto `area` (already filled white).
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Maps a plotters error into a [`PostError`].
#[cfg(feature = "plots")]
pub fn plot_err<E: std::fmt::Debug>(e: E) -> PostError {
    PostError::Drawing(format!("{e:?}"))
}

/// Renders `plot` as `DIR/NAME.svg` and `DIR/NAME.png` (size in pixels), written
/// atomically; returns the paths written.
#[cfg(feature = "plots")]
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
        let mut w = enc
            .write_header()
            .map_err(|e| PostError::Other(format!("PNG encoding failed: {e}")))?;
        w.write_image_data(rgb)
            .map_err(|e| PostError::Other(format!("PNG encoding failed: {e}")))?;
    }
    Ok(out)
}
