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
//! central with (ph³) averaged. As an option ([`CouetteScheme::SecondOrder`], the parameter
//! `couette_scheme`) the Couette term is averaged too, Λ·½[(ph)_j + (ph)_{j+1}]: second order
//! in the mesh where the paper's is first (docs/performance.md, "Accuracy per cost"); it
//! reaches the same two nodes, so the Jacobian keeps its band. Node j (1 ≤ j ≤ J−1) then
//! satisfies
//!
//! σ[(ph)_j^{n+1} − (ph)_j^n] = c_j [θ D_j^{n+1} + (1−θ) D_j^n],  D_j = f_{j−½} − f_{j+½},
//!
//! c_j = 2Δt/(x_{j+1} − x_{j−1}), θ the implicitness; p_0 = p_J = 1. Summing over j gives the
//! paper's discrete conservation law exactly.
//!
//! The same rows in the form of a differential-algebraic system (docs/model.md §4.2,
//! [`Reynolds`]): node j's storage is w_j = σ p_j h_j and its rate is
//! f_j = 2 D_j/(x_{j+1} − x_{j−1}), so that dw_j/dt = f_j; the step's row is the θ-method
//! w_j − w_j^n − Δt[θ f_j + (1−θ) f_j^n] of that system, and the steady row is f_j = 0.

use super::mesh::Mesh;
use super::parameters::{Kind, ParameterValue};

/// How the Couette flux Λph through an interval is taken from the nodes (the parameter
/// `couette_scheme`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CouetteScheme {
    /// From the node behind, Λ(ph)_j: the paper's scheme (15), first order in the mesh.
    #[default]
    Upwind,
    /// Λ·½[(ph)_j + (ph)_{j+1}], the mean of the interval's two nodes, as the Poiseuille
    /// term takes p h³: second order in the mesh ([`interval_flux_with`]). Unlike the upwind
    /// flux it is not monotone where the cell Péclet number ΛΔx/(p h²) exceeds 2 (thin films
    /// on coarse meshes).
    SecondOrder,
}

impl CouetteScheme {
    /// The names of the choices, by index.
    pub const NAMES: &'static [&'static str] = &["upwind", "second_order"];
}

impl ParameterValue for CouetteScheme {
    const KIND: Kind = Kind::Choice(CouetteScheme::NAMES);
    fn to_number(self) -> f64 {
        match self {
            CouetteScheme::Upwind => 0.0,
            CouetteScheme::SecondOrder => 1.0,
        }
    }
    fn from_number(v: f64) -> Self {
        if v == 1.0 {
            CouetteScheme::SecondOrder
        } else {
            CouetteScheme::Upwind
        }
    }
}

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
    interval_flux_with(CouetteScheme::Upwind, bearing_number, length, left, right)
}

/// [`interval_flux`] with the Couette term of `scheme`: upwind (the paper's, from the left
/// node) or the mean of the two nodes; the Poiseuille term is the same for both.
#[inline(always)]
pub fn interval_flux_with(
    scheme: CouetteScheme,
    bearing_number: f64,
    length: f64,
    left: (f64, f64),
    right: (f64, f64),
) -> IntervalFlux {
    let (pl, hl) = left;
    let (pr, hr) = right;
    // The Couette flux Λph and its derivatives by (p_l, h_l, p_r, h_r).
    let (couette, d) = match scheme {
        CouetteScheme::Upwind => (
            bearing_number * pl * hl,
            [bearing_number * hl, bearing_number * pl, 0.0, 0.0],
        ),
        CouetteScheme::SecondOrder => {
            let half = 0.5 * bearing_number;
            (
                half * (pl * hl + pr * hr),
                [half * hl, half * pl, half * hr, half * pr],
            )
        }
    };
    let (hl2, hr2) = (hl * hl, hr * hr);
    let (hl3, hr3) = (hl2 * hl, hr2 * hr);
    let mean = 0.5 * (pl * hl3 + pr * hr3);
    let slope = (pr - pl) / length;
    IntervalFlux {
        value: couette - mean * slope,
        gradient: [
            d[0] - 0.5 * hl3 * slope + mean / length,
            d[1] - 1.5 * pl * hl2 * slope,
            d[2] - 0.5 * hr3 * slope - mean / length,
            d[3] - 1.5 * pr * hr2 * slope,
        ],
    }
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

/// A mesh unknown that the Reynolds rows depend on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilmVar {
    /// p_k.
    Pressure,
    /// h_k.
    Film,
}

/// Which part of a differential row a Jacobian entry belongs to: the storage w or the rate f
/// of dw/dt = f (docs/model.md §4.2). Algebraic rows have neither.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// ∂w/∂y.
    Storage,
    /// ∂f/∂y.
    Rate,
    /// ∂g/∂y of an algebraic row (here the edge conditions p_0 = p_J = 1).
    Algebraic,
}

/// 2/(x_{j+1} − x_{j−1}) for an interior node j: the rate is this times D_j.
#[inline]
pub fn rate_factor(mesh: &Mesh, j: usize) -> f64 {
    2.0 / (mesh.nodes[j + 1] - mesh.nodes[j - 1])
}

/// The Reynolds equation (1) by scheme (15) on one shell as a differential-algebraic system:
/// interior nodes j = 1..J−1 have storage w_j = σ p_j h_j and rate
/// f_j = 2 D_j/(x_{j+1} − x_{j−1}) (dw_j/dt = f_j); the edge rows are p_0 − 1 = 0 and
/// p_J − 1 = 0. The one implementation of these rows: [`ReynoldsStep`] is the θ-method of it,
/// and the steady problem and the linear analysis take its parts directly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reynolds<'a> {
    /// The shell's mesh.
    pub mesh: &'a Mesh,
    /// Λ.
    pub bearing_number: f64,
    /// σ.
    pub squeeze_number: f64,
    /// How the Couette flux is taken from the nodes.
    pub couette: CouetteScheme,
}

impl Reynolds<'_> {
    #[inline(always)]
    fn flux(&self, j: usize, p: &impl Fn(usize) -> f64, h: &impl Fn(usize) -> f64) -> IntervalFlux {
        interval_flux_with(
            self.couette,
            self.bearing_number,
            self.mesh.interval(j),
            (p(j), h(j)),
            (p(j + 1), h(j + 1)),
        )
    }

    /// w = σph, the storage of a node.
    #[inline]
    pub fn storage(&self, p: f64, h: f64) -> f64 {
        self.squeeze_number * (p * h)
    }

    /// f_j = 2 D_j/(x_{j+1} − x_{j−1}), the rate of interior node j from its divergence D_j.
    #[inline]
    pub fn rate(&self, j: usize, divergence: f64) -> f64 {
        rate_factor(self.mesh, j) * divergence
    }

    /// Calls `row(j, D_j)` for every interior node j = 1..J−1, D_j = f_{j−½} − f_{j+½}.
    #[inline(always)]
    pub fn divergences(
        &self,
        p: impl Fn(usize) -> f64,
        h: impl Fn(usize) -> f64,
        mut row: impl FnMut(usize, f64),
    ) {
        let last = self.mesh.intervals();
        let mut previous = 0.0;
        for j in 0..last {
            let flux = self.flux(j, &p, &h).value;
            if j >= 1 {
                row(j, previous - flux);
            }
            previous = flux;
        }
    }

    /// Calls `add(j, k, var, part, value)` for every nonzero of the rows' derivatives: the
    /// storage ∂w_j/∂(p_j, h_j) and the rate ∂f_j/∂(p_k, h_k) of the interior rows, and the
    /// edge rows' ∂(p − 1)/∂p = 1 (an entry may come in several parts, to be summed).
    pub fn derivatives(
        &self,
        p: impl Fn(usize) -> f64,
        h: impl Fn(usize) -> f64,
        mut add: impl FnMut(usize, usize, FilmVar, Part, f64),
    ) {
        let last = self.mesh.intervals();
        add(0, 0, FilmVar::Pressure, Part::Algebraic, 1.0);
        add(last, last, FilmVar::Pressure, Part::Algebraic, 1.0);
        for j in 1..last {
            add(
                j,
                j,
                FilmVar::Pressure,
                Part::Storage,
                self.squeeze_number * h(j),
            );
            add(
                j,
                j,
                FilmVar::Film,
                Part::Storage,
                self.squeeze_number * p(j),
            );
        }
        const VARS: [(usize, FilmVar); 4] = [
            (0, FilmVar::Pressure),
            (0, FilmVar::Film),
            (1, FilmVar::Pressure),
            (1, FilmVar::Film),
        ];
        for interval in 0..last {
            let gradient = self.flux(interval, &p, &h).gradient;
            // f_{j+½} enters D_j with − and D_{j+1} with +.
            if interval >= 1 {
                let factor = -rate_factor(self.mesh, interval);
                for ((offset, var), g) in VARS.iter().zip(gradient) {
                    add(interval, interval + offset, *var, Part::Rate, factor * g);
                }
            }
            if interval + 1 < last {
                let factor = rate_factor(self.mesh, interval + 1);
                for ((offset, var), g) in VARS.iter().zip(gradient) {
                    add(
                        interval + 1,
                        interval + offset,
                        *var,
                        Part::Rate,
                        factor * g,
                    );
                }
            }
        }
    }
}

/// Scheme (15) on one shell over one step, with the paper's upwind Couette flux: the rows
/// R_j, j = 0..J, that the step's p and h must zero. Edge rows are p_0 − 1 and p_J − 1; interior rows are the θ-method of
/// [`Reynolds`], w_j − w_j^n − Δt[θ f_j + (1−θ) f_j^n], which is
/// σ[(ph)_j − (ph)_j^n] − c_j[θ D_j + (1−θ) D_j^n] with c_j = 2Δt/(x_{j+1} − x_{j−1}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReynoldsStep<'a> {
    /// The shell's mesh.
    pub mesh: &'a Mesh,
    /// Λ.
    pub bearing_number: f64,
    /// σ.
    pub squeeze_number: f64,
    /// θ of the θ-method.
    pub implicitness: f64,
    /// Δt.
    pub dt: f64,
}

impl ReynoldsStep<'_> {
    /// The rows this step discretises in time.
    pub fn system(&self) -> Reynolds<'_> {
        Reynolds {
            mesh: self.mesh,
            bearing_number: self.bearing_number,
            squeeze_number: self.squeeze_number,
            couette: CouetteScheme::Upwind,
        }
    }

    /// D_j = f_{j−½} − f_{j+½} at every node (zero at the edges), for the explicit level.
    pub fn divergence(&self, p: impl Fn(usize) -> f64, h: impl Fn(usize) -> f64, out: &mut [f64]) {
        let last = self.mesh.intervals();
        out[0] = 0.0;
        out[last] = 0.0;
        self.system().divergences(p, h, |j, d| out[j] = d);
    }

    /// Calls `out(j, R_j)` for j = 0..=J. `old_mass(j)` is (ph)_j^n and `old_divergence[j]`
    /// is D_j^n.
    pub fn residual(
        &self,
        p: impl Fn(usize) -> f64,
        h: impl Fn(usize) -> f64,
        old_mass: impl Fn(usize) -> f64,
        old_divergence: &[f64],
        mut out: impl FnMut(usize, f64),
    ) {
        let last = self.mesh.intervals();
        let theta = self.implicitness;
        let system = self.system();
        out(0, p(0) - 1.0);
        out(last, p(last) - 1.0);
        system.divergences(&p, &h, |j, divergence| {
            let storage = system.storage(p(j), h(j));
            let old_storage = self.squeeze_number * old_mass(j);
            let rate = system.rate(j, divergence);
            let old_rate = system.rate(j, old_divergence[j]);
            out(
                j,
                storage - old_storage - self.dt * (theta * rate + (1.0 - theta) * old_rate),
            );
        });
    }

    /// Calls `add(j, k, var, ∂R_j/∂var_k)` for every nonzero of the Jacobian (an entry may
    /// come in several parts, to be summed).
    pub fn jacobian(
        &self,
        p: impl Fn(usize) -> f64,
        h: impl Fn(usize) -> f64,
        mut add: impl FnMut(usize, usize, FilmVar, f64),
    ) {
        let rate_weight = -self.implicitness * self.dt;
        self.system()
            .derivatives(p, h, |j, k, var, part, value| match part {
                Part::Storage | Part::Algebraic => add(j, k, var, value),
                Part::Rate => add(j, k, var, rate_weight * value),
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flux_gradient_matches_central_differences() {
        for scheme in [CouetteScheme::Upwind, CouetteScheme::SecondOrder] {
            gradient_matches(scheme);
        }
    }

    fn gradient_matches(scheme: CouetteScheme) {
        let (lambda, length) = (19.0, 0.07);
        let point = [1.3, 2.1, 1.7, 1.9];
        let flux =
            |v: &[f64; 4]| interval_flux_with(scheme, lambda, length, (v[0], v[1]), (v[2], v[3]));
        let f = |v: &[f64; 4]| flux(v).value;
        let analytic = flux(&point);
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
