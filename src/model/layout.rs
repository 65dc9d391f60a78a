//! Where each unknown sits in the solution vector (paper, section 3; docs/model.md §2).
//!
//! The vector is `[x₁ | x₂]` as in the paper's block system: x₁ holds the mesh unknowns of
//! every shell, shell by shell and node by node (w'_j, w_j, p_j, h_j), so that each shell's
//! block A_i is banded; x₂ holds the 9 unknowns of every shell (f₀, f₁, f₂, f₃, φ, ξ_t, η_t,
//! g₁, g₃) and then the shaft's (x_S, y_S, u_S, v_S): 4N(J+1) + 9N + 4 in all.
//! The equations are numbered the same way: row k is the equation "owned" by unknown k.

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

/// Unknowns per mesh node.
pub const NODE_VARS: usize = 4;

/// Unknowns per mesh node kept when h is eliminated (w', w, p: h is last in [`position`]).
pub const KEPT_VARS: usize = 3;

/// Where `var` sits among a node's unknowns (and its equation among the node's rows): w', w,
/// p, h. Of the 24 orders of a node's unknowns that keep each equation on the diagonal of
/// its unknown, this one gives the shell blocks the fewest operations of banded LU: 5
/// sub-diagonals and 7 super-diagonals ([`crate::model::system::BLOCK_LOWER`]) against 7
/// and 5 of the order p, h, w, w' (a factorisation's work goes with kl·(kl + ku): 60 against
/// 84; docs/performance.md).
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

/// Index arithmetic for N shells of J intervals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// N.
    pub shells: usize,
    /// J + 1.
    pub nodes: usize,
}

impl Layout {
    /// The layout for `shells` shells of `intervals` intervals.
    pub fn new(shells: usize, intervals: usize) -> Self {
        Layout {
            shells,
            nodes: intervals + 1,
        }
    }

    /// Size of one shell's mesh block, 4(J+1).
    pub fn block(&self) -> usize {
        NODE_VARS * self.nodes
    }

    /// Size of x₁, 4N(J+1).
    pub fn mesh_len(&self) -> usize {
        self.shells * self.block()
    }

    /// Size of x₂, 9N + 4.
    pub fn border_len(&self) -> usize {
        SHELL_VARS * self.shells + SHAFT_VARS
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
    pub fn local(&self, node: usize, var: NodeVar) -> usize {
        NODE_VARS * node + position(var)
    }

    /// Size of one shell's block without h (w', w, p at each node), 3(J+1).
    pub fn kept_block(&self) -> usize {
        KEPT_VARS * self.nodes
    }

    /// Index within a shell's block without h of `var` (not h) at `node`: the order of
    /// [`position`] with h left out.
    pub fn kept_local(&self, node: usize, var: NodeVar) -> usize {
        debug_assert!(var != NodeVar::Film, "h is not among the kept unknowns");
        KEPT_VARS * node + position(var)
    }

    /// Global index of mesh unknown `var` at `node` of `shell`.
    pub fn mesh(&self, shell: usize, node: usize, var: NodeVar) -> usize {
        shell * self.block() + self.local(node, var)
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
}
