//! The global sparse system K δu = r on the free DOFs, solved by faer's sparse LU with partial
//! pivoting (general: the tangent may become indefinite once materials soften). The sparsity
//! pattern of a beam line never changes, so the symbolic structure, the value order and the
//! symbolic (fill-reducing, COLAMD) factorisation are computed once; each Newton iteration only
//! refills the values and factorises numerically.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use faer::MatMut;

/// Why a solve failed.
#[derive(Debug, Clone, PartialEq)]
pub enum LinearError {
    /// No pivot could be found at this equation.
    Singular(usize),
    /// The factorisation produced NaN or infinity.
    NonFinite,
    /// Allocation failure or another library error.
    Other(String),
}

/// Sparse matrix with a fixed pattern and its factorisation.
pub struct SparseSystem {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    lu_symbolic: SymbolicLu<usize>,
    entries: Vec<(usize, usize)>,
    lu: Option<Lu<usize, f64>>,
    /// Values in the order of the entries given to [`SparseSystem::new`] (duplicates summed).
    pub values: Vec<f64>,
}

impl SparseSystem {
    /// Pattern from the (row, col) entries, in assembly order.
    pub fn new(n: usize, entries: &[(usize, usize)]) -> Result<Self, LinearError> {
        let pairs: Vec<Pair<usize, usize>> = entries.iter().map(|&(r, c)| Pair::new(r, c)).collect();
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(n, n, &pairs)
            .map_err(|e| LinearError::Other(format!("{e:?}")))?;
        let lu_symbolic = SymbolicLu::try_new(symbolic.as_ref()).map_err(|e| LinearError::Other(format!("{e:?}")))?;
        Ok(Self {
            n,
            symbolic,
            argsort,
            lu_symbolic,
            entries: entries.to_vec(),
            lu: None,
            values: vec![0.0; entries.len()],
        })
    }

    /// Number of equations.
    pub fn size(&self) -> usize {
        self.n
    }

    /// The current matrix as (row, col, value) entries; repeated positions are to be summed.
    pub fn triplets(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        self.entries.iter().zip(&self.values).map(|(&(r, c), &v)| (r, c, v))
    }

    /// Factorises the current values (kept for [`SparseSystem::solve_in_place`]).
    pub fn factor(&mut self) -> Result<(), LinearError> {
        self.lu = None;
        let mat = SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, &self.values)
            .map_err(|e| LinearError::Other(format!("{e:?}")))?;
        let lu = Lu::try_new_with_symbolic(self.lu_symbolic.clone(), mat.as_ref()).map_err(|e| match e {
            faer::sparse::linalg::LuError::SymbolicSingular { index } => LinearError::Singular(index),
            other => LinearError::Other(format!("{other:?}")),
        })?;
        self.lu = Some(lu);
        Ok(())
    }

    /// Solves with the last factorisation, in place; fails if there is none or the solution is
    /// not finite (a numerically singular matrix).
    pub fn solve_in_place(&self, rhs: &mut [f64]) -> Result<(), LinearError> {
        let lu = self
            .lu
            .as_ref()
            .ok_or_else(|| LinearError::Other("no factorisation".into()))?;
        let n = self.n;
        lu.solve_in_place(MatMut::from_column_major_slice_mut(rhs, n, 1));
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearError::NonFinite)
        }
    }
}
