//! Training loop: MATLAB's order and bookkeeping (error goal, cancel, the model given to
//! the callback), backprop, determinism across thread counts, and parameter checks. The
//! best-model checks, which recompute the error with the engine's internals, are unit
//! tests (`src/anfis/tests/train.rs`).

use anfis_osl::anfis::{
    AnfisError, Control, Method, MfKind, StopReason, TrainData, TrainParams, channel_callback,
};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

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
fn error_goal_and_cancel_stop_between_epochs() {
    let d = data(200, 0.0);
    let p = params(50).check().unwrap();
    let first = p.fit(&d, None, |_, _| Control::Continue).unwrap().history[3].rmse_train;
    let goal = TrainParams {
        error_goal: first,
        ..params(50)
    }
    .check()
    .unwrap();
    let out = goal.fit(&d, None, |_, _| Control::Continue).unwrap();
    assert_eq!(out.stop, StopReason::ErrorGoal);
    assert!(out.history.len() <= 4);
    let mut n = 0;
    let out = p
        .fit(&d, None, |_, _| {
            n += 1;
            if n == 3 {
                Control::Cancel
            } else {
                Control::Continue
            }
        })
        .unwrap();
    assert_eq!((out.stop, out.history.len()), (StopReason::Cancelled, 3));
    // Through a channel and a cancel flag, as a dashboard would.
    let (tx, rx) = std::sync::mpsc::channel();
    let cancel = Arc::new(AtomicBool::new(true));
    let out = p.fit(&d, None, channel_callback(tx, cancel)).unwrap();
    assert_eq!(out.history.len(), 1);
    assert_eq!(rx.try_iter().count(), 1);
}

#[test]
fn backprop_learns_and_stays_finite() {
    let d = data(200, 0.0);
    let p = TrainParams {
        method: Method::Backprop,
        mf_kind: MfKind::GBell,
        initial_step: 0.1,
        ..params(40)
    };
    let out = p
        .check()
        .unwrap()
        .fit(&d, None, |_, _| Control::Continue)
        .unwrap();
    let h = &out.history;
    assert!(h.iter().all(|r| r.rmse_train.is_finite()));
    assert!(h[39].rmse_train < h[0].rmse_train);
    assert_eq!(out.model.training.unwrap().method, "backprop");
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    // Enough rows for several chunks.
    let d = data(3000, 0.0);
    let p = params(6).check().unwrap();
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| p.fit(&d, None, |_, _| Control::Continue).unwrap())
    };
    let (a, b) = (run(1), run(2));
    assert_eq!(a.model, b.model);
    let bits = |o: &anfis_osl::anfis::TrainOutcome| {
        o.history
            .iter()
            .map(|r| r.rmse_train.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn bad_parameters_name_the_field() {
    for (p, field) in [
        (
            TrainParams {
                epochs: 0,
                ..params(1)
            },
            "epochs",
        ),
        (
            TrainParams {
                initial_step: f64::NAN,
                ..params(1)
            },
            "initial_step",
        ),
        (
            TrainParams {
                step_decrease: 1.5,
                ..params(1)
            },
            "step_decrease",
        ),
        (
            TrainParams {
                step_increase: 0.5,
                ..params(1)
            },
            "step_increase",
        ),
        (
            TrainParams {
                error_goal: -1.0,
                ..params(1)
            },
            "error_goal",
        ),
        (
            TrainParams {
                mfs: vec![0],
                ..params(1)
            },
            "mfs",
        ),
    ] {
        let e = p.check().unwrap_err();
        assert!(
            matches!(&e, AnfisError::InvalidParam { field: f, .. } if f == field),
            "{e}"
        );
    }
    let e = TrainParams {
        mfs: vec![2, 2],
        ..params(1)
    }
    .check()
    .unwrap()
    .fit(&data(10, 0.0), None, |_, _| Control::Continue)
    .unwrap_err();
    assert!(e.to_string().contains("mfs"), "{e}");
    // Inconsistent or non-finite data built by hand is refused, not a panic.
    let mut bad = data(10, 0.0);
    bad.x.pop();
    let p1 = params(1).check().unwrap();
    assert!(p1.fit(&bad, None, |_, _| Control::Continue).is_err());
    let mut bad = data(10, 0.0);
    bad.y[3] = f64::INFINITY;
    let e = p1.fit(&bad, None, |_, _| Control::Continue).unwrap_err();
    assert!(e.to_string().contains("row 4"), "{e}");
}

#[test]
fn the_callback_gets_the_model_each_report_measures() {
    let (d, c) = (data(200, 0.0), data(80, 0.5));
    let rmse = |m: &anfis_osl::anfis::Model, t: &TrainData| {
        let p = m.eval_batch(&t.x).unwrap();
        let sse: f64 = p.iter().zip(&t.y).map(|(p, y)| (y - p).powi(2)).sum();
        (sse / t.rows() as f64).sqrt()
    };
    let mut models = Vec::new();
    let out = params(12)
        .check()
        .unwrap()
        .fit(&d, Some(&c), |r, m| {
            approx::assert_relative_eq!(rmse(m, &d), r.rmse_train, max_relative = 1e-12);
            approx::assert_relative_eq!(rmse(m, &c), r.rmse_check.unwrap(), max_relative = 1e-12);
            assert!(m.training.is_none());
            models.push(m.clone());
            Control::Continue
        })
        .unwrap();
    assert_eq!(models.len(), 12);
    // The best models returned are the callback's models of their epochs.
    for best in [out.model, out.best_check.unwrap()] {
        let epoch = best.training.as_ref().unwrap().best_epoch;
        let mut bare = best.clone();
        bare.training = None;
        assert_eq!(models[epoch - 1], bare);
    }
    // A dashboard gets both through the channel.
    let (tx, rx) = std::sync::mpsc::channel();
    let cancel = Arc::new(AtomicBool::new(false));
    let p = params(3).check().unwrap();
    p.fit(&d, None, channel_callback(tx, cancel)).unwrap();
    let got: Vec<_> = rx.try_iter().collect();
    assert_eq!(got.len(), 3);
    assert!((rmse(&got[2].1, &d) - got[2].0.rmse_train).abs() < 1e-12);
}

#[test]
fn one_mf_count_on_many_inputs_is_refused_before_allocating() {
    // 2 MFs on 40 inputs would be 2^40 rules.
    let x: Vec<f64> = (0..40 * 10).map(|k| ((k * 37) % 11) as f64).collect();
    let d = TrainData::new(x, vec![0.5; 10], 40).unwrap();
    let e = params(1)
        .check()
        .unwrap()
        .fit(&d, None, |_, _| Control::Continue)
        .unwrap_err();
    assert!(
        matches!(&e, AnfisError::InvalidParam { field, .. } if field == "mfs"),
        "{e}"
    );
    // Per-input counts whose product overflows are refused by `check`.
    let e = TrainParams {
        mfs: vec![usize::MAX, 2],
        ..params(1)
    }
    .check()
    .unwrap_err();
    assert!(e.to_string().contains("mfs"), "{e}");
}

#[test]
fn every_mf_type_learns_and_keeps_its_constraints() {
    let train = data(300, 0.0);
    for kind in MfKind::ALL {
        // Large steps (0.3 in input units) push breakpoints into each other: each step must
        // leave them ordered and the widths positive.
        let p = TrainParams {
            mfs: vec![3],
            mf_kind: kind,
            epochs: 25,
            initial_step: 0.3,
            ..Default::default()
        };
        let mut curve = Vec::new();
        let mut changed = false;
        let mut initial: Option<Vec<f64>> = None;
        let out = p
            .check()
            .unwrap()
            .fit(&train, None, |r, m| {
                curve.push(r.rmse_train);
                for v in &m.inputs {
                    for mf in &v.mfs {
                        assert!(
                            mf.check().is_none(),
                            "{} epoch {}: {:?} {:?}",
                            kind.matlab_name(),
                            r.epoch,
                            mf,
                            mf.check()
                        );
                    }
                }
                // Epoch 1's model holds the initial premises (its RMSE precedes the step).
                let p0 = initial.get_or_insert_with(|| m.premise_params());
                changed |= *p0 != m.premise_params();
                Control::Continue
            })
            .unwrap();
        assert_eq!(curve.len(), 25, "{}", kind.matlab_name());
        let best = curve.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(
            best < curve[0],
            "{}: the gradient steps never lowered the RMSE: {curve:?}",
            kind.matlab_name()
        );
        assert!(changed, "{}: premises never moved", kind.matlab_name());
        assert!(out.model.validate().is_ok());
    }
}

#[test]
fn a_trained_trimf_model_keeps_its_breakpoints_ordered() {
    let p = TrainParams {
        mfs: vec![4],
        mf_kind: MfKind::Tri,
        epochs: 40,
        initial_step: 0.5,
        ..Default::default()
    };
    let mut moved = 0usize;
    let out = p
        .check()
        .unwrap()
        .fit(&data(200, 0.5), None, |_, m| {
            for v in &m.inputs {
                for mf in &v.mfs {
                    let q = mf.params();
                    assert!(q[0] <= q[1] && q[1] <= q[2], "unordered trimf {q:?}");
                }
            }
            moved += 1;
            Control::Continue
        })
        .unwrap();
    assert_eq!(moved, 40);
    let initial = anfis_osl::anfis::Model::grid(
        &["a".into(), "b".into(), "c".into()],
        &[[-2.0, 2.0], [0.0, 2.0], [0.0, 1.0]],
        &[4, 4, 4],
        MfKind::Tri,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    // The best model is not the initial one: the breakpoints did move.
    assert_ne!(out.model.premise_params(), initial.premise_params());
}

#[test]
fn constant_outputs_train_without_slopes_by_either_method() {
    use anfis_osl::anfis::OutputKind;
    let train = data(300, 0.0);
    for method in [Method::Hybrid, Method::Backprop] {
        let p = TrainParams {
            mfs: vec![3],
            output: OutputKind::Constant,
            method,
            epochs: 15,
            initial_step: 0.05,
            ..Default::default()
        };
        let mut curve = Vec::new();
        let out = p
            .clone()
            .check()
            .unwrap()
            .fit(&train, None, |r, m| {
                curve.push(r.rmse_train);
                assert!(m.consequents().chunks_exact(4).all(|c| c[..3] == [0.0; 3]));
                Control::Continue
            })
            .unwrap();
        assert_eq!(out.model.output, OutputKind::Constant);
        let best = curve.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(best < curve[0], "{method:?}: {curve:?}");
        // Zero-order fits no better than first-order on the same grid (hybrid's epoch 1).
        if method == Method::Hybrid {
            let lin = TrainParams {
                output: OutputKind::Linear,
                epochs: 1,
                ..p.clone()
            };
            let first = lin
                .check()
                .unwrap()
                .fit(&train, None, |_, _| Control::Continue)
                .unwrap();
            let lin_rmse = first.model.training.unwrap().rmse_train[0];
            assert!(lin_rmse <= curve[0], "{lin_rmse} vs {}", curve[0]);
        }
    }
}
