//! `ln_1p` over a slice, four values at a time where the CPU has AVX2 and FMA, equal to the
//! bit to what `f64::ln_1p` returns on such a CPU: it calls glibc, which picks its FMA build
//! there (`__log1p_fma`, fdlibm's `log1p` with glibc's regrouped polynomial), and this is the
//! same algorithm, the same constants and the same operations in the same order, every fused
//! multiply-add where that build has one (read from glibc 2.36's machine code). Only the
//! lanes with no argument reduction are computed here: -0.2929 < x <= -2^-29 (the Bayesian
//! map's ln(1 - q), q a cell's share of a release, is always there); any other lane, the
//! last values of a slice and every value on other CPUs go to the standard library itself.
//! The tests compare it with the standard library's value by value.

/// `out[t] = x[t].ln_1p()` for every t (`out` at least as long as `x`).
pub(crate) fn ln_1p_into(x: &[f64], out: &mut [f64]) {
    let out = &mut out[..x.len()];
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        done = unsafe { x86::ln_1p_lanes(x, out) };
    }
    for (o, v) in out[done..].iter_mut().zip(&x[done..]) {
        *o = v.ln_1p();
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    /// Splats a constant given by its bits.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn c(bits: u64) -> __m256d {
        _mm256_castsi256_pd(_mm256_set1_epi64x(bits as i64))
    }

    /// fdlibm's `log1p` as glibc 2.36 builds it with FMA, for k = 0 and negative x, four
    /// lanes at a time; returns how many values it wrote (a multiple of 4: the rest is the
    /// caller's).
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn ln_1p_lanes(x: &[f64], out: &mut [f64]) -> usize {
        let n = x.len() / 4 * 4;
        for t in (0..n).step_by(4) {
            // SAFETY: t + 4 <= n <= x.len().
            let v = unsafe { _mm256_loadu_pd(x.as_ptr().add(t)) };
            // The high word, sign included, in [0xbe200000, 0xbfd2bec4): x negative,
            // 2^-29 <= |x| and the k = 0 branch (|x| below 0.2929).
            let hw = _mm256_srli_epi64::<32>(_mm256_castpd_si256(v));
            let fast = _mm256_and_si256(
                _mm256_cmpgt_epi64(hw, _mm256_set1_epi64x(0xbe1f_ffff)),
                _mm256_cmpgt_epi64(_mm256_set1_epi64x(0xbfd2_bec4), hw),
            );
            let hfsq = _mm256_mul_pd(_mm256_mul_pd(v, c(0x3fe0000000000000)), v);
            let s = _mm256_div_pd(v, _mm256_add_pd(v, c(0x4000000000000000)));
            let z = _mm256_mul_pd(s, s);
            let r2 = _mm256_fmadd_pd(z, c(0x3fd2492494229359), c(0x3fd999999997fa04));
            let r3 = _mm256_fmadd_pd(z, c(0x3fc7466496cb03de), c(0x3fcc71c51d8e78af));
            let r4 = _mm256_fmadd_pd(z, c(0x3fc2f112df3e5244), c(0x3fc39a09d078c69f));
            let z2 = _mm256_mul_pd(z, z);
            let z4 = _mm256_mul_pd(z2, z2);
            let z6 = _mm256_mul_pd(z4, z2);
            let r = _mm256_fmadd_pd(z, c(0x3fe5555555555593), _mm256_mul_pd(z2, r2));
            let r = _mm256_fmadd_pd(z4, r3, r);
            let r = _mm256_fmadd_pd(z6, r4, r);
            let u = _mm256_mul_pd(_mm256_add_pd(r, hfsq), s);
            let y = _mm256_sub_pd(v, _mm256_sub_pd(hfsq, u));
            let mut lanes = [0.0f64; 4];
            // SAFETY: `lanes` holds four f64; unaligned stores are allowed.
            unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), y) };
            let slow = !_mm256_movemask_pd(_mm256_castsi256_pd(fast)) & 0xf;
            for (k, lane) in lanes.iter_mut().enumerate() {
                if slow & (1 << k) != 0 {
                    *lane = x[t + k].ln_1p();
                }
            }
            out[t..t + 4].copy_from_slice(&lanes);
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same(x: &[f64]) {
        let mut out = vec![0.0; x.len()];
        ln_1p_into(x, &mut out);
        for (v, o) in x.iter().zip(&out) {
            assert_eq!(
                o.to_bits(),
                v.ln_1p().to_bits(),
                "ln_1p({v:e} = {:#x}): {o:e} against {:e}",
                v.to_bits(),
                v.ln_1p()
            );
        }
    }

    /// Every lane equals the standard library's: the range the map uses, densely and at its
    /// edges, and the values left to the standard library.
    #[test]
    fn equals_the_standard_library_to_the_bit() {
        // A fixed xorshift stream: uniform q in (0, 0.3), and log-uniform down to 1e-12.
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut x: Vec<f64> = (0..200_000).map(|_| -0.3 * next()).collect();
        x.extend((0..200_000).map(|_| -(10f64).powf(-12.0 * next())));
        same(&x);
        let edges = [
            -f64::from_bits(0xbe20_0000_0000_0000u64 & !(1 << 63)),
            f64::from_bits(0xbe1f_ffff_ffff_ffff),
            f64::from_bits(0xbe20_0000_0000_0000),
            f64::from_bits(0xbfd2_bec3_ffff_ffff),
            f64::from_bits(0xbfd2_bec4_0000_0000),
            f64::from_bits(0xbfd2_bec4_0000_0001),
            -0.999_999,
            -1.0,
            -2.0,
            0.0,
            -0.0,
            1e-300,
            -1e-300,
            0.25,
            0.5,
            3.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE / 4.0,
        ];
        // Each edge in every lane, with a common value beside it.
        for e in edges {
            for lane in 0..4 {
                let mut v = vec![-0.01; 7];
                v[lane] = e;
                let mut out = vec![0.0; 7];
                ln_1p_into(&v, &mut out);
                for (a, b) in v.iter().zip(&out) {
                    assert!(
                        b.to_bits() == a.ln_1p().to_bits() || (b.is_nan() && a.ln_1p().is_nan()),
                        "ln_1p({a:e})"
                    );
                }
            }
        }
    }
}
