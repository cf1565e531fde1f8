//! Figures rendered to SVG and PNG, the PNG encoder, and the drawing helpers every
//! figure shares: line styles that never repeat within a figure, tick labels without
//! spurious decimals, legends and colour bars drawn outside the data, equal aspect.
//!
//! The PNG is the SVG rasterised (resvg, anti-aliased) at twice its size, with the same
//! embedded DejaVu Sans, so the two files show the same figure.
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

    /// Drawing units per figure pixel this plot is drawn with (1: the plot's sizes are
    /// pixels). A plot that writes every size through [`px`], [`upx`] and [`font`]
    /// returns [`SVG_UNITS_PER_PIXEL`] and gets smooth curves (plotters rounds every
    /// coordinate to a whole drawing unit).
    fn units_per_pixel(&self) -> u32 {
        1
    }
}

/// Maps a plotters error into a [`PostError`].
#[cfg(feature = "plots")]
pub fn plot_err<E: std::fmt::Debug>(e: E) -> PostError {
    PostError::Drawing(format!("{e:?}"))
}

/// Pixel density of the PNG next to each SVG: twice the SVG's size.
#[cfg(feature = "plots")]
pub const PNG_SCALE: f32 = 2.0;

/// Drawing units per figure pixel inside the SVG of a plot that opts in
/// ([`Plot::units_per_pixel`]): plotters places everything on whole drawing units, so
/// such figures are drawn on a grid 4 times finer than their pixels (the SVG's
/// `viewBox`) and curves stay smooth at the PNG's 2x.
#[cfg(feature = "plots")]
pub const SVG_UNITS_PER_PIXEL: u32 = 4;

#[cfg(feature = "plots")]
thread_local! {
    static SCALE: std::cell::Cell<f64> = const { std::cell::Cell::new(1.0) };
}

/// Drawing units per figure pixel of the figure being drawn (1 outside [`render_svg`]).
#[cfg(feature = "plots")]
pub fn scale() -> f64 {
    SCALE.with(|s| s.get())
}

/// `v` figure pixels in drawing units.
#[cfg(feature = "plots")]
pub fn px(v: f64) -> i32 {
    (v * scale()).round() as i32
}

/// `v` figure pixels in drawing units, unsigned.
#[cfg(feature = "plots")]
pub fn upx(v: f64) -> u32 {
    (v * scale()).round().max(0.0) as u32
}

/// The figures' sans-serif font at `size` figure pixels.
#[cfg(feature = "plots")]
pub fn font(size: f64) -> FontDesc<'static> {
    FontDesc::new(FontFamily::SansSerif, size * scale(), FontStyle::Normal)
}

/// The SVG document of `plot`, `size` pixels (drawn on a grid of
/// [`Plot::units_per_pixel`] units per pixel: the `viewBox`).
#[cfg(feature = "plots")]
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
#[cfg(feature = "plots")]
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
#[cfg(feature = "plots")]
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

// ---------------------------------------------------------------------------------------
// Shared drawing helpers.

/// Line colours (Okabe-Ito, colour-blind safe; yellow darkened to read on white).
#[cfg(feature = "plots")]
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
    RGBColor(160, 140, 0),   // dark yellow
];

/// Dash patterns (on, off, on, off, ... in pixels; empty = solid), one per curve of a
/// figure: solid, long dash, short dash, dotted, dash-dot, dash-dot-dot, long-short,
/// dot-dot-long.
#[cfg(feature = "plots")]
pub const DASHES: [&[f64]; 8] = [
    &[],
    &[14.0, 6.0],
    &[5.0, 4.0],
    &[1.5, 3.5],
    &[12.0, 4.0, 2.0, 4.0],
    &[12.0, 4.0, 2.0, 4.0, 2.0, 4.0],
    &[16.0, 4.0, 6.0, 4.0],
    &[2.0, 3.0, 2.0, 3.0, 9.0, 5.0],
];

/// The names of [`DASHES`], for captions.
#[cfg(feature = "plots")]
pub const DASH_NAMES: [&str; 8] = [
    "solid",
    "long dash",
    "short dash",
    "dotted",
    "dash-dot",
    "dash-dot-dot",
    "long-short dash",
    "dot-dot-dash",
];

/// The line style of the k-th curve of a figure: colour and dash both differ for the
/// first eight curves (the next eight are drawn thicker).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg(feature = "plots")]
pub struct LineStyle {
    /// Colour.
    pub color: RGBColor,
    /// Dash pattern.
    pub dash: &'static [f64],
    /// Stroke width (pixels).
    pub width: u32,
}

#[cfg(feature = "plots")]
impl LineStyle {
    /// The style of curve `k` of a figure.
    pub fn nth(k: usize) -> Self {
        Self {
            color: PALETTE[k % PALETTE.len()],
            dash: DASHES[k % DASHES.len()],
            width: 2 + (k / DASHES.len()) as u32,
        }
    }
}

/// Splits a polyline given in pixels into the "on" pieces of a dash pattern, as
/// parameters `(segment index, fraction)` at both ends of each piece.
#[cfg(feature = "plots")]
fn dash_pieces(px: &[(f64, f64)], dash: &[f64]) -> Vec<Vec<(usize, f64)>> {
    if px.len() < 2 {
        return Vec::new();
    }
    if dash.is_empty() {
        return vec![(0..px.len()).map(|i| (i, 0.0)).collect()];
    }
    let period: f64 = dash.iter().sum();
    let mut pieces = Vec::new();
    let mut current: Vec<(usize, f64)> = vec![(0, 0.0)];
    let (mut k, mut left) = (0usize, dash[0]); // pattern index, length left in it
    for i in 0..px.len() - 1 {
        let (a, b) = (px[i], px[i + 1]);
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        if !(len.is_finite() && period > 0.0) {
            continue;
        }
        let mut at = 0.0;
        while len - at > left {
            at += left;
            let f = at / len;
            if k % 2 == 0 {
                current.push((i, f));
                pieces.push(std::mem::take(&mut current));
            } else {
                current = vec![(i, f)];
            }
            k = (k + 1) % dash.len();
            left = dash[k];
        }
        left -= len - at;
        if k % 2 == 0 {
            current.push((i + 1, 0.0));
        }
    }
    if k % 2 == 0 && current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

/// The dash pattern of `style` in drawing units.
#[cfg(feature = "plots")]
fn scaled_dash(dash: &[f64]) -> Vec<f64> {
    dash.iter().map(|d| d * scale()).collect()
}

/// Draws `points` (data coordinates) with `style` on a 2-D chart. The dashes are laid
/// out in pixels, so the pattern looks the same at any data scale.
#[cfg(feature = "plots")]
pub fn draw_styled_line<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    points: &[(f64, f64)],
    style: LineStyle,
) -> Result<()> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let px: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| {
            let (x, y) = chart.backend_coord(p);
            (x as f64, y as f64)
        })
        .collect();
    let at = |(i, f): (usize, f64)| {
        if i + 1 >= pts.len() {
            pts[pts.len() - 1]
        } else {
            let (a, b) = (pts[i], pts[i + 1]);
            (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
        }
    };
    let stroke = style.color.stroke_width(upx(style.width as f64));
    for piece in dash_pieces(&px, &scaled_dash(style.dash)) {
        let line: Vec<(f64, f64)> = piece.into_iter().map(at).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(line, stroke)))
            .map_err(plot_err)?;
    }
    Ok(())
}

/// How a legend entry is drawn.
#[derive(Debug, Clone, PartialEq)]
#[cfg(feature = "plots")]
pub enum LegendKey {
    /// A line sample.
    Line(LineStyle),
    /// A filled box (colour, opacity).
    Fill(RGBColor, f64),
    /// An outlined box (colour, width in pixels, dash pattern).
    Outline(RGBColor, u32, &'static [f64]),
    /// A filled dot.
    Dot(RGBColor),
    /// A cross.
    Cross(RGBColor),
    /// A ring.
    Ring(RGBColor),
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
#[cfg(feature = "plots")]
pub struct LegendEntry {
    /// How it is drawn.
    pub key: LegendKey,
    /// Label.
    pub label: String,
}

/// Draws a polyline in drawing units with a dash pattern in pixels.
#[cfg(feature = "plots")]
fn dashed_path<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[(i32, i32)],
    dash: &[f64],
    style: ShapeStyle,
) -> Result<()> {
    let px: Vec<(f64, f64)> = pts.iter().map(|p| (p.0 as f64, p.1 as f64)).collect();
    let last = px.len().saturating_sub(1);
    for piece in dash_pieces(&px, &scaled_dash(dash)) {
        let line: Vec<(i32, i32)> = piece
            .into_iter()
            .map(|(i, f)| {
                let (a, b) = (px[i.min(last)], px[(i + 1).min(last)]);
                (
                    (a.0 + f * (b.0 - a.0)).round() as i32,
                    (a.1 + f * (b.1 - a.1)).round() as i32,
                )
            })
            .collect();
        area.draw(&PathElement::new(line, style))
            .map_err(plot_err)?;
    }
    Ok(())
}

#[cfg(feature = "plots")]
fn draw_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    key: &LegendKey,
    (x, y): (i32, i32),
    w: i32,
) -> Result<()> {
    let h = px(6.0);
    match key {
        LegendKey::Line(style) => {
            dashed_path(
                area,
                &[(x, y), (x + w, y)],
                style.dash,
                style.color.stroke_width(upx(style.width as f64)),
            )?;
        }
        LegendKey::Fill(c, alpha) => {
            area.draw(&Rectangle::new(
                [(x, y - h), (x + w, y + h)],
                c.mix(*alpha).filled(),
            ))
            .map_err(plot_err)?;
            area.draw(&Rectangle::new(
                [(x, y - h), (x + w, y + h)],
                c.stroke_width(upx(1.0)),
            ))
            .map_err(plot_err)?;
        }
        LegendKey::Outline(c, width, dash) => {
            let pts = [
                (x, y - h),
                (x + w, y - h),
                (x + w, y + h),
                (x, y + h),
                (x, y - h),
            ];
            dashed_path(area, &pts, dash, c.stroke_width(upx(*width as f64)))?;
        }
        LegendKey::Dot(c) => {
            area.draw(&Circle::new((x + w / 2, y), px(4.0), c.filled()))
                .map_err(plot_err)?;
        }
        LegendKey::Cross(c) => {
            area.draw(&Cross::new(
                (x + w / 2, y),
                px(6.0),
                c.stroke_width(upx(3.0)),
            ))
            .map_err(plot_err)?;
        }
        LegendKey::Ring(c) => {
            area.draw(&Circle::new(
                (x + w / 2, y),
                px(6.0),
                c.stroke_width(upx(2.0)),
            ))
            .map_err(plot_err)?;
        }
    }
    Ok(())
}

/// Height of one legend row (pixels).
#[cfg(feature = "plots")]
const LEGEND_ROW: f64 = 22.0;

/// Draws a legend into its own area (outside the data): entries in rows of `columns`
/// (one per line from the top with `columns == 1`).
#[cfg(feature = "plots")]
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    columns: usize,
) -> Result<()> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (w, _) = area.dim_in_pixel();
    let columns = columns.max(1);
    let col_w = w as i32 / columns as i32;
    let style = TextStyle::from(font(14.0)).pos(Pos::new(HPos::Left, VPos::Center));
    for (k, e) in entries.iter().enumerate() {
        let (row, col) = (k / columns, k % columns);
        let (x, y) = (
            col as i32 * col_w + px(6.0),
            px(row as f64 * LEGEND_ROW + 14.0),
        );
        draw_key(area, &e.key, (x, y), px(28.0))?;
        area.draw(&Text::new(
            e.label.clone(),
            (x + px(36.0), y),
            style.clone(),
        ))
        .map_err(plot_err)?;
    }
    Ok(())
}

/// The height in drawing units of a legend of `n` entries in `columns` columns.
#[cfg(feature = "plots")]
pub fn legend_height(n: usize, columns: usize) -> u32 {
    upx(n.div_ceil(columns.max(1)) as f64 * LEGEND_ROW + 8.0)
}

/// The fewest decimals that write every tick plotters draws for `lo..hi` with `hint`
/// labels exactly.
#[cfg(feature = "plots")]
pub fn tick_decimals(lo: f64, hi: f64, hint: usize) -> usize {
    use plotters::coord::ranged1d::Ranged;
    let range = plotters::coord::types::RangedCoordf64::from(lo..hi);
    let ticks: Vec<f64> = range.key_points(hint.max(2));
    if ticks.len() < 2 {
        return 0;
    }
    let step = (ticks[1] - ticks[0]).abs().max(1e-300);
    (0..=10)
        .find(|&d| {
            let p = 10f64.powi(d as i32);
            ticks
                .iter()
                .all(|t| ((t * p).round() / p - t).abs() <= 1e-6 * step)
        })
        .unwrap_or(10)
}

/// A tick label: `decimals` decimals, a true minus sign, never `-0`.
#[cfg(feature = "plots")]
pub fn tick_label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if zero {
        s.trim_start_matches('-').to_string()
    } else if let Some(rest) = s.strip_prefix('-') {
        format!("\u{2212}{rest}")
    } else {
        s
    }
}

/// A power of ten that brings values up to `max` (in magnitude) to readable tick labels
/// (1 to 1000), and its label (`10⁸`); `(1, "")` when they already are.
#[cfg(feature = "plots")]
pub fn tick_exponent(max: f64) -> (f64, String) {
    let m = max.abs();
    if !(m.is_finite() && m > 0.0) || (0.01..10_000.0).contains(&m) {
        return (1.0, String::new());
    }
    let e = m.log10().floor() as i32;
    let sup = |c: char| match c {
        '-' => '\u{207b}',
        '0' => '\u{2070}',
        '1' => '\u{00b9}',
        '2' => '\u{00b2}',
        '3' => '\u{00b3}',
        d => char::from_u32(0x2070 + d.to_digit(10).unwrap_or(0)).unwrap_or(d),
    };
    (
        10f64.powi(e),
        format!("10{}", e.to_string().chars().map(sup).collect::<String>()),
    )
}

/// Widens one of two data ranges so that a unit spans as many pixels across as up on a
/// plotting area of `pixels` (width, height): equal aspect, centred.
#[cfg(feature = "plots")]
pub fn equal_aspect(x: (f64, f64), y: (f64, f64), pixels: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    equal_aspect_anchored(x, y, pixels, false)
}

/// [`equal_aspect`]; a widened range keeps its lower end when `anchor_low`, else it
/// stays centred.
#[cfg(feature = "plots")]
pub fn equal_aspect_anchored(
    x: (f64, f64),
    y: (f64, f64),
    pixels: (u32, u32),
    anchor_low: bool,
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (pixels.0.max(1) as f64, pixels.1.max(1) as f64);
    let (dx, dy) = ((x.1 - x.0).max(1e-12), (y.1 - y.0).max(1e-12));
    let widen = |r: (f64, f64), want: f64| {
        if anchor_low {
            (r.0, r.0 + want)
        } else {
            let c = 0.5 * (r.0 + r.1);
            (c - want / 2.0, c + want / 2.0)
        }
    };
    if dx / w > dy / h {
        (x, widen(y, dx / w * h))
    } else {
        (widen(x, dy / h * w), y)
    }
}

/// Draws a vertical colour bar for `lo..hi` into `area`: the ramp, a frame, ticks and
/// labels on its right, and the quantity with its unit, turned, beside them. `label`
/// may hold `{scale}` where a power of ten for the ticks goes (`[{scale} mm³]`).
#[cfg(feature = "plots")]
pub fn draw_colorbar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lo, hi): (f64, f64),
    ramp: &dyn Fn(f64) -> RGBColor,
    label: &str,
    top_bottom: (u32, u32),
) -> Result<()> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (_, h) = area.dim_in_pixel();
    let (top, bottom) = (top_bottom.0 as i32, h as i32 - top_bottom.1 as i32);
    let (x0, x1) = (px(8.0), px(26.0));
    let n = 128;
    let span = (bottom - top).max(1);
    for k in 0..n {
        let y0 = bottom - span * k / n;
        let y1 = bottom - span * (k + 1) / n;
        area.draw(&Rectangle::new(
            [(x0, y1), (x1, y0)],
            ramp((k as f64 + 0.5) / n as f64).filled(),
        ))
        .map_err(plot_err)?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        BLACK.stroke_width(upx(1.0)),
    ))
    .map_err(plot_err)?;
    let (lo, hi) = if hi > lo { (lo, hi) } else { (lo, lo + 1.0) };
    let (p, p_label) = tick_exponent(lo.abs().max(hi.abs()));
    let (slo, shi) = (lo / p, hi / p);
    let decimals = tick_decimals(slo, shi, 6);
    use plotters::coord::ranged1d::Ranged;
    let ticks: Vec<f64> = plotters::coord::types::RangedCoordf64::from(slo..shi).key_points(6);
    let style = TextStyle::from(font(13.0)).pos(Pos::new(HPos::Left, VPos::Center));
    let mut widest = 0;
    for t in ticks {
        let y = bottom - ((t - slo) / (shi - slo) * span as f64).round() as i32;
        area.draw(&PathElement::new(
            vec![(x1, y), (x1 + px(5.0), y)],
            BLACK.stroke_width(upx(1.0)),
        ))
        .map_err(plot_err)?;
        let text = tick_label(t, decimals);
        widest = widest.max(
            area.estimate_text_size(&text, &style)
                .map_or(0, |s| s.0 as i32),
        );
        area.draw(&Text::new(text, (x1 + px(8.0), y), style.clone()))
            .map_err(plot_err)?;
    }
    let label = if p_label.is_empty() {
        label.replace("{scale} ", "").replace("{scale}", "")
    } else {
        label.replace("{scale}", &p_label)
    };
    let desc = TextStyle::from(font(14.0).transform(FontTransform::Rotate270))
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        label,
        (x1 + px(8.0) + widest + px(16.0), (top + bottom) / 2),
        desc,
    ))
    .map_err(plot_err)?;
    Ok(())
}

#[cfg(all(test, feature = "plots"))]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_have_no_spurious_decimals() {
        assert_eq!(tick_decimals(0.0, 10000.0, 10), 0);
        assert_eq!(tick_decimals(0.0, 5.0, 10), 0);
        assert_eq!(tick_decimals(0.0, 4.0, 10), 1);
        assert_eq!(tick_decimals(0.0, 1.0, 5), 1);
        assert_eq!(tick_decimals(-0.02, 0.02, 5), 2);
        assert_eq!(tick_label(10000.0, 0), "10000");
        assert_eq!(tick_label(-0.0, 1), "0.0");
        assert_eq!(tick_label(-2.5, 1), "\u{2212}2.5");
    }

    #[test]
    fn equal_aspect_gives_one_scale_across_and_up() {
        let ((x0, x1), (y0, y1)) = equal_aspect((0.0, 1000.0), (0.0, 1000.0), (800, 400));
        assert!(((x1 - x0) / 800.0 - (y1 - y0) / 400.0).abs() < 1e-12);
        assert_eq!((y0, y1), (0.0, 1000.0));
        let ((x0, x1), (y0, y1)) =
            equal_aspect_anchored((0.0, 1000.0), (200.0, 300.0), (500, 500), true);
        assert!(((x1 - x0) - (y1 - y0)).abs() < 1e-9 && (x0, x1) == (0.0, 1000.0) && y0 == 200.0);
        assert_eq!(tick_exponent(1.2e8), (1e8, "10⁸".to_string()));
        assert_eq!(tick_exponent(5.0e-3).1, "10⁻³");
        assert_eq!(tick_exponent(900.0).0, 1.0);
    }

    #[test]
    fn dashes_split_a_line_into_the_pattern() {
        let px = [(0.0, 0.0), (100.0, 0.0)];
        let pieces = dash_pieces(&px, &[14.0, 6.0]);
        assert_eq!(pieces.len(), 5);
        assert!((pieces[0][1].1 - 0.14).abs() < 1e-12 && (pieces[1][0].1 - 0.20).abs() < 1e-12);
        assert_eq!(dash_pieces(&px, &[]).len(), 1);
        // Eight figures' worth of curves: colour and pattern both distinct.
        for a in 0..8 {
            for b in 0..a {
                let (sa, sb) = (LineStyle::nth(a), LineStyle::nth(b));
                assert!(sa.color != sb.color && sa.dash != sb.dash);
            }
        }
    }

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
