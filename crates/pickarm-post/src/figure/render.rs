//! Figures rendered to SVG and PNG, and the drawing units a figure's sizes are written in.
//!
//! The PNG is the SVG rasterised (resvg, anti-aliased) at twice its size, with the same
//! embedded DejaVu Sans, so the two files show the same figure.
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::png_encoder::encode_png;
use crate::error::{PostError, Result};
use crate::files::write_atomic;
use crate::fonts;

/// Something that draws itself onto any plotters backend.
pub trait Plot {
    /// Draws onto `area` (already filled white).
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>;

    /// Drawing units per figure pixel this plot is drawn with (1: the plot's sizes are
    /// pixels). A plot that writes every size through [`px`], [`upx`] and [`font`]
    /// returns [`SVG_UNITS_PER_PIXEL`] and gets smooth curves (plotters rounds every
    /// coordinate to a whole drawing unit).
    fn units_per_pixel(&self) -> u32 {
        1
    }
}

/// Maps a plotters error into a [`PostError`].
pub fn plot_err<E: std::fmt::Debug>(e: E) -> PostError {
    PostError::Drawing(format!("{e:?}"))
}

/// Pixel density of the PNG next to each SVG: twice the SVG's size.
pub const PNG_SCALE: f32 = 2.0;

/// Drawing units per figure pixel inside the SVG of a plot that opts in
/// ([`Plot::units_per_pixel`]): plotters places everything on whole drawing units, so
/// such figures are drawn on a grid 4 times finer than their pixels (the SVG's
/// `viewBox`) and curves stay smooth at the PNG's 2x.
pub const SVG_UNITS_PER_PIXEL: u32 = 4;

thread_local! {
    static SCALE: std::cell::Cell<f64> = const { std::cell::Cell::new(1.0) };
}

/// Drawing units per figure pixel of the figure being drawn (1 outside [`render_svg`]).
pub fn scale() -> f64 {
    SCALE.with(|s| s.get())
}

/// `v` figure pixels in drawing units.
pub fn px(v: f64) -> i32 {
    (v * scale()).round() as i32
}

/// `v` figure pixels in drawing units, unsigned.
pub fn upx(v: f64) -> u32 {
    (v * scale()).round().max(0.0) as u32
}

/// The figures' sans-serif font at `size` figure pixels.
pub fn font(size: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::SansSerif, size * scale(), FontStyle::Normal)
}

/// The SVG document of `plot`, `size` pixels (drawn on a grid of
/// [`Plot::units_per_pixel`] units per pixel: the `viewBox`).
pub fn render_svg(plot: &impl Plot, size: (u32, u32)) -> Result<String> {
    fonts::register();
    let k = plot.units_per_pixel().clamp(1, 16);
    let units = (size.0 * k, size.1 * k);
    let mut svg = String::new();
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            SCALE.with(|s| s.set(1.0));
        }
    }
    let _reset = Reset;
    SCALE.with(|s| s.set(k as f64));
    {
        let area = SVGBackend::with_string(&mut svg, units).into_drawing_area();
        area.fill(&WHITE).map_err(plot_err)?;
        plot.draw(&area)?;
        area.present().map_err(plot_err)?;
    }
    let root = format!("<svg width=\"{}\" height=\"{}\"", units.0, units.1);
    if !svg.starts_with(&root) {
        return Err(PostError::Drawing("unexpected SVG header".into()));
    }
    // Cells of maps are adjacent rectangles: drawn anti-aliased, their shared edges
    // would show as hairlines; rectangles are axis-aligned, so crisp edges lose nothing.
    Ok(svg
        .replacen(
            &root,
            &format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1),
            1,
        )
        .replace("<rect ", "<rect shape-rendering=\"crispEdges\" "))
}

/// Rasterises an SVG document (anti-aliased, on white) at `scale` times its size, with
/// the embedded DejaVu Sans as the sans-serif font; returns the PNG and its size.
pub fn svg_to_png(svg: &str, scale: f32) -> Result<(Vec<u8>, (u32, u32))> {
    use resvg::{tiny_skia, usvg};
    let options = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: fonts::database(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options)
        .map_err(|e| PostError::Drawing(format!("SVG not readable: {e}")))?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).round().max(1.0) as u32,
        (size.height() * scale).round().max(1.0) as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| PostError::Options(format!("figure size {w} x {h} px")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    // Opaque (drawn over white): premultiplied RGBA is plain RGBA; drop alpha.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok((encode_png(&rgb, (w, h))?, (w, h)))
}

/// Renders `plot` as `DIR/NAME.svg` (`size` pixels) and `DIR/NAME.png` (the same figure
/// anti-aliased at [`PNG_SCALE`] times the size), written atomically; returns the paths.
pub fn save_figure(
    plot: &impl Plot,
    dir: &Path,
    name: &str,
    size: (u32, u32),
) -> Result<Vec<PathBuf>> {
    let svg = render_svg(plot, size)?;
    let (png, _) = svg_to_png(&svg, PNG_SCALE)?;
    let svg_path = dir.join(format!("{name}.svg"));
    let png_path = dir.join(format!("{name}.png"));
    write_atomic(&svg_path, svg.as_bytes())?;
    write_atomic(&png_path, &png)?;
    Ok(vec![svg_path, png_path])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_png_is_the_svg_at_twice_the_size_and_anti_aliased() {
        struct Diag;
        impl Plot for Diag {
            fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
                area.draw(&PathElement::new(
                    vec![(0, 0), (200, 100)],
                    BLACK.stroke_width(2),
                ))
                .map_err(plot_err)?;
                area.draw(&Text::new("mm/s² N·m °", (10, 80), ("sans-serif", 20)))
                    .map_err(plot_err)
            }
        }
        let svg = render_svg(&Diag, (200, 100)).unwrap();
        let (png, size) = svg_to_png(&svg, PNG_SCALE).unwrap();
        assert_eq!(size, (400, 200));
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        reader.next_frame(&mut buf).unwrap();
        // Grey levels other than black and white along the diagonal: anti-aliasing; and
        // the text was drawn (dark pixels in its box).
        let greys = buf.chunks(3).filter(|p| p[0] > 30 && p[0] < 225).count();
        assert!(greys > 200, "{greys} intermediate pixels");
        let dark_text = (150..190)
            .flat_map(|y| (20..300).map(move |x| (x, y)))
            .filter(|&(x, y)| buf[(y * 400 + x) * 3] < 100)
            .count();
        assert!(dark_text > 300, "{dark_text}");
    }
}
