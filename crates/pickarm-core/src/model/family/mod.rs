//! The closed-form families an arm may belong to, as data: classified once when a model
//! is compiled (from the joint axes, never from names or D-H rows) and stored in the
//! [`Model`](super::Model); the inverse-kinematics solvers in `kinematics::ik` read them.

mod arm;
mod held;
mod six;

pub use arm::{ArmGeometry, FAMILY_TOLERANCE};
pub(crate) use held::locked_chain;
pub use held::{HELD_SAMPLES, LockedJoint, RedundantJoint};
pub(crate) use six::distance_to_line;
pub use six::{SIX_TOLERANCE, SixFamily, SixGeometry};
