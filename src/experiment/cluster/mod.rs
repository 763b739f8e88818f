//! A sweep spread over machines: which jobs a shard runs, the shard file, the merge of shard
//! files, and parameter grids (`--set`, sweep files).

pub mod grid;
pub mod merge;
pub mod shard;
pub mod shard_file;
