//! The curved-beam finite elements alone (paper, eq. (2) and its weak form in section 3)
//! against the analytic solution for a uniform load and an end force f₀, with the paper's
//! boundary conditions: w(x') = w(R) = 0, moment-free ends, end shear f₀.

#[path = "support/beam_reference.rs"]
mod beam_reference;

use beam_reference::curved_beam;
use shell_bearing::model::beam::BeamOperator;
use shell_bearing::model::{Mesh, NodeVar};
use shell_bearing::numerics::{BandLu, BandMatrix};

const R: f64 = 3.0;
const FRACTION: f64 = 0.44;

/// Solves the beam rows for (w, w') at uniform pressure p = 1 − q and end force f₀; returns
/// the nodal deflections and slopes.
fn solve_beam(
    mesh: &Mesh,
    rigidity: f64,
    curvature: f64,
    load: f64,
    end_force: f64,
) -> (Vec<f64>, Vec<f64>) {
    let beam = BeamOperator::new(mesh, rigidity, curvature);
    let nodes = mesh.nodes.len();
    let index = |j: usize, var: NodeVar| 2 * j + usize::from(var == NodeVar::Slope);
    let pressure = 1.0 - load;
    // The rows are linear in (w, w'): F(W) = K W + F(0).
    let mut rhs = vec![0.0; 2 * nodes];
    beam.residual(
        |_, _| 0.0,
        |_| pressure,
        end_force,
        |j, var, v| rhs[index(j, var)] -= v,
    );
    let mut k = BandMatrix::zeros(2 * nodes, 3, 3);
    beam.jacobian(|(j, rv), (l, cv), v| {
        if cv != NodeVar::Pressure {
            k.add(index(j, rv), index(l, cv), v)
        }
    });
    BandLu::factor(&k).unwrap().solve(&mut rhs);
    let w = (0..nodes)
        .map(|j| rhs[index(j, NodeVar::Deflection)])
        .collect();
    let s = (0..nodes).map(|j| rhs[index(j, NodeVar::Slope)]).collect();
    (w, s)
}

fn nodal_error(mesh: &Mesh, curvature: f64) -> (f64, f64) {
    let (rigidity, load, end_force) = (1.0, -0.7, 0.3);
    let exact = curved_beam(rigidity, curvature, R * FRACTION, R, load, end_force);
    let (w, s) = solve_beam(mesh, rigidity, curvature, load, end_force);
    let mut errors = (0.0f64, 0.0f64);
    for (j, &x) in mesh.nodes.iter().enumerate() {
        errors.0 = errors.0.max((w[j] - exact.deflection(x)).abs());
        errors.1 = errors.1.max((s[j] - exact.slope(x)).abs());
    }
    errors
}

#[test]
fn beam_matches_the_analytic_curved_beam_at_fourth_order() {
    let exact = curved_beam(1.0, 0.5, R * FRACTION, R, -0.7, 0.3);
    let scale = (0..=300)
        .map(|k| exact.deflection(R * k as f64 / 300.0).abs())
        .fold(0.0, f64::max);
    for grading in [1.0, 4.0] {
        let errors: Vec<(f64, f64)> = [10, 20, 40, 80]
            .iter()
            .map(|&j| nodal_error(&Mesh::new(j, R, FRACTION, grading), 0.5))
            .collect();
        eprintln!(
            "grading {grading}: nodal (w, w') errors for J = 10..80: {errors:?}, max |w| {scale}"
        );
        // At the paper's J = 40 the deflection is right to 1e-6 of its size on a uniform
        // mesh (measured 7e-7) and 2e-6 on the default graded one (measured 1.4e-6: its
        // leading part has intervals of 0.11 against 0.075).
        let bound = if grading == 1.0 { 1e-6 } else { 2e-6 };
        assert!(errors[2].0 < bound * scale, "{errors:?}");
        for pair in errors.windows(2) {
            for (coarse, fine) in [(pair[0].0, pair[1].0), (pair[0].1, pair[1].1)] {
                let order = (coarse / fine).log2();
                // Hermite cubics: O(h⁴) at the nodes; the graded mesh's x' node moves a
                // little as J changes, so allow 3.5.
                assert!(order > 3.5, "order {order}, errors {errors:?}");
            }
        }
    }
}

#[test]
fn straight_beam_nodal_values_are_exact() {
    // κ = 0: the element equations are exact for the uniform load (the Hermite cubics contain
    // the Green's function's pieces), so the nodal values match to round-off.
    let mesh = Mesh::new(12, R, FRACTION, 4.0);
    let (w_err, s_err) = nodal_error(&mesh, 0.0);
    assert!(w_err < 1e-12 && s_err < 1e-12, "{w_err:e} {s_err:e}");
}
