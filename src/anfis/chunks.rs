//! Fixed row partitions shared by every pass over the data (normal equations, gradient,
//! checking error): their sizes never depend on the thread count, and partial sums are
//! added in partition order, so results are bit-identical on any number of threads.

/// Rows per work unit of the gradient and error passes (and the largest chunk of the
/// normal-equation pass).
pub(crate) const CHUNK_ROWS: usize = 512;

/// Row segments of the normal-equation pass (summed in order; at most this many threads).
pub(crate) const SEGMENTS: usize = 8;

/// Row range `[lo, hi)` of chunk `ci` of `rows` rows split into `CHUNK_ROWS`.
#[inline]
pub(crate) fn chunk(ci: usize, rows: usize) -> (usize, usize) {
    let lo = ci * CHUNK_ROWS;
    (lo, (lo + CHUNK_ROWS).min(rows))
}

/// Number of `CHUNK_ROWS` chunks covering `rows` rows.
#[inline]
pub(crate) fn n_chunks(rows: usize) -> usize {
    rows.div_ceil(CHUNK_ROWS)
}

/// The non-empty ones of `SEGMENTS` near-equal row ranges `[lo, hi)` covering `rows` rows.
pub(crate) fn segments(rows: usize) -> Vec<(usize, usize)> {
    (0..SEGMENTS)
        .map(|s| (s * rows / SEGMENTS, (s + 1) * rows / SEGMENTS))
        .filter(|(lo, hi)| hi > lo)
        .collect()
}
