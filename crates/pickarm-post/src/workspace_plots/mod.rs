//! Workspace and design figures: the computed section (the paper's Fig. 1) with the
//! required zone, the manipulability map, the objective over two design variables;
//! point-cloud exports. Spatial maps have equal aspect, colour maps a colour bar with
//! the quantity and unit, legends sit under the data.
mod map_chart;
mod objective_figure;
mod point_cloud;
mod section_figure;
mod zone_marks;

pub use map_chart::ramp;
pub use objective_figure::{ObjectiveFigure, objective_label};
pub use point_cloud::{cloud_csv, cloud_ply};
pub use section_figure::{SectionFigure, section_figures};
pub use zone_marks::{FruitMark, ZoneMarks, box_in_section, zone_rectangle};
