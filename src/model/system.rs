//! The whole discretised system of one time step: residual and analytic Jacobian in the
//! paper's block form [A B; P Q] (section 3; docs/model.md §3-4).
//!
//! Rows are numbered like the unknowns of [`Layout`]. The mesh rows of node j of a shell are
//! (Reynolds (15) or p = 1 at an edge, film thickness (8), the beam's test function for w or
//! the essential condition w = 0 at x' and R, the beam's test function for w'). The nine
//! border rows of shell i are, in the order of [`ShellVar`]: spring moments (5), shell
//! moments (9), shell radial resolution (10), force transfer (11), step height (12), rigid
//! body (13) and (14), the spring closure (g₁ = 0 touching, f₁ = 0 separated) and the shell
//! closure (g₃ = 0 touching, f₃ = 0 separated). The shaft's rows are its velocity and
//! position updates (16)-(17) for x and y, with the θ-weight and the trapezium rule.
//!
//! **Storage and rate.** The equations are a differential-algebraic system (docs/model.md
//! §4.2, §4.6): the differential rows are the Reynolds rows of the interior nodes, with storage
//! w_j = σ p_j h_j and rate f_j = 2 D_j/(x_{j+1} − x_{j−1}) (scheme (15)), and, with a free
//! shaft, the four shaft rows, with storage (x_S, y_S, u_S, v_S) and rate
//! (u_S, v_S, ΓF_x + l_x, ΓF_y + l_y) (eqs. (3), (4)); every other row is algebraic, g(y) = 0.
//! One evaluation of the equations serves three problems: the time step (the θ-method
//! w(y) − w^n − Δt[θ f(y) + (1−θ) f^n] on the differential rows), the steady state (f(y) on
//! them) and, for the Jacobian, any combination a·∂w/∂y + b·∂f/∂y (+ ∂g/∂y on the algebraic
//! rows) with real or complex weights ([`Weights`]), which the linear analysis needs for its
//! shifted pencil A − μB and its frequency response A − iωB.

use super::asperity::AsperityContact;
use super::beam::BeamOperator;
use super::contacts::ContactId;
pub use super::contacts::ContactModes;
use super::finite_film::{AxialMesh, FilmModel};
use super::geometry::Geometry;
use super::layout::{Layout, MeshIndex, NodeVar, ShaftVar, ShellVar, TiltVar};
use super::mesh::Mesh;
use super::parameters::{Kind, ParameterValue, Parameters};
use super::reynolds::FilmVar;
use super::reynolds::{Part, Reynolds};
use crate::numerics::{BandMatrix, BorderRow, BorderedSystem, Coupling, Scalar};

/// How a bearing chooses its internal steps (the parameter `step_control`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StepControl {
    /// Every internal step is `time_step` (the paper's method); a contact changes mode in
    /// the step in which its inequality fails.
    #[default]
    Fixed,
    /// Error-controlled steps: each step's local error, estimated from the difference of
    /// the predictor and the corrector, is held within `tolerance`; a contact change ends
    /// the step in which it happens; steps land on every requested time with equal steps.
    Adaptive,
}

impl StepControl {
    /// The names of the choices, by index.
    pub const NAMES: &'static [&'static str] = &["fixed", "adaptive"];
}

impl ParameterValue for StepControl {
    const KIND: Kind = Kind::Choice(StepControl::NAMES);
    fn to_number(self) -> f64 {
        match self {
            StepControl::Fixed => 0.0,
            StepControl::Adaptive => 1.0,
        }
    }
    fn from_number(v: f64) -> Self {
        if v == 1.0 {
            StepControl::Adaptive
        } else {
            StepControl::Fixed
        }
    }
}

/// What a step holds fixed: its length, the bearing number and the load (inputs are held
/// constant over a step, at both time levels of the θ-method).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInputs {
    /// Δt.
    pub dt: f64,
    /// Λ.
    pub bearing_number: f64,
    /// (l_x, l_y).
    pub load: [f64; 2],
    /// (τ_x, τ_y), the journal's tilt (the finite film's; the long film has no width and
    /// ignores it).
    pub tilt: [f64; 2],
}

/// The explicit part of the θ-method: what the step needs of time level n.
#[derive(Debug, Clone, PartialEq)]
pub struct OldLevel {
    /// The state at t^n.
    pub state: Vec<f64>,
    /// D_j^n = f_{j−½} − f_{j+½} at t^n, shell by shell, zero at the edges.
    pub divergence: Vec<f64>,
    /// Σᵢ ∫(p−1)(sin θ, cos θ)dx at t^n.
    pub force: [f64; 2],
    /// The finite film's rates r_{j,m}^n at every node (shell by shell, node by node, the
    /// M + 1 axial nodes of each; zero but at the row nodes); empty for the long film.
    pub axial_rate: Vec<f64>,
}

/// How the shaft's four rows are closed (docs/model.md §3.11, §4.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShaftMode {
    /// Newton's law, eqs. (3), (4) with (16), (17): x_S, y_S, u_S, v_S are differential.
    Free,
    /// The journal's motion is given: the rows x_S − X = 0, y_S − Y = 0, u_S − U = 0,
    /// v_S − V = 0, algebraic. In a time step these are the values at the step's end.
    Prescribed {
        /// (X, Y), in units of c.
        position: [f64; 2],
        /// (U, V), in units of c·ν.
        velocity: [f64; 2],
    },
}

impl ShaftMode {
    /// The journal held at rest at (x, y).
    pub fn held_at(position: [f64; 2]) -> Self {
        ShaftMode::Prescribed {
            position,
            velocity: [0.0; 2],
        }
    }

    /// Whether the journal's motion is prescribed.
    pub fn is_prescribed(&self) -> bool {
        matches!(self, ShaftMode::Prescribed { .. })
    }
}

/// The weights (a, b) of a Jacobian a·∂w/∂y + b·∂f/∂y (+ ∂g/∂y on the algebraic rows) in
/// the field `T` ([`Discretisation::assemble`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights<T> {
    /// a, the weight of the storage's derivative ∂w/∂y.
    pub storage: T,
    /// b, the weight of the rate's derivative ∂f/∂y.
    pub rate: T,
}

impl Weights<f64> {
    /// (1, −θΔt): the Jacobian of the θ-method's step.
    pub fn step(dt: f64, implicitness: f64) -> Self {
        Weights {
            storage: 1.0,
            rate: -implicitness * dt,
        }
    }

    /// (0, 1): the steady Jacobian A = ∂(f, g)/∂y.
    pub fn steady() -> Self {
        Weights {
            storage: 0.0,
            rate: 1.0,
        }
    }
}

/// How the differential rows combine storage and rate.
#[derive(Debug, Clone, Copy)]
pub(super) enum Level<'a> {
    /// The θ-method's step from `old`: w − w^n − Δt[θ f + (1−θ) f^n].
    Step {
        old: &'a OldLevel,
        dt: f64,
        theta: f64,
    },
    /// f: every time derivative zero.
    Steady,
}

/// The discretisation of a bearing: everything the residual needs that does not change.
#[derive(Debug, Clone)]
pub struct Discretisation {
    /// The parameters (load and bearing number are taken from [`StepInputs`] instead).
    pub params: Parameters,
    /// Angles.
    pub geometry: Geometry,
    /// The mesh of every shell.
    pub mesh: Mesh,
    /// Unknown numbering.
    pub layout: Layout,
    /// sin θ_j and cos θ_j, shell by shell.
    pub(super) sin: Vec<f64>,
    pub(super) cos: Vec<f64>,
    /// ω_j sin(θ_j − θⁱ − α + δ) of eq. (9) and ω_j cos(θ_j − θⁱ − α) of eq. (10).
    pub(super) moment_weight: Vec<f64>,
    pub(super) radial_weight: Vec<f64>,
    /// The beam equations (the same on every shell).
    beam: BeamOperator,
    /// The asperity contact law between journal and shells (docs/start-stop.md §1).
    pub(super) contact: AsperityContact,
    /// The sines and cosines the border rows need, computed once.
    trig: BorderTrig,
    /// The finite film's axial mesh (`None`: the long film).
    pub(super) axial: Option<AxialMesh>,
}

/// The sines and cosines of the shells' angles in the border rows (5), (9), (10), (13), (14).
#[derive(Debug, Clone)]
struct BorderTrig {
    sin_alpha: f64,
    sin_beta: f64,
    sin_delta: f64,
    /// sin(γ + δ).
    sin_arc: f64,
    cos_gamma: f64,
    cos_delta: f64,
    /// (sin, cos) of each shell's spring arm angle θⁱ + α and of its trailing edge θⁱ + α − δ.
    arm: Vec<[f64; 2]>,
    trailing: Vec<[f64; 2]>,
}

// The long film's shell blocks are the shapes the interleaved factorisation has kernels
// of fixed length for (whole: kl = 5, kl + ku = 12; without h: 4, 9): a layout that changed
// them would fall to the generic loops, so it does not compile.
const _: () = {
    use super::layout::{LONG_BANDS, LONG_KEPT_BANDS};
    use crate::numerics::banded::FIXED_SHAPES;
    assert!(LONG_BANDS.0 == FIXED_SHAPES[0].0 && LONG_BANDS.0 + LONG_BANDS.1 == FIXED_SHAPES[0].1);
    assert!(
        LONG_KEPT_BANDS.0 == FIXED_SHAPES[1].0
            && LONG_KEPT_BANDS.0 + LONG_KEPT_BANDS.1 == FIXED_SHAPES[1].1
    );
};

/// Which unknowns a shell block holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum BlockShape {
    /// Every mesh unknown (w', w, p, h at each node).
    Whole,
    /// All but h (w', w, p), which eq. (8) gives from w and the border.
    WithoutFilm,
}

impl BlockShape {
    /// A block's order and its sub- and super-diagonals.
    pub(super) fn dimensions(self, l: &Layout) -> (usize, usize, usize) {
        let (order, (lower, upper)) = match self {
            BlockShape::Whole => (l.block(), l.bands(false)),
            BlockShape::WithoutFilm => (l.kept_block(), l.bands(true)),
        };
        (order, lower, upper)
    }

    /// The index within the block of mesh unknown (j, var) (not h, without it).
    pub(super) fn index(self, l: &Layout, j: usize, var: NodeVar) -> usize {
        match self {
            BlockShape::Whole => l.local(j, var),
            BlockShape::WithoutFilm => l.kept_local(j, var),
        }
    }

    /// The index within the block of the pressure at axial node `m` of node `j`.
    pub(super) fn axial_index(self, l: &Layout, j: usize, m: usize) -> usize {
        match self {
            BlockShape::Whole => l.axial_local(j, m),
            BlockShape::WithoutFilm => l.kept_axial_local(j, m),
        }
    }
}

/// A row or column of a shell block, by what it belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Slot {
    /// An unknown of node j, or its equation.
    Node(usize, NodeVar),
    /// The pressure at interior axial node m of node j (finite film), or its equation.
    Axial(usize, usize),
}

impl Slot {
    /// The node it belongs to.
    pub(super) fn node(self) -> usize {
        match self {
            Slot::Node(j, _) | Slot::Axial(j, _) => j,
        }
    }
}

/// Where [`Discretisation::assemble_into`] puts the Jacobian's entries, shell block by shell
/// block: a [`BorderedSystem`] of the whole blocks, or the blocks without h
/// ([`super::condensed::CondensedSystem`]).
pub(super) trait JacobianTarget<T: Scalar> {
    /// Empties the values of `shell`'s block, before its entries are added, or sets them to
    /// the beam's constant part if [`JacobianTarget::beam_preloaded`].
    fn start_block(&mut self, l: &Layout, shell: usize);
    /// Whether [`JacobianTarget::start_block`] puts the beam's constant entries in, so that
    /// the assembly adds only its asperity terms.
    fn beam_preloaded(&self) -> bool {
        false
    }
    /// Adds `value` to the entry of mesh row `row` (never an h row) on mesh unknown `col`.
    fn add(
        &mut self,
        l: &Layout,
        shell: usize,
        row: (usize, NodeVar),
        col: (usize, NodeVar),
        value: T,
    );
    /// [`JacobianTarget::add`] for rows and columns that may be the finite film's axial
    /// pressures.
    fn add_slot(&mut self, l: &Layout, shell: usize, row: Slot, col: Slot, value: T);
    /// Adds `value` to the entry of mesh row `row` on the tilt unknown `tilt` (the finite
    /// film's couplings of B, zeroed by [`JacobianTarget::start_block`]).
    fn add_tilt(&mut self, l: &Layout, shell: usize, row: Slot, tilt: TiltVar, value: T);
    /// The rows of eq. (8), h_j + w_j − (the rigid film) = 0: 1 on h_j and on w_j.
    fn film_rows(&mut self, l: &Layout, shell: usize);
    /// Border row `r` of `shell`'s block (its entries on p first, one per node).
    fn border_row(&mut self, shell: usize, r: usize) -> &mut BorderRow<T>;
    /// Adds an entry `value` on h_k to border row `r` of `shell`'s block.
    fn border_film(&mut self, l: &Layout, shell: usize, r: usize, k: usize, value: T);
    /// Q.
    fn corner(&mut self) -> &mut nalgebra::DMatrix<T>;
    /// Completes the system once every block and Q are in.
    fn finish(&mut self, disc: &Discretisation);
}

/// The index in a shell block of `shape` of a row or column.
fn slot_index(shape: BlockShape, l: &Layout, slot: Slot) -> usize {
    match slot {
        Slot::Node(j, var) => shape.index(l, j, var),
        Slot::Axial(j, m) => shape.axial_index(l, j, m),
    }
}

/// The block's couplings to the tilt follow the three to the shells and shaft (finite film).
pub(super) const TILT_COUPLINGS: usize = 3;

impl<T: Scalar> JacobianTarget<T> for BorderedSystem<T> {
    fn start_block(&mut self, _: &Layout, shell: usize) {
        let block = &mut self.blocks[shell];
        block.matrix.clear();
        for coupling in block.couplings.iter_mut().skip(TILT_COUPLINGS) {
            coupling.values.fill(T::ZERO);
        }
    }

    fn add_slot(&mut self, l: &Layout, shell: usize, row: Slot, col: Slot, value: T) {
        let (r, c) = (
            slot_index(BlockShape::Whole, l, row),
            slot_index(BlockShape::Whole, l, col),
        );
        self.blocks[shell].matrix.add(r, c, value);
    }

    fn add_tilt(&mut self, l: &Layout, shell: usize, row: Slot, tilt: TiltVar, value: T) {
        let r = slot_index(BlockShape::Whole, l, row);
        self.blocks[shell].couplings[TILT_COUPLINGS + tilt as usize].values[r] += value;
    }

    #[inline]
    fn add(
        &mut self,
        l: &Layout,
        shell: usize,
        row: (usize, NodeVar),
        col: (usize, NodeVar),
        value: T,
    ) {
        self.blocks[shell]
            .matrix
            .add(l.local(row.0, row.1), l.local(col.0, col.1), value);
    }

    fn film_rows(&mut self, l: &Layout, shell: usize) {
        let a = &mut self.blocks[shell].matrix;
        for j in 0..l.nodes {
            a.set(l.local(j, NodeVar::Film), l.local(j, NodeVar::Film), T::ONE);
            a.set(
                l.local(j, NodeVar::Film),
                l.local(j, NodeVar::Deflection),
                T::ONE,
            );
        }
    }

    fn border_row(&mut self, shell: usize, r: usize) -> &mut BorderRow<T> {
        &mut self.blocks[shell].border_rows[r]
    }

    fn border_film(&mut self, l: &Layout, shell: usize, r: usize, k: usize, value: T) {
        self.blocks[shell].border_rows[r]
            .entries
            .push((l.local(k, NodeVar::Film), value));
    }

    fn corner(&mut self) -> &mut nalgebra::DMatrix<T> {
        &mut self.corner
    }

    fn finish(&mut self, _: &Discretisation) {}
}

impl Discretisation {
    /// The discretisation of validated `params`.
    pub fn new(params: &Parameters) -> Self {
        let geometry = Geometry::new(params);
        let mesh = Mesh::new(
            params.intervals,
            params.shell_length,
            params.gamma_fraction,
            params.mesh_grading,
        );
        let (layout, axial) = match params.film_model {
            FilmModel::Long => (Layout::new(params.shells, params.intervals), None),
            FilmModel::Finite => (
                Layout::finite(params.shells, params.intervals, params.axial_cells),
                Some(AxialMesh::new(
                    params.axial_cells,
                    params.half_width(),
                    params.axial_grading,
                )),
            ),
        };
        let mut sin = Vec::new();
        let mut cos = Vec::new();
        let mut moment_weight = Vec::new();
        let mut radial_weight = Vec::new();
        for shell in 0..params.shells {
            let arm = geometry.spring_arm_angle(shell);
            for (j, &x) in mesh.nodes.iter().enumerate() {
                let theta = geometry.angle(shell, x);
                sin.push(theta.sin());
                cos.push(theta.cos());
                moment_weight.push(mesh.weights[j] * (theta - arm + geometry.delta).sin());
                radial_weight.push(mesh.weights[j] * (theta - arm).cos());
            }
        }
        let beam = BeamOperator::new(&mesh, params.flexural_rigidity, params.curvature);
        let contact = params.asperity_contact();
        let g = &geometry;
        let trig = BorderTrig {
            sin_alpha: g.alpha.sin(),
            sin_beta: g.beta.sin(),
            sin_delta: g.delta.sin(),
            sin_arc: (g.gamma + g.delta).sin(),
            cos_gamma: g.gamma.cos(),
            cos_delta: g.delta.cos(),
            arm: (0..params.shells)
                .map(|i| {
                    let a = g.spring_arm_angle(i);
                    [a.sin(), a.cos()]
                })
                .collect(),
            trailing: (0..params.shells)
                .map(|i| {
                    let a = g.trailing_edge_angle(i);
                    [a.sin(), a.cos()]
                })
                .collect(),
        };
        Discretisation {
            params: params.clone(),
            geometry,
            mesh,
            layout,
            sin,
            cos,
            moment_weight,
            radial_weight,
            beam,
            contact,
            trig,
            axial,
        }
    }

    /// The initial state of docs/model.md §6: p = 1, w = 0, shells unloaded, forces and gaps
    /// zero, the shaft at (`initial_x`, `initial_y`) with velocity (`initial_u`, `initial_v`).
    pub fn initial_state(&self) -> Vec<f64> {
        let l = &self.layout;
        let p = &self.params;
        let mut x = vec![0.0; l.len()];
        x[l.shaft(ShaftVar::X)] = p.initial_x;
        x[l.shaft(ShaftVar::Y)] = p.initial_y;
        x[l.shaft(ShaftVar::U)] = p.initial_u;
        x[l.shaft(ShaftVar::V)] = p.initial_v;
        for shell in 0..l.shells {
            let [xi, eta] = self.geometry.unloaded[shell];
            x[l.shell(shell, ShellVar::Xi)] = xi;
            x[l.shell(shell, ShellVar::Eta)] = eta;
            for j in 0..l.nodes {
                x[l.mesh(shell, j, NodeVar::Pressure)] = 1.0;
                x[l.mesh(shell, j, NodeVar::Film)] = self.rigid_film(&x, shell, j);
                for m in 1..=l.axial {
                    x[l.axial_pressure(shell, j, m)] = 1.0;
                }
            }
        }
        if l.is_finite() {
            x[l.tilt(TiltVar::X)] = p.tilt_x;
            x[l.tilt(TiltVar::Y)] = p.tilt_y;
        }
        x
    }

    /// c_M + (x_S + ξ_t) sin θ_j + (y_S + η_t) cos θ_j: eq. (8) without the deflection.
    fn rigid_film(&self, x: &[f64], shell: usize, j: usize) -> f64 {
        let l = &self.layout;
        let k = shell * l.nodes + j;
        self.params.mean_clearance
            + (x[l.shaft(ShaftVar::X)] + x[l.shell(shell, ShellVar::Xi)]) * self.sin[k]
            + (x[l.shaft(ShaftVar::Y)] + x[l.shell(shell, ShellVar::Eta)]) * self.cos[k]
    }

    /// sin θ_j, cos θ_j of shell `shell`.
    pub fn direction(&self, shell: usize, j: usize) -> [f64; 2] {
        let k = shell * self.layout.nodes + j;
        [self.sin[k], self.cos[k]]
    }

    /// The asperity contact law of this bearing.
    pub fn asperity_contact(&self) -> &AsperityContact {
        &self.contact
    }

    /// p_c(h_j) and dp_c/dh at node j of `shell`: the asperity contact pressure where the
    /// film is thinner than 4σ (docs/start-stop.md §1), zero elsewhere. With the finite film
    /// and a tilted journal, its axial mean over the films across the width and the mean's
    /// derivative by h_j ([`Discretisation::asperity_tilt_slopes`] gives those by the tilt).
    pub fn asperity_pressure(&self, x: &[f64], shell: usize, j: usize) -> (f64, f64) {
        let h = x[self.layout.mesh(shell, j, NodeVar::Film)];
        match &self.axial {
            Some(axial) => {
                let slope = self.tilt_slope(x, shell, j);
                if slope == 0.0 {
                    return self.contact.pressure(h);
                }
                axial.nodes.iter().zip(&axial.mean_weights).fold(
                    (0.0, 0.0),
                    |(value, d), (z, weight)| {
                        let (pc, dpc) = self.contact.pressure(h + z * slope);
                        (value + weight * pc, d + weight * dpc)
                    },
                )
            }
            None => self.contact.pressure(h),
        }
    }

    /// p_j − 1 + p_c(h_j): the pressure that loads shell and journal at node j, the film's
    /// excess over ambient and the asperities' (docs/start-stop.md §1).
    fn load_pressure(&self, x: &[f64], shell: usize, j: usize) -> f64 {
        x[self.layout.mesh(shell, j, NodeVar::Pressure)] - 1.0
            + self.asperity_pressure(x, shell, j).0
    }

    /// Whether the asperities touch anywhere on `shell` (some film thinner than their onset
    /// 4σ): where they do not, p_c is zero at every node and the integrals and the beam's
    /// load take the film's excess pressure alone (the same numbers, faster).
    fn touching(&self, x: &[f64], shell: usize) -> bool {
        match self.layout.long_mesh() {
            Some(ix) => self.touching_with(ix, x, shell),
            None => self.touching_with(&self.layout, x, shell),
        }
    }

    /// [`Discretisation::touching`] with the mesh indices of `ix`.
    #[inline]
    fn touching_with<I: MeshIndex>(&self, ix: I, x: &[f64], shell: usize) -> bool {
        let onset = self.contact.onset();
        onset > 0.0
            && (0..self.layout.nodes).any(|j| self.thinnest_film_with(ix, x, shell, j) < onset)
    }

    /// [`Discretisation::thinnest_film`] with the mesh indices of `ix`: h_j itself where the
    /// film has no width.
    #[inline]
    pub(crate) fn thinnest_film_with<I: MeshIndex>(
        &self,
        ix: I,
        x: &[f64],
        shell: usize,
        j: usize,
    ) -> f64 {
        if I::FINITE {
            self.thinnest_film(x, shell, j)
        } else {
            x[ix.mesh(shell, j, NodeVar::Film)]
        }
    }

    /// ∫(p − 1 + p_c)(sin θ, cos θ)dx on one shell, by the trapezium rule: the force of the
    /// shell on the journal per unit axial length, the film's (eqs. (3)-(4)) and, where the
    /// film is thinner than 4σ, the asperities'.
    pub fn shell_force(&self, x: &[f64], shell: usize) -> [f64; 2] {
        match self.layout.long_mesh() {
            Some(ix) => self.shell_force_with(ix, x, shell),
            None => self.shell_force_with(&self.layout, x, shell),
        }
    }

    /// [`Discretisation::shell_force`] with the mesh indices of `ix`.
    #[inline]
    fn shell_force_with<I: MeshIndex>(&self, ix: I, x: &[f64], shell: usize) -> [f64; 2] {
        if self.touching_with(ix, x, shell) {
            self.shell_integral(shell, |j| self.load_pressure(x, shell, j))
        } else {
            self.shell_integral(shell, |j| x[ix.mesh(shell, j, NodeVar::Pressure)] - 1.0)
        }
    }

    /// ∫p_c(sin θ, cos θ)dx on one shell: the asperity contact force of the shell on the
    /// journal per unit axial length (part of [`Discretisation::shell_force`]).
    pub fn shell_contact_force(&self, x: &[f64], shell: usize) -> [f64; 2] {
        self.shell_integral(shell, |j| self.asperity_pressure(x, shell, j).0)
    }

    /// ∫p_c dx on one shell: the normal load the asperities carry per unit axial length,
    /// what Coulomb friction acts on.
    pub fn shell_contact_load(&self, x: &[f64], shell: usize) -> f64 {
        if !self.touching(x, shell) {
            return 0.0;
        }
        (0..self.layout.nodes)
            .map(|j| self.mesh.weights[j] * self.asperity_pressure(x, shell, j).0)
            .sum()
    }

    /// ∫q(sin θ, cos θ)dx over one shell by the trapezium rule, q given at the nodes.
    fn shell_integral(&self, shell: usize, q: impl Fn(usize) -> f64) -> [f64; 2] {
        let l = &self.layout;
        let mut force = [0.0; 2];
        for j in 0..l.nodes {
            let k = shell * l.nodes + j;
            let weighted = self.mesh.weights[j] * q(j);
            force[0] += weighted * self.sin[k];
            force[1] += weighted * self.cos[k];
        }
        force
    }

    /// Σᵢ of [`Discretisation::shell_force`].
    pub fn total_force(&self, x: &[f64]) -> [f64; 2] {
        match self.layout.long_mesh() {
            Some(ix) => self.total_force_with(ix, x),
            None => self.total_force_with(&self.layout, x),
        }
    }

    /// [`Discretisation::total_force`] with the mesh indices of `ix`.
    fn total_force_with<I: MeshIndex>(&self, ix: I, x: &[f64]) -> [f64; 2] {
        (0..self.layout.shells).fold([0.0; 2], |acc, shell| {
            let f = self.shell_force_with(ix, x, shell);
            [acc[0] + f[0], acc[1] + f[1]]
        })
    }

    /// The Reynolds rows of a shell as a differential-algebraic system at bearing number Λ.
    fn film_system(&self, bearing_number: f64) -> Reynolds<'_> {
        Reynolds {
            mesh: &self.mesh,
            bearing_number,
            squeeze_number: self.params.squeeze_number,
            couette: self.params.couette_scheme,
        }
    }

    /// What time level n contributes to a step from `state` at bearing number Λ.
    pub fn old_level(&self, state: &[f64], bearing_number: f64) -> OldLevel {
        let mut old = OldLevel {
            state: Vec::new(),
            divergence: Vec::new(),
            force: [0.0; 2],
            axial_rate: Vec::new(),
        };
        self.update_old_level(state, bearing_number, &mut old);
        old
    }

    /// [`Discretisation::old_level`] into `old`, reusing its storage.
    pub fn update_old_level(&self, state: &[f64], bearing_number: f64, old: &mut OldLevel) {
        let l = &self.layout;
        let film = self.film_system(bearing_number);
        old.state.clear();
        old.state.extend_from_slice(state);
        if let Some(ix) = l.long_mesh() {
            old.divergence.resize(l.shells * l.nodes, 0.0);
            for (shell, out) in old.divergence.chunks_mut(l.nodes).enumerate() {
                out[0] = 0.0;
                out[l.nodes - 1] = 0.0;
                film.divergences(
                    |j| state[ix.mesh(shell, j, NodeVar::Pressure)],
                    |j| state[ix.mesh(shell, j, NodeVar::Film)],
                    |j, d| out[j] = d,
                );
            }
        } else {
            self.finite_old_rates(state, bearing_number, &mut old.axial_rate);
        }
        old.force = self.total_force(state);
    }

    /// Whether row `row` is differential (a Reynolds row of an interior node, or, with a free
    /// shaft, a shaft row) rather than algebraic.
    pub fn is_differential(&self, row: usize, shaft: &ShaftMode) -> bool {
        let l = &self.layout;
        if row < l.mesh_len() {
            let vars = l.node_vars();
            let (node, var) = ((row % l.block()) / vars, row % vars);
            let film_row = if l.is_finite() {
                var < l.axial
            } else {
                var == l.position(NodeVar::Pressure)
            };
            film_row && node > 0 && node + 1 < l.nodes
        } else {
            (l.shaft(ShaftVar::X)..=l.shaft(ShaftVar::V)).contains(&row)
                && matches!(shaft, ShaftMode::Free)
        }
    }

    /// The differential rows in increasing order (docs/model.md §4.2, §4.6): N(J−1) Reynolds rows
    /// (N(J−1)(M−1) with the finite film), then the four shaft rows when the shaft is free.
    pub fn differential_rows(&self, shaft: &ShaftMode) -> Vec<usize> {
        (0..self.layout.len())
            .filter(|&row| self.is_differential(row, shaft))
            .collect()
    }

    /// The residual F(x) of the step from `old` with `inputs` and contact `modes`, the shaft
    /// free (Newton's law).
    pub fn residual(
        &self,
        x: &[f64],
        old: &OldLevel,
        inputs: &StepInputs,
        modes: &ContactModes,
        out: &mut [f64],
    ) {
        self.step_residual(x, old, inputs, modes, &ShaftMode::Free, out);
    }

    /// The residual of the step from `old` with `inputs`, contact `modes` and `shaft`: on the
    /// differential rows w(x) − w^n − Δt[θ f(x) + (1−θ) f^n], on the others g(x). With a
    /// prescribed shaft, `shaft` holds the journal's motion at the end of the step.
    pub fn step_residual(
        &self,
        x: &[f64],
        old: &OldLevel,
        inputs: &StepInputs,
        modes: &ContactModes,
        shaft: &ShaftMode,
        out: &mut [f64],
    ) {
        let level = Level::Step {
            old,
            dt: inputs.dt,
            theta: self.params.implicitness,
        };
        self.evaluate(
            x,
            inputs.bearing_number,
            inputs.load,
            inputs.tilt,
            modes,
            shaft,
            level,
            out,
        );
    }

    /// The steady residual: the rate f(x) on the differential rows (every time derivative
    /// zero), g(x) on the others, at bearing number Λ, load (l_x, l_y) and tilt (τ_x, τ_y).
    #[allow(clippy::too_many_arguments)]
    pub fn steady_residual(
        &self,
        x: &[f64],
        bearing_number: f64,
        load: [f64; 2],
        tilt: [f64; 2],
        modes: &ContactModes,
        shaft: &ShaftMode,
        out: &mut [f64],
    ) {
        self.evaluate(
            x,
            bearing_number,
            load,
            tilt,
            modes,
            shaft,
            Level::Steady,
            out,
        );
    }

    /// The storage w(x) on the differential rows, zero on the others.
    pub fn storage(&self, x: &[f64], shaft: &ShaftMode, out: &mut [f64]) {
        let l = &self.layout;
        out.fill(0.0);
        let film = self.film_system(0.0);
        if self.axial.is_some() {
            self.finite_storage(x, out);
        } else {
            for shell in 0..l.shells {
                for j in 1..l.nodes - 1 {
                    let row = l.mesh(shell, j, NodeVar::Pressure);
                    out[row] = film.storage(x[row], x[l.mesh(shell, j, NodeVar::Film)]);
                }
            }
        }
        if matches!(shaft, ShaftMode::Free) {
            for var in [ShaftVar::X, ShaftVar::Y, ShaftVar::U, ShaftVar::V] {
                out[l.shaft(var)] = x[l.shaft(var)];
            }
        }
    }

    /// The equations at `x` over the storage and rates they are made of, combined as `level`
    /// says on the differential rows; the algebraic rows are g(x) either way.
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        x: &[f64],
        bearing_number: f64,
        load: [f64; 2],
        tilt: [f64; 2],
        modes: &ContactModes,
        shaft: &ShaftMode,
        level: Level<'_>,
        out: &mut [f64],
    ) {
        let inputs = (bearing_number, load, tilt);
        match self.layout.long_mesh() {
            Some(ix) => self.evaluate_with(ix, x, inputs, modes, shaft, level, out),
            None => self.evaluate_with(&self.layout, x, inputs, modes, shaft, level, out),
        }
    }

    /// [`Discretisation::evaluate`] with the mesh indices of `ix`, the inputs (Λ, load,
    /// tilt).
    #[allow(clippy::too_many_arguments)]
    fn evaluate_with<I: MeshIndex>(
        &self,
        ix: I,
        x: &[f64],
        (bearing_number, load, tilt): (f64, [f64; 2], [f64; 2]),
        modes: &ContactModes,
        shaft: &ShaftMode,
        level: Level<'_>,
        out: &mut [f64],
    ) {
        let l = &self.layout;
        let nodes = l.nodes;
        let film = self.film_system(bearing_number);
        out.fill(0.0);
        for shell in 0..l.shells {
            let at = |j, var| x[ix.mesh(shell, j, var)];
            let row = |j, var| ix.mesh(shell, j, var);
            if self.axial.is_some() {
                // Eq. (1) across the width and the axial mean pressure.
                self.finite_film_residual(x, shell, bearing_number, level, out);
            } else {
                // Reynolds (15) and the pressure boundary conditions.
                out[row(0, NodeVar::Pressure)] = at(0, NodeVar::Pressure) - 1.0;
                out[row(nodes - 1, NodeVar::Pressure)] = at(nodes - 1, NodeVar::Pressure) - 1.0;
                film.divergences(
                    |j| at(j, NodeVar::Pressure),
                    |j| at(j, NodeVar::Film),
                    |j, divergence| {
                        let rate = film.rate(j, divergence);
                        out[row(j, NodeVar::Pressure)] = match level {
                            Level::Steady => rate,
                            Level::Step { old, dt, theta } => {
                                let k = row(j, NodeVar::Pressure);
                                let kh = row(j, NodeVar::Film);
                                let storage =
                                    film.storage(at(j, NodeVar::Pressure), at(j, NodeVar::Film));
                                let old_storage = film.storage(old.state[k], old.state[kh]);
                                let old_rate = film.rate(j, old.divergence[shell * nodes + j]);
                                storage
                                    - old_storage
                                    - dt * (theta * rate + (1.0 - theta) * old_rate)
                            }
                        };
                    },
                );
            }
            // Film thickness (8).
            for j in 0..nodes {
                out[row(j, NodeVar::Film)] = at(j, NodeVar::Film) + at(j, NodeVar::Deflection)
                    - self.rigid_film(x, shell, j);
            }
            // Beam: a(w, u) + ∫u(p − 1 + p_c)dx − f₀u(0) over the free test functions.
            if self.touching_with(ix, x, shell) {
                self.beam.residual(
                    at,
                    |j| at(j, NodeVar::Pressure) + self.asperity_pressure(x, shell, j).0,
                    x[l.shell(shell, ShellVar::F0)],
                    |j, var, value| out[row(j, var)] += value,
                );
            } else {
                self.beam.residual(
                    at,
                    |j| at(j, NodeVar::Pressure),
                    x[l.shell(shell, ShellVar::F0)],
                    |j, var, value| out[row(j, var)] += value,
                );
            }
            self.shell_border_residual(ix, x, shell, modes, out);
        }
        // The shaft: Newton's law (3)-(4), (16)-(17), or the prescribed motion.
        let s = |var| x[l.shaft(var)];
        match shaft {
            ShaftMode::Free => {
                let force = self.total_force_with(ix, x);
                let gamma = self.params.journal_coefficient;
                let storage = [
                    s(ShaftVar::X),
                    s(ShaftVar::Y),
                    s(ShaftVar::U),
                    s(ShaftVar::V),
                ];
                let rate = [
                    s(ShaftVar::U),
                    s(ShaftVar::V),
                    gamma * force[0] + load[0],
                    gamma * force[1] + load[1],
                ];
                let rows = [ShaftVar::X, ShaftVar::Y, ShaftVar::U, ShaftVar::V];
                match level {
                    Level::Steady => {
                        for (var, f) in rows.into_iter().zip(rate) {
                            out[l.shaft(var)] = f;
                        }
                    }
                    Level::Step { old, dt, theta } => {
                        let o = |var| old.state[l.shaft(var)];
                        let old_rate = [
                            o(ShaftVar::U),
                            o(ShaftVar::V),
                            gamma * old.force[0] + load[0],
                            gamma * old.force[1] + load[1],
                        ];
                        for (k, var) in rows.into_iter().enumerate() {
                            out[l.shaft(var)] = storage[k]
                                - o(var)
                                - dt * (theta * rate[k] + (1.0 - theta) * old_rate[k]);
                        }
                    }
                }
            }
            ShaftMode::Prescribed { position, velocity } => {
                out[l.shaft(ShaftVar::X)] = s(ShaftVar::X) - position[0];
                out[l.shaft(ShaftVar::Y)] = s(ShaftVar::Y) - position[1];
                out[l.shaft(ShaftVar::U)] = s(ShaftVar::U) - velocity[0];
                out[l.shaft(ShaftVar::V)] = s(ShaftVar::V) - velocity[1];
            }
        }
        // The journal's tilt, prescribed.
        if l.is_finite() {
            for (var, value) in [(TiltVar::X, tilt[0]), (TiltVar::Y, tilt[1])] {
                out[l.tilt(var)] = x[l.tilt(var)] - value;
            }
        }
    }

    /// The nine border equations of `shell`.
    fn shell_border_residual<I: MeshIndex>(
        &self,
        ix: I,
        x: &[f64],
        shell: usize,
        modes: &ContactModes,
        out: &mut [f64],
    ) {
        let l = &self.layout;
        let g = &self.geometry;
        let p = &self.params;
        let next = l.next(shell);
        let prev = l.previous(shell);
        let v = |i, var| x[l.shell(i, var)];
        let (f0, f1, f2, f3) = (
            v(shell, ShellVar::F0),
            v(shell, ShellVar::F1),
            v(shell, ShellVar::F2),
            v(shell, ShellVar::F3),
        );
        let (phi, g1, g3) = (
            v(shell, ShellVar::Rotation),
            v(shell, ShellVar::SpringGap),
            v(shell, ShellVar::ShellGap),
        );
        let [xi0, eta0] = g.unloaded[shell];
        let dxi = v(shell, ShellVar::Xi) - xi0;
        let deta = v(shell, ShellVar::Eta) - eta0;
        let touching = self.touching_with(ix, x, shell);
        let (moment, radial) = (0..l.nodes).fold((0.0, 0.0), |(m, r), j| {
            let k = shell * l.nodes + j;
            let excess = if touching {
                self.load_pressure(x, shell, j)
            } else {
                x[ix.mesh(shell, j, NodeVar::Pressure)] - 1.0
            };
            (
                m + self.moment_weight[k] * excess,
                r + self.radial_weight[k] * excess,
            )
        });
        let t = &self.trig;
        let ([arm_sin, arm_cos], [trailing_sin, trailing_cos]) = (t.arm[shell], t.trailing[shell]);
        let row = |var| l.shell(shell, var);
        out[row(ShellVar::F0)] = f1 * t.sin_alpha - f2 * t.sin_beta;
        out[row(ShellVar::F1)] = f1 * t.sin_delta + f0 * t.sin_arc - moment;
        out[row(ShellVar::F2)] = f1 + f0 * t.cos_gamma + f3 * t.cos_delta - radial;
        out[row(ShellVar::F3)] = v(next, ShellVar::F2) - v(next, ShellVar::F3) - f0;
        out[row(ShellVar::Rotation)] = x[ix.mesh(prev, 0, NodeVar::Film)]
            - x[ix.mesh(shell, l.nodes - 1, NodeVar::Film)]
            - p.step_height
            - g3;
        out[row(ShellVar::Xi)] =
            f1 / p.spring_stiffness - g.lever * phi - g1 - dxi * arm_sin - deta * arm_cos;
        out[row(ShellVar::Eta)] =
            f2 / p.spring_stiffness + phi - g3 - dxi * trailing_sin - deta * trailing_cos;
        // The closures: the gap held at zero while touching, the force while separated.
        for contact in ContactId::of_shell(shell, l.shells) {
            out[row(contact.gap_var())] = v(shell, contact.held(modes.closed(contact)));
        }
    }

    /// An empty [`BorderedSystem`] with this discretisation's block shapes and coupling
    /// patterns; [`Discretisation::jacobian`] fills in the values.
    pub fn new_system(&self) -> BorderedSystem {
        self.system_of::<f64>()
    }

    /// [`Discretisation::new_system`] over the field `T` (`Complex<f64>` for frequency
    /// responses); [`Discretisation::assemble`] fills in the values.
    pub fn system_of<T: Scalar>(&self) -> BorderedSystem<T> {
        self.structure(BlockShape::Whole)
    }

    /// The block structure of the Jacobian: the coupling patterns, the border rows' entries
    /// on p and, with every unknown, the film rows' couplings and the rotation rows'
    /// entries on h. Without h ([`BlockShape::WithoutFilm`]) the film's couplings start at
    /// zero and the rotation rows empty: the elimination fills them at each assembly.
    pub(super) fn structure<T: Scalar>(&self, shape: BlockShape) -> BorderedSystem<T> {
        let l = &self.layout;
        let (order, lower, upper) = shape.dimensions(l);
        let index = |j, var| shape.index(l, j, var);
        let mut system =
            BorderedSystem::<T>::new(&vec![order; l.shells], lower, upper, l.border_len());
        for (shell, block) in system.blocks.iter_mut().enumerate() {
            let nodes = 0..l.nodes;
            let film_rows = |weights: &dyn Fn(usize) -> f64| {
                let mut values = vec![T::ZERO; order];
                if shape == BlockShape::Whole {
                    for j in nodes.clone() {
                        values[l.local(j, NodeVar::Film)] = T::of_real(weights(j));
                    }
                }
                values
            };
            // Film thickness (8) depends alike on x_S and ξ_t, and on y_S and η_t.
            block.couplings.push(Coupling {
                columns: vec![
                    l.border_shell(shell, ShellVar::Xi),
                    l.border_shaft(ShaftVar::X),
                ],
                values: film_rows(&|j| -self.direction(shell, j)[0]),
            });
            block.couplings.push(Coupling {
                columns: vec![
                    l.border_shell(shell, ShellVar::Eta),
                    l.border_shaft(ShaftVar::Y),
                ],
                values: film_rows(&|j| -self.direction(shell, j)[1]),
            });
            let mut end_force = vec![T::ZERO; order];
            end_force[index(0, NodeVar::Deflection)] = -T::ONE;
            block.couplings.push(Coupling {
                columns: vec![l.border_shell(shell, ShellVar::F0)],
                values: end_force,
            });
            // The finite film's dependence on the tilt, filled in by `assemble`.
            if l.is_finite() {
                for var in [TiltVar::X, TiltVar::Y] {
                    block.couplings.push(Coupling {
                        columns: vec![l.border_tilt(var)],
                        values: vec![T::ZERO; order],
                    });
                }
            }
            // The rows of integrals of p − 1 + p_c(h): entry j is p_j; `assemble` appends
            // the asperity pressure's dependence on h_j at the nodes where it has one (room
            // is made for all of them, so that it does not allocate).
            let pressure_row = |row, weight: &dyn Fn(usize) -> f64| {
                let mut entries = Vec::with_capacity(2 * l.nodes);
                entries.extend(
                    (0..l.nodes).map(|j| (index(j, NodeVar::Pressure), T::of_real(weight(j)))),
                );
                BorderRow { row, entries }
            };
            block
                .border_rows
                .push(pressure_row(l.border_shell(shell, ShellVar::F1), &|j| {
                    -self.moment_weight[shell * l.nodes + j]
                }));
            block
                .border_rows
                .push(pressure_row(l.border_shell(shell, ShellVar::F2), &|j| {
                    -self.radial_weight[shell * l.nodes + j]
                }));
            for (row, node, value) in self.rotation_film_entries(shell) {
                let entries = match shape {
                    BlockShape::Whole => vec![(l.local(node, NodeVar::Film), T::of_real(value))],
                    BlockShape::WithoutFilm => Vec::with_capacity(1),
                };
                block.border_rows.push(BorderRow { row, entries });
            }
            // The shaft rows; their values depend on the weights and are set by `assemble`.
            block
                .border_rows
                .push(pressure_row(l.border_shaft(ShaftVar::U), &|_| 0.0));
            block
                .border_rows
                .push(pressure_row(l.border_shaft(ShaftVar::V), &|_| 0.0));
        }
        system
    }

    /// The beam rows' constant entries (on w', w and p, eq. (11)'s stiffness and load) of a
    /// shell block of `shape`, alone in a band matrix of that block's shape.
    pub(super) fn beam_band<T: Scalar>(&self, shape: BlockShape) -> BandMatrix<T> {
        let l = &self.layout;
        let (order, lower, upper) = shape.dimensions(l);
        let mut band = BandMatrix::zeros(order, lower, upper);
        self.beam.jacobian(|(j, rv), (k, cv), value| {
            band.add(
                shape.index(l, j, rv),
                shape.index(l, k, cv),
                T::of_real(value),
            );
        });
        band
    }

    /// The entries of eq. (12) on the film at the shells' ends, in the border rows numbered
    /// by the springs' rotation φ, the third and fourth border rows of `shell`'s block:
    /// (row, node of `shell`, ∂/∂h) for the row of this shell's spring (−h at the trailing
    /// edge) and of the next one's (+h at the leading edge).
    pub(super) fn rotation_film_entries(&self, shell: usize) -> [(usize, usize, f64); 2] {
        let l = &self.layout;
        [
            (l.border_shell(shell, ShellVar::Rotation), l.nodes - 1, -1.0),
            (l.border_shell(l.next(shell), ShellVar::Rotation), 0, 1.0),
        ]
    }

    /// Fills `system` (made by [`Discretisation::new_system`]) with the Jacobian ∂F/∂x at `x`
    /// of the step's residual [`Discretisation::residual`] (free shaft).
    pub fn jacobian(
        &self,
        x: &[f64],
        inputs: &StepInputs,
        modes: &ContactModes,
        system: &mut BorderedSystem,
    ) {
        self.step_jacobian(x, inputs, modes, &ShaftMode::Free, system);
    }

    /// The Jacobian of [`Discretisation::step_residual`]: ∂w/∂x − θΔt ∂f/∂x on the
    /// differential rows, ∂g/∂x on the others.
    pub fn step_jacobian(
        &self,
        x: &[f64],
        inputs: &StepInputs,
        modes: &ContactModes,
        shaft: &ShaftMode,
        system: &mut BorderedSystem,
    ) {
        let weights = Weights::step(inputs.dt, self.params.implicitness);
        self.assemble(x, inputs.bearing_number, weights, modes, shaft, system);
    }

    /// Fills `system` (made by [`Discretisation::system_of`]) with
    /// a·∂w/∂x + b·∂f/∂x on the differential rows and ∂g/∂x on the algebraic ones, at `x`,
    /// bearing number Λ, contact `modes` and `shaft` (only whether it is free matters),
    /// for weights (a, b) = (`weights.storage`, `weights.rate`) in any field:
    /// (1, −θΔt) is the step's Jacobian, (0, 1) the steady Jacobian A, (−μ, 1) the shifted
    /// pencil A − μB and (−iω, 1) the frequency response A − iωB of the linear analysis.
    pub fn assemble<T: Scalar>(
        &self,
        x: &[f64],
        bearing_number: f64,
        weights: Weights<T>,
        modes: &ContactModes,
        shaft: &ShaftMode,
        system: &mut BorderedSystem<T>,
    ) {
        self.assemble_into(x, bearing_number, weights, modes, shaft, system);
    }

    /// [`Discretisation::assemble`] into `target`: the whole blocks, or the blocks without h
    /// (`model::condensed`), which take the entries on h apart.
    pub(super) fn assemble_into<T: Scalar, S: JacobianTarget<T>>(
        &self,
        x: &[f64],
        bearing_number: f64,
        weights: Weights<T>,
        modes: &ContactModes,
        shaft: &ShaftMode,
        target: &mut S,
    ) {
        let l = &self.layout;
        let p = &self.params;
        let film = self.film_system(bearing_number);
        let free = matches!(shaft, ShaftMode::Free);
        let weight = |part: Part| match part {
            Part::Storage => weights.storage,
            Part::Rate => weights.rate,
            Part::Algebraic => T::ONE,
        };
        for shell in 0..l.shells {
            target.start_block(l, shell);
            let at = |j, var| x[l.mesh(shell, j, var)];
            if self.axial.is_some() {
                // Eq. (1) across the width and the axial mean pressure.
                self.finite_film_jacobian(x, shell, bearing_number, weights, target);
            } else {
                // Reynolds (15).
                film.derivatives(
                    |j| at(j, NodeVar::Pressure),
                    |j| at(j, NodeVar::Film),
                    |j, k, var, part, value| {
                        let column = match var {
                            FilmVar::Pressure => NodeVar::Pressure,
                            FilmVar::Film => NodeVar::Film,
                        };
                        target.add(
                            l,
                            shell,
                            (j, NodeVar::Pressure),
                            (k, column),
                            weight(part) * T::of_real(value),
                        );
                    },
                );
            }
            // Film thickness (8).
            target.film_rows(l, shell);
            // Beam, its load p − 1 + p_c(h) at the nodes (the constant part perhaps preloaded,
            // and then nothing to add where the asperities do not touch).
            let preloaded = target.beam_preloaded();
            if !preloaded || self.touching(x, shell) {
                self.beam.jacobian(|(j, rv), (k, cv), value| {
                    if !preloaded {
                        target.add(l, shell, (j, rv), (k, cv), T::of_real(value));
                    }
                    if cv == NodeVar::Pressure {
                        let slope = self.asperity_pressure(x, shell, k).1;
                        if slope != 0.0 {
                            target.add(
                                l,
                                shell,
                                (j, rv),
                                (k, NodeVar::Film),
                                T::of_real(value * slope),
                            );
                            if l.is_finite() {
                                let by_tilt = self.asperity_tilt_slopes(x, shell, k);
                                for (var, d) in [TiltVar::X, TiltVar::Y].into_iter().zip(by_tilt) {
                                    target.add_tilt(
                                        l,
                                        shell,
                                        Slot::Node(j, rv),
                                        var,
                                        T::of_real(value * d),
                                    );
                                }
                            }
                        }
                    }
                });
            }
            // The shell's moment (9) and radial resolution (10): −ω_j(…)·dp_c/dh at h_j, at
            // the nodes where the asperities touch.
            let nodes = l.nodes;
            for (r, weight) in [(0, &self.moment_weight), (1, &self.radial_weight)] {
                target.border_row(shell, r).entries.truncate(nodes);
                for j in 0..nodes {
                    let slope = self.asperity_pressure(x, shell, j).1;
                    if slope != 0.0 {
                        target.border_film(
                            l,
                            shell,
                            r,
                            j,
                            T::of_real(-weight[shell * nodes + j] * slope),
                        );
                    }
                }
            }
            // The shaft rows of P: the rate ΓF's Γ ω_j (sin θ_j, cos θ_j) at p_j and times
            // dp_c/dh at h_j where the asperities touch, or nothing when the journal's motion
            // is prescribed.
            for (r, component) in [(4, 0), (5, 1)] {
                target.border_row(shell, r).entries.truncate(nodes);
                for j in 0..nodes {
                    let value = if free {
                        weights.rate
                            * T::of_real(
                                p.journal_coefficient
                                    * self.mesh.weights[j]
                                    * self.direction(shell, j)[component],
                            )
                    } else {
                        T::ZERO
                    };
                    target.border_row(shell, r).entries[j].1 = value;
                    let slope = self.asperity_pressure(x, shell, j).1;
                    if free && slope != 0.0 {
                        target.border_film(l, shell, r, j, value * T::of_real(slope));
                    }
                }
            }
        }
        self.border_jacobian(weights, modes, shaft, target.corner());
        if l.is_finite() {
            self.tilt_border_jacobian(x, weights, free, target.corner());
        }
        target.finish(self);
    }

    /// Q, the border's own block: constant but for the weights (shaft rows) and the contact
    /// modes.
    fn border_jacobian<T: Scalar>(
        &self,
        weights: Weights<T>,
        modes: &ContactModes,
        shaft: &ShaftMode,
        q: &mut nalgebra::DMatrix<T>,
    ) {
        let l = &self.layout;
        let g = &self.geometry;
        let p = &self.params;
        q.fill(T::ZERO);
        for shell in 0..l.shells {
            let b = |var| l.border_shell(shell, var);
            let bn = |var| l.border_shell(l.next(shell), var);
            let mut set = |row, col, value: f64| q[(row, col)] = T::of_real(value);
            // The sines and cosines computed once (the same numbers).
            let t = &self.trig;
            set(b(ShellVar::F0), b(ShellVar::F1), t.sin_alpha);
            set(b(ShellVar::F0), b(ShellVar::F2), -t.sin_beta);
            set(b(ShellVar::F1), b(ShellVar::F1), t.sin_delta);
            set(b(ShellVar::F1), b(ShellVar::F0), t.sin_arc);
            set(b(ShellVar::F2), b(ShellVar::F1), 1.0);
            set(b(ShellVar::F2), b(ShellVar::F0), t.cos_gamma);
            set(b(ShellVar::F2), b(ShellVar::F3), t.cos_delta);
            set(b(ShellVar::F3), bn(ShellVar::F2), 1.0);
            set(b(ShellVar::F3), bn(ShellVar::F3), -1.0);
            set(b(ShellVar::F3), b(ShellVar::F0), -1.0);
            set(b(ShellVar::Rotation), b(ShellVar::ShellGap), -1.0);
            let ([arm_sin, arm_cos], [trailing_sin, trailing_cos]) =
                (t.arm[shell], t.trailing[shell]);
            set(b(ShellVar::Xi), b(ShellVar::F1), 1.0 / p.spring_stiffness);
            set(b(ShellVar::Xi), b(ShellVar::Rotation), -g.lever);
            set(b(ShellVar::Xi), b(ShellVar::SpringGap), -1.0);
            set(b(ShellVar::Xi), b(ShellVar::Xi), -arm_sin);
            set(b(ShellVar::Xi), b(ShellVar::Eta), -arm_cos);
            set(b(ShellVar::Eta), b(ShellVar::F2), 1.0 / p.spring_stiffness);
            set(b(ShellVar::Eta), b(ShellVar::Rotation), 1.0);
            set(b(ShellVar::Eta), b(ShellVar::ShellGap), -1.0);
            set(b(ShellVar::Eta), b(ShellVar::Xi), -trailing_sin);
            set(b(ShellVar::Eta), b(ShellVar::Eta), -trailing_cos);
            for contact in ContactId::of_shell(shell, l.shells) {
                let held = contact.held(modes.closed(contact));
                set(b(contact.gap_var()), b(held), 1.0);
            }
        }
        let s = |var| l.border_shaft(var);
        let rows = [ShaftVar::X, ShaftVar::Y, ShaftVar::U, ShaftVar::V];
        match shaft {
            ShaftMode::Free => {
                // Storage (x, y, u, v); rates u and v in the rows of x and y (ΓF's
                // pressure terms are in P).
                for var in rows {
                    q[(s(var), s(var))] = weights.storage;
                }
                q[(s(ShaftVar::X), s(ShaftVar::U))] = weights.rate;
                q[(s(ShaftVar::Y), s(ShaftVar::V))] = weights.rate;
            }
            ShaftMode::Prescribed { .. } => {
                for var in rows {
                    q[(s(var), s(var))] = T::ONE;
                }
            }
        }
        if l.is_finite() {
            for var in [TiltVar::X, TiltVar::Y] {
                q[(l.border_tilt(var), l.border_tilt(var))] = T::ONE;
            }
        }
    }
}
