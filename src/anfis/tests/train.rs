//! Training loop, checked against the engine's own error pass: the model returned is the
//! best-training one and the best-checking model is kept separately.

use crate::anfis::{Control, StopReason, TrainData, TrainParams, grad};

fn data(rows: usize, phase: f64) -> TrainData {
    let x: Vec<f64> = (0..rows)
        .flat_map(|i| {
            let t = i as f64 + phase;
            [
                (t * 0.618).fract() * 4.0 - 2.0,
                (t * 0.414).fract() * 2.0,
                (t * 0.273).fract(),
            ]
        })
        .collect();
    let y: Vec<f64> = x
        .chunks_exact(3)
        .map(|r| (r[0] * r[1]).sin() + 0.3 * r[2] * r[0])
        .collect();
    TrainData::new(x, y, 3).unwrap()
}

fn params(epochs: usize) -> TrainParams {
    TrainParams {
        mfs: vec![2],
        epochs,
        initial_step: 0.05,
        ..Default::default()
    }
}

#[test]
fn returns_the_best_training_model_and_reports_every_epoch() {
    let d = data(300, 0.0);
    let mut seen = Vec::new();
    let out = params(30)
        .check()
        .unwrap()
        .fit(&d, None, |r, _| {
            seen.push((r.epoch, r.rmse_train, r.step));
            Control::Continue
        })
        .unwrap();
    assert_eq!(seen.len(), 30);
    assert_eq!(out.stop, StopReason::Epochs);
    let meta = out.model.training.clone().unwrap();
    let (bi, best) = meta
        .rmse_train
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |a, (i, &v)| if v < a.1 { (i, v) } else { a },
        );
    assert_eq!(meta.best_epoch, bi + 1);
    let sse = grad::sse(&out.model, &d.x, &d.y);
    approx::assert_relative_eq!((sse / 300.0).sqrt(), best, max_relative = 1e-12);
    assert!(meta.rmse_train[29] < meta.rmse_train[0]);
    assert_eq!(meta.epochs_run, 30);
    assert_eq!(seen[0].2, 0.05);
}

#[test]
fn keeps_the_best_checking_model_separately() {
    let (d, c) = (data(200, 0.0), data(80, 0.5));
    let out = params(25)
        .check()
        .unwrap()
        .fit(&d, Some(&c), |_, _| Control::Continue)
        .unwrap();
    let chk = out.best_check.unwrap();
    let meta = chk.training.clone().unwrap();
    let best = meta
        .rmse_check
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let rmse = (grad::sse(&chk, &c.x, &c.y) / 80.0).sqrt();
    approx::assert_relative_eq!(rmse, best, max_relative = 1e-12);
    assert_eq!(meta.rmse_check[meta.best_epoch - 1], best);
}
