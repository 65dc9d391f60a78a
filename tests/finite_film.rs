//! The finite-length film (docs/model.md §10) against independent references: the classical
//! small-eccentricity solution of the plain gas journal bearing of finite length (its first
//! order perturbation solved analytically in z), for the journal displaced and tilted; the
//! orders of convergence in both mesh directions; the infinitely long film as the limit of a
//! lengthening bearing, at the rate the perturbation solution gives; and the conservation of
//! mass with the side flow.

use nalgebra::{Complex, DMatrix, DVector};
use shell_bearing::model::finite_film::{AxialMesh, FilmModel, FiniteFilm, XBoundary};
use shell_bearing::model::mesh::Mesh;
use shell_bearing::model::reynolds::{CouetteScheme, FilmVar, Part, Reynolds};
use shell_bearing::model::{ContactModes, StepInputs};
use shell_bearing::numerics::{BandLu, BandMatrix};

/// The steady pressures of `film` with the film thickness `h(j, m)` held, by Newton's method
/// from p = 1 with a dense LU of the Jacobian (on a circle the Jacobian is not banded):
/// p(j, m) for the interior axial nodes, p = 1 at the sides and, on a shell, at the edges.
fn steady_dense(film: &FiniteFilm, h: &dyn Fn(usize, usize) -> f64) -> Vec<Vec<f64>> {
    let (nx, cells) = (film.x_nodes(), film.axial.cells());
    let rows: Vec<usize> = film.row_nodes().collect();
    let index = |j: usize, m: usize| {
        rows.iter()
            .position(|&r| r == j)
            .map(|k| k * (cells - 1) + m - 1)
    };
    let n = rows.len() * (cells - 1);
    let mut p = vec![vec![1.0; cells + 1]; nx];
    for _ in 0..8 {
        let pressure = |j: usize, m: usize| p[j][m];
        let mut residual = DVector::zeros(n);
        film.rates(pressure, h, |j, m, rate| {
            residual[index(j, m).unwrap()] = rate
        });
        let mut jacobian = DMatrix::zeros(n, n);
        film.derivatives(pressure, h, |(j, m), (k, q), var, part, value| {
            if var == FilmVar::Pressure
                && part == Part::Rate
                && let Some(col) = index(k, q).filter(|_| q != 0 && q != cells)
            {
                jacobian[(index(j, m).unwrap(), col)] += value;
            }
        });
        let update = jacobian.lu().solve(&(-residual)).expect("regular");
        for (k, &j) in rows.iter().enumerate() {
            for m in 1..cells {
                p[j][m] += update[k * (cells - 1) + m - 1];
            }
        }
        if update.amax() < 1e-15 {
            break;
        }
    }
    p
}

/// The plain bearing's perturbation: the film h₀(1 + ε cos φ) (`tilted` false: the journal
/// displaced by ε h₀) or h₀ + ε z cos φ (`tilted`: the journal tilted), φ = x/ρ.
struct Plain {
    lambda: f64,
    /// ρ = R_j/B.
    radius: f64,
    film: f64,
    half_width: f64,
}

impl Plain {
    /// a = iΛ/(ρh₀²) and k² = 1/ρ² + a of the first-order equation P'' − k²P = a·s(z), s = 1
    /// (displaced) or z/h₀ (tilted).
    fn coefficients(&self) -> (Complex<f64>, Complex<f64>) {
        let a = Complex::new(0.0, self.lambda / (self.radius * self.film * self.film));
        (a, (a + 1.0 / (self.radius * self.radius)).sqrt())
    }

    /// The amplitude P(z) of p − 1 = ε Re(P(z) e^{iφ}), from the analytic solution with
    /// P(±ζ) = 0: −(a/k²)(1 − cosh kz/cosh kζ) displaced, −(a/(k²h₀))(z − ζ sinh kz/sinh kζ)
    /// tilted.
    fn analytic(&self, z: f64, tilted: bool) -> Complex<f64> {
        let (a, k) = self.coefficients();
        let zeta = self.half_width;
        if tilted {
            -(a / (k * k * self.film)) * (z - zeta * (k * z).sinh() / (k * zeta).sinh())
        } else {
            -(a / (k * k)) * (1.0 - (k * z).cosh() / (k * zeta).cosh())
        }
    }

    /// P(z_m) from the discrete solution on `nx` nodes around the circle and `cells` axial
    /// cells: the first Fourier coefficient of (p − 1)/ε at each axial node.
    fn discrete(&self, nx: usize, cells: usize, tilted: bool) -> (AxialMesh, Vec<Complex<f64>>) {
        let period = 2.0 * std::f64::consts::PI * self.radius;
        let x: Vec<f64> = (0..nx).map(|j| period * j as f64 / nx as f64).collect();
        let axial = AxialMesh::new(cells, self.half_width, 4.0);
        let film = FiniteFilm {
            x: &x,
            boundary: XBoundary::Periodic { period },
            axial: &axial,
            bearing_number: self.lambda,
            squeeze_number: 1.0,
            couette: CouetteScheme::SecondOrder,
        };
        let epsilon = 1e-7;
        let h = |j: usize, m: usize| {
            let wave = (x[j] / self.radius).cos();
            if tilted {
                self.film + epsilon * axial.nodes[m] * wave
            } else {
                self.film * (1.0 + epsilon * wave)
            }
        };
        let p = steady_dense(&film, &h);
        let amplitudes = (0..=cells)
            .map(|m| {
                (0..nx).fold(Complex::new(0.0, 0.0), |sum, j| {
                    let phase = Complex::new(0.0, -x[j] / self.radius).exp();
                    sum + phase * (p[j][m] - 1.0) * (2.0 / (nx as f64 * epsilon))
                })
            })
            .collect();
        (axial, amplitudes)
    }

    /// The largest |P_discrete − P_analytic| over the axial nodes, relative to max |P|.
    fn error(&self, nx: usize, cells: usize, tilted: bool) -> f64 {
        let (axial, discrete) = self.discrete(nx, cells, tilted);
        let scale = axial
            .nodes
            .iter()
            .map(|&z| self.analytic(z, tilted).norm())
            .fold(0.0, f64::max);
        axial
            .nodes
            .iter()
            .zip(&discrete)
            .map(|(&z, d)| (d - self.analytic(z, tilted)).norm() / scale)
            .fold(0.0, f64::max)
    }
}

#[test]
fn the_plain_bearing_matches_the_small_eccentricity_solution_displaced_and_tilted() {
    // The reference design's journal (ρ = R_j/B = 2, ζ = d/(2B) = 1.5) at Λ = 19 with a
    // mean film of 2 c. The discrete solution is second order in both directions (the
    // second-order Couette flux), so halving both meshes divides the error by about 4.
    let plain = Plain {
        lambda: 19.0,
        radius: 2.0,
        film: 2.0,
        half_width: 1.5,
    };
    for tilted in [false, true] {
        let coarse = plain.error(36, 8, tilted);
        let fine = plain.error(72, 16, tilted);
        eprintln!("tilted {tilted}: error {coarse:.3e} -> {fine:.3e}");
        // Measured 2.0e-3 (displaced) and 9.8e-3 (tilted, whose z-profile is steeper).
        let bound = if tilted { 2e-2 } else { 4e-3 };
        assert!(fine < bound, "tilted {tilted}: {fine:e}");
        assert!(
            coarse / fine > 3.2 && coarse / fine < 4.8,
            "tilted {tilted}: error ratio {}",
            coarse / fine
        );
    }
}

/// The nodes of a shell of arclength 3 graded geometrically, the first interval 4 times
/// the last (the map of docs/model.md §4.1 without the spring contact moved onto a node, so
/// that refining by 2 refines one smooth map), and their trapezium weights.
fn graded(intervals: usize) -> (Vec<f64>, Vec<f64>) {
    let a: f64 = 0.25;
    let nodes: Vec<f64> = (0..=intervals)
        .map(|j| 3.0 * (1.0 - a.powf(j as f64 / intervals as f64)) / (1.0 - a))
        .collect();
    let mut weights = vec![0.0; intervals + 1];
    for j in 0..intervals {
        let half = 0.5 * (nodes[j + 1] - nodes[j]);
        weights[j] += half;
        weights[j + 1] += half;
    }
    (nodes, weights)
}

/// A shell's film held at the unloaded wedge of the paper's case (c_M ± s/2 at the edges,
/// 6 c falling to 2 c) with the journal tilted by τ (h changes by τ z cos x across the
/// width), at Λ = 19: its steady pressures by Newton's method with banded LU (the unknowns
/// node by node, the axial ones inside), and the mean load Σ ω_j μ_m (p − 1).
fn shell_load(
    intervals: usize,
    cells: usize,
    half_width: f64,
    scheme: CouetteScheme,
    tilt: f64,
) -> f64 {
    let (nodes, weights) = graded(intervals);
    let axial = AxialMesh::new(cells, half_width, 4.0);
    let film = FiniteFilm {
        x: &nodes,
        boundary: XBoundary::Ambient,
        axial: &axial,
        bearing_number: 19.0,
        squeeze_number: 1.0,
        couette: scheme,
    };
    let h = |j: usize, m: usize| {
        let x = nodes[j];
        6.0 - 4.0 * x / 3.0 + tilt * axial.nodes[m] * x.cos()
    };
    let width = cells - 1;
    let n = (intervals - 1) * width;
    let index = |j: usize, m: usize| (j - 1) * width + m - 1;
    let mut p = vec![vec![1.0; cells + 1]; intervals + 1];
    for _ in 0..30 {
        let pressure = |j: usize, m: usize| p[j][m];
        let mut residual = vec![0.0; n];
        film.rates(pressure, h, |j, m, rate| residual[index(j, m)] = -rate);
        let mut jacobian = BandMatrix::zeros(n, width, width);
        film.derivatives(pressure, h, |(j, m), (k, q), var, part, value| {
            let inside = k >= 1 && k < intervals && q >= 1 && q < cells;
            if var == FilmVar::Pressure && part == Part::Rate && inside {
                jacobian.add(index(j, m), index(k, q), value);
            }
        });
        BandLu::factor(&jacobian)
            .expect("regular")
            .solve(&mut residual);
        let mut largest = 0.0f64;
        for j in 1..intervals {
            for m in 1..cells {
                p[j][m] += residual[index(j, m)];
                largest = largest.max(residual[index(j, m)].abs());
            }
        }
        if largest < 1e-13 {
            break;
        }
    }
    (0..=intervals)
        .map(|j| {
            let mean: f64 = (0..=cells)
                .map(|m| axial.mean_weights[m] * (p[j][m] - 1.0))
                .sum();
            weights[j] * mean
        })
        .sum()
}

/// The long film's load Σ ω_j (p_j − 1) on the same wedge: scheme (15) solved steady by
/// Newton's method (the library's one-dimensional rows, written apart from the 2-D ones).
fn long_load(intervals: usize) -> f64 {
    let (nodes, weights) = graded(intervals);
    let mesh = Mesh {
        nodes,
        contact_node: intervals / 2,
        weights,
    };
    let film = Reynolds {
        mesh: &mesh,
        bearing_number: 19.0,
        squeeze_number: 1.0,
        couette: CouetteScheme::Upwind,
    };
    let h = |j: usize| 6.0 - 4.0 * mesh.nodes[j] / 3.0;
    let mut p = vec![1.0; intervals + 1];
    for _ in 0..30 {
        let mut residual = vec![0.0; intervals - 1];
        film.divergences(|j| p[j], h, |j, d| residual[j - 1] = -film.rate(j, d));
        let mut jacobian = BandMatrix::zeros(intervals - 1, 1, 1);
        film.derivatives(
            |j| p[j],
            h,
            |j, k, var, part, value| {
                let inside = j >= 1 && j < intervals && k >= 1 && k < intervals;
                if var == FilmVar::Pressure && part == Part::Rate && inside {
                    jacobian.add(j - 1, k - 1, value);
                }
            },
        );
        BandLu::factor(&jacobian)
            .expect("regular")
            .solve(&mut residual);
        for j in 1..intervals {
            p[j] += residual[j - 1];
        }
        if residual.iter().all(|d| d.abs() < 1e-13) {
            break;
        }
    }
    (0..=intervals)
        .map(|j| mesh.weights[j] * (p[j] - 1.0))
        .sum()
}

/// The ratio of successive differences of `values` on meshes refined by 2 each: 2^order.
fn ratios(values: &[f64]) -> Vec<f64> {
    let differences: Vec<f64> = values.windows(2).map(|w| w[0] - w[1]).collect();
    differences.windows(2).map(|d| d[0] / d[1]).collect()
}

#[test]
fn the_finite_film_converges_at_the_schemes_order_in_both_directions() {
    // Across x (8 axial cells): first order with the paper's upwind Couette flux, second with
    // the averaged one; across z (J = 40): second order, the axial flux being central. The
    // ratio of successive differences of the mean load is 2^order.
    let tilt = 0.3;
    for (scheme, expected) in [
        (CouetteScheme::Upwind, 2.0),
        (CouetteScheme::SecondOrder, 4.0),
    ] {
        let loads: Vec<f64> = [20, 40, 80, 160]
            .iter()
            .map(|&j| shell_load(j, 8, 1.5, scheme, tilt))
            .collect();
        let r = ratios(&loads);
        eprintln!("{scheme:?} across x: loads {loads:?}, ratios {r:?}");
        let last = r[r.len() - 1];
        assert!(
            (last / expected - 1.0).abs() < 0.15,
            "{scheme:?} across x: ratio {last}, expected {expected}"
        );
    }
    let loads: Vec<f64> = [4, 8, 16, 32]
        .iter()
        .map(|&m| shell_load(40, m, 1.5, CouetteScheme::Upwind, tilt))
        .collect();
    let r = ratios(&loads);
    eprintln!("across z: loads {loads:?}, ratios {r:?}");
    let last = r[r.len() - 1];
    assert!((last / 4.0 - 1.0).abs() < 0.15, "across z: ratio {last}");
}

#[test]
fn the_finite_film_tends_to_the_long_one_as_the_bearing_lengthens() {
    // Side leakage takes the load of a boundary layer of fixed width at each side, so the
    // load's deficit against the long film falls as 1/ζ (the plain bearing's mean
    // 1 − tanh(kζ)/(kζ) of the perturbation solution): halving it as ζ doubles, with the axial
    // cells doubled too so that the side layers keep their resolution.
    let long = long_load(40);
    let deficits: Vec<f64> = [(2.0, 16), (4.0, 32), (8.0, 64), (16.0, 128)]
        .iter()
        .map(|&(zeta, cells)| 1.0 - shell_load(40, cells, zeta, CouetteScheme::Upwind, 0.0) / long)
        .collect();
    eprintln!("long {long}, deficits {deficits:?}");
    assert!(deficits.iter().all(|&d| d > 0.0), "{deficits:?}");
    for pair in deficits.windows(2).skip(1) {
        let ratio = pair[0] / pair[1];
        assert!(
            (ratio / 2.0 - 1.0).abs() < 0.05,
            "deficits {deficits:?}: ratio {ratio}"
        );
    }
}

/// The l = 120 start-up on the finite film (J = 12, 6 axial cells) after 100 steps, the
/// journal tilted by `tilt`.
fn finite_start_up(tilt: [f64; 2]) -> shell_bearing::Bearing {
    let mut bearing = shell_bearing::Bearing::new(shell_bearing::Parameters {
        intervals: 12,
        film_model: FilmModel::Finite,
        axial_cells: 6,
        tilt_x: tilt[0],
        tilt_y: tilt[1],
        ..shell_bearing::Parameters::paper(120.0)
    })
    .unwrap();
    for _ in 0..100 {
        bearing.step().unwrap();
    }
    bearing
}

#[test]
fn the_finite_film_conserves_mass_with_the_side_flow_included() {
    // Weighted by the control volumes Δx_jΔz_m and summed, the step's rows of eq. (1) are
    // the change of the gas held plus Δt times what leaves through the edges and the sides
    // (θ-weighted): an identity of the scheme at any state, to round-off, and so the discrete
    // conservation law wherever the rows are solved.
    let bearing = finite_start_up([0.2, -0.1]);
    let disc = bearing.discretisation();
    let l = disc.layout;
    let (dt, lambda, theta) = (0.002, 19.0, disc.params.implicitness);
    let old = disc.old_level(bearing.state(), lambda);
    let inputs = StepInputs {
        dt,
        bearing_number: lambda,
        load: [0.0, 120.0],
        tilt: [0.2, -0.1],
    };
    let axial = disc.axial_mesh().unwrap();
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    // The state after a step, and an arbitrary one near it.
    let mut stepped = bearing.clone();
    stepped.step().unwrap();
    let arbitrary: Vec<f64> = stepped
        .state()
        .iter()
        .map(|v| v * (1.0 + 1e-2 * next()))
        .collect();
    for (x, what) in [
        (stepped.state().to_vec(), "solved"),
        (arbitrary, "arbitrary"),
    ] {
        let mut residual = vec![0.0; l.len()];
        disc.residual(
            &x,
            &old,
            &inputs,
            &ContactModes::all_closed(l.shells),
            &mut residual,
        );
        for shell in 0..l.shells {
            let film = disc.finite_film(lambda);
            let weighted: f64 = film
                .row_nodes()
                .flat_map(|j| (1..axial.cells()).map(move |m| (j, m)))
                .map(|(j, m)| {
                    residual[l.axial_pressure(shell, j, m)] * film.x_volume(j) * axial.volume(m)
                })
                .sum();
            let (after, before) = (
                disc.film_mass(&x, shell),
                disc.film_mass(bearing.state(), shell),
            );
            let out = theta * disc.film_flows(&x, shell, lambda).total()
                + (1.0 - theta) * disc.film_flows(bearing.state(), shell, lambda).total();
            let law = after - before + dt * out;
            assert!(
                (weighted - law).abs() < 1e-13 * before,
                "{what}, shell {}: rows {weighted:e}, mass change and flows {law:e}",
                shell + 1
            );
            if what == "solved" {
                let flows = disc.film_flows(&x, shell, lambda);
                eprintln!(
                    "shell {}: mass {after:.6}, change {:e}, flows {flows:?}",
                    shell + 1,
                    after - before
                );
                assert!(law.abs() < 1e-9 * before, "shell {}: {law:e}", shell + 1);
            }
        }
    }
}

#[test]
fn a_straight_journal_feels_no_moment_from_the_symmetric_film() {
    // No tilt: the film, the axial mesh and so the pressures are symmetric about the
    // mid-plane, and the moments vanish to round-off (against force × half width); a tilt
    // gives moments of the size of that product.
    let scale = |b: &shell_bearing::Bearing| {
        let f = b.film_force();
        f[0].hypot(f[1]) * b.discretisation().params.half_width()
    };
    let straight = finite_start_up([0.0, 0.0]);
    let m = straight.discretisation().film_moment(straight.state());
    assert!(m[0].hypot(m[1]) < 1e-13 * scale(&straight), "{m:?}");
    let tilted = finite_start_up([0.3, 0.0]);
    let m = tilted.discretisation().film_moment(tilted.state());
    eprintln!("moment {m:?} against {}", scale(&tilted));
    assert!(m[0].hypot(m[1]) > 1e-3 * scale(&tilted), "{m:?}");
}

/// The force per unit width f(z_m) on the journal at each axial node of a bearing's state:
/// Σ over the shells' nodes of ω_j q_{j,m} (sin θ_j, cos θ_j), q = p − 1 + p_c.
fn force_across_the_width(bearing: &shell_bearing::Bearing) -> Vec<[f64; 2]> {
    let (disc, x) = (bearing.discretisation(), bearing.state());
    let axial = disc.axial_mesh().unwrap();
    (0..=axial.cells())
        .map(|m| {
            let mut f = [0.0; 2];
            for shell in 0..disc.layout.shells {
                for j in 0..disc.layout.nodes {
                    let q = disc.axial_pressure(x, shell, j, m) - 1.0
                        + disc
                            .asperity_contact()
                            .pressure(disc.film_at(x, shell, j, m))
                            .0;
                    let [sin, cos] = disc.direction(shell, j);
                    f[0] += disc.mesh.weights[j] * q * sin;
                    f[1] += disc.mesh.weights[j] * q * cos;
                }
            }
            f
        })
        .collect()
}

#[test]
fn the_moments_are_the_first_moments_of_the_force_along_the_width() {
    // The moment about the mid-plane is ∫ z dF(z) over the width, F(z) the force on the
    // journal between the side −ζ and z: by parts, ζ(F(ζ) + F(−ζ)) − ∫F dz with F(−ζ) = 0,
    // so (M_x, M_y) = (−(ζF_y(ζ) − ∫F_y dz), ζF_x(ζ) − ∫F_x dz)/(2ζ). F from the force per
    // unit width by the trapezium rule, cumulatively, and ∫F dz likewise: a second route to
    // the moments, second order in the axial mesh, against film_moment's ∫ z f dz. Their
    // difference falls by about 4 when the axial cells double, and F(ζ)/(2ζ) is the force.
    let tilted = |cells: usize| {
        let mut bearing = shell_bearing::Bearing::new(shell_bearing::Parameters {
            intervals: 12,
            film_model: FilmModel::Finite,
            axial_cells: cells,
            tilt_x: 0.3,
            tilt_y: -0.2,
            ..shell_bearing::Parameters::paper(120.0)
        })
        .unwrap();
        for _ in 0..100 {
            bearing.step().unwrap();
        }
        bearing
    };
    let mut differences = Vec::new();
    for cells in [8, 16, 32] {
        let bearing = tilted(cells);
        let disc = bearing.discretisation();
        let axial = disc.axial_mesh().unwrap();
        let zeta = axial.half_width();
        let f = force_across_the_width(&bearing);
        let (mut cumulative, mut integral) = ([0.0; 2], [0.0; 2]);
        for m in 0..axial.cells() {
            let dz = axial.interval(m);
            let before = cumulative;
            for k in 0..2 {
                cumulative[k] += 0.5 * dz * (f[m][k] + f[m + 1][k]);
                integral[k] += 0.5 * dz * (before[k] + cumulative[k]);
            }
        }
        let width = 2.0 * zeta;
        let force = bearing.film_force();
        for k in 0..2 {
            assert!(
                (cumulative[k] / width - force[k]).abs() < 1e-12 * force[0].hypot(force[1]),
                "{cells} cells: force {k} {} against {}",
                cumulative[k] / width,
                force[k]
            );
        }
        let by_parts = [
            -(zeta * cumulative[1] - integral[1]) / width,
            (zeta * cumulative[0] - integral[0]) / width,
        ];
        let moment = disc.film_moment(bearing.state());
        let difference = (by_parts[0] - moment[0]).hypot(by_parts[1] - moment[1]);
        let size = moment[0].hypot(moment[1]);
        eprintln!("{cells} cells: moment {moment:?}, by parts {by_parts:?}, apart {difference:e}");
        differences.push(difference / size);
    }
    // Measured: 6.6e-2, 1.7e-2 and 4.2e-3 of the moment at 8, 16 and 32 cells (ratios 3.87,
    // 3.97), both routes tending to the same moment.
    let finest = differences[differences.len() - 1];
    assert!(finest < 1e-2, "{differences:?}");
    for pair in differences.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (ratio / 4.0 - 1.0).abs() < 0.15,
            "{differences:?}: ratio {ratio}"
        );
    }
}

#[test]
fn at_rest_the_finite_film_sits_where_the_long_one_does() {
    // At Λ = 0 the film's pressure is ambient whatever its length: the journal rests on the
    // asperities at the same place with the same contact force on both films (the paper's
    // design 20 mm long at l = 180, where shell 1 is clear of its spring and its neighbour
    // and Newton's Jacobian singular), and so does a journal continued down to rest from a
    // flying equilibrium.
    use shell_bearing::analysis::{Equilibrium, OperatingPoint};
    let at = |film| {
        let params = shell_bearing::Parameters {
            film_model: film,
            axial_length: 0.02,
            ..shell_bearing::Parameters::paper(180.0)
        };
        let rest = OperatingPoint {
            load: [0.0, 180.0],
            bearing_number: 0.0,
        };
        let direct = Equilibrium::solve(&params, rest).unwrap();
        let flying = Equilibrium::solve(
            &params,
            OperatingPoint {
                bearing_number: 2.0,
                ..rest
            },
        )
        .unwrap();
        let continued = flying.continue_to(rest).unwrap();
        (direct, continued)
    };
    let (long, _) = at(FilmModel::Long);
    for eq in <[_; 2]>::from(at(FilmModel::Finite)) {
        for (a, b) in [(eq.x(), long.x()), (eq.y(), long.y())] {
            assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "{a} against {b}");
        }
        let (fa, fb) = (eq.contact_force(), long.contact_force());
        assert!(
            (fa[1] - fb[1]).abs() < 1e-9 * fb[1].abs(),
            "{fa:?} against {fb:?}"
        );
    }
}
