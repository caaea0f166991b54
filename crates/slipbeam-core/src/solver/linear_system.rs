//! The global sparse system K δu = r on the free DOFs, solved by faer's sparse LU with partial
//! pivoting (general: the tangent may become indefinite once materials soften). The sparsity
//! pattern of a beam line never changes, so the symbolic structure, the value order and the
//! symbolic (fill-reducing, COLAMD) factorisation are computed once; each Newton iteration only
//! refills the values and factorises numerically.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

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

/// Sparse matrix with a fixed pattern and its factorisation. Everything a Newton iteration needs
/// (the compressed-column values, the numeric factors and the workspace) is allocated once: an
/// iteration scatters the assembled values, factorises into the same buffers and solves.
pub struct SparseSystem {
    n: usize,
    symbolic: SymbolicSparseColMat<usize>,
    /// Position in the compressed-column value array of every assembly entry.
    slot: Vec<usize>,
    csc: Vec<f64>,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factored: bool,
    work: MemBuffer,
    work_bytes: usize,
    /// Values in the order of the entries given to [`SparseSystem::new`] (duplicates summed).
    pub values: Vec<f64>,
}

impl SparseSystem {
    /// Pattern from the (row, col) entries, in assembly order.
    pub fn new(n: usize, entries: &[(usize, usize)]) -> Result<Self, LinearError> {
        let other = |e: &dyn std::fmt::Debug| LinearError::Other(format!("{e:?}"));
        let mut unique: Vec<(usize, usize)> = entries.iter().map(|&(r, c)| (c, r)).collect();
        unique.sort_unstable();
        unique.dedup();
        let mut col_ptr = vec![0usize; n + 1];
        for &(c, _) in &unique {
            col_ptr[c + 1] += 1;
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        let row_idx: Vec<usize> = unique.iter().map(|&(_, r)| r).collect();
        let slot = entries
            .iter()
            .map(|&(r, c)| {
                unique
                    .binary_search(&(c, r))
                    .map_err(|_| LinearError::Other("pattern".into()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let lu_symbolic = factorize_symbolic_lu(symbolic.as_ref(), Default::default()).map_err(|e| other(&e))?;
        let req = StackReq::any_of(&[
            lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let work = MemBuffer::try_new(req).map_err(|e| other(&e))?;
        let work_bytes = req.size_bytes();
        Ok(Self {
            n,
            csc: vec![0.0; unique.len()],
            symbolic,
            slot,
            lu_symbolic,
            numeric: NumericLu::new(),
            factored: false,
            work,
            work_bytes,
            values: vec![0.0; entries.len()],
        })
    }

    /// Number of equations.
    pub fn size(&self) -> usize {
        self.n
    }

    /// Stored nonzeros of the matrix pattern (each position once).
    pub fn nonzeros(&self) -> usize {
        self.csc.len()
    }

    /// Half-bandwidth of the pattern, max |row − col| over the stored entries.
    pub fn bandwidth(&self) -> usize {
        let (col_ptr, row_idx) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        (0..self.n)
            .flat_map(|c| row_idx[col_ptr[c]..col_ptr[c + 1]].iter().map(move |&r| r.abs_diff(c)))
            .max()
            .unwrap_or(0)
    }

    /// Bytes of the factorisation workspace allocated once for all iterations.
    pub fn workspace_bytes(&self) -> usize {
        self.work_bytes
    }

    /// The current matrix as (row, col, value) entries; repeated positions are to be summed.
    pub fn triplets(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        let (col_ptr, row_idx) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        let col_of = move |k: usize| col_ptr.partition_point(|&p| p <= k) - 1;
        self.slot
            .iter()
            .zip(&self.values)
            .map(move |(&k, &v)| (row_idx[k], col_of(k), v))
    }

    /// Factorises the current values (kept for [`SparseSystem::solve_in_place`]).
    pub fn factor(&mut self) -> Result<(), LinearError> {
        self.factored = false;
        self.csc.iter_mut().for_each(|v| *v = 0.0);
        for (&k, &v) in self.slot.iter().zip(&self.values) {
            self.csc[k] += v;
        }
        let mat = SparseColMatRef::new(self.symbolic.as_ref(), &self.csc);
        let stack = MemStack::new(&mut self.work);
        self.lu_symbolic
            .factorize_numeric_lu(&mut self.numeric, mat, Par::Seq, stack, Default::default())
            .map_err(|e| match e {
                faer::sparse::linalg::LuError::SymbolicSingular { index } => LinearError::Singular(index),
                other => LinearError::Other(format!("{other:?}")),
            })?;
        self.factored = true;
        Ok(())
    }

    /// Solves with the last factorisation, in place; fails if there is none or the solution is
    /// not finite (a numerically singular matrix).
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearError> {
        if !self.factored {
            return Err(LinearError::Other("no factorisation".into()));
        }
        let n = self.n;
        let lu = LuRef::new_unchecked(&self.lu_symbolic, &self.numeric);
        let stack = MemStack::new(&mut self.work);
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            stack,
        );
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearError::NonFinite)
        }
    }
}
