//! Building blocks that know nothing of bearings: banded LU with partial pivoting, the
//! bordered (Schur-complement) block solve, and Newton's method.

pub mod banded;
pub mod bordered;
pub mod newton;

pub use banded::{BandLu, BandMatrix, SingularMatrix};
pub use bordered::{Block, BorderRow, BorderedError, BorderedProfile, BorderedSystem, Coupling};
pub use newton::{Convergence, NewtonOutcome, NewtonSystem};
