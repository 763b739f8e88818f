//! The ziggurat's first step ([`super::ziggurat::first_step_of`]) on 64 draws at a time,
//! eight a vector with AVX-512F or four with AVX2: the same operations lane by lane, so the
//! same candidates and the same verdicts.

use std::arch::x86_64::*;

/// The exponent bits of [2, 4), as in `first_step`.
const EXP_2_4: i64 = 0x4000_0000_0000_0000;

/// Writes the candidates of the 64 draws `raw` (their boxes' abscissae `xi`, `next`) to
/// `out` and returns the mask of those not accepted at once (bit q for draw q).
///
/// # Safety
/// The CPU must have AVX-512F.
#[target_feature(enable = "avx512f")]
pub(super) unsafe fn first_steps_8(
    raw: &[u64; 64],
    xi: &[f64; 64],
    next: &[f64; 64],
    out: &mut [f64; 64],
) -> u64 {
    let (exp, three) = (_mm512_set1_epi64(EXP_2_4), _mm512_set1_pd(3.0));
    let mut slow = 0u64;
    for q in (0..64).step_by(8) {
        // SAFETY: q + 8 <= 64 for every array.
        unsafe {
            let bits = _mm512_loadu_epi64(raw.as_ptr().add(q).cast());
            let u = _mm512_sub_pd(
                _mm512_castsi512_pd(_mm512_or_epi64(_mm512_srli_epi64::<12>(bits), exp)),
                three,
            );
            let xi = _mm512_loadu_pd(xi.as_ptr().add(q));
            let next = _mm512_loadu_pd(next.as_ptr().add(q));
            let x = _mm512_mul_pd(u, xi);
            let fast = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(_mm512_abs_pd(x), next);
            _mm512_storeu_pd(out.as_mut_ptr().add(q), x);
            slow |= u64::from(!fast) << q;
        }
    }
    slow
}

/// [`first_steps_8`] four draws a vector.
///
/// # Safety
/// The CPU must have AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn first_steps_4(
    raw: &[u64; 64],
    xi: &[f64; 64],
    next: &[f64; 64],
    out: &mut [f64; 64],
) -> u64 {
    let (exp, three, magnitude) = (
        _mm256_set1_epi64x(EXP_2_4),
        _mm256_set1_pd(3.0),
        _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX)),
    );
    let mut slow = 0u64;
    for q in (0..64).step_by(4) {
        // SAFETY: as in `first_steps_8`, four at a time.
        unsafe {
            let bits = _mm256_loadu_si256(raw.as_ptr().add(q).cast());
            let u = _mm256_sub_pd(
                _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64::<12>(bits), exp)),
                three,
            );
            let xi = _mm256_loadu_pd(xi.as_ptr().add(q));
            let next = _mm256_loadu_pd(next.as_ptr().add(q));
            let x = _mm256_mul_pd(u, xi);
            let fast = _mm256_cmp_pd::<_CMP_LT_OQ>(_mm256_and_pd(x, magnitude), next);
            _mm256_storeu_pd(out.as_mut_ptr().add(q), x);
            slow |= u64::from(!_mm256_movemask_pd(fast) as u8 & 0xf) << q;
        }
    }
    slow
}
