//! The dexterity map: per section cell, reachability with the required approach and
//! the manipulability there.
use rayon::prelude::*;

use super::grid::{Estimate, GridAxis, OccupancyGrid};
use super::reach::{ApproachRequirement, ReachChecker, Reachability};
use super::sample::WorkspaceMap;
use crate::kinematics::KinematicsData;
use crate::model::Model;

/// Tuning of [`compute_dexterity`].
#[derive(Debug, Clone, PartialEq)]
pub struct DexterityOptions {
    /// Cells of the dexterity map along the section's height (the r axis gets the same
    /// cell size). Each occupied cell centre costs one reachability decision.
    pub cells: usize,
    /// The required approach.
    pub requirement: ApproachRequirement,
}

impl Default for DexterityOptions {
    fn default() -> Self {
        Self {
            cells: 128,
            requirement: ApproachRequirement::default(),
        }
    }
}

/// The dexterity map over the section's extent.
#[derive(Debug, Clone)]
pub struct DexterityMap {
    /// Cells whose centre is reachable with the required approach inside the limits.
    pub approach: OccupancyGrid,
    /// Yoshikawa manipulability (position rows, m^min(3,n)) at the best in-limit solution
    /// with the required approach, per cell (same indexing as `approach`; 0 elsewhere).
    pub manipulability: Vec<f64>,
    /// Whether the closed form decided the cells (exact per cell centre) or the numeric IK.
    pub analytic: bool,
}

impl DexterityMap {
    /// Area reachable with the required approach (m^2) with its error bound: cells are
    /// decided at their centre, so `value` is the cell count and the bound half the
    /// boundary plus frontier cells.
    pub fn approach_area(&self) -> Estimate {
        let a = self.approach.area();
        let value = a.occupied as f64 * a.cell_measure;
        Estimate {
            value,
            error_bound: 0.5 * (a.boundary + a.frontier) as f64 * a.cell_measure,
            ..a
        }
    }
    /// Largest manipulability in the map.
    pub fn max_manipulability(&self) -> f64 {
        self.manipulability.iter().copied().fold(0.0, f64::max)
    }
}

/// Decides, for each cell of a grid over the section's extent whose centre lies in an
/// occupied section cell, whether the gripper reaches the centre (in the canonical plane
/// of [`super::SectionFrame`]) with the required approach inside the limits, and the
/// manipulability there. Parallel over rows, one [`KinematicsData`] per task.
pub fn compute_dexterity(
    model: &Model,
    map: &WorkspaceMap,
    options: &DexterityOptions,
) -> DexterityMap {
    let s = &map.section;
    let cell = (s.z.max() - s.z.min) / options.cells.max(4) as f64;
    let r_axis = GridAxis::covering(s.r.min, s.r.max(), cell);
    let z_axis = GridAxis::covering(s.z.min, s.z.max(), cell);
    let checker = ReachChecker::new(model, options.requirement);
    let rows: Vec<(Vec<bool>, Vec<f64>)> = (0..z_axis.cells)
        .into_par_iter()
        .map_init(
            || KinematicsData::new(model),
            |data, iz| {
                let z = z_axis.center(iz);
                let mut ok = vec![false; r_axis.cells];
                let mut m = vec![0.0; r_axis.cells];
                for ir in 0..r_axis.cells {
                    let r = r_axis.center(ir);
                    if !s.contains(r, z) {
                        continue;
                    }
                    let p = map.frame.world_point(r, z);
                    if let Reachability::Reachable { manipulability } =
                        checker.check(data, p, None, true)
                    {
                        ok[ir] = true;
                        m[ir] = manipulability;
                    }
                }
                (ok, m)
            },
        )
        .collect();
    let mut cells = Vec::with_capacity(r_axis.cells * z_axis.cells);
    let mut manipulability = Vec::with_capacity(cells.capacity());
    for (ok, m) in rows {
        cells.extend(ok);
        manipulability.extend(m);
    }
    DexterityMap {
        approach: OccupancyGrid::from_cells(r_axis, z_axis, s.mirror_r_min, cells),
        manipulability,
        analytic: checker.is_analytic(),
    }
}
