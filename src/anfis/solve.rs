//! Solving the least-squares problem for the consequents: Cholesky of the normal
//! equations (formed by `lsq.rs`) with a tiny ridge, column-pivoted QR of the explicit
//! design matrix as the fallback; results mapped back to input units and checked finite.
//! [`least_squares`] forms and solves in one call.

pub(crate) use super::cholesky::RIDGE;
use super::cholesky::cholesky_solve_in_place;
use super::dual;
use super::error::{AnfisError, Result};
use super::eval::fires;
use super::lsq::normal_equations;
use super::model::Model;
use super::scaling::{NormalEq, Scaling};
use super::simd::clear_upper_simd_state;
use faer::Mat;
use faer::prelude::*;

/// How the consequents were solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SolveMethod {
    /// Cholesky of the ridged normal equations.
    Cholesky,
    /// Column-pivoted QR of the ridged design matrix, after Cholesky failed.
    QrFallback,
    /// Cholesky of the ridged dual system A A^T + lambda I (fewer rows than consequents).
    Dual,
}

impl SolveMethod {
    /// The variant's name, as `bench anfis` prints it.
    pub(crate) fn name(self) -> &'static str {
        match self {
            SolveMethod::Cholesky => "Cholesky",
            SolveMethod::QrFallback => "QrFallback",
            SolveMethod::Dual => "Dual",
        }
    }
}

/// Solve (A^T A + lambda I) theta = A^T y by Cholesky; `None` if it fails or is not finite.
pub(crate) fn solve_cholesky(ne: &NormalEq) -> Option<Vec<f64>> {
    let p = ne.aty.len();
    let mut m = ne.ata.clone();
    let trace: f64 = (0..p).map(|i| m[(i, i)]).sum();
    let lambda = RIDGE * (trace / p as f64).max(f64::MIN_POSITIVE);
    for i in 0..p {
        m[(i, i)] += lambda;
    }
    let mut theta = ne.aty.clone();
    if !cholesky_solve_in_place(m.as_mut(), &mut theta) {
        return None;
    }
    theta.iter().all(|v| v.is_finite()).then_some(theta)
}

/// The design matrix A (rows x n_rules(d+1), d the regressors) in the given scaling; used by the QR
/// fallback and by tests (it is large: avoid on big data).
pub(crate) fn design_matrix(model: &Model, x: &[f64], scaling: &Scaling) -> Mat<f64> {
    let n = model.n_inputs();
    let d = model.regressors();
    let n1 = d + 1;
    let rows = x.len() / n;
    let mut a = Mat::<f64>::zeros(rows, model.n_rules() * n1);
    let mut s = model.scratch();
    for (row, xr) in x.chunks_exact(n).enumerate() {
        let total = model.fire(xr, &mut s);
        if !fires(total) {
            continue;
        }
        for (j, wj) in s.w.iter().enumerate() {
            let wb = wj / total;
            for k in 0..d {
                a[(row, j * n1 + k)] = wb * (xr[k] - scaling.centre[k]) / scaling.half[k];
            }
            a[(row, j * n1 + d)] = wb;
        }
    }
    a
}

/// Least-squares consequents (input units) for the model's premises on (x, y), in the
/// formulation its size takes ([`by_size`]).
pub(crate) fn least_squares(
    model: &Model,
    x: &[f64],
    y: &[f64],
) -> Result<(Vec<f64>, SolveMethod)> {
    let mut form = 0.0;
    by_size(model, x, y, &mut form)
}

/// Least-squares consequents (input units), formed and solved by size: the dual form for a
/// large grid with fewer rows than consequents (`dual.rs`), else the normal equations
/// (Cholesky, QR if that fails). Adds the seconds spent forming the system to `form_s`.
pub(crate) fn by_size(
    model: &Model,
    x: &[f64],
    y: &[f64],
    form_s: &mut f64,
) -> Result<(Vec<f64>, SolveMethod)> {
    let t = std::time::Instant::now();
    if dual::uses_dual(model, y.len()) {
        let de = dual::gram(model, x);
        *form_s += t.elapsed().as_secs_f64();
        let scaling = de.scaling.clone();
        if let Some(theta) = dual::solve(model, x, y, de) {
            return finish(model, &scaling, theta, SolveMethod::Dual);
        }
    }
    let t = std::time::Instant::now();
    let ne = normal_equations(model, x, y);
    *form_s += t.elapsed().as_secs_f64();
    solve(model, x, y, &ne)
}

/// Solve formed normal equations: Cholesky with a tiny ridge, column-pivoted QR of A if
/// that fails; the result is in input units and finite.
pub(crate) fn solve(
    model: &Model,
    x: &[f64],
    y: &[f64],
    ne: &NormalEq,
) -> Result<(Vec<f64>, SolveMethod)> {
    let (theta, how) = match solve_cholesky(ne) {
        Some(t) => (t, SolveMethod::Cholesky),
        None => (solve_qr(model, x, y, &ne.scaling)?, SolveMethod::QrFallback),
    };
    finish(model, &ne.scaling, theta, how)
}

/// Consequents solved in `scaling`'s coordinates mapped to input units and the model's
/// layout, checked finite.
fn finish(
    model: &Model,
    scaling: &Scaling,
    mut theta: Vec<f64>,
    how: SolveMethod,
) -> Result<(Vec<f64>, SolveMethod)> {
    scaling.unscale(&mut theta);
    let theta = widen(model, theta);
    if theta.iter().any(|v| !v.is_finite()) {
        return Err(AnfisError::Numerical(
            "least-squares consequents are not finite".into(),
        ));
    }
    Ok((theta, how))
}

/// Consequents of the model's layout (n + 1 per rule) from the solved ones (d + 1 per
/// rule): a constant-output model's slopes are 0.
fn widen(model: &Model, theta: Vec<f64>) -> Vec<f64> {
    let (n, d) = (model.n_inputs(), model.regressors());
    if d == n {
        return theta;
    }
    let mut full = Vec::with_capacity(model.n_rules() * (n + 1));
    for c in theta.chunks_exact(d + 1) {
        full.extend(std::iter::repeat_n(0.0, n - d));
        full.extend_from_slice(c);
    }
    full
}

/// Column-pivoted QR of [A; sqrt(lambda) I] against [y; 0]: the same ridge problem as
/// the Cholesky path, without squaring the condition number.
fn solve_qr(model: &Model, x: &[f64], y: &[f64], scaling: &Scaling) -> Result<Vec<f64>> {
    let a = design_matrix(model, x, scaling);
    let (rows, p) = (a.nrows(), a.ncols());
    let trace: f64 = (0..p)
        .map(|j| (0..rows).map(|i| a[(i, j)] * a[(i, j)]).sum::<f64>())
        .sum();
    let root = (RIDGE * (trace / p as f64).max(f64::MIN_POSITIVE)).sqrt();
    let aug = Mat::<f64>::from_fn(rows + p, p, |i, j| {
        if i < rows {
            a[(i, j)]
        } else if i - rows == j {
            root
        } else {
            0.0
        }
    });
    let rhs = Mat::<f64>::from_fn(rows + p, 1, |i, _| if i < rows { y[i] } else { 0.0 });
    let sol = aug.col_piv_qr().solve_lstsq(&rhs);
    clear_upper_simd_state();
    let theta: Vec<f64> = (0..p).map(|i| sol[(i, 0)]).collect();
    if theta.iter().all(|v| v.is_finite()) {
        Ok(theta)
    } else {
        Err(AnfisError::Numerical(
            "least squares failed (Cholesky and QR): the system is singular".into(),
        ))
    }
}
