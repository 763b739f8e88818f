//! Jang's two-input sinc benchmark (method.md §5): 11 x 11 grid over [-10, 10]^2,
//! 4 gaussmf per input, 250 hybrid epochs, initial step 0.1.

use anfis_osl::anfis::{Control, MfKind, TrainData, TrainParams};

fn sinc(v: f64) -> f64 {
    if v == 0.0 { 1.0 } else { v.sin() / v }
}

fn sinc_data() -> TrainData {
    let mut x = Vec::new();
    let mut y = Vec::new();
    for i in 0..11 {
        for j in 0..11 {
            let a = -10.0 + 2.0 * i as f64;
            let b = -10.0 + 2.0 * j as f64;
            x.extend([a, b]);
            y.push(sinc(a) * sinc(b));
        }
    }
    TrainData::new(x, y, 2).unwrap()
}

#[test]
fn sinc_reaches_jang_rmse() {
    let data = sinc_data();
    let params = TrainParams {
        mfs: vec![4],
        mf_kind: MfKind::Gauss,
        epochs: 250,
        initial_step: 0.1,
        ..TrainParams::default()
    }
    .check()
    .unwrap();
    let out = params.fit(&data, None, |_, _| Control::Continue).unwrap();
    let best = out
        .history
        .iter()
        .map(|r| r.rmse_train)
        .fold(f64::INFINITY, f64::min);
    let meta = out.model.training.as_ref().unwrap();
    eprintln!(
        "sinc: first {:.6} best {:.6} (epoch {}), final step {:.4}",
        out.history[0].rmse_train, best, meta.best_epoch, out.final_step
    );
    assert_eq!(out.history.len(), 250);
    assert!(best <= 0.035, "best training RMSE {best}");
    // The returned model is the best-training one: re-evaluating it gives that RMSE.
    let pred = out.model.eval_batch(&data.x).unwrap();
    let sse: f64 = pred.iter().zip(&data.y).map(|(p, y)| (p - y).powi(2)).sum();
    approx::assert_relative_eq!((sse / 121.0).sqrt(), best, max_relative = 1e-9);
}
