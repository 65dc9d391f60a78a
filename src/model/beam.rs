//! The curved beam (paper, eq. (2)) by Hermite-cubic finite elements (section 3).
//!
//! The weak form is a(w, u) = l(u) for all u in H²_E = {u ∈ H²(0, R): u(x') = 0, u(R) = 0},
//!
//! a(w, u) = ∫ r (w''u'' − 2κ² w'u' + κ⁴ wu) dx − rκ²[u(0)w'(0) + w(0)u'(0)],
//! l(u) = ∫ u(1 − p) dx + f₀ u(0),
//!
//! whose natural conditions are the moment-free ends (w'' + κ²w)(0) = (w'' + κ²w)(R) = 0 and
//! the end shear r(w''' + κ²w')(0) = f₀. The spring force f₁δ(x − x') drops out because
//! u(x') = 0: it is the reaction of the constraint w(x') = 0 and enters the shell's equilibrium
//! (9)-(10) instead. Unknowns are w and w' at each node; the test functions of w at x' and
//! at R are left out and their rows carry the essential conditions w(x') = 0, w(R) = 0.
//!
//! The load uses p linear between nodes, integrated exactly against the Hermite basis.

use super::layout::NodeVar;
use super::mesh::Mesh;

/// The 4×4 element stiffness of a(·,·) on an element of length `h`, degrees of freedom
/// (w_l, w'_l, w_r, w'_r).
pub fn element_stiffness(rigidity: f64, curvature: f64, h: f64) -> [[f64; 4]; 4] {
    let (h2, h3) = (h * h, h * h * h);
    // ∫ N_a'' N_b'' dx.
    let bending = [
        [12.0, 6.0 * h, -12.0, 6.0 * h],
        [6.0 * h, 4.0 * h2, -6.0 * h, 2.0 * h2],
        [-12.0, -6.0 * h, 12.0, -6.0 * h],
        [6.0 * h, 2.0 * h2, -6.0 * h, 4.0 * h2],
    ];
    // ∫ N_a' N_b' dx.
    let geometric = [
        [36.0, 3.0 * h, -36.0, 3.0 * h],
        [3.0 * h, 4.0 * h2, -3.0 * h, -h2],
        [-36.0, -3.0 * h, 36.0, -3.0 * h],
        [3.0 * h, -h2, -3.0 * h, 4.0 * h2],
    ];
    // ∫ N_a N_b dx.
    let mass = [
        [156.0, 22.0 * h, 54.0, -13.0 * h],
        [22.0 * h, 4.0 * h2, 13.0 * h, -3.0 * h2],
        [54.0, 13.0 * h, 156.0, -22.0 * h],
        [-13.0 * h, -3.0 * h2, -22.0 * h, 4.0 * h2],
    ];
    let k2 = curvature * curvature;
    let mut k = [[0.0; 4]; 4];
    for a in 0..4 {
        for b in 0..4 {
            k[a][b] = rigidity
                * (bending[a][b] / h3 - 2.0 * k2 * geometric[a][b] / (30.0 * h)
                    + k2 * k2 * h * mass[a][b] / 420.0);
        }
    }
    k
}

/// ∫ N_a φ_b dx on an element of length `h`: the Hermite functions (rows, as in
/// [`element_stiffness`]) against the linear hat functions of the left and right node
/// (columns). The load vector is −(this)·(p − 1).
pub fn element_load(h: f64) -> [[f64; 2]; 4] {
    let h2 = h * h;
    [
        [7.0 * h / 20.0, 3.0 * h / 20.0],
        [h2 / 20.0, h2 / 30.0],
        [3.0 * h / 20.0, 7.0 * h / 20.0],
        [-h2 / 30.0, -h2 / 20.0],
    ]
}

/// The assembled beam equations of one shell: the rows of the free test functions and the
/// essential conditions w(x') = 0, w(R) = 0, over the unknowns (w_j, w'_j) and the nodal
/// pressures p_j. Rows and columns are named by (node, [`NodeVar`]).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamOperator {
    stiffness: Vec<[[f64; 4]; 4]>,
    load: Vec<[[f64; 2]; 4]>,
    /// rκ², the weight of the boundary term of a(·,·) at x = 0.
    boundary: f64,
    contact_node: usize,
    last: usize,
}

impl BeamOperator {
    /// The operator on `mesh` with flexural rigidity r and curvature κ.
    pub fn new(mesh: &Mesh, rigidity: f64, curvature: f64) -> Self {
        let intervals = mesh.intervals();
        BeamOperator {
            stiffness: (0..intervals)
                .map(|e| element_stiffness(rigidity, curvature, mesh.interval(e)))
                .collect(),
            load: (0..intervals)
                .map(|e| element_load(mesh.interval(e)))
                .collect(),
            boundary: rigidity * curvature * curvature,
            contact_node: mesh.contact_node,
            last: intervals,
        }
    }

    /// Whether row (j, var) carries an essential condition instead of a test function.
    pub fn is_constraint(&self, j: usize, var: NodeVar) -> bool {
        var == NodeVar::Deflection && (j == self.contact_node || j == self.last)
    }

    fn element_dofs(e: usize) -> [(usize, NodeVar); 4] {
        [
            (e, NodeVar::Deflection),
            (e, NodeVar::Slope),
            (e + 1, NodeVar::Deflection),
            (e + 1, NodeVar::Slope),
        ]
    }

    /// Calls `add(j, var, value)` with the parts of the residual rows: a(w, N) + ∫N(p−1)dx
    /// − f₀N(0) for the free test functions N, and w_j for the constrained rows.
    /// `w(j, var)` gives w_j (var = Deflection) and w'_j (var = Slope). Inlined into the
    /// residual's evaluation, whose closures it calls per entry (left to the optimiser, the
    /// call stayed or went with unrelated changes elsewhere in the crate: 7 % of the l = 65
    /// orbit).
    #[inline(always)]
    pub fn residual(
        &self,
        w: impl Fn(usize, NodeVar) -> f64,
        p: impl Fn(usize) -> f64,
        end_force: f64,
        mut add: impl FnMut(usize, NodeVar, f64),
    ) {
        for (e, (k, c)) in self.stiffness.iter().zip(&self.load).enumerate() {
            let dofs = Self::element_dofs(e);
            let excess = [p(e) - 1.0, p(e + 1) - 1.0];
            for (a, &(ja, va)) in dofs.iter().enumerate() {
                if self.is_constraint(ja, va) {
                    continue;
                }
                let mut sum = c[a][0] * excess[0] + c[a][1] * excess[1];
                for (b, &(jb, vb)) in dofs.iter().enumerate() {
                    sum += k[a][b] * w(jb, vb);
                }
                add(ja, va, sum);
            }
        }
        add(
            0,
            NodeVar::Deflection,
            -self.boundary * w(0, NodeVar::Slope) - end_force,
        );
        add(
            0,
            NodeVar::Slope,
            -self.boundary * w(0, NodeVar::Deflection),
        );
        for j in [self.contact_node, self.last] {
            add(j, NodeVar::Deflection, w(j, NodeVar::Deflection));
        }
    }

    /// Calls `add(row, column, value)` for the parts of the (constant) Jacobian with
    /// respect to (w, w', p); ∂/∂f₀ is −1 in row (0, Deflection) and is left to the caller.
    pub fn jacobian(&self, mut add: impl FnMut((usize, NodeVar), (usize, NodeVar), f64)) {
        for (e, (k, c)) in self.stiffness.iter().zip(&self.load).enumerate() {
            let dofs = Self::element_dofs(e);
            for (a, &row) in dofs.iter().enumerate() {
                if self.is_constraint(row.0, row.1) {
                    continue;
                }
                for (b, &col) in dofs.iter().enumerate() {
                    add(row, col, k[a][b]);
                }
                add(row, (e, NodeVar::Pressure), c[a][0]);
                add(row, (e + 1, NodeVar::Pressure), c[a][1]);
            }
        }
        add(
            (0, NodeVar::Deflection),
            (0, NodeVar::Slope),
            -self.boundary,
        );
        add(
            (0, NodeVar::Slope),
            (0, NodeVar::Deflection),
            -self.boundary,
        );
        for j in [self.contact_node, self.last] {
            add((j, NodeVar::Deflection), (j, NodeVar::Deflection), 1.0);
        }
    }
}

/// Deflection at `x` of the Hermite interpolant of nodal values w and slopes w'.
pub fn hermite_value(nodes: &[f64], w: &[f64], slope: &[f64], x: f64) -> f64 {
    let last = nodes.len() - 1;
    let x = x.clamp(nodes[0], nodes[last]);
    let j = nodes
        .partition_point(|&n| n <= x)
        .saturating_sub(1)
        .min(last - 1);
    let h = nodes[j + 1] - nodes[j];
    let t = (x - nodes[j]) / h;
    let (t2, t3) = (t * t, t * t * t);
    w[j] * (1.0 - 3.0 * t2 + 2.0 * t3)
        + slope[j] * h * (t - 2.0 * t2 + t3)
        + w[j + 1] * (3.0 * t2 - 2.0 * t3)
        + slope[j + 1] * h * (t3 - t2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gauss-Legendre quadrature on [0, h] of products of the Hermite functions, as an
    /// independent check of the closed-form element matrices.
    fn quadrature(h: f64, f: impl Fn(f64) -> f64) -> f64 {
        let nodes = [
            (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
            (-0.538_469_310_105_683, 0.478_628_670_499_366_5),
            (0.0, 0.568_888_888_888_888_9),
            (0.538_469_310_105_683, 0.478_628_670_499_366_5),
            (0.906_179_845_938_664, 0.236_926_885_056_189_1),
        ];
        nodes
            .iter()
            .map(|&(s, wt)| 0.5 * h * wt * f(0.5 * h * (s + 1.0)))
            .sum()
    }

    fn basis(h: f64, x: f64) -> [[f64; 3]; 4] {
        // (value, first, second derivative) of the four Hermite functions.
        let t = x / h;
        [
            [
                1.0 - 3.0 * t * t + 2.0 * t * t * t,
                (-6.0 * t + 6.0 * t * t) / h,
                (-6.0 + 12.0 * t) / (h * h),
            ],
            [
                h * (t - 2.0 * t * t + t * t * t),
                1.0 - 4.0 * t + 3.0 * t * t,
                (-4.0 + 6.0 * t) / h,
            ],
            [
                3.0 * t * t - 2.0 * t * t * t,
                (6.0 * t - 6.0 * t * t) / h,
                (6.0 - 12.0 * t) / (h * h),
            ],
            [
                h * (t * t * t - t * t),
                3.0 * t * t - 2.0 * t,
                (6.0 * t - 2.0) / h,
            ],
        ]
    }

    #[test]
    fn element_matrices_match_quadrature() {
        let (r, kappa, h) = (1.3, 0.5, 0.37);
        let k = element_stiffness(r, kappa, h);
        let load = element_load(h);
        for a in 0..4 {
            for (b, &kab) in k[a].iter().enumerate() {
                let q = quadrature(h, |x| {
                    let (na, nb) = (basis(h, x)[a], basis(h, x)[b]);
                    r * (na[2] * nb[2] - 2.0 * kappa * kappa * na[1] * nb[1]
                        + kappa.powi(4) * na[0] * nb[0])
                });
                assert!((q - kab).abs() < 1e-10 * q.abs().max(1.0), "K[{a}][{b}]");
            }
            for (c, hat) in [|x: f64, h: f64| 1.0 - x / h, |x: f64, h: f64| x / h]
                .iter()
                .enumerate()
            {
                let q = quadrature(h, |x| basis(h, x)[a][0] * hat(x, h));
                assert!((q - load[a][c]).abs() < 1e-14, "load[{a}][{c}]");
            }
        }
    }
}
