//! Rule-list models (genfis from clusters): a list naming every grid rule in another order
//! is the same model as the grid (outputs, least squares, training), its gradients match
//! finite differences, and clustered starts find the clusters the data has.

use crate::anfis::cluster::{FcmOptions, SubclustOptions};
use crate::anfis::{
    Control, Genfis, Mf, MfKind, Model, RuleBase, TrainData, TrainParams, grad, solve,
};
use crate::base::Validate;

fn data(rows: usize) -> TrainData {
    let x: Vec<f64> = (0..rows)
        .flat_map(|i| {
            let t = i as f64;
            [(t * 0.618).fract() * 4.0 - 2.0, (t * 0.414).fract() * 2.0]
        })
        .collect();
    let y: Vec<f64> = x
        .chunks_exact(2)
        .map(|r| (r[0] * r[1]).sin() + 0.3 * r[0])
        .collect();
    TrainData::new(x, y, 2).unwrap()
}

/// The 3 x 2 grid on `d`'s inputs, jittered so that no two MFs are alike.
fn grid(d: &TrainData) -> Model {
    let mut m = Model::grid(
        &d.input_names,
        &d.input_ranges(),
        &[3, 2],
        MfKind::Gauss,
        &d.output_name,
        d.output_range(),
    )
    .unwrap();
    for (k, mf) in m
        .inputs
        .iter_mut()
        .flat_map(|v| v.mfs.iter_mut())
        .enumerate()
    {
        let p = mf.params();
        mf.step(&[0.05 * p[0] * (k as f64 % 3.0 - 1.0), 0.01 * k as f64]);
    }
    m
}

/// The grid's rules in reverse order, as a list.
fn reversed(m: &Model) -> Model {
    let rules: Vec<Vec<usize>> = (0..m.n_rules()).rev().map(|j| m.rule(j)).collect();
    m.clone().with_rules(&rules).unwrap()
}

#[test]
fn a_list_of_the_grid_rules_is_the_grid_model() {
    let d = data(400);
    let mut g = grid(&d);
    let mut l = reversed(&g);
    assert!(matches!(l.rule_base(), RuleBase::List(_)));
    assert_eq!((l.n_rules(), l.rule(0)), (6, vec![2, 1]));
    // The grid's own order is stored as the grid.
    let same: Vec<Vec<usize>> = (0..6).map(|j| g.rule(j)).collect();
    assert_eq!(
        *g.clone().with_rules(&same).unwrap().rule_base(),
        RuleBase::Grid
    );
    // Least squares: the same consequents, rule for rule.
    let (tg, _) = solve::least_squares(&g, &d.x, &d.y).unwrap();
    let (tl, _) = solve::least_squares(&l, &d.x, &d.y).unwrap();
    for j in 0..6 {
        for k in 0..3 {
            let (a, b) = (tg[j * 3 + k], tl[(5 - j) * 3 + k]);
            assert!(
                (a - b).abs() < 1e-9 * (1.0 + a.abs()),
                "rule {j} term {k}: {a} vs {b}"
            );
        }
    }
    g.set_consequents(tg).unwrap();
    l.set_consequents(tl).unwrap();
    for row in d.x.chunks_exact(2).take(50) {
        let (a, b) = (g.eval(row).unwrap(), l.eval(row).unwrap());
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    // Gradients: the premises' are the same (the MFs are the same), the consequents' permuted.
    let (pg, pl) = (
        grad::pass(&g, &d.x, &d.y, true),
        grad::pass(&l, &d.x, &d.y, true),
    );
    assert!((pg.sse - pl.sse).abs() < 1e-9 * (1.0 + pg.sse));
    for (a, b) in pg.premise.iter().zip(&pl.premise) {
        assert!((a - b).abs() < 1e-8 * (1.0 + a.abs()), "{a} vs {b}");
    }
    // Ten hybrid epochs from each: the same learning curve.
    let params = TrainParams {
        epochs: 10,
        initial_step: 0.05,
        ..Default::default()
    }
    .check()
    .unwrap();
    let curve = |m: Model| {
        let out = params
            .fit_from(m, &d, None, |_, _| Control::Continue)
            .unwrap();
        out.model.training.unwrap().rmse_train
    };
    let (cg, cl) = (curve(grid(&d)), curve(reversed(&grid(&d))));
    for (a, b) in cg.iter().zip(&cl) {
        assert!((a - b).abs() < 1e-9, "{cg:?} vs {cl:?}");
    }
}

#[test]
fn a_rule_list_gradient_matches_finite_differences() {
    let d = data(60);
    // Three rules of their own MFs, as clustering makes them.
    let mut m = Model::from_fcm(&d, &FcmOptions::new(3)).unwrap();
    assert_eq!((m.n_rules(), m.inputs[0].mfs.len()), (3, 3));
    m.set_consequents((0..9).map(|k| (k as f64 * 0.37).sin()).collect())
        .unwrap();
    let g = grad::pass(&m, &d.x, &d.y, true);
    let p0 = m.premise_params();
    for k in 0..p0.len() {
        let h = 1e-6 * p0[k].abs().max(1.0);
        let e = |dx: f64| {
            let mut mm = m.clone();
            let mut p = p0.clone();
            p[k] += dx;
            mm.set_premise_params(&p).unwrap();
            grad::sse(&mm, &d.x, &d.y)
        };
        let fd = (e(h) - e(-h)) / (2.0 * h);
        assert!(
            (g.premise[k] - fd).abs() < 1e-5 * (1.0 + fd.abs()),
            "param {k}: {} vs {fd}",
            g.premise[k]
        );
    }
    let c0 = m.consequents().to_vec();
    for k in 0..c0.len() {
        let e = |dx: f64| {
            let mut mm = m.clone();
            let mut c = c0.clone();
            c[k] += dx;
            mm.set_consequents(c).unwrap();
            grad::sse(&mm, &d.x, &d.y)
        };
        let fd = (e(1e-6) - e(-1e-6)) / 2e-6;
        assert!((g.consequent[k] - fd).abs() < 1e-5 * (1.0 + fd.abs()));
    }
}

/// Rows around three known centres in (x1, x2), y the centre's label.
fn three_blobs() -> TrainData {
    let centres = [(-1.0, 0.0, 0.0), (1.0, 2.0, 1.0), (3.0, -1.0, 2.0)];
    let mut x = Vec::new();
    let mut y = Vec::new();
    for k in 0..300 {
        let (a, b, c) = centres[k % 3];
        let t = k as f64;
        x.push(a + 0.2 * ((t * 0.618).fract() - 0.5));
        x.push(b + 0.2 * ((t * 0.414).fract() - 0.5));
        y.push(c + 0.1 * ((t * 0.273).fract() - 0.5));
    }
    TrainData::new(x, y, 2).unwrap()
}

#[test]
fn clustered_starts_find_the_clusters_and_train() {
    let d = three_blobs();
    let sub = Model::from_subclust(&d, &SubclustOptions::default()).unwrap();
    let fcm = Model::from_fcm(&d, &FcmOptions::new(3)).unwrap();
    for (name, m) in [("subclust", &sub), ("fcm", &fcm)] {
        assert_eq!(m.n_rules(), 3, "{name}");
        // Each known centre has a rule whose MFs are centred within 0.15 of it.
        for (a, b) in [(-1.0, 0.0), (1.0, 2.0), (3.0, -1.0)] {
            let near = (0..3).any(|j| {
                let c = |i: usize| match m.inputs[i].mfs[j] {
                    Mf::Gauss { c, .. } => c,
                    _ => f64::NAN,
                };
                (c(0) - a).abs() < 0.15 && (c(1) - b).abs() < 0.15
            });
            assert!(near, "{name}: no rule at ({a}, {b})");
        }
        let out = TrainParams {
            epochs: 5,
            ..Default::default()
        }
        .check()
        .unwrap()
        .fit_from(m.clone(), &d, None, |_, _| Control::Continue)
        .unwrap();
        let rmse = out.model.training.as_ref().unwrap().rmse_train[0];
        assert!(rmse < 0.05, "{name}: {rmse}");
        // RON and .fis keep the rule list exactly.
        let back = crate::anfis::file::from_ron(
            &crate::anfis::file::to_ron(&out.model).unwrap(),
            std::path::Path::new("m.ron"),
        )
        .unwrap();
        assert_eq!(back, out.model, "{name}");
        let fis = crate::anfis::parse_fis(
            &crate::anfis::to_fis(&out.model),
            std::path::Path::new("m.fis"),
        )
        .unwrap();
        assert_eq!(fis.rule_base(), out.model.rule_base(), "{name}");
        assert_eq!(fis.consequents(), out.model.consequents(), "{name}");
    }
}

#[test]
fn the_checked_parameters_refuse_what_cannot_work() {
    let bad = TrainParams {
        genfis: Genfis::Subclust(SubclustOptions {
            radii: vec![0.0, 1.5],
            ..Default::default()
        }),
        mf_kind: MfKind::Tri,
        ..Default::default()
    };
    let errs = bad.errors();
    let paths: Vec<&str> = errs.iter().map(|e| e.path.as_str()).collect();
    assert_eq!(paths, ["radius[0]", "radius[1]", "mf"], "{errs:?}");
    // More clusters than rows: refused when the data are known.
    let d = data(5);
    let p = TrainParams {
        genfis: Genfis::Fcm(FcmOptions::new(6)),
        ..Default::default()
    }
    .check()
    .unwrap();
    let e = p.initial_model(&d).unwrap_err().to_string();
    assert!(e.contains("6 clusters for 5 rows"), "{e}");
    // A rule list naming an MF an input lacks, or the same rule twice.
    let m = grid(&data(20));
    let e = m.clone().with_rules(&[vec![0, 2]]).unwrap_err().to_string();
    assert!(e.contains("rules[0][1]"), "{e}");
    let e = m
        .with_rules(&[vec![0, 1], vec![0, 1]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("rules[1]") && e.contains("rules[0]"), "{e}");
}

#[test]
fn gradients_stay_finite_where_one_over_the_total_firing_overflows() {
    // Two gaussmf of width 1 at 0 and 1; at x = 39 the grades are 0 and about 3e-314 (a
    // subnormal total firing: 1 / S overflows), as far from every cluster centre.
    let names = ["x".to_string()];
    let mut m = Model::grid(&names, &[[0.0, 1.0]], &[2], MfKind::Gauss, "y", [0.0, 1.0]).unwrap();
    m.inputs[0].mfs = vec![
        Mf::Gauss { sigma: 1.0, c: 0.0 },
        Mf::Gauss { sigma: 1.0, c: 1.0 },
    ];
    m.set_consequents(vec![0.5, 0.1, -0.2, 0.3]).unwrap();
    let total: f64 = m.inputs[0].mfs.iter().map(|mf| mf.eval(39.0)).sum();
    assert!(total > 0.0 && !(1.0 / total).is_finite(), "{total}");
    let g = grad::pass(&m, &[39.0, 0.5], &[0.7, 0.2], true);
    assert!(
        g.premise.iter().chain(&g.consequent).all(|v| v.is_finite()) && g.sse.is_finite(),
        "{g:?}"
    );
    // At x = 38.66 the total (about 5e-309) still inverts, but k (f_1 - yhat) does not:
    // only the second rule fires, the first's output is 27 away and the error is 0.1.
    let x = 38.66;
    let total: f64 = m.inputs[0].mfs.iter().map(|mf| mf.eval(x)).sum();
    let y = (-0.2 * x + 0.3) + 0.1;
    let k = -2.0 * 0.1 / total;
    assert!(k.is_finite() && !(k * 27.0).is_finite(), "{total:e}");
    let g = grad::pass(&m, &[x], &[y], true);
    assert!(
        g.premise.iter().chain(&g.consequent).all(|v| v.is_finite()),
        "{g:?}"
    );
}
