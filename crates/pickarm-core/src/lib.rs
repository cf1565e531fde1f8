//! # pickarm-core
//!
//! The embeddable core of pickarm, a toolkit for the kinematic design and virtual
//! prototyping of fruit- and vegetable-picking robot arms.
//!
//! The pipeline reads from the module tree, in the order the seed paper runs it:
//!
//! * [`model`]: model files (TOML with declared units) parsed into a spec, checked and
//!   compiled into an immutable [`model::Model`] in SI units (m, rad, kg, s).
//! * [`kinematics`]: forward kinematics, geometric Jacobians, manipulability, analytic
//!   inverse kinematics for the waist-shoulder-elbow-wrist family and numeric inverse
//!   kinematics for any chain. Scratch lives in [`kinematics::KinematicsData`].
//! * [`expr`]: the ADAMS function-expression language used to drive joints.
//! * [`spatial`]: rigid transforms, roll-pitch-yaw, a fast `sin_cos`.
//!
//! Algorithms are free functions over `(&Model, &mut Data, inputs)`, named for what
//! they compute, after MuJoCo and Pinocchio.
#![warn(missing_docs)]

pub mod expr;
pub mod kinematics;
pub mod model;
pub mod rng;
pub mod spatial;
