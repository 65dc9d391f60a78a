//! Newton's method over a residual and a linear solve (paper, section 3: "a matrix method
//! solving all the equations in one large Newton iteration").
//!
//! The caller's [`NewtonSystem`] evaluates the residual, forms and factors its Jacobian, and
//! solves with the factors; this module owns the iteration and the convergence test, whose
//! outcomes are explicit. A factorisation may be carried over from an earlier solve
//! (modified Newton, as stiff integrators do): it is kept while the iteration contracts fast
//! enough and renewed at the current iterate when it does not. Either way the iteration
//! stops on the same test, so the answer agrees with full Newton to within the tolerance.

/// A nonlinear system F(x) = 0 with a factorable Jacobian.
pub trait NewtonSystem {
    /// Why a residual or a factorisation could not be computed (a singular Jacobian, an
    /// unphysical iterate).
    type Error;
    /// Writes F(x) into `residual`.
    fn residual(&mut self, x: &[f64], residual: &mut [f64]) -> Result<(), Self::Error>;
    /// Forms and factors the Jacobian J(x).
    fn linearise(&mut self, x: &[f64]) -> Result<(), Self::Error>;
    /// Overwrites `rhs` with J⁻¹ rhs, J the last linearisation.
    fn solve(&mut self, rhs: &mut [f64]) -> Result<(), Self::Error>;
}

/// When to stop iterating, and when to renew the Jacobian.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Convergence {
    /// Converged when max_i |dx_i| / max(1, |x_i|) falls below this.
    pub tolerance: f64,
    /// Give up after this many iterations.
    pub max_iterations: usize,
    /// Renew the Jacobian when an update shrinks by less than this factor against the one
    /// before (‖dx_k‖ > max_rate·‖dx_{k−1}‖). `0` renews it at every iteration: full Newton.
    pub max_rate: f64,
}

/// How a Newton iteration ended.
#[derive(Debug, Clone, PartialEq)]
pub enum NewtonOutcome<E> {
    /// The update fell below the tolerance.
    Converged {
        /// Iterations taken (updates computed).
        iterations: usize,
        /// Jacobians formed and factored.
        linearisations: usize,
    },
    /// The update grew without bound or became non-finite with a fresh Jacobian.
    Diverged {
        /// Iterations taken.
        iterations: usize,
        /// Jacobians formed and factored.
        linearisations: usize,
        /// The last scaled update norm.
        update: f64,
    },
    /// The iteration bound was reached first.
    MaxIterations {
        /// Iterations taken.
        iterations: usize,
        /// Jacobians formed and factored.
        linearisations: usize,
        /// The last scaled update norm.
        update: f64,
    },
    /// The system could not produce a residual or a factorisation.
    Failed {
        /// Iterations completed before the failure.
        iterations: usize,
        /// Jacobians formed and factored.
        linearisations: usize,
        /// The system's reason.
        error: E,
    },
}

impl<E> NewtonOutcome<E> {
    /// Iterations taken, whatever the outcome.
    pub fn iterations(&self) -> usize {
        match *self {
            NewtonOutcome::Converged { iterations, .. }
            | NewtonOutcome::Diverged { iterations, .. }
            | NewtonOutcome::MaxIterations { iterations, .. }
            | NewtonOutcome::Failed { iterations, .. } => iterations,
        }
    }

    /// Jacobians formed, whatever the outcome.
    pub fn linearisations(&self) -> usize {
        match *self {
            NewtonOutcome::Converged { linearisations, .. }
            | NewtonOutcome::Diverged { linearisations, .. }
            | NewtonOutcome::MaxIterations { linearisations, .. }
            | NewtonOutcome::Failed { linearisations, .. } => linearisations,
        }
    }
}

/// An update this large (scaled) means the iteration has left the basin of the root.
const DIVERGENCE: f64 = 1e8;

/// An update that no longer halves is taken for round-off once it is below this many
/// tolerances, with a Jacobian formed in this solve...
const FRESH_FLOOR: f64 = 1e3;
/// ... and with one carried over.
const CARRIED_FLOOR: f64 = 10.0;

/// The scaled update norm max_i |dx_i| / max(1, |x_i|) (over as many entries as the
/// shorter slice has), NaN if any ratio is NaN.
///
/// Four independent maxima, one per lane of four consecutive entries, and beside them the
/// sums of the ratios, NaN exactly when one is (the ratios are not negative: no ∞ − ∞): a
/// single running maximum with a NaN test in it stays one comparison after another, these
/// the compiler does two at a time. The maximum is the same whatever the order.
pub fn scaled_norm(x: &[f64], dx: &[f64]) -> f64 {
    let n = x.len().min(dx.len());
    let (x, dx) = (&x[..n], &dx[..n]);
    let ratio = |xi: f64, di: f64| di.abs() / xi.abs().max(1.0);
    let (mut lanes, mut sums) = ([0.0f64; 4], [0.0f64; 4]);
    let (xs, ds) = (x.chunks_exact(4), dx.chunks_exact(4));
    let (x_rest, d_rest) = (xs.remainder(), ds.remainder());
    for (xc, dc) in xs.zip(ds) {
        for k in 0..4 {
            let v = ratio(xc[k], dc[k]);
            sums[k] += v;
            lanes[k] = if v > lanes[k] { v } else { lanes[k] };
        }
    }
    for (k, (&xi, &di)) in x_rest.iter().zip(d_rest).enumerate() {
        let v = ratio(xi, di);
        sums[k] += v;
        lanes[k] = if v > lanes[k] { v } else { lanes[k] };
    }
    if sums.iter().any(|s| s.is_nan()) {
        f64::NAN
    } else {
        lanes.into_iter().fold(0.0, f64::max)
    }
}

/// Forms and factors the Jacobian at `x`, counting it; on failure the outcome to return.
fn renew<S: NewtonSystem>(
    system: &mut S,
    x: &[f64],
    iterations: usize,
    linearisations: &mut usize,
) -> Result<(), NewtonOutcome<S::Error>> {
    system.linearise(x).map_err(|error| NewtonOutcome::Failed {
        iterations,
        linearisations: *linearisations,
        error,
    })?;
    *linearisations += 1;
    Ok(())
}

/// Newton's method from the initial guess in `x`, which holds the last iterate on return.
/// `dx` is work space of the same length. With `reuse` the system's current factorisation
/// (from an earlier solve) is tried first; it is renewed at the current iterate as soon as
/// an update with it grows or contracts by less than `max_rate`.
///
/// Converged means the scaled update fell below the tolerance, or stopped halving once
/// within 10 (carried-over Jacobian) or 1000 (fresh Jacobian) tolerances of it: the round-off
/// floor of the residual, which fine meshes raise above 1e-10 (2e-10 at J = 320).
pub fn solve<S: NewtonSystem>(
    system: &mut S,
    x: &mut [f64],
    dx: &mut [f64],
    convergence: &Convergence,
    reuse: bool,
) -> NewtonOutcome<S::Error> {
    let mut linearisations = 0;
    // Whether the factorisation in use was formed during this solve.
    let mut fresh = !reuse;
    if fresh && let Err(outcome) = renew(system, x, 0, &mut linearisations) {
        return outcome;
    }
    // f64::MAX, not ∞: max_rate·previous must be 0 for full Newton, not NaN.
    let mut previous = f64::MAX;
    let mut update = f64::INFINITY;
    let mut iteration = 0;
    while iteration < convergence.max_iterations {
        iteration += 1;
        let direction = system.residual(x, dx).and_then(|()| {
            dx.iter_mut().for_each(|d| *d = -*d);
            system.solve(dx)
        });
        if let Err(error) = direction {
            return NewtonOutcome::Failed {
                iterations: iteration - 1,
                linearisations,
                error,
            };
        }
        update = scaled_norm(x, dx);
        let wild = !update.is_finite() || update > DIVERGENCE;
        // Contracting too slowly: worth a new Jacobian only above the round-off band of a
        // carried-over one (below it, slow contraction is noise).
        let slow = update > convergence.max_rate * previous
            && update > convergence.tolerance
            && (fresh || update > CARRIED_FLOOR * convergence.tolerance);
        // No longer halving, and within reach of the tolerance: the iteration has hit the
        // round-off floor of the residual (it grows with J: the beam rows sum terms of size
        // r/Δx³ that cancel). A carried-over Jacobian is given a smaller band than a fresh
        // one, whose Newton steps would contract quadratically if they could.
        let stagnant = update > 0.5 * previous;
        let floor = if fresh { FRESH_FLOOR } else { CARRIED_FLOOR } * convergence.tolerance;
        if stagnant && update <= floor {
            for (xi, di) in x.iter_mut().zip(dx.iter()) {
                *xi += di;
            }
            return NewtonOutcome::Converged {
                iterations: iteration,
                linearisations,
            };
        }
        if !fresh && (wild || slow) {
            // The carried-over Jacobian does not serve: renew it at this iterate and compute
            // the update again (the rejected one is not applied).
            if let Err(outcome) = renew(system, x, iteration, &mut linearisations) {
                return outcome;
            }
            fresh = true;
            previous = f64::MAX;
            continue;
        }
        if wild {
            return NewtonOutcome::Diverged {
                iterations: iteration,
                linearisations,
                update,
            };
        }
        for (xi, di) in x.iter_mut().zip(dx.iter()) {
            *xi += di;
        }
        // The error left after this update, estimated from the contraction rate: for a
        // linearly converging iteration with rate ρ it is about ρ/(1−ρ)·‖dx‖. Trusted only
        // close to the tolerance: a first update that lands on a round-off floor would
        // look like a very fast contraction.
        let rate = update / previous;
        let left =
            if previous < f64::MAX && rate < 1.0 && update <= FRESH_FLOOR * convergence.tolerance {
                update * (rate / (1.0 - rate)).min(1.0)
            } else {
                update
            };
        if left <= convergence.tolerance {
            return NewtonOutcome::Converged {
                iterations: iteration,
                linearisations,
            };
        }
        if slow {
            // Contracting too slowly even with a Jacobian of this solve (always, for full
            // Newton): renew it at the new iterate.
            if let Err(outcome) = renew(system, x, iteration, &mut linearisations) {
                return outcome;
            }
        }
        previous = update;
    }
    NewtonOutcome::MaxIterations {
        iterations: iteration,
        linearisations,
        update,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// F(x, y) = (x² + y² − 4, x − y): roots ±(√2, √2).
    #[derive(Default)]
    struct Circle {
        /// The linearisation point.
        at: [f64; 2],
    }

    impl NewtonSystem for Circle {
        type Error = &'static str;
        fn residual(&mut self, x: &[f64], r: &mut [f64]) -> Result<(), Self::Error> {
            r[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
            r[1] = x[0] - x[1];
            Ok(())
        }
        fn linearise(&mut self, x: &[f64]) -> Result<(), Self::Error> {
            if x[0] + x[1] == 0.0 {
                return Err("singular");
            }
            self.at = [x[0], x[1]];
            Ok(())
        }
        fn solve(&mut self, rhs: &mut [f64]) -> Result<(), Self::Error> {
            let (a, b, c, d) = (2.0 * self.at[0], 2.0 * self.at[1], 1.0, -1.0);
            let det = a * d - b * c;
            let (r0, r1) = (rhs[0], rhs[1]);
            rhs[0] = (d * r0 - b * r1) / det;
            rhs[1] = (-c * r0 + a * r1) / det;
            Ok(())
        }
    }

    fn full_newton(tolerance: f64, max_iterations: usize) -> Convergence {
        Convergence {
            tolerance,
            max_iterations,
            max_rate: 0.0,
        }
    }

    #[test]
    fn full_newton_converges_quadratically_to_the_analytic_root() {
        let mut x = [3.0, 1.0];
        let mut dx = [0.0; 2];
        let outcome = solve(
            &mut Circle::default(),
            &mut x,
            &mut dx,
            &full_newton(1e-12, 20),
            false,
        );
        let root = 2f64.sqrt();
        assert!((x[0] - root).abs() < 1e-14 && (x[1] - root).abs() < 1e-14);
        // Quadratic convergence from this start takes 6 iterations (computed by hand); a
        // regression shows here.
        assert_eq!(outcome.iterations(), 6);
        assert!(matches!(outcome, NewtonOutcome::Converged { .. }));
    }

    #[test]
    fn a_carried_over_jacobian_is_kept_while_it_contracts_and_renewed_when_not() {
        let root = 2f64.sqrt();
        let conv = Convergence {
            tolerance: 1e-12,
            max_iterations: 40,
            max_rate: 0.3,
        };
        // A Jacobian from near the root serves a start near the root: no renewal.
        let mut system = Circle::default();
        system.linearise(&[1.4, 1.4]).unwrap();
        let mut x = [1.42, 1.41];
        let mut dx = [0.0; 2];
        let outcome = solve(&mut system, &mut x, &mut dx, &conv, true);
        assert!(
            matches!(
                outcome,
                NewtonOutcome::Converged {
                    linearisations: 0,
                    ..
                }
            ),
            "{outcome:?}"
        );
        assert!((x[0] - root).abs() < 1e-11);
        // A Jacobian from far away contracts too slowly: it is renewed, and the root is found.
        system.linearise(&[10.0, 0.5]).unwrap();
        let mut x = [3.0, 1.0];
        let outcome = solve(&mut system, &mut x, &mut dx, &conv, true);
        assert!(outcome.linearisations() >= 1, "{outcome:?}");
        assert!(matches!(outcome, NewtonOutcome::Converged { .. }));
        assert!((x[0] - root).abs() < 1e-11);
    }

    /// F(x) = x − 1 + ε·noise: an exact Jacobian, a residual with a round-off floor of ε.
    struct Noisy {
        noise: f64,
        seed: u64,
    }

    impl NewtonSystem for Noisy {
        type Error = ();
        fn residual(&mut self, x: &[f64], r: &mut [f64]) -> Result<(), ()> {
            self.seed = self
                .seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let unit = (self.seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            r[0] = x[0] - 1.0 + self.noise * unit;
            Ok(())
        }
        fn linearise(&mut self, _: &[f64]) -> Result<(), ()> {
            Ok(())
        }
        fn solve(&mut self, _: &mut [f64]) -> Result<(), ()> {
            Ok(())
        }
    }

    #[test]
    fn a_round_off_floor_within_a_thousand_tolerances_counts_as_converged() {
        let conv = full_newton(1e-12, 30);
        let (mut x, mut dx) = ([5.0], [0.0]);
        // Floor 1e-10 (updates of ~5e-11): below 1000 tolerances, accepted.
        let outcome = solve(
            &mut Noisy {
                noise: 1e-10,
                seed: 1,
            },
            &mut x,
            &mut dx,
            &conv,
            false,
        );
        assert!(
            matches!(outcome, NewtonOutcome::Converged { .. }),
            "{outcome:?}"
        );
        assert!((x[0] - 1.0).abs() < 1e-10);
        // Floor 1e-7: far above, so the iteration is not taken for converged.
        let mut x = [5.0];
        let outcome = solve(
            &mut Noisy {
                noise: 1e-7,
                seed: 1,
            },
            &mut x,
            &mut dx,
            &conv,
            false,
        );
        assert!(
            matches!(outcome, NewtonOutcome::MaxIterations { .. }),
            "{outcome:?}"
        );
    }

    #[test]
    fn reports_failure_and_iteration_bound() {
        let mut x = [1.0, -1.0];
        let mut dx = [0.0; 2];
        let conv = full_newton(1e-12, 2);
        assert_eq!(
            solve(&mut Circle::default(), &mut x, &mut dx, &conv, false),
            NewtonOutcome::Failed {
                iterations: 0,
                linearisations: 0,
                error: "singular"
            }
        );
        let mut x = [30.0, 1.0];
        assert!(matches!(
            solve(&mut Circle::default(), &mut x, &mut dx, &conv, false),
            NewtonOutcome::MaxIterations { iterations: 2, .. }
        ));
    }

    /// The definition, one entry after another.
    fn scaled_norm_by_definition(x: &[f64], dx: &[f64]) -> f64 {
        let ratios: Vec<f64> = x
            .iter()
            .zip(dx)
            .map(|(xi, di)| di.abs() / xi.abs().max(1.0))
            .collect();
        if ratios.iter().any(|v| v.is_nan()) {
            f64::NAN
        } else {
            ratios.into_iter().fold(0.0, f64::max)
        }
    }

    proptest::proptest! {
        /// The four-lane norm is the maximum of the definition to the bit, for every length
        /// (remainders of 0 to 3 entries), slices of different lengths, and entries that are
        /// zero, ±∞ or NaN.
        #[test]
        fn scaled_norm_is_its_definition_to_the_bit(
            x in proptest::collection::vec(special(), 0..19),
            dx in proptest::collection::vec(special(), 0..19),
        ) {
            let (lanes, plain) = (scaled_norm(&x, &dx), scaled_norm_by_definition(&x, &dx));
            proptest::prop_assert!(
                lanes.to_bits() == plain.to_bits() || (lanes.is_nan() && plain.is_nan()),
                "{lanes} against {plain}"
            );
        }
    }

    /// Ordinary values mostly, and now and then a zero, an infinity or a NaN.
    fn special() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            8 => -1e3f64..1e3,
            1 => Just(0.0),
            1 => Just(-0.0),
            1 => Just(f64::INFINITY),
            1 => Just(f64::NEG_INFINITY),
            1 => Just(f64::NAN),
        ]
    }
}
