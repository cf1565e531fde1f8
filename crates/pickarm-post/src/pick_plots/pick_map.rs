//! Top and side maps of a picking run.
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::style::{OUTCOMES, PATH, STEM, outcome_index, titled};
use crate::data_range::padded_range;
use crate::error::Result;
use crate::figure::axes::{equal_aspect, tick_decimals, tick_label};
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::lines::LineStyle;
use crate::figure::render::{Plot, plot_err};
use pickarm_core::pick::{PickPlan, PickTask};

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

type MapChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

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
        let entries = self.legend_entries();
        let (w, h) = body.dim_in_pixel();
        let lh = legend_height(entries.len(), 3);
        let (plot, legend) = body.split_vertically(h.saturating_sub(lh));
        let (px, py) = self.data_ranges(v);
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
        self.draw_floor_and_stems(&mut chart, px, ew)?;
        self.draw_path_and_stops(&mut chart, v, py.0)?;
        self.draw_fruit(&mut chart, v)?;
        draw_legend(&legend, &entries, 3)
    }
}

impl MapView<'_> {
    /// The outcomes present, the stems and (side view) the floor.
    fn legend_entries(&self) -> Vec<LegendEntry> {
        let m = self.map;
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
                key: LegendKey::Line(LineStyle {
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
        entries
    }

    /// The padded ranges along the row and along coordinate `v` (y or z) of everything
    /// drawn: fruit, stops, stems, (side view) the floor, the path.
    fn data_ranges(&self, v: usize) -> ((f64, f64), (f64, f64)) {
        let m = self.map;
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
        (padded_range(xs.into_iter()), padded_range(ys.into_iter()))
    }

    /// The floor line (side view) and the stems: discs of their radius (at least 3 px;
    /// `ew` plotting pixels across `px`) from the top, lines from the side.
    fn draw_floor_and_stems<'a, DB: DrawingBackend + 'a>(
        &self,
        chart: &mut MapChart<'a, DB>,
        px: (f64, f64),
        ew: u32,
    ) -> Result<()> {
        let m = self.map;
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
        Ok(())
    }

    /// The gripper's path and the robot base at each stop, labelled along the bottom
    /// edge `bottom`.
    fn draw_path_and_stops<'a, DB: DrawingBackend + 'a>(
        &self,
        chart: &mut MapChart<'a, DB>,
        v: usize,
        bottom: f64,
    ) -> Result<()> {
        let m = self.map;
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
                .draw_series([EmptyElement::at((s[0], bottom))
                    + Text::new(format!("stop {}", k + 1), (-20, -18), ("sans-serif", 13))])
                .map_err(plot_err)?;
        }
        Ok(())
    }

    /// The fruit: picked ones as discs in the crop's colour, the others as crosses in
    /// their outcome's colour.
    fn draw_fruit<'a, DB: DrawingBackend + 'a>(
        &self,
        chart: &mut MapChart<'a, DB>,
        v: usize,
    ) -> Result<()> {
        for (p, k) in &self.map.fruit {
            let c = if *k == 0 {
                self.map.fruit_color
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
        Ok(())
    }
}
