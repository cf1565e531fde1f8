//! Figures of a picking run: the cycle-time histogram, the time breakdown, and top and
//! side maps of the fruit coloured by outcome with the gripper's path and the platform
//! stops.
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figure::{
    LegendEntry, LegendKey, LineStyle, draw_legend, equal_aspect, legend_height, tick_decimals,
    tick_label,
};
use crate::{Plot, Result, padded_range, plot_err, save_figure};
use pickarm_core::pick::{PickPlan, PickReport, PickTask, SegmentKind};

const TITLE_FONT: u32 = 19;
const PICKED: RGBColor = RGBColor(0, 150, 70);
const STEM: RGBColor = RGBColor(120, 85, 40);
const PATH: RGBColor = RGBColor(40, 90, 200);

/// Outcome classes of a fruit, with the colour drawn for each: a picked fruit is a
/// filled disc in its crop's colour (the scenario's, which replaces the one here), a
/// fruit not picked a cross in the colour of its reason (the language of every figure,
/// the time lapse and the 3-D view: disc = picked or reached, cross = not).
const OUTCOMES: [(&str, RGBColor); 9] = [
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

fn outcome_index(reason: Option<&str>) -> usize {
    match reason {
        None => 0,
        Some(r) => OUTCOMES
            .iter()
            .position(|(name, _)| r.starts_with(name))
            .unwrap_or(1),
    }
}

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

/// The title row of a figure; returns the area below it.
fn titled<DB: DrawingBackend>(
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

/// Histogram of the picked fruit's cycle times with the mean marked.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleHistogram {
    title: String,
    times: Vec<f64>,
    mean: Option<f64>,
}

impl CycleHistogram {
    /// From a report.
    pub fn new(r: &PickReport) -> Self {
        Self {
            title: format!("Cycle time per fruit, {}", r.scenario),
            times: r.picks.iter().filter_map(|p| p.cycle_time).collect(),
            mean: r.mean_cycle_time,
        }
    }
}

impl Plot for CycleHistogram {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let note = match self.mean {
            Some(m) => format!(
                "{} fruit picked; run time per fruit {:.2} s (dashed)",
                self.times.len(),
                m
            ),
            None => "no fruit picked".into(),
        };
        let body = titled(area, &self.title, &note)?;
        let (lo, hi) = padded_range(self.times.iter().copied().chain(self.mean));
        let lo = lo.max(0.0);
        let bins = ((self.times.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
        let width = (hi - lo) / bins as f64;
        let mut counts = vec![0usize; bins];
        for t in &self.times {
            let k = (((t - lo) / width) as usize).min(bins - 1);
            counts[k] += 1;
        }
        let top = (*counts.iter().max().unwrap_or(&1)).max(1) as f64 * 1.12;
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi, 0.0..top)
            .map_err(plot_err)?;
        let xd = tick_decimals(lo, hi, 10);
        let xf = move |v: &f64| tick_label(*v, xd);
        let yf = |v: &f64| tick_label(*v, 0);
        chart
            .configure_mesh()
            .x_labels(10)
            .y_labels(6)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc("cycle time [s]")
            .y_desc("number of fruit")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .light_line_style(WHITE)
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(counts.iter().enumerate().map(|(k, &c)| {
                let x0 = lo + k as f64 * width;
                Rectangle::new(
                    [(x0, 0.0), (x0 + width, c as f64)],
                    PICKED.mix(0.75).filled(),
                )
            }))
            .map_err(plot_err)?;
        if let Some(m) = self.mean {
            crate::figure::draw_styled_line(
                &mut chart,
                &[(m, 0.0), (m, top)],
                LineStyle {
                    color: BLACK,
                    dash: &[6.0, 4.0],
                    width: 2,
                },
            )?;
        }
        Ok(())
    }
}

/// Seconds per segment kind over the run, as horizontal bars with their share.
#[derive(Debug, Clone, PartialEq)]
pub struct Breakdown {
    title: String,
    note: String,
    rows: Vec<(SegmentKind, f64)>,
    total: f64,
}

impl Breakdown {
    /// From a report.
    pub fn new(r: &PickReport) -> Self {
        let mut rows: Vec<(SegmentKind, f64)> = r.breakdown.iter().map(|(k, v)| (*k, *v)).collect();
        rows.sort_by(|a, b| b.1.total_cmp(&a.1));
        Self {
            title: format!("Where the time goes, {}", r.scenario),
            note: format!(
                "{} of {} fruit in {:.1} s ({:.0} fruit per hour)",
                r.picked, r.fruits, r.total_time, r.fruit_per_hour
            ),
            rows,
            total: r.total_time,
        }
    }
}

impl Plot for Breakdown {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = titled(area, &self.title, &self.note)?;
        let n = self.rows.len().max(1);
        let top = self.rows.iter().map(|r| r.1).fold(0.0, f64::max).max(1e-9) * 1.25;
        let names: Vec<&str> = self.rows.iter().map(|r| r.0.name()).collect();
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..top, 0.0..n as f64)
            .map_err(plot_err)?;
        let xd = tick_decimals(0.0, top, 8);
        let xf = move |v: &f64| tick_label(*v, xd);
        let yf = |v: &f64| {
            let k = v.floor() as usize;
            if (v - v.floor() - 0.5).abs() < 1e-9 && k < names.len() {
                names[n - 1 - k].to_string()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .x_labels(8)
            .y_labels(2 * n + 1)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc("time over the run [s]")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .disable_y_mesh()
            .light_line_style(WHITE)
            .draw()
            .map_err(plot_err)?;
        for (k, (kind, secs)) in self.rows.iter().enumerate() {
            let y = (n - 1 - k) as f64;
            let color = crate::figure::PALETTE[*kind as usize % crate::figure::PALETTE.len()];
            chart
                .draw_series([Rectangle::new(
                    [(0.0, y + 0.15), (*secs, y + 0.85)],
                    color.mix(0.8).filled(),
                )])
                .map_err(plot_err)?;
            let share = if self.total > 0.0 {
                100.0 * secs / self.total
            } else {
                0.0
            };
            chart
                .draw_series([Text::new(
                    format!("{secs:.1} s ({share:.1} %)"),
                    (*secs + top * 0.01, y + 0.5),
                    TextStyle::from(("sans-serif", 13).into_font())
                        .pos(Pos::new(HPos::Left, VPos::Center)),
                )])
                .map_err(plot_err)?;
        }
        Ok(())
    }
}

/// Which map.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// x right, y up (seen from above).
    Top,
    /// x right, z up (seen from the aisle, -y).
    Side,
}

/// The scene of a run drawn as maps.
#[derive(Debug, Clone, PartialEq)]
pub struct PickMap {
    name: String,
    /// Fruit centre (world, m) and outcome class.
    fruit: Vec<([f64; 3], usize)>,
    /// Stems: foot (world), height, radius.
    stems: Vec<([f64; 3], f64, f64)>,
    /// Robot base position at each stop (world).
    stops: Vec<[f64; 3]>,
    /// Gripper path (world).
    path: Vec<[f64; 3]>,
    floor: Option<f64>,
    picked: usize,
    /// The scenario's length unit: symbol (coordinates above are in it).
    unit: &'static str,
    /// The crop's colour: picked fruit.
    fruit_color: RGBColor,
}

impl PickMap {
    /// The fruit, stems, stops and path of a run.
    pub fn new(task: &PickTask, plan: &PickPlan) -> Self {
        let s = &task.scenario;
        let r = &plan.report;
        let [cr, cg, cb] = s.fruit_color;
        let fruit_color = RGBColor(cr, cg, cb);
        let fruit: Vec<([f64; 3], usize)> = r
            .picks
            .iter()
            .map(|p| (p.position, outcome_index(p.reason.as_deref())))
            .collect();
        let w = s.world_from_robot;
        let stems: Vec<([f64; 3], f64, f64)> = s
            .stems
            .iter()
            .map(|st| {
                let b = w.transform_point(&st.base);
                ([b.x, b.y, b.z], st.height, st.radius)
            })
            .collect();
        let base = w.transform_point(&task.model.world_from_base().translation);
        let stops: Vec<[f64; 3]> = plan.stops.iter().map(|st| [st.x, base.y, base.z]).collect();
        let steps = 2000usize;
        let path: Vec<[f64; 3]> = (0..=steps)
            .map(|k| {
                let g = plan
                    .state_at(task, r.total_time * k as f64 / steps as f64)
                    .gripper;
                [g.x, g.y, g.z]
            })
            .collect();
        let floor = s.floor.map(|f| f + w.translation.z);
        // Drawn in the scenario's length unit.
        let k = s.length_unit.from_si();
        let scaled = |p: [f64; 3]| [p[0] * k, p[1] * k, p[2] * k];
        Self {
            name: s.name.clone(),
            fruit: fruit.into_iter().map(|(p, c)| (scaled(p), c)).collect(),
            stems: stems
                .into_iter()
                .map(|(b, h, r): ([f64; 3], f64, f64)| (scaled(b), h * k, r * k))
                .collect(),
            stops: stops.into_iter().map(scaled).collect(),
            path: if r.total_time > 0.0 {
                path.into_iter().map(scaled).collect()
            } else {
                Vec::new()
            },
            floor: floor.map(|f| f * k),
            picked: r.picked,
            unit: s.length_unit.symbol(),
            fruit_color,
        }
    }

    /// The map of one view.
    pub fn view(&self, view: View) -> MapView<'_> {
        MapView { map: self, view }
    }
}

/// One view of a [`PickMap`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapView<'a> {
    map: &'a PickMap,
    view: View,
}

impl Plot for MapView<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let m = self.map;
        let (v, label) = match self.view {
            View::Top => (1usize, format!("y [{}]", m.unit)),
            View::Side => (2usize, format!("z [{}]", m.unit)),
        };
        let what = match self.view {
            View::Top => "top view",
            View::Side => "side view from the aisle",
        };
        let note = format!(
            "{} of {} fruit picked; line: path of the gripper centre; squares: robot base at each platform stop",
            m.picked,
            m.fruit.len()
        );
        let body = titled(area, &format!("Picking task {}, {what}", m.name), &note)?;
        let present: Vec<usize> = (0..OUTCOMES.len())
            .filter(|k| m.fruit.iter().any(|f| f.1 == *k))
            .collect();
        let mut entries: Vec<LegendEntry> = present
            .iter()
            .map(|&k| LegendEntry {
                key: if k == 0 {
                    LegendKey::Dot(m.fruit_color)
                } else {
                    LegendKey::Cross(OUTCOMES[k].1)
                },
                label: OUTCOMES[k].0.to_string(),
            })
            .collect();
        if !m.stems.is_empty() {
            entries.push(LegendEntry {
                key: match self.view {
                    View::Top => LegendKey::Dot(STEM),
                    View::Side => LegendKey::Fill(STEM, 1.0),
                },
                label: "plant stem".into(),
            });
        }
        if let (Some(f), View::Side) = (m.floor, self.view) {
            entries.push(LegendEntry {
                key: LegendKey::Line(crate::figure::LineStyle {
                    color: BLACK,
                    dash: &[],
                    width: 1,
                }),
                label: format!(
                    "floor (z = {} {})",
                    pickarm_core::model::fixed_trimmed(f, 4),
                    m.unit
                ),
            });
        }
        let (w, h) = body.dim_in_pixel();
        let lh = legend_height(entries.len(), 3);
        let (plot, legend) = body.split_vertically(h.saturating_sub(lh));
        let mut xs: Vec<f64> = m
            .fruit
            .iter()
            .map(|f| f.0[0])
            .chain(m.stops.iter().map(|s| s[0]))
            .collect();
        let mut ys: Vec<f64> = m
            .fruit
            .iter()
            .map(|f| f.0[v])
            .chain(m.stops.iter().map(|s| s[v]))
            .collect();
        for (b, height, _) in &m.stems {
            xs.push(b[0]);
            ys.push(if v == 2 { b[2] + height } else { b[1] });
        }
        if v == 2 {
            ys.extend(m.floor);
        }
        xs.extend(m.path.iter().map(|p| p[0]));
        ys.extend(m.path.iter().map(|p| p[v]));
        let (px, py) = (padded_range(xs.into_iter()), padded_range(ys.into_iter()));
        // The plotting area inside the margins (12 px) and label areas (70 px left,
        // 44 px below): equal aspect on it exactly.
        let (ew, eh) = (
            w.saturating_sub(2 * 12 + 70),
            h.saturating_sub(lh + 2 * 12 + 44),
        );
        let (px, py) = equal_aspect(px, py, (ew, eh));
        let mut chart = ChartBuilder::on(&plot)
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(px.0..px.1, py.0..py.1)
            .map_err(plot_err)?;
        let (xd, yd) = (tick_decimals(px.0, px.1, 10), tick_decimals(py.0, py.1, 8));
        let xf = move |x: &f64| tick_label(*x, xd);
        let yf = move |y: &f64| tick_label(*y, yd);
        chart
            .configure_mesh()
            .x_labels(10)
            .y_labels(8)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc(format!("x [{}] (along the row)", m.unit))
            .y_desc(label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .light_line_style(RGBColor(240, 240, 240))
            .draw()
            .map_err(plot_err)?;
        if let (Some(f), View::Side) = (m.floor, self.view) {
            chart
                .draw_series(LineSeries::new(
                    [(px.0, f), (px.1, f)],
                    BLACK.stroke_width(1),
                ))
                .map_err(plot_err)?;
        }
        for (b, height, radius) in &m.stems {
            match self.view {
                View::Top => {
                    let r_px = ((radius / (px.1 - px.0)) * ew as f64).max(3.0) as i32;
                    chart
                        .draw_series([Circle::new((b[0], b[1]), r_px, STEM.filled())])
                        .map_err(plot_err)?;
                }
                View::Side => {
                    chart
                        .draw_series(LineSeries::new(
                            [(b[0], b[2]), (b[0], b[2] + height)],
                            STEM.stroke_width(3),
                        ))
                        .map_err(plot_err)?;
                }
            }
        }
        if m.path.len() > 1 {
            chart
                .draw_series(LineSeries::new(
                    m.path.iter().map(|p| (p[0], p[v])),
                    PATH.mix(0.55).stroke_width(1),
                ))
                .map_err(plot_err)?;
        }
        for (k, s) in m.stops.iter().enumerate() {
            chart
                .draw_series([EmptyElement::at((s[0], s[v]))
                    + Rectangle::new([(-6, -6), (6, 6)], PATH.filled())])
                .map_err(plot_err)?;
            // The label along the bottom edge, clear of the path.
            chart
                .draw_series([EmptyElement::at((s[0], py.0))
                    + Text::new(format!("stop {}", k + 1), (-20, -18), ("sans-serif", 13))])
                .map_err(plot_err)?;
        }
        for (p, k) in &m.fruit {
            let c = if *k == 0 {
                m.fruit_color
            } else {
                OUTCOMES[*k].1
            };
            let at = (p[0], p[v]);
            if *k == 0 {
                chart
                    .draw_series([Circle::new(at, 5, c.filled())])
                    .map_err(plot_err)?;
            } else {
                chart
                    .draw_series([Cross::new(at, 5, c.stroke_width(2))])
                    .map_err(plot_err)?;
            }
        }
        draw_legend(&legend, &entries, 3)
    }
}
