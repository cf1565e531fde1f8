//! [`WorkspaceAnalysis`] as text: what `pickarm workspace` prints.
use std::fmt::Write;

use super::analyze::{WorkspaceAnalysis, WorkspaceRequest};
use super::grid::Estimate;
use super::zone::ZoneShape;
use crate::model::{LengthUnit, Model};

/// `name: value +- bound unit (cell)`, the estimate scaled by `s`.
fn estimate_line(name: &str, e: &Estimate, s: f64, unit: &str, cell: String) -> String {
    format!(
        "{name}: {:.6e} +- {:.2e} {unit} ({cell})\n",
        e.value * s,
        e.error_bound * s
    )
}

impl WorkspaceAnalysis {
    /// The model and sampling, reach and bounding box, the areas and volumes with their
    /// error bounds, the largest manipulability, and the zone's coverage (with a zone).
    pub fn to_text(&self, model: &Model, request: &WorkspaceRequest) -> String {
        let unit = model.display_units().length;
        let mut s = self.extent_text(model, request.options.seed, unit);
        s.push_str(&self.sizes_text(unit));
        if let Some(c) = &self.coverage {
            let rectangle = matches!(
                request.zone.as_ref().map(|z| &z.shape),
                Some(ZoneShape::Rectangle { .. })
            );
            s.push_str(&c.to_text(unit, rectangle));
        }
        s
    }

    /// The model and sampling line, the reach and the bounding box, to 0.1 mm.
    fn extent_text(&self, model: &Model, seed: u64, unit: LengthUnit) -> String {
        let map = &self.map;
        let (prec, lsym) = (unit.decimals(), unit.symbol());
        let n = |v: f64| unit.number_to(v, prec);
        let b = |v: nalgebra::Vector3<f64>| format!("[{}, {}, {}]", n(v.x), n(v.y), n(v.z));
        let mut s = String::new();
        let _ = writeln!(
            s,
            "model: {} ({} joint samples, seed {seed})",
            model.name(),
            map.samples
        );
        let _ = writeln!(
            s,
            "reach: {} {lsym} from the base origin, {} {lsym} from the waist axis",
            n(map.reach),
            n(map.radial_reach)
        );
        let _ = writeln!(
            s,
            "bounding box: {} .. {} {lsym}",
            b(map.bbox_min),
            b(map.bbox_max)
        );
        s
    }

    /// The section and approach areas, the volumes and the largest manipulability, each
    /// estimate with its error bound and grid.
    fn sizes_text(&self, unit: LengthUnit) -> String {
        let (map, dex) = (&self.map, &self.dexterity);
        let (ls, lsym) = (unit.from_si(), unit.symbol());
        let (a2, v3) = (ls * ls, ls * ls * ls);
        let (section, approach) = (map.section_area(), dex.approach_area());
        let cell = |c: f64| unit.number_to(c, 2);
        let mut s = estimate_line(
            "section area",
            &section,
            a2,
            &format!("{lsym}^2"),
            format!(
                "{} cells of {} {lsym}",
                section.occupied,
                cell(map.section.r.cell)
            ),
        );
        let solver = if dex.analytic {
            "closed-form IK per cell"
        } else {
            "numeric IK per cell"
        };
        s.push_str(&estimate_line(
            "approach area",
            &approach,
            a2,
            &format!("{lsym}^2"),
            format!(
                "{} cells of {} {lsym}, {solver}",
                approach.occupied,
                cell(dex.approach.r.cell)
            ),
        ));
        if let (Some(v), Some(g)) = (map.volume(), map.voxels.as_ref()) {
            s.push_str(&estimate_line(
                "volume",
                &v,
                v3,
                &format!("{lsym}^3"),
                format!("{} voxels of {} {lsym}", v.occupied, cell(g.axes[0].cell)),
            ));
        }
        if map.frame.full_turn {
            let p = map.section.revolved_volume();
            let _ = writeln!(
                s,
                "volume (section turned a full turn, Pappus): {:.6e} +- {:.2e} {lsym}^3",
                p.value * v3,
                p.error_bound * v3
            );
        }
        let _ = writeln!(
            s,
            "max manipulability (position rows): {:.4e} m^3",
            dex.max_manipulability()
        );
        s
    }
}
