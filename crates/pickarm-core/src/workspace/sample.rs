//! Parallel joint-space sampling into the section map, the voxel grid, bounding box and reach.
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use nalgebra::Vector3;
use rayon::prelude::*;

use super::error::WorkspaceError;
use super::grid::{Estimate, GridAxis, OccupancyGrid, VoxelGrid};
use super::section::{SectionFrame, SectionKind};
use super::sequence::JointSampler;
use crate::kinematics::gripper_pose;
use crate::kinematics::ik::ArmGeometry;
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
    let layout = SamplingLayout::new(model, &frame, options)?;
    let run = SamplingRun {
        model,
        sampler: &sampler,
        frame: &frame,
        layout: &layout,
        samples: options.samples,
        // The closed-form family's position kinematics when the arm is exactly of it.
        family: model.arm_geometry().filter(|g| g.is_exact()),
        progress,
        done: AtomicU64::new(0),
        stopped: AtomicBool::new(false),
    };
    let acc = run.sample_all()?;

    let cells = acc.first.iter().map(|&v| v != u64::MAX).collect();
    Ok(WorkspaceMap {
        samples: options.samples,
        sampler,
        frame,
        section: OccupancyGrid::from_cells(layout.r_axis, layout.z_axis, layout.mirror, cells),
        voxels: acc.voxels,
        bbox_min: Vector3::from(acc.min),
        bbox_max: Vector3::from(acc.max),
        reach: acc.reach2.sqrt(),
        radial_reach: acc.radial,
        first_sample: acc.first,
    })
}

/// The grids the samples land in: section cells over `(r, z)` and voxels, sized from
/// the reach bound (2 % margin) around the base.
struct SamplingLayout {
    /// The base origin (world, m).
    base: Vector3<f64>,
    /// Section cell size (m).
    cell: f64,
    r_axis: GridAxis,
    z_axis: GridAxis,
    /// Whether the section is revolved (r >= 0, mirrored in plots).
    mirror: bool,
    /// Half-thickness of the section slab: samples within it count for the section (m).
    slab: f64,
    voxels: Option<VoxelGrid>,
    /// Section cells in all.
    n_cells: usize,
}

impl SamplingLayout {
    fn new(
        model: &Model,
        frame: &SectionFrame,
        options: &WorkspaceOptions,
    ) -> Result<Self, WorkspaceError> {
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
            VoxelGrid::new(
                [0, 1, 2].map(|k| GridAxis::covering(base[k] - reach, base[k] + reach, v)),
            )
        });
        let n_cells = r_axis.cells.saturating_mul(z_axis.cells);
        if n_cells > 1 << 26 {
            return Err(WorkspaceError::InvalidOption(format!(
                "the section grid would need {n_cells} cells: the arm's base is {:.3e} m from the world origin, too far for its {:.3e} m reach at this resolution",
                base.norm(),
                reach
            )));
        }
        Ok(Self {
            base,
            cell,
            r_axis,
            z_axis,
            mirror,
            slab,
            voxels,
            n_cells,
        })
    }
}

/// One sampling of the joint space into a [`SamplingLayout`], shared by its blocks.
struct SamplingRun<'a> {
    model: &'a Model,
    sampler: &'a JointSampler,
    frame: &'a SectionFrame,
    layout: &'a SamplingLayout,
    samples: u64,
    family: Option<&'a ArmGeometry>,
    progress: &'a (dyn Fn(u64) -> bool + Sync),
    /// Samples finished so far, over all blocks.
    done: AtomicU64,
    /// Set when `progress` asked to stop.
    stopped: AtomicBool,
}

impl SamplingRun<'_> {
    /// Every sample, in a few contiguous blocks per thread with one accumulator each
    /// (bounded memory and merge cost, whatever rayon's splitting does), merged.
    fn sample_all(&self) -> Result<Acc, WorkspaceError> {
        let chunks = self.samples.div_ceil(CHUNK);
        let blocks = chunks.min(4 * rayon::current_num_threads() as u64).max(1);
        let accs: Vec<Acc> = (0..blocks)
            .into_par_iter()
            .map(|b| self.sample_block((b * chunks / blocks)..((b + 1) * chunks / blocks)))
            .collect();
        if self.stopped.load(Ordering::Relaxed) {
            return Err(WorkspaceError::Interrupted);
        }
        let mut accs = accs.into_iter();
        let first = accs
            .next()
            .unwrap_or_else(|| Acc::new(self.layout.n_cells, &self.layout.voxels));
        Ok(accs.fold(first, Acc::merge))
    }

    /// The samples of work items `chunks` into one accumulator. The sampling kernel, kept
    /// whole: its per-sample loop is the benchmarked hot path (the SIMD lanes of the exact
    /// family, the box, reach, voxel and section updates), and a split would put calls
    /// and borrows of the accumulator inside it; nothing allocates per sample.
    fn sample_block(&self, chunks: std::ops::Range<u64>) -> Acc {
        let SamplingRun {
            model,
            sampler,
            frame,
            layout,
            samples,
            family,
            progress,
            ref done,
            ref stopped,
        } = *self;
        let (base, slab, nr) = (layout.base, layout.slab, layout.r_axis.cells);
        let dof = model.dof();
        let position = |q: &[f64]| match family {
            Some(g) => g.gripper_position(q),
            None => gripper_pose(model, q).translation,
        };
        let inv = 1.0 / layout.cell;
        let (r_min, z_min, nr_f, nz_f) = (
            layout.r_axis.min,
            layout.z_axis.min,
            layout.r_axis.cells as f64,
            layout.z_axis.cells as f64,
        );
        let mut acc = Acc::new(layout.n_cells, &layout.voxels);
        let mut q = vec![0.0; dof];
        let mut q4 = [wide::f64x4::ZERO; 4];
        let mut st = vec![0u64; dof];
        for c in chunks {
            if stopped.load(Ordering::Relaxed) {
                break;
            }
            let start = c * CHUNK;
            let end = (start + CHUNK).min(samples);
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
    }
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
