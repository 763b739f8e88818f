//! The fuzzing harness that stays (stable toolchain: `cargo fuzz` needs nightly, which this
//! project's machines do not have): every parser of user input mutated from a corpus of the
//! shipped files ([`mutate`], [`targets`]; sweep and shard files through a file, [`files`]),
//! and a generator of well-formed but extreme presets ([`extreme`]).
//! CI runs a short pass with `cargo test`; the long run and its counts are in
//! docs/reliability.md (`ANFIS_OSL_FUZZ_ITERS=200000 cargo test --release --lib fuzz --
//! --nocapture`).

mod extreme;
mod files;
mod mutate;
mod targets;
