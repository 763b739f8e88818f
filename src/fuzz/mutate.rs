//! The mutation engine: deterministic (seeded) mutations of a corpus of well-formed inputs,
//! each run through a parser under `catch_unwind` and a watchdog, counted as accepted,
//! refused, crashed (a panic) or hung (no answer within the time limit).

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc;
use std::time::Duration;

use rand::{Rng, RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// A parser under test: `Ok` when it accepted the input, `Err(message)` when it refused it.
pub type Target = fn(&[u8]) -> Result<(), String>;

/// How one target fared.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Tally {
    /// Inputs tried.
    pub tried: usize,
    /// Inputs the parser accepted.
    pub accepted: usize,
    /// Inputs it refused with an error.
    pub refused: usize,
    /// Inputs on which it panicked (with the first few, for the report).
    pub crashes: Vec<String>,
    /// Inputs it did not answer within the limit.
    pub hangs: Vec<String>,
}

/// An input slower than this is a hang: parsers answer in microseconds to milliseconds.
pub const HANG_LIMIT: Duration = Duration::from_secs(5);

/// Tokens a mutation may splice in: numbers at the edges of what parsers and checks expect,
/// and the punctuation of RON, CSV and .fis.
const TOKENS: &[&str] = &[
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "0",
    "-0",
    "-1",
    "2147483648",
    "18446744073709551615",
    "99999999999999999999",
    "1e12",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ",",
    ":",
    "\"",
    "'",
    "\n",
    "\r\n",
    "Some(",
    "None",
    "=",
    "[System]",
    "[Input1]",
    "[Rules]",
    "NumInputs=2147483648",
    "NumMFs=1000000",
    "''",
    "\u{feff}",
    "\0",
    "é",
    "//",
    "/*",
];

/// One mutation of `input` (never empty-handed: an empty input stays possible).
fn mutate(rng: &mut impl Rng, input: &[u8]) -> Vec<u8> {
    let mut v = input.to_vec();
    for _ in 0..rng.random_range(1..=4usize) {
        let at = if v.is_empty() {
            0
        } else {
            rng.random_range(0..=v.len())
        };
        match rng.random_range(0..7u8) {
            // Flip a bit.
            0 if !v.is_empty() => {
                let i = at.min(v.len() - 1);
                v[i] ^= 1 << rng.random_range(0..8u8);
            }
            // Delete a run.
            1 if !v.is_empty() => {
                let end = (at + rng.random_range(1..=16usize)).min(v.len());
                v.drain(at.min(end)..end);
            }
            // Insert a token.
            2 | 3 => {
                let t = TOKENS[rng.random_range(0..TOKENS.len())];
                v.splice(at..at, t.bytes());
            }
            // Replace a number-looking run with a token.
            4 if !v.is_empty() => {
                let i = at.min(v.len() - 1);
                let end = v[i..]
                    .iter()
                    .position(|b| !(b.is_ascii_digit() || *b == b'.' || *b == b'-'))
                    .map_or(v.len(), |k| i + k);
                let t = TOKENS[rng.random_range(0..TOKENS.len())];
                v.splice(i..end.max(i), t.bytes());
            }
            // Duplicate a chunk (repeated sections, fields, rows).
            5 if !v.is_empty() => {
                let len = rng
                    .random_range(1..=64usize)
                    .min(v.len() - at.min(v.len() - 1));
                let start = at.min(v.len() - 1);
                let chunk: Vec<u8> = v[start..(start + len).min(v.len())].to_vec();
                v.splice(start..start, chunk);
            }
            // Truncate.
            _ => v.truncate(at),
        }
    }
    v
}

/// Runs `target` on `iters` mutations of the corpus (seeded by `seed`), each under
/// `catch_unwind` on a worker thread the caller waits on for at most [`HANG_LIMIT`].
pub fn fuzz(target: Target, corpus: &[Vec<u8>], iters: usize, seed: u64) -> Tally {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut tally = Tally::default();
    // The unmutated corpus first: every shipped file must parse.
    let inputs = corpus
        .iter()
        .cloned()
        .chain((0..iters).map(|_| {
            let base = &corpus[rng.random_range(0..corpus.len())];
            mutate(&mut rng, base)
        }))
        .collect::<Vec<_>>();
    // One worker takes the inputs in order; a hang leaves it behind and ends the run.
    let (tx_in, rx_in) = mpsc::channel::<Vec<u8>>();
    let (tx_out, rx_out) = mpsc::channel::<Option<Result<(), String>>>();
    let worker = std::thread::spawn(move || {
        for input in rx_in {
            let r = catch_unwind(AssertUnwindSafe(|| target(&input))).ok();
            if tx_out.send(r).is_err() {
                break;
            }
        }
    });
    let show = |b: &[u8]| String::from_utf8_lossy(&b[..b.len().min(300)]).into_owned();
    for input in inputs {
        tally.tried += 1;
        if tx_in.send(input.clone()).is_err() {
            break;
        }
        match rx_out.recv_timeout(HANG_LIMIT) {
            Ok(Some(Ok(()))) => tally.accepted += 1,
            Ok(Some(Err(_))) => tally.refused += 1,
            Ok(None) => tally.crashes.push(show(&input)),
            Err(_) => {
                tally.hangs.push(show(&input));
                break;
            }
        }
    }
    drop(tx_in);
    if tally.hangs.is_empty() {
        let _ = worker.join();
    }
    tally
}

/// Iterations per target: `ANFIS_OSL_FUZZ_ITERS` (the long run of docs/reliability.md), or a
/// short run in CI.
pub fn iterations(default: usize) -> usize {
    std::env::var("ANFIS_OSL_FUZZ_ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}
