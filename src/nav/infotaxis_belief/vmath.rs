//! `exp`, `ln` and `exp_m1` over slices, four values at a time where the CPU has AVX2 and FMA,
//! equal to the bit to what `f64::exp`, `f64::ln` and `f64::exp_m1` return on such a CPU:
//! they call glibc, which picks its FMA builds there (`__exp_fma`, `__log_fma`, glibc 2.28
//! and later; `__expm1_fma`, fdlibm's expm1), and this is the same algorithm, the same tables
//! and the same operations in the same order, every fused multiply-add where those builds
//! have one (read from their machine code). A lane outside the common range (zero,
//! subnormal, huge, infinite, NaN, negative; for `exp_m1` every |x| above ln2 / 2) is left to
//! the standard library's function itself; so are the last values of a slice and every value
//! on other CPUs. The tests compare all three with the standard library's value by value.

use super::libm_tables::{EXP_TAB, LOG_TAB};

/// `out[t] = x[t].exp()` for every t (`out` at least as long as `x`).
pub(crate) fn exp_into(x: &[f64], out: &mut [f64]) {
    let out = &mut out[..x.len()];
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if fast_cpu() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        done = unsafe { x86::exp_lanes(x, out) };
    }
    for (o, v) in out[done..].iter_mut().zip(&x[done..]) {
        *o = v.exp();
    }
}

/// `out[t] = x[t].ln()` for every t (`out` at least as long as `x`).
pub(super) fn ln_into(x: &[f64], out: &mut [f64]) {
    let out = &mut out[..x.len()];
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if fast_cpu() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        done = unsafe { x86::ln_lanes(x, out) };
    }
    for (o, v) in out[done..].iter_mut().zip(&x[done..]) {
        *o = v.ln();
    }
}

/// `out[t] = x[t].exp_m1()` for every t (`out` at least as long as `x`).
pub(super) fn exp_m1_into(x: &[f64], out: &mut [f64]) {
    let out = &mut out[..x.len()];
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if fast_cpu() {
        // SAFETY: the CPU has AVX2 and FMA (checked just above).
        done = unsafe { x86::exp_m1_lanes(x, out) };
    }
    for (o, v) in out[done..].iter_mut().zip(&x[done..]) {
        *o = v.exp_m1();
    }
}

/// AVX2 and FMA: the CPUs on which glibc runs the FMA builds this module follows.
#[cfg(target_arch = "x86_64")]
fn fast_cpu() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    use super::{EXP_TAB, LOG_TAB};

    /// Splats a constant given by its bits.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn c(bits: u64) -> __m256d {
        _mm256_castsi256_pd(_mm256_set1_epi64x(bits as i64))
    }

    /// Stores the four lanes, then redoes with `scalar` the lanes whose bit in `fast` is 0.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn store(v: __m256d, fast: __m256i, x: &[f64], out: &mut [f64], scalar: fn(f64) -> f64) {
        let mut lanes = [0.0f64; 4];
        // SAFETY: `lanes` holds four f64; unaligned stores are allowed.
        unsafe { _mm256_storeu_pd(lanes.as_mut_ptr(), v) };
        out[..4].copy_from_slice(&lanes);
        let slow = !_mm256_movemask_pd(_mm256_castsi256_pd(fast)) & 0xf;
        if slow != 0 {
            for t in 0..4 {
                if slow & (1 << t) != 0 {
                    out[t] = scalar(x[t]);
                }
            }
        }
    }

    /// glibc's `exp` on four lanes at a time; returns how many values it wrote (a multiple
    /// of 4: the rest is the caller's).
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn exp_lanes(x: &[f64], out: &mut [f64]) -> usize {
        let n = x.len() / 4 * 4;
        let tab = EXP_TAB.as_ptr();
        for t in (0..n).step_by(4) {
            // SAFETY: t + 4 <= n <= x.len().
            let v = unsafe { _mm256_loadu_pd(x.as_ptr().add(t)) };
            let bits = _mm256_castpd_si256(v);
            // The common range 2^-54 <= |x| < 512: top 12 bits of |x| in [0x3c9, 0x408).
            let top = _mm256_and_si256(_mm256_srli_epi64::<52>(bits), _mm256_set1_epi64x(0x7ff));
            let fast = _mm256_and_si256(
                _mm256_cmpgt_epi64(top, _mm256_set1_epi64x(0x3c8)),
                _mm256_cmpgt_epi64(_mm256_set1_epi64x(0x408), top),
            );
            // x = k ln2 / 128 + r; exp(x) = 2^(k/128) exp(r).
            let shift = c(0x4338000000000000);
            let kd = _mm256_fmadd_pd(v, c(0x40671547652b82fe), shift);
            let ki = _mm256_castpd_si256(kd);
            let kd = _mm256_sub_pd(kd, shift);
            let r = _mm256_fmadd_pd(kd, c(0xbf762e42fefa0000), v);
            let r = _mm256_fmadd_pd(kd, c(0xbd0cf79abc9e3b3a), r);
            let idx = _mm256_slli_epi64::<1>(_mm256_and_si256(ki, _mm256_set1_epi64x(0x7f)));
            // SAFETY: idx <= 254, so idx and idx + 1 index the 256 entries of the table.
            let (tail, sbits) = unsafe {
                (
                    _mm256_i64gather_pd::<8>(tab as *const f64, idx),
                    _mm256_i64gather_epi64::<8>(
                        tab as *const i64,
                        _mm256_add_epi64(idx, _mm256_set1_epi64x(1)),
                    ),
                )
            };
            let sbits = _mm256_add_epi64(sbits, _mm256_slli_epi64::<45>(ki));
            let p23 = _mm256_fmadd_pd(r, c(0x3fc555555555543c), c(0x3fdffffffffffdbd));
            let rt = _mm256_add_pd(r, tail);
            let r2 = _mm256_mul_pd(r, r);
            let p45 = _mm256_fmadd_pd(r, c(0x3f81111167a4d017), c(0x3fa55555cf172b91));
            let p = _mm256_fmadd_pd(p23, r2, rt);
            let tmp = _mm256_fmadd_pd(_mm256_mul_pd(r2, r2), p45, p);
            let scale = _mm256_castsi256_pd(sbits);
            let y = _mm256_fmadd_pd(scale, tmp, scale);
            store(y, fast, &x[t..t + 4], &mut out[t..t + 4], f64::exp);
        }
        n
    }

    /// fdlibm's `expm1` as glibc builds it with FMA, on four lanes at a time, for
    /// 2^-54 <= |x| <= ln2 / 2 (no argument reduction: k = 0); returns how many values it
    /// wrote (a multiple of 4: the rest is the caller's).
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn exp_m1_lanes(x: &[f64], out: &mut [f64]) -> usize {
        let n = x.len() / 4 * 4;
        for t in (0..n).step_by(4) {
            // SAFETY: t + 4 <= n <= x.len().
            let v = unsafe { _mm256_loadu_pd(x.as_ptr().add(t)) };
            // The high word of |x| in (0x3c8fffff, 0x3fd62e42].
            let hw = _mm256_and_si256(
                _mm256_srli_epi64::<32>(_mm256_castpd_si256(v)),
                _mm256_set1_epi64x(0x7fff_ffff),
            );
            let fast = _mm256_and_si256(
                _mm256_cmpgt_epi64(hw, _mm256_set1_epi64x(0x3c8f_ffff)),
                _mm256_cmpgt_epi64(_mm256_set1_epi64x(0x3fd6_2e43), hw),
            );
            // expm1 x = x - (x e - x^2 / 2), e from the rational approximation in x^2 / 2.
            let hfx = _mm256_mul_pd(v, c(0x3fe0000000000000));
            let hxs = _mm256_mul_pd(v, hfx);
            let r2 = _mm256_fmadd_pd(hxs, c(0xbf14ce199eaadbb7), c(0x3f5a01a019fe5585));
            let r3 = _mm256_fmadd_pd(hxs, c(0xbe8afdb76e09c32d), c(0x3ed0cfca86e65239));
            let h2 = _mm256_mul_pd(hxs, hxs);
            let r1 = _mm256_fmadd_pd(hxs, c(0xbfa11111111110f4), c(0x3ff0000000000000));
            let h4 = _mm256_mul_pd(h2, h2);
            let r1 = _mm256_fmadd_pd(h4, r3, _mm256_fmadd_pd(h2, r2, r1));
            let tt = _mm256_fnmadd_pd(r1, hfx, c(0x4008000000000000));
            let num = _mm256_sub_pd(r1, tt);
            let den = _mm256_fnmadd_pd(v, tt, c(0x4018000000000000));
            let e = _mm256_mul_pd(_mm256_div_pd(num, den), hxs);
            let y = _mm256_sub_pd(v, _mm256_fmsub_pd(e, v, hxs));
            store(y, fast, &x[t..t + 4], &mut out[t..t + 4], f64::exp_m1);
        }
        n
    }

    /// glibc's `log` on four lanes at a time; returns how many values it wrote (a multiple
    /// of 4: the rest is the caller's).
    ///
    /// # Safety
    /// The CPU must have AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    pub(super) unsafe fn ln_lanes(x: &[f64], out: &mut [f64]) -> usize {
        let n = x.len() / 4 * 4;
        let tab = LOG_TAB.as_ptr();
        let one = c(0x3ff0000000000000);
        for t in (0..n).step_by(4) {
            // SAFETY: t + 4 <= n <= x.len().
            let v = unsafe { _mm256_loadu_pd(x.as_ptr().add(t)) };
            let ix = _mm256_castpd_si256(v);
            // Close to 1: ix - asuint64(1 - 2^-4) below asuint64(1 + 0x1.09p-4) minus that,
            // unsigned (a wrapped difference is negative as a signed one).
            let d = _mm256_sub_epi64(ix, _mm256_set1_epi64x(0x3fee000000000000));
            let near = _mm256_and_si256(
                _mm256_cmpgt_epi64(d, _mm256_set1_epi64x(-1)),
                _mm256_cmpgt_epi64(_mm256_set1_epi64x(0x0003090000000000), d),
            );
            // Elsewhere the normal positive finite numbers: top 16 bits in [0x0010, 0x7ff0).
            let top = _mm256_srli_epi64::<48>(ix);
            let normal = _mm256_and_si256(
                _mm256_cmpgt_epi64(top, _mm256_set1_epi64x(0x000f)),
                _mm256_cmpgt_epi64(_mm256_set1_epi64x(0x7ff0), top),
            );
            let fast = _mm256_or_si256(near, normal);

            // Only the paths some lane takes are computed.
            let near_lanes = _mm256_movemask_pd(_mm256_castsi256_pd(near));
            let main = if near_lanes == 0xf {
                one
            } else {
                // x = 2^k z, z in [0x3fe6000000000000, 2 of that); log x = log1p(z/c - 1) +
                // log c + k ln2, c the centre of z's interval i.
                let tmp = _mm256_sub_epi64(ix, _mm256_set1_epi64x(0x3fe6000000000000));
                let i = _mm256_and_si256(_mm256_srli_epi64::<45>(tmp), _mm256_set1_epi64x(0x7f));
                // k = tmp >> 52 (arithmetic), sign-extended from 12 bits, then made a double
                // exactly through the 2^52 + 2^51 bias.
                let sign = _mm256_set1_epi64x(0x800);
                let k =
                    _mm256_sub_epi64(_mm256_xor_si256(_mm256_srli_epi64::<52>(tmp), sign), sign);
                let bias = c(0x4338000000000000);
                let kd = _mm256_sub_pd(
                    _mm256_castsi256_pd(_mm256_add_epi64(k, _mm256_castpd_si256(bias))),
                    bias,
                );
                let iz = _mm256_sub_epi64(
                    ix,
                    _mm256_and_si256(tmp, _mm256_set1_epi64x(0xfff0000000000000u64 as i64)),
                );
                let z = _mm256_castsi256_pd(iz);
                let i2 = _mm256_slli_epi64::<1>(i);
                // SAFETY: i <= 127, so 2 i and 2 i + 1 index the 256 entries of the table.
                let (invc, logc) = unsafe {
                    (
                        _mm256_i64gather_pd::<8>(tab as *const f64, i2),
                        _mm256_i64gather_pd::<8>(
                            tab as *const f64,
                            _mm256_add_epi64(i2, _mm256_set1_epi64x(1)),
                        ),
                    )
                };
                let w = _mm256_fmadd_pd(kd, c(0x3fe62e42fefa3800), logc);
                let r = _mm256_fmadd_pd(z, invc, c(0xbff0000000000000));
                let a12 = _mm256_fmadd_pd(r, c(0xbfcfffffffeb4590), c(0x3fd555555551305b));
                let hi = _mm256_add_pd(r, w);
                let r2 = _mm256_mul_pd(r, r);
                let lo = _mm256_add_pd(_mm256_sub_pd(w, hi), r);
                let lo = _mm256_fmadd_pd(kd, c(0x3d2ef35793c76730), lo);
                let r3 = _mm256_mul_pd(r, r2);
                let a34 = _mm256_fmadd_pd(r, c(0xbfc55575e506c89f), c(0x3fc999b324f10111));
                let lo = _mm256_fmadd_pd(r2, c(0xbfe0000000000001), lo);
                let a = _mm256_fmadd_pd(a34, r2, a12);
                _mm256_add_pd(_mm256_fmadd_pd(r3, a, lo), hi)
            };
            let close = if near_lanes == 0 {
                one
            } else {
                // Close to 1: log1p(r), r = x - 1, by a polynomial and r^2 / 2 split exactly.
                let r = _mm256_sub_pd(v, one);
                let b12 = _mm256_fmadd_pd(r, c(0xbfcffffffffffdcb), c(0x3fd5555555555577));
                let b45 = _mm256_fmadd_pd(r, c(0x3fc24924a344de30), c(0xbfc55555556745a7));
                let r2 = _mm256_mul_pd(r, r);
                let b78 = _mm256_fmadd_pd(r, c(0xbfb999eb43b068ff), c(0x3fbc7184282ad6ca));
                let b123 = _mm256_fmadd_pd(r2, c(0x3fc999999995dd0c), b12);
                let b456 = _mm256_fmadd_pd(r2, c(0xbfbfffffa4423d65), b45);
                let r3 = _mm256_mul_pd(r, r2);
                let b = _mm256_fmadd_pd(r2, c(0x3fb78182f7afd085), b78);
                let b = _mm256_fmadd_pd(r3, c(0xbfb5521375d145cd), b);
                let b = _mm256_fmadd_pd(b, r3, b456);
                let b = _mm256_fmadd_pd(b, r3, b123);
                let two27 = c(0x41a0000000000000);
                let rhi = _mm256_fnmadd_pd(two27, r, _mm256_fmadd_pd(r, two27, r));
                let half = c(0xbfe0000000000000);
                let rhi2 = _mm256_mul_pd(rhi, rhi);
                let rlo = _mm256_sub_pd(r, rhi);
                let hi = _mm256_fmadd_pd(rhi2, half, r);
                let lo = _mm256_fmadd_pd(rhi2, half, _mm256_sub_pd(r, hi));
                let lo = _mm256_fmadd_pd(_mm256_mul_pd(half, rlo), _mm256_add_pd(r, rhi), lo);
                let close = _mm256_add_pd(hi, _mm256_fmadd_pd(b, r3, lo));
                // log 1 = +0 exactly.
                let is_one = _mm256_cmpeq_epi64(ix, _mm256_castpd_si256(one));
                _mm256_andnot_pd(_mm256_castsi256_pd(is_one), close)
            };
            let y = _mm256_blendv_pd(main, close, _mm256_castsi256_pd(near));
            store(y, fast, &x[t..t + 4], &mut out[t..t + 4], f64::ln);
        }
        n
    }
}

#[cfg(test)]
mod tests;
