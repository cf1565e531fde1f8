//! The one shape vocabulary of pickarm: the solids that a model's bodies, a mechanism's
//! parts, a picking scene and the drawn scene are made of.
//!
//! A [`Shape`] is placed in the frame its holder names: a model's [`Visual`] holds it in
//! the visual's own frame (centred there, as URDF has it), a mechanism part in world
//! coordinates at the declared positions, a drawn scene body in the body frame.
//! [`Shape::transformed`] is the change of frame; a visual's centred primitive is placed
//! by [`Visual::shape_in`], which keeps the numbers of the visual's frame as they are.
//! Cylinders keep their two end-face centres, which is what mechanism files give and
//! what masses, floor checks and drawing are computed from.
//!
//! [`Visual`]: crate::model::Visual
//! [`Visual::shape_in`]: crate::model::Visual::shape_in

mod mass;
mod solid;

pub use mass::MassProperties;
pub use solid::{Shape, TriangleMesh, mirrors};
