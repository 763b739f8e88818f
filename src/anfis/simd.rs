//! SIMD register hygiene around faer's AVX-512 kernels.

/// Clear the upper halves of the AVX registers after faer's AVX-512 kernels: left dirty,
/// every later SSE instruction in this thread (glibc's exp included) runs several times
/// slower (measured: the forward pass went from 5.6 ms to 35 ms).
#[inline]
pub(crate) fn clear_upper_simd_state() {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked above); vzeroupper only clears the
            // upper register halves, which hold no live values between Rust statements.
            unsafe { vzeroupper() }
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn vzeroupper() {
    std::arch::x86_64::_mm256_zeroupper();
}
