//! The picking figures' colours, outcome classes and title row.
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::figure::render::plot_err;

pub(super) const TITLE_FONT: u32 = 19;
pub(super) const PICKED: RGBColor = RGBColor(0, 150, 70);
pub(super) const STEM: RGBColor = RGBColor(120, 85, 40);
pub(super) const PATH: RGBColor = RGBColor(40, 90, 200);

/// Outcome classes of a fruit, with the colour drawn for each: a picked fruit is a
/// filled disc in its crop's colour (the scenario's, which replaces the one here), a
/// fruit not picked a cross in the colour of its reason (the language of every figure,
/// the time lapse and the 3-D view: disc = picked or reached, cross = not).
pub(super) const OUTCOMES: [(&str, RGBColor); 9] = [
    ("picked", PICKED),
    ("out of reach", RGBColor(66, 66, 66)),
    ("too close", RGBColor(66, 66, 66)),
    ("no IK solution found", RGBColor(120, 144, 156)),
    ("approach impossible", RGBColor(230, 130, 0)),
    ("straight approach impossible", RGBColor(150, 90, 40)),
    ("outside the joint limits", RGBColor(140, 60, 170)),
    ("collision", RGBColor(210, 30, 40)),
    ("not covered by any platform stop", RGBColor(60, 160, 220)),
];

pub(super) fn outcome_index(reason: Option<&str>) -> usize {
    match reason {
        None => 0,
        Some(r) => OUTCOMES
            .iter()
            .position(|(name, _)| r.starts_with(name))
            .unwrap_or(1),
    }
}

/// The title row of a figure; returns the area below it.
pub(crate) fn titled<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    note: &str,
) -> Result<DrawingArea<DB, Shift>> {
    let (w, _) = area.dim_in_pixel();
    let (top, rest) = area.split_vertically(54);
    let center = Pos::new(HPos::Center, VPos::Center);
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, 17),
        TextStyle::from(("sans-serif", TITLE_FONT).into_font()).pos(center),
    ))
    .map_err(plot_err)?;
    top.draw(&Text::new(
        note.to_string(),
        (w as i32 / 2, 40),
        TextStyle::from(("sans-serif", 13).into_font()).pos(center),
    ))
    .map_err(plot_err)?;
    Ok(rest)
}
