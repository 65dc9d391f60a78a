//! # ShellBearing
//!
//! A dynamic simulation of the conforming shell gas journal bearing, after "A dynamic
//! simulation of the conforming shell gas journal bearing" (the paper in `shared/seed`).
//!
//! Module map (data flows one way):
//! - [`model`]: parameters, geometry, mesh and the discretised equations of the paper.
//! - [`numerics`]: banded LU, the bordered Schur-complement solve, Newton's method.
//! - [`bearing`]: [`Bearing`], the time-stepping bearing.
//! - [`fmi2`]: the FMI 2.0 Co-Simulation interface over the C ABI.

#![warn(missing_docs)]

pub mod bearing;
pub mod fmi2;
pub mod model;
pub mod numerics;

pub use bearing::{
    Bearing, MinFilm, Shaft, ShellForces, ShellView, StateError, StepError, StepReport,
};
pub use model::{ParameterError, Parameters};
