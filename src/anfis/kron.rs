//! The Kronecker product of per-input factors, written once for its two hot uses: the
//! firing strengths of a row (w = mu_1 (x) ... (x) mu_n, the last input fastest, in the
//! forward pass) and the distinct products of pairs of grades (the first input fastest, in
//! the normal equations).

/// Writes `scale * f_k (x) ... (x) f_2 (x) f_1` into `out`, where `factors` yields
/// f_1, f_2, ..., f_k "fastest first": the index into f_1 varies fastest in `out`. Returns
/// the length written, the product of the factor lengths (`out` must hold it, and every
/// factor must be non-empty). Built in place from the fastest factor on, so that the inner
/// loops run over contiguous blocks (vectorisable).
#[inline(always)]
pub(crate) fn kron_into<'a>(
    factors: impl IntoIterator<Item = &'a [f64]>,
    scale: f64,
    out: &mut [f64],
) -> usize {
    out[0] = scale;
    let mut len = 1;
    for g in factors {
        let m = g.len();
        let (head, tail) = out.split_at_mut(len);
        for a in 1..m {
            for (t, h) in tail[(a - 1) * len..a * len].iter_mut().zip(head.iter()) {
                *t = h * g[a];
            }
        }
        head.iter_mut().for_each(|h| *h *= g[0]);
        len *= m;
    }
    len
}

#[cfg(test)]
mod tests {
    use super::kron_into;

    #[test]
    fn first_factor_fastest_with_scale() {
        let mut out = [0.0; 6];
        let f1: &[f64] = &[1.0, 2.0];
        let f2: &[f64] = &[3.0, 5.0, 7.0];
        assert_eq!(kron_into([f1, f2], 0.5, &mut out), 6);
        assert_eq!(out, [1.5, 3.0, 2.5, 5.0, 3.5, 7.0]);
        let mut one = [0.0; 1];
        assert_eq!(kron_into(std::iter::empty(), 2.0, &mut one), 1);
        assert_eq!(one, [2.0]);
    }
}
