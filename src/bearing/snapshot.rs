//! The complete state of a [`Bearing`] as bytes, for FMU state serialisation.
//!
//! Layout (little endian): magic `SHBR`, version (u32), payload length (u64), payload,
//! FNV-1a 64-bit checksum of everything before it. The payload holds every parameter, the
//! time, counters, contact modes, the last step report and the solution vector, so a state
//! restored in another process steps on bit for bit like the original.

use super::History;
use super::step::Linearisation;
use super::{Bearing, StepReport};
use crate::model::{ContactModes, LinearSolver, Parameters, SolverControls, StepInputs};
use std::fmt;

const MAGIC: &[u8; 4] = b"SHBR";
const VERSION: u32 = 1;

/// A serialized state that cannot be restored.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    /// Shorter than its header or its declared length, or longer.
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
    /// The state is for a bearing of other dimensions, or its parameters are invalid.
    Mismatch(String),
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::Truncated => write!(f, "bearing state has the wrong length"),
            StateError::NotAState => write!(f, "not a bearing state (bad magic bytes)"),
            StateError::Version { found } => write!(
                f,
                "bearing state version {found} is not supported (expected {VERSION})"
            ),
            StateError::Corrupted => write!(f, "bearing state checksum mismatch: corrupted"),
            StateError::Mismatch(why) => write!(f, "bearing state does not fit: {why}"),
        }
    }
}

impl std::error::Error for StateError {}

/// FNV-1a, 64 bit.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &b| {
        (hash ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

struct Writer(Vec<u8>);

impl Writer {
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn bools(&mut self, v: &[bool]) {
        self.u64(v.len() as u64);
        self.0.extend(v.iter().map(|&b| u8::from(b)));
    }
    fn vector(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        for &x in v {
            self.f64(x);
        }
    }
    fn flag(&mut self, on: bool) {
        self.0.push(u8::from(on));
    }
    fn modes(&mut self, modes: &ContactModes) {
        self.bools(&modes.spring);
        self.bools(&modes.shell);
    }
}

struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], StateError> {
        if self.0.len() < n {
            return Err(StateError::Truncated);
        }
        let (head, tail) = self.0.split_at(n);
        self.0 = tail;
        Ok(head)
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn usize(&mut self) -> Result<usize, StateError> {
        usize::try_from(self.u64()?).map_err(|_| StateError::Mismatch("count too large".into()))
    }
    fn bools(&mut self, expected: usize) -> Result<Vec<bool>, StateError> {
        let n = self.usize()?;
        if n != expected {
            return Err(StateError::Mismatch(format!(
                "{n} contact modes for {expected} shells"
            )));
        }
        self.take(n)?
            .iter()
            .map(|&b| match b {
                0 => Ok(false),
                1 => Ok(true),
                _ => Err(StateError::Mismatch("contact mode not 0 or 1".into())),
            })
            .collect()
    }
    /// A vector that must have `expected` entries, all finite.
    fn vector(&mut self, expected: usize) -> Result<Vec<f64>, StateError> {
        let n = self.usize()?;
        if n != expected {
            return Err(StateError::Mismatch(format!(
                "{n} unknowns where the parameters give {expected}"
            )));
        }
        let v = (0..n)
            .map(|_| self.f64())
            .collect::<Result<Vec<f64>, _>>()?;
        if v.iter().any(|x| !x.is_finite()) {
            return Err(StateError::Mismatch(
                "non-finite values in the state".into(),
            ));
        }
        Ok(v)
    }
    fn flag(&mut self) -> Result<bool, StateError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(StateError::Mismatch("flag not 0 or 1".into())),
        }
    }
    fn modes(&mut self, shells: usize) -> Result<ContactModes, StateError> {
        Ok(ContactModes {
            spring: self.bools(shells)?,
            shell: self.bools(shells)?,
        })
    }
}

fn write_parameters(w: &mut Writer, p: &Parameters) {
    w.u64(p.shells as u64);
    w.u64(p.intervals as u64);
    for v in [
        p.bearing_number,
        p.squeeze_number,
        p.journal_coefficient,
        p.flexural_rigidity,
        p.curvature,
        p.shell_length,
        p.spring_stiffness,
        p.step_height,
        p.mean_clearance,
        p.first_pivot_angle,
        p.alpha_over_beta,
        p.gamma_fraction,
        p.shell_arc.unwrap_or(f64::NAN),
        p.load[0],
        p.load[1],
        p.time_step,
        p.implicitness,
        p.initial_position[0],
        p.initial_position[1],
        p.initial_velocity[0],
        p.initial_velocity[1],
        p.mesh_grading,
        p.solver.newton_tolerance,
        p.solver.contact_tolerance,
        p.solver.steady_velocity,
        p.solver.max_contraction,
    ] {
        w.f64(v);
    }
    w.flag(p.solver.reuse_jacobian);
    w.flag(p.solver.linear_solver == LinearSolver::Dense);
    for v in [
        p.solver.max_newton_iterations,
        p.solver.max_active_set_passes,
        p.solver.max_step_cuts,
    ] {
        w.u64(v as u64);
    }
}

fn read_parameters(r: &mut Reader) -> Result<Parameters, StateError> {
    let shells = r.usize()?;
    let intervals = r.usize()?;
    let mut f = [0.0; 26];
    for v in &mut f {
        *v = r.f64()?;
    }
    let (reuse_jacobian, dense) = (r.flag()?, r.flag()?);
    let (max_newton_iterations, max_active_set_passes, max_step_cuts) =
        (r.usize()?, r.usize()?, r.usize()?);
    Ok(Parameters {
        shells,
        intervals,
        bearing_number: f[0],
        squeeze_number: f[1],
        journal_coefficient: f[2],
        flexural_rigidity: f[3],
        curvature: f[4],
        shell_length: f[5],
        spring_stiffness: f[6],
        step_height: f[7],
        mean_clearance: f[8],
        first_pivot_angle: f[9],
        alpha_over_beta: f[10],
        gamma_fraction: f[11],
        shell_arc: if f[12].is_nan() { None } else { Some(f[12]) },
        load: [f[13], f[14]],
        time_step: f[15],
        implicitness: f[16],
        initial_position: [f[17], f[18]],
        initial_velocity: [f[19], f[20]],
        mesh_grading: f[21],
        solver: SolverControls {
            newton_tolerance: f[22],
            contact_tolerance: f[23],
            steady_velocity: f[24],
            max_contraction: f[25],
            reuse_jacobian,
            linear_solver: if dense {
                LinearSolver::Dense
            } else {
                LinearSolver::BandedSchur
            },
            max_newton_iterations,
            max_active_set_passes,
            max_step_cuts,
        },
    })
}

impl Bearing {
    /// The complete state as bytes (parameters included), with a version and a checksum.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer(Vec::with_capacity(64 + 8 * self.state.len()));
        write_parameters(&mut w, &self.disc.params);
        w.f64(self.time);
        w.u64(self.steps);
        w.u64(self.contact_changes);
        w.f64(self.last.dt);
        for v in [
            self.last.newton_iterations,
            self.last.linearisations,
            self.last.active_set_passes,
            self.last.step_cuts,
            self.last.contact_changes,
        ] {
            w.u64(v as u64);
        }
        w.modes(&self.modes);
        w.vector(&self.state);
        // The predictor's history and the point the carried-over Jacobian was formed at:
        // the next step depends on both.
        w.flag(self.history.is_some());
        if let Some(history) = &self.history {
            w.f64(history.dt);
            w.vector(&history.state);
        }
        w.flag(self.linearisation.is_some());
        if let Some(lin) = &self.linearisation {
            w.f64(lin.inputs.dt);
            w.f64(lin.inputs.bearing_number);
            w.f64(lin.inputs.load[0]);
            w.f64(lin.inputs.load[1]);
            w.modes(&lin.modes);
            w.vector(&lin.point);
        }
        let payload = w.0;
        let mut out = Vec::with_capacity(payload.len() + 24);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        let sum = checksum(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// A bearing restored from [`Bearing::to_bytes`]; stepping it reproduces the original
    /// bit for bit. Never panics, whatever the bytes.
    pub fn from_bytes(bytes: &[u8]) -> Result<Bearing, StateError> {
        if bytes.len() < 24 {
            return Err(if bytes.len() >= 4 && &bytes[..4] != MAGIC {
                StateError::NotAState
            } else {
                StateError::Truncated
            });
        }
        if &bytes[..4] != MAGIC {
            return Err(StateError::NotAState);
        }
        let version = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
        if version != VERSION {
            return Err(StateError::Version { found: version });
        }
        let declared = u64::from_le_bytes(bytes[8..16].try_into().expect("8 bytes"));
        if declared != (bytes.len() - 24) as u64 {
            return Err(StateError::Truncated);
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if checksum(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(StateError::Corrupted);
        }
        let mut r = Reader(&body[16..]);
        let params = read_parameters(&mut r)?;
        params
            .validate()
            .map_err(|e| StateError::Mismatch(e.to_string()))?;
        let mut bearing = Bearing::new(params).map_err(|e| StateError::Mismatch(e.to_string()))?;
        bearing.time = r.f64()?;
        bearing.steps = r.u64()?;
        bearing.contact_changes = r.u64()?;
        bearing.last = StepReport {
            dt: r.f64()?,
            newton_iterations: r.usize()?,
            linearisations: r.usize()?,
            active_set_passes: r.usize()?,
            step_cuts: r.usize()?,
            contact_changes: r.usize()?,
        };
        let (shells, n) = (bearing.shells(), bearing.state.len());
        bearing.modes = r.modes(shells)?;
        bearing.state = r.vector(n)?;
        bearing.history = if r.flag()? {
            let dt = r.f64()?;
            Some(History {
                dt,
                state: r.vector(n)?,
            })
        } else {
            None
        };
        bearing.linearisation = if r.flag()? {
            let inputs = StepInputs {
                dt: r.f64()?,
                bearing_number: r.f64()?,
                load: [r.f64()?, r.f64()?],
            };
            Some(Linearisation {
                inputs,
                modes: r.modes(shells)?,
                point: r.vector(n)?,
            })
        } else {
            None
        };
        if !r.0.is_empty() {
            return Err(StateError::Truncated);
        }
        if !bearing.time.is_finite() {
            return Err(StateError::Mismatch("non-finite time".into()));
        }
        // Form the carried-over factorisation again, exactly as the original had it.
        bearing.refactor();
        Ok(bearing)
    }
}
