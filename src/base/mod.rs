//! The foundation under every layer, with no knowledge of odor, wind or fuzzy logic: the
//! field-error vocabulary and checked parameters ([`check`]), and files written so that a
//! reader never sees half of one ([`fs`]), and the named random streams of a seed
//! ([`Stream`]). Every other module may import this one; it imports
//! nothing of the crate.

pub mod check;
pub mod fs;
mod stream;

pub use check::{Checked, FieldError, FieldErrors, Validate};
pub use fs::{OutputError, check_output, same_file, write_atomic, write_atomic_bytes};
pub use stream::{Stream, StreamRng};
