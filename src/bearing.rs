//! The time-stepping bearing: [`Bearing`] owns the state and advances it.
//!
//! API contract (bodies land with the solver).

use crate::model::{Geometry, Mesh, ParameterError, Parameters};

/// Position and velocity of the shaft centre (dimensionless: position in units of c, time in
/// units of 1/ν).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Shaft {
    /// x_S, perpendicular to the load line.
    pub x: f64,
    /// y_S, along the load line.
    pub y: f64,
    /// u_S = dx_S/dt.
    pub u: f64,
    /// v_S = dy_S/dt.
    pub v: f64,
}

/// The forces f₀..f₃ of one shell (per unit axial length, in units of p_a B).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShellForces {
    /// f₀, on the leading edge (eq. (11)).
    pub f0: f64,
    /// f₁, spring i's leading arm on shell i.
    pub f1: f64,
    /// f₂, spring i's trailing arm on shell i−1.
    pub f2: f64,
    /// f₃, shell i−1 on shell i at the overlap.
    pub f3: f64,
}

/// The thinnest film and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinFilm {
    /// h, in units of c.
    pub value: f64,
    /// Shell index, from 0.
    pub shell: usize,
    /// Arclength on that shell.
    pub x: f64,
    /// θ there (radians, not reduced to [0, 2π)).
    pub angle: f64,
}

/// What one accepted step took.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// The step taken (dimensionless time).
    pub dt: f64,
    /// Newton iterations spent, over all active-set passes and step cuts.
    pub newton_iterations: usize,
    /// Active-set passes (1 when the contact modes of the last step held).
    pub active_set_passes: usize,
    /// How many times the step was halved.
    pub step_cuts: usize,
    /// Contact modes that differ from those at the start of the step.
    pub contact_changes: usize,
}

/// Why a step could not be completed. The bearing keeps the state of its last accepted step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The requested step is not a finite positive number.
    InvalidStep {
        /// The step asked for.
        dt: f64,
    },
    /// Newton's method did not converge even on the smallest cut step.
    NewtonFailed {
        /// Time at the start of the failed step.
        time: f64,
        /// The smallest step tried.
        dt: f64,
        /// Iterations of the last attempt.
        iterations: usize,
        /// What went wrong in the last attempt.
        reason: String,
    },
    /// The active-set loop found no contact modes satisfying every inequality.
    NoFeasibleContacts {
        /// Time at the start of the failed step.
        time: f64,
        /// The smallest step tried.
        dt: f64,
    },
    /// The film thickness fell to zero or below: the journal touches a shell.
    FilmCollapsed {
        /// Time at the start of the failed step.
        time: f64,
        /// Shell index, from 0.
        shell: usize,
        /// Arclength on that shell.
        x: f64,
    },
}

/// A serialized state that cannot be restored.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    /// Shorter than its header or its declared length.
    Truncated,
    /// Not a bearing state (wrong magic bytes).
    NotAState,
    /// Written by an incompatible version.
    Version {
        /// The version found.
        found: u32,
    },
    /// The checksum does not match: the buffer was altered.
    Corrupted,
    /// The state is for a bearing of other dimensions or parameters.
    Mismatch(String),
}

/// The conforming shell gas bearing, stepping in time.
#[derive(Debug, Clone)]
pub struct Bearing {
    params: Parameters,
    geometry: Geometry,
    mesh: Mesh,
}

/// A read-only view of one shell of a [`Bearing`].
#[derive(Debug, Clone, Copy)]
pub struct ShellView<'a> {
    bearing: &'a Bearing,
    index: usize,
}

impl Bearing {
    /// A bearing in its initial state (MODEL.md §4): shaft at `initial_position` with
    /// `initial_velocity`, p = 1, shells unloaded, every contact closed, every force zero.
    pub fn new(params: Parameters) -> Result<Bearing, ParameterError> {
        todo!("{params:?}")
    }
    /// The parameters it was built from (load and bearing number as last set).
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }
    /// Angles of shells and springs.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// The mesh, the same on every shell.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }
    /// Dimensionless time t.
    pub fn time(&self) -> f64 {
        todo!()
    }
    /// Accepted internal steps since construction.
    pub fn steps(&self) -> u64 {
        todo!()
    }
    /// Sets (l_x, l_y) for the following steps.
    pub fn set_load(&mut self, load: [f64; 2]) -> Result<(), ParameterError> {
        todo!("{load:?}")
    }
    /// Sets Λ for the following steps (Λ = Λ_ref·ω/ω_ref when the speed changes).
    pub fn set_bearing_number(&mut self, bearing_number: f64) -> Result<(), ParameterError> {
        todo!("{bearing_number}")
    }
    /// One step of the parameter `time_step`.
    pub fn step(&mut self) -> Result<StepReport, StepError> {
        todo!()
    }
    /// One step of `dt` (cut internally if Newton or the active set fails).
    pub fn step_by(&mut self, dt: f64) -> Result<StepReport, StepError> {
        todo!("{dt}")
    }
    /// Steps of `time_step` up to `time`, the last one shortened to land on it exactly.
    /// Returns the report of the last step (zero steps if `time` is not ahead).
    pub fn advance_to(&mut self, time: f64) -> Result<StepReport, StepError> {
        todo!("{time}")
    }
    /// Shaft position and velocity.
    pub fn shaft(&self) -> Shaft {
        todo!()
    }
    /// Number of shells N.
    pub fn shells(&self) -> usize {
        self.geometry.shells()
    }
    /// A view of shell `index` (from 0). Panics if `index >= shells()`.
    pub fn shell(&self, index: usize) -> ShellView<'_> {
        assert!(index < self.shells());
        ShellView {
            bearing: self,
            index,
        }
    }
    /// Film force on the journal summed over the shells, Σᵢ ∫(p−1)(sin θ, cos θ)dx.
    pub fn film_force(&self) -> [f64; 2] {
        todo!()
    }
    /// The thinnest film over all shells (at mesh nodes).
    pub fn min_film(&self) -> MinFilm {
        todo!()
    }
    /// Both shaft velocity components below `solver.steady_velocity`, after at least one step.
    pub fn is_steady(&self) -> bool {
        todo!()
    }
    /// Contact-mode changes over all accepted steps.
    pub fn contact_changes(&self) -> u64 {
        todo!()
    }
    /// The report of the last accepted step.
    pub fn last_step(&self) -> StepReport {
        todo!()
    }
    /// The complete state as bytes (parameters included), with a version and a checksum.
    pub fn to_bytes(&self) -> Vec<u8> {
        todo!()
    }
    /// A bearing restored from [`Bearing::to_bytes`]; stepping it reproduces the original
    /// bit for bit.
    pub fn from_bytes(bytes: &[u8]) -> Result<Bearing, StateError> {
        todo!("{bytes:?}")
    }
}

impl ShellView<'_> {
    /// Index from 0.
    pub fn index(&self) -> usize {
        self.index
    }
    /// Pressure p_j at the mesh nodes.
    pub fn pressure(&self) -> Vec<f64> {
        todo!("{}", self.bearing.shells())
    }
    /// Film thickness h_j at the mesh nodes.
    pub fn film(&self) -> Vec<f64> {
        todo!()
    }
    /// Deflection w_j at the mesh nodes.
    pub fn deflection(&self) -> Vec<f64> {
        todo!()
    }
    /// Pressure at arclength x (linear between nodes).
    pub fn pressure_at(&self, x: f64) -> f64 {
        todo!("{x}")
    }
    /// Film thickness at arclength x (linear between nodes).
    pub fn film_at(&self, x: f64) -> f64 {
        todo!("{x}")
    }
    /// θ at arclength x.
    pub fn angle_at(&self, x: f64) -> f64 {
        self.bearing.geometry.angle(self.index, x)
    }
    /// f₀..f₃.
    pub fn forces(&self) -> ShellForces {
        todo!()
    }
    /// φ, the scaled rotation of spring i.
    pub fn rotation(&self) -> f64 {
        todo!()
    }
    /// (ξ_t, η_t), the rigid-body position of the shell.
    pub fn position(&self) -> [f64; 2] {
        todo!()
    }
    /// g₁, the gap between spring i and shell i.
    pub fn spring_gap(&self) -> f64 {
        todo!()
    }
    /// g₃, the gap between shell i and shell i−1.
    pub fn shell_gap(&self) -> f64 {
        todo!()
    }
    /// Spring i touches shell i (g₁ = 0 mode).
    pub fn spring_contact(&self) -> bool {
        todo!()
    }
    /// Shell i touches shell i−1 (g₃ = 0 mode).
    pub fn shell_contact(&self) -> bool {
        todo!()
    }
    /// Film force of this shell on the journal, ∫(p−1)(sin θ, cos θ)dx.
    pub fn film_force(&self) -> [f64; 2] {
        todo!()
    }
    /// The thinnest film on this shell.
    pub fn min_film(&self) -> MinFilm {
        todo!()
    }
}
