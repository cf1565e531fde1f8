//! Parallel joint-space sampling into the section map, the voxel grid, bounding box and reach.
use std::sync::atomic::{AtomicU64, Ordering};

use nalgebra::Vector3;
use rayon::prelude::*;

use super::coverage::CoverageReport;
use super::error::WorkspaceError;
use super::grid::{Estimate, GridAxis, OccupancyGrid, VoxelGrid};
use super::section::{SectionFrame, SectionKind};
use super::sequence::JointSampler;
use crate::kinematics::gripper_pose;
use crate::model::Model;
use crate::rng::DEFAULT_SEED;

/// Tuning of [`compute_workspace`].
#[derive(Debug, Clone, PartialEq)]
pub struct WorkspaceOptions {
    /// Joint-space samples (configurations evaluated).
    pub samples: u64,
    /// Seed of the low-discrepancy sequence's shift.
    pub seed: u64,
    /// Cells of the section map along its height (the r axis gets the same cell size);
    /// capped at sqrt(samples / 16) so the samples can fill the grid.
    pub section_cells: usize,
    /// Voxels along each side of the 3-D grid's cube, capped at cbrt(samples / 16); 0
    /// skips the voxel volume.
    pub voxel_cells: usize,
}

impl WorkspaceOptions {
    /// Samples and grids within [`crate::limits`]. Messages name the field as the
    /// Python keyword does (`samples: must be 1 to ...`).
    pub fn validate(&self) -> Result<(), WorkspaceError> {
        use crate::limits::{MAX_SAMPLES, MAX_SECTION_CELLS, MAX_VOXEL_CELLS};
        option_in_range("samples", self.samples, 1, MAX_SAMPLES)?;
        option_in_range(
            "section_cells",
            self.section_cells as u64,
            4,
            MAX_SECTION_CELLS as u64,
        )?;
        option_in_range(
            "voxel_cells",
            self.voxel_cells as u64,
            0,
            MAX_VOXEL_CELLS as u64,
        )
    }
}

/// `name: must be lo to hi, got v` unless `lo <= v <= hi`.
pub(crate) fn option_in_range(name: &str, v: u64, lo: u64, hi: u64) -> Result<(), WorkspaceError> {
    if v < lo || v > hi {
        return Err(WorkspaceError::InvalidOption(format!(
            "{name}: must be {lo} to {hi}, got {v}"
        )));
    }
    Ok(())
}

impl Default for WorkspaceOptions {
    fn default() -> Self {
        Self {
            samples: 4_000_000,
            seed: DEFAULT_SEED,
            section_cells: 256,
            voxel_cells: 96,
        }
    }
}

/// Samples per parallel work item.
const CHUNK: u64 = 16_384;

/// What [`compute_workspace`] found: the section occupancy map, voxels, bounding box
/// and reach, all in SI units.
#[derive(Debug, Clone)]
pub struct WorkspaceMap {
    /// Samples evaluated.
    pub samples: u64,
    /// The sampler (to regenerate sample `i`: [`JointSampler::sample`]).
    pub sampler: JointSampler,
    /// The section plane.
    pub frame: SectionFrame,
    /// The section occupancy map over `(r, z)`.
    pub section: OccupancyGrid,
    /// The 3-D voxel grid (None when `voxel_cells` was 0).
    pub voxels: Option<VoxelGrid>,
    /// Smallest coordinates of the gripper centre over the samples (world, m).
    pub bbox_min: Vector3<f64>,
    /// Largest coordinates of the gripper centre over the samples (world, m).
    pub bbox_max: Vector3<f64>,
    /// Largest distance from the base origin (frame 0) to the gripper centre (m).
    pub reach: f64,
    /// Largest `|r|` in the section: distance from the waist axis (m).
    pub radial_reach: f64,
    first_sample: Vec<u64>,
}

impl WorkspaceMap {
    /// The lowest sample index that landed in section cell `(ir, iz)`, if any.
    pub fn sample_in_cell(&self, ir: usize, iz: usize) -> Option<u64> {
        let v = self.first_sample[iz * self.section.r.cells + ir];
        (v != u64::MAX).then_some(v)
    }
    /// Section area with its error bound (m^2).
    pub fn section_area(&self) -> Estimate {
        self.section.area()
    }
    /// Reachable volume from the voxels, with its error bound (m^3).
    pub fn volume(&self) -> Option<Estimate> {
        self.voxels.as_ref().map(VoxelGrid::volume)
    }
}

struct Acc {
    first: Vec<u64>,
    voxels: Option<VoxelGrid>,
    min: [f64; 3],
    max: [f64; 3],
    reach2: f64,
    radial: f64,
}

impl Acc {
    fn new(cells: usize, voxels: &Option<VoxelGrid>) -> Self {
        Self {
            first: vec![u64::MAX; cells],
            voxels: voxels.clone(),
            min: [f64::INFINITY; 3],
            max: [f64::NEG_INFINITY; 3],
            reach2: 0.0,
            radial: 0.0,
        }
    }
    fn merge(mut self, other: Acc) -> Acc {
        for (a, b) in self.first.iter_mut().zip(&other.first) {
            *a = (*a).min(*b);
        }
        if let (Some(a), Some(b)) = (self.voxels.as_mut(), other.voxels.as_ref()) {
            a.union(b);
        }
        for k in 0..3 {
            self.min[k] = self.min[k].min(other.min[k]);
            self.max[k] = self.max[k].max(other.max[k]);
        }
        self.reach2 = self.reach2.max(other.reach2);
        self.radial = self.radial.max(other.radial);
        self
    }
}

/// Samples `options.samples` configurations of `model` within its joint limits and
/// builds the [`WorkspaceMap`]. Deterministic for a given seed, whatever the thread count.
pub fn compute_workspace(
    model: &Model,
    options: &WorkspaceOptions,
) -> Result<WorkspaceMap, WorkspaceError> {
    compute_workspace_with_progress(model, options, &|_| true)
}

/// As [`compute_workspace`], calling `progress(done)` with the number of samples
/// finished so far after each work item (from worker threads). When `progress` returns
/// false the sampling stops at the next work item and the call returns
/// [`WorkspaceError::Interrupted`] (how a Python `KeyboardInterrupt` reaches it).
///
/// Work is split into chunks of 16384 samples, grouped into a few contiguous blocks per
/// thread; each block fills its own accumulator (lowest sample index per section cell,
/// voxel bit set, box, reach) and the accumulators are merged, so nothing allocates per
/// sample and the result does not depend on the scheduling.
pub fn compute_workspace_with_progress(
    model: &Model,
    options: &WorkspaceOptions,
    progress: &(dyn Fn(u64) -> bool + Sync),
) -> Result<WorkspaceMap, WorkspaceError> {
    options.validate()?;
    let sampler = JointSampler::new(model, options.seed)?;
    let frame = SectionFrame::of_model(model);
    let base = model.world_from_base().translation;
    let reach = model.reach_bound().max(1e-6) * 1.02;
    // Never more cells than the samples can fill: with about 16 samples per cell on
    // average, a reachable cell is missed with negligible probability, so the stated
    // discretisation bound holds (a fine grid over few samples would leave holes and
    // understate the area far beyond its bound).
    let per_cell = (options.samples / 16).max(1) as f64;
    let section_cells = options.section_cells.min(per_cell.sqrt() as usize).max(4);
    let voxel_cells = if options.voxel_cells == 0 {
        0
    } else {
        options.voxel_cells.min(per_cell.cbrt() as usize).max(4)
    };
    let cell = 2.0 * reach / section_cells as f64;
    let z_axis = GridAxis::covering(base.z - reach, base.z + reach, cell);
    let offset = (base - frame.origin).xy().norm();
    let (r_axis, mirror) = match frame.kind {
        SectionKind::Revolved => (GridAxis::covering(0.0, reach + offset, cell), true),
        SectionKind::Planar => (
            GridAxis::covering(-reach - offset, reach + offset, cell),
            false,
        ),
    };
    let slab = 0.5 * cell;
    let voxels = (voxel_cells > 0).then(|| {
        let v = 2.0 * reach / voxel_cells as f64;
        VoxelGrid::new([0, 1, 2].map(|k| GridAxis::covering(base[k] - reach, base[k] + reach, v)))
    });
    let n_cells = r_axis.cells.saturating_mul(z_axis.cells);
    if n_cells > 1 << 26 {
        return Err(WorkspaceError::InvalidOption(format!(
            "the section grid would need {n_cells} cells: the arm's base is {:.3e} m from the world origin, too far for its {:.3e} m reach at this resolution",
            base.norm(),
            reach
        )));
    }
    let nr = r_axis.cells;
    let chunks = options.samples.div_ceil(CHUNK);
    let done = AtomicU64::new(0);
    let stopped = std::sync::atomic::AtomicBool::new(false);
    let dof = model.dof();
    // The closed-form family's position kinematics when the arm is exactly of it.
    let family = model.arm_geometry().filter(|g| g.is_exact());
    let position = |q: &[f64]| match family {
        Some(g) => g.gripper_position(q),
        None => gripper_pose(model, q).translation,
    };
    let inv = 1.0 / cell;
    let (r_min, z_min, nr_f, nz_f) = (
        r_axis.min,
        z_axis.min,
        r_axis.cells as f64,
        z_axis.cells as f64,
    );

    // A few contiguous blocks per thread, one accumulator each (bounded memory and
    // merge cost, whatever rayon's splitting does).
    let blocks = chunks.min(4 * rayon::current_num_threads() as u64).max(1);
    let accs: Vec<Acc> = (0..blocks)
        .into_par_iter()
        .map(|b| {
            let mut acc = Acc::new(n_cells, &voxels);
            let mut q = vec![0.0; dof];
            let mut q4 = [wide::f64x4::ZERO; 4];
            let mut st = vec![0u64; dof];
            for c in (b * chunks / blocks)..((b + 1) * chunks / blocks) {
                if stopped.load(Ordering::Relaxed) {
                    break;
                }
                let start = c * CHUNK;
                let end = (start + CHUNK).min(options.samples);
                sampler.state(start, &mut st);
                let mut i = start;
                // The exact family: positions four at a time in SIMD lanes.
                let mut lanes = [[0.0f64; 3]; 4];
                let mut have = 0usize;
                let mut next_lane = 4usize;
                while i < end {
                    let p = match family {
                        Some(g) if end - i >= 4 || next_lane < have => {
                            if next_lane >= have {
                                sampler.advance4(&mut st, &mut q4);
                                let [x, y, z] = g.gripper_position4(&q4);
                                for k in 0..4 {
                                    lanes[k] = [x[k], y[k], z[k]];
                                }
                                have = 4;
                                next_lane = 0;
                            }
                            let l = lanes[next_lane];
                            next_lane += 1;
                            Vector3::new(l[0], l[1], l[2])
                        }
                        _ => {
                            sampler.advance(&mut st, &mut q);
                            position(&q)
                        }
                    };
                    let pa = [p.x, p.y, p.z];
                    for ((lo, hi), v) in acc.min.iter_mut().zip(acc.max.iter_mut()).zip(pa) {
                        *lo = lo.min(v);
                        *hi = hi.max(v);
                    }
                    let d = p - base;
                    acc.reach2 = acc.reach2.max(d.norm_squared());
                    if let Some(v) = acc.voxels.as_mut() {
                        if let Some(idx) = v.index_of(pa) {
                            v.mark(idx);
                        }
                    }
                    let (r, z, lateral) = frame.project(&p);
                    if lateral <= slab {
                        acc.radial = acc.radial.max(r.abs());
                        let (tr, tz) = ((r - r_min) * inv, (z - z_min) * inv);
                        if tr >= 0.0 && tr < nr_f && tz >= 0.0 && tz < nz_f {
                            let slot = &mut acc.first[tz as usize * nr + tr as usize];
                            *slot = (*slot).min(i);
                        }
                    }
                    i += 1;
                }
                if !progress(done.fetch_add(end - start, Ordering::Relaxed) + (end - start)) {
                    stopped.store(true, Ordering::Relaxed);
                }
            }
            acc
        })
        .collect();
    if stopped.load(Ordering::Relaxed) {
        return Err(WorkspaceError::Interrupted);
    }
    let mut accs = accs.into_iter();
    let first = accs.next().unwrap_or_else(|| Acc::new(n_cells, &voxels));
    let acc = accs.fold(first, Acc::merge);

    let cells = acc.first.iter().map(|&v| v != u64::MAX).collect();
    Ok(WorkspaceMap {
        samples: options.samples,
        sampler,
        frame,
        section: OccupancyGrid::from_cells(r_axis, z_axis, mirror, cells),
        voxels: acc.voxels,
        bbox_min: Vector3::from(acc.min),
        bbox_max: Vector3::from(acc.max),
        reach: acc.reach2.sqrt(),
        radial_reach: acc.radial,
        first_sample: acc.first,
    })
}

/// The gripper centres (world, m) of the first `count` samples of `sampler`: an evenly
/// spread point cloud of the workspace (the sequence is low-discrepancy from its start).
pub fn point_cloud(model: &Model, sampler: &JointSampler, count: u64) -> Vec<Vector3<f64>> {
    let mut q = vec![0.0; model.dof()];
    let mut st = vec![0u64; model.dof()];
    sampler.state(0, &mut st);
    (0..count)
        .map(|_| {
            sampler.advance(&mut st, &mut q);
            gripper_pose(model, &q).translation
        })
        .collect()
}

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
        dexterity: &super::DexterityMap,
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
        ApproachRequirement, DexterityOptions, compute_coverage, compute_dexterity, parse_zone_str,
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
