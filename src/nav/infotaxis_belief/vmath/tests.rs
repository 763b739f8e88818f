//! The slices' exp and ln against the standard library's, value by value, to the bit.

use super::*;

/// Values over the ranges the belief meets and beyond: a deterministic sweep of bit patterns
/// (splitmix64), the interval edges of both functions, and the special values.
fn values(lo: f64, hi: f64, n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    let mut v: Vec<f64> = (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            let u = ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64;
            lo + (hi - lo) * u
        })
        .collect();
    for e in [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        0.95,
        0.05,
        1.0 - 1.0 / 16.0,
        1.0 + 0.0625 + 1.0 / 1024.0,
        2f64.powi(-54),
        -(2f64.powi(-54)),
        2f64.powi(-55),
        511.999,
        512.0,
        -512.0,
        -745.2,
        709.9,
        1e-310,
        -1e-310,
        f64::MIN_POSITIVE,
        f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ] {
        v.push(e);
        v.push(f64::from_bits(e.to_bits().wrapping_add(1)));
        v.push(f64::from_bits(e.to_bits().wrapping_sub(1)));
    }
    v
}

fn check(name: &str, x: &[f64], into: fn(&[f64], &mut [f64]), std: fn(f64) -> f64) {
    let mut out = vec![0.0; x.len()];
    into(x, &mut out);
    for (&v, &o) in x.iter().zip(&out) {
        let want = std(v);
        assert!(
            o.to_bits() == want.to_bits() || (o.is_nan() && want.is_nan()),
            "{name}({v:e} = {:#x}) = {o:e}, std gives {want:e}",
            v.to_bits()
        );
    }
}

#[test]
fn exp_equals_the_standard_library_to_the_bit() {
    for (lo, hi, seed) in [
        (-13.0, 0.0, 1),
        (-2.0, 2.0, 2),
        (-800.0, 800.0, 3),
        (-1e-9, 1e-9, 4),
    ] {
        check("exp", &values(lo, hi, 200_003, seed), exp_into, f64::exp);
    }
}

#[test]
fn ln_equals_the_standard_library_to_the_bit() {
    for (lo, hi, seed) in [
        (0.0, 1.0, 5),
        (0.9, 1.1, 6),
        (0.999, 1.001, 7),
        (0.0, 1e6, 8),
        (-1.0, 1e-300, 9),
    ] {
        check("ln", &values(lo, hi, 200_003, seed), ln_into, f64::ln);
    }
}

#[test]
fn exp_m1_equals_the_standard_library_to_the_bit() {
    for (lo, hi, seed) in [
        (-0.4, 0.4, 10),
        (-80.0, 0.0, 11),
        (-1e-12, 1e-12, 12),
        (-5.0, 5.0, 13),
    ] {
        check(
            "exp_m1",
            &values(lo, hi, 200_003, seed),
            exp_m1_into,
            f64::exp_m1,
        );
    }
}
