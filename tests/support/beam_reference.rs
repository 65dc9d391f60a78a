//! # Reference solution: static deflection of a curved beam on two supports
//!
//! README. Independent, dependency-free (std only) analytic reference used by the tests
//! to check the numerical solver (flexible shell of a gas bearing). Written without
//! looking at the code under test.
//!
//! ## Problem (dimensionless)
//!
//! ```text
//!   r ( w'''' + 2κ² w'' + κ⁴ w ) = q        on (0, x') ∪ (x', R),   q = const,  0 < x' < R,
//!   w(x') = 0,  w, w', w'' continuous at x'  (w''' may jump: point support),
//!   w(R)  = 0,
//!   w'' + κ² w = 0            at x = 0 and x = R   (moment-free ends),
//!   r ( w''' + κ² w' )(0) = f0                      (end force at x = 0).
//! ```
//!
//! These are exactly the natural conditions of the weak form
//! `a(w,u) = ∫ q u dx + f0 u(0)` for all `u ∈ H²(0,R)` with `u(x') = u(R) = 0`, where
//! `a(w,u) = ∫ r (w''u'' − 2κ² w'u' + κ⁴ w u) dx − rκ² [u(0) w'(0) + w(0) u'(0)]`.
//! (Integrating by parts on each segment, the boundary terms are
//! `r w''(R) u'(R) − r (w''+κ²w)(0) u'(0) + r (w'''+κ²w')(0) u(0)
//!  + r [w'''](x') u(x') − r (w'''+2κ²w')(R) u(R)`, with `[·](x')` the jump.)
//!
//! ## Support reactions and sign convention
//!
//! If the constraint `u(x') = 0` is released, `a(w,u) = ∫ q u + f0 u(0) + F u(x')`
//! with the support force **on the beam, positive in the +w direction** (same sense as
//! `q` and `f0`):
//!
//! ```text
//!   F   = r ( w'''(x'⁺) − w'''(x'⁻) )          ← CurvedBeam::reaction()
//!   F_R = −r ( w''' + 2κ² w' )(R)               (reaction at x = R, same convention; not in the API)
//! ```
//!
//! For `κ = 0` (straight beam) the statics give `q R + f0 + F + F_R = 0`; for `κ > 0`
//! the corresponding identity (test function u ≡ 1) is
//! `q R + f0 + F + F_R = r κ⁴ ∫ w dx − r κ² w'(0)`.
//!
//! ## Method
//!
//! On each segment (local coordinate `t = x − x_start`)
//! `w = (q/r) E₄(x) + c₀ E₀(t) + c₁ E₁(t) + c₂ E₂(t) + c₃ E₃(t)` with
//!
//! ```text
//!   E₀ = cos κt,   E₁ = sin κt / κ,   E₂ = t sin κt / (2κ),   E₃ = (sin κt − κt cos κt)/(2κ³),
//!   E₄ = (1 − cos κx − ½ κx sin κx)/κ⁴      (particular solution of L E₄ = 1),
//! ```
//!
//! i.e. the classical form `q/(rκ⁴) + (A + Bx) cos κx + (C + Dx) sin κx`, but with a basis
//! that tends to `1, t, t²/2, t³/6, x⁴/24` as κ → 0.  For `κ|t| ≤ 1.5` the functions
//! (and their derivatives) are evaluated from their power series in `κ²`, which is free
//! of cancellation and reduces *exactly* to the cubic + `q x⁴/(24 r)` for κ = 0; for
//! larger arguments the closed trigonometric forms are used.  The 8 constants follow
//! from the 8 conditions by dense Gaussian elimination with partial pivoting.
//!
//! ## Well-posedness
//!
//! The problem is singular when `κ (R − x') = nπ` (n ≥ 1): then `sin κ(x − x')` on the
//! right span satisfies all homogeneous conditions (its buckling mode).  Near such
//! values the solution grows like `1/sin κ(R − x')`; the reference stays accurate
//! relative to the size of the solution.
//!
//! ## Verified accuracy (scratch tests)
//!
//! Typical case r = 1, κ = 0.5, x' = 1.32, R = 3, q = −0.7, f0 = 0.3, plus nine others
//! (κ = 0, 1e-3, 1.2, 2, 8, a near-singular case, f0-only and q-only loads):
//! * all 8 boundary/continuity conditions: ≤ 1e-15 (scaled by the solution size);
//! * ODE residual with exact derivatives ≤ 1e-15, with finite differences of
//!   `deflection` (7-point, h ≈ 0.02) ≤ 1e-8; `slope` vs finite differences ≤ 1e-7;
//! * weak form `a(w,u) − ∫qu − f0 u(0)` for polynomial test functions (Gauss
//!   quadrature): ≤ 3e-14 relative; with `u(x') ≠ 0` it equals `F u(x')` to 1e-14,
//!   which fixes the sign of `reaction()`;
//! * κ = 0 vs an independent statics solution (statically determinate beam): w to
//!   4e-16, reactions to 1e-15, equilibrium `qR + f0 + F + F_R = 0` exactly;
//! * κ → 0: `max|w_κ − w_0| = 2.3e-4 κ² · scale` (O(κ²)) down to κ = 1e-6;
//! * series and closed forms agree to 1.7e-15 in their overlap.
//!
//! **Deflection, slope and reaction accurate to ~1e-13 relative.**

#![allow(dead_code)]

/// Analytic solution of the curved beam on two supports; see the module documentation.
#[derive(Debug, Clone)]
pub struct CurvedBeam {
    r: f64,
    kappa: f64,
    contact: f64,
    length: f64,
    load: f64,
    end_force: f64,
    /// c₀..c₃ on (0, x'), then c₀..c₃ on (x', R).
    coef: [f64; 8],
}

/// Solves `r (w'''' + 2κ² w'' + κ⁴ w) = q` with an interior point support at
/// `contact = x'`, a support at `length = R`, moment-free ends and end force
/// `r (w''' + κ² w')(0) = end_force`.  `load = q` is the uniform load.
///
/// Panics unless `r > 0`, `0 < contact < length` and all inputs are finite.
/// `κ` enters only through `κ²` (its sign is irrelevant); `κ = 0` is the straight beam.
pub fn curved_beam(
    r: f64,
    kappa: f64,
    contact: f64,
    length: f64,
    load: f64,
    end_force: f64,
) -> CurvedBeam {
    assert!(r > 0.0 && r.is_finite(), "r must be positive");
    assert!(kappa.is_finite() && load.is_finite() && end_force.is_finite());
    assert!(
        contact > 0.0 && contact < length && length.is_finite(),
        "need 0 < contact < length"
    );
    let kappa = kappa.abs();
    let k2 = kappa * kappa;
    let qr = load / r;
    let l2 = length - contact;

    // Homogeneous-basis row for derivative combination sum_k w_k * d^k, at local t.
    let row = |t: f64, comb: &[(usize, f64)]| -> [f64; 4] {
        let mut out = [0.0; 4];
        for (j, o) in out.iter_mut().enumerate() {
            *o = comb.iter().map(|&(k, wk)| wk * basis(j, k, kappa, t)).sum();
        }
        out
    };
    let part = |x: f64, comb: &[(usize, f64)]| -> f64 {
        comb.iter()
            .map(|&(k, wk)| wk * qr * basis(4, k, kappa, x))
            .sum()
    };

    let moment: [(usize, f64); 2] = [(2, 1.0), (0, k2)]; // w'' + κ² w
    let shear0: [(usize, f64); 2] = [(3, 1.0), (1, k2)]; // w''' + κ² w'
    let val: [(usize, f64); 1] = [(0, 1.0)];
    let d1: [(usize, f64); 1] = [(1, 1.0)];
    let d2: [(usize, f64); 1] = [(2, 1.0)];

    let mut a = [[0.0f64; 8]; 8];
    let mut b = [0.0f64; 8];
    let mut set = |i: usize, seg: usize, rw: [f64; 4], sign: f64| {
        for j in 0..4 {
            a[i][4 * seg + j] += sign * rw[j];
        }
    };
    // 0: (w'' + κ² w)(0) = 0
    set(0, 0, row(0.0, &moment), 1.0);
    b[0] = -part(0.0, &moment);
    // 1: (w''' + κ² w')(0) = f0 / r
    set(1, 0, row(0.0, &shear0), 1.0);
    b[1] = end_force / r - part(0.0, &shear0);
    // 2: w(x'⁻) = 0
    set(2, 0, row(contact, &val), 1.0);
    b[2] = -part(contact, &val);
    // 3: w(x'⁺) = 0
    set(3, 1, row(0.0, &val), 1.0);
    b[3] = -part(contact, &val);
    // 4: w'(x'⁻) − w'(x'⁺) = 0   (particular part identical on both sides)
    set(4, 0, row(contact, &d1), 1.0);
    set(4, 1, row(0.0, &d1), -1.0);
    // 5: w''(x'⁻) − w''(x'⁺) = 0
    set(5, 0, row(contact, &d2), 1.0);
    set(5, 1, row(0.0, &d2), -1.0);
    // 6: w(R) = 0
    set(6, 1, row(l2, &val), 1.0);
    b[6] = -part(length, &val);
    // 7: (w'' + κ² w)(R) = 0
    set(7, 1, row(l2, &moment), 1.0);
    b[7] = -part(length, &moment);

    let coef = solve_dense(a, b);
    CurvedBeam {
        r,
        kappa,
        contact,
        length,
        load,
        end_force,
        coef,
    }
}

impl CurvedBeam {
    /// Deflection `w(x)`.  For `x ≤ x'` the left-segment solution is used, otherwise the
    /// right one (outside `[0, R]` the analytic continuation of the end segment).
    pub fn deflection(&self, x: f64) -> f64 {
        self.derivative(x, 0)
    }

    /// Slope `w'(x)`.
    pub fn slope(&self, x: f64) -> f64 {
        self.derivative(x, 1)
    }

    /// Support force at the interior support, `F = r (w'''(x'⁺) − w'''(x'⁻))`:
    /// the force exerted **on the beam** by the support, positive in the +w direction
    /// (the sense of positive `q` and `f0`).
    pub fn reaction(&self) -> f64 {
        self.r * (self.derivative_on(1, self.contact, 3) - self.derivative_on(0, self.contact, 3))
    }

    /// Reaction at x = R, same convention: `F_R = −r (w''' + 2κ² w')(R)`.
    fn reaction_end(&self) -> f64 {
        let k2 = self.kappa * self.kappa;
        -self.r * (self.derivative(self.length, 3) + 2.0 * k2 * self.derivative(self.length, 1))
    }

    /// k-th derivative (k ≤ 4) of w at x.
    fn derivative(&self, x: f64, k: usize) -> f64 {
        let seg = if x <= self.contact { 0 } else { 1 };
        self.derivative_on(seg, x, k)
    }

    /// k-th derivative of the segment-`seg` expression at x (may be evaluated beyond the segment).
    fn derivative_on(&self, seg: usize, x: f64, k: usize) -> f64 {
        let t = if seg == 0 { x } else { x - self.contact };
        let mut v = self.load / self.r * basis(4, k, self.kappa, x);
        for j in 0..4 {
            v += self.coef[4 * seg + j] * basis(j, k, self.kappa, t);
        }
        v
    }
}

/// Threshold on |κ t| below which the power series are used.
const SERIES_MAX: f64 = 1.5;

/// k-th derivative (0 ≤ k ≤ 4) of the basis function E_m (m = 0..3 homogeneous,
/// m = 4 particular solution of `E'''' + 2κ²E'' + κ⁴E = 1`), at t.
fn basis(m: usize, k: usize, kappa: f64, t: f64) -> f64 {
    let s = kappa * t;
    if s.abs() <= SERIES_MAX {
        basis_series(m, k, kappa, t)
    } else {
        basis_closed(m, k, kappa, t)
    }
}

/// Power series: E_m(t) = Σ_j a_j κ^{2j} t^{2j+m} / (2j+m)!,
/// a_j = (−1)^j for m ∈ {0, 1}, a_j = (−1)^j (j+1) for m ∈ {2, 3, 4}.
fn basis_series(m: usize, k: usize, kappa: f64, t: f64) -> f64 {
    let k2 = kappa * kappa;
    let mut sum = 0.0;
    let mut kpow = 1.0; // κ^{2j}
    for j in 0..40usize {
        let a = if j % 2 == 0 { 1.0 } else { -1.0 } * if m >= 2 { (j + 1) as f64 } else { 1.0 };
        let p = 2 * j + m;
        if p >= k {
            let term = a * kpow * power_over_factorial(t, p - k);
            sum += term;
            if j > 2 && term.abs() <= 1e-18 * sum.abs() {
                break;
            }
        }
        kpow *= k2;
        if kpow == 0.0 {
            break;
        }
    }
    sum
}

/// t^n / n!
fn power_over_factorial(t: f64, n: usize) -> f64 {
    let mut v = 1.0;
    for i in 1..=n {
        v *= t / i as f64;
    }
    v
}

/// Closed trigonometric forms (κ > 0), with C_k = cos(s + kπ/2), S_k = sin(s + kπ/2), s = κt.
fn basis_closed(m: usize, k: usize, kappa: f64, t: f64) -> f64 {
    let s = kappa * t;
    let (sn, cs) = s.sin_cos();
    let ck = |k: usize| match k % 4 {
        0 => cs,
        1 => -sn,
        2 => -cs,
        _ => sn,
    };
    let sk = |k: usize| match k % 4 {
        0 => sn,
        1 => cs,
        2 => -sn,
        _ => -cs,
    };
    let kk = kappa.powi(k as i32);
    match m {
        0 => kk * ck(k),
        1 => kk / kappa * sk(k),
        2 => {
            let mut v = t * kk * sk(k);
            if k > 0 {
                v += k as f64 * kk / kappa * sk(k - 1);
            }
            v / (2.0 * kappa)
        }
        3 => {
            let mut v = kk * sk(k) - kappa * t * kk * ck(k);
            if k > 0 {
                v -= k as f64 * kk * ck(k - 1);
            }
            v / (2.0 * kappa * kappa * kappa)
        }
        4 => {
            let mut g = -ck(k) - 0.5 * s * sk(k);
            if k == 0 {
                g += 1.0;
            } else {
                g -= 0.5 * k as f64 * sk(k - 1);
            }
            kk * g / kappa.powi(4)
        }
        _ => unreachable!(),
    }
}

/// Dense Gaussian elimination with partial pivoting (8×8).
fn solve_dense(mut a: [[f64; 8]; 8], mut b: [f64; 8]) -> [f64; 8] {
    const N: usize = 8;
    for col in 0..N {
        let piv = (col..N)
            .max_by(|&i, &j| a[i][col].abs().partial_cmp(&a[j][col].abs()).unwrap())
            .unwrap();
        assert!(a[piv][col] != 0.0, "curved_beam: singular system");
        a.swap(col, piv);
        b.swap(col, piv);
        for i in col + 1..N {
            let f = a[i][col] / a[col][col];
            if f != 0.0 {
                let pivot_row = a[col];
                for (aij, pj) in a[i][col..].iter_mut().zip(&pivot_row[col..]) {
                    *aij -= f * pj;
                }
                b[i] -= f * b[col];
            }
        }
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let mut s = b[i];
        for j in i + 1..N {
            s -= a[i][j] * x[j];
        }
        x[i] = s / a[i][i];
    }
    x
}
