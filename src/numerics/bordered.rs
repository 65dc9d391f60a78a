//! The bordered block system of the paper's Newton step (section 3, eqs. (18) and (19)):
//!
//! ```text
//! [ A  B ] [x₁]   [c]
//! [ P  Q ] [x₂] = [d],     A = diag(A₁, …, A_m), each A_i banded.
//! ```
//!
//! Solved by the Schur complement, as the paper lists it:
//! 1. solve A z = c, 2. solve A W = B, 3. solve (Q − P W) x₂ = d − P z, 4. x₁ = z − W x₂.
//!
//! Each A_i is factored once by banded LU and serves all its right-hand sides; the small dense
//! system of step 3 is solved by dense LU with partial pivoting ([`DenseLu`]), formed and
//! factored in storage allocated once, so that a re-factorisation allocates nothing.
//!
//! Everything is generic over the field `T` ([`Scalar`]): `f64` (the default) for the time
//! step and the steady problem, `Complex<f64>` for the frequency response iω·B − A of the
//! analysis layer.
//!
//! B and P are sparse: block i couples to the border through a few columns of B (each stored
//! as a dense vector over the block, possibly shared by several border columns that have the
//! same entries) and a few rows of P (stored as index/value pairs).

use super::banded::{BandLu, BandMatrix, Interleaved, LANES, SingularMatrix, TOGETHER};
use super::dense::DenseLu;
use super::scalar::Scalar;
use nalgebra::DMatrix;
use std::fmt;
use std::time::{Duration, Instant};

/// A column of B restricted to one block: the same `values` stand in each border column of
/// `columns` (for example, a film equation depends alike on the shaft position x_S and on
/// the shell position ξ_t, so A⁻¹ of that column is computed once).
#[derive(Debug, Clone, PartialEq)]
pub struct Coupling<T = f64> {
    /// Border columns (indices into x₂) that this vector belongs to.
    pub columns: Vec<usize>,
    /// Entries over the block's rows.
    pub values: Vec<T>,
}

/// A row of P restricted to one block: border row `row` has `entries` (block index, value).
#[derive(Debug, Clone, PartialEq)]
pub struct BorderRow<T = f64> {
    /// The border row (index into x₂).
    pub row: usize,
    /// (index within the block, value).
    pub entries: Vec<(usize, T)>,
}

impl<T: Scalar> BorderRow<T> {
    /// Σ value·`x[index]` over the entries, in four interleaved partial sums (a single running
    /// sum would wait on every addition).
    #[inline]
    pub fn dot(&self, x: &[T]) -> T {
        let mut sums = [T::ZERO; 4];
        let chunks = self.entries.chunks_exact(4);
        let rest = chunks.remainder();
        for chunk in chunks {
            for (sum, &(k, v)) in sums.iter_mut().zip(chunk) {
                *sum += v * x[k];
            }
        }
        for (sum, &(k, v)) in sums.iter_mut().zip(rest) {
            *sum += v * x[k];
        }
        (sums[0] + sums[1]) + (sums[2] + sums[3])
    }
}

/// One diagonal block with its couplings to the border.
#[derive(Debug, Clone, PartialEq)]
pub struct Block<T = f64> {
    /// A_i.
    pub matrix: BandMatrix<T>,
    /// The nonzero columns of B in this block's rows.
    pub couplings: Vec<Coupling<T>>,
    /// The nonzero rows of P in this block's columns.
    pub border_rows: Vec<BorderRow<T>>,
}

/// Why the bordered solve failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BorderedError {
    /// A diagonal block is singular.
    SingularBlock {
        /// Which block.
        block: usize,
        /// Where its elimination stopped.
        cause: SingularMatrix,
    },
    /// The Schur complement Q − P A⁻¹ B is singular.
    SingularSchur,
}

impl fmt::Display for BorderedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BorderedError::SingularBlock { block, cause } => {
                write!(f, "block {block}: {cause}")
            }
            BorderedError::SingularSchur => write!(f, "the Schur complement is singular"),
        }
    }
}

impl std::error::Error for BorderedError {}

/// Time spent in each part of the bordered solve, when profiling is on.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BorderedProfile {
    /// Banded LU of the blocks A_i.
    pub band_factor: Duration,
    /// Banded forward and back substitutions (A⁻¹B and A⁻¹c, steps 1, 2 and 4).
    pub band_solve: Duration,
    /// Forming S = Q − P A⁻¹ B, its dense LU and the dense solve (step 3).
    pub schur: Duration,
}

impl BorderedProfile {
    /// Adds `other` to `self`.
    pub fn accumulate(&mut self, other: &BorderedProfile) {
        self.band_factor += other.band_factor;
        self.band_solve += other.band_solve;
        self.schur += other.schur;
    }
}

/// A stopwatch that costs nothing when profiling is off.
struct Lap(Option<Instant>);

impl Lap {
    fn start(on: bool) -> Self {
        Lap(on.then(Instant::now))
    }
    /// Adds the time since the last lap to `into` and starts the next lap.
    fn add(&mut self, into: &mut Duration) {
        if let Some(start) = self.0 {
            let now = Instant::now();
            *into += now - start;
            self.0 = Some(now);
        }
    }
}

/// The whole matrix [A B; P Q] and the work space of its Schur-complement solve.
#[derive(Debug, Clone)]
pub struct BorderedSystem<T = f64> {
    /// The diagonal blocks of A with their parts of B and P.
    pub blocks: Vec<Block<T>>,
    /// Q, the border's own square block.
    pub corner: DMatrix<T>,
    factors: Vec<BandLu<T>>,
    /// A_i⁻¹ of each coupling vector, per block.
    solved: Vec<Vec<Vec<T>>>,
    /// S = Q − P A⁻¹ B, formed and factored in place.
    schur: DenseLu<T>,
    reduced: Vec<T>,
    /// All blocks have one order and bandwidth: their substitutions can be interleaved.
    equal_blocks: bool,
    /// With equal blocks: the factors of each group of [`LANES`] consecutive blocks side by
    /// side (the blocks after the last whole group keep their own in `factors`).
    lanes: Vec<Interleaved<T>>,
    /// Right-hand sides of one group side by side, [`TOGETHER`] of them, for the couplings'
    /// solves.
    lane_rhs: Vec<T>,
    /// Time spent, accumulated while `Some`.
    pub profile: Option<BorderedProfile>,
}

impl<T: Scalar> BorderedSystem<T> {
    /// A system of zero blocks of the given order and bandwidths, with a border of size
    /// `border`. Couplings and border rows are to be pushed by the caller.
    pub fn new(block_orders: &[usize], kl: usize, ku: usize, border: usize) -> Self {
        let blocks: Vec<Block<T>> = block_orders
            .iter()
            .map(|&n| Block {
                matrix: BandMatrix::zeros(n, kl, ku),
                couplings: Vec::new(),
                border_rows: Vec::new(),
            })
            .collect();
        let factors = blocks
            .iter()
            .map(|b| {
                let mut identity = b.matrix.clone();
                for i in 0..identity.order() {
                    identity.set(i, i, T::ONE);
                }
                BandLu::factor(&identity).expect("the identity is regular")
            })
            .collect();
        let equal_blocks = block_orders.windows(2).all(|w| w[0] == w[1]);
        let order = block_orders.first().copied().unwrap_or(0);
        let groups = if equal_blocks {
            block_orders.len() / LANES
        } else {
            0
        };
        BorderedSystem {
            solved: vec![Vec::new(); blocks.len()],
            lanes: (0..groups)
                .map(|_| Interleaved::new(order, kl, ku))
                .collect(),
            lane_rhs: vec![
                T::ZERO;
                if groups > 0 {
                    TOGETHER * LANES * order
                } else {
                    0
                }
            ],
            blocks,
            corner: DMatrix::from_element(border, border, T::ZERO),
            factors,
            schur: DenseLu::new(border),
            reduced: vec![T::ZERO; border],
            equal_blocks,
            profile: None,
        }
    }

    /// Size of the border, dim x₂.
    pub fn border(&self) -> usize {
        self.corner.nrows()
    }

    /// Total order of the system.
    pub fn order(&self) -> usize {
        self.blocks.iter().map(|b| b.matrix.order()).sum::<usize>() + self.border()
    }

    /// Factors every A_i, forms the Schur complement S = Q − P A⁻¹ B and factors it: after
    /// this, [`BorderedSystem::solve`] serves any number of right-hand sides. Allocates
    /// nothing once the system has been factored before.
    pub fn factor(&mut self) -> Result<(), BorderedError> {
        let mut profile = self.profile.unwrap_or_default();
        let mut lap = Lap::start(self.profile.is_some());
        let border = self.corner.nrows();
        let schur = self.schur.matrix_mut();
        schur.copy_from_slice(self.corner.as_slice());
        // The groups of LANES blocks, factored and solved side by side.
        let grouped = self.lanes.len() * LANES;
        for (g, lanes) in self.lanes.iter_mut().enumerate() {
            let b = &self.blocks[g * LANES..(g + 1) * LANES];
            lanes
                .factor([&b[0].matrix, &b[1].matrix, &b[2].matrix, &b[3].matrix])
                .map_err(|(lane, cause)| BorderedError::SingularBlock {
                    block: g * LANES + lane,
                    cause,
                })?;
            lap.add(&mut profile.band_factor);
            let n = lanes.order();
            let couplings = b
                .iter()
                .map(|block| block.couplings.len())
                .max()
                .unwrap_or(0);
            for (lane, block) in b.iter().enumerate() {
                let solved = &mut self.solved[g * LANES + lane];
                solved.resize(block.couplings.len(), Vec::new());
                for w in solved.iter_mut() {
                    w.resize(n, T::ZERO);
                }
            }
            // The couplings TOGETHER at a time (the bearing's three in one pass), the rest
            // one by one.
            let mut first = 0;
            while first < couplings {
                let count = if couplings - first >= TOGETHER {
                    TOGETHER
                } else {
                    1
                };
                let rhs = &mut self.lane_rhs[..count * LANES * n];
                for (q, column) in rhs.chunks_exact_mut(LANES * n).enumerate() {
                    for (lane, block) in b.iter().enumerate() {
                        let target = &mut column[lane * n..(lane + 1) * n];
                        match block.couplings.get(first + q) {
                            Some(coupling) => target.copy_from_slice(&coupling.values),
                            None => target.fill(T::ZERO),
                        }
                    }
                }
                if count == TOGETHER {
                    lanes.solve_many::<TOGETHER>(rhs);
                } else {
                    lanes.solve(rhs);
                }
                for (q, column) in rhs.chunks_exact(LANES * n).enumerate() {
                    for (lane, block) in b.iter().enumerate() {
                        if first + q < block.couplings.len() {
                            self.solved[g * LANES + lane][first + q]
                                .copy_from_slice(&column[lane * n..(lane + 1) * n]);
                        }
                    }
                }
                first += count;
            }
            lap.add(&mut profile.band_solve);
        }
        for (index, block) in self.blocks.iter().enumerate() {
            if index >= grouped {
                let lu = &mut self.factors[index];
                lu.refactor(&block.matrix)
                    .map_err(|cause| BorderedError::SingularBlock {
                        block: index,
                        cause,
                    })?;
                lap.add(&mut profile.band_factor);
                let solved = &mut self.solved[index];
                solved.resize(block.couplings.len(), Vec::new());
                for (w, coupling) in solved.iter_mut().zip(&block.couplings) {
                    w.clear();
                    w.extend_from_slice(&coupling.values);
                    lu.solve(w);
                }
                lap.add(&mut profile.band_solve);
            }
            let solved = &self.solved[index];
            for border_row in &block.border_rows {
                for (w, coupling) in solved.iter().zip(&block.couplings) {
                    let dot = border_row.dot(w);
                    for &column in &coupling.columns {
                        schur[column * border + border_row.row] -= dot;
                    }
                }
            }
            lap.add(&mut profile.schur);
        }
        let regular = self.schur.factor().is_ok();
        lap.add(&mut profile.schur);
        if let Some(p) = &mut self.profile {
            *p = profile;
        }
        if regular {
            Ok(())
        } else {
            Err(BorderedError::SingularSchur)
        }
    }

    /// Solves the system for the right-hand side `rhs` = [c; d] in place, after
    /// [`BorderedSystem::factor`]. Does not allocate.
    pub fn solve(&mut self, rhs: &mut [T]) -> Result<(), BorderedError> {
        assert_eq!(
            rhs.len(),
            self.order(),
            "right-hand side has the wrong length"
        );
        if !self.schur.is_factored() {
            return Err(BorderedError::SingularSchur);
        }
        let mut profile = self.profile.unwrap_or_default();
        let mut lap = Lap::start(self.profile.is_some());
        let mesh_len = rhs.len() - self.corner.nrows();
        let (c, d) = rhs.split_at_mut(mesh_len);
        // Step 1 and the right-hand side of step 3: z = A⁻¹c, d − P z.
        let reduced = &mut self.reduced;
        reduced.copy_from_slice(d);
        if !self.lanes.is_empty() {
            let grouped = self.lanes.len() * LANES;
            let n = self.blocks[0].matrix.order();
            let (together, rest) = c.split_at_mut(grouped * n);
            for (lanes, part) in self
                .lanes
                .iter_mut()
                .zip(together.chunks_exact_mut(LANES * n))
            {
                lanes.solve(part);
            }
            BandLu::solve_blocks(&self.factors[grouped..], rest);
        } else if self.equal_blocks {
            BandLu::solve_blocks(&self.factors, c);
        } else {
            let mut offset = 0;
            for (lu, block) in self.factors.iter().zip(&self.blocks) {
                let n = block.matrix.order();
                lu.solve(&mut c[offset..offset + n]);
                offset += n;
            }
        }
        let mut offset = 0;
        for block in &self.blocks {
            let n = block.matrix.order();
            let z = &c[offset..offset + n];
            for border_row in &block.border_rows {
                let dot = border_row.dot(z);
                reduced[border_row.row] -= dot;
            }
            offset += n;
        }
        lap.add(&mut profile.band_solve);
        // Step 3: the small dense system.
        if !self.schur.solve(reduced) {
            return Err(BorderedError::SingularSchur);
        }
        d.copy_from_slice(reduced);
        lap.add(&mut profile.schur);
        // Step 4: x₁ = z − W x₂.
        let mut offset = 0;
        for (index, block) in self.blocks.iter().enumerate() {
            let n = block.matrix.order();
            let x1 = &mut c[offset..offset + n];
            let mut terms = self.solved[index]
                .iter()
                .zip(&block.couplings)
                .map(|(w, coupling)| {
                    let scale = coupling
                        .columns
                        .iter()
                        .fold(T::ZERO, |sum, &col| sum + reduced[col]);
                    (w.as_slice(), scale)
                })
                .filter(|&(_, scale)| scale != T::ZERO);
            // Three columns at a time, each entry of x₁ read and written once for them, the
            // subtractions in the same order as one column after another.
            loop {
                match (terms.next(), terms.next(), terms.next()) {
                    (Some((w0, s0)), Some((w1, s1)), Some((w2, s2))) => {
                        for (((xi, &a), &b), &c) in x1.iter_mut().zip(w0).zip(w1).zip(w2) {
                            *xi = *xi - a * s0 - b * s1 - c * s2;
                        }
                    }
                    (Some((w0, s0)), Some((w1, s1)), None) => {
                        for ((xi, &a), &b) in x1.iter_mut().zip(w0).zip(w1) {
                            *xi = *xi - a * s0 - b * s1;
                        }
                        break;
                    }
                    (Some((w0, s0)), None, None) => {
                        for (xi, &a) in x1.iter_mut().zip(w0) {
                            *xi -= a * s0;
                        }
                        break;
                    }
                    _ => break,
                }
            }
            offset += n;
        }
        lap.add(&mut profile.band_solve);
        if let Some(p) = &mut self.profile {
            *p = profile;
        }
        Ok(())
    }

    /// The whole matrix as a dense one (for tests and the dense baseline).
    pub fn to_dense(&self) -> DMatrix<T> {
        let n = self.order();
        let mesh_len = n - self.border();
        let mut dense = DMatrix::from_element(n, n, T::ZERO);
        let mut offset = 0;
        for block in &self.blocks {
            let m = block.matrix.order();
            for i in 0..m {
                for j in 0..m {
                    dense[(offset + i, offset + j)] = block.matrix.get(i, j);
                }
            }
            for coupling in &block.couplings {
                for &column in &coupling.columns {
                    for (i, &v) in coupling.values.iter().enumerate() {
                        dense[(offset + i, mesh_len + column)] += v;
                    }
                }
            }
            for border_row in &block.border_rows {
                for &(k, v) in &border_row.entries {
                    dense[(mesh_len + border_row.row, offset + k)] += v;
                }
            }
            offset += m;
        }
        let border = self.border();
        dense
            .view_mut((mesh_len, mesh_len), (border, border))
            .copy_from(&self.corner);
        dense
    }

    /// y = M x with the whole matrix M = [A B; P Q] (for checks of a solve).
    pub fn mul_vec(&self, x: &[T], y: &mut [T]) {
        let n = self.order();
        assert_eq!((x.len(), y.len()), (n, n), "vectors of the wrong length");
        let border = self.border();
        let mesh_len = n - border;
        let (x1, x2) = x.split_at(mesh_len);
        let (y1, y2) = y.split_at_mut(mesh_len);
        for (i, yi) in y2.iter_mut().enumerate() {
            *yi = (0..border).fold(T::ZERO, |s, j| s + self.corner[(i, j)] * x2[j]);
        }
        let mut offset = 0;
        for block in &self.blocks {
            let m = block.matrix.order();
            let (xb, yb) = (&x1[offset..offset + m], &mut y1[offset..offset + m]);
            block.matrix.mul_vec(xb, yb);
            for coupling in &block.couplings {
                let scale = coupling.columns.iter().fold(T::ZERO, |s, &col| s + x2[col]);
                for (yi, &v) in yb.iter_mut().zip(&coupling.values) {
                    *yi += v * scale;
                }
            }
            for border_row in &block.border_rows {
                y2[border_row.row] += border_row.dot(xb);
            }
            offset += m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    fn next(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    #[test]
    fn schur_solve_matches_dense_solve() {
        let mut seed = 7;
        let (kl, ku, border) = (3, 2, 6);
        let mut system = BorderedSystem::new(&[20, 17], kl, ku, border);
        for block in &mut system.blocks {
            let n = block.matrix.order();
            for i in 0..n {
                for j in i.saturating_sub(kl)..=(i + ku).min(n - 1) {
                    let v = next(&mut seed) + if i == j { 4.0 } else { 0.0 };
                    block.matrix.set(i, j, v);
                }
            }
            block.couplings.push(Coupling {
                columns: vec![0, 3],
                values: (0..n).map(|_| next(&mut seed)).collect(),
            });
            block.couplings.push(Coupling {
                columns: vec![5],
                values: (0..n).map(|_| next(&mut seed)).collect(),
            });
            block.border_rows.push(BorderRow {
                row: 1,
                entries: vec![(0, next(&mut seed)), (n - 1, next(&mut seed))],
            });
            block.border_rows.push(BorderRow {
                row: 4,
                entries: (0..n).map(|k| (k, next(&mut seed))).collect(),
            });
        }
        for i in 0..border {
            for j in 0..border {
                system.corner[(i, j)] = next(&mut seed) + if i == j { 3.0 } else { 0.0 };
            }
        }
        let n = system.order();
        let rhs: Vec<f64> = (0..n).map(|_| next(&mut seed)).collect();
        let reference = system
            .to_dense()
            .lu()
            .solve(&DVector::from_vec(rhs.clone()))
            .unwrap();
        system.factor().unwrap();
        let mut x = rhs;
        system.solve(&mut x).unwrap();
        for i in 0..n {
            assert!(
                (x[i] - reference[i]).abs() < 1e-11,
                "{i}: {} vs {}",
                x[i],
                reference[i]
            );
        }
    }
}
