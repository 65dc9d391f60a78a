//! The finite-length film's part of the discretised system (docs/model.md §10): the rows of
//! eq. (1) across the width ([`FiniteFilm`]), the rows of the axial mean pressure that load
//! the beam (2), the shells (9)-(10) and the journal (3)-(4), the journal's tilt, and the
//! film's moments.
//!
//! On the finite film the node unknown p_j ([`NodeVar::Pressure`]) is the axial mean
//! p̄_j = Σ_m μ_m p_{j,m} (μ the trapezium weights over the width, p = 1 at the sides), an
//! algebraic row of its own; every equation of the long film that takes p_j takes p̄_j, so
//! that the shell stays the paper's curved beam, uniform across its width and loaded by the
//! mean of the film's excess pressure. The film at (x_j, z_m) is
//!
//! h_{j,m} = h_j + z_m t_j,  t_j = τ_y sin θ_j − τ_x cos θ_j,
//!
//! h_j the film of eq. (8) at the mid-plane and (τ_x, τ_y) = (ψ_x, ψ_y)·B/c the journal's
//! tilt about x and y: the journal's axis at z sits at (x_S + z τ_y, y_S − z τ_x), and the
//! film at θ grows along +(sin θ, cos θ) (docs/model.md §1.1).

use super::finite_film::{AxialMesh, BoundaryFlows, FiniteFilm, XBoundary};
use super::layout::{Layout, NodeVar, ShaftVar, ShellVar, TiltVar};
use super::reynolds::{FilmVar, Part};
use super::system::{Discretisation, JacobianTarget, Level, Slot, Weights};
use crate::numerics::Scalar;

/// The thinnest film and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinFilm {
    /// h, in units of c.
    pub value: f64,
    /// Shell index, from 0.
    pub shell: usize,
    /// Arclength on that shell.
    pub x: f64,
    /// Across the width, in units of B from the mid-plane: 0 on the long film and on a
    /// straight journal, ±ζ at a side of a tilted one.
    pub z: f64,
    /// θ there (radians, not reduced to [0, 2π)).
    pub angle: f64,
}

impl Discretisation {
    /// The thinnest film over all shells at `x` (at mesh nodes; across the width too, on the
    /// finite film); the first of equal ones.
    pub fn min_film(&self, x: &[f64]) -> MinFilm {
        (0..self.layout.shells)
            .map(|shell| self.shell_min_film(x, shell))
            .reduce(|best, next| if next.value < best.value { next } else { best })
            .expect("a bearing has shells")
    }

    /// The thinnest film on `shell` at `x`.
    pub fn shell_min_film(&self, x: &[f64], shell: usize) -> MinFilm {
        let mut best = (f64::INFINITY, 0);
        for j in 0..self.layout.nodes {
            let h = self.thinnest_film(x, shell, j);
            if h < best.0 {
                best = (h, j);
            }
        }
        let (value, j) = best;
        let at = self.mesh.nodes[j];
        MinFilm {
            value,
            shell,
            x: at,
            z: self.thinnest_side(x, shell, j),
            angle: self.geometry.angle(shell, at),
        }
    }

    /// Where across the width the film at node j of `shell` is thinnest: the mid-plane
    /// (z = 0) on the long film and a straight journal, the side z = ∓ζ where a tilt thins
    /// it.
    pub fn thinnest_side(&self, x: &[f64], shell: usize, j: usize) -> f64 {
        match &self.axial {
            Some(axial) => {
                let slope = self.tilt_slope(x, shell, j);
                if slope == 0.0 {
                    0.0
                } else {
                    -axial.half_width() * slope.signum()
                }
            }
            None => 0.0,
        }
    }

    /// A state of this (finite) film from `x`, a state of the long film `long` of the same
    /// shells and mesh: every unknown of the long film kept, p_j as the axial mean, spread
    /// across the width as 1 + (p_j − 1)φ(z) with φ ∝ 1 − (z/ζ)² (mean 1), the tilt the
    /// parameters'. A starting point for the finite film's Newton iteration.
    pub fn lift_long_state(&self, long: &Discretisation, x: &[f64]) -> Vec<f64> {
        let (l, from) = (&self.layout, &long.layout);
        assert!(
            !from.is_finite() && from.shells == l.shells && from.nodes == l.nodes,
            "a long film of the same shells and mesh"
        );
        let axial = self.finite();
        let zeta = axial.half_width();
        let shape: Vec<f64> = axial
            .nodes
            .iter()
            .map(|z| 1.0 - (z / zeta).powi(2))
            .collect();
        let mean: f64 = shape
            .iter()
            .zip(&axial.mean_weights)
            .map(|(s, w)| s * w)
            .sum();
        let mut out = self.initial_state();
        copy_long_unknowns(from, x, l, &mut out);
        for shell in 0..l.shells {
            for j in 0..l.nodes {
                let excess = x[from.mesh(shell, j, NodeVar::Pressure)] - 1.0;
                for m in 1..=l.axial {
                    out[l.axial_pressure(shell, j, m)] = 1.0 + excess * shape[m] / mean;
                }
            }
        }
        out
    }

    /// The long film's state `long` of this finite film's state `x`: every unknown but the
    /// axial pressures and the tilt, p_j the axial mean (the inverse of
    /// [`Discretisation::lift_long_state`] where the pressure is ambient).
    pub fn long_state_of(&self, long: &Discretisation, x: &[f64]) -> Vec<f64> {
        let (l, to) = (&self.layout, &long.layout);
        assert!(
            !to.is_finite() && to.shells == l.shells && to.nodes == l.nodes,
            "a long film of the same shells and mesh"
        );
        let mut out = vec![0.0; to.len()];
        copy_long_unknowns(l, x, to, &mut out);
        out
    }

    /// The finite film's axial mesh (`None`: the long film).
    pub fn axial_mesh(&self) -> Option<&AxialMesh> {
        self.axial.as_ref()
    }

    fn finite(&self) -> &AxialMesh {
        self.axial
            .as_ref()
            .expect("the finite film's rows on a long film")
    }

    /// (τ_x, τ_y) in `x`: the journal's tilt (zero for the long film, which has no width).
    pub fn tilt(&self, x: &[f64]) -> [f64; 2] {
        let l = &self.layout;
        if l.is_finite() {
            [x[l.tilt(TiltVar::X)], x[l.tilt(TiltVar::Y)]]
        } else {
            [0.0; 2]
        }
    }

    /// t_j = τ_y sin θ_j − τ_x cos θ_j: how the film at node j of `shell` changes across the
    /// width, per unit z.
    #[inline]
    pub fn tilt_slope(&self, x: &[f64], shell: usize, j: usize) -> f64 {
        let l = &self.layout;
        if !l.is_finite() {
            return 0.0;
        }
        let k = shell * l.nodes + j;
        x[l.tilt(TiltVar::Y)] * self.sin[k] - x[l.tilt(TiltVar::X)] * self.cos[k]
    }

    /// h_{j,m} = h_j + z_m t_j, the film at axial node m of node j.
    #[inline]
    pub fn film_at(&self, x: &[f64], shell: usize, j: usize, m: usize) -> f64 {
        x[self.layout.mesh(shell, j, NodeVar::Film)]
            + self.finite().nodes[m] * self.tilt_slope(x, shell, j)
    }

    /// The thinnest film across the width at node j of `shell`: h_j, or h_j − ζ|t_j| on a
    /// tilted journal (the film is linear in z).
    #[inline]
    pub fn thinnest_film(&self, x: &[f64], shell: usize, j: usize) -> f64 {
        let h = x[self.layout.mesh(shell, j, NodeVar::Film)];
        match &self.axial {
            Some(axial) => h - axial.half_width() * self.tilt_slope(x, shell, j).abs(),
            None => h,
        }
    }

    /// The pressure at axial node m of node j: the unknown inside, 1 at the sides.
    #[inline]
    pub fn axial_pressure(&self, x: &[f64], shell: usize, j: usize, m: usize) -> f64 {
        let l = &self.layout;
        if m == 0 || m > l.axial {
            1.0
        } else {
            x[l.axial_pressure(shell, j, m)]
        }
    }

    /// ∂p̄_c/∂(τ_x, τ_y) at node j of `shell`: the asperity pressure's axial mean
    /// ([`Discretisation::asperity_pressure`]) by the tilt, zero on the long film.
    pub fn asperity_tilt_slopes(&self, x: &[f64], shell: usize, j: usize) -> [f64; 2] {
        let Some(axial) = &self.axial else {
            return [0.0; 2];
        };
        let h = x[self.layout.mesh(shell, j, NodeVar::Film)];
        let slope = self.tilt_slope(x, shell, j);
        let by_z: f64 = axial
            .nodes
            .iter()
            .zip(&axial.mean_weights)
            .map(|(z, weight)| weight * z * self.contact.pressure(h + z * slope).1)
            .sum();
        let [sin, cos] = self.direction(shell, j);
        [-by_z * cos, by_z * sin]
    }

    /// Eq. (1) across the width on one shell at bearing number Λ.
    pub fn finite_film(&self, bearing_number: f64) -> FiniteFilm<'_> {
        FiniteFilm {
            x: &self.mesh.nodes,
            boundary: XBoundary::Ambient,
            axial: self.finite(),
            bearing_number,
            squeeze_number: self.params.squeeze_number,
            couette: self.params.couette_scheme,
        }
    }

    /// Where r_{j,m} of `shell` sits in [`super::system::OldLevel::axial_rate`].
    #[inline]
    fn rate_index(&self, shell: usize, j: usize, m: usize) -> usize {
        (shell * self.layout.nodes + j) * (self.finite().cells() + 1) + m
    }

    /// The rates r_{j,m} of every shell at `x` into `out` (the explicit level of a step).
    pub(super) fn finite_old_rates(&self, x: &[f64], bearing_number: f64, out: &mut Vec<f64>) {
        let l = &self.layout;
        out.clear();
        out.resize(l.shells * l.nodes * (self.finite().cells() + 1), 0.0);
        let film = self.finite_film(bearing_number);
        for shell in 0..l.shells {
            film.rates(
                |j, m| self.axial_pressure(x, shell, j, m),
                |j, m| self.film_at(x, shell, j, m),
                |j, m, rate| out[self.rate_index(shell, j, m)] = rate,
            );
        }
    }

    /// The storage σ p_{j,m} h_{j,m} on the finite film's differential rows.
    pub(super) fn finite_storage(&self, x: &[f64], out: &mut [f64]) {
        let l = &self.layout;
        let film = self.finite_film(0.0);
        for shell in 0..l.shells {
            for j in 1..l.nodes - 1 {
                for m in 1..=l.axial {
                    out[l.axial_pressure(shell, j, m)] = film.storage(
                        self.axial_pressure(x, shell, j, m),
                        self.film_at(x, shell, j, m),
                    );
                }
            }
        }
    }

    /// The rows of `shell`'s axial pressures (p = 1 at the edges, eq. (1) inside) and of its
    /// axial mean pressures, combined as `level` says.
    pub(super) fn finite_film_residual(
        &self,
        x: &[f64],
        shell: usize,
        bearing_number: f64,
        level: Level<'_>,
        out: &mut [f64],
    ) {
        let l = &self.layout;
        let axial = self.finite();
        let film = self.finite_film(bearing_number);
        let p = |j, m| self.axial_pressure(x, shell, j, m);
        let h = |j, m| self.film_at(x, shell, j, m);
        for m in 1..=l.axial {
            for j in [0, l.nodes - 1] {
                out[l.axial_pressure(shell, j, m)] = p(j, m) - 1.0;
            }
        }
        film.rates(p, h, |j, m, rate| {
            out[l.axial_pressure(shell, j, m)] = match level {
                Level::Steady => rate,
                Level::Step { old, dt, theta } => {
                    let storage = film.storage(p(j, m), h(j, m));
                    let old_storage = film.storage(
                        self.axial_pressure(&old.state, shell, j, m),
                        self.film_at(&old.state, shell, j, m),
                    );
                    let old_rate = old.axial_rate[self.rate_index(shell, j, m)];
                    storage - old_storage - dt * (theta * rate + (1.0 - theta) * old_rate)
                }
            };
        });
        for j in 0..l.nodes {
            let mean: f64 = (0..=axial.cells())
                .map(|m| axial.mean_weights[m] * p(j, m))
                .sum();
            out[l.mesh(shell, j, NodeVar::Pressure)] =
                x[l.mesh(shell, j, NodeVar::Pressure)] - mean;
        }
    }

    /// The derivatives of [`Discretisation::finite_film_residual`]'s rows of `shell`, with
    /// weights (a, b) on storage and rate, into `target`: on the axial pressures, on h (each
    /// h_{k,n} is h_k plus the tilt's part) and on the tilt.
    pub(super) fn finite_film_jacobian<T: Scalar, S: JacobianTarget<T>>(
        &self,
        x: &[f64],
        shell: usize,
        bearing_number: f64,
        weights: Weights<T>,
        target: &mut S,
    ) {
        let l = &self.layout;
        let axial = self.finite();
        let cells = axial.cells();
        let film = self.finite_film(bearing_number);
        for m in 1..cells {
            for j in [0, l.nodes - 1] {
                target.add_slot(l, shell, Slot::Axial(j, m), Slot::Axial(j, m), T::ONE);
            }
        }
        film.derivatives(
            |j, m| self.axial_pressure(x, shell, j, m),
            |j, m| self.film_at(x, shell, j, m),
            |(j, m), (k, n), var, part, value| {
                let weight = match part {
                    Part::Storage => weights.storage,
                    Part::Rate => weights.rate,
                    Part::Algebraic => T::ONE,
                };
                let value = weight * T::of_real(value);
                let row = Slot::Axial(j, m);
                match var {
                    FilmVar::Pressure => {
                        if n != 0 && n != cells {
                            target.add_slot(l, shell, row, Slot::Axial(k, n), value);
                        }
                    }
                    FilmVar::Film => {
                        target.add_slot(l, shell, row, Slot::Node(k, NodeVar::Film), value);
                        let z = axial.nodes[n];
                        if z != 0.0 {
                            let [sin, cos] = self.direction(shell, k);
                            target.add_tilt(
                                l,
                                shell,
                                row,
                                TiltVar::X,
                                value * T::of_real(-z * cos),
                            );
                            target.add_tilt(l, shell, row, TiltVar::Y, value * T::of_real(z * sin));
                        }
                    }
                }
            },
        );
        for j in 0..l.nodes {
            let mean = Slot::Node(j, NodeVar::Pressure);
            target.add_slot(l, shell, mean, mean, T::ONE);
            for m in 1..cells {
                target.add_slot(
                    l,
                    shell,
                    mean,
                    Slot::Axial(j, m),
                    T::of_real(-axial.mean_weights[m]),
                );
            }
        }
    }

    /// Q's entries on the tilt of the rows (9), (10) and the journal's (with a free shaft)
    /// where the asperities of a tilted journal touch: their pressure's mean depends on the
    /// tilt.
    pub(super) fn tilt_border_jacobian<T: Scalar>(
        &self,
        x: &[f64],
        weights: Weights<T>,
        free: bool,
        q: &mut nalgebra::DMatrix<T>,
    ) {
        let l = &self.layout;
        let columns = [l.border_tilt(TiltVar::X), l.border_tilt(TiltVar::Y)];
        for shell in 0..l.shells {
            for j in 0..l.nodes {
                let by_tilt = self.asperity_tilt_slopes(x, shell, j);
                if by_tilt == [0.0; 2] {
                    continue;
                }
                let k = shell * l.nodes + j;
                let mut rows = vec![
                    (
                        l.border_shell(shell, ShellVar::F1),
                        T::of_real(-self.moment_weight[k]),
                    ),
                    (
                        l.border_shell(shell, ShellVar::F2),
                        T::of_real(-self.radial_weight[k]),
                    ),
                ];
                if free {
                    let direction = self.direction(shell, j);
                    let scale = self.params.journal_coefficient * self.mesh.weights[j];
                    rows.push((
                        l.border_shaft(ShaftVar::U),
                        weights.rate * T::of_real(scale * direction[0]),
                    ));
                    rows.push((
                        l.border_shaft(ShaftVar::V),
                        weights.rate * T::of_real(scale * direction[1]),
                    ));
                }
                for (row, value) in rows {
                    for (column, d) in columns.iter().zip(by_tilt) {
                        q[(row, *column)] += value * T::of_real(d);
                    }
                }
            }
        }
    }

    /// The moments of the film (and asperity) pressure on the journal about the axes x and y
    /// through the journal's centre in the bearing's mid-plane, in units of p_a B² d (the
    /// force unit times B): (M_x, M_y) = Σᵢ ∫∫ q z (−cos θ, sin θ) dx dz/(2ζ), with
    /// q = p − 1 + p_c the pressure that loads the journal. Zero for the long film.
    pub fn film_moment(&self, x: &[f64]) -> [f64; 2] {
        let Some(axial) = &self.axial else {
            return [0.0; 2];
        };
        let l = &self.layout;
        let mut moment = [0.0; 2];
        for shell in 0..l.shells {
            for j in 0..l.nodes {
                let first: f64 = (0..=axial.cells())
                    .map(|m| {
                        let q = self.axial_pressure(x, shell, j, m) - 1.0
                            + self.contact.pressure(self.film_at(x, shell, j, m)).0;
                        axial.mean_weights[m] * axial.nodes[m] * q
                    })
                    .sum();
                let [sin, cos] = self.direction(shell, j);
                let weighted = self.mesh.weights[j] * first;
                moment[0] -= weighted * cos;
                moment[1] += weighted * sin;
            }
        }
        moment
    }

    /// What leaves `shell`'s film through its edges and sides in unit time at bearing number
    /// Λ ([`FiniteFilm::flows`]).
    pub fn film_flows(&self, x: &[f64], shell: usize, bearing_number: f64) -> BoundaryFlows {
        self.finite_film(bearing_number).flows(
            |j, m| self.axial_pressure(x, shell, j, m),
            |j, m| self.film_at(x, shell, j, m),
        )
    }

    /// The gas `shell`'s control volumes hold, Σ σ p h Δx Δz ([`FiniteFilm::mass`]).
    pub fn film_mass(&self, x: &[f64], shell: usize) -> f64 {
        self.finite_film(0.0).mass(
            |j, m| self.axial_pressure(x, shell, j, m),
            |j, m| self.film_at(x, shell, j, m),
        )
    }
}

/// Copies the unknowns both films have, from `x` laid out by `from` into `out` laid out by
/// `to` (one of them the long film's): w', w, p (the axial mean on the finite film) and h
/// at every node, and the long film's border, 9N + 4 (the tilt is the finite film's alone).
fn copy_long_unknowns(from: &Layout, x: &[f64], to: &Layout, out: &mut [f64]) {
    for shell in 0..to.shells {
        for j in 0..to.nodes {
            for var in [
                NodeVar::Slope,
                NodeVar::Deflection,
                NodeVar::Pressure,
                NodeVar::Film,
            ] {
                out[to.mesh(shell, j, var)] = x[from.mesh(shell, j, var)];
            }
        }
    }
    let border = from.border_len().min(to.border_len());
    out[to.mesh_len()..to.mesh_len() + border]
        .copy_from_slice(&x[from.mesh_len()..from.mesh_len() + border]);
}
