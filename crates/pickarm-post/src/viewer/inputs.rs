//! What the report gives the viewer besides the run itself: the workspace section and
//! the picking run's plants, fruit and bins, in pickarm's Z-up world (SI).
use nalgebra::Vector3;
use pickarm_core::workspace::{OccupancyGrid, SectionFrame};
use serde::Serialize;

/// One plant of a picking run: a vertical stem (world, Z-up, m).
#[derive(Debug, Clone, PartialEq)]
pub struct PlantView {
    /// Foot of the stem.
    pub base: Vector3<f64>,
    /// Stem height.
    pub height: f64,
    /// Stem radius.
    pub radius: f64,
}

/// What became of a fruit in a picking run. Serializes as the contract's name
/// (`"picked"`, `"unreachable"`, `"skipped"`, `"reachable"`), which the viewer colours by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FruitOutcome {
    /// Picked (give [`FruitView::picked_at`]).
    Picked,
    /// Not picked: out of reach, outside the limits, no approach.
    Unreachable,
    /// Not picked for another reason (collision, not visited, ...).
    Skipped,
    /// A required zone point the arm reaches (no picking run: the study's zone).
    Reachable,
}

/// One fruit of a picking run (world, Z-up, m; times in s of the run's timeline).
#[derive(Debug, Clone, PartialEq)]
pub struct FruitView {
    /// Fruit id (from the scenario).
    pub id: String,
    /// Centre.
    pub position: Vector3<f64>,
    /// Radius.
    pub radius: f64,
    /// When the gripper closes on it (it disappears from then on), if picked.
    pub picked_at: Option<f64>,
    /// The outcome.
    pub outcome: FruitOutcome,
}

/// A drop bin (world, Z-up, m).
#[derive(Debug, Clone, PartialEq)]
pub struct BinView {
    /// Centre of the box.
    pub center: Vector3<f64>,
    /// Full extents along world x, y, z.
    pub size: Vector3<f64>,
}

/// The picking part of a viewer scene: what a picking run (`pickarm_core::pick`) shows
/// besides the arm. The arm's motion is the run's own simulation, given to
/// [`super::viewer_scene`] as `mech` and `results`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PickingView {
    /// Plants (stems).
    pub plants: Vec<PlantView>,
    /// Fruit.
    pub fruits: Vec<FruitView>,
    /// Bins.
    pub bins: Vec<BinView>,
    /// Drawing colour (sRGB) of picked and reached fruit: the crop's; `None` for the
    /// generic crop's. Fruit not picked or not reached are dark grey.
    pub fruit_color: Option<[u8; 3]>,
}

/// The workspace section to draw: the section plane and its occupied cells.
#[derive(Debug, Clone, Copy)]
pub struct WorkspaceView<'a> {
    /// The section plane (from the workspace map).
    pub frame: &'a SectionFrame,
    /// The occupied cells over `(r, z)`.
    pub section: &'a OccupancyGrid,
}

/// What [`super::viewer_scene`] shows besides the run itself.
#[derive(Debug, Clone, Default)]
pub struct ViewerInputs<'a> {
    /// The workspace section, if computed.
    pub workspace: Option<WorkspaceView<'a>>,
    /// The picking run's plants, fruit and bins, if the run is a picking run.
    pub picking: Option<&'a PickingView>,
}
