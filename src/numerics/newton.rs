//! Newton's method over a residual and a linear solve (paper, section 3: "a matrix method
//! solving all the equations in one large Newton iteration").
//!
//! The caller's [`NewtonSystem`] evaluates the residual and solves with its Jacobian; this
//! module owns only the iteration and the convergence test, whose outcomes are explicit.

/// A nonlinear system F(x) = 0 that can produce Newton directions.
pub trait NewtonSystem {
    /// Why a direction could not be computed (a singular Jacobian, an unphysical iterate).
    type Error;
    /// Writes into `dx` the solution of J(x) dx = −F(x).
    fn direction(&mut self, x: &[f64], dx: &mut [f64]) -> Result<(), Self::Error>;
}

/// When to stop iterating.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Convergence {
    /// Converged when max_i |dx_i| / max(1, |x_i|) falls below this.
    pub tolerance: f64,
    /// Give up after this many iterations.
    pub max_iterations: usize,
}

/// How a Newton iteration ended.
#[derive(Debug, Clone, PartialEq)]
pub enum NewtonOutcome<E> {
    /// The update fell below the tolerance.
    Converged {
        /// Iterations taken (directions computed).
        iterations: usize,
    },
    /// The update grew without bound or became non-finite.
    Diverged {
        /// Iterations taken.
        iterations: usize,
        /// The last scaled update norm.
        update: f64,
    },
    /// The iteration bound was reached first.
    MaxIterations {
        /// Iterations taken.
        iterations: usize,
        /// The last scaled update norm.
        update: f64,
    },
    /// The system could not produce a direction.
    Failed {
        /// Iterations completed before the failure.
        iterations: usize,
        /// The system's reason.
        error: E,
    },
}

impl<E> NewtonOutcome<E> {
    /// Iterations taken, whatever the outcome.
    pub fn iterations(&self) -> usize {
        match *self {
            NewtonOutcome::Converged { iterations }
            | NewtonOutcome::Diverged { iterations, .. }
            | NewtonOutcome::MaxIterations { iterations, .. }
            | NewtonOutcome::Failed { iterations, .. } => iterations,
        }
    }
}

/// An update this large (scaled) means the iteration has left the basin of the root.
const DIVERGENCE: f64 = 1e8;

/// The scaled update norm max_i |dx_i| / max(1, |x_i|).
pub fn scaled_norm(x: &[f64], dx: &[f64]) -> f64 {
    x.iter()
        .zip(dx)
        .map(|(xi, di)| di.abs() / xi.abs().max(1.0))
        .fold(0.0, |acc, v| {
            if v.is_nan() || acc.is_nan() {
                f64::NAN
            } else {
                acc.max(v)
            }
        })
}

/// Newton's method from the initial guess in `x`, which holds the last iterate on return.
/// `dx` is work space of the same length.
pub fn solve<S: NewtonSystem>(
    system: &mut S,
    x: &mut [f64],
    dx: &mut [f64],
    convergence: &Convergence,
) -> NewtonOutcome<S::Error> {
    let mut update = f64::INFINITY;
    for iteration in 1..=convergence.max_iterations {
        if let Err(error) = system.direction(x, dx) {
            return NewtonOutcome::Failed {
                iterations: iteration - 1,
                error,
            };
        }
        update = scaled_norm(x, dx);
        if !update.is_finite() || update > DIVERGENCE {
            return NewtonOutcome::Diverged {
                iterations: iteration,
                update,
            };
        }
        for (xi, di) in x.iter_mut().zip(dx.iter()) {
            *xi += di;
        }
        if update <= convergence.tolerance {
            return NewtonOutcome::Converged {
                iterations: iteration,
            };
        }
    }
    NewtonOutcome::MaxIterations {
        iterations: convergence.max_iterations,
        update,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// F(x, y) = (x² + y² − 4, x − y): roots ±(√2, √2).
    struct Circle;

    impl NewtonSystem for Circle {
        type Error = &'static str;
        fn direction(&mut self, x: &[f64], dx: &mut [f64]) -> Result<(), Self::Error> {
            let (f0, f1) = (x[0] * x[0] + x[1] * x[1] - 4.0, x[0] - x[1]);
            let (a, b, c, d) = (2.0 * x[0], 2.0 * x[1], 1.0, -1.0);
            let det = a * d - b * c;
            if det == 0.0 {
                return Err("singular");
            }
            dx[0] = -(d * f0 - b * f1) / det;
            dx[1] = -(-c * f0 + a * f1) / det;
            Ok(())
        }
    }

    #[test]
    fn converges_quadratically_to_the_analytic_root() {
        let mut x = [3.0, 1.0];
        let mut dx = [0.0; 2];
        let outcome = solve(
            &mut Circle,
            &mut x,
            &mut dx,
            &Convergence {
                tolerance: 1e-12,
                max_iterations: 20,
            },
        );
        let root = 2f64.sqrt();
        assert!((x[0] - root).abs() < 1e-14 && (x[1] - root).abs() < 1e-14);
        // Quadratic convergence from this start takes 6 iterations; a regression shows here.
        assert_eq!(outcome, NewtonOutcome::Converged { iterations: 6 });
    }

    #[test]
    fn reports_failure_and_iteration_bound() {
        let mut x = [0.0, 0.0];
        let mut dx = [0.0; 2];
        let conv = Convergence {
            tolerance: 1e-12,
            max_iterations: 2,
        };
        assert_eq!(
            solve(&mut Circle, &mut x, &mut dx, &conv),
            NewtonOutcome::Failed {
                iterations: 0,
                error: "singular"
            }
        );
        let mut x = [30.0, 1.0];
        assert!(matches!(
            solve(&mut Circle, &mut x, &mut dx, &conv),
            NewtonOutcome::MaxIterations { iterations: 2, .. }
        ));
    }
}
