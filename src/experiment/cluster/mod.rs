//! A sweep spread over machines: the shard file, the merge of shard files, and parameter
//! grids (`--set`, sweep files). Which jobs a shard runs ([`Shard`](super::Shard)) is core's:
//! a sweep needs it.

pub mod grid;
pub mod merge;
pub mod shard_file;
mod shard_header;
mod shard_rows;
pub mod sweep_file;
