//! Unit tests of the engine's internals (least squares, gradients, the training loop
//! against a naive reference and against the engine's own error pass). Public behaviour
//! is tested from `tests/anfis_*.rs`.

mod dual;
mod grad;
mod lsq;
mod lsq_wide;
mod reference;
mod rules;
mod train;
