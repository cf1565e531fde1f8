//! Model files: parse (TOML with declared units) -> spec -> check -> compiled [`Model`].
//!
//! A model file is read once into a [`ModelSpec`] that mirrors the file, in the file's
//! units and with source spans; [`compile`] checks it and converts it to SI into an
//! immutable [`Model`]. Errors name the file, line and column ([`ModelError`]).
//!
//! ```
//! let model = pickarm_core::model::builtin_model("eggplant").unwrap();
//! assert_eq!(model.dof(), 4);
//! ```

mod builtin;
mod compile;
mod error;
mod mechanism_spec;
mod robot;
mod spec;
mod units;

pub use builtin::{BUILTIN_NAMES, builtin_model, builtin_source};
pub(crate) use compile::compile_units;
pub use compile::{compile, load_model, load_model_file, load_model_str, parse_spec};
pub(crate) use error::Locator;
pub use error::{ModelError, SourcePos};
pub use mechanism_spec::{
    BoxSpec, CylinderSpec, GeometrySpec, MarkerSpec, MechanismJointSpec, MechanismSpec, MotionSpec,
    PartSpec, SimulationSpec,
};
pub(crate) use robot::Twist;
pub use robot::{Convention, Joint, JointKind, Model};
pub use spec::{FrameSpec, LinkSpec, ModelSpec, RobotSpec, UnitsSpec};
pub use units::{AngleUnit, DisplayUnits, LengthUnit};
