//! The foundation under every layer, with no knowledge of odor, wind or fuzzy logic: the
//! field-error vocabulary and checked parameters ([`check`]), files written so that a reader
//! never sees half of one ([`fs`]; [`live`] for one followed while it is written), input
//! files read only when they are regular files of a capped size ([`read`]), the ceilings a
//! job's estimated cost is checked against ([`cost`]), the [`fingerprint`] of a text's
//! contents, input quoted back in messages escaped and capped ([`text`]), text fields of CSV
//! files guarded against formula injection ([`csv_text`]), and the named random streams of a
//! seed ([`Stream`]). Every other module may import this one; it imports nothing of the crate.

pub mod check;
pub mod cost;
pub mod csv_text;
mod fingerprint;
pub mod fs;
pub mod live;
pub mod read;
mod stream;
pub mod text;
pub mod threads;

pub use check::{Checked, FieldError, FieldErrors, Validate};
pub use cost::{Allow, Estimate, TooCostly};
pub use fingerprint::fingerprint;
pub use fs::{OutputError, check_output, same_file, write_atomic, write_atomic_bytes};
pub use read::read_text;
pub use stream::{Stream, StreamRng};
pub use threads::{TooManyThreads, check_threads};
