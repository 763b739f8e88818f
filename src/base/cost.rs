//! The ceilings every costly job is checked against before it starts, and the refusal that
//! names the estimate, what drives it and the flag that lifts it.
//!
//! The estimates are made by the layer that owns each kind of work, from unit costs measured
//! on this machine and kept beside their benchmark commands in docs/benchmarks.md ("Unit
//! costs"): the simulator's in `sim::cost`, the navigators' in `nav::cost`, training epochs
//! in `anfis::cost`, episodes, sweeps, traces and batches in `experiment::cost`. This file
//! only adds them up and compares them with the ceilings.

use std::fmt;

/// Most CPU time a job may be estimated at without `--allow-long` (s): an hour.
pub const MAX_CPU_S: f64 = 3600.0;
/// Most memory a job may be estimated to hold without `--allow-long` (bytes): 8 GB.
pub const MAX_BYTES: f64 = 8e9;

/// What a job is estimated to cost: CPU time summed over its threads, and the memory it
/// holds at its peak (with the bytes of an output it streams to disk, such as a trace).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Estimate {
    /// CPU time over all threads (s).
    pub cpu_s: f64,
    /// Peak memory, and a streamed output's size (bytes).
    pub bytes: f64,
}

impl Estimate {
    /// `cpu_s` (s) of CPU and `bytes` (bytes) of memory.
    pub const fn new(cpu_s: f64, bytes: f64) -> Self {
        Self { cpu_s, bytes }
    }

    /// Both parts added (two pieces of work one after the other, both held).
    pub fn plus(self, other: Estimate) -> Self {
        Self::new(self.cpu_s + other.cpu_s, self.bytes + other.bytes)
    }

    /// Whether it passes a ceiling (NaN, from an overflowed count, does).
    pub fn over_ceiling(&self) -> bool {
        let over = |v: f64, max: f64| v.is_nan() || v > max;
        over(self.cpu_s, MAX_CPU_S) || over(self.bytes, MAX_BYTES)
    }
}

/// Whether the ceilings are lifted for a job, and how its caller lifts them: the flag
/// (`--allow-long`) or keyword (`allow_long=True`) a refusal names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Allow {
    /// The ceilings are lifted.
    pub long: bool,
    /// What lifts them, as the caller writes it.
    pub lift: &'static str,
}

impl Allow {
    /// A command line's `--allow-long`.
    pub const fn flag(allow_long: bool) -> Self {
        Self {
            long: allow_long,
            lift: "--allow-long",
        }
    }

    /// A Python call's `allow_long=True`.
    pub const fn keyword(allow_long: bool) -> Self {
        Self {
            long: allow_long,
            lift: "allow_long=True",
        }
    }
}

/// A job refused by its estimate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{job} is estimated at {} of CPU and {} of memory or output, more than {}: {drivers}; {lift} runs it anyway",
    seconds_text(.estimate.cpu_s),
    bytes_text(.estimate.bytes),
    ceilings_passed(.estimate),
)]
pub struct TooCostly {
    /// The job (`eval of 4000000 episodes`).
    pub job: String,
    /// Its estimate.
    pub estimate: Estimate,
    /// What drives it, naming the fields or flags that set it.
    pub drivers: String,
    /// What lifts the ceilings (`--allow-long`).
    pub lift: &'static str,
}

/// `estimate` if it is under the ceilings or `allow` lifts them; else the refusal naming
/// `job`, the estimate and `drivers` (made only then).
pub fn check(
    job: impl fmt::Display,
    estimate: Estimate,
    drivers: impl FnOnce() -> String,
    allow: Allow,
) -> Result<Estimate, TooCostly> {
    if allow.long || !estimate.over_ceiling() {
        return Ok(estimate);
    }
    Err(TooCostly {
        job: job.to_string(),
        estimate,
        drivers: drivers(),
        lift: allow.lift,
    })
}

fn ceilings_passed(e: &Estimate) -> String {
    let cpu = e.cpu_s.is_nan() || e.cpu_s > MAX_CPU_S;
    let mem = e.bytes.is_nan() || e.bytes > MAX_BYTES;
    match (cpu, mem) {
        (true, true) => "the ceilings of an hour of CPU and 8 GB".to_string(),
        (false, true) => "the ceiling of 8 GB".to_string(),
        _ => "the ceiling of an hour of CPU".to_string(),
    }
}

/// A duration (s) as people read it: `12.5 ms`, `0.42 s`, `12.0 min`, `3.1 h`, `2.5e9 h`.
pub fn seconds_text(s: f64) -> String {
    if s.is_nan() {
        "an uncountable time".to_string()
    } else if s < 0.1 {
        format!("{:.1} ms", s * 1e3)
    } else if s < 60.0 {
        format!("{s:.2} s")
    } else if s < 3600.0 {
        format!("{:.1} min", s / 60.0)
    } else if s < 3.6e7 {
        format!("{:.1} h", s / 3600.0)
    } else {
        format!("{:.1e} h", s / 3600.0)
    }
}

/// A size (bytes) as people read it: `512 B`, `3.4 MB`, `2.1 GB`, `5.0e12 GB`.
pub fn bytes_text(b: f64) -> String {
    if b.is_nan() {
        "an uncountable size".to_string()
    } else if b < 1e3 {
        format!("{b:.0} B")
    } else if b < 1e6 {
        format!("{:.1} kB", b / 1e3)
    } else if b < 1e9 {
        format!("{:.1} MB", b / 1e6)
    } else if b < 1e13 {
        format!("{:.1} GB", b / 1e9)
    } else {
        format!("{:.1e} GB", b / 1e9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn under_the_ceilings_passes_and_over_names_the_estimate_and_the_flag() {
        let cheap = Estimate::new(10.0, 1e6);
        assert_eq!(
            check("run", cheap, String::new, Allow::flag(false)),
            Ok(cheap)
        );
        let long = Estimate::new(7200.0, 1e6);
        let e = check(
            "eval of 9 episodes",
            long,
            || "9 x 800 s".into(),
            Allow::flag(false),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("eval of 9 episodes is estimated at 2.0 h of CPU")
                && e.contains("an hour of CPU: 9 x 800 s; --allow-long runs it anyway"),
            "{e}"
        );
        assert!(check("x", long, String::new, Allow::flag(true)).is_ok());
        let big = Estimate::new(1.0, 2e10);
        let e = check("x", big, String::new, Allow::keyword(false)).unwrap_err();
        assert!(e.to_string().contains("20.0 GB") && e.to_string().contains("8 GB"));
        assert!(e.to_string().contains("allow_long=True"), "{e}");
        let nan = Estimate::new(f64::NAN, 0.0);
        assert!(check("x", nan, String::new, Allow::flag(false)).is_err());
    }
}
