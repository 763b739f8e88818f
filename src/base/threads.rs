//! How many worker threads a run may ask for: up to [`THREADS_PER_CORE`] per core. More
//! only adds switching, and a number near the process limit (32,768 here) fails half-way
//! through starting them.

/// Worker threads allowed per core.
pub const THREADS_PER_CORE: usize = 16;

/// A thread count above what the machine's cores can use.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "{asked}: at most {most} threads ({THREADS_PER_CORE} per core on {cores} cores); the results do not depend on the count"
)]
pub struct TooManyThreads {
    /// The count asked for.
    pub asked: usize,
    /// The machine's cores.
    pub cores: usize,
    /// The most allowed.
    pub most: usize,
}

/// The cores this process may run on.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// `asked` threads, refused above [`THREADS_PER_CORE`] per core; `None` (or 0) is 0, a
/// rayon pool's default (one per core, or `RAYON_NUM_THREADS`).
pub fn check_threads(asked: Option<usize>) -> Result<usize, TooManyThreads> {
    let cores = cores();
    let most = cores.saturating_mul(THREADS_PER_CORE);
    match asked {
        None | Some(0) => Ok(0),
        Some(n) if n <= most => Ok(n),
        Some(asked) => Err(TooManyThreads { asked, cores, most }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_counts_are_capped_per_core() {
        let c = cores();
        assert_eq!(check_threads(None), Ok(0));
        assert_eq!(check_threads(Some(0)), Ok(0));
        assert_eq!(check_threads(Some(1)), Ok(1));
        assert_eq!(
            check_threads(Some(c * THREADS_PER_CORE)),
            Ok(c * THREADS_PER_CORE)
        );
        let e = check_threads(Some(100_000)).unwrap_err();
        assert!(e.to_string().starts_with("100000: at most"), "{e}");
    }
}
