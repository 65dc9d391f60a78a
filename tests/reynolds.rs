//! Scheme (15) alone, on fixed rigid films, against independent references:
//! - the steady pressure against a shooting solution of the flux equation Λph − ph³p' = Q,
//!   with the error falling at the scheme's order (1: the Couette term is upwinded) as J
//!   doubles;
//! - the paper's discrete conservation law in a transient, to round-off;
//! - the small-Λ limit against the incompressible linear slider.

#[path = "support/reynolds_reference.rs"]
mod reynolds_reference;

use reynolds_reference::{incompressible_linear_slider, steady_reynolds};
use shell_bearing::model::Mesh;
use shell_bearing::model::reynolds::{FilmVar, ReynoldsStep, interior_mass, interval_flux};
use shell_bearing::numerics::{BandLu, BandMatrix};

/// The unloaded film of the paper's shells: c_M ± s/2 = 6 at the leading edge, 2 at the
/// trailing edge, linear in between (the linear slider).
const H_IN: f64 = 6.0;
const H_OUT: f64 = 2.0;
const LENGTH: f64 = 3.0;

fn slider(x: f64) -> f64 {
    H_IN + (H_OUT - H_IN) * x / LENGTH
}

/// One step of the scheme from `p` (old level, films `h_old`) to films `h_new`, solved by
/// Newton to round-off with the scheme's own Jacobian (the h columns are not needed: h is
/// given). Returns the new pressures.
fn step(scheme: &ReynoldsStep, p_old: &[f64], h_old: &[f64], h_new: &[f64]) -> Vec<f64> {
    let n = p_old.len();
    let mut old_divergence = vec![0.0; n];
    scheme.divergence(|j| p_old[j], |j| h_old[j], &mut old_divergence);
    let mut p = p_old.to_vec();
    for _ in 0..50 {
        let mut residual = vec![0.0; n];
        scheme.residual(
            |j| p[j],
            |j| h_new[j],
            |j| p_old[j] * h_old[j],
            &old_divergence,
            |j, v| residual[j] = v,
        );
        let mut jacobian = BandMatrix::zeros(n, 1, 1);
        scheme.jacobian(
            |j| p[j],
            |j| h_new[j],
            |j, k, var, v| {
                if var == FilmVar::Pressure {
                    jacobian.add(j, k, v)
                }
            },
        );
        let mut dx: Vec<f64> = residual.iter().map(|r| -r).collect();
        BandLu::factor(&jacobian).unwrap().solve(&mut dx);
        let update = dx.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        for (pj, d) in p.iter_mut().zip(&dx) {
            *pj += d;
        }
        if update < 1e-15 {
            return p;
        }
    }
    panic!("Newton did not converge");
}

/// The steady state of the scheme: time steps of growing length until p stops changing.
fn steady_fv(mesh: &Mesh, bearing_number: f64) -> Vec<f64> {
    let h: Vec<f64> = mesh.nodes.iter().map(|&x| slider(x)).collect();
    let mut p = vec![1.0; h.len()];
    let mut dt = 0.01;
    for _ in 0..200 {
        let scheme = ReynoldsStep {
            mesh,
            bearing_number,
            squeeze_number: 1.0,
            implicitness: 1.0,
            dt,
        };
        let next = step(&scheme, &p, &h, &h);
        let change = next
            .iter()
            .zip(&p)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        p = next;
        if change < 1e-14 {
            return p;
        }
        dt *= 2.0;
    }
    panic!("no steady state");
}

fn max_error(mesh: &Mesh, p: &[f64], reference: impl Fn(f64) -> f64) -> f64 {
    mesh.nodes
        .iter()
        .zip(p)
        .fold(0.0, |m, (&x, &pj)| f64::max(m, (pj - reference(x)).abs()))
}

#[test]
fn steady_pressure_converges_to_the_shooting_solution_at_first_order() {
    let lambda = 19.0;
    let reference = steady_reynolds(lambda, LENGTH, &slider);
    let errors: Vec<f64> = [20, 40, 80, 160, 320]
        .iter()
        .map(|&j| {
            let mesh = Mesh::new(j, LENGTH, 0.44, 4.0);
            max_error(&mesh, &steady_fv(&mesh, lambda), |x| {
                reference.pressure_at(x)
            })
        })
        .collect();
    let peak = (0..=300)
        .map(|k| reference.pressure_at(LENGTH * k as f64 / 300.0))
        .fold(0.0, f64::max);
    eprintln!("steady Λ = 19: max errors for J = 20..320: {errors:?} (peak p = {peak})");
    // The scheme is consistent: at J = 40 (the paper's mesh) the error is a few per cent
    // of the pressure rise, and it halves with each doubling (order 1 within ±0.15).
    assert!(
        errors[1] < 0.05 * (peak - 1.0),
        "errors {errors:?}, peak {peak}"
    );
    for pair in errors.windows(2).skip(1) {
        let order = (pair[0] / pair[1]).log2();
        assert!(
            (order - 1.0).abs() < 0.15,
            "observed order {order}, errors {errors:?}"
        );
    }
}

#[test]
fn discrete_conservation_law_holds_to_round_off_in_a_transient() {
    let mesh = Mesh::new(40, LENGTH, 0.44, 4.0);
    let (sigma, lambda, theta, dt) = (1.0, 19.0, 0.5, 0.002);
    let film = |x: f64, t: f64| slider(x) * (1.0 + 0.2 * (5.0 * t).sin());
    let mut p = vec![1.0; mesh.nodes.len()];
    let scheme = ReynoldsStep {
        mesh: &mesh,
        bearing_number: lambda,
        squeeze_number: sigma,
        implicitness: theta,
        dt,
    };
    let boundary_flux = |p: &[f64], h: &[f64]| {
        let last = mesh.intervals() - 1;
        let f = |j: usize| {
            interval_flux(lambda, mesh.interval(j), (p[j], h[j]), (p[j + 1], h[j + 1])).value
        };
        f(0) - f(last)
    };
    let mut worst: f64 = 0.0;
    for n in 0..400 {
        let t = n as f64 * dt;
        let h_old: Vec<f64> = mesh.nodes.iter().map(|&x| film(x, t)).collect();
        let h_new: Vec<f64> = mesh.nodes.iter().map(|&x| film(x, t + dt)).collect();
        let next = step(&scheme, &p, &h_old, &h_new);
        let before = interior_mass(&mesh, sigma, &p, &h_old);
        let after = interior_mass(&mesh, sigma, &next, &h_new);
        let inflow =
            dt * (theta * boundary_flux(&next, &h_new) + (1.0 - theta) * boundary_flux(&p, &h_old));
        worst = worst.max((after - before - inflow).abs() / after);
        p = next;
    }
    eprintln!("conservation: worst relative imbalance {worst:e}");
    assert!(worst < 1e-13, "relative imbalance {worst:e}");
    // The transient did something: the pressure has risen well above ambient.
    assert!(p.iter().cloned().fold(0.0, f64::max) > 1.5);
}

#[test]
fn small_bearing_number_approaches_the_incompressible_slider() {
    // p = 1 + ΛP + O(Λ²); at Λ = 1e-4 the O(Λ) part of (p−1)/Λ − P is below 1e-7, so what
    // remains is the scheme's O(h) error, which must fall by half with each doubling of J.
    let lambda = 1e-4;
    let errors: Vec<f64> = [80, 160, 320]
        .iter()
        .map(|&j| {
            let mesh = Mesh::new(j, LENGTH, 0.44, 4.0);
            let p = steady_fv(&mesh, lambda);
            let scaled: Vec<f64> = p.iter().map(|pj| (pj - 1.0) / lambda).collect();
            max_error(&mesh, &scaled, |x| {
                incompressible_linear_slider(H_IN, H_OUT, LENGTH, x)
            })
        })
        .collect();
    let peak = (0..=300)
        .map(|k| incompressible_linear_slider(H_IN, H_OUT, LENGTH, LENGTH * k as f64 / 300.0))
        .fold(0.0, f64::max);
    eprintln!("Λ = 1e-4: max |(p-1)/Λ - P| for J = 80, 160, 320: {errors:?} (peak P = {peak})");
    assert!(errors[1] < 0.02 * peak, "errors {errors:?}, peak {peak}");
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!(
            (order - 1.0).abs() < 0.15,
            "observed order {order}, errors {errors:?}"
        );
    }
}
