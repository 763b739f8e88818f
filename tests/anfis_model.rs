//! Model structure and forward pass against hand-computed values.

use anfis_osl::anfis::{AnfisError, Mf, MfKind, Model};
use approx::assert_abs_diff_eq;

fn names(n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("x{i}")).collect()
}

#[test]
fn grid_init_follows_genfis() {
    let m = Model::grid(
        &names(2),
        &[[0.0, 10.0], [-1.0, 1.0]],
        &[3, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    let s0 = 5.0 / (2.0 * (2.0 * 2f64.ln()).sqrt());
    assert_eq!(m.inputs[0].mfs[0], Mf::Gauss { sigma: s0, c: 0.0 });
    assert_eq!(m.inputs[0].mfs[1], Mf::Gauss { sigma: s0, c: 5.0 });
    assert_eq!(m.inputs[0].mfs[2], Mf::Gauss { sigma: s0, c: 10.0 });
    // Neighbours cross at 0.5.
    assert_abs_diff_eq!(m.inputs[0].mfs[0].eval(2.5), 0.5, epsilon = 1e-12);
    assert_eq!(m.n_rules(), 6);
    assert_eq!(m.consequents().len(), 6 * 3);
    // Rule order: last input fastest.
    let rules: Vec<Vec<usize>> = (0..6).map(|r| m.rule(r)).collect();
    assert_eq!(rules, [[0, 0], [0, 1], [1, 0], [1, 1], [2, 0], [2, 1]]);
    let b = Model::grid(
        &names(1),
        &[[0.0, 6.0]],
        &[4],
        MfKind::GBell,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    assert_eq!(
        b.inputs[0].mfs[1],
        Mf::GBell {
            a: 1.0,
            b: 2.0,
            c: 2.0
        }
    );
    assert_abs_diff_eq!(b.inputs[0].mfs[0].eval(1.0), 0.5, epsilon = 1e-12);
}

#[test]
fn single_mf_and_degenerate_column() {
    let m = Model::grid(
        &names(2),
        &[[0.0, 4.0], [1.0, 3.0]],
        &[1, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    assert_eq!(m.inputs[0].mfs[0].params()[1], 2.0);
    assert_abs_diff_eq!(m.inputs[0].mfs[0].eval(0.0), 0.5, epsilon = 1e-12);
    let e = Model::grid(
        &names(3),
        &[[0.0, 1.0], [2.0, 2.0], [0.0, 1.0]],
        &[2, 2, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap_err();
    assert!(
        matches!(e, AnfisError::DegenerateInput { column: 2, .. }),
        "{e}"
    );
    assert!(e.to_string().contains("column 2"), "{e}");
}

#[test]
fn forward_pass_matches_hand_computation() {
    // Two inputs, two gaussmf each, written out by hand.
    let mut m = Model::grid(
        &names(2),
        &[[0.0, 2.0], [0.0, 4.0]],
        &[2, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    m.inputs[0].mfs = vec![
        Mf::Gauss { sigma: 1.0, c: 0.0 },
        Mf::Gauss { sigma: 0.5, c: 2.0 },
    ];
    m.inputs[1].mfs = vec![
        Mf::Gauss { sigma: 2.0, c: 0.0 },
        Mf::Gauss { sigma: 1.5, c: 4.0 },
    ];
    // f_r = a1 x1 + a2 x2 + c, rule order (1,1) (1,2) (2,1) (2,2).
    let cons = vec![1.0, 2.0, 3.0, -1.0, 0.5, 0.0, 0.0, 0.0, 4.0, 2.0, -2.0, 1.0];
    m.set_consequents(cons).unwrap();
    let (x1, x2) = (0.7f64, 1.9f64);
    let g = |x: f64, s: f64, c: f64| (-(x - c).powi(2) / (2.0 * s * s)).exp();
    let a = [g(x1, 1.0, 0.0), g(x1, 0.5, 2.0)];
    let b = [g(x2, 2.0, 0.0), g(x2, 1.5, 4.0)];
    let w = [a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]];
    let f = [
        x1 + 2.0 * x2 + 3.0,
        -x1 + 0.5 * x2,
        4.0,
        2.0 * x1 - 2.0 * x2 + 1.0,
    ];
    let s: f64 = w.iter().sum();
    let want: f64 = w.iter().zip(&f).map(|(w, f)| w * f).sum::<f64>() / s;
    assert_abs_diff_eq!(m.eval(&[x1, x2]).unwrap(), want, epsilon = 1e-14);
    let wbar = m.firing_strengths(&[x1, x2]).unwrap();
    for (got, w) in wbar.iter().zip(&w) {
        assert_abs_diff_eq!(*got, w / s, epsilon = 1e-15);
    }
    let batch = m.eval_batch(&[x1, x2, 0.0, 0.0, 2.0, 4.0]).unwrap();
    assert_abs_diff_eq!(batch[0], want, epsilon = 1e-14);
    assert_abs_diff_eq!(batch[1], m.eval(&[0.0, 0.0]).unwrap(), epsilon = 0.0);
    assert!(m.eval(&[1.0]).is_err());
    let mut ev = anfis_osl::anfis::Evaluator::new(&m);
    assert_eq!(ev.eval(&[x1, x2]).unwrap(), m.eval(&[x1, x2]).unwrap());
    assert!(ev.eval(&[x1, x2, 0.0]).is_err());
}

#[test]
fn no_firing_gives_range_midpoint() {
    let mut m = Model::grid(
        &names(1),
        &[[0.0, 1.0]],
        &[2],
        MfKind::Gauss,
        "y",
        [2.0, 4.0],
    )
    .unwrap();
    m.inputs[0].mfs = vec![
        Mf::Gauss {
            sigma: 0.01,
            c: 0.0,
        },
        Mf::Gauss {
            sigma: 0.01,
            c: 1.0,
        },
    ];
    let y = m.eval(&[1000.0]).unwrap();
    assert_eq!(y, 3.0);
}

#[test]
fn a_model_broken_in_memory_is_an_error_not_a_panic() {
    let mut m = Model::grid(
        &names(2),
        &[[0.0, 1.0], [0.0, 1.0]],
        &[2, 2],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    )
    .unwrap();
    m.inputs[1].mfs.clear();
    let e = m.eval(&[0.5, 0.5]).unwrap_err().to_string();
    assert!(e.contains("inputs[1].mfs"), "{e}");
    assert!(m.eval_batch(&[0.5, 0.5]).is_err());
    assert!(m.firing_strengths(&[0.5, 0.5]).is_err());
    assert!(
        anfis_osl::anfis::Evaluator::new(&m)
            .eval(&[0.5, 0.5])
            .is_err()
    );
    assert!(m.validate().is_err());
    // Too many rules to count (2^64) is refused too.
    let wide = Model::grid(
        &names(64),
        &vec![[0.0, 1.0]; 64],
        &[2; 64],
        MfKind::Gauss,
        "y",
        [0.0, 1.0],
    );
    assert!(matches!(wide, Err(AnfisError::InvalidModel { .. })));
}
