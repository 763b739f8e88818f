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

/// `$vis fn $name(args) -> R` that runs `$body(args)` compiled for AVX-512F, or AVX2, when
/// the CPU has it (checked at run time), else for the baseline. `$body` must be
/// `#[inline(always)]` (and so must the helpers it calls in its hot loops) for its loops to
/// be vectorised that wide. Multiplications, additions and divisions round the same at every
/// width, and Rust never fuses them, so the result is the same bits on every path.
macro_rules! wide_fn {
    ($(#[$m:meta])* $vis:vis fn $name:ident($($a:ident: $t:ty),* $(,)?) -> $r:ty => $body:ident) => {
        $(#[$m])*
        $vis fn $name($($a: $t),*) -> $r {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f")]
                fn avx512($($a: $t),*) -> $r {
                    $body($($a),*)
                }
                #[target_feature(enable = "avx2")]
                fn avx2($($a: $t),*) -> $r {
                    $body($($a),*)
                }
                if std::arch::is_x86_feature_detected!("avx512f") {
                    // SAFETY: the CPU has AVX-512F (checked just above).
                    return unsafe { avx512($($a),*) };
                }
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU has AVX2 (checked just above).
                    return unsafe { avx2($($a),*) };
                }
            }
            $body($($a),*)
        }
    };
}
pub(crate) use wide_fn;
