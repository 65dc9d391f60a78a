//! The dimensionless parameters of the model (paper, Appendix A) and the numerical controls.
//!
//! [`Parameters::default`] is the paper's case of section 4 (MODEL.md §5) at l = 120.
//! Every field is checked by [`Parameters::validate`], which names the offending field, its
//! value and the range it must lie in.

use std::f64::consts::PI;
use std::fmt;

/// Everything that defines a bearing run, in the paper's dimensionless units.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// N, the number of shells (and springs). At least 2.
    pub shells: usize,
    /// J, the number of mesh intervals on each shell (section 3; default 40).
    pub intervals: usize,
    /// Λ = 6μUB/(p_a c²), the bearing number at the reference speed (eq. (1)).
    pub bearing_number: f64,
    /// σ = 12μB²ν/(p_a c²), the squeeze number (eq. (1)).
    pub squeeze_number: f64,
    /// Γ = p_a B/(M c ν²), the journal coefficient of eqs. (3) and (4).
    pub journal_coefficient: f64,
    /// r = EIc/(p_a d B⁴), the flexural rigidity of a shell (eq. (2)).
    pub flexural_rigidity: f64,
    /// κ = B/R_P, the curvature of a shell (eq. (2)). Used only in the beam equation: the
    /// paper's κR = 1.5 differs from the pitch π/2 of its 4-shell bearing by 5 %, and both are
    /// kept as given.
    pub curvature: f64,
    /// R = L/B, the arclength of a shell (the mesh runs from x = 0 to x = R).
    pub shell_length: f64,
    /// c₃ = kc/(p_a B d), the spring stiffness (Hooke's law after eq. (5)).
    pub spring_stiffness: f64,
    /// s = S/c, the step height built into each overlap (eq. (12)).
    pub step_height: f64,
    /// c_M = (D.C. + S)/(2c), the mean clearance (eq. (8)).
    pub mean_clearance: f64,
    /// θ¹, the angle of the pivot of spring 1, radians from the line of the load.
    pub first_pivot_angle: f64,
    /// α/β, the ratio of the spring's arm angles (paper: 0.43).
    pub alpha_over_beta: f64,
    /// γ/(γ+δ), the share of the shell arc ahead of the leading spring arm (paper: 0.44).
    pub gamma_fraction: f64,
    /// γ+δ, the angle a shell subtends. `None` means 2π/N, shells tiling the circle.
    pub shell_arc: Option<f64>,
    /// (l_x, l_y), the external load of eqs. (3)-(4); the paper has l_y = l only.
    pub load: [f64; 2],
    /// Δt, the time step (paper: 0.002).
    pub time_step: f64,
    /// The weight θ of the θ-method in eq. (15) and the shaft equations (paper's θ; here
    /// "implicitness" to keep it apart from the angle). 0.5 is Crank-Nicolson, 1 backward Euler.
    pub implicitness: f64,
    /// (x_S, y_S) at t = 0.
    pub initial_position: [f64; 2],
    /// (u_S, v_S) = d(x_S, y_S)/dt at t = 0.
    pub initial_velocity: [f64; 2],
    /// Ratio of the length of the first mesh interval (leading edge) to the last (trailing
    /// edge): the mesh clusters towards the trailing edge where the pressure has its boundary
    /// layer. 1 is a uniform mesh on each side of the spring contact x'.
    pub mesh_grading: f64,
    /// Bounds and tolerances of the solver.
    pub solver: SolverControls,
}

/// Tolerances and iteration bounds of the Newton iteration, the active set and the step cuts.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverControls {
    /// Newton stops when the largest update, relative to max(1, |unknown|), is below this.
    pub newton_tolerance: f64,
    /// Newton iterations allowed per solve before the step is cut.
    pub max_newton_iterations: usize,
    /// Contact-mode changes tried per step (the active-set loop) before the step is cut.
    pub max_active_set_passes: usize,
    /// How many times a failing step may be halved before the step is given up.
    pub max_step_cuts: usize,
    /// A closed contact whose force is below −tolerance opens; an open one whose gap is below
    /// −tolerance closes (dimensionless force and gap).
    pub contact_tolerance: f64,
    /// The shaft is steady when both velocity components are below this in magnitude
    /// (the paper's "zero to four decimal places").
    pub steady_velocity: f64,
    /// Carry the factorised Jacobian over from step to step and from iteration to iteration
    /// while Newton contracts by at least `max_contraction` (modified Newton); otherwise form
    /// it at every iteration (full Newton). Either way the same tolerance ends the iteration.
    pub reuse_jacobian: bool,
    /// With `reuse_jacobian`: renew the Jacobian when an update shrinks by less than this
    /// factor against the one before.
    pub max_contraction: f64,
    /// How each Newton step's linear system is solved.
    pub linear_solver: LinearSolver,
}

/// The linear solver of the Newton step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearSolver {
    /// The paper's method: banded LU of each shell's block and the Schur complement.
    #[default]
    BandedSchur,
    /// One dense LU (nalgebra) of the whole Jacobian: the baseline that shows what the
    /// structure is worth. Much slower; for benchmarks and checks.
    Dense,
}

impl Default for SolverControls {
    fn default() -> Self {
        SolverControls {
            newton_tolerance: 1e-10,
            max_newton_iterations: 12,
            max_active_set_passes: 8,
            max_step_cuts: 10,
            contact_tolerance: 1e-9,
            steady_velocity: 1e-4,
            reuse_jacobian: true,
            max_contraction: 0.2,
            linear_solver: LinearSolver::BandedSchur,
        }
    }
}

impl Default for Parameters {
    /// The paper's case (section 4, MODEL.md §5) with l = 120.
    fn default() -> Self {
        Parameters {
            shells: 4,
            intervals: 40,
            bearing_number: 19.0,
            squeeze_number: 1.0,
            journal_coefficient: 40.0,
            flexural_rigidity: 1.0,
            curvature: 0.5,
            shell_length: 3.0,
            spring_stiffness: 4.2,
            step_height: 4.0,
            mean_clearance: 4.0,
            first_pivot_angle: 0.79,
            alpha_over_beta: 0.43,
            gamma_fraction: 0.44,
            shell_arc: None,
            load: [0.0, 120.0],
            time_step: 0.002,
            implicitness: 0.5,
            initial_position: [0.0, 0.0],
            initial_velocity: [0.0, 0.0],
            mesh_grading: 4.0,
            solver: SolverControls::default(),
        }
    }
}

/// A parameter outside the range the model accepts.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// The field, as named in [`Parameters`] (`solver.` for [`SolverControls`]).
    pub name: &'static str,
    /// The value given, as a float (counts are converted).
    pub value: f64,
    /// The range the value must lie in, in words.
    pub expected: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter `{}` = {} is not allowed: expected {}",
            self.name, self.value, self.expected
        )
    }
}

impl std::error::Error for ParameterError {}

impl Parameters {
    /// The paper's case with dimensionless load `l` along the line θ = 0.
    pub fn paper(load: f64) -> Self {
        Parameters {
            load: [0.0, load],
            ..Parameters::default()
        }
    }

    /// γ + δ, the angle one shell subtends.
    pub fn arc(&self) -> f64 {
        self.shell_arc
            .unwrap_or(2.0 * PI / self.shells.max(1) as f64)
    }

    /// Checks every field; the first one out of range is reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        count("shells", self.shells, 2, 64)?;
        count("intervals", self.intervals, 4, 4000)?;

        let positive = |name, value: f64| check(name, value, value > 0.0, "a finite number > 0");
        let non_negative =
            |name, value: f64| check(name, value, value >= 0.0, "a finite number >= 0");
        let finite = |name, value: f64| check(name, value, true, "a finite number");

        non_negative("bearing_number", self.bearing_number)?;
        positive("squeeze_number", self.squeeze_number)?;
        positive("journal_coefficient", self.journal_coefficient)?;
        positive("flexural_rigidity", self.flexural_rigidity)?;
        non_negative("curvature", self.curvature)?;
        positive("shell_length", self.shell_length)?;
        positive("spring_stiffness", self.spring_stiffness)?;
        non_negative("step_height", self.step_height)?;
        check(
            "mean_clearance",
            self.mean_clearance,
            self.mean_clearance > 0.5 * self.step_height,
            &format!(
                "a finite number > step_height/2 = {} (the unloaded film c_M - s/2 at a trailing \
                 edge must be positive)",
                0.5 * self.step_height
            ),
        )?;
        finite("first_pivot_angle", self.first_pivot_angle)?;
        positive("alpha_over_beta", self.alpha_over_beta)?;
        check(
            "gamma_fraction",
            self.gamma_fraction,
            self.gamma_fraction > 0.0 && self.gamma_fraction < 1.0,
            "a number strictly between 0 and 1",
        )?;
        // The unloaded shell position (ξ, η) solves a 2×2 system whose determinant is
        // sin(γ+δ): the arc must stay clear of 0 and π.
        check(
            "shell_arc",
            self.arc(),
            self.arc() > 0.0 && self.arc() < 0.99 * PI,
            "an angle in (0, 0.99π) radians; the default 2π/N needs N >= 3",
        )?;
        for (name, value) in [("load.x", self.load[0]), ("load.y", self.load[1])] {
            finite(name, value)?;
        }
        positive("time_step", self.time_step)?;
        check(
            "implicitness",
            self.implicitness,
            (0.5..=1.0).contains(&self.implicitness),
            "a weight from 0.5 to 1 (below 0.5 the θ-method is unstable)",
        )?;
        for (name, value) in [
            ("initial_position.x", self.initial_position[0]),
            ("initial_position.y", self.initial_position[1]),
            ("initial_velocity.x", self.initial_velocity[0]),
            ("initial_velocity.y", self.initial_velocity[1]),
        ] {
            finite(name, value)?;
        }
        check(
            "mesh_grading",
            self.mesh_grading,
            (1.0..=100.0).contains(&self.mesh_grading),
            "a ratio from 1 to 100",
        )?;
        self.solver.validate()?;
        // x' = R γ/(γ+δ) must be a mesh node with at least two intervals on either side.
        let lead =
            super::mesh::contact_node(self.intervals, self.gamma_fraction, self.mesh_grading);
        if lead < 2 || self.intervals - lead.min(self.intervals) < 2 {
            return Err(ParameterError {
                name: "intervals",
                value: self.intervals as f64,
                expected: format!(
                    "enough intervals for the spring contact x' = {} to be a mesh node with \
                     at least 2 intervals on either side (gamma_fraction = {})",
                    self.shell_length * self.gamma_fraction,
                    self.gamma_fraction
                ),
            });
        }
        // The initial film must be positive everywhere; checked with the geometry by the
        // bearing, which knows the angles.
        Ok(())
    }
}

impl SolverControls {
    /// Checks every control; the first one out of range is reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check(
            "solver.newton_tolerance",
            self.newton_tolerance,
            self.newton_tolerance > 0.0 && self.newton_tolerance < 1e-2,
            "a number in (0, 0.01)",
        )?;
        count(
            "solver.max_newton_iterations",
            self.max_newton_iterations,
            1,
            1000,
        )?;
        count(
            "solver.max_active_set_passes",
            self.max_active_set_passes,
            1,
            1000,
        )?;
        count("solver.max_step_cuts", self.max_step_cuts, 0, 40)?;
        check(
            "solver.contact_tolerance",
            self.contact_tolerance,
            self.contact_tolerance >= 0.0,
            "a finite number >= 0",
        )?;
        check(
            "solver.steady_velocity",
            self.steady_velocity,
            self.steady_velocity > 0.0,
            "a finite number > 0",
        )?;
        check(
            "solver.max_contraction",
            self.max_contraction,
            self.max_contraction > 0.0 && self.max_contraction < 1.0,
            "a factor strictly between 0 and 1",
        )
    }
}

/// A count that must lie in [min, max].
fn count(name: &'static str, value: usize, min: usize, max: usize) -> Result<(), ParameterError> {
    if value < min || value > max {
        Err(ParameterError {
            name,
            value: value as f64,
            expected: format!("an integer from {min} to {max}"),
        })
    } else {
        Ok(())
    }
}

fn check(name: &'static str, value: f64, ok: bool, expected: &str) -> Result<(), ParameterError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ParameterError {
            name,
            value,
            expected: expected.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_defaults_are_valid() {
        assert_eq!(Parameters::default().validate(), Ok(()));
    }

    #[test]
    fn errors_name_the_parameter_its_value_and_range() {
        let p = Parameters {
            shells: 1,
            ..Parameters::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, "shells");
        assert_eq!(e.value, 1.0);
        assert!(e.to_string().contains("from 2 to 64"), "{e}");

        let p = Parameters {
            time_step: 0.0,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "time_step");

        let p = Parameters {
            squeeze_number: f64::NAN,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "squeeze_number");

        let p = Parameters {
            intervals: 5,
            ..Parameters::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, "intervals");
        assert!(e.to_string().contains("mesh node"), "{e}");

        let p = Parameters {
            load: [f64::INFINITY, 0.0],
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "load.x");

        let p = Parameters {
            mean_clearance: 2.0,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name, "mean_clearance");
    }
}
