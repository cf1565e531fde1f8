//! URDF import: a URDF file's chain from a base link to a tip link, as a [`Model`].
//!
//! Fixed joints are merged into the placements of the movable joints after them (or
//! into the tool); `continuous` joints are revolute joints without limits; `<limit>`
//! gives the range, `velocity` and `effort`. Mimic, floating and planar joints on the
//! chain are errors naming the joint; joints off the chain (fingers) are held at 0 and
//! ride with their bodies, with a warning. Every body (the links rigidly attached behind
//! one movable joint) carries the merged `<inertial>` (parallel-axis theorem) and the
//! visuals and collisions; STL meshes are loaded when found (`package://` against the
//! package paths, relative names against the URDF's folder), other meshes are drawn as
//! stand-ins with one warning. Lengths are metres, angles radians.
//!
//! Read but not used: `<dynamics>`, `<calibration>`, `<safety_controller>`,
//! `<transmission>`, `<gazebo>`, collision materials.

mod chain;
pub(crate) mod load;
mod mesh;
pub(crate) mod options;
pub(crate) mod parse;
mod reader;

pub use load::{load_urdf_file, load_urdf_str};
pub use mesh::{MAX_MESH_BYTES, parse_stl, read_stl, resolve_mesh};
pub use options::UrdfOptions;
