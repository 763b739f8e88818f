//! Every family's derivatives against central finite differences, at points inside each
//! branch (away from the breakpoints, where the derivative jumps), and the constraints.

use super::{MAX_PARAMS, Mf, MfKind};

fn fd_check(mf: Mf, x: f64) {
    let mut d = [0.0; MAX_PARAMS];
    let mu = mf.eval_grad(x, &mut d);
    assert_eq!(mu.to_bits(), mf.eval(x).to_bits(), "{mf:?} at {x}");
    let p = mf.params();
    for k in 0..p.len() {
        let h = 1e-6 * p[k].abs().max(1.0);
        let (mut hi, mut lo) = (p.clone(), p.clone());
        hi[k] += h;
        lo[k] -= h;
        let at = |q: &[f64]| Mf::from_params(mf.kind(), q).map(|m| m.eval(x));
        let fd = match (at(&hi), at(&lo)) {
            (Some(a), Some(b)) => (a - b) / (2.0 * h),
            _ => panic!("parameter count of {mf:?}"),
        };
        assert!(
            (d[k] - fd).abs() <= 1e-7 * (1.0 + fd.abs()),
            "{mf:?} at x = {x}: d/dp{k} analytic {} vs finite difference {fd}",
            d[k]
        );
    }
    assert!(d[p.len()..].iter().all(|v| *v == 0.0));
}

/// Each family with a parameter set and points in every branch.
fn cases() -> Vec<(Mf, Vec<f64>)> {
    vec![
        (
            Mf::Gauss { sigma: 2.0, c: 1.0 },
            vec![-3.0, 0.0, 1.0, 2.5, 7.0],
        ),
        (
            Mf::GBell {
                a: 2.0,
                b: 3.0,
                c: 1.0,
            },
            vec![-3.0, 0.0, 1.5, 2.5, 7.0],
        ),
        (
            Mf::Tri {
                a: -1.0,
                b: 0.5,
                c: 3.0,
            },
            vec![-2.0, -0.7, 0.1, 0.9, 2.2, 4.0],
        ),
        (
            Mf::Trap {
                a: -1.0,
                b: 0.0,
                c: 1.5,
                d: 3.0,
            },
            vec![-2.0, -0.6, 0.7, 2.1, 2.9, 3.5],
        ),
        (
            Mf::Gauss2 {
                sigma1: 0.7,
                c1: -0.5,
                sigma2: 1.3,
                c2: 1.0,
            },
            vec![-2.0, -0.9, 0.2, 1.4, 3.0],
        ),
        (
            Mf::Pi {
                a: -1.0,
                b: 0.5,
                c: 1.0,
                d: 3.0,
            },
            vec![-2.0, -0.8, 0.1, 0.7, 1.3, 2.4, 3.5],
        ),
        (
            Mf::DSig {
                a1: 3.0,
                c1: -0.5,
                a2: 2.0,
                c2: 1.5,
            },
            vec![-2.0, -0.3, 0.5, 1.7, 3.0],
        ),
        (
            Mf::PSig {
                a1: 3.0,
                c1: -0.5,
                a2: -2.0,
                c2: 1.5,
            },
            vec![-2.0, -0.3, 0.5, 1.7, 3.0],
        ),
        (Mf::Sig { a: -2.5, c: 0.3 }, vec![-2.0, 0.0, 0.4, 2.0]),
        (Mf::S { a: -1.0, b: 2.0 }, vec![-2.0, -0.2, 0.9, 1.7, 3.0]),
        (Mf::Z { a: -1.0, b: 2.0 }, vec![-2.0, -0.2, 0.9, 1.7, 3.0]),
    ]
}

#[test]
fn every_family_has_a_case() {
    let kinds: Vec<MfKind> = cases().iter().map(|(m, _)| m.kind()).collect();
    assert_eq!(kinds, MfKind::ALL.to_vec());
}

macro_rules! gradient_tests {
    ($($name:ident: $kind:expr,)*) => {$(
        #[test]
        fn $name() {
            let (mf, xs) = cases().into_iter().find(|(m, _)| m.kind() == $kind).expect("a case");
            for x in xs {
                fd_check(mf, x);
            }
        }
    )*};
}

gradient_tests! {
    gaussmf_gradient: MfKind::Gauss,
    gbellmf_gradient: MfKind::GBell,
    trimf_gradient: MfKind::Tri,
    trapmf_gradient: MfKind::Trap,
    gauss2mf_gradient: MfKind::Gauss2,
    pimf_gradient: MfKind::Pi,
    dsigmf_gradient: MfKind::DSig,
    psigmf_gradient: MfKind::PSig,
    sigmf_gradient: MfKind::Sig,
    smf_gradient: MfKind::S,
    zmf_gradient: MfKind::Z,
}

#[test]
fn values_at_documented_points() {
    let tri = Mf::Tri {
        a: 0.0,
        b: 1.0,
        c: 3.0,
    };
    assert_eq!(
        [tri.eval(0.5), tri.eval(1.0), tri.eval(2.0)],
        [0.5, 1.0, 0.5]
    );
    let s = Mf::S { a: 0.0, b: 2.0 };
    assert_eq!([s.eval(0.0), s.eval(1.0), s.eval(2.0)], [0.0, 0.5, 1.0]);
    let z = Mf::Z { a: 0.0, b: 2.0 };
    assert_eq!([z.eval(0.0), z.eval(1.0), z.eval(2.0)], [1.0, 0.5, 0.0]);
    assert_eq!(Mf::Sig { a: 3.0, c: 1.0 }.eval(1.0), 0.5);
    // MATLAB's degenerate cases: a == b is a step, a trimf with a == b rises vertically.
    assert_eq!(Mf::S { a: 1.0, b: 1.0 }.eval(1.0), 1.0);
    let wall = Mf::Tri {
        a: 0.0,
        b: 0.0,
        c: 2.0,
    };
    assert_eq!(
        [wall.eval(0.0), wall.eval(1.0), wall.eval(-0.1)],
        [1.0, 0.5, 0.0]
    );
}

#[test]
fn steps_keep_the_constraints() {
    let mut tri = Mf::Tri {
        a: 0.0,
        b: 1.0,
        c: 2.0,
    };
    // A step that carries b past c swaps their roles: the breakpoints stay ordered.
    tri.step(&[0.0, -1.5, 0.0]);
    assert_eq!(tri.params(), vec![0.0, 2.0, 2.5]);
    assert!(tri.check().is_none());
    let mut g2 = Mf::Gauss2 {
        sigma1: 0.1,
        c1: 0.0,
        sigma2: 0.1,
        c2: 1.0,
    };
    g2.step(&[1.0, 0.0, 1.0, 0.0]);
    assert_eq!(
        g2.params(),
        vec![super::MIN_WIDTH, 0.0, super::MIN_WIDTH, 1.0]
    );
    let bad = Mf::Trap {
        a: 0.0,
        b: 2.0,
        c: 1.0,
        d: 3.0,
    };
    let (k, msg) = bad.check().expect("unordered");
    assert_eq!(k, 2, "{msg}");
    assert!(msg.contains("non-decreasing"), "{msg}");
    let (k, _) = Mf::Gauss2 {
        sigma1: 1.0,
        c1: 0.0,
        sigma2: -1.0,
        c2: 1.0,
    }
    .check()
    .expect("negative width");
    assert_eq!(k, 2);
    assert!(Mf::Sig { a: -3.0, c: 0.0 }.check().is_none());
}

#[test]
fn names_and_aliases() {
    for k in MfKind::ALL {
        assert_eq!(MfKind::from_matlab_name(k.matlab_name()), Some(k));
        assert_eq!(MfKind::from_name(k.name()), Some(k));
        assert_eq!(MfKind::from_name(k.matlab_name()), Some(k));
        assert_eq!(
            Mf::from_params(k, &vec![0.5; k.n_params()]).map(|m| m.kind()),
            Some(k)
        );
    }
    assert_eq!(MfKind::from_name("gauss"), Some(MfKind::Gauss));
    assert_eq!(MfKind::from_name("gbell"), Some(MfKind::GBell));
    assert_eq!(MfKind::from_name("tri"), None);
}
