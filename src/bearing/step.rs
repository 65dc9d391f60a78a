//! One time step: Newton on the whole system inside the active-set loop, inside step cutting.

use super::{Bearing, StepError, StepReport};
use crate::model::condensed::CondensedSystem;
use crate::model::contacts::{ActiveSetLoop, LoopEnd, Rule};
use crate::model::layout::MeshIndex;
use crate::model::{
    ContactModes, Discretisation, LinearSolver, NodeVar, OldLevel, ShaftMode, StepInputs,
    system::StepControl,
};
use crate::numerics::newton::{self, Convergence, NewtonOutcome, NewtonSystem};
use crate::numerics::{BorderedError, BorderedProfile, BorderedSystem};
use nalgebra::{DVector, Dyn, LU};
use std::time::{Duration, Instant};

/// Where the solver's time went, accumulated while profiling is on
/// ([`Bearing::set_profiling`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SolverProfile {
    /// Evaluating residuals.
    pub residual: Duration,
    /// Assembling Jacobians.
    pub jacobian: Duration,
    /// The bordered solve's parts: banded factorisation, banded substitutions, Schur
    /// complement.
    pub bordered: BorderedProfile,
    /// Dense LU factorisations and solves ([`LinearSolver::Dense`] only).
    pub dense: Duration,
}

/// What a factorisation in the workspace was formed from. Enough to form it again exactly,
/// so that a restored state steps on bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Linearisation {
    pub(super) point: Vec<f64>,
    pub(super) inputs: StepInputs,
    pub(super) modes: ContactModes,
    /// Whether the journal's motion was prescribed (the shaft rows differ; their values
    /// do not enter the Jacobian).
    pub(super) prescribed: bool,
}

impl Linearisation {
    /// The shaft mode the factors were formed with (a prescribed motion's values do not
    /// enter the Jacobian).
    pub(super) fn shaft(&self) -> ShaftMode {
        if self.prescribed {
            ShaftMode::held_at([0.0; 2])
        } else {
            ShaftMode::Free
        }
    }
}

/// Scratch space of a step, kept between steps to avoid allocating. Not part of the state,
/// except through [`Bearing::linearisation`], which says what its factors are.
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    /// The step's system with h eliminated (docs/model.md §5.2): what the banded solver
    /// factors and solves.
    system: CondensedSystem,
    /// The whole system, for the dense baseline (`linear_solver` = dense) only.
    whole: Option<BorderedSystem>,
    dense: Option<LU<f64, Dyn, Dyn>>,
    update: Vec<f64>,
    pub(super) trial: Vec<f64>,
    /// The predictor of the step being solved: every pass of the active-set loop starts
    /// from it.
    predicted: Vec<f64>,
    pub(super) old: OldLevel,
    /// The contact modes of the active-set loop, and its storage.
    modes: ContactModes,
    active_set: ActiveSetLoop,
    profile: Option<SolverProfile>,
    /// The storage of a record of a factorisation that is no longer valid, for the next
    /// one: re-forming the Jacobian does not allocate.
    spare: Option<Linearisation>,
    /// The contacts' forces or gaps at the ends of the bracket of a contact change being
    /// located (adaptive steps).
    pub(super) contacts_lo: Vec<f64>,
    pub(super) contacts_hi: Vec<f64>,
}

impl Workspace {
    pub(super) fn new(disc: &Discretisation) -> Self {
        let n = disc.layout.len();
        Workspace {
            system: disc.new_condensed_system(),
            whole: None,
            dense: None,
            update: vec![0.0; n],
            trial: vec![0.0; n],
            predicted: Vec::with_capacity(n),
            old: OldLevel {
                state: Vec::with_capacity(n),
                divergence: Vec::new(),
                force: [0.0; 2],
                axial_rate: Vec::new(),
            },
            modes: ContactModes::all_closed(disc.layout.shells),
            active_set: ActiveSetLoop::default(),
            profile: None,
            spare: Some(Linearisation {
                point: Vec::with_capacity(n),
                inputs: StepInputs {
                    dt: 0.0,
                    bearing_number: 0.0,
                    load: [0.0; 2],
                    tilt: [0.0; 2],
                },
                modes: ContactModes::all_closed(disc.layout.shells),
                prescribed: false,
            }),
            contacts_lo: Vec::with_capacity(2 * disc.layout.shells),
            contacts_hi: Vec::with_capacity(2 * disc.layout.shells),
        }
    }

    pub(super) fn profile(&self) -> Option<SolverProfile> {
        self.profile.map(|mut p| {
            p.bordered = self.system.kept.profile.unwrap_or_default();
            p
        })
    }

    pub(super) fn set_profiling(&mut self, on: bool) {
        self.profile = on.then(SolverProfile::default);
        self.system.kept.profile = on.then(BorderedProfile::default);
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

/// A step solved but not yet taken ([`Bearing::solve_step`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Solved {
    /// Every contact inequality holds at the end of the step.
    Feasible,
    /// A contact's inequality held at the start and fails at the end: the step must end
    /// where it changes.
    Crossing,
}

/// Whether factors formed at step `formed` serve a step `dt`: with fixed steps only the same
/// step (the factors are then exact as before); with adaptive steps a step down to
/// 1/[`REUSE_RATIO`] of it and up to [`LONGER_REUSE`] times it, Newton's contraction test
/// deciding whether they still converge.
fn serves(formed: f64, dt: f64, adaptive: bool) -> bool {
    formed == dt || (adaptive && dt <= LONGER_REUSE * formed && formed <= REUSE_RATIO * dt)
}

/// With adaptive steps Newton stops once its error is below this share of the local error
/// allowed, scaled by the last step's error estimate (so that at rest, where the estimates
/// vanish, the iteration is as tight as `newton_tolerance`): iterating further would refine
/// the solution far below the accuracy of the step.
const NEWTON_SHARE: f64 = 0.1;

/// See [`serves`].
const REUSE_RATIO: f64 = 2.0;

/// See [`serves`]. Factors formed at a shorter step than the one to take seldom serve it:
/// Newton's contraction test renews them, after iterations spent in vain, where factors of
/// a step up to [`REUSE_RATIO`] times longer mostly serve. So a longer step reuses factors
/// only when it is the same step: the margin above 1 admits the last-bit differences of
/// equal steps landing on a time, and a step the controller lengthens of its own accord
/// grows by at least the hold band's 1.5, beyond it.
const LONGER_REUSE: f64 = 1.05;

/// Why a residual or a factorisation could not be computed.
#[derive(Debug, Clone, PartialEq)]
enum SolveError {
    /// An iterate with h ≤ 0 at (shell, node).
    Film(usize, usize),
    /// An iterate with p ≤ 0 at (shell, node).
    Pressure(usize, usize),
    Linear(BorderedError),
}

/// States kept for the predictor besides the current one.
pub(crate) const PREDICTOR_STATES: usize = 2;

/// Whether some |x_i − y_i| / max(1, |x_i|) is at least `threshold` and none is NaN: whether
/// a step moved the state by that much, scaled as Newton's updates are. Without a division
/// and in one pass the compiler vectorises (the comparison is |x_i − y_i| ≥ threshold·max(1,
/// |x_i|)).
fn moved_at_least(x: &[f64], y: &[f64], threshold: f64) -> bool {
    let (mut far, mut nan) = (false, false);
    for (xi, yi) in x.iter().zip(y) {
        let d = (xi - yi).abs();
        nan |= d.is_nan();
        far |= d >= threshold * xi.abs().max(1.0);
    }
    far && !nan
}

/// True for v ≤ 0 and for NaN.
fn not_positive(v: f64) -> bool {
    v.is_nan() || v <= 0.0
}

/// The first (shell, node) where p or h is not positive (anywhere across the width, on the
/// finite film).
fn unphysical(disc: &Discretisation, x: &[f64]) -> Option<SolveError> {
    match disc.layout.long_mesh() {
        Some(ix) => unphysical_with(ix, disc, x),
        None => unphysical_with(&disc.layout, disc, x),
    }
}

/// [`unphysical`] with the mesh indices of `ix`.
fn unphysical_with<I: MeshIndex>(ix: I, disc: &Discretisation, x: &[f64]) -> Option<SolveError> {
    let l = &disc.layout;
    for shell in 0..l.shells {
        for j in 0..l.nodes {
            if not_positive(disc.thinnest_film_with(ix, x, shell, j)) {
                return Some(SolveError::Film(shell, j));
            }
            if not_positive(x[ix.mesh(shell, j, NodeVar::Pressure)])
                || (I::FINITE
                    && (1..=l.axial).any(|m| not_positive(x[l.axial_pressure(shell, j, m)])))
            {
                return Some(SolveError::Pressure(shell, j));
            }
        }
    }
    None
}

/// The system of one step with fixed contact modes, for [`newton::solve`].
struct StepProblem<'a> {
    disc: &'a Discretisation,
    old: &'a OldLevel,
    inputs: StepInputs,
    modes: &'a ContactModes,
    /// The shaft's rows: free, or the journal's motion at the end of the step.
    shaft: ShaftMode,
    system: &'a mut CondensedSystem,
    whole: &'a mut Option<BorderedSystem>,
    dense: &'a mut Option<LU<f64, Dyn, Dyn>>,
    profile: &'a mut Option<SolverProfile>,
    /// Set by `linearise`: what the factors now in the workspace were formed from.
    linearisation: &'a mut Option<Linearisation>,
    /// Storage for the next record.
    spare: &'a mut Option<Linearisation>,
}

impl StepProblem<'_> {
    fn time<T>(
        profile: &mut Option<SolverProfile>,
        part: fn(&mut SolverProfile) -> &mut Duration,
        f: impl FnOnce() -> T,
    ) -> T {
        match profile {
            None => f(),
            Some(p) => {
                let start = Instant::now();
                let value = f();
                *part(p) += start.elapsed();
                value
            }
        }
    }
}

impl NewtonSystem for StepProblem<'_> {
    type Error = SolveError;

    fn residual(&mut self, x: &[f64], residual: &mut [f64]) -> Result<(), SolveError> {
        if let Some(error) = unphysical(self.disc, x) {
            return Err(error);
        }
        let (disc, old, inputs, modes, shaft) =
            (self.disc, self.old, &self.inputs, self.modes, &self.shaft);
        Self::time(
            self.profile,
            |p| &mut p.residual,
            || disc.step_residual(x, old, inputs, modes, shaft, residual),
        );
        Ok(())
    }

    fn linearise(&mut self, x: &[f64]) -> Result<(), SolveError> {
        if let Some(error) = unphysical(self.disc, x) {
            return Err(error);
        }
        if let Some(stale) = self.linearisation.take() {
            *self.spare = Some(stale);
        }
        let (disc, inputs, modes, shaft) = (self.disc, &self.inputs, self.modes, &self.shaft);
        match disc.params.linear_solver {
            LinearSolver::BandedSchur => {
                let system = &mut *self.system;
                Self::time(
                    self.profile,
                    |p| &mut p.jacobian,
                    || disc.step_jacobian_condensed(x, inputs, modes, shaft, system),
                );
                self.system.factor().map_err(SolveError::Linear)?;
            }
            LinearSolver::Dense => {
                let system = self.whole.get_or_insert_with(|| disc.new_system());
                Self::time(
                    self.profile,
                    |p| &mut p.jacobian,
                    || disc.step_jacobian(x, inputs, modes, shaft, system),
                );
                let system = &*system;
                let lu = Self::time(self.profile, |p| &mut p.dense, || system.to_dense().lu());
                if !lu.is_invertible() {
                    return Err(SolveError::Linear(BorderedError::SingularSchur));
                }
                *self.dense = Some(lu);
            }
        }
        // The record reuses the storage of the last one: no allocation.
        let mut record = self.spare.take().unwrap_or_else(|| Linearisation {
            point: Vec::with_capacity(x.len()),
            inputs: self.inputs,
            modes: self.modes.clone(),
            prescribed: false,
        });
        record.point.clear();
        record.point.extend_from_slice(x);
        record.inputs = self.inputs;
        record.modes.copy_from(self.modes);
        record.prescribed = self.shaft.is_prescribed();
        *self.linearisation = Some(record);
        Ok(())
    }

    fn solve(&mut self, rhs: &mut [f64]) -> Result<(), SolveError> {
        match self.disc.params.linear_solver {
            LinearSolver::BandedSchur => self.system.solve(rhs).map_err(SolveError::Linear),
            LinearSolver::Dense => {
                let lu = self
                    .dense
                    .as_ref()
                    .ok_or(SolveError::Linear(BorderedError::SingularSchur))?;
                let solved = Self::time(
                    self.profile,
                    |p| &mut p.dense,
                    || {
                        let mut b = DVector::from_column_slice(rhs);
                        lu.solve_mut(&mut b)
                            .then(|| rhs.copy_from_slice(b.as_slice()))
                    },
                );
                solved.ok_or(SolveError::Linear(BorderedError::SingularSchur))
            }
        }
    }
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
            Err(_) if depth < self.disc.params.max_step_cuts => {
                report.step_cuts += 1;
                self.attempt(0.5 * dt, depth + 1, report)?;
                self.attempt(0.5 * dt, depth + 1, report)
            }
            Err(failure) => Err(failure),
        }
    }

    /// The first iterate of a step: the last states extrapolated to the new time by the
    /// polynomial through them (quadratic once three are known), unless the state has come
    /// to rest (it moved by less than 100 Newton tolerances in the last step) or the
    /// extrapolation makes p or h non-positive somewhere; then the last state itself.
    fn predict(&self, dt: f64, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(&self.state);
        // At rest the last step moved the state by no more than round-off: extrapolating
        // would only amplify the noise (by up to 7 for the quadratic).
        if let Some(last) = self.history.first() {
            let noise = 100.0 * self.newton_tolerance();
            let moving = if self.disc.params.step_control == StepControl::Adaptive {
                // Moved by at least the noise, in a step of dt at the last step's pace.
                moved_at_least(&self.state, &last.state, noise * last.dt / dt)
            } else {
                // The fixed steps' test compares the last state with the size of the one
                // before, not with their difference, so it is never below the noise: the
                // fixed steps extrapolate in effect always, and the paper's runs keep their
                // bits.
                let moved = crate::numerics::newton::scaled_norm(&self.state, &last.state);
                !moved.is_nan() && moved * dt / last.dt >= noise
            };
            if !moving {
                return;
            }
        }
        // Lagrange weights at τ = dt for the nodes 0, −h₁, −(h₁+h₂).
        let weights = match self.history.as_slice() {
            [] => return,
            [one] => {
                let r = dt / one.dt;
                [1.0 + r, -r, 0.0]
            }
            [one, two, ..] => {
                let (h1, h2) = (one.dt, two.dt);
                let (t1, t2) = (-h1, -(h1 + h2));
                [
                    (dt - t1) * (dt - t2) / (t1 * t2),
                    dt * (dt - t2) / (t1 * (t1 - t2)),
                    dt * (dt - t1) / (t2 * (t2 - t1)),
                ]
            }
        };
        let [w0, w1, w2] = weights;
        let pairs = out.iter_mut().zip(&self.state).zip(&self.history[0].state);
        match self.history.get(1) {
            Some(older) => {
                for (((x, &now), &before), &last) in pairs.zip(&older.state) {
                    *x = w0 * now + w1 * before + w2 * last;
                }
            }
            None => {
                for ((x, &now), &before) in pairs {
                    *x = w0 * now + w1 * before;
                }
            }
        }
        if unphysical(&self.disc, out).is_some() {
            out.copy_from_slice(&self.state);
        }
    }

    /// One step of `dt` with the active-set loop; the state changes only on success.
    fn try_step(&mut self, dt: f64, report: &mut StepReport) -> Result<(), Failure> {
        // Without location every infeasible contact is switched in the loop: the solution
        // is feasible.
        self.solve_step(dt, report, false)?;
        if self.disc.params.step_control == StepControl::Adaptive && self.smooth == PREDICTOR_STATES
        {
            // For information: what the controller would have estimated.
            report.error = Some(self.local_error(dt).0);
        }
        self.commit(dt, report);
        self.count_since_change(report);
        Ok(())
    }

    /// Solves one step of `dt` from the current state with the active-set loop, without
    /// taking it: the solution is left in the workspace's trial vector and its contact
    /// modes in the workspace's modes, for [`Bearing::commit`].
    ///
    /// Unless `located`, every failing contact switches mode (the paper's rule,
    /// [`Rule::Paper`]). With `located`, only a contact already at its switch at the start
    /// of the step switches ([`Rule::Located`]); if another fails only at the end,
    /// [`Solved::Crossing`] is returned with the solution of the unchanged modes, for the
    /// caller to shorten the step to the change.
    pub(super) fn solve_step(
        &mut self,
        dt: f64,
        report: &mut StepReport,
        located: bool,
    ) -> Result<Solved, Failure> {
        if self.work.is_empty() {
            // A detached bearing: its work space and factors first.
            self.attach();
        }
        let p = &self.disc.params;
        let (max_passes, reuse_jacobian, tolerance) = (
            p.max_active_set_passes,
            p.reuse_jacobian,
            p.contact_tolerance,
        );
        let inputs = StepInputs {
            dt,
            bearing_number: self.disc.params.bearing_number,
            load: self.disc.params.load(),
            tilt: self.disc.params.tilt(),
        };
        let shaft = self.shaft_mode(self.time + dt);
        let mut work = std::mem::replace(&mut self.work, Workspace::new_empty());
        self.disc
            .update_old_level(&self.state, inputs.bearing_number, &mut work.old);
        let convergence = Convergence {
            tolerance: self.newton_tolerance(),
            max_iterations: p.max_newton_iterations,
            max_rate: if p.reuse_jacobian {
                p.max_contraction
            } else {
                0.0
            },
        };
        // Storage of the workspace, so that a step does not allocate.
        let mut modes = std::mem::take(&mut work.modes);
        modes.copy_from(&self.modes);
        let mut active_set = std::mem::take(&mut work.active_set);
        let mut trial = std::mem::take(&mut work.trial);
        let mut predicted = std::mem::take(&mut work.predicted);
        self.predict(dt, &mut predicted);
        let rule = if located {
            Rule::Located {
                tolerance,
                start: &self.state,
            }
        } else {
            Rule::Paper { tolerance }
        };
        let (disc, linearisation) = (&self.disc, &mut self.linearisation);
        let end = active_set.run(
            &disc.layout,
            rule,
            max_passes,
            &mut modes,
            &mut trial,
            |modes, trial| {
                report.active_set_passes += 1;
                trial.clone_from(&predicted);
                let reuse = reuse_jacobian
                    && linearisation.as_ref().is_some_and(|l| {
                        serves(l.inputs.dt, inputs.dt, located)
                            && l.inputs.bearing_number == inputs.bearing_number
                            && l.modes == *modes
                            && l.prescribed == shaft.is_prescribed()
                    });
                let (mut problem, update) = work.problem(disc, inputs, modes, shaft, linearisation);
                let outcome = newton::solve(&mut problem, trial, update, &convergence, reuse);
                report.newton_iterations += outcome.iterations();
                report.linearisations += outcome.linearisations();
                match outcome {
                    NewtonOutcome::Converged { .. } => Ok(()),
                    NewtonOutcome::Failed {
                        error: SolveError::Film(shell, j),
                        ..
                    } => Err(Failure::Film {
                        shell,
                        x: disc.mesh.nodes[j],
                    }),
                    other => Err(Failure::Newton {
                        dt,
                        iterations: other.iterations(),
                        reason: describe(&other, disc),
                    }),
                }
            },
        );
        let result = match end {
            Ok(LoopEnd::Feasible) => Ok(Solved::Feasible),
            Ok(LoopEnd::Crossing) => Ok(Solved::Crossing),
            Ok(LoopEnd::OutOfPasses | LoopEnd::Repeated) => Err(Failure::Infeasible { dt }),
            Err(failure) => Err(failure),
        };
        work.modes = modes;
        work.active_set = active_set;
        work.trial = trial;
        work.predicted = predicted;
        self.work = work;
        result
    }

    /// Takes the step of `dt` that [`Bearing::solve_step`] left in the workspace.
    pub(super) fn commit(&mut self, dt: f64, report: &mut StepReport) {
        let trial = std::mem::take(&mut self.work.trial);
        let changes = self.work.modes.changes_from(&self.modes);
        let previous = std::mem::replace(&mut self.state, trial);
        self.work.trial = if self.history.len() == PREDICTOR_STATES {
            self.history.pop().map(|h| h.state).unwrap_or_default()
        } else {
            Vec::with_capacity(previous.len())
        };
        self.history.insert(
            0,
            super::History {
                state: previous,
                dt,
            },
        );
        std::mem::swap(&mut self.modes, &mut self.work.modes);
        // The friction work of the step: Λ (held) times μ_f C by the trapezium rule.
        let contact_load = |x: &[f64]| -> f64 {
            (0..self.disc.layout.shells)
                .map(|i| self.disc.shell_contact_load(x, i))
                .sum()
        };
        let old_load = self.history.first().map_or(0.0, |h| contact_load(&h.state));
        self.sliding_work += dt
            * self.disc.params.bearing_number
            * self.disc.params.friction_coefficient
            * 0.5
            * (old_load + contact_load(&self.state));
        self.time += dt;
        self.steps += 1;
        self.contact_changes += changes as u64;
        report.contact_changes += changes;
        self.smooth = (self.smooth + 1).min(PREDICTOR_STATES);
    }

    /// The Newton tolerance of a step: `newton_tolerance`, or with adaptive steps a share of
    /// the local error allowed when that is larger ([`NEWTON_SHARE`]).
    fn newton_tolerance(&self) -> f64 {
        let p = &self.disc.params;
        match p.step_control {
            StepControl::Fixed => p.newton_tolerance,
            StepControl::Adaptive => {
                let error = self.previous_error.map_or(1.0, |(e, _)| e.min(1.0));
                p.newton_tolerance.max(NEWTON_SHARE * p.tolerance * error)
            }
        }
    }

    /// Forms and factors the Jacobian recorded in `linearisation` again (after a restore),
    /// so that the next step starts from the same factors as the original run did.
    pub(super) fn refactor(&mut self) {
        let Some(record) = self.linearisation.clone() else {
            return;
        };
        // The Jacobian does not depend on the old time level: the one in the workspace serves.
        let mut work = std::mem::replace(&mut self.work, Workspace::new_empty());
        let (mut problem, _) = work.problem(
            &self.disc,
            record.inputs,
            &record.modes,
            record.shaft(),
            &mut self.linearisation,
        );
        if problem.linearise(&record.point).is_err() {
            self.linearisation = None;
        }
        self.work = work;
    }
}

impl Workspace {
    /// The step's system over this workspace's storage, and the Newton update's buffer.
    fn problem<'a>(
        &'a mut self,
        disc: &'a Discretisation,
        inputs: StepInputs,
        modes: &'a ContactModes,
        shaft: ShaftMode,
        linearisation: &'a mut Option<Linearisation>,
    ) -> (StepProblem<'a>, &'a mut [f64]) {
        let Workspace {
            system,
            whole,
            dense,
            update,
            old,
            profile,
            spare,
            ..
        } = self;
        let problem = StepProblem {
            disc,
            old,
            inputs,
            modes,
            shaft,
            system,
            whole,
            dense,
            profile,
            linearisation,
            spare,
        };
        (problem, update)
    }

    /// An empty work space that remembers whether `of` was profiling: what a
    /// [`Bearing::detached`] copy holds.
    pub(super) fn detached_from(of: &Workspace) -> Self {
        let mut empty = Self::new_empty();
        empty.profile = of.profile.map(|_| SolverProfile::default());
        empty
    }

    /// Whether this is an empty work space (a detached bearing's), which must be made
    /// again before a step.
    pub(super) fn is_empty(&self) -> bool {
        self.update.is_empty()
    }

    /// A placeholder holding no storage, while the real one is lent out.
    pub(super) fn new_empty() -> Self {
        Workspace {
            system: CondensedSystem::empty(),
            whole: None,
            dense: None,
            update: Vec::new(),
            trial: Vec::new(),
            predicted: Vec::new(),
            old: OldLevel {
                state: Vec::new(),
                divergence: Vec::new(),
                force: [0.0; 2],
                axial_rate: Vec::new(),
            },
            modes: ContactModes::default(),
            active_set: ActiveSetLoop::default(),
            profile: None,
            spare: None,
            contacts_lo: Vec::new(),
            contacts_hi: Vec::new(),
        }
    }
}

fn describe(outcome: &NewtonOutcome<SolveError>, disc: &Discretisation) -> String {
    match outcome {
        NewtonOutcome::Converged { .. } => "converged".into(),
        NewtonOutcome::Diverged { update, .. } => format!("diverged (scaled update {update:e})"),
        NewtonOutcome::MaxIterations { update, .. } => {
            format!("no convergence within the iteration bound (scaled update {update:e})")
        }
        NewtonOutcome::Failed { error, .. } => match error {
            SolveError::Film(shell, j) => format!(
                "film thickness not positive on shell {} at x = {}",
                shell + 1,
                disc.mesh.nodes[*j]
            ),
            SolveError::Pressure(shell, j) => format!(
                "pressure not positive on shell {} at x = {}",
                shell + 1,
                disc.mesh.nodes[*j]
            ),
            SolveError::Linear(e) => format!("linear solve failed: {e}"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::moved_at_least;

    #[test]
    fn moved_at_least_compares_the_scaled_difference_with_the_threshold() {
        // Scaled by max(1, |x|): a difference of 0.25 is 0.0625 of x = 4 and 0.25 of x = 0.5
        // (values exact in binary, so that the comparisons at the threshold are exact too).
        assert!(moved_at_least(&[4.0, 0.5], &[4.0, 0.25], 0.25));
        assert!(!moved_at_least(&[4.0, 0.5], &[4.0, 0.25], 0.26));
        assert!(moved_at_least(&[4.0, 0.5], &[3.75, 0.5], 0.0625));
        assert!(!moved_at_least(&[4.0, 0.5], &[3.75, 0.5], 0.07));
        // At rest nothing moved; a NaN anywhere is not a motion to extrapolate.
        assert!(!moved_at_least(&[1.0; 9], &[1.0; 9], 1e-12));
        let mut nan = [1.0; 9];
        nan[7] = f64::NAN;
        assert!(!moved_at_least(&nan, &[0.0; 9], 1e-3));
        assert!(!moved_at_least(&[0.0; 9], &nan, 1e-3));
    }
}
