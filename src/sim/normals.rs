//! Standard normal draws in bulk: the puffs' random walk takes two a puff a step, drawn here
//! before the puffs move rather than between their updates, from the same stream in the same
//! order, so the values and the stream's state after are those of `StandardNormal` drawn one
//! at a time.
//!
//! A chunk at a time: as many u64s as normals still due are taken from the stream (each
//! normal takes at least one), the ziggurat's first step is applied to all of them
//! ([`super::ziggurat::first_step_of`], no branches), and a walk over the few not accepted at
//! once (about 1 in 80) runs rand_distr's `StandardNormal` from each, on the draws that
//! follow it ([`Replay`]), closing up the values behind it over the draws it consumed. The
//! chunk ends when its draws are used up; the next one starts from the stream.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use super::ziggurat::{Replay, ZIG_X, first_step_of};
use crate::base::StreamRng;

/// Draws a chunk of at most this many (a multiple of 64: one mask word per 64).
const CHUNK: usize = 512;

/// Two columns of normals, `a[k]` and `b[k]` the k-th pair of draws (x, then y). Scratch:
/// a clone has the same room but no values, as they are drawn anew before each use.
#[derive(Debug, Default)]
pub(super) struct NormalPairs {
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    /// The normals in the order drawn, a[0], b[0], a[1], ...
    ab: Vec<f64>,
}

impl Clone for NormalPairs {
    fn clone(&self) -> Self {
        Self {
            a: Vec::with_capacity(self.a.len()),
            b: Vec::with_capacity(self.b.len()),
            ab: Vec::with_capacity(self.ab.len()),
        }
    }
}

impl NormalPairs {
    /// Draws `n` pairs from `rng`: a[0], b[0], a[1], b[1], ... in that order.
    pub fn draw(&mut self, n: usize, rng: &mut StreamRng) {
        self.ab.resize(2 * n, 0.0);
        fill(&mut self.ab, rng);
        self.a.resize(n, 0.0);
        self.b.resize(n, 0.0);
        for ((pair, a), b) in self.ab.chunks_exact(2).zip(&mut self.a).zip(&mut self.b) {
            (*a, *b) = (pair[0], pair[1]);
        }
    }

    /// [`NormalPairs::draw`] one `StandardNormal` after another, as it was first written: the
    /// reference the tests and the benchmark hold the bulk draws against.
    #[cfg(test)]
    pub fn draw_one_at_a_time<R: Rng + ?Sized>(&mut self, n: usize, rng: &mut R) {
        self.a.resize(n, 0.0);
        self.b.resize(n, 0.0);
        let (a, b) = (&mut self.a[..n], &mut self.b[..n]);
        for k in 0..n {
            a[k] = StandardNormal.sample(rng);
            b[k] = StandardNormal.sample(rng);
        }
    }
}

/// A chunk's draws and what the first step needs of each: its box's two abscissae, read
/// from the table as the draws are taken (loads fill the generator's spare cycles, where
/// vector gathers would be slow).
struct Draws {
    raw: [u64; CHUNK],
    xi: [f64; CHUNK],
    next: [f64; CHUNK],
    /// The candidates u x_i.
    cand: [f64; CHUNK],
}

/// Fills `out` with `StandardNormal` draws from `rng`, in order.
pub(super) fn fill(out: &mut [f64], rng: &mut StreamRng) {
    let steps = FirstSteps::detect();
    let mut d = Draws {
        raw: [0; CHUNK],
        xi: [0.0; CHUNK],
        next: [0.0; CHUNK],
        cand: [0.0; CHUNK],
    };
    let mut done = 0;
    while done < out.len() {
        let need = (out.len() - done).min(CHUNK);
        let (raw, xi, next) = (&mut d.raw[..need], &mut d.xi[..need], &mut d.next[..need]);
        for ((r, x), n) in raw.iter_mut().zip(xi).zip(next) {
            let bits = rng.next_u64();
            let i = (bits & 0xff) as usize;
            (*r, *x, *n) = (bits, ZIG_X[i], ZIG_X[i + 1]);
        }
        done += chunk(steps, &mut d, need, &mut out[done..], rng);
    }
}

/// Which code applies the first step to 64 draws.
#[derive(Debug, Clone, Copy)]
enum FirstSteps {
    Scalar,
    #[cfg(target_arch = "x86_64")]
    Avx2,
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

impl FirstSteps {
    fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Self::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Self::Avx2;
            }
        }
        Self::Scalar
    }

    /// The candidates of 64 draws (`raw`, their boxes' `xi` and `next`) in `cand`, and the
    /// mask of those not accepted at once (bit q for draw q): [`first_step_of`]'s.
    fn run(self, raw: &[u64; 64], xi: &[f64; 64], next: &[f64; 64], cand: &mut [f64; 64]) -> u64 {
        match self {
            Self::Scalar => {
                let mut slow = 0;
                for q in 0..64 {
                    let (x, fast) = first_step_of(raw[q], xi[q], next[q]);
                    cand[q] = x;
                    slow |= u64::from(!fast) << q;
                }
                slow
            }
            // SAFETY: detected on this CPU.
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => unsafe { super::normals_x86::first_steps_4(raw, xi, next, cand) },
            // SAFETY: detected on this CPU.
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => unsafe { super::normals_x86::first_steps_8(raw, xi, next, cand) },
        }
    }
}

/// The normals that the chunk's first `need` draws (just taken from `rng`) begin, written
/// to the start of `out` (at least `need` long); returns how many. A normal whose draws run
/// past them takes the rest from `rng`, and ends the chunk.
fn chunk(
    steps: FirstSteps,
    d: &mut Draws,
    need: usize,
    out: &mut [f64],
    rng: &mut StreamRng,
) -> usize {
    let mut slow = [0u64; CHUNK / 64];
    let words = need.div_ceil(64);
    for (w, word) in slow.iter_mut().enumerate().take(words) {
        let r = w * 64..w * 64 + 64;
        let (raw, xi, next) = (&d.raw[r.clone()], &d.xi[r.clone()], &d.next[r.clone()]);
        let cand = &mut d.cand[r];
        if let (Ok(raw), Ok(xi), Ok(next), Ok(cand)) = (
            raw.try_into(),
            xi.try_into(),
            next.try_into(),
            cand.try_into(),
        ) {
            *word = steps.run(raw, xi, next, cand);
        }
    }
    if !need.is_multiple_of(64) {
        slow[words - 1] &= (1u64 << (need % 64)) - 1;
    }
    let (raw, cand) = (&d.raw[..need], &d.cand);
    // `pos`: the next draw of `raw` to start a normal; `kept`: normals written so far.
    let (mut pos, mut kept) = (0, 0);
    for (w, &word) in slow.iter().enumerate().take(words) {
        let mut word = word;
        while word != 0 {
            let s = w * 64 + word.trailing_zeros() as usize;
            word &= word - 1;
            if s < pos {
                continue; // consumed by the slow path before it
            }
            out[kept..kept + s - pos].copy_from_slice(&cand[pos..s]);
            kept += s - pos;
            let mut replay = Replay {
                recorded: raw,
                at: s,
                rng,
            };
            out[kept] = StandardNormal.sample(&mut replay);
            kept += 1;
            pos = replay.at;
            if pos >= need {
                return kept;
            }
        }
    }
    out[kept..kept + need - pos].copy_from_slice(&cand[pos..need]);
    kept + need - pos
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};

    use super::*;

    /// Normals drawn in bulk in batches of `sizes` and one at a time from the same stream:
    /// the same bits, and the streams in the same state after.
    fn same_as_one_at_a_time(seed: u64, sizes: impl Iterator<Item = usize>) -> usize {
        let mut bulk = StreamRng::seed_from_u64(seed);
        let mut one = bulk.clone();
        let mut out = Vec::new();
        let mut drawn = 0;
        for n in sizes {
            out.resize(n, 0.0);
            fill(&mut out, &mut bulk);
            for (k, x) in out.iter().enumerate() {
                let y: f64 = StandardNormal.sample(&mut one);
                assert_eq!(
                    x.to_bits(),
                    y.to_bits(),
                    "seed {seed}, normal {}",
                    drawn + k
                );
            }
            drawn += n;
            assert!(
                bulk == one,
                "seed {seed}: streams part after {drawn} normals"
            );
        }
        assert_eq!(bulk.random::<u64>(), one.random::<u64>());
        drawn
    }

    #[test]
    fn bulk_normals_are_the_draws_one_at_a_time() {
        // Sizes about the chunk's, then a long run: 4 x 6.3 million normals, over 1% of them
        // through the slow path, some chunks ending inside one.
        let mut total = 0;
        for seed in [1, 2, 0xdead_beef, u64::MAX] {
            let small = [0, 1, 2, 63, 64, 65, 511, 512, 513, 1023, 1024, 1025, 1546];
            let long = (0..2500).map(|k| 1 + (k * 7919) % 5000);
            total += same_as_one_at_a_time(seed, small.into_iter().chain(long));
        }
        assert!(total > 25_000_000);
    }

    #[test]
    fn pairs_are_x_then_y() {
        let mut rng = StreamRng::seed_from_u64(11);
        let mut one = rng.clone();
        let (mut bulk, mut each) = (NormalPairs::default(), NormalPairs::default());
        for n in [0, 1, 7, 1000, 100_000] {
            bulk.draw(n, &mut rng);
            each.draw_one_at_a_time(n, &mut one);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                (bits(&bulk.a), bits(&bulk.b)),
                (bits(&each.a), bits(&each.b))
            );
        }
        assert!(rng == one);
    }

    /// The least time of `f` over many short runs (ns), each run `per` items: the minimum
    /// leaves out the time the thread was not running on a shared machine.
    fn least_ns(per: usize, mut f: impl FnMut()) -> f64 {
        use std::time::Instant;
        let mut best = f64::INFINITY;
        for _ in 0..400 {
            let t = Instant::now();
            f();
            best = best.min(t.elapsed().as_secs_f64());
        }
        best / per as f64 * 1e9
    }

    /// Prints the least time of a normal drawn each way and of the parts of the bulk draw
    /// (`cargo test --release --lib normals -- --ignored --nocapture`): a development aid;
    /// the benchmarks time the puffs' step.
    #[test]
    #[ignore]
    fn time_normals() {
        use std::hint::black_box;
        let mut p = NormalPairs::default();
        let mut rng = StreamRng::seed_from_u64(3);
        let one = least_ns(1600, || p.draw_one_at_a_time(800, &mut rng));
        let bulk = least_ns(1600, || p.draw(800, &mut rng));
        let mut out = vec![0.0; 1600];
        let fill_ns = least_ns(1600, || fill(&mut out, &mut rng));
        eprintln!(
            "one at a time {one:.2} ns, bulk pairs {bulk:.2} ns, fill {fill_ns:.2} ns a normal"
        );
        let mut raw = [0u64; 64];
        let (mut xi, mut next, mut cand) = ([0.0; 64], [0.0; 64], [0.0; 64]);
        for q in 0..64 {
            raw[q] = rng.next_u64();
            let i = (raw[q] & 0xff) as usize;
            (xi[q], next[q]) = (ZIG_X[i], ZIG_X[i + 1]);
        }
        let kinds = [
            ("scalar", FirstSteps::Scalar),
            #[cfg(target_arch = "x86_64")]
            ("avx2", FirstSteps::Avx2),
            #[cfg(target_arch = "x86_64")]
            ("avx512", FirstSteps::Avx512),
        ];
        for (name, k) in kinds {
            let ns = least_ns(64 * 20, || {
                for _ in 0..20 {
                    black_box(k.run(black_box(&raw), &xi, &next, &mut cand));
                }
            });
            eprintln!("first steps {name}: {ns:.2} ns a draw");
        }
        let mut big = [0u64; CHUNK];
        let ns = least_ns(CHUNK, || {
            for r in &mut big {
                *r = rng.next_u64();
            }
            black_box(&big);
        });
        eprintln!("generate: {ns:.2} ns a draw");
        let (mut bxi, mut bnext) = ([0.0; CHUNK], [0.0; CHUNK]);
        let ns = least_ns(CHUNK, || {
            for ((r, x), n) in big.iter_mut().zip(&mut bxi).zip(&mut bnext) {
                let bits = rng.next_u64();
                let i = (bits & 0xff) as usize;
                (*r, *x, *n) = (bits, ZIG_X[i], ZIG_X[i + 1]);
            }
            black_box((&big, &bxi, &bnext));
        });
        eprintln!("generate and look up: {ns:.2} ns a draw");
        let slow = big
            .iter()
            .filter(|&&b| !super::super::ziggurat::first_step(b).1)
            .count();
        eprintln!("slow: {slow} of {CHUNK}");
    }
}
