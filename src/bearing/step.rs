//! One time step: Newton on the whole system inside the active-set loop, inside step cutting.

use super::{Bearing, StepError, StepReport};
use crate::model::{ContactModes, Discretisation, NodeVar, OldLevel, ShellVar, StepInputs};
use crate::numerics::newton::{self, Convergence, NewtonOutcome, NewtonSystem};
use crate::numerics::{BorderedError, BorderedSystem};

/// Scratch space of a step, kept between steps to avoid allocating.
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    system: BorderedSystem,
    residual: Vec<f64>,
    update: Vec<f64>,
    trial: Vec<f64>,
}

impl Workspace {
    pub(super) fn new(disc: &Discretisation) -> Self {
        let n = disc.layout.len();
        Workspace {
            system: disc.new_system(),
            residual: vec![0.0; n],
            update: vec![0.0; n],
            trial: vec![0.0; n],
        }
    }
}

/// Why one attempt at a step failed.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Failure {
    Newton {
        dt: f64,
        iterations: usize,
        reason: String,
    },
    Infeasible {
        dt: f64,
    },
    Film {
        shell: usize,
        x: f64,
    },
}

impl Failure {
    pub(super) fn into_error(self, time: f64) -> StepError {
        match self {
            Failure::Newton {
                dt,
                iterations,
                reason,
            } => StepError::NewtonFailed {
                time,
                dt,
                iterations,
                reason,
            },
            Failure::Infeasible { dt } => StepError::NoFeasibleContacts { time, dt },
            Failure::Film { shell, x } => StepError::FilmCollapsed { time, shell, x },
        }
    }
}

/// Why a Newton direction could not be computed.
#[derive(Debug, Clone, PartialEq)]
enum DirectionError {
    /// An iterate with h ≤ 0 at (shell, node).
    Film(usize, usize),
    /// An iterate with p ≤ 0 at (shell, node).
    Pressure(usize, usize),
    Linear(BorderedError),
}

/// The system of one step with fixed contact modes, for [`newton::solve`].
struct StepProblem<'a> {
    disc: &'a Discretisation,
    old: &'a OldLevel,
    inputs: &'a StepInputs,
    modes: &'a ContactModes,
    system: &'a mut BorderedSystem,
    residual: &'a mut Vec<f64>,
}

impl NewtonSystem for StepProblem<'_> {
    type Error = DirectionError;

    fn direction(&mut self, x: &[f64], dx: &mut [f64]) -> Result<(), DirectionError> {
        let l = &self.disc.layout;
        for shell in 0..l.shells {
            for j in 0..l.nodes {
                if not_positive(x[l.mesh(shell, j, NodeVar::Film)]) {
                    return Err(DirectionError::Film(shell, j));
                }
                if not_positive(x[l.mesh(shell, j, NodeVar::Pressure)]) {
                    return Err(DirectionError::Pressure(shell, j));
                }
            }
        }
        self.disc
            .residual(x, self.old, self.inputs, self.modes, self.residual);
        for (d, r) in dx.iter_mut().zip(self.residual.iter()) {
            *d = -r;
        }
        self.disc.jacobian(x, self.inputs, self.modes, self.system);
        self.system.factor().map_err(DirectionError::Linear)?;
        self.system.solve(dx).map_err(DirectionError::Linear)
    }
}

/// True for v ≤ 0 and for NaN.
fn not_positive(v: f64) -> bool {
    v.is_nan() || v <= 0.0
}

impl Bearing {
    /// Steps by `dt`, halving on failure down to `max_step_cuts` levels.
    pub(super) fn attempt(
        &mut self,
        dt: f64,
        depth: usize,
        report: &mut StepReport,
    ) -> Result<(), Failure> {
        match self.try_step(dt, report) {
            Ok(()) => Ok(()),
            Err(_) if depth < self.disc.params.solver.max_step_cuts => {
                report.step_cuts += 1;
                self.attempt(0.5 * dt, depth + 1, report)?;
                self.attempt(0.5 * dt, depth + 1, report)
            }
            Err(failure) => Err(failure),
        }
    }

    /// One step of `dt` with the active-set loop; the state changes only on success.
    fn try_step(&mut self, dt: f64, report: &mut StepReport) -> Result<(), Failure> {
        let controls = self.disc.params.solver.clone();
        let inputs = StepInputs {
            dt,
            bearing_number: self.disc.params.bearing_number,
            load: self.disc.params.load,
        };
        let old = self.disc.old_level(&self.state, inputs.bearing_number);
        let convergence = Convergence {
            tolerance: controls.newton_tolerance,
            max_iterations: controls.max_newton_iterations,
        };
        let mut modes = self.modes.clone();
        let mut tried = vec![modes.clone()];
        for _ in 0..controls.max_active_set_passes {
            report.active_set_passes += 1;
            let Workspace {
                system,
                residual,
                update,
                trial,
            } = &mut self.work;
            trial.copy_from_slice(&self.state);
            let mut problem = StepProblem {
                disc: &self.disc,
                old: &old,
                inputs: &inputs,
                modes: &modes,
                system,
                residual,
            };
            let outcome = newton::solve(&mut problem, trial, update, &convergence);
            report.newton_iterations += outcome.iterations();
            match outcome {
                NewtonOutcome::Converged { .. } => {}
                NewtonOutcome::Failed {
                    error: DirectionError::Film(shell, j),
                    ..
                } => {
                    return Err(Failure::Film {
                        shell,
                        x: self.disc.mesh.nodes[j],
                    });
                }
                other => {
                    return Err(Failure::Newton {
                        dt,
                        iterations: other.iterations(),
                        reason: describe(&other, &self.disc),
                    });
                }
            }
            if !switch_infeasible(&self.disc, trial, controls.contact_tolerance, &mut modes) {
                let changes = modes.changes_from(&self.modes);
                std::mem::swap(&mut self.state, trial);
                self.modes = modes;
                self.time += dt;
                self.steps += 1;
                self.contact_changes += changes as u64;
                report.contact_changes += changes;
                return Ok(());
            }
            if tried.contains(&modes) {
                break;
            }
            tried.push(modes.clone());
        }
        Err(Failure::Infeasible { dt })
    }
}

/// The paper's active-set rule: a closed contact with a negative force opens, an open one
/// with a negative gap closes. Returns whether any mode changed.
fn switch_infeasible(
    disc: &Discretisation,
    x: &[f64],
    tolerance: f64,
    modes: &mut ContactModes,
) -> bool {
    let l = &disc.layout;
    let mut changed = false;
    for shell in 0..l.shells {
        let v = |var| x[l.shell(shell, var)];
        let pairs = [
            (
                &mut modes.spring[shell],
                v(ShellVar::F1),
                v(ShellVar::SpringGap),
            ),
            (
                &mut modes.shell[shell],
                v(ShellVar::F3),
                v(ShellVar::ShellGap),
            ),
        ];
        for (closed, force, gap) in pairs {
            if (*closed && force < -tolerance) || (!*closed && gap < -tolerance) {
                *closed = !*closed;
                changed = true;
            }
        }
    }
    changed
}

fn describe(outcome: &NewtonOutcome<DirectionError>, disc: &Discretisation) -> String {
    match outcome {
        NewtonOutcome::Converged { .. } => "converged".into(),
        NewtonOutcome::Diverged { update, .. } => format!("diverged (scaled update {update:e})"),
        NewtonOutcome::MaxIterations { update, .. } => {
            format!("no convergence within the iteration bound (scaled update {update:e})")
        }
        NewtonOutcome::Failed { error, .. } => match error {
            DirectionError::Film(shell, j) => format!(
                "film thickness not positive on shell {} at x = {}",
                shell + 1,
                disc.mesh.nodes[*j]
            ),
            DirectionError::Pressure(shell, j) => format!(
                "pressure not positive on shell {} at x = {}",
                shell + 1,
                disc.mesh.nodes[*j]
            ),
            DirectionError::Linear(e) => format!("linear solve failed: {e}"),
        },
    }
}
