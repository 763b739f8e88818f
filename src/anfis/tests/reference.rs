//! The training loop against a naive reference written independently from method.md §5:
//! explicit design matrix and QR least squares, finite-difference premise gradient,
//! normalised step, step-size rules re-implemented here. The RMSE curves, steps and the
//! returned model must agree.

use crate::anfis::scaling::Scaling;
use crate::anfis::solve::design_matrix;
use crate::anfis::{Control, Model, TrainData, TrainParams};
use faer::Mat;
use faer::prelude::*;

fn sse(m: &Model, d: &TrainData) -> f64 {
    let p = m.eval_batch(&d.x).unwrap();
    p.iter().zip(&d.y).map(|(p, y)| (y - p).powi(2)).sum()
}

fn reference(mut m: Model, d: &TrainData, epochs: usize, k0: f64) -> (Vec<f64>, Vec<f64>, Model) {
    let n = d.n_inputs();
    let (mut k, mut last_dec, mut last_inc) = (k0, 0usize, 0usize);
    let (mut errs, mut steps, mut best) = (Vec::new(), Vec::new(), (f64::INFINITY, m.clone()));
    for _ in 0..epochs {
        // 1-2: firing strengths and exact least squares (QR of the explicit A).
        let a = design_matrix(&m, &d.x, &Scaling::identity(n));
        let y = Mat::<f64>::from_fn(d.rows(), 1, |i, _| d.y[i]);
        let sol = a.col_piv_qr().solve_lstsq(&y);
        m.set_consequents((0..a.ncols()).map(|i| sol[(i, 0)]).collect())
            .unwrap();
        // 3-4: RMSE before the gradient step; remember the best.
        let e = (sse(&m, d) / d.rows() as f64).sqrt();
        errs.push(e);
        steps.push(k);
        if e < best.0 {
            best = (e, m.clone());
        }
        // 5: central-difference gradient of the SSE, normalised step.
        let p0 = m.premise_params();
        let g: Vec<f64> = (0..p0.len())
            .map(|j| {
                let h = 1e-6 * p0[j].abs().max(1.0);
                let at = |delta: f64| {
                    let mut mm = m.clone();
                    let mut p = p0.clone();
                    p[j] += delta;
                    mm.set_premise_params(&p).unwrap();
                    sse(&mm, d)
                };
                (at(h) - at(-h)) / (2.0 * h)
            })
            .collect();
        let norm = g.iter().map(|v| v * v).sum::<f64>().sqrt();
        let p: Vec<f64> = p0.iter().zip(&g).map(|(p, g)| p - k * g / norm).collect();
        m.set_premise_params(&p).unwrap();
        // 6: step-size rules.
        let i = errs.len() - 1;
        if i >= 4 {
            let e = |b: usize| errs[i - b];
            if i - last_dec >= 4 && e(0) < e(1) && e(1) > e(2) && e(2) < e(3) && e(3) > e(4) {
                k *= 0.9;
                last_dec = i;
            } else if i - last_inc >= 4 && e(0) < e(1) && e(1) < e(2) && e(2) < e(3) && e(3) < e(4)
            {
                k *= 1.1;
                last_inc = i;
            }
        }
    }
    (errs, steps, best.1)
}

#[test]
fn training_matches_the_naive_reference() {
    let x: Vec<f64> = (0..150)
        .flat_map(|i| {
            let t = i as f64;
            [(t * 0.618).fract() * 6.0 - 3.0, (t * 0.414).fract() * 2.0]
        })
        .collect();
    let y: Vec<f64> = x
        .chunks_exact(2)
        .map(|r| (r[0]).sin() * r[1] + 0.2 * r[0])
        .collect();
    let d = TrainData::new(x, y, 2).unwrap();
    let params = TrainParams {
        mfs: vec![3, 2],
        epochs: 30,
        initial_step: 0.2,
        ..Default::default()
    }
    .check()
    .unwrap();
    let init = params.initial_model(&d).unwrap();
    let out = params.fit(&d, None, |_, _| Control::Continue).unwrap();
    let (errs, steps, best) = reference(init, &d, 30, 0.2);
    for (r, (e, k)) in out.history.iter().zip(errs.iter().zip(&steps)) {
        assert!(
            // The reference solves without the 1e-10 ridge and differentiates
            // numerically; near RMSE 0.002 that shows in the fifth digit.
            (r.rmse_train - e).abs() < 1e-4 * e,
            "epoch {}: {} vs {e}",
            r.epoch,
            r.rmse_train
        );
        approx::assert_relative_eq!(r.step, *k, max_relative = 1e-12);
    }
    // Both rules were exercised: an increase, then decreases while the error oscillates.
    assert!(
        steps.iter().any(|k| *k > 0.2) && steps.iter().any(|k| *k < 0.2),
        "{steps:?}"
    );
    assert_eq!(out.history.len(), 30);
    for (a, b) in out.model.premise_params().iter().zip(best.premise_params()) {
        assert!((a - b).abs() < 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
    }
}
