//! Workspace analysis: what the gripper can reach, and how well it covers a crop's
//! required zone.
//!
//! * [`compute_workspace`] samples the joint space within the limits with a seeded
//!   low-discrepancy sequence ([`JointSampler`], Roberts' R_d), in parallel, into a
//!   [`WorkspaceMap`]: the vertical cross-section through the waist axis as an
//!   occupancy map over `(r, z)` ([`OccupancyGrid`], boundary and area), 3-D voxels
//!   ([`VoxelGrid`], volume), bounding box and reach. Estimates carry their resolution
//!   and an error bound ([`Estimate`]).
//! * [`compute_dexterity`] decides per section cell whether the gripper gets there with
//!   the required approach ([`ApproachRequirement`]) inside the limits, exactly with the
//!   closed-form IK where a closed form applies and numerically otherwise: the one
//!   reachability decision of `solve_ik` ([`ReachChecker`]), with Yoshikawa's
//!   manipulability.
//! * Zone files ([`load_zone`], [`Zone`]) give a crop's required space;
//!   [`compute_coverage`] reports the fraction reached and why the rest is not.
//!
//! Everything inside is SI (m, rad); units are converted when zone files are read.
//!
//! ```
//! use pickarm_core::workspace::{WorkspaceOptions, compute_workspace};
//! let model = pickarm_core::model::builtin_model("eggplant").unwrap();
//! let options = WorkspaceOptions { samples: 20_000, voxel_cells: 0, section_cells: 64, ..Default::default() };
//! let map = compute_workspace(&model, &options).unwrap();
//! assert!(map.reach > 0.87 && map.reach <= 0.88 + 1e-9);
//! ```

mod analysis_text;
mod analyze;
mod coverage;
mod coverage_text;
mod dexterity;
mod error;
mod grid;
mod reach;
mod report;
mod sample;
mod section;
mod sequence;
mod zone;
mod zone_file;
mod zone_points;
mod zone_table;

pub use analyze::{WorkspaceAnalysis, WorkspaceRequest, analyze_workspace};
pub use coverage::{
    CheckPoint, CoverageReport, UncoveredPart, UnreachedPoint, compute_coverage, coverage_fraction,
    zone_check_points, zone_requirement,
};
pub use coverage_text::{uncovered_lines, uncovered_text};
pub use dexterity::{DexterityMap, DexterityOptions, compute_dexterity};
pub use error::WorkspaceError;
pub use grid::{Estimate, GridAxis, OccupancyGrid, VoxelGrid};
pub use reach::{
    ANY_PITCH_STEP, Approach, ApproachRequirement, PITCH_STEP, ReachChecker, Reachability,
    UnreachableReason, position_manipulability, reach_request,
};
pub use report::{
    BoundingBox, CoverageSummary, DexteritySummary, EstimateReport, UncoveredSummary,
    UnreachedPointSummary, WorkspaceEstimates, WorkspaceReport,
};
pub use sample::{
    WorkspaceMap, WorkspaceOptions, compute_workspace, compute_workspace_with_progress, point_cloud,
};
pub use section::{SectionFrame, SectionKind};
pub use sequence::JointSampler;
pub use zone::{Zone, ZonePoint, ZoneShape};
pub use zone_file::{
    BUILTIN_ZONES, builtin_zone_source, load_zone, load_zone_file, parse_zone_str,
};
pub(crate) use zone_table::{ZoneSpec, compile_zone};
