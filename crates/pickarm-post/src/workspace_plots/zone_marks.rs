//! The required zone and the picking run's fruit in section coordinates.
use nalgebra::Vector3;
use pickarm_core::workspace::{SectionFrame, SectionKind};

/// The section rectangle of a zone, `[r_min, r_max, z_min, z_max]` (m), to draw over a
/// section figure; `None` for zones that are not a section rectangle.
pub fn zone_rectangle(zone: &pickarm_core::workspace::Zone) -> Option<[f64; 4]> {
    match zone.shape {
        pickarm_core::workspace::ZoneShape::Rectangle { r, z } => Some([r[0], r[1], z[0], z[1]]),
        _ => None,
    }
}

/// The `(r, z)` extent `[r_min, r_max, z_min, z_max]` (m) that a world box covers in
/// the section: swept about the waist axis (revolved) or projected on the plane.
pub fn box_in_section(frame: &SectionFrame, min: &Vector3<f64>, max: &Vector3<f64>) -> [f64; 4] {
    let corners = (0..4).map(|k| {
        Vector3::new(
            if k & 1 == 0 { min.x } else { max.x },
            if k & 2 == 0 { min.y } else { max.y },
            0.0,
        )
    });
    match frame.kind {
        SectionKind::Revolved => {
            let (ox, oy) = (frame.origin.x, frame.origin.y);
            let far = corners
                .map(|c| (c.x - ox).hypot(c.y - oy))
                .fold(0.0f64, f64::max);
            let near = (ox.clamp(min.x, max.x) - ox).hypot(oy.clamp(min.y, max.y) - oy);
            [near, far, min.z, max.z]
        }
        SectionKind::Planar => {
            let rs: Vec<f64> = corners.map(|c| frame.project(&c).0).collect();
            let lo = rs.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = rs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            [lo, hi, min.z, max.z]
        }
    }
}

/// What a zone puts on a section figure, in section coordinates (m).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ZoneMarks {
    /// The zone rectangle `[r0, r1, z0, z1]`, if the zone is one.
    pub rectangle: Option<[f64; 4]>,
    /// A box zone swept into the section `[r0, r1, z0, z1]`.
    pub swept_box: Option<[f64; 4]>,
    /// Listed zone points `(r, z)`.
    pub points: Vec<(f64, f64)>,
    /// Listed zone points not reached with the required approach `(r, z)` (a subset
    /// of `points`, drawn apart).
    pub missed: Vec<(f64, f64)>,
}

impl ZoneMarks {
    /// Marks the listed points at these world positions as not covered.
    pub fn set_missed(&mut self, frame: &SectionFrame, missed: &[Vector3<f64>]) {
        self.missed = missed
            .iter()
            .map(|p| {
                let (r, z, _) = frame.project(p);
                (r, z)
            })
            .collect();
    }

    /// The marks of `zone` in `frame`'s section.
    pub fn of(zone: &pickarm_core::workspace::Zone, frame: &SectionFrame) -> Self {
        use pickarm_core::workspace::ZoneShape;
        match &zone.shape {
            ZoneShape::Rectangle { r, z } => Self {
                rectangle: Some([r[0], r[1], z[0], z[1]]),
                ..Self::default()
            },
            ZoneShape::Box { min, max } => Self {
                swept_box: Some(box_in_section(frame, min, max)),
                ..Self::default()
            },
            ZoneShape::Points(points) => Self {
                points: points
                    .iter()
                    .map(|p| {
                        let (r, z, _) = frame.project(&p.position);
                        (r, z)
                    })
                    .collect(),
                ..Self::default()
            },
        }
    }
}

/// A fruit of a picking run on a section figure: `(r, z)` (m) and whether it was
/// picked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FruitMark {
    /// Distance along the section (m).
    pub r: f64,
    /// Height (m).
    pub z: f64,
    /// Picked or not.
    pub picked: bool,
}
