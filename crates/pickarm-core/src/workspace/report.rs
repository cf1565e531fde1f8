//! The workspace of a model in report form, SI: what `pickarm workspace --json` prints.
use nalgebra::Vector3;

use super::coverage::CoverageReport;
use super::dexterity::DexterityMap;
use super::grid::Estimate;
use super::sample::{WorkspaceMap, WorkspaceOptions};
use crate::model::Model;

/// An [`Estimate`] in report form (m^2 or m^3).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EstimateReport {
    /// The estimate.
    pub value: f64,
    /// Half-width of the interval the true value lies in.
    pub error_bound: f64,
    /// Area or volume of one cell: the resolution.
    pub cell: f64,
    /// Occupied cells.
    pub occupied: usize,
}

impl From<&Estimate> for EstimateReport {
    fn from(e: &Estimate) -> Self {
        Self {
            value: e.value,
            error_bound: e.error_bound,
            cell: e.cell_measure,
            occupied: e.occupied,
        }
    }
}

/// The bounding box of the gripper centre (world, m).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BoundingBox {
    /// Smallest coordinates.
    pub min: [f64; 3],
    /// Largest coordinates.
    pub max: [f64; 3],
}

/// Every estimate of a [`WorkspaceReport`] with its resolution (m, m^2, m^3).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WorkspaceEstimates {
    /// The section area.
    pub section_area: EstimateReport,
    /// The area reachable with the required approach.
    pub approach_area: EstimateReport,
    /// The voxel volume (`null` without voxels).
    pub volume: Option<EstimateReport>,
    /// Section cell size (m).
    pub section_cell: f64,
    /// Dexterity cell size (m).
    pub dexterity_cell: f64,
    /// Voxel edge (m; `null` without voxels).
    pub voxel_cell: Option<f64>,
}

/// The dexterity part of a [`WorkspaceReport`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DexteritySummary {
    /// Whether the closed-form IK decided the cells (else the numeric IK).
    pub analytic: bool,
    /// Largest Yoshikawa manipulability of the position rows (m^min(3, n)).
    pub max_manipulability: f64,
}

/// One reason of unreached zone points, in report form.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UncoveredSummary {
    /// The reason (`out of reach`, `too close`, `joint limit`, `approach impossible`).
    pub reason: &'static str,
    /// Check points with this reason.
    pub count: usize,
    /// Smallest zone coordinates among them (m).
    pub min: [f64; 3],
    /// Largest zone coordinates among them (m).
    pub max: [f64; 3],
}

/// A [`CoverageReport`] in report form (SI).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CoverageSummary {
    /// Check points.
    pub points: usize,
    /// Check points reached.
    pub covered: usize,
    /// `covered / points`.
    pub fraction: f64,
    /// Grid step of the check (m; 0 for listed points).
    pub spacing: f64,
    /// Whether the closed form decided the points (else the numeric IK).
    pub analytic: bool,
    /// The unreached points, one entry per reason, by decreasing count.
    pub uncovered: Vec<UncoveredSummary>,
    /// A listed zone's unreached points by id, in file order (absent for grids).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unreached_points: Vec<UnreachedPointSummary>,
}

/// One unreached listed point in report form (SI).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnreachedPointSummary {
    /// The point's id.
    pub id: String,
    /// World position (m).
    pub position: [f64; 3],
    /// Why (`out of reach`, `approach impossible`, ...).
    pub reason: &'static str,
}

impl From<&CoverageReport> for CoverageSummary {
    fn from(c: &CoverageReport) -> Self {
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        Self {
            points: c.points,
            covered: c.covered,
            fraction: c.fraction,
            spacing: c.spacing,
            analytic: c.analytic,
            uncovered: c
                .uncovered
                .iter()
                .map(|u| UncoveredSummary {
                    reason: u.reason.name(),
                    count: u.count,
                    min: v(&u.min),
                    max: v(&u.max),
                })
                .collect(),
            unreached_points: c
                .unreached_points
                .iter()
                .map(|u| UnreachedPointSummary {
                    id: u.id.clone(),
                    position: v(&u.position),
                    reason: u.reason.name(),
                })
                .collect(),
        }
    }
}

/// The workspace of a model in report form: what `pickarm workspace --json` prints.
/// SI throughout (m, m^2, m^3); `length_unit` is the model's unit, a display hint.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct WorkspaceReport {
    /// The model's name.
    pub model: String,
    /// The model's length unit (a display hint: the numbers are SI).
    pub length_unit: &'static str,
    /// Joint-space samples evaluated.
    pub samples: u64,
    /// Seed of the sequence's shift.
    pub seed: u64,
    /// Largest distance from the base origin to the gripper centre (m).
    pub reach: f64,
    /// Largest distance from the waist axis (m).
    pub radial_reach: f64,
    /// Bounding box of the gripper centre.
    pub bbox: BoundingBox,
    /// Section area (m^2).
    pub section_area: f64,
    /// Area of the section reachable with the required approach (m^2).
    pub approach_area: f64,
    /// Voxel volume (m^3; `null` without voxels).
    pub volume: Option<f64>,
    /// The estimates with their error bounds and resolutions.
    pub estimates: WorkspaceEstimates,
    /// Dexterity.
    pub dexterity: DexteritySummary,
    /// Covered fraction of the zone (only with a zone).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coverage: Option<f64>,
    /// The coverage in detail (only with a zone).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coverage_detail: Option<CoverageSummary>,
}

impl WorkspaceReport {
    /// The report of `map` (sampled with `options`), its dexterity map and, with a
    /// zone, its coverage.
    pub fn new(
        model: &Model,
        options: &WorkspaceOptions,
        map: &WorkspaceMap,
        dexterity: &DexterityMap,
        coverage: Option<&CoverageReport>,
    ) -> Self {
        let section = map.section_area();
        let approach = dexterity.approach_area();
        let volume = map.volume();
        let v = |x: &Vector3<f64>| [x.x, x.y, x.z];
        Self {
            model: model.name().to_string(),
            length_unit: model.display_units().length.symbol(),
            samples: map.samples,
            seed: options.seed,
            reach: map.reach,
            radial_reach: map.radial_reach,
            bbox: BoundingBox {
                min: v(&map.bbox_min),
                max: v(&map.bbox_max),
            },
            section_area: section.value,
            approach_area: approach.value,
            volume: volume.map(|e| e.value),
            estimates: WorkspaceEstimates {
                section_area: (&section).into(),
                approach_area: (&approach).into(),
                volume: volume.as_ref().map(Into::into),
                section_cell: map.section.r.cell,
                dexterity_cell: dexterity.approach.r.cell,
                voxel_cell: map.voxels.as_ref().map(|g| g.axes[0].cell),
            },
            dexterity: DexteritySummary {
                analytic: dexterity.analytic,
                max_manipulability: dexterity.max_manipulability(),
            },
            coverage: coverage.map(|c| c.fraction),
            coverage_detail: coverage.map(Into::into),
        }
    }
}

#[cfg(test)]
mod report_tests {
    use super::*;
    use crate::model::LengthUnit;
    use crate::workspace::{
        ApproachRequirement, DexterityOptions, compute_coverage, compute_dexterity,
        compute_workspace, parse_zone_str,
    };

    #[test]
    fn workspace_report_is_si_with_hand_checked_values() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        let options = WorkspaceOptions {
            samples: 40_000,
            section_cells: 64,
            voxel_cells: 16,
            ..Default::default()
        };
        let map = compute_workspace(&model, &options).unwrap();
        let dex = compute_dexterity(
            &model,
            &map,
            &DexterityOptions {
                cells: 32,
                requirement: ApproachRequirement {
                    approach: crate::workspace::Approach::Horizontal,
                    tolerance: 0.0,
                },
            },
        );
        // One zone point in reach (the wrist point 620 mm out, 700 mm of arm), one 2 m
        // out (the wrist point 1.12 m beyond the arm): half covered.
        let zone = parse_zone_str(
            "[zone]\nunit = \"mm\"\napproach = \"horizontal\"\nspacing = 1200\n\
             box = { min = [800, 0, 340], max = [2000, 0, 340] }\n",
            "z.toml",
            LengthUnit::Millimetre,
            None,
        )
        .unwrap();
        let coverage = compute_coverage(&model, &zone);
        let r = WorkspaceReport::new(&model, &options, &map, &dex, Some(&coverage));
        // Reach: 350 + 350 + 180 mm from the shoulder (the base origin), stretched out.
        assert!(r.reach <= 0.88 + 1e-12 && r.reach > 0.87, "{}", r.reach);
        assert!(r.radial_reach <= 0.88 + 1e-12);
        // The top of the box: the stretched arm points up from the 340 mm shoulder.
        assert!(r.bbox.max[2] <= 0.34 + 0.88 + 1e-12 && r.bbox.max[2] > 1.2);
        // A section cell's area is the square of its side.
        let cell = r.estimates.section_cell;
        assert!((r.estimates.section_area.cell - cell * cell).abs() < 1e-15);
        assert_eq!(r.section_area, r.estimates.section_area.value);
        let by_count = (r.estimates.section_area.occupied as f64
            - 0.5 * map.section_area().boundary as f64)
            * cell
            * cell;
        assert!((r.estimates.section_area.value - by_count).abs() < 1e-12);
        let v = r.estimates.voxel_cell.unwrap();
        assert!((r.estimates.volume.unwrap().cell - v * v * v).abs() < 1e-15);
        // The section lies within the disc of the reach: area below pi r^2.
        assert!(r.section_area < std::f64::consts::PI * 0.88 * 0.88);
        let c = r.coverage_detail.as_ref().unwrap();
        assert_eq!((c.points, c.covered), (2, 1));
        assert_eq!(r.coverage, Some(0.5));
        assert_eq!(c.uncovered.len(), 1);
        assert_eq!(c.uncovered[0].reason, "out of reach");
        assert!((c.uncovered[0].min[0] - 2.0).abs() < 1e-12, "{c:?}");
        assert!((c.spacing - 1.2).abs() < 1e-12);
        let json = serde_json::to_value(&r).unwrap();
        for key in [
            "length_unit",
            "samples",
            "reach",
            "section_area",
            "approach_area",
            "volume",
            "coverage",
        ] {
            assert!(!json[key].is_null(), "{key}");
        }
        assert_eq!(json["length_unit"], "mm");
        // Without a zone there is no coverage key at all.
        let no_zone =
            serde_json::to_value(WorkspaceReport::new(&model, &options, &map, &dex, None)).unwrap();
        assert!(no_zone.get("coverage").is_none() && no_zone.get("coverage_detail").is_none());
    }
}
