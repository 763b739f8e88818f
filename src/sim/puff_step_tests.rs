//! The puffs' vector step pinned to the scalar loop it replaced, to the bit: whole
//! environments stepped side by side, odd puffs (outside the grid, on its nodes, NaN,
//! infinite, -0.0 grid coordinates) through one plume step, and each kernel (AVX2, AVX-512F,
//! the scalar remainder) on its own against the scalar step.

use nalgebra::{Point2, Vector2};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::config::{Area, WorldConfig};
use super::environment::Environment;
use super::normals::NormalPairs;
use super::plume::{Plume, Puff};
use super::puff_step::advance;
use super::puff_walk::{Columns, Walk, inside, step_one};
use super::wind::WindField;
use crate::base::Validate;

fn bits(p: &Plume) -> Vec<[u64; 3]> {
    p.puffs()
        .map(|q| {
            [
                q.position.x.to_bits(),
                q.position.y.to_bits(),
                q.r2.to_bits(),
            ]
        })
        .collect()
}

fn world(u0: (f64, f64), zeta: f64, gain: f64, release_rate: f64) -> WorldConfig {
    let mut cfg = WorldConfig::default();
    cfg.wind.u0 = Vector2::new(u0.0, u0.1);
    cfg.noise.zeta = zeta;
    cfg.noise.gain = gain;
    cfg.source.release_rate = release_rate;
    cfg
}

#[test]
fn environments_step_the_same_puffs_as_the_scalar_loop() {
    // paper-test2's wind, paper-test1's slow wind, a strong crosswind that blows puffs out
    // through the side, and a calm where they pile up.
    let worlds = [
        world((1.0, 0.0), 3.0, 0.6, 10.0),
        world((0.1, 0.0), 3.0, 0.06, 10.0),
        world((0.8, 1.5), 5.0, 1.0, 37.0),
        world((0.0, 0.0), 0.0, 0.0, 25.0),
    ];
    for (w, cfg) in worlds.into_iter().enumerate() {
        let cfg = cfg.check().unwrap_or_else(|e| panic!("{e}"));
        for seed in [1, 7] {
            let mut vector = Environment::new(cfg.clone(), seed);
            let mut scalar = vector.clone();
            for step in 0..1500 {
                vector.advance();
                scalar.advance_scalar_reference();
                let (a, b) = (bits(vector.plume()), bits(scalar.plume()));
                assert!(a == b, "world {w}, seed {seed}, step {step}: puffs differ");
            }
            assert!(!vector.plume().is_empty(), "world {w} has puffs");
        }
    }
}

/// A plume of odd puffs and random ones, and a wind field moved by noise for a while.
fn odd_plume_and_wind() -> (Plume, WindField, Area) {
    let cfg = world((0.7, -0.3), 3.0, 0.8, 10.0);
    let mut wind = WindField::new(&cfg.area, &cfg.wind, &cfg.noise);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(5);
    for _ in 0..200 {
        wind.update(0.1, &mut rng);
    }
    let mut plume = Plume::new(&cfg.plume, &cfg.source);
    let a = cfg.area;
    let look = wind.lookup();
    let mut odd = vec![
        (look.x0, look.y0),
        (look.x0 - 1e-300, look.y0 - 0.0),
        (look.x0 + look.dx, look.y0 + 2.0 * look.dy),
        (a.x_min, a.y_min),
        (a.x_max, a.y_max),
        (a.x_max + 30.0, a.y_min - 30.0),
        (-1e9, 1e9),
        (f64::NAN, 0.0),
        (3.0, f64::NAN),
        (f64::INFINITY, 1.0),
        (2.0, f64::NEG_INFINITY),
        (-0.0, -0.0),
    ];
    for k in 0..500 {
        odd.push((
            rng.random_range(a.x_min - 5.0..a.x_max + 5.0),
            rng.random_range(a.y_min - 5.0..a.y_max + 5.0),
        ));
        if k % 97 == 0 {
            odd.push((f64::NAN, f64::NAN));
        }
    }
    for (x, y) in odd {
        plume.add(Puff {
            position: Point2::new(x, y),
            r2: 0.01,
        });
    }
    (plume, wind, a)
}

#[test]
fn odd_puffs_step_as_the_scalar_loop() {
    let (plume, wind, area) = odd_plume_and_wind();
    for seed in 0..4 {
        let (mut vector, mut scalar) = (plume.clone(), plume.clone());
        let mut rv = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut rs = rv.clone();
        for _ in 0..5 {
            vector.update(0.1, &wind, &area, &mut rv);
            scalar.update_reference(0.1, &wind, &area, &mut rs);
            assert_eq!(bits(&vector), bits(&scalar));
        }
        assert_eq!(
            rv.random::<u64>(),
            rs.random::<u64>(),
            "the stream ends in the same state"
        );
    }
}

#[test]
fn every_kernel_equals_the_scalar_step() {
    let (plume, wind, area) = odd_plume_and_wind();
    let look = wind.lookup();
    let walk = Walk {
        dt: 0.1,
        spread: 0.3162 * 0.1f64.sqrt(),
        grow: 0.0001,
    };
    let mut normals = NormalPairs::default();
    normals.draw(plume.len(), &mut Xoshiro256PlusPlus::seed_from_u64(9));
    let mut expect: Vec<(f64, f64, f64)> = Vec::new();
    for (k, p) in plume.puffs().enumerate() {
        let q = (p.position.x, p.position.y, p.r2);
        expect.push(step_one(&look, &walk, q, (normals.a[k], normals.b[k])));
    }
    let columns = || {
        let xs: Vec<f64> = plume.puffs().map(|p| p.position.x).collect();
        let ys: Vec<f64> = plume.puffs().map(|p| p.position.y).collect();
        let r2s: Vec<f64> = plume.puffs().map(|p| p.r2).collect();
        (xs, ys, r2s)
    };
    // What each kernel must leave: the stepped puffs inside the area, in order.
    let kept: Vec<(f64, f64, f64)> = expect
        .iter()
        .copied()
        .filter(|e| inside(&area, e.0, e.1))
        .collect();
    let check = |xs: &[f64], ys: &[f64], r2s: &[f64], keep: usize, done: usize, what: &str| {
        let due = kept_among(&expect[..done], &area);
        assert_eq!(keep, due, "{what}: kept");
        for k in 0..keep {
            let e = kept[k];
            assert_eq!(
                [xs[k].to_bits(), ys[k].to_bits(), r2s[k].to_bits()],
                [e.0.to_bits(), e.1.to_bits(), e.2.to_bits()],
                "{what}: puff {k}"
            );
        }
    };
    let (mut xs, mut ys, mut r2s) = columns();
    let keep = advance(&mut xs, &mut ys, &mut r2s, &normals, &look, &area, &walk);
    check(&xs, &ys, &r2s, keep, expect.len(), "dispatched");
    assert!(keep < expect.len() && keep == kept.len());
    #[cfg(target_arch = "x86_64")]
    {
        use super::puff_step_x86::{lanes4, lanes8};
        let (na, nb) = (&normals.a[..], &normals.b[..]);
        if std::arch::is_x86_feature_detected!("avx2") {
            let (mut xs, mut ys, mut r2s) = columns();
            let mut cols = Columns {
                xs: &mut xs,
                ys: &mut ys,
                r2s: &mut r2s,
                keep: 0,
            };
            // SAFETY: the CPU has AVX2 (checked just above).
            let done = unsafe { lanes4(&mut cols, na, nb, &look, &area, &walk) };
            let keep = cols.keep;
            check(&xs, &ys, &r2s, keep, done, "avx2");
        }
        if std::arch::is_x86_feature_detected!("avx512f") {
            let (mut xs, mut ys, mut r2s) = columns();
            let mut cols = Columns {
                xs: &mut xs,
                ys: &mut ys,
                r2s: &mut r2s,
                keep: 0,
            };
            // SAFETY: the CPU has AVX-512F (checked just above).
            let done = unsafe { lanes8(&mut cols, na, nb, &look, &area, &walk) };
            let keep = cols.keep;
            check(&xs, &ys, &r2s, keep, done, "avx512f");
        }
    }
}

/// How many of these stepped puffs are inside `area`.
fn kept_among(stepped: &[(f64, f64, f64)], area: &Area) -> usize {
    stepped.iter().filter(|e| inside(area, e.0, e.1)).count()
}

#[test]
fn normals_in_bulk_are_the_draws_one_at_a_time() {
    use rand_distr::{Distribution, StandardNormal};
    let mut bulk = Xoshiro256PlusPlus::seed_from_u64(11);
    let mut one = bulk.clone();
    let mut pairs = NormalPairs::default();
    for n in [0, 1, 7, 1000, 100_000] {
        pairs.draw(n, &mut bulk);
        for k in 0..n {
            let (a, b): (f64, f64) = (
                StandardNormal.sample(&mut one),
                StandardNormal.sample(&mut one),
            );
            assert_eq!(
                (pairs.a[k].to_bits(), pairs.b[k].to_bits()),
                (a.to_bits(), b.to_bits())
            );
        }
    }
    assert_eq!(bulk.random::<u64>(), one.random::<u64>());
}
