//! Premise and consequent gradients of E = sum of squared errors against central
//! finite differences, on random models (proptest).

use crate::anfis::{MfKind, Model, grad};
use proptest::prelude::*;

/// A random model: n inputs in [1, 3], 1-3 MFs each, perturbed premises and random
/// consequents, plus random rows inside the ranges.
fn random_case(kind: MfKind) -> impl Strategy<Value = (Model, Vec<f64>, Vec<f64>)> {
    (1usize..=3)
        .prop_flat_map(move |n| {
            (
                proptest::collection::vec(1usize..=3, n),
                proptest::collection::vec(-0.2f64..0.2, 64),
                proptest::collection::vec(-1.0f64..1.0, 27 * 4),
                proptest::collection::vec(0.0f64..1.0, 12 * n),
                proptest::collection::vec(-1.0f64..1.0, 12),
            )
        })
        .prop_map(move |(mfs, jitter, cons, x01, y)| {
            let n = mfs.len();
            let names: Vec<String> = (1..=n).map(|i| format!("x{i}")).collect();
            let ranges: Vec<[f64; 2]> = (0..n).map(|i| [-1.0 - i as f64, 2.0 + i as f64]).collect();
            let mut m = Model::grid(&names, &ranges, &mfs, kind, "y", [-1.0, 1.0]).unwrap();
            // Relative jitter, applied as a learning step would (which keeps each family's
            // constraints: breakpoints stay ordered).
            let mut jit = jitter.iter().cycle();
            for mf in m.inputs.iter_mut().flat_map(|v| v.mfs.iter_mut()) {
                let delta: Vec<f64> = mf
                    .params()
                    .iter()
                    .map(|p| -p * jit.next().unwrap_or(&0.0))
                    .collect();
                mf.step(&delta);
            }
            let nc = m.consequents().len();
            m.set_consequents(cons[..nc].to_vec()).unwrap();
            let x: Vec<f64> = x01
                .chunks_exact(n)
                .flat_map(|row| {
                    row.iter()
                        .zip(&ranges)
                        .map(|(u, r)| r[0] + u * (r[1] - r[0]))
                })
                .collect();
            (m, x, y)
        })
}

fn check_premise_gradient(m: &Model, x: &[f64], y: &[f64]) -> Result<(), TestCaseError> {
    let g = grad::pass(m, x, y, true);
    // Without consequent gradients a grid takes the lane path (`grad/grid.rs`): the same bits
    // as the row-by-row code the consequent gradients take.
    let fast = grad::pass(m, x, y, false);
    prop_assert_eq!(fast.sse.to_bits(), g.sse.to_bits());
    let bits = |v: &[f64]| v.iter().map(|p| p.to_bits()).collect::<Vec<_>>();
    prop_assert_eq!(bits(&fast.premise), bits(&g.premise));
    let p0 = m.premise_params();
    for k in 0..p0.len() {
        let h = 1e-6 * p0[k].abs().max(1.0);
        let e = |d: f64| {
            let mut mm = m.clone();
            let mut p = p0.clone();
            p[k] += d;
            mm.set_premise_params(&p).unwrap();
            grad::sse(&mm, x, y)
        };
        let fd = (e(h) - e(-h)) / (2.0 * h);
        let tol = 1e-5 * (1.0 + fd.abs());
        prop_assert!(
            (g.premise[k] - fd).abs() < tol,
            "param {k}: {} vs fd {fd}",
            g.premise[k]
        );
    }
    let c0 = m.consequents().to_vec();
    for k in 0..c0.len() {
        let e = |d: f64| {
            let mut mm = m.clone();
            let mut c = c0.clone();
            c[k] += d;
            mm.set_consequents(c).unwrap();
            grad::sse(&mm, x, y)
        };
        let fd = (e(1e-6) - e(-1e-6)) / 2e-6;
        prop_assert!((g.consequent[k] - fd).abs() < 1e-5 * (1.0 + fd.abs()));
    }
    // The error itself is the sum of squared errors of the outputs.
    let pred = m.eval_batch(x).unwrap();
    let sse: f64 = pred.iter().zip(y).map(|(p, y)| (y - p).powi(2)).sum();
    prop_assert!((g.sse - sse).abs() <= 1e-12 * (1.0 + sse));
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 96,
        // The same cases every run (determinism): a failure is the code's, not the draw's.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]

    #[test]
    fn gauss_gradient_matches_finite_differences((m, x, y) in random_case(MfKind::Gauss)) {
        check_premise_gradient(&m, &x, &y)?;
    }

    #[test]
    fn gbell_gradient_matches_finite_differences((m, x, y) in random_case(MfKind::GBell)) {
        check_premise_gradient(&m, &x, &y)?;
    }

    #[test]
    fn every_other_family_gradient_matches_finite_differences(
        (k, (m, x, y)) in (2usize..MfKind::ALL.len()).prop_flat_map(|k| (Just(k), random_case(MfKind::ALL[k])))
    ) {
        prop_assert_eq!(m.inputs[0].mfs[0].kind(), MfKind::ALL[k]);
        check_premise_gradient(&m, &x, &y)?;
    }
}

#[test]
fn underflowed_grades_give_finite_gradients() {
    use crate::anfis::Mf;
    // Input 1's first MF is exactly 0 at x1 = 9 (exp(-4050) underflows): the division
    // shortcut would give 0/0 there.
    let names = vec!["a".to_string(), "b".to_string()];
    let mut m = Model::grid(
        &names,
        &[[0.0, 10.0], [0.0, 1.0]],
        &[2, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    m.inputs[0].mfs[0] = Mf::Gauss { sigma: 0.1, c: 0.0 };
    m.set_consequents((0..12).map(|k| k as f64 * 0.1 - 0.5).collect())
        .unwrap();
    assert_eq!(m.inputs[0].mfs[0].eval(9.0), 0.0);
    let x = vec![9.0, 0.3, 0.05, 0.7, 5.0, 0.5];
    let y = vec![0.2, -0.1, 0.4];
    let g = grad::pass(&m, &x, &y, true);
    assert!(g.premise.iter().chain(&g.consequent).all(|v| v.is_finite()));
    check_premise_gradient(&m, &x, &y).unwrap();
}
