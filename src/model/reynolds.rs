//! The finite-volume discretisation of the compressible Reynolds equation (paper, eq. (1)
//! and scheme (15)).
//!
//! In conservation form f_x + w_t = 0 with the mass flux f = Λph − ph³ ∂p/∂x and w = σph.
//! (Eq. (1) as printed has ph ∂p/∂x on its right; the flux of the numerical method, the
//! standard gas-bearing equation and this code use ph³.) On the interval (x_j, x_{j+1}):
//!
//! f_{j+½} = Λ(ph)_j − ½[(ph³)_j + (ph³)_{j+1}] (p_{j+1} − p_j)/(x_{j+1} − x_j),
//!
//! the Couette term upwinded (the surface moves towards +x, so Λ ≥ 0) and the Poiseuille term
//! central with (ph³) averaged. Node j (1 ≤ j ≤ J−1) then satisfies
//!
//! σ[(ph)_j^{n+1} − (ph)_j^n] = c_j [θ D_j^{n+1} + (1−θ) D_j^n],  D_j = f_{j−½} − f_{j+½},
//!
//! c_j = 2Δt/(x_{j+1} − x_{j−1}), θ the implicitness; p_0 = p_J = 1. Summing over j gives the
//! paper's discrete conservation law exactly.

use super::mesh::Mesh;

/// f_{j+½} and its partial derivatives with respect to (p_j, h_j, p_{j+1}, h_{j+1}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntervalFlux {
    /// The flux f_{j+½}.
    pub value: f64,
    /// ∂f/∂p_j, ∂f/∂h_j, ∂f/∂p_{j+1}, ∂f/∂h_{j+1}.
    pub gradient: [f64; 4],
}

/// The mass flux through the interval of length `length` between nodes with pressures and
/// films (p_l, h_l) and (p_r, h_r), at bearing number Λ.
#[inline]
pub fn interval_flux(
    bearing_number: f64,
    length: f64,
    left: (f64, f64),
    right: (f64, f64),
) -> IntervalFlux {
    let (pl, hl) = left;
    let (pr, hr) = right;
    let (hl2, hr2) = (hl * hl, hr * hr);
    let (hl3, hr3) = (hl2 * hl, hr2 * hr);
    let mean = 0.5 * (pl * hl3 + pr * hr3);
    let slope = (pr - pl) / length;
    let value = bearing_number * pl * hl - mean * slope;
    let gradient = [
        bearing_number * hl - 0.5 * hl3 * slope + mean / length,
        bearing_number * pl - 1.5 * pl * hl2 * slope,
        -0.5 * hr3 * slope - mean / length,
        -1.5 * pr * hr2 * slope,
    ];
    IntervalFlux { value, gradient }
}

/// Interval fluxes f_{j+½}, j = 0..J−1, for nodal pressures and films.
pub fn fluxes(
    mesh: &Mesh,
    bearing_number: f64,
    pressure: &[f64],
    film: &[f64],
    out: &mut Vec<f64>,
) {
    out.clear();
    out.extend((0..mesh.intervals()).map(|j| {
        interval_flux(
            bearing_number,
            mesh.interval(j),
            (pressure[j], film[j]),
            (pressure[j + 1], film[j + 1]),
        )
        .value
    }));
}

/// c_j = 2Δt/(x_{j+1} − x_{j−1}) for an interior node j.
#[inline]
pub fn node_factor(mesh: &Mesh, j: usize, dt: f64) -> f64 {
    2.0 * dt / (mesh.nodes[j + 1] - mesh.nodes[j - 1])
}

/// The paper's discrete conservation law: Σ_{j=1}^{J−1} w_j (x_{j+1} − x_{j−1})/2, the mass
/// held by the interior control volumes, with w = σph.
pub fn interior_mass(mesh: &Mesh, squeeze_number: f64, pressure: &[f64], film: &[f64]) -> f64 {
    (1..mesh.intervals())
        .map(|j| {
            squeeze_number * pressure[j] * film[j] * 0.5 * (mesh.nodes[j + 1] - mesh.nodes[j - 1])
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flux_gradient_matches_central_differences() {
        let (lambda, length) = (19.0, 0.07);
        let point = [1.3, 2.1, 1.7, 1.9];
        let f = |v: &[f64; 4]| interval_flux(lambda, length, (v[0], v[1]), (v[2], v[3])).value;
        let analytic = interval_flux(lambda, length, (point[0], point[1]), (point[2], point[3]));
        for k in 0..4 {
            let e = 1e-6;
            let (mut plus, mut minus) = (point, point);
            plus[k] += e;
            minus[k] -= e;
            let numeric = (f(&plus) - f(&minus)) / (2.0 * e);
            assert!(
                (numeric - analytic.gradient[k]).abs() < 1e-6 * numeric.abs().max(1.0),
                "{k}: {numeric} vs {}",
                analytic.gradient[k]
            );
        }
    }
}
