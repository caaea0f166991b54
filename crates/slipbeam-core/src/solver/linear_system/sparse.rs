//! The general sparse path: faer's sparse LU with partial pivoting (the tangent may become
//! indefinite once materials soften), for patterns whose band would be wide. The symbolic
//! (fill-reducing, COLAMD) factorisation is computed once per pattern; each factorisation is
//! numeric only, into buffers allocated once.

use super::LinearError;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

/// The symbolic factorisation of a pattern, its numeric factors and the workspace.
pub struct SparseLu {
    n: usize,
    lu_symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    work: MemBuffer,
    work_bytes: usize,
}

impl SparseLu {
    /// The symbolic factorisation of the compressed-column `pattern`.
    pub fn new(pattern: &SymbolicSparseColMat<usize>) -> Result<Self, LinearError> {
        let other = |e: &dyn std::fmt::Debug| LinearError::Other(format!("{e:?}"));
        let lu_symbolic = factorize_symbolic_lu(pattern.as_ref(), Default::default()).map_err(|e| other(&e))?;
        let req = StackReq::any_of(&[
            lu_symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()),
            lu_symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let work = MemBuffer::try_new(req).map_err(|e| other(&e))?;
        Ok(Self {
            n: pattern.nrows(),
            lu_symbolic,
            numeric: NumericLu::new(),
            work,
            work_bytes: req.size_bytes(),
        })
    }

    /// Bytes of the workspace allocated once for all factorisations.
    pub fn bytes(&self) -> usize {
        self.work_bytes
    }

    /// Factorises the matrix of `pattern` with the compressed-column `values`.
    pub fn factor(&mut self, pattern: &SymbolicSparseColMat<usize>, values: &[f64]) -> Result<(), LinearError> {
        let mat = SparseColMatRef::new(pattern.as_ref(), values);
        let stack = MemStack::new(&mut self.work);
        self.lu_symbolic
            .factorize_numeric_lu(&mut self.numeric, mat, Par::Seq, stack, Default::default())
            .map_err(|e| match e {
                faer::sparse::linalg::LuError::SymbolicSingular { index } => LinearError::Singular(index),
                other => LinearError::Other(format!("{other:?}")),
            })?;
        Ok(())
    }

    /// Solves with the last factorisation, in place.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let lu = LuRef::new_unchecked(&self.lu_symbolic, &self.numeric);
        let stack = MemStack::new(&mut self.work);
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, self.n, 1),
            Par::Seq,
            stack,
        );
    }
}
