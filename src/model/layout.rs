//! Where each unknown sits in the solution vector (paper, section 3; docs/model.md §2).
//!
//! The vector is `[x₁ | x₂]` as in the paper's block system: x₁ holds the mesh unknowns of
//! every shell, shell by shell and node by node (w'_j, w_j, p_j, h_j), so that each shell's
//! block A_i is banded; x₂ holds the 9 unknowns of every shell (f₀, f₁, f₂, f₃, φ, ξ_t, η_t,
//! g₁, g₃) and then the shaft's (x_S, y_S, u_S, v_S): 4N(J+1) + 9N + 4 in all.
//! The equations are numbered the same way: row k is the equation "owned" by unknown k.
//!
//! With the finite-length film (docs/model.md §10) each node holds first the pressures
//! p_{j,1} … p_{j,M−1} at the interior axial nodes, then w'_j, w_j, p_j (now the axial mean
//! pressure, which loads the beam, the shells and the shaft) and h_j (the film at the
//! mid-plane); x₂ ends with the journal's tilt (τ_x, τ_y). The axial pressures come first so
//! that the widest reach below the diagonal stays one node plus one (the beam's), and the
//! Reynolds rows' reach to h_{j+1} is the one that grows with M.

/// A mesh unknown at one node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum NodeVar {
    /// p, the film pressure (ambient = 1).
    Pressure = 0,
    /// h, the film thickness.
    Film = 1,
    /// w, the beam deflection (towards the journal positive).
    Deflection = 2,
    /// w' = ∂w/∂x, the beam slope.
    Slope = 3,
}

/// Unknowns per mesh node of the long film (the paper's four; the finite film has its
/// axial pressures before them, [`Layout::node_vars`]).
pub const NODE_VARS: usize = 4;

/// Unknowns per mesh node of the long film kept when h is eliminated (w', w, p: h is last in
/// [`position`]).
pub const KEPT_VARS: usize = 3;

/// The sub- and super-diagonals of a shell block with `axial` axial pressures per node (0:
/// the long film), with every unknown (`kept` false) or without h (`kept` true).
///
/// With S unknowns a node the widest reaches are, whole: the beam row of w_j to w'_{j−1}
/// (S + 1 below) and the first Reynolds row of node j to h_{j+1} (S + a + 3 above, with a
/// the axial count; for the long film the beam row of w'_j to h_{j+1}, through the asperity
/// pressure, is as wide); without h the entries on h move onto w of the same node, and the
/// widest are the beam row of w_j to w'_{j−1} (S + 1 below) and the first Reynolds row to
/// w_{j+1} (S + a + 1 above; for the long film the beam row of w'_j to p_{j+1}, S + 2).
pub const fn block_bands(axial: usize, kept: bool) -> (usize, usize) {
    if kept {
        let s = axial + KEPT_VARS;
        let above = if axial + 1 > 2 { axial + 1 } else { 2 };
        (s + 1, s + above)
    } else {
        let s = axial + NODE_VARS;
        (s + 1, s + axial + 3)
    }
}

/// The long film's shell blocks: 5 below and 7 above with every unknown, a band of 13 as
/// the paper's "bandwidth thirteen".
pub const LONG_BANDS: (usize, usize) = block_bands(0, false);
/// The long film's shell blocks without h: 4 below and 5 above.
pub const LONG_KEPT_BANDS: (usize, usize) = block_bands(0, true);
const _: () = assert!(LONG_BANDS.0 == 5 && LONG_BANDS.1 == 7);
const _: () = assert!(LONG_KEPT_BANDS.0 == 4 && LONG_KEPT_BANDS.1 == 5);

/// Where `var` sits among a node's unknowns (and its equation among the node's rows): w', w,
/// p, h. Of the 24 orders of a node's unknowns that keep each equation on the diagonal of
/// its unknown, this one gives the shell blocks the fewest operations of banded LU: 5
/// sub-diagonals and 7 super-diagonals ([`LONG_BANDS`]) against 7 and 5 of the order
/// p, h, w, w' (a factorisation's work goes with kl·(kl + ku): 60 against 84).
pub const fn position(var: NodeVar) -> usize {
    match var {
        NodeVar::Slope => 0,
        NodeVar::Deflection => 1,
        NodeVar::Pressure => 2,
        NodeVar::Film => 3,
    }
}

/// A shell unknown of x₂.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum ShellVar {
    /// f₀, the force on the leading edge (the shear r(w'''+κ²w')(0)).
    F0 = 0,
    /// f₁, the force of spring i's leading arm on shell i (radially inward).
    F1 = 1,
    /// f₂, the force of spring i's trailing arm on shell i−1.
    F2 = 2,
    /// f₃, the contact force between shell i and shell i−1 at the overlap.
    F3 = 3,
    /// φ, the scaled rotation of spring i (the paper's φⁱ, eq. (6)).
    Rotation = 4,
    /// ξ_t, the rigid-body position of the shell, x component (eq. (8)).
    Xi = 5,
    /// η_t, the rigid-body position of the shell, y component (eq. (8)).
    Eta = 6,
    /// g₁, the gap between spring i and shell i at x'.
    SpringGap = 7,
    /// g₃, the gap between shell i and shell i−1 at the overlap (eq. (12)).
    ShellGap = 8,
}

/// Unknowns per shell in x₂.
pub const SHELL_VARS: usize = 9;

/// A shaft unknown of x₂.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum ShaftVar {
    /// x_S.
    X = 0,
    /// y_S, along the load.
    Y = 1,
    /// u_S = dx_S/dt.
    U = 2,
    /// v_S = dy_S/dt.
    V = 3,
}

/// Unknowns of the shaft.
pub const SHAFT_VARS: usize = 4;

/// The journal's tilt, an unknown of x₂ with the finite-length film only (its rows hold it
/// at the input's value: the tilt is prescribed, never integrated).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum TiltVar {
    /// τ_x = ψ_x B/c: the tilt about the x axis, as the film change per unit z.
    X = 0,
    /// τ_y = ψ_y B/c: the tilt about the y axis.
    Y = 1,
}

/// Unknowns of the tilt (finite film).
pub const TILT_VARS: usize = 2;

/// How the index of a mesh unknown is found: through the whole [`Layout`], or through
/// [`LongMesh`], the long film's with its constant [`NODE_VARS`] unknowns a node. Both give
/// the same indices; the residual's loops are compiled once for each, so that the long film
/// (`film_model` = long) pays nothing for the finite film's axial pressures in its layout.
pub trait MeshIndex: Copy {
    /// Whether the film may have axial pressures and a tilt (the whole layout).
    const FINITE: bool;
    /// The global index of `var` at `node` of `shell`, as [`Layout::mesh`].
    fn mesh(self, shell: usize, node: usize, var: NodeVar) -> usize;
}

/// The long film's mesh indices, with the constant stride of [`NODE_VARS`] (from
/// [`Layout::long_mesh`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LongMesh {
    nodes: usize,
}

impl MeshIndex for LongMesh {
    const FINITE: bool = false;
    #[inline(always)]
    fn mesh(self, shell: usize, node: usize, var: NodeVar) -> usize {
        (shell * self.nodes + node) * NODE_VARS + position(var)
    }
}

impl MeshIndex for &Layout {
    const FINITE: bool = true;
    #[inline(always)]
    fn mesh(self, shell: usize, node: usize, var: NodeVar) -> usize {
        Layout::mesh(self, shell, node, var)
    }
}

/// Index arithmetic for N shells of J intervals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// N.
    pub shells: usize,
    /// J + 1.
    pub nodes: usize,
    /// The axial pressures at each node: 0 for the long film, M − 1 for the finite film
    /// of M axial cells.
    pub axial: usize,
}

impl Layout {
    /// The layout of the long film for `shells` shells of `intervals` intervals.
    pub fn new(shells: usize, intervals: usize) -> Self {
        Layout {
            shells,
            nodes: intervals + 1,
            axial: 0,
        }
    }

    /// The layout of the finite film of `axial_cells` cells across the width.
    pub fn finite(shells: usize, intervals: usize, axial_cells: usize) -> Self {
        Layout {
            axial: axial_cells - 1,
            ..Layout::new(shells, intervals)
        }
    }

    /// The long film's indices with their constant stride; `None` for the finite film.
    pub fn long_mesh(&self) -> Option<LongMesh> {
        (self.axial == 0).then_some(LongMesh { nodes: self.nodes })
    }

    /// Whether the film is the finite-length one (axial pressures and tilt).
    pub fn is_finite(&self) -> bool {
        self.axial > 0
    }

    /// Unknowns per node: 4, and the axial pressures before them.
    pub fn node_vars(&self) -> usize {
        self.axial + NODE_VARS
    }

    /// Unknowns per node without h.
    pub fn kept_vars(&self) -> usize {
        self.axial + KEPT_VARS
    }

    /// Where `var` sits among a node's unknowns: after the axial pressures, in the order of
    /// [`position`].
    #[inline]
    pub fn position(&self, var: NodeVar) -> usize {
        self.axial + position(var)
    }

    /// The sub- and super-diagonals of a shell block ([`block_bands`]).
    pub fn bands(&self, kept: bool) -> (usize, usize) {
        block_bands(self.axial, kept)
    }

    /// Size of one shell's mesh block, 4(J+1) (and the axial pressures).
    pub fn block(&self) -> usize {
        self.node_vars() * self.nodes
    }

    /// Size of x₁, 4N(J+1).
    pub fn mesh_len(&self) -> usize {
        self.shells * self.block()
    }

    /// Size of x₂, 9N + 4 (and the tilt's 2 with the finite film).
    pub fn border_len(&self) -> usize {
        SHELL_VARS * self.shells + SHAFT_VARS + if self.is_finite() { TILT_VARS } else { 0 }
    }

    /// Size of the whole vector.
    pub fn len(&self) -> usize {
        self.mesh_len() + self.border_len()
    }

    /// Never empty; for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Index within a shell's block of `var` at `node`.
    #[inline]
    pub fn local(&self, node: usize, var: NodeVar) -> usize {
        self.node_vars() * node + self.position(var)
    }

    /// Index within a shell's block of the pressure at interior axial node `m` (1..=M−1)
    /// of `node` (finite film).
    #[inline]
    pub fn axial_local(&self, node: usize, m: usize) -> usize {
        debug_assert!(m >= 1 && m <= self.axial, "axial node {m} is not interior");
        self.node_vars() * node + m - 1
    }

    /// Size of one shell's block without h (w', w, p at each node), 3(J+1).
    pub fn kept_block(&self) -> usize {
        self.kept_vars() * self.nodes
    }

    /// Index within a shell's block without h of `var` (not h) at `node`: the order of
    /// [`Layout::position`] with h left out.
    #[inline]
    pub fn kept_local(&self, node: usize, var: NodeVar) -> usize {
        debug_assert!(var != NodeVar::Film, "h is not among the kept unknowns");
        self.kept_vars() * node + self.position(var)
    }

    /// [`Layout::axial_local`] in a block without h.
    #[inline]
    pub fn kept_axial_local(&self, node: usize, m: usize) -> usize {
        debug_assert!(m >= 1 && m <= self.axial, "axial node {m} is not interior");
        self.kept_vars() * node + m - 1
    }

    /// Global index of mesh unknown `var` at `node` of `shell`.
    #[inline]
    pub fn mesh(&self, shell: usize, node: usize, var: NodeVar) -> usize {
        shell * self.block() + self.local(node, var)
    }

    /// Global index of the pressure at interior axial node `m` of `node` of `shell`.
    #[inline]
    pub fn axial_pressure(&self, shell: usize, node: usize, m: usize) -> usize {
        shell * self.block() + self.axial_local(node, m)
    }

    /// Index within x₂ of the shell unknown `var` of `shell`.
    pub fn border_shell(&self, shell: usize, var: ShellVar) -> usize {
        SHELL_VARS * shell + var as usize
    }

    /// Index within x₂ of the shaft unknown `var`.
    pub fn border_shaft(&self, var: ShaftVar) -> usize {
        SHELL_VARS * self.shells + var as usize
    }

    /// Global index of the shell unknown `var` of `shell`.
    pub fn shell(&self, shell: usize, var: ShellVar) -> usize {
        self.mesh_len() + self.border_shell(shell, var)
    }

    /// Global index of the shaft unknown `var`.
    pub fn shaft(&self, var: ShaftVar) -> usize {
        self.mesh_len() + self.border_shaft(var)
    }

    /// Index within x₂ of the tilt unknown `var` (finite film).
    pub fn border_tilt(&self, var: TiltVar) -> usize {
        debug_assert!(self.is_finite(), "the long film has no tilt");
        SHELL_VARS * self.shells + SHAFT_VARS + var as usize
    }

    /// Global index of the tilt unknown `var` (finite film).
    pub fn tilt(&self, var: TiltVar) -> usize {
        self.mesh_len() + self.border_tilt(var)
    }

    /// The shell before `shell` cyclically (shell i−1; shell 0's is shell N−1).
    pub fn previous(&self, shell: usize) -> usize {
        (shell + self.shells - 1) % self.shells
    }

    /// The shell after `shell` cyclically (shell i+1).
    pub fn next(&self, shell: usize) -> usize {
        (shell + 1) % self.shells
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn count_matches_the_paper() {
        let l = Layout::new(4, 40);
        assert_eq!(l.len(), 4 * 4 * 41 + 9 * 4 + 4);
        assert_eq!(l.shaft(ShaftVar::V), l.len() - 1);
        assert_eq!(l.shell(0, ShellVar::F0), l.mesh_len());
        assert_eq!(l.mesh(3, 40, NodeVar::Film), l.mesh_len() - 1);
        assert_eq!(l.previous(0), 3);
        assert_eq!(l.next(3), 0);
    }

    #[test]
    fn the_finite_film_puts_the_axial_pressures_first_and_the_tilt_last() {
        let l = Layout::finite(4, 40, 16);
        assert_eq!(l.node_vars(), 19);
        assert_eq!(l.len(), 4 * 19 * 41 + 9 * 4 + 4 + 2);
        assert_eq!(l.axial_local(0, 1), 0);
        assert_eq!(l.axial_local(1, 15), 19 + 14);
        assert_eq!(l.local(1, NodeVar::Slope), 19 + 15);
        assert_eq!(l.local(1, NodeVar::Film), 19 + 18);
        assert_eq!(l.kept_local(1, NodeVar::Pressure), 18 + 17);
        assert_eq!(l.tilt(TiltVar::Y), l.len() - 1);
        assert_eq!(l.shaft(ShaftVar::V), l.len() - 3);
        assert_eq!(l.bands(false), (20, 37));
        assert_eq!(l.bands(true), (19, 34));
        assert_eq!(Layout::new(4, 40).bands(false), LONG_BANDS);
    }
}
