//! The Cholesky factorisation and solve both least-squares formulations use (`solve.rs`'s
//! normal equations, `dual.rs`'s dual system), and the ridge they add.

use super::simd::clear_upper_simd_state;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt;
use faer::{MatMut, Par};

/// Relative ridge added to the diagonal of A^T A: lambda = RIDGE * trace / size.
pub(crate) const RIDGE: f64 = 1e-10;

/// The parallelism of the Cholesky factorisations and solves: a fixed degree, because faer
/// splits a factorisation by the degree asked, not by the threads there are (with its
/// global setting, 1 and 2 threads gave different bits at 5103 unknowns), so the bytes do
/// not depend on the thread count. 2 is what the global setting gave on the 2-core
/// machines the shipped models were trained on, so their bytes stay.
pub(crate) fn factor_par() -> Par {
    Par::rayon(2)
}

/// Factor the lower triangle of `a` (column-major n x n) in place and solve for `rhs` in
/// place; `false` if a pivot is not positive.
pub(crate) fn cholesky_solve_in_place(a: MatMut<'_, f64>, rhs: &mut [f64]) -> bool {
    let n = a.nrows();
    let par = factor_par();
    let mut a = a;
    let mut mem = MemBuffer::new(llt::factor::cholesky_in_place_scratch::<f64>(
        n,
        par,
        Default::default(),
    ));
    let factored = llt::factor::cholesky_in_place(
        a.as_mut(),
        Default::default(),
        par,
        MemStack::new(&mut mem),
        Default::default(),
    );
    clear_upper_simd_state();
    if factored.is_err() {
        return false;
    }
    llt::solve::solve_in_place(
        a.as_ref(),
        MatMut::from_column_major_slice_mut(rhs, n, 1),
        par,
        MemStack::new(&mut MemBuffer::new(StackReq::EMPTY)),
    );
    clear_upper_simd_state();
    true
}
