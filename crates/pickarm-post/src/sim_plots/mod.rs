//! Time-history figures of a simulation: marker X/Y/Z curves, joint quantities, and
//! joint displacements against their limit bands with violations marked.
//!
//! Set for print: every curve of a figure has its own colour *and* dash pattern (they
//! read in greyscale, as the paper's Figs. 6 and 7), legends sit beside the data, each
//! vertical axis carries one unit (revolute and prismatic joints get separate panels),
//! units are written with their symbols (mm/s², N·m, °), tick labels carry the decimals
//! their step needs and no more.
mod limit_chart;
mod run_figures;
mod time_axes;
mod time_chart;

pub use limit_chart::{LimitChart, LimitPanel};
pub use run_figures::{NamedFigure, SimFigure, SimFigureOptions, simulation_figures, unit_symbol};
pub use time_chart::{Curve, TimeChart, TimePanel};

#[cfg(test)]
use crate::figure::lines::LineStyle;

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every `<text>` content of an SVG document, trimmed (the document must parse as XML).
    pub(crate) fn svg_texts(svg: &str) -> Vec<String> {
        let doc = roxmltree::Document::parse(svg).expect("SVG parses as XML");
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_string())
            .collect()
    }

    #[test]
    fn svg_holds_every_series_and_png_has_twice_the_size() {
        let dir = std::env::temp_dir().join(format!("pickarm-simplots-{}", std::process::id()));
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.05).collect();
        let chart = TimeChart {
            title: "eggplant: mark_21 displacement".into(),
            note: None,
            panels: vec![TimePanel {
                y_label: "displacement [mm]".into(),
                curves: ["X", "Y", "Z"]
                    .iter()
                    .enumerate()
                    .map(|(k, n)| Curve {
                        name: n.to_string(),
                        points: t
                            .iter()
                            .map(|&t| (t, (t + k as f64).sin() * 10000.0))
                            .collect(),
                        style: LineStyle::nth(k),
                    })
                    .collect(),
            }],
        };
        let files = crate::save_figure(&chart, &dir, "disp", (800, 500)).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        let texts = svg_texts(&svg);
        for needle in [
            "eggplant: mark_21 displacement",
            "X",
            "Y",
            "Z",
            "time [s]",
            "displacement [mm]",
            "10000",
        ] {
            assert!(
                texts.iter().any(|t| t == needle),
                "{needle} missing from {texts:?}"
            );
        }
        // No spurious decimals on the ticks.
        assert!(!texts.iter().any(|t| t.ends_with(".0")), "{texts:?}");
        // Three curves: many polyline points (dashed series are many short polylines).
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let polyline_points: usize = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .map(|n| {
                n.attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .count()
            })
            .sum();
        assert!(polyline_points >= 3 * 50, "{polyline_points}");
        let png = std::fs::read(&files[1]).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let reader = decoder.read_info().unwrap();
        assert_eq!((reader.info().width, reader.info().height), (1600, 1000));

        let limits = LimitChart {
            title: "eggplant: joint angles".into(),
            panels: vec![LimitPanel {
                joint: "waist".into(),
                y_label: "angle [°]".into(),
                points: t.iter().map(|&t| (t, 72.0 * t)).collect(),
                limits: [-180.0, 180.0],
                first_violation: Some(2.5),
            }],
        };
        let files = crate::save_figure(&limits, &dir, "limits", (800, 500)).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        let texts = svg_texts(&svg);
        assert!(
            texts
                .iter()
                .any(|t| t == "waist: limit left at t = 2.500 s"),
            "{texts:?}"
        );
        assert!(texts.iter().any(|t| t == "angle [°]"));
        if std::env::var("PICKARM_KEEP_FIGURES").is_err() {
            let _ = std::fs::remove_dir_all(&dir);
        }
    }

    /// A 3-DOF arm with a prismatic lift: speeds and torques get one panel per unit,
    /// and no two curves of a figure share a style.
    #[test]
    fn prismatic_and_revolute_joints_get_separate_panels() {
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(20),
            ..Default::default()
        };
        let mut results = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        results.joints[2].freedom = Some(pickarm_core::mbd::Freedom::Translational);
        let figs = simulation_figures(&results, &SimFigureOptions::default());
        let speeds = figs.iter().find(|f| f.name == "joint_speeds").unwrap();
        let SimFigure::Time(c) = &speeds.figure else {
            panic!()
        };
        assert_eq!(c.panels.len(), 2);
        assert_eq!(c.panels[0].y_label, "speed [°/s]");
        assert_eq!(c.panels[1].y_label, "speed [mm/s]");
        let styles: Vec<LineStyle> = c
            .panels
            .iter()
            .flat_map(|p| p.curves.iter().map(|c| c.style))
            .collect();
        for (a, sa) in styles.iter().enumerate() {
            for sb in &styles[..a] {
                assert!(sa.color != sb.color && sa.dash != sb.dash);
            }
        }
        let torques = figs.iter().find(|f| f.name == "driver_torques").unwrap();
        let SimFigure::Time(c) = &torques.figure else {
            panic!()
        };
        assert_eq!(
            c.panels
                .iter()
                .map(|p| p.y_label.as_str())
                .collect::<Vec<_>>(),
            ["torque [N·m]", "force [N]"]
        );
        let acc = figs
            .iter()
            .find(|f| f.name == "mark_21_acceleration")
            .unwrap();
        let SimFigure::Time(c) = &acc.figure else {
            panic!()
        };
        assert_eq!(c.panels[0].y_label, "acceleration [mm/s²]");
    }
}
